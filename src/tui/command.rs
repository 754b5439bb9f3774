//! What a key binding does: the keymap ([`crate::tui::keymap`]) maps a key in a mode to a
//! [`Command`], and nothing else produces them.

use super::overlay::Overlay;
use crate::colony::{Grain, Variant};

/// An answer to the question on the status line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Answer {
    Yes,
    No,
    /// Save the map first (the quit question).
    SaveFirst,
    /// Save the map as native text, which keeps S and T (a MovingAI map's question).
    NativeText,
    /// Save the MovingAI map, and S and T as a problem line of its `.scen`.
    ScenLine,
}

/// What a key binding does: the keymap ([`crate::tui::keymap`]) maps a key in a mode to
/// one of these, and nothing else produces them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Command {
    // Every mode.
    /// Quit now, unsaved edits or not.
    ForceQuit,
    /// Give the terminal back and stop (like any terminal program); redraw on resume.
    Suspend,
    /// Draw the whole screen again.
    Redraw,
    // The map screen, in normal and edit mode.
    Help,
    /// Quit, asking first when the map has unsaved edits.
    Quit,
    ToggleEdit,
    SaveMap,
    SaveMapAs,
    /// Save the running parameters and seed as a preset (asks for the path).
    SavePreset,
    OpenPresets,
    OpenMaps,
    Zoom,
    /// Centres the map on S (true) or on T.
    CentreOn(bool),
    Toggle(Overlay),
    /// No baseline → A* → … → fewest-turns → none.
    CycleBaseline,
    /// Scroll the map view by rows and columns.
    Scroll(i32, i32),
    /// Close what is open, leave edit mode, or cancel the newest background job.
    Cancel,
    /// Release the mouse to the terminal (to select and copy text) or take it back.
    MouseCapture,
    /// The messages shown so far, newest first.
    Messages,
    /// The tuning log: every change so far and where in the run it applied.
    TuningLog,
    /// Write the frame (text, SVG), the statistics (CSV) and the result (JSON).
    Export,
    /// The pty tests' panic (only when `App::enable_test_panic` was called).
    TestPanic,
    // Normal mode.
    ToggleRun,
    Step(Grain),
    /// Run to the end (within the frame budget, so the interface stays live).
    RunToEnd,
    /// One move back ([`Grain::Move`]) or one iteration back ([`Grain::Iteration`]) in
    /// the run, exactly (a replay from its start).
    StepBack(Grain),
    /// Type the iteration to go to (back or forward).
    GoToIteration,
    Restart,
    RestartNewSeed,
    Faster,
    Slower,
    Variant(Variant),
    /// Move the parameter selection by this many rows.
    SelectParam(i32),
    /// Change the selected parameter by one step down (-1) or up (+1).
    ChangeParam(i32),
    /// Type a value for the selected parameter.
    TypeParam,
    /// The selected parameter back to the loaded preset's value.
    ResetParam,
    /// Every parameter back to the loaded preset's values.
    ResetParams,
    /// Pin the live settings and seed as the reference A (again: B becomes the new A).
    PinReference,
    /// Forget the reference A: one colony again.
    DropReference,
    /// The map shows B, A, or where their best paths differ.
    CycleMapView,
    /// Run (or show again) the verdict of B against A over many seeds.
    Verdict,
    /// Type how many seeds the verdict runs.
    VerdictSeeds,
    /// Close the verdict table.
    CloseVerdict,
    /// Open the landscape of the selected parameter × one chosen from a list (in the
    /// landscape: choose the second parameter again).
    Landscape,
    /// Move the landscape's cursor by (x, y) values.
    LandscapeMove(i32, i32),
    /// The landscape shows the next metric.
    LandscapeMetric,
    /// Set B to the landscape cell under the cursor.
    LandscapeApply,
    /// Type how many seeds each landscape cell runs.
    LandscapeSeeds,
    /// Open the inspector on the moving ant's cell, or close it.
    Inspect,
    /// Keep the pheromone and the iteration when the map is edited (or rebuild on it).
    ToggleLiveEdits,
    // Edit mode.
    MoveCursor(i32, i32),
    ToggleObstacle,
    PutStart,
    PutTarget,
    Undo,
    ClearMap,
    ToggleEraser,
    NewMap,
    RandomMap,
    // The help.
    HelpScroll(i32),
    CloseHelp,
    // A list (a picker, the messages).
    PickerMove(i32),
    /// By this many pages of the rows the list shows.
    PickerPage(i32),
    /// Deletes the filter's last character.
    PickerBackspace,
    PickerChoose,
    // The prompt.
    PromptSubmit,
    PromptBackspace,
    PromptClear,
    // A question.
    Answer(Answer),
    // The palette: open it, move the choice, delete a typed character, run the choice.
    Palette,
    PaletteMove(i32),
    PaletteBackspace,
    PaletteRun,
}

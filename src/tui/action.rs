//! What can happen to the workbench. The loop receives [`Event`]s; a key becomes a
//! [`Command`] through the keymap; a mouse event, a tick, a file change, a finished save
//! or a background job's report is an [`Action`] of its own. [`crate::tui::App::update`] applies one action at a time.

use super::jobs::JobEvent;
use super::mode::{Listing, SaveError};
use crate::colony::{Grain, Variant};
use crate::fsio::SourceError;
use crate::grid::{Map, Scenario};
use crate::preset::Preset;
use crate::preset::watch::WatchEvent;
use crate::search::Algo;
use ratatui::crossterm::event::{KeyEvent, MouseEvent};
use std::path::PathBuf;

/// A layer drawn over the map, each toggled by a key and named in the legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Overlay {
    /// Pheromone heat: per cell the largest τ entering it.
    Heat,
    /// The best path so far.
    Best,
    /// The best path of the last finished iteration.
    IterationBest,
    /// Where each ant of the iteration is.
    Ants,
    /// The moving ant's candidates and which survived direction guidance.
    Candidates,
}

/// How far the colony runs per frame while running. Every speed is also bounded by the
/// frame's time budget, so the interface never waits for the colony.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Speed {
    Moves(u32),
    Ants(u32),
    Iterations(u32),
    /// As many iterations as fit in the frame's budget.
    Max,
}

impl Speed {
    pub const LEVELS: [Speed; 8] = [
        Speed::Moves(1),
        Speed::Moves(10),
        Speed::Ants(1),
        Speed::Ants(10),
        Speed::Iterations(1),
        Speed::Iterations(3),
        Speed::Iterations(10),
        Speed::Max,
    ];
    /// One iteration per frame: a 100-iteration run takes a few seconds to watch.
    pub const DEFAULT_LEVEL: usize = 4;

    pub fn label(self) -> String {
        let plural = |n: u32, what: &str| {
            if n == 1 {
                format!("1 {what}")
            } else {
                format!("{n} {what}s")
            }
        };
        match self {
            Speed::Moves(n) => plural(n, "move") + "/frame",
            Speed::Ants(n) => plural(n, "ant") + "/frame",
            Speed::Iterations(n) => plural(n, "iteration") + "/frame",
            Speed::Max => "max".into(),
        }
    }
}

/// A mouse gesture on the screen, in terminal cells.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pointer {
    /// A button went down: `erase` for the right button or with shift.
    Down {
        x: u16,
        y: u16,
        erase: bool,
    },
    Drag {
        x: u16,
        y: u16,
        erase: bool,
    },
    Up,
    Scroll {
        down: bool,
    },
}

/// An answer to the question on the status line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Answer {
    Yes,
    No,
    /// Save the map first (the quit question).
    SaveFirst,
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
    PickerChoose,
    // The prompt.
    PromptSubmit,
    PromptBackspace,
    PromptClear,
    // A question.
    Answer(Answer),
}

/// Everything [`crate::tui::App::update`] understands.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// A key's command.
    Command(Command),
    /// A character typed into the prompt.
    Type(char),
    /// A frame passed: run the colony within the frame budget when running.
    Tick,
    Pointer(Pointer),
    Resize(u16, u16),
    /// A signal (SIGTERM, SIGHUP, SIGINT) of this number: quit now.
    Terminated(i32),
    /// Validate `name = value` and apply it live (what typing a value does).
    SetParam {
        name: String,
        value: String,
    },
    /// Show exactly this baseline (used by `antlab render`).
    ShowBaseline(Option<Algo>),
    // What the file watcher reports.
    PresetChanged(Result<Preset, SourceError>),
    PresetRemoved,
    MapChanged(Result<Map, SourceError>),
    MapRemoved,
    // What the effects the loop ran report back.
    MapSaved {
        path: PathBuf,
        result: Result<(), SaveError>,
        then_quit: bool,
    },
    PresetSaved {
        path: PathBuf,
        preset: Preset,
        result: Result<(), SaveError>,
    },
    PresetLoaded {
        path: PathBuf,
        result: Result<Preset, SourceError>,
    },
    MapLoaded {
        path: PathBuf,
        result: Result<(Map, Vec<Scenario>), String>,
    },
    Listed(Listing),
    /// A background job's progress or result.
    Job(JobEvent),
    /// Files written for a tuning log or an export (their paths), or why not.
    FilesWritten {
        purpose: super::effect::Written,
        result: Result<Vec<PathBuf>, String>,
    },
}

/// Everything the event loop reacts to, as it arrives: the app turns each into an
/// [`Action`] ([`crate::tui::App::action_of`]).
#[derive(Debug)]
pub enum Event {
    Tick,
    Key(KeyEvent),
    Mouse(MouseEvent),
    Resize(u16, u16),
    File(WatchEvent),
    /// A background job's progress or result.
    Job(JobEvent),
    /// SIGTERM, SIGHUP or SIGINT arrived (its number): quit now, restoring the terminal.
    Signal(i32),
}

//! What can happen to the workbench: every key, mouse event, tick and file change becomes
//! one [`Action`] that [`crate::tui::App::update`] applies.

use crate::colony::{Grain, Variant};
use crate::preset::{Preset, PresetError};
use crate::search::Algo;

/// A layer drawn over the map, each toggled by a key and named in the legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Overlay {
    /// Pheromone heat: per cell the largest τ entering it (`p`).
    Heat,
    /// The best path so far (`b`).
    Best,
    /// The best path of the last finished iteration (`i`).
    IterationBest,
    /// Where each ant of the iteration is (`a`).
    Ants,
    /// The moving ant's candidates and which survived direction guidance (`c`).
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

/// Everything [`crate::tui::App::update`] understands.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// A frame passed: run the colony within the frame budget when running.
    Tick,
    ToggleRun,
    /// One grain now (`.` move, `m` ant, `n` iteration).
    Step(Grain),
    /// `N`: run to the end (within the frame budget, so the interface stays live).
    RunToEnd,
    Restart,
    RestartNewSeed,
    Faster,
    Slower,
    Variant(Variant),
    /// Move the parameter selection by this many rows.
    SelectParam(i32),
    /// `←`/`→`: change the selected parameter by one step down/up.
    ChangeParam(i32),
    /// `Enter`: type a value for the selected parameter.
    TypeParam,
    Toggle(Overlay),
    /// `o`: no baseline → A* → … → fewest-turns → none.
    CycleBaseline,
    /// Show exactly this baseline (used by `antlab render`).
    ShowBaseline(Option<Algo>),
    /// Scroll the map view by rows/cols.
    Scroll(i32, i32),
    Zoom,
    ToggleHelp,
    ToggleEdit,
    MoveCursor(i32, i32),
    ToggleObstacle,
    PutStart,
    PutTarget,
    Undo,
    ClearMap,
    ToggleEraser,
    /// Prompt for a new map's size.
    NewMap,
    /// Prompt for a random map's obstacle density.
    RandomMap,
    Save,
    SaveAs,
    /// `P`: save the current parameters as a preset (asks for the path).
    SavePreset,
    /// `O`: open the preset picker.
    OpenPresets,
    /// Move the picker's selection by this many rows.
    PickerMove(i32),
    /// `Enter` in the picker: load the chosen preset.
    PickerChoose,
    /// Scroll the help overlay by this many rows.
    HelpScroll(i32),
    /// The pty tests' panic (see `App::enable_test_panic`); never produced otherwise.
    TestPanic,
    Pointer(Pointer),
    /// Typing into the prompt.
    PromptChar(char),
    PromptBackspace,
    PromptSubmit,
    Cancel,
    /// An answer to the question on the status line (`y`, `n`, `w`).
    Answer(char),
    /// `q`: quit, asking first when the map has unsaved edits.
    Quit,
    /// Ctrl-C: quit now.
    ForceQuit,
    /// A signal (SIGTERM, SIGHUP, SIGINT) of this number: quit now.
    Terminated(i32),
    Resize(u16, u16),
    PresetChanged(Result<Preset, PresetError>),
    PresetRemoved,
    MapChanged(Result<crate::grid::Map, crate::grid::MapError>),
    MapRemoved,
}

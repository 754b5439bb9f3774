//! What can happen to the workbench. The loop receives [`Event`]s; a key becomes a
//! [`Command`] through the keymap; a mouse event, a tick, a file change, a finished save
//! or a background job's report is an [`Action`] of its own, and so is every change made
//! from outside (a setting of `antlab render`, a user's keymap, work done at once for a
//! test). [`crate::tui::App::update`] applies one action at a time.

pub use super::command::{Answer, Command};
use super::jobs::JobEvent;
use super::keymap::Keymap;
use super::mode::{Listing, SaveError};
pub use super::overlay::Overlay;
use super::overlay::Overlays;
use crate::colony::Grain;
use crate::fsio::SourceError;
use crate::grid::{Map, Scenario};
use crate::preset::Preset;
use crate::preset::watch::WatchEvent;
use ratatui::crossterm::event::{KeyEvent, MouseEvent};
use std::path::PathBuf;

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

/// What a [`Action::FilesWritten`] report is for (how it is told).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Written {
    /// A tuning log beside the preset just saved, with this many changes.
    TuningLog {
        changes: usize,
    },
    Export,
    /// S and T as a problem line of a MovingAI map's `.scen`, the problem's 0-based index.
    Scenario {
        index: usize,
    },
}

/// A setting of the workbench made from outside the keys: by the command line, a user's
/// configuration, `antlab render` or a test.
#[derive(Clone, Debug, PartialEq)]
pub enum Setting {
    /// The keys from now on (the defaults with a user's `keys.ron`).
    Keymap(Box<Keymap>),
    /// Where the export key writes.
    ExportDir(PathBuf),
    /// The panic key panics (the pty tests of the panic hook).
    TestPanic,
    /// Colour on or off.
    Color(bool),
    /// False for a frame printed by `antlab render`: no key hints.
    Interactive(bool),
    /// Exactly these overlays on.
    Overlays(Overlays),
}

/// Colony work done at once ([`Action::AtOnce`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtOnce {
    /// To the end of the run (and say how it ended).
    ToEnd,
    /// This many grains, fewer when the run ends first ([`Grain::Run`]: to the end).
    Steps(Grain, usize),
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
    /// Run the colony at once, outside the frame budget: for tests, scripts and `antlab
    /// render`, never the interactive loop.
    AtOnce(AtOnce),
    /// A setting from outside the keys.
    Set(Setting),
    /// A problem to show on the status line (a warning of the loop or the command line).
    Warn(String),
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
        purpose: Written,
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
    /// What file work run off the loop's thread reported (see `Host::io`).
    Io(Box<Action>),
}

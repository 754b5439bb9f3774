//! The workbench's modal state as one value: normal or edit mode, or one pop-up over one of
//! them (the help, a prompt, a question, a list). Two pop-ups at once cannot be written
//! down; which keys act follows from the mode alone (`keymap::Scope::of`), and so do the
//! hints on the status line.

use crate::grid::{Map, Pos, Scenario};
use std::path::PathBuf;

/// The mode under a pop-up, where closing it returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Base {
    #[default]
    Normal,
    Edit,
}

#[derive(Clone, Debug, PartialEq, Default)]
pub enum Mode {
    #[default]
    Normal,
    /// Editing the map: the cursor, obstacles, S and T, the mouse paints.
    Edit,
    /// The key list; `scroll` is its first row shown when it does not fit.
    Help { scroll: u16, back: Base },
    /// A line typed on the status line.
    Prompt { prompt: Prompt, back: Base },
    /// A question on the status line waiting for an answer.
    Question { question: Question, back: Base },
    /// A list to choose from (or to read: the messages).
    Picker { picker: Picker, back: Base },
    /// The verdict of B against A over many seeds (the table of [`crate::tui::verdict`]).
    Verdict { back: Base },
    /// The landscape of two parameters (the view of [`crate::tui::model::landscape`]).
    Landscape { back: Base },
}

impl Mode {
    /// Normal or edit mode, under any pop-up.
    pub fn base(&self) -> Base {
        match self {
            Mode::Normal => Base::Normal,
            Mode::Edit => Base::Edit,
            Mode::Help { back, .. }
            | Mode::Prompt { back, .. }
            | Mode::Question { back, .. }
            | Mode::Picker { back, .. }
            | Mode::Verdict { back }
            | Mode::Landscape { back } => *back,
        }
    }

    /// The mode of a base.
    pub fn of(base: Base) -> Mode {
        match base {
            Base::Normal => Mode::Normal,
            Base::Edit => Mode::Edit,
        }
    }

    /// True while the map is being edited (with or without a pop-up over it).
    pub fn is_editing(&self) -> bool {
        self.base() == Base::Edit
    }

    pub fn is_popup(&self) -> bool {
        !matches!(self, Mode::Normal | Mode::Edit)
    }

    pub fn prompt(&self) -> Option<&Prompt> {
        match self {
            Mode::Prompt { prompt, .. } => Some(prompt),
            _ => None,
        }
    }

    pub fn question(&self) -> Option<&Question> {
        match self {
            Mode::Question { question, .. } => Some(question),
            _ => None,
        }
    }

    pub fn picker(&self) -> Option<&Picker> {
        match self {
            Mode::Picker { picker, .. } => Some(picker),
            _ => None,
        }
    }

    /// The help's scroll, when the help is open.
    pub fn help_scroll(&self) -> Option<u16> {
        match self {
            Mode::Help { scroll, .. } => Some(*scroll),
            _ => None,
        }
    }
}

/// What a line typed on the status line is for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PromptKind {
    /// A value for the parameter of this name.
    Param(&'static str),
    SaveAs,
    /// `ROWSxCOLS` of a new empty map.
    NewMap,
    /// Obstacle density of a random map.
    RandomMap,
    /// Where to save the current parameters as a preset.
    SavePreset,
    /// A map file to open.
    OpenMap,
    /// How many seeds the verdict runs.
    VerdictSeeds,
    /// How many seeds each landscape cell runs.
    LandscapeSeeds,
    /// The iteration to go to in the run.
    GoToIteration,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Prompt {
    pub kind: PromptKind,
    pub text: String,
}

/// A map waiting to replace the current one once the user agrees to lose the edits.
#[derive(Clone, Debug, PartialEq)]
pub struct NewMap {
    pub map: Map,
    pub path: PathBuf,
    pub start: Option<Pos>,
    pub target: Option<Pos>,
}

/// A question on the status line.
#[derive(Clone, Debug, PartialEq)]
pub enum Question {
    /// Quit with unsaved map edits? (yes quit, save first, no stay)
    Quit,
    /// The map file changed on disk while the map has unsaved edits: reload it?
    ReloadMap(Box<Map>),
    /// Replace this existing file with the map?
    ReplaceMapFile(PathBuf),
    /// Replace this existing file with the preset?
    ReplacePresetFile(PathBuf),
    /// Replace the tuning log beside the preset (saved to `preset`, replacing a file there
    /// when `replace`) with this session's?
    ReplaceTuningLog {
        preset: PathBuf,
        log: PathBuf,
        replace: bool,
    },
    /// The map is to be saved to `path` (replacing a file there when `replace`, then
    /// quitting when `then_quit`) in a format that cannot hold S and T (MovingAI): how to
    /// keep them?
    EndpointsFormat {
        path: PathBuf,
        replace: bool,
        then_quit: bool,
    },
    /// Open another map, losing the unsaved edits?
    DiscardEdits(Box<NewMap>),
}

/// One preset the preset picker offers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PresetEntry {
    /// A preset compiled into the binary ([`crate::preset::builtin::BUILTIN`]).
    Shipped(&'static str),
    /// A `*.ron` file found in a `presets/` directory.
    File(PathBuf),
}

impl PresetEntry {
    pub fn label(&self) -> String {
        match self {
            PresetEntry::Shipped(name) => format!("{name} (shipped)"),
            PresetEntry::File(path) => path.display().to_string(),
        }
    }
}

/// One row of the map picker.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MapEntry {
    /// Type a path instead.
    Typed,
    File(PathBuf),
}

impl MapEntry {
    pub fn label(&self) -> String {
        match self {
            MapEntry::Typed => "type a path…".into(),
            MapEntry::File(path) => path.display().to_string(),
        }
    }
}

/// What a list holds, and what choosing a row does.
#[derive(Clone, Debug, PartialEq)]
pub enum PickerKind {
    Presets(Vec<PresetEntry>),
    Maps(Vec<MapEntry>),
    /// The problems of a MovingAI `.scen` file for the map just loaded.
    Problems {
        map: Box<Map>,
        path: PathBuf,
        problems: Vec<Scenario>,
    },
    /// The messages shown so far (read only).
    Messages(Vec<String>),
    /// The tuning log's rows, oldest first (read only).
    TuningLog(Vec<String>),
    /// The second parameter of a landscape of `first`.
    LandscapeSecond {
        first: &'static str,
        choices: Vec<&'static str>,
    },
}

/// A list pop-up: its rows and which one is chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct Picker {
    pub kind: PickerKind,
    pub selected: usize,
}

impl Picker {
    pub fn len(&self) -> usize {
        match &self.kind {
            PickerKind::Presets(e) => e.len(),
            PickerKind::Maps(e) => e.len(),
            PickerKind::Problems { problems, .. } => problems.len(),
            PickerKind::Messages(m) | PickerKind::TuningLog(m) => m.len(),
            PickerKind::LandscapeSecond { choices, .. } => choices.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether choosing a row does something (the messages and the tuning log are only
    /// read).
    pub fn chooses(&self) -> bool {
        !matches!(
            self.kind,
            PickerKind::Messages(_) | PickerKind::TuningLog(_)
        )
    }

    /// The rows as shown.
    pub fn labels(&self) -> Vec<String> {
        match &self.kind {
            PickerKind::Presets(e) => e.iter().map(PresetEntry::label).collect(),
            PickerKind::Maps(e) => e.iter().map(MapEntry::label).collect(),
            PickerKind::Problems { problems, .. } => problems
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    format!(
                        "{i:>4}  S {} → T {}  optimal {}",
                        s.start, s.goal, s.optimal_text
                    )
                })
                .collect(),
            PickerKind::Messages(m) | PickerKind::TuningLog(m) => m.clone(),
            PickerKind::LandscapeSecond { first, choices } => {
                choices.iter().map(|c| format!("{first} × {c}")).collect()
            }
        }
    }

    /// The pop-up's title (its keys are on the status line).
    pub fn title(&self) -> &'static str {
        match &self.kind {
            PickerKind::Presets(_) => "load a preset",
            PickerKind::Maps(_) => "open a map",
            PickerKind::Problems { .. } => "choose a problem of the .scen file",
            PickerKind::Messages(_) => "messages, newest first",
            PickerKind::TuningLog(_) => "tuning log, oldest first (P saves it beside the preset)",
            PickerKind::LandscapeSecond { .. } => "landscape: the second parameter",
        }
    }
}

/// What a directory listing found, for a picker to open with.
#[derive(Clone, Debug, PartialEq)]
pub enum Listing {
    Presets {
        entries: Vec<PresetEntry>,
        /// The loaded preset's row.
        current: Option<usize>,
    },
    Maps {
        entries: Vec<MapEntry>,
        current: Option<usize>,
    },
}

/// Why a save wrote nothing.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SaveError {
    /// Another file is there and replacing it was not agreed to.
    Exists,
    /// The path names a directory.
    IsDirectory,
    /// The preset's tuning log is already beside it (this path) and replacing it was not
    /// agreed to.
    LogExists(PathBuf),
    Io(String),
}

impl std::fmt::Display for SaveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SaveError::Exists => write!(f, "a file is already there"),
            SaveError::IsDirectory => write!(f, "is a directory (type a file name)"),
            SaveError::LogExists(log) => {
                write!(f, "its tuning log {} is already there", log.display())
            }
            SaveError::Io(e) => write!(f, "{e}"),
        }
    }
}

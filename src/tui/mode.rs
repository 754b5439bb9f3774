//! The workbench's modal state as one value: normal or edit mode, or one pop-up over one of
//! them (the help, a prompt, a question, a list). Two pop-ups at once cannot be written
//! down; which keys act follows from the mode alone (`keymap::Scope::of`), and so do the
//! hints on the status line.

use crate::grid::{Map, Pos, Scenario};
use crate::tui::layout::{list_popup, wrap_whole};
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
    /// Every action by name, filtered by what is typed (`:`).
    Palette { palette: Palette, back: Base },
    /// The landscape of two parameters (the view of [`crate::tui::model::landscape`]).
    Landscape { back: Base },
}

/// The palette's state (see [`crate::tui::palette`]): what is typed, and the chosen row
/// among the actions it matches.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Palette {
    pub query: String,
    pub selected: usize,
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
            | Mode::Palette { back, .. }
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
    /// A preset file to load.
    OpenPreset,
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
    /// Type a path instead.
    Typed,
    /// A preset compiled into the binary ([`crate::preset::builtin::BUILTIN`]).
    Shipped(&'static str),
    /// A `*.ron` file found in a `presets/` directory.
    File(PathBuf),
}

impl PresetEntry {
    pub fn label(&self) -> String {
        match self {
            PresetEntry::Typed => "type a path…".into(),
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

/// A list pop-up: its rows, which one is chosen (an index into all of them), the filter
/// typed so far.
#[derive(Clone, Debug, PartialEq)]
pub struct Picker {
    pub kind: PickerKind,
    pub selected: usize,
    pub filter: String,
}

impl Picker {
    pub fn new(kind: PickerKind, selected: usize) -> Picker {
        let mut p = Picker {
            kind,
            selected: 0,
            filter: String::new(),
        };
        p.selected = selected.min(p.len().saturating_sub(1));
        p
    }

    /// The rows shown, as indices into all of them, in the order shown: those whose text
    /// holds the filter (any case); a filter `<N`, `>N` (or `<=`, `>=`) keeps the problems
    /// whose optimal length is so; a filter of digits only filters nothing (it is a row
    /// number to jump to). A length filter orders its problems by optimal length.
    pub fn rows(&self) -> Vec<usize> {
        let labels = self.labels();
        let filter = self.filter.trim().to_lowercase();
        let optimal = |i: usize| match &self.kind {
            PickerKind::Problems { problems, .. } => problems.get(i).map(|s| s.optimal),
            _ => None,
        };
        let bound = length_filter(&filter);
        let mut rows: Vec<usize> = (0..labels.len())
            .filter(|&i| match &bound {
                Some(keep) => optimal(i).is_some_and(keep),
                None if filter.chars().all(|c| c.is_ascii_digit()) => true,
                None => labels[i].to_lowercase().contains(&filter),
            })
            .collect();
        // A length filter shows its problems by optimal length.
        if bound.is_some() {
            rows.sort_by(|&a, &b| {
                optimal(a)
                    .partial_cmp(&optimal(b))
                    .unwrap_or(std::cmp::Ordering::Equal)
                    .then(a.cmp(&b))
            });
        }
        rows
    }

    /// Where the chosen row stands among the rows shown (None: filtered out).
    pub fn position(&self) -> Option<usize> {
        self.rows().iter().position(|&i| i == self.selected)
    }

    /// Moves the choice `delta` rows shown (clamped to the first and the last shown).
    pub fn step(&mut self, delta: i64) {
        let rows = self.rows();
        if rows.is_empty() {
            return;
        }
        let at = self.position().unwrap_or(0) as i64;
        let to = (at + delta).clamp(0, rows.len() as i64 - 1) as usize;
        self.selected = rows[to];
    }

    /// The filter is now `filter`: a row number jumps there, else the choice stays if it
    /// is still shown, or goes to the first row shown.
    pub fn set_filter(&mut self, filter: String) {
        self.filter = filter;
        let f = self.filter.trim();
        if !f.is_empty() && f.chars().all(|c| c.is_ascii_digit()) {
            if let Ok(n) = f.parse::<usize>() {
                self.selected = n.min(self.len().saturating_sub(1));
            }
            return;
        }
        if self.position().is_none() {
            self.selected = self.rows().first().copied().unwrap_or(0);
        }
    }

    /// The messages and the tuning log wrap their rows (they are read whole).
    pub fn wraps(&self) -> bool {
        matches!(
            self.kind,
            PickerKind::Messages(_) | PickerKind::TuningLog(_)
        )
    }

    /// The title with what shapes the list: the filter typed, the sort.
    pub fn title_with_filter(&self) -> String {
        let mut t = format!(" {} ", self.title());
        if length_filter(&self.filter.trim().to_lowercase()).is_some() {
            t.push_str("· by length ");
        }
        if self.filter.is_empty() && matches!(self.kind, PickerKind::Problems { .. }) {
            t.push_str("· type: filter, N: row N, >N <N: by length ");
        }
        if !self.filter.is_empty() {
            let shown = self.rows().len();
            t.push_str(&format!("· “{}” {shown}/{} ", self.filter, self.len()));
        }
        t
    }

    /// Where the pop-up stands on a terminal of `area`: as wide as its widest row, as high
    /// as its rows (wrapped ones as many lines as they take), within the screen.
    pub fn popup(&self, area: ratatui::layout::Rect) -> ratatui::layout::Rect {
        let labels = self.labels();
        let rows = self.rows();
        let title = self.title_with_filter();
        // As wide as all its rows, so the pop-up keeps its width while the filter changes.
        let widest = labels
            .iter()
            .map(|l| l.chars().count())
            .chain([title.chars().count()])
            .max()
            .unwrap_or(0) as u16;
        let popup = list_popup(area, widest, rows.len().max(1));
        if !self.wraps() {
            return popup;
        }
        let room = (popup.width as usize).saturating_sub(4);
        let lines = rows
            .iter()
            .map(|&i| wrap_whole(&labels[i], room).len().max(1))
            .sum::<usize>();
        list_popup(area, widest, lines)
    }

    /// Rows one page of the pop-up shows on a terminal of `area` (PgDn moves by it).
    pub fn page(&self, area: ratatui::layout::Rect) -> usize {
        (self.popup(area).height as usize).saturating_sub(2).max(1)
    }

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
            PickerKind::Problems { .. } => "choose a problem of the .scen files",
            PickerKind::Messages(_) => "messages, newest first",
            PickerKind::TuningLog(_) => "tuning log, oldest first (P saves it beside the preset)",
            PickerKind::LandscapeSecond { .. } => "landscape: the second parameter",
        }
    }
}

/// A filter of the optimal length: `<N`, `<=N`, `>N`, `>=N`.
fn length_filter(filter: &str) -> Option<impl Fn(f64) -> bool> {
    let (op, rest) = ["<=", ">=", "<", ">"]
        .iter()
        .find_map(|op| filter.strip_prefix(op).map(|r| (*op, r)))?;
    let n: f64 = rest.trim().parse().ok()?;
    Some(move |v: f64| match op {
        "<=" => v <= n,
        ">=" => v >= n,
        "<" => v < n,
        _ => v > n,
    })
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

//! What the interface shows, apart from the domain: overlays, the selected parameter, the
//! mode (editing, a prompt, a question), the map viewport, speed and the status message.
//! The mouse's hit-test rectangles are not stored here: they come from
//! [`crate::tui::view::layout`], a pure function of the terminal size kept in [`Ui::size`].

use super::action::{Overlay, Speed};
use crate::grid::Pos;
use crate::search::Algo;

/// Which overlays are on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Overlays {
    pub heat: bool,
    pub best: bool,
    pub iteration_best: bool,
    pub ants: bool,
    pub candidates: bool,
    /// The baseline whose path is drawn, if any.
    pub baseline: Option<Algo>,
}

impl Default for Overlays {
    fn default() -> Self {
        Overlays {
            heat: false,
            best: true,
            iteration_best: false,
            ants: true,
            candidates: true,
            baseline: None,
        }
    }
}

impl Overlays {
    pub fn is_on(&self, o: Overlay) -> bool {
        match o {
            Overlay::Heat => self.heat,
            Overlay::Best => self.best,
            Overlay::IterationBest => self.iteration_best,
            Overlay::Ants => self.ants,
            Overlay::Candidates => self.candidates,
        }
    }

    pub fn toggle(&mut self, o: Overlay) -> bool {
        let slot = match o {
            Overlay::Heat => &mut self.heat,
            Overlay::Best => &mut self.best,
            Overlay::IterationBest => &mut self.iteration_best,
            Overlay::Ants => &mut self.ants,
            Overlay::Candidates => &mut self.candidates,
        };
        *slot = !*slot;
        *slot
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
}

/// One preset the picker offers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PresetEntry {
    /// A preset compiled into the binary ([`crate::preset::builtin::BUILTIN`]).
    Shipped(&'static str),
    /// A `*.ron` file found in a `presets/` directory.
    File(std::path::PathBuf),
}

impl PresetEntry {
    pub fn label(&self) -> String {
        match self {
            PresetEntry::Shipped(name) => format!("{name} (shipped)"),
            PresetEntry::File(path) => path.display().to_string(),
        }
    }
}

/// The preset picker (`O`): what it lists and which row is chosen.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Picker {
    pub entries: Vec<PresetEntry>,
    pub selected: usize,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Prompt {
    pub kind: PromptKind,
    pub text: String,
}

/// A question on the status line waiting for an answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Question {
    /// Quit with unsaved map edits? (y quit, w save and quit, n stay)
    Quit,
    /// The map file changed on disk while the map has unsaved edits: reload it?
    ReloadMap(Box<crate::grid::Map>),
}

/// The message on the status line and whether it reports a problem.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Message {
    pub text: String,
    pub error: bool,
}

/// The map's editing state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Editor {
    pub on: bool,
    pub cursor: Pos,
    /// The left button erases instead of painting (`E`).
    pub eraser: bool,
    /// The last cell of a mouse drag (for the Bresenham line to the next one) and whether
    /// the drag erases.
    pub drag: Option<(Pos, bool)>,
}

/// Which part of the map is on screen: the top-left cell shown, and the zoom.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct View {
    pub row: usize,
    pub col: usize,
    /// One character per cell instead of two.
    pub zoomed_out: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Ui {
    pub overlays: Overlays,
    /// Index into [`crate::colony::Config::NAMES`].
    pub selected: usize,
    pub editor: Editor,
    pub view: View,
    pub prompt: Option<Prompt>,
    pub question: Option<Question>,
    pub help: bool,
    /// The first row of the help shown when it does not fit the terminal.
    pub help_scroll: u16,
    pub picker: Option<Picker>,
    pub running: bool,
    /// `N` was pressed: run at full speed until the run ends.
    pub to_end: bool,
    /// Index into [`Speed::LEVELS`].
    pub speed: usize,
    pub message: Message,
    /// The terminal size (columns, rows); layouts and hit-tests derive from it.
    pub size: (u16, u16),
    /// Colour on (off with NO_COLOR): glyphs carry all meaning, colour only helps.
    pub color: bool,
    pub quit: bool,
}

impl Ui {
    pub fn new(start: Pos) -> Ui {
        Ui {
            overlays: Overlays::default(),
            selected: 0,
            editor: Editor {
                on: false,
                cursor: start,
                eraser: false,
                drag: None,
            },
            view: View::default(),
            prompt: None,
            question: None,
            help: false,
            help_scroll: 0,
            picker: None,
            running: false,
            to_end: false,
            speed: Speed::DEFAULT_LEVEL,
            message: Message::default(),
            size: (120, 40),
            color: true,
            quit: false,
        }
    }

    pub fn speed(&self) -> Speed {
        if self.to_end {
            Speed::Max
        } else {
            Speed::LEVELS[self.speed.min(Speed::LEVELS.len() - 1)]
        }
    }

    pub fn say(&mut self, text: impl Into<String>) {
        self.message = Message {
            text: text.into(),
            error: false,
        };
    }

    pub fn warn(&mut self, text: impl Into<String>) {
        self.message = Message {
            text: text.into(),
            error: true,
        };
    }
}

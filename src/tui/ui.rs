//! What the interface shows, apart from the domain: the mode, overlays, the selected
//! parameter, the map cursor and viewport, speed, the messages, the background jobs. The
//! mouse's hit-test rectangles are not stored here: they come from
//! [`crate::tui::layout`], a pure function of the terminal size kept in [`Ui::size`].

use super::action::{Overlay, Speed};
use super::jobs::Running;
use super::mode::Mode;
use crate::grid::Pos;
use crate::search::Algo;
use std::collections::VecDeque;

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

    /// Every overlay off (what `antlab render` starts from).
    pub fn none() -> Overlays {
        Overlays {
            heat: false,
            best: false,
            iteration_best: false,
            ants: false,
            candidates: false,
            baseline: None,
        }
    }
}

/// The message on the status line and whether it reports a problem.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Message {
    pub text: String,
    pub error: bool,
}

/// The map editor's tools (edit mode itself is [`Mode::Edit`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Editor {
    pub cursor: Pos,
    /// The left button erases instead of painting.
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

/// Whether the colony runs by itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Run {
    #[default]
    Paused,
    Running,
    /// Running at full speed until the run ends.
    ToEnd,
}

/// Messages kept for the message list.
pub const HISTORY: usize = 200;

#[derive(Clone, Debug, PartialEq)]
pub struct Ui {
    pub mode: Mode,
    pub overlays: Overlays,
    /// Index into the parameter list.
    pub selected: usize,
    pub editor: Editor,
    pub view: View,
    pub run: Run,
    /// Index into [`Speed::LEVELS`].
    pub speed: usize,
    pub message: Message,
    /// Earlier messages, newest first.
    pub history: VecDeque<Message>,
    /// The background jobs waiting to report.
    pub jobs: Vec<Running>,
    /// The terminal size (columns, rows); layouts and hit-tests derive from it.
    pub size: (u16, u16),
    /// Colour on (off with NO_COLOR): glyphs carry all meaning, colour only helps.
    pub color: bool,
    /// False for a frame printed by `antlab render`: no key hints.
    pub interactive: bool,
    /// The mouse is captured (clicks paint); off, the terminal selects text.
    pub mouse: bool,
    pub quit: bool,
}

impl Ui {
    pub fn new(start: Pos) -> Ui {
        Ui {
            mode: Mode::Normal,
            overlays: Overlays::default(),
            selected: 0,
            editor: Editor {
                cursor: start,
                eraser: false,
                drag: None,
            },
            view: View::default(),
            run: Run::Paused,
            speed: Speed::DEFAULT_LEVEL,
            message: Message::default(),
            history: VecDeque::new(),
            jobs: Vec::new(),
            size: (120, 40),
            color: true,
            interactive: true,
            mouse: true,
            quit: false,
        }
    }

    pub fn speed(&self) -> Speed {
        if self.run == Run::ToEnd {
            Speed::Max
        } else {
            Speed::LEVELS[self.speed.min(Speed::LEVELS.len() - 1)]
        }
    }

    pub fn running(&self) -> bool {
        self.run != Run::Paused
    }

    pub fn say(&mut self, text: impl Into<String>) {
        self.show(Message {
            text: text.into(),
            error: false,
        });
    }

    pub fn warn(&mut self, text: impl Into<String>) {
        self.show(Message {
            text: text.into(),
            error: true,
        });
    }

    fn show(&mut self, m: Message) {
        if m == self.message {
            return;
        }
        let old = std::mem::replace(&mut self.message, m);
        if !old.text.is_empty() {
            self.history.push_front(old);
            self.history.truncate(HISTORY);
        }
    }
}

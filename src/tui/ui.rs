//! What the interface shows, apart from the domain: the mode and its pop-ups, overlays, the
//! selected parameter, the map cursor and viewport, whether and how fast the colony runs,
//! the messages, the background jobs. The mouse's hit-test rectangles are not stored here:
//! they come from [`crate::tui::layout`], a pure function of the terminal size kept in
//! [`Ui::size`]. Every change of the workbench reaches this through
//! [`crate::tui::App::update`]: directly for what is only the interface's (a pop-up, an
//! overlay, the speed), through a component's [`crate::tui::ctx::Ctx`] for its messages.

use super::action::Speed;
use super::jobs::Running;
use super::mode::{Mode, Picker, PickerKind, Prompt, PromptKind, Question};
use super::model::inspector::Inspect;
pub use super::overlay::{Overlay, Overlays};
pub use super::viewport::View;
use crate::grid::Pos;
use std::collections::VecDeque;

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
    /// What the drawn colours look like (`dark`, `light`, `mono`, or theme.ron's); off
    /// colour draws as `mono`.
    pub theme: super::theme::Theme,
    /// False for a frame printed by `antlab render`: no key hints.
    pub interactive: bool,
    /// The mouse is captured (clicks paint); off, the terminal selects text.
    pub mouse: bool,
    /// The inspector, when open (over the map; the keys act as without it).
    pub inspect: Option<Inspect>,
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
            theme: super::theme::Theme::dark(),
            interactive: true,
            mouse: true,
            inspect: None,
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

    /// The run restarted: a run to the end goes on at the chosen speed.
    pub fn run_restarted(&mut self) {
        if self.run == Run::ToEnd {
            self.run = Run::Running;
        }
    }

    pub fn change_speed(&mut self, delta: i32) {
        let last = Speed::LEVELS.len() as i32 - 1;
        if self.run == Run::ToEnd {
            self.run = Run::Running;
        }
        self.speed = (self.speed as i32 + delta).clamp(0, last) as usize;
        self.say(format!("speed {}", self.speed().label()));
    }

    pub fn toggle_overlay(&mut self, o: Overlay) {
        let on = self.overlays.toggle(o);
        let name = match o {
            Overlay::Heat => "pheromone heat",
            Overlay::Best => "best path",
            Overlay::IterationBest => "iteration's best path",
            Overlay::Ants => "ants",
            Overlay::Candidates => "candidates",
        };
        self.say(format!("{name} {}", if on { "shown" } else { "hidden" }));
    }

    // ----- pop-ups --------------------------------------------------------------------

    /// Back to normal or edit mode, whichever is under the pop-up.
    pub fn close_popup(&mut self) {
        self.mode = Mode::of(self.mode.base());
    }

    pub fn open_help(&mut self) {
        self.mode = Mode::Help {
            scroll: 0,
            back: self.mode.base(),
        };
    }

    /// Scrolls the help by `delta` rows, no further than `max`.
    pub fn scroll_help(&mut self, delta: i32, max: u16) {
        if let Mode::Help { scroll, .. } = &mut self.mode {
            *scroll = (*scroll as i32 + delta).clamp(0, max as i32) as u16;
        }
    }

    /// A line to type on the status line, prefilled with `text`.
    pub fn open_prompt(&mut self, kind: PromptKind, text: &str) {
        self.mode = Mode::Prompt {
            prompt: Prompt {
                kind,
                text: text.to_string(),
            },
            back: self.mode.base(),
        };
    }

    /// The prompt's text as typed: a character more, one less, or none.
    pub fn edit_prompt(&mut self, edit: impl FnOnce(&mut String)) {
        if let Mode::Prompt { prompt, .. } = &mut self.mode {
            edit(&mut prompt.text);
        }
    }

    /// Opens a question over the current mode (replacing any other pop-up).
    pub fn ask(&mut self, question: Question) {
        self.mode = Mode::Question {
            question,
            back: self.mode.base(),
        };
    }

    /// Opens a list over the current mode, `selected` chosen (within its rows).
    pub fn open_picker(&mut self, kind: PickerKind, selected: usize) {
        self.mode = Mode::Picker {
            picker: Picker::new(kind, selected),
            back: self.mode.base(),
        };
    }

    /// Moves the list's choice `delta` rows (among those shown).
    pub fn move_picker(&mut self, delta: i32) {
        if let Mode::Picker { picker, .. } = &mut self.mode {
            picker.step(delta as i64);
        }
    }

    /// Moves the list's choice by `pages` of the rows its pop-up shows at this size.
    pub fn page_picker(&mut self, pages: i32) {
        let (w, h) = self.size;
        if let Mode::Picker { picker, .. } = &mut self.mode {
            let page = picker.page(ratatui::layout::Rect::new(0, 0, w, h));
            picker.step(pages as i64 * page as i64);
        }
    }

    /// Changes the list's filter with `edit` (a character typed, one deleted).
    pub fn edit_filter(&mut self, edit: impl FnOnce(&mut String)) {
        if let Mode::Picker { picker, .. } = &mut self.mode {
            let mut f = picker.filter.clone();
            edit(&mut f);
            picker.set_filter(f);
        }
    }

    /// The messages shown so far, newest first, as a list to read.
    pub fn open_messages(&mut self) {
        let mut all = vec![self.message.text.clone()];
        all.extend(self.history.iter().map(|m| m.text.clone()));
        all.retain(|m| !m.is_empty());
        self.open_picker(PickerKind::Messages(all), 0);
    }

    pub fn show_verdict(&mut self) {
        self.mode = Mode::Verdict {
            back: self.mode.base(),
        };
    }

    pub fn show_landscape(&mut self) {
        self.mode = Mode::Landscape {
            back: self.mode.base(),
        };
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

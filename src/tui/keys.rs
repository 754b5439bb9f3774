//! Keys and mouse events → actions. The real loop and the end-to-end tests both go through
//! [`App::handle`], so what a test presses is what a user presses.

use super::action::{Action, Overlay, Pointer};
use super::app::App;
use super::event::{Event, WatchEvent};
use crate::colony::{Grain, Variant};
use ratatui::crossterm::event::{
    KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};

impl App {
    /// Handles one event of the loop: maps it to an action and applies it.
    pub fn handle(&mut self, event: Event) {
        let action = match event {
            Event::Tick => Some(Action::Tick),
            Event::Key(k) => key_action(self, k),
            Event::Mouse(m) => mouse_action(m),
            Event::Resize(w, h) => Some(Action::Resize(w, h)),
            Event::File(f) => Some(match f {
                WatchEvent::Preset(r) => Action::PresetChanged(r),
                WatchEvent::PresetRemoved => Action::PresetRemoved,
                WatchEvent::Map(r) => Action::MapChanged(r),
                WatchEvent::MapRemoved => Action::MapRemoved,
            }),
            Event::Signal(n) => Some(Action::Terminated(n)),
        };
        if let Some(a) = action {
            self.update(a);
        }
    }

    /// Presses one key (for tests and scripts): the same path as a real key press.
    pub fn press(&mut self, code: KeyCode) {
        self.handle(Event::Key(KeyEvent::new(code, KeyModifiers::NONE)));
    }

    /// Types a string key by key.
    pub fn type_str(&mut self, s: &str) {
        for c in s.chars() {
            self.press(KeyCode::Char(c));
        }
    }
}

/// The action of a key in the app's current mode: a question, a prompt, the help, edit
/// mode or normal mode, in that order of precedence.
pub fn key_action(app: &App, k: KeyEvent) -> Option<Action> {
    if k.kind == KeyEventKind::Release {
        return None;
    }
    let ctrl = k.modifiers.contains(KeyModifiers::CONTROL);
    if ctrl && matches!(k.code, KeyCode::Char('c')) {
        return Some(Action::ForceQuit);
    }
    if app.test_panic && k.code == KeyCode::Char('!') {
        return Some(Action::TestPanic);
    }
    if app.ui.question.is_some() {
        return Some(match k.code {
            KeyCode::Char(c) => Action::Answer(c.to_ascii_lowercase()),
            KeyCode::Esc => Action::Cancel,
            _ => return None,
        });
    }
    if app.ui.prompt.is_some() {
        return Some(match k.code {
            KeyCode::Enter => Action::PromptSubmit,
            KeyCode::Esc => Action::Cancel,
            KeyCode::Backspace => Action::PromptBackspace,
            KeyCode::Char(c) if !ctrl => Action::PromptChar(c),
            _ => return None,
        });
    }
    if app.ui.picker.is_some() {
        return Some(match k.code {
            KeyCode::Up | KeyCode::Char('k') => Action::PickerMove(-1),
            KeyCode::Down | KeyCode::Char('j') => Action::PickerMove(1),
            KeyCode::PageUp => Action::PickerMove(-10),
            KeyCode::PageDown => Action::PickerMove(10),
            KeyCode::Enter => Action::PickerChoose,
            KeyCode::Esc => Action::Cancel,
            _ => return None,
        });
    }
    if app.ui.help {
        return Some(match k.code {
            KeyCode::Char('q') => Action::Quit,
            KeyCode::Up => Action::HelpScroll(-1),
            KeyCode::Down => Action::HelpScroll(1),
            KeyCode::PageUp => Action::HelpScroll(-10),
            KeyCode::PageDown => Action::HelpScroll(10),
            _ => Action::ToggleHelp,
        });
    }
    if let Some(a) = common_key(k) {
        return Some(a);
    }
    if app.ui.editor.on {
        edit_key(k)
    } else {
        normal_key(k)
    }
}

/// Keys that mean the same in every mode.
fn common_key(k: KeyEvent) -> Option<Action> {
    Some(match k.code {
        KeyCode::Char('?') | KeyCode::F(1) => Action::ToggleHelp,
        KeyCode::Char('q') => Action::Quit,
        KeyCode::Char('e') => Action::ToggleEdit,
        KeyCode::Char('w') => Action::Save,
        KeyCode::Char('W') => Action::SaveAs,
        KeyCode::Char('P') => Action::SavePreset,
        KeyCode::Char('O') => Action::OpenPresets,
        KeyCode::Char('z') => Action::Zoom,
        KeyCode::Char('p') => Action::Toggle(Overlay::Heat),
        KeyCode::Char('b') => Action::Toggle(Overlay::Best),
        KeyCode::Char('i') => Action::Toggle(Overlay::IterationBest),
        KeyCode::Char('a') => Action::Toggle(Overlay::Ants),
        KeyCode::Char('c') => Action::Toggle(Overlay::Candidates),
        KeyCode::Char('o') => Action::CycleBaseline,
        KeyCode::PageUp => Action::Scroll(-10, 0),
        KeyCode::PageDown => Action::Scroll(10, 0),
        KeyCode::Esc => Action::Cancel,
        _ => return None,
    })
}

fn normal_key(k: KeyEvent) -> Option<Action> {
    Some(match k.code {
        KeyCode::Char(' ') => Action::ToggleRun,
        KeyCode::Char('.') => Action::Step(Grain::Move),
        KeyCode::Char('m') => Action::Step(Grain::Ant),
        KeyCode::Char('n') => Action::Step(Grain::Iteration),
        KeyCode::Char('N') => Action::RunToEnd,
        KeyCode::Char('r') => Action::Restart,
        KeyCode::Char('R') => Action::RestartNewSeed,
        KeyCode::Char('+') | KeyCode::Char('=') => Action::Faster,
        KeyCode::Char('-') => Action::Slower,
        KeyCode::Char(c @ '1'..='5') => Action::Variant(Variant::ALL[(c as u8 - b'1') as usize]),
        KeyCode::Up => Action::SelectParam(-1),
        KeyCode::Down => Action::SelectParam(1),
        KeyCode::Left => Action::ChangeParam(-1),
        KeyCode::Right => Action::ChangeParam(1),
        KeyCode::Enter => Action::TypeParam,
        KeyCode::Char('H') => Action::Scroll(0, -5),
        KeyCode::Char('L') => Action::Scroll(0, 5),
        KeyCode::Char('K') => Action::Scroll(-5, 0),
        KeyCode::Char('J') => Action::Scroll(5, 0),
        _ => return None,
    })
}

fn edit_key(k: KeyEvent) -> Option<Action> {
    Some(match k.code {
        KeyCode::Up | KeyCode::Char('k') => Action::MoveCursor(-1, 0),
        KeyCode::Down | KeyCode::Char('j') => Action::MoveCursor(1, 0),
        KeyCode::Left | KeyCode::Char('h') => Action::MoveCursor(0, -1),
        KeyCode::Right | KeyCode::Char('l') => Action::MoveCursor(0, 1),
        KeyCode::Char('K') => Action::MoveCursor(-10, 0),
        KeyCode::Char('J') => Action::MoveCursor(10, 0),
        KeyCode::Char('H') => Action::MoveCursor(0, -10),
        KeyCode::Char('L') => Action::MoveCursor(0, 10),
        KeyCode::Char('x') | KeyCode::Char(' ') => Action::ToggleObstacle,
        KeyCode::Char('s') => Action::PutStart,
        KeyCode::Char('t') => Action::PutTarget,
        KeyCode::Char('u') => Action::Undo,
        KeyCode::Char('C') => Action::ClearMap,
        KeyCode::Char('E') => Action::ToggleEraser,
        KeyCode::Char('n') => Action::NewMap,
        KeyCode::Char('g') => Action::RandomMap,
        KeyCode::Enter => Action::ToggleEdit,
        _ => return None,
    })
}

/// The action of a mouse event; where it lands is decided in `update` from the layout.
pub fn mouse_action(m: MouseEvent) -> Option<Action> {
    let erase_mod = m.modifiers.contains(KeyModifiers::SHIFT);
    let (x, y) = (m.column, m.row);
    let p = match m.kind {
        MouseEventKind::Down(b) => Pointer::Down {
            x,
            y,
            erase: erase_mod || b == MouseButton::Right,
        },
        MouseEventKind::Drag(b) => Pointer::Drag {
            x,
            y,
            erase: erase_mod || b == MouseButton::Right,
        },
        MouseEventKind::Up(_) => Pointer::Up,
        MouseEventKind::ScrollDown => Pointer::Scroll { down: true },
        MouseEventKind::ScrollUp => Pointer::Scroll { down: false },
        _ => return None,
    };
    Some(Action::Pointer(p))
}

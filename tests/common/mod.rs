//! Helpers shared by the test modules.

pub mod cli;

use antlab::tui::{App, Event};
use ratatui::crossterm::event::{KeyCode, KeyModifiers, MouseEvent, MouseEventKind};

/// A mouse event at terminal cell (`x`, `y`), no modifier held.
pub fn mouse(kind: MouseEventKind, x: u16, y: u16) -> Event {
    Event::Mouse(MouseEvent {
        kind,
        column: x,
        row: y,
        modifiers: KeyModifiers::NONE,
    })
}

/// Chooses the parameter `name` in the panel with the arrow keys.
pub fn select(a: &mut App, name: &str) {
    let i = antlab::colony::Config::NAMES
        .iter()
        .position(|&n| n == name)
        .expect("a parameter");
    while a.ui.selected != i {
        a.press(KeyCode::Down);
    }
}

/// Types `value` into the parameter `name` with the keys: select it, Enter, replace, Enter.
pub fn type_param(a: &mut App, name: &str, value: &str) {
    select(a, name);
    a.press(KeyCode::Enter);
    for _ in 0..30 {
        a.press(KeyCode::Backspace);
    }
    a.type_str(value);
    a.press(KeyCode::Enter);
}

/// `N`, then frames until the run ends: the interactive path, budget and all.
pub fn run_to_end(a: &mut App) {
    a.press(KeyCode::Char('N'));
    for _ in 0..100_000 {
        if a.colony().is_finished() {
            return;
        }
        a.handle(Event::Tick);
    }
    panic!("the run did not finish");
}

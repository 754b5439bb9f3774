//! Helpers shared by the workbench's test files.

use antlab::tui::Event;
use ratatui::crossterm::event::{KeyModifiers, MouseEvent, MouseEventKind};

/// A mouse event at terminal cell (`x`, `y`), no modifier held.
pub fn mouse(kind: MouseEventKind, x: u16, y: u16) -> Event {
    Event::Mouse(MouseEvent {
        kind,
        column: x,
        row: y,
        modifiers: KeyModifiers::NONE,
    })
}

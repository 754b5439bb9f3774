//! The mouse: a terminal mouse event as the gesture the workbench handles (where it lands
//! is [`crate::tui::App::update`]'s to tell, from the layout the frame is drawn in).

use super::action::Pointer;
use ratatui::crossterm::event::{KeyModifiers, MouseButton, MouseEvent, MouseEventKind};

/// The gesture of a terminal mouse event (None for plain moves).
pub fn pointer_of(m: MouseEvent) -> Option<Pointer> {
    let erase_mod = m.modifiers.contains(KeyModifiers::SHIFT);
    let (x, y) = (m.column, m.row);
    Some(match m.kind {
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
    })
}

//! The mouse: a click selects a parameter or (in edit mode) paints a cell, a drag paints a
//! line, the wheel scrolls. Where a click lands comes from [`crate::tui::layout`], the
//! same rectangles the frame is drawn in.

use super::action::{Command, Pointer};
use super::app::App;
use super::edits::bresenham;
use super::mode::Mode;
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

impl App {
    pub(crate) fn pointer(&mut self, p: Pointer) {
        if !matches!(self.ui.mode, Mode::Normal | Mode::Edit) {
            return;
        }
        let areas = self.areas();
        if areas.too_small {
            return;
        }
        let vp = self.viewport_in(areas.map);
        match p {
            Pointer::Down { x, y, erase } => {
                if let Some(i) = super::layout::param_at(
                    areas.params,
                    self.ui.selected,
                    self.param_count(),
                    x,
                    y,
                ) {
                    self.ui.selected = i;
                    return;
                }
                let Some(cell) = vp.cell_at(x, y) else {
                    return;
                };
                if self.ui.mode != Mode::Edit {
                    self.ui.say(format!(
                        "{cell}: press {} to edit the map, then click and drag to paint",
                        self.key(Command::ToggleEdit)
                    ));
                    return;
                }
                let erase = erase || self.ui.editor.eraser;
                self.remember();
                self.ui.editor.cursor = cell;
                self.set_cell(cell, !erase);
                self.ui.editor.drag = Some((cell, erase));
                self.ui.say(self.cursor_info());
            }
            Pointer::Drag { x, y, .. } => {
                let (Some((last, erase)), Some(cell)) = (self.ui.editor.drag, vp.cell_at(x, y))
                else {
                    return;
                };
                // Drag events skip cells when the mouse moves fast: fill the gap.
                for c in bresenham(last, cell) {
                    self.set_cell(c, !erase);
                }
                self.ui.editor.cursor = cell;
                self.ui.editor.drag = Some((cell, erase));
                self.ui.say(self.cursor_info());
            }
            Pointer::Up => self.ui.editor.drag = None,
            Pointer::Scroll { down } => self.scroll(if down { 3 } else { -3 }, 0),
        }
    }
}

//! Moving around the map: the panel layout for the terminal size, which cells are on
//! screen, scrolling, zoom, keeping the cursor or the moving ant in view.

use super::app::App;
use super::layout::{Areas, Viewport, layout};
use crate::grid::Pos;
use ratatui::layout::Rect;

impl App {
    pub(crate) fn cell_w(&self) -> u16 {
        if self.ui.view.zoomed_out { 1 } else { 2 }
    }

    /// How many parameters the parameter panel lists.
    pub(crate) fn param_count(&self) -> usize {
        crate::colony::registry::PARAMS.len()
    }

    /// The layout of the terminal size the app was last told about.
    pub fn areas(&self) -> Areas {
        let (w, h) = self.ui.size;
        self.areas_in(Rect::new(0, 0, w, h))
    }

    pub fn areas_in(&self, area: Rect) -> Areas {
        layout(
            area,
            self.map.grid.rows(),
            self.map.grid.cols(),
            self.cell_w(),
            self.param_count(),
        )
    }

    /// The viewport of the map panel at `map_area` (origin clamped to the map).
    pub fn viewport_in(&self, map_area: Rect) -> Viewport {
        let g = &self.map.grid;
        Viewport::new(
            map_area,
            self.cell_w(),
            g.rows(),
            g.cols(),
            (self.ui.view.row, self.ui.view.col),
        )
    }

    /// The viewport for the current terminal size.
    pub fn viewport(&self) -> Viewport {
        self.viewport_in(self.areas().map)
    }

    pub(crate) fn scroll(&mut self, dr: i32, dc: i32) {
        let vp = self.viewport();
        let v = &mut self.ui.view;
        v.row = (vp.row as i64 + dr as i64).max(0) as usize;
        v.col = (vp.col as i64 + dc as i64).max(0) as usize;
        self.clamp_view();
    }

    pub(crate) fn zoom(&mut self) {
        self.ui.view.zoomed_out = !self.ui.view.zoomed_out;
        self.clamp_view();
        let c = if self.ui.mode.is_editing() {
            self.ui.editor.cursor
        } else {
            self.start
        };
        self.ensure_visible(c);
        self.ui.say(if self.ui.view.zoomed_out {
            "zoomed out: one character per cell"
        } else {
            "zoomed in: two characters per cell"
        });
    }

    /// Keeps the stored origin inside the map for the current size.
    pub(crate) fn clamp_view(&mut self) {
        let vp = self.viewport();
        self.ui.view.row = vp.row;
        self.ui.view.col = vp.col;
    }

    /// Scrolls so `p` is on screen, with a margin of a few cells when there is room.
    pub(crate) fn ensure_visible(&mut self, p: Pos) {
        let vp = self.viewport();
        if vp.rows == 0 || vp.cols == 0 {
            return;
        }
        let margin = |n: usize| (n / 4).min(3);
        let fit = |origin: usize, len: usize, at: usize| -> usize {
            let m = margin(len);
            if at < origin + m {
                at.saturating_sub(m)
            } else if at + m >= origin + len {
                (at + m + 1).saturating_sub(len)
            } else {
                origin
            }
        };
        self.ui.view.row = fit(vp.row, vp.rows, p.row);
        self.ui.view.col = fit(vp.col, vp.cols, p.col);
        self.clamp_view();
    }

    /// While stepping move by move, the view follows the moving ant.
    pub(crate) fn follow_moving_ant(&mut self) {
        if !self.colony.in_iteration() {
            return;
        }
        let Some(ant) = self
            .colony
            .current_ant()
            .and_then(|i| self.colony.ants().get(i))
        else {
            return;
        };
        let p = self.map.grid.pos(ant.position());
        if !self.viewport().shows(p) {
            self.ensure_visible(p);
        }
    }
}

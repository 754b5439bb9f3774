//! Which part of the map is on screen: the top-left cell shown and the zoom, kept inside
//! the map for the terminal size; scrolling, zoom, keeping a cell in view. The panels'
//! rectangles come from [`super::layout`], a pure function of the sizes, so what is
//! drawn and what the mouse hits are the same cells.

use super::layout::{Areas, Viewport, layout};
use crate::colony::registry::PARAMS;
use crate::grid::{Grid, Pos};
use ratatui::layout::Rect;

/// Which part of the map is on screen: the top-left cell shown, and the zoom.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct View {
    pub row: usize,
    pub col: usize,
    /// One character per cell instead of two.
    pub zoomed_out: bool,
}

impl View {
    /// Characters per cell.
    pub fn cell_w(&self) -> u16 {
        if self.zoomed_out { 1 } else { 2 }
    }

    /// The panels' rectangles in `area` for a map of `grid`'s size.
    pub fn areas_in(&self, area: Rect, grid: &Grid) -> Areas {
        layout(area, grid.rows(), grid.cols(), self.cell_w(), PARAMS.len())
    }

    /// The panels' rectangles on a terminal of `size` (columns, rows).
    pub fn areas(&self, size: (u16, u16), grid: &Grid) -> Areas {
        self.areas_in(Rect::new(0, 0, size.0, size.1), grid)
    }

    /// The viewport of the map panel at `map_area` (origin clamped to the map).
    pub fn viewport_in(&self, map_area: Rect, grid: &Grid) -> Viewport {
        Viewport::new(
            map_area,
            self.cell_w(),
            grid.rows(),
            grid.cols(),
            (self.row, self.col),
        )
    }

    /// The viewport on a terminal of `size`.
    pub fn viewport(&self, size: (u16, u16), grid: &Grid) -> Viewport {
        self.viewport_in(self.areas(size, grid).map, grid)
    }

    pub fn scroll(&mut self, dr: i32, dc: i32, size: (u16, u16), grid: &Grid) {
        let vp = self.viewport(size, grid);
        self.row = (vp.row as i64 + dr as i64).max(0) as usize;
        self.col = (vp.col as i64 + dc as i64).max(0) as usize;
        self.clamp(size, grid);
    }

    /// Keeps the origin inside the map for the terminal size.
    pub fn clamp(&mut self, size: (u16, u16), grid: &Grid) {
        let vp = self.viewport(size, grid);
        self.row = vp.row;
        self.col = vp.col;
    }

    /// Scrolls so `p` is on screen, with a margin of a few cells when there is room.
    pub fn ensure_visible(&mut self, p: Pos, size: (u16, u16), grid: &Grid) {
        let vp = self.viewport(size, grid);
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
        self.row = fit(vp.row, vp.rows, p.row);
        self.col = fit(vp.col, vp.cols, p.col);
        self.clamp(size, grid);
    }

    /// Scrolls so `p` is in the middle of the view (as near as the map's edges allow).
    pub fn centre_on(&mut self, p: Pos, size: (u16, u16), grid: &Grid) {
        let vp = self.viewport(size, grid);
        self.row = p.row.saturating_sub(vp.rows / 2);
        self.col = p.col.saturating_sub(vp.cols / 2);
        self.clamp(size, grid);
    }

    /// Centres the view on S and T together when both fit in it, else on S.
    pub fn centre_on_ends(&mut self, s: Pos, t: Pos, size: (u16, u16), grid: &Grid) {
        let vp = self.viewport(size, grid);
        let fits = s.row.abs_diff(t.row) < vp.rows && s.col.abs_diff(t.col) < vp.cols;
        let at = if fits {
            Pos {
                row: (s.row + t.row) / 2,
                col: (s.col + t.col) / 2,
            }
        } else {
            s
        };
        self.centre_on(at, size, grid);
    }

    /// Scrolls to `p` only when it is off screen (the view follows the moving ant).
    pub fn follow(&mut self, p: Pos, size: (u16, u16), grid: &Grid) {
        if !self.viewport(size, grid).shows(p) {
            self.ensure_visible(p, size, grid);
        }
    }
}

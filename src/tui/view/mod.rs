//! Drawing: a frame is a pure function of the [`App`] (`impl Widget for &App`), one file
//! per panel. The layout and the map's viewport are pure functions of the terminal size
//! and the app, so the mouse hit-tests in `update` use exactly the rectangles drawn.

mod chart;
pub(crate) mod help;
mod legend;
pub mod map;
mod params;
mod picker;
mod stats;
mod status;

pub use params::param_at;

use super::app::App;
use crate::grid::Pos;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::Widget;

/// Below this the workbench says it needs a larger terminal instead of drawing.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;

/// Where each panel goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Areas {
    pub map: Rect,
    pub stats: Rect,
    pub legend: Rect,
    pub chart: Rect,
    pub params: Rect,
    pub status: Rect,
    pub too_small: bool,
}

/// The panels' rectangles for a terminal of `area`, given the map's size in cells and the
/// cell width. Wide terminals get three columns (map | statistics, legend, chart |
/// parameters), narrower ones two (map over chart | statistics, legend, parameters).
pub fn layout(area: Rect, map_rows: usize, map_cols: usize, cell_w: u16) -> Areas {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return Areas {
            too_small: true,
            ..Areas::default()
        };
    }
    let [body, status] = Layout::vertical([Constraint::Fill(1), Constraint::Length(2)]).areas(area);
    let want_w = (map_cols as u32 * cell_w as u32 + 2).min(u16::MAX as u32) as u16;
    let want_h = (map_rows as u32 + 2).min(u16::MAX as u32) as u16;
    let wide = area.width >= 110;
    let (left, middle, params) = if wide {
        let params_w = 40;
        let map_w = want_w.max(40).min(body.width.saturating_sub(params_w + 36));
        let [l, m, p] = Layout::horizontal([
            Constraint::Length(map_w),
            Constraint::Fill(1),
            Constraint::Length(params_w),
        ])
        .areas(body);
        (l, m, Some(p))
    } else {
        let [l, m] = Layout::horizontal([Constraint::Fill(1), Constraint::Length(38)]).areas(body);
        (l, m, None)
    };
    // A map shorter than its column leaves room below it: the statistics go there when
    // the map column is wide (three columns), the chart when it is narrow.
    let room_below = left.height.saturating_sub(want_h);
    let (stats, legend, chart, params, map) = match params {
        Some(p) if room_below >= 14 => {
            let [m, s] =
                Layout::vertical([Constraint::Length(want_h), Constraint::Fill(1)]).areas(left);
            let [c, l] =
                Layout::vertical([Constraint::Fill(1), Constraint::Length(legend::HEIGHT)])
                    .areas(middle);
            (s, l, c, p, m)
        }
        Some(p) => {
            let [s, l, c] = Layout::vertical([
                Constraint::Length(stats::HEIGHT),
                Constraint::Length(legend::HEIGHT),
                Constraint::Fill(1),
            ])
            .areas(middle);
            (s, l, c, p, left)
        }
        None => {
            let chart_h = if room_below >= 10 { room_below } else { 8 };
            let [m, c] =
                Layout::vertical([Constraint::Fill(1), Constraint::Length(chart_h)]).areas(left);
            let [s, l, p] = Layout::vertical([
                Constraint::Length(stats::HEIGHT),
                Constraint::Length(legend::HEIGHT),
                Constraint::Fill(1),
            ])
            .areas(middle);
            (s, l, c, p, m)
        }
    };
    Areas {
        map,
        stats,
        legend,
        chart,
        params,
        status,
        too_small: false,
    }
}

/// Which cells of the map are on screen and where.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// The map panel's inside.
    pub inner: Rect,
    /// Top-left cell shown.
    pub row: usize,
    pub col: usize,
    /// Cells shown (at most the map's).
    pub rows: usize,
    pub cols: usize,
    /// Characters per cell: 2 (square-looking) or 1 (zoomed out).
    pub cell_w: u16,
}

impl Viewport {
    /// The cell under a terminal position, if it is a shown cell.
    pub fn cell_at(&self, x: u16, y: u16) -> Option<Pos> {
        let r = self.inner;
        if x < r.x || y < r.y {
            return None;
        }
        let (dc, dr) = (((x - r.x) / self.cell_w) as usize, (y - r.y) as usize);
        (dr < self.rows && dc < self.cols).then(|| Pos::new(self.row + dr, self.col + dc))
    }

    /// The terminal position of a shown cell's first character.
    pub fn screen_of(&self, p: Pos) -> Option<(u16, u16)> {
        self.shows(p).then(|| {
            (
                self.inner.x + (p.col - self.col) as u16 * self.cell_w,
                self.inner.y + (p.row - self.row) as u16,
            )
        })
    }

    pub fn shows(&self, p: Pos) -> bool {
        p.row >= self.row
            && p.col >= self.col
            && p.row < self.row + self.rows
            && p.col < self.col + self.cols
    }

    /// The largest top-left cell that still fills the panel.
    pub fn max_origin(
        inner: Rect,
        cell_w: u16,
        map_rows: usize,
        map_cols: usize,
    ) -> (usize, usize) {
        let vis_rows = inner.height as usize;
        let vis_cols = (inner.width / cell_w.max(1)) as usize;
        (
            map_rows.saturating_sub(vis_rows),
            map_cols.saturating_sub(vis_cols),
        )
    }
}

impl App {
    pub(crate) fn cell_w(&self) -> u16 {
        if self.ui.view.zoomed_out { 1 } else { 2 }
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
        )
    }

    /// The viewport of the map panel at `map_area` (origin clamped to the map).
    pub fn viewport_in(&self, map_area: Rect) -> Viewport {
        let inner = map::inner(map_area);
        let g = &self.map.grid;
        let cell_w = self.cell_w();
        let (max_r, max_c) = Viewport::max_origin(inner, cell_w, g.rows(), g.cols());
        let row = self.ui.view.row.min(max_r);
        let col = self.ui.view.col.min(max_c);
        Viewport {
            inner,
            row,
            col,
            rows: (inner.height as usize).min(g.rows() - row),
            cols: ((inner.width / cell_w) as usize).min(g.cols() - col),
            cell_w,
        }
    }

    /// The viewport for the current terminal size.
    pub fn viewport(&self) -> Viewport {
        self.viewport_in(self.areas().map)
    }
}

/// A style that is dropped when colour is off (NO_COLOR); modifiers are kept.
pub(crate) fn paint(app: &App, style: Style) -> Style {
    if app.ui.color {
        style
    } else {
        Style {
            fg: None,
            bg: None,
            ..style
        }
    }
}

pub(crate) fn title_style(app: &App) -> Style {
    paint(
        app,
        Style::new().fg(Color::Cyan).add_modifier(Modifier::BOLD),
    )
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let a = self.areas_in(area);
        if a.too_small {
            status::too_small(area, buf);
            return;
        }
        map::render(self, a.map, buf);
        stats::render(self, a.stats, buf);
        legend::render(self, a.legend, buf);
        chart::render(self, a.chart, buf);
        params::render(self, a.params, buf);
        status::render(self, a.status, buf);
        if self.ui.help {
            help::render(self, area, buf);
        }
        picker::render(self, area, buf);
    }
}

/// Draws the app into a frame: what the event loop calls.
pub fn draw(app: &App, frame: &mut ratatui::Frame) {
    frame.render_widget(app, frame.area());
}

/// A `w`×`h` rectangle centred in `area` (clipped to it), for pop-ups.
pub(crate) fn centered(area: Rect, w: u16, h: u16) -> Rect {
    use ratatui::layout::{Constraint, Flex, Layout};
    let [v] = Layout::vertical([Constraint::Length(h)])
        .flex(Flex::Center)
        .areas(area);
    let [popup] = Layout::horizontal([Constraint::Length(w)])
        .flex(Flex::Center)
        .areas(v);
    popup
}

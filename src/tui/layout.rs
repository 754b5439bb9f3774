//! Screen geometry, in one place for drawing and for hit-testing the mouse: where each
//! panel goes for a terminal size, which map cells the map panel shows, where pop-ups
//! go, which parameters the panel lists. Everything here is a pure function of sizes
//! (nothing reads the app), so `view` draws exactly the rectangles `update` hit-tests.

use crate::grid::Pos;
use ratatui::layout::{Constraint, Flex, Layout, Margin, Rect};
use std::ops::Range;

/// Below this the workbench says it needs a larger terminal instead of drawing.
pub const MIN_WIDTH: u16 = 80;
pub const MIN_HEIGHT: u16 = 24;
/// The status line: the message, and the key hints (or the message's second line).
pub const STATUS_HEIGHT: u16 = 2;
/// From this width the parameters get a column of their own.
const WIDE: u16 = 110;
/// The right-hand column of the narrow layout, and the parameter column of the wide one.
const SIDE_W: u16 = 38;
const PARAMS_W: u16 = 40;

/// Heights (borders included) the panels want: the least they are drawn with, and what
/// shows them whole.
const STATS: (u16, u16) = (9, 17);
const LEGEND: (u16, u16) = (5, 7);
const CHART_MIN: u16 = 8;
/// Parameter panel: the variant line and three parameters (the selection and its
/// neighbours) at least.
const PARAMS_MIN: u16 = 7;
/// The parameter panel gets this many rows before the statistics grow to their ideal.
const PARAMS_FIRST: u16 = 12;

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

/// Splits `total` rows among panels: each gets its minimum, then the extra rows go out in
/// `grow` order (panel, up to this height); the last panel takes what is left.
fn stack(total: u16, mins: &[u16], grow: &[(usize, u16)]) -> Vec<u16> {
    let mut h = mins.to_vec();
    let mut left = total.saturating_sub(mins.iter().sum());
    for &(i, up_to) in grow {
        let add = up_to.saturating_sub(h[i]).min(left);
        h[i] += add;
        left -= add;
    }
    if let Some(last) = h.last_mut() {
        *last += left;
    }
    h
}

fn split_rows(area: Rect, heights: &[u16]) -> Vec<Rect> {
    let mut y = area.y;
    heights
        .iter()
        .map(|&h| {
            let h = h.min(area.bottom().saturating_sub(y));
            let r = Rect::new(area.x, y, area.width, h);
            y += h;
            r
        })
        .collect()
}

/// The panels' rectangles for a terminal of `area`, given the map's size in cells, the
/// cell width and the number of parameters. Wide terminals get three columns (map |
/// statistics, legend, chart | parameters), narrower ones two (map over chart |
/// statistics, legend, parameters); every panel is on screen from 80×24 up.
pub fn layout(area: Rect, map_rows: usize, map_cols: usize, cell_w: u16, params: usize) -> Areas {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return Areas {
            too_small: true,
            ..Areas::default()
        };
    }
    let [body, status] =
        Layout::vertical([Constraint::Fill(1), Constraint::Length(STATUS_HEIGHT)]).areas(area);
    let want_w = (map_cols as u32 * cell_w as u32 + 2).min(u16::MAX as u32) as u16;
    let want_h = (map_rows as u32 + 2).min(u16::MAX as u32) as u16;
    let params_ideal = (params as u16).saturating_add(4);
    let mut a = Areas {
        status,
        ..Areas::default()
    };
    if area.width >= WIDE {
        let map_w = want_w.max(40).min(body.width.saturating_sub(PARAMS_W + 36));
        let [left, middle, right] = Layout::horizontal([
            Constraint::Length(map_w),
            Constraint::Fill(1),
            Constraint::Length(PARAMS_W),
        ])
        .areas(body);
        a.params = right;
        // A map shorter than its column leaves room below it for the statistics.
        let room_below = left.height.saturating_sub(want_h);
        if room_below >= STATS.1 - 3 {
            let [m, s] =
                Layout::vertical([Constraint::Length(want_h), Constraint::Fill(1)]).areas(left);
            a.map = m;
            a.stats = s;
            let h = stack(middle.height, &[LEGEND.0, CHART_MIN], &[(0, LEGEND.1)]);
            let r = split_rows(middle, &[h[1], h[0]]);
            (a.chart, a.legend) = (r[0], r[1]);
        } else {
            a.map = left;
            let h = stack(
                middle.height,
                &[STATS.0, LEGEND.0, CHART_MIN],
                &[(1, LEGEND.1), (0, STATS.1)],
            );
            let r = split_rows(middle, &h);
            (a.stats, a.legend, a.chart) = (r[0], r[1], r[2]);
        }
    } else {
        // The map as wide as it needs (at least 42), the side column gets the rest.
        let map_w = want_w.clamp(42, body.width.saturating_sub(SIDE_W).max(42));
        let [left, right] =
            Layout::horizontal([Constraint::Length(map_w), Constraint::Fill(1)]).areas(body);
        let room_below = left.height.saturating_sub(want_h);
        let chart_h = if room_below >= 10 {
            room_below
        } else {
            CHART_MIN
        };
        let [m, c] =
            Layout::vertical([Constraint::Fill(1), Constraint::Length(chart_h)]).areas(left);
        a.map = m;
        a.chart = c;
        let h = stack(
            right.height,
            &[STATS.0, LEGEND.0, PARAMS_MIN],
            &[
                (1, LEGEND.1),
                (2, PARAMS_FIRST),
                (0, STATS.1),
                (2, params_ideal),
            ],
        );
        let r = split_rows(right, &h);
        (a.stats, a.legend, a.params) = (r[0], r[1], r[2]);
    }
    a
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
    /// The viewport of a map panel at `panel` showing a `map_rows`×`map_cols` map from the
    /// wanted top-left cell (clamped so the panel stays full).
    pub fn new(
        panel: Rect,
        cell_w: u16,
        map_rows: usize,
        map_cols: usize,
        want: (usize, usize),
    ) -> Viewport {
        let inner = panel.inner(Margin::new(1, 1));
        let (max_r, max_c) = Viewport::max_origin(inner, cell_w, map_rows, map_cols);
        let row = want.0.min(max_r);
        let col = want.1.min(max_c);
        Viewport {
            inner,
            row,
            col,
            rows: (inner.height as usize).min(map_rows - row),
            cols: ((inner.width / cell_w.max(1)) as usize).min(map_cols - col),
            cell_w,
        }
    }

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

/// A `w`×`h` rectangle centred in `area` (clipped to it), for pop-ups.
pub fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let [v] = Layout::vertical([Constraint::Length(h)])
        .flex(Flex::Center)
        .areas(area);
    let [popup] = Layout::horizontal([Constraint::Length(w)])
        .flex(Flex::Center)
        .areas(v);
    popup
}

/// A list pop-up of `rows` rows whose widest row is `widest` characters, centred, leaving
/// the status line below free (a broken file's error shows there).
/// `text` in lines of at most `width` characters, broken at spaces (a word longer than a
/// line is broken where it must): the whole text, however many lines it takes.
pub(crate) fn wrap_whole(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let mut word: Vec<char> = word.chars().collect();
        let n = line.chars().count();
        if n > 0 && n + 1 + word.len() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        // A word that fits no line: as much as the line holds, the rest on the next.
        while line.chars().count() + word.len() > width {
            let room = width - line.chars().count();
            line.extend(word.drain(..room));
            lines.push(std::mem::take(&mut line));
        }
        line.extend(word);
    }
    lines.push(line);
    lines
}

pub fn list_popup(area: Rect, widest: u16, rows: usize) -> Rect {
    let w = widest.saturating_add(6).max(30).min(area.width);
    let h = (rows as u16)
        .saturating_add(2)
        .min(area.height.saturating_sub(STATUS_HEIGHT + 2).max(3));
    centered(
        Rect {
            height: area.height.saturating_sub(STATUS_HEIGHT),
            ..area
        },
        w,
        h,
    )
}

// ----- the parameter panel ----------------------------------------------------------

/// Rows the selected parameter's details (symbol, equation, range, meaning) get at least
/// and at most.
pub const PARAMS_DETAIL: (u16, u16) = (2, 4);
/// Parameters listed at least (the selection and its neighbours).
const PARAMS_LIST_MIN: usize = 3;

/// How the parameter panel's inside is shared: the variant line, the list (its first
/// parameter and how many), the selected parameter's details below it, a key hint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamRows {
    /// The variant line is shown (it gives way first on a short panel; the title names
    /// the variant too).
    pub header: bool,
    pub first: usize,
    pub rows: usize,
    /// Rows of details under the list.
    pub detail: u16,
    /// Rows of key hints at the bottom (a second one when the first cannot hold them all).
    pub hint: u16,
}

impl ParamRows {
    /// Rows above the list.
    pub fn list_top(&self) -> u16 {
        self.header as u16
    }
}

/// The parameter panel at `panel` for `count` parameters with `selected` chosen: rows go
/// to three parameters, two detail rows, the variant line, a hint row, the rest of the
/// list, then longer details and a second hint row, in that order. The selection stays in the middle, so its
/// neighbours are on screen.
pub fn param_rows(panel: Rect, selected: usize, count: usize) -> ParamRows {
    let inner = panel.inner(Margin::new(1, 1));
    let mut left = inner.height as usize;
    let mut take = |want: usize| {
        let got = want.min(left);
        left -= got;
        got
    };
    let mut rows = take(PARAMS_LIST_MIN.min(count));
    let mut detail = take(PARAMS_DETAIL.0 as usize);
    let header = take(1) == 1;
    let mut hint = take(1);
    rows += take(count.saturating_sub(rows));
    detail += take((PARAMS_DETAIL.1 - PARAMS_DETAIL.0) as usize);
    hint += take(1);
    let rows = rows.max(1).min(count.max(1));
    let first = selected
        .saturating_sub(rows / 2)
        .min(count.saturating_sub(rows));
    ParamRows {
        header,
        first,
        rows,
        detail: detail as u16,
        hint: hint as u16,
    }
}

/// The parameter under a click in the panel at `panel`, if any.
pub fn param_at(panel: Rect, selected: usize, count: usize, x: u16, y: u16) -> Option<usize> {
    let inner = panel.inner(Margin::new(1, 1));
    let r = param_rows(panel, selected, count);
    let top = inner.y + r.list_top();
    if x < inner.x || x >= inner.right() || y < top || y >= inner.bottom() {
        return None;
    }
    let row = (y - top) as usize;
    (row < r.rows).then_some(r.first + row)
}

// ----- the help ---------------------------------------------------------------------

/// Width of one column of the help: the keys, then what they do.
pub const HELP_COLUMN_W: u16 = 58;
const HELP_GAP: u16 = 2;
const HELP_MAX_COLUMNS: u16 = 3;

/// Where the help goes on a terminal of `area`, which of its rows each column holds, and
/// how far it can scroll.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HelpLayout {
    pub popup: Rect,
    /// Row ranges (into the help's rows, sections one after another) per column.
    pub columns: Vec<Range<usize>>,
    /// Rows of the tallest column.
    pub rows: u16,
    /// Rows shown inside the border.
    pub visible: u16,
}

impl HelpLayout {
    pub fn max_scroll(&self) -> u16 {
        self.rows.saturating_sub(self.visible)
    }
}

/// The help's layout for sections of `sections[i]` rows each (its title included): the
/// fewest columns (up to three, as the width allows) that fit the height; when even those
/// do not fit, the most columns, scrolled.
pub fn help_layout(area: Rect, sections: &[usize]) -> HelpLayout {
    // The status line stays in view: it says how to scroll and close.
    let area = Rect {
        height: area.height.saturating_sub(STATUS_HEIGHT),
        ..area
    };
    let room = area.height.saturating_sub(2);
    let fit_w = (area.width.saturating_sub(2) + HELP_GAP) / (HELP_COLUMN_W + HELP_GAP);
    let most = fit_w.clamp(1, HELP_MAX_COLUMNS);
    let mut starts: Vec<usize> = Vec::with_capacity(sections.len() + 1);
    let mut at = 0;
    for &s in sections {
        starts.push(at);
        at += s;
    }
    starts.push(at);
    let mut columns = split(&starts, 1);
    for n in 1..=most {
        columns = split(&starts, n as usize);
        if tallest(&columns) <= room {
            break;
        }
    }
    let n = columns.len().max(1) as u16;
    let rows = tallest(&columns);
    let w = (n * HELP_COLUMN_W + (n - 1) * HELP_GAP + 2).min(area.width);
    let h = (rows + 2).min(area.height);
    HelpLayout {
        popup: centered(area, w, h),
        columns,
        rows,
        visible: h.saturating_sub(2),
    }
}

fn tallest(columns: &[Range<usize>]) -> u16 {
    columns.iter().map(|c| c.len()).max().unwrap_or(0) as u16
}

/// Rows `0..starts.last()` in at most `n` columns, never splitting a section (sections
/// begin at `starts`), the tallest column as short as possible (a dozen sections: trying
/// every split is cheap).
fn split(starts: &[usize], n: usize) -> Vec<Range<usize>> {
    let end = *starts.last().unwrap_or(&0);
    let (_, cuts) = best_cuts(starts, 0, n.max(1));
    let mut columns = Vec::new();
    let mut from = 0;
    for c in cuts {
        columns.push(from..c);
        from = c;
    }
    columns.push(from..end);
    columns
}

/// The cuts splitting sections `starts[i..]` into at most `k` columns with the shortest
/// tallest column, and that column's height.
fn best_cuts(starts: &[usize], i: usize, k: usize) -> (usize, Vec<usize>) {
    let end = starts[starts.len() - 1];
    let all = (end - starts[i], Vec::new());
    if k <= 1 || i + 1 >= starts.len() {
        return all;
    }
    let mut best = all;
    for j in i + 1..starts.len() - 1 {
        let (rest, mut cuts) = best_cuts(starts, j, k - 1);
        let tallest = (starts[j] - starts[i]).max(rest);
        if tallest < best.0 {
            cuts.insert(0, starts[j]);
            best = (tallest, cuts);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_panel_has_room_from_the_minimum_up() {
        for (w, h) in [
            (80, 24),
            (90, 24),
            (100, 30),
            (109, 24),
            (110, 24),
            (120, 40),
            (160, 50),
            (300, 100),
        ] {
            let a = layout(Rect::new(0, 0, w, h), 20, 20, 2, 26);
            assert!(!a.too_small);
            assert!(a.stats.height >= STATS.0, "{w}×{h} stats {:?}", a.stats);
            assert!(a.legend.height >= LEGEND.0, "{w}×{h} legend {:?}", a.legend);
            assert!(
                a.params.height >= PARAMS_MIN,
                "{w}×{h} params {:?}",
                a.params
            );
            assert!(a.chart.height >= CHART_MIN, "{w}×{h} chart {:?}", a.chart);
            assert!(a.map.height >= 3, "{w}×{h} map {:?}", a.map);
            let r = param_rows(a.params, 7, 26);
            assert!(r.rows >= 3, "{w}×{h}: {} parameters shown", r.rows);
            assert!(r.detail >= PARAMS_DETAIL.0, "{w}×{h}: {r:?}");
        }
        assert!(layout(Rect::new(0, 0, 79, 24), 20, 20, 2, 26).too_small);
    }

    #[test]
    fn the_selected_parameter_has_both_neighbours_in_view() {
        let panel = Rect::new(0, 0, 38, 7);
        for selected in 1..25 {
            let r = param_rows(panel, selected, 26);
            assert!(
                r.first < selected && selected + 1 < r.first + r.rows,
                "{selected}: {r:?}"
            );
        }
    }
}

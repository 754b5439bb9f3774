//! The help overlay (`?`): every key. On a short terminal it is laid out in two or three
//! columns when the width allows, and scrolls (↑/↓, PgUp/PgDn) when it still does not fit.

use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};
use std::ops::Range;

/// (keys, what they do); an empty key starts a section.
pub const KEYS: &[(&str, &str)] = &[
    ("", "Running"),
    ("space", "run / pause"),
    (".", "one move of the current ant"),
    ("m", "one ant (walks to T or dies)"),
    ("n", "one iteration"),
    ("N", "run to the end (stays responsive)"),
    ("r / R", "restart, same seed / new seed"),
    ("+ / -", "faster / slower"),
    ("1 … 5", "Table 1 variant aco aco1 aco2 aco3 msaaco"),
    ("", "Tuning"),
    ("↑ / ↓", "choose a parameter"),
    ("← / →", "change it (switches restart, same seed)"),
    ("Enter", "type a value (Esc cancels)"),
    ("", "Overlays and view"),
    ("p b i", "pheromone heat · best · iteration best"),
    ("a c", "ants · the moving ant's candidates"),
    ("o", "cycle a baseline path (A*, JPS, …)"),
    ("H J K L", "scroll the map (PgUp/PgDn, wheel)"),
    ("z", "zoom: 2 or 1 characters per cell"),
    ("", "Editing (e)"),
    ("e / Enter", "enter / leave edit mode"),
    ("arrows hjkl", "move the cursor (HJKL by 10)"),
    ("x / space", "toggle an obstacle"),
    ("s / t", "put S / T on the cursor"),
    ("mouse", "drag paints, right button/shift erases"),
    ("E", "left button erases (tool)"),
    ("u / C", "undo / clear the map"),
    ("n / g", "new empty map / random (density)"),
    ("w / W", "save (atomic) / save as"),
    ("", "Presets"),
    ("P", "save the parameters and seed as a preset"),
    ("O", "load a preset: shipped or presets/*.ron"),
    ("", "Always"),
    ("?", "this help"),
    ("↑↓ PgUp/Dn", "scroll this help when it does not fit"),
    ("q / Ctrl-C", "quit (q asks if edits are unsaved)"),
];

/// Width of one column of keys: the key, then what it does.
const COLUMN_W: u16 = 56;
const GAP: u16 = 2;
const MAX_COLUMNS: u16 = 3;

/// Where the help goes on a terminal of `area`, which rows of [`KEYS`] each column holds,
/// and how far it can scroll.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct HelpLayout {
    pub popup: Rect,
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

/// The fewest columns (up to three, as the width allows) that fit the height; when even
/// those do not fit, the most columns, scrolled.
pub(crate) fn layout(area: Rect) -> HelpLayout {
    let room = area.height.saturating_sub(2);
    let fit_w = (area.width.saturating_sub(2) + GAP) / (COLUMN_W + GAP);
    let most = fit_w.clamp(1, MAX_COLUMNS);
    let mut columns = split(1);
    for n in 1..=most {
        columns = split(n as usize);
        if tallest(&columns) <= room {
            break;
        }
    }
    let n = columns.len().max(1) as u16;
    let rows = tallest(&columns);
    let w = (n * COLUMN_W + (n - 1) * GAP + 2).min(area.width);
    let h = (rows + 2).min(area.height);
    let popup = super::centered(area, w, h);
    HelpLayout {
        popup,
        columns,
        rows,
        visible: h.saturating_sub(2),
    }
}

fn tallest(columns: &[Range<usize>]) -> u16 {
    columns.iter().map(|c| c.len()).max().unwrap_or(0) as u16
}

/// [`KEYS`] in at most `n` columns, never splitting a section, the tallest column as
/// short as possible (a handful of sections: trying every split is cheap).
fn split(n: usize) -> Vec<Range<usize>> {
    let mut starts: Vec<usize> = (0..KEYS.len()).filter(|&i| KEYS[i].0.is_empty()).collect();
    if starts.first() != Some(&0) {
        starts.insert(0, 0);
    }
    starts.push(KEYS.len());
    let cuts = best_cuts(&starts, 0, n.max(1));
    let mut columns = Vec::new();
    let mut from = 0;
    for c in cuts.1 {
        columns.push(from..c);
        from = c;
    }
    columns.push(from..KEYS.len());
    columns
}

/// The cuts (row indices) splitting sections `starts[i..]` into at most `k` columns with
/// the shortest tallest column, and that column's height.
fn best_cuts(starts: &[usize], i: usize, k: usize) -> (usize, Vec<usize>) {
    let end = starts[starts.len() - 1];
    let all = (end - starts[i], Vec::new());
    if k <= 1 {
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

fn line(k: &'static str, what: &'static str) -> Line<'static> {
    let bold = Style::new().add_modifier(Modifier::BOLD);
    if k.is_empty() {
        Line::from(Span::styled(what, bold.add_modifier(Modifier::UNDERLINED)))
    } else {
        Line::from(vec![
            Span::styled(format!("  {k:<12}"), bold),
            Span::raw(what),
        ])
    }
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let l = layout(area);
    let scroll = app.ui.help_scroll.min(l.max_scroll());
    Clear.render(l.popup, buf);
    let mut block = Block::bordered();
    if l.max_scroll() > 0 {
        block = block
            .title(" keys (↑↓ PgUp PgDn scroll · any other key closes) ")
            .title_bottom(format!(
                " rows {}–{} of {} ",
                scroll + 1,
                scroll + l.visible,
                l.rows
            ));
    } else {
        block = block.title(" keys (any key closes) ");
    }
    let inner = block.inner(l.popup);
    block.render(l.popup, buf);
    let slots = Layout::horizontal(l.columns.iter().map(|_| Constraint::Length(COLUMN_W + GAP)))
        .split(inner);
    for (rows, slot) in l.columns.iter().zip(slots.iter()) {
        let lines: Vec<Line> = KEYS[rows.clone()]
            .iter()
            .map(|&(k, what)| line(k, what))
            .collect();
        Paragraph::new(lines).scroll((scroll, 0)).render(*slot, buf);
    }
}

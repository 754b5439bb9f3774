//! The landscape view: a heat map of one metric over the two parameters' values (the y
//! axis upwards, as the SVG heat maps of `antlab sweep`), every cell its value in digits
//! (so the map reads without colour), B's live point and A's marked, a cursor in brackets
//! with the cell's numbers beside it. Beside the map panel when the terminal is wide
//! enough (160 columns), over the whole screen above the status line otherwise.

use super::params::wrap_words;
use super::{Scene, fit_end, paint};
use crate::experiment::landscape::{Axis, CellMetrics, Landscape, Metric};
use crate::experiment::stats::Spread;
use crate::tui::command::Command;
use crate::tui::layout::STATUS_HEIGHT;
use crate::tui::model::landscape::{LANDSCAPE_JOB, cell_words};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

/// A cell's least width: a bracket, 4 characters of value, a mark, a bracket.
const CELL_W: usize = 7;
/// The widest a cell grows to show its axis value whole (an option's name).
const CELL_MAX: usize = 12;
/// The y axis' value column (and the space after it), least and most.
const Y_LABEL: usize = 6;
const Y_LABEL_MAX: usize = 12;
/// The grid's column is at least this wide (its legend lines).
const GRID_MIN: usize = 46;
/// The least width of the cell's numbers beside the map; narrower goes below it.
const INFO_MIN: usize = 22;
/// Best to worst.
const RAMP: [Color; 5] = [
    Color::Green,
    Color::LightGreen,
    Color::Yellow,
    Color::LightRed,
    Color::Red,
];

/// A number in at most 4 characters: `1.23`, `12.3`, `123`, `1.2k`, `12k`, `1.2M`.
fn short(v: f64) -> String {
    let a = v.abs();
    let text = if a >= 9_950_000.0 {
        format!("{:.0}M", v / 1e6)
    } else if a >= 999_500.0 {
        format!("{:.1}M", v / 1e6)
    } else if a >= 9_950.0 {
        format!("{:.0}k", v / 1e3)
    } else if a >= 999.5 {
        format!("{:.1}k", v / 1e3)
    } else if a >= 99.95 {
        format!("{v:.0}")
    } else if a >= 9.995 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    };
    if text.chars().count() > 4 {
        format!("{v:.0e}")
    } else {
        text
    }
}

/// `mean ± std` with the metric's unit.
fn spread_text(s: Option<Spread>, unit: &str) -> String {
    s.map_or("—".into(), |s| {
        if s.mean.abs() >= 1000.0 {
            return format!("{} ± {}{unit}", short(s.mean), short(s.std));
        }
        let d = if s.mean.abs() >= 100.0 { 1 } else { 2 };
        format!("{:.d$} ± {:.d$}{unit}", s.mean, s.std)
    })
}

/// A value of an axis as its labels show it, in `room` characters.
fn value_label(axis: &Axis, i: usize, room: usize) -> String {
    fit_end(&axis.values[i].to_string(), room)
}

/// Where the view goes: beside the map when that leaves it room, else everything above
/// the status line.
fn placement(scene: &Scene, area: Rect, want_w: u16) -> Rect {
    let body = Rect {
        height: area.height.saturating_sub(STATUS_HEIGHT),
        ..area
    };
    let map = scene.areas_in(area).map;
    let beside = area.right().saturating_sub(map.right());
    if beside >= want_w.min(80) && map.width > 0 {
        Rect {
            x: map.right(),
            width: beside,
            ..body
        }
    } else {
        body
    }
}

/// The shade of a value among the grid's `lo..=hi` (best first).
fn shade(metric: Metric, v: f64, (lo, hi): (f64, f64)) -> Color {
    let mut t = if hi > lo { (v - lo) / (hi - lo) } else { 0.0 };
    if metric.higher_is_better() {
        t = 1.0 - t;
    }
    RAMP[((t * (RAMP.len() - 1) as f64).round() as usize).min(RAMP.len() - 1)]
}

/// The metric's smallest and largest value over the grid's cells.
fn range(l: &Landscape, metric: Metric) -> Option<(f64, f64)> {
    let vals: Vec<f64> = l
        .cells
        .iter()
        .filter_map(|c| l.metrics(c, None))
        .filter_map(|m| metric.of(m))
        .collect();
    let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (!vals.is_empty()).then_some((lo, hi))
}

/// The cell's numbers, each a line of at most `width` characters.
fn cell_lines(m: Option<&CellMetrics>, forbidden: Option<&str>) -> Vec<String> {
    if let Some(why) = forbidden {
        return vec![format!("does not run: {why}")];
    }
    let Some(m) = m else {
        return vec!["not run yet".into()];
    };
    vec![
        format!(
            "success  {}/{} ({:.0} %)",
            m.succeeded,
            m.runs,
            m.success_rate * 100.0
        ),
        format!("gap      {}", spread_text(m.gap, " %")),
        format!("turns    {}", spread_text(m.turns, "")),
        format!("converg. {}", spread_text(m.convergence, "")),
        format!("moves    {}", spread_text(m.cost, "")),
    ]
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let view = scene.landscape;
    let Some((x, y)) = view.axes() else {
        return;
    };
    let (nx, ny) = (x.values.len(), y.values.len());
    let widest = |a: &Axis| {
        (0..a.values.len())
            .map(|i| a.values[i].to_string().chars().count())
            .max()
            .unwrap_or(0)
    };
    let y_w = (widest(y) + 1).clamp(Y_LABEL, Y_LABEL_MAX);
    let mut cell_w = (widest(x) + 1).clamp(CELL_W, CELL_MAX);
    if nx * cell_w > 7 * CELL_W {
        cell_w = CELL_W;
    }
    let map_w = (y_w + cell_w * nx).max(GRID_MIN);
    let panel = placement(scene, area, (map_w + INFO_MIN + 3) as u16);
    let inner_w = (panel.width as usize).saturating_sub(2);
    let info_beside = inner_w >= map_w + 1 + INFO_MIN;
    let info_w = if info_beside {
        inner_w - map_w - 1
    } else {
        inner_w
    };
    let metric = view.metric;
    let result = view.last().filter(|_| view.pending().is_none());
    let l = result.map(|r| &r.landscape);
    let inputs = view.pending().or(result.map(|r| &r.inputs));
    let Some(inputs) = inputs else {
        return;
    };
    let gray = paint(scene, Style::new().fg(Color::Gray));
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let live = scene.bench.config();
    let b_at = (x.index_of(live), y.index_of(live));
    let a_at = scene
        .reference_config()
        .map(|a| (x.index_of(a), y.index_of(a)));
    let range = l.and_then(|l| range(l, metric));
    // Two rows per cell when the panel is tall enough, so the cells look square-ish.
    let room_h = (panel.height as usize).saturating_sub(2);
    let cell_h = if room_h >= 2 * ny + 10 { 2 } else { 1 };

    let mut grid: Vec<Line> = vec![Line::styled(
        fit_end(&format!("↑ {}", y.label()), map_w),
        gray,
    )];
    for j in (0..ny).rev() {
        for row in 0..cell_h {
            let label = if row == 0 {
                format!("{:>w$} ", value_label(y, j, y_w - 1), w = y_w - 1)
            } else {
                " ".repeat(y_w)
            };
            let mut spans = vec![Span::styled(label, gray)];
            for i in 0..nx {
                let cell = l.map(|l| l.cell(&[i, j]));
                let m = cell.and_then(|c| l.and_then(|l| l.metrics(c, None)));
                let value = m.and_then(|m| metric.of(m));
                let text = match (cell, value) {
                    (None, _) => "·".into(),
                    (Some(c), _) if c.forbidden.is_some() => "×".into(),
                    (Some(_), None) => "--".into(),
                    (Some(_), Some(v)) => short(v),
                };
                let at = (Some(i), Some(j));
                let mark = match (b_at == at, a_at == Some(at)) {
                    (true, true) => '=',
                    (true, false) => 'B',
                    (false, true) => 'A',
                    _ => ' ',
                };
                let here = view.cursor() == (i, j);
                let (open, close) = if here { ('[', ']') } else { (' ', ' ') };
                let pad = " ".repeat(cell_w - CELL_W);
                let body = if row == 0 {
                    format!("{open}{pad}{text:>4}{mark}{close}")
                } else {
                    format!("{open}{pad}     {close}")
                };
                let mut style = match (value, range) {
                    (Some(v), Some(r)) => {
                        paint(scene, Style::new().fg(Color::Black).bg(shade(metric, v, r)))
                    }
                    _ => Style::new(),
                };
                if here {
                    style = style.add_modifier(Modifier::BOLD | Modifier::REVERSED);
                }
                spans.push(Span::styled(body, style));
            }
            grid.push(Line::from(spans));
        }
    }
    let mut xl = " ".repeat(y_w);
    for i in 0..nx {
        xl += &format!("{:^w$}", value_label(x, i, cell_w - 1), w = cell_w);
    }
    grid.push(Line::styled(xl, gray));
    let x_end = y_w + cell_w * nx;
    grid.push(Line::styled(
        fit_end(&format!("{:>x_end$}", format!("{} →", x.label())), map_w),
        gray,
    ));
    let scale = match range {
        Some((lo, hi)) => {
            let (best, worst) = if metric.higher_is_better() {
                (hi, lo)
            } else {
                (lo, hi)
            };
            let mut spans = vec![Span::raw(format!("best {} ", short(best)))];
            for c in RAMP {
                spans.push(Span::styled("█", paint(scene, Style::new().fg(c))));
            }
            spans.push(Span::raw(format!(" {} worst", short(worst))));
            Line::from(spans)
        }
        None => Line::raw(""),
    };
    grid.push(scale);
    grid.push(Line::styled(
        fit_end("B live · A reference · = both · × cannot run", map_w),
        gray,
    ));

    // The cell's numbers, or the progress.
    let mut info: Vec<Line> = Vec::new();
    match (l, view.pending()) {
        (_, Some(_)) => {
            let job = scene.ui.jobs.iter().find(|j| j.what == LANDSCAPE_JOB);
            let text = match job {
                Some(j) if j.total > 0 => format!("computing: {} of {} runs", j.done, j.total),
                _ => "computing…".into(),
            };
            info.push(Line::styled(text, bold));
            info.push(Line::styled(
                format!("{} cancels", scene.key(Command::Cancel)),
                gray,
            ));
        }
        (Some(l), None) => {
            let (ci, cj) = view.cursor();
            let cell = l.cell(&[ci, cj]);
            for w in wrap_words(&cell_words(l, cell), info_w, 3) {
                info.push(Line::styled(w, bold));
            }
            for t in cell_lines(l.metrics(cell, None), cell.forbidden.as_deref()) {
                info.push(Line::raw(fit_end(&t, info_w)));
            }
            info.push(Line::raw(""));
            if let Some(best) = l.best(metric, None) {
                let words = format!("best {}: {}", metric.name(), cell_words(l, &l.cells[best]));
                for w in wrap_words(&words, info_w, 2) {
                    info.push(Line::styled(w, gray));
                }
            }
            let enter = format!("{}: B ← this cell", scene.key(Command::LandscapeApply));
            info.push(Line::styled(fit_end(&enter, info_w), gray));
        }
        (None, None) => {}
    }
    let stale = result.is_some_and(|r| !r.inputs.covers(scene.baselines.generation(), live));
    if stale {
        let t = "settings or map changed since: F runs it again";
        for w in wrap_words(t, info_w, 2) {
            info.push(Line::styled(w, gray));
        }
    }

    let lines: Vec<Line> = if info_beside {
        let n = grid.len().max(info.len());
        (0..n)
            .map(|k| {
                let mut spans = grid.get(k).map(|l| l.spans.clone()).unwrap_or_default();
                let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
                spans.push(Span::raw(" ".repeat(map_w + 1 - used.min(map_w))));
                if let Some(i) = info.get(k) {
                    spans.extend(i.spans.iter().cloned());
                }
                Line::from(spans)
            })
            .collect()
    } else {
        grid.into_iter().chain(info).collect()
    };
    let h = (lines.len() as u16 + 2).min(panel.height);
    let popup = Rect { height: h, ..panel };
    let title = format!(
        " landscape: {} × {}, {} · {} seeds ({}–{}) per cell on {} ",
        x.name(),
        y.name(),
        metric.label(),
        inputs.runs,
        inputs.seed,
        inputs.seed.wrapping_add(inputs.runs as u64).wrapping_sub(1),
        inputs.map
    );
    Clear.render(popup, buf);
    let block = Block::bordered().title(Line::styled(
        fit_end(&title, inner_w),
        super::title_style(scene),
    ));
    Paragraph::new(lines).block(block).render(popup, buf);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers_fit_four_characters() {
        for (v, want) in [
            (1.234, "1.23"),
            (12.34, "12.3"),
            (123.4, "123"),
            (1234.0, "1.2k"),
            (12_345.0, "12k"),
            (1_234_567.0, "1.2M"),
            (100.0, "100"),
            (0.0, "0.00"),
            (9.999, "10.0"),
        ] {
            assert_eq!(short(v), want, "{v}");
        }
        for v in [0.001, 5.5, 99.96, 999.6, 9_999.0, 99_999.0, 999_999.0, 5e7] {
            assert!(short(v).chars().count() <= 4, "{v}: {}", short(v));
        }
    }
}

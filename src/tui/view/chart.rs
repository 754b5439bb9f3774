//! The convergence chart: best-so-far and the iteration mean, per iteration.

use super::paint;
use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, LegendPosition, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let c = app.colony();
    let stats = c.stats();
    let best: Vec<(f64, f64)> = stats
        .iter()
        .filter_map(|s| Some((s.k as f64, s.best_so_far?)))
        .collect();
    let mean: Vec<(f64, f64)> = stats
        .iter()
        .filter_map(|s| Some((s.k as f64, s.mean?)))
        .collect();
    let block = Block::bordered().title(Line::styled(
        " convergence: path length per iteration ",
        super::title_style(app),
    ));
    if best.is_empty() && mean.is_empty() {
        let inner = block.inner(area);
        block.render(area, buf);
        if inner.height > 0 {
            buf.set_stringn(
                inner.x + 1,
                inner.y,
                if stats.is_empty() {
                    "no iteration yet (n runs one)"
                } else {
                    "no ant has reached T yet"
                },
                inner.width.saturating_sub(1) as usize,
                paint(app, Style::new().fg(Color::DarkGray)),
            );
        }
        return;
    }
    let optimum = app
        .baseline(crate::search::Algo::AStar)
        .filter(|r| r.found)
        .map(|r| r.length);
    let lo = best
        .iter()
        .chain(&mean)
        .map(|p| p.1)
        .chain(optimum)
        .fold(f64::INFINITY, f64::min);
    let hi = best
        .iter()
        .chain(&mean)
        .map(|p| p.1)
        .fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = if hi - lo < 1e-9 {
        (lo - 1.0, hi + 1.0)
    } else {
        (lo, hi)
    };
    let pad = (hi - lo) * 0.05;
    let (lo, hi) = ((lo - pad).max(0.0), hi + pad);
    let kk = c.iterations_total().max(1) as f64;
    let opt_line: Vec<(f64, f64)> = optimum.map_or(Vec::new(), |o| vec![(1.0, o), (kk, o)]);
    let mut sets = vec![
        Dataset::default()
            .name("mean")
            .marker(Marker::Dot)
            .graph_type(GraphType::Line)
            .style(paint(app, Style::new().fg(Color::Yellow)))
            .data(&mean),
        Dataset::default()
            .name("best so far")
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(paint(app, Style::new().fg(Color::Cyan)))
            .data(&best),
    ];
    if !opt_line.is_empty() {
        sets.push(
            Dataset::default()
                .name("optimum (A*)")
                .marker(Marker::Dot)
                .graph_type(GraphType::Line)
                .style(paint(app, Style::new().fg(Color::Green)))
                .data(&opt_line),
        );
    }
    let gray = paint(app, Style::new().fg(Color::Gray));
    Chart::new(sets)
        .block(block)
        .legend_position(Some(LegendPosition::TopRight))
        .hidden_legend_constraints((
            ratatui::layout::Constraint::Percentage(60),
            ratatui::layout::Constraint::Percentage(60),
        ))
        .x_axis(
            Axis::default()
                .title("k")
                .style(gray)
                .bounds([0.0, kk])
                .labels(["0".to_string(), format!("{}", kk / 2.0), format!("{kk}")]),
        )
        .y_axis(Axis::default().style(gray).bounds([lo, hi]).labels([
            format!("{lo:.1}"),
            format!("{:.1}", (lo + hi) / 2.0),
            format!("{hi:.1}"),
        ]))
        .render(area, buf);
}

//! The inspector, a pop-up over the map that leaves the keys alone (stepping updates it):
//! of a cell, a row per outgoing edge — its neighbour, τ, η′ and, on the moving ant's cell,
//! the chance of the step and the greedy one — then the visits and deaths; of an iteration
//! (a click on the chart), its line of the statistics in B and A. Every number comes from
//! [`crate::tui::model::inspector`]. It stands on the half of the screen away from the
//! cell, so the cell stays in sight.

use super::{Scene, fit_end, paint};
use crate::colony::IterationStats;
use crate::grid::Dir;
use crate::tui::command::Command;
use crate::tui::layout::STATUS_HEIGHT;
use crate::tui::model::inspector::{CellFacts, EdgeKind, Inspect, IterationFacts};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

/// The widest the pop-up gets inside its border.
const WIDTH: u16 = 50;

/// A number in at most 9 characters: fixed with 4 decimals between 10⁻³ and 10⁴, else in
/// scientific notation (τ under the max–min bounds spans orders of magnitude).
pub fn number(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if !v.is_finite() {
        format!("{v}")
    } else if (1e-3..1e4).contains(&v.abs()) {
        format!("{v:.4}")
    } else {
        format!("{v:.2e}")
    }
}

/// A direction as the inspector's rows name it.
pub fn dir_name(d: Dir) -> &'static str {
    match d {
        Dir::E => "E",
        Dir::NE => "NE",
        Dir::N => "N",
        Dir::NW => "NW",
        Dir::W => "W",
        Dir::SW => "SW",
        Dir::S => "S",
        Dir::SE => "SE",
    }
}

/// The lines of a cell's facts.
fn cell_lines(scene: &Scene, f: &CellFacts) -> Vec<Line<'static>> {
    let gray = paint(scene, Style::new().fg(Color::Gray));
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let greedy_style = paint(scene, bold.fg(Color::Yellow));
    let mut out = Vec::new();
    if !f.free {
        out.push(Line::styled("an obstacle: no edge leaves it", gray));
    }
    let chances = f.moving_ant.is_some();
    out.push(Line::styled(
        format!(
            "{:<3}{:<10}{:<10}{:<10}{}",
            "",
            "to",
            "τ",
            "η′",
            if chances { "chance" } else { "" }
        ),
        gray,
    ));
    for e in &f.edges {
        let to = e.to.map_or("—".into(), |p| p.to_string());
        let head = format!("{:<3}{:<10}", dir_name(e.dir), to);
        let rest = match e.kind {
            EdgeKind::Off => "off the map".to_string(),
            EdgeKind::Wall => "obstacle".to_string(),
            EdgeKind::Corner => "corner cut (diagonal rule)".to_string(),
            EdgeKind::Visited | EdgeKind::Move { .. } => {
                let eta = e.eta.map_or("—".into(), number);
                let mut s = format!("{:<10}{:<10}", number(e.tau), eta);
                match (e.kind, e.odds) {
                    (EdgeKind::Visited, _) => s.push_str("visited"),
                    (_, Some(o)) => {
                        s.push_str(&format!("{:5.1} %", 100.0 * o.chance));
                        if !o.kept {
                            s.push_str(" unguided");
                        }
                    }
                    (EdgeKind::Move { guided: false }, None) => s.push_str("unguided"),
                    _ => {}
                }
                s
            }
        };
        let greedy = e.odds.is_some_and(|o| o.greedy);
        let mut spans = vec![Span::raw(head), Span::raw(rest)];
        if greedy {
            spans.push(Span::styled(" ★ greedy", greedy_style));
        }
        let style = if e.odds.is_some() { bold } else { Style::new() };
        out.push(Line::from(spans).style(style));
    }
    out.push(Line::from(vec![
        Span::styled("visits ", gray),
        Span::styled(format!("{}", f.visits_now), bold),
        Span::styled(" this iteration, ", gray),
        Span::styled(format!("{}", f.visits_all), bold),
        Span::styled(" in all · died here ", gray),
        Span::styled(format!("{}", f.died), bold),
    ]));
    match f.moving_ant {
        Some((ant, q0)) if q0 > 0.0 => out.push(Line::styled(
            format!("ant #{ant}: ★ with q0 = {q0:.3}, else the wheel"),
            gray,
        )),
        Some((ant, _)) => out.push(Line::styled(
            format!("ant #{ant}: the roulette wheel (no greedy step)"),
            gray,
        )),
        None => out.push(Line::styled("η′ of a first step from here (no turn)", gray)),
    }
    out
}

/// One colony's line of an iteration's statistics.
fn stats_lines(who: &str, s: &IterationStats) -> Vec<String> {
    let opt = |v: Option<f64>| v.map_or("—".into(), number);
    vec![
        format!(
            "{who}best {} · mean {} · so far {}",
            opt(s.best),
            opt(s.mean),
            opt(s.best_so_far)
        ),
        format!(
            "{who}succeeded {} · dead {} · q0 {:.3}",
            s.succeeded, s.dead, s.q0
        ),
        format!("{who}τ_min {} · τ_max {}", opt(s.tau_min), opt(s.tau_max)),
    ]
}

fn iteration_lines(f: &IterationFacts) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    let both = f.a.is_some();
    if let Some(b) = &f.b {
        out.extend(stats_lines(if both { "B " } else { "" }, b));
    } else {
        out.push("not finished yet".into());
    }
    if let Some(a) = &f.a {
        out.extend(stats_lines("A ", a));
    }
    out.into_iter().map(Line::from).collect()
}

pub fn render(scene: &Scene, what: Inspect, area: Rect, buf: &mut Buffer) {
    let cell = match what {
        Inspect::MovingAnt => Some(scene.moving_ant_cell()),
        Inspect::Cell(p) => Some(p),
        Inspect::Iteration(_) => None,
    };
    let (title, mut body, cell_x) = match (cell, what) {
        (Some(p), _) => {
            let f = scene.cell_facts(p);
            let moving = f
                .moving_ant
                .map_or(String::new(), |(a, _)| format!(" · ant #{a} moves next"));
            let map = scene.areas_in(area).map;
            let x = scene.viewport_in(map).screen_of(p).map(|(x, _)| x);
            (format!("cell {p}{moving}"), cell_lines(scene, &f), x)
        }
        (None, Inspect::Iteration(k)) => {
            let f = scene.iteration_facts(k);
            (format!("iteration {k}/{}", f.of), iteration_lines(&f), None)
        }
        (None, _) => return,
    };
    if scene.interactive {
        body.push(Line::styled(
            format!(
                "{} closes · a click on a cell or the chart moves it",
                scene.key(Command::Inspect)
            ),
            paint(scene, Style::new().fg(Color::DarkGray)),
        ));
    }
    let room = Rect {
        height: area.height.saturating_sub(STATUS_HEIGHT),
        ..area
    };
    let w = (WIDTH + 2).min(room.width);
    let h = (body.len() as u16 + 2).min(room.height);
    // The half away from the cell (the right one for the chart's iterations).
    let right = cell_x.is_none_or(|x| x < area.x + area.width / 2);
    let x = if right {
        area.x + area.width.saturating_sub(w)
    } else {
        area.x
    };
    let popup = Rect::new(x, room.y, w, h);
    Clear.render(popup, buf);
    let inner_w = w.saturating_sub(2) as usize;
    let block = Block::bordered()
        .border_style(paint(scene, Style::new().fg(Color::Cyan)))
        .title(Line::styled(
            format!(" {} ", fit_end(&title, inner_w.saturating_sub(2))),
            super::title_style(scene),
        ));
    Paragraph::new(body).block(block).render(popup, buf);
}

#[cfg(test)]
mod tests {
    use super::number;

    #[test]
    fn small_and_large_numbers_are_scientific_and_short() {
        assert_eq!(number(0.0), "0");
        assert_eq!(number(1.0), "1.0000");
        assert_eq!(number(0.0283), "0.0283");
        assert_eq!(number(2.5e-5), "2.50e-5");
        assert_eq!(number(1e-320), "1.00e-320");
        assert_eq!(number(12345.0), "1.23e4");
        for v in [1e-320, 1e300, 3.3e-7, 0.5, 9999.0] {
            assert!(number(v).chars().count() <= 9, "{v}: {}", number(v));
        }
    }
}

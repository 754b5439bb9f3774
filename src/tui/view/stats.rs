//! The statistics panel: iteration `k/K`, the best path's length and turns, convergence,
//! the last iteration's numbers, and the gap to the optimum (A*) and to the fewest turns
//! (fewest-turns), computed once per map.

use super::paint;
use crate::search::Algo;
use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget};

/// Rows the panel takes when it shares its column (borders included).
pub const HEIGHT: u16 = 17;

fn row<'a>(app: &App, label: &'a str, value: String) -> Line<'a> {
    Line::from(vec![
        Span::styled(
            format!("{label:<11}"),
            paint(app, Style::new().fg(Color::Gray)),
        ),
        Span::styled(value, Style::new().add_modifier(Modifier::BOLD)),
    ])
}

fn len(v: Option<f64>) -> String {
    v.map_or("—".into(), |v| format!("{v:.4}"))
}

fn lines(app: &App) -> Vec<Line<'static>> {
    let c = app.colony();
    let state = if app.ui.editor.on {
        "editing"
    } else if c.is_finished() {
        "finished"
    } else if app.ui.running {
        "running"
    } else {
        "paused"
    };
    let k = if c.in_iteration() {
        format!(
            "{}/{} under way",
            c.current_iteration(),
            c.iterations_total()
        )
    } else {
        format!("{}/{}", c.iterations_done(), c.iterations_total())
    };
    let mut out = vec![
        row(app, "iteration", format!("{k} · {state}")),
        row(app, "speed", app.ui.speed().label()),
    ];
    match c.best() {
        Some(b) => {
            out.push(row(
                app,
                "best",
                format!("{:.4} · {} turns", b.length, b.turns),
            ));
        }
        None => out.push(row(app, "best", "— (none reached T yet)".into())),
    }
    out.push(row(
        app,
        "converged",
        c.convergence_iteration()
            .map_or("—".into(), |k| format!("at iteration {k}")),
    ));
    let p = &c.config().params;
    match c.stats().last() {
        Some(s) => {
            out.push(row(
                app,
                "last iter",
                format!("best {} (k={})", len(s.best), s.k),
            ));
            out.push(row(app, "", format!("mean {}", len(s.mean))));
            out.push(row(
                app,
                "ants",
                format!("{} at T · {} dead · M {}", s.succeeded, s.dead, p.ants),
            ));
            out.push(row(app, "q0", format!("{:.3}", s.q0)));
            if let (Some(lo), Some(hi)) = (s.tau_min, s.tau_max) {
                out.push(row(app, "τ bounds", format!("{lo:.4} … {hi:.4}")));
            }
        }
        None => {
            out.push(row(app, "last iter", "— (n runs one)".into()));
            out.push(row(app, "ants", format!("M {}", p.ants)));
            out.push(row(app, "q0", format!("{:.3}", c.q0())));
        }
    }
    let best = c.best();
    match app.baseline(Algo::AStar).filter(|r| r.found) {
        Some(opt) => {
            out.push(row(app, "optimum", format!("{:.4} (A*)", opt.length)));
            if let Some(b) = best {
                let gap = (b.length - opt.length) / opt.length.max(1e-12) * 100.0;
                out.push(row(app, "gap", format!("{gap:+.2} % length")));
            }
        }
        None => out.push(row(app, "optimum", "none: T unreachable".into())),
    }
    if let Some(ft) = app.baseline(Algo::FewestTurns).filter(|r| r.found) {
        let gap = best.map_or(String::new(), |b| {
            format!(" · gap {:+}", b.turns as i64 - ft.turns as i64)
        });
        out.push(row(app, "fewest", format!("{} turns{gap}", ft.turns)));
    }
    if let Some(m) = c.next_move().filter(|_| c.in_iteration()) {
        let guided = m.candidates.iter().filter(|k| k.guided).count();
        out.push(row(app, "moving ant", format!("#{} at {}", m.ant, m.from)));
        out.push(row(
            app,
            "",
            if m.fallback {
                format!("{} candidates, none guided: roulette", m.candidates.len())
            } else {
                format!("{} candidates, {guided} guided", m.candidates.len())
            },
        ));
    }
    out.push(row(
        app,
        "moves",
        format!("{} · seed {}", c.moves(), c.seed()),
    ));
    if let Some(r) = app.ui.overlays.baseline.and_then(|a| app.baseline(a)) {
        let v = if r.found {
            format!("{} {:.4} · {} turns", r.algo.name(), r.length, r.turns)
        } else {
            format!("{}: no path", r.algo.name())
        };
        out.push(row(app, "baseline", v));
    }
    out
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let mut lines = lines(app);
    let block = Block::bordered().title(Line::styled(" statistics ", super::title_style(app)));
    let room = block.inner(area).height as usize;
    // With room to spare, the last iterations as a small table.
    let stats = app.colony().stats();
    if room > lines.len() + 3 && !stats.is_empty() {
        lines.push(Line::raw(""));
        lines.push(Line::styled(
            format!(
                "{:>5} {:>9} {:>9} {:>4} {:>4}",
                "k", "best", "mean", "ok", "dead"
            ),
            paint(app, Style::new().fg(Color::Gray)),
        ));
        let n = (room - lines.len()).min(stats.len());
        for s in &stats[stats.len() - n..] {
            lines.push(Line::raw(format!(
                "{:>5} {:>9} {:>9} {:>4} {:>4}",
                s.k,
                s.best.map_or("—".into(), |v| format!("{v:.3}")),
                s.mean.map_or("—".into(), |v| format!("{v:.3}")),
                s.succeeded,
                s.dead
            )));
        }
    }
    Paragraph::new(lines).block(block).render(area, buf);
}

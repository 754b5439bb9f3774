//! The statistics panel: iteration `k/K`, the best path's length and turns, convergence,
//! the last iteration's numbers, where ants died, the q0 in force, the optimum (A*) and
//! the fewest turns a shortest path can have (fewest-turns), the moving ant's choice.
//! When the panel is short the least important rows give way first.

use super::Scene;
use super::map::odds;
use super::paint;
use crate::colony::AntStatus;
use crate::search::Algo;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

use super::{LABEL_W, stat_row as row};

/// The q0 the next move takes: the iteration's under way; between iterations the one the
/// next iteration's schedule gives (the colony keeps the finished iteration's until it
/// starts the next). A change of q0_initial applies from the next move.
fn q0_now(c: &crate::colony::Colony) -> f64 {
    if c.in_iteration() || c.is_finished() {
        return c.q0();
    }
    let (p, s) = (&c.config().params, &c.config().strategies);
    crate::colony::walk::q0(
        s.q0_schedule,
        p.q0_initial,
        c.iterations_done() + 1,
        c.iterations_total(),
        p.n,
    )
}

fn len(v: Option<f64>) -> String {
    v.map_or("—".into(), |v| format!("{v:.4}"))
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// Where ants died in this run (iterations finished, and the one under way), worst first.
fn deaths(scene: &Scene) -> (u64, Vec<(usize, u32)>) {
    let c = scene.colony();
    let d = scene.deaths();
    let mut cells = d.cells.clone();
    let mut total = d.total;
    if c.in_iteration() {
        for a in c.ants().iter().filter(|a| a.status() == AntStatus::Dead) {
            *cells.entry(a.position()).or_insert(0) += 1;
            total += 1;
        }
    }
    let mut v: Vec<(usize, u32)> = cells.into_iter().collect();
    v.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    (total, v)
}

/// The rows with their priority (0 is kept longest when the panel is short).
fn lines(scene: &Scene, width: usize) -> Vec<(u8, Line<'static>)> {
    let c = scene.colony();
    let state = if scene.ui.mode.is_editing() {
        "editing"
    } else if c.is_finished() {
        "finished"
    } else if scene.ui.running() {
        "running"
    } else {
        "paused"
    };
    let k = scene.iteration_label();
    let mut out = vec![
        (0, row(scene, "iteration", format!("{k} · {state}"))),
        (8, row(scene, "speed", scene.ui.speed().label())),
    ];
    let best = c.best();
    if let Some(rows) = super::ab::stats_rows(scene, width) {
        // A reference is pinned: A | B | B − A instead of B's best and convergence.
        out.extend(rows);
    } else {
        out.push((
            0,
            match best {
                Some(b) => row(
                    scene,
                    "best",
                    format!("{:.4} · {} turns", b.length, b.turns),
                ),
                None => row(scene, "best", "— (none reached T yet)".into()),
            },
        ));
        out.push((
            4,
            row(
                scene,
                "converged",
                c.convergence_iteration()
                    .map_or("—".into(), |k| format!("at iteration {k}")),
            ),
        ));
    }
    let p = &c.config().params;
    match c.stats().last() {
        Some(s) => {
            out.push((
                5,
                row(
                    scene,
                    "last iter",
                    format!("best {} (k={})", len(s.best), s.k),
                ),
            ));
            out.push((6, row(scene, "", format!("mean {}", len(s.mean)))));
            out.push((
                4,
                row(
                    scene,
                    "ants",
                    format!("{} at T · {} dead · M {}", s.succeeded, s.dead, p.ants),
                ),
            ));
        }
        None => {
            let hint = if scene.interactive {
                format!(
                    "— ({} runs one)",
                    scene.key(crate::tui::Command::Step(crate::colony::Grain::Iteration))
                )
            } else {
                "—".into()
            };
            out.push((5, row(scene, "last iter", hint)));
            out.push((4, row(scene, "ants", format!("M {}", p.ants))));
        }
    }
    let (died, worst) = deaths(scene);
    if died > 0 {
        let g = &scene.map().grid;
        let mut v = format!("{died}");
        for (i, (cell, n)) in worst.iter().enumerate() {
            let part = format!(
                "{} {n} at {}",
                if i == 0 { ":" } else { " ·" },
                g.pos(*cell)
            );
            if v.chars().count() + part.chars().count() > width.saturating_sub(LABEL_W) {
                break;
            }
            v.push_str(&part);
        }
        out.push((2, row(scene, "died", v)));
    }
    out.push((3, row(scene, "q0", format!("{:.3}", q0_now(c)))));
    if let Some(s) = c.stats().last()
        && let (Some(lo), Some(hi)) = (s.tau_min, s.tau_max)
    {
        out.push((7, row(scene, "τ bounds", format!("{lo:.4} … {hi:.4}"))));
    }
    // While the baselines are planned again for an edited map the old ones are not shown
    // against the new run.
    let planning = scene.baselines_pending();
    match scene.baseline(Algo::AStar) {
        Some(opt) if planning => out.push((
            1,
            row(
                scene,
                "optimum",
                format!("planning… (was {:.4})", opt.length),
            ),
        )),
        Some(opt) if opt.found => {
            let gap = best.map_or(String::new(), |b| {
                let g = (b.length - opt.length) / opt.length.max(1e-12) * 100.0;
                format!(" · {g:+.2}%")
            });
            out.push((
                1,
                row(scene, "optimum", format!("{:.4} (A*){gap}", opt.length)),
            ));
        }
        Some(_) => out.push((1, row(scene, "optimum", "none: T unreachable".into()))),
        None => out.push((1, row(scene, "optimum", "planning…".into()))),
    }
    guided_rows(scene, width, &mut out);
    // Fewest-turns is the fewest turns among the shortest paths: a longer path may turn
    // less, so it is no bound on the colony's turns, and no "gap" to it is shown.
    if let Some(ft) = scene
        .baseline(Algo::FewestTurns)
        .filter(|r| r.found && !planning)
    {
        let mut v = format!("{} at fewest", plural(ft.turns, "turn", "turns"));
        // The colony's best turns, when it is itself a shortest path (and it fits).
        if let (Some(b), Some(opt)) = (best, scene.baseline(Algo::AStar))
            && (b.length - opt.length).abs() < 1e-9
            && LABEL_W + v.chars().count() + 10 <= width
        {
            v.push_str(&format!(" · best {}", b.turns));
        }
        out.push((2, row(scene, "shortest", v)));
    }
    if c.in_iteration()
        && let Some(m) = c.next_move()
    {
        let guided = m.candidates.iter().filter(|k| k.guided).count();
        let n = plural(m.candidates.len(), "candidate", "candidates");
        out.push((
            3,
            row(
                scene,
                "moving ant",
                format!("#{} at {} · {n}", m.ant, m.from),
            ),
        ));
        out.push((
            3,
            row(
                scene,
                "",
                if m.fallback {
                    "none guided: roulette over all".into()
                } else {
                    format!("{guided} guided")
                },
            ),
        ));
        if let Some((odds, q0)) = odds(scene)
            && q0 > 0.0
        {
            let greedy: Vec<String> = odds
                .iter()
                .filter(|o| o.greedy)
                .map(|o| o.cell.to_string())
                .collect();
            // A sure move (one candidate) has no greedy choice: q0 changes nothing.
            let text = if greedy.is_empty() {
                "a sure move: one candidate".to_string()
            } else {
                format!("greedy {} with q0 {q0:.3}", greedy.join(" or "))
            };
            out.push((3, row(scene, "", text)));
        }
    }
    out.push((
        8,
        row(scene, "moves", format!("{} · seed {}", c.moves(), c.seed())),
    ));
    if let Some(r) = scene.ui.overlays.baseline.and_then(|a| scene.baseline(a)) {
        let v = if r.found {
            format!("{} {:.4} · {} turns", r.algo.name(), r.length, r.turns)
        } else {
            format!("{}: no path", r.algo.name())
        };
        out.push((5, row(scene, "baseline", v)));
    }
    out
}

/// The guided optimum beside A* (computed in the background) and the gap split of the
/// current best, word-wrapped to the panel.
fn guided_rows(scene: &Scene, width: usize, out: &mut Vec<(u8, Line<'static>)>) {
    use crate::colony::GuidedOutcome;
    let Some((o, _)) = scene.guided_optimum() else {
        if scene.baseline(Algo::AStar).is_some_and(|r| r.found) {
            out.push((1, row(scene, "guided", "computing…".into())));
        }
        return;
    };
    let v = match &o.outcome {
        GuidedOutcome::Exact(_) if o.states == 0 => "= A* (no guidance)".into(),
        GuidedOutcome::Exact(w) => format!("{:.4} (exact)", w.length),
        GuidedOutcome::EveryWalkDies => "none: every walk dies".into(),
        GuidedOutcome::Bound { lower_bound, .. } => {
            format!("≥ {lower_bound:.4} (budget ran out)")
        }
    };
    let room = width.saturating_sub(LABEL_W).max(12);
    for (i, part) in wrap(&v, room).into_iter().enumerate() {
        out.push((1, row(scene, if i == 0 { "guided" } else { "" }, part)));
    }
    // No best yet in a run still going: nothing to split (unless no guided walk exists).
    let c = scene.colony();
    if c.best().is_none() && !c.is_finished() && o.outcome != GuidedOutcome::EveryWalkDies {
        return;
    }
    let Some(split) = scene.gap_split_now() else {
        return;
    };
    // The row above gives the guided optimum: the sentence need not say it again.
    let mut text = split.to_string();
    match &o.outcome {
        GuidedOutcome::Exact(w) => {
            text = text.replace(&format!(" (guided optimum {:.4})", w.length), "");
        }
        GuidedOutcome::EveryWalkDies if split.above_astar.is_none() => {
            text = "all structural: try dead_end = backtrack".into();
        }
        _ => {}
    }
    // Kept with the optimum when the panel is short, so the sentence is never cut.
    for (i, part) in wrap(&text, room).into_iter().enumerate() {
        out.push((1, row(scene, if i == 0 { "gap" } else { "" }, part)));
    }
}

/// `text` broken at spaces into lines of at most `width` characters (a longer word is
/// cut).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let need = line.chars().count() + usize::from(!line.is_empty()) + word.chars().count();
        if !line.is_empty() && need > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
        while line.chars().count() > width {
            let head: String = line.chars().take(width).collect();
            line = line.chars().skip(width).collect();
            lines.push(head);
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let block = super::panel(scene, area, "statistics");
    let inner = block.inner(area);
    let room = inner.height as usize;
    let all = lines(scene, inner.width as usize);
    // When the rows do not fit, the least important give way (keeping their order).
    let mut order: Vec<usize> = (0..all.len()).collect();
    order.sort_by_key(|&i| (all[i].0, i));
    let mut keep = vec![false; all.len()];
    for &i in order.iter().take(room) {
        keep[i] = true;
    }
    let mut lines: Vec<Line> = all
        .into_iter()
        .zip(keep)
        .filter_map(|((_, l), k)| k.then_some(l))
        .collect();
    // With room to spare, the last iterations as a small table.
    let stats = scene.colony().stats();
    if room > lines.len() + 3 && !stats.is_empty() {
        lines.push(Line::raw(""));
        lines.push(Line::styled(
            format!(
                "{:>5} {:>9} {:>9} {:>4} {:>4}",
                "k", "best", "mean", "ok", "dead"
            ),
            paint(scene, Style::new().fg(Color::Gray)),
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

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn wrap_breaks_at_spaces_and_cuts_long_words() {
        assert_eq!(
            wrap("3.73 % above A*, all of it structural", 16),
            ["3.73 % above A*,", "all of it", "structural"]
        );
        assert_eq!(wrap("abcdefgh", 3), ["abc", "def", "gh"]);
        assert!(wrap("", 5).is_empty());
    }
}

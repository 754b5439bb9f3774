//! The inspector, driven as a user drives it: `I` opens it on the moving ant's cell, a
//! click on a cell in normal mode on that cell, a click on the chart on that iteration.
//! Every number it shows is checked against the colony's own, computed here independently:
//! τ read from the pheromone, η′ and the chances by the engine's reference move
//! (`colony::walk::Reference`) for the ant as it stands, the visits and deaths by a
//! headless colony stepped to the same point, the iteration's line by a headless run.

use crate::common::tui::{app_on, frame, mouse, press_n};
use antlab::colony::walk::{Reference, Stand};
use antlab::colony::{AntStatus, Colony, Grain};
use antlab::grid::{Dir, Pos};
use antlab::tui::app::App;
use antlab::tui::model::inspector::Inspect;
use antlab::tui::view::inspector::{dir_name, number};
use ratatui::crossterm::event::{KeyCode, MouseButton, MouseEventKind};

const MAP: &str = "maps/paper20.txt";

/// The pop-up's row of the edge `dir` to `to` in `text` (from its left border on).
fn edge_row(text: &str, dir: Dir, to: Pos) -> &str {
    let head = format!("│{:<3}{:<10}", dir_name(dir), to.to_string());
    text.lines()
        .find_map(|l| l.find(&head).map(|i| &l[i..]))
        .unwrap_or_else(|| panic!("no row {head:?} in\n{text}"))
}

/// A colony like the workbench's B, built headless from its problem and settings.
fn headless(a: &App) -> Colony {
    let c = a.colony();
    Colony::new(
        &a.map().grid,
        a.start(),
        a.target(),
        c.config().clone(),
        c.seed(),
    )
    .expect("valid")
}

#[test]
fn the_moving_ants_cell_shows_tau_eta_and_the_chances_of_the_reference_move() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app_on(MAP, w, h);
        press_n(&mut a, KeyCode::Char('n'), 6);
        press_n(&mut a, KeyCode::Char('.'), 9);
        a.press(KeyCode::Char('I'));
        assert_eq!(a.ui.inspect, Some(Inspect::MovingAnt));
        let text = frame(&a);
        let c = a.colony();
        let i = c.current_ant().expect("an ant is under way");
        let ant = &c.ants()[i];
        assert_eq!(ant.status(), AntStatus::Walking, "mid-walk after 9 moves");
        let grid = c.grid();
        let cell = grid.pos(ant.position());
        assert!(
            text.contains(&format!("cell {cell} · ant #{i} moves next")),
            "{text}"
        );
        // The reference move for the ant as it stands: its cell, last step, distance
        // walked and the cells it has visited (without backtracking, its path).
        let path: Vec<Pos> = ant.path().iter().map(|&p| grid.pos(p)).collect();
        let visited = |p: Pos| path.contains(&p);
        let stand = Stand {
            cell,
            last: ant.last_step(),
            travelled: ant.length(),
            visited: &visited,
        };
        let r: Reference = c.reference();
        let candidates = r.candidates(&stand);
        let (considered, fallback) = Reference::considered(&candidates);
        let weights: Vec<f64> = considered.iter().map(|k| r.weight(&stand, k)).collect();
        let total: f64 = weights.iter().sum();
        let q0 = if c.config().strategies.deterministic_transition && !fallback {
            r.q0
        } else {
            0.0
        };
        let best = weights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let ties = weights.iter().filter(|&&w| w == best).count();
        assert!(considered.len() >= 2, "a choice to show at {cell}");
        for (k, &wk) in considered.iter().zip(&weights) {
            let row = edge_row(&text, k.dir, k.cell);
            let tau = c.pheromone().tau(grid.index(cell), k.dir.index());
            let eta = r.eta(&stand, k);
            let greedy = wk == best && q0 > 0.0;
            let chance = (1.0 - q0) * wk / total + if greedy { q0 / ties as f64 } else { 0.0 };
            let want = format!(
                "{:<10}{:<10}{:5.1} %",
                number(tau),
                number(eta),
                100.0 * chance
            );
            assert!(
                row.contains(&want),
                "{w}×{h} {:?}: {row:?} lacks {want:?}",
                k.dir
            );
            assert_eq!(row.contains("★ greedy"), greedy, "{row}");
        }
        // The chances shown add up to one.
        let shown: f64 = considered
            .iter()
            .map(|k| {
                let row = edge_row(&text, k.dir, k.cell);
                let pct = row.split('%').next().unwrap().rsplit(' ').nth(1).unwrap();
                pct.trim().parse::<f64>().unwrap()
            })
            .sum();
        assert!(
            (shown - 100.0).abs() < 0.1 * considered.len() as f64,
            "{shown}"
        );
        // Edges that are no move say why.
        for d in Dir::ALL {
            let Some(to) = grid.step(cell, d) else {
                continue;
            };
            let row = edge_row(&text, d, to);
            if !grid.is_free(to) {
                assert!(row.contains("obstacle"), "{row}");
            } else if visited(to) {
                assert!(row.contains("visited"), "{row}");
            }
        }
        if q0 > 0.0 {
            assert!(text.contains(&format!("with q0 = {q0:.3}")), "{text}");
        }
    }
}

#[test]
fn a_click_on_a_cell_shows_its_visits_and_deaths_as_a_headless_run_counts_them() {
    let mut a = app_on(MAP, 160, 50);
    press_n(&mut a, KeyCode::Char('n'), 8);
    // The cell of the best path's middle: many ants went through it.
    let best = a
        .colony()
        .best()
        .expect("a path in 8 iterations")
        .cells
        .clone();
    let grid = a.colony().grid().clone();
    let cell = grid.pos(best[best.len() / 2]);
    let (x, y) = a.viewport().screen_of(cell).expect("on screen");
    a.handle(mouse(MouseEventKind::Down(MouseButton::Left), x, y));
    a.handle(mouse(MouseEventKind::Up(MouseButton::Left), x, y));
    assert_eq!(a.ui.inspect, Some(Inspect::Cell(cell)));
    let text = frame(&a);
    // The same run, headless, counted iteration by iteration.
    let mut c = headless(&a);
    let (mut all, mut died, mut last) = (0u64, 0u64, 0u64);
    let i = grid.index(cell);
    for _ in 0..8 {
        c.step(Grain::Iteration);
        last = c.ants().iter().filter(|a| a.path().contains(&i)).count() as u64;
        all += last;
        died += c
            .ants()
            .iter()
            .filter(|a| a.status() == AntStatus::Dead && a.position() == i)
            .count() as u64;
    }
    assert!(all > last, "visited in more than one iteration");
    let want = format!("visits {last} this iteration, {all} in all · died here {died}");
    assert!(text.contains(&want), "lacks {want:?}:\n{text}");
    // τ on each edge out of it, as the colony holds it.
    for d in Dir::ALL {
        let Some(to) = grid.step(cell, d).filter(|&q| grid.is_free(q)) else {
            continue;
        };
        let row = edge_row(&text, d, to);
        if !row.contains("corner") {
            let tau = c.pheromone().tau(i, d.index());
            assert!(
                row.contains(&number(tau)),
                "{row:?} lacks τ {}",
                number(tau)
            );
        }
    }
    // Esc closes it; the keys act as before.
    a.press(KeyCode::Esc);
    assert_eq!(a.ui.inspect, None);
}

#[test]
fn a_click_on_the_chart_shows_that_iterations_line_of_a_headless_run() {
    for (w, h) in [(80, 24), (160, 50)] {
        let mut a = app_on(MAP, w, h);
        press_n(&mut a, KeyCode::Char('n'), 20);
        let chart = a.areas().chart;
        let (x, y) = (chart.right() - 3, chart.y + chart.height / 2);
        a.handle(mouse(MouseEventKind::Down(MouseButton::Left), x, y));
        let Some(Inspect::Iteration(k)) = a.ui.inspect else {
            panic!("{w}×{h}: the click opened {:?}", a.ui.inspect);
        };
        assert!((15..=20).contains(&k), "{k}");
        let mut c = headless(&a);
        for _ in 0..k {
            c.step(Grain::Iteration);
        }
        let s = c.stats().last().expect("k iterations").clone();
        let text = frame(&a);
        let opt = |v: Option<f64>| v.map_or("—".to_string(), number);
        for want in [
            format!("iteration {k}/{}", c.iterations_total()),
            format!("best {} · mean {}", opt(s.best), opt(s.mean)),
            format!(
                "succeeded {} · dead {} · q0 {:.3}",
                s.succeeded, s.dead, s.q0
            ),
            format!("τ_min {} · τ_max {}", opt(s.tau_min), opt(s.tau_max)),
        ] {
            assert!(text.contains(&want), "{w}×{h}: lacks {want:?}:\n{text}");
        }
    }
}

#[test]
fn inspector_on_the_moving_ant_80x24() {
    let mut a = app_on(MAP, 80, 24);
    press_n(&mut a, KeyCode::Char('n'), 6);
    press_n(&mut a, KeyCode::Char('.'), 9);
    a.press(KeyCode::Char('I'));
    insta::assert_snapshot!(frame(&a));
}

#[test]
fn inspector_on_the_moving_ant_160x50() {
    let mut a = app_on(MAP, 160, 50);
    press_n(&mut a, KeyCode::Char('n'), 6);
    press_n(&mut a, KeyCode::Char('.'), 9);
    a.press(KeyCode::Char('I'));
    insta::assert_snapshot!(frame(&a));
}

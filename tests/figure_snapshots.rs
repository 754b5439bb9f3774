//! The SVG text of every figure kind antlab writes, snapshotted (insta) from fixed inputs
//! that involve no colony run — so the snapshots change only when the drawing does: a chart
//! with error bars (sweep --svg and the report's sensitivity figures), a chart with bands
//! (the report's convergence figures), a map with paths (the report's path figures) and the
//! workbench's frame figure (render --svg).

use antlab::colony::Config;
use antlab::experiment::Optimum;
use antlab::experiment::stats::{Spread, TrialStats};
use antlab::experiment::sweep::{Sweep, SweepRow};
use antlab::figure::chart::{self, Chart, Panel, Point, Series};
use antlab::figure::map::{MapFigure, PathLayer};
use antlab::figure::style;
use antlab::grid::{Grid, Map, Pos, Problem};
use antlab::search::Algo;
use antlab::tui::app::{App, AppSetup};
use antlab::tui::svg::{Figure, figure};

fn stats(length: f64, turns: f64, conv: f64, spread: f64) -> TrialStats {
    let s = |m: f64| Spread {
        best: m - spread,
        mean: m,
        std: spread,
    };
    TrialStats {
        runs: 10,
        succeeded: 10,
        length: Some(s(length)),
        convergence: Some(s(conv)),
        turns_best: Some(turns as usize),
        turns_mean: Some(turns),
        turns_std: Some(spread / 2.0),
        best_path_turns: Some(turns as usize),
        success_rate: 1.0,
        seconds_per_run: 0.0,
        moves_per_run: 0.0,
    }
}

fn sweep(offset: f64) -> Sweep {
    let rows = [1.0, 2.0, 3.0, 4.0]
        .iter()
        .map(|&v| SweepRow {
            value: v,
            config: Config::default(),
            stats: stats(30.0 + offset + v / 2.0, 8.0 + v, 10.0 * v, 0.4 * v),
        })
        .collect();
    Sweep {
        param: "a".into(),
        runs: 10,
        seed: 1,
        rows,
        optimum: Optimum {
            length: Some(30.0),
            turns: Some(7),
        },
        interrupted: false,
    }
}

#[test]
fn sweep_chart_with_error_bars() {
    insta::assert_snapshot!(antlab::experiment::plot::svg(&sweep(0.0), "sweep of a"));
}

#[test]
fn sensitivity_chart_of_two_maps() {
    let (a, b) = (sweep(0.0), sweep(5.0));
    let c = antlab::experiment::plot::sweeps_chart(
        "Influence of a",
        &[("map one", &a), ("map two", &b)],
    );
    insta::assert_snapshot!(chart::svg(&c));
}

#[test]
fn convergence_chart_with_bands() {
    let series = |name: &str, start: f64| Series {
        name: name.into(),
        points: (1..=30)
            .map(|k| {
                (k > 2).then(|| Point {
                    x: k as f64,
                    y: 30.0 + start / k as f64,
                    spread: Some(start / (2.0 * k as f64)),
                })
            })
            .collect(),
    };
    let c = Chart {
        title: "Convergence".into(),
        panels: vec![Panel {
            title: "best length so far".into(),
            x_label: "iteration k".into(),
            y_label: "path length (cells)".into(),
            series: vec![series("aco", 40.0), series("msaaco", 10.0)],
            spread: chart::Spread::Band,
        }],
        caption: Some("band: ± 1 population std".into()),
    };
    insta::assert_snapshot!(chart::svg(&c));
}

fn small_grid() -> Grid {
    let mut g = Grid::new(6, 8);
    for p in [(1, 2), (2, 2), (3, 2), (3, 5), (4, 5)] {
        g.set_blocked(Pos::new(p.0, p.1), true);
    }
    g
}

#[test]
fn map_with_paths() {
    let g = small_grid();
    let path = |cells: &[(usize, usize)]| cells.iter().map(|&(r, c)| Pos::new(r, c)).collect();
    let f = MapFigure {
        title: "Best paths".into(),
        grid: &g,
        start: Pos::new(0, 0),
        target: Pos::new(5, 7),
        heat: None,
        paths: vec![
            PathLayer {
                id: "best-msaaco".into(),
                label: "msaaco".into(),
                cells: path(&[
                    (0, 0),
                    (0, 1),
                    (1, 1),
                    (2, 1),
                    (3, 1),
                    (4, 2),
                    (5, 3),
                    (5, 4),
                    (5, 5),
                    (5, 6),
                    (5, 7),
                ]),
                style: style(0),
                width: 2.2,
            },
            PathLayer {
                id: "astar".into(),
                label: "A*".into(),
                cells: path(&[
                    (0, 0),
                    (0, 1),
                    (0, 2),
                    (0, 3),
                    (1, 4),
                    (2, 5),
                    (2, 6),
                    (3, 7),
                    (4, 7),
                    (5, 7),
                ]),
                style: style(1),
                width: 1.6,
            },
        ],
        caption: Some("two paths".into()),
    };
    insta::assert_snapshot!(antlab::figure::map::svg(&f));
}

#[test]
fn workbench_figure_with_baselines_and_heat() {
    let map = Map::new(small_grid(), Some(Pos::new(0, 0)), Some(Pos::new(5, 7)));
    let setup = AppSetup {
        problem: Problem::unsaved(map, "small").unwrap(),
        preset: antlab::preset::builtin::builtin("msaaco").unwrap(),
        preset_path: None,
        config: Config::default(),
        seed: 1,
    };
    let app = App::new(setup).unwrap();
    let what = Figure {
        heat: true,
        best: true,
        iteration_best: false,
        baselines: vec![Algo::AStar, Algo::FewestTurns],
    };
    // No iteration has run: the initial pheromone (Eq. 11) and the two baselines.
    insta::assert_snapshot!(figure(&app, &what));
}

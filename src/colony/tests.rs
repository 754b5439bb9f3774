//! Engine-level tests: stepping grains and threads give the same run, guidance falls back
//! to the roulette wheel, live changes apply without a reset, and the edge cases end well.

use super::heuristic::adaptive_eta;
use super::*;
use crate::grid::{
    Diagonal, Dir, Grid, Map, MapFormat, Pos, check_path, euclidean, path_length, turns,
};

fn map(text: &str) -> (Grid, Pos, Pos) {
    let m = Map::parse(text, "test", MapFormat::Native).unwrap();
    (m.grid, m.start.unwrap(), m.target.unwrap())
}

const ROOMS: &str = "\
S.....#.....
......#.....
..##..#..#..
..##.....#..
.........#..
#####.####..
.....#......
..#..#..##..
..#.....##..
..#..#......
.....#.....T
";

/// The project's own maps (maps/), so the engine's tests need nothing from outside the clone.
const MAZE: &str = include_str!("../../maps/maze.txt");
const PAPER30: &str = include_str!("../../maps/paper30.txt");
const U_TRAP: &str = include_str!("../../maps/u-trap.txt");

/// `text` repeated `k` × `k` times, with S in the top-left copy and T in the bottom-right
/// one: a large map with real obstacles from a small one.
fn tiled(text: &str, k: usize) -> (Grid, Pos, Pos) {
    let (small, s, t) = map(text);
    let (rows, cols) = (small.rows(), small.cols());
    let mut g = Grid::new(rows * k, cols * k);
    for r in 0..rows * k {
        for c in 0..cols * k {
            g.set_blocked(Pos::new(r, c), !small.is_free(Pos::new(r % rows, c % cols)));
        }
    }
    let far = |p: Pos| Pos::new(p.row + rows * (k - 1), p.col + cols * (k - 1));
    (g, s, far(t))
}

fn colony(text: &str, config: Config, seed: u64) -> Colony {
    let (g, s, t) = map(text);
    Colony::new(&g, s, t, config, seed).unwrap()
}

fn small(variant: Variant) -> Config {
    let mut c = Config::variant(variant);
    c.params.ants = 12;
    c.params.iterations = 15;
    c
}

fn json(r: &RunResult) -> String {
    serde_json::to_string(r).unwrap()
}

#[test]
fn four_stepping_grains_give_identical_runs() {
    for variant in Variant::ALL {
        for dead_end in [DeadEnd::Die, DeadEnd::Backtrack] {
            let mut config = small(variant);
            config.strategies.dead_end = dead_end;
            let whole = json(&colony(ROOMS, config.clone(), 42).run());
            for grain in [Grain::Iteration, Grain::Ant, Grain::Move] {
                let mut c = colony(ROOMS, config.clone(), 42);
                while c.step(grain) {}
                assert_eq!(
                    json(&c.result()),
                    whole,
                    "{variant:?} {dead_end:?} by {grain:?}"
                );
            }
            // Mixed: a few moves, an ant, then iterations.
            let mut c = colony(ROOMS, config.clone(), 42);
            for _ in 0..7 {
                c.step(Grain::Move);
            }
            c.step(Grain::Ant);
            c.step(Grain::Move);
            while c.step(Grain::Iteration) {}
            assert_eq!(json(&c.result()), whole, "{variant:?} mixed");
        }
    }
}

#[test]
fn thread_count_does_not_change_the_run() {
    let mut config = Config::default();
    config.params.ants = 40;
    config.params.iterations = 20;
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut c = colony(ROOMS, config.clone(), 7);
            c.set_parallel_min_moves(0); // always spread the ants over the threads
            json(&c.run())
        })
    };
    let one = on(1);
    assert_eq!(one, on(4));
    assert_eq!(one, on(3));
    // The default threshold (sequential on a map this small) gives the same run.
    assert_eq!(one, json(&colony(ROOMS, config.clone(), 7).run()));
}

#[test]
fn eager_and_lazy_pheromone_updates_give_identical_runs() {
    for variant in Variant::ALL {
        for dead_end in [DeadEnd::Die, DeadEnd::Backtrack] {
            for rule in [Diagonal::NoCornerCut, Diagonal::Never] {
                let mut config = small(variant);
                config.strategies.dead_end = dead_end;
                config.params.diagonal = rule;
                config.params.iterations = 40;
                let run = |eager: Option<bool>| {
                    let mut c = colony(ROOMS, config.clone(), 3);
                    c.force_eager_updates(eager);
                    let r = json(&c.run());
                    let edges: Vec<u64> =
                        c.pheromone().edges().iter().map(|t| t.to_bits()).collect();
                    (r, edges, c.pheromone().limits())
                };
                let what = format!("{variant:?} {dead_end:?} {rule}");
                let eager = run(Some(true));
                assert_eq!(eager, run(Some(false)), "{what}: lazy");
                assert_eq!(eager, run(None), "{what}: chosen per update");
                // Move by move, the weights the moving ant sees are the same too.
                let (mut a, mut b) = (colony(ROOMS, config.clone(), 4), colony(ROOMS, config, 4));
                a.force_eager_updates(Some(true));
                b.force_eager_updates(Some(false));
                for _ in 0..3000 {
                    assert_eq!(a.next_move(), b.next_move(), "{what}");
                    if !(a.step(Grain::Move) && b.step(Grain::Move)) {
                        break;
                    }
                }
            }
        }
    }
}

#[test]
fn different_seeds_differ() {
    let a = json(&colony(ROOMS, small(Variant::Aco), 1).run());
    let b = json(&colony(ROOMS, small(Variant::Aco), 2).run());
    assert_ne!(a, b);
}

/// Diagonal steps of a path of positions.
fn diagonal_steps(path: &[Pos]) -> usize {
    path.windows(2)
        .filter(|w| w[0].row != w[1].row && w[0].col != w[1].col)
        .count()
}

/// Without η', `eta_distance = step` (η = 1/d_ij: a diagonal weighs (1/√2)^7 ≈ 0.088 of a
/// straight step) keeps plain ACO on axis-aligned paths through an open room, while `target`
/// (η = 1/d_jT) walks the diagonal towards T: a shorter best path with many more diagonal
/// steps, on every seed tried; and the reading is read nowhere once η' is on.
#[test]
fn eta_distance_target_walks_diagonals_where_step_does_not() {
    let room = "S.........\n..........\n..........\n..........\n..........\n\
                ..........\n..........\n..........\n..........\n.........T\n";
    for seed in 1..4 {
        let run = |eta: EtaDistance| {
            let mut config = small(Variant::Aco);
            config.strategies.eta_distance = eta;
            let r = colony(room, config, seed).run();
            (
                r.best_length.expect("an open room is crossed"),
                diagonal_steps(&r.path),
            )
        };
        let ((step_len, step_diag), (target_len, target_diag)) =
            (run(EtaDistance::Step), run(EtaDistance::Target));
        assert!(
            target_len < step_len - 1.0,
            "seed {seed}: {target_len} against {step_len}"
        );
        assert!(
            target_diag >= step_diag + 4,
            "seed {seed}: {target_diag} against {step_diag}"
        );
    }
    let mut on = small(Variant::Aco2);
    let step = json(&colony(ROOMS, on.clone(), 5).run());
    on.strategies.eta_distance = EtaDistance::Target;
    assert_eq!(json(&colony(ROOMS, on, 5).run()), step);
}

#[test]
fn best_path_is_legal_and_measured_right() {
    let mut found = 0;
    for variant in Variant::ALL {
        for rule in Diagonal::ALL {
            for seed in 0..4 {
                let mut config = small(variant);
                config.params.diagonal = rule;
                let (g, s, t) = map(ROOMS);
                let mut c = Colony::new(&g, s, t, config, seed).unwrap();
                let r = c.run();
                for it in &r.iterations {
                    assert_eq!(it.succeeded + it.dead, 12);
                }
                if !r.found {
                    continue;
                }
                found += 1;
                check_path(&g, &r.path, s, t, rule).unwrap();
                let len = r.best_length.unwrap();
                assert!((len - path_length(&r.path)).abs() < 1e-9);
                assert_eq!(r.turns, Some(turns(&r.path)));
                assert!(r.convergence_iteration.unwrap() >= 1);
                assert_eq!(r.iterations.len(), 15);
                let conv = r.convergence_iteration.unwrap();
                assert!(r.iterations[conv - 1].best_so_far.unwrap() <= len + 1e-9);
                if conv > 1 {
                    assert!(
                        r.iterations[conv - 2]
                            .best_so_far
                            .is_none_or(|b| b > len + 1e-9)
                    );
                }
            }
        }
    }
    // 5 variants × 4 rules × 4 seeds; plain ACO with 12 ants may miss now and then.
    assert!(found >= 70, "only {found} of 80 runs found a path");
}

#[test]
fn guided_candidates_and_fallback_when_all_three_are_blocked() {
    // S at (1,1), T to the lower right: guidance keeps E, S, SE; block all three.
    let text = "\
.....
.S#..
.##..
.....
....T
";
    let mut config = Config::variant(Variant::Aco1);
    config.params.diagonal = Diagonal::Always;
    let mut c = colony(text, config, 3);
    let view = c.next_move().expect("first ant waits at S");
    assert!(view.fallback);
    let cells: Vec<Pos> = view.candidates.iter().map(|v| v.cell).collect();
    assert_eq!(
        cells,
        vec![
            Pos::new(0, 2),
            Pos::new(0, 1),
            Pos::new(0, 0),
            Pos::new(1, 0),
            Pos::new(2, 0)
        ]
    );
    assert!(view.candidates.iter().all(|v| !v.guided));
    let total: f64 = view.candidates.iter().map(|v| v.probability).sum();
    assert!((total - 1.0).abs() < 1e-12);
    c.step(Grain::Move);
    assert!(cells.contains(&c.grid().pos(c.ants()[0].position())));

    // Without the block the three guided moves are the only ones with a chance.
    let open = ".....\n.S...\n.....\n.....\n....T\n";
    let c = colony(open, Config::variant(Variant::Aco1), 3);
    let view = c.next_move().unwrap();
    assert!(!view.fallback);
    let guided: Vec<Dir> = view
        .candidates
        .iter()
        .filter(|v| v.guided)
        .map(|v| v.dir)
        .collect();
    assert_eq!(guided, vec![Dir::E, Dir::S, Dir::SE]);
    for v in &view.candidates {
        assert_eq!(v.probability > 0.0, v.guided, "{v:?}");
    }
}

#[test]
fn live_change_of_a_applies_to_the_next_move() {
    let mut c = colony(ROOMS, Config::variant(Variant::Aco2), 5);
    for _ in 0..3 {
        c.step(Grain::Move);
    }
    let mut config = c.config().clone();
    config.params.a = 4.0;
    assert!(!c.reconfigure(config).unwrap(), "a number does not restart");
    assert_eq!(c.current_iteration(), 1);
    assert_eq!(c.ants()[0].path().len(), 4, "the ant kept its walk");
    let view = c.next_move().unwrap();
    let ant = &c.ants()[0];
    let path = c.positions(ant.path());
    let last = Dir::between(path[path.len() - 2], path[path.len() - 1]).unwrap();
    let (s, t) = (c.start(), c.target());
    let p = &c.config().params;
    for v in &view.candidates {
        let turn = v.dir != last;
        let eta = adaptive_eta(
            p,
            euclidean(s, v.cell),
            euclidean(v.cell, t),
            euclidean(s, t),
            turn,
        );
        let tau = c.pheromone().tau(c.grid().index(view.from), v.dir.index());
        let expect = tau * eta.powi(7);
        assert!(
            (v.weight / expect - 1.0).abs() < 1e-12,
            "{v:?} expected {expect}"
        );
    }
    // A strategy switch restarts (same seed).
    let mut config = c.config().clone();
    config.strategies.deterministic_transition = true;
    assert!(c.reconfigure(config).unwrap());
    assert_eq!(c.moves(), 0);
}

#[test]
fn changing_ants_takes_effect_next_iteration() {
    let mut c = colony(ROOMS, small(Variant::MsAaco), 9);
    c.step(Grain::Move);
    let mut config = c.config().clone();
    config.params.ants = 5;
    c.reconfigure(config).unwrap();
    assert_eq!(c.ants().len(), 12);
    c.step(Grain::Iteration);
    assert_eq!(c.stats()[0].succeeded + c.stats()[0].dead, 12);
    c.step(Grain::Iteration);
    assert_eq!(c.stats()[1].succeeded + c.stats()[1].dead, 5);
}

#[test]
fn unreachable_target_ends_with_nothing_found() {
    let text = "S..#...\n...#...\n...#.T.\n...#...\n";
    for variant in Variant::ALL {
        for dead_end in [DeadEnd::Die, DeadEnd::Backtrack] {
            let mut config = small(variant);
            config.strategies.dead_end = dead_end;
            let r = colony(text, config, 1).run();
            assert!(!r.found);
            assert!(r.best_length.is_none() && r.path.is_empty());
            assert_eq!(r.iterations.len(), 15);
            assert!(
                r.iterations
                    .iter()
                    .all(|i| i.dead == 12 && i.succeeded == 0)
            );
        }
    }
}

#[test]
fn start_equal_to_target_and_one_cell_map() {
    let (g, s, _) = map("S..\n...\n..T\n");
    let mut c = Colony::new(&g, s, s, small(Variant::MsAaco), 1).unwrap();
    let r = c.run();
    assert!(r.found);
    assert_eq!(r.best_length, Some(0.0));
    assert_eq!(r.path, vec![s]);
    let one = Grid::new(1, 1);
    let p = Pos::new(0, 0);
    let r = Colony::new(&one, p, p, Config::default(), 0).unwrap().run();
    assert_eq!(r.best_length, Some(0.0));
    assert!(r.iterations.iter().all(|i| i.q0.is_finite()));
}

#[test]
fn bad_endpoints_and_params_are_refused() {
    let (g, s, _) = map("S#.\n...\n..T\n");
    assert_eq!(
        Colony::new(&g, s, Pos::new(0, 1), Config::default(), 0).unwrap_err(),
        ColonyError::BadTarget(Pos::new(0, 1))
    );
    assert!(Colony::new(&g, Pos::new(9, 9), s, Config::default(), 0).is_err());
    let mut config = Config::default();
    config.params.rho = 1.0;
    assert!(matches!(
        Colony::new(&g, s, Pos::new(2, 2), config, 0),
        Err(ColonyError::Param(_))
    ));
}

#[test]
fn pheromone_stays_finite_at_parameter_edges() {
    let edges: Vec<(&str, &str)> = vec![
        ("rho", "0.000001"),
        ("rho", "0.999999"),
        ("beta", "0"),
        ("alpha", "0"),
        ("q0_initial", "0"),
        ("q0_initial", "1"),
        ("ants", "1"),
        ("iterations", "1"),
        ("w_hmin", "0.9"),
        ("q", "0"),
        ("alpha", "50"),
        ("beta", "50"),
    ];
    for variant in [Variant::Aco, Variant::MsAaco] {
        for (name, value) in &edges {
            let mut config = small(variant);
            config.set(name, value).unwrap();
            let (g, s, t) = map(ROOMS);
            let mut c = Colony::new(&g, s, t, config, 11).unwrap();
            let r = c.run();
            assert!(
                c.pheromone()
                    .edges()
                    .iter()
                    .all(|t| t.is_finite() && *t >= 0.0),
                "{variant:?} {name}={value}"
            );
            if r.found {
                check_path(&g, &r.path, s, t, Diagonal::NoCornerCut).unwrap();
            }
        }
    }
}

#[test]
fn bounds_clamp_after_each_update() {
    let mut c = colony(ROOMS, small(Variant::MsAaco), 2);
    c.step(Grain::Iteration);
    let st = &c.stats()[0];
    let (lo, hi) = (st.tau_min.unwrap(), st.tau_max.unwrap());
    let (want_lo, want_hi) = pheromone::bounds(0.2, st.best.unwrap(), 400.0);
    assert_eq!((lo, hi), (want_lo, want_hi));
    let nb = c.neighbourhood();
    for i in 0..c.grid().len() {
        for (d, _) in nb.moves(i) {
            let t = c.pheromone().tau(i, d);
            assert!(t >= lo && t <= hi, "edge {i}/{d}: {t}");
        }
    }
}

/// (index, length, turns) of every ant of the last iteration that reached T.
fn arrived(c: &Colony) -> Vec<(usize, f64, usize)> {
    c.ants()
        .iter()
        .enumerate()
        .filter(|(_, a)| a.status() == AntStatus::Arrived)
        .map(|(i, a)| (i, a.length(), turns(&c.positions(a.path()))))
        .collect()
}

/// An open 3×4 room from (0,0) to (1,3): many shortest paths (one diagonal, two straight
/// steps) with one or two turns, so equal-length ties are common.
const TIES: &str = "S...\n...T\n....\n";

#[test]
fn iteration_best_breaks_length_ties_by_the_rule() {
    let mut first_bends_more = 0;
    for seed in 0..30 {
        for rule in [BestTiebreak::FewerTurns, BestTiebreak::First] {
            let mut config = small(Variant::Aco);
            config.params.ants = 20;
            config.strategies.best_tiebreak = rule;
            let mut c = colony(TIES, config, seed);
            c.step(Grain::Iteration);
            let all = arrived(&c);
            let shortest = all.iter().map(|a| a.1).fold(f64::INFINITY, f64::min);
            let tied: Vec<_> = all.iter().filter(|a| a.1 <= shortest + 1e-9).collect();
            let fewest = tied.iter().map(|a| a.2).min().unwrap();
            let ib = c.iteration_best().unwrap();
            assert!(ib.length <= shortest + 1e-9);
            match rule {
                BestTiebreak::FewerTurns => assert_eq!(ib.turns, fewest, "seed {seed}"),
                BestTiebreak::First => {
                    assert_eq!(ib.cells, c.ants()[tied[0].0].path(), "seed {seed}")
                }
            }
            if tied[0].2 > fewest {
                first_bends_more += 1;
            }
        }
    }
    assert!(
        first_bends_more > 0,
        "no tie where the first ant bends more: the test would not see the rule"
    );
}

#[test]
fn best_so_far_breaks_length_ties_by_the_rule() {
    let mut later_bends_less = 0;
    for seed in 0..20 {
        for rule in [BestTiebreak::FewerTurns, BestTiebreak::First] {
            let mut config = small(Variant::Aco);
            config.params.ants = 3;
            config.strategies.best_tiebreak = rule;
            let mut c = colony(TIES, config, seed);
            let mut bests = Vec::new();
            while c.step(Grain::Iteration) {
                if let Some(ib) = c.iteration_best() {
                    bests.push(ib.clone());
                }
            }
            let best = c.best().unwrap();
            let tied: Vec<_> = bests
                .iter()
                .filter(|b| b.length <= best.length + 1e-9)
                .collect();
            let fewest = tied.iter().map(|b| b.turns).min().unwrap();
            match rule {
                BestTiebreak::FewerTurns => {
                    assert_eq!(best.turns, fewest, "seed {seed}");
                    let first_fewest = tied.iter().find(|b| b.turns == fewest).unwrap();
                    assert_eq!(best.iteration, first_fewest.iteration, "seed {seed}");
                }
                BestTiebreak::First => assert_eq!(best.iteration, tied[0].iteration),
            }
            if tied[0].turns > fewest {
                later_bends_less += 1;
            }
        }
    }
    assert!(later_bends_less > 0, "no later equal path with fewer turns");
}

#[test]
fn cell_turns_counts_as_turns_on_every_width() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for cols in 1..=6usize {
        let rows = 5;
        let grid = Grid::new(rows, cols);
        for _ in 0..200 {
            // A random walk of single moves (any of the eight that stays on the map).
            let mut at = Pos::new(
                rng.next_u64() as usize % rows,
                rng.next_u64() as usize % cols,
            );
            let mut cells = vec![grid.index(at)];
            for _ in 0..(rng.next_u64() % 12) {
                let d = Dir::ALL[rng.next_u64() as usize % 8];
                let (dr, dc) = d.delta();
                let (r, c) = (at.row as isize + dr, at.col as isize + dc);
                if (0..rows as isize).contains(&r) && (0..cols as isize).contains(&c) {
                    at = Pos::new(r as usize, c as usize);
                    cells.push(grid.index(at));
                }
            }
            let positions: Vec<Pos> = cells.iter().map(|&c| grid.pos(c)).collect();
            assert_eq!(
                engine::cell_turns(&grid, &cells),
                turns(&positions),
                "{cols} columns: {positions:?}"
            );
        }
    }
}

/// The pheromone and heuristic a colony shows (τ and τ^α per edge, the heat overlay's
/// per-cell τ, the moving ant's candidate weights τ^α·η^β) are bit for bit the same whether
/// its per-cell tables were filled at set-up or are filled as the ants first read them,
/// for the cells the ants touched and those they never reached, at every stage of a run.
#[test]
fn lazily_filled_tables_read_as_the_eager_ones() {
    let mut g = Grid::new(40, 45);
    for i in 0..g.len() {
        let p = g.pos(i);
        g.set_blocked(p, (i * 7919 + p.row) % 13 < 2);
    }
    let (s, t) = (Pos::new(1, 1), Pos::new(30, 38));
    g.set_blocked(s, false);
    g.set_blocked(t, false);
    let same_views = |a: &Colony, b: &Colony, what: &str| {
        let (pa, pb) = (a.pheromone(), b.pheromone());
        for cell in 0..g.len() {
            for d in 0..8 {
                let (x, y) = (pa.tau(cell, d), pb.tau(cell, d));
                assert_eq!(
                    x.to_bits(),
                    y.to_bits(),
                    "{what}: τ of cell {cell} edge {d}"
                );
                let (x, y) = (pa.tau_alpha(cell, d), pb.tau_alpha(cell, d));
                assert_eq!(
                    x.to_bits(),
                    y.to_bits(),
                    "{what}: τ^α of cell {cell} edge {d}"
                );
            }
        }
        // The heat overlay on copies: asking for it makes later updates eager.
        let bits = |c: &Colony| -> Vec<u64> {
            let c = c.clone();
            c.cell_pheromone().iter().map(|t| t.to_bits()).collect()
        };
        assert_eq!(bits(a), bits(b), "{what}: per-cell τ");
        assert_eq!(a.next_move(), b.next_move(), "{what}: candidates");
    };
    let mut checked = 0;
    for variant in Variant::ALL {
        for (dead_end, alpha) in [(DeadEnd::Die, 1.0), (DeadEnd::Backtrack, 1.5)] {
            let mut config = small(variant);
            config.params.ants = 6;
            config.params.iterations = 5;
            config.params.alpha = alpha;
            config.strategies.dead_end = dead_end;
            let build = |eager_cells| Colony::build(&g, s, t, config.clone(), 9, eager_cells);
            let (mut lazy, mut eager) = (build(0).unwrap(), build(usize::MAX).unwrap());
            let what = format!("{variant:?} {dead_end:?}");
            same_views(&lazy, &eager, &format!("{what} at set-up"));
            for k in 0..400 {
                lazy.step(Grain::Move);
                eager.step(Grain::Move);
                if k % 101 == 0 {
                    same_views(&lazy, &eager, &format!("{what} move {k}"));
                }
            }
            for grain in [Grain::Ant, Grain::Iteration, Grain::Iteration] {
                lazy.step(grain);
                eager.step(grain);
                same_views(&lazy, &eager, &format!("{what} after {grain:?}"));
                checked += 1;
            }
            // The workbench's overlay from here on: eager updates of a lazily set-up map.
            assert_eq!(lazy.cell_pheromone(), eager.cell_pheromone());
            assert_eq!(json(&lazy.run()), json(&eager.run()), "{what}");
            same_views(&lazy, &eager, &format!("{what} at the end"));
        }
    }
    assert!(checked >= 3 * Variant::ALL.len() * 2, "{checked}");
}

/// A colony whose tables are filled as its ants first read them (a map above
/// `EAGER_CELLS`) runs as one whose tables were all filled at set-up: the same JSON and the
/// same pheromone on every edge at the end, by iterations, by ants and by moves, on one and
/// two threads, with dying and backtracking ants and with the η', τ^α and travelled forms.
#[test]
fn lazy_set_up_gives_the_eager_runs() {
    let (rooms, s, t) = map(ROOMS);
    // paper30 tiled 5 × 5 (150 × 150) is above EAGER_CELLS: Colony::new sets it up lazily.
    let maps = [
        ("rooms", (rooms, s, t)),
        ("maze", map(MAZE)),
        ("paper30 × 25", tiled(PAPER30, 5)),
    ];
    assert!(maps[2].1.0.len() > lazy_cells::EAGER_CELLS);
    let settings: &[&[&str]] = &[
        &[],
        &["dead_end=backtrack", "alpha=1.5"],
        &["start_distance=travelled", "pheromone_bounds=false"],
        &["nonuniform_pheromone=false", "diagonal=always"],
    ];
    let mut compared = 0;
    for (name, (g, s, t)) in &maps {
        for (i, set) in settings.iter().enumerate() {
            let mut config = Config::default();
            config.params.ants = 8;
            // On the small map enough iterations for the η' table to be completed
            // (Heuristic::fill_all) partway through.
            config.params.iterations = if *name == "rooms" { 24 } else { 4 };
            for a in *set {
                config.set_assignment(a).unwrap();
            }
            let build = |eager_cells: usize| {
                Colony::build(g, *s, *t, config.clone(), 5 + i as u64, eager_cells).unwrap()
            };
            let outcome = |c: &mut Colony, grain: Grain| {
                while c.step(grain) {}
                let edges: Vec<u64> = c.pheromone().edges().iter().map(|t| t.to_bits()).collect();
                (json(&c.result()), edges, c.moves())
            };
            let eager = outcome(&mut build(usize::MAX), Grain::Iteration);
            let what = format!("{name} {set:?}");
            for grain in [Grain::Run, Grain::Ant, Grain::Move] {
                assert!(
                    eager == outcome(&mut build(0), grain),
                    "{what}: lazy by {grain:?}"
                );
            }
            for threads in [1, 2] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                let lazy = pool.install(|| {
                    let mut c = build(0);
                    c.set_parallel_min_moves(0);
                    outcome(&mut c, Grain::Run)
                });
                assert!(eager == lazy, "{what}: lazy on {threads} threads");
            }
            compared += 1;
        }
    }
    assert_eq!(compared, maps.len() * settings.len());
}

/// Skipping the visited marks on guided steps from the ant's peak potential (`Ahead`)
/// changes no run: with it and without, the same JSON, pheromone and moves, on maps with
/// traps, rooms and random obstacles, with S and T placed so that the guided directions
/// do and do not admit a potential, dying and backtracking, each guidance rule and
/// reference, stepped by run and by move.
#[test]
fn looking_ahead_changes_no_run() {
    let (trap, trap_s, trap_t) = map(U_TRAP);
    let (rooms, s, t) = map(ROOMS);
    let mut maps = vec![
        (trap.clone(), trap_s, trap_t),
        (trap, Pos::new(19, 0), Pos::new(0, 19)),
        (rooms.clone(), s, t),
        (rooms.clone(), t, s),
        // S and T in one row, then in one column: no potential for rule `both`.
        (rooms.clone(), Pos::new(0, 0), Pos::new(0, 11)),
        (rooms, Pos::new(0, 0), Pos::new(10, 0)),
    ];
    // Random 14×17 maps, a quarter blocked, S and T at random free cells.
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    while maps.len() < 12 {
        let mut g = Grid::new(14, 17);
        for r in 0..14 {
            for c in 0..17 {
                g.set_blocked(Pos::new(r, c), next() % 4 == 0);
            }
        }
        let free: Vec<Pos> = (0..g.len())
            .map(|i| g.pos(i))
            .filter(|&p| g.is_free(p))
            .collect();
        let (s, t) = (
            free[next() as usize % free.len()],
            free[next() as usize % free.len()],
        );
        if s != t {
            maps.push((g, s, t));
        }
    }
    let settings: &[&[&str]] = &[
        &[],
        &["dead_end=backtrack"],
        &["guidance_rule=either"],
        &["guidance_reference=current", "dead_end=backtrack"],
        &["deterministic_transition=false", "adaptive_heuristic=false"],
    ];
    let mut looked_ahead = 0;
    for (m, (g, s, t)) in maps.iter().enumerate() {
        for set in settings {
            let mut config = Config::default();
            config.params.ants = 10;
            config.params.iterations = 12;
            for a in *set {
                config.set_assignment(a).unwrap();
            }
            let outcome = |look_ahead: bool, grain: Grain| {
                let mut c = Colony::new(g, *s, *t, config.clone(), 3 + m as u64).unwrap();
                c.set_look_ahead(look_ahead);
                while c.step(grain) {}
                let edges: Vec<u64> = c.pheromone().edges().iter().map(|t| t.to_bits()).collect();
                (json(&c.result()), edges, c.moves())
            };
            let plain = outcome(false, Grain::Run);
            for grain in [Grain::Run, Grain::Move] {
                assert!(
                    plain == outcome(true, grain),
                    "map {m} {s}→{t} {set:?} by {grain:?}"
                );
            }
            let c = Colony::new(g, *s, *t, config.clone(), 1).unwrap();
            looked_ahead += usize::from(c.looks_ahead());
        }
    }
    // The comparison covered runs that did skip marks, and runs that could not.
    assert!(looked_ahead >= 10, "{looked_ahead}");
    assert!(looked_ahead < maps.len() * settings.len());
}

/// A restarted colony keeps its tables (η′, the initial τ computed so far, the marks) but
/// runs as a new one with the same seed: the same JSON, pheromone on every edge and moves,
/// whether it restarts after a whole run, partway through an iteration or after numbers
/// changed live, set up eagerly or lazily, with dying and backtracking ants, α ≠ 1, the
/// travelled form of η′ and the uniform initial τ.
#[test]
fn a_restarted_colony_runs_as_a_new_one() {
    let (rooms, s, t) = map(ROOMS);
    // A wide open map with S and T close together: not stored at set-up, its ants read a
    // few hundred of its cells, so a restart puts back only the cells written.
    let wide = (Grid::new(160, 160), Pos::new(3, 2), Pos::new(11, 15));
    let maps = [
        ("rooms", (rooms, s, t)),
        ("paper30", map(PAPER30)),
        ("wide", wide),
    ];
    let settings: &[&[&str]] = &[
        &[],
        &["dead_end=backtrack", "alpha=1.5"],
        &["start_distance=travelled", "pheromone_bounds=false"],
        &["nonuniform_pheromone=false", "diagonal=always"],
    ];
    let outcome = |c: &mut Colony| {
        while c.step(Grain::Iteration) {}
        let edges: Vec<u64> = c.pheromone().edges().iter().map(|t| t.to_bits()).collect();
        (json(&c.result()), edges, c.moves())
    };
    let mut compared = 0;
    for (name, (g, s, t)) in &maps {
        for set in settings {
            let mut config = Config::default();
            config.params.ants = 8;
            config.params.iterations = if *name == "rooms" { 20 } else { 4 };
            for a in *set {
                config.set_assignment(a).unwrap();
            }
            for eager_cells in [usize::MAX, 0] {
                let build = |seed: u64| {
                    Colony::build(g, *s, *t, config.clone(), seed, eager_cells).unwrap()
                };
                let fresh = outcome(&mut build(7));
                let what = format!("{name} {set:?} eager_cells {eager_cells}");
                // After a whole run with another seed.
                let mut c = build(1);
                outcome(&mut c);
                c.restart(7);
                assert!(fresh == outcome(&mut c), "{what}: restarted after a run");
                // Partway through an iteration, and then once more.
                let mut c = build(2);
                c.step(Grain::Iteration);
                for _ in 0..37 {
                    c.step(Grain::Move);
                }
                c.restart(7);
                assert!(fresh == outcome(&mut c), "{what}: restarted partway");
                c.restart(7);
                assert!(fresh == outcome(&mut c), "{what}: restarted twice");
                // After numbers changed live (η′ rebuilt, α set), a restart runs as a new
                // colony with the changed settings.
                let mut changed = config.clone();
                for a in ["alpha=1.3", "beta=5", "a=2", "rho=0.3"] {
                    changed.set_assignment(a).unwrap();
                }
                let mut c = build(3);
                c.step(Grain::Iteration);
                assert!(
                    !c.reconfigure(changed.clone()).unwrap(),
                    "{what}: no restart"
                );
                c.step(Grain::Ant);
                c.restart(7);
                let mut new = Colony::build(g, *s, *t, changed, 7, eager_cells).unwrap();
                assert!(
                    outcome(&mut new) == outcome(&mut c),
                    "{what}: restarted after changes"
                );
                compared += 1;
            }
        }
    }
    assert_eq!(compared, maps.len() * settings.len() * 2);
}

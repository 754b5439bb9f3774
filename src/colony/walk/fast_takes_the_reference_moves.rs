//! The fast walk takes exactly the moves of the reference move. On random maps (open,
//! cluttered, one cell wide), with random S and T, every switch and option at random (both
//! `eta_distance` readings, both dead-end rules, every diagonal rule), random numbers, random
//! seeds, tables computed at set-up or filled as read, pheromone updated eagerly or lazily,
//! with and without the look-ahead, and stepped by moves, by ants and by iterations: after
//! every step the colony's ants stand where ants walked by the reference alone
//! ([`PlainAnt`]) stand — the same path, status, length to the bit, backtracks, last step and
//! position in their random stream. The ways the fast walk took are counted
//! ([`super::tally`]); the test fails when one was never taken, or when too few moves were
//! checked.
//!
//! `PROPTEST_CASES=N` runs N cases instead of the default (the long mode:
//! `PROPTEST_CASES=20000 cargo test --release --lib fast_takes_the_reference_moves`).

use super::reference::PlainAnt;
use super::streams::ant_rng;
use super::tally::{self, Way};
use crate::colony::lazy_cells::EAGER_CELLS;
use crate::colony::params::{
    BestTiebreak, Config, DeadEnd, Deposit, EtaDistance, GuidanceReference, GuidanceRule,
    Q0Schedule, StartDistance,
};
use crate::colony::{AntStatus, Colony, Grain};
use crate::grid::{Diagonal, Grid, Pos};
use proptest::prelude::*;
use proptest::test_runner::{Config as RunnerConfig, RngSeed, TestCaseError, TestRunner};
use rand::Rng;

/// Cases in a default run, and the moves they must check at least.
const CASES: u32 = 500;
const MIN_MOVES: u64 = 100_000;

/// One random problem, setting and way of stepping it.
#[derive(Clone, Debug)]
struct Case {
    grid: Grid,
    start: Pos,
    target: Pos,
    config: Config,
    seed: u64,
    /// Tables filled as read (a colony built as for a map above `EAGER_CELLS`).
    lazy_tables: bool,
    /// Every update eager, every one lazy, or chosen per update.
    updates: Option<bool>,
    look_ahead: bool,
    /// Spread an iteration's ants over the threads whenever there are some.
    threads: bool,
    /// The grains to step by, in turn: 0 a move, 1 an ant, 2 an iteration.
    grains: Vec<u8>,
}

/// A map of 1 to 18 rows and columns, open to cluttered, with S and T free.
fn problem() -> impl Strategy<Value = (Grid, Pos, Pos)> {
    (1usize..=18, 1usize..=18, 0u32..=45).prop_flat_map(|(rows, cols, density)| {
        let cells = rows * cols;
        (prop::collection::vec(0u32..100, cells), 0..cells, 0..cells).prop_map(
            move |(draws, s, t)| {
                let blocked: Vec<bool> = draws.iter().map(|&d| d < density).collect();
                let mut grid = Grid::from_blocked(rows, cols, blocked);
                let (start, target) = (grid.pos(s), grid.pos(t));
                grid.set_blocked(start, false);
                grid.set_blocked(target, false);
                (grid, start, target)
            },
        )
    })
}

/// Every switch and option at random, and numbers from their edges to their middles.
fn config() -> impl Strategy<Value = Config> {
    // Guidance from S under rule `both` (MsAACO's, the one with a peak table) three times
    // in four.
    let often = || prop::sample::select(vec![0usize, 0, 0, 1]);
    let switches = (
        prop::sample::select(vec![true, true, true, false]),
        prop::array::uniform4(any::<bool>()),
    )
        .prop_map(|(guided, [a, b, c, d])| [guided, a, b, c, d]);
    let options = (
        often(),
        often(),
        0..2usize,
        0..3usize,
        0..3usize,
        0..2usize,
        0..2usize,
        0..2usize,
        0..4usize,
    );
    let numbers = (
        1usize..=14,
        1usize..=7,
        prop::sample::select(vec![1.0, 0.0, 0.5, 1.1, 2.0, 3.5]),
        prop::sample::select(vec![7.0, 0.0, 1.0, 2.5, 6.0, 12.0]),
        0.05f64..0.9,
        prop::sample::select(vec![1.0, 0.0, 2.5, 100.0]),
        prop::sample::select(vec![0.5, 0.0, 1.0, 0.2, 0.9]),
        prop::sample::select(vec![1.0, 0.0, 3.0]),
        (0.0f64..=1.0, 0.0f64..=1.0),
        prop::sample::select(vec![1.0, 0.0, 2.5]),
        prop::sample::select(vec![400.0, 1.0, 20.0]),
        prop::sample::select(vec![0.7, 0.0, 0.3, 1.0]),
    );
    (switches, options, numbers).prop_map(|(sw, o, n)| {
        let mut c = Config::default();
        let s = &mut c.strategies;
        [
            s.direction_guidance,
            s.adaptive_heuristic,
            s.deterministic_transition,
            s.nonuniform_pheromone,
            s.pheromone_bounds,
        ] = sw;
        s.guidance_rule = GuidanceRule::ALL[o.0];
        s.guidance_reference = GuidanceReference::ALL[o.1];
        s.start_distance = StartDistance::ALL[o.2];
        s.q0_schedule = Q0Schedule::ALL[o.3];
        s.deposit = Deposit::ALL[o.4];
        s.dead_end = DeadEnd::ALL[o.5];
        s.best_tiebreak = BestTiebreak::ALL[o.6];
        s.eta_distance = EtaDistance::ALL[o.7];
        let p = &mut c.params;
        p.diagonal = Diagonal::ALL[o.8];
        (
            p.ants,
            p.iterations,
            p.alpha,
            p.beta,
            p.rho,
            p.q,
            p.q0_initial,
            p.a,
        ) = (n.0, n.1, n.2, n.3, n.4, n.5, n.6, n.7);
        (p.w_hmin, p.w_hmax) = (n.8.0.min(n.8.1), n.8.0.max(n.8.1));
        (p.k, p.z, p.n) = (n.9, n.10, n.11);
        c
    })
}

fn case() -> impl Strategy<Value = Case> {
    (
        problem(),
        config(),
        any::<u64>(),
        prop::sample::select(vec![false, false, true]),
        prop::sample::select(vec![None, Some(true), Some(false)]),
        prop::sample::select(vec![true, true, false]),
        prop::sample::select(vec![false, false, false, true]),
        prop::collection::vec(0u8..3, 1..6),
    )
        .prop_map(
            |((grid, start, target), config, seed, lazy, updates, ahead, threads, grains)| Case {
                grid,
                start,
                target,
                config,
                seed,
                lazy_tables: lazy,
                updates,
                look_ahead: ahead,
                threads,
                grains,
            },
        )
}

/// The colony's ant `index` stands where the plain ant stands.
fn same(colony: &Colony, plain: &PlainAnt, index: usize) -> Result<(), TestCaseError> {
    let ant = &colony.ants()[index];
    let path: Vec<Pos> = colony.positions(ant.path());
    let at = format!("iteration {} ant {index}", colony.current_iteration());
    prop_assert_eq!(&path, &plain.path, "{}: the path", at);
    prop_assert_eq!(ant.status(), plain.status, "{}: the status", at);
    prop_assert_eq!(ant.length().to_bits(), plain.length.to_bits(), "{}", at);
    prop_assert_eq!(ant.backtracks(), plain.backtracks, "{}: backtracks", at);
    prop_assert_eq!(ant.last_step(), plain.last, "{}: the last step", at);
    let (mut a, mut b) = (ant.rng.clone(), plain.rng.clone());
    prop_assert_eq!(a.next_u64(), b.next_u64(), "{}: the draws taken", at);
    Ok(())
}

/// Steps the case's colony to its end beside plain ants; returns the moves checked.
fn check(case: &Case) -> Result<u64, TestCaseError> {
    let eager_cells = if case.lazy_tables { 0 } else { EAGER_CELLS };
    let (config, seed) = (&case.config, case.seed);
    let mut colony = Colony::build(
        &case.grid,
        case.start,
        case.target,
        config.clone(),
        seed,
        eager_cells,
    )
    .map_err(|e| TestCaseError::fail(e.to_string()))?;
    colony.force_eager_updates(case.updates);
    colony.set_look_ahead(case.look_ahead);
    if case.threads {
        colony.set_parallel_min_moves(0);
    }
    let mut plain: Vec<PlainAnt> = Vec::new();
    let (mut moves, mut turn) = (0, 0);
    while !colony.is_finished() {
        if !colony.in_iteration() {
            let k = colony.current_iteration();
            plain = (0..config.params.ants)
                .map(|a| PlainAnt::launch(case.start, case.target, ant_rng(seed, k, a)))
                .collect();
        }
        let first = colony
            .current_ant()
            .expect("a run under way has a current ant");
        let grain = case.grains[turn % case.grains.len()];
        turn += 1;
        let reference = colony.reference();
        let (grain, last) = match grain {
            0 => {
                if plain[first].status == AntStatus::Walking {
                    plain[first].step(&reference);
                    moves += 1;
                }
                (Grain::Move, first)
            }
            1 => {
                moves += plain[first].walk_to_end(&reference);
                (Grain::Ant, first)
            }
            _ => {
                for ant in &mut plain[first..] {
                    moves += ant.walk_to_end(&reference);
                }
                (Grain::Iteration, plain.len() - 1)
            }
        };
        colony.step(grain);
        for (index, ant) in plain.iter().enumerate().take(last + 1).skip(first) {
            same(&colony, ant, index)?;
        }
    }
    prop_assert_eq!(colony.moves(), moves, "moves counted");
    Ok(moves)
}

#[test]
fn fast_walk_takes_the_reference_moves() {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES);
    let defaults = RunnerConfig::default();
    // A fixed seed unless PROPTEST_RNG_SEED picks one, so that a run's counts repeat.
    let rng_seed = match defaults.rng_seed {
        RngSeed::Random => RngSeed::Fixed(7),
        chosen => chosen,
    };
    let mut runner = TestRunner::new(RunnerConfig {
        cases,
        rng_seed,
        failure_persistence: None,
        ..defaults
    });
    tally::take();
    let moves = std::cell::Cell::new(0);
    let result = runner.run(&case(), |case| {
        moves.set(moves.get() + check(&case)?);
        Ok(())
    });
    let moves = moves.get();
    if let Err(e) = result {
        panic!("{e}");
    }
    let counts = tally::take();
    let table: Vec<String> = Way::ALL
        .iter()
        .zip(counts)
        .map(|(way, n)| format!("{way:?} {n}"))
        .collect();
    eprintln!("{moves} moves checked; ways taken: {}", table.join(", "));
    for (way, n) in Way::ALL.iter().zip(counts) {
        assert!(
            n > 0,
            "the fast walk never took {way:?}: {}",
            table.join(", ")
        );
    }
    if cases >= CASES {
        assert!(moves >= MIN_MOVES, "only {moves} moves checked");
    }
}

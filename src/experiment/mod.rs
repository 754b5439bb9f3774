//! Many colony runs at once (rayon): trials, parameter sweeps, comparisons with the
//! baselines, and automatic tuning by racing; plus the tables, JSON, CSV and plots that
//! report them. Uses `colony`, `search`, `preset` and `grid`; knows nothing of terminals —
//! progress and Ctrl-C reach it through [`Control`].
//!
//! Reproducibility: run `i` of a batch uses seed `seed + i` and results are collected in
//! job order, so every number here is the same on 1 thread or 64.

pub mod compare;
pub mod friedman;
pub mod output;
pub mod plot;
pub mod stats;
pub mod sweep;
pub mod table;
pub mod trials;
pub mod tune;

use crate::colony::{Colony, ColonyError, Config};
use crate::grid::{Grid, Pos};
use crate::search::{Algo, plan};
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;
use thiserror::Error;

/// One planning problem: a grid with its start and target, and a name for reports.
#[derive(Clone, Debug)]
pub struct Instance {
    pub name: String,
    pub grid: Grid,
    pub start: Pos,
    pub target: Pos,
}

/// How a caller watches and stops a long experiment: `stop` is checked before every run
/// (a run already going is finished), `on_run` is called after every finished run.
#[derive(Clone, Copy)]
pub struct Control<'a> {
    pub stop: &'a AtomicBool,
    pub on_run: &'a (dyn Fn() + Sync),
}

static NEVER: AtomicBool = AtomicBool::new(false);

impl Control<'static> {
    /// No progress report, never stopped (tests, benchmarks).
    pub fn none() -> Control<'static> {
        Control {
            stop: &NEVER,
            on_run: &|| {},
        }
    }
}

impl Control<'_> {
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// What an experiment keeps of one colony run (the per-iteration statistics are dropped).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunOutcome {
    pub seed: u64,
    pub found: bool,
    pub length: Option<f64>,
    pub turns: Option<usize>,
    pub convergence: Option<usize>,
    pub seconds: f64,
}

/// Why an experiment could not start.
#[derive(Debug, Error, PartialEq)]
pub enum ExperimentError {
    #[error("{instance}: {source}")]
    Colony {
        instance: String,
        source: ColonyError,
    },
    #[error("{0}")]
    Spec(String),
}

/// The best a planner can do on an instance (SPEC 7's "gap to the optimum"): the A* length
/// and the turns of fewest-turns (the fewest turns among shortest paths).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Optimum {
    pub length: Option<f64>,
    pub turns: Option<usize>,
}

impl Optimum {
    /// Both references under the colony's own diagonal rule.
    pub fn of(instance: &Instance, config: &Config) -> Optimum {
        let rule = config.params.diagonal;
        let astar = plan(
            Algo::AStar,
            &instance.grid,
            instance.start,
            instance.target,
            rule,
        );
        let fewest = plan(
            Algo::FewestTurns,
            &instance.grid,
            instance.start,
            instance.target,
            rule,
        );
        Optimum {
            length: astar.found.then_some(astar.length),
            turns: fewest.found.then_some(fewest.turns),
        }
    }
}

/// One colony run to do: which (instance, configuration) pair and which seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Job {
    pub setting: usize,
    pub seed: u64,
}

/// An instance paired with a configuration, checked once before any run starts.
pub(crate) struct Setting<'a> {
    pub instance: &'a Instance,
    pub config: Config,
}

/// Checks that every setting can make a colony, so errors surface before any run.
pub(crate) fn check_settings(settings: &[Setting<'_>]) -> Result<(), ExperimentError> {
    for s in settings {
        let i = s.instance;
        Colony::new(&i.grid, i.start, i.target, s.config.clone(), 0).map_err(|source| {
            ExperimentError::Colony {
                instance: i.name.clone(),
                source,
            }
        })?;
    }
    Ok(())
}

/// Runs every job in parallel and returns the outcomes in job order; a job skipped because
/// of a stop request is `None`. Settings must have passed [`check_settings`].
pub(crate) fn run_jobs(
    settings: &[Setting<'_>],
    jobs: &[Job],
    control: Control<'_>,
) -> Vec<Option<RunOutcome>> {
    jobs.par_iter()
        .map(|job| {
            if control.stopped() {
                return None;
            }
            let s = &settings[job.setting];
            let outcome = run_one(s.instance, &s.config, job.seed);
            (control.on_run)();
            outcome
        })
        .collect()
}

fn run_one(instance: &Instance, config: &Config, seed: u64) -> Option<RunOutcome> {
    let clock = Instant::now();
    let mut colony = Colony::new(
        &instance.grid,
        instance.start,
        instance.target,
        config.clone(),
        seed,
    )
    .ok()?;
    let r = colony.run();
    Some(RunOutcome {
        seed,
        found: r.found,
        length: r.best_length,
        turns: r.turns,
        convergence: r.convergence_iteration,
        seconds: clock.elapsed().as_secs_f64(),
    })
}

/// The seeds of a batch of `runs`: `seed, seed + 1, …` (wrapping, so any u64 works).
pub fn seeds(seed: u64, runs: usize) -> impl Iterator<Item = u64> {
    (0..runs as u64).map(move |i| seed.wrapping_add(i))
}

/// Small problems and configurations shared by the experiment tests.
#[cfg(test)]
pub(crate) mod testing {
    use super::Instance;
    use crate::colony::Config;
    use crate::grid::{Grid, Map, Pos};
    use std::path::Path;

    pub fn paper20() -> Instance {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/paper20.txt");
        let map = Map::load(&path).unwrap();
        Instance {
            name: "paper20".into(),
            grid: map.grid,
            start: map.start.unwrap(),
            target: map.target.unwrap(),
        }
    }

    /// A shipped preset made small: 12 ants, 15 iterations.
    pub fn small(preset: &str) -> Config {
        let mut c = crate::preset::builtin::builtin(preset).unwrap().config();
        c.params.ants = 12;
        c.params.iterations = 15;
        c
    }

    /// A 5×5 grid whose target (4,4) is walled in.
    pub fn walled() -> (Grid, Pos, Pos) {
        let mut g = Grid::new(5, 5);
        for p in [Pos::new(3, 3), Pos::new(3, 4), Pos::new(4, 3)] {
            g.set_blocked(p, true);
        }
        (g, Pos::new(0, 0), Pos::new(4, 4))
    }
}

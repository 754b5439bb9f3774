//! Many colony runs at once (rayon): trials, parameter sweeps, comparisons with the
//! baselines, and automatic tuning by racing; plus the tables, JSON, CSV and plots that
//! report them. Uses `colony`, `search`, `preset` and `grid`; knows nothing of terminals —
//! progress and Ctrl-C reach it through [`Control`].
//!
//! Every batch of colony runs goes through one function, [`run_batch`]: arms (a problem,
//! a configuration, seeds) in, each arm's finished runs out, in seed order.
//!
//! Reproducibility: run `i` of a batch uses seed `seed + i` and results are collected in
//! job order, so every number here is the same on 1 thread or 64.

pub mod ablate;
pub mod compare;
pub mod differences;
pub mod friedman;
pub mod guided;
pub mod importance;
pub mod landscape;
pub mod objectives;
pub mod output;
pub mod paired;
pub mod paper;
pub mod plausible;
pub mod plot;
pub mod race_analysis;
pub mod report;
pub mod shard;
pub mod stats;
pub mod sweep;
pub mod table;
pub mod trials;
pub mod tune;

use crate::colony::{Colony, ColonyError, Config};
use crate::grid::Diagonal;
pub use crate::grid::Problem;
use crate::search::{Algo, plan};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;
use thiserror::Error;

/// Progress of a batch, reported after every finished run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tick {
    /// Runs finished so far (in any order: runs finish in parallel).
    pub done: usize,
    /// Runs in the batch.
    pub total: usize,
}

/// How a caller watches and stops a long experiment: `stop` is checked before every run
/// (a run already going is finished), `on_run` is called after every finished run.
#[derive(Clone, Copy)]
pub struct Control<'a> {
    pub stop: &'a AtomicBool,
    pub on_run: &'a (dyn Fn(Tick) + Sync),
}

static NEVER: AtomicBool = AtomicBool::new(false);

impl Control<'static> {
    /// No progress report, never stopped (tests, benchmarks).
    pub fn none() -> Control<'static> {
        Control {
            stop: &NEVER,
            on_run: &|_| {},
        }
    }
}

impl Control<'_> {
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }
}

/// What an experiment keeps of one colony run (read back from a shard's partial JSON).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    pub seed: u64,
    pub found: bool,
    pub length: Option<f64>,
    pub turns: Option<usize>,
    pub convergence: Option<usize>,
    pub seconds: f64,
    /// Ant moves the run made (steps and dead-end handling, [`Colony::moves`]): its work,
    /// counted — the same on every machine, unlike `seconds`.
    pub moves: u64,
    /// The best length so far after each iteration (`None` before the first success),
    /// when the batch asked for it ([`Keep::curve`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curve: Option<Vec<Option<f64>>>,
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

/// The best a planner can do on a problem (SPEC 7's "gap to the optimum"): the A* length,
/// and the fewest turns *among the shortest paths* (fewest-turns' answer). A longer path
/// can have fewer turns, so the turns are a reference only for paths of the optimal length.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Optimum {
    pub length: Option<f64>,
    pub turns: Option<usize>,
}

impl Optimum {
    /// Both references under `rule` (the colony's own diagonal rule, for a fair gap).
    pub fn of(problem: &Problem, rule: Diagonal) -> Optimum {
        let solve = |algo| plan(algo, problem.grid(), problem.start, problem.target, rule);
        let (astar, fewest) = (solve(Algo::AStar), solve(Algo::FewestTurns));
        Optimum {
            length: astar.found.then_some(astar.length),
            turns: fewest.found.then_some(fewest.turns),
        }
    }
}

/// One arm of a batch: a configuration on a problem, run once per seed.
#[derive(Clone, Debug)]
pub struct Arm<'a> {
    pub problem: &'a Problem,
    pub config: Config,
    pub seeds: Vec<u64>,
}

impl<'a> Arm<'a> {
    /// `runs` seeds from `seed`: `seed, seed + 1, …` (see [`seeds`]).
    pub fn new(problem: &'a Problem, config: Config, seed: u64, runs: usize) -> Arm<'a> {
        Arm {
            problem,
            config,
            seeds: seeds(seed, runs).collect(),
        }
    }
}

/// What a batch keeps of each run beyond its summary.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Keep {
    /// The per-iteration best-so-far curve ([`RunOutcome::curve`]); off keeps trials cheap.
    pub curve: bool,
}

/// The runs of one arm that finished, in seed order.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmRuns {
    pub outcomes: Vec<RunOutcome>,
    /// Some runs were skipped by a stop request.
    pub interrupted: bool,
}

/// The most memory the results of one command's runs may take. Results are kept until the
/// end (medians, paired tests and merges need them all), so a command asking for more runs
/// than fit is refused before any run starts, instead of growing until the kernel kills it.
pub const MAX_RESULT_BYTES: usize = 1 << 30;

/// What the batch runner holds per run: the job, its place among the results, the outcome.
const RUN_BYTES: usize = std::mem::size_of::<(usize, u64, bool)>()
    + std::mem::size_of::<Option<Option<RunOutcome>>>()
    + std::mem::size_of::<RunOutcome>()
    + std::mem::size_of::<u64>();

/// The most runs one command holds (without per-iteration curves; see [`MAX_RESULT_BYTES`]).
pub const MAX_RUNS: usize = MAX_RESULT_BYTES / RUN_BYTES;

/// Why `runs` runs cannot be one command's (more than [`MAX_RUNS`]); `None` when they can.
pub fn too_many_runs(runs: usize) -> Option<String> {
    (runs > MAX_RUNS).then(|| {
        format!(
            "more than one command holds ({MAX_RUNS} runs, whose results take about {} MiB); \
             ask for fewer runs",
            MAX_RESULT_BYTES >> 20
        )
    })
}

/// Refuses a batch whose results (with the per-iteration curves `keep` asks for) cannot fit.
fn check_batch(arms: &[Arm<'_>], keep: Keep) -> Result<(), ExperimentError> {
    let mut bytes = 0usize;
    let mut runs = 0usize;
    for arm in arms {
        let curve = if keep.curve {
            arm.config.params.iterations * std::mem::size_of::<Option<f64>>()
        } else {
            0
        };
        runs = runs.saturating_add(arm.seeds.len());
        bytes = bytes.saturating_add(arm.seeds.len().saturating_mul(RUN_BYTES + curve));
    }
    if bytes > MAX_RESULT_BYTES {
        return Err(ExperimentError::Spec(format!(
            "{runs} runs{}: their results would take {} MiB, more than the {} MiB one command \
             holds; ask for fewer runs",
            if keep.curve {
                " with their per-iteration curves"
            } else {
                ""
            },
            bytes >> 20,
            MAX_RESULT_BYTES >> 20
        )));
    }
    Ok(())
}

/// The batch runner every experiment uses (trials, sweep, compare, tune, a workbench
/// verdict, a report): all (arm, seed) runs of all arms in one parallel pool, results per
/// arm in seed order — the same numbers on 1 thread or 64. Every arm is checked before any
/// run starts. `control.stop` is read before each run (a run under way finishes);
/// `control.on_run` is called after each.
pub fn run_batch(
    arms: &[Arm<'_>],
    keep: Keep,
    control: Control<'_>,
) -> Result<Vec<ArmRuns>, ExperimentError> {
    run_selected(arms, keep, control, &|_| true)
}

/// How an experiment gets its batches run: [`run_batch`] with a [`Control`], or a shard's
/// slice of the jobs, or the runs read back from the shards ([`shard::Jobs`]).
pub type Runner<'r> = dyn FnMut(&[Arm<'_>], Keep) -> Result<Vec<ArmRuns>, ExperimentError> + 'r;

/// [`run_batch`] restricted to the jobs `select` accepts — job `j` is the `j`-th (arm,
/// seed) pair, arms in order, seeds in order — for a shard of a campaign. Jobs not selected
/// are neither run nor counted as interrupted.
pub fn run_selected(
    arms: &[Arm<'_>],
    keep: Keep,
    control: Control<'_>,
    select: &(dyn Fn(usize) -> bool + Sync),
) -> Result<Vec<ArmRuns>, ExperimentError> {
    check_batch(arms, keep)?;
    for arm in arms {
        let p = arm.problem;
        Colony::new(p.grid(), p.start, p.target, arm.config.clone(), 0).map_err(|source| {
            ExperimentError::Colony {
                instance: p.name().to_string(),
                source,
            }
        })?;
    }
    let count: usize = arms.iter().map(|a| a.seeds.len()).sum();
    let no_room = |_| {
        ExperimentError::Spec(format!(
            "{count} runs: not enough memory for their results on this machine"
        ))
    };
    let mut jobs: Vec<(usize, u64, bool)> = Vec::new();
    crate::limits::try_reserve(&mut jobs, count).map_err(no_room)?;
    jobs.extend(
        arms.iter()
            .enumerate()
            .flat_map(|(a, arm)| arm.seeds.iter().map(move |&s| (a, s)))
            .enumerate()
            .map(|(j, (a, s))| (a, s, select(j))),
    );
    let total = jobs.iter().filter(|j| j.2).count();
    let done = AtomicUsize::new(0);
    let mut results: Vec<Option<Option<RunOutcome>>> = Vec::new();
    crate::limits::try_reserve(&mut results, count).map_err(no_room)?;
    jobs.par_iter()
        // Each worker keeps the colony of its last run and restarts it for the next run of
        // the same arm (the same run as a new colony, without building its tables again).
        .map_init(
            || None,
            |kept: &mut Option<(usize, Colony)>, &(a, seed, selected)| {
                if !selected {
                    return None;
                }
                if control.stopped() {
                    return Some(None);
                }
                let outcome = run_one(&arms[a], seed, keep, kept, a);
                let done = done.fetch_add(1, Ordering::Relaxed) + 1;
                (control.on_run)(Tick { done, total });
                Some(outcome)
            },
        )
        .collect_into_vec(&mut results);
    let mut results = results.into_iter();
    Ok(arms
        .iter()
        .map(|arm| {
            let chunk: Vec<Option<RunOutcome>> =
                results.by_ref().take(arm.seeds.len()).flatten().collect();
            let interrupted = chunk.iter().any(Option::is_none);
            ArmRuns {
                outcomes: chunk.into_iter().flatten().collect(),
                interrupted,
            }
        })
        .collect())
}

/// One run of `arm` (number `index`) with `seed`, on the colony `kept` from this worker's
/// last run when that was of the same arm; the colony is kept for the next.
fn run_one(
    arm: &Arm<'_>,
    seed: u64,
    keep: Keep,
    kept: &mut Option<(usize, Colony)>,
    index: usize,
) -> Option<RunOutcome> {
    let clock = Instant::now();
    let colony = match kept {
        Some((a, colony)) if *a == index => {
            colony.restart(seed);
            colony
        }
        _ => {
            let p = arm.problem;
            let colony = Colony::new(p.grid(), p.start, p.target, arm.config.clone(), seed).ok()?;
            &mut kept.insert((index, colony)).1
        }
    };
    let r = colony.run();
    Some(RunOutcome {
        seed,
        found: r.found,
        length: r.best_length,
        turns: r.turns,
        convergence: r.convergence_iteration,
        seconds: clock.elapsed().as_secs_f64(),
        moves: colony.moves(),
        curve: keep
            .curve
            .then(|| r.iterations.iter().map(|i| i.best_so_far).collect()),
    })
}

/// The seeds of a batch of `runs`: `seed, seed + 1, …` (wrapping, so any u64 works).
pub fn seeds(seed: u64, runs: usize) -> impl Iterator<Item = u64> {
    (0..runs as u64).map(move |i| seed.wrapping_add(i))
}

#[cfg(test)]
mod tests {
    use super::testing::{paper20, small};
    use super::*;

    #[test]
    fn batch_keeps_arm_and_seed_order_and_curves_on_request() {
        let p = paper20();
        let arms = [
            Arm::new(&p, small("aco"), 5, 3),
            Arm::new(&p, small("msaaco"), 5, 2),
        ];
        let ticks = AtomicUsize::new(0);
        let on_run = |t: Tick| {
            assert_eq!(t.total, 5);
            ticks.fetch_add(1, Ordering::Relaxed);
        };
        let control = Control {
            stop: &AtomicBool::new(false),
            on_run: &on_run,
        };
        let runs = run_batch(&arms, Keep { curve: true }, control).unwrap();
        assert_eq!(ticks.into_inner(), 5);
        let seeds: Vec<Vec<u64>> = runs
            .iter()
            .map(|r| r.outcomes.iter().map(|o| o.seed).collect())
            .collect();
        assert_eq!(seeds, [vec![5, 6, 7], vec![5, 6]]);
        // Each curve is the colony's own best-so-far, iteration by iteration.
        let o = &runs[1].outcomes[0];
        let mut colony = Colony::new(p.grid(), p.start, p.target, small("msaaco"), 5).unwrap();
        let r = colony.run();
        let curve: Vec<Option<f64>> = r.iterations.iter().map(|i| i.best_so_far).collect();
        assert_eq!(o.curve.as_ref(), Some(&curve));
        assert_eq!(o.length, r.best_length);
        let cheap = run_batch(&arms[..1], Keep::default(), Control::none()).unwrap();
        assert!(cheap[0].outcomes.iter().all(|o| o.curve.is_none()));
        assert_eq!(cheap[0].outcomes[0].length, runs[0].outcomes[0].length);
    }

    #[test]
    fn a_stopped_batch_reports_each_arm_interrupted_and_a_bad_arm_fails_first() {
        let p = paper20();
        let stop = AtomicBool::new(true);
        let control = Control {
            stop: &stop,
            on_run: &|_| {},
        };
        let arms = [Arm::new(&p, small("aco"), 1, 2)];
        let runs = run_batch(&arms, Keep::default(), control).unwrap();
        assert!(runs[0].interrupted && runs[0].outcomes.is_empty());
        let mut bad = small("aco");
        bad.params.rho = 2.0;
        let e = run_batch(&[Arm::new(&p, bad, 1, 1)], Keep::default(), Control::none());
        assert!(matches!(e, Err(ExperimentError::Colony { .. })));
    }
}

/// Small problems and configurations shared by the experiment tests.
#[cfg(test)]
pub(crate) mod testing {
    use crate::colony::Config;
    use crate::grid::{Grid, Map, Pos, Problem};

    pub fn paper20() -> Problem {
        Problem::bundled()
    }

    /// A shipped preset made small: 12 ants, 15 iterations.
    pub fn small(preset: &str) -> Config {
        let mut c = crate::preset::builtin::builtin(preset).unwrap().config();
        c.params.ants = 12;
        c.params.iterations = 15;
        c
    }

    /// A 5×5 grid from (0,0) to (4,4) whose target is walled in.
    pub fn walled() -> Problem {
        let mut g = Grid::new(5, 5);
        for p in [Pos::new(3, 3), Pos::new(3, 4), Pos::new(4, 3)] {
            g.set_blocked(p, true);
        }
        let map = Map::new(g, Some(Pos::new(0, 0)), Some(Pos::new(4, 4)));
        Problem::unsaved(map, "walled").unwrap()
    }
}

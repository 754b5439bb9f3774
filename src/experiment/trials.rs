//! Trials (SPEC 7 `antlab trials`): N independent runs of one configuration on one map,
//! seeds `seed, seed + 1, …`, summarised as one row of Tables 4–9.

use super::guided::{RowGuided, annotate};
use super::stats::TrialStats;
use super::{Arm, Control, ExperimentError, Keep, Optimum, Problem, RunOutcome, Runner, run_batch};
use crate::colony::{Budget, Config};

/// The runs of one trial batch and their summary.
#[derive(Clone, Debug, PartialEq)]
pub struct Trials {
    pub requested: usize,
    pub seed: u64,
    /// What ran (every parameter, switch and option).
    pub config: Config,
    /// The finished runs, in seed order.
    pub outcomes: Vec<RunOutcome>,
    pub stats: TrialStats,
    pub optimum: Optimum,
    /// Stopped before every run was done.
    pub interrupted: bool,
    /// The guided optimum and the gap split ([`Trials::add_guided`]; `None` until then).
    pub guided: Option<RowGuided>,
}

impl Trials {
    /// Adds the guided optimum of the configuration's guidance setting and the split of
    /// its gap ([`super::guided`]).
    pub fn add_guided(&mut self, problem: &Problem, budget: &Budget) {
        self.guided = annotate(problem, [(&self.config, &self.stats)], budget).pop();
    }
}

/// Runs `runs` colonies of `config` on `problem` in parallel (seeds `seed, seed + 1, …`).
pub fn trials(
    problem: &Problem,
    config: &Config,
    seed: u64,
    runs: usize,
    control: Control<'_>,
) -> Result<Trials, ExperimentError> {
    trials_with(problem, config, seed, runs, &mut |arms, keep| {
        run_batch(arms, keep, control)
    })
}

/// [`trials`] with its batch run by `run` (a shard's slice, or the shards' runs merged).
pub fn trials_with(
    problem: &Problem,
    config: &Config,
    seed: u64,
    runs: usize,
    run: &mut Runner<'_>,
) -> Result<Trials, ExperimentError> {
    let arm = Arm::new(problem, config.clone(), seed, runs);
    let done = run(&[arm], Keep::default())?.remove(0);
    Ok(Trials {
        requested: runs,
        seed,
        config: config.clone(),
        stats: TrialStats::of(&done.outcomes),
        outcomes: done.outcomes,
        optimum: Optimum::of(problem, config.params.diagonal),
        interrupted: done.interrupted,
        guided: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};
    use std::sync::atomic::AtomicBool;

    fn on_threads(n: usize, instance: &Problem, config: &Config) -> Trials {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| trials(instance, config, 7, 6, Control::none()).unwrap())
    }

    #[test]
    fn identical_on_one_and_four_threads() {
        let instance = paper20();
        let config = small("msaaco");
        let one = on_threads(1, &instance, &config);
        let four = on_threads(4, &instance, &config);
        let strip = |t: &Trials| {
            t.outcomes
                .iter()
                .map(|o| (o.seed, o.length, o.turns, o.convergence))
                .collect::<Vec<_>>()
        };
        assert_eq!(strip(&one), strip(&four));
        assert_eq!(one.stats.length, four.stats.length);
        assert_eq!(
            one.outcomes.iter().map(|o| o.seed).collect::<Vec<_>>(),
            (7..13).collect::<Vec<u64>>()
        );
        assert!(!one.interrupted);
        assert_eq!(one.optimum, Optimum::of(&instance, config.params.diagonal));
    }

    #[test]
    fn a_stop_request_keeps_what_was_finished() {
        let stop = AtomicBool::new(true);
        let control = Control {
            stop: &stop,
            on_run: &|_| {},
        };
        let t = trials(&paper20(), &small("aco"), 1, 5, control).unwrap();
        assert!(t.interrupted);
        assert_eq!(t.stats.runs, 0);
        assert_eq!(t.requested, 5);
    }

    #[test]
    fn progress_is_called_once_per_run() {
        let count = std::sync::atomic::AtomicUsize::new(0);
        let bump = |t: crate::experiment::Tick| {
            assert_eq!(t.total, 4);
            count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        let control = Control {
            stop: &AtomicBool::new(false),
            on_run: &bump,
        };
        trials(&paper20(), &small("aco1"), 1, 4, control).unwrap();
        assert_eq!(count.into_inner(), 4);
    }

    #[test]
    fn unreachable_target_has_zero_success_and_no_optimum() {
        let instance = crate::experiment::testing::walled();
        let t = trials(&instance, &small("msaaco"), 1, 3, Control::none()).unwrap();
        assert_eq!(t.stats.success_rate, 0.0);
        assert_eq!(t.stats.length, None);
        assert_eq!(t.optimum.length, None);
    }
}

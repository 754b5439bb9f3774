//! The verdict of B against A over many seeds, as a pure function of its inputs (map, both
//! settings, seeds): A and B run on the map with seeds seed, seed + 1, …, seed + N − 1
//! through the batch runner ([`run_batch`]) and are compared seed by seed with exactly
//! [`paired::verdict`] — the numbers `antlab compare --presets A,B --reference A --seed S
//! --runs N` prints for the same inputs. The workbench runs it in a background job
//! ([`super::reference`]); nothing here knows the workbench.

use crate::colony::Config;
use crate::experiment::paired::{self, Metric};
use crate::experiment::stats::TrialStats;
use crate::experiment::{
    Arm, ArmRuns, Control, ExperimentError, Keep, Problem, RunOutcome, run_batch,
};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// What a verdict compares.
#[derive(Clone, Debug, PartialEq)]
pub struct VerdictInputs {
    /// The map's name, and its generation (bumped by every edit) when the verdict began.
    pub map: String,
    pub generation: u64,
    pub a: Config,
    pub b: Config,
    /// A in words: `msaaco`, `preset msaaco`, `msaaco with a 3`.
    pub a_label: String,
    /// B as changes from A: `a 3`.
    pub b_changes: String,
    /// A is the pinned reference (else the loaded preset).
    pub pinned: bool,
    pub seed: u64,
    pub runs: usize,
}

/// A finished verdict: both sides' runs, their summaries and the paired comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct VerdictResult {
    pub inputs: VerdictInputs,
    /// The runs, in seed order.
    pub a_runs: Vec<RunOutcome>,
    pub b_runs: Vec<RunOutcome>,
    pub a: TrialStats,
    pub b: TrialStats,
    /// [`paired::verdict`] of B (named "B") against A.
    pub verdict: paired::Verdict,
    /// Wall time of the batch.
    pub seconds: f64,
}

impl VerdictResult {
    /// The mean of B − A over the seeds where both found a path (`None`: no such seed).
    pub fn mean_difference(&self, metric: Metric) -> Option<f64> {
        let d: Vec<f64> = self
            .b_runs
            .iter()
            .zip(&self.a_runs)
            .filter(|(b, a)| a.seed == b.seed)
            .filter_map(|(b, a)| Some(metric.value(b)? - metric.value(a)?))
            .collect();
        (!d.is_empty()).then(|| d.iter().sum::<f64>() / d.len() as f64)
    }

    /// Seeds where only B found a path, and where only A did.
    pub fn only_found(&self) -> (usize, usize) {
        let pairs = || self.b_runs.iter().zip(&self.a_runs);
        (
            pairs().filter(|(b, a)| b.found && !a.found).count(),
            pairs().filter(|(b, a)| !b.found && a.found).count(),
        )
    }
}

/// Runs A and B on `problem` with seeds `seed..seed + runs` (one batch, two arms) and
/// compares them: what the verdict job does, callable without the workbench.
pub fn run(
    problem: &Problem,
    inputs: VerdictInputs,
    control: Control<'_>,
) -> Result<Option<VerdictResult>, ExperimentError> {
    let clock = Instant::now();
    let arms = [
        Arm::new(problem, inputs.a.clone(), inputs.seed, inputs.runs),
        Arm::new(problem, inputs.b.clone(), inputs.seed, inputs.runs),
    ];
    let mut done = run_batch(&arms, Keep::default(), control)?;
    if done.iter().any(|r| r.interrupted) {
        return Ok(None);
    }
    let (b, a): (ArmRuns, ArmRuns) = (done.remove(1), done.remove(0));
    let verdict = paired::verdict(&a.outcomes, &b.outcomes, "B")
        .map_err(|e| ExperimentError::Spec(e.to_string()))?;
    Ok(Some(VerdictResult {
        a: TrialStats::of(&a.outcomes),
        b: TrialStats::of(&b.outcomes),
        a_runs: a.outcomes,
        b_runs: b.outcomes,
        verdict,
        seconds: clock.elapsed().as_secs_f64(),
        inputs,
    }))
}

/// [`run`] in a rayon pool of its own, stopped by `stop`, each finished run reported to
/// `progress` (done, total): what the workbench's verdict job does. `Ok(None)` when it was
/// stopped; the error is a line for the status line.
pub fn run_alone(
    problem: &Problem,
    inputs: VerdictInputs,
    stop: &AtomicBool,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<Option<VerdictResult>, String> {
    super::alone::run_alone(stop, progress, |control| run(problem, inputs, control))
        .map_err(|e| format!("the verdict could not run: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_verdict_that_cannot_run_says_why() {
        // T on an obstacle: no colony can run there.
        let mut problem = Problem::bundled();
        problem.map.grid.set_blocked(problem.target, true);
        let a = Config::default();
        let mut b = a.clone();
        b.params.a = 3.0;
        let inputs = VerdictInputs {
            map: "walled".into(),
            generation: 0,
            a,
            b,
            a_label: "msaaco".into(),
            b_changes: "a 3".into(),
            pinned: true,
            seed: 1,
            runs: 2,
        };
        match run_alone(&problem, inputs, &AtomicBool::new(false), &|_, _| {}) {
            Err(why) => assert!(why.starts_with("the verdict could not run: "), "{why}"),
            other => panic!("{other:?}"),
        }
    }
}

//! The verdict: B against A over many seeds without leaving the workbench. One key runs A
//! and B on the current map with seeds seed, seed + 1, …, seed + N − 1 (seed: the live
//! run's) through the batch runner ([`run_batch`], one rayon pool of its own so the live
//! colony's parallel iterations never queue behind it) in a background job, and compares
//! them seed by seed with exactly [`paired::verdict`] — the numbers `antlab compare
//! --presets A,B --reference A --seed S --runs N` prints for the same inputs.
//!
//! Without a pinned reference, A is the loaded preset: the verdict then says whether the
//! live changes beat the preset. A verdict is a pure function of its inputs (map, both
//! settings, seeds), so the key shows the last one again while they have not changed.

use super::app::App;
use super::jobs::{JobContext, JobResult};
use super::mode::{Mode, PromptKind};
use crate::colony::Config;
use crate::experiment::paired::{self, Metric};
use crate::experiment::stats::TrialStats;
use crate::experiment::{
    Arm, ArmRuns, Control, ExperimentError, Keep, Problem, RunOutcome, Tick, run_batch,
};
use crate::grid::problem::Source;
use std::time::Instant;

/// What the status line calls the job.
pub const VERDICT_JOB: &str = "verdict runs";
/// Most seeds a verdict may run (a typo must not start a day-long job).
pub const MAX_SEEDS: usize = 10_000;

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

/// The job's work: [`run`] in a rayon pool of its own, progress and Esc through `ctx`.
fn work(problem: &Problem, inputs: VerdictInputs, ctx: &JobContext) -> JobResult {
    let on_run = |t: Tick| ctx.progress(t.done as u64, t.total as u64);
    let control = Control {
        stop: ctx.cancel_flag(),
        on_run: &on_run,
    };
    let go = || run(problem, inputs, control);
    // Its own pool: the live colony's parallel iteration (the global pool) would otherwise
    // wait for a worker busy with a verdict run, and a frame would wait with it.
    let result = match rayon::ThreadPoolBuilder::new().build() {
        Ok(pool) => pool.install(go),
        Err(_) => go(),
    };
    match result {
        Ok(Some(v)) if !ctx.cancelled() => JobResult::Verdict(Box::new(v)),
        Ok(_) => JobResult::Cancelled,
        Err(e) => JobResult::Failed(format!("the verdict could not run: {e}")),
    }
}

impl App {
    /// What a verdict now would compare: A (the reference, else the loaded preset) and B
    /// (the live settings) from the live seed.
    pub fn verdict_inputs(&self) -> VerdictInputs {
        let b = self.colony.config().clone();
        let (a, a_label, pinned) = match self.reference_config() {
            Some(a) => (a.clone(), self.config_label(a), true),
            None => (
                self.preset_config.clone(),
                format!("preset {}", self.preset_label()),
                false,
            ),
        };
        VerdictInputs {
            map: self.map_name.clone(),
            generation: self.generation,
            b_changes: super::ab::changes(&a, &b),
            a,
            b,
            a_label,
            pinned,
            seed: self.colony.seed(),
            runs: self.ab.seeds,
        }
    }

    /// The verdict under way, if any.
    pub fn verdict_running(&self) -> bool {
        self.job_running(VERDICT_JOB)
    }

    /// The last verdict that finished.
    pub fn last_verdict(&self) -> Option<&VerdictResult> {
        self.ab.verdict.as_ref()
    }

    /// The verdict key: shows the last verdict again when nothing it compared changed,
    /// else runs a new one in the background.
    pub(crate) fn verdict(&mut self) {
        if self.verdict_running() {
            self.ui.warn(format!(
                "a verdict is running (progress below; {} cancels it)",
                self.key(super::Command::Cancel)
            ));
            return;
        }
        self.sync();
        let inputs = self.verdict_inputs();
        if inputs.a == inputs.b {
            let what = if inputs.pinned {
                "B's values are A's".to_string()
            } else {
                format!(
                    "no reference is pinned and the live values are the preset's ({} pins one)",
                    self.key(super::Command::PinReference)
                )
            };
            self.ui
                .warn(format!("nothing to compare: {what}; change a value first"));
            return;
        }
        if self.ab.verdict.as_ref().is_some_and(|v| v.inputs == inputs) {
            self.show_verdict();
            return;
        }
        let problem = Problem {
            map: self.map.clone(),
            start: self.start,
            target: self.target,
            diagonal: inputs.b.params.diagonal,
            source: Source {
                name: self.map_name.clone(),
                path: self.map_path.clone(),
                hash: String::new(),
                scenario: None,
                placed: false,
            },
        };
        let (runs, seed) = (inputs.runs, inputs.seed);
        self.ui.say(format!(
            "verdict: {runs} seeds ({seed}–{}) of A and of B in the background; keys keep working, {} cancels",
            seed.wrapping_add(runs as u64 - 1),
            self.key(super::Command::Cancel)
        ));
        self.spawn_job(VERDICT_JOB, move |ctx| work(&problem, inputs, ctx));
    }

    /// The job's verdict came: kept, shown when nothing else is open, said in a line.
    pub(crate) fn verdict_finished(&mut self, v: VerdictResult) {
        let sentence = v.verdict.sentence.clone();
        let seconds = v.seconds;
        self.ab.verdict = Some(v);
        if self.ui.mode == Mode::Normal {
            self.show_verdict();
        }
        self.ui.say(format!(
            "verdict in {seconds:.1} s: {sentence} ({} shows the table)",
            self.key(super::Command::Verdict)
        ));
    }

    fn show_verdict(&mut self) {
        self.ui.mode = Mode::Verdict {
            back: self.ui.mode.base(),
        };
    }

    /// Asks how many seeds the verdict runs.
    pub(crate) fn ask_verdict_seeds(&mut self) {
        let n = self.ab.seeds.to_string();
        self.open_prompt(PromptKind::VerdictSeeds, &n);
    }

    pub(crate) fn set_verdict_seeds(&mut self, text: &str) {
        match text.parse::<usize>() {
            Ok(n) if (2..=MAX_SEEDS).contains(&n) => {
                self.ab.seeds = n;
                self.ui.say(format!(
                    "the verdict runs {n} seeds of A and of B ({} runs it)",
                    self.key(super::Command::Verdict)
                ));
            }
            _ => self.ui.warn(format!(
                "refused: verdict seeds must be a whole number from 2 to {MAX_SEEDS}, got {text:?} (kept {})",
                self.ab.seeds
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;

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
        let ctx = JobContext::new(Arc::new(AtomicBool::new(false)), Box::new(|_, _| {}));
        match work(&problem, inputs, &ctx) {
            JobResult::Failed(why) => {
                assert!(why.starts_with("the verdict could not run: "), "{why}")
            }
            other => panic!("{other:?}"),
        }
    }
}

//! The app's side of background jobs (the machinery is in [`super::jobs`]): starting and
//! cancelling them, their reports, and the one kind there is so far — planning the
//! baselines again after the map changed, on a thread, so a large map's planning never
//! holds a frame.

use super::app::App;
use super::effect::Effect;
use super::jobs::{Job, JobContext, JobEvent, JobId, JobResult, Running};
use crate::grid::{Grid, Pos};
use crate::search::{self, Algo, SearchResult};

impl App {
    /// Starts a background job; its result comes back to [`App::job_finished`].
    pub(crate) fn spawn_job(
        &mut self,
        what: &'static str,
        work: impl FnOnce(&JobContext) -> JobResult + Send + 'static,
    ) -> JobId {
        self.next_job += 1;
        let id = JobId(self.next_job);
        self.ui.jobs.push(Running {
            id,
            what,
            done: 0,
            total: 0,
            cancelling: false,
        });
        self.effect(Effect::Spawn(Job {
            id,
            what,
            work: Box::new(work),
        }));
        id
    }

    /// Cancels a running job (its result is dropped when it comes).
    pub(crate) fn cancel_job(&mut self, id: JobId) {
        if let Some(j) = self.ui.jobs.iter_mut().find(|j| j.id == id) {
            j.cancelling = true;
            self.effect(Effect::Cancel(id));
        }
    }

    /// Whether a job called `what` is running and not being cancelled.
    pub(crate) fn job_running(&self, what: &str) -> bool {
        self.ui.jobs.iter().any(|j| j.what == what && !j.cancelling)
    }

    /// Cancels every running job called `what` (before starting a newer one of its kind).
    pub(crate) fn cancel_jobs_named(&mut self, what: &str) {
        let old: Vec<JobId> = self
            .ui
            .jobs
            .iter()
            .filter(|j| j.what == what && !j.cancelling)
            .map(|j| j.id)
            .collect();
        for id in old {
            self.cancel_job(id);
        }
    }

    pub(crate) fn job_event(&mut self, ev: JobEvent) {
        match ev {
            JobEvent::Progress { id, done, total } => {
                if let Some(j) = self.ui.jobs.iter_mut().find(|j| j.id == id) {
                    (j.done, j.total) = (done, total);
                }
            }
            JobEvent::Done { id, result } => {
                let Some(i) = self.ui.jobs.iter().position(|j| j.id == id) else {
                    return;
                };
                let job = self.ui.jobs.remove(i);
                if job.cancelling {
                    // A superseded job says nothing: a newer one of its kind is on its way.
                    if !self.job_running(job.what) {
                        self.ui.say(format!("cancelled: {}", job.what));
                    }
                    return;
                }
                self.job_finished(result);
            }
        }
    }

    /// A background job's result.
    fn job_finished(&mut self, result: JobResult) {
        match result {
            JobResult::Baselines {
                generation,
                results,
            } => {
                if generation == self.generation {
                    self.baselines = results;
                    self.baselines_of = generation;
                }
            }
            JobResult::Guided { of, optimum, astar } => self.guided_done(of, optimum, astar),
            JobResult::Verdict(v) => self.verdict_finished(*v),
            JobResult::Failed(why) => self.ui.warn(why),
            JobResult::Cancelled => {}
        }
    }

    /// Plans every baseline for the map as it is now, on a background thread (a large map
    /// takes a while); the previous planning, if still running, is cancelled.
    pub(crate) fn replan_baselines(&mut self) {
        self.generation += 1;
        self.cancel_jobs_named(BASELINES_JOB);
        let (grid, start, target) = (self.map.grid.clone(), self.start, self.target);
        let rule = self.colony.config().params.diagonal;
        let generation = self.generation;
        self.spawn_job(BASELINES_JOB, move |ctx| {
            let results = plan_baselines(&grid, start, target, rule, ctx);
            if ctx.cancelled() {
                JobResult::Cancelled
            } else {
                JobResult::Baselines {
                    generation,
                    results,
                }
            }
        });
    }
}

/// What the baselines job is called on the status line.
pub(crate) const BASELINES_JOB: &str = "planning the baselines";

/// Every baseline on `grid` (in [`Algo::ALL`] order); stops early when cancelled.
pub(crate) fn plan_baselines(
    grid: &Grid,
    start: Pos,
    target: Pos,
    rule: crate::grid::Diagonal,
    ctx: &JobContext,
) -> Vec<SearchResult> {
    let nb = crate::grid::Neighbourhood::new(grid, rule);
    let mut out = Vec::new();
    for (i, &a) in Algo::ALL.iter().enumerate() {
        if ctx.cancelled() {
            break;
        }
        out.push(search::plan_with(a, grid, &nb, start, target));
        ctx.progress(i as u64 + 1, Algo::ALL.len() as u64);
    }
    out
}

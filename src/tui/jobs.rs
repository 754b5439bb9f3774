//! Background jobs: work too slow for a frame (planning the baselines on a large map; next,
//! a verdict over many seeds) runs on its own thread and reports back over the loop's
//! channel as [`JobEvent`]s, so a frame never waits for it. A job checks
//! [`JobContext::cancelled`] between pieces of work (Esc cancels the newest job) and may
//! report progress; what it returns comes back to [`crate::tui::App::update`].
//!
//! To add a kind of job: a [`JobResult`] variant for what it returns (its payload a type of
//! this module or of one that imports nothing of the workbench, like
//! [`super::model::verdict`]), a call to `Ctx::spawn(what, move |ctx| …)` in the
//! component that starts it, and a match arm in `App::job_finished` that hands the result
//! to that component.

use crate::experiment::guided::GuidanceKey;
use crate::grid::Pos;
use crate::search::SearchResult;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// What the status line calls the rebuild of the colonies on an edited large map. Esc
/// does not cancel it: the colony must run on the map shown, and it takes a moment.
pub const REBUILD_JOB: &str = "rebuilding the colony on the edited map";

/// Which job a report is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct JobId(pub u64);

/// What a guided optimum was computed for: the map (by its generation, bumped by every
/// edit), S, T and the guidance setting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GuidedFor {
    pub generation: u64,
    pub start: Pos,
    pub target: Pos,
    pub key: GuidanceKey,
}

impl GuidedFor {
    /// The setting of map `generation`, S, T and `config`.
    pub fn of(
        generation: u64,
        (start, target): (Pos, Pos),
        config: &crate::colony::Config,
    ) -> GuidedFor {
        GuidedFor {
            generation,
            start,
            target,
            key: GuidanceKey::of(config),
        }
    }
}

/// What a finished job hands back.
#[derive(Clone, Debug, PartialEq)]
pub enum JobResult {
    /// The baselines of the map as it was at `generation` (older ones are ignored).
    Baselines {
        generation: u64,
        results: Vec<SearchResult>,
    },
    /// The guided optimum (and the A* length) for the setting `of`.
    Guided {
        of: GuidedFor,
        optimum: Arc<crate::colony::GuidedOptimum>,
        astar: Option<f64>,
    },
    /// A verdict of B against A over many seeds.
    Verdict(Box<super::model::verdict::VerdictResult>),
    /// The landscape of two parameters around the live settings.
    Landscape(Box<super::model::landscape::LandscapeResult>),
    /// The run replayed to where a jump in it goes.
    Travelled(Box<super::model::timeline::Replayed>),
    /// The colonies on an edited map.
    Rebuilt(Box<super::model::rebuild::Rebuilt>),
    /// The job could not do its work: why, in a line for the status line.
    Failed(String),
    /// The job saw its cancel flag and stopped.
    Cancelled,
}

/// A report from a job's thread.
#[derive(Clone, Debug, PartialEq)]
pub enum JobEvent {
    Progress { id: JobId, done: u64, total: u64 },
    Done { id: JobId, result: JobResult },
}

/// What a job may look at while it works.
pub struct JobContext {
    cancel: Arc<AtomicBool>,
    report: Box<dyn Fn(u64, u64) + Send + Sync>,
}

impl JobContext {
    /// The report is `Sync` so parallel work inside a job (rayon) can report too.
    pub fn new(cancel: Arc<AtomicBool>, report: Box<dyn Fn(u64, u64) + Send + Sync>) -> JobContext {
        JobContext { cancel, report }
    }

    /// A context that is never cancelled and reports nowhere (jobs run inline in tests).
    pub fn inline() -> JobContext {
        JobContext::new(Arc::new(AtomicBool::new(false)), Box::new(|_, _| {}))
    }

    /// True once Esc (or a newer job of the same kind) asked the job to stop.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// A shared handle on the cancel flag, for work that keeps it (the guided optimum's
    /// [`crate::colony::Budget`]).
    pub fn cancel_handle(&self) -> Arc<AtomicBool> {
        Arc::clone(&self.cancel)
    }

    /// The cancel flag itself, for work that polls a flag ([`crate::experiment::Control`]).
    pub fn cancel_flag(&self) -> &AtomicBool {
        &self.cancel
    }

    /// `done` of `total` pieces are finished (shown on the status line).
    pub fn progress(&self, done: u64, total: u64) {
        (self.report)(done, total);
    }
}

/// The work of a job: runs on its own thread, once.
pub type Work = Box<dyn FnOnce(&JobContext) -> JobResult + Send>;

/// A job to start, as [`crate::tui::App::update`] returns it in an effect.
pub struct Job {
    pub id: JobId,
    /// What the status line calls it ("planning the baselines").
    pub what: &'static str,
    pub work: Work,
}

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Job")
            .field("id", &self.id)
            .field("what", &self.what)
            .finish_non_exhaustive()
    }
}

/// A job the app is waiting for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Running {
    pub id: JobId,
    pub what: &'static str,
    pub done: u64,
    pub total: u64,
    pub cancelling: bool,
    /// When it was started, and the time it has left at the pace so far (once it has
    /// reported progress).
    pub started: std::time::Instant,
    pub left: Option<std::time::Duration>,
}

impl Running {
    /// `done` of `total` finished (a progress report): the time left at the pace so far.
    pub fn progressed(&mut self, done: u64, total: u64) {
        (self.done, self.total) = (done, total);
        self.left = (done > 0 && total >= done).then(|| {
            self.started
                .elapsed()
                .mul_f64((total - done) as f64 / done as f64)
        });
    }
}

/// The cancel flags of the jobs running on threads, by id (the loop keeps one of these).
#[derive(Default)]
pub struct Flags {
    flags: Vec<(JobId, Arc<AtomicBool>)>,
}

impl Flags {
    /// A new flag for `id`.
    pub fn add(&mut self, id: JobId) -> Arc<AtomicBool> {
        let f = Arc::new(AtomicBool::new(false));
        self.flags.push((id, f.clone()));
        f
    }

    pub fn cancel(&mut self, id: JobId) {
        if let Some((_, f)) = self.flags.iter().find(|(i, _)| *i == id) {
            f.store(true, Ordering::Relaxed);
        }
    }

    pub fn finished(&mut self, id: JobId) {
        self.flags.retain(|(i, _)| *i != id);
    }
}

/// Runs `job` on a new thread; its progress and result go to `send`. Progress reports are
/// kept to about ten a second so a fast job does not flood the loop.
pub fn spawn_thread(
    job: Job,
    cancel: Arc<AtomicBool>,
    send: impl Fn(JobEvent) + Send + Sync + 'static,
) {
    let send = Arc::new(send);
    let progress_send = send.clone();
    let id = job.id;
    let last = std::sync::Mutex::new(None::<std::time::Instant>);
    let report = Box::new(move |done: u64, total: u64| {
        let now = std::time::Instant::now();
        let mut last = last.lock().unwrap_or_else(|e| e.into_inner());
        if last.is_none_or(|t| now.duration_since(t).as_millis() >= 100) {
            *last = Some(now);
            progress_send(JobEvent::Progress { id, done, total });
        }
    });
    std::thread::spawn(move || {
        let ctx = JobContext::new(cancel, report);
        let result = (job.work)(&ctx);
        send(JobEvent::Done { id, result });
    });
}

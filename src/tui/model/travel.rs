//! Time travel in the run under way: one move back, one iteration back, to iteration k, to
//! the iteration clicked on the chart — and forward again. Going back is exact because
//! it is a replay from the run's start ([`super::timeline`]): the same map, settings, seed
//! and changes, each where it was made, give the same states, so the frame reached by going
//! back to k is the frame reached by stepping to k from a fresh start. A and B travel
//! together.
//!
//! A jump runs as a background job with progress (Esc cancels it); on a small map it takes
//! milliseconds and its result is there by the next frame, on a large one the frame goes
//! on drawing the present until it comes. A result is dropped when the run moved on or
//! changed meanwhile (a step, a change, a restart: the bench's version).
//!
//! The changes made after the point gone back to stay ahead: the tuning log gives them up
//! (it holds what a replay to the present needs, no more), and the bench makes them again
//! when the run reaches their positions, which takes the run along the same history. A
//! change made in the past replaces them: the history from there is the new one.

use super::timeline::{self, Goal, Origin, Replayed};
use crate::colony::{Colony, Config};
use crate::tui::action::Command;
use crate::tui::ctx::Ctx;
use crate::tui::jobs::JobResult;
use crate::tuning_log::{Entry, Position, Recorder};
use std::collections::VecDeque;

/// What the status line calls a jump's job.
pub const TRAVEL_JOB: &str = "replaying the run";

/// The run's history: how it began, where its iterations ended, the changes ahead.
#[derive(Debug)]
pub struct Travel {
    origin: Origin,
    /// Moves made by the end of each finished iteration of the run.
    ends: Vec<u64>,
    /// The changes after the present (from a jump back), oldest first.
    ahead: VecDeque<Entry>,
    /// Counts every step and change of the run (a jump's result is of one version).
    version: u64,
    /// The goal of the jump under way and the version it was asked at.
    jumping: Option<(Goal, u64)>,
}

impl Travel {
    pub fn new(origin: Origin) -> Travel {
        Travel {
            origin,
            ends: Vec::new(),
            ahead: VecDeque::new(),
            version: 0,
            jumping: None,
        }
    }

    /// A new run began (a restart, a rebuild, a switch, a pinned reference): its history
    /// starts at `origin`, and a jump in the old run is cancelled.
    pub fn began(&mut self, origin: Origin, cx: &mut Ctx) {
        let version = self.version + 1;
        *self = Travel::new(origin);
        self.version = version;
        self.cancel(cx);
    }

    /// B made a step; `ended`: an iteration ended with it, after `moves` moves in all.
    pub fn stepped(&mut self, ended: bool, moves: u64) {
        self.version += 1;
        if ended {
            self.ends.push(moves);
        }
    }

    /// A change was made in the present: the changes ahead are no longer the run's
    /// future. How many were dropped.
    pub fn changed(&mut self) -> usize {
        self.version += 1;
        let dropped = self.ahead.len();
        self.ahead.clear();
        dropped
    }

    /// The changes ahead of the present.
    pub fn ahead(&self) -> usize {
        self.ahead.len()
    }

    /// Where the next change ahead was made.
    pub fn next_ahead(&self) -> Option<Position> {
        self.ahead.front().map(|e| e.at)
    }

    /// The next change ahead, taken when it was made at `here` (the run is there again).
    pub fn take_due(&mut self, here: Position) -> Option<Entry> {
        if self.next_ahead()? == here {
            self.ahead.pop_front()
        } else {
            None
        }
    }

    /// The changes ahead were passed without being made (they cannot be: dropped).
    pub fn drop_passed(&mut self, here: Position) {
        if self.next_ahead().is_some_and(|p| p.moves < here.moves) {
            self.ahead.clear();
        }
    }

    /// The goal of the jump under way.
    pub fn jumping(&self) -> Option<Goal> {
        self.jumping.map(|(g, _)| g)
    }

    // ----- where a key goes -----------------------------------------------------------

    /// One move back from where `c` is.
    pub fn move_back(&self, c: &Colony) -> Result<Goal, String> {
        let m = c
            .moves()
            .checked_sub(1)
            .ok_or("at the start of the run already")?;
        // The iteration under way after m moves: the next after every one ended by then.
        let iteration = 1 + self.ends.iter().filter(|&&e| e <= m).count();
        Ok(Goal::At(Position {
            iteration,
            moves: m,
        }))
    }

    /// The end of the iteration before: of the last one finished when an iteration is
    /// under way, else of the one before it.
    pub fn iteration_back(&self, c: &Colony) -> Result<Goal, String> {
        let done = c.iterations_done();
        if c.in_iteration() || c.moves() > *self.ends.last().unwrap_or(&0) {
            return Ok(Goal::EndOf(done));
        }
        done.checked_sub(1)
            .map(Goal::EndOf)
            .ok_or_else(|| "at the start of the run already".into())
    }

    /// The end of iteration `k` (typed, or clicked on the chart) of `c`'s run.
    pub fn iteration(&self, k: usize, c: &Colony) -> Result<Goal, String> {
        let kk = c.iterations_total();
        if k > kk {
            return Err(format!("the run has {kk} iterations (K = {kk})"));
        }
        Ok(Goal::EndOf(k))
    }

    // ----- jumping --------------------------------------------------------------------

    /// Starts the replay to `goal` of the run under way (B now is `b`, A's settings `a`
    /// when a reference is pinned, its changes so far in `log`), cancelling one under way.
    pub fn jump(
        &mut self,
        goal: Goal,
        b: &Colony,
        a: Option<&Config>,
        log: &Recorder,
        cx: &mut Ctx,
    ) {
        self.cancel(cx);
        let version = self.version;
        self.jumping = Some((goal, version));
        let changes: Vec<Entry> = log
            .this_run()
            .iter()
            .chain(self.ahead.iter())
            .cloned()
            .collect();
        let (origin, a) = (self.origin.clone(), a.cloned());
        cx.say(format!(
            "going to {} of the run ({} cancels)…",
            goal.label(),
            cx.key(Command::Cancel)
        ));
        debug_assert_eq!(b.seed(), origin.seed);
        cx.spawn(TRAVEL_JOB, move |ctx| {
            let go_on = |done: usize, of: usize| {
                ctx.progress(done as u64, of as u64);
                !ctx.cancelled()
            };
            let follow: timeline::Follow = super::reference::catch_up;
            match timeline::replay(&origin, a.as_ref(), &changes, goal, follow, &go_on) {
                Ok(Some(r)) => JobResult::Travelled(Box::new(Replayed { version, ..r })),
                Ok(None) => JobResult::Cancelled,
                Err(why) => JobResult::Failed(format!("cannot go back: {why}")),
            }
        });
    }

    /// Cancels the jump under way, if any.
    pub fn cancel(&mut self, cx: &mut Ctx) {
        if self.jumping.take().is_some() {
            cx.cancel_jobs_named(TRAVEL_JOB);
        }
    }

    /// Cancels the jump under way when the run moved or changed since it was asked for.
    pub fn cancel_if_stale(&mut self, cx: &mut Ctx) {
        if self.jumping.is_some_and(|(_, v)| v != self.version) {
            self.cancel(cx);
        }
    }

    /// A jump's result came: true when it is of the run as it is now (then the history is
    /// the replay's, and `log` keeps the changes made by the goal, the others go ahead).
    pub fn arrived(&mut self, r: &Replayed, log: &mut Recorder) -> bool {
        let wanted = self.jumping.take();
        if wanted != Some((r.goal, r.version)) || r.version != self.version {
            return false;
        }
        let in_log = log.this_run().len();
        if r.applied <= in_log {
            let mut later: VecDeque<Entry> = log.take_after(r.applied).into();
            later.extend(self.ahead.drain(..));
            self.ahead = later;
        } else {
            for e in self.ahead.drain(..r.applied - in_log).collect::<Vec<_>>() {
                log.put_back(e);
            }
        }
        self.ends = r.ends.clone();
        self.version += 1;
        true
    }
}

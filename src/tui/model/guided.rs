//! The guided optimum in the workbench: computed by a background job for the map, S, T
//! and guidance setting in force (again whenever one of them changes; a result for an
//! older setting is dropped), shown by the statistics panel beside A* with the gap split
//! of the current best; and the status line's word when every ant of an iteration died.

use crate::colony::{
    AntStatus, Budget, Colony, Config, GapSplit, GuidedOptimum, GuidedOutcome, gap_split,
};
use crate::experiment::guided::{DEFAULT_SECONDS, default_budget, guided_for};
use crate::grid::{Grid, Pos};
use crate::tui::ctx::Ctx;
pub use crate::tui::jobs::GuidedFor;
use crate::tui::jobs::JobResult;
use std::sync::Arc;

/// What the status line calls the job.
pub const GUIDED_JOB: &str = "computing the guided optimum";

/// The guided optimum: what is wanted now, and the last result for it.
#[derive(Clone, Debug, Default)]
pub struct Guided {
    /// The setting of the job running or done (`None` before the first).
    wanted: Option<GuidedFor>,
    /// Its result, with the A* length under the same diagonal rule.
    result: Option<(Arc<GuidedOptimum>, Option<f64>)>,
}

impl Guided {
    /// Starts a job for `now` (on `grid` with `config`) unless the last one was for it
    /// (cancelling that one).
    pub fn refresh(&mut self, now: GuidedFor, grid: &Grid, config: &Config, cx: &mut Ctx) {
        if self.wanted == Some(now) {
            return;
        }
        cx.cancel_jobs_named(GUIDED_JOB);
        *self = Guided {
            wanted: Some(now),
            result: None,
        };
        let (grid, config) = (grid.clone(), config.clone());
        cx.spawn(GUIDED_JOB, move |ctx| {
            // Esc or a newer setting sets the job's flag; the search stops at its next state.
            let budget = Budget {
                cancel: Some(ctx.cancel_handle()),
                ..default_budget(&grid, Some(DEFAULT_SECONDS))
            };
            let (optimum, astar) = guided_for(&grid, now.start, now.target, &config, &budget);
            if ctx.cancelled() {
                JobResult::Cancelled
            } else {
                JobResult::Guided {
                    of: now,
                    optimum: Arc::new(optimum),
                    astar,
                }
            }
        });
    }

    /// A job's result: kept when it is for the setting wanted and in force (`now`).
    pub fn done(
        &mut self,
        of: GuidedFor,
        optimum: Arc<GuidedOptimum>,
        astar: Option<f64>,
        now: GuidedFor,
    ) {
        if self.wanted == Some(of) && of == now {
            self.result = Some((optimum, astar));
        }
    }

    /// The guided optimum of the setting `now`, once computed (and the A* length).
    pub fn optimum(&self, now: GuidedFor) -> Option<(&GuidedOptimum, Option<f64>)> {
        if self.wanted != Some(now) {
            return None;
        }
        self.result.as_ref().map(|(o, a)| (o.as_ref(), *a))
    }

    /// The gap split of a best of length `best` (`None` until the guided optimum of `now`
    /// is known, or when T is unreachable).
    pub fn gap_split(&self, now: GuidedFor, best: Option<f64>) -> Option<GapSplit> {
        let (o, astar) = self.optimum(now)?;
        let astar = astar.filter(|&a| a > 0.0)?;
        Some(gap_split(astar, Some(&o.outcome), best))
    }

    /// After an iteration of `colony` in which no ant reached T: says so on the status
    /// line, and why — every guided walk dies here (when the guided optimum of `now` says
    /// so), else where most died.
    pub fn tell_if_all_died(&self, now: GuidedFor, colony: &Colony, grid: &Grid, cx: &mut Ctx) {
        let Some(s) = colony.stats().last() else {
            return;
        };
        if s.succeeded > 0 || s.dead == 0 {
            return;
        }
        let head = "every ant died this iteration";
        let optimum = self.optimum(now);
        let dies = matches!(
            optimum,
            Some((o, Some(_))) if o.outcome == GuidedOutcome::EveryWalkDies
        );
        if dies {
            cx.warn(format!(
                "{head} — every guided walk dies here; try dead_end = backtrack"
            ));
            return;
        }
        let mut at: Vec<(Pos, usize)> = Vec::new();
        for a in colony
            .ants()
            .iter()
            .filter(|a| a.status() == AntStatus::Dead)
        {
            let p = grid.pos(a.position());
            match at.iter_mut().find(|(q, _)| *q == p) {
                Some((_, n)) => *n += 1,
                None => at.push((p, 1)),
            }
        }
        at.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        let mut text = format!("{head} — most at {}", where_died(&at, s.dead));
        match optimum {
            None => text += " (the guided optimum is still being computed)",
            Some((o, _)) => {
                if let Some(w) = o.outcome.walk() {
                    let what = if o.states == 0 { "path" } else { "guided walk" };
                    text += &format!(
                        "; a {what} of {:.4} exists, so more ants or iterations may find it",
                        w.length
                    );
                }
            }
        }
        cx.warn(text);
    }
}

/// "(3,4): 12 of 20 ants, (5,6): 5" — the cells where the most died (at most three).
fn where_died(at: &[(Pos, usize)], dead: usize) -> String {
    at.iter()
        .take(3)
        .enumerate()
        .map(|(i, (p, n))| {
            if i == 0 {
                format!("{p}: {n} of {dead} ants")
            } else {
                format!("{p}: {n}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

//! The guided optimum in the workbench (issue 12 part 2): computed by a background job for
//! the map, S, T and guidance setting in force (again whenever one of them changes; a
//! result for an older setting is dropped), shown by the statistics panel beside A* with
//! the gap split of the current best; and the status line's word when every ant of an
//! iteration died.

use super::app::App;
use super::jobs::JobResult;
use crate::colony::{AntStatus, Budget, GapSplit, GuidedOptimum, GuidedOutcome, gap_split};
use crate::experiment::guided::{DEFAULT_SECONDS, GuidanceKey, default_budget, guided_for};
use crate::grid::Pos;
use std::sync::Arc;

/// What the status line calls the job.
pub(crate) const GUIDED_JOB: &str = "computing the guided optimum";

/// What a guided optimum was computed for: the map (by its generation, bumped by every
/// edit), S, T and the guidance setting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GuidedFor {
    pub generation: u64,
    pub start: Pos,
    pub target: Pos,
    pub key: GuidanceKey,
}

/// The app's guided optimum: what is wanted now, and the last result for it.
#[derive(Clone, Debug, Default)]
pub(crate) struct GuidedPanel {
    /// The setting of the job running or done (`None` before the first).
    wanted: Option<GuidedFor>,
    /// Its result, with the A* length under the same diagonal rule.
    result: Option<(Arc<GuidedOptimum>, Option<f64>)>,
}

impl App {
    fn guided_for_now(&self) -> GuidedFor {
        GuidedFor {
            generation: self.generation,
            start: self.start,
            target: self.target,
            key: GuidanceKey::of(self.colony.config()),
        }
    }

    /// Starts a guided-optimum job when the map, S, T or the guidance setting changed
    /// since the last one (cancelling that one); called after every action.
    pub(crate) fn refresh_guided(&mut self) {
        if self.stale {
            return; // the map is rebuilt on the next frame, with a new generation
        }
        let now = self.guided_for_now();
        if self.guided.wanted == Some(now) {
            return;
        }
        self.cancel_jobs_named(GUIDED_JOB);
        self.guided = GuidedPanel {
            wanted: Some(now),
            result: None,
        };
        let (grid, config) = (self.map.grid.clone(), self.colony.config().clone());
        self.spawn_job(GUIDED_JOB, move |ctx| {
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

    /// A guided-optimum job's result: kept when it is for the setting in force.
    pub(crate) fn guided_done(
        &mut self,
        of: GuidedFor,
        optimum: Arc<GuidedOptimum>,
        astar: Option<f64>,
    ) {
        if self.guided.wanted == Some(of) && of == self.guided_for_now() {
            self.guided.result = Some((optimum, astar));
        }
    }

    /// The guided optimum of the setting in force, once computed (and the A* length).
    pub fn guided_optimum(&self) -> Option<(&GuidedOptimum, Option<f64>)> {
        if self.guided.wanted != Some(self.guided_for_now()) {
            return None;
        }
        self.guided.result.as_ref().map(|(o, a)| (o.as_ref(), *a))
    }

    /// The gap split of the current best (`None` until the guided optimum is known, or
    /// when T is unreachable).
    pub fn gap_split_now(&self) -> Option<GapSplit> {
        let (o, astar) = self.guided_optimum()?;
        let astar = astar.filter(|&a| a > 0.0)?;
        let best = self.colony.best().map(|b| b.length);
        Some(gap_split(astar, Some(&o.outcome), best))
    }

    /// After an iteration in which no ant reached T: says so on the status line, and why —
    /// every guided walk dies here (when the guided optimum says so), else where most died.
    pub(crate) fn say_if_all_died(&mut self) {
        let c = &self.colony;
        let Some(s) = c.stats().last() else { return };
        if s.succeeded > 0 || s.dead == 0 {
            return;
        }
        let head = "every ant died this iteration";
        let dies = matches!(
            self.guided_optimum(),
            Some((o, Some(_))) if o.outcome == GuidedOutcome::EveryWalkDies
        );
        if dies {
            self.ui.warn(format!(
                "{head} — every guided walk dies here; try dead_end = backtrack"
            ));
            return;
        }
        let mut at: Vec<(Pos, usize)> = Vec::new();
        for a in c.ants().iter().filter(|a| a.status() == AntStatus::Dead) {
            let p = self.map.grid.pos(a.position());
            match at.iter_mut().find(|(q, _)| *q == p) {
                Some((_, n)) => *n += 1,
                None => at.push((p, 1)),
            }
        }
        at.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        let mut text = format!("{head} — most at {}", where_died(&at, s.dead));
        if self.guided_optimum().is_none() {
            text += " (the guided optimum is still being computed)";
        } else if let Some((o, _)) = self.guided_optimum()
            && let Some(w) = o.outcome.walk()
        {
            let what = if o.states == 0 { "path" } else { "guided walk" };
            text += &format!(
                "; a {what} of {:.4} exists, so more ants or iterations may find it",
                w.length
            );
        }
        self.ui.warn(text);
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

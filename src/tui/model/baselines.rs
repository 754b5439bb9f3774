//! The baselines of the map as it is (SPEC 5, in [`Algo::ALL`] order), planned again on a
//! background thread after every change of the map or of the diagonal rule, so a large
//! map's planning never holds a frame; and the generation of the problem they count
//! (bumped by each such change), by which every job's result is told current or late.

use crate::grid::{Diagonal, Grid, Pos};
use crate::search::{self, Algo, SearchResult};
use crate::tui::ctx::Ctx;
use crate::tui::jobs::{JobContext, JobResult};

/// What the status line calls the job.
pub const BASELINES_JOB: &str = "planning the baselines";

/// The baselines and the generation of the problem.
#[derive(Debug, Default)]
pub struct Baselines {
    results: Vec<SearchResult>,
    /// Bumped by every change of the map (or the diagonal rule): a job planned for an
    /// older generation reports too late and is ignored.
    generation: u64,
    /// The generation the results are of.
    of: u64,
}

impl Baselines {
    /// The baselines of `grid`, planned at once (what the workbench opens with).
    pub fn planned(grid: &Grid, start: Pos, target: Pos, rule: Diagonal) -> Baselines {
        Baselines {
            results: plan(grid, start, target, rule, &JobContext::inline()),
            generation: 0,
            of: 0,
        }
    }

    /// Every baseline's result (in [`Algo::ALL`] order) for the map as it was last planned.
    pub fn all(&self) -> &[SearchResult] {
        &self.results
    }

    pub fn get(&self, algo: Algo) -> Option<&SearchResult> {
        self.results.iter().find(|r| r.algo == algo)
    }

    /// The baselines are being planned again for the map as it is now.
    pub fn pending(&self) -> bool {
        self.of != self.generation
    }

    /// The generation of the problem now.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The problem changed: plans every baseline anew on a background thread (the previous
    /// planning, if still running, is cancelled).
    pub fn replan(&mut self, grid: &Grid, start: Pos, target: Pos, rule: Diagonal, cx: &mut Ctx) {
        self.generation += 1;
        cx.cancel_jobs_named(BASELINES_JOB);
        let (grid, generation) = (grid.clone(), self.generation);
        cx.spawn(BASELINES_JOB, move |ctx| {
            let results = plan(&grid, start, target, rule, ctx);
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

    /// A planning job's results: kept when they are of the problem as it is now.
    pub fn planned_for(&mut self, generation: u64, results: Vec<SearchResult>) {
        if generation == self.generation {
            self.results = results;
            self.of = generation;
        }
    }
}

/// Every baseline on `grid` (in [`Algo::ALL`] order); stops early when cancelled.
fn plan(
    grid: &Grid,
    start: Pos,
    target: Pos,
    rule: Diagonal,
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

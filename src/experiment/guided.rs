//! The guided optimum beside A* for colony rows (issue 12 part 2): for each row, the
//! shortest walk an ant of its configuration can make ([`guided_optimum`]), and its mean
//! (and best) length's gap to A* split into the structural part and the search's
//! ([`gap_split`]).
//!
//! The guided optimum depends only on the problem and the row's guidance setting
//! ([`GuidanceKey`]: direction guidance, its rule and reference, the diagonal rule), so a
//! table computes it once per distinct setting, not per row or seed.

use super::Problem;
use super::stats::TrialStats;
use crate::colony::{
    Budget, Config, GapSplit, GuidanceReference, GuidanceRule, GuidedOptimum, GuidedOutcome,
    GuidedWalk, gap_split, guided_optimum,
};
use crate::grid::{Diagonal, Grid, Pos, path_length};
use crate::search::{Algo, plan};
use serde_json::{Value, json};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// What the guided optimum of a configuration depends on (with the problem).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GuidanceKey {
    /// The rule and reference when direction guidance is on.
    pub guidance: Option<(GuidanceRule, GuidanceReference)>,
    pub diagonal: Diagonal,
}

impl GuidanceKey {
    pub fn of(config: &Config) -> GuidanceKey {
        let s = &config.strategies;
        GuidanceKey {
            guidance: s
                .direction_guidance
                .then_some((s.guidance_rule, s.guidance_reference)),
            diagonal: config.params.diagonal,
        }
    }
}

/// Map cells × states the default budget allows: the cost of a state grows with the cells
/// its closure spans, so a fixed number of states would take seconds on a 512×512 map
/// (about 12 ms a state there) and be needlessly small on a 20×20 one.
const WORK: usize = 5_000_000;

/// The budget the tables use unless told otherwise: states scaled to the map (16 000 on a
/// 20×20 map, where no public map needs 400; 50 on a 512×512 one, about a second), and
/// at most `max_time`. Without a time limit it is deterministic: the same answer on any
/// machine and load (what `antlab report` needs for byte-identical files).
pub fn default_budget(grid: &Grid, max_time: Option<Duration>) -> Budget {
    let cells = grid.free_count().max(1);
    Budget {
        max_states: (WORK / cells).clamp(50, 1_000_000),
        max_time,
    }
}

/// The time limit of the default budget in `compare`, `trials`, `tune` and the workbench.
pub const DEFAULT_SECONDS: Duration = Duration::from_secs(5);

/// One row's diagnosis: the guided optimum of its setting, A* under the same diagonal
/// rule, and the gap split of the row's mean and best lengths.
#[derive(Clone, Debug, PartialEq)]
pub struct RowGuided {
    pub optimum: Arc<GuidedOptimum>,
    /// The A* length under the row's diagonal rule (`None`: T is unreachable).
    pub astar: Option<f64>,
    /// The split of the mean length (`None` without an A* length).
    pub mean: Option<GapSplit>,
    /// The split of the best length.
    pub best: Option<GapSplit>,
}

impl RowGuided {
    /// The split of `stats`' mean and best lengths against `optimum`.
    pub fn of(optimum: Arc<GuidedOptimum>, astar: Option<f64>, stats: &TrialStats) -> RowGuided {
        let split = |len: Option<f64>| {
            astar
                .filter(|&a| a > 0.0)
                .map(|a| gap_split(a, Some(&optimum.outcome), len))
        };
        RowGuided {
            mean: split(stats.length.map(|l| l.mean)),
            best: split(stats.length.map(|l| l.best)),
            optimum,
            astar,
        }
    }
}

/// The guided optimum of every configuration of `configs` on `problem`, computed once per
/// distinct [`GuidanceKey`] (in order of first appearance), with the A* length under its
/// diagonal rule. Without direction guidance every shortest path is a walk an ant can make
/// (it never revisits a cell, and every free unvisited neighbour is a candidate), so the
/// guided optimum is A*'s path itself and no search runs.
pub fn guided_optima<'a>(
    problem: &Problem,
    configs: impl IntoIterator<Item = &'a Config>,
    budget: &Budget,
) -> Vec<(Arc<GuidedOptimum>, Option<f64>)> {
    let mut done: Vec<(GuidanceKey, Arc<GuidedOptimum>, Option<f64>)> = Vec::new();
    configs
        .into_iter()
        .map(|config| {
            let key = GuidanceKey::of(config);
            if let Some((_, o, a)) = done.iter().find(|(k, ..)| *k == key) {
                return (o.clone(), *a);
            }
            let (o, a) = guided_for(
                problem.grid(),
                problem.start,
                problem.target,
                config,
                budget,
            );
            let o = Arc::new(o);
            done.push((key, o.clone(), a));
            (o, a)
        })
        .collect()
}

/// The guided optimum of `config` from `start` to `target` (A*'s path without direction
/// guidance, see [`guided_optima`]) and the A* length under its diagonal rule.
pub fn guided_for(
    grid: &Grid,
    s: Pos,
    t: Pos,
    config: &Config,
    budget: &Budget,
) -> (GuidedOptimum, Option<f64>) {
    let clock = Instant::now();
    let key = GuidanceKey::of(config);
    let astar = plan(Algo::AStar, grid, s, t, key.diagonal);
    let length = astar.found.then_some(astar.length);
    if key.guidance.is_some() {
        return (guided_optimum(grid, s, t, config, budget), length);
    }
    let outcome = if astar.found {
        GuidedOutcome::Exact(GuidedWalk {
            length: path_length(&astar.path),
            path: astar.path,
        })
    } else {
        GuidedOutcome::EveryWalkDies
    };
    let optimum = GuidedOptimum {
        outcome,
        expanded: 0,
        states: 0,
        seconds: clock.elapsed().as_secs_f64(),
    };
    (optimum, length)
}

/// The guided optima of `stats`' rows (one per row, shared between equal settings).
pub fn annotate<'a>(
    problem: &Problem,
    rows: impl IntoIterator<Item = (&'a Config, &'a TrialStats)> + Clone,
    budget: &Budget,
) -> Vec<RowGuided> {
    let optima = guided_optima(problem, rows.clone().into_iter().map(|r| r.0), budget);
    rows.into_iter()
        .zip(optima)
        .map(|((_, stats), (o, a))| RowGuided::of(o, a, stats))
        .collect()
}

/// Total seconds spent on the distinct guided optima of `rows`.
pub fn seconds<'a>(rows: impl IntoIterator<Item = &'a RowGuided>) -> f64 {
    let mut seen: Vec<&Arc<GuidedOptimum>> = Vec::new();
    for r in rows {
        if !seen.iter().any(|o| Arc::ptr_eq(o, &r.optimum)) {
            seen.push(&r.optimum);
        }
    }
    seen.iter().map(|o| o.seconds).sum()
}

/// A finite number, or null (JSON has no ∞).
fn finite(x: f64) -> Value {
    if x.is_finite() { json!(x) } else { Value::Null }
}

/// `"guided"`: length (of the walk found; null when none), found, exact, lower_bound,
/// states, seconds (moved to timing.json by `antlab report`).
pub fn guided_json(g: &RowGuided) -> Value {
    let o = &g.optimum;
    let walk = o.outcome.walk();
    json!({
        "length": walk.map(|w| w.length),
        "found": walk.is_some(),
        "exact": o.outcome.is_exact(),
        "lower_bound": o.outcome.lower_bound(),
        "every_walk_dies": o.outcome == GuidedOutcome::EveryWalkDies,
        "states": o.states,
        "astar": g.astar,
        "seconds": o.seconds,
    })
}

/// A part of the split: a number when the guided optimum is exact, else {min, max}.
fn part_json(p: Option<[f64; 2]>) -> Value {
    match p {
        None => Value::Null,
        Some([lo, hi]) if lo == hi => finite(lo),
        Some([lo, hi]) => json!({"min": finite(lo), "max": finite(hi)}),
    }
}

fn split_json(s: &GapSplit) -> Value {
    json!({
        "above_astar": s.above_astar.map_or(Value::Null, finite),
        "structural": part_json(s.structural),
        "search": part_json(s.search),
        "text": s.to_string(),
    })
}

/// `"gap"`: the split of the mean length (above_astar, structural, search in % of A*,
/// text), and the same of the best length under `"best"`.
pub fn gap_json(g: &RowGuided) -> Value {
    match &g.mean {
        None => Value::Null,
        Some(mean) => {
            let mut v = split_json(mean);
            if let Some(best) = &g.best {
                v["best"] = split_json(best);
            }
            v
        }
    }
}

/// The guided optimum in a few words: "39.3137 (exact, 41 states)", "at least 162.87
/// (budget ran out after 50 states)", "none: every guided walk dies (exact)".
pub fn describe(o: &GuidedOptimum) -> String {
    match &o.outcome {
        GuidedOutcome::Exact(w) if o.states == 0 => {
            format!("{:.4} (exact: guidance off, any shortest path)", w.length)
        }
        GuidedOutcome::Exact(w) => format!("{:.4} (exact, {} states)", w.length, o.states),
        GuidedOutcome::EveryWalkDies => {
            format!("none: every guided walk dies ({} states)", o.states)
        }
        GuidedOutcome::Bound { lower_bound, best } => {
            let found = best
                .as_ref()
                .map_or(String::new(), |w| format!(", walk found {:.4}", w.length));
            format!(
                "at least {lower_bound:.4}{found} (budget ran out after {} states)",
                o.states
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    #[test]
    fn one_search_per_guidance_setting() {
        let p = paper20();
        let a = small("msaaco");
        let mut b = a.clone();
        b.params.rho = 0.3; // not part of the key
        let mut c = a.clone();
        c.strategies.guidance_rule = GuidanceRule::Either;
        let off = small("aco");
        let budget = default_budget(p.grid(), None);
        let got = guided_optima(&p, [&a, &b, &c, &off], &budget);
        assert!(Arc::ptr_eq(&got[0].0, &got[1].0));
        assert!(!Arc::ptr_eq(&got[0].0, &got[2].0));
        // Guidance off: the guided optimum is the A* length, without a search.
        let astar = got[3].1.unwrap();
        assert_eq!(got[3].0.outcome.walk().map(|w| w.length), Some(astar));
        assert_eq!(got[3].0.states, 0);
        // Guidance on: a real search, never below A*.
        let g = got[0].0.outcome.walk().unwrap().length;
        assert!(got[0].0.states > 0 && g >= astar - 1e-9);
    }

    #[test]
    fn default_budget_scales_with_the_map() {
        let p = paper20();
        let b = default_budget(p.grid(), None);
        assert_eq!(b.max_states, WORK / p.grid().free_count());
        assert_eq!(b.max_time, None);
    }
}

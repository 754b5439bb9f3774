//! The classical baselines of section 4 (SPEC 5), one file per algorithm, all on the same
//! [`Neighbourhood`] so every one honours the `diagonal` rule. Each reports a
//! [`SearchResult`]: found, length, turns, nodes expanded, the cell-by-cell path and time.
//!
//! "Expanded" counts the nodes whose successors were generated (for JPS: jump points), the
//! target itself not included.

mod astar;
mod best_first;
mod bfs;
pub mod cost;
mod dijkstra;
mod fewest_turns;
mod jps;
mod trace;

use crate::grid::{CellIndex, Diagonal, Grid, Neighbourhood, Pos, path_length, turns};
use std::fmt;
use std::str::FromStr;
use std::time::Instant;

/// Which baseline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Algo {
    AStar,
    Dijkstra,
    Bfs,
    BestFirst,
    Jps,
    Trace,
    FewestTurns,
}

impl Algo {
    pub const ALL: [Algo; 7] = [
        Algo::AStar,
        Algo::Dijkstra,
        Algo::Bfs,
        Algo::BestFirst,
        Algo::Jps,
        Algo::Trace,
        Algo::FewestTurns,
    ];

    /// The name used on the command line and in JSON.
    pub const fn name(self) -> &'static str {
        match self {
            Algo::AStar => "astar",
            Algo::Dijkstra => "dijkstra",
            Algo::Bfs => "bfs",
            Algo::BestFirst => "best-first",
            Algo::Jps => "jps",
            Algo::Trace => "trace",
            Algo::FewestTurns => "fewest-turns",
        }
    }

    /// Whether the algorithm always returns a shortest path (SPEC 5).
    pub const fn is_optimal(self) -> bool {
        matches!(
            self,
            Algo::AStar | Algo::Dijkstra | Algo::Jps | Algo::FewestTurns
        )
    }
}

impl fmt::Display for Algo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Algo {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().to_ascii_lowercase().replace('_', "-");
        let norm = match norm.as_str() {
            "a*" | "a-star" => "astar",
            "bestfirst" | "greedy" => "best-first",
            "fewestturns" => "fewest-turns",
            other => other,
        };
        Algo::ALL
            .into_iter()
            .find(|a| a.name() == norm)
            .ok_or_else(|| {
                let names: Vec<_> = Algo::ALL.iter().map(|a| a.name()).collect();
                format!("unknown algorithm {s:?} (expected {})", names.join(", "))
            })
    }
}

/// What a baseline reports. Unreachable target: `found == false`, empty path, length 0.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchResult {
    pub algo: Algo,
    pub found: bool,
    /// `grid::path_length` of `path` (0 when not found).
    pub length: f64,
    /// `grid::turns` of `path`.
    pub turns: usize,
    pub expanded: usize,
    /// Every cell from start to target, both included.
    pub path: Vec<Pos>,
    /// Wall-clock time of the search itself.
    pub seconds: f64,
}

/// What one algorithm returns before it is turned into a [`SearchResult`].
pub(crate) struct Outcome {
    pub path: Option<Vec<CellIndex>>,
    pub expanded: usize,
}

/// Plans a path from `start` to `target` under `rule`. Both must be free cells of `grid`
/// (the CLI checks this at the edge); otherwise the result is "not found".
pub fn plan(algo: Algo, grid: &Grid, start: Pos, target: Pos, rule: Diagonal) -> SearchResult {
    let nb = Neighbourhood::new(grid, rule);
    plan_with(algo, grid, &nb, start, target)
}

/// [`plan`] with a precomputed neighbourhood (its rule is the one used), for callers that
/// plan many times on one map; `seconds` then covers the search alone.
pub fn plan_with(
    algo: Algo,
    grid: &Grid,
    nb: &Neighbourhood,
    start: Pos,
    target: Pos,
) -> SearchResult {
    let clock = Instant::now();
    let outcome = if !grid.is_free(start) || !grid.is_free(target) {
        Outcome {
            path: None,
            expanded: 0,
        }
    } else if start == target {
        Outcome {
            path: Some(vec![grid.index(start)]),
            expanded: 0,
        }
    } else {
        let (s, t) = (grid.index(start), grid.index(target));
        match algo {
            Algo::AStar => astar::search(grid, nb, s, t),
            Algo::Dijkstra => dijkstra::search(nb, s, t),
            Algo::Bfs => bfs::search(nb, s, t),
            Algo::BestFirst => best_first::search(grid, nb, s, t),
            Algo::Jps => jps::search(grid, nb, s, t),
            Algo::Trace => trace::search(grid, nb, s, t),
            Algo::FewestTurns => fewest_turns::search(grid, nb, s, t),
        }
    };
    let seconds = clock.elapsed().as_secs_f64();
    let path: Vec<Pos> = outcome
        .path
        .unwrap_or_default()
        .into_iter()
        .map(|i| grid.pos(i))
        .collect();
    SearchResult {
        algo,
        found: !path.is_empty(),
        length: path_length(&path),
        turns: turns(&path),
        expanded: outcome.expanded,
        path,
        seconds,
    }
}

/// Follows parent links from `target` back to the start (whose parent is `NONE`).
pub(crate) fn walk_back(parent: &[u32], target: CellIndex) -> Vec<CellIndex> {
    let mut path = vec![target];
    let mut at = target;
    while parent[at] != NONE {
        at = parent[at] as CellIndex;
        path.push(at);
    }
    path.reverse();
    path
}

/// "No parent" in the parent arrays (maps have at most 4096² cells, so `u32` fits).
pub(crate) const NONE: u32 = u32::MAX;

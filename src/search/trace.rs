//! Trace, after PathFinding.js's `TraceFinder`: A* in which, at every expansion of a cell
//! with `k` allowed moves, each improved neighbour gets `g = (g_cell + step) · k / 9`, so
//! crowded cells look cheap and open cells dear. As in TraceFinder, the improvement test
//! compares the unscaled `g_cell + step` with the neighbour's stored (scaled) `g`, and the
//! heuristic is TraceFinder's default, the Manhattan distance. **Not optimal.**
//!
//! Floats are fine here (nothing is compared for ties); the open list is a binary heap with
//! lazy deletion, which plays the role of TraceFinder's `updateItem`.

use super::{NONE, Outcome, walk_back};
use crate::grid::{CellIndex, Grid, Neighbourhood};
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// An `f` value ordered by `total_cmp` (all values here are finite).
#[derive(Clone, Copy, PartialEq)]
struct F(f64);

impl Eq for F {}

impl PartialOrd for F {
    fn partial_cmp(&self, o: &F) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for F {
    fn cmp(&self, o: &F) -> Ordering {
        self.0.total_cmp(&o.0)
    }
}

pub(crate) fn search(grid: &Grid, nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let goal = grid.pos(t);
    let manhattan = |c: CellIndex| {
        let p = grid.pos(c);
        (p.row.abs_diff(goal.row) + p.col.abs_diff(goal.col)) as f64
    };
    let n = grid.len();
    let mut g = vec![0.0f64; n];
    let mut f = vec![0.0f64; n];
    let mut opened = vec![false; n];
    let mut closed = vec![false; n];
    let mut parent = vec![NONE; n];
    let mut open = BinaryHeap::new();
    opened[s] = true;
    open.push(Reverse((F(0.0), s)));
    let mut expanded = 0;
    while let Some(Reverse((F(fc), c))) = open.pop() {
        if closed[c] || fc.to_bits() != f[c].to_bits() {
            continue; // a stale entry, superseded by a later push
        }
        closed[c] = true;
        if c == t {
            return Outcome {
                path: Some(walk_back(&parent, t)),
                expanded,
            };
        }
        expanded += 1;
        let k = f64::from(nb.degree(c));
        for (d, m) in nb.moves(c) {
            if closed[m] {
                continue;
            }
            let step = if d & 1 == 1 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            let ng = g[c] + step;
            if !opened[m] || ng < g[m] {
                g[m] = ng * k / 9.0;
                f[m] = g[m] + manhattan(m);
                parent[m] = c as u32;
                opened[m] = true;
                open.push(Reverse((F(f[m]), m)));
            }
        }
    }
    Outcome {
        path: None,
        expanded,
    }
}

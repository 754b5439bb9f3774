//! Greedy best-first search: always expands the open cell closest to the target by octile
//! distance (ties: the earliest discovered), and fixes a cell's parent when it is first
//! seen. Fast and goal-directed, but **not optimal**.

use super::cost::Cost;
use super::{NONE, Outcome, walk_back};
use crate::grid::{CellIndex, Grid, Neighbourhood};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

pub(crate) fn search(grid: &Grid, nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let goal = grid.pos(t);
    let mut parent = vec![NONE; grid.len()];
    let mut seen = vec![false; grid.len()];
    let mut open = BinaryHeap::new();
    let mut order = 0u64;
    seen[s] = true;
    open.push(Reverse((Cost::octile(grid.pos(s), goal), order, s)));
    let mut expanded = 0;
    while let Some(Reverse((_, _, c))) = open.pop() {
        if c == t {
            return Outcome {
                path: Some(walk_back(&parent, t)),
                expanded,
            };
        }
        expanded += 1;
        for (_, n) in nb.moves(c) {
            if !seen[n] {
                seen[n] = true;
                parent[n] = c as u32;
                order += 1;
                open.push(Reverse((Cost::octile(grid.pos(n), goal), order, n)));
            }
        }
    }
    Outcome {
        path: None,
        expanded,
    }
}

//! Fewest turns among shortest paths (SPEC 7): a Dijkstra over (cell, heading) states, the
//! heading being the direction of the step into the cell (none at the start), with cost
//! (length, turns) compared lexicographically; a step costs (1 or √2, 1 if it changes the
//! heading else 0). Lengths are exact [`Cost`]s, so equally long paths really tie and the
//! turn count decides. **Optimal in length, and fewest turns among the shortest paths.**
//!
//! The search is goal-directed with the potential (octile distance to T, 0): it is
//! consistent for the lexicographic cost (the length part is the usual octile bound, the
//! turn part never decreases), so Dijkstra on the reduced costs — this A* — settles the
//! same states with the same keys as plain Dijkstra, only fewer of them.

use super::cost::Cost;
use super::{NONE, Outcome};
use crate::grid::{CellIndex, Grid, Neighbourhood};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Headings 0..8 are `Dir` indices; 8 is "no step yet" (the start).
const HEADINGS: usize = 9;
const NO_HEADING: usize = 8;

pub(crate) fn search(grid: &Grid, nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let goal = grid.pos(t);
    let states = grid.len() * HEADINGS;
    let mut best: Vec<(Cost, u32)> = vec![(Cost::ZERO, u32::MAX); states];
    let mut parent = vec![NONE; states];
    let mut closed = vec![false; states];
    let mut open = BinaryHeap::new();
    let s0 = s * HEADINGS + NO_HEADING;
    best[s0] = (Cost::ZERO, 0);
    open.push(Reverse((Cost::octile(grid.pos(s), goal), 0u32, s0)));
    let mut expanded = 0;
    while let Some(Reverse((_, _, state))) = open.pop() {
        if closed[state] {
            continue; // a stale entry; the first pop of a state is its best (consistency)
        }
        closed[state] = true;
        let (cell, heading) = (state / HEADINGS, state % HEADINGS);
        if cell == t {
            return Outcome {
                path: Some(cells_of(&parent, state)),
                expanded,
            };
        }
        expanded += 1;
        let (len, turns) = best[state];
        for (d, n) in nb.moves(cell) {
            let next = n * HEADINGS + d;
            if closed[next] {
                continue;
            }
            let turn = u32::from(heading != NO_HEADING && heading != d);
            let key = (len + Cost::step(d), turns + turn);
            if key < best[next] || best[next].1 == u32::MAX {
                best[next] = key;
                parent[next] = state as u32;
                let f = key.0 + Cost::octile(grid.pos(n), goal);
                open.push(Reverse((f, key.1, next)));
            }
        }
    }
    Outcome {
        path: None,
        expanded,
    }
}

fn cells_of(parent: &[u32], last: usize) -> Vec<CellIndex> {
    let mut path = vec![last / HEADINGS];
    let mut at = last;
    while parent[at] != NONE {
        at = parent[at] as usize;
        path.push(at / HEADINGS);
    }
    path.reverse();
    path
}

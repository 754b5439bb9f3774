//! Fewest turns among shortest paths (SPEC 7): a Dijkstra over (cell, heading) states, the
//! heading being the direction of the step into the cell (none at the start), with cost
//! (length, turns) compared lexicographically; a step costs (1 or √2, 1 if it changes the
//! heading else 0). Lengths are exact [`Cost`]s, so equally long paths really tie and the
//! turn count decides. **Optimal in length, and fewest turns among the shortest paths.**
//!
//! Done in two passes so that wide open maps (where most cells get several headings) stay
//! fast: first a search over cells from T (A* towards S, run until no open key is below the
//! optimum) gives the exact distance h to T of every cell that can lie on a shortest path. Then the (cell, heading)
//! Dijkstra runs on the reduced costs (length + h, turns) — A* with an exact, consistent
//! potential — where every step off the shortest-path graph (h(u) ≠ step + h(v)) has a
//! positive reduced length and can never win the lexicographic comparison, so it is
//! skipped; what is left is a Dijkstra on turns over the shortest-path graph, whose first
//! settled target state is the lexicographic optimum. `expanded` counts the cells of the
//! first pass plus the states of the second.

use super::Outcome;
use super::cost::Cost;
use crate::grid::{CellIndex, Grid, Neighbourhood};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Headings 0..8 are `Dir` indices; 8 is "no step yet" (the start).
const HEADINGS: usize = 9;
const NO_HEADING: usize = 8;

pub(crate) fn search(grid: &Grid, nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let (to_target, settled) = distances_from(grid, nb, t, s);
    let mut expanded = settled;
    if to_target[s].is_none() {
        return Outcome {
            path: None,
            expanded,
        };
    }
    // Only turn counts are stored: every state opened lies on a shortest path, so its length
    // is implied. Zero means "not seen" (counts are stored plus one), so the arrays are
    // zero-initialised and cheap even for 9 headings per cell.
    let states = grid.len() * HEADINGS;
    let mut turns_plus1 = vec![0u32; states];
    let mut parent_plus1 = vec![0u32; states];
    let mut closed = vec![false; states];
    let mut open = BinaryHeap::new();
    let s0 = s * HEADINGS + NO_HEADING;
    turns_plus1[s0] = 1;
    open.push(Reverse((0u32, s0)));
    while let Some(Reverse((turns, state))) = open.pop() {
        if closed[state] {
            continue; // a stale entry; the first pop of a state is its best
        }
        closed[state] = true;
        let (cell, heading) = (state / HEADINGS, state % HEADINGS);
        if cell == t {
            return Outcome {
                path: Some(cells_of(&parent_plus1, state)),
                expanded,
            };
        }
        expanded += 1;
        let Some(here) = to_target[cell] else {
            continue;
        };
        for (d, n) in nb.moves(cell) {
            // Only steps that stay on a shortest path: h(cell) = step + h(n), with exact h.
            if to_target[n].is_none_or(|h| h + Cost::step(d) != here) {
                continue;
            }
            let next = n * HEADINGS + d;
            let key = turns + u32::from(heading != NO_HEADING && heading != d);
            if !closed[next] && (turns_plus1[next] == 0 || key + 1 < turns_plus1[next]) {
                turns_plus1[next] = key + 1;
                parent_plus1[next] = state as u32 + 1;
                open.push(Reverse((key, next)));
            }
        }
    }
    Outcome {
        path: None,
        expanded,
    }
}

fn cells_of(parent_plus1: &[u32], last: usize) -> Vec<CellIndex> {
    let mut path = vec![last / HEADINGS];
    let mut at = last;
    while parent_plus1[at] != 0 {
        at = parent_plus1[at] as usize - 1;
        path.push(at / HEADINGS);
    }
    path.reverse();
    path
}

/// Exact distances to `from` (moves are symmetric under every rule) of every cell that can
/// lie on a shortest path from `from` to `until`, by A* from `from` towards `until` that goes
/// on until every open key exceeds the optimum D: a cell v on a shortest path has
/// g(v) + octile(v, until) ≤ D, so it is settled by then. Other cells are `None`. Also
/// returns the number of cells expanded.
fn distances_from(
    grid: &Grid,
    nb: &Neighbourhood,
    from: CellIndex,
    until: CellIndex,
) -> (Vec<Option<Cost>>, usize) {
    let aim = grid.pos(until);
    let h = |c: CellIndex| Cost::octile(grid.pos(c), aim);
    let mut dist: Vec<Option<Cost>> = vec![None; grid.len()];
    let mut done = vec![false; grid.len()];
    let mut open = BinaryHeap::new();
    dist[from] = Some(Cost::ZERO);
    open.push(Reverse((h(from), Cost::ZERO, from)));
    let mut optimum = None;
    let mut expanded = 0;
    while let Some(Reverse((f, d, c))) = open.pop() {
        if optimum.is_some_and(|o| f > o) {
            break;
        }
        if done[c] {
            continue;
        }
        done[c] = true;
        if c == until {
            optimum = Some(d);
            continue;
        }
        expanded += 1;
        for (dir, n) in nb.moves(c) {
            let nd = d + Cost::step(dir);
            if !done[n] && dist[n].is_none_or(|old| nd < old) {
                dist[n] = Some(nd);
                open.push(Reverse((nd + h(n), nd, n)));
            }
        }
    }
    for (d, settled) in dist.iter_mut().zip(&done) {
        if !settled {
            *d = None;
        }
    }
    (dist, expanded)
}

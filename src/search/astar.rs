//! A* (the `pathfinding` crate's `astar`) with exact octile costs and the octile
//! heuristic, which is consistent under every diagonal rule. **Optimal.**

use super::Outcome;
use super::cost::Cost;
use crate::grid::{CellIndex, Grid, Neighbourhood};

pub(crate) fn search(grid: &Grid, nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let goal = grid.pos(t);
    let mut expanded = 0;
    let found = pathfinding::prelude::astar(
        &s,
        |&c| {
            expanded += 1;
            nb.moves(c).map(|(d, n)| (n, Cost::step(d)))
        },
        |&c| Cost::octile(grid.pos(c), goal),
        |&c| c == t,
    );
    Outcome {
        path: found.map(|(p, _)| p),
        expanded,
    }
}

//! Dijkstra (the `pathfinding` crate's `dijkstra`) with exact octile costs. **Optimal.**

use super::Outcome;
use super::cost::Cost;
use crate::grid::{CellIndex, Neighbourhood};

pub(crate) fn search(nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let mut expanded = 0;
    let found = pathfinding::prelude::dijkstra(
        &s,
        |&c| {
            expanded += 1;
            nb.moves(c).map(|(d, n)| (n, Cost::step(d)))
        },
        |&c| c == t,
    );
    Outcome {
        path: found.map(|(p, _)| p),
        expanded,
    }
}

//! Breadth-first search (the `pathfinding` crate's `bfs`). Returns a path with the fewest
//! steps; **not optimal in length** (a diagonal step costs √2 but counts as one step).

use super::Outcome;
use crate::grid::{CellIndex, Neighbourhood};

pub(crate) fn search(nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    let mut expanded = 0;
    let path = pathfinding::prelude::bfs(
        &s,
        |&c| {
            expanded += 1;
            nb.moves(c).map(|(_, n)| n)
        },
        |&c| c == t,
    );
    Outcome { path, expanded }
}

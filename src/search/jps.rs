//! Jump point search (Harabor & Grastien, AAAI 2011) for the `no-corner-cut` rule, its
//! native rule here: A* over jump points with the pruning and forced-neighbour tests of the
//! no-corner-cutting variant (a diagonal step needs both orthogonal cells free, so a
//! diagonal move has no forced neighbours; a straight move has one where a side cell opens
//! up behind a wall, and then also looks sideways). **Optimal**, checked against A* on the
//! MovingAI benchmarks and random maps.
//!
//! Under `one-free`, `always` and `never` the pruning rules differ; rather than risk a
//! non-optimal JPS there, the search falls back to [`super::astar`] (same length, but
//! `expanded` is then A*'s count). The returned path is always cell by cell: the straight
//! and diagonal runs between jump points are filled in.

use super::cost::Cost;
use super::{NONE, Outcome, walk_back};
use crate::grid::{CellIndex, Diagonal, Grid, Neighbourhood};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

pub(crate) fn search(grid: &Grid, nb: &Neighbourhood, s: CellIndex, t: CellIndex) -> Outcome {
    if nb.rule() != Diagonal::NoCornerCut {
        return super::astar::search(grid, nb, s, t);
    }
    let j = Jumper::new(grid, t);
    let n = grid.len();
    let mut g = vec![Cost::ZERO; n];
    let mut parent = vec![NONE; n];
    let mut opened = vec![false; n];
    let mut closed = vec![false; n];
    let mut open = BinaryHeap::new();
    let h = |c: CellIndex| Cost::octile(grid.pos(c), grid.pos(t));
    opened[s] = true;
    open.push(Reverse((h(s), Reverse(Cost::ZERO), s)));
    let mut expanded = 0;
    let mut dirs = [(0isize, 0isize); 8];
    while let Some(Reverse((_, _, c))) = open.pop() {
        if closed[c] {
            continue;
        }
        closed[c] = true;
        if c == t {
            return Outcome {
                path: Some(fill_in(grid, &walk_back(&parent, t))),
                expanded,
            };
        }
        expanded += 1;
        let here = j.coords(c);
        let count = if parent[c] == NONE {
            start_dirs(nb, c, &mut dirs)
        } else {
            let from = j.coords(parent[c] as CellIndex);
            j.pruned_dirs(
                here,
                (here.0 - from.0).signum(),
                (here.1 - from.1).signum(),
                &mut dirs,
            )
        };
        for &(dr, dc) in &dirs[..count] {
            let Some(jp) = j.jump(here.0 + dr, here.1 + dc, dr, dc) else {
                continue;
            };
            let m = j.index(jp);
            if closed[m] {
                continue;
            }
            let ng = g[c] + Cost::octile(grid.pos(c), grid.pos(m));
            if !opened[m] || ng < g[m] {
                opened[m] = true;
                g[m] = ng;
                parent[m] = c as u32;
                // Ties on f go to the larger g (deeper), as in the pathfinding crate's A*.
                open.push(Reverse((ng + h(m), Reverse(ng), m)));
            }
        }
    }
    Outcome {
        path: None,
        expanded,
    }
}

/// At the start every allowed move is a candidate.
fn start_dirs(nb: &Neighbourhood, c: CellIndex, out: &mut [(isize, isize); 8]) -> usize {
    let mut k = 0;
    for (d, _) in nb.moves(c) {
        out[k] = crate::grid::Dir::from_index(d).delta();
        k += 1;
    }
    k
}

/// The grid seen through signed coordinates, so that stepping off the edge is just "blocked".
struct Jumper<'a> {
    grid: &'a Grid,
    rows: isize,
    cols: isize,
    target: (isize, isize),
}

impl<'a> Jumper<'a> {
    fn new(grid: &'a Grid, t: CellIndex) -> Self {
        let p = grid.pos(t);
        Jumper {
            grid,
            rows: grid.rows() as isize,
            cols: grid.cols() as isize,
            target: (p.row as isize, p.col as isize),
        }
    }

    fn coords(&self, c: CellIndex) -> (isize, isize) {
        let p = self.grid.pos(c);
        (p.row as isize, p.col as isize)
    }

    fn index(&self, (r, c): (isize, isize)) -> CellIndex {
        (r * self.cols + c) as CellIndex
    }

    #[inline]
    fn free(&self, r: isize, c: isize) -> bool {
        r >= 0
            && c >= 0
            && r < self.rows
            && c < self.cols
            && self.grid.is_free_index(self.index((r, c)))
    }

    /// The natural and forced successors' directions of a jump point entered moving
    /// (dr, dc).
    fn pruned_dirs(
        &self,
        (r, c): (isize, isize),
        dr: isize,
        dc: isize,
        out: &mut [(isize, isize); 8],
    ) -> usize {
        let mut k = 0;
        let mut push = |d: (isize, isize)| {
            out[k] = d;
            k += 1;
        };
        if dr != 0 && dc != 0 {
            let vertical = self.free(r + dr, c);
            let horizontal = self.free(r, c + dc);
            if vertical {
                push((dr, 0));
            }
            if horizontal {
                push((0, dc));
            }
            if vertical && horizontal {
                push((dr, dc));
            }
        } else if dc != 0 {
            let ahead = self.free(r, c + dc);
            let up = self.free(r - 1, c);
            let down = self.free(r + 1, c);
            if ahead {
                push((0, dc));
                if up {
                    push((-1, dc));
                }
                if down {
                    push((1, dc));
                }
            }
            if up {
                push((-1, 0));
            }
            if down {
                push((1, 0));
            }
        } else {
            let ahead = self.free(r + dr, c);
            let left = self.free(r, c - 1);
            let right = self.free(r, c + 1);
            if ahead {
                push((dr, 0));
                if left {
                    push((dr, -1));
                }
                if right {
                    push((dr, 1));
                }
            }
            if left {
                push((0, -1));
            }
            if right {
                push((0, 1));
            }
        }
        k
    }

    /// Scans from (r, c), entered moving (dr, dc), to the next jump point, if any.
    fn jump(&self, mut r: isize, mut c: isize, dr: isize, dc: isize) -> Option<(isize, isize)> {
        if dr == 0 || dc == 0 {
            return self.jump_straight(r, c, dr, dc);
        }
        loop {
            if !self.free(r, c) {
                return None;
            }
            if (r, c) == self.target
                || self.jump_straight(r, c + dc, 0, dc).is_some()
                || self.jump_straight(r + dr, c, dr, 0).is_some()
            {
                return Some((r, c));
            }
            // No corner cutting: the diagonal continues only between two free cells.
            if !(self.free(r + dr, c) && self.free(r, c + dc)) {
                return None;
            }
            r += dr;
            c += dc;
        }
    }

    fn jump_straight(
        &self,
        mut r: isize,
        mut c: isize,
        dr: isize,
        dc: isize,
    ) -> Option<(isize, isize)> {
        loop {
            if !self.free(r, c) {
                return None;
            }
            if (r, c) == self.target {
                return Some((r, c));
            }
            // A forced neighbour: a side cell that the cell behind could not reach
            // diagonally, because the cell beside it (behind us) is blocked.
            let forced = if dc != 0 {
                (self.free(r - 1, c) && !self.free(r - 1, c - dc))
                    || (self.free(r + 1, c) && !self.free(r + 1, c - dc))
            } else {
                (self.free(r, c - 1) && !self.free(r - dr, c - 1))
                    || (self.free(r, c + 1) && !self.free(r - dr, c + 1))
            };
            if forced {
                return Some((r, c));
            }
            r += dr;
            c += dc;
        }
    }
}

/// Expands a jump-point path into every cell between consecutive jump points (each pair is
/// on one straight or diagonal line).
fn fill_in(grid: &Grid, jumps: &[CellIndex]) -> Vec<CellIndex> {
    let mut path = Vec::with_capacity(jumps.len());
    let Some(&first) = jumps.first() else {
        return path;
    };
    path.push(first);
    for w in jumps.windows(2) {
        let (a, b) = (grid.pos(w[0]), grid.pos(w[1]));
        let dr = (b.row as isize - a.row as isize).signum();
        let dc = (b.col as isize - a.col as isize).signum();
        let (mut r, mut c) = (a.row as isize, a.col as isize);
        while (r, c) != (b.row as isize, b.col as isize) {
            r += dr;
            c += dc;
            path.push(r as usize * grid.cols() + c as usize);
        }
    }
    path
}

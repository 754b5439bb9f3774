//! The initial pheromone (Eq. 11): C(0) on every allowed edge, or with
//! `nonuniform_pheromone` `d_ST / (d_Sj + d_jT) · C(0)` on an edge into cell j, highest along
//! the straight line from S to T.

use super::{C0, CellEdges};
use crate::colony::lazy_cells::{Computed, LazyCells};
use crate::grid::{CellIndex, Grid, Neighbourhood, Pos, euclidean};

/// The initial τ on an edge into free cell `j` (Eq. 11): `d_ST / (d_Sj + d_jT) · C(0)`.
pub fn nonuniform_initial(start: Pos, target: Pos, j: Pos) -> f64 {
    initial_with(euclidean(start, target), start, target, j)
}

/// [`nonuniform_initial`] with `d_st` = d(S, T) already known.
#[inline]
fn initial_with(d_st: f64, start: Pos, target: Pos, j: Pos) -> f64 {
    let denom = euclidean(start, j) + euclidean(j, target);
    if denom == 0.0 { C0 } else { d_st / denom * C0 }
}

/// What the initial τ of an edge is computed from: it depends only on the cell the edge
/// enters.
#[derive(Clone, Debug)]
pub(super) struct InitialTau {
    pub(super) nonuniform: bool,
    start: Pos,
    target: Pos,
    d_st: f64,
    cols: usize,
    /// Index offset of each direction's neighbour ([`Neighbourhood::offsets`]).
    pub(super) offsets: [isize; 8],
    /// With `nonuniform`, per cell, the initial τ of the edges entering it once computed:
    /// a cell not yet stored may be read many times, each value is read by eight cells,
    /// and the values, which depend only on the map, S and T, serve every run after a
    /// reset (a batch restarts its colony for each).
    entering: LazyCells<1>,
}

impl InitialTau {
    pub(super) fn new(
        nb: &Neighbourhood,
        grid: &Grid,
        (start, target): (Pos, Pos),
        nonuniform: bool,
    ) -> Self {
        let cached = if nonuniform { grid.len() } else { 0 };
        InitialTau {
            nonuniform,
            start,
            target,
            d_st: euclidean(start, target),
            cols: grid.cols(),
            offsets: nb.offsets(),
            entering: LazyCells::new(cached),
        }
    }

    /// The initial τ of an edge into free cell `j` with `nonuniform` (Eq. 11).
    fn entering(&self, j: CellIndex) -> f64 {
        let pj = Pos::of_index(j, self.cols);
        initial_with(self.d_st, self.start, self.target, pj)
    }

    /// The neighbour of `cell` in direction `d` ([`Neighbourhood::neighbour`]).
    #[inline(always)]
    fn neighbour(&self, cell: CellIndex, d: usize) -> CellIndex {
        Neighbourhood::shifted(cell, self.offsets[d])
    }

    /// The initial τ of an edge into free cell `j` with `nonuniform`, computed once.
    #[inline(always)]
    fn into(&self, j: CellIndex) -> f64 {
        self.entering.get(j, 0, |j| [self.entering(j)])
    }

    /// The initial τ of the edges out of `cell`, whose allowed moves are `mask`.
    #[inline]
    pub(super) fn edges(&self, cell: CellIndex, mask: u8) -> CellEdges {
        if !self.nonuniform {
            return on_allowed(mask, C0);
        }
        let j = |d: usize| self.neighbour(cell, d);
        // The values not yet computed are computed first, out of line, so that the values
        // are then read with no call in between: across a call every vector register is
        // saved to memory, and catching up would load the edges back in pairs from single
        // stores, which the processor cannot forward.
        let mut missing = false;
        for d in 0..8 {
            missing |= mask & (1 << d) != 0 && self.entering.known(j(d), 0).is_none();
        }
        if missing {
            self.compute_entering(cell, mask);
        }
        let entering = self.computed();
        std::array::from_fn(|d| {
            if mask & (1 << d) != 0 {
                entering.get(j(d), 0)
            } else {
                0.0
            }
        })
    }

    /// Computes the initial τ entering every cell not yet computed.
    pub(super) fn compute_every(&self) {
        if self.nonuniform {
            self.entering.compute_every(|j| [self.entering(j)]);
        }
    }

    /// The initial τ entering each cell, once computed (after
    /// [`InitialTau::compute_every`] or [`InitialTau::compute_entering`]), index 0 of the
    /// cell.
    #[inline(always)]
    pub(super) fn computed(&self) -> Computed<'_, 1> {
        self.entering.computed()
    }

    #[cold]
    #[inline(never)]
    fn compute_entering(&self, cell: CellIndex, mask: u8) {
        for d in (0..8).filter(|d| mask & (1 << d) != 0) {
            self.into(self.neighbour(cell, d));
        }
    }
}

/// `v` on the edges of `mask`, 0 on the others.
#[inline]
pub(super) fn on_allowed(mask: u8, v: f64) -> CellEdges {
    let mut edges = [0.0; 8];
    for (d, e) in edges.iter_mut().enumerate() {
        if mask & (1 << d) != 0 {
            *e = v;
        }
    }
    edges
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::pheromone::Pheromone;
    use crate::grid::Diagonal;

    #[test]
    fn eq11_initial_at_hand_computed_cells() {
        let (s, t) = (Pos::new(0, 0), Pos::new(19, 19));
        // On the S–T diagonal the sum of distances is d_ST: τ = C(0) = 1.
        assert!((nonuniform_initial(s, t, Pos::new(7, 7)) - 1.0).abs() < 1e-12);
        // Corner (0,19): d_Sj = 19, d_jT = 19, d_ST = 19√2 → τ = √2/2.
        assert!((nonuniform_initial(s, t, Pos::new(0, 19)) - 0.5f64.sqrt()).abs() < 1e-12);
        // (0,1): 26.870058 / (1 + 26.172505) = 0.988869.
        assert!((nonuniform_initial(s, t, Pos::new(0, 1)) - 0.988_869).abs() < 1e-6);
    }

    /// Every allowed edge starts at Eq. 11 for the cell it enters, computed here by hand,
    /// whether the map is stored at set-up or filled as read, and again after a reset (when
    /// the values computed in the first run are reused).
    #[test]
    fn eq11_on_every_edge_stored_or_read_and_after_a_reset() {
        let mut g = Grid::new(7, 9);
        for (r, c) in [(1, 1), (2, 5), (3, 3), (5, 7)] {
            g.set_blocked(Pos::new(r, c), true);
        }
        let nb = Neighbourhood::new(&g, Diagonal::NoCornerCut);
        let (s, t) = (Pos::new(0, 2), Pos::new(6, 8));
        let dist = |a: Pos, b: Pos| {
            let (dr, dc) = (a.row.abs_diff(b.row) as f64, a.col.abs_diff(b.col) as f64);
            dr.hypot(dc)
        };
        let by_hand = |j: Pos| dist(s, t) / (dist(s, j) + dist(j, t));
        for stored in [true, false] {
            let mut p = Pheromone::build(&g, &nb, (s, t), true, 1.0, stored);
            for round in 0..3 {
                if round == 2 {
                    p.store_initial();
                }
                let mut checked = 0;
                for cell in 0..g.len() {
                    for (d, j) in nb.moves(cell) {
                        let (got, want) = (p.tau(cell, d), by_hand(g.pos(j)));
                        assert!(
                            (got - want).abs() <= 1e-12 * want,
                            "stored {stored} round {round}: edge {cell}·{d}: {got}, by hand {want}"
                        );
                        checked += 1;
                    }
                }
                assert!(checked > 200, "{checked}");
                p.reset();
            }
        }
    }
}

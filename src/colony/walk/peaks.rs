//! The look-ahead of a guided walk: a potential that every guided direction raises
//! ([`Ahead`]), so that a guided step from the ant's peak needs no look at the visited marks,
//! and the table of the guided moves out of every cell for an ant at its peak
//! ([`PeakMoves`]).

use super::Guidance;
use crate::grid::{CellIndex, Dir, Neighbourhood, Pos};

/// The guided moves out of every cell for an ant at its peak (see [`Ahead`]), where every
/// guided step is unvisited, so that its candidates depend only on the cell: their cells
/// and directions, read in one load. The other way, the chain from one cell to the next
/// runs through three loads that wait on one another (the cell's mask, then a neighbour's
/// offset, then its η'); on the 20×20 trap map, reading the entry instead cut a run by
/// 12 %. Built at set-up on maps that get their tables then (see `EAGER_CELLS`); empty on
/// larger ones, where the ants' time goes to memory instead, and when there is no potential.
#[derive(Clone, Debug, Default)]
pub struct PeakMoves(pub(super) Vec<PeakMove>);

/// One cell's entry in [`PeakMoves`]: its `n` allowed guided moves, in direction order
/// (`n` = 0 when there are none, or more than three, which no potential allows).
#[derive(Clone, Copy, Debug, Default)]
#[repr(align(16))]
pub(super) struct PeakMove {
    pub(super) cells: [u32; 3],
    pub(super) dirs: [u8; 3],
    pub(super) n: u8,
}

impl PeakMove {
    /// Move `k`: its direction and the cell it enters.
    #[inline(always)]
    pub(super) fn step(&self, k: usize) -> (usize, CellIndex) {
        (usize::from(self.dirs[k] & 7), self.cells[k] as CellIndex)
    }
}

impl PeakMoves {
    /// The table for the guided directions of `ahead` on `nb`, or an empty one.
    pub fn new(nb: &Neighbourhood, guidance: Option<Guidance>, ahead: Option<Ahead>) -> Self {
        let (Some(Guidance::Fixed(guided)), Some(_)) = (guidance, ahead) else {
            return PeakMoves::default();
        };
        let cells = nb.masks().len();
        if u32::try_from(cells).is_err() {
            return PeakMoves::default();
        }
        PeakMoves(
            (0..cells)
                .map(|cell| {
                    let mut entry = PeakMove::default();
                    let dirs = nb.mask(cell) & guided;
                    if dirs.count_ones() <= 3 {
                        for d in (0..8).filter(|d| dirs & (1 << d) != 0) {
                            let k = usize::from(entry.n);
                            entry.cells[k] = nb.neighbour(cell, d) as u32;
                            entry.dirs[k] = d as u8;
                            entry.n += 1;
                        }
                    }
                    entry
                })
                .collect(),
        )
    }
}

/// A potential φ = a·x + b·y (paper coordinates, y up) that every guided direction raises,
/// when the guided directions are fixed and such a one exists (with direction guidance
/// from S under rule `both` and S, T in no common row or column: the three directions
/// towards T). Then a guided step from a cell at the ant's peak φ leads higher than every
/// cell the ant has visited, so it needs no look at the visited marks; since guided
/// steps are most of the steps, that is most moves.
#[derive(Clone, Copy, Debug)]
pub struct Ahead {
    a: i64,
    b: i64,
    cols: usize,
    /// The rise of φ in each direction.
    pub(super) rise: [i64; 8],
}

impl Ahead {
    /// The potential of `guidance` on a map with `cols` columns, if it admits one.
    pub fn of(guidance: Option<Guidance>, cols: usize) -> Option<Ahead> {
        let Some(Guidance::Fixed(mask)) = guidance else {
            return None;
        };
        let rise = |a: i64, b: i64| {
            Dir::ALL.map(|d| {
                let (dx, dy) = d.paper_delta();
                a * i64::from(dx) + b * i64::from(dy)
            })
        };
        [
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
        ]
        .into_iter()
        .find(|&(a, b)| {
            let r = rise(a, b);
            mask != 0 && (0..8).all(|d| mask & (1 << d) == 0 || r[d] > 0)
        })
        .map(|(a, b)| Ahead {
            a,
            b,
            cols,
            rise: rise(a, b),
        })
    }

    /// φ of `cell`.
    pub(super) fn at(self, cell: CellIndex) -> i64 {
        let p = Pos::of_index(cell, self.cols);
        self.a * p.col as i64 - self.b * p.row as i64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::params::GuidanceRule;
    use crate::colony::walk::guided_mask;

    #[test]
    fn a_potential_rises_along_every_guided_direction_when_they_admit_one() {
        for rule in [GuidanceRule::Both, GuidanceRule::Either] {
            for (sx, sy) in [(1, 1), (1, -1), (-1, 1), (-1, -1), (1, 0), (0, -1), (0, 0)] {
                let mask = guided_mask(sx, sy, rule);
                let ahead = Ahead::of(Some(Guidance::Fixed(mask)), 7);
                // Whether any potential with small integer weights rises along every
                // guided direction (a wider search than `Ahead::of`'s).
                let rises = |a: i32, b: i32| {
                    Dir::ALL.into_iter().all(|d| {
                        let (dx, dy) = d.paper_delta();
                        mask & (1 << d.index()) == 0 || a * dx + b * dy > 0
                    })
                };
                let exists = mask != 0 && (-4..=4).any(|a| (-4..=4).any(|b| rises(a, b)));
                assert_eq!(ahead.is_some(), exists, "{rule:?} {sx} {sy}");
                // Rule `both` towards a T in no common row or column with S: the three
                // directions towards T, the case MsAACO runs in.
                if rule == GuidanceRule::Both && sx != 0 && sy != 0 {
                    assert!(ahead.is_some(), "{sx} {sy}");
                }
                let Some(a) = ahead else { continue };
                for d in Dir::ALL {
                    let i = d.index();
                    if mask & (1 << i) != 0 {
                        assert!(a.rise[i] > 0, "{rule:?} {sx} {sy} {d:?}");
                    }
                    // The rise is φ's change on the step, wherever it is taken.
                    let from: CellIndex = 3 * 7 + 3;
                    let to = from.wrapping_add_signed(d.delta().0 * 7 + d.delta().1);
                    assert_eq!(a.at(to) - a.at(from), a.rise[i], "{d:?}");
                }
            }
        }
        assert!(Ahead::of(None, 7).is_none());
        assert!(Ahead::of(Some(Guidance::FromCurrent(GuidanceRule::Both)), 7).is_none());
        assert!(Ahead::of(Some(Guidance::Fixed(0)), 7).is_none());
    }

    /// Each cell's entry lists its allowed guided moves, in direction order, with their
    /// cells; the table is there only when the guidance admits a potential.

    #[test]
    fn the_peak_table_lists_every_cells_allowed_guided_moves() {
        use crate::grid::{Diagonal, Grid};
        let mut grid = Grid::new(6, 7);
        for (r, c) in [(1, 1), (1, 2), (3, 4), (4, 4), (2, 6), (5, 0)] {
            grid.set_blocked(Pos::new(r, c), true);
        }
        let mut tables = 0;
        for diagonal in [Diagonal::NoCornerCut, Diagonal::Always, Diagonal::Never] {
            let nb = Neighbourhood::new(&grid, diagonal);
            for rule in [GuidanceRule::Both, GuidanceRule::Either] {
                for (sx, sy) in [(1, -1), (-1, 1), (1, 1), (0, -1)] {
                    let guidance = Some(Guidance::Fixed(guided_mask(sx, sy, rule)));
                    let ahead = Ahead::of(guidance, grid.cols());
                    let table = PeakMoves::new(&nb, guidance, ahead);
                    assert_eq!(table.0.is_empty(), ahead.is_none(), "{rule:?} {sx} {sy}");
                    if ahead.is_none() {
                        continue;
                    }
                    tables += 1;
                    for cell in 0..grid.len() {
                        let guided = nb.mask(cell) & guided_mask(sx, sy, rule);
                        let want: Vec<(u8, CellIndex)> = (0..8u8)
                            .filter(|d| guided & (1 << d) != 0)
                            .map(|d| (d, nb.neighbour(cell, usize::from(d))))
                            .collect();
                        let p = table.0[cell];
                        let got: Vec<(u8, CellIndex)> = (0..usize::from(p.n))
                            .map(|k| (p.dirs[k], p.cells[k] as CellIndex))
                            .collect();
                        assert_eq!(got, want, "{diagonal:?} {rule:?} {sx} {sy} cell {cell}");
                    }
                }
            }
        }
        assert!(tables >= 6, "{tables}");
        assert!(
            PeakMoves::new(&Neighbourhood::new(&grid, Diagonal::Always), None, None)
                .0
                .is_empty()
        );
    }
}

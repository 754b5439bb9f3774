//! Precomputed per-cell move masks, so hot loops test one bit instead of re-deriving the
//! diagonal rule from the four surrounding cells at every step.

use super::{CellIndex, Diagonal, Dir, Grid};

/// For every cell, the bit set of directions an agent may move in under one `diagonal` rule,
/// and the index offset of each direction.
#[derive(Clone, Debug)]
pub struct Neighbourhood {
    rule: Diagonal,
    masks: Vec<u8>,
    offsets: [isize; 8],
}

impl Neighbourhood {
    pub fn new(grid: &Grid, rule: Diagonal) -> Self {
        let cols = grid.cols() as isize;
        let offsets = Dir::ALL.map(|d| {
            let (dr, dc) = d.delta();
            dr * cols + dc
        });
        let masks = (0..grid.len())
            .map(|i| {
                let p = grid.pos(i);
                if !grid.is_free(p) {
                    return 0;
                }
                Dir::ALL
                    .into_iter()
                    .filter(|&d| grid.can_step(p, d, rule))
                    .fold(0u8, |m, d| m | (1 << d.index()))
            })
            .collect();
        Neighbourhood {
            rule,
            masks,
            offsets,
        }
    }

    pub fn rule(&self) -> Diagonal {
        self.rule
    }

    /// Bit `d` is set when the move from `cell` in direction `d` is allowed.
    #[inline]
    pub fn mask(&self, cell: CellIndex) -> u8 {
        self.masks[cell]
    }

    /// The neighbour of `cell` in direction `d`; only meaningful when the move is allowed.
    #[inline]
    pub fn neighbour(&self, cell: CellIndex, d: usize) -> CellIndex {
        (cell as isize + self.offsets[d]) as CellIndex
    }

    /// The allowed moves out of `cell`, as (direction index, neighbour).
    pub fn moves(&self, cell: CellIndex) -> impl Iterator<Item = (usize, CellIndex)> + '_ {
        let m = self.masks[cell];
        (0..8)
            .filter(move |d| m & (1 << d) != 0)
            .map(move |d| (d, self.neighbour(cell, d)))
    }

    /// Number of allowed moves out of `cell`.
    pub fn degree(&self, cell: CellIndex) -> u32 {
        self.masks[cell].count_ones()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Pos;

    #[test]
    fn masks_agree_with_can_step() {
        let mut g = Grid::new(4, 5);
        for p in [Pos::new(1, 1), Pos::new(2, 3), Pos::new(0, 4)] {
            g.set_blocked(p, true);
        }
        for rule in Diagonal::ALL {
            let n = Neighbourhood::new(&g, rule);
            for i in 0..g.len() {
                let p = g.pos(i);
                for d in Dir::ALL {
                    let expect = g.is_free(p) && g.can_step(p, d, rule);
                    assert_eq!(
                        n.mask(i) & (1 << d.index()) != 0,
                        expect,
                        "{p} {d:?} {rule}"
                    );
                    if expect {
                        assert_eq!(g.pos(n.neighbour(i, d.index())), g.step(p, d).unwrap());
                    }
                }
            }
        }
    }

    #[test]
    fn corner_cell_of_open_map_has_three_moves() {
        let g = Grid::new(3, 3);
        let n = Neighbourhood::new(&g, Diagonal::NoCornerCut);
        assert_eq!(n.degree(0), 3);
        assert_eq!(n.degree(4), 8);
        assert_eq!(Neighbourhood::new(&g, Diagonal::Never).degree(4), 4);
    }
}

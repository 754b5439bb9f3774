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
        // One pass over the obstacle flags with bit operations rather than
        // `Grid::can_step` per direction: a 512×512 colony spent a quarter of its set-up
        // here. The test below checks the two agree.
        let (rows, cols) = (grid.rows() as isize, grid.cols() as isize);
        let blocked = grid.blocked();
        let free = |r: isize, c: isize| {
            (0..rows).contains(&r) && (0..cols).contains(&c) && !blocked[(r * cols + c) as usize]
        };
        let masks = (0..grid.len())
            .map(|i| {
                if blocked[i] {
                    return 0;
                }
                let (r, c) = (i as isize / cols, i as isize % cols);
                // Bit d: the neighbour in direction d is inside the map and free.
                let interior = r > 0 && c > 0 && r + 1 < rows && c + 1 < cols;
                let open = (0..8).fold(0u8, |m, d| {
                    let is_free = if interior {
                        !blocked[(i as isize + offsets[d]) as usize]
                    } else {
                        let (dr, dc) = Dir::from_index(d).delta();
                        free(r + dr, c + dc)
                    };
                    m | (u8::from(is_free) << d)
                });
                let orthogonal = open & 0b0101_0101;
                // For each diagonal 2k + 1, its two orthogonal neighbours 2k and 2k + 2
                // (mod 8) moved onto its bit.
                let (before, after) = (orthogonal << 1, orthogonal.rotate_right(1));
                let diagonal_ok = match rule {
                    Diagonal::NoCornerCut => before & after,
                    Diagonal::OneFree => before | after,
                    Diagonal::Always => 0b1010_1010,
                    Diagonal::Never => 0,
                };
                orthogonal | (open & diagonal_ok & 0b1010_1010)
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

    /// Every cell's mask, by cell index.
    pub fn masks(&self) -> &[u8] {
        &self.masks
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

    /// Every cell and direction of `g` under every rule against `Grid::can_step`.
    fn agree_with_can_step(g: &Grid) {
        for rule in Diagonal::ALL {
            let n = Neighbourhood::new(g, rule);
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
    fn masks_agree_with_can_step() {
        let mut g = Grid::new(4, 5);
        for p in [Pos::new(1, 1), Pos::new(2, 3), Pos::new(0, 4)] {
            g.set_blocked(p, true);
        }
        agree_with_can_step(&g);
        // A third of the cells blocked at random: every pattern of obstacles around
        // interior and border cells.
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        let mut dense = Grid::new(13, 17);
        for i in 0..dense.len() {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let p = dense.pos(i);
            dense.set_blocked(p, x % 3 == 0);
        }
        agree_with_can_step(&dense);
        agree_with_can_step(&Grid::new(1, 1));
        agree_with_can_step(&Grid::new(1, 6));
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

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
        let (rows, cols) = (grid.rows(), grid.cols());
        let offsets = Dir::ALL.map(|d| {
            let (dr, dc) = d.delta();
            dr * cols as isize + dc
        });
        // Row by row, from the free flags of the row and the two beside it, each padded
        // with a blocked cell at both ends so that every cell reads its eight neighbours
        // the same way: a loop without branches over the columns, which the compiler turns
        // into vector instructions (a 512×512 map cost 30M instructions cell by cell, a
        // quarter of a colony's set-up). The test below checks it against
        // `Grid::can_step`.
        let blocked = grid.blocked();
        let fill = |row: &mut Vec<u8>, r: usize| {
            row.clear();
            row.push(0);
            match blocked.get(r * cols..(r + 1) * cols) {
                Some(cells) if r < rows => row.extend(cells.iter().map(|&b| u8::from(!b))),
                _ => row.resize(cols + 1, 0),
            }
            row.push(0);
        };
        let (mut above, mut here, mut below) = (vec![0; cols + 2], Vec::new(), Vec::new());
        fill(&mut here, 0);
        let mut masks = vec![0; grid.len()];
        for (r, out) in masks.chunks_exact_mut(cols.max(1)).enumerate() {
            fill(&mut below, r + 1);
            row_masks([&above, &here, &below], rule, out);
            std::mem::swap(&mut above, &mut here);
            std::mem::swap(&mut here, &mut below);
        }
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

    /// The index offset of each direction: the neighbour of `cell` in direction `d` is
    /// `cell + offsets[d]` (see [`Neighbourhood::neighbour`]).
    pub fn offsets(&self) -> [isize; 8] {
        self.offsets
    }

    /// The neighbour of `cell` in direction `d`; only meaningful when the move is allowed.
    #[inline]
    pub fn neighbour(&self, cell: CellIndex, d: usize) -> CellIndex {
        Neighbourhood::shifted(cell, self.offsets[d])
    }

    /// `cell` moved by one of [`Neighbourhood::offsets`], for a table that keeps a copy of
    /// them.
    #[inline(always)]
    pub fn shifted(cell: CellIndex, offset: isize) -> CellIndex {
        (cell as isize + offset) as CellIndex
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

/// The masks of one row's cells from the free flags (1 free, 0 blocked) of the row above,
/// the row itself and the row below, each with one blocked cell before and after.
fn row_masks([above, here, below]: [&[u8]; 3], rule: Diagonal, out: &mut [u8]) {
    let n = out.len();
    // For each diagonal 2k + 1 the rule's test on its two orthogonal neighbours 2k and
    // 2k + 2 (mod 8): both free, either, or none needed.
    let (both, either, always) = match rule {
        Diagonal::NoCornerCut => (0xFF, 0, 0),
        Diagonal::OneFree => (0, 0xFF, 0),
        Diagonal::Always => (0, 0, 0xFF),
        Diagonal::Never => (0, 0, 0),
    };
    // The neighbour in direction d of the cell in column c, for every c (Dir order).
    let dirs: [&[u8]; 8] = [
        &here[2..n + 2],
        &above[2..n + 2],
        &above[1..n + 1],
        &above[..n],
        &here[..n],
        &below[..n],
        &below[1..n + 1],
        &below[2..n + 2],
    ];
    let centre = &here[1..n + 1];
    for c in 0..n {
        // Bit d: the neighbour in direction d is inside the map and free.
        let mut open = 0u8;
        for (d, free) in dirs.iter().enumerate() {
            open |= free[c] << d;
        }
        let orthogonal = open & 0b0101_0101;
        // Each diagonal's two orthogonal neighbours moved onto its bit.
        let (before, after) = (orthogonal << 1, orthogonal.rotate_right(1));
        let diagonal_ok = (before & after & both) | ((before | after) & either) | always;
        let mask = orthogonal | (open & diagonal_ok & 0b1010_1010);
        // A blocked cell has no moves.
        out[c] = mask & centre[c].wrapping_neg();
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
            dense.set_blocked(p, x.is_multiple_of(3));
        }
        agree_with_can_step(&dense);
        agree_with_can_step(&Grid::new(1, 1));
        agree_with_can_step(&Grid::new(1, 6));
        // Every width and height from 1 to 5 and a wide map (a row longer than any vector
        // step), obstacles from none to most cells.
        let shapes = (1..=5).flat_map(|r| (1..=5).map(move |c| (r, c)));
        for (k, (rows, cols)) in shapes.chain([(3, 70), (70, 2)]).enumerate() {
            let mut g = Grid::new(rows, cols);
            for i in 0..g.len() {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let p = g.pos(i);
                g.set_blocked(p, x % 4 < (k % 4) as u64);
            }
            agree_with_can_step(&g);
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

//! Per-cell values computed when first read, so that a colony's set-up on a large map costs
//! what its ants touch rather than the map's size (on a 512×512 map they see a few thousand
//! of its 262,144 cells). The values are those an eager table would hold: the same function
//! computes them, only later.

use crate::grid::CellIndex;
use bytemuck::allocation::zeroed_slice_box;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// Maps with at most this many cells (128×128) get their per-cell tables at set-up, where
/// they cost well under a millisecond and the ants read plain arrays; larger ones fill them
/// on first read.
pub const EAGER_CELLS: usize = 1 << 14;

/// `N` values per cell, each held as the bits of an f64, and whether the cell has been
/// computed. Threads walking ants at once may compute a cell twice; they store the same
/// bits. The tables are allocated zeroed (no pass over the memory).
#[derive(Debug)]
pub struct LazyCells<const N: usize> {
    table: Box<[AtomicU64]>,
    known: Box<[AtomicBool]>,
}

impl<const N: usize> LazyCells<N> {
    pub fn new(cells: usize) -> Self {
        LazyCells {
            table: zeroed_slice_box(N * cells),
            known: zeroed_slice_box(cells),
        }
    }

    /// Value `k` of cell `j`, computing the cell's values with `compute` on first read. An
    /// entry whose bits are 0 counts as not computed (one load, no flag): a value whose
    /// bits are 0 is computed again when read, to the same bits.
    #[inline(always)]
    pub fn get(&self, j: CellIndex, k: usize, compute: impl FnOnce(CellIndex) -> [f64; N]) -> f64 {
        let bits = self.table[N * j + k].load(Ordering::Relaxed);
        if bits != 0 {
            f64::from_bits(bits)
        } else {
            self.fill(j, compute)[k]
        }
    }

    /// The `N` values of cell `j`, computing them with `compute` on first read.
    #[inline]
    pub fn cell(&self, j: CellIndex, compute: impl FnOnce(CellIndex) -> [f64; N]) -> [f64; N] {
        // Acquire: the values stored before the flag (with Release) are seen.
        if self.known[j].load(Ordering::Acquire) {
            let mut values = [0.0; N];
            for (v, entry) in values.iter_mut().zip(&self.table[N * j..N * j + N]) {
                *v = f64::from_bits(entry.load(Ordering::Relaxed));
            }
            values
        } else {
            self.fill(j, compute)
        }
    }

    #[cold]
    #[inline(never)]
    fn fill(&self, j: CellIndex, compute: impl FnOnce(CellIndex) -> [f64; N]) -> [f64; N] {
        let values = compute(j);
        for (entry, v) in self.table[N * j..N * j + N].iter().zip(values) {
            entry.store(v.to_bits(), Ordering::Relaxed);
        }
        self.known[j].store(true, Ordering::Release);
        values
    }
}

impl<const N: usize> Clone for LazyCells<N> {
    fn clone(&self) -> Self {
        let copy = LazyCells::new(self.known.len());
        for (to, from) in copy.table.iter().zip(&self.table) {
            to.store(from.load(Ordering::Relaxed), Ordering::Relaxed);
        }
        for (to, from) in copy.known.iter().zip(&self.known) {
            to.store(from.load(Ordering::Relaxed), Ordering::Relaxed);
        }
        copy
    }
}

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

/// `N` values per cell, each held as the bits of an f64, 0 until computed (a value whose
/// bits are 0 is computed again when read, to the same bits). Threads walking ants at once
/// may compute a cell twice; they store the same bits, so relaxed atomics suffice. The
/// table is allocated zeroed: no pass over the memory.
#[derive(Debug)]
pub struct LazyCells<const N: usize> {
    table: Box<[AtomicU64]>,
}

impl<const N: usize> LazyCells<N> {
    pub fn new(cells: usize) -> Self {
        LazyCells {
            table: zeroed_slice_box(N * cells),
        }
    }

    /// Cells in the table.
    pub fn len(&self) -> usize {
        self.table.len() / N
    }

    /// Value `k` of cell `j`, computing the cell's values with `compute` on first read.
    #[inline(always)]
    pub fn get(&self, j: CellIndex, k: usize, compute: impl FnOnce(CellIndex) -> [f64; N]) -> f64 {
        let bits = self.table[N * j + k].load(Ordering::Relaxed);
        if bits != 0 {
            f64::from_bits(bits)
        } else {
            self.fill(j, compute)[k]
        }
    }

    /// Value `k` of cell `j`, if computed.
    #[inline(always)]
    pub fn known(&self, j: CellIndex, k: usize) -> Option<f64> {
        let bits = self.table[N * j + k].load(Ordering::Relaxed);
        (bits != 0).then(|| f64::from_bits(bits))
    }

    /// Computes the values of every cell not yet computed, so that
    /// [`LazyCells::computed`] may read any of them.
    pub fn compute_every(&self, compute: impl Fn(CellIndex) -> [f64; N]) {
        for j in 0..self.len() {
            if self.table[N * j..N * j + N]
                .iter()
                .any(|e| e.load(Ordering::Relaxed) == 0)
            {
                self.fill(j, &compute);
            }
        }
    }

    /// The values as computed so far, read with no test (see [`Computed`]).
    #[inline(always)]
    pub fn computed(&self) -> Computed<'_, N> {
        Computed(&self.table)
    }

    #[cold]
    #[inline(never)]
    fn fill(&self, j: CellIndex, compute: impl FnOnce(CellIndex) -> [f64; N]) -> [f64; N] {
        let values = compute(j);
        for (entry, v) in self.table[N * j..N * j + N].iter().zip(values) {
            entry.store(v.to_bits(), Ordering::Relaxed);
        }
        values
    }
}

impl<const N: usize> Clone for LazyCells<N> {
    fn clone(&self) -> Self {
        LazyCells {
            table: self
                .table
                .iter()
                .map(|e| AtomicU64::new(e.load(Ordering::Relaxed)))
                .collect(),
        }
    }
}

/// The values of a [`LazyCells`], read with no test of whether each is computed: a value
/// not computed reads as 0 (a computed value whose bits are 0 is 0), so they are read after
/// [`LazyCells::compute_every`]. A copy of the table's address and length that a loop keeps
/// in registers.
#[derive(Clone, Copy, Debug)]
pub struct Computed<'a, const N: usize>(&'a [AtomicU64]);

impl<const N: usize> Computed<'_, N> {
    /// Value `k` of cell `j`.
    #[inline(always)]
    pub fn get(self, j: CellIndex, k: usize) -> f64 {
        f64::from_bits(self.0[N * j + k].load(Ordering::Relaxed))
    }
}

/// One mark per cell that threads may set at once (relaxed: a mark is only ever set, until
/// the owner clears it), allocated zeroed like [`LazyCells`]; or none at all.
#[derive(Debug, Default)]
pub struct CellMarks {
    marks: Box<[AtomicBool]>,
}

impl CellMarks {
    pub fn new(cells: usize) -> Self {
        CellMarks {
            marks: zeroed_slice_box(cells),
        }
    }

    /// Whether the marks are kept (false for [`CellMarks::default`]).
    pub fn is_kept(&self) -> bool {
        !self.marks.is_empty()
    }

    /// Marks `cell`. A mark already set is not written again, so that threads reading the
    /// same cells do not take the cache line from one another.
    #[inline(always)]
    pub fn mark(&self, cell: CellIndex) {
        if let Some(m) = self.marks.get(cell)
            && !m.load(Ordering::Relaxed)
        {
            m.store(true, Ordering::Relaxed);
        }
    }

    /// Whether `cell` was marked, clearing its mark (written only when set: most cells
    /// of the paths taken were not read, and a write dirties a line that is rarely in
    /// cache on a large map).
    pub fn take(&mut self, cell: CellIndex) -> bool {
        self.marks.get_mut(cell).is_some_and(|m| {
            let marked = *m.get_mut();
            if marked {
                *m.get_mut() = false;
            }
            marked
        })
    }
}

impl Clone for CellMarks {
    fn clone(&self) -> Self {
        CellMarks {
            marks: self
                .marks
                .iter()
                .map(|m| AtomicBool::new(m.load(Ordering::Relaxed)))
                .collect(),
        }
    }
}

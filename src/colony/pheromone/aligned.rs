//! A table of values per edge with each cell's eight edges in one cache line.

/// Values per edge, index `cell·8 + direction`, with each cell's eight edges in one cache
/// line: the values start at a multiple of 64 bytes. A `Vec` of f64 starts at a multiple of
/// 16, so that most cells' edges spanned two lines; on a 512×512 map, whose τ is rarely in
/// cache, a choice then often waited for both. The values live in a `vec!` of zeros,
/// allocated zeroed with no pass over the memory (an allocation aligned to 64 would be
/// written through), from its first element on a line boundary.
#[derive(Debug)]
pub(super) struct LineAligned {
    buf: Vec<f64>,
    first: usize,
    len: usize,
}

impl LineAligned {
    /// `len` zeros.
    pub(super) fn zeroed(len: usize) -> Self {
        // Room for the 0 to 7 values before the first boundary (an f64 is 8-byte aligned).
        let buf = vec![0.0; len + 7];
        let first = (buf.as_ptr() as usize).wrapping_neg() % 64 / 8;
        LineAligned { buf, first, len }
    }

    /// Every value set to 0, `len` of them.
    pub(super) fn zero(&mut self, len: usize) {
        if len == self.len {
            self.get_mut().fill(0.0);
        } else {
            *self = LineAligned::zeroed(len);
        }
    }

    pub(super) fn len(&self) -> usize {
        self.len
    }

    #[inline(always)]
    pub(super) fn get(&self) -> &[f64] {
        &self.buf[self.first..self.first + self.len]
    }

    #[inline(always)]
    pub(super) fn get_mut(&mut self) -> &mut [f64] {
        let (first, len) = (self.first, self.len);
        &mut self.buf[first..first + len]
    }
}

impl Clone for LineAligned {
    /// A copy, aligned in its own allocation.
    fn clone(&self) -> Self {
        let mut copy = LineAligned::zeroed(self.len);
        copy.get_mut().copy_from_slice(self.get());
        copy
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_cells_edges_lie_in_one_cache_line_also_in_a_copy() {
        for len in [0, 8, 8 * 401, 8 * 40_000] {
            let mut t = LineAligned::zeroed(len);
            assert_eq!(t.get().len(), len);
            assert!(t.get().iter().all(|&v| v == 0.0));
            for (i, v) in t.get_mut().iter_mut().enumerate() {
                *v = i as f64 + 0.5;
            }
            let copy = t.clone();
            for table in [&t, &copy] {
                assert_eq!(table.get().as_ptr() as usize % 64, 0, "{len} values");
                assert!(
                    table
                        .get()
                        .iter()
                        .enumerate()
                        .all(|(i, &v)| v == i as f64 + 0.5)
                );
            }
            t.zero(len);
            assert!(t.get().iter().all(|&v| v == 0.0));
        }
    }
}

//! Exact octile costs. A path length on the 8-connected grid is always `a + b·√2` with
//! integers `a` (orthogonal steps) and `b` (diagonal steps); keeping the pair instead of an
//! `f64` makes equal lengths compare equal (ties matter for fewest-turns) and gives the `Ord`
//! that the `pathfinding` crate needs, with no rounding anywhere.

use crate::grid::{Dir, Pos};
use pathfinding::num_traits::Zero;
use std::cmp::Ordering;
use std::ops::Add;

/// `orth + diag·√2`, compared exactly. `i32` is enough: no path has more steps than a map
/// has cells (at most 4096², see `grid::format::MAX_CELLS`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Cost {
    pub orth: i32,
    pub diag: i32,
}

impl Cost {
    pub const ZERO: Cost = Cost { orth: 0, diag: 0 };
    pub const ORTH: Cost = Cost { orth: 1, diag: 0 };
    pub const DIAG: Cost = Cost { orth: 0, diag: 1 };

    /// The cost of one step in direction index `d` (see [`Dir::from_index`]).
    #[inline]
    pub fn step(d: usize) -> Cost {
        if d & 1 == 1 { Cost::DIAG } else { Cost::ORTH }
    }

    /// The exact octile distance between two cells.
    #[inline]
    pub fn octile(a: Pos, b: Pos) -> Cost {
        let dr = a.row.abs_diff(b.row) as i32;
        let dc = a.col.abs_diff(b.col) as i32;
        let (lo, hi) = if dr < dc { (dr, dc) } else { (dc, dr) };
        Cost {
            orth: hi - lo,
            diag: lo,
        }
    }

    pub fn to_f64(self) -> f64 {
        f64::from(self.orth) + f64::from(self.diag) * std::f64::consts::SQRT_2
    }
}

impl From<Dir> for Cost {
    fn from(d: Dir) -> Cost {
        Cost::step(d.index())
    }
}

impl Add for Cost {
    type Output = Cost;
    #[inline]
    fn add(self, o: Cost) -> Cost {
        Cost {
            orth: self.orth + o.orth,
            diag: self.diag + o.diag,
        }
    }
}

impl Zero for Cost {
    fn zero() -> Cost {
        Cost::ZERO
    }
    fn is_zero(&self) -> bool {
        *self == Cost::ZERO
    }
}

impl Ord for Cost {
    /// The sign of `da + db·√2`: obvious when the signs agree, otherwise compare `da²` with
    /// `2·db²` (never equal for nonzero integers, as √2 is irrational).
    #[inline]
    fn cmp(&self, o: &Cost) -> Ordering {
        let da = i64::from(self.orth) - i64::from(o.orth);
        let db = i64::from(self.diag) - i64::from(o.diag);
        match (da.signum(), db.signum()) {
            (0, s) | (s, 0) => s.cmp(&0),
            (1, 1) => Ordering::Greater,
            (-1, -1) => Ordering::Less,
            (1, _) => (da * da).cmp(&(2 * db * db)),
            _ => (2 * db * db).cmp(&(da * da)),
        }
    }
}

impl PartialOrd for Cost {
    fn partial_cmp(&self, o: &Cost) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(orth: i32, diag: i32) -> Cost {
        Cost { orth, diag }
    }

    #[test]
    fn order_agrees_with_floats_and_ties_are_exact() {
        let all: Vec<Cost> = (0..12)
            .flat_map(|a| (0..12).map(move |b| c(a, b)))
            .collect();
        for x in &all {
            for y in &all {
                let by_float = x.to_f64().partial_cmp(&y.to_f64()).unwrap();
                if x == y {
                    assert_eq!(x.cmp(y), Ordering::Equal);
                } else {
                    assert_ne!(x.cmp(y), Ordering::Equal, "{x:?} {y:?}");
                    assert_eq!(x.cmp(y), by_float, "{x:?} {y:?}");
                }
            }
        }
        // 3 + 2√2 ≈ 5.828 < 6 < 1 + 4√2 ≈ 6.657
        assert!(c(3, 2) < c(6, 0) && c(6, 0) < c(1, 4));
    }

    #[test]
    fn octile_is_exact() {
        assert_eq!(Cost::octile(Pos::new(0, 0), Pos::new(3, 5)), c(2, 3));
        assert_eq!(Cost::octile(Pos::new(4, 1), Pos::new(4, 1)), Cost::ZERO);
    }
}

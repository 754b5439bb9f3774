//! The lower bound of a state: labels per cell of G computed by Knuth's generalisation of
//! Dijkstra's algorithm (see [`Space::lower_bound`]), and the guidance potentials they use.

use super::{Space, Steps};
use crate::grid::CellIndex;
use std::cmp::Ordering;

/// The lower bound's labels per cell (see `Space::lower_bound`): AT, FALLBACK, and for
/// each of up to two potentials k the prefixes whose maximum of φ_k exceeds φ_k here by at
/// least 1 (`up(k, 1)`) or at least 2 (`up(k, 2)`).
pub(super) const AT: usize = 0;
pub(super) const FALLBACK: usize = 1;
pub(super) const LABELS: usize = 6;

#[inline]
const fn up(k: usize, e: usize) -> usize {
    2 + 2 * k + (e - 1)
}

/// A label in the lower bound's queue: smallest `order` (value + octile distance to T)
/// first.
pub(super) struct Label {
    order: f64,
    v: Steps,
    kind: u8,
    cell: u32,
}

impl PartialEq for Label {
    fn eq(&self, o: &Label) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl Eq for Label {}

impl PartialOrd for Label {
    fn partial_cmp(&self, o: &Label) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Label {
    fn cmp(&self, o: &Label) -> Ordering {
        o.order
            .total_cmp(&self.order)
            .then_with(|| o.kind.cmp(&self.kind))
            .then_with(|| o.cell.cmp(&self.cell))
    }
}

/// Potentials for a fixed guided mask: linear functions φ = w·(x, y) of the paper
/// coordinates that no guided step decreases, so a walk that comes back to a lower φ took
/// a fallback step. The axes (sx, 0) and (0, sy) when they qualify (the `both` rule), else
/// the diagonal (sx, sy) (the `either` rule keeps it on its two extra steps); none with
/// guidance off or a reference that moves.
pub(super) fn potentials(mask: u8) -> Vec<(i32, i32)> {
    use crate::grid::Dir;
    let has = |d: Dir| mask & (1 << d.index()) != 0;
    let sign = |plus: Dir, minus: Dir| i32::from(has(plus)) - i32::from(has(minus));
    let (sx, sy) = (sign(Dir::E, Dir::W), sign(Dir::N, Dir::S));
    let monotone = |(wx, wy): (i32, i32)| {
        (wx, wy) != (0, 0)
            && Dir::ALL.into_iter().filter(|&d| has(d)).all(|d| {
                let (dx, dy) = d.paper_delta();
                wx * dx + wy * dy >= 0
            })
    };
    let axes: Vec<(i32, i32)> = [(sx, 0), (0, sy)]
        .into_iter()
        .filter(|&w| monotone(w))
        .collect();
    if axes.is_empty() && monotone((sx, sy)) {
        vec![(sx, sy)]
    } else {
        axes
    }
}

impl Space<'_> {
    /// φ_k(v) − φ_k(u) (see [`potentials`]).
    #[inline]
    fn rise(&self, k: usize, u: CellIndex, v: CellIndex) -> i64 {
        let (wx, wy) = self.potentials[k];
        let phi = |c: CellIndex| {
            i64::from(wx) * (c % self.cols) as i64 - i64::from(wy) * (c / self.cols) as i64
        };
        phi(v) - phi(u)
    }

    /// Lowers label `kind` of `u` to `v` (and queues it) when `v` is smaller.
    #[inline]
    fn relax(&mut self, kind: usize, u: CellIndex, v: Steps) {
        if !self.labelled.has(u) {
            self.labelled.set(u);
            self.labels[u] = [Steps::INF; LABELS];
        }
        if v.len() < self.labels[u][kind].len() {
            self.labels[u][kind] = v;
            self.lab_heap.push(Label {
                order: v.plus(self.to_target[u]).len(),
                v,
                kind: kind as u8,
                cell: u as u32,
            });
        }
    }

    #[inline]
    pub(super) fn label(&self, kind: usize, u: CellIndex) -> Steps {
        if self.labelled.has(u) {
            self.labels[u][kind]
        } else {
            Steps::INF
        }
    }

    /// The entry rule of FALLBACK(y) through the edge p → y (see `lower_bound`).
    fn enter_open(&mut self, c: CellIndex, y: CellIndex, p: CellIndex, d: usize) {
        if y == self.target || y == c {
            return;
        }
        let pending = self.free[y] & self.guided[y];
        if pending == 0 {
            return; // FALLBACK(y) = AT(y), set when AT(y) is final.
        }
        let guided_step = self.guided[p] & (1 << d) != 0;
        let mut v = self.label(if guided_step { AT } else { FALLBACK }, p);
        let mut bits = pending;
        while bits != 0 && v.is_finite() {
            let e = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let g = self.nb.neighbour(y, e);
            if g == p {
                continue;
            }
            if g == self.target {
                return; // T is never visited before the walk's end.
            }
            // g was visited before p: the walk went c → g → p.
            v = v.max(self.octile(c, g).plus(self.octile(g, p)));
            for k in 0..self.potentials.len() {
                // ... and if φ_k(g) > φ_k(p), the walk at p has been that much higher.
                let rise = self.rise(k, p, g);
                if rise >= 1 {
                    let mut at_least = self.label(up(k, 2), p);
                    if rise == 1 {
                        at_least = at_least.min_len(self.label(up(k, 1), p));
                    }
                    v = v.max(at_least);
                }
            }
        }
        if v.is_finite() {
            self.relax(FALLBACK, y, v.step(d));
        }
    }

    /// A lower bound on the length of every walk from `c` to T, or `None` when no walk
    /// reaches T. Labels per cell of G, each a lower bound on the length walked when a walk
    /// stands there: AT(u) always; FALLBACK(u) when all of U_u is visited (u's fallback is
    /// open); UP_k,e(u) when the walk has been at least e higher in potential φ_k (see
    /// [`potentials`]) than it is at u. From the walk's last step u → v:
    /// - AT(v) ≤ AT(u) + d(u,v) for a guided edge, FALLBACK(u) + d(u,v) for another;
    /// - FALLBACK(v) = AT(v) when U_v is empty; otherwise, entering v from u, every g of U_v
    ///   other than u was visited before u: the walk went c → g → u → v, at least
    ///   octile(c,g) + octile(g,u), and it stood at g, φ_k(g) − φ_k(u) higher than at u, so
    ///   the walk at u is at least UP_k,e(u) with e that rise (capped at 2);
    /// - UP_k,e(v) ≤ FALLBACK(u) + d(u,v) when the (unguided) step falls by e, and
    ///   UP_k,e'(u) + d(u,v) with e = e′ minus the step's rise, when that is still ≥ 1.
    ///
    /// Every bound holds along every real walk (by induction on its steps), and each rule's
    /// value is at least its inputs plus a step, so Knuth's generalisation of Dijkstra's
    /// algorithm computes the least values in one pass; ordered by value + the distance to T
    /// (consistent, as in A*), it stops at `cutoff` or, with no cutoff, once AT(T) is final.
    /// This is what makes a fallback cost what it costs: going back against the guidance
    /// needs a chain of fallbacks from a cell with no free guided neighbour (a corner, the end
    /// of a wall), where the plain distance in G would take the last step for free; and the
    /// potentials keep an earlier detour from paying for a later one.
    pub(super) fn lower_bound(&mut self, c: CellIndex, cutoff: f64) -> Option<Steps> {
        self.labelled.clear();
        self.lab_heap.clear();
        self.relax(AT, c, Steps::default());
        if self.free[c] & self.guided[c] == 0 {
            self.relax(FALLBACK, c, Steps::default());
        }
        let mut found = None;
        while let Some(Label {
            v,
            kind,
            cell,
            order,
        }) = self.lab_heap.pop()
        {
            if order > cutoff {
                break;
            }
            let (x, kind) = (cell as CellIndex, kind as usize);
            if v != self.labels[x][kind] {
                continue;
            }
            if x == self.target {
                if kind == AT {
                    if !cutoff.is_finite() {
                        return Some(v);
                    }
                    found = Some(v);
                }
                continue;
            }
            let edges = self.edges(x);
            let guided = self.guided[x];
            let dirs = match kind {
                AT => {
                    if x != c && self.free[x] & guided == 0 {
                        self.relax(FALLBACK, x, v);
                    }
                    edges & guided
                }
                FALLBACK => edges & !guided,
                _ => edges,
            };
            let mut bits = dirs;
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let y = self.nb.neighbour(x, d);
                let w = v.step(d);
                match kind {
                    AT => self.relax(AT, y, w),
                    FALLBACK => {
                        self.relax(AT, y, w);
                        for k in 0..self.potentials.len() {
                            let fall = -self.rise(k, x, y);
                            if fall >= 1 {
                                self.relax(up(k, fall.min(2) as usize), y, w);
                            }
                        }
                    }
                    _ => {
                        let (k, e) = ((kind - 2) / 2, (kind - 2) % 2 + 1);
                        let left = e as i64 - self.rise(k, x, y);
                        if left >= 1 {
                            self.relax(up(k, left.min(2) as usize), y, w);
                        }
                    }
                }
                self.enter_open(c, y, x, d);
            }
        }
        found
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::params::GuidanceRule;
    use crate::colony::walk::guided_mask;

    #[test]
    fn potentials_follow_the_rule() {
        // T to the lower right: both axes for `both`, the diagonal for `either`.
        let both = guided_mask(1, -1, GuidanceRule::Both);
        assert_eq!(potentials(both), vec![(1, 0), (0, -1)]);
        let either = guided_mask(1, -1, GuidanceRule::Either);
        assert_eq!(potentials(either), vec![(1, -1)]);
        // Straight east: only x; guidance off: none.
        assert_eq!(
            potentials(guided_mask(1, 0, GuidanceRule::Both)),
            vec![(1, 0)]
        );
        assert!(potentials(0xFF).is_empty());
    }
}

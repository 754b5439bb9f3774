//! The lazy update: an update recorded, and applied to a cell when the cell is next read.
//!
//! Every edge not deposited on goes through the same map per update u,
//! `v ↦ clamp((1 − ρ_u)·v, τ_min,u, τ_max,u)` (the clamp when the bounds are on, and only on
//! edges a move may take). The maps are recorded in order ([`Update`]); a cell's eight edges
//! are stored together with its stamp, the number of updates already applied to them, and
//! the missing maps are applied, in order, when the cell is read. A cell that is deposited
//! on, or that an ant read on the path it walked, is brought up to date at the update itself.
//!
//! **The invariant**: for every cell, the edges a read returns are those the eager update
//! ([`super::eager`]) would hold now, bit for bit. A cell's state ([`Pheromone::applied`])
//! says what its stored edges are as of: a stamp s (its edges as of update s − 1, so the
//! maps from update s − 1 on are missing), [`NEVER_STORED`] (the initial τ, as of no
//! update), or a reference trajectory ([`ON_FLOOR`], [`ON_UNIFORM`]). It is enforced in
//! three places: [`Pheromone::caught_up`] applies the missing maps, in order, with the same
//! operations as the eager update, to every read; [`Pheromone::update_lazily`] brings a
//! deposited cell up to date before it evaporates and receives, so that a stamp never
//! stands for a deposit; and a cell is only marked as on a trajectory when every allowed
//! edge equals that trajectory's value (an edge's value after update u decides its future,
//! so from then on it is the trajectory's value). Test and debug builds check it after
//! every update against the eager update made beside it ([`super::eager::EagerTwin`]).
//!
//! The two reference trajectories shorten the catching up: that of C(0) (every edge of the
//! uniform start) and that of the lower bound (where the bounds gather the edges nobody
//! reinforces).

use super::eager::{clamp_allowed, direction};
use super::initial::on_allowed;
use super::{C0, CellEdges, Pheromone};
use crate::colony::heuristic::pow;
use crate::grid::{CellIndex, Neighbourhood};

/// `Pheromone::applied` of a cell whose every allowed edge follows the floor (or the
/// uniform) trajectory: its edges are known without being stored.
pub(super) const ON_FLOOR: u32 = u32::MAX;
pub(super) const ON_UNIFORM: u32 = u32::MAX - 1;
/// `Pheromone::applied` of a cell whose edges were never stored (a large map's cells until
/// they are first brought up to date): they are the initial τ, as of no update.
pub(super) const NEVER_STORED: u32 = 0;

/// Whether every edge of `mask` (not empty) equals `v` (false for NaN), the first allowed
/// edge tested first: it decides most answers, in a pass over many cells.
#[inline]
pub(super) fn all_allowed(edges: &CellEdges, mask: u8, v: f64) -> bool {
    edges[mask.trailing_zeros() as usize & 7] == v && lanes_equal(edges, mask, v)
}

/// Whether every edge of `mask` equals `v` (false for NaN), as one comparison of every
/// edge: with no load of a chosen edge, the catching up keeps its eight in registers.
#[inline(always)]
fn lanes_equal(edges: &CellEdges, mask: u8, v: f64) -> bool {
    let mut equal = 0u8;
    for (d, &e) in edges.iter().enumerate() {
        equal |= u8::from(e == v) << d;
    }
    equal | !mask == 0xFF
}

/// `v.clamp(lo, hi)` for `lo <= hi` (NaN stays NaN), as two selects without
/// `f64::clamp`'s check of the bounds, so that a loop of them can be vectorised.
#[inline(always)]
fn clamped(v: f64, lo: f64, hi: f64) -> f64 {
    let v = if v < lo { lo } else { v };
    if v > hi { hi } else { v }
}

/// One pheromone update as every edge that was not deposited on sees it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Update {
    /// 1 − ρ in force.
    pub(super) keep: f64,
    /// (τ_min, τ_max) when the bounds applied.
    pub(super) bounds: Option<(f64, f64)>,
    /// After this update: the trajectory of C(0) (through every update so far) and of the
    /// first lower bound (NaN before the bounds first applied; NaN equals nothing).
    pub(super) uniform: f64,
    pub(super) floor: f64,
}

impl Update {
    /// The map of this update for an edge a move may take.
    #[inline]
    pub(super) fn apply(&self, v: f64) -> f64 {
        let v = v * self.keep;
        match self.bounds {
            Some((lo, hi)) => v.clamp(lo, hi),
            None => v,
        }
    }
}

/// Reads τ^α like [`Pheromone::tau_alpha_from`], with the stored values (τ, or τ^α when
/// α ≠ 1) found once rather than at each read.
#[derive(Clone, Copy, Debug)]
pub struct Reader<'p> {
    pheromone: &'p Pheromone,
    stored: &'p [f64],
}

impl<'p> Reader<'p> {
    /// [`Pheromone::tau_alpha_from`].
    #[inline(always)]
    pub fn tau_alpha_from<'a>(&self, cell: CellIndex, buf: &'a mut CellEdges) -> &'a [f64]
    where
        'p: 'a,
    {
        let p = self.pheromone;
        p.read.mark(cell);
        if p.is_current(cell) {
            &self.stored[cell * 8..cell * 8 + 8]
        } else {
            p.caught_up_alpha(cell, buf)
        }
    }
}

impl Pheromone {
    /// A reader of τ^α for many reads (a walk's): the stored values chosen and found once.
    #[inline(always)]
    pub fn reader(&self) -> Reader<'_> {
        Reader {
            pheromone: self,
            stored: self.stored_alpha(),
        }
    }

    /// Stores the initial τ of every cell not yet stored, in one pass over the map: cheaper
    /// per cell than computing each when it is read, once the ants read much of the map.
    /// Before the first update this includes their τ^α; after it, the cells stored are
    /// behind and caught up when read.
    pub fn store_initial(&mut self) {
        if !self.unstored {
            return;
        }
        self.unstored = false;
        self.all_written = true;
        // The initial τ of an edge depends only on the cell it enters: once per cell (see
        // `InitialTau::entering`).
        let initial = &self.initial;
        // Every cell's value first, then the pass below reads them with no test of whether
        // each is known (a pass over a 512×512 map cost 96 instructions a cell with the
        // test, about a quarter of a restarted run's set-up).
        initial.compute_every();
        // In locals, which a store into τ cannot change: through `self` every read of a
        // value loaded the table's address and length again.
        let (offsets, entering) = (initial.offsets, initial.computed());
        let (tau, applied, masks) = (self.tau.get_mut(), &mut self.applied[..], &self.masks[..]);
        for (i, (applied, &mask)) in applied.iter_mut().zip(masks).enumerate() {
            if *applied != NEVER_STORED {
                continue;
            }
            // Stored as of no update.
            *applied = 1;
            let edges = &mut tau[i * 8..i * 8 + 8];
            if !initial.nonuniform {
                edges.copy_from_slice(&on_allowed(mask, C0));
            } else if mask == 0xFF {
                // Every move allowed (most cells of an open map): no test per edge.
                for (e, off) in edges.iter_mut().zip(offsets) {
                    *e = entering.get(Neighbourhood::shifted(i, off), 0);
                }
            } else {
                for (d, (e, off)) in edges.iter_mut().zip(offsets).enumerate() {
                    if mask & (1 << d) != 0 {
                        *e = entering.get(Neighbourhood::shifted(i, off), 0);
                    }
                }
            }
        }
        if self.updates.is_empty() {
            // The cells just stored are up to date: their τ^α is read.
            self.refresh_alpha_all();
        }
    }

    /// `applied` of a cell stored as of now: 1 + the updates so far.
    #[inline]
    pub(super) fn now(&self) -> u32 {
        self.updates.len() as u32 + 1
    }

    #[inline(always)]
    pub(super) fn is_current(&self, cell: CellIndex) -> bool {
        self.all_current || self.applied[cell] == self.now()
    }

    #[cold]
    #[inline(never)]
    pub(super) fn caught_up_alpha<'a>(&self, cell: CellIndex, buf: &'a mut CellEdges) -> &'a [f64] {
        *buf = self.current(cell);
        if self.alpha != 1.0 {
            for t in buf.iter_mut() {
                *t = pow(*t, self.alpha);
            }
        }
        &buf[..]
    }

    /// The eight edges of `cell` as of now.
    #[inline]
    pub(super) fn current(&self, cell: CellIndex) -> CellEdges {
        self.caught_up(cell, false).0
    }

    /// The eight edges of `cell` as of now, and its state once up to date: a stamp of
    /// now, or on a reference trajectory. The trajectories are compared after every eighth
    /// update, and with `to_store` also after the last, so that a cell stored follows the
    /// trajectory it has met: an edge that meets one follows it from then on, so comparing
    /// less often catches up a few updates more and never changes a value.
    pub(super) fn caught_up(&self, cell: CellIndex, to_store: bool) -> (CellEdges, u32) {
        // The stored edges are loaded only when they are used: a cell never stored has
        // none, and on a large map its line of τ is rarely in cache.
        let stored = || -> CellEdges {
            let mut out = [0.0; 8];
            out.copy_from_slice(&self.tau.get()[cell * 8..cell * 8 + 8]);
            out
        };
        if self.is_current(cell) {
            return (stored(), self.now());
        }
        let mask = self.masks[cell];
        let last = || self.updates[self.updates.len() - 1];
        let (mut out, from) = match self.applied[cell] {
            ON_FLOOR => return (on_allowed(mask, last().floor), ON_FLOOR),
            ON_UNIFORM => return (on_allowed(mask, last().uniform), ON_UNIFORM),
            NEVER_STORED => (self.initial.edges(cell, mask), 0),
            stamp => (stored(), stamp as usize - 1),
        };
        if mask == 0 {
            // No move out of the cell: its edges are 0 and stay 0.
            return (out, self.now());
        }
        // The missing maps in order, on the eight edges at once, cut short once every
        // allowed edge is found on a reference trajectory. The bounds are applied to all
        // eight lanes without a test per edge (so that the compiler can use vector
        // instructions); the edges no move may take, 0 before and after (the bounds leave
        // them alone), are set back to 0 at the end. Lanes do not mix, so the allowed
        // edges get exactly the values of the map applied edge by edge.
        let pending = &self.updates[from..];
        // The edges as of now when `out`, as of update `u`, is on a reference trajectory
        // (compared with `equal`; the floor only once the bounds have applied).
        let on_trajectory =
            |out: &CellEdges, u: &Update, equal: fn(&CellEdges, u8, f64) -> bool| {
                if !u.floor.is_nan() && equal(out, mask, u.floor) {
                    Some((on_allowed(mask, last().floor), ON_FLOOR))
                } else if equal(out, mask, u.uniform) {
                    Some((on_allowed(mask, last().uniform), ON_UNIFORM))
                } else {
                    None
                }
            };
        for (done, u) in pending.iter().enumerate() {
            match u.bounds {
                Some((lo, hi)) => {
                    for v in &mut out {
                        *v = clamped(*v * u.keep, lo, hi);
                    }
                }
                None => {
                    for v in &mut out {
                        *v *= u.keep;
                    }
                }
            }
            if done % 8 == 7
                && let Some(found) = on_trajectory(&out, u, lanes_equal)
            {
                return found;
            }
        }
        if to_store
            && !pending.len().is_multiple_of(8)
            && let Some(found) = on_trajectory(&out, &pending[pending.len() - 1], all_allowed)
        {
            return found;
        }
        if mask != 0xFF {
            for (d, v) in out.iter_mut().enumerate() {
                if mask & (1 << d) == 0 {
                    *v = 0.0;
                }
            }
        }
        (out, self.now())
    }

    /// Records that `cell`'s `applied` is about to be written (see `written`). Past a
    /// sixteenth of the map, a pass costs less than as many scattered writes.
    #[inline]
    pub(super) fn note_written(&mut self, cell: CellIndex) {
        if self.applied[cell] == NEVER_STORED && !self.all_written {
            if self.written.len() < self.applied.len() / 16 {
                self.written.push(cell);
            } else {
                self.all_written = true;
                self.written.clear();
            }
        }
    }

    /// Stores `cell`'s edges as of now.
    pub(super) fn materialise(&mut self, cell: CellIndex) {
        if !self.is_current(cell) {
            let edges = self.current(cell);
            self.tau.get_mut()[cell * 8..cell * 8 + 8].copy_from_slice(&edges);
            self.note_written(cell);
            self.applied[cell] = self.now();
            self.refresh_alpha(cell);
        }
    }

    /// Brings `cell`'s stored edges up to date, or marks it as following a reference
    /// trajectory (then it stays up to date without being touched again).
    pub(super) fn settle(&mut self, cell: CellIndex) {
        let state = self.applied[cell];
        if self.is_current(cell) || state == ON_FLOOR || state == ON_UNIFORM {
            return;
        }
        if state + 1 == self.now() && state != NEVER_STORED {
            // One update behind (a cell read every iteration): that update in place, as
            // the eager update makes it. The cell keeps a stamp, with no comparison to the
            // trajectories: had its edges met one, catching them up gives the same values.
            let u = self.updates[self.updates.len() - 1];
            for t in &mut self.tau.get_mut()[cell * 8..cell * 8 + 8] {
                *t *= u.keep;
            }
            if let Some((lo, hi)) = u.bounds {
                clamp_allowed(
                    &mut self.tau.get_mut()[cell * 8..cell * 8 + 8],
                    self.masks[cell],
                    lo,
                    hi,
                );
            }
            self.applied[cell] = state + 1;
            self.refresh_alpha(cell);
            return;
        }
        let (edges, state) = self.caught_up(cell, true);
        self.tau.get_mut()[cell * 8..cell * 8 + 8].copy_from_slice(&edges);
        self.note_written(cell);
        self.applied[cell] = state;
        self.refresh_alpha(cell);
    }

    /// [`Pheromone::update`] made lazily: every cell deposited on is brought up to date,
    /// evaporates and receives its deposits now, and is clamped; the update is recorded for
    /// the others, which apply it when next read.
    pub(super) fn update_lazily(
        &mut self,
        nb: &Neighbourhood,
        keep: f64,
        deposits: &[(&[CellIndex], f64)],
        bounds: Option<(f64, f64)>,
    ) {
        if self.all_current {
            self.stamp_all();
            self.all_current = false;
        }
        // The stamp of a cell up to date after this update.
        let next = self.now() + 1;
        let mut touched = Vec::new();
        for &(path, amount) in deposits {
            for w in path.windows(2) {
                let Some(d) = direction(nb, w[0], w[1]) else {
                    continue;
                };
                let cell = w[0];
                if self.applied[cell] != next {
                    // Up to date first, so that the stamp stands for the edges with this
                    // update's evaporation and deposits, not for some of them.
                    self.materialise(cell);
                    for t in &mut self.tau.get_mut()[cell * 8..cell * 8 + 8] {
                        *t *= keep;
                    }
                    self.applied[cell] = next;
                    touched.push(cell);
                }
                self.tau.get_mut()[cell * 8 + d] += amount;
            }
        }
        self.record(keep, bounds);
        if let Some((lo, hi)) = bounds {
            for &cell in &touched {
                clamp_allowed(
                    &mut self.tau.get_mut()[cell * 8..cell * 8 + 8],
                    self.masks[cell],
                    lo,
                    hi,
                );
            }
        }
        for &cell in &touched {
            self.refresh_alpha(cell);
        }
    }

    /// Records an update's map (see [`Update`]), with the two trajectories after it.
    pub(super) fn record(&mut self, keep: f64, bounds: Option<(f64, f64)>) {
        let previous = self.updates.last().copied();
        let mut update = Update {
            keep,
            bounds,
            uniform: f64::NAN,
            floor: f64::NAN,
        };
        update.uniform = update.apply(previous.map_or(C0, |p| p.uniform));
        update.floor = match (previous, bounds) {
            (Some(p), _) if !p.floor.is_nan() => update.apply(p.floor),
            (_, Some((lo, _))) => lo,
            _ => f64::NAN,
        };
        self.updates.push(update);
    }

    /// Leaving the eager updates: every stored cell is up to date. A cell whose allowed
    /// edges all sit on a reference trajectory is marked as following it, as
    /// [`Pheromone::settle`] would mark it, so that the ants reading it before it is stored
    /// again get its edges without catching up every update since (after an eager update
    /// most cells of a large map sit on one). The others are stamped with now.
    pub(super) fn stamp_all(&mut self) {
        self.all_written = true;
        let now = self.now();
        let Some(last) = self.updates.last().copied() else {
            self.applied.fill(now);
            return;
        };
        let cells = self.tau.get().chunks_exact(8).zip(&self.masks);
        for (applied, (edges, &mask)) in self.applied.iter_mut().zip(cells) {
            let edges: &CellEdges = edges.try_into().expect("eight edges per cell");
            *applied = if mask == 0 {
                now
            } else if all_allowed(edges, mask, last.floor) {
                ON_FLOOR
            } else if all_allowed(edges, mask, last.uniform) {
                ON_UNIFORM
            } else {
                now
            };
        }
    }

    /// Brings the edges out of `cells` up to date now (the cells ants walk through are
    /// read again next iteration; settling them once saves catching up at every read).
    pub fn settle_cells(&mut self, cells: impl IntoIterator<Item = CellIndex>) {
        for cell in cells {
            self.settle(cell);
        }
    }

    /// [`Pheromone::settle_cells`] for the cells of `cells` that an ant has read since they
    /// were last settled, on a map not stored at set-up; all of them on the others. Of the
    /// cells a walk goes through, only those where an ant chose among moves were read (a
    /// lone move needs no τ), and only those are likely to be read again soon: on a
    /// 512×512 map, settling every cell walked cost more than the reads it saved.
    pub fn settle_read(&mut self, cells: impl IntoIterator<Item = CellIndex>) {
        if !self.read.is_kept() {
            return self.settle_cells(cells);
        }
        for cell in cells {
            if self.read.take(cell) {
                self.settle(cell);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::pheromone::eager::evaporate_deposit_clamp;
    use crate::grid::{Diagonal, Grid, Pos};

    /// On a map not stored at set-up, settling the cells of a walk settles those an ant
    /// read, once each, and leaves the others to be caught up when read; on a map stored
    /// at set-up it settles them all.
    #[test]
    fn settling_a_walk_settles_the_cells_read() {
        let g = Grid::new(4, 5);
        let nb = Neighbourhood::new(&g, Diagonal::NoCornerCut);
        let (s, t) = (Pos::new(0, 0), Pos::new(3, 4));
        let walk: Vec<CellIndex> = vec![0, 6, 12, 18, 19];
        for stored in [false, true] {
            let mut p = Pheromone::build(&g, &nb, (s, t), true, 1.0, stored);
            p.update(&nb, 0.2, &[], None, false);
            let mut buf = [0.0; 8];
            for cell in [6, 18] {
                p.tau_alpha_from(cell, &mut buf);
            }
            p.settle_read(walk.iter().copied());
            let settled: Vec<bool> = walk.iter().map(|&c| p.is_current(c)).collect();
            let want = if stored {
                [true; 5]
            } else {
                [false, true, false, true, false]
            };
            assert_eq!(settled, want, "stored {stored}");
            // The marks are cleared by settling: after the next update, nothing was read.
            p.update(&nb, 0.2, &[], None, false);
            p.settle_read(walk.iter().copied());
            assert_eq!(walk.iter().any(|&c| p.is_current(c)), stored);
        }
    }

    /// A small xorshift stream, so the test depends on no RNG crate.
    struct Draws(u64);

    impl Draws {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }
        fn unit(&mut self) -> f64 {
            (self.next() >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// A random walk of allowed moves from a random free cell.
    fn random_path(g: &Grid, nb: &Neighbourhood, r: &mut Draws) -> Vec<CellIndex> {
        let free: Vec<CellIndex> = (0..g.len()).filter(|&i| nb.mask(i) != 0).collect();
        let mut path = vec![free[r.below(free.len())]];
        for _ in 0..r.below(12) {
            let here = *path.last().unwrap();
            let moves: Vec<CellIndex> = nb.moves(here).map(|(_, j)| j).collect();
            path.push(moves[r.below(moves.len())]);
        }
        path
    }

    #[test]
    fn lazy_update_is_bit_identical_to_updating_every_edge() {
        let mut r = Draws(0x2545_F491_4F6C_DD1D);
        let mut checked = 0;
        for round in 0..24 {
            let mut g = Grid::new(6 + r.below(5), 7 + r.below(6));
            for i in 0..g.len() {
                let p = g.pos(i);
                g.set_blocked(p, r.below(5) == 0);
            }
            let (s, t) = (Pos::new(0, 0), Pos::new(g.rows() - 1, g.cols() - 1));
            let nb = Neighbourhood::new(&g, Diagonal::ALL[round % 4]);
            let nonuniform = round % 2 == 0;
            let with_bounds = round % 3 != 0;
            let mut alpha = [1.0, 1.1, 2.0][round % 3];
            // The initial τ stored at set-up, or computed as each cell is first read (then
            // the reference starts from the other's).
            let stored = (round / 2) % 2 == 0;
            let mut lazy = Pheromone::build(&g, &nb, (s, t), nonuniform, alpha, stored);
            let set_up = Pheromone::build(&g, &nb, (s, t), nonuniform, alpha, true);
            // Every edge updated as Eq. 4, 5 and 12 say: the reference.
            let mut eager = set_up.edges();
            let bits = |edges: &[f64]| edges.iter().map(|t| t.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&lazy.edges()), bits(&eager), "round {round} at set-up");
            let mut rho = 0.2;
            let mut bounds: Option<(f64, f64)> = None;
            for k in 0..150 {
                if r.below(10) == 0 {
                    rho = 0.05 + 0.6 * r.unit();
                }
                // Now and then no ant succeeds (the last bounds stay); sometimes bounds tight
                // enough to gather the edges on the floor within a few updates.
                if with_bounds && k > 2 && r.below(4) != 0 {
                    let lo = 0.01 + 0.3 * r.unit();
                    bounds = Some((lo, lo * (1.5 + 20.0 * r.unit())));
                }
                let paths: Vec<Vec<CellIndex>> = (0..r.below(3))
                    .map(|_| random_path(&g, &nb, &mut r))
                    .collect();
                let deposits: Vec<(&[CellIndex], f64)> =
                    paths.iter().map(|p| (&p[..], 0.05 + r.unit())).collect();
                let is_eager = r.below(5) == 0;
                lazy.update(&nb, rho, &deposits, bounds, is_eager);
                evaporate_deposit_clamp(&mut eager, nb.masks(), &nb, 1.0 - rho, &deposits, bounds);
                match r.below(7) {
                    0 => lazy.settle_all(),
                    1 => lazy.settle_cells((0..r.below(g.len())).map(|_| r.below(g.len()))),
                    4 => {
                        // Reads mark cells; settling the read ones settles some of these.
                        let mut buf = [0.0; 8];
                        let read: Vec<CellIndex> =
                            (0..r.below(g.len())).map(|_| r.below(g.len())).collect();
                        for &cell in &read[..read.len() / 2] {
                            lazy.tau_alpha_from(cell, &mut buf);
                        }
                        lazy.settle_read(read);
                    }
                    2 if r.below(8) == 0 => {
                        alpha = [1.0, 0.5, 1.7][r.below(3)];
                        lazy.set_alpha(alpha);
                    }
                    3 if r.below(8) == 0 => lazy.store_initial(),
                    _ => {}
                }
                let got = lazy.edges();
                for (e, (a, b)) in got.iter().zip(&eager).enumerate() {
                    assert_eq!(
                        a.to_bits(),
                        b.to_bits(),
                        "round {round} update {k}: edge {e}: lazy {a}, every edge {b}"
                    );
                }
                let cell = r.below(g.len());
                let mut buf = [0.0; 8];
                let read = lazy.tau_alpha_from(cell, &mut buf).to_vec();
                for (&got, &tau) in read.iter().zip(&eager[cell * 8..cell * 8 + 8]) {
                    let want = pow(tau, alpha);
                    assert_eq!(got.to_bits(), want.to_bits(), "round {round} τ^α");
                }
                checked += got.len();
            }
        }
        assert!(checked > 100_000, "{checked}");
    }
}

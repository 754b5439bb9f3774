//! Pheromone on directed edges (cell, one of 8 directions): initialisation, uniform or
//! non-uniform (Eq. 11), evaporation and deposit (Eq. 4–5), and the max–min bounds
//! (Eq. 12–13).
//!
//! The update after each iteration is applied lazily, and exactly. Every edge goes through
//! the same map per update u, `v ↦ clamp((1 − ρ_u)·v, τ_min,u, τ_max,u)` (the clamp when
//! the bounds are on, and only for edges a move may take), plus the iteration's deposits
//! on the edges of the depositing paths. The maps are recorded; a cell's eight edges are
//! stored together with the number of updates already applied to them, and the missing
//! maps are applied, in order, when the cell is read. A cell that is deposited on, or that
//! an ant read on the path it walked, is brought up to date at the update itself. So an
//! update costs the depositing paths and the cells read, not the map: on a 512×512 map,
//! where ants see a few thousand of its 262,144 cells, this is what keeps the cost per
//! move flat.
//! The values read are bit for bit those of updating every edge every iteration (the same
//! operations in the same order; the tests compare the two after every update).
//!
//! Two reference trajectories shorten the catching up: the value an edge has after update
//! u decides its future, so once a stale edge equals the trajectory of C(0) (every edge of
//! the uniform start) or of the lower bound (where the bounds gather the edges nobody
//! reinforces), its current value is that trajectory's current value.

use super::heuristic::pow;
use super::lazy::{CellMarks, Computed, EAGER_CELLS, LazyCells};
use crate::grid::{CellIndex, Grid, Neighbourhood, Pos, euclidean};

/// C(0) of Eq. 11: the initial concentration of the original ACO.
pub const C0: f64 = 1.0;

/// τ_max and τ_min of Eq. 13 for evaporation `rho`, iteration-best length `mpl` and `z`.
pub fn bounds(rho: f64, mpl: f64, z: f64) -> (f64, f64) {
    let tau_max = (100.0 + 200.0 * (1.0 - rho)) / ((1.0 - rho) * mpl);
    (tau_max / z, tau_max)
}

/// The initial τ on an edge into free cell `j` (Eq. 11): `d_ST / (d_Sj + d_jT) · C(0)`.
pub fn nonuniform_initial(start: Pos, target: Pos, j: Pos) -> f64 {
    initial_with(euclidean(start, target), start, target, j)
}

/// [`nonuniform_initial`] with `d_st` = d(S, T) already known.
#[inline]
fn initial_with(d_st: f64, start: Pos, target: Pos, j: Pos) -> f64 {
    let denom = euclidean(start, j) + euclidean(j, target);
    if denom == 0.0 { C0 } else { d_st / denom * C0 }
}

/// `Pheromone::applied` of a cell whose every allowed edge follows the floor (or the
/// uniform) trajectory: its edges are known without being stored.
const ON_FLOOR: u32 = u32::MAX;
const ON_UNIFORM: u32 = u32::MAX - 1;
/// `Pheromone::applied` of a cell whose edges were never stored (a large map's cells until
/// they are first brought up to date): they are the initial τ, as of no update.
const NEVER_STORED: u32 = 0;

/// What the initial τ of an edge is computed from: it depends only on the cell the edge
/// enters.
#[derive(Clone, Debug)]
struct InitialTau {
    nonuniform: bool,
    start: Pos,
    target: Pos,
    d_st: f64,
    cols: usize,
    /// Index offset of each direction's neighbour ([`Neighbourhood::offsets`]).
    offsets: [isize; 8],
    /// With `nonuniform`, per cell, the initial τ of the edges entering it once computed:
    /// a cell not yet stored may be read many times, each value is read by eight cells,
    /// and the values, which depend only on the map, S and T, serve every run after a
    /// reset (a batch restarts its colony for each).
    entering: LazyCells<1>,
}

impl InitialTau {
    fn new(nb: &Neighbourhood, grid: &Grid, (start, target): (Pos, Pos), nonuniform: bool) -> Self {
        let cached = if nonuniform { grid.len() } else { 0 };
        InitialTau {
            nonuniform,
            start,
            target,
            d_st: euclidean(start, target),
            cols: grid.cols(),
            offsets: nb.offsets(),
            entering: LazyCells::new(cached),
        }
    }

    /// The initial τ of an edge into free cell `j` with `nonuniform` (Eq. 11).
    fn entering(&self, j: CellIndex) -> f64 {
        let pj = Pos::of_index(j, self.cols);
        initial_with(self.d_st, self.start, self.target, pj)
    }

    /// The neighbour of `cell` in direction `d` ([`Neighbourhood::neighbour`]).
    #[inline(always)]
    fn neighbour(&self, cell: CellIndex, d: usize) -> CellIndex {
        Neighbourhood::shifted(cell, self.offsets[d])
    }

    /// The initial τ of an edge into free cell `j` with `nonuniform`, computed once.
    #[inline(always)]
    fn into(&self, j: CellIndex) -> f64 {
        self.entering.get(j, 0, |j| [self.entering(j)])
    }

    /// The initial τ of the edges out of `cell`, whose allowed moves are `mask`.
    #[inline]
    fn edges(&self, cell: CellIndex, mask: u8) -> CellEdges {
        if !self.nonuniform {
            return on_allowed(mask, C0);
        }
        let j = |d: usize| self.neighbour(cell, d);
        // The values not yet computed are computed first, out of line, so that the values
        // are then read with no call in between: across a call every vector register is
        // saved to memory, and catching up would load the edges back in pairs from single
        // stores, which the processor cannot forward.
        let mut missing = false;
        for d in 0..8 {
            missing |= mask & (1 << d) != 0 && self.entering.known(j(d), 0).is_none();
        }
        if missing {
            self.compute_entering(cell, mask);
        }
        let entering = self.computed();
        std::array::from_fn(|d| {
            if mask & (1 << d) != 0 {
                entering.get(j(d), 0)
            } else {
                0.0
            }
        })
    }

    /// Computes the initial τ entering every cell not yet computed.
    fn compute_every(&self) {
        if self.nonuniform {
            self.entering.compute_every(|j| [self.entering(j)]);
        }
    }

    /// The initial τ entering each cell, once computed (after
    /// [`InitialTau::compute_every`] or [`InitialTau::compute_entering`]), index 0 of the
    /// cell.
    #[inline(always)]
    fn computed(&self) -> Computed<'_, 1> {
        self.entering.computed()
    }

    #[cold]
    #[inline(never)]
    fn compute_entering(&self, cell: CellIndex, mask: u8) {
        for d in (0..8).filter(|d| mask & (1 << d) != 0) {
            self.into(self.neighbour(cell, d));
        }
    }
}

/// `v` on the edges of `mask`, 0 on the others.
#[inline]
fn on_allowed(mask: u8, v: f64) -> CellEdges {
    let mut edges = [0.0; 8];
    for (d, e) in edges.iter_mut().enumerate() {
        if mask & (1 << d) != 0 {
            *e = v;
        }
    }
    edges
}

/// Whether every edge of `mask` (not empty) equals `v` (false for NaN), the first allowed
/// edge tested first: it decides most answers, in a pass over many cells.
#[inline]
fn all_allowed(edges: &CellEdges, mask: u8, v: f64) -> bool {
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
struct Update {
    /// 1 − ρ in force.
    keep: f64,
    /// (τ_min, τ_max) when the bounds applied.
    bounds: Option<(f64, f64)>,
    /// After this update: the trajectory of C(0) (through every update so far) and of the
    /// first lower bound (NaN before the bounds first applied; NaN equals nothing).
    uniform: f64,
    floor: f64,
}

impl Update {
    /// The map of this update for an edge a move may take.
    #[inline]
    fn apply(&self, v: f64) -> f64 {
        let v = v * self.keep;
        match self.bounds {
            Some((lo, hi)) => v.clamp(lo, hi),
            None => v,
        }
    }
}

#[derive(Clone, Debug)]
pub struct Pheromone {
    /// τ per edge, index `cell·8 + direction`, as of `applied[cell]`; 0 on edges that no
    /// move may take (they stay 0).
    tau: LineAligned,
    /// Per cell (when not `all_current`): 1 + how many updates its stored edges have been
    /// through, [`NEVER_STORED`], or a reference trajectory ([`ON_FLOOR`], [`ON_UNIFORM`]).
    applied: Vec<u32>,
    /// Every stored edge is up to date (the last update was made eagerly).
    all_current: bool,
    /// The cells whose `applied` left [`NEVER_STORED`] since the last reset, unless
    /// `all_written`: a reset then puts back those cells rather than the whole map (on a
    /// 512×512 map a pass over 1 MiB).
    written: Vec<CellIndex>,
    /// Every cell's `applied` may have been written: a pass over the map, or more cells
    /// than a pass costs to put back one by one.
    all_written: bool,
    /// Some cells may be [`NEVER_STORED`].
    unstored: bool,
    /// Per cell, the directions a move may take (the edges the bounds apply to).
    masks: Vec<u8>,
    /// τ^α per edge of the up-to-date cells when α ≠ 1 (with α = 1 τ is read directly).
    tau_alpha: LineAligned,
    alpha: f64,
    /// Every update so far, in order.
    updates: Vec<Update>,
    /// The bounds in force, once an iteration has set them.
    limits: Option<(f64, f64)>,
    initial: InitialTau,
    /// Every edge's initial τ was stored at set-up ([`Pheromone::build`]'s `eager`).
    stored_at_start: bool,
    /// On a map not stored at set-up, the cells an ant has read and that have not been
    /// settled through [`Pheromone::settle_read`] since. A mark can outlast its reason (a
    /// cell read and then left by a backtracking ant is on no path to settle; other ways of
    /// settling leave marks alone): it then costs one settle later, never a value.
    read: CellMarks,
}

/// The eight edges out of one cell, as a move reads them.
pub type CellEdges = [f64; 8];

/// How many values the τ^α table holds for `edges` edges: none with α = 1, where τ is read
/// directly.
fn tau_alpha_len(alpha: f64, edges: usize) -> usize {
    if alpha == 1.0 { 0 } else { edges }
}

/// Values per edge, index `cell·8 + direction`, with each cell's eight edges in one cache
/// line: the values start at a multiple of 64 bytes. A `Vec` of f64 starts at a multiple of
/// 16, so that most cells' edges spanned two lines; on a 512×512 map, whose τ is rarely in
/// cache, a choice then often waited for both. The values live in a `vec!` of zeros,
/// allocated zeroed with no pass over the memory (an allocation aligned to 64 would be
/// written through), from its first element on a line boundary.
#[derive(Debug)]
struct LineAligned {
    buf: Vec<f64>,
    first: usize,
    len: usize,
}

impl LineAligned {
    /// `len` zeros.
    fn zeroed(len: usize) -> Self {
        // Room for the 0 to 7 values before the first boundary (an f64 is 8-byte aligned).
        let buf = vec![0.0; len + 7];
        let first = (buf.as_ptr() as usize).wrapping_neg() % 64 / 8;
        LineAligned { buf, first, len }
    }

    /// Every value set to 0, `len` of them.
    fn zero(&mut self, len: usize) {
        if len == self.len {
            self.get_mut().fill(0.0);
        } else {
            *self = LineAligned::zeroed(len);
        }
    }

    fn len(&self) -> usize {
        self.len
    }

    #[inline(always)]
    fn get(&self) -> &[f64] {
        &self.buf[self.first..self.first + self.len]
    }

    #[inline(always)]
    fn get_mut(&mut self) -> &mut [f64] {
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
    /// Initial pheromone on every allowed edge: C(0), or Eq. 11 when `nonuniform`.
    pub fn new(
        grid: &Grid,
        nb: &Neighbourhood,
        start: Pos,
        target: Pos,
        nonuniform: bool,
        alpha: f64,
    ) -> Self {
        let eager = grid.len() <= EAGER_CELLS;
        Pheromone::build(grid, nb, (start, target), nonuniform, alpha, eager)
    }

    /// [`Pheromone::new`], with every edge's initial τ stored now (`eager`) or each cell's
    /// computed when the cell is first read: a large map's ants read a few thousand of its
    /// cells, and a cell read before it is stored is caught up from its initial τ through
    /// every update so far, exactly as if it had been stored at the start.
    pub(super) fn build(
        grid: &Grid,
        nb: &Neighbourhood,
        (start, target): (Pos, Pos),
        nonuniform: bool,
        alpha: f64,
        eager: bool,
    ) -> Self {
        let initial = InitialTau::new(nb, grid, (start, target), nonuniform);
        let edges = grid.len() * 8;
        let mut p = Pheromone {
            tau: LineAligned::zeroed(edges),
            applied: vec![NEVER_STORED; grid.len()],
            all_current: false,
            written: Vec::new(),
            all_written: false,
            unstored: true,
            masks: nb.masks().to_vec(),
            tau_alpha: LineAligned::zeroed(tau_alpha_len(alpha, edges)),
            alpha,
            updates: Vec::new(),
            limits: None,
            initial,
            stored_at_start: eager,
            read: if eager {
                CellMarks::default()
            } else {
                CellMarks::new(grid.len())
            },
        };
        p.start_over();
        p
    }

    /// Back to the initial pheromone, as [`Pheromone::build`] left it, keeping the tables
    /// (and the initial τ of the cells computed so far, which depends only on the map, S
    /// and T): a new run on the same problem then costs putting back the stamps written
    /// (a pass over them all when many were) rather than the allocation and zeroing of τ.
    /// The values read afterwards are those of a freshly built pheromone. The marks of the
    /// cells read are kept too: a mark left from the last run costs at most one settle, and
    /// clearing them would cost a pass.
    pub fn reset(&mut self) {
        if self.all_written {
            self.applied.fill(NEVER_STORED);
        } else {
            for &cell in &self.written {
                self.applied[cell] = NEVER_STORED;
            }
        }
        self.written.clear();
        self.all_written = false;
        self.unstored = true;
        self.all_current = false;
        self.updates.clear();
        self.limits = None;
        self.start_over();
    }

    /// With `stored_at_start`, every edge's initial τ stored and up to date.
    fn start_over(&mut self) {
        if self.stored_at_start {
            self.store_initial();
            self.all_current = true;
        }
    }

    /// Whether some cells' initial τ is not stored yet (see [`Pheromone::store_initial`]).
    pub fn unstored(&self) -> bool {
        self.unstored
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
    fn now(&self) -> u32 {
        self.updates.len() as u32 + 1
    }

    /// τ of one edge.
    pub fn tau(&self, cell: CellIndex, dir: usize) -> f64 {
        self.current(cell)[dir]
    }

    /// τ^α of one edge.
    pub fn tau_alpha(&self, cell: CellIndex, dir: usize) -> f64 {
        let mut buf = [0.0; 8];
        self.tau_alpha_from(cell, &mut buf)[dir]
    }

    /// τ^α on the eight edges out of `cell` (τ itself when α = 1), by direction: the
    /// stored values when the cell is up to date, else brought up to date into `buf`.
    #[inline(always)]
    pub fn tau_alpha_from<'a>(&'a self, cell: CellIndex, buf: &'a mut CellEdges) -> &'a [f64] {
        self.reader().tau_alpha_from(cell, buf)
    }

    /// A reader of τ^α for many reads (a walk's): the stored values chosen and found once.
    #[inline(always)]
    pub fn reader(&self) -> Reader<'_> {
        Reader {
            pheromone: self,
            stored: self.stored_alpha(),
        }
    }

    /// The stored τ^α of every edge: τ itself when α = 1.
    #[inline(always)]
    fn stored_alpha(&self) -> &[f64] {
        if self.alpha == 1.0 {
            self.tau.get()
        } else {
            self.tau_alpha.get()
        }
    }

    /// τ^α of every edge (τ itself when α = 1), index `cell·8 + direction`, when every
    /// cell is up to date (after an eager update).
    #[inline]
    pub fn tau_alpha_edges(&self) -> Option<&[f64]> {
        self.all_current.then(|| self.stored_alpha())
    }

    #[inline(always)]
    fn is_current(&self, cell: CellIndex) -> bool {
        self.all_current || self.applied[cell] == self.now()
    }

    #[cold]
    #[inline(never)]
    fn caught_up_alpha<'a>(&self, cell: CellIndex, buf: &'a mut CellEdges) -> &'a [f64] {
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
    fn current(&self, cell: CellIndex) -> CellEdges {
        self.caught_up(cell, false).0
    }

    /// The eight edges of `cell` as of now, and its state once up to date: a stamp of
    /// now, or on a reference trajectory. The trajectories are compared after every eighth
    /// update, and with `to_store` also after the last, so that a cell stored follows the
    /// trajectory it has met: an edge that meets one follows it from then on, so comparing
    /// less often catches up a few updates more and never changes a value.
    fn caught_up(&self, cell: CellIndex, to_store: bool) -> (CellEdges, u32) {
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

    /// Every edge as of now, index `cell·8 + direction`.
    pub fn edges(&self) -> Vec<f64> {
        (0..self.applied.len())
            .flat_map(|i| self.current(i))
            .collect()
    }

    /// (τ_min, τ_max) in force, if the bounds have been set.
    pub fn limits(&self) -> Option<(f64, f64)> {
        self.limits
    }

    /// Changes α (a live parameter) and refreshes the τ^α of the up-to-date cells.
    pub fn set_alpha(&mut self, alpha: f64) {
        if alpha != self.alpha {
            self.alpha = alpha;
            self.refresh_alpha_all();
        }
    }

    fn refresh_alpha_all(&mut self) {
        self.tau_alpha
            .zero(tau_alpha_len(self.alpha, self.tau.len()));
        if self.alpha != 1.0 {
            for cell in 0..self.applied.len() {
                if self.all_current || self.applied[cell] != NEVER_STORED {
                    self.refresh_alpha(cell);
                }
            }
        }
    }

    /// τ^α of one cell's stored edges (when α ≠ 1).
    fn refresh_alpha(&mut self, cell: CellIndex) {
        if self.alpha != 1.0 {
            let at = cell * 8..cell * 8 + 8;
            for (ta, &t) in self.tau_alpha.get_mut()[at.clone()]
                .iter_mut()
                .zip(&self.tau.get()[at])
            {
                *ta = pow(t, self.alpha);
            }
        }
    }

    /// Records that `cell`'s `applied` is about to be written (see `written`). Past a
    /// sixteenth of the map, a pass costs less than as many scattered writes.
    #[inline]
    fn note_written(&mut self, cell: CellIndex) {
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
    fn materialise(&mut self, cell: CellIndex) {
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
    fn settle(&mut self, cell: CellIndex) {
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
                self.clamp_cell(cell, lo, hi);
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

    /// One update after an iteration (Eq. 4–5, 12): every edge evaporates by `rho`, the
    /// edges of each path of `deposits` (cells in order, with its amount Q/L) receive the
    /// amount, in that order, and with `bounds` = (τ_min, τ_max) every allowed edge is then
    /// clamped. `eager`: apply it to every edge now (cheaper when the ants walk through
    /// most of the map anyway); otherwise now to the deposited cells and to the others when
    /// they are read. Either way the values are those of `evaporate; deposit…; clamp`.
    pub fn update(
        &mut self,
        nb: &Neighbourhood,
        rho: f64,
        deposits: &[(&[CellIndex], f64)],
        bounds: Option<(f64, f64)>,
        eager: bool,
    ) {
        let keep = 1.0 - rho;
        if eager {
            self.settle_all();
        } else if self.all_current {
            self.stamp_all();
            self.all_current = false;
        }
        // Evaporation: every edge now, or, lazily, the deposited cells (brought up to date
        // first) now and the others when read.
        let next = self.now() + 1;
        let mut touched = Vec::new();
        if eager {
            for t in self.tau.get_mut() {
                *t *= keep;
            }
        }
        for &(path, amount) in deposits {
            for w in path.windows(2) {
                // Only allowed moves are searched: on maps one or two cells wide, index
                // offsets of different directions coincide.
                let Some((d, _)) = nb.moves(w[0]).find(|&(_, j)| j == w[1]) else {
                    continue;
                };
                let cell = w[0];
                if !eager && self.applied[cell] != next {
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
        if let Some((lo, hi)) = bounds {
            self.limits = Some((lo, hi));
            if eager {
                for cell in 0..self.masks.len() {
                    self.clamp_cell(cell, lo, hi);
                }
            } else {
                for &cell in &touched {
                    self.clamp_cell(cell, lo, hi);
                }
            }
        }
        if eager {
            self.all_current = true;
            self.refresh_alpha_all();
        } else {
            for &cell in &touched {
                self.refresh_alpha(cell);
            }
        }
    }

    /// Leaving the eager updates: every stored cell is up to date. A cell whose allowed
    /// edges all sit on a reference trajectory is marked as following it, as
    /// [`Pheromone::settle`] would mark it, so that the ants reading it before it is stored
    /// again get its edges without catching up every update since (after an eager update
    /// most cells of a large map sit on one). The others are stamped with now.
    fn stamp_all(&mut self) {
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

    /// Eq. 12 on the allowed edges of one cell.
    #[inline(always)]
    fn clamp_cell(&mut self, cell: CellIndex, lo: f64, hi: f64) {
        let edges = &mut self.tau.get_mut()[cell * 8..cell * 8 + 8];
        match self.masks[cell] {
            0 => {}
            // Every move allowed (most cells of an open map): eight clamps in a row, which
            // the compiler turns into vector instructions.
            0xFF => {
                for t in edges {
                    *t = t.clamp(lo, hi);
                }
            }
            mask => {
                for (d, t) in edges.iter_mut().enumerate() {
                    if mask & (1 << d) != 0 {
                        *t = t.clamp(lo, hi);
                    }
                }
            }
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

    /// Brings every edge up to date.
    pub fn settle_all(&mut self) {
        if !self.all_current {
            self.store_initial();
            for cell in 0..self.applied.len() {
                self.materialise(cell);
            }
            self.all_current = true;
        }
    }

    /// Per cell, the largest τ on an edge entering it (what the pheromone overlay shows).
    pub fn cell_max(&self, nb: &Neighbourhood) -> Vec<f64> {
        let mut out = vec![0.0f64; self.applied.len()];
        for i in 0..out.len() {
            let edges = self.current(i);
            for (d, j) in nb.moves(i) {
                out[j] = out[j].max(edges[d]);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Diagonal;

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

    #[test]
    fn eq13_bounds_by_hand() {
        // ρ = 0.2, mpl = 28.627417 (A* on the paper's map): τ_max = 260 / (0.8·28.627417).
        let (lo, hi) = bounds(0.2, 28.627417, 400.0);
        assert!((hi - 11.352_753).abs() < 1e-5, "{hi}");
        assert!((lo - 11.352_753 / 400.0).abs() < 1e-7);
        // ρ = 0.5, mpl = 10: (100 + 100) / (0.5·10) = 40.
        assert_eq!(bounds(0.5, 10.0, 400.0), (0.1, 40.0));
    }

    #[test]
    fn eq11_initial_at_hand_computed_cells() {
        let (s, t) = (Pos::new(0, 0), Pos::new(19, 19));
        // On the S–T diagonal the sum of distances is d_ST: τ = C(0) = 1.
        assert!((nonuniform_initial(s, t, Pos::new(7, 7)) - 1.0).abs() < 1e-12);
        // Corner (0,19): d_Sj = 19, d_jT = 19, d_ST = 19√2 → τ = √2/2.
        assert!((nonuniform_initial(s, t, Pos::new(0, 19)) - 0.5f64.sqrt()).abs() < 1e-12);
        // (0,1): 26.870058 / (1 + 26.172505) = 0.988869.
        assert!((nonuniform_initial(s, t, Pos::new(0, 1)) - 0.988_869).abs() < 1e-6);
    }

    /// Every allowed edge starts at Eq. 11 for the cell it enters, computed here by hand,
    /// whether the map is stored at set-up or filled as read, and again after a reset (when
    /// the values computed in the first run are reused).
    #[test]
    fn eq11_on_every_edge_stored_or_read_and_after_a_reset() {
        let mut g = Grid::new(7, 9);
        for (r, c) in [(1, 1), (2, 5), (3, 3), (5, 7)] {
            g.set_blocked(Pos::new(r, c), true);
        }
        let nb = Neighbourhood::new(&g, Diagonal::NoCornerCut);
        let (s, t) = (Pos::new(0, 2), Pos::new(6, 8));
        let dist = |a: Pos, b: Pos| {
            let (dr, dc) = (a.row.abs_diff(b.row) as f64, a.col.abs_diff(b.col) as f64);
            dr.hypot(dc)
        };
        let by_hand = |j: Pos| dist(s, t) / (dist(s, j) + dist(j, t));
        for stored in [true, false] {
            let mut p = Pheromone::build(&g, &nb, (s, t), true, 1.0, stored);
            for round in 0..3 {
                if round == 2 {
                    p.store_initial();
                }
                let mut checked = 0;
                for cell in 0..g.len() {
                    for (d, j) in nb.moves(cell) {
                        let (got, want) = (p.tau(cell, d), by_hand(g.pos(j)));
                        assert!(
                            (got - want).abs() <= 1e-12 * want,
                            "stored {stored} round {round}: edge {cell}·{d}: {got}, by hand {want}"
                        );
                        checked += 1;
                    }
                }
                assert!(checked > 200, "{checked}");
                p.reset();
            }
        }
    }

    #[test]
    fn edges_into_obstacles_start_at_zero_and_uniform_elsewhere() {
        let mut g = Grid::new(3, 3);
        g.set_blocked(Pos::new(1, 1), true);
        let nb = Neighbourhood::new(&g, Diagonal::Always);
        let p = Pheromone::new(&g, &nb, Pos::new(0, 0), Pos::new(2, 2), false, 1.0);
        // From (0,0): east is free (1), south-east is the obstacle (0).
        assert_eq!(p.tau(0, 0), 1.0);
        assert_eq!(p.tau(0, 7), 0.0);
        let n = Pheromone::new(&g, &nb, Pos::new(0, 0), Pos::new(2, 2), true, 1.0);
        assert!(n.tau(0, 0) < 1.0 && n.tau(0, 0) > 0.0);
        assert_eq!(n.tau(0, 7), 0.0);
    }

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

    #[test]
    fn evaporate_deposit_clamp() {
        let g = Grid::new(1, 3);
        let nb = Neighbourhood::new(&g, Diagonal::NoCornerCut);
        for eager in [true, false] {
            let mut p = Pheromone::new(&g, &nb, Pos::new(0, 0), Pos::new(0, 2), false, 2.0);
            p.update(&nb, 0.2, &[(&[0, 1, 2], 0.5)], None, eager);
            assert!((p.tau(0, 0) - 1.3).abs() < 1e-12);
            assert!((p.tau_alpha(0, 0) - 1.69).abs() < 1e-12);
            assert!(
                (p.tau(1, 4) - 0.8).abs() < 1e-12,
                "edge 1→0 only evaporates"
            );
            let mut p = Pheromone::new(&g, &nb, Pos::new(0, 0), Pos::new(0, 2), false, 1.0);
            p.update(&nb, 0.2, &[(&[0, 1, 2], 0.5)], Some((0.9, 1.2)), eager);
            assert_eq!(p.tau(0, 0), 1.2);
            assert_eq!(p.tau(1, 4), 0.9);
            assert_eq!(p.tau(0, 4), 0.0, "edges off the map stay 0");
            assert_eq!(p.limits(), Some((0.9, 1.2)));
            let cells = p.cell_max(&nb);
            assert_eq!(cells[1], 1.2);
        }
    }

    /// The update as Eq. 4, 5 and 12 say, on every edge at once: the reference the lazy
    /// update must match bit for bit.
    struct EveryEdge {
        tau: Vec<f64>,
    }

    impl EveryEdge {
        fn update(
            &mut self,
            nb: &Neighbourhood,
            rho: f64,
            deposits: &[(&[CellIndex], f64)],
            bounds: Option<(f64, f64)>,
        ) {
            for t in &mut self.tau {
                *t *= 1.0 - rho;
            }
            for &(path, amount) in deposits {
                for w in path.windows(2) {
                    if let Some((d, _)) = nb.moves(w[0]).find(|&(_, j)| j == w[1]) {
                        self.tau[w[0] * 8 + d] += amount;
                    }
                }
            }
            if let Some((lo, hi)) = bounds {
                for i in 0..self.tau.len() / 8 {
                    for (d, _) in nb.moves(i) {
                        let t = &mut self.tau[i * 8 + d];
                        *t = t.clamp(lo, hi);
                    }
                }
            }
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
            let mut eager = EveryEdge {
                tau: set_up.edges(),
            };
            let bits = |edges: &[f64]| edges.iter().map(|t| t.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&lazy.edges()),
                bits(&eager.tau),
                "round {round} at set-up"
            );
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
                eager.update(&nb, rho, &deposits, bounds);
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
                for (e, (a, b)) in got.iter().zip(&eager.tau).enumerate() {
                    assert_eq!(
                        a.to_bits(),
                        b.to_bits(),
                        "round {round} update {k}: edge {e}: lazy {a}, every edge {b}"
                    );
                }
                let cell = r.below(g.len());
                let mut buf = [0.0; 8];
                let read = lazy.tau_alpha_from(cell, &mut buf).to_vec();
                for (&got, &tau) in read.iter().zip(&eager.tau[cell * 8..cell * 8 + 8]) {
                    let want = pow(tau, alpha);
                    assert_eq!(got.to_bits(), want.to_bits(), "round {round} τ^α");
                }
                checked += got.len();
            }
        }
        assert!(checked > 100_000, "{checked}");
    }
}

//! Pheromone on directed edges (cell, one of 8 directions): initialisation, uniform or
//! non-uniform (Eq. 11, [`initial`]), evaporation and deposit (Eq. 4–5), and the max–min
//! bounds (Eq. 12–13).
//!
//! The update after each iteration is the plain one of [`eager`]: every edge evaporates,
//! the depositing paths receive Q/L, and with the bounds every allowed edge is clamped.
//! That is how it is made when the ants walked through most of the map anyway. Otherwise it
//! is made lazily ([`lazy`]): recorded, applied now to the cells deposited on, and to the
//! other cells when they are next read, with the same operations in the same order — so
//! that an update costs the depositing paths and the cells read, not the map. The values
//! read are the eager update's bit for bit: the invariant is stated and enforced in
//! [`lazy`], and checked against the eager update after every update in test and debug
//! builds ([`eager::EagerTwin`]).
//!
//! The colony decides which way each update is made (`colony::upkeep`); nothing read here
//! depends on it.

mod aligned;
pub mod eager;
pub mod initial;
mod lazy;

pub use initial::nonuniform_initial;
pub use lazy::Reader;

use super::heuristic::pow;
use super::lazy_cells::{CellMarks, EAGER_CELLS};
use crate::grid::{CellIndex, Grid, Neighbourhood, Pos};
use aligned::LineAligned;
use initial::InitialTau;
use lazy::{NEVER_STORED, Update};

/// C(0) of Eq. 11: the initial concentration of the original ACO.
pub const C0: f64 = 1.0;

/// τ_max and τ_min of Eq. 13 for evaporation `rho`, iteration-best length `mpl` and `z`.
pub fn bounds(rho: f64, mpl: f64, z: f64) -> (f64, f64) {
    let tau_max = (100.0 + 200.0 * (1.0 - rho)) / ((1.0 - rho) * mpl);
    (tau_max / z, tau_max)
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
    /// In test and debug builds, on maps of at most [`eager::TWIN_CELLS`] cells: every edge
    /// as the plain eager update makes it, compared with what is read after every update.
    #[cfg(any(test, debug_assertions))]
    twin: Option<eager::EagerTwin>,
}

/// The eight edges out of one cell, as a move reads them.
pub type CellEdges = [f64; 8];

/// How many values the τ^α table holds for `edges` edges: none with α = 1, where τ is read
/// directly.
fn tau_alpha_len(alpha: f64, edges: usize) -> usize {
    if alpha == 1.0 { 0 } else { edges }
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
            #[cfg(any(test, debug_assertions))]
            twin: None,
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
        #[cfg(any(test, debug_assertions))]
        {
            self.twin = eager::EagerTwin::of(self);
        }
    }

    /// The pheromone of an edited map (a live edit): every edge a move may take both before
    /// and after keeps its τ as of now, an edge into a new obstacle drops (0: no move takes
    /// it), and an edge new to the map (into or out of a cell freed) starts at its initial
    /// τ. The bounds in force stay in force. Every edge is stored: `old`'s lazy record of
    /// past updates does not carry over.
    pub fn carried_over(
        old: &Pheromone,
        grid: &Grid,
        nb: &Neighbourhood,
        ends: (Pos, Pos),
        nonuniform: bool,
    ) -> Pheromone {
        let mut p = Pheromone::build(grid, nb, ends, nonuniform, old.alpha, true);
        for cell in 0..p.masks.len().min(old.masks.len()) {
            let kept = p.masks[cell] & old.masks[cell];
            if kept == 0 {
                continue;
            }
            let edges = old.current(cell);
            let tau = &mut p.tau.get_mut()[cell * 8..cell * 8 + 8];
            for (d, (t, &e)) in tau.iter_mut().zip(&edges).enumerate() {
                if kept & (1 << d) != 0 {
                    *t = e;
                }
            }
            p.refresh_alpha(cell);
        }
        p.limits = old.limits;
        #[cfg(any(test, debug_assertions))]
        {
            p.twin = eager::EagerTwin::of(&p);
        }
        p
    }

    /// Whether some cells' initial τ is not stored yet (see [`Pheromone::store_initial`]).
    pub fn unstored(&self) -> bool {
        self.unstored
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

    /// The stored τ^α of every edge: τ itself when α = 1.
    #[inline(always)]
    pub(super) fn stored_alpha(&self) -> &[f64] {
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

    /// One update after an iteration (Eq. 4–5, 12): every edge evaporates by `rho`, the
    /// edges of each path of `deposits` (cells in order, with its amount Q/L) receive the
    /// amount, in that order, and with `bounds` = (τ_min, τ_max) every allowed edge is then
    /// clamped. `eager`: made on every edge now ([`eager`]); otherwise now on the deposited
    /// cells and on the others when they are read ([`lazy`]). Either way the values read
    /// afterwards are those of [`eager::evaporate_deposit_clamp`].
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
            self.update_eagerly(nb, keep, deposits, bounds);
        } else {
            self.update_lazily(nb, keep, deposits, bounds);
        }
        if let Some(bounds) = bounds {
            self.limits = Some(bounds);
        }
        #[cfg(any(test, debug_assertions))]
        if let Some(mut twin) = self.twin.take() {
            twin.check(self, nb, keep, deposits, bounds);
            self.twin = Some(twin);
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
    fn eq13_bounds_by_hand() {
        // ρ = 0.2, mpl = 28.627417 (A* on the paper's map): τ_max = 260 / (0.8·28.627417).
        let (lo, hi) = bounds(0.2, 28.627417, 400.0);
        assert!((hi - 11.352_753).abs() < 1e-5, "{hi}");
        assert!((lo - 11.352_753 / 400.0).abs() < 1e-7);
        // ρ = 0.5, mpl = 10: (100 + 100) / (0.5·10) = 40.
        assert_eq!(bounds(0.5, 10.0, 400.0), (0.1, 40.0));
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
}

//! Pheromone on directed edges (cell, one of 8 directions): initialisation, uniform or
//! non-uniform (Eq. 11), evaporation and deposit (Eq. 4–5), and the max–min bounds
//! (Eq. 12–13). A cache of τ^α is kept beside τ so the ants' walk needs no `powf`.

use super::heuristic::pow;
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
    let d_st = euclidean(start, target);
    let denom = euclidean(start, j) + euclidean(j, target);
    if denom == 0.0 { C0 } else { d_st / denom * C0 }
}

#[derive(Clone, Debug)]
pub struct Pheromone {
    /// τ per edge, index `cell·8 + direction`; 0 on edges that no move may take.
    tau: Vec<f64>,
    /// τ^α per edge, refreshed after every change of τ or α.
    tau_alpha: Vec<f64>,
    alpha: f64,
    /// The bounds in force, once an iteration has set them.
    limits: Option<(f64, f64)>,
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
        // The initial τ of an edge depends only on the cell it enters: once per cell.
        let into: Vec<f64> = if nonuniform {
            (0..grid.len())
                .map(|j| nonuniform_initial(start, target, grid.pos(j)))
                .collect()
        } else {
            Vec::new()
        };
        let mut tau = vec![0.0; grid.len() * 8];
        for (i, edges) in tau.chunks_exact_mut(8).enumerate() {
            let mut dirs = nb.mask(i);
            while dirs != 0 {
                let d = dirs.trailing_zeros() as usize;
                dirs &= dirs - 1;
                edges[d] = if nonuniform {
                    into[nb.neighbour(i, d)]
                } else {
                    C0
                };
            }
        }
        let mut p = Pheromone {
            tau_alpha: Vec::new(),
            tau,
            alpha,
            limits: None,
        };
        p.refresh_alpha();
        p
    }

    #[inline]
    pub fn tau(&self, cell: CellIndex, dir: usize) -> f64 {
        self.tau[cell * 8 + dir]
    }

    #[inline]
    pub fn tau_alpha(&self, cell: CellIndex, dir: usize) -> f64 {
        // With α = 1 (the paper's default) τ^α is τ: no cache to keep up to date.
        if self.alpha == 1.0 {
            self.tau[cell * 8 + dir]
        } else {
            self.tau_alpha[cell * 8 + dir]
        }
    }

    /// τ^α of every edge, index `cell·8 + direction` (τ itself when α = 1).
    #[inline]
    pub fn tau_alpha_edges(&self) -> &[f64] {
        if self.alpha == 1.0 {
            &self.tau
        } else {
            &self.tau_alpha
        }
    }

    /// All edges, index `cell·8 + direction`.
    pub fn edges(&self) -> &[f64] {
        &self.tau
    }

    /// (τ_min, τ_max) in force, if the bounds have been set.
    pub fn limits(&self) -> Option<(f64, f64)> {
        self.limits
    }

    /// Changes α (a live parameter) and refreshes the τ^α cache.
    pub fn set_alpha(&mut self, alpha: f64) {
        if alpha != self.alpha {
            self.alpha = alpha;
            self.refresh_alpha();
        }
    }

    fn refresh_alpha(&mut self) {
        let a = self.alpha;
        self.tau_alpha.clear();
        if a != 1.0 {
            self.tau_alpha.extend(self.tau.iter().map(|&t| pow(t, a)));
        }
    }

    /// Eq. 4's first term: τ ← (1 − ρ)·τ on every edge.
    pub fn evaporate(&mut self, rho: f64) {
        let keep = 1.0 - rho;
        for t in &mut self.tau {
            *t *= keep;
        }
    }

    /// Eq. 5: adds Q/L to every edge of `path` (cells in order).
    pub fn deposit(&mut self, nb: &Neighbourhood, path: &[CellIndex], amount: f64) {
        for w in path.windows(2) {
            // Only allowed moves are searched: on maps one or two cells wide, index offsets
            // of different directions coincide.
            if let Some((d, _)) = nb.moves(w[0]).find(|&(_, j)| j == w[1]) {
                self.tau[w[0] * 8 + d] += amount;
            }
        }
    }

    /// Eq. 12: clamps every allowed edge into [τ_min, τ_max] and remembers the bounds.
    pub fn clamp(&mut self, nb: &Neighbourhood, tau_min: f64, tau_max: f64) {
        self.limits = Some((tau_min, tau_max));
        for (i, edges) in self.tau.chunks_exact_mut(8).enumerate() {
            match nb.mask(i) {
                0 => {}
                // Every move allowed (most cells of an open map): eight clamps in a row,
                // which the compiler turns into vector instructions.
                0xFF => {
                    for t in edges {
                        *t = t.clamp(tau_min, tau_max);
                    }
                }
                mask => {
                    for (d, t) in edges.iter_mut().enumerate() {
                        if mask & (1 << d) != 0 {
                            *t = t.clamp(tau_min, tau_max);
                        }
                    }
                }
            }
        }
    }

    /// Re-applies the bounds in force (when no ant succeeded, Eq. 13 keeps the last ones).
    pub fn clamp_again(&mut self, nb: &Neighbourhood) {
        if let Some((lo, hi)) = self.limits {
            self.clamp(nb, lo, hi);
        }
    }

    /// Call after evaporation, deposit and clamping: brings the τ^α cache up to date.
    pub fn finish_update(&mut self) {
        self.refresh_alpha();
    }

    /// Per cell, the largest τ on an edge entering it (what the pheromone overlay shows).
    pub fn cell_max(&self, nb: &Neighbourhood) -> Vec<f64> {
        let mut out = vec![0.0f64; self.tau.len() / 8];
        for i in 0..out.len() {
            for (d, j) in nb.moves(i) {
                out[j] = out[j].max(self.tau[i * 8 + d]);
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
    fn eq11_initial_at_hand_computed_cells() {
        let (s, t) = (Pos::new(0, 0), Pos::new(19, 19));
        // On the S–T diagonal the sum of distances is d_ST: τ = C(0) = 1.
        assert!((nonuniform_initial(s, t, Pos::new(7, 7)) - 1.0).abs() < 1e-12);
        // Corner (0,19): d_Sj = 19, d_jT = 19, d_ST = 19√2 → τ = √2/2.
        assert!((nonuniform_initial(s, t, Pos::new(0, 19)) - 0.5f64.sqrt()).abs() < 1e-12);
        // (0,1): 26.870058 / (1 + 26.172505) = 0.988869.
        assert!((nonuniform_initial(s, t, Pos::new(0, 1)) - 0.988_869).abs() < 1e-6);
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
        let mut p = Pheromone::new(&g, &nb, Pos::new(0, 0), Pos::new(0, 2), false, 2.0);
        p.evaporate(0.2);
        p.deposit(&nb, &[0, 1, 2], 0.5);
        p.finish_update();
        assert!((p.tau(0, 0) - 1.3).abs() < 1e-12);
        assert!((p.tau_alpha(0, 0) - 1.69).abs() < 1e-12);
        assert!(
            (p.tau(1, 4) - 0.8).abs() < 1e-12,
            "edge 1→0 only evaporates"
        );
        p.clamp(&nb, 0.9, 1.2);
        assert_eq!(p.tau(0, 0), 1.2);
        assert_eq!(p.tau(1, 4), 0.9);
        assert_eq!(p.tau(0, 4), 0.0, "edges off the map stay 0");
        let cells = p.cell_max(&nb);
        assert_eq!(cells[1], 1.2);
    }
}

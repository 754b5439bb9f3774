//! The update as Eq. 4, 5 and 12 state it, on every edge at once: the way the colony
//! updates when its ants walked through most of the map, and the reference the lazy update
//! ([`super::lazy`]) is held to.

use super::Pheromone;
use crate::grid::{CellIndex, Neighbourhood};

/// Eq. 4–5 and 12 on every edge (`tau`, index `cell·8 + direction`; `masks`, the moves each
/// cell allows): every edge keeps `keep` = 1 − ρ of its pheromone, each edge of each path of
/// `deposits` (its cells in order, with its amount Q/L) receives the amount, path after
/// path, and with `bounds` = (τ_min, τ_max) every allowed edge is then clamped to them.
pub fn evaporate_deposit_clamp(
    tau: &mut [f64],
    masks: &[u8],
    nb: &Neighbourhood,
    keep: f64,
    deposits: &[(&[CellIndex], f64)],
    bounds: Option<(f64, f64)>,
) {
    for t in tau.iter_mut() {
        *t *= keep;
    }
    for &(path, amount) in deposits {
        for w in path.windows(2) {
            if let Some(d) = direction(nb, w[0], w[1]) {
                tau[w[0] * 8 + d] += amount;
            }
        }
    }
    if let Some((lo, hi)) = bounds {
        for (cell, &mask) in masks.iter().enumerate() {
            clamp_allowed(&mut tau[cell * 8..cell * 8 + 8], mask, lo, hi);
        }
    }
}

/// The direction of the step from `from` to `to`, if it is an allowed move. Only allowed
/// moves are searched: on maps one or two cells wide, the index offsets of different
/// directions coincide.
pub(super) fn direction(nb: &Neighbourhood, from: CellIndex, to: CellIndex) -> Option<usize> {
    nb.moves(from).find(|&(_, j)| j == to).map(|(d, _)| d)
}

/// Eq. 12 on the edges of `mask` among a cell's eight.
#[inline(always)]
pub(super) fn clamp_allowed(edges: &mut [f64], mask: u8, lo: f64, hi: f64) {
    match mask {
        0 => {}
        // Every move allowed (most cells of an open map): eight clamps in a row, which the
        // compiler turns into vector instructions.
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

impl Pheromone {
    /// [`Pheromone::update`] on every edge now: the stored cells first brought up to date,
    /// then [`evaporate_deposit_clamp`].
    pub(super) fn update_eagerly(
        &mut self,
        nb: &Neighbourhood,
        keep: f64,
        deposits: &[(&[CellIndex], f64)],
        bounds: Option<(f64, f64)>,
    ) {
        self.settle_all();
        evaporate_deposit_clamp(self.tau.get_mut(), &self.masks, nb, keep, deposits, bounds);
        self.record(keep, bounds);
        self.all_current = true;
        self.refresh_alpha_all();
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
}

/// Maps of at most this many cells carry the twin in test and debug builds: its check reads
/// every edge after every update.
#[cfg(any(test, debug_assertions))]
pub const TWIN_CELLS: usize = 4096;

/// Every edge as the eager update makes it, kept beside a [`Pheromone`] in test and debug
/// builds and compared after every update with what the pheromone reads (the lazy update's
/// invariant, [`super::lazy`]).
#[cfg(any(test, debug_assertions))]
#[derive(Clone, Debug)]
pub struct EagerTwin {
    tau: Vec<f64>,
}

#[cfg(any(test, debug_assertions))]
impl EagerTwin {
    /// The twin of `pheromone` as it is now, if its map is small enough.
    pub(super) fn of(pheromone: &Pheromone) -> Option<EagerTwin> {
        (pheromone.masks.len() <= TWIN_CELLS).then(|| EagerTwin {
            tau: pheromone.edges(),
        })
    }

    /// Makes the update on the twin and checks that `pheromone`, updated the same way,
    /// reads the twin's values on every edge.
    pub(super) fn check(
        &mut self,
        pheromone: &Pheromone,
        nb: &Neighbourhood,
        keep: f64,
        deposits: &[(&[CellIndex], f64)],
        bounds: Option<(f64, f64)>,
    ) {
        evaporate_deposit_clamp(&mut self.tau, &pheromone.masks, nb, keep, deposits, bounds);
        let read = pheromone.edges();
        if let Some(e) = (0..read.len()).find(|&e| read[e].to_bits() != self.tau[e].to_bits()) {
            panic!(
                "update {}: edge {e} (cell {}, direction {}) reads {}, the eager update holds {}",
                pheromone.updates.len(),
                e / 8,
                e % 8,
                read[e],
                self.tau[e]
            );
        }
    }
}

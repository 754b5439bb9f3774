//! The update policy, in one place: when the colony's lazily kept tables are brought up to
//! date — the pheromone update made on every edge or lazily ([`super::pheromone`]), the
//! initial τ stored in one pass or cell by cell as read, the η table completed, the cells
//! the ants read settled. None of it changes a value read (the tests run each choice
//! against its alternatives, and the lazy update is checked against the eager one); it
//! decides only where the work goes. What each choice buys is measured by the `shortcuts`
//! group of `benches/colony.rs`.

use super::heuristic::Heuristic;
use super::pheromone::Pheromone;
use super::walk::Ant;
use crate::grid::{CellIndex, Neighbourhood};
use std::sync::atomic::{AtomicBool, Ordering};

/// What the policy reads besides the tables: the forced choice, if any, and whether the
/// whole pheromone map is being looked at.
#[derive(Clone, Debug, Default)]
pub(super) struct Upkeep {
    /// Every pheromone update eager (`Some(true)`) or lazy (`Some(false)`), for tests and
    /// benchmarks; `None`: chosen per update.
    pub(super) forced: Option<bool>,
    views: WholeMapViews,
}

/// One iteration's pheromone update, as Eq. 4–5 and 12 give it.
pub(super) struct Update<'a> {
    pub(super) rho: f64,
    pub(super) deposits: &'a [(&'a [CellIndex], f64)],
    /// (τ_min, τ_max) to clamp every edge to, with `pheromone_bounds`.
    pub(super) bounds: Option<(f64, f64)>,
}

/// How much the iteration's ants walked, and what is left of the run.
#[derive(Clone, Copy)]
pub(super) struct Work {
    /// Moves of the iteration's ants.
    pub(super) walked: u64,
    /// Iterations left after this one.
    pub(super) remaining: u64,
    /// Cells of the map.
    pub(super) cells: usize,
}

impl Upkeep {
    /// From now on every update keeps the whole map up to date: the caller looks at all of
    /// it (the pheromone overlay), and is likely to again.
    pub(super) fn want_all(&self) {
        self.views.0.store(true, Ordering::Relaxed);
    }

    /// Whether the update is made on every edge now: when the ants walked through more
    /// cells than the map has (an eager update then costs less than catching the cells up
    /// one by one as they are read), or when the whole map is being looked at.
    fn eager(&self, work: Work) -> bool {
        self.forced
            .unwrap_or(self.views.0.load(Ordering::Relaxed) || work.walked >= work.cells as u64)
    }

    /// The end of an iteration's pheromone (Eq. 4–5, 12) and what comes with it. After a
    /// lazy update, the cells the ants read on their paths are settled now: they are likely
    /// read again in the next iteration, and settling once saves catching up at each read.
    pub(super) fn update(
        &self,
        (pheromone, heuristic): (&mut Pheromone, &mut Heuristic),
        nb: &Neighbourhood,
        update: Update<'_>,
        ants: &[Ant],
        work: Work,
    ) {
        let eager = self.eager(work);
        if work.walked.saturating_mul(work.remaining) >= 16 * work.cells as u64 {
            // The iterations left are expected to read η' many times over the map: the
            // whole table, so that the walks read it without the test of a table filled on
            // first read (η' of a cell costs about as much as sixteen such tests).
            heuristic.fill_all();
        }
        pheromone.update(nb, update.rho, update.deposits, update.bounds, eager);
        if !eager {
            after_ants(pheromone, work);
            pheromone.settle_read(ants.iter().flat_map(|a| a.path().iter().copied()));
        }
    }
}

/// Between ants and at the end of an iteration: once the iteration's ants have walked a
/// quarter of the map's cells, the initial τ of every cell not yet stored in one pass (from
/// then on the ants are likely to read much of the map, where computing each cell's as it
/// is read costs more than the pass). The values do not depend on when.
pub(super) fn after_ants(pheromone: &mut Pheromone, work: Work) {
    if work.walked.saturating_mul(4) >= work.cells as u64 {
        pheromone.store_initial();
    }
}

/// Set once a caller has looked at the whole pheromone map through a shared reference (a
/// flag that a `&Colony` can set and that clones with the colony).
#[derive(Debug, Default)]
struct WholeMapViews(AtomicBool);

impl Clone for WholeMapViews {
    fn clone(&self) -> Self {
        WholeMapViews(AtomicBool::new(self.0.load(Ordering::Relaxed)))
    }
}

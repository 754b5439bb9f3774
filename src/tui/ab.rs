//! A/B: a reference colony **A** run beside the live one **B**. One key pins the live
//! settings and seed as A; from then on both colonies step in lockstep on the same map and
//! seed — A with the pinned settings, B (the app's own colony, the one every tuning key
//! changes) with the live ones. Pinning again makes B the new A; another key drops A.
//!
//! Lockstep: A follows B and is never ahead of it. When B finishes iteration k, A finishes
//! its iteration k; while B walks an iteration ant by ant or move by move, A walks its own
//! ants in proportion (ants finished / M of each), so a frame's stepping budget is shared
//! by both colonies (the stepping code times both together) and the per-iteration curves
//! and statistics always compare the same iteration. A stops at B's iteration count when
//! B's K is smaller, and at its own K when it is larger.
//!
//! What keeps them consistent: every restart of B restarts A with the same seed (`r`, `R`
//! with the new seed, a switch, option or variant key, a preset reload that changes a
//! switch, pinning itself), and every rebuild of B on a changed map (an edit, the map
//! picker, a reload from disk) rebuilds A on the same map. Numbers changed live (keys, a
//! reloaded preset) change B only.

use super::app::App;
use crate::colony::{Colony, Config, Grain, registry};

/// What the map panel shows while a reference is pinned.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MapView {
    /// The live colony B (as without a reference).
    #[default]
    B,
    /// The reference colony A: its best path, ants, heat.
    A,
    /// Where the two best paths differ: cells on A's only, on B's only, on both.
    Diff,
}

impl MapView {
    fn next(self) -> MapView {
        match self {
            MapView::B => MapView::A,
            MapView::A => MapView::Diff,
            MapView::Diff => MapView::B,
        }
    }

    /// How the map's title and the messages name it.
    pub fn label(self) -> &'static str {
        match self {
            MapView::B => "B (live)",
            MapView::A => "A (ref)",
            MapView::Diff => "A vs B",
        }
    }
}

/// How many seeds a verdict runs unless told otherwise.
pub const DEFAULT_SEEDS: usize = 20;

/// The A/B state of the workbench.
#[derive(Debug)]
pub struct Ab {
    /// The reference colony A, when one is pinned.
    pub reference: Option<Colony>,
    pub view: MapView,
    /// Seeds a verdict runs (seed, seed + 1, …).
    pub seeds: usize,
    /// The last verdict that finished.
    pub verdict: Option<super::verdict::VerdictResult>,
}

impl Default for Ab {
    fn default() -> Self {
        Ab {
            reference: None,
            view: MapView::B,
            seeds: DEFAULT_SEEDS,
            verdict: None,
        }
    }
}

/// How far a colony is: iterations finished, and ants finished in the one under way.
fn progress(c: &Colony) -> (usize, usize) {
    if c.in_iteration() {
        let ants = c.ants().len();
        (c.iterations_done(), c.current_ant().unwrap_or(ants))
    } else {
        (c.iterations_done(), 0)
    }
}

/// Where A may be when B is where it is: the same iteration, and in the iteration under
/// way the same share of its `a_ants` ants as B has finished of its own.
fn target_for(b: &Colony, a_ants: usize) -> (usize, usize) {
    let (k, done) = progress(b);
    let b_ants = b.ants().len().max(1);
    (k, done * a_ants / b_ants)
}

/// Steps `a` until it is where `b` is ([`target_for`]), never past it.
fn catch_up(a: &mut Colony, b: &Colony) {
    while !a.is_finished() {
        let a_ants = if a.in_iteration() {
            a.ants().len()
        } else {
            a.config().params.ants
        };
        let want = target_for(b, a_ants);
        let at = progress(a);
        if at >= want {
            break;
        }
        // A whole iteration at once (on every thread) when A is an iteration behind.
        a.step(if at.0 < want.0 {
            Grain::Iteration
        } else {
            Grain::Ant
        });
    }
}

impl App {
    /// The reference colony A, when one is pinned.
    pub fn reference(&self) -> Option<&Colony> {
        self.ab.reference.as_ref()
    }

    /// A's settings, when one is pinned.
    pub fn reference_config(&self) -> Option<&Config> {
        self.reference().map(Colony::config)
    }

    /// What the map panel shows (always B without a reference).
    pub fn map_view(&self) -> MapView {
        if self.ab.reference.is_some() {
            self.ab.view
        } else {
            MapView::B
        }
    }

    /// The colony the map panel draws: A when it shows A, else B.
    pub fn map_colony(&self) -> &Colony {
        match (self.map_view(), self.reference()) {
            (MapView::A, Some(a)) => a,
            _ => &self.colony,
        }
    }

    /// `config` in words: the loaded preset's label, with the values that differ from it
    /// (`msaaco`, `msaaco with a 3, rho 0.3`).
    pub fn config_label(&self, config: &Config) -> String {
        let changes = changes(&self.preset_config, config);
        if changes.is_empty() {
            self.preset_label()
        } else {
            format!("{} with {changes}", self.preset_label())
        }
    }

    /// Pins the live settings and seed as A (again: B becomes the new A);
    /// both colonies restart together from iteration 1 with the same seed.
    pub(crate) fn pin_reference(&mut self) {
        self.sync();
        let again = self.ab.reference.is_some();
        let seed = self.colony.seed();
        let config = self.colony.config().clone();
        let a = match Colony::new(&self.map.grid, self.start, self.target, config, seed) {
            Ok(a) => a,
            Err(e) => {
                self.ui.warn(format!("cannot pin a reference: {e}"));
                return;
            }
        };
        let label = self.config_label(a.config());
        self.ab.reference = Some(a);
        let what = if again {
            format!("B is the new reference A = {label}; both restarted")
        } else {
            format!(
                "pinned A = {label}; changes now go to B, both restarted ({} map view, {} verdict, {} drops A)",
                self.key(super::Command::CycleMapView),
                self.key(super::Command::Verdict),
                self.key(super::Command::DropReference)
            )
        };
        self.restart(seed, &what);
    }

    /// Forgets A: one colony again (B runs on undisturbed).
    pub(crate) fn drop_reference(&mut self) {
        if self.ab.reference.take().is_none() {
            self.say_no_reference();
            return;
        }
        self.ab.view = MapView::B;
        self.ui.say(format!(
            "dropped the reference A; B runs on alone ({} pins again)",
            self.key(super::Command::PinReference)
        ));
    }

    /// The map shows B, then A, then where their best paths differ.
    pub(crate) fn cycle_map_view(&mut self) {
        if self.ab.reference.is_none() {
            self.say_no_reference();
            return;
        }
        self.ab.view = self.ab.view.next();
        let what = match self.ab.view {
            MapView::B => "B, the live colony",
            MapView::A => "A, the reference",
            MapView::Diff => "where the best paths differ: a on A's only, b on B's only, ● on both",
        };
        self.ui.say(format!(
            "the map shows {what} ({} next)",
            self.key(super::Command::CycleMapView)
        ));
    }

    fn say_no_reference(&mut self) {
        self.ui.warn(format!(
            "no reference A is pinned: {} pins the live settings and seed as A",
            self.key(super::Command::PinReference)
        ));
    }

    /// After B stepped: A catches up with it (see the module's lockstep rule).
    pub(crate) fn follow_reference(&mut self) {
        if let Some(a) = self.ab.reference.as_mut() {
            catch_up(a, &self.colony);
        }
    }

    /// B restarted with `seed`: so does A.
    pub(crate) fn restart_reference(&mut self, seed: u64) {
        if let Some(a) = self.ab.reference.as_mut() {
            a.restart(seed);
        }
    }

    /// B was rebuilt on a changed map: A is rebuilt on the same map with B's seed.
    pub(crate) fn rebuild_reference(&mut self) {
        let Some(a) = self.ab.reference.as_ref() else {
            return;
        };
        let config = a.config().clone();
        match Colony::new(
            &self.map.grid,
            self.start,
            self.target,
            config,
            self.colony.seed(),
        ) {
            Ok(a) => self.ab.reference = Some(a),
            Err(e) => {
                self.ab.reference = None;
                self.ui.warn(format!(
                    "the reference A was dropped: cannot run it here: {e}"
                ));
            }
        }
    }
}

/// The values of `to` that differ from `from`, as `a 3, rho 0.3`.
pub(crate) fn changes(from: &Config, to: &Config) -> String {
    registry::differences(from, to)
        .into_iter()
        .map(|(p, _, new)| format!("{} {new}", p.name))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn colony(ants: usize, seed: u64) -> Colony {
        let problem = crate::grid::Problem::bundled();
        let mut config = Config::default();
        config.params.ants = ants;
        config.params.iterations = 6;
        Colony::new(problem.grid(), problem.start, problem.target, config, seed).unwrap()
    }

    #[test]
    fn a_follows_b_ant_for_ant_and_never_passes_it() {
        let (mut a, mut b) = (colony(10, 3), colony(5, 3));
        // B one ant into iteration 1 (of 5 ants): A has 2 of its 10.
        b.step(Grain::Ant);
        catch_up(&mut a, &b);
        assert_eq!(progress(&a), (0, 2));
        // Moves of B that finish no ant move A no further.
        b.step(Grain::Move);
        catch_up(&mut a, &b);
        assert_eq!(progress(&a), (0, 2));
        // B ends the iteration: so does A.
        b.step(Grain::Iteration);
        catch_up(&mut a, &b);
        assert_eq!(progress(&a), (1, 0));
        // To the end: A at B's iteration, and its run is the run of its own settings.
        while b.step(Grain::Iteration) {
            catch_up(&mut a, &b);
            assert_eq!(a.iterations_done(), b.iterations_done());
        }
        let alone = colony(10, 3).run();
        assert_eq!(a.result().best_length, alone.best_length);
        assert_eq!(a.best().map(|p| p.cells.clone()), {
            let mut c = colony(10, 3);
            c.run();
            c.best().map(|p| p.cells.clone())
        });
    }
}

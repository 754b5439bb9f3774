//! A/B: a reference colony **A** run beside the live one **B**. One key pins the live
//! settings and seed as A; from then on both colonies step in lockstep on the same map and
//! seed — A with the pinned settings, B (the bench's own colony, the one every tuning key
//! changes) with the live ones. Pinning again makes B the new A; another key drops A.
//!
//! Lockstep: A follows B and is never ahead of it. When B finishes iteration k, A finishes
//! its iteration k; while B walks an iteration ant by ant or move by move, A walks its own
//! ants in proportion (ants finished / M of each), so a frame's stepping budget is shared
//! by both colonies (the bench times both together) and the per-iteration curves and
//! statistics always compare the same iteration. A stops at B's iteration count when B's
//! K is smaller, and at its own K when it is larger.
//!
//! What keeps them consistent: every restart of B restarts A with the same seed, and every
//! rebuild of B on a changed map rebuilds A on the same map (the bench sees to both).
//! Numbers changed live change B only.
//!
//! And the verdict: B against A over many seeds without leaving the workbench, run by a
//! background job ([`super::verdict`]). Without a pinned reference, A is the loaded
//! preset: the verdict then says whether the live changes beat the preset. A verdict is a
//! pure function of its inputs, so the key shows the last one again while they have not
//! changed.

use super::verdict::{self, VerdictInputs, VerdictResult};
use crate::colony::{Colony, Config, Grain};
use crate::tui::action::Command;
use crate::tui::ctx::Ctx;
use crate::tui::jobs::JobResult;
use crate::tui::mode::{Mode, PromptKind};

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
/// Most seeds a verdict may run (a typo must not start a day-long job).
pub const MAX_SEEDS: usize = 10_000;
/// What the status line calls the verdict's job.
pub const VERDICT_JOB: &str = "verdict runs";

/// The reference A, the map view, and the verdict.
#[derive(Debug)]
pub struct Reference {
    /// The reference colony A, when one is pinned.
    colony: Option<Colony>,
    view: MapView,
    /// Seeds a verdict runs (seed, seed + 1, …).
    seeds: usize,
    /// The last verdict that finished.
    verdict: Option<VerdictResult>,
}

impl Default for Reference {
    fn default() -> Self {
        Reference {
            colony: None,
            view: MapView::B,
            seeds: DEFAULT_SEEDS,
            verdict: None,
        }
    }
}

impl Reference {
    /// The reference colony A, when one is pinned.
    pub fn colony(&self) -> Option<&Colony> {
        self.colony.as_ref()
    }

    /// A's settings, when one is pinned.
    pub fn config(&self) -> Option<&Config> {
        self.colony().map(Colony::config)
    }

    /// What the map panel shows (always B without a reference).
    pub fn map_view(&self) -> MapView {
        if self.colony.is_some() {
            self.view
        } else {
            MapView::B
        }
    }

    /// The colony the map panel draws: A when it shows A, else `b`.
    pub fn shown<'a>(&'a self, b: &'a Colony) -> &'a Colony {
        match (self.map_view(), self.colony()) {
            (MapView::A, Some(a)) => a,
            _ => b,
        }
    }

    /// Pins `a` as the reference (true when it replaced one).
    pub fn pin(&mut self, a: Colony) -> bool {
        self.colony.replace(a).is_some()
    }

    /// Forgets A: one colony again (B runs on undisturbed).
    pub fn drop_reference(&mut self, cx: &mut Ctx) {
        if self.colony.take().is_none() {
            say_no_reference(cx);
            return;
        }
        self.view = MapView::B;
        cx.say(format!(
            "dropped the reference A; B runs on alone ({} pins again)",
            cx.key(Command::PinReference)
        ));
    }

    /// The map shows B, then A, then where their best paths differ.
    pub fn cycle_view(&mut self, cx: &mut Ctx) {
        if self.colony.is_none() {
            say_no_reference(cx);
            return;
        }
        self.view = self.view.next();
        let what = match self.view {
            MapView::B => "B, the live colony",
            MapView::A => "A, the reference",
            MapView::Diff => "where the best paths differ: a on A's only, b on B's only, ● on both",
        };
        cx.say(format!(
            "the map shows {what} ({} next)",
            cx.key(Command::CycleMapView)
        ));
    }

    /// After B stepped: A catches up with it (see the module's lockstep rule).
    pub fn follow(&mut self, b: &Colony) {
        if let Some(a) = self.colony.as_mut() {
            catch_up(a, b);
        }
    }

    /// B went back (or forward) in its run: A is `a`, replayed beside it (unless A was
    /// dropped meanwhile).
    pub fn travelled(&mut self, a: Colony) {
        if self.colony.is_some() {
            self.colony = Some(a);
        }
    }

    /// B restarted with `seed`: so does A.
    pub fn restart(&mut self, seed: u64) {
        if let Some(a) = self.colony.as_mut() {
            a.restart(seed);
        }
    }

    /// B was rebuilt on a changed map: A is what the rebuild made of it (`None`: none is
    /// pinned) — for a `live` edit, a colony that takes A's run over — or dropped when it
    /// cannot run there.
    pub fn install(&mut self, a: Option<Result<Colony, String>>, live: bool, cx: &mut Ctx) {
        match a {
            Some(Ok(mut a)) if self.colony.is_some() => {
                if let (true, Some(old)) = (live, self.colony.take()) {
                    a.continue_run(old);
                }
                self.colony = Some(a);
            }
            Some(Err(e)) if self.colony.is_some() => {
                self.colony = None;
                self.view = MapView::B;
                cx.warn(format!(
                    "the reference A was dropped: cannot run it here: {e}"
                ));
            }
            _ => {}
        }
    }

    /// A, to make a change of the run to it too.
    pub fn colony_mut(&mut self) -> Option<&mut Colony> {
        self.colony.as_mut()
    }

    // ----- the verdict ----------------------------------------------------------------

    /// Seeds a verdict runs.
    pub fn seeds(&self) -> usize {
        self.seeds
    }

    /// The last verdict that finished.
    pub fn last_verdict(&self) -> Option<&VerdictResult> {
        self.verdict.as_ref()
    }

    /// The verdict key: shows the last verdict again when `inputs` are what it compared,
    /// else runs a new one on `problem` in the background.
    pub fn verdict(
        &mut self,
        inputs: VerdictInputs,
        problem: impl FnOnce() -> crate::experiment::Problem,
        cx: &mut Ctx,
    ) {
        if inputs.a == inputs.b {
            let what = if inputs.pinned {
                "B's values are A's".to_string()
            } else {
                format!(
                    "no reference is pinned and the live values are the preset's ({} pins one)",
                    cx.key(Command::PinReference)
                )
            };
            cx.warn(format!("nothing to compare: {what}; change a value first"));
            return;
        }
        if self.verdict.as_ref().is_some_and(|v| v.inputs == inputs) {
            cx.show_verdict();
            return;
        }
        let problem = problem();
        let (runs, seed) = (inputs.runs, inputs.seed);
        cx.say(format!(
            "verdict: {runs} seeds ({seed}–{}) of A and of B in the background; keys keep working, {} cancels",
            seed.wrapping_add(runs as u64 - 1),
            cx.key(Command::Cancel)
        ));
        cx.spawn(VERDICT_JOB, move |ctx| {
            let progress = |done, total| ctx.progress(done, total);
            match verdict::run_alone(&problem, inputs, ctx.cancel_flag(), &progress) {
                Ok(Some(v)) if !ctx.cancelled() => JobResult::Verdict(Box::new(v)),
                Ok(_) => JobResult::Cancelled,
                Err(why) => JobResult::Failed(why),
            }
        });
    }

    /// The job's verdict came: kept, shown when nothing else is open, said in a line.
    pub fn verdict_finished(&mut self, v: VerdictResult, cx: &mut Ctx) {
        let sentence = v.verdict.sentence.clone();
        let seconds = v.seconds;
        self.verdict = Some(v);
        if *cx.mode() == Mode::Normal {
            cx.show_verdict();
        }
        cx.say(format!(
            "verdict in {seconds:.1} s: {sentence} ({} shows the table)",
            cx.key(Command::Verdict)
        ));
    }

    /// Asks how many seeds the verdict runs.
    pub fn ask_seeds(&self, cx: &mut Ctx) {
        cx.open_prompt(PromptKind::VerdictSeeds, &self.seeds.to_string());
    }

    pub fn set_seeds(&mut self, text: &str, cx: &mut Ctx) {
        match text.parse::<usize>() {
            Ok(n) if (2..=MAX_SEEDS).contains(&n) => {
                self.seeds = n;
                cx.say(format!(
                    "the verdict runs {n} seeds of A and of B ({} runs it)",
                    cx.key(Command::Verdict)
                ));
            }
            _ => cx.warn(format!(
                "refused: verdict seeds must be a whole number from 2 to {MAX_SEEDS}, got {text:?} (kept {})",
                self.seeds
            )),
        }
    }
}

fn say_no_reference(cx: &mut Ctx) {
    cx.warn(format!(
        "no reference A is pinned: {} pins the live settings and seed as A",
        cx.key(Command::PinReference)
    ));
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
pub(super) fn catch_up(a: &mut Colony, b: &Colony) {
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

//! The bench: the live colony **B** and what runs and is recorded beside it — the
//! reference **A** ([`Reference`], stepped in lockstep), the tuning log ([`Log`]), the
//! deaths counted per cell, and the pace of the colony's work. Every change of B goes
//! through here, so A and the log always follow: a restart restarts A with the same seed
//! and is logged, a rebuild on a changed map rebuilds A, a live change is logged where in
//! the run it applied.
//!
//! Stepping: single steps on a key, and a per-frame time budget while running, so a frame
//! never waits long for the colony (a 200×200 map with M = 100 included). Every step goes
//! through [`Bench::step`], which lets A catch up, counts where the ants of each finished
//! iteration died, and calls back after each iteration that ends.

use super::log::Log;
use super::preset::LoadedPreset;
use super::rebuild::{Rebuilt, Work};
use super::reference::Reference;
use super::timeline::{self, Goal, Origin, Replayed};
pub use super::timeline::{Deaths, Visits};
use super::travel::Travel;
use super::workspace::Workspace;
use crate::colony::registry::{self, Value};
use crate::colony::{Colony, ColonyError, Config, Grain};
use crate::tui::action::{Command, Speed};
use crate::tui::ctx::Ctx;
use crate::tui::jobs::{JobResult, REBUILD_JOB};
use crate::tuning_log::Position;
use std::time::{Duration, Instant};

/// Wall time the colony may use per frame while running (the loop draws at ~30 fps).
pub const FRAME_BUDGET: Duration = Duration::from_millis(8);

/// How long the colony's work takes, so a frame never starts more than fits its budget.
#[derive(Clone, Copy, Debug, Default)]
struct Pace {
    /// Measured wall time of the last whole iteration, if one was measured.
    iteration: Option<Duration>,
    /// Time spent so far on the iteration under way.
    spent: Duration,
}

/// Called with B after each iteration of it that ends.
pub type OnIteration<'a> = &'a mut dyn FnMut(&Colony);

/// The live colony and what runs and is recorded beside it.
#[derive(Debug)]
pub struct Bench {
    colony: Colony,
    reference: Reference,
    log: Log,
    pace: Pace,
    deaths: Deaths,
    visits: Visits,
    /// The run's history, for going back in it (and forward again).
    travel: Travel,
    /// An edit of the map keeps the pheromone and the iteration (a live edit).
    live: bool,
    /// Where the last live edit of this run was made, and whether between iterations:
    /// going back stops there (the map before it is not the one shown).
    floor: Option<(Position, bool)>,
    /// Rebuilds asked for so far (the token of the newest).
    rebuilds: u64,
}

impl Bench {
    pub fn new(colony: Colony, log: Log) -> Bench {
        let origin = origin(&colony, &log);
        Bench {
            colony,
            reference: Reference::default(),
            log,
            pace: Pace::default(),
            deaths: Deaths::default(),
            visits: Visits::default(),
            travel: Travel::new(origin),
            live: false,
            floor: None,
            rebuilds: 0,
        }
    }

    /// The live colony B.
    pub fn colony(&self) -> &Colony {
        &self.colony
    }

    pub fn config(&self) -> &Config {
        self.colony.config()
    }

    pub fn seed(&self) -> u64 {
        self.colony.seed()
    }

    pub fn reference(&self) -> &Reference {
        &self.reference
    }

    /// The reference, for what changes it alone (the map view, the verdict, dropping it).
    pub fn reference_mut(&mut self) -> &mut Reference {
        &mut self.reference
    }

    pub fn log(&self) -> &Log {
        &self.log
    }

    /// The run's history (where a jump goes, the changes ahead of the present).
    pub fn travel(&self) -> &Travel {
        &self.travel
    }

    /// Where this run's ants died so far.
    pub fn deaths(&self) -> &Deaths {
        &self.deaths
    }

    /// Where this run's ants went so far (the iterations finished).
    pub fn visits(&self) -> &Visits {
        &self.visits
    }

    /// Where B is in its run now.
    pub fn position(&self) -> Position {
        Position::of(&self.colony)
    }

    /// `k/K`: the iterations finished, or `k/K under way` for the one being walked.
    pub fn iteration_label(&self) -> String {
        let c = &self.colony;
        if c.in_iteration() {
            format!(
                "{}/{} under way",
                c.current_iteration(),
                c.iterations_total()
            )
        } else {
            format!("{}/{}", c.iterations_done(), c.iterations_total())
        }
    }

    // ----- restarts, rebuilds, changes --------------------------------------------------

    /// Forgets what was measured about the run (after a restart or a rebuild): a new run
    /// begins, and its history with it.
    fn measures_reset(&mut self, cx: &mut Ctx) {
        self.pace = Pace::default();
        self.deaths = Deaths::default();
        self.visits = Visits::default();
        self.floor = None;
        self.travel.began(origin(&self.colony, &self.log), cx);
        cx.run_restarted();
    }

    /// B (and A) again from the start with `seed`, logged.
    pub fn restart(&mut self, seed: u64, cx: &mut Ctx) {
        let at = self.position();
        self.colony.restart(seed);
        self.log.restart(at, seed);
        self.reference.restart(seed);
        self.measures_reset(cx);
    }

    /// Whether an edit of the map keeps the pheromone and the iteration.
    pub fn live_edits(&self) -> bool {
        self.live
    }

    /// Live edits on or off; whether they are on now.
    pub fn toggle_live_edits(&mut self) -> bool {
        self.live = !self.live;
        self.live
    }

    /// What a rebuild on the workspace's map needs: a live edit when live edits are on and
    /// the map keeps its size, S and T; else B (and A) built anew, same settings and seed.
    fn rebuild_work(&mut self, ws: &Workspace) -> Work {
        self.rebuilds += 1;
        let c = &self.colony;
        let ends = (ws.start(), ws.target());
        let (g, h) = (ws.grid(), c.grid());
        let same = (g.rows(), g.cols(), ends) == (h.rows(), h.cols(), (c.start(), c.target()));
        Work {
            token: self.rebuilds,
            grid: g.clone(),
            ends,
            config: c.config().clone(),
            a_config: self.reference.config().cloned(),
            seed: c.seed(),
            // The pheromone only: B (and A) do not step until the rebuild is in, and then
            // hand their runs over; a copy of a 512×512 colony would hold the frame.
            live: (self.live && same).then(|| {
                let a = self.reference.colony().map(|a| a.pheromone().clone());
                (c.pheromone().clone(), a)
            }),
        }
    }

    /// B (and A) on the workspace's map as it is now, within the frame (see
    /// [`Bench::rebuilt`]).
    pub fn rebuild(&mut self, ws: &Workspace, cx: &mut Ctx) {
        let work = self.rebuild_work(ws);
        self.rebuilt(work.run(), ws, cx);
    }

    /// [`Bench::rebuild`] as a background job (a large map): B waits for it, the frame
    /// does not.
    pub fn rebuild_in_background(&mut self, ws: &Workspace, cx: &mut Ctx) {
        let work = self.rebuild_work(ws);
        cx.spawn(REBUILD_JOB, move |_| {
            JobResult::Rebuilt(Box::new(work.run()))
        });
    }

    /// A rebuild came: B (and A) run on its map from now on, and the change is logged —
    /// built anew (a new run, same seed) or a live edit (the run goes on). False when a
    /// newer rebuild was asked for since (this one is dropped).
    pub fn rebuilt(&mut self, r: Rebuilt, ws: &Workspace, cx: &mut Ctx) -> bool {
        if r.token != self.rebuilds {
            return false;
        }
        let at = self.position();
        let file = (ws.name(), ws.path().map(Into::into));
        let b = match r.b {
            Ok(b) => b,
            // S and T are kept free by every edit, so this cannot happen; say so if it does.
            Err(e) => {
                cx.warn(format!("cannot run on this map: {e}"));
                return true;
            }
        };
        let old = std::mem::replace(&mut self.colony, b);
        self.reference.install(r.a, r.live, cx);
        self.log.map(at, &r.grid, r.ends, file, r.live);
        if !r.live {
            self.measures_reset(cx);
            return true;
        }
        let restarted = self.colony.continue_run(old);
        self.floor = Some((at, !self.colony.in_iteration()));
        self.pace = Pace::default();
        let dropped = self.travel.changed();
        let ants = match restarted.as_slice() {
            [] => String::new(),
            [a] => format!(
                "; ant {} stood on a changed cell and starts again from S",
                a + 1
            ),
            many => format!("; {} ants on changed cells start again from S", many.len()),
        };
        cx.say(format!(
            "live edit at {at}: pheromone and iteration kept, edges into new walls dropped{ants}{}",
            dropped_note(dropped)
        ));
        true
    }

    /// Whether going to `goal` stays after the last live edit of the run (the map before
    /// it is not the one shown); else why not.
    fn after_floor(&self, goal: Goal) -> Result<(), String> {
        let Some((at, between)) = self.floor else {
            return Ok(());
        };
        let ok = match goal {
            Goal::At(p) => p.moves >= at.moves,
            Goal::EndOf(k) => k >= at.iteration || (between && k + 1 == at.iteration),
        };
        if ok {
            Ok(())
        } else {
            Err(format!(
                "refused: the map was edited live at {at}; going back stops there (the map before it is not the one shown)"
            ))
        }
    }

    /// Applies a validated configuration to B: live for numbers, a restart with the same
    /// seed for a switch, option or diagonal rule (the message says which); logged. True
    /// when the diagonal rule changed (the baselines are planned again).
    pub fn reconfigure(&mut self, next: Config, what: &str, cx: &mut Ctx) -> bool {
        let diagonal_changed = next.params.diagonal != self.colony.config().params.diagonal;
        let seed = self.colony.seed();
        let (at, old) = (self.position(), self.colony.config().clone());
        let restarted = match self.colony.reconfigure(next) {
            Ok(restarted) => restarted,
            Err(e) => {
                cx.warn(format!("refused: {e}"));
                return false;
            }
        };
        self.log.set(at, what, &old, self.colony.config());
        if restarted {
            self.reference.restart(seed);
            self.measures_reset(cx);
            cx.say(format!(
                "{what}: a switch changed, so the run restarted (same seed {seed})"
            ));
            return diagonal_changed;
        }
        let dropped = self.travel.changed();
        cx.say(format!(
            "{what}: applied from the next move (no reset){}{}",
            if what
                .split(' ')
                .next()
                .and_then(registry::find)
                .is_some_and(|p| p.effect == registry::Effect::NextIteration)
            {
                "; M and K count from the next iteration"
            } else {
                ""
            },
            dropped_note(dropped)
        ));
        diagonal_changed
    }

    /// B's configuration with `name` set to `value`, and the change in words (`a = 3`);
    /// or why it is refused (`refused: … (kept a = 1)`).
    pub fn with_value(&self, name: &str, value: Value) -> Result<(Config, String), String> {
        let mut next = self.colony.config().clone();
        match next.set_value(name, value) {
            Ok(()) => {
                let shown = next.value(name).unwrap_or(value);
                Ok((next, format!("{name} = {shown}")))
            }
            Err(e) => Err(self.refusal(name, e)),
        }
    }

    /// [`Bench::with_value`] of a typed value.
    pub fn with_text(&self, name: &str, text: &str) -> Result<(Config, String), String> {
        match registry::lookup(name).and_then(|spec| spec.parse(text)) {
            Ok(value) => self.with_value(name, value),
            Err(e) => Err(self.refusal(name, e)),
        }
    }

    fn refusal(&self, name: &str, e: impl std::fmt::Display) -> String {
        let kept = self
            .colony
            .config()
            .value(name)
            .map_or(String::new(), |v| v.to_string());
        format!("refused: {e} (kept {name} = {kept})")
    }

    /// Pins B's settings and seed as A on the workspace's map (again: B becomes the new A);
    /// what to say once both restarted, or None (with the reason said) when A cannot run.
    pub fn pin(&mut self, ws: &Workspace, preset: &LoadedPreset, cx: &mut Ctx) -> Option<String> {
        let (seed, config) = (self.colony.seed(), self.colony.config().clone());
        let a = match Colony::new(ws.grid(), ws.start(), ws.target(), config, seed) {
            Ok(a) => a,
            Err(e) => {
                cx.warn(format!("cannot pin a reference: {e}"));
                return None;
            }
        };
        let label = preset.config_label(a.config());
        Some(if self.reference.pin(a) {
            format!("B is the new reference A = {label}; both restarted")
        } else {
            format!(
                "pinned A = {label}; changes now go to B, both restarted ({} map view, {} verdict, {} drops A)",
                cx.key(Command::CycleMapView),
                cx.key(Command::Verdict),
                cx.key(Command::DropReference)
            )
        })
    }

    // ----- stepping -------------------------------------------------------------------

    /// One grain of B (never more than one iteration); false when the run had already
    /// finished. A catches up; the deaths of an iteration that ends are counted, and
    /// `on_iteration` is called. A change ahead of the present (after a jump back) is made
    /// again where it was made: the grain is walked move by move in the iteration that
    /// holds it.
    pub fn step(&mut self, grain: Grain, on_iteration: OnIteration) -> bool {
        debug_assert!(
            grain != Grain::Run,
            "a whole run is stepped iteration by iteration"
        );
        let here = self.colony.current_iteration();
        if grain == Grain::Move || self.travel.next_ahead().is_none_or(|p| p.iteration > here) {
            return self.step_once(grain, on_iteration);
        }
        let (done, ant) = (self.colony.iterations_done(), self.colony.current_ant());
        let mut stepped = false;
        while self.step_once(Grain::Move, on_iteration) {
            stepped = true;
            let c = &self.colony;
            if c.iterations_done() > done || (grain == Grain::Ant && c.current_ant() != ant) {
                break;
            }
        }
        stepped
    }

    fn step_once(&mut self, grain: Grain, on_iteration: OnIteration) -> bool {
        let before = self.colony.iterations_done();
        let stepped = self.colony.step(grain);
        // The reference A (if pinned) keeps up, inside the same timing.
        self.reference.follow(&self.colony);
        let ended = self.colony.iterations_done() > before;
        if ended {
            self.deaths.count(&self.colony);
            self.visits.count(&self.colony);
            on_iteration(&self.colony);
        }
        if stepped {
            self.travel.stepped(ended, self.colony.moves());
            self.make_due();
        }
        stepped
    }

    /// The changes ahead that were made where the run is now, made again (and logged
    /// again) in their order.
    fn make_due(&mut self) {
        let here = self.position();
        while let Some(e) = self.travel.take_due(here) {
            let mut problem = self.log.recorder().problem().clone();
            let a = self.reference.colony_mut();
            if timeline::apply(&e.change, &mut problem, &mut self.colony, a).is_err() {
                // Cannot happen (they were made in this very run): the history ends here.
                self.travel.changed();
                break;
            }
            self.log.put_back(e);
        }
        self.travel.drop_passed(here);
    }

    // ----- time travel ----------------------------------------------------------------

    /// Goes to `goal` in the run: a replay from its start in the background (see
    /// [`super::travel`]).
    pub fn travel_to(&mut self, goal: Goal, cx: &mut Ctx) {
        if let Err(why) = self.after_floor(goal) {
            cx.warn(why);
            return;
        }
        let a = self.reference.config().cloned();
        self.travel
            .jump(goal, &self.colony, a.as_ref(), self.log.recorder(), cx);
    }

    /// A jump's replay came back: B, A and the counts are the replay's (true), unless the
    /// run moved on meanwhile (false: it is dropped).
    pub fn travelled(&mut self, r: Replayed) -> bool {
        if !self.travel.arrived(&r, self.log.recorder_mut()) {
            return false;
        }
        self.colony = r.b;
        if let Some(a) = r.a {
            self.reference.travelled(a);
        }
        self.deaths = r.deaths;
        self.visits = r.visits;
        self.pace = Pace::default();
        true
    }

    /// Cancels a jump asked for before the run last moved or changed (its result would be
    /// dropped).
    pub fn cancel_stale_jump(&mut self, cx: &mut Ctx) {
        self.travel.cancel_if_stale(cx);
    }

    /// One frame's work while running at `speed`, within [`FRAME_BUDGET`].
    pub fn frame(&mut self, speed: Speed, on_iteration: OnIteration) {
        let deadline = Instant::now() + FRAME_BUDGET;
        match speed {
            Speed::Moves(n) => self.repeat(n, deadline, Grain::Move, on_iteration),
            Speed::Ants(n) => self.repeat(n, deadline, Grain::Ant, on_iteration),
            Speed::Iterations(n) => {
                for _ in 0..n {
                    if !self.iteration_within(deadline, on_iteration) || Instant::now() >= deadline
                    {
                        break;
                    }
                }
            }
            Speed::Max => {
                while self.iteration_within(deadline, on_iteration) && Instant::now() < deadline {}
            }
        }
    }

    fn repeat(&mut self, n: u32, deadline: Instant, grain: Grain, on_iteration: OnIteration) {
        for _ in 0..n {
            let t = Instant::now();
            let before = self.colony.iterations_done();
            if !self.step(grain, on_iteration) {
                break;
            }
            self.account(t, before);
            if Instant::now() >= deadline {
                break;
            }
        }
    }

    /// Advances towards the end of the iteration under way without passing `deadline` by
    /// more than one ant: the whole iteration at once (on every thread) when the last one
    /// fitted in the budget, otherwise ant by ant. Returns true when the iteration ended.
    fn iteration_within(&mut self, deadline: Instant, on_iteration: OnIteration) -> bool {
        let before = self.colony.iterations_done();
        let remaining = deadline.saturating_duration_since(Instant::now());
        let fits = self.pace.iteration.is_some_and(|d| d <= remaining);
        if fits && !self.colony.in_iteration() {
            let t = Instant::now();
            if !self.step(Grain::Iteration, on_iteration) {
                return false;
            }
            self.pace.iteration = Some(t.elapsed());
            self.pace.spent = Duration::ZERO;
            return true;
        }
        loop {
            let t = Instant::now();
            if !self.step(Grain::Ant, on_iteration) {
                return false;
            }
            self.account(t, before);
            if self.colony.iterations_done() > before {
                return true;
            }
            if Instant::now() >= deadline {
                return false;
            }
        }
    }

    /// Adds the time of a partial step to the iteration's cost; closes it when it ended.
    fn account(&mut self, t: Instant, before: usize) {
        self.pace.spent += t.elapsed();
        if self.colony.iterations_done() > before {
            self.pace.iteration = Some(self.pace.spent);
            self.pace.spent = Duration::ZERO;
        }
    }

    /// One move, ant or iteration now, timed for the frame budget; None when the run had
    /// already finished, else whether an iteration ended. A single move or ant is always
    /// quick; an iteration on a huge map may take a while, which is what the key asks for.
    pub fn step_timed(&mut self, grain: Grain, on_iteration: OnIteration) -> Option<bool> {
        let t = Instant::now();
        let before = self.colony.iterations_done();
        if !self.step(grain, on_iteration) {
            return None;
        }
        if grain == Grain::Iteration && !self.colony.in_iteration() {
            self.pace.iteration = Some(t.elapsed());
            self.pace.spent = Duration::ZERO;
        } else {
            self.account(t, before);
        }
        Some(self.colony.iterations_done() > before)
    }

    /// `times` grains at once, ignoring the frame budget (for tests and `antlab render`),
    /// fewer when the run ends first; [`Grain::Run`]: to the end, iteration by iteration.
    pub fn at_once(&mut self, grain: Grain, times: usize, on_iteration: OnIteration) {
        if grain == Grain::Run {
            while self.step(Grain::Iteration, on_iteration) {}
            return;
        }
        for _ in 0..times {
            if !self.step(grain, on_iteration) {
                break;
            }
        }
    }

    /// The message when the run has finished (how to go again, when a person reads it).
    pub fn say_finished(&self, cx: &mut Ctx) {
        let c = &self.colony;
        let keys = if cx.interactive() {
            format!(
                " — {} restarts, {} with a new seed",
                cx.key(Command::Restart),
                cx.key(Command::RestartNewSeed)
            )
        } else {
            String::new()
        };
        let text = match c.best() {
            Some(b) => format!(
                "run finished: best {:.4} ({} turns), converged at iteration {}{keys}",
                b.length,
                b.turns,
                c.convergence_iteration().unwrap_or(b.iteration)
            ),
            None => format!("run finished: no ant reached T{keys}"),
        };
        cx.say(text);
    }
}

/// How the run of `colony` began, with the map as `log` knows it now (at a restart, a
/// rebuild or a switch: when a run begins).
fn origin(colony: &Colony, log: &Log) -> Origin {
    Origin {
        problem: log.recorder().problem().clone(),
        config: colony.config().clone(),
        seed: colony.seed(),
    }
}

/// What a change in the past says about the changes it replaced.
fn dropped_note(n: usize) -> String {
    match n {
        0 => String::new(),
        1 => " — it replaces the 1 later change of this run's history".into(),
        n => format!(" — it replaces the {n} later changes of this run's history"),
    }
}

/// B on a problem, for a bench to start with.
pub fn colony(ws: &Workspace, config: Config, seed: u64) -> Result<Colony, ColonyError> {
    Colony::new(ws.grid(), ws.start(), ws.target(), config, seed)
}

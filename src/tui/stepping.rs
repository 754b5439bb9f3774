//! Running the colony from the interface: single steps on a key, and a per-frame time
//! budget while running, so a frame never waits long for the colony (a 200×200 map with
//! M = 100 included). Every step goes through [`App::step_colony`], which also counts
//! where the ants of each finished iteration died.

use super::action::{Command, Speed};
use super::app::App;
use super::ui::Run;
use crate::colony::{AntStatus, Grain};
use std::time::{Duration, Instant};

/// Wall time the colony may use per frame while running (the loop draws at ~30 fps).
pub const FRAME_BUDGET: Duration = Duration::from_millis(8);

impl App {
    /// One grain of the colony (never more than one iteration); false when the run had
    /// already finished. Counts the deaths of an iteration that ends.
    pub(crate) fn step_colony(&mut self, grain: Grain) -> bool {
        debug_assert!(
            grain != Grain::Run,
            "a whole run is stepped iteration by iteration"
        );
        let before = self.colony.iterations_done();
        let stepped = self.colony.step(grain);
        // The reference A (if pinned) keeps up, inside the same timing.
        self.follow_reference();
        if self.colony.iterations_done() > before {
            self.count_deaths();
            self.say_if_all_died();
        }
        stepped
    }

    /// The ants of the iteration just finished that died, by cell.
    fn count_deaths(&mut self) {
        let done = self.colony.iterations_done();
        if done != self.deaths.iterations + 1 {
            // The run was restarted since the last count.
            self.deaths = Default::default();
            if done != 1 {
                return;
            }
        }
        self.deaths.iterations = done;
        for ant in self.colony.ants() {
            if ant.status() == AntStatus::Dead {
                *self.deaths.cells.entry(ant.position()).or_insert(0) += 1;
                self.deaths.total += 1;
            }
        }
    }

    /// One frame passed: rebuild on an edited map, and run within the budget.
    pub(crate) fn tick(&mut self) {
        self.sync();
        if !self.ui.running() || self.ui.mode.is_editing() {
            return;
        }
        let deadline = Instant::now() + FRAME_BUDGET;
        match self.ui.speed() {
            Speed::Moves(n) => self.repeat(n, deadline, Grain::Move),
            Speed::Ants(n) => self.repeat(n, deadline, Grain::Ant),
            Speed::Iterations(n) => {
                for _ in 0..n {
                    if !self.iteration_within(deadline) || Instant::now() >= deadline {
                        break;
                    }
                }
            }
            Speed::Max => while self.iteration_within(deadline) && Instant::now() < deadline {},
        }
        self.follow_moving_ant();
        if self.colony.is_finished() {
            self.ui.run = Run::Paused;
            self.say_finished();
        }
    }

    fn repeat(&mut self, n: u32, deadline: Instant, grain: Grain) {
        for _ in 0..n {
            let t = Instant::now();
            let before = self.colony.iterations_done();
            if !self.step_colony(grain) {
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
    fn iteration_within(&mut self, deadline: Instant) -> bool {
        let before = self.colony.iterations_done();
        let remaining = deadline.saturating_duration_since(Instant::now());
        let fits = self.pace.iteration.is_some_and(|d| d <= remaining);
        if fits && !self.colony.in_iteration() {
            let t = Instant::now();
            if !self.step_colony(Grain::Iteration) {
                return false;
            }
            self.pace.iteration = Some(t.elapsed());
            self.pace.spent = Duration::ZERO;
            return true;
        }
        loop {
            let t = Instant::now();
            if !self.step_colony(Grain::Ant) {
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

    /// One move, ant or iteration now. A single move or ant is always quick; an iteration
    /// on a huge map may take a while, which is what the key asks for.
    pub(crate) fn step_now(&mut self, grain: Grain) {
        self.sync();
        if self.ui.mode.is_editing() {
            self.ui.warn(format!(
                "leave edit mode ({}) to step the colony",
                self.key(Command::ToggleEdit)
            ));
            return;
        }
        self.ui.run = Run::Paused;
        let t = Instant::now();
        let before = self.colony.iterations_done();
        if !self.step_colony(grain) {
            self.say_finished();
            return;
        }
        if grain == Grain::Iteration && !self.colony.in_iteration() {
            self.pace.iteration = Some(t.elapsed());
            self.pace.spent = Duration::ZERO;
        } else {
            self.account(t, before);
        }
        self.follow_moving_ant();
        let what = match grain {
            Grain::Move => "one move",
            Grain::Ant => "one ant",
            Grain::Iteration => "one iteration",
            Grain::Run => "the whole run",
        };
        if self.colony.is_finished() {
            self.say_finished();
        } else {
            // The statistics' k/K, so the two never disagree.
            self.ui
                .say(format!("{what}: iteration {}", self.iteration_label()));
            if self.colony.iterations_done() > before {
                self.say_if_all_died();
            }
        }
    }

    /// `k/K`: the iterations finished, or `k/K under way` for the one being walked.
    pub(crate) fn iteration_label(&self) -> String {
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

    /// Whether the colony may start running now; says why not when it may not.
    fn may_run(&mut self) -> bool {
        if self.ui.mode.is_editing() {
            self.ui.warn(format!(
                "leave edit mode ({}) to run the colony",
                self.key(Command::ToggleEdit)
            ));
            return false;
        }
        if self.colony.is_finished() {
            self.say_finished();
            return false;
        }
        true
    }

    pub(crate) fn toggle_run(&mut self) {
        if !self.may_run() {
            return;
        }
        if self.ui.running() {
            self.ui.run = Run::Paused;
            self.ui.say("paused");
        } else {
            self.ui.run = Run::Running;
            self.ui
                .say(format!("running at {}", self.ui.speed().label()));
        }
    }

    pub(crate) fn run_to_end(&mut self) {
        if !self.may_run() {
            return;
        }
        self.ui.run = Run::ToEnd;
        self.ui.say(format!(
            "running to the end at full speed ({} pauses)",
            self.key(Command::ToggleRun)
        ));
    }

    pub(crate) fn change_speed(&mut self, delta: i32) {
        let last = Speed::LEVELS.len() as i32 - 1;
        if self.ui.run == Run::ToEnd {
            self.ui.run = Run::Running;
        }
        self.ui.speed = (self.ui.speed as i32 + delta).clamp(0, last) as usize;
        self.ui.say(format!("speed {}", self.ui.speed().label()));
    }

    pub(crate) fn say_finished(&mut self) {
        let c = &self.colony;
        let keys = format!(
            " — {} restarts, {} with a new seed",
            self.key(Command::Restart),
            self.key(Command::RestartNewSeed)
        );
        let keys = if self.ui.interactive {
            keys.as_str()
        } else {
            ""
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
        self.ui.say(text);
    }
}

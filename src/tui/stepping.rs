//! Running the colony from the interface: single steps on a key, and a per-frame time
//! budget while running, so a frame never waits long for the colony (a 200×200 map with
//! M = 100 included).

use super::action::Speed;
use super::app::App;
use crate::colony::Grain;
use std::time::{Duration, Instant};

/// Wall time the colony may use per frame while running (the loop draws at ~30 fps).
pub const FRAME_BUDGET: Duration = Duration::from_millis(8);

impl App {
    /// One frame passed: rebuild on an edited map, and run within the budget.
    pub(crate) fn tick(&mut self) {
        self.sync();
        if !self.ui.running || self.ui.editor.on {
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
            self.ui.running = false;
            self.ui.to_end = false;
            self.say_finished();
        }
    }

    fn repeat(&mut self, n: u32, deadline: Instant, grain: Grain) {
        for _ in 0..n {
            let t = Instant::now();
            let before = self.colony.iterations_done();
            if !self.colony.step(grain) {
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
            if !self.colony.step(Grain::Iteration) {
                return false;
            }
            self.pace.iteration = Some(t.elapsed());
            self.pace.spent = Duration::ZERO;
            return true;
        }
        loop {
            let t = Instant::now();
            if !self.colony.step(Grain::Ant) {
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

    /// `.`, `m`, `n`: one grain now. A single move or ant is always quick; an iteration
    /// on a huge map may take a while, which is what the key asks for.
    pub(crate) fn step_now(&mut self, grain: Grain) {
        self.sync();
        if self.ui.editor.on {
            self.ui.warn("leave edit mode (e) to step the colony");
            return;
        }
        self.ui.running = false;
        self.ui.to_end = false;
        let t = Instant::now();
        let before = self.colony.iterations_done();
        if !self.colony.step(grain) {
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
            self.ui.say(format!(
                "{what}: iteration {}/{}",
                self.colony.current_iteration(),
                self.colony.iterations_total()
            ));
        }
    }

    /// Whether the colony may start running now; says why not when it may not.
    fn may_run(&mut self) -> bool {
        if self.ui.editor.on {
            self.ui.warn("leave edit mode (e) to run the colony");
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
        self.ui.running = !self.ui.running;
        self.ui.to_end = false;
        if self.ui.running {
            self.ui
                .say(format!("running at {}", self.ui.speed().label()));
        } else {
            self.ui.say("paused");
        }
    }

    pub(crate) fn run_to_end(&mut self) {
        if !self.may_run() {
            return;
        }
        self.ui.running = true;
        self.ui.to_end = true;
        self.ui
            .say("running to the end at full speed (space pauses)");
    }

    pub(crate) fn change_speed(&mut self, delta: i32) {
        let last = Speed::LEVELS.len() as i32 - 1;
        self.ui.to_end = false;
        self.ui.speed = (self.ui.speed as i32 + delta).clamp(0, last) as usize;
        self.ui.say(format!("speed {}", self.ui.speed().label()));
    }

    pub(crate) fn say_finished(&mut self) {
        let c = &self.colony;
        let text = match c.best() {
            Some(b) => format!(
                "run finished: best {:.4} ({} turns), converged at iteration {} — r restarts, R with a new seed",
                b.length,
                b.turns,
                c.convergence_iteration().unwrap_or(b.iteration)
            ),
            None => "run finished: no ant reached T — r restarts, R with a new seed".into(),
        };
        self.ui.say(text);
    }
}

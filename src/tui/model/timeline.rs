//! The run under way as a line of states, for going back in it exactly. A run is
//! determined by its map, settings and seed and by the changes made while it ran, each at
//! its position in the run (SPEC 3, "Reproducibility"; the tuning log's entries), so the
//! state at any earlier point is the one a replay from the run's start reaches there: B,
//! the reference A stepped beside it as the bench steps it (lockstep), and what the bench
//! counts at the end of each iteration (where ants died, where they went). [`replay`] is
//! that replay, as pure work for a background job: this module imports nothing of the
//! workbench, so a job may hand its result back.

use crate::colony::{AntStatus, Colony, Config, Grain};
use crate::grid::Problem;
use crate::tuning_log::replay::set_params;
use crate::tuning_log::{Change, Entry, Position};
use std::collections::HashMap;

/// Where the ants of this run died, counted at the end of each iteration.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Deaths {
    /// Deaths per cell.
    pub cells: HashMap<usize, u32>,
    pub total: u64,
    /// Iterations counted.
    pub iterations: usize,
}

impl Deaths {
    /// The `n` cells where most ants died, most first (ties by cell order).
    pub fn worst(&self, n: usize) -> Vec<(usize, u32)> {
        let mut v: Vec<(usize, u32)> = self.cells.iter().map(|(&c, &k)| (c, k)).collect();
        v.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        v.truncate(n);
        v
    }

    /// Ants of the iterations counted that died on `cell`.
    pub fn at(&self, cell: usize) -> u64 {
        self.cells.get(&cell).map_or(0, |&n| u64::from(n))
    }

    /// Counts the dead ants of the iteration `colony` just finished.
    pub fn count(&mut self, colony: &Colony) {
        let done = colony.iterations_done();
        if done != self.iterations + 1 {
            // The run was restarted since the last count.
            *self = Deaths::default();
            if done != 1 {
                return;
            }
        }
        self.iterations = done;
        for ant in colony.ants() {
            if ant.status() == AntStatus::Dead {
                *self.cells.entry(ant.position()).or_insert(0) += 1;
                self.total += 1;
            }
        }
    }
}

/// How many ants of this run went through each cell, counted at the end of each
/// iteration (an ant counts once per cell of its path; a backtracking ant's path is what
/// it kept). A count per cell of the map, made at the first count.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Visits {
    cells: Vec<u32>,
    /// Iterations counted.
    iterations: usize,
}

impl Visits {
    /// Counts the paths of the ants of the iteration `colony` just finished.
    pub fn count(&mut self, colony: &Colony) {
        let done = colony.iterations_done();
        if done != self.iterations + 1 {
            // The run was restarted since the last count.
            *self = Visits::default();
            if done != 1 {
                return;
            }
        }
        self.iterations = done;
        self.cells.resize(colony.grid().len(), 0);
        for ant in colony.ants() {
            for &c in ant.path() {
                if let Some(n) = self.cells.get_mut(c) {
                    *n = n.saturating_add(1);
                }
            }
        }
    }

    /// Ants of the iterations counted that went through `cell`.
    pub fn of(&self, cell: usize) -> u64 {
        self.cells.get(cell).map_or(0, |&n| u64::from(n))
    }
}

/// How the run under way began: what a replay from its start needs besides its changes.
#[derive(Clone, Debug)]
pub struct Origin {
    /// The map, S and T as the tuning log knew them when the run began.
    pub problem: Problem,
    /// B's settings when the run began.
    pub config: Config,
    pub seed: u64,
}

/// Where a jump in the run goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Goal {
    /// This position: the iteration under way (or the next) and the ant moves made.
    At(Position),
    /// The end of iteration `k` (0: the start, before the first move).
    EndOf(usize),
}

impl Goal {
    /// Whether `c` is there.
    fn reached(self, c: &Colony) -> bool {
        match self {
            Goal::At(p) => Position::of(c) == p,
            Goal::EndOf(k) => c.iterations_done() >= k && !c.in_iteration(),
        }
    }

    /// The iteration the goal lies in, or at whose start it is: the iterations before it
    /// are stepped whole.
    fn iteration(self) -> usize {
        match self {
            Goal::At(p) => p.iteration,
            Goal::EndOf(k) => k + 1,
        }
    }

    /// How messages name it: `iteration 5` (its end), `iteration 6, move 1234`.
    pub fn label(self) -> String {
        match self {
            Goal::At(p) => format!("move {} (in iteration {})", p.moves, p.iteration),
            Goal::EndOf(0) => "the start".into(),
            Goal::EndOf(k) => format!("the end of iteration {k}"),
        }
    }
}

/// The run replayed to a goal.
#[derive(Clone, Debug)]
pub struct Replayed {
    pub goal: Goal,
    pub b: Colony,
    pub a: Option<Colony>,
    pub deaths: Deaths,
    pub visits: Visits,
    /// The moves made by the end of each iteration finished (where a move back lands).
    pub ends: Vec<u64>,
    /// How many of the changes given were made by the goal (the others come after it).
    pub applied: usize,
    /// The map, S and T at the goal (after the map edits made by then).
    pub problem: Problem,
    /// The bench's version the jump was asked at (its result is dropped when the run
    /// changed since).
    pub version: u64,
}

/// Two replays of one version to one goal making the same changes are the same: a replay
/// is a function of these (the colony has no equality of its own).
impl PartialEq for Replayed {
    fn eq(&self, other: &Self) -> bool {
        (self.goal, self.version, self.applied) == (other.goal, other.version, other.applied)
    }
}

/// Steps the reference A to where B is (the bench's lockstep rule).
pub type Follow = fn(&mut Colony, &Colony);

/// Applies one change of the run under way — live parameters, a live map edit; never one
/// that starts the run over, which begins another run — to B (and the problem), as the
/// bench applied it. A live map edit is made to A too (both run on the map shown).
pub fn apply(
    change: &Change,
    problem: &mut Problem,
    b: &mut Colony,
    a: Option<&mut Colony>,
) -> Result<(), String> {
    match change {
        Change::Map(m) if m.live => {
            m.apply(problem)?;
            b.edit_map(problem.grid()).map_err(|e| e.to_string())?;
            if let Some(a) = a {
                a.edit_map(problem.grid()).map_err(|e| e.to_string())?;
            }
            Ok(())
        }
        Change::Set { params, .. } => {
            let next = set_params(b.config(), params).map_err(|(_, _, why)| why)?;
            match b.reconfigure(next) {
                Ok(false) => Ok(()),
                Ok(true) => Err("a change along the run started it over".into()),
                Err(e) => Err(e.to_string()),
            }
        }
        Change::Restart { .. } | Change::Map(_) => {
            Err("a change along the run starts it over".into())
        }
    }
}

/// The run from `origin` (B with its settings, A with `a`'s when a reference is pinned)
/// taken to `goal`, each of `changes` (the run's, in order) made where it was made, A
/// following B after every step, the deaths counted after every iteration. `go_on(done,
/// of)` is asked after each iteration (iterations replayed, of how many): false stops the
/// replay (None). An error says why the changes do not replay (a bug: they were recorded
/// from this very run).
pub fn replay(
    origin: &Origin,
    a: Option<&Config>,
    changes: &[Entry],
    goal: Goal,
    follow: Follow,
    go_on: &dyn Fn(usize, usize) -> bool,
) -> Result<Option<Replayed>, String> {
    let p = &origin.problem;
    let build = |config: &Config| {
        Colony::new(p.grid(), p.start, p.target, config.clone(), origin.seed)
            .map_err(|e| e.to_string())
    };
    let mut b = build(&origin.config)?;
    let mut a = a.map(build).transpose()?;
    let mut problem = origin.problem.clone();
    let mut deaths = Deaths::default();
    let mut visits = Visits::default();
    let mut ends = Vec::new();
    let mut applied = 0;
    let total = goal.iteration().saturating_sub(1);
    loop {
        // The changes made here, in the order they were made.
        while let Some(e) = changes.get(applied)
            && e.at == Position::of(&b)
        {
            apply(&e.change, &mut problem, &mut b, a.as_mut())?;
            applied += 1;
        }
        if let Some(e) = changes.get(applied)
            && e.at.moves < b.moves()
        {
            return Err(format!(
                "the change at {} does not replay (the run is at {} there)",
                e.at,
                Position::of(&b)
            ));
        }
        if goal.reached(&b) || b.is_finished() {
            break;
        }
        // Whole iterations up to the iteration of the goal or of the next change, moves
        // within it.
        let bound = changes
            .get(applied)
            .map_or(goal.iteration(), |e| e.at.iteration.min(goal.iteration()));
        let whole = b.current_iteration() < bound;
        let before = b.iterations_done();
        b.step(if whole { Grain::Iteration } else { Grain::Move });
        if let Some(a) = a.as_mut() {
            follow(a, &b);
        }
        if b.iterations_done() > before {
            deaths.count(&b);
            visits.count(&b);
            ends.push(b.moves());
            if !go_on(b.iterations_done(), total) {
                return Ok(None);
            }
        }
        if let Goal::At(p) = goal
            && b.moves() > p.moves
        {
            return Err(format!("{} does not occur in this run", goal.label()));
        }
    }
    Ok(Some(Replayed {
        goal,
        b,
        a,
        deaths,
        visits,
        ends,
        applied,
        problem,
        version: 0,
    }))
}

//! The colony as a steppable state machine: one ant move, one ant, one iteration or the
//! whole run go through the same move function, so a run is the same bit for bit however it
//! is stepped and on however many threads its ants run.

use super::heuristic::Heuristic;
use super::lazy_cells::EAGER_CELLS;
use super::params::{BestTiebreak, Config, Deposit};
use super::pheromone::{Pheromone, bounds};
use super::upkeep::{self, Update, Upkeep, Work};
use super::walk::{
    Ahead, Ant, AntStatus, Candidate, Guidance, Marks, PeakMoves, Reference, Stand, Streams, Walk,
    WalkSettings, q0, threshold,
};
use crate::grid::{CellIndex, Dir, Grid, Neighbourhood, Pos, turns};
use rayon::prelude::*;
use serde::Serialize;
use std::ops::Range;
use thiserror::Error;

/// How far one call to [`Colony::step`] goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Grain {
    /// One ant takes one step (or meets a dead end).
    Move,
    /// The current ant walks until it reaches T or dies.
    Ant,
    /// The rest of the current iteration, pheromone update included.
    Iteration,
    /// Every remaining iteration.
    Run,
}

/// Statistics of one finished iteration (SPEC 3).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct IterationStats {
    /// 1-based iteration number.
    pub k: usize,
    /// Shortest path of the ants that reached T, if any did.
    pub best: Option<f64>,
    /// Mean length of the ants that reached T.
    pub mean: Option<f64>,
    /// Best length found so far, after this iteration.
    pub best_so_far: Option<f64>,
    pub succeeded: usize,
    pub dead: usize,
    /// q0 in force at the end of the iteration.
    pub q0: f64,
    pub tau_min: Option<f64>,
    pub tau_max: Option<f64>,
}

/// A path found by the colony.
#[derive(Clone, Debug, PartialEq)]
pub struct FoundPath {
    pub cells: Vec<CellIndex>,
    pub length: f64,
    pub turns: usize,
    /// The iteration that found it.
    pub iteration: usize,
}

/// The outcome of a run, as `antlab run --json` prints it (SPEC 7).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunResult {
    pub found: bool,
    pub best_length: Option<f64>,
    pub turns: Option<usize>,
    pub convergence_iteration: Option<usize>,
    pub seed: u64,
    pub path: Vec<Pos>,
    pub iterations: Vec<IterationStats>,
}

/// One candidate of the moving ant, for display.
#[derive(Clone, Debug, PartialEq)]
pub struct CandidateView {
    pub cell: Pos,
    pub dir: Dir,
    /// Kept by direction guidance (always true when guidance is off).
    pub guided: bool,
    /// τ^α·η^β.
    pub weight: f64,
    /// Roulette probability among the candidates the ant chooses from (0 for the others).
    pub probability: f64,
}

/// The candidates of the ant about to move.
#[derive(Clone, Debug, PartialEq)]
pub struct MoveView {
    pub ant: usize,
    pub from: Pos,
    pub candidates: Vec<CandidateView>,
    /// No candidate survived guidance: the ant chooses among all by the roulette wheel.
    pub fallback: bool,
    pub q0: f64,
}

#[derive(Debug, Error, PartialEq)]
pub enum ColonyError {
    #[error("the start {0} is outside the map or on an obstacle")]
    BadStart(Pos),
    #[error("the target {0} is outside the map or on an obstacle")]
    BadTarget(Pos),
    #[error(transparent)]
    Param(#[from] super::params::ParamError),
    #[error("a live edit keeps the map's size: {0}×{1} is not {2}×{3}")]
    EditedSize(usize, usize, usize, usize),
}

/// Ants are spread over threads only when the rest of an iteration is expected to take at
/// least this many moves: below it the hand-off between threads costs more than the walks
/// it shares out (`run_m50_k100` in `benches/colony.rs` times a 20×20 run on two threads
/// with this threshold and spread whatever the work).
const PARALLEL_MIN_MOVES: u64 = 10_000;

/// The MsAACO colony on one map.
#[derive(Clone, Debug)]
pub struct Colony {
    grid: Grid,
    nb: Neighbourhood,
    start: Pos,
    target: Pos,
    start_cell: CellIndex,
    target_cell: CellIndex,
    config: Config,
    seed: u64,
    /// The ants' random streams, keyed by the seed.
    streams: Streams,
    heuristic: Heuristic,
    pheromone: Pheromone,
    guidance: Option<Guidance>,
    /// Iterations finished.
    done: usize,
    /// An iteration has begun and not yet been finished.
    in_iteration: bool,
    /// K and M as they were when the current iteration began (they apply per iteration).
    iteration_total: usize,
    iteration_ants: usize,
    q0: f64,
    ants: Vec<Ant>,
    /// The ant being walked move by move (or next to go).
    current: usize,
    /// Visited marks: [0] for the sequential walker, the rest one per parallel chunk.
    marks: Vec<Marks>,
    best: Option<FoundPath>,
    iteration_best: Option<FoundPath>,
    stats: Vec<IterationStats>,
    moves: u64,
    /// `moves` when the current iteration began.
    moves_at_begin: u64,
    /// When the tables are brought up to date (the update policy).
    upkeep: Upkeep,
    /// See [`WalkSettings::ahead`].
    ahead: Option<Ahead>,
    /// The moves at an ant's peak, for `ahead` (empty on a large map).
    peaks: PeakMoves,
    /// Moves of the ants walked in bulk in the last iteration (a work estimate).
    last_moves: u64,
    parallel_min_moves: u64,
}

impl Colony {
    /// A colony ready for its first move. `config` must be valid (it is checked again).
    pub fn new(
        grid: &Grid,
        start: Pos,
        target: Pos,
        config: Config,
        seed: u64,
    ) -> Result<Colony, ColonyError> {
        Colony::build(grid, start, target, config, seed, EAGER_CELLS)
    }

    /// [`Colony::new`], with the η' table and the initial pheromone computed at set-up on
    /// maps of at most `eager_cells` cells and when first read on larger ones.
    pub(super) fn build(
        grid: &Grid,
        start: Pos,
        target: Pos,
        config: Config,
        seed: u64,
        eager_cells: usize,
    ) -> Result<Colony, ColonyError> {
        if !grid.is_free(start) {
            return Err(ColonyError::BadStart(start));
        }
        if !grid.is_free(target) {
            return Err(ColonyError::BadTarget(target));
        }
        config.validate()?;
        let nb = Neighbourhood::new(grid, config.params.diagonal);
        let s = &config.strategies;
        let heuristic = Heuristic::build(grid, start, target, &config.params, s, eager_cells);
        let pheromone = Pheromone::build(
            grid,
            &nb,
            (start, target),
            s.nonuniform_pheromone,
            config.params.alpha,
            grid.len() <= eager_cells,
        );
        let guidance = Guidance::new(s, start, target);
        let ahead = Ahead::of(guidance, grid.cols());
        let peaks = if grid.len() <= eager_cells {
            PeakMoves::new(&nb, guidance, ahead)
        } else {
            PeakMoves::default()
        };
        let start_cell = grid.index(start);
        let mut colony = Colony {
            nb,
            start,
            target,
            start_cell,
            target_cell: grid.index(target),
            seed,
            streams: Streams::new(seed),
            heuristic,
            pheromone,
            guidance,
            done: 0,
            in_iteration: false,
            iteration_total: config.params.iterations,
            iteration_ants: config.params.ants,
            q0: 0.0,
            ants: Vec::new(),
            current: 0,
            marks: vec![Marks::new(grid)],
            best: None,
            iteration_best: None,
            stats: Vec::new(),
            moves: 0,
            moves_at_begin: 0,
            upkeep: Upkeep::default(),
            ahead,
            peaks,
            last_moves: 0,
            parallel_min_moves: PARALLEL_MIN_MOVES,
            grid: grid.clone(),
            config,
        };
        colony.q0 = colony.q0_for(1);
        Ok(colony)
    }

    // ----- stepping -----------------------------------------------------------------

    /// Advances the run by one grain. Returns false when the run had already finished.
    pub fn step(&mut self, grain: Grain) -> bool {
        if self.is_finished() {
            return false;
        }
        match grain {
            Grain::Move => self.step_move(),
            Grain::Ant => self.finish_ant(),
            Grain::Iteration => self.finish_iteration(),
            Grain::Run => {
                while !self.is_finished() {
                    self.finish_iteration();
                }
            }
        }
        true
    }

    /// Runs to the end and returns the result.
    pub fn run(&mut self) -> RunResult {
        self.step(Grain::Run);
        self.result()
    }

    fn step_move(&mut self) {
        self.prepare_current();
        if self.ants[self.current].status() == AntStatus::Walking {
            self.advance_current();
        }
        self.retire_current_if_done();
    }

    fn finish_ant(&mut self) {
        self.prepare_current();
        let walk = Walk {
            nb: &self.nb,
            pheromone: &self.pheromone,
            heuristic: &self.heuristic,
            peaks: &self.peaks,
            settings: self.settings(),
        };
        self.moves += walk.walk_to_end(&mut self.ants[self.current], &mut self.marks[0]);
        self.retire_current_if_done();
    }

    /// Begins the iteration if none is under way and sends the current ant out from S.
    fn prepare_current(&mut self) {
        if !self.in_iteration {
            self.begin_iteration();
        }
        let i = self.current;
        if self.ants[i].status() == AntStatus::Waiting {
            let ant = (self.done + 1, i);
            self.ants[i].launch(&self.streams, ant, &mut self.marks[0], self.target_cell);
        }
    }

    fn advance_current(&mut self) {
        let walk = Walk {
            nb: &self.nb,
            pheromone: &self.pheromone,
            heuristic: &self.heuristic,
            peaks: &self.peaks,
            settings: self.settings(),
        };
        walk.advance(&mut self.ants[self.current], &mut self.marks[0]);
        self.moves += 1;
    }

    /// Moves on to the next ant once the current one is done, and closes the iteration
    /// after the last.
    fn retire_current_if_done(&mut self) {
        if self.ants[self.current].is_done() {
            let work = self.work();
            upkeep::after_ants(&mut self.pheromone, work);
            self.current += 1;
            if self.current == self.iteration_ants {
                self.end_iteration();
            }
        }
    }

    fn finish_iteration(&mut self) {
        if !self.in_iteration {
            self.begin_iteration();
        }
        // The ant already under way finishes on the sequential walker first.
        if self.ants[self.current].status() != AntStatus::Waiting {
            self.finish_ant();
            if !self.in_iteration {
                return;
            }
        }
        let moves_before = self.moves;
        let ants = self.current..self.iteration_ants;
        let moves = if self.spread_over_threads(ants.len()) {
            self.walk_in_parallel(ants.clone())
        } else if self.pheromone.unstored() {
            self.walk_storing_initial(ants.clone())
        } else {
            self.walk_in_turn(ants.clone())
        };
        self.moves += moves;
        self.current = ants.end;
        self.end_iteration();
        self.last_moves = self.moves - moves_before;
    }

    /// Whether the `ants` left of the iteration are expected to walk enough to be spread
    /// over threads: the last iteration's moves per ant (or the map's half-perimeter) times
    /// `ants` reaches [`Colony::set_parallel_min_moves`].
    fn spread_over_threads(&self, ants: usize) -> bool {
        let per_ant = match self.stats.last() {
            Some(s) if s.succeeded + s.dead > 0 => self.last_moves / (s.succeeded + s.dead) as u64,
            _ => (self.grid.rows() + self.grid.cols()) as u64,
        };
        let expected = per_ant.max(1) * ants as u64;
        rayon::current_num_threads() > 1 && ants >= 2 && expected >= self.parallel_min_moves
    }

    /// The iteration's `ants` walked in one chunk per thread, each chunk with its own
    /// visited marks; every ant still draws from its own stream, so the split does not
    /// change the result. Returns their moves.
    fn walk_in_parallel(&mut self, ants: Range<usize>) -> u64 {
        let chunk = ants.len().div_ceil(rayon::current_num_threads());
        let chunks = ants.len().div_ceil(chunk);
        while self.marks.len() < chunks + 1 {
            self.marks.push(Marks::new(&self.grid));
        }
        let (streams, iteration, first) = (&self.streams, self.done + 1, ants.start);
        let walk = Walk {
            nb: &self.nb,
            pheromone: &self.pheromone,
            heuristic: &self.heuristic,
            peaks: &self.peaks,
            settings: self.settings(),
        };
        self.ants[ants]
            .par_chunks_mut(chunk)
            .zip(self.marks[1..].par_iter_mut())
            .enumerate()
            .map(|(c, (ants, marks))| {
                let base = first + c * chunk;
                ants.iter_mut()
                    .enumerate()
                    .map(|(o, ant)| walk_ant(&walk, ant, marks, streams, iteration, base + o))
                    .sum::<u64>()
            })
            .sum()
    }

    /// The iteration's `ants` walked one after the other, the initial τ stored once they
    /// have walked enough (see [`upkeep::after_ants`]): while some of it is not stored (a
    /// large map). The loop of [`Colony::walk_in_turn`] has no such check between ants.
    fn walk_storing_initial(&mut self, ants: Range<usize>) -> u64 {
        let (iteration, settings, work) = (self.done + 1, self.settings(), self.work());
        let mut moves = 0;
        for index in ants {
            let walk = Walk {
                nb: &self.nb,
                pheromone: &self.pheromone,
                heuristic: &self.heuristic,
                peaks: &self.peaks,
                settings,
            };
            let (ant, marks) = (&mut self.ants[index], &mut self.marks[0]);
            moves += walk_ant(&walk, ant, marks, &self.streams, iteration, index);
            let walked = self.moves + moves - self.moves_at_begin;
            upkeep::after_ants(&mut self.pheromone, Work { walked, ..work });
        }
        moves
    }

    /// The iteration's `ants` walked one after the other on the sequential walker.
    fn walk_in_turn(&mut self, ants: Range<usize>) -> u64 {
        let walk = Walk {
            nb: &self.nb,
            pheromone: &self.pheromone,
            heuristic: &self.heuristic,
            peaks: &self.peaks,
            settings: self.settings(),
        };
        let (streams, iteration, first) = (&self.streams, self.done + 1, ants.start);
        let marks = &mut self.marks[0];
        self.ants[ants]
            .iter_mut()
            .enumerate()
            .map(|(o, ant)| walk_ant(&walk, ant, marks, streams, iteration, first + o))
            .sum()
    }

    fn begin_iteration(&mut self) {
        let p = &self.config.params;
        self.iteration_total = p.iterations;
        self.iteration_ants = p.ants;
        let start = self.start_cell;
        self.ants.truncate(self.iteration_ants);
        for a in &mut self.ants {
            a.reset(start);
        }
        while self.ants.len() < self.iteration_ants {
            self.ants.push(Ant::new(start));
        }
        self.current = 0;
        self.streams.prepare(self.done + 1, self.iteration_ants);
        self.q0 = self.q0_for(self.done + 1);
        self.moves_at_begin = self.moves;
        self.in_iteration = true;
    }

    /// The settings every move of the iteration reads.
    fn settings(&self) -> WalkSettings {
        WalkSettings {
            target: self.target_cell,
            cols: self.grid.cols(),
            guidance: self.guidance,
            deterministic: self.config.strategies.deterministic_transition,
            q0: self.q0,
            q0_threshold: threshold(self.q0),
            dead_end: self.config.strategies.dead_end,
            ahead: self.ahead,
        }
    }

    /// The work of the iteration under way, for the update policy ([`Upkeep`]).
    fn work(&self) -> Work {
        Work {
            walked: self.moves - self.moves_at_begin,
            remaining: self.iteration_total.saturating_sub(self.done + 1) as u64,
            cells: self.grid.len(),
        }
    }

    /// The end of an iteration, in the paper's steps (Algorithm 1, lines 48–51): the ants
    /// tallied, the iteration best and the best so far kept, the pheromone updated (Eq.
    /// 4–5: evaporation and the deposits of `deposit`'s ants; Eq. 12–13: the bounds), and
    /// the iteration's statistics recorded.
    fn end_iteration(&mut self) {
        let k = self.done + 1;
        let tally = Tally::of(
            &self.ants[..self.iteration_ants],
            &self.grid,
            self.config.strategies.best_tiebreak,
        );
        self.keep_best(tally.best, k);
        let deposits = deposits(
            &self.config,
            &self.ants[..self.iteration_ants],
            self.iteration_best.as_ref(),
            self.best.as_ref(),
        );
        let update = Update {
            rho: self.config.params.rho,
            deposits: &deposits,
            bounds: self.bounds(),
        };
        let work = self.work();
        let tables = (&mut self.pheromone, &mut self.heuristic);
        let ants = &self.ants[..self.iteration_ants];
        self.upkeep.update(tables, &self.nb, update, ants, work);
        self.record(k, &tally);
        self.done = k;
        self.in_iteration = false;
        self.current = 0;
    }

    /// The iteration best (the ant `best` of [`Tally`]) and, when it is better by
    /// `best_tiebreak` (SPEC 3), the best so far.
    fn keep_best(&mut self, best: Option<usize>, k: usize) {
        self.iteration_best = best.map(|i| self.found(&self.ants[i], k));
        let tiebreak = self.config.strategies.best_tiebreak;
        if let Some(ib) = &self.iteration_best {
            let better = match &self.best {
                None => true,
                Some(b) => tiebreak.replaces(ib.length, || ib.turns, b.length, || b.turns),
            };
            if better {
                self.best = Some(ib.clone());
            }
        }
    }

    /// Eq. 12–13 with mpl the iteration's shortest path, when `pheromone_bounds` is on;
    /// without a path this iteration, the bounds in force.
    fn bounds(&self) -> Option<(f64, f64)> {
        let p = &self.config.params;
        if !self.config.strategies.pheromone_bounds {
            return None;
        }
        match &self.iteration_best {
            Some(ib) if ib.length > 0.0 => Some(bounds(p.rho, ib.length, p.z)),
            _ => self.pheromone.limits(),
        }
    }

    /// The statistics of iteration `k` (SPEC 3).
    fn record(&mut self, k: usize, tally: &Tally) {
        let limits = self.pheromone.limits();
        self.stats.push(IterationStats {
            k,
            best: self.iteration_best.as_ref().map(|b| b.length),
            mean: (tally.succeeded > 0).then(|| tally.lengths / tally.succeeded as f64),
            best_so_far: self.best.as_ref().map(|b| b.length),
            succeeded: tally.succeeded,
            dead: tally.dead,
            q0: self.q0,
            tau_min: limits.map(|l| l.0),
            tau_max: limits.map(|l| l.1),
        });
    }

    fn found(&self, ant: &Ant, iteration: usize) -> FoundPath {
        let cells = ant.path().to_vec();
        let positions: Vec<Pos> = cells.iter().map(|&c| self.grid.pos(c)).collect();
        FoundPath {
            turns: turns(&positions),
            length: ant.length(),
            cells,
            iteration,
        }
    }

    fn q0_for(&self, k: usize) -> f64 {
        let p = &self.config.params;
        let s = &self.config.strategies;
        q0(s.q0_schedule, p.q0_initial, k, self.iteration_total, p.n)
    }

    // ----- live changes -------------------------------------------------------------

    /// Applies a new configuration. Numbers apply from the next move without a reset (M and
    /// K from the next iteration); a changed strategy, option or diagonal rule restarts the
    /// run with the same seed. Returns true when it restarted.
    pub fn reconfigure(&mut self, config: Config) -> Result<bool, ColonyError> {
        config.validate()?;
        if self.config.needs_restart(&config) {
            let threshold = self.parallel_min_moves;
            *self = Colony::new(&self.grid, self.start, self.target, config, self.seed)?;
            self.parallel_min_moves = threshold;
            return Ok(true);
        }
        let old = std::mem::replace(&mut self.config, config);
        let p = &self.config.params;
        let heuristic_inputs = |q: &super::params::Params| (q.beta, q.a, q.w_hmax, q.w_hmin, q.k);
        if heuristic_inputs(&old.params) != heuristic_inputs(p) {
            self.heuristic = Heuristic::new(
                &self.grid,
                self.start,
                self.target,
                p,
                &self.config.strategies,
            );
        }
        self.pheromone.set_alpha(p.alpha);
        if !self.in_iteration {
            self.iteration_total = p.iterations;
        }
        self.q0 = self.q0_for(self.done + 1);
        Ok(false)
    }

    /// The map edited while the run goes on (a live edit, SPEC 3 "Reproducibility": a
    /// replay makes it at the same position): the iteration, its ants and random streams,
    /// the statistics and the best paths so far are kept, and so is the pheromone of every
    /// edge that is still a move ([`Pheromone::carried_over`]: edges into new obstacles
    /// drop, edges new to the map start at their initial τ). The ant walking (if any)
    /// starts again from S, with its stream from the start, when it stands on a cell that
    /// changed; the others walk on, on the new map's moves (an ant already done keeps its
    /// path, and deposits on the edges of it that are still moves). `grid` must have the
    /// map's size; S and T stay where they are. Returns the ants restarted.
    ///
    /// In two halves for a caller that makes the slow one elsewhere (the workbench, on a
    /// large map, on a background thread): [`Colony::edited_from`] and
    /// [`Colony::continue_run`].
    pub fn edit_map(&mut self, grid: &Grid) -> Result<Vec<usize>, ColonyError> {
        let (old, new) = (
            (self.grid.rows(), self.grid.cols()),
            (grid.rows(), grid.cols()),
        );
        if old != new {
            return Err(ColonyError::EditedSize(new.0, new.1, old.0, old.1));
        }
        let (ends, config) = ((self.start, self.target), self.config.clone());
        let edited = Colony::edited_from(&self.pheromone, grid, ends, config, self.seed)?;
        let old = std::mem::replace(self, edited);
        Ok(self.continue_run(old))
    }

    /// The first half of [`Colony::edit_map`], which reads nothing of the run but its
    /// `pheromone`: a colony on the edited `grid` (the map's size) with that pheromone
    /// carried over, ready for [`Colony::continue_run`].
    pub fn edited_from(
        pheromone: &Pheromone,
        grid: &Grid,
        (start, target): (Pos, Pos),
        config: Config,
        seed: u64,
    ) -> Result<Colony, ColonyError> {
        let nonuniform = config.strategies.nonuniform_pheromone;
        let mut c = Colony::new(grid, start, target, config, seed)?;
        c.pheromone = Pheromone::carried_over(pheromone, grid, &c.nb, (start, target), nonuniform);
        Ok(c)
    }

    /// The second half of [`Colony::edit_map`]: this colony (made by
    /// [`Colony::edited_from`] from `old`'s pheromone, on a map of `old`'s size) takes
    /// over `old`'s run; the ant walking on a changed cell starts again. Returns the ants
    /// restarted.
    pub fn continue_run(&mut self, old: Colony) -> Vec<usize> {
        // Every field named, so that a new one has to be placed here: kept or rebuilt.
        let Colony {
            grid,
            nb: _,
            start: _,
            target: _,
            start_cell: _,
            target_cell: _,
            config: _,
            seed: _,
            streams,
            heuristic: _,
            pheromone: _,
            guidance: _,
            done,
            in_iteration,
            iteration_total,
            iteration_ants,
            q0,
            mut ants,
            current,
            marks,
            best,
            iteration_best,
            stats,
            moves,
            moves_at_begin,
            upkeep,
            ahead: _,
            peaks: _,
            last_moves,
            parallel_min_moves,
        } = old;
        let changed = |c: CellIndex| grid.blocked()[c] != self.grid.blocked()[c];
        let mut restarted = Vec::new();
        for (i, a) in ants.iter_mut().enumerate() {
            if a.status() == AntStatus::Walking && changed(a.position()) {
                a.reset(self.start_cell);
                restarted.push(i);
            }
        }
        (self.streams, self.done, self.in_iteration) = (streams, done, in_iteration);
        (self.iteration_total, self.iteration_ants, self.q0) =
            (iteration_total, iteration_ants, q0);
        (self.ants, self.current, self.marks) = (ants, current, marks);
        (self.best, self.iteration_best, self.stats) = (best, iteration_best, stats);
        (self.moves, self.moves_at_begin, self.upkeep) = (moves, moves_at_begin, upkeep);
        self.last_moves = last_moves;
        self.parallel_min_moves = parallel_min_moves;
        restarted
    }

    /// Starts over from iteration 1 with `seed` (same map and configuration): the run is
    /// the one [`Colony::new`] with `seed` would make, bit for bit. What depends only on
    /// the problem and the configuration is kept — the map's moves, η′ and the initial τ
    /// computed so far, the visited marks, the tables' memory — so that a batch of runs
    /// pays the set-up once per thread rather than once per run (on a 512×512 map,
    /// allocating and zeroing τ's 16 MB cost more than a run with `die`).
    pub fn restart(&mut self, seed: u64) {
        // Every field named, so that a new one has to be placed here: kept or reset.
        let Colony {
            grid: _,
            nb: _,
            start: _,
            target: _,
            start_cell: _,
            target_cell: _,
            config,
            seed: old_seed,
            streams,
            heuristic: _,
            pheromone,
            guidance: _,
            done,
            in_iteration,
            iteration_total,
            iteration_ants,
            q0: _,
            ants,
            current,
            marks: _,
            best,
            iteration_best,
            stats,
            moves,
            moves_at_begin,
            upkeep,
            ahead: _,
            peaks: _,
            last_moves,
            parallel_min_moves,
        } = self;
        pheromone.reset();
        *old_seed = seed;
        *streams = Streams::new(seed);
        *done = 0;
        *in_iteration = false;
        *iteration_total = config.params.iterations;
        *iteration_ants = config.params.ants;
        ants.clear();
        *current = 0;
        *best = None;
        *iteration_best = None;
        stats.clear();
        *moves = 0;
        *moves_at_begin = 0;
        *upkeep = Upkeep::default();
        *last_moves = 0;
        *parallel_min_moves = PARALLEL_MIN_MOVES;
        self.q0 = self.q0_for(1);
    }

    /// Makes every pheromone update eager or lazy (None: chosen per update, the default).
    /// Results do not depend on it; the `shortcuts` benchmarks compare the choices.
    #[doc(hidden)]
    pub fn force_eager_updates(&mut self, eager: Option<bool>) {
        self.upkeep.forced = eager;
    }

    /// Lets the ants skip the visited marks where they can (the default) or never.
    /// Results do not depend on it.
    #[cfg(test)]
    pub(crate) fn set_look_ahead(&mut self, on: bool) {
        self.ahead = on
            .then(|| Ahead::of(self.guidance, self.grid.cols()))
            .flatten();
    }

    #[cfg(test)]
    pub(crate) fn looks_ahead(&self) -> bool {
        self.ahead.is_some()
    }

    /// Spreads an iteration's ants over threads only when they are expected to make at
    /// least `moves` moves (0: always, when there are threads). Results do not depend on it.
    pub fn set_parallel_min_moves(&mut self, moves: u64) {
        self.parallel_min_moves = moves;
    }

    // ----- read-only view -----------------------------------------------------------

    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    pub fn start(&self) -> Pos {
        self.start
    }

    pub fn target(&self) -> Pos {
        self.target
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Iterations finished so far.
    pub fn iterations_done(&self) -> usize {
        self.done
    }

    /// The iteration under way (or the next one), 1-based.
    pub fn current_iteration(&self) -> usize {
        self.done + 1
    }

    /// K in force.
    pub fn iterations_total(&self) -> usize {
        if self.in_iteration {
            self.iteration_total
        } else {
            self.config.params.iterations
        }
    }

    pub fn is_finished(&self) -> bool {
        !self.in_iteration && self.done >= self.config.params.iterations
    }

    /// True between the first move of an iteration and its pheromone update.
    pub fn in_iteration(&self) -> bool {
        self.in_iteration
    }

    /// The ants of the iteration under way (or of the last one finished).
    pub fn ants(&self) -> &[Ant] {
        &self.ants[..self.ants.len().min(self.iteration_ants)]
    }

    /// Index of the ant that moves next (0 between iterations), unless the run is over.
    pub fn current_ant(&self) -> Option<usize> {
        if self.in_iteration {
            (self.current < self.iteration_ants).then_some(self.current)
        } else {
            (!self.is_finished()).then_some(0)
        }
    }

    /// The q0 in force.
    pub fn q0(&self) -> f64 {
        self.q0
    }

    pub fn pheromone(&self) -> &Pheromone {
        &self.pheromone
    }

    pub fn neighbourhood(&self) -> &Neighbourhood {
        &self.nb
    }

    /// Per cell, the largest τ on an edge entering it. From now on every update keeps the
    /// whole map up to date (see [`Pheromone`]), as the caller is likely to ask again.
    pub fn cell_pheromone(&self) -> Vec<f64> {
        self.upkeep.want_all();
        self.pheromone.cell_max(&self.nb)
    }

    pub fn best(&self) -> Option<&FoundPath> {
        self.best.as_ref()
    }

    /// The best path of the last finished iteration.
    pub fn iteration_best(&self) -> Option<&FoundPath> {
        self.iteration_best.as_ref()
    }

    pub fn stats(&self) -> &[IterationStats] {
        &self.stats
    }

    /// Ant moves made so far (steps and dead-end handling).
    pub fn moves(&self) -> u64 {
        self.moves
    }

    /// Positions of a path's cells.
    pub fn positions(&self, cells: &[CellIndex]) -> Vec<Pos> {
        cells.iter().map(|&c| self.grid.pos(c)).collect()
    }

    /// The first iteration whose best-so-far is as short as the run's final best.
    pub fn convergence_iteration(&self) -> Option<usize> {
        let best = self.best.as_ref()?.length;
        self.stats
            .iter()
            .find(|s| s.best_so_far.is_some_and(|b| b <= best + 1e-9))
            .map(|s| s.k)
    }

    /// The reference move ([`Reference`]) over this colony's map, settings and pheromone,
    /// with the q0 of the iteration under way (or of the next one).
    pub fn reference(&self) -> Reference<'_> {
        Reference {
            grid: &self.grid,
            start: self.start,
            target: self.target,
            config: &self.config,
            pheromone: &self.pheromone,
            q0: if self.in_iteration {
                self.q0
            } else {
                self.q0_for(self.done + 1)
            },
        }
    }

    /// The candidates of the ant about to move, by the reference move (None between
    /// iterations or when it has none left). A waiting ant is shown as if just launched at
    /// S: nothing visited but S.
    pub fn next_move(&self) -> Option<MoveView> {
        let i = self.current_ant()?;
        let ant = self.ants.get(i).filter(|_| self.in_iteration);
        let status = ant.map_or(AntStatus::Waiting, Ant::status);
        let (cell, last, travelled) = match (ant, status) {
            (_, AntStatus::Waiting) if self.start != self.target => (self.start, None, 0.0),
            (Some(a), AntStatus::Walking) => {
                (self.grid.pos(a.position()), a.last_step(), a.length())
            }
            _ => return None,
        };
        let visited = |p: Pos| match ant.filter(|_| status == AntStatus::Walking) {
            Some(a) => a.has_visited(&self.marks[0], self.grid.index(p)),
            None => p == self.start,
        };
        let stand = Stand {
            cell,
            last,
            travelled,
            visited: &visited,
        };
        let reference = self.reference();
        let all = reference.candidates(&stand);
        let fallback = !all.is_empty() && all.iter().all(|c| !c.guided);
        let considered = |c: &Candidate| fallback || c.guided;
        let weights: Vec<f64> = all.iter().map(|c| reference.weight(&stand, c)).collect();
        let total: f64 = all
            .iter()
            .zip(&weights)
            .filter(|(c, _)| considered(c))
            .map(|(_, w)| w)
            .sum();
        let candidates = all
            .iter()
            .zip(&weights)
            .map(|(c, &weight)| CandidateView {
                cell: c.cell,
                dir: c.dir,
                guided: c.guided,
                weight,
                probability: if considered(c) && total > 0.0 {
                    weight / total
                } else {
                    0.0
                },
            })
            .collect();
        Some(MoveView {
            ant: i,
            from: cell,
            candidates,
            fallback,
            q0: self.q0,
        })
    }

    /// The run's outcome so far.
    pub fn result(&self) -> RunResult {
        RunResult {
            found: self.best.is_some(),
            best_length: self.best.as_ref().map(|b| b.length),
            turns: self.best.as_ref().map(|b| b.turns),
            convergence_iteration: self.convergence_iteration(),
            seed: self.seed,
            path: self
                .best
                .as_ref()
                .map(|b| self.positions(&b.cells))
                .unwrap_or_default(),
            iterations: self.stats.clone(),
        }
    }
}

/// Launches ant `index` of `iteration` and walks it to T or its death; returns its moves.
fn walk_ant(
    walk: &Walk<'_>,
    ant: &mut Ant,
    marks: &mut Marks,
    streams: &Streams,
    iteration: usize,
    index: usize,
) -> u64 {
    ant.launch(streams, (iteration, index), marks, walk.settings.target);
    walk.walk_to_end(ant, marks)
}

/// The ants of a finished iteration, counted (SPEC 3).
struct Tally {
    /// Ants that reached T, and the sum of their lengths.
    succeeded: usize,
    lengths: f64,
    dead: usize,
    /// The iteration best by `best_tiebreak`: the ant that reached T on the shortest path
    /// (turns counted only on ties).
    best: Option<usize>,
}

impl Tally {
    fn of(ants: &[Ant], grid: &Grid, tiebreak: BestTiebreak) -> Tally {
        let path_turns = |a: &Ant| cell_turns(grid, a.path());
        let mut tally = Tally {
            succeeded: 0,
            lengths: 0.0,
            dead: 0,
            best: None,
        };
        // The best's turns, once counted.
        let mut best_turns = None;
        for (i, a) in ants.iter().enumerate() {
            match a.status() {
                AntStatus::Arrived => {}
                AntStatus::Dead => {
                    tally.dead += 1;
                    continue;
                }
                AntStatus::Waiting | AntStatus::Walking => continue,
            }
            tally.succeeded += 1;
            tally.lengths += a.length();
            let replaces = tally.best.is_none_or(|b| {
                let best = &ants[b];
                tiebreak.replaces(
                    a.length(),
                    || path_turns(a),
                    best.length(),
                    || *best_turns.get_or_insert_with(|| path_turns(best)),
                )
            });
            if replaces {
                tally.best = Some(i);
                best_turns = None;
            }
        }
        tally
    }
}

/// The paths that deposit after an iteration and their amounts Q/L (Eq. 5), by `deposit`:
/// every ant that reached T (Eq. 4–5 as printed), the iteration's best, or the best so far
/// (the max–min ant system).
fn deposits<'a>(
    config: &Config,
    ants: &'a [Ant],
    iteration_best: Option<&'a FoundPath>,
    best: Option<&'a FoundPath>,
) -> Vec<(&'a [CellIndex], f64)> {
    let q = config.params.q;
    match config.strategies.deposit {
        Deposit::All => ants
            .iter()
            .filter(|a| a.status() == AntStatus::Arrived)
            .filter_map(|a| deposit(a.path(), a.length(), q))
            .collect(),
        Deposit::IterationBest => iteration_best
            .into_iter()
            .filter_map(|b| deposit(&b.cells, b.length, q))
            .collect(),
        Deposit::BestSoFar => best
            .into_iter()
            .filter_map(|b| deposit(&b.cells, b.length, q))
            .collect(),
    }
}

/// Eq. 5's deposit of a path of length `len`: Q/L on its edges (none for a path of length 0).
fn deposit(path: &[CellIndex], len: f64, q: f64) -> Option<(&[CellIndex], f64)> {
    (len > 0.0).then(|| (path, q / len))
}

/// Turns of a path of single moves given by its cells (as [`turns`] counts them), without
/// allocating. On a map three or more columns wide the index difference of two
/// neighbouring cells, dr·cols + dc, names the step (dr, dc): comparing differences then
/// compares steps without turning indices into positions (a division each).
pub(crate) fn cell_turns(grid: &Grid, cells: &[CellIndex]) -> usize {
    if grid.cols() >= 3 {
        return cells
            .windows(3)
            .filter(|w| w[1].wrapping_sub(w[0]) != w[2].wrapping_sub(w[1]))
            .count();
    }
    let step = |a: CellIndex, b: CellIndex| {
        let (p, q) = (grid.pos(a), grid.pos(b));
        (
            q.row as isize - p.row as isize,
            q.col as isize - p.col as isize,
        )
    };
    cells
        .windows(3)
        .filter(|w| step(w[0], w[1]) != step(w[1], w[2]))
        .count()
}

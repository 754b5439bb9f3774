//! What the inspector shows, read from the colony: of a cell, τ on its eight outgoing edges
//! and why an edge is no move (off the map, a wall, a corner the diagonal rule forbids, a
//! cell the moving ant has visited), η′ of each move from there (by the engine's reference
//! move, the plain Eq. 3 / Eq. 6–8), how many ants went through it this iteration and in
//! all, how many died there, and — on the moving ant's cell — each candidate's chance and
//! the greedy one it takes with probability q0 ([`odds`], also the map's candidate
//! overlay); of an iteration, its line of the statistics in B (and A).

use super::timeline::{Deaths, Visits};
use crate::colony::walk::Stand;
use crate::colony::{Ant, AntStatus, CandidateView, Colony, IterationStats};
use crate::grid::{Dir, Pos, euclidean};

/// What the inspector is open on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Inspect {
    Cell(Pos),
    /// The cell of the ant about to move (S between iterations), following it.
    MovingAnt,
    /// Iteration k (1-based) of the run.
    Iteration(usize),
}

/// One candidate of the moving ant and its chance of being the next cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Odds {
    pub cell: Pos,
    pub dir: Dir,
    /// Survived direction guidance (or the guidance fell back to all candidates).
    pub kept: bool,
    /// The chance of this move: Eq. 9's greedy choice with probability q0, else Eq. 2's
    /// roulette wheel.
    pub chance: f64,
    /// The greedy (argmax) candidate the ant takes with probability q0.
    pub greedy: bool,
}

/// The moving ant's candidates with the chance of each, and the q0 in force (0 when the
/// deterministic transition is off or the guidance fell back to the roulette wheel): a
/// greedy candidate among `t` tied ones has q0/t besides its share (1 − q0)·p of the wheel.
pub fn odds(c: &Colony) -> Option<(Vec<Odds>, f64)> {
    let m = c.next_move()?;
    let greedy_on = c.config().strategies.deterministic_transition && !m.fallback;
    let q0 = if greedy_on { m.q0 } else { 0.0 };
    let considered = |k: &CandidateView| k.guided || m.fallback;
    let best = m
        .candidates
        .iter()
        .filter(|k| considered(k))
        .map(|k| k.weight)
        .fold(f64::NEG_INFINITY, f64::max);
    let ties = m
        .candidates
        .iter()
        .filter(|k| considered(k) && k.weight == best)
        .count()
        .max(1);
    let odds = m
        .candidates
        .iter()
        .map(|k| {
            let greedy = q0 > 0.0 && considered(k) && k.weight == best;
            let chance = (1.0 - q0) * k.probability + if greedy { q0 / ties as f64 } else { 0.0 };
            Odds {
                cell: k.cell,
                dir: k.dir,
                kept: considered(k),
                chance,
                greedy,
            }
        })
        .collect();
    Some((odds, q0))
}

/// Why an edge out of a cell is no move, or that it is one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EdgeKind {
    /// The neighbour is off the map.
    Off,
    /// The neighbour is an obstacle.
    Wall,
    /// The diagonal rule forbids it (a corner is cut).
    Corner,
    /// The moving ant has visited the neighbour (its tabu list).
    Visited,
    /// A move (`guided`: kept by direction guidance, always with guidance off).
    Move { guided: bool },
}

/// One of the eight edges out of a cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub dir: Dir,
    /// The neighbour, if on the map.
    pub to: Option<Pos>,
    pub kind: EdgeKind,
    /// τ on the edge (0 on one that no move may take).
    pub tau: f64,
    /// η′ of the step (Eq. 6, or η of Eq. 3 without the adaptive heuristic), for the ant
    /// standing there when it is the moving ant's cell, else for a first step from there
    /// (no turn, as far walked as a straight line from S). None for no move.
    pub eta: Option<f64>,
    /// On the moving ant's cell: the chance that it steps here next.
    pub odds: Option<Odds>,
}

/// What the inspector shows of a cell.
#[derive(Clone, Debug, PartialEq)]
pub struct CellFacts {
    pub cell: Pos,
    pub free: bool,
    /// In direction order ([`Dir::ALL`]).
    pub edges: Vec<Edge>,
    /// Ants of the iteration under way (or of the last one) whose path went through it.
    pub visits_now: u64,
    /// ... of the whole run so far.
    pub visits_all: u64,
    /// Ants that died there, in the run so far.
    pub died: u64,
    /// The ant about to move stands there (or leaves S next): its index, and the q0 of its
    /// greedy choice (0 when it has none).
    pub moving_ant: Option<(usize, f64)>,
}

/// The facts of `cell` in `colony` (with the run's `deaths` and `visits` so far, counted
/// at the end of each iteration finished).
pub fn cell_facts(colony: &Colony, deaths: &Deaths, visits: &Visits, cell: Pos) -> CellFacts {
    let grid = colony.grid();
    let i = grid.index(cell);
    let free = grid.is_free(cell);
    let ants = colony.ants();
    let live = colony.in_iteration();
    let visits_now = ants.iter().filter(|a| a.path().contains(&i)).count() as u64;
    let dead_now = ants
        .iter()
        .filter(|a| a.status() == AntStatus::Dead && a.position() == i)
        .count() as u64;
    let next = colony.next_move().filter(|m| m.from == cell);
    // The ant about to move: its turn and the distance it walked are what its η′ reads
    // (an ant still waiting at S has neither).
    let walking = next
        .as_ref()
        .and_then(|m| ants.get(m.ant))
        .filter(|a| live && a.status() == AntStatus::Walking);
    let odds = next.as_ref().and_then(|_| odds(colony));
    let no_visits = |_: Pos| false;
    let stand = Stand {
        cell,
        last: walking.and_then(Ant::last_step),
        travelled: match (&next, walking) {
            (_, Some(a)) => a.length(),
            (Some(_), None) => 0.0,
            (None, _) => euclidean(colony.start(), cell),
        },
        visited: &no_visits,
    };
    let reference = colony.reference();
    let moves = reference.candidates(&stand);
    let edges = Dir::ALL
        .into_iter()
        .map(|dir| {
            let to = grid.step(cell, dir);
            let mv = moves.iter().find(|c| c.dir == dir).filter(|_| free);
            let candidate = next
                .as_ref()
                .and_then(|m| m.candidates.iter().find(|c| c.dir == dir));
            let kind = match (to, mv) {
                (None, _) => EdgeKind::Off,
                (Some(q), None) if !grid.is_free(q) => EdgeKind::Wall,
                (Some(_), None) => EdgeKind::Corner,
                (Some(_), Some(_)) if next.is_some() && candidate.is_none() => EdgeKind::Visited,
                (Some(_), Some(c)) => EdgeKind::Move { guided: c.guided },
            };
            Edge {
                dir,
                to,
                kind,
                tau: if free {
                    colony.pheromone().tau(i, dir.index())
                } else {
                    0.0
                },
                eta: mv.map(|c| reference.eta(&stand, c)),
                odds: odds
                    .as_ref()
                    .and_then(|(o, _)| o.iter().find(|o| o.dir == dir).copied()),
            }
        })
        .collect();
    CellFacts {
        cell,
        free,
        edges,
        visits_now,
        visits_all: visits.of(i) + if live { visits_now } else { 0 },
        died: deaths.at(i) + if live { dead_now } else { 0 },
        moving_ant: next.map(|m| (m.ant, odds.as_ref().map_or(0.0, |o| o.1))),
    }
}

/// What the inspector shows of an iteration: its statistics in B, and in A when a
/// reference is pinned (and has finished it).
#[derive(Clone, Debug, PartialEq)]
pub struct IterationFacts {
    pub k: usize,
    /// K of the run.
    pub of: usize,
    pub b: Option<IterationStats>,
    pub a: Option<IterationStats>,
}

/// The facts of iteration `k` of B (and of A, when given).
pub fn iteration_facts(b: &Colony, a: Option<&Colony>, k: usize) -> IterationFacts {
    let of = |c: &Colony| c.stats().get(k.wrapping_sub(1)).cloned();
    IterationFacts {
        k,
        of: b.iterations_total(),
        b: of(b),
        a: a.and_then(of),
    }
}

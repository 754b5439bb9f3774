//! The guided optimum (SPEC 3): the shortest walk an ant can make under the active direction
//! guidance (its rule and reference), the diagonal rule and `dead_end = die`. No colony with
//! these settings can do better, so the gap between it and A* is structural and the gap
//! between a colony and it is the search's ([`gap_split`]).
//!
//! An ant's candidates are its free unvisited neighbours, only the guided ones (the colony's
//! own [`Guidance::mask_at`]) when any of those is free, so what it may do next depends on
//! its whole visited set. The planner is an A* over states (the cell c of a walk and its
//! visited set V), exact when its budget suffices, otherwise a proven lower bound. What it
//! rests on, each proven where it is built:
//!
//! - **Bounded rounds** ([`search`]). A round looks only for walks of length at most U, so
//!   it either finds the optimum (when it is at most U) or proves every walk longer; U grows
//!   from a lower bound until one does. A state at c needs only completions of at most
//!   R = U − AT_S(c), where AT_S(c) bounds every walk from S to c. Call a walk from the state
//!   *within the bound* when its length plus the map distance from its end to T is at most R.
//! - **The future of a state** ([`closure`]): a graph G of cells over-approximating every
//!   walk within the bound — guided moves to unvisited cells, and every move from a cell
//!   whose fallback can open (each unvisited guided neighbour can reach it in G, and none is
//!   T), then trimmed by the lower bounds below to what a walk within the bound can use.
//!   Every walk within the bound follows G's edges, and stands at an open cell whenever all
//!   of that cell's guided neighbours are visited. T not in G: the state is dropped.
//! - **Merging** by the key (c, the visited cells among those G *observes*: the guided
//!   neighbours of its cells, every neighbour of its open ones). Two states with one key
//!   have the same completions within the bound: along a completion w of the one, every
//!   prefix is a walk within the bound of the other too (by induction), so it lies in both
//!   graphs, both observe the cells the next step depends on, and the keys agree there. The
//!   visited set alone would merge little (walks towards T never share one), and merging by
//!   subsets is unsound (more visited cells can open a fallback that fewer keep shut).
//! - **The lower bound** ([`bound`]): per cell of G, labels bounding the length walked when
//!   a walk stands there — at all, with its fallback open, having been higher in a guidance
//!   potential — so that going back against the guidance pays for the chain of fallbacks
//!   it needs. Admissible, not always consistent: f takes the parent's when larger
//!   (pathmax), and a state reached again by a shorter walk opens again.
//!
//! Under direction guidance the cells behind a walk are rarely observed, so walks reaching c
//! in different ways merge; with guidance off G is c's component, the bound is exact and the
//! search walks straight down a shortest path (the A* length).
//!
//! `dead_end = backtrack` is not modelled: the guided optimum is defined under `die`
//! (SPEC 3), and a backtracking ant, whose dead-end cells stay marked, can take fallbacks a
//! dying one cannot, so it may beat this length.
mod bound;
mod closure;
mod gap;
mod search;

pub use gap::{GapSplit, gap_split};

use super::params::Config;
use super::walk::Guidance;
use crate::grid::{CellIndex, Grid, Neighbourhood, Pos};
use bound::{LABELS, Label, potentials};
use search::Entry;
use std::collections::BinaryHeap;
use std::f64::consts::SQRT_2;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How much search the planner may spend before it settles for a lower bound.
#[derive(Clone, Debug)]
pub struct Budget {
    /// Distinct states kept (each costs roughly 100 bytes): bounds memory.
    pub max_states: usize,
    /// Wall-clock limit; `None` for none.
    pub max_time: Option<Duration>,
    /// Set from another thread to stop the search at its next state (the workbench's Esc or a
    /// newer setting); it then ends as if its budget had run out.
    pub cancel: Option<Arc<AtomicBool>>,
}

impl PartialEq for Budget {
    /// Budgets are equal when they allow the same search (the cancel flag is not compared).
    fn eq(&self, other: &Self) -> bool {
        self.max_states == other.max_states && self.max_time == other.max_time
    }
}

impl Budget {
    /// The search must stop now: its cancel flag is set.
    pub fn cancelled(&self) -> bool {
        self.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
    }
}

impl Default for Budget {
    /// A million states and 30 seconds: every public 20×20 map needs far less.
    fn default() -> Self {
        Budget {
            max_states: 1_000_000,
            max_time: Some(Duration::from_secs(30)),
            cancel: None,
        }
    }
}

/// A walk an ant can make from S to T.
#[derive(Clone, Debug, PartialEq)]
pub struct GuidedWalk {
    pub length: f64,
    /// Every cell from S to T, both included.
    pub path: Vec<Pos>,
}

/// What the search proved.
#[derive(Clone, Debug, PartialEq)]
pub enum GuidedOutcome {
    /// The shortest walk a guided ant can make.
    Exact(GuidedWalk),
    /// The space is exhausted and no walk reaches T: every guided walk dies.
    EveryWalkDies,
    /// The budget ran out: every guided walk is at least `lower_bound` long (+∞ never; a
    /// proven finite bound). `best` is the shortest walk found so far, if any.
    Bound {
        lower_bound: f64,
        best: Option<GuidedWalk>,
    },
}

impl GuidedOutcome {
    /// The walk found (exact, or the best so far when the budget ran out).
    pub fn walk(&self) -> Option<&GuidedWalk> {
        match self {
            GuidedOutcome::Exact(w) => Some(w),
            GuidedOutcome::Bound { best, .. } => best.as_ref(),
            GuidedOutcome::EveryWalkDies => None,
        }
    }

    /// True when the search finished (exact length, or every walk dies).
    pub fn is_exact(&self) -> bool {
        !matches!(self, GuidedOutcome::Bound { .. })
    }

    /// A proven lower bound on every guided walk's length (`None` when no walk exists).
    pub fn lower_bound(&self) -> Option<f64> {
        match self {
            GuidedOutcome::Exact(w) => Some(w.length),
            GuidedOutcome::Bound { lower_bound, .. } => Some(*lower_bound),
            GuidedOutcome::EveryWalkDies => None,
        }
    }
}

/// The planner's answer with what it cost.
#[derive(Clone, Debug, PartialEq)]
pub struct GuidedOptimum {
    pub outcome: GuidedOutcome,
    /// States whose successors were generated.
    pub expanded: usize,
    /// Distinct states kept.
    pub states: usize,
    pub seconds: f64,
}

/// The guided optimum from `start` to `target` under `config`'s direction guidance
/// (`direction_guidance`, `guidance_rule`, `guidance_reference`) and `diagonal` rule, always
/// with `dead_end = die` (see the module comment). Start and target must be free cells;
/// otherwise every walk dies.
pub fn guided_optimum(
    grid: &Grid,
    start: Pos,
    target: Pos,
    config: &Config,
    budget: &Budget,
) -> GuidedOptimum {
    let clock = Instant::now();
    let nb = Neighbourhood::new(grid, config.params.diagonal);
    let guidance = Guidance::new(&config.strategies, start, target);
    let (outcome, expanded, states) = if !grid.is_free(start) || !grid.is_free(target) {
        (Found::None, 0, 0)
    } else if start == target {
        (Found::Exact(vec![grid.index(start)]), 0, 1)
    } else {
        let mut space = Space::new(grid, &nb, guidance, grid.index(target));
        space.search(grid.index(start), budget, clock)
    };
    let outcome = match outcome {
        Found::Exact(cells) => GuidedOutcome::Exact(walk_of(grid, &cells)),
        Found::None => GuidedOutcome::EveryWalkDies,
        Found::Bound(lb, best) => GuidedOutcome::Bound {
            lower_bound: lb,
            best: best.map(|cells| walk_of(grid, &cells)),
        },
    };
    GuidedOptimum {
        outcome,
        expanded,
        states,
        seconds: clock.elapsed().as_secs_f64(),
    }
}

fn walk_of(grid: &Grid, cells: &[CellIndex]) -> GuidedWalk {
    let path: Vec<Pos> = cells.iter().map(|&c| grid.pos(c)).collect();
    GuidedWalk {
        length: crate::grid::path_length(&path),
        path,
    }
}

/// The search's result in cells.
enum Found {
    Exact(Vec<CellIndex>),
    None,
    Bound(f64, Option<Vec<CellIndex>>),
}

/// A length as (orthogonal steps, diagonal steps): equal lengths are equal pairs, and the
/// `f64` of a pair is always computed the same way, so ties are exact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Steps {
    orth: u32,
    diag: u32,
}

impl Steps {
    #[inline]
    fn step(self, d: usize) -> Steps {
        if d & 1 == 1 {
            Steps {
                diag: self.diag + 1,
                ..self
            }
        } else {
            Steps {
                orth: self.orth + 1,
                ..self
            }
        }
    }

    /// "No such walk": larger than every length, and absorbing under `plus`.
    const INF: Steps = Steps {
        orth: u32::MAX,
        diag: 0,
    };

    #[inline]
    fn is_finite(self) -> bool {
        self != Steps::INF
    }

    #[inline]
    fn plus(self, o: Steps) -> Steps {
        if !self.is_finite() || !o.is_finite() {
            return Steps::INF;
        }
        Steps {
            orth: self.orth + o.orth,
            diag: self.diag + o.diag,
        }
    }

    #[inline]
    fn max(self, o: Steps) -> Steps {
        if o.len() > self.len() { o } else { self }
    }

    #[inline]
    fn min_len(self, o: Steps) -> Steps {
        if o.len() < self.len() { o } else { self }
    }

    #[inline]
    fn len(self) -> f64 {
        f64::from(self.orth) + f64::from(self.diag) * SQRT_2
    }
}

/// Generation-tagged cell flags: cleared in O(1) by starting a new generation.
struct Tags {
    tag: Vec<u32>,
    generation: u32,
}

impl Tags {
    fn new(cells: usize) -> Tags {
        Tags {
            tag: vec![0; cells],
            generation: 0,
        }
    }

    fn clear(&mut self) {
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.tag.fill(0);
            self.generation = 1;
        }
    }

    #[inline]
    fn has(&self, i: CellIndex) -> bool {
        self.tag[i] == self.generation
    }

    #[inline]
    fn set(&mut self, i: CellIndex) {
        self.tag[i] = self.generation;
    }

    #[inline]
    fn unset(&mut self, i: CellIndex) {
        self.tag[i] = 0;
    }
}

/// The map's tables and the scratch buffers of the closure computation.
struct Space<'a> {
    nb: &'a Neighbourhood,
    cols: usize,
    target: CellIndex,
    /// Allowed guided directions per cell (all allowed ones when guidance is off).
    guided: Vec<u8>,
    /// Cells visited by the state being expanded.
    visited: Tags,
    in_graph: Tags,
    fallback: Tags,
    cells: Vec<CellIndex>,
    queue: Vec<CellIndex>,
    checks: Vec<CellIndex>,
    newly: Vec<CellIndex>,
    /// Union–find of cells known to be strongly connected: `link[u]` when `joined.has(u)`.
    joined: Tags,
    link: Vec<u32>,
    /// For a cell of G: the allowed directions to unvisited neighbours.
    free: Vec<u8>,
    /// For a cell of G: those of `free` whose neighbour G may enter (all of them unless
    /// the search is bounded, see `limit`).
    reach: Vec<u8>,
    /// The closure's cell and how much longer a walk from it may be (∞: unbounded).
    origin: CellIndex,
    limit: f64,
    // Tarjan's strongly connected components.
    numbered: Tags,
    on_stack: Tags,
    number: Vec<u32>,
    low: Vec<u32>,
    component: Vec<u32>,
    scc_stack: Vec<CellIndex>,
    calls: Vec<(CellIndex, u8)>,
    // The lower bound's labels per cell.
    labelled: Tags,
    labels: Vec<[Steps; LABELS]>,
    lab_heap: BinaryHeap<Label>,
    /// See [`potentials`].
    potentials: Vec<(i32, i32)>,
    /// The shortest distance from each cell to T on the map (visits ignored).
    to_target: Vec<Steps>,
    /// The bound of the current round on a walk's length, and per cell the least length of
    /// a walk from S to it (see [`Space::bound_to`]).
    upper: f64,
    from_start: Vec<f64>,
    nb_free_cells: usize,
    kept: Tags,
    kept_open: Tags,
    key: Vec<u32>,
}

impl<'a> Space<'a> {
    fn new(
        grid: &Grid,
        nb: &'a Neighbourhood,
        guidance: Option<Guidance>,
        target: CellIndex,
    ) -> Self {
        let cols = grid.cols();
        let n = grid.len();
        let guided = (0..n)
            .map(|u| nb.mask(u) & guidance.map_or(0xFF, |g| g.mask_at(u, target, cols)))
            .collect();
        Space {
            nb,
            cols,
            target,
            guided,
            visited: Tags::new(n),
            in_graph: Tags::new(n),
            fallback: Tags::new(n),
            cells: Vec::new(),
            queue: Vec::new(),
            checks: Vec::new(),
            newly: Vec::new(),
            joined: Tags::new(n),
            link: vec![0; n],
            free: vec![0; n],
            reach: vec![0; n],
            origin: 0,
            limit: f64::INFINITY,
            numbered: Tags::new(n),
            on_stack: Tags::new(n),
            number: vec![0; n],
            low: vec![0; n],
            component: vec![0; n],
            scc_stack: Vec::new(),
            calls: Vec::new(),
            labelled: Tags::new(n),
            labels: vec![[Steps::INF; LABELS]; n],
            lab_heap: BinaryHeap::new(),
            to_target: distances_to(nb, target, n),
            upper: f64::INFINITY,
            from_start: vec![0.0; n],
            nb_free_cells: grid.free_count(),
            kept: Tags::new(n),
            kept_open: Tags::new(n),
            potentials: match guidance {
                Some(Guidance::Fixed(mask)) => potentials(mask),
                _ => Vec::new(),
            },
            key: Vec::new(),
        }
    }

    /// The directions in `dirs` whose neighbour of `u` is not visited.
    #[inline]
    fn unvisited(&self, u: CellIndex, dirs: u8) -> u8 {
        let mut out = 0;
        let mut bits = dirs;
        while bits != 0 {
            let d = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            if !self.visited.has(self.nb.neighbour(u, d)) {
                out |= 1 << d;
            }
        }
        out
    }

    /// The ant's candidates at `u` (SPEC 3.1, as `Walk::advance`): the unvisited guided
    /// neighbours when there is one, else all unvisited neighbours.
    #[inline]
    fn candidates(&self, u: CellIndex) -> u8 {
        match self.unvisited(u, self.guided[u]) {
            0 => self.unvisited(u, self.nb.mask(u) & !self.guided[u]),
            g => g,
        }
    }

    /// The directions whose neighbour of `u` the future walks look at: the guided ones,
    /// all of them once u's fallback is open (none at T, where walks end).
    #[inline]
    fn observed(&self, u: CellIndex) -> u8 {
        if u == self.target {
            0
        } else if self.fallback.has(u) {
            self.nb.mask(u)
        } else {
            self.guided[u]
        }
    }

    /// The edges of G out of `u` (a cell of G), as directions.
    #[inline]
    fn edges(&self, u: CellIndex) -> u8 {
        self.observed(u) & self.reach[u]
    }

    fn octile(&self, a: CellIndex, b: CellIndex) -> Steps {
        let dr = (a / self.cols).abs_diff(b / self.cols) as u32;
        let dc = (a % self.cols).abs_diff(b % self.cols) as u32;
        Steps {
            orth: dr.max(dc) - dr.min(dc),
            diag: dr.min(dc),
        }
    }
}

/// Dijkstra from `target` over the allowed moves (they are symmetric under every diagonal
/// rule): the shortest distance of every cell to T, visits ignored; `Steps::INF` when none.
fn distances_to(nb: &Neighbourhood, target: CellIndex, n: usize) -> Vec<Steps> {
    let mut dist = vec![Steps::INF; n];
    let mut heap = BinaryHeap::new();
    dist[target] = Steps::default();
    heap.push(Entry {
        f: 0.0,
        g: Steps::default(),
        id: target as u32,
    });
    while let Some(e) = heap.pop() {
        let u = e.id as CellIndex;
        if e.g != dist[u] {
            continue;
        }
        for (d, v) in nb.moves(u) {
            let g = e.g.step(d);
            if g.len() < dist[v].len() {
                dist[v] = g;
                heap.push(Entry {
                    f: g.len(),
                    g,
                    id: v as u32,
                });
            }
        }
    }
    dist
}

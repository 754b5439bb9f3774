//! The guided optimum (SPEC 3): the shortest walk an ant can make under the active direction
//! guidance (its rule and reference), the diagonal rule and `dead_end = die`. No colony with
//! these settings can do better, so the gap between it and A* is structural and the gap
//! between a colony and it is the search's ([`gap_split`]).
//!
//! An ant's candidates are its free, unvisited neighbours, only the guided ones when any of
//! those is free (the colony's own [`Guidance::mask_at`]), so what it may do next depends on
//! the whole visited set. The planner is an A* over states (cell, visited set), made
//! tractable by two facts proven below; it is exact when its budget suffices and otherwise
//! returns a proven lower bound.
//!
//! **The future of a state.** From (c, V) let G be the smallest graph on cells such that
//! (1) c is in G; (2) from every cell u ≠ T of G, the guided moves to free cells not in V are
//! edges; (3) from a cell u ≠ T of G whose unvisited guided neighbours U_u (those not in V)
//! exclude T and all lie in u's strongly connected component of G (so u can be reached from
//! each of them), every move to a free cell not in V is an edge. Every walk an ant can still
//! make from (c, V) follows edges of G: by induction on its steps, a guided step is a rule-2
//! edge; a fallback step at u means every g in U_u was visited earlier on the walk, and the
//! walk went from g to u along edges of G, so rule 3 applies to u (T never lies on the walk
//! before its end). G is computed as a least fixpoint (rules 2–3, strongly connected
//! components by Tarjan, repeated until no cell gains its fallback).
//!
//! *Pruning:* T not in G means every walk from the state dies, so it is dropped.
//! *Bound:* h = the shortest distance from c to T in G is admissible, and consistent: after a
//! step to c′, the child's graph is a subgraph of the parent's (each rule's condition only
//! gets harder when c′ joins V, and c′ →* u in the child's graph gives c′ ~ u in the
//! parent's), so h(c) ≤ d(c, c′) + h(c′). A* with it pops T first with the optimal length,
//! and the smallest f left in the open list is a lower bound whenever it stops.
//! *Merging:* the walk from (c, V) only ever looks at the cells G observes — the guided
//! neighbours of its cells, and every neighbour of those with a fallback — and G itself is
//! computed from those alone, so two states with the same c and the same visited cells among
//! the observed ones have identical futures: the key is (c, V ∩ observed). Merging by the
//! visited set alone is not enough (monotone walks never share one), and merging by subsets
//! is unsound (more visited cells may enable a fallback that fewer forbid).
//!
//! Under direction guidance most walks only move towards T, and G then holds only the cells
//! ahead of c; the cells behind, where walks differ, are not observed, so all walks reaching
//! c that way merge into one state. With guidance off G is c's whole component, h is the
//! exact remaining optimum and the search walks straight down an A* path.
//!
//! `dead_end = backtrack` is not modelled: the guided optimum is defined under `die`
//! (SPEC 3), and a backtracking ant, whose dead-end cells stay marked, can take fallbacks a
//! dying one cannot, so it may beat this length.

use super::ant::Guidance;
use super::params::Config;
use crate::grid::{CellIndex, Grid, Neighbourhood, Pos};
use rustc_hash::FxHashMap;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::SQRT_2;
use std::fmt;
use std::time::{Duration, Instant};

/// How much search the planner may spend before it settles for a lower bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    /// Distinct states kept (each costs roughly 100 bytes): bounds memory.
    pub max_states: usize,
    /// Wall-clock limit; `None` for none.
    pub max_time: Option<Duration>,
}

impl Default for Budget {
    /// A million states and 30 seconds: every public 20×20 map needs far less.
    fn default() -> Self {
        Budget {
            max_states: 1_000_000,
            max_time: Some(Duration::from_secs(30)),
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

const NONE: u32 = u32::MAX;

/// One state of the A*: a representative walk (by its parent link) to `cell`.
struct Node {
    cell: u32,
    parent: u32,
    g: Steps,
    closed: bool,
}

/// An open-list entry: smallest f first, then the deeper one (larger g), then the older.
struct Entry {
    f: f64,
    g: Steps,
    id: u32,
}

impl PartialEq for Entry {
    fn eq(&self, o: &Entry) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl Eq for Entry {}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Entry) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Entry {
    /// A max-heap pops the greatest, so "greater" means "expand first".
    fn cmp(&self, o: &Entry) -> Ordering {
        o.f.total_cmp(&self.f)
            .then_with(|| self.g.len().total_cmp(&o.g.len()))
            .then_with(|| o.id.cmp(&self.id))
    }
}

/// The lower bound's three labels per cell (see `Space::lower_bound`).
const AT: usize = 0;
const FALLBACK: usize = 1;
const AFTER_FALLBACK: usize = 2;

/// A label in the lower bound's queue: smallest `order` (value + octile distance to T)
/// first.
struct Label {
    order: f64,
    v: Steps,
    kind: u8,
    cell: u32,
}

impl PartialEq for Label {
    fn eq(&self, o: &Label) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl Eq for Label {}

impl PartialOrd for Label {
    fn partial_cmp(&self, o: &Label) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Label {
    fn cmp(&self, o: &Label) -> Ordering {
        o.order
            .total_cmp(&self.order)
            .then_with(|| o.kind.cmp(&self.kind))
            .then_with(|| o.cell.cmp(&self.cell))
    }
}

/// A potential for a fixed guided mask: signs (sx, sy) such that every guided step
/// (dx, dy) in paper coordinates has sx·dx + sy·dy ≥ 0, so φ = sx·x + sy·y never decreases
/// along guided steps (both rules have one for a fixed mask: `either` keeps φ on its two
/// extra steps). `None` when there is no useful one (guidance off).
fn potential(mask: u8) -> Option<(i32, i32)> {
    use crate::grid::Dir;
    let has = |d: Dir| mask & (1 << d.index()) != 0;
    let sign = |plus: Dir, minus: Dir| i32::from(has(plus)) - i32::from(has(minus));
    let (sx, sy) = (sign(Dir::E, Dir::W), sign(Dir::N, Dir::S));
    let monotone = Dir::ALL.into_iter().filter(|&d| has(d)).all(|d| {
        let (dx, dy) = d.paper_delta();
        sx * dx + sy * dy >= 0
    });
    (monotone && (sx, sy) != (0, 0)).then_some((sx, sy))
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
    // Tarjan's strongly connected components.
    numbered: Tags,
    on_stack: Tags,
    number: Vec<u32>,
    low: Vec<u32>,
    component: Vec<u32>,
    scc_stack: Vec<CellIndex>,
    calls: Vec<(CellIndex, u8)>,
    // The lower bound's labels (AT, FALLBACK, AFTER_FALLBACK) per cell.
    labelled: Tags,
    labels: Vec<[Steps; 3]>,
    lab_heap: BinaryHeap<Label>,
    /// See [`potential`].
    potential: Option<(i32, i32)>,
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
            numbered: Tags::new(n),
            on_stack: Tags::new(n),
            number: vec![0; n],
            low: vec![0; n],
            component: vec![0; n],
            scc_stack: Vec::new(),
            calls: Vec::new(),
            labelled: Tags::new(n),
            labels: vec![[Steps::INF; 3]; n],
            lab_heap: BinaryHeap::new(),
            potential: match guidance {
                Some(Guidance::Fixed(mask)) => potential(mask),
                _ => None,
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
        self.observed(u) & self.free[u]
    }

    fn add(&mut self, u: CellIndex) {
        self.in_graph.set(u);
        self.cells.push(u);
        self.queue.push(u);
        self.free[u] = self.unvisited(u, self.nb.mask(u));
        // Rule 3 with no unvisited guided neighbour at all: the fallback is open now.
        if u != self.target && self.free[u] & self.guided[u] == 0 {
            self.fallback.set(u);
        }
    }

    /// Whether G has the edge from `x` (a cell of G) in direction `d`.
    #[inline]
    fn has_edge(&self, x: CellIndex, d: usize) -> bool {
        self.edges(x) & (1 << d) != 0
    }

    /// Adds the targets of `u`'s edges to G, and joins `u` with every target that has an
    /// edge back (a two-cycle: the pair is strongly connected).
    fn process(&mut self, u: CellIndex) {
        let mut bits = self.edges(u);
        while bits != 0 {
            let d = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let v = self.nb.neighbour(u, d);
            if !self.in_graph.has(v) {
                self.add(v);
            } else if self.has_edge(v, (d + 4) & 7) && self.join(u, v) {
                // Rule 3 may now hold at u, v and the cells they are guided neighbours of.
                for w in [u, v] {
                    self.checks.push(w);
                    let mut around = self.nb.mask(w);
                    while around != 0 {
                        let e = around.trailing_zeros() as usize;
                        around &= around - 1;
                        let x = self.nb.neighbour(w, e);
                        if self.guided[x] & (1 << ((e + 4) & 7)) != 0 && self.in_graph.has(x) {
                            self.checks.push(x);
                        }
                    }
                }
            }
        }
    }

    /// Opens the fallback of `u` (rule 3) and queues its new edges.
    fn open_fallback(&mut self, u: CellIndex) {
        self.fallback.set(u);
        self.queue.push(u);
    }

    /// Processes queued cells and rule-3 checks (against the joined sets) until none is left.
    fn drain(&mut self) {
        loop {
            if let Some(u) = self.queue.pop() {
                self.process(u);
            } else if let Some(x) = self.checks.pop() {
                if self.in_graph.has(x)
                    && x != self.target
                    && !self.fallback.has(x)
                    && self.fallback_opens(x, |s, g, x| s.find(g) == s.find(x))
                {
                    self.open_fallback(x);
                }
            } else {
                break;
            }
        }
    }

    /// The least fixpoint G of the module comment for the state (c, visited). Returns the
    /// distance from c to T in G, or `None` when T is not in G (every walk dies); fills
    /// `self.key` with the state's key.
    ///
    /// Two-cycles found while G grows are joined in a union–find (a set of it is always
    /// strongly connected), which opens most fallbacks at once (along a wall, one after
    /// the other); Tarjan's components over the whole of G then find those that need a
    /// longer cycle, until none opens.
    fn closure(&mut self, c: CellIndex) -> Option<Steps> {
        self.in_graph.clear();
        self.fallback.clear();
        self.joined.clear();
        self.cells.clear();
        self.checks.clear();
        self.add(c);
        loop {
            self.drain();
            self.components();
            self.newly.clear();
            for i in 0..self.cells.len() {
                let u = self.cells[i];
                if u != self.target
                    && !self.fallback.has(u)
                    && self.fallback_opens(u, |s, g, u| s.component[g] == s.component[u])
                {
                    self.newly.push(u);
                }
            }
            if self.newly.is_empty() {
                break;
            }
            for i in 0..self.newly.len() {
                self.open_fallback(self.newly[i]);
            }
        }
        if !self.in_graph.has(self.target) {
            return None;
        }
        let h = self.lower_bound(c)?;
        self.key.clear();
        self.key.push(c as u32);
        for i in 0..self.cells.len() {
            let u = self.cells[i];
            // The visited neighbours among the observed ones.
            let mut bits = self.observed(u) & !self.free[u];
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                self.key.push(self.nb.neighbour(u, d) as u32);
            }
        }
        self.key[1..].sort_unstable();
        self.key.dedup();
        Some(h)
    }

    /// Rule 3 at `u`: every unvisited guided neighbour g is not T and `same(g, u)` (g
    /// reaches u).
    fn fallback_opens(
        &mut self,
        u: CellIndex,
        same: impl Fn(&mut Self, CellIndex, CellIndex) -> bool,
    ) -> bool {
        let mut bits = self.free[u] & self.guided[u];
        while bits != 0 {
            let d = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let g = self.nb.neighbour(u, d);
            if g == self.target || !same(self, g, u) {
                return false;
            }
        }
        true
    }

    /// The representative of `u`'s joined set (with path halving).
    fn find(&mut self, mut u: CellIndex) -> CellIndex {
        while self.joined.has(u) {
            let up = self.link[u] as CellIndex;
            if self.joined.has(up) {
                self.link[u] = self.link[up];
            }
            u = up;
        }
        u
    }

    /// Joins the sets of `a` and `b`; false when they were one already.
    fn join(&mut self, a: CellIndex, b: CellIndex) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        self.joined.set(ra);
        self.link[ra] = rb as u32;
        true
    }

    /// Tarjan's strongly connected components of G (iterative), into `self.component`.
    fn components(&mut self) {
        self.numbered.clear();
        self.on_stack.clear();
        let mut counter = 0u32;
        for i in 0..self.cells.len() {
            let root = self.cells[i];
            if self.numbered.has(root) {
                continue;
            }
            self.open(root, &mut counter);
            while let Some(&mut (u, ref mut rest)) = self.calls.last_mut() {
                if *rest != 0 {
                    let d = rest.trailing_zeros() as usize;
                    *rest &= *rest - 1;
                    let v = self.nb.neighbour(u, d);
                    if !self.numbered.has(v) {
                        self.open(v, &mut counter);
                    } else if self.on_stack.has(v) {
                        self.low[u] = self.low[u].min(self.number[v]);
                    }
                    continue;
                }
                self.calls.pop();
                if self.low[u] == self.number[u] {
                    while let Some(w) = self.scc_stack.pop() {
                        self.on_stack.unset(w);
                        self.component[w] = u as u32;
                        if w == u {
                            break;
                        }
                    }
                }
                if let Some(&(p, _)) = self.calls.last() {
                    self.low[p] = self.low[p].min(self.low[u]);
                }
            }
        }
    }

    fn open(&mut self, u: CellIndex, counter: &mut u32) {
        self.numbered.set(u);
        self.on_stack.set(u);
        self.number[u] = *counter;
        self.low[u] = *counter;
        *counter += 1;
        self.scc_stack.push(u);
        let edges = self.edges(u);
        self.calls.push((u, edges));
    }

    fn octile(&self, a: CellIndex, b: CellIndex) -> Steps {
        let dr = (a / self.cols).abs_diff(b / self.cols) as u32;
        let dc = (a % self.cols).abs_diff(b % self.cols) as u32;
        Steps {
            orth: dr.max(dc) - dr.min(dc),
            diag: dr.min(dc),
        }
    }

    /// φ of the guidance potential (see [`potential`]) at `u`.
    #[inline]
    fn phi(&self, (sx, sy): (i32, i32), u: CellIndex) -> i64 {
        i64::from(sx) * (u % self.cols) as i64 - i64::from(sy) * (u / self.cols) as i64
    }

    /// Lowers label `kind` of `u` to `v` (and queues it) when `v` is smaller.
    #[inline]
    fn relax(&mut self, kind: usize, u: CellIndex, v: Steps) {
        if !self.labelled.has(u) {
            self.labelled.set(u);
            self.labels[u] = [Steps::INF; 3];
        }
        if v.len() < self.labels[u][kind].len() {
            self.labels[u][kind] = v;
            self.lab_heap.push(Label {
                order: v.plus(self.octile(u, self.target)).len(),
                v,
                kind: kind as u8,
                cell: u as u32,
            });
        }
    }

    #[inline]
    fn label(&self, kind: usize, u: CellIndex) -> Steps {
        if self.labelled.has(u) {
            self.labels[u][kind]
        } else {
            Steps::INF
        }
    }

    /// The entry rule of FALLBACK(y) through the edge p → y (see `lower_bound`).
    fn enter_open(&mut self, c: CellIndex, y: CellIndex, p: CellIndex, d: usize) {
        if y == self.target || y == c {
            return;
        }
        let pending = self.free[y] & self.guided[y];
        if pending == 0 {
            return; // FALLBACK(y) = AT(y), set when AT(y) is final.
        }
        let guided_step = self.guided[p] & (1 << d) != 0;
        let mut v = self.label(if guided_step { AT } else { FALLBACK }, p);
        let mut bits = pending;
        while bits != 0 && v.is_finite() {
            let e = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let g = self.nb.neighbour(y, e);
            if g == p {
                continue;
            }
            if g == self.target {
                return; // T is never visited before the walk's end.
            }
            // g was visited before p: the walk went c → g → p.
            v = v.max(self.octile(c, g).plus(self.octile(g, p)));
            if let Some(w) = self.potential
                && self.phi(w, p) < self.phi(w, g)
            {
                // ... and from g back to p against the guidance: a fallback on the way.
                v = v.max(self.label(AFTER_FALLBACK, p));
            }
        }
        if v.is_finite() {
            self.relax(FALLBACK, y, v.step(d));
        }
    }

    /// A lower bound on the length of every walk from `c` to T, or `None` when no walk
    /// reaches T. Three labels per cell of G, each a lower bound on the length walked
    /// when a walk stands there: AT(u) always; FALLBACK(u) when all of U_u is visited (u's
    /// fallback is open); AFTER_FALLBACK(u) when the walk took a fallback step before.
    /// - AT(v) ≤ AT(u) + d(u,v) for a guided edge, FALLBACK(u) + d(u,v) for another;
    /// - FALLBACK(u) = AT(u) when U_u is empty; otherwise, entering u from p, every g of U_u
    ///   other than p was visited before p: the walk went c → g → p → u, at least
    ///   octile(c,g) + octile(g,p); when the guidance has a potential φ that guided steps
    ///   never decrease and φ(p) < φ(g), the way from g to p took a fallback step, so the
    ///   walk at p is also at least AFTER_FALLBACK(p);
    /// - AFTER_FALLBACK(v) ≤ FALLBACK(u) + d(u,v) for an unguided edge, AFTER_FALLBACK(u) +
    ///   d(u,v) for any edge.
    ///
    /// Every bound holds along every real walk (by induction on its steps), and each rule's
    /// value is at least its inputs plus a step, so Knuth's generalisation of Dijkstra's
    /// algorithm computes the least values in one pass; ordered by value + octile distance
    /// to T (consistent, as in A*: a rule's value grows by its last step, which is at least
    /// the drop in that distance), it stops as soon as AT(T) is final. This is what makes a long fallback
    /// chain (along a wall, back against the guidance) cost what it costs, where the plain
    /// distance in G would take its last step for free.
    fn lower_bound(&mut self, c: CellIndex) -> Option<Steps> {
        self.labelled.clear();
        self.lab_heap.clear();
        self.relax(AT, c, Steps::default());
        if self.free[c] & self.guided[c] == 0 {
            self.relax(FALLBACK, c, Steps::default());
        }
        while let Some(Label { v, kind, cell, .. }) = self.lab_heap.pop() {
            let (x, kind) = (cell as CellIndex, kind as usize);
            if v != self.labels[x][kind] {
                continue;
            }
            if x == self.target {
                if kind == AT {
                    return Some(v);
                }
                continue;
            }
            let edges = self.edges(x);
            let guided = self.guided[x];
            match kind {
                AT => {
                    if x != c && self.free[x] & guided == 0 {
                        self.relax(FALLBACK, x, v);
                    }
                    self.follow(c, x, v, edges & guided, &[AT]);
                }
                FALLBACK => self.follow(c, x, v, edges & !guided, &[AT, AFTER_FALLBACK]),
                _ => self.follow(c, x, v, edges, &[AFTER_FALLBACK]),
            }
        }
        None
    }

    /// From a final label `v` at `x`: relaxes `kinds` of the targets of `dirs`, and the
    /// entry rules of their FALLBACK labels through x.
    fn follow(&mut self, c: CellIndex, x: CellIndex, v: Steps, dirs: u8, kinds: &[usize]) {
        let mut bits = dirs;
        while bits != 0 {
            let d = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let y = self.nb.neighbour(x, d);
            for &k in kinds {
                self.relax(k, y, v.step(d));
            }
            self.enter_open(c, y, x, d);
        }
    }

    /// Marks the cells of node `id`'s walk as visited.
    fn mark_walk(&mut self, nodes: &[Node], id: u32) {
        self.visited.clear();
        let mut at = id;
        while at != NONE {
            self.visited.set(nodes[at as usize].cell as CellIndex);
            at = nodes[at as usize].parent;
        }
    }

    /// The A* over states from `start`: (outcome, expanded, states).
    fn search(
        &mut self,
        start: CellIndex,
        budget: &Budget,
        clock: Instant,
    ) -> (Found, usize, usize) {
        self.visited.clear();
        self.visited.set(start);
        let Some(h0) = self.closure(start) else {
            return (Found::None, 0, 0);
        };
        let mut nodes = vec![Node {
            cell: start as u32,
            parent: NONE,
            g: Steps::default(),
            closed: false,
        }];
        let mut index: FxHashMap<Box<[u32]>, u32> = FxHashMap::default();
        index.insert(self.key.clone().into_boxed_slice(), 0);
        let goal_key: Box<[u32]> = Box::new([self.target as u32]);
        let mut open = BinaryHeap::new();
        open.push(Entry {
            f: h0.len(),
            g: Steps::default(),
            id: 0,
        });
        let mut expanded = 0;
        while let Some(e) = open.pop() {
            let node = &nodes[e.id as usize];
            if node.closed || node.g != e.g {
                continue;
            }
            let cell = node.cell as CellIndex;
            if cell == self.target {
                let cells = walk_cells(&nodes, e.id);
                return (Found::Exact(cells), expanded, nodes.len());
            }
            let out_of_time = budget.max_time.is_some_and(|t| clock.elapsed() >= t);
            if nodes.len() >= budget.max_states || out_of_time {
                // e is the open state with the smallest f: no walk is shorter.
                let best = index.get(&goal_key).map(|&id| walk_cells(&nodes, id));
                return (Found::Bound(e.f, best), expanded, nodes.len());
            }
            nodes[e.id as usize].closed = true;
            expanded += 1;
            self.mark_walk(&nodes, e.id);
            let mut bits = self.candidates(cell);
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let next = self.nb.neighbour(cell, d);
                let g = e.g.step(d);
                let h = if next == self.target {
                    self.key.clear();
                    self.key.push(next as u32);
                    Steps::default()
                } else {
                    self.visited.set(next);
                    let h = self.closure(next);
                    self.visited.unset(next);
                    match h {
                        Some(h) => h,
                        None => continue,
                    }
                };
                let id = match index.get(self.key.as_slice()) {
                    Some(&id) => {
                        let old = &mut nodes[id as usize];
                        if g.len() >= old.g.len() {
                            continue;
                        }
                        // A shorter walk to the same state (closed ones too: the bound is
                        // admissible but need not be consistent, so the state opens again).
                        old.g = g;
                        old.parent = e.id;
                        old.closed = false;
                        id
                    }
                    None => {
                        let id = nodes.len() as u32;
                        nodes.push(Node {
                            cell: next as u32,
                            parent: e.id,
                            g,
                            closed: false,
                        });
                        index.insert(self.key.clone().into_boxed_slice(), id);
                        id
                    }
                };
                // Pathmax: f never decreases along a walk (a child's f is still a lower
                // bound on every walk through it, as its parent's is).
                open.push(Entry {
                    f: e.f.max(g.plus(h).len()),
                    g,
                    id,
                });
            }
        }
        (Found::None, expanded, nodes.len())
    }
}

/// The cells of node `id`'s walk, S first.
fn walk_cells(nodes: &[Node], id: u32) -> Vec<CellIndex> {
    let mut cells = Vec::new();
    let mut at = id;
    while at != NONE {
        cells.push(nodes[at as usize].cell as CellIndex);
        at = nodes[at as usize].parent;
    }
    cells.reverse();
    cells
}

/// How far a colony's best path is above A*, and how much of that gap no colony under the
/// same guidance and `die` could close (structural: A* → guided optimum) and how much is
/// the search's (guided optimum → colony). Percentages are of the A* length; a range when
/// the guided optimum is only bounded. `Display` gives the sentence the user reads.
#[derive(Clone, Debug, PartialEq)]
pub struct GapSplit {
    /// The colony above A*, in % (`None`: the colony found no path).
    pub above_astar: Option<f64>,
    /// The structural part in %, as [low, high] (equal when the guided optimum is exact).
    pub structural: Option<[f64; 2]>,
    /// The search's part in %, as [low, high].
    pub search: Option<[f64; 2]>,
    text: String,
}

impl fmt::Display for GapSplit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

/// Relative tolerance for "equal lengths" (lengths are sums of 1 and √2).
const SAME: f64 = 1e-9;

fn pct(x: f64) -> String {
    format!("{x:.2} %")
}

/// Splits a colony's gap to A* (`astar`, the shortest length; > 0) using the guided optimum
/// (`None` when it was not computed) — e.g. "3.73 % above A*, all of it structural (guided
/// optimum 39.3137)" or "1.20 % above A*, 0 % structural: a search gap". A colony below the
/// guided optimum is possible only when it does not walk under guidance and `die` (e.g.
/// `dead_end = backtrack`), and the text says so.
pub fn gap_split(astar: f64, guided: Option<&GuidedOutcome>, colony: Option<f64>) -> GapSplit {
    let rel = |len: f64| (len - astar) / astar * 100.0;
    let same = |x: f64, y: f64| (x - y).abs() <= SAME * astar.max(1.0);
    let mut split = GapSplit {
        above_astar: colony.map(rel),
        structural: None,
        search: None,
        text: String::new(),
    };
    let Some(c) = colony else {
        split.text = match guided {
            None => "no path found".into(),
            Some(GuidedOutcome::EveryWalkDies) => {
                split.structural = Some([f64::INFINITY; 2]);
                "no path: every guided walk dies here (structural; try dead_end = backtrack)".into()
            }
            Some(o) => match o.walk() {
                Some(w) => format!(
                    "no path found, though a guided walk of {:.4} exists: a search failure",
                    w.length
                ),
                None => format!(
                    "no path found; the guided optimum is at least {:.4} (its budget ran out \
                     before deciding whether any guided walk reaches T)",
                    o.lower_bound().unwrap_or(astar)
                ),
            },
        };
        return split;
    };
    let total = rel(c);
    let above = if same(c, astar) {
        "0.00 % above A*".to_string()
    } else {
        format!("{} above A*", pct(total))
    };
    split.text = match guided {
        None => above,
        Some(GuidedOutcome::EveryWalkDies) => format!(
            "{above}, though every guided walk dies under dead_end = die: this colony does \
             not walk under guidance and die"
        ),
        Some(GuidedOutcome::Exact(w)) if c < w.length && !same(c, w.length) => format!(
            "{above}, below the guided optimum {:.4}: this colony does not walk under \
             guidance and dead_end = die",
            w.length
        ),
        Some(GuidedOutcome::Exact(w)) => {
            let s = if same(w.length, astar) {
                0.0
            } else {
                rel(w.length)
            };
            let r = if same(c, w.length) { 0.0 } else { total - s };
            split.structural = Some([s; 2]);
            split.search = Some([r; 2]);
            match (s > 0.0, r > 0.0) {
                (false, false) => format!("{above}: a shortest path"),
                (true, false) => format!(
                    "{above}, all of it structural (guided optimum {:.4})",
                    w.length
                ),
                (false, true) => format!("{above}, 0 % structural: a search gap"),
                (true, true) => format!(
                    "{above}: {} structural (guided optimum {:.4}), {} search",
                    pct(s),
                    w.length,
                    pct(r)
                ),
            }
        }
        Some(GuidedOutcome::Bound { lower_bound, best }) => {
            let lb = *lower_bound;
            if c < lb && !same(c, lb) {
                format!(
                    "{above}, below the guided optimum's proven bound {lb:.4}: this colony \
                     does not walk under guidance and dead_end = die"
                )
            } else {
                // The optimum lies in [lb, min(best, c)]: the colony's own path is a
                // guided walk when it walks under guidance and die.
                let ub = best.as_ref().map_or(c, |w| w.length.min(c));
                let lo = rel(lb).max(0.0);
                let hi = rel(ub).max(lo);
                split.structural = Some([lo, hi]);
                split.search = Some([total - hi, total - lo]);
                format!(
                    "{above}, {} to {} structural (guided optimum between {lb:.4} and \
                     {ub:.4}: its budget ran out)",
                    pct(lo),
                    pct(hi)
                )
            }
        }
    };
    split
}

//! One ant and its move: candidates (free, unvisited, allowed by `diagonal`), direction
//! guidance (3.1) with its roulette fallback, the pseudo-random proportional rule (Eq. 9)
//! with the q0 schedule (Eq. 10), and the roulette wheel (Eq. 2).
//!
//! A move allocates nothing: candidates live in fixed arrays of eight, and visited cells are
//! marked with a per-ant generation number in a reusable [`Marks`] buffer, so the cost of an
//! ant is proportional to its path, not to the map.

use super::heuristic::{Eta, Heuristic, LazyEtas};
use super::params::{DeadEnd, GuidanceReference, GuidanceRule, Q0Schedule, Strategies};
use super::pheromone::{CellEdges, Pheromone, Reader};
use crate::grid::{CellIndex, Dir, Grid, Neighbourhood, Pos};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::SQRT_2;

/// Where an ant is in its walk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AntStatus {
    /// Not yet sent out this iteration (it waits at S).
    Waiting,
    Walking,
    /// Reached T.
    Arrived,
    /// Ran out of candidates.
    Dead,
}

/// The generator an ant draws from: xoshiro256++, a small fast generator (a draw is a few
/// instructions, with no block to refill), seeded from ChaCha8 so that every ant starts at
/// an unrelated point of its 2²⁵⁶ − 1 period.
pub type AntRng = Xoshiro256PlusPlus;

/// The random stream of ant `ant` in iteration `iteration` of a run with `seed`: xoshiro256++
/// seeded with the 32 bytes at byte 32·ant of ChaCha8 stream `iteration` keyed by the seed.
/// Portable and independent of threads and of how the run is stepped.
pub fn ant_rng(seed: u64, iteration: usize, ant: usize) -> AntRng {
    Streams::new(seed).of(iteration, ant)
}

/// The ants' streams of one run: the seed is expanded into a ChaCha8 key once, and each
/// ant's seed is read from that key's stream of its iteration (what [`ant_rng`] returns).
/// The seeds of an iteration's ants are read in one pass when it begins ([`Streams::prepare`]),
/// a ChaCha8 block refill per eight ants rather than one per ant.
#[derive(Clone, Debug)]
pub struct Streams {
    keyed: ChaCha8Rng,
    /// The iteration whose seeds `seeds` holds, one per ant in order.
    iteration: usize,
    seeds: Vec<[u8; 32]>,
}

impl Streams {
    pub fn new(seed: u64) -> Self {
        Streams {
            keyed: ChaCha8Rng::seed_from_u64(seed),
            iteration: 0,
            seeds: Vec::new(),
        }
    }

    /// Reads the seeds of the first `ants` ants of `iteration`.
    pub fn prepare(&mut self, iteration: usize, ants: usize) {
        let mut rng = self.keyed.clone();
        rng.set_stream(iteration as u64);
        self.seeds.clear();
        self.seeds.extend((0..ants).map(|_| {
            let mut seed = [0; 32];
            rng.fill_bytes(&mut seed);
            seed
        }));
        self.iteration = iteration;
    }

    /// The stream of ant `ant` in iteration `iteration`.
    pub fn of(&self, iteration: usize, ant: usize) -> AntRng {
        match self.seeds.get(ant) {
            Some(&seed) if iteration == self.iteration => AntRng::from_seed(seed),
            _ => AntRng::from_seed(self.seed_of(iteration, ant)),
        }
    }

    /// The seed of one ant, read where it lies in the stream (8 words per ant).
    fn seed_of(&self, iteration: usize, ant: usize) -> [u8; 32] {
        let mut rng = self.keyed.clone();
        rng.set_stream(iteration as u64);
        rng.set_word_pos(8 * ant as u128);
        let mut seed = [0; 32];
        rng.fill_bytes(&mut seed);
        seed
    }
}

/// One draw split at q0 (Eq. 9): q = m·2⁻⁵³ < q0 (the integer m below `threshold`), or else
/// the uniform number in [0, 1) that the same draw gives above it, (m − t)/(2⁵³ − t) — given
/// q ≥ q0, m is uniform over t..2⁵³, so this is the roulette's own uniform number and a move
/// with a choice takes one draw, not two. q < q0 (not ≤, SPEC's wording) so that q0 = 0 never
/// and q0 = 1 always takes the best candidate.
pub enum Split {
    Below,
    Above(f64),
}

impl Split {
    #[inline(always)]
    pub fn of(rng: &mut AntRng, threshold: u64) -> Split {
        Split::at(rng.next_u64() >> 11, threshold)
    }

    /// The split of the 53-bit integer `m` (what [`uniform`] scales by 2⁻⁵³).
    #[inline(always)]
    pub fn at(m: u64, threshold: u64) -> Split {
        if m < threshold {
            Split::Below
        } else {
            // Both integers are below 2⁵³, so exact as f64, and the correctly rounded
            // quotient (m − t)/(2⁵³ − t) ≤ 1 − 1/(2⁵³ − t) stays below 1.
            Split::Above((m - threshold) as f64 / ((1u64 << 53) - threshold) as f64)
        }
    }
}

/// For [`Split`]: [`uniform`] gives m·2⁻⁵³ for an integer m < 2⁵³, and m·2⁻⁵³ < q exactly
/// when m < ⌈q·2⁵³⌉ (q·2⁵³ is exact: a power-of-two scaling). `q` in [0, 1].
pub fn threshold(q: f64) -> u64 {
    (q * (1u64 << 53) as f64).ceil() as u64
}

/// A uniform number in [0, 1) from the top 53 bits of one draw.
#[inline]
pub fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// q0 for iteration `k` (1-based) of `kk` (Eq. 10). The printed second branch
/// `(2k − 0.4K)/2 · q0_initial` exceeds 1, so it is read as `(2k − 0.4K)/(2K)` (SPEC 3).
pub fn q0(schedule: Q0Schedule, q0_initial: f64, k: usize, kk: usize, n: f64) -> f64 {
    let (k, kk) = (k as f64, kk as f64);
    let v = match schedule {
        Q0Schedule::Constant => q0_initial,
        Q0Schedule::Linear => (kk - k) / kk * q0_initial,
        Q0Schedule::Paper if k < n * kk => (kk - k) / kk * q0_initial,
        Q0Schedule::Paper => (2.0 * k - 0.4 * kk) / (2.0 * kk) * q0_initial,
    };
    v.clamp(0.0, 1.0)
}

/// The directions that direction guidance keeps (3.1), as a bit set over [`Dir`] indices,
/// for the signs `(sx, sy)` of the guiding vector in paper coordinates (y up).
pub fn guided_mask(sx: i32, sy: i32, rule: GuidanceRule) -> u8 {
    Dir::ALL
        .into_iter()
        .filter(|d| {
            let (dx, dy) = d.paper_delta();
            match rule {
                GuidanceRule::Both => dx * sx >= 0 && dy * sy >= 0,
                GuidanceRule::Either => dx * sx > 0 || dy * sy > 0,
            }
        })
        .fold(0u8, |m, d| m | (1 << d.index()))
}

/// Reusable visited marks: cell `c` is visited by the current ant when its mark equals
/// `generation`. The marks of a row-major map of `cols` columns are stored after `cols + 1`
/// unused ones and before as many, so that the eight neighbours of every cell, off the map
/// or not, can be read without a test (see [`Marks::free_around`]); the unused marks stay 0,
/// a generation no ant has.
#[derive(Clone, Debug)]
pub struct Marks {
    marks: Vec<u32>,
    cols: usize,
    generation: u32,
}

impl Marks {
    pub fn new(grid: &Grid) -> Self {
        let cols = grid.cols();
        Marks {
            marks: vec![0; grid.len() + 2 * (cols + 1)],
            cols,
            generation: 0,
        }
    }

    /// A fresh generation for a new ant (clearing only when the counter wraps).
    fn next_generation(&mut self) -> u32 {
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.marks.fill(0);
            self.generation = 1;
        }
        self.generation
    }

    /// Where the mark of `cell` is kept.
    #[inline(always)]
    fn slot(&self, cell: CellIndex) -> usize {
        cell + self.cols + 1
    }

    #[inline]
    pub fn is_visited(&self, cell: CellIndex, generation: u32) -> bool {
        self.marks[self.slot(cell)] == generation
    }

    #[inline]
    fn mark(&mut self, cell: CellIndex, generation: u32) {
        let slot = self.slot(cell);
        self.marks[slot] = generation;
    }

    /// The directions out of `cell` whose neighbour the ant of `generation` has not
    /// visited, as a bit set over all eight (a neighbour off the map counts as not visited:
    /// the cell's move mask leaves it out). Three rows of three marks, read with no branch:
    /// an ant that wanders reads most of them, and a loop over the directions asked for
    /// waited on a branch per direction (on a 512×512 map, where the marks are rarely in
    /// cache, the loop was a fifth of the walk).
    #[inline(always)]
    fn free_around(&self, cell: CellIndex, generation: u32) -> u8 {
        let row = |first: usize| -> [u32; 3] {
            self.marks[first..first + 3]
                .try_into()
                .expect("a slice of three")
        };
        let nw = self.slot(cell) - self.cols - 1;
        let (above, here, below) = (row(nw), row(nw + self.cols), row(nw + 2 * self.cols));
        let free = |mark: u32, d: usize| u8::from(mark != generation) << d;
        free(here[2], Dir::E.index())
            | free(above[2], Dir::NE.index())
            | free(above[1], Dir::N.index())
            | free(above[0], Dir::NW.index())
            | free(here[0], Dir::W.index())
            | free(below[0], Dir::SW.index())
            | free(below[1], Dir::S.index())
            | free(below[2], Dir::SE.index())
    }
}

/// One ant of the current iteration.
#[derive(Clone, Debug)]
pub struct Ant {
    path: Vec<CellIndex>,
    /// The last cell of `path`: where the ant is.
    pos: CellIndex,
    length: f64,
    status: AntStatus,
    last_dir: Option<u8>,
    generation: u32,
    backtracks: u32,
    /// The highest potential (see [`Ahead`], fixed for a colony) of a cell the ant has
    /// visited; `i64::MIN` when launched (its walk sets it).
    peak: i64,
    rng: AntRng,
}

impl Ant {
    pub fn new(start: CellIndex) -> Self {
        // Room for a walk across a 128×128 map before the path first grows: a restarted
        // colony's ants are new, and each doubling from one cell is a reallocation.
        let mut path = Vec::with_capacity(256);
        path.push(start);
        Ant {
            path,
            pos: start,
            length: 0.0,
            status: AntStatus::Waiting,
            last_dir: None,
            generation: 0,
            backtracks: 0,
            peak: i64::MIN,
            // A placeholder: `launch` gives the ant its stream.
            rng: AntRng::seed_from_u64(0),
        }
    }

    /// The cells walked so far, S first; its last cell is where the ant is.
    pub fn path(&self) -> &[CellIndex] {
        &self.path
    }

    pub fn position(&self) -> CellIndex {
        self.pos
    }

    /// Length walked so far (of the current path, after any backtracking).
    pub fn length(&self) -> f64 {
        self.length
    }

    pub fn status(&self) -> AntStatus {
        self.status
    }

    /// Steps taken back from dead ends (with `dead_end = backtrack`).
    pub fn backtracks(&self) -> u32 {
        self.backtracks
    }

    pub fn is_done(&self) -> bool {
        matches!(self.status, AntStatus::Arrived | AntStatus::Dead)
    }

    /// Puts the ant back at S, waiting, keeping its buffer.
    pub(crate) fn reset(&mut self, start: CellIndex) {
        self.path.clear();
        self.path.push(start);
        self.pos = start;
        self.length = 0.0;
        self.status = AntStatus::Waiting;
        self.last_dir = None;
        self.backtracks = 0;
        self.peak = i64::MIN;
    }

    /// Sends the ant out from S as ant `index` of `iteration`, with its own random stream.
    pub(crate) fn launch(
        &mut self,
        streams: &Streams,
        (iteration, index): (usize, usize),
        marks: &mut Marks,
        target: CellIndex,
    ) {
        let start = self.path[0];
        self.reset(start);
        self.rng = streams.of(iteration, index);
        self.generation = marks.next_generation();
        marks.mark(start, self.generation);
        self.status = if start == target {
            AntStatus::Arrived
        } else {
            AntStatus::Walking
        };
    }
}

/// What every move of one iteration reads: the tables and the settings in force.
pub struct Walk<'a> {
    pub nb: &'a Neighbourhood,
    pub pheromone: &'a Pheromone,
    pub heuristic: &'a Heuristic,
    /// The moves from each cell at an ant's peak (see [`PeakMoves`]); may be empty.
    pub peaks: &'a PeakMoves,
    pub settings: WalkSettings,
}

/// The plain values a move needs besides the tables.
#[derive(Clone, Copy, Debug)]
pub struct WalkSettings {
    pub target: CellIndex,
    pub cols: usize,
    /// Guidance: `None` when off; otherwise the fixed mask (reference = start) or the rule
    /// to apply from the current cell.
    pub guidance: Option<Guidance>,
    pub deterministic: bool,
    pub q0: f64,
    /// [`threshold`]`(q0)`.
    pub q0_threshold: u64,
    pub dead_end: DeadEnd,
    /// The potential that lets a move skip the visited marks ([`Ahead::of`] the guidance,
    /// fixed for a colony); None when there is none, and in the tests that check it
    /// changes nothing.
    pub ahead: Option<Ahead>,
}

#[derive(Clone, Copy, Debug)]
pub enum Guidance {
    Fixed(u8),
    FromCurrent(GuidanceRule),
}

impl Guidance {
    /// The guidance of a run from `start` to `target` (3.1): `None` when it is off.
    pub fn new(s: &Strategies, start: Pos, target: Pos) -> Option<Guidance> {
        s.direction_guidance.then(|| match s.guidance_reference {
            GuidanceReference::Start => {
                let sx = (target.col as i64 - start.col as i64).signum() as i32;
                let sy = (start.row as i64 - target.row as i64).signum() as i32;
                Guidance::Fixed(guided_mask(sx, sy, s.guidance_rule))
            }
            GuidanceReference::Current => Guidance::FromCurrent(s.guidance_rule),
        })
    }

    /// The guided directions at cell `cur` of a map with `cols` columns (bit set over
    /// [`Dir`] indices); with reference = current they point from `cur` to `target`.
    #[inline]
    pub fn mask_at(self, cur: CellIndex, target: CellIndex, cols: usize) -> u8 {
        match self {
            Guidance::Fixed(m) => m,
            Guidance::FromCurrent(rule) => {
                let (r, c) = (cur / cols, cur % cols);
                let (tr, tc) = (target / cols, target % cols);
                let sx = (tc as i64 - c as i64).signum() as i32;
                let sy = (r as i64 - tr as i64).signum() as i32;
                guided_mask(sx, sy, rule)
            }
        }
    }
}

/// The candidates of one move, in direction order.
#[derive(Clone, Copy, Debug, Default)]
pub struct Candidates {
    pub len: usize,
    pub dirs: [u8; 8],
    pub cells: [CellIndex; 8],
    /// Bit i set when candidate i survives direction guidance.
    pub guided: u8,
}

impl Walk<'_> {
    fn guidance_mask(&self, cur: CellIndex) -> u8 {
        let s = &self.settings;
        s.guidance
            .map_or(0xFF, |g| g.mask_at(cur, s.target, s.cols))
    }

    /// The ant's candidates: free, unvisited neighbours allowed by the diagonal rule.
    pub fn candidates(&self, ant: &Ant, marks: &Marks) -> Candidates {
        let cur = ant.position();
        let mask = self.nb.mask(cur);
        let gmask = self.guidance_mask(cur);
        let mut c = Candidates::default();
        for d in 0..8u8 {
            if mask & (1 << d) != 0 {
                let j = self.nb.neighbour(cur, d as usize);
                if !marks.is_visited(j, ant.generation) {
                    if gmask & (1 << d) != 0 {
                        c.guided |= 1 << c.len;
                    }
                    c.dirs[c.len] = d;
                    c.cells[c.len] = j;
                    c.len += 1;
                }
            }
        }
        c
    }

    /// τ^α·η^β of the step from the ant's cell in direction `d` into `j` (Eq. 2's numerator).
    pub fn weight(&self, ant: &Ant, d: u8, j: CellIndex) -> f64 {
        let cur = ant.position();
        let turn = ant.last_dir.is_some_and(|l| l != d);
        let eta = self
            .heuristic
            .eta_beta(j, d & 1 == 1, turn, ant.length + step_of(d));
        self.pheromone.tau_alpha(cur, d as usize) * eta
    }

    /// One move of a walking ant: choose and take a step, or handle the dead end.
    pub fn advance(&self, ant: &mut Ant, marks: &mut Marks) {
        debug_assert_eq!(ant.status, AntStatus::Walking);
        self.walk(ant, marks, 1);
    }

    /// Walks a launched ant until it arrives or dies; returns its moves. The same moves as
    /// [`Walk::advance`] one after another.
    pub fn walk_to_end(&self, ant: &mut Ant, marks: &mut Marks) -> u64 {
        self.walk(ant, marks, u64::MAX)
    }

    /// Up to `limit` moves (fewer when the ant arrives or dies), with the way of reading τ^α
    /// and the form of η^β chosen once rather than per candidate.
    fn walk(&self, ant: &mut Ant, marks: &mut Marks, limit: u64) -> u64 {
        if let Some(lazy) = self.heuristic.lazy_table() {
            return self.walk_lazy_eta(ant, marks, limit, lazy);
        }
        match self.pheromone.tau_alpha_edges() {
            Some(edges) => self.walk_with(ant, marks, limit, UpToDate(edges)),
            None => self.walk_with(ant, marks, limit, CatchingUp(self.pheromone.reader())),
        }
    }

    /// [`Walk::walk`] with one way of reading τ^α, the form of η^β chosen next.
    #[inline(always)]
    fn walk_with(&self, ant: &mut Ant, marks: &mut Marks, limit: u64, edges: impl Edges) -> u64 {
        match self.heuristic.eta() {
            Eta::Distance(d) => self.walk_by(ant, marks, limit, &edges, distance_eta(d)),
            Eta::Table(table) => self.walk_by(ant, marks, limit, &edges, table_eta(table)),
            Eta::Travelled(h) => self.walk_by(ant, marks, limit, &edges, travelled_eta(h)),
        }
    }

    /// [`Walk::walk`] with the η' table filled on first read (large maps), kept out of
    /// line so that the other forms are compiled as they were.
    #[inline(never)]
    fn walk_lazy_eta(&self, ant: &mut Ant, marks: &mut Marks, limit: u64, lazy: &LazyEtas) -> u64 {
        let eta = lazy_eta(lazy);
        match self.pheromone.tau_alpha_edges() {
            Some(edges) => self.walk_by(ant, marks, limit, &UpToDate(edges), eta),
            None => self.walk_by(ant, marks, limit, &CatchingUp(self.pheromone.reader()), eta),
        }
    }

    /// The moves, for one way of reading τ^α (`edges`) and of computing η^β
    /// (`eta(j, diagonal, turn, travelled)`). The ant's position, length and last direction
    /// live in locals while it walks (they are written back before a dead end is handled
    /// and at the end), so a move reads and writes the ant's fields only through its path
    /// and its random stream. Each form is a function of its own (not inlined into
    /// [`Walk::walk`]), so that adding a form leaves the registers of the others' loops as
    /// they were.
    #[inline(never)]
    fn walk_by(
        &self,
        ant: &mut Ant,
        marks: &mut Marks,
        limit: u64,
        edges: &impl Edges,
        eta: impl Fn(CellIndex, bool, bool, f64) -> f64,
    ) -> u64 {
        if ant.status != AntStatus::Walking {
            return 0;
        }
        let target = self.settings.target;
        let ahead = self.settings.ahead;
        let rise = ahead.map_or([0; 8], |a| a.rise);
        let mut at = Stride::of(ant, ahead);
        let mut c = Gathered::default();
        let mut buf = [0.0; 8];
        // The guided directions when they are the same at every cell (guidance off, or
        // from S): read once, not per move.
        let fixed = match self.settings.guidance {
            None => Some(0xFF),
            Some(Guidance::Fixed(m)) => Some(m),
            Some(Guidance::FromCurrent(_)) => None,
        };
        // Read through a local slice, not `self` (so not loaded again every move).
        let peaks = &self.peaks.0[..];
        let mut moves = 0;
        'moves: while moves < limit {
            // At the ant's peak, from the table when there is one: no visited marks to look
            // at, and the candidates' cells without the loads that wait on one another.
            // One to three moves (with none guided the ant draws among the others, and a
            // potential allows no more than three).
            if at.phi == at.peak
                && let Some(p) = peaks.get(at.pos).filter(|p| p.n != 0)
            {
                moves += 1;
                let k = if p.n == 1 {
                    // One candidate: it, and no draw.
                    0
                } else {
                    let tau = edges.out_of(at.pos, &mut buf);
                    let weight = |k: usize| {
                        let (d, j) = p.step(k);
                        at.weight(tau, d, j, &eta)
                    };
                    if p.n == 2 {
                        self.choose(&[weight(0), weight(1)], &mut ant.rng) % 2
                    } else {
                        self.choose(&[weight(0), weight(1), weight(2)], &mut ant.rng) % 3
                    }
                };
                let (d, j) = p.step(k);
                at.step(d, j, rise[d], &mut ant.path, marks);
                if j == target {
                    ant.status = AntStatus::Arrived;
                    break 'moves;
                }
                continue;
            }
            moves += 1;
            let mask = self.nb.mask(at.pos);
            let gmask = fixed.unwrap_or_else(|| self.guidance_mask(at.pos));
            // The unvisited neighbours, once read (not at the ant's peak).
            let mut free = None;
            // The candidates direction guidance keeps: only the allowed, guided directions
            // are visited (three of eight for a diagonal S→T), the others only when none of
            // these is free.
            let guided = if at.phi == at.peak {
                // Every guided step leads higher than any cell visited (see `Ahead`).
                mask & gmask
            } else {
                *free.insert(marks.free_around(at.pos, at.generation)) & mask & gmask
            };
            let d = if guided != 0 {
                if guided & (guided - 1) == 0 {
                    // One candidate: it, and no draw (whatever q or the wheel's number, the
                    // ant takes it).
                    guided.trailing_zeros() as u8
                } else {
                    // τ^α is read only for a choice (a lone candidate needs no weight).
                    let tau = edges.out_of(at.pos, &mut buf);
                    match self.few(&at, tau, guided, &eta) {
                        Few::Two(d, w) => d[self.choose(&w, &mut ant.rng) % 2] as u8,
                        Few::Three(d, w) => d[self.choose(&w, &mut ant.rng) % 3] as u8,
                        Few::More => {
                            self.weigh(&at, tau, guided, &eta, &mut c);
                            c.dirs[self.choose(&c.weights[..c.n], &mut ant.rng) & 7]
                        }
                    }
                }
            } else {
                // No candidate survived guidance: the roulette wheel over all of them (3.1,
                // Fig. 3(b)); with none at all the ant is at a dead end.
                let free = free.unwrap_or_else(|| marks.free_around(at.pos, at.generation));
                let others = free & mask & !gmask;
                if others == 0 {
                    at.store(ant);
                    let undone = self.dead_end(ant);
                    if ant.status != AntStatus::Walking {
                        break;
                    }
                    // Back one step: φ falls by that step's rise (found without a division),
                    // and the peak stays (the cell left stays visited).
                    at = match undone {
                        Some(d) => Stride {
                            phi: at.phi - rise[d & 7],
                            peak: at.peak,
                            ..Stride::of(ant, None)
                        },
                        None => Stride::of(ant, ahead),
                    };
                    continue;
                }
                if others & (others - 1) == 0 {
                    others.trailing_zeros() as u8
                } else {
                    let tau = edges.out_of(at.pos, &mut buf);
                    match self.few(&at, tau, others, &eta) {
                        Few::Two(d, w) => d[wheel(&w, uniform(&mut ant.rng)) % 2] as u8,
                        Few::Three(d, w) => d[wheel(&w, uniform(&mut ant.rng)) % 3] as u8,
                        Few::More => {
                            self.weigh(&at, tau, others, &eta, &mut c);
                            c.dirs[c.roulette(&mut ant.rng) & 7]
                        }
                    }
                }
            };
            let d = usize::from(d & 7);
            let j = self.nb.neighbour(at.pos, d);
            at.step(d, j, rise[d], &mut ant.path, marks);
            if j == target {
                ant.status = AntStatus::Arrived;
                break;
            }
        }
        at.store(ant);
        moves
    }

    /// The candidates of `dirs` (a bit set of at least two) with their weights τ^α·η^β,
    /// in direction order (`tau`: τ^α of the edges out of the ant's cell), when there are
    /// two or three (direction guidance towards T, most choices): in fixed-size arrays,
    /// which stay in registers — no loop over the bits and no round trip through memory, so
    /// the choice waits less for its weights. More go through [`Walk::weigh`].
    #[inline(always)]
    fn few(
        &self,
        at: &Stride,
        tau: &[f64],
        dirs: u8,
        eta: &impl Fn(CellIndex, bool, bool, f64) -> f64,
    ) -> Few {
        let g1 = dirs & (dirs - 1);
        let g2 = g1 & g1.wrapping_sub(1);
        if g2 & g2.wrapping_sub(1) != 0 {
            return Few::More;
        }
        let weight = |d: usize| at.weight(tau, d, self.nb.neighbour(at.pos, d), eta);
        let (d0, d1) = (
            dirs.trailing_zeros() as usize & 7,
            g1.trailing_zeros() as usize & 7,
        );
        if g2 != 0 {
            let d2 = g2.trailing_zeros() as usize & 7;
            Few::Three([d0, d1, d2], [weight(d0), weight(d1), weight(d2)])
        } else {
            Few::Two([d0, d1], [weight(d0), weight(d1)])
        }
    }

    /// The pick among candidates with weights `w` (two to eight): Eq. 9 with probability q0
    /// the best, else the roulette wheel, both from one draw (see `Split`); without Eq. 9
    /// the wheel.
    #[inline(always)]
    fn choose(&self, w: &[f64], rng: &mut AntRng) -> usize {
        if self.settings.deterministic {
            match Split::of(rng, self.settings.q0_threshold) {
                Split::Below => best_of(w, rng),
                Split::Above(u) => wheel(w, u),
            }
        } else {
            wheel(w, uniform(rng))
        }
    }

    /// The candidates of `dirs` (a bit set of at least two), in direction order, with their
    /// weights τ^α·η^β (`tau`: τ^α of the edges out of the ant's cell).
    #[inline(always)]
    fn weigh(
        &self,
        at: &Stride,
        tau: &[f64],
        dirs: u8,
        eta: &impl Fn(CellIndex, bool, bool, f64) -> f64,
        c: &mut Gathered,
    ) {
        c.n = 0;
        let mut bits = dirs;
        while bits != 0 {
            let d = bits.trailing_zeros() as usize & 7;
            bits &= bits - 1;
            let j = self.nb.neighbour(at.pos, d);
            let slot = c.n & 7;
            c.dirs[slot] = d as u8;
            c.weights[slot] = at.weight(tau, d, j, eta);
            c.n += 1;
        }
    }

    /// A dead end: the ant steps back or dies. Returns the direction of the step undone,
    /// when it stepped back.
    #[cold]
    fn dead_end(&self, ant: &mut Ant) -> Option<usize> {
        if self.settings.dead_end == DeadEnd::Backtrack && ant.path.len() > 1 {
            // Step back; the dead-end cell stays marked, so it is never entered again.
            ant.path.pop();
            let prev = *ant.path.last().expect("len > 1");
            ant.pos = prev;
            // The step undone is the last one taken (the walk stores its direction before
            // a dead end is handled).
            let undone = ant.last_dir;
            ant.length -= undone.map_or(1.0, step_of);
            ant.length = ant.length.max(0.0);
            ant.last_dir = match ant.path.len() {
                1 => None,
                len => dir_between(self.nb, ant.path[len - 2], prev),
            };
            ant.backtracks += 1;
            undone.map(usize::from)
        } else {
            ant.status = AntStatus::Dead;
            None
        }
    }
}

/// Two or three candidates of a move, directions and weights (see [`Walk::few`]).
enum Few {
    Two([usize; 2], [f64; 2]),
    Three([usize; 3], [f64; 3]),
    More,
}

/// The candidates one move gathers: direction and weight, `n` of them (slots from `n` on
/// hold leftovers).
#[derive(Default)]
struct Gathered {
    n: usize,
    dirs: [u8; 8],
    weights: [f64; 8],
}

impl Gathered {
    fn of(weights: &[f64]) -> Gathered {
        assert!(
            (1..=8).contains(&weights.len()),
            "one to eight weights, one per direction"
        );
        let mut g = Gathered {
            n: weights.len(),
            ..Gathered::default()
        };
        g.weights[..weights.len()].copy_from_slice(weights);
        g
    }

    /// Eq. 2's roulette wheel (see [`roulette`]), with a draw of its own.
    #[inline(always)]
    fn roulette(&self, rng: &mut AntRng) -> usize {
        self.roulette_at(uniform(rng))
    }

    /// Eq. 2's roulette wheel at the uniform number `u` in [0, 1).
    #[inline(always)]
    fn roulette_at(&self, u: f64) -> usize {
        wheel(&self.weights[..self.n], u)
    }

    /// Eq. 9's argmax (see [`argmax`]).
    #[inline(always)]
    fn argmax(&self, rng: &mut AntRng) -> usize {
        best_of(&self.weights[..self.n], rng)
    }
}

/// Eq. 2's roulette wheel over `w` (one to eight weights) at the uniform number `u` in
/// [0, 1). Called with a fixed-size array, it is unrolled and kept in registers.
#[inline(always)]
fn wheel(w: &[f64], u: f64) -> usize {
    if w.len() == 1 {
        // The only candidate (also when its weight is 0 or not finite).
        return 0;
    }
    let total: f64 = w.iter().sum();
    if !is_positive_finite(total) {
        return ((u * w.len() as f64) as usize).min(w.len() - 1);
    }
    let r = u * total;
    let mut acc = 0.0;
    for (i, x) in w.iter().enumerate() {
        acc += x;
        if r < acc {
            return i;
        }
    }
    // Rounding left r at the very top: the last candidate with a positive weight.
    w.iter().rposition(|&x| x > 0.0).unwrap_or(w.len() - 1)
}

/// Eq. 9's argmax over `w` (one to eight weights), ties broken by the ant's stream.
#[inline(always)]
fn best_of(w: &[f64], rng: &mut AntRng) -> usize {
    if w.len() == 1 {
        return 0;
    }
    let best = w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // The candidates equal to the best, as a bit set.
    let mut ties = 0u32;
    for (i, &x) in w.iter().enumerate() {
        ties |= ((x == best) as u32) << i;
    }
    let count = ties.count_ones() as usize;
    if count > 1 {
        let nth = ((uniform(rng) * count as f64) as usize).min(count - 1);
        for _ in 0..nth {
            ties &= ties - 1;
        }
    }
    // With no candidate equal to the best (all NaN), the first.
    (ties.trailing_zeros() as usize) & 7
}

/// 0 < x < ∞ (false for NaN): the bit patterns of the positive finite numbers are
/// 1..=0x7FEF_FFFF_FFFF_FFFF, so one subtraction and one comparison decide it.
#[inline(always)]
fn is_positive_finite(x: f64) -> bool {
    x.to_bits().wrapping_sub(1) < f64::MAX.to_bits()
}

/// How a move reads τ^α on the eight edges out of a cell.
trait Edges {
    fn out_of<'a>(&'a self, cell: CellIndex, buf: &'a mut CellEdges) -> &'a [f64];
}

/// Every edge is up to date: τ^α of all of them, index `cell·8 + direction`.
struct UpToDate<'a>(&'a [f64]);

impl Edges for UpToDate<'_> {
    #[inline(always)]
    fn out_of<'a>(&'a self, cell: CellIndex, _: &'a mut CellEdges) -> &'a [f64] {
        &self.0[cell * 8..cell * 8 + 8]
    }
}

/// Some cells lag behind the updates (a lazy update): caught up as they are read.
struct CatchingUp<'p>(Reader<'p>);

impl Edges for CatchingUp<'_> {
    #[inline(always)]
    fn out_of<'a>(&'a self, cell: CellIndex, buf: &'a mut CellEdges) -> &'a [f64] {
        self.0.tau_alpha_from(cell, buf)
    }
}

/// Where a walking ant is: its cell, the length walked, as a bit set the directions whose
/// step would turn (c = 1 of Eq. 6; none before the first step), and its visited mark.
struct Stride {
    pos: CellIndex,
    length: f64,
    turns: u8,
    generation: u32,
    /// The potential of `pos` and the ant's [`Ant::peak`]; with no potential 0 and
    /// `i64::MAX`, never equal.
    phi: i64,
    peak: i64,
}

impl Stride {
    #[inline(always)]
    fn of(ant: &Ant, ahead: Option<Ahead>) -> Stride {
        let (phi, peak) = match ahead {
            Some(a) => {
                let phi = a.at(ant.pos);
                (phi, ant.peak.max(phi))
            }
            None => (0, i64::MAX),
        };
        Stride {
            pos: ant.pos,
            length: ant.length,
            turns: ant.last_dir.map_or(0, |l| !(1u8 << l)),
            generation: ant.generation,
            phi,
            peak,
        }
    }

    /// τ^α·η^β of the step in direction `d` into `j` (Eq. 2's numerator), from `tau`, τ^α
    /// of the edges out of the ant's cell.
    #[inline(always)]
    fn weight(
        &self,
        tau: &[f64],
        d: usize,
        j: CellIndex,
        eta: &impl Fn(CellIndex, bool, bool, f64) -> f64,
    ) -> f64 {
        tau[d]
            * eta(
                j,
                d & 1 == 1,
                self.turns & (1 << d) != 0,
                self.length + step_of(d as u8),
            )
    }

    /// Takes the step in direction `d` into `j`, whose potential is `rise` higher.
    #[inline(always)]
    fn step(
        &mut self,
        d: usize,
        j: CellIndex,
        rise: i64,
        path: &mut Vec<CellIndex>,
        marks: &mut Marks,
    ) {
        path.push(j);
        marks.mark(j, self.generation);
        self.pos = j;
        self.length += step_of(d as u8);
        self.turns = !(1 << d);
        self.phi += rise;
        self.peak = self.peak.max(self.phi);
    }

    #[inline(always)]
    fn store(&self, ant: &mut Ant) {
        ant.pos = self.pos;
        ant.length = self.length;
        ant.last_dir = (self.turns != 0).then(|| (!self.turns).trailing_zeros() as u8);
        ant.peak = self.peak;
    }
}

/// The guided moves out of every cell for an ant at its peak (see [`Ahead`]), where every
/// guided step is unvisited, so that its candidates depend only on the cell: their cells
/// and directions, read in one load. The other way, the chain from one cell to the next
/// runs through three loads that wait on one another (the cell's mask, then a neighbour's
/// offset, then its η'); on the 20×20 trap map, reading the entry instead cut a run by
/// 12 %. Built at set-up on maps that get their tables then (see `EAGER_CELLS`); empty on
/// larger ones, where the ants' time goes to memory instead, and when there is no potential.
#[derive(Clone, Debug, Default)]
pub struct PeakMoves(Vec<PeakMove>);

/// One cell's entry in [`PeakMoves`]: its `n` allowed guided moves, in direction order
/// (`n` = 0 when there are none, or more than three, which no potential allows).
#[derive(Clone, Copy, Debug, Default)]
#[repr(align(16))]
struct PeakMove {
    cells: [u32; 3],
    dirs: [u8; 3],
    n: u8,
}

impl PeakMove {
    /// Move `k`: its direction and the cell it enters.
    #[inline(always)]
    fn step(&self, k: usize) -> (usize, CellIndex) {
        (usize::from(self.dirs[k] & 7), self.cells[k] as CellIndex)
    }
}

impl PeakMoves {
    /// The table for the guided directions of `ahead` on `nb`, or an empty one.
    pub fn new(nb: &Neighbourhood, guidance: Option<Guidance>, ahead: Option<Ahead>) -> Self {
        let (Some(Guidance::Fixed(guided)), Some(_)) = (guidance, ahead) else {
            return PeakMoves::default();
        };
        let cells = nb.masks().len();
        if u32::try_from(cells).is_err() {
            return PeakMoves::default();
        }
        PeakMoves(
            (0..cells)
                .map(|cell| {
                    let mut entry = PeakMove::default();
                    let dirs = nb.mask(cell) & guided;
                    if dirs.count_ones() <= 3 {
                        for d in (0..8).filter(|d| dirs & (1 << d) != 0) {
                            let k = usize::from(entry.n);
                            entry.cells[k] = nb.neighbour(cell, d) as u32;
                            entry.dirs[k] = d as u8;
                            entry.n += 1;
                        }
                    }
                    entry
                })
                .collect(),
        )
    }
}

/// A potential φ = a·x + b·y (paper coordinates, y up) that every guided direction raises,
/// when the guided directions are fixed and such a one exists (with direction guidance
/// from S under rule `both` and S, T in no common row or column: the three directions
/// towards T). Then a guided step from a cell at the ant's peak φ leads higher than every
/// cell the ant has visited, so it needs no look at the visited marks; since guided
/// steps are most of the steps, that is most moves.
#[derive(Clone, Copy, Debug)]
pub struct Ahead {
    a: i64,
    b: i64,
    cols: usize,
    /// The rise of φ in each direction.
    rise: [i64; 8],
}

impl Ahead {
    /// The potential of `guidance` on a map with `cols` columns, if it admits one.
    pub fn of(guidance: Option<Guidance>, cols: usize) -> Option<Ahead> {
        let Some(Guidance::Fixed(mask)) = guidance else {
            return None;
        };
        let rise = |a: i64, b: i64| {
            Dir::ALL.map(|d| {
                let (dx, dy) = d.paper_delta();
                a * i64::from(dx) + b * i64::from(dy)
            })
        };
        [
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
        ]
        .into_iter()
        .find(|&(a, b)| {
            let r = rise(a, b);
            mask != 0 && (0..8).all(|d| mask & (1 << d) == 0 || r[d] > 0)
        })
        .map(|(a, b)| Ahead {
            a,
            b,
            cols,
            rise: rise(a, b),
        })
    }

    /// φ of `cell`.
    fn at(self, cell: CellIndex) -> i64 {
        let p = Pos::of_index(cell, self.cols);
        self.a * p.col as i64 - self.b * p.row as i64
    }
}

/// Eq. 3's η^β: 1 for an orthogonal step, `diagonal` = (1/√2)^β for a diagonal one.
#[inline(always)]
fn distance_eta(diagonal: f64) -> impl Fn(CellIndex, bool, bool, f64) -> f64 {
    move |_, diag, _, _| if diag { diagonal } else { 1.0 }
}

/// η^β from the per-cell table (straight at 2j, turning at 2j + 1).
#[inline(always)]
fn table_eta(table: &[f64]) -> impl Fn(CellIndex, bool, bool, f64) -> f64 + '_ {
    move |j, _, turn, _| table[2 * j + turn as usize]
}

/// Eq. 6 with d_Sj Euclidean, from the table filled on first read.
#[inline(always)]
fn lazy_eta(lazy: &LazyEtas) -> impl Fn(CellIndex, bool, bool, f64) -> f64 + '_ {
    move |j, _, turn, _| lazy.get(j, turn)
}

/// Eq. 6 with the distance travelled for d_Sj.
#[inline(always)]
fn travelled_eta(h: &Heuristic) -> impl Fn(CellIndex, bool, bool, f64) -> f64 + '_ {
    move |j, diag, turn, travelled| h.eta_beta(j, diag, turn, travelled)
}

/// The cost of a step in direction `d`: √2 for a diagonal, 1 otherwise.
#[inline(always)]
fn step_of(d: u8) -> f64 {
    if d & 1 == 1 { SQRT_2 } else { 1.0 }
}

fn dir_between(nb: &Neighbourhood, from: CellIndex, to: CellIndex) -> Option<u8> {
    nb.moves(from).find(|&(_, j)| j == to).map(|(d, _)| d as u8)
}

/// Eq. 2: candidate i with probability w_i / Σw. When every weight is zero or the sum is
/// not finite (τ or η underflowed or overflowed), all candidates are equally likely.
/// At most eight weights (one per direction); the move itself calls [`Gathered::roulette`].
pub fn roulette(weights: &[f64], rng: &mut AntRng) -> usize {
    Gathered::of(weights).roulette(rng)
}

/// Eq. 9's argmax, ties broken uniformly by the ant's random stream. At most eight weights.
pub fn argmax(weights: &[f64], rng: &mut AntRng) -> usize {
    Gathered::of(weights).argmax(rng)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Diagonal;

    #[test]
    fn the_free_directions_around_a_cell_are_its_unvisited_neighbours() {
        // Maps one to four cells wide and tall, and a wider one; marks of the current
        // generation, of an older one and none, spread over every cell.
        for (rows, cols) in [(1, 1), (1, 4), (4, 1), (2, 2), (3, 4), (5, 7)] {
            let grid = Grid::new(rows, cols);
            let nb = Neighbourhood::new(&grid, Diagonal::Always);
            let mut marks = Marks::new(&grid);
            let old = marks.next_generation();
            let now = marks.next_generation();
            for cell in 0..grid.len() {
                match (cell * 7 + rows) % 3 {
                    0 => marks.mark(cell, now),
                    1 => marks.mark(cell, old),
                    _ => {}
                }
            }
            for cell in 0..grid.len() {
                let free = marks.free_around(cell, now);
                for (d, j) in nb.moves(cell) {
                    assert_eq!(
                        free & (1 << d) != 0,
                        !marks.is_visited(j, now),
                        "{rows}×{cols}, cell {cell}, direction {d}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_potential_rises_along_every_guided_direction_when_they_admit_one() {
        for rule in [GuidanceRule::Both, GuidanceRule::Either] {
            for (sx, sy) in [(1, 1), (1, -1), (-1, 1), (-1, -1), (1, 0), (0, -1), (0, 0)] {
                let mask = guided_mask(sx, sy, rule);
                let ahead = Ahead::of(Some(Guidance::Fixed(mask)), 7);
                // Whether any potential with small integer weights rises along every
                // guided direction (a wider search than `Ahead::of`'s).
                let rises = |a: i32, b: i32| {
                    Dir::ALL.into_iter().all(|d| {
                        let (dx, dy) = d.paper_delta();
                        mask & (1 << d.index()) == 0 || a * dx + b * dy > 0
                    })
                };
                let exists = mask != 0 && (-4..=4).any(|a| (-4..=4).any(|b| rises(a, b)));
                assert_eq!(ahead.is_some(), exists, "{rule:?} {sx} {sy}");
                // Rule `both` towards a T in no common row or column with S: the three
                // directions towards T, the case MsAACO runs in.
                if rule == GuidanceRule::Both && sx != 0 && sy != 0 {
                    assert!(ahead.is_some(), "{sx} {sy}");
                }
                let Some(a) = ahead else { continue };
                for d in Dir::ALL {
                    let i = d.index();
                    if mask & (1 << i) != 0 {
                        assert!(a.rise[i] > 0, "{rule:?} {sx} {sy} {d:?}");
                    }
                    // The rise is φ's change on the step, wherever it is taken.
                    let from: CellIndex = 3 * 7 + 3;
                    let to = from.wrapping_add_signed(d.delta().0 * 7 + d.delta().1);
                    assert_eq!(a.at(to) - a.at(from), a.rise[i], "{d:?}");
                }
            }
        }
        assert!(Ahead::of(None, 7).is_none());
        assert!(Ahead::of(Some(Guidance::FromCurrent(GuidanceRule::Both)), 7).is_none());
        assert!(Ahead::of(Some(Guidance::Fixed(0)), 7).is_none());
    }

    /// Each cell's entry lists its allowed guided moves, in direction order, with their
    /// cells; the table is there only when the guidance admits a potential.
    #[test]
    fn the_peak_table_lists_every_cells_allowed_guided_moves() {
        use crate::grid::{Diagonal, Grid};
        let mut grid = Grid::new(6, 7);
        for (r, c) in [(1, 1), (1, 2), (3, 4), (4, 4), (2, 6), (5, 0)] {
            grid.set_blocked(Pos::new(r, c), true);
        }
        let mut tables = 0;
        for diagonal in [Diagonal::NoCornerCut, Diagonal::Always, Diagonal::Never] {
            let nb = Neighbourhood::new(&grid, diagonal);
            for rule in [GuidanceRule::Both, GuidanceRule::Either] {
                for (sx, sy) in [(1, -1), (-1, 1), (1, 1), (0, -1)] {
                    let guidance = Some(Guidance::Fixed(guided_mask(sx, sy, rule)));
                    let ahead = Ahead::of(guidance, grid.cols());
                    let table = PeakMoves::new(&nb, guidance, ahead);
                    assert_eq!(table.0.is_empty(), ahead.is_none(), "{rule:?} {sx} {sy}");
                    if ahead.is_none() {
                        continue;
                    }
                    tables += 1;
                    for cell in 0..grid.len() {
                        let guided = nb.mask(cell) & guided_mask(sx, sy, rule);
                        let want: Vec<(u8, CellIndex)> = (0..8u8)
                            .filter(|d| guided & (1 << d) != 0)
                            .map(|d| (d, nb.neighbour(cell, usize::from(d))))
                            .collect();
                        let p = table.0[cell];
                        let got: Vec<(u8, CellIndex)> = (0..usize::from(p.n))
                            .map(|k| (p.dirs[k], p.cells[k] as CellIndex))
                            .collect();
                        assert_eq!(got, want, "{diagonal:?} {rule:?} {sx} {sy} cell {cell}");
                    }
                }
            }
        }
        assert!(tables >= 6, "{tables}");
        assert!(
            PeakMoves::new(&Neighbourhood::new(&grid, Diagonal::Always), None, None)
                .0
                .is_empty()
        );
    }

    #[test]
    fn q0_schedule_at_the_named_iterations() {
        let p = Q0Schedule::Paper;
        // K = 100, q0_initial = 0.5, n = 0.7 → k0 = 70.
        assert!((q0(p, 0.5, 1, 100, 0.7) - 0.495).abs() < 1e-12);
        assert!((q0(p, 0.5, 69, 100, 0.7) - 0.155).abs() < 1e-12);
        assert!((q0(p, 0.5, 70, 100, 0.7) - 0.25).abs() < 1e-12);
        assert!((q0(p, 0.5, 100, 100, 0.7) - 0.4).abs() < 1e-12);
        // K = 200 (Table 5): k0 = 140; k = 139 → 61/200·0.5, k = 140 → 0.25.
        assert!((q0(p, 0.5, 139, 200, 0.7) - 0.1525).abs() < 1e-12);
        assert!((q0(p, 0.5, 140, 200, 0.7) - 0.25).abs() < 1e-12);
        assert_eq!(q0(Q0Schedule::Constant, 0.5, 80, 100, 0.7), 0.5);
        assert!((q0(Q0Schedule::Linear, 0.5, 80, 100, 0.7) - 0.1).abs() < 1e-12);
        // The clamp: q0_initial = 1 at k = K gives 0.8, never above 1.
        assert!(q0(p, 1.0, 100, 100, 0.7) <= 1.0);
    }

    fn dirs(mask: u8) -> Vec<Dir> {
        Dir::ALL
            .into_iter()
            .filter(|d| mask & (1 << d.index()) != 0)
            .collect()
    }

    #[test]
    fn three_of_eight_per_quadrant() {
        use Dir::*;
        // Paper coordinates: T to the lower right of S is the fourth quadrant (sx +, sy −):
        // D3, D4, D5 of Fig. 2 are E, SE, S.
        assert_eq!(dirs(guided_mask(1, -1, GuidanceRule::Both)), vec![E, S, SE]);
        assert_eq!(dirs(guided_mask(1, 1, GuidanceRule::Both)), vec![E, NE, N]);
        assert_eq!(dirs(guided_mask(-1, 1, GuidanceRule::Both)), vec![N, NW, W]);
        assert_eq!(
            dirs(guided_mask(-1, -1, GuidanceRule::Both)),
            vec![W, SW, S]
        );
        // Straight east: everything that does not go west.
        assert_eq!(
            dirs(guided_mask(1, 0, GuidanceRule::Both)),
            vec![E, NE, N, S, SE]
        );
        // Algorithm 1's OR reading keeps five for a diagonal.
        assert_eq!(
            dirs(guided_mask(1, -1, GuidanceRule::Either)),
            vec![E, NE, SW, S, SE]
        );
    }

    #[test]
    fn roulette_follows_weights_and_survives_zeros() {
        let mut rng = ant_rng(7, 1, 0);
        let mut counts = [0usize; 3];
        for _ in 0..30_000 {
            counts[roulette(&[1.0, 2.0, 0.0], &mut rng)] += 1;
        }
        assert_eq!(counts[2], 0);
        let ratio = counts[1] as f64 / counts[0] as f64;
        assert!((ratio - 2.0).abs() < 0.1, "{counts:?}");
        let mut seen = [false; 3];
        for _ in 0..200 {
            seen[roulette(&[0.0, 0.0, 0.0], &mut rng)] = true;
            assert!(roulette(&[f64::INFINITY, 1.0, 1.0], &mut rng) < 3);
        }
        assert_eq!(seen, [true; 3]);
    }

    #[test]
    fn below_threshold_agrees_with_uniform() {
        let scale = 1.0 / (1u64 << 53) as f64;
        let mut qs = vec![0.0, 1.0, 0.5, 0.25, 1e-300, 0.1, 0.7, 0.999_999_999_999];
        let mut rng = ant_rng(3, 1, 2);
        qs.extend((0..200).map(|_| uniform(&mut rng)));
        for q in qs {
            let t = threshold(q);
            // Every integer near the threshold, and random ones.
            let near = t.saturating_sub(3)..(t + 3).min(1 << 53);
            let random = (0..50).map(|_| rng.next_u64() >> 11);
            for m in near.chain(random) {
                assert_eq!(m < t, (m as f64) * scale < q, "q {q} m {m}");
            }
        }
    }

    #[test]
    fn one_draw_splits_at_q0_and_leaves_a_uniform_number_above_it() {
        let top = (1u64 << 53) - 1;
        for q in [0.0, 0.3, 0.7, 0.5, 1.0 - 1e-16, 1.0] {
            let t = threshold(q);
            let mut rng = ant_rng(11, 2, 3);
            let (mut above, mut sum) = (0usize, 0.0);
            for _ in 0..20_000 {
                let mut twin = rng.clone();
                let q_drawn = uniform(&mut twin);
                match Split::of(&mut rng, t) {
                    Split::Below => assert!(q_drawn < q, "q0 {q}: {q_drawn} is not below"),
                    Split::Above(u) => {
                        assert!(q_drawn >= q, "q0 {q}: {q_drawn} is not above");
                        assert!((0.0..1.0).contains(&u), "{u}");
                        // The same number rescaled from [q0, 1) to [0, 1).
                        assert!((u - (q_drawn - q) / (1.0 - q)).abs() < 1e-9, "{u}");
                        above += 1;
                        sum += u;
                    }
                }
            }
            if q < 0.9 {
                let mean = sum / above as f64;
                assert!((mean - 0.5).abs() < 0.02, "q0 {q}: mean {mean}");
                let share = above as f64 / 20_000.0;
                assert!((share - (1.0 - q)).abs() < 0.02, "q0 {q}: {share}");
            }
            // The largest integer never gives 1.
            if t <= top {
                match Split::at(top, t) {
                    Split::Above(u) => assert!(u < 1.0, "q0 {q}: {u}"),
                    Split::Below => panic!("q0 {q}: the top is below"),
                }
            }
        }
    }

    #[test]
    fn positive_finite_by_bit_pattern() {
        for x in [f64::MIN_POSITIVE, 5e-324, 1.0, f64::MAX, 1e300] {
            assert!(is_positive_finite(x), "{x}");
        }
        for x in [
            0.0,
            -0.0,
            -1.0,
            -5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
        ] {
            assert!(!is_positive_finite(x), "{x}");
        }
    }

    /// `Walk::few` weighs two or three candidates as `Walk::weigh` gathers them: the same
    /// directions in the same order and the same weights bit for bit, for every cell of a
    /// map with walls, every set of two or three of its moves, every last direction and
    /// each form of η^β; and the wheel and the argmax pick the same from either.
    #[test]
    fn few_candidates_weigh_as_the_gathered_ones() {
        use super::super::params::Config;
        use crate::grid::{Diagonal, Grid};
        let mut grid = Grid::new(7, 9);
        for (r, c) in [(1, 2), (2, 2), (3, 5), (4, 5), (5, 1), (0, 7)] {
            grid.set_blocked(Pos::new(r, c), true);
        }
        let (start, target) = (Pos::new(0, 0), Pos::new(6, 8));
        let config = Config::default();
        let nb = Neighbourhood::new(&grid, Diagonal::NoCornerCut);
        let heuristic = Heuristic::new(&grid, start, target, &config.params, &config.strategies);
        let pheromone = Pheromone::new(&grid, &nb, start, target, true, 1.0);
        let walk = Walk {
            nb: &nb,
            pheromone: &pheromone,
            heuristic: &heuristic,
            peaks: &PeakMoves::default(),
            settings: WalkSettings {
                target: grid.index(target),
                cols: grid.cols(),
                guidance: None,
                deterministic: true,
                q0: 0.5,
                q0_threshold: threshold(0.5),
                dead_end: DeadEnd::Die,
                ahead: None,
            },
        };
        let Eta::Table(table) = heuristic.eta() else {
            panic!("the default η′ is a table");
        };
        let (adaptive, distance) = (table_eta(table), distance_eta(0.3));
        let travelled = travelled_eta(&heuristic);
        let etas: [&dyn Fn(CellIndex, bool, bool, f64) -> f64; 3] =
            [&adaptive, &distance, &travelled];
        let mut rng = AntRng::seed_from_u64(11);
        let mut checked = 0;
        for cell in (0..grid.len()).filter(|&i| grid.is_free(grid.pos(i))) {
            let mut buf = [0.0; 8];
            let tau = pheromone.tau_alpha_from(cell, &mut buf).to_vec();
            let mask = nb.mask(cell);
            for dirs in (1..=255u8).filter(|&d| d & !mask == 0 && (2..=3).contains(&d.count_ones()))
            {
                for last in [None, Some(0), Some(1), Some(4), Some(7)] {
                    let at = Stride {
                        pos: cell,
                        length: 3.5,
                        turns: last.map_or(0, |l: u8| !(1 << l)),
                        generation: 1,
                        phi: 0,
                        peak: i64::MAX,
                    };
                    for eta in etas {
                        let mut c = Gathered::default();
                        walk.weigh(&at, &tau, dirs, &eta, &mut c);
                        let (d, w): (Vec<usize>, Vec<f64>) = match walk.few(&at, &tau, dirs, &eta) {
                            Few::Two(d, w) => (d.to_vec(), w.to_vec()),
                            Few::Three(d, w) => (d.to_vec(), w.to_vec()),
                            Few::More => panic!("{dirs:#b} is two or three"),
                        };
                        let gathered: Vec<usize> =
                            c.dirs[..c.n].iter().map(|&d| d.into()).collect();
                        assert_eq!(d, gathered, "cell {cell} dirs {dirs:#b}");
                        let bits = |w: &[f64]| w.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                        assert_eq!(
                            bits(&w),
                            bits(&c.weights[..c.n]),
                            "cell {cell} dirs {dirs:#b}"
                        );
                        let u = uniform(&mut rng);
                        assert_eq!(wheel(&w, u), c.roulette_at(u));
                        let (mut r1, mut r2) = (rng.clone(), rng.clone());
                        assert_eq!(best_of(&w, &mut r1), c.argmax(&mut r2));
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 1000, "{checked}");
    }

    #[test]
    fn argmax_breaks_ties_randomly() {
        let mut rng = ant_rng(1, 1, 1);
        assert_eq!(argmax(&[0.1, 0.9, 0.3], &mut rng), 1);
        let mut seen = [false; 3];
        for _ in 0..100 {
            seen[argmax(&[0.5, 0.2, 0.5], &mut rng)] = true;
        }
        assert_eq!(seen, [true, false, true]);
    }

    #[test]
    fn prepared_seeds_are_the_seeds_read_where_they_lie() {
        let draws = |mut r: AntRng| [r.next_u64(), r.next_u64(), r.next_u64()];
        for seed in [0, 1, 977] {
            let mut prepared = Streams::new(seed);
            prepared.prepare(7, 20);
            let fresh = Streams::new(seed);
            // Prepared ants, ants past the prepared ones, and another iteration.
            for (iteration, ant) in (0..24).map(|a| (7, a)).chain([(6, 3), (8, 0), (0, 0)]) {
                let expect = draws(fresh.of(iteration, ant));
                assert_eq!(
                    draws(prepared.of(iteration, ant)),
                    expect,
                    "{iteration} {ant}"
                );
                assert_eq!(draws(ant_rng(seed, iteration, ant)), expect);
            }
        }
        // Neighbouring ants and iterations start from unrelated states.
        let mut firsts: Vec<u64> = (0..50)
            .flat_map(|a| (1..4).map(move |k| ant_rng(5, k, a).next_u64()))
            .collect();
        firsts.sort_unstable();
        firsts.dedup();
        assert_eq!(firsts.len(), 150);
    }

    #[test]
    fn streams_differ_per_ant_and_repeat_per_seed() {
        let a = uniform(&mut ant_rng(1, 1, 0));
        let b = uniform(&mut ant_rng(1, 1, 1));
        let c = uniform(&mut ant_rng(1, 2, 0));
        assert!(a != b && a != c);
        assert_eq!(a, uniform(&mut ant_rng(1, 1, 0)));
    }
}

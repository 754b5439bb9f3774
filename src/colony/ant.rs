//! One ant and its move: candidates (free, unvisited, allowed by `diagonal`), direction
//! guidance (3.1) with its roulette fallback, the pseudo-random proportional rule (Eq. 9)
//! with the q0 schedule (Eq. 10), and the roulette wheel (Eq. 2).
//!
//! A move allocates nothing: candidates live in fixed arrays of eight, and visited cells are
//! marked with a per-ant generation number in a reusable [`Marks`] buffer, so the cost of an
//! ant is proportional to its path, not to the map.

use super::heuristic::Heuristic;
use super::params::{DeadEnd, GuidanceReference, GuidanceRule, Q0Schedule, Strategies};
use super::pheromone::Pheromone;
use crate::grid::{CellIndex, Dir, Neighbourhood, Pos};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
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

/// The random stream of ant `ant` in iteration `iteration` of a run with `seed`: ChaCha8
/// keyed by the seed, one stream per (iteration, ant). Portable and independent of threads
/// and of how the run is stepped.
pub fn ant_rng(seed: u64, iteration: usize, ant: usize) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(((iteration as u64) << 32) | ant as u64);
    rng
}

/// A uniform number in [0, 1) from the top 53 bits of one draw.
#[inline]
pub fn uniform(rng: &mut ChaCha8Rng) -> f64 {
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

/// Reusable visited marks: cell `c` is visited by the current ant when `marks[c] == generation`.
#[derive(Clone, Debug)]
pub struct Marks {
    marks: Vec<u32>,
    generation: u32,
}

impl Marks {
    pub fn new(cells: usize) -> Self {
        Marks {
            marks: vec![0; cells],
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

    #[inline]
    pub fn is_visited(&self, cell: CellIndex, generation: u32) -> bool {
        self.marks[cell] == generation
    }

    #[inline]
    fn mark(&mut self, cell: CellIndex, generation: u32) {
        self.marks[cell] = generation;
    }
}

/// One ant of the current iteration.
#[derive(Clone, Debug)]
pub struct Ant {
    path: Vec<CellIndex>,
    length: f64,
    status: AntStatus,
    last_dir: Option<u8>,
    generation: u32,
    backtracks: u32,
    rng: ChaCha8Rng,
}

impl Ant {
    pub fn new(start: CellIndex) -> Self {
        Ant {
            path: vec![start],
            length: 0.0,
            status: AntStatus::Waiting,
            last_dir: None,
            generation: 0,
            backtracks: 0,
            rng: ant_rng(0, 0, 0),
        }
    }

    /// The cells walked so far, S first; its last cell is where the ant is.
    pub fn path(&self) -> &[CellIndex] {
        &self.path
    }

    pub fn position(&self) -> CellIndex {
        *self.path.last().expect("an ant's path always holds S")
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
        self.length = 0.0;
        self.status = AntStatus::Waiting;
        self.last_dir = None;
        self.backtracks = 0;
    }

    /// Sends the ant out from S with its own random stream.
    pub(crate) fn launch(&mut self, rng: ChaCha8Rng, marks: &mut Marks, target: CellIndex) {
        let start = self.path[0];
        self.reset(start);
        self.rng = rng;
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
    pub dead_end: DeadEnd,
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
    #[inline]
    pub fn weight(&self, ant: &Ant, d: u8, j: CellIndex) -> f64 {
        self.weight_from(ant.position(), ant.last_dir, ant.length, d, j)
    }

    #[inline(always)]
    fn weight_from(
        &self,
        cur: CellIndex,
        last: Option<u8>,
        length: f64,
        d: u8,
        j: CellIndex,
    ) -> f64 {
        let diagonal = d & 1 == 1;
        // c = 1 when the step changes the direction of the step into the current cell.
        let turn = last.is_some_and(|l| l != d);
        let step = if diagonal { SQRT_2 } else { 1.0 };
        self.pheromone.tau_alpha(cur, d as usize)
            * self.heuristic.eta_beta(j, diagonal, turn, length + step)
    }

    /// One move of a walking ant: choose and take a step, or handle the dead end.
    pub fn advance(&self, ant: &mut Ant, marks: &mut Marks) {
        debug_assert_eq!(ant.status, AntStatus::Walking);
        let cur = ant.position();
        let mask = self.nb.mask(cur);
        let gmask = self.guidance_mask(cur);
        // The candidates direction guidance keeps, with their weights, in direction order:
        // only the allowed, guided directions are visited (three of eight for a diagonal
        // S→T), the others only when none of these is free.
        let mut kept = [(0u8, 0usize); 8];
        let mut weights = [0.0f64; 8];
        let mut n = self.gather(ant, marks, cur, mask & gmask, &mut kept, &mut weights);
        if n == 0 {
            // No candidate survived guidance: the roulette wheel over all of them (3.1,
            // Fig. 3(b)); with none at all the ant is at a dead end.
            n = self.gather(ant, marks, cur, mask & !gmask, &mut kept, &mut weights);
            if n == 0 {
                self.dead_end(ant);
                return;
            }
            let (d, j) = kept[roulette(&weights[..n], &mut ant.rng)];
            self.take(ant, marks, d, j);
            return;
        }
        let w = &weights[..n];
        // Eq. 9: with probability q0 the best candidate, else the roulette wheel. q < q0
        // (not ≤) so that q0 = 0 never and q0 = 1 always chooses deterministically.
        let pick = if self.settings.deterministic && uniform(&mut ant.rng) < self.settings.q0 {
            argmax(w, &mut ant.rng)
        } else {
            roulette(w, &mut ant.rng)
        };
        let (d, j) = kept[pick];
        self.take(ant, marks, d, j);
    }

    /// The unvisited neighbours in the directions of `dirs` (a bit set), in direction order,
    /// with their weights; returns how many.
    #[inline(always)]
    fn gather(
        &self,
        ant: &Ant,
        marks: &Marks,
        cur: CellIndex,
        dirs: u8,
        kept: &mut [(u8, CellIndex); 8],
        weights: &mut [f64; 8],
    ) -> usize {
        let mut n = 0;
        let mut bits = dirs;
        while bits != 0 {
            let d = bits.trailing_zeros() as u8;
            bits &= bits - 1;
            let j = self.nb.neighbour(cur, d as usize);
            if !marks.is_visited(j, ant.generation) {
                kept[n] = (d, j);
                weights[n] = self.weight_from(cur, ant.last_dir, ant.length, d, j);
                n += 1;
            }
        }
        n
    }

    /// Moves the ant one step in direction `d` into `j`.
    #[inline(always)]
    fn take(&self, ant: &mut Ant, marks: &mut Marks, d: u8, j: CellIndex) {
        ant.path.push(j);
        marks.mark(j, ant.generation);
        ant.length += if d & 1 == 1 { SQRT_2 } else { 1.0 };
        ant.last_dir = Some(d);
        if j == self.settings.target {
            ant.status = AntStatus::Arrived;
        }
    }

    fn dead_end(&self, ant: &mut Ant) {
        if self.settings.dead_end == DeadEnd::Backtrack && ant.path.len() > 1 {
            // Step back; the dead-end cell stays marked, so it is never entered again.
            let here = ant.path.pop().expect("len > 1");
            let prev = ant.position();
            ant.length -= step_cost(self.nb, prev, here);
            ant.length = ant.length.max(0.0);
            ant.last_dir = match ant.path.len() {
                1 => None,
                len => dir_between(self.nb, ant.path[len - 2], prev),
            };
            ant.backtracks += 1;
        } else {
            ant.status = AntStatus::Dead;
        }
    }
}

fn dir_between(nb: &Neighbourhood, from: CellIndex, to: CellIndex) -> Option<u8> {
    nb.moves(from).find(|&(_, j)| j == to).map(|(d, _)| d as u8)
}

fn step_cost(nb: &Neighbourhood, from: CellIndex, to: CellIndex) -> f64 {
    match dir_between(nb, from, to) {
        Some(d) if d & 1 == 1 => SQRT_2,
        _ => 1.0,
    }
}

/// Eq. 2: candidate i with probability w_i / Σw. When every weight is zero or the sum is
/// not finite (τ or η underflowed or overflowed), all candidates are equally likely.
pub fn roulette(weights: &[f64], rng: &mut ChaCha8Rng) -> usize {
    let u = uniform(rng);
    let total: f64 = weights.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return ((u * weights.len() as f64) as usize).min(weights.len() - 1);
    }
    let r = u * total;
    let mut acc = 0.0;
    for (i, w) in weights.iter().enumerate() {
        acc += w;
        if r < acc {
            return i;
        }
    }
    // Rounding left r at the very top: the last candidate with a positive weight.
    weights
        .iter()
        .rposition(|&w| w > 0.0)
        .unwrap_or(weights.len() - 1)
}

/// Eq. 9's argmax, ties broken uniformly by the ant's random stream.
pub fn argmax(weights: &[f64], rng: &mut ChaCha8Rng) -> usize {
    let best = weights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let ties = weights.iter().filter(|&&w| w == best).count();
    if ties <= 1 {
        return weights.iter().position(|&w| w == best).unwrap_or(0);
    }
    let nth = ((uniform(rng) * ties as f64) as usize).min(ties - 1);
    weights
        .iter()
        .enumerate()
        .filter(|&(_, &w)| w == best)
        .nth(nth)
        .map_or(0, |(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn streams_differ_per_ant_and_repeat_per_seed() {
        let a = uniform(&mut ant_rng(1, 1, 0));
        let b = uniform(&mut ant_rng(1, 1, 1));
        let c = uniform(&mut ant_rng(1, 2, 0));
        assert!(a != b && a != c);
        assert_eq!(a, uniform(&mut ant_rng(1, 1, 0)));
    }
}

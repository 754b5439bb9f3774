//! One ant's move (sections 2.2 and 3): candidates (free, unvisited, allowed by
//! `diagonal`), direction guidance (3.1) with its roulette fallback, the pseudo-random
//! proportional rule (Eq. 9) with the q0 schedule (Eq. 10), and the roulette wheel (Eq. 2).
//!
//! - [`reference`]: the move as the paper states it, written plainly (read this first);
//! - [`ant`]: an ant's state and the visited marks;
//! - [`fast`]: the walk the colony runs, the reference's moves over precomputed tables;
//! - [`peaks`]: the look-ahead that lets a guided step skip the visited marks;
//! - [`streams`]: the ants' random streams and the draws a move makes.

pub mod ant;
mod fast;
pub mod peaks;
pub mod reference;
pub mod streams;
mod tally;

#[cfg(test)]
mod fast_takes_the_reference_moves;

pub use ant::{Ant, AntStatus, Marks};
pub use peaks::{Ahead, PeakMoves};
pub use reference::{Candidate, Reference, Stand};
pub use streams::{AntRng, Split, Streams, ant_rng, threshold, uniform};

use super::heuristic::Heuristic;
use super::params::{DeadEnd, GuidanceReference, GuidanceRule, Q0Schedule, Strategies};
use super::pheromone::Pheromone;
use crate::grid::{CellIndex, Dir, Neighbourhood, Pos};
use std::f64::consts::SQRT_2;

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

/// The cost of a step in direction `d`: √2 for a diagonal, 1 otherwise.
#[inline(always)]
pub(super) fn step_of(d: u8) -> f64 {
    if d & 1 == 1 { SQRT_2 } else { 1.0 }
}

pub(super) fn dir_between(nb: &Neighbourhood, from: CellIndex, to: CellIndex) -> Option<u8> {
    nb.moves(from).find(|&(_, j)| j == to).map(|(d, _)| d as u8)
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
}

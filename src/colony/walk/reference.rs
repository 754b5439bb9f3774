//! The paper's move, written plainly (SPEC 3): the place to read, or to change, how an ant
//! chooses its next cell.
//!
//! - [`Reference::candidates`]: J of Eq. 2, the free unvisited neighbours the `diagonal`
//!   rule allows, each marked as kept or not by direction guidance (3.1);
//! - [`Reference::considered`]: the guided candidates when any is free, else all of them
//!   (the roulette fallback of 3.1, Fig. 3(b));
//! - [`Reference::weight`]: Eq. 2's numerator τ^α·η^β, with η of Eq. 3 (`eta_distance`) or
//!   η' of Eq. 6–8;
//! - [`Reference::choose`]: Eq. 9 with the q0 in force (when `deterministic_transition` is
//!   on and the ant is not falling back), else Eq. 2's roulette wheel.
//!
//! Nothing here is precomputed: each value is computed from the map, the settings and the
//! pheromone when it is asked for. The workbench's candidate overlay reads the move from
//! here; the colony runs the fast walk ([`super::fast`]), which takes these moves with tables
//! and without allocating, and a property test (`walk::fast_takes_the_reference_moves`)
//! holds it to this one move by move.
//!
//! How a move draws from the ant's stream is part of the reproducibility contract (SPEC 3),
//! so it is written here too: a move with one candidate to consider takes it without a draw;
//! a choice draws one 64-bit number, whose top 53 bits m give q = m·2⁻⁵³ for Eq. 9 and,
//! above q0, the roulette's uniform number from the same draw (see [`super::Split`]); a tie
//! for Eq. 9's best draws once more.

#[cfg(test)]
use super::ant::AntStatus;
use super::streams::{AntRng, threshold, uniform};
use crate::colony::heuristic::{adaptive_eta, pow, step_eta, target_eta};
use crate::colony::params::{Config, EtaDistance, GuidanceReference, GuidanceRule, StartDistance};
use crate::colony::pheromone::Pheromone;
use crate::grid::{Dir, Grid, Pos, euclidean};
use rand::Rng;

/// What a move reads besides the ant: the map, S and T, the settings and the pheromone of
/// the iteration under way.
#[derive(Clone, Copy)]
pub struct Reference<'a> {
    pub grid: &'a Grid,
    pub start: Pos,
    pub target: Pos,
    pub config: &'a Config,
    pub pheromone: &'a Pheromone,
    /// q0 of the iteration (Eq. 10).
    pub q0: f64,
}

/// What a move knows of the ant: where it stands, the direction of its last step (none
/// before the first), how far it has walked, and which cells it has visited.
pub struct Stand<'a> {
    pub cell: Pos,
    pub last: Option<Dir>,
    pub travelled: f64,
    pub visited: &'a dyn Fn(Pos) -> bool,
}

/// One candidate of a move.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Candidate {
    pub dir: Dir,
    pub cell: Pos,
    /// Kept by direction guidance (every candidate when guidance is off).
    pub guided: bool,
}

impl Reference<'_> {
    /// J of Eq. 2: the neighbours the `diagonal` rule allows that are free and not visited,
    /// in direction order, each marked as guided or not.
    pub fn candidates(&self, ant: &Stand<'_>) -> Vec<Candidate> {
        self.grid
            .moves(ant.cell, self.config.params.diagonal)
            .filter(|&(_, cell)| !(ant.visited)(cell))
            .map(|(dir, cell)| Candidate {
                dir,
                cell,
                guided: self.is_guided(ant.cell, dir),
            })
            .collect()
    }

    /// Direction guidance (3.1): with (sx, sy) the signs of T − R in paper coordinates (y
    /// up), R = S or the ant's cell (`guidance_reference`), a step (dx, dy) is kept when
    /// dx·sx ≥ 0 and dy·sy ≥ 0 (`guidance_rule = both`: three of eight for a diagonal S→T)
    /// or when dx·sx > 0 or dy·sy > 0 (`either`, Algorithm 1 line 39). Without guidance
    /// every step is kept.
    pub fn is_guided(&self, at: Pos, dir: Dir) -> bool {
        let s = &self.config.strategies;
        if !s.direction_guidance {
            return true;
        }
        let from = match s.guidance_reference {
            GuidanceReference::Start => self.start,
            GuidanceReference::Current => at,
        };
        let sx = (self.target.col as i64 - from.col as i64).signum();
        let sy = (from.row as i64 - self.target.row as i64).signum();
        let (dx, dy) = dir.paper_delta();
        let (dx, dy) = (i64::from(dx), i64::from(dy));
        match s.guidance_rule {
            GuidanceRule::Both => dx * sx >= 0 && dy * sy >= 0,
            GuidanceRule::Either => dx * sx > 0 || dy * sy > 0,
        }
    }

    /// The candidates the ant chooses among: the guided ones when any exists, else all of
    /// them, and whether it fell back to all (no guided one, but some candidate).
    pub fn considered(candidates: &[Candidate]) -> (Vec<Candidate>, bool) {
        let guided: Vec<Candidate> = candidates.iter().copied().filter(|c| c.guided).collect();
        if guided.is_empty() {
            (candidates.to_vec(), !candidates.is_empty())
        } else {
            (guided, false)
        }
    }

    /// Eq. 2's numerator τ(i, j)^α · η(i, j)^β for the step to candidate `c`.
    pub fn weight(&self, ant: &Stand<'_>, c: &Candidate) -> f64 {
        let p = &self.config.params;
        let tau = self.pheromone.tau(self.grid.index(ant.cell), c.dir.index());
        pow(tau, p.alpha) * pow(self.eta(ant, c), p.beta)
    }

    /// η of the step to candidate `c`: η' of Eq. 6 (G·d_Sj + a·c + H·d_jT in the
    /// denominator, H of Eq. 7) with `adaptive_heuristic`, else Eq. 3's 1/d, d the step
    /// (1 or √2) or the distance from the candidate to T (`eta_distance`). When S = T there
    /// is no d_ST for Eq. 7, and Eq. 3 serves.
    pub fn eta(&self, ant: &Stand<'_>, c: &Candidate) -> f64 {
        let (s, p) = (&self.config.strategies, &self.config.params);
        let d_st = euclidean(self.start, self.target);
        let d_jt = euclidean(c.cell, self.target);
        if s.adaptive_heuristic && d_st != 0.0 {
            let d_sj = match s.start_distance {
                StartDistance::Euclidean => euclidean(self.start, c.cell),
                StartDistance::Travelled => ant.travelled + c.dir.cost(),
            };
            // c(i) of Eq. 6: the step turns from the one into the ant's cell.
            let turn = ant.last.is_some_and(|last| last != c.dir);
            adaptive_eta(p, d_sj, d_jt, d_st, turn)
        } else {
            match s.eta_distance {
                EtaDistance::Step => step_eta(c.dir.is_diagonal()),
                EtaDistance::Target => target_eta(d_jt),
            }
        }
    }

    /// The index of the weight the ant takes. One weight: it, without a draw. Otherwise one
    /// draw m (53 bits): with `deterministic_transition`, and not `fallback`, q = m·2⁻⁵³ <
    /// q0 takes the largest weight (Eq. 9), else the roulette runs at the uniform number
    /// the rest of the draw gives, (m − t)/(2⁵³ − t) for t = ⌈q0·2⁵³⌉; without, the
    /// roulette runs at m·2⁻⁵³ (Eq. 2).
    pub fn choose(&self, weights: &[f64], fallback: bool, rng: &mut AntRng) -> usize {
        if weights.len() == 1 {
            return 0;
        }
        if self.config.strategies.deterministic_transition && !fallback {
            let m = rng.next_u64() >> 11;
            let t = threshold(self.q0);
            if m < t {
                argmax(weights, rng)
            } else {
                roulette(weights, (m - t) as f64 / ((1u64 << 53) - t) as f64)
            }
        } else {
            roulette(weights, uniform(rng))
        }
    }

    /// The ant's next step: the candidate it takes, or None at a dead end (no candidate at
    /// all; the ant then dies or steps back, by `dead_end`).
    pub fn next(&self, ant: &Stand<'_>, rng: &mut AntRng) -> Option<Candidate> {
        let (considered, fallback) = Reference::considered(&self.candidates(ant));
        let weights: Vec<f64> = considered.iter().map(|c| self.weight(ant, c)).collect();
        (!considered.is_empty()).then(|| considered[self.choose(&weights, fallback, rng)])
    }
}

/// Eq. 2's roulette wheel at the uniform number `u` in [0, 1): candidate i when u·Σw falls
/// in the i-th stretch of the running sum. When the sum is zero or not finite (τ or η
/// underflowed or overflowed), every candidate is equally likely: ⌊u·n⌋. When rounding
/// leaves u·Σw at the very top, the last candidate with a positive weight.
pub fn roulette(weights: &[f64], u: f64) -> usize {
    let n = weights.len();
    let total: f64 = weights.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return ((u * n as f64) as usize).min(n - 1);
    }
    let r = u * total;
    let mut running = 0.0;
    for (i, w) in weights.iter().enumerate() {
        running += w;
        if r < running {
            return i;
        }
    }
    weights.iter().rposition(|&w| w > 0.0).unwrap_or(n - 1)
}

/// Eq. 9's argmax: the largest weight, a tie broken by one more draw (the ⌊u·count⌋-th of
/// the tied, in direction order); the first when none is a number.
pub fn argmax(weights: &[f64], rng: &mut AntRng) -> usize {
    let best = weights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let tied: Vec<usize> = (0..weights.len()).filter(|&i| weights[i] == best).collect();
    match tied.len() {
        0 => 0,
        1 => tied[0],
        count => tied[((uniform(rng) * count as f64) as usize).min(count - 1)],
    }
}

/// An ant walked by the reference move alone: its path, its visited cells (a dead end left
/// by backtracking stays visited), length, last step, status and stream. What the colony's
/// ants do with the fast walk, written plainly, for the property test that compares the two.
#[cfg(test)]
#[derive(Clone, Debug)]
pub struct PlainAnt {
    pub path: Vec<Pos>,
    pub visited: std::collections::HashSet<Pos>,
    pub length: f64,
    pub last: Option<Dir>,
    pub status: AntStatus,
    pub backtracks: u32,
    pub rng: AntRng,
}

#[cfg(test)]
impl PlainAnt {
    /// At S with its stream, walking (or arrived, when S is T).
    pub fn launch(start: Pos, target: Pos, rng: AntRng) -> PlainAnt {
        PlainAnt {
            path: vec![start],
            visited: [start].into(),
            length: 0.0,
            last: None,
            status: if start == target {
                AntStatus::Arrived
            } else {
                AntStatus::Walking
            },
            backtracks: 0,
            rng,
        }
    }

    /// One move: a step to the candidate the reference chooses, or the dead end handled by
    /// `dead_end` (die, or step back: the cell left stays visited).
    pub fn step(&mut self, r: &Reference<'_>) {
        let at = *self.path.last().expect("a path starts at S");
        let visited = &self.visited;
        let stand = Stand {
            cell: at,
            last: self.last,
            travelled: self.length,
            visited: &|p| visited.contains(&p),
        };
        let next = r.next(&stand, &mut self.rng);
        match next {
            Some(c) => {
                self.path.push(c.cell);
                self.visited.insert(c.cell);
                self.length += c.dir.cost();
                self.last = Some(c.dir);
                if c.cell == r.target {
                    self.status = AntStatus::Arrived;
                }
            }
            None => {
                let backtrack = r.config.strategies.dead_end == crate::colony::DeadEnd::Backtrack;
                if backtrack && self.path.len() > 1 {
                    let left = self.path.pop().expect("len > 1");
                    let back = *self.path.last().expect("len > 1");
                    let undone = Dir::between(back, left).expect("a path of single steps");
                    self.length = (self.length - undone.cost()).max(0.0);
                    self.last = match self.path.len() {
                        1 => None,
                        len => Dir::between(self.path[len - 2], back),
                    };
                    self.backtracks += 1;
                } else {
                    self.status = AntStatus::Dead;
                }
            }
        }
    }

    /// Moves until the ant arrives or dies; returns the moves made.
    pub fn walk_to_end(&mut self, r: &Reference<'_>) -> u64 {
        let mut moves = 0;
        while self.status == AntStatus::Walking {
            self.step(r);
            moves += 1;
        }
        moves
    }
}

#[cfg(test)]
mod tests {
    use super::super::streams::ant_rng;
    use super::*;
    use crate::colony::Variant;
    use crate::grid::Neighbourhood;

    #[test]
    fn roulette_follows_weights_and_survives_zeros() {
        let mut rng = ant_rng(7, 1, 0);
        let mut counts = [0usize; 3];
        for _ in 0..30_000 {
            counts[roulette(&[1.0, 2.0, 0.0], uniform(&mut rng))] += 1;
        }
        assert_eq!(counts[2], 0);
        let ratio = counts[1] as f64 / counts[0] as f64;
        assert!((ratio - 2.0).abs() < 0.1, "{counts:?}");
        let mut seen = [false; 3];
        for _ in 0..200 {
            seen[roulette(&[0.0, 0.0, 0.0], uniform(&mut rng))] = true;
            assert!(roulette(&[f64::INFINITY, 1.0, 1.0], uniform(&mut rng)) < 3);
        }
        assert_eq!(seen, [true; 3]);
        // At the very top of the wheel: the last candidate with a positive weight.
        assert_eq!(roulette(&[1.0, 1.0, 0.0], 1.0), 1);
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
        assert_eq!(argmax(&[f64::NAN, f64::NAN], &mut rng), 0);
    }

    /// Fig. 3(b): with guidance from S to a T at the lower right, the guided moves are E, S
    /// and SE (D3–D5 of Fig. 2); with those three blocked the ant considers the others, by
    /// the roulette wheel alone, whatever q0.
    #[test]
    fn guided_candidates_and_the_fallback_of_fig_3b() {
        let grid = Grid::new(5, 5);
        let (start, target) = (Pos::new(0, 0), Pos::new(4, 4));
        let config = Config::variant(Variant::Aco3);
        let nb = Neighbourhood::new(&grid, config.params.diagonal);
        let pheromone = Pheromone::new(&grid, &nb, start, target, false, 1.0);
        let at = Pos::new(2, 2);
        let stand = |visited: &'static dyn Fn(Pos) -> bool| Stand {
            cell: at,
            last: Some(Dir::SE),
            travelled: 2.0 * std::f64::consts::SQRT_2,
            visited,
        };
        let r = Reference {
            grid: &grid,
            start,
            target,
            config: &config,
            pheromone: &pheromone,
            q0: 1.0,
        };
        let open = stand(&|_| false);
        let guided: Vec<Dir> = r
            .candidates(&open)
            .into_iter()
            .filter(|c| c.guided)
            .map(|c| c.dir)
            .collect();
        assert_eq!(guided, vec![Dir::E, Dir::S, Dir::SE]);
        let (considered, fallback) = Reference::considered(&r.candidates(&open));
        assert_eq!((considered.len(), fallback), (3, false));
        // q0 = 1: Eq. 9 always, the best of the three is the straight diagonal (no turn).
        let mut rng = ant_rng(1, 1, 0);
        assert_eq!(r.next(&open, &mut rng).map(|c| c.dir), Some(Dir::SE));
        let mut walled = grid.clone();
        for p in [Pos::new(2, 3), Pos::new(3, 2), Pos::new(3, 3)] {
            walled.set_blocked(p, true);
        }
        let r = Reference { grid: &walled, ..r };
        let (considered, fallback) = Reference::considered(&r.candidates(&open));
        assert!(fallback);
        // No corner cutting: NE and SW pass between a blocked cell and a free one.
        let dirs: Vec<Dir> = considered.iter().map(|c| c.dir).collect();
        assert_eq!(dirs, vec![Dir::N, Dir::NW, Dir::W]);
        // Everything visited: a dead end.
        assert_eq!(r.next(&stand(&|_| true), &mut rng), None);
    }

    /// Eq. 3 and Eq. 6 as `weight` computes them, against values by hand.
    #[test]
    fn weights_by_hand() {
        let grid = Grid::new(20, 20);
        let (start, target) = (Pos::new(0, 0), Pos::new(19, 19));
        let nb = Neighbourhood::new(&grid, Default::default());
        let pheromone = Pheromone::new(&grid, &nb, start, target, false, 1.0);
        let c = Candidate {
            dir: Dir::E,
            cell: Pos::new(0, 1),
            guided: true,
        };
        let stand = Stand {
            cell: start,
            last: None,
            travelled: 0.0,
            visited: &|p| p == Pos::new(0, 0),
        };
        let mut config = Config::variant(Variant::Aco2);
        let r = |config: &Config| {
            Reference {
                grid: &grid,
                start,
                target,
                config,
                pheromone: &pheromone,
                q0: 0.5,
            }
            .weight(&stand, &c)
        };
        // η' at (0, 1): d_Sj = 1, d_jT = √685, H = 0.9 − 0.7·e^(−√685/(19√2)) = 0.635712…,
        // η' = 1 / (0.364288 + 0.635712·26.1725) = 0.0588150; τ = 1.
        assert!((r(&config) / 0.058_815_0f64.powi(7) - 1.0).abs() < 1e-5);
        config.strategies.adaptive_heuristic = false;
        assert_eq!(r(&config), 1.0, "Eq. 3, a straight step");
        config.strategies.eta_distance = EtaDistance::Target;
        assert!((r(&config) / (1.0 / 685f64.sqrt()).powi(7) - 1.0).abs() < 1e-12);
    }
}

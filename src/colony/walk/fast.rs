//! The fast walk: the move of [`super::reference`] taken with precomputed tables, fixed
//! arrays of at most eight candidates and no allocation, in one monomorphised loop per way of
//! reading τ^α and of computing η^β. The property test `walk::fast_takes_the_reference_moves`
//! holds it to the reference move by move.

use super::ant::{Ant, AntStatus, Marks};
use super::peaks::{Ahead, PeakMove};
use super::streams::{AntRng, Split, uniform};
use super::tally::{Way, tally};
use super::{Guidance, Walk, dir_between, step_of};
use crate::colony::heuristic::{Eta, Heuristic, LazyEtas};
use crate::colony::params::DeadEnd;
use crate::colony::pheromone::{CellEdges, Reader};
use crate::grid::CellIndex;

impl Walk<'_> {
    fn guidance_mask(&self, cur: CellIndex) -> u8 {
        let s = &self.settings;
        s.guidance
            .map_or(0xFF, |g| g.mask_at(cur, s.target, s.cols))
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
            Some(edges) => {
                tally(Way::UpToDate);
                self.walk_with(ant, marks, limit, UpToDate(edges))
            }
            None => {
                tally(Way::CatchingUp);
                self.walk_with(ant, marks, limit, CatchingUp(self.pheromone.reader()))
            }
        }
    }

    /// [`Walk::walk`] with one way of reading τ^α, the form of η^β chosen next.
    #[inline(always)]
    fn walk_with(&self, ant: &mut Ant, marks: &mut Marks, limit: u64, edges: impl Edges) -> u64 {
        match self.heuristic.eta() {
            Eta::Distance(d) => {
                tally(Way::EtaStep);
                self.walk_by(ant, marks, limit, &edges, distance_eta(d))
            }
            Eta::Table(table) => {
                tally(Way::EtaTable);
                self.walk_by(ant, marks, limit, &edges, table_eta(table))
            }
            Eta::Travelled(h) => {
                tally(Way::EtaTravelled);
                self.walk_by(ant, marks, limit, &edges, travelled_eta(h))
            }
        }
    }

    /// [`Walk::walk`] with the η' table filled on first read (large maps), kept out of
    /// line so that the other forms are compiled as they were.
    #[inline(never)]
    fn walk_lazy_eta(&self, ant: &mut Ant, marks: &mut Marks, limit: u64, lazy: &LazyEtas) -> u64 {
        let eta = lazy_eta(lazy);
        tally(Way::EtaTableFilledOnRead);
        match self.pheromone.tau_alpha_edges() {
            Some(edges) => {
                tally(Way::UpToDate);
                self.walk_by(ant, marks, limit, &UpToDate(edges), eta)
            }
            None => {
                tally(Way::CatchingUp);
                self.walk_by(ant, marks, limit, &CatchingUp(self.pheromone.reader()), eta)
            }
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
        while moves < limit {
            moves += 1;
            // At the ant's peak, from the table when there is one: no visited marks to look
            // at, and the candidates' cells without the loads that wait on one another.
            let (d, j) = if at.phi == at.peak
                && let Some(p) = peaks.get(at.pos).filter(|p| p.n != 0)
            {
                self.peak_step(p, &at, edges, &eta, &mut buf, &mut ant.rng)
            } else {
                let gmask = fixed.unwrap_or_else(|| self.guidance_mask(at.pos));
                let chosen = self.step_from(
                    &at,
                    marks,
                    gmask,
                    (edges, &eta),
                    (&mut c, &mut buf),
                    &mut ant.rng,
                );
                let Some(d) = chosen else {
                    // A dead end: the ant dies, or steps back.
                    at.store(ant);
                    let undone = self.dead_end(ant);
                    if ant.status != AntStatus::Walking {
                        tally(Way::Died);
                        break;
                    }
                    tally(Way::SteppedBack);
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
                };
                (d, self.nb.neighbour(at.pos, d))
            };
            at.step(d, j, rise[d], &mut ant.path, marks);
            if j == target {
                ant.status = AntStatus::Arrived;
                break;
            }
        }
        at.store(ant);
        moves
    }

    /// A move from the ant's peak by the peak table's entry `p` (one to three guided moves:
    /// with none guided the ant draws among the others, and a potential allows no more than
    /// three): the direction and the cell it enters.
    #[inline(always)]
    fn peak_step(
        &self,
        p: &PeakMove,
        at: &Stride,
        edges: &impl Edges,
        eta: &impl Fn(CellIndex, bool, bool, f64) -> f64,
        buf: &mut CellEdges,
        rng: &mut AntRng,
    ) -> (usize, CellIndex) {
        tally([Way::PeakLone, Way::PeakTwo, Way::PeakThree][usize::from(p.n - 1) % 3]);
        let k = if p.n == 1 {
            // One candidate: it, and no draw.
            0
        } else {
            let tau = edges.out_of(at.pos, buf);
            let weight = |k: usize| {
                let (d, j) = p.step(k);
                at.weight(tau, d, j, eta)
            };
            if p.n == 2 {
                self.choose(&[weight(0), weight(1)], rng) % 2
            } else {
                self.choose(&[weight(0), weight(1), weight(2)], rng) % 3
            }
        };
        p.step(k)
    }

    /// A move anywhere else: the direction the ant takes among its candidates (guided by
    /// `gmask`), or None at a dead end.
    #[inline(always)]
    fn step_from<E: Edges, F: Fn(CellIndex, bool, bool, f64) -> f64>(
        &self,
        at: &Stride,
        marks: &Marks,
        gmask: u8,
        (edges, eta): (&E, &F),
        (c, buf): (&mut Gathered, &mut CellEdges),
        rng: &mut AntRng,
    ) -> Option<usize> {
        let mask = self.nb.mask(at.pos);
        // The unvisited neighbours, once read (not at the ant's peak).
        let mut free = None;
        // The candidates direction guidance keeps: only the allowed, guided directions are
        // visited (three of eight for a diagonal S→T), the others only when none of these is
        // free.
        let guided = if at.phi == at.peak {
            // Every guided step leads higher than any cell visited (see `Ahead`).
            tally(Way::AheadWithoutTable);
            mask & gmask
        } else {
            *free.insert(marks.free_around(at.pos, at.generation)) & mask & gmask
        };
        let d = if guided != 0 {
            if guided & (guided - 1) == 0 {
                // One candidate: it, and no draw (whatever q or the wheel's number, the ant
                // takes it).
                tally(Way::GuidedLone);
                guided.trailing_zeros() as u8
            } else {
                // τ^α is read only for a choice (a lone candidate needs no weight).
                let tau = edges.out_of(at.pos, buf);
                match self.few(at, tau, guided, eta) {
                    Few::Two(d, w) => {
                        tally(Way::GuidedTwo);
                        d[self.choose(&w, rng) % 2] as u8
                    }
                    Few::Three(d, w) => {
                        tally(Way::GuidedThree);
                        d[self.choose(&w, rng) % 3] as u8
                    }
                    Few::More => {
                        tally(Way::GuidedMore);
                        self.weigh(at, tau, guided, eta, c);
                        c.dirs[self.choose(&c.weights[..c.n], rng) & 7]
                    }
                }
            }
        } else {
            // No candidate survived guidance: the roulette wheel over all of them (3.1,
            // Fig. 3(b)); with none at all the ant is at a dead end.
            let free = free.unwrap_or_else(|| marks.free_around(at.pos, at.generation));
            let others = free & mask & !gmask;
            if others == 0 {
                return None;
            }
            if others & (others - 1) == 0 {
                tally(Way::FallbackLone);
                others.trailing_zeros() as u8
            } else {
                let tau = edges.out_of(at.pos, buf);
                match self.few(at, tau, others, eta) {
                    Few::Two(d, w) => {
                        tally(Way::FallbackTwo);
                        d[wheel(&w, uniform(rng)) % 2] as u8
                    }
                    Few::Three(d, w) => {
                        tally(Way::FallbackThree);
                        d[wheel(&w, uniform(rng)) % 3] as u8
                    }
                    Few::More => {
                        tally(Way::FallbackMore);
                        self.weigh(at, tau, others, eta, c);
                        c.dirs[c.roulette(rng) & 7]
                    }
                }
            }
        };
        Some(usize::from(d & 7))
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
    /// Eq. 2's roulette wheel (see [`wheel`]), with a draw of its own.
    #[inline(always)]
    fn roulette(&self, rng: &mut AntRng) -> usize {
        self.roulette_at(uniform(rng))
    }

    /// Eq. 2's roulette wheel at the uniform number `u` in [0, 1).
    #[inline(always)]
    fn roulette_at(&self, u: f64) -> usize {
        wheel(&self.weights[..self.n], u)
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
        tally(Way::TieForTheBest);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::heuristic::Heuristic;
    use crate::colony::pheromone::Pheromone;
    use crate::colony::walk::{PeakMoves, WalkSettings, threshold};
    use crate::grid::{Neighbourhood, Pos};
    use rand::{Rng, SeedableRng};

    /// The unrolled wheel and argmax pick what the reference's plain `roulette` and `argmax`
    /// pick, for one to eight weights with zeros, subnormals, huge values, infinities and
    /// NaN among them, at uniform numbers across [0, 1) and at its very top, and take the
    /// same draws for a tie (the fixed arrays of two and three the walk passes too).
    #[test]
    fn wheel_and_best_of_pick_as_the_reference() {
        use crate::colony::walk::reference;
        let odd = [
            0.0,
            5e-324,
            1e-300,
            1e300,
            f64::MAX,
            f64::INFINITY,
            f64::NAN,
            0.5,
            0.5,
        ];
        let mut rng = AntRng::seed_from_u64(3);
        let mut checked = 0;
        for round in 0..20_000 {
            let n = 1 + round % 8;
            let w: Vec<f64> = (0..n)
                .map(|_| match rng.next_u64() % 4 {
                    0 => odd[(rng.next_u64() % odd.len() as u64) as usize],
                    1 => 0.25,
                    _ => uniform(&mut rng),
                })
                .collect();
            let u = if round % 50 == 0 {
                1.0 - f64::EPSILON / 2.0
            } else {
                uniform(&mut rng)
            };
            assert_eq!(wheel(&w, u), reference::roulette(&w, u), "{w:?} at {u}");
            let (mut a, mut b) = (rng.clone(), rng.clone());
            let pick = best_of(&w, &mut a);
            assert_eq!(pick, reference::argmax(&w, &mut b), "{w:?}");
            assert_eq!(a.next_u64(), b.next_u64(), "{w:?}: the draws taken");
            if let [x, y] = w[..] {
                assert_eq!(wheel(&[x, y], u), wheel(&w, u));
                assert_eq!(best_of(&[x, y], &mut rng.clone()), pick);
            }
            checked += 1;
        }
        assert_eq!(checked, 20_000);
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
        use crate::colony::params::Config;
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
                        assert_eq!(best_of(&w, &mut r1), best_of(&c.weights[..c.n], &mut r2));
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 1000, "{checked}");
    }
}

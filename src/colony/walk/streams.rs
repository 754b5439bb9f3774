//! The ants' random streams (SPEC 3, reproducibility): one per (seed, iteration, ant), so a
//! run does not depend on threads or on how it is stepped; and the draws a move makes from
//! its stream (a uniform number, and one draw split at q0 for Eq. 9).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_xoshiro::Xoshiro256PlusPlus;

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

#[cfg(test)]
mod tests {
    use super::*;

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

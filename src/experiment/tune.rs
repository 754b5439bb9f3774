//! Automatic configuration by racing, in the spirit of F-race / irace.
//!
//! 1. Sample candidates: the base configuration first, then `n − 1` random ones, each
//!    tuned parameter drawn uniformly from its [`range`] (rounded to 3 decimals) by a
//!    ChaCha8 stream of the tuning seed; `w_hmin > w_hmax` draws are swapped.
//! 2. Round r (r = 1, 2, …) runs every surviving candidate once on every map with colony
//!    seed `seed + r − 1`: the instances (blocks) are map × seed, and all survivors see the
//!    same ones.
//! 3. From round `first_test` on, the Friedman test of [`super::friedman`] (α = 0.05)
//!    drops every candidate whose rank sum is significantly worse than the best's.
//! 4. The race ends when the budget (total colony runs) cannot pay for another full round,
//!    when one candidate is left, or on a stop request.
//!
//! Objective of one run, compared lexicographically: found a path (yes before no), then
//! length, then turns, then convergence iteration; ranks within an instance follow it
//! (equal lengths within 1e-9 count as equal). The winner is the survivor with the best
//! mean objective over all rounds: success rate, then mean length, then mean turns, then
//! mean convergence iteration.

use super::friedman::{Friedman, friedman, ranks_by};
use super::{
    Control, ExperimentError, Instance, Job, RunOutcome, Setting, check_settings, run_jobs,
};
use crate::colony::Config;
use crate::colony::ant::uniform;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::cmp::Ordering;

/// The parameters `tune` may vary, with the interval it samples them from. The paper's
/// section 3.6 steps a over [1, 9] and the others over [0.1, 0.9]; a = 0 (no turn
/// penalty) and q0_initial and w_hmax up to 1 are also legal, so they are included.
pub const RANGES: &[(&str, f64, f64)] = &[
    ("a", 0.0, 9.0),
    ("w_hmax", 0.1, 1.0),
    ("w_hmin", 0.0, 0.9),
    ("q0_initial", 0.0, 1.0),
    ("rho", 0.05, 0.95),
    ("alpha", 0.5, 3.0),
    ("beta", 1.0, 15.0),
    ("k", 0.0, 5.0),
    ("n", 0.1, 1.0),
];

/// The interval `tune` samples `name` from.
pub fn range(name: &str) -> Option<(f64, f64)> {
    RANGES
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, lo, hi)| (lo, hi))
}

/// The default parameters to tune: section 3.6's five.
pub const DEFAULT_PARAMS: &[&str] = &["a", "w_hmax", "w_hmin", "q0_initial", "rho"];

/// How to race.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneSpec {
    pub params: Vec<String>,
    /// Total colony runs allowed.
    pub budget: usize,
    /// Candidates at the start (the base included); `None`: `budget / (10 · maps)`,
    /// clamped to 2..=64, so the field could run about ten rounds without eliminations.
    pub candidates: Option<usize>,
    /// The first round after which candidates may be dropped.
    pub first_test: usize,
    pub seed: u64,
}

impl TuneSpec {
    pub fn new(params: Vec<String>, budget: usize, seed: u64) -> TuneSpec {
        TuneSpec {
            params,
            budget,
            candidates: None,
            first_test: 3,
            seed,
        }
    }

    fn candidate_count(&self, maps: usize) -> usize {
        self.candidates
            .unwrap_or(self.budget / (10 * maps.max(1)))
            .clamp(2, 64)
    }
}

/// The objective of one run (see the module doc), ordered best first.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RunScore {
    pub found: bool,
    pub length: f64,
    pub turns: usize,
    pub convergence: usize,
}

impl RunScore {
    fn of(o: &RunOutcome) -> RunScore {
        RunScore {
            found: o.found,
            length: o.length.unwrap_or(f64::INFINITY),
            turns: o.turns.unwrap_or(usize::MAX),
            convergence: o.convergence.unwrap_or(usize::MAX),
        }
    }

    fn cmp(&self, other: &RunScore) -> Ordering {
        other
            .found
            .cmp(&self.found)
            .then_with(|| cmp_len(self.length, other.length))
            .then_with(|| self.turns.cmp(&other.turns))
            .then_with(|| self.convergence.cmp(&other.convergence))
    }
}

fn cmp_len(a: f64, b: f64) -> Ordering {
    if (a - b).abs() <= 1e-9 * a.abs().max(1.0) {
        Ordering::Equal
    } else {
        a.total_cmp(&b)
    }
}

/// A candidate's mean objective over the runs it had.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Objective {
    pub runs: usize,
    pub success_rate: f64,
    /// Means over the runs that found a path (∞ when none did).
    pub length: f64,
    pub turns: f64,
    pub convergence: f64,
}

impl Objective {
    pub fn of(outcomes: &[RunOutcome]) -> Objective {
        let found: Vec<&RunOutcome> = outcomes.iter().filter(|o| o.found).collect();
        let mean = |f: &dyn Fn(&RunOutcome) -> f64| {
            if found.is_empty() {
                f64::INFINITY
            } else {
                found.iter().map(|o| f(o)).sum::<f64>() / found.len() as f64
            }
        };
        Objective {
            runs: outcomes.len(),
            success_rate: if outcomes.is_empty() {
                0.0
            } else {
                found.len() as f64 / outcomes.len() as f64
            },
            length: mean(&|o| o.length.unwrap_or(0.0)),
            turns: mean(&|o| o.turns.unwrap_or(0) as f64),
            convergence: mean(&|o| o.convergence.unwrap_or(0) as f64),
        }
    }

    /// Lexicographic: higher success rate, then shorter mean length, fewer mean turns,
    /// earlier mean convergence.
    // Not `Ord`: the order holds floats compared with total_cmp, not a total equality.
    #[allow(clippy::should_implement_trait)]
    pub fn cmp(&self, other: &Objective) -> Ordering {
        other
            .success_rate
            .total_cmp(&self.success_rate)
            .then_with(|| cmp_len(self.length, other.length))
            .then_with(|| cmp_len(self.turns, other.turns))
            .then_with(|| cmp_len(self.convergence, other.convergence))
    }
}

/// One sampled configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub id: usize,
    pub config: Config,
    /// The tuned parameters' values, in `TuneSpec::params` order.
    pub values: Vec<(String, f64)>,
    /// One outcome per instance raced so far.
    pub outcomes: Vec<RunOutcome>,
    /// The round after which it was dropped, if it was.
    pub dropped_after: Option<usize>,
}

/// What happened in one round, for the race log.
#[derive(Clone, Debug, PartialEq)]
pub struct Round {
    pub round: usize,
    pub seed: u64,
    /// (candidate id, mean objective so far) of those that ran this round.
    pub alive: Vec<(usize, Objective)>,
    pub test: Option<Friedman>,
    /// (candidate id, rank sum) of those dropped after this round.
    pub dropped: Vec<(usize, f64)>,
    pub runs_used: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Race {
    pub params: Vec<String>,
    pub budget: usize,
    pub runs_used: usize,
    pub candidates: Vec<Candidate>,
    pub rounds: Vec<Round>,
    /// Index into `candidates` (also its id).
    pub winner: usize,
    /// Colony seeds of the rounds run (round r used `seeds[r − 1]` on every map).
    pub seeds: Vec<u64>,
    pub interrupted: bool,
    pub instances: Vec<String>,
}

impl Race {
    pub fn winner(&self) -> &Candidate {
        &self.candidates[self.winner]
    }
}

/// Checks the parameter names and samples the candidates (the base first).
pub fn sample(
    base: &Config,
    spec: &TuneSpec,
    maps: usize,
) -> Result<Vec<Candidate>, ExperimentError> {
    if spec.params.is_empty() {
        return Err(ExperimentError::Spec(
            "--params: name at least one parameter".into(),
        ));
    }
    for p in &spec.params {
        if range(p).is_none() {
            let names: Vec<&str> = RANGES.iter().map(|r| r.0).collect();
            return Err(ExperimentError::Spec(format!(
                "--params {p}: cannot be tuned (expected some of: {})",
                names.join(", ")
            )));
        }
    }
    let values_of = |c: &Config| -> Vec<(String, f64)> {
        spec.params
            .iter()
            .map(|p| {
                let v = c.get(p).and_then(|t| t.parse().ok()).unwrap_or(f64::NAN);
                (p.clone(), v)
            })
            .collect()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    rng.set_stream(0x7475_6e65); // "tune": apart from every colony's streams
    let n = spec.candidate_count(maps);
    let mut candidates = vec![Candidate {
        id: 0,
        config: base.clone(),
        values: values_of(base),
        outcomes: Vec::new(),
        dropped_after: None,
    }];
    let mut attempts = 0;
    while candidates.len() < n {
        attempts += 1;
        if attempts > 100 * n {
            return Err(ExperimentError::Spec(
                "could not sample valid candidates from the parameter ranges".into(),
            ));
        }
        let mut draws: Vec<(String, f64)> = spec
            .params
            .iter()
            .map(|p| {
                let (lo, hi) = range(p).unwrap_or((0.0, 1.0));
                let v = lo + uniform(&mut rng) * (hi - lo);
                (p.clone(), (v * 1000.0).round() / 1000.0)
            })
            .collect();
        order_weights(&mut draws, base);
        let mut config = base.clone();
        for (p, v) in &draws {
            if let Some(slot) = config.params.float_mut(p) {
                *slot = *v;
            }
        }
        if config.validate().is_ok() {
            candidates.push(Candidate {
                id: candidates.len(),
                values: values_of(&config),
                config,
                outcomes: Vec::new(),
                dropped_after: None,
            });
        }
    }
    Ok(candidates)
}

/// Makes a draw respect w_hmin ≤ w_hmax (Eq. 7): swaps the two when both were drawn,
/// else keeps the drawn one on its side of the base's other weight.
fn order_weights(draws: &mut [(String, f64)], base: &Config) {
    let find = |d: &[(String, f64)], n: &str| d.iter().position(|(p, _)| p == n);
    match (find(draws, "w_hmin"), find(draws, "w_hmax")) {
        (Some(lo), Some(hi)) => {
            if draws[lo].1 > draws[hi].1 {
                let (a, b) = (draws[lo].1, draws[hi].1);
                draws[lo].1 = b;
                draws[hi].1 = a;
            }
        }
        (Some(lo), None) => draws[lo].1 = draws[lo].1.min(base.params.w_hmax),
        (None, Some(hi)) => draws[hi].1 = draws[hi].1.max(base.params.w_hmin),
        (None, None) => {}
    }
}

/// Races candidates sampled around `base` on `instances` (see the module doc).
pub fn tune(
    instances: &[Instance],
    base: &Config,
    spec: &TuneSpec,
    control: Control<'_>,
) -> Result<Race, ExperimentError> {
    if instances.is_empty() {
        return Err(ExperimentError::Spec(
            "--maps: give at least one map".into(),
        ));
    }
    let mut candidates = sample(base, spec, instances.len())?;
    let settings: Vec<Setting<'_>> = candidates
        .iter()
        .flat_map(|c| {
            instances.iter().map(|instance| Setting {
                instance,
                config: c.config.clone(),
            })
        })
        .collect();
    check_settings(&settings)?;
    let m = instances.len();
    let mut race = Race {
        params: spec.params.clone(),
        budget: spec.budget,
        runs_used: 0,
        candidates: Vec::new(),
        rounds: Vec::new(),
        winner: 0,
        seeds: Vec::new(),
        interrupted: false,
        instances: instances.iter().map(|i| i.name.clone()).collect(),
    };
    let mut alive: Vec<usize> = (0..candidates.len()).collect();
    while alive.len() > 1 && race.runs_used + alive.len() * m <= spec.budget {
        if control.stopped() {
            race.interrupted = true;
            break;
        }
        let round = race.rounds.len() + 1;
        let seed = spec.seed.wrapping_add(round as u64 - 1);
        let jobs: Vec<Job> = alive
            .iter()
            .flat_map(|&c| {
                (0..m).map(move |i| Job {
                    setting: c * m + i,
                    seed,
                })
            })
            .collect();
        let results = run_jobs(&settings, &jobs, control);
        if results.iter().any(Option::is_none) {
            // A round is used whole or not at all, so every survivor has the same blocks.
            race.interrupted = true;
            break;
        }
        race.runs_used += results.len();
        race.seeds.push(seed);
        for (&c, chunk) in alive.iter().zip(results.chunks(m)) {
            candidates[c]
                .outcomes
                .extend(chunk.iter().flatten().cloned());
        }
        let mut log = Round {
            round,
            seed,
            alive: alive
                .iter()
                .map(|&c| (c, Objective::of(&candidates[c].outcomes)))
                .collect(),
            test: None,
            dropped: Vec::new(),
            runs_used: race.runs_used,
        };
        if round >= spec.first_test {
            let test = friedman(&rank_matrix(&candidates, &alive));
            for &j in &test.worse {
                let c = alive[j];
                candidates[c].dropped_after = Some(round);
                log.dropped.push((c, test.rank_sums[j]));
            }
            let worse = test.worse.clone();
            log.test = Some(test);
            alive = alive
                .iter()
                .enumerate()
                .filter(|(j, _)| !worse.contains(j))
                .map(|(_, &c)| c)
                .collect();
        }
        race.rounds.push(log);
    }
    race.winner = alive
        .iter()
        .copied()
        .min_by(|&a, &b| {
            Objective::of(&candidates[a].outcomes).cmp(&Objective::of(&candidates[b].outcomes))
        })
        .unwrap_or(0);
    race.candidates = candidates;
    Ok(race)
}

/// Ranks of the alive candidates on every instance (block) they all ran.
fn rank_matrix(candidates: &[Candidate], alive: &[usize]) -> Vec<Vec<f64>> {
    let blocks = alive
        .iter()
        .map(|&c| candidates[c].outcomes.len())
        .min()
        .unwrap_or(0);
    (0..blocks)
        .map(|b| {
            let scores: Vec<RunScore> = alive
                .iter()
                .map(|&c| RunScore::of(&candidates[c].outcomes[b]))
                .collect();
            ranks_by(&scores, RunScore::cmp)
        })
        .collect()
}

/// Runs `config` on `instances` with the given colony seeds (one run per map and seed),
/// the way the race did: for checking a winner against the base on the same instances.
pub fn evaluate(
    instances: &[Instance],
    config: &Config,
    seeds: &[u64],
    control: Control<'_>,
) -> Result<Objective, ExperimentError> {
    let settings: Vec<Setting<'_>> = instances
        .iter()
        .map(|instance| Setting {
            instance,
            config: config.clone(),
        })
        .collect();
    check_settings(&settings)?;
    let jobs: Vec<Job> = seeds
        .iter()
        .flat_map(|&seed| (0..instances.len()).map(move |setting| Job { setting, seed }))
        .collect();
    let outcomes: Vec<RunOutcome> = run_jobs(&settings, &jobs, control)
        .into_iter()
        .flatten()
        .collect();
    Ok(Objective::of(&outcomes))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    fn params() -> Vec<String> {
        DEFAULT_PARAMS.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn samples_are_valid_seeded_and_start_with_the_base() {
        let base = small("msaaco");
        let mut spec = TuneSpec::new(params(), 200, 5);
        spec.candidates = Some(12);
        let a = sample(&base, &spec, 1).unwrap();
        let b = sample(&base, &spec, 1).unwrap();
        assert_eq!(a, b, "same tuning seed, same candidates");
        assert_eq!(a.len(), 12);
        assert_eq!(a[0].config, base);
        for c in &a {
            assert!(c.config.validate().is_ok());
            assert!(c.config.params.w_hmin <= c.config.params.w_hmax);
            for (p, v) in &c.values {
                let (lo, hi) = range(p).unwrap();
                if c.id > 0 {
                    assert!((lo..=hi).contains(v), "{p} = {v}");
                }
            }
        }
        let mut bad = spec.clone();
        bad.params = vec!["ants".into()];
        assert!(sample(&base, &bad, 1).is_err());
    }

    #[test]
    fn objective_orders_success_then_length_then_turns() {
        let o = |found, length, turns| RunOutcome {
            seed: 0,
            found,
            length: Some(length),
            turns: Some(turns),
            convergence: Some(1),
            seconds: 0.0,
        };
        let a = Objective::of(&[o(true, 30.0, 5), o(true, 30.0, 5)]);
        let b = Objective::of(&[o(true, 30.0, 6), o(true, 30.0, 4)]);
        assert_eq!(a.cmp(&b), Ordering::Equal);
        let c = Objective::of(&[o(true, 29.0, 9), o(false, 0.0, 0)]);
        assert_eq!(a.cmp(&c), Ordering::Less, "a success rate of 1 beats 0.5");
        assert_eq!(
            RunScore::of(&o(true, 30.0, 3)).cmp(&RunScore::of(&o(true, 30.0 + 1e-12, 4))),
            Ordering::Less
        );
    }

    #[test]
    fn small_race_spends_its_budget_and_beats_or_ties_the_base() {
        let instances = [paper20()];
        let mut base = small("msaaco");
        base.params.ants = 10;
        base.params.iterations = 12;
        let mut spec = TuneSpec::new(params(), 80, 11);
        spec.candidates = Some(8);
        let race = tune(&instances, &base, &spec, Control::none()).unwrap();
        assert!(race.runs_used <= 80);
        assert!(!race.rounds.is_empty());
        let winner = race.winner();
        assert!(winner.config.validate().is_ok());
        assert_eq!(winner.dropped_after, None);
        let control = Control::none();
        let w = evaluate(&instances, &winner.config, &race.seeds, control).unwrap();
        let b = evaluate(&instances, &base, &race.seeds, control).unwrap();
        assert_ne!(w.cmp(&b), Ordering::Greater, "winner {w:?} vs base {b:?}");
        // The preset round-trips as the workbench would read it.
        let preset = crate::preset::Preset::from_config("tuned", &winner.config, Some(11));
        let again = crate::preset::Preset::parse(&preset.to_ron(), "tuned.ron").unwrap();
        assert_eq!(again.config(), winner.config);
    }
}

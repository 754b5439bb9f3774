//! Automatic configuration by racing, in the spirit of F-race / irace.
//!
//! 1. Sample candidates: the base configuration first, then `n − 1` random ones drawn by a
//!    ChaCha8 stream of the tuning seed from the parameter registry's search domains: a
//!    switch or option uniformly among its values, a number uniformly (or log-uniformly) in
//!    its tuning range, rounded to 3 decimals. A parameter whose registry condition fails
//!    in the draw (Eq. 6–7's weights without `adaptive_heuristic`, …) keeps the base value,
//!    and a draw with a forbidden combination (`w_hmin > w_hmax`) is drawn again.
//! 2. Round r (r = 1, 2, …) runs every surviving candidate once on every map with colony
//!    seed `seed + r − 1`: the instances (blocks) are map × seed, and all survivors see the
//!    same ones.
//! 3. From round `first_test` on, the Friedman test of [`super::friedman`] (α = 0.05)
//!    finds the candidates whose rank sum is significantly worse than the best-ranked's;
//!    each is dropped unless its mean objective is better than the best-ranked's (ranks
//!    and means can disagree, and the winner is chosen by means).
//! 4. The race ends when the budget (total colony runs) cannot pay for another full round,
//!    when one candidate is left, or on a stop request.
//!
//! Objective of one run, compared lexicographically: found a path (yes before no), then
//! length, then turns, then convergence iteration; ranks within an instance follow it
//! (equal lengths within 1e-9 count as equal). The winner is the survivor with the best
//! mean objective over all rounds: success rate, then mean length, then mean turns, then
//! mean convergence iteration.

use super::friedman::{Friedman, friedman, ranks_by};
use super::{Arm, Control, ExperimentError, Keep, Problem, RunOutcome, run_batch};
use crate::colony::Config;
use crate::colony::ant::uniform;
use crate::colony::registry::{self, Domain, ParamSpec, Scale, Value};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use std::cmp::Ordering;

/// The parameters `tune` may vary and where it draws them from, checked against the
/// parameter registry: every name must have a search domain there.
pub fn space(names: &[String]) -> Result<Vec<&'static ParamSpec>, ExperimentError> {
    if names.is_empty() {
        return Err(ExperimentError::Spec(
            "--params: name at least one parameter".into(),
        ));
    }
    names
        .iter()
        .map(|n| {
            registry::tunable().find(|p| p.name == n).ok_or_else(|| {
                let names: Vec<&str> = registry::tunable().map(|p| p.name).collect();
                ExperimentError::Spec(format!(
                    "--params {n}: cannot be tuned (expected some of: {})",
                    names.join(", ")
                ))
            })
        })
        .collect()
}

/// The tuning ranges of the numeric parameters, for `tune --help`: `a 0..9, rho 0.05..0.95, …`.
pub fn ranges_text() -> String {
    registry::tunable()
        .filter_map(|p| match p.domain()? {
            Domain::Numeric { lo, hi, scale, .. } => Some(format!(
                "{} {lo}..{hi}{}",
                p.name,
                if scale == Scale::Log { " (log)" } else { "" }
            )),
            Domain::Categorical(_) => None,
        })
        .collect::<Vec<_>>()
        .join(", ")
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

    fn compare(&self, other: &RunScore) -> Ordering {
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
    pub fn compare(&self, other: &Objective) -> Ordering {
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
    pub values: Vec<(&'static str, Value)>,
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
    /// (candidate id, rank sum) of those the test found worse but whose mean objective is
    /// better than the best-ranked candidate's: kept (see [`confirm_by_means`]).
    pub spared: Vec<(usize, f64)>,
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
    let space = space(&spec.params)?;
    let values_of = |c: &Config| -> Vec<(&'static str, Value)> {
        space.iter().map(|p| (p.name, p.get(c))).collect()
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
        let config = draw(base, &space, &mut rng);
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

/// One random configuration: `base` with the parameters of `space` drawn. Switches and
/// options first, so each number's condition is judged on the drawn switches; a number
/// whose condition fails keeps the base value (it would change nothing).
fn draw(base: &Config, space: &[&'static ParamSpec], rng: &mut ChaCha8Rng) -> Config {
    let mut config = base.clone();
    let (categorical, numeric): (Vec<&&ParamSpec>, Vec<&&ParamSpec>) =
        space.iter().partition(|p| !p.is_number());
    for p in categorical.into_iter().chain(numeric) {
        if !p.is_active(&config) {
            continue;
        }
        let value = match p.domain() {
            Some(Domain::Numeric {
                lo,
                hi,
                scale,
                integer,
            }) => {
                let u = uniform(rng);
                let v = match scale {
                    Scale::Linear => lo + u * (hi - lo),
                    Scale::Log => (lo.ln() + u * (hi.ln() - lo.ln())).exp(),
                };
                Value::Float(if integer {
                    v.round()
                } else {
                    (v * 1000.0).round() / 1000.0
                })
            }
            Some(Domain::Categorical(values)) => {
                let i = ((uniform(rng) * values.len() as f64) as usize).min(values.len() - 1);
                values[i]
            }
            None => continue,
        };
        // The pair constraints are checked on the whole draw by the caller; a value the
        // registry refuses alone (never, inside a tuning range) keeps the base's.
        let _ = p.put(&mut config, value);
    }
    config
}

/// Races candidates sampled around `base` on `instances` (see the module doc).
pub fn tune(
    instances: &[Problem],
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
    // Every candidate on every map is checked before the first round.
    let everyone: Vec<usize> = (0..candidates.len()).collect();
    run_batch(
        &race_arms(instances, &candidates, &everyone, &[]),
        Keep::default(),
        control,
    )?;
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
        instances: instances.iter().map(|i| i.name().to_string()).collect(),
    };
    let mut alive = everyone;
    while alive.len() > 1 && race.runs_used + alive.len() * m <= spec.budget {
        if control.stopped() {
            race.interrupted = true;
            break;
        }
        let round = race.rounds.len() + 1;
        let seed = spec.seed.wrapping_add(round as u64 - 1);
        let arms = race_arms(instances, &candidates, &alive, &[seed]);
        let results = run_batch(&arms, Keep::default(), control)?;
        if results.iter().any(|r| r.interrupted) {
            // A round is used whole or not at all, so every survivor has the same blocks.
            race.interrupted = true;
            break;
        }
        race.runs_used += results.len();
        race.seeds.push(seed);
        let finished: Vec<Vec<RunOutcome>> = results
            .chunks(m)
            .map(|chunk| chunk.iter().flat_map(|r| r.outcomes.clone()).collect())
            .collect();
        for (&c, outcomes) in alive.iter().zip(finished) {
            candidates[c].outcomes.extend(outcomes);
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
            spared: Vec::new(),
            runs_used: race.runs_used,
        };
        if round >= spec.first_test {
            let test = friedman(&rank_matrix(&candidates, &alive));
            let (worse, spared) = confirm_by_means(&test, &candidates, &alive);
            for &j in &worse {
                let c = alive[j];
                candidates[c].dropped_after = Some(round);
                log.dropped.push((c, test.rank_sums[j]));
            }
            log.spared = spared
                .iter()
                .map(|&j| (alive[j], test.rank_sums[j]))
                .collect();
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
            Objective::of(&candidates[a].outcomes).compare(&Objective::of(&candidates[b].outcomes))
        })
        .unwrap_or(0);
    race.candidates = candidates;
    Ok(race)
}

/// The batch of a round: every candidate of `alive` on every map, with `seeds`.
fn race_arms<'a>(
    instances: &'a [Problem],
    candidates: &[Candidate],
    alive: &[usize],
    seeds: &[u64],
) -> Vec<Arm<'a>> {
    alive
        .iter()
        .flat_map(|&c| {
            instances.iter().map(move |problem| Arm {
                problem,
                config: candidates[c].config.clone(),
                seeds: seeds.to_vec(),
            })
        })
        .collect()
}

/// Splits the test's "worse" candidates (columns of `alive`) into those dropped and those
/// spared: a candidate is dropped only when its mean objective is also worse than that of
/// the best-ranked candidate. Ranks break length ties by turns and convergence instance
/// by instance, so a candidate can rank worse yet have the shorter mean length; the
/// winner is chosen by mean objective, so such a candidate must stay in the race.
fn confirm_by_means(
    test: &Friedman,
    candidates: &[Candidate],
    alive: &[usize],
) -> (Vec<usize>, Vec<usize>) {
    let Some(best) =
        (0..alive.len()).min_by(|&a, &b| test.rank_sums[a].total_cmp(&test.rank_sums[b]))
    else {
        return (Vec::new(), Vec::new());
    };
    let mean = |j: usize| Objective::of(&candidates[alive[j]].outcomes);
    let best_mean = mean(best);
    test.worse
        .iter()
        .partition(|&&j| mean(j).compare(&best_mean) == Ordering::Greater)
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
            ranks_by(&scores, RunScore::compare)
        })
        .collect()
}

/// Runs `config` on `instances` with the given colony seeds (one run per map and seed),
/// the way the race did: for checking a winner against the base on the same instances.
pub fn evaluate(
    instances: &[Problem],
    config: &Config,
    seeds: &[u64],
    control: Control<'_>,
) -> Result<Objective, ExperimentError> {
    let arms: Vec<Arm<'_>> = instances
        .iter()
        .map(|problem| Arm {
            problem,
            config: config.clone(),
            seeds: seeds.to_vec(),
        })
        .collect();
    let outcomes: Vec<RunOutcome> = run_batch(&arms, Keep::default(), control)?
        .into_iter()
        .flat_map(|r| r.outcomes)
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
                let Some(Domain::Numeric { lo, hi, .. }) = registry::find(p).unwrap().domain()
                else {
                    panic!("{p} is numeric");
                };
                if c.id > 0 {
                    assert!((lo..=hi).contains(&v.as_f64().unwrap()), "{p} = {v}");
                }
            }
        }
        let mut bad = spec.clone();
        bad.params = vec!["ants".into()];
        assert!(sample(&base, &bad, 1).is_err());
    }

    #[test]
    fn categorical_and_conditional_draws_follow_the_registry() {
        let base = small("aco"); // adaptive_heuristic off
        let names = ["a", "adaptive_heuristic", "deposit", "w_hmin", "w_hmax"];
        let mut spec = TuneSpec::new(names.iter().map(|s| s.to_string()).collect(), 400, 3);
        spec.candidates = Some(40);
        let all = sample(&base, &spec, 1).unwrap();
        let mut deposits = std::collections::HashSet::new();
        for c in &all {
            assert!(
                c.config.params.w_hmin <= c.config.params.w_hmax,
                "never forbidden"
            );
            if !c.config.strategies.adaptive_heuristic {
                assert_eq!(c.config.params.a, base.params.a, "inactive: kept #{}", c.id);
                assert_eq!(c.config.params.w_hmax, base.params.w_hmax);
            }
            deposits.insert(c.config.strategies.deposit);
        }
        assert_eq!(deposits.len(), 3, "every deposit rule is drawn");
        assert!(
            all.iter()
                .any(|c| c.config.strategies.adaptive_heuristic
                    && c.config.params.a != base.params.a),
            "active weights are drawn"
        );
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
            curve: None,
        };
        let a = Objective::of(&[o(true, 30.0, 5), o(true, 30.0, 5)]);
        let b = Objective::of(&[o(true, 30.0, 6), o(true, 30.0, 4)]);
        assert_eq!(a.compare(&b), Ordering::Equal);
        let c = Objective::of(&[o(true, 29.0, 9), o(false, 0.0, 0)]);
        assert_eq!(
            a.compare(&c),
            Ordering::Less,
            "a success rate of 1 beats 0.5"
        );
        assert_eq!(
            RunScore::of(&o(true, 30.0, 3)).compare(&RunScore::of(&o(true, 30.0 + 1e-12, 4))),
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
        assert_ne!(
            w.compare(&b),
            Ordering::Greater,
            "winner {w:?} vs base {b:?}"
        );
        // The preset round-trips as the workbench would read it.
        let preset = crate::preset::Preset::from_config("tuned", &winner.config, Some(11));
        let again = crate::preset::Preset::parse(&preset.to_ron(), "tuned.ron").unwrap();
        assert_eq!(again.config(), winner.config);
    }
}

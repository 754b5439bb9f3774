//! Automatic configuration by iterated racing, in the manner of irace (López-Ibáñez et
//! al., "The irace package: Iterated racing for automatic algorithm configuration",
//! Operations Research Perspectives 3, 2016). The search space is the parameter
//! registry's: every tunable number, switch and option unless `--params` narrows it
//! ([`space`]). With d the number of parameters:
//!
//! 1. **Plan.** irace's estimate of the number of races is `N_iter = ⌊2 + log₂ d⌋`, and
//!    each race ends once `N_min = ⌊2 + log₂ d⌋` candidates are left. One tenth of the
//!    budget (total colony runs) is kept for the post-selection race. A round runs every
//!    map once with colony seed `seed + r` (r = 0, 1, …); the first test comes once a
//!    candidate has `first_test` instances (irace: 5), i.e. after ⌈5 / maps⌉ rounds.
//! 2. **Race j** (j = 1, 2, …) gets `B_j = B_left / max(1, N_iter − j + 1)` runs and
//!    `N_j = ⌊B_j / (maps · (first-test rounds + min(5, j)))⌋` candidates (or
//!    `--candidates`). Race 1: the base preset, the `--initial` presets, then uniform
//!    draws. Race j > 1: the elites of race j − 1 and `N_j − elites` new candidates, each
//!    drawn around an elite chosen with probability ∝ its rank (best: highest): numbers
//!    from a normal around the elite's value (on the registry's linear or log scale,
//!    truncated to the tuning range) whose spread, half the range at first, is multiplied
//!    by `(1 / N_new)^(1/d)` every race; switches and options from the elite's
//!    probabilities, which move towards its own value by `(j − 1)/N_iter` every race.
//! 3. **Conditions and forbidden values.** A parameter whose registry condition fails
//!    (Eq. 6–7's weights without `adaptive_heuristic`, …) is not drawn and holds the
//!    base's value, so two candidates that differ only in parameters that change nothing
//!    are the same candidate, and a draw equal to an existing candidate is drawn again; a
//!    draw with a forbidden combination (`w_hmin > w_hmax`) is drawn again.
//! 4. **The race** ([`race`]): the Friedman test with Conover's post-hoc comparisons
//!    drops candidates worse than the best; it is elitist — the elites bring their
//!    results, run only rounds they lack, and are not dropped while the race is on rounds
//!    they had run. The race ends at `N_min` survivors or when its budget cannot pay for
//!    the next round; its best `N_min` survivors are the next elites.
//! 5. The races go on while the budget pays for more candidates than the elites, new ones
//!    can be drawn, and they can reach their first test; then a
//!    **post-selection** race among the elites spends what is left. Its best survivor by
//!    mean objective is the winner.
//!
//! Objective of a run, compared lexicographically: found a path, then length, turns,
//! convergence iteration ([`race::RunScore`]); a candidate's: success rate, then mean
//! length, mean turns, mean convergence ([`race::Objective`]). With `max_slowdown`, a run
//! that makes more than that many times the base's ant moves on its map counts as not
//! found (moves are counted: reproducible); with `max_seconds`, one slower than that — a
//! wall-clock judgement, so only then do results depend on the machine ([`Scorer`]).
//!
//! Determinism: candidates are drawn from a ChaCha8 stream of the tuning seed and every
//! batch's results come back in job order, so the same inputs give the same race, log
//! and winner on any number of threads; the race file ([`file`]) lets `--resume` replay
//! an interrupted tune to the same end.

pub mod check;
pub mod file;
pub mod log;
pub mod race;
pub mod space;

pub use race::{
    Bench, Candidate, Goal, MAX_FRONT, Objective, Origin, RaceRecord, Rules, RunScore, Scorer,
    TuneError,
};
pub use space::Space;

use super::{Arm, Control, ExperimentError, Keep, Optimum, Problem, RunOutcome, run_batch};
use crate::colony::Config;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

/// The tuner's random stream ("tune"), apart from every colony's.
const STREAM: u64 = 0x7475_6e65;

/// Share of the budget kept for the post-selection race.
const POST_SELECTION: f64 = 0.1;

/// How to tune.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneSpec {
    /// Parameters to vary; empty: every tunable one.
    pub params: Vec<String>,
    /// Total colony runs allowed.
    pub budget: usize,
    /// Candidates per race (elites included); `None`: irace's number from the budget.
    pub candidates: Option<usize>,
    /// Instances a candidate runs before it can be dropped (irace's `firstTest`).
    pub first_test: usize,
    pub seed: u64,
    /// Initial candidates after the base: (label, configuration) — only their values of
    /// the space's parameters are taken.
    pub initial: Vec<(String, Config)>,
    /// Runs slower than this count as not found (wall clock).
    pub max_seconds: Option<f64>,
    /// Runs with more than this many times the base's moves on their map count as not
    /// found (counted: reproducible).
    pub max_slowdown: Option<f64>,
    /// What the races optimise (`--objective`).
    pub goal: Goal,
}

impl TuneSpec {
    pub fn new(params: Vec<String>, budget: usize, seed: u64) -> TuneSpec {
        TuneSpec {
            params,
            budget,
            candidates: None,
            first_test: 5,
            seed,
            initial: Vec::new(),
            max_seconds: None,
            max_slowdown: None,
            goal: Goal::Lexicographic,
        }
    }

    /// How runs are judged (see [`Scorer`]).
    pub fn scorer(&self) -> Scorer {
        Scorer {
            max_seconds: self.max_seconds,
            max_slowdown: self.max_slowdown,
            reference: None,
        }
    }
}

/// The numbers irace derives from the space and the budget.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    pub dimensions: usize,
    /// irace's estimate of the races (`N_iter`); more run when budget is left.
    pub races: usize,
    /// A race ends with this many survivors; they are the next race's elites.
    pub min_survivors: usize,
    /// Rounds before the first test.
    pub first_test_rounds: usize,
    pub budget: usize,
    /// Kept for the post-selection race (it also gets whatever the races leave).
    pub post_budget: usize,
}

impl Plan {
    /// The plan for `d` parameters on `maps` maps; refuses a budget that cannot pay for
    /// one race of two candidates up to their first test.
    pub fn new(spec: &TuneSpec, d: usize, maps: usize) -> Result<Plan, TuneError> {
        if spec.budget == 0 {
            return Err(TuneError::Spec("--budget 0: must be at least 1".into()));
        }
        if spec.first_test == 0 {
            return Err(TuneError::Spec("--first-test 0: must be at least 1".into()));
        }
        if matches!(spec.candidates, Some(n) if n < 2) {
            return Err(TuneError::Spec("--candidates: must be at least 2".into()));
        }
        if let Some(s) = spec.max_seconds
            && !(s.is_finite() && s > 0.0)
        {
            return Err(TuneError::Spec(format!(
                "--max-seconds-per-run {s}: must be a positive number of seconds"
            )));
        }
        if let Some(x) = spec.max_slowdown
            && !(x.is_finite() && x > 0.0)
        {
            return Err(TuneError::Spec(format!(
                "--max-slowdown {x}: must be a positive factor (2: twice the base's moves)"
            )));
        }
        let estimate = (2.0 + (d.max(1) as f64).log2()).floor() as usize;
        let first_test_rounds = spec.first_test.div_ceil(maps.max(1));
        let post = |b: usize| (b as f64 * POST_SELECTION).floor() as usize;
        let need = 2 * maps * first_test_rounds;
        if spec.budget - post(spec.budget) < need {
            let least = (need..).find(|&b| b - post(b) >= need).unwrap_or(need);
            return Err(TuneError::Spec(format!(
                "--budget {}: too small; two candidates on {maps} map(s) need {need} runs \
                 before their first test, and a tenth goes to the post-selection race \
                 (at least {least})",
                spec.budget
            )));
        }
        Ok(Plan {
            dimensions: d,
            races: estimate,
            min_survivors: estimate,
            first_test_rounds,
            budget: spec.budget,
            post_budget: post(spec.budget),
        })
    }
}

/// Why the races stopped before the post-selection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// The budget could not pay for another race.
    Budget,
    /// No new candidate could be drawn: every draw was one already raced.
    Converged,
}

/// A finished tune.
#[derive(Clone, Debug, PartialEq)]
pub struct Tuned {
    pub plan: Plan,
    pub params: Vec<&'static str>,
    pub instances: Vec<String>,
    pub seed: u64,
    /// How runs were judged, with the reference moves it used.
    pub scorer: Scorer,
    pub candidates: Vec<Candidate>,
    pub races: Vec<RaceRecord>,
    pub end: End,
    /// The post-selection race (none with a single elite).
    pub post: Option<RaceRecord>,
    pub elites: Vec<usize>,
    pub winner: usize,
    pub runs_used: usize,
    pub goal: Goal,
    /// The non-dominated elites, best first ([`Goal::Pareto`]; the winner alone otherwise).
    pub front: Vec<usize>,
    /// Each map's A* length: the gaps' reference.
    pub optima: Vec<Option<f64>>,
}

impl Tuned {
    pub fn winner(&self) -> &Candidate {
        &self.candidates[self.winner]
    }

    /// The colony seeds of the rounds the winner ran (round r: `seed + r`).
    pub fn winner_seeds(&self) -> Vec<u64> {
        super::seeds(self.seed, self.winner().rounds()).collect()
    }
}

/// How the tune's tables name a problem: its map, and the problem's index for a MovingAI
/// scenario (several problems share one map).
pub fn instance_name(p: &Problem) -> String {
    match &p.source.scenario {
        Some(s) => format!("{} #{}", p.name(), s.index),
        None => p.name().to_string(),
    }
}

/// What a race file records as the inputs of a tune: a resumed tune must have the same.
pub fn inputs(instances: &[Problem], space: &Space, spec: &TuneSpec) -> Value {
    let maps: Vec<Value> = instances
        .iter()
        .map(|p| {
            json!({
                "name": p.name(),
                "hash": p.source.hash,
                "start": [p.start.row, p.start.col],
                "target": [p.target.row, p.target.col],
            })
        })
        .collect();
    let mut v = json!({
        "maps": maps,
        "base": super::output::config_json(space.base()),
        "params": space.names(),
        "budget": spec.budget,
        "seed": spec.seed,
        "candidates": spec.candidates,
        "first_test": spec.first_test,
        "initial": spec.initial.iter().map(|(_, c)| super::output::config_json(c)).collect::<Vec<_>>(),
        "max_seconds_per_run": spec.max_seconds,
        "max_slowdown": spec.max_slowdown,
    });
    // Only when not the default, so that race files written before `--objective` resume.
    if spec.goal != Goal::Lexicographic {
        v["objective"] = json!(spec.goal.text());
    }
    v
}

/// Tunes on `bench`'s instances (see the module doc). `bench` may hold a race file (see
/// [`Bench::record`]); it is marked finished at the end.
pub fn tune(bench: &mut Bench<'_>, space: &Space, spec: &TuneSpec) -> Result<Tuned, TuneError> {
    let m = bench.instances.len();
    if m == 0 {
        return Err(TuneError::Spec("--maps: give at least one map".into()));
    }
    let d = space.params().len();
    let plan = Plan::new(spec, d, m)?;
    bench.scorer = spec.scorer();
    bench.goal = spec.goal;
    bench.reference_rounds = plan.first_test_rounds;
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    rng.set_stream(STREAM);
    let uniform = space.uniform_probabilities();
    let mut first = vec![bench.add(
        space.canonical(space.base().clone()),
        Origin::Base,
        1,
        uniform.clone(),
    )?];
    for (label, preset) in &spec.initial {
        let config = space.adopt(preset);
        config
            .validate()
            .map_err(|e| TuneError::Spec(format!("--initial {label}: {e}")))?;
        if !bench.contains(&config) {
            first.push(bench.add(config, Origin::Preset(label.clone()), 1, uniform.clone())?);
        }
    }
    // Every configuration on every map is checked before it first runs.
    check(bench, &first)?;
    let race_budget = plan.budget - plan.post_budget;
    let mut spread = space.initial_spread();
    let mut elites: Vec<usize> = Vec::new();
    let mut races: Vec<RaceRecord> = Vec::new();
    let mut end = End::Budget;
    for j in 1.. {
        let left = race_budget.saturating_sub(bench.runs_used);
        let share = left / (plan.races + 1).saturating_sub(j).max(1);
        let wanted = spec
            .candidates
            .unwrap_or(share / (m * (plan.first_test_rounds + j.min(5))));
        // As irace: no race when the budget pays for no more candidates than the elites;
        // the post-selection race gets the rest.
        if j > 1 && spec.candidates.is_none() && wanted <= elites.len() {
            break;
        }
        let (fixed, new) = if j == 1 {
            (first.len(), wanted.max(2).saturating_sub(first.len()))
        } else {
            (0, wanted.saturating_sub(elites.len()).max(1))
        };
        if (fixed + new) * m * plan.first_test_rounds > left {
            break;
        }
        if j > 1 {
            for &e in &elites {
                let mut probs = std::mem::take(&mut bench.candidates[e].probs);
                space.reinforce(&mut probs, &bench.candidates[e].config, j, plan.races);
                bench.candidates[e].probs = probs;
            }
            let factor = (1.0 / new as f64).powf(1.0 / d as f64);
            spread.iter_mut().for_each(|s| *s *= factor);
        }
        let drawn = draw(bench, space, &elites, new, j, &spread, &mut rng)?;
        if j > 1 && drawn.is_empty() {
            end = End::Converged;
            break;
        }
        check(bench, &drawn)?;
        let entrants: Vec<usize> = if j == 1 {
            first.iter().chain(&drawn).copied().collect()
        } else {
            elites.iter().chain(&drawn).copied().collect()
        };
        // Enough for every newcomer (race 1: everyone) to reach the first test.
        let newcomers = if j == 1 { entrants.len() } else { drawn.len() };
        let minimum = newcomers * m * plan.first_test_rounds;
        let rules = Rules {
            budget: share.max(minimum).min(left),
            first_test: plan.first_test_rounds,
            min_survivors: plan.min_survivors,
            max_rounds: None,
            elitist: true,
        };
        let record = bench.race(entrants, rules)?;
        elites = record
            .survivors
            .iter()
            .take(plan.min_survivors)
            .copied()
            .collect();
        if let Some(f) = bench.file_mut() {
            f.race_end(&file::RaceEnd {
                race: j,
                post_selection: false,
                entrants: record.entrants.clone(),
                survivors: record.survivors.clone(),
                elites: elites.clone(),
            })?;
        }
        let spent = record.runs;
        races.push(record);
        if spent == 0 {
            break;
        }
    }
    // A Pareto tune's post-selection drops only candidates the best one dominates, so the
    // front survives it; it spends the budget left like any other.
    let post = if elites.len() > 1 {
        let rules = Rules {
            budget: plan.budget.saturating_sub(bench.runs_used),
            first_test: plan.first_test_rounds,
            min_survivors: 1,
            max_rounds: None,
            elitist: true,
        };
        Some(bench.race(elites.clone(), rules)?)
    } else {
        None
    };
    let last = post.as_ref().map_or(&elites, |p| &p.survivors);
    let winner = last.first().copied().unwrap_or(0);
    let front = if spec.goal == Goal::Pareto {
        front_of(bench, last)
    } else {
        vec![winner]
    };
    if let Some(f) = bench.file_mut() {
        if let Some(p) = &post {
            f.race_end(&file::RaceEnd {
                race: races.len() + 1,
                post_selection: true,
                entrants: p.entrants.clone(),
                survivors: p.survivors.clone(),
                elites: vec![winner],
            })?;
        }
        f.finish()?;
    }
    Ok(Tuned {
        plan,
        params: space.names(),
        instances: bench.instances.iter().map(instance_name).collect(),
        seed: spec.seed,
        scorer: bench.scorer.clone(),
        candidates: bench.candidates.clone(),
        races,
        end,
        post,
        elites,
        winner,
        runs_used: bench.runs_used,
        goal: spec.goal,
        front,
        optima: bench.optima.clone(),
    })
}

/// The non-dominated among `survivors` (best first) over the rounds they all hold, at the
/// best success rate among them (SPEC 7 compares at equal success rate), at most
/// [`MAX_FRONT`].
fn front_of(bench: &Bench<'_>, survivors: &[usize]) -> Vec<usize> {
    let (order, rounds) = bench.rank(survivors);
    let points: Vec<_> = order.iter().map(|&c| bench.objectives(c, rounds)).collect();
    let best = points.iter().map(|p| p.success_rate).fold(0.0, f64::max);
    let top: Vec<usize> = (0..order.len())
        .filter(|&i| (points[i].success_rate - best).abs() <= 1e-12)
        .collect();
    let at_best: Vec<_> = top.iter().map(|&i| points[i]).collect();
    crate::experiment::objectives::front(&at_best)
        .into_iter()
        .map(|k| order[top[k]])
        .take(MAX_FRONT)
        .collect()
}

/// Draws `count` new candidates for race `race`: uniformly for the first, else around
/// the elites (best first), each parent chosen with probability ∝ (E − rank + 1). A draw
/// that is forbidden or equal to a candidate already raced is drawn again (100 tries).
fn draw(
    bench: &mut Bench<'_>,
    space: &Space,
    elites: &[usize],
    count: usize,
    race: usize,
    spread: &[f64],
    rng: &mut ChaCha8Rng,
) -> Result<Vec<usize>, TuneError> {
    let mut out = Vec::new();
    let weights: Vec<f64> = (0..elites.len())
        .map(|r| (elites.len() - r) as f64)
        .collect();
    let total: f64 = weights.iter().sum();
    for _ in 0..count {
        let mut fresh = None;
        for _ in 0..100 {
            let (config, origin, probs) = if elites.is_empty() {
                (
                    space.uniform(rng),
                    Origin::Uniform,
                    space.uniform_probabilities(),
                )
            } else {
                let u = crate::colony::uniform(rng) * total;
                let mut acc = 0.0;
                let mut parent = elites[elites.len() - 1];
                for (e, w) in elites.iter().zip(&weights) {
                    acc += w;
                    if u < acc {
                        parent = *e;
                        break;
                    }
                }
                let p = &bench.candidates[parent];
                let config = space.around(&p.config, &p.probs, spread, rng);
                (config, Origin::Child { parent }, p.probs.clone())
            };
            if config.validate().is_ok() && !bench.contains(&config) {
                fresh = Some((config, origin, probs));
                break;
            }
        }
        let Some((config, origin, probs)) = fresh else {
            break;
        };
        out.push(bench.add(config, origin, race, probs)?);
    }
    Ok(out)
}

/// Checks every candidate of `ids` on every map before any of them runs.
fn check(bench: &Bench<'_>, ids: &[usize]) -> Result<(), TuneError> {
    for &c in ids {
        for p in bench.instances {
            crate::colony::Colony::new(
                p.grid(),
                p.start,
                p.target,
                bench.candidates[c].config.clone(),
                0,
            )
            .map_err(|source| ExperimentError::Colony {
                instance: p.name().to_string(),
                source,
            })?;
        }
    }
    Ok(())
}

/// One configuration's runs on one map, summarised against A*.
#[derive(Clone, Debug, PartialEq)]
pub struct MapResult {
    pub map: String,
    pub optimum: Option<f64>,
    pub runs: usize,
    pub found: usize,
    /// Mean gap of the found paths above A*, in percent.
    pub mean_gap: Option<f64>,
    pub mean_length: Option<f64>,
    /// Mean turns of the found paths.
    pub mean_turns: Option<f64>,
    /// Wall clock, as measured.
    pub seconds_per_run: f64,
    /// Ant moves per run (counted).
    pub moves_per_run: f64,
}

impl MapResult {
    pub fn of(problem: &Problem, config: &Config, outcomes: &[RunOutcome]) -> MapResult {
        let optimum = Optimum::of(problem, config.params.diagonal).length;
        let found: Vec<f64> = outcomes
            .iter()
            .filter_map(|o| o.length.filter(|_| o.found))
            .collect();
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let gaps: Vec<f64> = found
            .iter()
            .filter_map(|&l| super::stats::gap_percent(l, optimum))
            .collect();
        let turns: Vec<f64> = outcomes
            .iter()
            .filter(|o| o.found)
            .filter_map(|o| o.turns.map(|t| t as f64))
            .collect();
        let runs = outcomes.len();
        let per_run = |total: f64| if runs == 0 { 0.0 } else { total / runs as f64 };
        MapResult {
            map: instance_name(problem),
            optimum,
            runs,
            found: found.len(),
            mean_gap: mean(&gaps),
            mean_length: mean(&found),
            mean_turns: mean(&turns),
            seconds_per_run: per_run(outcomes.iter().map(|o| o.seconds).sum()),
            moves_per_run: per_run(outcomes.iter().map(|o| o.moves as f64).sum()),
        }
    }

    pub fn success_rate(&self) -> f64 {
        if self.runs == 0 {
            0.0
        } else {
            self.found as f64 / self.runs as f64
        }
    }

    /// All maps pooled: success over every run, mean gap over every found path.
    pub fn pooled(rows: &[MapResult]) -> MapResult {
        let runs: usize = rows.iter().map(|r| r.runs).sum();
        let per_run = |total: f64| if runs == 0 { 0.0 } else { total / runs as f64 };
        let with_gap: Vec<&MapResult> = rows.iter().filter(|r| r.mean_gap.is_some()).collect();
        let gap_found: usize = with_gap.iter().map(|r| r.found).sum();
        MapResult {
            map: "all".into(),
            optimum: None,
            runs,
            found: rows.iter().map(|r| r.found).sum(),
            mean_gap: (gap_found > 0).then(|| {
                with_gap
                    .iter()
                    .map(|r| r.mean_gap.unwrap_or(0.0) * r.found as f64)
                    .sum::<f64>()
                    / gap_found as f64
            }),
            mean_length: None,
            mean_turns: None,
            seconds_per_run: per_run(rows.iter().map(|r| r.seconds_per_run * r.runs as f64).sum()),
            moves_per_run: per_run(rows.iter().map(|r| r.moves_per_run * r.runs as f64).sum()),
        }
    }
}

/// Runs each of `configs` on each of `problems` with `seeds` (one batch):
/// `result[config][map]`, in seed order. For checking a winner and the base on maps the
/// race never saw (`--holdout`) or on the race's maps with seeds it did not use.
pub fn run_each(
    problems: &[Problem],
    configs: &[&Config],
    seeds: &[u64],
    control: Control<'_>,
) -> Result<Vec<Vec<Vec<RunOutcome>>>, TuneError> {
    let arms: Vec<Arm<'_>> = configs
        .iter()
        .flat_map(|c| {
            problems.iter().map(|problem| Arm {
                problem,
                config: (*c).clone(),
                seeds: seeds.to_vec(),
            })
        })
        .collect();
    let runs = run_batch(&arms, Keep::default(), control)?;
    if runs.iter().any(|r| r.interrupted) {
        return Err(TuneError::Stopped { runs_used: 0 });
    }
    let per_map: Vec<Vec<RunOutcome>> = runs.into_iter().map(|r| r.outcomes).collect();
    Ok(per_map
        .chunks(problems.len().max(1))
        .map(<[Vec<RunOutcome>]>::to_vec)
        .collect())
}

/// [`MapResult::of`] for every map: `outcomes[map]`.
pub fn summarise(
    problems: &[Problem],
    config: &Config,
    outcomes: &[Vec<RunOutcome>],
) -> Vec<MapResult> {
    problems
        .iter()
        .zip(outcomes)
        .map(|(p, o)| MapResult::of(p, config, o))
        .collect()
}

/// A candidate's race results per map (`results[round][map]` turned around).
pub fn by_map(c: &Candidate, maps: usize) -> Vec<Vec<RunOutcome>> {
    (0..maps)
        .map(|m| c.results.iter().map(|row| row[m].clone()).collect())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    fn tiny() -> Config {
        let mut c = small("msaaco");
        c.params.ants = 6;
        c.params.iterations = 6;
        c
    }

    /// A 12×12 map whose wall has one gap at the far end: guided ants must go around.
    fn gap() -> Problem {
        let mut g = crate::grid::Grid::new(12, 12);
        for c in 0..11 {
            g.set_blocked(crate::grid::Pos::new(6, c), true);
        }
        let map = crate::grid::Map::new(
            g,
            Some(crate::grid::Pos::new(0, 0)),
            Some(crate::grid::Pos::new(11, 0)),
        );
        Problem::unsaved(map, "gap").unwrap()
    }

    fn run(spec: &TuneSpec, instances: &[Problem]) -> Tuned {
        let base = tiny();
        let space = Space::new(&spec.params, &base).unwrap();
        let mut bench = Bench::new(instances, spec.seed, Control::none());
        tune(&mut bench, &space, spec).unwrap()
    }

    #[test]
    fn plan_follows_irace_and_refuses_budgets_that_cannot_race() {
        let spec = TuneSpec::new(Vec::new(), 1000, 1);
        let p = Plan::new(&spec, 23, 8).unwrap();
        assert_eq!((p.races, p.min_survivors), (6, 6), "⌊2 + log2 23⌋");
        assert_eq!(p.first_test_rounds, 1, "5 instances = one round of 8 maps");
        assert_eq!(p.post_budget, 100);
        assert_eq!(Plan::new(&spec, 23, 2).unwrap().first_test_rounds, 3);
        let e = |b: usize| {
            Plan::new(&TuneSpec::new(Vec::new(), b, 1), 4, 2)
                .unwrap_err()
                .to_string()
        };
        assert_eq!(e(0), "--budget 0: must be at least 1");
        assert!(e(12).starts_with("--budget 12: too small"), "{}", e(12));
        assert!(e(12).contains("at least 13"), "{}", e(12));
        assert!(Plan::new(&TuneSpec::new(Vec::new(), 13, 1), 4, 2).is_ok());
    }

    #[test]
    fn a_tune_spends_at_most_its_budget_and_races_several_times() {
        let instances = [paper20(), gap()];
        let spec = TuneSpec::new(Vec::new(), 400, 3);
        let t = run(&spec, &instances);
        assert!(t.runs_used <= 400, "{}", t.runs_used);
        let post = t.post.as_ref().expect("a post-selection race");
        assert!(
            t.runs_used > 300 || post.survivors.len() == 1,
            "the budget is spent unless the post-selection race has a winner: {} runs",
            t.runs_used
        );
        assert!(t.races.len() >= 2, "{} races", t.races.len());
        for (j, race) in t.races.iter().enumerate().skip(1) {
            let previous = &t.races[j - 1];
            for e in previous.survivors.iter().take(t.plan.min_survivors) {
                assert!(
                    race.entrants.contains(e),
                    "elite #{e} enters race {}",
                    j + 1
                );
            }
        }
        // Never two candidates alike once inactive values are ignored, never forbidden.
        let space = Space::new(&[], &tiny()).unwrap();
        for (i, c) in t.candidates.iter().enumerate() {
            assert_eq!(space.canonical(c.config.clone()), c.config);
            assert!(c.config.validate().is_ok());
            assert!(
                t.candidates[..i].iter().all(|d| d.config != c.config),
                "#{i} twice"
            );
        }
        assert!(
            t.candidates
                .iter()
                .any(|c| matches!(c.origin, Origin::Child { .. }))
        );
        let w = t.winner();
        assert!(t.elites.contains(&w.id));
    }

    #[test]
    fn same_inputs_same_tune_on_one_and_two_threads() {
        let instances = [paper20()];
        let spec = TuneSpec::new(Vec::new(), 150, 8);
        let on = |n: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| run(&spec, &instances))
        };
        let strip = |t: Tuned| {
            let mut t = t;
            for c in &mut t.candidates {
                for o in c.results.iter_mut().flatten() {
                    o.seconds = 0.0;
                }
            }
            t
        };
        assert_eq!(strip(on(1)), strip(on(2)));
    }

    #[test]
    fn a_slowdown_limit_judges_every_run_by_the_base_moves_on_its_map() {
        let instances = [paper20(), gap()];
        let mut spec = TuneSpec::new(Vec::new(), 200, 4);
        spec.max_slowdown = Some(1.2);
        let t = run(&spec, &instances);
        let reference = t.scorer.reference.clone().expect("set once the base ran");
        let base = &t.candidates[0];
        for (map, r) in reference.iter().enumerate() {
            let rounds = t.plan.first_test_rounds;
            let mean = (0..rounds)
                .map(|k| base.results[k][map].moves as f64)
                .sum::<f64>()
                / rounds as f64;
            assert_eq!(*r, mean, "map {map}");
        }
        let mut over = 0;
        for c in &t.candidates {
            for row in &c.results {
                for (map, o) in row.iter().enumerate() {
                    let judged = t.scorer.judge(o, map);
                    let too_many = o.moves as f64 > 1.2 * reference[map];
                    over += usize::from(too_many);
                    assert_eq!(judged.found, o.found && !too_many);
                }
            }
        }
        assert!(over > 0, "the limit bites on some runs");
    }

    #[test]
    fn initial_presets_enter_the_first_race_with_only_their_space_values() {
        let instances = [paper20()];
        let mut spec = TuneSpec::new(vec!["dead_end".into(), "rho".into()], 120, 2);
        let mut preset = tiny();
        preset.strategies.dead_end = crate::colony::DeadEnd::Backtrack;
        preset.params.ants = 40; // not in the space: not taken
        spec.initial = vec![("mine.ron".into(), preset)];
        let t = run(&spec, &instances);
        let c = &t.candidates[1];
        assert_eq!(c.origin, Origin::Preset("mine.ron".into()));
        assert_eq!(
            c.config.strategies.dead_end,
            crate::colony::DeadEnd::Backtrack
        );
        assert_eq!(c.config.params.ants, 6);
        assert!(t.races[0].entrants.contains(&1));
    }

    #[test]
    fn a_small_space_converges_instead_of_racing_the_same_candidates_again() {
        let instances = [paper20()];
        // Two switches: four candidates in all.
        let spec = TuneSpec::new(
            vec!["pheromone_bounds".into(), "nonuniform_pheromone".into()],
            2000,
            1,
        );
        let t = run(&spec, &instances);
        assert!(t.candidates.len() <= 4, "{}", t.candidates.len());
        assert_eq!(t.end, End::Converged);
    }
}

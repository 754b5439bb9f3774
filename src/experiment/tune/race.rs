//! One race (F-race, Birattari et al. 2002, as irace runs it): candidates run instance
//! after instance, and from the first test on, the Friedman test with Conover's post-hoc
//! comparisons of [`crate::experiment::friedman`] drops those significantly worse than the
//! best. Used by the tuner's races, its post-selection race and the ablation.
//!
//! Instances are blocks (round, map): round r runs every map once with colony seed
//! `seed + r`, so every candidate sees the same blocks in the same order. A candidate's
//! results are kept per round (rounds 0, 1, … without holes), so a candidate that comes
//! back — an elite in the next race — brings them along and runs only rounds it lacks.
//!
//! [`Bench`] owns the candidates and every run: it counts the budget, takes runs a race
//! file already holds instead of running them, records new ones, and stops on request.

use super::file::{Journal, RaceFile, RaceFileError};
use crate::colony::Config;
use crate::experiment::friedman::{Friedman, friedman, ranks_by};
use crate::experiment::{Arm, Control, ExperimentError, Keep, Problem, RunOutcome, run_batch};
use serde::Serialize;
use std::cmp::Ordering;
use thiserror::Error;

/// Why a tune or an ablation did not finish.
#[derive(Debug, Error, PartialEq)]
pub enum TuneError {
    /// Bad input: a flag, a map, a preset, a race file.
    #[error("{0}")]
    Spec(String),
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
    #[error("{0}")]
    Io(String),
    /// A stop request (Ctrl-C) or the test hook ended the tune after `runs_used` runs;
    /// the race file holds every run that finished.
    #[error("stopped after {runs_used} runs")]
    Stopped { runs_used: usize },
}

impl From<RaceFileError> for TuneError {
    fn from(e: RaceFileError) -> Self {
        match e {
            RaceFileError::Bad(m) => TuneError::Spec(m),
            RaceFileError::Io(m) => TuneError::Io(m),
        }
    }
}

/// The objective of one run, compared lexicographically: found a path (yes before no),
/// then length, then turns, then convergence iteration. Equal lengths within 1e-9 tie.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RunScore {
    pub found: bool,
    pub length: f64,
    pub turns: usize,
    pub convergence: usize,
}

impl RunScore {
    pub fn of(o: &RunOutcome) -> RunScore {
        RunScore {
            found: o.found,
            length: o.length.unwrap_or(f64::INFINITY),
            turns: o.turns.unwrap_or(usize::MAX),
            convergence: o.convergence.unwrap_or(usize::MAX),
        }
    }

    pub fn compare(&self, other: &RunScore) -> Ordering {
        other
            .found
            .cmp(&self.found)
            .then_with(|| cmp_len(self.length, other.length))
            .then_with(|| self.turns.cmp(&other.turns))
            .then_with(|| self.convergence.cmp(&other.convergence))
    }
}

pub(crate) fn cmp_len(a: f64, b: f64) -> Ordering {
    if (a - b).abs() <= 1e-9 * a.abs().max(1.0) {
        Ordering::Equal
    } else {
        a.total_cmp(&b)
    }
}

/// A candidate's mean objective over some runs.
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
        Objective::over(outcomes.iter())
    }

    pub fn over<'a>(outcomes: impl Iterator<Item = &'a RunOutcome>) -> Objective {
        let (mut runs, mut found) = (0usize, 0usize);
        let (mut length, mut turns, mut convergence) = (0.0, 0.0, 0.0);
        for o in outcomes {
            runs += 1;
            if o.found {
                found += 1;
                length += o.length.unwrap_or(0.0);
                turns += o.turns.unwrap_or(0) as f64;
                convergence += o.convergence.unwrap_or(0) as f64;
            }
        }
        let mean = |sum: f64| {
            if found == 0 {
                f64::INFINITY
            } else {
                sum / found as f64
            }
        };
        Objective {
            runs,
            success_rate: if runs == 0 {
                0.0
            } else {
                found as f64 / runs as f64
            },
            length: mean(length),
            turns: mean(turns),
            convergence: mean(convergence),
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

/// What a tune optimises (`--objective`). Every goal puts success first — a run that
/// found a path before one that did not, a higher success rate before a lower one — and
/// then:
/// - `Lexicographic`: mean length, then turns, then convergence ([`Objective::compare`]);
/// - `Weighted`: `WG·gap + WT·turns + WC·moves` of each run, each term over the base
///   preset's mean on the run's map (its first rounds, [`Bench::norms`]), so that the
///   weights mean the same on a 20×20 map and a 512×512 one; a base mean of 0 (a base on
///   the optimum, or one that never turns) is replaced by 1 (one percentage point, one
///   turn, one move);
/// - `Pareto`: non-domination in SPEC 7's three objectives (gap, turns, moves): a block
///   ranks the runs by their depth in non-dominated sorting, a candidate is dropped only
///   when the best one dominates it, and the tune ends with the front ([`MAX_FRONT`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Goal {
    Lexicographic,
    Weighted { gap: f64, turns: f64, cost: f64 },
    Pareto,
}

/// The most non-dominated elites a Pareto tune keeps (and writes as presets).
pub const MAX_FRONT: usize = 8;

impl Goal {
    /// `lexicographic`, `weighted:WG,WT,WC` (non-negative, not all 0) or `pareto`.
    pub fn parse(s: &str) -> Result<Goal, String> {
        let s = s.trim();
        match s {
            "lexicographic" => return Ok(Goal::Lexicographic),
            "pareto" => return Ok(Goal::Pareto),
            _ => {}
        }
        let Some(weights) = s.strip_prefix("weighted:") else {
            return Err(format!(
                "{s:?}: expected lexicographic, weighted:WG,WT,WC or pareto"
            ));
        };
        let w: Vec<f64> = weights
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| format!("{s:?}: the weights must be three numbers, WG,WT,WC"))?;
        match w[..] {
            [gap, turns, cost]
                if w.iter().all(|x| x.is_finite() && *x >= 0.0) && w.iter().any(|x| *x > 0.0) =>
            {
                Ok(Goal::Weighted { gap, turns, cost })
            }
            [_, _, _] => Err(format!(
                "{s:?}: the weights must be finite, at least 0, and not all 0"
            )),
            _ => Err(format!(
                "{s:?}: the weights must be three numbers, WG,WT,WC"
            )),
        }
    }

    /// The text `parse` reads back.
    pub fn text(&self) -> String {
        match self {
            Goal::Lexicographic => "lexicographic".into(),
            Goal::Weighted { gap, turns, cost } => format!("weighted:{gap},{turns},{cost}"),
            Goal::Pareto => "pareto".into(),
        }
    }
}

/// A run's point in SPEC 7's three objectives: gap above the A* length in percent, turns,
/// moves (`None` when it found no path, or there is no optimum).
pub fn run_point(o: &RunOutcome, optimum: Option<f64>) -> Option<[f64; 3]> {
    let gap = crate::experiment::stats::gap_percent(o.length.filter(|_| o.found)?, optimum)?;
    Some([gap, o.turns? as f64, o.moves as f64])
}

/// A candidate's point in the three objectives over `runs` (map, outcome): success rate,
/// mean gap and turns over the found paths, mean moves over every run.
pub fn candidate_objectives<'a>(
    runs: impl IntoIterator<Item = (usize, &'a RunOutcome)>,
    optima: &[Option<f64>],
) -> crate::experiment::objectives::Objectives {
    let (mut n, mut found, mut measured, mut moves) = (0usize, 0usize, 0usize, 0.0);
    let (mut gap, mut turns) = (0.0, 0.0);
    for (map, o) in runs {
        n += 1;
        found += usize::from(o.found);
        moves += o.moves as f64;
        if let Some([g, t, _]) = run_point(o, optima[map]) {
            measured += 1;
            gap += g;
            turns += t;
        }
    }
    let mean = |sum: f64, k: usize| (k > 0).then(|| sum / k as f64);
    crate::experiment::objectives::Objectives {
        success_rate: if n == 0 { 0.0 } else { found as f64 / n as f64 },
        gap: mean(gap, measured),
        turns: mean(turns, measured),
        cost: mean(moves, n).unwrap_or(0.0),
    }
}

/// `candidate`'s point in the three objectives on rounds `0..rounds`, each run judged by
/// `scorer` (a run over a cost limit counts as not found).
pub fn judged_objectives(
    candidate: &Candidate,
    rounds: usize,
    scorer: &Scorer,
    optima: &[Option<f64>],
) -> crate::experiment::objectives::Objectives {
    let judged: Vec<(usize, RunOutcome)> = candidate.results[..rounds]
        .iter()
        .flat_map(|row| row.iter().enumerate())
        .map(|(map, o)| (map, scorer.judge(o, map)))
        .collect();
    candidate_objectives(judged.iter().map(|(m, o)| (*m, o)), optima)
}

/// How a run's outcome is judged: as it is, or with a limit on its cost — a run over the
/// limit counts as one that found no path (irace's timeout), so a setting that is better
/// but several times slower does not win by default.
///
/// - `max_slowdown`: at most this many times the base's ant moves on the same map (its
///   mean over the rounds before the first test, [`Scorer::reference`]). Moves are
///   counted, so this limit keeps every result reproducible.
/// - `max_seconds`: at most this wall-clock time; the results then depend on the machine
///   and its load.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scorer {
    pub max_seconds: Option<f64>,
    pub max_slowdown: Option<f64>,
    /// The base's mean moves per run on each map, once the bench has them.
    pub reference: Option<Vec<f64>>,
}

impl Scorer {
    /// The outcome of a run on map `map` as the race judges it.
    pub fn judge(&self, o: &RunOutcome, map: usize) -> RunOutcome {
        if self.too_slow(o, map) {
            RunOutcome {
                found: false,
                length: None,
                turns: None,
                convergence: None,
                ..o.clone()
            }
        } else {
            o.clone()
        }
    }

    /// True when the run on map `map` is over a limit.
    pub fn too_slow(&self, o: &RunOutcome, map: usize) -> bool {
        let seconds = self.max_seconds.is_some_and(|limit| o.seconds > limit);
        let moves = match (self.max_slowdown, &self.reference) {
            (Some(x), Some(reference)) => o.moves as f64 > x * reference[map],
            _ => false,
        };
        seconds || moves
    }
}

/// Where a candidate came from (for the log).
#[derive(Clone, Debug, PartialEq)]
pub enum Origin {
    Base,
    /// Read from a preset file (`--initial`, ablation ends).
    Preset(String),
    /// Drawn uniformly from the space (the first race).
    Uniform,
    /// Drawn around an elite.
    Child {
        parent: usize,
    },
    /// An ablation step: the current configuration with some values of the target.
    Step,
}

/// A configuration in the race, with every run it had.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub id: usize,
    pub config: Config,
    pub origin: Origin,
    /// The race it entered first (1-based; 0 for the ablation).
    pub born: usize,
    /// Sampling state: probabilities of each switch and option (see [`super::space`]).
    pub probs: super::space::Probabilities,
    /// `results[r][m]`: round r on map m.
    pub results: Vec<Vec<RunOutcome>>,
}

impl Candidate {
    pub fn rounds(&self) -> usize {
        self.results.len()
    }
}

/// The rules of one race.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rules {
    /// Runs the race may spend (runs already held cost nothing).
    pub budget: usize,
    /// Rounds every candidate must have before the first test.
    pub first_test: usize,
    /// The race ends once this few are left (after the first test).
    pub min_survivors: usize,
    /// The race ends after this many rounds.
    pub max_rounds: Option<usize>,
    /// Elitist racing: a candidate that enters with results is not dropped while the
    /// race is still on rounds it had run (irace's elitist rule).
    pub elitist: bool,
}

/// What one round of a race did, for the log.
#[derive(Clone, Debug, PartialEq)]
pub struct RoundRecord {
    /// 0-based; colony seed `seed + round`.
    pub round: usize,
    pub alive: usize,
    /// Candidates that had to run it (the others held it already).
    pub ran: usize,
    /// Total runs of the tune after this round.
    pub runs_used: usize,
    pub test: Option<Friedman>,
    pub dropped: Vec<(usize, f64)>,
    /// Worse by ranks but better by mean objective: kept (see [`confirm_by_means`]).
    pub spared: Vec<(usize, f64)>,
    /// Worse, but elites still on rounds they had run: kept.
    pub protected: Vec<usize>,
}

impl RoundRecord {
    /// irace's marker of the round's test: `x` no test; `-` a test that dropped some;
    /// `!` one that found some worse but kept them (elites on rounds they had run, or not
    /// worse by the goal's means); `=` one that found none worse; `.` every alive candidate
    /// an elite replaying rounds it held, nothing dropped. (irace's `c`, dropped by capping
    /// alone, never occurs: a run over a cost limit counts as failed, it drops no one.)
    pub fn marker(&self) -> char {
        match &self.test {
            _ if !self.dropped.is_empty() => '-',
            Some(_) if !self.protected.is_empty() || !self.spared.is_empty() => '!',
            _ if self.ran == 0 => '.',
            Some(_) => '=',
            None => 'x',
        }
    }
}

/// One race: who entered, what each round did, who survived (best first).
#[derive(Clone, Debug, PartialEq)]
pub struct RaceRecord {
    pub budget: usize,
    pub entrants: Vec<usize>,
    pub rounds: Vec<RoundRecord>,
    pub survivors: Vec<usize>,
    /// Rounds every survivor has: their objectives are compared on these.
    pub common_rounds: usize,
    pub runs: usize,
}

/// The instances, the candidates and every run (see the module doc).
pub struct Bench<'a> {
    pub instances: &'a [Problem],
    /// Round r uses colony seed `seed + r`.
    pub seed: u64,
    pub scorer: Scorer,
    pub candidates: Vec<Candidate>,
    /// Runs asked for so far (held ones included: a replay counts as the first run did).
    pub runs_used: usize,
    /// Test hook: stop before the first batch that starts at or after this many runs.
    pub stop_after: Option<usize>,
    /// With a slowdown limit: the base's (candidate #0's) first rounds that set the
    /// scorer's reference moves (and the weighted goal's norms).
    pub reference_rounds: usize,
    /// What the races optimise.
    pub goal: Goal,
    /// Each map's A* length (under its problem's diagonal rule): the gaps' reference.
    pub optima: Vec<Option<f64>>,
    /// The base's mean gap, turns and moves per map over its first rounds, each at least 1:
    /// what the weighted goal divides by ([`Goal::Weighted`]).
    pub norms: Option<Vec<[f64; 3]>>,
    control: Control<'a>,
    file: Option<RaceFile>,
    journal: Journal,
}

impl<'a> Bench<'a> {
    /// A bench that judges runs as they are (see [`Bench::scorer`]).
    pub fn new(instances: &'a [Problem], seed: u64, control: Control<'a>) -> Self {
        Bench {
            instances,
            seed,
            scorer: Scorer::default(),
            candidates: Vec::new(),
            runs_used: 0,
            stop_after: None,
            reference_rounds: 1,
            goal: Goal::Lexicographic,
            optima: instances
                .iter()
                .map(|p| crate::experiment::Optimum::of(p, p.diagonal).length)
                .collect(),
            norms: None,
            control,
            file: None,
            journal: Journal::default(),
        }
    }

    /// Records every candidate and run in `file`, and takes runs from `journal` (what a
    /// resumed file held) instead of running them.
    pub fn record(&mut self, file: RaceFile, journal: Journal) {
        self.file = Some(file);
        self.journal = journal;
    }

    pub fn file_mut(&mut self) -> Option<&mut RaceFile> {
        self.file.as_mut()
    }

    pub fn seed_of(&self, round: usize) -> u64 {
        self.seed.wrapping_add(round as u64)
    }

    /// True when a candidate with this configuration exists.
    pub fn contains(&self, config: &Config) -> bool {
        self.candidates.iter().any(|c| &c.config == config)
    }

    /// Adds a candidate; returns its id.
    pub fn add(
        &mut self,
        config: Config,
        origin: Origin,
        born: usize,
        probs: super::space::Probabilities,
    ) -> Result<usize, TuneError> {
        let id = self.candidates.len();
        if let Some(held) = self.journal.candidates.get(&id) {
            if held != &config {
                let file = self.file.as_ref().map(|f| f.path().display().to_string());
                return Err(TuneError::Spec(format!(
                    "{}: candidate #{id} is not the one this tune draws ({}): its record was \
                     changed (and its hash made again), or the file was written by another \
                     antlab version",
                    file.unwrap_or_default(),
                    super::file::config_difference(held, &config)
                )));
            }
        } else if let Some(f) = &mut self.file {
            f.candidate(id, &config)?;
        }
        self.candidates.push(Candidate {
            id,
            config,
            origin,
            born,
            probs,
            results: Vec::new(),
        });
        Ok(id)
    }

    /// Gives each of `who` (which hold rounds 0..round) round `round` on every map.
    pub fn run_round(&mut self, who: &[usize], round: usize) -> Result<(), TuneError> {
        if who.is_empty() {
            return Ok(());
        }
        if self.control.stopped() || self.stop_after.is_some_and(|n| self.runs_used >= n) {
            return Err(TuneError::Stopped {
                runs_used: self.runs_used,
            });
        }
        let m = self.instances.len();
        let seed = self.seed_of(round);
        let mut missing: Vec<(usize, usize)> = Vec::new();
        for &c in who {
            debug_assert_eq!(self.candidates[c].rounds(), round);
            for map in 0..m {
                if !self.journal.runs.contains_key(&(c, round, map)) {
                    missing.push((c, map));
                }
            }
        }
        let arms: Vec<Arm<'_>> = missing
            .iter()
            .map(|&(c, map)| Arm {
                problem: &self.instances[map],
                config: self.candidates[c].config.clone(),
                seeds: vec![seed],
            })
            .collect();
        let ran = if arms.is_empty() {
            Vec::new()
        } else {
            run_batch(&arms, Keep::default(), self.control)?
        };
        let mut fresh = Vec::new();
        let mut interrupted = false;
        for (&(c, map), runs) in missing.iter().zip(&ran) {
            interrupted |= runs.interrupted;
            if let Some(o) = runs.outcomes.first() {
                fresh.push((c, round, map, o));
            }
        }
        if let Some(f) = &mut self.file {
            f.runs(&fresh)?;
        }
        for (c, r, map, o) in fresh {
            self.journal.runs.insert((c, r, map), o.clone());
        }
        if interrupted {
            return Err(TuneError::Stopped {
                runs_used: self.runs_used,
            });
        }
        for &c in who {
            let row: Vec<RunOutcome> = (0..m)
                .map(|map| self.journal.runs[&(c, round, map)].clone())
                .collect();
            self.candidates[c].results.push(row);
        }
        self.runs_used += who.len() * m;
        self.set_reference();
        Ok(())
    }

    /// With a slowdown limit, the reference moves once the base holds its first rounds;
    /// the weighted goal's norms at the same time.
    fn set_reference(&mut self) {
        let rounds = self.reference_rounds.max(1);
        let Some(base) = self.candidates.first().filter(|c| c.rounds() >= rounds) else {
            return;
        };
        if self.norms.is_none() {
            let norms = (0..self.instances.len())
                .map(|map| {
                    let runs = base.results[..rounds].iter().map(|row| (map, &row[map]));
                    let o = candidate_objectives(runs, &self.optima);
                    [o.gap.unwrap_or(1.0), o.turns.unwrap_or(1.0), o.cost].map(|v| v.max(1.0))
                })
                .collect();
            self.norms = Some(norms);
        }
        if self.scorer.max_slowdown.is_none() || self.scorer.reference.is_some() {
            return;
        }
        let reference = (0..self.instances.len())
            .map(|map| {
                base.results[..rounds]
                    .iter()
                    .map(|row| row[map].moves as f64)
                    .sum::<f64>()
                    / rounds as f64
            })
            .collect();
        self.scorer.reference = Some(reference);
    }

    /// Runs `c` until it holds `rounds` rounds.
    pub fn complete(&mut self, c: usize, rounds: usize) -> Result<(), TuneError> {
        while self.candidates[c].rounds() < rounds {
            let r = self.candidates[c].rounds();
            self.run_round(&[c], r)?;
        }
        Ok(())
    }

    /// Candidate `c`'s outcomes on rounds `0..rounds`, as the scorer judges them.
    pub fn outcomes(&self, c: usize, rounds: usize) -> Vec<RunOutcome> {
        self.candidates[c].results[..rounds]
            .iter()
            .flat_map(|row| row.iter().enumerate())
            .map(|(map, o)| self.scorer.judge(o, map))
            .collect()
    }

    /// Candidate `c`'s mean objective on rounds `0..rounds`.
    pub fn objective(&self, c: usize, rounds: usize) -> Objective {
        Objective::of(&self.outcomes(c, rounds))
    }

    /// `ids` best first under the goal over the rounds they all hold (then by id), and
    /// those rounds.
    pub fn rank(&self, ids: &[usize]) -> (Vec<usize>, usize) {
        let common = ids
            .iter()
            .map(|&c| self.candidates[c].rounds())
            .min()
            .unwrap_or(0);
        (self.standing(ids, common), common)
    }

    /// Candidate `c`'s point in the three objectives on rounds `0..rounds`, judged.
    pub fn objectives(&self, c: usize, rounds: usize) -> crate::experiment::objectives::Objectives {
        judged_objectives(&self.candidates[c], rounds, &self.scorer, &self.optima)
    }

    /// A run's weighted score on `map` ([`Goal::Weighted`]); equal weights for the Pareto
    /// goal's tie-breaks. `None` when it found no path.
    fn weighted(&self, o: &RunOutcome, map: usize) -> Option<f64> {
        let w = match self.goal {
            Goal::Weighted { gap, turns, cost } => [gap, turns, cost],
            _ => [1.0; 3],
        };
        let norm = self.norms.as_ref().map_or([1.0; 3], |n| n[map]);
        let p = run_point(o, self.optima[map])?;
        Some((0..3).map(|i| w[i] * p[i] / norm[i]).sum())
    }

    /// Candidate `c`'s mean weighted score over its judged runs that found a path, on
    /// rounds `0..rounds` (∞ when none did).
    pub fn weighted_mean(&self, c: usize, rounds: usize) -> f64 {
        let scores: Vec<f64> = self.candidates[c].results[..rounds]
            .iter()
            .flat_map(|row| row.iter().enumerate())
            .filter_map(|(map, o)| self.weighted(&self.scorer.judge(o, map), map))
            .collect();
        if scores.is_empty() {
            f64::INFINITY
        } else {
            scores.iter().sum::<f64>() / scores.len() as f64
        }
    }

    /// `ids` best first on rounds `0..rounds` under the goal: lexicographic by
    /// [`Objective::compare`]; weighted by success rate, then mean weighted score; Pareto
    /// by success rate, then depth in non-dominated sorting (among those of the same
    /// success rate), then the equal-weight score. Ties by id.
    pub fn standing(&self, ids: &[usize], rounds: usize) -> Vec<usize> {
        let objective: Vec<Objective> = ids.iter().map(|&c| self.objective(c, rounds)).collect();
        let points: Vec<crate::experiment::objectives::Objectives> =
            ids.iter().map(|&c| self.objectives(c, rounds)).collect();
        let scores: Vec<f64> = ids.iter().map(|&c| self.weighted_mean(c, rounds)).collect();
        let depth = crate::experiment::objectives::depths(&points, |a, b| a.dominates(b));
        let mut order: Vec<usize> = (0..ids.len()).collect();
        order.sort_by(|&a, &b| {
            let by_goal = match self.goal {
                Goal::Lexicographic => objective[a].compare(&objective[b]),
                Goal::Weighted { .. } => points[b]
                    .success_rate
                    .total_cmp(&points[a].success_rate)
                    .then_with(|| cmp_len(scores[a], scores[b])),
                Goal::Pareto => points[b]
                    .success_rate
                    .total_cmp(&points[a].success_rate)
                    .then(depth[a].cmp(&depth[b]))
                    .then_with(|| cmp_len(scores[a], scores[b])),
            };
            by_goal.then(ids[a].cmp(&ids[b]))
        });
        order.into_iter().map(|i| ids[i]).collect()
    }

    /// True when candidate `h` beats `j` on rounds `0..rounds` by the goal's means: a
    /// higher success rate, or at the same rate a better mean (lexicographic, weighted)
    /// or dominance (Pareto).
    fn beats(&self, h: usize, j: usize, rounds: usize) -> bool {
        match self.goal {
            Goal::Lexicographic => {
                self.objective(j, rounds)
                    .compare(&self.objective(h, rounds))
                    == Ordering::Greater
            }
            Goal::Weighted { .. } | Goal::Pareto => {
                let (a, b) = (self.objectives(h, rounds), self.objectives(j, rounds));
                if cmp_len(a.success_rate, b.success_rate) != Ordering::Equal {
                    return a.success_rate > b.success_rate;
                }
                match self.goal {
                    Goal::Pareto => a.dominates(&b),
                    _ => {
                        cmp_len(self.weighted_mean(h, rounds), self.weighted_mean(j, rounds))
                            == Ordering::Less
                    }
                }
            }
        }
    }

    /// Races `alive` under `rules` (see the module doc).
    pub fn race(&mut self, alive: Vec<usize>, rules: Rules) -> Result<RaceRecord, TuneError> {
        let start = self.runs_used;
        let held: Vec<usize> = alive.iter().map(|&c| self.candidates[c].rounds()).collect();
        let entrants = alive.clone();
        let mut alive = alive;
        let mut rounds = Vec::new();
        let m = self.instances.len();
        let mut r = 0;
        loop {
            if alive.len() <= 1 || rules.max_rounds.is_some_and(|max| r >= max) {
                break;
            }
            if r >= rules.first_test && alive.len() <= rules.min_survivors {
                break;
            }
            let need: Vec<usize> = alive
                .iter()
                .copied()
                .filter(|&c| self.candidates[c].rounds() == r)
                .collect();
            if self.runs_used - start + need.len() * m > rules.budget {
                break;
            }
            self.run_round(&need, r)?;
            r += 1;
            let mut record = RoundRecord {
                round: r - 1,
                alive: alive.len(),
                ran: need.len(),
                runs_used: self.runs_used,
                test: None,
                dropped: Vec::new(),
                spared: Vec::new(),
                protected: Vec::new(),
            };
            if r >= rules.first_test {
                let test = friedman(&self.rank_matrix(&alive, r));
                let (worse, spared) = self.confirm_by_means(&test, &alive, r);
                let mut dropped = Vec::new();
                for j in worse {
                    let c = alive[j];
                    let entrant = entrants.iter().position(|&e| e == c);
                    if rules.elitist && entrant.is_some_and(|i| held[i] > r) {
                        record.protected.push(c);
                    } else {
                        dropped.push(c);
                        record.dropped.push((c, test.rank_sums[j]));
                    }
                }
                record.spared = spared
                    .iter()
                    .map(|&j| (alive[j], test.rank_sums[j]))
                    .collect();
                record.test = Some(test);
                alive.retain(|c| !dropped.contains(c));
            }
            rounds.push(record);
        }
        let (survivors, common_rounds) = self.rank(&alive);
        Ok(RaceRecord {
            budget: rules.budget,
            entrants,
            rounds,
            survivors,
            common_rounds,
            runs: self.runs_used - start,
        })
    }

    /// Ranks of the `alive` candidates on every block of rounds `0..rounds`.
    fn rank_matrix(&self, alive: &[usize], rounds: usize) -> Vec<Vec<f64>> {
        let m = self.instances.len();
        (0..rounds)
            .flat_map(|r| (0..m).map(move |map| (r, map)))
            .map(|(r, map)| {
                let runs: Vec<RunOutcome> = alive
                    .iter()
                    .map(|&c| self.scorer.judge(&self.candidates[c].results[r][map], map))
                    .collect();
                self.block_ranks(&runs, map)
            })
            .collect()
    }

    /// The ranks of one block's runs (on `map`) under the goal: a failed run after every
    /// success, then by length, turns, convergence (lexicographic), by weighted score, or by
    /// depth in non-dominated sorting of the runs' (gap, turns, moves) (Pareto).
    fn block_ranks(&self, runs: &[RunOutcome], map: usize) -> Vec<f64> {
        match self.goal {
            Goal::Lexicographic => {
                let scores: Vec<RunScore> = runs.iter().map(RunScore::of).collect();
                ranks_by(&scores, RunScore::compare)
            }
            Goal::Weighted { .. } => {
                let keys: Vec<f64> = runs
                    .iter()
                    .map(|o| self.weighted(o, map).unwrap_or(f64::INFINITY))
                    .collect();
                ranks_by(&keys, |a, b| cmp_len(*a, *b))
            }
            Goal::Pareto => {
                let points: Vec<Option<[f64; 3]>> = runs
                    .iter()
                    .map(|o| run_point(o, self.optima[map]))
                    .collect();
                let found: Vec<[f64; 3]> = points.iter().flatten().copied().collect();
                let depth = crate::experiment::objectives::depths(&found, point_dominates);
                let mut next = depth.iter();
                let worst = depth.iter().max().map_or(0, |d| d + 1);
                let keys: Vec<usize> = points
                    .iter()
                    .map(|p| match p {
                        Some(_) => *next.next().unwrap_or(&worst),
                        None => worst,
                    })
                    .collect();
                ranks_by(&keys, |a, b| a.cmp(b))
            }
        }
    }

    /// Splits the test's "worse" candidates (columns of `alive`) into those dropped and
    /// those spared: a candidate is dropped only when the best-ranked candidate also beats
    /// it by the goal's means ([`Bench::beats`]). Ranks break length ties by turns and
    /// convergence block by block, so a candidate can rank worse yet have the shorter mean
    /// length; the winner is chosen by means, so such a candidate stays.
    fn confirm_by_means(
        &self,
        test: &Friedman,
        alive: &[usize],
        rounds: usize,
    ) -> (Vec<usize>, Vec<usize>) {
        let Some(best) =
            (0..alive.len()).min_by(|&a, &b| test.rank_sums[a].total_cmp(&test.rank_sums[b]))
        else {
            return (Vec::new(), Vec::new());
        };
        test.worse
            .iter()
            .partition(|&&j| self.beats(alive[best], alive[j], rounds))
    }
}

/// Pareto dominance of two runs' (gap, turns, moves): no worse on each, better on one.
fn point_dominates(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    fn o(found: bool, length: f64, turns: usize) -> RunOutcome {
        RunOutcome {
            seed: 0,
            found,
            length: Some(length),
            turns: Some(turns),
            convergence: Some(1),
            seconds: 0.5,
            moves: 100,
            curve: None,
        }
    }

    /// A found run of `length`, `turns` and `moves` on paper20.
    fn run_of(length: f64, turns: usize, moves: u64) -> RunOutcome {
        RunOutcome {
            moves,
            ..o(true, length, turns)
        }
    }

    #[test]
    fn goals_parse_and_read_back() {
        assert_eq!(Goal::parse("pareto"), Ok(Goal::Pareto));
        let w = Goal::parse("weighted:1, 0.5,2").unwrap();
        assert_eq!(
            w,
            Goal::Weighted {
                gap: 1.0,
                turns: 0.5,
                cost: 2.0
            }
        );
        assert_eq!(Goal::parse(&w.text()), Ok(w));
        for bad in [
            "weighted:1,2",
            "weighted:0,0,0",
            "weighted:1,x,1",
            "weighted:-1,1,1",
            "fast",
        ] {
            assert!(Goal::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn a_block_ranks_by_the_goal() {
        let instances = [paper20()];
        let mut bench = Bench::new(&instances, 1, Control::none());
        let optimum = bench.optima[0].unwrap();
        // Short but costly, long but cheap, and a failure.
        let runs = [
            run_of(optimum, 10, 9000),
            run_of(optimum * 1.1, 12, 1000),
            o(false, 0.0, 0),
        ];
        bench.norms = Some(vec![[1.0, 1.0, 1.0]]);
        bench.goal = Goal::Weighted {
            gap: 1.0,
            turns: 0.0,
            cost: 0.0,
        };
        assert_eq!(bench.block_ranks(&runs, 0), [1.0, 2.0, 3.0]);
        bench.goal = Goal::Weighted {
            gap: 0.0,
            turns: 0.0,
            cost: 1.0,
        };
        assert_eq!(bench.block_ranks(&runs, 0), [2.0, 1.0, 3.0]);
        // The norms make the terms comparable: 10 % of gap against 8000 moves.
        bench.goal = Goal::Weighted {
            gap: 1.0,
            turns: 0.0,
            cost: 1.0,
        };
        bench.norms = Some(vec![[1.0, 1.0, 1000.0]]);
        assert_eq!(
            bench.block_ranks(&runs, 0),
            [1.0, 2.0, 3.0],
            "10 + 1 < 0 + 9"
        );
        // Pareto: neither of the first two dominates the other; a dominated run ranks after.
        bench.goal = Goal::Pareto;
        let with_worse = [
            runs[0].clone(),
            runs[1].clone(),
            run_of(optimum * 1.2, 13, 9500),
            o(false, 0.0, 0),
        ];
        assert_eq!(bench.block_ranks(&with_worse, 0), [1.5, 1.5, 3.0, 4.0]);
        assert_eq!(bench.block_ranks(&runs, 0), [1.5, 1.5, 3.0]);
    }

    #[test]
    fn objective_orders_success_then_length_then_turns() {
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
    fn a_run_over_a_limit_counts_as_not_found() {
        let s = Scorer {
            max_seconds: Some(0.25),
            ..Scorer::default()
        };
        let slow = o(true, 30.0, 2);
        assert!(s.too_slow(&slow, 0));
        assert!(!s.judge(&slow, 0).found);
        assert!(Scorer::default().judge(&slow, 0).found);
        let fast = RunOutcome {
            seconds: 0.1,
            ..slow.clone()
        };
        assert_eq!(s.judge(&fast, 0), fast);
        let moves = Scorer {
            max_slowdown: Some(2.0),
            reference: Some(vec![50.0, 10.0]),
            ..Scorer::default()
        };
        assert!(!moves.too_slow(&slow, 0), "100 moves ≤ 2 × 50");
        assert!(moves.too_slow(&slow, 1), "100 moves > 2 × 10");
        let unset = Scorer {
            max_slowdown: Some(2.0),
            ..Scorer::default()
        };
        assert!(!unset.too_slow(&slow, 1), "no reference yet: no limit");
    }

    /// paper20 and three candidates: two good colonies that run alike (they differ only in
    /// z, which aco3 never reads) and a hopeless one (1 ant, 1 iteration, no guidance: it
    /// never reaches T on these seeds).
    fn three(bench: &mut Bench<'_>) -> usize {
        for z in [400.0, 500.0] {
            let mut good = small("aco3");
            good.params.z = z;
            bench.add(good, Origin::Uniform, 1, Vec::new()).unwrap();
        }
        let mut hopeless = small("aco");
        hopeless.params.ants = 1;
        hopeless.params.iterations = 1;
        bench.add(hopeless, Origin::Uniform, 1, Vec::new()).unwrap()
    }

    const RULES: Rules = Rules {
        budget: 100,
        first_test: 5,
        min_survivors: 1,
        max_rounds: Some(10),
        elitist: true,
    };

    #[test]
    fn a_race_drops_the_hopeless_at_the_first_test() {
        let instances = [paper20()];
        let mut bench = Bench::new(&instances, 1, Control::none());
        let h = three(&mut bench);
        let race = bench.race(vec![0, 1, h], RULES).unwrap();
        assert_eq!(race.rounds[4].dropped.len(), 1, "{race:?}");
        assert_eq!(race.rounds[4].dropped[0].0, h);
        assert!(race.rounds[..4].iter().all(|r| r.test.is_none()));
        assert!(!race.survivors.contains(&h));
        assert_eq!(bench.runs_used, race.runs);
        assert_eq!(race.runs, race.rounds.iter().map(|r| r.ran).sum::<usize>());
        assert_eq!(race.rounds[5].ran, 2, "a dropped candidate runs no more");
        let markers: String = race.rounds.iter().map(RoundRecord::marker).collect();
        assert!(markers.starts_with("xxxx-"), "{markers}");
        let w = race.rounds[4].test.as_ref().unwrap().kendall_w.unwrap();
        assert!(w > 0.0 && w <= 1.0, "{w}");
    }

    #[test]
    fn an_elite_is_kept_while_the_race_is_on_its_rounds_and_runs_none_again() {
        let instances = [paper20()];
        let mut bench = Bench::new(&instances, 1, Control::none());
        let h = three(&mut bench);
        bench.complete(h, 8).unwrap();
        let before = bench.runs_used;
        assert_eq!(before, 8);
        let race = bench.race(vec![0, 1, h], RULES).unwrap();
        for r in &race.rounds[4..7] {
            assert!(r.protected.contains(&h), "round {}: {r:?}", r.round);
            assert!(matches!(r.marker(), '!' | '-'), "round {}: {r:?}", r.round);
            assert!(r.dropped.iter().all(|d| d.0 != h));
        }
        assert_eq!(
            race.rounds[7]
                .dropped
                .iter()
                .map(|d| d.0)
                .collect::<Vec<_>>(),
            [h]
        );
        assert!(
            race.rounds[..8].iter().all(|r| r.ran == 2),
            "the elite ran none of its rounds"
        );
        // Without elitism the same race drops it at the first test.
        let mut plain = Bench::new(&instances, 1, Control::none());
        let h = three(&mut plain);
        plain.complete(h, 8).unwrap();
        let race = plain
            .race(
                vec![0, 1, h],
                Rules {
                    elitist: false,
                    ..RULES
                },
            )
            .unwrap();
        assert_eq!(
            race.rounds[4]
                .dropped
                .iter()
                .map(|d| d.0)
                .collect::<Vec<_>>(),
            [h]
        );
    }

    #[test]
    fn a_race_never_spends_more_than_its_budget() {
        let instances = [paper20()];
        let mut bench = Bench::new(&instances, 4, Control::none());
        for beta in [5.0, 6.0, 7.0, 8.0] {
            let mut c = small("msaaco");
            c.params.beta = beta;
            bench.add(c, Origin::Uniform, 1, Vec::new()).unwrap();
        }
        let race = bench
            .race(
                vec![0, 1, 2, 3],
                Rules {
                    budget: 10,
                    first_test: 2,
                    min_survivors: 1,
                    max_rounds: None,
                    elitist: false,
                },
            )
            .unwrap();
        assert!(race.runs <= 10 && race.runs >= 8, "{}", race.runs);
        assert_eq!(race.common_rounds, race.runs / 4);
    }
}

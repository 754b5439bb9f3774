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
    /// scorer's reference moves.
    pub reference_rounds: usize,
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

    /// With a slowdown limit, the reference moves once the base holds its first rounds.
    fn set_reference(&mut self) {
        let rounds = self.reference_rounds.max(1);
        if self.scorer.max_slowdown.is_none() || self.scorer.reference.is_some() {
            return;
        }
        let Some(base) = self.candidates.first().filter(|c| c.rounds() >= rounds) else {
            return;
        };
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

    /// `ids` best first by mean objective over the rounds they all hold (then by id).
    pub fn rank(&self, ids: &[usize]) -> (Vec<usize>, usize) {
        let common = ids
            .iter()
            .map(|&c| self.candidates[c].rounds())
            .min()
            .unwrap_or(0);
        let mut sorted = ids.to_vec();
        let objective: Vec<Objective> = sorted.iter().map(|&c| self.objective(c, common)).collect();
        let mut order: Vec<usize> = (0..sorted.len()).collect();
        order.sort_by(|&a, &b| {
            objective[a]
                .compare(&objective[b])
                .then(sorted[a].cmp(&sorted[b]))
        });
        sorted = order.into_iter().map(|i| sorted[i]).collect();
        (sorted, common)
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
                let scores: Vec<RunScore> = alive
                    .iter()
                    .map(|&c| {
                        RunScore::of(&self.scorer.judge(&self.candidates[c].results[r][map], map))
                    })
                    .collect();
                ranks_by(&scores, RunScore::compare)
            })
            .collect()
    }

    /// Splits the test's "worse" candidates (columns of `alive`) into those dropped and
    /// those spared: a candidate is dropped only when its mean objective is also worse
    /// than that of the best-ranked candidate. Ranks break length ties by turns and
    /// convergence block by block, so a candidate can rank worse yet have the shorter mean
    /// length; the winner is chosen by mean objective, so such a candidate stays.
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
        let best_mean = self.objective(alive[best], rounds);
        test.worse.iter().partition(|&&j| {
            self.objective(alive[j], rounds).compare(&best_mean) == Ordering::Greater
        })
    }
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

//! What a race file says (`antlab race`, and the importance `tune` prints at its end),
//! finished or interrupted: which parameters matter for reaching the top tenth of the
//! candidates ([`crate::experiment::importance`]), which candidates each race brought and
//! kept, and how the final elites did on every map. Read through the race file's own
//! reader ([`file::load`]); nothing runs.
//!
//! Candidates run different numbers of rounds (the race drops the bad ones early), so a
//! candidate is scored over the runs it had, each made comparable across maps: its
//! length in percent above the shortest path any candidate found on that map (the "best
//! known"). Its score is lexicographic as the tuner's objective: success rate (runs judged
//! as the race judged them, `--max-slowdown` and `--max-seconds-per-run` included), then
//! that mean excess, mean turns, mean convergence iteration.

pub mod figures;

use super::RunOutcome;
use super::importance::{Importance, TOP_QUANTILE, ped_anova, top_set};
use super::stats::gap_percent;
use super::tune::Scorer;
use super::tune::file::{self, RaceEnd, RaceFileError, RaceLog};
use super::tune::race::cmp_len;
use crate::colony::Config;
use crate::colony::registry::{self, ParamSpec};
use serde_json::Value;
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::path::Path;

/// A candidate's score over the runs it had (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Score {
    pub runs: usize,
    pub success_rate: f64,
    /// Mean percent above the best known length of the found paths (∞ when none).
    pub excess: f64,
    pub turns: f64,
    pub convergence: f64,
}

impl Score {
    /// Better first: success rate, then excess, turns, convergence.
    pub fn compare(&self, other: &Score) -> Ordering {
        other
            .success_rate
            .total_cmp(&self.success_rate)
            .then_with(|| cmp_len(self.excess, other.excess))
            .then_with(|| cmp_len(self.turns, other.turns))
            .then_with(|| cmp_len(self.convergence, other.convergence))
    }
}

/// One candidate of the race file.
#[derive(Clone, Debug, PartialEq)]
pub struct Raced {
    pub id: usize,
    pub config: Config,
    /// The race it was created for (1-based).
    pub race: usize,
    /// Its runs by (round, map), judged as the race judged them.
    pub runs: BTreeMap<(usize, usize), RunOutcome>,
    pub score: Score,
}

/// Everything `antlab race` reports.
#[derive(Clone, Debug, PartialEq)]
pub struct RaceAnalysis {
    pub file: String,
    pub finished: bool,
    /// The tuned parameters (the race's space).
    pub params: Vec<&'static ParamSpec>,
    pub maps: Vec<String>,
    /// Round r ran with colony seed `seed + r`.
    pub seed: u64,
    /// By id; only candidates with at least one run.
    pub candidates: Vec<Raced>,
    /// The races that ended, in order (the post-selection race last).
    pub races: Vec<RaceEnd>,
    /// Per map: the shortest path any candidate found.
    pub best_known: Vec<Option<f64>>,
    /// Which candidates (by position in `candidates`) are the top tenth.
    pub top: Vec<bool>,
    pub importance: Vec<Importance>,
    pub runs: usize,
}

/// Reads and analyses the race file at `path`.
pub fn load(path: &Path) -> Result<RaceAnalysis, RaceFileError> {
    let log = file::load(path)?;
    analyse(&log, &path.display().to_string()).map_err(RaceFileError::Bad)
}

fn field<'a>(inputs: &'a Value, key: &str, file: &str) -> Result<&'a Value, String> {
    inputs
        .get(key)
        .ok_or_else(|| format!("{file}: the race file's inputs have no {key:?}"))
}

/// Analyses what a race file held (see the module doc).
pub fn analyse(log: &RaceLog, file: &str) -> Result<RaceAnalysis, String> {
    let inputs = &log.inputs;
    let params = field(inputs, "params", file)?
        .as_array()
        .ok_or_else(|| format!("{file}: the inputs' params are not a list"))?
        .iter()
        .map(|v| {
            let name = v.as_str().unwrap_or_default();
            registry::find(name)
                .ok_or_else(|| format!("{file}: parameter {name:?} is unknown to this antlab"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let maps: Vec<String> = field(inputs, "maps", file)?
        .as_array()
        .ok_or_else(|| format!("{file}: the inputs' maps are not a list"))?
        .iter()
        .map(|m| m["name"].as_str().unwrap_or("?").to_string())
        .collect();
    let seed = inputs["seed"].as_u64().unwrap_or(1);
    let first_test = inputs["first_test"].as_u64().unwrap_or(5) as usize;
    let scorer = scorer(log, inputs, maps.len(), first_test);
    let journal = &log.journal;
    let mut by_id: BTreeMap<usize, BTreeMap<(usize, usize), RunOutcome>> = BTreeMap::new();
    for (&(c, round, map), o) in &journal.runs {
        if map < maps.len() {
            by_id
                .entry(c)
                .or_default()
                .insert((round, map), scorer.judge(o, map));
        }
    }
    let mut best_known: Vec<Option<f64>> = vec![None; maps.len()];
    for runs in by_id.values() {
        for (&(_, map), o) in runs {
            if let (true, Some(l)) = (o.found, o.length) {
                let b = &mut best_known[map];
                *b = Some(b.map_or(l, |b: f64| b.min(l)));
            }
        }
    }
    // A candidate's race: the first recorded race it entered, else the one under way.
    let race_of = |id: usize| {
        journal
            .races
            .iter()
            .find(|r| r.entrants.contains(&id))
            .map_or(journal.races.len() + 1, |r| r.race)
    };
    let candidates: Vec<Raced> = by_id
        .into_iter()
        .filter_map(|(id, runs)| {
            let config = journal.candidates.get(&id)?.clone();
            Some(Raced {
                id,
                score: score(&runs, &best_known),
                config,
                race: race_of(id),
                runs,
            })
        })
        .collect();
    let top = top_set(candidates.len(), TOP_QUANTILE, |a, b| {
        candidates[a].score.compare(&candidates[b].score)
    });
    let configs: Vec<&Config> = candidates.iter().map(|c| &c.config).collect();
    let importance = ped_anova(&params, &configs, &top);
    Ok(RaceAnalysis {
        file: file.to_string(),
        finished: log.finished,
        params,
        maps,
        seed,
        runs: candidates.iter().map(|c| c.runs.len()).sum(),
        races: journal.races.clone(),
        candidates,
        best_known,
        top,
        importance,
    })
}

/// How the race judged runs: its limits, and for `--max-slowdown` the reference moves the
/// tuner takes — the base's (candidate 0's) mean over the rounds before the first test.
fn scorer(log: &RaceLog, inputs: &Value, maps: usize, first_test: usize) -> Scorer {
    let max_slowdown = inputs["max_slowdown"].as_f64();
    let rounds = first_test.div_ceil(maps.max(1)).max(1);
    let reference = max_slowdown.and_then(|_| {
        (0..maps)
            .map(|map| {
                let moves: Option<Vec<f64>> = (0..rounds)
                    .map(|r| log.journal.runs.get(&(0, r, map)).map(|o| o.moves as f64))
                    .collect();
                moves.map(|m| m.iter().sum::<f64>() / rounds as f64)
            })
            .collect::<Option<Vec<f64>>>()
    });
    Scorer {
        max_seconds: inputs["max_seconds_per_run"].as_f64(),
        max_slowdown,
        reference,
    }
}

/// A candidate's score over `runs` (see the module doc).
fn score(runs: &BTreeMap<(usize, usize), RunOutcome>, best_known: &[Option<f64>]) -> Score {
    let (mut found, mut excess, mut turns, mut conv) = (0usize, 0.0, 0.0, 0.0);
    for (&(_, map), o) in runs {
        if !o.found {
            continue;
        }
        found += 1;
        excess += o
            .length
            .and_then(|l| gap_percent(l, best_known[map]))
            .unwrap_or(0.0);
        turns += o.turns.unwrap_or(0) as f64;
        conv += o.convergence.unwrap_or(0) as f64;
    }
    let mean = |s: f64| {
        if found == 0 {
            f64::INFINITY
        } else {
            s / found as f64
        }
    };
    Score {
        runs: runs.len(),
        success_rate: if runs.is_empty() {
            0.0
        } else {
            found as f64 / runs.len() as f64
        },
        excess: mean(excess),
        turns: mean(turns),
        convergence: mean(conv),
    }
}

impl RaceAnalysis {
    /// The candidate with id `id`.
    pub fn candidate(&self, id: usize) -> Option<&Raced> {
        self.candidates.iter().find(|c| c.id == id)
    }

    /// The races candidates were created for: the recorded ones and one under way.
    pub fn race_numbers(&self) -> Vec<usize> {
        let mut r: Vec<usize> = self.candidates.iter().map(|c| c.race).collect();
        r.extend(
            self.races
                .iter()
                .filter(|e| !e.post_selection)
                .map(|e| e.race),
        );
        r.sort_unstable();
        r.dedup();
        r
    }

    /// The candidates created for race `race`.
    pub fn newcomers(&self, race: usize) -> Vec<&Raced> {
        self.candidates.iter().filter(|c| c.race == race).collect()
    }

    /// The final elites and the winner, and how they were found: the post-selection
    /// race's entrants and its winner; else the elites of the last race that ended; else
    /// (no race ended) the best five by score.
    pub fn final_elites(&self) -> (Vec<usize>, Option<usize>, &'static str) {
        if let Some(post) = self.races.iter().rev().find(|r| r.post_selection) {
            return (
                post.entrants.clone(),
                post.survivors.first().copied(),
                "the elites of the post-selection race",
            );
        }
        if let Some(last) = self.races.last() {
            return (
                last.elites.clone(),
                last.elites.first().copied(),
                "the elites of the last race that ended",
            );
        }
        let mut ids: Vec<usize> = (0..self.candidates.len()).collect();
        ids.sort_by(|&a, &b| {
            self.candidates[a]
                .score
                .compare(&self.candidates[b].score)
                .then(a.cmp(&b))
        });
        (
            ids.iter().take(5).map(|&i| self.candidates[i].id).collect(),
            None,
            "no race ended: the five best candidates by score",
        )
    }

    /// The ids of the top-tenth candidates.
    pub fn top_ids(&self) -> Vec<usize> {
        self.candidates
            .iter()
            .zip(&self.top)
            .filter(|(_, t)| **t)
            .map(|(c, _)| c.id)
            .collect()
    }

    /// A run's length in percent above the best known on its map (`None`: no path).
    pub fn excess(&self, o: &RunOutcome, map: usize) -> Option<f64> {
        o.length
            .filter(|_| o.found)
            .and_then(|l| gap_percent(l, self.best_known[map]))
    }
}

#[cfg(test)]
mod tests;

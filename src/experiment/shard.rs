//! Campaigns bigger than one machine, without a scheduler of our own: `--shard I/N` runs only
//! the I-th of N disjoint slices of a command's jobs and writes them as a partial JSON
//! ([`Part`]); `antlab merge` reads the N parts back and the command runs again from them
//! instead of from the colony ([`Campaign`]), so it writes exactly what one machine would
//! have written.
//!
//! A job is one (arm, seed) run — an arm being a (map, preset or parameter value) — numbered
//! in the order the command lists them, across all its batches. Shard I/N takes the jobs
//! `j` with `j mod N = I − 1`: neighbouring jobs (the seeds of one arm) go to different
//! shards, so the slices take about equally long even when arms differ in cost.
//!
//! Wall-clock time cannot be the same on two machines: a merged result's times are the
//! ones the shards measured (each run's own seconds, then averaged as usual), not what one
//! machine would have measured. Everything else is identical byte for byte.

use super::plausible::{Optima, impossible};
use super::{Arm, ArmRuns, Control, ExperimentError, Keep, RunOutcome, run_batch, run_selected};
use crate::fsio::Input;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::fmt;
use std::str::FromStr;

/// A shard's partial result, and the most of it read.
pub const PART_FILE: Input = Input::new("a partial result", 1024 * 1024 * 1024);

/// The I-th of N slices (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Whether job `j` belongs to this slice.
    pub fn takes(&self, job: usize) -> bool {
        job % self.count == self.index - 1
    }
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Shard, String> {
        let bad = || format!("{s}: expected I/N with 1 ≤ I ≤ N, such as 2/3");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            i.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One run of a shard: its arm (numbered across the command's batches) and outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JobOutcome {
    pub arm: usize,
    #[serde(flatten)]
    pub outcome: RunOutcome,
}

/// What `--shard I/N` writes: the command it belongs to, and its runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Part {
    /// Marks the file as an antlab partial result (format 1).
    pub antlab_partial: u32,
    /// The antlab version that wrote it; parts of different versions do not merge.
    pub version: String,
    /// The subcommand, and its arguments without `--shard` (what `merge` runs again).
    pub command: String,
    pub args: Vec<String>,
    pub shard: Shard,
    /// Every job of the whole campaign, and the arms.
    pub jobs: usize,
    pub arms: usize,
    /// SHA-256 of every map the jobs ran on, in order of first use: a merge refuses parts
    /// whose maps have changed since.
    pub maps: Vec<String>,
    /// Stopped (Ctrl-C) before all of this shard's jobs ran.
    pub interrupted: bool,
    pub outcomes: Vec<JobOutcome>,
}

/// Why parts do not merge.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum MergeError {
    #[error("no parts given")]
    Empty,
    #[error("{file}: {message}")]
    Mismatch { file: String, message: String },
    #[error("{0}")]
    Parts(String),
}

/// The parts of one campaign, checked to belong together and to cover every slice once.
#[derive(Clone, Debug, PartialEq)]
pub struct Merged {
    pub command: String,
    pub args: Vec<String>,
    /// Some shard was stopped early.
    pub interrupted: bool,
    jobs: usize,
    maps: Vec<String>,
    /// Every run, with the index in `files` of the part that held it.
    runs: HashMap<(usize, u64), (RunOutcome, usize)>,
    files: Vec<String>,
}

/// Checks that `parts` (each with the file it came from) are the N slices of one command —
/// same command and arguments, same version, slices 1..N each once — and pools their runs.
pub fn combine(parts: Vec<(String, Part)>) -> Result<Merged, MergeError> {
    let (first_file, first) = parts.first().ok_or(MergeError::Empty)?.clone();
    let n = first.shard.count;
    // Shard index → the file that holds it (a map: a part may claim any N).
    let mut seen: HashMap<usize, String> = HashMap::new();
    let mut runs = HashMap::new();
    let mut interrupted = false;
    for (index, (file, p)) in parts.iter().enumerate() {
        let mismatch = |what: &str| MergeError::Mismatch {
            file: file.clone(),
            message: format!("{what} differs from {first_file}'s: not a part of the same campaign"),
        };
        // The part's own numbers first: they index everything below.
        let Shard { index: i, count } = p.shard;
        if count == 0 || i == 0 || i > count {
            return Err(MergeError::Mismatch {
                file: file.clone(),
                message: format!(
                    "shard {i}/{count}: expected I/N with 1 ≤ I ≤ N (not a part `--shard` wrote)"
                ),
            });
        }
        if p.command != first.command || p.args != first.args {
            return Err(mismatch("the command"));
        }
        if p.version != first.version {
            return Err(mismatch(&format!("antlab version {}", p.version)));
        }
        if p.maps != first.maps {
            return Err(mismatch("the maps' content hash"));
        }
        if p.shard.count != n || p.jobs != first.jobs || p.arms != first.arms {
            return Err(mismatch("the number of shards or jobs"));
        }
        if let Some(other) = seen.insert(i, file.clone()) {
            return Err(MergeError::Mismatch {
                file: file.clone(),
                message: format!("shard {} is also in {other}", p.shard),
            });
        }
        interrupted |= p.interrupted;
        for j in &p.outcomes {
            if j.arm >= p.arms {
                return Err(MergeError::Mismatch {
                    file: file.clone(),
                    message: format!(
                        "a run of arm {}, but the campaign has {} arms",
                        j.arm, p.arms
                    ),
                });
            }
            let key = (j.arm, j.outcome.seed);
            if let Some((_, other)) = runs.insert(key, (j.outcome.clone(), index)) {
                return Err(MergeError::Mismatch {
                    file: file.clone(),
                    message: format!(
                        "the run of arm {}, seed {} is also in {}: shards hold disjoint runs",
                        j.arm, j.outcome.seed, parts[other].0
                    ),
                });
            }
        }
    }
    if seen.len() < n {
        // Named up to ten; every part is a file given, so there are few when N is sane.
        let missing: Vec<String> = (1..=n)
            .filter(|i| !seen.contains_key(i))
            .take(10)
            .map(|i| format!("{i}/{n}"))
            .collect();
        let more = n - seen.len() - missing.len();
        return Err(MergeError::Parts(format!(
            "missing shard{} {}{} of the {n}",
            if n - seen.len() > 1 { "s" } else { "" },
            missing.join(", "),
            if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            }
        )));
    }
    Ok(Merged {
        command: first.command,
        args: first.args,
        interrupted,
        jobs: first.jobs,
        maps: first.maps,
        runs,
        files: parts.into_iter().map(|(file, _)| file).collect(),
    })
}

enum Mode<'c> {
    All(Control<'c>),
    Shard {
        shard: Shard,
        control: Control<'c>,
        outcomes: Vec<JobOutcome>,
        interrupted: bool,
    },
    Merged(&'c Merged),
}

/// How a command's batches get run: all of them here, one shard's slice, or read back from
/// merged parts. Commands hand [`Campaign::run`] to the experiment as its [`super::Runner`].
pub struct Campaign<'c> {
    mode: Mode<'c>,
    arms: usize,
    jobs: usize,
    used: usize,
    maps: Vec<String>,
    /// The A* optima the merged runs are checked against.
    optima: Optima,
}

impl<'c> Campaign<'c> {
    /// Every job, here.
    pub fn all(control: Control<'c>) -> Campaign<'c> {
        Campaign::with(Mode::All(control))
    }

    /// Only `shard`'s slice of the jobs.
    pub fn shard(shard: Shard, control: Control<'c>) -> Campaign<'c> {
        Campaign::with(Mode::Shard {
            shard,
            control,
            outcomes: Vec::new(),
            interrupted: false,
        })
    }

    /// No run at all: the outcomes come from `merged`.
    pub fn merged(merged: &'c Merged) -> Campaign<'c> {
        Campaign::with(Mode::Merged(merged))
    }

    fn with(mode: Mode<'c>) -> Campaign<'c> {
        Campaign {
            mode,
            arms: 0,
            jobs: 0,
            used: 0,
            maps: Vec::new(),
            optima: Optima::default(),
        }
    }

    /// The jobs of this campaign's slice among `total` (all of them unless a shard).
    pub fn slice_of(&self, total: usize) -> usize {
        match &self.mode {
            Mode::Shard { shard, .. } => (0..total).filter(|&j| shard.takes(j)).count(),
            _ => total,
        }
    }

    /// Runs (or reads back) one batch; the next batch's arms and jobs number on from it.
    pub fn run(&mut self, arms: &[Arm<'_>], keep: Keep) -> Result<Vec<ArmRuns>, ExperimentError> {
        let (arm0, job0) = (self.arms, self.jobs);
        for a in arms {
            if !self.maps.contains(&a.problem.source.hash) {
                self.maps.push(a.problem.source.hash.clone());
            }
        }
        self.arms += arms.len();
        self.jobs += arms.iter().map(|a| a.seeds.len()).sum::<usize>();
        match &mut self.mode {
            Mode::All(control) => run_batch(arms, keep, *control),
            Mode::Shard {
                shard,
                control,
                outcomes,
                interrupted,
            } => {
                let shard = *shard;
                let done = run_selected(arms, keep, *control, &|j| shard.takes(job0 + j))?;
                for (a, runs) in done.iter().enumerate() {
                    *interrupted |= runs.interrupted;
                    outcomes.extend(runs.outcomes.iter().map(|o| JobOutcome {
                        arm: arm0 + a,
                        outcome: o.clone(),
                    }));
                }
                Ok(done)
            }
            Mode::Merged(merged) => {
                let mut used = 0;
                let mut out = Vec::with_capacity(arms.len());
                for (a, arm) in arms.iter().enumerate() {
                    let rule = arm.config.params.diagonal;
                    let mut found = Vec::new();
                    for &seed in &arm.seeds {
                        let Some((o, file)) = merged.runs.get(&(arm0 + a, seed)) else {
                            continue;
                        };
                        let optimum = self.optima.of(arm.problem, rule);
                        if let Some(why) = impossible(o, &arm.config, optimum) {
                            return Err(ExperimentError::Spec(format!(
                                "{}: the run of arm {}, seed {seed} on {} cannot be true: {why}",
                                merged.files[*file],
                                arm0 + a,
                                arm.problem.name()
                            )));
                        }
                        found.push(o.clone());
                    }
                    used += found.len();
                    out.push(ArmRuns {
                        interrupted: found.len() < arm.seeds.len(),
                        outcomes: found,
                    });
                }
                self.used += used;
                Ok(out)
            }
        }
    }

    /// After the last batch of a merge: the parts must have held exactly this command's
    /// jobs (else they were made from other inputs — a changed map or preset file).
    pub fn check_merged(&self) -> Result<(), MergeError> {
        if let Mode::Merged(m) = &self.mode
            && m.maps != self.maps
        {
            return Err(MergeError::Parts(
                "the maps the parts ran on differ from the maps' files now (content hash)".into(),
            ));
        }
        if let Mode::Merged(m) = &self.mode
            && (m.jobs != self.jobs || m.runs.len() != self.used)
        {
            return Err(MergeError::Parts(format!(
                "the parts hold {} runs of {} jobs, but the command now has {} jobs and \
matches {} of those runs: were its maps or presets changed since?",
                m.runs.len(),
                m.jobs,
                self.jobs,
                self.used
            )));
        }
        Ok(())
    }

    /// The partial result of a shard campaign (`None` otherwise).
    pub fn part(self, command: &str, args: Vec<String>) -> Option<Part> {
        match self.mode {
            Mode::Shard {
                shard,
                outcomes,
                interrupted,
                ..
            } => Some(Part {
                antlab_partial: 1,
                version: env!("CARGO_PKG_VERSION").to_string(),
                command: command.to_string(),
                args,
                shard,
                jobs: self.jobs,
                arms: self.arms,
                maps: self.maps,
                interrupted,
                outcomes,
            }),
            _ => None,
        }
    }

    /// Whether this campaign runs only a slice.
    pub fn is_shard(&self) -> bool {
        matches!(self.mode, Mode::Shard { .. })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    #[test]
    fn shard_syntax() {
        assert_eq!("2/3".parse(), Ok(Shard { index: 2, count: 3 }));
        assert!("0/3".parse::<Shard>().is_err());
        assert!("4/3".parse::<Shard>().is_err());
        assert!("3".parse::<Shard>().is_err());
        assert!("a/b".parse::<Shard>().is_err());
    }

    #[test]
    fn three_shards_merge_into_the_runs_of_one() {
        let p = paper20();
        let batches = [
            vec![
                Arm::new(&p, small("aco"), 1, 4),
                Arm::new(&p, small("msaaco"), 1, 3),
            ],
            vec![Arm::new(&p, small("aco2"), 9, 5)],
        ];
        let mut whole = Campaign::all(Control::none());
        let one: Vec<Vec<ArmRuns>> = batches
            .iter()
            .map(|b| whole.run(b, Keep { curve: true }).unwrap())
            .collect();
        let parts: Vec<(String, Part)> = (1..=3)
            .map(|index| {
                let mut c = Campaign::shard(Shard { index, count: 3 }, Control::none());
                assert_eq!(c.slice_of(12), 4);
                for b in &batches {
                    c.run(b, Keep { curve: true }).unwrap();
                }
                (
                    format!("part{index}"),
                    c.part("test", vec!["x".into()]).unwrap(),
                )
            })
            .collect();
        let sizes: Vec<usize> = parts.iter().map(|(_, p)| p.outcomes.len()).collect();
        assert_eq!(sizes, [4, 4, 4], "12 jobs in three disjoint slices");
        let merged = combine(parts.clone()).unwrap();
        let mut again = Campaign::merged(&merged);
        let back: Vec<Vec<ArmRuns>> = batches
            .iter()
            .map(|b| again.run(b, Keep { curve: true }).unwrap())
            .collect();
        again.check_merged().unwrap();
        let strip = |v: &Vec<Vec<ArmRuns>>| {
            v.iter()
                .flatten()
                .map(|r| {
                    let o: Vec<_> = r
                        .outcomes
                        .iter()
                        .map(|o| (o.seed, o.length, o.turns, o.convergence, o.curve.clone()))
                        .collect();
                    (o, r.interrupted)
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(strip(&back), strip(&one));
        // Missing or doubled slices, and parts of another command, are refused.
        let e = combine(parts[..2].to_vec()).unwrap_err();
        assert_eq!(e.to_string(), "missing shard 3/3 of the 3");
        let mut twice = parts.clone();
        twice[2] = ("again".into(), parts[0].1.clone());
        assert_eq!(
            combine(twice).unwrap_err().to_string(),
            "again: shard 1/3 is also in part1"
        );
        let mut other = parts.clone();
        other[1].1.args = vec!["y".into()];
        assert!(
            combine(other)
                .unwrap_err()
                .to_string()
                .contains("the command differs")
        );
        // A merge for a command with other jobs notices.
        let mut short = Campaign::merged(&merged);
        short.run(&batches[0], Keep { curve: true }).unwrap();
        assert!(short.check_merged().is_err());
    }

    fn parts_of(p: &crate::grid::Problem, count: usize) -> Vec<(String, Part)> {
        let arms = [Arm::new(p, small("aco"), 1, 4)];
        (1..=count)
            .map(|index| {
                let mut c = Campaign::shard(Shard { index, count }, Control::none());
                c.run(&arms, Keep::default()).unwrap();
                (format!("part{index}"), c.part("test", Vec::new()).unwrap())
            })
            .collect()
    }

    #[test]
    fn a_part_whose_shard_is_out_of_range_is_refused_not_indexed() {
        let p = paper20();
        let parts = parts_of(&p, 3);
        for (index, count) in [(5, 3), (0, 3), (1, 0), (2, usize::MAX)] {
            let mut bad = parts.clone();
            bad[1].1.shard = Shard { index, count };
            let e = combine(bad).unwrap_err().to_string();
            assert!(e.starts_with("part2: "), "{index}/{count}: {e}");
        }
        let mut huge = parts.clone();
        for (_, part) in &mut huge {
            part.shard.count = usize::MAX;
        }
        let e = combine(huge).unwrap_err().to_string();
        assert!(e.contains("and 18446744073709551602 more"), "{e}");
    }

    #[test]
    fn a_merged_run_that_cannot_be_true_is_refused_naming_its_part() {
        let p = paper20();
        let mut parts = parts_of(&p, 2);
        let o = &mut parts[1].1.outcomes[0].outcome;
        o.found = true;
        o.length = Some(-5.0);
        o.turns = Some(0);
        o.convergence = Some(1);
        let merged = combine(parts).unwrap();
        let mut again = Campaign::merged(&merged);
        let e = again
            .run(&[Arm::new(&p, small("aco"), 1, 4)], Keep::default())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("part2: the run of arm 0, seed 2"), "{e}");
        assert!(e.contains("length -5: not a path length"), "{e}");
        let mut twice = parts_of(&p, 2);
        let stolen = twice[0].1.outcomes[0].clone();
        twice[1].1.outcomes.push(stolen);
        let e = combine(twice).unwrap_err().to_string();
        assert!(e.contains("is also in part1"), "{e}");
    }
}

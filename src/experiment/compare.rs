//! Comparisons (Tables 2 and 4): every classical baseline once and any set of colony
//! presets N times each, on one map, in one table.

use super::guided::{RowGuided, annotate};
use super::paired::{Paired, PairingError, paired};
use super::stats::TrialStats;
use super::{Arm, Control, ExperimentError, Keep, Optimum, Problem, RunOutcome, Runner, run_batch};
use crate::colony::{Budget, Config};
use crate::grid::{Diagonal, Neighbourhood};
use crate::search::{Algo, SearchResult, plan_with};
use std::path::PathBuf;

/// A named colony configuration to compare.
#[derive(Clone, Debug, PartialEq)]
pub struct Contender {
    /// The row's label: a shipped preset's name, a file preset's path
    /// ([`crate::preset::label`]).
    pub name: String,
    /// The preset file, when it came from one.
    pub file: Option<PathBuf>,
    pub config: Config,
}

/// A colony row: its contender and its trials' summary.
#[derive(Clone, Debug, PartialEq)]
pub struct ColonyRow {
    pub name: String,
    pub file: Option<PathBuf>,
    /// What ran.
    pub config: Config,
    pub stats: TrialStats,
    /// The finished runs, in seed order.
    pub outcomes: Vec<RunOutcome>,
    /// The paired tests against the reference row ([`Comparison::pair_against`]); `None`
    /// for the reference itself and without one.
    pub paired: Option<Paired>,
    /// The guided optimum of its guidance setting and the gap split
    /// ([`Comparison::add_guided`]; `None` until then).
    pub guided: Option<RowGuided>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The diagonal rule of the baselines (and of the optimum).
    pub rule: Diagonal,
    pub baselines: Vec<SearchResult>,
    pub colonies: Vec<ColonyRow>,
    pub optimum: Optimum,
    pub runs: usize,
    pub seed: u64,
    pub interrupted: bool,
    /// The row every other one is paired with, by name.
    pub reference: Option<String>,
}

impl Comparison {
    /// Pairs every other colony row with row `reference` seed by seed (see
    /// [`super::paired`]: wins/losses/ties and Wilcoxon signed-rank tests).
    pub fn pair_against(&mut self, reference: usize) -> Result<(), PairingError> {
        let base = self.colonies[reference].outcomes.clone();
        for (i, row) in self.colonies.iter_mut().enumerate() {
            row.paired = if i == reference {
                None
            } else {
                Some(paired(&base, &row.outcomes)?)
            };
        }
        self.reference = Some(self.colonies[reference].name.clone());
        Ok(())
    }

    /// Each colony row's point in the three objectives (SPEC 7).
    pub fn objectives(&self) -> Vec<super::objectives::Objectives> {
        self.colonies
            .iter()
            .map(|r| super::objectives::Objectives::of(&r.stats, &self.optimum))
            .collect()
    }

    /// For each colony row, the name of a row that dominates it in the three objectives
    /// (see [`super::objectives::dominated_by`]), or `None`.
    pub fn dominated_by(&self) -> Vec<Option<&str>> {
        super::objectives::dominated_by(&self.objectives())
            .into_iter()
            .map(|d| d.map(|j| self.colonies[j].name.as_str()))
            .collect()
    }

    /// Adds to every colony row the guided optimum of its guidance setting (one search per
    /// distinct setting) and the split of its gap ([`super::guided`]).
    pub fn add_guided(&mut self, problem: &Problem, budget: &Budget) {
        let rows = self.colonies.iter().map(|r| (&r.config, &r.stats));
        let guided = annotate(problem, rows, budget);
        for (row, g) in self.colonies.iter_mut().zip(guided) {
            row.guided = Some(g);
        }
    }
}

/// Runs every baseline of [`Algo::ALL`] under `rule` and every contender `runs` times
/// (seeds `seed, seed + 1, …` for each, so the colonies meet the same random streams).
pub fn compare(
    problem: &Problem,
    contenders: &[Contender],
    rule: Diagonal,
    seed: u64,
    runs: usize,
    control: Control<'_>,
) -> Result<Comparison, ExperimentError> {
    let mut run = |arms: &[Arm<'_>], keep| run_batch(arms, keep, control);
    compare_with(
        problem,
        contenders,
        rule,
        (seed, runs),
        Keep::default(),
        &mut run,
    )
}

/// [`compare`] keeping `keep` of each run (curves for a report), its batch run by `run` (a
/// shard's slice, or the shards' runs merged); `seeds` is (first seed, runs).
pub fn compare_with(
    problem: &Problem,
    contenders: &[Contender],
    rule: Diagonal,
    (seed, runs): (u64, usize),
    keep: Keep,
    run: &mut Runner<'_>,
) -> Result<Comparison, ExperimentError> {
    let arms: Vec<Arm<'_>> = contenders
        .iter()
        .map(|c| Arm::new(problem, c.config.clone(), seed, runs))
        .collect();
    // Checked (inside the batch) before the baselines run, so errors come first.
    let results = run(&arms, keep)?;
    let nb = Neighbourhood::new(problem.grid(), rule);
    let baselines: Vec<SearchResult> = Algo::ALL
        .iter()
        .map(|&a| plan_with(a, problem.grid(), &nb, problem.start, problem.target))
        .collect();
    let interrupted = results.iter().any(|r| r.interrupted);
    let colonies = contenders
        .iter()
        .zip(results)
        .map(|(c, done)| ColonyRow {
            name: c.name.clone(),
            file: c.file.clone(),
            config: c.config.clone(),
            stats: TrialStats::of(&done.outcomes),
            outcomes: done.outcomes,
            paired: None,
            guided: None,
        })
        .collect();
    Ok(Comparison {
        rule,
        baselines,
        colonies,
        optimum: Optimum::of(problem, rule),
        runs,
        seed,
        interrupted,
        reference: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::Variant;
    use crate::experiment::testing::{paper20, small};

    #[test]
    fn contains_every_baseline_and_every_preset() {
        let contenders: Vec<Contender> = Variant::ALL
            .iter()
            .map(|v| Contender {
                name: v.name().into(),
                file: None,
                config: small(v.name()),
            })
            .collect();
        let c = compare(
            &paper20(),
            &contenders,
            Diagonal::NoCornerCut,
            1,
            3,
            Control::none(),
        )
        .unwrap();
        let algos: Vec<Algo> = c.baselines.iter().map(|b| b.algo).collect();
        assert_eq!(algos, Algo::ALL.to_vec());
        let names: Vec<&str> = c.colonies.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["aco", "aco1", "aco2", "aco3", "msaaco"]);
        assert!(c.colonies.iter().all(|r| r.stats.runs == 3));
        let astar = &c.baselines[0];
        assert_eq!(c.optimum.length, Some(astar.length));
        for row in &c.colonies {
            if let Some(l) = row.stats.length {
                assert!(
                    l.best >= astar.length - 1e-9,
                    "{}: below the optimum",
                    row.name
                );
            }
        }
    }

    #[test]
    fn pairing_against_a_row_is_the_paired_test_of_its_own_runs() {
        let p = paper20();
        let contenders: Vec<Contender> = ["msaaco", "aco2"]
            .iter()
            .map(|n| Contender {
                name: n.to_string(),
                file: None,
                config: small(n),
            })
            .collect();
        let mut c = compare(
            &p,
            &contenders,
            Diagonal::NoCornerCut,
            3,
            5,
            Control::none(),
        )
        .unwrap();
        c.pair_against(0).unwrap();
        assert_eq!(c.reference.as_deref(), Some("msaaco"));
        assert_eq!(c.colonies[0].paired, None);
        // The same seeds run on their own, then paired: the same numbers.
        let alone = |n: &str| {
            let arm = Arm::new(&p, small(n), 3, 5);
            run_batch(&[arm], Keep::default(), Control::none())
                .unwrap()
                .remove(0)
                .outcomes
        };
        let direct = paired(&alone("msaaco"), &alone("aco2")).unwrap();
        assert_eq!(c.colonies[1].paired.as_ref(), Some(&direct));
        let t = &direct.length;
        assert_eq!(t.wins + t.losses + t.ties, 5);
    }
}

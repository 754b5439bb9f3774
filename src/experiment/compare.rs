//! Comparisons (Tables 2 and 4): every classical baseline once and any set of colony
//! presets N times each, on one map, in one table.

use super::stats::TrialStats;
use super::trials::finished;
use super::{
    Control, ExperimentError, Instance, Job, Optimum, Setting, check_settings, run_jobs, seeds,
};
use crate::colony::Config;
use crate::grid::{Diagonal, Neighbourhood};
use crate::search::{Algo, SearchResult, plan_with};

/// A named colony configuration to compare.
#[derive(Clone, Debug, PartialEq)]
pub struct Contender {
    pub name: String,
    pub config: Config,
}

/// A colony row: its name and its trials' summary.
#[derive(Clone, Debug, PartialEq)]
pub struct ColonyRow {
    pub name: String,
    pub stats: TrialStats,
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
}

/// Runs every baseline of [`Algo::ALL`] under `rule` and every contender `runs` times
/// (seeds `seed, seed + 1, …` for each, so the colonies meet the same random streams).
pub fn compare(
    instance: &Instance,
    contenders: &[Contender],
    rule: Diagonal,
    seed: u64,
    runs: usize,
    control: Control<'_>,
) -> Result<Comparison, ExperimentError> {
    let settings: Vec<Setting<'_>> = contenders
        .iter()
        .map(|c| Setting {
            instance,
            config: c.config.clone(),
        })
        .collect();
    check_settings(&settings)?;
    let nb = Neighbourhood::new(&instance.grid, rule);
    let baselines: Vec<SearchResult> = Algo::ALL
        .iter()
        .map(|&a| plan_with(a, &instance.grid, &nb, instance.start, instance.target))
        .collect();
    let jobs: Vec<Job> = (0..settings.len())
        .flat_map(|setting| seeds(seed, runs).map(move |seed| Job { setting, seed }))
        .collect();
    let results = run_jobs(&settings, &jobs, control);
    let mut interrupted = false;
    let colonies = contenders
        .iter()
        .zip(results.chunks(runs.max(1)))
        .map(|(c, chunk)| {
            let (outcomes, stopped) = finished(chunk.to_vec());
            interrupted |= stopped;
            ColonyRow {
                name: c.name.clone(),
                stats: TrialStats::of(&outcomes),
            }
        })
        .collect();
    let mut reference = contenders
        .first()
        .map(|c| c.config.clone())
        .unwrap_or_default();
    reference.params.diagonal = rule;
    Ok(Comparison {
        rule,
        baselines,
        colonies,
        optimum: Optimum::of(instance, &reference),
        runs,
        seed,
        interrupted,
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
}

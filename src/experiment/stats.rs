//! Summary statistics of a batch of runs, as the paper's Tables 4–9 report them: best, mean
//! and population standard deviation over the runs that found a path, success rate, and
//! the gap to the optimum.

use super::{Optimum, RunOutcome};
use serde::Serialize;

/// Best (smallest), mean and population standard deviation of some values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Spread {
    pub best: f64,
    pub mean: f64,
    pub std: f64,
}

/// The spread of `values`, or `None` when there are none. The standard deviation is the
/// population one (divide by n), as SPEC 7 fixes: the runs are the whole population.
pub fn spread(values: &[f64]) -> Option<Spread> {
    if values.is_empty() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let best = values.iter().copied().fold(f64::INFINITY, f64::min);
    Some(Spread {
        best,
        mean,
        std: var.sqrt(),
    })
}

/// The gap of `value` above `optimum`, in percent (`None` without an optimum).
/// Differences within 1e-9 of the optimum are rounding (a path's length summed in another
/// order), not a path shorter than the optimum: they count as 0.
pub fn gap_percent(value: f64, optimum: Option<f64>) -> Option<f64> {
    optimum.filter(|o| *o > 0.0).map(|o| {
        if (value - o).abs() <= 1e-9 * o {
            0.0
        } else {
            (value - o) / o * 100.0
        }
    })
}

/// One row of Tables 4–9.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TrialStats {
    /// Runs finished (fewer than asked when stopped early).
    pub runs: usize,
    pub succeeded: usize,
    pub length: Option<Spread>,
    pub convergence: Option<Spread>,
    pub turns_best: Option<usize>,
    pub turns_mean: Option<f64>,
    pub success_rate: f64,
    pub seconds_per_run: f64,
}

impl TrialStats {
    pub fn of(outcomes: &[RunOutcome]) -> TrialStats {
        let found: Vec<&RunOutcome> = outcomes.iter().filter(|o| o.found).collect();
        let lengths: Vec<f64> = found.iter().filter_map(|o| o.length).collect();
        let convergence: Vec<f64> = found
            .iter()
            .filter_map(|o| o.convergence.map(|c| c as f64))
            .collect();
        let turns: Vec<usize> = found.iter().filter_map(|o| o.turns).collect();
        let runs = outcomes.len();
        let per_run = |total: f64| if runs == 0 { 0.0 } else { total / runs as f64 };
        TrialStats {
            runs,
            succeeded: found.len(),
            length: spread(&lengths),
            convergence: spread(&convergence),
            turns_best: turns.iter().copied().min(),
            turns_mean: (!turns.is_empty())
                .then(|| turns.iter().sum::<usize>() as f64 / turns.len() as f64),
            success_rate: per_run(found.len() as f64),
            seconds_per_run: per_run(outcomes.iter().map(|o| o.seconds).sum()),
        }
    }

    /// Gap of the best and the mean length to the optimum length, in percent.
    pub fn gap(&self, optimum: &Optimum) -> Gap {
        Gap {
            best: self
                .length
                .and_then(|l| gap_percent(l.best, optimum.length)),
            mean: self
                .length
                .and_then(|l| gap_percent(l.mean, optimum.length)),
            turns: self
                .turns_best
                .zip(optimum.turns)
                .map(|(t, o)| t as i64 - o as i64),
        }
    }
}

/// How far a batch is from the optimum: best and mean length in percent above the A*
/// length, and best turns minus fewest-turns' turns (negative: the colony found a longer
/// path with fewer turns).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Gap {
    pub best: Option<f64>,
    pub mean: Option<f64>,
    pub turns: Option<i64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(found: bool, length: f64, turns: usize, convergence: usize) -> RunOutcome {
        RunOutcome {
            seed: 0,
            found,
            length: found.then_some(length),
            turns: found.then_some(turns),
            convergence: found.then_some(convergence),
            seconds: 0.5,
        }
    }

    #[test]
    fn spread_is_best_mean_and_population_std() {
        let s = spread(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!(s.best, 2.0);
        assert_eq!(s.mean, 5.0);
        assert_eq!(s.std, 2.0, "population std, not the sample one (2.138)");
        assert_eq!(spread(&[]), None);
        assert_eq!(spread(&[3.5]).unwrap().std, 0.0);
    }

    #[test]
    fn trial_stats_count_only_runs_that_found_a_path() {
        let outcomes = [
            run(true, 30.0, 5, 10),
            run(true, 32.0, 3, 20),
            run(false, 0.0, 0, 0),
            run(true, 31.0, 4, 30),
        ];
        let s = TrialStats::of(&outcomes);
        assert_eq!((s.runs, s.succeeded), (4, 3));
        assert_eq!(s.success_rate, 0.75);
        assert_eq!(s.seconds_per_run, 0.5);
        let l = s.length.unwrap();
        assert_eq!((l.best, l.mean), (30.0, 31.0));
        assert!((l.std - (2.0f64 / 3.0).sqrt()).abs() < 1e-12);
        let c = s.convergence.unwrap();
        assert_eq!((c.best, c.mean), (10.0, 20.0));
        assert_eq!((s.turns_best, s.turns_mean), (Some(3), Some(4.0)));
        let gap = s.gap(&Optimum {
            length: Some(25.0),
            turns: Some(4),
        });
        assert_eq!(gap.best, Some(20.0));
        assert_eq!(gap.mean, Some(24.0));
        assert_eq!(gap.turns, Some(-1));
    }

    #[test]
    fn nothing_found_gives_nulls_and_zero_rate() {
        let s = TrialStats::of(&[run(false, 0.0, 0, 0), run(false, 0.0, 0, 0)]);
        assert_eq!(s.success_rate, 0.0);
        assert_eq!((s.length, s.convergence, s.turns_best), (None, None, None));
        let none = Optimum {
            length: None,
            turns: None,
        };
        assert_eq!(s.gap(&none).best, None);
        assert_eq!(TrialStats::of(&[]).seconds_per_run, 0.0);
    }

    #[test]
    fn gap_is_percent_above_optimum() {
        assert_eq!(gap_percent(30.0, Some(25.0)), Some(20.0));
        assert_eq!(gap_percent(25.0, Some(25.0)), Some(0.0));
        assert_eq!(gap_percent(25.0, None), None);
        let rounded = 33.31370849898476;
        assert_eq!(gap_percent(rounded, Some(33.31370849898477)), Some(0.0));
    }
}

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
    /// Population standard deviation of the runs' best-path turns (error bars).
    pub turns_std: Option<f64>,
    /// Turns of the shortest path found (fewest turns among equally short ones): the
    /// "turn times of the optimal path" of Tables 2 and 4, which `turns_best` need not be.
    pub best_path_turns: Option<usize>,
    pub success_rate: f64,
    pub seconds_per_run: f64,
    /// Mean ant moves per run, over every run ([`RunOutcome::moves`]): the cost objective,
    /// counted and so the same on any machine.
    pub moves_per_run: f64,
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
        let turns_f: Vec<f64> = turns.iter().map(|&t| t as f64).collect();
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
            turns_std: spread(&turns_f).map(|s| s.std),
            best_path_turns: found
                .iter()
                .filter_map(|o| o.length.zip(o.turns))
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
                .map(|(_, t)| t),
            success_rate: per_run(found.len() as f64),
            seconds_per_run: per_run(outcomes.iter().map(|o| o.seconds).sum()),
            moves_per_run: per_run(outcomes.iter().map(|o| o.moves as f64).sum()),
        }
    }

    /// Gap of the best and the mean length to the optimum length, in percent, and of the
    /// best path's turns to the fewest among shortest paths (when it is a shortest path).
    pub fn gap(&self, optimum: &Optimum) -> Gap {
        let best = self
            .length
            .and_then(|l| gap_percent(l.best, optimum.length));
        Gap {
            best,
            mean: self
                .length
                .and_then(|l| gap_percent(l.mean, optimum.length)),
            turns: turns_gap(self.best_path_turns, best, optimum),
        }
    }
}

/// A path's turns minus the fewest turns among shortest paths — only for a path of the
/// optimal length (`length_gap` 0). fewest-turns' figure is the fewest among *shortest*
/// paths: a longer path can bend less, and a negative "gap" to it would mislead.
pub fn turns_gap(turns: Option<usize>, length_gap: Option<f64>, optimum: &Optimum) -> Option<i64> {
    turns
        .zip(optimum.turns)
        .filter(|_| length_gap == Some(0.0))
        .map(|(t, o)| t as i64 - o as i64)
}

/// How far a batch is from the optimum: best and mean length in percent above the A*
/// length, and (see [`turns_gap`]) the turns of the best path above the fewest among
/// shortest paths when it is itself a shortest path.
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
            moves: 100,
            curve: None,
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
            run(true, 30.0, 6, 10),
            run(true, 32.0, 3, 20),
            run(false, 0.0, 0, 0),
            run(true, 31.0, 4, 30),
        ];
        let s = TrialStats::of(&outcomes);
        assert_eq!((s.runs, s.succeeded), (5, 4));
        assert_eq!(s.success_rate, 0.8);
        assert_eq!(s.seconds_per_run, 0.5);
        assert_eq!(s.moves_per_run, 100.0, "over every run, failed ones too");
        let l = s.length.unwrap();
        assert_eq!((l.best, l.mean), (30.0, 30.75));
        // Deviations −0.75, −0.75, 1.25, 0.25: variance 2.75 / 4.
        assert!((l.std - 0.6875f64.sqrt()).abs() < 1e-12);
        let c = s.convergence.unwrap();
        assert_eq!((c.best, c.mean), (10.0, 17.5));
        assert_eq!((s.turns_best, s.turns_mean), (Some(3), Some(4.5)));
        // Turns 5, 6, 3, 4 around 4.5: variance (0.25 + 2.25 + 2.25 + 0.25) / 4.
        assert_eq!(s.turns_std, Some(1.25f64.sqrt()));
        assert_eq!(s.best_path_turns, Some(5), "the 30.0 path with fewer turns");
        let gap = s.gap(&Optimum {
            length: Some(25.0),
            turns: Some(4),
        });
        assert_eq!(gap.best, Some(20.0));
        assert_eq!(gap.mean, Some(23.0));
        assert_eq!(gap.turns, None, "a longer path has no turns gap");
        let gap = s.gap(&Optimum {
            length: Some(30.0),
            turns: Some(4),
        });
        assert_eq!(gap.turns, Some(1), "a shortest path with 5 turns, fewest 4");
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

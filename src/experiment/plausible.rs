//! Runs read back from files — a shard's partial result, a race file — are checked against
//! what a colony run can be before anything is computed from them: a record that cannot be
//! true (a length below the map's A* optimum, a negative or infinite length, a found path
//! without a length, a convergence iteration past the last iteration) is refused rather
//! than averaged into a table or a race's winner.

use super::{Problem, RunOutcome};
use crate::colony::Config;
use crate::grid::{Diagonal, Pos};
use crate::search::Algo;
use std::collections::HashMap;

/// The A* optimum of each (problem, diagonal rule) asked for, computed once.
#[derive(Default)]
pub struct Optima {
    known: HashMap<(String, Pos, Pos, Diagonal), Option<f64>>,
}

impl Optima {
    /// The A* length on `problem` under `rule` (`None`: T is unreachable).
    pub fn of(&mut self, problem: &Problem, rule: Diagonal) -> Option<f64> {
        let key = (
            problem.source.hash.clone(),
            problem.start,
            problem.target,
            rule,
        );
        *self.known.entry(key).or_insert_with(|| {
            let p = problem;
            let astar = crate::search::plan(Algo::AStar, p.grid(), p.start, p.target, rule);
            astar.found.then_some(astar.length)
        })
    }
}

/// Why `o`, a run of `config` on a problem whose A* optimum under the configuration's rule
/// is `optimum`, cannot be a colony run's outcome; `None` when it can.
pub fn impossible(o: &RunOutcome, config: &Config, optimum: Option<f64>) -> Option<String> {
    let iterations = config.params.iterations;
    if !(o.seconds.is_finite() && o.seconds >= 0.0) {
        return Some(format!("seconds {}: not a duration", o.seconds));
    }
    if o.found != o.length.is_some() || o.found != o.turns.is_some() {
        return Some(format!(
            "found {} with length {:?} and turns {:?}: a found path has both, a failed run neither",
            o.found, o.length, o.turns
        ));
    }
    if o.found != o.convergence.is_some() {
        return Some(format!(
            "found {} with convergence {:?}: only a found path converges",
            o.found, o.convergence
        ));
    }
    if let Some(k) = o.convergence
        && !(1..=iterations).contains(&k)
    {
        return Some(format!(
            "convergence iteration {k}: the run has iterations 1 to {iterations}"
        ));
    }
    let length = o.length?;
    if !(length.is_finite() && length >= 0.0) {
        return Some(format!("length {length}: not a path length"));
    }
    match optimum {
        None => Some(format!(
            "length {length}: T cannot be reached from S on this map, so no run finds a path"
        )),
        Some(best) if length < best - 1e-9 * best.max(1.0) => Some(format!(
            "length {length} is below the map's A* optimum {best}: no path is that short"
        )),
        Some(_) => {
            // A path of k steps has at most k - 1 turns, and every step is at least 1 long.
            let turns = o.turns.unwrap_or(0);
            if turns as f64 > length.floor() {
                Some(format!(
                    "{turns} turns on a path of length {length}: a path has fewer turns than steps"
                ))
            } else {
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    fn found(length: f64, turns: usize, convergence: usize) -> RunOutcome {
        RunOutcome {
            seed: 1,
            found: true,
            length: Some(length),
            turns: Some(turns),
            convergence: Some(convergence),
            seconds: 0.01,
            moves: 100,
            curve: None,
        }
    }

    #[test]
    fn a_real_run_passes_and_every_impossible_record_is_named() {
        let p = paper20();
        let config = small("msaaco");
        let mut optima = Optima::default();
        let best = optima.of(&p, config.params.diagonal).unwrap();
        let real = crate::experiment::run_batch(
            &[crate::experiment::Arm::new(&p, config.clone(), 1, 3)],
            Default::default(),
            crate::experiment::Control::none(),
        )
        .unwrap();
        for o in &real[0].outcomes {
            assert_eq!(impossible(o, &config, Some(best)), None, "{o:?}");
        }
        let cases = [
            (found(best - 3.0, 2, 3), "below the map's A* optimum"),
            (found(-5.0, 0, 3), "not a path length"),
            (found(f64::INFINITY, 0, 3), "not a path length"),
            (found(best, 2, 0), "convergence iteration 0"),
            (found(best, 2, 16), "iterations 1 to 15"),
            (found(best, 500, 3), "fewer turns than steps"),
            (
                RunOutcome {
                    length: None,
                    ..found(best, 2, 3)
                },
                "a found path has both",
            ),
            (
                RunOutcome {
                    seconds: f64::NAN,
                    ..found(best, 2, 3)
                },
                "not a duration",
            ),
        ];
        for (o, why) in cases {
            let e = impossible(&o, &config, Some(best)).unwrap_or_default();
            assert!(e.contains(why), "{o:?}: {e:?}");
        }
        let e = impossible(&found(30.0, 2, 3), &config, None).unwrap();
        assert!(e.contains("cannot be reached"), "{e}");
    }
}

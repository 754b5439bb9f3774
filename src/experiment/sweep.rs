//! Parameter sweeps (section 3.6): one parameter stepped over a range, every other one held,
//! N runs per value; one row per value with mean length, mean turns, mean convergence
//! iteration and success rate (Figs. 7–11).

use super::stats::TrialStats;
use super::{Arm, Control, ExperimentError, Keep, Optimum, Problem, Runner, run_batch};
use crate::colony::Config;
use crate::colony::registry::{self, Value};

/// The most values one sweep may have (a typo in --step should not start a week of runs).
pub const MAX_VALUES: usize = 10_000;

/// Which parameter and which values.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSpec {
    pub param: String,
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

/// The numeric parameters a sweep can step: M and K (whole numbers) and every float, as
/// the parameter registry lists them.
pub fn numeric_params() -> Vec<&'static str> {
    registry::numbers().map(|p| p.name).collect()
}

impl SweepSpec {
    /// The values from `from` to `to` (inclusive) by `step`. Float stepping is guarded:
    /// the count is `floor((to − from)/step + 1e-9) + 1`, so 0.1..0.9 by 0.1 gives exactly
    /// nine values although (0.9 − 0.1)/0.1 = 7.999…, and a range that is not a multiple
    /// of the step stops at the last value not past `to`. Each value is `from + i·step`
    /// rounded to 12 significant digits (0.30000000000000004 prints as 0.3).
    pub fn values(&self) -> Result<Vec<f64>, ExperimentError> {
        let spec = |m: String| Err(ExperimentError::Spec(m));
        for (flag, v) in [
            ("--from", self.from),
            ("--to", self.to),
            ("--step", self.step),
        ] {
            if !v.is_finite() {
                return spec(format!("{flag} {v}: must be a finite number"));
            }
        }
        if self.step == 0.0 {
            return spec("--step 0: must not be zero".into());
        }
        let span = (self.to - self.from) / self.step;
        if span < -1e-9 {
            return spec(format!(
                "--step {}: goes away from --to {} (from {})",
                self.step, self.to, self.from
            ));
        }
        let count = (span + 1e-9).floor() + 1.0;
        if count > MAX_VALUES as f64 {
            return spec(format!(
                "--from {} --to {} --step {} gives {count} values; the limit is {MAX_VALUES}",
                self.from, self.to, self.step
            ));
        }
        Ok((0..count as usize)
            .map(|i| tidy(self.from + i as f64 * self.step))
            .collect())
    }

    /// One validated configuration per value: `base` with the parameter set to it. Every
    /// value is checked before anything runs (rho = 1 is an error here, not after an hour).
    pub fn configs(&self, base: &Config) -> Result<Vec<(f64, Config)>, ExperimentError> {
        configs_of(&self.param, &self.values()?, base)
    }
}

/// One validated configuration per value of the numeric parameter `name`.
pub fn configs_of(
    name: &str,
    values: &[f64],
    base: &Config,
) -> Result<Vec<(f64, Config)>, ExperimentError> {
    let param = registry::numbers()
        .find(|p| p.name == name)
        .ok_or_else(|| {
            ExperimentError::Spec(format!(
                "--param {name}: not a numeric parameter (expected one of: {})",
                numeric_params().join(", ")
            ))
        })?;
    values
        .iter()
        .map(|&v| {
            let mut config = base.clone();
            config
                .set_value(param.name, Value::Float(v))
                .map_err(|e| ExperimentError::Spec(format!("--param {name} at {v}: {e}")))?;
            Ok((v, config))
        })
        .collect()
}

/// Rounds to 12 significant digits, removing the noise of repeated float addition.
fn tidy(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// One value of the sweep and its runs' summary.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    pub value: f64,
    /// What ran for this value.
    pub config: Config,
    pub stats: TrialStats,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    pub param: String,
    pub runs: usize,
    pub seed: u64,
    pub rows: Vec<SweepRow>,
    pub optimum: Optimum,
    pub interrupted: bool,
}

/// Runs the sweep: every value gets the same seeds `seed, seed + 1, …`, so the rows differ
/// only by the parameter. All (value, run) pairs share one parallel pool.
pub fn sweep(
    problem: &Problem,
    base: &Config,
    spec: &SweepSpec,
    seed: u64,
    runs: usize,
    control: Control<'_>,
) -> Result<Sweep, ExperimentError> {
    sweep_with(problem, base, spec, seed, runs, &mut |arms, keep| {
        run_batch(arms, keep, control)
    })
}

/// [`sweep`] with its batch run by `run` (a shard's slice, or the shards' runs merged).
pub fn sweep_with(
    problem: &Problem,
    base: &Config,
    spec: &SweepSpec,
    seed: u64,
    runs: usize,
    run: &mut Runner<'_>,
) -> Result<Sweep, ExperimentError> {
    sweep_values_with(problem, base, &spec.param, &spec.values()?, seed, runs, run)
}

/// [`sweep_with`] over the given values of `param` (a numeric landscape axis, say).
pub fn sweep_values_with(
    problem: &Problem,
    base: &Config,
    param: &str,
    values: &[f64],
    seed: u64,
    runs: usize,
    run: &mut Runner<'_>,
) -> Result<Sweep, ExperimentError> {
    let configs = configs_of(param, values, base)?;
    let arms: Vec<Arm<'_>> = configs
        .iter()
        .map(|(_, config)| Arm::new(problem, config.clone(), seed, runs))
        .collect();
    let results = run(&arms, Keep::default())?;
    let interrupted = results.iter().any(|r| r.interrupted);
    let rows = configs
        .into_iter()
        .zip(results)
        .map(|((value, config), done)| SweepRow {
            value,
            config,
            stats: TrialStats::of(&done.outcomes),
        })
        .collect();
    Ok(Sweep {
        param: param.to_string(),
        runs,
        seed,
        rows,
        optimum: Optimum::of(problem, base.params.diagonal),
        interrupted,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};

    fn spec(param: &str, from: f64, to: f64, step: f64) -> SweepSpec {
        SweepSpec {
            param: param.into(),
            from,
            to,
            step,
        }
    }

    #[test]
    fn awkward_float_steps_give_one_value_each() {
        let v = spec("rho", 0.1, 0.9, 0.1).values().unwrap();
        assert_eq!(v, vec![0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]);
        assert_eq!(spec("a", 1.0, 9.0, 1.0).values().unwrap().len(), 9);
        assert_eq!(spec("q", 0.0, 1.0, 0.01).values().unwrap().len(), 101);
        assert_eq!(spec("q", 0.0, 0.3, 0.1).values().unwrap().len(), 4);
        assert_eq!(spec("a", 1.0, 1.0, 0.5).values().unwrap(), vec![1.0]);
        assert_eq!(
            spec("a", 1.0, 2.2, 0.5).values().unwrap(),
            vec![1.0, 1.5, 2.0]
        );
        assert_eq!(
            spec("a", 3.0, 1.0, -1.0).values().unwrap(),
            vec![3.0, 2.0, 1.0]
        );
    }

    #[test]
    fn bad_ranges_and_values_fail_before_running() {
        assert!(spec("a", 1.0, 2.0, 0.0).values().is_err());
        assert!(spec("a", 2.0, 1.0, 1.0).values().is_err());
        assert!(spec("a", 0.0, 1e9, 1e-3).values().is_err());
        assert!(spec("a", f64::NAN, 1.0, 1.0).values().is_err());
        let base = small("msaaco");
        let e = spec("rho", 0.5, 1.0, 0.25).configs(&base).unwrap_err();
        assert_eq!(
            e.to_string(),
            "--param rho at 1: rho = 1: must be in (0, 1)"
        );
        let e = spec("direction_guidance", 0.0, 1.0, 1.0)
            .configs(&base)
            .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("--param direction_guidance: not a numeric")
        );
        assert!(spec("ants", 5.0, 6.0, 0.5).configs(&base).is_err());
    }

    #[test]
    fn integer_params_are_set_as_whole_numbers() {
        let configs = spec("ants", 5.0, 15.0, 5.0).configs(&small("aco")).unwrap();
        let ants: Vec<usize> = configs.iter().map(|(_, c)| c.params.ants).collect();
        assert_eq!(ants, vec![5, 10, 15]);
    }

    #[test]
    fn sweep_emits_exactly_one_row_per_value() {
        let s = sweep(
            &paper20(),
            &small("msaaco"),
            &spec("rho", 0.1, 0.9, 0.1),
            3,
            2,
            crate::experiment::Control::none(),
        )
        .unwrap();
        let values: Vec<f64> = s.rows.iter().map(|r| r.value).collect();
        assert_eq!(values.len(), 9);
        assert_eq!(values[2], 0.3);
        assert!(s.rows.iter().all(|r| r.stats.runs == 2));
        assert!(!s.interrupted);
    }
}

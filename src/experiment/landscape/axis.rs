//! One axis of a landscape: a registry parameter and the values it takes, from the
//! command line (`rho=0.1:0.9:0.1`, `dead_end=die,backtrack`, `a`) or around a live value
//! (the workbench). Names, ranges, steps and tuning domains all come from the registry.

use crate::colony::Config;
use crate::colony::registry::{self, Domain, Kind, ParamSpec, Scale, Value};
use crate::experiment::ExperimentError;
use crate::experiment::sweep::{MAX_VALUES, SweepSpec};

/// How many values `NAME` alone takes along a number's tuning domain.
pub const DEFAULT_STEPS: usize = 7;

/// A parameter and its values, in the order given (the first is the axis's origin).
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub param: &'static ParamSpec,
    pub values: Vec<Value>,
}

fn spec(message: String) -> ExperimentError {
    ExperimentError::Spec(message)
}

impl Axis {
    /// Reads one `--param`:
    /// - `NAME=FROM:TO:STEP`: numbers from FROM to TO inclusive (as `--from/--to/--step`);
    /// - `NAME=FROM:TO`: the same with the registry's step for NAME (its arrow-key step);
    /// - `NAME=V1,V2,…`: these values (numbers, `true`/`false`, option names);
    /// - `NAME`: every value of a switch or an option, or [`DEFAULT_STEPS`] values
    ///   spanning a number's tuning domain.
    ///
    /// Every value is checked against the registry before anything runs.
    pub fn parse(text: &str) -> Result<Axis, ExperimentError> {
        let (name, values) = match text.split_once('=') {
            Some((n, v)) => (n.trim(), Some(v.trim())),
            None => (text.trim(), None),
        };
        let param = registry::find(name).ok_or_else(|| {
            spec(format!(
                "--param {text}: unknown parameter {name:?} (expected one of: {})",
                registry::NAMES.join(", ")
            ))
        })?;
        let axis = match values {
            None => Axis::spanning(param, DEFAULT_STEPS)
                .map_err(|e| spec(format!("--param {text}: {e}")))?,
            Some(v) if v.contains(':') => Axis::range(param, text, v)?,
            Some(v) => Axis::list(param, text, v)?,
        };
        axis.check_distinct(text)?;
        Ok(axis)
    }

    /// `FROM:TO[:STEP]` of a number.
    fn range(param: &'static ParamSpec, text: &str, v: &str) -> Result<Axis, ExperimentError> {
        if !param.is_number() {
            return Err(spec(format!(
                "--param {text}: {} is not a number; list its values ({})",
                param.name,
                param.range_text()
            )));
        }
        let parts: Vec<&str> = v.split(':').map(str::trim).collect();
        let number = |s: &str| {
            s.parse::<f64>()
                .map_err(|_| spec(format!("--param {text}: {s:?} is not a number")))
        };
        let (from, to, step) = match parts.as_slice() {
            [from, to] => (
                number(from)?,
                number(to)?,
                param.step.unwrap_or(1.0)
                    * if number(to)? < number(from)? {
                        -1.0
                    } else {
                        1.0
                    },
            ),
            [from, to, step] => (number(from)?, number(to)?, number(step)?),
            _ => {
                return Err(spec(format!(
                    "--param {text}: expected {}=FROM:TO or {}=FROM:TO:STEP",
                    param.name, param.name
                )));
            }
        };
        let numbers = SweepSpec {
            param: param.name.into(),
            from,
            to,
            step,
        }
        .values()
        .map_err(|e| spec(format!("--param {text}: {e}")))?;
        Axis::of_numbers(param, text, &numbers)
    }

    /// `V1,V2,…`: each value parsed as the registry reads it.
    fn list(param: &'static ParamSpec, text: &str, v: &str) -> Result<Axis, ExperimentError> {
        let values = v
            .split(',')
            .map(|item| {
                let value = param
                    .parse(item)
                    .map_err(|e| spec(format!("--param {text}: {e}")))?;
                param
                    .check(value)
                    .map_err(|e| spec(format!("--param {text}: {e}")))
            })
            .collect::<Result<Vec<Value>, _>>()?;
        if values.len() > MAX_VALUES {
            return Err(spec(format!(
                "--param {text}: {} values; the limit is {MAX_VALUES}",
                values.len()
            )));
        }
        Ok(Axis { param, values })
    }

    /// Numbers checked against the parameter's kind and range (whole numbers for M, K).
    fn of_numbers(
        param: &'static ParamSpec,
        text: &str,
        numbers: &[f64],
    ) -> Result<Axis, ExperimentError> {
        let values = numbers
            .iter()
            .map(|&v| {
                param
                    .check(Value::Float(v))
                    .map_err(|e| spec(format!("--param {text} at {v}: {e}")))
            })
            .collect::<Result<Vec<Value>, _>>()?;
        Ok(Axis { param, values })
    }

    /// Every value of a switch or option; `steps` numbers evenly spread over a number's
    /// tuning domain (on its log scale for Q and z), rounded to 3 significant digits.
    /// M, K and the diagonal rule have no tuning domain: their values must be given.
    pub fn spanning(param: &'static ParamSpec, steps: usize) -> Result<Axis, String> {
        if !param.is_number() {
            return Ok(Axis {
                param,
                values: param.choices(),
            });
        }
        let Some(Domain::Numeric {
            lo,
            hi,
            scale,
            integer,
        }) = param.domain()
        else {
            return Err(format!(
                "{} has no tuning domain: give its values ({}=FROM:TO:STEP or a list)",
                param.name, param.name
            ));
        };
        let steps = steps.max(2);
        let at = |t: f64| match scale {
            Scale::Linear => lo + t * (hi - lo),
            Scale::Log => (lo.ln() + t * (hi.ln() - lo.ln())).exp(),
        };
        let mut values: Vec<Value> = Vec::new();
        for i in 0..steps {
            let v = significant(at(i as f64 / (steps - 1) as f64), 3);
            let v = if integer { v.round() } else { v };
            let value = param.check(Value::Float(v)).map_err(|e| e.to_string())?;
            if !values.contains(&value) {
                values.push(value);
            }
        }
        Ok(Axis { param, values })
    }

    /// `steps` values around the value in `config`, the registry's step apart, moved to
    /// stay inside the tuning domain (or the valid range when there is none); every value
    /// of a switch or option. For the workbench's landscape around the live settings.
    pub fn around(param: &'static ParamSpec, config: &Config, steps: usize) -> Axis {
        if !param.is_number() {
            return Axis {
                param,
                values: param.choices(),
            };
        }
        let live = param.get(config).as_f64().unwrap_or(0.0);
        let step = param.step.unwrap_or(1.0);
        let (lo, hi) = match (param.domain(), param.kind) {
            (Some(Domain::Numeric { lo, hi, .. }), _) => (lo.min(live), hi.max(live)),
            (_, Kind::Int { min, max }) => (min as f64, max as f64),
            _ => (live, live + step * steps as f64),
        };
        let steps = steps.max(1);
        // The live value stays a point of the grid: the window moves along its lattice
        // (live ± whole steps), as far as the domain lets it, so the landscape shows where
        // B is and Enter on a cell changes nothing but what the cell says.
        let fit = |room: f64| ((room / step) + 1e-9).floor().max(0.0) as usize;
        let (below, above) = (fit(live - lo), fit(hi - live));
        let wanted_below = (steps / 2).max((steps - 1).saturating_sub(above));
        let first = live - step * wanted_below.min(below) as f64;
        let mut values: Vec<Value> = Vec::new();
        for i in 0..steps {
            let v = ((first + step * i as f64) * 1e9).round() / 1e9;
            if v > hi + 1e-9 {
                break;
            }
            if let Ok(value) = param.check(Value::Float(v))
                && !values.contains(&value)
            {
                values.push(value);
            }
        }
        Axis { param, values }
    }

    /// Refuses a value given twice (two cells that are one).
    fn check_distinct(&self, text: &str) -> Result<(), ExperimentError> {
        for (i, v) in self.values.iter().enumerate() {
            if self.values[..i].contains(v) {
                return Err(spec(format!("--param {text}: {v} is given twice")));
            }
        }
        if self.values.is_empty() {
            return Err(spec(format!("--param {text}: no values")));
        }
        Ok(())
    }

    pub fn name(&self) -> &'static str {
        self.param.name
    }

    /// The values as numbers, when the parameter is one.
    pub fn numbers(&self) -> Option<Vec<f64>> {
        self.values.iter().map(|v| v.as_f64()).collect()
    }

    /// Where the value of `config` lies on the axis (numbers within 1e-9), if it does.
    pub fn index_of(&self, config: &Config) -> Option<usize> {
        let value = self.param.get(config);
        self.values
            .iter()
            .position(|&v| match (v.as_f64(), value.as_f64()) {
                (Some(a), Some(b)) => (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                _ => v == value,
            })
    }

    /// How figures and tables name the axis: the paper's symbol and the name (`ρ (rho)`).
    pub fn label(&self) -> String {
        let p = self.param;
        if p.symbol.is_empty() || p.symbol == p.name || !p.is_number() {
            p.name.to_string()
        } else {
            format!("{} ({})", p.symbol, p.name)
        }
    }
}

/// `v` rounded to `digits` significant digits (0 stays 0).
fn significant(v: f64, digits: i32) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let magnitude = v.abs().log10().floor() as i32;
    let scale = 10f64.powi(digits - 1 - magnitude);
    let rounded = (v * scale).round() / scale;
    format!("{rounded:.11e}").parse().unwrap_or(rounded)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values(text: &str) -> Vec<String> {
        Axis::parse(text)
            .unwrap()
            .values
            .iter()
            .map(|v| v.to_string())
            .collect()
    }

    #[test]
    fn ranges_lists_and_bare_names_read_as_the_registry_says() {
        assert_eq!(values("rho=0.1:0.3:0.1"), ["0.1", "0.2", "0.3"]);
        assert_eq!(
            values("a=1:2"),
            ["1", "1.5", "2"],
            "a's registry step is 0.5"
        );
        assert_eq!(values("ants=10:20:5"), ["10", "15", "20"]);
        assert!(matches!(
            Axis::parse("ants=10:20:5").unwrap().values[0],
            Value::Int(10)
        ));
        assert_eq!(values("dead_end=die,backtrack"), ["die", "backtrack"]);
        assert_eq!(values("dead_end"), ["die", "backtrack"]);
        assert_eq!(values("direction_guidance"), ["false", "true"]);
        assert_eq!(values("deposit=best_so_far,all"), ["best-so-far", "all"]);
        assert_eq!(values("a=0,2.5,9"), ["0", "2.5", "9"]);
        // a's tuning domain is 0..9; rho's 0.05..0.95; Q's 0.1..100 on a log scale.
        assert_eq!(values("a"), ["0", "1.5", "3", "4.5", "6", "7.5", "9"]);
        assert_eq!(values("rho").first().map(String::as_str), Some("0.05"));
        assert_eq!(
            values("q"),
            ["0.1", "0.316", "1", "3.16", "10", "31.6", "100"]
        );
    }

    #[test]
    fn bad_axes_name_the_flag_and_the_reason() {
        let e = |t: &str| Axis::parse(t).unwrap_err().to_string();
        assert!(e("rhoo=0:1:0.1").starts_with("--param rhoo=0:1:0.1: unknown parameter"));
        assert_eq!(
            e("rho=0.5:1:0.25"),
            "--param rho=0.5:1:0.25 at 1: rho = 1: must be in (0, 1)"
        );
        assert!(
            e("dead_end=die,jump").contains("unknown value \"jump\""),
            "{}",
            e("dead_end=die,jump")
        );
        assert!(e("dead_end=die:backtrack").contains("not a number"));
        assert!(e("a=1,1").ends_with("1 is given twice"));
        assert!(e("ants").contains("no tuning domain"));
        assert!(e("a=1:x:1").contains("\"x\" is not a number"));
        assert!(
            e("ants=5:6:0.5").contains("whole numbers"),
            "{}",
            e("ants=5:6:0.5")
        );
    }

    #[test]
    fn around_a_live_value_stays_inside_the_tuning_domain() {
        let mut c = Config::default();
        let rho = registry::find("rho").unwrap();
        c.params.rho = 0.2;
        let show = |a: Axis| a.values.iter().map(|v| v.to_string()).collect::<Vec<_>>();
        assert_eq!(
            show(Axis::around(rho, &c, 7)),
            ["0.05", "0.1", "0.15", "0.2", "0.25", "0.3", "0.35"],
            "0.05 is the domain's end: the window moves up"
        );
        // The live value off the domain's lattice stays on the grid.
        let q = registry::find("q").unwrap();
        c.params.q = 1.0;
        let a = Axis::around(q, &c, 7);
        assert_eq!(a.values.len(), 7, "{:?}", show(a.clone()));
        assert!(a.index_of(&c).is_some(), "{:?}", show(a));
        c.params.rho = 0.5;
        let a = Axis::around(rho, &c, 5);
        assert_eq!(show(a.clone()), ["0.4", "0.45", "0.5", "0.55", "0.6"]);
        assert_eq!(a.index_of(&c), Some(2));
        let ants = registry::find("ants").unwrap();
        assert_eq!(
            show(Axis::around(ants, &Config::default(), 3)),
            ["45", "50", "55"]
        );
        let dead = registry::find("dead_end").unwrap();
        assert_eq!(Axis::around(dead, &c, 7).values.len(), 2);
    }
}

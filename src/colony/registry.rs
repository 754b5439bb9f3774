//! The parameter registry: one table ([`PARAMS`]) of every name a preset, `--set`, the
//! workbench's panel, `sweep --param` and `tune --params` accept — the numbers of SPEC 6,
//! the strategy switches and the options — with the paper's symbol and equation, a one-line
//! meaning, the valid range (open or closed ends), the arrow-key step, when a change takes
//! effect, when it matters at all ([`Condition`]) and how the tuner may draw it.
//! Everything else reads it: [`Config::set`] and [`Config::validate`], the preset checks,
//! the sweep and tune search spaces, the panel, the parameter table of docs/parameters.md.
//!
//! Values are typed ([`Value`]): a key press steps a [`Value`] and writes it into the
//! [`Config`] without going through text; text is parsed once, at the edge (`--set`, a
//! typed value, a sweep flag).

use super::params::{
    BestTiebreak, Config, DeadEnd, Deposit, EtaDistance, GuidanceReference, GuidanceRule,
    ParamError, Q0Schedule, StartDistance,
};
use crate::grid::Diagonal;
use serde::Serialize;
use std::fmt;
use thiserror::Error;

/// Largest colony the engine accepts (M), so a typo cannot exhaust memory.
pub const MAX_ANTS: usize = 10_000;
/// Largest number of iterations (K).
pub const MAX_ITERATIONS: usize = 100_000;

/// A `name=value` assignment that could not be applied. It lives beside the table of names
/// it is checked against, so that [`super::params`] (the types) needs nothing from here.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum SetError {
    #[error("unknown parameter {0:?} (expected one of: {names})", names = NAMES.join(", "))]
    Unknown(String),
    #[error("{name}: {message}")]
    BadValue { name: String, message: String },
    #[error(transparent)]
    Range(#[from] ParamError),
}

/// A parameter's value, typed by its [`Kind`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    /// A whole number (M, K).
    Int(usize),
    Float(f64),
    /// A strategy switch.
    Bool(bool),
    /// An option, by its command-line name (`best-so-far`).
    Choice(&'static str),
}

impl Value {
    /// The value as a number (whole numbers too); `None` for switches and options.
    pub fn as_f64(self) -> Option<f64> {
        match self {
            Value::Int(v) => Some(v as f64),
            Value::Float(v) => Some(v),
            Value::Bool(_) | Value::Choice(_) => None,
        }
    }
}

impl fmt::Display for Value {
    /// Numbers in their shortest exact form (`0.2`, `1`), switches as `true`/`false`,
    /// options by name: the text `--set` reads back to the same value.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Int(v) => write!(f, "{v}"),
            Value::Float(v) => write!(f, "{v}"),
            Value::Bool(v) => write!(f, "{v}"),
            Value::Choice(v) => f.write_str(v),
        }
    }
}

/// One end of a numeric range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum End {
    /// The end value is allowed.
    Closed(f64),
    /// Values up to, not including, the end.
    Open(f64),
    /// No limit on this side.
    Unbounded,
}

/// The values a floating-point parameter may take (finite numbers only, always).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub lo: End,
    pub hi: End,
}

impl Range {
    pub fn contains(&self, v: f64) -> bool {
        let lo = match self.lo {
            End::Closed(a) => v >= a,
            End::Open(a) => v > a,
            End::Unbounded => true,
        };
        let hi = match self.hi {
            End::Closed(b) => v <= b,
            End::Open(b) => v < b,
            End::Unbounded => true,
        };
        v.is_finite() && lo && hi
    }

    /// Interval notation: `(0, 1)`, `[0, 50]`, `[1, ∞)`.
    pub fn text(&self) -> String {
        let lo = match self.lo {
            End::Closed(a) => format!("[{a}"),
            End::Open(a) => format!("({a}"),
            End::Unbounded => "(−∞".into(),
        };
        let hi = match self.hi {
            End::Closed(b) => format!("{b}]"),
            End::Open(b) => format!("{b})"),
            End::Unbounded => "∞)".into(),
        };
        format!("{lo}, {hi}")
    }

    /// What an error says about the range: `must be ≥ 0`, `must be in (0, 1)`.
    fn rule(&self) -> String {
        match (self.lo, self.hi) {
            (End::Closed(a), End::Unbounded) => format!("must be ≥ {a}"),
            (End::Open(a), End::Unbounded) => format!("must be > {a}"),
            _ => format!("must be in {}", self.text()),
        }
    }
}

/// What values a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A whole number in `min..=max`.
    Int { min: usize, max: usize },
    /// A finite number in the range.
    Float(Range),
    /// A strategy switch: on or off.
    Switch,
    /// One of these names (command-line spelling; RON uses `_` for `-`).
    Choice(&'static [&'static str]),
}

/// When a change made while the colony runs takes effect (SPEC 3 "Live parameters").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// From the next ant move, nothing reset.
    Live,
    /// From the next iteration (M and K).
    NextIteration,
    /// The run restarts with the same seed (switches, options, the diagonal rule).
    Restart,
}

/// Which part of a preset file holds the name (`params: (...)` or `strategies: (...)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Section {
    Params,
    Strategies,
}

impl Section {
    pub fn name(self) -> &'static str {
        match self {
            Section::Params => "params",
            Section::Strategies => "strategies",
        }
    }
}

/// A parameter matters only when another one has a given value (irace's conditional
/// parameters): Eq. 6–7's weights only with `adaptive_heuristic`, and so on. The engine
/// reads an inactive parameter nowhere, so a tuner need not spend runs on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Condition {
    pub param: &'static str,
    pub equals: Value,
}

impl Condition {
    pub fn holds(&self, config: &Config) -> bool {
        find(self.param).is_some_and(|p| p.get(config) == self.equals)
    }
}

/// How the tuner draws a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// Uniform between the ends.
    Linear,
    /// Uniform in the logarithm (for values spanning decades: Q, z).
    Log,
}

/// Whether and how `tune` may vary a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tune {
    /// Not tuned: M and K only buy more runs, `diagonal` changes the problem itself.
    No,
    /// A number drawn from `lo..=hi` (inside the valid range) on `scale`.
    Numeric { lo: f64, hi: f64, scale: Scale },
    /// A switch or option: any of its values.
    Categorical,
}

/// The tuner's search domain of one parameter (see [`ParamSpec::domain`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Domain {
    /// `integer`: round draws to whole numbers.
    Numeric {
        lo: f64,
        hi: f64,
        scale: Scale,
        integer: bool,
    },
    Categorical(Vec<Value>),
}

/// Typed access to one field of a [`Config`].
#[derive(Clone, Copy)]
struct Access {
    get: fn(&Config) -> Value,
    /// Writes a value already checked against the spec's kind.
    put: fn(&mut Config, Value),
}

/// Everything known about one name of the registry.
#[derive(Clone, Copy)]
pub struct ParamSpec {
    /// The SPEC 6 name (preset field, `--set`, panel).
    pub name: &'static str,
    /// The paper's symbol (`ρ`, `w_hmax`), or a short label for switches and options.
    pub symbol: &'static str,
    /// Where the paper or SPEC defines it (`Eq. 4`, `3.1`).
    pub equation: &'static str,
    /// One line: what it does.
    pub meaning: &'static str,
    pub section: Section,
    pub kind: Kind,
    /// The step of the panel's `←`/`→` (numbers only).
    pub step: Option<f64>,
    pub effect: Effect,
    /// When it matters; `None`: always.
    pub condition: Option<Condition>,
    pub tune: Tune,
    access: Access,
}

impl fmt::Debug for ParamSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ParamSpec")
            .field("name", &self.name)
            .finish()
    }
}

impl PartialEq for ParamSpec {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl ParamSpec {
    /// The value in `config`.
    pub fn get(&self, config: &Config) -> Value {
        (self.access.get)(config)
    }

    /// The default (the msaaco preset's value, SPEC 4).
    pub fn default_value(&self) -> Value {
        self.get(&Config::default())
    }

    pub fn is_number(&self) -> bool {
        matches!(self.kind, Kind::Int { .. } | Kind::Float(_))
    }

    pub fn is_switch(&self) -> bool {
        self.kind == Kind::Switch
    }

    /// The values of a switch (`false`, `true`) or an option, in the order `←`/`→` cycles
    /// them; empty for numbers.
    pub fn choices(&self) -> Vec<Value> {
        match self.kind {
            Kind::Switch => vec![Value::Bool(false), Value::Bool(true)],
            Kind::Choice(names) => names.iter().map(|&n| Value::Choice(n)).collect(),
            Kind::Int { .. } | Kind::Float(_) => Vec::new(),
        }
    }

    /// Reads `text` as a value of this kind (whole number, number, `true`/`on`/`yes`/`1`
    /// or `false`/`off`/`no`/`0`, an option name with `-` or `_`); the range is checked by
    /// [`ParamSpec::check`].
    pub fn parse(&self, text: &str) -> Result<Value, SetError> {
        let text = text.trim();
        let bad = |message: String| SetError::BadValue {
            name: self.name.to_string(),
            message,
        };
        match self.kind {
            Kind::Int { .. } => text
                .parse()
                .map(Value::Int)
                .map_err(|_| bad(format!("expected a whole number, got {text:?}"))),
            Kind::Float(_) => text
                .parse()
                .map(Value::Float)
                .map_err(|_| bad(format!("expected a number, got {text:?}"))),
            Kind::Switch => match text {
                "true" | "on" | "yes" | "1" => Ok(Value::Bool(true)),
                "false" | "off" | "no" | "0" => Ok(Value::Bool(false)),
                _ => Err(bad(format!("expected true or false, got {text:?}"))),
            },
            Kind::Choice(names) => {
                let norm = text.replace('_', "-");
                names
                    .iter()
                    .find(|&&n| n == norm)
                    .map(|&n| Value::Choice(n))
                    .ok_or_else(|| {
                        bad(format!(
                            "unknown value {text:?} (expected {})",
                            names.join(", ")
                        ))
                    })
            }
        }
    }

    /// Checks one value against the kind and range (a whole-numbered float is accepted for
    /// a whole-number parameter, as a sweep produces); returns it in the kind's type.
    pub fn check(&self, value: Value) -> Result<Value, SetError> {
        let out_of_range = |allowed: String| {
            SetError::Range(ParamError {
                field: self.name,
                value: value.to_string(),
                allowed,
            })
        };
        let wrong = || SetError::BadValue {
            name: self.name.to_string(),
            message: format!("{value} is not a value of this parameter"),
        };
        match (self.kind, value) {
            (Kind::Int { min, max }, Value::Int(v)) => {
                if (min..=max).contains(&v) {
                    Ok(value)
                } else {
                    Err(out_of_range(format!("must be between {min} and {max}")))
                }
            }
            (Kind::Int { .. }, Value::Float(v)) => {
                if v.fract() == 0.0 && v >= 0.0 && v <= usize::MAX as f64 {
                    self.check(Value::Int(v as usize))
                } else {
                    Err(SetError::BadValue {
                        name: self.name.to_string(),
                        message: format!("takes whole numbers, not {v}"),
                    })
                }
            }
            (Kind::Float(range), Value::Float(v)) => {
                if !v.is_finite() {
                    Err(out_of_range("must be a finite number".into()))
                } else if range.contains(v) {
                    Ok(value)
                } else {
                    Err(out_of_range(range.rule()))
                }
            }
            (Kind::Float(_), Value::Int(v)) => self.check(Value::Float(v as f64)),
            (Kind::Switch, Value::Bool(_)) => Ok(value),
            (Kind::Choice(names), Value::Choice(n)) if names.contains(&n) => Ok(value),
            _ => Err(wrong()),
        }
    }

    /// The value one arrow press away from the one in `config`: ± the step for numbers
    /// (float noise rounded off; a closed end is reached rather than stepped over, and a
    /// step past it returns the refused value so the reason can be shown), the previous or
    /// next value for options, the other state for switches.
    pub fn stepped(&self, config: &Config, dir: i32) -> Value {
        let current = self.get(config);
        let choices = self.choices();
        if !choices.is_empty() {
            let i = choices.iter().position(|&c| c == current).unwrap_or(0) as i32;
            let n = choices.len() as i32;
            return choices[(i + dir).rem_euclid(n) as usize];
        }
        let step = self.step.unwrap_or(1.0) * dir as f64;
        match (self.kind, current) {
            (Kind::Int { min, max }, Value::Int(v)) => {
                let next = v as f64 + step;
                if (min as f64..=max as f64).contains(&next) {
                    Value::Int(next as usize)
                } else if v > min && next < min as f64 {
                    Value::Int(min)
                } else if v < max && next > max as f64 {
                    Value::Int(max)
                } else {
                    // Past an end: a value `check` refuses, with the reason.
                    Value::Float(next.round())
                }
            }
            (Kind::Float(range), Value::Float(v)) => {
                let next = ((v + step) * 1e9).round() / 1e9;
                match (range.lo, range.hi) {
                    (End::Closed(a), _) if v > a && next < a => Value::Float(a),
                    (_, End::Closed(b)) if v < b && next > b => Value::Float(b),
                    _ => Value::Float(next),
                }
            }
            _ => current,
        }
    }

    /// The range as the panel shows it: `(0, 1)`, `[1, 10000]`, `on/off`, `both / either`.
    pub fn range_text(&self) -> String {
        match self.kind {
            Kind::Int { min, max } => format!("[{min}, {max}]"),
            Kind::Float(r) => r.text(),
            Kind::Switch => "on/off".into(),
            Kind::Choice(names) => names.join(" / "),
        }
    }

    /// True when the value in `a` and `b` differs (the panel's "changed from the preset").
    pub fn differs(&self, a: &Config, b: &Config) -> bool {
        self.get(a) != self.get(b)
    }

    /// True when the parameter matters in `config` (its [`Condition`] holds).
    pub fn is_active(&self, config: &Config) -> bool {
        self.condition.is_none_or(|c| c.holds(config))
    }

    /// The tuner's domain, if `tune` may vary it.
    pub fn domain(&self) -> Option<Domain> {
        match self.tune {
            Tune::No => None,
            Tune::Numeric { lo, hi, scale } => Some(Domain::Numeric {
                lo,
                hi,
                scale,
                integer: matches!(self.kind, Kind::Int { .. }),
            }),
            Tune::Categorical => Some(Domain::Categorical(self.choices())),
        }
    }

    /// Writes `value` into `config` after checking it against this parameter alone (use
    /// [`Config::set_value`] to also check the constraints between parameters, or
    /// [`Config::validate`] after several `put`s, as a sampler does).
    pub fn put(&self, config: &mut Config, value: Value) -> Result<(), SetError> {
        let value = self.check(value)?;
        (self.access.put)(config, value);
        Ok(())
    }
}

/// A combination that is never valid: `lower` above `upper` (w_hmin > w_hmax, Eq. 7).
/// Validation refuses it and a tuner must never sample it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Forbidden {
    pub lower: &'static str,
    pub upper: &'static str,
}

impl Forbidden {
    /// True when `config` holds the forbidden combination.
    pub fn violated(&self, config: &Config) -> bool {
        match (number(config, self.lower), number(config, self.upper)) {
            (Some(lo), Some(hi)) => lo > hi,
            _ => false,
        }
    }

    /// `w_hmin > w_hmax`.
    pub fn text(&self) -> String {
        format!("{} > {}", self.lower, self.upper)
    }

    fn error(&self, config: &Config) -> ParamError {
        let show = |n: &str| {
            find(n)
                .map(|p| p.get(config).to_string())
                .unwrap_or_default()
        };
        ParamError {
            field: self.lower,
            value: show(self.lower),
            allowed: format!("must be ≤ {} ({})", self.upper, show(self.upper)),
        }
    }
}

fn number(config: &Config, name: &str) -> Option<f64> {
    find(name).and_then(|p| p.get(config).as_f64())
}

/// Every forbidden combination.
pub const FORBIDDEN: &[Forbidden] = &[Forbidden {
    lower: "w_hmin",
    upper: "w_hmax",
}];

/// The option enums, so one accessor serves them all.
trait Choice: Copy + 'static {
    fn all() -> &'static [Self];
    fn name(self) -> &'static str;
}

macro_rules! choices {
    ($($t:ty),+) => {$(
        impl Choice for $t {
            fn all() -> &'static [Self] {
                <$t>::ALL
            }
            fn name(self) -> &'static str {
                <$t>::name(self)
            }
        }
    )+};
}

choices!(
    GuidanceRule,
    GuidanceReference,
    StartDistance,
    Q0Schedule,
    Deposit,
    DeadEnd,
    BestTiebreak,
    EtaDistance
);

impl Choice for Diagonal {
    fn all() -> &'static [Self] {
        &Diagonal::ALL
    }
    fn name(self) -> &'static str {
        Diagonal::name(self)
    }
}

/// The variant of `T` called `name` (a name `check` has accepted).
fn pick<T: Choice>(value: Value) -> Option<T> {
    match value {
        Value::Choice(n) => T::all().iter().copied().find(|v| v.name() == n),
        _ => None,
    }
}

macro_rules! access {
    (int $sec:ident . $f:ident) => {
        Access {
            get: |c| Value::Int(c.$sec.$f),
            put: |c, v| {
                if let Value::Int(x) = v {
                    c.$sec.$f = x
                }
            },
        }
    };
    (float $sec:ident . $f:ident) => {
        Access {
            get: |c| Value::Float(c.$sec.$f),
            put: |c, v| {
                if let Value::Float(x) = v {
                    c.$sec.$f = x
                }
            },
        }
    };
    (switch $sec:ident . $f:ident) => {
        Access {
            get: |c| Value::Bool(c.$sec.$f),
            put: |c, v| {
                if let Value::Bool(x) = v {
                    c.$sec.$f = x
                }
            },
        }
    };
    (choice $sec:ident . $f:ident) => {
        Access {
            get: |c| Value::Choice(c.$sec.$f.name()),
            put: |c, v| {
                if let Some(x) = pick(v) {
                    c.$sec.$f = x
                }
            },
        }
    };
}

const fn closed(lo: f64, hi: f64) -> Kind {
    Kind::Float(Range {
        lo: End::Closed(lo),
        hi: End::Closed(hi),
    })
}

const fn at_least(lo: f64) -> Kind {
    Kind::Float(Range {
        lo: End::Closed(lo),
        hi: End::Unbounded,
    })
}

const fn linear(lo: f64, hi: f64) -> Tune {
    Tune::Numeric {
        lo,
        hi,
        scale: Scale::Linear,
    }
}

const fn when(param: &'static str) -> Option<Condition> {
    Some(Condition {
        param,
        equals: Value::Bool(true),
    })
}

const ADAPTIVE: Option<Condition> = when("adaptive_heuristic");
/// Eq. 3's η is read only where Eq. 6's η' does not replace it.
const NOT_ADAPTIVE: Option<Condition> = Some(Condition {
    param: "adaptive_heuristic",
    equals: Value::Bool(false),
});
const DETERMINISTIC: Option<Condition> = when("deterministic_transition");
const GUIDANCE: Option<Condition> = when("direction_guidance");

/// The fields every number shares; each entry of [`PARAMS`] overrides the rest.
const NUMBER: ParamSpec = ParamSpec {
    name: "",
    symbol: "",
    equation: "",
    meaning: "",
    section: Section::Params,
    kind: Kind::Switch,
    step: None,
    effect: Effect::Live,
    condition: None,
    tune: Tune::No,
    access: Access {
        get: |_| Value::Bool(false),
        put: |_, _| {},
    },
};

/// The fields every switch and option shares: a change restarts the run.
const STRATEGY: ParamSpec = ParamSpec {
    section: Section::Strategies,
    effect: Effect::Restart,
    tune: Tune::Categorical,
    ..NUMBER
};

/// Every name, in SPEC 6 order: the numbers, the diagonal rule, the five switches, the
/// options.
pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "ants",
        symbol: "M",
        equation: "2.2",
        meaning: "ants sent from S in every iteration",
        kind: Kind::Int {
            min: 1,
            max: MAX_ANTS,
        },
        step: Some(5.0),
        effect: Effect::NextIteration,
        access: access!(int params.ants),
        ..NUMBER
    },
    ParamSpec {
        name: "iterations",
        symbol: "K",
        equation: "2.2",
        meaning: "iterations of the run",
        kind: Kind::Int {
            min: 1,
            max: MAX_ITERATIONS,
        },
        step: Some(10.0),
        effect: Effect::NextIteration,
        access: access!(int params.iterations),
        ..NUMBER
    },
    // Exponents above 50 only overflow τ^α·η^β to infinity or zero.
    ParamSpec {
        name: "alpha",
        symbol: "α",
        equation: "Eq. 2",
        meaning: "weight of the pheromone τ in the move probability τ^α·η^β",
        kind: closed(0.0, 50.0),
        step: Some(0.1),
        tune: linear(0.5, 3.0),
        access: access!(float params.alpha),
        ..NUMBER
    },
    ParamSpec {
        name: "beta",
        symbol: "β",
        equation: "Eq. 2",
        meaning: "weight of the heuristic η in the move probability τ^α·η^β",
        kind: closed(0.0, 50.0),
        step: Some(0.5),
        tune: linear(1.0, 15.0),
        access: access!(float params.beta),
        ..NUMBER
    },
    ParamSpec {
        name: "rho",
        symbol: "ρ",
        equation: "Eq. 4",
        meaning: "evaporation: every edge keeps (1 − ρ) of its pheromone each iteration",
        kind: Kind::Float(Range {
            lo: End::Open(0.0),
            hi: End::Open(1.0),
        }),
        step: Some(0.05),
        tune: linear(0.05, 0.95),
        access: access!(float params.rho),
        ..NUMBER
    },
    ParamSpec {
        name: "q",
        symbol: "Q",
        equation: "Eq. 5",
        meaning: "pheromone intensity: a path of length L deposits Q / L on each edge",
        kind: at_least(0.0),
        step: Some(0.5),
        tune: Tune::Numeric {
            lo: 0.1,
            hi: 100.0,
            scale: Scale::Log,
        },
        access: access!(float params.q),
        ..NUMBER
    },
    ParamSpec {
        name: "q0_initial",
        symbol: "q0",
        equation: "Eq. 9–10",
        meaning: "initial chance of taking the best candidate outright (pseudo-random rule)",
        kind: closed(0.0, 1.0),
        step: Some(0.05),
        condition: DETERMINISTIC,
        tune: linear(0.0, 1.0),
        access: access!(float params.q0_initial),
        ..NUMBER
    },
    ParamSpec {
        name: "a",
        symbol: "a",
        equation: "Eq. 6",
        meaning: "turn penalty: weight of c (1 when the step changes direction) in η'",
        kind: at_least(0.0),
        step: Some(0.5),
        condition: ADAPTIVE,
        tune: linear(0.0, 9.0),
        access: access!(float params.a),
        ..NUMBER
    },
    ParamSpec {
        name: "w_hmax",
        symbol: "w_hmax",
        equation: "Eq. 7",
        meaning: "upper bound of H, the weight of the distance to T in η'",
        kind: closed(0.0, 1.0),
        step: Some(0.05),
        condition: ADAPTIVE,
        tune: linear(0.1, 1.0),
        access: access!(float params.w_hmax),
        ..NUMBER
    },
    ParamSpec {
        name: "w_hmin",
        symbol: "w_hmin",
        equation: "Eq. 7",
        meaning: "lower bound of H, the weight of the distance to T in η'",
        kind: closed(0.0, 1.0),
        step: Some(0.05),
        condition: ADAPTIVE,
        tune: linear(0.0, 0.9),
        access: access!(float params.w_hmin),
        ..NUMBER
    },
    ParamSpec {
        name: "k",
        symbol: "k",
        equation: "Eq. 7",
        meaning: "how fast H moves from w_hmax towards w_hmin as T gets near",
        kind: at_least(0.0),
        step: Some(0.1),
        condition: ADAPTIVE,
        tune: linear(0.0, 5.0),
        access: access!(float params.k),
        ..NUMBER
    },
    ParamSpec {
        name: "z",
        symbol: "z",
        equation: "Eq. 13",
        meaning: "pheromone bounds ratio: τ_min = τ_max / z",
        kind: at_least(1.0),
        step: Some(50.0),
        condition: when("pheromone_bounds"),
        tune: Tune::Numeric {
            lo: 10.0,
            hi: 1000.0,
            scale: Scale::Log,
        },
        access: access!(float params.z),
        ..NUMBER
    },
    ParamSpec {
        name: "n",
        symbol: "n",
        equation: "Eq. 10",
        meaning: "where the q0 schedule turns: k0 = n·K",
        kind: closed(0.0, 1.0),
        step: Some(0.05),
        condition: DETERMINISTIC,
        tune: linear(0.1, 1.0),
        access: access!(float params.n),
        ..NUMBER
    },
    ParamSpec {
        name: "diagonal",
        symbol: "diagonal",
        equation: "SPEC 1",
        meaning: "when a diagonal step is allowed, for the colony and every baseline",
        section: Section::Params,
        kind: Kind::Choice(&Diagonal::NAMES),
        // The rule defines the problem (which paths exist), so it is not tuned.
        tune: Tune::No,
        access: access!(choice params.diagonal),
        ..STRATEGY
    },
    ParamSpec {
        name: "direction_guidance",
        symbol: "strategy 1",
        equation: "3.1",
        meaning: "ants choose among the moves towards T when any is free",
        access: access!(switch strategies.direction_guidance),
        ..STRATEGY
    },
    ParamSpec {
        name: "adaptive_heuristic",
        symbol: "strategy 2",
        equation: "Eq. 6–8",
        meaning: "η' weighs the distance from S, the turn and the distance to T",
        access: access!(switch strategies.adaptive_heuristic),
        ..STRATEGY
    },
    ParamSpec {
        name: "deterministic_transition",
        symbol: "strategy 3",
        equation: "Eq. 9–10",
        meaning: "with probability q0 an ant takes its best candidate outright",
        access: access!(switch strategies.deterministic_transition),
        ..STRATEGY
    },
    ParamSpec {
        name: "nonuniform_pheromone",
        symbol: "strategy 4",
        equation: "Eq. 11",
        meaning: "initial pheromone is highest along the straight line S–T",
        access: access!(switch strategies.nonuniform_pheromone),
        ..STRATEGY
    },
    ParamSpec {
        name: "pheromone_bounds",
        symbol: "τ bounds",
        equation: "Eq. 12–13",
        meaning: "clamp every edge to [τ_min, τ_max] after each update",
        access: access!(switch strategies.pheromone_bounds),
        ..STRATEGY
    },
    ParamSpec {
        name: "guidance_rule",
        symbol: "guidance rule",
        equation: "3.1, Alg. 1 l. 39",
        meaning: "guided moves go towards T on both axes (text, Fig. 3) or on either",
        kind: Kind::Choice(GuidanceRule::NAMES),
        condition: GUIDANCE,
        access: access!(choice strategies.guidance_rule),
        ..STRATEGY
    },
    ParamSpec {
        name: "guidance_reference",
        symbol: "guidance reference",
        equation: "3.1",
        meaning: "guidance points from S to T (the paper) or from the ant's cell to T",
        kind: Kind::Choice(GuidanceReference::NAMES),
        condition: GUIDANCE,
        access: access!(choice strategies.guidance_reference),
        ..STRATEGY
    },
    ParamSpec {
        name: "start_distance",
        symbol: "d_Sj",
        equation: "Eq. 6",
        meaning: "d_Sj in η': Euclidean distance from S, or the length travelled",
        kind: Kind::Choice(StartDistance::NAMES),
        condition: ADAPTIVE,
        access: access!(choice strategies.start_distance),
        ..STRATEGY
    },
    ParamSpec {
        name: "q0_schedule",
        symbol: "q0(k)",
        equation: "Eq. 10",
        meaning: "how q0 changes over the iterations",
        kind: Kind::Choice(Q0Schedule::NAMES),
        condition: DETERMINISTIC,
        access: access!(choice strategies.q0_schedule),
        ..STRATEGY
    },
    ParamSpec {
        name: "deposit",
        symbol: "deposit",
        equation: "Eq. 4–5",
        meaning: "who deposits: every ant that reached T, the iteration's best, or the best so far",
        kind: Kind::Choice(Deposit::NAMES),
        access: access!(choice strategies.deposit),
        ..STRATEGY
    },
    ParamSpec {
        name: "dead_end",
        symbol: "dead end",
        equation: "SPEC 3",
        meaning: "an ant with no candidate dies, or steps back and marks the dead end",
        kind: Kind::Choice(DeadEnd::NAMES),
        access: access!(choice strategies.dead_end),
        ..STRATEGY
    },
    ParamSpec {
        name: "best_tiebreak",
        symbol: "tie-break",
        equation: "SPEC 3",
        meaning: "among best paths of equal length keep the one with fewer turns, or the first",
        kind: Kind::Choice(BestTiebreak::NAMES),
        access: access!(choice strategies.best_tiebreak),
        ..STRATEGY
    },
    ParamSpec {
        name: "eta_distance",
        symbol: "d in η = 1/d",
        equation: "Eq. 3",
        meaning: "η = 1/d with d the step to the candidate (1 or √2, as printed) or its distance to T",
        kind: Kind::Choice(EtaDistance::NAMES),
        condition: NOT_ADAPTIVE,
        access: access!(choice strategies.eta_distance),
        ..STRATEGY
    },
];

/// Every name of [`PARAMS`], in order (a compile-time copy for `const` use).
pub const NAMES: [&str; PARAMS.len()] = {
    let mut out = [""; PARAMS.len()];
    let mut i = 0;
    while i < PARAMS.len() {
        out[i] = PARAMS[i].name;
        i += 1;
    }
    out
};

/// The spec called `name`.
pub fn find(name: &str) -> Option<&'static ParamSpec> {
    PARAMS.iter().find(|p| p.name == name)
}

/// The spec called `name`, or the error `--set` and the other entry points report.
pub fn lookup(name: &str) -> Result<&'static ParamSpec, SetError> {
    find(name.trim()).ok_or_else(|| SetError::Unknown(name.trim().to_string()))
}

/// The numbers (M, K and every float): what `sweep --param` steps.
pub fn numbers() -> impl Iterator<Item = &'static ParamSpec> {
    PARAMS.iter().filter(|p| p.is_number())
}

/// What `tune` may vary.
pub fn tunable() -> impl Iterator<Item = &'static ParamSpec> {
    PARAMS.iter().filter(|p| p.tune != Tune::No)
}

/// Every name whose value differs between `a` and `b`, with both values.
pub fn differences(a: &Config, b: &Config) -> Vec<(&'static ParamSpec, Value, Value)> {
    PARAMS
        .iter()
        .filter(|p| p.differs(a, b))
        .map(|p| (p, p.get(a), p.get(b)))
        .collect()
}

/// Checks every value against its range, then the [`FORBIDDEN`] combinations; the first
/// violation (in [`PARAMS`] order) names the field.
pub fn validate(config: &Config) -> Result<(), ParamError> {
    for p in PARAMS {
        if let Err(SetError::Range(e)) = p.check(p.get(config)) {
            return Err(e);
        }
    }
    match FORBIDDEN.iter().find(|f| f.violated(config)) {
        Some(f) => Err(f.error(config)),
        None => Ok(()),
    }
}

/// The parameter table of docs/parameters.md (Markdown), one row per name; a test
/// (tests/docs.rs) keeps the page's copy equal to it.
pub fn markdown_table() -> String {
    let mut out = String::from(
        "| name | symbol | where | meaning | values | default | change | matters when |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for p in PARAMS {
        let effect = match p.effect {
            Effect::Live => "live",
            Effect::NextIteration => "next iteration",
            Effect::Restart => "restarts",
        };
        let when = p.condition.map_or(String::new(), |c| match c.equals {
            Value::Bool(true) => format!("`{}` on", c.param),
            other => format!("`{}` = {other}", c.param),
        });
        out += &format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
            p.name,
            p.symbol,
            p.equation,
            p.meaning,
            p.range_text(),
            p.default_value(),
            effect,
            when
        );
    }
    out
}

impl Config {
    /// Every name `set` accepts, in SPEC 6 order (the registry's [`NAMES`]).
    pub const NAMES: &'static [&'static str] = &NAMES;

    /// Checks every range of SPEC 6 (and the size limits) and the forbidden combinations;
    /// the first violation is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        validate(self)
    }

    /// The typed value of `name`.
    pub fn value(&self, name: &str) -> Option<Value> {
        find(name).map(|p| p.get(self))
    }

    /// Sets `name` to a typed value and validates the result; on any error `self` is left
    /// unchanged. This is the path of the workbench's keys: no text in between.
    pub fn set_value(&mut self, name: &str, value: Value) -> Result<(), SetError> {
        let spec = lookup(name)?;
        let mut next = self.clone();
        spec.put(&mut next, value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Parses and applies one `name=value` (as `--set` and the workbench's typed values
    /// do) and validates the result; on any error `self` is left unchanged.
    pub fn set(&mut self, name: &str, value: &str) -> Result<(), SetError> {
        let spec = lookup(name)?;
        let value = spec.parse(value)?;
        self.set_value(spec.name, value)
    }

    /// Parses `name=value` and applies it with [`Config::set`].
    pub fn set_assignment(&mut self, assignment: &str) -> Result<(), SetError> {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| SetError::BadValue {
                name: assignment.to_string(),
                message: "expected NAME=VALUE".into(),
            })?;
        self.set(name, value)
    }

    /// True when going from `self` to `other` needs a restart (a switch, an option or the
    /// diagonal rule changed); numbers apply live (SPEC 3).
    pub fn needs_restart(&self, other: &Config) -> bool {
        PARAMS
            .iter()
            .any(|p| p.effect == Effect::Restart && p.differs(self, other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::Variant;

    #[test]
    fn names_are_unique_and_in_the_preset_schema() {
        for (i, p) in PARAMS.iter().enumerate() {
            assert!(
                PARAMS[..i].iter().all(|q| q.name != p.name),
                "{} twice",
                p.name
            );
        }
        // Every name is a field of its section: setting it in a preset file changes it.
        for p in PARAMS {
            let v = p.stepped(&Config::default(), 1);
            let mut c = Config::default();
            if c.set_value(p.name, v).is_err() {
                continue; // a step out of range (checked elsewhere)
            }
            let body = format!("{}: {}", p.name, ron_text(v));
            let text = format!("({}: ({body}))", p.section.name());
            let preset = crate::preset::Preset::parse(&text, "t.ron")
                .unwrap_or_else(|e| panic!("{}: {e}", p.name));
            assert_eq!(p.get(&preset.config()), v, "{}", p.name);
        }
    }

    /// A value as RON writes it (options in snake_case).
    fn ron_text(v: Value) -> String {
        match v {
            Value::Choice(n) => n.replace('-', "_"),
            Value::Float(x) => format!("{x:?}"),
            other => other.to_string(),
        }
    }

    #[test]
    fn every_name_round_trips_through_set_and_its_text() {
        for p in PARAMS {
            let mut c = Config::default();
            let v = match p.kind {
                Kind::Int { min, .. } => Value::Int(min + 2),
                Kind::Float(r) => Value::Float(match r.lo {
                    End::Closed(a) | End::Open(a) => a + 0.125,
                    End::Unbounded => 0.125,
                }),
                Kind::Switch => Value::Bool(!matches!(p.default_value(), Value::Bool(true))),
                Kind::Choice(names) => Value::Choice(names[names.len() - 1]),
            };
            // Any weight may be set without meeting the other's bound.
            (c.params.w_hmin, c.params.w_hmax) = (0.0, 1.0);
            c.set_value(p.name, v)
                .unwrap_or_else(|e| panic!("{}: {e}", p.name));
            assert_eq!(c.value(p.name), Some(v));
            let mut d = Config::default();
            (d.params.w_hmin, d.params.w_hmax) = (0.0, 1.0);
            d.set(p.name, &v.to_string()).unwrap();
            assert_eq!(d, c, "{} via text {v}", p.name);
        }
    }

    #[test]
    fn ranges_refuse_with_the_reason() {
        let mut c = Config::default();
        let err = |c: &mut Config, n: &str, v: &str| c.set(n, v).unwrap_err().to_string();
        assert_eq!(err(&mut c, "rho", "1"), "rho = 1: must be in (0, 1)");
        assert_eq!(err(&mut c, "rho", "0"), "rho = 0: must be in (0, 1)");
        assert_eq!(err(&mut c, "a", "-1"), "a = -1: must be ≥ 0");
        assert_eq!(err(&mut c, "z", "0.5"), "z = 0.5: must be ≥ 1");
        assert_eq!(
            err(&mut c, "beta", "NaN"),
            "beta = NaN: must be a finite number"
        );
        assert_eq!(err(&mut c, "alpha", "51"), "alpha = 51: must be in [0, 50]");
        assert_eq!(
            err(&mut c, "ants", "0"),
            "ants = 0: must be between 1 and 10000"
        );
        assert_eq!(
            err(&mut c, "w_hmin", "0.95"),
            "w_hmin = 0.95: must be ≤ w_hmax (0.9)"
        );
        assert!(err(&mut c, "deposit", "some").contains("expected all, iteration-best"));
        assert!(matches!(c.set("rhoo", "1"), Err(SetError::Unknown(_))));
        assert_eq!(c, Config::default(), "refused values change nothing");
        assert!(c.set("ants", "2.5").is_err());
        c.set_value("ants", Value::Float(20.0)).unwrap();
        assert_eq!(c.params.ants, 20, "a whole float is a whole number");
    }

    #[test]
    fn steps_reach_closed_ends_and_refuse_past_them() {
        let mut c = Config::default();
        let q0 = find("q0_initial").unwrap();
        c.params.q0_initial = 0.98;
        assert_eq!(q0.stepped(&c, 1), Value::Float(1.0));
        c.params.q0_initial = 1.0;
        let past = q0.stepped(&c, 1);
        assert!(c.clone().set_value("q0_initial", past).is_err());
        c.params.rho = 0.2;
        assert_eq!(
            find("rho").unwrap().stepped(&c, 1),
            Value::Float(0.25),
            "no float noise"
        );
        c.params.ants = 3;
        assert_eq!(find("ants").unwrap().stepped(&c, -1), Value::Int(1));
        let deposit = find("deposit").unwrap();
        assert_eq!(deposit.stepped(&c, 1), Value::Choice("all"), "cycles");
        let dg = find("direction_guidance").unwrap();
        assert_eq!(dg.stepped(&c, 1), Value::Bool(false));
    }

    #[test]
    fn conditions_name_switches_and_follow_them() {
        let aco = Config::variant(Variant::Aco);
        let ms = Config::default();
        for p in PARAMS {
            if let Some(c) = p.condition {
                let parent = find(c.param).expect("a condition names a registry entry");
                assert!(parent.is_switch(), "{}", p.name);
                // A condition on a switch being on holds in msaaco and not in aco; one on a
                // switch being off (Eq. 3's η, which η' replaces), the other way round.
                let on = c.equals == Value::Bool(true);
                assert_eq!(p.is_active(&ms), on, "{} in msaaco", p.name);
                assert_eq!(p.is_active(&aco), !on, "{} in aco", p.name);
            }
        }
        assert!(find("z").unwrap().condition.is_some());
        assert!(find("eta_distance").unwrap().is_active(&aco));
        assert!(find("alpha").unwrap().is_active(&aco));
    }

    #[test]
    fn forbidden_combinations_are_refused() {
        let mut c = Config::default();
        c.params.w_hmin = 0.95;
        assert!(FORBIDDEN[0].violated(&c));
        assert_eq!(FORBIDDEN[0].text(), "w_hmin > w_hmax");
        assert!(c.validate().is_err());
    }

    #[test]
    fn tune_domains_lie_inside_the_valid_ranges() {
        for p in tunable() {
            match p.domain().unwrap() {
                Domain::Numeric { lo, hi, .. } => {
                    assert!(lo < hi, "{}", p.name);
                    for v in [lo, hi] {
                        assert!(p.check(Value::Float(v)).is_ok(), "{} {v}", p.name);
                    }
                }
                Domain::Categorical(values) => assert!(values.len() >= 2, "{}", p.name),
            }
        }
        assert!(find("diagonal").unwrap().domain().is_none());
        assert!(find("ants").unwrap().domain().is_none());
    }

    #[test]
    fn restart_only_for_switches_options_and_the_rule() {
        let c = Config::default();
        let mut d = c.clone();
        d.params.a = 3.0;
        d.params.ants = 10;
        assert!(!c.needs_restart(&d));
        d.strategies.best_tiebreak = BestTiebreak::First;
        assert!(c.needs_restart(&d));
        let mut e = c.clone();
        e.params.diagonal = Diagonal::Always;
        assert!(c.needs_restart(&e));
        assert_eq!(differences(&c, &e).len(), 1);
    }
}

//! The tuner's search space, read from the parameter registry: which entries vary (every
//! tunable one unless `--params` narrows it), in an order where a condition's switch
//! comes before what it conditions; how a candidate is drawn — uniformly (the first race),
//! or around an elite (irace's sampling model: a truncated normal around the elite's
//! number whose spread shrinks every race, the elite's choice with a probability that
//! grows every race); and the canonical form that makes two candidates differing only in
//! inactive parameters the same candidate.

use crate::colony::Config;
use crate::colony::registry::{self, Domain, ParamSpec, Scale, Value};
use crate::colony::uniform;
use crate::experiment::ExperimentError;
use rand_chacha::ChaCha8Rng;

/// The parameters a tune varies, over a base configuration that fixes everything else.
#[derive(Clone, Debug)]
pub struct Space {
    /// Ordered so that a condition's switch precedes the parameters it conditions.
    params: Vec<&'static ParamSpec>,
    base: Config,
}

/// What a candidate carries for sampling its children: one probability per value of
/// each switch or option (empty for numbers), in [`Space::params`] order.
pub type Probabilities = Vec<Vec<f64>>;

impl Space {
    /// The space of `names` (every tunable registry entry when empty) around `base`.
    /// Refuses a name that is unknown or not tunable, and one that could never matter: its
    /// condition fails in `base` and the switch it depends on is not tuned.
    pub fn new(names: &[String], base: &Config) -> Result<Space, ExperimentError> {
        let tunable: Vec<&'static ParamSpec> = registry::tunable().collect();
        let bad = |m: String| ExperimentError::Spec(format!("--params {m}"));
        let mut chosen: Vec<&'static ParamSpec> = Vec::new();
        if names.is_empty() {
            chosen = tunable.clone();
        }
        for n in names {
            let n = n.trim();
            let p = tunable.iter().find(|p| p.name == n).ok_or_else(|| {
                let list: Vec<&str> = tunable.iter().map(|p| p.name).collect();
                let why = if registry::find(n).is_some() {
                    "cannot be tuned"
                } else {
                    "unknown parameter"
                };
                bad(format!("{n}: {why} (tunable: {})", list.join(", ")))
            })?;
            if !chosen.contains(p) {
                chosen.push(p);
            }
        }
        // Conditions name switches, which are unconditional (a registry test): parents
        // first is one stable partition.
        let (free, conditional): (Vec<_>, Vec<_>) =
            chosen.into_iter().partition(|p| p.condition.is_none());
        let params: Vec<&'static ParamSpec> = free.into_iter().chain(conditional).collect();
        for p in &params {
            if let Some(c) = p.condition
                && !c.holds(base)
                && !params.iter().any(|q| q.name == c.param)
            {
                return Err(bad(format!(
                    "{}: matters only when {} = {}, which the base preset does not have and \
                     --params does not tune (add {} to --params)",
                    p.name, c.param, c.equals, c.param
                )));
            }
        }
        Ok(Space {
            params,
            base: base.clone(),
        })
    }

    pub fn params(&self) -> &[&'static ParamSpec] {
        &self.params
    }

    pub fn base(&self) -> &Config {
        &self.base
    }

    pub fn names(&self) -> Vec<&'static str> {
        self.params.iter().map(|p| p.name).collect()
    }

    /// `config` with every parameter of the space that is inactive in it set to the
    /// base's value: the engine reads an inactive parameter nowhere, so two candidates
    /// that differ only there are the same candidate, and the canonical forms are equal.
    pub fn canonical(&self, mut config: Config) -> Config {
        for p in &self.params {
            if !p.is_active(&config) {
                // The base's value is valid for this parameter.
                let _ = p.put(&mut config, p.get(&self.base));
            }
        }
        config
    }

    /// `preset`'s values of the space's parameters over the base (what an initial
    /// candidate from a preset file contributes), in canonical form.
    pub fn adopt(&self, preset: &Config) -> Config {
        let mut config = self.base.clone();
        for p in &self.params {
            let _ = p.put(&mut config, p.get(preset));
        }
        self.canonical(config)
    }

    /// The active parameters of the space whose value in `config` differs from the base's.
    pub fn changes(&self, config: &Config) -> Vec<(&'static str, Value)> {
        self.params
            .iter()
            .filter(|p| p.is_active(config) && p.differs(config, &self.base))
            .map(|p| (p.name, p.get(config)))
            .collect()
    }

    /// Uniform probabilities for every switch and option.
    pub fn uniform_probabilities(&self) -> Probabilities {
        self.params
            .iter()
            .map(|p| match p.domain() {
                Some(Domain::Categorical(values)) => vec![1.0 / values.len() as f64; values.len()],
                _ => Vec::new(),
            })
            .collect()
    }

    /// irace's initial spread of each number: half its range (on its scale).
    pub fn initial_spread(&self) -> Vec<f64> {
        self.params
            .iter()
            .map(|p| match p.domain() {
                Some(Domain::Numeric { lo, hi, scale, .. }) => {
                    (to_scale(hi, scale) - to_scale(lo, scale)) / 2.0
                }
                _ => 0.0,
            })
            .collect()
    }

    /// irace's update of an elite's probabilities before race `race` (2, 3, …) of an
    /// expected `races`: `p ← p·(1 − f) + f·[v = elite's value]`, `f = (race − 1)/races`,
    /// here at most 0.9 so that another value keeps a chance in races beyond the estimate.
    pub fn reinforce(&self, probs: &mut Probabilities, config: &Config, race: usize, races: usize) {
        let f = ((race.saturating_sub(1)) as f64 / races.max(1) as f64).min(0.9);
        for (p, probs) in self.params.iter().zip(probs.iter_mut()) {
            let Some(Domain::Categorical(values)) = p.domain() else {
                continue;
            };
            if !p.is_active(config) {
                continue;
            }
            let own = p.get(config);
            for (v, q) in values.iter().zip(probs.iter_mut()) {
                *q = *q * (1.0 - f) + if *v == own { f } else { 0.0 };
            }
        }
    }

    /// A configuration drawn uniformly: switches and options among their values, numbers
    /// uniformly (or log-uniformly) in their tuning range. A parameter whose condition
    /// fails in the draw keeps the base's value.
    pub fn uniform(&self, rng: &mut ChaCha8Rng) -> Config {
        self.draw(None, rng)
    }

    /// A configuration drawn around `parent`: each number from a normal with the given
    /// spread (on its scale) centred on the parent's value, truncated to the tuning range;
    /// each switch or option from the parent's probabilities. A parameter the parent does
    /// not use (inactive there) is drawn uniformly, as irace does.
    pub fn around(
        &self,
        parent: &Config,
        probs: &Probabilities,
        spread: &[f64],
        rng: &mut ChaCha8Rng,
    ) -> Config {
        self.draw(Some((parent, probs, spread)), rng)
    }

    /// One draw per active parameter, in order (switches before what they condition), so
    /// that each condition is judged on the switches already drawn.
    fn draw(
        &self,
        parent: Option<(&Config, &Probabilities, &[f64])>,
        rng: &mut ChaCha8Rng,
    ) -> Config {
        let mut config = self.base.clone();
        for (i, p) in self.params.iter().enumerate() {
            if !p.is_active(&config) {
                continue;
            }
            let parent = parent.filter(|(c, _, _)| p.is_active(c));
            let value = match p.domain() {
                Some(Domain::Numeric {
                    lo,
                    hi,
                    scale,
                    integer,
                }) => {
                    let (a, b) = (to_scale(lo, scale), to_scale(hi, scale));
                    let x = match parent
                        .and_then(|(c, _, spread)| Some((p.get(c).as_f64()?, spread[i])))
                    {
                        Some((v, spread)) => {
                            truncated_normal(to_scale(v.clamp(lo, hi), scale), spread, a, b, rng)
                        }
                        None => a + uniform(rng) * (b - a),
                    };
                    number(from_scale(x, scale), lo, hi, scale, integer)
                }
                Some(Domain::Categorical(values)) => {
                    let u = uniform(rng);
                    match parent {
                        Some((_, probs, _)) => pick(&values, &probs[i], u),
                        None => values[((u * values.len() as f64) as usize).min(values.len() - 1)],
                    }
                }
                None => continue,
            };
            // Inside the tuning range, which lies inside the valid range (registry test).
            let _ = p.put(&mut config, value);
        }
        self.canonical(config)
    }
}

fn to_scale(v: f64, scale: Scale) -> f64 {
    match scale {
        Scale::Linear => v,
        Scale::Log => v.ln(),
    }
}

fn from_scale(x: f64, scale: Scale) -> f64 {
    match scale {
        Scale::Linear => x,
        Scale::Log => x.exp(),
    }
}

/// A drawn number as the candidate holds it: whole for whole-number parameters, else
/// rounded to 3 decimals (3 significant digits on a log scale, where values span
/// decades), kept inside the tuning range.
fn number(v: f64, lo: f64, hi: f64, scale: Scale, integer: bool) -> Value {
    let rounded = if integer {
        v.round()
    } else {
        let digits = match scale {
            Scale::Linear => 3,
            Scale::Log => 2 - v.abs().log10().floor() as i32,
        };
        let f = 10f64.powi(digits);
        (v * f).round() / f
    };
    Value::Float(rounded.clamp(lo, hi))
}

/// The value whose cumulative probability first exceeds `u` (the last one for rounding).
fn pick(values: &[Value], probs: &[f64], u: f64) -> Value {
    let total: f64 = probs.iter().sum();
    let mut acc = 0.0;
    for (v, p) in values.iter().zip(probs) {
        acc += p / total;
        if u < acc {
            return *v;
        }
    }
    values[values.len() - 1]
}

/// A draw from N(centre, spread²) restricted to [lo, hi] by rejection (irace's truncated
/// normal); after 100 rejections (a centre far outside, a tiny spread) the clamped draw.
fn truncated_normal(centre: f64, spread: f64, lo: f64, hi: f64, rng: &mut ChaCha8Rng) -> f64 {
    let mut x = centre;
    for _ in 0..100 {
        x = centre + spread * standard_normal(rng);
        if (lo..=hi).contains(&x) {
            return x;
        }
    }
    x.clamp(lo, hi)
}

/// One standard normal draw by the Box–Muller transform, from the tuner's own ChaCha8
/// stream (two uniforms per draw). Written here rather than taken from `rand_distr`, which
/// is not a dependency: the transform is exact and three lines long.
fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1 = 1.0 - uniform(rng); // (0, 1]: ln is finite
    let u2 = uniform(rng);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::small;
    use rand::SeedableRng;

    fn rng() -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(9)
    }

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn default_space_is_every_tunable_entry_with_switches_before_what_they_condition() {
        let s = Space::new(&[], &small("msaaco")).unwrap();
        let all: Vec<&str> = registry::tunable().map(|p| p.name).collect();
        assert_eq!(s.params().len(), all.len());
        for name in [
            "dead_end",
            "guidance_rule",
            "deposit",
            "q0_schedule",
            "pheromone_bounds",
        ] {
            assert!(s.names().contains(&name), "{name}");
        }
        for (i, p) in s.params().iter().enumerate() {
            if let Some(c) = p.condition {
                let parent = s.names().iter().position(|n| *n == c.param).unwrap();
                assert!(parent < i, "{} before its switch {}", p.name, c.param);
            }
        }
    }

    #[test]
    fn bad_names_and_params_that_never_matter_are_refused() {
        let base = small("msaaco");
        let e = |list: &[&str], b: &Config| Space::new(&names(list), b).unwrap_err().to_string();
        assert!(e(&["rhoo"], &base).starts_with("--params rhoo: unknown parameter"));
        assert!(e(&["ants"], &base).starts_with("--params ants: cannot be tuned"));
        let aco = small("aco");
        let msg = e(&["a"], &aco);
        assert!(msg.contains("adaptive_heuristic"), "{msg}");
        assert!(Space::new(&names(&["a", "adaptive_heuristic"]), &aco).is_ok());
    }

    #[test]
    fn canonical_form_ignores_inactive_values() {
        let s = Space::new(&[], &small("msaaco")).unwrap();
        let mut a = small("msaaco");
        a.strategies.adaptive_heuristic = false;
        let mut b = a.clone();
        b.params.a = 7.5;
        b.params.w_hmax = 0.4;
        assert_ne!(a, b);
        assert_eq!(
            s.canonical(a.clone()),
            s.canonical(b),
            "differ only where inactive"
        );
        let mut c = a.clone();
        c.params.alpha = 2.0;
        assert_ne!(s.canonical(a), s.canonical(c), "alpha is always active");
    }

    #[test]
    fn draws_stay_in_range_never_forbidden_and_cover_every_choice() {
        let s = Space::new(&[], &small("msaaco")).unwrap();
        let mut rng = rng();
        let mut dead_ends = std::collections::HashSet::new();
        let probs = s.uniform_probabilities();
        let spread = s.initial_spread();
        let parent = small("msaaco");
        for i in 0..300 {
            let c = if i % 2 == 0 {
                s.uniform(&mut rng)
            } else {
                s.around(&parent, &probs, &spread, &mut rng)
            };
            assert_eq!(c, s.canonical(c.clone()), "draws are canonical");
            for p in s.params() {
                if let (Some(Domain::Numeric { lo, hi, .. }), Some(v)) =
                    (p.domain(), p.get(&c).as_f64())
                    && p.is_active(&c)
                {
                    assert!((lo..=hi).contains(&v), "{} = {v}", p.name);
                }
            }
            dead_ends.insert(c.strategies.dead_end);
            if !c.strategies.adaptive_heuristic {
                assert_eq!(c.params.a, parent.params.a, "inactive keeps the base");
            }
        }
        assert_eq!(dead_ends.len(), 2);
    }

    #[test]
    fn narrow_spread_and_sure_probabilities_stay_near_the_parent() {
        let s = Space::new(&names(&["rho", "deposit"]), &small("msaaco")).unwrap();
        let mut parent = small("msaaco");
        parent.params.rho = 0.6;
        let mut probs = s.uniform_probabilities();
        let spread: Vec<f64> = s.initial_spread().iter().map(|v| v * 0.01).collect();
        for race in 2..=12 {
            s.reinforce(&mut probs, &parent, race, 6);
        }
        let deposit = s.names().iter().position(|n| *n == "deposit").unwrap();
        let own = s.params()[deposit]
            .choices()
            .iter()
            .position(|v| *v == Value::Choice(parent.strategies.deposit.name()))
            .unwrap();
        assert!(probs[deposit][own] > 0.98, "{:?}", probs[deposit]);
        assert!(
            probs[deposit].iter().all(|p| *p > 0.0),
            "others keep a chance"
        );
        let mut rng = rng();
        let mut same = 0;
        for _ in 0..200 {
            let c = s.around(&parent, &probs, &spread, &mut rng);
            assert!((c.params.rho - 0.6).abs() < 0.05, "{}", c.params.rho);
            same += usize::from(c.strategies.deposit == parent.strategies.deposit);
        }
        assert!(same > 180, "{same} of 200 keep the elite's deposit");
    }

    #[test]
    fn log_scale_numbers_keep_three_significant_digits() {
        assert_eq!(
            number(0.123456, 0.1, 100.0, Scale::Log, false),
            Value::Float(0.123)
        );
        assert_eq!(
            number(456.78, 10.0, 1000.0, Scale::Log, false),
            Value::Float(457.0)
        );
        assert_eq!(
            number(0.12345, 0.0, 1.0, Scale::Linear, false),
            Value::Float(0.123)
        );
        assert_eq!(
            number(1.0004, 0.0, 1.0, Scale::Linear, false),
            Value::Float(1.0)
        );
    }
}

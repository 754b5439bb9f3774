//! Which parameters matter: PED-ANOVA (Watanabe, Bansal and Hutter, "PED-ANOVA:
//! Efficiently quantifying hyperparameter importance in arbitrary subspaces", IJCAI 2023),
//! as Optuna's `PedAnovaImportanceEvaluator` computes it (the defaults of Optuna 3.6:
//! target quantile 0.1, 50 grid points, a prior of weight 1). Given evaluated
//! configurations and which of them reached the top quantile, a parameter's importance is
//! the Pearson χ² divergence between its values' distribution among the top configurations
//! and among all of them: `Σ_x p_all(x) · (p_top(x) / p_all(x) − 1)²` over a grid of its
//! domain. A parameter whose top values look like all its values does not matter for
//! reaching the top; one whose top values crowd into a corner does. Needing no model, it
//! works from the few dozen candidates a race evaluates.
//!
//! Densities: a number is binned on a grid of its tuning domain (its log scale for Q and
//! z) and smoothed by a Parzen estimator — a discrete normal kernel at every occupied grid
//! point, the bandwidth by Scott's rule, plus one wide prior kernel; a switch or option
//! is a categorical kernel per observed value, smoothed towards uniform by the same prior.
//! A parameter that matters only under a switch (irace's conditional parameters) is
//! counted only in the configurations where it is active.

use crate::colony::Config;
use crate::colony::registry::{Domain, ParamSpec, Scale, Value};
use std::cmp::Ordering;

/// The share of candidates whose importance is asked: the top 10 %.
pub const TOP_QUANTILE: f64 = 0.1;
/// Grid points of a number's domain.
const STEPS: usize = 50;
/// At least this many configurations count as the top (Optuna's `min_n_top_trials`).
const MIN_TOP: usize = 2;
/// Weight of the prior kernel.
const PRIOR: f64 = 1.0;

/// One parameter's importance.
#[derive(Clone, Debug, PartialEq)]
pub struct Importance {
    pub param: &'static ParamSpec,
    /// The Pearson divergence of the top configurations' values from all values.
    pub divergence: f64,
    /// `divergence` over the sum of every parameter's: the shares add up to 1.
    pub share: f64,
    /// Configurations where the parameter is active, and how many of them are top ones.
    pub active: usize,
    pub top_active: usize,
}

/// Which of `n` items, ranked by `order` (best first), are in the top `quantile`: the
/// first ⌈quantile · n⌉ (at least [`MIN_TOP`]) and every item tied with the last of them.
pub fn top_set(n: usize, quantile: f64, order: impl Fn(usize, usize) -> Ordering) -> Vec<bool> {
    let mut ids: Vec<usize> = (0..n).collect();
    ids.sort_by(|&a, &b| order(a, b).then(a.cmp(&b)));
    let mut top = vec![false; n];
    if n == 0 {
        return top;
    }
    let count = ((quantile * n as f64).ceil() as usize).max(MIN_TOP).min(n);
    let cutoff = ids[count - 1];
    for &i in &ids {
        if order(i, cutoff) != Ordering::Greater {
            top[i] = true;
        }
    }
    top
}

/// The importance of each of `params` for reaching the configurations marked `top`
/// among `configs`, most important first (ties by the order of `params`).
pub fn ped_anova(
    params: &[&'static ParamSpec],
    configs: &[&Config],
    top: &[bool],
) -> Vec<Importance> {
    let mut out: Vec<Importance> = params
        .iter()
        .map(|&p| {
            let active: Vec<usize> = (0..configs.len())
                .filter(|&i| p.is_active(configs[i]))
                .collect();
            let top_active: Vec<usize> = active.iter().copied().filter(|&i| top[i]).collect();
            let divergence = if top_active.is_empty() {
                // Never among the top where it acts: its values say nothing about how to
                // reach the top (its switch's own importance does).
                0.0
            } else {
                let values = |ids: &[usize]| -> Vec<Value> {
                    ids.iter().map(|&i| p.get(configs[i])).collect()
                };
                let (all, best) = (
                    density(p, &values(&active)),
                    density(p, &values(&top_active)),
                );
                pearson(&best, &all)
            };
            Importance {
                param: p,
                divergence,
                share: 0.0,
                active: active.len(),
                top_active: top_active.len(),
            }
        })
        .collect();
    let total: f64 = out.iter().map(|i| i.divergence).sum();
    let n = out.len().max(1) as f64;
    for i in &mut out {
        i.share = if total > 0.0 {
            i.divergence / total
        } else {
            1.0 / n
        };
    }
    out.sort_by(|a, b| b.divergence.total_cmp(&a.divergence));
    out
}

/// `Σ all · (top / all − 1)²`, each density kept off 0 as Optuna does.
fn pearson(top: &[f64], all: &[f64]) -> f64 {
    top.iter()
        .zip(all)
        .map(|(&t, &a)| {
            let (t, a) = (t + 1e-12, a + 1e-12);
            a * (t / a - 1.0).powi(2)
        })
        .sum()
}

/// The estimated distribution of `values` of `p` over its grid (numbers) or its values
/// (switches, options).
fn density(p: &ParamSpec, values: &[Value]) -> Vec<f64> {
    match p.domain() {
        Some(Domain::Categorical(choices)) => {
            let mut counts = vec![0.0; choices.len()];
            for v in values {
                if let Some(i) = choices.iter().position(|c| c == v) {
                    counts[i] += 1.0;
                }
            }
            categorical(&counts)
        }
        Some(Domain::Numeric {
            lo,
            hi,
            scale,
            integer,
        }) => {
            let steps = if integer {
                ((hi - lo).round() as usize + 1).min(STEPS)
            } else {
                STEPS
            };
            let t = |v: f64| match scale {
                Scale::Linear => v,
                Scale::Log => v.max(f64::MIN_POSITIVE).ln(),
            };
            let (a, b) = (t(lo), t(hi));
            let width = (b - a) / (steps - 1).max(1) as f64;
            let mut counts = vec![0.0; steps];
            for v in values.iter().filter_map(|v| v.as_f64()) {
                let i = if width > 0.0 {
                    ((t(v) - a) / width).round().clamp(0.0, (steps - 1) as f64) as usize
                } else {
                    0
                };
                counts[i] += 1.0;
            }
            scott(&counts)
        }
        // A parameter the tuner does not vary: one value, nothing to compare.
        None => vec![1.0],
    }
}

/// Φ, the standard normal distribution function.
fn phi(x: f64) -> f64 {
    0.5 * (1.0 + libm::erf(x / std::f64::consts::SQRT_2))
}

/// The Parzen estimate on grid points 0..n of the observations counted in `counts`:
/// normal kernels discretised to the grid and truncated to it, Scott's bandwidth (at
/// least 0.5/1.64, so 90 % of a kernel stays within half a step), and a prior kernel
/// centred on the grid with the grid's width as its spread.
fn scott(counts: &[f64]) -> Vec<f64> {
    let n = counts.len();
    let total: f64 = counts.iter().sum();
    if total == 0.0 {
        return vec![1.0 / n as f64; n];
    }
    let mus: Vec<f64> = (0..n)
        .filter(|&i| counts[i] > 0.0)
        .map(|i| i as f64)
        .collect();
    let weights: Vec<f64> = counts.iter().copied().filter(|&c| c > 0.0).collect();
    let mean = mus.iter().zip(&weights).map(|(m, w)| m * w).sum::<f64>() / total;
    let var = mus
        .iter()
        .zip(&weights)
        .map(|(m, w)| (m - mean).powi(2) * w)
        .sum::<f64>()
        / (total - 1.0).max(1.0);
    let mut cumulative = Vec::with_capacity(weights.len());
    let mut acc = 0.0;
    for w in &weights {
        acc += w;
        cumulative.push(acc);
    }
    let q25 = (total / 4.0).floor();
    let q75 = (total * 3.0 / 4.0).floor();
    let lower = cumulative.iter().position(|&c| c >= q25).unwrap_or(0);
    let upper = cumulative
        .iter()
        .position(|&c| c > q75)
        .unwrap_or(cumulative.len());
    let iqr = mus[upper.min(mus.len() - 1)] - mus[lower];
    let sigma = (1.059 * (iqr / 1.34).min(var.sqrt()) * total.powf(-0.2)).max(0.5 / 1.64);
    let kernel = |mu: f64, s: f64, j: usize| {
        let mass = phi((n as f64 - 0.5 - mu) / s) - phi((-0.5 - mu) / s);
        (phi((j as f64 + 0.5 - mu) / s) - phi((j as f64 - 0.5 - mu) / s)) / mass
    };
    let prior_mu = (n - 1) as f64 / 2.0;
    let norm = total + PRIOR;
    (0..n)
        .map(|j| {
            let observed: f64 = mus
                .iter()
                .zip(&weights)
                .map(|(&mu, &w)| w * kernel(mu, sigma, j))
                .sum();
            (observed + PRIOR * kernel(prior_mu, n as f64, j)) / norm
        })
        .collect()
}

/// The categorical estimate of `counts`: a kernel per observed value that puts
/// `PRIOR / kernels` on every value and 1 more on its own, and one uniform prior kernel,
/// weighted by their counts (the prior by `PRIOR`).
fn categorical(counts: &[f64]) -> Vec<f64> {
    let n = counts.len();
    let total: f64 = counts.iter().sum();
    if total == 0.0 || n == 0 {
        return vec![1.0 / n.max(1) as f64; n.max(1)];
    }
    let kernels = counts.iter().filter(|&&c| c > 0.0).count() + 1;
    let fill = PRIOR / kernels as f64;
    let row_sum = fill * n as f64 + 1.0;
    let norm = total + PRIOR;
    (0..n)
        .map(|j| {
            let observed: f64 = (0..n)
                .filter(|&i| counts[i] > 0.0)
                .map(|i| counts[i] * (fill + if i == j { 1.0 } else { 0.0 }) / row_sum)
                .sum();
            (observed + PRIOR / n as f64) / norm
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::registry::find;
    use crate::colony::uniform;
    use rand::SeedableRng;

    #[test]
    fn densities_are_distributions() {
        for counts in [
            vec![0.0, 3.0, 0.0, 1.0, 0.0, 0.0, 9.0],
            vec![5.0; 50],
            vec![0.0; 4],
        ] {
            let p = scott(&counts);
            assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-9, "{p:?}");
            assert!(p.iter().all(|&x| x > 0.0));
        }
        let c = categorical(&[4.0, 0.0, 1.0]);
        assert!((c.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(c[0] > c[2] && c[2] > c[1] && c[1] > 0.0);
    }

    #[test]
    fn the_top_is_a_tenth_at_least_two_and_keeps_ties() {
        let scores = [5, 1, 3, 1, 9, 7, 2, 8, 6, 4, 0, 0, 0];
        let top = top_set(scores.len(), 0.1, |a, b| scores[a].cmp(&scores[b]));
        // ⌈1.3⌉ = 2 → the two best are 0s, and the third 0 ties with them.
        assert_eq!(top.iter().filter(|&&t| t).count(), 3);
        assert!(top[10] && top[11] && top[12]);
        let five = top_set(5, 0.1, |a, b| a.cmp(&b));
        assert_eq!(five, [true, true, false, false, false]);
    }

    /// Random configurations in which only `decides` sets the score.
    fn ranked(decides: &str, n: usize) -> Vec<Importance> {
        let names = [
            "alpha",
            "beta",
            "rho",
            "a",
            "dead_end",
            "deposit",
            "adaptive_heuristic",
        ];
        let params: Vec<&'static ParamSpec> = names.iter().map(|n| find(n).unwrap()).collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let configs: Vec<Config> = (0..n)
            .map(|_| {
                let mut c = Config::default();
                for p in &params {
                    let v = match p.domain().unwrap() {
                        Domain::Numeric { lo, hi, .. } => {
                            Value::Float(lo + (hi - lo) * uniform(&mut rng))
                        }
                        Domain::Categorical(v) => v[(uniform(&mut rng) * v.len() as f64) as usize],
                    };
                    p.put(&mut c, v).unwrap();
                }
                c
            })
            .collect();
        let p = find(decides).unwrap();
        let score = |c: &Config| match p.get(c) {
            Value::Float(x) => x,
            Value::Choice(v) => (v != "backtrack") as u8 as f64,
            Value::Bool(b) => (!b) as u8 as f64,
            Value::Int(x) => x as f64,
        };
        let refs: Vec<&Config> = configs.iter().collect();
        let top = top_set(n, TOP_QUANTILE, |a, b| {
            score(refs[a]).total_cmp(&score(refs[b]))
        });
        ped_anova(&params, &refs, &top)
    }

    #[test]
    fn only_the_parameter_that_decides_ranks_first() {
        for decides in ["beta", "rho", "dead_end", "adaptive_heuristic"] {
            let r = ranked(decides, 120);
            assert_eq!(r[0].param.name, decides, "{r:?}");
            assert!(r[0].share > 0.4, "{decides}: {:?}", r[0]);
            let total: f64 = r.iter().map(|i| i.share).sum();
            assert!((total - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn an_inactive_parameter_counts_only_where_its_switch_is_on() {
        let r = ranked("beta", 120);
        let a = r.iter().find(|i| i.param.name == "a").unwrap();
        // `a` acts only with adaptive_heuristic on: about half the configurations.
        assert!(a.active < 90 && a.active > 30, "{a:?}");
        let beta = r.iter().find(|i| i.param.name == "beta").unwrap();
        assert_eq!(beta.active, 120);
        assert!(beta.top_active >= 12);
    }
}

//! Paired statistics: two configurations run on the same seeds, compared seed by seed —
//! wins, losses and ties, and the two-sided Wilcoxon signed-rank test, for the best
//! length, the turns of the best path and the convergence iteration. `antlab compare
//! --reference` and the workbench's verdict both go through [`verdict`], so their numbers
//! are the same for the same runs.
//!
//! Conventions, for every metric (smaller is better for all three):
//! - the difference of a pair is `row − reference`: negative means the row is better;
//! - length and turns are compared on every pair; convergence (the iteration that first
//!   reached the run's own final best) only on pairs where both runs found a path of the
//!   same length (within 1e-9) — between a run that stopped early on a longer path and one
//!   that went on to a shorter one, "converged earlier" means nothing. The other pairs are
//!   counted apart ([`LeftOut`]) and are neither wins nor losses;
//! - for length and turns a failed run counts as worse than any success: a row that fails
//!   where the reference succeeds differs by +∞ (the largest |difference| of all, tied with
//!   the other failures), a row that succeeds where the reference fails by −∞, and two
//!   failures tie;
//! - zero differences (ties) are dropped before ranking (Wilcoxon's own rule, scipy's
//!   `zero_method="wilcox"`); length differences are rounded to 1e-9 first, so two paths
//!   of the same length summed in another order tie;
//! - |differences| that are equal share their average rank.
//!
//! The p-value is two-sided: `min(1, 2·min(P(W⁺ ≤ w), P(W⁺ ≥ w)))`, W⁺ the rank sum of
//! the positive differences. For up to [`EXACT_MAX`] = 50 non-zero differences it is exact:
//! the permutation distribution of W⁺ over all 2ⁿ sign assignments of the observed ranks
//! (counted by dynamic programming over doubled ranks, which are whole numbers also with
//! ties), so ties need no correction. Above 50 it is the normal approximation with the tie
//! correction of the variance, `n(n+1)(2n+1)/24 − Σ(t³ − t)/48` over groups of t tied
//! ranks, and a continuity correction of 0.5. Without ties the exact p-values are those of
//! scipy's `wilcoxon(d)` (which is exact up to n = 50 as well).

use super::RunOutcome;
use super::friedman::ranks_by;
use serde::Serialize;
use std::collections::HashMap;
use thiserror::Error;

/// Up to this many non-zero differences the p-value is exact; above, normal.
pub const EXACT_MAX: usize = 50;

/// How a p-value was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// The exact permutation distribution (n ≤ [`EXACT_MAX`]).
    Exact,
    /// The normal approximation with tie and continuity corrections.
    Normal,
}

/// The two-sided Wilcoxon signed-rank test of some differences.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SignedRank {
    /// Two-sided p-value; 1 when every difference is zero.
    pub p: f64,
    pub method: Method,
    /// Non-zero differences (the signed-rank test's own n: ties are dropped).
    #[serde(rename = "nonzero")]
    pub n: usize,
    /// Rank sum of the positive differences (W⁺).
    pub w_plus: f64,
    /// Rank sum of the negative differences (W⁻ = n(n+1)/2 − W⁺).
    pub w_minus: f64,
}

/// The two-sided signed-rank test of `differences` (zeros, and NaNs, which have no sign,
/// are dropped; ±∞ rank above every finite value).
pub fn signed_rank(differences: &[f64]) -> SignedRank {
    let d: Vec<f64> = differences
        .iter()
        .copied()
        .filter(|d| *d != 0.0 && !d.is_nan())
        .collect();
    let n = d.len();
    let abs: Vec<f64> = d.iter().map(|d| d.abs()).collect();
    let ranks = ranks_by(&abs, |a, b| a.total_cmp(b));
    let w_plus: f64 = d
        .iter()
        .zip(&ranks)
        .filter(|(d, _)| **d > 0.0)
        // From +0: an empty f64 sum is −0, which the JSON then printed as -0.0.
        .fold(0.0, |w, (_, r)| w + r);
    let w_minus = (n * (n + 1)) as f64 / 2.0 - w_plus;
    let (p, method) = if n <= EXACT_MAX {
        // Average ranks are whole or half numbers: doubled, they are whole.
        let doubled: Vec<usize> = ranks.iter().map(|r| (2.0 * r).round() as usize).collect();
        (
            exact_p(&doubled, (2.0 * w_plus).round() as usize),
            Method::Exact,
        )
    } else {
        (normal_p(w_plus, n, tie_term(&ranks), true), Method::Normal)
    };
    SignedRank {
        n,
        w_plus,
        w_minus,
        p,
        method,
    }
}

/// Exact two-sided p of the positive (doubled) rank sum `observed` among all 2ⁿ sign
/// assignments of the (doubled) ranks `doubled`.
fn exact_p(doubled: &[usize], observed: usize) -> f64 {
    let total: usize = doubled.iter().sum();
    // ways[s]: sign assignments whose positive doubled ranks sum to s. At most 2⁵⁰ for
    // n ≤ 50, well inside u64.
    let mut ways = vec![0u64; total + 1];
    ways[0] = 1;
    let mut reach = 0;
    for &r in doubled {
        reach += r;
        for s in (r..=reach).rev() {
            ways[s] += ways[s - r];
        }
    }
    let all = 2f64.powi(doubled.len() as i32);
    let below: u64 = ways[..=observed.min(total)].iter().sum();
    let above: u64 = ways[observed.min(total)..].iter().sum();
    (2.0 * below.min(above) as f64 / all).min(1.0)
}

/// Σ(t³ − t) over the groups of t equal ranks.
fn tie_term(ranks: &[f64]) -> f64 {
    let mut groups: HashMap<u64, usize> = HashMap::new();
    for r in ranks {
        *groups.entry(r.to_bits()).or_default() += 1;
    }
    groups
        .values()
        .map(|&t| {
            let t = t as f64;
            t * t * t - t
        })
        .sum()
}

/// Two-sided p of W⁺ = `w_plus` under the normal approximation with the tie correction
/// `tie_term` (Σ(t³ − t)) and, when `continuity`, the continuity correction.
fn normal_p(w_plus: f64, n: usize, tie_term: f64, continuity: bool) -> f64 {
    let n = n as f64;
    let mean = n * (n + 1.0) / 4.0;
    let var = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
    if var <= 0.0 {
        return 1.0;
    }
    let shift = if continuity { 0.5 } else { 0.0 };
    let z = ((w_plus - mean).abs() - shift).max(0.0) / var.sqrt();
    libm::erfc(z / std::f64::consts::SQRT_2).min(1.0)
}

/// What is compared seed by seed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// The best path's length.
    Length,
    /// The best path's turns.
    Turns,
    /// The convergence iteration.
    Convergence,
}

impl Metric {
    pub const ALL: [Metric; 3] = [Metric::Length, Metric::Turns, Metric::Convergence];

    pub fn name(self) -> &'static str {
        match self {
            Metric::Length => "length",
            Metric::Turns => "turns",
            Metric::Convergence => "convergence",
        }
    }

    /// The run's value, `None` when it found no path.
    pub fn value(self, o: &RunOutcome) -> Option<f64> {
        if !o.found {
            return None;
        }
        match self {
            Metric::Length => o.length,
            Metric::Turns => o.turns.map(|t| t as f64),
            Metric::Convergence => o.convergence.map(|c| c as f64),
        }
    }

    /// `row − reference` of one pair, failures counting as worse than any success.
    fn difference(self, row: &RunOutcome, reference: &RunOutcome) -> f64 {
        match (self.value(row), self.value(reference)) {
            (Some(a), Some(b)) => ((a - b) * 1e9).round() / 1e9,
            (None, Some(_)) => f64::INFINITY,
            (Some(_), None) => f64::NEG_INFINITY,
            (None, None) => 0.0,
        }
    }

    /// How a sentence says "better", "worse" and "the same" of this metric: "is shorter on
    /// 3, longer on 1, the same length on 16".
    fn words(self) -> [&'static str; 3] {
        match self {
            Metric::Length => ["is shorter", "longer", "the same length"],
            Metric::Turns => ["has fewer turns", "more", "equal"],
            Metric::Convergence => ["converges earlier", "later", "at the same iteration"],
        }
    }

    /// Whether a pair says anything about this metric. Length and turns: every pair (a
    /// failure is worse than any success). Convergence — the iteration that first reached
    /// the run's own final best — only pairs that ended at the same length (within 1e-9):
    /// a run that stopped early on a longer path, or found none, has not "converged
    /// earlier" (SPEC 7, "Paired comparisons").
    fn compares(self, row: &RunOutcome, reference: &RunOutcome) -> bool {
        match self {
            Metric::Length | Metric::Turns => true,
            Metric::Convergence => same_length(row, reference),
        }
    }
}

/// Both runs found a path, of the same length within 1e-9.
fn same_length(row: &RunOutcome, reference: &RunOutcome) -> bool {
    match (Metric::Length.value(row), Metric::Length.value(reference)) {
        (Some(a), Some(b)) => (a - b).abs() <= 1e-9,
        _ => false,
    }
}

/// The pairs a metric leaves out (only convergence leaves any): both found a path but of
/// different lengths, or one side (or both) found none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct LeftOut {
    pub lengths_differ: usize,
    pub no_path: usize,
}

impl LeftOut {
    pub fn total(&self) -> usize {
        self.lengths_differ + self.no_path
    }

    fn of(pairs: &[(&RunOutcome, &RunOutcome)]) -> LeftOut {
        let mut out = LeftOut::default();
        for (row, reference) in pairs {
            if !(row.found && reference.found) {
                out.no_path += 1;
            } else if !same_length(row, reference) {
                out.lengths_differ += 1;
            }
        }
        out
    }

    /// "lengths differ on 5 seeds, a run found no path on 2", or `None` when nothing was
    /// left out.
    fn text(&self) -> Option<String> {
        let seeds = |n: usize| if n == 1 { "seed" } else { "seeds" };
        let mut parts = Vec::new();
        if self.lengths_differ > 0 {
            let n = self.lengths_differ;
            parts.push(format!("lengths differ on {n} {}", seeds(n)));
        }
        if self.no_path > 0 {
            let n = self.no_path;
            parts.push(format!(
                "one side or both found no path on {n} {}",
                seeds(n)
            ));
        }
        (!parts.is_empty()).then(|| parts.join(", "))
    }
}

/// One metric over the pairs it compares ([`Metric::compares`]): wins (seeds where the
/// row is better than the reference), losses, ties, and the signed-rank test.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PairedTest {
    /// Seeds compared: every pair for length and turns; for convergence the pairs where
    /// both runs found a path of the same length. `wins + losses + ties = n`.
    pub n: usize,
    /// The signed-rank test of `row − reference` (its `p` is the two-sided p-value, its
    /// `nonzero` the differences that are not ties).
    #[serde(flatten)]
    pub test: SignedRank,
    pub wins: usize,
    pub losses: usize,
    pub ties: usize,
    /// The pairs left out, and why (convergence only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub left_out: Option<LeftOut>,
}

impl PairedTest {
    /// The two-sided p-value.
    pub fn p(&self) -> f64 {
        self.test.p
    }

    fn of(metric: Metric, pairs: &[(&RunOutcome, &RunOutcome)]) -> PairedTest {
        let d: Vec<f64> = pairs
            .iter()
            .filter(|(row, reference)| metric.compares(row, reference))
            .map(|(row, reference)| metric.difference(row, reference))
            .collect();
        let test = signed_rank(&d);
        PairedTest {
            n: d.len(),
            wins: d.iter().filter(|d| **d < 0.0).count(),
            losses: d.iter().filter(|d| **d > 0.0).count(),
            ties: d.iter().filter(|d| **d == 0.0).count(),
            test,
            left_out: (metric == Metric::Convergence).then(|| LeftOut::of(pairs)),
        }
    }

    /// "is shorter on 3, longer on 1, the same length on 16 of 20 seeds, p = 0.0287":
    /// both directions and the ties, then the two-sided p. Convergence says over which
    /// seeds ("of the 6 seeds where both found the same length") and which it left out.
    fn clause(&self, metric: Metric, seeds: usize) -> String {
        let [better, worse, same] = metric.words();
        let n = self.n;
        let (of, all) = match metric {
            Metric::Convergence if n == 1 => (
                "of the 1 seed where both found the same length".to_string(),
                "on the 1 seed where both found the same length".to_string(),
            ),
            Metric::Convergence => (
                format!("of the {n} seeds where both found the same length"),
                format!("on all {n} seeds where both found the same length"),
            ),
            _ => (format!("of {n} seeds"), format!("on all {n} seeds")),
        };
        // Only convergence can compare no pair: length and turns compare every seed.
        let mut text = if n == 0 {
            format!(
                "{} not compared: both found the same length on none of the {seeds} seeds",
                metric.name()
            )
        } else if self.ties == n {
            match metric {
                Metric::Length => format!("has the same length {all}"),
                Metric::Turns => format!("has the same turns {all}"),
                Metric::Convergence => format!("converges at the same iteration {all}"),
            }
        } else {
            format!(
                "{better} on {}, {worse} on {}, {same} on {} {of}, {}",
                self.wins,
                self.losses,
                self.ties,
                p_text(self.p())
            )
        };
        if let Some(why) = self.left_out.and_then(|l| l.text()) {
            text += &format!(" ({why})");
        }
        text
    }
}

/// A row against a reference over the seeds both ran.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Paired {
    /// Seeds both ran (the pairs).
    pub seeds: usize,
    /// Runs of either side whose seed the other side lacks (left out).
    pub unpaired: usize,
    /// Pairs where the row / the reference found a path.
    pub row_found: usize,
    pub reference_found: usize,
    pub length: PairedTest,
    pub turns: PairedTest,
    pub convergence: PairedTest,
}

/// Two runs with the same seed on one side: they cannot be paired.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum PairingError {
    #[error("seed {seed} appears twice among the {side}'s runs")]
    DuplicateSeed { seed: u64, side: &'static str },
}

fn by_seed<'a>(
    runs: &'a [RunOutcome],
    side: &'static str,
) -> Result<HashMap<u64, &'a RunOutcome>, PairingError> {
    let mut map = HashMap::new();
    for o in runs {
        if map.insert(o.seed, o).is_some() {
            return Err(PairingError::DuplicateSeed { seed: o.seed, side });
        }
    }
    Ok(map)
}

/// Pairs `row`'s runs with `reference`'s by seed (in `row`'s order; runs without a partner
/// are counted as unpaired) and compares them.
pub fn paired(reference: &[RunOutcome], row: &[RunOutcome]) -> Result<Paired, PairingError> {
    let refs = by_seed(reference, "reference")?;
    by_seed(row, "row")?;
    let pairs: Vec<(&RunOutcome, &RunOutcome)> = row
        .iter()
        .filter_map(|o| refs.get(&o.seed).map(|r| (o, *r)))
        .collect();
    let test = |m| PairedTest::of(m, &pairs);
    Ok(Paired {
        seeds: pairs.len(),
        unpaired: reference.len() + row.len() - 2 * pairs.len(),
        row_found: pairs.iter().filter(|(o, _)| o.found).count(),
        reference_found: pairs.iter().filter(|(_, r)| r.found).count(),
        length: test(Metric::Length),
        turns: test(Metric::Turns),
        convergence: test(Metric::Convergence),
    })
}

/// A row's comparison with the reference and the sentence that says it.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    pub paired: Paired,
    pub sentence: String,
}

/// [`paired`] and [`Paired::sentence`] in one call: what the workbench's verdict and
/// `compare --reference` show for `row` (named `name`) against `reference`.
pub fn verdict(
    reference: &[RunOutcome],
    row: &[RunOutcome],
    name: &str,
) -> Result<Verdict, PairingError> {
    let paired = paired(reference, row)?;
    let sentence = paired.sentence(name);
    Ok(Verdict { paired, sentence })
}

impl Paired {
    pub fn get(&self, m: Metric) -> &PairedTest {
        match m {
            Metric::Length => &self.length,
            Metric::Turns => &self.turns,
            Metric::Convergence => &self.convergence,
        }
    }

    /// One plain sentence, every clause with both directions and the ties: "B is shorter
    /// on 14, longer on 2, the same length on 4 of 20 seeds, p = 0.00427; has fewer turns
    /// on 9, more on 8, equal on 3 of 20 seeds, p = 0.410; converges earlier on 2, later
    /// on 1, at the same iteration on 1 of the 4 seeds where both found the same length,
    /// p = 0.750 (lengths differ on 16 seeds)."
    pub fn sentence(&self, name: &str) -> String {
        let n = self.seeds;
        if n == 0 {
            return format!("{name} shares no seed with the reference: nothing to compare.");
        }
        let mut clauses = Vec::new();
        if self.row_found < n || self.reference_found < n {
            clauses.push(format!(
                "finds a path on {} of {n} seeds (the reference on {})",
                self.row_found, self.reference_found
            ));
        }
        for m in Metric::ALL {
            clauses.push(self.get(m).clause(m, n));
        }
        format!("{name} {}.", clauses.join("; "))
    }
}

/// McNemar's exact test of paired successes: the two-sided p-value of `b` seeds where only
/// the row found a path against `c` where only the reference did (the seeds where both or
/// neither found one say nothing about the difference). Under the null each of the
/// n = b + c discordant seeds goes either way with probability ½: p = min(1, 2·P(X ≤
/// min(b, c))), X ~ Binomial(n, ½), summed in logarithms so that no term underflows.
pub fn mcnemar_p(b: usize, c: usize) -> f64 {
    let n = b + c;
    let m = b.min(c);
    let ln2 = std::f64::consts::LN_2;
    // ln C(n, k) − n·ln 2 for k = 0..=m, then their log-sum-exp.
    let mut ln_choose = 0.0;
    let mut terms = Vec::with_capacity(m + 1);
    for k in 0..=m {
        if k > 0 {
            ln_choose += ((n - k + 1) as f64).ln() - (k as f64).ln();
        }
        terms.push(ln_choose - n as f64 * ln2);
    }
    let top = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let tail = top.exp() * terms.iter().map(|t| (t - top).exp()).sum::<f64>();
    (2.0 * tail).min(1.0)
}

/// A p-value in text, to three significant digits: "p = 0.0287", "p = 0.410", "p =
/// 0.00123"; below 0.001 in scientific notation ("p = 4.12e-5", as short as 0.00123 so
/// that a table column fits either); "p = 1" from 0.9995 up. A rounded "p = 0.03" would
/// hide whether a result sits on the usual 0.05 line or well inside it.
pub fn p_text(p: f64) -> String {
    format!("p = {}", p_digits(p))
}

/// The number of [`p_text`].
pub fn p_digits(p: f64) -> String {
    if p.is_nan() {
        return "—".into();
    }
    if p >= 0.9995 {
        return "1".into();
    }
    if p <= 0.0 {
        return "0".into();
    }
    // The exponent after rounding to three digits: 0.09996 is 1.00e-1, not 9.996e-2.
    let sci = format!("{p:.2e}");
    let exponent: i32 = sci
        .split_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    if exponent < -3 {
        sci
    } else {
        let decimals = (2 - exponent) as usize;
        format!("{p:.decimals$}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// McNemar's exact p against the binomial tail counted with exact integers (n ≤ 60),
    /// and at hand-computed values.
    #[test]
    fn mcnemar_matches_the_exact_binomial_tail() {
        let choose = |n: u128, k: u128| (0..k).fold(1u128, |acc, i| acc * (n - i) / (i + 1));
        for n in 0..=60usize {
            for b in 0..=n {
                let c = n - b;
                let m = b.min(c) as u128;
                let tail: u128 = (0..=m).map(|k| choose(n as u128, k)).sum();
                let exact = (2.0 * tail as f64 / 2f64.powi(n as i32)).min(1.0);
                let p = mcnemar_p(b, c);
                assert!(
                    (p - exact).abs() <= 1e-12 * exact.max(1e-300),
                    "b {b} c {c}: {p} against {exact}"
                );
            }
        }
        // 0 against 6: 2/64; 1 against 9: 2·11/1024; no discordant seed: 1.
        assert!((mcnemar_p(0, 6) - 0.031_25).abs() < 1e-15);
        assert!((mcnemar_p(9, 1) - 22.0 / 1024.0).abs() < 1e-15);
        assert_eq!(mcnemar_p(0, 0), 1.0);
        // Far past where 2⁻ⁿ underflows, the tail is still there.
        let p = mcnemar_p(500, 700);
        assert!(p > 0.0 && p < 1e-7, "{p}");
    }

    /// Every 2ⁿ sign assignment of `ranks` counted one by one: an independent check of
    /// the dynamic programme (small n only).
    fn brute_force_p(ranks: &[f64], w_plus: f64) -> f64 {
        let n = ranks.len();
        let (mut below, mut above) = (0u64, 0u64);
        for mask in 0u64..(1 << n) {
            let s: f64 = (0..n)
                .filter(|i| mask >> i & 1 == 1)
                .map(|i| ranks[i])
                .sum();
            below += u64::from(s <= w_plus + 1e-9);
            above += u64::from(s >= w_plus - 1e-9);
        }
        (2.0 * below.min(above) as f64 / (1u64 << n) as f64).min(1.0)
    }

    #[test]
    fn scipy_documented_corn_example_exact_and_normal() {
        // scipy.stats.wilcoxon's docstring (Fisher's cross- vs self-fertilised corn,
        // Wilcoxon 1945): wilcoxon(d) → (24.0, 0.041259765625), exact;
        // wilcoxon(d, method='approx') → (24.0, 0.04088813291185591), no continuity
        // correction (scipy's default there).
        let d = [
            6., 8., 14., 16., 23., 24., 28., 29., 41., -48., 49., 56., 60., -67., 75.,
        ];
        let t = signed_rank(&d);
        assert_eq!((t.n, t.w_minus, t.w_plus), (15, 24.0, 96.0));
        assert_eq!(t.method, Method::Exact);
        assert_eq!(t.p, 0.041259765625);
        let normal = normal_p(t.w_plus, t.n, 0.0, false);
        assert!((normal - 0.04088813291185591).abs() < 1e-12, "{normal}");
        // By hand, with the continuity correction: mean 15·16/4 = 60, variance
        // 15·16·31/24 = 310, z = (|96 − 60| − 0.5)/√310 = 2.01627, and a normal table's
        // Φ(2.0163) = 0.978114 gives 2·(1 − Φ(z)) = 0.04377.
        let corrected = normal_p(t.w_plus, t.n, 0.0, true);
        assert!((corrected - 0.04377).abs() < 1e-5, "{corrected}");
    }

    #[test]
    #[allow(clippy::approx_constant)] // 3.14 is a patient's score, not π
    fn r_documented_depression_example() {
        // R's ?wilcox.test (Hollander & Wolfe 1973, p. 29): paired x − y, alternative
        // "greater" gives V = 40, p = 0.01953 (exact, 10/512); two-sided is twice that.
        let x = [1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30];
        let y = [0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29];
        let d: Vec<f64> = x.iter().zip(&y).map(|(a, b)| a - b).collect();
        let t = signed_rank(&d);
        assert_eq!(t.w_plus, 40.0);
        assert_eq!(t.p, 20.0 / 512.0);
    }

    #[test]
    fn no_positive_difference_is_a_plus_zero_w_plus() {
        // All negative, and none at all: W⁺ is +0 (an empty sum of f64 is −0 in Rust,
        // which serde_json writes as -0.0).
        for d in [&[-1.0, -2.5, -2.5][..], &[][..], &[0.0, 0.0][..]] {
            let t = signed_rank(d);
            assert!(
                t.w_plus == 0.0 && t.w_plus.is_sign_positive(),
                "{d:?}: {}",
                t.w_plus
            );
            assert_eq!(serde_json::to_string(&t.w_plus).unwrap(), "0.0");
        }
    }

    #[test]
    fn hand_worked_small_cases() {
        // Five positive differences: W⁻ = 0 happens for one of 32 sign patterns; two-sided
        // p = 2/32.
        assert_eq!(signed_rank(&[1., 2., 3., 4., 5.]).p, 0.0625);
        // Zeros are dropped: the same as above.
        let t = signed_rank(&[0., 1., 2., 0., 3., 4., 5.]);
        assert_eq!((t.n, t.p), (5, 0.0625));
        // Nothing but zeros: no evidence either way.
        let t = signed_rank(&[0., 0.]);
        assert_eq!((t.n, t.p), (0, 1.0));
        // A symmetric sample sits at the centre: p = 1.
        assert_eq!(signed_rank(&[1., -1., 2., -2.]).p, 1.0);
        // Ties: |d| = 1, 1, 2 get ranks 1.5, 1.5, 3; all positive, W⁺ = 6 is the maximum,
        // reached by one of 8 sign patterns: p = 2/8.
        let t = signed_rank(&[1., 1., 2.]);
        assert_eq!((t.w_plus, t.p), (6.0, 0.25));
    }

    #[test]
    fn exact_matches_brute_force_with_ties_and_infinities() {
        let samples: [&[f64]; 4] = [
            &[3., -1., 4., 1., -5., 9., 2., -6., 5., 3., 5.],
            &[
                1.,
                1.,
                1.,
                -1.,
                2.,
                2.,
                -3.,
                f64::INFINITY,
                f64::INFINITY,
                0.5,
            ],
            &[
                -2.,
                -2.,
                -2.,
                -2.,
                7.,
                f64::NEG_INFINITY,
                1.,
                1.,
                0.25,
                -0.25,
                3.,
                8.,
            ],
            &[
                0.1, 0.2, -0.3, 0.4, -0.5, 0.6, 0.7, -0.8, 0.9, 1.0, 1.1, -1.2, 1.3, 1.4,
            ],
        ];
        for d in samples {
            let t = signed_rank(d);
            let nonzero: Vec<f64> = d.iter().copied().filter(|v| *v != 0.0).collect();
            let abs: Vec<f64> = nonzero.iter().map(|v| v.abs()).collect();
            let ranks = ranks_by(&abs, |a, b| a.total_cmp(b));
            assert_eq!(t.p, brute_force_p(&ranks, t.w_plus), "{d:?}");
            assert_eq!(t.w_plus + t.w_minus, (t.n * (t.n + 1)) as f64 / 2.0);
        }
    }

    #[test]
    fn tie_correction_is_the_variance_of_the_tied_ranks() {
        // Under the null each rank joins W⁺ with probability ½: Var W⁺ = Σ r²/4. The
        // closed form n(n+1)(2n+1)/24 − Σ(t³ − t)/48 must equal it for any tie pattern.
        let abs = [1., 1., 2., 3., 3., 3., 4., 5., 5., 5., 5., 6.];
        let ranks = ranks_by(&abs, |a: &f64, b: &f64| a.total_cmp(b));
        let direct: f64 = ranks.iter().map(|r| r * r).sum::<f64>() / 4.0;
        let n = ranks.len() as f64;
        let closed = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term(&ranks) / 48.0;
        assert!((direct - closed).abs() < 1e-9, "{direct} vs {closed}");
        assert_eq!(
            tie_term(&ranks),
            (8 - 2) as f64 + (27 - 3) as f64 + (64 - 4) as f64
        );
    }

    #[test]
    fn normal_approximation_above_fifty_is_close_to_the_exact_distribution() {
        // 60 differences with ties: the normal p (used above 50) against the exact
        // permutation p of the same ranks (the dynamic programme run past its limit).
        let d: Vec<f64> = (1..=60)
            .map(|i| {
                let m = ((i * 7) % 13) as f64;
                if i % 3 == 0 { -m - 1.0 } else { m + 1.0 }
            })
            .collect();
        let t = signed_rank(&d);
        assert_eq!((t.n, t.method), (60, Method::Normal));
        let abs: Vec<f64> = d.iter().map(|v| v.abs()).collect();
        let ranks = ranks_by(&abs, |a, b| a.total_cmp(b));
        let doubled: Vec<usize> = ranks.iter().map(|r| (2.0 * r) as usize).collect();
        let exact = exact_p(&doubled, (2.0 * t.w_plus) as usize);
        assert!(t.p > 0.001 && t.p < 0.5, "a telling sample: {}", t.p);
        assert!(
            (t.p - exact).abs() < 0.01,
            "normal {} vs exact {exact}",
            t.p
        );
    }

    fn run(seed: u64, length: Option<f64>, turns: usize, convergence: usize) -> RunOutcome {
        RunOutcome {
            seed,
            found: length.is_some(),
            length,
            turns: length.map(|_| turns),
            convergence: length.map(|_| convergence),
            seconds: 0.0,
            moves: 0,
            curve: None,
        }
    }

    #[test]
    fn wins_losses_and_ties_count_failures_as_worse() {
        let reference = [
            run(1, Some(30.0), 5, 10),
            run(2, Some(30.0), 5, 10),
            run(3, None, 0, 0),
            run(4, Some(31.0), 4, 8),
            run(5, None, 0, 0),
        ];
        // Row: seed 1 shorter, 2 the same length summed differently, 3 found where the
        // reference failed, 4 failed where it found, 5 both failed.
        let row = [
            run(1, Some(29.0), 6, 12),
            run(2, Some(30.000000000000004), 5, 9),
            run(3, Some(40.0), 9, 50),
            run(4, None, 0, 0),
            run(5, None, 0, 0),
        ];
        let p = paired(&reference, &row).unwrap();
        assert_eq!(
            (p.seeds, p.unpaired, p.row_found, p.reference_found),
            (5, 0, 3, 3)
        );
        let wlt = |t: &PairedTest| (t.wins, t.losses, t.ties);
        assert_eq!(wlt(&p.length), (2, 1, 2));
        assert_eq!(wlt(&p.turns), (1, 2, 2));
        // Convergence only where both found the same length: seed 2 alone (9 against 10).
        assert_eq!(wlt(&p.convergence), (1, 0, 0));
        assert_eq!(p.convergence.n, 1);
        assert_eq!(
            p.convergence.left_out,
            Some(LeftOut {
                lengths_differ: 1,
                no_path: 3
            })
        );
        assert_eq!((p.length.n, p.turns.n), (5, 5));
        assert_eq!((p.length.left_out, p.turns.left_out), (None, None));
        // Length: d = −1, +∞ (4), −∞ (3): ranks 1, 2.5, 2.5 → W⁺ = 2.5.
        assert_eq!(p.length.test.w_plus, 2.5);
        assert_eq!(p.length.test.n, 3);
    }

    #[test]
    fn pairs_by_seed_and_refuses_duplicates() {
        let reference = [run(1, Some(30.0), 5, 10), run(2, Some(30.0), 5, 10)];
        let row = [run(2, Some(29.0), 5, 10), run(3, Some(29.0), 5, 10)];
        let p = paired(&reference, &row).unwrap();
        assert_eq!((p.seeds, p.unpaired), (1, 2));
        assert_eq!(p.length.wins, 1);
        let twice = [run(1, Some(30.0), 5, 10), run(1, Some(31.0), 5, 10)];
        assert_eq!(
            paired(&reference, &twice).unwrap_err().to_string(),
            "seed 1 appears twice among the row's runs"
        );
    }

    #[test]
    fn the_sentence_names_both_directions_and_pairs_convergence_over_equal_lengths() {
        let reference: Vec<RunOutcome> = (0..10).map(|s| run(s, Some(30.0), 5, 10)).collect();
        // Seeds 0–5 the same length (convergence 8, 8, 8, 8, 12, 10), 6–8 shorter, 9
        // longer; turns 4, 4, 6 on seeds 0–2, else 5.
        let row: Vec<RunOutcome> = (0..10u64)
            .map(|s| {
                let length = match s {
                    0..=5 => 30.0,
                    6..=8 => 29.0,
                    _ => 31.0,
                };
                let turns = [4, 4, 6].get(s as usize).copied().unwrap_or(5);
                let convergence = [8, 8, 8, 8, 12, 10].get(s as usize).copied().unwrap_or(1);
                run(s, Some(length), turns, convergence)
            })
            .collect();
        let v = verdict(&reference, &row, "B").unwrap();
        // Length: −1 three times, +1 once, all rank 2.5: one positive sign of four, two-
        // sided p = 2·5/16. Turns: −1, −1, +1: p = 2·4/8, capped at 1. Convergence over the
        // six equal-length seeds: −2 four times, +2 once (a tie dropped): p = 2·6/32.
        assert_eq!(v.paired.length.p(), 0.625);
        assert_eq!(v.paired.convergence.p(), 0.375);
        assert_eq!(
            v.sentence,
            "B is shorter on 3, longer on 1, the same length on 6 of 10 seeds, p = 0.625; \
has fewer turns on 2, more on 1, equal on 7 of 10 seeds, p = 1; converges earlier on 4, later \
on 1, at the same iteration on 1 of the 6 seeds where both found the same length, p = 0.375 \
(lengths differ on 4 seeds)."
        );
        let failing: Vec<RunOutcome> = (0..10).map(|s| run(s, None, 0, 0)).collect();
        let v = verdict(&reference, &failing, "C").unwrap();
        assert_eq!(
            v.sentence,
            "C finds a path on 0 of 10 seeds (the reference on 10); is shorter on 0, longer \
on 10, the same length on 0 of 10 seeds, p = 0.00195; has fewer turns on 0, more on 10, equal \
on 0 of 10 seeds, p = 0.00195; convergence not compared: both found the same length on none \
of the 10 seeds (one side or both found no path on 10 seeds)."
        );
    }

    #[test]
    fn a_reference_that_mostly_fails_gives_no_convergence_wins() {
        // The reference finds a path on 3 of 12 seeds; the row on all, converging at
        // iteration 1 every time. Before convergence was paired over equal lengths only,
        // every failed reference run counted as a convergence win.
        let reference: Vec<RunOutcome> = (0..12)
            .map(|s| run(s, (s < 3).then_some(30.0), 5, 40))
            .collect();
        let row: Vec<RunOutcome> = (0..12).map(|s| run(s, Some(30.0), 5, 1)).collect();
        let p = paired(&reference, &row).unwrap();
        let c = &p.convergence;
        assert_eq!((c.n, c.wins, c.losses, c.ties), (3, 3, 0, 0));
        assert_eq!(c.left_out.unwrap().no_path, 9);
        assert_eq!(c.n + c.left_out.unwrap().total(), p.seeds);
        let json = serde_json::to_value(c).unwrap();
        assert_eq!(json["n"], 3);
        assert_eq!(json["nonzero"], 3);
        assert_eq!(json["left_out"]["no_path"], 9);
    }

    #[test]
    fn p_values_keep_three_significant_digits() {
        for (p, text) in [
            (0.0287, "p = 0.0287"),
            (0.69, "p = 0.690"),
            (0.09996, "p = 0.100"),
            (0.001234, "p = 0.00123"),
            (0.000412, "p = 4.12e-4"),
            (0.9994, "p = 0.999"),
            (0.9995, "p = 1"),
            (1.0, "p = 1"),
            (0.0, "p = 0"),
        ] {
            assert_eq!(p_text(p), text, "{p}");
        }
        // Short enough for a table column either way.
        assert!(p_digits(1.234e-17).chars().count() <= 9);
    }
}

//! The Friedman test with Conover's post-hoc comparisons, as F-race uses them (Birattari
//! et al., "A racing algorithm for configuring metaheuristics", GECCO 2002; Conover,
//! "Practical nonparametric statistics", 3rd ed., section 5.8). Level α = 0.05.
//!
//! Input: a rank matrix, `b` blocks (instances) × `k` treatments (candidates), ranks 1..k
//! within each block, ties given their average rank. With `R_j` the rank sum of candidate
//! j, `A = Σ r_ij²` and `C = b·k·(k+1)²/4`:
//!
//! - statistic `T = (k − 1)·Σ_j (R_j − b(k+1)/2)² / (A − C)`, approximately χ²(k − 1) when
//!   all candidates are alike; the race goes on to pairwise tests only when
//!   `T > χ²_{0.95}(k − 1)`;
//! - candidate j is worse than the best (smallest rank sum) h when
//!   `R_j − R_h > t_{0.975, (b−1)(k−1)} · √(2b·(A − Σ_j R_j²/b) / ((b − 1)(k − 1)))`.
//!
//! When every block ranks the candidates the same way the square root is 0, and every
//! candidate with a larger rank sum than the best is worse.

/// z quantiles of the standard normal distribution used below.
const Z_95: f64 = 1.644_853_626_951_472_2;
const Z_975: f64 = 1.959_963_984_540_054;

/// χ²_{0.95}(ν) for ν = 1..10 (exact to 3 decimals); Wilson–Hilferty beyond.
const CHI2_95: [f64; 10] = [
    3.841, 5.991, 7.815, 9.488, 11.070, 12.592, 14.067, 15.507, 16.919, 18.307,
];
/// t_{0.975}(ν) for ν = 1..10; a Cornish–Fisher expansion beyond.
const T_975: [f64; 10] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
];

/// The 95 % quantile of χ² with `df` degrees of freedom.
pub fn chi2_95(df: usize) -> f64 {
    if (1..=CHI2_95.len()).contains(&df) {
        return CHI2_95[df - 1];
    }
    let v = df.max(1) as f64;
    let h = 2.0 / (9.0 * v);
    v * (1.0 - h + Z_95 * h.sqrt()).powi(3)
}

/// The 97.5 % quantile of Student's t with `df` degrees of freedom.
pub fn t_975(df: usize) -> f64 {
    if (1..=T_975.len()).contains(&df) {
        return T_975[df - 1];
    }
    let v = df.max(1) as f64;
    let z = Z_975;
    z + (z.powi(3) + z) / (4.0 * v)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * v * v)
        + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / (384.0 * v.powi(3))
}

/// Ranks 1..n of `keys` within one block (smaller is better), ties averaged.
pub fn ranks_by<T>(keys: &[T], cmp: impl Fn(&T, &T) -> std::cmp::Ordering) -> Vec<f64> {
    let mut order: Vec<usize> = (0..keys.len()).collect();
    order.sort_by(|&a, &b| cmp(&keys[a], &keys[b]));
    let mut ranks = vec![0.0; keys.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i + 1;
        while j < order.len() && cmp(&keys[order[i]], &keys[order[j]]).is_eq() {
            j += 1;
        }
        // Positions i..j (0-based) share ranks i+1..=j: their mean.
        let mean = (i + 1 + j) as f64 / 2.0;
        for &o in &order[i..j] {
            ranks[o] = mean;
        }
        i = j;
    }
    ranks
}

/// The outcome of one test.
#[derive(Clone, Debug, PartialEq)]
pub struct Friedman {
    pub statistic: f64,
    /// χ²_{0.95}(k − 1): the statistic must exceed it for any candidate to be dropped.
    pub threshold: f64,
    pub rank_sums: Vec<f64>,
    /// Candidates (indices into the columns) found worse than the best.
    pub worse: Vec<usize>,
    /// The post-hoc critical difference of rank sums (0 when every block agrees).
    pub critical_difference: f64,
    /// Kendall's coefficient of concordance W = T / (b (k − 1)), tie-corrected as T is: 1
    /// when every block (every map and seed) ranks the candidates alike, 0 when the blocks'
    /// rankings cancel out. `None` when there is nothing to rank (fewer than two candidates
    /// or blocks, or every run tied).
    pub kendall_w: Option<f64>,
}

/// Runs the test on `ranks` (one row per block, one column per candidate).
pub fn friedman(ranks: &[Vec<f64>]) -> Friedman {
    let b = ranks.len();
    let k = ranks.first().map_or(0, Vec::len);
    let mut rank_sums = vec![0.0; k];
    let mut a = 0.0;
    for row in ranks {
        for (j, r) in row.iter().enumerate() {
            rank_sums[j] += r;
            a += r * r;
        }
    }
    let (bf, kf) = (b as f64, k as f64);
    let c = bf * kf * (kf + 1.0).powi(2) / 4.0;
    let threshold = chi2_95(k.saturating_sub(1));
    let mut result = Friedman {
        statistic: 0.0,
        threshold,
        worse: Vec::new(),
        critical_difference: f64::INFINITY,
        rank_sums: rank_sums.clone(),
        kendall_w: None,
    };
    // Fewer than two candidates or blocks, or all ties everywhere: nothing to tell apart.
    if k < 2 || b < 2 || a - c <= 1e-12 {
        return result;
    }
    let centre = bf * (kf + 1.0) / 2.0;
    let spread: f64 = rank_sums.iter().map(|r| (r - centre).powi(2)).sum();
    result.statistic = (kf - 1.0) * spread / (a - c);
    result.kendall_w = Some(result.statistic / (bf * (kf - 1.0)));
    if result.statistic <= threshold {
        return result;
    }
    let df = (b - 1) * (k - 1);
    let sum_sq: f64 = rank_sums.iter().map(|r| r * r).sum();
    let inner = (2.0 * bf * (a - sum_sq / bf) / df as f64).max(0.0);
    result.critical_difference = t_975(df) * inner.sqrt();
    let best = rank_sums.iter().copied().fold(f64::INFINITY, f64::min);
    result.worse = (0..k)
        .filter(|&j| {
            let diff = rank_sums[j] - best;
            diff > result.critical_difference && diff > 1e-12
        })
        .collect();
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kendalls_w_is_one_when_the_blocks_agree_and_zero_when_they_cancel() {
        let agree = vec![vec![1.0, 2.0, 3.0]; 4];
        assert!((friedman(&agree).kendall_w.unwrap() - 1.0).abs() < 1e-12);
        let cancel = vec![vec![1.0, 2.0, 3.0], vec![3.0, 2.0, 1.0]];
        assert!(friedman(&cancel).kendall_w.unwrap().abs() < 1e-12);
        // Textbook case (no ties): S = Σ(R_j − b(k+1)/2)² = 2 + 0 + 2 over b = 2, k = 3, so
        // W = 12 S / (b² (k³ − k)) = 48 / 96.
        let half = vec![vec![1.0, 2.0, 3.0], vec![2.0, 1.0, 3.0]];
        let w = friedman(&half).kendall_w.unwrap();
        let (r, centre) = ([3.0f64, 3.0, 6.0], 4.0);
        let s_sum: f64 = r.iter().map(|x| (x - centre).powi(2)).sum();
        assert!((w - 12.0 * s_sum / (4.0 * 24.0)).abs() < 1e-12, "{w}");
        assert_eq!(friedman(&[vec![1.5, 1.5], vec![1.5, 1.5]]).kendall_w, None);
    }

    #[test]
    fn quantiles_match_tables() {
        assert_eq!(chi2_95(1), 3.841);
        // Wilson–Hilferty: χ²_{0.95}(20) = 31.410, (30) = 43.773.
        assert!((chi2_95(20) - 31.410).abs() < 0.05, "{}", chi2_95(20));
        assert!((chi2_95(30) - 43.773).abs() < 0.05, "{}", chi2_95(30));
        // t_{0.975}(11) = 2.201, (30) = 2.042, (120) = 1.980.
        assert!((t_975(11) - 2.201).abs() < 0.002, "{}", t_975(11));
        assert!((t_975(30) - 2.042).abs() < 0.002);
        assert!((t_975(120) - 1.980).abs() < 0.002);
    }

    #[test]
    fn ties_get_their_mean_rank() {
        let r = ranks_by(&[3.0, 1.0, 3.0, 2.0], |a: &f64, b: &f64| a.total_cmp(b));
        assert_eq!(r, vec![3.5, 1.0, 3.5, 2.0]);
        let r = ranks_by(&[5.0, 5.0, 5.0], |a: &f64, b: &f64| a.total_cmp(b));
        assert_eq!(r, vec![2.0, 2.0, 2.0]);
    }

    #[test]
    fn known_example() {
        // Conover's example 5.8.1 shape, worked by hand: 4 blocks, 3 candidates.
        let ranks = vec![
            vec![1.0, 2.0, 3.0],
            vec![1.0, 3.0, 2.0],
            vec![1.0, 2.0, 3.0],
            vec![1.0, 2.0, 3.0],
        ];
        let f = friedman(&ranks);
        assert_eq!(f.rank_sums, vec![4.0, 9.0, 11.0]);
        // A = 4·14 = 56, C = 4·3·16/4 = 48, Σ(R − 8)² = 16 + 1 + 9 = 26, T = 2·26/8 = 6.5.
        assert!((f.statistic - 6.5).abs() < 1e-12);
        assert!(f.statistic > f.threshold);
        // Post hoc: df = 6, t = 2.447, A − ΣR²/b = 56 − 218/4 = 1.5, √(2·4·1.5/6) = √2.
        assert!((f.critical_difference - 2.447 * 2f64.sqrt()).abs() < 1e-9);
        assert_eq!(f.worse, vec![1, 2]);
    }

    #[test]
    fn alike_candidates_are_kept() {
        let ranks = vec![
            vec![1.0, 2.0, 3.0],
            vec![3.0, 1.0, 2.0],
            vec![2.0, 3.0, 1.0],
        ];
        let f = friedman(&ranks);
        assert_eq!(f.statistic, 0.0);
        assert!(f.worse.is_empty());
        let ties = vec![vec![1.5, 1.5]; 5];
        assert!(friedman(&ties).worse.is_empty());
    }

    #[test]
    fn unanimous_blocks_drop_every_loser() {
        let f = friedman(&vec![vec![1.0, 2.0]; 4]);
        assert_eq!(f.statistic, 4.0);
        assert_eq!(f.critical_difference, 0.0);
        assert_eq!(f.worse, vec![1]);
        assert!(
            friedman(&vec![vec![1.0, 2.0]; 3]).worse.is_empty(),
            "T = 3 < 3.841"
        );
    }
}

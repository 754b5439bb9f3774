//! The three objectives of a colony row (SPEC 7): the mean gap above A* (with the success
//! rate beside it, since the gap is over the runs that found a path), the mean turns, and
//! the cost — mean ant moves per run, counted and so the same on every machine (seconds
//! go beside it, never into it). A row is dominated when another row is no worse on all
//! three and better on one, at equal success rate: a row that fails more often is not
//! comparable by means over fewer paths.

use super::Optimum;
use super::stats::TrialStats;
use serde::Serialize;

/// One row's point in the three objectives (smaller is better for each).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Objectives {
    pub success_rate: f64,
    /// Mean gap of the found paths above the A* length, in percent (`None`: no path found,
    /// or no optimum).
    pub gap: Option<f64>,
    /// Mean turns of the found paths.
    pub turns: Option<f64>,
    /// Mean ant moves per run.
    pub cost: f64,
}

impl Objectives {
    pub fn of(stats: &TrialStats, optimum: &Optimum) -> Objectives {
        Objectives {
            success_rate: stats.success_rate,
            gap: stats.gap(optimum).mean,
            turns: stats.turns_mean,
            cost: stats.moves_per_run,
        }
    }

    fn values(&self) -> Option<[f64; 3]> {
        Some([self.gap?, self.turns?, self.cost])
    }

    /// True when `self` is no worse than `other` on all three objectives and better on
    /// one, at the same success rate (a row without a path is never compared).
    pub fn dominates(&self, other: &Objectives) -> bool {
        let (Some(a), Some(b)) = (self.values(), other.values()) else {
            return false;
        };
        if !same(self.success_rate, other.success_rate) {
            return false;
        }
        let no_worse = a.iter().zip(&b).all(|(x, y)| x <= y || same(*x, *y));
        let better = a.iter().zip(&b).any(|(x, y)| x < y && !same(*x, *y));
        no_worse && better
    }
}

/// Equal within rounding: a mean summed in another order is the same mean.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// For each point, the index of a point that dominates it — one that no other point
/// dominates when there is one (a member of the front), else the first — or `None`.
pub fn dominated_by(points: &[Objectives]) -> Vec<Option<usize>> {
    let dominators = |i: usize| -> Vec<usize> {
        (0..points.len())
            .filter(|&j| j != i && points[j].dominates(&points[i]))
            .collect()
    };
    let all: Vec<Vec<usize>> = (0..points.len()).map(dominators).collect();
    all.iter()
        .map(|ds| {
            ds.iter()
                .copied()
                .find(|&j| all[j].is_empty())
                .or(ds.first().copied())
        })
        .collect()
}

/// The indices of the points no other point dominates (the front), in order.
pub fn front(points: &[Objectives]) -> Vec<usize> {
    dominated_by(points)
        .iter()
        .enumerate()
        .filter(|(_, d)| d.is_none())
        .map(|(i, _)| i)
        .collect()
}

/// Non-dominated sorting: each point's depth under `dominates` (0 for the front, 1 for the
/// front of the rest, …).
pub fn depths<T>(points: &[T], dominates: impl Fn(&T, &T) -> bool) -> Vec<usize> {
    let n = points.len();
    let mut depth = vec![usize::MAX; n];
    let mut level = 0;
    let mut left: Vec<usize> = (0..n).collect();
    while !left.is_empty() {
        let layer: Vec<usize> = left
            .iter()
            .copied()
            .filter(|&i| {
                !left
                    .iter()
                    .any(|&j| j != i && dominates(&points[j], &points[i]))
            })
            .collect();
        // Dominance is a strict partial order, so some point of a finite set is maximal.
        debug_assert!(!layer.is_empty());
        if layer.is_empty() {
            break;
        }
        for &i in &layer {
            depth[i] = level;
        }
        left.retain(|i| !layer.contains(i));
        level += 1;
    }
    depth
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(success: f64, gap: f64, turns: f64, cost: f64) -> Objectives {
        Objectives {
            success_rate: success,
            gap: Some(gap),
            turns: Some(turns),
            cost,
        }
    }

    #[test]
    fn dominance_needs_no_worse_everywhere_better_somewhere_and_equal_success() {
        let a = p(1.0, 1.0, 5.0, 100.0);
        assert!(a.dominates(&p(1.0, 2.0, 5.0, 100.0)));
        assert!(!a.dominates(&a), "not better on any");
        assert!(!a.dominates(&p(1.0, 0.5, 6.0, 100.0)), "a trade-off");
        assert!(
            !a.dominates(&p(0.9, 2.0, 6.0, 200.0)),
            "another success rate"
        );
        let none = Objectives {
            success_rate: 0.0,
            gap: None,
            turns: None,
            cost: 10.0,
        };
        assert!(!a.dominates(&none) && !none.dominates(&a));
        // Rounding is no difference.
        assert!(!p(1.0, 1.0, 5.0, 100.0).dominates(&p(1.0, 1.0 + 1e-12, 5.0, 100.0)));
    }

    #[test]
    fn dominated_by_names_a_front_member_and_the_front_is_what_is_left() {
        let points = [
            p(1.0, 2.0, 6.0, 300.0), // dominated by 1 and 2
            p(1.0, 1.0, 5.0, 200.0), // dominated by 2
            p(1.0, 0.5, 4.0, 100.0), // the front
            p(1.0, 0.0, 9.0, 900.0), // the front: the smallest gap
        ];
        assert_eq!(dominated_by(&points), [Some(2), Some(2), None, None]);
        assert_eq!(front(&points), [2, 3]);
        assert_eq!(
            depths(&points, Objectives::dominates),
            [2, 1, 0, 0],
            "0 below 1 below 2"
        );
        // Brute force: a point is in the front exactly when nothing dominates it.
        for (i, d) in dominated_by(&points).iter().enumerate() {
            let any = points.iter().any(|q| q.dominates(&points[i]));
            assert_eq!(d.is_some(), any);
            if let Some(j) = d {
                assert!(points[*j].dominates(&points[i]));
            }
        }
    }
}

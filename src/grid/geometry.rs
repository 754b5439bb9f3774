//! Lengths, distances and turns of paths, and the legality check every planner is held to.

use super::{Diagonal, Dir, Grid, Pos};
use std::f64::consts::SQRT_2;
use thiserror::Error;

/// Euclidean distance between cell centres.
pub fn euclidean(a: Pos, b: Pos) -> f64 {
    let dr = a.row as f64 - b.row as f64;
    let dc = a.col as f64 - b.col as f64;
    (dr * dr + dc * dc).sqrt()
}

/// Octile distance: the length of the shortest 8-connected path on an empty map.
pub fn octile(a: Pos, b: Pos) -> f64 {
    let dr = a.row.abs_diff(b.row) as f64;
    let dc = a.col.abs_diff(b.col) as f64;
    let (lo, hi) = if dr < dc { (dr, dc) } else { (dc, dr) };
    hi - lo + lo * SQRT_2
}

/// Sum of step costs (1 orthogonal, √2 diagonal). Non-adjacent consecutive cells are
/// measured by their Euclidean distance; [`check_path`] rejects them.
pub fn path_length(path: &[Pos]) -> f64 {
    // An empty sum of f64 is -0.0, which prints as "-0.000000" for a path from S to S.
    path.windows(2).map(|w| euclidean(w[0], w[1])).sum::<f64>() + 0.0
}

/// Number of direction changes along the path (k straight segments give k − 1 turns).
pub fn turns(path: &[Pos]) -> usize {
    let dirs: Vec<(isize, isize)> = path
        .windows(2)
        .map(|w| {
            (
                w[1].row as isize - w[0].row as isize,
                w[1].col as isize - w[0].col as isize,
            )
        })
        .collect();
    dirs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// Why a path is not a legal answer to a planning problem.
#[derive(Debug, Error, PartialEq)]
pub enum PathCheckError {
    #[error("path is empty")]
    Empty,
    #[error("path starts at {found}, not at the start {expected}")]
    WrongStart { expected: Pos, found: Pos },
    #[error("path ends at {found}, not at the target {expected}")]
    WrongEnd { expected: Pos, found: Pos },
    #[error("step {index} to {pos} is outside the map or on an obstacle")]
    Blocked { index: usize, pos: Pos },
    #[error("step {index} from {from} to {to} is not a single move")]
    NotAdjacent { index: usize, from: Pos, to: Pos },
    #[error("step {index} from {from} to {to} breaks the {rule} diagonal rule")]
    RuleBroken {
        index: usize,
        from: Pos,
        to: Pos,
        rule: Diagonal,
    },
    #[error("cell {pos} is visited twice")]
    Revisit { pos: Pos },
}

/// Checks that `path` goes from `start` to `target` through free cells by single moves that
/// `rule` allows, visiting no cell twice.
pub fn check_path(
    grid: &Grid,
    path: &[Pos],
    start: Pos,
    target: Pos,
    rule: Diagonal,
) -> Result<(), PathCheckError> {
    let (&first, &last) = match (path.first(), path.last()) {
        (Some(f), Some(l)) => (f, l),
        _ => return Err(PathCheckError::Empty),
    };
    if first != start {
        return Err(PathCheckError::WrongStart {
            expected: start,
            found: first,
        });
    }
    if last != target {
        return Err(PathCheckError::WrongEnd {
            expected: target,
            found: last,
        });
    }
    let mut seen = std::collections::HashSet::new();
    for (index, &p) in path.iter().enumerate() {
        if !grid.is_free(p) {
            return Err(PathCheckError::Blocked { index, pos: p });
        }
        if !seen.insert(p) {
            return Err(PathCheckError::Revisit { pos: p });
        }
    }
    for (i, w) in path.windows(2).enumerate() {
        let (from, to) = (w[0], w[1]);
        let Some(d) = Dir::between(from, to) else {
            return Err(PathCheckError::NotAdjacent {
                index: i + 1,
                from,
                to,
            });
        };
        if !grid.can_step(from, d, rule) {
            return Err(PathCheckError::RuleBroken {
                index: i + 1,
                from,
                to,
                rule,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(r: usize, c: usize) -> Pos {
        Pos::new(r, c)
    }

    #[test]
    fn octile_and_euclidean() {
        assert_eq!(octile(p(0, 0), p(0, 0)), 0.0);
        assert!((octile(p(0, 0), p(3, 5)) - (2.0 + 3.0 * SQRT_2)).abs() < 1e-12);
        assert!((euclidean(p(0, 0), p(3, 4)) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn turns_count_direction_changes() {
        assert_eq!(turns(&[]), 0);
        assert_eq!(turns(&[p(0, 0)]), 0);
        assert_eq!(turns(&[p(0, 0), p(0, 1), p(0, 2)]), 0);
        // right, right, down-right, down: 3 segments, 2 turns.
        assert_eq!(turns(&[p(0, 0), p(0, 1), p(0, 2), p(1, 3), p(2, 3)]), 2);
        // zig-zag: every step changes direction.
        assert_eq!(turns(&[p(0, 0), p(1, 1), p(1, 2), p(2, 3), p(2, 4)]), 3);
    }

    #[test]
    fn length_sums_steps() {
        assert!(
            path_length(&[Pos::new(3, 3)]).is_sign_positive(),
            "S = T is +0"
        );
        let path = [p(0, 0), p(1, 1), p(1, 2)];
        assert!((path_length(&path) - (1.0 + SQRT_2)).abs() < 1e-12);
    }

    #[test]
    fn check_path_catches_each_fault() {
        let mut g = Grid::new(3, 3);
        g.set_blocked(p(0, 1), true);
        let (s, t) = (p(0, 0), p(2, 2));
        assert_eq!(
            check_path(&g, &[s, p(1, 1), t], s, t, Diagonal::NoCornerCut),
            Err(PathCheckError::RuleBroken {
                index: 1,
                from: s,
                to: p(1, 1),
                rule: Diagonal::NoCornerCut
            })
        );
        assert!(check_path(&g, &[s, p(1, 1), t], s, t, Diagonal::OneFree).is_ok());
        assert!(check_path(&g, &[s, p(1, 0), p(2, 1), t], s, t, Diagonal::NoCornerCut).is_ok());
        assert!(matches!(
            check_path(&g, &[s, p(0, 1), t], s, t, Diagonal::Always),
            Err(PathCheckError::Blocked { .. })
        ));
        assert!(matches!(
            check_path(&g, &[s, p(2, 2)], s, t, Diagonal::Always),
            Err(PathCheckError::NotAdjacent { .. })
        ));
        assert!(matches!(
            check_path(&g, &[p(1, 0), t], s, t, Diagonal::Always),
            Err(PathCheckError::WrongStart { .. })
        ));
        assert_eq!(
            check_path(&g, &[], s, t, Diagonal::Always),
            Err(PathCheckError::Empty)
        );
        assert!(matches!(
            check_path(&g, &[s, p(1, 0), s, p(1, 1), t], s, t, Diagonal::Always),
            Err(PathCheckError::Revisit { .. })
        ));
    }
}

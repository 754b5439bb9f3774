//! Properties every baseline must have on random maps under all four diagonal rules:
//! legal paths, equal optimal lengths (A* = Dijkstra = JPS = fewest-turns), BFS's fewest
//! steps, fewest-turns' turn count, and agreement on unreachable targets.

use antlab::grid::{Diagonal, Grid, Pos, check_path};
use antlab::search::{Algo, SearchResult, plan};
use proptest::prelude::*;
use std::collections::VecDeque;

/// A random map up to 16×16 with a random obstacle density, and free start and target.
fn problem() -> impl Strategy<Value = (Grid, Pos, Pos)> {
    (1usize..=16, 1usize..=16, 0.0f64..0.5)
        .prop_flat_map(|(rows, cols, density)| {
            (
                Just(rows),
                Just(cols),
                prop::collection::vec(prop::bool::weighted(density), rows * cols),
                0..rows * cols,
                0..rows * cols,
            )
        })
        .prop_map(|(rows, cols, mut blocked, s, t)| {
            blocked[s] = false;
            blocked[t] = false;
            let g = Grid::from_blocked(rows, cols, blocked);
            let (s, t) = (g.pos(s), g.pos(t));
            (g, s, t)
        })
}

/// Fewest steps from `s` to `t`, by a plain BFS written independently of the crate.
fn fewest_steps(g: &Grid, s: Pos, t: Pos, rule: Diagonal) -> Option<usize> {
    let mut dist = vec![usize::MAX; g.len()];
    let mut queue = VecDeque::from([s]);
    dist[g.index(s)] = 0;
    while let Some(p) = queue.pop_front() {
        if p == t {
            return Some(dist[g.index(p)]);
        }
        for (_, q) in g.moves(p, rule) {
            if dist[g.index(q)] == usize::MAX {
                dist[g.index(q)] = dist[g.index(p)] + 1;
                queue.push_back(q);
            }
        }
    }
    None
}

fn all(g: &Grid, s: Pos, t: Pos, rule: Diagonal) -> Vec<SearchResult> {
    Algo::ALL.iter().map(|&a| plan(a, g, s, t, rule)).collect()
}

fn check_all(g: &Grid, s: Pos, t: Pos, rule: Diagonal) -> Result<(), TestCaseError> {
    let results = all(g, s, t, rule);
    let by = |a: Algo| &results[Algo::ALL.iter().position(|&x| x == a).unwrap()];
    let steps = fewest_steps(g, s, t, rule);
    let astar = by(Algo::AStar);
    prop_assert_eq!(astar.found, steps.is_some());
    for r in &results {
        prop_assert_eq!(
            r.found,
            astar.found,
            "{} disagrees with A* on reachability",
            r.algo
        );
        if !r.found {
            prop_assert!(r.path.is_empty() && r.length == 0.0 && r.turns == 0);
            continue;
        }
        if let Err(e) = check_path(g, &r.path, s, t, rule) {
            return Err(TestCaseError::fail(format!("{}: {e}", r.algo)));
        }
        prop_assert!(r.length.is_finite());
        if r.algo.is_optimal() {
            prop_assert!(
                (r.length - astar.length).abs() < 1e-9,
                "{} length {} vs A* {}",
                r.algo,
                r.length,
                astar.length
            );
        } else {
            prop_assert!(r.length >= astar.length - 1e-9, "{} beats A*", r.algo);
        }
    }
    if let Some(steps) = steps {
        let bfs = by(Algo::Bfs);
        prop_assert_eq!(bfs.path.len() - 1, steps);
        for r in &results {
            prop_assert!(r.path.len() > steps, "{} has fewer steps than BFS", r.algo);
        }
        prop_assert!(by(Algo::FewestTurns).turns <= astar.turns);
        prop_assert!(by(Algo::FewestTurns).turns <= by(Algo::Jps).turns);
        prop_assert!(by(Algo::FewestTurns).turns <= by(Algo::Dijkstra).turns);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn baselines_agree_on_random_maps((g, s, t) in problem()) {
        for rule in Diagonal::ALL {
            check_all(&g, s, t, rule)?;
        }
    }

    #[test]
    fn walled_off_target_is_unreachable_for_all((g, s, _t) in problem(), ring_at in 0usize..64) {
        // Surround a target with a closed ring of obstacles (the map is grown to fit it).
        let rows = g.rows().max(3) + 3;
        let cols = g.cols().max(3) + 3;
        let mut big = Grid::new(rows, cols);
        for p in (0..g.len()).map(|i| g.pos(i)) {
            big.set_blocked(p, !g.is_free(p));
        }
        let tr = 1 + ring_at % (rows - 2);
        let tc = 1 + (ring_at / 7) % (cols - 2);
        let t = Pos::new(tr, tc);
        big.set_blocked(t, false);
        for d in antlab::grid::Dir::ALL {
            if let Some(q) = big.step(t, d) {
                big.set_blocked(q, true);
            }
        }
        prop_assume!(big.is_free(s) && s != t);
        for rule in Diagonal::ALL {
            for r in all(&big, s, t, rule) {
                prop_assert!(!r.found, "{} found a path into a walled cell", r.algo);
                prop_assert!(r.path.is_empty());
                prop_assert_eq!(r.length, 0.0);
            }
        }
    }
}

#[test]
fn start_equal_to_target_is_a_one_cell_path() {
    let g = Grid::new(3, 4);
    let p = Pos::new(1, 2);
    for rule in Diagonal::ALL {
        for r in all(&g, p, p, rule) {
            assert!(r.found, "{}", r.algo);
            assert_eq!(r.path, vec![p]);
            assert_eq!(r.length, 0.0);
            assert_eq!(r.turns, 0);
        }
    }
}

#[test]
fn diagonal_squeeze_depends_on_the_rule() {
    // S#
    // #T   only `always` may squeeze between the two blocks.
    let mut g = Grid::new(2, 2);
    g.set_blocked(Pos::new(0, 1), true);
    g.set_blocked(Pos::new(1, 0), true);
    let (s, t) = (Pos::new(0, 0), Pos::new(1, 1));
    for rule in Diagonal::ALL {
        for r in all(&g, s, t, rule) {
            assert_eq!(r.found, rule == Diagonal::Always, "{} {rule}", r.algo);
        }
    }
}

#[test]
fn fewest_turns_prefers_one_bend_among_equal_lengths() {
    // On an open map, (0,0) -> (2,4) is 2 diagonal and 2 straight steps in any order: all
    // equally long, and one turn is the fewest.
    let g = Grid::new(5, 5);
    let r = plan(
        Algo::FewestTurns,
        &g,
        Pos::new(0, 0),
        Pos::new(2, 4),
        Diagonal::NoCornerCut,
    );
    assert!(r.found);
    assert_eq!(r.turns, 1);
    assert!((r.length - (2.0 + 2.0 * std::f64::consts::SQRT_2)).abs() < 1e-12);
}

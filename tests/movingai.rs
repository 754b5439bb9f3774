//! The optimal baselines against Sturtevant's MovingAI benchmarks (read at test time from
//! `../shared/benchmarks/movingai/`, see its SOURCE.md; ignored when it is absent): A*, Dijkstra, JPS and fewest-turns
//! must each find the printed optimal length of every problem of the small maps, and of an
//! evenly spread sample (with the longest problem) of each 512×512 map, under MovingAI's
//! rule, no corner cutting.

use antlab::grid::{Diagonal, Map, Neighbourhood, Scenario, check_path, parse_scen};
use antlab::search::{Algo, plan_with};
use std::path::PathBuf;

/// Problems checked per 512×512 map and per optimal planner (SOURCE.md's independent check
/// used 151).
const SAMPLE_512: usize = 151;

fn bench_dir() -> PathBuf {
    crate::common::shared::movingai()
}

/// `k` indices spread evenly over `0..n`, plus `must` (the longest problem).
fn spread(n: usize, k: usize, must: usize) -> Vec<usize> {
    let mut v: Vec<usize> = if k >= n || k < 2 {
        (0..n).collect()
    } else {
        (0..k).map(|i| i * (n - 1) / (k - 1)).collect()
    };
    v.push(must);
    v.sort_unstable();
    v.dedup();
    v
}

/// SOURCE.md: agree to one unit in the last printed digit, or to a relative 1e-5.
fn agrees(s: &Scenario, length: f64) -> bool {
    let err = (length - s.optimal).abs();
    err <= s.printed_tolerance() || err <= 1e-5 * s.optimal
}

/// Checks `algos` on the chosen problems of one map; `sample` limits the problems per
/// algorithm (None = all).
fn check(map_file: &str, scen_file: &str, plan: &[(Algo, Option<usize>)]) {
    let dir = bench_dir();
    let map = Map::load(&dir.join(map_file)).unwrap_or_else(|e| panic!("{e}"));
    let scen_path = dir.join(scen_file);
    let text = std::fs::read_to_string(&scen_path)
        .unwrap_or_else(|e| panic!("{}: {e}", scen_path.display()));
    let scens = parse_scen(&text, scen_file).unwrap_or_else(|e| panic!("{e}"));
    assert!(!scens.is_empty(), "{scen_file} has no problems");
    let longest = (0..scens.len())
        .max_by(|&a, &b| scens[a].optimal.total_cmp(&scens[b].optimal))
        .unwrap_or(0);
    let nb = Neighbourhood::new(&map.grid, Diagonal::NoCornerCut);
    let mut failures = Vec::new();
    let mut checked = 0;
    for &(algo, sample) in plan {
        let chosen = match sample {
            Some(k) => spread(scens.len(), k, longest),
            None => (0..scens.len()).collect(),
        };
        for i in chosen {
            let s = &scens[i];
            s.check_against(&map.grid, scen_file)
                .unwrap_or_else(|e| panic!("{e}"));
            let r = plan_with(algo, &map.grid, &nb, s.start, s.goal);
            checked += 1;
            let legal = check_path(&map.grid, &r.path, s.start, s.goal, Diagonal::NoCornerCut);
            if !r.found || legal.is_err() || !agrees(s, r.length) {
                failures.push(format!(
                    "{scen_file}:{} {algo}: found {} length {} expected {} ({:?})",
                    s.line, r.found, r.length, s.optimal_text, legal
                ));
            }
        }
    }
    assert!(checked > 0);
    assert!(
        failures.is_empty(),
        "{} of {checked} checks failed, first: {:#?}",
        failures.len(),
        &failures[..failures.len().min(10)]
    );
}

const OPTIMAL: [Algo; 4] = [Algo::AStar, Algo::Dijkstra, Algo::Jps, Algo::FewestTurns];

fn every_problem() -> Vec<(Algo, Option<usize>)> {
    OPTIMAL.iter().map(|&a| (a, None)).collect()
}

fn sample_512() -> Vec<(Algo, Option<usize>)> {
    OPTIMAL.iter().map(|&a| (a, Some(SAMPLE_512))).collect()
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn dao_arena() {
    check("arena.map", "arena.map.scen", &every_problem());
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn dao_den312d() {
    check("den312d.map", "den312d.map.scen", &every_problem());
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn dao_den101d() {
    check("den101d.map", "den101d.map.scen", &every_problem());
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn cities_berlin_0_256() {
    check(
        "Berlin_0_256.map",
        "Berlin_0_256.map.scen",
        &every_problem(),
    );
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn mapf_maze_32_32_2() {
    check(
        "maze-32-32-2.map",
        "maze-32-32-2-random-1.scen",
        &every_problem(),
    );
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn mapf_room_32_32_4() {
    check(
        "room-32-32-4.map",
        "room-32-32-4-random-1.scen",
        &every_problem(),
    );
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn mazes_maze512_32_0_sample() {
    check("maze512-32-0.map", "maze512-32-0.map.scen", &sample_512());
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn random_random512_10_0_sample() {
    check(
        "random512-10-0.map",
        "random512-10-0.map.scen",
        &sample_512(),
    );
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn rooms_8room_000_sample() {
    check("8room_000.map", "8room_000.map.scen", &sample_512());
}

#[test]
fn spread_is_even_and_keeps_the_longest() {
    assert_eq!(spread(10, 3, 7), vec![0, 4, 7, 9]);
    assert_eq!(spread(3, 5, 1), vec![0, 1, 2]);
    assert_eq!(spread(1000, 151, 999).len(), 151);
}

//! A*, JPS and fewest-turns on the 512×512 MovingAI maps (the three longest problems of
//! each, read from `../shared/benchmarks/movingai/` at bench time), and the nodes each
//! expands: JPS's jump points against A*'s cells.

use antlab::grid::{Diagonal, Map, Neighbourhood, Pos, parse_scen};
use antlab::search::{Algo, plan_with};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

const MAPS: [(&str, &str); 3] = [
    ("maze512-32-0.map", "maze512-32-0.map.scen"),
    ("random512-10-0.map", "random512-10-0.map.scen"),
    ("8room_000.map", "8room_000.map.scen"),
];
const LONGEST: usize = 3;

fn load(map: &str, scen: &str) -> (Map, Vec<(Pos, Pos)>) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/benchmarks/movingai");
    let m =
        Map::load(&dir.join(map)).unwrap_or_else(|e| panic!("{e} (looked in {})", dir.display()));
    let text = std::fs::read_to_string(dir.join(scen)).unwrap_or_else(|e| panic!("{scen}: {e}"));
    let mut all = parse_scen(&text, scen).unwrap_or_else(|e| panic!("{e}"));
    all.sort_by(|a, b| b.optimal.total_cmp(&a.optimal));
    let problems = all
        .iter()
        .take(LONGEST)
        .map(|s| (s.start, s.goal))
        .collect();
    (m, problems)
}

fn search(c: &mut Criterion) {
    for (map_file, scen_file) in MAPS {
        let (map, problems) = load(map_file, scen_file);
        let nb = Neighbourhood::new(&map.grid, Diagonal::NoCornerCut);
        let expanded = |algo| -> usize {
            problems
                .iter()
                .map(|&(s, t)| plan_with(algo, &map.grid, &nb, s, t).expanded)
                .sum()
        };
        let (a, j) = (expanded(Algo::AStar), expanded(Algo::Jps));
        eprintln!(
            "{map_file}: {LONGEST} longest problems, expanded A* {a}, JPS {j}, JPS/A* {:.5}",
            j as f64 / a as f64
        );
        let mut group = c.benchmark_group(map_file);
        group.sample_size(10);
        for algo in [Algo::AStar, Algo::Jps, Algo::FewestTurns] {
            group.bench_function(algo.name(), |b| {
                b.iter(|| {
                    for &(s, t) in &problems {
                        black_box(plan_with(algo, &map.grid, &nb, s, t));
                    }
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, search);
criterion_main!(benches);

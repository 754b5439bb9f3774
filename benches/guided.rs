//! The guided optimum (`colony::guided_optimum`) on the public 20×20 maps where it has the
//! most to do — the structural ones (classic_yiqun, rps_test3, rps_test4, dvnam_image_data2),
//! one where every guided walk dies (dvnam_image_data3) — and maps/u-trap.txt, with the
//! states each needs. Maps are read from `../shared/maps-found/` at bench time.

use antlab::colony::{Budget, Config, guided_optimum};
use antlab::grid::{Map, Pos};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;

const PUBLIC: [&str; 5] = [
    "classic_yiqun_20x20.txt",
    "rps_test3_20x20.txt",
    "rps_test4_20x20.txt",
    "dvnam_image_data2_20x20.txt",
    "dvnam_image_data3_20x20.txt",
];

fn problems() -> Vec<(String, Map, Pos, Pos)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut out: Vec<(String, Map, Pos, Pos)> = PUBLIC
        .iter()
        .map(|name| {
            let file = root.join("../shared/maps-found").join(name);
            let m = Map::load(&file).unwrap_or_else(|e| panic!("{e}"));
            let (s, t) = (
                Pos::new(0, 0),
                Pos::new(m.grid.rows() - 1, m.grid.cols() - 1),
            );
            (name.trim_end_matches("_20x20.txt").to_string(), m, s, t)
        })
        .collect();
    let m = Map::load(&root.join("maps/u-trap.txt")).unwrap_or_else(|e| panic!("{e}"));
    let (s, t) = (m.start.unwrap(), m.target.unwrap());
    out.push(("u-trap".into(), m, s, t));
    out
}

fn guided(c: &mut Criterion) {
    let config = Config::default();
    let budget = Budget::default();
    let mut group = c.benchmark_group("guided_optimum");
    group.sample_size(10);
    for (name, map, s, t) in problems() {
        let r = guided_optimum(&map.grid, s, t, &config, &budget);
        eprintln!(
            "{name}: {:?}, {} states, {} expanded",
            r.outcome.lower_bound(),
            r.states,
            r.expanded
        );
        group.bench_function(&name, |b| {
            b.iter(|| black_box(guided_optimum(&map.grid, s, t, &config, &budget)))
        });
    }
    group.finish();
}

criterion_group!(benches, guided);
criterion_main!(benches);

//! Colony speed: a whole MsAACO run (M = 50, K = 100) on the 20×20 map on one thread and on
//! all cores, and the time per ant step from 20×20 to 100×100 to 512×512 (criterion's
//! throughput is in ant steps, so its "elem/s" is ant steps per second).

use antlab::colony::{Colony, Config, Variant};
use antlab::grid::{Grid, Map, Pos};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn paper20() -> (Grid, Pos, Pos) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/paper20.txt");
    let m = Map::load(&path).expect("maps/paper20.txt");
    (m.grid, m.start.unwrap(), m.target.unwrap())
}

/// A seeded random map with ~`density` obstacles and free corners (S top-left, T
/// bottom-right). A small xorshift keeps the bench independent of any RNG crate's streams.
fn random_map(side: usize, density: f64, seed: u64) -> (Grid, Pos, Pos) {
    let mut x = seed.max(1);
    let mut g = Grid::new(side, side);
    for r in 0..side {
        for c in 0..side {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let u = (x >> 11) as f64 / (1u64 << 53) as f64;
            g.set_blocked(Pos::new(r, c), u < density);
        }
    }
    let (s, t) = (Pos::new(0, 0), Pos::new(side - 1, side - 1));
    g.set_blocked(s, false);
    g.set_blocked(t, false);
    (g, s, t)
}

fn moves_of(grid: &Grid, s: Pos, t: Pos, config: &Config) -> u64 {
    let mut c = Colony::new(grid, s, t, config.clone(), 1).unwrap();
    c.run();
    c.moves()
}

fn whole_run(c: &mut Criterion) {
    let (grid, s, t) = paper20();
    let config = Config::variant(Variant::MsAaco);
    let moves = moves_of(&grid, s, t, &config);
    let mut group = c.benchmark_group("msaaco_m50_k100_paper20");
    group.throughput(Throughput::Elements(moves));
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    group.bench_function("1 thread", |b| {
        b.iter(|| {
            one.install(|| {
                let mut c = Colony::new(&grid, s, t, config.clone(), 1).unwrap();
                black_box(c.run())
            })
        })
    });
    group.bench_function("all cores", |b| {
        b.iter(|| {
            let mut c = Colony::new(&grid, s, t, config.clone(), 1).unwrap();
            black_box(c.run())
        })
    });
    group.finish();
}

fn per_step_scaling(c: &mut Criterion) {
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut config = Config::variant(Variant::MsAaco);
    config.params.ants = 20;
    config.params.iterations = 10;
    let mut group = c.benchmark_group("ant_step_1_thread");
    for (name, (grid, s, t)) in [
        ("20x20 (paper20)", paper20()),
        ("100x100 random 10%", random_map(100, 0.10, 7)),
        ("512x512 random 10%", random_map(512, 0.10, 7)),
    ] {
        let moves = moves_of(&grid, s, t, &config);
        group.throughput(Throughput::Elements(moves));
        group.bench_function(name, |b| {
            b.iter(|| {
                one.install(|| {
                    let mut c = Colony::new(&grid, s, t, config.clone(), 1).unwrap();
                    black_box(c.run())
                })
            })
        });
    }
    group.finish();
}

criterion_group!(benches, whole_run, per_step_scaling);
criterion_main!(benches);

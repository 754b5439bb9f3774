//! Colony speed (issue 13). Criterion's throughput is in ant moves, so its "elem/s" is ant
//! moves per second and the time is per run.
//! - `run_m50_k100`: a whole MsAACO run (M = 50, K = 100) on the 20×20 map with traps the
//!   Python peer is measured on, on one and on two threads, and on the bundled paper20.
//! - `dead_end_m50_k100`: `dead_end = die` against `backtrack` on three maps with traps.
//! - `map_size_m20_k10`: the cost per move on 20×20 against MovingAI's random512-10-0
//!   (a problem of optimal length ~150), with and without building the colony, and with
//!   the colony of the last run restarted (what a batch of runs pays per run).
//!
//! The shared maps are read from `../shared/` beside the checkout, as the tests read them.

use antlab::colony::{Colony, Config, DeadEnd, Variant};
use antlab::grid::{Grid, Map, Pos, parse_scen};
use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main,
};
use std::hint::black_box;
use std::path::{Path, PathBuf};

struct Problem {
    grid: Grid,
    start: Pos,
    target: Pos,
}

fn manifest() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn shared(rel: &str) -> PathBuf {
    let p = manifest().join("../shared").join(rel);
    assert!(
        p.exists(),
        "the colony bench needs {} (../shared beside the checkout)",
        p.display()
    );
    p
}

/// A native map; S and T from the map, else its top-left and bottom-right corners.
fn native(path: &Path) -> Problem {
    let m = Map::load(path).unwrap_or_else(|e| panic!("{e}"));
    let corner = Pos::new(m.grid.rows() - 1, m.grid.cols() - 1);
    Problem {
        start: m.start.unwrap_or(Pos::new(0, 0)),
        target: m.target.unwrap_or(corner),
        grid: m.grid,
    }
}

/// random512-10-0, the first problem of bucket 37 (optimal length 150.38).
fn random512() -> Problem {
    let map = Map::load(&shared("benchmarks/movingai/random512-10-0.map")).unwrap();
    let scen = shared("benchmarks/movingai/random512-10-0.map.scen");
    let problems = parse_scen(&std::fs::read_to_string(&scen).unwrap(), "scen").unwrap();
    let p = problems
        .iter()
        .find(|p| p.bucket == 37)
        .expect("bucket 37 in random512-10-0.map.scen");
    assert!((p.optimal - 150.38).abs() < 0.01, "{}", p.optimal);
    Problem {
        grid: map.grid,
        start: p.start,
        target: p.goal,
    }
}

fn traps20() -> Problem {
    native(&shared("peer-aco/maps/grid20_traps.txt"))
}

fn config(ants: usize, iterations: usize, dead_end: DeadEnd) -> Config {
    let mut c = Config::variant(Variant::MsAaco);
    c.params.ants = ants;
    c.params.iterations = iterations;
    c.strategies.dead_end = dead_end;
    c
}

fn colony(p: &Problem, config: &Config) -> Colony {
    Colony::new(&p.grid, p.start, p.target, config.clone(), 1).unwrap()
}

fn moves_of(p: &Problem, config: &Config) -> u64 {
    let mut c = colony(p, config);
    c.run();
    c.moves()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

/// One bench of whole runs (the colony built inside the timing) on `threads` threads.
fn bench_run(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    p: &Problem,
    config: &Config,
    threads: usize,
) {
    let pool = pool(threads);
    group.throughput(Throughput::Elements(moves_of(p, config)));
    group.bench_function(name, |b| {
        b.iter(|| pool.install(|| black_box(colony(p, config).run())))
    });
}

fn whole_run(c: &mut Criterion) {
    let mut group = c.benchmark_group("run_m50_k100");
    let msaaco = config(50, 100, DeadEnd::Die);
    let traps = traps20();
    bench_run(&mut group, "grid20_traps 1 thread", &traps, &msaaco, 1);
    bench_run(&mut group, "grid20_traps 2 threads", &traps, &msaaco, 2);
    let paper20 = native(&manifest().join("maps/paper20.txt"));
    bench_run(&mut group, "paper20 1 thread", &paper20, &msaaco, 1);
    group.finish();
}

fn dead_ends(c: &mut Criterion) {
    let mut group = c.benchmark_group("dead_end_m50_k100");
    for (name, p) in [
        (
            "data3",
            native(&shared("maps-found/dvnam_image_data3_20x20.txt")),
        ),
        (
            "rps_test3",
            native(&shared("maps-found/rps_test3_20x20.txt")),
        ),
        ("u-trap", native(&manifest().join("maps/u-trap.txt"))),
    ] {
        for (what, dead_end) in [("die", DeadEnd::Die), ("backtrack", DeadEnd::Backtrack)] {
            let name = format!("{name} {what}");
            bench_run(&mut group, &name, &p, &config(50, 100, dead_end), 1);
        }
    }
    group.finish();
}

fn map_size(c: &mut Criterion) {
    let one = pool(1);
    let mut group = c.benchmark_group("map_size_m20_k10");
    group.sample_size(10);
    for (name, p) in [("20x20 traps", traps20()), ("512x512 random", random512())] {
        for (what, dead_end) in [("die", DeadEnd::Die), ("backtrack", DeadEnd::Backtrack)] {
            let config = config(20, 10, dead_end);
            group.throughput(Throughput::Elements(moves_of(&p, &config)));
            group.bench_function(format!("{name} {what} with set-up"), |b| {
                b.iter(|| one.install(|| black_box(colony(&p, &config).run())))
            });
            let mut kept = colony(&p, &config);
            group.bench_function(format!("{name} {what} restarted"), |b| {
                b.iter(|| {
                    one.install(|| {
                        kept.restart(1);
                        black_box(kept.run())
                    })
                })
            });
            group.bench_function(format!("{name} {what} run only"), |b| {
                b.iter_batched_ref(
                    || colony(&p, &config),
                    |c| one.install(|| black_box(c.run())),
                    BatchSize::LargeInput,
                )
            });
        }
    }
    group.finish();
}

criterion_group!(benches, whole_run, dead_ends, map_size);
criterion_main!(benches);

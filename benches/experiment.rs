//! Trials of 100 msaaco runs on maps/paper20.txt, on one thread and on every core:
//! criterion reports the throughput in runs per second (elements = runs).

use antlab::experiment::{Control, trials::trials};
use antlab::grid::Problem;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::time::Duration;

const RUNS: usize = 100;

fn paper20() -> Problem {
    Problem::bundled()
}

fn bench(c: &mut Criterion) {
    let instance = paper20();
    let config = antlab::preset::builtin::builtin("msaaco")
        .map(|p| p.config())
        .unwrap_or_default();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut group = c.benchmark_group("trials_100_msaaco_paper20");
    group.sample_size(10);
    group.warm_up_time(Duration::from_secs(1));
    group.measurement_time(Duration::from_secs(8));
    group.throughput(Throughput::Elements(RUNS as u64));
    for threads in [1, cores] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        group.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| {
                pool.install(|| trials(&instance, &config, 1, RUNS, Control::none()))
                    .expect("valid setup")
            })
        });
        if cores == 1 {
            break;
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

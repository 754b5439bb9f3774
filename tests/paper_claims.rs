//! The paper's headline claims, measured over 20 seeds on our own 20×20 and 30×30 maps with
//! the paper's parameters (M = 50, K = 100): MsAACO's mean best length is no worse than the
//! original ACO's, and its mean convergence iteration is lower. (The same measurement on
//! the public maps in ../shared/maps-found is reported in the issue notes, including the
//! maps where a claim does not hold.)

use antlab::colony::{Colony, Config, Variant};
use antlab::grid::Map;
use std::path::Path;

struct Summary {
    found: usize,
    mean_length: f64,
    mean_convergence: f64,
}

fn measure(map: &Map, variant: Variant) -> Summary {
    let (s, t) = (map.start.unwrap(), map.target.unwrap());
    let runs: Vec<_> = (1..=20u64)
        .map(|seed| {
            Colony::new(&map.grid, s, t, Config::variant(variant), seed)
                .unwrap()
                .run()
        })
        .filter(|r| r.found)
        .collect();
    let n = runs.len() as f64;
    Summary {
        found: runs.len(),
        mean_length: runs.iter().filter_map(|r| r.best_length).sum::<f64>() / n,
        mean_convergence: runs
            .iter()
            .filter_map(|r| r.convergence_iteration)
            .sum::<usize>() as f64
            / n,
    }
}

fn check(name: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("maps")
        .join(name);
    let map = Map::load(&path).unwrap();
    let aco = measure(&map, Variant::Aco);
    let ms = measure(&map, Variant::MsAaco);
    assert_eq!(
        ms.found, 20,
        "{name}: msaaco found a path in {} of 20 runs",
        ms.found
    );
    assert!(aco.found > 0, "{name}: aco never found a path");
    assert!(
        ms.mean_length <= aco.mean_length + 1e-9,
        "{name}: msaaco mean best length {} > aco {}",
        ms.mean_length,
        aco.mean_length
    );
    assert!(
        ms.mean_convergence < aco.mean_convergence,
        "{name}: msaaco mean convergence iteration {} ≥ aco {}",
        ms.mean_convergence,
        aco.mean_convergence
    );
}

#[test]
fn msaaco_beats_aco_on_our_20x20_map() {
    check("paper20.txt");
}

#[test]
fn msaaco_beats_aco_on_our_30x30_map() {
    check("paper30.txt");
}

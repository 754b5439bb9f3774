//! Invariants of every colony run, over many seeds, maps, variants and diagonal rules: the
//! reported path is legal, its length is the sum of its steps and never below the A*
//! optimum, its turns are counted right; an unreachable target ends with `found: false`;
//! the same seed gives the same JSON in two processes.

use crate::common::cli::{antlab, json};
use crate::common::root;
use antlab::colony::{Colony, Config, DeadEnd, Variant};
use antlab::grid::{Diagonal, Map, Pos, check_path, path_length, turns};
use antlab::search::{Algo, plan};
use std::path::PathBuf;

/// Our own maps, with their S and T.
fn own_maps() -> Vec<(String, Map, Pos, Pos)> {
    let mut out = Vec::new();
    for name in ["paper20", "paper30", "u-trap", "maze"] {
        let m = Map::load(&root().join("maps").join(format!("{name}.txt"))).unwrap();
        let (s, t) = (m.start.unwrap(), m.target.unwrap());
        out.push((name.to_string(), m, s, t));
    }
    out
}

/// Every third public 20×20/30×30 map, corner to corner.
fn public_maps() -> Vec<(String, Map, Pos, Pos)> {
    let mut out = Vec::new();
    let found = crate::common::shared::public_maps();
    let mut files: Vec<PathBuf> = std::fs::read_dir(&found)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    files.sort();
    for f in files.iter().step_by(3) {
        let m = Map::load(f).unwrap();
        let (s, t) = (
            Pos::new(0, 0),
            Pos::new(m.grid.rows() - 1, m.grid.cols() - 1),
        );
        if m.grid.is_free(s) && m.grid.is_free(t) {
            let name = f.file_name().unwrap().to_string_lossy().into_owned();
            out.push((name, m, s, t));
        }
    }
    out
}

#[test]
fn every_reported_path_is_legal_and_never_beats_astar_on_our_maps() {
    check_every_run(&own_maps());
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn every_reported_path_is_legal_and_never_beats_astar_on_the_public_maps() {
    let maps = public_maps();
    assert!(maps.len() >= 4, "too few maps: {}", maps.len());
    check_every_run(&maps);
}

/// Each variant under a diagonal rule, three seeds (the last backtracking) on each map: the
/// reported path is legal, its length is the sum of its steps and never below A*'s, its
/// turns are counted right, and most runs find one.
fn check_every_run(maps: &[(String, Map, Pos, Pos)]) {
    let mut runs = 0;
    let mut found = 0;
    for (name, map, s, t) in maps {
        for (vi, variant) in Variant::ALL.into_iter().enumerate() {
            let rule = Diagonal::ALL[vi % 4];
            let astar = plan(Algo::AStar, &map.grid, *s, *t, rule);
            for seed in 0..3u64 {
                let mut config = Config::variant(variant);
                config.params.ants = 15;
                config.params.iterations = 12;
                config.params.diagonal = rule;
                if seed == 2 {
                    config.strategies.dead_end = DeadEnd::Backtrack;
                }
                let r = Colony::new(&map.grid, *s, *t, config, seed).unwrap().run();
                runs += 1;
                assert_eq!(r.iterations.len(), 12);
                if !r.found {
                    assert!(r.path.is_empty() && r.best_length.is_none());
                    continue;
                }
                found += 1;
                let what = format!("{name} {variant:?} {rule} seed {seed}");
                assert!(astar.found, "{what}: colony found a path A* did not");
                check_path(&map.grid, &r.path, *s, *t, rule)
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                let len = r.best_length.unwrap();
                assert!((len - path_length(&r.path)).abs() < 1e-9, "{what}");
                assert!(
                    len >= astar.length - 1e-9,
                    "{what}: {len} < A* {}",
                    astar.length
                );
                assert_eq!(r.turns, Some(turns(&r.path)), "{what}");
            }
        }
    }
    assert!(
        found * 10 >= runs * 7,
        "only {found} of {runs} runs found a path"
    );
}

#[test]
fn unreachable_target_ends_found_false() {
    let m = Map::load(&root().join("maps/no-path.txt")).unwrap();
    let (s, t) = (m.start.unwrap(), m.target.unwrap());
    for variant in Variant::ALL {
        for dead_end in [DeadEnd::Die, DeadEnd::Backtrack] {
            let mut config = Config::variant(variant);
            config.params.ants = 20;
            config.params.iterations = 10;
            config.strategies.dead_end = dead_end;
            let r = Colony::new(&m.grid, s, t, config, 3).unwrap().run();
            assert!(!r.found);
            assert_eq!(r.iterations.len(), 10);
            assert!(
                r.iterations
                    .iter()
                    .all(|i| i.succeeded == 0 && i.dead == 20)
            );
        }
    }
    assert!(!plan(Algo::AStar, &m.grid, s, t, Diagonal::NoCornerCut).found);
}

/// The JSON of `antlab ARGS…` without its wall-clock time.
fn run_json(args: &[&str]) -> serde_json::Value {
    let mut v = json(&antlab(args));
    v.as_object_mut().unwrap().remove("seconds");
    v
}

#[test]
fn two_processes_with_the_same_seed_agree() {
    let map = root().join("maps/paper20.txt");
    let map = map.to_str().unwrap();
    let args = [
        "run",
        "--map",
        map,
        "--seed",
        "17",
        "--set",
        "iterations=30",
        "--json",
    ];
    let a = run_json(&args);
    let b = run_json(&args);
    assert_eq!(a, b);
    // The fixed SPEC 7 fields.
    for key in [
        "found",
        "best_length",
        "turns",
        "convergence_iteration",
        "seed",
        "path",
        "iterations",
    ] {
        assert!(a.get(key).is_some(), "missing {key}");
    }
    let it = &a["iterations"][0];
    for key in ["k", "best", "mean", "succeeded", "dead", "q0"] {
        assert!(it.get(key).is_some(), "iteration missing {key}");
    }
    assert_eq!(a["seed"], 17);
    assert_eq!(a["iterations"].as_array().unwrap().len(), 30);
    let c = run_json(&[
        "run",
        "--map",
        map,
        "--seed",
        "18",
        "--set",
        "iterations=30",
        "--json",
    ]);
    assert_ne!(a["iterations"], c["iterations"]);
}

#[test]
fn run_rejects_bad_sets_and_presets_with_one_line() {
    let map = root().join("maps/paper20.txt");
    let map = map.to_str().unwrap();
    for (args, needle) in [
        (
            vec!["--set", "rho=1"],
            "--set rho=1: rho = 1: must be in (0, 1)",
        ),
        (vec!["--set", "rhoo=0.1"], "unknown parameter \"rhoo\""),
        (vec!["--set", "ants"], "expected NAME=VALUE"),
        (vec!["--preset", "nosuch"], "nosuch: no such file"),
        (vec!["--start", "1,3"], "--start 1,3: on an obstacle"),
    ] {
        let mut all = vec!["run", "--map", map];
        all.extend(args.iter());
        let out = antlab(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{all:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{all:?}: {err}");
        assert!(!err.contains("panicked"));
    }
}

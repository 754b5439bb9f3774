//! The experiment commands through the binary: `trials --json` carries SPEC 7's fields,
//! `sweep` writes CSV/SVG that read back, `compare` lists every row, `tune` writes a preset
//! the workbench loads, `compare --reference` pairs rows like single runs, and bad flags are
//! one line with exit code 2. Runs are kept tiny.

use crate::common::cli::{antlab, json, stderr, stdout};
use crate::common::empty_scratch;
use serde_json::Value;
use std::path::PathBuf;

const SMALL: [&str; 4] = ["--set", "ants=12", "--set", "iterations=15"];

fn with_small<'a>(args: &[&'a str]) -> Vec<&'a str> {
    let mut v = args.to_vec();
    v.extend(SMALL);
    v
}

#[test]
fn trials_json_has_the_spec_fields() {
    let o = antlab(&with_small(&[
        "trials",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "5",
        "--seed",
        "3",
        "--json",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["runs"], 5);
    for group in ["length", "convergence"] {
        for key in ["best", "mean", "std"] {
            assert!(v[group][key].is_number(), "{group}.{key} in {v}");
        }
    }
    assert!(v["turns"]["best"].is_u64() && v["turns"]["mean"].is_number());
    assert!(v["success_rate"].is_number() && v["seconds_per_run"].is_number());
    assert!(v["optimum"]["length"].as_f64().unwrap() > 0.0);
    assert!(v["length"]["best"].as_f64() >= v["optimum"]["length"].as_f64());
    assert_eq!(v["seed"], 3);
}

#[test]
fn trials_on_an_unreachable_target_is_zero_success_and_exit_0() {
    let o = antlab(&with_small(&[
        "trials",
        "--map",
        "maps/no-path.txt",
        "--runs",
        "2",
        "--json",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["success_rate"], 0.0);
    assert!(v["length"]["best"].is_null() && v["optimum"]["length"].is_null());
}

#[test]
fn bad_param_and_bad_values_are_one_line_exit_2() {
    let cases: [(&[&str], &str); 5] = [
        (
            &[
                "sweep",
                "--map",
                "maps/paper20.txt",
                "--param",
                "rhoo",
                "--from",
                "0.1",
                "--to",
                "0.9",
                "--step",
                "0.1",
            ],
            "--param rhoo",
        ),
        (
            &[
                "sweep",
                "--map",
                "maps/paper20.txt",
                "--param",
                "rho",
                "--from",
                "0.5",
                "--to",
                "1",
                "--step",
                "0.25",
            ],
            "rho = 1",
        ),
        (
            &["trials", "--map", "maps/paper20.txt", "--runs", "0"],
            "--runs 0",
        ),
        (
            &[
                "compare",
                "--map",
                "maps/paper20.txt",
                "--presets",
                "msaaco,nope",
                "--runs",
                "1",
            ],
            "nope",
        ),
        (
            &[
                "tune",
                "--maps",
                "maps/paper20.txt",
                "--params",
                "a,ants",
                "--budget",
                "10",
            ],
            "--params ants",
        ),
    ];
    for (args, needle) in cases {
        let o = antlab(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(stdout(&o).is_empty(), "nothing runs before the error");
    }
}

#[test]
fn sweep_writes_csv_and_svg_with_one_row_per_value() {
    let dir = empty_scratch("experiment_cli/sweep_files");
    let csv = dir.join("rho.csv");
    let svg = dir.join("rho.svg");
    let (csv_s, svg_s) = (csv.display().to_string(), svg.display().to_string());
    let o = antlab(&with_small(&[
        "sweep",
        "--map",
        "maps/paper20.txt",
        "--param",
        "rho",
        "--from",
        "0.1",
        "--to",
        "0.9",
        "--step",
        "0.1",
        "--runs",
        "2",
        "--csv",
        &csv_s,
        "--svg",
        &svg_s,
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("(a) mean path length vs rho"), "{text}");
    let rows: Vec<f64> = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(rows, [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]);
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.starts_with("<svg") && svg.matches("<polyline").count() == 3);
}

#[test]
fn sweep_json_accepts_integer_params() {
    let o = antlab(&with_small(&[
        "sweep",
        "--map",
        "maps/paper20.txt",
        "--param",
        "ants",
        "--from",
        "4",
        "--to",
        "12",
        "--step",
        "4",
        "--runs",
        "2",
        "--json",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let values: Vec<f64> = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["value"].as_f64().unwrap())
        .collect();
    assert_eq!(values, [4.0, 8.0, 12.0]);
}

#[test]
fn compare_lists_every_baseline_and_preset() {
    let o = antlab(&with_small(&[
        "compare",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "2",
        "--presets",
        "aco,msaaco",
        "--json",
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let names = |key: &str, field: &str| -> Vec<String> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r[field].as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(
        names("baselines", "algo"),
        [
            "astar",
            "dijkstra",
            "bfs",
            "best-first",
            "jps",
            "trace",
            "fewest-turns"
        ]
    );
    assert_eq!(names("colonies", "name"), ["aco", "msaaco"]);
    let table = antlab(&with_small(&[
        "compare",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "2",
    ]));
    let text = stdout(&table);
    for name in ["astar", "jps", "fewest-turns", "aco1", "aco3", "msaaco"] {
        assert!(text.contains(name), "{name} missing in\n{text}");
    }
    // The reading of Eq. 3 in force where adaptive_heuristic is off, and only there.
    assert_eq!(
        v["eta_distance_without_adaptive_heuristic"],
        serde_json::json!({"aco": "step"})
    );
    assert!(text.contains("eta_distance = step (aco, aco1);"), "{text}");
    let target = antlab(&with_small(&[
        "compare",
        "--presets",
        "aco2,aco1",
        "--runs",
        "1",
        "--set",
        "eta_distance=target",
    ]));
    let text = stdout(&target);
    assert!(text.contains("eta_distance = target (aco1);"), "{text}");
    let adaptive = antlab(&with_small(&[
        "compare",
        "--presets",
        "msaaco",
        "--runs",
        "1",
    ]));
    assert!(!stdout(&adaptive).contains("eta_distance"), "η' replaces η");
}

#[test]
fn tune_writes_a_preset_the_workbench_loads_and_a_log() {
    let dir = empty_scratch("experiment_cli/tune");
    let out = dir.join("tuned.ron");
    let log = dir.join("race.txt");
    let (out_s, log_s) = (out.display().to_string(), log.display().to_string());
    let o = antlab(&with_small(&[
        "tune",
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--budget",
        "60",
        "--candidates",
        "6",
        "--out",
        &out_s,
        "--log",
        &log_s,
    ]));
    assert!(o.status.success(), "{}", stderr(&o));
    let preset = antlab::preset::Preset::load(&out).unwrap();
    assert_eq!(preset.name, "tuned");
    assert_eq!(preset.params.ants, 12, "the base's --set values are kept");
    let log = std::fs::read_to_string(&log).unwrap();
    assert!(log.contains("round 1") && log.contains("winner #"), "{log}");
    let run = antlab(&[
        "run",
        "--map",
        "maps/paper20.txt",
        "--preset",
        &out_s,
        "--json",
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
}

/// `compare --reference`: every other colony row carries the paired tests, and its
/// wins/losses/ties agree with the single runs (`antlab run --seed S`) of both presets.
const TINY: [&str; 4] = ["--set", "ants=10", "--set", "iterations=12"];

#[test]
fn compare_reference_pairs_every_other_row_like_single_runs() {
    let mut args = vec![
        "compare",
        "--map",
        "maps/paper30.txt",
        "--presets",
        "aco2",
        "--reference",
        "msaaco",
        "--runs",
        "6",
        "--seed",
        "4",
        "--json",
    ];
    args.extend(TINY);
    let v = json(&antlab(&args));
    assert_eq!(v["reference"], "msaaco");
    let rows = v["colonies"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["msaaco", "aco2"], "the reference is added first");
    assert!(
        rows[0].get("paired").is_none(),
        "the reference is not paired with itself"
    );
    let paired = &rows[1]["paired"];
    // Per seed, from single runs of each preset.
    let single = |preset: &str, seed: u64| {
        let seed = seed.to_string();
        let mut a = vec![
            "run",
            "--map",
            "maps/paper30.txt",
            "--preset",
            preset,
            "--seed",
            &seed,
            "--json",
        ];
        a.extend(TINY);
        json(&antlab(&a))
    };
    let mut expect = [[0usize; 3]; 3];
    let mut equal_lengths = 0;
    for seed in 4..10 {
        let (r, b) = (single("aco2", seed), single("msaaco", seed));
        let value = |v: &Value, key: &str| {
            v["found"]
                .as_bool()
                .unwrap()
                .then(|| v[key].as_f64().unwrap())
        };
        let same_length = matches!(
            (value(&r, "best_length"), value(&b, "best_length")),
            (Some(x), Some(y)) if (x - y).abs() <= 1e-9
        );
        equal_lengths += usize::from(same_length);
        for (m, key) in ["best_length", "turns", "convergence_iteration"]
            .iter()
            .enumerate()
        {
            // Convergence is compared only where both ended at the same length.
            if m == 2 && !same_length {
                continue;
            }
            let k = match (value(&r, key), value(&b, key)) {
                (Some(x), Some(y)) if (x - y).abs() < 1e-9 => 2,
                (Some(x), Some(y)) => usize::from(x > y),
                (None, Some(_)) => 1,
                (Some(_), None) => 0,
                (None, None) => 2,
            };
            expect[m][k] += 1;
        }
    }
    for (m, metric) in ["length", "turns", "convergence"].iter().enumerate() {
        let t = &paired[metric];
        let got = ["wins", "losses", "ties"].map(|k| t[k].as_u64().unwrap() as usize);
        assert_eq!(got, expect[m], "{metric}: {t}");
        let p = t["p"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&p), "{metric}: p = {p}");
        let n = t["n"].as_u64().unwrap() as usize;
        assert_eq!(n, if m == 2 { equal_lengths } else { 6 });
        assert_eq!(t["nonzero"].as_u64().unwrap() as usize, n - expect[m][2]);
        assert_eq!(t["method"], "exact");
    }
    let left_out = &paired["convergence"]["left_out"];
    let left: u64 = ["lengths_differ", "no_path"]
        .iter()
        .map(|k| left_out[k].as_u64().unwrap())
        .sum();
    assert_eq!(left as usize + equal_lengths, 6);
    assert_eq!(paired["seeds"], 6);
}

/// `maps/maze.txt` with three walls opened: routes of different lengths, and dead ends
/// where an ant that cannot step back dies.
const LOOPS: &str = "; loops: maps/maze.txt with three walls opened
#####################
#S#.....#...........#
#.#.###.#.#####.###.#
#.#...#...#...#.#.#.#
#.#########.#.#.#.#.#
#...........#.#.#.#.#
#######.#.###.#.#.#.#
#...#.#.#...#...#.#.#
#.#.#.#.###.#####.#.#
#.#.#.#.#...#...#...#
#.#.#.#.#.#.#.###.###
#.#...#...#.....#...#
#.#########.###.###.#
#.........#...#...#.#
#.#####.#.###.#.###.#
#...#...#...#.#.....#
#.###.#######.#######
#.#...#.......#.....#
#.#.###.#########.#.#
#.#................T#
#####################
";

/// The aco preset with `ants`, `iterations` and `dead_end` replaced, written to `dir`.
fn aco_file(
    dir: &std::path::Path,
    name: &str,
    ants: u32,
    iterations: u32,
    dead_end: &str,
) -> String {
    let text =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("presets/aco.ron"))
            .unwrap()
            .replace("ants: 50", &format!("ants: {ants}"))
            .replace("iterations: 100", &format!("iterations: {iterations}"))
            .replace("dead_end: die", &format!("dead_end: {dead_end}"));
    let path = dir.join(format!("{name}.ron"));
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn convergence_is_paired_only_where_both_found_the_same_length() {
    // A reference that finds a path on few seeds (3 ants, 3 iterations, dying in dead
    // ends) against a row that always does (backtracking): every failed reference run
    // used to count as a convergence win.
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("loops.txt");
    std::fs::write(&map, LOOPS).unwrap();
    let map = map.display().to_string();
    let weak = aco_file(dir.path(), "weak", 3, 3, "die");
    let strong = aco_file(dir.path(), "strong", 10, 10, "backtrack");
    let runs = 20;
    let compare = |json: bool| {
        let mut args = vec![
            "compare",
            "--map",
            &map,
            "--presets",
            &strong,
            "--reference",
            &weak,
            "--runs",
            "20",
            "--guided-budget",
            "off",
        ];
        args.extend(json.then_some("--json"));
        antlab(&args)
    };
    let v = json(&compare(true));
    let paired = &v["colonies"][1]["paired"];
    let convergence = &paired["convergence"];
    // Every seed on its own: which ended at the same length, and which converged first.
    let single = |preset: &str, seed: u64| {
        let seed = seed.to_string();
        json(&antlab(&[
            "run", "--map", &map, "--preset", preset, "--seed", &seed, "--json",
        ]))
    };
    let (mut equal, mut wlt, mut reference_failed) = (0, [0u64; 3], 0);
    for seed in 1..=runs {
        let (row, reference) = (single(&strong, seed), single(&weak, seed));
        reference_failed += u64::from(reference["found"] == false);
        let length = |v: &Value| v["best_length"].as_f64().filter(|_| v["found"] == true);
        if let (Some(a), Some(b)) = (length(&row), length(&reference))
            && (a - b).abs() <= 1e-9
        {
            equal += 1;
            let k = |v: &Value| v["convergence_iteration"].as_u64().unwrap();
            let (a, b) = (k(&row), k(&reference));
            wlt[if a < b {
                0
            } else if a > b {
                1
            } else {
                2
            }] += 1;
        }
    }
    assert!(
        reference_failed > runs / 2,
        "the reference fails on most seeds: {reference_failed}"
    );
    assert_eq!(paired["reference_found"], runs - reference_failed);
    assert_eq!(convergence["n"], equal, "{convergence}");
    assert!(
        equal < runs - reference_failed,
        "some found paths differ in length: {equal}"
    );
    let got = ["wins", "losses", "ties"].map(|k| convergence[k].as_u64().unwrap());
    assert_eq!(got, wlt, "{convergence}");
    assert_eq!(convergence["left_out"]["no_path"], reference_failed);
    assert_eq!(
        convergence["left_out"]["lengths_differ"],
        runs - reference_failed - equal
    );
    // Length still counts a failed reference run as a loss of the reference.
    assert!(paired["length"]["wins"].as_u64().unwrap() >= reference_failed);
    // The text says the same, naming both directions and what was left out.
    let text = stdout(&compare(false));
    let clause = format!(
        "converges earlier on {}, later on {}, at the same iteration on {} of the {equal} seeds where both found the same length",
        wlt[0], wlt[1], wlt[2]
    );
    let compact = text.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(compact.contains(&clause), "{text}");
    assert!(
        compact.contains(&format!(
            "one side or both found no path on {reference_failed} seeds"
        )),
        "{text}"
    );
}

#[test]
fn the_table_shows_the_paired_block_and_a_bad_reference_is_exit_2() {
    let mut args = vec![
        "compare",
        "--presets",
        "aco,msaaco",
        "--reference",
        "msaaco",
        "--runs",
        "3",
    ];
    args.extend(TINY);
    let o = antlab(&args);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("paired with msaaco seed by seed"), "{text}");
    let line = text
        .lines()
        .find(|l| l.starts_with("aco ") && l.contains('/'));
    assert!(line.is_some_and(|l| l.matches("p ").count() == 3), "{text}");
    // The sentence under the row: what the paired numbers say, ending with the last p.
    assert!(
        text.lines()
            .any(|l| l.starts_with("  aco ") && l.contains("seeds, p = ") && l.ends_with('.')),
        "{text}"
    );
    let o = antlab(&["compare", "--reference", "nosuch", "--runs", "2"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("nosuch"), "{err}");
}

/// Whether row `a` dominates row `b` by the compare JSON's own means (SPEC 7: no worse on
/// mean gap, mean turns and moves per run, better on one, at the same success rate).
fn dominates_by_means(a: &Value, b: &Value) -> bool {
    let point = |r: &Value| {
        Some([
            r["gap_percent"]["mean"].as_f64()?,
            r["turns"]["mean"].as_f64()?,
            r["moves_per_run"].as_f64()?,
        ])
    };
    let (Some(x), Some(y)) = (point(a), point(b)) else {
        return false;
    };
    let same = |p: f64, q: f64| (p - q).abs() <= 1e-9 * p.abs().max(q.abs()).max(1.0);
    same(
        a["success_rate"].as_f64().unwrap(),
        b["success_rate"].as_f64().unwrap(),
    ) && x.iter().zip(&y).all(|(p, q)| p <= q || same(*p, *q))
        && x.iter().zip(&y).any(|(p, q)| p < q && !same(*p, *q))
}

#[test]
fn dominated_by_agrees_with_the_rows_own_means() {
    let v = json(&antlab(&with_small(&[
        "compare",
        "--runs",
        "4",
        "--guided-budget",
        "off",
        "--json",
    ])));
    let rows = v["colonies"].as_array().unwrap();
    let mut dominated = 0;
    for b in rows {
        let by: Vec<&Value> = rows.iter().filter(|a| dominates_by_means(a, b)).collect();
        match b["dominated_by"].as_str() {
            Some(name) => {
                dominated += 1;
                let a = rows.iter().find(|r| r["name"] == name).unwrap();
                assert!(
                    dominates_by_means(a, b),
                    "{name} does not dominate {}",
                    b["name"]
                );
            }
            None => assert!(
                by.is_empty(),
                "{} is dominated by {}",
                b["name"],
                by[0]["name"]
            ),
        }
    }
    assert!(
        dominated > 0,
        "some row of five is dominated on paper20: {v}"
    );
    // The table names the same rows.
    let text = stdout(&antlab(&with_small(&[
        "compare",
        "--runs",
        "4",
        "--guided-budget",
        "off",
    ])));
    for r in rows {
        let name = r["name"].as_str().unwrap();
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap();
        let last = line.split_whitespace().last().unwrap();
        assert_eq!(last, r["dominated_by"].as_str().unwrap_or("-"), "{line}");
    }
}

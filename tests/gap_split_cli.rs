//! The guided optimum beside A* and the gap split in `compare` and `trials` (issue 12
//! part 2), through the binary, on public maps whose guided optima an independent audit
//! computed: classic_yiqun (guided 39.3137 against A* 37.8995: a structural gap),
//! rps_test2 (guided optimum = A* 32.7279: any gap is the search's) and dvnam_image_data3
//! (every guided walk dies).

use serde_json::Value;
use std::process::{Command, Output};

const MAPS: &str = "../shared/maps-found";

fn antlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_antlab"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs")
}

/// `cmd` on `map` (S 0,0, T 19,19), small runs, then `extra`; the JSON it prints.
fn json(cmd: &str, map: &str, extra: &[&str]) -> Value {
    let map = format!("{MAPS}/{map}");
    let mut args = vec![
        cmd,
        "--map",
        &map,
        "--start",
        "0,0",
        "--target",
        "19,19",
        "--runs",
        "4",
        "--set",
        "ants=20",
        "--set",
        "iterations=30",
        "--json",
    ];
    args.extend(extra);
    let o = antlab(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// (A* length, guided length) → the structural part in % of A*.
fn structural(astar: f64, guided: f64) -> f64 {
    (guided - astar) / astar * 100.0
}

#[test]
fn compare_json_splits_a_structural_gap_on_classic_yiqun() {
    let v = json(
        "compare",
        "classic_yiqun_20x20.txt",
        &["--presets", "msaaco,aco"],
    );
    let rows = v["colonies"].as_array().unwrap();
    let ms = &rows[0];
    assert_eq!(ms["name"], "msaaco");
    let g = &ms["guided"];
    assert_eq!(g["exact"], true, "{g}");
    assert_eq!(g["found"], true);
    // The audit's figures (exhaustive search over every walk a guided ant can make).
    assert!((f(&g["length"]) - 39.313708).abs() < 1e-5, "{g}");
    assert!((f(&g["astar"]) - 37.899495).abs() < 1e-5, "{g}");
    assert_eq!(g["lower_bound"], g["length"]);
    assert!(g["states"].as_u64().unwrap() > 0);
    let gap = &ms["gap"];
    let s = f(&gap["structural"]);
    assert!((s - structural(37.899495, 39.313708)).abs() < 1e-4, "{gap}");
    // The parts add up to the mean gap, which is the table's mean gap.
    let above = f(&gap["above_astar"]);
    assert!((above - f(&ms["gap_percent"]["mean"])).abs() < 1e-9);
    assert!((s + f(&gap["search"]) - above).abs() < 1e-9, "{gap}");
    let text = gap["text"].as_str().unwrap();
    assert!(
        text.contains("structural (guided optimum 39.3137)"),
        "{text}"
    );
    // The best length's split: msaaco's best is at least the guided optimum.
    assert!(f(&gap["best"]["above_astar"]) >= s - 1e-9);
    // aco has no direction guidance: its guided optimum is A*, its whole gap the search's.
    let aco = &rows[1];
    assert!((f(&aco["guided"]["length"]) - 37.899495).abs() < 1e-5);
    assert_eq!(f(&aco["gap"]["structural"]), 0.0);
    assert!(f(&aco["gap"]["search"]) > 0.0, "{}", aco["gap"]);
}

#[test]
fn trials_json_calls_a_gap_on_rps_test2_the_search_s() {
    let v = json("trials", "rps_test2_20x20.txt", &[]);
    let g = &v["guided"];
    assert_eq!(g["exact"], true, "{g}");
    assert!((f(&g["length"]) - 32.727922).abs() < 1e-5, "{g}");
    assert!((f(&g["length"]) - f(&v["optimum"]["length"])).abs() < 1e-9);
    let gap = &v["gap"];
    assert_eq!(f(&gap["structural"]), 0.0, "{gap}");
    let above = f(&gap["above_astar"]);
    assert!((f(&gap["search"]) - above).abs() < 1e-9, "{gap}");
    let text = gap["text"].as_str().unwrap();
    if above > 1e-9 {
        assert!(text.ends_with("0 % structural: a search gap"), "{text}");
    } else {
        assert!(text.ends_with("a shortest path"), "{text}");
    }
}

#[test]
fn every_guided_walk_dies_on_dvnam_image_data3() {
    let v = json("trials", "dvnam_image_data3_20x20.txt", &[]);
    let g = &v["guided"];
    assert_eq!(g["found"], false, "{g}");
    assert_eq!(g["every_walk_dies"], true);
    assert_eq!(g["exact"], true);
    assert_eq!(v["success_rate"], 0.0);
    let text = v["gap"]["text"].as_str().unwrap();
    assert!(text.contains("every guided walk dies"), "{text}");
    assert!(text.contains("dead_end = backtrack"), "{text}");
}

#[test]
fn the_guided_budget_can_run_out_or_be_turned_off() {
    // rps_test4 needs 334 states: with 5 the search stops with a proven bound.
    let v = json("trials", "rps_test4_20x20.txt", &["--guided-budget", "5"]);
    let g = &v["guided"];
    assert_eq!(g["exact"], false, "{g}");
    assert!(f(&g["lower_bound"]) <= 49.899495 + 1e-9, "{g}");
    assert!(f(&g["lower_bound"]) >= f(&g["astar"]) - 1e-9, "{g}");
    let text = v["gap"]["text"].as_str().unwrap();
    assert!(text.contains("budget ran out"), "{text}");
    // The default budget suffices there, and finds the audit's 49.8995.
    let v = json("trials", "rps_test4_20x20.txt", &[]);
    assert!((f(&v["guided"]["length"]) - 49.899495).abs() < 1e-5);
    let v = json(
        "compare",
        "rps_test2_20x20.txt",
        &["--presets", "msaaco", "--guided-budget", "off"],
    );
    assert!(v["colonies"][0].get("guided").is_none());
    assert!(v["colonies"][0].get("gap").is_none());
}

#[test]
fn the_table_says_the_split_and_a_bad_budget_is_one_line() {
    let map = format!("{MAPS}/classic_yiqun_20x20.txt");
    let o = antlab(&[
        "compare",
        "--map",
        &map,
        "--start",
        "0,0",
        "--target",
        "19,19",
        "--runs",
        "3",
        "--presets",
        "msaaco",
        "--set",
        "ants=20",
        "--set",
        "iterations=30",
    ]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("msaaco  A* 37.8995, guided optimum 39.3137 (exact, "),
        "{out}"
    );
    assert!(
        out.contains("3.73 % structural") || out.contains("all of it structural"),
        "{out}"
    );
    let o = antlab(&["trials", "--map", &map, "--guided-budget", "0"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("--guided-budget"), "{err}");
}

//! The guided optimum beside A* and the gap split in `compare` and `trials`, through the
//! binary, on public maps whose guided optima an independent audit computed: classic_yiqun
//! (guided 39.3137 against A* 37.8995: a structural gap), rps_test2 (guided optimum = A*
//! 32.7279: any gap is the search's) and dvnam_image_data3 (every guided walk dies).

use crate::common::cli::{antlab, json};
use crate::common::shared::public_map;
use serde_json::Value;

/// The arguments of `cmd` on `map` of ../shared/maps-found (S 0,0, T 19,19) with `runs`
/// small runs (M = 20, K = 30).
fn small_runs(cmd: &str, map: &str, runs: usize) -> Vec<String> {
    let map = public_map(map);
    let args = [cmd, "--map", &map, "--start", "0,0", "--target", "19,19"];
    let runs = runs.to_string();
    let small = [
        "--runs",
        &runs,
        "--set",
        "ants=20",
        "--set",
        "iterations=30",
    ];
    args.iter().chain(&small).map(|a| a.to_string()).collect()
}

/// `cmd` on `map`, four small runs (see `small_runs`), then `extra`; the JSON it prints.
fn small_json(cmd: &str, map: &str, extra: &[&str]) -> Value {
    let mut args = small_runs(cmd, map, 4);
    args.push("--json".into());
    args.extend(extra.iter().map(|a| a.to_string()));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    json(&antlab(&args))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// (A* length, guided length) → the structural part in % of A*.
fn structural(astar: f64, guided: f64) -> f64 {
    (guided - astar) / astar * 100.0
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn compare_json_splits_a_structural_gap_on_classic_yiqun() {
    let v = small_json(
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
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn trials_json_calls_a_gap_on_rps_test2_the_search_s() {
    let v = small_json("trials", "rps_test2_20x20.txt", &[]);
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
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn every_guided_walk_dies_on_dvnam_image_data3() {
    let v = small_json("trials", "dvnam_image_data3_20x20.txt", &[]);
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
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn the_guided_budget_can_run_out_or_be_turned_off() {
    // rps_test4 needs 334 states: with 5 the search stops with a proven bound.
    let v = small_json("trials", "rps_test4_20x20.txt", &["--guided-budget", "5"]);
    let g = &v["guided"];
    assert_eq!(g["exact"], false, "{g}");
    assert!(f(&g["lower_bound"]) <= 49.899495 + 1e-9, "{g}");
    assert!(f(&g["lower_bound"]) >= f(&g["astar"]) - 1e-9, "{g}");
    let text = v["gap"]["text"].as_str().unwrap();
    assert!(text.contains("budget ran out"), "{text}");
    // The default budget suffices there, and finds the audit's 49.8995.
    let v = small_json("trials", "rps_test4_20x20.txt", &[]);
    assert!((f(&v["guided"]["length"]) - 49.899495).abs() < 1e-5);
    let v = small_json(
        "compare",
        "rps_test2_20x20.txt",
        &["--presets", "msaaco", "--guided-budget", "off"],
    );
    assert!(v["colonies"][0].get("guided").is_none());
    assert!(v["colonies"][0].get("gap").is_none());
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn the_table_says_the_split_and_a_bad_budget_is_one_line() {
    let map = public_map("classic_yiqun_20x20.txt");
    let mut args = small_runs("compare", "classic_yiqun_20x20.txt", 3);
    args.extend(["--presets".into(), "msaaco".into()]);
    let o = antlab(&args.iter().map(String::as_str).collect::<Vec<_>>());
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

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn tune_reports_the_winner_s_gap_split_per_map() {
    let dir = std::env::temp_dir().join(format!("antlab-gap-tune-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("t.ron");
    let out = out.to_str().unwrap();
    let (a, b) = (
        public_map("classic_yiqun_20x20.txt"),
        public_map("rps_test2_20x20.txt"),
    );
    let o = antlab(&[
        "tune",
        "--maps",
        &a,
        &b,
        "--start",
        "0,0",
        "--target",
        "19,19",
        "--budget",
        "40",
        "--params",
        "q0_initial",
        "--set",
        "ants=10",
        "--set",
        "iterations=10",
        "--holdout-runs",
        "2",
        "--out",
        out,
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let gaps = v["winner_gap"].as_array().unwrap();
    assert_eq!(gaps.len(), 2);
    assert!((f(&gaps[0]["guided"]["length"]) - 39.313708).abs() < 1e-5);
    assert!((f(&gaps[1]["guided"]["length"]) - 32.727922).abs() < 1e-5);
    assert_eq!(f(&gaps[1]["gap"]["structural"]), 0.0);
    // The split is of the winner's mean length on that map, as in the maps table.
    let mean = f(&v["on_race_maps"]["maps"][1]["winner"]["mean_gap_percent"]);
    assert!((f(&gaps[1]["gap"]["above_astar"]) - mean).abs() < 1e-6);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn report_adds_the_guided_optimum_and_the_split_to_its_map_table() {
    let dir = std::env::temp_dir().join(format!("antlab-gap-report-{}", std::process::id()));
    let map = public_map("classic_yiqun_20x20.txt");
    let o = antlab(&[
        "report",
        "--maps",
        &map,
        "--presets",
        "msaaco",
        "--runs",
        "2",
        "--sweep-runs",
        "1",
        "--set",
        "ants=8",
        "--set",
        "iterations=8",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let index = std::fs::read_to_string(dir.join("index.md")).unwrap();
    assert!(
        index.contains("| guided optimum | gap split (mean length) |"),
        "{index}"
    );
    assert!(index.contains("| 39.3137 (exact, "), "{index}");
    let csv = std::fs::read_to_string(dir.join("classic_yiqun_20x20-comparison.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    let col = header.iter().position(|h| *h == "guided_length").unwrap();
    let last = lines.last().unwrap();
    assert!(last.starts_with("msaaco,colony,"), "{csv}");
    // Baseline rows (no quoted text) have every column, the guided ones left empty.
    let astar = lines.iter().find(|l| l.starts_with("astar,")).unwrap();
    assert_eq!(astar.split(',').count(), header.len(), "{csv}");
    let cell: f64 = last.split(',').nth(col).unwrap().parse().unwrap();
    assert!((cell - 39.313708).abs() < 1e-5);
    let json: Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("classic_yiqun_20x20-comparison.json")).unwrap(),
    )
    .unwrap();
    let g = &json["colonies"][0]["guided"];
    assert!(
        g.get("seconds").is_none(),
        "timing belongs in timing.json: {g}"
    );
    assert_eq!(g["exact"], true);
    std::fs::remove_dir_all(&dir).ok();
}

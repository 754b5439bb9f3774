//! `antlab report` and `--shard`/`merge` through the binary: the report's files, byte for
//! byte the same on 1 and 2 threads (all but timing.json); a Ctrl-C'd report that says what
//! it lacks; and for trials, sweep (a grid too), compare and report, three shards merged
//! into exactly the single-machine output (wall-clock fields aside: see `strip_timing`).
//! Runs are tiny.

use crate::common::cli::command;
use crate::common::root;
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output};

/// `antlab ARGS…` run in `dir` on `threads` threads.
fn antlab_in(dir: &Path, threads: &str, args: &[&str]) -> Output {
    command(args)
        .current_dir(dir)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("the binary runs")
}

fn ok(o: Output) -> Output {
    assert!(
        o.status.success(),
        "exit {:?}: {}",
        o.status.code(),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

const TINY: [&str; 4] = ["--set", "ants=8", "--set", "iterations=10"];

fn report_args(out: &str) -> Vec<&str> {
    let mut a = vec![
        "report",
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--runs",
        "3",
        "--sweep-runs",
        "2",
        "--out",
        out,
    ];
    a.extend(TINY);
    a
}

/// Every file of a report folder but timing.json, by name.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap())
        .filter(|e| e.file_name() != "timing.json")
        .map(|e| {
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn report_files_are_complete_parse_and_do_not_depend_on_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("r");
    let out_s = out.display().to_string();
    ok(antlab_in(root(), "1", &report_args(&out_s)));
    let one = files(&out);
    std::fs::rename(&out, tmp.path().join("r1")).unwrap();
    ok(antlab_in(root(), "2", &report_args(&out_s)));
    let two = files(&out);
    let names: Vec<&str> = one.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        two.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>()
    );
    for ((n, a), (_, b)) in one.iter().zip(&two) {
        assert!(a == b, "{n} differs between 1 and 2 threads");
    }
    for want in [
        "index.md",
        "report.json",
        "paper20-comparison.csv",
        "paper20-comparison.json",
        "paper20-convergence.svg",
        "paper20-convergence.csv",
        "paper20-paths.svg",
        "paper20-paths.json",
        "u-trap-paths.svg",
        "sensitivity-a.svg",
        "sensitivity-rho.csv",
        "sensitivity.json",
        "grid-a-rho.csv",
        "grid-a-rho-gap.svg",
        "grid-w_hmax-w_hmin-turns.svg",
    ] {
        assert!(names.contains(&want), "{want} missing: {names:?}");
    }
    for (n, bytes) in &one {
        let text = std::str::from_utf8(bytes).unwrap();
        if n.ends_with(".svg") {
            roxmltree::Document::parse(text).unwrap_or_else(|e| panic!("{n}: {e}"));
        } else if n.ends_with(".json") {
            serde_json::from_str::<Value>(text).unwrap_or_else(|e| panic!("{n}: {e}"));
            assert!(
                !text.contains("seconds"),
                "{n}: wall-clock time outside timing.json"
            );
        }
    }
    let index = String::from_utf8(
        one[names.iter().position(|n| *n == "index.md").unwrap()]
            .1
            .clone(),
    )
    .unwrap();
    // The comparisons and one-parameter curves make 206 runs; the grids add 2 runs per cell
    // per map: a × rho's 9 × 9 cells, and the 45 of w_hmax × w_hmin's 81 with w_hmin ≤ w_hmax.
    let grid_runs = (81 + 45) * 2 * 2;
    assert!(
        index.contains(&format!("Complete: {} colony runs.", 206 + grid_runs)),
        "{index}"
    );
    assert!(index.contains("### a × rho"), "{index}");
    // Figures name a map by its file stem, and the convergence figure draws A* as a line.
    let text = |name: &str| {
        String::from_utf8(
            one[names.iter().position(|n| *n == name).unwrap()]
                .1
                .clone(),
        )
        .unwrap()
    };
    let convergence = text("paper20-convergence.svg");
    assert!(
        convergence.contains("<title>Convergence on paper20 (3 runs per preset)</title>"),
        "{convergence}"
    );
    assert!(convergence.contains(">A* length 33.3137<"), "{convergence}");
    assert!(convergence.contains("path length (cells)"));
    for name in [
        "paper20-convergence.svg",
        "paper20-paths.svg",
        "sensitivity-a.svg",
    ] {
        assert!(!text(name).contains("maps/"), "{name} names a path");
    }
    assert!(text("paper20-paths.svg").contains("Best paths on paper20"));
    the_report_opens_with_how_it_differs_from_the_paper(&index, &one);
    assert!(index.contains(&format!("`antlab report --maps maps/paper20.txt maps/u-trap.txt --presets aco,aco1,aco2,aco3,msaaco --reference msaaco --runs 3 --sweep-runs 2 --seed 1 --set ants=8 --set iterations=10 --out {out_s}`")), "{index}");
    assert!(index.contains("Not run: w_hmax = 0.1"), "{index}");
    let header: Value =
        serde_json::from_slice(&one[names.iter().position(|n| *n == "report.json").unwrap()].1)
            .unwrap();
    assert_eq!(header["maps"][0]["hash"].as_str().unwrap().len(), 64);
    assert_eq!(header["presets"][4]["preset"]["iterations"], 10);
    let timing: Value =
        serde_json::from_slice(&std::fs::read(out.join("timing.json")).unwrap()).unwrap();
    assert_eq!(timing["threads"], 2);
    assert!(timing["wall_seconds"].as_f64().unwrap() > 0.0);
}

#[test]
fn report_y_gap_plots_convergence_as_the_gap_above_astar() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("g");
    let out_s = out.display().to_string();
    let mut args = vec![
        "report",
        "--maps",
        "maps/paper20.txt",
        "--presets",
        "aco1,msaaco",
        "--runs",
        "2",
        "--sweep-runs",
        "1",
        "--y",
        "gap",
        "--out",
        &out_s,
    ];
    args.extend(TINY);
    ok(antlab_in(root(), "2", &args));
    let svg = std::fs::read_to_string(out.join("paper20-convergence.svg")).unwrap();
    assert!(svg.contains("gap above A* (%)"), "{svg}");
    assert!(svg.contains(">A* length 33.3137<"), "{svg}");
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    assert!(index.contains("--y gap --out"), "{index}");
    let bad = antlab_in(
        root(),
        "1",
        &[
            "report",
            "--maps",
            "maps/paper20.txt",
            "--y",
            "cost",
            "--out",
            &out_s,
        ],
    );
    assert_eq!(bad.status.code(), Some(2));
}

/// The first section says how the runs differ from the paper; for the shipped paper20 it
/// shows Table 2's values beside the report's own, with the claims and their tests; for
/// u-trap (drawn for antlab, no paper environment) it says no paper values exist.
fn the_report_opens_with_how_it_differs_from_the_paper(index: &str, files: &[(String, Vec<u8>)]) {
    let first = index.lines().find(|l| l.starts_with("## "));
    assert_eq!(first, Some("## How this differs from the paper"), "{index}");
    let section = &index[..index
        .find("## What this report holds")
        .expect("the next section")];
    for want in [
        "### maps/paper20.txt beside the paper's Table 2 (section 4.1)",
        "| ACO1 (`aco1`) | 32.3248 |",
        "| MsAACO (`msaaco`) | 31.5563 |",
        "maps/u-trap.txt is not among the paper's environments: no paper values exist",
        "Runs: each preset ran 3 times per map",
        "iterations 10 (every preset) here, 100 in section 3.6",
        "| aco1 is shorter than aco (mean length 32.3248 < 34.6274) |",
        "ACO1's best length 32.3248 is no length a grid path can have",
        "MsAACO's mean convergence 5.33 ± 0.22 over 20 runs is impossible",
        "does not implement IACO, IAACO, PS-ACO",
        "| `eta_distance` | step (aco, aco1) |",
        "η = 1/d (Eq. 3) in the rows without adaptive_heuristic: eta_distance = step (aco, aco1)",
    ] {
        assert!(section.contains(want), "{want:?} missing from:\n{section}");
    }
    assert!(
        !section.contains("u-trap.txt beside"),
        "no paper table for u-trap"
    );
    // antlab's column is the comparison's own numbers.
    let comparison: Value = serde_json::from_slice(
        &files
            .iter()
            .find(|(n, _)| n == "paper20-comparison.json")
            .unwrap()
            .1,
    )
    .unwrap();
    let aco = &comparison["colonies"][0];
    assert_eq!(aco["name"], "aco");
    let row = format!(
        "| ACO (`aco`) | 34.0416 | {:.4} | 34.6274 | {:.4} | 11 | {} |",
        aco["length"]["best"].as_f64().unwrap(),
        aco["length"]["mean"].as_f64().unwrap(),
        aco["best_path_turns"]
    );
    assert!(section.contains(&row), "{row:?} missing from:\n{section}");
    let header: Value =
        serde_json::from_slice(&files.iter().find(|(n, _)| n == "report.json").unwrap().1).unwrap();
    let (key, d) = header.as_object().unwrap().iter().next().unwrap();
    assert_eq!(key, "differences_from_the_paper");
    assert_eq!(
        d["maps"][1]["paper_values"],
        "no paper values exist for this map"
    );
    let table2 = &d["maps"][0]["paper_values"][0];
    assert_eq!(table2["table"], "Table 2");
    assert_eq!(table2["rows"][1]["paper"]["best_length"], 32.3248);
    let claims = table2["claims"].as_array().unwrap();
    assert_eq!(claims.len(), 21, "7 pairs × 3 metrics");
    assert!(claims.iter().all(|c| c["judgement"].is_string()));
}

#[test]
fn ctrl_c_leaves_a_valid_partial_report_that_says_what_is_missing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("partial");
    let child = Command::new(env!("CARGO_BIN_EXE_antlab"))
        .args([
            "report",
            "--maps",
            "maps/paper30.txt",
            "--runs",
            "40",
            "--sweep-runs",
            "20",
            "--out",
        ])
        .arg(&out)
        .current_dir(root())
        .env("RAYON_NUM_THREADS", "1")
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    // Partial results exit 130, as every stopped command does.
    assert_eq!(
        o.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    assert!(index.contains("PARTIAL REPORT (stopped early)"), "{index}");
    assert!(
        index.contains("- sensitivity of rho on maps/paper30.txt: values 0.1 (0 of 20)"),
        "{index}"
    );
    let header: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(header["complete"], false);
    assert!(!header["missing"].as_array().unwrap().is_empty());
    for f in ["sensitivity-rho.svg", "paper30-paths.svg"] {
        roxmltree::Document::parse(&std::fs::read_to_string(out.join(f)).unwrap()).unwrap();
    }
}

/// The JSON text with every wall-clock field removed (`seconds_per_run`, `seconds`): the
/// only fields a merge cannot reproduce, since they are what each machine measured.
fn strip_timing(text: &str) -> String {
    fn strip(v: &mut Value) {
        match v {
            Value::Object(m) => {
                m.remove("seconds_per_run");
                m.remove("seconds");
                m.values_mut().for_each(strip);
            }
            Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    let mut v: Value = serde_json::from_str(text).expect("JSON");
    strip(&mut v);
    serde_json::to_string(&v).unwrap()
}

/// Runs `args` whole and as three shards merged, in `dir`, the parts written to `parts_dir`;
/// returns both outputs.
fn whole_and_merged(dir: &Path, parts_dir: &Path, args: &[&str]) -> (Output, Output, Vec<Value>) {
    let whole = ok(antlab_in(dir, "2", args));
    let mut parts = Vec::new();
    let mut part_json = Vec::new();
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let mut a = args.to_vec();
        a.extend(["--shard", &shard]);
        let o = ok(antlab_in(dir, "1", &a));
        let path = parts_dir.join(format!("part{i}.json"));
        std::fs::write(&path, &o.stdout).unwrap();
        part_json.push(serde_json::from_slice(&o.stdout).unwrap());
        parts.push(path.display().to_string());
    }
    // Any order of the parts.
    let merged = ok(antlab_in(
        dir,
        "2",
        &["merge", &parts[2], &parts[0], &parts[1]],
    ));
    (whole, merged, part_json)
}

#[test]
fn three_shards_of_trials_sweep_and_compare_merge_into_the_one_machine_output() {
    let dir = root();
    let tmp = tempfile::tempdir().unwrap();
    let cases: [Vec<&str>; 4] = [
        vec![
            "trials",
            "--map",
            "maps/paper20.txt",
            "--runs",
            "7",
            "--seed",
            "4",
            "--json",
        ],
        vec![
            "sweep",
            "--map",
            "maps/paper30.txt",
            "--param",
            "a",
            "--from",
            "1",
            "--to",
            "3",
            "--step",
            "1",
            "--runs",
            "4",
            "--json",
        ],
        vec![
            "sweep",
            "--maps",
            "maps/paper20.txt",
            "maps/u-trap.txt",
            "--param",
            "w_hmax=0.5,0.9",
            "--param",
            "w_hmin=0.2,0.7",
            "--runs",
            "3",
            "--json",
        ],
        vec![
            "compare",
            "--map",
            "maps/paper20.txt",
            "--presets",
            "aco,msaaco",
            "--reference",
            "msaaco",
            "--runs",
            "5",
            "--json",
        ],
    ];
    for case in cases {
        let mut args = case.clone();
        args.extend(TINY);
        let (whole, merged, parts) = whole_and_merged(dir, tmp.path(), &args);
        let (w, m) = (
            String::from_utf8(whole.stdout).unwrap(),
            String::from_utf8(merged.stdout).unwrap(),
        );
        assert_eq!(strip_timing(&w), strip_timing(&m), "{}", case[0]);
        let sizes: Vec<usize> = parts
            .iter()
            .map(|p| p["outcomes"].as_array().unwrap().len())
            .collect();
        let total: usize = sizes.iter().sum();
        assert!(
            sizes
                .iter()
                .all(|&s| s + 1 >= total / 3 && s <= total / 3 + 1),
            "{case:?}: {sizes:?}"
        );
        if case[0] == "trials" {
            // The merged time per run is the mean of the times the shards measured.
            let secs: Vec<f64> = parts
                .iter()
                .flat_map(|p| {
                    p["outcomes"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|o| o["seconds"].as_f64().unwrap())
                })
                .collect();
            let v: Value = serde_json::from_str(&m).unwrap();
            let mean = secs.iter().sum::<f64>() / secs.len() as f64;
            assert!((v["seconds_per_run"].as_f64().unwrap() - mean).abs() < 1e-12);
        }
    }
    // Missing or foreign parts: one line, exit 2.
    let p = |i| tmp.path().join(format!("p{i}.json"));
    for i in 1..=2 {
        let shard = format!("{i}/3");
        let mut a = cases_first();
        a.extend(["--shard", &shard]);
        std::fs::write(p(i), ok(antlab_in(dir, "1", &a)).stdout).unwrap();
    }
    let o = antlab_in(
        dir,
        "1",
        &["merge", p(1).to_str().unwrap(), p(2).to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim(), "antlab: missing shard 3/3 of the 3");
    std::fs::write(p(3), "{\"antlab_partial\": 1,\n \"oops\": 2}").unwrap();
    let o = antlab_in(dir, "1", &["merge", p(3).to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with(&format!("antlab: {}:2:", p(3).display())),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1);
}

fn cases_first() -> Vec<&'static str> {
    let mut a = vec![
        "trials",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "4",
        "--json",
    ];
    a.extend(TINY);
    a
}

#[test]
fn three_shards_of_a_report_merge_into_the_same_files() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::create_dir(dir.join("maps")).unwrap();
    std::fs::copy(
        root().join("maps/paper20.txt"),
        dir.join("maps/paper20.txt"),
    )
    .unwrap();
    std::fs::copy(root().join("maps/u-trap.txt"), dir.join("maps/u-trap.txt")).unwrap();
    ok(antlab_in(dir, "2", &report_args("whole")));
    let mut parts = Vec::new();
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let mut a = report_args("merged");
        a.extend(["--shard", &shard]);
        let o = ok(antlab_in(dir, "1", &a));
        assert!(!dir.join("merged").exists(), "a shard writes no report");
        std::fs::write(dir.join(format!("part{i}.json")), &o.stdout).unwrap();
        parts.push(format!("part{i}.json"));
    }
    ok(antlab_in(
        dir,
        "2",
        &["merge", &parts[1], &parts[2], &parts[0]],
    ));
    let (w, m) = (files(&dir.join("whole")), files(&dir.join("merged")));
    assert_eq!(w.len(), m.len());
    for ((n, a), (n2, b)) in w.iter().zip(&m) {
        assert_eq!(n, n2);
        // The command line in the header names its own --out folder.
        let a = String::from_utf8_lossy(a).replace("--out whole", "--out merged");
        assert!(
            a == String::from_utf8_lossy(b),
            "{n} differs after the merge"
        );
    }
}

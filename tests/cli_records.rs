//! Headless results say what ran and read well through pipes: a file preset is labelled by
//! its path; every result records the values in force, the seeds and the map (path and
//! SHA-256), enough to run it again; the turns "gap" is only measured for shortest paths; a
//! closed stdout ends quietly with exit 0; `antlab --map F --preset P` is the workbench's
//! command line, and the headless commands take the bundled map without `--map`.

use crate::common::cli::{antlab, command, json, stderr};
use crate::common::empty_scratch;
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Stdio};

const SMALL: [&str; 4] = ["--set", "ants=8", "--set", "iterations=6"];

fn small<'a>(args: &[&'a str]) -> Vec<&'a str> {
    let mut v = args.to_vec();
    v.extend(SMALL);
    v
}

/// The SHA-256 of a file as coreutils prints it: an independent check of the hash.
fn sha256sum(path: &str) -> String {
    let o = Command::new("sha256sum")
        .arg(path)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sha256sum (coreutils) runs");
    String::from_utf8_lossy(&o.stdout)
        .split_whitespace()
        .next()
        .unwrap()
        .to_string()
}

#[test]
fn compare_labels_a_file_preset_by_its_path() {
    let dir = empty_scratch("cli_records/file_preset");
    // A copy of msaaco.ron keeps `name: "msaaco"` inside: the rows must still differ.
    let file = dir.join("my.ron");
    std::fs::copy(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("presets/msaaco.ron"),
        &file,
    )
    .unwrap();
    let f = file.display().to_string();
    let list = format!("msaaco,{f}");
    let args = small(&[
        "compare",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "1",
        "--presets",
        &list,
    ]);
    let mut with_json = args.clone();
    with_json.push("--json");
    let v = json(&antlab(&with_json));
    let rows = v["colonies"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["msaaco", f.as_str()]);
    assert_eq!(rows[1]["preset_file"], f.as_str());
    assert!(
        rows[0].get("preset_file").is_none(),
        "a shipped preset has no file"
    );
    let text = String::from_utf8_lossy(&antlab(&args).stdout).into_owned();
    assert!(text.lines().any(|l| l.starts_with(&f)), "{text}");
}

#[test]
fn run_records_every_value_the_seed_and_the_map_and_reruns_from_them() {
    let v = json(&antlab(&small(&[
        "run",
        "--map",
        "maps/u-trap.txt",
        "--preset",
        "aco3",
        "--set",
        "a=2.5",
        "--set",
        "deposit=iteration-best",
        "--seed",
        "9",
        "--json",
    ])));
    let preset = v["preset"].as_object().unwrap();
    assert_eq!(preset.len(), antlab::colony::registry::PARAMS.len());
    assert_eq!(v["preset"]["a"], 2.5);
    assert_eq!(v["preset"]["ants"], 8);
    assert_eq!(v["preset"]["deposit"], "iteration-best");
    assert_eq!(
        v["preset"]["nonuniform_pheromone"], false,
        "aco3's switches"
    );
    assert_eq!(v["preset_name"], "aco3");
    assert_eq!(v["seed"], 9);
    assert_eq!(v["map"]["path"], "maps/u-trap.txt");
    assert_eq!(v["map"]["hash"], sha256sum("maps/u-trap.txt").as_str());
    // SPEC 7's order: … seed, preset, map, path, iterations.
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    let at = |k: &str| keys.iter().position(|x| *x == k).unwrap();
    assert!(at("seed") < at("preset") && at("preset") < at("map") && at("map") < at("path"));
    // The output alone is enough to run it again: every value as --set, the seed, the map.
    let sets: Vec<String> = preset
        .iter()
        .map(|(k, x)| match x {
            Value::String(s) => format!("{k}={s}"),
            other => format!("{k}={other}"),
        })
        .collect();
    let mut again = vec!["run", "--map", "maps/u-trap.txt", "--seed", "9", "--json"];
    for s in &sets {
        again.extend(["--set", s.as_str()]);
    }
    let w = json(&antlab(&again));
    assert_eq!(w["best_length"], v["best_length"]);
    assert_eq!(w["path"], v["path"]);
    assert_eq!(w["preset"], v["preset"]);
}

#[test]
fn trials_sweep_compare_and_tune_record_what_ran() {
    let dir = empty_scratch("cli_records/records");
    let t = json(&antlab(&small(&[
        "trials",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "3",
        "--seed",
        "4",
        "--set",
        "rho=0.3",
        "--json",
    ])));
    assert_eq!(t["preset"]["rho"], 0.3);
    assert_eq!(t["seeds"], serde_json::json!([4, 5, 6]));
    assert_eq!(t["map"]["hash"], sha256sum("maps/paper20.txt").as_str());

    let s = json(&antlab(&small(&[
        "sweep",
        "--map",
        "maps/paper20.txt",
        "--param",
        "a",
        "--from",
        "1",
        "--to",
        "2",
        "--step",
        "1",
        "--runs",
        "2",
        "--json",
    ])));
    let rows = s["rows"].as_array().unwrap();
    assert_eq!(rows[0]["preset"]["a"], 1.0);
    assert_eq!(rows[1]["preset"]["a"], 2.0);
    assert_eq!(rows[1]["preset"]["ants"], 8);
    assert_eq!(s["seeds"], serde_json::json!([1, 2]));
    assert_eq!(s["map"]["path"], "maps/paper20.txt");

    let c = json(&antlab(&small(&[
        "compare",
        "--map",
        "maps/paper20.txt",
        "--runs",
        "2",
        "--presets",
        "aco,msaaco",
        "--seed",
        "3",
        "--json",
    ])));
    for row in c["colonies"].as_array().unwrap() {
        assert_eq!(row["preset"]["ants"], 8);
        assert_eq!(row["seeds"], serde_json::json!([3, 4]));
    }
    assert_eq!(c["colonies"][0]["preset"]["direction_guidance"], false);
    assert_eq!(c["map"]["hash"], sha256sum("maps/paper20.txt").as_str());

    let out = dir.join("tuned-records.ron");
    let out_s = out.display().to_string();
    let r = json(&antlab(&small(&[
        "tune",
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--budget",
        "24",
        "--candidates",
        "3",
        "--out",
        &out_s,
        "--log",
        &dir.join("race.txt").display().to_string(),
        "--json",
    ])));
    let winner = &r["winner"]["preset"];
    assert_eq!(winner["ants"], 8);
    for (name, value) in r["winner"]["values"].as_object().unwrap() {
        assert_eq!(&winner[name], value, "{name}");
    }
    assert!(!r["seeds"].as_array().unwrap().is_empty());
    let hashes: Vec<&str> = r["maps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["hash"].as_str().unwrap())
        .collect();
    assert_eq!(
        hashes,
        [sha256sum("maps/paper20.txt"), sha256sum("maps/u-trap.txt")]
    );
}

#[test]
fn a_longer_path_with_fewer_turns_has_no_turns_gap() {
    let dir = empty_scratch("cli_records/turns_gap");
    // The shortest paths (8 + √2 + 1) bend twice; a guided ant with η = 1/d prefers the
    // straight steps and takes the longer top row (11) with one turn.
    let map = dir.join("detour.txt");
    std::fs::write(&map, "S.........\n.########.\n.........T\n").unwrap();
    let m = map.display().to_string();
    let args = [
        "trials",
        "--map",
        &m,
        "--preset",
        "aco1",
        "--set",
        "diagonal=always",
        "--set",
        "ants=1",
        "--set",
        "iterations=1",
        "--runs",
        "3",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json(&antlab(&with_json));
    assert_eq!(v["optimum"]["fewest_turns_among_shortest"], 2);
    assert_eq!(
        v["best_path_turns"], 1,
        "the case arises: longer, fewer turns"
    );
    assert!(v["gap_percent"]["best"].as_f64().unwrap() > 0.0);
    assert!(
        v["turns_gap"].is_null(),
        "no negative gap: {}",
        v["turns_gap"]
    );
    let text = String::from_utf8_lossy(&antlab(&args).stdout).into_owned();
    assert!(
        text.contains("fewest turns among shortest paths 2"),
        "{text}"
    );
    let row = text.lines().last().unwrap();
    assert!(!row.contains("-1"), "{row}");
}

#[test]
fn a_closed_stdout_ends_every_command_quietly() {
    let dir = empty_scratch("cli_records/closed_stdout");
    let out = dir.join("tuned-pipe.ron").display().to_string();
    let log = dir.join("race-pipe.txt").display().to_string();
    let cases: Vec<Vec<&str>> = vec![
        vec!["path", "--map", "maps/paper20.txt", "--json"],
        vec!["path", "--map", "maps/paper20.txt", "--algo", "all"],
        small(&["run", "--json"]),
        small(&["run"]),
        small(&["trials", "--runs", "2", "--json"]),
        small(&[
            "sweep", "--param", "a", "--from", "1", "--to", "2", "--step", "1", "--runs", "1",
        ]),
        small(&["compare", "--runs", "1", "--presets", "aco"]),
        small(&["render", "--iterations", "1"]),
        small(&[
            "tune",
            "--maps",
            "maps/paper20.txt",
            "--budget",
            "12",
            "--candidates",
            "2",
            "--out",
            &out,
            "--log",
            &log,
            "--json",
        ]),
    ];
    for args in cases {
        // A pipe whose reading end is closed before the program starts: every write to
        // stdout fails with EPIPE (SIGPIPE is ignored by Rust programs).
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let o = command(&args)
            .stdout(writer)
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).is_empty(), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn no_subcommand_takes_the_workbench_flags() {
    // The preset is resolved, so the flags reached the workbench's setup.
    let o = antlab(&["--map", "maps/paper20.txt", "--preset", "nope"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("nope: no such file"), "{}", stderr(&o));
    let o = antlab(&["--map", "maps/missing.txt"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("maps/missing.txt"), "{}", stderr(&o));
    // Good flags get as far as the terminal check (stdin here is not a terminal).
    let o = antlab(&[
        "--map",
        "maps/u-trap.txt",
        "--preset",
        "aco3",
        "--seed",
        "4",
    ]);
    assert!(
        stderr(&o).contains("the workbench needs a terminal"),
        "{}",
        stderr(&o)
    );
    // Workbench flags before a subcommand are refused, not silently dropped.
    let o = antlab(&["--map", "maps/paper20.txt", "path"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn path_run_and_trials_default_to_the_bundled_map() {
    let bundled = json(&antlab(&["path", "--json"]));
    let file = json(&antlab(&["path", "--map", "maps/paper20.txt", "--json"]));
    assert_eq!(bundled["found"], true);
    assert_eq!(bundled["length"], file["length"]);
    assert_eq!(bundled["path"], file["path"]);
    assert!(bundled["map"]["path"].is_null());
    assert_eq!(bundled["map"]["name"], "paper20 (bundled)");
    assert_eq!(
        bundled["map"]["hash"],
        sha256sum("maps/paper20.txt").as_str()
    );
    let run = json(&antlab(&small(&["run", "--json"])));
    let run_file = json(&antlab(&small(&[
        "run",
        "--map",
        "maps/paper20.txt",
        "--json",
    ])));
    assert_eq!(run["best_length"], run_file["best_length"]);
    let trials = json(&antlab(&small(&["trials", "--runs", "2", "--json"])));
    assert_eq!(trials["runs"], 2);
    assert_eq!(trials["map"]["hash"], bundled["map"]["hash"]);
}

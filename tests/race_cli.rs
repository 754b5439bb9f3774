//! `antlab race` through the binary on the race file of a real (tiny) tune: the importance
//! of every tuned parameter, the races as the tune ran them, the five figures as SVG that
//! parses, the file left as it was; `tune` itself names its most important parameters;
//! a missing or changed file is one line with exit code 2.

use crate::common::cli::{antlab, json, stderr, stdout};

fn tune(dir: &std::path::Path) -> (std::process::Output, std::path::PathBuf) {
    let out = dir.join("t.ron");
    let out_s = out.display().to_string();
    let log = dir.join("t.log");
    let log_s = log.display().to_string();
    let o = antlab(&[
        "tune",
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--params",
        "beta,dead_end,rho,adaptive_heuristic,a",
        "--budget",
        "160",
        "--set",
        "ants=6",
        "--set",
        "iterations=8",
        "--holdout-runs",
        "1",
        "--guided-budget",
        "off",
        "--out",
        &out_s,
        "--log",
        &log_s,
    ]);
    (o, dir.join("t.race.jsonl"))
}

#[test]
fn a_tunes_race_file_reads_back_with_importance_races_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let (t, race) = tune(dir.path());
    assert!(t.status.success(), "{}", stderr(&t));
    let text = stdout(&t);
    assert!(
        text.contains("parameters that mattered most for the top 10 % of the"),
        "{text}"
    );
    let before = std::fs::read(&race).unwrap();
    let figs = dir.path().join("figs");
    let (race_s, figs_s) = (race.display().to_string(), figs.display().to_string());
    let o = antlab(&["race", &race_s, "--json", "--out", &figs_s]);
    assert_eq!(
        std::fs::read(&race).unwrap(),
        before,
        "the race file is only read"
    );
    let v = json(&o);
    assert_eq!(v["finished"], true);
    let mut names: Vec<&str> = v["importance"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["param"].as_str().unwrap())
        .collect();
    names.sort_unstable();
    assert_eq!(
        names,
        ["a", "adaptive_heuristic", "beta", "dead_end", "rho"]
    );
    let shares: f64 = v["importance"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["share"].as_f64().unwrap())
        .sum();
    assert!((shares - 1.0).abs() < 1e-9, "{shares}");
    // `a` acts only where adaptive_heuristic is on: counted only there.
    let a = v["importance"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["param"] == "a")
        .unwrap();
    let on = v["ranking"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["values"]["adaptive_heuristic"] == true)
        .count();
    assert_eq!(a["active"].as_u64(), Some(on as u64));
    let races = v["races"].as_array().unwrap();
    assert!(races.len() >= 2, "{races:?}");
    let post = races.last().unwrap();
    assert_eq!(post["post_selection"], true);
    assert_eq!(v["final_elites"]["winner"], post["elites"][0]);
    // The winner is the preset tune wrote.
    let log = std::fs::read_to_string(dir.path().join("t.log")).unwrap();
    let winner = v["final_elites"]["winner"].as_u64().unwrap();
    assert!(log.contains(&format!("#{winner}")), "{log}");
    for f in [
        "importance",
        "parallel",
        "sampling",
        "experiments",
        "elites",
    ] {
        let svg = std::fs::read_to_string(figs.join(format!("{f}.svg"))).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(doc.root_element().has_tag_name("svg"));
    }
    let text = stdout(&antlab(&["race", &race_s]));
    assert!(
        text.contains("race file") && text.contains("finished"),
        "{text}"
    );
    assert!(text.contains("post-selection:"), "{text}");
}

#[test]
fn a_missing_or_changed_race_file_is_one_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let (t, race) = tune(dir.path());
    assert!(t.status.success(), "{}", stderr(&t));
    // One record changed: its hash no longer follows.
    let text = std::fs::read_to_string(&race).unwrap();
    let changed = dir.path().join("changed.jsonl");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let at = lines
        .iter()
        .position(|l| l.starts_with("{\"run\"") && l.contains("\"found\":true"))
        .expect("a run that found a path");
    lines[at] = lines[at].replacen("\"found\":true", "\"found\":false", 1);
    std::fs::write(&changed, lines.join("\n") + "\n").unwrap();
    let changed_s = changed.display().to_string();
    let missing = dir.path().join("none.jsonl").display().to_string();
    let line = format!("{changed_s}:{}:", at + 1);
    for (file, expect) in [(&changed_s, line), (&missing, missing.clone())] {
        let o = antlab(&["race", file]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(&expect), "{err}");
    }
}

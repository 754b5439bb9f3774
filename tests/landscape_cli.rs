//! The two-parameter landscape through the binary: every cell of `sweep` with two `--param`
//! equals `trials` run with the cell's values, the heat maps parse as SVG and name both
//! axes and their metric, and bad axes are one line with exit code 2. Runs are tiny.

use crate::common::cli::{antlab, json, stderr, stdout};
use serde_json::Value;

const TINY: [&str; 4] = ["--set", "ants=10", "--set", "iterations=12"];

fn json_of(args: &[&str]) -> Value {
    let mut a = args.to_vec();
    a.extend(TINY);
    json(&antlab(&a))
}

#[test]
fn every_cell_of_a_grid_equals_trials_with_its_values() {
    let grid = json_of(&[
        "sweep",
        "--map",
        "maps/paper20.txt",
        "--param",
        "a=0:4:4",
        "--param",
        "dead_end=die,backtrack",
        "--runs",
        "3",
        "--seed",
        "7",
        "--json",
    ]);
    let cells = grid["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 4);
    for cell in cells {
        let (a, dead_end) = (&cell["a"], cell["dead_end"].as_str().unwrap());
        let set_a = format!("a={a}");
        let set_d = format!("dead_end={dead_end}");
        let t = json_of(&[
            "trials",
            "--map",
            "maps/paper20.txt",
            "--runs",
            "3",
            "--seed",
            "7",
            "--set",
            &set_a,
            "--set",
            &set_d,
            "--json",
        ]);
        let m = &cell["maps"][0];
        for key in [
            "success_rate",
            "succeeded",
            "length",
            "convergence",
            "best_path_turns",
        ] {
            assert_eq!(m[key], t[key], "{key} of cell a={a}, dead_end={dead_end}");
        }
        assert_eq!(m["turns"]["mean"], t["turns"]["mean"]);
        assert_eq!(m["turns"]["best"], t["turns"]["best"]);
        assert_eq!(m["optimum"]["length"], t["optimum"]["length"]);
        // One map: the pooled numbers are that map's.
        assert_eq!(cell["all"]["success_rate"], t["success_rate"]);
        assert_eq!(cell["all"]["gap_percent"]["mean"], m["gap_percent"]["mean"]);
    }
    assert_eq!(
        grid["base_cell"],
        Value::Null,
        "msaaco's a = 1 is not on the grid"
    );
    assert!(grid["best"]["gap"].is_array());
}

#[test]
fn heat_maps_parse_and_name_both_axes_and_their_metric() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("maps");
    let out_s = out.display().to_string();
    let mut args = vec![
        "sweep",
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--param",
        "rho=0.2:0.6:0.4",
        "--param",
        "a=0,1",
        "--runs",
        "2",
        "--heatmaps",
        &out_s,
    ];
    args.extend(TINY);
    let o = antlab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = stdout(&o);
    assert!(
        table.contains("mean gap % above A* on maps/u-trap.txt"),
        "{table}"
    );
    let labels = [
        ("success", "success rate (%)"),
        ("gap", "mean gap above A* (%)"),
        ("turns", "mean turns of the best path"),
        ("convergence", "mean convergence iteration"),
        ("cost", "mean ant moves per run"),
    ];
    for (file, label) in labels {
        let text = std::fs::read_to_string(out.join(format!("{file}.svg"))).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{file}.svg: {e}"));
        let texts: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .collect();
        let with_class = |class: &str| {
            doc.descendants()
                .filter(|n| n.attribute("class") == Some(class))
                .filter_map(|n| n.text())
                .collect::<Vec<_>>()
        };
        // Two maps and the pooled panel: each names its axes and the metric.
        assert_eq!(with_class("x-label"), ["ρ (rho)"; 3], "{file}");
        assert_eq!(with_class("y-label"), ["a"; 3], "{file}");
        assert_eq!(with_class("scale-label"), [label; 3], "{file}");
        assert!(
            texts
                .iter()
                .any(|t| t.contains(label) && t.contains("rho × a")),
            "{file}: title"
        );
        for panel in ["maps/paper20.txt", "maps/u-trap.txt", "every map pooled"] {
            assert!(texts.contains(&panel), "{file}: panel {panel}");
        }
        // msaaco's base (rho 0.2, a 1) is on the grid: outlined once per panel.
        let outlined = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("base"))
            .count();
        assert_eq!(outlined, 3, "{file}");
        let stars = doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("best"))
            .count();
        assert_eq!(
            stars,
            3 + 1,
            "{file}: a best cell per panel and the legend's star"
        );
    }
}

#[test]
fn bad_axes_are_one_line_and_exit_2() {
    let cases: [(&[&str], &str); 6] = [
        (&["--param", "a=0:1:0"], "--step 0"),
        (
            &["--param", "a", "--param", "rho", "--param", "beta"],
            "at most two",
        ),
        (&["--param", "a", "--param", "a=1,2"], "the same parameter"),
        (&["--param", "dead_end=die,fly"], "unknown value \"fly\""),
        (
            &["--param", "a", "--param", "rho", "--svg", "x.svg"],
            "--heatmaps",
        ),
        (
            &[
                "--param", "a=1:2", "--from", "1", "--to", "2", "--step", "1",
            ],
            "either after = or",
        ),
    ];
    for (extra, expect) in cases {
        let mut args = vec!["sweep", "--map", "maps/paper20.txt", "--runs", "1"];
        args.extend(extra);
        let o = antlab(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(expect), "{extra:?}: {err}");
    }
}

#[test]
fn one_numeric_param_on_one_map_is_the_classic_sweep_in_either_syntax() {
    let old = json_of(&[
        "sweep", "--param", "rho", "--from", "0.2", "--to", "0.4", "--step", "0.2", "--runs", "2",
        "--json",
    ]);
    let new = json_of(&[
        "sweep",
        "--param",
        "rho=0.2:0.4:0.2",
        "--runs",
        "2",
        "--json",
    ]);
    let strip = |mut v: Value| {
        for r in v["rows"].as_array_mut().unwrap() {
            r.as_object_mut().unwrap().remove("seconds_per_run");
        }
        v
    };
    assert_eq!(strip(old), strip(new));
}

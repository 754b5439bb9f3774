//! `antlab render`: the same frame for the same seed, whatever the thread count, and an
//! SVG that parses as XML with one polyline per drawn path.

use crate::common::cli::command;
use std::process::Command;

fn render(threads: &str, args: &[&str]) -> Vec<u8> {
    let mut all = vec!["render"];
    all.extend(args);
    let out = command(&all)
        .env("RAYON_NUM_THREADS", threads)
        .env_remove("NO_COLOR")
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn output_is_byte_identical_across_runs_and_thread_counts() {
    let args = [
        "--map",
        "maps/paper30.txt",
        "--seed",
        "7",
        "--iterations",
        "12",
        "--overlays",
        "heat,best,astar",
        "--size",
        "140x45",
    ];
    let one = render("1", &args);
    let four = render("4", &args);
    assert_eq!(one, four);
    assert_eq!(one, render("4", &args));
    let text = String::from_utf8(one).expect("utf-8");
    assert!(text.contains("12/100"), "{text}");
    assert!(text.contains("paper30"));
    assert!(!text.contains('\x1b'), "no escapes without --color");
    let colored = render("1", &[&args[..], &["--color"]].concat());
    assert!(String::from_utf8(colored).expect("utf-8").contains("\x1b["));
}

#[test]
fn svg_is_xml_with_one_polyline_per_drawn_path() {
    let dir = tempfile::tempdir().expect("temp dir");
    let svg = dir.path().join("fig.svg");
    let svg_arg = svg.display().to_string();
    render(
        "2",
        &[
            "--iterations",
            "8",
            "--overlays",
            "best,pheromone,astar,fewest-turns,jps",
            "--svg",
            &svg_arg,
        ],
    );
    let text = std::fs::read_to_string(&svg).expect("written");
    let doc = roxmltree::Document::parse(&text).expect("valid XML");
    let polylines: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .collect();
    let ids: Vec<&str> = polylines.iter().filter_map(|n| n.attribute("id")).collect();
    assert_eq!(
        ids,
        [
            "baseline-astar",
            "baseline-fewest-turns",
            "baseline-jps",
            "best"
        ]
    );
    // S and T as circles; a title, a legend entry per path, labelled axes.
    let ids: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .filter_map(|n| n.attribute("id"))
        .collect();
    assert_eq!(ids, ["start", "target"]);
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(str::to_string))
        .collect();
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("msaaco on ") && t.contains("iteration 8/100"))
    );
    for name in ["astar", "fewest-turns", "jps", "colony best"] {
        assert!(
            texts
                .iter()
                .any(|t| t.starts_with(&format!("{name}: length "))),
            "{name}: {texts:?}"
        );
    }
    assert!(texts.iter().any(|t| t == "x (cells)") && texts.iter().any(|t| t == "y (cells)"));
    assert!(doc.descendants().any(|n| n.attribute("id") == Some("heat")));
    let best = polylines
        .last()
        .and_then(|n| n.attribute("points"))
        .expect("points");
    assert!(best.split(' ').count() >= 20, "{best}");
}

#[test]
fn bad_flags_exit_2_with_one_line() {
    let out = Command::new(env!("CARGO_BIN_EXE_antlab"))
        .args(["render", "--overlays", "best,nonsense"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--overlays nonsense"), "{err}");
    assert_eq!(err.lines().count(), 1);
}

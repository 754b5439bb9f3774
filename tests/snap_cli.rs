//! `antlab snap` through the binary, as a user pins a tuned preset: record three cases,
//! check them clean, change the preset, check again — exit 1 with a readable diff of the
//! frames that changed and a one-line summary — then `--update`; and bad suites are one
//! line naming file:line:col with exit code 2.

use crate::common::cli::{command, stderr, stdout};
use std::path::Path;
use std::process::{Command, Output};

/// `antlab snap ARGS…` run in `dir`.
fn snap(dir: &Path, args: &[&str]) -> Output {
    let mut all = vec!["snap"];
    all.extend(args);
    command(&all)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

const SUITE: &str = r#"// Pins the tuned preset.
(cases: [
    (name: "tuned-k4", map: "maps/paper20.txt", preset: "tuned.ron", seed: 1, iterations: 4,
     set: ["ants=10"], overlays: ["best", "pheromone"], size: (100, 32)),
    (name: "tuned-a2", map: "maps/paper20.txt", preset: "tuned.ron", set: ["a=2", "ants=10"],
     seed: 3, iterations: 3, size: (90, 30)),
    (name: "aco", preset: "aco", set: ["ants=10"], iterations: 3, overlays: ["best", "astar"],
     size: (80, 24)),
])
"#;

#[test]
fn record_check_change_the_preset_and_see_the_diff() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    std::fs::create_dir(d.join("maps")).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::copy(root.join("maps/paper20.txt"), d.join("maps/paper20.txt")).unwrap();
    let preset = std::fs::read_to_string(root.join("presets/msaaco.ron")).unwrap();
    std::fs::write(d.join("tuned.ron"), &preset).unwrap();
    std::fs::write(d.join("frames.ron"), SUITE).unwrap();

    let o = snap(d, &["record", "frames.ron"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "recorded 3 frames in frames.frames\n");
    let frame = std::fs::read_to_string(d.join("frames.frames/tuned-k4.txt")).unwrap();
    assert!(
        frame.contains("4/100") && frame.contains("maps/paper20.txt"),
        "{frame}"
    );
    // The frame is what `antlab render` prints for the case.
    let render = Command::new(env!("CARGO_BIN_EXE_antlab"))
        .args([
            "render",
            "--map",
            "maps/paper20.txt",
            "--preset",
            "tuned.ron",
            "--seed",
            "1",
        ])
        .args([
            "--set",
            "ants=10",
            "--iterations",
            "4",
            "--overlays",
            "best,pheromone",
            "--size",
            "100x32",
        ])
        .current_dir(d)
        .output()
        .unwrap();
    assert_eq!(stdout(&render), frame);

    let o = snap(d, &["check", "frames.ron"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), "3 of 3 frames match\n");

    // A "tuning" of the preset changes its two frames, not aco's.
    std::fs::write(d.join("tuned.ron"), preset.replace("rho: 0.2", "rho: 0.6")).unwrap();
    let o = snap(d, &["check", "frames.ron"]);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(
        out.contains("case tuned-k4: render --map maps/paper20.txt --preset tuned.ron"),
        "{out}"
    );
    assert!(
        out.contains("--- frames.frames/tuned-k4.txt (recorded)\n+++ now\n@@ "),
        "{out}"
    );
    let removed = out
        .lines()
        .filter(|l| l.starts_with('-') && !l.starts_with("---"))
        .count();
    let added = out
        .lines()
        .filter(|l| l.starts_with('+') && !l.starts_with("+++"))
        .count();
    assert!(removed > 0 && added > 0, "{out}");
    assert!(!out.contains("case aco:"), "{out}");
    assert!(
        out.ends_with("2 of 3 frames changed: tuned-k4, tuned-a2\n"),
        "{out}"
    );
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");

    let o = snap(d, &["check", "frames.ron", "--update"]);
    assert!(o.status.success());
    assert!(stdout(&o).ends_with("2 of 3 frames changed: tuned-k4, tuned-a2 (updated)\n"));
    let o = snap(d, &["check", "frames.ron"]);
    assert_eq!(stdout(&o), "3 of 3 frames match\n");
}

#[test]
fn bad_suites_are_one_line_with_file_line_col_and_exit_2() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let cases = [
        (
            "(cases: [(name: \"x\", sizes: (90, 30))])",
            "bad.ron:1:",
            "sizes",
        ),
        (
            "(cases: [\n  (name: \"x\",\n   map: \"missing.txt\"),\n])",
            "bad.ron:3:4:",
            "no such file",
        ),
        (
            "(cases: [(name: \"x\",\n  size: (79, 24))])",
            "bad.ron:2:3:",
            "(80, 24)",
        ),
    ];
    for (suite, at, what) in cases {
        std::fs::write(d.join("bad.ron"), suite).unwrap();
        for action in ["record", "check"] {
            let o = snap(d, &[action, "bad.ron"]);
            assert_eq!(o.status.code(), Some(2), "{suite}");
            let err = stderr(&o);
            assert_eq!(err.lines().count(), 1, "{err}");
            assert!(err.starts_with(&format!("antlab: {at}")), "{suite}: {err}");
            assert!(err.contains(what), "{suite}: {err}");
        }
        assert!(
            !d.join("bad.frames").exists(),
            "nothing recorded from a bad suite"
        );
    }
}

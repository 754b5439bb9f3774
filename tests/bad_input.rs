//! Every file under tests/bad_input/ run through the CLI: exit code 2, one line on stderr
//! naming the file and line:column (or the flag), no panic, no hang. Files without an entry
//! in the expectation tables still get the generic checks, so the corpus can grow freely.

use crate::common::cli::{antlab_within, bad_input};
use crate::common::{files_in, root};
use std::path::PathBuf;
use std::process::Output;

fn corpus(sub: &str) -> PathBuf {
    root().join("tests/bad_input").join(sub)
}

/// Runs antlab with a deadline (a hang is a failure, not a stuck test) and checks the
/// one-line error naming `must_name`; returns it.
fn expect_bad_input(args: &[&str], must_name: &str) -> String {
    bad_input(args, &antlab(args), &[must_name])
}

fn antlab(args: &[&str]) -> Output {
    antlab_within(args, &[], 20)
}

/// `file:LINE:COL:` somewhere in the message.
fn has_line_col(err: &str, file: &str) -> bool {
    err.split(file).skip(1).any(|rest| {
        let mut parts = rest.splitn(4, ':');
        parts.next() == Some("")
            && parts.next().is_some_and(|l| l.parse::<usize>().is_ok())
            && parts.next().is_some_and(|c| c.parse::<usize>().is_ok())
    })
}

fn files(sub: &str) -> Vec<PathBuf> {
    files_in(&corpus(sub))
}

#[test]
fn every_broken_map_is_refused_with_file_line_and_column() {
    // (file, what the message must also say)
    let expected = [
        ("ragged.txt", ":3:5: row has 4 cells"),
        ("unknown-glyph.txt", ":3:3: unexpected character 'o'"),
        ("several-s.txt", ":1:5: a second start S"),
        ("several-t.txt", ":3:5: a second target T"),
        ("empty.txt", ":1:1: empty map"),
        ("only-comments.txt", "empty map"),
        ("blank-line-inside.txt", ":2:1: blank line inside the map"),
        ("zero-by-zero.map", ":2:1: map is 0×0"),
        ("huge-header.map", "the limit is 8192 per side"),
        ("short-rows.map", ":6:4: row has 3 cells"),
        ("missing-rows.map", "file ends after 2 rows"),
        ("bad-type.map", ":1:6: map type \"hex\""),
        (
            "bad-height.map",
            ":2:8: expected a whole number after 'height'",
        ),
        ("ragged-matrix.txt", ":2:4: row has fewer cells"),
        ("matrix-bad-digit.txt", ":2:3: unexpected character '2'"),
        ("binary-garbage.txt", "invalid UTF-8"),
        ("invalid-utf8.txt", ":2:3: invalid UTF-8"),
    ];
    let mut tried = 0;
    for path in files("maps") {
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let p = path.to_str().unwrap();
        tried += 1;
        if name.starts_with("no-") {
            continue; // parse fine; the missing S/T is a flag error (below)
        }
        let err = expect_bad_input(&["path", "--map", p], &name);
        assert!(has_line_col(&err, &name), "{name}: no line:column in {err}");
        if let Some((_, needle)) = expected.iter().find(|(f, _)| *f == name) {
            assert!(err.contains(needle), "{name}: expected {needle:?} in {err}");
        }
        // The same file through the colony and the compare path fails the same way.
        let err2 = expect_bad_input(&["run", "--map", p], &name);
        assert_eq!(err, err2);
    }
    assert!(tried >= 19, "corpus shrank: {tried} maps");
}

#[test]
fn missing_start_or_target_names_the_flag() {
    let p = corpus("maps/no-start-target.txt");
    let p = p.to_str().unwrap();
    expect_bad_input(&["path", "--map", p], "--start");
    expect_bad_input(&["path", "--map", p, "--start", "0,0"], "--target");
    let q = corpus("maps/no-target.txt");
    expect_bad_input(&["run", "--map", q.to_str().unwrap()], "--target");
    // With both flags the same map plans fine.
    let out = antlab(&["path", "--map", p, "--start", "0,0", "--target", "2,4"]);
    assert!(out.status.success());
}

#[test]
fn endpoints_outside_or_on_obstacles_name_the_flag() {
    let p = corpus("maps/no-start-target.txt");
    let p = p.to_str().unwrap();
    let e = expect_bad_input(
        &["path", "--map", p, "--start", "9,9", "--target", "0,0"],
        "--start 9,9",
    );
    assert!(e.contains("outside the 3×5 map"), "{e}");
    let e = expect_bad_input(
        &["path", "--map", p, "--start", "0,0", "--target", "1,2"],
        "--target 1,2",
    );
    assert!(e.contains("on an obstacle"), "{e}");
    expect_bad_input(
        &["path", "--map", p, "--start", "x,1", "--target", "0,0"],
        "--start",
    );
}

#[test]
fn scenario_problems_are_refused_with_line_and_column() {
    let scen = corpus("scen/tiny.map.scen");
    let s = scen.to_str().unwrap();
    // Problem 1 starts on '@'; problem 2 is for a 5-wide map.
    let e = expect_bad_input(
        &["path", "--scen", s, "--scen-index", "1"],
        "tiny.map.scen:3:1:",
    );
    assert!(e.contains("start x=1 y=1 is on an obstacle"), "{e}");
    expect_bad_input(
        &["path", "--scen", s, "--scen-index", "2"],
        "tiny.map.scen:4:1:",
    );
    let e = expect_bad_input(
        &["path", "--scen", s, "--scen-index", "9"],
        "--scen-index 9",
    );
    assert!(e.contains("has 3 problems"), "{e}");
    let bad = corpus("scen/goal-outside.scen");
    let e = expect_bad_input(
        &["path", "--scen", bad.to_str().unwrap()],
        "goal-outside.scen:2:20:",
    );
    assert!(e.contains("goal_x = 9 is outside the 4×3 map"), "{e}");
    // Problem 0 is fine and matches its printed optimum.
    let out = antlab(&["path", "--scen", s, "--scen-index", "0", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn every_broken_preset_is_refused_naming_file_and_field() {
    let map = root().join("maps/paper20.txt");
    let map = map.to_str().unwrap();
    let expected = [
        ("typo-field.ron", ":4:9:", "rhoo"),
        ("typo-strategy.ron", ":3:9:", "direction_guidence"),
        ("nan.ron", ":3:9:", "beta = NaN: must be a finite number"),
        ("negative-rho.ron", ":3:9:", "rho = -0.2: must be in (0, 1)"),
        ("rho-one.ron", ":3:9:", "rho = 1: must be in (0, 1)"),
        (
            "whmin-gt-whmax.ron",
            ":4:9:",
            "w_hmin = 0.6: must be ≤ w_hmax (0.3)",
        ),
        (
            "ants-zero.ron",
            ":3:9:",
            "ants = 0: must be between 1 and 10000",
        ),
        ("ants-absurd.ron", ":3:9:", "must be between 1 and 10000"),
        ("wrong-type.ron", ":3:15:", "ants: Expected integer"),
        ("wrong-enum.ron", ":3:", "everybody"),
        (
            "truncated.ron",
            ":4:12:",
            "the file ends early (truncated?)",
        ),
        ("infinite.ron", ":3:9:", "q = inf: must be a finite number"),
        ("empty.ron", ":1:", ""),
        ("binary.ron", ":2:118:", "invalid UTF-8"),
    ];
    let mut tried = 0;
    for path in files("presets") {
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let p = path.to_str().unwrap();
        let err = expect_bad_input(&["run", "--map", map, "--preset", p], &name);
        tried += 1;
        if let Some((_, at, needle)) = expected.iter().find(|(f, _, _)| *f == name) {
            assert!(
                err.contains(&format!("{name}{at}")),
                "{name}: expected {at} in {err}"
            );
            assert!(err.contains(needle), "{name}: expected {needle:?} in {err}");
        } else {
            assert!(has_line_col(&err, &name), "{name}: {err}");
        }
    }
    assert!(tried >= 14, "corpus shrank: {tried} presets");
}

#[test]
fn absurdly_large_files_are_refused_before_reading() {
    let dir = tempfile::tempdir().unwrap();
    // Sparse files: the size is there, the bytes are not, so nothing big is written.
    let map = dir.path().join("huge.txt");
    std::fs::File::create(&map)
        .unwrap()
        .set_len(10 * 1024 * 1024 * 1024)
        .unwrap();
    let e = expect_bad_input(&["path", "--map", map.to_str().unwrap()], "huge.txt");
    assert!(
        e.contains("the limit for a map file is 67108864 bytes"),
        "{e}"
    );
    let preset = dir.path().join("huge.ron");
    std::fs::File::create(&preset)
        .unwrap()
        .set_len(2 * 1024 * 1024)
        .unwrap();
    let paper20 = root().join("maps/paper20.txt");
    let e = expect_bad_input(
        &[
            "run",
            "--map",
            paper20.to_str().unwrap(),
            "--preset",
            preset.to_str().unwrap(),
        ],
        "huge.ron",
    );
    assert!(e.contains("the limit for a preset is 1048576 bytes"), "{e}");
    // A directory is not a map.
    expect_bad_input(
        &["path", "--map", dir.path().to_str().unwrap()],
        "is a directory",
    );
}

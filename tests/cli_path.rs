//! `antlab path` from the outside: bad input exits 2 with exactly one line naming the file
//! and line:column (or the flag), and the JSON has SPEC 7's fields.

use crate::common::cli::antlab;
use std::io::Write;

fn map_file(text: &str, suffix: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new()
        .suffix(suffix)
        .tempfile()
        .expect("temp file");
    f.write_all(text.as_bytes()).expect("write temp map");
    f
}

/// Runs `antlab path` on `text` and checks the exit code 2 and the single stderr line, which
/// must contain `expect` (a file:line:col or a flag).
fn rejects(text: &str, extra: &[&str], expect: impl Fn(&str) -> String) {
    let f = map_file(text, ".txt");
    let name = f.path().display().to_string();
    let mut args = vec!["path", "--map", name.as_str()];
    args.extend_from_slice(extra);
    let out = antlab(&args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {stderr}");
    assert!(
        out.stdout.is_empty(),
        "stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "not one line: {stderr:?}");
    let want = expect(&name);
    assert!(stderr.contains(&want), "{stderr:?} does not name {want:?}");
}

#[test]
fn ragged_row_names_line_and_column() {
    rejects("S...\n...\n...T\n", &[], |f| format!("{f}:2:4"));
}

#[test]
fn unknown_character_names_line_and_column() {
    rejects("S..\n.x.\n..T\n", &[], |f| format!("{f}:2:2"));
}

#[test]
fn second_start_names_line_and_column() {
    rejects("S..\n..S\n..T\n", &[], |f| format!("{f}:2:3"));
}

#[test]
fn missing_target_names_file_and_flag() {
    rejects("S..\n...\n", &[], |f| {
        format!("{f}: the map marks no target T: pass --target")
    });
}

#[test]
fn start_on_an_obstacle_names_the_flag() {
    rejects("S#.\n...\n..T\n", &["--start", "0,1"], |f| {
        format!("--start 0,1: on an obstacle in {f}")
    });
}

#[test]
fn empty_file_names_line_and_column() {
    rejects("", &[], |f| format!("{f}:1:1"));
}

#[test]
fn start_outside_the_map_names_the_flag() {
    rejects("S..\n..T\n", &["--start", "5,0"], |_| {
        "--start 5,0: outside".into()
    });
}

#[test]
fn scen_index_out_of_range_names_the_flag() {
    let map = map_file("type octile\nheight 2\nwidth 3\nmap\n...\n...\n", ".map");
    let map_name = map.path().display().to_string();
    let base = map
        .path()
        .file_name()
        .unwrap()
        .to_string_lossy()
        .to_string();
    let scen = map_file(
        &format!("version 1\n0\t{base}\t3\t2\t0\t0\t2\t1\t2.41421356\n"),
        ".scen",
    );
    let scen_name = scen.path().display().to_string();
    let out = antlab(&[
        "path",
        "--map",
        &map_name,
        "--scen",
        &scen_name,
        "--scen-index",
        "3",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr:?}");
    assert!(
        stderr.contains("--scen-index 3") && stderr.contains(&scen_name),
        "{stderr}"
    );
    // Index 0 is fine, and its optimum is reported.
    let ok = antlab(&[
        "path", "--map", &map_name, "--scen", &scen_name, "--algo", "jps", "--json",
    ]);
    assert_eq!(ok.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&ok.stdout).expect("JSON");
    assert!((v["length"].as_f64().unwrap() - v["scen_optimal"].as_f64().unwrap()).abs() < 1e-6);
}

const OPEN: &str = "; test map\nS...\n.##.\n...T\n";

#[test]
fn json_has_the_spec_fields() {
    let f = map_file(OPEN, ".txt");
    let out = antlab(&[
        "path",
        "--map",
        &f.path().display().to_string(),
        "--algo",
        "astar",
        "--json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["algo"], "astar");
    assert_eq!(v["found"], true);
    let path: Vec<[usize; 2]> = serde_json::from_value(v["path"].clone()).expect("path cells");
    assert_eq!(path.first(), Some(&[0, 0]));
    assert_eq!(path.last(), Some(&[2, 3]));
    // Length and turns are those of the printed cells.
    let cells: Vec<antlab::grid::Pos> = path
        .iter()
        .map(|&[r, c]| antlab::grid::Pos::new(r, c))
        .collect();
    let len = v["length"].as_f64().unwrap();
    assert_eq!(len, antlab::grid::path_length(&cells));
    assert_eq!(
        v["turns"].as_u64().unwrap() as usize,
        antlab::grid::turns(&cells)
    );
    assert!(v["expanded"].as_u64().is_some());
}

#[test]
fn all_algorithms_as_a_json_array_and_a_table() {
    let f = map_file(OPEN, ".txt");
    let name = f.path().display().to_string();
    let out = antlab(&["path", "--map", &name, "--algo", "all", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).expect("JSON array");
    let names: Vec<&str> = v.iter().filter_map(|o| o["algo"].as_str()).collect();
    assert_eq!(
        names,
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
    let table = antlab(&["path", "--map", &name, "--algo", "all"]);
    assert_eq!(table.status.code(), Some(0));
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(
        text.lines().nth(1).is_some_and(|l| l.contains("expanded")),
        "{text}"
    );
    assert_eq!(
        text.lines().filter(|l| l.contains(" yes ")).count(),
        7,
        "{text}"
    );
}

#[test]
fn unreachable_target_is_found_false_without_path_and_exit_0() {
    let f = map_file("S.#.\n..#T\n", ".txt");
    let out = antlab(&[
        "path",
        "--map",
        &f.path().display().to_string(),
        "--algo",
        "jps",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["found"], false);
    assert!(v.get("path").is_none(), "{v}");
}

#[test]
fn bundled_maps_load_and_are_solvable_except_no_path() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("maps");
    for (name, solvable) in [
        ("paper20.txt", true),
        ("paper30.txt", true),
        ("u-trap.txt", true),
        ("maze.txt", true),
        ("no-path.txt", false),
    ] {
        let map = antlab::grid::Map::load(&dir.join(name)).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            map.title().is_some_and(|t| t.contains("antlab")),
            "{name}: first comment"
        );
        let (s, t) = (map.start.expect("S"), map.target.expect("T"));
        let r = antlab::search::plan(
            antlab::search::Algo::AStar,
            &map.grid,
            s,
            t,
            antlab::grid::Diagonal::NoCornerCut,
        );
        assert_eq!(r.found, solvable, "{name}");
    }
}

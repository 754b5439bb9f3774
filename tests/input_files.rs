//! Every kind of input file through the binary: what is not a regular file is refused at
//! once (no hang on a FIFO, no endless read of a device), each refusal one line naming the
//! file and what it is; byte-order marks, plain seeds, matrix cells and frame sizes as the
//! user wrote them.

use crate::common::cli::{self, antlab_within, bad_input};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Each input file flag of the binary, with `F` where the file goes.
const INPUTS: &[&[&str]] = &[
    &["path", "--map", "F"],
    &["run", "--preset", "F"],
    &["path", "--scen", "F"],
    &["run", "--replay", "F"],
    &["merge", "F"],
    &["snap", "check", "F"],
    &[
        "tune",
        "--maps",
        "maps/paper20.txt",
        "--budget",
        "40",
        "--resume",
        "F",
    ],
    &["trials", "--runs", "2", "--preset", "aco", "--map", "F"],
];

fn with_file<'a>(args: &[&'a str], file: &'a str) -> Vec<&'a str> {
    args.iter()
        .map(|&a| if a == "F" { file } else { a })
        .collect()
}

/// Runs every input flag on `file` and checks each is refused at once, naming `what`.
fn refused_everywhere(file: &Path, what: &str) -> usize {
    let name = file.to_str().unwrap();
    for args in INPUTS {
        let args = with_file(args, name);
        let clock = Instant::now();
        let out = antlab_within(&args, &[], 20);
        assert!(
            clock.elapsed() < Duration::from_secs(10),
            "{args:?} took {:?}",
            clock.elapsed()
        );
        bad_input(&args, &out, &[name, what]);
    }
    INPUTS.len()
}

fn fifo(dir: &Path) -> PathBuf {
    let p = dir.join("pipe");
    let ok = std::process::Command::new("mkfifo")
        .arg(&p)
        .status()
        .unwrap();
    assert!(ok.success());
    p
}

#[test]
fn every_input_refuses_devices_and_fifos_at_once_naming_what_they_are() {
    let mut tried = 0;
    for dev in ["/dev/zero", "/dev/urandom", "/dev/null"] {
        tried += refused_everywhere(Path::new(dev), "is a character device, not a regular file");
    }
    let dir = tempfile::tempdir().unwrap();
    tried += refused_everywhere(
        &fifo(dir.path()),
        "is a FIFO (named pipe), not a regular file",
    );
    tried += refused_everywhere(dir.path(), "is a directory");
    assert_eq!(tried, 5 * INPUTS.len());
}

#[test]
fn a_keys_file_linked_to_a_device_or_a_fifo_is_refused_at_start() {
    let dir = tempfile::tempdir().unwrap();
    let antlab_dir = dir.path().join("antlab");
    std::fs::create_dir(&antlab_dir).unwrap();
    let keys = antlab_dir.join("keys.ron");
    let xdg = dir.path().to_str().unwrap();
    std::os::unix::fs::symlink("/dev/zero", &keys).unwrap();
    let out = antlab_within(&["tui"], &[("XDG_CONFIG_HOME", xdg)], 20);
    bad_input(&["tui"], &out, &["keys.ron", "is a character device"]);
    std::fs::remove_file(&keys).unwrap();
    let status = std::process::Command::new("mkfifo")
        .arg(&keys)
        .status()
        .unwrap();
    assert!(status.success());
    let out = antlab_within(&["tui"], &[("XDG_CONFIG_HOME", xdg)], 20);
    bad_input(&["tui"], &out, &["keys.ron", "is a FIFO"]);
}

#[test]
fn a_file_over_its_limit_names_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let suite = dir.path().join("suite.ron");
    // Sparse: the size is there, the bytes are not.
    std::fs::File::create(&suite)
        .unwrap()
        .set_len(17 * 1024 * 1024)
        .unwrap();
    let name = suite.to_str().unwrap();
    let args = ["snap", "check", name];
    let out = antlab_within(&args, &[], 20);
    bad_input(
        &args,
        &out,
        &[name, "the limit for a snapshot suite is 16777216 bytes"],
    );
}

#[test]
fn a_byte_order_mark_is_accepted_in_every_input() {
    let dir = tempfile::tempdir().unwrap();
    let bom = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, format!("\u{feff}{text}")).unwrap();
        p.to_str().unwrap().to_string()
    };
    let map = bom("m.txt", "S..\n...\n..T\n");
    let preset = bom("p.ron", "(name: \"bom\", params: (ants: 4, iterations: 3))");
    let suite = bom(
        "s.ron",
        "(cases: [(name: \"one\", map: \"m.txt\", preset: \"p.ron\", size: (80, 24))])",
    );
    let run = ["run", "--map", &map, "--preset", &preset, "--json"];
    let out = antlab_within(&run, &[], 60);
    assert_eq!(out.status.code(), Some(0), "{}", cli::stderr(&out));
    let record = ["snap", "record", &suite];
    let out = antlab_within(&record, &[], 60);
    assert_eq!(out.status.code(), Some(0), "{}", cli::stderr(&out));
    let scen = bom(
        "m.scen",
        "version 1\n0\tm.map\t3\t3\t0\t0\t2\t2\t2.8284271247\n",
    );
    let out = antlab_within(&["path", "--map", &map, "--scen", &scen], &[], 60);
    assert_eq!(out.status.code(), Some(0), "{}", cli::stderr(&out));
}

#[test]
fn a_preset_seed_may_be_a_plain_number_or_some() {
    let dir = tempfile::tempdir().unwrap();
    for (text, seed) in [("seed: 5", 5), ("seed: Some(6)", 6)] {
        let p = dir.path().join("p.ron");
        std::fs::write(&p, format!("(params: (ants: 4, iterations: 3), {text})")).unwrap();
        let args = ["run", "--preset", p.to_str().unwrap(), "--json"];
        let out = antlab_within(&args, &[], 60);
        assert_eq!(out.status.code(), Some(0), "{text}: {}", cli::stderr(&out));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["seed"], seed, "{text}");
    }
}

#[test]
fn a_matrix_cell_other_than_0_or_1_is_named_where_it_stands() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.txt");
    std::fs::write(&p, "0 0 2\n0 0 0\n").unwrap();
    let name = p.to_str().unwrap();
    let args = ["path", "--map", name, "--start", "0,0", "--target", "1,1"];
    let out = antlab_within(&args, &[], 20);
    let e = bad_input(&args, &out, &[&format!("{name}:1:5:"), "'2'"]);
    assert!(e.contains("0/1 matrix"), "{e}");
}

#[test]
fn frame_sizes_name_their_limits_in_render_and_in_suites() {
    let args = ["render", "--size", "1001x100"];
    let out = antlab_within(&args, &[], 20);
    bad_input(&args, &out, &["--size 1001x100", "1000x1000"]);
    let dir = tempfile::tempdir().unwrap();
    let suite = dir.path().join("s.ron");
    std::fs::write(
        &suite,
        "(cases: [\n  (name: \"big\", size: (1001, 100)),\n])\n",
    )
    .unwrap();
    let name = suite.to_str().unwrap();
    let args = ["snap", "check", name];
    let out = antlab_within(&args, &[], 20);
    let e = bad_input(&args, &out, &[&format!("{name}:2:")]);
    assert!(e.contains("(1000, 1000)") && !e.contains("--size"), "{e}");
}

#[test]
fn a_replay_finds_its_map_by_content_and_names_the_log_when_none_matches() {
    use antlab::tuning_log::{End, MapRecord, Position, PresetLabel, TuningLog, VERSION};
    let logs = tempfile::tempdir().unwrap();
    let elsewhere = tempfile::tempdir().unwrap();
    let map = std::fs::read_to_string("maps/paper20.txt").unwrap();
    std::fs::write(logs.path().join("m.txt"), &map).unwrap();
    // The same name in the working folder, with an obstacle on T.
    let mut other: Vec<String> = map.lines().map(str::to_string).collect();
    let last = other.len() - 1;
    other[last].replace_range(19..20, "#");
    std::fs::write(elsewhere.path().join("m.txt"), other.join("\n") + "\n").unwrap();
    let problem = antlab::grid::ProblemSpec {
        map: Some(logs.path().join("m.txt")),
        ..Default::default()
    }
    .load(antlab::grid::Endpoints::Require)
    .unwrap();
    let mut config = antlab::colony::Config::default();
    config.params.iterations = 2;
    let mut colony = antlab::colony::Colony::new(
        problem.grid(),
        problem.start,
        problem.target,
        config.clone(),
        1,
    )
    .unwrap();
    colony.run();
    let label = PresetLabel {
        name: "msaaco".into(),
        file: None,
    };
    let log = TuningLog {
        version: VERSION,
        map: MapRecord {
            name: "m.txt".into(),
            path: Some("m.txt".into()),
            absolute: None,
            hash: problem.source.hash.clone(),
            text: None,
            start: problem.start,
            target: problem.target,
            scenario: None,
        },
        seed: 1,
        preset: label.clone(),
        config,
        changes: Vec::new(),
        end: End {
            at: Position::of(&colony),
            preset: label,
        },
    };
    let file = logs.path().join("p.log.ron");
    log.save(&file).unwrap();
    let name = file.to_str().unwrap();
    let run = |dir: &Path| {
        std::process::Command::new(env!("CARGO_BIN_EXE_antlab"))
            .args(["run", "--replay", name])
            .current_dir(dir)
            .output()
            .unwrap()
    };
    let out = run(elsewhere.path());
    assert_eq!(out.status.code(), Some(0), "{}", cli::stderr(&out));
    // No file with the log's content anywhere: the log and the hash are named, no flag.
    std::fs::write(logs.path().join("m.txt"), other.join("\n") + "\n").unwrap();
    let out = run(elsewhere.path());
    let e = bad_input(
        &["run", "--replay", name],
        &out,
        &[name, "differs from the one this log was recorded on"],
    );
    assert!(!e.contains("--target"), "{e}");
}

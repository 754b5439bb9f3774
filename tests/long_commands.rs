//! The long commands (trials, compare, sweep, report, tune, merge) at the edges, through the
//! binary: what cannot fit or cannot be true is refused before the first run with one line;
//! outputs are checked before the work; a stopped command exits 130 and says its results
//! are partial; a race file refuses edits and a second writer; a closed log stream never
//! costs a result.

use crate::common::cli::{antlab_within, bad_input, stderr, stdout};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const MAP: &str = "maps/paper20.txt";

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_antlab")
}

/// A shell command line with `antlab` as the built binary, from the project folder.
fn sh(script: &str, secs: u64) -> Output {
    let line = script.replace("antlab ", &format!("{} ", bin()));
    let child = Command::new("sh")
        .arg("-c")
        .arg(&line)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let id = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(Duration::from_secs(secs)) {
        Ok(out) => out.unwrap(),
        Err(_) => {
            let _ = Command::new("kill").arg("-9").arg(id.to_string()).status();
            panic!("{line} hung for {secs} s");
        }
    }
}

/// A small tune writing `dir/tuned.ron` (and `dir/tuned.race.jsonl`).
fn tiny_tune(dir: &Path, budget: &str) -> Vec<String> {
    tune_into(&dir.join("tuned.ron"), budget)
}

fn tune_into(out: &Path, budget: &str) -> Vec<String> {
    [
        "tune",
        "--maps",
        MAP,
        "--budget",
        budget,
        "--set",
        "ants=4",
        "--set",
        "iterations=4",
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([out.display().to_string()])
    .collect()
}

fn refs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn merge_refuses_a_shard_out_of_range_and_a_run_that_cannot_be_true() {
    let dir = tempfile::tempdir().unwrap();
    let mut parts = Vec::new();
    for i in 1..=3 {
        let args = [
            "trials",
            "--runs",
            "6",
            "--set",
            "ants=4",
            "--set",
            "iterations=4",
            "--json",
        ];
        let shard = format!("{i}/3");
        let mut a = args.to_vec();
        a.extend(["--shard", &shard]);
        let out = antlab_within(&a, &[], 60);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        parts.push(stdout(&out));
    }
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let good: Vec<String> = (0..3)
        .map(|i| write(&format!("p{i}.json"), &parts[i]))
        .collect();
    let merged = antlab_within(
        &refs(&[
            "merge".into(),
            good[0].clone(),
            good[1].clone(),
            good[2].clone(),
        ]),
        &[],
        60,
    );
    assert_eq!(merged.status.code(), Some(0), "{}", stderr(&merged));
    for bad_shard in ["\"index\":5", "\"index\":0"] {
        let edited = parts[1].replacen("\"index\":2", bad_shard, 1);
        let file = write("bad.json", &edited);
        let args = ["merge", &good[0], &file, &good[2]];
        let out = antlab_within(&args, &[], 20);
        bad_input(&args, &out, &[&file, "expected I/N with 1 ≤ I ≤ N"]);
    }
    // A part that is not JSON of a part: the place once, then what is wrong.
    let edited = parts[1].replacen("\"turns\":", "\"turns\":-", 1);
    let file = write("turns.json", &edited);
    let args = ["merge", &good[0], &file, &good[2]];
    let out = antlab_within(&args, &[], 20);
    let e = bad_input(&args, &out, &[&format!("{file}:1:"), "expected usize"]);
    assert!(!e.contains(" at line "), "{e}");
    // A best of −5.0: no path is that short.
    let v: serde_json::Value = serde_json::from_str(&parts[2]).unwrap();
    let first = v["outcomes"][0]["length"].to_string();
    let edited = parts[2].replacen(&format!("\"length\":{first}"), "\"length\":-5.0", 1);
    assert_ne!(edited, parts[2]);
    let file = write("neg.json", &edited);
    let args = ["merge", &good[0], &good[1], &file];
    let out = antlab_within(&args, &[], 20);
    bad_input(&args, &out, &[&file, "cannot be true", "length -5"]);
}

#[test]
fn search_budgets_beyond_any_clock_or_given_twice_are_refused() {
    let cases: [&[&str]; 4] = [
        &["path", "--algo", "guided", "--budget", "1e20s"],
        &["path", "--algo", "guided", "--budget", "5,5,5"],
        &["compare", "--runs", "2", "--guided-budget", "1e99s"],
        &["tune", "--maps", MAP, "--guided-budget", "1e99s"],
    ];
    for args in cases {
        let out = antlab_within(args, &[], 20);
        bad_input(args, &out, &["--"]);
    }
    let args = ["path", "--algo", "guided", "--budget", "5,6"];
    let out = antlab_within(&args, &[], 20);
    bad_input(&args, &out, &["the states are given twice"]);
}

#[test]
fn run_counts_whose_results_cannot_fit_are_refused_before_any_run() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("r").display().to_string();
    let cases: [&[&str]; 6] = [
        &[
            "trials",
            "--runs",
            "1000000000",
            "--set",
            "iterations=5",
            "--set",
            "ants=2",
        ],
        &["trials", "--runs", "1000000000", "--shard", "1/1000"],
        &["compare", "--runs", "3000000"],
        &[
            "sweep", "--param", "a", "--from", "1", "--to", "9", "--step", "1", "--runs", "3000000",
        ],
        &[
            "report", "--maps", MAP, "--runs", "3000000", "--out", &out_dir,
        ],
        &["tune", "--maps", MAP, "--budget", "1000000000"],
    ];
    for args in cases {
        let clock = Instant::now();
        let out = antlab_within(args, &[], 20);
        bad_input(args, &out, &["more than one command holds"]);
        assert!(
            clock.elapsed() < Duration::from_secs(5),
            "{args:?}: {:?}",
            clock.elapsed()
        );
    }
}

#[test]
fn running_out_of_memory_or_threads_is_one_line_and_threads_are_capped() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.txt");
    let mut text = String::with_capacity(4001 * 4000);
    for r in 0..4000 {
        let mut row = ".".repeat(4000);
        if r == 0 {
            row.replace_range(0..1, "S");
        }
        if r == 3999 {
            row.replace_range(3999..4000, "T");
        }
        text += &row;
        text.push('\n');
    }
    std::fs::write(&big, text).unwrap();
    // The colony's tables on 16 million cells need about 1 GB; 600 MB is not enough.
    let script = format!(
        "ulimit -v 600000; RUST_BACKTRACE=1 antlab run --map {} --set ants=2 --set iterations=1",
        big.display()
    );
    let out = sh(&script, 120);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.starts_with("antlab: out of memory: "), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    // 256 worker stacks do not fit in 200 MB.
    let out = sh(
        "ulimit -v 200000; RAYON_NUM_THREADS=256 antlab trials --runs 2 --set iterations=2",
        60,
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("cannot start the worker threads"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    let args = ["trials", "--runs", "3", "--set", "iterations=3", "--json"];
    let out = antlab_within(&args, &[("RAYON_NUM_THREADS", "99999999999")], 60);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(
        stderr(&out),
        "antlab: RAYON_NUM_THREADS=99999999999: using 256 threads, the most antlab starts\n"
    );
}

/// Starts `args`, waits until `ready` holds (or `after` has passed), sends `signal`.
fn stopped(args: &[&str], signal: &str, ready: &dyn Fn() -> bool, after: Duration) -> Output {
    let child = Command::new(bin())
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let clock = Instant::now();
    while !ready() && clock.elapsed() < after {
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(300));
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args([signal, &pid])
            .status()
            .unwrap()
            .success()
    );
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    rx.recv_timeout(Duration::from_secs(60))
        .expect("it stops after the runs in progress")
        .unwrap()
}

#[test]
fn a_stopped_command_exits_130_and_says_what_it_wrote_is_partial() {
    let args = ["trials", "--runs", "200000", "--json"];
    let out = stopped(&args, "-INT", &|| false, Duration::from_secs(1));
    assert_eq!(out.status.code(), Some(130), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("the partial JSON");
    assert_eq!(v["interrupted"], true);
    let err = stderr(&out);
    assert!(err.contains("the results written are partial"), "{err}");
    // SIGTERM during a report: a valid partial report, as with Ctrl-C.
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("report");
    let name = out_dir.display().to_string();
    let args = ["report", "--maps", MAP, "--runs", "400", "--out", &name];
    let out = stopped(&args, "-TERM", &|| false, Duration::from_secs(2));
    assert_eq!(out.status.code(), Some(130), "{}", stderr(&out));
    let index = std::fs::read_to_string(out_dir.join("index.md")).expect("index.md written");
    assert!(index.contains("PARTIAL REPORT"), "{index}");
    assert!(stderr(&out).contains("partial"), "{}", stderr(&out));
}

#[test]
fn outputs_are_checked_before_the_first_run() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let f = file.display().to_string();
    let missing = dir.path().join("missing/out").display().to_string();
    let under_file = format!("{f}/sub");
    let fifo_path = dir.path().join("pipe");
    let made = Command::new("mkfifo").arg(&fifo_path).status().unwrap();
    assert!(made.success());
    let fifo = fifo_path.display().to_string();
    // A link to /dev/null: were it replaced, the link would be, not the device.
    let link = dir.path().join("null.svg");
    std::os::unix::fs::symlink("/dev/null", &link).unwrap();
    let null_link = link.display().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["report", "--maps", MAP, "--runs", "1000", "--out", &f],
            "is a file",
        ),
        (
            vec![
                "report",
                "--maps",
                MAP,
                "--runs",
                "1000",
                "--out",
                &under_file,
            ],
            "is a file",
        ),
        (
            vec![
                "report",
                "--maps",
                MAP,
                "--runs",
                "1000",
                "--out",
                "/proc/antlab",
            ],
            "cannot write",
        ),
        (
            vec!["tune", "--maps", MAP, "--budget", "4000", "--out", &missing],
            "does not exist",
        ),
        (
            vec![
                "tune", "--maps", MAP, "--budget", "4000", "--log", &missing, "--out", &f,
                "--force",
            ],
            "does not exist",
        ),
        (
            vec![
                "sweep", "--param", "a", "--from", "0", "--to", "9", "--step", "1", "--runs",
                "500", "--csv", &missing,
            ],
            "does not exist",
        ),
        (vec!["render", "--svg", &missing], "does not exist"),
        // A landscape's heat maps, and a one-parameter sweep that cannot draw them.
        (
            vec![
                "sweep",
                "--param",
                "a=0:4:1",
                "--param",
                "rho=0.1:0.9:0.1",
                "--runs",
                "500",
                "--heatmaps",
                &f,
            ],
            "is a file; expected a folder",
        ),
        (
            vec![
                "sweep",
                "--param",
                "a=0:4:1",
                "--param",
                "rho=0.1:0.9:0.1",
                "--runs",
                "500",
                "--heatmaps",
                &under_file,
            ],
            "is a file, so no folder can be made in it",
        ),
        (
            vec![
                "sweep",
                "--param",
                "a",
                "--from",
                "0",
                "--to",
                "9",
                "--step",
                "1",
                "--runs",
                "500",
                "--heatmaps",
                &missing,
            ],
            "--heatmaps draws a landscape",
        ),
        // A device or a FIFO is never replaced by an output file.
        (
            vec![
                "sweep", "--param", "a", "--from", "0", "--to", "9", "--step", "1", "--runs",
                "500", "--csv", &fifo,
            ],
            "is a FIFO (named pipe), not a regular file",
        ),
        (
            vec!["render", "--svg", &null_link],
            "is a character device, not a regular file",
        ),
        (
            vec![
                "tune", "--maps", MAP, "--budget", "4000", "--log", &fifo, "--out", &f, "--force",
            ],
            "is a FIFO (named pipe), not a regular file",
        ),
        (
            vec!["race", "x.jsonl", "--out", &f],
            "is a file; expected a folder",
        ),
        (vec!["man", "--out", &under_file], "is a file, so no folder"),
    ];
    for (args, why) in cases {
        let clock = Instant::now();
        let out = antlab_within(&args, &[], 20);
        let e = bad_input(&args, &out, &[why]);
        assert!(!e.contains("os error"), "{e}");
        assert!(
            clock.elapsed() < Duration::from_secs(3),
            "{args:?} ran first"
        );
    }
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata(&fifo_path).unwrap().file_type().is_fifo());
    assert!(std::fs::symlink_metadata(&link).unwrap().is_symlink());
}

#[test]
fn a_closed_log_stream_never_costs_the_tuned_preset() {
    // `head -0` closes the pipe before the race log is written; `head -5` after its first
    // lines (with a log longer than the pipe holds, the same as `head -0`).
    for head in ["head -0", "head -5"] {
        let dir = tempfile::tempdir().unwrap();
        let args = tiny_tune(dir.path(), "60");
        let script = format!("antlab {} 2>&1 | {head}", args.join(" "));
        let out = sh(&script, 120);
        assert!(out.status.success());
        let tuned = std::fs::read_to_string(dir.path().join("tuned.ron"));
        assert!(
            tuned.is_ok_and(|t| t.contains("params")),
            "{head}: tuned.ron written"
        );
    }
}

#[test]
fn a_new_tune_replaces_nothing_without_force_and_a_race_file_takes_one_writer() {
    let dir = tempfile::tempdir().unwrap();
    let args = tiny_tune(dir.path(), "60");
    let out = antlab_within(&refs(&args), &[], 120);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = antlab_within(&refs(&args), &[], 20);
    bad_input(&refs(&args), &out, &["--out", "exists; pass --force"]);
    let mut forced = args.clone();
    forced.push("--force".into());
    let out = antlab_within(&refs(&forced), &[], 120);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // A race file with another --race path but an existing finished race.
    let race = dir.path().join("tuned.race.jsonl").display().to_string();
    let mut again = tune_into(&dir.path().join("other.ron"), "60");
    again.extend(["--race".into(), race.clone()]);
    let out = antlab_within(&refs(&again), &[], 20);
    bad_input(
        &refs(&again),
        &out,
        &[&race, "holds a finished race", "--force"],
    );
    // A long race holds its file; a second writer is refused at once.
    let long_dir = tempfile::tempdir().unwrap();
    let long = tiny_tune(long_dir.path(), "400000");
    let long: Vec<String> = long
        .into_iter()
        .map(|a| {
            if a == "iterations=4" {
                "iterations=300".into()
            } else {
                a
            }
        })
        .collect();
    let mut first = Command::new(bin())
        .args(&long)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let race = long_dir.path().join("tuned.race.jsonl");
    let clock = Instant::now();
    while std::fs::read_to_string(&race).map_or(0, |t| t.lines().count()) < 3 {
        assert!(clock.elapsed() < Duration::from_secs(60), "no race file");
        std::thread::sleep(Duration::from_millis(50));
    }
    let mut resume = long.clone();
    resume.extend(["--resume".into(), race.display().to_string()]);
    let out = antlab_within(&refs(&resume), &[], 20);
    let _ = first.kill();
    let _ = first.wait();
    bad_input(
        &refs(&resume),
        &out,
        &["another antlab tune is writing this race file"],
    );
}

#[test]
fn a_race_file_changed_by_hand_is_refused_at_the_line_and_other_inputs_name_the_value() {
    let dir = tempfile::tempdir().unwrap();
    let args = tiny_tune(dir.path(), "60");
    let out = antlab_within(&refs(&args), &[], 120);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let race: PathBuf = dir.path().join("tuned.race.jsonl");
    let good = std::fs::read_to_string(&race).unwrap();
    // One run made a success of length 25, below paper20's A* optimum (33.31…).
    let lines: Vec<&str> = good.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.starts_with("{\"run\""))
        .unwrap()
        + 3;
    let v: serde_json::Value = serde_json::from_str(lines[at]).unwrap();
    let length = v["outcome"]["length"].to_string();
    let edited_line = lines[at].replacen(&format!("\"length\":{length}"), "\"length\":25.0", 1);
    let mut edited = lines.clone();
    edited[at] = &edited_line;
    std::fs::write(&race, edited.join("\n") + "\n").unwrap();
    let mut resume = args.clone();
    resume.extend(["--resume".into(), race.display().to_string()]);
    let out = antlab_within(&refs(&resume), &[], 60);
    let place = format!("{}:{}:1:", race.display(), at + 1);
    bad_input(&refs(&resume), &out, &[&place, "hash"]);
    // Other inputs: the first value that differs, both sides.
    std::fs::write(&race, &good).unwrap();
    let other: Vec<String> = resume
        .iter()
        .map(|a| {
            if a == "ants=4" {
                "ants=5".into()
            } else {
                a.clone()
            }
        })
        .collect();
    let out = antlab_within(&refs(&other), &[], 60);
    bad_input(&refs(&other), &out, &["base.ants is 4 in the file, 5 here"]);
}

#[test]
fn the_command_line_says_what_is_wrong_with_a_value() {
    // A negative value is the value of its flag, never an unknown flag `-1`.
    let negative: [&[&str]; 8] = [
        &["path", "--start", "-1,0"],
        &["trials", "--runs", "-5"],
        &["run", "--seed", "-1"],
        &["path", "--scen-index", "-1"],
        &["path", "--algo", "guided", "--budget", "-1s"],
        &["trials", "--guided-budget", "-5"],
        &["render", "--size", "-5x3"],
        &["tune", "--maps", MAP, "--max-seconds-per-run", "-1"],
    ];
    for args in negative {
        let out = antlab_within(args, &[], 20);
        let (flag, value) = (args[args.len() - 2], args[args.len() - 1]);
        let e = bad_input(args, &out, &[flag, value]);
        assert!(!e.contains("unexpected argument"), "{e}");
    }
    for sets in [["w_hmin=0.95", "w_hmax=1"], ["w_hmax=1", "w_hmin=0.95"]] {
        let args = [
            "run",
            "--set",
            sets[0],
            "--set",
            sets[1],
            "--set",
            "iterations=3",
            "--json",
        ];
        let out = antlab_within(&args, &[], 60);
        assert_eq!(out.status.code(), Some(0), "{sets:?}: {}", stderr(&out));
    }
    let out = antlab_within(&["path", "--start", "0,0", "--target", "0,0"], &[], 20);
    assert_eq!(out.status.code(), Some(0));
    assert!(!stdout(&out).contains("-0.0"), "{}", stdout(&out));
    let dir = tempfile::tempdir().unwrap();
    let scen = dir.path().join("empty.scen");
    std::fs::write(&scen, "version 1\n").unwrap();
    let name = scen.display().to_string();
    let args = ["path", "--map", MAP, "--scen", &name];
    let out = antlab_within(&args, &[], 20);
    bad_input(&args, &out, &["has no problems"]);
    // `F.scen:N` names itself, not a --scen-index that was never passed.
    std::fs::write(
        dir.path().join("p.map"),
        "type octile\nheight 2\nwidth 2\nmap\n..\n..\n",
    )
    .unwrap();
    let scen = dir.path().join("p.scen");
    std::fs::write(&scen, "version 1\n0\tp.map\t2\t2\t0\t0\t1\t1\t1.41421356\n").unwrap();
    let problem = format!("{}:9", scen.display());
    let args = ["tune", "--maps", &problem, "--budget", "10"];
    let out = antlab_within(&args, &[], 20);
    let e = bad_input(&args, &out, &[&problem, "has 1 problem"]);
    assert!(!e.contains("--scen-index"), "{e}");
    // A race file that cannot be made is bad input (exit 2), like every other output.
    let mut tune = tiny_tune(dir.path(), "60");
    tune.extend(["--race".into(), "/proc/antlab.race.jsonl".into()]);
    let out = antlab_within(&refs(&tune), &[], 20);
    bad_input(&refs(&tune), &out, &["--race", "/proc/antlab.race.jsonl"]);
    let out = antlab_within(&["tui"], &[("TERM", "dumb")], 20);
    bad_input(&["tui"], &out, &["TERM=dumb"]);
}

#[test]
fn a_file_size_limit_fails_a_write_with_a_line_and_stale_temporary_files_go() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("sweep.csv");
    let stale = dir.path().join(".antlab-sweep.csv.4194305.Ab3dE9.tmp");
    std::fs::write(&stale, "left by a kill -9").unwrap();
    let args = format!(
        "antlab sweep --param a --from 0 --to 4 --step 1 --runs 2 --set iterations=3 --csv {}",
        csv.display()
    );
    let out = sh(&args, 60);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(!stale.exists(), "the stale temporary file was removed");
    // ulimit -f 0: no byte may be written; the write fails with a line, not SIGXFSZ, and
    // the line names the file, not the temporary one nor the OS's error number.
    let out = sh(&format!("ulimit -f 0; {args}"), 60);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(
        err,
        format!("antlab: --csv {}: File too large\n", csv.display())
    );
    // Results sent to a file through stdout: the line says they are not there.
    let script = format!(
        "ulimit -f 0; antlab trials --runs 2 --set iterations=2 --json > {}",
        dir.path().join("t.json").display()
    );
    let out = sh(&script, 60);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert_eq!(
        stderr(&out),
        "antlab: cannot write the results to stdout: File too large\n"
    );
    // A race file whose first line could not be written is not left to block the next
    // tune ("exists and is not a race file").
    let tune = tiny_tune(dir.path(), "20").join(" ");
    let out = sh(&format!("ulimit -f 0; antlab {tune}"), 60);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("File too large"), "{}", stderr(&out));
    assert!(!dir.path().join("tuned.race.jsonl").exists());
    let out = sh(&format!("antlab {tune}"), 120);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
}

//! `tune` and `ablate` through the binary: a tune interrupted at a fixed point, by Ctrl-C
//! or by SIGKILL and resumed ends byte for byte where a straight run ends; the log and
//! winner do not depend on the thread count; `--holdout` reports every unseen map for the
//! base and the winner; `--initial` presets enter the first race; `ablate` walks one change
//! at a time; bad input is one line and exit code 2. Colonies are tiny (8 ants, 6
//! iterations) so every tune takes well under a second of runs.

use crate::common::cli::{antlab, antlab_with, command, stderr, stdout};
use crate::common::{empty_scratch, shared};
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn path(dir: &Path, name: &str) -> String {
    dir.join(name).display().to_string()
}

/// A tune on paper20 and u-trap with tiny colonies, writing into `dir` under `tag`.
fn tune_args(dir: &Path, tag: &str, budget: &str) -> Vec<String> {
    [
        "tune",
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--budget",
        budget,
        "--seed",
        "5",
        "--set",
        "ants=8",
        "--set",
        "iterations=6",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([
        "--out".into(),
        path(dir, &format!("{tag}.ron")),
        "--log".into(),
        path(dir, &format!("{tag}.log")),
        "--race".into(),
        path(dir, &format!("{tag}.race.jsonl")),
    ])
    .collect()
}

/// `args` continued from `race`: the same flags, `--resume` instead of `--race`.
fn resume_args(args: &[String], race: &str) -> Vec<String> {
    let mut a = args.to_vec();
    if let Some(at) = a.iter().position(|s| s == "--race") {
        a.drain(at..at + 2);
    }
    a.extend(["--resume".into(), race.into()]);
    a
}

fn refs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

fn read(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The JSON of a tune without what the wall clock decides (time per run) and without
/// the file names that differ between two runs.
fn comparable(text: &str) -> Value {
    fn strip(v: &mut Value) {
        match v {
            Value::Object(map) => {
                map.retain(|k, _| {
                    !k.contains("seconds")
                        && !["out", "race_file", "preset_files", "front_svg"].contains(&k.as_str())
                });
                map.values_mut().for_each(strip);
            }
            Value::Array(items) => items.iter_mut().for_each(strip),
            _ => {}
        }
    }
    let mut v: Value = serde_json::from_str(text).expect("one JSON object");
    strip(&mut v);
    v
}

#[test]
fn a_tune_stopped_at_a_fixed_point_and_resumed_ends_as_a_straight_run() {
    let dir = empty_scratch("tune_cli/stop_resume");
    let mut straight = tune_args(&dir, "straight", "300");
    straight.push("--json".into());
    let s = antlab(&refs(&straight));
    assert!(s.status.success(), "{}", stderr(&s));

    let mut first = tune_args(&dir, "cut", "300");
    first.push("--json".into());
    let mut stopped = first.clone();
    stopped.extend(["--stop-after".into(), "100".into()]);
    let o = antlab(&refs(&stopped));
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    let race = path(&dir, "cut.race.jsonl");
    let err = stderr(&o);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains(&format!("run the same command with --resume {race}")),
        "{err}"
    );
    assert!(stdout(&o).is_empty());
    assert!(!dir.join("cut.ron").exists(), "no winner before the end");
    // Starting again without --resume would lose the work: refused.
    let again = antlab(&refs(&first));
    assert_eq!(again.status.code(), Some(2));
    assert!(
        stderr(&again).contains("holds an unfinished race"),
        "{}",
        stderr(&again)
    );
    // Stop a second time further on, then finish.
    let resumed = resume_args(&first, &race);
    let mut twice = resumed.clone();
    twice.extend(["--stop-after".into(), "200".into()]);
    assert_eq!(antlab(&refs(&twice)).status.code(), Some(130));
    let r = antlab(&refs(&resumed));
    assert!(r.status.success(), "{}", stderr(&r));
    assert_eq!(
        read(&dir, "cut.log"),
        read(&dir, "straight.log"),
        "the race log"
    );
    assert_eq!(
        read(&dir, "cut.ron"),
        read(&dir, "straight.ron"),
        "the winner"
    );
    assert_eq!(comparable(&stdout(&r)), comparable(&stdout(&s)));
    let log = String::from_utf8(read(&dir, "straight.log")).unwrap();
    assert!(
        log.contains("race 2:") && log.contains("post-selection among"),
        "{log}"
    );
}

/// Spawns a tune, waits until its race file holds `lines` lines, sends `signal`.
fn interrupt(args: &[String], race: &Path, lines: usize, signal: &str) -> std::process::ExitStatus {
    let mut child = command(&refs(args))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let clock = Instant::now();
    loop {
        let held = std::fs::read_to_string(race).map_or(0, |t| t.lines().count());
        if held >= lines {
            break;
        }
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the tune ended ({status}) before its race file had {lines} lines");
        }
        assert!(clock.elapsed() < Duration::from_secs(120), "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args([signal, &pid])
            .status()
            .unwrap()
            .success()
    );
    child.wait().unwrap()
}

/// A tune long enough to be caught in the middle: bigger colonies, 700 runs.
fn long_args(dir: &Path, tag: &str) -> Vec<String> {
    let mut a = tune_args(dir, tag, "700");
    a.extend([
        "--set".into(),
        "ants=30".into(),
        "--set".into(),
        "iterations=30".into(),
    ]);
    a
}

#[test]
fn ctrl_c_and_a_crash_leave_a_race_file_that_resumes_to_the_same_end() {
    let dir = empty_scratch("tune_cli/signals");
    let s = antlab(&refs(&long_args(&dir, "straight")));
    assert!(s.status.success(), "{}", stderr(&s));
    for (tag, signal, code) in [("int", "-INT", Some(130)), ("kill", "-KILL", None)] {
        let args = long_args(&dir, tag);
        let race = dir.join(format!("{tag}.race.jsonl"));
        let status = interrupt(&args, &race, 60, signal);
        assert_eq!(status.code(), code, "{tag}: {status}");
        let r = antlab(&refs(&resume_args(&args, &race.display().to_string())));
        assert!(r.status.success(), "{tag}: {}", stderr(&r));
        assert_eq!(
            read(&dir, &format!("{tag}.log")),
            read(&dir, "straight.log"),
            "{tag}"
        );
        assert_eq!(
            read(&dir, &format!("{tag}.ron")),
            read(&dir, "straight.ron"),
            "{tag}"
        );
    }
}

#[test]
fn the_same_log_and_winner_on_one_thread_and_on_two() {
    let dir = empty_scratch("tune_cli/threads");
    for (tag, n) in [("one", "1"), ("two", "2")] {
        let o = antlab_with(
            &refs(&tune_args(&dir, tag, "300")),
            &[("RAYON_NUM_THREADS", n)],
        );
        assert!(o.status.success(), "{}", stderr(&o));
    }
    assert_eq!(read(&dir, "one.log"), read(&dir, "two.log"));
    assert_eq!(read(&dir, "one.ron"), read(&dir, "two.ron"));
}

#[test]
fn holdout_reports_every_unseen_map_for_the_base_and_the_winner() {
    let dir = empty_scratch("tune_cli/holdout");
    let mut args = tune_args(&dir, "h", "200");
    args.extend([
        "--holdout".into(),
        "maps/paper30.txt".into(),
        "maps/maze.txt".into(),
        "--holdout-runs".into(),
        "3".into(),
    ]);
    let text = antlab(&refs(&args));
    assert!(text.status.success(), "{}", stderr(&text));
    let out = stdout(&text);
    let section = out
        .split("holdout, maps the race never saw")
        .nth(1)
        .expect(&out);
    for map in ["maps/paper30.txt", "maps/maze.txt", "all"] {
        assert!(
            section.lines().any(|l| l.starts_with(map)),
            "{map} in\n{out}"
        );
    }
    assert!(
        section.contains("colony seeds 1000005..1000007"),
        "{section}"
    );
    let mut with_json = args.clone();
    // The same --out again: replacing it is asked for.
    with_json.extend(["--json".into(), "--force".into()]);
    let j = antlab(&refs(&with_json));
    assert!(j.status.success(), "{}", stderr(&j));
    let v: Value = serde_json::from_str(&stdout(&j)).unwrap();
    let rows = v["holdout"]["maps"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for row in rows {
        for who in ["base", "winner"] {
            assert_eq!(row[who]["runs"], 3, "{row}");
            let rate = row[who]["success_rate"].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&rate));
        }
        assert!(row["optimum"].as_f64().unwrap() > 0.0);
    }
    // The base's holdout figures are what `trials` measures with the same seeds.
    let t = antlab(&[
        "trials",
        "--map",
        "maps/maze.txt",
        "--runs",
        "3",
        "--seed",
        "1000005",
        "--set",
        "ants=8",
        "--set",
        "iterations=6",
        "--json",
    ]);
    let t: Value = serde_json::from_str(&stdout(&t)).unwrap();
    assert_eq!(rows[1]["base"]["success_rate"], t["success_rate"]);
    assert_eq!(
        rows[1]["base"]["mean_length"].as_f64(),
        t["length"]["mean"].as_f64(),
        "{}",
        rows[1]
    );
    assert_eq!(v["on_race_maps"]["maps"].as_array().unwrap().len(), 2);
    // Every race and holdout map, winner against base, flagged by the numbers beside it.
    let per_map = v["per_map"].as_array().unwrap();
    let sets: Vec<&str> = per_map.iter().map(|r| r["set"].as_str().unwrap()).collect();
    assert_eq!(sets, ["race", "race", "holdout", "holdout"]);
    assert_eq!(per_map[3]["base"]["success_rate"], t["success_rate"]);
    let mut flagged = Vec::new();
    for row in per_map {
        let (b, w) = (&row["base"], &row["winner"]);
        let rate = |s: &Value| s["success_rate"].as_f64().unwrap();
        let gap = |s: &Value| s["mean_gap_percent"].as_f64();
        let worse =
            rate(w) < rate(b) || matches!((gap(w), gap(b)), (Some(x), Some(y)) if x > y + 1e-9);
        assert_eq!(row["regression"], worse, "{row}");
        let length = &row["paired"]["length"];
        assert_eq!(
            length["n"].as_u64(),
            b["runs"].as_u64(),
            "every seed is paired: {row}"
        );
        if worse {
            flagged.push(format!(
                "{} {}",
                row["set"].as_str().unwrap(),
                row["map"].as_str().unwrap()
            ));
        }
    }
    let named: Vec<String> = v["regressions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap().to_string())
        .collect();
    assert_eq!(named, flagged);
    // The printed summary names them first, before the pooled figures.
    let head: String = out.split("tuned on").next().unwrap().to_string();
    if flagged.is_empty() {
        assert!(head.starts_with("no regression"), "{out}");
    } else {
        assert!(head.starts_with("REGRESSIONS"), "{out}");
        for f in &flagged {
            assert!(head.contains(f.as_str()), "{f} in\n{head}");
        }
    }
    assert!(
        out.contains("the winner against the base, map by map"),
        "{out}"
    );
}

/// A point in SPEC 7's three objectives pooled over maps from `trials --json` of each:
/// (success rate, mean gap %, mean turns, mean moves per run).
fn pooled(trials: &[Value]) -> (f64, f64, f64, f64) {
    let f = |v: &Value| v.as_f64().unwrap_or(0.0);
    let runs: f64 = trials.iter().map(|t| f(&t["runs"])).sum();
    let found: f64 = trials.iter().map(|t| f(&t["succeeded"])).sum();
    let over_found = |key: &str, sub: &str| {
        trials
            .iter()
            .map(|t| f(&t[key][sub]) * f(&t["succeeded"]))
            .sum::<f64>()
            / found
    };
    let moves = trials
        .iter()
        .map(|t| f(&t["moves_per_run"]) * f(&t["runs"]))
        .sum::<f64>()
        / runs;
    (
        found / runs,
        over_found("gap_percent", "mean"),
        over_found("turns", "mean"),
        moves,
    )
}

#[test]
fn a_pareto_tune_writes_a_front_that_is_mutually_non_dominated_on_the_race_maps() {
    let dir = empty_scratch("tune_cli/pareto");
    let out = path(&dir, "front.ron");
    let maps = ["maps/paper20.txt", "maps/u-trap.txt"];
    let mut args = vec![
        "tune",
        "--maps",
        maps[0],
        maps[1],
        "--budget",
        "200",
        "--set",
        "ants=8",
        "--set",
        "iterations=10",
        "--params",
        "dead_end,deposit,beta",
        "--objective",
        "pareto",
        "--guided-budget",
        "off",
        "--out",
        &out,
        "--json",
    ];
    let log = path(&dir, "front.log");
    args.extend(["--log", &log]);
    let o = antlab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["objective"], "pareto");
    let front = v["front"].as_array().unwrap();
    let files: Vec<&str> = v["preset_files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(
        front.len() >= 2 && front.len() <= 8,
        "a front of a trade-off: {front:?}"
    );
    assert_eq!(files.len(), front.len());
    assert_eq!(files[0], path(&dir, "front-1.ron"));
    assert!(
        !dir.join("front.ron").exists(),
        "a front is written as front-1.ron …"
    );
    let svg = std::fs::read_to_string(dir.join("front-front.svg")).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
    assert_eq!(svg.matches("class=\"dot\"").count(), front.len());
    // Each written preset, run by `trials` on the race's maps with the race's seeds (round
    // r: seed 1 + r), pooled: no member dominates another (SPEC 7, at equal success rate).
    let rounds = front[0]["rounds"].as_u64().unwrap().to_string();
    let points: Vec<(f64, f64, f64, f64)> = files
        .iter()
        .map(|f| {
            let per_map: Vec<Value> = maps
                .iter()
                .map(|m| {
                    let t = antlab(&[
                        "trials", "--map", m, "--preset", f, "--runs", &rounds, "--seed", "1",
                        "--json",
                    ]);
                    assert!(t.status.success(), "{}", stderr(&t));
                    serde_json::from_str(&stdout(&t)).unwrap()
                })
                .collect();
            pooled(&per_map)
        })
        .collect();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0);
    for (p, row) in points.iter().zip(front) {
        // The tune's own figures are these.
        assert!(
            close(p.1, row["gap_percent"].as_f64().unwrap()),
            "{p:?} {row}"
        );
        assert!(
            close(p.3, row["moves_per_run"].as_f64().unwrap()),
            "{p:?} {row}"
        );
    }
    for (i, a) in points.iter().enumerate() {
        for (j, b) in points.iter().enumerate() {
            let no_worse = [(a.1, b.1), (a.2, b.2), (a.3, b.3)]
                .iter()
                .all(|(x, y)| x <= y || close(*x, *y));
            let better = [(a.1, b.1), (a.2, b.2), (a.3, b.3)]
                .iter()
                .any(|(x, y)| x < y && !close(*x, *y));
            assert!(
                i == j || !(close(a.0, b.0) && no_worse && better),
                "{} dominates {}: {a:?} {b:?}",
                files[i],
                files[j]
            );
        }
    }
    let log = std::fs::read_to_string(&log).unwrap();
    assert!(
        log.contains("objective: success rate, then non-domination"),
        "{log}"
    );
    // irace's markers on every round, Kendall's W on every tested one, the rule stated.
    assert!(log.contains("rule: the Friedman test"), "{log}");
    for line in log
        .lines()
        .filter(|l| l.contains(" round ") && l.contains("(seed "))
    {
        let marker = line.trim_start().chars().nth(1).unwrap();
        assert!("x-!=.".contains(marker), "{line}");
        if line.contains("Friedman T") {
            assert!(line.contains("Kendall's W = ") && marker != 'x', "{line}");
        } else {
            assert!(marker == 'x' || marker == '.', "{line}");
        }
    }
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn blocks_make_a_group_of_maps_one_block_and_the_check_reports_each_group() {
    let dir = empty_scratch("tune_cli/blocks");
    let folder = shared::public_maps().display().to_string();
    let mut args = tune_args(&dir, "b", "120");
    args.extend([
        "--blocks".to_string(),
        "folder".to_string(),
        "--maps".to_string(),
        shared::public_map("rps_test0_20x20.txt"),
        "--holdout".to_string(),
        "maps/maze.txt".to_string(),
        shared::public_map("rps_test1_20x20.txt"),
        "--holdout-runs".to_string(),
        "2".to_string(),
        "--guided-budget".to_string(),
        "off".to_string(),
        "--json".to_string(),
    ]);
    let o = antlab(&refs(&args));
    assert!(o.status.success(), "{}", stderr(&o));
    let log = String::from_utf8(read(&dir, "b.log")).unwrap();
    assert!(
        log.contains("blocks (--blocks folder)")
            && log.contains(&format!("maps (2), {folder} (1)")),
        "{log}"
    );
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let groups: Vec<(String, String)> = v["per_group"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| {
            (
                g["set"].as_str().unwrap().to_string(),
                g["map"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let want = [
        ("race", "maps"),
        ("race", folder.as_str()),
        ("holdout", "maps"),
        ("holdout", folder.as_str()),
    ]
    .map(|(a, b)| (a.to_string(), b.to_string()));
    assert_eq!(groups, want);
    // A group of one map is that map's own figures.
    let per_map = v["per_map"].as_array().unwrap();
    let group = &v["per_group"][1];
    assert_eq!(
        group["winner"]["success_rate"],
        per_map[2]["winner"]["success_rate"]
    );
    let gap = |v: &Value| v["base"]["mean_gap_percent"].as_f64();
    match (gap(group), gap(&per_map[2])) {
        (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9, "{a} {b}"),
        (a, b) => assert_eq!(a, b),
    }
    assert_eq!(v["per_group"][3]["regression"], per_map[4]["regression"]);
}

#[test]
fn a_weighted_tune_ranks_by_the_weighted_sum_and_says_so() {
    let dir = empty_scratch("tune_cli/weighted");
    let mut args = tune_args(&dir, "w", "120");
    args.extend([
        "--objective".into(),
        "weighted:1,0,2".into(),
        "--json".into(),
    ]);
    let o = antlab(&refs(&args));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["objective"], "weighted:1,0,2");
    let log = String::from_utf8(read(&dir, "w.log")).unwrap();
    assert!(
        log.contains("objective: success rate, then 1·gap + 0·turns + 2·moves per run"),
        "{log}"
    );
    for bad in ["weighted:1,2", "weighted:0,0,0", "weighted:-1,1,1", "best"] {
        let mut a = tune_args(&dir, "bad", "120");
        a.extend(["--objective".into(), bad.into()]);
        let o = antlab(&refs(&a));
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert_eq!(stderr(&o).lines().count(), 1, "{bad}: {}", stderr(&o));
    }
}

#[test]
fn initial_presets_enter_the_first_race_and_narrowed_params_are_all_that_vary() {
    let dir = empty_scratch("tune_cli/initial");
    let preset = dir.join("mine.ron");
    std::fs::write(
        &preset,
        "(name: \"mine\", strategies: (dead_end: backtrack, guidance_reference: current))\n",
    )
    .unwrap();
    let mut args = tune_args(&dir, "i", "200");
    args.extend([
        "--params".into(),
        "dead_end,guidance_reference,rho".into(),
        "--initial".into(),
        preset.display().to_string(),
        "--json".into(),
    ]);
    let o = antlab(&refs(&args));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let first = &v["candidates"][1];
    assert_eq!(first["origin"], format!("from {}", preset.display()));
    assert_eq!(first["values"]["dead_end"], "backtrack");
    assert_eq!(first["values"]["guidance_reference"], "current");
    assert!(
        v["races"][0]["entrants"]
            .as_array()
            .unwrap()
            .contains(&1.into())
    );
    for c in v["candidates"].as_array().unwrap() {
        for name in c["values"].as_object().unwrap().keys() {
            assert!(
                ["dead_end", "guidance_reference", "rho"].contains(&name.as_str()),
                "{c}"
            );
        }
    }
}

#[test]
fn cost_limits_make_runs_over_them_count_as_failures() {
    let dir = empty_scratch("tune_cli/limits");
    for (tag, flag, value, says) in [
        (
            "t",
            "--max-seconds-per-run",
            "0.000000001",
            "a run slower than 0.000000001 s",
        ),
        (
            "m",
            "--max-slowdown",
            "0.000001",
            "a run with more than 0.000001 × the base's moves",
        ),
    ] {
        let mut args = tune_args(&dir, tag, "200");
        args.extend([flag.into(), value.into(), "--json".into()]);
        let o = antlab(&refs(&args));
        assert!(o.status.success(), "{}", stderr(&o));
        let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
        assert_eq!(
            v["winner"]["objective"]["success_rate"], 0.0,
            "{flag}: every run is over"
        );
        let log = String::from_utf8(read(&dir, &format!("{tag}.log"))).unwrap();
        assert!(log.contains(says), "{log}");
    }
    let plain = antlab(&refs(&tune_args(&dir, "p", "200")));
    assert!(plain.status.success());
    let log = String::from_utf8(read(&dir, "p.log")).unwrap();
    assert!(log.contains("success 100%"), "{log}");
}

#[test]
fn ablate_walks_one_change_at_a_time_to_the_target() {
    let dir = empty_scratch("tune_cli/ablate");
    let to = dir.join("to.ron");
    std::fs::write(
        &to,
        "(name: \"to\", params: (rho: 0.5, q0_initial: 0.9), \
         strategies: (dead_end: backtrack, deterministic_transition: true))\n",
    )
    .unwrap();
    let to_s = to.display().to_string();
    let args = [
        "ablate",
        "--from",
        "aco2",
        "--to",
        &to_s,
        "--maps",
        "maps/paper20.txt",
        "maps/u-trap.txt",
        "--runs",
        "3",
        "--set",
        "ants=8",
        "--set",
        "iterations=6",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let o = antlab(&with_json);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let steps = v["steps"].as_array().unwrap();
    // aco2 → to: rho, dead_end, and deterministic_transition (which brings q0_initial;
    // aco2 has it off), and the pheromone switches msaaco-style `to` turns on.
    let first_names: Vec<&str> = steps[1..]
        .iter()
        .map(|s| s["change"][0]["name"].as_str().unwrap())
        .collect();
    assert!(
        first_names.contains(&"deterministic_transition"),
        "{first_names:?}"
    );
    assert!(
        !first_names.contains(&"q0_initial"),
        "moves with its switch"
    );
    let det = steps
        .iter()
        .find(|s| s["change"][0]["name"] == "deterministic_transition")
        .unwrap();
    assert!(
        det["change"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["name"] == "q0_initial")
    );
    let last = &steps[steps.len() - 1]["preset"];
    let target = antlab::preset::Preset::load(&to).unwrap().config();
    let mut target_json = antlab::experiment::output::config_json(&target);
    target_json["ants"] = 8.into();
    target_json["iterations"] = 6.into();
    assert_eq!(last, &target_json, "the walk ends at --to");
    for (i, s) in steps.iter().enumerate() {
        assert_eq!(s["objective"]["runs"], 6, "3 runs on 2 maps at step {i}");
        assert_eq!(
            s["tried"],
            if i == 0 { 0 } else { steps.len() - i },
            "step {i}"
        );
    }
    let text = stdout(&antlab(&args));
    assert!(
        text.contains("aco2 (start)") && text.contains("Δ mean length"),
        "{text}"
    );
    assert!(
        text.contains("deterministic_transition: false → true (with q0_initial: 0.5 → 0.9"),
        "{text}"
    );
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn a_movingai_problem_is_named_by_its_scenario_line() {
    // arena.map.scen problem 21: "2 maps/dao/arena.map 49 49 1 12 12 14 11.8284", i.e.
    // start x=1 y=12 → [12, 1], target x=12 y=14 → [14, 12].
    let dir = empty_scratch("tune_cli/scen");
    let mut args = tune_args(&dir, "s", "60");
    let at = args.iter().position(|a| a == "--maps").unwrap();
    args.splice(
        at + 1..at + 3,
        [format!(
            "{}:21",
            crate::common::shared::movingai_file("arena.map.scen")
        )],
    );
    args.push("--json".into());
    let o = antlab(&refs(&args));
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let map = &v["maps"][0];
    assert_eq!(map["start"], serde_json::json!([12, 1]));
    assert_eq!(map["target"], serde_json::json!([14, 12]));
    assert_eq!(map["scenario"]["index"], 21);
    let optimum = v["on_race_maps"]["maps"][0]["optimum"].as_f64().unwrap();
    assert!(
        (optimum - 11.8284).abs() < 1e-4,
        "A* agrees with the scenario: {optimum}"
    );
}

#[test]
fn bad_input_is_one_line_naming_the_flag_or_file_and_exit_2() {
    let dir = empty_scratch("tune_cli/bad");
    let broken = dir.join("broken.txt");
    std::fs::write(&broken, "S...\n..x.\n...T\n").unwrap();
    let broken_s = broken.display().to_string();
    let corrupt = dir.join("corrupt.jsonl");
    // A finished race of other inputs, and a corrupt one.
    let other = antlab(&refs(&tune_args(&dir, "other", "100")));
    assert!(other.status.success(), "{}", stderr(&other));
    let race = std::fs::read_to_string(dir.join("other.race.jsonl")).unwrap();
    let mut lines: Vec<&str> = race.lines().collect();
    lines[2] = "{\"run\":[0,0,0],\"outcome\":{\"seed\":5,\"found\":yes}}";
    std::fs::write(&corrupt, lines.join("\n") + "\n").unwrap();
    let corrupt_s = corrupt.display().to_string();
    let other_s = path(&dir, "other.race.jsonl");
    let with = |extra: &[&str]| {
        let mut a = tune_args(&dir, "x", "100");
        a.extend(extra.iter().map(|s| s.to_string()));
        a
    };
    let cases: Vec<(Vec<String>, String)> = vec![
        (
            tune_args(&dir, "x", "0"),
            "--budget 0: must be at least 1".into(),
        ),
        (tune_args(&dir, "x", "12"), "--budget 12: too small".into()),
        (
            with(&["--params", "a,rhoo"]),
            "--params rhoo: unknown parameter".into(),
        ),
        (
            with(&["--params", "ants"]),
            "--params ants: cannot be tuned".into(),
        ),
        (with(&["--holdout", &broken_s]), format!("{broken_s}:2:3")),
        (with(&["--initial", "nope"]), "--initial nope".into()),
        (
            resume_args(&with(&[]), &corrupt_s),
            format!("{corrupt_s}:3:"),
        ),
        (
            // The same flags as `other` but another budget.
            resume_args(&tune_args(&dir, "other", "120"), &other_s),
            format!(
                "{other_s}: belongs to other inputs: --budget differs (budget is 100 in the file, 120 here)"
            ),
        ),
        (
            resume_args(&with(&[]), "no-such.jsonl"),
            "no-such.jsonl".into(),
        ),
        (
            with(&["--max-seconds-per-run", "0"]),
            "--max-seconds-per-run 0: must be a positive".into(),
        ),
    ];
    for (args, needle) in cases {
        let o = antlab(&refs(&args));
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(&needle), "{args:?}: {err}");
        assert!(stdout(&o).is_empty());
        assert!(!dir.join("x.ron").exists(), "nothing written: {args:?}");
    }
    assert!(
        !dir.join("x.race.jsonl").exists(),
        "no race file from bad flags"
    );
    let to = dir.join("always.ron");
    std::fs::write(&to, "(params: (diagonal: always))\n").unwrap();
    let to_s = to.display().to_string();
    for (args, needle) in [
        (
            vec!["ablate", "--to", &to_s, "--maps", "maps/paper20.txt"],
            "--to: diagonal",
        ),
        (
            vec![
                "ablate",
                "--to",
                "aco",
                "--maps",
                "maps/paper20.txt",
                "--runs",
                "0",
            ],
            "--runs 0",
        ),
        (
            vec!["ablate", "--to", "aco", "--maps", &broken_s],
            &format!("{broken_s}:2:3"),
        ),
    ] {
        let o = antlab(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

//! The tuning log and the workbench's export, driven with keys through `App::handle` as the
//! terminal loop drives it: changes made mid-run are logged where they applied, `P` saves
//! the log beside the preset, `X` exports the frame, figure, statistics, result and log,
//! and `antlab run --replay` re-runs the log to the same result JSON, byte for byte. Bad logs are refused with file:line:col, exit 2.

use crate::common::cli::antlab;
use crate::common::files_in;
use crate::common::tui::{app_on, frame_at, press_n, retype, run_to_end, select, type_param};
use antlab::tui::Event;
use antlab::tui::app::App;
use antlab::tui::mode::PickerKind;
use antlab::tuning_log::{Change, TuningLog};
use ratatui::crossterm::event::KeyCode;
use std::path::Path;
use std::process::Command;

const MAP: &str = "maps/paper20.txt";

/// `P`, the path typed over the prefilled one, Enter.
fn save_preset(a: &mut App, path: &Path) {
    a.press(KeyCode::Char('P'));
    retype(a, &path.display().to_string());
    a.press(KeyCode::Enter);
}

/// Three mid-run changes by key presses: `a` after 37 moves, `q0_initial` three ants
/// later, `rho` after one more iteration; then the run to its end.
fn tweaked_run(a: &mut App) {
    press_n(a, KeyCode::Char('.'), 37);
    select(a, "a");
    a.press(KeyCode::Right);
    press_n(a, KeyCode::Char('m'), 3);
    type_param(a, "q0_initial", "0.65");
    a.press(KeyCode::Char('n'));
    select(a, "rho");
    a.press(KeyCode::Left);
    run_to_end(a);
}

#[test]
fn three_mid_run_changes_saved_with_p_replay_to_the_same_json_byte_for_byte() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_on(MAP, 120, 40);
    a.set_export_dir(dir.path().join("export"));
    tweaked_run(&mut a);

    // Logged where they applied: the iteration and the move count of the run.
    let log = a.tuning_log_now();
    let sets: Vec<(String, usize, u64)> = log
        .changes
        .iter()
        .map(|e| match &e.change {
            Change::Set { params, .. } => {
                assert_eq!(params.len(), 1, "{e:?}");
                (params[0].param.clone(), e.at.iteration, e.at.moves)
            }
            other => panic!("not a parameter change: {other:?}"),
        })
        .collect();
    assert_eq!(sets.len(), 3, "{sets:?}");
    assert_eq!((sets[0].0.as_str(), sets[0].1, sets[0].2), ("a", 1, 37));
    assert_eq!((sets[1].0.as_str(), sets[1].1), ("q0_initial", 1));
    assert!(sets[1].2 > 37, "three ants walked: {sets:?}");
    assert_eq!((sets[2].0.as_str(), sets[2].1), ("rho", 2));
    assert!(sets[2].2 > sets[1].2, "{sets:?}");
    assert_eq!(a.change_iterations(), vec![1, 1, 2]);

    let preset = dir.path().join("tuned.ron");
    save_preset(&mut a, &preset);
    let log_path = dir.path().join("tuned.log.ron");
    assert!(log_path.exists(), "{:?}", files_in(dir.path()));
    assert!(
        a.ui.message.text.contains("tuned.log.ron") && a.ui.message.text.contains("3 changes"),
        "{}",
        a.ui.message.text
    );
    a.press(KeyCode::Char('X'));
    let exported = files_in(&dir.path().join("export"));
    let json = exported
        .iter()
        .find(|p| p.extension().is_some_and(|x| x == "json"))
        .expect("the result JSON was exported");

    let replay = replayed(&log_path, "tuned.log.ron");
    let workbench = std::fs::read(json).expect("read the export");
    assert_eq!(
        replay,
        String::from_utf8_lossy(&workbench),
        "the replay prints what the workbench exported"
    );
    // From another folder the relative map path is found where it was when the log began.
    let elsewhere = Command::new(env!("CARGO_BIN_EXE_antlab"))
        .current_dir(dir.path())
        .args(["run", "--replay", &log_path.display().to_string(), "--json"])
        .output()
        .expect("the binary runs");
    assert!(
        elsewhere.status.success(),
        "{}",
        String::from_utf8_lossy(&elsewhere.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&elsewhere.stdout), replay);
    // And it is the run the workbench shows: its best path and length.
    let v: serde_json::Value = serde_json::from_str(&replay).expect("JSON");
    let best = a.colony().best().expect("a path");
    assert_eq!(v["best_length"].as_f64(), Some(best.length));
    assert_eq!(v["preset"]["a"].as_f64(), Some(1.5));
    assert_eq!(v["preset"]["rho"].as_f64(), Some(0.15));
    assert_eq!(
        v["preset_file"].as_str(),
        Some(preset.display().to_string().as_str())
    );

    // Without the changes the run differs (so the test can tell a replay that drops them).
    let plain = antlab(&["run", "--map", MAP, "--seed", "1", "--json"]);
    let p: serde_json::Value = serde_json::from_slice(&plain.stdout).expect("JSON");
    assert_ne!(p["iterations"], v["iterations"]);
}

/// Line and column (1-based) of the first `needle` in `text`.
fn line_col(text: &str, needle: &str) -> (usize, usize) {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in the log"));
    let line = text[..at].matches('\n').count() + 1;
    let col = text[..at]
        .rsplit('\n')
        .next()
        .map_or(0, |l| l.chars().count())
        + 1;
    (line, col)
}

/// `antlab run --replay` on `text` written to `dir/name`: exit 2 and one line that starts
/// with the file and the position of `at` in the text (None: the file alone) and says `says`.
fn refused(dir: &Path, name: &str, text: &str, at: Option<&str>, says: &str) {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write the log");
    let out = antlab(&["run", "--replay", &path.display().to_string(), "--json"]);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{name}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{name}: not one line: {err}"
    );
    assert!(!err.contains("panicked"), "{name}: {err}");
    assert!(out.stdout.is_empty(), "{name}: printed to stdout");
    let file = path.display().to_string();
    let head = match at {
        Some(needle) => {
            let (l, c) = line_col(text, needle);
            format!("antlab: {file}:{l}:{c}: ")
        }
        None => format!("antlab: {file}"),
    };
    assert!(
        err.starts_with(&head),
        "{name}: expected {head:?}…, got {err}"
    );
    assert!(err.contains(says), "{name}: does not say {says:?}: {err}");
}

#[test]
fn bad_logs_are_refused_with_file_line_and_column() {
    let dir = tempfile::tempdir().expect("temp dir");
    // A copy of the map, to change it afterwards.
    let map = dir.path().join("map.txt");
    std::fs::copy(MAP, &map).expect("copy the map");
    let mut a = app_on(&map.display().to_string(), 120, 40);
    type_param(&mut a, "iterations", "5");
    press_n(&mut a, KeyCode::Char('.'), 10);
    type_param(&mut a, "beta", "6");
    run_to_end(&mut a);
    let good = a.tuning_log_now().to_ron();
    let ok = dir.path().join("good.log.ron");
    std::fs::write(&ok, &good).expect("write");
    replayed(&ok, "good.log.ron");

    // A typo in a field name: ron's own error, with its position.
    refused(
        dir.path(),
        "typo.log.ron",
        &good.replacen("changes:", "chnages:", 1),
        Some("chnages:"),
        "chnages",
    );
    // Broken syntax.
    refused(
        dir.path(),
        "syntax.log.ron",
        &good.replacen("seed: 1,", "seed: 1,,", 1),
        Some(",\n    preset:"),
        "",
    );
    // An unknown parameter: named, at its field.
    let unknown = good.replacen("(param: \"beta\"", "(param: \"betta\"", 1);
    refused(
        dir.path(),
        "unknown.log.ron",
        &unknown,
        Some("param: \"betta\""),
        "unknown parameter \"betta\"",
    );
    // A value out of range, at its field.
    let range = good.replacen("new: 6.0", "new: -6.0", 1);
    refused(
        dir.path(),
        "range.log.ron",
        &range,
        Some("new: -6.0"),
        "beta = -6",
    );
    // The old value does not match the run at that point.
    let old = good.replacen("old: 7.0", "old: 7.5", 1);
    refused(
        dir.path(),
        "old.log.ron",
        &old,
        Some("old: 7.5"),
        "the log does not match this run",
    );
    // A change at a move past the end of the run (and the end after it).
    let end_at = good[good.find("end: (at:").expect("the end")..].to_string();
    let past = good
        .replacen("(at: (iteration: 1, move: 10), change: Set(what: \"beta", "(at: (iteration: 5, move: 99999999), change: Set(what: \"beta", 1)
        .replacen(&end_at, "end: (at: (iteration: 6, move: 99999999), preset: (name: \"msaaco\", file: None)),\n)\n", 1);
    refused(
        dir.path(),
        "past.log.ron",
        &past,
        Some("at: (iteration: 5, move: 99999999)"),
        "past the end of the run",
    );
    // Only the change moved past the end of the log: named at the change.
    let beyond = good.replacen(
        "(at: (iteration: 1, move: 10), change: Set(what: \"beta",
        "(at: (iteration: 5, move: 99999999), change: Set(what: \"beta",
        1,
    );
    refused(
        dir.path(),
        "beyond.log.ron",
        &beyond,
        Some("at: (iteration: 5, move: 99999999)"),
        "past the end of the log",
    );
    // A change placed before the one above it.
    let order = good.replacen(
        "(at: (iteration: 1, move: 0), change: Set(what: \"iterations",
        "(at: (iteration: 1, move: 20), change: Set(what: \"iterations",
        1,
    );
    assert_ne!(order, good);
    refused(
        dir.path(),
        "order.log.ron",
        &order,
        Some("at: (iteration: 1, move: 10)"),
        "before the change above it",
    );
    // Truncated.
    refused(
        dir.path(),
        "short.log.ron",
        &good[..good.len() / 2],
        None,
        "",
    );
    // Another version.
    refused(
        dir.path(),
        "version.log.ron",
        &good.replacen("version: 1,", "version: 7,", 1),
        Some("version: 7"),
        "version 7",
    );
    // The map changed since the log was recorded: the mismatch, at the recorded hash.
    std::fs::write(
        &map,
        std::fs::read_to_string(MAP).unwrap().replacen('.', "#", 3),
    )
    .expect("edit the map");
    refused(
        dir.path(),
        "map.log.ron",
        &good,
        Some("hash:"),
        "differs from the one this log was recorded on",
    );
    // The log file itself missing.
    let out = antlab(&["run", "--replay", "no-such.log.ron"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such.log.ron"));
}

#[test]
fn x_exports_frame_figure_statistics_and_result_named_by_map_preset_seed_and_iteration() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out_dir = dir.path().join("exports");
    let mut a = app_on(MAP, 160, 50);
    a.set_export_dir(out_dir.clone());
    press_n(&mut a, KeyCode::Char('n'), 10);
    a.press(KeyCode::Char('p')); // the pheromone heat, in the frame and the figure
    a.press(KeyCode::Char('X'));
    let stem = "paper20-msaaco-seed1-k10";
    let names: Vec<String> = files_in(&out_dir)
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        ["csv", "json", "log.ron", "svg", "txt"].map(|x| format!("{stem}.{x}")),
        "the five files, named by map, preset, seed and iteration"
    );
    let status = &a.ui.message.text;
    assert!(
        status.contains(&out_dir.display().to_string()) && status.contains(stem),
        "the status line says where: {status}"
    );
    let read = |x: &str| std::fs::read_to_string(out_dir.join(format!("{stem}.{x}"))).unwrap();

    // The frame and the figure are what `antlab render` prints and draws for this state.
    let svg = dir.path().join("render.svg");
    let render = antlab(&[
        "render",
        "--map",
        MAP,
        "--seed",
        "1",
        "--iterations",
        "10",
        "--overlays",
        "heat,best,ants,candidates",
        "--size",
        "160x50",
        "--svg",
        &svg.display().to_string(),
    ]);
    assert!(
        render.status.success(),
        "{}",
        String::from_utf8_lossy(&render.stderr)
    );
    assert_eq!(read("txt"), String::from_utf8_lossy(&render.stdout));
    assert_eq!(read("svg"), std::fs::read_to_string(&svg).unwrap());
    let figure = read("svg");
    let doc = roxmltree::Document::parse(&figure).expect("the SVG is XML");
    let title = doc
        .descendants()
        .find(|n| n.has_tag_name("title"))
        .and_then(|n| n.text())
        .expect("the SVG has a title");
    assert!(
        title.contains("msaaco") && title.contains("paper20") && title.contains("seed 1"),
        "{title}"
    );

    // The statistics: a header and one row per iteration, as the result JSON has them.
    let csv = read("csv");
    let json: serde_json::Value = serde_json::from_str(&read("json")).expect("JSON");
    let iterations = json["iterations"].as_array().expect("iterations");
    let rows: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(
        rows[0],
        [
            "k",
            "best",
            "mean",
            "best_so_far",
            "succeeded",
            "dead",
            "q0",
            "tau_min",
            "tau_max"
        ]
    );
    assert_eq!(rows.len(), 11);
    for (row, it) in rows[1..].iter().zip(iterations) {
        assert_eq!(row[0].parse::<u64>().ok(), it["k"].as_u64());
        let num = |s: &str| s.parse::<f64>().ok();
        assert_eq!(num(row[1]), it["best"].as_f64());
        assert_eq!(num(row[3]), it["best_so_far"].as_f64());
        assert_eq!(row[4].parse::<u64>().ok(), it["succeeded"].as_u64());
        assert_eq!(num(row[6]), it["q0"].as_f64());
    }
    assert_eq!(
        json["best_length"].as_f64(),
        a.colony().best().map(|b| b.length)
    );
    assert_eq!(a.colony().iterations_done(), 10);

    // A second export of another state does not overwrite the first.
    a.press(KeyCode::Char('X'));
    for x in ["txt", "log.ron"] {
        assert!(
            out_dir.join(format!("{stem}-2.{x}")).exists(),
            "{:?}",
            files_in(&out_dir)
        );
    }
    assert_eq!(files_in(&out_dir).len(), 10);
}

/// `antlab run --replay LOG --json`: its stdout, once it exited 0 (`what` names the case).
fn replayed(log: &Path, what: &str) -> String {
    let out = antlab(&["run", "--replay", &log.display().to_string(), "--json"]);
    assert!(
        out.status.success(),
        "{what}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The replay of the app's log as it is now, through the binary, against the app's own
/// result JSON.
fn assert_replays(a: &App, dir: &Path, name: &str) -> TuningLog {
    let log = a.tuning_log_now();
    let path = dir.join(name);
    log.save(&path).expect("save the log");
    assert_eq!(replayed(&path, name), a.result_json(), "{name}");
    log
}

#[test]
fn variants_restarts_presets_and_map_edits_replay_to_the_same_result() {
    let dir = tempfile::tempdir().expect("temp dir");
    let map = dir.path().join("map.txt");
    std::fs::copy(MAP, &map).expect("copy the map");
    let mut a = app_on(&map.display().to_string(), 120, 40);
    type_param(&mut a, "iterations", "12");
    press_n(&mut a, KeyCode::Char('m'), 4);
    a.press(KeyCode::Char('3')); // variant aco2: a restart (same seed)
    press_n(&mut a, KeyCode::Char('.'), 5);
    type_param(&mut a, "beta", "6.5"); // early in the new run
    press_n(&mut a, KeyCode::Char('n'), 2);
    press_n(&mut a, KeyCode::Char('.'), 5);
    a.press(KeyCode::Char('R')); // a new seed
    press_n(&mut a, KeyCode::Char('m'), 7);
    // A preset file reloaded: numbers live, the switches of msaaco restart.
    let mut p = antlab::preset::builtin::builtin("msaaco").expect("shipped");
    p.params.iterations = 12;
    p.params.beta = 5.0;
    a.handle(Event::File(antlab::tui::WatchEvent::Preset(Ok(p.clone()))));
    press_n(&mut a, KeyCode::Char('n'), 1);
    p.params.alpha = 1.2;
    a.handle(Event::File(antlab::tui::WatchEvent::Preset(Ok(p))));
    press_n(&mut a, KeyCode::Char('.'), 3);
    // Two obstacles in edit mode, one undone: the colony is rebuilt on the edited map.
    a.press(KeyCode::Char('e'));
    press_n(&mut a, KeyCode::Char('l'), 3);
    a.press(KeyCode::Char('x'));
    a.handle(Event::Tick);
    press_n(&mut a, KeyCode::Char('j'), 2);
    a.press(KeyCode::Char('x'));
    a.handle(Event::Tick);
    a.press(KeyCode::Char('u'));
    a.press(KeyCode::Enter);
    press_n(&mut a, KeyCode::Char('n'), 3);
    a.press(KeyCode::Char('r')); // same seed
    press_n(&mut a, KeyCode::Char('m'), 2);
    let log = assert_replays(&a, dir.path(), "mid.log.ron");
    let kinds: Vec<&str> = log
        .changes
        .iter()
        .map(|e| match &e.change {
            Change::Set { .. } => "set",
            Change::Restart { .. } => "restart",
            Change::Map(_) => "map",
            Change::Reference { .. } => "reference",
        })
        .collect();
    assert!(
        kinds.contains(&"restart") && kinds.contains(&"map"),
        "{kinds:?}"
    );
    assert!(
        kinds.iter().filter(|&&k| k == "set").count() >= 4,
        "{kinds:?}"
    );
    run_to_end(&mut a);
    assert_replays(&a, dir.path(), "end.log.ron");
    // The chart marks only this run's changes (none since the restart).
    assert!(a.change_iterations().is_empty());

    // A new map of another size: the log carries it whole.
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('n'));
    for _ in 0..10 {
        a.press(KeyCode::Backspace);
    }
    a.type_str("12x30");
    a.press(KeyCode::Enter);
    a.press(KeyCode::Enter);
    type_param(&mut a, "beta", "6"); // before the first move: not marked
    press_n(&mut a, KeyCode::Char('n'), 1);
    type_param(&mut a, "a", "2");
    assert_eq!(a.change_iterations(), vec![2]);
    run_to_end(&mut a);
    assert_eq!(a.colony().grid().cols(), 30);
    let log = assert_replays(&a, dir.path(), "new-map.log.ron");
    assert!(
        log.changes
            .iter()
            .any(|e| matches!(&e.change, Change::Map(m) if m.text.is_some())),
        "the new map is in the log"
    );
    assert_eq!(a.change_iterations(), vec![2]);

    // `T` lists every change, the newest chosen.
    a.press(KeyCode::Char('T'));
    let picker = a.ui.mode.picker().expect("the log is open");
    let rows = match &picker.kind {
        PickerKind::TuningLog(rows) => rows.clone(),
        other => panic!("{other:?}"),
    };
    assert_eq!(rows.len(), log.changes.len() + 1);
    assert_eq!(picker.selected, rows.len() - 1);
    assert!(rows[0].starts_with("start: "), "{rows:?}");
    assert!(
        rows.iter()
            .any(|r| r.contains("variant aco2") && r.contains("restarted")),
        "{rows:?}"
    );
    assert!(rows.last().unwrap().contains("a 1 → 2"), "{rows:?}");
    let frame = frame_at(&a, 120, 40);
    assert!(frame.contains("tuning log"), "{frame}");
}

/// Three changes at iterations 4, 8 (mid-iteration, after five ants) and 8 again, by
/// keys; stepped by `n`/`m` only, so the frame does not depend on the clock.
fn marked_run(w: u16, h: u16) -> App {
    let mut a = app_on(MAP, w, h);
    press_n(&mut a, KeyCode::Char('n'), 3);
    select(&mut a, "a");
    a.press(KeyCode::Right);
    press_n(&mut a, KeyCode::Char('n'), 4);
    press_n(&mut a, KeyCode::Char('m'), 5);
    select(&mut a, "rho");
    a.press(KeyCode::Left);
    type_param(&mut a, "beta", "6");
    press_n(&mut a, KeyCode::Char('n'), 6);
    assert_eq!(a.change_iterations(), vec![4, 8, 8]);
    a
}

#[test]
fn the_chart_marks_each_change_at_its_iteration() {
    let a = marked_run(160, 50);
    let frame = frame_at(&a, 160, 50);
    let title = frame.lines().next().expect("a frame");
    assert!(title.contains("━ changes (T)"), "{title}");
    insta::assert_snapshot!(frame);
}

#[test]
fn t_lists_the_tuning_log_at_80x24() {
    let mut a = marked_run(80, 24);
    a.press(KeyCode::Char('T'));
    let frame = frame_at(&a, 80, 24);
    assert!(
        frame.contains("tuning log, oldest first (P saves it beside the preset)"),
        "the title is whole: {frame}"
    );
    insta::assert_snapshot!(frame);
    // Esc closes it; the colony did not move meanwhile.
    let moves = a.colony().moves();
    a.press(KeyCode::Esc);
    assert!(a.ui.mode.picker().is_none());
    assert_eq!(a.colony().moves(), moves);
}

#[test]
fn more_iterations_after_the_run_ended_replay_to_the_same_result() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_on(MAP, 120, 40);
    type_param(&mut a, "iterations", "6");
    run_to_end(&mut a);
    type_param(&mut a, "iterations", "9");
    assert!(!a.colony().is_finished(), "the run goes on");
    press_n(&mut a, KeyCode::Char('n'), 2);
    press_n(&mut a, KeyCode::Char('m'), 4);
    let log = assert_replays(&a, dir.path(), "more.log.ron");
    assert_eq!(log.changes.len(), 2);
    // Applied where the first run ended: before iteration 7.
    assert_eq!(log.changes[1].at.iteration, 7, "{:?}", log.changes[1]);
    run_to_end(&mut a);
    assert_eq!(a.colony().iterations_done(), 9);
    assert_replays(&a, dir.path(), "more-end.log.ron");
}

#[test]
fn changes_at_ant_and_iteration_boundaries_replay_to_the_same_result() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_on(MAP, 120, 40);
    type_param(&mut a, "iterations", "8");
    type_param(&mut a, "ants", "10");
    // Every ant of iteration 1 one by one: the last one ends the iteration.
    press_n(&mut a, KeyCode::Char('m'), 10);
    assert_eq!(a.colony().iterations_done(), 1);
    type_param(&mut a, "q0_initial", "0.8");
    press_n(&mut a, KeyCode::Char('.'), 1);
    type_param(&mut a, "ants", "12"); // from the next iteration on
    press_n(&mut a, KeyCode::Char('m'), 9);
    select(&mut a, "beta");
    a.press(KeyCode::Right); // before the last ant of iteration 2
    press_n(&mut a, KeyCode::Char('m'), 1);
    a.press(KeyCode::Char('2')); // variant aco1: a restart, same seed
    press_n(&mut a, KeyCode::Char('n'), 2);
    let log = assert_replays(&a, dir.path(), "boundaries.log.ron");
    assert_eq!(log.changes.len(), 6, "{:#?}", log.changes);
    assert!(log.changes[5].change.restarts());
    run_to_end(&mut a);
    assert_replays(&a, dir.path(), "boundaries-end.log.ron");
}

/// `X` from the tuning log list closes it and exports the workbench behind it, the tuning
/// log with the rest: replaying the exported log prints the exported result, byte for byte.
#[test]
fn x_in_the_tuning_log_exports_with_the_log_and_the_log_replays_to_the_export() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_on(MAP, 120, 40);
    a.set_export_dir(dir.path().join("export"));
    tweaked_run(&mut a);
    a.press(KeyCode::Char('T'));
    assert!(a.ui.mode.picker().is_some(), "the log is open");
    a.press(KeyCode::Char('X'));
    assert!(a.ui.mode.picker().is_none(), "X closed the list");
    let exported = files_in(&dir.path().join("export"));
    let find = |suffix: &str| {
        exported
            .iter()
            .find(|p| p.display().to_string().ends_with(suffix))
            .unwrap_or_else(|| panic!("no {suffix} among {exported:?}"))
            .clone()
    };
    let (log, json) = (find(".log.ron"), find(".json"));
    assert!(
        a.ui.message.text.starts_with("exported ") && a.ui.message.text.contains(",log.ron}"),
        "{}",
        a.ui.message.text
    );
    let frame = std::fs::read_to_string(find(".txt")).expect("the frame");
    assert!(!frame.contains("tuning log, oldest first"), "{frame}");
    assert_eq!(
        replayed(&log, "the exported log"),
        std::fs::read_to_string(json).expect("read the export"),
        "the exported log replays to the exported result"
    );
}

#[test]
fn pinning_and_dropping_a_are_logged_and_replay_to_the_same_result() {
    let dir = tempfile::tempdir().expect("temp dir");
    let map = dir.path().join("map.txt");
    std::fs::copy(MAP, &map).expect("copy the map");
    let mut a = app_on(&map.display().to_string(), 120, 40);
    type_param(&mut a, "iterations", "6");
    press_n(&mut a, KeyCode::Char('m'), 3);
    a.press(KeyCode::Char('A')); // pin: both restart
    press_n(&mut a, KeyCode::Char('.'), 4);
    type_param(&mut a, "a", "3");
    press_n(&mut a, KeyCode::Char('m'), 2);
    a.press(KeyCode::Char('D')); // drop: B runs on
    press_n(&mut a, KeyCode::Char('.'), 3);
    let kinds: Vec<Option<bool>> = a
        .tuning_log()
        .entries()
        .iter()
        .map(|e| match e.change {
            Change::Reference { pinned, .. } => Some(pinned),
            _ => None,
        })
        .filter(Option::is_some)
        .collect();
    assert_eq!(kinds, [Some(true), Some(false)]);
    let rows: Vec<String> = a
        .tuning_log()
        .entries()
        .iter()
        .map(|e| e.describe())
        .collect();
    assert!(
        rows.iter().any(|r| r.contains("pinned the reference A")),
        "{rows:?}"
    );
    assert!(
        rows.iter().any(|r| r.contains("dropped the reference A")),
        "{rows:?}"
    );
    assert_replays(&a, dir.path(), "pinned.log.ron");
}

//! The workbench's landscape (`F`): the selected parameter × a second one from a list,
//! around the live values, N seeds per cell in the background — the same numbers as
//! `antlab sweep` with the grid's values as two `--param` lists; keys are handled while it
//! runs and Esc cancels it; Enter sets B to the cursor's cell (one tuning-log entry); its
//! frames at 80×24 and 160×50.

use crate::common::cli::{antlab, json};
use crate::common::scratch;
use crate::common::tui::{app_on_with, frame_at};
use antlab::colony::registry::PARAMS;
use antlab::experiment::landscape::Axis;
use antlab::experiment::landscape::output::metrics_json;
use antlab::preset::Preset;
use antlab::tui::app::AppSetup;
use antlab::tui::effect::Effect;
use antlab::tui::jobs::{Flags, JobEvent, spawn_thread};
use antlab::tui::mode::Mode;
use antlab::tui::model::landscape::{DEFAULT_SEEDS, STEPS, second_choices};
use antlab::tui::{Action, App, Command, Event};
use antlab::tuning_log::Change;
use ratatui::crossterm::event::KeyCode;
use serde_json::Value;
use std::path::PathBuf;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// A small msaaco (10 ants, 12 iterations) as a preset file.
fn small_preset() -> PathBuf {
    let mut p = antlab::preset::builtin::builtin("msaaco").unwrap();
    p.params.ants = 10;
    p.params.iterations = 12;
    p.name = "small-landscape".into();
    let path = scratch("tui_landscape").join("small-landscape.ron");
    p.save(&path).unwrap();
    path
}

/// Selects `first` in the parameter panel, presses `F` and chooses `second` in the list
/// (jobs run inline here, so the grid is done when this returns).
fn open(app: &mut App, first: &str, second: &str) {
    let at = PARAMS.iter().position(|p| p.name == first).unwrap();
    let d = at as i32 - app.ui.selected as i32;
    app.dispatch(Action::Command(Command::SelectParam(d)));
    app.press(KeyCode::Char('F'));
    let row = second_choices(first)
        .iter()
        .position(|&c| c == second)
        .unwrap();
    let Mode::Picker { picker, .. } = &app.ui.mode else {
        panic!("F opens the list of second parameters: {:?}", app.ui.mode);
    };
    let d = row as i32 - picker.selected as i32;
    app.dispatch(Action::Command(Command::PickerMove(d)));
    app.press(KeyCode::Enter);
}

/// An axis as `sweep --param` takes it: `name=v1,v2,…`.
fn param(a: &Axis) -> String {
    let values: Vec<String> = a.values.iter().map(|v| v.to_string()).collect();
    format!("{}={}", a.name(), values.join(","))
}

fn without_clock(mut v: Value) -> Value {
    v.as_object_mut().unwrap().remove("seconds_per_run");
    v
}

#[test]
fn the_landscape_gives_the_numbers_of_sweep_with_its_grid() {
    let file = small_preset();
    let seed = 3;
    let value = Preset::load(&file).unwrap();
    let mut app = app_on_with("maps/paper20.txt", value, Some(&file), seed, 120, 40);
    open(&mut app, "a", "rho");
    assert!(matches!(app.ui.mode, Mode::Landscape { .. }));
    let r = app.landscape().last().expect("a landscape").clone();
    let (x, y) = (&r.inputs.x, &r.inputs.y);
    assert_eq!((x.name(), y.name()), ("a", "rho"));
    assert_eq!((x.values.len(), y.values.len()), (STEPS, STEPS));
    assert_eq!((r.inputs.seed, r.inputs.runs), (seed, DEFAULT_SEEDS));
    let live = app.colony().config().clone();
    assert!(
        x.index_of(&live).is_some() && y.index_of(&live).is_some(),
        "the live point is on the grid"
    );
    // Through the binary: the same map, preset, seeds and the grid's values.
    let (px, py) = (param(x), param(y));
    let cli = json(&antlab(&[
        "sweep",
        "--map",
        "maps/paper20.txt",
        "--preset",
        file.to_str().unwrap(),
        "--seed",
        &seed.to_string(),
        "--runs",
        &DEFAULT_SEEDS.to_string(),
        "--param",
        &px,
        "--param",
        &py,
        "--json",
    ]));
    let cells = cli["cells"].as_array().unwrap();
    assert_eq!(cells.len(), r.landscape.cells.len());
    for (mine, theirs) in r.landscape.cells.iter().zip(cells) {
        assert_eq!(theirs["at"], serde_json::json!(mine.at));
        // runs, successes, and best/mean/std of gap, turns, convergence and moves.
        assert_eq!(
            without_clock(metrics_json(&mine.all)),
            without_clock(theirs["all"].clone()),
            "cell {:?}",
            mine.values
        );
    }
    assert_eq!(
        cli["base_cell"],
        serde_json::json!(r.landscape.cells[r.landscape.base_cell.unwrap()].at)
    );

    // Enter on another cell: B takes both its values, and the log one entry for them.
    let before = app.tuning_log_now().changes.len();
    app.press(KeyCode::Right);
    app.press(KeyCode::Up);
    let (cx, cy) = app.landscape().cursor();
    let cell = r.landscape.cell(&[cx, cy]).clone();
    app.press(KeyCode::Enter);
    let b = app.colony().config();
    assert_eq!(
        (x.param.get(b), y.param.get(b)),
        (cell.values[0], cell.values[1]),
        "{}",
        app.ui.message.text
    );
    assert_eq!(
        Some(b),
        cell.config.as_ref(),
        "B is that cell's configuration"
    );
    let log = app.tuning_log_now();
    assert_eq!(log.changes.len(), before + 1, "{:?}", log.changes);
    let Change::Set { params, what } = &log.changes.last().unwrap().change else {
        panic!("{:?}", log.changes.last());
    };
    let mut names: Vec<&str> = params.iter().map(|p| p.param.as_str()).collect();
    names.sort();
    assert_eq!(names, ["a", "rho"], "{what}");
    // The same grid still covers B: the view stays, B's mark moved to the cell.
    assert!(r.inputs.covers(r.inputs.generation, b));
    let text = frame_at(&app, 120, 40);
    assert!(text.contains("B]"), "B's mark under the cursor: {text}");
}

#[test]
fn a_cell_that_cannot_run_is_not_set_and_says_why() {
    let file = small_preset();
    let value = Preset::load(&file).unwrap();
    let mut app = app_on_with("maps/paper20.txt", value, Some(&file), 1, 120, 40);
    // w_hmax × w_hmin around 0.5 and 0.45: the corner w_hmin > w_hmax does not run.
    app.set_param("w_hmin", "0.45");
    app.set_param("w_hmax", "0.5");
    open(&mut app, "w_hmax", "w_hmin");
    let l = &app.landscape().last().unwrap().landscape;
    let forbidden = l.cells.iter().find(|c| c.forbidden.is_some()).cloned();
    let Some(cell) = forbidden else {
        panic!("no forbidden cell on {:?}", l.axes);
    };
    let (cx, cy) = app.landscape().cursor();
    let (dx, dy) = (cell.at[0] as i32 - cx as i32, cell.at[1] as i32 - cy as i32);
    app.dispatch(Action::Command(Command::LandscapeMove(dx, dy)));
    let before = app.colony().config().clone();
    app.press(KeyCode::Enter);
    assert_eq!(app.colony().config(), &before);
    assert!(app.ui.message.error, "{}", app.ui.message.text);
    assert!(
        app.ui.message.text.contains("w_hmin > w_hmax"),
        "{}",
        app.ui.message.text
    );
}

/// The bundled map and the shipped msaaco with 10 ants and 12 iterations.
fn small_bundled(w: u16, h: u16) -> App {
    let preset = antlab::preset::builtin::builtin("msaaco").unwrap();
    let mut setup = AppSetup::bundled(preset);
    setup.config.params.ants = 10;
    setup.config.params.iterations = 12;
    let mut a = App::new(setup).unwrap();
    a.dispatch(Action::Resize(w, h));
    a
}

/// The frame with the grid's wall time (the one number that varies) blanked.
fn steady(app: &App, text: &str) -> String {
    let s = app.landscape().last().unwrap().seconds;
    text.replace(&format!("landscape in {s:.1} s"), "landscape in #.# s")
}

#[test]
fn snapshot_landscape_at_80x24() {
    let mut app = small_bundled(80, 24);
    app.press(KeyCode::Char('A'));
    open(&mut app, "a", "rho");
    app.press(KeyCode::Left);
    let text = frame_at(&app, 80, 24);
    for want in ["landscape: a × rho", "ρ (rho)", "a →", "success", "gap"] {
        assert!(text.contains(want), "{want}: {text}");
    }
    insta::assert_snapshot!(steady(&app, &text));
}

#[test]
fn snapshot_landscape_beside_the_map_at_160x50() {
    let mut app = small_bundled(160, 50);
    app.press(KeyCode::Char('A'));
    open(&mut app, "dead_end", "guidance_reference");
    app.press(KeyCode::Char('m'));
    let text = frame_at(&app, 160, 50);
    // The map panel stays on the left, its first row (S in the corner) beside the grid.
    let mut lines = text.lines();
    assert!(
        lines.next().unwrap().contains("┌ landscape: dead_end × "),
        "{text}"
    );
    assert!(lines.next().unwrap().starts_with("│S "), "{text}");
    assert!(text.contains("mean turns of the best path"), "{text}");
    insta::assert_snapshot!(steady(&app, &text));
}

/// Runs the effects the event loop would for this test: jobs on their threads (reporting
/// into `tx` as [`Event::Job`]), cancels; nothing else is asked for here.
fn host(effects: Vec<Effect>, flags: &mut Flags, tx: &mpsc::Sender<Event>) {
    for e in effects {
        match e {
            Effect::Spawn(job) => {
                let flag = flags.add(job.id);
                let tx = tx.clone();
                spawn_thread(job, flag, move |ev| {
                    let _ = tx.send(Event::Job(ev));
                });
            }
            Effect::Cancel(id) => flags.cancel(id),
            _ => {}
        }
    }
}

fn key(app: &mut App, code: KeyCode, flags: &mut Flags, tx: &mpsc::Sender<Event>) {
    if let Some(a) = app.action_of(Event::Key(code.into())) {
        host(app.update(a), flags, tx);
    }
}

#[test]
fn keys_are_handled_while_the_landscape_runs_and_esc_cancels_it() {
    // A grid far longer than the test (49 cells × 300 seeds of the full msaaco) on its
    // thread, and the event loop's own pattern (src/tui/event.rs): draw, wait for an event
    // or the next frame, take what is queued, one update per event. A second thread
    // presses the cursor keys at uneven times, stamping each; the loop measures press →
    // handled.
    let mut app = App::bundled();
    app.dispatch(Action::Resize(120, 40));
    let (tx, rx) = mpsc::channel::<Event>();
    let mut flags = Flags::default();
    // The seeds' prompt (S in the landscape), here before the landscape opens.
    host(
        app.update(Action::Command(Command::LandscapeSeeds)),
        &mut flags,
        &tx,
    );
    app.dispatch(Action::Command(Command::PromptClear));
    app.type_str("300");
    key(&mut app, KeyCode::Enter, &mut flags, &tx);
    let at = PARAMS.iter().position(|p| p.name == "a").unwrap();
    assert_eq!(app.ui.selected, 0);
    host(
        app.update(Action::Command(Command::SelectParam(at as i32))),
        &mut flags,
        &tx,
    );
    key(&mut app, KeyCode::Char('F'), &mut flags, &tx);
    let row = second_choices("a")
        .iter()
        .position(|&c| c == "rho")
        .unwrap();
    host(
        app.update(Action::Command(Command::PickerMove(row as i32))),
        &mut flags,
        &tx,
    );
    key(&mut app, KeyCode::Enter, &mut flags, &tx);
    assert!(app.landscape_running(), "{}", app.ui.message.text);
    assert!(matches!(app.ui.mode, Mode::Landscape { .. }));
    assert_eq!(app.landscape().pending().unwrap().runs, 300);
    const KEYS: usize = 30;
    let stamps = std::sync::Arc::new(std::sync::Mutex::new(std::collections::VecDeque::new()));
    let presser = {
        let (tx, stamps) = (tx.clone(), stamps.clone());
        std::thread::spawn(move || {
            for i in 0..KEYS {
                std::thread::sleep(Duration::from_millis(7 + (i as u64 * 13) % 41));
                let key = if i % 2 == 0 {
                    KeyCode::Right
                } else {
                    KeyCode::Left
                };
                stamps.lock().unwrap().push_back(Instant::now());
                tx.send(Event::Key(key.into())).unwrap();
            }
        })
    };
    let tick = antlab::tui::event::TICK;
    let mut handled = Vec::new();
    let mut next_tick = Instant::now();
    let mut progress_seen = false;
    while handled.len() < KEYS {
        let text = frame_at(&app, 120, 40);
        progress_seen |= text.contains("[landscape runs ") || text.contains("computing: ");
        let wait = next_tick.saturating_duration_since(Instant::now());
        let mut batch = Vec::new();
        match rx.recv_timeout(wait) {
            Ok(ev) => batch.push(ev),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(e) => panic!("{e}"),
        }
        batch.extend(rx.try_iter());
        if Instant::now() >= next_tick {
            batch.push(Event::Tick);
            next_tick = Instant::now() + tick;
        }
        for ev in batch {
            if let Event::Job(JobEvent::Done { id, .. }) = &ev {
                flags.finished(*id);
            }
            let is_key = matches!(ev, Event::Key(_));
            let cursor = app.landscape().cursor();
            if let Some(a) = app.action_of(ev) {
                host(app.update(a), &mut flags, &tx);
            }
            if is_key {
                let pressed = stamps.lock().unwrap().pop_front().unwrap();
                handled.push(pressed.elapsed());
                assert_ne!(app.landscape().cursor(), cursor, "the key moved the cursor");
            }
        }
        assert!(app.landscape_running(), "the landscape is still running");
    }
    presser.join().unwrap();
    handled.sort();
    eprintln!(
        "while the landscape ran, {KEYS} keys: press → handled median {:?}, slowest {:?} (a frame is {tick:?})",
        handled[KEYS / 2],
        handled[KEYS - 1],
    );
    assert!(progress_seen, "the view shows the landscape's progress");
    // Each key waited at most for the frame under way, never for the grid: loose for a
    // debug build on a busy machine.
    assert!(
        handled[KEYS - 1] < Duration::from_millis(500),
        "{handled:?}"
    );
    // Esc cancels it and closes the view; the job stops after the runs under way.
    key(&mut app, KeyCode::Esc, &mut flags, &tx);
    assert!(!matches!(app.ui.mode, Mode::Landscape { .. }));
    let deadline = Instant::now() + Duration::from_secs(120);
    while !app.ui.jobs.is_empty() {
        let ev = rx
            .recv_timeout(deadline.saturating_duration_since(Instant::now()))
            .expect("the cancelled job reports");
        if let Some(a) = app.action_of(ev) {
            host(app.update(a), &mut flags, &tx);
        }
    }
    assert!(
        app.landscape().last().is_none(),
        "a cancelled grid leaves none"
    );
    assert!(app.landscape().pending().is_none());
    assert!(
        app.ui.message.text.contains("cancelled: landscape"),
        "{}",
        app.ui.message.text
    );
}

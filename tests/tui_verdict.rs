//! The workbench's verdict: B against A over many seeds, run in the background through the
//! batch runner and compared with `paired::verdict` — the same numbers as `antlab compare
//! --reference` for the same map, settings, seeds and runs; keys are handled while it runs;
//! Esc cancels it; its table.

use crate::common::cli::{antlab, json};
use crate::common::scratch;
use crate::common::tui::{app_on_with, frame_at};
use antlab::preset::Preset;
use antlab::tui::app::AppSetup;
use antlab::tui::effect::Effect;
use antlab::tui::jobs::{Flags, JobEvent};
use antlab::tui::{Action, App, Command, Event};
use ratatui::crossterm::event::KeyCode;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// A small msaaco (10 ants, 20 iterations) as a preset file, with `a` as given.
fn small_preset(name: &str, a: f64) -> PathBuf {
    let mut p = antlab::preset::builtin::builtin("msaaco").unwrap();
    p.params.ants = 10;
    p.params.iterations = 20;
    p.params.a = a;
    p.name = name.into();
    let path = scratch("tui_verdict").join(format!("{name}.ron"));
    p.save(&path).unwrap();
    path
}

/// The workbench on `map` with the preset file `preset` and `seed`.
fn app_with_preset_file(map: &str, preset: &Path, seed: u64, (w, h): (u16, u16)) -> App {
    let value = Preset::load(preset).unwrap();
    app_on_with(map, value, Some(preset), seed, w, h)
}

fn set(a: &mut App, name: &str, value: &str) {
    a.set_param(name, value);
}

/// `S`, the seed count, Enter.
fn seeds(a: &mut App, n: usize) {
    a.press(KeyCode::Char('S'));
    a.dispatch(Action::Command(Command::PromptClear));
    a.type_str(&n.to_string());
    a.press(KeyCode::Enter);
}

#[test]
fn the_verdict_gives_the_numbers_of_compare_reference() {
    let (a_file, b_file) = (small_preset("small-a1", 1.0), small_preset("small-a3", 3.0));
    let (seed, runs) = (5, 12);
    // Through the app, by keys: pin A, B = a 3, 12 seeds, V (the job runs inline here).
    let mut app = app_with_preset_file("maps/paper20.txt", &a_file, seed, (120, 40));
    app.press(KeyCode::Char('A'));
    set(&mut app, "a", "3");
    seeds(&mut app, runs);
    app.press(KeyCode::Char('V'));
    let v = app.last_verdict().expect("a verdict").clone();
    assert!(matches!(
        app.ui.mode,
        antlab::tui::mode::Mode::Verdict { .. }
    ));
    assert_eq!((v.inputs.seed, v.inputs.runs), (seed, runs));
    assert_eq!(v.a_runs.len(), runs);
    // Through the binary: the same map, presets, seeds and runs.
    let (fa, fb) = (a_file.to_str().unwrap(), b_file.to_str().unwrap());
    let presets = format!("{fa},{fb}");
    let (seed_s, runs_s) = (seed.to_string(), runs.to_string());
    let cli = json(&antlab(&[
        "compare",
        "--map",
        "maps/paper20.txt",
        "--presets",
        &presets,
        "--reference",
        fa,
        "--seed",
        &seed_s,
        "--runs",
        &runs_s,
        "--json",
    ]));
    let rows = cli["colonies"].as_array().unwrap();
    let (ra, rb) = (&rows[0], &rows[1]);
    assert_eq!(rb["preset"]["a"], 3.0);
    // The paired tests: every field (p, method, n, W⁺, W⁻, wins, losses, ties) equal.
    assert_eq!(
        rb["paired"],
        serde_json::to_value(&v.verdict.paired).unwrap()
    );
    assert!(
        ra.get("paired").is_none(),
        "the reference row is not paired"
    );
    // The summaries: mean ± std of length, turns, convergence, and success.
    for (row, s) in [(ra, &v.a), (rb, &v.b)] {
        let spread = |x: Option<antlab::experiment::stats::Spread>| {
            x.map(|x| serde_json::json!({"mean": x.mean, "std": x.std}))
        };
        let pick = |x: &Value| serde_json::json!({"mean": x["mean"], "std": x["std"]});
        assert_eq!(Some(pick(&row["length"])), spread(s.length));
        assert_eq!(Some(pick(&row["convergence"])), spread(s.convergence));
        assert_eq!(row["turns"]["mean"], serde_json::json!(s.turns_mean));
        assert_eq!(row["success_rate"], serde_json::json!(s.success_rate));
        assert_eq!(row["runs"], runs);
    }
    // A second press with nothing changed shows the same verdict again (no new job).
    app.press(KeyCode::Esc);
    app.press(KeyCode::Char('V'));
    assert_eq!(app.last_verdict(), Some(&v));
    // The sentence is paired::verdict's, of these numbers.
    assert!(
        v.verdict.sentence.starts_with("B "),
        "{}",
        v.verdict.sentence
    );
}

#[test]
fn without_a_reference_the_verdict_compares_with_the_loaded_preset() {
    let a_file = small_preset("small-a1", 1.0);
    let mut app = app_with_preset_file("maps/paper20.txt", &a_file, 1, (120, 40));
    app.press(KeyCode::Char('V'));
    assert!(app.ui.message.error, "{}", app.ui.message.text);
    assert!(
        app.ui.message.text.contains("nothing to compare")
            && app.ui.message.text.contains("A pins"),
        "{}",
        app.ui.message.text
    );
    assert!(app.last_verdict().is_none());
    set(&mut app, "a", "3");
    seeds(&mut app, 4);
    app.press(KeyCode::Char('V'));
    let v = app.last_verdict().expect("a verdict against the preset");
    assert!(!v.inputs.pinned);
    assert_eq!(v.inputs.a, Preset::load(&a_file).unwrap().config());
    assert_eq!(v.inputs.b_changes, "a 3");
    // Refused seed counts keep the old one.
    seeds(&mut app, 1);
    assert!(app.ui.message.error);
    assert_eq!(app.verdict_inputs().runs, 4);
}

/// The table with the wall time (the one number that varies) blanked.
fn steady(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        match line.find("runs in ") {
            Some(i) => {
                let rest = &line[i + "runs in ".len()..];
                let end = rest.find(" s.").unwrap_or(0);
                out.push_str(&line[..i]);
                out.push_str("runs in #.#");
                out.push_str(&rest[end..]);
            }
            None => out.push_str(line),
        }
        out.push('\n');
    }
    out
}

/// The bundled map and the shipped msaaco with 10 ants and 20 iterations (quick in a
/// debug build; no file paths in the frame).
fn small_bundled(w: u16, h: u16) -> App {
    let preset = antlab::preset::builtin::builtin("msaaco").unwrap();
    let mut setup = AppSetup::bundled(preset);
    setup.config.params.ants = 10;
    setup.config.params.iterations = 20;
    let mut a = App::new(setup).unwrap();
    a.dispatch(Action::Resize(w, h));
    a
}

#[test]
fn snapshot_verdict_table_at_80x24() {
    let mut app = small_bundled(80, 24);
    app.press(KeyCode::Char('A'));
    set(&mut app, "a", "3");
    seeds(&mut app, 8);
    app.press(KeyCode::Char('V'));
    let text = frame_at(&app, 80, 24);
    let v = app.last_verdict().unwrap();
    assert!(
        text.contains(&format!("{:.4}", v.a.length.unwrap().mean)),
        "{text}"
    );
    insta::assert_snapshot!(steady(&text).replace(&format!("{:.1} s", v.seconds), "#.# s"));
}

#[test]
fn snapshot_verdict_table_at_160x50() {
    let mut app = small_bundled(160, 50);
    app.press(KeyCode::Char('A'));
    set(&mut app, "a", "3");
    seeds(&mut app, 8);
    app.press(KeyCode::Char('V'));
    let text = frame_at(&app, 160, 50);
    let v = app.last_verdict().unwrap();
    insta::assert_snapshot!(steady(&text).replace(&format!("{:.1} s", v.seconds), "#.# s"));
}

/// Runs the effects the event loop would for this test: jobs on their threads (reporting
/// into `tx` as [`Event::Job`]), cancels; nothing else is asked for here.
fn host(effects: Vec<Effect>, flags: &mut Flags, tx: &mpsc::Sender<Event>) {
    crate::common::tui::host_jobs(effects, flags, tx);
}

#[test]
fn keys_are_handled_while_the_verdict_runs_and_esc_cancels_it() {
    // A verdict far longer than the test (2000 seeds of the full msaaco) on its thread,
    // and the event loop's own pattern (src/tui/event.rs): draw, wait for an event or the
    // next frame, take what is queued, one update per event. A second thread presses keys
    // at uneven times, stamping each; the loop measures press → handled and press → drawn.
    let mut app = App::bundled();
    app.dispatch(Action::Resize(120, 40));
    app.press(KeyCode::Char('A'));
    set(&mut app, "a", "3");
    seeds(&mut app, 2000);
    let (tx, rx) = mpsc::channel::<Event>();
    let mut flags = Flags::default();
    host(
        app.update(Action::Command(Command::Verdict)),
        &mut flags,
        &tx,
    );
    assert!(app.verdict_running());
    let began = Instant::now();
    // B (and A) run meanwhile.
    host(
        app.update(Action::Command(Command::ToggleRun)),
        &mut flags,
        &tx,
    );
    const KEYS: usize = 30;
    let stamps = std::sync::Arc::new(std::sync::Mutex::new(std::collections::VecDeque::new()));
    let presser = {
        let (tx, stamps) = (tx.clone(), stamps.clone());
        std::thread::spawn(move || {
            for i in 0..KEYS {
                std::thread::sleep(Duration::from_millis(7 + (i as u64 * 13) % 41));
                let key = if i % 2 == 0 {
                    KeyCode::Down
                } else {
                    KeyCode::Up
                };
                stamps.lock().unwrap().push_back(Instant::now());
                tx.send(Event::Key(key.into())).unwrap();
            }
        })
    };
    let tick = antlab::tui::event::TICK;
    let (mut handled, mut drawn) = (Vec::new(), Vec::new());
    let mut undrawn: Vec<Instant> = Vec::new();
    let mut next_tick = Instant::now();
    let mut progress_seen = false;
    while handled.len() < KEYS {
        let text = frame_at(&app, 120, 40);
        progress_seen |= text.contains("[verdict runs ");
        let now = Instant::now();
        drawn.extend(undrawn.drain(..).map(|t| now - t));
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
            let key = matches!(ev, Event::Key(_));
            let selected = app.ui.selected;
            if let Some(a) = app.action_of(ev) {
                host(app.update(a), &mut flags, &tx);
            }
            if key {
                let pressed = stamps.lock().unwrap().pop_front().unwrap();
                handled.push(pressed.elapsed());
                undrawn.push(pressed);
                assert_ne!(app.ui.selected, selected, "the key moved the selection");
            }
        }
        assert!(app.verdict_running(), "the verdict is still running");
    }
    presser.join().unwrap();
    let text = frame_at(&app, 120, 40);
    progress_seen |= text.contains("[verdict runs ");
    drawn.extend(undrawn.iter().map(|t| t.elapsed()));
    handled.sort();
    drawn.sort();
    eprintln!(
        "while the verdict ran, {KEYS} keys: press → handled median {:?}, slowest {:?}; press → drawn median {:?}, slowest {:?} (a frame is {tick:?})",
        handled[KEYS / 2],
        handled[KEYS - 1],
        drawn[KEYS / 2],
        drawn[KEYS - 1]
    );
    assert!(
        progress_seen,
        "the status line shows the verdict's progress"
    );
    // Each key waited at most for the frame under way (stepping within its budget, a
    // draw), never for the verdict (seconds): loose for a debug build on a busy machine.
    assert!(
        handled[KEYS - 1] < Duration::from_millis(500),
        "{handled:?}"
    );
    assert!(app.colony().iterations_done() > 0, "B ran meanwhile");
    // Esc cancels it; the job stops after the runs under way.
    let esc = app.action_of(Event::Key(KeyCode::Esc.into())).unwrap();
    host(app.update(esc), &mut flags, &tx);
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
        app.last_verdict().is_none(),
        "a cancelled verdict leaves none"
    );
    assert!(
        app.ui.message.text.contains("cancelled: verdict"),
        "{}",
        app.ui.message.text
    );
    eprintln!(
        "cancelled; the job ended {:?} after it began",
        began.elapsed()
    );
}

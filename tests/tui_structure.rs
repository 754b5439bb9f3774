//! The workbench's structure, tested from outside: `update` does no I/O (it returns the
//! effects, and nothing happens until they run), background jobs report back and a stale
//! one is ignored, Esc cancels a job on a real thread, the map picker opens maps and a
//! `.scen` file's problems, a user's keys.ron changes the keys, the help and the hints.

use crate::common::tui::{app, frame, retype};
use antlab::grid::{Map, Pos};
use antlab::tui::action::{Action, Command};
use antlab::tui::effect::{self, Effect, Inline};
use antlab::tui::jobs::{self, JobContext, JobEvent, JobId, JobResult};
use antlab::tui::keymap::{Keymap, Scope, config as keys};
use antlab::tui::mode::{MapEntry, Mode, PickerKind};
use antlab::tui::{App, Event};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use std::path::Path;
use std::time::Duration;

#[test]
fn update_writes_nothing_it_returns_the_save_for_the_loop() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("new.txt");
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('W'));
    retype(&mut a, &path.display().to_string());
    // The prompt's Enter through `update` alone: a save effect comes back, no file yet.
    let effects = a.update(Action::Command(Command::PromptSubmit));
    assert!(!path.exists(), "update wrote the file itself");
    assert!(a.is_dirty());
    let [
        Effect::SaveMap {
            path: p, replace, ..
        },
    ] = &effects[..]
    else {
        panic!("expected one save, got {effects:?}");
    };
    assert_eq!(p, &path);
    assert!(!replace, "a new path is not the loaded file");
    // Running the effect writes the file and reports back; `update` takes the report.
    let mut report = None;
    for e in effects {
        report = effect::run(e, &mut Inline);
    }
    assert!(path.exists());
    let more = a.update(report.expect("the save reports back"));
    assert!(!a.is_dirty(), "{}", a.ui.message.text);
    // Saved under a new name: the loop is asked to watch that file now.
    assert!(
        more.iter()
            .any(|e| matches!(e, Effect::WatchMap(Some(p)) if p == &path)),
        "{more:?}"
    );
}

/// The jobs among `effects`.
/// The baseline-planning jobs among `effects` (a rebuilt map also starts the guided
/// optimum's job, tested in tests/tui_guided.rs).
fn spawned(effects: Vec<Effect>) -> Vec<jobs::Job> {
    effects
        .into_iter()
        .filter_map(|e| match e {
            Effect::Spawn(j) if j.what.contains("baselines") => Some(j),
            _ => None,
        })
        .collect()
}

/// One edit in edit mode and the frame after it (where the colony is rebuilt): the
/// effects that come back.
fn edit_and_tick(a: &mut App, dc: i32) -> Vec<Effect> {
    let mut out = a.update(Action::Command(Command::MoveCursor(0, dc)));
    out.extend(a.update(Action::Command(Command::ToggleObstacle)));
    out.extend(a.update(Action::Tick));
    out
}

#[test]
fn baselines_are_planned_by_a_job_and_a_superseded_one_is_ignored() {
    let mut a = app(120, 40);
    let astar = |a: &App| {
        a.baseline(antlab::search::Algo::AStar)
            .map(|r| r.path.clone())
    };
    let before = astar(&a);
    a.press(KeyCode::Char('e'));
    let first = spawned(edit_and_tick(&mut a, 1));
    assert_eq!(first.len(), 1, "one planning job per rebuilt map");
    assert!(a.baselines_pending());
    assert!(frame(&a).contains("planning"), "{}", frame(&a));
    // A second edit before the first job reports: the first is cancelled, a second starts.
    let effects = edit_and_tick(&mut a, 1);
    assert!(
        effects
            .iter()
            .any(|e| matches!(e, Effect::Cancel(id) if *id == first[0].id)),
        "{effects:?}"
    );
    let second = spawned(effects);
    assert_eq!(second.len(), 1);
    // The first job's result (for the map before the second edit) comes late: ignored.
    let job = first.into_iter().next().expect("a job");
    let (id, late) = (job.id, (job.work)(&JobContext::inline()));
    let _ = a.update(Action::Job(JobEvent::Done { id, result: late }));
    assert!(a.baselines_pending());
    assert_eq!(
        astar(&a),
        before,
        "the old baselines stay until the new ones come"
    );
    // The second one's is taken: planned on the map as it is now.
    let job = second.into_iter().next().expect("a job");
    let (id, result) = (job.id, (job.work)(&JobContext::inline()));
    let _ = a.update(Action::Job(JobEvent::Done { id, result }));
    assert!(!a.baselines_pending());
    let now = antlab::search::plan(
        antlab::search::Algo::AStar,
        &a.map().grid,
        a.start(),
        a.target(),
        a.colony().config().params.diagonal,
    );
    assert_eq!(astar(&a), Some(now.path));
    assert!(a.ui.jobs.iter().all(|j| !j.what.contains("baselines")));
}

#[test]
fn a_job_on_a_thread_reports_progress_and_esc_cancels_it() {
    let (tx, rx) = std::sync::mpsc::channel();
    let mut flags = jobs::Flags::default();
    let id = JobId(7);
    let cancel = flags.add(id);
    let job = jobs::Job {
        id,
        what: "counting",
        work: Box::new(|ctx| {
            let mut n = 0u64;
            while !ctx.cancelled() {
                n += 1;
                ctx.progress(n, 0);
                std::thread::sleep(Duration::from_millis(1));
            }
            JobResult::Cancelled
        }),
    };
    jobs::spawn_thread(job, cancel, move |ev| {
        let _ = tx.send(ev);
    });
    // It reports while running (the frame does not wait for it) ...
    let first = rx.recv_timeout(Duration::from_secs(20)).expect("progress");
    assert!(
        matches!(first, JobEvent::Progress { id: JobId(7), .. }),
        "{first:?}"
    );
    // ... and stops when cancelled.
    flags.cancel(id);
    let deadline = std::time::Instant::now() + Duration::from_secs(20);
    loop {
        let ev = rx
            .recv_timeout(deadline.saturating_duration_since(std::time::Instant::now()))
            .expect("the job ends after the cancel");
        if let JobEvent::Done { result, .. } = ev {
            assert_eq!(result, JobResult::Cancelled);
            break;
        }
    }
}

#[test]
fn esc_in_normal_mode_cancels_the_newest_job() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    // The baselines' job and the guided optimum's: Esc cancels the newest.
    let jobs: Vec<jobs::Job> = edit_and_tick(&mut a, 1)
        .into_iter()
        .filter_map(|e| match e {
            Effect::Spawn(j) => Some(j),
            _ => None,
        })
        .rev()
        .collect();
    let _ = a.update(Action::Command(Command::ToggleEdit));
    assert_eq!(a.ui.jobs.len(), 2);
    assert!(
        frame(&a).contains("Esc cancels"),
        "the hint row says how: {}",
        frame(&a)
    );
    let effects = a.update(Action::Command(Command::Cancel));
    assert!(
        effects
            .iter()
            .any(|e| matches!(e, Effect::Cancel(id) if *id == jobs[0].id)),
        "{effects:?}"
    );
    // Its result, when it comes, is dropped with a message.
    let _ = a.update(Action::Job(JobEvent::Done {
        id: jobs[0].id,
        result: JobResult::Cancelled,
    }));
    assert_eq!(a.ui.jobs.len(), 1);
    assert!(
        a.ui.message.text.contains("cancelled"),
        "{}",
        a.ui.message.text
    );
}

/// Moves the open picker to the row whose label contains `needle` and presses Enter.
fn choose(a: &mut App, needle: &str) {
    let labels = a.ui.mode.picker().expect("a picker is open").labels();
    let i = labels
        .iter()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("{needle} not in {labels:?}"));
    a.press(KeyCode::Home);
    for _ in 0..i {
        a.press(KeyCode::Down);
    }
    a.press(KeyCode::Enter);
}

#[test]
fn the_map_picker_opens_a_map_asking_first_when_edits_would_be_lost() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('M'));
    let Some(PickerKind::Maps(entries)) = a.ui.mode.picker().map(|p| p.kind.clone()) else {
        panic!("the map picker is open");
    };
    assert_eq!(entries[0], MapEntry::Typed);
    assert!(
        entries.contains(&MapEntry::File("maps/maze.txt".into())),
        "{entries:?}"
    );
    choose(&mut a, "maze.txt");
    assert_eq!(a.map_path(), Some(Path::new("maps/maze.txt")));
    let maze = Map::load(Path::new("maps/maze.txt")).expect("the maze");
    assert_eq!(a.map().grid, maze.grid);
    assert_eq!(a.colony().grid(), &maze.grid, "the colony runs on it");
    assert!(!a.is_dirty());
    // With unsaved edits it asks; n keeps the edited map.
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Enter);
    assert!(a.is_dirty());
    a.press(KeyCode::Char('M'));
    choose(&mut a, "paper30.txt");
    assert!(
        matches!(a.ui.mode, Mode::Question { .. }),
        "{:?}",
        a.ui.mode
    );
    a.press(KeyCode::Char('n'));
    assert_eq!(a.map_path(), Some(Path::new("maps/maze.txt")));
    a.press(KeyCode::Char('M'));
    choose(&mut a, "paper30.txt");
    a.press(KeyCode::Char('y'));
    assert_eq!(a.map_path(), Some(Path::new("maps/paper30.txt")));
    assert_eq!(a.map().grid.rows(), 30);
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn a_typed_movingai_path_offers_the_problems_of_its_scen() {
    let map = &crate::common::shared::movingai_file("arena.map");
    let scen = std::fs::read_to_string(format!("{map}.scen"))
        .unwrap_or_else(|e| panic!("{map}.scen: {e}"));
    let problems = antlab::grid::parse_scen(&scen, "arena.map.scen").expect("parses");
    let mut a = app(120, 40);
    a.press(KeyCode::Char('M'));
    choose(&mut a, "type a path");
    assert!(a.ui.mode.prompt().is_some());
    retype(&mut a, map);
    a.press(KeyCode::Enter);
    let Some(PickerKind::Problems {
        problems: listed, ..
    }) = a.ui.mode.picker().map(|p| p.kind.clone())
    else {
        panic!("the problems picker is open: {:?}", a.ui.mode);
    };
    assert_eq!(listed.len(), problems.len());
    for _ in 0..3 {
        a.press(KeyCode::Down);
    }
    a.press(KeyCode::Enter);
    assert_eq!(a.start(), problems[3].start);
    assert_eq!(a.target(), problems[3].goal);
    assert_eq!(a.map().grid.rows(), 49);
    // A broken path keeps the map and names the file.
    a.press(KeyCode::Char('M'));
    choose(&mut a, "type a path");
    retype(&mut a, "maps/no-such-map.txt");
    a.press(KeyCode::Enter);
    assert!(a.ui.message.error);
    assert!(
        a.ui.message.text.contains("no-such-map.txt"),
        "{}",
        a.ui.message.text
    );
    assert_eq!(a.start(), problems[3].start);
}

#[test]
fn keys_ron_changes_the_keys_the_help_and_the_hints() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        dir.path().join(keys::FILE),
        "{\"normal.run\": \"ctrl-r\", \"normal.step_iteration\": [\"space\", \"n\"], \"normal.restart\": \"m\"}",
    )
    .expect("write");
    let loaded = keys::load(dir.path(), &Keymap::defaults())
        .expect("parses")
        .expect("a file");
    let message = loaded.message().expect("the restart override collides");
    assert!(message.contains("normal.restart"), "{message}");
    let mut a = app(120, 40);
    a.set_keymap(loaded.keymap);
    a.press(KeyCode::Char(' '));
    assert_eq!(a.colony().iterations_done(), 1, "space steps now");
    a.handle(Event::Key(KeyEvent::new(
        KeyCode::Char('r'),
        KeyModifiers::CONTROL,
    )));
    assert!(a.ui.running(), "ctrl-r runs");
    a.press(KeyCode::Char('r'));
    assert_eq!(
        a.colony().iterations_done(),
        0,
        "r still restarts (its override dropped)"
    );
    let t = frame(&a);
    assert!(t.contains("ctrl-r run"), "the hints follow: {t}");
    a.press(KeyCode::Char('?'));
    let t = frame(&a);
    assert!(
        t.contains("ctrl-r") && t.contains("run / pause"),
        "the help follows: {t}"
    );
    let k = a.keymap();
    assert!(k.collisions().is_empty());
    assert_eq!(
        k.command(
            Scope::Normal,
            antlab::tui::keymap::Key::parse("space").expect("a key")
        ),
        Some(Command::Step(antlab::colony::Grain::Iteration))
    );
}

#[test]
fn the_modified_mark_goes_when_undo_brings_the_file_back() {
    // Modified is against the file: paint a stroke, undo it, and the mark is gone.
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    for _ in 0..5 {
        a.press(KeyCode::Char('l'));
        a.press(KeyCode::Char('x'));
    }
    assert!(frame(&a).contains(" * 20×20"), "{}", frame(&a));
    for _ in 0..5 {
        a.press(KeyCode::Char('u'));
    }
    assert!(!a.is_dirty());
    assert!(!frame(&a).contains(" * 20×20"));
    assert_eq!(a.start(), Pos::new(0, 0));
}

#[test]
fn a_typo_in_keys_ron_stops_the_workbench_with_file_line_and_column() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(dir.path().join("antlab")).expect("mkdir");
    let file = dir.path().join("antlab/keys.ron");
    std::fs::write(
        &file,
        "{\n  \"normal.run\": \"ctrl-r\",\n  \"normal.rn\": \"x\",\n}\n",
    )
    .expect("write");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_antlab"))
        .args(["tui"])
        .env("XDG_CONFIG_HOME", dir.path())
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(&format!("{}:3:3", file.display())), "{err}");
    assert!(
        err.contains("normal.rn") && err.contains("normal.run"),
        "{err}"
    );
}

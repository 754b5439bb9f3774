//! Live map edits: with the option on (`F`), an edit of the map while the colony runs keeps
//! the pheromone and the iteration — edges still moves keep their τ, edges into new walls
//! drop, edges new to the map start at their initial τ, only the ant standing on a changed
//! cell starts again — and the tuning log holds the edit so that `antlab run --replay`
//! gives the workbench's result bit for bit. On a large map the colony is rebuilt after an
//! edit off the UI thread, and so is the guided optimum searched: the frame never waits.

use crate::common::cli::replay_json;
use crate::common::tui::{app_on, frame, host_jobs, press_n, run_to_end};
use antlab::colony::{AntStatus, Colony, Grain};
use antlab::grid::{Endpoints, ProblemSpec};
use antlab::grid::{Neighbourhood, Pos};
use antlab::tui::app::{App, AppSetup};
use antlab::tui::jobs::{Flags, JobEvent, REBUILD_JOB};
use antlab::tui::model::guided::GUIDED_JOB;
use antlab::tui::{Action, Event};
use antlab::tuning_log::Change;
use ratatui::crossterm::event::KeyCode;
use std::sync::mpsc;
use std::time::{Duration, Instant};

const MAP: &str = "maps/paper20.txt";

/// A colony like the workbench's B, built headless.
fn headless(a: &App) -> Colony {
    let c = a.colony();
    let (grid, config) = (&a.map().grid, c.config().clone());
    Colony::new(grid, a.start(), a.target(), config, c.seed()).expect("valid")
}

#[test]
fn a_live_edit_keeps_the_edges_still_moves_drops_those_into_new_walls_and_restarts_the_ant_on_them()
{
    let a = app_on(MAP, 120, 40);
    let mut c = headless(&a);
    for _ in 0..6 {
        c.step(Grain::Iteration);
    }
    for _ in 0..6 {
        c.step(Grain::Move);
    }
    let i = c.current_ant().expect("an ant under way");
    assert_eq!(c.ants()[i].status(), AntStatus::Walking);
    let grid = c.grid().clone();
    let stands = grid.pos(c.ants()[i].position());
    assert!(stands != c.start() && stands != c.target(), "{stands}");
    // A wall where the ant stands, and a wall taken away (one with a free neighbour).
    let freed = (0..grid.len())
        .map(|j| grid.pos(j))
        .find(|&p| !grid.is_free(p) && grid.moves(p, c.config().params.diagonal).count() > 0)
        .expect("a wall beside a free cell");
    let mut edited = grid.clone();
    edited.set_blocked(stands, true);
    edited.set_blocked(freed, false);
    let (before, stats, moves) = (c.pheromone().edges(), c.stats().to_vec(), c.moves());
    let (done, best) = (c.iterations_done(), c.best().map(|b| b.length));
    let restarted = c.edit_map(&edited).expect("same size, S and T free");
    assert_eq!(restarted, vec![i], "the ant on the new wall starts again");
    assert_eq!(c.ants()[i].status(), AntStatus::Waiting);
    assert_eq!(grid.pos(c.ants()[i].position()), c.start());
    assert_eq!(
        (c.iterations_done(), c.moves(), c.stats()),
        (done, moves, &stats[..])
    );
    assert_eq!(c.best().map(|b| b.length), best);
    assert!(c.in_iteration(), "the iteration goes on");
    // Edge by edge, against the two maps' moves and a fresh colony's initial τ.
    let rule = c.config().params.diagonal;
    let (old_nb, new_nb) = (
        Neighbourhood::new(&grid, rule),
        Neighbourhood::new(&edited, rule),
    );
    let fresh = Colony::new(&edited, c.start(), c.target(), c.config().clone(), 1).unwrap();
    let after = c.pheromone().edges();
    let initial = fresh.pheromone().edges();
    let (mut kept, mut new, mut dropped) = (0, 0, 0);
    for e in 0..after.len() {
        let (cell, d) = (e / 8, e % 8);
        let was = old_nb.masks()[cell] & (1 << d) != 0;
        let is = new_nb.masks()[cell] & (1 << d) != 0;
        match (was, is) {
            (true, true) => {
                kept += 1;
                assert_eq!(after[e].to_bits(), before[e].to_bits(), "edge {e} kept");
            }
            (false, true) => {
                new += 1;
                assert_eq!(after[e], initial[e], "edge {e} starts at its initial τ");
            }
            (true, false) => {
                dropped += 1;
                assert_eq!(after[e], 0.0, "edge {e} into a new wall drops");
            }
            (false, false) => assert_eq!(after[e], 0.0, "edge {e} no move"),
        }
    }
    assert!(
        kept > 1000 && new > 0 && dropped > 0,
        "{kept} {new} {dropped}"
    );
    // The run goes on to its end on the new map.
    c.step(Grain::Run);
    assert!(c.is_finished());
}

#[test]
fn live_edits_while_running_are_logged_and_replay_bit_for_bit() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut a = app_on(MAP, 120, 40);
    a.press(KeyCode::Char('d'));
    assert!(frame(&a).contains("LIVE EDITS"), "{}", frame(&a));
    press_n(&mut a, KeyCode::Char('n'), 4);
    press_n(&mut a, KeyCode::Char('.'), 5);
    // Edit mode while the run goes on: a wall across the best path so far, cell by cell.
    a.press(KeyCode::Char(' '));
    a.press(KeyCode::Char('e'));
    assert!(
        a.ui.running(),
        "live edits: edit mode does not pause the run"
    );
    let best = a
        .colony()
        .best()
        .expect("a path after 4 iterations")
        .cells
        .clone();
    let grid = a.colony().grid().clone();
    let mut walls = 0;
    for &c in &best[best.len() / 3..best.len() / 3 + 3] {
        let p = grid.pos(c);
        if p == a.start() || p == a.target() {
            continue;
        }
        let cur = a.ui.editor.cursor;
        let (dr, dc) = (p.row as i64 - cur.row as i64, p.col as i64 - cur.col as i64);
        let key = |d: i64, neg, pos| if d < 0 { neg } else { pos };
        press_n(
            &mut a,
            key(dr, KeyCode::Up, KeyCode::Down),
            dr.unsigned_abs() as usize,
        );
        press_n(
            &mut a,
            key(dc, KeyCode::Left, KeyCode::Right),
            dc.unsigned_abs() as usize,
        );
        assert_eq!(a.ui.editor.cursor, p);
        let before = a.colony().iterations_done();
        a.press(KeyCode::Char('x'));
        // A frame applies it: the run goes on from where it was.
        a.handle(Event::Tick);
        assert!(!a.colony().grid().is_free(p), "B runs on the edited map");
        assert!(
            a.colony().iterations_done() >= before,
            "the iteration is kept"
        );
        walls += 1;
        a.handle(Event::Tick);
    }
    assert!(walls > 0);
    a.press(KeyCode::Enter);
    let log = a.tuning_log_now();
    let live: Vec<_> = log
        .changes
        .iter()
        .filter_map(|e| match &e.change {
            Change::Map(m) => Some((e.at, m.live, m.cells.len())),
            _ => None,
        })
        .collect();
    assert_eq!(live.len(), walls, "{live:?}");
    assert!(
        live.iter()
            .all(|&(at, on, n)| on && n == 1 && at.iteration >= 5),
        "{live:?}"
    );
    assert!(log.to_ron().contains("live: true"));
    run_to_end(&mut a);
    let path = dir.path().join("live.log.ron");
    a.tuning_log_now().save(&path).expect("save the log");
    assert_eq!(replay_json(&path), a.result_json());
    // Off again, an edit restarts the run.
    a.press(KeyCode::Char('d'));
    assert!(!frame(&a).contains("LIVE EDITS"));
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Enter);
    assert_eq!(
        a.colony().iterations_done(),
        0,
        "restarted on the edited map"
    );
}

#[test]
fn going_back_stops_at_a_live_edit() {
    let mut a = app_on(MAP, 120, 40);
    a.press(KeyCode::Char('d'));
    press_n(&mut a, KeyCode::Char('n'), 6);
    a.press(KeyCode::Char('e'));
    let p = Pos::new(a.start().row, a.start().col + 3);
    press_n(&mut a, KeyCode::Right, 3);
    assert_eq!(a.ui.editor.cursor, p);
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Enter);
    press_n(&mut a, KeyCode::Char('n'), 3);
    assert_eq!(a.colony().iterations_done(), 9);
    // Back to the end of iteration 6, where the edit was made: there, on the edited map.
    a.press(KeyCode::Char('G'));
    press_n(&mut a, KeyCode::Backspace, 5);
    a.type_str("6");
    a.press(KeyCode::Enter);
    assert_eq!(a.colony().iterations_done(), 6, "{}", a.ui.message.text);
    assert_eq!(
        a.colony().grid().is_free(p),
        a.map().grid.is_free(p),
        "the replay made the edit"
    );
    // Before it: refused, the run stays.
    a.press(KeyCode::Char('<'));
    assert!(
        a.ui.message.text.contains("edited live"),
        "{}",
        a.ui.message.text
    );
    assert_eq!(a.colony().iterations_done(), 6);
}

#[test]
#[cfg_attr(
    not(shared_movingai),
    ignore = "needs MovingAI's benchmarks: looked in ../shared/benchmarks/movingai (or $ANTLAB_SHARED_DIR/benchmarks/movingai); the maps and scenarios come from https://movingai.com/benchmarks/"
)]
fn on_a_512_map_the_rebuild_after_an_edit_and_the_guided_search_run_off_the_ui_thread() {
    use antlab::colony::Grain as G;
    use antlab::tui::Command as C;
    let map = crate::common::shared::movingai_file("random512-10-0.map");
    for live in [false, true] {
        let problem = ProblemSpec {
            map: Some(map.clone().into()),
            ..ProblemSpec::default()
        }
        .load(Endpoints::Place)
        .expect("the map loads");
        let preset = antlab::preset::builtin::builtin("msaaco").expect("shipped");
        let mut app = App::new(AppSetup {
            problem,
            config: preset.config(),
            seed: 1,
            preset,
            preset_path: None,
        })
        .expect("valid");
        // Every action through the loop's way of running effects: jobs on their threads.
        let (tx, rx) = mpsc::channel::<Event>();
        let mut flags = Flags::default();
        let send = |app: &mut App, a: Action, flags: &mut Flags| {
            let t = Instant::now();
            host_jobs(app.update(a), flags, &tx);
            t.elapsed()
        };
        send(&mut app, Action::Resize(120, 40), &mut flags);
        if live {
            send(&mut app, Action::Command(C::ToggleLiveEdits), &mut flags);
        }
        send(&mut app, Action::Command(C::Step(G::Iteration)), &mut flags);
        let done = app.colony().iterations_done();
        assert_eq!(done, 1);
        send(&mut app, Action::Command(C::ToggleEdit), &mut flags);
        let cell = app.ui.editor.cursor;
        let p = Pos::new(cell.row, cell.col + 1);
        send(&mut app, Action::Command(C::MoveCursor(0, 1)), &mut flags);
        assert_eq!(app.ui.editor.cursor, p);
        let was_free = app.map().grid.is_free(p);
        send(&mut app, Action::Command(C::ToggleObstacle), &mut flags);
        // The frame after the edit starts the rebuild and the guided search, and waits for
        // neither.
        let took = send(&mut app, Action::Tick, &mut flags);
        let jobs: Vec<&str> = app.ui.jobs.iter().map(|j| j.what).collect();
        assert!(jobs.contains(&REBUILD_JOB), "{jobs:?}");
        assert!(jobs.contains(&GUIDED_JOB), "{jobs:?}");
        assert_eq!(
            app.colony().grid().is_free(p),
            was_free,
            "B is not rebuilt within the frame"
        );
        // Keys act meanwhile, and Esc does not cancel the rebuild (B must run on the map
        // shown).
        let selected = app.ui.selected;
        send(&mut app, Action::Command(C::Cancel), &mut flags);
        assert_eq!(
            app.ui.mode,
            antlab::tui::mode::Mode::Normal,
            "Esc left edit mode"
        );
        send(&mut app, Action::Command(C::Cancel), &mut flags);
        send(&mut app, Action::Command(C::SelectParam(1)), &mut flags);
        assert_ne!(app.ui.selected, selected);
        assert!(
            app.ui
                .jobs
                .iter()
                .any(|j| j.what == REBUILD_JOB && !j.cancelling)
        );
        // Frames go on while it runs (B waits); once it is in, B runs on the edited map.
        let deadline = Instant::now() + Duration::from_secs(120);
        let mut frames = 0;
        while app.ui.jobs.iter().any(|j| j.what == REBUILD_JOB) {
            match rx.recv_timeout(Duration::from_millis(33)) {
                Ok(ev) => {
                    if let Event::Job(JobEvent::Done { id, .. }) = &ev {
                        flags.finished(*id);
                    }
                    if let Some(a) = app.action_of(ev) {
                        send(&mut app, a, &mut flags);
                    }
                }
                Err(_) => {
                    send(&mut app, Action::Tick, &mut flags);
                    frames += 1;
                }
            }
            assert!(Instant::now() < deadline, "the rebuild reports");
        }
        assert_eq!(
            app.colony().grid().is_free(p),
            !was_free,
            "B on the edited map"
        );
        let want = if live { done } else { 0 };
        assert_eq!(app.colony().iterations_done(), want, "live {live}");
        eprintln!(
            "512×512, live {live}: the frame after the edit took {took:?}, {frames} frames while the rebuild ran"
        );
        for j in &app.ui.jobs {
            flags.cancel(j.id);
        }
    }
}

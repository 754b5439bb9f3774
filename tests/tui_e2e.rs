//! The workbench driven end to end with key and mouse events through `App::handle`, the
//! same code the terminal loop runs: paint a wall with the mouse and watch the colony
//! route around it, tune `a` with the keys, save, quit, and survive abuse.

use crate::common::tui::{app, frame_at, mouse, run_to_end, type_param};
use antlab::grid::{Map, Pos};
use antlab::tui::{App, Event, export};
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEventKind};

#[test]
fn a_wall_painted_across_the_best_path_is_avoided() {
    let mut a = app(120, 40);
    type_param(&mut a, "iterations", "15");
    assert_eq!(a.colony().config().params.iterations, 15);
    run_to_end(&mut a);
    let g = a.map().grid.clone();
    let before: Vec<Pos> = a
        .colony()
        .positions(&a.colony().best().expect("a path").cells);
    // A wall through the middle of the best path, across its direction: from the path
    // cell, along the row, as far as free cells go (three either side).
    let mid = before[before.len() / 2];
    let left = Pos::new(mid.row, mid.col.saturating_sub(3));
    let right = Pos::new(mid.row, (mid.col + 3).min(g.cols() - 1));
    a.press(KeyCode::Char('e'));
    let vp = a.viewport();
    let (x0, y0) = vp.screen_of(left).expect("on screen");
    let (x1, y1) = vp.screen_of(right).expect("on screen");
    // One drag event for the whole stroke: the gap is filled by a Bresenham line.
    a.handle(mouse(MouseEventKind::Down(MouseButton::Left), x0, y0));
    a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), x1 + 1, y1));
    a.handle(mouse(MouseEventKind::Up(MouseButton::Left), x1, y1));
    let wall: Vec<Pos> = (left.col..=right.col)
        .map(|c| Pos::new(mid.row, c))
        .collect();
    for &p in &wall {
        if p != a.start() && p != a.target() {
            assert!(!a.map().grid.is_free(p), "{p} painted");
        }
    }
    assert!(a.is_dirty());
    a.press(KeyCode::Char('e'));
    assert!(!a.is_stale(), "leaving edit mode rebuilt the colony");
    assert_eq!(
        a.colony().iterations_done(),
        0,
        "the edit restarted the run"
    );
    assert_eq!(a.colony().seed(), 1, "with the same seed");
    assert_eq!(&a.colony().grid().clone(), &a.map().grid);
    run_to_end(&mut a);
    let after = a.colony().positions(
        &a.colony()
            .best()
            .expect("still a path around the wall")
            .cells,
    );
    assert_ne!(before, after);
    assert!(after.iter().all(|&p| a.map().grid.is_free(p)));
    assert!(after.iter().all(|p| !wall.contains(p)));
    // The baselines were planned again on the new map.
    let astar = a.baseline(antlab::search::Algo::AStar).expect("planned");
    assert!(astar.path.iter().all(|p| !wall.contains(p)));

    // Right button erases, and u undoes strokes one by one.
    a.press(KeyCode::Char('e'));
    let (x, y) = a.viewport().screen_of(wall[1]).expect("on screen");
    a.handle(mouse(MouseEventKind::Down(MouseButton::Right), x, y));
    a.handle(mouse(MouseEventKind::Up(MouseButton::Right), x, y));
    assert!(a.map().grid.is_free(wall[1]));
    a.press(KeyCode::Char('u'));
    assert!(!a.map().grid.is_free(wall[1]));
    a.press(KeyCode::Char('u'));
    assert_eq!(a.map().grid, g, "back to the original map");
}

#[test]
fn changing_a_with_keys_applies_from_the_next_move_without_reset() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('m'));
    a.press(KeyCode::Char('.'));
    a.press(KeyCode::Char('.'));
    let before = a.colony().next_move().expect("an ant is walking");
    let moves = a.colony().moves();
    let i = antlab::colony::Config::NAMES
        .iter()
        .position(|&n| n == "a")
        .expect("a");
    for _ in 0..i {
        a.press(KeyCode::Down);
    }
    a.press(KeyCode::Right); // a: 1 → 1.5
    assert_eq!(a.colony().config().params.a, 1.5);
    a.press(KeyCode::Right); // 2.0
    a.press(KeyCode::Left); // 1.5
    assert_eq!(a.colony().config().params.a, 1.5);
    assert_eq!(a.colony().moves(), moves, "nothing was reset or stepped");
    assert!(a.colony().in_iteration());
    let after = a.colony().next_move().expect("the same ant, same place");
    assert_eq!(before.ant, after.ant);
    assert_eq!(before.from, after.from);
    // Eq. 6: a weighs the turn term, so the turning candidates' weights change.
    assert_ne!(
        before
            .candidates
            .iter()
            .map(|c| c.weight)
            .collect::<Vec<_>>(),
        after
            .candidates
            .iter()
            .map(|c| c.weight)
            .collect::<Vec<_>>()
    );
    // The panel shows it at once.
    let text = frame_at(&a, 120, 40);
    assert!(
        text.lines()
            .any(|l| l.contains("▶ a ") && l.contains("1.5")),
        "{text}"
    );
    // Typing a value works the same way; a refused one is not applied.
    type_param(&mut a, "a", "-1");
    assert_eq!(a.colony().config().params.a, 1.5);
    assert!(a.ui.message.error);
    type_param(&mut a, "a", "3");
    assert_eq!(a.colony().config().params.a, 3.0);
}

#[test]
fn variant_keys_keep_numbers_and_restart_with_same_seed() {
    let mut a = app(120, 40);
    type_param(&mut a, "beta", "6");
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('3'));
    let c = a.colony().config();
    assert_eq!(c.params.beta, 6.0);
    assert_eq!(c.strategies, antlab::colony::Variant::Aco2.strategies());
    assert_eq!(a.colony().iterations_done(), 0);
    assert!(a.ui.message.text.contains("restarted"));
}

#[test]
fn quitting_with_unsaved_edits_asks_and_save_as_writes_the_map() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("edited.txt");
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('q'));
    assert!(!a.should_quit(), "asks first");
    assert!(a.ui.mode.question().is_some());
    a.press(KeyCode::Char('n'));
    assert!(!a.should_quit());
    // The bundled map has no file: w asks for a path.
    a.press(KeyCode::Char('w'));
    assert!(a.ui.mode.prompt().is_some());
    for _ in 0..20 {
        a.press(KeyCode::Backspace);
    }
    a.type_str(&path.display().to_string());
    a.press(KeyCode::Enter);
    assert!(!a.is_dirty(), "{}", a.ui.message.text);
    let saved = Map::load(&path).expect("saved map loads");
    assert_eq!(saved.grid, a.map().grid);
    assert_eq!(saved.start, Some(a.start()));
    assert!(!saved.grid.is_free(Pos::new(0, 1)));
    a.press(KeyCode::Char('q'));
    assert!(a.should_quit());
}

#[test]
fn ctrl_c_quits_at_once() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.handle(Event::Key(KeyEvent::new(
        KeyCode::Char('c'),
        KeyModifiers::CONTROL,
    )));
    assert!(a.should_quit());
}

#[test]
fn never_panics_on_tiny_terminals_stray_mouse_or_event_bursts() {
    let mut a = app(120, 40);
    for (w, h) in [
        (1, 1),
        (0, 0),
        (2, 50),
        (300, 3),
        (80, 24),
        (79, 24),
        (500, 200),
    ] {
        a.handle(Event::Resize(w, h));
        let _ = export::render_buffer(&a, w.max(1), h.max(1));
        a.handle(mouse(MouseEventKind::Down(MouseButton::Left), w, h));
        a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), 0, 0));
        a.handle(mouse(MouseEventKind::ScrollDown, u16::MAX, u16::MAX));
    }
    a.handle(Event::Resize(120, 40));
    a.press(KeyCode::Char('e'));
    // Far outside the map, and a drag from inside to outside.
    a.handle(mouse(MouseEventKind::Down(MouseButton::Left), 119, 39));
    a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), 3, 3));
    a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), 200, 200));
    a.handle(mouse(MouseEventKind::Up(MouseButton::Left), 200, 200));
    // A burst of every key, twice, in every mode it leads to.
    let keys: Vec<KeyCode> = " .mnNrR+-12345pbiacoezEuCxstjklhHJKLgW?wq\n"
        .chars()
        .map(KeyCode::Char)
        .chain([
            KeyCode::Up,
            KeyCode::Down,
            KeyCode::Left,
            KeyCode::Right,
            KeyCode::Enter,
            KeyCode::Esc,
            KeyCode::Backspace,
            KeyCode::PageDown,
            KeyCode::PageUp,
        ])
        .collect();
    for round in 0..3 {
        for &k in &keys {
            a.press(k);
            a.handle(Event::Tick);
            if a.should_quit() {
                a.ui.quit = false;
            }
            if round == 2 {
                let _ = export::render_buffer(&a, 120, 40);
            }
        }
    }
    a.press(KeyCode::Esc);
    a.press(KeyCode::Esc);
    let _ = export::render_buffer(&a, 120, 40);
}

#[test]
fn a_map_without_s_and_t_gets_them_on_corner_free_cells() {
    let map = Map::parse(
        "#...\n....\n...#\n",
        "plain.txt",
        antlab::grid::MapFormat::Native,
    )
    .expect("parses");
    let preset = antlab::preset::builtin::builtin("msaaco").expect("shipped");
    let mut setup = antlab::tui::app::AppSetup::bundled(preset);
    setup.problem = antlab::grid::Problem::unsaved(map, "plain.txt").expect("room for S and T");
    let a = App::new(setup).expect("room for S and T");
    assert_eq!(a.start(), Pos::new(0, 1));
    assert_eq!(a.target(), Pos::new(2, 2));
    assert!(
        a.ui.message.text.contains("placed S at 0,1 and T at 2,2"),
        "{}",
        a.ui.message.text
    );
}

#[test]
fn a_changed_map_file_reloads_unless_there_are_unsaved_edits() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('n'));
    let mut m = a.map().clone();
    m.grid.set_blocked(Pos::new(0, 5), true);
    a.apply_map(Ok(m.clone()));
    assert_eq!(a.map().grid, m.grid);
    assert_eq!(a.colony().iterations_done(), 0, "restarted");
    // With unsaved edits it asks.
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('l'));
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Char('e'));
    let mut m2 = m.clone();
    m2.grid.set_blocked(Pos::new(5, 0), true);
    a.apply_map(Ok(m2.clone()));
    assert!(a.ui.mode.question().is_some());
    assert_ne!(a.map().grid, m2.grid);
    a.press(KeyCode::Char('y'));
    assert_eq!(a.map().grid, m2.grid);
    assert!(!a.is_dirty());
    // A broken file is reported and changes nothing.
    let err = Map::parse("S.x\n", "m.txt", antlab::grid::MapFormat::Native).unwrap_err();
    a.apply_map(Err(err));
    assert!(a.ui.message.error);
    assert_eq!(a.map().grid, m2.grid);
}

#[test]
fn a_saved_preset_file_applies_live_through_the_watcher() {
    use std::time::{Duration, Instant};
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("live.ron");
    std::fs::write(&path, "(name: \"live\", params: (a: 1.0))\n").expect("write");
    let preset = antlab::preset::Preset::load(&path).expect("loads");
    let mut setup = antlab::tui::app::AppSetup::bundled(preset);
    setup.preset_path = Some(path.clone());
    let mut a = App::new(setup).expect("valid");
    a.handle(Event::Resize(120, 40));
    a.press(KeyCode::Char('n'));
    let (tx, rx) = antlab::tui::event::channel();
    // The watch is in place when `watch` returns: no sleep before the change.
    let _watcher = antlab::tui::event::watch(&mut a, &tx).expect("watching");
    std::fs::write(&path, "(name: \"live\", params: (a: 2.5))\n").expect("write");
    let deadline = Instant::now() + Duration::from_secs(20);
    while a.colony().config().params.a != 2.5 && Instant::now() < deadline {
        if let Ok(ev) = rx.recv_timeout(Duration::from_millis(100)) {
            a.handle(ev);
        }
    }
    assert_eq!(a.colony().config().params.a, 2.5, "{}", a.ui.message.text);
    assert_eq!(a.colony().iterations_done(), 1, "applied live, no restart");
    // A broken save shows its error with file:line:col and keeps the last good values.
    std::fs::write(&path, "(name: \"live\", params: (rho: 7.0))\n").expect("write");
    let deadline = Instant::now() + Duration::from_secs(20);
    while !a.ui.message.error && Instant::now() < deadline {
        if let Ok(ev) = rx.recv_timeout(Duration::from_millis(100)) {
            a.handle(ev);
        }
    }
    assert!(
        a.ui.message.text.contains("live.ron:1:"),
        "{}",
        a.ui.message.text
    );
    assert_eq!(a.colony().config().params.rho, 0.2);
    assert_eq!(a.colony().config().params.a, 2.5);
}

#[test]
fn tiny_sizes_show_the_notice_and_the_frame_comes_back() {
    let mut a = app(120, 40);
    for (w, h) in [(1, 1), (0, 0), (5, 3)] {
        a.handle(Event::Resize(w, h));
        assert!(a.areas().too_small, "{w}×{h}");
        let text = export::to_text(&export::render_buffer(&a, w.max(1), h.max(1)));
        assert!(text.starts_with('T'), "{w}×{h}: the notice, got {text:?}");
    }
    let wide = frame_at(&a, 100, 10);
    assert!(wide.contains("terminal is too small"), "{wide}");
    a.handle(Event::Resize(120, 40));
    assert!(!a.areas().too_small);
    let text = frame_at(&a, 120, 40);
    assert!(text.contains("statistics"), "{text}");
    assert!(!text.contains("too small"), "{text}");
}

#[test]
fn a_burst_of_5000_mouse_events_is_handled_and_the_next_key_works() {
    let mut a = app(120, 40);
    a.press(KeyCode::Char('e'));
    let g = a.map().grid.clone();
    let vp = a.viewport();
    // A stroke along row 3 from column 2 to 8, one drag event per cell.
    let row = 3;
    let cells: Vec<Pos> = (2..=8).map(|c| Pos::new(row, c)).collect();
    let screen: Vec<(u16, u16)> = cells
        .iter()
        .map(|&p| vp.screen_of(p).expect("on screen"))
        .collect();
    assert!(
        cells.iter().filter(|&&p| g.is_free(p)).count() >= 2,
        "the stroke crosses free cells, so painting shows"
    );
    let mut sent = 0;
    while sent < 5000 {
        let (x0, y0) = screen[0];
        a.handle(mouse(MouseEventKind::Down(MouseButton::Left), x0, y0));
        for &(x, y) in &screen[1..] {
            a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), x, y));
        }
        a.handle(mouse(MouseEventKind::Up(MouseButton::Left), x0, y0));
        // Outside the map: the parameter panel's bottom, the status line, beyond the
        // terminal; a drag that leaves the map; the wheel both ways.
        a.handle(mouse(MouseEventKind::Down(MouseButton::Left), 119, 39));
        a.handle(mouse(MouseEventKind::Up(MouseButton::Left), 119, 39));
        a.handle(mouse(MouseEventKind::Down(MouseButton::Left), 500, 500));
        a.handle(mouse(MouseEventKind::Drag(MouseButton::Left), u16::MAX, 0));
        a.handle(mouse(
            MouseEventKind::Up(MouseButton::Left),
            u16::MAX,
            u16::MAX,
        ));
        a.handle(mouse(MouseEventKind::ScrollDown, 10, 10));
        a.handle(mouse(MouseEventKind::ScrollUp, u16::MAX, u16::MAX));
        sent += screen.len() + 1 + 7;
    }
    a.press(KeyCode::Enter); // leave edit mode
    a.press(KeyCode::Char('n'));
    assert_eq!(
        a.colony().iterations_done(),
        1,
        "the key after the burst ran"
    );
    // Exactly the stroke was painted (S and T are never covered); nothing else changed.
    for i in 0..g.len() {
        let p = g.pos(i);
        let painted = cells.contains(&p) && p != a.start() && p != a.target();
        let expected = if painted { false } else { g.is_free(p) };
        assert_eq!(a.map().grid.is_free(p), expected, "{p}");
    }
    let text = frame_at(&a, 120, 40);
    assert!(text.contains("statistics"), "{text}");
}

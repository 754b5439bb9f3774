//! The workbench's files, as a user saves and opens them: nothing placed in the editor is
//! lost to a format that cannot hold it, nothing on disk is replaced without a question,
//! a link stays a link, a MovingAI map keeps its own glyphs, errors name the file asked
//! for, and no file is opened on the UI thread.

use crate::common::empty_scratch;
use crate::common::tui::{app_on, frame, retype};
use antlab::grid::{Map, Pos};
use antlab::tui::action::Action;
use antlab::tui::effect::{Host, Io, TerminalEffect};
use antlab::tui::jobs::{Job, JobId};
use antlab::tui::mode::{Mode, Question};
use antlab::tui::{App, Event};
use ratatui::crossterm::event::KeyCode;
use std::path::{Path, PathBuf};

/// A small MovingAI map with trees (`T`) and water (`W`) beside walls (`@`).
const TREES: &str = "type octile\nheight 6\nwidth 8\nmap\n........\n.TT..@@.\n.T....@.\n....WW..\n.@@.....\n........\n";

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p
}

/// Edit mode, the cursor `right` cells along, a wall toggled there, back to normal mode.
fn toggle_wall(a: &mut App, right: usize) {
    a.press(KeyCode::Char('e'));
    for _ in 0..right {
        a.press(KeyCode::Char('l'));
    }
    a.press(KeyCode::Char('x'));
    a.press(KeyCode::Enter);
}

fn question(a: &App) -> Question {
    a.ui.mode
        .question()
        .cloned()
        .unwrap_or_else(|| panic!("a question is open: {:?}\n{}", a.ui.mode, frame(a)))
}

#[test]
fn saving_a_movingai_map_asks_how_to_keep_s_and_t_and_native_text_keeps_them() {
    let dir = empty_scratch("tui_files_native");
    let map = write(&dir, "trees.map", TREES);
    let mut a = app_on(&map.display().to_string(), 120, 40);
    // S moved in the editor: the .map format has no room for it.
    a.press(KeyCode::Char('e'));
    a.press(KeyCode::Char('j'));
    a.press(KeyCode::Char('s'));
    a.press(KeyCode::Enter);
    let start = a.start();
    assert_eq!(start, Pos::new(1, 0));
    a.press(KeyCode::Char('w'));
    assert!(
        matches!(question(&a), Question::EndpointsFormat { .. }),
        "{:?}",
        a.ui.mode
    );
    assert!(frame(&a).contains("cannot hold S and T"), "{}", frame(&a));
    assert_eq!(
        std::fs::read_to_string(&map).unwrap(),
        TREES,
        "nothing written yet"
    );
    a.press(KeyCode::Char('t'));
    let text = dir.join("trees.txt");
    let saved = Map::load(&text).expect("the native text was written");
    assert_eq!((saved.start, saved.target), (Some(start), Some(a.target())));
    assert_eq!(saved.grid, a.map().grid);
    assert_eq!(
        a.map_path(),
        Some(text.as_path()),
        "the map's file from now on"
    );
    assert!(!a.is_dirty());
}

#[test]
fn a_movingai_map_saved_with_its_scen_line_keeps_s_t_and_its_own_glyphs() {
    let dir = empty_scratch("tui_files_scen");
    let map = write(&dir, "trees.map", TREES);
    let mut a = app_on(&map.display().to_string(), 120, 40);
    // A wall on the top row's third cell: the trees and the water are as the file has them.
    toggle_wall(&mut a, 3);
    a.press(KeyCode::Char('w'));
    assert!(matches!(question(&a), Question::EndpointsFormat { .. }));
    a.press(KeyCode::Char('s'));
    let written = std::fs::read_to_string(&map).unwrap();
    let rows: Vec<&str> = written.lines().skip(4).collect();
    assert_eq!(
        rows,
        [
            "...@....", ".TT..@@.", ".T....@.", "....WW..", ".@@.....", "........"
        ],
        "{written}"
    );
    let scen = dir.join("trees.map.scen");
    let problems = antlab::grid::problem::read_scen(&scen).expect("a .scen beside it");
    let last = problems.last().expect("a problem");
    assert_eq!((last.start, last.goal), (a.start(), a.target()));
    assert!(
        a.ui.message.text.contains("problem 0 of"),
        "{}",
        a.ui.message.text
    );
    // Reopened through the picker, the problem brings S and T back.
    a.press(KeyCode::Char('M'));
    a.press(KeyCode::Home);
    a.press(KeyCode::Enter);
    retype(&mut a, &map.display().to_string());
    a.press(KeyCode::Enter);
    assert!(
        a.ui.mode.picker().is_some(),
        "the .scen's problems are offered"
    );
    a.press(KeyCode::Enter);
    assert_eq!((a.start(), a.target()), (last.start, last.goal));
    // Saved again unchanged: S and T are that problem, so nothing is asked.
    toggle_wall(&mut a, 5);
    a.press(KeyCode::Char('w'));
    assert_eq!(a.ui.mode, Mode::Normal, "{:?}", a.ui.mode);
}

#[test]
fn a_tuning_log_beside_the_preset_is_replaced_only_after_a_question() {
    let dir = empty_scratch("tui_files_log");
    let log = write(&dir, "mine.log.ron", "an earlier session's log");
    let preset = dir.join("mine.ron");
    let mut a = app_on("maps/paper20.txt", 120, 40);
    let save = |a: &mut App| {
        a.press(KeyCode::Char('P'));
        retype(a, &preset.display().to_string());
        a.press(KeyCode::Enter);
    };
    save(&mut a);
    assert!(
        matches!(question(&a), Question::ReplaceTuningLog { .. }),
        "{:?}",
        a.ui.mode
    );
    a.press(KeyCode::Char('n'));
    assert_eq!(
        std::fs::read_to_string(&log).unwrap(),
        "an earlier session's log"
    );
    assert!(!preset.exists(), "the preset is not saved without its log");
    save(&mut a);
    a.press(KeyCode::Char('y'));
    assert!(preset.exists());
    assert!(std::fs::read_to_string(&log).unwrap().contains("changes"));
    // This session's own log is replaced without asking again.
    a.set_param("a", "2");
    save(&mut a);
    assert_eq!(a.ui.mode, Mode::Normal, "{:?}", a.ui.mode);
    assert!(
        a.ui.message.text.contains("mine.log.ron"),
        "{}",
        a.ui.message.text
    );
}

#[cfg(unix)]
#[test]
fn saving_through_a_symbolic_link_writes_its_target_and_keeps_the_link() {
    let dir = empty_scratch("tui_files_link");
    let target = write(
        &dir,
        "real.txt",
        &std::fs::read_to_string("maps/paper20.txt").unwrap(),
    );
    let link = dir.join("link.txt");
    std::os::unix::fs::symlink("real.txt", &link).expect("a link");
    let mut a = app_on(&link.display().to_string(), 120, 40);
    toggle_wall(&mut a, 1);
    a.press(KeyCode::Char('w'));
    assert!(!a.is_dirty(), "{}", a.ui.message.text);
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink(),
        "the link is still a link"
    );
    let saved = Map::load(&target).expect("the target");
    assert_eq!(saved.grid, a.map().grid, "the target has the edit");
}

#[test]
fn a_failed_save_names_the_file_asked_for_not_a_temporary_one() {
    let dir = empty_scratch("tui_files_failed");
    let path = dir.join("no-such-folder").join("map.txt");
    let mut a = app_on("maps/paper20.txt", 120, 40);
    a.press(KeyCode::Char('W'));
    retype(&mut a, &path.display().to_string());
    a.press(KeyCode::Enter);
    let m = &a.ui.message;
    assert!(m.error, "{}", m.text);
    assert!(m.text.contains(&path.display().to_string()), "{}", m.text);
    assert!(
        !m.text.contains(".antlab-") && !m.text.contains(".tmp"),
        "{}",
        m.text
    );
}

#[test]
fn after_keeping_the_edits_over_a_changed_file_saving_asks_before_replacing_it() {
    let dir = empty_scratch("tui_files_kept");
    let original = std::fs::read_to_string("maps/paper20.txt").unwrap();
    let path = write(&dir, "map.txt", &original);
    let mut a = app_on(&path.display().to_string(), 120, 40);
    toggle_wall(&mut a, 2);
    // Someone else changes the file; the watcher reports it; the edits are kept.
    let mut theirs = Map::load(&path).unwrap();
    theirs.grid.set_blocked(Pos::new(19, 0), true);
    theirs.save(&path).unwrap();
    let on_disk = std::fs::read_to_string(&path).unwrap();
    a.apply_map(Map::load(&path));
    assert!(matches!(question(&a), Question::ReloadMap(_)));
    a.press(KeyCode::Char('n'));
    a.press(KeyCode::Char('w'));
    assert!(
        matches!(question(&a), Question::ReplaceMapFile(_)),
        "{:?}",
        a.ui.mode
    );
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        on_disk,
        "not overwritten"
    );
    a.press(KeyCode::Char('y'));
    assert_eq!(Map::load(&path).unwrap().grid, a.map().grid);
}

/// A host that keeps file work instead of running it, as a loop whose file threads have
/// not finished yet.
#[derive(Default)]
struct Deferred {
    io: Vec<Io>,
}

impl Host for Deferred {
    fn spawn(&mut self, _: Job) -> Option<Action> {
        None
    }
    fn cancel(&mut self, _: JobId) {}
    fn terminal(&mut self, _: TerminalEffect) {}
    fn watch_map(&mut self, _: Option<&Path>) {}
    fn watch_preset(&mut self, _: Option<&Path>) {}
    fn io(&mut self, work: Io) -> Option<Action> {
        self.io.push(work);
        None
    }
}

#[cfg(unix)]
#[test]
fn a_map_is_opened_off_the_ui_thread_and_a_fifo_is_refused() {
    let dir = empty_scratch("tui_files_fifo");
    let fifo = dir.join("pipe.map");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("\n!!!!! SKIPPED: mkfifo is not available here !!!!!\n");
        return;
    }
    let mut a = app_on("maps/paper20.txt", 120, 40);
    a.press(KeyCode::Char('M'));
    a.press(KeyCode::Home);
    a.press(KeyCode::Enter);
    retype(&mut a, &fifo.display().to_string());
    // Enter through the loop's path: the open is handed to the host, not done here.
    let mut host = Deferred::default();
    let enter = a
        .action_of(Event::Key(KeyCode::Enter.into()))
        .expect("Enter submits");
    a.apply(enter, &mut host);
    assert_eq!(host.io.len(), 1, "the open waits for the host's thread");
    assert_eq!(a.map_name(), "maps/paper20.txt", "nothing opened yet");
    // On a thread of its own the FIFO is refused at once (no writer is waited for).
    let work = host.io.pop().expect("the open");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(work());
    });
    let report = rx
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("the open returns")
        .expect("a report");
    a.dispatch(report);
    let m = &a.ui.message;
    assert!(m.error && m.text.contains("FIFO"), "{}", m.text);
    assert_eq!(
        a.map_name(),
        "maps/paper20.txt",
        "the workbench keeps its map"
    );
}

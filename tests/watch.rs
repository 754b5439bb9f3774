//! The file watcher with real files in a temporary directory and the real notify backend:
//! saves the way vim, an IDE and `>>` do each arrive once; a broken write gives exactly one
//! error; fixing it, and deleting and re-creating the file, recover.
//!
//! Every wait is for an event, with a deadline long enough for a loaded machine. "Nothing
//! else came" is checked by order, not by sleeping: after the events a test expects, it
//! writes a sentinel value and the very next event must be the sentinel's — a duplicate
//! or a stray report would arrive before it.

use antlab::fsio::SourceError;
use antlab::preset::Preset;
use antlab::preset::watch::{FileWatcher, WatchEvent};
use std::fs;
use std::io::Write;
use std::path::Path;
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

/// How long an expected event may take (the debounce is 150 ms; a busy CI machine is slow).
const DEADLINE: Duration = Duration::from_secs(20);

fn preset_text(a: f64) -> String {
    format!("(name: \"live\", params: (a: {a:?}, rho: 0.3))\n")
}

/// The next event, waiting at most [`DEADLINE`].
fn next_event(rx: &Receiver<WatchEvent>) -> WatchEvent {
    rx.recv_timeout(DEADLINE)
        .unwrap_or_else(|e| panic!("no event within {DEADLINE:?}: {e}"))
}

/// Writes the preset with `a = sentinel` and checks that it is the next event: nothing
/// was reported in between.
fn expect_only_sentinel(rx: &Receiver<WatchEvent>, path: &Path, sentinel: f64) {
    fs::write(path, preset_text(sentinel)).unwrap();
    assert_eq!(
        preset_a(next_event(rx)),
        sentinel,
        "an extra event came first"
    );
}

fn preset_a(ev: WatchEvent) -> f64 {
    match ev {
        WatchEvent::Preset(Ok(p)) => p.params.a,
        other => panic!("expected a good preset, got {other:?}"),
    }
}

fn setup() -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("live.ron");
    fs::write(&path, preset_text(1.0)).unwrap();
    (dir, path)
}

fn vim_save(path: &Path, text: &str) {
    // vim (with backupcopy=no): write a new file beside it, rename it over, leave a swap file.
    let dir = path.parent().unwrap();
    fs::write(dir.join(".live.ron.swp"), b"swap").unwrap();
    let tmp = dir.join("4913");
    fs::write(&tmp, text).unwrap();
    fs::rename(&tmp, path).unwrap();
    fs::write(dir.join("live.ron~"), b"backup").unwrap();
}

fn ide_save(path: &Path, text: &str) {
    // Truncate, then write in two pieces.
    let mut f = fs::OpenOptions::new()
        .write(true)
        .truncate(true)
        .open(path)
        .unwrap();
    let (a, b) = text.split_at(text.len() / 2);
    f.write_all(a.as_bytes()).unwrap();
    f.flush().unwrap();
    std::thread::sleep(Duration::from_millis(20));
    f.write_all(b.as_bytes()).unwrap();
}

#[test]
fn vim_ide_and_append_saves_arrive_once() {
    let (_dir, path) = setup();
    let (tx, rx) = channel();
    let _w = FileWatcher::new(Some(&path), None, tx).unwrap();
    // Nothing is reported for the file as it was: the first event is the first change.
    expect_only_sentinel(&rx, &path, 1.5);

    vim_save(&path, &preset_text(2.0));
    assert_eq!(preset_a(next_event(&rx)), 2.0);

    // Truncated and written in two pieces: one event, with the whole file.
    ide_save(&path, &preset_text(3.5));
    assert_eq!(preset_a(next_event(&rx)), 3.5);
    expect_only_sentinel(&rx, &path, 3.25);
    ide_save(&path, &preset_text(3.5));
    assert_eq!(preset_a(next_event(&rx)), 3.5);

    // A plain append (`>>`): RON cannot take a second value after the preset, so append a
    // comment; the contents change, and the (same) values arrive once.
    let mut f = fs::OpenOptions::new().append(true).open(&path).unwrap();
    f.write_all(b"// tuned by hand\n").unwrap();
    drop(f);
    assert_eq!(preset_a(next_event(&rx)), 3.5);
    expect_only_sentinel(&rx, &path, 9.0);
}

#[test]
fn broken_write_gives_one_error_and_a_fix_recovers() {
    let (_dir, path) = setup();
    let (tx, rx) = channel();
    let _w = FileWatcher::new(Some(&path), None, tx).unwrap();

    vim_save(&path, "(name: \"live\", params: (a: 2.0, rho: 1.5))\n");
    match next_event(&rx) {
        WatchEvent::Preset(Err(SourceError::At {
            line, col, message, ..
        })) => {
            assert_eq!((line, col), (1, 33));
            assert!(message.contains("rho"), "{message}");
        }
        other => panic!("expected an error, got {other:?}"),
    }
    // A half-written file (truncated RON).
    ide_save(&path, "(name: \"live\", params: (a: ");
    assert!(matches!(next_event(&rx), WatchEvent::Preset(Err(_))));

    // The fix is the very next event: the broken write gave exactly one error.
    vim_save(&path, &preset_text(4.0));
    assert_eq!(preset_a(next_event(&rx)), 4.0);
    expect_only_sentinel(&rx, &path, 4.5);
}

#[test]
fn delete_and_recreate_recovers() {
    let (_dir, path) = setup();
    let (tx, rx) = channel();
    let _w = FileWatcher::new(Some(&path), None, tx).unwrap();
    fs::remove_file(&path).unwrap();
    assert_eq!(next_event(&rx), WatchEvent::PresetRemoved);
    fs::write(&path, preset_text(5.0)).unwrap();
    assert_eq!(preset_a(next_event(&rx)), 5.0);
    expect_only_sentinel(&rx, &path, 5.5);
}

#[test]
fn map_changes_are_reported_and_other_files_ignored() {
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("m.txt");
    let preset = dir.path().join("p.ron");
    fs::write(&map, "S..\n...\n..T\n").unwrap();
    fs::write(&preset, Preset::default().to_ron()).unwrap();
    let (tx, rx) = channel();
    let mut w = FileWatcher::new(Some(&preset), Some(&map), tx).unwrap();
    // A file beside them that is not watched, then the map: the map's is the first event.
    fs::write(dir.path().join("other.txt"), "S.\n.T\n").unwrap();
    fs::write(&map, "S.#\n...\n..T\n").unwrap();
    match next_event(&rx) {
        WatchEvent::Map(Ok(m)) => assert!(!m.grid.is_free(antlab::grid::Pos::new(0, 2))),
        other => panic!("{other:?}"),
    }
    fs::write(&map, "S.#\n..\n..T\n").unwrap();
    match next_event(&rx) {
        WatchEvent::Map(Err(e)) => assert!(e.to_string().contains("m.txt:2:3"), "{e}"),
        other => panic!("{other:?}"),
    }
    // Switching to another map file stops reports about the old one: after a change of
    // the old file, the next event is the new file's.
    let other = dir.path().join("other.txt");
    w.set_map(Some(&other)).unwrap();
    fs::write(&map, "S..\n...\n..T\n").unwrap();
    fs::write(&other, "S#\n.T\n").unwrap();
    match next_event(&rx) {
        WatchEvent::Map(Ok(m)) => assert_eq!(m.grid.rows(), 2, "the new file's map"),
        other => panic!("{other:?}"),
    }
    // And nothing about the old file came after it in the same batch.
    fs::write(&other, "S.\n.T\n").unwrap();
    match next_event(&rx) {
        WatchEvent::Map(Ok(m)) => assert!(m.grid.is_free(antlab::grid::Pos::new(0, 1))),
        other => panic!("{other:?}"),
    }
}

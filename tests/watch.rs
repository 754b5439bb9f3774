//! The file watcher with real files in a temporary directory and the real notify backend:
//! saves the way vim, an IDE and `>>` do each arrive once, within a second; a broken write
//! gives exactly one error; fixing it, and deleting and re-creating the file, recover.

use antlab::preset::watch::{FileWatcher, WatchEvent};
use antlab::preset::{Preset, PresetError};
use std::fs;
use std::io::Write;
use std::path::Path;
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

/// Long enough after the debounce to be sure no second event is coming.
const QUIET: Duration = Duration::from_millis(700);

fn preset_text(a: f64) -> String {
    format!("(name: \"live\", params: (a: {a:?}, rho: 0.3))\n")
}

/// The one event that must arrive within a second, and then silence.
fn one_event(rx: &Receiver<WatchEvent>) -> WatchEvent {
    let t = Instant::now();
    let ev = rx
        .recv_timeout(Duration::from_secs(1))
        .expect("no event within a second");
    assert!(t.elapsed() < Duration::from_secs(1));
    if let Ok(extra) = rx.recv_timeout(QUIET) {
        panic!("a second event for one save: {extra:?} after {ev:?}");
    }
    ev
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
    assert!(
        rx.recv_timeout(QUIET).is_err(),
        "nothing before the first change"
    );

    vim_save(&path, &preset_text(2.0));
    assert_eq!(preset_a(one_event(&rx)), 2.0);

    ide_save(&path, &preset_text(3.5));
    assert_eq!(preset_a(one_event(&rx)), 3.5);

    // A plain append (`>>`): RON cannot take a second value after the preset, so append a
    // comment; the contents change, and the (same) values arrive once.
    let mut f = fs::OpenOptions::new().append(true).open(&path).unwrap();
    f.write_all(b"// tuned by hand\n").unwrap();
    drop(f);
    assert_eq!(preset_a(one_event(&rx)), 3.5);
}

#[test]
fn broken_write_gives_one_error_and_a_fix_recovers() {
    let (_dir, path) = setup();
    let (tx, rx) = channel();
    let _w = FileWatcher::new(Some(&path), None, tx).unwrap();

    vim_save(&path, "(name: \"live\", params: (a: 2.0, rho: 1.5))\n");
    match one_event(&rx) {
        WatchEvent::Preset(Err(PresetError::At {
            line, col, message, ..
        })) => {
            assert_eq!((line, col), (1, 33));
            assert!(message.contains("rho"), "{message}");
        }
        other => panic!("expected an error, got {other:?}"),
    }
    // A half-written file (truncated RON).
    ide_save(&path, "(name: \"live\", params: (a: ");
    assert!(matches!(one_event(&rx), WatchEvent::Preset(Err(_))));

    vim_save(&path, &preset_text(4.0));
    assert_eq!(preset_a(one_event(&rx)), 4.0);
}

#[test]
fn delete_and_recreate_recovers() {
    let (_dir, path) = setup();
    let (tx, rx) = channel();
    let _w = FileWatcher::new(Some(&path), None, tx).unwrap();
    fs::remove_file(&path).unwrap();
    assert_eq!(one_event(&rx), WatchEvent::PresetRemoved);
    fs::write(&path, preset_text(5.0)).unwrap();
    assert_eq!(preset_a(one_event(&rx)), 5.0);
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
    fs::write(dir.path().join("other.txt"), "S.\n.T\n").unwrap();
    assert!(
        rx.recv_timeout(QUIET).is_err(),
        "an unwatched file was reported"
    );

    fs::write(&map, "S.#\n...\n..T\n").unwrap();
    match one_event(&rx) {
        WatchEvent::Map(Ok(m)) => assert!(!m.grid.is_free(antlab::grid::Pos::new(0, 2))),
        other => panic!("{other:?}"),
    }
    fs::write(&map, "S.#\n..\n..T\n").unwrap();
    match one_event(&rx) {
        WatchEvent::Map(Err(e)) => assert!(e.to_string().contains("m.txt:2:3"), "{e}"),
        other => panic!("{other:?}"),
    }
    // Switching to another map file stops reports about the old one.
    let other = dir.path().join("other.txt");
    w.set_map(Some(&other)).unwrap();
    fs::write(&map, "S..\n...\n..T\n").unwrap();
    assert!(rx.recv_timeout(QUIET).is_err());
    fs::write(&other, "S#\n.T\n").unwrap();
    assert!(matches!(one_event(&rx), WatchEvent::Map(Ok(_))));
}

//! Watching the loaded preset and map for changes made in another program.
//!
//! Editors save by writing a temporary file and renaming it over the original, which a
//! watch on the file itself loses (the watched inode is gone). So the *parent directory*
//! is watched, events are filtered by file name (swap and backup files never match), and
//! bursts are debounced (one save is several events). Each settled change is read and
//! parsed once; identical contents are not reported twice, an empty file (an editor
//! between truncating and writing) is not reported at all, and a file that does not parse
//! is read again while it is still changing before its error is reported. When the
//! backend says events were lost (a `Rescan`: the kernel's queue overflowed), every watched
//! file is read again, so a save made meanwhile is not missed.

use super::Preset;
use crate::fsio::{Input, SourceError, decode_utf8, read_bytes, read_bytes_if_exists};
use crate::grid::Map;
use notify::{RecommendedWatcher, RecursiveMode};
use notify_debouncer_mini::{DebounceEventResult, DebouncedEventBatch, Debouncer, new_debouncer};
use std::path::{Path, PathBuf};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How long a file must be quiet before its change is reported.
pub const DEBOUNCE: Duration = Duration::from_millis(150);

/// A settled change to a watched file.
#[derive(Debug, Clone, PartialEq)]
pub enum WatchEvent {
    /// The preset file changed: its new contents, parsed and validated, or why not.
    Preset(Result<Preset, SourceError>),
    /// The preset file was deleted (the last good values stay in force).
    PresetRemoved,
    /// The map file changed.
    Map(Result<Map, SourceError>),
    /// The map file was deleted.
    MapRemoved,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Preset,
    Map,
}

impl Kind {
    /// How the file is read (the bounded reader: a FIFO or device never blocks the watcher).
    fn input(self) -> Input {
        match self {
            Kind::Preset => super::PRESET_FILE,
            Kind::Map => crate::grid::format::MAP_FILE,
        }
    }
}

#[derive(Debug)]
struct Watched {
    kind: Kind,
    /// Canonical directory joined with the file name: what notify reports.
    path: PathBuf,
    /// The path as the user gave it, for messages.
    display: String,
    /// The last contents reported (None: missing).
    last: Option<Vec<u8>>,
}

struct Shared {
    files: Vec<Watched>,
    tx: Sender<WatchEvent>,
}

/// Watches a preset and/or a map; dropping it stops watching.
pub struct FileWatcher {
    debouncer: Debouncer<RecommendedWatcher>,
    shared: Arc<Mutex<Shared>>,
    dirs: Vec<PathBuf>,
}

impl FileWatcher {
    /// Starts watching; events go to `tx`. Nothing is sent for the files as they are now.
    pub fn new(
        preset: Option<&Path>,
        map: Option<&Path>,
        tx: Sender<WatchEvent>,
    ) -> notify::Result<FileWatcher> {
        let shared = Arc::new(Mutex::new(Shared {
            files: Vec::new(),
            tx,
        }));
        let handler_state = Arc::clone(&shared);
        let debouncer = new_debouncer(DEBOUNCE, move |res: DebounceEventResult| {
            if let Ok(mut state) = handler_state.lock() {
                handle(&mut state, res);
            }
        })?;
        let mut watcher = FileWatcher {
            debouncer,
            shared,
            dirs: Vec::new(),
        };
        if let Some(p) = preset {
            watcher.add(Kind::Preset, p)?;
        }
        if let Some(m) = map {
            watcher.add(Kind::Map, m)?;
        }
        Ok(watcher)
    }

    /// Watches another map file instead of the current one (None: no map).
    pub fn set_map(&mut self, map: Option<&Path>) -> notify::Result<()> {
        if let Ok(mut s) = self.shared.lock() {
            s.files.retain(|w| w.kind != Kind::Map);
        }
        match map {
            Some(m) => self.add(Kind::Map, m),
            None => Ok(()),
        }
    }

    /// Watches another preset file instead of the current one (None: no preset file).
    pub fn set_preset(&mut self, preset: Option<&Path>) -> notify::Result<()> {
        if let Ok(mut s) = self.shared.lock() {
            s.files.retain(|w| w.kind != Kind::Preset);
        }
        match preset {
            Some(p) => self.add(Kind::Preset, p),
            None => Ok(()),
        }
    }

    fn add(&mut self, kind: Kind, file: &Path) -> notify::Result<()> {
        let name = file.file_name().ok_or_else(|| {
            notify::Error::generic(&format!("{}: not a file name", file.display()))
        })?;
        let parent = match file.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let dir = std::fs::canonicalize(parent).map_err(notify::Error::io)?;
        if !self.dirs.contains(&dir) {
            self.debouncer
                .watcher()
                .watch(&dir, RecursiveMode::NonRecursive)?;
            self.dirs.push(dir.clone());
        }
        let watched = Watched {
            kind,
            path: dir.join(name),
            display: file.display().to_string(),
            last: read_bytes(file, kind.input()).ok(),
        };
        if let Ok(mut s) = self.shared.lock() {
            s.files.push(watched);
        }
        Ok(())
    }
}

/// Checks the watched files a batch of the debouncer touches: those it names, or all of
/// them after a `Rescan`.
fn handle(state: &mut Shared, res: DebounceEventResult) {
    let Shared { files, tx } = state;
    for w in files.iter_mut() {
        if touches(&res, &w.path) {
            check(w, tx);
        }
    }
}

/// Whether the debouncer's `res` may have changed `path`.
fn touches(res: &DebounceEventResult, path: &Path) -> bool {
    match res {
        Ok(DebouncedEventBatch::Events(events)) => events.iter().any(|e| e.path == path),
        Ok(DebouncedEventBatch::Rescan) => true,
        // A batch kind a later notify adds: reading the file again costs one read.
        Ok(_) => true,
        Err(_) => false,
    }
}

/// Reads a watched file after a change and reports what is new about it.
fn check(w: &mut Watched, tx: &Sender<WatchEvent>) {
    let event = match read_bytes_if_exists(&w.path, w.kind.input()) {
        Ok(None) => {
            if w.last.is_none() {
                return;
            }
            w.last = None;
            match w.kind {
                Kind::Preset => WatchEvent::PresetRemoved,
                Kind::Map => WatchEvent::MapRemoved,
            }
        }
        Err(e) => {
            // The error names the path as the user gave it.
            let e = SourceError::file(&w.display, e.message());
            match w.kind {
                Kind::Preset => WatchEvent::Preset(Err(e)),
                Kind::Map => WatchEvent::Map(Err(e)),
            }
        }
        Ok(Some(bytes)) => {
            // An empty file is an editor between truncating and writing: wait for more.
            if bytes.is_empty() || w.last.as_ref() == Some(&bytes) {
                return;
            }
            let (bytes, event) = settle(w, bytes);
            if w.last.as_ref() == Some(&bytes) {
                return;
            }
            w.last = Some(bytes);
            event
        }
    };
    let _ = tx.send(event);
}

/// How often, and how long apart, a file that does not parse is read again before its
/// error is reported: a slow writer (an IDE writing in pieces on a busy machine) may still
/// be at it after the debounce.
const SETTLE_TRIES: u32 = 4;
const SETTLE_PAUSE: Duration = Duration::from_millis(100);

/// Parses the file; while it does not parse, waits and reads it again (up to
/// `SETTLE_TRIES` times), so a half-written file is reported only if it stays broken.
fn settle(w: &Watched, mut bytes: Vec<u8>) -> (Vec<u8>, WatchEvent) {
    let mut event = parse(w, &bytes);
    for _ in 0..SETTLE_TRIES {
        if !is_error(&event) {
            break;
        }
        std::thread::sleep(SETTLE_PAUSE);
        match read_bytes(&w.path, w.kind.input()) {
            Ok(again) if again != bytes && !again.is_empty() => {
                event = parse(w, &again);
                bytes = again;
            }
            Ok(_) => {}
            Err(_) => break,
        }
    }
    (bytes, event)
}

fn is_error(event: &WatchEvent) -> bool {
    matches!(event, WatchEvent::Preset(Err(_)) | WatchEvent::Map(Err(_)))
}

fn parse(w: &Watched, bytes: &[u8]) -> WatchEvent {
    match w.kind {
        Kind::Map => WatchEvent::Map(
            decode_utf8(bytes, &w.display, w.kind.input().what)
                .and_then(|t| Map::parse_detect(&t, &w.display)),
        ),
        Kind::Preset => WatchEvent::Preset(
            decode_utf8(bytes, &w.display, w.kind.input().what)
                .and_then(|t| Preset::parse(&t, &w.display)),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use notify_debouncer_mini::{DebouncedEvent, DebouncedEventKind};
    use std::sync::mpsc;

    fn preset_text(a: f64) -> String {
        format!("(name: \"live\", params: (a: {a:?}, rho: 0.3))\n")
    }

    fn watched(kind: Kind, path: &Path) -> Watched {
        Watched {
            kind,
            path: path.to_path_buf(),
            display: path.display().to_string(),
            last: read_bytes(path, kind.input()).ok(),
        }
    }

    /// What each event says, in short: `preset a`, `map ROWSxCOLS`.
    fn said(rx: &mpsc::Receiver<WatchEvent>) -> Vec<String> {
        rx.try_iter()
            .map(|e| match e {
                WatchEvent::Preset(Ok(p)) => format!("preset {}", p.params.a),
                WatchEvent::Map(Ok(m)) => format!("map {}x{}", m.grid.rows(), m.grid.cols()),
                other => format!("{other:?}"),
            })
            .collect()
    }

    /// The kernel's queue overflowed (no event names the files, a `Rescan` follows): both
    /// watched files are read again and their changes reported; an ordinary batch reads
    /// only the files it names, and an error reads none.
    #[test]
    fn a_rescan_reads_every_watched_file_again() {
        let dir = tempfile::tempdir().unwrap();
        let (preset, map) = (dir.path().join("live.ron"), dir.path().join("m.txt"));
        std::fs::write(&preset, preset_text(1.0)).unwrap();
        std::fs::write(&map, "S..\n..T\n").unwrap();
        let (tx, rx) = mpsc::channel();
        let mut state = Shared {
            files: vec![watched(Kind::Preset, &preset), watched(Kind::Map, &map)],
            tx,
        };
        std::fs::write(&preset, preset_text(2.0)).unwrap();
        std::fs::write(&map, "S...\n...T\n").unwrap();
        handle(&mut state, Ok(DebouncedEventBatch::Events(Vec::new())));
        assert!(
            said(&rx).is_empty(),
            "a batch naming neither file reads neither"
        );
        handle(&mut state, Ok(DebouncedEventBatch::Rescan));
        assert_eq!(said(&rx), ["preset 2", "map 2x4"]);
        handle(&mut state, Ok(DebouncedEventBatch::Rescan));
        assert!(said(&rx).is_empty(), "nothing new: nothing reported twice");

        std::fs::write(&preset, preset_text(3.0)).unwrap();
        std::fs::write(&map, "S.\n.T\n").unwrap();
        let only_map = DebouncedEvent::new(map.clone(), DebouncedEventKind::Any);
        handle(&mut state, Ok(DebouncedEventBatch::Events(vec![only_map])));
        assert_eq!(said(&rx), ["map 2x2"]);
        handle(&mut state, Err(notify::Error::generic("backend failed")));
        assert!(said(&rx).is_empty());
        handle(&mut state, Ok(DebouncedEventBatch::Rescan));
        assert_eq!(said(&rx), ["preset 3"]);
    }
}

//! What [`crate::tui::App::update`] asks the world to do: write and read files, start and
//! cancel background jobs, act on the terminal. `update` only returns these; the event
//! loop runs them (and tests run them inline), and what they report comes back to
//! `update` as an [`Action`]. So `update` stays a function of the app and the action.

use super::action::Action;
pub use super::action::Written;
use super::jobs::{Job, JobContext, JobEvent, JobId};
use super::mode::{Listing, MapEntry, PresetEntry, SaveError};
use super::overlay::Overlays;
use crate::grid::Map;
use crate::preset::{Preset, builtin};
use std::path::{Path, PathBuf};

/// Something for the loop to do.
#[derive(Debug)]
pub enum Effect {
    /// Write `map` to `path` atomically; unless `replace`, refuse when a file is there.
    SaveMap {
        path: PathBuf,
        map: Map,
        replace: bool,
        then_quit: bool,
    },
    SavePreset {
        path: PathBuf,
        preset: Preset,
        replace: bool,
    },
    LoadPreset(PathBuf),
    /// Read a map and, for a MovingAI map, the `.scen` beside it.
    LoadMap(PathBuf),
    /// The shipped presets and the `*.ron` of these folders; `current` is the loaded file.
    ListPresets {
        dirs: Vec<PathBuf>,
        current: Option<PathBuf>,
        shipped: Option<String>,
    },
    /// The map files of these folders; `current` is the loaded map.
    ListMaps {
        dirs: Vec<PathBuf>,
        current: Option<PathBuf>,
    },
    Spawn(Job),
    Cancel(JobId),
    /// Watch this map file (or none) for changes from now on.
    WatchMap(Option<PathBuf>),
    WatchPreset(Option<PathBuf>),
    Terminal(TerminalEffect),
    /// Write text files into `dir` (made if missing), each atomically; with `fresh`, names
    /// already taken get `-2`, `-3`, … (the same for all) instead of being replaced.
    WriteFiles {
        dir: PathBuf,
        files: Vec<(String, String)>,
        fresh: bool,
        purpose: Written,
    },
    /// Export the state into `dir`: the frame as `antlab render` prints it (at `size`) and
    /// the figure with the overlays on, drawn by whoever applies the action (the app has to
    /// be there to be drawn: [`crate::tui::App::apply`]), then `files` (statistics, result,
    /// log); all named `STEM.EXT`, written like [`Effect::WriteFiles`] with `fresh`.
    Export(Export),
}

/// What [`Effect::Export`] writes.
#[derive(Debug)]
pub struct Export {
    pub dir: PathBuf,
    pub stem: String,
    /// The terminal size the frame is drawn at.
    pub size: (u16, u16),
    /// The overlays the frame shows; the figure draws those it can.
    pub overlays: Overlays,
    /// The files that are no pictures, each (extension, text).
    pub files: Vec<(&'static str, String)>,
}

impl Export {
    /// The export as files to write, given the frame and the figure as drawn.
    pub fn with_pictures(self, frame: String, figure: String) -> Effect {
        let stem = &self.stem;
        let mut files = vec![
            (format!("{stem}.txt"), frame),
            (format!("{stem}.svg"), figure),
        ];
        files.extend(
            self.files
                .into_iter()
                .map(|(x, t)| (format!("{stem}.{x}"), t)),
        );
        Effect::WriteFiles {
            dir: self.dir,
            files,
            fresh: true,
            purpose: Written::Export,
        }
    }
}

/// What only the loop that owns the terminal can do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TerminalEffect {
    /// Restore the terminal, stop (SIGTSTP), and set it up again (mouse capture as
    /// `mouse` says) and redraw on resume.
    Suspend {
        mouse: bool,
    },
    Redraw,
    /// Mouse capture on or off.
    MouseCapture(bool),
}

/// Where effects run: the event loop (threads, the terminal, the watcher) or a test.
pub trait Host {
    /// Runs a job: on a thread, reporting through the loop's channel (None here), or at
    /// once (its result returned).
    fn spawn(&mut self, job: Job) -> Option<Action>;
    fn cancel(&mut self, id: JobId);
    fn terminal(&mut self, t: TerminalEffect);
    fn watch_map(&mut self, path: Option<&Path>);
    fn watch_preset(&mut self, path: Option<&Path>);
}

/// Runs one effect with `host`; returns what it reports back to `update`.
pub fn run(effect: Effect, host: &mut dyn Host) -> Option<Action> {
    match effect {
        Effect::SaveMap {
            path,
            map,
            replace,
            then_quit,
        } => {
            let result = check_target(&path, replace)
                .and_then(|()| map.save(&path).map_err(|e| SaveError::Io(e.to_string())));
            Some(Action::MapSaved {
                path,
                result,
                then_quit,
            })
        }
        Effect::SavePreset {
            path,
            preset,
            replace,
        } => {
            let result = check_target(&path, replace)
                .and_then(|()| preset.save(&path).map_err(|e| SaveError::Io(e.to_string())));
            Some(Action::PresetSaved {
                path,
                preset,
                result,
            })
        }
        Effect::LoadPreset(path) => {
            let result = Preset::load(&path);
            Some(Action::PresetLoaded { path, result })
        }
        Effect::LoadMap(path) => {
            let result = load_map(&path);
            Some(Action::MapLoaded { path, result })
        }
        Effect::ListPresets {
            dirs,
            current,
            shipped,
        } => Some(Action::Listed(list_presets(
            &dirs,
            current.as_deref(),
            shipped.as_deref(),
        ))),
        Effect::ListMaps { dirs, current } => {
            Some(Action::Listed(list_maps(&dirs, current.as_deref())))
        }
        Effect::Spawn(job) => host.spawn(job),
        Effect::Cancel(id) => {
            host.cancel(id);
            None
        }
        Effect::WatchMap(p) => {
            host.watch_map(p.as_deref());
            None
        }
        Effect::WatchPreset(p) => {
            host.watch_preset(p.as_deref());
            None
        }
        Effect::Terminal(t) => {
            host.terminal(t);
            None
        }
        Effect::WriteFiles {
            dir,
            files,
            fresh,
            purpose,
        } => Some(Action::FilesWritten {
            purpose,
            result: write_files(&dir, &files, fresh),
        }),
        // Only the app can draw itself: an export that reaches here unconverted writes
        // nothing, and says so.
        Effect::Export(x) => Some(Action::FilesWritten {
            purpose: Written::Export,
            result: Err(format!(
                "{}: the frame of {} was not drawn (exports run through App::apply)",
                x.dir.display(),
                x.stem
            )),
        }),
    }
}

/// Writes `files` into `dir` (see [`Effect::WriteFiles`]); the paths written.
fn write_files(
    dir: &Path,
    files: &[(String, String)],
    fresh: bool,
) -> Result<Vec<PathBuf>, String> {
    let shown = dir.display();
    std::fs::create_dir_all(dir).map_err(|e| format!("{shown}: {e}"))?;
    let stem_len = common_stem(files.iter().map(|(name, _)| name.as_str()));
    let named = |n: usize| -> Vec<PathBuf> {
        files
            .iter()
            .map(|(name, _)| {
                if n < 2 {
                    dir.join(name)
                } else {
                    let at = stem_len.or_else(|| name.rfind('.')).unwrap_or(name.len());
                    let (stem, ext) = name.split_at(at);
                    dir.join(format!("{stem}-{n}{ext}"))
                }
            })
            .collect()
    };
    let paths = if fresh {
        (1..)
            .map(named)
            .find(|ps| ps.iter().all(|p| !p.exists()))
            .expect("some suffix is free")
    } else {
        named(1)
    };
    for (path, (_, text)) in paths.iter().zip(files) {
        crate::fsio::write_atomic(path, text.as_bytes())
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(paths)
}

/// The length of the stem `names` share, before a `.` (the files of one export: `x.csv`,
/// `x.json`, `x.log.ron` share `x`, so a second export is `x-2.csv`, …, `x-2.log.ron`);
/// for one name its stem before the last `.`; None when they share none.
pub(crate) fn common_stem<'a>(mut names: impl Iterator<Item = &'a str>) -> Option<usize> {
    let first = names.next()?;
    let mut prefix = first.len();
    let mut many = false;
    for name in names {
        many = true;
        prefix = first
            .bytes()
            .zip(name.bytes())
            .take(prefix)
            .take_while(|(a, b)| a == b)
            .count();
    }
    while !first.is_char_boundary(prefix) {
        prefix -= 1;
    }
    let head = if many { &first[..prefix] } else { first };
    head.rfind('.')
}

/// Runs effects at once, on the calling thread: jobs run to the end before `run` returns,
/// terminal and watcher effects are dropped. What tests, scripts and `antlab render` use.
pub struct Inline;

impl Host for Inline {
    fn spawn(&mut self, job: Job) -> Option<Action> {
        let result = (job.work)(&JobContext::inline());
        Some(Action::Job(JobEvent::Done { id: job.id, result }))
    }
    fn cancel(&mut self, _: JobId) {}
    fn terminal(&mut self, _: TerminalEffect) {}
    fn watch_map(&mut self, _: Option<&Path>) {}
    fn watch_preset(&mut self, _: Option<&Path>) {}
}

/// A save may go ahead: `path` is not a directory, and no file is there unless replacing
/// was agreed to (or it is the file loaded).
fn check_target(path: &Path, replace: bool) -> Result<(), SaveError> {
    if path.is_dir() {
        return Err(SaveError::IsDirectory);
    }
    if !replace && path.exists() {
        return Err(SaveError::Exists);
    }
    Ok(())
}

/// A map file and, for a MovingAI map, the problems of the `.scen` beside it (`X.map.scen`
/// or `X.scen`); a broken `.scen` is an error, a missing one just no problems.
fn load_map(path: &Path) -> Result<(Map, Vec<crate::grid::Scenario>), String> {
    let map = Map::load(path).map_err(|e| e.to_string())?;
    let mut problems = Vec::new();
    if map.format == crate::grid::MapFormat::MovingAi {
        let beside = [
            PathBuf::from(format!("{}.scen", path.display())),
            path.with_extension("scen"),
        ];
        if let Some(scen) = beside.iter().find(|p| p.is_file()) {
            let name = scen.display().to_string();
            problems = crate::grid::problem::read_scen(scen).map_err(|e| e.to_string())?;
            // Only the problems that fit this map (a .scen may list several maps).
            problems.retain(|s| s.check_against(&map.grid, &name).is_ok());
        }
    }
    Ok((map, problems))
}

/// The `*.ext` files of `dirs`, sorted, each once (two names for one folder count once).
fn files(dirs: &[PathBuf], wanted: &dyn Fn(&Path) -> bool) -> Vec<PathBuf> {
    let mut seen: Vec<PathBuf> = Vec::new();
    let mut out = Vec::new();
    for dir in dirs {
        let Ok(canonical) = std::fs::canonicalize(dir) else {
            continue;
        };
        if seen.contains(&canonical) {
            continue;
        }
        seen.push(canonical);
        let Ok(read) = std::fs::read_dir(dir) else {
            continue;
        };
        let mut found: Vec<PathBuf> = read
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file() && wanted(p))
            .collect();
        found.sort();
        out.extend(found);
    }
    out
}

fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

fn list_presets(dirs: &[PathBuf], current: Option<&Path>, shipped: Option<&str>) -> Listing {
    let mut entries: Vec<PresetEntry> = builtin::BUILTIN
        .iter()
        .map(|(n, _)| PresetEntry::Shipped(n))
        .collect();
    let is_ron =
        |p: &Path| p.extension().is_some_and(|x| x == "ron") && !crate::tuning_log::is_log_file(p);
    entries.extend(files(dirs, &is_ron).into_iter().map(PresetEntry::File));
    let current = entries.iter().position(|e| match (e, current) {
        (PresetEntry::File(f), Some(p)) => same_file(f, p),
        (PresetEntry::Shipped(n), None) => Some(*n) == shipped,
        _ => false,
    });
    Listing::Presets { entries, current }
}

/// Map files by extension: native `.txt`, MovingAI `.map`, matrices `.csv`/`.mat`/`.dat`.
fn is_map_file(p: &Path) -> bool {
    p.extension()
        .and_then(|x| x.to_str())
        .is_some_and(|x| matches!(x, "txt" | "map" | "csv" | "mat" | "dat"))
}

fn list_maps(dirs: &[PathBuf], current: Option<&Path>) -> Listing {
    let mut entries = vec![MapEntry::Typed];
    entries.extend(files(dirs, &is_map_file).into_iter().map(MapEntry::File));
    let current = entries.iter().position(|e| match (e, current) {
        (MapEntry::File(f), Some(p)) => same_file(f, p),
        _ => false,
    });
    Listing::Maps { entries, current }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_of_an_export_share_their_stem() {
        let stem = |names: &[&str]| common_stem(names.iter().copied());
        assert_eq!(stem(&["x.csv", "x.json", "x.log.ron"]), Some(1));
        let export = ["a.b-msaaco-seed1-k3.txt", "a.b-msaaco-seed1-k3.log.ron"];
        assert_eq!(stem(&export), Some("a.b-msaaco-seed1-k3".len()));
        assert_eq!(stem(&["tuned.log.ron"]), Some("tuned.log".len()));
        assert_eq!(stem(&["noext"]), None);
        // No shared stem: each name's own.
        assert_eq!(stem(&["é1.txt", "é2.txt"]), None);
        assert_eq!(stem(&[]), None);
    }
}

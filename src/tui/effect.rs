//! What [`crate::tui::App::update`] asks the world to do: write and read files, start and
//! cancel background jobs, act on the terminal. `update` only returns these; the event
//! loop runs them (and tests run them inline), and what they report comes back to
//! `update` as an [`Action`]. So `update` stays a function of the app and the action.
//!
//! Files are read and written off the loop's thread ([`Host::io`]): a file that takes
//! long to open (a FIFO, a slow or hung file system) never holds a frame. Saves write
//! through a symbolic link to its target, and their errors name the file asked for.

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
    /// Write `map` to `path` atomically; unless `replace`, refuse when a file is there. A
    /// MovingAI map keeps the glyphs of `glyphs_from` (the file it came from) for every
    /// cell that is as that file has it (a `T` tree stays a `T`).
    SaveMap {
        path: PathBuf,
        map: Map,
        replace: bool,
        then_quit: bool,
        glyphs_from: Option<PathBuf>,
    },
    /// Write `preset` to `path`; unless `replace`, refuse when a file is there, and unless
    /// `replace_log`, when its tuning log is beside it (it is written next).
    SavePreset {
        path: PathBuf,
        preset: Preset,
        replace: bool,
        replace_log: bool,
    },
    LoadPreset(PathBuf),
    /// Add S → T on `grid` as a problem line to the `.scen` beside the MovingAI map `map`
    /// (`X.map.scen`, else `X.scen`; a new `X.map.scen` when neither is there), its optimal
    /// length by A* under MovingAI's rule.
    AddScenario {
        map: PathBuf,
        grid: crate::grid::Grid,
        start: crate::grid::Pos,
        goal: crate::grid::Pos,
    },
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
    /// Runs file work: on a thread of its own, reporting through the loop's channel (None
    /// here), or at once (its report returned).
    fn io(&mut self, work: Io) -> Option<Action> {
        work()
    }
}

/// File work for [`Host::io`], and what it reports.
pub type Io = Box<dyn FnOnce() -> Option<Action> + Send>;

/// Runs one effect with `host`; returns what it reports back to `update`.
pub fn run(effect: Effect, host: &mut dyn Host) -> Option<Action> {
    match effect {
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
        file => host.io(Box::new(move || file_work(file))),
    }
}

/// What a file effect does, and reports (None for an effect that is no file work).
fn file_work(effect: Effect) -> Option<Action> {
    Some(match effect {
        Effect::SaveMap {
            path,
            map,
            replace,
            then_quit,
            glyphs_from,
        } => {
            let result = check_target(&path, replace).and_then(|()| {
                let text = map_text(&map, glyphs_from.as_deref());
                write_through(&path, text.as_bytes())
            });
            Action::MapSaved {
                path,
                result,
                then_quit,
            }
        }
        Effect::SavePreset {
            path,
            preset,
            replace,
            replace_log,
        } => {
            let log = crate::tuning_log::path_beside(&path);
            let result = check_target(&path, replace)
                .and_then(|()| match replace_log || !log.exists() {
                    true => Ok(()),
                    false => Err(SaveError::LogExists(log)),
                })
                .and_then(|()| write_through(&path, preset.to_ron().as_bytes()));
            Action::PresetSaved {
                path,
                preset,
                result,
            }
        }
        Effect::LoadPreset(path) => {
            let result = Preset::load(&path);
            Action::PresetLoaded { path, result }
        }
        Effect::AddScenario {
            map,
            grid,
            start,
            goal,
        } => match add_scenario(&map, &grid, start, goal) {
            Ok((scen, index)) => Action::FilesWritten {
                purpose: Written::Scenario { index },
                result: Ok(vec![scen]),
            },
            Err(e) => Action::FilesWritten {
                purpose: Written::Scenario { index: 0 },
                result: Err(e),
            },
        },
        Effect::LoadMap(path) => match map_of_scen(&path) {
            // A typed .scen: the map its problems name, and its problems.
            Some(Ok((map, scen))) => {
                let result = load_map(&map).map(|(m, mut problems)| {
                    let shown = scen.display().to_string();
                    if let Ok(own) = crate::grid::problem::read_scen(&scen) {
                        problems = own
                            .into_iter()
                            .filter(|s| {
                                names_map(&s.map, &map) && s.check_against(&m.grid, &shown).is_ok()
                            })
                            .collect();
                    }
                    (m, problems)
                });
                Action::MapLoaded { path: map, result }
            }
            Some(Err(e)) => Action::MapLoaded {
                path,
                result: Err(e),
            },
            None => {
                let result = load_map(&path);
                Action::MapLoaded { path, result }
            }
        },
        Effect::ListPresets {
            dirs,
            current,
            shipped,
        } => Action::Listed(list_presets(&dirs, current.as_deref(), shipped.as_deref())),
        Effect::ListMaps { dirs, current } => Action::Listed(list_maps(&dirs, current.as_deref())),
        Effect::WriteFiles {
            dir,
            files,
            fresh,
            purpose,
        } => Action::FilesWritten {
            purpose,
            result: write_files(&dir, &files, fresh),
        },
        _ => return None,
    })
}

/// The `.scen` of a MovingAI map: `X.map.scen` or `X.scen`, whichever is there (the
/// first when both are), else `X.map.scen` (what the map picker reads first).
fn scen_beside(map: &Path) -> PathBuf {
    let beside = [
        PathBuf::from(format!("{}.scen", map.display())),
        map.with_extension("scen"),
    ];
    beside
        .iter()
        .find(|p| p.is_file())
        .unwrap_or(&beside[0])
        .clone()
}

/// Appends S → T to the `.scen` beside `map` (see [`Effect::AddScenario`]); the file and
/// the new problem's index.
fn add_scenario(
    map: &Path,
    grid: &crate::grid::Grid,
    start: crate::grid::Pos,
    goal: crate::grid::Pos,
) -> Result<(PathBuf, usize), String> {
    let scen = scen_beside(map);
    let shown = scen.display().to_string();
    let optimal = crate::search::plan(
        crate::search::Algo::AStar,
        grid,
        start,
        goal,
        crate::grid::Diagonal::NoCornerCut,
    );
    if !optimal.found {
        return Err(format!(
            "{shown}: T is unreachable from S under MovingAI's rule, so no problem line"
        ));
    }
    let old = crate::fsio::read_text_if_exists(&scen, crate::grid::format::SCEN_FILE)
        .map_err(|e| e.to_string())?;
    let index = match &old {
        Some(_) => crate::grid::problem::read_scen(&scen)
            .map_err(|e| e.to_string())?
            .len(),
        None => 0,
    };
    let problem = crate::grid::Scenario {
        bucket: (optimal.length / 4.0) as u32,
        map: map
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned()),
        width: grid.cols(),
        height: grid.rows(),
        start,
        goal,
        optimal: optimal.length,
        optimal_text: format!("{:.8}", optimal.length),
        line: 0,
    };
    let written = crate::grid::format::write_scen(&[problem]);
    let line = written.trim_start_matches("version 1\n");
    let text = match old {
        Some(mut t) => {
            if !t.is_empty() && !t.ends_with('\n') {
                t.push('\n');
            }
            t + line
        }
        None => written.clone(),
    };
    write_through(&scen, text.as_bytes()).map_err(|e| format!("{shown}: {e}"))?;
    Ok((scen, index))
}

/// Writes `bytes` to `path` atomically, through a symbolic link to the file it names (the
/// link stays a link); an error names `path` and says what failed in a few words, never
/// the temporary file's name.
fn write_through(path: &Path, bytes: &[u8]) -> Result<(), SaveError> {
    crate::fsio::write_atomic(&link_target(path), bytes)
        .map_err(|e| SaveError::Io(crate::fsio::describe(&e)))
}

/// The file a chain of symbolic links at `path` ends in (`path` itself when it is none);
/// a relative link is read from the link's folder.
pub fn link_target(path: &Path) -> PathBuf {
    let mut at = path.to_path_buf();
    // A loop of links ends somewhere: the write then fails on it and says so.
    for _ in 0..40 {
        let is_link = std::fs::symlink_metadata(&at).is_ok_and(|m| m.file_type().is_symlink());
        let Some(to) = is_link.then(|| std::fs::read_link(&at).ok()).flatten() else {
            break;
        };
        at = match at.parent() {
            Some(dir) if to.is_relative() => dir.join(to),
            _ => to,
        };
    }
    at
}

/// `map` as the text its file holds: a MovingAI map keeps each cell's glyph of the file
/// `glyphs_from` where the cell is as that file has it (`T` trees, `W` water stay);
/// changed cells and every other format are written as the format's writer writes them.
fn map_text(map: &Map, glyphs_from: Option<&Path>) -> String {
    let text = map.to_text();
    if map.format != crate::grid::MapFormat::MovingAi {
        return text;
    }
    let Some(old) = glyphs_from.and_then(|p| Map::load_with_bytes(p).ok()) else {
        return text;
    };
    let (old_map, bytes) = old;
    let (g, o) = (&map.grid, &old_map.grid);
    if old_map.format != map.format || o.rows() != g.rows() || o.cols() != g.cols() {
        return text;
    }
    let old_text = String::from_utf8_lossy(&bytes);
    let old_rows = movingai_rows(&old_text, g.rows());
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let first = lines.len().saturating_sub(g.rows());
    for (r, (line, old_row)) in lines[first..].iter_mut().zip(&old_rows).enumerate() {
        let old_chars: Vec<char> = old_row.chars().collect();
        if old_chars.len() != g.cols() {
            continue;
        }
        *line = line
            .chars()
            .enumerate()
            .map(|(c, now)| {
                let p = crate::grid::Pos::new(r, c);
                if o.is_free(p) == g.is_free(p) {
                    old_chars[c]
                } else {
                    now
                }
            })
            .collect();
    }
    let mut out = lines.join("\n");
    out.push('\n');
    out
}

/// The last `rows` lines of a MovingAI file's grid (after its `map` line).
fn movingai_rows(text: &str, rows: usize) -> Vec<String> {
    let lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
    let start = lines
        .iter()
        .position(|l| l.trim() == "map")
        .map_or(0, |i| i + 1);
    lines[start..]
        .iter()
        .take(rows)
        .map(|l| l.to_string())
        .collect()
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
        write_through(path, text.as_bytes()).map_err(|e| format!("{}: {e}", path.display()))?;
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
        for scen in scens_naming(path) {
            let name = scen.display().to_string();
            let mut found = crate::grid::problem::read_scen(&scen).map_err(|e| e.to_string())?;
            // Only the problems of this map that fit it (a .scen may list several maps).
            found.retain(|s| names_map(&s.map, path) && s.check_against(&map.grid, &name).is_ok());
            problems.extend(found);
        }
    }
    Ok((map, problems))
}

/// For a `.scen` file: the map its first problem names (beside the `.scen`, as the field
/// has it or by its file name), or why there is none; None for any other file.
fn map_of_scen(path: &Path) -> Option<Result<(PathBuf, PathBuf), String>> {
    if path.extension().is_none_or(|e| e != "scen") {
        return None;
    }
    let shown = path.display().to_string();
    if !path.is_file() {
        return Some(Err(format!("{shown}: not a regular file")));
    }
    let problems = match crate::grid::problem::read_scen(path) {
        Ok(p) => p,
        Err(e) => return Some(Err(e.to_string())),
    };
    let Some(first) = problems.first() else {
        return Some(Err(format!("{shown}: no problem lines, so no map named")));
    };
    let dir = path.parent().unwrap_or(Path::new(""));
    let field = Path::new(&first.map);
    let candidates = [
        dir.join(field),
        dir.join(field.file_name().unwrap_or_default()),
    ];
    Some(
        candidates
            .iter()
            .find(|p| p.is_file())
            .map(|m| (m.clone(), path.to_path_buf()))
            .ok_or_else(|| {
                format!(
                    "{shown}: its problems name the map {}, which is not beside it",
                    first.map
                )
            }),
    )
}

/// True when a `.scen` line's map field (`room-32-32-4.map`, `maps/x.map`) names the map
/// file `map`: its file name is the map's.
fn names_map(field: &str, map: &Path) -> bool {
    let field = field.rsplit(['/', '\\']).next().unwrap_or(field);
    map.file_name()
        .is_some_and(|n| n.to_string_lossy() == field)
}

/// Every `.scen` of the map's folder that names the map `map`: `X.map.scen` and `X.scen`
/// first, then any other (MovingAI ships `room-32-32-4-random-1.scen` for
/// `room-32-32-4.map`), known by the map its first problem line names.
fn scens_naming(map: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = [
        PathBuf::from(format!("{}.scen", map.display())),
        map.with_extension("scen"),
    ]
    .into_iter()
    .filter(|p| p.is_file())
    .collect();
    let dir = map
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let others = files(&[dir.to_path_buf()], &|p| {
        p.extension().is_some_and(|e| e == "scen")
    });
    for scen in others {
        if out.iter().any(|o| same_file(o, &scen)) {
            continue;
        }
        let first_map = crate::fsio::read_text(&scen, crate::grid::format::SCEN_FILE)
            .ok()
            .and_then(|t| {
                // `version 1`, then `bucket map width height …` per line.
                t.lines()
                    .skip(1)
                    .find_map(|l| l.split_whitespace().nth(1).map(str::to_string))
            });
        if first_map.is_some_and(|m| names_map(&m, map)) {
            out.push(scen);
        }
    }
    out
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

pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

fn list_presets(dirs: &[PathBuf], current: Option<&Path>, shipped: Option<&str>) -> Listing {
    let mut entries = vec![PresetEntry::Typed];
    entries.extend(
        builtin::BUILTIN
            .iter()
            .map(|(n, _)| PresetEntry::Shipped(n)),
    );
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

//! The planning problem being edited: the map, S and T, the file they came from (and
//! what that file holds, to tell whether the map differs), undo, and the edits of edit
//! mode — obstacles, S and T, new and random maps — and the map file's own life: save
//! (atomic; another file is replaced only after a question), save as, a reload when it
//! changes on disk, another map from the picker (the files of `maps/` and of the loaded
//! map's folder, a typed path, a MovingAI map's `.scen` problems). The reading and
//! writing itself is an [`Effect`] the loop runs.
//!
//! Each edit marks the map stale: the colonies are rebuilt on it (same seed) once per
//! frame, so the run always shows the map as drawn and a mouse stroke over many cells
//! restarts it once. Whether the map is modified is kept against what its file holds,
//! cell by cell, so undoing every edit (or toggling a cell twice) leaves it unmodified.

use crate::fsio::SourceError;
use crate::grid::{Diagonal, Grid, Map, MapFormat, Pos, Problem, Scenario};
use crate::search::{self, Algo};
use crate::tui::action::Command;
use crate::tui::ctx::Ctx;
use crate::tui::effect::Effect;
use crate::tui::mode::{MapEntry, NewMap, PickerKind, PromptKind, Question, SaveError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};

/// Largest map `new` and `random` make (rows or columns).
pub const MAX_SIDE: usize = 1000;
/// Undo keeps this many map states.
const UNDO_DEPTH: usize = 200;
/// Undo keeps at most this many cells in all (so huge maps keep fewer states).
const UNDO_CELLS: usize = 20_000_000;
/// The folder the map picker lists beside the working directory.
pub const MAP_DIR: &str = "maps";

/// A map state to go back to with undo.
#[derive(Clone, Debug)]
struct Snapshot {
    map: Map,
    start: Pos,
    target: Pos,
}

/// What the map's file holds (or the bundled map), to tell whether the map differs.
#[derive(Clone, Debug)]
struct Saved {
    grid: Grid,
    start: Pos,
    target: Pos,
    /// Cells that differ from `grid` now; None when the sizes differ.
    differing: Option<usize>,
}

/// The map being edited, and its file.
#[derive(Debug)]
pub struct Workspace {
    map: Map,
    name: String,
    path: Option<PathBuf>,
    start: Pos,
    target: Pos,
    /// What the map's file holds; None for a map that has no file yet.
    saved: Option<Saved>,
    undo: Vec<Snapshot>,
    /// The map changed since the colonies were built on it.
    stale: bool,
    /// Random maps drawn so far (each draw differs).
    random_draws: u64,
    /// The density typed for the last random map (offered again).
    last_density: Option<String>,
    /// S and T as a `.scen` problem of the map's file has them (a MovingAI map's file
    /// cannot hold them itself).
    scenario: Option<(Pos, Pos)>,
    /// The file on disk changed since it was read or saved, and its change was not taken:
    /// saving over it asks first.
    disk_changed: bool,
    /// The save under way is to add S and T to the map's `.scen` once it has worked.
    scen_after_save: bool,
}

/// What became of a map that replaced the workspace's (a reload, a pick).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Replaced {
    /// The map is in; the colonies must be rebuilt on it.
    Installed,
    /// Nothing changed (our own save came back, a question was asked, a refusal said).
    Kept,
}

impl Workspace {
    /// The workspace of `problem` as its file (or the bundled map) holds it.
    pub fn new(problem: Problem) -> Workspace {
        let Problem {
            map,
            start,
            target,
            source,
            ..
        } = problem;
        let saved = Some(Saved {
            grid: map.grid.clone(),
            start,
            target,
            differing: Some(0),
        });
        let scenario = source.scenario.is_some().then_some((start, target));
        Workspace {
            map,
            name: source.name,
            path: source.path,
            start,
            target,
            saved,
            undo: Vec::new(),
            stale: false,
            random_draws: 0,
            last_density: None,
            scenario,
            disk_changed: false,
            scen_after_save: false,
        }
    }

    pub fn map(&self) -> &Map {
        &self.map
    }

    pub fn grid(&self) -> &Grid {
        &self.map.grid
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    pub fn start(&self) -> Pos {
        self.start
    }

    pub fn target(&self) -> Pos {
        self.target
    }

    /// The map differs from its file (or has none yet).
    pub fn is_dirty(&self) -> bool {
        match &self.saved {
            None => true,
            Some(s) => s.differing != Some(0) || s.start != self.start || s.target != self.target,
        }
    }

    /// The map changed and the colonies have not been rebuilt on it yet.
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// True once when the map changed since the last call: the colonies are rebuilt now.
    pub fn take_stale(&mut self) -> bool {
        std::mem::replace(&mut self.stale, false)
    }

    /// The problem as it stands now (for a verdict's runs).
    pub fn problem(&self, diagonal: Diagonal) -> crate::experiment::Problem {
        crate::experiment::Problem {
            map: self.map.clone(),
            start: self.start,
            target: self.target,
            diagonal,
            source: crate::grid::problem::Source {
                name: self.name.clone(),
                path: self.path.clone(),
                hash: String::new(),
                scenario: None,
                placed: false,
            },
        }
    }

    /// The cell `p` as the paper numbers it: `cursor 3,4  n=25 (4.5, 7.5)  free` (SPEC 1).
    pub fn cursor_info(&self, p: Pos) -> String {
        let g = &self.map.grid;
        if !g.contains(p) {
            return String::new();
        }
        let (x, y) = g.paper_xy(p);
        let what = if p == self.start {
            "S"
        } else if p == self.target {
            "T"
        } else if g.is_free(p) {
            "free"
        } else {
            "obstacle"
        };
        format!("cursor {p}  n={} ({x}, {y})  {what}", g.serial(p))
    }

    /// `p` moved by rows and columns, kept on the map.
    pub fn moved(&self, p: Pos, dr: i32, dc: i32) -> Pos {
        let g = &self.map.grid;
        let r = (p.row as i64 + dr as i64).clamp(0, g.rows() as i64 - 1) as usize;
        let col = (p.col as i64 + dc as i64).clamp(0, g.cols() as i64 - 1) as usize;
        Pos::new(r, col)
    }

    // ----- edits ----------------------------------------------------------------------

    pub fn toggle_obstacle(&mut self, p: Pos, cx: &mut Ctx) {
        if p == self.start || p == self.target {
            cx.warn(format!(
                "S and T stay free: move them first ({}/{})",
                cx.key(Command::PutStart),
                cx.key(Command::PutTarget)
            ));
            return;
        }
        self.remember();
        let blocked = self.map.grid.is_free(p);
        self.set_cell(p, blocked);
        cx.say(self.cursor_info(p));
    }

    /// Puts S or T on `p` (clearing an obstacle there).
    pub fn put_endpoint(&mut self, p: Pos, start: bool, cx: &mut Ctx) {
        let other = if start { self.target } else { self.start };
        if p == other {
            cx.warn("S and T must be different cells");
            return;
        }
        self.remember();
        self.set_cell(p, false);
        if start {
            self.start = p;
        } else {
            self.target = p;
        }
        self.stale = true;
        cx.say(format!(
            "{} at {p}; {}",
            if start { "S" } else { "T" },
            self.cursor_info(p)
        ));
    }

    /// Sets one cell (never S or T), keeping count of the cells that differ from the file.
    pub fn set_cell(&mut self, p: Pos, blocked: bool) {
        let g = &mut self.map.grid;
        if !g.contains(p)
            || (blocked && (p == self.start || p == self.target))
            || g.is_free(p) != blocked
        {
            return;
        }
        g.set_blocked(p, blocked);
        self.stale = true;
        if let Some(s) = &mut self.saved
            && let Some(d) = &mut s.differing
        {
            if s.grid.is_free(p) == blocked {
                *d += 1;
            } else {
                *d -= 1;
            }
        }
    }

    /// The whole grid changed (undo, clear, random, new map): count again.
    fn recount(&mut self) {
        self.stale = true;
        let g = &self.map.grid;
        if let Some(s) = &mut self.saved {
            s.differing = (s.grid.rows() == g.rows() && s.grid.cols() == g.cols()).then(|| {
                s.grid
                    .blocked()
                    .iter()
                    .zip(g.blocked())
                    .filter(|(a, b)| a != b)
                    .count()
            });
        }
    }

    /// Keeps the current map for undo.
    pub fn remember(&mut self) {
        let depth = (UNDO_CELLS / self.map.grid.len().max(1)).clamp(1, UNDO_DEPTH);
        if self.undo.len() >= depth {
            let extra = self.undo.len() + 1 - depth;
            self.undo.drain(..extra);
        }
        self.undo.push(Snapshot {
            map: self.map.clone(),
            start: self.start,
            target: self.target,
        });
    }

    /// Goes back one map state; true when the map's size changed with it.
    pub fn undo(&mut self, cx: &mut Ctx) -> bool {
        let Some(s) = self.undo.pop() else {
            cx.warn("nothing to undo");
            return false;
        };
        let resized =
            s.map.grid.rows() != self.map.grid.rows() || s.map.grid.cols() != self.map.grid.cols();
        self.map = s.map;
        self.start = s.start;
        self.target = s.target;
        self.recount();
        cx.say(format!(
            "undone ({} more){}",
            self.undo.len(),
            if self.is_dirty() {
                ""
            } else {
                "; the map is as in its file"
            }
        ));
        resized
    }

    pub fn clear(&mut self, cx: &mut Ctx) {
        self.remember();
        let g = &self.map.grid;
        self.map.grid = Grid::new(g.rows(), g.cols());
        self.recount();
        cx.say(format!(
            "cleared every obstacle ({} undoes)",
            cx.key(Command::Undo)
        ));
    }

    /// A new empty map from `ROWSxCOLS`, S top-left and T bottom-right; it has no file
    /// until saved. True when it was made.
    pub fn new_map(&mut self, text: &str, cx: &mut Ctx) -> bool {
        let Some((rows, cols)) = parse_size(text) else {
            cx.warn(format!(
                "refused: {text:?} is not a size like 40x40 (2 to {MAX_SIDE} rows and columns)"
            ));
            return false;
        };
        self.remember();
        self.map = Map::new(Grid::new(rows, cols), None, None);
        self.start = Pos::new(0, 0);
        self.target = Pos::new(rows - 1, cols - 1);
        self.set_file(None, format!("new {rows}×{cols} map"), cx);
        self.saved = None;
        self.stale = true;
        cx.say(format!(
            "new {rows}×{cols} map with S at 0,0 and T at {}: {} saves it (asks for a file)",
            self.target,
            cx.key(Command::SaveMap)
        ));
        true
    }

    /// Asks for the density of a random map, offering the last one again.
    pub fn ask_random_map(&self, cx: &mut Ctx) {
        let last = self.last_density.clone().unwrap_or_else(|| "0.3".into());
        cx.open_prompt(PromptKind::RandomMap, &last);
    }

    /// Obstacles at random with the typed density, from the run's `seed` and the number of
    /// maps drawn so far (so each draw differs, and a session replays the same draws); S
    /// and T stay free. A draw that walls T off from S (under `rule`) says so at once.
    pub fn random_map(&mut self, text: &str, seed: u64, rule: Diagonal, cx: &mut Ctx) {
        let density = match text.trim().parse::<f64>() {
            Ok(d) if (0.0..=0.9).contains(&d) => d,
            _ => {
                cx.warn(format!(
                    "refused: density {text:?} must be a number from 0 to 0.9"
                ));
                return;
            }
        };
        self.last_density = Some(text.trim().to_string());
        self.remember();
        let g = &self.map.grid;
        self.random_draws += 1;
        let draw = self.random_draws;
        let mut rng = ChaCha8Rng::seed_from_u64(
            seed ^ 0x6d61_7073 ^ draw.wrapping_mul(0x9e37_79b9_7f4a_7c15),
        );
        let blocked: Vec<bool> = (0..g.len())
            .map(|_| ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64) < density)
            .collect();
        let mut grid = Grid::from_blocked(g.rows(), g.cols(), blocked);
        grid.set_blocked(self.start, false);
        grid.set_blocked(self.target, false);
        self.map.grid = grid;
        self.recount();
        let reachable =
            search::plan(Algo::AStar, &self.map.grid, self.start, self.target, rule).found;
        let (again, undo) = (cx.key(Command::RandomMap), cx.key(Command::Undo));
        if reachable {
            cx.say(format!(
                "random obstacles, density {density}, draw {draw} ({again} draws another, {undo} undoes)"
            ));
        } else {
            cx.warn(format!(
                "random obstacles, density {density}, draw {draw}: T is unreachable from S — {again} draws another, {undo} undoes"
            ));
        }
    }

    // ----- the map's file -------------------------------------------------------------

    /// Names the map's file (None: it has none yet) and watches it from now on.
    fn set_file(&mut self, path: Option<PathBuf>, name: String, cx: &mut Ctx) {
        self.name = name;
        if self.path != path {
            cx.effect(Effect::WatchMap(path.clone()));
            self.path = path;
        }
    }

    /// Saves to the map's file (asks for a path when it has none), then quits if `quit`
    /// and the save worked. A file that changed on disk since is replaced only after a
    /// question.
    pub fn save(&mut self, quit: bool, cx: &mut Ctx) {
        match self.path.clone() {
            Some(p) => self.save_to(p, !self.disk_changed, quit, cx),
            None => {
                cx.open_prompt(PromptKind::SaveAs, "map.txt");
                cx.say("the map has no file yet: type a path to save it to");
            }
        }
    }

    pub fn ask_save_as(&self, cx: &mut Ctx) {
        let current = self
            .path
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|| "map.txt".into());
        cx.open_prompt(PromptKind::SaveAs, &current);
    }

    pub fn save_as(&mut self, path: &str, cx: &mut Ctx) {
        if path.is_empty() {
            cx.warn("refused: an empty path");
            return;
        }
        let path = PathBuf::from(path);
        // Replacing the file the map came from needs no question (unless it changed on
        // disk); any other file does.
        let replace = self.path.as_deref() == Some(path.as_path()) && !self.disk_changed;
        self.save_to(path, replace, false, cx);
    }

    /// Asks the loop to write the map (with its S and T) to `path` — first asking how to
    /// keep S and T when the map's format has no room for them and no `.scen` problem of
    /// its file holds them.
    pub fn save_to(&mut self, path: PathBuf, replace: bool, then_quit: bool, cx: &mut Ctx) {
        if self.map.format == MapFormat::MovingAi
            && self.scenario != Some((self.start, self.target))
        {
            cx.ask(Question::EndpointsFormat {
                path,
                replace,
                then_quit,
            });
            return;
        }
        self.write_to(path, replace, then_quit, cx);
    }

    fn write_to(&mut self, path: PathBuf, replace: bool, then_quit: bool, cx: &mut Ctx) {
        let mut map = self.map.clone();
        map.start = Some(self.start);
        map.target = Some(self.target);
        cx.effect(Effect::SaveMap {
            path,
            map,
            replace,
            then_quit,
            glyphs_from: self.path.clone(),
        });
    }

    /// S and T kept by saving the map as native text beside `path` (`X.map` → `X.txt`),
    /// which is its file from then on.
    pub fn save_native(&mut self, path: &Path, then_quit: bool, cx: &mut Ctx) {
        self.map.format = MapFormat::Native;
        self.write_to(path.with_extension("txt"), false, then_quit, cx);
    }

    /// S and T kept as a problem line of the `.scen` beside the MovingAI map saved to
    /// `path` (added once the map is saved).
    pub fn save_with_scenario(
        &mut self,
        path: PathBuf,
        replace: bool,
        then_quit: bool,
        cx: &mut Ctx,
    ) {
        self.scen_after_save = true;
        self.write_to(path, replace, then_quit, cx);
    }

    /// S and T are problem `index` of the `.scen` `file` now.
    pub fn scenario_saved(&mut self, file: &Path, index: usize, cx: &mut Ctx) {
        self.scenario = Some((self.start, self.target));
        cx.say(format!(
            "S {} → T {} saved as problem {index} of {}",
            self.start,
            self.target,
            file.display()
        ));
    }

    /// Replacing the file at `path` was agreed to (how S and T are kept was settled
    /// before the question).
    pub fn replace_file(&mut self, path: PathBuf, cx: &mut Ctx) {
        self.write_to(path, true, false, cx);
    }

    /// A save was declined: nothing waits for it.
    pub fn save_declined(&mut self) {
        self.scen_after_save = false;
    }

    /// The file on disk changed and the edits were kept: the next save asks before it
    /// replaces the file.
    pub fn keep_edits_over_disk(&mut self) {
        self.disk_changed = true;
    }

    /// What the save reported; true when it worked.
    pub fn saved(&mut self, path: PathBuf, result: Result<(), SaveError>, cx: &mut Ctx) -> bool {
        match result {
            Ok(()) => {
                self.map.start = Some(self.start);
                self.map.target = Some(self.target);
                self.mark_saved();
                self.disk_changed = false;
                cx.say(format!("saved {}", path.display()));
                if std::mem::take(&mut self.scen_after_save) {
                    cx.effect(Effect::AddScenario {
                        map: path.clone(),
                        grid: self.map.grid.clone(),
                        start: self.start,
                        goal: self.target,
                    });
                }
                self.set_file(Some(path.clone()), path.display().to_string(), cx);
                true
            }
            Err(SaveError::Exists) => {
                cx.ask(Question::ReplaceMapFile(path));
                false
            }
            Err(e) => {
                self.scen_after_save = false;
                cx.warn(format!("not saved: {}: {e}", path.display()));
                false
            }
        }
    }

    /// The map as it is now is what its file holds.
    fn mark_saved(&mut self) {
        self.saved = Some(Saved {
            grid: self.map.grid.clone(),
            start: self.start,
            target: self.target,
            differing: Some(0),
        });
    }

    /// The map file was removed: the map stays, with no file content to compare with.
    pub fn file_removed(&mut self) {
        self.saved = None;
    }

    /// The map file changed on disk: reload it, unless there are unsaved edits (then ask).
    pub fn file_changed(&mut self, map: Result<Map, SourceError>, cx: &mut Ctx) -> Replaced {
        match map {
            Err(e) => {
                cx.warn(format!(
                    "{e} — map file not reloaded, the workbench keeps its map"
                ));
                Replaced::Kept
            }
            // Our own save comes back from the watcher: nothing changed.
            Ok(m)
                if m.grid == self.map.grid
                    && m.start.is_none_or(|s| s == self.start)
                    && m.target.is_none_or(|t| t == self.target) =>
            {
                Replaced::Kept
            }
            Ok(m) if self.is_dirty() => {
                cx.ask(Question::ReloadMap(Box::new(m)));
                Replaced::Kept
            }
            Ok(m) => self.replace(m, cx),
        }
    }

    /// The map file's new contents replace the map: its S and T, else the current ones
    /// where still free, else the first and last free cells.
    pub fn replace(&mut self, map: Map, cx: &mut Ctx) -> Replaced {
        let g = &map.grid;
        let keep = |p: Pos| g.contains(p) && g.is_free(p);
        let start = map.start.or(keep(self.start).then_some(self.start));
        let target = map.target.or(keep(self.target).then_some(self.target));
        match endpoints(&map, start, target) {
            Some((s, t, _)) => {
                let (path, name) = (self.path.clone(), self.name.clone());
                self.install(map, s, t, path, name, cx);
                Replaced::Installed
            }
            None => {
                cx.warn("map file not reloaded: it has no room for S and T");
                Replaced::Kept
            }
        }
    }

    /// Makes `map` the map (undo keeps the old one), its file `path`.
    fn install(
        &mut self,
        map: Map,
        s: Pos,
        t: Pos,
        path: Option<PathBuf>,
        name: String,
        cx: &mut Ctx,
    ) {
        self.remember();
        self.map = map;
        self.start = s;
        self.target = t;
        self.stale = true;
        self.mark_saved();
        self.disk_changed = false;
        self.set_file(path, name, cx);
    }

    // ----- the map picker -------------------------------------------------------------

    /// Lists `maps/` and the loaded map's folder for the picker.
    pub fn open_maps(&self, cx: &mut Ctx) {
        cx.effect(Effect::ListMaps {
            dirs: folders(MAP_DIR, self.path.as_deref()),
            current: self.path.clone(),
        });
    }

    pub fn choose_map(&self, entry: MapEntry, cx: &mut Ctx) {
        match entry {
            MapEntry::Typed => {
                let dir = self
                    .path
                    .as_deref()
                    .and_then(Path::parent)
                    .filter(|d| !d.as_os_str().is_empty())
                    .map_or_else(|| format!("{MAP_DIR}/"), |d| format!("{}/", d.display()));
                cx.open_prompt(PromptKind::OpenMap, &dir);
            }
            MapEntry::File(path) => cx.effect(Effect::LoadMap(path)),
        }
    }

    pub fn open_map_path(&self, text: &str, cx: &mut Ctx) {
        if text.is_empty() {
            cx.warn("no map opened: an empty path");
            return;
        }
        cx.effect(Effect::LoadMap(PathBuf::from(text)));
    }

    /// A map read for the picker: a MovingAI map with a `.scen` beside it offers its
    /// problems first; otherwise it replaces the map (after a question if there are
    /// unsaved edits).
    pub fn map_loaded(
        &mut self,
        path: PathBuf,
        result: Result<(Map, Vec<Scenario>), String>,
        cx: &mut Ctx,
    ) -> Option<Opened> {
        match result {
            Err(e) => {
                cx.warn(format!("{e} — map not opened, the workbench keeps its map"));
                None
            }
            Ok((map, problems)) if !problems.is_empty() => {
                cx.say(format!(
                    "{}: {} problems in its .scen files; choose one for S and T (type to filter)",
                    path.display(),
                    problems.len()
                ));
                // The same map again: the problem it runs on now is the one chosen.
                let same = self
                    .path
                    .as_deref()
                    .is_some_and(|p| crate::tui::effect::same_file(p, &path));
                let current = problems
                    .iter()
                    .position(|s| same && (s.start, s.goal) == (self.start, self.target));
                cx.open_picker(
                    PickerKind::Problems {
                        map: Box::new(map),
                        path,
                        problems,
                    },
                    current.unwrap_or(0),
                );
                None
            }
            Ok((map, _)) => self.offer(map, path, None, None, cx),
        }
    }

    /// Opens `map` from `path` with S and T overridden, asking first when the current map
    /// has unsaved edits.
    pub fn offer(
        &mut self,
        map: Map,
        path: PathBuf,
        start: Option<Pos>,
        target: Option<Pos>,
        cx: &mut Ctx,
    ) -> Option<Opened> {
        let new = NewMap {
            map,
            path,
            start,
            target,
        };
        if self.is_dirty() {
            cx.ask(Question::DiscardEdits(Box::new(new)));
            None
        } else {
            self.open(new, cx)
        }
    }

    /// Another map from its file: what opened, for the message once the colonies run on it.
    pub fn open(&mut self, new: NewMap, cx: &mut Ctx) -> Option<Opened> {
        let NewMap {
            map,
            path,
            start,
            target,
        } = new;
        let name = path.display().to_string();
        match endpoints(&map, start, target) {
            Some((s, t, placed)) => {
                let (rows, cols) = (map.grid.rows(), map.grid.cols());
                // S and T given with the map are a `.scen` problem of it (the picker's).
                let from_scen = start.is_some() && target.is_some();
                self.install(map, s, t, Some(path), name.clone(), cx);
                self.scenario = from_scen.then_some((s, t));
                // Another map: the old one's states are no edits of this one.
                self.undo.clear();
                Some(Opened {
                    name,
                    rows,
                    cols,
                    placed,
                })
            }
            None => {
                cx.warn(format!("{name}: no room for S and T — map not opened"));
                None
            }
        }
    }
}

/// A map opened from the picker, for its message.
#[derive(Clone, Debug)]
pub struct Opened {
    name: String,
    rows: usize,
    cols: usize,
    /// S and T were placed on the corner free cells.
    placed: bool,
}

impl Opened {
    /// `opened NAME (R×C), S s → T t; seed N`.
    pub fn message(&self, start: Pos, target: Pos, seed: u64) -> String {
        format!(
            "opened {} ({}×{}), S {start} → T {target}{}; seed {seed}",
            self.name,
            self.rows,
            self.cols,
            if self.placed {
                " (placed on the corner free cells)"
            } else {
                ""
            },
        )
    }
}

/// Resolves S and T: the given ones, else the map's, else the top-left and bottom-right
/// free cells (SPEC 2, [`crate::grid::problem::place`]). The flag is true when any was
/// placed automatically.
fn endpoints(map: &Map, start: Option<Pos>, target: Option<Pos>) -> Option<(Pos, Pos, bool)> {
    let (start, target) = (start.or(map.start), target.or(map.target));
    let placed = start.is_none() || target.is_none();
    crate::grid::problem::place(&map.grid, start, target).map(|(s, t)| (s, t, placed))
}

/// The folder `dir` beside the working directory, and the folder of `file` if any (`.`
/// for a bare file name): where a picker looks.
pub fn folders(dir: &str, file: Option<&Path>) -> Vec<PathBuf> {
    let mut dirs = vec![PathBuf::from(dir)];
    if let Some(parent) = file.and_then(Path::parent) {
        dirs.push(if parent.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            parent.to_path_buf()
        });
    }
    dirs
}

/// `40x40`, `40×40` or `40 40` → (rows, cols), each 1..=MAX_SIDE, at least 2 cells in all.
pub fn parse_size(text: &str) -> Option<(usize, usize)> {
    let t = text.trim().replace(['×', 'X', ',', ' '], "x");
    let (r, c) = t.split_once('x')?;
    let (r, c): (usize, usize) = (
        r.trim().parse().ok()?,
        c.trim_matches('x').trim().parse().ok()?,
    );
    ((1..=MAX_SIDE).contains(&r) && (1..=MAX_SIDE).contains(&c) && r * c >= 2).then_some((r, c))
}

/// The cells of the straight line from `a` to `b`, both included (Bresenham).
pub fn bresenham(a: Pos, b: Pos) -> Vec<Pos> {
    let (mut x, mut y) = (a.col as i64, a.row as i64);
    let (x1, y1) = (b.col as i64, b.row as i64);
    let dx = (x1 - x).abs();
    let dy = -(y1 - y).abs();
    let sx = if x < x1 { 1 } else { -1 };
    let sy = if y < y1 { 1 } else { -1 };
    let mut err = dx + dy;
    let mut out = Vec::with_capacity((dx.max(-dy) + 1) as usize);
    loop {
        out.push(Pos::new(y as usize, x as usize));
        if x == x1 && y == y1 {
            break;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bresenham_fills_gaps_both_ends_included() {
        let l = bresenham(Pos::new(0, 0), Pos::new(2, 5));
        assert_eq!(l.first(), Some(&Pos::new(0, 0)));
        assert_eq!(l.last(), Some(&Pos::new(2, 5)));
        assert_eq!(l.len(), 6);
        for w in l.windows(2) {
            assert!(w[0].row.abs_diff(w[1].row) <= 1 && w[0].col.abs_diff(w[1].col) <= 1);
        }
        assert_eq!(
            bresenham(Pos::new(3, 3), Pos::new(3, 3)),
            vec![Pos::new(3, 3)]
        );
        assert_eq!(bresenham(Pos::new(4, 0), Pos::new(0, 0)).len(), 5);
    }

    #[test]
    fn sizes_parse_in_every_spelling_and_limits_hold() {
        assert_eq!(parse_size("40x30"), Some((40, 30)));
        assert_eq!(parse_size(" 40 × 30 "), Some((40, 30)));
        assert_eq!(parse_size("40 30"), Some((40, 30)));
        assert_eq!(parse_size("1x1"), None);
        assert_eq!(parse_size("0x5"), None);
        assert_eq!(parse_size("5000x5"), None);
        assert_eq!(parse_size("abc"), None);
    }
}

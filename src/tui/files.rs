//! The map's file: save (atomic; another file is replaced only after a question), save
//! as, reload when it changes on disk, and open another map from the map picker (the
//! files of `maps/` and of the loaded map's folder, a typed path, a MovingAI map's `.scen`
//! problems). The reading and writing itself is an [`Effect`] the loop runs.

use super::app::{App, Saved, endpoints};
use super::effect::Effect;
use super::mode::{MapEntry, NewMap, PickerKind, PromptKind, Question, SaveError};
use crate::fsio::SourceError;
use crate::grid::{Map, Pos, Scenario};
use std::path::{Path, PathBuf};

/// The folder the map picker lists beside the working directory.
pub const MAP_DIR: &str = "maps";

impl App {
    /// Names the map's file (None: it has none yet) and watches it from now on.
    pub(crate) fn set_map_file(&mut self, path: Option<PathBuf>, name: String) {
        self.map_name = name;
        if self.map_path != path {
            self.effect(Effect::WatchMap(path.clone()));
            self.map_path = path;
        }
    }

    /// Saves to the map's file (asks for a path when it has none).
    pub(crate) fn save(&mut self) {
        self.save_then(false);
    }

    /// Saves, then quits if `quit` and the save worked.
    pub(crate) fn save_then(&mut self, quit: bool) {
        match self.map_path.clone() {
            Some(p) => self.save_map_to(p, true, quit),
            None => {
                self.open_prompt(PromptKind::SaveAs, "map.txt");
                self.ui
                    .say("the map has no file yet: type a path to save it to");
            }
        }
    }

    pub(crate) fn ask_save_as(&mut self) {
        let current = self
            .map_path
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|| "map.txt".into());
        self.open_prompt(PromptKind::SaveAs, &current);
    }

    pub(crate) fn save_as(&mut self, path: &str) {
        if path.is_empty() {
            self.ui.warn("refused: an empty path");
            return;
        }
        let path = PathBuf::from(path);
        // Replacing the file the map came from needs no question; any other file does.
        let replace = self.map_path.as_deref() == Some(path.as_path());
        self.save_map_to(path, replace, false);
    }

    /// Asks the loop to write the map (with its S and T) to `path`.
    pub(crate) fn save_map_to(&mut self, path: PathBuf, replace: bool, then_quit: bool) {
        let mut map = self.map.clone();
        map.start = Some(self.start);
        map.target = Some(self.target);
        self.effect(Effect::SaveMap {
            path,
            map,
            replace,
            then_quit,
        });
    }

    /// What the save reported.
    pub(crate) fn map_saved(
        &mut self,
        path: PathBuf,
        result: Result<(), SaveError>,
        then_quit: bool,
    ) {
        match result {
            Ok(()) => {
                self.map.start = Some(self.start);
                self.map.target = Some(self.target);
                self.mark_saved();
                self.ui.say(format!("saved {}", path.display()));
                self.set_map_file(Some(path.clone()), path.display().to_string());
                if then_quit {
                    self.ui.quit = true;
                }
            }
            Err(SaveError::Exists) => self.ask(Question::ReplaceMapFile(path)),
            Err(e) => self.ui.warn(format!("not saved: {}: {e}", path.display())),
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

    /// The map file changed on disk: reload it, unless there are unsaved edits (then ask).
    pub(crate) fn map_file_changed(&mut self, map: Result<Map, SourceError>) {
        match map {
            Err(e) => self.ui.warn(format!(
                "{e} — map file not reloaded, the workbench keeps its map"
            )),
            // Our own save comes back from the watcher: nothing changed.
            Ok(m)
                if m.grid == self.map.grid
                    && m.start.is_none_or(|s| s == self.start)
                    && m.target.is_none_or(|t| t == self.target) => {}
            Ok(m) if self.is_dirty() => self.ask(Question::ReloadMap(Box::new(m))),
            Ok(m) => self.replace_map(m, "the map file changed: reloaded, run restarted"),
        }
    }

    /// The map file's new contents replace the map: its S and T, else the current ones
    /// where still free, else the first and last free cells.
    pub(crate) fn replace_map(&mut self, map: Map, what: &str) {
        let g = &map.grid;
        let keep = |p: Pos| g.contains(p) && g.is_free(p);
        let start = map.start.or(keep(self.start).then_some(self.start));
        let target = map.target.or(keep(self.target).then_some(self.target));
        match endpoints(&map, start, target) {
            Some((s, t, _)) => {
                let (path, name) = (self.map_path.clone(), self.map_name.clone());
                self.install_map(map, s, t, path, name);
                self.ui.say(format!("{what} (seed {})", self.colony.seed()));
            }
            None => self
                .ui
                .warn("map file not reloaded: it has no room for S and T"),
        }
    }

    /// Makes `map` the map (undo keeps the old one), its file `path`.
    fn install_map(&mut self, map: Map, s: Pos, t: Pos, path: Option<PathBuf>, name: String) {
        self.remember();
        self.map = map;
        self.start = s;
        self.target = t;
        self.stale = true;
        self.mark_saved();
        self.set_map_file(path, name);
        let c = self.ui.editor.cursor;
        if !self.map.grid.contains(c) {
            self.ui.editor.cursor = s;
        }
        self.clamp_view();
        self.sync();
    }

    // ----- the map picker -----------------------------------------------------------

    /// Lists `maps/` and the loaded map's folder for the picker.
    pub(crate) fn open_maps(&mut self) {
        self.effect(Effect::ListMaps {
            dirs: folders(MAP_DIR, self.map_path.as_deref()),
            current: self.map_path.clone(),
        });
    }

    pub(crate) fn choose_map(&mut self, entry: MapEntry) {
        match entry {
            MapEntry::Typed => {
                let dir = self
                    .map_path
                    .as_deref()
                    .and_then(Path::parent)
                    .filter(|d| !d.as_os_str().is_empty())
                    .map_or_else(|| format!("{MAP_DIR}/"), |d| format!("{}/", d.display()));
                self.open_prompt(PromptKind::OpenMap, &dir);
            }
            MapEntry::File(path) => self.effect(Effect::LoadMap(path)),
        }
    }

    pub(crate) fn open_map_path(&mut self, text: &str) {
        if text.is_empty() {
            self.ui.warn("no map opened: an empty path");
            return;
        }
        self.effect(Effect::LoadMap(PathBuf::from(text)));
    }

    /// A map read for the picker: a MovingAI map with a `.scen` beside it offers its
    /// problems first; otherwise it replaces the map (after a question if there are
    /// unsaved edits).
    pub(crate) fn map_loaded(
        &mut self,
        path: PathBuf,
        result: Result<(Map, Vec<Scenario>), String>,
    ) {
        match result {
            Err(e) => self
                .ui
                .warn(format!("{e} — map not opened, the workbench keeps its map")),
            Ok((map, problems)) if !problems.is_empty() => {
                self.ui.say(format!(
                    "{}: {} problems in its .scen; choose one for S and T",
                    path.display(),
                    problems.len()
                ));
                self.open_picker(
                    PickerKind::Problems {
                        map: Box::new(map),
                        path,
                        problems,
                    },
                    0,
                );
            }
            Ok((map, _)) => self.offer_map(map, path, None, None),
        }
    }

    /// Opens `map` from `path` with S and T overridden, asking first when the current map
    /// has unsaved edits.
    pub(crate) fn offer_map(
        &mut self,
        map: Map,
        path: PathBuf,
        start: Option<Pos>,
        target: Option<Pos>,
    ) {
        let new = NewMap {
            map,
            path,
            start,
            target,
        };
        if self.is_dirty() {
            self.ask(Question::DiscardEdits(Box::new(new)));
        } else {
            self.open_new_map(new);
        }
    }

    pub(crate) fn open_new_map(&mut self, new: NewMap) {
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
                self.install_map(map, s, t, Some(path), name.clone());
                // Another map: the old one's states are no edits of this one.
                self.undo.clear();
                self.ui.view = Default::default();
                self.ui.editor.cursor = s;
                self.clamp_view();
                self.ui.say(format!(
                    "opened {name} ({rows}×{cols}), S {s} → T {t}{}; seed {}",
                    if placed {
                        " (placed on the corner free cells)"
                    } else {
                        ""
                    },
                    self.colony.seed(),
                ));
            }
            None => self
                .ui
                .warn(format!("{name}: no room for S and T — map not opened")),
        }
    }
}

/// The folder `dir` beside the working directory, and the folder of `file` if any (`.`
/// for a bare file name): where a picker looks.
pub(crate) fn folders(dir: &str, file: Option<&Path>) -> Vec<PathBuf> {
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

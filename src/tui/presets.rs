//! Presets from the workbench (issue 5): `P` saves the running parameters and seed as a
//! preset file, `O` picks another preset (shipped, or a `*.ron` in a `presets/`
//! directory) and applies it like a live reload. The file just saved or loaded becomes the
//! watched preset; the event loop follows [`App::preset_path`].

use super::app::App;
use super::ui::{Picker, PresetEntry, PromptKind};
use crate::preset::{Preset, PresetError, builtin};
use std::path::{Path, PathBuf};

/// The directory the picker lists beside the working directory.
pub const PRESET_DIR: &str = "presets";

impl App {
    /// `P`: asks where to save, prefilled with the loaded preset file, else
    /// `presets/my-<name>.ron` (not `presets/<name>.ron`: run from the repository, Enter would
    /// overwrite the shipped preset of that name).
    pub(crate) fn ask_preset_path(&mut self) {
        let current = match &self.preset_path {
            Some(p) => p.display().to_string(),
            None => format!("{PRESET_DIR}/my-{}.ron", self.preset_name),
        };
        self.open_prompt(PromptKind::SavePreset, &current);
    }

    /// Writes the running parameters and seed to `path` (atomically); the preset is named
    /// after the file. Refuses, writing nothing, a directory or a path it cannot write.
    pub(crate) fn save_preset_to(&mut self, path: &str) {
        if path.is_empty() {
            self.ui.warn("preset not saved: an empty path");
            return;
        }
        let path = PathBuf::from(path);
        if path.is_dir() {
            self.ui.warn(format!(
                "preset not saved: {} is a directory (type a file name, e.g. {}/mine.ron)",
                path.display(),
                path.display()
            ));
            return;
        }
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|s| !s.is_empty())
            .unwrap_or(&self.preset_name)
            .to_string();
        let seed = self.colony.seed();
        let preset = Preset::from_config(&name, self.colony.config(), Some(seed));
        if let Err(e) = preset.save(&path) {
            self.ui.warn(format!(
                "preset not saved: {}: {e} (nothing written)",
                path.display()
            ));
            return;
        }
        self.ui.say(format!(
            "saved preset {name} (seed {seed}) to {}; watching it",
            path.display()
        ));
        self.preset_name = name;
        self.preset_path = Some(path);
        self.own_preset_save = Some(preset);
    }

    /// The watched preset file changed: our own save comes back unchanged and is ignored;
    /// anything else applies live.
    pub(crate) fn preset_file_changed(&mut self, preset: Result<Preset, PresetError>) {
        if let Ok(p) = &preset
            && self.own_preset_save.as_ref() == Some(p)
        {
            self.own_preset_save = None;
            return;
        }
        self.own_preset_save = None;
        self.apply_preset(preset);
    }

    /// `O`: lists the shipped presets and the `*.ron` files of `presets/` (and of the
    /// loaded preset file's directory), the loaded one chosen.
    pub(crate) fn open_picker(&mut self) {
        let mut dirs = vec![PathBuf::from(PRESET_DIR)];
        if let Some(dir) = self.preset_path.as_deref().and_then(Path::parent) {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            dirs.push(dir.to_path_buf());
        }
        let entries = preset_entries(&dirs);
        let selected = entries
            .iter()
            .position(|e| match (e, &self.preset_path) {
                (PresetEntry::File(f), Some(p)) => same_file(f, p),
                (PresetEntry::Shipped(n), None) => *n == self.preset_name,
                _ => false,
            })
            .unwrap_or(0);
        self.ui.picker = Some(Picker { entries, selected });
    }

    pub(crate) fn move_picker(&mut self, delta: i32) {
        if let Some(p) = &mut self.ui.picker {
            let last = p.entries.len().saturating_sub(1) as i64;
            p.selected = (p.selected as i64 + delta as i64).clamp(0, last) as usize;
        }
    }

    /// `Enter` in the picker: applies the chosen preset like a live reload (numbers live,
    /// a switch restarts with the same seed). A broken file shows its error and keeps the
    /// current values; a loaded file becomes the watched preset.
    pub(crate) fn choose_preset(&mut self) {
        let Some(picker) = self.ui.picker.take() else {
            return;
        };
        let Some(entry) = picker.entries.get(picker.selected) else {
            return;
        };
        match entry {
            PresetEntry::Shipped(name) => {
                if let Some(p) = builtin::builtin(name)
                    && self.apply_preset_as(Ok(p), "loaded")
                {
                    self.preset_path = None;
                }
            }
            PresetEntry::File(path) => match Preset::load(path) {
                Ok(p) => {
                    if self.apply_preset_as(Ok(p), "loaded") {
                        self.preset_path = Some(path.clone());
                    }
                }
                Err(e) => self.ui.warn(format!(
                    "preset not loaded, the current values keep running: {e}"
                )),
            },
        }
        self.own_preset_save = None;
    }
}

/// The shipped presets, then every `*.ron` file of `dirs` (sorted by path, each file
/// once even when two directories are the same one).
fn preset_entries(dirs: &[PathBuf]) -> Vec<PresetEntry> {
    let mut entries: Vec<PresetEntry> = builtin::BUILTIN
        .iter()
        .map(|(n, _)| PresetEntry::Shipped(n))
        .collect();
    let mut seen: Vec<PathBuf> = Vec::new();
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
        let mut files: Vec<PathBuf> = read
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "ron") && !p.is_dir())
            .collect();
        files.sort();
        entries.extend(files.into_iter().map(PresetEntry::File));
    }
    entries
}

fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

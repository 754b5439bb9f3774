//! Presets from the workbench: save the running parameters and seed as a preset file,
//! pick another preset (shipped, or a `*.ron` in a `presets/` folder) and apply it like a
//! live reload. The file just saved or loaded becomes the watched preset.

use super::action::Command;
use super::app::App;
use super::effect::Effect;
use super::mode::{PresetEntry, PromptKind, Question, SaveError};
use crate::fsio::SourceError;
use crate::preset::{Preset, builtin};
use std::path::{Path, PathBuf};

/// The folder the picker lists beside the working directory.
pub const PRESET_DIR: &str = "presets";

impl App {
    /// Asks where to save, prefilled with the loaded preset file, else
    /// `presets/my-<name>.ron` (not `presets/<name>.ron`: run from the repository, Enter would
    /// overwrite the shipped preset of that name).
    pub(crate) fn ask_preset_path(&mut self) {
        let current = match &self.preset_path {
            Some(p) => p.display().to_string(),
            None => format!("{PRESET_DIR}/my-{}.ron", self.preset_name),
        };
        self.open_prompt(PromptKind::SavePreset, &current);
    }

    /// Saves the running parameters and seed to the typed path; another file already
    /// there is replaced only after a question.
    pub(crate) fn save_preset_to(&mut self, path: &str) {
        if path.is_empty() {
            self.ui.warn("preset not saved: an empty path");
            return;
        }
        let path = PathBuf::from(path);
        let replace = self.preset_path.as_deref() == Some(path.as_path());
        self.save_preset_to_path(path, replace);
    }

    /// The preset of the running values, named after the file it goes to.
    fn preset_for(&self, path: &Path) -> Preset {
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|s| !s.is_empty())
            .unwrap_or(&self.preset_name)
            .to_string();
        Preset::from_config(&name, self.colony.config(), Some(self.colony.seed()))
    }

    pub(crate) fn save_preset_to_path(&mut self, path: PathBuf, replace: bool) {
        let preset = self.preset_for(&path);
        self.effect(Effect::SavePreset {
            path,
            preset,
            replace,
        });
    }

    /// What the save reported.
    pub(crate) fn preset_saved(
        &mut self,
        path: PathBuf,
        preset: Preset,
        result: Result<(), SaveError>,
    ) {
        let shown = path.display().to_string();
        match result {
            Ok(()) => {
                self.ui.say(format!(
                    "saved preset {} (seed {}) to {shown}; watching it",
                    preset.name,
                    preset.seed.unwrap_or_default()
                ));
                self.preset_name = preset.name.clone();
                self.preset_config = preset.config();
                self.preset_path = Some(path.clone());
                self.own_preset_save = Some(preset);
                self.save_tuning_log_beside(&path);
                self.effect(Effect::WatchPreset(Some(path)));
            }
            Err(SaveError::Exists) => self.ask(Question::ReplacePresetFile(path)),
            Err(SaveError::IsDirectory) => self.ui.warn(format!(
                "preset not saved: {shown} is a directory (type a file name, e.g. {shown}/mine.ron)"
            )),
            Err(e) => self
                .ui
                .warn(format!("preset not saved: {shown}: {e} (nothing written)")),
        }
    }

    /// The watched preset file changed: our own save comes back unchanged and is ignored;
    /// anything else applies live.
    pub(crate) fn preset_file_changed(&mut self, preset: Result<Preset, SourceError>) {
        if let Ok(p) = &preset
            && self.own_preset_save.as_ref() == Some(p)
        {
            self.own_preset_save = None;
            return;
        }
        self.own_preset_save = None;
        self.reload_preset(preset);
    }

    /// Lists the shipped presets and the `*.ron` files of `presets/` (and of the loaded
    /// preset file's folder) for the picker, the loaded one chosen.
    pub(crate) fn open_presets(&mut self) {
        self.effect(Effect::ListPresets {
            dirs: super::files::folders(PRESET_DIR, self.preset_path.as_deref()),
            current: self.preset_path.clone(),
            shipped: self.preset_path.is_none().then(|| self.preset_name.clone()),
        });
    }

    /// A preset chosen in the picker: a shipped one applies at once, a file is read first.
    pub(crate) fn choose_preset(&mut self, entry: PresetEntry) {
        match entry {
            PresetEntry::Shipped(name) => {
                if let Some(p) = builtin::builtin(name)
                    && self.apply_preset_as(Ok(p), "loaded")
                {
                    self.preset_path = None;
                    self.effect(Effect::WatchPreset(None));
                }
                self.own_preset_save = None;
            }
            PresetEntry::File(path) => self.effect(Effect::LoadPreset(path)),
        }
    }

    /// A preset file read for the picker: applied like a live reload (numbers live, a
    /// switch restarts with the same seed) and watched from now on; a broken file shows
    /// its error and keeps the current values.
    pub(crate) fn preset_loaded(&mut self, path: PathBuf, result: Result<Preset, SourceError>) {
        self.own_preset_save = None;
        match result {
            Ok(p) => {
                if self.apply_preset_as(Ok(p), "loaded") {
                    self.preset_path = Some(path.clone());
                    self.effect(Effect::WatchPreset(Some(path)));
                }
            }
            Err(e) => self.ui.warn(format!(
                "{e} — preset not loaded, the current values keep running ({} lists the presets again)",
                self.key(Command::OpenPresets)
            )),
        }
    }
}

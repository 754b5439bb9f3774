//! The preset the workbench loaded: its name, its file (watched; none for a shipped one)
//! and its values — the parameter panel marks what differs from them, the reset keys go
//! back to them, and a verdict without a pinned reference compares with them. Saving the
//! running values as a preset file, and the picker of presets (shipped, or a `*.ron` of a
//! `presets/` folder); applying a preset to the colony is the bench's
//! ([`super::bench::Bench::reconfigure`]).

use crate::colony::{Config, registry};
use crate::fsio::SourceError;
use crate::preset::Preset;
use crate::tui::ctx::Ctx;
use crate::tui::effect::Effect;
use crate::tui::mode::{PromptKind, Question, SaveError};
use std::path::{Path, PathBuf};

/// The folder the picker lists beside the working directory.
pub const PRESET_DIR: &str = "presets";

/// The preset loaded.
#[derive(Debug)]
pub struct LoadedPreset {
    name: String,
    path: Option<PathBuf>,
    config: Config,
    /// The preset last written: when the watcher brings it back, it is our own save and is
    /// not applied again.
    own_save: Option<Preset>,
    /// The tuning log last written beside a preset: saving there again replaces it
    /// without a question (any other log already there is asked about).
    own_log: Option<PathBuf>,
}

impl LoadedPreset {
    pub fn new(preset: &Preset, path: Option<PathBuf>) -> LoadedPreset {
        LoadedPreset {
            name: preset.name.clone(),
            config: preset.config(),
            path,
            own_save: None,
            own_log: None,
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// The values of the preset loaded.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// How titles and messages name the preset: its file when it came from one, else its
    /// (shipped) name.
    pub fn label(&self) -> String {
        match &self.path {
            Some(p) => p.display().to_string(),
            None => self.name.clone(),
        }
    }

    /// `config` in words: the preset's label, with the values that differ from it
    /// (`msaaco`, `msaaco with a 3, rho 0.3`).
    pub fn config_label(&self, config: &Config) -> String {
        let changes = changes(&self.config, config);
        if changes.is_empty() {
            self.label()
        } else {
            format!("{} with {changes}", self.label())
        }
    }

    /// `preset` is the one loaded now (its file, if it has one, set apart by the caller).
    pub fn loaded(&mut self, preset: &Preset) {
        self.name = preset.name.clone();
        self.config = preset.config();
    }

    /// What a reload of the preset file as `file` makes of the `running` values: only the
    /// fields the file change touched (those where `file` differs from the preset loaded)
    /// take the file's values; a live change of any other field stays.
    pub fn reloaded_onto(&self, file: &Config, running: &Config) -> Config {
        let mut next = running.clone();
        for (spec, _, value) in registry::differences(&self.config, file) {
            // Both values are of the one spec's kind and range: put cannot refuse them.
            spec.put(&mut next, value).ok();
        }
        next
    }

    /// The loaded preset's file from now on (None: a shipped one), watched.
    pub fn set_path(&mut self, path: Option<PathBuf>, cx: &mut Ctx) {
        cx.effect(Effect::WatchPreset(path.clone()));
        self.path = path;
    }

    /// The tuning log `log` was written by this session.
    pub fn log_written(&mut self, log: &Path) {
        self.own_log = Some(log.to_path_buf());
    }

    /// Forgets our own last save (another preset was chosen or loaded).
    pub fn forget_own_save(&mut self) {
        self.own_save = None;
    }

    /// The watched file changed: false when it is our own save coming back (ignored once).
    pub fn is_news(&mut self, preset: &Result<Preset, SourceError>) -> bool {
        let own = matches!(preset, Ok(p) if self.own_save.as_ref() == Some(p));
        self.own_save = None;
        !own
    }

    // ----- saving ---------------------------------------------------------------------

    /// Asks where to save, prefilled with the loaded preset file, else
    /// `presets/my-<name>.ron` (not `presets/<name>.ron`: run from the repository, Enter would
    /// overwrite the shipped preset of that name).
    pub fn ask_path(&self, cx: &mut Ctx) {
        let current = match &self.path {
            Some(p) => p.display().to_string(),
            None => format!("{PRESET_DIR}/my-{}.ron", self.name),
        };
        cx.open_prompt(PromptKind::SavePreset, &current);
    }

    /// Saves `running` and `seed` to the typed path; another file already there is
    /// replaced only after a question.
    pub fn save_to(&self, path: &str, running: &Config, seed: u64, cx: &mut Ctx) {
        if path.is_empty() {
            cx.warn("preset not saved: an empty path");
            return;
        }
        let path = PathBuf::from(path);
        let replace = self.path.as_deref() == Some(path.as_path());
        self.save_to_path(path, replace, running, seed, cx);
    }

    pub fn save_to_path(
        &self,
        path: PathBuf,
        replace: bool,
        running: &Config,
        seed: u64,
        cx: &mut Ctx,
    ) {
        let log = crate::tuning_log::path_beside(&path);
        let ours = self.own_log.as_ref() == Some(&log);
        self.save_to_path_with(path, replace, ours, running, seed, cx);
    }

    /// [`LoadedPreset::save_to_path`], replacing the tuning log beside it when
    /// `replace_log`.
    pub fn save_to_path_with(
        &self,
        path: PathBuf,
        replace: bool,
        replace_log: bool,
        running: &Config,
        seed: u64,
        cx: &mut Ctx,
    ) {
        // Named after the file it goes to.
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|s| !s.is_empty())
            .unwrap_or(&self.name)
            .to_string();
        let preset = Preset::from_config(&name, running, Some(seed));
        cx.effect(Effect::SavePreset {
            path,
            preset,
            replace,
            replace_log,
        });
    }

    /// What the save reported; true when it worked (the preset is then the loaded one,
    /// watched at `path`).
    pub fn saved(
        &mut self,
        path: &Path,
        preset: Preset,
        result: Result<(), SaveError>,
        cx: &mut Ctx,
    ) -> bool {
        let shown = path.display().to_string();
        match result {
            Ok(()) => {
                cx.say(format!(
                    "saved preset {} (seed {}) to {shown}; watching it",
                    preset.name,
                    preset.seed.unwrap_or_default()
                ));
                self.loaded(&preset);
                self.path = Some(path.to_path_buf());
                self.own_save = Some(preset);
                true
            }
            Err(SaveError::Exists) => {
                cx.ask(Question::ReplacePresetFile(path.to_path_buf()));
                false
            }
            Err(SaveError::LogExists(log)) => {
                // Asked only once the preset file itself may be replaced.
                cx.ask(Question::ReplaceTuningLog {
                    preset: path.to_path_buf(),
                    log,
                    replace: true,
                });
                false
            }
            Err(SaveError::IsDirectory) => {
                cx.warn(format!(
                    "preset not saved: {shown} is a directory (type a file name, e.g. {shown}/mine.ron)"
                ));
                false
            }
            Err(e) => {
                cx.warn(format!("preset not saved: {shown}: {e} (nothing written)"));
                false
            }
        }
    }

    // ----- the preset picker ----------------------------------------------------------

    /// Lists the shipped presets and the `*.ron` files of `presets/` (and of the loaded
    /// preset file's folder) for the picker, the loaded one chosen.
    pub fn open_list(&self, cx: &mut Ctx) {
        cx.effect(Effect::ListPresets {
            dirs: super::workspace::folders(PRESET_DIR, self.path.as_deref()),
            current: self.path.clone(),
            shipped: self.path.is_none().then(|| self.name.clone()),
        });
    }
}

/// The values of `to` that differ from `from`, as `a 3, rho 0.3`.
pub fn changes(from: &Config, to: &Config) -> String {
    registry::differences(from, to)
        .into_iter()
        .map(|(p, _, new)| format!("{} {new}", p.name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Each value that differs between `from` and `to`, as `a 1 → 3`.
pub fn transitions(from: &Config, to: &Config) -> Vec<String> {
    registry::differences(from, to)
        .into_iter()
        .map(|(p, a, b)| format!("{} {a} → {b}", p.name))
        .collect()
}

//! The workbench side of the tuning log: every change the workbench applies to the colony
//! (a parameter, a variant key, a preset loaded or reloaded, a restart, a map edit) is
//! handed to the [`Recorder`] with the position in the run where it applied; `T` lists
//! the log, the chart marks its changes, and `P` saves it beside the preset, for
//! `antlab run --replay` to re-run headless (and the export writes it with the result).

use crate::colony::{Colony, Config};
use crate::experiment::output::{self, RunInputs};
use crate::grid::{Grid, Pos, Problem};
use crate::preset::Preset;
use crate::tui::action::Written;
use crate::tui::ctx::Ctx;
use crate::tui::effect::Effect;
use crate::tuning_log::{self, Position, PresetLabel, Recorder, TuningLog};
use std::path::{Path, PathBuf};

/// The tuning log of the session.
#[derive(Debug)]
pub struct Log {
    recorder: Recorder,
}

impl Log {
    /// The log of a workbench opened on `problem`.
    pub fn new(
        problem: &Problem,
        preset: &Preset,
        preset_path: Option<&Path>,
        config: &Config,
        seed: u64,
    ) -> Log {
        let label = PresetLabel {
            name: crate::preset::label(preset, preset_path),
            file: preset_path.map(Path::to_path_buf),
        };
        Log {
            recorder: Recorder::new(problem, label, config, seed),
        }
    }

    /// The recorder itself (every entry so far).
    pub fn recorder(&self) -> &Recorder {
        &self.recorder
    }

    /// The recorder, for a jump in the run to take the changes after its goal out of it.
    pub fn recorder_mut(&mut self) -> &mut Recorder {
        &mut self.recorder
    }

    /// A change taken out by a jump back, made again where it was made.
    pub fn put_back(&mut self, entry: crate::tuning_log::Entry) {
        self.recorder.put_back(entry);
    }

    /// The configuration changed from `old` (at `at`) to `new`; `what` is the message's
    /// subject ("a = 2", "variant aco3", "preset x reloaded").
    pub fn set(&mut self, at: Position, what: &str, old: &Config, new: &Config) {
        self.recorder.set(at, what, old, new);
    }

    /// The run restarted with `seed` at `at` of the run before.
    pub fn restart(&mut self, at: Position, seed: u64) {
        self.recorder.restart(at, seed);
    }

    /// The colony was rebuilt on the map as it is now (at `at` of the run before), or
    /// (`live`) the map was edited under the run.
    pub fn map(
        &mut self,
        at: Position,
        grid: &Grid,
        ends: (Pos, Pos),
        (name, path): (&str, Option<PathBuf>),
        live: bool,
    ) {
        self.recorder.map(at, grid, ends, name, path, live);
    }

    /// The log up to `at`, the preset named as results name it now.
    pub fn now(&self, at: Position, preset: PresetLabel) -> TuningLog {
        self.recorder.log(at, preset)
    }

    /// The iterations of this run's changes, for the chart's marks: those made after its
    /// first ant move (a change before it is part of how the run started).
    pub fn change_iterations(&self) -> Vec<usize> {
        self.recorder
            .this_run()
            .iter()
            .filter(|e| e.at.moves > 0)
            .map(|e| e.at.iteration)
            .collect()
    }

    /// The log as the rows of `T`'s list, oldest first.
    pub fn rows(&self) -> Vec<String> {
        let start = self.recorder.start();
        let mut rows = vec![format!(
            "start: {}, preset {}, seed {}",
            start.map.name, start.preset.name, start.seed
        )];
        for (i, e) in self.recorder.entries().iter().enumerate() {
            let restarted = if self.recorder.restarted(i) {
                " (the run restarted)"
            } else {
                ""
            };
            rows.push(format!("{}{restarted}", e.describe()));
        }
        rows
    }

    /// After the preset was saved to `preset`: the log `log` beside it (`my.ron` →
    /// `my.log.ron`).
    pub fn save_beside(preset: &Path, log: &TuningLog, cx: &mut Ctx) {
        let path = tuning_log::path_beside(preset);
        let dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map_or_else(|| Path::new(".").to_path_buf(), Path::to_path_buf);
        let name = path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        cx.effect(Effect::WriteFiles {
            dir,
            files: vec![(name, log.to_ron())],
            fresh: false,
            purpose: Written::TuningLog {
                changes: log.changes.len(),
            },
        });
    }

    /// The run's result as `antlab run --json` prints it (without the wall time), the map
    /// as the log knows it: what `antlab run --replay` prints for the saved log.
    pub fn result_json(&self, colony: &Colony, preset: &PresetLabel) -> String {
        let inputs = RunInputs {
            problem: self.recorder.problem(),
            preset_name: &preset.name,
            preset_file: preset.file.as_deref(),
            config: colony.config(),
        };
        let v = output::run_json(&colony.result(), colony.moves(), &inputs);
        format!(
            "{}\n",
            serde_json::to_string(&v).expect("JSON values always print")
        )
    }
}

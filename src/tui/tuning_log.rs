//! The workbench side of the tuning log: every change the workbench applies to the colony
//! (a parameter, a variant key, a preset loaded or reloaded, a restart, a map edit) is
//! handed to the [`Recorder`] with the position in the run where it applied; `T` lists
//! the log, the chart marks its changes, and `P` saves it beside the preset, for
//! `antlab run --replay` to re-run headless.

use super::app::App;
use super::effect::{Effect, Written};
use super::mode::PickerKind;
use crate::colony::Config;
use crate::experiment::output::{self, RunInputs};
use crate::grid::Problem;
use crate::preset::Preset;
use crate::tuning_log::{self, Position, PresetLabel, Recorder};
use std::path::Path;

/// The recorder a workbench opened on `problem` starts with.
pub(crate) fn recorder(
    problem: &Problem,
    preset: &Preset,
    preset_path: Option<&Path>,
    config: &Config,
    seed: u64,
) -> Recorder {
    let label = PresetLabel {
        name: crate::preset::label(preset, preset_path),
        file: preset_path.map(Path::to_path_buf),
    };
    Recorder::new(problem, label, config, seed)
}

impl App {
    /// Where the colony is in its run now.
    pub(crate) fn log_position(&self) -> Position {
        Position::of(&self.colony)
    }

    /// The configuration changed (from `before`, taken at its position) to the running
    /// one; `what` is the message's subject ("a = 2", "variant aco3", "preset x reloaded").
    pub(crate) fn log_config(&mut self, before: (Position, Config), what: &str) {
        let (at, old) = before;
        self.log.set(at, what, &old, self.colony.config());
    }

    /// The colony was rebuilt on the map as it is now (at `at` of the run before).
    pub(crate) fn log_map(&mut self, at: Position) {
        self.log.map(
            at,
            &self.map.grid,
            self.start,
            self.target,
            &self.map_name,
            self.map_path.clone(),
        );
    }

    /// The tuning log so far.
    pub fn tuning_log(&self) -> &Recorder {
        &self.log
    }

    /// How results name the preset now.
    fn preset_now(&self) -> PresetLabel {
        PresetLabel {
            name: self.preset_label(),
            file: self.preset_path.clone(),
        }
    }

    /// The log as `P` saves it: up to where the colony is now.
    pub fn tuning_log_now(&self) -> tuning_log::TuningLog {
        self.log.log(self.log_position(), self.preset_now())
    }

    /// The iterations of this run's changes, for the chart's marks: those made after its
    /// first ant move (a change before it is part of how the run started).
    pub fn change_iterations(&self) -> Vec<usize> {
        self.log
            .this_run()
            .iter()
            .filter(|e| e.at.moves > 0)
            .map(|e| e.at.iteration)
            .collect()
    }

    /// `T`: the log as a list, the newest change chosen.
    pub(crate) fn open_tuning_log(&mut self) {
        let start = self.log.start();
        let mut rows = vec![format!(
            "start: {}, preset {}, seed {}",
            start.map.name, start.preset.name, start.seed
        )];
        for (i, e) in self.log.entries().iter().enumerate() {
            let restarted = if self.log.restarted(i) {
                " (the run restarted)"
            } else {
                ""
            };
            rows.push(format!("{}{restarted}", e.describe()));
        }
        let last = rows.len() - 1;
        self.open_picker(PickerKind::TuningLog(rows), last);
    }

    /// After the preset was saved to `preset`: the log beside it (`my.ron` → `my.log.ron`).
    pub(crate) fn save_tuning_log_beside(&mut self, preset: &Path) {
        let path = tuning_log::path_beside(preset);
        let log = self.tuning_log_now();
        let dir = path
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map_or_else(|| Path::new(".").to_path_buf(), Path::to_path_buf);
        let name = path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        self.effect(Effect::WriteFiles {
            dir,
            files: vec![(name, log.to_ron())],
            fresh: false,
            purpose: Written::TuningLog {
                changes: log.changes.len(),
            },
        });
    }

    /// The run's result as `antlab run --json` prints it (without the wall time), the map
    /// as the tuning log knows it: what `antlab run --replay` prints for the saved log.
    pub fn result_json(&self) -> String {
        let label = self.preset_label();
        let inputs = RunInputs {
            problem: self.log.problem(),
            preset_name: &label,
            preset_file: self.preset_path.as_deref(),
            config: self.colony.config(),
        };
        let v = output::run_json(&self.colony.result(), self.colony.moves(), &inputs);
        format!(
            "{}\n",
            serde_json::to_string(&v).expect("JSON values always print")
        )
    }

    /// What a file write reported.
    pub(crate) fn files_written(
        &mut self,
        purpose: Written,
        result: Result<Vec<std::path::PathBuf>, String>,
    ) {
        match (purpose, result) {
            (Written::TuningLog { changes }, Ok(paths)) => {
                let shown = paths
                    .first()
                    .map_or(String::new(), |p| p.display().to_string());
                let preset = self.preset_label();
                self.ui.say(format!(
                    "saved preset {preset} and its tuning log {shown} ({changes} change{}); antlab run --replay {shown} re-runs it",
                    if changes == 1 { "" } else { "s" }
                ));
            }
            (Written::TuningLog { .. }, Err(e)) => self
                .ui
                .warn(format!("the preset was saved, but not its tuning log: {e}")),
            (Written::Export, Ok(paths)) => self.exported(&paths),
            (Written::Export, Err(e)) => self.ui.warn(format!("nothing exported: {e}")),
        }
    }
}

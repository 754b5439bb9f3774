//! Export from the workbench (`X`): the frame as text (as `antlab render` prints it) and as
//! an SVG figure (as `antlab render --svg` draws it), the run's per-iteration statistics as
//! CSV, and its result as the JSON `antlab run --json` prints (without the wall time; what
//! `antlab run --replay` prints for the same run), and the tuning log that led there (what
//! `antlab run --replay` runs). Into one folder, the file names saying map, preset, seed
//! and iteration; the writing is an effect, `update` only prepares it.

use super::app::App;
use super::effect::{Effect, Written, common_stem};
use super::export;
use super::mode::Mode;
use super::svg::{self, Figure};
use crate::experiment::output;
use std::path::{Path, PathBuf};

/// The folder exports go to unless `--export-dir` says otherwise (beside the working
/// directory).
pub const EXPORT_DIR: &str = "antlab-export";

/// `name` with everything but letters, digits, `.`, `_` and `-` made `-`.
fn file_part(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '-'
            }
        })
        .collect();
    let s = s.trim_matches('-').to_string();
    if s.is_empty() { "unnamed".into() } else { s }
}

/// A file's stem, else the name itself.
fn stem(name: &str, path: Option<&Path>) -> String {
    path.and_then(|p| p.file_stem())
        .map_or_else(|| name.to_string(), |s| s.to_string_lossy().into_owned())
}

impl App {
    /// Exports go to `dir` from now on.
    pub fn set_export_dir(&mut self, dir: PathBuf) {
        self.export_dir = dir;
    }

    pub fn export_dir(&self) -> &Path {
        &self.export_dir
    }

    /// `MAP-PRESET-seedN-kK`: what the exported files are called (before the extension).
    pub fn export_stem(&self) -> String {
        let map = stem(&self.map_name, self.map_path.as_deref());
        let preset = stem(&self.preset_name, self.preset_path.as_deref());
        format!(
            "{}-{}-seed{}-k{}",
            file_part(&map),
            file_part(&preset),
            self.colony.seed(),
            self.colony.iterations_done()
        )
    }

    /// `X`: the five files of the current state (from a list, of the workbench behind it).
    pub(crate) fn export(&mut self) {
        // From a list (the tuning log, messages…): the workbench behind it is exported.
        if matches!(self.ui.mode, Mode::Picker { .. }) {
            self.close_popup();
        }
        self.sync();
        let (w, h) = self.ui.size;
        let frame = export::to_text(&export::printed(self, w, h));
        let o = &self.ui.overlays;
        let figure = Figure {
            heat: o.heat,
            best: o.best,
            iteration_best: o.iteration_best,
            baselines: o.baseline.into_iter().collect(),
        };
        let stem = self.export_stem();
        let files = vec![
            (format!("{stem}.txt"), frame),
            (format!("{stem}.svg"), svg::figure(self, &figure)),
            (
                format!("{stem}.csv"),
                output::iterations_csv(self.colony.stats()),
            ),
            (format!("{stem}.json"), self.result_json()),
            // What led here, for `antlab run --replay` to run again.
            (format!("{stem}.log.ron"), self.tuning_log_now().to_ron()),
        ];
        self.effect(Effect::WriteFiles {
            dir: self.export_dir.clone(),
            files,
            fresh: true,
            purpose: Written::Export,
        });
    }

    /// What the export wrote: where, on the status line (short enough for 80 columns).
    pub(crate) fn exported(&mut self, paths: &[PathBuf]) {
        let Some(first) = paths.first() else {
            self.ui.warn("nothing exported: no files");
            return;
        };
        let dir = first.parent().unwrap_or(Path::new("."));
        let names: Vec<String> = paths
            .iter()
            .filter_map(|p| Some(p.file_name()?.to_string_lossy().into_owned()))
            .collect();
        // The stem the files share (as the export named them) and what follows it in each
        // name: `log.ron` for the log, not `ron`.
        let files = match common_stem(names.iter().map(String::as_str)) {
            Some(at) => {
                let ends: Vec<&str> = names.iter().map(|n| &n[at + 1..]).collect();
                format!("{}.{{{}}}", &names[0][..at], ends.join(","))
            }
            None => names.join(", "),
        };
        self.ui
            .say(format!("exported {files} to {}", dir.join("").display()));
    }
}

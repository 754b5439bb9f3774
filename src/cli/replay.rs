//! `antlab run --replay LOG`: a workbench tuning log re-run headless (SPEC 7), printed
//! like `antlab run` — the JSON without the wall time, so that it is byte for byte what
//! the workbench exported for the same run.

use super::{CliResult, bad, emit};
use antlab::experiment::output::{self, RunInputs};
use antlab::tuning_log::{self, TuningLog};
use std::path::Path;
use std::time::Instant;

pub fn run(path: &Path, json: bool, finish: bool) -> CliResult {
    let file = TuningLog::load(path).map_err(bad)?;
    let clock = Instant::now();
    let mut r = tuning_log::replay(&file, path.parent()).map_err(bad)?;
    if finish {
        r.colony.step(antlab::colony::Grain::Run);
    }
    let seconds = clock.elapsed().as_secs_f64();
    let result = r.colony.result();
    let inputs = RunInputs {
        problem: &r.problem,
        preset_name: &r.preset.name,
        preset_file: r.preset.file.as_deref(),
        config: r.colony.config(),
    };
    if json {
        let v = output::run_json(&result, r.colony.moves(), &inputs);
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        let what = format!(
            "replay of {} ({} changes): {}, preset {}, seed {}",
            path.display(),
            file.log.changes.len(),
            r.problem.describe(),
            r.preset.name,
            r.colony.seed()
        );
        emit(&super::summary::summary(
            &what,
            &result,
            seconds,
            r.colony.moves(),
        ))
    }
}

//! `antlab run` (SPEC 7): one colony run, as a readable summary or one JSON object.

use super::common::ColonyArgs;
use super::summary::summary;
use super::{CliResult, emit};
use antlab::experiment::output;
use clap::Args;
use std::time::Instant;

#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  antlab run --map maps/paper20.txt\n  antlab run --map maps/paper20.txt --preset aco --seed 7 --json\n  antlab run --map arena.map --start 11,1 --target 12,3 --set ants=20 --set a=2"
)]
pub struct RunArgs {
    #[command(flatten)]
    pub colony: ColonyArgs,
    /// Print one JSON object (SPEC 7) instead of the summary
    #[arg(long)]
    pub json: bool,
    /// Re-run a workbench tuning log (saved by `P` beside the preset): its map, seed and
    /// starting values, each change at the move where it applied, to where the log ends
    #[arg(long, value_name = "LOG", conflicts_with_all = ["map", "scen", "start", "target", "preset", "seed", "set"])]
    pub replay: Option<std::path::PathBuf>,
    /// With --replay: go on to the end of the run after the log's last position
    #[arg(long, requires = "replay")]
    pub finish: bool,
}

pub fn run(args: RunArgs) -> CliResult {
    if let Some(log) = &args.replay {
        return super::replay::run(log, args.json, args.finish);
    }
    let setup = args.colony.load()?;
    let mut colony = setup.colony()?;
    let clock = Instant::now();
    let result = colony.run();
    let seconds = clock.elapsed().as_secs_f64();
    if args.json {
        let mut v = setup.with_inputs(|i| output::run_json(&result, colony.moves(), i));
        v["seconds"] = seconds.into();
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        emit(&summary(
            &setup.describe(),
            &result,
            seconds,
            colony.moves(),
        ))
    }
}

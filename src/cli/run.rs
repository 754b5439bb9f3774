//! `antlab run` (SPEC 7): one colony run, as a readable summary or one JSON object.

use super::common::ColonyArgs;
use super::{CliResult, emit};
use antlab::colony::RunResult;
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

fn fmt_len(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.4}"))
}

/// The readable report of one run.
pub fn summary(what: &str, r: &RunResult, seconds: f64, moves: u64) -> String {
    let mut out = format!("run: {what}\n");
    let k = r.iterations.len();
    if r.found {
        out += &format!(
            "best length  {:.6}   turns {}   converged at iteration {} of {k}\n",
            r.best_length.unwrap_or(f64::NAN),
            r.turns.unwrap_or(0),
            r.convergence_iteration.unwrap_or(0)
        );
    } else {
        out += &format!("no path found in {k} iterations\n");
    }
    let rate = if seconds > 0.0 {
        moves as f64 / seconds
    } else {
        0.0
    };
    out += &format!(
        "time         {:.2} ms   ({moves} ant moves, {:.1} M moves/s)\n",
        seconds * 1e3,
        rate / 1e6
    );
    if r.found {
        let cells: Vec<String> = r.path.iter().map(|p| p.to_string()).collect();
        out += &format!("path         {}\n", cells.join(" "));
    }
    out += "\n    k      best      mean  succeeded  dead     q0\n";
    // Every iteration up to 10, then every tenth of the run, and the last.
    let step = (k / 10).max(1);
    for (i, it) in r.iterations.iter().enumerate() {
        if i < 10 || (i + 1) % step == 0 || i + 1 == k {
            out += &format!(
                "{:>5} {:>9} {:>9} {:>10} {:>5} {:>6.3}\n",
                it.k,
                fmt_len(it.best),
                fmt_len(it.mean),
                it.succeeded,
                it.dead,
                it.q0
            );
        }
    }
    out
}

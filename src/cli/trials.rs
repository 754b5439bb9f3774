//! `antlab trials` (SPEC 7): N independent colony runs (seeds seed, seed+1, …) summarised
//! as one row of Tables 4–9, as a table or one JSON object.

use super::common::{ColonyArgs, GuidedArgs, check_runs};
use super::shard::{Source, campaign};
use super::{CliResult, bad, emit};
use antlab::experiment::{output, table, trials};
use clap::Args;

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab trials --map maps/paper20.txt --runs 20\n  \
antlab trials --map maps/paper20.txt --preset aco2 --runs 10 --seed 5 --json\n  \
antlab trials --map ../shared/maps-found/rps_test1_20x20.txt --start 0,0 --target 19,19 --runs 20\n\n\
Runs go in parallel on every core; the numbers do not depend on how many. Ctrl-C stops \
after the runs in progress and reports those that finished.")]
pub struct TrialsArgs {
    #[command(flatten)]
    pub colony: ColonyArgs,
    /// Number of runs
    #[arg(long, short = 'n', value_name = "N", default_value_t = 20)]
    pub runs: usize,
    /// Print one JSON object (SPEC 7) instead of the table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub guided: GuidedArgs,
    #[command(flatten)]
    pub shard: super::shard::ShardArg,
}

pub fn run(args: TrialsArgs) -> CliResult {
    let source = Source::Here(args.shard.shard);
    run_with(args, &source)
}

/// `trials` with its runs from `source` (here, or merged shards).
pub fn run_with(args: TrialsArgs, source: &Source<'_>) -> CliResult {
    check_runs(args.runs)?;
    let setup = args.colony.load()?;
    let done = campaign("trials", source, args.runs, |c| {
        let (p, config) = (&setup.problem, &setup.config);
        trials::trials_with(p, config, setup.seed, args.runs, &mut |a, k| c.run(a, k)).map_err(bad)
    })?;
    let Some(mut t) = done else { return Ok(()) };
    if let Some(budget) = args.guided.budget(&setup.problem) {
        t.add_guided(&setup.problem, &budget);
    }
    if args.json {
        let mut v = output::trials_json(&t);
        setup.provenance(&mut v);
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        emit(&table::trials_table(&setup.describe(), &t))
    }
}

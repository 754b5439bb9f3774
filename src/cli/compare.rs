//! `antlab compare` (SPEC 7): every baseline once and a set of colony presets N times each
//! on one map, in one table like the paper's Tables 2 and 4, or as JSON.

use super::common::{GuidedArgs, MapArgs, check_runs, contenders};
use super::shard::{Source, campaign};
use super::{CliResult, bad, emit};
use antlab::experiment::Keep;
use antlab::experiment::compare::compare_with;
use antlab::experiment::{output, table};
use clap::Args;

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab compare --map maps/paper20.txt --runs 20\n  \
antlab compare --map maps/paper20.txt --presets msaaco,table3,my.ron --runs 10 --json\n  \
antlab compare --map ../shared/maps-found/rps_test1_20x20.txt --start 0,0 --target 19,19\n  \
antlab compare --map maps/paper20.txt --presets msaaco,my.ron --reference msaaco --runs 20\n\n\
The baselines use the diagonal rule of the first preset (after --set); gaps are measured \
from the A* length and from fewest-turns' turns under that rule.")]
pub struct CompareArgs {
    #[command(flatten)]
    pub map: MapArgs,
    /// Colony presets to compare, comma-separated: files or shipped names
    #[arg(
        long,
        value_name = "A,B,...",
        value_delimiter = ',',
        default_value = "aco,aco1,aco2,aco3,msaaco"
    )]
    pub presets: Vec<String>,
    /// Runs per preset
    #[arg(long, short = 'n', value_name = "N", default_value_t = 20)]
    pub runs: usize,
    /// First seed (each preset runs seeds seed, seed+1, ...)
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Pair every other colony row with this preset seed by seed: wins/losses/ties and a
    /// two-sided Wilcoxon signed-rank p for length, turns and convergence iteration (added
    /// as the first colony row when it is not among --presets)
    #[arg(long, value_name = "FILE|NAME")]
    pub reference: Option<String>,
    /// Override a field in every preset, e.g. --set ants=20 (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Print one JSON object instead of the table
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub guided: GuidedArgs,
    #[command(flatten)]
    pub shard: super::shard::ShardArg,
}

pub fn run(args: CompareArgs) -> CliResult {
    let source = Source::Here(args.shard.shard);
    run_with(args, &source)
}

/// `compare` with its runs from `source` (here, or merged shards).
pub fn run_with(args: CompareArgs, source: &Source<'_>) -> CliResult {
    check_runs(args.runs)?;
    let (contenders, reference, rule) =
        contenders(&args.presets, args.reference.as_deref(), &args.set)?;
    let problem = args.map.load(rule)?;
    let total = contenders.len() * args.runs;
    let done = campaign("compare", source, total, |c| {
        let seeds = (args.seed, args.runs);
        compare_with(
            &problem,
            &contenders,
            rule,
            seeds,
            Keep::default(),
            &mut |a, k| c.run(a, k),
        )
        .map_err(bad)
    })?;
    let Some(mut c) = done else { return Ok(()) };
    if let Some(i) = reference {
        c.pair_against(i).map_err(bad)?;
    }
    if let Some(budget) = args.guided.budget(&problem) {
        c.add_guided(&problem, &budget);
    }
    if args.json {
        let mut v = output::compare_json(&c);
        v["map"] = output::map_json(&problem);
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        emit(&table::compare_table(&problem.describe(), &c))
    }
}

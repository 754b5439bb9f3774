//! `antlab sweep` (SPEC 7): section 3.6's sensitivity study of one parameter, as a table
//! and a text plot, or JSON; optionally CSV and an SVG chart (Figs. 7–11's three panels).

use super::common::{ColonyArgs, check_output_file, check_runs};
use super::shard::{Source, campaign};
use super::{CliResult, bad, emit};
use antlab::experiment::sweep::{SweepSpec, sweep_with};
use antlab::experiment::{output, plot, table};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab sweep --map maps/paper20.txt --param a --from 1 --to 9 --step 1 --runs 10\n  \
antlab sweep --map maps/paper20.txt --param rho --from 0.1 --to 0.9 --step 0.1 --csv rho.csv --svg rho.svg\n  \
antlab sweep --map maps/paper20.txt --param ants --from 10 --to 60 --step 10 --json\n\n\
Every value runs with the same seeds (seed, seed+1, ...), so rows differ only by the \
parameter. Values go from --from to --to inclusive; the last one is never past --to. \
Every value is checked before anything runs.")]
pub struct SweepArgs {
    #[command(flatten)]
    pub colony: ColonyArgs,
    #[arg(long, value_name = "NAME", help = format!(
        "The parameter to vary: {}",
        antlab::experiment::sweep::numeric_params().join(", ")
    ))]
    pub param: String,
    /// First value
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub from: f64,
    /// Last value (inclusive)
    #[arg(long, value_name = "Y", allow_negative_numbers = true)]
    pub to: f64,
    /// Step between values
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub step: f64,
    /// Runs per value
    #[arg(long, short = 'n', value_name = "N", default_value_t = 10)]
    pub runs: usize,
    /// Also write the rows as CSV to FILE
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Also write an SVG chart (three panels: length, turns, convergence) to FILE
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Print one JSON object instead of the table and plot
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub shard: super::shard::ShardArg,
}

pub fn run(args: SweepArgs) -> CliResult {
    let source = Source::Here(args.shard.shard);
    run_with(args, &source)
}

/// `sweep` with its runs from `source` (here, or merged shards).
pub fn run_with(args: SweepArgs, source: &Source<'_>) -> CliResult {
    check_runs(args.runs)?;
    for (flag, path) in [("--csv", &args.csv), ("--svg", &args.svg)] {
        if let Some(path) = path {
            check_output_file(flag, path)?;
        }
    }
    let setup = args.colony.load()?;
    let spec = SweepSpec {
        param: args.param.clone(),
        from: args.from,
        to: args.to,
        step: args.step,
    };
    // Fail on a bad parameter or value before any run starts.
    let values = spec.configs(&setup.config).map_err(bad)?.len();
    let done = campaign("sweep", source, values * args.runs, |c| {
        let (p, config) = (&setup.problem, &setup.config);
        sweep_with(p, config, &spec, setup.seed, args.runs, &mut |a, k| {
            c.run(a, k)
        })
        .map_err(bad)
    })?;
    let Some(s) = done else { return Ok(()) };
    if let Some(path) = &args.csv {
        write(path, "--csv", &output::sweep_csv(&s))?;
    }
    if let Some(path) = &args.svg {
        let title = format!(
            "{}: sweep of {} ({}, {} runs per value)",
            setup.problem.name(),
            s.param,
            setup.preset_label(),
            s.runs
        );
        write(path, "--svg", &plot::svg(&s, &title))?;
    }
    if args.json {
        let mut v = output::sweep_json(&s);
        setup.provenance(&mut v);
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        emit(&format!(
            "{}\n{}",
            table::sweep_table(&setup.describe(), &s),
            plot::text_plot(&s)
        ))
    }
}

fn write(path: &Path, flag: &str, text: &str) -> CliResult {
    antlab::fsio::write_atomic(path, text.as_bytes())
        .map_err(|e| bad(format!("{flag} {}: {e}", path.display())))
}

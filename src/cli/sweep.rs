//! `antlab sweep` (SPEC 7): section 3.6's sensitivity study of one parameter, as a table
//! and a text plot, or JSON; optionally CSV and an SVG chart (Figs. 7–11's three panels).
//! With two `--param` (or a switch or option as the axis, or several `--maps`), the
//! landscape: every pair of values × the same seeds, a table, CSV, JSON and one heat map
//! per metric.

use super::common::{ColonyArgs, MapsArgs, check_output_dir, check_output_file, check_runs};
use super::shard::{Source, campaign};
use super::{CliResult, bad, emit};
use antlab::experiment::landscape::output::{
    heatmap, landscape_csv, landscape_json, landscape_table,
};
use antlab::experiment::landscape::{self, Axis, LandscapeSpec, Metric, landscape_with};
use antlab::experiment::sweep::{SweepSpec, configs_of, sweep_values_with};
use antlab::experiment::{Problem, output, plot, table};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab sweep --map maps/paper20.txt --param a --from 1 --to 9 --step 1 --runs 10\n  \
antlab sweep --map maps/paper20.txt --param rho=0.1:0.9:0.1 --csv rho.csv --svg rho.svg\n  \
antlab sweep --map maps/paper30.txt --param a=0:4:1 --param rho=0.1:0.9:0.2 --heatmaps out/\n  \
antlab sweep --maps maps/u-trap.txt maps/maze.txt --param dead_end --param guidance_reference --json\n\n\
--param NAME=FROM:TO:STEP steps a number (NAME=FROM:TO: by the registry's step for it); \
NAME=V1,V2,... lists values (numbers, true/false, option names); NAME alone takes every value \
of a switch or an option, or 7 values across a number's tuning range. One numeric --param on \
one map is the classic sweep (table, text plot, --csv, --svg); two --param, a switch or \
option, or several --maps give the landscape: every pair of values, each cell with success, \
mean ± std of the gap above A*, turns, convergence and ant moves per run, per map and pooled; \
--heatmaps DIR writes one SVG per metric (the best cell starred, the base preset's cell \
outlined). A pair the registry forbids (w_hmin > w_hmax) is shown, not run. Every cell runs \
with the same seeds (seed, seed+1, ...), so cells differ only by their values; every value is \
checked before anything runs.")]
pub struct SweepArgs {
    #[command(flatten)]
    pub colony: ColonyArgs,
    /// Several maps for a landscape (instead of --map); `F.scen:N` is problem N of a
    /// MovingAI scenario
    #[arg(long, value_name = "FILE", num_args = 1.., conflicts_with_all = ["map", "scen"])]
    pub maps: Vec<PathBuf>,
    #[arg(long, value_name = "NAME[=FROM:TO:STEP|=V1,V2,...]", help = format!(
        "The parameter to vary, once or twice (a grid); one of: {}",
        antlab::colony::registry::NAMES.join(", ")
    ))]
    pub param: Vec<String>,
    /// First value (with one --param NAME)
    #[arg(long, value_name = "X", allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Last value, inclusive (with one --param NAME)
    #[arg(long, value_name = "Y", allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Step between values (with one --param NAME)
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Runs per value (per cell and map in a landscape)
    #[arg(long, short = 'n', value_name = "N", default_value_t = 10)]
    pub runs: usize,
    /// Also write the rows (a landscape: one per cell and map) as CSV to FILE
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Also write an SVG chart (three panels: length, turns, convergence) to FILE
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// A landscape: write one heat map per metric (success, gap, turns, convergence, cost)
    /// as DIR/METRIC.svg
    #[arg(long, value_name = "DIR")]
    pub heatmaps: Option<PathBuf>,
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

/// What the flags ask for.
enum Plan {
    /// One number on one map, from `--from/--to/--step` or one `--param` axis.
    Classic {
        param: String,
        values: Vec<f64>,
    },
    Landscape(Vec<Axis>),
}

fn plan(args: &SweepArgs) -> anyhow::Result<Plan> {
    let old = [args.from, args.to, args.step];
    if old.iter().any(Option::is_some) {
        let [Some(from), Some(to), Some(step)] = old else {
            return Err(bad("--from, --to and --step go together"));
        };
        if args.heatmaps.is_some() {
            return Err(bad(
                "--heatmaps draws a landscape: write --param NAME=FROM:TO:STEP; --from/--to/--step make a one-parameter sweep, drawn with --svg FILE",
            ));
        }
        let [param] = args.param.as_slice() else {
            return Err(bad(
                "--from/--to/--step need exactly one --param NAME (or write --param NAME=FROM:TO:STEP)",
            ));
        };
        if param.contains('=') {
            return Err(bad(format!(
                "--param {param}: give the values either after = or with --from/--to/--step"
            )));
        }
        let spec = SweepSpec {
            param: param.clone(),
            from,
            to,
            step,
        };
        return Ok(Plan::Classic {
            param: param.clone(),
            values: spec.values().map_err(bad)?,
        });
    }
    match args.param.len() {
        0 => return Err(bad("--param: name a parameter to vary (see --help)")),
        1 | 2 => {}
        n => return Err(bad(format!("--param: at most two (a grid), not {n}"))),
    }
    let axes = args
        .param
        .iter()
        .map(|p| Axis::parse(p).map_err(bad))
        .collect::<anyhow::Result<Vec<Axis>>>()?;
    let one_map = args.maps.len() <= 1;
    if let ([axis], true, None) = (axes.as_slice(), one_map, &args.heatmaps)
        && let Some(values) = axis.numbers()
    {
        return Ok(Plan::Classic {
            param: axis.name().to_string(),
            values,
        });
    }
    if args.svg.is_some() {
        return Err(bad(
            "--svg draws a one-parameter sweep; a landscape writes one heat map per metric: use --heatmaps DIR",
        ));
    }
    Ok(Plan::Landscape(axes))
}

/// `sweep` with its runs from `source` (here, or merged shards).
pub fn run_with(args: SweepArgs, source: &Source<'_>) -> CliResult {
    check_runs(args.runs)?;
    for (flag, path) in [("--csv", &args.csv), ("--svg", &args.svg)] {
        if let Some(path) = path {
            check_output_file(flag, path)?;
        }
    }
    if let Some(dir) = &args.heatmaps {
        check_output_dir("--heatmaps", dir)?;
    }
    let plan = plan(&args)?;
    let setup = args.colony.load()?;
    let (param, values) = match plan {
        Plan::Landscape(axes) => return run_landscape(&args, source, axes),
        Plan::Classic { param, values } => (param, values),
    };
    let problem = match args.maps.as_slice() {
        [] => setup.problem.clone(),
        files => maps(&args, files)?.remove(0),
    };
    // Fail on a bad parameter or value before any run starts.
    let count = configs_of(&param, &values, &setup.config)
        .map_err(bad)?
        .len();
    let done = campaign("sweep", source, count * args.runs, |c| {
        let mut run = |a: &[antlab::experiment::Arm<'_>], k| c.run(a, k);
        sweep_values_with(
            &problem,
            &setup.config,
            &param,
            &values,
            setup.seed,
            args.runs,
            &mut run,
        )
        .map_err(bad)
    })?;
    let Some(s) = done else { return Ok(()) };
    if let Some(path) = &args.csv {
        write(path, "--csv", &output::sweep_csv(&s))?;
    }
    if let Some(path) = &args.svg {
        let title = format!(
            "{}: sweep of {} ({}, {} runs per value)",
            problem.name(),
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
        let what = format!(
            "{}, preset {}, seed {}",
            problem.describe(),
            setup.preset_label(),
            setup.seed
        );
        emit(&format!(
            "{}\n{}",
            table::sweep_table(&what, &s),
            plot::text_plot(&s)
        ))
    }
}

/// `--maps` loaded with `--start`/`--target` as for every map.
fn maps(args: &SweepArgs, files: &[PathBuf]) -> anyhow::Result<Vec<Problem>> {
    let (_, _, config) = super::common::load_config(&args.colony.preset, &args.colony.set)?;
    MapsArgs {
        maps: files.to_vec(),
        start: args.colony.map.start,
        target: args.colony.map.target,
    }
    .load(config.params.diagonal)
}

fn run_landscape(args: &SweepArgs, source: &Source<'_>, axes: Vec<Axis>) -> CliResult {
    let setup = args.colony.load()?;
    let problems = match args.maps.as_slice() {
        [] => vec![setup.problem.clone()],
        files => maps(args, files)?,
    };
    let spec = LandscapeSpec {
        axes,
        runs: args.runs,
        seed: setup.seed,
    };
    // Every cell is checked (and the output folder made) before any run starts.
    let total = landscape::jobs(&setup.config, &spec, problems.len()).map_err(bad)?;
    if let Some(dir) = &args.heatmaps
        && !matches!(source, Source::Here(Some(_)))
    {
        std::fs::create_dir_all(dir).map_err(|e| {
            let why = antlab::fsio::describe(&e);
            bad(format!("--heatmaps {}: {why}", dir.display()))
        })?;
    }
    let done = campaign("sweep", source, total, |c| {
        landscape_with(&problems, &setup.config, &spec, &mut |a, k| c.run(a, k)).map_err(bad)
    })?;
    let Some(l) = done else { return Ok(()) };
    let names: Vec<&str> = l.axes.iter().map(|a| a.name()).collect();
    let map_names = if problems.len() == 1 {
        problems[0].name().to_string()
    } else {
        format!("{} maps", problems.len())
    };
    if let Some(path) = &args.csv {
        write(path, "--csv", &landscape_csv(&l, true))?;
    }
    if let Some(dir) = &args.heatmaps {
        for metric in Metric::ALL {
            let title = format!(
                "{map_names}: {} over {} ({}, {} runs per cell)",
                metric.label(),
                names.join(" × "),
                setup.preset_label(),
                l.runs
            );
            let path = dir.join(format!("{}.svg", metric.name()));
            write(
                &path,
                "--heatmaps",
                &antlab::figure::heatmap::svg(&heatmap(&l, metric, &title)),
            )?;
        }
    }
    if args.json {
        let mut v = landscape_json(&l);
        setup.provenance(&mut v);
        if !args.maps.is_empty()
            && let Some(o) = v.as_object_mut()
        {
            o.shift_remove("map");
        }
        v["map_files"] = problems.iter().map(output::map_json).collect();
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        let what = match problems.as_slice() {
            [p] => format!("{}, preset {}", p.describe(), setup.preset_label()),
            _ => format!("{map_names}, preset {}", setup.preset_label()),
        };
        emit(&landscape_table(&what, &l))
    }
}

fn write(path: &Path, flag: &str, text: &str) -> CliResult {
    antlab::fsio::write_atomic(path, text.as_bytes())
        .map_err(|e| bad(format!("{flag} {}: {e}", path.display())))
}

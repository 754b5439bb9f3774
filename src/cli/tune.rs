//! `antlab tune`: automatic configuration by racing (F-race style) candidate parameter
//! sets over maps × seeds; writes the winner as a preset and the race log.

use super::common::{MapArgs, Progress, load_config};
use super::{CliResult, bad, emit, emit_err};
use antlab::experiment::tune::{DEFAULT_PARAMS, Objective, TuneSpec, evaluate, ranges_text, tune};
use antlab::experiment::{Control, output, table};
use antlab::grid::{Endpoints, Pos};
use antlab::preset::Preset;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
#[command(after_help = after_help())]
pub struct TuneArgs {
    /// Maps to tune on (each is one instance per round)
    #[arg(long, value_name = "FILE", num_args = 1.., required = true)]
    pub maps: Vec<PathBuf>,
    /// Start cell ROW,COL for every map (overrides S)
    #[arg(long, value_name = "R,C")]
    pub start: Option<Pos>,
    /// Target cell ROW,COL for every map (overrides T)
    #[arg(long, value_name = "R,C")]
    pub target: Option<Pos>,
    /// Total colony runs the race may spend
    #[arg(long, value_name = "N", default_value_t = 400)]
    pub budget: usize,
    /// Parameters to tune, comma-separated
    #[arg(long, value_name = "A,B,...", value_delimiter = ',', default_values_t = DEFAULT_PARAMS.iter().map(|s| s.to_string()).collect::<Vec<_>>())]
    pub params: Vec<String>,
    /// Base preset (candidate #0; the others change only --params)
    #[arg(long, short = 'p', value_name = "FILE|NAME", default_value = "msaaco")]
    pub preset: String,
    /// Override a base field, e.g. --set ants=20 (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Seed of the sampling and of the first round's colonies
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Number of candidates (default: budget / (10 × maps), 2 to 64)
    #[arg(long, value_name = "N")]
    pub candidates: Option<usize>,
    /// Where to write the winning preset (RON)
    #[arg(long, value_name = "FILE", default_value = "tuned.ron")]
    pub out: PathBuf,
    /// Write the race log to FILE instead of stderr
    #[arg(long, value_name = "FILE")]
    pub log: Option<PathBuf>,
    /// Print the race as one JSON object on stdout
    #[arg(long)]
    pub json: bool,
}

fn after_help() -> String {
    format!(
        "Examples:\n  \
antlab tune --maps maps/paper20.txt --budget 400\n  \
antlab tune --maps maps/paper20.txt ../shared/maps-found/rps_test1_20x20.txt --budget 400 --log race.txt\n  \
antlab tune --maps a.txt b.txt --params a,rho,beta,deposit --preset table3 --out mine.ron\n\n\
Candidates: the base preset plus random draws of --params from the parameter registry: \
switches and options among their values ({}), numbers from their tuning ranges ({}). A \
parameter that matters only under a switch that is off in a draw keeps the base value. \
Round r runs every survivor once per map with seed --seed + r - 1; from round 3 on a \
Friedman test (alpha = 0.05) with Conover's post-hoc drops candidates worse than the best. \
Objective: success rate, then mean length, mean turns, mean convergence iteration. \
A map without S or T uses --start/--target, else its top-left and bottom-right free cells \
(first and last free cell in reading order).",
        antlab::colony::registry::tunable()
            .filter(|p| !p.is_number())
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", "),
        ranges_text()
    )
}

pub fn run(args: TuneArgs) -> CliResult {
    let (base_preset, base_file, base) = load_config(&args.preset, &args.set)?;
    // A map without S or T gets them on its first and last free cells.
    let instances = args
        .maps
        .iter()
        .map(|f| {
            MapArgs {
                map: Some(f.clone()),
                start: args.start,
                target: args.target,
                ..MapArgs::default()
            }
            .load_with(base.params.diagonal, Endpoints::Place)
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let mut spec = TuneSpec::new(args.params.clone(), args.budget, args.seed);
    spec.candidates = args.candidates;
    if matches!(args.candidates, Some(n) if n < 2) {
        return Err(bad("--candidates: must be at least 2"));
    }
    let progress = Progress::new(args.budget, "tune");
    let race = progress
        .run(|control| tune(&instances, &base, &spec, control))
        .map_err(bad)?;
    let log = table::race_log(&race);
    match &args.log {
        Some(path) => antlab::fsio::write_atomic(path, log.as_bytes())
            .map_err(|e| bad(format!("--log {}: {e}", path.display())))?,
        None => emit_err(&log)?,
    }
    let winner = race.winner();
    let preset = Preset::from_config("tuned", &winner.config, None);
    preset
        .save(&args.out)
        .map_err(|e| bad(format!("--out {}: {e}", args.out.display())))?;
    let won = Objective::of(&winner.outcomes);
    // The base on exactly the winner's instances (extra runs when it was dropped early).
    let base_candidate = &race.candidates[0];
    let base_obj = if base_candidate.outcomes.len() == winner.outcomes.len() {
        Objective::of(&base_candidate.outcomes)
    } else {
        evaluate(&instances, &base, &race.seeds, Control::none()).map_err(bad)?
    };
    if args.json {
        let mut v = output::race_json(&race);
        v["out"] = args.out.display().to_string().into();
        v["base"] = serde_json::to_value(base_obj)?;
        v["base_preset"] = antlab::preset::label(&base_preset, base_file.as_deref()).into();
        v["maps"] = instances.iter().map(output::map_json).collect();
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        let show = |o: &Objective| {
            format!(
                "success {:.0}%, mean length {:.4}, mean turns {:.2}, mean convergence {:.2}",
                o.success_rate * 100.0,
                o.length,
                o.turns,
                o.convergence
            )
        };
        let values: Vec<String> = winner
            .values
            .iter()
            .map(|(p, v)| format!("{p}={v}"))
            .collect();
        emit(&format!(
            "tuned on {} over {} rounds ({} runs of {} budget); wrote {}\n\
             winner #{}: {}\n  winner on its {} runs: {}\n  base {} on the same: {}\n",
            race.instances.join(", "),
            race.rounds.len(),
            race.runs_used,
            race.budget,
            args.out.display(),
            winner.id,
            values.join(" "),
            won.runs,
            show(&won),
            antlab::preset::label(&base_preset, base_file.as_deref()),
            show(&base_obj)
        ))
    }
}

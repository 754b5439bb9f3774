//! `antlab ablate`: the path from one preset to another, one change at a time, each step
//! keeping the change that helps most (raced over the same seeds), with what each change
//! contributes to the objective.

use super::common::{MapsArgs, Progress, load_config};
use super::{CliResult, Interrupted, bad, emit};
use antlab::experiment::ablate::{self, AblateSpec};
use antlab::experiment::output;
use antlab::experiment::tune::TuneError;
use clap::Args;

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab ablate --from msaaco --to tuned.ron --maps maps/paper20.txt maps/u-trap.txt\n  \
antlab ablate --from msaaco --to presets/msaaco-robust.ron --maps a.txt b.txt --runs 20 --json\n\n\
A change is one parameter, switch or option set to --to's value; a parameter that matters only \
under a switch that is off moves with that switch. Each step races every possible change on \
the same runs (every map, colony seeds --seed, --seed + 1, ...; Friedman test) and keeps the \
best by mean objective (success rate, then mean length, mean turns, mean convergence). The \
table gives each step's objective and its contribution: the difference to the step before. \
A map without S or T uses --start/--target, else its top-left and bottom-right free cells.")]
pub struct AblateArgs {
    /// The preset to start from (file or shipped name)
    #[arg(long, value_name = "FILE|NAME", default_value = "msaaco")]
    pub from: String,
    /// The preset to walk to (file or shipped name)
    #[arg(long, value_name = "FILE|NAME", required = true)]
    pub to: String,
    #[command(flatten)]
    pub maps: MapsArgs,
    /// Set a field in both presets, e.g. --set ants=20 (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Runs per map of every step (colony seeds --seed, --seed + 1, ...)
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub runs: usize,
    /// First colony seed
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Instances (map runs) a change has before it can be dropped
    #[arg(long, value_name = "N", default_value_t = 5)]
    pub first_test: usize,
    /// Print the path as one JSON object
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: AblateArgs) -> CliResult {
    let (from_preset, from_file, from) = load_config(&args.from, &args.set)?;
    let (to_preset, to_file, to) = load_config(&args.to, &args.set)?;
    let from_label = antlab::preset::label(&from_preset, from_file.as_deref());
    let to_label = antlab::preset::label(&to_preset, to_file.as_deref());
    if args.first_test == 0 {
        return Err(bad("--first-test 0: must be at least 1"));
    }
    let instances = args.maps.load(from.params.diagonal)?;
    let spec = AblateSpec {
        runs: args.runs,
        seed: args.seed,
        first_test: args.first_test,
    };
    let differences = antlab::colony::registry::differences(&from, &to).len();
    let progress = Progress::new(differences * args.runs * instances.len(), "ablate");
    let a = progress
        .run(|control| ablate::ablate(&instances, &from, &to, spec, control))
        .map_err(|e| match e {
            TuneError::Stopped { .. } => {
                anyhow::Error::new(Interrupted("stopped; the ablation was not finished".into()))
            }
            other => bad(other),
        })?;
    if args.json {
        let mut v = ablate::json(&a, &from_label, &to_label);
        v["maps"] = instances.iter().map(output::map_json).collect();
        return emit(&format!("{}\n", serde_json::to_string(&v)?));
    }
    let names: Vec<&str> = instances.iter().map(|p| p.name()).collect();
    let mut out = format!(
        "ablation from {from_label} to {to_label} on {} map(s) ({}), {} run(s) per map and step \
         (colony seeds {}..{}), {} runs\n",
        instances.len(),
        names.join(", "),
        args.runs,
        args.seed,
        args.seed.wrapping_add(args.runs as u64 - 1),
        a.runs_used
    );
    out += &ablate::table(&a, &from_label, &to_label);
    out += "each step keeps, of the changes left, the one with the best mean objective (success \
rate, then mean length); Δ: its contribution against the step before, on the same runs. gap %: \
mean length of the found paths above A*; time/run: wall clock; moves/run: ant moves, counted\n";
    emit(&out)
}

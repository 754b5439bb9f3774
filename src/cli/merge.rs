//! `antlab merge PARTS…`: combines the partial JSON of `trials`, `sweep`, `compare` or
//! `report` run with `--shard I/N` into exactly what the command writes on one machine —
//! it runs the command again (its arguments are in the parts) with the runs read from the
//! parts instead of the colony. Run it from the folder the shards ran in: the parts name
//! maps and presets as the command line did (their content hashes are checked).

use super::shard::Source;
use super::{CliResult, bad};
use antlab::experiment::shard::{PART_FILE, Part, combine};
use antlab::fsio::SourceError;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
for i in 1 2 3; do antlab sweep --param a --from 1 --to 9 --step 1 --runs 30 --json --shard $i/3 > part$i.json; done\n  \
antlab merge part1.json part2.json part3.json > sweep.json\n\n\
Wall-clock fields (seconds_per_run, seconds) are the times the shards measured, averaged as \
usual; every other byte equals the single-machine output.")]
pub struct MergeArgs {
    /// The partial JSON files, one per shard (any order)
    #[arg(required = true, value_name = "PART")]
    pub parts: Vec<PathBuf>,
}

pub fn run(args: MergeArgs) -> CliResult {
    let mut parts = Vec::new();
    for path in &args.parts {
        let file = path.display().to_string();
        let text = antlab::fsio::read_text(path, PART_FILE).map_err(bad)?;
        let part: Part = serde_json::from_str(&text).map_err(|e| {
            // serde_json ends its message with the place, which the error names first.
            let text = e.to_string();
            let why = text.split(" at line ").next().unwrap_or_default();
            let message = format!("not a partial result of `--shard`: {why}");
            bad(SourceError::at(&file, e.line(), e.column(), message))
        })?;
        parts.push((file, part));
    }
    let merged = combine(parts).map_err(bad)?;
    let argv = std::iter::once("antlab".to_string()).chain(merged.args.iter().cloned());
    let cli = crate::Cli::parse_from_args(argv, clap::ColorChoice::Never).map_err(|e| {
        bad(format!(
            "the parts' command line does not parse: {}",
            e.kind()
        ))
    })?;
    let source = Source::Merged(&merged);
    match cli.command {
        Some(crate::Command::Trials(a)) => super::trials::run_with(a, &source),
        Some(crate::Command::Sweep(a)) => super::sweep::run_with(a, &source),
        Some(crate::Command::Compare(a)) => super::compare::run_with(a, &source),
        Some(crate::Command::Report(a)) => super::report::run_with(a, &source),
        _ => Err(bad(format!(
            "the parts come from `{}`, which has no shards",
            merged.command
        ))),
    }
}

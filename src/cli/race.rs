//! `antlab race RACE.jsonl`: what a finished or interrupted race file says — which
//! parameters matter for reaching the top tenth of the candidates, what each race drew and
//! kept, how the final elites did per map; with `--out DIR` the figures of iraceplot.
//! Reads the file only: nothing runs and the file is not changed.

use super::{CliResult, bad, emit};
use antlab::experiment::race_analysis::{self, figures};
use antlab::experiment::tune::file::RaceFileError;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab race tuned.race.jsonl\n  \
antlab race tuned.race.jsonl --out race-figures/\n  \
antlab race tuned.race.jsonl --json\n\n\
Importance is PED-ANOVA (Watanabe et al., IJCAI 2023): per parameter, the Pearson divergence \
between its values among the top 10 % of the candidates and among all of them (a parameter \
under a switch is counted only where the switch is on). A candidate's score: its success rate, \
then its mean length above the shortest path any candidate found on each map, over the runs it \
had. --out writes importance.svg, parallel.svg (the elites of each race), sampling.svg \
(sampling frequency per parameter and race), experiments.svg (candidates × runs) and \
elites.svg (box plots of the final elites per map).")]
pub struct RaceArgs {
    /// The race file written by `antlab tune` (its --race, default OUT.race.jsonl)
    #[arg(value_name = "RACE.jsonl")]
    pub file: PathBuf,
    /// Write the figures into DIR (created)
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print one JSON object instead of the report
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: RaceArgs) -> CliResult {
    if let Some(dir) = &args.out {
        super::common::check_output_dir("--out", dir)?;
    }
    let analysis = race_analysis::load(&args.file).map_err(|e| match e {
        RaceFileError::Bad(m) | RaceFileError::Io(m) => bad(m),
    })?;
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| {
            bad(format!(
                "--out {}: {}",
                dir.display(),
                antlab::fsio::describe(&e)
            ))
        })?;
        let figures: [(&str, String); 5] = [
            ("importance.svg", figures::importance_svg(&analysis)),
            ("parallel.svg", figures::parallel_svg(&analysis)),
            ("sampling.svg", figures::sampling_svg(&analysis)),
            ("experiments.svg", figures::experiments_svg(&analysis)),
            ("elites.svg", figures::elites_svg(&analysis)),
        ];
        for (name, svg) in figures {
            let path = dir.join(name);
            antlab::fsio::write_atomic(&path, svg.as_bytes())
                .map_err(|e| bad(format!("--out {}: {e}", path.display())))?;
        }
    }
    if args.json {
        let v = figures::race_json(&analysis);
        emit(&format!("{}\n", serde_json::to_string(&v)?))
    } else {
        emit(&figures::race_text(&analysis))
    }
}

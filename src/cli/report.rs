//! `antlab report`: the paper's experiment section for some maps, written into a folder —
//! `index.md`, SVG figures, and the CSV and JSON behind every table and figure — plus the
//! wall-clock figures in `timing.json`.

use super::common::{check_output_dir, check_runs, contenders};
use super::shard::{Source, campaign};
use super::{CliResult, bad, emit_err};
use antlab::experiment::report::{self, ReportSpec, job_count, paper_grids, paper_sensitivity};
use antlab::grid::{Endpoints, ProblemSpec};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
#[command(after_help = "Examples:\n  \
antlab report --maps maps/paper20.txt maps/paper30.txt --out report\n  \
antlab report --maps maps/paper20.txt --presets msaaco,tuned.ron --runs 30 --out tuned\n  \
antlab report --maps maps/*.txt --out big --shard 2/4 > part2.json   # then: antlab merge part*.json\n\n\
Per map: the Table 2/4 comparison (baselines once, every preset --runs times, paired tests \
against --reference), convergence curves and the best paths; then section 3.6's sensitivity \
study (a, w_hmax, w_hmin, q0_initial, rho over the paper's ranges, --sweep-runs runs per value) \
of --reference. The same command gives byte-identical files on any number of threads, except \
timing.json. Ctrl-C stops after the runs in progress and writes a partial report that says \
what is missing. A map without S and T gets them on its top-left and bottom-right free cells.")]
pub struct ReportArgs {
    /// Maps to report on (native text, MovingAI .map or 0/1 matrix)
    #[arg(long, required = true, num_args = 1.., value_name = "FILE")]
    pub maps: Vec<PathBuf>,
    /// Colony presets of the comparisons, comma-separated: files or shipped names
    #[arg(
        long,
        value_name = "A,B,...",
        value_delimiter = ',',
        default_value = "aco,aco1,aco2,aco3,msaaco"
    )]
    pub presets: Vec<String>,
    /// The preset the others are paired with, and the base of the sensitivity study (added
    /// as the first row of the comparisons when not among --presets)
    #[arg(long, value_name = "FILE|NAME", default_value = "msaaco")]
    pub reference: String,
    /// Runs per preset and map in the comparisons
    #[arg(long, short = 'n', value_name = "N", default_value_t = 20)]
    pub runs: usize,
    /// Runs per value in the sensitivity study (the paper used 10)
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub sweep_runs: usize,
    /// First seed (runs use seed, seed+1, ...)
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Override a field in every preset, e.g. --set iterations=50 (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// The folder to write the report into (created if needed)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    #[command(flatten)]
    pub shard: super::shard::ShardArg,
}

pub fn run(args: ReportArgs) -> CliResult {
    let source = Source::Here(args.shard.shard);
    run_with(args, &source)
}

/// A command-line word, quoted for a POSIX shell when it needs it.
fn shell_word(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=,+:@".contains(c))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// `report` with its runs from `source` (here, or merged shards).
pub fn run_with(args: ReportArgs, source: &Source<'_>) -> CliResult {
    check_runs(args.runs)?;
    // The folder is checked before the first run, not after the last.
    check_output_dir("--out", &args.out)?;
    if args.sweep_runs == 0 {
        return Err(bad("--sweep-runs 0: must be at least 1"));
    }
    let (contenders, reference, rule) =
        contenders(&args.presets, Some(&args.reference), &args.set)?;
    let reference = reference.unwrap_or(0);
    let maps = args
        .maps
        .iter()
        .map(|m| {
            ProblemSpec {
                map: Some(m.clone()),
                scen: None,
                scen_index: 0,
                start: None,
                target: None,
                diagonal: rule,
            }
            .load(Endpoints::Place)
            .map_err(bad)
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let mut words = vec!["antlab".to_string(), "report".into(), "--maps".into()];
    words.extend(args.maps.iter().map(|m| m.display().to_string()));
    let presets: Vec<&str> = args.presets.iter().map(|p| p.trim()).collect();
    words.extend([
        "--presets".into(),
        presets.join(","),
        "--reference".into(),
        args.reference.trim().into(),
        "--runs".into(),
        args.runs.to_string(),
        "--sweep-runs".into(),
        args.sweep_runs.to_string(),
        "--seed".into(),
        args.seed.to_string(),
    ]);
    for s in &args.set {
        words.extend(["--set".into(), s.clone()]);
    }
    words.extend(["--out".into(), args.out.display().to_string()]);
    let spec = ReportSpec {
        maps,
        contenders,
        reference,
        runs: args.runs,
        sweep_runs: args.sweep_runs,
        seed: args.seed,
        sensitivity: paper_sensitivity(),
        grids: paper_grids(),
        command: words
            .iter()
            .map(|w| shell_word(w))
            .collect::<Vec<_>>()
            .join(" "),
        sets: args.set.clone(),
    };
    let total = job_count(&spec);
    let clock = Instant::now();
    let done = campaign("report", source, total, |c| {
        report::run(spec, &mut |a, k| c.run(a, k)).map_err(bad)
    })?;
    let Some(report) = done else { return Ok(()) };
    let wall = clock.elapsed().as_secs_f64();
    std::fs::create_dir_all(&args.out).map_err(|e| {
        let why = antlab::fsio::describe(&e);
        bad(format!("--out {}: {why}", args.out.display()))
    })?;
    let mut files = report.files();
    let threads = rayon::current_num_threads();
    let timing = serde_json::to_string_pretty(&report.timing(threads, wall))? + "\n";
    files.push(("timing.json".into(), timing));
    for (name, text) in &files {
        let path = args.out.join(name);
        antlab::fsio::write_atomic(&path, text.as_bytes())
            .map_err(|e| bad(format!("--out {}: {e}", path.display())))?;
    }
    let (runs, planned) = report.runs();
    let missing = report.missing();
    emit_err(&format!(
        "antlab: report written to {} ({} files, {runs} of {planned} colony runs, {wall:.1} s on {threads} threads){}\n",
        args.out.join("index.md").display(),
        files.len(),
        if missing.is_empty() {
            String::new()
        } else {
            format!(
                "; PARTIAL: {} parts missing (listed in index.md)",
                missing.len()
            )
        }
    ))
}

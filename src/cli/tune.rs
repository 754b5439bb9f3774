//! `antlab tune`: iterated racing (irace's way) over the parameters, switches and options
//! of the registry; writes the winner as a preset, the race log, and a race file that
//! `--resume` continues after Ctrl-C or a crash. With `--holdout`, the winner and the base
//! are checked on maps the race never saw.

use super::common::{GuidedArgs, MapsArgs, Progress, check_output_file, load_config};
use super::{CliResult, Interrupted, bad, emit, emit_err};
use antlab::colony::Config;
use antlab::experiment::guided::{self, RowGuided};
use antlab::experiment::race_analysis::figures;
use antlab::experiment::stats::TrialStats;
use antlab::experiment::tune::check::{self, MapSet};
use antlab::experiment::tune::file::RaceFile;
use antlab::experiment::tune::{
    self, Bench, Goal, Plan, Space, TuneError, TuneSpec, Tuned, by_map, log, run_each, summarise,
};
use antlab::experiment::{Problem, output, seeds, table};
use antlab::preset::Preset;
use clap::Args;
use std::path::{Path, PathBuf};

/// Holdout and re-check runs use seeds from here on, which no race uses.
const FRESH_SEEDS: u64 = 1_000_000;

#[derive(Args, Debug)]
#[command(after_help = after_help())]
pub struct TuneArgs {
    #[command(flatten)]
    pub maps: MapsArgs,
    /// Total colony runs the races may spend
    #[arg(long, value_name = "N", default_value_t = 2000)]
    pub budget: usize,
    /// Parameters to tune, comma-separated (default: every tunable one)
    #[arg(long, value_name = "A,B,...", value_delimiter = ',')]
    pub params: Vec<String>,
    /// Base preset (candidate #0; fixes everything --params does not tune)
    #[arg(long, short = 'p', value_name = "FILE|NAME", default_value = "msaaco")]
    pub preset: String,
    /// Override a base field, e.g. --set ants=20 (repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Seed of the sampling; round r uses colony seed --seed + r
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Candidates per race, elites included (default: irace's number from the budget)
    #[arg(long, value_name = "N")]
    pub candidates: Option<usize>,
    /// Instances (map runs) a candidate has before it can be dropped (irace's firstTest)
    #[arg(long, value_name = "N", default_value_t = 5)]
    pub first_test: usize,
    /// Presets that enter the first race beside the base (only their --params values)
    #[arg(long, value_name = "FILE|NAME", num_args = 1..)]
    pub initial: Vec<String>,
    /// A run slower than this counts as one that found no path (wall clock: the results
    /// then depend on the machine)
    #[arg(long, value_name = "SECONDS")]
    pub max_seconds_per_run: Option<f64>,
    /// A run with more than this many times the base's ant moves on its map (the base's mean
    /// over its first rounds) counts as one that found no path; moves are counted, so results
    /// stay reproducible. Where the base's ants die early, the base is cheap and the limit tight
    #[arg(long, value_name = "FACTOR")]
    pub max_slowdown: Option<f64>,
    /// What the races optimise: `lexicographic` (success rate, then mean length, turns,
    /// convergence), `weighted:WG,WT,WC` (success rate, then WG·gap + WT·turns + WC·moves of
    /// each run, each over the base's mean on its map) or `pareto` (non-domination in gap,
    /// turns and moves; writes each non-dominated elite, at most 8, as OUT-1.ron, OUT-2.ron …
    /// and the front as OUT-front.svg)
    #[arg(long, value_name = "GOAL", default_value = "lexicographic", value_parser = Goal::parse)]
    pub objective: Goal,
    /// Maps the race never sees: the winner and the base are run there and compared
    #[arg(long, value_name = "FILE", num_args = 1..)]
    pub holdout: Vec<PathBuf>,
    /// Runs per map of the holdout check and of the re-check on the race's maps
    #[arg(long, value_name = "N", default_value_t = 20)]
    pub holdout_runs: usize,
    #[command(flatten)]
    pub guided: GuidedArgs,
    /// Where to write the winning preset (RON)
    #[arg(long, value_name = "FILE", default_value = "tuned.ron")]
    pub out: PathBuf,
    /// Write the race log to FILE instead of stderr
    #[arg(long, value_name = "FILE")]
    pub log: Option<PathBuf>,
    /// The race file (default: beside --out, named after it with .race.jsonl)
    #[arg(long, value_name = "FILE", conflicts_with = "resume")]
    pub race: Option<PathBuf>,
    /// Continue the race in FILE (same flags as the run that wrote it)
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Replace an existing --out file and race file (a new race, not --resume)
    #[arg(long)]
    pub force: bool,
    /// Print the tune as one JSON object on stdout
    #[arg(long)]
    pub json: bool,
    /// Test hook: stop before the first batch at or after N runs, as Ctrl-C would
    #[arg(long, value_name = "N", hide = true)]
    pub stop_after: Option<usize>,
}

fn after_help() -> String {
    format!(
        "Examples:\n  \
antlab tune --maps maps/paper20.txt maps/paper30.txt --budget 2000\n  \
antlab tune --maps a.txt b.txt c.txt --holdout d.txt e.txt --budget 6000 --log race.txt\n  \
antlab tune --maps a.txt --params dead_end,guidance_reference,a,rho --initial presets/table3.ron\n  \
antlab tune --maps a.txt b.txt --budget 6000 --resume tuned.race.jsonl   (after Ctrl-C)\n\n\
Iterated racing in the manner of irace. The space: every tunable registry entry ({}), or \
--params. Race 1: the base preset, the --initial presets and uniform draws; each later race: \
the elites of the last one and new candidates drawn around them (numbers from a normal that \
narrows every race, switches and options from probabilities that lean ever more to the \
elite's). A parameter that matters only under a switch that is off is not drawn. Round r runs \
every candidate once per map with colony seed --seed + r; a Friedman test with Conover's \
post-hoc drops candidates worse than the best; elites keep their results. A tenth of the \
budget goes to a final post-selection race among the elites. Objective (--objective): \
success rate, then mean length, mean turns, mean convergence iteration (lexicographic); or the \
weighted sum WG·gap + WT·turns + WC·moves, each over the base's mean on the map (weighted); or \
non-domination in gap, turns and moves, ending with up to 8 non-dominated elites written as \
OUT-1.ron … with OUT-front.svg (pareto); with --max-slowdown X a run making more \
than X times the base's ant moves on its map counts as a failure (so a much slower setting \
cannot win on a hair), with --max-seconds-per-run the same by the wall clock. Same inputs, same \
log and winner, on any number of threads (except with --max-seconds-per-run). Ctrl-C saves \
the race (exit 130); --resume continues it to the same end. A map without S or T uses --start/--target, else its top-left and bottom-right free cells \
(first and last free cell in reading order).",
        antlab::colony::registry::tunable()
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// `tuned.ron`, member `k` of a Pareto front → `tuned-k.ron`.
fn front_path(out: &Path, k: usize) -> PathBuf {
    let stem = out
        .file_stem()
        .map_or("tuned".into(), |s| s.to_string_lossy());
    let ext = out
        .extension()
        .map_or("ron".into(), |e| e.to_string_lossy());
    out.with_file_name(format!("{stem}-{k}.{ext}"))
}

/// `tuned.ron` → `tuned-front.svg`.
fn front_svg_path(out: &Path) -> PathBuf {
    let stem = out
        .file_stem()
        .map_or("tuned".into(), |s| s.to_string_lossy());
    out.with_file_name(format!("{stem}-front.svg"))
}

/// The presets a tune writes, one per member of its front: `--out` itself, or for a Pareto
/// tune OUT-1.ron, OUT-2.ron, ….
fn out_files(out: &Path, tuned: &Tuned) -> Vec<PathBuf> {
    match tuned.goal {
        Goal::Pareto => (1..=tuned.front.len())
            .map(|k| front_path(out, k))
            .collect(),
        _ => vec![out.to_path_buf()],
    }
}

/// The front as a figure: mean gap above A* against moves per run, each member a marker
/// labelled with its mean turns.
fn front_svg(tuned: &Tuned, files: &[PathBuf]) -> String {
    use antlab::figure::scatter::{Dot, Scatter, svg};
    let rows = log::front_json(tuned);
    let dots = rows
        .as_array()
        .into_iter()
        .flatten()
        .zip(files)
        .filter_map(|(r, f)| {
            Some(Dot {
                x: r["moves_per_run"].as_f64()?,
                y: r["gap_percent"].as_f64()?,
                label: format!("{:.2} turns", r["turns"].as_f64()?),
                name: format!(
                    "#{} {}",
                    r["id"],
                    f.file_name()
                        .map_or(f.display().to_string(), |n| n.to_string_lossy().into())
                ),
            })
        })
        .collect();
    svg(&Scatter {
        title: format!(
            "Pareto front of the tune on {} map(s)",
            tuned.instances.len()
        ),
        x_label: "cost: ant moves per run (counted)".into(),
        y_label: "mean gap above A* (%)".into(),
        dots,
        caption: Some(format!(
            "each non-dominated elite over the {} round(s) the front holds in common, at the \
best success rate; label: mean turns of its paths",
            log::front_rounds(tuned)
        )),
    })
}

/// `tuned.ron` → `tuned.race.jsonl`.
fn default_race_path(out: &Path) -> PathBuf {
    let stem = out
        .file_stem()
        .map_or("tuned".into(), |s| s.to_string_lossy());
    out.with_file_name(format!("{stem}.race.jsonl"))
}

fn tune_error(e: TuneError) -> anyhow::Error {
    match e {
        TuneError::Stopped { .. } => anyhow::Error::new(Interrupted(e.to_string())),
        TuneError::Io(m) => anyhow::anyhow!(m),
        other => bad(other),
    }
}

pub fn run(args: TuneArgs) -> CliResult {
    let (base_preset, base_file, base) = load_config(&args.preset, &args.set)?;
    let base_label = antlab::preset::label(&base_preset, base_file.as_deref());
    let instances = args.maps.load(base.params.diagonal)?;
    let holdout = args.maps.load_files(&args.holdout, base.params.diagonal)?;
    if args.holdout_runs == 0 {
        return Err(bad("--holdout-runs 0: must be at least 1"));
    }
    let space = Space::new(&args.params, &base).map_err(bad)?;
    let mut spec = TuneSpec::new(args.params.clone(), args.budget, args.seed);
    spec.candidates = args.candidates;
    spec.first_test = args.first_test;
    spec.max_seconds = args.max_seconds_per_run;
    spec.max_slowdown = args.max_slowdown;
    spec.goal = args.objective;
    for name in &args.initial {
        let (preset, file) =
            antlab::preset::builtin::resolve(name).map_err(|e| bad(format!("--initial {e}")))?;
        spec.initial.push((
            antlab::preset::label(&preset, file.as_deref()),
            preset.config(),
        ));
    }
    Plan::new(&spec, space.params().len(), instances.len()).map_err(tune_error)?;
    if let Some(why) = antlab::experiment::too_many_runs(args.budget) {
        return Err(bad(format!("--budget {}: {why}", args.budget)));
    }
    // Every output is checked before the first run, not after the race.
    check_output_file("--out", &args.out)?;
    if let Some(log) = &args.log {
        check_output_file("--log", log)?;
    }
    // A Pareto tune writes OUT-1.ron … instead of OUT.ron.
    let first_out = match args.objective {
        Goal::Pareto => front_path(&args.out, 1),
        _ => args.out.clone(),
    };
    if args.resume.is_none() && !args.force && first_out.exists() {
        return Err(bad(format!(
            "--out {}: exists; pass --force to replace it (or --resume its race file)",
            first_out.display()
        )));
    }
    let inputs = tune::inputs(&instances, &space, &spec);
    // The race file is a flag's file: failing to make or read it is bad input too.
    let race_error = |e: tune::file::RaceFileError| bad(TuneError::from(e));
    let (file, journal) = match &args.resume {
        Some(path) => RaceFile::resume(path, &inputs, &instances).map_err(race_error)?,
        None => {
            let path = args
                .race
                .clone()
                .unwrap_or_else(|| default_race_path(&args.out));
            check_output_file("--race", &path)?;
            let file = RaceFile::create(&path, &inputs, args.force).map_err(race_error)?;
            (file, Default::default())
        }
    };
    let race_path = file.path().to_path_buf();
    let progress = Progress::new(args.budget, "tune");
    let result = progress.run(|control| {
        let mut bench = Bench::new(&instances, args.seed, control);
        bench.stop_after = args.stop_after;
        bench.record(file, journal);
        tune::tune(&mut bench, &space, &spec)
    });
    let tuned = match result {
        Ok(t) => t,
        Err(TuneError::Stopped { runs_used }) => {
            let resume = race_path.display();
            return Err(anyhow::Error::new(Interrupted(format!(
                "stopped after {runs_used} of {} runs; the race is saved in {resume}: run the \
                 same command with --resume {resume} to continue",
                args.budget
            ))));
        }
        Err(e) => return Err(tune_error(e)),
    };
    // The winner first: a log that cannot be written (a closed stderr, a full disk) never
    // costs the result, and a result that cannot be written says how to get it again.
    let again = |flag: &str, path: &Path, e: std::io::Error| {
        anyhow::anyhow!(
            "{flag} {}: {}; the race is finished in {r}: the same command with --resume {r} \
             writes its results without racing again",
            path.display(),
            antlab::fsio::describe(&e),
            r = race_path.display()
        )
    };
    for (path, &c) in out_files(&args.out, &tuned).iter().zip(&tuned.front) {
        Preset::from_config("tuned", &tuned.candidates[c].config, None)
            .save(path)
            .map_err(|e| again("--out", path, e))?;
    }
    if tuned.goal == Goal::Pareto {
        let svg = front_svg(&tuned, &out_files(&args.out, &tuned));
        let path = front_svg_path(&args.out);
        antlab::fsio::write_atomic(&path, svg.as_bytes()).map_err(|e| again("--out", &path, e))?;
    }
    let text = log::race_log(&tuned);
    match &args.log {
        Some(path) => antlab::fsio::write_atomic(path, text.as_bytes())
            .map_err(|e| again("--log", path, e))?,
        None => emit_err(&text)?,
    }
    report(
        &args,
        &tuned,
        &instances,
        &holdout,
        &base,
        &base_label,
        &race_path,
    )
}

/// The winner against the base: on the race's maps over the winner's rounds (the base
/// runs the rounds it lacks), and on the holdout maps with fresh seeds.
fn report(
    args: &TuneArgs,
    tuned: &Tuned,
    instances: &[Problem],
    holdout: &[Problem],
    base: &Config,
    base_label: &str,
    race_path: &Path,
) -> CliResult {
    let winner = tuned.winner();
    let m = instances.len();
    let won = by_map(winner, m);
    let mut base_runs = by_map(&tuned.candidates[0], m);
    let lacking: Vec<u64> = tuned
        .winner_seeds()
        .into_iter()
        .skip(tuned.candidates[0].rounds())
        .collect();
    let progress = Progress::new(
        2 * args.holdout_runs * holdout.len() + lacking.len() * m,
        "check",
    );
    let (extra, held) = progress
        .run(|control| -> Result<_, TuneError> {
            let extra = if lacking.is_empty() {
                vec![Vec::new(); m]
            } else {
                run_each(instances, &[base], &lacking, control)?.remove(0)
            };
            let fresh: Vec<u64> =
                seeds(args.seed.wrapping_add(FRESH_SEEDS), args.holdout_runs).collect();
            let held = if holdout.is_empty() {
                None
            } else {
                Some(run_each(holdout, &[&winner.config, base], &fresh, control)?)
            };
            Ok((extra, held))
        })
        .map_err(|e| match e {
            TuneError::Stopped { .. } => anyhow::Error::new(Interrupted(format!(
                "stopped while checking the winner; the race is finished in {r}: the same \
                 command with --resume {r} prints this report without racing again",
                r = race_path.display()
            ))),
            other => tune_error(other),
        })?;
    for (runs, more) in base_runs.iter_mut().zip(extra) {
        runs.truncate(winner.rounds());
        runs.extend(more);
    }
    let gaps = |problems: &[Problem], runs: &[Vec<antlab::experiment::RunOutcome>]| {
        winner_gaps(args, problems, &winner.config, runs)
    };
    let train_gaps = gaps(instances, &won);
    let held_gaps = held
        .as_ref()
        .map(|h| gaps(holdout, &h[0]))
        .unwrap_or_default();
    let train = (
        summarise(instances, base, &base_runs),
        summarise(instances, &winner.config, &won),
    );
    let mut checks = check::check_maps(MapSet::Race, &train.0, &train.1, &base_runs, &won);
    let held_results = held.as_ref().map(|h| {
        (
            summarise(holdout, base, &h[1]),
            summarise(holdout, &winner.config, &h[0]),
        )
    });
    if let (Some(h), Some((b, w))) = (&held, &held_results) {
        checks.extend(check::check_maps(MapSet::Holdout, b, w, &h[1], &h[0]));
    }
    let held = held_results;
    let changes = log::changes(&tuned.params, &tuned.candidates[0].config, &winner.config);
    // Which parameters mattered, as `antlab race` reads the same file.
    let importance = antlab::experiment::race_analysis::load(race_path).ok();
    if args.json {
        let mut v = log::tune_json(tuned);
        v["out"] = args.out.display().to_string().into();
        v["preset_files"] = out_files(&args.out, tuned)
            .iter()
            .map(|f| f.display().to_string())
            .collect();
        if tuned.goal == Goal::Pareto {
            v["front_svg"] = front_svg_path(&args.out).display().to_string().into();
        }
        v["race_file"] = race_path.display().to_string().into();
        v["base_preset"] = base_label.into();
        v["maps"] = instances.iter().map(output::map_json).collect();
        v["on_race_maps"] = log::maps_json(&train.0, &train.1);
        if let Some((b, w)) = &held {
            v["holdout"] = log::maps_json(b, w);
            v["holdout"]["files"] = holdout.iter().map(output::map_json).collect();
            v["holdout"]["seeds"] = seeds(args.seed.wrapping_add(FRESH_SEEDS), args.holdout_runs)
                .collect::<Vec<_>>()
                .into();
        }
        v["per_map"] = check::checks_json(&checks);
        v["regressions"] = checks
            .iter()
            .filter(|c| c.regression())
            .map(|c| format!("{} {}", c.set.name(), c.winner.map))
            .collect();
        v["winner_gap"] = gaps_json(&train_gaps);
        if held.is_some() {
            v["holdout"]["winner_gap"] = gaps_json(&held_gaps);
        }
        if let Some(a) = &importance {
            v["importance"] = figures::importance_json(a, 5);
        }
        return emit(&format!("{}\n", serde_json::to_string(&v)?));
    }
    // Regressions first: a pooled line below can hide a map the winner loses.
    let mut out = check::regressions_text(&checks);
    out += &format!(
        "tuned on {} map(s): {} race(s){}, {} of {} runs; wrote {} (race file {})\n",
        m,
        tuned.races.len(),
        if tuned.post.is_some() {
            " + post-selection"
        } else {
            ""
        },
        tuned.runs_used,
        tuned.plan.budget,
        out_files(&args.out, tuned)
            .iter()
            .map(|f| f.display().to_string())
            .collect::<Vec<_>>()
            .join(", "),
        race_path.display()
    );
    out += &format!(
        "winner #{} (race {}{}): {}\n",
        winner.id,
        winner.born,
        if tuned.goal == Goal::Pareto {
            ", the first of the front"
        } else {
            ""
        },
        log::changes_text(&changes)
    );
    if tuned.goal == Goal::Pareto {
        let files: Vec<String> = out_files(&args.out, tuned)
            .iter()
            .map(|f| f.display().to_string())
            .collect();
        out += &format!(
            "\n{}figure of the front: {}\n",
            log::front_table(tuned, &files),
            front_svg_path(&args.out).display()
        );
    }
    let rounds = winner.rounds();
    out += &format!(
        "\non the race's maps, the winner's {rounds} round(s) (colony seeds {}..{}):\n",
        args.seed,
        args.seed.wrapping_add(rounds.saturating_sub(1) as u64)
    );
    out += &log::maps_table(base_label, &train.0, &train.1);
    if let Some((b, w)) = &held {
        let first = args.seed.wrapping_add(FRESH_SEEDS);
        out += &format!(
            "\nholdout, maps the race never saw ({} runs per map, colony seeds {}..{}):\n",
            args.holdout_runs,
            first,
            first.wrapping_add(args.holdout_runs as u64 - 1)
        );
        out += &log::maps_table(base_label, b, w);
    }
    out += "gap %: mean length of the found paths above A*; time/run: wall clock, as measured; \
moves/run: ant moves, counted\n";
    out += &format!("\n{}", check::checks_table(base_label, &checks));
    out += &gaps_text("the winner on the race's maps", &train_gaps);
    out += &gaps_text("the winner on the holdout maps", &held_gaps);
    if let Some(a) = &importance {
        out += &figures::top_params_text(a, 5);
    }
    emit(&out)
}

/// The winner's guided optimum and gap split on each map (`--guided-budget off`: none).
fn winner_gaps(
    args: &TuneArgs,
    problems: &[Problem],
    winner: &Config,
    runs: &[Vec<antlab::experiment::RunOutcome>],
) -> Vec<(String, RowGuided)> {
    problems
        .iter()
        .zip(runs)
        .filter_map(|(p, runs)| {
            let budget = args.guided.budget(p)?;
            let stats = TrialStats::of(runs);
            let g = guided::annotate(p, [(winner, &stats)], &budget).pop()?;
            Some((antlab::experiment::tune::instance_name(p), g))
        })
        .collect()
}

fn gaps_text(what: &str, gaps: &[(String, RowGuided)]) -> String {
    if gaps.is_empty() {
        return String::new();
    }
    let rows: Vec<(&str, &RowGuided)> = gaps.iter().map(|(m, g)| (m.as_str(), g)).collect();
    format!("\n{what}:{}", table::guided_lines(&rows))
}

fn gaps_json(gaps: &[(String, RowGuided)]) -> serde_json::Value {
    gaps.iter()
        .map(|(m, g)| {
            serde_json::json!({
                "map": m,
                "guided": guided::guided_json(g),
                "gap": guided::gap_json(g),
            })
        })
        .collect()
}

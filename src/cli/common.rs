//! Flags shared by the subcommands: which map, which start and target.

use super::bad;
use antlab::colony::Budget;
use antlab::experiment::compare::Contender;
use antlab::experiment::{Control, guided};
use antlab::grid::{Diagonal, Endpoints, Pos, Problem, ProblemSpec};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Duration;

/// Where the planning problem comes from.
#[derive(Args, Debug, Default, Clone)]
pub struct MapArgs {
    /// Map file: native text (`.`/`#`/`S`/`T`), MovingAI `.map`, or a 0/1 matrix
    /// (default: the bundled paper20 map)
    #[arg(long, short = 'm', value_name = "FILE")]
    pub map: Option<PathBuf>,
    /// Start cell as ROW,COL (row 0 at the top); overrides the map's S
    #[arg(long, value_name = "R,C", allow_hyphen_values = true)]
    pub start: Option<Pos>,
    /// Target cell as ROW,COL; overrides the map's T
    #[arg(long, value_name = "R,C", allow_hyphen_values = true)]
    pub target: Option<Pos>,
    /// MovingAI .scen file: take start and target from one of its problems (see --scen-index);
    /// the map is found by the scenario's map name beside the .scen when --map is not given
    #[arg(long, value_name = "FILE")]
    pub scen: Option<PathBuf>,
    /// Which problem of the .scen file (0 = the first line after `version 1`)
    #[arg(long, value_name = "N", requires = "scen", default_value_t = 0)]
    pub scen_index: usize,
}

impl MapArgs {
    /// The problem the flags name (the bundled map without --map or --scen), under the
    /// diagonal rule `diagonal`; start and target from the flags, the scenario, the map's
    /// own S and T, then `endpoints`. Every failure is bad input naming the file or flag.
    pub fn load_with(&self, diagonal: Diagonal, endpoints: Endpoints) -> anyhow::Result<Problem> {
        ProblemSpec {
            map: self.map.clone(),
            scen: self.scen.clone(),
            scen_index: self.scen_index,
            start: self.start,
            target: self.target,
            diagonal,
        }
        .load(endpoints)
        .map_err(bad)
    }

    /// [`MapArgs::load_with`] requiring a start and a target.
    pub fn load(&self, diagonal: Diagonal) -> anyhow::Result<Problem> {
        self.load_with(diagonal, Endpoints::Require)
    }
}

/// Several maps with one start and target rule (`tune`, `ablate`).
#[derive(Args, Debug, Default, Clone)]
pub struct MapsArgs {
    /// Maps to race on (every round runs each once); `F.scen:N` is problem N of a MovingAI
    /// scenario file (its map, start and target)
    #[arg(long, value_name = "FILE", num_args = 1.., required = true)]
    pub maps: Vec<PathBuf>,
    /// Start cell ROW,COL for every map (overrides S)
    #[arg(long, value_name = "R,C", allow_hyphen_values = true)]
    pub start: Option<Pos>,
    /// Target cell ROW,COL for every map (overrides T)
    #[arg(long, value_name = "R,C", allow_hyphen_values = true)]
    pub target: Option<Pos>,
}

impl MapsArgs {
    /// Every map of `--maps` (see [`MapsArgs::load_files`]).
    pub fn load(&self, diagonal: Diagonal) -> anyhow::Result<Vec<Problem>> {
        self.load_files(&self.maps, diagonal)
    }

    /// `files` with S and T from `--start`/`--target`, else the map's own, else placed on
    /// the first and last free cells (the maps of `../shared/maps-found` mark none).
    pub fn load_files(
        &self,
        files: &[PathBuf],
        diagonal: Diagonal,
    ) -> anyhow::Result<Vec<Problem>> {
        files
            .iter()
            .map(|f| {
                let (map, scen, scen_index) = match scenario(f) {
                    Some((scen, index)) => (None, Some(scen), index),
                    None => (Some(f.clone()), None, 0),
                };
                let loaded = MapArgs {
                    map,
                    start: self.start,
                    target: self.target,
                    scen: scen.clone(),
                    scen_index,
                }
                .load_with(diagonal, Endpoints::Place);
                // `F.scen:N` gave the index, not a --scen-index the user never passed.
                loaded.map_err(|e| {
                    let text = e.to_string();
                    match text.strip_prefix(&format!("--scen-index {scen_index}: ")) {
                        Some(rest) if scen.is_some() => bad(format!("{}: {rest}", f.display())),
                        _ => e,
                    }
                })
            })
            .collect()
    }
}

/// `F.scen:N` → (F.scen, N): one problem of a MovingAI scenario file.
fn scenario(arg: &std::path::Path) -> Option<(PathBuf, usize)> {
    let text = arg.to_str()?;
    let (file, index) = text.rsplit_once(':')?;
    let index = index.parse().ok()?;
    file.ends_with(".scen")
        .then(|| (PathBuf::from(file), index))
}

/// Flags of every command that runs the colony (the workbench included): the problem, the
/// preset, the seed and `--set` overrides.
#[derive(Args, Debug, Clone)]
pub struct ColonyArgs {
    #[command(flatten)]
    pub map: MapArgs,
    /// Preset: a RON file, or a shipped one by name (aco, aco1, aco2, aco3, msaaco, table3,
    /// table5, section4-5, msaaco-robust)
    #[arg(long, short = 'p', value_name = "FILE|NAME", default_value = "msaaco")]
    pub preset: String,
    /// Random seed (default: the preset's seed, else 1)
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    #[arg(long = "set", value_name = "NAME=VALUE", help = set_help())]
    pub set: Vec<String>,
}

/// `--set`'s help: the registry's names.
pub fn set_help() -> String {
    format!(
        "Override a preset field, e.g. --set a=2 --set direction_guidance=false (repeatable; \
names as in the preset: {})",
        antlab::colony::registry::NAMES.join(", ")
    )
}

/// A problem and a validated colony configuration, ready to run.
#[derive(Debug, Clone)]
pub struct Setup {
    pub problem: Problem,
    pub preset: antlab::preset::Preset,
    pub preset_path: Option<PathBuf>,
    pub config: antlab::colony::Config,
    pub seed: u64,
}

/// Resolves a `--preset` argument and applies the `--set` overrides to it.
pub fn load_config(
    preset: &str,
    sets: &[String],
) -> anyhow::Result<(
    antlab::preset::Preset,
    Option<PathBuf>,
    antlab::colony::Config,
)> {
    let (preset, preset_path) = antlab::preset::builtin::resolve(preset).map_err(bad)?;
    let mut config = preset.config();
    antlab::preset::apply_assignments(&mut config, sets)
        .map_err(|(s, e)| bad(format!("--set {s}: {e}")))?;
    Ok((preset, preset_path, config))
}

impl Default for ColonyArgs {
    /// What `antlab` alone uses: no map named (the workbench's bundled one), msaaco.
    fn default() -> Self {
        ColonyArgs {
            map: MapArgs::default(),
            preset: "msaaco".into(),
            seed: None,
            set: Vec::new(),
        }
    }
}

impl ColonyArgs {
    pub fn load(&self) -> anyhow::Result<Setup> {
        let (preset, preset_path, config) = load_config(&self.preset, &self.set)?;
        let problem = self.map.load(config.params.diagonal)?;
        Ok(Setup {
            seed: self.seed.or(preset.seed).unwrap_or(1),
            problem,
            preset,
            preset_path,
            config,
        })
    }
}

impl Setup {
    pub fn colony(&self) -> anyhow::Result<antlab::colony::Colony> {
        let p = &self.problem;
        antlab::colony::Colony::new(p.grid(), p.start, p.target, self.config.clone(), self.seed)
            .map_err(bad)
    }

    /// How results name the preset: a shipped one by name, a file by its path.
    pub fn preset_label(&self) -> String {
        antlab::preset::label(&self.preset, self.preset_path.as_deref())
    }

    /// One line naming what runs: map, size, S → T, preset, seed.
    pub fn describe(&self) -> String {
        format!(
            "{}, preset {}, seed {}",
            self.problem.describe(),
            self.preset_label(),
            self.seed
        )
    }

    /// Calls `f` with what results record about the inputs (see
    /// [`antlab::experiment::output::RunInputs`]).
    pub fn with_inputs<R>(
        &self,
        f: impl FnOnce(&antlab::experiment::output::RunInputs<'_>) -> R,
    ) -> R {
        let label = self.preset_label();
        f(&antlab::experiment::output::RunInputs {
            problem: &self.problem,
            preset_name: &label,
            preset_file: self.preset_path.as_deref(),
            config: &self.config,
        })
    }

    /// The JSON fields that record what ran: the preset's label and file, every value in
    /// force, the map (path and hash).
    pub fn provenance(&self, v: &mut serde_json::Value) {
        self.with_inputs(|inputs| antlab::experiment::output::provenance(v, inputs));
    }
}

/// A `--runs` value: at least one, and no more than one command's results hold.
pub fn check_runs(runs: usize) -> anyhow::Result<()> {
    if runs == 0 {
        return Err(bad("--runs 0: must be at least 1"));
    }
    match antlab::experiment::too_many_runs(runs) {
        Some(why) => Err(bad(format!("--runs {runs}: {why}"))),
        None => Ok(()),
    }
}

/// Checks, before any work, that `path` (the value of `flag`) can be written as a file: not
/// a folder, a device or a FIFO, in a folder that exists and takes new files. Nothing is
/// left behind.
pub fn check_output_file(flag: &str, path: &Path) -> anyhow::Result<()> {
    let fail = |why: String| bad(format!("{flag} {}: {why}", path.display()));
    if path.is_dir() {
        return Err(fail("is a folder; expected a file name".into()));
    }
    antlab::fsio::check_target(path).map_err(|e| fail(e.to_string()))?;
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !folder.exists() {
        return Err(fail(format!(
            "the folder {} does not exist",
            folder.display()
        )));
    }
    if !folder.is_dir() {
        return Err(fail(format!("{} is not a folder", folder.display())));
    }
    writable(folder).map_err(|e| fail(format!("cannot write in {}: {e}", folder.display())))
}

/// Checks, before any work, that `path` (the value of `flag`) can be made a folder of
/// results: a folder that takes new files, or one that can be made below an existing one.
pub fn check_output_dir(flag: &str, path: &Path) -> anyhow::Result<()> {
    let fail = |why: String| bad(format!("{flag} {}: {why}", path.display()));
    let mut existing = path;
    while !existing.exists() {
        existing = match existing.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
    }
    if !existing.is_dir() {
        let kind = match std::fs::metadata(existing) {
            Ok(meta) if !meta.is_file() => antlab::fsio::file_kind(&meta),
            _ => "a file",
        };
        return Err(fail(if existing == path {
            format!("is {kind}; expected a folder")
        } else {
            format!(
                "{} is {kind}, so no folder can be made in it",
                existing.display()
            )
        }));
    }
    writable(existing).map_err(|e| fail(format!("cannot write in {}: {e}", existing.display())))
}

/// Whether a file can be made in `folder` (tried with a temporary file, removed at once).
fn writable(folder: &Path) -> Result<(), String> {
    tempfile::Builder::new()
        .prefix(".antlab-check-")
        .tempfile_in(folder)
        .map(drop)
        .map_err(|e| antlab::fsio::describe(&e))
}

static STOP: AtomicBool = AtomicBool::new(false);
/// Runs finished and runs asked for, over every progress bar of the process.
static DONE: AtomicUsize = AtomicUsize::new(0);
static TOTAL: AtomicUsize = AtomicUsize::new(0);

/// The Ctrl-C flag of this process: the first call installs the handler, which asks the
/// experiment to stop after the runs in progress (a second Ctrl-C still interrupts, since
/// the handler only sets the flag and the runs check it between runs). SIGTERM and SIGHUP
/// stop the same way.
pub fn stop_flag() -> &'static AtomicBool {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        let first = ctrlc::set_handler(|| {
            if STOP.swap(true, Ordering::SeqCst) {
                // Second Ctrl-C: the user means it.
                std::process::exit(130);
            }
            let _ = super::emit_err(
                "\nantlab: stopping after the runs in progress (Ctrl-C again to quit now)\n",
            );
        });
        if let Err(e) = first {
            let _ = super::emit_err(&format!("antlab: Ctrl-C will not stop cleanly: {e}\n"));
        }
    });
    &STOP
}

/// When a stop request (Ctrl-C, SIGTERM) left runs undone: what the command wrote is
/// partial, and this says so (the exit code is then 130).
pub fn stopped_early() -> Option<String> {
    let (done, total) = (DONE.load(Ordering::Relaxed), TOTAL.load(Ordering::Relaxed));
    (STOP.load(Ordering::Relaxed) && done < total)
        .then(|| format!("stopped after {done} of {total} runs: the results written are partial"))
}

/// A progress bar with an ETA on stderr, hidden when stderr is not a terminal.
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    pub fn new(total: usize, what: &str) -> Progress {
        let bar = if std::io::stderr().is_terminal() {
            ProgressBar::new(total as u64)
        } else {
            ProgressBar::hidden()
        };
        let style =
            ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} runs, {per_sec}, ETA {eta}")
                .map(|s| s.progress_chars("=> "))
                .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        bar.set_message(what.to_string());
        TOTAL.fetch_add(total, Ordering::Relaxed);
        Progress { bar }
    }

    pub fn tick(&self) {
        self.bar.inc(1);
        DONE.fetch_add(1, Ordering::Relaxed);
    }

    /// Runs `f` with a [`Control`] that ticks this bar and watches Ctrl-C, then clears it.
    pub fn run<T>(&self, f: impl FnOnce(Control<'_>) -> T) -> T {
        let tick = |_| self.tick();
        let out = f(Control {
            stop: stop_flag(),
            on_run: &tick,
        });
        self.bar.finish_and_clear();
        out
    }
}

/// The colony rows of `compare` and `report`: each of `presets` (files or shipped names,
/// blanks skipped) with the `--set` overrides, labelled as results label presets; and with
/// `reference`, its row's index — the reference is put first when it is not among them. The
/// diagonal rule is the first of `presets`'.
pub fn contenders(
    presets: &[String],
    reference: Option<&str>,
    sets: &[String],
) -> anyhow::Result<(Vec<Contender>, Option<usize>, Diagonal)> {
    let contender = |p: &str| {
        let (preset, file, config) = load_config(p, sets)?;
        Ok(Contender {
            name: antlab::preset::label(&preset, file.as_deref()),
            file,
            config,
        })
    };
    let mut rows = presets
        .iter()
        .filter(|p| !p.trim().is_empty())
        .map(|p| contender(p.trim()))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let Some(rule) = rows.first().map(|c| c.config.params.diagonal) else {
        return Err(bad("--presets: name at least one preset"));
    };
    let index = match reference {
        None => None,
        Some(r) => {
            let r = contender(r.trim())?;
            Some(match rows.iter().position(|c| c.name == r.name) {
                Some(i) => i,
                None => {
                    rows.insert(0, r);
                    0
                }
            })
        }
    };
    Ok((rows, index, rule))
}

/// A search budget as `STATES`, `SECONDSs` or `STATES,SECONDSs` (the parts given); zero is
/// refused (a search that may not look at a single state proves nothing), and so is a part
/// given twice or a time no clock holds.
pub fn budget_parts(s: &str) -> Result<(Option<usize>, Option<Duration>), String> {
    let (mut states, mut time) = (None, None);
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() > 2 {
        return Err(format!(
            "{s:?}: expected STATES, SECONDSs or STATES,SECONDSs (at most one of each)"
        ));
    }
    for part in parts {
        if let Some(secs) = part.strip_suffix('s') {
            let secs: f64 = secs
                .trim()
                .parse()
                .map_err(|_| format!("{part:?} is not a number of seconds"))?;
            if !(secs > 0.0 && secs.is_finite()) {
                return Err(format!("{part:?}: the time must be more than 0 seconds"));
            }
            if secs > MAX_BUDGET_SECONDS {
                return Err(format!(
                    "{part:?}: at most {MAX_BUDGET_SECONDS}s (a year) for one search"
                ));
            }
            if time.is_some() {
                return Err(format!("{s:?}: the time is given twice"));
            }
            time = Some(Duration::from_secs_f64(secs));
        } else {
            let n: usize = part
                .replace('_', "")
                .parse()
                .map_err(|_| format!("{part:?} is neither STATES nor SECONDSs"))?;
            if n == 0 {
                return Err("0 states: the budget must allow at least one".into());
            }
            if states.is_some() {
                return Err(format!("{s:?}: the states are given twice"));
            }
            states = Some(n);
        }
    }
    Ok((states, time))
}

/// The longest search time a budget may name: a year, far below what a `Duration` or a
/// clock's arithmetic overflows at.
const MAX_BUDGET_SECONDS: f64 = 365.0 * 24.0 * 3600.0;

/// `default` with the parts of [`budget_parts`] that were given in place of its own.
pub fn budget_or(default: Budget, (states, time): (Option<usize>, Option<Duration>)) -> Budget {
    Budget {
        max_states: states.unwrap_or(default.max_states),
        max_time: time.or(default.max_time),
        ..default
    }
}

/// `--guided-budget`: `off`, or the parts of a budget that differ from the default.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GuidedBudget {
    Off,
    Parts(Option<usize>, Option<Duration>),
}

fn parse_guided_budget(s: &str) -> Result<GuidedBudget, String> {
    if s.trim().eq_ignore_ascii_case("off") {
        return Ok(GuidedBudget::Off);
    }
    let (states, time) = budget_parts(s)?;
    Ok(GuidedBudget::Parts(states, time))
}

/// The guided optimum beside A* (`compare`, `trials`, `tune`).
#[derive(Args, Debug, Default, Clone)]
pub struct GuidedArgs {
    /// The guided optimum shown beside A* with the gap split: `off`, or its search budget
    /// as STATES, SECONDSs or STATES,SECONDSs (default: states scaled to the map — 16000
    /// on 20×20, 50 on 512×512 — and 5s; when it runs out the table says so and gives the
    /// proven bound)
    #[arg(
        long,
        value_name = "BUDGET|off",
        value_parser = parse_guided_budget,
        allow_hyphen_values = true
    )]
    pub guided_budget: Option<GuidedBudget>,
}

impl GuidedArgs {
    /// The budget for `problem`, or `None` with `off`.
    pub fn budget(&self, problem: &Problem) -> Option<Budget> {
        let d = guided::default_budget(problem.grid(), Some(guided::DEFAULT_SECONDS));
        match self.guided_budget {
            Some(GuidedBudget::Off) => None,
            None => Some(d),
            Some(GuidedBudget::Parts(states, time)) => Some(budget_or(d, (states, time))),
        }
    }
}

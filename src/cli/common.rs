//! Flags shared by the subcommands: which map, which start and target.

use super::bad;
use antlab::experiment::Control;
use antlab::grid::{Map, Pos, Scenario, parse_scen};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Where the planning problem comes from.
#[derive(Args, Debug, Default, Clone)]
pub struct MapArgs {
    /// Map file: native text (`.`/`#`/`S`/`T`), MovingAI `.map`, or a 0/1 matrix
    #[arg(long, short = 'm', value_name = "FILE")]
    pub map: Option<PathBuf>,
    /// Start cell as ROW,COL (row 0 at the top); overrides the map's S
    #[arg(long, value_name = "R,C")]
    pub start: Option<Pos>,
    /// Target cell as ROW,COL; overrides the map's T
    #[arg(long, value_name = "R,C")]
    pub target: Option<Pos>,
    /// MovingAI .scen file: take start and target from one of its problems (see --scen-index);
    /// the map is found by the scenario's map name beside the .scen when --map is not given
    #[arg(long, value_name = "FILE")]
    pub scen: Option<PathBuf>,
    /// Which problem of the .scen file (0 = the first line after `version 1`)
    #[arg(long, value_name = "N", requires = "scen", default_value_t = 0)]
    pub scen_index: usize,
}

/// A resolved planning problem: the map, where it came from, and the start and target.
#[derive(Debug, Clone)]
pub struct Problem {
    pub map: Map,
    pub file: PathBuf,
    pub start: Pos,
    pub target: Pos,
    /// The optimal length printed in the scenario file, when the problem came from one.
    pub scen_optimal: Option<f64>,
}

/// A map loaded from the flags, with the start and target that override the map's own S
/// and T (from the flags, else the scenario; each checked against the map).
#[derive(Debug, Clone)]
pub struct LoadedMap {
    pub map: Map,
    pub file: PathBuf,
    pub start: Option<Pos>,
    pub target: Option<Pos>,
    pub scen_optimal: Option<f64>,
}

impl MapArgs {
    /// True when a map was named (by `--map` or through `--scen`).
    pub fn names_a_map(&self) -> bool {
        self.map.is_some() || self.scen.is_some()
    }

    /// Loads the map and resolves start and target (flags, then scenario, then the map's
    /// own S and T); every failure is bad input naming the file or the flag.
    pub fn load(&self) -> anyhow::Result<Problem> {
        let m = self.load_map()?;
        let name = m.file.display().to_string();
        let start = m.start.or(m.map.start).ok_or_else(|| {
            bad(format!(
                "{name}: the map marks no start S: pass --start ROW,COL"
            ))
        })?;
        let target = m.target.or(m.map.target).ok_or_else(|| {
            bad(format!(
                "{name}: the map marks no target T: pass --target ROW,COL"
            ))
        })?;
        Ok(Problem {
            map: m.map,
            file: m.file,
            start,
            target,
            scen_optimal: m.scen_optimal,
        })
    }

    /// [`MapArgs::load`] without requiring a start and a target (the workbench places
    /// missing ones itself).
    pub fn load_map(&self) -> anyhow::Result<LoadedMap> {
        let scenario = match &self.scen {
            Some(scen) => Some(self.load_scenario(scen)?),
            None => None,
        };
        let file = match (&self.map, &scenario) {
            (Some(m), _) => m.clone(),
            (None, Some((scen_file, s))) => scen_file
                .parent()
                .unwrap_or(Path::new("."))
                .join(s.map_name()),
            (None, None) => return Err(bad("--map FILE is required (or --scen FILE)")),
        };
        let map = Map::load(&file).map_err(bad)?;
        if let Some((scen_file, s)) = &scenario {
            s.check_against(&map.grid, &scen_file.display().to_string())
                .map_err(bad)?;
        }
        let name = file.display().to_string();
        let start = self.start.or(scenario.as_ref().map(|s| s.1.start));
        let target = self.target.or(scenario.as_ref().map(|s| s.1.goal));
        for (flag, p) in [("--start", start), ("--target", target)] {
            if let Some(p) = p {
                check_endpoint(&map, &name, flag, p)?;
            }
        }
        Ok(LoadedMap {
            map,
            file,
            start,
            target,
            scen_optimal: scenario.map(|s| s.1.optimal),
        })
    }

    fn load_scenario(&self, scen: &Path) -> anyhow::Result<(PathBuf, Scenario)> {
        let name = scen.display().to_string();
        let text = std::fs::read(scen).map_err(|e| bad(format!("{name}: {e}")))?;
        let text = antlab::grid::format::decode_utf8(&text, &name).map_err(bad)?;
        let all = parse_scen(&text, &name).map_err(bad)?;
        let s = all.get(self.scen_index).cloned().ok_or_else(|| {
            bad(format!(
                "--scen-index {}: {name} has {} problems (indices 0 to {})",
                self.scen_index,
                all.len(),
                all.len().saturating_sub(1)
            ))
        })?;
        Ok((scen.to_path_buf(), s))
    }
}

/// Checks a start or target against the map, naming the flag and the map file.
pub fn check_endpoint(map: &Map, file: &str, flag: &str, p: Pos) -> anyhow::Result<()> {
    let g = &map.grid;
    if !g.contains(p) {
        return Err(bad(format!(
            "{flag} {p}: outside the {}×{} map {file} (rows 0..{}, columns 0..{})",
            g.rows(),
            g.cols(),
            g.rows() - 1,
            g.cols() - 1
        )));
    }
    if !g.is_free(p) {
        return Err(bad(format!("{flag} {p}: on an obstacle in {file}")));
    }
    Ok(())
}

/// Flags of every command that runs the colony (the workbench included): the problem, the
/// preset, the seed and `--set` overrides.
#[derive(Args, Debug, Clone)]
pub struct ColonyArgs {
    #[command(flatten)]
    pub map: MapArgs,
    /// Preset: a RON file, or a shipped one by name (aco, aco1, aco2, aco3, msaaco, table3,
    /// table5, section4-5)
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
    for s in sets {
        config
            .set_assignment(s)
            .map_err(|e| bad(format!("--set {s}: {e}")))?;
    }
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
        let problem = self.map.load()?;
        Ok(Setup {
            seed: self.seed.or(preset.seed).unwrap_or(1),
            problem,
            preset,
            preset_path,
            config,
        })
    }
}

impl Problem {
    /// The problem as the experiment module takes it, named by its file.
    pub fn instance(&self) -> antlab::experiment::Instance {
        antlab::experiment::Instance {
            name: self.file.display().to_string(),
            grid: self.map.grid.clone(),
            start: self.start,
            target: self.target,
        }
    }
}

impl Setup {
    pub fn colony(&self) -> anyhow::Result<antlab::colony::Colony> {
        let p = &self.problem;
        antlab::colony::Colony::new(
            &p.map.grid,
            p.start,
            p.target,
            self.config.clone(),
            self.seed,
        )
        .map_err(bad)
    }

    /// One line naming what runs: map, size, S → T, preset, seed.
    pub fn describe(&self) -> String {
        let p = &self.problem;
        let preset = match &self.preset_path {
            Some(path) => format!("{} ({})", self.preset.name, path.display()),
            None => self.preset.name.clone(),
        };
        format!(
            "{} ({}×{}), S {} → T {}, preset {preset}, seed {}",
            p.file.display(),
            p.map.grid.rows(),
            p.map.grid.cols(),
            p.start,
            p.target,
            self.seed
        )
    }
}

/// A `--runs` value: at least one.
pub fn check_runs(runs: usize) -> anyhow::Result<()> {
    if runs == 0 {
        return Err(bad("--runs 0: must be at least 1"));
    }
    Ok(())
}

/// The Ctrl-C flag of this process: the first call installs the handler, which asks the
/// experiment to stop after the runs in progress (a second Ctrl-C still interrupts, since
/// the handler only sets the flag and the runs check it between runs).
pub fn stop_flag() -> &'static AtomicBool {
    static STOP: AtomicBool = AtomicBool::new(false);
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        let first = ctrlc::set_handler(|| {
            if STOP.swap(true, Ordering::SeqCst) {
                // Second Ctrl-C: the user means it.
                std::process::exit(130);
            }
            eprintln!("\nantlab: stopping after the runs in progress (Ctrl-C again to quit now)");
        });
        if let Err(e) = first {
            eprintln!("antlab: Ctrl-C will not stop cleanly: {e}");
        }
    });
    &STOP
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
        Progress { bar }
    }

    pub fn tick(&self) {
        self.bar.inc(1);
    }

    /// Runs `f` with a [`Control`] that ticks this bar and watches Ctrl-C, then clears it.
    pub fn run<T>(&self, f: impl FnOnce(Control<'_>) -> T) -> T {
        let tick = || self.tick();
        let out = f(Control {
            stop: stop_flag(),
            on_run: &tick,
        });
        self.bar.finish_and_clear();
        out
    }
}

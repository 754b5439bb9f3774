//! `antlab` / `antlab tui` (SPEC 7): open the workbench on a map (default: the bundled
//! paper20 map) with a preset (default: msaaco).

use super::common::check_endpoint;
use super::{CliResult, bad};
use antlab::grid::{Map, Pos};
use antlab::tui::app::{App, AppSetup};
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug, Default, Clone)]
#[command(
    after_help = "Examples:\n  antlab\n  antlab tui --map maps/paper30.txt --preset aco3 --seed 7\n  antlab tui --map arena.map --start 11,1 --target 12,3\n\nPress ? in the workbench for every key."
)]
pub struct TuiArgs {
    /// Map file: native text, MovingAI `.map` or a 0/1 matrix (default: the bundled
    /// paper20 map). A map without S/T gets them on its top-left and bottom-right free cells
    #[arg(long, short = 'm', value_name = "FILE")]
    pub map: Option<PathBuf>,
    /// Start cell as ROW,COL (row 0 at the top); overrides the map's S
    #[arg(long, value_name = "R,C")]
    pub start: Option<Pos>,
    /// Target cell as ROW,COL; overrides the map's T
    #[arg(long, value_name = "R,C")]
    pub target: Option<Pos>,
    /// Preset: a RON file, or a shipped one by name (aco, aco1, aco2, aco3, msaaco,
    /// table3, table5, section4-5); default msaaco
    #[arg(long, short = 'p', value_name = "FILE|NAME")]
    pub preset: Option<String>,
    /// Random seed (default: the preset's seed, else 1)
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Override a preset field, e.g. --set a=2 (repeatable; names as in the preset)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

impl TuiArgs {
    /// Loads the map and preset named by the flags; every failure is bad input.
    pub fn setup(&self) -> anyhow::Result<AppSetup> {
        let name = self.preset.as_deref().unwrap_or("msaaco");
        let (preset, preset_path) = antlab::preset::builtin::resolve(name).map_err(bad)?;
        let mut setup = match &self.map {
            None => AppSetup::bundled(preset.clone()),
            Some(path) => {
                let map = Map::load(path).map_err(bad)?;
                AppSetup {
                    map,
                    map_name: path.display().to_string(),
                    map_path: Some(path.clone()),
                    start: None,
                    target: None,
                    config: preset.config(),
                    seed: 1,
                    preset: preset.clone(),
                    preset_path: None,
                }
            }
        };
        for s in &self.set {
            setup
                .config
                .set_assignment(s)
                .map_err(|e| bad(format!("--set {s}: {e}")))?;
        }
        for (flag, p) in [("--start", self.start), ("--target", self.target)] {
            if let Some(p) = p {
                check_endpoint(&setup.map, &setup.map_name, flag, p)?;
            }
        }
        setup.start = self.start;
        setup.target = self.target;
        setup.seed = self.seed.or(preset.seed).unwrap_or(1);
        setup.preset_path = preset_path;
        Ok(setup)
    }

    pub fn app(&self) -> anyhow::Result<App> {
        App::new(self.setup()?).map_err(bad)
    }
}

pub fn run(args: TuiArgs) -> CliResult {
    let mut app = args.app()?;
    // Test hook for tests/tui_pty.rs: with ANTLAB_TEST_PANIC=1 the key `!` panics, to check
    // that the panic hook restores the terminal. Read once here; unset, `!` does nothing.
    if std::env::var_os("ANTLAB_TEST_PANIC").is_some_and(|v| v == "1") {
        app.enable_test_panic();
    }
    let (tx, rx) = antlab::tui::event::channel();
    let watcher = antlab::tui::event::watch(&mut app, &tx);
    antlab::tui::event::run(&mut app, tx, rx, watcher)?;
    if let Some(sig) = app.terminated_by() {
        // The terminal is restored and the watcher stopped; exit as a shell expects of a
        // process ended by a signal.
        std::process::exit(128 + sig);
    }
    Ok(())
}

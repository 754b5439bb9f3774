//! `antlab` / `antlab tui` (SPEC 7): open the workbench on a map (default: the bundled
//! paper20 map) with a preset (default: msaaco).

use super::color::ColorWhen;
use super::common::{ColonyArgs, load_config};
use super::{CliResult, bad};
use antlab::grid::Endpoints;
use antlab::tui::app::{App, AppSetup};
use antlab::tui::keymap::config as keys;
use antlab::tui::theme::{self, Theme};
use clap::Args;

#[derive(Args, Debug, Default, Clone)]
#[command(
    after_help = "Without --map (or --scen) the workbench opens the bundled paper20 map. A map \
without S/T gets them on its top-left and bottom-right free cells (--start/--target override).\n\n\
Keys: press ? in the workbench; change them in $XDG_CONFIG_HOME/antlab/keys.ron (else \
~/.config/antlab/keys.ron), e.g. {\"normal.run\": \"ctrl-r\"} (docs/workbench.md: the key table). \
Colours: --theme, or theme.ron in the same folder, e.g. (base: \"light\", colors: {\"yellow\": \"#af5f00\"}).\n\n\
Examples:\n  antlab\n  antlab tui --map maps/paper30.txt --preset aco3 --seed 7\n  antlab tui --map arena.map --start 11,1 --target 12,3\n\nPress ? in the workbench for every key."
)]
pub struct TuiArgs {
    #[command(flatten)]
    pub colony: ColonyArgs,
    /// Where the export key (X) writes its files (default: ./antlab-export)
    #[arg(long, value_name = "DIR")]
    pub export_dir: Option<std::path::PathBuf>,
    /// The colours: dark, light (for a light terminal background) or mono (none); the
    /// workbench's default is theme.ron beside keys.ron, else dark
    #[arg(long, value_name = "NAME", value_parser = clap::builder::PossibleValuesParser::new(theme::BUILTIN))]
    pub theme: Option<String>,
}

impl TuiArgs {
    /// Loads the map and preset named by the flags (the bundled map without --map); a map
    /// without S/T gets them placed. Every failure is bad input.
    pub fn setup(&self) -> anyhow::Result<AppSetup> {
        let c = &self.colony;
        let (preset, preset_path, config) = load_config(&c.preset, &c.set)?;
        let problem = c.map.load_with(config.params.diagonal, Endpoints::Place)?;
        Ok(AppSetup {
            problem,
            seed: c.seed.or(preset.seed).unwrap_or(1),
            preset,
            preset_path,
            config,
        })
    }

    pub fn app(&self) -> anyhow::Result<App> {
        let mut app = App::new(self.setup()?).map_err(bad)?;
        if let Some(dir) = &self.export_dir {
            app.set_export_dir(dir.clone());
        }
        if let Some(name) = &self.theme {
            app.ui.theme = Theme::builtin(name).ok_or_else(|| bad(format!("--theme {name}")))?;
        }
        Ok(app)
    }
}

pub fn run(args: TuiArgs, color: ColorWhen) -> CliResult {
    let mut app = args.app()?;
    // The workbench draws only on a terminal (checked below), so `auto` is the
    // environment's say.
    app.dispatch(antlab::tui::Action::Set(
        antlab::tui::action::Setting::Color(color.on(true)),
    ));
    // theme.ron beside keys.ron, unless --theme names one: a typo is bad input.
    if args.theme.is_none()
        && let Some(dir) = keys::default_dir()
        && let Some(theme) = Theme::load(&dir).map_err(bad)?
    {
        app.ui.theme = theme;
    }
    // The user's keys.ron (in antlab's configuration folder): a typo is bad input;
    // overrides that collide are dropped and named on the status line.
    if let Some(dir) = keys::default_dir()
        && let Some(loaded) = keys::load(&dir, app.keymap()).map_err(bad)?
    {
        let message = loaded.message();
        app.set_keymap(loaded.keymap);
        if let Some(m) = message {
            app.dispatch(antlab::tui::Action::Warn(m));
        }
    }
    if std::env::var_os("TERM").is_some_and(|t| t == "dumb") {
        return Err(bad(
            "TERM=dumb: the workbench moves the cursor and colours cells, which a dumb \
             terminal cannot show; run it in a terminal such as xterm (`antlab render` prints \
             a frame as text)",
        ));
    }
    use std::io::IsTerminal;
    if !std::io::stdout().is_terminal() || !std::io::stdin().is_terminal() {
        return Err(anyhow::anyhow!(
            "the workbench needs a terminal (stdin and stdout); `antlab render` prints its frame as text"
        ));
    }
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

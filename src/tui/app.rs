//! The workbench's model: the planning problem being edited, the colony running on it,
//! the baselines, and the UI state. [`App::update`] is the one place where any of it
//! changes; it does no I/O — saves, loads, background jobs and terminal actions come back
//! from it as [`Effect`]s for the caller to run ([`App::apply`] runs them with a
//! [`Host`]). Drawing only reads the app.

use super::action::{Action, Command, Event};
use super::effect::{self, Effect, Host, Inline};
use super::jobs::JobContext;
use super::keymap::{Key, Keymap, Scope};
use super::mode::Mode;
use super::ui::{Run, Ui};
use crate::colony::{Colony, ColonyError, Config, Grain};
use crate::grid::{Grid, Map, Pos, Problem};
use crate::preset::Preset;
use crate::preset::watch::WatchEvent;
use crate::search::{Algo, SearchResult};
use std::collections::{HashMap, VecDeque};
use std::path::PathBuf;
use std::time::Duration;
use thiserror::Error;

/// Why the workbench could not open a problem.
#[derive(Debug, Error)]
pub enum AppError {
    #[error("{0}")]
    Colony(#[from] ColonyError),
}

/// Everything the workbench opens with.
#[derive(Clone, Debug)]
pub struct AppSetup {
    /// The map, S and T (placed when the map marks none), its name (titles, messages) and
    /// its file (where `w` saves; none for the bundled map: then `w` asks for a path).
    /// Its `diagonal` is not used: the configuration's rule applies.
    pub problem: Problem,
    pub preset: Preset,
    pub preset_path: Option<PathBuf>,
    pub config: Config,
    pub seed: u64,
}

impl AppSetup {
    /// The bundled default map with the given preset.
    pub fn bundled(preset: Preset) -> AppSetup {
        AppSetup {
            problem: Problem::bundled(),
            config: preset.config(),
            seed: preset.seed.unwrap_or(1),
            preset,
            preset_path: None,
        }
    }
}

/// A map state to go back to with undo.
#[derive(Clone, Debug)]
pub(crate) struct Snapshot {
    pub map: Map,
    pub start: Pos,
    pub target: Pos,
}

/// What the map's file holds (or the bundled map), to tell whether the map differs.
#[derive(Clone, Debug)]
pub(crate) struct Saved {
    pub grid: Grid,
    pub start: Pos,
    pub target: Pos,
    /// Cells that differ from `grid` now; None when the sizes differ.
    pub differing: Option<usize>,
}

/// How long the colony's work takes, so a frame never starts more than fits its budget.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Pace {
    /// Measured wall time of the last whole iteration, if one was measured.
    pub iteration: Option<Duration>,
    /// Time spent so far on the iteration under way.
    pub spent: Duration,
}

/// Where the ants of this run died, counted at the end of each iteration.
#[derive(Clone, Debug, Default)]
pub struct Deaths {
    /// Deaths per cell.
    pub cells: HashMap<usize, u32>,
    pub total: u64,
    /// Iterations counted.
    pub iterations: usize,
}

impl Deaths {
    /// The `n` cells where most ants died, most first (ties by cell order).
    pub fn worst(&self, n: usize) -> Vec<(usize, u32)> {
        let mut v: Vec<(usize, u32)> = self.cells.iter().map(|(&c, &k)| (c, k)).collect();
        v.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        v.truncate(n);
        v
    }
}

/// Undo keeps this many map states.
pub(crate) const UNDO_DEPTH: usize = 200;

pub struct App {
    pub(crate) map: Map,
    pub(crate) map_name: String,
    pub(crate) map_path: Option<PathBuf>,
    pub(crate) start: Pos,
    pub(crate) target: Pos,
    pub(crate) preset_name: String,
    pub(crate) preset_path: Option<PathBuf>,
    /// The values of the preset loaded: the panel marks what differs from them, and the
    /// reset keys go back to them (and a variant key's switches are told apart).
    pub(crate) preset_config: Config,
    pub(crate) colony: Colony,
    pub(crate) baselines: Vec<SearchResult>,
    /// Bumped by every change of the map (or the diagonal rule): a baselines job planned
    /// for an older generation reports too late and is ignored.
    pub(crate) generation: u64,
    /// The generation the baselines are of.
    pub(crate) baselines_of: u64,
    /// The map changed since the colony was built: it is rebuilt (same seed) once per
    /// frame, so a mouse drag over fifty cells restarts the run once.
    pub(crate) stale: bool,
    /// What the map's file holds; None for a map that has no file yet.
    pub(crate) saved: Option<Saved>,
    pub(crate) undo: Vec<Snapshot>,
    pub(crate) pace: Pace,
    pub(crate) deaths: Deaths,
    /// Random maps drawn so far (each draw differs).
    pub(crate) random_draws: u64,
    /// The density typed for the last random map (offered again).
    pub(crate) last_density: Option<String>,
    /// The preset last written: when the watcher brings it back, it is our own save and is
    /// not applied again (as [`App::apply_map`] does for map saves).
    pub(crate) own_preset_save: Option<Preset>,
    /// The panic key panics (see [`App::enable_test_panic`]).
    pub(crate) test_panic: bool,
    /// The signal that ended the workbench, if one did.
    pub(crate) terminated_by: Option<i32>,
    pub(crate) keymap: Keymap,
    /// Effects asked for by the action being applied; [`App::update`] hands them out.
    pub(crate) pending: Vec<Effect>,
    pub(crate) next_job: u64,
    /// Every live change so far, for the tuning log (see `tuning_log.rs`).
    pub(crate) log: crate::tuning_log::Recorder,
    /// Where the export key writes.
    pub(crate) export_dir: PathBuf,
    /// The guided optimum beside A* ([`super::guided`]).
    pub(crate) guided: super::guided::GuidedPanel,
    /// The reference colony A beside this one (B), its map view and the verdict.
    pub(crate) ab: super::ab::Ab,
    pub ui: Ui,
}

impl App {
    pub fn new(setup: AppSetup) -> Result<App, AppError> {
        let AppSetup {
            problem,
            preset,
            preset_path,
            config,
            seed,
        } = setup;
        let log =
            super::tuning_log::recorder(&problem, &preset, preset_path.as_deref(), &config, seed);
        let Problem {
            map,
            start,
            target,
            source,
            ..
        } = problem;
        let (map_name, map_path, placed) = (source.name, source.path, source.placed);
        let colony = Colony::new(&map.grid, start, target, config, seed)?;
        let mut ui = Ui::new(start);
        ui.color = color_wanted();
        let saved = Some(Saved {
            grid: map.grid.clone(),
            start,
            target,
            differing: Some(0),
        });
        let mut app = App {
            baselines: Vec::new(),
            generation: 0,
            baselines_of: 0,
            map,
            map_name,
            map_path,
            start,
            target,
            preset_name: preset.name.clone(),
            preset_config: preset.config(),
            preset_path,
            colony,
            stale: false,
            saved,
            undo: Vec::new(),
            pace: Pace::default(),
            deaths: Deaths::default(),
            random_draws: 0,
            last_density: None,
            own_preset_save: None,
            test_panic: false,
            terminated_by: None,
            keymap: Keymap::defaults(),
            pending: Vec::new(),
            next_job: 0,
            log,
            export_dir: PathBuf::from(super::export_run::EXPORT_DIR),
            guided: Default::default(),
            ab: Default::default(),
            ui,
        };
        app.baselines = super::background::plan_baselines(
            &app.map.grid,
            app.start,
            app.target,
            app.colony.config().params.diagonal,
            &JobContext::inline(),
        );
        if placed {
            app.ui.say(format!(
                "the map marks no S/T: placed S at {start} and T at {target} (the top-left and bottom-right free cells)"
            ));
        } else {
            app.greet();
        }
        Ok(app)
    }

    fn greet(&mut self) {
        let text = format!(
            "{} · preset {} · seed {} — {} lists every key",
            self.map_name,
            self.preset_label(),
            self.colony.seed(),
            self.key(Command::Help),
        );
        self.ui.say(text);
    }

    /// The bundled map with the msaaco preset and seed 1: what `antlab` opens.
    pub fn bundled() -> App {
        let preset = crate::preset::builtin::builtin("msaaco").unwrap_or_default();
        App::new(AppSetup::bundled(preset)).expect("the bundled map and preset are valid")
    }

    /// Uses `keymap` (the defaults with a user's `keys.ron`) from now on.
    pub fn set_keymap(&mut self, keymap: Keymap) {
        self.keymap = keymap;
        if self.ui.message.text.ends_with("lists every key") {
            self.greet();
        }
    }

    pub fn keymap(&self) -> &Keymap {
        &self.keymap
    }

    /// The key of a command as shown, for messages ("e edits the map").
    pub fn key(&self, command: Command) -> String {
        self.keymap.label(command)
    }

    // ----- read-only view -----------------------------------------------------------

    pub fn colony(&self) -> &Colony {
        &self.colony
    }

    pub fn map(&self) -> &Map {
        &self.map
    }

    pub fn map_name(&self) -> &str {
        &self.map_name
    }

    pub fn start(&self) -> Pos {
        self.start
    }

    pub fn target(&self) -> Pos {
        self.target
    }

    pub fn preset_name(&self) -> &str {
        &self.preset_name
    }

    /// How titles and messages name the preset: its file when it came from one, else its
    /// (shipped) name.
    pub fn preset_label(&self) -> String {
        match &self.preset_path {
            Some(p) => p.display().to_string(),
            None => self.preset_name.clone(),
        }
    }

    /// True when the running switches are no longer the loaded preset's (a variant key).
    pub fn switches_changed(&self) -> bool {
        self.colony.config().strategies != self.preset_config.strategies
    }

    /// The values of the preset loaded (what the panel compares with).
    pub fn preset_config(&self) -> &Config {
        &self.preset_config
    }

    pub fn preset_path(&self) -> Option<&std::path::Path> {
        self.preset_path.as_deref()
    }

    pub fn map_path(&self) -> Option<&std::path::Path> {
        self.map_path.as_deref()
    }

    /// Makes the panic key panic, for the pseudo-terminal tests of the panic hook (the
    /// binary calls this only when `ANTLAB_TEST_PANIC=1`; nothing else does).
    pub fn enable_test_panic(&mut self) {
        self.test_panic = true;
    }

    /// The map differs from its file (or has none yet).
    pub fn is_dirty(&self) -> bool {
        match &self.saved {
            None => true,
            Some(s) => s.differing != Some(0) || s.start != self.start || s.target != self.target,
        }
    }

    /// The map changed and the colony has not been rebuilt on it yet.
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// The baselines are being planned again for the map as it is now.
    pub fn baselines_pending(&self) -> bool {
        self.baselines_of != self.generation
    }

    /// The signal that ended the workbench (its number), if one did.
    pub fn terminated_by(&self) -> Option<i32> {
        self.terminated_by
    }

    pub fn should_quit(&self) -> bool {
        self.ui.quit
    }

    /// Every baseline's result (in [`Algo::ALL`] order) for the map as it was last planned.
    pub fn baselines(&self) -> &[SearchResult] {
        &self.baselines
    }

    pub fn baseline(&self, algo: Algo) -> Option<&SearchResult> {
        self.baselines.iter().find(|r| r.algo == algo)
    }

    /// Where this run's ants died so far.
    pub fn deaths(&self) -> &Deaths {
        &self.deaths
    }

    // ----- events in, effects out ---------------------------------------------------

    /// The action of an event of the loop in the current mode (None: it does nothing).
    pub fn action_of(&self, event: Event) -> Option<Action> {
        Some(match event {
            Event::Tick => Action::Tick,
            Event::Key(k) => return self.key_action(Key::of_event(&k)?),
            Event::Mouse(m) => Action::Pointer(super::mouse::pointer_of(m)?),
            Event::Resize(w, h) => Action::Resize(w, h),
            Event::File(f) => match f {
                WatchEvent::Preset(r) => Action::PresetChanged(r),
                WatchEvent::PresetRemoved => Action::PresetRemoved,
                WatchEvent::Map(r) => Action::MapChanged(r),
                WatchEvent::MapRemoved => Action::MapRemoved,
            },
            Event::Signal(n) => Action::Terminated(n),
            Event::Job(j) => Action::Job(j),
        })
    }

    /// What a key does in the current mode: its binding, else text for a prompt, else
    /// closing the help (any unbound key closes it).
    fn key_action(&self, key: Key) -> Option<Action> {
        let mode = Scope::of(&self.ui.mode);
        match self.keymap.command(mode, key) {
            Some(Command::TestPanic) if !self.test_panic => None,
            Some(c) => Some(Action::Command(c)),
            None => match &self.ui.mode {
                Mode::Prompt { .. } => key.typed_char().map(Action::Type),
                Mode::Help { .. } => Some(Action::Command(Command::CloseHelp)),
                Mode::Verdict { .. } => Some(Action::Command(Command::CloseVerdict)),
                _ => None,
            },
        }
    }

    /// Applies `action` and then every effect it asks for, with `host` running them,
    /// until nothing more comes back. What the event loop does with each event.
    pub fn apply(&mut self, action: Action, host: &mut dyn Host) {
        let mut queue = VecDeque::from([action]);
        while let Some(a) = queue.pop_front() {
            for e in self.update(a) {
                if let Some(next) = effect::run(e, host) {
                    queue.push_back(next);
                }
            }
        }
    }

    /// [`App::apply`] with every effect run at once on this thread (jobs to their end;
    /// the terminal untouched): for tests, scripts and `antlab render`.
    pub fn dispatch(&mut self, action: Action) {
        self.apply(action, &mut Inline);
    }

    /// Handles one event of the loop the way the loop does, effects run inline.
    pub fn handle(&mut self, event: Event) {
        if let Some(a) = self.action_of(event) {
            self.dispatch(a);
        }
    }

    /// Presses a key without modifiers (for tests and scripts): the same path as a real
    /// key press.
    pub fn press(&mut self, code: ratatui::crossterm::event::KeyCode) {
        self.handle(Event::Key(code.into()));
    }

    /// Types a string key by key.
    pub fn type_str(&mut self, s: &str) {
        for c in s.chars() {
            self.handle(Event::Key(Key::typed(c).event()));
        }
    }

    /// Asks for `effect` (run by whoever applies the action; see [`App::update`]).
    pub(crate) fn effect(&mut self, effect: Effect) {
        self.pending.push(effect);
    }

    // ----- the one place where things change ----------------------------------------

    /// Applies one action and returns the effects it asks for (saves, loads, jobs,
    /// terminal actions), in order, for the caller to run. Nothing else changes the app,
    /// and `update` itself touches no file, thread or terminal; the one outside thing it
    /// reads is the clock, for the colony's per-frame time budget on [`Action::Tick`].
    #[must_use = "the effects must be run (App::apply does)"]
    pub fn update(&mut self, action: Action) -> Vec<Effect> {
        match action {
            Action::Command(c) => self.command(c),
            Action::Type(c) => {
                if let Mode::Prompt { prompt, .. } = &mut self.ui.mode {
                    prompt.text.push(c);
                }
            }
            Action::Tick => self.tick(),
            Action::Pointer(p) => self.pointer(p),
            Action::Resize(w, h) => {
                self.ui.size = (w, h);
                // A large map opens where S is (until the view is moved).
                if self.ui.view == Default::default() {
                    self.ensure_visible(self.start);
                }
                self.clamp_view();
            }
            Action::Terminated(n) => {
                self.terminated_by = Some(n);
                self.ui.quit = true;
            }
            Action::SetParam { name, value } => self.set_param_now(&name, &value),
            Action::ShowBaseline(a) => self.ui.overlays.baseline = a,
            Action::PresetChanged(r) => self.preset_file_changed(r),
            Action::PresetRemoved => self.ui.warn(format!(
                "the preset file was removed: the current values keep running ({} saves them again)",
                self.key(Command::SavePreset)
            )),
            Action::MapChanged(r) => self.map_file_changed(r),
            Action::MapRemoved => {
                self.ui.warn(format!(
                    "the map file was removed: the map in the workbench is kept ({} saves it again)",
                    self.key(Command::SaveMap)
                ));
                self.saved = None;
            }
            Action::MapSaved {
                path,
                result,
                then_quit,
            } => self.map_saved(path, result, then_quit),
            Action::PresetSaved {
                path,
                preset,
                result,
            } => self.preset_saved(path, preset, result),
            Action::PresetLoaded { path, result } => self.preset_loaded(path, result),
            Action::MapLoaded { path, result } => self.map_loaded(path, result),
            Action::Listed(l) => self.listed(l),
            Action::Job(ev) => self.job_event(ev),
            Action::FilesWritten { purpose, result } => self.files_written(purpose, result),
        }
        self.refresh_guided();
        std::mem::take(&mut self.pending)
    }

    /// Restarts the run with `seed` (after rebuilding on an edited map).
    pub(crate) fn restart(&mut self, seed: u64, what: &str) {
        self.sync();
        let at = self.log_position();
        self.colony.restart(seed);
        self.log.restart(at, seed);
        self.restart_reference(seed);
        self.run_reset();
        self.ui.run = Run::Paused;
        self.ui.say(format!("{what} (seed {seed})"));
    }

    /// Forgets what was measured about the run (after a restart or a rebuild).
    pub(crate) fn run_reset(&mut self) {
        self.pace = Pace::default();
        self.deaths = Deaths::default();
        if self.ui.run == Run::ToEnd {
            self.ui.run = Run::Running;
        }
    }

    /// Builds the colony again if the map changed, and plans the baselines anew in the
    /// background.
    pub(crate) fn sync(&mut self) {
        if !self.stale {
            return;
        }
        self.stale = false;
        let at = self.log_position();
        match Colony::new(
            &self.map.grid,
            self.start,
            self.target,
            self.colony.config().clone(),
            self.colony.seed(),
        ) {
            Ok(c) => {
                self.colony = c;
                self.log_map(at);
                self.rebuild_reference();
            }
            // S and T are kept free by every edit, so this cannot happen; say so if it does.
            Err(e) => self.ui.warn(format!("cannot run on this map: {e}")),
        }
        self.run_reset();
        self.replan_baselines();
    }

    /// Runs any effects left by direct calls (outside [`App::update`]) at once.
    fn settle(&mut self) {
        for e in std::mem::take(&mut self.pending) {
            if let Some(a) = effect::run(e, &mut Inline) {
                self.dispatch(a);
            }
        }
    }

    /// Runs the colony until its end at once, ignoring the frame budget: for tests and
    /// `antlab render`, never for the interactive loop.
    pub fn finish_now(&mut self) {
        self.sync();
        while self.step_colony(Grain::Iteration) {}
        self.settle();
        self.say_finished();
    }

    /// One grain at once, outside the interface's budget (see [`App::finish_now`]);
    /// false when the run had already finished.
    pub fn step_raw(&mut self, grain: Grain) -> bool {
        self.sync();
        let stepped = match grain {
            Grain::Run => {
                let mut any = false;
                while self.step_colony(Grain::Iteration) {
                    any = true;
                }
                any
            }
            g => self.step_colony(g),
        };
        self.settle();
        stepped
    }

    /// Runs `k` more iterations at once (see [`App::finish_now`]).
    pub fn iterations_now(&mut self, k: usize) {
        self.sync();
        for _ in 0..k {
            if !self.step_colony(Grain::Iteration) {
                break;
            }
        }
        self.settle();
    }

    /// Validates `name = value` and applies it live, or refuses it with the reason (what
    /// typing a value does).
    pub fn set_param(&mut self, name: &str, value: &str) {
        self.dispatch(Action::SetParam {
            name: name.into(),
            value: value.into(),
        });
    }

    /// A preset file changed on disk (what the watcher reports).
    pub fn apply_preset(&mut self, preset: Result<Preset, crate::fsio::SourceError>) {
        self.dispatch(Action::PresetChanged(preset));
    }

    /// The map file changed on disk (what the watcher reports).
    pub fn apply_map(&mut self, map: Result<Map, crate::fsio::SourceError>) {
        self.dispatch(Action::MapChanged(map));
    }
}

/// Resolves S and T: the given ones, else the map's, else the top-left and bottom-right
/// free cells (SPEC 2, [`crate::grid::problem::place`]). The flag is true when any was
/// placed automatically.
pub(crate) fn endpoints(
    map: &Map,
    start: Option<Pos>,
    target: Option<Pos>,
) -> Option<(Pos, Pos, bool)> {
    let (start, target) = (start.or(map.start), target.or(map.target));
    let placed = start.is_none() || target.is_none();
    crate::grid::problem::place(&map.grid, start, target).map(|(s, t)| (s, t, placed))
}

/// Colour unless NO_COLOR is set to a non-empty value (https://no-color.org).
pub fn color_wanted() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}

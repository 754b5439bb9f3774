//! The workbench: a router over the components that own its state ([`super::model`]) and
//! the interface's own state ([`Ui`]). [`App::update`] is the one way anything of it
//! changes: it routes an action to the component it concerns, handing it a [`Ctx`] (its
//! messages, pop-ups, effects and jobs), and carries what that change means for the
//! others — an edited map rebuilds the colonies and plans the baselines again, a changed
//! setting asks for a new guided optimum. `update` does no I/O: saves, loads, background
//! jobs, terminal actions and exports come back from it as [`Effect`]s for the caller to
//! run ([`App::apply`] runs them with a [`Host`], drawing what an export asks for). The
//! other `pub fn`s that change the app (`press`, `set_keymap`, `finish_now`, …) are
//! actions dispatched through `update`. Drawing only reads the app, through its
//! [`Scene`]. (The `ui` field is public so tests and renderers can read the interface
//! state; the workbench itself never writes it from outside `update`.)

use super::action::{Action, AtOnce, Command, Event, Setting};
use super::command::Answer;
use super::ctx::{Ctx, Outbox, job_running};
use super::effect::{self, Effect, Host, Inline, TerminalEffect, Written};
use super::export;
use super::jobs::{JobEvent, JobResult, REBUILD_JOB};
use super::keymap::{Key, Keymap, Scope};
use super::layout::{Areas, Viewport, help_layout, param_at};
use super::mode::{Listing, Mode, PickerKind, PresetEntry, Prompt, PromptKind, Question};
use super::model::baselines::Baselines;
use super::model::bench::{self, Bench, Deaths};
use super::model::guided::Guided;
use super::model::inspector::Inspect;
use super::model::landscape::{LANDSCAPE_JOB, LandscapeInputs};
use super::model::landscape_view::LandscapeView;
use super::model::log::Log;
use super::model::preset::{LoadedPreset, transitions};
use super::model::rebuild::BACKGROUND_CELLS;
use super::model::reference::MapView;
use super::model::timeline::{Goal, Replayed};
use super::model::verdict::{VerdictInputs, VerdictResult};
use super::model::workspace::{Replaced, Workspace, bresenham};
use super::svg::{self, Figure};
use super::ui::{Run, Ui};
use super::view::Scene;
use crate::colony::registry::{PARAMS, ParamSpec, Value};
use crate::colony::{Colony, ColonyError, Config, GapSplit, Grain, GuidedOptimum, Variant};
use crate::fsio::SourceError;
use crate::grid::{Map, Pos, Problem};
use crate::preset::watch::WatchEvent;
use crate::preset::{Preset, builtin};
use crate::search::{Algo, SearchResult};
use crate::tuning_log::{PresetLabel, Recorder, TuningLog};
use ratatui::layout::Rect;
use std::borrow::Cow;
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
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

/// A component's [`Ctx`] from the app's keymap, interface state and outbox.
macro_rules! cx {
    ($app:expr) => {
        &mut Ctx::new(&$app.keymap, &mut $app.ui, &mut $app.outbox)
    };
}

pub struct App {
    workspace: Workspace,
    baselines: Baselines,
    bench: Bench,
    preset: LoadedPreset,
    guided: Guided,
    landscape: LandscapeView,
    keymap: Keymap,
    outbox: Outbox,
    /// Where the export key writes.
    export_dir: PathBuf,
    /// The panic key panics (see [`Setting::TestPanic`]).
    test_panic: bool,
    /// The signal that ended the workbench, if one did.
    terminated_by: Option<i32>,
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
        let log = Log::new(&problem, &preset, preset_path.as_deref(), &config, seed);
        let placed = problem.source.placed;
        let workspace = Workspace::new(problem);
        let colony = bench::colony(&workspace, config, seed)?;
        let (start, target) = (workspace.start(), workspace.target());
        let mut ui = Ui::new(start);
        ui.color = color_wanted();
        let baselines = Baselines::planned(
            workspace.grid(),
            start,
            target,
            colony.config().params.diagonal,
        );
        let mut app = App {
            baselines,
            bench: Bench::new(colony, log),
            preset: LoadedPreset::new(&preset, preset_path),
            workspace,
            guided: Guided::default(),
            landscape: LandscapeView::default(),
            keymap: Keymap::defaults(),
            outbox: Outbox::default(),
            export_dir: PathBuf::from(export::EXPORT_DIR),
            test_panic: false,
            terminated_by: None,
            ui,
        };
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
            self.workspace.name(),
            self.preset.label(),
            self.bench.seed(),
            self.key(Command::Help),
        );
        self.ui.say(text);
    }

    /// The bundled map with the msaaco preset and seed 1: what `antlab` opens.
    pub fn bundled() -> App {
        let preset = builtin::builtin("msaaco").unwrap_or_default();
        App::new(AppSetup::bundled(preset)).expect("the bundled map and preset are valid")
    }

    // ----- read-only view -----------------------------------------------------------

    /// What a frame is drawn from.
    pub fn scene(&self) -> Scene<'_> {
        Scene {
            workspace: &self.workspace,
            baselines: &self.baselines,
            bench: &self.bench,
            preset: &self.preset,
            guided: &self.guided,
            landscape: &self.landscape,
            keymap: &self.keymap,
            ui: &self.ui,
            message: Cow::Borrowed(&self.ui.message),
            interactive: self.ui.interactive,
        }
    }

    pub fn keymap(&self) -> &Keymap {
        &self.keymap
    }

    /// The key of a command as shown, for messages ("e edits the map"): the one that
    /// works on the screen under the message.
    pub fn key(&self, command: Command) -> String {
        self.keymap.label_for(command, &self.ui.mode)
    }

    pub fn colony(&self) -> &Colony {
        self.bench.colony()
    }

    pub fn map(&self) -> &Map {
        self.workspace.map()
    }

    pub fn map_name(&self) -> &str {
        self.workspace.name()
    }

    pub fn start(&self) -> Pos {
        self.workspace.start()
    }

    pub fn target(&self) -> Pos {
        self.workspace.target()
    }

    pub fn preset_name(&self) -> &str {
        self.preset.name()
    }

    /// How titles and messages name the preset: its file when it came from one, else its
    /// (shipped) name.
    pub fn preset_label(&self) -> String {
        self.preset.label()
    }

    /// True when the running switches are no longer the loaded preset's (a variant key).
    pub fn switches_changed(&self) -> bool {
        self.bench.config().strategies != self.preset.config().strategies
    }

    /// The values of the preset loaded (what the panel compares with).
    pub fn preset_config(&self) -> &Config {
        self.preset.config()
    }

    pub fn preset_path(&self) -> Option<&Path> {
        self.preset.path()
    }

    pub fn map_path(&self) -> Option<&Path> {
        self.workspace.path()
    }

    /// `config` in words: the loaded preset's label, with the values that differ from it.
    pub fn config_label(&self, config: &Config) -> String {
        self.preset.config_label(config)
    }

    /// The map differs from its file (or has none yet).
    pub fn is_dirty(&self) -> bool {
        self.workspace.is_dirty()
    }

    /// The map changed and the colony has not been rebuilt on it yet.
    pub fn is_stale(&self) -> bool {
        self.workspace.is_stale()
    }

    /// The baselines are being planned again for the map as it is now.
    pub fn baselines_pending(&self) -> bool {
        self.baselines.pending()
    }

    /// Every baseline's result (in [`Algo::ALL`] order) for the map as it was last planned.
    pub fn baselines(&self) -> &[SearchResult] {
        self.baselines.all()
    }

    pub fn baseline(&self, algo: Algo) -> Option<&SearchResult> {
        self.baselines.get(algo)
    }

    /// Where this run's ants died so far.
    pub fn deaths(&self) -> &Deaths {
        self.bench.deaths()
    }

    /// The signal that ended the workbench (its number), if one did.
    pub fn terminated_by(&self) -> Option<i32> {
        self.terminated_by
    }

    pub fn should_quit(&self) -> bool {
        self.ui.quit
    }

    /// The reference colony A, when one is pinned.
    pub fn reference(&self) -> Option<&Colony> {
        self.bench.reference().colony()
    }

    /// A's settings, when one is pinned.
    pub fn reference_config(&self) -> Option<&Config> {
        self.bench.reference().config()
    }

    /// What the map panel shows (always B without a reference).
    pub fn map_view(&self) -> MapView {
        self.bench.reference().map_view()
    }

    /// The colony the map panel draws: A when it shows A, else B.
    pub fn map_colony(&self) -> &Colony {
        self.bench.reference().shown(self.bench.colony())
    }

    /// What a verdict now would compare.
    pub fn verdict_inputs(&self) -> VerdictInputs {
        self.scene().verdict_inputs()
    }

    /// The verdict under way, if any.
    pub fn verdict_running(&self) -> bool {
        job_running(&self.ui, super::model::reference::VERDICT_JOB)
    }

    /// The last verdict that finished.
    pub fn last_verdict(&self) -> Option<&VerdictResult> {
        self.bench.reference().last_verdict()
    }

    /// The landscape view's state (its last grid, cursor and metric).
    pub fn landscape(&self) -> &LandscapeView {
        &self.landscape
    }

    /// A landscape is being computed.
    pub fn landscape_running(&self) -> bool {
        job_running(&self.ui, LANDSCAPE_JOB)
    }

    /// The guided optimum of the setting in force, once computed (and the A* length).
    pub fn guided_optimum(&self) -> Option<(&GuidedOptimum, Option<f64>)> {
        self.guided.optimum(self.scene().guided_for())
    }

    /// The gap split of the current best (`None` until the guided optimum is known).
    pub fn gap_split_now(&self) -> Option<GapSplit> {
        self.scene().gap_split_now()
    }

    /// The tuning log so far.
    pub fn tuning_log(&self) -> &Recorder {
        self.bench.log().recorder()
    }

    /// The iterations of this run's changes, for the chart's marks.
    pub fn change_iterations(&self) -> Vec<usize> {
        self.bench.log().change_iterations()
    }

    /// How results name the preset now.
    fn preset_now(&self) -> PresetLabel {
        PresetLabel {
            name: self.preset.label(),
            file: self.preset.path().map(Path::to_path_buf),
        }
    }

    /// The log as `P` saves it: up to where the colony is now.
    pub fn tuning_log_now(&self) -> TuningLog {
        self.bench
            .log()
            .now(self.bench.position(), self.preset_now())
    }

    /// The run's result as `antlab run --json` prints it (without the wall time): what
    /// `antlab run --replay` prints for the saved log.
    pub fn result_json(&self) -> String {
        self.bench
            .log()
            .result_json(self.bench.colony(), &self.preset_now())
    }

    pub fn export_dir(&self) -> &Path {
        &self.export_dir
    }

    /// `MAP-PRESET-seedN-kK`: what the exported files are called (before the extension).
    pub fn export_stem(&self) -> String {
        export::stem(&self.scene())
    }

    /// The cursor cell as the paper numbers it: `n=25 (4.5, 7.5)` (SPEC 1).
    pub fn cursor_info(&self) -> String {
        self.workspace.cursor_info(self.ui.editor.cursor)
    }

    /// The layout of the terminal size the app was last told about.
    pub fn areas(&self) -> Areas {
        self.ui.view.areas(self.ui.size, self.workspace.grid())
    }

    pub fn areas_in(&self, area: Rect) -> Areas {
        self.ui.view.areas_in(area, self.workspace.grid())
    }

    /// The viewport of the map panel at `map_area` (origin clamped to the map).
    pub fn viewport_in(&self, map_area: Rect) -> Viewport {
        self.ui.view.viewport_in(map_area, self.workspace.grid())
    }

    /// The viewport for the current terminal size.
    pub fn viewport(&self) -> Viewport {
        self.ui.view.viewport(self.ui.size, self.workspace.grid())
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
            Event::Io(a) => *a,
        })
    }

    /// What a key does in the current mode: its binding, else text for a prompt, else
    /// closing the help (any unbound key closes it).
    fn key_action(&self, key: Key) -> Option<Action> {
        let mode = Scope::of(&self.ui.mode);
        let command = self.keymap.command(mode, key);
        // On a terminal too small to show the workbench only quitting acts (and answering
        // the quit's question, which the notice shows).
        if self.areas().too_small {
            return match (command, &self.ui.mode) {
                (Some(c @ (Command::Quit | Command::ForceQuit)), _) => Some(Action::Command(c)),
                (Some(c @ Command::Answer(_)), Mode::Question { .. }) => Some(Action::Command(c)),
                (Some(Command::Cancel), Mode::Question { .. }) => {
                    Some(Action::Command(Command::Cancel))
                }
                _ => None,
            };
        }
        match command {
            Some(Command::TestPanic) if !self.test_panic => None,
            Some(c) => Some(Action::Command(c)),
            None => match &self.ui.mode {
                Mode::Prompt { .. } | Mode::Picker { .. } | Mode::Palette { .. } => {
                    key.typed_char().map(Action::Type)
                }
                Mode::Help { .. } => Some(Action::Command(Command::CloseHelp)),
                Mode::Verdict { .. } => Some(Action::Command(Command::CloseVerdict)),
                _ => None,
            },
        }
    }

    /// Applies `action` and then every effect it asks for, with `host` running them,
    /// until nothing more comes back. What the event loop does with each event. An export
    /// is drawn here, from the app as the action left it.
    pub fn apply(&mut self, action: Action, host: &mut dyn Host) {
        let mut queue = VecDeque::from([action]);
        while let Some(a) = queue.pop_front() {
            for e in self.update(a) {
                let e = match e {
                    Effect::Export(x) => {
                        let (w, h) = x.size;
                        let frame = export::to_text(&export::printed(&*self, w, h));
                        let figure = svg::figure(&*self, &Figure::of(&x.overlays));
                        x.with_pictures(frame, figure)
                    }
                    e => e,
                };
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

    /// Uses `keymap` (the defaults with a user's `keys.ron`) from now on.
    pub fn set_keymap(&mut self, keymap: Keymap) {
        self.dispatch(Action::Set(Setting::Keymap(Box::new(keymap))));
    }

    /// Exports go to `dir` from now on.
    pub fn set_export_dir(&mut self, dir: PathBuf) {
        self.dispatch(Action::Set(Setting::ExportDir(dir)));
    }

    /// Makes the panic key panic, for the pseudo-terminal tests of the panic hook (the
    /// binary does this only when `ANTLAB_TEST_PANIC=1`; nothing else does).
    pub fn enable_test_panic(&mut self) {
        self.dispatch(Action::Set(Setting::TestPanic));
    }

    /// Runs the colony until its end at once, ignoring the frame budget: for tests and
    /// `antlab render`, never for the interactive loop.
    pub fn finish_now(&mut self) {
        self.dispatch(Action::AtOnce(AtOnce::ToEnd));
    }

    /// One grain at once, outside the interface's budget (see [`App::finish_now`]);
    /// false when the run had already finished.
    pub fn step_raw(&mut self, grain: Grain) -> bool {
        let finished = !self.is_stale() && self.colony().is_finished();
        self.dispatch(Action::AtOnce(AtOnce::Steps(grain, 1)));
        !finished
    }

    /// Runs `k` more iterations at once (see [`App::finish_now`]).
    pub fn iterations_now(&mut self, k: usize) {
        self.dispatch(Action::AtOnce(AtOnce::Steps(Grain::Iteration, k)));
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
    pub fn apply_preset(&mut self, preset: Result<Preset, SourceError>) {
        self.dispatch(Action::PresetChanged(preset));
    }

    /// The map file changed on disk (what the watcher reports).
    pub fn apply_map(&mut self, map: Result<Map, crate::fsio::SourceError>) {
        self.dispatch(Action::MapChanged(map));
    }

    // ----- the one place where things change ----------------------------------------

    /// Applies one action and returns the effects it asks for (saves, loads, jobs,
    /// terminal actions, exports), in order, for the caller to run. Nothing else changes
    /// the app, and `update` itself touches no file, thread or terminal; the one outside
    /// thing it reads is the clock, for the colony's per-frame time budget on
    /// [`Action::Tick`] and a background job's time left.
    #[must_use = "the effects must be run (App::apply does)"]
    pub fn update(&mut self, action: Action) -> Vec<Effect> {
        // A setting or a warning changes nothing a guided optimum depends on.
        let refresh = !matches!(action, Action::Set(_) | Action::Warn(_));
        match action {
            Action::Command(c) => self.command(c),
            Action::Type(c) if self.ui.mode.picker().is_some() => {
                self.ui.edit_filter(|f| f.push(c));
            }
            Action::Type(c) => {
                self.ui.edit_prompt(|t| t.push(c));
                self.ui.edit_query(|q| q.push(c));
            }
            Action::Tick => self.tick(),
            Action::Pointer(p) => self.pointer(p),
            Action::Resize(w, h) => {
                self.ui.size = (w, h);
                // A large map opens where S is (until the view is moved).
                if self.ui.view == Default::default() {
                    self.ensure_visible(self.workspace.start());
                }
                self.clamp_view();
            }
            Action::Terminated(n) => {
                self.terminated_by = Some(n);
                self.ui.quit = true;
            }
            Action::SetParam { name, value } => self.set_param_text(&name, &value),
            Action::AtOnce(at) => self.at_once(at),
            Action::Set(s) => self.set(s),
            Action::Warn(w) => self.ui.warn(w),
            Action::PresetChanged(r) => {
                if self.preset.is_news(&r) {
                    let label = self.preset.label();
                    self.apply_preset_as(r, &label, "reloaded", true);
                }
            }
            Action::PresetRemoved => self.ui.warn(format!(
                "the preset file was removed: the current values keep running ({} saves them again)",
                self.key(Command::SavePreset)
            )),
            Action::MapChanged(r) => {
                if self.workspace.file_changed(r, cx!(self)) == Replaced::Installed {
                    self.map_replaced("the map file changed: reloaded, run restarted");
                }
            }
            Action::MapRemoved => {
                self.ui.warn(format!(
                    "the map file was removed: the map in the workbench is kept ({} saves it again)",
                    self.key(Command::SaveMap)
                ));
                self.workspace.file_removed();
            }
            Action::MapSaved {
                path,
                result,
                then_quit,
            } => {
                if self.workspace.saved(path, result, cx!(self)) && then_quit {
                    self.ui.quit = true;
                }
            }
            Action::PresetSaved {
                path,
                preset,
                result,
            } => {
                if self.preset.saved(&path, preset, result, cx!(self)) {
                    Log::save_beside(&path, &self.tuning_log_now(), cx!(self));
                    self.effect(Effect::WatchPreset(Some(path)));
                }
            }
            Action::PresetLoaded { path, result } => self.preset_loaded(path, result),
            Action::MapLoaded { path, result } => {
                let opened = self.workspace.map_loaded(path, result, cx!(self));
                if let Some(o) = opened {
                    self.map_opened(o);
                }
            }
            Action::Listed(l) => self.listed(l),
            Action::Job(ev) => self.job_event(ev),
            Action::FilesWritten { purpose, result } => self.files_written(purpose, result),
        }
        if refresh {
            self.refresh_guided();
        }
        self.bench.cancel_stale_jump(cx!(self));
        self.outbox.take()
    }

    /// Asks for `effect` (run by whoever applies the action).
    fn effect(&mut self, effect: Effect) {
        cx!(self).effect(effect);
    }

    fn set(&mut self, setting: Setting) {
        match setting {
            Setting::Keymap(k) => {
                self.keymap = *k;
                if self.ui.message.text.ends_with("lists every key") {
                    self.greet();
                }
            }
            Setting::ExportDir(dir) => self.export_dir = dir,
            Setting::TestPanic => self.test_panic = true,
            Setting::Color(on) => self.ui.color = on,
            Setting::Interactive(on) => self.ui.interactive = on,
            Setting::Overlays(o) => self.ui.overlays = o,
        }
    }

    /// What a key's command does: routed to the component it concerns.
    fn command(&mut self, c: Command) {
        let cursor = self.ui.editor.cursor;
        match c {
            Command::ForceQuit => self.ui.quit = true,
            Command::Suspend => self.effect(Effect::Terminal(TerminalEffect::Suspend {
                mouse: self.ui.mouse,
            })),
            Command::Redraw => self.effect(Effect::Terminal(TerminalEffect::Redraw)),
            Command::Help => self.ui.open_help(),
            Command::CloseHelp | Command::CloseVerdict => self.ui.close_popup(),
            Command::Inspect => self.inspect(None),
            Command::ToggleLiveEdits => {
                let on = self.bench.toggle_live_edits();
                self.ui.say(if on {
                    "live edits on: an edit keeps the pheromone and the iteration (only ants on changed cells restart)"
                } else {
                    "live edits off: an edit restarts the run on the new map (same seed)"
                });
            }
            Command::HelpScroll(d) => {
                let (w, h) = self.ui.size;
                let max = help_layout(Rect::new(0, 0, w, h), &self.keymap.help_rows()).max_scroll();
                self.ui.scroll_help(d, max);
            }
            Command::Quit => self.quit(),
            Command::ToggleEdit => self.toggle_edit(),
            Command::SaveMap => self.workspace.save(false, cx!(self)),
            Command::SaveMapAs => self.workspace.ask_save_as(cx!(self)),
            Command::SavePreset => self.preset.ask_path(cx!(self)),
            Command::OpenPresets => self.preset.open_list(cx!(self)),
            Command::OpenMaps => self.workspace.open_maps(cx!(self)),
            Command::Zoom => self.zoom(),
            Command::CentreOn(start) => {
                let p = if start {
                    self.workspace.start()
                } else {
                    self.workspace.target()
                };
                let size = self.ui.size;
                self.ui.view.centre_on(p, size, self.workspace.grid());
                self.ui.editor.cursor = p;
            }
            Command::Toggle(o) => self.ui.toggle_overlay(o),
            Command::CycleBaseline => self.cycle_baseline(),
            Command::Scroll(dr, dc) => {
                let size = self.ui.size;
                self.ui.view.scroll(dr, dc, size, self.workspace.grid());
            }
            Command::Cancel => self.cancel(),
            Command::MouseCapture => self.toggle_mouse(),
            Command::Messages => self.ui.open_messages(),
            Command::TuningLog => {
                let rows = self.bench.log().rows();
                let last = rows.len() - 1;
                self.ui.open_picker(PickerKind::TuningLog(rows), last);
            }
            Command::Export => self.export(),
            Command::TestPanic => {
                if self.test_panic {
                    panic!("ANTLAB_TEST_PANIC test hook: `!` pressed");
                }
            }
            Command::ToggleRun => self.toggle_run(),
            Command::Step(g) => self.step_now(g),
            Command::RunToEnd => self.run_to_end(),
            Command::StepBack(g) => self.step_back(g),
            Command::GoToIteration => {
                let k = self.bench.colony().iterations_done().to_string();
                self.ui.open_prompt(PromptKind::GoToIteration, &k);
            }
            Command::Restart => self.restart(self.bench.seed(), "restarted"),
            Command::RestartNewSeed => {
                let seed = self.bench.seed().wrapping_add(1);
                self.restart(seed, "restarted with a new seed");
            }
            Command::Faster => self.ui.change_speed(1),
            Command::Slower => self.ui.change_speed(-1),
            Command::Variant(v) => self.set_variant(v),
            Command::SelectParam(d) => {
                let n = PARAMS.len() as i32;
                self.ui.selected = (self.ui.selected as i32 + d).rem_euclid(n) as usize;
            }
            Command::ChangeParam(d) => {
                let spec = self.selected_spec();
                let value = spec.stepped(self.bench.config(), d);
                self.set_param_value(spec.name, value);
            }
            Command::TypeParam => {
                let spec = self.selected_spec();
                let current = spec.get(self.bench.config()).to_string();
                self.ui.open_prompt(PromptKind::Param(spec.name), &current);
            }
            Command::ResetParam => self.reset_param(),
            Command::ResetParams => self.reset_params(),
            Command::PinReference => self.pin_reference(),
            Command::DropReference => self.bench.drop_reference(cx!(self)),
            Command::CycleMapView => self.bench.reference_mut().cycle_view(cx!(self)),
            Command::Verdict => self.verdict(),
            Command::VerdictSeeds => self.bench.reference().ask_seeds(cx!(self)),
            Command::Landscape => {
                let first = self.selected_spec();
                self.landscape.ask_second(first, cx!(self));
            }
            Command::LandscapeMove(dx, dy) => self.landscape.move_cursor(dx, dy),
            Command::LandscapeMetric => self.landscape.cycle_metric(cx!(self)),
            Command::LandscapeApply => self.landscape_apply(),
            Command::LandscapeSeeds => self.landscape.ask_seeds(cx!(self)),
            Command::MoveCursor(dr, dc) => {
                let p = self.workspace.moved(cursor, dr, dc);
                self.ui.editor.cursor = p;
                self.ensure_visible(p);
                self.ui.say(self.workspace.cursor_info(p));
            }
            Command::ToggleObstacle => self.workspace.toggle_obstacle(cursor, cx!(self)),
            Command::PutStart => self.workspace.put_endpoint(cursor, true, cx!(self)),
            Command::PutTarget => self.workspace.put_endpoint(cursor, false, cx!(self)),
            Command::Undo => {
                if self.workspace.undo(cx!(self)) {
                    self.ui.editor.cursor = self.workspace.start();
                    self.clamp_view();
                }
            }
            Command::ClearMap => self.workspace.clear(cx!(self)),
            Command::ToggleEraser => {
                let e = &mut self.ui.editor;
                e.eraser = !e.eraser;
                let tool = if e.eraser { "erase" } else { "paint" };
                self.ui.say(format!(
                    "mouse tool: {tool} (the right button or shift always erases)"
                ));
            }
            Command::NewMap => self.ui.open_prompt(PromptKind::NewMap, "40x40"),
            Command::RandomMap => self.workspace.ask_random_map(cx!(self)),
            Command::PickerMove(d) => self.ui.move_picker(d),
            Command::PickerPage(d) => self.ui.page_picker(d),
            Command::PickerBackspace => self.ui.edit_filter(|f| {
                f.pop();
            }),
            Command::PickerChoose => self.choose(),
            Command::PromptSubmit => self.submit_prompt(),
            Command::PromptBackspace => self.ui.edit_prompt(|t| {
                t.pop();
            }),
            Command::PromptClear => self.ui.edit_prompt(String::clear),
            Command::Answer(a) => self.answer(a),
            Command::Palette => self.ui.open_palette(),
            Command::PaletteMove(d) => {
                let n = match &self.ui.mode {
                    Mode::Palette { palette, back } => {
                        super::palette::shown(&self.keymap, *back, &palette.query).len()
                    }
                    _ => 0,
                };
                self.ui.move_palette(d, n);
            }
            Command::PaletteBackspace => self.ui.edit_query(|q| {
                q.pop();
            }),
            Command::PaletteRun => self.run_palette(),
        }
    }

    /// Runs the palette's chosen action as its key would, from the mode under the palette.
    fn run_palette(&mut self) {
        let Mode::Palette { palette, back } = &self.ui.mode else {
            return;
        };
        let chosen = super::palette::shown(&self.keymap, *back, &palette.query)
            .get(palette.selected)
            .map(|b| b.command);
        self.ui.close_popup();
        match chosen {
            Some(c) => self.command(c),
            None => self.ui.say("no action matches"),
        }
    }

    // ----- what one component's change means for the others ------------------------

    /// Builds the colonies again if the map changed, now (a rebuild under way in the
    /// background is replaced: what follows acts on the colony of the map shown), and
    /// plans the baselines anew in the background.
    fn sync(&mut self) {
        let pending = job_running(&self.ui, REBUILD_JOB);
        if !self.workspace.take_stale() && !pending {
            return;
        }
        if pending {
            cx!(self).cancel_jobs_named(REBUILD_JOB);
        }
        self.bench.rebuild(&self.workspace, cx!(self));
        self.replan_baselines();
    }

    /// [`App::sync`] for a frame: on a large map the colonies are rebuilt in the
    /// background (the colony waits for it, the frame does not).
    fn sync_in_frame(&mut self) {
        if self.workspace.grid().len() <= BACKGROUND_CELLS {
            return self.sync();
        }
        if !self.workspace.take_stale() {
            return;
        }
        cx!(self).cancel_jobs_named(REBUILD_JOB);
        self.bench.rebuild_in_background(&self.workspace, cx!(self));
        self.replan_baselines();
    }

    fn replan_baselines(&mut self) {
        let ws = &self.workspace;
        let rule = self.bench.config().params.diagonal;
        self.baselines
            .replan(ws.grid(), ws.start(), ws.target(), rule, cx!(self));
    }

    /// Starts a guided-optimum job when the map, S, T or the guidance setting changed
    /// since the last one; after every action.
    fn refresh_guided(&mut self) {
        if self.workspace.is_stale() {
            return; // the map is rebuilt on the next frame, with a new generation
        }
        let now = self.scene().guided_for();
        let (grid, config) = (self.workspace.grid(), self.bench.config());
        self.guided.refresh(now, grid, config, cx!(self));
    }

    /// Restarts the run with `seed` (after rebuilding on an edited map).
    fn restart(&mut self, seed: u64, what: &str) {
        self.sync();
        self.bench.restart(seed, cx!(self));
        self.ui.run = Run::Paused;
        self.ui.say(format!("{what} (seed {seed})"));
    }

    /// Applies a validated configuration (after rebuilding on an edited map).
    fn apply_config(&mut self, next: Config, what: &str) {
        self.sync();
        if self.bench.reconfigure(next, what, cx!(self)) {
            self.replan_baselines();
        }
    }

    /// The workspace took a map from its file: the colonies run on it, the view keeps it
    /// in sight.
    fn map_replaced(&mut self, what: &str) {
        self.keep_cursor_on_map();
        self.sync();
        self.ui.say(format!("{what} (seed {})", self.bench.seed()));
    }

    /// The workspace opened another map: the colonies run on it, the view starts at S.
    fn map_opened(&mut self, opened: super::model::workspace::Opened) {
        self.keep_cursor_on_map();
        self.sync();
        let (s, t) = (self.workspace.start(), self.workspace.target());
        self.ui.view = Default::default();
        self.ui.editor.cursor = s;
        let size = self.ui.size;
        self.ui
            .view
            .centre_on_ends(s, t, size, self.workspace.grid());
        self.ui
            .say(opened.message(s, self.workspace.target(), self.bench.seed()));
    }

    fn keep_cursor_on_map(&mut self) {
        if !self.workspace.grid().contains(self.ui.editor.cursor) {
            self.ui.editor.cursor = self.workspace.start();
        }
        self.clamp_view();
    }

    fn clamp_view(&mut self) {
        let size = self.ui.size;
        self.ui.view.clamp(size, self.workspace.grid());
    }

    fn ensure_visible(&mut self, p: Pos) {
        let size = self.ui.size;
        self.ui.view.ensure_visible(p, size, self.workspace.grid());
    }

    // ----- tuning -------------------------------------------------------------------

    fn selected_spec(&self) -> &'static ParamSpec {
        &PARAMS[self.ui.selected.min(PARAMS.len() - 1)]
    }

    /// Parses a typed `name = value` and applies it live, or refuses it with the reason.
    fn set_param_text(&mut self, name: &str, text: &str) {
        match self.bench.with_text(name, text) {
            Ok((next, what)) => self.apply_config(next, &what),
            Err(refusal) => self.ui.warn(refusal),
        }
    }

    /// Validates `name = value` and applies it live, or refuses it with the reason.
    pub fn set_param_value(&mut self, name: &str, value: Value) {
        match self.bench.with_value(name, value) {
            Ok((next, what)) => self.apply_config(next, &what),
            Err(refusal) => self.ui.warn(refusal),
        }
    }

    /// `1`–`5`: the Table 1 variant's switches, keeping every number.
    fn set_variant(&mut self, v: Variant) {
        let mut next = self.bench.config().clone();
        next.strategies = v.strategies();
        self.apply_config(next, &format!("variant {}", v.name()));
    }

    /// The selected parameter back to the preset's value.
    fn reset_param(&mut self) {
        let spec = self.selected_spec();
        let want = spec.get(self.preset.config());
        if spec.get(self.bench.config()) == want {
            self.ui.say(format!(
                "{} = {want} already (the preset's value)",
                spec.name
            ));
            return;
        }
        self.set_param_value(spec.name, want);
    }

    /// Every parameter back to the preset's values.
    fn reset_params(&mut self) {
        let next = self.preset.config().clone();
        let changes = transitions(self.bench.config(), &next);
        if changes.is_empty() {
            self.ui.say(format!(
                "every value is the preset's already ({})",
                self.preset.label()
            ));
            return;
        }
        let what = format!("reset to the preset: {}", changes.join(", "));
        self.apply_config(next, &what);
    }

    /// A preset (loaded or reloaded, `done` says which) applied like key presses: numbers
    /// live, a restart only when a switch changed; a broken one shows its error and the
    /// last good values keep running. `touched_only` (a reload of the file): only the
    /// fields the file change touched are applied, a live change of another stays. True
    /// when it was valid (applied, or equal to the running values).
    fn apply_preset_as(
        &mut self,
        preset: Result<Preset, SourceError>,
        label: &str,
        done: &str,
        touched_only: bool,
    ) -> bool {
        let preset = match preset {
            Ok(p) => p,
            Err(e) => {
                // The position first: a long path must not push it off the line.
                self.ui.warn(format!(
                    "{e} — preset not applied, the last good values keep running"
                ));
                return false;
            }
        };
        let next = if touched_only {
            self.preset
                .reloaded_onto(&preset.config(), self.bench.config())
        } else {
            preset.config()
        };
        if let Err(e) = next.validate() {
            self.ui.warn(format!(
                "preset {label}: {e} — not applied, the last good values keep running"
            ));
            return false;
        }
        let changes = transitions(self.bench.config(), &next);
        self.preset.loaded(&preset);
        if changes.is_empty() {
            self.ui
                .say(format!("preset {label} {done}: nothing changed"));
            return true;
        }
        let what = format!("preset {label} {done}: {}", changes.join(", "));
        self.apply_config(next, &what);
        true
    }

    /// A preset file read for the picker: applied like a live reload and watched from now
    /// on; a broken file shows its error and keeps the current values.
    fn preset_loaded(&mut self, path: PathBuf, result: Result<Preset, SourceError>) {
        self.preset.forget_own_save();
        match result {
            Ok(p) => {
                if self.apply_preset_as(Ok(p), &path.display().to_string(), "loaded", false) {
                    self.preset.set_path(Some(path), cx!(self));
                }
            }
            Err(e) => self.ui.warn(format!(
                "{e} — preset not loaded, the current values keep running ({} lists the presets again)",
                self.key(Command::OpenPresets)
            )),
        }
    }

    // ----- the reference A ----------------------------------------------------------

    /// Pins the live settings and seed as A (again: B becomes the new A); both colonies
    /// restart together from iteration 1 with the same seed.
    fn pin_reference(&mut self) {
        self.sync();
        if let Some(what) = self.bench.pin(&self.workspace, &self.preset, cx!(self)) {
            let seed = self.bench.seed();
            self.bench.restart_pinned(seed, cx!(self));
            self.ui.run = Run::Paused;
            self.ui.say(format!("{what} (seed {seed})"));
        }
    }

    /// The verdict key: the last verdict again, or a new one in the background.
    fn verdict(&mut self) {
        if self.verdict_running() {
            self.ui.warn(format!(
                "a verdict is running (progress below; {} cancels it)",
                self.key(Command::Cancel)
            ));
            return;
        }
        self.sync();
        let inputs = self.scene().verdict_inputs();
        let diagonal = inputs.b.params.diagonal;
        let ws = &self.workspace;
        let cx = cx!(self);
        self.bench
            .reference_mut()
            .verdict(inputs, || ws.problem(diagonal), cx);
    }

    /// The landscape of the selected parameter × `second` around the live settings.
    fn open_landscape(&mut self, first: &str, second: &str) {
        let (Some(x), Some(y)) = (
            crate::colony::registry::find(first),
            crate::colony::registry::find(second),
        ) else {
            return;
        };
        self.sync();
        let live = self.bench.config();
        let inputs = LandscapeInputs::around(
            (self.workspace.name(), self.baselines.generation()),
            live,
            (x, y),
            self.bench.seed(),
            self.landscape.seeds(),
        );
        let diagonal = live.params.diagonal;
        let ws = &self.workspace;
        let cx = cx!(self);
        self.landscape.start(inputs, || ws.problem(diagonal), cx);
    }

    /// Enter in the landscape: B takes the cursor cell's two values (one log entry).
    fn landscape_apply(&mut self) {
        match self.landscape.cursor_config(self.bench.config()) {
            Ok((next, what)) => self.apply_config(next, &what),
            Err(why) => self.ui.warn(format!("not set: {why}")),
        }
    }

    // ----- running ------------------------------------------------------------------

    /// One frame passed: rebuild on an edited map, and run within the budget (in edit mode
    /// too with live edits on).
    fn tick(&mut self) {
        self.sync_in_frame();
        let editing = self.ui.mode.is_editing() && !self.bench.live_edits();
        if !self.ui.running() || editing || job_running(&self.ui, REBUILD_JOB) {
            return;
        }
        let (speed, now) = (self.ui.speed(), self.scene().guided_for());
        let (guided, grid) = (&self.guided, self.workspace.grid());
        let cx = cx!(self);
        self.bench
            .frame(speed, &mut |b| guided.tell_if_all_died(now, b, grid, cx));
        self.follow_moving_ant();
        if self.bench.colony().is_finished() {
            self.ui.run = Run::Paused;
            self.bench.say_finished(cx!(self));
        }
    }

    /// One move, ant or iteration now.
    fn step_now(&mut self, grain: Grain) {
        self.sync_in_frame();
        if job_running(&self.ui, REBUILD_JOB) {
            self.ui
                .say(format!("{REBUILD_JOB}: a moment, then the colony steps"));
            return;
        }
        if self.ui.mode.is_editing() && !self.bench.live_edits() {
            self.ui.warn(format!(
                "leave edit mode ({}) to step the colony",
                self.key(Command::ToggleEdit)
            ));
            return;
        }
        self.ui.run = Run::Paused;
        let now = self.scene().guided_for();
        let (guided, grid) = (&self.guided, self.workspace.grid());
        let cx = cx!(self);
        let stepped = self
            .bench
            .step_timed(grain, &mut |b| guided.tell_if_all_died(now, b, grid, cx));
        let Some(ended) = stepped else {
            self.bench.say_finished(cx!(self));
            return;
        };
        self.follow_moving_ant();
        let what = match grain {
            Grain::Move => "one move",
            Grain::Ant => "one ant",
            Grain::Iteration => "one iteration",
            Grain::Run => "the whole run",
        };
        if self.bench.colony().is_finished() {
            self.bench.say_finished(cx!(self));
        } else {
            // The statistics' k/K, so the two never disagree.
            self.ui.say(format!(
                "{what}: iteration {}",
                self.bench.iteration_label()
            ));
            if ended {
                let cx = cx!(self);
                self.guided
                    .tell_if_all_died(now, self.bench.colony(), self.workspace.grid(), cx);
            }
        }
    }

    /// Colony work at once, outside the frame budget.
    fn at_once(&mut self, at: AtOnce) {
        self.sync();
        let now = self.scene().guided_for();
        let (guided, grid) = (&self.guided, self.workspace.grid());
        let cx = cx!(self);
        let mut told = |b: &Colony| guided.tell_if_all_died(now, b, grid, cx);
        match at {
            AtOnce::ToEnd => {
                self.bench.at_once(Grain::Run, 1, &mut told);
                self.bench.say_finished(cx!(self));
            }
            AtOnce::Steps(grain, times) => self.bench.at_once(grain, times, &mut told),
        }
    }

    /// While stepping move by move, the view follows the moving ant.
    fn follow_moving_ant(&mut self) {
        let c = self.bench.colony();
        if !c.in_iteration() {
            return;
        }
        let Some(ant) = c.current_ant().and_then(|i| c.ants().get(i)) else {
            return;
        };
        let grid = self.workspace.grid();
        let p = grid.pos(ant.position());
        let size = self.ui.size;
        self.ui.view.follow(p, size, grid);
    }

    /// Whether the colony may start running now; says why not when it may not.
    fn may_run(&mut self) -> bool {
        if self.ui.mode.is_editing() && !self.bench.live_edits() {
            self.ui.warn(format!(
                "leave edit mode ({}) to run the colony",
                self.key(Command::ToggleEdit)
            ));
            return false;
        }
        if self.bench.colony().is_finished() {
            self.bench.say_finished(cx!(self));
            return false;
        }
        true
    }

    fn toggle_run(&mut self) {
        if !self.may_run() {
            return;
        }
        if self.ui.running() {
            self.ui.run = Run::Paused;
            self.ui.say("paused");
        } else {
            self.ui.run = Run::Running;
            self.ui
                .say(format!("running at {}", self.ui.speed().label()));
        }
    }

    fn run_to_end(&mut self) {
        if !self.may_run() {
            return;
        }
        self.ui.run = Run::ToEnd;
        self.ui.say(format!(
            "running to the end at full speed ({} pauses)",
            self.key(Command::ToggleRun)
        ));
    }

    // ----- time travel --------------------------------------------------------------

    /// `,` and `<`: one move or one iteration back.
    fn step_back(&mut self, grain: Grain) {
        self.sync();
        let (t, c) = (self.bench.travel(), self.bench.colony());
        let goal = match grain {
            Grain::Move => t.move_back(c),
            _ => t.iteration_back(c),
        };
        self.travel_to(goal);
    }

    /// To the end of iteration `k` (typed, or clicked on the chart).
    fn go_to_iteration(&mut self, k: usize) {
        self.sync();
        let goal = self.bench.travel().iteration(k, self.bench.colony());
        self.travel_to(goal);
    }

    fn travel_to(&mut self, goal: Result<Goal, String>) {
        if self.ui.mode.is_editing() {
            self.ui.warn(format!(
                "leave edit mode ({}) to go back in the run",
                self.key(Command::ToggleEdit)
            ));
            return;
        }
        match goal {
            Ok(g) => {
                self.ui.run = Run::Paused;
                self.bench.travel_to(g, cx!(self));
            }
            Err(why) => self.ui.warn(why),
        }
    }

    /// A jump's replay came: the run is there now (unless it moved on meanwhile).
    fn travelled(&mut self, r: Replayed) {
        let goal = r.goal;
        if !self.bench.travelled(r) {
            self.ui
                .say("the run moved on before the jump was ready: it was dropped");
            return;
        }
        self.follow_moving_ant();
        let ahead = match self.bench.travel().ahead() {
            0 => String::new(),
            n => format!(
                " · {n} later change{} kept: going on makes {} again, a change now replaces {}",
                if n == 1 { "" } else { "s" },
                if n == 1 { "it" } else { "them" },
                if n == 1 { "it" } else { "them" },
            ),
        };
        let c = self.bench.colony();
        let at = match goal {
            Goal::At(_) => format!(
                "at move {} of the run (iteration {})",
                c.moves(),
                self.bench.iteration_label()
            ),
            Goal::EndOf(0) => "at the start of the run".into(),
            Goal::EndOf(_) => format!(
                "at the end of iteration {} (move {})",
                self.bench.iteration_label(),
                c.moves()
            ),
        };
        self.ui.say(format!("{at}{ahead}"));
    }

    // ----- the interface ------------------------------------------------------------

    fn toggle_edit(&mut self) {
        self.ui.editor.drag = None;
        if !self.ui.mode.is_editing() {
            self.ui.mode = Mode::Edit;
            let c = self.ui.editor.cursor;
            self.ensure_visible(c);
            if self.bench.live_edits() {
                self.ui.say(format!(
                    "edit mode: {} — live edits: the run goes on on the edited map ({} turns them off)",
                    self.workspace.cursor_info(c),
                    self.key(Command::ToggleLiveEdits)
                ));
            } else {
                self.ui.run = Run::Paused;
                self.ui.say(format!(
                    "edit mode: {} — each edit restarts the run on the new map (same seed; {} keeps τ instead)",
                    self.workspace.cursor_info(c),
                    self.key(Command::ToggleLiveEdits)
                ));
            }
        } else {
            self.ui.mode = Mode::Normal;
            self.sync_in_frame();
            self.ui.say(if self.workspace.is_dirty() {
                format!(
                    "left edit mode: unsaved edits ({} saves)",
                    self.key(Command::SaveMap)
                )
            } else {
                "left edit mode".to_string()
            });
        }
    }

    /// The inspector on `cell` (a click), or the key: open on the moving ant's cell,
    /// following it, or close.
    fn inspect(&mut self, cell: Option<Pos>) {
        match (cell, self.ui.inspect) {
            (Some(c), _) => {
                self.ui.inspect = Some(Inspect::Cell(c));
                self.ui.say(format!(
                    "inspecting {} ({} closes; press {} to edit the map, then click and drag to paint)",
                    self.workspace.cursor_info(c),
                    self.key(Command::Inspect),
                    self.key(Command::ToggleEdit)
                ));
            }
            (None, Some(_)) => {
                self.ui.inspect = None;
                self.ui.say("inspector closed");
            }
            (None, None) => {
                self.ui.inspect = Some(Inspect::MovingAnt);
                self.ui.say(format!(
                    "inspecting the moving ant's cell (follows it; a click picks another; {} closes)",
                    self.key(Command::Inspect)
                ));
            }
        }
    }

    fn zoom(&mut self) {
        self.ui.view.zoomed_out = !self.ui.view.zoomed_out;
        self.clamp_view();
        let c = if self.ui.mode.is_editing() {
            self.ui.editor.cursor
        } else {
            self.workspace.start()
        };
        self.ensure_visible(c);
        self.ui.say(if self.ui.view.zoomed_out {
            "zoomed out: one character per cell"
        } else {
            "zoomed in: two characters per cell"
        });
    }

    /// No baseline → A* → … → fewest-turns → none.
    fn cycle_baseline(&mut self) {
        let next = match self.ui.overlays.baseline {
            None => Some(Algo::ALL[0]),
            Some(a) => {
                let i = Algo::ALL.iter().position(|&b| b == a).unwrap_or(0);
                Algo::ALL.get(i + 1).copied()
            }
        };
        self.ui.overlays.baseline = next;
        match next.and_then(|a| self.baselines.get(a)) {
            Some(r) if r.found => self.ui.say(format!(
                "baseline {}: length {:.4}, {} turns",
                r.algo.name(),
                r.length,
                r.turns
            )),
            Some(r) => self
                .ui
                .say(format!("baseline {}: T is unreachable", r.algo.name())),
            None => self.ui.say("baseline path hidden"),
        }
    }

    fn toggle_mouse(&mut self) {
        self.ui.mouse = !self.ui.mouse;
        self.effect(Effect::Terminal(TerminalEffect::MouseCapture(
            self.ui.mouse,
        )));
        let key = self.key(Command::MouseCapture);
        if self.ui.mouse {
            self.ui.say(format!(
                "mouse captured again: clicks and drags paint the map ({key} frees it)"
            ));
        } else {
            self.ui.say(format!(
                "mouse freed: select and copy text with it ({key} takes it back)"
            ));
        }
    }

    /// Esc: close what is open, leave edit mode, or cancel the newest background job.
    fn cancel(&mut self) {
        match &self.ui.mode {
            Mode::Picker { .. } => {
                self.ui.close_popup();
                self.ui.say("closed, nothing chosen");
            }
            Mode::Prompt { .. } | Mode::Question { .. } => {
                self.ui.close_popup();
                self.ui.say("cancelled");
            }
            Mode::Help { .. } | Mode::Verdict { .. } | Mode::Palette { .. } => {
                self.ui.close_popup()
            }
            Mode::Landscape { .. } => {
                self.ui.close_popup();
                if self.landscape_running() {
                    cx!(self).cancel_jobs_named(LANDSCAPE_JOB);
                    self.landscape.stopped();
                    self.ui.say(format!("cancelling: {LANDSCAPE_JOB}"));
                }
            }
            Mode::Edit | Mode::Normal if self.ui.inspect.is_some() => self.ui.inspect = None,
            Mode::Edit => self.toggle_edit(),
            Mode::Normal => {
                if let Some(what) = cx!(self).cancel_newest_job() {
                    self.ui.say(format!("cancelling: {what}"));
                }
            }
        }
    }

    fn quit(&mut self) {
        if self.workspace.is_dirty() {
            self.ui.ask(Question::Quit);
        } else {
            self.ui.quit = true;
        }
    }

    /// The prompt's line, handed to what it was typed for.
    fn submit_prompt(&mut self) {
        let Mode::Prompt { prompt, .. } = &self.ui.mode else {
            return;
        };
        let Prompt { kind, text } = prompt.clone();
        self.ui.close_popup();
        match kind {
            PromptKind::Param(name) => self.set_param_text(name, &text),
            PromptKind::SaveAs => self.workspace.save_as(text.trim(), cx!(self)),
            PromptKind::NewMap => {
                if self.workspace.new_map(&text, cx!(self)) {
                    self.ui.editor.cursor = self.workspace.start();
                    self.ui.view = Default::default();
                }
            }
            PromptKind::RandomMap => {
                let (seed, rule) = (self.bench.seed(), self.bench.config().params.diagonal);
                self.workspace.random_map(&text, seed, rule, cx!(self));
            }
            PromptKind::SavePreset => {
                let (config, seed) = (self.bench.config(), self.bench.seed());
                self.preset.save_to(text.trim(), config, seed, cx!(self));
            }
            PromptKind::OpenMap => self.workspace.open_map_path(text.trim(), cx!(self)),
            PromptKind::OpenPreset => match text.trim() {
                "" => self.ui.warn("no preset loaded: an empty path"),
                path => self.effect(Effect::LoadPreset(PathBuf::from(path))),
            },
            PromptKind::VerdictSeeds => {
                self.bench.reference_mut().set_seeds(text.trim(), cx!(self))
            }
            PromptKind::LandscapeSeeds => self.landscape.set_seeds(text.trim(), cx!(self)),
            PromptKind::GoToIteration => match text.trim().parse::<usize>() {
                Ok(k) => self.go_to_iteration(k),
                Err(_) => self.ui.warn(format!(
                    "refused: {text:?} is not an iteration number (0 is the start)"
                )),
            },
        }
    }

    /// A folder listing came back: open the picker it was for.
    fn listed(&mut self, listing: Listing) {
        match listing {
            Listing::Presets { entries, current } => self
                .ui
                .open_picker(PickerKind::Presets(entries), current.unwrap_or(0)),
            Listing::Maps { entries, current } => {
                // The first file (after "type a path") unless the loaded map is listed.
                let first = current.unwrap_or(usize::from(entries.len() > 1));
                self.ui.open_picker(PickerKind::Maps(entries), first)
            }
        }
    }

    /// Enter in a list: does what the chosen row offers, and closes the list.
    fn choose(&mut self) {
        let Mode::Picker { picker, .. } = &self.ui.mode else {
            return;
        };
        let (kind, selected) = (picker.kind.clone(), picker.selected);
        self.ui.close_popup();
        match kind {
            PickerKind::Presets(entries) => match entries.into_iter().nth(selected) {
                Some(PresetEntry::Shipped(name)) => {
                    if let Some(p) = builtin::builtin(name)
                        && self.apply_preset_as(Ok(p), name, "loaded", false)
                    {
                        self.preset.set_path(None, cx!(self));
                    }
                    self.preset.forget_own_save();
                }
                Some(PresetEntry::File(path)) => self.effect(Effect::LoadPreset(path)),
                Some(PresetEntry::Typed) => {
                    let now = self.preset.path().map_or_else(
                        || format!("{}/", super::model::preset::PRESET_DIR),
                        |p| p.display().to_string(),
                    );
                    self.ui.open_prompt(PromptKind::OpenPreset, &now);
                }
                None => {}
            },
            PickerKind::Maps(entries) => {
                if let Some(e) = entries.into_iter().nth(selected) {
                    self.workspace.choose_map(e, cx!(self));
                }
            }
            PickerKind::Problems {
                map,
                path,
                problems,
            } => {
                if let Some(s) = problems.get(selected) {
                    let (start, goal) = (Some(s.start), Some(s.goal));
                    let opened = self.workspace.offer(*map, path, start, goal, cx!(self));
                    if let Some(o) = opened {
                        self.map_opened(o);
                    }
                }
            }
            PickerKind::Messages(_) | PickerKind::TuningLog(_) => {}
            PickerKind::LandscapeSecond { first, choices } => {
                if let Some(second) = choices.get(selected) {
                    self.open_landscape(first, second);
                }
            }
        }
    }

    fn answer(&mut self, a: Answer) {
        let Mode::Question { question, .. } = &self.ui.mode else {
            return;
        };
        let question = question.clone();
        let closes = match (&question, a) {
            (Question::Quit, Answer::Yes) => false,
            (Question::Quit, Answer::SaveFirst) => true,
            (Question::EndpointsFormat { .. }, Answer::NativeText | Answer::ScenLine) => true,
            (Question::EndpointsFormat { .. }, Answer::Yes) => false,
            // An answer this question does not take: keep asking.
            (_, Answer::SaveFirst | Answer::NativeText | Answer::ScenLine) => false,
            _ => true,
        };
        if closes {
            self.ui.close_popup();
        }
        match (question, a) {
            (Question::Quit, Answer::Yes) => self.ui.quit = true,
            (Question::Quit, Answer::SaveFirst) => self.workspace.save(true, cx!(self)),
            (Question::Quit, Answer::No) => self.ui.say("not quitting"),
            (Question::ReloadMap(map), Answer::Yes) => {
                if self.workspace.replace(*map, cx!(self)) == Replaced::Installed {
                    self.map_replaced("reloaded the map file");
                }
            }
            (Question::ReloadMap(_), Answer::No) => {
                self.workspace.keep_edits_over_disk();
                self.ui.say(format!(
                    "kept the edited map (the file on disk differs: {} asks before replacing it)",
                    self.key(Command::SaveMap)
                ));
            }
            (Question::ReplaceMapFile(path), Answer::Yes) => {
                self.workspace.replace_file(path, cx!(self))
            }
            (Question::ReplacePresetFile(path), Answer::Yes) => {
                let (config, seed) = (self.bench.config(), self.bench.seed());
                self.preset
                    .save_to_path(path, true, config, seed, cx!(self));
            }
            (Question::ReplaceMapFile(p) | Question::ReplacePresetFile(p), Answer::No) => {
                self.workspace.save_declined();
                self.ui
                    .say(format!("not saved: {} kept as it was", p.display()));
            }
            (
                Question::ReplaceTuningLog {
                    preset, replace, ..
                },
                Answer::Yes,
            ) => {
                let (config, seed) = (self.bench.config(), self.bench.seed());
                self.preset
                    .save_to_path_with(preset, replace, true, config, seed, cx!(self));
            }
            (Question::ReplaceTuningLog { log, .. }, Answer::No) => self.ui.say(format!(
                "not saved: {} kept as it was, and the preset not saved either",
                log.display()
            )),
            (
                Question::EndpointsFormat {
                    path, then_quit, ..
                },
                Answer::NativeText,
            ) => self.workspace.save_native(&path, then_quit, cx!(self)),
            (
                Question::EndpointsFormat {
                    path,
                    replace,
                    then_quit,
                },
                Answer::ScenLine,
            ) => self
                .workspace
                .save_with_scenario(path, replace, then_quit, cx!(self)),
            (Question::EndpointsFormat { .. }, Answer::No) => {
                self.ui.say("not saved: S and T stay in the workbench")
            }
            (Question::DiscardEdits(new), Answer::Yes) => {
                if let Some(o) = self.workspace.open(*new, cx!(self)) {
                    self.map_opened(o);
                }
            }
            (Question::DiscardEdits(_), Answer::No) => self.ui.say("kept the edited map"),
            (Question::EndpointsFormat { .. }, Answer::Yes)
            | (_, Answer::SaveFirst | Answer::NativeText | Answer::ScenLine) => {}
        }
    }

    /// The mouse: a click selects a parameter or (in edit mode) paints a cell, a drag
    /// paints a line, the wheel scrolls. Where a click lands comes from the layout, the
    /// same rectangles the frame is drawn in.
    fn pointer(&mut self, p: super::action::Pointer) {
        use super::action::Pointer;
        if !matches!(self.ui.mode, Mode::Normal | Mode::Edit) {
            return;
        }
        let areas = self.areas();
        if areas.too_small {
            return;
        }
        let vp = self.viewport_in(areas.map);
        match p {
            Pointer::Down { x, y, erase } => {
                if let Some(i) = param_at(areas.params, self.ui.selected, PARAMS.len(), x, y) {
                    self.ui.selected = i;
                    return;
                }
                let on_chart = super::view::chart_iteration_at(&self.scene(), areas.chart, x, y);
                if let Some(k) = on_chart.filter(|_| self.ui.mode == Mode::Normal) {
                    self.ui.inspect = Some(Inspect::Iteration(k));
                    self.go_to_iteration(k);
                    return;
                }
                let Some(cell) = vp.cell_at(x, y) else {
                    return;
                };
                if self.ui.mode != Mode::Edit {
                    self.inspect(Some(cell));
                    return;
                }
                let erase = erase || self.ui.editor.eraser;
                self.workspace.remember();
                self.ui.editor.cursor = cell;
                self.workspace.set_cell(cell, !erase);
                self.ui.editor.drag = Some((cell, erase));
                self.ui.say(self.workspace.cursor_info(cell));
            }
            Pointer::Drag { x, y, .. } => {
                let (Some((last, erase)), Some(cell)) = (self.ui.editor.drag, vp.cell_at(x, y))
                else {
                    return;
                };
                // Drag events skip cells when the mouse moves fast: fill the gap.
                for c in bresenham(last, cell) {
                    self.workspace.set_cell(c, !erase);
                }
                self.ui.editor.cursor = cell;
                self.ui.editor.drag = Some((cell, erase));
                self.ui.say(self.workspace.cursor_info(cell));
            }
            Pointer::Up => self.ui.editor.drag = None,
            Pointer::Scroll { down } => {
                let size = self.ui.size;
                let d = if down { 3 } else { -3 };
                self.ui.view.scroll(d, 0, size, self.workspace.grid());
            }
        }
    }

    // ----- export and files ---------------------------------------------------------

    /// `X`: the five files of the current state (from a list, of the workbench behind it),
    /// drawn and written by whoever applies the action.
    fn export(&mut self) {
        // From a list (the tuning log, messages…): the workbench behind it is exported.
        if matches!(self.ui.mode, Mode::Picker { .. }) {
            self.ui.close_popup();
        }
        self.sync();
        let files = vec![
            (
                "csv",
                crate::experiment::output::iterations_csv(self.bench.colony().stats()),
            ),
            ("json", self.result_json()),
            // What led here, for `antlab run --replay` to run again.
            ("log.ron", self.tuning_log_now().to_ron()),
        ];
        self.effect(Effect::Export(effect::Export {
            dir: self.export_dir.clone(),
            stem: self.export_stem(),
            size: self.ui.size,
            overlays: self.ui.overlays.clone(),
            files,
        }));
    }

    /// What a file write reported.
    fn files_written(&mut self, purpose: Written, result: Result<Vec<PathBuf>, String>) {
        match (purpose, result) {
            (Written::TuningLog { changes }, Ok(paths)) => {
                if let Some(log) = paths.first() {
                    self.preset.log_written(log);
                }
                let shown = paths
                    .first()
                    .map_or(String::new(), |p| p.display().to_string());
                let preset = self.preset.label();
                self.ui.say(format!(
                    "saved preset {preset} and its tuning log {shown} ({changes} change{}); antlab run --replay {shown} re-runs it",
                    if changes == 1 { "" } else { "s" }
                ));
            }
            (Written::TuningLog { .. }, Err(e)) => self
                .ui
                .warn(format!("the preset was saved, but not its tuning log: {e}")),
            (Written::Export, Ok(paths)) => match export::exported(&paths) {
                Some(text) => self.ui.say(text),
                None => self.ui.warn("nothing exported: no files"),
            },
            (Written::Export, Err(e)) => self.ui.warn(format!("nothing exported: {e}")),
            (Written::Scenario { index }, Ok(paths)) => {
                if let Some(file) = paths.first() {
                    self.workspace.scenario_saved(file, index, cx!(self));
                }
            }
            (Written::Scenario { .. }, Err(e)) => self.ui.warn(format!(
                "the map was saved, but S and T not added to its .scen: {e}"
            )),
        }
    }

    // ----- background jobs ----------------------------------------------------------

    fn job_event(&mut self, ev: JobEvent) {
        match ev {
            JobEvent::Progress { id, done, total } => {
                if let Some(j) = self.ui.jobs.iter_mut().find(|j| j.id == id) {
                    j.progressed(done, total);
                }
            }
            JobEvent::Done { id, result } => {
                let Some(i) = self.ui.jobs.iter().position(|j| j.id == id) else {
                    return;
                };
                let job = self.ui.jobs.remove(i);
                if job.what == LANDSCAPE_JOB
                    && !job_running(&self.ui, LANDSCAPE_JOB)
                    && !matches!(result, JobResult::Landscape(_))
                {
                    self.landscape.stopped();
                }
                if job.cancelling {
                    // A superseded job says nothing: a newer one of its kind is on its way.
                    if !job_running(&self.ui, job.what) {
                        self.ui.say(format!("cancelled: {}", job.what));
                    }
                    return;
                }
                self.job_finished(result);
            }
        }
    }

    /// A background job's result, handed to the component that asked for it.
    fn job_finished(&mut self, result: JobResult) {
        match result {
            JobResult::Baselines {
                generation,
                results,
            } => self.baselines.planned_for(generation, results),
            JobResult::Guided { of, optimum, astar } => {
                let now = self.scene().guided_for();
                self.guided.done(of, optimum, astar, now);
            }
            JobResult::Verdict(v) => self.bench.reference_mut().verdict_finished(*v, cx!(self)),
            JobResult::Landscape(r) => self.landscape.finished(*r, cx!(self)),
            JobResult::Travelled(r) => self.travelled(*r),
            JobResult::Rebuilt(r) => {
                self.bench.rebuilt(*r, &self.workspace, cx!(self));
            }
            JobResult::Failed(why) => self.ui.warn(why),
            JobResult::Cancelled => {}
        }
    }
}

impl<'a> From<&'a App> for Scene<'a> {
    fn from(app: &'a App) -> Scene<'a> {
        app.scene()
    }
}

impl<'a> From<&'a mut App> for Scene<'a> {
    fn from(app: &'a mut App) -> Scene<'a> {
        app.scene()
    }
}

/// Colour unless NO_COLOR is set to a non-empty value (https://no-color.org).
pub fn color_wanted() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}

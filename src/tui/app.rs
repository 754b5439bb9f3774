//! The workbench's model: the planning problem being edited, the colony running on it,
//! the baselines computed once per map, and the UI state. [`App::update`] is the one
//! place where any of it changes; drawing only reads it.

use super::action::{Action, Overlay};
use super::ui::{Question, Ui};
use crate::colony::{Colony, ColonyError, Config, Grain};
use crate::grid::{Map, Pos, Problem};
use crate::preset::Preset;
use crate::search::{self, Algo, SearchResult};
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

/// A map state to go back to with `u`.
#[derive(Clone, Debug)]
pub(crate) struct Snapshot {
    pub map: Map,
    pub start: Pos,
    pub target: Pos,
}

/// How long the colony's work takes, so a frame never starts more than fits its budget.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Pace {
    /// Measured wall time of the last whole iteration, if one was measured.
    pub iteration: Option<Duration>,
    /// Time spent so far on the iteration under way.
    pub spent: Duration,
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
    pub(crate) colony: Colony,
    pub(crate) baselines: Vec<SearchResult>,
    /// The map changed since the colony and baselines were built: they are rebuilt (same
    /// seed) once per frame, so a mouse drag over fifty cells restarts the run once.
    pub(crate) stale: bool,
    /// The map has edits not saved to its file.
    pub(crate) dirty: bool,
    pub(crate) undo: Vec<Snapshot>,
    pub(crate) pace: Pace,
    /// The preset last written by `P`: when the watcher brings it back, it is our own
    /// save and is not applied again (as [`App::apply_map`] does for map saves).
    pub(crate) own_preset_save: Option<Preset>,
    /// `!` panics (see [`App::enable_test_panic`]).
    pub(crate) test_panic: bool,
    /// The signal that ended the workbench, if one did.
    pub(crate) terminated_by: Option<i32>,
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
        if placed {
            ui.say(format!(
                "the map marks no S/T: placed S at {start} and T at {target} (the top-left and bottom-right free cells)"
            ));
        } else {
            ui.say(format!(
                "{map_name}: preset {}, seed {seed}. space runs, n steps an iteration, ? lists every key",
                preset.name
            ));
        }
        let mut app = App {
            baselines: Vec::new(),
            map,
            map_name,
            map_path,
            start,
            target,
            preset_name: preset.name,
            preset_path,
            colony,
            stale: false,
            dirty: false,
            undo: Vec::new(),
            pace: Pace::default(),
            own_preset_save: None,
            test_panic: false,
            terminated_by: None,
            ui,
        };
        app.baselines = app.plan_baselines();
        Ok(app)
    }

    /// The bundled map with the msaaco preset and seed 1: what `antlab` opens.
    pub fn bundled() -> App {
        let preset = crate::preset::builtin::builtin("msaaco").unwrap_or_default();
        App::new(AppSetup::bundled(preset)).expect("the bundled map and preset are valid")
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

    pub fn preset_path(&self) -> Option<&std::path::Path> {
        self.preset_path.as_deref()
    }

    pub fn map_path(&self) -> Option<&std::path::Path> {
        self.map_path.as_deref()
    }

    /// Makes `!` panic, for the pseudo-terminal tests of the panic hook (the binary calls
    /// this only when `ANTLAB_TEST_PANIC=1`; nothing else does).
    pub fn enable_test_panic(&mut self) {
        self.test_panic = true;
    }

    /// The map has edits that are not saved.
    pub fn is_dirty(&self) -> bool {
        self.dirty
    }

    /// The map changed and the colony has not been rebuilt on it yet.
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// The signal that ended the workbench (its number), if one did.
    pub fn terminated_by(&self) -> Option<i32> {
        self.terminated_by
    }

    pub fn should_quit(&self) -> bool {
        self.ui.quit
    }

    /// Every baseline's result on the current map (in [`Algo::ALL`] order).
    pub fn baselines(&self) -> &[SearchResult] {
        &self.baselines
    }

    pub fn baseline(&self, algo: Algo) -> Option<&SearchResult> {
        self.baselines.iter().find(|r| r.algo == algo)
    }

    // ----- the one place where things change ----------------------------------------

    pub fn update(&mut self, action: Action) {
        match action {
            Action::Tick => self.tick(),
            Action::ToggleRun => self.toggle_run(),
            Action::Step(g) => self.step_now(g),
            Action::RunToEnd => self.run_to_end(),
            Action::Restart => self.restart(self.colony.seed(), "restarted"),
            Action::RestartNewSeed => {
                let seed = self.colony.seed().wrapping_add(1);
                self.restart(seed, "restarted with a new seed");
            }
            Action::Faster => self.change_speed(1),
            Action::Slower => self.change_speed(-1),
            Action::Variant(v) => self.set_variant(v),
            Action::SelectParam(d) => self.select_param(d),
            Action::ChangeParam(d) => self.change_param(d),
            Action::TypeParam => self.type_param(),
            Action::Toggle(o) => self.toggle_overlay(o),
            Action::CycleBaseline => self.cycle_baseline(),
            Action::ShowBaseline(a) => self.ui.overlays.baseline = a,
            Action::Scroll(dr, dc) => self.scroll(dr, dc),
            Action::Zoom => self.zoom(),
            Action::ToggleHelp => {
                self.ui.help = !self.ui.help;
                self.ui.help_scroll = 0;
            }
            Action::HelpScroll(d) => self.scroll_help(d),
            Action::ToggleEdit => self.toggle_edit(),
            Action::MoveCursor(dr, dc) => self.move_cursor(dr, dc),
            Action::ToggleObstacle => self.toggle_obstacle(),
            Action::PutStart => self.put_endpoint(true),
            Action::PutTarget => self.put_endpoint(false),
            Action::Undo => self.undo_edit(),
            Action::ClearMap => self.clear_map(),
            Action::ToggleEraser => self.toggle_eraser(),
            Action::NewMap => self.open_prompt(super::ui::PromptKind::NewMap, "40x40"),
            Action::RandomMap => self.open_prompt(super::ui::PromptKind::RandomMap, "0.3"),
            Action::Save => self.save(),
            Action::SaveAs => {
                let current = self
                    .map_path
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_else(|| "map.txt".into());
                self.open_prompt(super::ui::PromptKind::SaveAs, &current);
            }
            Action::SavePreset => self.ask_preset_path(),
            Action::OpenPresets => self.open_picker(),
            Action::PickerMove(d) => self.move_picker(d),
            Action::PickerChoose => self.choose_preset(),
            Action::TestPanic => panic!("ANTLAB_TEST_PANIC test hook: `!` pressed"),
            Action::Pointer(p) => self.pointer(p),
            Action::PromptChar(c) => {
                if let Some(p) = &mut self.ui.prompt {
                    p.text.push(c);
                }
            }
            Action::PromptBackspace => {
                if let Some(p) = &mut self.ui.prompt {
                    p.text.pop();
                }
            }
            Action::PromptSubmit => self.submit_prompt(),
            Action::Cancel => self.cancel(),
            Action::Answer(c) => self.answer(c),
            Action::Quit => self.quit(),
            Action::ForceQuit => self.ui.quit = true,
            Action::Terminated(n) => {
                self.terminated_by = Some(n);
                self.ui.quit = true;
            }
            Action::Resize(w, h) => {
                self.ui.size = (w, h);
                self.clamp_view();
            }
            Action::PresetChanged(r) => self.preset_file_changed(r),
            Action::PresetRemoved => self.ui.warn(
                "the preset file was removed: the current values keep running (save it again to watch it)",
            ),
            Action::MapChanged(r) => self.apply_map(r),
            Action::MapRemoved => {
                self.ui.warn("the map file was removed: the map in the workbench is kept (w saves it again)");
                self.dirty = true;
            }
        }
    }

    fn toggle_overlay(&mut self, o: Overlay) {
        let on = self.ui.overlays.toggle(o);
        let name = match o {
            Overlay::Heat => "pheromone heat",
            Overlay::Best => "best path",
            Overlay::IterationBest => "iteration's best path",
            Overlay::Ants => "ants",
            Overlay::Candidates => "candidates",
        };
        self.ui
            .say(format!("{name} {}", if on { "shown" } else { "hidden" }));
    }

    fn cycle_baseline(&mut self) {
        let next = match self.ui.overlays.baseline {
            None => Some(Algo::ALL[0]),
            Some(a) => {
                let i = Algo::ALL.iter().position(|&b| b == a).unwrap_or(0);
                Algo::ALL.get(i + 1).copied()
            }
        };
        self.ui.overlays.baseline = next;
        match next.and_then(|a| self.baseline(a)) {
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

    /// Scrolls the help, as far as the current terminal size leaves rows hidden.
    fn scroll_help(&mut self, delta: i32) {
        let (w, h) = self.ui.size;
        let max = super::view::help::layout(ratatui::layout::Rect::new(0, 0, w, h)).max_scroll();
        self.ui.help_scroll = (self.ui.help_scroll as i32 + delta).clamp(0, max as i32) as u16;
    }

    fn cancel(&mut self) {
        if self.ui.help {
            self.ui.help = false;
        } else if self.ui.picker.take().is_some() {
            self.ui
                .say("no preset loaded: the current values keep running");
        } else if self.ui.prompt.take().is_some() || self.ui.question.take().is_some() {
            self.ui.say("cancelled");
        } else if self.ui.editor.on {
            self.toggle_edit();
        }
    }

    fn quit(&mut self) {
        if self.dirty {
            self.ui.question = Some(Question::Quit);
        } else {
            self.ui.quit = true;
        }
    }

    fn answer(&mut self, c: char) {
        let Some(q) = self.ui.question.take() else {
            return;
        };
        match (q, c) {
            (Question::Quit, 'y') => self.ui.quit = true,
            (Question::Quit, 'w') => {
                self.save();
                if !self.dirty {
                    self.ui.quit = true;
                }
            }
            (Question::ReloadMap(map), 'y') => self.replace_map(*map, "reloaded the map file"),
            (Question::ReloadMap(_), _) => self
                .ui
                .say("kept the edited map (the file on disk differs)"),
            (Question::Quit, _) => self.ui.say("not quitting"),
        }
    }

    /// Restarts the run with `seed` (after rebuilding on an edited map).
    pub(crate) fn restart(&mut self, seed: u64, what: &str) {
        self.sync();
        self.colony.restart(seed);
        self.pace.spent = Duration::ZERO;
        self.ui.to_end = false;
        self.ui.say(format!("{what} (seed {seed})"));
    }

    /// Builds the colony and baselines again if the map changed.
    pub(crate) fn sync(&mut self) {
        if !self.stale {
            return;
        }
        self.stale = false;
        match Colony::new(
            &self.map.grid,
            self.start,
            self.target,
            self.colony.config().clone(),
            self.colony.seed(),
        ) {
            Ok(c) => self.colony = c,
            // S and T are kept free by every edit, so this cannot happen; say so if it does.
            Err(e) => self.ui.warn(format!("cannot run on this map: {e}")),
        }
        self.pace = Pace::default();
        self.baselines = self.plan_baselines();
    }

    pub(crate) fn plan_baselines(&self) -> Vec<SearchResult> {
        let rule = self.colony.config().params.diagonal;
        let nb = crate::grid::Neighbourhood::new(&self.map.grid, rule);
        Algo::ALL
            .iter()
            .map(|&a| search::plan_with(a, &self.map.grid, &nb, self.start, self.target))
            .collect()
    }

    /// Runs the colony until its end at once, ignoring the frame budget: for tests and
    /// `antlab render`, never for the interactive loop.
    pub fn finish_now(&mut self) {
        self.sync();
        self.colony.step(Grain::Run);
        self.say_finished();
    }

    /// One grain at once, outside the interface's budget (see [`App::finish_now`]);
    /// false when the run had already finished.
    pub fn step_raw(&mut self, grain: Grain) -> bool {
        self.sync();
        self.colony.step(grain)
    }

    /// Runs `k` more iterations at once (see [`App::finish_now`]).
    pub fn iterations_now(&mut self, k: usize) {
        self.sync();
        for _ in 0..k {
            if !self.colony.step(Grain::Iteration) {
                break;
            }
        }
    }
}

/// Colour unless NO_COLOR is set to a non-empty value (https://no-color.org).
pub fn color_wanted() -> bool {
    std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}

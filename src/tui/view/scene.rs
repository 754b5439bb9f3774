//! What a frame is drawn from: the components and the interface state, borrowed read-only
//! ([`crate::tui::App::scene`] lends them), with the few derived values the panels share.
//! A frame is a pure function of a scene; so is a printed frame (`antlab render`, the
//! export), which is the same scene without key hints and with a summary for a message.

use crate::colony::{Colony, Config, GapSplit, GuidedOptimum};
use crate::grid::{Map, Pos};
use crate::search::{Algo, SearchResult};
use crate::tui::command::Command;
use crate::tui::jobs::GuidedFor;
use crate::tui::keymap::Keymap;
use crate::tui::layout::{Areas, Viewport};
use crate::tui::model::baselines::Baselines;
use crate::tui::model::bench::{Bench, Deaths};
use crate::tui::model::guided::Guided;
use crate::tui::model::inspector::{self, CellFacts, IterationFacts};
use crate::tui::model::landscape_view::LandscapeView;
use crate::tui::model::preset::{LoadedPreset, changes};
use crate::tui::model::reference::{MapView, Reference};
use crate::tui::model::verdict::{VerdictInputs, VerdictResult};
use crate::tui::model::workspace::Workspace;
use crate::tui::ui::{Message, Ui};
use ratatui::layout::Rect;
use std::borrow::Cow;

/// The workbench as a frame sees it.
///
/// Functions that draw take `impl Into<Scene>`, so an `&App` (and an `&Scene`) will do.
#[derive(Clone)]
pub struct Scene<'a> {
    pub workspace: &'a Workspace,
    pub baselines: &'a Baselines,
    pub bench: &'a Bench,
    pub preset: &'a LoadedPreset,
    pub guided: &'a Guided,
    pub landscape: &'a LandscapeView,
    pub keymap: &'a Keymap,
    pub ui: &'a Ui,
    /// The status line's message (a printed frame's is its summary).
    pub message: Cow<'a, Message>,
    /// False for a printed frame: no key hints (nobody can press them).
    pub interactive: bool,
}

impl<'a> Scene<'a> {
    /// The scene as `antlab render` prints it: no key hints, and the [`Scene::summary`]
    /// on the status line.
    pub fn printed(self) -> Scene<'a> {
        let text = self.summary();
        Scene {
            message: Cow::Owned(Message { text, error: false }),
            interactive: false,
            ..self
        }
    }

    /// What a printed frame's status line says: map, preset, seed, iterations.
    pub fn summary(&self) -> String {
        let c = self.colony();
        format!(
            "{} · preset {} · seed {} · {} of {} iterations",
            self.map_name(),
            self.preset_label(),
            c.seed(),
            c.iterations_done(),
            c.iterations_total()
        )
    }

    /// The key of a command as shown.
    pub fn key(&self, command: Command) -> String {
        self.keymap.label(command)
    }

    pub fn keymap(&self) -> &'a Keymap {
        self.keymap
    }

    pub fn colony(&self) -> &'a Colony {
        self.bench.colony()
    }

    pub fn map(&self) -> &'a Map {
        self.workspace.map()
    }

    pub fn map_name(&self) -> &'a str {
        self.workspace.name()
    }

    pub fn start(&self) -> Pos {
        self.workspace.start()
    }

    pub fn target(&self) -> Pos {
        self.workspace.target()
    }

    pub fn is_dirty(&self) -> bool {
        self.workspace.is_dirty()
    }

    pub fn is_stale(&self) -> bool {
        self.workspace.is_stale()
    }

    pub fn baseline(&self, algo: Algo) -> Option<&'a SearchResult> {
        self.baselines.get(algo)
    }

    pub fn baselines_pending(&self) -> bool {
        self.baselines.pending()
    }

    /// What the inspector shows of `cell` in B.
    pub fn cell_facts(&self, cell: Pos) -> CellFacts {
        inspector::cell_facts(self.colony(), self.deaths(), self.bench.visits(), cell)
    }

    /// What the inspector shows of iteration `k` (of B, and of A when pinned).
    pub fn iteration_facts(&self, k: usize) -> IterationFacts {
        inspector::iteration_facts(self.colony(), self.reference(), k)
    }

    /// Where B's ant about to move stands (S before it leaves, and between iterations).
    pub fn moving_ant_cell(&self) -> Pos {
        self.colony().next_move().map_or(self.start(), |m| m.from)
    }

    pub fn deaths(&self) -> &'a Deaths {
        self.bench.deaths()
    }

    pub fn iteration_label(&self) -> String {
        self.bench.iteration_label()
    }

    pub fn change_iterations(&self) -> Vec<usize> {
        self.bench.log().change_iterations()
    }

    pub fn preset_name(&self) -> &'a str {
        self.preset.name()
    }

    pub fn preset_label(&self) -> String {
        self.preset.label()
    }

    pub fn preset_config(&self) -> &'a Config {
        self.preset.config()
    }

    /// `config` in words: the preset's label with what differs from it.
    pub fn config_label(&self, config: &Config) -> String {
        self.preset.config_label(config)
    }

    fn reference_of(&self) -> &'a Reference {
        self.bench.reference()
    }

    /// The reference colony A, when one is pinned.
    pub fn reference(&self) -> Option<&'a Colony> {
        self.reference_of().colony()
    }

    pub fn reference_config(&self) -> Option<&'a Config> {
        self.reference_of().config()
    }

    /// What the map panel shows (always B without a reference).
    pub fn map_view(&self) -> MapView {
        self.reference_of().map_view()
    }

    /// The colony the map panel draws: A when it shows A, else B.
    pub fn map_colony(&self) -> &'a Colony {
        self.reference_of().shown(self.bench.colony())
    }

    pub fn last_verdict(&self) -> Option<&'a VerdictResult> {
        self.reference_of().last_verdict()
    }

    /// What a verdict now would compare: A (the reference, else the loaded preset) and B
    /// (the live settings) from the live seed.
    pub fn verdict_inputs(&self) -> VerdictInputs {
        let b = self.bench.config().clone();
        let (a, a_label, pinned) = match self.reference_config() {
            Some(a) => (a.clone(), self.config_label(a), true),
            None => (
                self.preset.config().clone(),
                format!("preset {}", self.preset_label()),
                false,
            ),
        };
        VerdictInputs {
            map: self.map_name().to_string(),
            generation: self.baselines.generation(),
            b_changes: changes(&a, &b),
            a,
            b,
            a_label,
            pinned,
            seed: self.bench.seed(),
            runs: self.reference_of().seeds(),
        }
    }

    /// The setting the guided optimum is wanted for now.
    pub fn guided_for(&self) -> GuidedFor {
        GuidedFor::of(
            self.baselines.generation(),
            (self.start(), self.target()),
            self.bench.config(),
        )
    }

    /// The guided optimum of the setting in force, once computed (and the A* length).
    pub fn guided_optimum(&self) -> Option<(&'a GuidedOptimum, Option<f64>)> {
        self.guided.optimum(self.guided_for())
    }

    /// The gap split of the current best (`None` until the guided optimum is known, or
    /// when T is unreachable).
    pub fn gap_split_now(&self) -> Option<GapSplit> {
        let best = self.colony().best().map(|b| b.length);
        self.guided.gap_split(self.guided_for(), best)
    }

    /// The panels' rectangles in `area`.
    pub fn areas_in(&self, area: Rect) -> Areas {
        self.ui.view.areas_in(area, self.workspace.grid())
    }

    /// The viewport of the map panel at `map_area`.
    pub fn viewport_in(&self, map_area: Rect) -> Viewport {
        self.ui.view.viewport_in(map_area, self.workspace.grid())
    }
}

impl<'a> From<&Scene<'a>> for Scene<'a> {
    fn from(scene: &Scene<'a>) -> Scene<'a> {
        scene.clone()
    }
}

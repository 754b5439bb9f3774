//! A figure of the workbench's current state in the style of the paper's Figs. 14–32 (`antlab
//! render --svg`): the grid with black obstacles, S and T as labelled dots, the colony's best
//! path, optionally the iteration's best and baseline paths (one `<polyline>` each, with a
//! legend entry) and pheromone heat as cell fill opacity; a title naming preset, map, seed and
//! iteration. The drawing itself is [`crate::figure::map`]; this file only says what to draw.

use super::overlay::Overlays;
use super::view::Scene;
use super::view::map::heat_levels;
use crate::figure::map::{MapFigure, PathLayer, svg};
use crate::figure::{Marker, Style, style};
use crate::search::Algo;

/// What the figure draws besides the grid.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Figure {
    pub heat: bool,
    pub best: bool,
    pub iteration_best: bool,
    pub baselines: Vec<Algo>,
}

impl Figure {
    /// What a figure of the frame with `overlays` on draws.
    pub fn of(overlays: &Overlays) -> Figure {
        Figure {
            heat: overlays.heat,
            best: overlays.best,
            iteration_best: overlays.iteration_best,
            baselines: overlays.baseline.into_iter().collect(),
        }
    }
}

/// The colony's best path: solid, thick, red (the paper draws its own path in red).
const BEST: Style = Style {
    color: "#d62728",
    dash: "",
    marker: Marker::Circle,
};

/// A path's legend text: its name, length and turns.
fn label(name: &str, length: f64, turns: usize) -> String {
    format!("{name}: length {length:.2}, {turns} turns")
}

/// The figure of the workbench's current state.
pub fn figure<'a>(scene: impl Into<Scene<'a>>, what: &Figure) -> String {
    let scene = scene.into();
    let g = &scene.map().grid;
    let c = scene.colony();
    let mut paths = Vec::new();
    for &a in &what.baselines {
        if let Some(r) = scene.baseline(a).filter(|r| r.found) {
            let i = Algo::ALL.iter().position(|&b| b == a).unwrap_or(0);
            paths.push(PathLayer {
                id: format!("baseline-{}", a.name()),
                label: label(a.name(), r.length, r.turns),
                cells: r.path.clone(),
                style: style(1 + i),
                width: 2.0,
            });
        }
    }
    if let Some(b) = c.iteration_best().filter(|_| what.iteration_best) {
        paths.push(PathLayer {
            id: "iteration-best".into(),
            label: label("iteration best", b.length, b.turns),
            cells: c.positions(&b.cells),
            style: style(6),
            width: 2.0,
        });
    }
    if let Some(b) = c.best().filter(|_| what.best) {
        paths.push(PathLayer {
            id: "best".into(),
            label: label("colony best", b.length, b.turns),
            cells: c.positions(&b.cells),
            style: BEST,
            width: 3.0,
        });
    }
    let heat = what.heat.then(|| {
        heat_levels(&scene)
            .iter()
            .map(|&l| l as f64 / 8.0)
            .collect::<Vec<f64>>()
    });
    svg(&MapFigure {
        title: format!(
            "{} on {} ({}×{}), seed {}, iteration {}/{}",
            scene.preset_name(),
            scene.map_name(),
            g.rows(),
            g.cols(),
            c.seed(),
            c.iterations_done(),
            c.iterations_total()
        ),
        grid: g,
        start: scene.start(),
        target: scene.target(),
        heat,
        paths,
        caption: what
            .heat
            .then(|| "red shade: largest pheromone τ on an edge into the cell".to_string()),
    })
}

//! The map panel: two characters per cell so cells look square (one when zoomed out),
//! with the overlays drawn as glyphs, so they read without colour and in snapshots;
//! colour only reinforces them.

use super::Scene;
use super::paint;
use crate::grid::Pos;
use crate::tui::command::Command;
use crate::tui::layout::Viewport;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Widget};

/// Pheromone heat, lowest to highest (level 0 is the plain free cell).
pub const HEAT_RAMP: [char; 8] = ['·', ':', '-', '=', '+', '*', '#', '%'];
/// The colour of each heat level.
pub const HEAT_COLORS: [Color; 8] = [
    Color::DarkGray,
    Color::Blue,
    Color::LightBlue,
    Color::Cyan,
    Color::Green,
    Color::Yellow,
    Color::LightRed,
    Color::Red,
];

pub const FREE: char = '·';
pub const OBSTACLE: char = '█';
pub const BEST: char = '●';
pub const ITERATION_BEST: char = '○';
pub const BASELINE: char = '+';
pub const ANT: char = '¤';
/// Where an ant of the iteration died.
pub const DEAD_ANT: char = '†';
/// A candidate the ant moves to for sure (a chance that would read 100).
pub const SURE: [char; 2] = ['!', '!'];
pub const MOVING_ANT: char = '@';
pub const DISCARDED: char = '×';
/// The cells the moving ant has visited (its tabu list).
pub const TRAIL: char = '~';

const BEST_BIT: u8 = 1;
const ITER_BIT: u8 = 2;
const BASE_BIT: u8 = 4;
const ANT_BIT: u8 = 8;
const TRAIL_BIT: u8 = 16;
const DEAD_BIT: u8 = 32;

pub use crate::tui::model::inspector::Odds;

/// The moving ant's candidates with the chance of each, and the q0 in force (0 when the
/// deterministic transition is off or the guidance fell back to the roulette wheel).
pub fn odds(scene: &Scene) -> Option<(Vec<Odds>, f64)> {
    crate::tui::model::inspector::odds(scene.colony())
}

/// Everything drawn over the cells, gathered once per frame.
struct Layers {
    marks: Vec<u8>,
    /// Heat level per cell (0 = none), when the heat overlay is on.
    heat: Option<Vec<u8>>,
    moving: Option<Pos>,
    /// The moving ant's candidates.
    candidates: Vec<Odds>,
    /// Per cell, which best paths it is on, when the map shows A against B.
    diff: Option<Vec<u8>>,
}

/// Heat level 1..=8 of each cell (0 for none). τ spans orders of magnitude under the
/// max–min bounds (τ_max/τ_min = z = 400), so levels are logarithmic between the smallest
/// and the largest τ on the map; linear between them when they are within a factor of 4.
pub fn heat_levels<'a>(scene: impl Into<Scene<'a>>) -> Vec<u8> {
    let scene = &scene.into();
    let tau = scene.map_colony().cell_pheromone();
    let (min, max, log) = scale_of(&tau);
    let n = HEAT_RAMP.len() as f64;
    tau.iter()
        .map(|&t| {
            if !(max > 0.0 && t > 0.0) {
                return 0;
            }
            let frac = if log {
                (t / min).ln() / (max / min).ln()
            } else if max > min {
                (t - min) / (max - min)
            } else {
                1.0
            };
            ((frac * n).ceil() as usize).clamp(1, HEAT_RAMP.len()) as u8
        })
        .collect()
}

/// The least and the most pheromone on the map and whether the heat levels are
/// logarithmic between them (see [`heat_levels`]); None when there is no pheromone.
pub fn heat_scale(scene: &Scene) -> Option<(f64, f64, bool)> {
    let (min, max, log) = scale_of(&scene.map_colony().cell_pheromone());
    (max > 0.0).then_some((min, max, log))
}

fn scale_of(tau: &[f64]) -> (f64, f64, bool) {
    let max = tau.iter().copied().fold(0.0_f64, f64::max);
    let min = tau
        .iter()
        .copied()
        .filter(|&t| t > 0.0)
        .fold(f64::INFINITY, f64::min);
    (min, max, max > 0.0 && max / min > 4.0)
}

impl Layers {
    fn of(scene: &Scene) -> Layers {
        // A's layers when the map shows A; none but the two best paths for A against B.
        let c = scene.map_colony();
        let g = &scene.map().grid;
        let mut marks = vec![0u8; g.len()];
        let diff = super::ab::diff_cells(scene).filter(|_| !scene.is_stale());
        let fresh = !scene.is_stale() && diff.is_none();
        let o = &scene.ui.overlays;
        let mut mark = |cells: &mut dyn Iterator<Item = usize>, bit: u8| {
            for i in cells {
                if let Some(m) = marks.get_mut(i) {
                    *m |= bit;
                }
            }
        };
        if let Some(b) = c.best().filter(|_| fresh && o.best) {
            mark(&mut b.cells.iter().copied(), BEST_BIT);
        }
        if let Some(b) = c.iteration_best().filter(|_| fresh && o.iteration_best) {
            mark(&mut b.cells.iter().copied(), ITER_BIT);
        }
        if let Some(r) = o.baseline.and_then(|a| scene.baseline(a)) {
            mark(&mut r.path.iter().map(|&p| g.index(p)), BASE_BIT);
        }
        let mut moving = None;
        let mut candidates = Vec::new();
        if fresh && c.in_iteration() {
            if o.ants {
                // Where each ant of the iteration is walking, and where they died.
                use crate::colony::AntStatus;
                let at = |s: AntStatus| {
                    c.ants()
                        .iter()
                        .filter(move |a| a.status() == s)
                        .map(|a| a.position())
                };
                mark(&mut at(AntStatus::Walking), ANT_BIT);
                mark(&mut at(AntStatus::Dead), DEAD_BIT);
                if let Some(a) = c.current_ant().and_then(|i| c.ants().get(i)) {
                    mark(&mut a.path().iter().copied(), TRAIL_BIT);
                }
            }
            if let Some(m) = c.next_move() {
                moving = o.ants.then_some(m.from);
                if o.candidates {
                    candidates = crate::tui::model::inspector::odds(c)
                        .map(|(v, _)| v)
                        .unwrap_or_default();
                }
            }
        }
        Layers {
            marks,
            heat: (fresh && o.heat).then(|| heat_levels(scene)),
            moving,
            candidates,
            diff,
        }
    }
}

/// A chance as two characters: `07`, `37`, `99`, and [`SURE`] for a certain move.
pub fn chance_glyphs(chance: f64) -> [char; 2] {
    if chance >= 0.9995 {
        return SURE;
    }
    let pct = ((chance * 100.0).round() as u32).min(99);
    let d = format!("{pct:02}");
    let mut ch = d.chars();
    [ch.next().unwrap_or('0'), ch.next().unwrap_or('0')]
}

/// What one cell shows: two characters and a style.
fn look(scene: &Scene, l: &Layers, p: Pos) -> ([char; 2], Style) {
    let g = &scene.map().grid;
    let i = g.index(p);
    let s = Style::new();
    let base_second = if l.marks[i] & BASE_BIT != 0 {
        BASELINE
    } else {
        ' '
    };
    if scene.ui.mode.is_editing() && scene.ui.editor.cursor == p {
        return (
            ['[', ']'],
            s.fg(Color::Yellow)
                .add_modifier(Modifier::REVERSED | Modifier::BOLD),
        );
    }
    if p == scene.start() {
        return (
            ['S', ' '],
            s.fg(Color::Black)
                .bg(Color::Green)
                .add_modifier(Modifier::BOLD),
        );
    }
    if p == scene.target() {
        return (
            ['T', ' '],
            s.fg(Color::Black)
                .bg(Color::Red)
                .add_modifier(Modifier::BOLD),
        );
    }
    if l.moving == Some(p) {
        return (
            [MOVING_ANT, ' '],
            s.fg(Color::White)
                .bg(Color::Red)
                .add_modifier(Modifier::BOLD),
        );
    }
    if let Some(k) = l.candidates.iter().find(|c| c.cell == p) {
        if !k.kept {
            return ([DISCARDED, DISCARDED], s.fg(Color::Red));
        }
        let chars = chance_glyphs(k.chance);
        let look = if k.greedy {
            s.fg(Color::Black)
                .bg(Color::Yellow)
                .add_modifier(Modifier::BOLD | Modifier::UNDERLINED)
        } else {
            s.fg(Color::Black)
                .bg(Color::LightGreen)
                .add_modifier(Modifier::BOLD)
        };
        return (chars, look);
    }
    if let Some((glyph, style)) = l.diff.as_ref().and_then(|d| super::ab::diff_look(d[i])) {
        return ([glyph, base_second], style);
    }
    let m = l.marks[i];
    if m & DEAD_BIT != 0 && m & ANT_BIT == 0 {
        return (
            [DEAD_ANT, base_second],
            s.fg(Color::Magenta).add_modifier(Modifier::BOLD),
        );
    }
    if m & ANT_BIT != 0 {
        return (
            [ANT, base_second],
            s.fg(Color::LightGreen).add_modifier(Modifier::BOLD),
        );
    }
    if m & TRAIL_BIT != 0 {
        return ([TRAIL, base_second], s.fg(Color::LightGreen));
    }
    if m & BEST_BIT != 0 {
        return (
            [BEST, base_second],
            s.fg(Color::Yellow).add_modifier(Modifier::BOLD),
        );
    }
    if m & ITER_BIT != 0 {
        return ([ITERATION_BEST, base_second], s.fg(Color::LightCyan));
    }
    if m & BASE_BIT != 0 {
        return (
            [BASELINE, ' '],
            s.fg(Color::LightMagenta).add_modifier(Modifier::BOLD),
        );
    }
    if !g.is_free_index(i) {
        return ([OBSTACLE, OBSTACLE], s.fg(Color::Gray));
    }
    if let Some(h) = &l.heat {
        let lvl = h[i] as usize;
        if lvl > 0 {
            let c = HEAT_RAMP[lvl - 1];
            return ([c, c], s.fg(HEAT_COLORS[lvl - 1]));
        }
    }
    ([FREE, ' '], s.fg(Color::DarkGray))
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    if area.width < 3 || area.height < 3 {
        return;
    }
    let g = &scene.map().grid;
    let vp: Viewport = scene.viewport_in(area);
    let editing = scene.ui.mode.is_editing();
    let mut tail = format!(
        "{} {}×{}",
        if scene.is_dirty() { " *" } else { "" },
        g.rows(),
        g.cols()
    );
    if let Some(view) = super::ab::map_title(scene) {
        tail.push_str(&view);
    }
    if scene.bench.live_edits() {
        tail.push_str(" · live edits");
    }
    if editing {
        tail.push_str(if scene.ui.editor.eraser {
            " · EDIT (erase)"
        } else {
            " · EDIT"
        });
    }
    // The name gives way first (keeping its end: the file name), then the rest.
    let room = (area.width as usize).saturating_sub(4);
    let name_room = room.saturating_sub(tail.chars().count());
    let title = super::fit_end(
        &format!(
            "{}{tail}",
            super::fit_start(scene.map_name(), name_room.max(8))
        ),
        room,
    );
    let mut block = Block::bordered()
        .title(Line::styled(
            format!(" {title} "),
            super::title_style(scene),
        ))
        .border_style(paint(
            scene,
            Style::new().fg(if editing { Color::Yellow } else { Color::Gray }),
        ));
    let bottom = if vp.rows < g.rows() || vp.cols < g.cols() {
        let keys = if scene.interactive {
            format!(
                " · {}{}{}{} {}",
                scene.key(Command::Scroll(0, -5)),
                scene.key(Command::Scroll(5, 0)),
                scene.key(Command::Scroll(-5, 0)),
                scene.key(Command::Scroll(0, 5)),
                scene.key(Command::Zoom)
            )
        } else {
            String::new()
        };
        format!(
            "rows {}–{} cols {}–{}{keys}",
            vp.row,
            vp.row + vp.rows.saturating_sub(1),
            vp.col,
            vp.col + vp.cols.saturating_sub(1),
        )
    } else {
        format!("S {} → T {}", scene.start(), scene.target())
    };
    let bottom = format!(" {} ", super::fit_end(&bottom, room));
    block = block.title_bottom(Line::from(bottom));
    block.render(area, buf);
    let layers = Layers::of(scene);
    for dr in 0..vp.rows {
        for dc in 0..vp.cols {
            let p = Pos::new(vp.row + dr, vp.col + dc);
            let Some((x, y)) = vp.screen_of(p) else {
                continue;
            };
            let (chars, style) = look(scene, &layers, p);
            let style = paint(scene, style);
            for (k, ch) in chars.iter().take(vp.cell_w as usize).enumerate() {
                if let Some(cell) = buf.cell_mut((x + k as u16, y)) {
                    cell.set_char(*ch).set_style(style);
                }
            }
        }
    }
}

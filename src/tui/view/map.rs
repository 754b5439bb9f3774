//! The map panel: two characters per cell so cells look square (one when zoomed out),
//! with the overlays drawn as glyphs, so they read without colour and in snapshots;
//! colour only reinforces them.

use super::{Viewport, paint};
use crate::grid::Pos;
use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::{Margin, Rect};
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
pub const MOVING_ANT: char = '@';
pub const DISCARDED: char = '×';
/// The cells the moving ant has visited (its tabu list).
pub const TRAIL: char = '~';

/// The panel's inside (inside its border).
pub fn inner(area: Rect) -> Rect {
    area.inner(Margin::new(1, 1))
}

const BEST_BIT: u8 = 1;
const ITER_BIT: u8 = 2;
const BASE_BIT: u8 = 4;
const ANT_BIT: u8 = 8;
const TRAIL_BIT: u8 = 16;

/// Everything drawn over the cells, gathered once per frame.
struct Layers {
    marks: Vec<u8>,
    /// Heat level per cell (0 = none), when the heat overlay is on.
    heat: Option<Vec<u8>>,
    moving: Option<Pos>,
    /// The moving ant's candidates: cell, survived guidance, probability.
    candidates: Vec<(Pos, bool, f64)>,
}

/// Heat level 1..=8 of each cell (0 for none). τ spans orders of magnitude under the
/// max–min bounds (τ_max/τ_min = z = 400), so levels are logarithmic between the smallest
/// and the largest τ on the map; linear between them when they are within a factor of 4.
pub fn heat_levels(app: &App) -> Vec<u8> {
    let tau = app.colony().cell_pheromone();
    let max = tau.iter().copied().fold(0.0_f64, f64::max);
    let min = tau
        .iter()
        .copied()
        .filter(|&t| t > 0.0)
        .fold(f64::INFINITY, f64::min);
    let n = HEAT_RAMP.len() as f64;
    let log = max > 0.0 && max / min > 4.0;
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

impl Layers {
    fn of(app: &App) -> Layers {
        let c = app.colony();
        let g = &app.map().grid;
        let mut marks = vec![0u8; g.len()];
        let fresh = !app.is_stale();
        let o = &app.ui.overlays;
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
        if let Some(r) = o.baseline.and_then(|a| app.baseline(a)) {
            mark(&mut r.path.iter().map(|&p| g.index(p)), BASE_BIT);
        }
        let mut moving = None;
        let mut candidates = Vec::new();
        if fresh && c.in_iteration() {
            if o.ants {
                // Where each ant of the iteration is: walking, or where it died.
                use crate::colony::AntStatus;
                let placed: Vec<usize> = c
                    .ants()
                    .iter()
                    .filter(|a| matches!(a.status(), AntStatus::Walking | AntStatus::Dead))
                    .map(|a| a.position())
                    .collect();
                mark(&mut placed.into_iter(), ANT_BIT);
                if let Some(a) = c.current_ant().and_then(|i| c.ants().get(i)) {
                    mark(&mut a.path().iter().copied(), TRAIL_BIT);
                }
            }
            if let Some(m) = c.next_move() {
                moving = o.ants.then_some(m.from);
                if o.candidates {
                    candidates = m
                        .candidates
                        .iter()
                        .map(|k| (k.cell, k.guided || m.fallback, k.probability))
                        .collect();
                }
            }
        }
        Layers {
            marks,
            heat: (fresh && o.heat).then(|| heat_levels(app)),
            moving,
            candidates,
        }
    }
}

/// What one cell shows: two characters and a style.
fn look(app: &App, l: &Layers, p: Pos) -> ([char; 2], Style) {
    let g = &app.map().grid;
    let i = g.index(p);
    let s = Style::new();
    let base_second = if l.marks[i] & BASE_BIT != 0 {
        BASELINE
    } else {
        ' '
    };
    if app.ui.editor.on && app.ui.editor.cursor == p {
        return (
            ['[', ']'],
            s.fg(Color::Yellow)
                .add_modifier(Modifier::REVERSED | Modifier::BOLD),
        );
    }
    if p == app.start() {
        return (
            ['S', ' '],
            s.fg(Color::Black)
                .bg(Color::Green)
                .add_modifier(Modifier::BOLD),
        );
    }
    if p == app.target() {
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
    if let Some(&(_, kept, prob)) = l.candidates.iter().find(|c| c.0 == p) {
        if !kept {
            return ([DISCARDED, DISCARDED], s.fg(Color::Red));
        }
        let pct = (prob * 100.0).round().clamp(0.0, 99.0) as u32;
        let d = format!("{pct:02}");
        let mut ch = d.chars();
        let a = ch.next().unwrap_or('0');
        let b = ch.next().unwrap_or('0');
        return (
            [a, b],
            s.fg(Color::Black)
                .bg(Color::LightGreen)
                .add_modifier(Modifier::BOLD),
        );
    }
    let m = l.marks[i];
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

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    if area.width < 3 || area.height < 3 {
        return;
    }
    let g = &app.map().grid;
    let vp: Viewport = app.viewport_in(area);
    let mut title = format!(
        " {}{} {}×{} ",
        app.map_name(),
        if app.is_dirty() { " *" } else { "" },
        g.rows(),
        g.cols(),
    );
    if app.ui.editor.on {
        title.push_str(if app.ui.editor.eraser {
            "· EDIT (erase) "
        } else {
            "· EDIT "
        });
    }
    let mut block = Block::bordered()
        .title(Line::styled(title, super::title_style(app)))
        .border_style(paint(
            app,
            Style::new().fg(if app.ui.editor.on {
                Color::Yellow
            } else {
                Color::Gray
            }),
        ));
    let bottom = if vp.rows < g.rows() || vp.cols < g.cols() {
        format!(
            " rows {}–{} cols {}–{} · HJKL z ",
            vp.row,
            vp.row + vp.rows.saturating_sub(1),
            vp.col,
            vp.col + vp.cols.saturating_sub(1),
        )
    } else {
        format!(" S {} → T {} ", app.start(), app.target())
    };
    block = block.title_bottom(Line::from(bottom));
    block.render(area, buf);
    let layers = Layers::of(app);
    for dr in 0..vp.rows {
        for dc in 0..vp.cols {
            let p = Pos::new(vp.row + dr, vp.col + dc);
            let Some((x, y)) = vp.screen_of(p) else {
                continue;
            };
            let (chars, style) = look(app, &layers, p);
            let style = paint(app, style);
            for (k, ch) in chars.iter().take(vp.cell_w as usize).enumerate() {
                if let Some(cell) = buf.cell_mut((x + k as u16, y)) {
                    cell.set_char(*ch).set_style(style);
                }
            }
        }
    }
}

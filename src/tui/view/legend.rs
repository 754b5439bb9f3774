//! The legend: every overlay with its key, its glyph and whether it is on.

use super::map::{
    ANT, BASELINE, BEST, DISCARDED, HEAT_COLORS, HEAT_RAMP, ITERATION_BEST, MOVING_ANT, OBSTACLE,
    TRAIL,
};
use super::paint;
use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget};

/// Rows the panel takes (borders included).
pub const HEIGHT: u16 = 6;

/// One legend entry: key, glyph spans, name, on/off (None: always shown).
struct Item {
    key: &'static str,
    glyph: Vec<Span<'static>>,
    name: String,
    on: Option<bool>,
}

impl Item {
    fn width(&self) -> usize {
        let g: usize = self.glyph.iter().map(|s| s.content.chars().count()).sum();
        let key = if self.key.is_empty() {
            0
        } else {
            self.key.chars().count() + 1
        };
        key + g + 1 + self.name.chars().count() + if self.on == Some(false) { 4 } else { 0 }
    }
}

fn items(app: &App) -> Vec<Item> {
    let o = &app.ui.overlays;
    let st = |c: Color| paint(app, Style::new().fg(c).add_modifier(Modifier::BOLD));
    let heat: Vec<Span> = HEAT_RAMP
        .iter()
        .zip(HEAT_COLORS)
        .step_by(2)
        .map(|(&ch, col)| Span::styled(ch.to_string(), paint(app, Style::new().fg(col))))
        .collect();
    let baseline = o
        .baseline
        .map_or("baseline".to_string(), |a| format!("baseline {}", a.name()));
    vec![
        Item {
            key: "p",
            glyph: heat,
            name: "heat (τ)".into(),
            on: Some(o.heat),
        },
        Item {
            key: "b",
            glyph: vec![Span::styled(BEST.to_string(), st(Color::Yellow))],
            name: "best".into(),
            on: Some(o.best),
        },
        Item {
            key: "i",
            glyph: vec![Span::styled(
                ITERATION_BEST.to_string(),
                st(Color::LightCyan),
            )],
            name: "iteration best".into(),
            on: Some(o.iteration_best),
        },
        Item {
            key: "a",
            glyph: vec![
                Span::styled(ANT.to_string(), st(Color::LightGreen)),
                Span::raw(" "),
                Span::styled(MOVING_ANT.to_string(), st(Color::Red)),
                Span::styled(TRAIL.to_string(), st(Color::LightGreen)),
            ],
            name: "ants, moving, its trail".into(),
            on: Some(o.ants),
        },
        Item {
            key: "c",
            glyph: vec![
                Span::styled("37", st(Color::LightGreen)),
                Span::raw(" "),
                Span::styled(format!("{DISCARDED}{DISCARDED}"), st(Color::Red)),
            ],
            name: "candidate %, cut by guidance".into(),
            on: Some(o.candidates),
        },
        Item {
            key: "o",
            glyph: vec![Span::styled(BASELINE.to_string(), st(Color::LightMagenta))],
            name: baseline,
            on: Some(o.baseline.is_some()),
        },
        Item {
            key: "",
            glyph: vec![Span::styled(
                format!("{OBSTACLE}{OBSTACLE}"),
                paint(app, Style::new().fg(Color::Gray)),
            )],
            name: "obstacle".into(),
            on: None,
        },
    ]
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let block = Block::bordered().title(Line::styled(
        " legend (key glyph name) ",
        super::title_style(app),
    ));
    let width = block.inner(area).width as usize;
    let mut lines: Vec<Line> = Vec::new();
    let mut current: Vec<Span> = Vec::new();
    let mut used = 0;
    for it in items(app) {
        let w = it.width();
        if used > 0 && used + 2 + w > width {
            lines.push(Line::from(std::mem::take(&mut current)));
            used = 0;
        }
        if used > 0 {
            current.push(Span::raw("  "));
            used += 2;
        }
        let dim = it.on == Some(false);
        if !it.key.is_empty() {
            current.push(Span::styled(
                it.key,
                Style::new().add_modifier(Modifier::BOLD | Modifier::UNDERLINED),
            ));
            current.push(Span::raw(" "));
        }
        if dim {
            current.extend(
                it.glyph
                    .into_iter()
                    .map(|s| s.style(paint(app, Style::new().fg(Color::DarkGray)))),
            );
        } else {
            current.extend(it.glyph);
        }
        let name_style = if dim {
            paint(app, Style::new().fg(Color::DarkGray))
        } else {
            Style::new()
        };
        current.push(Span::styled(format!(" {}", it.name), name_style));
        if dim {
            current.push(Span::styled(" off", name_style));
        }
        used += w;
    }
    if !current.is_empty() {
        lines.push(Line::from(current));
    }
    Paragraph::new(lines).block(block).render(area, buf);
}

//! The legend: every overlay with its key, its glyph and whether it is on.

use super::Scene;
use super::map::{
    ANT, BASELINE, BEST, DEAD_ANT, DISCARDED, HEAT_COLORS, HEAT_RAMP, ITERATION_BEST, MOVING_ANT,
    OBSTACLE, SURE, TRAIL, heat_scale,
};
use super::paint;
use crate::tui::command::Command;
use crate::tui::overlay::Overlay;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

/// One legend entry: key, glyph spans, name, on/off (None: always shown).
struct Item {
    key: String,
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

/// A pheromone level for the heat scale: three decimals where they say something, else
/// scientific notation (a backtracking run's 0.000…0.001 is 4.1e-5…8.2e-4).
fn tau_text(v: f64) -> String {
    if v == 0.0 || (0.01..1000.0).contains(&v.abs()) {
        format!("{v:.3}")
    } else {
        format!("{v:.1e}")
    }
}

fn items(scene: &Scene) -> Vec<Item> {
    let o = &scene.ui.overlays;
    let st = |c: Color| paint(scene, Style::new().fg(c).add_modifier(Modifier::BOLD));
    let key = |c: Command| {
        if scene.interactive {
            scene.key(c)
        } else {
            String::new()
        }
    };
    let candidate = |bg: Color| {
        paint(
            scene,
            Style::new()
                .fg(Color::Black)
                .bg(bg)
                .add_modifier(Modifier::BOLD),
        )
    };
    let heat: Vec<Span> = HEAT_RAMP
        .iter()
        .zip(HEAT_COLORS)
        .map(|(&ch, col)| Span::styled(ch.to_string(), paint(scene, Style::new().fg(col))))
        .collect();
    // The scale the levels are drawn on: log (or linear) between the least and the most
    // pheromone on the map.
    let scale = match o.heat.then(|| heat_scale(scene)).flatten() {
        Some((lo, hi, true)) => format!("τ log {}…{}", tau_text(lo), tau_text(hi)),
        Some((lo, hi, false)) => format!("τ linear {}…{}", tau_text(lo), tau_text(hi)),
        // Off, the scale is not known yet (log or linear is chosen by the spread of τ).
        None => "heat τ".into(),
    };
    let baseline = o
        .baseline
        .map_or("baseline".to_string(), |a| format!("baseline {}", a.name()));
    let sure: String = SURE.iter().collect();
    // With a reference pinned, the map views come first (what the map shows now).
    let views = super::ab::legend_item(scene).map(|(key, glyph, name)| Item {
        key,
        glyph,
        name,
        on: None,
    });
    views
        .into_iter()
        .chain([
            Item {
                key: key(Command::Toggle(Overlay::Heat)),
                glyph: heat,
                name: scale,
                on: Some(o.heat),
            },
            Item {
                key: key(Command::Toggle(Overlay::Best)),
                glyph: vec![Span::styled(BEST.to_string(), st(Color::Yellow))],
                name: "best".into(),
                on: Some(o.best),
            },
            Item {
                key: key(Command::Toggle(Overlay::IterationBest)),
                glyph: vec![Span::styled(
                    ITERATION_BEST.to_string(),
                    st(Color::LightCyan),
                )],
                name: "iteration best".into(),
                on: Some(o.iteration_best),
            },
            Item {
                key: key(Command::Toggle(Overlay::Ants)),
                glyph: vec![
                    Span::styled(ANT.to_string(), st(Color::LightGreen)),
                    Span::styled(DEAD_ANT.to_string(), st(Color::Magenta)),
                    Span::raw(" "),
                    Span::styled(MOVING_ANT.to_string(), st(Color::Red)),
                    Span::styled(TRAIL.to_string(), st(Color::LightGreen)),
                ],
                name: "ant, dead, moving, trail".into(),
                on: Some(o.ants),
            },
            Item {
                key: key(Command::Toggle(Overlay::Candidates)),
                // As the map draws them: a candidate's chance on green.
                glyph: vec![
                    Span::styled("37", candidate(Color::LightGreen)),
                    Span::raw(" "),
                    Span::styled(sure, candidate(Color::LightGreen)),
                    Span::raw(" "),
                    Span::styled(format!("{DISCARDED}{DISCARDED}"), st(Color::Red)),
                ],
                name: "chance %, sure, cut".into(),
                on: Some(o.candidates),
            },
            // The greedy candidate (taken with probability q0) on yellow.
            Item {
                key: String::new(),
                glyph: vec![Span::styled(
                    "52",
                    candidate(Color::Yellow).add_modifier(Modifier::UNDERLINED),
                )],
                name: "greedy (q0)".into(),
                on: Some(o.candidates),
            },
            Item {
                key: key(Command::CycleBaseline),
                glyph: vec![Span::styled(BASELINE.to_string(), st(Color::LightMagenta))],
                name: baseline,
                on: Some(o.baseline.is_some()),
            },
            Item {
                key: String::new(),
                glyph: vec![Span::styled(
                    format!("{OBSTACLE}{OBSTACLE}"),
                    paint(scene, Style::new().fg(Color::Gray)),
                )],
                name: "obstacle".into(),
                on: None,
            },
        ])
        .collect()
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let block = super::panel(scene, area, "legend (key glyph name)");
    let width = block.inner(area).width as usize;
    let mut lines: Vec<Line> = Vec::new();
    let mut current: Vec<Span> = Vec::new();
    let mut used = 0;
    for it in items(scene) {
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
                it.key.clone(),
                Style::new().add_modifier(Modifier::BOLD | Modifier::UNDERLINED),
            ));
            current.push(Span::raw(" "));
        }
        if dim {
            current.extend(
                it.glyph
                    .into_iter()
                    .map(|s| s.style(paint(scene, Style::new().fg(Color::DarkGray)))),
            );
        } else {
            current.extend(it.glyph);
        }
        let name_style = if dim {
            paint(scene, Style::new().fg(Color::DarkGray))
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

#[cfg(test)]
mod tests {
    use super::tau_text;

    #[test]
    fn small_and_large_pheromone_levels_are_in_scientific_notation() {
        assert_eq!(tau_text(0.29), "0.290");
        assert_eq!(tau_text(4.1e-5), "4.1e-5");
        assert_eq!(tau_text(8.24e-4), "8.2e-4");
        assert_eq!(tau_text(25000.0), "2.5e4");
        assert_eq!(tau_text(0.0), "0.000");
    }
}

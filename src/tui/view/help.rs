//! The help overlay (`?`): every key.

use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Flex, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

/// (keys, what they do); an empty key starts a section.
pub const KEYS: &[(&str, &str)] = &[
    ("", "Running"),
    ("space", "run / pause"),
    (".", "one move of the current ant"),
    ("m", "one ant (walks to T or dies)"),
    ("n", "one iteration"),
    ("N", "run to the end (stays responsive)"),
    ("r / R", "restart, same seed / new seed"),
    ("+ / -", "faster / slower"),
    ("1 … 5", "Table 1 variant aco aco1 aco2 aco3 msaaco"),
    ("", "Tuning"),
    ("↑ / ↓", "choose a parameter"),
    ("← / →", "change it (switches restart, same seed)"),
    ("Enter", "type a value (Esc cancels)"),
    ("", "Overlays and view"),
    ("p b i", "pheromone heat · best · iteration best"),
    ("a c", "ants · the moving ant's candidates"),
    ("o", "cycle a baseline path (A*, JPS, …)"),
    ("H J K L", "scroll the map (PgUp/PgDn, wheel)"),
    ("z", "zoom: 2 or 1 characters per cell"),
    ("", "Editing (e)"),
    ("e / Enter", "enter / leave edit mode"),
    ("arrows hjkl", "move the cursor (HJKL by 10)"),
    ("x / space", "toggle an obstacle"),
    ("s / t", "put S / T on the cursor"),
    ("mouse", "drag paints, right button/shift erases"),
    ("E", "left button erases (tool)"),
    ("u / C", "undo / clear the map"),
    ("n / g", "new empty map / random (density)"),
    ("w / W", "save (atomic) / save as"),
    ("", "Always"),
    ("?", "this help"),
    ("q / Ctrl-C", "quit (q asks if edits are unsaved)"),
];

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let _ = app;
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let lines: Vec<Line> = KEYS
        .iter()
        .map(|&(k, what)| {
            if k.is_empty() {
                Line::from(Span::styled(what, bold.add_modifier(Modifier::UNDERLINED)))
            } else {
                Line::from(vec![
                    Span::styled(format!("  {k:<12}"), bold),
                    Span::raw(what),
                ])
            }
        })
        .collect();
    let h = (lines.len() as u16 + 2).min(area.height);
    let w = 60.min(area.width);
    let [v] = Layout::vertical([Constraint::Length(h)])
        .flex(Flex::Center)
        .areas(area);
    let [popup] = Layout::horizontal([Constraint::Length(w)])
        .flex(Flex::Center)
        .areas(v);
    Clear.render(popup, buf);
    Paragraph::new(lines)
        .block(Block::bordered().title(" keys (any key closes) "))
        .render(popup, buf);
}

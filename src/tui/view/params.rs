//! The parameter panel: every SPEC 6 name with its value, the selected one highlighted,
//! switches as check boxes. A list taller than the panel scrolls with the selection.

use super::paint;
use crate::colony::Variant;
use crate::colony::registry::{PARAMS, Value};
use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::{Margin, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Widget};

/// Rows above the list (the variant line).
const HEADER: u16 = 1;

/// The first list row shown and how many fit: a pure function of the selection and the
/// panel's height, so the mouse hit-test agrees with the drawing.
fn window(selected: usize, inner: Rect) -> (usize, usize) {
    let n = PARAMS.len();
    let rows = (inner.height.saturating_sub(HEADER + 1) as usize).clamp(1, n);
    let first = selected.saturating_sub(rows / 2).min(n - rows);
    (first, rows)
}

/// The parameter under a click, if any.
pub fn param_at(app: &App, area: Rect, x: u16, y: u16) -> Option<usize> {
    let inner = area.inner(Margin::new(1, 1));
    if x < inner.x || x >= inner.right() || y < inner.y + HEADER {
        return None;
    }
    let (first, rows) = window(app.ui.selected, inner);
    let row = (y - inner.y - HEADER) as usize;
    (row < rows).then_some(first + row)
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let config = app.colony().config();
    let block = Block::bordered().title(Line::styled(
        format!(" parameters · preset {} ", app.preset_name()),
        super::title_style(app),
    ));
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.height == 0 || inner.width < 10 {
        return;
    }
    let variant = Variant::of(&config.strategies)
        .map(|v| format!("variant {} (1–5 switch)", v.name()))
        .unwrap_or_else(|| "variant: custom switches (1–5 presets)".into());
    buf.set_stringn(
        inner.x,
        inner.y,
        variant,
        inner.width as usize,
        paint(app, Style::new().fg(Color::Gray)),
    );
    let (first, rows) = window(app.ui.selected, inner);
    let w = inner.width as usize;
    for (k, spec) in PARAMS.iter().enumerate().skip(first).take(rows) {
        let name = spec.name;
        let y = inner.y + HEADER + (k - first) as u16;
        let selected = k == app.ui.selected;
        let value = spec.get(config);
        let shown = if let Value::Bool(on) = value {
            if on { "[x]" } else { "[ ]" }.to_string()
        } else if !spec.is_number() && selected {
            format!("‹{value}›")
        } else {
            value.to_string()
        };
        let marker = if selected { "▶ " } else { "  " };
        let vw = shown.chars().count();
        let name_w = w.saturating_sub(2 + vw + 1).min(24);
        let mut label: String = name.chars().take(name_w).collect();
        if name.chars().count() > name_w && name_w > 0 {
            label.pop();
            label.push('…');
        }
        let pad = w.saturating_sub(2 + label.chars().count() + vw);
        let style = if selected && app.ui.color {
            Style::new()
                .fg(Color::Black)
                .bg(Color::Cyan)
                .add_modifier(Modifier::BOLD)
        } else if selected {
            Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
        } else if spec.is_switch() {
            paint(app, Style::new().fg(Color::LightBlue))
        } else {
            Style::new()
        };
        let line = Line::from(vec![
            Span::raw(marker),
            Span::raw(label),
            Span::raw(" ".repeat(pad)),
            Span::raw(shown),
        ])
        .style(style);
        buf.set_line(inner.x, y, &line, inner.width);
    }
    let hint_y = inner.y + HEADER + rows as u16;
    if hint_y < inner.bottom() {
        buf.set_stringn(
            inner.x,
            hint_y,
            "↑↓ choose · ←→ change · Enter type",
            w,
            paint(app, Style::new().fg(Color::DarkGray)),
        );
    }
}

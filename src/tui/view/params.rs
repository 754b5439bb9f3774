//! The parameter panel: every SPEC 6 name with its value, the selected one highlighted,
//! switches as check boxes. A list taller than the panel scrolls with the selection.

use super::{fit_start, paint};
use crate::colony::Variant;
use crate::colony::registry::{PARAMS, Value};
use crate::tui::action::Command;
use crate::tui::app::App;
use crate::tui::layout::{PARAMS_HEADER as HEADER, param_window};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Widget};

/// The panel's title: the variant running and where the values came from (a file preset
/// by its path), shortened to fit.
fn title(app: &App, area: Rect) -> String {
    let config = app.colony().config();
    let variant = Variant::of(&config.strategies).map_or("custom switches", |v| v.name());
    let source = app.preset_label();
    let room = (area.width as usize).saturating_sub(4);
    if source == variant {
        return format!("parameters · {variant}");
    }
    let head = format!("parameters · {variant} · ");
    let head = if head.chars().count() + 8 > room {
        format!("{variant} · ")
    } else {
        head
    };
    let left = room.saturating_sub(head.chars().count());
    format!("{head}{}", fit_start(&source, left))
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let config = app.colony().config();
    let block = Block::bordered().title(Line::styled(
        format!(" {} ", title(app, area)),
        super::title_style(app),
    ));
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.height == 0 || inner.width < 10 {
        return;
    }
    let keys = format!(
        "{}–{}",
        app.key(Command::Variant(Variant::Aco)),
        app.key(Command::Variant(Variant::MsAaco))
    );
    let variant = match Variant::of(&config.strategies) {
        Some(v) if app.ui.interactive => format!("variant {} ({keys} switch)", v.name()),
        Some(v) => format!("variant {}", v.name()),
        None if app.ui.interactive => format!("variant: custom switches ({keys} presets)"),
        None => "variant: custom switches".into(),
    };
    buf.set_stringn(
        inner.x,
        inner.y,
        variant,
        inner.width as usize,
        paint(app, Style::new().fg(Color::Gray)),
    );
    let (first, rows, hint) = param_window(area, app.ui.selected, PARAMS.len());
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
    if hint && app.ui.interactive && hint_y < inner.bottom() {
        let k = |c| app.key(c);
        let text = format!(
            "{}{} choose · {}{} change · {} type",
            k(Command::SelectParam(-1)),
            k(Command::SelectParam(1)),
            k(Command::ChangeParam(-1)),
            k(Command::ChangeParam(1)),
            k(Command::TypeParam)
        );
        buf.set_stringn(
            inner.x,
            hint_y,
            text,
            w,
            paint(app, Style::new().fg(Color::DarkGray)),
        );
    }
}

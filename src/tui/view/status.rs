//! The status line: the last message (or the prompt, or a question) and the key hints of
//! the current mode; and the notice shown instead of everything on a too-small terminal.

use super::paint;
use super::{MIN_HEIGHT, MIN_WIDTH};
use crate::tui::app::App;
use crate::tui::ui::{PromptKind, Question};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget, Wrap};

fn hints(app: &App) -> &'static str {
    if app.ui.question.is_some() {
        "answer with the keys named above · Esc cancels"
    } else if app.ui.prompt.is_some() {
        "Enter applies · Esc cancels · Backspace deletes"
    } else if app.ui.picker.is_some() {
        "↑↓ choose · Enter loads · Esc cancels"
    } else if app.ui.help {
        "↑↓ PgUp PgDn scroll · any other key closes the help"
    } else if app.ui.editor.on {
        "hjkl move · x wall · s/t S/T · drag paints, right erases · u undo · C clear · g random · n new · w save · e done · ? more"
    } else {
        "space run · .mnN step · rR restart · +- speed · 1-5 variant · ↑↓←→⏎ tune · pbiaco layers · e edit · ? help · q quit"
    }
}

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let (text, style) = if let Some(q) = &app.ui.question {
        let t = match q {
            Question::Quit => "unsaved map edits: y quit without saving · w save and quit · n stay".to_string(),
            Question::ReloadMap(_) => {
                "the map file changed on disk but the map has unsaved edits: y reload it (edits lost) · n keep the edits".to_string()
            }
        };
        (
            t,
            Style::new()
                .fg(Color::Black)
                .bg(Color::Yellow)
                .add_modifier(Modifier::BOLD),
        )
    } else if let Some(p) = &app.ui.prompt {
        let label = match &p.kind {
            PromptKind::Param(name) => format!("{name} = "),
            PromptKind::SaveAs => "save the map as: ".into(),
            PromptKind::NewMap => "new map size (ROWSxCOLS): ".into(),
            PromptKind::RandomMap => "random obstacles, density 0–0.9: ".into(),
            PromptKind::SavePreset => "save the parameters as a preset: ".into(),
        };
        (
            format!("{label}{}▏", p.text),
            Style::new().fg(Color::White).bg(Color::Blue),
        )
    } else if app.ui.message.error {
        (
            app.ui.message.text.clone(),
            Style::new()
                .fg(Color::LightRed)
                .add_modifier(Modifier::BOLD),
        )
    } else {
        (app.ui.message.text.clone(), Style::new().fg(Color::White))
    };
    let style = paint(app, style);
    let top = Rect { height: 1, ..area };
    buf.set_style(top, style);
    buf.set_stringn(
        area.x,
        area.y,
        format!(" {text}"),
        area.width as usize,
        style,
    );
    if area.height > 1 {
        let hint = Line::from(vec![Span::styled(
            format!(" {}", hints(app)),
            paint(app, Style::new().fg(Color::DarkGray)),
        )]);
        buf.set_line(area.x, area.y + 1, &hint, area.width);
    }
}

/// Drawn instead of the panels when the terminal is below the minimum.
pub fn too_small(area: Rect, buf: &mut Buffer) {
    let text = format!(
        "The terminal is too small: {}×{}. antlab needs at least {MIN_WIDTH}×{MIN_HEIGHT}. Enlarge the window (or press q to quit).",
        area.width, area.height
    );
    Paragraph::new(text)
        .wrap(Wrap { trim: true })
        .render(area, buf);
}

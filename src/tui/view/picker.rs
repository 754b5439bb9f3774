//! The preset picker (`O`): the shipped presets and the `presets/*.ron` files, one chosen.

use crate::tui::app::App;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Clear, List, ListState, StatefulWidget, Widget};

pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    let Some(picker) = &app.ui.picker else {
        return;
    };
    let labels: Vec<String> = picker.entries.iter().map(|e| e.label()).collect();
    let title = " load a preset (↑↓ choose · Enter loads · Esc cancels) ";
    let widest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as u16;
    let w = (widest + 4)
        .max(title.chars().count() as u16 + 2)
        .min(area.width);
    // Leave the status line below free: a broken file's error shows there.
    let h = (labels.len() as u16 + 2).min(area.height.saturating_sub(4).max(3));
    let popup = super::centered(area, w, h);
    Clear.render(popup, buf);
    // Without colour (NO_COLOR) the chosen row is shown reversed instead.
    let highlight = if app.ui.color {
        Style::new().fg(Color::Black).bg(Color::Cyan)
    } else {
        Style::new().add_modifier(Modifier::REVERSED)
    }
    .add_modifier(Modifier::BOLD);
    let list = List::new(labels)
        .block(Block::bordered().title(title))
        .highlight_symbol("▶ ")
        .highlight_style(highlight);
    let mut state = ListState::default().with_selected(Some(picker.selected));
    StatefulWidget::render(list, popup, buf, &mut state);
}

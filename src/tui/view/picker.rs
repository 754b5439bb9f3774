//! A list pop-up: the preset picker, the map picker, a `.scen` file's problems, the
//! messages (each in full, wrapped). Its keys are on the status line (the list's hints).

use super::Scene;
use super::fit_end;
use crate::tui::mode::Picker;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Text};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState, StatefulWidget, Widget};

/// `text` in lines of at most `width` characters.
fn wrapped(text: &str, width: usize) -> Text<'static> {
    Text::from(
        crate::tui::layout::wrap_whole(text, width)
            .into_iter()
            .map(Line::raw)
            .collect::<Vec<_>>(),
    )
}

pub fn render(scene: &Scene, picker: &Picker, area: Rect, buf: &mut Buffer) {
    let labels = picker.labels();
    let rows = picker.rows();
    let title = picker.title_with_filter();
    let popup = picker.popup(area);
    let room = (popup.width as usize).saturating_sub(4);
    let items: Vec<ListItem> = if labels.is_empty() {
        vec![ListItem::new("(nothing here)")]
    } else if rows.is_empty() {
        vec![ListItem::new(
            "(no row holds the filter; backspace deletes)",
        )]
    } else if picker.wraps() {
        rows.iter()
            .map(|&i| ListItem::new(wrapped(&labels[i], room)))
            .collect()
    } else {
        rows.iter()
            .map(|&i| ListItem::new(fit_end(&labels[i], room)))
            .collect()
    };
    Clear.render(popup, buf);
    // Without colour (NO_COLOR) the chosen row is shown reversed instead.
    let highlight = if scene.ui.color {
        Style::new().fg(Color::Black).bg(Color::Cyan)
    } else {
        Style::new().add_modifier(Modifier::REVERSED)
    }
    .add_modifier(Modifier::BOLD);
    let list = List::new(items)
        .block(Block::bordered().title(fit_end(&title, room + 2)))
        .highlight_symbol("▶ ")
        .highlight_style(highlight);
    let mut state = ListState::default().with_selected(picker.position());
    StatefulWidget::render(list, popup, buf, &mut state);
}

//! A list pop-up: the preset picker, the map picker, a `.scen` file's problems, the
//! messages. Its keys are on the status line (the list's hints).

use super::fit_end;
use crate::tui::app::App;
use crate::tui::layout::list_popup;
use crate::tui::mode::Picker;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Clear, List, ListState, StatefulWidget, Widget};

pub fn render(app: &App, picker: &Picker, area: Rect, buf: &mut Buffer) {
    let labels = picker.labels();
    let title = format!(" {} ", picker.title());
    let widest = labels
        .iter()
        .map(|l| l.chars().count())
        .chain([title.chars().count()])
        .max()
        .unwrap_or(0) as u16;
    let popup = list_popup(area, widest, labels.len().max(1));
    let room = (popup.width as usize).saturating_sub(4);
    let labels: Vec<String> = labels.into_iter().map(|l| fit_end(&l, room)).collect();
    Clear.render(popup, buf);
    // Without colour (NO_COLOR) the chosen row is shown reversed instead.
    let highlight = if app.ui.color {
        Style::new().fg(Color::Black).bg(Color::Cyan)
    } else {
        Style::new().add_modifier(Modifier::REVERSED)
    }
    .add_modifier(Modifier::BOLD);
    let list = List::new(if labels.is_empty() {
        vec!["(nothing here)".to_string()]
    } else {
        labels
    })
    .block(Block::bordered().title(fit_end(&title, room + 2)))
    .highlight_symbol("▶ ")
    .highlight_style(highlight);
    let mut state = ListState::default().with_selected(Some(picker.selected));
    StatefulWidget::render(list, popup, buf, &mut state);
}

//! A list pop-up: the preset picker, the map picker, a `.scen` file's problems, the
//! messages (each in full, wrapped). Its keys are on the status line (the list's hints).

use super::Scene;
use super::fit_end;
use crate::tui::layout::list_popup;
use crate::tui::mode::{Picker, PickerKind};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Text};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState, StatefulWidget, Widget};

/// `text` in lines of at most `width` characters.
fn wrapped(text: &str, width: usize) -> Text<'static> {
    Text::from(
        super::wrap_whole(text, width)
            .into_iter()
            .map(Line::raw)
            .collect::<Vec<_>>(),
    )
}

pub fn render(scene: &Scene, picker: &Picker, area: Rect, buf: &mut Buffer) {
    let labels = picker.labels();
    let title = format!(" {} ", picker.title());
    let widest = labels
        .iter()
        .map(|l| l.chars().count())
        .chain([title.chars().count()])
        .max()
        .unwrap_or(0) as u16;
    let wrap = matches!(
        picker.kind,
        PickerKind::Messages(_) | PickerKind::TuningLog(_)
    );
    let popup = list_popup(area, widest, labels.len().max(1));
    let room = (popup.width as usize).saturating_sub(4);
    // Wrapped rows take as many lines as they need.
    let popup = if wrap {
        let lines = labels
            .iter()
            .map(|l| super::wrap_whole(l, room).len().max(1))
            .sum::<usize>();
        list_popup(area, widest, lines)
    } else {
        popup
    };
    let items: Vec<ListItem> = if labels.is_empty() {
        vec![ListItem::new("(nothing here)")]
    } else if wrap {
        labels
            .iter()
            .map(|l| ListItem::new(wrapped(l, room)))
            .collect()
    } else {
        labels
            .iter()
            .map(|l| ListItem::new(fit_end(l, room)))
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
    let mut state = ListState::default().with_selected(Some(picker.selected));
    StatefulWidget::render(list, popup, buf, &mut state);
}

//! The palette pop-up: what is typed on its first line, then every matching action with
//! its key, its `keys.ron` name and what it does; the chosen row highlighted.

use super::Scene;
use super::fit_end;
use crate::tui::layout::list_popup;
use crate::tui::mode::Base;
use crate::tui::palette::{self, Palette};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState, StatefulWidget, Widget};

pub fn render(scene: &Scene, palette: &Palette, back: Base, area: Rect, buf: &mut Buffer) {
    let shown = palette::shown(scene.keymap, back, &palette.query);
    let keys: Vec<String> = shown
        .iter()
        .map(|b| {
            let keys: Vec<String> = b.keys.iter().map(|k| k.label()).collect();
            if keys.is_empty() {
                "(unbound)".to_string()
            } else {
                keys.join(" ")
            }
        })
        .collect();
    let key_width = keys.iter().map(|k| k.chars().count()).max().unwrap_or(0);
    let name_width = shown
        .iter()
        .map(|b| b.full_name().chars().count())
        .max()
        .unwrap_or(0);
    let labels: Vec<String> = shown
        .iter()
        .zip(&keys)
        .map(|(b, k)| {
            format!(
                "{k:<key_width$}  {:<name_width$}  {}",
                b.full_name(),
                b.help
            )
        })
        .collect();
    let title = format!(
        " : {}▏ · {} of {} actions ",
        palette.query,
        shown.len(),
        palette::actions(scene.keymap, back).len()
    );
    let widest = labels
        .iter()
        .map(|l| l.chars().count())
        .chain([title.chars().count()])
        .max()
        .unwrap_or(0) as u16;
    let popup = list_popup(area, widest, labels.len().max(1));
    let room = (popup.width as usize).saturating_sub(4);
    let items: Vec<ListItem> = if labels.is_empty() {
        vec![ListItem::new("(no action matches: backspace to widen)")]
    } else {
        labels
            .iter()
            .map(|l| ListItem::new(fit_end(l, room)))
            .collect()
    };
    Clear.render(popup, buf);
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
    let selected = (!labels.is_empty()).then_some(palette.selected);
    let mut state = ListState::default().with_selected(selected);
    StatefulWidget::render(list, popup, buf, &mut state);
}

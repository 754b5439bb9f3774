//! The help overlay: every binding of the keymap, by section, in as many columns as the
//! width allows; it scrolls when even those do not fit (see
//! [`crate::tui::layout::help_layout`]).

use super::Scene;
use super::fit_end;
use crate::tui::keymap::HelpSection;
use crate::tui::layout::{HELP_COLUMN_W, help_layout};
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Widget};

/// Width of the keys column.
const KEYS_W: usize = 18;

/// Every row of the help, sections one after another.
fn rows(sections: &[HelpSection]) -> Vec<Line<'static>> {
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let text_w = HELP_COLUMN_W as usize - KEYS_W - 2;
    let mut out = Vec::new();
    for s in sections {
        out.push(Line::from(Span::styled(
            s.title,
            bold.add_modifier(Modifier::UNDERLINED),
        )));
        for l in &s.lines {
            out.push(Line::from(vec![
                Span::styled(format!(" {:<KEYS_W$} ", fit_end(&l.keys, KEYS_W)), bold),
                Span::raw(fit_end(l.text, text_w)),
            ]));
        }
    }
    out
}

pub fn render(scene: &Scene, scroll: u16, area: Rect, buf: &mut Buffer) {
    let sections = scene.keymap().help();
    let l = help_layout(area, &scene.keymap().help_rows());
    let scroll = scroll.min(l.max_scroll());
    Clear.render(l.popup, buf);
    // How to scroll and close is on the status line (the help's own hints).
    let mut block = Block::bordered().title(" every key ");
    if l.max_scroll() > 0 {
        block = block.title_bottom(format!(
            " rows {}–{} of {} ",
            scroll + 1,
            scroll + l.visible,
            l.rows
        ));
    }
    let inner = block.inner(l.popup);
    block.render(l.popup, buf);
    let all = rows(&sections);
    let slots = Layout::horizontal(
        l.columns
            .iter()
            .map(|_| Constraint::Length(HELP_COLUMN_W + 2)),
    )
    .split(inner);
    for (range, slot) in l.columns.iter().zip(slots.iter()) {
        let lines: Vec<Line> = all[range.clone()].to_vec();
        Paragraph::new(lines).scroll((scroll, 0)).render(*slot, buf);
    }
}

//! Drawing: a frame is a pure function of the [`App`] (`impl Widget for &App`), one file
//! per panel, each drawn in the rectangle [`crate::tui::layout`] gives it (the same ones
//! the mouse is hit-tested against).

mod ab;
mod chart;
pub(crate) mod help;
mod legend;
pub mod map;
mod marks;
mod params;
mod picker;
mod stats;
mod status;
mod verdict;

use super::app::App;
use super::mode::Mode;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Widget};

/// A style that is dropped when colour is off (NO_COLOR); modifiers are kept.
pub(crate) fn paint(app: &App, style: Style) -> Style {
    if app.ui.color {
        style
    } else {
        Style {
            fg: None,
            bg: None,
            ..style
        }
    }
}

pub(crate) fn title_style(app: &App) -> Style {
    paint(
        app,
        Style::new().fg(Color::Cyan).add_modifier(Modifier::BOLD),
    )
}

/// `text` in at most `room` characters: whole when it fits, else its end cut off behind
/// an ellipsis — shortened on purpose, never clipped mid-word by the border.
pub(crate) fn fit_end(text: &str, room: usize) -> String {
    let n = text.chars().count();
    if n <= room {
        return text.to_string();
    }
    if room == 0 {
        return String::new();
    }
    let mut out: String = text.chars().take(room - 1).collect();
    out.push('…');
    out
}

/// Like [`fit_end`] but keeps the end (a path's file name): `…/presets/my.ron`.
pub(crate) fn fit_start(text: &str, room: usize) -> String {
    let n = text.chars().count();
    if n <= room {
        return text.to_string();
    }
    if room == 0 {
        return String::new();
    }
    let mut out = String::from("…");
    out.extend(text.chars().skip(n - (room - 1)));
    out
}

/// A bordered panel titled ` title ` (shortened to fit the top border).
pub(crate) fn panel(app: &App, area: Rect, title: &str) -> Block<'static> {
    let room = (area.width as usize).saturating_sub(4);
    Block::bordered().title(Line::styled(
        format!(" {} ", fit_end(title, room)),
        title_style(app),
    ))
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let a = self.areas_in(area);
        if a.too_small {
            status::too_small(self, area, buf);
            return;
        }
        map::render(self, a.map, buf);
        stats::render(self, a.stats, buf);
        legend::render(self, a.legend, buf);
        chart::render(self, a.chart, buf);
        params::render(self, a.params, buf);
        status::render(self, a.status, buf);
        match &self.ui.mode {
            Mode::Help { scroll, .. } => help::render(self, *scroll, area, buf),
            Mode::Picker { picker, .. } => picker::render(self, picker, area, buf),
            Mode::Verdict { .. } => verdict::render(self, area, buf),
            _ => {}
        }
    }
}

/// Draws the app into a frame: what the event loop calls.
pub fn draw(app: &App, frame: &mut ratatui::Frame) {
    frame.render_widget(app, frame.area());
}

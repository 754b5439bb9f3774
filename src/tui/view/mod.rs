//! Drawing: a frame is a pure function of a [`Scene`] (`impl Widget for &Scene`: the
//! components and the interface state, borrowed read-only), one file per panel, each drawn
//! in the rectangle [`crate::tui::layout`] gives it (the same ones the mouse is hit-tested
//! against). Nothing here knows the [`crate::tui::App`]; it lends its scene to be drawn.

mod ab;
mod chart;
pub(crate) mod help;
pub mod inspector;
mod landscape;
mod legend;
pub mod map;
mod marks;
mod palette;
mod params;
mod picker;
mod scene;
mod stats;
mod status;
mod verdict;

pub use chart::iteration_at as chart_iteration_at;
pub use scene::Scene;

use super::mode::Mode;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Widget};

/// A style that is dropped when colour is off (NO_COLOR); modifiers are kept.
pub(crate) fn paint(scene: &Scene, style: Style) -> Style {
    if scene.ui.color {
        style
    } else {
        Style {
            fg: None,
            bg: None,
            ..style
        }
    }
}

pub(crate) fn title_style(scene: &Scene) -> Style {
    paint(
        scene,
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

/// A parameter's value as the panels show it: a number far from 1 in scientific notation
/// (`1e-320`, `1e300`; plain `{}` would print hundreds of digits), either form the
/// shortest that reads back to the same number, as `--set` and the prompt take it.
pub(crate) fn value_text(v: &crate::colony::registry::Value) -> String {
    match *v {
        crate::colony::registry::Value::Float(x) if x != 0.0 && !(1e-4..1e6).contains(&x.abs()) => {
            format!("{x:e}")
        }
        _ => v.to_string(),
    }
}

/// Width of the statistics panel's row labels.
pub(crate) const LABEL_W: usize = 11;

/// A row of the statistics panel: its label in a gray column, its value bold.
pub(crate) fn stat_row(scene: &Scene, label: &str, value: String) -> Line<'static> {
    Line::from(vec![
        ratatui::text::Span::styled(
            format!("{label:<LABEL_W$}"),
            paint(scene, Style::new().fg(Color::Gray)),
        ),
        ratatui::text::Span::styled(value, Style::new().add_modifier(Modifier::BOLD)),
    ])
}

/// A bordered panel titled ` title ` (shortened to fit the top border).
pub(crate) fn panel(scene: &Scene, area: Rect, title: &str) -> Block<'static> {
    let room = (area.width as usize).saturating_sub(4);
    Block::bordered().title(Line::styled(
        format!(" {} ", fit_end(title, room)),
        title_style(scene),
    ))
}

impl Widget for &Scene<'_> {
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
        if let Some(what) = self.ui.inspect
            && !self.ui.mode.is_popup()
        {
            inspector::render(self, what, area, buf);
        }
        match &self.ui.mode {
            Mode::Help { scroll, .. } => help::render(self, *scroll, area, buf),
            Mode::Picker { picker, .. } => picker::render(self, picker, area, buf),
            Mode::Verdict { .. } => verdict::render(self, area, buf),
            Mode::Palette { palette, back } => palette::render(self, palette, *back, area, buf),
            Mode::Landscape { .. } => landscape::render(self, area, buf),
            _ => {}
        }
    }
}

/// Draws `scene` (an `&App` is one) into a frame: what the event loop calls.
pub fn draw<'a>(scene: impl Into<Scene<'a>>, frame: &mut ratatui::Frame) {
    let scene = scene.into();
    frame.render_widget(&scene, frame.area());
    // The theme recolours the finished frame, so no view needs to know it; without colour
    // every frame is drawn as `mono`.
    match scene.ui.color {
        true => scene.ui.theme.apply(frame.buffer_mut()),
        false => super::theme::Theme::MONO.apply(frame.buffer_mut()),
    }
}

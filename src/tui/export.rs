//! Frames as text: the workbench drawn into a `TestBackend` buffer by the same render
//! function as the terminal, then printed plain (snapshots, `antlab render`) or with ANSI
//! colour (`antlab render --color`).

use super::app::App;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier};
use std::fmt::Write;

/// The frame the workbench shows at `width × height`.
pub fn render_buffer(app: &App, width: u16, height: u16) -> Buffer {
    let mut term = match Terminal::new(TestBackend::new(width, height)) {
        Ok(t) => t,
        Err(never) => match never {},
    };
    match term.draw(|f| super::view::draw(app, f)) {
        Ok(f) => f.buffer.clone(),
        Err(never) => match never {},
    }
}

/// What a printed frame's status line says: map, preset, seed, iterations.
pub fn summary(app: &App) -> String {
    let c = app.colony();
    format!(
        "{} · preset {} · seed {} · {} of {} iterations",
        app.map_name(),
        app.preset_label(),
        c.seed(),
        c.iterations_done(),
        c.iterations_total()
    )
}

/// The frame as `antlab render` prints it: no key hints (nobody can press them) and the
/// [`summary`] on the status line. The app is drawn so and then left as it was.
pub fn printed(app: &mut App, width: u16, height: u16) -> Buffer {
    let interactive = std::mem::replace(&mut app.ui.interactive, false);
    let text = summary(app);
    let message = std::mem::replace(
        &mut app.ui.message,
        super::ui::Message { text, error: false },
    );
    let buf = render_buffer(app, width, height);
    app.ui.interactive = interactive;
    app.ui.message = message;
    buf
}

/// One line per row, trailing spaces removed.
pub fn to_text(buf: &Buffer) -> String {
    let area = buf.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut line = String::new();
        for x in area.left()..area.right() {
            line.push_str(buf[(x, y)].symbol());
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}

/// Like [`to_text`] with SGR escapes wherever the style changes (and a reset per line).
pub fn to_ansi(buf: &Buffer) -> String {
    let area = buf.area;
    let mut out = String::new();
    for y in area.top()..area.bottom() {
        let mut last: Option<(Color, Color, Modifier)> = None;
        for x in area.left()..area.right() {
            let c = &buf[(x, y)];
            let style = (c.fg, c.bg, c.modifier);
            if last != Some(style) {
                out.push_str("\x1b[0");
                sgr_color(&mut out, c.fg, false);
                sgr_color(&mut out, c.bg, true);
                for (m, code) in [
                    (Modifier::BOLD, 1),
                    (Modifier::DIM, 2),
                    (Modifier::ITALIC, 3),
                    (Modifier::UNDERLINED, 4),
                    (Modifier::REVERSED, 7),
                ] {
                    if c.modifier.contains(m) {
                        let _ = write!(out, ";{code}");
                    }
                }
                out.push('m');
                last = Some(style);
            }
            out.push_str(c.symbol());
        }
        out.push_str("\x1b[0m\n");
    }
    out
}

fn sgr_color(out: &mut String, c: Color, bg: bool) {
    let base = if bg { 40 } else { 30 };
    let named = |i: u8| {
        if i < 8 {
            base + i as u16
        } else {
            base + 60 + (i - 8) as u16
        }
    };
    let _ = match c {
        Color::Reset => Ok(()),
        Color::Black => write!(out, ";{}", named(0)),
        Color::Red => write!(out, ";{}", named(1)),
        Color::Green => write!(out, ";{}", named(2)),
        Color::Yellow => write!(out, ";{}", named(3)),
        Color::Blue => write!(out, ";{}", named(4)),
        Color::Magenta => write!(out, ";{}", named(5)),
        Color::Cyan => write!(out, ";{}", named(6)),
        Color::Gray => write!(out, ";{}", named(7)),
        Color::DarkGray => write!(out, ";{}", named(8)),
        Color::LightRed => write!(out, ";{}", named(9)),
        Color::LightGreen => write!(out, ";{}", named(10)),
        Color::LightYellow => write!(out, ";{}", named(11)),
        Color::LightBlue => write!(out, ";{}", named(12)),
        Color::LightMagenta => write!(out, ";{}", named(13)),
        Color::LightCyan => write!(out, ";{}", named(14)),
        Color::White => write!(out, ";{}", named(15)),
        Color::Indexed(i) => write!(out, ";{};5;{i}", base + 8),
        Color::Rgb(r, g, b) => write!(out, ";{};2;{r};{g};{b}", base + 8),
    };
}

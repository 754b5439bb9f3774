//! Frames as text: the workbench drawn into a `TestBackend` buffer by the same render
//! function as the terminal, then printed plain (snapshots, `antlab render`, the export)
//! or with ANSI colour (`antlab render --color`); and what the export key's files are
//! called and said to be. Everything here draws a [`Scene`] (an `&App` is one).

use super::view::Scene;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier};
use std::fmt::Write;

/// The folder exports go to unless `--export-dir` says otherwise (beside the working
/// directory).
pub const EXPORT_DIR: &str = "antlab-export";

/// The frame the workbench shows at `width × height`.
pub fn render_buffer<'a>(scene: impl Into<Scene<'a>>, width: u16, height: u16) -> Buffer {
    let scene = scene.into();
    let mut term = match Terminal::new(TestBackend::new(width, height)) {
        Ok(t) => t,
        Err(never) => match never {},
    };
    match term.draw(|f| super::view::draw(&scene, f)) {
        Ok(f) => f.buffer.clone(),
        Err(never) => match never {},
    }
}

/// What a printed frame's status line says: map, preset, seed, iterations.
pub fn summary<'a>(scene: impl Into<Scene<'a>>) -> String {
    scene.into().summary()
}

/// The frame as `antlab render` prints it: no key hints (nobody can press them) and the
/// [`summary`] on the status line.
pub fn printed<'a>(scene: impl Into<Scene<'a>>, width: u16, height: u16) -> Buffer {
    render_buffer(scene.into().printed(), width, height)
}

/// `name` with everything but letters, digits, `.`, `_` and `-` made `-`, one at a time.
fn file_part(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '-'
            }
        })
        .collect();
    // One dash for a run of them (`paper20 (bundled)` is `paper20-bundled`): the parts
    // of a name are joined by `-`, so a double one would read as an empty part.
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if !(c == '-' && out.ends_with('-')) {
            out.push(c);
        }
    }
    let s = out.trim_matches('-').to_string();
    if s.is_empty() { "unnamed".into() } else { s }
}

/// A file's stem, else the name itself.
fn file_stem(name: &str, path: Option<&std::path::Path>) -> String {
    path.and_then(|p| p.file_stem())
        .map_or_else(|| name.to_string(), |s| s.to_string_lossy().into_owned())
}

/// `MAP-PRESET-seedN-kK`: what the exported files are called (before the extension).
pub fn stem(scene: &Scene) -> String {
    let map = file_stem(scene.map_name(), scene.workspace.path());
    let preset = file_stem(scene.preset_name(), scene.preset.path());
    let c = scene.colony();
    format!(
        "{}-{}-seed{}-k{}",
        file_part(&map),
        file_part(&preset),
        c.seed(),
        c.iterations_done()
    )
}

/// What the status line says of the files an export wrote (short enough for 80
/// columns): `exported x.{txt,svg,csv,json,log.ron} to dir/`; None when there were none.
pub fn exported(paths: &[std::path::PathBuf]) -> Option<String> {
    let first = paths.first()?;
    let dir = first.parent().unwrap_or(std::path::Path::new("."));
    let names: Vec<String> = paths
        .iter()
        .filter_map(|p| Some(p.file_name()?.to_string_lossy().into_owned()))
        .collect();
    // The stem the files share (as the export named them) and what follows it in each
    // name: `log.ron` for the log, not `ron`.
    let files = match super::effect::common_stem(names.iter().map(String::as_str)) {
        Some(at) => {
            let ends: Vec<&str> = names.iter().map(|n| &n[at + 1..]).collect();
            format!("{}.{{{}}}", &names[0][..at], ends.join(","))
        }
        None => names.join(", "),
    };
    Some(format!("exported {files} to {}", dir.join("").display()))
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

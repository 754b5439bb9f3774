//! Themes: what the sixteen named colours the views draw with look like on the user's
//! terminal. The views draw in the `dark` theme's colours (the terminal's own palette, made
//! for a dark background); a theme maps each of those names to what it shows instead on
//! the terminal's background, after the frame is drawn ([`Theme::apply`]), so the views
//! never need to know which theme is on. Cells with a background of their own (S, T, a
//! candidate, a highlighted row) carry their own contrast and keep it.
//!
//! Built in: `dark` (the palette as drawn), `light` (darker shades that stay legible on a
//! white background, the faint greys lighter rather than darker), and `mono` (no colour at
//! all: a coloured background becomes reverse video; glyphs carry every meaning).
//!
//! `theme.ron` in antlab's configuration folder (beside `keys.ron`) picks a base and
//! overrides named colours only:
//!
//! ```ron
//! (base: "light", colors: {"yellow": "#af5f00", "light_green": "22"})
//! ```
//!
//! A colour is one of the names, `reset` (the terminal's default), `#rrggbb`, or an index
//! of the 256-colour palette; a bad one is an error at its `file:line:col`.

use crate::fsio::{Input, SourceError};
use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The file in the configuration folder.
pub const FILE: &str = "theme.ron";
const THEME_FILE: Input = Input::new("a theme file", 64 * 1024);

/// The built-in themes, by name.
pub const BUILTIN: [&str; 3] = ["dark", "light", "mono"];

/// The colours a theme can override, by the names `theme.ron` uses.
pub const NAMES: [(&str, Color); 16] = [
    ("black", Color::Black),
    ("red", Color::Red),
    ("green", Color::Green),
    ("yellow", Color::Yellow),
    ("blue", Color::Blue),
    ("magenta", Color::Magenta),
    ("cyan", Color::Cyan),
    ("gray", Color::Gray),
    ("dark_gray", Color::DarkGray),
    ("light_red", Color::LightRed),
    ("light_green", Color::LightGreen),
    ("light_yellow", Color::LightYellow),
    ("light_blue", Color::LightBlue),
    ("light_magenta", Color::LightMagenta),
    ("light_cyan", Color::LightCyan),
    ("white", Color::White),
];

/// On a white background: xterm-256 shades dark enough to read (a contrast of 3:1 or
/// more), each of the same hue as the name, so a mark keeps its colour's meaning; the
/// greys keep their order, faint (dark_gray) the lighter one.
const LIGHT: [(Color, Color); 16] = [
    (Color::Black, Color::Black),
    (Color::Red, Color::Indexed(124)),
    (Color::Green, Color::Indexed(28)),
    (Color::Yellow, Color::Indexed(130)),
    (Color::Blue, Color::Indexed(19)),
    (Color::Magenta, Color::Indexed(90)),
    (Color::Cyan, Color::Indexed(30)),
    (Color::Gray, Color::Indexed(240)),
    (Color::DarkGray, Color::Indexed(245)),
    (Color::LightRed, Color::Indexed(160)),
    (Color::LightGreen, Color::Indexed(22)),
    (Color::LightYellow, Color::Indexed(136)),
    (Color::LightBlue, Color::Indexed(26)),
    (Color::LightMagenta, Color::Indexed(127)),
    (Color::LightCyan, Color::Indexed(24)),
    (Color::White, Color::Reset),
];

#[derive(Clone, Debug, PartialEq)]
pub struct Theme {
    /// The built-in it started from.
    pub name: &'static str,
    /// No colour: every colour is dropped and a coloured background becomes reverse video.
    mono: bool,
    /// What each named colour shows as on the terminal's background (absent: itself).
    colors: BTreeMap<&'static str, Color>,
}

impl Default for Theme {
    fn default() -> Theme {
        Theme::dark()
    }
}

impl Theme {
    /// No colour: what a frame is drawn as when colour is off.
    pub const MONO: Theme = Theme {
        name: "mono",
        mono: true,
        colors: BTreeMap::new(),
    };

    /// The palette as the views draw it.
    pub fn dark() -> Theme {
        Theme {
            name: "dark",
            mono: false,
            colors: BTreeMap::new(),
        }
    }

    /// A built-in theme by name.
    pub fn builtin(name: &str) -> Option<Theme> {
        let name = *BUILTIN.iter().find(|b| **b == name)?;
        let colors = match name {
            "light" => LIGHT
                .iter()
                .map(|(from, to)| (name_of(*from), *to))
                .collect(),
            _ => BTreeMap::new(),
        };
        Some(Theme {
            name,
            mono: name == "mono",
            colors,
        })
    }

    /// What the named colour `color` shows as (colours without a name are kept).
    pub fn color(&self, color: Color) -> Color {
        if self.mono {
            return Color::Reset;
        }
        NAMES
            .iter()
            .find(|(_, c)| *c == color)
            .and_then(|(n, _)| self.colors.get(n))
            .copied()
            .unwrap_or(color)
    }

    /// Recolours a drawn frame: each cell on the terminal's background gets the theme's
    /// foreground; in `mono`, every colour goes and a coloured background is reversed.
    pub fn apply(&self, buf: &mut Buffer) {
        if self.name == "dark" && self.colors.is_empty() {
            return;
        }
        for cell in buf.content.iter_mut() {
            if self.mono {
                if !matches!(cell.bg, Color::Reset) {
                    cell.modifier.insert(Modifier::REVERSED);
                }
                cell.fg = Color::Reset;
                cell.bg = Color::Reset;
            } else if matches!(cell.bg, Color::Reset) {
                cell.fg = self.color(cell.fg);
            }
        }
    }

    /// `text` (a `theme.ron` named `file`) over its base: `dark` unless it names one.
    pub fn parse(text: &str, file: &str) -> Result<Theme, SourceError> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct ThemeFile {
            #[serde(default = "dark")]
            base: String,
            #[serde(default)]
            colors: BTreeMap<String, String>,
        }
        let parsed: ThemeFile = ron::Options::default().from_str(text).map_err(|e| {
            SourceError::at(
                file,
                e.span.start.line.max(1),
                e.span.start.col.max(1),
                format!(
                    "{} (theme.ron is (base: \"light\", colors: {{\"yellow\": \"#af5f00\"}}))",
                    e.code
                ),
            )
        })?;
        let at = |needle: &str, message: String| {
            let (line, col) = crate::tui::keymap::config::find(text, needle).unwrap_or((1, 1));
            SourceError::at(file, line, col, message)
        };
        fn dark() -> String {
            "dark".to_string()
        }
        let base = &parsed.base;
        let mut theme = Theme::builtin(base).ok_or_else(|| {
            at(
                &format!("\"{base}\""),
                format!("unknown base theme \"{base}\": {}", BUILTIN.join(", ")),
            )
        })?;
        for (name, value) in &parsed.colors {
            let quoted = format!("\"{name}\"");
            let Some((key, _)) = NAMES.iter().find(|(n, _)| n == name) else {
                let names: Vec<&str> = NAMES.iter().map(|(n, _)| *n).collect();
                return Err(at(
                    &quoted,
                    format!("unknown colour name {quoted}: {}", names.join(", ")),
                ));
            };
            let color = parse_color(value).ok_or_else(|| {
                let (line, col) =
                    crate::tui::keymap::config::find_value(text, &quoted, &format!("\"{value}\""))
                        .unwrap_or((1, 1));
                SourceError::at(
                    file,
                    line,
                    col,
                    format!(
                        "{quoted}: \"{value}\" is not a colour (a colour name, reset, \
                         #rrggbb or 0-255)"
                    ),
                )
            })?;
            theme.colors.insert(key, color);
        }
        Ok(theme)
    }

    /// Reads `dir/theme.ron`; Ok(None) when there is no such file.
    pub fn load(dir: &Path) -> Result<Option<Theme>, SourceError> {
        let path = dir.join(FILE);
        let Some(text) = crate::fsio::read_text_if_exists(&path, THEME_FILE)? else {
            return Ok(None);
        };
        Theme::parse(&text, &path.display().to_string()).map(Some)
    }
}

fn name_of(color: Color) -> &'static str {
    NAMES
        .iter()
        .find(|(_, c)| *c == color)
        .map_or("reset", |(n, _)| n)
}

/// A colour as `theme.ron` writes it.
fn parse_color(text: &str) -> Option<Color> {
    if text == "reset" {
        return Some(Color::Reset);
    }
    if let Some((_, c)) = NAMES.iter().find(|(n, _)| *n == text) {
        return Some(*c);
    }
    if let Some(hex) = text.strip_prefix('#') {
        if hex.len() != 6 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
        return Some(Color::Rgb(byte(0)?, byte(2)?, byte(4)?));
    }
    text.parse::<u8>().ok().map(Color::Indexed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_overrides_only_the_colours_it_names() {
        let t = Theme::parse(
            "// mine\n(base: \"light\", colors: {\"yellow\": \"#af5f00\", \"red\": \"9\"})\n",
            "theme.ron",
        )
        .unwrap();
        assert_eq!(t.name, "light");
        assert_eq!(t.color(Color::Yellow), Color::Rgb(0xaf, 0x5f, 0));
        assert_eq!(t.color(Color::Red), Color::Indexed(9));
        assert_eq!(t.color(Color::Green), Color::Indexed(28), "light's own");
        assert_eq!(Theme::parse("()", "t").unwrap(), Theme::dark());
    }

    #[test]
    fn a_bad_file_names_the_line_and_column() {
        let err = |text: &str| Theme::parse(text, "theme.ron").unwrap_err().to_string();
        assert_eq!(
            err("(colors: {\n  \"yelow\": \"red\"})"),
            "theme.ron:2:3: unknown colour name \"yelow\": black, red, green, yellow, blue, \
             magenta, cyan, gray, dark_gray, light_red, light_green, light_yellow, light_blue, \
             light_magenta, light_cyan, white"
        );
        assert_eq!(
            err("(colors: {\"red\": \"#12345\"})"),
            "theme.ron:1:18: \"red\": \"#12345\" is not a colour (a colour name, reset, \
             #rrggbb or 0-255)"
        );
        assert!(
            err("(base: \"sepia\")").starts_with("theme.ron:1:8: unknown base theme \"sepia\""),
            "{}",
            err("(base: \"sepia\")")
        );
        assert!(
            err("(bsae: \"light\")").starts_with("theme.ron:1:2: "),
            "{}",
            err("(bsae: \"light\")")
        );
    }

    #[test]
    fn mono_drops_every_colour_and_reverses_coloured_backgrounds() {
        use ratatui::layout::Rect;
        use ratatui::style::Style;
        let mut buf = Buffer::empty(Rect::new(0, 0, 2, 1));
        buf[(0, 0)].set_style(Style::new().fg(Color::Yellow));
        buf[(1, 0)].set_style(Style::new().fg(Color::Black).bg(Color::Green));
        let mut light = buf.clone();
        Theme::builtin("mono").unwrap().apply(&mut buf);
        assert_eq!(
            (buf[(0, 0)].fg, buf[(0, 0)].bg),
            (Color::Reset, Color::Reset)
        );
        assert!(!buf[(0, 0)].modifier.contains(Modifier::REVERSED));
        assert_eq!(
            (buf[(1, 0)].fg, buf[(1, 0)].bg),
            (Color::Reset, Color::Reset)
        );
        assert!(buf[(1, 0)].modifier.contains(Modifier::REVERSED));
        Theme::builtin("light").unwrap().apply(&mut light);
        assert_eq!(light[(0, 0)].fg, Color::Indexed(130));
        assert_eq!(
            (light[(1, 0)].fg, light[(1, 0)].bg),
            (Color::Black, Color::Green),
            "a cell with its own background keeps its contrast"
        );
    }
}

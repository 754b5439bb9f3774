//! Colour and themes: the `light` and `mono` frames (snapshots with every cell's colour),
//! the marks legible on a white background, no two marks told apart only by red against
//! green, `--color` on every command, and `theme.ron` errors at their place.

use crate::common::cli::{antlab_with, stderr, stdout};
use crate::common::tui::sized;
use antlab::colony::Grain;
use antlab::tui::action::{AtOnce, Setting};
use antlab::tui::theme::{BUILTIN, Theme};
use antlab::tui::ui::Overlays;
use antlab::tui::{Action, App, Overlay, export};
use ratatui::buffer::Buffer;
use ratatui::style::Color;
use std::collections::BTreeMap;

/// The bundled workbench at 80×24 in `theme`, after `iterations` and `moves`, with the
/// overlays `on` and the A* path.
fn frame(theme: &str, on: &[Overlay], iterations: usize, moves: usize) -> Buffer {
    frame_at(theme, on, iterations, moves, (80, 24))
}

/// [`frame`] at `size`.
fn frame_at(
    theme: &str,
    on: &[Overlay],
    iterations: usize,
    moves: usize,
    (w, h): (u16, u16),
) -> Buffer {
    let mut app = sized(App::bundled(), w, h);
    app.ui.theme = Theme::builtin(theme).expect("a built-in theme");
    let mut overlays = Overlays::none();
    for ov in on {
        overlays.toggle(*ov);
    }
    overlays.baseline = Some(antlab::search::Algo::AStar);
    app.dispatch(Action::Set(Setting::Overlays(overlays)));
    app.dispatch(Action::AtOnce(AtOnce::Steps(Grain::Iteration, iterations)));
    app.dispatch(Action::AtOnce(AtOnce::Steps(Grain::Move, moves)));
    export::render_buffer(&app, w, h)
}

/// The frame as text, then one letter per cell naming its style (`.` the terminal's own
/// colours), then what each letter is: a snapshot a reader can check colour by colour.
fn styled(buf: &Buffer) -> String {
    const LETTERS: &str = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    let mut styles: BTreeMap<String, char> = BTreeMap::new();
    let mut grid = String::new();
    for y in 0..buf.area.height {
        for x in 0..buf.area.width {
            let c = &buf[(x, y)];
            let plain = c.fg == Color::Reset && c.bg == Color::Reset && c.modifier.is_empty();
            if plain {
                grid.push('.');
                continue;
            }
            let name = format!("fg {:?} bg {:?} {:?}", c.fg, c.bg, c.modifier);
            let next = styles.len();
            let letter = *styles.entry(name).or_insert_with(|| {
                LETTERS
                    .chars()
                    .nth(next)
                    .expect("at most 62 styles in a frame")
            });
            grid.push(letter);
        }
        grid.push('\n');
    }
    let mut key: Vec<(char, String)> = styles.into_iter().map(|(s, l)| (l, s)).collect();
    key.sort();
    let key: Vec<String> = key.iter().map(|(l, s)| format!("{l}: {s}")).collect();
    format!("{}\n{grid}\n{}\n", export::to_text(buf), key.join("\n"))
}

#[test]
fn light_theme_at_80x24() {
    let buf = frame("light", &[Overlay::Heat, Overlay::Best], 10, 0);
    insta::assert_snapshot!(styled(&buf));
}

#[test]
fn mono_theme_at_80x24() {
    let buf = frame("mono", &[Overlay::Heat, Overlay::Best], 10, 0);
    let text = styled(&buf);
    for y in 0..24 {
        for x in 0..80 {
            let c = &buf[(x, y)];
            assert_eq!(
                (c.fg, c.bg),
                (Color::Reset, Color::Reset),
                "colour at {x},{y}"
            );
        }
    }
    insta::assert_snapshot!(text);
}

/// The colour as red, green and blue (xterm's values for the sixteen names and the
/// 256-colour palette); None for the terminal's default.
fn rgb(c: Color) -> Option<(f64, f64, f64)> {
    const NAMED: [(u8, u8, u8); 16] = [
        (0, 0, 0),
        (205, 0, 0),
        (0, 205, 0),
        (205, 205, 0),
        (0, 0, 238),
        (205, 0, 205),
        (0, 205, 205),
        (229, 229, 229),
        (127, 127, 127),
        (255, 0, 0),
        (0, 255, 0),
        (255, 255, 0),
        (92, 92, 255),
        (255, 0, 255),
        (0, 255, 255),
        (255, 255, 255),
    ];
    let index = match c {
        Color::Reset => return None,
        Color::Rgb(r, g, b) => return Some((r as f64, g as f64, b as f64)),
        Color::Indexed(i) => i,
        named => antlab::tui::theme::NAMES
            .iter()
            .position(|(_, n)| *n == named)
            .expect("a named colour") as u8,
    };
    let (r, g, b) = match index {
        0..=15 => NAMED[index as usize],
        16..=231 => {
            let level = |v: u8| if v == 0 { 0 } else { 55 + 40 * v };
            let i = index - 16;
            (level(i / 36), level(i / 6 % 6), level(i % 6))
        }
        _ => {
            let v = 8 + 10 * (index - 232);
            (v, v, v)
        }
    };
    Some((r as f64, g as f64, b as f64))
}

/// WCAG's contrast ratio of two colours, 1 (none) to 21.
fn contrast(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    let lum = |(r, g, b): (f64, f64, f64)| {
        let ch = |v: f64| {
            let v = v / 255.0;
            if v <= 0.03928 {
                v / 12.92
            } else {
                ((v + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * ch(r) + 0.7152 * ch(g) + 0.0722 * ch(b)
    };
    let (hi, lo) = (lum(a).max(lum(b)), lum(a).min(lum(b)));
    (hi + 0.05) / (lo + 0.05)
}

/// Red or green by hue (saturated colours only): the pair a red-green colour-blind reader
/// cannot tell apart.
fn red_or_green(c: Color) -> Option<&'static str> {
    let (r, g, b) = rgb(c)?;
    let (max, min) = (r.max(g).max(b), r.min(g).min(b));
    if max == 0.0 || (max - min) / max < 0.3 {
        return None;
    }
    let d = max - min;
    let hue = if max == r {
        60.0 * ((g - b) / d).rem_euclid(6.0)
    } else if max == g {
        60.0 * ((b - r) / d + 2.0)
    } else {
        60.0 * ((r - g) / d + 4.0)
    };
    match hue {
        h if !(20.0..345.0).contains(&h) => Some("red"),
        h if (75.0..165.0).contains(&h) => Some("green"),
        _ => None,
    }
}

/// Every look a map cell has in `buf`: its two characters, and the colour a reader sees
/// (the background when it has one, else the foreground).
fn map_looks(buf: &Buffer, looks: &mut Vec<(String, Color)>) {
    let right = (1..buf.area.width)
        .find(|&x| buf[(x, 0)].symbol() == "┐")
        .expect("the map panel's corner");
    let bottom = (1..buf.area.height)
        .find(|&y| buf[(0, y)].symbol() == "└")
        .expect("the map panel's bottom");
    for y in 1..bottom {
        for x in (1..right - 1).step_by(2) {
            let (a, b) = (&buf[(x, y)], &buf[(x + 1, y)]);
            let seen = if a.bg != Color::Reset { a.bg } else { a.fg };
            let look = (format!("{}{}", a.symbol(), b.symbol()), seen);
            if !looks.contains(&look) {
                looks.push(look);
            }
        }
    }
}

/// The map's looks in `theme` over frames that show every overlay on the whole map
/// (160×50): heat, both best paths and A*; ants, the moving one and its candidates
/// mid-iteration; dead ants.
fn all_marks(theme: &str) -> Vec<(String, Color)> {
    let mut looks = Vec::new();
    let whole = (160, 50);
    let best = [Overlay::Heat, Overlay::Best, Overlay::IterationBest];
    for buf in [
        frame_at(theme, &best, 10, 0, whole),
        frame_at(theme, &[Overlay::Ants, Overlay::Candidates], 3, 25, whole),
        frame_at(theme, &[Overlay::Ants, Overlay::Heat], 1, 0, whole),
    ] {
        map_looks(&buf, &mut looks);
    }
    looks
}

#[test]
fn no_two_marks_differ_only_by_red_against_green() {
    for theme in BUILTIN {
        let marks = all_marks(theme);
        assert!(
            marks.iter().any(|(g, _)| g.starts_with('@')),
            "{theme}: the frames show no moving ant: {marks:?}"
        );
        for (i, (glyphs, a)) in marks.iter().enumerate() {
            for (other, b) in &marks[i + 1..] {
                if glyphs != other || a == b {
                    continue;
                }
                let (ra, rb) = (red_or_green(*a), red_or_green(*b));
                assert!(
                    !(ra.is_some() && rb.is_some() && ra != rb),
                    "{theme}: {glyphs:?} is drawn in {a:?} and in {b:?}, red against green"
                );
            }
        }
    }
}

#[test]
fn the_red_green_check_sees_red_and_green() {
    assert_eq!(red_or_green(Color::Red), Some("red"));
    assert_eq!(red_or_green(Color::Indexed(28)), Some("green"));
    assert_eq!(red_or_green(Color::LightGreen), Some("green"));
    assert_eq!(red_or_green(Color::Yellow), None);
    assert_eq!(red_or_green(Color::Gray), None);
}

/// On a white background everything drawn on the terminal's background (every mark, heat
/// level, line and word) reads at a contrast of at least 3:1, WCAG's floor for large text
/// and graphics; and the marks keep that in the colours they are drawn in anywhere.
#[test]
fn the_light_theme_is_legible_on_white() {
    let white = (255.0, 255.0, 255.0);
    let theme = Theme::builtin("light").unwrap();
    let mut faint = Vec::new();
    for buf in [
        frame(
            "light",
            &[Overlay::Heat, Overlay::Best, Overlay::IterationBest],
            10,
            0,
        ),
        frame("light", &[Overlay::Ants, Overlay::Candidates], 3, 25),
    ] {
        for c in buf.content.iter().filter(|c| c.bg == Color::Reset) {
            if let Some(fg) = rgb(c.fg)
                && contrast(fg, white) < 3.0
            {
                faint.push(format!("{:?} in {:?}", c.symbol(), c.fg));
            }
        }
    }
    faint.dedup();
    assert!(faint.is_empty(), "too faint on white: {faint:?}");
    // Every named colour, so also the heat palette's, whether or not these frames show it.
    assert!(
        antlab::tui::view::map::HEAT_COLORS
            .iter()
            .all(|c| antlab::tui::theme::NAMES.iter().any(|(_, n)| n == c))
    );
    for (_, drawn) in antlab::tui::theme::NAMES {
        let shown = theme.color(drawn);
        let Some(shown_rgb) = rgb(shown) else {
            continue;
        };
        let ratio = contrast(shown_rgb, white);
        assert!(
            ratio >= 3.0,
            "{drawn:?}, shown as {shown:?}, has a contrast of {ratio:.2} on white"
        );
    }
}

#[test]
fn color_is_a_flag_of_every_command() {
    let never = antlab_with(&["render", "--size", "80x24", "--color", "never"], &[]);
    assert!(never.status.success(), "{}", stderr(&never));
    assert!(!stdout(&never).contains('\x1b'));
    let piped = antlab_with(&["render", "--size", "80x24"], &[]);
    assert!(
        !stdout(&piped).contains('\x1b'),
        "auto into a pipe is plain"
    );
    let always = antlab_with(
        &[
            "render", "--size", "80x24", "--color", "always", "--theme", "light",
        ],
        &[("NO_COLOR", "1")],
    );
    assert!(always.status.success(), "{}", stderr(&always));
    assert!(
        stdout(&always).contains("\x1b[0;38;5;130"),
        "always wins over NO_COLOR, in the light theme's shades"
    );
    for args in [
        &["path", "--color", "never"][..],
        &["path", "--color=never"],
        &["trials", "--runs", "2", "--color", "always"],
        &["run", "--color=always", "--help"],
    ] {
        let out = antlab_with(args, &[]);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
    let help = |when: &str| stdout(&antlab_with(&["run", "--color", when, "--help"], &[]));
    assert!(
        help("always").contains('\x1b'),
        "clap's help follows --color"
    );
    assert!(!help("never").contains('\x1b'));
    let bad = antlab_with(&["path", "--color", "sometimes"], &[]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn a_bad_theme_file_stops_the_workbench_at_its_line_and_column() {
    let dir = crate::common::empty_scratch("themes-bad-file");
    std::fs::write(
        dir.join("theme.ron"),
        "(base: \"light\",\n colors: {\"yelow\": \"red\"})\n",
    )
    .unwrap();
    let out = antlab_with(
        &["tui"],
        &[("ANTLAB_CONFIG_DIR", dir.to_str().expect("a UTF-8 path"))],
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let want = format!(
        "{}:2:11: unknown colour name \"yelow\"",
        dir.join("theme.ron").display()
    );
    assert!(stderr(&out).contains(&want), "{}", stderr(&out));
}

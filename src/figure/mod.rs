//! Figures fit for a paper, as SVG text: line charts with error bars or bands (the sweeps of
//! Figs. 7–11, convergence curves like Figs. 15 and 18) and maps with paths drawn on them
//! (Figs. 14, 16, 17). Every figure has a title, labelled axes with units, readable ticks
//! and a legend; series differ by dash pattern and marker as well as by colour, so they
//! stay apart in greyscale print.
//!
//! Written by hand rather than through a plotting crate: a figure is a few lines, polygons
//! and rectangles, writing them directly keeps the output byte-stable (snapshot tests, and
//! reports that must be byte-identical run to run) and the dependency tree small. Uses only
//! `grid`.

pub mod bars;
pub mod boxplot;
pub mod chart;
pub mod heatmap;
pub mod map;
pub mod parallel;
pub mod scatter;

use std::fmt::Write;

/// A series' marker, drawn at its points (and in the legend).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
    TriangleDown,
    Plus,
    Star,
}

/// How one series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Style {
    pub color: &'static str,
    /// SVG `stroke-dasharray`, empty for a solid line.
    pub dash: &'static str,
    pub marker: Marker,
}

/// The series styles in order: Okabe–Ito colours (safe for colour-blind readers), each with
/// its own dash pattern and marker so that greyscale keeps them apart.
pub const STYLES: [Style; 8] = [
    Style {
        color: "#000000",
        dash: "",
        marker: Marker::Circle,
    },
    Style {
        color: "#0072b2",
        dash: "7 3",
        marker: Marker::Square,
    },
    Style {
        color: "#d55e00",
        dash: "2 2",
        marker: Marker::Triangle,
    },
    Style {
        color: "#009e73",
        dash: "9 3 2 3",
        marker: Marker::Diamond,
    },
    Style {
        color: "#cc79a7",
        dash: "4 4",
        marker: Marker::Cross,
    },
    Style {
        color: "#e69f00",
        dash: "12 3",
        marker: Marker::TriangleDown,
    },
    Style {
        color: "#56b4e9",
        dash: "1 3",
        marker: Marker::Plus,
    },
    Style {
        color: "#666666",
        dash: "6 2 1 2 1 2",
        marker: Marker::Star,
    },
];

/// The style of series number `i` (cycling after eight).
pub fn style(i: usize) -> Style {
    STYLES[i % STYLES.len()]
}

/// Escapes text for SVG content and attributes.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A coordinate with at most two decimals and no trailing zeros (stable, compact).
pub fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// `stroke-dasharray` attribute text, or nothing for a solid line.
fn dash_attr(dash: &str) -> String {
    if dash.is_empty() {
        String::new()
    } else {
        format!(r#" stroke-dasharray="{dash}""#)
    }
}

/// A marker of `style` centred at (x, y) with radius `r`.
pub fn marker(out: &mut String, style: Style, x: f64, y: f64, r: f64) {
    let c = style.color;
    let p = |pts: &[(f64, f64)]| {
        pts.iter()
            .map(|(dx, dy)| format!("{},{}", num(x + dx * r), num(y + dy * r)))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let _ = match style.marker {
        Marker::Circle => writeln!(
            out,
            r#"<circle cx="{}" cy="{}" r="{}" fill="{c}"/>"#,
            num(x),
            num(y),
            num(r * 0.9)
        ),
        Marker::Square => writeln!(
            out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{c}"/>"#,
            num(x - r * 0.8),
            num(y - r * 0.8),
            num(r * 1.6),
            num(r * 1.6)
        ),
        Marker::Triangle => writeln!(
            out,
            r#"<polygon points="{}" fill="{c}"/>"#,
            p(&[(0.0, -1.1), (1.0, 0.8), (-1.0, 0.8)])
        ),
        Marker::TriangleDown => writeln!(
            out,
            r#"<polygon points="{}" fill="{c}"/>"#,
            p(&[(0.0, 1.1), (1.0, -0.8), (-1.0, -0.8)])
        ),
        Marker::Diamond => writeln!(
            out,
            r#"<polygon points="{}" fill="{c}"/>"#,
            p(&[(0.0, -1.2), (1.0, 0.0), (0.0, 1.2), (-1.0, 0.0)])
        ),
        Marker::Cross => writeln!(
            out,
            r#"<path d="M{} {}L{} {}M{} {}L{} {}" stroke="{c}" stroke-width="1.8"/>"#,
            num(x - r),
            num(y - r),
            num(x + r),
            num(y + r),
            num(x - r),
            num(y + r),
            num(x + r),
            num(y - r)
        ),
        Marker::Plus => writeln!(
            out,
            r#"<path d="M{} {}L{} {}M{} {}L{} {}" stroke="{c}" stroke-width="1.8"/>"#,
            num(x - r * 1.2),
            num(y),
            num(x + r * 1.2),
            num(y),
            num(x),
            num(y - r * 1.2),
            num(x),
            num(y + r * 1.2)
        ),
        Marker::Star => writeln!(
            out,
            r#"<polygon points="{}" fill="{c}"/>"#,
            p(&[
                (0.0, -1.2),
                (0.3, -0.35),
                (1.15, -0.35),
                (0.45, 0.15),
                (0.7, 1.0),
                (0.0, 0.5),
                (-0.7, 1.0),
                (-0.45, 0.15),
                (-1.15, -0.35),
                (-0.3, -0.35),
            ])
        ),
    };
}

/// A legend laid out in rows from (x, y): a line sample in each style (with its marker when
/// `markers`) and the label; `width` is the room available. Returns the height used.
pub fn legend(
    out: &mut String,
    entries: &[(String, Style, f64)],
    (x, y): (f64, f64),
    width: f64,
    markers: bool,
) -> f64 {
    const ROW: f64 = 18.0;
    const SAMPLE: f64 = 30.0;
    let widest = entries
        .iter()
        .map(|(l, _, _)| l.chars().count())
        .max()
        .unwrap_or(0) as f64;
    let cell = SAMPLE + 24.0 + widest * 6.8;
    let per_row = ((width / cell).floor() as usize).max(1);
    out.push_str("<g id=\"legend\" font-size=\"11\">\n");
    for (i, (label, s, stroke)) in entries.iter().enumerate() {
        let (cx, cy) = (
            x + (i % per_row) as f64 * cell,
            y + (i / per_row) as f64 * ROW + ROW / 2.0,
        );
        let _ = writeln!(
            out,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{}" stroke-width="{}"{}/>"#,
            num(cx),
            num(cy),
            num(cx + SAMPLE),
            num(cy),
            s.color,
            num(*stroke),
            dash_attr(s.dash)
        );
        if markers {
            marker(out, *s, cx + SAMPLE / 2.0, cy, 3.5);
        }
        let _ = writeln!(
            out,
            r#"<text x="{}" y="{}">{}</text>"#,
            num(cx + SAMPLE + 6.0),
            num(cy + 4.0),
            esc(label)
        );
    }
    out.push_str("</g>\n");
    entries.len().div_ceil(per_row) as f64 * ROW
}

/// `text` in lines of at most `width` characters, broken at spaces.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split(' ') {
        let last = lines.last_mut().expect("never empty");
        if !last.is_empty() && last.chars().count() + 1 + word.chars().count() > width {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    lines
}

/// Tick values for the range [lo, hi]: about `target` steps of 1, 2 or 5 × 10ᵏ, covering
/// the range (the first at or below `lo`, the last at or above `hi`).
pub fn ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    let (lo, hi) = if hi - lo < 1e-12 {
        (lo - 1.0, hi + 1.0)
    } else {
        (lo, hi)
    };
    let raw = (hi - lo) / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step + 1e-9).floor() as i64;
    let last = (hi / step - 1e-9).ceil() as i64;
    (first..=last)
        .map(|i| {
            let v = i as f64 * step;
            // 0.30000000000000004 → 0.3
            format!("{v:.10}").parse().unwrap_or(v)
        })
        .collect()
}

/// A tick label: as few decimals as the step needs (0.25 → two, 0.2 → one, 20 → none).
pub fn tick_label(v: f64, step: f64) -> String {
    let decimals = (0..6)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.abs().max(1.0)
        })
        .unwrap_or(6);
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// The ticks and tick labels of both axes of the plot area `(ox, oy, pw, ph)` at the values
/// `xt` and `yt` (as [`ticks`] gives them), placed by `x_of` and `y_of`, in one group.
pub fn axis_ticks(
    out: &mut String,
    (ox, oy, _pw, ph): (f64, f64, f64, f64),
    (xt, yt): (&[f64], &[f64]),
    x_of: &dyn Fn(f64) -> f64,
    y_of: &dyn Fn(f64) -> f64,
) {
    out.push_str("<g font-size=\"11\">\n");
    let step = |t: &[f64]| t.get(1).map_or(1.0, |b| b - t[0]);
    let (x_step, y_step) = (step(xt), step(yt));
    for &x in xt {
        let _ = writeln!(
            out,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#000000"/><text x="{0}" y="{3}" text-anchor="middle">{4}</text>"##,
            num(x_of(x)),
            num(oy + ph),
            num(oy + ph + 5.0),
            num(oy + ph + 18.0),
            tick_label(x, x_step)
        );
    }
    for &y in yt {
        let _ = writeln!(
            out,
            r##"<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#000000"/><text x="{3}" y="{4}" text-anchor="end">{5}</text>"##,
            num(ox - 5.0),
            num(y_of(y)),
            num(ox),
            num(ox - 8.0),
            num(y_of(y) + 4.0),
            tick_label(y, y_step)
        );
    }
    out.push_str("</g>\n");
}

/// The document around `body` (a figure `width` wide): the legend of `entries` at
/// `legend_y`, the caption wrapped below it, the bold title on top.
pub fn finish(
    mut body: String,
    entries: &[(String, Style, f64)],
    legend_y: f64,
    width: f64,
    title: &str,
    caption: Option<&str>,
) -> String {
    let legend_h = legend(&mut body, entries, (20.0, legend_y), width - 40.0, true);
    let height = caption_lines(&mut body, caption, width, legend_y + legend_h + 8.0);
    document(width, height + 5.0, title, 24.0, &body)
}

/// Writes `caption` wrapped to `width` pixels as grey lines from `y` on; returns the `y`
/// after them.
pub fn caption_lines(out: &mut String, caption: Option<&str>, width: f64, y: f64) -> f64 {
    let mut y = y;
    for line in caption
        .iter()
        .flat_map(|c| wrap(c, ((width - 40.0) / 6.2).max(20.0) as usize))
    {
        let _ = writeln!(
            out,
            r##"<text x="20" y="{}" font-size="11" fill="#333333">{}</text>"##,
            num(y + 6.0),
            esc(&line)
        );
        y += 15.0;
    }
    y
}

/// A whole SVG document: `body` under a bold centred `title` at `title_y`.
pub fn document(width: f64, height: f64, title: &str, title_y: f64, body: &str) -> String {
    let mut out = header(width.ceil(), height.ceil(), title);
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="15" font-weight="bold">{}</text>"#,
        num(width / 2.0),
        num(title_y),
        esc(title)
    );
    out + body + "</svg>\n"
}

/// The opening of an SVG document of `w × h` pixels with a white background.
pub fn header(w: f64, h: f64, title: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n<title>{}</title>\n\
<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        esc(title)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        assert_eq!(ticks(0.1, 0.9, 5), vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]);
        assert_eq!(ticks(1.0, 9.0, 5), vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        assert_eq!(ticks(28.6, 29.9, 4), vec![28.5, 29.0, 29.5, 30.0]);
        assert_eq!(ticks(28.6, 29.1, 4), vec![28.6, 28.8, 29.0, 29.2]);
        assert_eq!(ticks(10.0, 11.0, 4), vec![10.0, 10.25, 10.5, 10.75, 11.0]);
        assert_eq!(
            ticks(0.0, 100.0, 5),
            vec![0.0, 20.0, 40.0, 60.0, 80.0, 100.0]
        );
        let flat = ticks(5.0, 5.0, 4);
        assert!(flat.first() < Some(&5.0) && flat.last() > Some(&5.0));
    }

    #[test]
    fn tick_labels_use_the_decimals_the_step_needs() {
        assert_eq!(tick_label(0.2, 0.2), "0.2");
        assert_eq!(tick_label(28.75, 0.25), "28.75");
        assert_eq!(tick_label(40.0, 20.0), "40");
        assert_eq!(tick_label(-0.0, 0.5), "0.0");
    }

    #[test]
    fn captions_wrap_at_spaces() {
        assert_eq!(wrap("aa bb cc dd", 5), ["aa bb", "cc dd"]);
        assert_eq!(wrap("long-word x", 4), ["long-word", "x"]);
    }

    #[test]
    fn styles_differ_in_dash_and_marker_not_only_colour() {
        for (i, a) in STYLES.iter().enumerate() {
            for b in &STYLES[i + 1..] {
                assert_ne!(a.dash, b.dash);
                assert_ne!(a.marker, b.marker);
                assert_ne!(a.color, b.color);
            }
        }
    }
}

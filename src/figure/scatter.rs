//! A scatter of labelled points (a tune's Pareto front: gap against cost): each point in
//! its own [`Style`](super::Style) marker with its label beside it, on axes with ticks and
//! labels, under a title, with a legend and a caption.

use super::{esc, marker, num, style, ticks};
use std::fmt::Write;

/// One point: where, its label next to it, and its legend entry.
#[derive(Clone, Debug, PartialEq)]
pub struct Dot {
    pub x: f64,
    pub y: f64,
    /// Drawn beside the marker ("8 turns").
    pub label: String,
    /// In the legend ("tuned-1.ron").
    pub name: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scatter {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub dots: Vec<Dot>,
    pub caption: Option<String>,
}

const W: f64 = 640.0;
const H: f64 = 360.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 90.0;
const TOP: f64 = 44.0;
const BOTTOM: f64 = 48.0;

/// The scatter as SVG text.
pub fn svg(s: &Scatter) -> String {
    let (ox, oy) = (LEFT, TOP);
    let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
    let mut body = String::new();
    let _ = writeln!(
        body,
        r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000"/>"##,
        num(ox),
        num(oy),
        num(pw),
        num(ph)
    );
    let _ = writeln!(
        body,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        num(ox + pw / 2.0),
        num(oy + ph + 38.0),
        esc(&s.x_label)
    );
    let (lx, ly) = (18.0, oy + ph / 2.0);
    let _ = writeln!(
        body,
        r#"<text x="{lx}" y="{}" text-anchor="middle" transform="rotate(-90 {lx} {})">{}</text>"#,
        num(ly),
        num(ly),
        esc(&s.y_label)
    );
    if !s.dots.is_empty() {
        let xs: Vec<f64> = s.dots.iter().map(|d| d.x).collect();
        let ys: Vec<f64> = s.dots.iter().map(|d| d.y).collect();
        let lo = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        // Costs and gaps are never negative: the axes stay at 0 or above.
        let xt = ticks((lo(&xs) * 0.95).max(0.0), hi(&xs) * 1.05, 5);
        let yt = ticks(
            (lo(&ys) - 0.05 * (hi(&ys) - lo(&ys)).max(0.1)).max(0.0),
            hi(&ys),
            5,
        );
        let (x0, x1) = (xt[0], xt[xt.len() - 1]);
        let (y0, y1) = (yt[0], yt[yt.len() - 1]);
        let x_of = |x: f64| ox + (x - x0) / (x1 - x0) * pw;
        let y_of = |y: f64| oy + (y1 - y) / (y1 - y0) * ph;
        super::axis_ticks(&mut body, (ox, oy, pw, ph), (&xt, &yt), &x_of, &y_of);
        for (i, d) in s.dots.iter().enumerate() {
            let (x, y) = (x_of(d.x), y_of(d.y));
            let _ = writeln!(body, r#"<g class="dot" id="dot-{}">"#, i + 1);
            marker(&mut body, style(i), x, y, 5.0);
            let _ = writeln!(
                body,
                r#"<text x="{}" y="{}" font-size="11">{}</text>"#,
                num(x + 8.0),
                num(y - 6.0),
                esc(&d.label)
            );
            body.push_str("</g>\n");
        }
    } else {
        let _ = writeln!(
            body,
            r#"<text x="{}" y="{}" text-anchor="middle">no point to show</text>"#,
            num(ox + pw / 2.0),
            num(oy + ph / 2.0)
        );
    }
    let entries: Vec<(String, super::Style, f64)> = s
        .dots
        .iter()
        .enumerate()
        .map(|(i, d)| (d.name.clone(), style(i), 1.8))
        .collect();
    let legend_y = H + 4.0;
    super::finish(body, &entries, legend_y, W, &s.title, s.caption.as_deref())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_dot_is_drawn_with_its_label_inside_the_frame() {
        let s = Scatter {
            title: "front".into(),
            x_label: "moves per run".into(),
            y_label: "mean gap above A* (%)".into(),
            dots: vec![
                Dot {
                    x: 1000.0,
                    y: 5.0,
                    label: "9 turns".into(),
                    name: "a.ron".into(),
                },
                Dot {
                    x: 4000.0,
                    y: 1.0,
                    label: "7 turns".into(),
                    name: "b.ron".into(),
                },
            ],
            caption: Some("a caption".into()),
        };
        let text = svg(&s);
        assert_eq!(text.matches("class=\"dot\"").count(), 2);
        for want in [
            "9 turns",
            "7 turns",
            "a.ron",
            "b.ron",
            "moves per run",
            "a caption",
        ] {
            assert!(text.contains(want), "{want}");
        }
        assert!(text.ends_with("</svg>\n"));
        roxmltree::Document::parse(&text).expect("well-formed SVG");
    }
}

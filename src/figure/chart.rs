//! Line charts: panels side by side (Figs. 7–11's (a) (b) (c)) under one title, sharing a
//! legend; each series a line in its own [`Style`](super::Style), with ± spread drawn as
//! error bars (a few x values: sweeps) or as a shaded band (many: convergence curves).

use super::{esc, marker, num, style, ticks};
use std::fmt::Write;

/// One point of a series: its mean and the ± spread around it (a standard deviation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub x: f64,
    pub y: f64,
    pub spread: Option<f64>,
}

/// A named series; `None` leaves a gap in the line (nothing measured there).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<Option<Point>>,
}

/// How a series' spread is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spread {
    /// A vertical bar with caps at every point.
    Bars,
    /// A translucent band between y − spread and y + spread.
    Band,
}

/// One panel: axes with labels (units in the label text), its series.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub spread: Spread,
}

/// A figure of panels side by side; the legend lists the first panel's series (the same
/// names in every panel take the same style); `caption` is a line under the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    pub title: String,
    pub panels: Vec<Panel>,
    pub caption: Option<String>,
}

const PANEL_W: f64 = 330.0;
const PANEL_H: f64 = 270.0;
const TOP: f64 = 40.0;
const LEFT: f64 = 64.0;
const RIGHT: f64 = 16.0;
const PANEL_TITLE: f64 = 26.0;
const BOTTOM: f64 = 50.0;
/// Above this many points, markers go on every few points only.
const DENSE: usize = 25;

/// The chart as SVG text.
pub fn svg(chart: &Chart) -> String {
    // One panel alone gets the width of two: a convergence plot needs room along x.
    let panel_w = if chart.panels.len() == 1 {
        2.0 * PANEL_W
    } else {
        PANEL_W
    };
    let width = chart.panels.len().max(1) as f64 * panel_w;
    let names: Vec<String> = chart
        .panels
        .first()
        .map(|p| p.series.iter().map(|s| s.name.clone()).collect())
        .unwrap_or_default();
    let entries: Vec<(String, super::Style, f64)> = names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.clone(), style(i), 1.8))
        .collect();
    let mut body = String::new();
    for (p, panel) in chart.panels.iter().enumerate() {
        draw_panel(&mut body, panel, (p as f64 * panel_w, panel_w), &names);
    }
    let legend_y = TOP + PANEL_H + 6.0;
    super::finish(
        body,
        &entries,
        legend_y,
        width,
        &chart.title,
        chart.caption.as_deref(),
    )
}

fn draw_panel(out: &mut String, panel: &Panel, (left, w): (f64, f64), names: &[String]) {
    let ox = left + LEFT;
    let oy = TOP + PANEL_TITLE;
    let pw = w - LEFT - RIGHT;
    let ph = PANEL_H - PANEL_TITLE - BOTTOM;
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="13">{}</text>"#,
        num(ox + pw / 2.0),
        num(TOP + 16.0),
        esc(&panel.title)
    );
    let frame = |out: &mut String| {
        let _ = writeln!(
            out,
            r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000"/>"##,
            num(ox),
            num(oy),
            num(pw),
            num(ph)
        );
    };
    let points = || panel.series.iter().flat_map(|s| s.points.iter().flatten());
    let xs: Vec<f64> = points().map(|p| p.x).collect();
    let lows: Vec<f64> = points().map(|p| p.y - p.spread.unwrap_or(0.0)).collect();
    let highs: Vec<f64> = points().map(|p| p.y + p.spread.unwrap_or(0.0)).collect();
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // Axes, labels.
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        num(ox + pw / 2.0),
        num(oy + ph + 38.0),
        esc(&panel.x_label)
    );
    let (ly_x, ly_y) = (left + 16.0, oy + ph / 2.0);
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" transform="rotate(-90 {} {})">{}</text>"#,
        num(ly_x),
        num(ly_y),
        num(ly_x),
        num(ly_y),
        esc(&panel.y_label)
    );
    if xs.is_empty() {
        frame(out);
        let _ = writeln!(
            out,
            r#"<text x="{}" y="{}" text-anchor="middle">no run found a path</text>"#,
            num(ox + pw / 2.0),
            num(oy + ph / 2.0)
        );
        return;
    }
    // Error bars at the first and last x keep off the frame.
    let pad = match panel.spread {
        Spread::Bars => (max(&xs) - min(&xs)).max(1e-9) * 0.04,
        Spread::Band => 0.0,
    };
    let xt = ticks(min(&xs) - pad, max(&xs) + pad, 5);
    // Means that are never negative (lengths, turns, iterations) keep the axis at 0 or above
    // even where a standard deviation reaches below it.
    let floor = if points().all(|p| p.y >= 0.0) {
        0.0
    } else {
        f64::NEG_INFINITY
    };
    let yt = ticks(min(&lows).max(floor), max(&highs), 5);
    let (x0, x1) = (xt[0], xt[xt.len() - 1]);
    let (y0, y1) = (yt[0], yt[yt.len() - 1]);
    let x_of = |x: f64| ox + (x - x0) / (x1 - x0) * pw;
    let y_of = |y: f64| oy + (y1 - y) / (y1 - y0) * ph;
    out.push_str("<g stroke=\"#e3e3e3\" stroke-width=\"1\">\n");
    for &y in &yt[1..yt.len() - 1] {
        let _ = writeln!(
            out,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
            num(ox),
            num(y_of(y)),
            num(ox + pw),
            num(y_of(y))
        );
    }
    out.push_str("</g>\n");
    super::axis_ticks(out, (ox, oy, pw, ph), (&xt, &yt), &x_of, &y_of);
    let count = panel.series.len();
    let style_of =
        |s: &Series, i: usize| style(names.iter().position(|n| *n == s.name).unwrap_or(i));
    // Series side by side by a few pixels so that bars at the same x do not hide each other.
    let nudge = |i: usize| match panel.spread {
        Spread::Bars => (i as f64 - (count as f64 - 1.0) / 2.0) * 4.0,
        Spread::Band => 0.0,
    };
    if panel.spread == Spread::Band {
        for (i, s) in panel.series.iter().enumerate() {
            let st = style_of(s, i);
            for run in runs(&s.points) {
                let upper = run.iter().map(|p| {
                    format!(
                        "{},{}",
                        num(x_of(p.x)),
                        num(y_of(p.y + p.spread.unwrap_or(0.0)))
                    )
                });
                let lower = run.iter().rev().map(|p| {
                    format!(
                        "{},{}",
                        num(x_of(p.x)),
                        num(y_of(p.y - p.spread.unwrap_or(0.0)))
                    )
                });
                let pts: Vec<String> = upper.chain(lower).collect();
                let _ = writeln!(
                    out,
                    r#"<polygon class="band" points="{}" fill="{}" fill-opacity="0.14" stroke="none"/>"#,
                    pts.join(" "),
                    st.color
                );
            }
        }
    }
    for (i, s) in panel.series.iter().enumerate() {
        let st = style_of(s, i);
        let dx = nudge(i);
        for run in runs(&s.points) {
            let pts: Vec<String> = run
                .iter()
                .map(|p| format!("{},{}", num(x_of(p.x) + dx), num(y_of(p.y))))
                .collect();
            let _ = writeln!(
                out,
                r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="1.8"{}/>"#,
                pts.join(" "),
                st.color,
                super::dash_attr(st.dash)
            );
        }
        let present: Vec<&Point> = s.points.iter().flatten().collect();
        if panel.spread == Spread::Bars {
            for p in present.iter().filter(|p| p.spread.is_some_and(|s| s > 0.0)) {
                let sp = p.spread.unwrap_or(0.0);
                let (x, a, b) = (
                    x_of(p.x) + dx,
                    y_of((p.y - sp).max(y0)),
                    y_of((p.y + sp).min(y1)),
                );
                let _ = writeln!(
                    out,
                    r#"<path class="error-bar" d="M{0} {1}V{2}M{3} {1}H{4}M{3} {2}H{4}" stroke="{5}" stroke-width="1"/>"#,
                    num(x),
                    num(a),
                    num(b),
                    num(x - 3.0),
                    num(x + 3.0),
                    st.color
                );
            }
        }
        let every = if present.len() > DENSE {
            present.len().div_ceil(10)
        } else {
            1
        };
        let offset = (i * every / count.max(1)) % every;
        for (j, p) in present.iter().enumerate() {
            if j % every == offset {
                marker(out, st, x_of(p.x) + dx, y_of(p.y), 3.5);
            }
        }
    }
    frame(out);
}

/// The unbroken runs of a series (split where a point is missing).
fn runs(points: &[Option<Point>]) -> Vec<Vec<Point>> {
    let mut out: Vec<Vec<Point>> = vec![Vec::new()];
    for p in points {
        match p {
            Some(p) => out.last_mut().expect("never empty").push(*p),
            None if out.last().is_some_and(|r| !r.is_empty()) => out.push(Vec::new()),
            None => {}
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pt(x: f64, y: f64, s: f64) -> Option<Point> {
        Some(Point {
            x,
            y,
            spread: Some(s),
        })
    }

    #[test]
    fn gaps_split_the_line() {
        let r = runs(&[
            None,
            pt(1., 1., 0.),
            pt(2., 2., 0.),
            None,
            None,
            pt(4., 1., 0.),
        ]);
        assert_eq!(r.len(), 2);
        assert_eq!((r[0].len(), r[1].len()), (2, 1));
    }

    #[test]
    fn bars_and_bands_are_drawn_where_there_is_a_spread() {
        let series = |name: &str| Series {
            name: name.into(),
            points: vec![pt(1., 10., 1.), pt(2., 12., 0.), pt(3., 11., 2.)],
        };
        let mut chart = Chart {
            title: "t".into(),
            panels: vec![Panel {
                title: "(a)".into(),
                x_label: "a".into(),
                y_label: "length (cells)".into(),
                series: vec![series("one"), series("two")],
                spread: Spread::Bars,
            }],
            caption: None,
        };
        let text = svg(&chart);
        assert_eq!(
            text.matches("class=\"error-bar\"").count(),
            4,
            "2 of 3 points × 2"
        );
        assert_eq!(text.matches("<polyline").count(), 2);
        assert!(
            text.contains("stroke-dasharray=\"7 3\""),
            "the second style is dashed"
        );
        chart.panels[0].spread = Spread::Band;
        let text = svg(&chart);
        assert_eq!(text.matches("class=\"band\"").count(), 2);
        assert_eq!(text.matches("class=\"error-bar\"").count(), 0);
    }
}

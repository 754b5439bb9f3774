//! Box plots: per panel (a map) one box per series (a configuration) — the quartiles,
//! the median, whiskers to the furthest value within 1.5 interquartile ranges and the
//! values beyond as points; runs without a value (no path) are counted under the box.

use super::{caption_lines, document, esc, num, tick_label, ticks};
use std::fmt::Write;

#[derive(Clone, Debug, PartialEq)]
pub struct BoxSeries {
    pub label: String,
    pub values: Vec<f64>,
    /// Runs that gave no value.
    pub missing: usize,
    /// Drawn in the accent colour (the winner).
    pub bold: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct BoxPanel {
    pub title: String,
    pub boxes: Vec<BoxSeries>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct BoxPlot {
    pub title: String,
    pub y_label: String,
    pub panels: Vec<BoxPanel>,
    pub caption: Option<String>,
}

/// The `q` quantile of sorted `v` (linear between order statistics, R's type 7).
pub fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let h = (v.len() - 1) as f64 * q;
    let (i, f) = (h.floor() as usize, h - h.floor());
    if i + 1 < v.len() {
        v[i] + f * (v[i + 1] - v[i])
    } else {
        v[i]
    }
}

const TOP: f64 = 46.0;
const PH: f64 = 230.0;
const BOX_W: f64 = 48.0;
const LEFT: f64 = 60.0;

pub fn svg(b: &BoxPlot) -> String {
    let mut body = String::new();
    let mut x0 = 10.0;
    for p in &b.panels {
        x0 += panel(&mut body, p, &b.y_label, x0) + 20.0;
    }
    let width = x0.max(b.title.chars().count() as f64 * 8.8 + 40.0);
    let height = caption_lines(
        &mut body,
        b.caption.as_deref(),
        width,
        TOP + PH + 62.0 - 6.0,
    );
    document(width, height, &b.title, 22.0, &body)
}

/// Draws one panel from `x0`; returns its width.
fn panel(out: &mut String, p: &BoxPanel, y_label: &str, x0: f64) -> f64 {
    let pw = p.boxes.len().max(1) as f64 * BOX_W;
    let ox = x0 + LEFT;
    let all: Vec<f64> = p
        .boxes
        .iter()
        .flat_map(|s| s.values.iter().copied())
        .collect();
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let yt = if all.is_empty() {
        vec![0.0, 1.0]
    } else {
        ticks(lo.min(0.0), hi, 5)
    };
    let (y0, y1) = (yt[0], yt[yt.len() - 1]);
    let y_of = |v: f64| TOP + 20.0 + (y1 - v) / (y1 - y0).max(1e-12) * (PH - 20.0);
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="12">{}</text>"#,
        num(ox + pw / 2.0),
        num(TOP + 10.0),
        esc(&p.title)
    );
    let step = yt.get(1).map_or(1.0, |b| b - yt[0]);
    out.push_str("<g font-size=\"10\">\n");
    for &v in &yt {
        let _ = writeln!(
            out,
            r##"<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#e3e3e3"/><text x="{3}" y="{4}" text-anchor="end">{5}</text>"##,
            num(ox),
            num(y_of(v)),
            num(ox + pw),
            num(ox - 5.0),
            num(y_of(v) + 3.5),
            tick_label(v, step)
        );
    }
    out.push_str("</g>\n");
    let (lx, ly) = (x0 + 14.0, TOP + PH / 2.0);
    let _ = writeln!(
        out,
        r#"<text class="y-label" x="{0}" y="{1}" text-anchor="middle" font-size="11" transform="rotate(-90 {0} {1})">{2}</text>"#,
        num(lx),
        num(ly),
        esc(y_label)
    );
    for (i, s) in p.boxes.iter().enumerate() {
        let cx = ox + (i as f64 + 0.5) * BOX_W;
        let colour = if s.bold { "#d55e00" } else { "#0072b2" };
        let mut v = s.values.clone();
        v.sort_by(f64::total_cmp);
        if !v.is_empty() {
            let (q1, med, q3) = (quantile(&v, 0.25), quantile(&v, 0.5), quantile(&v, 0.75));
            let reach = 1.5 * (q3 - q1);
            let low = v.iter().copied().find(|&x| x >= q1 - reach).unwrap_or(q1);
            let high = v
                .iter()
                .rev()
                .copied()
                .find(|&x| x <= q3 + reach)
                .unwrap_or(q3);
            let half = BOX_W * 0.3;
            let _ = writeln!(
                out,
                r##"<path d="M{0} {1}V{2}M{0} {3}V{4}M{5} {1}H{6}M{5} {4}H{6}" stroke="#000000"/><rect class="box" x="{7}" y="{8}" width="{9}" height="{10}" fill="{11}" fill-opacity="0.35" stroke="{11}" stroke-width="1.5"/><line x1="{7}" y1="{12}" x2="{13}" y2="{12}" stroke="#000000" stroke-width="2"/>"##,
                num(cx),
                num(y_of(low)),
                num(y_of(q1)),
                num(y_of(q3)),
                num(y_of(high)),
                num(cx - half / 2.0),
                num(cx + half / 2.0),
                num(cx - half),
                num(y_of(q3)),
                num(2.0 * half),
                num((y_of(q1) - y_of(q3)).max(0.5)),
                colour,
                num(y_of(med)),
                num(cx + half)
            );
            for &x in v.iter().filter(|&&x| x < low || x > high) {
                let _ = writeln!(
                    out,
                    r#"<circle cx="{}" cy="{}" r="2.2" fill="none" stroke="{colour}"/>"#,
                    num(cx),
                    num(y_of(x))
                );
            }
        }
        let _ = writeln!(
            out,
            r#"<text x="{0}" y="{1}" text-anchor="middle" font-size="10">{2}</text><text x="{0}" y="{3}" text-anchor="middle" font-size="9" fill="{4}">{5}</text>"#,
            num(cx),
            num(TOP + PH + 14.0),
            esc(&s.label),
            num(TOP + PH + 26.0),
            if s.missing > 0 { "#b2182b" } else { "#666666" },
            if s.missing > 0 {
                format!("{} of {} no path", s.missing, s.missing + s.values.len())
            } else {
                format!("n = {}", s.values.len())
            }
        );
    }
    let _ = writeln!(
        out,
        r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000"/>"##,
        num(ox),
        num(TOP + 20.0),
        num(pw),
        num(PH - 20.0)
    );
    LEFT + pw
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_like_r_type_7() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(quantile(&v, 0.5), 2.5);
        assert_eq!(quantile(&v, 0.25), 1.75);
        assert_eq!(quantile(&[7.0], 0.75), 7.0);
    }

    #[test]
    fn outliers_are_points_and_missing_runs_are_counted() {
        let b = BoxPlot {
            title: "t".into(),
            y_label: "gap".into(),
            panels: vec![BoxPanel {
                title: "m".into(),
                boxes: vec![BoxSeries {
                    label: "#1".into(),
                    values: vec![1.0, 1.1, 1.2, 1.3, 9.0],
                    missing: 2,
                    bold: true,
                }],
            }],
            caption: None,
        };
        let text = svg(&b);
        assert_eq!(text.matches("<circle").count(), 1, "9 is beyond 1.5 IQR");
        assert!(text.contains("2 of 7 no path"));
        assert_eq!(text.matches("class=\"box\"").count(), 1);
    }
}

//! Horizontal bar charts: one bar per label, longest first as given (parameter importance).

use super::{caption_lines, document, esc, num, tick_label, ticks};
use std::fmt::Write;

/// One bar: its label, length, and a note written after its value.
#[derive(Clone, Debug, PartialEq)]
pub struct Bar {
    pub label: String,
    pub value: f64,
    pub note: String,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Bars {
    pub title: String,
    /// What the length means, with its unit.
    pub x_label: String,
    pub bars: Vec<Bar>,
    /// Decimals of the value written at each bar's end.
    pub digits: usize,
    pub caption: Option<String>,
}

const ROW: f64 = 20.0;
const PLOT_W: f64 = 380.0;

pub fn svg(b: &Bars) -> String {
    let label_w = b
        .bars
        .iter()
        .map(|r| r.label.chars().count())
        .max()
        .unwrap_or(4) as f64
        * 6.8
        + 16.0;
    let note_w = b
        .bars
        .iter()
        .map(|r| r.note.chars().count() + 8)
        .max()
        .unwrap_or(8) as f64
        * 6.0;
    let (ox, oy) = (label_w + 10.0, 50.0);
    let max = b.bars.iter().map(|r| r.value).fold(0.0, f64::max);
    let xt = ticks(0.0, if max > 0.0 { max } else { 1.0 }, 4);
    let hi = xt[xt.len() - 1];
    let x_of = |v: f64| ox + v.max(0.0) / hi * PLOT_W;
    let ph = b.bars.len().max(1) as f64 * ROW;
    let width = (ox + PLOT_W + note_w + 20.0).max(b.title.chars().count() as f64 * 8.8 + 40.0);
    let mut body = String::new();
    let step = xt.get(1).map_or(1.0, |v| v - xt[0]);
    body.push_str("<g font-size=\"10\">\n");
    for &t in &xt {
        let _ = writeln!(
            body,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#e3e3e3"/><text x="{0}" y="{3}" text-anchor="middle">{4}</text>"##,
            num(x_of(t)),
            num(oy),
            num(oy + ph),
            num(oy + ph + 14.0),
            tick_label(t, step)
        );
    }
    body.push_str("</g>\n");
    for (i, r) in b.bars.iter().enumerate() {
        let y = oy + i as f64 * ROW;
        let _ = writeln!(
            body,
            r##"<text x="{}" y="{}" text-anchor="end" font-size="11">{}</text><rect class="bar" x="{}" y="{}" width="{}" height="{}" fill="#0072b2"/><text x="{}" y="{}" font-size="10">{:.*} <tspan fill="#666666">{}</tspan></text>"##,
            num(ox - 6.0),
            num(y + ROW / 2.0 + 4.0),
            esc(&r.label),
            num(ox),
            num(y + 3.0),
            num(x_of(r.value) - ox),
            num(ROW - 6.0),
            num(x_of(r.value) + 4.0),
            num(y + ROW / 2.0 + 3.5),
            b.digits,
            r.value,
            esc(&r.note)
        );
    }
    let _ = writeln!(
        body,
        r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#000000"/><text class="x-label" x="{3}" y="{4}" text-anchor="middle">{5}</text>"##,
        num(ox),
        num(oy),
        num(oy + ph),
        num(ox + PLOT_W / 2.0),
        num(oy + ph + 32.0),
        esc(&b.x_label)
    );
    let height = caption_lines(&mut body, b.caption.as_deref(), width, oy + ph + 44.0);
    document(width, height + 10.0, &b.title, 24.0, &body)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bar_per_entry_scaled_to_the_largest() {
        let b = Bars {
            title: "importance".into(),
            x_label: "share".into(),
            bars: vec![
                Bar {
                    label: "beta".into(),
                    value: 0.8,
                    note: "".into(),
                },
                Bar {
                    label: "rho".into(),
                    value: 0.2,
                    note: "active in 3".into(),
                },
            ],
            digits: 2,
            caption: None,
        };
        let text = svg(&b);
        assert_eq!(text.matches("class=\"bar\"").count(), 2);
        assert!(
            text.contains("width=\"380\" height=\"14\""),
            "0.8 is the axis end"
        );
        assert!(text.contains("width=\"95\" height=\"14\""), "0.2 of 0.8");
    }
}

//! Parallel coordinates: one vertical axis per parameter, one line per configuration
//! through its values (numbers on their own scale, options at evenly spaced places, a
//! value that does not apply at the "off" place under the axis); lines grouped by
//! [`Style`](super::Style), so groups stay apart in greyscale.

use super::{caption_lines, document, esc, legend, num, style, tick_label, ticks};
use std::fmt::Write;

/// How an axis places values.
#[derive(Clone, Debug, PartialEq)]
pub enum Coord {
    Numeric { lo: f64, hi: f64, log: bool },
    Categorical(Vec<String>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct PAxis {
    pub name: String,
    pub coord: Coord,
}

/// A configuration's value on one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PValue {
    Number(f64),
    Choice(usize),
    /// The parameter does not act here (its switch is off).
    Off,
}

#[derive(Clone, Debug, PartialEq)]
pub struct PLine {
    pub values: Vec<PValue>,
    /// Index into the figure's groups (its style).
    pub group: usize,
    /// Drawn thicker (the winner).
    pub bold: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Parallel {
    pub title: String,
    pub axes: Vec<PAxis>,
    pub lines: Vec<PLine>,
    /// Legend labels, one per group.
    pub groups: Vec<String>,
    pub caption: Option<String>,
}

const TOP: f64 = 56.0;
const H: f64 = 260.0;
const SPACING: f64 = 96.0;
const LEFT: f64 = 70.0;

/// Where `v` sits on `axis`, from 0 (bottom) to 1 (top); `None` for "off".
fn place(axis: &PAxis, v: PValue) -> Option<f64> {
    match (&axis.coord, v) {
        (Coord::Numeric { lo, hi, log }, PValue::Number(x)) => {
            let t = |v: f64| {
                if *log {
                    v.max(f64::MIN_POSITIVE).ln()
                } else {
                    v
                }
            };
            let span = t(*hi) - t(*lo);
            Some(if span > 0.0 {
                ((t(x) - t(*lo)) / span).clamp(0.0, 1.0)
            } else {
                0.5
            })
        }
        (Coord::Categorical(c), PValue::Choice(i)) => Some(if c.len() > 1 {
            i as f64 / (c.len() - 1) as f64
        } else {
            0.5
        }),
        _ => None,
    }
}

pub fn svg(p: &Parallel) -> String {
    let width = (LEFT * 2.0 + (p.axes.len().max(2) - 1) as f64 * SPACING)
        .max(p.title.chars().count() as f64 * 8.8 + 40.0);
    let x_of = |i: usize| LEFT + i as f64 * SPACING;
    let y_of = |t: f64| TOP + (1.0 - t) * H;
    let off_y = TOP + H + 24.0;
    let mut body = String::new();
    // Lines first, under the axes' labels.
    for line in p
        .lines
        .iter()
        .filter(|l| !l.bold)
        .chain(p.lines.iter().filter(|l| l.bold))
    {
        let s = style(line.group);
        let pts: Vec<String> = line
            .values
            .iter()
            .zip(&p.axes)
            .enumerate()
            .map(|(i, (&v, axis))| {
                let y = place(axis, v).map_or(off_y, y_of);
                format!("{},{}", num(x_of(i)), num(y))
            })
            .collect();
        let dash = if s.dash.is_empty() || line.bold {
            String::new()
        } else {
            format!(r#" stroke-dasharray="{}""#, s.dash)
        };
        let _ = writeln!(
            body,
            r#"<polyline class="{}" points="{}" fill="none" stroke="{}" stroke-width="{}" stroke-opacity="0.8"{dash}/>"#,
            if line.bold { "winner" } else { "line" },
            pts.join(" "),
            s.color,
            if line.bold { 3.2 } else { 1.4 }
        );
    }
    body.push_str("<g font-size=\"10\">\n");
    for (i, axis) in p.axes.iter().enumerate() {
        let x = x_of(i);
        let _ = writeln!(
            body,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#000000"/><text x="{0}" y="{3}" text-anchor="middle" fill="#666666">off</text>"##,
            num(x),
            num(TOP),
            num(TOP + H),
            num(off_y + 3.5)
        );
        let labels: Vec<(f64, String)> = match &axis.coord {
            Coord::Numeric { lo, hi, log: false } => {
                let t = ticks(*lo, *hi, 4);
                let step = t.get(1).map_or(1.0, |b| b - t[0]);
                t.into_iter()
                    .filter(|v| *v >= lo - 1e-9 && *v <= hi + 1e-9)
                    .map(|v| {
                        let at = place(axis, PValue::Number(v)).unwrap_or(0.0);
                        (at, tick_label(v, step))
                    })
                    .collect()
            }
            Coord::Numeric { lo, hi, log: true } => [*lo, (lo * hi).sqrt(), *hi]
                .iter()
                .map(|&v| {
                    let at = place(axis, PValue::Number(v)).unwrap_or(0.0);
                    (
                        at,
                        format!("{:.3}", v)
                            .trim_end_matches('0')
                            .trim_end_matches('.')
                            .to_string(),
                    )
                })
                .collect(),
            Coord::Categorical(c) => c
                .iter()
                .enumerate()
                .map(|(j, name)| (place(axis, PValue::Choice(j)).unwrap_or(0.0), name.clone()))
                .collect(),
        };
        for (at, label) in labels {
            let y = y_of(at);
            let _ = writeln!(
                body,
                r##"<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#000000"/><text x="{3}" y="{4}" stroke="#ffffff" stroke-width="3" paint-order="stroke">{5}</text>"##,
                num(x - 3.0),
                num(y),
                num(x + 3.0),
                num(x + 5.0),
                num(y + 3.5),
                esc(&label)
            );
        }
        let (lx, ly) = (x, TOP - 10.0);
        let _ = writeln!(
            body,
            r#"<text class="axis-name" x="{0}" y="{1}" text-anchor="start" font-size="11" transform="rotate(-20 {0} {1})">{2}</text>"#,
            num(lx - 4.0),
            num(ly),
            esc(&axis.name)
        );
    }
    body.push_str("</g>\n");
    let entries: Vec<(String, super::Style, f64)> = p
        .groups
        .iter()
        .enumerate()
        .map(|(i, g)| (g.clone(), style(i), 1.6))
        .collect();
    let ly = off_y + 18.0;
    let lh = legend(&mut body, &entries, (20.0, ly), width - 40.0, false);
    let height = caption_lines(&mut body, p.caption.as_deref(), width, ly + lh + 6.0);
    document(width, height + 10.0, &p.title, 20.0, &body)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_land_on_their_axis_and_off_goes_below() {
        let axes = vec![
            PAxis {
                name: "rho".into(),
                coord: Coord::Numeric {
                    lo: 0.0,
                    hi: 1.0,
                    log: false,
                },
            },
            PAxis {
                name: "dead_end".into(),
                coord: Coord::Categorical(vec!["die".into(), "backtrack".into()]),
            },
        ];
        assert_eq!(place(&axes[0], PValue::Number(0.25)), Some(0.25));
        assert_eq!(place(&axes[1], PValue::Choice(1)), Some(1.0));
        assert_eq!(place(&axes[1], PValue::Off), None);
        let p = Parallel {
            title: "elites".into(),
            axes,
            lines: vec![
                PLine {
                    values: vec![PValue::Number(0.5), PValue::Off],
                    group: 0,
                    bold: false,
                },
                PLine {
                    values: vec![PValue::Number(1.0), PValue::Choice(0)],
                    group: 1,
                    bold: true,
                },
            ],
            groups: vec!["race 1".into(), "race 2".into()],
            caption: None,
        };
        let text = svg(&p);
        assert!(text.contains(&format!(
            "points=\"70,{} 166,{}\"",
            num(TOP + H / 2.0),
            num(TOP + H + 24.0)
        )));
        assert_eq!(text.matches("class=\"winner\"").count(), 1);
        assert_eq!(text.matches("class=\"axis-name\"").count(), 2);
    }
}

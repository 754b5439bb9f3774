//! Heat maps: a grid of cells coloured by a value, each panel with its own colour bar —
//! the landscape of two parameters (one panel per map), the sampling frequency of a race
//! (one panel per parameter), the candidates × runs of a race. Colours are viridis
//! (perceptually even, readable by colour-blind readers and in greyscale); the better end
//! of every scale is the bright one, and the bar says which end that is. A cell can be
//! marked as the best (a star) and outlined (the base preset's).

use super::{caption_lines, document, esc, num, tick_label, ticks};
use std::fmt::Write;

/// What one cell shows.
#[derive(Clone, Debug, PartialEq)]
pub enum Shade {
    /// A value on the panel's colour scale.
    Value(f64),
    /// Nothing measured, for a reason given by the short label ("no path", "forbidden"):
    /// grey and hatched.
    Missing(String),
    /// Nothing to show (not run): white.
    Blank,
}

/// Which end of a colour scale is the good one (drawn bright, and labelled "better").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Better {
    Lower,
    Higher,
    /// Neither: a count or a share (the bright end is the high one).
    Neither,
}

/// One grid with its axes and colour bar.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatPanel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Column labels, left to right.
    pub columns: Vec<String>,
    /// Row labels, bottom to top.
    pub rows: Vec<String>,
    /// `cells[row][column]`, row 0 at the bottom.
    pub cells: Vec<Vec<Shade>>,
    /// What the colour means, with its unit.
    pub scale_label: String,
    pub better: Better,
    /// Fixed ends of the colour scale (a success rate's 0–100); else the data's, rounded out.
    pub range: Option<(f64, f64)>,
    /// (row, column) of the cell to mark with a star.
    pub best: Option<(usize, usize)>,
    /// (row, column) of the cell to outline.
    pub outlined: Option<(usize, usize)>,
    /// Decimals of the values written in the cells (when they fit).
    pub digits: usize,
}

/// Panels in rows under one title, with a legend for the marks and a caption.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatMap {
    pub title: String,
    pub panels: Vec<HeatPanel>,
    /// Panels side by side before the next row starts.
    pub per_row: usize,
    /// Legend text of the star and of the outline (shown when some panel uses them).
    pub best_label: String,
    pub outline_label: String,
    pub caption: Option<String>,
}

const TITLE_H: f64 = 40.0;
const PANEL_TITLE: f64 = 30.0;
const BAR_W: f64 = 14.0;
const GAP: f64 = 24.0;

/// Viridis, sampled at ten stops (matplotlib's colormap).
const VIRIDIS: [(u8, u8, u8); 10] = [
    (0x44, 0x01, 0x54),
    (0x48, 0x28, 0x78),
    (0x3e, 0x49, 0x89),
    (0x31, 0x68, 0x8e),
    (0x26, 0x82, 0x8e),
    (0x1f, 0x9e, 0x89),
    (0x35, 0xb7, 0x79),
    (0x6e, 0xce, 0x58),
    (0xb5, 0xde, 0x2b),
    (0xfd, 0xe7, 0x25),
];

/// Viridis at `t` in [0, 1] (dark purple to yellow), and whether text on it should be dark.
pub fn viridis(t: f64) -> (String, bool) {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let mix = |p: u8, q: u8| (p as f64 + (q as f64 - p as f64) * f).round() as u8;
    let (r, g, bl) = (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2));
    (format!("#{r:02x}{g:02x}{bl:02x}"), t > 0.62)
}

/// The dimensions of one panel's parts.
struct Layout {
    cw: f64,
    ch: f64,
    left: f64,
    bottom: f64,
    width: f64,
    height: f64,
    rotate: bool,
}

fn layout(p: &HeatPanel) -> Layout {
    let (nx, ny) = (p.columns.len().max(1) as f64, p.rows.len().max(1) as f64);
    let cw = (360.0 / nx).floor().clamp(4.0, 56.0);
    let ch = (300.0 / ny).floor().clamp(4.0, 40.0);
    let label_w = |labels: &[String], every: usize| {
        labels
            .iter()
            .step_by(every)
            .map(|l| l.chars().count())
            .max()
            .unwrap_or(1) as f64
            * 6.6
    };
    let row_every = thin(p.rows.len(), 30);
    let col_every = thin(p.columns.len(), 40);
    let col_chars = label_w(&p.columns, col_every);
    let rotate = col_chars > cw * 0.9;
    let left = 26.0 + label_w(&p.rows, row_every) + 8.0;
    let bottom = if rotate {
        col_chars * 0.75 + 14.0
    } else {
        18.0
    } + 22.0;
    let width = left + nx * cw + 12.0 + BAR_W + 44.0 + 20.0;
    let height = PANEL_TITLE + ny * ch + bottom;
    Layout {
        cw,
        ch,
        left,
        bottom,
        width,
        height,
        rotate,
    }
}

/// Every how many labels one is written so that about `most` show.
fn thin(n: usize, most: usize) -> usize {
    n.div_ceil(most).max(1)
}

/// The panel's colour scale: its ends and the tick values on the bar.
fn scale(p: &HeatPanel) -> (f64, f64, Vec<f64>) {
    let values: Vec<f64> = p
        .cells
        .iter()
        .flatten()
        .filter_map(|s| match s {
            Shade::Value(v) if v.is_finite() => Some(*v),
            _ => None,
        })
        .collect();
    if let Some((lo, hi)) = p.range {
        let t = ticks(lo, hi, 4)
            .into_iter()
            .filter(|v| *v >= lo - 1e-9 && *v <= hi + 1e-9)
            .collect();
        return (lo, hi, t);
    }
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if values.is_empty() {
        return (0.0, 1.0, vec![0.0, 1.0]);
    }
    let t = ticks(lo, hi, 4);
    (t[0], t[t.len() - 1], t)
}

/// The heat map as SVG text.
pub fn svg(h: &HeatMap) -> String {
    let per_row = h.per_row.max(1);
    let layouts: Vec<Layout> = h.panels.iter().map(layout).collect();
    let mut body = String::new();
    let mut y = TITLE_H;
    let mut width: f64 = 400.0;
    for (row_panels, row_layouts) in h.panels.chunks(per_row).zip(layouts.chunks(per_row)) {
        let mut x = 10.0;
        for (p, l) in row_panels.iter().zip(row_layouts) {
            panel(&mut body, p, l, (x, y));
            x += l.width + GAP;
        }
        width = width.max(x - GAP + 10.0);
        y += row_layouts.iter().map(|l| l.height).fold(0.0, f64::max) + 12.0;
    }
    let marks = (
        h.panels.iter().any(|p| p.best.is_some()),
        h.panels.iter().any(|p| p.outlined.is_some()),
    );
    // Room for the title (bold, 15 px) and the legend's line.
    let legend_w =
        80.0 + (h.best_label.chars().count() + h.outline_label.chars().count()) as f64 * 6.2;
    width = width
        .max(h.title.chars().count() as f64 * 8.8 + 40.0)
        .max(if marks.0 || marks.1 { legend_w } else { 0.0 });
    if marks.0 || marks.1 {
        let mut x = 20.0;
        body.push_str("<g id=\"marks\" font-size=\"11\">\n");
        if marks.0 {
            star(&mut body, x + 6.0, y + 8.0, 6.0);
            let _ = writeln!(
                body,
                r#"<text x="{}" y="{}">{}</text>"#,
                num(x + 16.0),
                num(y + 12.0),
                esc(&h.best_label)
            );
            x += 30.0 + h.best_label.chars().count() as f64 * 6.2;
        }
        if marks.1 {
            let _ = writeln!(
                body,
                r##"<rect x="{}" y="{}" width="14" height="12" fill="none" stroke="#000000" stroke-width="2.5"/><text x="{}" y="{}">{}</text>"##,
                num(x),
                num(y + 2.0),
                num(x + 20.0),
                num(y + 12.0),
                esc(&h.outline_label)
            );
        }
        body.push_str("</g>\n");
        y += 20.0;
    }
    let y = caption_lines(&mut body, h.caption.as_deref(), width, y + 4.0);
    // The hatch of cells without a value is defined once, with the body.
    let body = "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" \
patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#d9d9d9\"/>\
<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#a6a6a6\" stroke-width=\"2\"/></pattern></defs>\n"
        .to_string()
        + &body;
    document(width, y + 10.0, &h.title, 24.0, &body)
}

/// A five-pointed star (the best cell's mark), black with a white rim.
fn star(out: &mut String, x: f64, y: f64, r: f64) {
    let pts: Vec<String> = (0..10)
        .map(|i| {
            let a = std::f64::consts::PI * (i as f64 / 5.0 - 0.5);
            let rr = if i % 2 == 0 { r } else { r * 0.45 };
            format!("{},{}", num(x + rr * a.cos()), num(y + rr * a.sin()))
        })
        .collect();
    let _ = writeln!(
        out,
        r##"<polygon class="best" points="{}" fill="#000000" stroke="#ffffff" stroke-width="1.2"/>"##,
        pts.join(" ")
    );
}

fn panel(out: &mut String, p: &HeatPanel, l: &Layout, (x0, y0): (f64, f64)) {
    let (nx, ny) = (p.columns.len(), p.rows.len());
    let gx = x0 + l.left;
    let gy = y0 + PANEL_TITLE;
    let (gw, gh) = (nx as f64 * l.cw, ny as f64 * l.ch);
    let (lo, hi, bar_ticks) = scale(p);
    let t_of = |v: f64| {
        let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
        if p.better == Better::Lower {
            1.0 - t
        } else {
            t
        }
    };
    out.push_str("<g class=\"panel\">\n");
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="13">{}</text>"#,
        num(gx + gw / 2.0),
        num(y0 + 14.0),
        esc(&p.title)
    );
    // Cells: row 0 at the bottom.
    let cell_xy =
        |row: usize, col: usize| (gx + col as f64 * l.cw, gy + (ny - 1 - row) as f64 * l.ch);
    let write_values = l.cw >= 26.0 && l.ch >= 15.0;
    for (row, cells) in p.cells.iter().enumerate().take(ny) {
        for (col, shade) in cells.iter().enumerate().take(nx) {
            let (cx, cy) = cell_xy(row, col);
            let rect = |fill: &str| {
                format!(
                    r##"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="#ffffff" stroke-width="0.5"/>"##,
                    num(cx),
                    num(cy),
                    num(l.cw),
                    num(l.ch)
                )
            };
            let text = |s: &str, dark: bool, size: f64| {
                format!(
                    r##"<text x="{}" y="{}" text-anchor="middle" font-size="{}" fill="{}">{}</text>"##,
                    num(cx + l.cw / 2.0),
                    num(cy + l.ch / 2.0 + size * 0.35),
                    num(size),
                    if dark { "#000000" } else { "#ffffff" },
                    esc(s)
                )
            };
            match shade {
                Shade::Value(v) => {
                    let (fill, dark) = viridis(t_of(*v));
                    out.push_str(&rect(&fill));
                    out.push('\n');
                    if write_values {
                        out.push_str(&text(&format!("{v:.*}", p.digits), dark, 10.0));
                        out.push('\n');
                    }
                }
                Shade::Missing(why) => {
                    out.push_str(&rect("url(#hatch)"));
                    out.push('\n');
                    if write_values && why.chars().count() as f64 * 5.0 <= l.cw {
                        out.push_str(&text(why, true, 8.0));
                        out.push('\n');
                    }
                }
                Shade::Blank => {
                    out.push_str(&rect("#ffffff"));
                    out.push('\n');
                }
            }
        }
    }
    let _ = writeln!(
        out,
        r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000"/>"##,
        num(gx),
        num(gy),
        num(gw),
        num(gh)
    );
    if let Some((row, col)) = p.outlined.filter(|&(r, c)| r < ny && c < nx) {
        let (cx, cy) = cell_xy(row, col);
        let _ = writeln!(
            out,
            r##"<rect class="base" x="{0}" y="{1}" width="{2}" height="{3}" fill="none" stroke="#000000" stroke-width="3"/><rect x="{0}" y="{1}" width="{2}" height="{3}" fill="none" stroke="#ffffff" stroke-width="1"/>"##,
            num(cx + 1.5),
            num(cy + 1.5),
            num(l.cw - 3.0),
            num(l.ch - 3.0)
        );
    }
    if let Some((row, col)) = p.best.filter(|&(r, c)| r < ny && c < nx) {
        let (cx, cy) = cell_xy(row, col);
        let r = (l.cw.min(l.ch) * 0.28).clamp(2.5, 8.0);
        star(out, cx + l.cw - r - 1.5, cy + r + 1.5, r);
    }
    // Axis ticks and labels.
    out.push_str("<g font-size=\"10\">\n");
    let row_every = thin(ny, 30);
    for (row, label) in p.rows.iter().enumerate().step_by(row_every) {
        let (_, cy) = cell_xy(row, 0);
        let _ = writeln!(
            out,
            r#"<text x="{}" y="{}" text-anchor="end">{}</text>"#,
            num(gx - 5.0),
            num(cy + l.ch / 2.0 + 3.5),
            esc(label)
        );
    }
    let col_every = thin(nx, 40);
    for (col, label) in p.columns.iter().enumerate().step_by(col_every) {
        let (cx, _) = cell_xy(0, col);
        let (tx, ty) = (cx + l.cw / 2.0, gy + gh + 13.0);
        if l.rotate {
            let _ = writeln!(
                out,
                r#"<text x="{0}" y="{1}" text-anchor="end" transform="rotate(-45 {0} {1})">{2}</text>"#,
                num(tx + 3.0),
                num(ty - 4.0),
                esc(label)
            );
        } else {
            let _ = writeln!(
                out,
                r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
                num(tx),
                num(ty),
                esc(label)
            );
        }
    }
    out.push_str("</g>\n");
    let _ = writeln!(
        out,
        r#"<text class="x-label" x="{}" y="{}" text-anchor="middle">{}</text>"#,
        num(gx + gw / 2.0),
        num(gy + gh + l.bottom - 6.0),
        esc(&p.x_label)
    );
    let (lx, ly) = (x0 + 12.0, gy + gh / 2.0);
    let _ = writeln!(
        out,
        r#"<text class="y-label" x="{0}" y="{1}" text-anchor="middle" transform="rotate(-90 {0} {1})">{2}</text>"#,
        num(lx),
        num(ly),
        esc(&p.y_label)
    );
    // The colour bar: the value grows upwards.
    let bx = gx + gw + 12.0;
    const STEPS: usize = 32;
    for i in 0..STEPS {
        let v = lo + (hi - lo) * (i as f64 + 0.5) / STEPS as f64;
        let (fill, _) = viridis(t_of(v));
        let _ = writeln!(
            out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}"/>"#,
            num(bx),
            num(gy + gh - (i + 1) as f64 * gh / STEPS as f64),
            num(BAR_W),
            num(gh / STEPS as f64 + 0.3)
        );
    }
    let _ = writeln!(
        out,
        r##"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#000000" stroke-width="0.6"/>"##,
        num(bx),
        num(gy),
        num(BAR_W),
        num(gh)
    );
    let step = bar_ticks.get(1).map_or(1.0, |b| b - bar_ticks[0]);
    out.push_str("<g font-size=\"10\">\n");
    for &v in &bar_ticks {
        let ty = gy + gh - (v - lo) / (hi - lo).max(1e-300) * gh;
        let _ = writeln!(
            out,
            r##"<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#000000"/><text x="{3}" y="{4}">{5}</text>"##,
            num(bx + BAR_W),
            num(ty),
            num(bx + BAR_W + 3.0),
            num(bx + BAR_W + 5.0),
            num(ty + 3.5),
            tick_label(v, step)
        );
    }
    if p.better != Better::Neither {
        let better_y = if p.better == Better::Lower {
            gy + gh + 11.0
        } else {
            gy - 3.0
        };
        let _ = writeln!(
            out,
            r#"<text x="{}" y="{}" text-anchor="middle" font-size="9">better</text>"#,
            num(bx + BAR_W / 2.0),
            num(better_y)
        );
    }
    out.push_str("</g>\n");
    let (sx, sy) = (bx + BAR_W + 40.0, gy + gh / 2.0);
    let _ = writeln!(
        out,
        r#"<text class="scale-label" x="{0}" y="{1}" text-anchor="middle" font-size="11" transform="rotate(-90 {0} {1})">{2}</text>"#,
        num(sx),
        num(sy),
        esc(&p.scale_label)
    );
    out.push_str("</g>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel() -> HeatPanel {
        HeatPanel {
            title: "map".into(),
            x_label: "a".into(),
            y_label: "ρ (rho)".into(),
            columns: vec!["0".into(), "1".into(), "2".into()],
            rows: vec!["0.1".into(), "0.5".into()],
            cells: vec![
                vec![
                    Shade::Value(3.0),
                    Shade::Value(1.0),
                    Shade::Missing("no path".into()),
                ],
                vec![Shade::Value(2.0), Shade::Value(0.0), Shade::Blank],
            ],
            scale_label: "mean gap above A* (%)".into(),
            better: Better::Lower,
            range: None,
            best: Some((1, 1)),
            outlined: Some((0, 1)),
            digits: 1,
        }
    }

    #[test]
    fn viridis_runs_from_purple_to_yellow() {
        assert_eq!(viridis(0.0).0, "#440154");
        assert_eq!(viridis(1.0).0, "#fde725");
        assert!(
            !viridis(0.1).1 && viridis(0.9).1,
            "dark text only on the light end"
        );
    }

    #[test]
    fn the_better_end_is_bright_and_marks_are_drawn_once() {
        let h = HeatMap {
            title: "t".into(),
            panels: vec![panel()],
            per_row: 2,
            best_label: "best".into(),
            outline_label: "base".into(),
            caption: Some("c".into()),
        };
        let text = svg(&h);
        // Lower is better: the 0 cell is the yellow end, the 3 cell the purple one.
        assert!(
            text.contains("fill=\"#fde725\" stroke=\"#ffffff\" stroke-width=\"0.5\"/>\n<text x=")
        );
        assert!(text.contains("fill=\"#440154\""));
        assert_eq!(
            text.matches("class=\"best\"").count(),
            2,
            "the cell and the legend"
        );
        assert_eq!(text.matches("class=\"base\"").count(), 1);
        assert!(text.contains("url(#hatch)"));
        let mut fixed = panel();
        fixed.range = Some((0.0, 100.0));
        fixed.better = Better::Higher;
        assert_eq!(scale(&fixed).2, vec![0.0, 25.0, 50.0, 75.0, 100.0]);
    }
}

//! A map with paths drawn on it, in the style of the paper's Figs. 14, 16 and 17: free cells
//! white, obstacles black, S and T as labelled dots, each path a line through the cell
//! centres in its own [`Style`] (colour and dash), optional pheromone heat as red fill;
//! axes in the paper's coordinates (x to the right, y up, one unit per cell, Eq. 1) and a
//! legend.

use super::{Style, dash_attr, esc, header, legend, num, tick_label, ticks, wrap};
use crate::grid::{Grid, Pos};
use std::fmt::Write;

/// One path of the figure.
#[derive(Clone, Debug, PartialEq)]
pub struct PathLayer {
    /// The SVG element id (`best`, `baseline-astar`, …).
    pub id: String,
    /// What the legend calls it.
    pub label: String,
    pub cells: Vec<Pos>,
    pub style: Style,
    pub width: f64,
}

/// What the figure shows.
#[derive(Clone, Debug, PartialEq)]
pub struct MapFigure<'a> {
    pub title: String,
    pub grid: &'a Grid,
    pub start: Pos,
    pub target: Pos,
    /// Pheromone heat per cell index, 0..=1 (drawn as red with that much opacity × 0.8).
    pub heat: Option<Vec<f64>>,
    pub paths: Vec<PathLayer>,
    /// A line under the legend.
    pub caption: Option<String>,
}

const LEFT: f64 = 52.0;
const TOP: f64 = 40.0;
const RIGHT: f64 = 20.0;

/// Pixels per cell: 20 up to 32 cells across, smaller for larger maps (at least 3).
pub fn cell_size(grid: &Grid) -> f64 {
    (640.0 / grid.rows().max(grid.cols()) as f64)
        .clamp(3.0, 20.0)
        .floor()
}

/// The figure as SVG text.
pub fn svg(f: &MapFigure<'_>) -> String {
    let g = f.grid;
    let c = cell_size(g);
    let (mw, mh) = (g.cols() as f64 * c, g.rows() as f64 * c);
    let width = (LEFT + mw + RIGHT).max(420.0);
    let mut body = String::new();
    let cx = |p: Pos| LEFT + (p.col as f64 + 0.5) * c;
    let cy = |p: Pos| TOP + (p.row as f64 + 0.5) * c;
    let _ = writeln!(
        body,
        r#"<text x="{}" y="24" text-anchor="middle" font-size="15" font-weight="bold">{}</text>"#,
        num(width / 2.0),
        esc(&f.title)
    );
    let _ = writeln!(
        body,
        r#"<rect x="{LEFT}" y="{TOP}" width="{}" height="{}" fill="white"/>"#,
        num(mw),
        num(mh)
    );
    if let Some(heat) = &f.heat {
        body.push_str("<g id=\"heat\" fill=\"#d62728\">\n");
        for (i, &h) in heat.iter().enumerate() {
            if h > 0.0 && i < g.len() && g.is_free_index(i) {
                let p = g.pos(i);
                let _ = writeln!(
                    body,
                    r#"<rect x="{}" y="{}" width="{}" height="{}" fill-opacity="{:.3}"/>"#,
                    num(LEFT + p.col as f64 * c),
                    num(TOP + p.row as f64 * c),
                    num(c),
                    num(c),
                    h.clamp(0.0, 1.0) * 0.8
                );
            }
        }
        body.push_str("</g>\n");
    }
    body.push_str("<g id=\"obstacles\" fill=\"black\">\n");
    for i in (0..g.len()).filter(|&i| !g.is_free_index(i)) {
        let p = g.pos(i);
        let _ = writeln!(
            body,
            r#"<rect x="{}" y="{}" width="{}" height="{}"/>"#,
            num(LEFT + p.col as f64 * c),
            num(TOP + p.row as f64 * c),
            num(c),
            num(c)
        );
    }
    body.push_str("</g>\n");
    if c >= 6.0 {
        body.push_str("<g id=\"grid\" stroke=\"#bbbbbb\" stroke-width=\"0.5\">\n");
        for col in 0..=g.cols() {
            let x = num(LEFT + col as f64 * c);
            let _ = writeln!(
                body,
                r#"<line x1="{x}" y1="{TOP}" x2="{x}" y2="{}"/>"#,
                num(TOP + mh)
            );
        }
        for row in 0..=g.rows() {
            let y = num(TOP + row as f64 * c);
            let _ = writeln!(
                body,
                r#"<line x1="{LEFT}" y1="{y}" x2="{}" y2="{y}"/>"#,
                num(LEFT + mw)
            );
        }
        body.push_str("</g>\n");
    }
    axes(&mut body, g, c);
    // Paths side by side by a pixel or two, so that shared stretches show every line.
    let n = f.paths.len() as f64;
    for (i, layer) in f.paths.iter().enumerate() {
        let off = (i as f64 - (n - 1.0) / 2.0) * (c / 10.0).min(2.0);
        let pts: Vec<String> = layer
            .cells
            .iter()
            .map(|&p| format!("{},{}", num(cx(p) + off), num(cy(p) + off)))
            .collect();
        let _ = writeln!(
            body,
            r#"<polyline id="{}" points="{}" fill="none" stroke="{}" stroke-width="{}" stroke-linejoin="round" stroke-linecap="round"{}/>"#,
            esc(&layer.id),
            pts.join(" "),
            layer.style.color,
            num(layer.width),
            dash_attr(layer.style.dash)
        );
    }
    let r = (c * 0.42).max(2.0);
    for (id, p, fill, letter) in [
        ("start", f.start, "#0072b2", "S"),
        ("target", f.target, "#009e73", "T"),
    ] {
        let _ = writeln!(
            body,
            r#"<circle id="{id}" cx="{}" cy="{}" r="{}" fill="{fill}" stroke="black"/>"#,
            num(cx(p)),
            num(cy(p)),
            num(r)
        );
        if c >= 10.0 {
            let _ = writeln!(
                body,
                r#"<text x="{}" y="{}" text-anchor="middle" font-size="{}" font-weight="bold" fill="white">{letter}</text>"#,
                num(cx(p)),
                num(cy(p) + r * 0.45),
                num(r * 1.3)
            );
        }
    }
    let legend_y = TOP + mh + 46.0;
    let entries: Vec<(String, Style, f64)> = f
        .paths
        .iter()
        .map(|l| (l.label.clone(), l.style, l.width))
        .collect();
    let used = legend(
        &mut body,
        &entries,
        (LEFT, legend_y),
        width - LEFT - RIGHT,
        false,
    );
    let mut height = legend_y + used + 6.0;
    let mut lines = vec![format!(
        "S start ({}, {}), T target ({}, {}) as (row, col); axes in the paper's cell coordinates",
        f.start.row, f.start.col, f.target.row, f.target.col
    )];
    lines.extend(f.caption.clone());
    let chars = ((width - LEFT - RIGHT) / 6.2) as usize;
    for line in lines.iter().flat_map(|l| wrap(l, chars)) {
        let _ = writeln!(
            body,
            r##"<text x="{LEFT}" y="{}" font-size="11" fill="#333333">{}</text>"##,
            num(height + 8.0),
            esc(&line)
        );
        height += 16.0;
    }
    height += 6.0;
    let mut out = header(width, height.ceil(), &f.title);
    out += &body;
    out += "</svg>\n";
    out
}

/// Ticks and labels in paper coordinates: x = column edges from 0 at the left, y = row edges
/// from 0 at the bottom.
fn axes(out: &mut String, g: &Grid, c: f64) {
    let (mw, mh) = (g.cols() as f64 * c, g.rows() as f64 * c);
    out.push_str("<g font-size=\"11\">\n");
    let xt: Vec<f64> = ticks(0.0, g.cols() as f64, 5)
        .into_iter()
        .filter(|&x| x <= g.cols() as f64 + 1e-9)
        .collect();
    let step = xt.get(1).map_or(1.0, |b| b - xt[0]);
    for &x in &xt {
        let px = num(LEFT + x * c);
        let _ = writeln!(
            out,
            r##"<line x1="{px}" y1="{}" x2="{px}" y2="{}" stroke="#000000"/><text x="{px}" y="{}" text-anchor="middle">{}</text>"##,
            num(TOP + mh),
            num(TOP + mh + 5.0),
            num(TOP + mh + 17.0),
            tick_label(x, step)
        );
    }
    let yt: Vec<f64> = ticks(0.0, g.rows() as f64, 5)
        .into_iter()
        .filter(|&y| y <= g.rows() as f64 + 1e-9)
        .collect();
    let step = yt.get(1).map_or(1.0, |b| b - yt[0]);
    for &y in &yt {
        let py = num(TOP + mh - y * c);
        let _ = writeln!(
            out,
            r##"<line x1="{}" y1="{py}" x2="{LEFT}" y2="{py}" stroke="#000000"/><text x="{}" y="{}" text-anchor="end">{}</text>"##,
            num(LEFT - 5.0),
            num(LEFT - 8.0),
            num(TOP + mh - y * c + 4.0),
            tick_label(y, step)
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="12">x (cells)</text>"#,
        num(LEFT + mw / 2.0),
        num(TOP + mh + 33.0)
    );
    let (lx, ly) = (14.0, TOP + mh / 2.0);
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" text-anchor="middle" font-size="12" transform="rotate(-90 {} {})">y (cells)</text>"#,
        num(lx),
        num(ly),
        num(lx),
        num(ly)
    );
    let _ = writeln!(
        out,
        r##"<rect x="{LEFT}" y="{TOP}" width="{}" height="{}" fill="none" stroke="#000000"/>"##,
        num(mw),
        num(mh)
    );
    out.push_str("</g>\n");
}

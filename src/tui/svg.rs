//! A figure in the style of the paper's Figs. 14–32: the grid with black obstacles, S and
//! T as dots, the best path as a polyline, optional baseline paths (one `<polyline>` per
//! drawn path) and optional pheromone heat as cell fill opacity.
//!
//! Hand-written rather than through an SVG crate: the figure is a few rectangles, circles
//! and polylines, and writing them directly keeps the output byte-stable and the
//! dependency tree small.

use super::app::App;
use super::view::map::heat_levels;
use crate::grid::Pos;
use crate::search::Algo;
use std::fmt::Write;

/// Pixels per cell.
const CELL: usize = 20;

/// What the figure draws besides the grid.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Figure {
    pub heat: bool,
    pub best: bool,
    pub iteration_best: bool,
    pub baselines: Vec<Algo>,
}

/// Colours of the baselines' polylines, in [`Algo::ALL`] order.
const BASELINE_COLORS: [&str; 7] = [
    "#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#ff7f0e",
];

fn centre(p: Pos) -> (usize, usize) {
    (p.col * CELL + CELL / 2, p.row * CELL + CELL / 2)
}

fn polyline(out: &mut String, id: &str, points: &[Pos], color: &str, width: f64, dash: &str) {
    let pts: Vec<String> = points
        .iter()
        .map(|&p| {
            let (x, y) = centre(p);
            format!("{x},{y}")
        })
        .collect();
    let _ = writeln!(
        out,
        r#"<polyline id="{id}" points="{}" fill="none" stroke="{color}" stroke-width="{width}" stroke-linejoin="round"{dash}/>"#,
        pts.join(" ")
    );
}

/// The figure of the app's current state.
pub fn figure(app: &App, what: &Figure) -> String {
    let g = &app.map().grid;
    let (w, h) = (g.cols() * CELL, g.rows() * CELL);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(
        out,
        "<title>{} — {} {}×{}, seed {}</title>",
        xml_escape(app.preset_name()),
        xml_escape(app.map_name()),
        g.rows(),
        g.cols(),
        app.colony().seed()
    );
    let _ = writeln!(out, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    if what.heat {
        let levels = heat_levels(app);
        out.push_str("<g id=\"heat\" fill=\"#d62728\">\n");
        for (i, &l) in levels.iter().enumerate() {
            if l > 0 && g.is_free_index(i) {
                let p = g.pos(i);
                let _ = writeln!(
                    out,
                    r#"<rect x="{}" y="{}" width="{CELL}" height="{CELL}" fill-opacity="{:.3}"/>"#,
                    p.col * CELL,
                    p.row * CELL,
                    l as f64 / 8.0 * 0.8
                );
            }
        }
        out.push_str("</g>\n");
    }
    out.push_str("<g id=\"obstacles\" fill=\"black\">\n");
    for i in (0..g.len()).filter(|&i| !g.is_free_index(i)) {
        let p = g.pos(i);
        let _ = writeln!(
            out,
            r#"<rect x="{}" y="{}" width="{CELL}" height="{CELL}"/>"#,
            p.col * CELL,
            p.row * CELL
        );
    }
    out.push_str("</g>\n<g id=\"grid\" stroke=\"#bbbbbb\" stroke-width=\"0.5\">\n");
    for c in 0..=g.cols() {
        let _ = writeln!(
            out,
            r#"<line x1="{0}" y1="0" x2="{0}" y2="{h}"/>"#,
            c * CELL
        );
    }
    for r in 0..=g.rows() {
        let _ = writeln!(
            out,
            r#"<line x1="0" y1="{0}" x2="{w}" y2="{0}"/>"#,
            r * CELL
        );
    }
    out.push_str("</g>\n");
    for &a in &what.baselines {
        if let Some(r) = app.baseline(a).filter(|r| r.found) {
            let i = Algo::ALL.iter().position(|&b| b == a).unwrap_or(0);
            polyline(
                &mut out,
                &format!("baseline-{}", a.name()),
                &r.path,
                BASELINE_COLORS[i],
                2.0,
                r#" stroke-dasharray="6 3""#,
            );
        }
    }
    let c = app.colony();
    if let Some(b) = c.iteration_best().filter(|_| what.iteration_best) {
        polyline(
            &mut out,
            "iteration-best",
            &c.positions(&b.cells),
            "#17becf",
            2.0,
            "",
        );
    }
    if let Some(b) = c.best().filter(|_| what.best) {
        polyline(&mut out, "best", &c.positions(&b.cells), "#d62728", 3.0, "");
    }
    for (id, p, color) in [
        ("start", app.start(), "#2ca02c"),
        ("target", app.target(), "#d62728"),
    ] {
        let (x, y) = centre(p);
        let _ = writeln!(
            out,
            r#"<circle id="{id}" cx="{x}" cy="{y}" r="{}" fill="{color}" stroke="black"/>"#,
            CELL * 2 / 5
        );
    }
    out.push_str("</svg>\n");
    out
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

//! Plots of a sweep, like the paper's Figs. 7–11: three panels, (a) mean length, (b) mean
//! turns, (c) mean convergence iteration, each against the swept value.
//!
//! The terminal plot is drawn by hand as plain text rather than through ratatui's
//! `TestBackend`: it is the same on any terminal and in a file or a pipe, needs no escape
//! codes, is trivially snapshot-tested, and keeps `experiment` free of terminal crates
//! (STYLE: only `tui` knows about terminals).

use super::sweep::Sweep;

/// Height of one text panel in rows.
const ROWS: usize = 8;

/// The three series of a sweep: (title, one value per row, `None` where nothing was found).
pub fn series(s: &Sweep) -> [(&'static str, Vec<Option<f64>>); 3] {
    let col = |f: &dyn Fn(&super::stats::TrialStats) -> Option<f64>| {
        s.rows.iter().map(|r| f(&r.stats)).collect::<Vec<_>>()
    };
    [
        ("(a) mean path length", col(&|st| st.length.map(|l| l.mean))),
        ("(b) mean turns", col(&|st| st.turns_mean)),
        (
            "(c) mean convergence iteration",
            col(&|st| st.convergence.map(|c| c.mean)),
        ),
    ]
}

/// The y range of a series, widened when flat so the line sits in the middle.
fn y_range(values: &[Option<f64>]) -> Option<(f64, f64)> {
    let finite: Vec<f64> = values.iter().flatten().copied().collect();
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if finite.is_empty() {
        None
    } else if hi - lo < 1e-9 {
        Some((lo - 1.0, hi + 1.0))
    } else {
        Some((lo, hi))
    }
}

/// The sweep as three stacked text panels: a `●` per value, `·` joining neighbours,
/// y labels at the top, middle and bottom, the values along the x axis.
pub fn text_plot(s: &Sweep) -> String {
    let labels: Vec<String> = s.rows.iter().map(|r| r.value.to_string()).collect();
    let cell = labels
        .iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(1)
        .max(3)
        + 2;
    let width = cell * labels.len().max(1);
    let mut out = String::new();
    for (title, values) in series(s) {
        out += &format!("{title} vs {}\n", s.param);
        let Some((lo, hi)) = y_range(&values) else {
            out += "  (no run found a path)\n\n";
            continue;
        };
        let row_of = |v: f64| ((hi - v) / (hi - lo) * (ROWS - 1) as f64).round() as usize;
        let mut canvas = vec![vec![' '; width]; ROWS];
        let xs: Vec<usize> = (0..values.len()).map(|i| i * cell + cell / 2).collect();
        for i in 1..values.len() {
            if let (Some(a), Some(b)) = (values[i - 1], values[i]) {
                let (x0, x1) = (xs[i - 1], xs[i]);
                for (x, t) in (x0 + 1..x1).map(|x| (x, (x - x0) as f64 / (x1 - x0) as f64)) {
                    canvas[row_of(a + t * (b - a))][x] = '·';
                }
            }
        }
        for (x, v) in xs.iter().zip(&values) {
            if let Some(v) = v {
                canvas[row_of(*v)][*x] = '●';
            }
        }
        for (r, line) in canvas.iter().enumerate() {
            let label = match r {
                0 => format!("{hi:>9.2}"),
                r if r == ROWS - 1 => format!("{lo:>9.2}"),
                r if r == ROWS / 2 => format!("{:>9.2}", (hi + lo) / 2.0),
                _ => " ".repeat(9),
            };
            let text: String = line.iter().collect();
            out += &format!("{label} │{}\n", text.trim_end());
        }
        out += &format!("{} └{}\n", " ".repeat(9), "─".repeat(width));
        let axis: String = labels.iter().map(|l| format!("{l:^cell$}")).collect();
        out += &format!("{}  {}\n\n", " ".repeat(9), axis.trim_end());
    }
    out
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The sweep as an SVG line chart: three panels side by side (Fig. 7 a/b/c).
pub fn svg(s: &Sweep, title: &str) -> String {
    const PANEL_W: f64 = 300.0;
    const PANEL_H: f64 = 240.0;
    const LEFT: f64 = 55.0;
    const TOP: f64 = 50.0;
    const PLOT_W: f64 = PANEL_W - LEFT - 15.0;
    const PLOT_H: f64 = PANEL_H - 70.0;
    let width = 3.0 * PANEL_W;
    let height = TOP + PANEL_H;
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\" font-size=\"11\">\n\
<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n",
        width / 2.0,
        esc(title)
    );
    let xs: Vec<f64> = s.rows.iter().map(|r| r.value).collect();
    let (x_lo, x_hi) = match (xs.first(), xs.last()) {
        (Some(a), Some(b)) if (b - a).abs() > 0.0 => (a.min(*b), a.max(*b)),
        (Some(a), _) => (a - 1.0, a + 1.0),
        _ => (0.0, 1.0),
    };
    for (p, (name, values)) in series(s).iter().enumerate() {
        let ox = p as f64 * PANEL_W + LEFT;
        let oy = TOP + 20.0;
        let x_of = |x: f64| ox + (x - x_lo) / (x_hi - x_lo) * PLOT_W;
        out += &format!(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"12\">{}</text>\n",
            ox + PLOT_W / 2.0,
            TOP + 5.0,
            esc(name)
        );
        out += &format!(
            "<rect x=\"{ox}\" y=\"{oy}\" width=\"{PLOT_W}\" height=\"{PLOT_H}\" fill=\"none\" stroke=\"#888\"/>\n"
        );
        out += &format!(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
            ox + PLOT_W / 2.0,
            oy + PLOT_H + 32.0,
            esc(&s.param)
        );
        let step = (xs.len() / 10).max(1);
        for (i, x) in xs.iter().enumerate() {
            if i % step == 0 || i + 1 == xs.len() {
                out += &format!(
                    "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{x}</text>\n",
                    x_of(*x),
                    oy + PLOT_H + 15.0
                );
            }
        }
        let Some((lo, hi)) = y_range(values) else {
            out += &format!(
                "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">no path found</text>\n",
                ox + PLOT_W / 2.0,
                oy + PLOT_H / 2.0
            );
            continue;
        };
        let y_of = |v: f64| oy + (hi - v) / (hi - lo) * PLOT_H;
        for v in [lo, (lo + hi) / 2.0, hi] {
            out += &format!(
                "<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{v:.2}</text>\n",
                ox - 5.0,
                y_of(v) + 4.0
            );
        }
        let points: Vec<String> = xs
            .iter()
            .zip(values)
            .filter_map(|(x, v)| v.map(|v| format!("{:.1},{:.1}", x_of(*x), y_of(v))))
            .collect();
        out += &format!(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"#1f4e9c\" stroke-width=\"1.5\"/>\n",
            points.join(" ")
        );
        for pt in &points {
            if let Some((x, y)) = pt.split_once(',') {
                out += &format!("<circle cx=\"{x}\" cy=\"{y}\" r=\"3\" fill=\"#1f4e9c\"/>\n");
            }
        }
    }
    out += "</svg>\n";
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::Optimum;
    use crate::experiment::stats::{Spread, TrialStats};
    use crate::experiment::sweep::SweepRow;

    fn sweep_of(points: &[(f64, Option<f64>)]) -> Sweep {
        let rows = points
            .iter()
            .map(|&(value, mean)| SweepRow {
                value,
                config: Default::default(),
                stats: TrialStats {
                    runs: 2,
                    succeeded: if mean.is_some() { 2 } else { 0 },
                    length: mean.map(|m| Spread {
                        best: m,
                        mean: m,
                        std: 0.0,
                    }),
                    convergence: mean.map(|m| Spread {
                        best: m,
                        mean: m,
                        std: 0.0,
                    }),
                    turns_best: mean.map(|m| m as usize),
                    turns_mean: mean,
                    best_path_turns: mean.map(|m| m as usize),
                    success_rate: if mean.is_some() { 1.0 } else { 0.0 },
                    seconds_per_run: 0.0,
                },
            })
            .collect();
        Sweep {
            param: "a".into(),
            runs: 2,
            seed: 1,
            rows,
            optimum: Optimum {
                length: Some(1.0),
                turns: Some(0),
            },
            interrupted: false,
        }
    }

    #[test]
    fn text_plot_puts_extremes_on_the_top_and_bottom_rows() {
        let s = sweep_of(&[(1.0, Some(30.0)), (2.0, Some(31.0)), (3.0, Some(34.0))]);
        let text = text_plot(&s);
        let panel: Vec<&str> = text.lines().take(ROWS + 3).collect();
        assert!(panel[0].starts_with("(a) mean path length vs a"));
        assert!(panel[1].starts_with("    34.00 │"), "{text}");
        assert!(panel[1].contains('●'));
        assert!(panel[ROWS].starts_with("    30.00 │  ●"), "{text}");
        assert!(panel[ROWS + 2].contains('1') && panel[ROWS + 2].contains('3'));
        let none = text_plot(&sweep_of(&[(1.0, None)]));
        assert!(none.contains("no run found a path"));
    }

    #[test]
    fn svg_has_three_panels_and_a_point_per_value() {
        let s = sweep_of(&[(0.1, Some(30.0)), (0.2, None), (0.3, Some(32.0))]);
        let svg = svg(&s, "sweep of a <test>");
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(svg.matches("<polyline").count(), 3);
        assert_eq!(
            svg.matches("<circle").count(),
            6,
            "two found values × three panels"
        );
        assert!(svg.contains("&lt;test&gt;"));
    }
}

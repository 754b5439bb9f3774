//! Plots of a sweep, like the paper's Figs. 7–11: three panels, (a) mean length, (b) mean
//! turns, (c) mean convergence iteration, each against the swept value — as text for the
//! terminal, and as an SVG figure with error bars (drawn by [`crate::figure::chart`]).
//!
//! The terminal plot is drawn by hand as plain text rather than through ratatui's
//! `TestBackend`: it is the same on any terminal and in a file or a pipe, needs no escape
//! codes, is trivially snapshot-tested, and keeps `experiment` free of terminal crates
//! (STYLE: only `tui` knows about terminals).

use super::stats::TrialStats;
use super::sweep::Sweep;
use crate::figure::chart::{self, Chart, Panel, Point, Series, Spread};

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

/// The x axis label of a swept parameter: its symbol and unit (counts for M and K, none
/// for the others: every other parameter of Eqs. 2–13 is a pure number).
pub fn param_axis(name: &str) -> String {
    let symbol = crate::colony::registry::find(name).map_or(name, |p| p.symbol);
    let named = if symbol == name || symbol.is_empty() {
        name.to_string()
    } else {
        format!("{symbol} ({name})")
    };
    match name {
        "ants" => format!("{named}, ants per iteration"),
        "iterations" => format!("{named}, iterations"),
        _ => format!("{named}, dimensionless"),
    }
}

/// Figs. 7–11: three panels — (a) best length, (b) turns of the best path, (c) convergence
/// iteration — each a line per sweep (the same parameter on several maps, say) with ± one
/// population standard deviation as error bars.
pub fn sweeps_chart(title: &str, sweeps: &[(&str, &Sweep)]) -> Chart {
    let param = sweeps.first().map_or("value", |(_, s)| s.param.as_str());
    let runs = sweeps.first().map_or(0, |(_, s)| s.runs);
    type Pick = fn(&TrialStats) -> Option<(f64, Option<f64>)>;
    let panels: [(&str, &str, Pick); 3] = [
        ("(a) path length", "mean best length (cells)", |st| {
            st.length.map(|l| (l.mean, Some(l.std)))
        }),
        ("(b) turns", "mean turns of the best path", |st| {
            st.turns_mean.map(|m| (m, st.turns_std))
        }),
        ("(c) convergence", "mean convergence iteration", |st| {
            st.convergence.map(|c| (c.mean, Some(c.std)))
        }),
    ];
    Chart {
        title: title.to_string(),
        panels: panels
            .iter()
            .map(|(t, y, pick)| Panel {
                title: t.to_string(),
                x_label: param_axis(param),
                y_label: y.to_string(),
                spread: Spread::Bars,
                series: sweeps
                    .iter()
                    .map(|(name, s)| Series {
                        name: name.to_string(),
                        points: s
                            .rows
                            .iter()
                            .map(|r| {
                                pick(&r.stats).map(|(y, spread)| Point {
                                    x: r.value,
                                    y,
                                    spread,
                                })
                            })
                            .collect(),
                    })
                    .collect(),
            })
            .collect(),
        caption: Some(format!(
            "points: mean over the runs that found a path ({runs} runs per value, the same \
seeds for every value); error bars: ± 1 population standard deviation"
        )),
    }
}

/// The sweep as an SVG chart: three panels side by side (Fig. 7 a/b/c), one line.
pub fn svg(s: &Sweep, title: &str) -> String {
    chart::svg(&sweeps_chart(title, &[("mean ± std", s)]))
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
                        std: 1.0,
                    }),
                    convergence: mean.map(|m| Spread {
                        best: m,
                        mean: m,
                        std: 1.0,
                    }),
                    turns_best: mean.map(|m| m as usize),
                    turns_mean: mean,
                    turns_std: mean.map(|_| 0.5),
                    best_path_turns: mean.map(|m| m as usize),
                    success_rate: if mean.is_some() { 1.0 } else { 0.0 },
                    seconds_per_run: 0.0,
                    moves_per_run: 0.0,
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
        assert_eq!(
            svg.matches("<polyline").count(),
            6,
            "each panel's line breaks at the value where nothing was found"
        );
        assert_eq!(
            svg.matches("<circle").count(),
            6 + 1,
            "two found values × three panels, and the legend's marker"
        );
        assert_eq!(
            svg.matches("class=\"error-bar\"").count(),
            6,
            "an error bar at each found value"
        );
        assert!(svg.contains("a, dimensionless"), "the x axis says its unit");
        assert!(svg.contains("&lt;test&gt;"));
    }
}

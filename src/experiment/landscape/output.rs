//! A landscape as a table, CSV, JSON and one heat map per metric ([`crate::figure::heatmap`]).

use super::{Cell, CellMetrics, Landscape, Metric};
use crate::experiment::output::{config_json, stats_json};
use crate::experiment::stats::Spread;
use crate::experiment::table::{Table, num, percent};
use crate::figure::heatmap::{Better, HeatMap, HeatPanel, Shade};
use serde_json::{Value, json};

fn spread_json(s: Option<Spread>) -> Value {
    match s {
        Some(s) => json!({"best": s.best, "mean": s.mean, "std": s.std}),
        None => json!({"best": null, "mean": null, "std": null}),
    }
}

/// The three objectives and convergence of a cell (SPEC 7): success, gap, turns, cost.
pub fn metrics_json(m: &CellMetrics) -> Value {
    json!({
        "runs": m.runs,
        "succeeded": m.succeeded,
        "success_rate": m.success_rate,
        "gap_percent": spread_json(m.gap),
        "turns": spread_json(m.turns),
        "convergence": spread_json(m.convergence),
        "moves": spread_json(m.cost),
        "seconds_per_run": m.seconds_per_run,
    })
}

/// Where on the grid a cell lies, as JSON: the index on each axis.
fn at_json(l: &Landscape, cell: Option<usize>) -> Value {
    cell.map_or(Value::Null, |c| json!(l.cells[c].at))
}

/// `sweep --json` of a landscape: the axes, the maps, one object per cell with its values,
/// every map's `trials`-like numbers (and gap and moves) and the pooled metrics, the base's
/// cell and the best cell per metric.
pub fn landscape_json(l: &Landscape) -> Value {
    let axes: Vec<Value> = l
        .axes
        .iter()
        .zip(&l.base_values)
        .map(|(a, base)| json!({"param": a.name(), "values": a.values, "base": base}))
        .collect();
    let cells: Vec<Value> = l.cells.iter().map(|c| cell_json(l, c)).collect();
    let best: serde_json::Map<String, Value> = Metric::ALL
        .iter()
        .map(|&m| (m.name().to_string(), at_json(l, l.best(m, None))))
        .collect();
    json!({
        "axes": axes,
        "runs": l.runs,
        "seed": l.seed,
        "seeds": crate::experiment::seeds(l.seed, l.runs).collect::<Vec<_>>(),
        "maps": l.maps,
        "interrupted": l.interrupted,
        "base_cell": at_json(l, l.base_cell),
        "best": best,
        "cells": cells,
    })
}

fn cell_json(l: &Landscape, c: &Cell) -> Value {
    let mut v = json!({});
    for (a, value) in l.axes.iter().zip(&c.values) {
        v[a.name()] = json!(value);
    }
    v["at"] = json!(c.at);
    v["forbidden"] = json!(c.forbidden);
    if let Some(config) = &c.config {
        v["preset"] = config_json(config);
    }
    v["all"] = metrics_json(&c.all);
    v["maps"] = c
        .maps
        .iter()
        .zip(&l.maps)
        .map(|(m, name)| {
            let mut s = stats_json(&m.stats, &m.optimum);
            s["map"] = json!(name);
            s["optimum"] = json!({"length": m.optimum.length, "turns": m.optimum.turns});
            s["gap_percent"] = spread_json(m.metrics.gap);
            s["turns"]["std"] = json!(m.metrics.turns.map(|t| t.std));
            s["moves"] = spread_json(m.metrics.cost);
            s
        })
        .collect();
    v
}

/// One CSV row per cell and map (and per cell for every map pooled, `map` = `all`, when
/// there are several): the axes' values, then the metrics; a forbidden cell's row says so.
/// `clock`: with the wall-clock seconds per run (a report leaves them out, to stay the same
/// bytes on every machine).
pub fn landscape_csv(l: &Landscape, clock: bool) -> String {
    let mut out: String = l.axes.iter().map(|a| format!("{},", a.name())).collect();
    out += "map,runs,succeeded,success_rate,gap_mean,gap_std,turns_mean,turns_std,\
convergence_mean,convergence_std,moves_mean,moves_std,";
    out += if clock {
        "seconds_per_run,note\n"
    } else {
        "note\n"
    };
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    let row = |c: &Cell, map: &str, m: Option<&CellMetrics>| {
        let mut cells: Vec<String> = c.values.iter().map(|v| v.to_string()).collect();
        cells.push(map.to_string());
        match m {
            Some(m) => cells.extend([
                m.runs.to_string(),
                m.succeeded.to_string(),
                m.success_rate.to_string(),
                opt(m.gap.map(|s| s.mean)),
                opt(m.gap.map(|s| s.std)),
                opt(m.turns.map(|s| s.mean)),
                opt(m.turns.map(|s| s.std)),
                opt(m.convergence.map(|s| s.mean)),
                opt(m.convergence.map(|s| s.std)),
                opt(m.cost.map(|s| s.mean)),
                opt(m.cost.map(|s| s.std)),
            ]),
            None => cells.extend(std::iter::repeat_n(String::new(), 11)),
        }
        if clock {
            cells.push(m.map_or(String::new(), |m| m.seconds_per_run.to_string()));
        }
        cells.push(match m {
            Some(_) => String::new(),
            None => c.forbidden.clone().unwrap_or_default(),
        });
        csv_line(&cells)
    };
    for c in &l.cells {
        for (i, name) in l.maps.iter().enumerate() {
            out += &row(c, name, c.maps.get(i).map(|m| &m.metrics));
        }
        if l.maps.len() > 1 {
            out += &row(c, "all", c.config.as_ref().map(|_| &c.all));
        }
    }
    out
}

/// A CSV line; a field with a comma or a quote is quoted.
fn csv_line(cells: &[String]) -> String {
    let quoted: Vec<String> = cells
        .iter()
        .map(|c| {
            if c.contains([',', '"', '\n']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c.clone()
            }
        })
        .collect();
    quoted.join(",") + "\n"
}

fn mean_std(s: Option<Spread>, digits: usize) -> String {
    match s {
        Some(s) => format!("{:.digits$} ± {:.digits$}", s.mean, s.std),
        None => "-".into(),
    }
}

/// The landscape for the terminal: one row per cell (every map pooled), then a grid of the
/// mean gap per map with the best cell (`*`) and the base's (`[ ]`) marked.
pub fn landscape_table(what: &str, l: &Landscape) -> String {
    let mut header: Vec<&str> = l.axes.iter().map(|a| a.name()).collect();
    header.extend([
        "success",
        "gap % ± std",
        "turns ± std",
        "convergence ± std",
        "moves/run ± std",
        "time/run",
    ]);
    let mut table = Table::new(&header, l.axes.len());
    for c in &l.cells {
        let mut row: Vec<String> = c.values.iter().map(|v| v.to_string()).collect();
        match &c.forbidden {
            Some(why) => {
                row.push(why.clone());
                row.extend(std::iter::repeat_n(String::new(), 5));
            }
            None => {
                let m = &c.all;
                row.extend([
                    percent(m.success_rate),
                    mean_std(m.gap, 2),
                    mean_std(m.turns, 2),
                    mean_std(m.convergence, 1),
                    mean_std(m.cost, 0),
                    format!("{:.1} ms", m.seconds_per_run * 1e3),
                ]);
            }
        }
        table.push(row);
    }
    let names: Vec<&str> = l.axes.iter().map(|a| a.name()).collect();
    let mut out = format!(
        "landscape of {}: {what}, {} runs per cell and map (seeds {}..)\n",
        names.join(" × "),
        l.runs,
        l.seed
    );
    if l.maps.len() > 1 {
        out += &format!(
            "maps: {}; the rows pool every map (gap: each path against its own map's A*)\n",
            l.maps.join(", ")
        );
    }
    out += &table.render();
    for (m, name) in l.maps.iter().enumerate() {
        out += &format!("\nmean gap % above A* on {name}:\n");
        out += &grid_text(l, Metric::Gap, Some(m));
    }
    if l.maps.len() > 1 {
        out += "\nmean gap % above A*, every map pooled:\n";
        out += &grid_text(l, Metric::Gap, None);
    }
    out += &marks_line(l);
    if l.interrupted {
        out += "stopped early: cells with fewer runs are incomplete\n";
    }
    for a in l.idle_axes() {
        out += &format!(
            "note: {} does nothing here: it matters only when {} holds, which no cell has\n",
            a.name(),
            a.param
                .condition
                .map_or(String::new(), |c| format!("{} = {}", c.param, c.equals))
        );
    }
    out
}

/// The base's values on the axes: `a = 1, rho = 0.2`.
fn base_text(l: &Landscape) -> String {
    let parts: Vec<String> = l
        .axes
        .iter()
        .zip(&l.base_values)
        .map(|(a, v)| format!("{} = {v}", a.name()))
        .collect();
    parts.join(", ")
}

/// `*` best, `[ ]` the base, explained, and where the base is when not on the grid.
fn marks_line(l: &Landscape) -> String {
    let base = base_text(l);
    let mut out = String::from("* best cell (highest success rate, then lowest mean gap)");
    match l.base_cell {
        Some(_) => out += &format!("; [ ] the base preset ({})\n", base),
        None => out += &format!("; the base preset ({}) is not on the grid\n", base),
    }
    out
}

/// A metric over the grid as text: the second axis down (its last value on top), the
/// first across; one row for a one-axis landscape.
fn grid_text(l: &Landscape, metric: Metric, map: Option<usize>) -> String {
    let sizes = l.sizes();
    let (nx, ny) = (sizes[0], sizes.get(1).copied().unwrap_or(1));
    let best = l.best(metric, map);
    let label = |c: usize| {
        let cell = &l.cells[c];
        let text = match l.metrics(cell, map) {
            None => "forbidden".to_string(),
            Some(m) => num(metric.of(m), 2),
        };
        let text = if Some(c) == best {
            format!("{text}*")
        } else {
            text
        };
        if Some(c) == l.base_cell {
            format!("[{text}]")
        } else {
            text
        }
    };
    let mut table_header = vec![String::new()];
    table_header.extend(l.axes[0].values.iter().map(|v| v.to_string()));
    let header_refs: Vec<&str> = table_header.iter().map(String::as_str).collect();
    let mut t = Table::new(&header_refs, 1);
    for j in (0..ny).rev() {
        let mut row = vec![match l.axes.get(1) {
            Some(a) => format!("{} = {}", a.name(), a.values[j]),
            None => l.axes[0].name().to_string(),
        }];
        row.extend((0..nx).map(|i| label(i * ny + j)));
        t.push(row);
    }
    t.render()
}

/// One heat map of `metric`: a panel per map, and one for every map pooled when there are
/// several; each with its colour bar, the best cell starred and the base's cell outlined.
pub fn heatmap(l: &Landscape, metric: Metric, title: &str) -> HeatMap {
    let sizes = l.sizes();
    let (nx, ny) = (sizes[0], sizes.get(1).copied().unwrap_or(1));
    let mut views: Vec<(String, Option<usize>)> = l
        .maps
        .iter()
        .enumerate()
        .map(|(i, n)| (n.clone(), Some(i)))
        .collect();
    if l.maps.len() > 1 {
        views.push(("every map pooled".into(), None));
    }
    let position = |c: usize| (c % ny, c / ny);
    let panels = views
        .into_iter()
        .map(|(name, map)| {
            let cells: Vec<Vec<Shade>> = (0..ny)
                .map(|j| {
                    (0..nx)
                        .map(|i| {
                            let cell = &l.cells[i * ny + j];
                            match l.metrics(cell, map) {
                                None => Shade::Missing("forbidden".into()),
                                Some(m) if m.runs == 0 => Shade::Blank,
                                Some(m) => metric
                                    .of(m)
                                    .map_or(Shade::Missing("no path".into()), Shade::Value),
                            }
                        })
                        .collect()
                })
                .collect();
            HeatPanel {
                title: name,
                x_label: l.axes[0].label(),
                y_label: l.axes.get(1).map_or(String::new(), |a| a.label()),
                columns: l.axes[0].values.iter().map(|v| v.to_string()).collect(),
                rows: match l.axes.get(1) {
                    Some(a) => a.values.iter().map(|v| v.to_string()).collect(),
                    None => vec![String::new()],
                },
                cells,
                scale_label: metric.label().to_string(),
                better: if metric.higher_is_better() {
                    Better::Higher
                } else {
                    Better::Lower
                },
                range: (metric == Metric::Success).then_some((0.0, 100.0)),
                best: l.best(metric, map).map(position),
                outlined: l.base_cell.map(position),
                digits: match metric {
                    Metric::Cost => 0,
                    Metric::Success | Metric::Convergence => 0,
                    _ => 1,
                },
            }
        })
        .collect();
    let base = base_text(l);
    HeatMap {
        title: title.to_string(),
        panels,
        per_row: 2,
        best_label: match metric {
            Metric::Success => "best: highest success rate, then lowest gap".into(),
            m => format!(
                "best: highest success rate, then {} {}",
                if m.higher_is_better() {
                    "highest"
                } else {
                    "lowest"
                },
                m.name()
            ),
        },
        outline_label: format!("base preset ({})", base),
        caption: Some(format!(
            "each cell: {} ({} runs per cell and map, the same seeds {}.. in every cell){}{}",
            match metric {
                Metric::Success => "the share of runs that found a path",
                Metric::Cost => "the mean over every run",
                _ => "the mean over the runs that found a path",
            },
            l.runs,
            l.seed,
            if l.base_cell.is_none() {
                format!("; the base preset ({}) is not on the grid", base)
            } else {
                String::new()
            },
            if l.interrupted {
                "; stopped early: some cells have fewer runs"
            } else {
                ""
            }
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::Control;
    use crate::experiment::landscape::{Axis, LandscapeSpec, landscape};
    use crate::experiment::testing::{paper20, small};

    fn grid() -> Landscape {
        let spec = LandscapeSpec {
            axes: vec![
                Axis::parse("w_hmax=0.5,0.9").unwrap(),
                Axis::parse("w_hmin=0.2,0.7").unwrap(),
            ],
            runs: 2,
            seed: 3,
        };
        landscape(&[paper20()], &small("msaaco"), &spec, Control::none()).unwrap()
    }

    #[test]
    fn csv_json_and_table_have_every_cell() {
        let l = grid();
        let csv = landscape_csv(&l, true);
        assert_eq!(csv.lines().count(), 1 + 4);
        let width = |line: &str| line.split(',').count();
        assert!(
            csv.lines()
                .all(|r| width(r) == width(csv.lines().next().unwrap()))
        );
        let timeless = landscape_csv(&l, false);
        // The same rows, one column fewer: 2 axes, map, 11 numbers, the note.
        assert!(!timeless.contains("seconds") && timeless.lines().all(|r| width(r) == 15));
        assert!(csv.starts_with("w_hmax,w_hmin,map,runs,"));
        assert!(
            csv.lines()
                .any(|r| r.starts_with("0.5,0.7,") && r.ends_with("forbidden: w_hmin > w_hmax"))
        );
        let v = landscape_json(&l);
        assert_eq!(v["cells"].as_array().unwrap().len(), 4);
        assert_eq!(v["base_cell"], json!([1, 0]));
        assert_eq!(v["cells"][2]["w_hmax"], 0.9);
        assert_eq!(v["cells"][2]["maps"][0]["runs"], 2);
        let text = landscape_table("paper20", &l);
        assert!(text.contains("forbidden: w_hmin > w_hmax"), "{text}");
        assert!(text.contains("w_hmin = 0.7"), "{text}");
        assert!(text.contains('['), "the base cell is marked: {text}");
    }

    #[test]
    fn a_heat_map_panel_per_map_has_the_grid_the_right_way_up() {
        let l = grid();
        let h = heatmap(&l, Metric::Gap, "t");
        assert_eq!(h.panels.len(), 1);
        let p = &h.panels[0];
        assert_eq!(
            p.outlined,
            Some((0, 1)),
            "w_hmin 0.2 is the bottom row, w_hmax 0.9 the right column"
        );
        assert_eq!(p.cells[1][0], Shade::Missing("forbidden".into()));
        assert_eq!(
            (p.x_label.as_str(), p.y_label.as_str()),
            ("w_hmax", "w_hmin")
        );
    }
}

//! A race analysis as text, JSON and the figures irace users look at (iraceplot):
//! parameter importance as bars, parallel coordinates of each race's elites, the sampling
//! frequency of every parameter per race, the candidates × (round, map) results, and box
//! plots of the final elites per map.

use super::{RaceAnalysis, Raced};
use crate::colony::registry::{Domain, ParamSpec, Scale, Value};
use crate::experiment::table::{Table, num, percent};
use crate::figure::bars::{Bar, Bars};
use crate::figure::boxplot::{BoxPanel, BoxPlot, BoxSeries};
use crate::figure::heatmap::{Better, HeatMap, HeatPanel, Shade};
use crate::figure::parallel::{Coord, PAxis, PLine, PValue, Parallel};
use serde_json::{Value as Json, json};

/// Bins of a number's domain in the sampling-frequency figure.
const BINS: usize = 10;

fn bar(share: f64) -> String {
    "█".repeat((share * 30.0).round() as usize)
}

/// The terminal report: state, importance, the races, the final elites per map.
pub fn race_text(a: &RaceAnalysis) -> String {
    let mut out = format!(
        "race file {}: {} — {} candidates with runs, {} runs, {} race(s) ended{}\n",
        a.file,
        if a.finished {
            "finished"
        } else {
            "interrupted"
        },
        a.candidates.len(),
        a.runs,
        a.races.iter().filter(|r| !r.post_selection).count(),
        if a.races.iter().any(|r| r.post_selection) {
            " + post-selection"
        } else {
            ""
        }
    );
    out += &format!("maps: {}\n", a.maps.join(", "));
    let top = a.top_ids();
    out += &format!(
        "\nimportance for reaching the top {:.0} % ({} of {} candidates; PED-ANOVA):\n",
        super::TOP_QUANTILE * 100.0,
        top.len(),
        a.candidates.len()
    );
    let mut t = Table::new(&["parameter", "share", "divergence", "active in", ""], 1);
    for i in &a.importance {
        t.push(vec![
            i.param.name.to_string(),
            format!("{:.3}", i.share),
            format!("{:.4}", i.divergence),
            format!("{} ({} top)", i.active, i.top_active),
            bar(i.share),
        ]);
    }
    out += &t.render();
    out += "share: of the summed divergences; active in: candidates where the parameter acts \
(its switch on), the only ones it is counted in\n";
    out += "\nraces:\n";
    for r in &a.races {
        let name = if r.post_selection {
            "post-selection".to_string()
        } else {
            format!("race {}", r.race)
        };
        out += &format!(
            "  {name}: {} entrants ({} new), elites {}\n",
            r.entrants.len(),
            a.newcomers(r.race).len(),
            ids(&r.elites)
        );
    }
    if let Some(&next) = a
        .race_numbers()
        .iter()
        .find(|&&n| a.races.iter().all(|r| r.race != n))
    {
        out += &format!(
            "  race {next}: under way when the file ends, {} new candidates\n",
            a.newcomers(next).len()
        );
    }
    let (elites, winner, how) = a.final_elites();
    out += &format!(
        "\nfinal elites ({how}){}:\n",
        winner.map_or(String::new(), |w| format!(", winner #{w}"))
    );
    let mut header = vec!["candidate".to_string(), "race".into(), "runs".into()];
    for m in &a.maps {
        header.push(format!("{} success", short_name(m)));
        header.push("% above best".into());
    }
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Table::new(&refs, 1);
    for id in &elites {
        let Some(c) = a.candidate(*id) else { continue };
        let mut row = vec![
            format!("#{id}"),
            c.race.to_string(),
            c.runs.len().to_string(),
        ];
        for m in 0..a.maps.len() {
            let (found, excess) = per_map(a, c, m);
            let runs = c.runs.keys().filter(|k| k.1 == m).count();
            row.push(if runs == 0 {
                "-".into()
            } else {
                percent(found.len() as f64 / runs as f64)
            });
            row.push(num(mean(&excess), 2));
        }
        t.push(row);
    }
    out += &t.render();
    out += &format!(
        "% above best: mean length of the found paths above the shortest any candidate found \
on that map ({})\n",
        a.best_known
            .iter()
            .zip(&a.maps)
            .map(|(b, m)| format!("{m} {}", num(*b, 4)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    out
}

fn ids(v: &[usize]) -> String {
    let s: Vec<String> = v.iter().map(|i| format!("#{i}")).collect();
    if s.is_empty() {
        "none".into()
    } else {
        s.join(", ")
    }
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// A candidate's found runs on map `m` and their excess over the best known.
fn per_map(a: &RaceAnalysis, c: &Raced, m: usize) -> (Vec<usize>, Vec<f64>) {
    let mut found = Vec::new();
    let mut excess = Vec::new();
    for (&(round, map), o) in &c.runs {
        if map == m
            && let Some(e) = a.excess(o, map)
        {
            found.push(round);
            excess.push(e);
        }
    }
    (found, excess)
}

/// The `n` most important parameters in one line (what `tune` prints at its end).
pub fn top_params_text(a: &RaceAnalysis, n: usize) -> String {
    let parts: Vec<String> = a
        .importance
        .iter()
        .take(n)
        .map(|i| format!("{} {:.2}", i.param.name, i.share))
        .collect();
    format!(
        "parameters that mattered most for the top {:.0} % of the {} candidates (PED-ANOVA \
share): {}; `antlab race {}` shows more\n",
        super::TOP_QUANTILE * 100.0,
        a.candidates.len(),
        parts.join(", "),
        a.file
    )
}

/// The `n` most important parameters as JSON.
pub fn importance_json(a: &RaceAnalysis, n: usize) -> Json {
    a.importance
        .iter()
        .take(n)
        .map(|i| {
            json!({
                "param": i.param.name,
                "share": i.share,
                "divergence": i.divergence,
                "active": i.active,
                "top_active": i.top_active,
            })
        })
        .collect()
}

/// `antlab race --json`.
pub fn race_json(a: &RaceAnalysis) -> Json {
    let (elites, winner, how) = a.final_elites();
    let candidate_json = |c: &Raced| {
        let values: serde_json::Map<String, Json> = a
            .params
            .iter()
            .map(|p| {
                let v = if p.is_active(&c.config) {
                    json!(p.get(&c.config))
                } else {
                    Json::Null
                };
                (p.name.to_string(), v)
            })
            .collect();
        json!({
            "id": c.id,
            "race": c.race,
            "runs": c.score.runs,
            "success_rate": c.score.success_rate,
            "excess_percent": finite(c.score.excess),
            "turns": finite(c.score.turns),
            "convergence": finite(c.score.convergence),
            "values": values,
        })
    };
    json!({
        "file": a.file,
        "finished": a.finished,
        "maps": a.maps,
        "params": a.params.iter().map(|p| p.name).collect::<Vec<_>>(),
        "seed": a.seed,
        "candidates": a.candidates.len(),
        "runs": a.runs,
        "best_known": a.best_known,
        "top": {"quantile": super::TOP_QUANTILE, "ids": a.top_ids()},
        "importance": importance_json(a, a.importance.len()),
        "races": a.races.iter().map(|r| json!({
            "race": r.race,
            "post_selection": r.post_selection,
            "entrants": r.entrants,
            "new": a.newcomers(r.race).iter().map(|c| c.id).collect::<Vec<_>>(),
            "survivors": r.survivors,
            "elites": r.elites,
        })).collect::<Vec<_>>(),
        "final_elites": {
            "how": how,
            "winner": winner,
            "candidates": elites.iter().filter_map(|&id| a.candidate(id)).map(candidate_json).collect::<Vec<_>>(),
        },
        "ranking": ranked(a).iter().map(|c| candidate_json(c)).collect::<Vec<_>>(),
    })
}

fn finite(v: f64) -> Json {
    if v.is_finite() { json!(v) } else { Json::Null }
}

/// The candidates best first by score.
fn ranked(a: &RaceAnalysis) -> Vec<&Raced> {
    let mut v: Vec<&Raced> = a.candidates.iter().collect();
    v.sort_by(|x, y| x.score.compare(&y.score).then(x.id.cmp(&y.id)));
    v
}

/// The importance bar chart.
pub fn importance_svg(a: &RaceAnalysis) -> String {
    crate::figure::bars::svg(&Bars {
        title: format!(
            "Which parameters matter for the top {:.0} % ({} candidates)",
            super::TOP_QUANTILE * 100.0,
            a.candidates.len()
        ),
        x_label: "importance (PED-ANOVA share of the summed divergences)".into(),
        bars: a
            .importance
            .iter()
            .map(|i| Bar {
                label: i.param.name.to_string(),
                value: i.share,
                note: if i.active < a.candidates.len() {
                    format!("active in {} of {}", i.active, a.candidates.len())
                } else {
                    String::new()
                },
            })
            .collect(),
        digits: 3,
        caption: Some(format!(
            "{}: the Pearson divergence between a parameter's values among the top {} \
candidates (success rate, then length above the best known per map) and among all; a \
parameter under a switch is counted only where the switch is on",
            a.file,
            a.top_ids().len()
        )),
    })
}

/// A parameter's axis in the parallel-coordinates figure (its tuning domain).
fn coord(p: &ParamSpec) -> Coord {
    match p.domain() {
        Some(Domain::Numeric { lo, hi, scale, .. }) => Coord::Numeric {
            lo,
            hi,
            log: scale == Scale::Log,
        },
        Some(Domain::Categorical(c)) => {
            Coord::Categorical(c.iter().map(|v| v.to_string()).collect())
        }
        None => Coord::Categorical(vec![]),
    }
}

fn pvalue(p: &ParamSpec, c: &crate::colony::Config) -> PValue {
    if !p.is_active(c) {
        return PValue::Off;
    }
    let v = p.get(c);
    match (p.domain(), v) {
        (Some(Domain::Categorical(choices)), _) => choices
            .iter()
            .position(|x| *x == v)
            .map_or(PValue::Off, PValue::Choice),
        (_, Value::Int(_) | Value::Float(_)) => PValue::Number(v.as_f64().unwrap_or(0.0)),
        _ => PValue::Off,
    }
}

/// Parallel coordinates of the elites of each race that ended (one style per race), the
/// winner drawn bold.
pub fn parallel_svg(a: &RaceAnalysis) -> String {
    let (_, winner, _) = a.final_elites();
    let races: Vec<&super::RaceEnd> = a.races.iter().filter(|r| !r.post_selection).collect();
    let mut lines = Vec::new();
    for (g, r) in races.iter().enumerate() {
        for id in &r.elites {
            if let Some(c) = a.candidate(*id) {
                lines.push(PLine {
                    values: a.params.iter().map(|p| pvalue(p, &c.config)).collect(),
                    group: g,
                    bold: Some(*id) == winner && g + 1 == races.len(),
                });
            }
        }
    }
    crate::figure::parallel::svg(&Parallel {
        title: format!("The elites of each race ({})", a.file),
        axes: a
            .params
            .iter()
            .map(|p| PAxis {
                name: p.name.to_string(),
                coord: coord(p),
            })
            .collect(),
        lines,
        groups: races.iter().map(|r| format!("race {}", r.race)).collect(),
        caption: Some(format!(
            "each line: one elite through its values (the tuning ranges; \"off\": the \
parameter does not act, its switch is off){}",
            winner.map_or(String::new(), |w| format!("; bold: the winner #{w}"))
        )),
    })
}

/// Which bin of `p`'s domain `v` falls in, and the bins' labels.
fn bins(p: &ParamSpec) -> Vec<String> {
    match p.domain() {
        Some(Domain::Categorical(c)) => c.iter().map(|v| v.to_string()).collect(),
        Some(Domain::Numeric { lo, hi, scale, .. }) => (0..BINS)
            .map(|i| {
                let at = |t: f64| match scale {
                    Scale::Linear => lo + t * (hi - lo),
                    Scale::Log => (lo.ln() + t * (hi.ln() - lo.ln())).exp(),
                };
                let mid = at((i as f64 + 0.5) / BINS as f64);
                format!("{:.3}", mid)
                    .trim_end_matches('0')
                    .trim_end_matches('.')
                    .to_string()
            })
            .collect(),
        None => vec![],
    }
}

fn bin_of(p: &ParamSpec, v: Value) -> Option<usize> {
    match p.domain()? {
        Domain::Categorical(c) => c.iter().position(|x| *x == v),
        Domain::Numeric { lo, hi, scale, .. } => {
            let x = v.as_f64()?;
            let t = match scale {
                Scale::Linear => (x - lo) / (hi - lo),
                Scale::Log => (x.ln() - lo.ln()) / (hi.ln() - lo.ln()),
            };
            Some(((t * BINS as f64).floor().max(0.0) as usize).min(BINS - 1))
        }
    }
}

/// The sampling frequency of every parameter per race: one panel per parameter, a row
/// per race, the share of that race's new candidates (where the parameter acts) per bin.
pub fn sampling_svg(a: &RaceAnalysis) -> String {
    let races = a.race_numbers();
    let panels = a
        .params
        .iter()
        .map(|p| {
            let cols = bins(p);
            let cells: Vec<Vec<Shade>> = races
                .iter()
                .map(|&r| {
                    let active: Vec<&Raced> = a
                        .newcomers(r)
                        .into_iter()
                        .filter(|c| p.is_active(&c.config))
                        .collect();
                    let mut counts = vec![0usize; cols.len()];
                    for c in &active {
                        if let Some(b) = bin_of(p, p.get(&c.config)) {
                            counts[b] += 1;
                        }
                    }
                    counts
                        .iter()
                        .map(|&n| {
                            if active.is_empty() {
                                Shade::Missing("off".into())
                            } else {
                                Shade::Value(n as f64 / active.len() as f64 * 100.0)
                            }
                        })
                        .collect()
                })
                .collect();
            HeatPanel {
                title: p.name.to_string(),
                x_label: match p.domain() {
                    Some(Domain::Numeric { .. }) => format!("{} (bin centre)", p.name),
                    _ => p.name.to_string(),
                },
                y_label: "race".into(),
                columns: cols,
                rows: races.iter().map(|r| r.to_string()).collect(),
                cells,
                scale_label: "% of the race's new candidates".into(),
                better: Better::Neither,
                range: Some((0.0, 100.0)),
                best: None,
                outlined: None,
                digits: 0,
            }
        })
        .collect();
    crate::figure::heatmap::svg(&HeatMap {
        title: format!("Sampling frequency per parameter and race ({})", a.file),
        panels,
        per_row: 3,
        best_label: String::new(),
        outline_label: String::new(),
        caption: Some(
            "each row: the candidates a race drew (race 1: the base, the initial presets and \
uniform draws; later races: drawn around the elites), counted where the parameter acts"
                .into(),
        ),
    })
}

/// Candidates × (round, map): each run's length above the best known on its map.
pub fn experiments_svg(a: &RaceAnalysis) -> String {
    let mut instances: Vec<(usize, usize)> = a
        .candidates
        .iter()
        .flat_map(|c| c.runs.keys().copied())
        .collect();
    instances.sort_unstable();
    instances.dedup();
    // Candidate 0 (the base) on top.
    let rows: Vec<&Raced> = a.candidates.iter().rev().collect();
    let cells = rows
        .iter()
        .map(|c| {
            instances
                .iter()
                .map(|&(r, m)| match c.runs.get(&(r, m)) {
                    None => Shade::Blank,
                    Some(o) => a
                        .excess(o, m)
                        .map_or(Shade::Missing("✗".into()), Shade::Value),
                })
                .collect()
        })
        .collect();
    let short: Vec<String> = a.maps.iter().map(|m| short_name(m)).collect();
    crate::figure::heatmap::svg(&HeatMap {
        title: format!("Every run of the race ({})", a.file),
        panels: vec![HeatPanel {
            title: format!("{} candidates × {} instances", rows.len(), instances.len()),
            x_label: "instance (colony seed · map)".into(),
            y_label: "candidate".into(),
            columns: instances
                .iter()
                .map(|&(r, m)| format!("{}·{}", a.seed.wrapping_add(r as u64), short[m]))
                .collect(),
            rows: rows.iter().map(|c| format!("#{}", c.id)).collect(),
            cells,
            scale_label: "length above the best known (%)".into(),
            better: Better::Lower,
            range: None,
            best: None,
            outlined: None,
            digits: 1,
        }],
        per_row: 1,
        best_label: String::new(),
        outline_label: String::new(),
        caption: Some(
            "white: not run (dropped before, or the race ended); hatched: no path (as the race \
judged it); rows: candidates in the order they were created, the base on top"
                .into(),
        ),
    })
}

/// The file stem of a map's name (`maps/paper30.txt` → `paper30`).
fn short_name(name: &str) -> String {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    base.split('.').next().unwrap_or(base).to_string()
}

/// Box plots of the final elites' runs per map.
pub fn elites_svg(a: &RaceAnalysis) -> String {
    let (elites, winner, how) = a.final_elites();
    let panels = a
        .maps
        .iter()
        .enumerate()
        .map(|(m, name)| BoxPanel {
            title: short_name(name),
            boxes: elites
                .iter()
                .filter_map(|&id| a.candidate(id))
                .map(|c| {
                    let (_, excess) = per_map(a, c, m);
                    let runs = c.runs.keys().filter(|k| k.1 == m).count();
                    BoxSeries {
                        label: format!("#{}", c.id),
                        missing: runs - excess.len(),
                        values: excess,
                        bold: Some(c.id) == winner,
                    }
                })
                .collect(),
        })
        .collect();
    crate::figure::boxplot::svg(&BoxPlot {
        title: format!("The final elites on each map ({})", a.file),
        y_label: "length above the best known (%)".into(),
        panels,
        caption: Some(format!(
            "{how}; each box: the candidate's race runs on that map{}",
            winner.map_or(String::new(), |w| format!("; orange: the winner #{w}"))
        )),
    })
}

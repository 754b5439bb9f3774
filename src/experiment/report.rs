//! The paper's experiment section regenerated for some maps (`antlab report`): per map the
//! Table 2/4 comparison (baselines, the colony presets, paired tests against a reference),
//! the convergence curves (Figs. 15, 18) and the best paths on the map (Figs. 14, 16, 17);
//! then section 3.6's sensitivity study (Figs. 7–11) on every map. [`Report::files`] gives
//! every file of the report: `index.md`, SVG figures and the CSV/JSON behind each of them.
//!
//! Reproducible: the same inputs give the same bytes on 1 thread or 64 — the runs are
//! deterministic and the files hold no clock reading; wall-clock times go to
//! [`Report::timing`] (`timing.json`) only. A report stopped early is still a valid
//! report: it says which runs are missing.

use super::compare::{Comparison, Contender, compare_with};
use super::landscape::output::{heatmap, landscape_csv};
use super::landscape::{self, Axis, Landscape, LandscapeSpec, Metric as Metric3};
use super::output::{config_json, map_json};
use super::paired::Metric;
use super::stats::{TrialStats, spread};
use super::sweep::{Sweep, SweepRow, SweepSpec};
use super::{Arm, ExperimentError, Keep, Optimum, Problem, RunOutcome, Runner};
use crate::colony::registry::{self, Value};
use crate::colony::{Colony, Config};
use crate::figure::chart::{self, Chart, Panel, Point, Series, Spread};
use crate::figure::map::{MapFigure, PathLayer};
use crate::figure::style;
use crate::grid::Pos;
use crate::search::Algo;
use serde_json::{Value as Json, json};
use std::fmt::Write;

/// What to report on.
#[derive(Clone, Debug)]
pub struct ReportSpec {
    pub maps: Vec<Problem>,
    /// The colony rows of every comparison (default: the five Table 1 variants).
    pub contenders: Vec<Contender>,
    /// Which contender the others are paired with, and the base of the sensitivity study.
    pub reference: usize,
    /// Runs per preset and map in the comparisons (seeds seed..seed+runs−1).
    pub runs: usize,
    /// Runs per value in the sensitivity study (seeds seed..seed+sweep_runs−1).
    pub sweep_runs: usize,
    pub seed: u64,
    /// The parameters of the sensitivity study and their ranges.
    pub sensitivity: Vec<SweepSpec>,
    /// The two-parameter grids of the sensitivity study (heat maps beside the curves).
    pub grids: Vec<(Axis, Axis)>,
    /// The command line that regenerates the report (written into it).
    pub command: String,
    /// The `--set` overrides applied to every preset (the difference section lists them).
    pub sets: Vec<String>,
    /// The convergence figures' y axis (`--y`).
    pub y: YAxis,
}

/// What the convergence figures plot (`report --y`): the best length so far, or its gap
/// above the A* length in percent — when the variants crowd within a few percent of the
/// optimum, the length axis draws them as one line at the bottom.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum YAxis {
    #[default]
    Length,
    Gap,
}

impl YAxis {
    /// `length` or `gap`.
    pub fn parse(s: &str) -> Result<YAxis, String> {
        match s.trim() {
            "length" => Ok(YAxis::Length),
            "gap" => Ok(YAxis::Gap),
            other => Err(format!("{other:?}: expected length or gap")),
        }
    }
}

/// How a figure names a map: the file's stem (`paper30`), with the scenario's problem
/// number for a MovingAI one (`room-32-32-4 #3`) — not the path it was given, which would
/// end up in a paper's legend.
pub fn figure_name(p: &Problem) -> String {
    let stem = std::path::Path::new(p.name()).file_stem().map_or_else(
        || p.name().to_string(),
        |s| s.to_string_lossy().into_owned(),
    );
    match &p.source.scenario {
        Some(s) => format!("{stem} #{}", s.index),
        None => stem,
    }
}

/// Section 3.6's ranges: a over [1, 9] by 1; w_hmax, w_hmin, q0_initial and ρ over
/// [0.1, 0.9] by 0.1.
pub fn paper_sensitivity() -> Vec<SweepSpec> {
    let range = |param: &str, from, to, step| SweepSpec {
        param: param.into(),
        from,
        to,
        step,
    };
    vec![
        range("a", 1.0, 9.0, 1.0),
        range("w_hmax", 0.1, 0.9, 0.1),
        range("w_hmin", 0.1, 0.9, 0.1),
        range("q0_initial", 0.1, 0.9, 0.1),
        range("rho", 0.1, 0.9, 0.1),
    ]
}

/// The best run of a preset on a map, and its path (run again from its seed).
#[derive(Clone, Debug, PartialEq)]
pub struct BestRun {
    pub seed: u64,
    pub length: f64,
    pub turns: usize,
    pub cells: Vec<Pos>,
}

/// One map's part of the report.
#[derive(Clone, Debug, PartialEq)]
pub struct MapResult {
    pub comparison: Comparison,
    /// Per contender, its best run (shortest, then fewest turns, then the first seed).
    pub best: Vec<Option<BestRun>>,
}

/// Section 3.6's pairs over the paper's ranges: a × ρ, w_hmax × w_hmin.
pub fn paper_grids() -> Vec<(Axis, Axis)> {
    let axis = |text: &str| Axis::parse(text).expect("a valid paper range");
    vec![
        (axis("a=1:9:1"), axis("rho=0.1:0.9:0.1")),
        (axis("w_hmax=0.1:0.9:0.1"), axis("w_hmin=0.1:0.9:0.1")),
    ]
}

/// A grid's landscape specification at the report's seeds and runs.
fn grid_spec(spec: &ReportSpec, (x, y): &(Axis, Axis)) -> LandscapeSpec {
    LandscapeSpec {
        axes: vec![x.clone(), y.clone()],
        runs: spec.sweep_runs,
        seed: spec.seed,
    }
}

/// One parameter of the sensitivity study: a sweep per map.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensitivity {
    pub param: String,
    /// Values of the range that the reference cannot take, and why (w_hmax = 0.1 is below
    /// w_hmin = 0.2, which SPEC 6 refuses).
    pub skipped: Vec<(f64, String)>,
    pub sweeps: Vec<Sweep>,
}

/// A finished (or stopped) report.
#[derive(Clone, Debug)]
pub struct Report {
    pub spec: ReportSpec,
    pub maps: Vec<MapResult>,
    pub sensitivity: Vec<Sensitivity>,
    pub grids: Vec<Landscape>,
}

/// How many runs a report makes: comparisons, then the sensitivity study.
pub fn job_count(spec: &ReportSpec) -> usize {
    let per_map = spec.contenders.len() * spec.runs;
    let values: usize = spec
        .sensitivity
        .iter()
        .map(|s| sensitivity_values(spec, s).map_or(0, |(v, _)| v.len()))
        .sum();
    let base = &spec.contenders[spec.reference].config;
    let grids: usize = spec
        .grids
        .iter()
        .map(|g| landscape::jobs(base, &grid_spec(spec, g), spec.maps.len()).unwrap_or(0))
        .sum();
    spec.maps.len() * (per_map + values * spec.sweep_runs) + grids
}

/// The values a sweep runs (with their configurations) and those it cannot, with why.
type Values = (Vec<(f64, Config)>, Vec<(f64, String)>);

/// The values of `s` the reference can take (each with its configuration) and the others.
fn sensitivity_values(spec: &ReportSpec, s: &SweepSpec) -> Result<Values, ExperimentError> {
    let base = &spec.contenders[spec.reference].config;
    let param = registry::numbers()
        .find(|p| p.name == s.param)
        .ok_or_else(|| ExperimentError::Spec(format!("{}: not a numeric parameter", s.param)))?;
    let (mut ok, mut skipped) = (Vec::new(), Vec::new());
    for v in s.values()? {
        let mut c = base.clone();
        match c.set_value(param.name, Value::Float(v)) {
            Ok(()) => ok.push((v, c)),
            Err(e) => skipped.push((v, e.to_string())),
        }
    }
    Ok((ok, skipped))
}

/// Runs the report: each map's comparison (with curves), then the whole sensitivity study
/// in one batch. A stop request leaves the rest of the batches empty (marked missing).
pub fn run(spec: ReportSpec, run: &mut Runner<'_>) -> Result<Report, ExperimentError> {
    let mut maps = Vec::new();
    for problem in &spec.maps {
        let rule = spec.contenders[0].config.params.diagonal;
        let mut c = compare_with(
            problem,
            &spec.contenders,
            rule,
            (spec.seed, spec.runs),
            Keep { curve: true },
            run,
        )?;
        c.pair_against(spec.reference)
            .map_err(|e| ExperimentError::Spec(e.to_string()))?;
        // No time limit: the same states on any machine and load, so the same bytes.
        c.add_guided(
            problem,
            &super::guided::default_budget(problem.grid(), None),
        );
        let best = c
            .colonies
            .iter()
            .map(|row| best_run(problem, &row.config, &row.outcomes))
            .collect();
        maps.push(MapResult {
            comparison: c,
            best,
        });
    }
    let mut plans = Vec::new();
    for s in &spec.sensitivity {
        plans.push((s, sensitivity_values(&spec, s)?));
    }
    let mut arms = Vec::new();
    for (_, (values, _)) in &plans {
        for problem in &spec.maps {
            for (_, config) in values {
                arms.push(Arm::new(
                    problem,
                    config.clone(),
                    spec.seed,
                    spec.sweep_runs,
                ));
            }
        }
    }
    let mut results = run(&arms, Keep::default())?.into_iter();
    let mut sensitivity = Vec::new();
    for (s, (values, skipped)) in plans {
        let sweeps = spec
            .maps
            .iter()
            .map(|problem| {
                let rows: Vec<(SweepRow, bool)> = values
                    .iter()
                    .zip(results.by_ref())
                    .map(|((value, config), done)| {
                        let row = SweepRow {
                            value: *value,
                            config: config.clone(),
                            stats: TrialStats::of(&done.outcomes),
                        };
                        (row, done.interrupted)
                    })
                    .collect();
                Sweep {
                    param: s.param.clone(),
                    runs: spec.sweep_runs,
                    seed: spec.seed,
                    interrupted: rows.iter().any(|r| r.1),
                    rows: rows.into_iter().map(|r| r.0).collect(),
                    optimum: Optimum::of(problem, problem.diagonal),
                }
            })
            .collect();
        sensitivity.push(Sensitivity {
            param: s.param.clone(),
            skipped,
            sweeps,
        });
    }
    let base = &spec.contenders[spec.reference].config;
    let grids = spec
        .grids
        .iter()
        .map(|g| landscape::landscape_with(&spec.maps, base, &grid_spec(&spec, g), run))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Report {
        spec,
        maps,
        sensitivity,
        grids,
    })
}

/// The shortest run (then fewest turns, then the first seed), run again for its path.
fn best_run(problem: &Problem, config: &Config, runs: &[RunOutcome]) -> Option<BestRun> {
    let o = runs
        .iter()
        .filter(|o| o.found)
        .filter_map(|o| Some((o, o.length?, o.turns?)))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.2.cmp(&b.2)))?
        .0;
    let mut colony = Colony::new(
        problem.grid(),
        problem.start,
        problem.target,
        config.clone(),
        o.seed,
    )
    .ok()?;
    let r = colony.run();
    Some(BestRun {
        seed: o.seed,
        length: r.best_length?,
        turns: r.turns?,
        cells: r.path,
    })
}

/// "33.3137 ± 0.2537" over `runs` runs; "33.3137 ± —" over one (see
/// [`super::table::std_num`]).
fn pm(mean: Option<f64>, std: Option<f64>, runs: usize, digits: usize) -> String {
    match (mean, std) {
        (Some(m), Some(_)) => format!(
            "{m:.digits$} ± {}",
            super::table::std_num(std, runs, digits)
        ),
        (Some(m), None) => format!("{m:.digits$}"),
        _ => "—".into(),
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map_or(String::new(), |v| v.to_string())
}

/// Removes every wall-clock field (`seconds`, `seconds_per_run`) from `v`, returning them
/// by path so that they can go to `timing.json` instead.
fn strip_timing(v: &mut Json, path: &str, out: &mut serde_json::Map<String, Json>) {
    match v {
        Json::Object(map) => {
            for key in ["seconds", "seconds_per_run"] {
                if let Some(t) = map.remove(key) {
                    out.insert(format!("{path}{key}"), t);
                }
            }
            for (k, child) in map.iter_mut() {
                strip_timing(child, &format!("{path}{k}."), out);
            }
        }
        Json::Array(items) => {
            for (i, child) in items.iter_mut().enumerate() {
                strip_timing(child, &format!("{path}{i}."), out);
            }
        }
        _ => {}
    }
}

/// One iteration of a convergence curve over seeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// k, from 1.
    pub iteration: usize,
    /// Mean and population std of the best length so far over the runs that had found a
    /// path by iteration k.
    pub mean_std: Option<(f64, f64)>,
    /// How many had.
    pub found: usize,
}

/// The convergence curve of some runs kept with their curves.
pub fn curve(runs: &[RunOutcome]) -> Vec<CurvePoint> {
    let k = runs
        .iter()
        .filter_map(|o| o.curve.as_ref().map(Vec::len))
        .max()
        .unwrap_or(0);
    (0..k)
        .map(|i| {
            let v: Vec<f64> = runs
                .iter()
                .filter_map(|o| o.curve.as_ref()?.get(i).copied().flatten())
                .collect();
            CurvePoint {
                iteration: i + 1,
                mean_std: spread(&v).map(|s| (s.mean, s.std)),
                found: v.len(),
            }
        })
        .collect()
}

impl Report {
    /// Runs made, and runs the report asked for.
    pub fn runs(&self) -> (usize, usize) {
        let done: usize = self
            .maps
            .iter()
            .map(|m| {
                m.comparison
                    .colonies
                    .iter()
                    .map(|r| r.stats.runs)
                    .sum::<usize>()
            })
            .sum::<usize>()
            + self
                .sensitivity
                .iter()
                .flat_map(|s| &s.sweeps)
                .flat_map(|s| &s.rows)
                .map(|r| r.stats.runs)
                .sum::<usize>()
            + self.grids.iter().map(grid_runs).sum::<usize>();
        (done, job_count(&self.spec))
    }

    /// What a stopped report lacks, one line each (empty when complete).
    pub fn missing(&self) -> Vec<String> {
        let mut out = Vec::new();
        let want = self.spec.runs;
        for (m, p) in self.maps.iter().zip(&self.spec.maps) {
            for r in &m.comparison.colonies {
                if r.stats.runs < want {
                    out.push(format!(
                        "comparison, {} on {}: {} of {want} runs",
                        r.name,
                        p.name(),
                        r.stats.runs
                    ));
                }
            }
        }
        for s in &self.sensitivity {
            for (sw, p) in s.sweeps.iter().zip(&self.spec.maps) {
                let short: Vec<String> = sw
                    .rows
                    .iter()
                    .filter(|r| r.stats.runs < sw.runs)
                    .map(|r| format!("{} ({} of {})", r.value, r.stats.runs, sw.runs))
                    .collect();
                if !short.is_empty() {
                    out.push(format!(
                        "sensitivity of {} on {}: values {}",
                        s.param,
                        p.name(),
                        short.join(", ")
                    ));
                }
            }
        }
        let base = &self.spec.contenders[self.spec.reference].config;
        for (g, spec) in self.grids.iter().zip(&self.spec.grids) {
            let want =
                landscape::jobs(base, &grid_spec(&self.spec, spec), g.maps.len()).unwrap_or(0);
            if grid_runs(g) < want {
                out.push(format!(
                    "grid {}: {} of {want} runs",
                    grid_name(g, " × "),
                    grid_runs(g)
                ));
            }
        }
        out
    }

    fn slug(&self, i: usize) -> String {
        let stem = |p: &Problem| {
            let name = p.name();
            let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
            base.split('.').next().unwrap_or(base).to_string()
        };
        let mine = stem(&self.spec.maps[i]);
        if self.spec.maps.iter().filter(|p| stem(p) == mine).count() > 1 {
            format!("{}-{mine}", i + 1)
        } else {
            mine
        }
    }

    /// Every file of the report but `timing.json`: (file name, contents).
    pub fn files(&self) -> Vec<(String, String)> {
        let mut files = Vec::new();
        for (i, m) in self.maps.iter().enumerate() {
            let slug = self.slug(i);
            let p = &self.spec.maps[i];
            files.push((format!("{slug}-comparison.csv"), comparison_csv(m)));
            let mut v = super::output::compare_json(&m.comparison);
            v["map"] = map_json(p);
            strip_timing(&mut v, "", &mut serde_json::Map::new());
            files.push((format!("{slug}-comparison.json"), pretty(&v)));
            files.push((format!("{slug}-convergence.csv"), curves_csv(m)));
            files.push((
                format!("{slug}-convergence.svg"),
                chart::svg(&convergence_chart(p, m, self.spec.runs, self.spec.y)),
            ));
            files.push((format!("{slug}-paths.json"), pretty(&paths_json(p, m))));
            files.push((format!("{slug}-paths.svg"), paths_svg(p, m)));
        }
        for s in &self.sensitivity {
            files.push((
                format!("sensitivity-{}.csv", s.param),
                sensitivity_csv(self, s),
            ));
            files.push((
                format!("sensitivity-{}.svg", s.param),
                self.sensitivity_svg(s),
            ));
        }
        files.push(("sensitivity.json".into(), pretty(&self.sensitivity_json())));
        for g in &self.grids {
            let name = grid_name(g, "-");
            files.push((format!("grid-{name}.csv"), landscape_csv(g, false)));
            for metric in GRID_METRICS {
                let title = format!(
                    "{} over {} ({}, section 3.6)",
                    metric.label(),
                    grid_name(g, " × "),
                    self.spec.contenders[self.spec.reference].name
                );
                let h = heatmap(g, metric, &title);
                files.push((
                    format!("grid-{name}-{}.svg", metric.name()),
                    crate::figure::heatmap::svg(&h),
                ));
            }
        }
        files.push(("report.json".into(), pretty(&self.header_json())));
        let index = self.index(&files);
        files.insert(0, ("index.md".into(), index));
        files
    }

    fn sensitivity_svg(&self, s: &Sensitivity) -> String {
        let names: Vec<String> = self.spec.maps.iter().map(figure_name).collect();
        let pairs: Vec<(&str, &Sweep)> = names.iter().map(String::as_str).zip(&s.sweeps).collect();
        let reference = &self.spec.contenders[self.spec.reference].name;
        let mut c = super::plot::sweeps_chart(
            &format!("Influence of {} ({reference}, section 3.6)", s.param),
            &pairs,
        );
        if !s.skipped.is_empty() {
            let values: Vec<String> = s.skipped.iter().map(|(v, _)| v.to_string()).collect();
            c.caption = c
                .caption
                .map(|t| format!("{t}; not run: {} = {}", s.param, values.join(", ")));
        }
        chart::svg(&c)
    }

    fn sensitivity_json(&self) -> Json {
        let mut v = json!(
            self.sensitivity
                .iter()
                .map(|s| {
                    json!({
                        "param": s.param,
                        "skipped": s.skipped.iter().map(|(v, why)| json!({"value": v, "reason": why})).collect::<Vec<_>>(),
                        "maps": s.sweeps.iter().zip(&self.spec.maps).map(|(sw, p)| {
                            let mut v = super::output::sweep_json(sw);
                            v["map"] = json!(p.name());
                            if let Some(rows) = v["rows"].as_array_mut() {
                                for r in rows {
                                    r.as_object_mut().map(|o| o.remove("preset"));
                                }
                            }
                            v
                        }).collect::<Vec<_>>(),
                    })
                })
                .collect::<Vec<_>>()
        );
        strip_timing(&mut v, "", &mut serde_json::Map::new());
        json!({
            "base": self.spec.contenders[self.spec.reference].name,
            "base_preset": config_json(&self.spec.contenders[self.spec.reference].config),
            "parameters": v,
        })
    }

    /// How these runs differ from the paper's experiments (the report's first section).
    pub fn differences(&self) -> super::differences::Differences {
        let s = &self.spec;
        let comparisons: Vec<&Comparison> = self.maps.iter().map(|m| &m.comparison).collect();
        super::differences::differences(&super::differences::RunAtHand {
            maps: &s.maps,
            comparisons: &comparisons,
            contenders: &s.contenders,
            runs: s.runs,
            sweep_runs: s.sweep_runs,
            sets: &s.sets,
        })
    }

    /// The reproducibility header, after the differences from the paper: version,
    /// command, seeds, maps (with hashes), presets.
    fn header_json(&self) -> Json {
        let s = &self.spec;
        let (done, total) = self.runs();
        let mut differences = self.differences().json();
        strip_timing(&mut differences, "", &mut serde_json::Map::new());
        json!({
            "differences_from_the_paper": differences,
            "antlab_version": env!("CARGO_PKG_VERSION"),
            "command": s.command,
            "seed": s.seed,
            "comparison_seeds": super::seeds(s.seed, s.runs).collect::<Vec<_>>(),
            "sensitivity_seeds": super::seeds(s.seed, s.sweep_runs).collect::<Vec<_>>(),
            "maps": s.maps.iter().map(map_json).collect::<Vec<_>>(),
            "reference": s.contenders[s.reference].name,
            "presets": s.contenders.iter().map(|c| json!({
                "name": c.name,
                "file": c.file.as_ref().map(|f| f.display().to_string()),
                "preset": config_json(&c.config),
            })).collect::<Vec<_>>(),
            "sensitivity": s.sensitivity.iter().map(|r| json!({
                "param": r.param, "from": r.from, "to": r.to, "step": r.step,
            })).collect::<Vec<_>>(),
            "runs": {"done": done, "planned": total},
            "complete": done == total,
            "missing": self.missing(),
        })
    }

    /// Wall-clock figures: threads, the total, and each row's time per run.
    pub fn timing(&self, threads: usize, wall_seconds: f64) -> Json {
        let mut rows = serde_json::Map::new();
        for (i, m) in self.maps.iter().enumerate() {
            let mut v = super::output::compare_json(&m.comparison);
            strip_timing(&mut v, &format!("{}.", self.slug(i)), &mut rows);
        }
        for s in &self.sensitivity {
            for (sw, p) in s.sweeps.iter().zip(&self.spec.maps) {
                for r in &sw.rows {
                    rows.insert(
                        format!(
                            "sensitivity.{}.{}.{}.seconds_per_run",
                            s.param,
                            p.name(),
                            r.value
                        ),
                        json!(r.stats.seconds_per_run),
                    );
                }
            }
        }
        let (done, _) = self.runs();
        json!({
            "threads": threads,
            "wall_seconds": wall_seconds,
            "runs": done,
            "note": "wall-clock time varies from machine to machine and run to run; nothing else in the report does",
            "seconds": rows,
        })
    }

    /// index.md: the header, then per map the table and figures, then the sensitivity study.
    fn index(&self, files: &[(String, String)]) -> String {
        let s = &self.spec;
        let (done, total) = self.runs();
        let names: Vec<&str> = s.maps.iter().map(Problem::name).collect();
        let mut out = format!("# antlab report: {}\n\n", names.join(", "));
        out += &self.differences().markdown();
        out += "## What this report holds\n\nThe experiments of the MsAACO paper's section 4 \
(Cui et al., *Knowledge-Based Systems* 288, 2024) run by antlab on these maps, with the \
differences above: the comparison of Tables 2 and 4, the convergence curves and best paths of \
Figs. 14–18, and the sensitivity study of section 3.6 (Figs. 7–11).\n\n";
        let missing = self.missing();
        if missing.is_empty() {
            let _ = writeln!(out, "Complete: {done} colony runs.\n");
        } else {
            let _ = writeln!(
                out,
                "**PARTIAL REPORT (stopped early): {done} of {total} colony runs.** Missing:\n"
            );
            for m in &missing {
                let _ = writeln!(out, "- {m}");
            }
            out += "\nRun the command below again for the complete report.\n\n";
        }
        out += "## Reproducibility\n\n";
        let _ = writeln!(out, "- antlab {}", env!("CARGO_PKG_VERSION"));
        let _ = writeln!(out, "- regenerate with: `{}`", s.command);
        let _ = writeln!(
            out,
            "- seeds: {}..{} for every preset on every map (comparisons); {}..{} for every \
value (sensitivity); run i of a batch uses seed + i",
            s.seed,
            s.seed + s.runs as u64 - 1,
            s.seed,
            s.seed + s.sweep_runs as u64 - 1
        );
        let _ = writeln!(
            out,
            "- paired tests against **{}**; sensitivity study on {}",
            s.contenders[s.reference].name, s.contenders[s.reference].name
        );
        out += "- wall-clock times (per run, total, threads) are in [timing.json](timing.json): \
they are the only figures that change from run to run\n\n";
        out += "| map | file | size | S | T | SHA-256 |\n|---|---|---|---|---|---|\n";
        for p in &s.maps {
            let g = p.grid();
            let _ = writeln!(
                out,
                "| {} | {} | {}×{} | {} | {} | `{}` |",
                p.name(),
                p.source
                    .path
                    .as_ref()
                    .map_or("(bundled)".to_string(), |f| f.display().to_string()),
                g.rows(),
                g.cols(),
                p.start,
                p.target,
                p.source.hash
            );
        }
        out += "\nEvery parameter, switch and option of every preset:\n\n";
        let _ = write!(out, "| parameter |");
        for c in &s.contenders {
            let _ = write!(out, " {} |", c.name);
        }
        out += "\n|---|";
        out += &"---|".repeat(s.contenders.len());
        out += "\n";
        for p in registry::PARAMS {
            let _ = write!(out, "| `{}` |", p.name);
            for c in &s.contenders {
                let _ = write!(out, " {} |", p.get(&c.config));
            }
            out += "\n";
        }
        out += "\n";
        for (i, m) in self.maps.iter().enumerate() {
            self.map_section(&mut out, i, m);
        }
        self.sensitivity_section(&mut out);
        self.grids_section(&mut out);
        out += "## Files\n\n";
        for (name, _) in files {
            let _ = writeln!(out, "- [{name}]({name})");
        }
        out += "- [timing.json](timing.json)\n";
        out
    }

    fn map_section(&self, out: &mut String, i: usize, m: &MapResult) {
        let p = &self.spec.maps[i];
        let c = &m.comparison;
        let slug = self.slug(i);
        let reference = c.reference.as_deref().unwrap_or("-");
        let _ = writeln!(out, "## {}. {}\n", i + 1, p.describe());
        let optimum = super::table::optimum_line(&c.optimum);
        let _ = writeln!(
            out,
            "Diagonal rule {}. O{}",
            c.rule,
            optimum.strip_prefix('o').unwrap_or(&optimum)
        );
        if let Some(eta) =
            super::differences::eta_line(c.colonies.iter().map(|r| (r.name.as_str(), &r.config)))
        {
            let _ = writeln!(out, "{eta}.\n");
        }
        let _ = writeln!(
            out,
            "Baselines run once (deterministic); each colony preset {} times (seeds {}..{}). \
Length, turns and convergence: mean ± population std over the runs that found a path; \
\"best\" the shortest; \"path turns\" the turns of the shortest path found (fewest among equally \
short ones). Moves/run: ant moves per run, counted (the cost); dominated by: a row no worse on mean gap, \
mean turns and moves/run and better on one, at the same success rate (SPEC 7's three \
objectives). Paired: wins/losses/ties against {reference} seed by seed (for length and turns a \
failed run is worse than any success; convergence only over the seeds where both found a path \
of the same length, \"of n\") and the two-sided Wilcoxon signed-rank p. A std over one run \
is \"—\".\n",
            c.runs,
            c.seed,
            c.seed + c.runs as u64 - 1
        );
        out.push_str("| algorithm | success | length | best length | turns | path turns | convergence | moves/run | dominated by | length vs ref | turns vs ref | convergence vs ref | guided optimum | gap split (mean length) |\n");
        out.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for b in &c.baselines {
            let (l, t) = if b.found {
                (format!("{:.4}", b.length), b.turns.to_string())
            } else {
                ("—".into(), "—".into())
            };
            let _ = writeln!(
                out,
                "| {} | {} | {l} | {l} | {t} | {t} | — | — | | | | | | |",
                b.algo.name(),
                if b.found { "100%" } else { "0%" }
            );
        }
        let dominated = c.dominated_by();
        for (r, dominated_by) in c.colonies.iter().zip(&dominated) {
            let st = &r.stats;
            let paired = |metric| {
                r.paired.as_ref().map_or("(reference)".to_string(), |p| {
                    super::table::paired_cell(p, metric).replacen("  ", ", ", 1)
                })
            };
            let _ = writeln!(
                out,
                "| {} | {:.0}% ({}/{}) | {} | {} | {} | {} | {} | {:.0} | {} | {} | {} | {} | {} | {} |",
                r.name,
                st.success_rate * 100.0,
                st.succeeded,
                st.runs,
                pm(
                    st.length.map(|l| l.mean),
                    st.length.map(|l| l.std),
                    st.succeeded,
                    4
                ),
                st.length.map_or("—".into(), |l| format!("{:.4}", l.best)),
                pm(st.turns_mean, st.turns_std, st.succeeded, 2),
                st.best_path_turns.map_or("—".into(), |t| t.to_string()),
                pm(
                    st.convergence.map(|c| c.mean),
                    st.convergence.map(|c| c.std),
                    st.succeeded,
                    2
                ),
                st.moves_per_run,
                dominated_by.unwrap_or("—"),
                paired(Metric::Length),
                paired(Metric::Turns),
                paired(Metric::Convergence),
                r.guided
                    .as_ref()
                    .map_or("—".into(), |g| super::guided::describe(&g.optimum)),
                r.guided
                    .as_ref()
                    .and_then(|g| g.mean.as_ref())
                    .map_or("—".into(), |m| m.to_string()),
            );
        }
        out.push('\n');
        for r in &c.colonies {
            if let Some(p) = &r.paired {
                let _ = writeln!(out, "- {}", p.sentence(&r.name));
            }
        }
        let _ = writeln!(
            out,
            "\nData: [{slug}-comparison.csv]({slug}-comparison.csv), \
[{slug}-comparison.json]({slug}-comparison.json).\n"
        );
        let _ = writeln!(
            out,
            "![Convergence curves on {0}]({1}-convergence.svg)\n\nConvergence (cf. Figs. 15 \
and 18): best length so far per iteration, mean over the runs that had found a path by then, \
band ± 1 std. Data: [{1}-convergence.csv]({1}-convergence.csv).\n",
            p.name(),
            slug
        );
        let _ = writeln!(
            out,
            "![Best paths on {0}]({1}-paths.svg)\n\nBest paths (cf. Figs. 14, 16 and 17): each \
preset's best run (shortest, then fewest turns, then the first seed) and A*. Data: \
[{1}-paths.json]({1}-paths.json).\n",
            p.name(),
            slug
        );
    }

    fn sensitivity_section(&self, out: &mut String) {
        let s = &self.spec;
        let _ = writeln!(
            out,
            "## {}. Sensitivity of the main parameters (section 3.6, Figs. 7–11)\n",
            s.maps.len() + 1
        );
        let _ = writeln!(
            out,
            "Each parameter of {} varied alone over the paper's range, everything else held; {} \
runs per value (seeds {}..{}) on every map. Points: mean over the runs that found a path; error \
bars ± 1 population std.\n",
            s.contenders[s.reference].name,
            s.sweep_runs,
            s.seed,
            s.seed + s.sweep_runs as u64 - 1
        );
        for sens in &self.sensitivity {
            let _ = writeln!(
                out,
                "### {}\n\n![Influence of {0}](sensitivity-{0}.svg)\n",
                sens.param
            );
            for (v, why) in &sens.skipped {
                let _ = writeln!(out, "Not run: {} = {v} ({why}).\n", sens.param);
            }
            let _ = writeln!(
                out,
                "| map | {} | success | length | turns | convergence |\n|---|---|---|---|---|---|",
                sens.param
            );
            for (sw, p) in sens.sweeps.iter().zip(&s.maps) {
                for r in &sw.rows {
                    let st = &r.stats;
                    let _ = writeln!(
                        out,
                        "| {} | {} | {:.0}% | {} | {} | {} |",
                        p.name(),
                        r.value,
                        st.success_rate * 100.0,
                        pm(
                            st.length.map(|l| l.mean),
                            st.length.map(|l| l.std),
                            st.succeeded,
                            4
                        ),
                        pm(st.turns_mean, st.turns_std, st.succeeded, 2),
                        pm(
                            st.convergence.map(|c| c.mean),
                            st.convergence.map(|c| c.std),
                            st.succeeded,
                            2
                        ),
                    );
                }
            }
            let _ = writeln!(
                out,
                "\nData: [sensitivity-{0}.csv](sensitivity-{0}.csv), \
[sensitivity.json](sensitivity.json).\n",
                sens.param
            );
        }
    }
}

/// The grids' metrics: Figs. 7–11's three panels (length as the gap above A*).
const GRID_METRICS: [Metric3; 3] = [Metric3::Gap, Metric3::Turns, Metric3::Convergence];

/// A grid's axes joined by `sep` (`a × rho`, `a-rho`).
fn grid_name(g: &Landscape, sep: &str) -> String {
    let names: Vec<&str> = g.axes.iter().map(|a| a.name()).collect();
    names.join(sep)
}

/// The runs a grid made.
fn grid_runs(g: &Landscape) -> usize {
    g.cells.iter().map(|c| c.all.runs).sum()
}

impl Report {
    fn grids_section(&self, out: &mut String) {
        if self.grids.is_empty() {
            return;
        }
        let s = &self.spec;
        let _ = writeln!(
            out,
            "## {}. Two parameters at once (section 3.6's pairs)\n\nEvery pair of values of \
{} over the paper's ranges, {} runs per cell on every map (seeds {}..{}), one panel per map; \
★ the best cell (highest success rate, then the lowest value), the outlined cell {}'s own \
values. Hatched cells: no run found a path, or a pair SPEC 6 forbids (w_hmin > w_hmax).\n",
            s.maps.len() + 2,
            s.contenders[s.reference].name,
            s.sweep_runs,
            s.seed,
            s.seed + s.sweep_runs as u64 - 1,
            s.contenders[s.reference].name
        );
        for g in &self.grids {
            let (name, file) = (grid_name(g, " × "), grid_name(g, "-"));
            let _ = writeln!(out, "### {name}\n");
            for m in GRID_METRICS {
                let _ = writeln!(
                    out,
                    "![{} over {name}](grid-{file}-{}.svg)\n",
                    m.label(),
                    m.name()
                );
            }
            if let Some(best) = g.best(Metric3::Gap, None) {
                let c = &g.cells[best];
                let values: Vec<String> = g
                    .axes
                    .iter()
                    .zip(&c.values)
                    .map(|(a, v)| format!("{} = {v}", a.name()))
                    .collect();
                let _ = writeln!(
                    out,
                    "Best cell over every map: {} — success {:.0}%, mean gap {} % above A*.\n",
                    values.join(", "),
                    c.all.success_rate * 100.0,
                    c.all
                        .gap
                        .map_or("-".into(), |g| format!("{:.2} ± {:.2}", g.mean, g.std))
                );
            }
            let _ = writeln!(out, "Data: [grid-{file}.csv](grid-{file}.csv).\n");
        }
    }
}

fn pretty(v: &Json) -> String {
    serde_json::to_string_pretty(v).unwrap_or_default() + "\n"
}

/// The CSV columns of a batch's summary ([`stats_cells`]).
const STATS_COLUMNS: &str = "runs,succeeded,success_rate,length_mean,length_std,length_best,\
turns_mean,turns_std,best_path_turns,convergence_mean,convergence_std,moves_per_run";

/// A batch's summary as CSV cells, in [`STATS_COLUMNS`] order (empty where nothing was found).
fn stats_cells(st: &TrialStats) -> Vec<String> {
    vec![
        st.runs.to_string(),
        st.succeeded.to_string(),
        st.success_rate.to_string(),
        opt(st.length.map(|l| l.mean)),
        opt(st.length.map(|l| l.std)),
        opt(st.length.map(|l| l.best)),
        opt(st.turns_mean),
        opt(st.turns_std),
        opt(st.best_path_turns),
        opt(st.convergence.map(|c| c.mean)),
        opt(st.convergence.map(|c| c.std)),
        st.moves_per_run.to_string(),
    ]
}

fn comparison_csv(m: &MapResult) -> String {
    let header = format!(
        "algorithm,kind,{STATS_COLUMNS},length_wins,length_losses,length_ties,length_p,turns_wins,turns_losses,turns_ties,turns_p,\
convergence_wins,convergence_losses,convergence_ties,convergence_p,{GUIDED_COLUMNS},dominated_by"
    );
    let columns = header.split(',').count();
    let mut out = header + "\n";
    let line = |cells: Vec<String>| {
        let mut cells: Vec<String> = cells.iter().map(|c| csv_cell(c)).collect();
        cells.resize(columns, String::new());
        cells.join(",") + "\n"
    };
    let c = &m.comparison;
    for b in &c.baselines {
        let (l, t) = if b.found {
            (b.length.to_string(), b.turns.to_string())
        } else {
            (String::new(), String::new())
        };
        let found = u8::from(b.found).to_string();
        let zero = |v: &str| {
            if v.is_empty() {
                String::new()
            } else {
                "0".into()
            }
        };
        out += &line(vec![
            b.algo.name().into(),
            "baseline".into(),
            "1".into(),
            found.clone(),
            found,
            l.clone(),
            zero(&l),
            l,
            t.clone(),
            zero(&t),
            t,
        ]);
    }
    for (r, dominated_by) in c.colonies.iter().zip(c.dominated_by()) {
        let mut cells = vec![r.name.clone(), "colony".into()];
        cells.extend(stats_cells(&r.stats));
        for metric in Metric::ALL {
            match &r.paired {
                Some(p) => {
                    let t = p.get(metric);
                    cells.extend([
                        t.wins.to_string(),
                        t.losses.to_string(),
                        t.ties.to_string(),
                        t.p().to_string(),
                    ]);
                }
                None => cells.extend(std::iter::repeat_n(String::new(), 4)),
            }
        }
        cells.extend(guided_cells(r.guided.as_ref()));
        cells.push(dominated_by.unwrap_or_default().to_string());
        out += &line(cells);
    }
    out
}

/// The CSV columns of a colony row's guided optimum and gap split ([`guided_cells`]; no
/// timing: that is in timing.json). Percentages of A*; a bounded optimum gives a range.
const GUIDED_COLUMNS: &str = "guided_found,guided_exact,guided_length,guided_lower_bound,\
guided_states,gap_above_astar,gap_structural_min,gap_structural_max,gap_search_min,\
gap_search_max,gap_split";

fn guided_cells(g: Option<&super::guided::RowGuided>) -> Vec<String> {
    let Some(g) = g else {
        return vec![String::new(); GUIDED_COLUMNS.split(',').count()];
    };
    let o = &g.optimum.outcome;
    let m = g.mean.as_ref();
    let part = |p: Option<[f64; 2]>, i: usize| opt(p.map(|p| p[i]).filter(|x| x.is_finite()));
    vec![
        u8::from(o.walk().is_some()).to_string(),
        u8::from(o.is_exact()).to_string(),
        opt(o.walk().map(|w| w.length)),
        opt(o.lower_bound()),
        g.optimum.states.to_string(),
        opt(m.and_then(|m| m.above_astar)),
        part(m.and_then(|m| m.structural), 0),
        part(m.and_then(|m| m.structural), 1),
        part(m.and_then(|m| m.search), 0),
        part(m.and_then(|m| m.search), 1),
        m.map_or(String::new(), |m| m.to_string()),
    ]
}

/// A CSV cell, quoted when it holds a comma or a quote.
fn csv_cell(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn curves_csv(m: &MapResult) -> String {
    let mut out = String::from("preset,iteration,runs_found,best_so_far_mean,best_so_far_std\n");
    for r in &m.comparison.colonies {
        for p in curve(&r.outcomes) {
            let _ = writeln!(
                out,
                "{},{},{},{},{}",
                csv_cell(&r.name),
                p.iteration,
                p.found,
                opt(p.mean_std.map(|m| m.0)),
                opt(p.mean_std.map(|m| m.1))
            );
        }
    }
    out
}

/// Figs. 15 and 18: best length so far per iteration, one line per preset, ± std band;
/// the A* length as a line, and each exact guided optimum that lies above it (no colony of
/// that guidance can go below it). With [`YAxis::Gap`] every value is a gap above A* in
/// percent.
fn convergence_chart(p: &Problem, m: &MapResult, runs: usize, y: YAxis) -> Chart {
    let optimum = m.comparison.optimum.length;
    let scale = |v: f64| match (y, optimum) {
        (YAxis::Gap, Some(a)) if a > 0.0 => (v - a) / a * 100.0,
        _ => v,
    };
    let spread_scale = |v: f64| match (y, optimum) {
        (YAxis::Gap, Some(a)) if a > 0.0 => v / a * 100.0,
        _ => v,
    };
    let mut series: Vec<Series> = m
        .comparison
        .colonies
        .iter()
        .map(|r| Series {
            name: r.name.clone(),
            points: curve(&r.outcomes)
                .into_iter()
                .map(|p| {
                    p.mean_std.map(|(mean, std)| Point {
                        x: p.iteration as f64,
                        y: scale(mean),
                        spread: Some(spread_scale(std)),
                    })
                })
                .collect(),
        })
        .collect();
    let iterations = series.iter().map(|s| s.points.len()).max().unwrap_or(0);
    let level = |name: String, v: f64| Series {
        name,
        points: (1..=iterations)
            .map(|k| {
                Some(Point {
                    x: k as f64,
                    y: scale(v),
                    spread: None,
                })
            })
            .collect(),
    };
    if let Some(a) = optimum.filter(|_| iterations > 0) {
        series.push(level(format!("A* length {a:.4}"), a));
        let mut guided: Vec<f64> = Vec::new();
        for r in &m.comparison.colonies {
            let walk = r.guided.as_ref().filter(|g| g.optimum.outcome.is_exact());
            if let Some(w) = walk.and_then(|g| g.optimum.outcome.walk()) {
                let l = w.length;
                if l > a + 1e-9 && !guided.iter().any(|g| (g - l).abs() <= 1e-9) {
                    guided.push(l);
                    series.push(level(format!("guided optimum {l:.4} ({})", r.name), l));
                }
            }
        }
    }
    let (panel_title, y_label) = match y {
        YAxis::Length => ("best length so far", "path length (cells)"),
        YAxis::Gap => ("best length so far, above A*", "gap above A* (%)"),
    };
    Chart {
        title: format!("Convergence on {} ({runs} runs per preset)", figure_name(p)),
        panels: vec![Panel {
            title: panel_title.into(),
            x_label: "iteration k".into(),
            y_label: y_label.into(),
            series,
            spread: Spread::Band,
        }],
        caption: Some(format!(
            "line: mean over the runs that had found a path by iteration k; band: ± 1 \
population std{}",
            optimum.map_or(String::new(), |l| format!(
                "; flat lines: the A* length {l:.4} and any exact guided optimum above it"
            ))
        )),
    }
}

fn astar(p: &Problem) -> crate::search::SearchResult {
    crate::search::plan(Algo::AStar, p.grid(), p.start, p.target, p.diagonal)
}

/// Figs. 14, 16, 17: every preset's best path and A*'s on the map.
fn paths_svg(p: &Problem, m: &MapResult) -> String {
    let mut layers: Vec<PathLayer> = m
        .comparison
        .colonies
        .iter()
        .zip(&m.best)
        .enumerate()
        .filter_map(|(i, (r, b))| {
            b.as_ref().map(|b| PathLayer {
                id: format!("best-{}", r.name),
                label: format!(
                    "{}: length {:.2}, {} turns (seed {})",
                    r.name, b.length, b.turns, b.seed
                ),
                cells: b.cells.clone(),
                style: style(i),
                width: 2.2,
            })
        })
        .collect();
    let a = astar(p);
    if a.found {
        layers.push(PathLayer {
            id: "astar".into(),
            label: format!("A*: length {:.2}, {} turns", a.length, a.turns),
            cells: a.path,
            style: style(m.comparison.colonies.len()),
            width: 1.6,
        });
    }
    crate::figure::map::svg(&MapFigure {
        title: format!("Best paths on {}", figure_name(p)),
        grid: p.grid(),
        start: p.start,
        target: p.target,
        heat: None,
        paths: layers,
        caption: Some("each preset's best run over its seeds, and A*".into()),
    })
}

fn paths_json(p: &Problem, m: &MapResult) -> Json {
    let a = astar(p);
    json!({
        "map": map_json(p),
        "presets": m.comparison.colonies.iter().zip(&m.best).map(|(r, b)| json!({
            "name": r.name,
            "found": b.is_some(),
            "seed": b.as_ref().map(|b| b.seed),
            "length": b.as_ref().map(|b| b.length),
            "turns": b.as_ref().map(|b| b.turns),
            "path": b.as_ref().map(|b| b.cells.iter().map(|c| [c.row, c.col]).collect::<Vec<_>>()),
        })).collect::<Vec<_>>(),
        "astar": {
            "found": a.found,
            "length": a.found.then_some(a.length),
            "turns": a.found.then_some(a.turns),
            "path": a.path.iter().map(|c| [c.row, c.col]).collect::<Vec<_>>(),
        },
    })
}

fn sensitivity_csv(r: &Report, s: &Sensitivity) -> String {
    let mut out = format!("map,{},{STATS_COLUMNS}\n", s.param);
    for (sw, p) in s.sweeps.iter().zip(&r.spec.maps) {
        for row in &sw.rows {
            let mut cells = vec![csv_cell(p.name()), row.value.to_string()];
            cells.extend(stats_cells(&row.stats));
            out += &cells.join(",");
            out += "\n";
        }
    }
    out
}

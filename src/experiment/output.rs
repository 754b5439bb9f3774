//! Machine-readable output: the JSON objects of SPEC 7 (extra fields allowed, the fixed
//! ones exactly as specified) and the sweep's CSV.

use super::compare::Comparison;
use super::stats::{Spread, TrialStats};
use super::sweep::Sweep;
use super::trials::Trials;
use super::{Optimum, Problem};
use crate::colony::{Config, registry};
use serde_json::{Value, json};

/// Every parameter, switch and option in force, by its registry name (SPEC 7's run
/// `"preset"`): enough to run it again with `--set`.
pub fn config_json(config: &Config) -> Value {
    let values: serde_json::Map<String, Value> = registry::PARAMS
        .iter()
        .map(|p| (p.name.to_string(), json!(p.get(config))))
        .collect();
    Value::Object(values)
}

/// What the results ran on (SPEC 7's run `"map"`): the file (null for the bundled map),
/// its name, the SHA-256 of its bytes, size, start, target, and the `.scen` problem.
pub fn map_json(p: &Problem) -> Value {
    let s = &p.source;
    let mut v = json!({
        "path": s.path.as_ref().map(|f| f.display().to_string()),
        "hash": s.hash,
        "hash_algorithm": "sha256",
        "name": s.name,
        "rows": p.grid().rows(),
        "cols": p.grid().cols(),
        "start": [p.start.row, p.start.col],
        "target": [p.target.row, p.target.col],
    });
    if let Some(scen) = &s.scenario {
        v["scenario"] = json!({
            "file": scen.file.display().to_string(),
            "index": scen.index,
            "optimal": scen.optimal,
        });
    }
    v
}

/// What a run's JSON records about its inputs: the preset's label and file, every value
/// in force, the problem.
#[derive(Clone, Copy, Debug)]
pub struct RunInputs<'a> {
    pub problem: &'a Problem,
    pub preset_name: &'a str,
    pub preset_file: Option<&'a std::path::Path>,
    pub config: &'a Config,
}

/// The fields that record what ran (`preset_name`, `preset_file`, `preset`, `map`).
pub fn provenance(v: &mut Value, inputs: &RunInputs<'_>) {
    v["preset_name"] = inputs.preset_name.into();
    if let Some(file) = inputs.preset_file {
        v["preset_file"] = file.display().to_string().into();
    }
    v["preset"] = config_json(inputs.config);
    v["map"] = map_json(inputs.problem);
}

/// `antlab run --json` without its wall time (SPEC 7's order: found … seed, preset, map,
/// path, iterations; then the ant moves made): also what a replay prints and what the
/// workbench exports, so the three can be compared byte for byte.
pub fn run_json(result: &crate::colony::RunResult, moves: u64, inputs: &RunInputs<'_>) -> Value {
    let mut v = serde_json::to_value(result).expect("a run result always serialises");
    let tail: Vec<(String, Value)> = ["path", "iterations"]
        .iter()
        .filter_map(|&k| Some((k.to_string(), v.as_object_mut()?.shift_remove(k)?)))
        .collect();
    provenance(&mut v, inputs);
    for (k, x) in tail {
        v[k] = x;
    }
    v["moves"] = moves.into();
    v
}

/// The per-iteration statistics of a run as CSV (SPEC 3's "per iteration" list); empty
/// cells where an iteration had no value (no ant reached T).
pub fn iterations_csv(stats: &[crate::colony::IterationStats]) -> String {
    let cell = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
    let mut out = String::from("k,best,mean,best_so_far,succeeded,dead,q0,tau_min,tau_max\n");
    for s in stats {
        out += &format!(
            "{},{},{},{},{},{},{},{},{}\n",
            s.k,
            cell(s.best),
            cell(s.mean),
            cell(s.best_so_far),
            s.succeeded,
            s.dead,
            s.q0,
            cell(s.tau_min),
            cell(s.tau_max)
        );
    }
    out
}

fn spread_json(s: Option<Spread>) -> Value {
    match s {
        Some(s) => json!({"best": s.best, "mean": s.mean, "std": s.std}),
        None => json!({"best": null, "mean": null, "std": null}),
    }
}

/// The SPEC 7 fields of a batch (runs, length, convergence, turns, success_rate,
/// seconds_per_run) plus succeeded and the gaps to `optimum`. `turns_gap` is the best
/// path's turns above the fewest among shortest paths, and only when the best path is a
/// shortest one (else null: a longer path is not measured against shortest paths' turns).
pub fn stats_json(s: &TrialStats, optimum: &Optimum) -> Value {
    let gap = s.gap(optimum);
    json!({
        "runs": s.runs,
        "succeeded": s.succeeded,
        "length": spread_json(s.length),
        "convergence": spread_json(s.convergence),
        "turns": {"best": s.turns_best, "mean": s.turns_mean, "std": s.turns_std},
        "best_path_turns": s.best_path_turns,
        "success_rate": s.success_rate,
        "seconds_per_run": s.seconds_per_run,
        "moves_per_run": s.moves_per_run,
        "gap_percent": {"best": gap.best, "mean": gap.mean},
        "turns_gap": gap.turns,
    })
}

/// The optimum: the A* length and the fewest turns among the shortest paths (kept as
/// "turns" too, its old name; a longer path may well have fewer).
fn optimum_json(o: &Optimum) -> Value {
    json!({
        "length": o.length,
        "turns": o.turns,
        "fewest_turns_among_shortest": o.turns,
    })
}

fn seeds_json(seed: u64, runs: usize) -> Value {
    json!(super::seeds(seed, runs).collect::<Vec<_>>())
}

/// `antlab trials --json`.
pub fn trials_json(t: &Trials) -> Value {
    let mut v = stats_json(&t.stats, &t.optimum);
    v["optimum"] = optimum_json(&t.optimum);
    v["requested"] = json!(t.requested);
    v["seed"] = json!(t.seed);
    v["seeds"] = seeds_json(t.seed, t.requested);
    v["interrupted"] = json!(t.interrupted);
    v["preset"] = config_json(&t.config);
    add_guided(&mut v, t.guided.as_ref());
    v
}

/// `"guided"` and `"gap"` of a row ([`super::guided`]), when they were computed.
fn add_guided(v: &mut Value, g: Option<&super::guided::RowGuided>) {
    if let Some(g) = g {
        v["guided"] = super::guided::guided_json(g);
        v["gap"] = super::guided::gap_json(g);
    }
}

/// `antlab sweep --json`: one object per value under "rows".
pub fn sweep_json(s: &Sweep) -> Value {
    let rows: Vec<Value> = s
        .rows
        .iter()
        .map(|r| {
            let mut v = stats_json(&r.stats, &s.optimum);
            v["value"] = json!(r.value);
            v["preset"] = config_json(&r.config);
            v
        })
        .collect();
    json!({
        "param": s.param,
        "runs": s.runs,
        "seed": s.seed,
        "seeds": seeds_json(s.seed, s.runs),
        "optimum": optimum_json(&s.optimum),
        "interrupted": s.interrupted,
        "rows": rows,
    })
}

/// `antlab compare --json`: "baselines" like `antlab path --json` without the path, and
/// "colonies" like `antlab trials --json` with a "name".
pub fn compare_json(c: &Comparison) -> Value {
    let baselines: Vec<Value> = c
        .baselines
        .iter()
        .map(|b| {
            json!({
                "algo": b.algo.name(),
                "found": b.found,
                "length": b.found.then_some(b.length),
                "turns": b.found.then_some(b.turns),
                "expanded": b.expanded,
                "seconds": b.seconds,
            })
        })
        .collect();
    let dominated = c.dominated_by();
    let colonies: Vec<Value> = c
        .colonies
        .iter()
        .zip(&dominated)
        .map(|(r, dominated_by)| {
            let mut v = stats_json(&r.stats, &c.optimum);
            v["name"] = json!(r.name);
            // SPEC 7's three objectives, and the row that dominates this one in them.
            let o = super::objectives::Objectives::of(&r.stats, &c.optimum);
            v["objectives"] = json!({
                "gap_percent": o.gap,
                "turns": o.turns,
                "moves_per_run": o.cost,
                "success_rate": o.success_rate,
            });
            v["dominated_by"] = json!(dominated_by);
            if let Some(file) = &r.file {
                v["preset_file"] = json!(file.display().to_string());
            }
            v["preset"] = config_json(&r.config);
            v["seeds"] = seeds_json(c.seed, c.runs);
            if let Some(p) = &r.paired {
                v["paired"] = json!(p);
            }
            add_guided(&mut v, r.guided.as_ref());
            v
        })
        .collect();
    // The reading of Eq. 3 each row without adaptive_heuristic rests on.
    let eta: serde_json::Map<String, Value> = c
        .colonies
        .iter()
        .filter_map(|r| {
            Some((
                r.name.clone(),
                json!(r.config.strategies.eta_reading()?.name()),
            ))
        })
        .collect();
    json!({
        "reference": c.reference,
        "diagonal": c.rule.name(),
        "eta_distance_without_adaptive_heuristic": eta,
        "runs": c.runs,
        "seed": c.seed,
        "optimum": optimum_json(&c.optimum),
        "interrupted": c.interrupted,
        "baselines": baselines,
        "colonies": colonies,
    })
}

/// The sweep as CSV, one line per value; an empty cell where nothing was found.
pub fn sweep_csv(s: &Sweep) -> String {
    let mut out = String::from(
        "value,runs,succeeded,success_rate,length_best,length_mean,length_std,\
turns_best,turns_mean,convergence_best,convergence_mean,convergence_std,seconds_per_run\n",
    );
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    for r in &s.rows {
        let st = &r.stats;
        let l = st.length;
        let c = st.convergence;
        let cells = [
            r.value.to_string(),
            st.runs.to_string(),
            st.succeeded.to_string(),
            st.success_rate.to_string(),
            opt(l.map(|l| l.best)),
            opt(l.map(|l| l.mean)),
            opt(l.map(|l| l.std)),
            st.turns_best.map_or(String::new(), |t| t.to_string()),
            opt(st.turns_mean),
            opt(c.map(|c| c.best)),
            opt(c.map(|c| c.mean)),
            opt(c.map(|c| c.std)),
            st.seconds_per_run.to_string(),
        ];
        out += &cells.join(",");
        out += "\n";
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::sweep::{SweepSpec, sweep};
    use crate::experiment::testing::{paper20, small};
    use crate::experiment::{Control, trials::trials};

    #[test]
    fn trials_json_has_the_spec_fields_and_parses_back() {
        let t = trials(&paper20(), &small("msaaco"), 1, 4, Control::none()).unwrap();
        let text = serde_json::to_string(&trials_json(&t)).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["runs"], 4);
        for key in ["best", "mean", "std"] {
            assert!(v["length"][key].is_f64(), "length.{key}");
            assert!(v["convergence"][key].is_f64(), "convergence.{key}");
        }
        assert!(v["turns"]["best"].is_u64() && v["turns"]["mean"].is_f64());
        assert_eq!(v["success_rate"], 1.0);
        assert!(v["seconds_per_run"].as_f64().unwrap() > 0.0);
        assert_eq!(v["length"]["best"].as_f64(), t.stats.length.map(|l| l.best));
        assert!(v["optimum"]["length"].as_f64().unwrap() > 28.0);
    }

    #[test]
    fn sweep_csv_and_json_parse_back() {
        let spec = SweepSpec {
            param: "a".into(),
            from: 1.0,
            to: 3.0,
            step: 1.0,
        };
        let s = sweep(&paper20(), &small("msaaco"), &spec, 1, 3, Control::none()).unwrap();
        let csv = sweep_csv(&s);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 4);
        let header: Vec<&str> = lines[0].split(',').collect();
        let mean_col = header.iter().position(|h| *h == "length_mean").unwrap();
        for (line, row) in lines[1..].iter().zip(&s.rows) {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells.len(), header.len());
            assert_eq!(cells[0].parse::<f64>().unwrap(), row.value);
            let mean: f64 = cells[mean_col].parse().unwrap();
            assert_eq!(
                Some(mean),
                row.stats.length.map(|l| l.mean),
                "exact round trip"
            );
        }
        let v: Value = serde_json::from_str(&sweep_json(&s).to_string()).unwrap();
        assert_eq!(v["rows"].as_array().unwrap().len(), 3);
        assert_eq!(v["rows"][1]["value"], 2.0);
    }
}

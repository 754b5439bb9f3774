//! The tune as text (the race log) and as JSON. Neither holds a wall-clock time: the same
//! inputs give the same log byte for byte, on any number of threads, resumed or not.

use super::race::{Candidate, Goal, MAX_FRONT, Objective, Origin, RaceRecord, judged_objectives};
use super::{End, MapResult, Tuned};
use crate::colony::Config;
use crate::colony::registry::{self, Value};
use crate::experiment::objectives::Objectives;
use crate::experiment::output::config_json;
use crate::experiment::table::{Table, num, percent};
use serde_json::{Value as Json, json};

/// The values of the tuned parameters that are active in `config` and differ from `base`.
pub fn changes(params: &[&str], base: &Config, config: &Config) -> Vec<(&'static str, Value)> {
    params
        .iter()
        .filter_map(|n| registry::find(n))
        .filter(|p| p.is_active(config) && p.differs(config, base))
        .map(|p| (p.name, p.get(config)))
        .collect()
}

/// `name=value …`, or `as the base`.
pub fn changes_text(changes: &[(&str, Value)]) -> String {
    if changes.is_empty() {
        return "as the base".into();
    }
    changes
        .iter()
        .map(|(p, v)| format!("{p}={v}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn base(t: &Tuned) -> &Config {
    &t.candidates[0].config
}

fn origin_text(c: &Candidate) -> String {
    match &c.origin {
        Origin::Base => "base".into(),
        Origin::Preset(file) => format!("from {file}"),
        Origin::Uniform => "uniform".into(),
        Origin::Child { parent } => format!("around #{parent}"),
        Origin::Step => "step".into(),
    }
}

/// The dropping rule, in the log's header (and the README's words).
pub const RULE: &str = "rule: the Friedman test with Conover's post-hoc finds who ranks \
worse than the best-ranked candidate, block by block (a block: one map, one seed); such a \
candidate is dropped only when the best-ranked one is also better by the objective's means \
over their common rounds, because the winner is chosen by those means — one that ranks \
worse yet is not worse by means is kept (\"kept …: worse by ranks\"), in every race and in \
the post-selection race";

/// The legend of the rounds' markers (irace's).
pub const MARKERS: &str = "markers: |x| no test; |-| the test dropped some; |!| the test \
found some worse but they were kept (elites on rounds they had run, or not worse by means); \
|=| the test found none worse; |.| every alive candidate an elite replaying its rounds. \
Kendall's W: how alike the blocks rank the candidates (1: every map and seed agrees, 0: \
they cancel out)";

/// What the goal ranks by, in words.
pub fn goal_text(goal: &Goal) -> String {
    match goal {
        Goal::Lexicographic => {
            "success rate, then mean length, mean turns, mean convergence iteration".into()
        }
        Goal::Weighted { gap, turns, cost } => format!(
            "success rate, then {gap}·gap + {turns}·turns + {cost}·moves per run, each over the \
base's mean on the run's map (weighted:{gap},{turns},{cost})"
        ),
        Goal::Pareto => format!(
            "success rate, then non-domination in gap %, turns and moves per run (pareto: a \
block ranks runs by their non-dominated depth; a candidate is dropped only when the best one \
dominates it; the tune ends with at most {MAX_FRONT} non-dominated elites)"
        ),
    }
}

/// A candidate's gap and cost as the log shows them (its turns are in [`objective_text`]).
pub fn objectives_text(o: &Objectives) -> String {
    format!(
        "gap {:>7}%  moves {:>9}",
        num(o.gap, 2),
        format!("{:.0}", o.cost)
    )
}

fn objectives(t: &Tuned, c: usize, rounds: usize) -> Objectives {
    judged_objectives(&t.candidates[c], rounds, &t.scorer, &t.optima)
}

/// One objective as the log shows it.
pub fn objective_text(o: &Objective) -> String {
    format!(
        "success {:>4}  mean length {:>9}  turns {:>6}  conv {:>6}",
        percent(o.success_rate),
        num(Some(o.length), 4),
        num(Some(o.turns), 2),
        num(Some(o.convergence), 2)
    )
}

fn objective(t: &Tuned, c: usize, rounds: usize) -> Objective {
    let runs: Vec<_> = t.candidates[c].results[..rounds]
        .iter()
        .flat_map(|row| row.iter().enumerate())
        .map(|(map, o)| t.scorer.judge(o, map))
        .collect();
    Objective::of(&runs)
}

fn ids(list: &[usize]) -> String {
    list.iter()
        .map(|c| format!("#{c}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The race log.
pub fn race_log(t: &Tuned) -> String {
    let p = &t.plan;
    let mut out = format!(
        "tune over {} map(s): {}\nspace: {} parameter(s): {}\n",
        t.instances.len(),
        t.instances.join(", "),
        t.params.len(),
        t.params.join(", ")
    );
    out += &format!(
        "budget {} runs, seed {}; round r runs every map once with colony seed {} + r\n",
        p.budget, t.seed, t.seed
    );
    out += &format!(
        "plan (irace): about {} races, {} elites, first test after {} round(s), {} runs kept \
         for the post-selection race\n",
        p.races, p.min_survivors, p.first_test_rounds, p.post_budget
    );
    out += &format!("objective: {}\n", goal_text(&t.goal));
    out += &format!("{RULE}\n{MARKERS}\n");
    if let Some(s) = t.scorer.max_seconds {
        out += &format!("a run slower than {s} s counts as not found\n");
    }
    if let Some(x) = t.scorer.max_slowdown {
        out += &format!(
            "a run with more than {x} × the base's moves on its map counts as not found; the \
             base's moves per run over its first {} round(s): {}\n",
            p.first_test_rounds,
            t.scorer.reference.as_ref().map_or("-".into(), |r| r
                .iter()
                .map(|m| format!("{m:.0}"))
                .collect::<Vec<_>>()
                .join(", "))
        );
    }
    for (j, race) in t.races.iter().enumerate() {
        let new: Vec<usize> = race
            .entrants
            .iter()
            .copied()
            .filter(|&c| t.candidates[c].born == j + 1)
            .collect();
        out += &format!(
            "race {}: {} candidates ({} new), budget {} runs\n",
            j + 1,
            race.entrants.len(),
            new.len(),
            race.budget
        );
        let elites: Vec<usize> = race
            .entrants
            .iter()
            .copied()
            .filter(|c| !new.contains(c))
            .collect();
        if !elites.is_empty() {
            out += &format!("  elites of race {}: {}\n", j, ids(&elites));
        }
        for &c in &new {
            let cand = &t.candidates[c];
            out += &format!(
                "  #{:<4} {}: {}\n",
                c,
                origin_text(cand),
                changes_text(&changes(&t.params, base(t), &cand.config))
            );
        }
        out += &race_body(t, race);
    }
    match t.end {
        End::Budget => {
            out += "races ended: the budget left pays for no race with more candidates than the elites\n"
        }
        End::Converged => {
            out +=
                "races ended: sampling converged (every new draw was a candidate already raced)\n"
        }
    }
    if let Some(post) = &t.post {
        out += &format!(
            "post-selection among {}, budget {} runs\n",
            ids(&post.entrants),
            post.budget
        );
        out += &race_body(t, post);
    }
    if t.goal == Goal::Pareto {
        out += &format!(
            "front: {} non-dominated elite(s) at the best success rate: {}\n",
            t.front.len(),
            ids(&t.front)
        );
    }
    let w = t.winner();
    out += &format!(
        "winner #{} ({}, race {}): {}\n  over its {} round(s): {}\nruns used: {} of {}\n",
        w.id,
        origin_text(w),
        w.born,
        changes_text(&changes(&t.params, base(t), &w.config)),
        w.rounds(),
        objective_text(&objective(t, w.id, w.rounds())),
        t.runs_used,
        p.budget
    );
    out
}

fn race_body(t: &Tuned, race: &RaceRecord) -> String {
    let mut out = String::new();
    for r in &race.rounds {
        out += &format!(
            "  |{}| round {} (seed {}): {} alive, {} ran, {} runs used",
            r.marker(),
            r.round + 1,
            t.seed.wrapping_add(r.round as u64),
            r.alive,
            r.ran,
            r.runs_used
        );
        if let Some(test) = &r.test {
            if test.statistic > test.threshold {
                out += &format!(
                    "; Friedman T = {:.3} > {:.3}, critical rank-sum difference {:.3}",
                    test.statistic, test.threshold, test.critical_difference
                );
            } else {
                out += &format!(
                    "; Friedman T = {:.3} ≤ {:.3}",
                    test.statistic, test.threshold
                );
            }
            out += &format!("; Kendall's W = {}", num(test.kendall_w, 3));
        }
        out += "\n";
        let list = |v: &[(usize, f64)]| v.iter().map(|(c, _)| *c).collect::<Vec<_>>();
        if !r.dropped.is_empty() {
            out += &format!("    dropped {}\n", ids(&list(&r.dropped)));
        }
        if !r.spared.is_empty() {
            out += &format!(
                "    kept {}: worse by ranks, {}\n",
                ids(&list(&r.spared)),
                match t.goal {
                    Goal::Lexicographic => "not worse by mean objective",
                    Goal::Weighted { .. } => "not worse by mean weighted score",
                    Goal::Pareto => "not dominated by the best-ranked candidate's means",
                }
            );
        }
        if !r.protected.is_empty() {
            out += &format!(
                "    kept {}: elites, the race is still on rounds they had run\n",
                ids(&r.protected)
            );
        }
    }
    out += &format!(
        "  survivors, best first over their {} common round(s):\n",
        race.common_rounds
    );
    for &c in &race.survivors {
        out += &format!(
            "    #{:<4} {}  {}\n",
            c,
            objective_text(&objective(t, c, race.common_rounds)),
            objectives_text(&objectives(t, c, race.common_rounds))
        );
    }
    out
}

pub fn objective_json(o: &Objective) -> Json {
    let finite = |v: f64| v.is_finite().then_some(v);
    json!({
        "runs": o.runs,
        "success_rate": o.success_rate,
        "length": finite(o.length),
        "turns": finite(o.turns),
        "convergence": finite(o.convergence),
    })
}

fn race_json(t: &Tuned, race: &RaceRecord) -> Json {
    let rounds: Vec<Json> = race
        .rounds
        .iter()
        .map(|r| {
            json!({
                "round": r.round,
                "seed": t.seed.wrapping_add(r.round as u64),
                "alive": r.alive,
                "ran": r.ran,
                "runs_used": r.runs_used,
                "marker": r.marker().to_string(),
                "kendall_w": r.test.as_ref().and_then(|x| x.kendall_w),
                "statistic": r.test.as_ref().map(|x| x.statistic),
                "threshold": r.test.as_ref().map(|x| x.threshold),
                "dropped": r.dropped.iter().map(|d| d.0).collect::<Vec<_>>(),
                "spared": r.spared.iter().map(|d| d.0).collect::<Vec<_>>(),
                "protected": r.protected,
            })
        })
        .collect();
    json!({
        "budget": race.budget,
        "runs": race.runs,
        "entrants": race.entrants,
        "rounds": rounds,
        "survivors": race.survivors,
        "common_rounds": race.common_rounds,
    })
}

/// The front: each member's values, objectives over the rounds the front holds in common,
/// and preset (a lexicographic or weighted tune's front is its winner).
pub fn front_json(t: &Tuned) -> Json {
    let rounds = front_rounds(t);
    let rows: Vec<Json> = t
        .front
        .iter()
        .map(|&c| {
            let o = objectives(t, c, rounds);
            json!({
                "id": c,
                "values": changes_json(&changes(&t.params, base(t), &t.candidates[c].config)),
                "rounds": rounds,
                "success_rate": o.success_rate,
                "gap_percent": o.gap,
                "turns": o.turns,
                "moves_per_run": o.cost,
                "preset": config_json(&t.candidates[c].config),
            })
        })
        .collect();
    json!(rows)
}

/// The rounds every member of the front holds.
pub fn front_rounds(t: &Tuned) -> usize {
    t.front
        .iter()
        .map(|&c| t.candidates[c].rounds())
        .min()
        .unwrap_or(0)
}

/// The front as a table: each member's changes and its three objectives.
pub fn front_table(t: &Tuned, files: &[String]) -> String {
    let rounds = front_rounds(t);
    let mut table = Table::new(
        &[
            "#",
            "preset",
            "success",
            "gap %",
            "turns",
            "moves/run",
            "values",
        ],
        2,
    );
    for (k, &c) in t.front.iter().enumerate() {
        let o = objectives(t, c, rounds);
        table.push(vec![
            format!("#{c}"),
            files.get(k).cloned().unwrap_or_default(),
            percent(o.success_rate),
            num(o.gap, 2),
            num(o.turns, 2),
            format!("{:.0}", o.cost),
            changes_text(&changes(&t.params, base(t), &t.candidates[c].config)),
        ]);
    }
    format!(
        "front over the {rounds} round(s) its members hold in common: none of them is \
dominated by another in gap %, turns and moves per run\n{}",
        table.render()
    )
}

/// The values of `changes` as a JSON object.
pub fn changes_json(changes: &[(&str, Value)]) -> Json {
    changes
        .iter()
        .map(|(p, v)| (p.to_string(), json!(v)))
        .collect::<serde_json::Map<_, _>>()
        .into()
}

/// The tune as JSON: plan, races, post-selection and the winner.
pub fn tune_json(t: &Tuned) -> Json {
    let w = t.winner();
    let candidates: Vec<Json> = t
        .candidates
        .iter()
        .map(|c| {
            json!({
                "id": c.id,
                "race": c.born,
                "origin": origin_text(c),
                "values": changes_json(&changes(&t.params, base(t), &c.config)),
            })
        })
        .collect();
    json!({
        "budget": t.plan.budget,
        "runs_used": t.runs_used,
        "params": t.params,
        "instances": t.instances,
        "seed": t.seed,
        "max_seconds_per_run": t.scorer.max_seconds,
        "max_slowdown": t.scorer.max_slowdown,
        "reference_moves": t.scorer.reference,
        "plan": {
            "races": t.plan.races,
            "elites": t.plan.min_survivors,
            "first_test_rounds": t.plan.first_test_rounds,
            "post_selection_budget": t.plan.post_budget,
        },
        "candidates": candidates,
        "races": t.races.iter().map(|r| race_json(t, r)).collect::<Vec<_>>(),
        "end": match t.end { End::Budget => "budget", End::Converged => "converged" },
        "post_selection": t.post.as_ref().map(|r| race_json(t, r)),
        "elites": t.elites,
        "objective": t.goal.text(),
        "front": front_json(t),
        "winner": {
            "id": w.id,
            "values": changes_json(&changes(&t.params, base(t), &w.config)),
            "objective": objective_json(&objective(t, w.id, w.rounds())),
            "preset": config_json(&w.config),
        },
        "seeds": t.winner_seeds(),
    })
}

/// The base and the winner map by map (then all maps pooled): success rate, mean gap of
/// the found paths above A*, time and ant moves per run.
pub fn maps_table(base_label: &str, base: &[MapResult], winner: &[MapResult]) -> String {
    let b = |what: &str| format!("{base_label} {what}");
    let header = [
        "map".to_string(),
        "A*".into(),
        b("success"),
        b("gap %"),
        "winner success".into(),
        "winner gap %".into(),
        b("time/run"),
        "winner time/run".into(),
        b("moves/run"),
        "winner moves/run".into(),
    ];
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut table = Table::new(&header, 1);
    let pooled = (MapResult::pooled(base), MapResult::pooled(winner));
    for (b, w) in base
        .iter()
        .zip(winner)
        .chain(std::iter::once((&pooled.0, &pooled.1)))
    {
        table.push(vec![
            b.map.clone(),
            num(b.optimum, 4),
            percent(b.success_rate()),
            num(b.mean_gap, 2),
            percent(w.success_rate()),
            num(w.mean_gap, 2),
            ms(b.seconds_per_run),
            ms(w.seconds_per_run),
            format!("{:.0}", b.moves_per_run),
            format!("{:.0}", w.moves_per_run),
        ]);
    }
    table.render()
}

fn ms(seconds: f64) -> String {
    format!("{:.1} ms", seconds * 1000.0)
}

/// [`maps_table`] as JSON: one object per map and `"all"`.
pub fn maps_json(base: &[MapResult], winner: &[MapResult]) -> Json {
    let one = |r: &MapResult| {
        json!({
            "runs": r.runs,
            "success_rate": r.success_rate(),
            "mean_gap_percent": r.mean_gap,
            "mean_length": r.mean_length,
            "seconds_per_run": r.seconds_per_run,
            "moves_per_run": r.moves_per_run,
        })
    };
    let rows: Vec<Json> = base
        .iter()
        .zip(winner)
        .map(|(b, w)| json!({"map": b.map, "optimum": b.optimum, "base": one(b), "winner": one(w)}))
        .collect();
    json!({
        "maps": rows,
        "all": {"base": one(&MapResult::pooled(base)), "winner": one(&MapResult::pooled(winner))},
    })
}

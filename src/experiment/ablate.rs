//! Ablation, as irace's `ablation()` does it (Fawcett and Hoos, "Analysing differences
//! between algorithm configurations through ablation", J. Heuristics 22, 2016): walk from
//! one configuration (`from`, e.g. msaaco) to another (`to`, e.g. a tuned preset) one
//! change at a time, each step keeping the change that helps most.
//!
//! A change is one registry entry set to `to`'s value. An entry that matters only under a
//! switch that is off in the current configuration is no change of its own: it moves with
//! its switch (turning `adaptive_heuristic` on also brings `to`'s a, w_hmax, …), and one
//! that `to` does not use at all is never a change. A change that would make a forbidden
//! combination (`w_hmin > w_hmax`) is not tried. Every step races the possible changes on
//! the same instances — every map, colony seeds `seed, seed + 1, …`, one round per seed —
//! with the Friedman test of [`super::tune::race`], and the best survivor by mean
//! objective runs every round: its contribution is its objective minus the previous step's
//! on the same runs.

use super::table::{Table, num, percent};
use super::tune::race::{Bench, Objective, Origin, Rules, TuneError};
use super::tune::{MapResult, by_map, summarise};
use super::{Control, Problem};
use crate::colony::Config;
use crate::colony::registry::{self, PARAMS, ParamSpec, Value};

/// How to ablate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AblateSpec {
    /// Rounds (colony seeds) per step: every configuration runs each map this often.
    pub runs: usize,
    pub seed: u64,
    /// Instances before a candidate change can be dropped.
    pub first_test: usize,
}

/// One entry's move: (name, from, to).
pub type Move = (&'static str, Value, Value);

/// One step of the path.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The entry changed first, then those that moved with it. Empty for the start.
    pub change: Vec<Move>,
    pub config: Config,
    pub objective: Objective,
    /// Per map, and pooled as the last element.
    pub maps: Vec<MapResult>,
    /// Changes raced at this step (the one kept included).
    pub tried: usize,
}

impl Step {
    pub fn pooled(&self) -> &MapResult {
        &self.maps[self.maps.len() - 1]
    }
}

/// The walk from `from` to `to`.
#[derive(Clone, Debug, PartialEq)]
pub struct Ablation {
    pub steps: Vec<Step>,
    pub runs_used: usize,
    pub seeds: Vec<u64>,
    /// Entries that still differ at the end: ones `to` never reads.
    pub unused: Vec<&'static str>,
}

/// The possible changes from `current` towards `to` (see the module doc), each with the
/// configuration it leads to.
pub fn changes(current: &Config, to: &Config) -> Vec<(Vec<Move>, Config)> {
    let differs = |p: &ParamSpec| p.differs(current, to);
    let mut out = Vec::new();
    for p in PARAMS.iter().filter(|p| differs(p) && p.is_active(to)) {
        if p.condition.is_some_and(|c| !c.holds(current)) {
            continue; // moves with its switch
        }
        let mut moves = vec![(p.name, p.get(current), p.get(to))];
        moves.extend(
            PARAMS
                .iter()
                .filter(|q| q.condition.is_some_and(|c| c.param == p.name) && differs(q))
                .map(|q| (q.name, q.get(current), q.get(to))),
        );
        let config = apply(current, &moves);
        if config.validate().is_ok() {
            out.push((moves, config));
        }
    }
    if out.is_empty() {
        // Every single change is forbidden alone: make them together.
        let moves: Vec<Move> = PARAMS
            .iter()
            .filter(|p| differs(p) && p.is_active(to))
            .map(|p| (p.name, p.get(current), p.get(to)))
            .collect();
        if !moves.is_empty() {
            let config = apply(current, &moves);
            out.push((moves, config));
        }
    }
    out
}

fn apply(config: &Config, moves: &[Move]) -> Config {
    let mut c = config.clone();
    for &(name, _, value) in moves {
        if let Some(p) = registry::find(name) {
            let _ = p.put(&mut c, value);
        }
    }
    c
}

/// Walks from `from` to `to` on `instances` (see the module doc).
pub fn ablate(
    instances: &[Problem],
    from: &Config,
    to: &Config,
    spec: AblateSpec,
    control: Control<'_>,
) -> Result<Ablation, TuneError> {
    if instances.is_empty() {
        return Err(TuneError::Spec("--maps: give at least one map".into()));
    }
    if spec.runs == 0 {
        return Err(TuneError::Spec("--runs 0: must be at least 1".into()));
    }
    if from.params.diagonal != to.params.diagonal {
        return Err(TuneError::Spec(format!(
            "--to: diagonal = {} but --from has {}; the diagonal rule changes the problem, \
             not the colony, so both must have the same",
            to.params.diagonal.name(),
            from.params.diagonal.name()
        )));
    }
    let m = instances.len();
    let mut bench = Bench::new(instances, spec.seed, control);
    let mut current = bench.add(from.clone(), Origin::Preset("from".into()), 0, Vec::new())?;
    bench.complete(current, spec.runs)?;
    let step = |bench: &Bench<'_>, c: usize, change: Vec<Move>, tried: usize| {
        let cand = &bench.candidates[c];
        let mut maps = summarise(instances, &cand.config, &by_map(cand, m));
        maps.push(MapResult::pooled(&maps));
        Step {
            change,
            config: cand.config.clone(),
            objective: bench.objective(c, spec.runs),
            maps,
            tried,
        }
    };
    let mut steps = vec![step(&bench, current, Vec::new(), 0)];
    loop {
        let options = changes(&bench.candidates[current].config, to);
        if options.is_empty() {
            break;
        }
        let mut ids = Vec::new();
        let mut moves = Vec::new();
        for (change, config) in options {
            ids.push(bench.add(config, Origin::Step, 0, Vec::new())?);
            moves.push(change);
        }
        let best = if ids.len() == 1 {
            ids[0]
        } else {
            let rules = Rules {
                budget: usize::MAX,
                first_test: spec.first_test.div_ceil(m),
                min_survivors: 1,
                max_rounds: Some(spec.runs),
                elitist: false,
            };
            bench.race(ids.clone(), rules)?.survivors[0]
        };
        bench.complete(best, spec.runs)?;
        let i = ids.iter().position(|&c| c == best).unwrap_or(0);
        steps.push(step(&bench, best, moves.swap_remove(i), ids.len()));
        current = best;
    }
    let last = &bench.candidates[current].config;
    Ok(Ablation {
        unused: PARAMS
            .iter()
            .filter(|p| p.differs(last, to))
            .map(|p| p.name)
            .collect(),
        steps,
        runs_used: bench.runs_used,
        seeds: super::seeds(spec.seed, spec.runs).collect(),
    })
}

fn moves_text(moves: &[Move]) -> String {
    let one = |(n, a, b): &Move| format!("{n}: {a} → {b}");
    match moves.split_first() {
        None => String::new(),
        Some((first, [])) => one(first),
        Some((first, rest)) => format!(
            "{} (with {})",
            one(first),
            rest.iter().map(one).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// The path as a table: each step's change, its objective and its contribution (the
/// difference to the step before, on the same runs).
pub fn table(a: &Ablation, from: &str, to: &str) -> String {
    let mut t = Table::new(
        &[
            "step",
            "change",
            "success",
            "mean length",
            "gap %",
            "time/run",
            "moves/run",
            "Δ success",
            "Δ mean length",
            "Δ gap %",
        ],
        2,
    );
    let signed = |v: Option<f64>, digits: usize| match v {
        Some(v) if v.is_finite() => format!("{v:+.digits$}"),
        _ => "-".into(),
    };
    for (i, s) in a.steps.iter().enumerate() {
        let pooled = s.pooled();
        let (ds, dl, dg) = match i.checked_sub(1).map(|j| &a.steps[j]) {
            None => ("".into(), "".into(), "".into()),
            Some(prev) => (
                signed(
                    Some((s.objective.success_rate - prev.objective.success_rate) * 100.0),
                    1,
                ),
                signed(Some(s.objective.length - prev.objective.length), 4),
                signed(
                    pooled
                        .mean_gap
                        .zip(prev.pooled().mean_gap)
                        .map(|(a, b)| a - b),
                    2,
                ),
            ),
        };
        t.push(vec![
            i.to_string(),
            if i == 0 {
                format!("{from} (start)")
            } else {
                moves_text(&s.change)
            },
            percent(s.objective.success_rate),
            num(Some(s.objective.length), 4),
            num(pooled.mean_gap, 2),
            format!("{:.1} ms", pooled.seconds_per_run * 1000.0),
            format!("{:.0}", pooled.moves_per_run),
            ds,
            dl,
            dg,
        ]);
    }
    let mut out = t.render();
    if !a.unused.is_empty() {
        out += &format!(
            "{to} also differs in {}, which it never reads (their switch is off)\n",
            a.unused.join(", ")
        );
    }
    out
}

/// The path as JSON.
pub fn json(a: &Ablation, from: &str, to: &str) -> serde_json::Value {
    use serde_json::json;
    let finite = |v: f64| v.is_finite().then_some(v);
    let steps: Vec<serde_json::Value> = a
        .steps
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let pooled = s.pooled();
            let prev = i.checked_sub(1).map(|j| &a.steps[j]);
            json!({
                "step": i,
                "change": s.change.iter().map(|(n, a, b)| json!({"name": n, "from": a, "to": b})).collect::<Vec<_>>(),
                "tried": s.tried,
                "objective": super::tune::log::objective_json(&s.objective),
                "mean_gap_percent": pooled.mean_gap,
                "seconds_per_run": pooled.seconds_per_run,
                "moves_per_run": pooled.moves_per_run,
                "delta": prev.map(|p| json!({
                    "success_rate": s.objective.success_rate - p.objective.success_rate,
                    "mean_length": finite(s.objective.length - p.objective.length),
                    "mean_gap_percent": pooled.mean_gap.zip(p.pooled().mean_gap).map(|(a, b)| a - b),
                })),
                "maps": s.maps[..s.maps.len() - 1].iter().map(|r| json!({
                    "map": r.map,
                    "success_rate": r.success_rate(),
                    "mean_gap_percent": r.mean_gap,
                })).collect::<Vec<_>>(),
                "preset": super::output::config_json(&s.config),
            })
        })
        .collect();
    json!({
        "from": from,
        "to": to,
        "seeds": a.seeds,
        "runs_used": a.runs_used,
        "steps": steps,
        "unused": a.unused,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::{DeadEnd, Deposit};
    use crate::experiment::testing::{paper20, small};

    #[test]
    fn a_switch_brings_the_values_it_conditions_and_unused_values_never_move() {
        let from = small("aco2"); // guidance + adaptive, no deterministic transition
        let mut to = small("msaaco");
        to.params.q0_initial = 0.8; // conditioned on deterministic_transition (off in aco2)
        to.params.alpha = 2.0;
        let mut only_to = to.clone();
        only_to.strategies.adaptive_heuristic = false;
        only_to.params.a = 5.0; // unused by `only_to`: never a change
        let options = changes(&from, &to);
        let names: Vec<&str> = options.iter().map(|(m, _)| m[0].0).collect();
        assert!(names.contains(&"alpha") && names.contains(&"deterministic_transition"));
        assert!(
            !names.contains(&"q0_initial"),
            "moves with its switch: {names:?}"
        );
        let (moves, config) = options
            .iter()
            .find(|(m, _)| m[0].0 == "deterministic_transition")
            .unwrap();
        assert!(moves.iter().any(|m| m.0 == "q0_initial"), "{moves:?}");
        assert_eq!(config.params.q0_initial, 0.8);
        let names: Vec<&str> = changes(&from, &only_to)
            .iter()
            .map(|(m, _)| m[0].0)
            .collect();
        assert!(!names.contains(&"a"), "{names:?}");
        assert!(names.contains(&"adaptive_heuristic"));
    }

    #[test]
    fn a_forbidden_single_change_is_not_tried() {
        let mut from = small("msaaco");
        (from.params.w_hmin, from.params.w_hmax) = (0.1, 0.3);
        let mut to = from.clone();
        (to.params.w_hmin, to.params.w_hmax) = (0.5, 0.9);
        let names: Vec<&str> = changes(&from, &to).iter().map(|(m, _)| m[0].0).collect();
        assert_eq!(
            names,
            ["w_hmax"],
            "w_hmin = 0.5 alone would exceed w_hmax = 0.3"
        );
    }

    #[test]
    fn the_walk_ends_at_the_target_one_entry_at_a_time() {
        let from = small("msaaco");
        let mut to = from.clone();
        to.strategies.dead_end = DeadEnd::Backtrack;
        to.strategies.deposit = Deposit::All;
        to.params.rho = 0.5;
        let spec = AblateSpec {
            runs: 4,
            seed: 3,
            first_test: 5,
        };
        let a = ablate(&[paper20()], &from, &to, spec, Control::none()).unwrap();
        assert_eq!(a.steps.len(), 4, "start + three changes");
        assert_eq!(a.steps.last().unwrap().config, to);
        assert!(a.unused.is_empty());
        let tried: Vec<usize> = a.steps.iter().map(|s| s.tried).collect();
        assert_eq!(tried, [0, 3, 2, 1]);
        for s in &a.steps {
            assert_eq!(s.objective.runs, 4, "every step on the same 4 runs");
        }
        // Each step's objective is what the configuration does on those seeds.
        let check = crate::experiment::tune::run_each(
            &[paper20()],
            &[&a.steps[2].config],
            &a.seeds,
            Control::none(),
        )
        .unwrap();
        assert_eq!(
            Objective::of(&check[0][0]).length,
            a.steps[2].objective.length
        );
        let bad = ablate(
            &[paper20()],
            &from,
            &Config {
                params: crate::colony::Params {
                    diagonal: crate::grid::Diagonal::Always,
                    ..from.params.clone()
                },
                ..from.clone()
            },
            spec,
            Control::none(),
        );
        assert!(matches!(bad, Err(TuneError::Spec(m)) if m.starts_with("--to: diagonal")));
    }
}

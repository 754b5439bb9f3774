//! `antlab path` (SPEC 7): plan one path with a classical baseline and print it as a table
//! row or as one JSON object (an array with `--algo all`).

use super::common::{MapArgs, budget_or, budget_parts, load_config};
use super::{CliResult, bad, emit};
use antlab::colony::{Budget, Config, DeadEnd, GuidedOptimum, GuidedOutcome, guided_optimum};
use antlab::experiment::output::map_json;
use antlab::grid::{Diagonal, Neighbourhood, Problem, turns};
use antlab::search::{Algo, SearchResult, plan, plan_with};
use clap::Args;
use serde_json::{Value, json};
use std::str::FromStr;

#[derive(Args, Debug, Default)]
#[command(after_help = "Examples:\n  \
antlab path --map maps/paper20.txt --algo jps\n  \
antlab path --map maps/paper20.txt --algo all --diagonal always\n  \
antlab path --map arena.map --start 3,4 --target 40,30 --algo astar --json\n  \
antlab path --scen arena.map.scen --scen-index 17 --algo fewest-turns\n  \
antlab path --map maps/u-trap.txt --algo guided --preset msaaco --budget 200000,10s\n\n\
A*, Dijkstra, JPS and fewest-turns return a shortest path; BFS the fewest steps; best-first \
and Trace need not be optimal. An unreachable target prints found = no (exit 0).\n\n\
guided: the guided optimum (SPEC 3), the shortest walk an ant can make under the preset's \
direction guidance and diagonal rule with dead_end = die: exact, or a proven lower bound \
when the budget runs out; `found = no` with exact = yes means every guided walk dies.")]
pub struct PathArgs {
    #[command(flatten)]
    pub problem: MapArgs,
    /// Planner: astar, dijkstra, bfs, best-first, jps, trace, fewest-turns, all (the seven,
    /// one row each), or guided (the guided optimum of --preset)
    #[arg(long, short = 'a', value_name = "ALGO", default_value = "astar")]
    pub algo: AlgoChoice,
    /// When a diagonal step is allowed: no-corner-cut (both orthogonal neighbours free),
    /// one-free, always (only the destination free) or never (4-connected). Default
    /// no-corner-cut; with --algo guided the preset's
    #[arg(long, value_name = "RULE")]
    pub diagonal: Option<Diagonal>,
    /// With --algo guided: the preset whose guidance is followed (a RON file or a shipped name)
    #[arg(long, short = 'p', value_name = "FILE|NAME", default_value = "msaaco")]
    pub preset: String,
    /// With --algo guided: override a preset field (repeatable), e.g. --set guidance_rule=either
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// With --algo guided: how much search before settling for a lower bound: STATES, a time
    /// as SECONDSs, or both as STATES,SECONDSs (default 1000000,30s)
    #[arg(long, value_name = "BUDGET", value_parser = parse_budget, allow_hyphen_values = true)]
    pub budget: Option<Budget>,
    /// Print JSON instead of a table: one object, or an array of objects with --algo all
    #[arg(long)]
    pub json: bool,
}

/// One planner, all the baselines, or the guided optimum.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgoChoice {
    All,
    One(Algo),
    Guided,
}

impl Default for AlgoChoice {
    fn default() -> Self {
        AlgoChoice::One(Algo::AStar)
    }
}

impl FromStr for AlgoChoice {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "all" => return Ok(AlgoChoice::All),
            "guided" => return Ok(AlgoChoice::Guided),
            _ => {}
        }
        s.parse::<Algo>()
            .map(AlgoChoice::One)
            .map_err(|e| format!("{e}, all or guided"))
    }
}

impl AlgoChoice {
    fn algos(self) -> Vec<Algo> {
        match self {
            AlgoChoice::All => Algo::ALL.to_vec(),
            AlgoChoice::One(a) => vec![a],
            AlgoChoice::Guided => Vec::new(),
        }
    }
}

/// `--budget`: `STATES`, `SECONDSs` or `STATES,SECONDSs`; a part left out keeps its default.
fn parse_budget(s: &str) -> Result<Budget, String> {
    Ok(budget_or(Budget::default(), budget_parts(s)?))
}

pub fn run(args: PathArgs) -> CliResult {
    if args.algo == AlgoChoice::Guided {
        return run_guided(args);
    }
    let diagonal = args.diagonal.unwrap_or_default();
    let problem = args.problem.load(diagonal)?;
    let grid = problem.grid();
    let nb = Neighbourhood::new(grid, diagonal);
    let results: Vec<SearchResult> = args
        .algo
        .algos()
        .into_iter()
        .map(|a| plan_with(a, grid, &nb, problem.start, problem.target))
        .collect();
    if args.json {
        let objects: Vec<Value> = results
            .iter()
            .map(|r| to_json(r, &problem, diagonal))
            .collect();
        let out = match (args.algo, objects.as_slice()) {
            (AlgoChoice::One(_), [one]) => one.clone(),
            _ => Value::Array(objects),
        };
        emit(&format!("{out}\n"))
    } else {
        emit(&table(&results, &problem, diagonal))
    }
}

/// The SPEC 7 object: algo, found, length, turns, expanded, path (only when found), plus
/// seconds, diagonal, start, target and the scenario's optimum when there is one.
fn to_json(r: &SearchResult, p: &Problem, rule: Diagonal) -> Value {
    let mut v = json!({
        "algo": r.algo.name(),
        "found": r.found,
        "length": r.length,
        "turns": r.turns,
        "expanded": r.expanded,
        "seconds": r.seconds,
        "diagonal": rule.name(),
        "start": [p.start.row, p.start.col],
        "target": [p.target.row, p.target.col],
    });
    if r.found {
        let cells: Vec<[usize; 2]> = r.path.iter().map(|q| [q.row, q.col]).collect();
        v["path"] = json!(cells);
    }
    if let Some(scen) = &p.source.scenario {
        v["scen_optimal"] = json!(scen.optimal);
    }
    v["map"] = map_json(p);
    v
}

/// The first line of a table: the map, its size, start and target, the diagonal rule.
fn header(p: &Problem, rule: Diagonal) -> String {
    format!("{}, diagonal {rule}\n", p.describe())
}

fn table(results: &[SearchResult], p: &Problem, rule: Diagonal) -> String {
    let mut out = header(p, rule);
    if let Some(scen) = &p.source.scenario {
        out += &format!("scenario optimum: {}\n", scen.optimal);
    }
    out += &format!(
        "{:<13} {:<5} {:>12} {:>6} {:>9} {:>11}\n",
        "algo", "found", "length", "turns", "expanded", "time"
    );
    for r in results {
        let (found, length, turns) = if r.found {
            ("yes", format!("{:.6}", r.length), r.turns.to_string())
        } else {
            ("no", "-".to_string(), "-".to_string())
        };
        out += &format!(
            "{:<13} {:<5} {:>12} {:>6} {:>9} {:>8.3} ms\n",
            r.algo.name(),
            found,
            length,
            turns,
            r.expanded,
            r.seconds * 1e3
        );
    }
    out
}

/// `--algo guided`: the guided optimum of the preset (with `--set` and `--diagonal`).
fn run_guided(args: PathArgs) -> CliResult {
    let (_, _, mut config) = load_config(&args.preset, &args.set)?;
    if let Some(d) = args.diagonal {
        config.params.diagonal = d;
    }
    config.validate().map_err(bad)?;
    let problem = args.problem.load(config.params.diagonal)?;
    let grid = problem.grid();
    let budget = args.budget.unwrap_or_default();
    let r = guided_optimum(grid, problem.start, problem.target, &config, &budget);
    let astar = plan(
        Algo::AStar,
        grid,
        problem.start,
        problem.target,
        config.params.diagonal,
    );
    if args.json {
        emit(&format!("{}\n", guided_json(&r, &problem, &config, &astar)))
    } else {
        emit(&guided_table(&r, &problem, &config, &astar))
    }
}

/// Why there is no walk, or what the result does not cover, in words (`None`: nothing).
fn guided_notes(r: &GuidedOptimum, config: &Config, astar: &SearchResult) -> Vec<String> {
    let mut notes = Vec::new();
    match &r.outcome {
        GuidedOutcome::EveryWalkDies if !astar.found => {
            notes.push("T is unreachable from S".to_string())
        }
        GuidedOutcome::EveryWalkDies => notes.push("every guided walk dies".to_string()),
        GuidedOutcome::Bound { .. } => notes.push(format!(
            "the budget ran out after {} states: the length is a proven lower bound",
            r.states
        )),
        GuidedOutcome::Exact(_) => {}
    }
    if !config.strategies.direction_guidance {
        notes.push("direction guidance is off: the guided optimum is the A* length".into());
    }
    if config.strategies.dead_end == DeadEnd::Backtrack {
        notes.push(
            "the preset has dead_end = backtrack; the guided optimum is defined under die \
             (SPEC 3), and a backtracking colony may beat it"
                .into(),
        );
    }
    notes
}

/// SPEC 7's path object plus exact, lower_bound, states, the guidance in force and A*.
fn guided_json(r: &GuidedOptimum, p: &Problem, config: &Config, astar: &SearchResult) -> Value {
    let s = &config.strategies;
    let walk = r.outcome.walk();
    let mut v = json!({
        "algo": "guided",
        "found": walk.is_some(),
        "length": walk.map_or(0.0, |w| w.length),
        "turns": walk.map_or(0, |w| turns(&w.path)),
        "expanded": r.expanded,
        "exact": r.outcome.is_exact(),
        "lower_bound": r.outcome.lower_bound(),
        "states": r.states,
        "seconds": r.seconds,
        "diagonal": config.params.diagonal.name(),
        "direction_guidance": s.direction_guidance,
        "guidance_rule": s.guidance_rule.name(),
        "guidance_reference": s.guidance_reference.name(),
        "dead_end": "die",
        "astar": astar.found.then_some(astar.length),
        "start": [p.start.row, p.start.col],
        "target": [p.target.row, p.target.col],
    });
    if let Some(w) = walk {
        let cells: Vec<[usize; 2]> = w.path.iter().map(|q| [q.row, q.col]).collect();
        v["path"] = json!(cells);
    }
    if let Some(scen) = &p.source.scenario {
        v["scen_optimal"] = json!(scen.optimal);
    }
    v["map"] = map_json(p);
    let notes = guided_notes(r, config, astar);
    if !notes.is_empty() {
        v["notes"] = json!(notes);
    }
    v
}

fn guided_table(r: &GuidedOptimum, p: &Problem, config: &Config, astar: &SearchResult) -> String {
    let s = &config.strategies;
    let mut out = header(p, config.params.diagonal);
    let guidance = if s.direction_guidance {
        format!(
            "guidance_rule {}, guidance_reference {}",
            s.guidance_rule, s.guidance_reference
        )
    } else {
        "direction guidance off".to_string()
    };
    out += &format!("guided optimum ({guidance}, dead_end die):\n");
    let a = astar.length;
    let above = |len: f64| {
        if astar.found && a > 0.0 {
            format!(" ({:.2} % above A* {a:.6})", (len - a) / a * 100.0)
        } else {
            String::new()
        }
    };
    out += &match &r.outcome {
        GuidedOutcome::Exact(w) => format!(
            "  length {:.6}, exact, {} turns{}\n",
            w.length,
            turns(&w.path),
            above(w.length)
        ),
        GuidedOutcome::EveryWalkDies => "  none: found = no, exact\n".to_string(),
        GuidedOutcome::Bound { lower_bound, best } => {
            let mut line = format!("  at least {lower_bound:.6}{}", above(*lower_bound));
            if let Some(w) = best {
                line += &format!("; shortest walk found {:.6}", w.length);
            }
            line + "\n"
        }
    };
    out += &format!(
        "  {} states, {} expanded, {:.3} ms\n",
        r.states,
        r.expanded,
        r.seconds * 1e3
    );
    for n in guided_notes(r, config, astar) {
        out += &format!("  note: {n}\n");
    }
    out
}

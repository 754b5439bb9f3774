//! `antlab path` (SPEC 7): plan one path with a classical baseline and print it as a table
//! row or as one JSON object (an array with `--algo all`).

use super::common::MapArgs;
use super::{CliResult, emit};
use antlab::experiment::output::map_json;
use antlab::grid::{Diagonal, Neighbourhood, Problem};
use antlab::search::{Algo, SearchResult, plan_with};
use clap::Args;
use serde_json::{Value, json};
use std::str::FromStr;

#[derive(Args, Debug, Default)]
#[command(after_help = "Examples:\n  \
antlab path --map maps/paper20.txt --algo jps\n  \
antlab path --map maps/paper20.txt --algo all --diagonal always\n  \
antlab path --map arena.map --start 3,4 --target 40,30 --algo astar --json\n  \
antlab path --scen arena.map.scen --scen-index 17 --algo fewest-turns\n\n\
A*, Dijkstra, JPS and fewest-turns return a shortest path; BFS the fewest steps; best-first \
and Trace need not be optimal. An unreachable target prints found = no (exit 0).")]
pub struct PathArgs {
    #[command(flatten)]
    pub problem: MapArgs,
    /// Planner: astar, dijkstra, bfs, best-first, jps, trace, fewest-turns, or all (one row each)
    #[arg(long, short = 'a', value_name = "ALGO", default_value = "astar")]
    pub algo: AlgoChoice,
    /// When a diagonal step is allowed: no-corner-cut (both orthogonal neighbours free),
    /// one-free, always (only the destination free) or never (4-connected)
    #[arg(long, value_name = "RULE", default_value_t = Diagonal::NoCornerCut)]
    pub diagonal: Diagonal,
    /// Print JSON instead of a table: one object, or an array of objects with --algo all
    #[arg(long)]
    pub json: bool,
}

/// One planner or all of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgoChoice {
    All,
    One(Algo),
}

impl Default for AlgoChoice {
    fn default() -> Self {
        AlgoChoice::One(Algo::AStar)
    }
}

impl FromStr for AlgoChoice {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.trim().eq_ignore_ascii_case("all") {
            return Ok(AlgoChoice::All);
        }
        s.parse::<Algo>()
            .map(AlgoChoice::One)
            .map_err(|e| format!("{e}, or all"))
    }
}

impl AlgoChoice {
    fn algos(self) -> Vec<Algo> {
        match self {
            AlgoChoice::All => Algo::ALL.to_vec(),
            AlgoChoice::One(a) => vec![a],
        }
    }
}

pub fn run(args: PathArgs) -> CliResult {
    let problem = args.problem.load(args.diagonal)?;
    let grid = problem.grid();
    let nb = Neighbourhood::new(grid, args.diagonal);
    let results: Vec<SearchResult> = args
        .algo
        .algos()
        .into_iter()
        .map(|a| plan_with(a, grid, &nb, problem.start, problem.target))
        .collect();
    if args.json {
        let objects: Vec<Value> = results
            .iter()
            .map(|r| to_json(r, &problem, args.diagonal))
            .collect();
        let out = match (args.algo, objects.as_slice()) {
            (AlgoChoice::One(_), [one]) => one.clone(),
            _ => Value::Array(objects),
        };
        emit(&format!("{out}\n"))
    } else {
        emit(&table(&results, &problem, args.diagonal))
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

fn table(results: &[SearchResult], p: &Problem, rule: Diagonal) -> String {
    let mut out = format!("{}, diagonal {rule}\n", p.describe());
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

//! Keeping a tuning log while the workbench runs: the workbench tells the [`Recorder`]
//! what it applied and where the colony was; the recorder keeps the entries and the map as
//! the log knows it, so the result it describes and the replay's are built the same way.

use super::{
    Change, End, Entry, LogValue, MapChange, MapRecord, ParamChange, Position, PresetLabel,
    ScenarioRecord, TuningLog, VERSION, canonical_hash,
};
use crate::colony::{Config, registry};
use crate::grid::{Grid, Map, Pos, Problem};
use std::path::PathBuf;

/// The log of one workbench session so far.
#[derive(Clone, Debug)]
pub struct Recorder {
    log: TuningLog,
    /// The problem as the log knows it now (after the map changes logged).
    problem: Problem,
    /// The problem the log began with (to know it again when map changes are taken out).
    first: Problem,
    /// Per entry: it started the run over.
    restarted: Vec<bool>,
}

impl Recorder {
    /// A log beginning with `problem`, `config` and `seed`, the preset named `preset`.
    pub fn new(problem: &Problem, preset: PresetLabel, config: &Config, seed: u64) -> Recorder {
        let s = &problem.source;
        let map = MapRecord {
            name: s.name.clone(),
            path: s.path.clone(),
            absolute: s
                .path
                .as_deref()
                .and_then(|p| std::fs::canonicalize(p).ok()),
            hash: s.hash.clone(),
            // Without a file the log carries the map itself.
            text: s.path.is_none().then(|| problem.map.to_text()),
            start: problem.start,
            target: problem.target,
            scenario: s.scenario.as_ref().map(|r| ScenarioRecord {
                file: r.file.clone(),
                index: r.index,
                optimal: r.optimal,
            }),
        };
        Recorder {
            log: TuningLog {
                version: VERSION,
                map,
                seed,
                end: End {
                    at: Position {
                        iteration: 1,
                        moves: 0,
                    },
                    preset: preset.clone(),
                },
                preset,
                config: config.clone(),
                changes: Vec::new(),
            },
            problem: problem.clone(),
            first: problem.clone(),
            restarted: Vec::new(),
        }
    }

    fn push(&mut self, at: Position, change: Change, restarted: bool) {
        self.log.changes.push(Entry { at, change });
        self.restarted.push(restarted);
    }

    /// The configuration went from `old` to `new` at `at` (`what`: the key or file that
    /// did it). Nothing is logged when no value differs. Returns true when it restarted the
    /// run.
    pub fn set(&mut self, at: Position, what: &str, old: &Config, new: &Config) -> bool {
        let params: Vec<ParamChange> = registry::differences(old, new)
            .into_iter()
            .map(|(spec, a, b)| ParamChange::new(spec, a, b))
            .collect();
        if params.is_empty() {
            return false;
        }
        let what = what.split(':').next().unwrap_or(what).trim().to_string();
        let change = Change::Set { what, params };
        let restarted = change.restarts();
        self.push(at, change, restarted);
        restarted
    }

    /// The run started over with `seed` at `at`.
    pub fn restart(&mut self, at: Position, seed: u64) {
        self.push(at, Change::Restart { seed }, true);
    }

    /// The colony was rebuilt at `at` on this map (edited, reloaded or another one),
    /// called `name`, with the file `path`; or, `live`, the map was edited under the run
    /// going on. Logged even when no cell differs (an edit undone within a frame): the
    /// rebuild restarted the run all the same.
    #[allow(clippy::too_many_arguments)]
    pub fn map(
        &mut self,
        at: Position,
        grid: &Grid,
        (start, target): (Pos, Pos),
        name: &str,
        path: Option<PathBuf>,
        live: bool,
    ) {
        let old = &self.problem;
        let same_size = old.grid().rows() == grid.rows() && old.grid().cols() == grid.cols();
        let cells: Vec<(Pos, bool)> = if same_size {
            (0..grid.len())
                .filter(|&i| old.grid().blocked()[i] != grid.blocked()[i])
                .map(|i| (grid.pos(i), grid.blocked()[i]))
                .collect()
        } else {
            Vec::new()
        };
        let map = Map::new(grid.clone(), Some(start), Some(target));
        let change = MapChange {
            name: name.to_string(),
            path,
            start,
            target,
            text: (!same_size).then(|| map.to_text()),
            cells,
            hash: canonical_hash(&map),
            live,
        };
        change
            .apply(&mut self.problem)
            .expect("a map the workbench runs on is a valid change");
        self.push(at, Change::Map(change), !live);
    }

    /// Every entry so far.
    pub fn entries(&self) -> &[Entry] {
        &self.log.changes
    }

    /// True when entry `i` started the run over.
    pub fn restarted(&self, i: usize) -> bool {
        self.restarted.get(i).copied().unwrap_or(false)
    }

    /// The entries made during the run under way (after the last restart).
    pub fn this_run(&self) -> &[Entry] {
        &self.log.changes[self.run_began()..]
    }

    /// Where the entries of the run under way begin.
    fn run_began(&self) -> usize {
        self.restarted.iter().rposition(|&r| r).map_or(0, |i| i + 1)
    }

    /// Takes the entries of the run under way after its first `keep` out of the log and
    /// returns them, oldest first: the workbench went back in the run to before them, and
    /// the log keeps what a replay to there needs. The problem as the log knows it goes
    /// back with any map change taken.
    pub fn take_after(&mut self, keep: usize) -> Vec<Entry> {
        let at = (self.run_began() + keep).min(self.log.changes.len());
        self.restarted.truncate(at);
        let taken = self.log.changes.split_off(at);
        if taken.iter().any(|e| matches!(e.change, Change::Map(_))) {
            self.problem = self.first.clone();
            for e in &self.log.changes {
                if let Change::Map(m) = &e.change {
                    m.apply(&mut self.problem)
                        .expect("a map change the log holds applies again");
                }
            }
        }
        taken
    }

    /// Puts an entry taken by [`Recorder::take_after`] back at the end of the log (the
    /// workbench went on along that history again).
    pub fn put_back(&mut self, entry: Entry) {
        if let Change::Map(m) = &entry.change {
            m.apply(&mut self.problem)
                .expect("a map change the log held applies again");
        }
        let restarted = entry.change.restarts();
        self.push(entry.at, entry.change, restarted);
    }

    /// The problem as the log knows it now.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The log as it would be saved now: ending at `at`, the preset named `preset`.
    pub fn log(&self, at: Position, preset: PresetLabel) -> TuningLog {
        let mut log = self.log.clone();
        log.end = End { at, preset };
        log
    }

    /// The starting point: map, seed, preset.
    pub fn start(&self) -> &TuningLog {
        &self.log
    }
}

impl MapChange {
    /// Applies the change to `problem` (its map, S, T and how it is named), checking the
    /// cells and the result's hash.
    pub fn apply(&self, problem: &mut Problem) -> Result<(), String> {
        let grid = match &self.text {
            Some(t) => {
                Map::parse(t, &self.name, crate::grid::MapFormat::Native)
                    .map_err(|e| e.to_string())?
                    .grid
            }
            None => {
                let mut g = problem.grid().clone();
                for &(p, blocked) in &self.cells {
                    if !g.contains(p) {
                        return Err(format!(
                            "cell {p} is outside the {}×{} map",
                            g.rows(),
                            g.cols()
                        ));
                    }
                    g.set_blocked(p, blocked);
                }
                g
            }
        };
        for (what, p) in [("S", self.start), ("T", self.target)] {
            if !grid.contains(p) || !grid.is_free(p) {
                return Err(format!("{what} {p} is outside the map or on an obstacle"));
            }
        }
        let map = Map::new(grid, Some(self.start), Some(self.target));
        let hash = canonical_hash(&map);
        if hash != self.hash {
            return Err(format!(
                "the map after this change has sha256 {hash}, the log says {}",
                self.hash
            ));
        }
        problem.map = map;
        problem.start = self.start;
        problem.target = self.target;
        problem.source = crate::grid::Source {
            name: self.name.clone(),
            path: self.path.clone(),
            hash,
            scenario: None,
            placed: false,
        };
        Ok(())
    }
}

impl std::fmt::Display for LogValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LogValue::Bool(b) => write!(f, "{b}"),
            LogValue::Int(i) => write!(f, "{i}"),
            LogValue::Float(x) => write!(f, "{x}"),
            LogValue::Text(t) => f.write_str(t),
        }
    }
}

impl Entry {
    /// One line for the workbench's list: where, and what changed.
    pub fn describe(&self) -> String {
        let what = match &self.change {
            Change::Set { what, params } => {
                let values: Vec<String> = params
                    .iter()
                    .map(|p| format!("{} {} → {}", p.param, p.old, p.new))
                    .collect();
                if params.len() == 1 {
                    values.join("")
                } else {
                    format!("{what}: {}", values.join(", "))
                }
            }
            Change::Restart { seed } => format!("restart, seed {seed}"),
            Change::Map(m) => match &m.text {
                Some(_) => format!(
                    "map {} ({}), S {} → T {}",
                    m.name, "replaced", m.start, m.target
                ),
                None => format!(
                    "map edit: {} cell{} changed, S {} → T {}",
                    m.cells.len(),
                    if m.cells.len() == 1 { "" } else { "s" },
                    m.start,
                    m.target
                ),
            },
        };
        format!(
            "k {:>3} · move {:>7} · {what}",
            self.at.iteration, self.at.moves
        )
    }
}

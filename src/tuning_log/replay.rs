//! Re-running a tuning log headless: the same map (its hash checked), seed and starting
//! configuration, each change applied at the position where the workbench applied it —
//! the colony is stepped there (whole iterations, then single moves), which gives the same
//! state however the workbench stepped (SPEC 3, "Reproducibility") — and the run taken to
//! where the log ends. Every way a log can disagree with the run names its place in the
//! file.

use super::locate::Step;
use super::{Change, LogFile, ParamChange, Position, PresetLabel, SourceError};
use crate::colony::{Colony, Config, Grain};
use crate::grid::{Endpoints, Map, MapFormat, Problem, Source, content_hash};
use std::path::{Path, PathBuf};

/// A replayed run: the colony where the log ends, what it ran on, how the preset was named.
#[derive(Debug)]
pub struct Replayed {
    pub colony: Colony,
    pub problem: Problem,
    pub preset: PresetLabel,
}

/// Why the colony could not be taken to a position.
enum Short {
    /// The run ended first.
    Ended(Position),
    /// The move count was reached in another iteration.
    Elsewhere(Position),
}

/// Steps `colony` to `to`: whole iterations up to its iteration, then single moves.
fn advance(colony: &mut Colony, to: Position) -> Result<(), Short> {
    while colony.current_iteration() < to.iteration && colony.step(Grain::Iteration) {}
    while colony.current_iteration() == to.iteration
        && colony.moves() < to.moves
        && colony.step(Grain::Move)
    {}
    let here = Position::of(colony);
    if here == to {
        Ok(())
    } else if colony.is_finished() && here.moves < to.moves {
        Err(Short::Ended(here))
    } else {
        Err(Short::Elsewhere(here))
    }
}

/// Replays `f` (a log read from a file in `dir`, where a relative map path is also looked
/// for when it is not found from the working directory).
pub fn replay(f: &LogFile, dir: Option<&Path>) -> Result<Replayed, SourceError> {
    let log = &f.log;
    let mut problem = load_problem(f, dir)?;
    let mut colony = Colony::new(
        problem.grid(),
        problem.start,
        problem.target,
        log.config.clone(),
        log.seed,
    )
    .map_err(|e| f.error_at(&[Step::Field("map")], e.to_string()))?;
    for (i, entry) in log.changes.iter().enumerate() {
        let here = |rest: &[Step<'static>]| {
            let mut path = vec![Step::Field("changes"), Step::Index(i)];
            path.extend_from_slice(rest);
            path
        };
        advance(&mut colony, entry.at)
            .map_err(|s| f.error_at(&here(&[Step::Field("at")]), short(entry.at, s)))?;
        match &entry.change {
            Change::Set { params, .. } => {
                let next = set_params(colony.config(), params).map_err(|(j, field, m)| {
                    let place = here(&[Step::Field("params"), Step::Index(j), Step::Field(field)]);
                    f.error_at(&place, m)
                })?;
                colony
                    .reconfigure(next)
                    .map_err(|e| f.error_at(&here(&[Step::Field("params")]), e.to_string()))?;
            }
            Change::Restart { seed } => colony.restart(*seed),
            Change::Map(m) if m.live => {
                m.apply(&mut problem)
                    .map_err(|e| f.error_at(&here(&[Step::Field("change")]), e))?;
                colony
                    .edit_map(problem.grid())
                    .map_err(|e| f.error_at(&here(&[Step::Field("change")]), e.to_string()))?;
            }
            Change::Map(m) => {
                m.apply(&mut problem)
                    .map_err(|e| f.error_at(&here(&[Step::Field("change")]), e))?;
                colony = Colony::new(
                    problem.grid(),
                    problem.start,
                    problem.target,
                    colony.config().clone(),
                    colony.seed(),
                )
                .map_err(|e| f.error_at(&here(&[Step::Field("change")]), e.to_string()))?;
            }
        }
    }
    advance(&mut colony, log.end.at).map_err(|s| {
        f.error_at(
            &[Step::Field("end"), Step::Field("at")],
            short(log.end.at, s),
        )
    })?;
    Ok(Replayed {
        colony,
        problem,
        preset: log.end.preset.clone(),
    })
}

/// `config` with the parameters of a [`Change::Set`] set to their new values, each found
/// at its old value first: what the change does, in a replay and when the workbench goes
/// along its history again. The error names the parameter (its index in `params`), the
/// field at fault and why.
pub fn set_params(
    config: &Config,
    params: &[ParamChange],
) -> Result<Config, (usize, &'static str, String)> {
    let mut next = config.clone();
    for (j, p) in params.iter().enumerate() {
        let (spec, old, new) = p.checked().map_err(|(field, m)| (j, field, m))?;
        let now = spec.get(&next);
        if now != old {
            return Err((
                j,
                "old",
                format!(
                    "{} is {now} here, the log says {old}: the log does not match this run",
                    spec.name
                ),
            ));
        }
        spec.put(&mut next, new)
            .map_err(|e| (j, "new", e.to_string()))?;
    }
    Ok(next)
}

fn short(to: Position, s: Short) -> String {
    match s {
        Short::Ended(end) => format!("{to} is past the end of the run (it ended at {end})"),
        Short::Elsewhere(here) => format!(
            "{to} does not occur in this run (the replay is at {here} there): the log does not match this run"
        ),
    }
}

/// The map the log starts on: its text, or its file (from the working directory, else
/// beside the log) with the hash checked; S and T as the log says.
fn load_problem(f: &LogFile, dir: Option<&Path>) -> Result<Problem, SourceError> {
    let m = &f.log.map;
    let diagonal = f.log.config.params.diagonal;
    let map_error = |e: String| f.error_at(&[Step::Field("map")], e);
    let mut problem = match (&m.text, &m.path) {
        (Some(text), _) => {
            let map = Map::parse(text, &m.name, MapFormat::Native)
                .map_err(|e| map_error(e.to_string()))?;
            let source = Source {
                name: m.name.clone(),
                path: m.path.clone(),
                hash: m.hash.clone(),
                scenario: None,
                placed: false,
            };
            Problem::new(
                map,
                source,
                Some(m.start),
                Some(m.target),
                diagonal,
                Endpoints::Require,
            )
            .map_err(|e| map_error(e.to_string()))?
        }
        (None, Some(path)) => {
            let (found, map) = find_map(path, m.absolute.as_deref(), dir, &m.hash)
                .map_err(|e| f.error_at(&[Step::Field("map"), Step::Field(e.0)], e.1))?;
            // The map is the one recorded: S and T are the log's own, checked as its fields.
            let name = found.display().to_string();
            for (field, p) in [("start", m.start), ("target", m.target)] {
                crate::grid::problem::check_endpoint(&map.grid, &name, field, p).map_err(|e| {
                    f.error_at(&[Step::Field("map"), Step::Field(field)], e.to_string())
                })?;
            }
            let source = Source {
                name,
                path: Some(found),
                hash: m.hash.clone(),
                scenario: None,
                placed: false,
            };
            Problem::new(
                map,
                source,
                Some(m.start),
                Some(m.target),
                diagonal,
                Endpoints::Require,
            )
            .map_err(|e| map_error(e.to_string()))?
        }
        (None, None) => {
            return Err(map_error("the map has neither a path nor its text".into()));
        }
    };
    // Named as the workbench named it, whichever way it was found.
    problem.source.name = m.name.clone();
    problem.source.path = m.path.clone();
    problem.source.scenario = m
        .scenario
        .as_ref()
        .map(|s| crate::grid::problem::ScenarioRef {
            file: s.file.clone(),
            index: s.index,
            optimal: s.optimal,
        });
    Ok(problem)
}

/// The file of the log's map: of `path` as given, `path` beside the log and where it was
/// when the log began (`absolute`), the first whose content hash is the log's (another map
/// of the same name in the working folder is passed over). Else the log's field to blame
/// and why, naming every file looked at.
fn find_map(
    path: &Path,
    absolute: Option<&Path>,
    dir: Option<&Path>,
    hash: &str,
) -> Result<(PathBuf, Map), (&'static str, String)> {
    let beside = dir.filter(|_| path.is_relative()).map(|d| d.join(path));
    let mut looked = Vec::new();
    for p in std::iter::once(path.to_path_buf())
        .chain(beside)
        .chain(absolute.map(Path::to_path_buf))
    {
        let same = |q: &PathBuf| {
            q == &p || std::fs::canonicalize(q).ok() == std::fs::canonicalize(&p).ok()
        };
        if !p.exists() || looked.iter().any(|(q, _): &(PathBuf, String)| same(q)) {
            continue;
        }
        match Map::load_with_bytes(&p) {
            Ok((map, bytes)) if content_hash(&bytes) == hash => return Ok((p, map)),
            Ok((_, bytes)) => {
                let h = short_hash(&content_hash(&bytes));
                looked.push((p, format!("sha256 {h}")));
            }
            Err(e) => looked.push((p, e.message().to_string())),
        }
    }
    if looked.is_empty() {
        return Err((
            "path",
            format!(
                "no such file {} (looked from the working folder, beside the log and at its \
                 old absolute path)",
                path.display()
            ),
        ));
    }
    let seen: Vec<String> = looked
        .iter()
        .map(|(p, what)| format!("{} ({what})", p.display()))
        .collect();
    Err((
        "hash",
        format!(
            "the map {} differs from the one this log was recorded on (sha256 {} in the \
             log), wherever it was looked for: {}",
            path.display(),
            short_hash(hash),
            seen.join(", ")
        ),
    ))
}

fn short_hash(h: &str) -> String {
    h.chars().take(12).collect::<String>() + "…"
}

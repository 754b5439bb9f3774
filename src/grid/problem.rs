//! A planning problem (one type for every command and the workbench): a map, its start and
//! target, the diagonal rule the reference planners use, and where it came from — the
//! file, a content hash a user can check, and the `.scen` problem with its optimum when it
//! came from one.
//!
//! The content hash is SHA-256 of the map file's bytes in lowercase hex, exactly what
//! `sha256sum FILE` prints (for the bundled map, of `maps/paper20.txt`).

use super::{Diagonal, Grid, Map, MapFormat, Pos, Scenario, parse_scen};
use crate::fsio::SourceError;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The bundled default map (`maps/paper20.txt`), compiled in so that every command works
/// from any directory without `--map`.
pub const BUNDLED_MAP: &str = include_str!("../../maps/paper20.txt");
/// How the bundled map is named in titles, tables and JSON.
pub const BUNDLED_NAME: &str = "paper20 (bundled)";

/// SHA-256 of `bytes` as lowercase hex (what `sha256sum` prints).
pub fn content_hash(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// A `.scen` problem a [`Problem`] was taken from.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioRef {
    pub file: PathBuf,
    /// 0 = the first problem line after `version 1`.
    pub index: usize,
    /// The optimal length printed in the file.
    pub optimal: f64,
}

/// Where a problem came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    /// How reports name it: the file as given, or [`BUNDLED_NAME`].
    pub name: String,
    /// The map file; `None` for the bundled map and maps made in the workbench.
    pub path: Option<PathBuf>,
    /// [`content_hash`] of the map file (of its text when it has no file).
    pub hash: String,
    pub scenario: Option<ScenarioRef>,
    /// Start or target were placed on the first/last free cell: the map marks none.
    pub placed: bool,
}

/// What to do when neither the flags nor the map give a start or a target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Endpoints {
    /// An error naming the flag to pass (the headless commands that report one problem).
    Require,
    /// The first and the last free cell in reading order (the workbench, `tune`; SPEC 2).
    Place,
}

/// Why a problem could not be set up. Messages name the file and the flag.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ProblemError {
    #[error(transparent)]
    Map(#[from] SourceError),
    #[error("{file}: the map marks no {what}: pass {flag} ROW,COL")]
    Missing {
        file: String,
        what: &'static str,
        flag: &'static str,
    },
    #[error(
        "{flag} {pos}: outside the {rows}×{cols} map {file} (rows 0..{}, columns 0..{})",
        rows - 1,
        cols - 1
    )]
    Outside {
        flag: &'static str,
        pos: Pos,
        rows: usize,
        cols: usize,
        file: String,
    },
    #[error("{flag} {pos}: on an obstacle in {file}")]
    Blocked {
        flag: &'static str,
        pos: Pos,
        file: String,
    },
    #[error("--scen-index {index}: {file} has {}", problems(*count))]
    ScenIndex {
        index: usize,
        file: String,
        count: usize,
    },
    #[error(
        "{0}: no room for S and T (fewer than two free cells, or S/T on an obstacle or outside the map)"
    )]
    NoRoom(String),
}

/// How many problems a scenario file has, with the indices to choose from.
fn problems(count: usize) -> String {
    match count {
        0 => "no problems".into(),
        1 => "1 problem (index 0)".into(),
        n => format!("{n} problems (indices 0 to {})", n - 1),
    }
}

/// What the command line (or a caller) asks for; [`ProblemSpec::load`] resolves it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ProblemSpec {
    /// The map file; with neither it nor `scen`, the bundled map.
    pub map: Option<PathBuf>,
    /// A MovingAI `.scen` file: start, target (and, without `map`, the map beside it).
    pub scen: Option<PathBuf>,
    pub scen_index: usize,
    /// Overrides of the map's (or the scenario's) start and target.
    pub start: Option<Pos>,
    pub target: Option<Pos>,
    pub diagonal: Diagonal,
}

impl ProblemSpec {
    /// True when a map was named (by `map` or through `scen`).
    pub fn names_a_map(&self) -> bool {
        self.map.is_some() || self.scen.is_some()
    }

    /// Loads the map (or takes the bundled one) and resolves start and target: the flags,
    /// then the scenario, then the map's own S and T, then `endpoints`.
    pub fn load(&self, endpoints: Endpoints) -> Result<Problem, ProblemError> {
        let scenario = match &self.scen {
            Some(scen) => Some((scen.clone(), load_scenario(scen, self.scen_index)?)),
            None => None,
        };
        let (map, source) = match (&self.map, &scenario) {
            (None, None) => bundled_map(),
            (Some(m), _) => load_map(m)?,
            (None, Some((scen_file, s))) => load_map(
                &scen_file
                    .parent()
                    .unwrap_or(Path::new("."))
                    .join(s.map_name()),
            )?,
        };
        let mut source = source;
        if let Some((file, s)) = &scenario {
            s.check_against(&map.grid, &file.display().to_string())?;
            source.scenario = Some(ScenarioRef {
                file: file.clone(),
                index: self.scen_index,
                optimal: s.optimal,
            });
        }
        let start = self.start.or(scenario.as_ref().map(|s| s.1.start));
        let target = self.target.or(scenario.as_ref().map(|s| s.1.goal));
        Problem::new(map, source, start, target, self.diagonal, endpoints)
    }
}

fn bundled_map() -> (Map, Source) {
    let map = Map::parse(BUNDLED_MAP, BUNDLED_NAME, MapFormat::Native)
        .expect("the bundled map parses (tested)");
    let source = Source {
        name: BUNDLED_NAME.into(),
        path: None,
        hash: content_hash(BUNDLED_MAP.as_bytes()),
        scenario: None,
        placed: false,
    };
    (map, source)
}

fn load_map(path: &Path) -> Result<(Map, Source), ProblemError> {
    let (map, bytes) = Map::load_with_bytes(path)?;
    let source = Source {
        name: path.display().to_string(),
        path: Some(path.to_path_buf()),
        hash: content_hash(&bytes),
        scenario: None,
        placed: false,
    };
    Ok((map, source))
}

fn load_scenario(scen: &Path, index: usize) -> Result<Scenario, ProblemError> {
    let name = scen.display().to_string();
    let all = read_scen(scen)?;
    all.get(index)
        .cloned()
        .ok_or_else(|| ProblemError::ScenIndex {
            index,
            file: name.clone(),
            count: all.len(),
        })
}

/// Reads and parses every problem of a MovingAI `.scen` file.
pub fn read_scen(path: &Path) -> Result<Vec<Scenario>, SourceError> {
    let text = crate::fsio::read_text(path, super::format::SCEN_FILE)?;
    parse_scen(&text, &path.display().to_string())
}

/// A map, its start and target, the diagonal rule, and where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub map: Map,
    pub start: Pos,
    pub target: Pos,
    /// The rule of the reference planners (A*, fewest-turns, the baselines). A colony
    /// command sets it from its configuration's `diagonal`; a colony itself runs under
    /// its configuration's rule.
    pub diagonal: Diagonal,
    pub source: Source,
}

impl Problem {
    /// `map` with start and target: the given ones, else the map's, else by `endpoints`.
    /// Each is checked against the map (inside, free), naming `--start`/`--target`.
    pub fn new(
        map: Map,
        mut source: Source,
        start: Option<Pos>,
        target: Option<Pos>,
        diagonal: Diagonal,
        endpoints: Endpoints,
    ) -> Result<Problem, ProblemError> {
        for (flag, p) in [("--start", start), ("--target", target)] {
            if let Some(p) = p {
                check_endpoint(&map.grid, &source.name, flag, p)?;
            }
        }
        let (start, target) = (start.or(map.start), target.or(map.target));
        let (start, target) = match endpoints {
            Endpoints::Require => {
                let missing = |what, flag| ProblemError::Missing {
                    file: source.name.clone(),
                    what,
                    flag,
                };
                (
                    start.ok_or_else(|| missing("start S", "--start"))?,
                    target.ok_or_else(|| missing("target T", "--target"))?,
                )
            }
            Endpoints::Place => {
                source.placed = start.is_none() || target.is_none();
                place(&map.grid, start, target)
                    .ok_or_else(|| ProblemError::NoRoom(source.name.clone()))?
            }
        };
        Ok(Problem {
            map,
            start,
            target,
            diagonal,
            source,
        })
    }

    /// The bundled map with its own S and T.
    pub fn bundled() -> Problem {
        let (map, source) = bundled_map();
        Problem::new(
            map,
            source,
            None,
            None,
            Diagonal::default(),
            Endpoints::Require,
        )
        .expect("the bundled map marks S and T (tested)")
    }

    /// A map with no file (made in the workbench, or by a test), named `name`, its S and T
    /// placed when it marks none; the hash is of its text.
    pub fn unsaved(map: Map, name: &str) -> Result<Problem, ProblemError> {
        let source = Source {
            name: name.to_string(),
            path: None,
            hash: content_hash(map.to_text().as_bytes()),
            scenario: None,
            placed: false,
        };
        Problem::new(
            map,
            source,
            None,
            None,
            Diagonal::default(),
            Endpoints::Place,
        )
    }

    /// The same problem under another diagonal rule.
    pub fn with_diagonal(mut self, diagonal: Diagonal) -> Problem {
        self.diagonal = diagonal;
        self
    }

    pub fn grid(&self) -> &Grid {
        &self.map.grid
    }

    /// How reports name it.
    pub fn name(&self) -> &str {
        &self.source.name
    }

    /// One line: `maps/paper20.txt (20×20), S (0, 0) → T (19, 19)`.
    pub fn describe(&self) -> String {
        let g = self.grid();
        format!(
            "{} ({}×{}), S {} → T {}",
            self.name(),
            g.rows(),
            g.cols(),
            self.start,
            self.target
        )
    }
}

/// Checks a start or target against the grid, naming the flag and the map.
pub fn check_endpoint(
    grid: &Grid,
    file: &str,
    flag: &'static str,
    p: Pos,
) -> Result<(), ProblemError> {
    if !grid.contains(p) {
        return Err(ProblemError::Outside {
            flag,
            pos: p,
            rows: grid.rows(),
            cols: grid.cols(),
            file: file.to_string(),
        });
    }
    if !grid.is_free(p) {
        return Err(ProblemError::Blocked {
            flag,
            pos: p,
            file: file.to_string(),
        });
    }
    Ok(())
}

/// The given start and target, a missing one on the first (start) or last (target) free
/// cell in reading order; `None` when they would coincide or there is no room.
pub fn place(grid: &Grid, start: Option<Pos>, target: Option<Pos>) -> Option<(Pos, Pos)> {
    let mut free = (0..grid.len())
        .filter(|&i| grid.is_free_index(i))
        .map(|i| grid.pos(i));
    let s = match start {
        Some(s) => s,
        None => free.clone().find(|&p| Some(p) != target)?,
    };
    let t = match target {
        Some(t) => t,
        None => free.rfind(|&p| p != s)?,
    };
    (s != t && grid.contains(s) && grid.contains(t) && grid.is_free(s) && grid.is_free(t))
        .then_some((s, t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_is_paper20_and_its_hash_is_the_files() {
        let p = Problem::bundled();
        let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/paper20.txt");
        let bytes = std::fs::read(&file).unwrap();
        assert_eq!(p.source.hash, content_hash(&bytes));
        assert_eq!(p.source.hash.len(), 64);
        assert_eq!(
            content_hash(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad",
            "SHA-256 test vector"
        );
        let loaded = ProblemSpec {
            map: Some(file),
            ..Default::default()
        }
        .load(Endpoints::Require)
        .unwrap();
        assert_eq!((loaded.start, loaded.target), (p.start, p.target));
        assert_eq!(loaded.source.hash, p.source.hash);
        assert_eq!(p.name(), BUNDLED_NAME);
    }

    #[test]
    fn endpoints_required_or_placed() {
        let map = Map::new(Grid::new(3, 4), None, None);
        let source = |n: &str| Source {
            name: n.into(),
            path: None,
            hash: String::new(),
            scenario: None,
            placed: false,
        };
        let e = Problem::new(
            map.clone(),
            source("m"),
            None,
            None,
            Diagonal::Never,
            Endpoints::Require,
        )
        .unwrap_err();
        assert_eq!(
            e.to_string(),
            "m: the map marks no start S: pass --start ROW,COL"
        );
        let p = Problem::new(
            map.clone(),
            source("m"),
            None,
            Some(Pos::new(0, 0)),
            Diagonal::Never,
            Endpoints::Place,
        )
        .unwrap();
        assert_eq!((p.start, p.target), (Pos::new(0, 1), Pos::new(0, 0)));
        assert!(p.source.placed);
        let e = Problem::new(
            map,
            source("m"),
            Some(Pos::new(5, 0)),
            None,
            Diagonal::Never,
            Endpoints::Place,
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("--start 5,0: outside the 3×4 map m"),
            "{e}"
        );
        let one = Map::new(Grid::new(1, 1), None, None);
        assert!(matches!(
            Problem::unsaved(one, "tiny"),
            Err(ProblemError::NoRoom(_))
        ));
    }
}

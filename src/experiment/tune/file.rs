//! The race file: what `tune` has done so far, so that `tune --resume FILE` after Ctrl-C
//! or a crash ends exactly where an uninterrupted run would. It is a journal, one JSON
//! object per line, appended after every batch of runs:
//!
//! ```text
//! {"antlab_race":1,"inputs":{…}}                      maps, base, space, budget, seed, …
//! {"candidate":3,"config":{…}}                          each candidate when it is created
//! {"run":[3,0,1],"outcome":{"seed":1,"found":true,…}}   candidate 3, round 0, map 1
//! {"race_end":{"race":1,"entrants":[…],"elites":[…],…}} what a race decided, when it ends
//! {"finished":true}                                     the race ended
//! ```
//!
//! Resuming replays the tune from the start — the tuner is deterministic given its inputs
//! and its runs' outcomes — taking every run the file holds instead of running it again;
//! so the replay takes the same decisions, and the runs it lacks are run. A crash while a
//! line is written leaves a last line without its newline: that line is ignored. Any other
//! line that does not parse is reported with its line and column.

use crate::colony::Config;
use crate::experiment::RunOutcome;
use crate::fsio::Input;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

const FORMAT: u64 = 1;

/// A race file, and the most of it read (a run is one line of about 200 bytes).
pub const RACE_FILE: Input = Input::new("a race file", 1024 * 1024 * 1024);

/// Why a race file cannot be used.
#[derive(Debug, Error, PartialEq)]
pub enum RaceFileError {
    /// The file is corrupt, holds an unfinished race, or belongs to other inputs (bad input).
    #[error("{0}")]
    Bad(String),
    /// Reading or writing failed.
    #[error("{0}")]
    Io(String),
}

/// One run as the file holds it (a [`RunOutcome`] without its curve).
#[derive(Serialize, Deserialize)]
struct Recorded {
    seed: u64,
    found: bool,
    length: Option<f64>,
    turns: Option<usize>,
    convergence: Option<usize>,
    seconds: f64,
    moves: u64,
}

impl From<&RunOutcome> for Recorded {
    fn from(o: &RunOutcome) -> Self {
        Recorded {
            seed: o.seed,
            found: o.found,
            length: o.length,
            turns: o.turns,
            convergence: o.convergence,
            seconds: o.seconds,
            moves: o.moves,
        }
    }
}

impl From<Recorded> for RunOutcome {
    fn from(r: Recorded) -> Self {
        RunOutcome {
            seed: r.seed,
            found: r.found,
            length: r.length,
            turns: r.turns,
            convergence: r.convergence,
            seconds: r.seconds,
            moves: r.moves,
            curve: None,
        }
    }
}

#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum Line {
    Header {
        antlab_race: u64,
        inputs: Value,
    },
    Candidate {
        candidate: usize,
        config: Config,
    },
    Run {
        run: (usize, usize, usize),
        outcome: Recorded,
    },
    RaceEnd {
        race_end: RaceEnd,
    },
    Finished {
        finished: bool,
    },
}

/// What one race decided, written when it ends: the tuner's own record of who raced and
/// who went on, so that `antlab race` need not replay the tuner to know it. A resumed
/// tune writes a replayed race's record again; the reader keeps the first.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RaceEnd {
    /// 1-based, in the order the races ran (the post-selection race last).
    pub race: usize,
    /// The final race among the elites, which picks the winner.
    pub post_selection: bool,
    pub entrants: Vec<usize>,
    /// Best first.
    pub survivors: Vec<usize>,
    /// Those passed on to the next race (the post-selection race: the winner).
    pub elites: Vec<usize>,
}

/// What a race file held: every candidate by id and every run by (candidate, round, map).
#[derive(Debug, Default)]
pub struct Journal {
    pub candidates: HashMap<usize, Config>,
    pub runs: HashMap<(usize, usize, usize), RunOutcome>,
    /// The races that ended, in order.
    pub races: Vec<RaceEnd>,
}

/// A race file as it stands, read without changing it (`antlab race`).
#[derive(Debug)]
pub struct RaceLog {
    /// The tune's inputs (see [`super::inputs`]).
    pub inputs: Value,
    pub journal: Journal,
    /// The race ended (an interrupted one can still be read).
    pub finished: bool,
}

/// Reads the race file at `path` (finished or not) without opening it for writing.
pub fn load(path: &Path) -> Result<RaceLog, RaceFileError> {
    let (inputs, journal, finished) = read(path)?;
    Ok(RaceLog {
        inputs,
        journal,
        finished,
    })
}

/// An open race file, appended to as the tune goes.
#[derive(Debug)]
pub struct RaceFile {
    path: PathBuf,
    file: File,
}

impl RaceFile {
    /// Starts a new race file at `path` for `inputs`. An existing file is replaced only
    /// when it holds a finished race: an unfinished one would be work lost.
    pub fn create(path: &Path, inputs: &Value) -> Result<RaceFile, RaceFileError> {
        let name = path.display();
        if path.exists() {
            match read(path) {
                Ok((_, _, true)) => {}
                Ok((_, _, false)) => {
                    return Err(RaceFileError::Bad(format!(
                        "{name}: holds an unfinished race; continue it with --resume {name}, \
                         or remove the file"
                    )));
                }
                Err(_) => {
                    return Err(RaceFileError::Bad(format!(
                        "{name}: exists and is not a finished race file; choose another --race \
                         path or remove it"
                    )));
                }
            }
        }
        let mut file = File::create(path).map_err(|e| io(path, e))?;
        let header = Line::Header {
            antlab_race: FORMAT,
            inputs: inputs.clone(),
        };
        file.write_all(line(&header).as_bytes())
            .map_err(|e| io(path, e))?;
        Ok(RaceFile {
            path: path.to_path_buf(),
            file,
        })
    }

    /// Opens the race file at `path` to continue it: its inputs must be `inputs`
    /// (else the error names the first flag that differs).
    pub fn resume(path: &Path, inputs: &Value) -> Result<(RaceFile, Journal), RaceFileError> {
        // The file is the user's flag: one that cannot be read is bad input too.
        let (stored, journal, _) = read(path).map_err(|e| match e {
            RaceFileError::Io(m) => RaceFileError::Bad(format!("--resume {m}")),
            bad => bad,
        })?;
        if let Some(key) = first_difference(&stored, inputs) {
            let show = |v: &Value| match v.get(key.as_str()) {
                Some(v) => short(v),
                None => "nothing".into(),
            };
            return Err(RaceFileError::Bad(format!(
                "{}: belongs to other inputs: {} differs ({} in the file, {} here)",
                path.display(),
                flag_of(&key),
                show(&stored),
                show(inputs)
            )));
        }
        // A crash may have cut the last line (ignored when read): cut it off, so the next
        // line starts on a line of its own.
        let bytes = crate::fsio::read_bytes(path, RACE_FILE)
            .map_err(|e| RaceFileError::Io(e.to_string()))?;
        let whole = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        let file = OpenOptions::new()
            .append(true)
            .open(path)
            .map_err(|e| io(path, e))?;
        if whole < bytes.len() {
            file.set_len(whole as u64).map_err(|e| io(path, e))?;
        }
        Ok((
            RaceFile {
                path: path.to_path_buf(),
                file,
            },
            journal,
        ))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Records a candidate.
    pub fn candidate(&mut self, id: usize, config: &Config) -> Result<(), RaceFileError> {
        let text = line(&Line::Candidate {
            candidate: id,
            config: config.clone(),
        });
        self.append(&text)
    }

    /// Records runs: (candidate, round, map, outcome).
    pub fn runs(
        &mut self,
        runs: &[(usize, usize, usize, &RunOutcome)],
    ) -> Result<(), RaceFileError> {
        let text: String = runs
            .iter()
            .map(|&(c, r, m, o)| {
                line(&Line::Run {
                    run: (c, r, m),
                    outcome: o.into(),
                })
            })
            .collect();
        self.append(&text)
    }

    /// Records what a race decided.
    pub fn race_end(&mut self, end: &RaceEnd) -> Result<(), RaceFileError> {
        self.append(&line(&Line::RaceEnd {
            race_end: end.clone(),
        }))
    }

    /// Marks the race finished.
    pub fn finish(&mut self) -> Result<(), RaceFileError> {
        self.append(&line(&Line::Finished { finished: true }))
    }

    fn append(&mut self, text: &str) -> Result<(), RaceFileError> {
        self.file
            .write_all(text.as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| io(&self.path, e))
    }
}

fn line(l: &Line) -> String {
    format!(
        "{}\n",
        serde_json::to_string(l).expect("a race line serialises")
    )
}

fn io(path: &Path, e: std::io::Error) -> RaceFileError {
    RaceFileError::Io(format!("{}: {e}", path.display()))
}

/// Reads a race file: its inputs, what it holds, and whether the race finished.
fn read(path: &Path) -> Result<(Value, Journal, bool), RaceFileError> {
    let name = path.display().to_string();
    let bytes = crate::fsio::read_bytes(path, RACE_FILE).map_err(|e| match e.position() {
        Some(_) => RaceFileError::Bad(e.to_string()),
        None => RaceFileError::Io(e.to_string()),
    })?;
    let text = crate::fsio::decode_utf8(&bytes, &name, RACE_FILE.what)
        .map_err(|e| RaceFileError::Bad(e.to_string()))?;
    let complete = text.ends_with('\n');
    let lines: Vec<&str> = text.lines().collect();
    let usable = if complete || lines.is_empty() {
        lines.len()
    } else {
        lines.len() - 1 // cut by a crash while it was written
    };
    let mut inputs = None;
    let mut journal = Journal::default();
    let mut finished = false;
    for (i, text) in lines[..usable].iter().enumerate() {
        let at = |col: usize, message: &str| {
            RaceFileError::Bad(format!("{name}:{}:{col}: {message}", i + 1))
        };
        if text.trim().is_empty() {
            continue;
        }
        let parsed: Line = serde_json::from_str(text).map_err(|e| {
            let message = if e.is_data() {
                "not a race file line (expected a header, candidate, run, race end or finished record)"
                    .to_string()
            } else {
                e.to_string()
                    .split(" at line")
                    .next()
                    .unwrap_or_default()
                    .to_string()
            };
            at(e.column().max(1), &message)
        })?;
        match (parsed, inputs.is_some()) {
            (
                Line::Header {
                    antlab_race,
                    inputs: v,
                },
                false,
            ) => {
                if antlab_race != FORMAT {
                    return Err(at(
                        1,
                        &format!("race file format {antlab_race}, expected {FORMAT}"),
                    ));
                }
                inputs = Some(v);
            }
            (_, false) => return Err(at(1, "expected the race file's header first")),
            (Line::Header { .. }, true) => return Err(at(1, "a second header")),
            (Line::Candidate { candidate, config }, true) => {
                journal.candidates.insert(candidate, config);
            }
            (Line::Run { run, outcome }, true) => {
                journal.runs.insert(run, outcome.into());
            }
            (Line::RaceEnd { race_end }, true) => {
                if journal.races.iter().all(|r| r.race != race_end.race) {
                    journal.races.push(race_end);
                }
            }
            (Line::Finished { finished: f }, true) => finished |= f,
        }
    }
    let inputs =
        inputs.ok_or_else(|| RaceFileError::Bad(format!("{name}:1:1: empty race file")))?;
    Ok((inputs, journal, finished))
}

/// The first key of `a` and `b` (objects) whose values differ.
fn first_difference(a: &Value, b: &Value) -> Option<String> {
    let (Some(a), Some(b)) = (a.as_object(), b.as_object()) else {
        return Some("inputs".into());
    };
    a.keys()
        .chain(b.keys())
        .find(|k| a.get(k.as_str()) != b.get(k.as_str()))
        .cloned()
}

/// The flag that sets an input.
fn flag_of(key: &str) -> String {
    match key {
        "maps" => "--maps (or --start/--target)".into(),
        "base" => "--preset/--set".into(),
        "max_seconds_per_run" => "--max-seconds-per-run".into(),
        "max_slowdown" => "--max-slowdown".into(),
        other => format!("--{}", other.replace('_', "-")),
    }
}

/// A value in an error line: short JSON, cut at 60 characters.
fn short(v: &Value) -> String {
    let text = v.to_string();
    if text.chars().count() > 60 {
        format!("{}…", text.chars().take(60).collect::<String>())
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn outcome(seed: u64, length: f64) -> RunOutcome {
        RunOutcome {
            seed,
            found: true,
            length: Some(length),
            turns: Some(3),
            convergence: Some(7),
            seconds: 0.012_345_678_9,
            moves: 1234,
            curve: None,
        }
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("antlab-racefile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        let _ = std::fs::remove_file(&p);
        p
    }

    #[test]
    fn runs_round_trip_exactly_and_a_cut_last_line_is_ignored() {
        let path = scratch("trip.jsonl");
        let inputs = json!({"budget": 10, "seed": 1});
        let mut f = RaceFile::create(&path, &inputs).unwrap();
        f.candidate(0, &Config::default()).unwrap();
        let a = outcome(1, 28.627_416_997_969_52);
        let b = outcome(2, 0.1 + 0.2);
        f.runs(&[(0, 0, 0, &a), (0, 1, 0, &b)]).unwrap();
        drop(f);
        // A crash in the middle of a line.
        let mut text = std::fs::read_to_string(&path).unwrap();
        text += "{\"run\":[0,2,0],\"outc";
        std::fs::write(&path, &text).unwrap();
        let (mut f, j) = RaceFile::resume(&path, &inputs).unwrap();
        assert_eq!(j.runs[&(0, 0, 0)], a, "every bit of the floats");
        assert_eq!(j.runs[&(0, 1, 0)], b);
        assert_eq!(j.runs.len(), 2);
        assert_eq!(j.candidates[&0], Config::default());
        f.runs(&[(0, 2, 0, &a)]).unwrap();
        drop(f);
        let (_, j) = RaceFile::resume(&path, &inputs).unwrap();
        assert_eq!(j.runs.len(), 3, "the cut line gave way to a whole one");
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(!text.contains("outc\n") && text.ends_with("}}\n"), "{text}");
    }

    #[test]
    fn corrupt_files_name_line_and_column_and_other_inputs_name_the_flag() {
        let path = scratch("bad.jsonl");
        let inputs = json!({"budget": 10, "seed": 1});
        std::fs::write(&path, "{\"antlab_race\":1,\"inputs\":{\"budget\":10,\"seed\":1}}\n{\"run\":[0,0,0],\"outcome\":{\"seed\":1,\"found\":tru}}\n").unwrap();
        let e = RaceFile::resume(&path, &inputs).unwrap_err().to_string();
        assert!(e.starts_with(&format!("{}:2:", path.display())), "{e}");
        std::fs::write(&path, "hello\n").unwrap();
        let e = RaceFile::resume(&path, &inputs).unwrap_err().to_string();
        assert!(e.starts_with(&format!("{}:1:", path.display())), "{e}");
        std::fs::write(&path, "{\"candidate\":0,\"config\":{}}\n").unwrap();
        let e = RaceFile::resume(&path, &inputs).unwrap_err().to_string();
        assert!(e.ends_with("expected the race file's header first"), "{e}");
        let _ = std::fs::remove_file(&path);
        RaceFile::create(&path, &inputs).unwrap();
        let e = RaceFile::resume(&path, &json!({"budget": 20, "seed": 1}))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--budget differs (10 in the file, 20 here)"),
            "{e}"
        );
    }

    #[test]
    fn an_unfinished_race_is_not_overwritten_a_finished_one_is() {
        let path = scratch("keep.jsonl");
        let inputs = json!({"seed": 1});
        RaceFile::create(&path, &inputs).unwrap();
        let e = RaceFile::create(&path, &inputs).unwrap_err().to_string();
        assert!(
            e.contains("unfinished race; continue it with --resume"),
            "{e}"
        );
        let (mut f, _) = RaceFile::resume(&path, &inputs).unwrap();
        f.finish().unwrap();
        drop(f);
        assert!(RaceFile::create(&path, &inputs).is_ok());
        let other = scratch("other.txt");
        std::fs::write(&other, "my notes\n").unwrap();
        assert!(
            RaceFile::create(&other, &inputs).is_err(),
            "never clobber another file"
        );
        assert_eq!(std::fs::read_to_string(&other).unwrap(), "my notes\n");
    }
}

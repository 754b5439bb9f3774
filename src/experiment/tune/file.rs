//! The race file: what `tune` has done so far, so that `tune --resume FILE` after Ctrl-C
//! or a crash ends exactly where an uninterrupted run would. It is a journal, one JSON
//! object per line, appended after every batch of runs:
//!
//! ```text
//! {"antlab_race":2,"inputs":{…},"hash":"…"}                   maps, base, space, budget, seed, …
//! {"candidate":3,"config":{…},"hash":"…"}                       each candidate when it is created
//! {"run":[3,0,1],"outcome":{"seed":1,"found":true,…},"hash":"…"}  candidate 3, round 0, map 1
//! {"race_end":{"race":1,"entrants":[…],…},"hash":"…"}          what a race decided, at its end
//! {"finished":true,"hash":"…"}                                  the race ended
//! ```
//!
//! Resuming replays the tune from the start — the tuner is deterministic given its inputs
//! and its runs' outcomes — taking every run the file holds instead of running it again;
//! so the replay takes the same decisions, and the runs it lacks are run. A crash while a
//! line is written leaves a last line without its newline: that line is ignored. Any other
//! line that does not parse is reported with its line and column.
//!
//! The file checks itself, because a resumed race believes it: each line ends with the
//! SHA-256 of the previous line's hash and its own text, so the chain starts at the inputs
//! (the flags) and a line changed, moved or removed breaks it at that line, which is
//! refused by number. A record that no colony run can produce (a length below the map's A*
//! optimum, a run of a candidate never recorded, a seed that is not its round's) is refused
//! as well. The hash is a check against edits and corruption, not a signature: it keeps no
//! secret. While a tune appends to the file it holds a lock on it, so a second `--resume`
//! of the same race is refused instead of writing between its lines.

use crate::colony::Config;
use crate::experiment::RunOutcome;
use crate::experiment::plausible::{Optima, impossible};
use crate::fsio::Input;
use crate::grid::{Problem, content_hash};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Format 2: every line carries its hash (format 1 had none).
const FORMAT: u64 = 2;

/// A race file, and the most of it read (a run is one line of about 250 bytes).
pub const RACE_FILE: Input = Input::new("a race file", 1024 * 1024 * 1024);

/// What a line's JSON ends with: `,"hash":"` + 64 hex digits + `"}`.
const HASH_KEY: &str = ",\"hash\":\"";
const HASH_LEN: usize = 64;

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
#[serde(deny_unknown_fields)]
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

/// Reads the race file at `path` (finished or not) without opening it for writing. Its
/// hash chain is checked; its runs are not checked against the maps (they may be gone).
pub fn load(path: &Path) -> Result<RaceLog, RaceFileError> {
    let read = read(path)?;
    Ok(RaceLog {
        inputs: read.inputs.unwrap_or(Value::Null),
        journal: read.journal,
        finished: read.finished,
    })
}

/// An open race file, appended to as the tune goes; locked while it is open.
#[derive(Debug)]
pub struct RaceFile {
    path: PathBuf,
    file: File,
    /// The hash of the last line written: the next one chains on it.
    last: String,
    /// The file says the race finished (a resumed finished race is not marked again).
    finished: bool,
    /// The races whose end the file records.
    races: usize,
}

impl RaceFile {
    /// Starts a new race file at `path` for `inputs`. An existing race file is replaced
    /// only with `force` (an unfinished one would be work lost, a finished one a result);
    /// another file is never replaced.
    pub fn create(path: &Path, inputs: &Value, force: bool) -> Result<RaceFile, RaceFileError> {
        let name = path.display();
        if path.exists() {
            crate::fsio::check_regular(path, RACE_FILE)
                .map_err(|e| RaceFileError::Bad(format!("--race {e}")))?;
        }
        let file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(path)
            .map_err(|e| io(path, e))?;
        lock(&file, path)?;
        let held = file.metadata().map_err(|e| io(path, e))?.len() > 0;
        if held {
            match read(path) {
                Ok(read) if force && read.inputs.is_some() => {}
                Ok(read) if read.finished => {
                    return Err(RaceFileError::Bad(format!(
                        "{name}: holds a finished race; --resume {name} writes its results \
                         again, --force starts a new race in its place"
                    )));
                }
                Ok(_) => {
                    return Err(RaceFileError::Bad(format!(
                        "{name}: holds an unfinished race; continue it with --resume {name}, \
                         or pass --force to start a new race in its place"
                    )));
                }
                Err(_) => {
                    return Err(RaceFileError::Bad(format!(
                        "{name}: exists and is not a race file; choose another --race path \
                         or remove it"
                    )));
                }
            }
        }
        file.set_len(0).map_err(|e| io(path, e))?;
        let mut race = RaceFile {
            path: path.to_path_buf(),
            file,
            last: String::new(),
            finished: false,
            races: 0,
        };
        let header = race.append(&[Line::Header {
            antlab_race: FORMAT,
            inputs: inputs.clone(),
        }]);
        if let Err(e) = header {
            // A race file without its header holds nothing to resume, and would only stand
            // in the way of the next tune ("exists and is not a race file").
            let _ = std::fs::remove_file(path);
            return Err(e);
        }
        Ok(race)
    }

    /// Opens the race file at `path` to continue it: its inputs must be `inputs` (else the
    /// error names the first value that differs), its hash chain whole, and every record
    /// one that a run on `instances` can have produced.
    pub fn resume(
        path: &Path,
        inputs: &Value,
        instances: &[Problem],
    ) -> Result<(RaceFile, Journal), RaceFileError> {
        crate::fsio::check_regular(path, RACE_FILE)
            .map_err(|e| RaceFileError::Bad(format!("--resume {e}")))?;
        let file = OpenOptions::new()
            .read(true)
            .append(true)
            .open(path)
            .map_err(|e| RaceFileError::Bad(format!("--resume {}", io_text(path, &e))))?;
        lock(&file, path)?;
        // The file is the user's flag: one that cannot be read is bad input too.
        let read = read(path).map_err(|e| match e {
            RaceFileError::Io(m) => RaceFileError::Bad(format!("--resume {m}")),
            bad => bad,
        })?;
        let stored = read.inputs.clone().unwrap_or(Value::Null);
        if let Some(d) = first_difference(&stored, inputs) {
            return Err(RaceFileError::Bad(format!(
                "{}: belongs to other inputs: {} differs ({})",
                path.display(),
                flag_of(&d.key),
                d.describe("in the file", "here")
            )));
        }
        read.check_runs(inputs, instances)?;
        // A crash may have cut the last line (ignored when read): cut it off, so the next
        // line starts on a line of its own.
        if read.whole < read.length {
            file.set_len(read.whole as u64).map_err(|e| io(path, e))?;
        }
        Ok((
            RaceFile {
                path: path.to_path_buf(),
                file,
                last: read.last,
                finished: read.finished,
                races: read.journal.races.len(),
            },
            read.journal,
        ))
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Records a candidate.
    pub fn candidate(&mut self, id: usize, config: &Config) -> Result<(), RaceFileError> {
        self.append(&[Line::Candidate {
            candidate: id,
            config: config.clone(),
        }])
    }

    /// Records runs: (candidate, round, map, outcome).
    pub fn runs(
        &mut self,
        runs: &[(usize, usize, usize, &RunOutcome)],
    ) -> Result<(), RaceFileError> {
        let lines: Vec<Line> = runs
            .iter()
            .map(|&(c, r, m, o)| Line::Run {
                run: (c, r, m),
                outcome: o.into(),
            })
            .collect();
        self.append(&lines)
    }

    /// Records what a race decided, unless the file holds it already (a resumed tune
    /// replays the races it had run).
    pub fn race_end(&mut self, end: &RaceEnd) -> Result<(), RaceFileError> {
        if self.finished || end.race <= self.races {
            return Ok(());
        }
        self.append(&[Line::RaceEnd {
            race_end: end.clone(),
        }])?;
        self.races = end.race;
        Ok(())
    }

    /// Marks the race finished (once).
    pub fn finish(&mut self) -> Result<(), RaceFileError> {
        if self.finished {
            return Ok(());
        }
        self.append(&[Line::Finished { finished: true }])?;
        self.finished = true;
        Ok(())
    }

    /// Appends `lines`, each sealed with its hash, in one write.
    fn append(&mut self, lines: &[Line]) -> Result<(), RaceFileError> {
        let mut text = String::new();
        let mut last = self.last.clone();
        for l in lines {
            let body = serde_json::to_string(l).expect("a race line serialises");
            last = chain(&last, &body);
            text += &body[..body.len() - 1];
            text += &format!("{HASH_KEY}{last}\"}}\n");
        }
        self.file
            .write_all(text.as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| io(&self.path, e))?;
        self.last = last;
        Ok(())
    }
}

/// The hash of a line: SHA-256 of the previous line's hash and the line's own text.
fn chain(previous: &str, body: &str) -> String {
    content_hash(format!("{previous}\n{body}").as_bytes())
}

/// Locks the race file for this process (released when the file is closed).
fn lock(file: &File, path: &Path) -> Result<(), RaceFileError> {
    #[cfg(unix)]
    {
        use std::os::unix::io::AsRawFd;
        // SAFETY: flock on a descriptor this `File` owns; it changes no memory.
        if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } != 0 {
            let e = std::io::Error::last_os_error();
            return Err(if e.kind() == std::io::ErrorKind::WouldBlock {
                RaceFileError::Bad(format!(
                    "{}: another antlab tune is writing this race file (it is locked); wait \
                     for it to end or stop it first",
                    path.display()
                ))
            } else {
                io(path, e)
            });
        }
    }
    #[cfg(not(unix))]
    let _ = (file, path);
    Ok(())
}

fn io(path: &Path, e: std::io::Error) -> RaceFileError {
    RaceFileError::Io(io_text(path, &e))
}

fn io_text(path: &Path, e: &std::io::Error) -> String {
    format!("{}: {}", path.display(), crate::fsio::describe(e))
}

/// A race file as read: its inputs, what it holds, where its whole lines end.
struct Read {
    name: String,
    inputs: Option<Value>,
    journal: Journal,
    finished: bool,
    /// The hash of the last whole line.
    last: String,
    /// Bytes in the whole lines, and in the file.
    whole: usize,
    length: usize,
    /// The line number of each run record, for errors found once the maps are known.
    run_lines: HashMap<(usize, usize, usize), usize>,
}

/// Reads a race file: every whole line parsed and its hash checked.
fn read(path: &Path) -> Result<Read, RaceFileError> {
    let name = path.display().to_string();
    let bytes = crate::fsio::read_bytes(path, RACE_FILE).map_err(|e| match e.position() {
        Some(_) => RaceFileError::Bad(e.to_string()),
        None => RaceFileError::Io(e.to_string()),
    })?;
    let text = crate::fsio::decode_utf8(&bytes, &name, RACE_FILE.what)
        .map_err(|e| RaceFileError::Bad(e.to_string()))?;
    // A BOM was taken off: offsets below are of the text, the file's length of the bytes.
    let skipped = bytes.len() - text.len();
    let whole = text.rfind('\n').map_or(0, |i| i + 1);
    let mut out = Read {
        name: name.clone(),
        inputs: None,
        journal: Journal::default(),
        finished: false,
        last: String::new(),
        whole: whole + skipped,
        length: bytes.len(),
        run_lines: HashMap::new(),
    };
    // Lines after the last newline were cut by a crash while they were written: ignored.
    for (i, line) in text[..whole].lines().enumerate() {
        let at = |col: usize, message: &str| {
            RaceFileError::Bad(crate::fsio::SourceError::at(&name, i + 1, col, message).to_string())
        };
        if line.trim().is_empty() {
            continue;
        }
        let Some(body) = unseal(line, &out.last) else {
            return Err(at(
                1,
                &format!(
                    "{}: the line was changed after antlab wrote it, or the file was not \
                     written by this antlab; cut the file before line {} to resume from there",
                    if out.inputs.is_none() && i == 0 && !line.contains(HASH_KEY) {
                        "no hash chain (a race file of an older antlab, or not a race file)"
                    } else {
                        "its hash does not follow from the lines before"
                    },
                    i + 1
                ),
            ));
        };
        out.last = line[line.len() - HASH_LEN - 2..line.len() - 2].to_string();
        let parsed: Line = serde_json::from_str(&body).map_err(|e| {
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
        match (parsed, out.inputs.is_some()) {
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
                out.inputs = Some(v);
            }
            (_, false) => return Err(at(1, "expected the race file's header first")),
            (Line::Header { .. }, true) => return Err(at(1, "a second header")),
            (_, true) if out.finished => {
                return Err(at(1, "a record after the race finished"));
            }
            (Line::Candidate { candidate, config }, true) => {
                if candidate != out.journal.candidates.len() {
                    return Err(at(
                        1,
                        &format!(
                            "candidate #{candidate}, but the next candidate is #{}",
                            out.journal.candidates.len()
                        ),
                    ));
                }
                out.journal.candidates.insert(candidate, config);
            }
            (Line::Run { run, outcome }, true) => {
                if !out.journal.candidates.contains_key(&run.0) {
                    return Err(at(
                        1,
                        &format!("a run of candidate #{} before its candidate record", run.0),
                    ));
                }
                if out.journal.runs.insert(run, outcome.into()).is_some() {
                    return Err(at(1, &format!("run {run:?} is recorded twice")));
                }
                out.run_lines.insert(run, i + 1);
            }
            (Line::RaceEnd { race_end }, true) => {
                if race_end.race != out.journal.races.len() + 1 {
                    return Err(at(
                        1,
                        &format!(
                            "the end of race {}, but the next race to end is race {}",
                            race_end.race,
                            out.journal.races.len() + 1
                        ),
                    ));
                }
                out.journal.races.push(race_end);
            }
            (Line::Finished { finished: f }, true) => out.finished |= f,
        }
    }
    if out.inputs.is_none() {
        return Err(RaceFileError::Bad(format!("{name}:1:1: empty race file")));
    }
    Ok(out)
}

/// The text a line's hash seals, when `line` ends with the hash that follows from
/// `previous` and that text.
fn unseal(line: &str, previous: &str) -> Option<String> {
    let end = line.len().checked_sub(HASH_LEN + 2)?;
    let tail = line.get(end..)?;
    let hash = tail.strip_suffix("\"}")?;
    let body = format!("{}}}", line.get(..end)?.strip_suffix(HASH_KEY)?);
    let valid = hash.bytes().all(|b| b.is_ascii_hexdigit());
    (valid && chain(previous, &body) == hash).then_some(body)
}

impl Read {
    /// Every run record against the problems: a map the inputs have, its round's seed, an
    /// outcome a run of its candidate can have.
    fn check_runs(&self, inputs: &Value, instances: &[Problem]) -> Result<(), RaceFileError> {
        let seed = inputs.get("seed").and_then(Value::as_u64).unwrap_or(0);
        let mut optima = Optima::default();
        let mut runs: Vec<(&(usize, usize, usize), &RunOutcome)> =
            self.journal.runs.iter().collect();
        runs.sort_by_key(|(key, _)| self.run_lines[*key]);
        for (&(c, round, map), o) in runs {
            let at = |message: String| {
                RaceFileError::Bad(format!(
                    "{}:{}:1: run [{c},{round},{map}]: {message}",
                    self.name,
                    self.run_lines[&(c, round, map)]
                ))
            };
            let Some(problem) = instances.get(map) else {
                return Err(at(format!(
                    "map {map}, but the race has {}",
                    instances.len()
                )));
            };
            let want = seed.wrapping_add(round as u64);
            if o.seed != want {
                return Err(at(format!(
                    "seed {}, but round {round} runs with colony seed {want}",
                    o.seed
                )));
            }
            let config = &self.journal.candidates[&c];
            let optimum = optima.of(problem, config.params.diagonal);
            if let Some(why) = impossible(o, config, optimum) {
                return Err(at(format!("cannot be true on {}: {why}", problem.name())));
            }
        }
        Ok(())
    }
}

/// Where two JSON values first differ: the top-level key (which names the flag), the path
/// to the first differing value, and both values there.
#[derive(Debug, PartialEq)]
pub struct Difference {
    pub key: String,
    pub path: String,
    pub a: Option<Value>,
    pub b: Option<Value>,
}

impl Difference {
    /// `path is A in the file, B here`, each value shown where the two differ.
    pub fn describe(&self, a_name: &str, b_name: &str) -> String {
        let (a, b) = shown(self.a.as_ref(), self.b.as_ref());
        format!("{} is {a} {a_name}, {b} {b_name}", self.path)
    }
}

/// The first difference between `a` and `b` (objects), depth first in key order.
pub fn first_difference(a: &Value, b: &Value) -> Option<Difference> {
    let (Some(ao), Some(bo)) = (a.as_object(), b.as_object()) else {
        return (a != b).then(|| Difference {
            key: "inputs".into(),
            path: "inputs".into(),
            a: Some(a.clone()),
            b: Some(b.clone()),
        });
    };
    let key = ao
        .keys()
        .chain(bo.keys())
        .find(|k| ao.get(k.as_str()) != bo.get(k.as_str()))?
        .clone();
    let (path, a, b) = deepest(key.clone(), ao.get(&key), bo.get(&key));
    Some(Difference { key, path, a, b })
}

/// Walks into objects and arrays to the first leaf where `a` and `b` differ.
fn deepest(
    path: String,
    a: Option<&Value>,
    b: Option<&Value>,
) -> (String, Option<Value>, Option<Value>) {
    match (a, b) {
        (Some(Value::Object(x)), Some(Value::Object(y))) => {
            if let Some(k) = x
                .keys()
                .chain(y.keys())
                .find(|k| x.get(k.as_str()) != y.get(k.as_str()))
            {
                return deepest(format!("{path}.{k}"), x.get(k), y.get(k));
            }
        }
        (Some(Value::Array(x)), Some(Value::Array(y))) => {
            let n = x.len().max(y.len());
            if let Some(i) = (0..n).find(|&i| x.get(i) != y.get(i)) {
                return deepest(format!("{path}[{i}]"), x.get(i), y.get(i));
            }
        }
        _ => {}
    }
    (path, a.cloned(), b.cloned())
}

/// Both values as short JSON; long ones cut to a window around their first difference, so
/// the two never look alike.
fn shown(a: Option<&Value>, b: Option<&Value>) -> (String, String) {
    let text = |v: Option<&Value>| v.map_or_else(|| "nothing".to_string(), Value::to_string);
    let (a, b) = (text(a), text(b));
    const WIDTH: usize = 60;
    let (ac, bc): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if ac.len() <= WIDTH && bc.len() <= WIDTH {
        return (a, b);
    }
    let first = ac.iter().zip(&bc).take_while(|(x, y)| x == y).count();
    let from = first.saturating_sub(WIDTH / 3);
    let cut = |c: &[char]| {
        let to = (from + WIDTH).min(c.len());
        let mut s: String = c[from.min(c.len())..to].iter().collect();
        if from > 0 {
            s = format!("…{s}");
        }
        if to < c.len() {
            s.push('…');
        }
        s
    };
    (cut(&ac), cut(&bc))
}

/// The first difference between a candidate as the file holds it and as this tune draws it.
pub fn config_difference(held: &Config, now: &Config) -> String {
    let json = |c: &Config| serde_json::to_value(c).unwrap_or(Value::Null);
    match first_difference(&json(held), &json(now)) {
        Some(d) => d.describe("in the file", "here"),
        None => "no value differs".into(),
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::paper20;
    use serde_json::json;

    /// A run on paper20 as a real colony makes one: A* there is 33.3137… (no corner cuts).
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

    fn inputs() -> Value {
        json!({"budget": 10, "seed": 1, "maps": [{"name": "paper20"}]})
    }

    /// A race file with a header, one candidate and three runs.
    fn written(dir: &Path) -> PathBuf {
        let path = dir.join("race.jsonl");
        let mut f = RaceFile::create(&path, &inputs(), false).unwrap();
        f.candidate(0, &Config::default()).unwrap();
        f.runs(&[(0, 0, 0, &outcome(1, 33.313_708_498_984_77))])
            .unwrap();
        f.runs(&[(0, 1, 0, &outcome(2, 34.0)), (0, 2, 0, &outcome(3, 35.5))])
            .unwrap();
        path
    }

    #[test]
    fn runs_round_trip_exactly_and_a_cut_last_line_is_ignored() {
        let dir = tempfile::tempdir().unwrap();
        let path = written(dir.path());
        let maps = [paper20()];
        // A crash in the middle of a line.
        let mut text = std::fs::read_to_string(&path).unwrap();
        text += "{\"run\":[0,3,0],\"outc";
        std::fs::write(&path, &text).unwrap();
        let (mut f, j) = RaceFile::resume(&path, &inputs(), &maps).unwrap();
        assert_eq!(
            j.runs[&(0, 0, 0)],
            outcome(1, 33.313_708_498_984_77),
            "every bit"
        );
        assert_eq!(j.runs.len(), 3);
        assert_eq!(j.candidates[&0], Config::default());
        f.runs(&[(0, 3, 0, &outcome(4, 34.5))]).unwrap();
        drop(f);
        let (_, j) = RaceFile::resume(&path, &inputs(), &maps).unwrap();
        assert_eq!(j.runs.len(), 4, "the cut line gave way to a whole one");
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            !text.contains("outc\n") && text.ends_with("\"}\n"),
            "{text}"
        );
    }

    #[test]
    fn every_line_changed_by_one_byte_is_refused_at_its_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = written(dir.path());
        let good = std::fs::read_to_string(&path).unwrap();
        let maps = [paper20()];
        let lines: Vec<&str> = good.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            // A digit changed where there is one, else a letter: still valid JSON mostly.
            let at = line.find(|c: char| c.is_ascii_digit()).unwrap();
            let mut bytes = line.as_bytes().to_vec();
            bytes[at] = if bytes[at] == b'9' {
                b'8'
            } else {
                bytes[at] + 1
            };
            let mut edited = lines.clone();
            let changed = String::from_utf8(bytes).unwrap();
            edited[i] = &changed;
            std::fs::write(&path, edited.join("\n") + "\n").unwrap();
            let e = RaceFile::resume(&path, &inputs(), &maps)
                .unwrap_err()
                .to_string();
            let place = format!("{}:{}:1: ", path.display(), i + 1);
            assert!(e.starts_with(&place), "line {}: {e}", i + 1);
            assert!(
                e.contains(&format!("cut the file before line {}", i + 1)),
                "{e}"
            );
        }
        // Removing a line breaks the chain at the one after it.
        let mut fewer = lines.clone();
        fewer.remove(2);
        std::fs::write(&path, fewer.join("\n") + "\n").unwrap();
        let e = RaceFile::resume(&path, &inputs(), &maps)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with(&format!("{}:3:1: ", path.display())), "{e}");
    }

    /// Writes `lines` as a race file whose chain is whole (as a forger would).
    fn sealed(path: &Path, lines: &[Value]) {
        let mut last = String::new();
        let mut text = String::new();
        for l in lines {
            let body = l.to_string();
            last = chain(&last, &body);
            text += &format!("{}{HASH_KEY}{last}\"}}\n", &body[..body.len() - 1]);
        }
        std::fs::write(path, text).unwrap();
    }

    #[test]
    fn records_that_cannot_be_true_are_refused_even_with_a_whole_chain() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("forged.jsonl");
        let maps = [paper20()];
        let header = json!({"antlab_race": FORMAT, "inputs": inputs()});
        let candidate = json!({"candidate": 0, "config": Config::default()});
        let run = |key: [usize; 3], o: &RunOutcome| json!({"run": key, "outcome": serde_json::to_value(Recorded::from(o)).unwrap()});
        let cases = [
            (
                vec![run([0, 0, 0], &outcome(1, 25.0))],
                3,
                "below the map's A* optimum",
            ),
            (
                vec![run([0, 0, 0], &outcome(1, -5.0))],
                3,
                "not a path length",
            ),
            (
                vec![run([0, 0, 0], &outcome(9, 34.0))],
                3,
                "round 0 runs with colony seed 1",
            ),
            (
                vec![run([0, 0, 4], &outcome(1, 34.0))],
                3,
                "map 4, but the race has 1",
            ),
            (
                vec![run([1, 0, 0], &outcome(1, 34.0))],
                3,
                "before its candidate record",
            ),
            (
                vec![
                    run([0, 0, 0], &outcome(1, 34.0)),
                    run([0, 0, 0], &outcome(1, 34.0)),
                ],
                4,
                "recorded twice",
            ),
        ];
        for (runs, line, why) in cases {
            let mut lines = vec![header.clone(), candidate.clone()];
            lines.extend(runs);
            sealed(&path, &lines);
            let e = RaceFile::resume(&path, &inputs(), &maps)
                .unwrap_err()
                .to_string();
            assert!(
                e.starts_with(&format!("{}:{line}:1: ", path.display())),
                "{why}: {e}"
            );
            assert!(e.contains(why), "{why}: {e}");
        }
        sealed(
            &path,
            &[header, candidate, run([0, 0, 0], &outcome(1, 34.0))],
        );
        assert!(RaceFile::resume(&path, &inputs(), &maps).is_ok());
    }

    #[test]
    fn other_inputs_name_the_flag_and_the_first_value_that_differs() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("race.jsonl");
        let long = |end: &str| format!("{}{end}", "a".repeat(70));
        let stored = json!({"budget": 10, "maps": [{"name": "m", "hash": long("1")}]});
        drop(RaceFile::create(&path, &stored, false).unwrap());
        let here = json!({"budget": 10, "maps": [{"name": "m", "hash": long("2")}]});
        let e = RaceFile::resume(&path, &here, &[]).unwrap_err().to_string();
        assert!(
            e.contains("--maps (or --start/--target) differs (maps[0].hash is"),
            "{e}"
        );
        assert!(e.contains("aaa1\"") && e.contains("aaa2\""), "{e}");
        let e = RaceFile::resume(&path, &json!({"budget": 20, "maps": stored["maps"]}), &[])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--budget differs (budget is 10 in the file, 20 here)"),
            "{e}"
        );
        let mut other = Config::default();
        other.params.rho = 0.3;
        let d = config_difference(&Config::default(), &other);
        assert_eq!(d, "params.rho is 0.2 in the file, 0.3 here");
    }

    #[test]
    fn a_race_file_is_replaced_only_with_force_and_never_another_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("keep.jsonl");
        drop(RaceFile::create(&path, &inputs(), false).unwrap());
        let e = RaceFile::create(&path, &inputs(), false)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("unfinished race; continue it with --resume"),
            "{e}"
        );
        let (mut f, _) = RaceFile::resume(&path, &inputs(), &[]).unwrap();
        f.finish().unwrap();
        drop(f);
        let e = RaceFile::create(&path, &inputs(), false)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("holds a finished race") && e.contains("--force"),
            "{e}"
        );
        assert!(RaceFile::create(&path, &inputs(), true).is_ok());
        let other = dir.path().join("other.txt");
        std::fs::write(&other, "my notes\n").unwrap();
        assert!(
            RaceFile::create(&other, &inputs(), true).is_err(),
            "never another file"
        );
        assert_eq!(std::fs::read_to_string(&other).unwrap(), "my notes\n");
    }

    #[cfg(unix)]
    #[test]
    fn a_race_file_open_for_writing_is_locked_against_a_second_tune() {
        let dir = tempfile::tempdir().unwrap();
        let path = written(dir.path());
        let (first, _) = RaceFile::resume(&path, &inputs(), &[paper20()]).unwrap();
        let e = RaceFile::resume(&path, &inputs(), &[paper20()])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("another antlab tune is writing this race file"),
            "{e}"
        );
        let e = RaceFile::create(&path, &inputs(), true)
            .unwrap_err()
            .to_string();
        assert!(e.contains("locked"), "{e}");
        drop(first);
        assert!(RaceFile::resume(&path, &inputs(), &[paper20()]).is_ok());
    }
}

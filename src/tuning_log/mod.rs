//! The tuning log (issue 11 part 4): what a workbench session changed while the colony
//! ran — parameters (old and new value), variant keys, presets loaded or reloaded,
//! restarts, map edits — each with the position in the run where it applied (the
//! iteration and the number of ant moves made). With the map (path and content hash), the
//! seed and the starting configuration, that determines the run (SPEC 3,
//! "Reproducibility"): [`replay`] re-runs it headless, bit for bit.
//!
//! A log is RON, written beside a saved preset (`my.ron` → `my.log.ron`). Every error
//! reading one names the file, line and column ([`SourceError`]), including the ones found
//! only while replaying (a change past the end of the run, a map that has changed).

pub mod locate;
mod record;
pub mod replay;

pub use record::Recorder;
pub use replay::{Replayed, replay};

use crate::colony::registry::{self, Kind, ParamSpec, Value};
use crate::colony::{Colony, Config};
use crate::fsio::{Input, SourceError};
use crate::grid::{Pos, content_hash};
use locate::Step;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The format written; a log of another version is refused.
pub const VERSION: u32 = 1;
/// What a log's file name ends with, beside its preset's stem.
pub const SUFFIX: &str = ".log.ron";
/// A tuning log, and the most of it read (a long session of arrow presses is a few hundred
/// kilobytes).
pub const LOG_FILE: Input = Input::new("a tuning log", 64 * 1024 * 1024);

/// Where in a run something happened: during (or just before) iteration `iteration`,
/// after `moves` ant moves of the run. Between two iterations a position names the next
/// one; the move count tells the ant moves apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Position {
    pub iteration: usize,
    #[serde(rename = "move")]
    pub moves: u64,
}

impl Position {
    /// Where `colony` is now.
    pub fn of(colony: &Colony) -> Position {
        Position {
            iteration: colony.current_iteration(),
            moves: colony.moves(),
        }
    }
}

impl std::fmt::Display for Position {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "iteration {}, move {}", self.iteration, self.moves)
    }
}

/// A `.scen` problem the map came from (carried into the result's `"map"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioRecord {
    pub file: PathBuf,
    pub index: usize,
    pub optimal: f64,
}

/// The map a log starts on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapRecord {
    /// How results name it.
    pub name: String,
    /// The map file (as the workbench was given it); none for the bundled map and maps
    /// made in the workbench, whose text is then in `text`.
    pub path: Option<PathBuf>,
    /// The file's absolute path when the log began, looked at when `path` is found
    /// neither from the working directory nor beside the log.
    #[serde(default)]
    pub absolute: Option<PathBuf>,
    /// SHA-256 of the file's bytes (of `text` when there is no file), as results record it.
    pub hash: String,
    #[serde(default)]
    pub text: Option<String>,
    pub start: Pos,
    pub target: Pos,
    #[serde(default)]
    pub scenario: Option<ScenarioRecord>,
}

/// How results name the preset: its label and its file, if it came from one.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PresetLabel {
    pub name: String,
    #[serde(default)]
    pub file: Option<PathBuf>,
}

/// A parameter value as the log writes it: a number, `true`/`false`, or an option's name.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum LogValue {
    Bool(bool),
    Int(u64),
    Float(f64),
    Text(String),
}

impl From<Value> for LogValue {
    fn from(v: Value) -> LogValue {
        match v {
            Value::Int(i) => LogValue::Int(i as u64),
            Value::Float(x) => LogValue::Float(x),
            Value::Bool(b) => LogValue::Bool(b),
            Value::Choice(c) => LogValue::Text(c.to_string()),
        }
    }
}

impl LogValue {
    /// The typed value of `spec` it stands for, range checked.
    pub fn value(&self, spec: &'static ParamSpec) -> Result<Value, String> {
        let v = match (self, spec.kind) {
            (LogValue::Text(t), _) => spec.parse(t).map_err(|e| e.to_string())?,
            (LogValue::Bool(b), _) => Value::Bool(*b),
            (LogValue::Int(i), Kind::Float(_)) => Value::Float(*i as f64),
            (LogValue::Int(i), _) => Value::Int(*i as usize),
            (LogValue::Float(x), _) => Value::Float(*x),
        };
        spec.check(v).map_err(|e| e.to_string())
    }
}

/// One parameter's change.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamChange {
    pub param: String,
    pub old: LogValue,
    pub new: LogValue,
}

impl ParamChange {
    pub fn new(spec: &ParamSpec, old: Value, new: Value) -> ParamChange {
        ParamChange {
            param: spec.name.to_string(),
            old: old.into(),
            new: new.into(),
        }
    }

    /// The parameter and both values, checked; the error says which part is wrong.
    pub fn checked(&self) -> Result<(&'static ParamSpec, Value, Value), (&'static str, String)> {
        let spec = registry::lookup(&self.param).map_err(|e| ("param", e.to_string()))?;
        let old = self.old.value(spec).map_err(|e| ("old", e))?;
        let new = self.new.value(spec).map_err(|e| ("new", e))?;
        Ok((spec, old, new))
    }
}

/// A change of the map: the cells that changed (or, when its size changed, the whole
/// map), S and T, and what the map is called from then on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapChange {
    pub name: String,
    #[serde(default)]
    pub path: Option<PathBuf>,
    pub start: Pos,
    pub target: Pos,
    /// (cell, blocked) for every cell that changed.
    #[serde(default)]
    pub cells: Vec<(Pos, bool)>,
    /// The whole map in the native format, when its size changed.
    #[serde(default)]
    pub text: Option<String>,
    /// [`canonical_hash`] of the map after the change.
    pub hash: String,
    /// A live edit: the run went on on the edited map, its pheromone and iteration kept
    /// (`Colony::edit_map`); otherwise it started over on it. Written only when true, so
    /// that a log without live edits reads as before.
    #[serde(default, skip_serializing_if = "is_false")]
    pub live: bool,
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// What happened.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Change {
    /// Parameters changed at once: one from the panel, several from a variant key or a
    /// preset loaded or reloaded (`what` says which). A switch, option or diagonal rule
    /// among them restarts the run with the same seed, as in the workbench.
    Set {
        what: String,
        params: Vec<ParamChange>,
    },
    /// The run started over with `seed`.
    Restart { seed: u64 },
    /// The map changed; the run starts over on it (same seed).
    Map(MapChange),
}

/// A change and where in the run it applied.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    pub at: Position,
    pub change: Change,
}

/// Where the workbench was when the log was saved, and how it named the preset then.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct End {
    pub at: Position,
    pub preset: PresetLabel,
}

/// A whole log.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuningLog {
    pub version: u32,
    pub map: MapRecord,
    pub seed: u64,
    /// The preset's label when the log began.
    pub preset: PresetLabel,
    /// Every parameter, switch and option when the log began.
    pub config: Config,
    pub changes: Vec<Entry>,
    pub end: End,
}

/// A log read from text, with the text kept to place later errors in it.
#[derive(Clone, Debug)]
pub struct LogFile {
    pub log: TuningLog,
    pub file: String,
    text: String,
}

impl LogFile {
    /// An error at `path` in the log's text.
    pub fn error_at(&self, path: &[Step<'_>], message: impl Into<String>) -> SourceError {
        at(&self.text, &self.file, path, message)
    }

    pub fn text(&self) -> &str {
        &self.text
    }
}

fn at(text: &str, file: &str, path: &[Step<'_>], message: impl Into<String>) -> SourceError {
    let (line, col) = locate::position(text, path);
    SourceError::At {
        file: file.to_string(),
        line,
        col,
        message: message.into(),
    }
}

impl TuningLog {
    /// The log as RON: the map, seed and starting configuration laid out, then one
    /// change per line, with a comment saying how to replay it.
    pub fn to_ron(&self) -> String {
        let pretty = |v: &dyn erased::Ser| v.pretty().replace('\n', "\n    ");
        let compact = |v: &dyn erased::Ser| v.compact();
        let mut out = format!(
            "// antlab tuning log (version {VERSION}): `antlab run --replay FILE` re-runs it.\n\
             // Each change applied at (iteration, move): the iteration under way (or the next)\n\
             // and the ant moves made in the run so far.\n(\n"
        );
        out += &format!("    version: {},\n", self.version);
        out += &format!("    map: {},\n", pretty(&self.map));
        out += &format!("    seed: {},\n", self.seed);
        out += &format!("    preset: {},\n", compact(&self.preset));
        out += &format!("    config: {},\n", pretty(&self.config));
        out += "    changes: [\n";
        for e in &self.changes {
            out += &format!("        {},\n", compact(e));
        }
        out += "    ],\n";
        out += &format!("    end: {},\n)\n", compact(&self.end));
        out
    }

    /// Parses and checks RON text (everything that can be checked without running);
    /// `file` names the source in errors.
    pub fn parse(text: &str, file: &str) -> Result<LogFile, SourceError> {
        let log: TuningLog = ron::Options::default().from_str(text).map_err(|e| {
            let mut message = e.code.to_string();
            if e.code == ron::Error::Eof {
                message = format!("the file ends early (truncated?): {message}");
            }
            SourceError::At {
                file: file.to_string(),
                line: e.span.start.line.max(1),
                col: e.span.start.col.max(1),
                message,
            }
        })?;
        let f = LogFile {
            log,
            file: file.to_string(),
            text: text.to_string(),
        };
        f.check()?;
        Ok(f)
    }

    /// Reads and checks a log file.
    pub fn load(path: &Path) -> Result<LogFile, SourceError> {
        let text = crate::fsio::read_text(path, LOG_FILE)?;
        TuningLog::parse(&text, &path.display().to_string())
    }

    /// Saves atomically.
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        crate::fsio::write_atomic(path, self.to_ron().as_bytes())
    }
}

impl LogFile {
    /// What can be checked before running: the version, the starting configuration,
    /// every parameter and value, positions in order within a run, the end after the last.
    fn check(&self) -> Result<(), SourceError> {
        let log = &self.log;
        if log.version != VERSION {
            return Err(self.error_at(
                &[Step::Field("version")],
                format!(
                    "version {}: this antlab reads tuning logs of version {VERSION}",
                    log.version
                ),
            ));
        }
        if let Err(e) = log.config.validate() {
            return Err(self.error_at(
                &[Step::Field("config"), Step::Field(e.field)],
                e.to_string(),
            ));
        }
        let mut last: Option<Position> = None;
        let mut last_entry: Option<(usize, Position)> = None;
        for (i, entry) in log.changes.iter().enumerate() {
            let here = [Step::Field("changes"), Step::Index(i)];
            if let Some(p) = last
                && !follows(p, entry.at)
            {
                return Err(self.error_at(
                    &[here[0], here[1], Step::Field("at")],
                    format!("at {}: before the change above it ({p})", entry.at),
                ));
            }
            last = Some(entry.at);
            last_entry = Some((i, entry.at));
            match &entry.change {
                Change::Set { params, .. } => {
                    for (j, p) in params.iter().enumerate() {
                        if let Err((field, message)) = p.checked() {
                            return Err(self.error_at(
                                &[
                                    here[0],
                                    here[1],
                                    Step::Field("params"),
                                    Step::Index(j),
                                    Step::Field(field),
                                ],
                                message,
                            ));
                        }
                    }
                }
                Change::Restart { .. } => {}
                Change::Map(_) => {}
            }
            if entry.change.restarts() {
                last_entry = None;
                last = Some(Position {
                    iteration: 1,
                    moves: 0,
                });
            }
        }
        // A change after the end is named at the change (the likelier slip); the end
        // before the start of a restarted run, at the end.
        if let Some((i, p)) = last_entry
            && !follows(p, log.end.at)
        {
            return Err(self.error_at(
                &[Step::Field("changes"), Step::Index(i), Step::Field("at")],
                format!("{p} is past the end of the log ({})", log.end.at),
            ));
        }
        if let Some(p) = last
            && !follows(p, log.end.at)
        {
            return Err(self.error_at(
                &[Step::Field("end"), Step::Field("at")],
                format!("the end ({}) is before the last change ({p})", log.end.at),
            ));
        }
        Ok(())
    }
}

/// True when `b` can come after `a` in one run (or is the same position).
fn follows(a: Position, b: Position) -> bool {
    b.moves > a.moves || (b.moves == a.moves && b.iteration >= a.iteration)
}

impl Change {
    /// True when the change starts the run over: a restart, a map change, or parameters
    /// among which a switch, an option or the diagonal rule changed (the rule of
    /// [`Config::needs_restart`]).
    pub fn restarts(&self) -> bool {
        match self {
            Change::Restart { .. } => true,
            Change::Map(m) => !m.live,
            Change::Set { params, .. } => params.iter().any(|p| {
                p.checked().is_ok_and(|(spec, old, new)| {
                    spec.effect == registry::Effect::Restart && old != new
                })
            }),
        }
    }
}

/// RON text of the parts of a log, without naming each part's type.
mod erased {
    pub trait Ser {
        fn pretty(&self) -> String;
        fn compact(&self) -> String;
    }

    impl<T: serde::Serialize> Ser for T {
        fn pretty(&self) -> String {
            let config = ron::ser::PrettyConfig::new()
                .struct_names(false)
                .indentor("    ".to_string());
            ron::ser::to_string_pretty(self, config).expect("a tuning log always serialises")
        }

        fn compact(&self) -> String {
            // Spaces after commas and colons, on one line.
            let config = ron::ser::PrettyConfig::new()
                .struct_names(false)
                .compact_structs(true)
                .compact_arrays(true)
                .compact_maps(true)
                .new_line(" ".to_string())
                .indentor(String::new());
            ron::ser::to_string_pretty(self, config).expect("a tuning log always serialises")
        }
    }
}

/// The file a log is saved to beside the preset at `preset` (`my.ron` → `my.log.ron`).
pub fn path_beside(preset: &Path) -> PathBuf {
    let stem = preset
        .file_stem()
        .map_or_else(|| "preset".into(), |s| s.to_string_lossy().into_owned());
    preset.with_file_name(format!("{stem}{SUFFIX}"))
}

/// True for a tuning log's file name (the preset picker leaves them out).
pub fn is_log_file(path: &Path) -> bool {
    path.file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.ends_with(SUFFIX))
}

/// The content hash of a map as the log knows it after a change: of the native text of
/// the grid with S and T marked, so both sides of a replay compute it the same way.
pub fn canonical_hash(map: &crate::grid::Map) -> String {
    content_hash(map.to_text().as_bytes())
}

//! `keys.ron`: a user's changes to the default keys, read at start from antlab's
//! configuration folder (`crate::config_dir`: `$ANTLAB_CONFIG_DIR`, else
//! `~/.config/antlab` or the platform's; gitui's `key_bindings.ron` is the model). It names only the bindings it changes, by the names
//! of the key table of docs/workbench.md, each with one key or a list (an empty list unbinds):
//!
//! ```ron
//! {
//!     "normal.run": "ctrl-r",
//!     "edit.toggle_obstacle": ["x", "space", "enter"],
//! }
//! ```
//!
//! A typo (an unknown name, a key that does not parse, broken RON) is an error naming
//! the file, line and column. Overrides that collide with other bindings are dropped and
//! the workbench says so at start, in one line.

use super::{Key, Keymap};
use crate::fsio::{Input, SourceError};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub const FILE: &str = "keys.ron";

/// A keys file, and the most of it read.
const KEYS_FILE: Input = Input::new("a keys file", 256 * 1024);

/// The user's configuration folder for antlab, where `keys.ron` is read.
pub fn default_dir() -> Option<PathBuf> {
    crate::config_dir::dir()
}

/// What a `keys.ron` gave: the keymap in force and the overrides dropped for colliding.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    pub keymap: Keymap,
    pub file: PathBuf,
    /// How many bindings the file changed (after dropping the colliding ones).
    pub changed: usize,
    pub dropped: Vec<String>,
}

impl Loaded {
    /// The one line the workbench shows at start, if any.
    pub fn message(&self) -> Option<String> {
        (!self.dropped.is_empty()).then(|| {
            let others = match self.changed {
                0 => "no other change".to_string(),
                1 => "1 other change applies".to_string(),
                n => format!("{n} other changes apply"),
            };
            format!(
                "{}: {} ({others})",
                self.file.display(),
                self.dropped.join("; "),
            )
        })
    }
}

/// Reads `dir/keys.ron` over `base`; Ok(None) when there is no such file.
pub fn load(dir: &Path, base: &Keymap) -> Result<Option<Loaded>, SourceError> {
    let path = dir.join(FILE);
    let file = path.display().to_string();
    let Some(text) = crate::fsio::read_text_if_exists(&path, KEYS_FILE)? else {
        return Ok(None);
    };
    let (keymap, changed, dropped) = parse(&text, &file, base)?;
    Ok(Some(Loaded {
        keymap,
        file: path,
        changed,
        dropped,
    }))
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Keys {
    One(String),
    Many(Vec<String>),
}

/// Applies the overrides of `text` to `base`: the keymap, how many bindings changed, and
/// the overrides dropped for colliding (see [`Keymap::with_overrides`]).
pub fn parse(
    text: &str,
    file: &str,
    base: &Keymap,
) -> Result<(Keymap, usize, Vec<String>), SourceError> {
    let map: BTreeMap<String, Keys> = ron::Options::default().from_str(text).map_err(|e| {
        SourceError::At {
            file: file.to_string(),
            line: e.span.start.line.max(1),
            col: e.span.start.col.max(1),
            message: format!(
                "{} (keys.ron is a map of binding names to keys: {{\"normal.run\": \"ctrl-r\"}})",
                e.code
            ),
        }
    })?;
    let at = |needle: &str, message: String| {
        let (line, col) = find(text, needle).unwrap_or((1, 1));
        SourceError::At {
            file: file.to_string(),
            line,
            col,
            message,
        }
    };
    let mut overrides = Vec::new();
    let mut errors = Vec::new();
    for (name, keys) in map {
        let quoted = format!("\"{name}\"");
        if base.find(&name).is_none() {
            let suffix = name.rsplit('.').next().unwrap_or(&name);
            let like: Vec<String> = base
                .bindings()
                .iter()
                .filter(|b| b.name == suffix)
                .map(|b| b.full_name())
                .collect();
            let hint = if like.is_empty() {
                "names are scope.name, as in the key table of docs/workbench.md (e.g. normal.run)"
                    .to_string()
            } else {
                format!("did you mean {}?", like.join(" or "))
            };
            errors.push(at(&quoted, format!("unknown binding {quoted}: {hint}")));
            continue;
        }
        let spelled = match keys {
            Keys::One(k) => vec![k],
            Keys::Many(v) => v,
        };
        let mut parsed = Vec::new();
        for k in spelled {
            match Key::parse(&k) {
                Ok(key) => parsed.push(key),
                Err(e) => {
                    // At the key that does not parse, not at the binding's name.
                    let (line, col) = find_value(text, &quoted, &format!("\"{k}\""))
                        .unwrap_or_else(|| find(text, &quoted).unwrap_or((1, 1)));
                    errors.push(SourceError::At {
                        file: file.to_string(),
                        line,
                        col,
                        message: format!("{name}: {e}"),
                    });
                }
            }
        }
        overrides.push((name, parsed));
    }
    // The first mistake in the file, as a reader would find it.
    if let Some(first) = errors.into_iter().min_by_key(|e| match e {
        SourceError::At { line, col, .. } => (*line, *col),
        SourceError::File { .. } => (0, 0),
    }) {
        return Err(first);
    }
    let (keymap, dropped) = base.with_overrides(&overrides);
    let changed = base
        .bindings()
        .iter()
        .zip(keymap.bindings())
        .filter(|(a, b)| a.keys != b.keys)
        .count();
    Ok((keymap, changed, dropped))
}

/// 1-based line and column of the byte offset `at`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// Where `needle` first appears outside a `//` comment.
pub(crate) fn find(text: &str, needle: &str) -> Option<(usize, usize)> {
    find_from(text, 0, needle).map(|at| line_col(text, at))
}

/// The byte offset where `needle` first appears outside a `//` comment at or after
/// `from`.
fn find_from(text: &str, from: usize, needle: &str) -> Option<usize> {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let end = offset + line.len();
        if end > from {
            let code = line.split("//").next().unwrap_or(line);
            let skip = from.saturating_sub(offset).min(code.len());
            if let Some(i) = code.get(skip..).and_then(|c| c.find(needle)) {
                return Some(offset + skip + i);
            }
        }
        offset = end;
    }
    None
}

/// Where the value `value` of the binding `name` stands (the first after the name).
pub(crate) fn find_value(text: &str, name: &str, value: &str) -> Option<(usize, usize)> {
    let at = find_from(text, 0, name)?;
    find_from(text, at + name.len(), value).map(|v| line_col(text, v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::command::Command;
    use crate::tui::keymap::Scope;

    #[test]
    fn only_the_named_bindings_change() {
        let base = Keymap::defaults();
        let (k, changed, dropped) = parse(
            "// mine\n{\n  \"normal.run\": \"ctrl-r\",\n  \"edit.toggle_obstacle\": [\"x\", \"enter\"],\n  \"edit.done\": [\"ctrl-d\"],\n}\n",
            "keys.ron",
            &base,
        )
        .expect("parses");
        assert!(dropped.is_empty(), "{dropped:?}");
        assert_eq!(changed, 3);
        let key = |s: &str| Key::parse(s).unwrap();
        assert_eq!(
            k.command(Scope::Normal, key("ctrl-r")),
            Some(Command::ToggleRun)
        );
        assert_eq!(k.command(Scope::Normal, key("space")), None);
        assert_eq!(
            k.command(Scope::Edit, key("enter")),
            Some(Command::ToggleObstacle)
        );
        assert_eq!(
            k.command(Scope::Normal, key("n")),
            base.command(Scope::Normal, key("n"))
        );
    }

    #[test]
    fn mistakes_name_the_line_and_column() {
        let base = Keymap::defaults();
        let err = parse("{\n  \"normal.rn\": \"x\",\n}", "k.ron", &base).unwrap_err();
        assert!(
            matches!(
                &err,
                SourceError::At {
                    line: 2,
                    col: 3,
                    ..
                }
            ),
            "{err}"
        );
        assert!(err.to_string().contains("normal.rn"), "{err}");
        let err = parse("{\n\n  \"run\": \"x\"}", "k.ron", &base).unwrap_err();
        assert!(err.to_string().contains("did you mean normal.run"), "{err}");
        let err = parse("{\"normal.run\": \"ctrl-\"}", "k.ron", &base).unwrap_err();
        assert!(
            matches!(
                &err,
                SourceError::At {
                    line: 1,
                    col: 16,
                    ..
                }
            ),
            "{err}"
        );
        let err = parse("{\"normal.run\": 3}", "k.ron", &base).unwrap_err();
        assert!(matches!(err, SourceError::At { .. }), "{err}");
        let err = parse("{\"normal.run\": \"x\"", "k.ron", &base).unwrap_err();
        assert!(matches!(err, SourceError::At { line: 1, .. }), "{err}");
    }

    #[test]
    fn a_colliding_override_is_dropped_and_reported_in_one_line() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join(FILE),
            "{\"normal.run\": \"n\", \"normal.restart\": \"ctrl-t\"}",
        )
        .unwrap();
        let base = Keymap::defaults();
        let loaded = load(dir.path(), &base).unwrap().expect("a file");
        let m = loaded.message().expect("a message");
        assert_eq!(m.lines().count(), 1);
        assert!(
            m.contains("normal.run") && m.contains("normal.step_iteration"),
            "{m}"
        );
        assert_eq!(loaded.changed, 1, "the restart override stands");
        let key = |s: &str| Key::parse(s).unwrap();
        assert_eq!(
            loaded.keymap.command(Scope::Normal, key("space")),
            Some(Command::ToggleRun)
        );
        assert_eq!(
            loaded.keymap.command(Scope::Normal, key("ctrl-t")),
            Some(Command::Restart)
        );
        assert!(load(&dir.path().join("none"), &base).unwrap().is_none());
    }
}

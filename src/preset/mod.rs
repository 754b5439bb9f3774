//! Presets (SPEC 6): RON files holding a name, the parameters, the strategy switches and
//! options, and an optional seed. Serde defaults let a preset hold only what it changes;
//! every error names the file, line and column, and for a value out of range the field.

pub mod builtin;
pub mod watch;

use crate::colony::{Config, Params, Strategies};
use crate::fsio::{Input, SourceError};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A preset file, and the most of it read.
pub const PRESET_FILE: Input = Input::new("a preset", 1024 * 1024);

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Preset {
    pub name: String,
    pub params: Params,
    pub strategies: Strategies,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
}

impl Default for Preset {
    fn default() -> Self {
        Preset {
            name: "msaaco".into(),
            params: Params::default(),
            strategies: Strategies::default(),
            seed: None,
        }
    }
}

impl Preset {
    pub fn from_config(name: &str, config: &Config, seed: Option<u64>) -> Preset {
        Preset {
            name: name.to_string(),
            params: config.params.clone(),
            strategies: config.strategies.clone(),
            seed,
        }
    }

    pub fn config(&self) -> Config {
        Config {
            params: self.params.clone(),
            strategies: self.strategies.clone(),
        }
    }

    /// Parses and validates RON text; `file` names the source in errors.
    pub fn parse(text: &str, file: &str) -> Result<Preset, SourceError> {
        // `seed: 5` as well as `seed: Some(5)`.
        let options = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let preset: Preset = options.from_str(text).map_err(|e| {
            // ron's span of a bad value starts at the white space before it: point at the
            // value itself.
            let (line, col) = past_blanks(text, e.span.start.line.max(1), e.span.start.col.max(1));
            let mut message = e.code.to_string();
            // ron says "Expected integer" without the field: name the field before the value.
            if let Some(field) = field_before(text, line, col)
                && !message.contains(&format!("`{field}`"))
            {
                message = format!("{field}: {message}");
            }
            let end = offset_of(text, e.span.end.line, e.span.end.col);
            if text[end.min(text.len())..].trim().is_empty() {
                message = format!("the file ends early (truncated?): {message}");
            }
            SourceError::At {
                file: file.to_string(),
                line,
                col,
                message,
            }
        })?;
        if let Err(e) = preset.config().validate() {
            let (line, col) = field_position(text, e.field).unwrap_or((1, 1));
            return Err(SourceError::At {
                file: file.to_string(),
                line,
                col,
                message: format!("{e}"),
            });
        }
        Ok(preset)
    }

    /// Reads, parses and validates a preset file.
    pub fn load(path: &Path) -> Result<Preset, SourceError> {
        let text = crate::fsio::read_text(path, PRESET_FILE)?;
        Preset::parse(&text, &path.display().to_string())
    }

    /// The preset as pretty RON, every field written out.
    pub fn to_ron(&self) -> String {
        let pretty = ron::ser::PrettyConfig::new()
            .struct_names(false)
            .indentor("    ".to_string());
        let body = ron::ser::to_string_pretty(self, pretty).expect("a preset always serialises");
        format!("// antlab preset (SPEC 6); fields left out take the MsAACO defaults.\n{body}\n")
    }

    /// Saves atomically.
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        crate::fsio::write_atomic(path, self.to_ron().as_bytes())
    }
}

/// Applies `name=value` assignments (as `--set` gives them) in order and validates the
/// final configuration once: `--set w_hmin=0.95 --set w_hmax=1` is the same as the other
/// order. On an error, the assignment to blame (the one naming the field a constraint
/// failed on, else the last) and why; `config` is then unchanged.
pub fn apply_assignments(
    config: &mut Config,
    assignments: &[String],
) -> Result<(), (String, crate::colony::registry::SetError)> {
    use crate::colony::registry::{self, SetError};
    let mut next = config.clone();
    for a in assignments {
        let (name, value) = a.split_once('=').ok_or_else(|| {
            let e = SetError::BadValue {
                name: a.clone(),
                message: "expected NAME=VALUE".into(),
            };
            (a.clone(), e)
        })?;
        let put = registry::lookup(name.trim()).and_then(|spec| {
            spec.parse(value.trim())
                .and_then(|v| spec.put(&mut next, v))
        });
        put.map_err(|e| (a.clone(), e))?;
    }
    if let Err(e) = next.validate() {
        let blamed = assignments
            .iter()
            .rev()
            .find(|a| a.split('=').next().map(str::trim) == Some(e.field))
            .or(assignments.last())
            .cloned()
            .unwrap_or_default();
        return Err((blamed, SetError::Range(e)));
    }
    *config = next;
    Ok(())
}

/// How results label a preset (issue 10 #6): a shipped preset by its name, a file by its
/// path — two files may carry the same internal `name` (a copy of msaaco.ron edited).
pub fn label(preset: &Preset, file: Option<&Path>) -> String {
    match file {
        Some(path) => path.display().to_string(),
        None => preset.name.clone(),
    }
}

/// The first (line, column), 1-based, at or after (`line`, `col`) that is no blank (space or
/// tab) of its line; (`line`, `col`) itself when the rest of the line is blank.
fn past_blanks(text: &str, line: usize, col: usize) -> (usize, usize) {
    let Some(l) = text.lines().nth(line - 1) else {
        return (line, col);
    };
    let blanks = l
        .chars()
        .skip(col - 1)
        .take_while(|c| *c == ' ' || *c == '\t')
        .count();
    if l.chars().count() > col - 1 + blanks {
        (line, col + blanks)
    } else {
        (line, col)
    }
}

/// The byte offset of 1-based (line, column) in `text` (clamped to its end).
fn offset_of(text: &str, line: usize, col: usize) -> usize {
    let mut offset = 0;
    for (i, l) in text.split_inclusive('\n').enumerate() {
        if i + 1 == line {
            return offset
                + l.char_indices()
                    .nth(col.saturating_sub(1))
                    .map_or(l.len(), |(b, _)| b);
        }
        offset += l.len();
    }
    text.len()
}

/// The field whose value sits at (line, col): the last `name:` before it on that line,
/// when nothing between them ends that field's value (a `,` or `)`: then the error is not
/// in its value, and naming it would blame the wrong field).
fn field_before(text: &str, line: usize, col: usize) -> Option<String> {
    let l = text.lines().nth(line.checked_sub(1)?)?;
    let upto: String = l.chars().take(col.saturating_sub(1)).collect();
    let colon = upto.rfind(':')?;
    if upto[colon..].contains([',', ')']) {
        return None;
    }
    let name: String = upto[..colon]
        .trim_end()
        .chars()
        .rev()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    (!name.is_empty()).then_some(name)
}

/// Line and column (1-based) of the first `field:` outside comments in RON text.
fn field_position(text: &str, field: &str) -> Option<(usize, usize)> {
    for (i, line) in text.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        let mut from = 0;
        while let Some(off) = code[from..].find(field) {
            let at = from + off;
            let before_ok = code[..at]
                .chars()
                .next_back()
                .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
            let rest = code[at + field.len()..].trim_start();
            if before_ok && rest.starts_with(':') {
                return Some((i + 1, code[..at].chars().count() + 1));
            }
            from = at + field.len();
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partial_preset_takes_defaults() {
        let p = Preset::parse("(name: \"mine\", params: (a: 2.0))", "p.ron").unwrap();
        assert_eq!(p.params.a, 2.0);
        assert_eq!(p.params.beta, 7.0);
        assert_eq!(p.strategies, Strategies::default());
    }

    #[test]
    fn round_trip_is_exact() {
        let mut p = Preset::default();
        p.params.rho = 0.123456789012345;
        p.params.diagonal = crate::grid::Diagonal::OneFree;
        p.strategies.deposit = crate::colony::Deposit::IterationBest;
        p.seed = Some(99);
        let again = Preset::parse(&p.to_ron(), "p.ron").unwrap();
        assert_eq!(again, p);
    }

    #[test]
    fn unknown_field_named_with_position() {
        let text = "(\n    name: \"x\",\n    params: (\n        rhoo: 0.3,\n    ),\n)\n";
        let e = Preset::parse(text, "p.ron").unwrap_err().to_string();
        assert!(e.starts_with("p.ron:4:"), "{e}");
        assert!(e.contains("rhoo"), "{e}");
    }

    #[test]
    fn out_of_range_names_field_line_and_column() {
        let text = "(\n    params: (\n        rho: 1.0, // too much\n    ),\n)\n";
        let e = Preset::parse(text, "p.ron").unwrap_err().to_string();
        assert_eq!(e, "p.ron:3:9: rho = 1: must be in (0, 1)");
    }

    #[test]
    fn every_out_of_range_field_is_named_with_its_position() {
        let cases = [
            ("ants", "0"),
            ("ants", "10001"),
            ("iterations", "0"),
            ("iterations", "100001"),
            ("alpha", "-0.5"),
            ("alpha", "51.0"),
            ("beta", "-1.0"),
            ("beta", "inf"),
            ("rho", "0.0"),
            ("rho", "1.0"),
            ("q", "-1.0"),
            ("q0_initial", "1.5"),
            ("a", "-2.0"),
            ("w_hmax", "1.1"),
            ("w_hmin", "-0.1"),
            ("w_hmin", "0.95"),
            ("k", "NaN"),
            ("z", "0.5"),
            ("n", "1.2"),
        ];
        for (field, value) in cases {
            let text = format!(
                "(\n    name: \"x\",\n    params: (\n        {field}: {value},\n    ),\n)\n"
            );
            let e = Preset::parse(&text, "p.ron").unwrap_err().to_string();
            assert!(e.starts_with("p.ron:4:9: "), "{field}={value}: {e}");
            assert!(e.contains(&format!("{field} = ")), "{field}={value}: {e}");
        }
    }

    #[test]
    fn a_ron_error_is_prefixed_with_its_own_field_only() {
        let e = Preset::parse("(params: (ants: 5), bogus: 3)", "p.ron").unwrap_err();
        assert!(!e.to_string().contains("ants:"), "{e}");
        assert!(e.to_string().contains("bogus"), "{e}");
        let e = Preset::parse("(params: (ants: 5, rho: true))", "p.ron").unwrap_err();
        assert_eq!(e.to_string(), "p.ron:1:25: rho: Expected float");
    }

    #[test]
    fn a_seed_is_a_plain_number_or_some() {
        for text in ["(seed: 5)", "(seed: Some(5))"] {
            assert_eq!(
                Preset::parse(text, "p.ron").unwrap().seed,
                Some(5),
                "{text}"
            );
        }
    }

    #[test]
    fn assignments_are_validated_once_all_are_applied() {
        let sets = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        for order in [["w_hmin=0.95", "w_hmax=1"], ["w_hmax=1", "w_hmin=0.95"]] {
            let mut c = Config::default();
            apply_assignments(&mut c, &sets(&order)).unwrap();
            assert_eq!((c.params.w_hmin, c.params.w_hmax), (0.95, 1.0));
        }
        let mut c = Config::default();
        let (blamed, e) = apply_assignments(&mut c, &sets(&["w_hmin=0.95", "ants=3"])).unwrap_err();
        assert_eq!(blamed, "w_hmin=0.95", "{e}");
        assert_eq!(c, Config::default(), "unchanged on an error");
    }

    #[test]
    fn field_position_skips_comments_and_longer_names() {
        let text = "// rho: in a comment\n(params: (w_hmax: 0.9, w_hmin: 0.95))";
        assert_eq!(field_position(text, "w_hmin"), Some((2, 24)));
        assert_eq!(field_position(text, "rho"), None);
    }
}

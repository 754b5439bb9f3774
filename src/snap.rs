//! Snapshot suites for users (`antlab snap record|check SUITE.ron`): a RON file lists cases —
//! a map, a preset and `--set` overrides, a seed, how many iterations, the overlays and the
//! frame size — and each case's text frame (what `antlab render` prints for it) is kept in
//! `SUITE.frames/NAME.txt` beside the suite. `check` renders every case again and diffs it
//! with the kept frame, so a researcher can pin a tuned preset's behaviour in their own CI.
//!
//! Every error in a suite names `file:line:col` — RON syntax and unknown fields from the
//! parser, and (found here) a missing map or preset, a size below the workbench's minimum,
//! an unknown overlay, a bad `--set`, a duplicate name — at the field of the case at fault.

use crate::fsio::{Input, SourceError};
use crate::search::Algo;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A suite file, and the most of it read.
pub const SUITE_FILE: Input = Input::new("a snapshot suite", 16 * 1024 * 1024);
/// A recorded frame, and the most of it read (a frame of the largest size is a few MB).
pub const FRAME_FILE: Input = Input::new("a recorded frame", 64 * 1024 * 1024);

/// The smallest frame a case may ask for: the workbench's minimum terminal.
pub const MIN_SIZE: (usize, usize) = (
    crate::tui::MIN_WIDTH as usize,
    crate::tui::MIN_HEIGHT as usize,
);
/// The largest frame a case may ask for (as `antlab render --size`).
pub const MAX_SIZE: (usize, usize) = (
    crate::tui::model::workspace::MAX_SIDE,
    crate::tui::model::workspace::MAX_SIDE,
);

/// A suite file.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suite {
    pub cases: Vec<Case>,
}

/// One frame to pin. Paths are relative to the suite's folder.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// The frame's file name (letters, digits, `-`, `_`, `.`).
    pub name: String,
    /// Map file (default: the bundled paper20 map).
    #[serde(default)]
    pub map: Option<String>,
    /// A preset file or a shipped preset's name.
    #[serde(default = "default_preset")]
    pub preset: String,
    /// Inline parameter overrides, as `--set` takes them: `["a=2", "deposit=all"]`.
    #[serde(default)]
    pub set: Vec<String>,
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// Iterations before the frame (default: the whole run).
    #[serde(default)]
    pub iterations: Option<usize>,
    /// Ant moves after the iterations.
    #[serde(default)]
    pub moves: usize,
    /// As `antlab render --overlays` takes them.
    #[serde(default = "default_overlays")]
    pub overlays: Vec<String>,
    /// (columns, rows).
    #[serde(default = "default_size")]
    pub size: (usize, usize),
}

fn default_preset() -> String {
    "msaaco".into()
}
fn default_seed() -> u64 {
    1
}
fn default_overlays() -> Vec<String> {
    vec!["best".into()]
}
fn default_size() -> (usize, usize) {
    (160, 50)
}

/// The overlay names `antlab render` takes besides the baselines.
const OVERLAYS: [&str; 7] = [
    "heat",
    "pheromone",
    "best",
    "iteration",
    "iteration-best",
    "ants",
    "candidates",
];

impl Case {
    /// The `antlab render` arguments of this case (run in the suite's folder).
    pub fn render_args(&self) -> Vec<String> {
        let mut a = vec!["render".to_string()];
        if let Some(m) = &self.map {
            a.extend(["--map".into(), m.clone()]);
        }
        a.extend(["--preset".into(), self.preset.clone()]);
        a.extend(["--seed".into(), self.seed.to_string()]);
        for s in &self.set {
            a.extend(["--set".into(), s.clone()]);
        }
        if let Some(k) = self.iterations {
            a.extend(["--iterations".into(), k.to_string()]);
        }
        if self.moves > 0 {
            a.extend(["--moves".into(), self.moves.to_string()]);
        }
        a.extend(["--overlays".into(), self.overlays.join(",")]);
        a.extend(["--size".into(), format!("{}x{}", self.size.0, self.size.1)]);
        a
    }

    /// The file holding this case's frame.
    pub fn frame_path(&self, suite: &Path) -> PathBuf {
        frames_dir(suite).join(format!("{}.txt", self.name))
    }
}

/// `SUITE.frames/` beside `SUITE.ron`.
pub fn frames_dir(suite: &Path) -> PathBuf {
    let stem = suite
        .file_stem()
        .map_or("suite".into(), |s| s.to_string_lossy().into_owned());
    suite
        .parent()
        .unwrap_or(Path::new(""))
        .join(format!("{stem}.frames"))
}

/// Reads and checks a suite: syntax, fields, and every case's map, preset, overrides, size
/// and overlays (paths relative to the suite's folder).
pub fn load(path: &Path) -> Result<Suite, SourceError> {
    let file = path.display().to_string();
    let at = |line: usize, col: usize, message: String| SourceError::at(&file, line, col, message);
    let text = crate::fsio::read_text(path, SUITE_FILE)?;
    // `map: "m.txt"` rather than `map: Some("m.txt")`.
    let options =
        ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    let suite: Suite = options.from_str(&text).map_err(|e| {
        at(
            e.span.start.line.max(1),
            e.span.start.col.max(1),
            e.code.to_string(),
        )
    })?;
    if suite.cases.is_empty() {
        return Err(at(1, 1, "the suite has no cases".into()));
    }
    let spans = case_spans(&text);
    let dir = path.parent().unwrap_or(Path::new(""));
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    for (i, case) in suite.cases.iter().enumerate() {
        let pos = |field: &str| {
            let offset = spans
                .get(i)
                .and_then(|&span| field_offset(&text, span, field).or(Some(span.0)))
                .unwrap_or(0);
            line_col(&text, offset)
        };
        let fail = |field: &str, message: String| {
            let (line, col) = pos(field);
            Err(at(line, col, format!("case {:?}: {message}", case.name)))
        };
        if case.name.is_empty()
            || !case
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
            || case.name.starts_with('.')
        {
            return fail(
                "name",
                "name: use letters, digits, '-', '_' and '.' (it names the frame's file)".into(),
            );
        }
        if suite.cases[..i].iter().any(|c| c.name == case.name) {
            return fail("name", "name: a case of that name comes earlier".into());
        }
        if let Some(m) = &case.map
            && let Err(e) = crate::grid::Map::load(&dir.join(m))
        {
            return fail("map", format!("map: {e}"));
        }
        let preset_file = dir.join(&case.preset);
        let preset = if preset_file.exists() {
            crate::preset::Preset::load(&preset_file).map_err(|e| e.to_string())
        } else {
            crate::preset::builtin::resolve(&case.preset)
                .map(|p| p.0)
                .map_err(|e| e.to_string())
        };
        let mut config = match preset {
            Ok(p) => p.config(),
            Err(e) => return fail("preset", format!("preset: {e}")),
        };
        if let Err((s, e)) = crate::preset::apply_assignments(&mut config, &case.set) {
            return fail("set", format!("set {s}: {e}"));
        }
        let (w, h) = case.size;
        if w < MIN_SIZE.0 || h < MIN_SIZE.1 {
            return fail(
                "size",
                format!(
                    "size ({w}, {h}) is below the smallest frame, ({}, {})",
                    MIN_SIZE.0, MIN_SIZE.1
                ),
            );
        }
        if w > MAX_SIZE.0 || h > MAX_SIZE.1 {
            return fail(
                "size",
                format!(
                    "size ({w}, {h}) is above the largest frame, ({}, {})",
                    MAX_SIZE.0, MAX_SIZE.1
                ),
            );
        }
        for o in &case.overlays {
            if !OVERLAYS.contains(&o.as_str()) && o.parse::<Algo>().is_err() {
                return fail(
                    "overlays",
                    format!(
                        "overlays: {o:?} is not one of {} or a baseline's name",
                        OVERLAYS.join(", ")
                    ),
                );
            }
        }
    }
    Ok(suite)
}

/// 1-based line and column of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// The RON text as (byte offset, depth, char) for every character outside strings and
/// comments — enough structure to find the cases and their fields.
fn code_chars(text: &str) -> Vec<(usize, usize, char)> {
    let mut out = Vec::new();
    let mut depth = 0usize;
    let mut it = text.char_indices().peekable();
    while let Some((i, c)) = it.next() {
        match c {
            '"' => {
                while let Some((_, d)) = it.next() {
                    match d {
                        '\\' => {
                            it.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
            }
            '/' if it.peek().is_some_and(|(_, d)| *d == '/') => {
                for (_, d) in it.by_ref() {
                    if d == '\n' {
                        break;
                    }
                }
            }
            '/' if it.peek().is_some_and(|(_, d)| *d == '*') => {
                it.next();
                let mut last = ' ';
                for (_, d) in it.by_ref() {
                    if last == '*' && d == '/' {
                        break;
                    }
                    last = d;
                }
            }
            '(' | '[' | '{' => {
                depth += 1;
                out.push((i, depth, c));
            }
            ')' | ']' | '}' => {
                out.push((i, depth, c));
                depth = depth.saturating_sub(1);
            }
            _ => out.push((i, depth, c)),
        }
    }
    out
}

/// Byte spans of the case tuples: the `(`…`)` at depth 3 (suite, list, case).
fn case_spans(text: &str) -> Vec<(usize, usize)> {
    let chars = code_chars(text);
    let mut spans = Vec::new();
    let mut open = None;
    for &(i, d, c) in &chars {
        match (c, d) {
            ('(', 3) => open = Some(i),
            (')', 3) => {
                if let Some(o) = open.take() {
                    spans.push((o, i));
                }
            }
            _ => {}
        }
    }
    spans
}

/// The offset of `field:` directly inside the case spanning `span`.
fn field_offset(text: &str, span: (usize, usize), field: &str) -> Option<usize> {
    let chars: Vec<(usize, usize, char)> = code_chars(text)
        .into_iter()
        .filter(|&(i, d, _)| i > span.0 && i < span.1 && d == 3)
        .collect();
    let mut k = 0;
    while k < chars.len() {
        let (start, _, c) = chars[k];
        if c.is_alphabetic() || c == '_' {
            let mut word = String::new();
            let mut j = k;
            while j < chars.len() && (chars[j].2.is_alphanumeric() || chars[j].2 == '_') {
                word.push(chars[j].2);
                j += 1;
            }
            while j < chars.len() && chars[j].2.is_whitespace() {
                j += 1;
            }
            if word == field && chars.get(j).is_some_and(|c| c.2 == ':') {
                return Some(start);
            }
            k = j.max(k + 1);
        } else {
            k += 1;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn cases_and_fields_are_found_past_strings_and_comments() {
        let text = "(\n  cases: [\n    (name: \"a(\", seed: 2), // (name: x)\n    /* ( */ (\n      name: \"b\",\n      size: (90, 30),\n    ),\n  ],\n)\n";
        let spans = case_spans(text);
        assert_eq!(spans.len(), 2);
        assert_eq!(
            line_col(text, field_offset(text, spans[0], "seed").unwrap()),
            (3, 18)
        );
        assert_eq!(
            line_col(text, field_offset(text, spans[1], "size").unwrap()),
            (6, 7)
        );
        assert_eq!(field_offset(text, spans[1], "seed"), None);
    }

    #[test]
    fn bad_suites_name_file_line_and_column() {
        let tmp = tempfile::tempdir().unwrap();
        let d = tmp.path();
        let ok = "(cases: [(name: \"one\")])";
        assert_eq!(
            load(&write(d, "ok.ron", ok)).unwrap().cases[0].size,
            (160, 50)
        );
        let cases = [
            ("(cases: [(name: \"x\", colour: 1)])", "1:22", "colour"),
            (
                "(cases: [\n  (name: \"x\"),\n  (name: \"y\",\n   map: \"nope.txt\"),\n])",
                "4:4",
                "no such file",
            ),
            (
                "(cases: [(name: \"x\",\n size: (40, 10))])",
                "2:2",
                "below the smallest frame, (80, 24)",
            ),
            (
                "(cases: [(name: \"x\", preset: \"nosuch\")])",
                "1:22",
                "no shipped preset",
            ),
            (
                "(cases: [(name: \"x\", set: [\"rho=2\"])])",
                "1:22",
                "set rho=2",
            ),
            (
                "(cases: [(name: \"x\", overlays: [\"best\", \"glow\"])])",
                "1:22",
                "\"glow\"",
            ),
            (
                "(cases: [(name: \"x\"), (name: \"x\")])",
                "1:24",
                "comes earlier",
            ),
            ("(cases: [(name: \"x\"", "1:18", "Expected comma"),
        ];
        for (text, at, what) in cases {
            let e = load(&write(d, "bad.ron", text)).unwrap_err().to_string();
            let prefix = format!("{}:{at}", d.join("bad.ron").display());
            assert!(e.starts_with(&prefix), "{text}: {e}");
            assert!(e.contains(what), "{text}: {e}");
            assert_eq!(e.lines().count(), 1);
        }
    }

    #[test]
    fn render_args_say_the_case() {
        let c = Case {
            name: "n".into(),
            map: Some("m.txt".into()),
            preset: "aco".into(),
            set: vec!["a=2".into()],
            seed: 3,
            iterations: Some(4),
            moves: 0,
            overlays: vec!["best".into(), "astar".into()],
            size: (100, 30),
        };
        assert_eq!(
            c.render_args().join(" "),
            "render --map m.txt --preset aco --seed 3 --set a=2 --iterations 4 --overlays best,astar --size 100x30"
        );
        assert_eq!(
            c.frame_path(Path::new("dir/s.ron")),
            Path::new("dir/s.frames/n.txt")
        );
    }
}

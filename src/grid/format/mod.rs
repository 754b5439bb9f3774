//! Map files (SPEC 2): the native text format, MovingAI `.map` and `.scen`, and 0/1
//! matrices. Every parse error is a [`SourceError`] naming the file, line and column.

mod matrix;
mod movingai;
mod native;

pub use movingai::{Scenario, parse_scen, write_scen};

use super::{Grid, Pos};
use crate::fsio::{Input, SourceError};
use std::fmt;
use std::path::Path;

/// The largest side a map may have, checked before anything is allocated.
pub const MAX_SIDE: usize = 8192;
/// The largest number of cells a map may have (4096 × 4096).
pub const MAX_CELLS: usize = 4096 * 4096;
/// A map file, and the most of it read.
pub const MAP_FILE: Input = Input::new("a map file", 64 * 1024 * 1024);
/// A MovingAI scenario file (the largest of the benchmark sets is a few megabytes).
pub const SCEN_FILE: Input = Input::new("a scenario file", 64 * 1024 * 1024);

/// Which file format a map came from (and is saved back in).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapFormat {
    /// `.` free, `#` obstacle, `S` start, `T` target, `;` comments.
    Native,
    /// MovingAI `type octile` maps: `.`, `G`, `S` passable, everything else blocked.
    MovingAi,
    /// MATLAB-style 0/1 matrix: 0 free, 1 obstacle.
    Matrix,
}

impl fmt::Display for MapFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MapFormat::Native => "native",
            MapFormat::MovingAi => "movingai",
            MapFormat::Matrix => "matrix",
        })
    }
}

/// A comment line of a native map and where it stands: before row `before_row` (equal to
/// the number of rows for comments after the last row).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Comment {
    pub before_row: usize,
    /// The text after the leading `;`.
    pub text: String,
}

/// A loaded map: the grid, the optional start and target it marks, and what is needed to
/// write it back (comments, format).
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub grid: Grid,
    pub start: Option<Pos>,
    pub target: Option<Pos>,
    pub comments: Vec<Comment>,
    pub format: MapFormat,
}

impl Map {
    /// A map of the native format without comments.
    pub fn new(grid: Grid, start: Option<Pos>, target: Option<Pos>) -> Self {
        Map {
            grid,
            start,
            target,
            comments: Vec::new(),
            format: MapFormat::Native,
        }
    }

    /// The first comment, which by convention names the map's source.
    pub fn title(&self) -> Option<&str> {
        self.comments.first().map(|c| c.text.trim())
    }

    /// Parses `text` in the given format; `file` names the source in errors.
    pub fn parse(text: &str, file: &str, format: MapFormat) -> Result<Map, SourceError> {
        match format {
            MapFormat::Native => native::parse(text, file),
            MapFormat::MovingAi => movingai::parse_map(text, file),
            MapFormat::Matrix => matrix::parse(text, file),
        }
    }

    /// Parses `text`, recognising its format from the file name and the contents.
    pub fn parse_detect(text: &str, file: &str) -> Result<Map, SourceError> {
        Map::parse(text, file, detect_format(file, text))
    }

    /// Reads and parses a map file of any supported format.
    pub fn load(path: &Path) -> Result<Map, SourceError> {
        Map::load_with_bytes(path).map(|(map, _)| map)
    }

    /// [`Map::load`], also returning the file's bytes (to hash them).
    pub fn load_with_bytes(path: &Path) -> Result<(Map, Vec<u8>), SourceError> {
        let file = path.display().to_string();
        let bytes = crate::fsio::read_bytes(path, MAP_FILE)?;
        let text = crate::fsio::decode_utf8(&bytes, &file, MAP_FILE.what)?;
        Ok((Map::parse_detect(&text, &file)?, bytes))
    }

    /// The map in its own format's text.
    pub fn to_text(&self) -> String {
        match self.format {
            MapFormat::Native => native::write(self),
            MapFormat::MovingAi => movingai::write_map(self),
            MapFormat::Matrix => matrix::write(self),
        }
    }

    /// Saves the map atomically in its own format, keeping its comments.
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        crate::fsio::write_atomic(path, self.to_text().as_bytes())
    }
}

/// Guesses the format: `.map` or a `type` header is MovingAI, a first row of digits (with
/// a `0` or `1`) and separators is a matrix, anything else is the native format.
pub fn detect_format(file: &str, text: &str) -> MapFormat {
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with(';') && !l.starts_with('%'));
    if file.ends_with(".map") || first.is_some_and(|l| l.starts_with("type ")) {
        return MapFormat::MovingAi;
    }
    // A native row has no digits: a first row of digits is a matrix, whose parser then
    // names a cell other than 0 or 1 (`0 0 2`: the `2`) where it stands.
    match first {
        Some(l)
            if l.contains(['0', '1'])
                && l.chars()
                    .all(|c| c.is_ascii_digit() || matches!(c, ' ' | ',' | '\t')) =>
        {
            MapFormat::Matrix
        }
        _ => MapFormat::Native,
    }
}

/// Checks a map's declared size against the limits before anything is allocated.
pub(crate) fn check_size(
    file: &str,
    line: usize,
    col: usize,
    rows: usize,
    cols: usize,
) -> Result<(), SourceError> {
    if rows == 0 || cols == 0 {
        return Err(SourceError::at(
            file,
            line,
            col,
            format!("map is {rows}×{cols}: expected at least one row and one column"),
        ));
    }
    if rows > MAX_SIDE || cols > MAX_SIDE || rows.saturating_mul(cols) > MAX_CELLS {
        return Err(SourceError::at(
            file,
            line,
            col,
            format!(
                "map is {rows}×{cols}: too large (the limit is {MAX_SIDE} per side and {MAX_CELLS} cells)"
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detects_formats() {
        assert_eq!(detect_format("a.map", "whatever"), MapFormat::MovingAi);
        assert_eq!(
            detect_format("a.txt", "type octile\nheight 1\n"),
            MapFormat::MovingAi
        );
        assert_eq!(detect_format("m.txt", "0 1 0\n1 0 0\n"), MapFormat::Matrix);
        assert_eq!(detect_format("m.csv", "0,1,0\n"), MapFormat::Matrix);
        assert_eq!(detect_format("m.txt", "; c\nS..\n..T\n"), MapFormat::Native);
        assert_eq!(detect_format("m.txt", "0 0 2\n"), MapFormat::Matrix);
    }

    #[test]
    fn size_limits_are_named() {
        let err = check_size("f", 2, 8, 100_000, 100_000).unwrap_err();
        assert!(err.to_string().contains("limit is 8192 per side"), "{err}");
        assert!(check_size("f", 1, 1, 0, 5).is_err());
        assert!(check_size("f", 1, 1, 512, 512).is_ok());
    }
}

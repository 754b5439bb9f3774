//! Map files (SPEC 2): the native text format, MovingAI `.map` and `.scen`, and 0/1
//! matrices. Every parse error is a [`MapError`] naming the file, line and column.

mod matrix;
mod movingai;
mod native;

pub use movingai::{Scenario, parse_scen, write_scen};

use super::{Grid, Pos};
use std::fmt;
use std::path::Path;
use thiserror::Error;

/// The largest side a map may have, checked before anything is allocated.
pub const MAX_SIDE: usize = 8192;
/// The largest number of cells a map may have (4096 × 4096).
pub const MAX_CELLS: usize = 4096 * 4096;
/// The largest map file read, checked before reading.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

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
    pub fn parse(text: &str, file: &str, format: MapFormat) -> Result<Map, MapError> {
        match format {
            MapFormat::Native => native::parse(text, file),
            MapFormat::MovingAi => movingai::parse_map(text, file),
            MapFormat::Matrix => matrix::parse(text, file),
        }
    }

    /// Parses `text`, recognising its format from the file name and the contents.
    pub fn parse_detect(text: &str, file: &str) -> Result<Map, MapError> {
        Map::parse(text, file, detect_format(file, text))
    }

    /// Reads and parses a map file of any supported format.
    pub fn load(path: &Path) -> Result<Map, MapError> {
        Map::load_with_bytes(path).map(|(map, _)| map)
    }

    /// [`Map::load`], also returning the file's bytes (to hash them).
    pub fn load_with_bytes(path: &Path) -> Result<(Map, Vec<u8>), MapError> {
        let file = path.display().to_string();
        let io = |e: std::io::Error| MapError::Io {
            file: file.clone(),
            message: e.to_string(),
        };
        let meta = std::fs::metadata(path).map_err(io)?;
        if meta.is_dir() {
            return Err(MapError::Io {
                file,
                message: "is a directory, not a map file".into(),
            });
        }
        if meta.len() > MAX_FILE_BYTES {
            return Err(MapError::at(
                &file,
                1,
                1,
                format!(
                    "file is {} bytes; the limit for a map file is {MAX_FILE_BYTES} bytes",
                    meta.len()
                ),
            ));
        }
        let bytes = std::fs::read(path).map_err(io)?;
        let text = decode_utf8(&bytes, &file)?;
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

/// Decodes a file's bytes, naming the line and column of the first byte that is not UTF-8.
pub fn decode_utf8(bytes: &[u8], file: &str) -> Result<String, MapError> {
    match std::str::from_utf8(bytes) {
        Ok(s) => Ok(s.strip_prefix('\u{feff}').unwrap_or(s).to_string()),
        Err(e) => {
            let good = &bytes[..e.valid_up_to()];
            let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
            let line_start = good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            let col = String::from_utf8_lossy(&good[line_start..]).chars().count() + 1;
            Err(MapError::at(
                file,
                line,
                col,
                "invalid UTF-8: expected a text map file".into(),
            ))
        }
    }
}

/// Guesses the format: `.map` or a `type` header is MovingAI, rows of only `0`/`1` and
/// separators are a matrix, anything else is the native format.
pub fn detect_format(file: &str, text: &str) -> MapFormat {
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with(';') && !l.starts_with('%'));
    if file.ends_with(".map") || first.is_some_and(|l| l.starts_with("type ")) {
        return MapFormat::MovingAi;
    }
    match first {
        Some(l) if l.chars().all(|c| matches!(c, '0' | '1' | ' ' | ',' | '\t')) => {
            MapFormat::Matrix
        }
        _ => MapFormat::Native,
    }
}

/// What went wrong reading a map or scenario file.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
pub enum MapError {
    /// A syntax or content error at a place in the file (1-based line and column).
    #[error("{file}:{line}:{col}: {message}")]
    Parse {
        file: String,
        line: usize,
        col: usize,
        message: String,
    },
    /// The file could not be read at all.
    #[error("{file}: {message}")]
    Io { file: String, message: String },
}

impl MapError {
    pub fn at(file: &str, line: usize, col: usize, message: String) -> MapError {
        MapError::Parse {
            file: file.to_string(),
            line,
            col,
            message,
        }
    }
}

/// Checks a map's declared size against the limits before anything is allocated.
pub(crate) fn check_size(
    file: &str,
    line: usize,
    col: usize,
    rows: usize,
    cols: usize,
) -> Result<(), MapError> {
    if rows == 0 || cols == 0 {
        return Err(MapError::at(
            file,
            line,
            col,
            format!("map is {rows}×{cols}: expected at least one row and one column"),
        ));
    }
    if rows > MAX_SIDE || cols > MAX_SIDE || rows.saturating_mul(cols) > MAX_CELLS {
        return Err(MapError::at(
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
    }

    #[test]
    fn invalid_utf8_names_line_and_column() {
        let err = decode_utf8(b"S..\n.\xff.\n", "bad.txt").unwrap_err();
        assert_eq!(
            err.to_string(),
            "bad.txt:2:2: invalid UTF-8: expected a text map file"
        );
    }

    #[test]
    fn size_limits_are_named() {
        let err = check_size("f", 2, 8, 100_000, 100_000).unwrap_err();
        assert!(err.to_string().contains("limit is 8192 per side"), "{err}");
        assert!(check_size("f", 1, 1, 0, 5).is_err());
        assert!(check_size("f", 1, 1, 512, 512).is_ok());
    }
}

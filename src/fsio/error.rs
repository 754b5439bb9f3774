//! The one error type of every file antlab reads: a map, a scenario, a preset, a tuning
//! log, a keys file, a snapshot suite. It names the file, and the line and column (1-based)
//! when the problem sits at a place in it.

use thiserror::Error;

/// Why an input file could not be used.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
pub enum SourceError {
    /// A syntax or content error at a place in the file.
    #[error("{file}:{line}:{col}: {message}")]
    At {
        file: String,
        line: usize,
        col: usize,
        message: String,
    },
    /// The file as a whole: it could not be read, is too large, is not a regular file.
    #[error("{file}: {message}")]
    File { file: String, message: String },
}

impl SourceError {
    /// An error at 1-based `line` and `col` of `file`.
    pub fn at(file: &str, line: usize, col: usize, message: impl Into<String>) -> SourceError {
        SourceError::At {
            file: file.to_string(),
            line,
            col,
            message: message.into(),
        }
    }

    /// An error about `file` as a whole.
    pub fn file(file: &str, message: impl Into<String>) -> SourceError {
        SourceError::File {
            file: file.to_string(),
            message: message.into(),
        }
    }

    /// The file it names.
    pub fn file_name(&self) -> &str {
        match self {
            SourceError::At { file, .. } | SourceError::File { file, .. } => file,
        }
    }

    /// What is wrong, without the file and place.
    pub fn message(&self) -> &str {
        match self {
            SourceError::At { message, .. } | SourceError::File { message, .. } => message,
        }
    }

    /// The line and column, when the error has a place.
    pub fn position(&self) -> Option<(usize, usize)> {
        match self {
            SourceError::At { line, col, .. } => Some((*line, *col)),
            SourceError::File { .. } => None,
        }
    }

    /// The same error with `prefix: ` before its message (`case "x": …`).
    pub fn prefixed(self, prefix: &str) -> SourceError {
        match self {
            SourceError::At {
                file,
                line,
                col,
                message,
            } => SourceError::At {
                file,
                line,
                col,
                message: format!("{prefix}: {message}"),
            },
            SourceError::File { file, message } => SourceError::File {
                file,
                message: format!("{prefix}: {message}"),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_error_reads_file_line_column_then_the_message() {
        let e = SourceError::at("m.txt", 3, 7, "expected '.'");
        assert_eq!(e.to_string(), "m.txt:3:7: expected '.'");
        assert_eq!(e.position(), Some((3, 7)));
        assert_eq!(e.file_name(), "m.txt");
        let f = SourceError::file("p.ron", "no such file").prefixed("--preset");
        assert_eq!(f.to_string(), "p.ron: --preset: no such file");
        assert_eq!(f.position(), None);
    }
}

//! The native text format: one row per line, `.` free, `#` obstacle, `S` start, `T` target;
//! lines starting with `;` are comments and are kept in place when the map is written back.

use super::{Comment, Map, MapFormat, check_size};
use crate::fsio::SourceError;
use crate::grid::{Grid, Pos};

pub(super) fn parse(text: &str, file: &str) -> Result<Map, SourceError> {
    let mut comments = Vec::new();
    let mut blocked = Vec::new();
    let mut rows = 0usize;
    let mut cols = 0usize;
    let mut first_row_line = 0usize;
    let mut start: Option<(Pos, usize, usize)> = None;
    let mut target: Option<(Pos, usize, usize)> = None;
    // A blank line is only allowed after the last row (trailing blank lines).
    let mut blank_after_rows: Option<usize> = None;

    for (i, raw) in text.split('\n').enumerate() {
        let line_no = i + 1;
        let line = raw.trim_end_matches('\r');
        if let Some(c) = line.strip_prefix(';') {
            comments.push(Comment {
                before_row: rows,
                text: c.to_string(),
            });
            continue;
        }
        if line.trim().is_empty() {
            if rows > 0 && blank_after_rows.is_none() {
                blank_after_rows = Some(line_no);
            }
            continue;
        }
        if let Some(blank) = blank_after_rows {
            return Err(SourceError::at(
                file,
                blank,
                1,
                "blank line inside the map: expected a row of '.', '#', 'S', 'T' or a ';' comment",
            ));
        }
        let width = line.chars().count();
        if rows == 0 {
            cols = width;
            first_row_line = line_no;
            check_size(file, line_no, 1, 1, cols)?;
        } else if width != cols {
            let col = width.min(cols) + 1;
            return Err(SourceError::at(
                file,
                line_no,
                col,
                format!(
                    "row has {width} cells but the first row (line {first_row_line}) has {cols}: all rows must have the same length"
                ),
            ));
        }
        if rows + 1 > super::MAX_SIDE || (rows + 1).saturating_mul(cols) > super::MAX_CELLS {
            check_size(file, line_no, 1, rows + 1, cols)?;
        }
        for (c, ch) in line.chars().enumerate() {
            let col_no = c + 1;
            let here = Pos::new(rows, c);
            match ch {
                '.' => blocked.push(false),
                '#' => blocked.push(true),
                'S' | 'T' => {
                    let (slot, name) = if ch == 'S' {
                        (&mut start, "start S")
                    } else {
                        (&mut target, "target T")
                    };
                    if let Some((_, l, cc)) = *slot {
                        return Err(SourceError::at(
                            file,
                            line_no,
                            col_no,
                            format!(
                                "a second {name}: the map already has one at line {l}, column {cc}"
                            ),
                        ));
                    }
                    *slot = Some((here, line_no, col_no));
                    blocked.push(false);
                }
                other => {
                    return Err(SourceError::at(
                        file,
                        line_no,
                        col_no,
                        format!(
                            "unexpected character {other:?}: expected '.' (free), '#' (obstacle), 'S' (start) or 'T' (target)"
                        ),
                    ));
                }
            }
        }
        rows += 1;
    }
    if rows == 0 {
        let line = text.split('\n').count().max(1);
        return Err(SourceError::at(
            file,
            line,
            1,
            "empty map: expected at least one row of '.', '#', 'S' or 'T'",
        ));
    }
    Ok(Map {
        grid: Grid::from_blocked(rows, cols, blocked),
        start: start.map(|s| s.0),
        target: target.map(|t| t.0),
        comments,
        format: MapFormat::Native,
    })
}

pub(super) fn write(map: &Map) -> String {
    let g = &map.grid;
    let mut out = String::with_capacity(g.len() + g.rows() * 2);
    let mut comments = map.comments.iter().peekable();
    for r in 0..g.rows() {
        while let Some(c) = comments.next_if(|c| c.before_row <= r) {
            out.push(';');
            out.push_str(&c.text);
            out.push('\n');
        }
        for c in 0..g.cols() {
            let p = Pos::new(r, c);
            out.push(if map.start == Some(p) {
                'S'
            } else if map.target == Some(p) {
                'T'
            } else if g.is_free(p) {
                '.'
            } else {
                '#'
            });
        }
        out.push('\n');
    }
    for c in comments {
        out.push(';');
        out.push_str(&c.text);
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse(text, "m.txt").unwrap_err().to_string()
    }

    #[test]
    fn reads_rows_start_target_and_comments() {
        let text = "; source: hand drawn\nS.#\n.#.\n; between rows\n..T\n";
        let m = parse(text, "m.txt").unwrap();
        assert_eq!((m.grid.rows(), m.grid.cols()), (3, 3));
        assert_eq!(m.start, Some(Pos::new(0, 0)));
        assert_eq!(m.target, Some(Pos::new(2, 2)));
        assert!(!m.grid.is_free(Pos::new(0, 2)));
        assert_eq!(m.title(), Some("source: hand drawn"));
        assert_eq!(m.comments[1].before_row, 2);
        assert_eq!(write(&m), text);
    }

    #[test]
    fn crlf_and_trailing_blank_lines() {
        let m = parse("S.\r\n.T\r\n\r\n\n", "m.txt").unwrap();
        assert_eq!((m.grid.rows(), m.grid.cols()), (2, 2));
        assert_eq!(m.target, Some(Pos::new(1, 1)));
    }

    #[test]
    fn errors_name_line_and_column() {
        assert_eq!(
            err("S..\n..\n..T\n"),
            "m.txt:2:3: row has 2 cells but the first row (line 1) has 3: all rows must have the same length"
        );
        assert_eq!(
            err("S..\n.x.\n..T\n"),
            "m.txt:2:2: unexpected character 'x': expected '.' (free), '#' (obstacle), 'S' (start) or 'T' (target)"
        );
        assert_eq!(
            err("S..\n..S\n..T\n"),
            "m.txt:2:3: a second start S: the map already has one at line 1, column 1"
        );
        assert_eq!(
            err(""),
            "m.txt:1:1: empty map: expected at least one row of '.', '#', 'S' or 'T'"
        );
        assert!(err("; only a comment\n").starts_with("m.txt:2:1: empty map"));
        assert!(err("S.\n\n.T\n").starts_with("m.txt:2:1: blank line inside the map"));
    }

    #[test]
    fn start_and_target_are_optional() {
        let m = parse("...\n.#.\n", "m.txt").unwrap();
        assert_eq!((m.start, m.target), (None, None));
    }
}

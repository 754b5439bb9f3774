//! 0/1 matrices as MATLAB planners write them: `0` free, `1` obstacle, cells separated by
//! spaces, tabs or commas (or not at all). Lines starting with `%` or `;` are comments.
//! A matrix marks no start or target: they come from the command line.

use super::{Map, MapFormat, check_size};
use crate::fsio::SourceError;
use crate::grid::{Grid, Pos};

pub(super) fn parse(text: &str, file: &str) -> Result<Map, SourceError> {
    let mut blocked = Vec::new();
    let mut rows = 0usize;
    let mut cols = 0usize;
    let mut first_row_line = 0;
    for (i, raw) in text.split('\n').enumerate() {
        let line_no = i + 1;
        let line = raw.trim_end_matches('\r');
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with('%') || trimmed.starts_with(';') {
            continue;
        }
        let mut width = 0usize;
        for (c, ch) in line.chars().enumerate() {
            match ch {
                '0' | '1' => {
                    width += 1;
                    if rows > 0 && width > cols {
                        return Err(ragged(file, line_no, c + 1, cols, first_row_line, "more"));
                    }
                    blocked.push(ch == '1');
                }
                ' ' | '\t' | ',' => {}
                other => {
                    return Err(SourceError::at(
                        file,
                        line_no,
                        c + 1,
                        format!(
                            "unexpected character {other:?} in a 0/1 matrix: expected 0 (free), 1 (obstacle), a space or a comma"
                        ),
                    ));
                }
            }
        }
        if rows == 0 {
            cols = width;
            first_row_line = line_no;
        } else if width < cols {
            return Err(ragged(
                file,
                line_no,
                line.chars().count() + 1,
                cols,
                first_row_line,
                "fewer",
            ));
        }
        rows += 1;
        check_size(file, line_no, 1, rows, cols)?;
    }
    if rows == 0 {
        return Err(SourceError::at(
            file,
            1,
            1,
            "empty matrix: expected rows of 0 (free) and 1 (obstacle)",
        ));
    }
    Ok(Map {
        grid: Grid::from_blocked(rows, cols, blocked),
        start: None,
        target: None,
        comments: Vec::new(),
        format: MapFormat::Matrix,
    })
}

fn ragged(
    file: &str,
    line: usize,
    col: usize,
    cols: usize,
    first: usize,
    what: &str,
) -> SourceError {
    SourceError::at(
        file,
        line,
        col,
        format!(
            "row has {what} cells than the first row (line {first}, {cols} cells): all rows must have the same length"
        ),
    )
}

pub(super) fn write(map: &Map) -> String {
    let g = &map.grid;
    let mut out = String::with_capacity(g.len() * 2);
    for r in 0..g.rows() {
        let row: Vec<&str> = (0..g.cols())
            .map(|c| if g.is_free(Pos::new(r, c)) { "0" } else { "1" })
            .collect();
        out.push_str(&row.join(" "));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_spaces_commas_and_comments() {
        let m = parse("% from a .m file\n0 1 0\n0,0,1\r\n\n", "g.txt").unwrap();
        assert_eq!((m.grid.rows(), m.grid.cols()), (2, 3));
        assert!(!m.grid.is_free(Pos::new(0, 1)));
        assert!(!m.grid.is_free(Pos::new(1, 2)));
        assert_eq!(write(&m), "0 1 0\n0 0 1\n");
    }

    #[test]
    fn errors() {
        let e = parse("0 1 0\n0 1\n", "g.txt").unwrap_err();
        assert_eq!(
            e.to_string(),
            "g.txt:2:4: row has fewer cells than the first row (line 1, 3 cells): all rows must have the same length"
        );
        let e = parse("0 1\n0 2\n", "g.txt").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("g.txt:2:3: unexpected character '2'"),
            "{e}"
        );
        let e = parse("0 1\n0 1 1\n", "g.txt").unwrap_err();
        assert!(
            e.to_string().starts_with("g.txt:2:5: row has more cells"),
            "{e}"
        );
    }
}

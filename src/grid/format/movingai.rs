//! MovingAI benchmark files (Sturtevant 2012): `.map` grids with a `type octile` header
//! (height before width; `.`, `G`, `S` passable, everything else blocked) and version-1
//! `.scen` problem lists (width before height; start and goal as x = column, y = row).

use super::{Map, MapFormat, check_size};
use crate::fsio::SourceError;
use crate::grid::{Grid, Pos};

/// Splits text into (1-based line number, line without `\r`).
fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.split('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
}

pub(super) fn parse_map(text: &str, file: &str) -> Result<Map, SourceError> {
    let mut lines = numbered_lines(text).filter(|(_, l)| !l.trim().is_empty());
    let mut header = |key: &str| -> Result<(usize, String), SourceError> {
        let (n, line) = lines.next().ok_or_else(|| {
            SourceError::at(
                file,
                text.split('\n').count().max(1),
                1,
                format!("file ends early: expected the header line '{key}'"),
            )
        })?;
        let mut words = line.split_whitespace();
        if words.next() != Some(key) {
            return Err(SourceError::at(
                file,
                n,
                1,
                format!("expected the header line '{key} ...', found {line:?}"),
            ));
        }
        Ok((n, words.collect::<Vec<_>>().join(" ")))
    };
    let (n, kind) = header("type")?;
    if kind != "octile" {
        return Err(SourceError::at(
            file,
            n,
            6,
            format!("map type {kind:?}: expected 'octile'"),
        ));
    }
    let number = |n: usize, key: &str, v: &str| -> Result<usize, SourceError> {
        v.parse::<usize>().map_err(|_| {
            SourceError::at(
                file,
                n,
                key.len() + 2,
                format!("expected a whole number after '{key}', found {v:?}"),
            )
        })
    };
    let (hn, h) = header("height")?;
    let rows = number(hn, "height", &h)?;
    let (wn, w) = header("width")?;
    let cols = number(wn, "width", &w)?;
    check_size(file, hn, 1, rows, cols)?;
    let (mn, m) = header("map")?;
    if !m.is_empty() {
        return Err(SourceError::at(
            file,
            mn,
            5,
            "expected the line 'map' alone",
        ));
    }
    let mut blocked = Vec::with_capacity(rows * cols);
    let mut last = mn;
    for r in 0..rows {
        let (n, line) = lines.next().ok_or_else(|| {
            SourceError::at(
                file,
                last + 1,
                1,
                format!("file ends after {r} rows: the header says height {rows}"),
            )
        })?;
        last = n;
        let width = line.chars().count();
        if width != cols {
            return Err(SourceError::at(
                file,
                n,
                width.min(cols) + 1,
                format!("row has {width} cells: the header says width {cols}"),
            ));
        }
        blocked.extend(line.chars().map(|c| !matches!(c, '.' | 'G' | 'S')));
    }
    if let Some((n, _)) = lines.next() {
        return Err(SourceError::at(
            file,
            n,
            1,
            format!("more rows than the header's height {rows}"),
        ));
    }
    Ok(Map {
        grid: Grid::from_blocked(rows, cols, blocked),
        start: None,
        target: None,
        comments: Vec::new(),
        format: MapFormat::MovingAi,
    })
}

pub(super) fn write_map(map: &Map) -> String {
    let g = &map.grid;
    let mut out = format!(
        "type octile\nheight {}\nwidth {}\nmap\n",
        g.rows(),
        g.cols()
    );
    for r in 0..g.rows() {
        out.extend((0..g.cols()).map(|c| if g.is_free(Pos::new(r, c)) { '.' } else { '@' }));
        out.push('\n');
    }
    out
}

/// One problem line of a `.scen` file.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub bucket: u32,
    /// The map field as written: a relative path or a bare name.
    pub map: String,
    pub width: usize,
    pub height: usize,
    pub start: Pos,
    pub goal: Pos,
    /// The optimal octile length as printed (6 significant digits or 8 decimals).
    pub optimal: f64,
    /// The printed text of `optimal`, to know its precision.
    pub optimal_text: String,
    /// 1-based line number in the file.
    pub line: usize,
}

impl Scenario {
    /// The map's file name (the map field may be a path such as `maps/dao/arena.map`).
    pub fn map_name(&self) -> &str {
        self.map.rsplit(['/', '\\']).next().unwrap_or(&self.map)
    }

    /// One unit in the last printed digit of `optimal` (how precisely it was printed).
    pub fn printed_tolerance(&self) -> f64 {
        let t = &self.optimal_text;
        let digits_after = t.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
        10f64.powi(-digits_after)
    }

    /// Checks that the problem fits `grid`: the sizes agree and start and goal are free.
    pub fn check_against(&self, grid: &Grid, file: &str) -> Result<(), SourceError> {
        if (grid.cols(), grid.rows()) != (self.width, self.height) {
            return Err(SourceError::at(
                file,
                self.line,
                1,
                format!(
                    "scenario is for a {}×{} (width×height) map, but the map is {}×{}",
                    self.width,
                    self.height,
                    grid.cols(),
                    grid.rows()
                ),
            ));
        }
        for (what, p) in [("start", self.start), ("goal", self.goal)] {
            if !grid.is_free(p) {
                return Err(SourceError::at(
                    file,
                    self.line,
                    1,
                    format!(
                        "scenario {what} x={} y={} is on an obstacle or outside the map",
                        p.col, p.row
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Parses a version-1 `.scen` file (blank lines skipped, CRLF accepted).
pub fn parse_scen(text: &str, file: &str) -> Result<Vec<Scenario>, SourceError> {
    let mut lines = numbered_lines(text).filter(|(_, l)| !l.trim().is_empty());
    match lines.next() {
        Some((_, l)) if l.split_whitespace().collect::<Vec<_>>() == ["version", "1"] => {}
        Some((n, l)) if l.trim_start().starts_with("version") => {
            return Err(SourceError::at(
                file,
                n,
                1,
                format!("unsupported scenario {:?}: expected 'version 1'", l.trim()),
            ));
        }
        Some((n, _)) => {
            return Err(SourceError::at(
                file,
                n,
                1,
                "expected the header line 'version 1'",
            ));
        }
        None => {
            return Err(SourceError::at(
                file,
                1,
                1,
                "empty scenario file: expected the header line 'version 1'",
            ));
        }
    }
    const FIELDS: [&str; 9] = [
        "bucket",
        "map",
        "map_width",
        "map_height",
        "start_x",
        "start_y",
        "goal_x",
        "goal_y",
        "optimal_length",
    ];
    let mut out = Vec::new();
    for (n, line) in lines {
        let fields: Vec<(usize, &str)> = field_columns(line);
        if fields.len() != FIELDS.len() {
            let col = fields
                .get(FIELDS.len())
                .map_or(line.chars().count() + 1, |f| f.0);
            return Err(SourceError::at(
                file,
                n,
                col,
                format!(
                    "expected 9 tab-separated fields ({}), found {}",
                    FIELDS.join(" "),
                    fields.len()
                ),
            ));
        }
        let int = |i: usize| -> Result<usize, SourceError> {
            let (col, v) = fields[i];
            v.parse::<usize>().map_err(|_| {
                SourceError::at(
                    file,
                    n,
                    col,
                    format!("{}: expected a whole number, found {v:?}", FIELDS[i]),
                )
            })
        };
        let (ocol, otext) = fields[8];
        let optimal = otext
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| {
                SourceError::at(
                    file,
                    n,
                    ocol,
                    format!("optimal_length: expected a non-negative number, found {otext:?}"),
                )
            })?;
        let (width, height) = (int(2)?, int(3)?);
        let (sx, sy, gx, gy) = (int(4)?, int(5)?, int(6)?, int(7)?);
        for (i, v, limit) in [
            (4, sx, width),
            (5, sy, height),
            (6, gx, width),
            (7, gy, height),
        ] {
            if v >= limit {
                return Err(SourceError::at(
                    file,
                    n,
                    fields[i].0,
                    format!("{} = {v} is outside the {width}×{height} map", FIELDS[i]),
                ));
            }
        }
        out.push(Scenario {
            bucket: int(0)? as u32,
            map: fields[1].1.to_string(),
            width,
            height,
            start: Pos::new(sy, sx),
            goal: Pos::new(gy, gx),
            optimal,
            optimal_text: otext.to_string(),
            line: n,
        });
    }
    Ok(out)
}

/// Fields split on tabs (or runs of spaces), each with its 1-based starting column.
fn field_columns(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    let chars: Vec<(usize, char)> = line.char_indices().collect();
    for (ci, &(bi, ch)) in chars.iter().enumerate() {
        let sep = ch == '\t' || ch == ' ';
        match (sep, start) {
            (false, None) => start = Some(ci),
            (true, Some(s)) => {
                out.push((s + 1, &line[chars[s].0..bi]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s + 1, &line[chars[s].0..]));
    }
    out
}

/// Writes scenarios back as a version-1 file.
pub fn write_scen(scenarios: &[Scenario]) -> String {
    let mut out = String::from("version 1\n");
    for s in scenarios {
        out.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n",
            s.bucket,
            s.map,
            s.width,
            s.height,
            s.start.col,
            s.start.row,
            s.goal.col,
            s.goal.row,
            s.optimal_text
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn map_header_height_before_width_and_crlf() {
        let text = "type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.G@\r\nST.\r\n";
        let m = parse_map(text, "x.map").unwrap();
        assert_eq!((m.grid.rows(), m.grid.cols()), (2, 3));
        assert!(m.grid.is_free(Pos::new(0, 1)));
        assert!(!m.grid.is_free(Pos::new(0, 2)));
        assert!(m.grid.is_free(Pos::new(1, 0)), "S (swamp) is passable");
        assert!(!m.grid.is_free(Pos::new(1, 1)), "T (trees) is blocked");
    }

    #[test]
    fn map_errors() {
        let e = parse_map("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "x.map").unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.map:6:3: row has 2 cells: the header says width 3"
        );
        let e = parse_map("type octile\nheight 100000\nwidth 100000\nmap\n", "x.map").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("x.map:2:1: map is 100000×100000: too large"),
            "{e}"
        );
        let e = parse_map("type octile\nheight 3\nwidth 1\nmap\n.\n", "x.map").unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.map:6:1: file ends after 1 rows: the header says height 3"
        );
        let e = parse_map("type hex\n", "x.map").unwrap_err();
        assert!(
            e.to_string().starts_with("x.map:1:6: map type \"hex\""),
            "{e}"
        );
    }

    #[test]
    fn scen_width_before_height_and_blank_lines() {
        let text = "version 1\n0\tmaps/dao/arena.map\t49\t40\t1\t11\t3\t12\t3.41421\n\n";
        let s = parse_scen(text, "a.scen").unwrap();
        assert_eq!(s.len(), 1);
        assert_eq!((s[0].width, s[0].height), (49, 40));
        assert_eq!(s[0].start, Pos::new(11, 1));
        assert_eq!(s[0].goal, Pos::new(12, 3));
        assert_eq!(s[0].map_name(), "arena.map");
        assert!((s[0].printed_tolerance() - 1e-5).abs() < 1e-12);
        assert_eq!(s[0].line, 2);
        let again = parse_scen(&write_scen(&s), "a.scen").unwrap();
        assert_eq!(again[0].start, s[0].start);
        assert_eq!(again[0].optimal_text, "3.41421");
    }

    #[test]
    fn scen_errors_name_the_field() {
        let e = parse_scen("version 1\n0\tm.map\t4\t4\t9\t1\t2\t2\t3\n", "a.scen").unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.scen:2:13: start_x = 9 is outside the 4×4 map"
        );
        let e = parse_scen("version 1\n0\tm.map\t4\t4\t1\n", "a.scen").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("a.scen:2:14: expected 9 tab-separated fields"),
            "{e}"
        );
        let e = parse_scen("hello\n", "a.scen").unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.scen:1:1: expected the header line 'version 1'"
        );
        let e = parse_scen("version 1\n0\tm\t4\t4\t1\t1\t2\t2\tNaN\n", "a.scen").unwrap_err();
        assert!(e.to_string().contains("optimal_length"), "{e}");
    }
}

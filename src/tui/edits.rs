//! Map editing in edit mode: the cursor, obstacles, S and T, undo, new and random maps.
//! Each edit marks the colony stale; it restarts with the same seed on the edited map
//! once per frame (see [`App::sync`]), so the run always shows the map as drawn and a
//! mouse stroke over many cells restarts it once. Whether the map is modified is kept
//! against what its file holds, cell by cell, so undoing every edit (or toggling a cell
//! twice) leaves it unmodified.

use super::action::Command;
use super::app::{App, Snapshot, UNDO_DEPTH};
use super::mode::{Base, Mode, PromptKind};
use crate::grid::{Grid, Map, Pos};
use crate::search::{self, Algo};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Largest map `new` and `random` make (rows or columns).
pub const MAX_SIDE: usize = 1000;
/// Undo keeps at most this many cells in all (so huge maps keep fewer states).
const UNDO_CELLS: usize = 20_000_000;

impl App {
    pub(crate) fn toggle_edit(&mut self) {
        self.ui.editor.drag = None;
        if self.ui.mode.base() == Base::Normal {
            self.ui.mode = Mode::Edit;
            self.ui.run = super::ui::Run::Paused;
            let c = self.ui.editor.cursor;
            self.ensure_visible(c);
            self.ui.say(format!(
                "edit mode: {} — each edit restarts the run on the new map (same seed)",
                self.cursor_info()
            ));
        } else {
            self.ui.mode = Mode::Normal;
            self.sync();
            self.ui.say(if self.is_dirty() {
                format!(
                    "left edit mode: unsaved edits ({} saves)",
                    self.key(Command::SaveMap)
                )
            } else {
                "left edit mode".to_string()
            });
        }
    }

    /// The cursor cell as the paper numbers it: `n=25 (4.5, 7.5)` (SPEC 1).
    pub fn cursor_info(&self) -> String {
        let g = &self.map.grid;
        let p = self.ui.editor.cursor;
        if !g.contains(p) {
            return String::new();
        }
        let (x, y) = g.paper_xy(p);
        let what = if p == self.start {
            "S"
        } else if p == self.target {
            "T"
        } else if g.is_free(p) {
            "free"
        } else {
            "obstacle"
        };
        format!("cursor {p}  n={} ({x}, {y})  {what}", g.serial(p))
    }

    pub(crate) fn move_cursor(&mut self, dr: i32, dc: i32) {
        let g = &self.map.grid;
        let c = self.ui.editor.cursor;
        let r = (c.row as i64 + dr as i64).clamp(0, g.rows() as i64 - 1) as usize;
        let col = (c.col as i64 + dc as i64).clamp(0, g.cols() as i64 - 1) as usize;
        self.ui.editor.cursor = Pos::new(r, col);
        self.ensure_visible(self.ui.editor.cursor);
        self.ui.say(self.cursor_info());
    }

    pub(crate) fn toggle_obstacle(&mut self) {
        let p = self.ui.editor.cursor;
        if p == self.start || p == self.target {
            self.ui.warn(format!(
                "S and T stay free: move them first ({}/{})",
                self.key(Command::PutStart),
                self.key(Command::PutTarget)
            ));
            return;
        }
        self.remember();
        let blocked = self.map.grid.is_free(p);
        self.set_cell(p, blocked);
        self.ui.say(self.cursor_info());
    }

    /// Puts S or T on the cursor (clearing an obstacle there).
    pub(crate) fn put_endpoint(&mut self, start: bool) {
        let p = self.ui.editor.cursor;
        let other = if start { self.target } else { self.start };
        if p == other {
            self.ui.warn("S and T must be different cells");
            return;
        }
        self.remember();
        self.set_cell(p, false);
        if start {
            self.start = p;
        } else {
            self.target = p;
        }
        self.stale = true;
        self.ui.say(format!(
            "{} at {p}; {}",
            if start { "S" } else { "T" },
            self.cursor_info()
        ));
    }

    /// Sets one cell (never S or T), keeping count of the cells that differ from the file.
    pub(crate) fn set_cell(&mut self, p: Pos, blocked: bool) {
        let g = &mut self.map.grid;
        if !g.contains(p)
            || (blocked && (p == self.start || p == self.target))
            || g.is_free(p) != blocked
        {
            return;
        }
        g.set_blocked(p, blocked);
        self.stale = true;
        if let Some(s) = &mut self.saved
            && let Some(d) = &mut s.differing
        {
            if s.grid.is_free(p) == blocked {
                *d += 1;
            } else {
                *d -= 1;
            }
        }
    }

    /// The whole grid changed (undo, clear, random, new map): count again.
    pub(crate) fn recount(&mut self) {
        self.stale = true;
        let g = &self.map.grid;
        if let Some(s) = &mut self.saved {
            s.differing = (s.grid.rows() == g.rows() && s.grid.cols() == g.cols()).then(|| {
                s.grid
                    .blocked()
                    .iter()
                    .zip(g.blocked())
                    .filter(|(a, b)| a != b)
                    .count()
            });
        }
    }

    /// Keeps the current map for undo.
    pub(crate) fn remember(&mut self) {
        let depth = (UNDO_CELLS / self.map.grid.len().max(1)).clamp(1, UNDO_DEPTH);
        if self.undo.len() >= depth {
            let extra = self.undo.len() + 1 - depth;
            self.undo.drain(..extra);
        }
        self.undo.push(Snapshot {
            map: self.map.clone(),
            start: self.start,
            target: self.target,
        });
    }

    pub(crate) fn undo_edit(&mut self) {
        let Some(s) = self.undo.pop() else {
            self.ui.warn("nothing to undo");
            return;
        };
        let resized =
            s.map.grid.rows() != self.map.grid.rows() || s.map.grid.cols() != self.map.grid.cols();
        self.map = s.map;
        self.start = s.start;
        self.target = s.target;
        self.recount();
        if resized {
            self.ui.editor.cursor = self.start;
            self.clamp_view();
        }
        self.ui.say(format!(
            "undone ({} more){}",
            self.undo.len(),
            if self.is_dirty() {
                ""
            } else {
                "; the map is as in its file"
            }
        ));
    }

    pub(crate) fn clear_map(&mut self) {
        self.remember();
        let g = &self.map.grid;
        self.map.grid = Grid::new(g.rows(), g.cols());
        self.recount();
        self.ui.say(format!(
            "cleared every obstacle ({} undoes)",
            self.key(Command::Undo)
        ));
    }

    pub(crate) fn toggle_eraser(&mut self) {
        let e = &mut self.ui.editor;
        e.eraser = !e.eraser;
        let tool = if e.eraser { "erase" } else { "paint" };
        self.ui.say(format!(
            "mouse tool: {tool} (the right button or shift always erases)"
        ));
    }

    /// A new empty map from `ROWSxCOLS`, S top-left and T bottom-right; it has no file
    /// until saved.
    pub(crate) fn new_map_from(&mut self, text: &str) {
        let Some((rows, cols)) = parse_size(text) else {
            self.ui.warn(format!(
                "refused: {text:?} is not a size like 40x40 (2 to {MAX_SIDE} rows and columns)"
            ));
            return;
        };
        self.remember();
        self.map = Map::new(Grid::new(rows, cols), None, None);
        self.start = Pos::new(0, 0);
        self.target = Pos::new(rows - 1, cols - 1);
        self.set_map_file(None, format!("new {rows}×{cols} map"));
        self.saved = None;
        self.stale = true;
        self.ui.editor.cursor = self.start;
        self.ui.view = Default::default();
        self.ui.say(format!(
            "new {rows}×{cols} map with S at 0,0 and T at {}: {} saves it (asks for a file)",
            self.target,
            self.key(Command::SaveMap)
        ));
    }

    /// Asks for the density of a random map, offering the last one again.
    pub(crate) fn ask_random_map(&mut self) {
        let last = self.last_density.clone().unwrap_or_else(|| "0.3".into());
        self.open_prompt(PromptKind::RandomMap, &last);
    }

    /// Obstacles at random with the typed density, from the run's seed and the number of
    /// maps drawn so far (so each draw differs, and a session replays the same draws); S
    /// and T stay free. A draw that walls T off from S says so at once.
    pub(crate) fn random_map_from(&mut self, text: &str) {
        let density = match text.trim().parse::<f64>() {
            Ok(d) if (0.0..=0.9).contains(&d) => d,
            _ => {
                self.ui.warn(format!(
                    "refused: density {text:?} must be a number from 0 to 0.9"
                ));
                return;
            }
        };
        self.last_density = Some(text.trim().to_string());
        self.remember();
        let g = &self.map.grid;
        let seed = self.colony.seed();
        self.random_draws += 1;
        let draw = self.random_draws;
        let mut rng = ChaCha8Rng::seed_from_u64(
            seed ^ 0x6d61_7073 ^ draw.wrapping_mul(0x9e37_79b9_7f4a_7c15),
        );
        let blocked: Vec<bool> = (0..g.len())
            .map(|_| ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64) < density)
            .collect();
        let mut grid = Grid::from_blocked(g.rows(), g.cols(), blocked);
        grid.set_blocked(self.start, false);
        grid.set_blocked(self.target, false);
        self.map.grid = grid;
        self.recount();
        let rule = self.colony.config().params.diagonal;
        let reachable =
            search::plan(Algo::AStar, &self.map.grid, self.start, self.target, rule).found;
        let (again, undo) = (self.key(Command::RandomMap), self.key(Command::Undo));
        if reachable {
            self.ui.say(format!(
                "random obstacles, density {density}, draw {draw} ({again} draws another, {undo} undoes)"
            ));
        } else {
            self.ui.warn(format!(
                "random obstacles, density {density}, draw {draw}: T is unreachable from S — {again} draws another, {undo} undoes"
            ));
        }
    }
}

/// `40x40`, `40×40` or `40 40` → (rows, cols), each 1..=MAX_SIDE, at least 2 cells in all.
pub fn parse_size(text: &str) -> Option<(usize, usize)> {
    let t = text.trim().replace(['×', 'X', ',', ' '], "x");
    let (r, c) = t.split_once('x')?;
    let (r, c): (usize, usize) = (
        r.trim().parse().ok()?,
        c.trim_matches('x').trim().parse().ok()?,
    );
    ((1..=MAX_SIDE).contains(&r) && (1..=MAX_SIDE).contains(&c) && r * c >= 2).then_some((r, c))
}

/// The cells of the straight line from `a` to `b`, both included (Bresenham).
pub fn bresenham(a: Pos, b: Pos) -> Vec<Pos> {
    let (mut x, mut y) = (a.col as i64, a.row as i64);
    let (x1, y1) = (b.col as i64, b.row as i64);
    let dx = (x1 - x).abs();
    let dy = -(y1 - y).abs();
    let sx = if x < x1 { 1 } else { -1 };
    let sy = if y < y1 { 1 } else { -1 };
    let mut err = dx + dy;
    let mut out = Vec::with_capacity((dx.max(-dy) + 1) as usize);
    loop {
        out.push(Pos::new(y as usize, x as usize));
        if x == x1 && y == y1 {
            break;
        }
        let e2 = 2 * err;
        if e2 >= dy {
            err += dy;
            x += sx;
        }
        if e2 <= dx {
            err += dx;
            y += sy;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bresenham_fills_gaps_both_ends_included() {
        let l = bresenham(Pos::new(0, 0), Pos::new(2, 5));
        assert_eq!(l.first(), Some(&Pos::new(0, 0)));
        assert_eq!(l.last(), Some(&Pos::new(2, 5)));
        assert_eq!(l.len(), 6);
        for w in l.windows(2) {
            assert!(w[0].row.abs_diff(w[1].row) <= 1 && w[0].col.abs_diff(w[1].col) <= 1);
        }
        assert_eq!(
            bresenham(Pos::new(3, 3), Pos::new(3, 3)),
            vec![Pos::new(3, 3)]
        );
        assert_eq!(bresenham(Pos::new(4, 0), Pos::new(0, 0)).len(), 5);
    }

    #[test]
    fn sizes_parse_in_every_spelling_and_limits_hold() {
        assert_eq!(parse_size("40x30"), Some((40, 30)));
        assert_eq!(parse_size(" 40 × 30 "), Some((40, 30)));
        assert_eq!(parse_size("40 30"), Some((40, 30)));
        assert_eq!(parse_size("1x1"), None);
        assert_eq!(parse_size("0x5"), None);
        assert_eq!(parse_size("5000x5"), None);
        assert_eq!(parse_size("abc"), None);
    }
}

//! Map editing (edit mode, `e`) and moving around the map. Each edit marks the colony
//! stale; it restarts with the same seed on the edited map once per frame (see
//! [`App::sync`]), so the run always shows the map as drawn and a mouse stroke over many
//! cells restarts it once.

use super::action::Pointer;
use super::app::{App, Snapshot, UNDO_DEPTH};
use super::ui::Question;
use crate::grid::{Grid, Map, Pos};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// Largest map `new` and `random` make (rows or columns).
pub const MAX_SIDE: usize = 1000;
/// Undo keeps at most this many cells in all (so huge maps keep fewer states).
const UNDO_CELLS: usize = 20_000_000;

impl App {
    pub(crate) fn toggle_edit(&mut self) {
        let e = &mut self.ui.editor;
        e.on = !e.on;
        e.drag = None;
        if e.on {
            self.ui.running = false;
            self.ui.to_end = false;
            let c = self.ui.editor.cursor;
            self.ensure_visible(c);
            self.ui.say(format!(
                "edit mode: {} — each edit restarts the run on the new map (same seed)",
                self.cursor_info()
            ));
        } else {
            self.sync();
            self.ui.say(if self.dirty {
                "left edit mode: unsaved edits (w saves)".to_string()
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
            self.ui.warn("S and T stay free: move them first (s/t)");
            return;
        }
        self.remember();
        let blocked = self.map.grid.is_free(p);
        self.set_cell(p, blocked);
        self.ui.say(self.cursor_info());
    }

    /// `s`/`t`: put S or T on the cursor (clearing an obstacle there).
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
        self.touch();
        self.ui.say(format!(
            "{} at {p}; {}",
            if start { "S" } else { "T" },
            self.cursor_info()
        ));
    }

    /// Sets one cell (never S or T) and marks the map edited when it changed.
    fn set_cell(&mut self, p: Pos, blocked: bool) {
        let g = &mut self.map.grid;
        if !g.contains(p) || (blocked && (p == self.start || p == self.target)) {
            return;
        }
        if g.is_free(p) == blocked {
            g.set_blocked(p, blocked);
            self.touch();
        }
    }

    fn touch(&mut self) {
        self.stale = true;
        self.dirty = true;
    }

    /// Keeps the current map for `u`.
    fn remember(&mut self) {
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
        self.touch();
        if resized {
            self.ui.editor.cursor = self.start;
            self.clamp_view();
        }
        self.ui.say(format!("undone ({} more)", self.undo.len()));
    }

    pub(crate) fn clear_map(&mut self) {
        self.remember();
        let g = &self.map.grid;
        self.map.grid = Grid::new(g.rows(), g.cols());
        self.touch();
        self.ui.say("cleared every obstacle (u undoes)");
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
        self.map_path = None;
        self.map_name = format!("new {rows}×{cols} map");
        self.ui.editor.cursor = self.start;
        self.ui.view = Default::default();
        self.touch();
        self.ui.say(format!(
            "new {rows}×{cols} map with S at 0,0 and T at {}: w saves it (asks for a file)",
            self.target
        ));
    }

    /// Obstacles at random with the typed density, seeded by the run's seed (so the same
    /// seed draws the same map); S and T stay free.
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
        self.remember();
        let g = &self.map.grid;
        let seed = self.colony.seed();
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6d61_7073);
        let blocked: Vec<bool> = (0..g.len())
            .map(|_| ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64) < density)
            .collect();
        let mut grid = Grid::from_blocked(g.rows(), g.cols(), blocked);
        grid.set_blocked(self.start, false);
        grid.set_blocked(self.target, false);
        self.map.grid = grid;
        self.touch();
        self.ui.say(format!(
            "random obstacles, density {density}, seed {seed} (u undoes)"
        ));
    }

    /// `w`: save atomically to the map's file (asks for a path when it has none).
    pub(crate) fn save(&mut self) {
        match self.map_path.clone() {
            Some(p) => self.save_to(p),
            None => {
                self.open_prompt(super::ui::PromptKind::SaveAs, "map.txt");
                self.ui
                    .say("the map has no file yet: type a path to save it to");
            }
        }
    }

    pub(crate) fn save_as(&mut self, path: &str) {
        if path.is_empty() {
            self.ui.warn("refused: an empty path");
            return;
        }
        self.save_to(PathBuf::from(path));
    }

    fn save_to(&mut self, path: PathBuf) {
        self.map.start = Some(self.start);
        self.map.target = Some(self.target);
        match self.map.save(&path) {
            Ok(()) => {
                self.dirty = false;
                self.map_name = path.display().to_string();
                self.ui.say(format!("saved {}", path.display()));
                self.map_path = Some(path);
            }
            Err(e) => self.ui.warn(format!("not saved: {}: {e}", path.display())),
        }
    }

    /// The map file changed on disk: reload it, unless there are unsaved edits (then ask).
    pub fn apply_map(&mut self, map: Result<Map, crate::grid::MapError>) {
        match map {
            Err(e) => self.ui.warn(format!(
                "map file not reloaded, the workbench keeps its map: {e}"
            )),
            // Our own save comes back from the watcher: nothing changed.
            Ok(m)
                if m.grid == self.map.grid
                    && m.start.is_none_or(|s| s == self.start)
                    && m.target.is_none_or(|t| t == self.target) => {}
            Ok(m) if self.dirty => {
                self.ui.question = Some(Question::ReloadMap(Box::new(m)));
            }
            Ok(m) => self.replace_map(m, "the map file changed: reloaded, run restarted"),
        }
    }

    pub(crate) fn replace_map(&mut self, map: Map, what: &str) {
        let g = &map.grid;
        let keep = |p: Pos| g.contains(p) && g.is_free(p);
        let free: Vec<Pos> = (0..g.len())
            .filter(|&i| g.is_free_index(i))
            .map(|i| g.pos(i))
            .collect();
        let start = map
            .start
            .or(keep(self.start).then_some(self.start))
            .or(free.first().copied());
        let target = map
            .target
            .or(keep(self.target).then_some(self.target))
            .or(free.last().copied());
        match (start, target) {
            (Some(s), Some(t)) if s != t => {
                self.remember();
                self.map = map;
                self.start = s;
                self.target = t;
                self.stale = true;
                self.dirty = false;
                let c = self.ui.editor.cursor;
                if !self.map.grid.contains(c) {
                    self.ui.editor.cursor = s;
                }
                self.clamp_view();
                self.sync();
                self.ui.say(format!("{what} (seed {})", self.colony.seed()));
            }
            _ => self
                .ui
                .warn("map file not reloaded: it has no room for S and T"),
        }
    }

    // ----- the mouse ------------------------------------------------------------------

    pub(crate) fn pointer(&mut self, p: Pointer) {
        if self.ui.help || self.ui.prompt.is_some() || self.ui.question.is_some() {
            return;
        }
        let areas = self.areas();
        if areas.too_small {
            return;
        }
        let vp = self.viewport_in(areas.map);
        match p {
            Pointer::Down { x, y, erase } => {
                if let Some(i) = super::view::param_at(self, areas.params, x, y) {
                    self.ui.selected = i;
                    return;
                }
                let Some(cell) = vp.cell_at(x, y) else {
                    return;
                };
                if !self.ui.editor.on {
                    self.ui.say(format!(
                        "{cell}: press e to edit the map, then click and drag to paint"
                    ));
                    return;
                }
                let erase = erase || self.ui.editor.eraser;
                self.remember();
                self.ui.editor.cursor = cell;
                self.set_cell(cell, !erase);
                self.ui.editor.drag = Some((cell, erase));
                self.ui.say(self.cursor_info());
            }
            Pointer::Drag { x, y, .. } => {
                let (Some((last, erase)), Some(cell)) = (self.ui.editor.drag, vp.cell_at(x, y))
                else {
                    return;
                };
                // Drag events skip cells when the mouse moves fast: fill the gap.
                for c in bresenham(last, cell) {
                    self.set_cell(c, !erase);
                }
                self.ui.editor.cursor = cell;
                self.ui.editor.drag = Some((cell, erase));
            }
            Pointer::Up => self.ui.editor.drag = None,
            Pointer::Scroll { down } => self.scroll(if down { 3 } else { -3 }, 0),
        }
    }

    // ----- the viewport ---------------------------------------------------------------

    pub(crate) fn scroll(&mut self, dr: i32, dc: i32) {
        let vp = self.viewport();
        let v = &mut self.ui.view;
        v.row = (vp.row as i64 + dr as i64).max(0) as usize;
        v.col = (vp.col as i64 + dc as i64).max(0) as usize;
        self.clamp_view();
    }

    pub(crate) fn zoom(&mut self) {
        self.ui.view.zoomed_out = !self.ui.view.zoomed_out;
        self.clamp_view();
        let c = if self.ui.editor.on {
            self.ui.editor.cursor
        } else {
            self.start
        };
        self.ensure_visible(c);
        self.ui.say(if self.ui.view.zoomed_out {
            "zoomed out: one character per cell"
        } else {
            "zoomed in: two characters per cell"
        });
    }

    /// Keeps the stored origin inside the map for the current size.
    pub(crate) fn clamp_view(&mut self) {
        let vp = self.viewport();
        self.ui.view.row = vp.row;
        self.ui.view.col = vp.col;
    }

    /// Scrolls so `p` is on screen, with a margin of a few cells when there is room.
    pub(crate) fn ensure_visible(&mut self, p: Pos) {
        let vp = self.viewport();
        if vp.rows == 0 || vp.cols == 0 {
            return;
        }
        let margin = |n: usize| (n / 4).min(3);
        let fit = |origin: usize, len: usize, at: usize| -> usize {
            let m = margin(len);
            if at < origin + m {
                at.saturating_sub(m)
            } else if at + m >= origin + len {
                (at + m + 1).saturating_sub(len)
            } else {
                origin
            }
        };
        self.ui.view.row = fit(vp.row, vp.rows, p.row);
        self.ui.view.col = fit(vp.col, vp.cols, p.col);
        self.clamp_view();
    }

    /// While stepping move by move, the view follows the moving ant.
    pub(crate) fn follow_moving_ant(&mut self) {
        if !self.colony.in_iteration() {
            return;
        }
        let Some(ant) = self
            .colony
            .current_ant()
            .and_then(|i| self.colony.ants().get(i))
        else {
            return;
        };
        let p = self.map.grid.pos(ant.position());
        if !self.viewport().shows(p) {
            self.ensure_visible(p);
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

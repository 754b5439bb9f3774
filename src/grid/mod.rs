//! The world: cells, positions, the eight directions, the `diagonal` rule, path lengths and
//! turns, the paper's coordinates (Eq. 1, corrected as SPEC 1 says), and the map formats.

pub mod format;
mod geometry;
mod neighbourhood;
pub mod problem;

pub use format::{Map, MapFormat, Scenario, parse_scen, write_scen};
pub use geometry::{PathCheckError, check_path, euclidean, octile, path_length, turns};
pub use neighbourhood::Neighbourhood;
pub use problem::{Endpoints, Problem, ProblemError, ProblemSpec, Source, content_hash};

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Index of a cell in row-major order: `row * cols + col`.
pub type CellIndex = usize;

/// A cell position, row 0 at the top, column 0 at the left (SPEC 1). Serialised as
/// `[row, col]`, as positions appear in files and JSON.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(from = "[usize; 2]", into = "[usize; 2]")]
pub struct Pos {
    pub row: usize,
    pub col: usize,
}

impl Pos {
    pub const fn new(row: usize, col: usize) -> Self {
        Pos { row, col }
    }

    /// The cell of row-major index `i` on a map `cols` wide (what [`Grid::pos`] gives, for
    /// tables that keep the width rather than the grid).
    #[inline]
    pub const fn of_index(i: CellIndex, cols: usize) -> Self {
        Pos::new(i / cols, i % cols)
    }
}

impl From<[usize; 2]> for Pos {
    fn from([row, col]: [usize; 2]) -> Self {
        Pos { row, col }
    }
}

impl From<Pos> for [usize; 2] {
    fn from(p: Pos) -> Self {
        [p.row, p.col]
    }
}

impl fmt::Display for Pos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{},{}", self.row, self.col)
    }
}

impl FromStr for Pos {
    type Err = String;

    /// Parses `R,C` (as on the command line).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let (r, c) = s
            .split_once(',')
            .ok_or_else(|| format!("expected ROW,COL, got {s:?}"))?;
        let row = r
            .trim()
            .parse()
            .map_err(|_| format!("expected a row number, got {r:?}"))?;
        let col = c
            .trim()
            .parse()
            .map_err(|_| format!("expected a column number, got {c:?}"))?;
        Ok(Pos { row, col })
    }
}

/// One of the eight moves, counter-clockwise from east.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Dir {
    E = 0,
    NE = 1,
    N = 2,
    NW = 3,
    W = 4,
    SW = 5,
    S = 6,
    SE = 7,
}

impl Dir {
    pub const ALL: [Dir; 8] = [
        Dir::E,
        Dir::NE,
        Dir::N,
        Dir::NW,
        Dir::W,
        Dir::SW,
        Dir::S,
        Dir::SE,
    ];

    pub const fn index(self) -> usize {
        self as usize
    }

    pub const fn from_index(i: usize) -> Dir {
        Dir::ALL[i & 7]
    }

    /// Step as (row delta, column delta); rows grow downwards.
    pub const fn delta(self) -> (isize, isize) {
        match self {
            Dir::E => (0, 1),
            Dir::NE => (-1, 1),
            Dir::N => (-1, 0),
            Dir::NW => (-1, -1),
            Dir::W => (0, -1),
            Dir::SW => (1, -1),
            Dir::S => (1, 0),
            Dir::SE => (1, 1),
        }
    }

    /// Step in the paper's coordinates (x right, y up).
    pub const fn paper_delta(self) -> (i32, i32) {
        let (dr, dc) = self.delta();
        (dc as i32, -(dr as i32))
    }

    pub const fn is_diagonal(self) -> bool {
        (self as usize) & 1 == 1
    }

    /// Euclidean cost of the step: 1 or √2.
    pub fn cost(self) -> f64 {
        if self.is_diagonal() {
            std::f64::consts::SQRT_2
        } else {
            1.0
        }
    }

    /// The direction of the step from `a` to the adjacent cell `b`, if they are 8-neighbours.
    pub fn between(a: Pos, b: Pos) -> Option<Dir> {
        let dr = b.row as isize - a.row as isize;
        let dc = b.col as isize - a.col as isize;
        Dir::ALL.into_iter().find(|d| d.delta() == (dr, dc))
    }
}

/// When a diagonal step is allowed (SPEC 1). The same rule holds for the colony and every
/// baseline.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Diagonal {
    /// Both orthogonal neighbours must be free: no corner cutting (MovingAI's rule).
    #[default]
    NoCornerCut,
    /// At least one orthogonal neighbour must be free.
    OneFree,
    /// Only the destination must be free.
    Always,
    /// No diagonal steps: 4-connected.
    Never,
}

impl Diagonal {
    pub const ALL: [Diagonal; 4] = [
        Diagonal::NoCornerCut,
        Diagonal::OneFree,
        Diagonal::Always,
        Diagonal::Never,
    ];
    /// The names of [`Diagonal::ALL`], in order.
    pub const NAMES: [&'static str; 4] = ["no-corner-cut", "one-free", "always", "never"];

    /// The name used on the command line and in JSON.
    pub const fn name(self) -> &'static str {
        // ALL and NAMES follow the declaration order.
        Diagonal::NAMES[self as usize]
    }
}

impl fmt::Display for Diagonal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Diagonal {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let norm = s.trim().replace('_', "-");
        Diagonal::ALL
            .into_iter()
            .find(|d| d.name() == norm)
            .ok_or_else(|| {
                format!("unknown diagonal rule {s:?} (expected no-corner-cut, one-free, always or never)")
            })
    }
}

/// An obstacle map: `rows × cols` cells, each free or blocked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    rows: usize,
    cols: usize,
    blocked: Vec<bool>,
}

impl Grid {
    /// An all-free grid.
    pub fn new(rows: usize, cols: usize) -> Self {
        Grid {
            rows,
            cols,
            blocked: vec![false; rows * cols],
        }
    }

    /// A grid from row-major obstacle flags; `blocked.len()` must be `rows * cols`.
    pub fn from_blocked(rows: usize, cols: usize, blocked: Vec<bool>) -> Self {
        assert_eq!(blocked.len(), rows * cols, "grid size mismatch");
        Grid {
            rows,
            cols,
            blocked,
        }
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    pub fn cols(&self) -> usize {
        self.cols
    }

    pub fn len(&self) -> usize {
        self.blocked.len()
    }

    pub fn is_empty(&self) -> bool {
        self.blocked.is_empty()
    }

    pub fn contains(&self, p: Pos) -> bool {
        p.row < self.rows && p.col < self.cols
    }

    pub fn index(&self, p: Pos) -> CellIndex {
        p.row * self.cols + p.col
    }

    pub fn pos(&self, i: CellIndex) -> Pos {
        Pos::of_index(i, self.cols)
    }

    /// True if `p` is inside the map and free.
    pub fn is_free(&self, p: Pos) -> bool {
        self.contains(p) && !self.blocked[self.index(p)]
    }

    pub fn is_free_index(&self, i: CellIndex) -> bool {
        !self.blocked[i]
    }

    pub fn set_blocked(&mut self, p: Pos, blocked: bool) {
        let i = self.index(p);
        self.blocked[i] = blocked;
    }

    pub fn blocked(&self) -> &[bool] {
        &self.blocked
    }

    pub fn free_count(&self) -> usize {
        self.blocked.iter().filter(|b| !**b).count()
    }

    /// The neighbour of `p` one step in `d`, if it is inside the map.
    pub fn step(&self, p: Pos, d: Dir) -> Option<Pos> {
        let (dr, dc) = d.delta();
        let r = p.row.checked_add_signed(dr)?;
        let c = p.col.checked_add_signed(dc)?;
        (r < self.rows && c < self.cols).then_some(Pos::new(r, c))
    }

    /// Whether the step from free cell `p` in direction `d` is allowed under `rule`.
    pub fn can_step(&self, p: Pos, d: Dir, rule: Diagonal) -> bool {
        let Some(q) = self.step(p, d) else {
            return false;
        };
        if !self.is_free(q) {
            return false;
        }
        if !d.is_diagonal() {
            return true;
        }
        // The two orthogonal cells the diagonal passes between.
        let a = self.is_free(Pos::new(p.row, q.col));
        let b = self.is_free(Pos::new(q.row, p.col));
        match rule {
            Diagonal::NoCornerCut => a && b,
            Diagonal::OneFree => a || b,
            Diagonal::Always => true,
            Diagonal::Never => false,
        }
    }

    /// The allowed moves out of `p` under `rule`, as (direction, neighbour).
    pub fn moves(&self, p: Pos, rule: Diagonal) -> impl Iterator<Item = (Dir, Pos)> + '_ {
        Dir::ALL.into_iter().filter_map(move |d| {
            if self.can_step(p, d, rule) {
                self.step(p, d).map(|q| (d, q))
            } else {
                None
            }
        })
    }

    /// The paper's coordinates of a cell (Eq. 1 with SPEC 1's correction): cell centres at
    /// .5, y axis up.
    pub fn paper_xy(&self, p: Pos) -> (f64, f64) {
        (p.col as f64 + 0.5, (self.rows - 1 - p.row) as f64 + 0.5)
    }

    /// The paper's serial number `n = r·cols + c + 1`.
    pub fn serial(&self, p: Pos) -> usize {
        p.row * self.cols + p.col + 1
    }

    /// The cell with serial number `n` (Eq. 1: x = ((n − 1) mod cols) + 0.5).
    pub fn from_serial(&self, n: usize) -> Option<Pos> {
        if n == 0 || n > self.len() {
            return None;
        }
        Some(Pos::new((n - 1) / self.cols, (n - 1) % self.cols))
    }

    /// The cell whose centre is the paper coordinate `(x, y)` (any point inside the cell).
    pub fn from_paper_xy(&self, x: f64, y: f64) -> Option<Pos> {
        if !(x.is_finite() && y.is_finite()) || x < 0.0 || y < 0.0 {
            return None;
        }
        let col = x.floor() as usize;
        let yr = y.floor() as usize;
        if col >= self.cols || yr >= self.rows {
            return None;
        }
        Some(Pos::new(self.rows - 1 - yr, col))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_coordinates_match_fig1_example() {
        // Fig. 1: 10×10 model, n = 25 lies at (4.5, 7.5).
        let g = Grid::new(10, 10);
        let p = g.from_serial(25).unwrap();
        assert_eq!(p, Pos::new(2, 4));
        assert_eq!(g.paper_xy(p), (4.5, 7.5));
        assert_eq!(g.serial(p), 25);
    }

    #[test]
    fn last_column_gets_positive_x_unlike_printed_eq1() {
        // Eq. 1 as printed gives mod(n, Ex) − 0.5 = −0.5 for n = 10; SPEC 1 corrects it.
        let g = Grid::new(10, 10);
        let p = g.from_serial(10).unwrap();
        assert_eq!(p, Pos::new(0, 9));
        assert_eq!(g.paper_xy(p), (9.5, 9.5));
        assert_eq!(g.from_paper_xy(9.5, 9.5), Some(p));
    }

    #[test]
    fn paper_start_and_target_of_20x20_experiments() {
        let g = Grid::new(20, 20);
        assert_eq!(g.paper_xy(Pos::new(0, 0)), (0.5, 19.5));
        assert_eq!(g.paper_xy(Pos::new(19, 19)), (19.5, 0.5));
        assert_eq!(g.serial(Pos::new(19, 19)), 400);
        assert_eq!(g.from_serial(401), None);
        assert_eq!(g.from_serial(0), None);
    }

    #[test]
    fn non_square_serials_use_columns() {
        let g = Grid::new(3, 5);
        assert_eq!(g.serial(Pos::new(1, 0)), 6);
        assert_eq!(g.from_serial(15), Some(Pos::new(2, 4)));
        assert_eq!(g.paper_xy(Pos::new(2, 4)), (4.5, 0.5));
    }

    #[test]
    fn diagonal_rules_around_a_corner() {
        // . #
        // . .    from (1,0) to (0,1) is blocked by the target; from (0,0) to (1,1) passes the
        //        corner (0,1).
        let mut g = Grid::new(2, 2);
        g.set_blocked(Pos::new(0, 1), true);
        let p = Pos::new(0, 0);
        assert!(!g.can_step(p, Dir::SE, Diagonal::NoCornerCut));
        assert!(g.can_step(p, Dir::SE, Diagonal::OneFree));
        assert!(g.can_step(p, Dir::SE, Diagonal::Always));
        assert!(!g.can_step(p, Dir::SE, Diagonal::Never));
        // Squeezing between two diagonal blocks.
        g.set_blocked(Pos::new(1, 0), true);
        assert!(!g.can_step(p, Dir::SE, Diagonal::OneFree));
        assert!(g.can_step(p, Dir::SE, Diagonal::Always));
        assert!(!g.can_step(p, Dir::E, Diagonal::Always));
    }

    #[test]
    fn dir_round_trips() {
        for d in Dir::ALL {
            let p = Pos::new(5, 5);
            let (dr, dc) = d.delta();
            let q = Pos::new((5 + dr) as usize, (5 + dc) as usize);
            assert_eq!(Dir::between(p, q), Some(d));
            assert_eq!(Dir::from_index(d.index()), d);
        }
        assert_eq!(Dir::NE.paper_delta(), (1, 1));
        assert_eq!(Dir::SE.paper_delta(), (1, -1));
    }

    #[test]
    fn parse_pos_and_diagonal() {
        assert_eq!("3, 4".parse::<Pos>(), Ok(Pos::new(3, 4)));
        assert!("3".parse::<Pos>().is_err());
        assert!("-1,2".parse::<Pos>().is_err());
        assert_eq!("one_free".parse::<Diagonal>(), Ok(Diagonal::OneFree));
        assert_eq!(
            "no-corner-cut".parse::<Diagonal>(),
            Ok(Diagonal::NoCornerCut)
        );
        assert!("diagonal".parse::<Diagonal>().is_err());
    }
}

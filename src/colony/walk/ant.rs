//! One ant of an iteration: its path, length, last step and status, its random stream, and
//! the reusable visited marks. A move allocates nothing: visited cells are marked with a
//! per-ant generation number in a reusable [`Marks`] buffer, so the cost of an ant is
//! proportional to its path, not to the map.

use super::streams::{AntRng, Streams};
use crate::grid::{CellIndex, Dir, Grid};
use rand::SeedableRng;

/// Where an ant is in its walk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AntStatus {
    /// Not yet sent out this iteration (it waits at S).
    Waiting,
    Walking,
    /// Reached T.
    Arrived,
    /// Ran out of candidates.
    Dead,
}

/// Reusable visited marks: cell `c` is visited by the current ant when its mark equals
/// `generation`. The marks of a row-major map of `cols` columns are stored after `cols + 1`
/// unused ones and before as many, so that the eight neighbours of every cell, off the map
/// or not, can be read without a test (see [`Marks::free_around`]); the unused marks stay 0,
/// a generation no ant has.
#[derive(Clone, Debug)]
pub struct Marks {
    marks: Vec<u32>,
    cols: usize,
    generation: u32,
}

impl Marks {
    pub fn new(grid: &Grid) -> Self {
        let cols = grid.cols();
        Marks {
            marks: vec![0; grid.len() + 2 * (cols + 1)],
            cols,
            generation: 0,
        }
    }

    /// A fresh generation for a new ant (clearing only when the counter wraps).
    pub(super) fn next_generation(&mut self) -> u32 {
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.marks.fill(0);
            self.generation = 1;
        }
        self.generation
    }

    /// Where the mark of `cell` is kept.
    #[inline(always)]
    pub(super) fn slot(&self, cell: CellIndex) -> usize {
        cell + self.cols + 1
    }

    #[inline]
    pub fn is_visited(&self, cell: CellIndex, generation: u32) -> bool {
        self.marks[self.slot(cell)] == generation
    }

    #[inline]
    pub(super) fn mark(&mut self, cell: CellIndex, generation: u32) {
        let slot = self.slot(cell);
        self.marks[slot] = generation;
    }

    /// The directions out of `cell` whose neighbour the ant of `generation` has not
    /// visited, as a bit set over all eight (a neighbour off the map counts as not visited:
    /// the cell's move mask leaves it out). Three rows of three marks, read with no branch:
    /// an ant that wanders reads most of them, and a loop over the directions asked for
    /// waited on a branch per direction (on a 512×512 map, where the marks are rarely in
    /// cache, the loop was a fifth of the walk).
    #[inline(always)]
    pub(super) fn free_around(&self, cell: CellIndex, generation: u32) -> u8 {
        let row = |first: usize| -> [u32; 3] {
            self.marks[first..first + 3]
                .try_into()
                .expect("a slice of three")
        };
        let nw = self.slot(cell) - self.cols - 1;
        let (above, here, below) = (row(nw), row(nw + self.cols), row(nw + 2 * self.cols));
        let free = |mark: u32, d: usize| u8::from(mark != generation) << d;
        free(here[2], Dir::E.index())
            | free(above[2], Dir::NE.index())
            | free(above[1], Dir::N.index())
            | free(above[0], Dir::NW.index())
            | free(here[0], Dir::W.index())
            | free(below[0], Dir::SW.index())
            | free(below[1], Dir::S.index())
            | free(below[2], Dir::SE.index())
    }
}

/// One ant of the current iteration.
#[derive(Clone, Debug)]
pub struct Ant {
    pub(super) path: Vec<CellIndex>,
    /// The last cell of `path`: where the ant is.
    pub(super) pos: CellIndex,
    pub(super) length: f64,
    pub(super) status: AntStatus,
    pub(super) last_dir: Option<u8>,
    pub(super) generation: u32,
    pub(super) backtracks: u32,
    /// The highest potential (see [`Ahead`], fixed for a colony) of a cell the ant has
    /// visited; `i64::MIN` when launched (its walk sets it).
    pub(super) peak: i64,
    pub(super) rng: AntRng,
}

impl Ant {
    pub fn new(start: CellIndex) -> Self {
        // Room for a walk across a 128×128 map before the path first grows: a restarted
        // colony's ants are new, and each doubling from one cell is a reallocation.
        let mut path = Vec::with_capacity(256);
        path.push(start);
        Ant {
            path,
            pos: start,
            length: 0.0,
            status: AntStatus::Waiting,
            last_dir: None,
            generation: 0,
            backtracks: 0,
            peak: i64::MIN,
            // A placeholder: `launch` gives the ant its stream.
            rng: AntRng::seed_from_u64(0),
        }
    }

    /// The cells walked so far, S first; its last cell is where the ant is.
    pub fn path(&self) -> &[CellIndex] {
        &self.path
    }

    pub fn position(&self) -> CellIndex {
        self.pos
    }

    /// Length walked so far (of the current path, after any backtracking).
    pub fn length(&self) -> f64 {
        self.length
    }

    pub fn status(&self) -> AntStatus {
        self.status
    }

    /// The direction of the step into the ant's cell (none before the first step).
    pub fn last_step(&self) -> Option<Dir> {
        self.last_dir.map(|d| Dir::from_index(usize::from(d)))
    }

    /// Whether the ant has visited `cell` (by its marks in `marks`, the buffer it walks on).
    pub fn has_visited(&self, marks: &Marks, cell: CellIndex) -> bool {
        marks.is_visited(cell, self.generation)
    }

    /// Steps taken back from dead ends (with `dead_end = backtrack`).
    pub fn backtracks(&self) -> u32 {
        self.backtracks
    }

    pub fn is_done(&self) -> bool {
        matches!(self.status, AntStatus::Arrived | AntStatus::Dead)
    }

    /// Puts the ant back at S, waiting, keeping its buffer.
    pub(crate) fn reset(&mut self, start: CellIndex) {
        self.path.clear();
        self.path.push(start);
        self.pos = start;
        self.length = 0.0;
        self.status = AntStatus::Waiting;
        self.last_dir = None;
        self.backtracks = 0;
        self.peak = i64::MIN;
    }

    /// Sends the ant out from S as ant `index` of `iteration`, with its own random stream.
    pub(crate) fn launch(
        &mut self,
        streams: &Streams,
        (iteration, index): (usize, usize),
        marks: &mut Marks,
        target: CellIndex,
    ) {
        let start = self.path[0];
        self.reset(start);
        self.rng = streams.of(iteration, index);
        self.generation = marks.next_generation();
        marks.mark(start, self.generation);
        self.status = if start == target {
            AntStatus::Arrived
        } else {
            AntStatus::Walking
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{Diagonal, Neighbourhood};

    #[test]
    fn the_free_directions_around_a_cell_are_its_unvisited_neighbours() {
        // Maps one to four cells wide and tall, and a wider one; marks of the current
        // generation, of an older one and none, spread over every cell.
        for (rows, cols) in [(1, 1), (1, 4), (4, 1), (2, 2), (3, 4), (5, 7)] {
            let grid = Grid::new(rows, cols);
            let nb = Neighbourhood::new(&grid, Diagonal::Always);
            let mut marks = Marks::new(&grid);
            let old = marks.next_generation();
            let now = marks.next_generation();
            for cell in 0..grid.len() {
                match (cell * 7 + rows) % 3 {
                    0 => marks.mark(cell, now),
                    1 => marks.mark(cell, old),
                    _ => {}
                }
            }
            for cell in 0..grid.len() {
                let free = marks.free_around(cell, now);
                for (d, j) in nb.moves(cell) {
                    assert_eq!(
                        free & (1 << d) != 0,
                        !marks.is_visited(j, now),
                        "{rows}×{cols}, cell {cell}, direction {d}"
                    );
                }
            }
        }
    }
}

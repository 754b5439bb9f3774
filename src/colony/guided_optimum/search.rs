//! The A* over states, in bounded rounds (see [`Space::search`]).

use super::bound::AT;
use super::{Budget, Found, Space, Steps};
use crate::grid::CellIndex;
use rustc_hash::FxHashMap;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::SQRT_2;
use std::time::Instant;

const NONE: u32 = u32::MAX;

/// One state of the A*: a representative walk (by its parent link) to `cell`.
struct Node {
    cell: u32,
    parent: u32,
    g: Steps,
    closed: bool,
}

/// An open-list entry: smallest f first, then the deeper one (larger g), then the older.
pub(super) struct Entry {
    pub(super) f: f64,
    pub(super) g: Steps,
    pub(super) id: u32,
}

impl PartialEq for Entry {
    fn eq(&self, o: &Entry) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl Eq for Entry {}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Entry) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Entry {
    /// A max-heap pops the greatest, so "greater" means "expand first".
    fn cmp(&self, o: &Entry) -> Ordering {
        o.f.total_cmp(&self.f)
            .then_with(|| self.g.len().total_cmp(&o.g.len()))
            .then_with(|| o.id.cmp(&self.id))
    }
}

impl Space<'_> {
    /// Marks the cells of node `id`'s walk as visited.
    fn mark_walk(&mut self, nodes: &[Node], id: u32) {
        self.visited.clear();
        let mut at = id;
        while at != NONE {
            self.visited.set(nodes[at as usize].cell as CellIndex);
            at = nodes[at as usize].parent;
        }
    }

    /// The search from `start`: (outcome, expanded, states).
    ///
    /// First the unbounded closure of S (T outside it: every walk dies), whose bound h0
    /// starts a series of bounded rounds: round U looks only for walks of length at most U
    /// (see [`Space::round`]), so it either finds the optimum (when it is at most U) or
    /// proves every walk longer than U; U then grows (h0·1 %, 2 %, 4 %, … above the last)
    /// until a round finds a walk, no walk can be as long as U (every walk dies), or the
    /// budget runs out. Bounded rounds keep the closures small — only cells a walk within
    /// the bound can reach — and the keys short, which is what makes the search fast.
    pub(super) fn search(
        &mut self,
        start: CellIndex,
        budget: &Budget,
        clock: Instant,
    ) -> (Found, usize, usize) {
        self.upper = f64::INFINITY;
        self.from_start.fill(0.0);
        self.visited.clear();
        self.visited.set(start);
        let Some(h0) = self.closure(start) else {
            return (Found::None, 0, 0);
        };
        // No simple walk is longer than every free cell entered diagonally.
        let longest = self.nb_free_cells as f64 * SQRT_2;
        let mut proven = h0.len();
        let mut upper = proven;
        let mut step = 0.01 * proven.max(1.0);
        let mut counts = (0, 0);
        loop {
            // A hair above U, so that a walk of exactly U (a sum of the same steps, added in
            // another order) is not cut by rounding.
            self.bound_to(start, upper + 1e-9);
            match self.round(start, budget, clock, &mut counts) {
                Round::Found(cells) => return (Found::Exact(cells), counts.0, counts.1),
                Round::OutOfBudget(lb, best) => {
                    return (Found::Bound(lb.max(proven), best), counts.0, counts.1);
                }
                Round::Exhausted if upper >= longest => return (Found::None, counts.0, counts.1),
                Round::Exhausted => {
                    proven = upper;
                    upper = (upper + step).min(longest);
                    step *= 2.0;
                }
            }
        }
    }

    /// Bounds the closures to walks of at most `upper` from S: the lower bounds AT(u) of
    /// S's bounded closure give every cell the length any walk needs to reach it, and a
    /// state at u may then go at most `upper − AT(u)` further.
    fn bound_to(&mut self, start: CellIndex, upper: f64) {
        self.upper = upper;
        self.from_start.fill(0.0);
        self.visited.clear();
        self.visited.set(start);
        let root = self.closure(start);
        for u in 0..self.from_start.len() {
            // The labels within the bound (AT(u) + dist(u,T) ≤ U) are final; beyond it no
            // walk within the bound reaches u.
            let at = self.label(AT, u);
            self.from_start[u] = if u == start {
                0.0
            } else if root.is_some() && at.plus(self.to_target[u]).len() <= upper {
                at.len()
            } else {
                f64::INFINITY
            };
        }
    }

    /// One A* over states for walks of at most `self.upper`. `counts` accumulates
    /// (expanded, states) over the rounds.
    fn round(
        &mut self,
        start: CellIndex,
        budget: &Budget,
        clock: Instant,
        counts: &mut (usize, usize),
    ) -> Round {
        self.visited.clear();
        self.visited.set(start);
        let Some(h0) = self.closure(start) else {
            return Round::Exhausted;
        };
        let mut nodes = vec![Node {
            cell: start as u32,
            parent: NONE,
            g: Steps::default(),
            closed: false,
        }];
        counts.1 += 1;
        let mut index: FxHashMap<Box<[u32]>, u32> = FxHashMap::default();
        index.insert(self.key.clone().into_boxed_slice(), 0);
        let goal_key: Box<[u32]> = Box::new([self.target as u32]);
        let mut open = BinaryHeap::new();
        open.push(Entry {
            f: h0.len(),
            g: Steps::default(),
            id: 0,
        });
        while let Some(e) = open.pop() {
            let node = &nodes[e.id as usize];
            if node.closed || node.g != e.g {
                continue;
            }
            let cell = node.cell as CellIndex;
            if cell == self.target {
                return Round::Found(walk_cells(&nodes, e.id));
            }
            let out_of_time = budget.max_time.is_some_and(|t| clock.elapsed() >= t);
            if counts.1 >= budget.max_states || out_of_time {
                // e is the open state with the smallest f: no walk within the bound is
                // shorter, and every other walk is longer than the bound.
                let best = index.get(&goal_key).map(|&id| walk_cells(&nodes, id));
                return Round::OutOfBudget(e.f.min(self.upper), best);
            }
            nodes[e.id as usize].closed = true;
            counts.0 += 1;
            self.mark_walk(&nodes, e.id);
            let mut bits = self.candidates(cell);
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let next = self.nb.neighbour(cell, d);
                let g = e.g.step(d);
                let h = if next == self.target {
                    self.key.clear();
                    self.key.push(next as u32);
                    Steps::default()
                } else {
                    self.visited.set(next);
                    let h = self.closure_after(next, g);
                    self.visited.unset(next);
                    match h {
                        Some(h) => h,
                        None => continue,
                    }
                };
                let f = e.f.max(g.plus(h).len());
                if f > self.upper {
                    continue;
                }
                let id = match index.get(self.key.as_slice()) {
                    Some(&id) => {
                        let old = &mut nodes[id as usize];
                        if g.len() >= old.g.len() {
                            continue;
                        }
                        // A shorter walk to the same state (closed ones too: the bound is
                        // admissible but need not be consistent, so the state opens again).
                        old.g = g;
                        old.parent = e.id;
                        old.closed = false;
                        id
                    }
                    None => {
                        let id = nodes.len() as u32;
                        nodes.push(Node {
                            cell: next as u32,
                            parent: e.id,
                            g,
                            closed: false,
                        });
                        counts.1 += 1;
                        index.insert(self.key.clone().into_boxed_slice(), id);
                        id
                    }
                };
                // Pathmax: f never decreases along a walk (a child's f is still a lower
                // bound on every walk through it, as its parent's is).
                open.push(Entry { f, g, id });
            }
        }
        Round::Exhausted
    }

    /// [`Space::closure`] of a state reached with `g`, skipped (`None`) when even the
    /// shortest way to T from there exceeds the bound.
    fn closure_after(&mut self, c: CellIndex, g: Steps) -> Option<Steps> {
        if g.plus(self.to_target[c]).len() > self.upper {
            return None;
        }
        self.closure(c)
    }
}

/// How a bounded round ended.
enum Round {
    Found(Vec<CellIndex>),
    /// No walk within the bound.
    Exhausted,
    /// The budget ran out: a lower bound and the best walk within the bound found so far.
    OutOfBudget(f64, Option<Vec<CellIndex>>),
}

/// The cells of node `id`'s walk, S first.
fn walk_cells(nodes: &[Node], id: u32) -> Vec<CellIndex> {
    let mut cells = Vec::new();
    let mut at = id;
    while at != NONE {
        cells.push(nodes[at as usize].cell as CellIndex);
        at = nodes[at as usize].parent;
    }
    cells.reverse();
    cells
}

//! G, the future of a state (c, V) for the walks within its bound R (see the module above):
//! what they can stand on, which fallbacks they can take, and so the state's key.
//!
//! G is the least graph on cells with c in it and, from every cell u ≠ T of G, (rule 2) an
//! edge to each guided neighbour not in V that lies in the bound's ellipse
//! (octile(c, v) + dist(v, T) ≤ R, dist the map's distance to T), and (rule 3) once u's
//! fallback is open — its unvisited guided neighbours U_u exclude T and all lie in G, in
//! u's strongly connected component — an edge to every neighbour not in V in the ellipse.
//!
//! Every walk within the bound follows G's edges and stands at an open cell whenever all of
//! that cell's U_u is visited; by induction on its steps. Its cells lie in the ellipse (it
//! walked at least octile(c, v) to v and still needs dist(v, T)). A guided step is a rule-2
//! edge. A fallback step at u comes after every g of U_u was visited: each is an earlier
//! cell of the walk (so in G, and not T, where walks end), from which it went on to u along
//! G's edges, so g and u are strongly connected and rule 3 opened u.
//!
//! [`Space::filter`] then keeps what a walk within the bound can use given the lower bound's
//! labels (a step from u is taken at least AT(u), or FALLBACK(u), into the walk), which the
//! same induction shows. With no bound (R = ∞) G is the future of every walk.

use super::bound::{AT, FALLBACK};
use super::{Space, Steps};
use crate::grid::CellIndex;

impl Space<'_> {
    fn add(&mut self, u: CellIndex) {
        self.in_graph.set(u);
        self.cells.push(u);
        self.queue.push(u);
        self.free[u] = self.unvisited(u, self.nb.mask(u));
        self.reach[u] = self.free[u];
        if self.limit.is_finite() {
            // Only cells a walk of at most `limit` more can stand on (octile from c, the
            // map's distance to T) are ever entered.
            let mut bits = self.free[u];
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let v = self.nb.neighbour(u, d);
                if self.octile(self.origin, v).plus(self.to_target[v]).len() > self.limit {
                    self.reach[u] &= !(1 << d);
                }
            }
        }
        // Rule 3 with no unvisited guided neighbour at all: the fallback is open now.
        if u != self.target && self.free[u] & self.guided[u] == 0 {
            self.fallback.set(u);
        }
    }

    /// Whether G has the edge from `x` (a cell of G) in direction `d`.
    #[inline]
    fn has_edge(&self, x: CellIndex, d: usize) -> bool {
        self.edges(x) & (1 << d) != 0
    }

    /// Adds the targets of `u`'s edges to G, and joins `u` with every target that has an
    /// edge back (a two-cycle: the pair is strongly connected).
    fn process(&mut self, u: CellIndex) {
        let mut bits = self.edges(u);
        while bits != 0 {
            let d = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let v = self.nb.neighbour(u, d);
            if !self.in_graph.has(v) {
                self.add(v);
            } else if self.has_edge(v, (d + 4) & 7) && self.join(u, v) {
                // Rule 3 may now hold at u, v and the cells they are guided neighbours of.
                for w in [u, v] {
                    self.checks.push(w);
                    let mut around = self.nb.mask(w);
                    while around != 0 {
                        let e = around.trailing_zeros() as usize;
                        around &= around - 1;
                        let x = self.nb.neighbour(w, e);
                        if self.guided[x] & (1 << ((e + 4) & 7)) != 0 && self.in_graph.has(x) {
                            self.checks.push(x);
                        }
                    }
                }
            }
        }
    }

    /// Opens the fallback of `u` (rule 3) and queues its new edges.
    fn open_fallback(&mut self, u: CellIndex) {
        self.fallback.set(u);
        self.queue.push(u);
    }

    /// Processes queued cells and rule-3 checks (against the joined sets) until none is left.
    fn drain(&mut self) {
        loop {
            if let Some(u) = self.queue.pop() {
                self.process(u);
            } else if let Some(x) = self.checks.pop() {
                if self.in_graph.has(x)
                    && x != self.target
                    && !self.fallback.has(x)
                    && self.fallback_opens(x, |s, g, x| s.find(g) == s.find(x))
                {
                    self.open_fallback(x);
                }
            } else {
                break;
            }
        }
    }

    /// G of the module comment for the state (c, `self.visited`), filtered when bounded.
    /// Returns the state's lower bound, or `None` when no walk within the bound reaches T;
    /// fills `self.key` with the state's key (c, then the visited cells G observes).
    ///
    /// Two-cycles found while G grows are joined in a union–find (a set of it is always
    /// strongly connected), which opens most fallbacks at once (along a wall, one after
    /// the other); Tarjan's components over the whole of G then find those that need a
    /// longer cycle, until none opens.
    pub(super) fn closure(&mut self, c: CellIndex) -> Option<Steps> {
        let r = self.upper - self.from_start[c];
        if r < 0.0 {
            return None;
        }
        self.origin = c;
        self.limit = r;
        self.in_graph.clear();
        self.fallback.clear();
        self.joined.clear();
        self.cells.clear();
        self.checks.clear();
        self.add(c);
        loop {
            self.drain();
            self.components();
            self.newly.clear();
            for i in 0..self.cells.len() {
                let u = self.cells[i];
                if u != self.target
                    && !self.fallback.has(u)
                    && self.fallback_opens(u, |s, g, u| s.component[g] == s.component[u])
                {
                    self.newly.push(u);
                }
            }
            if self.newly.is_empty() {
                break;
            }
            for i in 0..self.newly.len() {
                self.open_fallback(self.newly[i]);
            }
        }
        if !self.in_graph.has(self.target) {
            return None;
        }
        let h = self.lower_bound(c, r)?;
        let restricted = r.is_finite();
        if restricted {
            self.filter(c, r);
        }
        self.key.clear();
        self.key.push(c as u32);
        for i in 0..self.cells.len() {
            let u = self.cells[i];
            let observed = if !restricted {
                self.observed(u)
            } else if !self.kept.has(u) || u == self.target {
                0
            } else if self.kept_open.has(u) {
                self.nb.mask(u)
            } else {
                self.guided[u]
            };
            // The visited neighbours among the observed ones.
            let mut bits = observed & !self.free[u];
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                self.key.push(self.nb.neighbour(u, d) as u32);
            }
        }
        self.key[1..].sort_unstable();
        self.key.dedup();
        Some(h)
    }

    /// Rule 3 at `u`: every unvisited guided neighbour g is not T and `same(g, u)` (g
    /// reaches u).
    fn fallback_opens(
        &mut self,
        u: CellIndex,
        same: impl Fn(&mut Self, CellIndex, CellIndex) -> bool,
    ) -> bool {
        let mut bits = self.free[u] & self.guided[u];
        while bits != 0 {
            let d = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let g = self.nb.neighbour(u, d);
            if g == self.target || !self.in_graph.has(g) || !same(self, g, u) {
                return false;
            }
        }
        true
    }

    /// The representative of `u`'s joined set (with path halving).
    fn find(&mut self, mut u: CellIndex) -> CellIndex {
        while self.joined.has(u) {
            let up = self.link[u] as CellIndex;
            if self.joined.has(up) {
                self.link[u] = self.link[up];
            }
            u = up;
        }
        u
    }

    /// Joins the sets of `a` and `b`; false when they were one already.
    fn join(&mut self, a: CellIndex, b: CellIndex) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        self.joined.set(ra);
        self.link[ra] = rb as u32;
        true
    }

    /// Tarjan's strongly connected components of G (iterative), into `self.component`.
    fn components(&mut self) {
        self.numbered.clear();
        self.on_stack.clear();
        let mut counter = 0u32;
        for i in 0..self.cells.len() {
            let root = self.cells[i];
            if self.numbered.has(root) {
                continue;
            }
            self.open(root, &mut counter);
            while let Some(&mut (u, ref mut rest)) = self.calls.last_mut() {
                if *rest != 0 {
                    let d = rest.trailing_zeros() as usize;
                    *rest &= *rest - 1;
                    let v = self.nb.neighbour(u, d);
                    if !self.numbered.has(v) {
                        self.open(v, &mut counter);
                    } else if self.on_stack.has(v) {
                        self.low[u] = self.low[u].min(self.number[v]);
                    }
                    continue;
                }
                self.calls.pop();
                if self.low[u] == self.number[u] {
                    while let Some(w) = self.scc_stack.pop() {
                        self.on_stack.unset(w);
                        self.component[w] = u as u32;
                        if w == u {
                            break;
                        }
                    }
                }
                if let Some(&(p, _)) = self.calls.last() {
                    self.low[p] = self.low[p].min(self.low[u]);
                }
            }
        }
    }

    fn open(&mut self, u: CellIndex, counter: &mut u32) {
        self.numbered.set(u);
        self.on_stack.set(u);
        self.number[u] = *counter;
        self.low[u] = *counter;
        *counter += 1;
        self.scc_stack.push(u);
        let edges = self.edges(u);
        self.calls.push((u, edges));
    }

    /// Keeps of G only what a walk of at most `r` more can use: a guided edge u → v when
    /// AT(u) + d(u,v) + dist(v,T) ≤ r, u's fallback when FALLBACK(u) + dist(u,T) ≤ r and its
    /// other edges when FALLBACK(u) + d(u,v) + dist(v,T) ≤ r, and the cells reachable along
    /// those from c. Into `kept`/`kept_open`.
    fn filter(&mut self, c: CellIndex, r: f64) {
        self.kept.clear();
        self.kept_open.clear();
        self.queue.clear();
        self.kept.set(c);
        self.queue.push(c);
        while let Some(u) = self.queue.pop() {
            if u == self.target {
                continue;
            }
            let at = self.label(AT, u);
            let fb = self.label(FALLBACK, u);
            let open = self.fallback.has(u) && fb.plus(self.to_target[u]).len() <= r;
            if open {
                self.kept_open.set(u);
            }
            let mut bits = self.edges(u);
            while bits != 0 {
                let d = bits.trailing_zeros() as usize;
                bits &= bits - 1;
                let v = self.nb.neighbour(u, d);
                let from = if self.guided[u] & (1 << d) != 0 {
                    at
                } else if open {
                    fb
                } else {
                    continue;
                };
                if from.step(d).plus(self.to_target[v]).len() <= r && !self.kept.has(v) {
                    self.kept.set(v);
                    self.queue.push(v);
                }
            }
        }
    }
}

//! Heuristic information η (Eq. 3) and the adaptive heuristic η' (Eq. 6–8), precomputed per
//! cell: for a candidate j, η' depends only on j and on whether the step turns (and η = 1/d_jT
//! of `eta_distance = target` on j alone), so the engine keeps two tables of η^β and never
//! calls `powf` inside an ant's walk. On a large
//! map the table is filled as the ants first read each cell (they see a few thousand of a
//! 512×512 map's 262,144 cells), with the same operations, so the values are the same.

use super::lazy_cells::{EAGER_CELLS, LazyCells};
use super::params::{EtaDistance, Params, StartDistance, Strategies};
use crate::grid::{CellIndex, Grid, Pos, euclidean};

/// x^e, exact and fast for the common integer exponents.
#[inline]
pub fn pow(x: f64, e: f64) -> f64 {
    if e == 1.0 {
        x
    } else if e == 0.0 {
        1.0
    } else if e.fract() == 0.0 && e.abs() <= 64.0 {
        x.powi(e as i32)
    } else {
        x.powf(e)
    }
}

/// η = 1/d_ij of Eq. 3 read with d the step (`eta_distance = step`): 1 for an orthogonal
/// step, 1/√2 (the correctly rounded constant, not 1 / `SQRT_2`, which is one unit of the
/// last place lower) for a diagonal one.
pub fn step_eta(diagonal: bool) -> f64 {
    if diagonal {
        std::f64::consts::FRAC_1_SQRT_2
    } else {
        1.0
    }
}

/// η at T itself under `eta_distance = target`, where d_jT = 0 and 1/d_jT has no value. The
/// classic MATLAB grid-ACO demo that this reading comes from (SPEC 3) sets η = 100 at the
/// target, and so does antlab: finite, so that a roulette over it stays a proportional draw
/// (an infinite weight would make the wheel's total infinite, and τ = 0 would give 0·∞ =
/// NaN), and a hundred times the η of any other cell (every other cell has d_jT ≥ 1, so η ≤
/// 1), so that an ant beside T steps onto it all but surely for the paper's β = 7 and with
/// high odds for any β ≥ 1 — as an ant that sees its target should.
pub const ETA_AT_TARGET: f64 = 100.0;

/// η = 1/d_jT of Eq. 3 read with d the distance from candidate j to T (`eta_distance =
/// target`); [`ETA_AT_TARGET`] at T.
pub fn target_eta(d_jt: f64) -> f64 {
    if d_jt == 0.0 {
        ETA_AT_TARGET
    } else {
        1.0 / d_jt
    }
}

/// H of Eq. 7: `w_hmax − (w_hmax − w_hmin)·exp(−k·d_jT / d_ST)`; G = 1 − H.
pub fn weight_h(p: &Params, d_jt: f64, d_st: f64) -> f64 {
    p.w_hmax - (p.w_hmax - p.w_hmin) * (-p.k * d_jt / d_st).exp()
}

/// η' of Eq. 6 (with G + H = 1): `1 / (G·d_Sj + a·c + H·d_jT)`.
pub fn adaptive_eta(p: &Params, d_sj: f64, d_jt: f64, d_st: f64, turn: bool) -> f64 {
    adaptive_eta_with_h(p, d_sj, d_jt, weight_h(p, d_jt, d_st), turn)
}

/// Eq. 6 with H of Eq. 7 already known (it depends on j only, not on the turn).
fn adaptive_eta_with_h(p: &Params, d_sj: f64, d_jt: f64, h: f64, turn: bool) -> f64 {
    let g = 1.0 - h;
    let c = if turn { 1.0 } else { 0.0 };
    1.0 / (g * d_sj + p.a * c + h * d_jt)
}

/// Per-cell tables of η^β for one (params, strategies, start, target).
#[derive(Clone, Debug)]
pub struct Heuristic {
    mode: Mode,
}

#[derive(Clone, Debug)]
enum Mode {
    /// Eq. 3: η = 1/d_ij, so η^β is 1 for an orthogonal and (1/√2)^β for a diagonal step.
    Distance { diagonal_beta: f64 },
    /// η^β per cell, for a straight (index 2j) and for a turning step (2j + 1), interleaved
    /// so one move reads one cache line per candidate: Eq. 6 with d_Sj Euclidean, or Eq. 3
    /// with d_jT (the two entries then equal).
    Table { table: Vec<f64> },
    /// The same table, filled on first read (large maps).
    TableLazy(LazyEtas),
    /// Eq. 6 with d_Sj = distance travelled: G, H and H·d_jT per cell; the rest per step.
    Travelled {
        g: Vec<f64>,
        h_djt: Vec<f64>,
        a: f64,
        beta: f64,
    },
    /// G and H·d_jT per cell (entries 2j and 2j + 1), filled on first read (large maps).
    TravelledLazy {
        table: LazyCells<2>,
        inputs: TravelledInputs,
    },
}

/// How a move computes η^β, chosen once per move (or per ant) rather than per candidate.
#[derive(Clone, Copy)]
pub enum Eta<'a> {
    /// Eq. 3: (1/√2)^β for a diagonal step, 1 for an orthogonal one.
    Distance(f64),
    /// A per-cell table (Eq. 6 with d_Sj Euclidean, or Eq. 3 with d_jT): η^β at `2j`
    /// (straight) and `2j + 1` (turning).
    Table(&'a [f64]),
    /// Eq. 6 with the distance travelled, or the table filled on first read (see
    /// [`Heuristic::lazy_table`]): [`Heuristic::eta_beta`] per step.
    Travelled(&'a Heuristic),
}

impl Heuristic {
    /// The form of η^β the ants' moves read.
    #[inline]
    pub fn eta(&self) -> Eta<'_> {
        match &self.mode {
            Mode::Distance { diagonal_beta } => Eta::Distance(*diagonal_beta),
            Mode::Table { table } => Eta::Table(table),
            Mode::TableLazy(_) | Mode::Travelled { .. } | Mode::TravelledLazy { .. } => {
                Eta::Travelled(self)
            }
        }
    }

    /// The η^β table filled on first read, on a large map (the walk
    /// reads it through its own path, so that the others compile as they did).
    #[inline]
    pub fn lazy_table(&self) -> Option<&LazyEtas> {
        match &self.mode {
            Mode::TableLazy(lazy) => Some(lazy),
            _ => None,
        }
    }

    pub fn new(grid: &Grid, start: Pos, target: Pos, p: &Params, s: &Strategies) -> Self {
        Heuristic::build(grid, start, target, p, s, EAGER_CELLS)
    }

    /// [`Heuristic::new`], with the table filled at set-up on maps of at most
    /// `eager_cells` cells and on first read on larger ones.
    pub(super) fn build(
        grid: &Grid,
        start: Pos,
        target: Pos,
        p: &Params,
        s: &Strategies,
        eager_cells: usize,
    ) -> Self {
        let d_st = euclidean(start, target);
        let table = |form: TableForm| {
            let inputs = EtaInputs {
                blocked: grid.blocked().to_vec(),
                cols: grid.cols(),
                start,
                target,
                d_st,
                params: p.clone(),
                form,
            };
            if grid.len() <= eager_cells {
                Mode::Table {
                    table: (0..grid.len()).flat_map(|j| inputs.etas(j)).collect(),
                }
            } else {
                Mode::TableLazy(LazyEtas::new(inputs))
            }
        };
        let mode = if !s.adaptive_heuristic || d_st == 0.0 {
            match s.eta_distance {
                EtaDistance::Step => Mode::Distance {
                    diagonal_beta: pow(step_eta(true), p.beta),
                },
                EtaDistance::Target => table(TableForm::Target),
            }
        } else {
            match s.start_distance {
                StartDistance::Euclidean => table(TableForm::Adaptive),
                StartDistance::Travelled => {
                    let inputs = TravelledInputs {
                        cols: grid.cols(),
                        target,
                        d_st,
                        params: p.clone(),
                    };
                    if grid.len() <= eager_cells {
                        let terms: Vec<[f64; 2]> =
                            (0..grid.len()).map(|j| inputs.terms(j)).collect();
                        Mode::Travelled {
                            g: terms.iter().map(|t| t[0]).collect(),
                            h_djt: terms.iter().map(|t| t[1]).collect(),
                            a: p.a,
                            beta: p.beta,
                        }
                    } else {
                        Mode::TravelledLazy {
                            table: LazyCells::new(grid.len()),
                            inputs,
                        }
                    }
                }
            }
        };
        Heuristic { mode }
    }

    /// Completes a table filled on first read and reads it from then on as the tables
    /// computed at set-up (the same values; the walks read them without a test per entry):
    /// worth it once the ants are reading most of the map.
    pub fn fill_all(&mut self) {
        let placeholder = Mode::Distance { diagonal_beta: 1.0 };
        self.mode = match std::mem::replace(&mut self.mode, placeholder) {
            Mode::TableLazy(lazy) => {
                let cells = 0..lazy.inputs.blocked.len();
                Mode::Table {
                    table: cells
                        .flat_map(|j| [false, true].map(|turn| lazy.get(j, turn)))
                        .collect(),
                }
            }
            Mode::TravelledLazy { table, inputs } => {
                let terms = |j| inputs.terms(j);
                let cells = 0..table.len();
                Mode::Travelled {
                    g: cells.clone().map(|j| table.get(j, 0, terms)).collect(),
                    h_djt: cells.map(|j| table.get(j, 1, terms)).collect(),
                    a: inputs.params.a,
                    beta: inputs.params.beta,
                }
            }
            eager => eager,
        };
    }

    /// η(i, j)^β for the step into `j` in a diagonal or orthogonal direction, turning or
    /// not, after travelling `travelled` (the length up to and including this step).
    #[inline(always)]
    pub fn eta_beta(&self, j: CellIndex, diagonal: bool, turn: bool, travelled: f64) -> f64 {
        match &self.mode {
            Mode::Distance { diagonal_beta } => {
                if diagonal {
                    *diagonal_beta
                } else {
                    1.0
                }
            }
            Mode::Table { table } => table[2 * j + turn as usize],
            Mode::TableLazy(lazy) => lazy.get(j, turn),
            Mode::Travelled { g, h_djt, a, beta } => {
                travelled_eta_beta(g[j], h_djt[j], *a, *beta, turn, travelled)
            }
            Mode::TravelledLazy { table, inputs } => {
                let terms = |j| inputs.terms(j);
                let (g, h_djt) = (table.get(j, 0, terms), table.get(j, 1, terms));
                let p = &inputs.params;
                travelled_eta_beta(g, h_djt, p.a, p.beta, turn, travelled)
            }
        }
    }
}

/// Eq. 6 with d_Sj = `travelled` from G and H·d_jT of the cell entered.
#[inline(always)]
fn travelled_eta_beta(g: f64, h_djt: f64, a: f64, beta: f64, turn: bool, travelled: f64) -> f64 {
    let c = if turn { a } else { 0.0 };
    pow(1.0 / (g * travelled + c + h_djt), beta)
}

/// What G and H·d_jT of a cell (Eq. 6–7, d_Sj the distance travelled) are computed from.
#[derive(Clone, Debug)]
struct TravelledInputs {
    cols: usize,
    target: Pos,
    d_st: f64,
    params: Params,
}

impl TravelledInputs {
    /// [G, H·d_jT] of cell `j` (every cell, free or not).
    fn terms(&self, j: CellIndex) -> [f64; 2] {
        let pj = Pos::of_index(j, self.cols);
        let d_jt = euclidean(pj, self.target);
        let h = weight_h(&self.params, d_jt, self.d_st);
        [1.0 - h, h * d_jt]
    }
}

/// Which η a per-cell table ([`Mode::Table`]) holds.
#[derive(Clone, Copy, Debug)]
enum TableForm {
    /// η' of Eq. 6 with d_Sj Euclidean.
    Adaptive,
    /// η = 1/d_jT (Eq. 3 with `eta_distance = target`), the same straight or turning.
    Target,
}

/// What η^β of a cell in a [`Mode::Table`] is computed from.
#[derive(Clone, Debug)]
struct EtaInputs {
    blocked: Vec<bool>,
    cols: usize,
    start: Pos,
    target: Pos,
    d_st: f64,
    params: Params,
    form: TableForm,
}

impl EtaInputs {
    /// η^β into `j`, straight and turning: per cell the distances and H once; no move
    /// enters an obstacle, so its entries are 0.
    fn etas(&self, j: CellIndex) -> [f64; 2] {
        if self.blocked[j] {
            return [0.0; 2];
        }
        let (p, start, target) = (&self.params, self.start, self.target);
        let pj = Pos::of_index(j, self.cols);
        let d_jt = euclidean(pj, target);
        match self.form {
            TableForm::Adaptive => {
                let d_sj = euclidean(start, pj);
                let h = weight_h(p, d_jt, self.d_st);
                let eta = |turn| pow(adaptive_eta_with_h(p, d_sj, d_jt, h, turn), p.beta);
                [eta(false), eta(true)]
            }
            TableForm::Target => [pow(target_eta(d_jt), p.beta); 2],
        }
    }
}

/// The η^β table of [`Mode::Table`], filled cell by cell as it is read.
#[derive(Clone, Debug)]
pub struct LazyEtas {
    table: LazyCells<2>,
    inputs: EtaInputs,
}

impl LazyEtas {
    fn new(inputs: EtaInputs) -> Self {
        LazyEtas {
            table: LazyCells::new(inputs.blocked.len()),
            inputs,
        }
    }

    /// η^β into `j`, turning or not: the table's entry `2j + turn` of [`Mode::Table`].
    #[inline(always)]
    pub fn get(&self, j: CellIndex, turn: bool) -> f64 {
        self.table.get(j, turn as usize, |j| self.inputs.etas(j))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::params::{EtaDistance, Variant};

    const EPS: f64 = 1e-12;

    #[test]
    fn eq7_h_at_hand_computed_cells() {
        let p = Params::default(); // w_hmax 0.9, w_hmin 0.2, k 1
        let d_st = 19.0 * std::f64::consts::SQRT_2; // 20×20, S (0,0), T (19,19)
        // At T: d_jT = 0 → H = w_hmin.
        assert!((weight_h(&p, 0.0, d_st) - 0.2).abs() < EPS);
        // At S: d_jT = d_ST → H = 0.9 − 0.7·e^−1 = 0.642484...
        assert!((weight_h(&p, d_st, d_st) - (0.9 - 0.7 * (-1.0f64).exp())).abs() < EPS);
        assert!((weight_h(&p, d_st, d_st) - 0.642_484_3).abs() < 1e-7);
    }

    #[test]
    fn eq6_eta_at_hand_computed_cells() {
        let p = Params::default();
        let (s, t) = (Pos::new(0, 0), Pos::new(19, 19));
        let d_st = euclidean(s, t);
        // j = (0,1): d_Sj = 1, d_jT = √(19² + 18²) = √685.
        let d_jt = 685f64.sqrt();
        let h = 0.9 - 0.7 * (-d_jt / d_st).exp();
        let expect = 1.0 / ((1.0 - h) * 1.0 + h * d_jt);
        assert!((adaptive_eta(&p, 1.0, d_jt, d_st, false) - expect).abs() < EPS);
        // Hand value: d_jT = 26.1725, d_ST = 26.8701, H = 0.9 − 0.7·e^(−0.974036) = 0.635712,
        // η' = 1 / (0.364288 + 0.635712·26.1725) = 0.0588150.
        assert!((h - 0.635_712).abs() < 1e-6, "{h}");
        assert!((expect - 0.058_815_0).abs() < 1e-7, "{expect}");
        // A turn adds a = 1 to the denominator.
        let turned = 1.0 / ((1.0 - h) + 1.0 + h * d_jt);
        assert!((adaptive_eta(&p, 1.0, d_jt, d_st, true) - turned).abs() < EPS);
        // At T itself: H = w_hmin, η' = 1 / (0.8·d_ST).
        assert!((adaptive_eta(&p, d_st, 0.0, d_st, false) - 1.0 / (0.8 * d_st)).abs() < EPS);
    }

    #[test]
    fn tables_hold_eta_to_the_beta() {
        let g = Grid::new(20, 20);
        let (s, t) = (Pos::new(0, 0), Pos::new(19, 19));
        let p = Params::default();
        let st = Variant::Aco2.strategies();
        let heur = Heuristic::new(&g, s, t, &p, &st);
        let j = g.index(Pos::new(0, 1));
        let d_st = euclidean(s, t);
        let e = adaptive_eta(&p, 1.0, 685f64.sqrt(), d_st, false);
        assert!((heur.eta_beta(j, false, false, 1.0) / e.powi(7) - 1.0).abs() < 1e-12);
        let e_turn = adaptive_eta(&p, 1.0, 685f64.sqrt(), d_st, true);
        assert!((heur.eta_beta(j, false, true, 1.0) / e_turn.powi(7) - 1.0).abs() < 1e-12);
        // Plain ACO: η = 1/d_ij.
        let plain = Heuristic::new(&g, s, t, &p, &Variant::Aco.strategies());
        assert_eq!(plain.eta_beta(j, false, true, 1.0), 1.0);
        assert!((plain.eta_beta(j, true, false, 1.0) - 0.5f64.powf(3.5)).abs() < EPS);
    }

    /// `eta_distance = target`: η = 1/d_jT, computed here by hand, the same for a diagonal or
    /// orthogonal, turning or straight step, ETA_AT_TARGET at T, 0 into an obstacle; and the
    /// reading is ignored when η' replaces η.
    #[test]
    fn target_distance_reads_eta_as_one_over_the_distance_to_t() {
        let mut g = Grid::new(20, 20);
        g.set_blocked(Pos::new(5, 5), true);
        let (s, t) = (Pos::new(0, 0), Pos::new(19, 19));
        let p = Params::default();
        let mut st = Variant::Aco.strategies();
        st.eta_distance = EtaDistance::Target;
        assert_eq!(st.eta_reading(), Some(EtaDistance::Target));
        let heur = Heuristic::new(&g, s, t, &p, &st);
        // (0, 1): d_jT = √(19² + 18²) = √685 = 26.1725…; (18, 18): √2; (19, 18): 1.
        for (cell, d) in [
            ((0, 1), 685f64.sqrt()),
            ((18, 18), 2f64.sqrt()),
            ((19, 18), 1.0),
        ] {
            let j = g.index(Pos::new(cell.0, cell.1));
            let want = (1.0 / d).powi(7);
            for (diagonal, turn, travelled) in [(false, false, 1.0), (true, true, 9.5)] {
                let got = heur.eta_beta(j, diagonal, turn, travelled);
                assert!(
                    (got / want - 1.0).abs() < 1e-12,
                    "{cell:?}: {got} against {want}"
                );
            }
        }
        let at_t = heur.eta_beta(g.index(t), true, false, 0.0);
        assert!((at_t / ETA_AT_TARGET.powi(7) - 1.0).abs() < 1e-12, "{at_t}");
        assert_eq!(
            heur.eta_beta(g.index(Pos::new(5, 5)), false, false, 0.0),
            0.0
        );
        // With η' on, the reading changes nothing.
        let mut on = Variant::Aco2.strategies();
        assert_eq!(on.eta_reading(), None);
        let step = Heuristic::new(&g, s, t, &p, &on);
        on.eta_distance = EtaDistance::Target;
        let target = Heuristic::new(&g, s, t, &p, &on);
        for j in 0..g.len() {
            let (a, b) = (
                step.eta_beta(j, false, true, 2.0),
                target.eta_beta(j, false, true, 2.0),
            );
            assert_eq!(a.to_bits(), b.to_bits(), "cell {j}");
        }
    }

    #[test]
    fn travelled_start_distance_uses_path_length() {
        let g = Grid::new(5, 5);
        let (s, t) = (Pos::new(0, 0), Pos::new(4, 4));
        let p = Params::default();
        let mut st = Variant::Aco2.strategies();
        st.start_distance = StartDistance::Travelled;
        let heur = Heuristic::new(&g, s, t, &p, &st);
        let j = g.index(Pos::new(0, 2));
        let d_jt = euclidean(Pos::new(0, 2), t);
        let want = adaptive_eta(&p, 3.0, d_jt, euclidean(s, t), false).powi(7);
        assert!((heur.eta_beta(j, false, false, 3.0) / want - 1.0).abs() < 1e-12);
    }

    /// The table filled on first read holds, bit for bit, what the table computed at set-up
    /// holds, for the cells read before and for those never read, straight and turning, for
    /// η' and for η = 1/d_jT.
    #[test]
    fn lazy_table_equals_the_eager_one() {
        let mut g = Grid::new(37, 41);
        for i in (0..g.len()).filter(|i| (i * 7919) % 11 < 2) {
            g.set_blocked(g.pos(i), true);
        }
        let (s, t) = (Pos::new(3, 2), Pos::new(30, 35));
        g.set_blocked(s, false);
        g.set_blocked(t, false);
        let mut target = Variant::Aco1.strategies();
        target.eta_distance = EtaDistance::Target;
        for (beta, a, st) in [
            (7.0, 1.0, Variant::Aco2.strategies()),
            (2.5, 0.3, Variant::Aco2.strategies()),
            (7.0, 1.0, target.clone()),
            (1.5, 1.0, target),
        ] {
            let p = Params {
                beta,
                a,
                ..Params::default()
            };
            let eager = Heuristic::build(&g, s, t, &p, &st, usize::MAX);
            let lazy = Heuristic::build(&g, s, t, &p, &st, 0);
            assert!(matches!(eager.eta(), Eta::Table(_)));
            let table = lazy
                .lazy_table()
                .expect("a map above eager_cells gets the lazy table");
            // Some cells read first (in a scattered order), then every cell.
            let early: Vec<CellIndex> = (0..200).map(|k| (k * 613) % g.len()).collect();
            for &j in early.iter().chain(&(0..g.len()).collect::<Vec<_>>()) {
                for turn in [false, true] {
                    let want = eager.eta_beta(j, false, turn, 0.0);
                    assert_eq!(table.get(j, turn).to_bits(), want.to_bits(), "cell {j}");
                    let got = lazy.eta_beta(j, true, turn, 0.0);
                    assert_eq!(got.to_bits(), want.to_bits(), "cell {j}");
                }
            }
            // A clone keeps what has been filled and reads the same.
            let copy = lazy.clone();
            for j in 0..g.len() {
                let (x, y) = (
                    copy.eta_beta(j, false, true, 0.0),
                    eager.eta_beta(j, false, true, 0.0),
                );
                assert_eq!(x.to_bits(), y.to_bits());
            }
            // Completed after a few reads, it is the eager table.
            let mut filled = Heuristic::build(&g, s, t, &p, &st, 0);
            for &j in &early {
                filled.eta_beta(j, false, true, 0.0);
            }
            filled.fill_all();
            match (filled.eta(), eager.eta()) {
                (Eta::Table(a), Eta::Table(b)) => assert!(
                    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()) && a.len() == b.len()
                ),
                _ => panic!("fill_all leaves the adaptive table filled on first read"),
            }
        }
    }

    /// With d_Sj the distance travelled, the G and H·d_jT filled on first read give η^β bit
    /// for bit as the tables computed at set-up, for every cell, turning or not.
    #[test]
    fn lazy_travelled_terms_equal_the_eager_ones() {
        let g = Grid::new(23, 31);
        let (s, t) = (Pos::new(20, 2), Pos::new(1, 29));
        let mut st = Variant::Aco2.strategies();
        st.start_distance = StartDistance::Travelled;
        let p = Params {
            beta: 3.5,
            ..Params::default()
        };
        let eager = Heuristic::build(&g, s, t, &p, &st, usize::MAX);
        let lazy = Heuristic::build(&g, s, t, &p, &st, 0);
        assert!(matches!(lazy.mode, Mode::TravelledLazy { .. }));
        // Completed after a few reads: the eager tables.
        let mut filled = Heuristic::build(&g, s, t, &p, &st, 0);
        for j in (0..50).map(|k| (k * 389) % g.len()) {
            filled.eta_beta(j, false, true, 2.0);
        }
        filled.fill_all();
        match (&filled.mode, &eager.mode) {
            (
                Mode::Travelled {
                    g: g1, h_djt: h1, ..
                },
                Mode::Travelled {
                    g: g2, h_djt: h2, ..
                },
            ) => {
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!((bits(g1), bits(h1)), (bits(g2), bits(h2)));
            }
            _ => panic!("fill_all leaves the travelled terms filled on first read"),
        }
        // Scattered cells first, then every cell twice (computed, then stored).
        let early = (0..100).map(|k| (k * 389) % g.len());
        let cells: Vec<CellIndex> = early.chain(0..g.len()).chain(0..g.len()).collect();
        for (k, &j) in cells.iter().enumerate() {
            let travelled = 1.0 + (k % 17) as f64 * 0.75;
            for turn in [false, true] {
                let (x, y) = (
                    lazy.eta_beta(j, k % 2 == 0, turn, travelled),
                    eager.eta_beta(j, k % 2 == 0, turn, travelled),
                );
                assert_eq!(x.to_bits(), y.to_bits(), "cell {j} turn {turn}");
            }
        }
    }

    #[test]
    fn pow_special_cases() {
        assert_eq!(pow(0.3, 1.0), 0.3);
        assert_eq!(pow(0.3, 0.0), 1.0);
        assert_eq!(pow(2.0, 7.0), 128.0);
        assert!((pow(2.0, 1.1) - 2f64.powf(1.1)).abs() < EPS);
    }
}

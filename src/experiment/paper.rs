//! The paper's published numbers (section 4's Tables 2, 4 and 6–9), which shipped maps are
//! drawn in the style of which table's environment, and the checks that show where a
//! published number cannot be right: a best length no grid path has, a mean ± std that no
//! set of whole-number iterations gives, a planner shorter than an optimal one.
//!
//! The values are transcribed from `seed/msaaco-paper.md`. The paper publishes its maps
//! as figures only, so antlab's maps are drawings in the style of them: a value here and
//! antlab's on a shipped map are two experiments side by side, never one replicated.

use super::Problem;
use crate::grid::{Map, MapFormat};
use crate::search::Algo;

/// What a row of a paper table is in antlab.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Counterpart {
    /// A shipped preset of that name (a Table 1 variant).
    Preset(&'static str),
    /// A baseline planner.
    Baseline(Algo),
    /// Not implemented (the paper's other ACO variants and cited algorithms).
    Missing,
}

/// One row of a paper table; `None` where the paper prints "–".
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperRow {
    /// As the paper names it.
    pub name: &'static str,
    pub antlab: Counterpart,
    pub best: Option<f64>,
    pub mean: Option<f64>,
    pub std: Option<f64>,
    /// Turns of the optimal (best) path.
    pub turns: Option<usize>,
    pub conv_best: Option<f64>,
    pub conv_mean: Option<f64>,
    pub conv_std: Option<f64>,
}

/// One of the paper's result tables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperTable {
    pub id: &'static str,
    pub section: &'static str,
    /// The environment, as the paper describes it.
    pub environment: &'static str,
    /// Independent runs per algorithm.
    pub runs: usize,
    /// The shipped preset holding the table's parameters (M, K, α, β, ρ, Q …).
    pub params_preset: &'static str,
    /// How the parameters are named in the paper.
    pub params_source: &'static str,
    /// Decimals the table prints lengths with (the tolerance of the checks).
    pub length_decimals: usize,
    /// Decimals of the mean convergence column.
    pub conv_decimals: usize,
    pub rows: &'static [PaperRow],
    /// Where the paper's text and the table disagree.
    pub notes: &'static [&'static str],
}

impl PaperTable {
    pub fn row(&self, counterpart: Counterpart) -> Option<&PaperRow> {
        self.rows.iter().find(|r| r.antlab == counterpart)
    }
}

const fn row(
    name: &'static str,
    antlab: Counterpart,
    length: [Option<f64>; 3],
    conv: [Option<f64>; 3],
    turns: usize,
) -> PaperRow {
    PaperRow {
        name,
        antlab,
        best: length[0],
        mean: length[1],
        std: length[2],
        turns: Some(turns),
        conv_best: conv[0],
        conv_mean: conv[1],
        conv_std: conv[2],
    }
}

use Counterpart::{Baseline, Missing, Preset};
const NONE: [Option<f64>; 3] = [None, None, None];

/// Section 4.1's ablation of the four strategies (Table 1's variants).
pub const TABLE_2: PaperTable = PaperTable {
    id: "Table 2",
    section: "4.1",
    environment: "the 20×20 map of Fig. 14",
    runs: 10,
    params_preset: "msaaco",
    params_source: "section 3.6 (M = 50, K = 100, α = 1, β = 7, ρ = 0.2, Q = 1)",
    length_decimals: 4,
    conv_decimals: 0,
    rows: &[
        row(
            "ACO",
            Preset("aco"),
            [Some(34.0416), Some(34.6274), None],
            [None, Some(74.0), None],
            11,
        ),
        row(
            "ACO1",
            Preset("aco1"),
            [Some(32.3248), Some(32.3248), None],
            [None, Some(50.0), None],
            8,
        ),
        row(
            "ACO2",
            Preset("aco2"),
            [Some(31.5563), Some(31.5563), None],
            [None, Some(22.0), None],
            7,
        ),
        row(
            "ACO3",
            Preset("aco3"),
            [Some(31.5563), Some(31.5563), None],
            [None, Some(27.0), None],
            6,
        ),
        row(
            "MsAACO",
            Preset("msaaco"),
            [Some(31.5563), Some(31.5563), None],
            [None, Some(15.0), None],
            4,
        ),
    ],
    notes: &[
        "section 4.1's text gives ACO2 8 turns and a mean convergence of 27 where \
Table 2 prints 7 and 22",
    ],
};

/// Section 4.2: the map of [54], with the paper's comparators.
pub const TABLE_4: PaperTable = PaperTable {
    id: "Table 4",
    section: "4.2",
    environment: "the 20×20 map of [54] (Fig. 16), S top-left, T bottom-right",
    runs: 20,
    params_preset: "table3",
    params_source: "Table 3 (M = 50, K = 100, α = 1, β = 7, ρ = 0.2, Q = 2.5)",
    length_decimals: 2,
    conv_decimals: 2,
    rows: &[
        row(
            "ACO",
            Preset("aco"),
            [Some(31.80), Some(33.76), Some(2.93)],
            [Some(17.0), Some(27.42), Some(5.54)],
            16,
        ),
        row(
            "IACO",
            Missing,
            [Some(32.14), Some(33.26), Some(0.83)],
            [Some(6.0), Some(9.30), Some(3.61)],
            9,
        ),
        row(
            "Dijkstra's",
            Baseline(Algo::Dijkstra),
            [Some(29.80), Some(29.80), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "A*",
            Baseline(Algo::AStar),
            [Some(28.63), Some(28.63), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "IAACO",
            Missing,
            [Some(28.63), Some(29.51), Some(0.75)],
            [Some(3.0), Some(4.0), Some(0.89)],
            7,
        ),
        row(
            "MsAACO",
            Preset("msaaco"),
            [Some(28.63), Some(28.63), Some(0.0)],
            [Some(5.0), Some(5.33), Some(0.22)],
            7,
        ),
    ],
    notes: &[],
};

/// Section 4.3: the 30×30 map of [57].
pub const TABLE_6: PaperTable = PaperTable {
    id: "Table 6",
    section: "4.3",
    environment: "the 30×30 map of [57] (Fig. 19), S top-left, T bottom-right",
    runs: 20,
    params_preset: "table5",
    params_source: "Table 5 (M = 60, K = 200, α = 1.1, β = 7, ρ = 0.2, Q = 100)",
    length_decimals: 2,
    conv_decimals: 2,
    rows: &[
        row(
            "AIACSE",
            Missing,
            [Some(44.53), Some(44.53), Some(0.0)],
            NONE,
            17,
        ),
        row(
            "ACO",
            Preset("aco"),
            [Some(43.36), Some(47.94), Some(1.32)],
            NONE,
            13,
        ),
        row(
            "PS-ACO",
            Missing,
            [Some(43.36), Some(45.42), Some(1.79)],
            NONE,
            11,
        ),
        row(
            "MRCACO",
            Missing,
            [Some(42.77), Some(42.77), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "Dijkstra",
            Baseline(Algo::Dijkstra),
            [Some(42.77), Some(42.77), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "A*",
            Baseline(Algo::AStar),
            [Some(42.77), Some(42.77), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "MsAACO",
            Preset("msaaco"),
            [Some(42.77), Some(42.77), Some(0.0)],
            NONE,
            7,
        ),
    ],
    notes: &[],
};

/// Section 4.4: the 20×20 map of [59].
pub const TABLE_7: PaperTable = PaperTable {
    id: "Table 7",
    section: "4.4",
    environment: "the 20×20 map of [59] (Fig. 25)",
    runs: 20,
    params_preset: "msaaco",
    params_source: "those of [59] (not listed)",
    length_decimals: 2,
    conv_decimals: 2,
    rows: &[
        row(
            "Dijkstra",
            Baseline(Algo::Dijkstra),
            [Some(30.04), Some(30.04), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "ACO",
            Preset("aco"),
            [Some(29.21), Some(33.55), Some(1.58)],
            [Some(49.0), Some(54.35), Some(2.26)],
            11,
        ),
        row(
            "Algorithm in [59]",
            Missing,
            [Some(29.21), None, None],
            [Some(5.0), None, None],
            10,
        ),
        row(
            "A*",
            Baseline(Algo::AStar),
            [Some(29.21), Some(29.21), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "MsAACO",
            Preset("msaaco"),
            [Some(29.21), Some(29.21), Some(0.0)],
            [Some(9.0), Some(9.80), Some(0.72)],
            7,
        ),
    ],
    notes: &[],
};

/// Section 4.5: the 20×20 map of [60].
pub const TABLE_8: PaperTable = PaperTable {
    id: "Table 8",
    section: "4.5",
    environment: "the 20×20 map of [60] (Fig. 28)",
    runs: 20,
    params_preset: "section4-5",
    params_source: "section 4.5 (M = 50, K = 100, α = 1.1, β = 6, ρ = 0.2, Q = 100)",
    length_decimals: 2,
    conv_decimals: 1,
    rows: &[
        row(
            "ACO",
            Preset("aco"),
            [Some(31.80), Some(33.76), Some(1.05)],
            [Some(17.0), Some(27.4), Some(3.34)],
            19,
        ),
        row(
            "APFACO",
            Missing,
            [Some(35.07), Some(35.66), None],
            [Some(6.0), Some(7.7), None],
            15,
        ),
        row(
            "Dijkstra's",
            Baseline(Algo::Dijkstra),
            [Some(32.14), Some(32.14), Some(0.0)],
            NONE,
            14,
        ),
        row(
            "Algorithm in [60]",
            Missing,
            [Some(30.97), Some(30.97), Some(0.0)],
            [Some(6.0), Some(11.4), None],
            15,
        ),
        row(
            "A*",
            Baseline(Algo::AStar),
            [Some(30.97), Some(30.97), Some(0.0)],
            NONE,
            15,
        ),
        row(
            "MsAACO",
            Preset("msaaco"),
            [Some(30.97), Some(30.97), Some(0.0)],
            [Some(5.0), Some(5.3), Some(0.20)],
            13,
        ),
    ],
    notes: &[],
};

/// Section 4.6: the 30×30 map of [59].
pub const TABLE_9: PaperTable = PaperTable {
    id: "Table 9",
    section: "4.6",
    environment: "the 30×30 map of [59] (Fig. 31)",
    runs: 20,
    params_preset: "msaaco",
    params_source: "not listed",
    length_decimals: 2,
    conv_decimals: 2,
    rows: &[
        row(
            "Best-First Search",
            Baseline(Algo::BestFirst),
            [Some(37.63), Some(37.63), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "Trace",
            Baseline(Algo::Trace),
            [Some(36.80), Some(36.80), Some(0.0)],
            NONE,
            9,
        ),
        row(
            "ACO",
            Preset("aco"),
            [Some(36.21), Some(36.69), Some(0.36)],
            NONE,
            13,
        ),
        row(
            "JPS",
            Baseline(Algo::Jps),
            [Some(36.21), Some(36.21), Some(0.0)],
            NONE,
            7,
        ),
        row(
            "Algorithm in [59]",
            Missing,
            [Some(35.63), None, None],
            NONE,
            13,
        ),
        row(
            "Breadth-First-Search",
            Baseline(Algo::Bfs),
            [Some(35.63), Some(35.63), Some(0.0)],
            NONE,
            8,
        ),
        row(
            "MsAACO",
            Preset("msaaco"),
            [Some(35.63), Some(35.63), Some(0.0)],
            NONE,
            8,
        ),
    ],
    notes: &[],
};

/// Every table transcribed, in the paper's order.
pub const TABLES: [&PaperTable; 6] = [&TABLE_2, &TABLE_4, &TABLE_6, &TABLE_7, &TABLE_8, &TABLE_9];

/// The algorithms of section 4 that antlab does not implement.
pub const NOT_IMPLEMENTED: [&str; 8] = [
    "IACO",
    "IAACO",
    "PS-ACO",
    "AIACSE",
    "MRCACO",
    "APFACO",
    "the algorithm of [59]",
    "the algorithm of [60]",
];

/// A shipped map drawn in the style of some of the paper's environments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShippedMap {
    /// Its file under `maps/`.
    pub file: &'static str,
    text: &'static str,
    /// The tables whose environment it imitates: its values go beside these.
    pub tables: &'static [&'static PaperTable],
}

/// The shipped paper-style maps.
pub const SHIPPED: [ShippedMap; 2] = [
    ShippedMap {
        file: "maps/paper20.txt",
        text: crate::grid::problem::BUNDLED_MAP,
        tables: &[&TABLE_2, &TABLE_4],
    },
    ShippedMap {
        file: "maps/paper30.txt",
        text: include_str!("../../maps/paper30.txt"),
        tables: &[&TABLE_6],
    },
];

/// The shipped map `problem` is (its cells, start and target; the file's name and
/// comments do not matter), if any.
pub fn shipped(problem: &Problem) -> Option<&'static ShippedMap> {
    SHIPPED.iter().find(|s| {
        Map::parse(s.text, s.file, MapFormat::Native).is_ok_and(|m| {
            m.grid == *problem.grid()
                && m.start == Some(problem.start)
                && m.target == Some(problem.target)
        })
    })
}

/// `a + b·√2` (a straight steps, b diagonal ones) within the rounding of a value printed
/// with `decimals` decimals — the only lengths an 8-connected grid path can have.
pub fn grid_length(value: f64, decimals: usize) -> Option<(u64, u64)> {
    let tol = 0.5 * 10f64.powi(-(decimals as i32)) + 1e-9;
    let root2 = std::f64::consts::SQRT_2;
    (0..=((value + tol) / root2).floor() as u64).find_map(|b| {
        let a = (value - b as f64 * root2).round();
        (a >= 0.0 && (a + b as f64 * root2 - value).abs() <= tol).then_some((a as u64, b))
    })
}

/// Whether `runs` whole numbers can have a mean and a population std that print as `mean`
/// and `std` with `decimals` decimals. Their sum S is a whole number, so the mean is S/n;
/// with p the fraction of S/n, the smallest spread is that of values ⌊S/n⌋ and ⌈S/n⌉
/// alone, a std of √(p(1 − p)). (Any std above it is reachable by spreading the values.)
pub fn integer_mean_std_possible(
    runs: usize,
    mean: f64,
    std: Option<f64>,
    decimals: usize,
) -> bool {
    let n = runs as f64;
    let half = 0.5 * 10f64.powi(-(decimals as i32)) + 1e-9;
    let (lo, hi) = (((mean - half) * n).ceil(), ((mean + half) * n).floor());
    let mut sum = lo;
    while sum <= hi {
        let p = (sum / n).fract();
        let least = (p * (1.0 - p)).sqrt();
        if std.is_none_or(|s| least <= s + half) {
            return true;
        }
        sum += 1.0;
    }
    false
}

/// One published number that cannot be right, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Impossible {
    pub table: &'static str,
    pub text: String,
}

/// Every check over every transcribed table: best lengths (and zero-spread means) that no
/// grid path has; convergence means ± std that no set of whole-number iterations gives;
/// rows shorter than an optimal planner (A*, Dijkstra, JPS) of the same table.
pub fn impossibilities() -> Vec<Impossible> {
    let mut out = Vec::new();
    for t in TABLES {
        let d = t.length_decimals;
        for r in t.rows {
            let lengths = [
                Some(("best", r.best)),
                r.std.filter(|s| *s == 0.0).map(|_| ("mean", r.mean)),
            ];
            for (what, v) in lengths.into_iter().flatten() {
                if let Some(v) = v
                    && grid_length(v, d).is_none()
                {
                    out.push(Impossible {
                        table: t.id,
                        text: format!(
                            "{}'s {what} length {v:.d$} is no length a grid path can have: \
those are a + b·√2 (a straight steps, b diagonal ones), and none is within {} of it",
                            r.name,
                            0.5 * 10f64.powi(-(d as i32))
                        ),
                    });
                }
            }
            if let Some(mean) = r.conv_mean
                && !integer_mean_std_possible(t.runs, mean, r.conv_std, t.conv_decimals)
            {
                let c = t.conv_decimals;
                let std = r.conv_std.map_or(String::new(), |s| format!(" ± {s:.c$}"));
                out.push(Impossible {
                    table: t.id,
                    text: format!(
                        "{}'s mean convergence {mean:.c$}{std} over {} runs is impossible: \
convergence iterations are whole numbers, and no {} of them have that mean{}",
                        r.name,
                        t.runs,
                        t.runs,
                        if r.conv_std.is_some() { " and std" } else { "" }
                    ),
                });
            }
        }
        let optimal =
            |r: &&PaperRow| matches!(r.antlab, Baseline(Algo::AStar | Algo::Dijkstra | Algo::Jps));
        for o in t.rows.iter().filter(optimal) {
            let Some(ob) = o.best else { continue };
            let shorter: Vec<String> = t
                .rows
                .iter()
                .filter_map(|r| Some((r, r.best?)))
                .filter(|(_, b)| *b < ob - 0.5 * 10f64.powi(-(d as i32)))
                .map(|(r, b)| format!("{} {b:.d$}", r.name))
                .collect();
            if !shorter.is_empty() {
                out.push(Impossible {
                    table: t.id,
                    text: format!(
                        "{} returns an optimal length, yet its {ob:.d$} is longer than {} \
(on one graph no path is shorter than an optimal planner's)",
                        o.name,
                        shorter.join(", ")
                    ),
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_lengths_are_whole_plus_whole_times_root_two() {
        assert_eq!(grid_length(34.0416, 4), Some((10, 17)));
        assert_eq!(grid_length(31.5563, 4), Some((16, 11)));
        assert_eq!(grid_length(28.63, 2), Some((6, 16)));
        // 32.3248: no a + b√2 within 0.00005 (the nearest, 20 + 9√2 = 32.7279, and
        // 2 + 21√2 = 31.6985 are far; b = 22 gives 1.2121 + 31.1127, a = 1: 32.1127).
        assert_eq!(grid_length(32.3248, 4), None);
        // Brute force over small a, b: every a + b√2 is recognised.
        for a in 0..40u64 {
            for b in 0..40u64 {
                let v = a as f64 + b as f64 * std::f64::consts::SQRT_2;
                let v = (v * 1e4).round() / 1e4;
                let (x, y) = grid_length(v, 4).unwrap();
                assert!(
                    (x as f64 + y as f64 * std::f64::consts::SQRT_2 - v).abs() < 1e-4,
                    "{a} {b}"
                );
            }
        }
    }

    #[test]
    fn integer_means_and_stds_checked_against_every_multiset() {
        // 5.33 ± 0.22 over 20: 5.33·20 = 106.6 is no whole sum.
        assert!(!integer_mean_std_possible(20, 5.33, Some(0.22), 2));
        // 5.3 ± 0.20 over 20: sum 106 means six 6s and fourteen 5s at least, std 0.458.
        assert!(!integer_mean_std_possible(20, 5.3, Some(0.20), 1));
        assert!(integer_mean_std_possible(20, 5.3, Some(0.46), 2));
        assert!(integer_mean_std_possible(20, 9.80, Some(0.72), 2));
        // Every multiset of 6 values in 0..=4: its mean and std, rounded to 2 decimals,
        // are judged possible; a mean between the reachable ones is not.
        let mut v = [0usize; 6];
        loop {
            let n = v.len() as f64;
            let mean = v.iter().sum::<usize>() as f64 / n;
            let var = v.iter().map(|&x| (x as f64 - mean).powi(2)).sum::<f64>() / n;
            let round = |x: f64| (x * 100.0).round() / 100.0;
            assert!(
                integer_mean_std_possible(6, round(mean), Some(round(var.sqrt())), 2),
                "{v:?}"
            );
            let Some(i) = v.iter().position(|&x| x < 4) else {
                break;
            };
            v[i] += 1;
            v[..i].fill(0);
        }
        assert!(!integer_mean_std_possible(6, 2.25, None, 2), "13.5 / 6");
    }

    #[test]
    fn the_paper_numbers_that_cannot_be_right_are_found() {
        let found = impossibilities();
        let has = |table: &str, what: &str| {
            found
                .iter()
                .any(|i| i.table == table && i.text.contains(what))
        };
        assert!(has("Table 2", "ACO1's best length 32.3248"), "{found:#?}");
        assert!(has(
            "Table 4",
            "MsAACO's mean convergence 5.33 ± 0.22 over 20"
        ));
        assert!(has("Table 4", "ACO's mean convergence 27.42"));
        assert!(has("Table 8", "MsAACO's mean convergence 5.3 ± 0.2"));
        assert!(has(
            "Table 4",
            "Dijkstra's returns an optimal length, yet its 29.80"
        ));
        assert!(has(
            "Table 9",
            "JPS returns an optimal length, yet its 36.21"
        ));
        // Nothing flagged that is fine: 34.0416 = 10 + 17√2, 9.80 ± 0.72 over 20.
        assert!(!found.iter().any(|i| i.text.contains("34.0416")));
        assert!(!has("Table 7", "convergence"));
    }

    #[test]
    fn the_shipped_maps_are_recognised_by_their_cells_only() {
        let bundled = Problem::bundled();
        assert_eq!(shipped(&bundled).map(|s| s.file), Some("maps/paper20.txt"));
        let mut moved = bundled.clone();
        moved.target = crate::grid::Pos::new(0, 1);
        assert!(
            shipped(&moved).is_none(),
            "another problem on the same cells"
        );
        let walled = crate::experiment::testing::walled();
        assert!(shipped(&walled).is_none());
    }
}

//! The guided optimum (`colony::guided_optimum`, `antlab path --algo guided`) against an
//! independent truth: a deliberately simple depth-first search over every simple walk, with
//! the candidate rule written again here from SPEC 3.1 (not the colony's code), on random
//! small maps and on the public maps; the audit's figures; guidance off = A*; its walk is
//! one an ant can make; and no colony run ever beats it.

use crate::common::cli::antlab;
use crate::common::root;
use antlab::colony::{
    Budget, Colony, Config, DeadEnd, GuidanceReference, GuidanceRule, GuidedOutcome, Variant,
    guided_optimum,
};
use antlab::grid::{Diagonal, Dir, Grid, Map, Pos, check_path, octile, path_length};
use antlab::search::{Algo, plan};
use proptest::prelude::*;
use std::path::PathBuf;
use std::time::Duration;

fn found_dir() -> PathBuf {
    crate::common::shared::public_maps()
}

/// A planning problem: the map, S and T.
type Problem = (Grid, Pos, Pos);

/// A public map with S and T where the workbench puts them: top-left and bottom-right free
/// cells (on every public map these are the corners).
fn public(name: &str) -> Problem {
    let map = Map::load(&found_dir().join(name)).unwrap_or_else(|e| panic!("{e}"));
    let g = map.grid;
    let free: Vec<Pos> = (0..g.len())
        .filter(|&i| g.is_free_index(i))
        .map(|i| g.pos(i))
        .collect();
    let (s, t) = (free[0], *free.last().unwrap());
    (g, s, t)
}

fn own(name: &str) -> Problem {
    let map = Map::load(&root().join("maps").join(name)).unwrap_or_else(|e| panic!("{e}"));
    let (s, t) = (map.start.unwrap(), map.target.unwrap());
    (map.grid, s, t)
}

fn public_20x20() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(found_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with("_20x20.txt"))
        .collect();
    names.sort();
    assert!(names.len() >= 17, "{names:?}");
    names
}

/// The guidance settings the reference search is told about.
#[derive(Clone, Copy, Debug)]
struct Rule {
    guidance: bool,
    either: bool,
    current: bool,
    diagonal: Diagonal,
}

impl Rule {
    const PAPER: Rule = Rule {
        guidance: true,
        either: false,
        current: false,
        diagonal: Diagonal::NoCornerCut,
    };

    fn config(self) -> Config {
        let mut c = Config::default();
        c.strategies.direction_guidance = self.guidance;
        c.strategies.guidance_rule = if self.either {
            GuidanceRule::Either
        } else {
            GuidanceRule::Both
        };
        c.strategies.guidance_reference = if self.current {
            GuidanceReference::Current
        } else {
            GuidanceReference::Start
        };
        c.params.diagonal = self.diagonal;
        c
    }

    /// SPEC 3.1 as written: the signs of T − reference in paper coordinates (x right, y up);
    /// a step (dx, dy) is guided when dx·sx ≥ 0 and dy·sy ≥ 0 (`both`) or when dx·sx > 0 or
    /// dy·sy > 0 (`either`).
    fn is_guided(self, d: Dir, at: Pos, s: Pos, t: Pos) -> bool {
        if !self.guidance {
            return true;
        }
        let from = if self.current { at } else { s };
        let sx = (t.col as i64 - from.col as i64).signum();
        let sy = (from.row as i64 - t.row as i64).signum();
        let (dr, dc) = d.delta();
        let (dx, dy) = (dc as i64, -(dr as i64));
        if self.either {
            dx * sx > 0 || dy * sy > 0
        } else {
            dx * sx >= 0 && dy * sy >= 0
        }
    }

    /// The candidates of an ant at `at`: free unvisited neighbours the diagonal rule allows,
    /// only the guided ones when there is one.
    fn candidates(self, g: &Grid, at: Pos, s: Pos, t: Pos, visited: &[bool]) -> Vec<Pos> {
        let open: Vec<(Dir, Pos)> = Dir::ALL
            .into_iter()
            .filter(|&d| g.can_step(at, d, self.diagonal))
            .map(|d| (d, g.step(at, d).unwrap()))
            .filter(|&(_, q)| !visited[g.index(q)])
            .collect();
        let guided: Vec<Pos> = open
            .iter()
            .filter(|&&(d, _)| self.is_guided(d, at, s, t))
            .map(|&(_, q)| q)
            .collect();
        if guided.is_empty() {
            open.into_iter().map(|(_, q)| q).collect()
        } else {
            guided
        }
    }
}

/// The reference: depth-first search over every walk an ant can make, pruned only by two
/// obviously safe tests (the walk so far plus the straight-line octile distance cannot beat
/// the best; T can no longer be reached through unvisited cells). `Err` when it would take
/// more than `limit` nodes; `Ok(None)` when every walk dies.
fn exhaustive(g: &Grid, s: Pos, t: Pos, rule: Rule, limit: usize) -> Result<Option<f64>, ()> {
    exhaustive_below(g, s, t, rule, f64::INFINITY, limit)
}

/// [`exhaustive`] looking only for walks shorter than `bound`.
fn exhaustive_below(
    g: &Grid,
    s: Pos,
    t: Pos,
    rule: Rule,
    bound: f64,
    limit: usize,
) -> Result<Option<f64>, ()> {
    struct Dfs<'a> {
        g: &'a Grid,
        s: Pos,
        t: Pos,
        rule: Rule,
        visited: Vec<bool>,
        /// Scratch marks of the reachability test: `seen[i] == stamp`.
        seen: Vec<usize>,
        best: f64,
        nodes: usize,
        limit: usize,
    }
    impl Dfs<'_> {
        fn reachable(&mut self, from: Pos) -> bool {
            let stamp = self.nodes;
            let mut stack = vec![from];
            while let Some(p) = stack.pop() {
                for (_, q) in self.g.moves(p, self.rule.diagonal) {
                    let i = self.g.index(q);
                    if q == self.t {
                        return true;
                    }
                    if !self.visited[i] && self.seen[i] != stamp {
                        self.seen[i] = stamp;
                        stack.push(q);
                    }
                }
            }
            false
        }

        fn go(&mut self, at: Pos, len: f64) -> Result<(), ()> {
            self.nodes += 1;
            if self.nodes > self.limit {
                return Err(());
            }
            if at == self.t {
                self.best = self.best.min(len);
                return Ok(());
            }
            if len + octile(at, self.t) >= self.best - 1e-9 || !self.reachable(at) {
                return Ok(());
            }
            let mut next = self
                .rule
                .candidates(self.g, at, self.s, self.t, &self.visited);
            next.sort_by(|a, b| octile(*a, self.t).total_cmp(&octile(*b, self.t)));
            for q in next {
                let i = self.g.index(q);
                self.visited[i] = true;
                let step = if q.row != at.row && q.col != at.col {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                let r = self.go(q, len + step);
                self.visited[i] = false;
                r?;
            }
            Ok(())
        }
    }
    let mut dfs = Dfs {
        g,
        s,
        t,
        rule,
        visited: vec![false; g.len()],
        seen: vec![0; g.len()],
        best: bound,
        nodes: 0,
        limit,
    };
    dfs.visited[g.index(s)] = true;
    dfs.go(s, 0.0)?;
    Ok((dfs.best < bound).then_some(dfs.best))
}

fn big_budget() -> Budget {
    Budget {
        max_states: 2_000_000,
        max_time: Some(Duration::from_secs(120)),
        cancel: None,
    }
}

/// The planner's exact answer: `Some(length)`, or `None` when every guided walk dies; the
/// walk it returns is checked to be legal and to be one an ant can make, step by step.
fn planner(g: &Grid, s: Pos, t: Pos, rule: Rule) -> Option<f64> {
    let r = guided_optimum(g, s, t, &rule.config(), &big_budget());
    match r.outcome {
        GuidedOutcome::Exact(w) => {
            check_walk(g, s, t, rule, &w.path);
            assert!((w.length - path_length(&w.path)).abs() < 1e-9);
            Some(w.length)
        }
        GuidedOutcome::EveryWalkDies => None,
        GuidedOutcome::Bound { lower_bound, .. } => {
            panic!("budget ran out ({} states, bound {lower_bound})", r.states)
        }
    }
}

/// `path` is a legal path and every step is one of the ant's candidates at that point.
fn check_walk(g: &Grid, s: Pos, t: Pos, rule: Rule, path: &[Pos]) {
    check_path(g, path, s, t, rule.diagonal).unwrap_or_else(|e| panic!("{e}"));
    let mut visited = vec![false; g.len()];
    visited[g.index(s)] = true;
    for w in path.windows(2) {
        let c = rule.candidates(g, w[0], s, t, &visited);
        assert!(
            c.contains(&w[1]),
            "step {} → {} is not a candidate ({c:?}) under {rule:?}",
            w[0],
            w[1]
        );
        visited[g.index(w[1])] = true;
    }
}

fn same(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (Some(x), Some(y)) => (x - y).abs() < 1e-9,
        (None, None) => true,
        _ => false,
    }
}

/// The audit's figures (`both`, `start`, no-corner-cut, printed with 4 decimals) and the A*
/// lengths beside them.
#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn audit_figures() {
    type Case = (&'static str, Problem, Option<f64>, f64);
    let cases: [Case; 5] = [
        (
            "classic_yiqun",
            public("classic_yiqun_20x20.txt"),
            Some(39.3137),
            37.8995,
        ),
        (
            "xunlu",
            public("idx32291551799_xunlu_20x20.txt"),
            Some(39.3137),
            37.8995,
        ),
        (
            "rps_test4",
            public("rps_test4_20x20.txt"),
            Some(49.8995),
            41.7990,
        ),
        ("u-trap", own("u-trap.txt"), Some(34.0711), 26.8995),
        (
            "data3",
            public("dvnam_image_data3_20x20.txt"),
            None,
            42.2426,
        ),
    ];
    for (name, (g, s, t), want, astar) in cases {
        let a = plan(Algo::AStar, &g, s, t, Diagonal::NoCornerCut);
        assert!((a.length - astar).abs() < 6e-5, "{name}: A* {}", a.length);
        let got = planner(&g, s, t, Rule::PAPER);
        match (got, want) {
            (Some(x), Some(y)) => assert!((x - y).abs() < 6e-5, "{name}: {x} vs {y}"),
            (None, None) => {}
            _ => panic!("{name}: {got:?} vs the audit's {want:?}"),
        }
    }
}

/// The maps whose guided walks the reference enumerates in seconds (on the others — data2,
/// the variant, rps_test3/4, winsleo_commented, paper30, u-trap — it needs far more than its
/// node limit; the audit's figures cover rps_test4 and u-trap).
const ENUMERABLE: [&str; 15] = [
    "classic_yiqun_20x20.txt",
    "dvnam_MAACO_fig13_20x20.txt",
    "dvnam_MAACO_fig7_20x20.txt",
    "dvnam_image_data1_20x20.txt",
    "dvnam_image_data3_20x20.txt",
    "idx14360592405_fig13like_20x20.txt",
    "idx32291551799_xunlu_20x20.txt",
    "idx66989519722_commented_20x20.txt",
    "rps_test0_20x20.txt",
    "rps_test1_20x20.txt",
    "rps_test2_20x20.txt",
    "winsleo_active_20x20.txt",
    "paper20.txt",
    "maze.txt",
    "no-path.txt",
];

/// On every enumerable map both searches agree.
#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn agrees_with_exhaustive_search_on_the_maps() {
    for name in ENUMERABLE {
        let (g, s, t) = if name.ends_with("_20x20.txt") {
            public(name)
        } else {
            own(name)
        };
        let got = planner(&g, s, t, Rule::PAPER);
        // Told the planner's length (plus a margin), the reference still finds a walk of
        // exactly that length if the planner is right, none if it claims too short a one,
        // and a shorter one if it missed it.
        let bound = got.map_or(f64::INFINITY, |len| len + 1e-6);
        let truth = exhaustive_below(&g, s, t, Rule::PAPER, bound, 3_000_000)
            .unwrap_or_else(|()| panic!("{name}: the reference needs more than its limit"));
        assert!(
            same(got, truth),
            "{name}: planner {got:?}, exhaustive {truth:?}"
        );
    }
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn without_guidance_it_is_the_astar_length() {
    let off = Rule {
        guidance: false,
        ..Rule::PAPER
    };
    let mut problems: Vec<Problem> = public_20x20().iter().map(|n| public(n)).collect();
    for n in ["paper20.txt", "paper30.txt", "u-trap.txt", "maze.txt"] {
        problems.push(own(n));
    }
    for (g, s, t) in problems {
        for rule in Diagonal::ALL {
            let r = Rule {
                diagonal: rule,
                ..off
            };
            let a = plan(Algo::AStar, &g, s, t, rule);
            let got = planner(&g, s, t, r);
            assert!(
                same(got, a.found.then_some(a.length)),
                "{rule}: {got:?} vs A* {}",
                a.length
            );
        }
    }
}

/// A colony (die, the guidance of its variant) never finds a path shorter than the guided
/// optimum of the same settings, over the Table 1 variants, diagonal rules and seeds.
#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn no_colony_beats_it() {
    let mut problems: Vec<(String, Problem)> = [
        "classic_yiqun_20x20.txt",
        "idx32291551799_xunlu_20x20.txt",
        "rps_test2_20x20.txt",
        "winsleo_commented_20x20.txt",
        "dvnam_MAACO_fig7_20x20.txt",
    ]
    .into_iter()
    .map(|n| (n.to_string(), public(n)))
    .collect();
    problems.push(("u-trap".into(), own("u-trap.txt")));
    problems.push(("paper20".into(), own("paper20.txt")));
    let mut runs = 0;
    for (name, (g, s, t)) in &problems {
        for (vi, variant) in Variant::ALL.into_iter().enumerate() {
            let mut config = Config::variant(variant);
            config.params.ants = 20;
            config.params.iterations = 25;
            config.params.diagonal = [Diagonal::NoCornerCut, Diagonal::Always][vi % 2];
            config.strategies.dead_end = DeadEnd::Die;
            let optimum = match guided_optimum(g, *s, *t, &config, &big_budget()).outcome {
                GuidedOutcome::Exact(w) => Some(w.length),
                GuidedOutcome::EveryWalkDies => None,
                GuidedOutcome::Bound { .. } => panic!("{name}: budget ran out"),
            };
            for seed in 0..3 {
                let r = Colony::new(g, *s, *t, config.clone(), seed).unwrap().run();
                runs += 1;
                let what = format!("{name} {variant:?} seed {seed}");
                match (r.best_length, optimum) {
                    (Some(len), Some(opt)) => {
                        assert!(len >= opt - 1e-9, "{what}: colony {len} < guided {opt}")
                    }
                    (Some(len), None) => panic!("{what}: colony {len}, but every walk dies"),
                    (None, _) => {}
                }
            }
        }
    }
    assert_eq!(runs, problems.len() * 5 * 3);
}

/// A random small map with free S and T (distinct).
fn small_map() -> impl Strategy<Value = Problem> {
    random_map(3..=6, 3..=7, 0.0..0.4)
}

/// A random map of the given size range and obstacle density, with free S and T (distinct).
fn random_map(
    rows: std::ops::RangeInclusive<usize>,
    cols: std::ops::RangeInclusive<usize>,
    density: std::ops::Range<f64>,
) -> impl Strategy<Value = Problem> {
    (rows, cols, density)
        .prop_flat_map(|(rows, cols, density)| {
            (
                Just((rows, cols)),
                proptest::collection::vec(proptest::bool::weighted(density), rows * cols),
                0..rows * cols,
                0..rows * cols,
            )
        })
        .prop_filter_map("S = T", |((rows, cols), blocked, s, t)| {
            problem(rows, cols, blocked, s, t)
        })
}

/// The map with S and T freed, unless they coincide.
fn problem(
    rows: usize,
    cols: usize,
    mut blocked: Vec<bool>,
    s: usize,
    t: usize,
) -> Option<Problem> {
    (s != t).then(|| {
        blocked[s] = false;
        blocked[t] = false;
        let g = Grid::from_blocked(rows, cols, blocked);
        let (s, t) = (g.pos(s), g.pos(t));
        (g, s, t)
    })
}

/// A map of random walls (horizontal and vertical segments) on an open grid: corridors,
/// dead ends and serpentines, where walks need long chains of fallbacks.
fn walled_map() -> impl Strategy<Value = Problem> {
    let segment = (any::<bool>(), 0usize..12, 0usize..14, 2usize..10);
    (
        6usize..=10,
        6usize..=12,
        proptest::collection::vec(segment, 1..6),
        any::<(usize, usize)>(),
    )
        .prop_filter_map("S = T", |(rows, cols, walls, (s, t))| {
            let mut blocked = vec![false; rows * cols];
            for (horizontal, r, c, len) in walls {
                for i in 0..len {
                    let (rr, cc) = if horizontal { (r, c + i) } else { (r + i, c) };
                    if rr < rows && cc < cols {
                        blocked[rr * cols + cc] = true;
                    }
                }
            }
            problem(rows, cols, blocked, s % (rows * cols), t % (rows * cols))
        })
}

fn any_rule() -> impl Strategy<Value = Rule> {
    (
        proptest::bool::weighted(0.8),
        any::<bool>(),
        any::<bool>(),
        0usize..4,
    )
        .prop_map(|(guidance, either, current, d)| Rule {
            guidance,
            either,
            current,
            diagonal: Diagonal::ALL[d],
        })
}

/// The random maps are drawn from a fixed seed, so that the suite's time does not depend on
/// the draw. With random seeds some draws hold a 9×11 map on which the planner needs tens of
/// seconds (seed 45 of `random_larger_maps`: 59 s in all, against under 1 s for most seeds),
/// and on a loaded machine that ran past its 120 s budget. `PROPTEST_RNG_SEED` still picks
/// another seed by hand.
fn seeded(cases: u32) -> ProptestConfig {
    use proptest::test_runner::RngSeed;
    let config = ProptestConfig::default();
    let rng_seed = match config.rng_seed {
        RngSeed::Random => RngSeed::Fixed(1),
        chosen => chosen,
    };
    ProptestConfig {
        cases,
        rng_seed,
        ..config
    }
}

proptest! {
    #![proptest_config(seeded(500))]

    /// On random small maps under every guidance setting and diagonal rule: exact within its
    /// budget, equal to the exhaustive search, never below A*, equal to A* without guidance,
    /// and its walk is one an ant can make (checked inside `planner`).
    #[test]
    fn random_small_maps((g, s, t) in small_map(), rule in any_rule()) {
        let truth = exhaustive(&g, s, t, rule, 50_000_000).expect("small map");
        let got = planner(&g, s, t, rule);
        prop_assert!(same(got, truth), "planner {:?}, exhaustive {:?}", got, truth);
        let a = plan(Algo::AStar, &g, s, t, rule.diagonal);
        match got {
            Some(len) => {
                prop_assert!(a.found && len >= a.length - 1e-9);
                if !rule.guidance {
                    prop_assert!((len - a.length).abs() < 1e-9);
                }
            }
            None => prop_assert!(rule.guidance || !a.found),
        }
    }

}

proptest! {
    #![proptest_config(seeded(300))]

    /// Larger maps, guidance on, scattered obstacles or walls (long enough for fallback
    /// chains and loops back against the guidance): equal to the exhaustive search wherever
    /// that finishes.
    #[test]
    fn random_larger_maps(
        (g, s, t) in prop_oneof![random_map(6..=9, 6..=11, 0.15..0.45), walled_map()],
        rule in any_rule(),
    ) {
        let rule = Rule { guidance: true, ..rule };
        let got = planner(&g, s, t, rule);
        let bound = got.map_or(f64::INFINITY, |len| len + 1e-6);
        let truth = exhaustive_below(&g, s, t, rule, bound, 200_000);
        prop_assume!(truth.is_ok());
        let truth = truth.unwrap();
        prop_assert!(same(got, truth), "planner {:?}, exhaustive {:?}", got, truth);
    }
}

// ---- `antlab path --algo guided` from the outside ----

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = antlab(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

fn public_path(name: &str) -> String {
    found_dir().join(name).display().to_string()
}

fn own_path(name: &str) -> String {
    root().join("maps").join(name).display().to_string()
}

#[test]
fn cli_exact_walk_with_spec_fields() {
    let map = own_path("u-trap.txt");
    let v = json_of(&["path", "--map", &map, "--algo", "guided", "--json"]);
    assert_eq!(v["algo"], "guided");
    assert_eq!(v["found"], true);
    assert_eq!(v["exact"], true);
    let len = v["length"].as_f64().unwrap();
    assert!((len - 34.0711).abs() < 6e-5, "{len}");
    assert_eq!(v["lower_bound"].as_f64(), Some(len));
    assert!((v["astar"].as_f64().unwrap() - 26.8995).abs() < 6e-5);
    assert!(v["states"].as_u64().unwrap() > 0 && v["expanded"].as_u64().unwrap() > 0);
    assert_eq!(v["dead_end"], "die");
    assert_eq!(v["guidance_rule"], "both");
    assert_eq!(v["guidance_reference"], "start");
    let path: Vec<Pos> = serde_json::from_value(v["path"].clone()).unwrap();
    let (g, s, t) = own("u-trap.txt");
    check_walk(&g, s, t, Rule::PAPER, &path);
    assert!((path_length(&path) - len).abs() < 1e-9);
    assert_eq!(v["turns"].as_u64(), Some(antlab::grid::turns(&path) as u64));
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn cli_every_guided_walk_dies() {
    let map = public_path("dvnam_image_data3_20x20.txt");
    let args = [
        "path", "--map", &map, "--start", "0,0", "--target", "19,19", "--algo", "guided",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json_of(&with_json);
    assert_eq!(v["found"], false);
    assert_eq!(v["exact"], true);
    assert!(v["lower_bound"].is_null() && v.get("path").is_none());
    assert!(
        v["notes"][0]
            .as_str()
            .unwrap()
            .contains("every guided walk dies")
    );
    let out = antlab(&args);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("every guided walk dies"), "{text}");
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn cli_budget_runs_out_with_a_proven_bound() {
    let map = public_path("rps_test4_20x20.txt");
    let v = json_of(&[
        "path", "--map", &map, "--start", "0,0", "--target", "19,19", "--algo", "guided",
        "--budget", "5", "--json",
    ]);
    assert_eq!(v["exact"], false);
    let lb = v["lower_bound"].as_f64().unwrap();
    // Proven: at least A*, at most the optimum the full search finds.
    assert!((41.7990 - 1e-4..=49.8995 + 1e-4).contains(&lb), "{lb}");
    assert!(v["states"].as_u64().unwrap() <= 5 + 8);
    assert!(v["notes"][0].as_str().unwrap().contains("budget ran out"));
}

#[test]
fn cli_guidance_off_and_backtrack_are_said() {
    let map = own_path("u-trap.txt");
    let guided = |extra: &[&str]| {
        let mut args = vec!["path", "--map", map.as_str(), "--algo", "guided", "--json"];
        args.extend_from_slice(extra);
        json_of(&args)
    };
    let v = guided(&["--preset", "aco"]);
    assert_eq!(v["direction_guidance"], false);
    assert!((v["length"].as_f64().unwrap() - v["astar"].as_f64().unwrap()).abs() < 1e-9);
    let v = guided(&["--set", "dead_end=backtrack"]);
    assert_eq!(v["dead_end"], "die");
    let notes = v["notes"].to_string();
    assert!(notes.contains("dead_end = backtrack"), "{notes}");
    // --diagonal and --set diagonal= are the same override.
    let a = guided(&["--diagonal", "always"]);
    let b = guided(&["--set", "diagonal=always"]);
    assert_eq!(a["diagonal"], "always");
    assert_eq!(a["length"], b["length"]);
}

#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn cli_bad_input_is_one_line_and_exit_2() {
    let map = own_path("u-trap.txt");
    let public = public_path("classic_yiqun_20x20.txt");
    let cases: [(Vec<&str>, &str); 6] = [
        (vec!["--map", &map, "--budget", "0"], "--budget"),
        (vec!["--map", &map, "--budget", "0s"], "--budget"),
        (vec!["--map", &map, "--budget", "lots"], "--budget"),
        (
            vec!["--map", &map, "--set", "guidance_rul=both"],
            "guidance_rul",
        ),
        (
            vec!["--map", &map, "--set", "guidance_rule=neither"],
            "guidance_rule",
        ),
        (vec!["--map", &public], "--start"),
    ];
    for (extra, names) in cases {
        let mut args = vec!["path", "--algo", "guided"];
        args.extend(extra.iter().copied());
        let out = antlab(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(names), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty() && !stderr.contains("panicked"));
    }
}

/// A set cancel flag stops the search at once: no exact answer, no more than one state
/// looked at, and a bound no higher than the true optimum (rps_test4 needs 334 states).
#[test]
#[cfg_attr(
    not(shared_public_maps),
    ignore = "needs the public ACO maps: looked in ../shared/maps-found (or $ANTLAB_SHARED_DIR/maps-found); they come from public ACO repositories on GitHub, each named in that folder's INDEX.md"
)]
fn a_cancelled_search_stops_with_a_sound_bound() {
    let (g, s, t) = public("rps_test4_20x20.txt");
    let config = Config::variant(Variant::MsAaco);
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let budget = Budget {
        cancel: Some(flag),
        ..big_budget()
    };
    let r = guided_optimum(&g, s, t, &config, &budget);
    assert!(!r.outcome.is_exact(), "{:?}", r.outcome);
    assert!(r.states <= 1, "{} states after cancel", r.states);
    let bound = r.outcome.lower_bound().expect("a bound");
    assert!(bound <= 49.8995 + 1e-4, "bound {bound} above the optimum");
    let full = guided_optimum(&g, s, t, &config, &big_budget());
    assert!(
        full.outcome.is_exact() && full.states > 100,
        "{}",
        full.states
    );
}

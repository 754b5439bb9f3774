//! How a report's runs differ from the paper's experiments (`antlab report`'s first
//! section): the maps (antlab's drawings, or a user's own, never the paper's), the run
//! counts, the parameters, the comparators antlab does not have, and the readings of the
//! paper's ambiguous points in force. For a shipped paper-style map, the paper's values
//! beside antlab's ([`super::paper`]) and each of the paper's claims with the paired test
//! that decides it on this map; and the published numbers that cannot be right.

use super::Problem;
use super::compare::{Comparison, Contender};
use super::paired::{Metric, PairedTest, p_text, paired};
use super::paper::{
    self, Counterpart, Impossible, NOT_IMPLEMENTED, PaperRow, PaperTable, ShippedMap,
};
use crate::colony::Config;
use crate::colony::registry;
use serde_json::{Value as Json, json};

/// Below this two-sided p a paired test decides a claim.
pub const LEVEL: f64 = 0.05;

/// The parameters whose values the paper's tables state (M, K, α, β, ρ, Q and MsAACO's).
const TABLE_PARAMS: [&str; 10] = [
    "ants",
    "iterations",
    "alpha",
    "beta",
    "rho",
    "q",
    "q0_initial",
    "a",
    "w_hmax",
    "w_hmin",
];

/// The options that settle a point the paper leaves open or prints two ways, with what the
/// paper says (SPEC 3 decides each, and each is an option so the other reading can run).
const READINGS: [(&str, &str); 11] = [
    (
        "diagonal",
        "not stated; the MATLAB grid-ACO demo the paper's Eq. 1 follows links every free \
8-neighbour (`always`), so its A* lengths can differ from antlab's default `no-corner-cut`",
    ),
    (
        "eta_distance",
        "Eq. 3 prints d_ij, the step to the candidate (`step`); the paper's own ACO lengths \
(34.0416 = 10 + 17√2) suggest the distance from the candidate to T (`target`)",
    ),
    (
        "guidance_rule",
        "section 3.1 and Fig. 3: both signs agree (`both`, three of eight neighbours); \
Algorithm 1 line 39 reads as an OR (`either`)",
    ),
    (
        "guidance_reference",
        "section 3.1: the direction from S to T (`start`)",
    ),
    (
        "start_distance",
        "Eq. 6: d_Sj, the Euclidean distance from S (`euclidean`)",
    ),
    (
        "k",
        "Eq. 7's k is not given for MsAACO (Table 3 lists k = 0.9 for the comparators); \
antlab's default is 1",
    ),
    (
        "q0_schedule",
        "Eq. 10 as printed exceeds 1 for k ≥ 0.7K; `paper` reads it as (2k − 0.4K)/(2K)",
    ),
    (
        "deposit",
        "Eq. 4–5: every ant that reached T deposits (`all`); section 3.4 bases MsAACO on the \
max–min ant system, where only the best ant does",
    ),
    (
        "dead_end",
        "not stated; an ant with no candidate stops and deposits nothing in the MATLAB demo \
(`die`)",
    ),
    (
        "best_tiebreak",
        "not stated: among equally short paths antlab keeps the one with fewer turns",
    ),
    (
        "pheromone_bounds",
        "Eq. 12–13's bounds, for MsAACO (section 3.4)",
    ),
];

/// What the paper's table says of a row against an earlier one on a metric.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    Better,
    Worse,
    Same,
}

/// How a paired test on this map stands to a claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Judgement {
    /// The test finds the claimed difference (p < [`LEVEL`]), or an equality claim finds
    /// the two equal on every seed.
    Holds,
    /// No significant difference where the paper claims one.
    NotShown,
    /// Significant, the other way.
    Reversed,
    /// An equality claim with no significant difference (but not equal on every seed).
    NoDifference,
    /// An equality claim with a significant difference.
    Differs,
    /// Nothing to pair (a row missing, or no seed where both found the same length).
    NotTestable,
}

impl Judgement {
    pub fn text(self) -> &'static str {
        match self {
            Judgement::Holds => "holds",
            Judgement::NotShown => "not shown",
            Judgement::Reversed => "reversed",
            Judgement::NoDifference => "no difference found",
            Judgement::Differs => "differs",
            Judgement::NotTestable => "not testable",
        }
    }

    /// Judges `test` (row − earlier) against the paper's `direction`.
    pub fn of(direction: Direction, test: &PairedTest) -> Judgement {
        if test.n == 0 {
            return Judgement::NotTestable;
        }
        let w = &test.test;
        let significant = test.p() < LEVEL;
        let better = w.w_minus > w.w_plus;
        let worse = w.w_plus > w.w_minus;
        match direction {
            Direction::Same if test.ties == test.n => Judgement::Holds,
            Direction::Same if significant => Judgement::Differs,
            Direction::Same => Judgement::NoDifference,
            Direction::Better if significant && better => Judgement::Holds,
            Direction::Worse if significant && worse => Judgement::Holds,
            Direction::Better if significant && worse => Judgement::Reversed,
            Direction::Worse if significant && better => Judgement::Reversed,
            _ => Judgement::NotShown,
        }
    }
}

/// One claim of a paper table: `row` against `earlier` on `metric`, as the table's values
/// say, and what the paired test on this map found.
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    pub row: &'static str,
    pub earlier: &'static str,
    pub metric: Metric,
    /// The table's values of `row` and `earlier`, and the decimals it prints them with.
    pub paper: (f64, f64),
    pub decimals: usize,
    pub direction: Direction,
    /// The paired test of `row` against `earlier` (same seeds), when both ran.
    pub test: Option<PairedTest>,
    pub judgement: Judgement,
}

impl Claim {
    /// "aco1 is shorter than aco (mean length 32.3248 < 34.6274)", the values with the
    /// table's decimals.
    pub fn text(&self) -> String {
        let d = self.decimals;
        let (a, b) = (
            format!("{:.d$}", self.paper.0),
            format!("{:.d$}", self.paper.1),
        );
        let (what, better, worse, same) = match self.metric {
            Metric::Length => (
                "mean length",
                "is shorter than",
                "is longer than",
                "is as short as",
            ),
            Metric::Turns => (
                "turns",
                "has fewer turns than",
                "has more turns than",
                "has as many turns as",
            ),
            Metric::Convergence => (
                "mean convergence",
                "converges earlier than",
                "converges later than",
                "converges with",
            ),
        };
        let (verb, sign) = match self.direction {
            Direction::Better => (better, "<"),
            Direction::Worse => (worse, ">"),
            Direction::Same => (same, "="),
        };
        format!(
            "{} {verb} {} ({what} {a} {sign} {b})",
            self.row, self.earlier
        )
    }

    /// "9/1/10, p = 0.0117", or "—".
    pub fn test_text(&self) -> String {
        self.test.as_ref().map_or("—".into(), |t| {
            let of = if self.metric == Metric::Convergence {
                format!(" of {}", t.n)
            } else {
                String::new()
            };
            format!("{}/{}/{}{of}, {}", t.wins, t.losses, t.ties, p_text(t.p()))
        })
    }
}

/// antlab's values of one paper row on this map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    pub best: Option<f64>,
    pub mean: Option<f64>,
    pub turns: Option<usize>,
    pub conv_mean: Option<f64>,
    pub runs: usize,
    pub succeeded: usize,
}

/// A paper table beside antlab's rows on one map.
#[derive(Clone, Debug, PartialEq)]
pub struct Beside {
    pub table: &'static PaperTable,
    /// Per paper row, antlab's values (`None`: not implemented, or not among the presets).
    pub rows: Vec<(&'static PaperRow, Option<Measured>)>,
    /// The table's parameters that the report's presets do not share: (name, the
    /// table's value, the presets' values).
    pub params: Vec<(&'static str, String, String)>,
    pub claims: Vec<Claim>,
}

/// One map of the report and the paper's values for it.
#[derive(Clone, Debug, PartialEq)]
pub struct MapDifference {
    pub map: String,
    pub shipped: Option<&'static ShippedMap>,
    pub beside: Vec<Beside>,
}

/// The whole section.
#[derive(Clone, Debug, PartialEq)]
pub struct Differences {
    /// Every difference of this run, one sentence each.
    pub items: Vec<String>,
    /// Options that settle the paper's open points: (name, in force, the paper).
    pub readings: Vec<(&'static str, String, &'static str)>,
    pub maps: Vec<MapDifference>,
    /// The published numbers that cannot be right (when a paper table is shown).
    pub impossible: Vec<Impossible>,
}

/// The values of `name` across `contenders`, grouped: "1 (every preset)", "all (aco,
/// aco1); best-so-far (msaaco)"; only presets where it is active count.
fn in_force(name: &str, contenders: &[Contender]) -> Option<String> {
    in_force_of(
        name,
        contenders.iter().map(|c| (c.name.as_str(), &c.config)),
    )
}

/// [`in_force`] over (name, configuration) rows.
pub fn in_force_of<'a>(
    name: &str,
    rows: impl IntoIterator<Item = (&'a str, &'a Config)>,
) -> Option<String> {
    let spec = registry::find(name)?;
    let rows: Vec<(&str, &Config)> = rows.into_iter().collect();
    let mut groups: Vec<(String, Vec<&str>)> = Vec::new();
    for (row, config) in rows.iter().filter(|r| spec.is_active(r.1)) {
        let v = spec.get(config).to_string();
        match groups.iter_mut().find(|g| g.0 == v) {
            Some(g) => g.1.push(row),
            None => groups.push((v, vec![row])),
        }
    }
    match groups.as_slice() {
        [] => None,
        [(v, names)] if names.len() == rows.len() => Some(format!("{v} (every preset)")),
        _ => Some(
            groups
                .iter()
                .map(|(v, names)| format!("{v} ({})", names.join(", ")))
                .collect::<Vec<_>>()
                .join("; "),
        ),
    }
}

/// One line naming the reading of Eq. 3 in force in the rows without
/// `adaptive_heuristic` (where η = 1/d decides the walk), or `None` when every row has it:
/// "η = 1/d (Eq. 3) without adaptive_heuristic: eta_distance = step (aco, aco1) — d the
/// step to the candidate …".
pub fn eta_line<'a>(rows: impl IntoIterator<Item = (&'a str, &'a Config)>) -> Option<String> {
    let rows: Vec<(&str, &Config)> = rows.into_iter().collect();
    let off: Vec<(&str, &Config)> = rows
        .iter()
        .copied()
        .filter(|(_, c)| c.strategies.eta_reading().is_some())
        .collect();
    let values = in_force_of("eta_distance", off.iter().copied())?;
    let values = if off.len() == rows.len() {
        values
    } else {
        values.replace(
            " (every preset)",
            &format!(
                " ({})",
                off.iter().map(|r| r.0).collect::<Vec<_>>().join(", ")
            ),
        )
    };
    Some(format!(
        "η = 1/d (Eq. 3) in the rows without adaptive_heuristic: eta_distance = {values}; \
`step` is d_ij, the step to the candidate (1 or √2, Eq. 3 as printed), `target` the \
candidate's distance to T"
    ))
}

/// The table's parameters (its preset's) that some report preset does not share.
fn params_against(
    table: &PaperTable,
    contenders: &[Contender],
) -> Vec<(&'static str, String, String)> {
    let Some(preset) = crate::preset::builtin::builtin(table.params_preset) else {
        return Vec::new();
    };
    let theirs = preset.config();
    TABLE_PARAMS
        .iter()
        .filter_map(|&n| registry::find(n))
        .filter(|p| {
            contenders
                .iter()
                .any(|c| p.is_active(&c.config) && p.differs(&c.config, &theirs))
        })
        .map(|p| {
            (
                p.name,
                p.get(&theirs).to_string(),
                in_force(p.name, contenders).unwrap_or_default(),
            )
        })
        .collect()
}

fn measured(c: &Comparison, counterpart: Counterpart) -> Option<Measured> {
    match counterpart {
        Counterpart::Preset(name) => {
            let r = c.colonies.iter().find(|r| r.name == name)?;
            let s = &r.stats;
            Some(Measured {
                best: s.length.map(|l| l.best),
                mean: s.length.map(|l| l.mean),
                turns: s.best_path_turns,
                conv_mean: s.convergence.map(|c| c.mean),
                runs: s.runs,
                succeeded: s.succeeded,
            })
        }
        Counterpart::Baseline(algo) => {
            let b = c.baselines.iter().find(|b| b.algo == algo)?;
            let l = b.found.then_some(b.length);
            Some(Measured {
                best: l,
                mean: l,
                turns: b.found.then_some(b.turns),
                conv_mean: None,
                runs: 1,
                succeeded: usize::from(b.found),
            })
        }
        Counterpart::Missing => None,
    }
}

/// The paper's value of a row on a metric: the mean length where the table gives one (the
/// paired test compares the runs' lengths, which the mean sums up), else the best; the
/// turns of the best path; the mean convergence.
fn paper_value(r: &PaperRow, m: Metric) -> Option<f64> {
    match m {
        Metric::Length => r.mean.or(r.best),
        Metric::Turns => r.turns.map(|t| t as f64),
        Metric::Convergence => r.conv_mean,
    }
}

/// The table's claims among its colony rows: each against the one before it (Table 1's
/// strategies added one at a time), and MsAACO against every other, per metric the table
/// gives; each decided by the paired test of the two rows on this map.
fn claims(table: &PaperTable, c: &Comparison) -> Vec<Claim> {
    let colonies: Vec<&PaperRow> = table
        .rows
        .iter()
        .filter(|r| matches!(r.antlab, Counterpart::Preset(_)))
        .collect();
    let mut pairs: Vec<(&PaperRow, &PaperRow)> =
        colonies.windows(2).map(|w| (w[1], w[0])).collect();
    if let Some(last) = colonies.last() {
        for r in &colonies[..colonies.len().saturating_sub(2)] {
            pairs.push((last, r));
        }
    }
    let name = |r: &PaperRow| match r.antlab {
        Counterpart::Preset(n) => n,
        _ => r.name,
    };
    let runs = |n: &str| c.colonies.iter().find(|r| r.name == n).map(|r| &r.outcomes);
    let mut out = Vec::new();
    for (row, earlier) in pairs {
        let tested = runs(name(row))
            .zip(runs(name(earlier)))
            .and_then(|(b, a)| paired(a, b).ok());
        for m in Metric::ALL {
            let (Some(x), Some(y)) = (paper_value(row, m), paper_value(earlier, m)) else {
                continue;
            };
            let tol = if m == Metric::Length {
                0.5 * 10f64.powi(-(table.length_decimals as i32))
            } else {
                1e-9
            };
            let direction = if (x - y).abs() <= tol {
                Direction::Same
            } else if x < y {
                Direction::Better
            } else {
                Direction::Worse
            };
            let test = tested.as_ref().map(|p| *p.get(m));
            out.push(Claim {
                row: name(row),
                earlier: name(earlier),
                metric: m,
                paper: (x, y),
                decimals: match m {
                    Metric::Length => table.length_decimals,
                    Metric::Turns => 0,
                    Metric::Convergence => table.conv_decimals,
                },
                direction,
                judgement: test
                    .as_ref()
                    .map_or(Judgement::NotTestable, |t| Judgement::of(direction, t)),
                test,
            });
        }
    }
    out
}

/// What a report spec holds that the section needs.
#[derive(Clone, Copy, Debug)]
pub struct RunAtHand<'a> {
    pub maps: &'a [Problem],
    pub comparisons: &'a [&'a Comparison],
    pub contenders: &'a [Contender],
    pub runs: usize,
    pub sweep_runs: usize,
    pub sets: &'a [String],
}

/// Every difference of `run` from the paper's experiments.
pub fn differences(run: &RunAtHand<'_>) -> Differences {
    let maps: Vec<MapDifference> = run
        .maps
        .iter()
        .zip(run.comparisons)
        .map(|(p, c)| {
            let shipped = paper::shipped(p);
            let beside = shipped.map_or(Vec::new(), |s| {
                s.tables
                    .iter()
                    .map(|t| Beside {
                        table: t,
                        rows: t.rows.iter().map(|r| (r, measured(c, r.antlab))).collect(),
                        params: params_against(t, run.contenders),
                        claims: claims(t, c),
                    })
                    .collect()
            });
            MapDifference {
                map: p.name().to_string(),
                shipped,
                beside,
            }
        })
        .collect();
    let mut items = Vec::new();
    let (ours, theirs): (Vec<&MapDifference>, Vec<&MapDifference>) =
        maps.iter().partition(|m| m.shipped.is_none());
    if !theirs.is_empty() {
        let names: Vec<String> = theirs
            .iter()
            .map(|m| {
                let tables: Vec<&str> = m.beside.iter().map(|b| b.table.id).collect();
                format!(
                    "{} (in the style of the environment of {})",
                    m.map,
                    tables.join(" and ")
                )
            })
            .collect();
        items.push(format!(
            "Maps: {} {} antlab's own drawing{}, not the paper's map: the paper publishes its \
environments as figures only. The paper's values below come from its maps; antlab's from these.",
            names.join(", "),
            if theirs.len() == 1 { "is" } else { "are" },
            if theirs.len() == 1 { "" } else { "s" },
        ));
    }
    if !ours.is_empty() {
        let names: Vec<&str> = ours.iter().map(|m| m.map.as_str()).collect();
        items.push(format!(
            "Maps: {} {} not among the paper's environments: no paper values exist for {}.",
            names.join(", "),
            if ours.len() == 1 { "is" } else { "are" },
            if ours.len() == 1 { "it" } else { "them" },
        ));
    }
    items.push(format!(
        "Runs: each preset ran {} times per map (seeds from the report's seed); the paper ran \
each algorithm 10 times (Table 2) or 20 times (Tables 4–9), with seeds it does not give.",
        run.runs
    ));
    items.push(format!(
        "Sensitivity study: {} per value on the maps above; the paper's (section 3.6, \
Figs. 7–11) ran 10 per value on its Models 1 and 2 (Fig. 6).",
        if run.sweep_runs == 1 {
            "1 run".to_string()
        } else {
            format!("{} runs", run.sweep_runs)
        }
    ));
    let section36 = PaperTable {
        params_preset: "msaaco",
        ..paper::TABLE_2
    };
    let own = params_against(&section36, run.contenders);
    if own.is_empty() {
        items.push(
            "Parameters: section 3.6's (M = 50, K = 100, α = 1, β = 7, ρ = 0.2, Q = 1, \
q0_initial = 0.5, a = 1, w_hmax = 0.9, w_hmin = 0.2) for every preset. The paper's later \
experiments changed them: Table 4 ran Q = 2.5 (Table 3, preset `table3`), Tables 6 and 8 \
other sets (presets `table5`, `section4-5`)."
                .into(),
        );
    } else {
        let list: Vec<String> = own
            .iter()
            .map(|(n, paper, here)| format!("{n} {here} here, {paper} in section 3.6"))
            .collect();
        items.push(format!(
            "Parameters that differ from section 3.6's: {}.",
            list.join("; ")
        ));
    }
    if !run.sets.is_empty() {
        items.push(format!(
            "Overrides on every preset: {}.",
            run.sets
                .iter()
                .map(|s| format!("`--set {s}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    let files: Vec<&str> = run
        .contenders
        .iter()
        .filter(|c| c.file.is_some())
        .map(|c| c.name.as_str())
        .collect();
    if !files.is_empty() {
        items.push(format!(
            "Presets from files, which are none of the paper's variants: {}.",
            files.join(", ")
        ));
    }
    items.push(format!(
        "Comparators: antlab runs the baselines (A*, Dijkstra, BFS, best-first, JPS, Trace) \
and the Table 1 variants; it does not implement {}, so their rows of the paper's tables have \
no antlab value.",
        NOT_IMPLEMENTED.join(", ")
    ));
    let readings: Vec<(&'static str, String, &'static str)> = READINGS
        .iter()
        .filter_map(|&(name, paper)| Some((name, in_force(name, run.contenders)?, paper)))
        .collect();
    if let Some(eta) = eta_line(run.contenders.iter().map(|c| (c.name.as_str(), &c.config))) {
        items.push(format!("{eta}."));
    }
    items.push(
        "Readings: where the paper is ambiguous or silent, SPEC decides; the table below gives \
the reading in force in each preset and what the paper says."
            .into(),
    );
    let impossible = if theirs.is_empty() {
        Vec::new()
    } else {
        paper::impossibilities()
    };
    Differences {
        items,
        readings,
        maps,
        impossible,
    }
}

fn num(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".into(), |v| format!("{v:.digits$}"))
}

impl Differences {
    /// The section as Markdown (its `##` heading included).
    pub fn markdown(&self) -> String {
        let mut out = String::from("## How this differs from the paper\n\n");
        out += "These are antlab's runs of the paper's experiments (section 4), not a \
replication of its results:\n\n";
        for i in &self.items {
            out += &format!("- {i}\n");
        }
        out += "\n| option | in force | the paper |\n|---|---|---|\n";
        for (name, here, paper) in &self.readings {
            out += &format!("| `{name}` | {here} | {paper} |\n");
        }
        out += "\n";
        for m in &self.maps {
            for b in &m.beside {
                out += &beside_markdown(&m.map, b);
            }
        }
        if !self.impossible.is_empty() {
            out += "### Where the paper's numbers cannot be right\n\n";
            for i in &self.impossible {
                out += &format!("- {}: {}.\n", i.table, i.text);
            }
            out += "\n";
        }
        out
    }

    pub fn json(&self) -> Json {
        json!({
            "items": self.items,
            "readings": self.readings.iter().map(|(n, here, paper)| json!({
                "option": n, "in_force": here, "paper": paper,
            })).collect::<Vec<_>>(),
            "maps": self.maps.iter().map(|m| json!({
                "map": m.map,
                "shipped": m.shipped.map(|s| s.file),
                "paper_values": if m.shipped.is_some() {
                    json!(m.beside.iter().map(beside_json).collect::<Vec<_>>())
                } else {
                    json!("no paper values exist for this map")
                },
            })).collect::<Vec<_>>(),
            "impossible": self.impossible.iter().map(|i| json!({
                "table": i.table, "text": i.text,
            })).collect::<Vec<_>>(),
        })
    }
}

fn beside_markdown(map: &str, b: &Beside) -> String {
    let t = b.table;
    let d = t.length_decimals.max(4);
    let mut out = format!(
        "### {map} beside the paper's {} (section {})\n\nThe paper: {}, {} runs per algorithm, \
parameters of {}. antlab: {map}, the report's runs.",
        t.id, t.section, t.environment, t.runs, t.params_source
    );
    if !b.params.is_empty() {
        let list: Vec<String> = b
            .params
            .iter()
            .map(|(n, theirs, here)| format!("{n} {theirs} there, {here} here"))
            .collect();
        out += &format!(" Parameters that differ: {}.", list.join("; "));
    }
    out += "\n\n| algorithm | best length: paper | antlab | mean length: paper | antlab | \
turns of the best path: paper | antlab | mean convergence: paper | antlab |\n\
|---|---|---|---|---|---|---|---|---|\n";
    for (r, m) in &b.rows {
        let label = match r.antlab {
            Counterpart::Preset(n) => format!("{} (`{n}`)", r.name),
            Counterpart::Baseline(a) => format!("{} (`{}`)", r.name, a.name()),
            Counterpart::Missing => format!("{} (not in antlab)", r.name),
        };
        let here = |f: fn(&Measured) -> Option<f64>, digits| {
            m.as_ref().map_or("—".into(), |m| num(f(m), digits))
        };
        out += &format!(
            "| {label} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            num(r.best, t.length_decimals),
            here(|m| m.best, d),
            num(r.mean, t.length_decimals),
            here(|m| m.mean, d),
            r.turns.map_or("—".into(), |t| t.to_string()),
            m.and_then(|m| m.turns)
                .map_or("—".into(), |t| t.to_string()),
            num(r.conv_mean, t.conv_decimals),
            here(|m| m.conv_mean, 2),
        );
    }
    for n in t.notes {
        out += &format!("\nNote: {n}.\n");
    }
    if !b.claims.is_empty() {
        out += &format!(
            "\nThe paper's claims on {}'s values, each decided on {map} by the paired test of \
the two presets (the same seeds: wins/losses/ties of the first, the two-sided Wilcoxon \
signed-rank p; convergence over the seeds where both found the same length; p < {LEVEL} \
decides):\n\n| claim ({}) | paired test | on {map} |\n|---|---|---|\n",
            t.id, t.id
        );
        for c in &b.claims {
            out += &format!(
                "| {} | {} | {} |\n",
                c.text(),
                c.test_text(),
                c.judgement.text()
            );
        }
    }
    out += "\n";
    out
}

fn beside_json(b: &Beside) -> Json {
    let t = b.table;
    json!({
        "table": t.id,
        "section": t.section,
        "environment": t.environment,
        "runs": t.runs,
        "parameters": t.params_source,
        "parameters_that_differ": b.params.iter().map(|(n, theirs, here)| json!({
            "param": n, "paper": theirs, "here": here,
        })).collect::<Vec<_>>(),
        "rows": b.rows.iter().map(|(r, m)| json!({
            "paper_name": r.name,
            "antlab": match r.antlab {
                Counterpart::Preset(n) => json!(n),
                Counterpart::Baseline(a) => json!(a.name()),
                Counterpart::Missing => Json::Null,
            },
            "paper": {
                "best_length": r.best, "mean_length": r.mean, "std_length": r.std,
                "turns": r.turns, "convergence_best": r.conv_best,
                "convergence_mean": r.conv_mean, "convergence_std": r.conv_std,
            },
            "measured": m.map(|m| json!({
                "best_length": m.best, "mean_length": m.mean, "turns": m.turns,
                "convergence_mean": m.conv_mean, "runs": m.runs, "succeeded": m.succeeded,
            })),
        })).collect::<Vec<_>>(),
        "notes": t.notes,
        "claims": b.claims.iter().map(|c| json!({
            "claim": c.text(),
            "row": c.row,
            "against": c.earlier,
            "metric": c.metric.name(),
            "paper": [c.paper.0, c.paper.1],
            "test": c.test,
            "judgement": c.judgement.text(),
        })).collect::<Vec<_>>(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::paired::SignedRank;

    fn test(n: usize, wins: usize, losses: usize, p: f64, w_plus: f64, w_minus: f64) -> PairedTest {
        PairedTest {
            n,
            test: SignedRank {
                p,
                method: crate::experiment::paired::Method::Exact,
                n: wins + losses,
                w_plus,
                w_minus,
            },
            wins,
            losses,
            ties: n - wins - losses,
            left_out: None,
        }
    }

    #[test]
    fn a_claim_holds_only_when_the_test_finds_it() {
        let better = test(20, 15, 1, 0.001, 2.0, 134.0);
        let worse = test(20, 1, 15, 0.001, 134.0, 2.0);
        let unclear = test(20, 6, 5, 0.8, 30.0, 36.0);
        let equal = test(20, 0, 0, 1.0, 0.0, 0.0);
        use Direction::*;
        use Judgement::*;
        assert_eq!(Judgement::of(Better, &better), Holds);
        assert_eq!(Judgement::of(Better, &worse), Reversed);
        assert_eq!(Judgement::of(Better, &unclear), NotShown);
        assert_eq!(Judgement::of(Worse, &worse), Holds);
        assert_eq!(Judgement::of(Same, &equal), Holds);
        assert_eq!(Judgement::of(Same, &unclear), NoDifference);
        assert_eq!(Judgement::of(Same, &better), Differs);
        assert_eq!(
            Judgement::of(Better, &test(0, 0, 0, 1.0, 0.0, 0.0)),
            NotTestable
        );
    }

    #[test]
    fn table_2_claims_pair_each_variant_with_the_one_before_and_msaaco_with_all() {
        let c = Comparison {
            rule: crate::grid::Diagonal::NoCornerCut,
            baselines: Vec::new(),
            colonies: Vec::new(),
            optimum: super::super::Optimum {
                length: None,
                turns: None,
            },
            runs: 0,
            seed: 1,
            interrupted: false,
            reference: None,
        };
        let claims = claims(&paper::TABLE_2, &c);
        let pairs: Vec<(&str, &str)> = claims
            .iter()
            .filter(|c| c.metric == Metric::Length)
            .map(|c| (c.row, c.earlier))
            .collect();
        assert_eq!(
            pairs,
            [
                ("aco1", "aco"),
                ("aco2", "aco1"),
                ("aco3", "aco2"),
                ("msaaco", "aco3"),
                ("msaaco", "aco"),
                ("msaaco", "aco1"),
                ("msaaco", "aco2"),
            ]
        );
        // The table's own directions: ACO3 converges later than ACO2 (27 > 22), has the
        // same best length (31.5563).
        let find = |row: &str, earlier: &str, m: Metric| {
            claims
                .iter()
                .find(|c| c.row == row && c.earlier == earlier && c.metric == m)
                .unwrap()
        };
        assert_eq!(
            find("aco3", "aco2", Metric::Convergence).direction,
            Direction::Worse
        );
        assert_eq!(
            find("aco3", "aco2", Metric::Length).direction,
            Direction::Same
        );
        assert_eq!(
            find("aco1", "aco", Metric::Turns).direction,
            Direction::Better
        );
        assert_eq!(
            find("aco1", "aco", Metric::Length).text(),
            "aco1 is shorter than aco (mean length 32.3248 < 34.6274)"
        );
        // Without the rows, nothing is tested.
        assert!(claims.iter().all(|c| c.judgement == Judgement::NotTestable));
    }
}

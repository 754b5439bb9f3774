//! The winner against the base, map by map: on every race map and every holdout map, both
//! sides' success rate, mean gap above A*, mean turns and cost, the seed-by-seed paired test,
//! and whether the winner is worse there (a regression). A pooled summary over all maps
//! can hide a map class where the tuned preset is much worse; this names each such map.
//!
//! The rule: the winner regresses on a map when it finds a path on fewer runs than the base,
//! or at a success rate no lower has a higher mean gap of its found paths (more than
//! 1e-9 percentage points: the tune's own first two objectives). The paired length test says
//! whether that difference is beyond the seeds' noise; a regression is reported whatever its
//! p, with the p beside it, because a map the tune was not meant to lose is worth a look
//! either way.

use super::MapResult;
use crate::experiment::RunOutcome;
use crate::experiment::paired::{self, Paired, p_text};
use crate::experiment::table::{Table, num, percent};
use serde_json::{Value as Json, json};

/// Where a map belongs: the race's own maps or the holdout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapSet {
    Race,
    Holdout,
}

impl MapSet {
    pub fn name(self) -> &'static str {
        match self {
            MapSet::Race => "race",
            MapSet::Holdout => "holdout",
        }
    }
}

/// Why a map is a regression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Worse {
    /// The winner found a path on fewer runs.
    Success,
    /// At a success rate no lower, the winner's mean gap is higher.
    Gap,
}

/// The winner against the base on one map.
#[derive(Clone, Debug, PartialEq)]
pub struct MapCheck {
    pub set: MapSet,
    pub base: MapResult,
    pub winner: MapResult,
    /// Seed by seed, the winner as the row and the base as the reference (`None` when a
    /// side ran one seed twice, which the tune never does).
    pub paired: Option<Paired>,
    pub worse: Option<Worse>,
}

/// Gaps closer than this (percentage points) are equal: sums in another order.
const GAP_EPS: f64 = 1e-9;

impl MapCheck {
    /// `base_runs` and `winner_runs`: both sides' runs on one map, with the same seeds.
    pub fn of(
        set: MapSet,
        base: MapResult,
        winner: MapResult,
        base_runs: &[RunOutcome],
        winner_runs: &[RunOutcome],
    ) -> MapCheck {
        let worse = if winner.success_rate() < base.success_rate() {
            Some(Worse::Success)
        } else {
            match (winner.mean_gap, base.mean_gap) {
                (Some(w), Some(b)) if w > b + GAP_EPS => Some(Worse::Gap),
                _ => None,
            }
        };
        MapCheck {
            set,
            paired: paired::paired(base_runs, winner_runs).ok(),
            base,
            winner,
            worse,
        }
    }

    pub fn regression(&self) -> bool {
        self.worse.is_some()
    }

    /// The length test's two-sided p (failures worse than any path).
    pub fn length_p(&self) -> Option<f64> {
        self.paired.as_ref().map(|p| p.length.p())
    }

    /// "holdout map.txt: gap 13.20 % against the base's 1.10 % (longer on 18, shorter on
    /// 2, the same on 0 of 20 seeds, p = 0.000132)".
    pub fn regression_text(&self) -> String {
        let what = match self.worse {
            Some(Worse::Success) => format!(
                "success {} against the base's {}",
                percent(self.winner.success_rate()),
                percent(self.base.success_rate())
            ),
            _ => format!(
                "gap {} % against the base's {} %",
                num(self.winner.mean_gap, 2),
                num(self.base.mean_gap, 2)
            ),
        };
        let test = self.paired.as_ref().map_or(String::new(), |p| {
            let t = &p.length;
            format!(
                " (length: longer on {}, shorter on {}, the same on {} of {} seeds, {})",
                t.losses,
                t.wins,
                t.ties,
                t.n,
                p_text(t.p())
            )
        });
        format!("{} {}: {what}{test}", self.set.name(), self.winner.map)
    }
}

/// One [`MapCheck`] per map: `base_runs[map]` and `winner_runs[map]` with the same seeds.
pub fn check_maps(
    set: MapSet,
    base: &[MapResult],
    winner: &[MapResult],
    base_runs: &[Vec<RunOutcome>],
    winner_runs: &[Vec<RunOutcome>],
) -> Vec<MapCheck> {
    base.iter()
        .zip(winner)
        .zip(base_runs.iter().zip(winner_runs))
        .map(|((b, w), (br, wr))| MapCheck::of(set, b.clone(), w.clone(), br, wr))
        .collect()
}

/// The summary's first line(s): every regression, or that there is none.
pub fn regressions_text(checks: &[MapCheck]) -> String {
    let worse: Vec<&MapCheck> = checks.iter().filter(|c| c.regression()).collect();
    if worse.is_empty() {
        return format!(
            "no regression: on each of the {} map(s) the winner finds a path as often as the \
base and its mean gap is no higher\n",
            checks.len()
        );
    }
    let mut out = format!(
        "REGRESSIONS: the winner is worse than the base on {} of {} map(s):\n",
        worse.len(),
        checks.len()
    );
    for c in worse {
        out += &format!("  {}\n", c.regression_text());
    }
    out
}

/// The per-map table: both sides' success, gap, turns and cost, the paired length test
/// and the regression flag.
pub fn checks_table(base_label: &str, checks: &[MapCheck]) -> String {
    let b = |what: &str| format!("{base_label} {what}");
    let header = [
        "map".to_string(),
        "set".into(),
        b("success"),
        "winner success".into(),
        b("gap %"),
        "winner gap %".into(),
        b("turns"),
        "winner turns".into(),
        b("moves/run"),
        "winner moves/run".into(),
        "length W/L/T".into(),
        "p".into(),
        "regression".into(),
    ];
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut table = Table::new(&header, 2);
    for c in checks {
        let (wlt, p) = c.paired.as_ref().map_or(("—".into(), "—".into()), |p| {
            let t = &p.length;
            (
                format!("{}/{}/{}", t.wins, t.losses, t.ties),
                paired::p_digits(t.p()),
            )
        });
        table.push(vec![
            c.winner.map.clone(),
            c.set.name().into(),
            percent(c.base.success_rate()),
            percent(c.winner.success_rate()),
            num(c.base.mean_gap, 2),
            num(c.winner.mean_gap, 2),
            num(c.base.mean_turns, 2),
            num(c.winner.mean_turns, 2),
            format!("{:.0}", c.base.moves_per_run),
            format!("{:.0}", c.winner.moves_per_run),
            wlt,
            p,
            match c.worse {
                Some(Worse::Success) => "REGRESSION (success)".into(),
                Some(Worse::Gap) => "REGRESSION (gap)".into(),
                None => String::new(),
            },
        ]);
    }
    format!(
        "the winner against the base, map by map (W/L/T: seeds where the winner's path is \
shorter / longer / the same, a failure longer than any path; p: two-sided Wilcoxon \
signed-rank):\n{}",
        table.render()
    )
}

/// The per-map checks as JSON (`per_map`).
pub fn checks_json(checks: &[MapCheck]) -> Json {
    let side = |r: &MapResult| {
        json!({
            "runs": r.runs,
            "success_rate": r.success_rate(),
            "mean_gap_percent": r.mean_gap,
            "mean_turns": r.mean_turns,
            "moves_per_run": r.moves_per_run,
            "seconds_per_run": r.seconds_per_run,
        })
    };
    checks
        .iter()
        .map(|c| {
            json!({
                "map": c.winner.map,
                "set": c.set.name(),
                "optimum": c.winner.optimum,
                "base": side(&c.base),
                "winner": side(&c.winner),
                "paired": c.paired.as_ref().map(|p| json!({
                    "seeds": p.seeds,
                    "length": p.length,
                    "turns": p.turns,
                })),
                "regression": c.regression(),
                "worse_on": match c.worse {
                    Some(Worse::Success) => json!("success"),
                    Some(Worse::Gap) => json!("gap"),
                    None => Json::Null,
                },
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(seed: u64, length: Option<f64>) -> RunOutcome {
        RunOutcome {
            seed,
            found: length.is_some(),
            length,
            turns: length.map(|_| 3),
            convergence: length.map(|_| 1),
            seconds: 0.0,
            moves: 0,
            curve: None,
        }
    }

    fn result(runs: &[RunOutcome], optimum: f64) -> MapResult {
        let found: Vec<f64> = runs.iter().filter_map(|o| o.length).collect();
        let gaps: Vec<f64> = found
            .iter()
            .map(|l| (l - optimum) / optimum * 100.0)
            .collect();
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        MapResult {
            map: "m".into(),
            optimum: Some(optimum),
            runs: runs.len(),
            found: found.len(),
            mean_gap: mean(&gaps),
            mean_length: mean(&found),
            mean_turns: mean(&vec![3.0; found.len()]),
            seconds_per_run: 0.0,
            moves_per_run: 0.0,
        }
    }

    fn check(base: &[RunOutcome], winner: &[RunOutcome]) -> MapCheck {
        MapCheck::of(
            MapSet::Holdout,
            result(base, 10.0),
            result(winner, 10.0),
            base,
            winner,
        )
    }

    #[test]
    fn a_longer_or_less_often_found_path_is_a_regression_and_an_equal_one_is_not() {
        let base: Vec<RunOutcome> = (0..6).map(|s| run(s, Some(10.0))).collect();
        let longer: Vec<RunOutcome> = (0..6).map(|s| run(s, Some(12.0))).collect();
        let c = check(&base, &longer);
        assert_eq!(c.worse, Some(Worse::Gap));
        let p = c.paired.as_ref().unwrap();
        assert_eq!((p.length.wins, p.length.losses), (0, 6));
        assert!(c.regression_text().contains("longer on 6, shorter on 0"));
        assert!(regressions_text(&[c]).starts_with("REGRESSIONS"));

        let mut failing = base.clone();
        failing[0] = run(0, None);
        assert_eq!(check(&base, &failing).worse, Some(Worse::Success));
        // The other way round: the base fails, the winner is better.
        assert_eq!(check(&failing, &base).worse, None);

        let same = check(&base, &base);
        assert!(!same.regression());
        assert!(regressions_text(&[same]).starts_with("no regression"));
    }

    #[test]
    fn the_json_flags_each_map_and_carries_the_paired_test() {
        let base: Vec<RunOutcome> = (0..4).map(|s| run(s, Some(10.0))).collect();
        let longer: Vec<RunOutcome> = (0..4).map(|s| run(s, Some(11.0))).collect();
        let v = checks_json(&[check(&base, &longer), check(&base, &base)]);
        assert_eq!(v[0]["regression"], true);
        assert_eq!(v[0]["worse_on"], "gap");
        assert_eq!(v[0]["paired"]["length"]["losses"], 4);
        assert_eq!(v[1]["regression"], false);
        assert_eq!(v[1]["set"], "holdout");
    }
}

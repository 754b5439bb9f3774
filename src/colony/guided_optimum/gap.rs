//! The gap split: how much of a colony's gap to A* is structural and how much the search's.

use super::GuidedOutcome;
use std::fmt;

/// How far a colony's best path is above A*, and how much of that gap no colony under the
/// same guidance and `die` could close (structural: A* → guided optimum) and how much is
/// the search's (guided optimum → colony). Percentages are of the A* length; a range when
/// the guided optimum is only bounded. `Display` gives the sentence the user reads.
#[derive(Clone, Debug, PartialEq)]
pub struct GapSplit {
    /// The colony above A*, in % (`None`: the colony found no path).
    pub above_astar: Option<f64>,
    /// The structural part in %, as [low, high] (equal when the guided optimum is exact).
    pub structural: Option<[f64; 2]>,
    /// The search's part in %, as [low, high].
    pub search: Option<[f64; 2]>,
    text: String,
}

impl fmt::Display for GapSplit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

/// Relative tolerance for "equal lengths" (lengths are sums of 1 and √2).
const SAME: f64 = 1e-9;

fn pct(x: f64) -> String {
    format!("{x:.2} %")
}

/// A bound's range of the structural gap wider than this share of the whole gap is shown
/// as unknown rather than as a range.
pub const LOOSE: f64 = 0.5;

/// Splits a colony's gap to A* (`astar`, the shortest length; > 0) using the guided optimum
/// (`None` when it was not computed) — e.g. "3.73 % above A*, all of it structural (guided
/// optimum 39.3137)" or "1.20 % above A*, 0 % structural: a search gap". A colony below the
/// guided optimum is possible only when it does not walk under guidance and `die` (e.g.
/// `dead_end = backtrack`), and the text says so.
pub fn gap_split(astar: f64, guided: Option<&GuidedOutcome>, colony: Option<f64>) -> GapSplit {
    let rel = |len: f64| (len - astar) / astar * 100.0;
    let same = |x: f64, y: f64| (x - y).abs() <= SAME * astar.max(1.0);
    let mut split = GapSplit {
        above_astar: colony.map(rel),
        structural: None,
        search: None,
        text: String::new(),
    };
    let Some(c) = colony else {
        split.text = match guided {
            None => "no path found".into(),
            Some(GuidedOutcome::EveryWalkDies) => {
                split.structural = Some([f64::INFINITY; 2]);
                "no path: every guided walk dies here (structural; try dead_end = backtrack)".into()
            }
            Some(o) => match o.walk() {
                Some(w) => format!(
                    "no path found, though a guided walk of {:.4} exists: a search failure",
                    w.length
                ),
                None => format!(
                    "no path found; the guided optimum is at least {:.4} (its budget ran out \
                     before deciding whether any guided walk reaches T)",
                    o.lower_bound().unwrap_or(astar)
                ),
            },
        };
        return split;
    };
    let total = rel(c);
    let above = if same(c, astar) {
        "0.00 % above A*".to_string()
    } else {
        format!("{} above A*", pct(total))
    };
    split.text = match guided {
        None => above,
        Some(GuidedOutcome::EveryWalkDies) => format!(
            "{above}, though every guided walk dies under dead_end = die: this colony does \
             not walk under guidance and die"
        ),
        Some(GuidedOutcome::Exact(w)) if c < w.length && !same(c, w.length) => format!(
            "{above}, below the guided optimum {:.4}: this colony does not walk under \
             guidance and dead_end = die",
            w.length
        ),
        Some(GuidedOutcome::Exact(w)) => {
            let s = if same(w.length, astar) {
                0.0
            } else {
                rel(w.length)
            };
            let r = if same(c, w.length) { 0.0 } else { total - s };
            split.structural = Some([s; 2]);
            split.search = Some([r; 2]);
            match (s > 0.0, r > 0.0) {
                (false, false) => format!("{above}: a shortest path"),
                (true, false) => format!(
                    "{above}, all of it structural (guided optimum {:.4})",
                    w.length
                ),
                (false, true) => format!("{above}, 0 % structural: a search gap"),
                (true, true) => format!(
                    "{above}: {} structural (guided optimum {:.4}), {} search",
                    pct(s),
                    w.length,
                    pct(r)
                ),
            }
        }
        Some(GuidedOutcome::Bound { lower_bound, best }) => {
            let lb = *lower_bound;
            if c < lb && !same(c, lb) {
                format!(
                    "{above}, below the guided optimum's proven bound {lb:.4}: this colony \
                     does not walk under guidance and dead_end = die"
                )
            } else {
                // The optimum lies in [lb, min(best, c)]: the colony's own path is a
                // guided walk when it walks under guidance and die.
                let ub = best.as_ref().map_or(c, |w| w.length.min(c));
                let lo = rel(lb).max(0.0);
                let hi = rel(ub).max(lo);
                split.structural = Some([lo, hi]);
                split.search = Some([total - hi, total - lo]);
                // A range over more than half the gap ("4.32 % to 1659.91 %") says nothing
                // about which part dominates: the text says so instead of printing it (the
                // bounds stay in `structural` and `search`).
                if hi - lo > LOOSE * total {
                    format!(
                        "{above}, structural share unknown (search ran out: the guided \
                         optimum is at least {lb:.4}, its budget ran out before settling it)"
                    )
                } else {
                    format!(
                        "{above}, {} to {} structural (guided optimum between {lb:.4} and \
                         {ub:.4}: its budget ran out)",
                        pct(lo),
                        pct(hi)
                    )
                }
            }
        }
    };
    split
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colony::GuidedWalk;

    fn exact(length: f64) -> GuidedOutcome {
        GuidedOutcome::Exact(GuidedWalk {
            length,
            path: Vec::new(),
        })
    }

    #[test]
    fn gap_split_all_structural() {
        let s = gap_split(37.899495, Some(&exact(39.313708)), Some(39.313708));
        assert_eq!(
            s.to_string(),
            "3.73 % above A*, all of it structural (guided optimum 39.3137)"
        );
        let [lo, hi] = s.structural.unwrap();
        assert!((lo - 3.7313).abs() < 1e-3 && lo == hi);
        assert_eq!(s.search, Some([0.0, 0.0]));
    }

    #[test]
    fn gap_split_search_gap() {
        let s = gap_split(29.798990, Some(&exact(29.798990)), Some(30.156)).to_string();
        assert_eq!(s, "1.20 % above A*, 0 % structural: a search gap");
    }

    #[test]
    fn gap_split_both_parts() {
        let s = gap_split(100.0, Some(&exact(103.0)), Some(105.0));
        assert_eq!(
            s.to_string(),
            "5.00 % above A*: 3.00 % structural (guided optimum 103.0000), 2.00 % search"
        );
        assert_eq!(s.above_astar, Some(5.0));
    }

    #[test]
    fn gap_split_at_astar() {
        let s = gap_split(28.627417, Some(&exact(28.627417)), Some(28.627417));
        assert_eq!(s.to_string(), "0.00 % above A*: a shortest path");
    }

    #[test]
    fn gap_split_every_walk_dies() {
        let dies = GuidedOutcome::EveryWalkDies;
        assert_eq!(
            gap_split(42.24, Some(&dies), None).to_string(),
            "no path: every guided walk dies here (structural; try dead_end = backtrack)"
        );
        // A path anyway: the colony did not walk under guidance and die.
        let s = gap_split(42.24, Some(&dies), Some(44.0)).to_string();
        assert!(
            s.starts_with("4.17 % above A*") && s.contains("not walk under"),
            "{s}"
        );
    }

    #[test]
    fn gap_split_below_the_guided_optimum() {
        // dead_end = backtrack can beat the guided optimum (defined under die).
        let s = gap_split(26.899495, Some(&exact(34.071068)), Some(27.5)).to_string();
        assert!(s.contains("below the guided optimum 34.0711"), "{s}");
    }

    #[test]
    fn gap_split_with_a_bound() {
        let bound = GuidedOutcome::Bound {
            lower_bound: 155.0,
            best: None,
        };
        let s = gap_split(150.0, Some(&bound), Some(160.0));
        assert_eq!(
            s.to_string(),
            "6.67 % above A*, 3.33 % to 6.67 % structural (guided optimum between 155.0000 \
             and 160.0000: its budget ran out)"
        );
        // The bound far below the colony's length: the split is unknown, not a range.
        let loose = gap_split(150.0, Some(&bound), Some(300.0));
        assert_eq!(
            loose.to_string(),
            "100.00 % above A*, structural share unknown (search ran out: the guided \
             optimum is at least 155.0000, its budget ran out before settling it)"
        );
        let [lo, hi] = loose.structural.unwrap();
        assert!(lo < 4.0 && hi == 100.0, "{lo} {hi}");
        assert_eq!(
            gap_split(150.0, Some(&bound), None).to_string(),
            "no path found; the guided optimum is at least 155.0000 (its budget ran out \
             before deciding whether any guided walk reaches T)"
        );
    }

    #[test]
    fn gap_split_without_the_guided_optimum() {
        assert_eq!(
            gap_split(10.0, None, Some(11.0)).to_string(),
            "10.00 % above A*"
        );
        assert_eq!(gap_split(10.0, None, None).to_string(), "no path found");
        assert_eq!(
            gap_split(10.0, Some(&exact(10.5)), None).to_string(),
            "no path found, though a guided walk of 10.5000 exists: a search failure"
        );
    }
}

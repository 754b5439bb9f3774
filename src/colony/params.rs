//! The colony's numbers, switches and options as types, named as SPEC 6 names them. Their
//! ranges, meanings and every other fact about a name live in [`super::registry`], which
//! validates them once, at the edge (preset, CLI, TUI); the engine trusts what it is given.

use crate::grid::Diagonal;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;
use thiserror::Error;

/// The numeric parameters of section 3.6 and SPEC 6. Defaults are the paper's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// M: ants per iteration.
    pub ants: usize,
    /// K: iterations.
    pub iterations: usize,
    /// α: pheromone exponent (Eq. 2).
    pub alpha: f64,
    /// β: heuristic exponent (Eq. 2).
    pub beta: f64,
    /// ρ: evaporation factor (Eq. 4).
    pub rho: f64,
    /// Q: pheromone intensity (Eq. 5).
    pub q: f64,
    /// q0_initial: initial threshold of the pseudo-random proportional rule (Eq. 10).
    pub q0_initial: f64,
    /// a: turning factor weight (Eq. 6).
    pub a: f64,
    /// w_hmax: upper weight of d_jT (Eq. 7).
    pub w_hmax: f64,
    /// w_hmin: lower weight of d_jT (Eq. 7).
    pub w_hmin: f64,
    /// k: weight coefficient of Eq. 7 (not given for MsAACO in the paper: 1.0).
    pub k: f64,
    /// z: τ_min = τ_max / z (Eq. 13).
    pub z: f64,
    /// n: k0 = n·K, where the q0 schedule turns (Eq. 10).
    pub n: f64,
    /// Which diagonal steps are allowed (SPEC 1), for the colony and every baseline.
    pub diagonal: Diagonal,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            ants: 50,
            iterations: 100,
            alpha: 1.0,
            beta: 7.0,
            rho: 0.2,
            q: 1.0,
            q0_initial: 0.5,
            a: 1.0,
            w_hmax: 0.9,
            w_hmin: 0.2,
            k: 1.0,
            z: 400.0,
            n: 0.7,
            diagonal: Diagonal::NoCornerCut,
        }
    }
}

/// A parameter outside its allowed range.
#[derive(Clone, Debug, Error, PartialEq)]
#[error("{field} = {value}: {allowed}")]
pub struct ParamError {
    pub field: &'static str,
    pub value: String,
    pub allowed: String,
}

/// Declares an option enum with its SPEC names (kebab-case on the command line, snake_case
/// in RON), `Display`, `FromStr` and the list of its values.
macro_rules! option_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $variant:ident => $text:literal),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
        #[serde(rename_all = "snake_case")]
        pub enum $name { $($(#[$vm])* $variant),+ }

        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$variant),+];
            /// The command-line names of [`Self::ALL`], in order.
            pub const NAMES: &'static [&'static str] = &[$($text),+];

            pub const fn name(self) -> &'static str {
                match self { $($name::$variant => $text),+ }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl FromStr for $name {
            type Err = String;

            fn from_str(s: &str) -> Result<Self, String> {
                let norm = s.trim().replace('_', "-");
                $name::ALL.iter().copied().find(|v| v.name() == norm).ok_or_else(|| {
                    let names: Vec<&str> = $name::ALL.iter().map(|v| v.name()).collect();
                    format!("unknown value {s:?} (expected {})", names.join(", "))
                })
            }
        }
    };
}

option_enum!(
    /// How direction guidance combines the two axes (3.1).
    GuidanceRule {
        /// dx·sx ≥ 0 and dy·sy ≥ 0: three of eight moves for a diagonal S→T (text, Fig. 3).
        Both => "both",
        /// Algorithm 1 line 39 read literally: dx·sx > 0 or dy·sy > 0.
        Either => "either",
    }
);

option_enum!(
    /// What the guiding direction points from.
    GuidanceReference {
        /// From S to T (the paper).
        Start => "start",
        /// From the ant's current cell to T.
        Current => "current",
    }
);

option_enum!(
    /// What d_Sj means in Eq. 6.
    StartDistance {
        /// Euclidean distance from S to candidate j (the paper).
        Euclidean => "euclidean",
        /// Length the ant has travelled so far plus the step to j.
        Travelled => "travelled",
    }
);

option_enum!(
    /// What d means in Eq. 3's η = 1/d, the heuristic without `adaptive_heuristic` (SPEC 3,
    /// strategy 2).
    EtaDistance {
        /// d_ij, the step from i to candidate j (1 or √2): Eq. 3 as printed.
        Step => "step",
        /// d_jT, the distance from candidate j to T: most grid-ACO codes' reading.
        Target => "target",
    }
);

option_enum!(
    /// How q0 changes over the iterations (Eq. 10).
    Q0Schedule {
        /// Eq. 10 with the second branch read as (2k − 0.4K)/(2K)·q0_initial.
        Paper => "paper",
        /// q0 = q0_initial throughout.
        Constant => "constant",
        /// q0 = (K − k)/K · q0_initial throughout (Eq. 10's first branch alone).
        Linear => "linear",
    }
);

option_enum!(
    /// Which ants deposit pheromone after an iteration (Eq. 4–5 or max–min).
    Deposit {
        /// Every ant that reached T (Eq. 4–5 as printed).
        All => "all",
        /// Only the iteration's best ant.
        IterationBest => "iteration-best",
        /// Only the best path found so far (max–min ant system).
        BestSoFar => "best-so-far",
    }
);

option_enum!(
    /// What an ant with no candidate does.
    DeadEnd {
        /// It dies: deposits nothing and is counted.
        Die => "die",
        /// It steps back and marks the dead end (still never revisits a cell).
        Backtrack => "backtrack",
    }
);

option_enum!(
    /// Which of two best paths of equal length (within 1e-9) is kept, for the iteration
    /// best and the best so far (SPEC 3).
    BestTiebreak {
        /// The one with fewer turns (then the earlier one).
        FewerTurns => "fewer-turns",
        /// The earlier one: the lower ant index, the earlier iteration.
        First => "first",
    }
);

impl BestTiebreak {
    /// True when a path of (`length`, `turns`) replaces the kept one of (`best_length`,
    /// `best_turns`) under this rule. `turns` is only asked for on a tie, so the caller
    /// can count them lazily.
    pub fn replaces(
        self,
        length: f64,
        turns: impl FnOnce() -> usize,
        best_length: f64,
        best_turns: impl FnOnce() -> usize,
    ) -> bool {
        if length < best_length - 1e-9 {
            return true;
        }
        self == BestTiebreak::FewerTurns && length <= best_length + 1e-9 && turns() < best_turns()
    }
}

/// The four strategies and their options (SPEC 3). The default is MsAACO.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Strategies {
    /// Strategy 1 (3.1).
    pub direction_guidance: bool,
    /// Strategy 2 (3.2, Eq. 6–8).
    pub adaptive_heuristic: bool,
    /// Strategy 3 (3.3, Eq. 9–10).
    pub deterministic_transition: bool,
    /// Strategy 4 (3.4, Eq. 11).
    pub nonuniform_pheromone: bool,
    /// Clamp τ to [τ_min, τ_max] after every update (Eq. 12–13).
    pub pheromone_bounds: bool,
    pub guidance_rule: GuidanceRule,
    pub guidance_reference: GuidanceReference,
    pub start_distance: StartDistance,
    pub q0_schedule: Q0Schedule,
    pub deposit: Deposit,
    pub dead_end: DeadEnd,
    pub best_tiebreak: BestTiebreak,
    /// What d is in η = 1/d (Eq. 3) when `adaptive_heuristic` is off.
    pub eta_distance: EtaDistance,
}

impl Strategies {
    /// The reading of Eq. 3 in force: `None` when `adaptive_heuristic` is on (η' of Eq. 6
    /// replaces η, and `eta_distance` is read nowhere). For the outputs that say which
    /// reading a result rests on (`compare`, `report`, the workbench's panel).
    pub fn eta_reading(&self) -> Option<EtaDistance> {
        (!self.adaptive_heuristic).then_some(self.eta_distance)
    }
}

impl Default for Strategies {
    fn default() -> Self {
        Variant::MsAaco.strategies()
    }
}

/// The Table 1 variants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variant {
    Aco,
    Aco1,
    Aco2,
    Aco3,
    MsAaco,
}

impl Variant {
    pub const ALL: [Variant; 5] = [
        Variant::Aco,
        Variant::Aco1,
        Variant::Aco2,
        Variant::Aco3,
        Variant::MsAaco,
    ];

    /// The preset name: `aco`, `aco1`, `aco2`, `aco3`, `msaaco`.
    pub const fn name(self) -> &'static str {
        match self {
            Variant::Aco => "aco",
            Variant::Aco1 => "aco1",
            Variant::Aco2 => "aco2",
            Variant::Aco3 => "aco3",
            Variant::MsAaco => "msaaco",
        }
    }

    /// The switches of this variant (SPEC 4): strategies 1..n switched on in order; the
    /// full MsAACO adds the bounds and the best-so-far deposit.
    pub fn strategies(self) -> Strategies {
        let level = self as usize;
        let msaaco = self == Variant::MsAaco;
        Strategies {
            direction_guidance: level >= 1,
            adaptive_heuristic: level >= 2,
            deterministic_transition: level >= 3,
            nonuniform_pheromone: msaaco,
            pheromone_bounds: msaaco,
            guidance_rule: GuidanceRule::Both,
            guidance_reference: GuidanceReference::Start,
            start_distance: StartDistance::Euclidean,
            q0_schedule: Q0Schedule::Paper,
            deposit: if msaaco {
                Deposit::BestSoFar
            } else {
                Deposit::All
            },
            dead_end: DeadEnd::Die,
            best_tiebreak: BestTiebreak::FewerTurns,
            eta_distance: EtaDistance::Step,
        }
    }

    /// Which variant these switches are, if any (options other than the switches, the
    /// bounds and the deposit rule are ignored).
    pub fn of(s: &Strategies) -> Option<Variant> {
        Variant::ALL.into_iter().find(|v| {
            let t = v.strategies();
            t.direction_guidance == s.direction_guidance
                && t.adaptive_heuristic == s.adaptive_heuristic
                && t.deterministic_transition == s.deterministic_transition
                && t.nonuniform_pheromone == s.nonuniform_pheromone
        })
    }
}

impl FromStr for Variant {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Variant::ALL
            .into_iter()
            .find(|v| v.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                format!("unknown variant {s:?} (expected aco, aco1, aco2, aco3 or msaaco)")
            })
    }
}

/// Everything that determines a run besides the map and the seed.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    pub params: Params,
    pub strategies: Strategies,
}

impl Config {
    pub fn variant(v: Variant) -> Config {
        Config {
            params: Params::default(),
            strategies: v.strategies(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::registry::{SetError, Value};
    use super::*;

    #[test]
    fn defaults_are_the_papers_and_valid() {
        let c = Config::default();
        assert_eq!(c.params.ants, 50);
        assert_eq!(c.params.beta, 7.0);
        assert_eq!(c.strategies, Variant::MsAaco.strategies());
        assert!(c.validate().is_ok());
    }

    #[test]
    fn variants_switch_strategies_in_order() {
        let s: Vec<_> = Variant::ALL.iter().map(|v| v.strategies()).collect();
        assert!(!s[0].direction_guidance && !s[0].adaptive_heuristic);
        assert!(s[1].direction_guidance && !s[1].adaptive_heuristic);
        assert!(s[2].adaptive_heuristic && !s[2].deterministic_transition);
        assert!(s[3].deterministic_transition && !s[3].nonuniform_pheromone);
        assert!(s[4].nonuniform_pheromone && s[4].pheromone_bounds);
        assert_eq!(s[3].deposit, Deposit::All);
        assert_eq!(s[4].deposit, Deposit::BestSoFar);
        for v in Variant::ALL {
            assert_eq!(Variant::of(&v.strategies()), Some(v));
            assert_eq!(v.name().parse::<Variant>(), Ok(v));
        }
    }

    #[test]
    fn set_applies_and_validates() {
        let mut c = Config::default();
        c.set("a", "2.5").unwrap();
        assert_eq!(c.params.a, 2.5);
        c.set_assignment("direction_guidance=false").unwrap();
        assert!(!c.strategies.direction_guidance);
        c.set("deposit", "iteration-best").unwrap();
        assert_eq!(c.strategies.deposit, Deposit::IterationBest);
        c.set("diagonal", "one_free").unwrap();
        assert_eq!(c.params.diagonal, Diagonal::OneFree);
        let before = c.clone();
        assert_eq!(
            c.set("rho", "1").unwrap_err().to_string(),
            "rho = 1: must be in (0, 1)"
        );
        assert!(matches!(c.set("rhoo", "0.1"), Err(SetError::Unknown(_))));
        assert!(c.set("ants", "0").is_err());
        assert!(c.set("beta", "NaN").is_err());
        assert!(c.set("w_hmin", "0.95").is_err());
        assert!(c.set("alpha", "-1").is_err());
        assert!(c.set("deposit", "some").is_err());
        assert_eq!(c, before, "a refused value changes nothing");
        assert_eq!(c.value("a"), Some(Value::Float(2.5)));
        assert_eq!(c.value("deposit"), Some(Value::Choice("iteration-best")));
    }

    #[test]
    fn every_name_can_be_read() {
        let c = Config::default();
        for name in Config::NAMES {
            assert!(c.value(name).is_some(), "{name}");
        }
    }

    #[test]
    fn tiebreak_rules() {
        let (ft, first) = (BestTiebreak::FewerTurns, BestTiebreak::First);
        assert!(
            ft.replaces(10.0, || 3, 10.0 + 1e-12, || 4),
            "fewer turns wins a tie"
        );
        assert!(
            !first.replaces(10.0, || 3, 10.0 + 1e-12, || 4),
            "first keeps"
        );
        assert!(
            !ft.replaces(10.0, || 4, 10.0, || 4),
            "equal: the earlier stays"
        );
        assert!(first.replaces(9.0, || 9, 10.0, || 1), "shorter always wins");
        assert!(!ft.replaces(10.1, || 0, 10.0, || 9), "longer never wins");
    }

    #[test]
    fn restart_only_for_switches_and_rule() {
        let c = Config::default();
        let mut d = c.clone();
        d.params.a = 3.0;
        d.params.ants = 10;
        assert!(!c.needs_restart(&d));
        d.strategies.direction_guidance = false;
        assert!(c.needs_restart(&d));
    }
}

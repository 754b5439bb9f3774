//! The MsAACO engine (sections 2.2 and 3): parameters and switches, the heuristic (Eq. 3,
//! 6–8), pheromone (Eq. 4–5, 11–13), the ant's move (guidance, Eq. 2, Eq. 9–10), and the
//! steppable run with its statistics. No I/O, no terminal, no files: a pure state machine
//! that the TUI steps, the CLI scripts and the tests drive in isolation.

mod engine;
pub mod guided_optimum;
pub mod heuristic;
mod lazy_cells;
pub mod params;
pub mod pheromone;
pub mod registry;
mod upkeep;
pub mod walk;

pub use engine::{
    CandidateView, Colony, ColonyError, FoundPath, Grain, IterationStats, MoveView, RunResult,
};
pub use guided_optimum::{
    Budget, GapSplit, GuidedOptimum, GuidedOutcome, GuidedWalk, gap_split, guided_optimum,
};
pub use params::{
    BestTiebreak, Config, DeadEnd, Deposit, EtaDistance, GuidanceReference, GuidanceRule,
    ParamError, Params, Q0Schedule, StartDistance, Strategies, Variant,
};
pub use registry::{PARAMS, ParamSpec, SetError, Value};
pub use walk::{Ant, AntStatus, uniform};

#[cfg(test)]
mod tests;

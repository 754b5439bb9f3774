//! The colonies made again on an edited map, as pure work: built anew (the run starts over
//! on the map, same seed), or — a live edit — built with the running colonies' pheromone
//! carried over, for the bench to hand the runs over to ([`Colony::edited_from`], then
//! [`Colony::continue_run`]: the two halves of [`Colony::edit_map`]). On a large map this runs as a
//! background job (on a 512×512 map the set-up of a colony is more than a frame), so this
//! module imports nothing of the workbench and a job may hand its result back.

use crate::colony::pheromone::Pheromone;
use crate::colony::{Colony, Config};
use crate::grid::{Grid, Pos};

/// Maps of more cells than this are rebuilt in the background after an edit; smaller ones
/// within the frame (their set-up takes well under a millisecond).
pub const BACKGROUND_CELLS: usize = 128 * 128;

/// What a rebuild needs, taken from the bench and the workspace.
#[derive(Clone, Debug)]
pub struct Work {
    /// Which rebuild this is: a result of an older one is dropped.
    pub token: u64,
    pub grid: Grid,
    pub ends: (Pos, Pos),
    pub config: Config,
    /// A's settings, when a reference is pinned.
    pub a_config: Option<Config>,
    pub seed: u64,
    /// A live edit: the pheromone of B (and of A) as it is, to be carried over
    /// ([`Colony::edited_from`]; the bench then hands the run over, [`Colony::continue_run`]).
    pub live: Option<(Pheromone, Option<Pheromone>)>,
}

/// The colonies on the edited map.
#[derive(Clone, Debug)]
pub struct Rebuilt {
    pub token: u64,
    /// The map they run on.
    pub grid: Grid,
    pub ends: (Pos, Pos),
    pub b: Result<Colony, String>,
    /// A, when one is pinned (an error: it cannot run on this map).
    pub a: Option<Result<Colony, String>>,
    /// A live edit: the colonies carry the pheromone over and wait for the run.
    pub live: bool,
}

/// Rebuilds are told apart by their token (the colony has no equality of its own).
impl PartialEq for Rebuilt {
    fn eq(&self, other: &Self) -> bool {
        self.token == other.token
    }
}

impl Work {
    /// The colonies on the map: with the pheromone carried over for a live edit, else
    /// built anew.
    pub fn run(self) -> Rebuilt {
        let Work {
            token,
            grid,
            ends,
            config,
            a_config,
            seed,
            live,
        } = self;
        let build = |config: Config, pheromone: Option<&Pheromone>| {
            match pheromone {
                Some(p) => Colony::edited_from(p, &grid, ends, config, seed),
                None => Colony::new(&grid, ends.0, ends.1, config, seed),
            }
            .map_err(|e| e.to_string())
        };
        let (b, a) = match &live {
            Some((b, a)) => (
                build(config, Some(b)),
                a_config.zip(a.as_ref()).map(|(c, p)| build(c, Some(p))),
            ),
            None => (build(config, None), a_config.map(|c| build(c, None))),
        };
        let live = live.is_some();
        Rebuilt {
            token,
            grid,
            ends,
            b,
            a,
            live,
        }
    }
}

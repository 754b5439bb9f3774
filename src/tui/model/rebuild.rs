//! The colonies made again on an edited map, as pure work: built anew (the run starts over
//! on the map, same seed), or — a live edit — the running colonies edited in place
//! ([`Colony::edit_map`]: pheromone and iteration kept). On a large map this runs as a
//! background job (on a 512×512 map the set-up of a colony is more than a frame), so this
//! module imports nothing of the workbench and a job may hand its result back.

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
    /// A live edit: the colonies B (and A) as they are, to be edited.
    pub live: Option<(Colony, Option<Colony>)>,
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
    /// Whether it was a live edit, and the ants of B that started again from S.
    pub live: Option<Vec<usize>>,
}

/// Rebuilds are told apart by their token (the colony has no equality of its own).
impl PartialEq for Rebuilt {
    fn eq(&self, other: &Self) -> bool {
        self.token == other.token
    }
}

impl Work {
    /// The colonies on the map: edited in place for a live edit, else built anew.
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
        let fresh = |config: Config| {
            Colony::new(&grid, ends.0, ends.1, config, seed).map_err(|e| e.to_string())
        };
        let edited = |mut c: Colony| {
            let restarted = c.edit_map(&grid).map_err(|e| e.to_string())?;
            Ok((c, restarted))
        };
        let (b, a, live) = match live {
            Some((b, a)) => match edited(b) {
                Ok((b, restarted)) => {
                    let a = a.map(|a| edited(a).map(|(a, _)| a));
                    (Ok(b), a, Some(restarted))
                }
                Err(e) => (Err(e), None, Some(Vec::new())),
            },
            None => (fresh(config), a_config.map(fresh), None),
        };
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

//! The landscape view: the selected parameter × a second one, each over values around its
//! live value (the registry's step, inside its tuning domain: [`Axis::around`]), every
//! cell N seeds of the live settings with those two values. The grid is exactly the one
//! `antlab sweep --param X=… --param Y=… --seed S --runs N` runs: the same
//! [`landscape::landscape`] over the same batch runner, here in a background job with a
//! pool of its own (the verdict's rules: progress on the status line, Esc cancels, a frame
//! never waits; the component is [`super::landscape_view`]). Nothing here knows the
//! workbench.

use crate::colony::Config;
use crate::colony::registry::{self, ParamSpec, Value};
use crate::experiment::landscape::{self, Axis, Cell, Landscape, LandscapeSpec};
use crate::experiment::{Control, ExperimentError, Problem};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// What the status line calls the landscape's job.
pub const LANDSCAPE_JOB: &str = "landscape runs";
/// Seeds per cell unless told otherwise.
pub const DEFAULT_SEEDS: usize = 5;
/// Most seeds per cell (a typo must not start a day-long job).
pub const MAX_SEEDS: usize = 10_000;
/// Values per axis (a switch or an option has its own few).
pub const STEPS: usize = 7;

/// What a landscape runs: the two axes around the live settings `base`, on the map as it
/// was at `generation`, seeds `seed..seed + runs` per cell.
#[derive(Clone, Debug, PartialEq)]
pub struct LandscapeInputs {
    pub map: String,
    pub generation: u64,
    pub base: Config,
    pub x: Axis,
    pub y: Axis,
    pub seed: u64,
    pub runs: usize,
}

impl LandscapeInputs {
    /// The grid of `x` × `y` around their values in `base`.
    pub fn around(
        (map, generation): (&str, u64),
        base: &Config,
        (x, y): (&'static ParamSpec, &'static ParamSpec),
        seed: u64,
        runs: usize,
    ) -> LandscapeInputs {
        LandscapeInputs {
            map: map.to_string(),
            generation,
            base: base.clone(),
            x: Axis::around(x, base, STEPS),
            y: Axis::around(y, base, STEPS),
            seed,
            runs,
        }
    }

    /// The specification `antlab sweep` takes for the same grid.
    pub fn spec(&self) -> LandscapeSpec {
        LandscapeSpec {
            axes: vec![self.x.clone(), self.y.clone()],
            runs: self.runs,
            seed: self.seed,
        }
    }

    /// Whether `live` on the map at `generation` is a point of this grid's plane: it
    /// differs from the base at most in the two axes' values (so Enter on a cell gives
    /// B exactly that cell's configuration).
    pub fn covers(&self, generation: u64, live: &Config) -> bool {
        let mut c = live.clone();
        for a in [&self.x, &self.y] {
            if a.param.put(&mut c, a.param.get(&self.base)).is_err() {
                return false;
            }
        }
        generation == self.generation && c == self.base
    }
}

/// A finished landscape and what it was run for.
#[derive(Clone, Debug, PartialEq)]
pub struct LandscapeResult {
    pub inputs: LandscapeInputs,
    pub landscape: Landscape,
    /// Wall time of the batch.
    pub seconds: f64,
}

/// Runs the grid of `inputs` on `problem` (one batch): what the job does, callable without
/// the workbench. `Ok(None)` when it was stopped.
pub fn run(
    problem: &Problem,
    inputs: LandscapeInputs,
    control: Control<'_>,
) -> Result<Option<LandscapeResult>, ExperimentError> {
    let clock = Instant::now();
    let l = landscape::landscape(
        std::slice::from_ref(problem),
        &inputs.base,
        &inputs.spec(),
        control,
    )?;
    if l.interrupted {
        return Ok(None);
    }
    Ok(Some(LandscapeResult {
        inputs,
        landscape: l,
        seconds: clock.elapsed().as_secs_f64(),
    }))
}

/// [`run`] in a rayon pool of its own, stopped by `stop`, each finished run reported to
/// `progress`; the error is a line for the status line.
pub fn run_alone(
    problem: &Problem,
    inputs: LandscapeInputs,
    stop: &AtomicBool,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<Option<LandscapeResult>, String> {
    super::alone::run_alone(stop, progress, |control| run(problem, inputs, control))
        .map_err(|e| format!("the landscape could not run: {e}"))
}

/// The parameters a landscape of `first` may take as its second axis: the registry's
/// tunable ones (their domains give the ranges), `first` left out.
pub fn second_choices(first: &str) -> Vec<&'static str> {
    registry::tunable()
        .filter(|p| p.name != first)
        .map(|p| p.name)
        .collect()
}

/// A cell's values in words: `a = 3, rho = 0.4`.
pub fn cell_words(l: &Landscape, cell: &Cell) -> String {
    l.axes
        .iter()
        .zip(&cell.values)
        .map(|(a, v): (&Axis, &Value)| format!("{} = {v}", a.name()))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inputs(x: &str, y: &str) -> LandscapeInputs {
        let mut base = Config::default();
        base.params.ants = 6;
        base.params.iterations = 8;
        let spec = |n| registry::find(n).unwrap();
        LandscapeInputs::around(("bundled", 0), &base, (spec(x), spec(y)), 1, 2)
    }

    #[test]
    fn the_axes_lie_around_the_live_values_inside_the_domain() {
        let i = inputs("a", "dead_end");
        assert_eq!(i.x.values.len(), STEPS);
        assert!(i.x.index_of(&i.base).is_some(), "the live a is on the grid");
        assert_eq!(i.y.values, registry::find("dead_end").unwrap().choices());
        let Some(registry::Domain::Numeric { lo, hi, .. }) = i.x.param.domain() else {
            panic!("a has a numeric domain")
        };
        let n = i.x.numbers().unwrap();
        assert!(
            n.iter().all(|v| (lo..=hi).contains(v)),
            "{n:?} in {lo}..{hi}"
        );
        assert!(n.windows(2).all(|w| w[0] < w[1]), "{n:?}");
    }

    #[test]
    fn a_grid_covers_its_own_cells_and_not_other_settings() {
        let i = inputs("a", "rho");
        let mut live = i.base.clone();
        live.params.a = i.x.values[0].as_f64().unwrap();
        assert!(i.covers(0, &live), "a cell of the grid");
        assert!(!i.covers(1, &live), "the map changed");
        live.params.ants += 1;
        assert!(!i.covers(0, &live), "another number changed");
    }

    #[test]
    fn the_second_list_is_the_tunable_parameters_without_the_first() {
        let c = second_choices("a");
        assert!(!c.contains(&"a") && c.contains(&"rho") && c.contains(&"dead_end"));
        assert!(!c.contains(&"ants"), "M is not tuned");
    }
}

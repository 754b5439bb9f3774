//! The layers drawn over the map: which there are, and which are on.

use crate::search::Algo;

/// A layer drawn over the map, each toggled by a key and named in the legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Overlay {
    /// Pheromone heat: per cell the largest τ entering it.
    Heat,
    /// The best path so far.
    Best,
    /// The best path of the last finished iteration.
    IterationBest,
    /// Where each ant of the iteration is.
    Ants,
    /// The moving ant's candidates and which survived direction guidance.
    Candidates,
}

/// Which overlays are on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Overlays {
    pub heat: bool,
    pub best: bool,
    pub iteration_best: bool,
    pub ants: bool,
    pub candidates: bool,
    /// The baseline whose path is drawn, if any.
    pub baseline: Option<Algo>,
}

impl Default for Overlays {
    fn default() -> Self {
        Overlays {
            heat: false,
            best: true,
            iteration_best: false,
            ants: true,
            candidates: true,
            baseline: None,
        }
    }
}

impl Overlays {
    pub fn is_on(&self, o: Overlay) -> bool {
        match o {
            Overlay::Heat => self.heat,
            Overlay::Best => self.best,
            Overlay::IterationBest => self.iteration_best,
            Overlay::Ants => self.ants,
            Overlay::Candidates => self.candidates,
        }
    }

    pub fn toggle(&mut self, o: Overlay) -> bool {
        let slot = match o {
            Overlay::Heat => &mut self.heat,
            Overlay::Best => &mut self.best,
            Overlay::IterationBest => &mut self.iteration_best,
            Overlay::Ants => &mut self.ants,
            Overlay::Candidates => &mut self.candidates,
        };
        *slot = !*slot;
        *slot
    }

    /// Every overlay off (what `antlab render` starts from).
    pub fn none() -> Overlays {
        Overlays {
            heat: false,
            best: false,
            iteration_best: false,
            ants: false,
            candidates: false,
            baseline: None,
        }
    }
}

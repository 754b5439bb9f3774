//! The tuning log on the convergence chart: one vertical line per change of the run under
//! way, just before the iteration it first applied to (a change between iterations k − 1
//! and k, or during k, sits at k − ½), so a bend in the curve can be read against it.

use super::Scene;

/// The lines, from `lo` to `hi`, within the x axis `x_start..=x_end`.
pub fn change_lines(scene: &Scene, x: (f64, f64), lo: f64, hi: f64) -> Vec<[(f64, f64); 2]> {
    let mut ks = scene.change_iterations();
    ks.dedup();
    ks.into_iter()
        .map(|k| {
            let at = (k as f64 - 0.5).clamp(x.0, x.1);
            [(at, lo), (at, hi)]
        })
        .collect()
}

//! The landscape of one or two parameters (`antlab sweep` with two `--param`, the report's
//! section 3.6 grids, the workbench's landscape view): every pair of values × the same
//! seeds on every map, each cell summarised by the three objectives of SPEC 7 — success
//! rate and mean gap above A*, mean turns, cost in ant moves — and its convergence. All
//! cells run in one batch ([`run_batch`]), so a workbench can stop it (`Control::stop`)
//! and watch it (`Control::on_run`), and a campaign can shard it; the numbers are those of
//! `antlab trials` with the cell's values set.

pub mod axis;
pub mod output;

pub use axis::Axis;

use super::stats::{Spread, TrialStats, gap_percent, spread};
use super::{Arm, Control, ExperimentError, Keep, Optimum, Problem, RunOutcome, Runner, run_batch};
use crate::colony::Config;
use crate::colony::registry::{self, Value};
use crate::grid::Diagonal;

/// The most cells one landscape may have.
pub const MAX_CELLS: usize = 10_000;

/// What to vary: one or two axes (x, then y), with `runs` seeds from `seed` per cell.
#[derive(Clone, Debug, PartialEq)]
pub struct LandscapeSpec {
    pub axes: Vec<Axis>,
    pub runs: usize,
    pub seed: u64,
}

/// One of the numbers a cell is judged by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// Share of runs that found a path (percent).
    Success,
    /// Mean length of the found paths above A*, in percent.
    Gap,
    /// Mean turns of the found paths.
    Turns,
    /// Mean convergence iteration of the runs that found a path.
    Convergence,
    /// Mean ant moves per run (machine-independent work).
    Cost,
}

impl Metric {
    pub const ALL: [Metric; 5] = [
        Metric::Success,
        Metric::Gap,
        Metric::Turns,
        Metric::Convergence,
        Metric::Cost,
    ];

    /// The file and JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Metric::Success => "success",
            Metric::Gap => "gap",
            Metric::Turns => "turns",
            Metric::Convergence => "convergence",
            Metric::Cost => "cost",
        }
    }

    /// How a figure names it, with its unit.
    pub fn label(self) -> &'static str {
        match self {
            Metric::Success => "success rate (%)",
            Metric::Gap => "mean gap above A* (%)",
            Metric::Turns => "mean turns of the best path",
            Metric::Convergence => "mean convergence iteration",
            Metric::Cost => "mean ant moves per run",
        }
    }

    pub fn higher_is_better(self) -> bool {
        self == Metric::Success
    }

    /// The cell's value of this metric (`None` where no run found a path).
    pub fn of(self, m: &CellMetrics) -> Option<f64> {
        match self {
            Metric::Success => (m.runs > 0).then_some(m.success_rate * 100.0),
            Metric::Gap => m.gap.map(|s| s.mean),
            Metric::Turns => m.turns.map(|s| s.mean),
            Metric::Convergence => m.convergence.map(|s| s.mean),
            Metric::Cost => m.cost.map(|s| s.mean),
        }
    }

    /// Parses a metric's name.
    pub fn parse(text: &str) -> Option<Metric> {
        Metric::ALL.into_iter().find(|m| m.name() == text.trim())
    }
}

/// A cell's summary over some runs (one map's, or every map's pooled).
#[derive(Clone, Debug, PartialEq)]
pub struct CellMetrics {
    pub runs: usize,
    pub succeeded: usize,
    pub success_rate: f64,
    /// Over the found paths: gap above A* in percent, turns, convergence iteration.
    pub gap: Option<Spread>,
    pub turns: Option<Spread>,
    pub convergence: Option<Spread>,
    /// Ant moves over every run.
    pub cost: Option<Spread>,
    pub seconds_per_run: f64,
}

impl CellMetrics {
    /// The summary of `runs`, each with the A* length of its map.
    pub fn of<'a>(runs: impl IntoIterator<Item = (&'a RunOutcome, Option<f64>)>) -> CellMetrics {
        let (mut gaps, mut turns, mut conv, mut moves) = (vec![], vec![], vec![], vec![]);
        let (mut n, mut found, mut seconds) = (0usize, 0usize, 0.0);
        for (o, optimum) in runs {
            n += 1;
            seconds += o.seconds;
            moves.push(o.moves as f64);
            if !o.found {
                continue;
            }
            found += 1;
            if let Some(g) = o.length.and_then(|l| gap_percent(l, optimum)) {
                gaps.push(g);
            }
            turns.extend(o.turns.map(|t| t as f64));
            conv.extend(o.convergence.map(|c| c as f64));
        }
        let per_run = |total: f64| if n == 0 { 0.0 } else { total / n as f64 };
        CellMetrics {
            runs: n,
            succeeded: found,
            success_rate: per_run(found as f64),
            gap: spread(&gaps),
            turns: spread(&turns),
            convergence: spread(&conv),
            cost: spread(&moves),
            seconds_per_run: per_run(seconds),
        }
    }
}

/// One map's runs of a cell.
#[derive(Clone, Debug, PartialEq)]
pub struct MapCell {
    /// The numbers `antlab trials` prints for these runs.
    pub stats: TrialStats,
    pub metrics: CellMetrics,
    pub optimum: Optimum,
}

/// One pair of values (one value on a one-axis landscape).
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// The index of the value on each axis.
    pub at: Vec<usize>,
    pub values: Vec<Value>,
    /// What ran; `None` when the pair is forbidden (see `forbidden`).
    pub config: Option<Config>,
    /// Why the cell did not run (`w_hmin > w_hmax`).
    pub forbidden: Option<String>,
    /// Per map, in the order of the landscape's maps (empty when forbidden).
    pub maps: Vec<MapCell>,
    /// Every map's runs pooled.
    pub all: CellMetrics,
}

/// A finished (or stopped) landscape.
#[derive(Clone, Debug, PartialEq)]
pub struct Landscape {
    pub axes: Vec<Axis>,
    pub runs: usize,
    pub seed: u64,
    /// The maps by their names, in order.
    pub maps: Vec<String>,
    /// Cells with the first axis slowest: cell `(i, j)` is `cells[i · len_y + j]`.
    pub cells: Vec<Cell>,
    /// The base configuration's cell, when its values are on both axes.
    pub base_cell: Option<usize>,
    /// The base's value on each axis.
    pub base_values: Vec<Value>,
    /// Some runs were skipped by a stop request.
    pub interrupted: bool,
}

/// A cell's configuration: `base` with the cell's values, or why the pair is forbidden.
/// A value outside its range is an error (checked when the axis was read); only a
/// forbidden combination (`w_hmin > w_hmax`) is a cell that does not run.
fn cell_config(
    base: &Config,
    axes: &[Axis],
    at: &[usize],
) -> Result<Result<Config, String>, ExperimentError> {
    let mut config = base.clone();
    for (axis, &i) in axes.iter().zip(at) {
        axis.param
            .put(&mut config, axis.values[i])
            .map_err(|e| ExperimentError::Spec(format!("--param {}: {e}", axis.name())))?;
    }
    if let Some(f) = registry::FORBIDDEN.iter().find(|f| f.violated(&config)) {
        return Ok(Err(format!("forbidden: {}", f.text())));
    }
    config
        .validate()
        .map_err(|e| ExperimentError::Spec(e.to_string()))?;
    Ok(Ok(config))
}

/// Every cell's index pair, the first axis slowest.
fn positions(axes: &[Axis]) -> Vec<Vec<usize>> {
    let mut out: Vec<Vec<usize>> = vec![Vec::new()];
    for axis in axes {
        out = out
            .into_iter()
            .flat_map(|p| {
                (0..axis.values.len()).map(move |i| {
                    let mut q = p.clone();
                    q.push(i);
                    q
                })
            })
            .collect();
    }
    out
}

/// A cell's index pair and its configuration, or why it is forbidden.
pub type Planned = (Vec<usize>, Result<Config, String>);

/// The cells' configurations (forbidden ones as their reason), checked before any run.
pub fn plan(base: &Config, spec: &LandscapeSpec) -> Result<Vec<Planned>, ExperimentError> {
    if spec.axes.is_empty() || spec.axes.len() > 2 {
        return Err(ExperimentError::Spec(format!(
            "--param: give one or two parameters, not {}",
            spec.axes.len()
        )));
    }
    if spec.axes.len() == 2 && spec.axes[0].name() == spec.axes[1].name() {
        return Err(ExperimentError::Spec(format!(
            "--param {}: the two axes are the same parameter",
            spec.axes[0].name()
        )));
    }
    let cells: usize = spec.axes.iter().map(|a| a.values.len()).product();
    if cells > MAX_CELLS {
        return Err(ExperimentError::Spec(format!(
            "--param: {cells} cells; the limit is {MAX_CELLS}"
        )));
    }
    positions(&spec.axes)
        .into_iter()
        .map(|at| {
            let config = cell_config(base, &spec.axes, &at)?;
            Ok((at, config))
        })
        .collect()
}

/// The colony runs the landscape makes on `maps` maps (its progress total).
pub fn jobs(base: &Config, spec: &LandscapeSpec, maps: usize) -> Result<usize, ExperimentError> {
    let ran = plan(base, spec)?.iter().filter(|(_, c)| c.is_ok()).count();
    Ok(ran * maps * spec.runs)
}

/// Runs the landscape on `problems`: every allowed cell × every map × `spec.runs` seeds,
/// in one parallel batch; `control` stops it (cells keep the runs that finished) and is
/// told of every finished run.
pub fn landscape(
    problems: &[Problem],
    base: &Config,
    spec: &LandscapeSpec,
    control: Control<'_>,
) -> Result<Landscape, ExperimentError> {
    landscape_with(problems, base, spec, &mut |arms, keep| {
        run_batch(arms, keep, control)
    })
}

/// [`landscape`] with its batch run by `run` (a shard's slice, or the shards' runs merged).
pub fn landscape_with(
    problems: &[Problem],
    base: &Config,
    spec: &LandscapeSpec,
    run: &mut Runner<'_>,
) -> Result<Landscape, ExperimentError> {
    if problems.is_empty() {
        return Err(ExperimentError::Spec("give at least one map".into()));
    }
    let planned = plan(base, spec)?;
    let arms: Vec<Arm<'_>> = planned
        .iter()
        .filter_map(|(_, c)| c.as_ref().ok())
        .flat_map(|config| {
            problems
                .iter()
                .map(|p| Arm::new(p, config.clone(), spec.seed, spec.runs))
        })
        .collect();
    let mut done = run(&arms, Keep::default())?.into_iter();
    let interrupted = std::cell::Cell::new(false);
    let mut optima: Vec<(usize, Diagonal, Optimum)> = Vec::new();
    let mut optimum = |m: usize, rule: Diagonal| {
        if let Some(o) = optima.iter().find(|(i, r, _)| *i == m && *r == rule) {
            return o.2;
        }
        let o = Optimum::of(&problems[m], rule);
        optima.push((m, rule, o));
        o
    };
    let cells = planned
        .into_iter()
        .map(|(at, config)| {
            let values: Vec<Value> = spec
                .axes
                .iter()
                .zip(&at)
                .map(|(a, &i)| a.values[i])
                .collect();
            let (config, forbidden) = match config {
                Ok(c) => (Some(c), None),
                Err(why) => (None, Some(why)),
            };
            let maps: Vec<MapCell> = match &config {
                None => Vec::new(),
                Some(c) => (0..problems.len())
                    .map(|m| {
                        let runs = done.next().map(|r| {
                            interrupted.set(interrupted.get() | r.interrupted);
                            r.outcomes
                        });
                        let outcomes = runs.unwrap_or_default();
                        let optimum = optimum(m, c.params.diagonal);
                        MapCell {
                            stats: TrialStats::of(&outcomes),
                            metrics: CellMetrics::of(outcomes.iter().map(|o| (o, optimum.length))),
                            optimum,
                        }
                    })
                    .collect(),
            };
            Cell {
                at,
                values,
                config,
                forbidden,
                all: pooled(&maps),
                maps,
            }
        })
        .collect();
    let base_at: Option<Vec<usize>> = spec.axes.iter().map(|a| a.index_of(base)).collect();
    let sizes: Vec<usize> = spec.axes.iter().map(|a| a.values.len()).collect();
    Ok(Landscape {
        base_cell: base_at.map(|at| index(&sizes, &at)),
        base_values: spec.axes.iter().map(|a| a.param.get(base)).collect(),
        axes: spec.axes.clone(),
        runs: spec.runs,
        seed: spec.seed,
        maps: problems.iter().map(|p| p.name().to_string()).collect(),
        cells,
        interrupted: interrupted.get(),
    })
}

/// The cell index of the index pair `at` on axes of `sizes` values.
fn index(sizes: &[usize], at: &[usize]) -> usize {
    sizes
        .iter()
        .zip(at)
        .fold(0, |acc, (&size, &i)| acc * size + i)
}

/// Every map's runs of a cell pooled: success and cost over all runs, gap over all found
/// paths (each against its own map's A*), turns and convergence over all found paths.
fn pooled(maps: &[MapCell]) -> CellMetrics {
    // Weighted means and pooled variances from each map's own spread: the same numbers as
    // pooling the runs, without keeping them.
    let pool = |pick: fn(&CellMetrics) -> (Option<Spread>, usize)| -> Option<Spread> {
        let parts: Vec<(Spread, f64)> = maps
            .iter()
            .filter_map(|m| {
                let (s, n) = pick(&m.metrics);
                s.map(|s| (s, n as f64))
            })
            .filter(|(_, n)| *n > 0.0)
            .collect();
        let n: f64 = parts.iter().map(|(_, n)| n).sum();
        if n == 0.0 {
            return None;
        }
        let mean = parts.iter().map(|(s, k)| s.mean * k).sum::<f64>() / n;
        let var = parts
            .iter()
            .map(|(s, k)| k * (s.std * s.std + (s.mean - mean).powi(2)))
            .sum::<f64>()
            / n;
        let best = parts
            .iter()
            .map(|(s, _)| s.best)
            .fold(f64::INFINITY, f64::min);
        Some(Spread {
            best,
            mean,
            std: var.max(0.0).sqrt(),
        })
    };
    let runs: usize = maps.iter().map(|m| m.metrics.runs).sum();
    let succeeded: usize = maps.iter().map(|m| m.metrics.succeeded).sum();
    let per_run = |total: f64| if runs == 0 { 0.0 } else { total / runs as f64 };
    CellMetrics {
        runs,
        succeeded,
        success_rate: per_run(succeeded as f64),
        gap: pool(|m| (m.gap, m.gap.map_or(0, |_| m.succeeded))),
        turns: pool(|m| (m.turns, m.succeeded)),
        convergence: pool(|m| (m.convergence, m.succeeded)),
        cost: pool(|m| (m.cost, m.runs)),
        seconds_per_run: per_run(
            maps.iter()
                .map(|m| m.metrics.seconds_per_run * m.metrics.runs as f64)
                .sum(),
        ),
    }
}

impl Landscape {
    /// Values along each axis.
    pub fn sizes(&self) -> Vec<usize> {
        self.axes.iter().map(|a| a.values.len()).collect()
    }

    /// The cell at index pair `at`.
    pub fn cell(&self, at: &[usize]) -> &Cell {
        &self.cells[index(&self.sizes(), at)]
    }

    /// The metrics of a cell on map `map` (`None`: every map pooled); `None` when the cell
    /// is forbidden.
    pub fn metrics<'a>(&self, cell: &'a Cell, map: Option<usize>) -> Option<&'a CellMetrics> {
        cell.config.as_ref()?;
        match map {
            None => Some(&cell.all),
            Some(m) => cell.maps.get(m).map(|c| &c.metrics),
        }
    }

    /// The best cell for `metric` on `map` (`None`: pooled): the highest success rate
    /// first — a cell that rarely finds a path is not the best for its few short paths —
    /// then the best value of the metric (for success itself: then the lowest gap); the
    /// first such cell on a tie.
    pub fn best(&self, metric: Metric, map: Option<usize>) -> Option<usize> {
        let key = |m: &CellMetrics| -> Option<(f64, f64)> {
            let second = match metric {
                Metric::Success => Metric::Gap.of(m),
                other => other.of(m),
            }?;
            Some((m.success_rate, second))
        };
        let mut best: Option<(usize, (f64, f64))> = None;
        for (i, cell) in self.cells.iter().enumerate() {
            let Some(k) = self.metrics(cell, map).and_then(key) else {
                continue;
            };
            let better = match best {
                None => true,
                Some((_, b)) => {
                    k.0 > b.0 + 1e-12 || ((k.0 - b.0).abs() <= 1e-12 && k.1 < b.1 - 1e-12)
                }
            };
            if better {
                best = Some((i, k));
            }
        }
        best.map(|(i, _)| i)
    }

    /// An axis along which nothing changes for any cell: its parameter is inactive (its
    /// switch off) in every cell's configuration — worth a warning, since every value of
    /// it runs the same colony.
    pub fn idle_axes(&self) -> Vec<&Axis> {
        self.axes
            .iter()
            .filter(|a| {
                self.cells
                    .iter()
                    .filter_map(|c| c.config.as_ref())
                    .all(|c| !a.param.is_active(c))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::testing::{paper20, small};
    use crate::experiment::trials::trials;

    fn axes(x: &str, y: &str) -> Vec<Axis> {
        vec![Axis::parse(x).unwrap(), Axis::parse(y).unwrap()]
    }

    #[test]
    fn every_cell_equals_trials_with_its_values() {
        let p = paper20();
        let base = small("msaaco");
        let spec = LandscapeSpec {
            axes: axes("a=0,2", "dead_end=die,backtrack"),
            runs: 3,
            seed: 5,
        };
        let l = landscape(std::slice::from_ref(&p), &base, &spec, Control::none()).unwrap();
        assert_eq!(l.cells.len(), 4);
        for cell in &l.cells {
            let mut config = base.clone();
            config.set("a", &cell.values[0].to_string()).unwrap();
            config.set("dead_end", &cell.values[1].to_string()).unwrap();
            assert_eq!(cell.config.as_ref(), Some(&config));
            let t = trials(&p, &config, 5, 3, Control::none()).unwrap();
            let mut got = cell.maps[0].stats.clone();
            got.seconds_per_run = t.stats.seconds_per_run;
            assert_eq!(got, t.stats, "cell {:?}", cell.values);
            let gaps: Vec<f64> = t
                .outcomes
                .iter()
                .filter_map(|o| gap_percent(o.length?, t.optimum.length))
                .collect();
            assert_eq!(cell.maps[0].metrics.gap, spread(&gaps));
            let moves: Vec<f64> = t.outcomes.iter().map(|o| o.moves as f64).collect();
            assert_eq!(cell.maps[0].metrics.cost, spread(&moves));
        }
        assert_eq!(l.base_cell, None, "the base's a = 1 is not on the axis");
        assert_eq!(l.base_values[0], Value::Float(1.0));
    }

    #[test]
    fn forbidden_pairs_do_not_run_and_the_base_cell_is_found() {
        let base = small("msaaco");
        let spec = LandscapeSpec {
            axes: axes("w_hmax=0.5,0.9", "w_hmin=0.2,0.7"),
            runs: 1,
            seed: 1,
        };
        let l = landscape(&[paper20()], &base, &spec, Control::none()).unwrap();
        let forbidden: Vec<&Cell> = l.cells.iter().filter(|c| c.forbidden.is_some()).collect();
        assert_eq!(forbidden.len(), 1);
        assert_eq!(forbidden[0].at, [0, 1], "w_hmin 0.7 > w_hmax 0.5");
        assert_eq!(
            forbidden[0].forbidden.as_deref(),
            Some("forbidden: w_hmin > w_hmax")
        );
        assert!(forbidden[0].maps.is_empty());
        assert_eq!(l.base_cell, Some(2), "w_hmax 0.9, w_hmin 0.2");
        assert_eq!(jobs(&base, &spec, 2).unwrap(), 6);
    }

    #[test]
    fn pooled_metrics_equal_the_runs_of_every_map_together() {
        let maps = [paper20(), crate::experiment::testing::walled()];
        let base = small("aco2");
        let spec = LandscapeSpec {
            axes: vec![Axis::parse("rho=0.2,0.6").unwrap()],
            runs: 3,
            seed: 2,
        };
        let l = landscape(&maps, &base, &spec, Control::none()).unwrap();
        for cell in &l.cells {
            let config = cell.config.clone().unwrap();
            let mut all = Vec::new();
            for p in &maps {
                let t = trials(p, &config, 2, 3, Control::none()).unwrap();
                all.extend(t.outcomes.into_iter().map(|o| (o, t.optimum.length)));
            }
            let direct = CellMetrics::of(all.iter().map(|(o, l)| (o, *l)));
            let close = |a: Option<Spread>, b: Option<Spread>| match (a, b) {
                (Some(a), Some(b)) => {
                    (a.mean - b.mean).abs() < 1e-9
                        && (a.std - b.std).abs() < 1e-9
                        && a.best == b.best
                }
                (a, b) => a == b,
            };
            assert_eq!(cell.all.runs, 6);
            assert_eq!(cell.all.succeeded, direct.succeeded);
            assert!(close(cell.all.gap, direct.gap));
            assert!(close(cell.all.turns, direct.turns));
            assert!(close(cell.all.cost, direct.cost));
            assert!(close(cell.all.convergence, direct.convergence));
        }
    }

    #[test]
    fn best_cell_prefers_success_then_the_metric() {
        let m = |rate: f64, gap: f64| CellMetrics {
            runs: 10,
            succeeded: (rate * 10.0) as usize,
            success_rate: rate,
            gap: Some(Spread {
                best: gap,
                mean: gap,
                std: 0.0,
            }),
            turns: None,
            convergence: None,
            cost: None,
            seconds_per_run: 0.0,
        };
        let axis = Axis::parse("a=0,1,2").unwrap();
        let cell = |i: usize, all: CellMetrics| Cell {
            at: vec![i],
            values: vec![axis.values[i]],
            config: Some(Config::default()),
            forbidden: None,
            maps: Vec::new(),
            all,
        };
        let l = Landscape {
            axes: vec![axis.clone()],
            runs: 10,
            seed: 1,
            maps: vec!["m".into()],
            cells: vec![
                cell(0, m(0.5, 0.0)),
                cell(1, m(1.0, 3.0)),
                cell(2, m(1.0, 2.0)),
            ],
            base_cell: None,
            base_values: vec![],
            interrupted: false,
        };
        assert_eq!(l.best(Metric::Gap, None), Some(2));
        assert_eq!(l.best(Metric::Success, None), Some(2));
        assert_eq!(l.best(Metric::Turns, None), None, "no cell has turns");
    }

    #[test]
    fn a_stopped_landscape_says_so() {
        let stop = std::sync::atomic::AtomicBool::new(true);
        let control = Control {
            stop: &stop,
            on_run: &|_| {},
        };
        let spec = LandscapeSpec {
            axes: vec![Axis::parse("a=0,1").unwrap()],
            runs: 2,
            seed: 1,
        };
        let l = landscape(&[paper20()], &small("msaaco"), &spec, control).unwrap();
        assert!(l.interrupted);
        assert!(l.cells.iter().all(|c| c.all.runs == 0));
    }
}

//! The convergence chart: best-so-far and the iteration mean per iteration, over the
//! optimum. Its legend is in the title (so it hides no data); every line is drawn at the
//! same resolution (Braille) so equal values land on the same row; the y axis starts at
//! the optimum (no path is shorter); the x axis spans the iterations so far, growing to K.
//! With a reference pinned, A's best-so-far is drawn under B's, dimmer, and the title
//! names both.

use super::Scene;
use super::{fit_end, paint};
use crate::tui::command::Command;
use ratatui::buffer::Buffer;
use ratatui::layout::{Margin, Position, Rect};
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Block, Chart, Dataset, GraphType, Widget};

/// The smallest 1, 2 or 5 × 10ⁿ at least `v` (the x axis's end).
fn nice_ceil(v: f64) -> f64 {
    let v = v.max(1.0);
    let p = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&x| x >= v - 1e-9)
        .unwrap_or(10.0 * p)
}

/// The title: what the chart is, the colours of its lines, and K; shortened to fit.
fn title(
    scene: &Scene,
    area: Rect,
    kk: usize,
    optimum: bool,
    ab: bool,
    changes: bool,
) -> Line<'static> {
    let room = (area.width as usize).saturating_sub(4);
    let t = super::title_style(scene);
    let swatch = |c: Color| paint(scene, Style::new().fg(c));
    // Each line's name: long, short, shortest.
    let names = |n: [&str; 3]| n.map(str::to_string);
    let mut items: Vec<([String; 3], Color)> = if ab {
        vec![
            (names(["B best so far", "B best", "B"]), super::ab::B_COLOR),
            (names(["B mean", "B mean", "mean"]), Color::Yellow),
            (names(["A best so far", "A best", "A"]), super::ab::A_COLOR),
        ]
    } else {
        vec![
            (names(["best so far", "best", "best"]), Color::Cyan),
            (names(["mean", "mean", "mean"]), Color::Yellow),
        ]
    };
    if optimum {
        items.push((names(["optimum (A*)", "A*", "A*"]), Color::Green));
    }
    if changes {
        let key = scene.key(Command::TuningLog);
        let short = format!("changes ({key})");
        items.push((
            [
                format!("tuning changes ({key} lists)"),
                short.clone(),
                short,
            ],
            Color::Magenta,
        ));
    }
    let k = format!("K={kk}");
    // Longest first; the marks' entry goes when room is short, then K (the x axis shows
    // the iterations) so the lines keep their names on a narrow chart.
    let lines = items.len() - usize::from(changes);
    let forms = [(0, true), (1, true), (1, false), (2, false)];
    let attempts = forms
        .iter()
        .map(|&(name, named)| (items.len(), name, named, true))
        .chain(
            forms
                .iter()
                .map(|&(name, named)| (lines, name, named, true)),
        )
        .chain([(lines, 2, false, false)]);
    for (shown, name, named, with_k) in attempts {
        let mut spans = vec![Span::styled(if named { " convergence ·" } else { "" }, t)];
        for (i, (names, c)) in items[..shown].iter().enumerate() {
            spans.push(Span::styled(if i > 0 { " · " } else { " " }, t));
            spans.push(Span::styled("━ ", swatch(*c)));
            spans.push(Span::styled(names[name].clone(), t));
        }
        spans.push(Span::styled(
            if with_k {
                format!(" · {k} ")
            } else {
                " ".into()
            },
            t,
        ));
        let w: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        if w <= room + 2 {
            return Line::from(spans);
        }
    }
    Line::styled(
        format!(" {} ", fit_end(&format!("convergence · {k}"), room)),
        t,
    )
}

/// What the chart draws: its lines, the axes' bounds and labels. The same for drawing and
/// for telling which iteration a click is on ([`iteration_at`]).
struct Plot {
    kk: usize,
    optimum: Option<f64>,
    best: Vec<(f64, f64)>,
    mean: Vec<(f64, f64)>,
    /// A's best so far, when a reference is pinned.
    reference: Option<Vec<(f64, f64)>>,
    /// The y axis's bounds and the x axis's (whole iterations).
    y: (f64, f64),
    x: (f64, f64),
    x_labels: Vec<String>,
    y_labels: [String; 3],
}

impl Plot {
    fn of(scene: &Scene) -> Plot {
        let c = scene.colony();
        let stats = c.stats();
        let kk = c.iterations_total().max(1);
        let optimum = scene
            .baseline(crate::search::Algo::AStar)
            .filter(|r| r.found && !scene.baselines_pending())
            .map(|r| r.length);
        let best: Vec<(f64, f64)> = stats
            .iter()
            .filter_map(|s| Some((s.k as f64, s.best_so_far?)))
            .collect();
        let mean: Vec<(f64, f64)> = stats
            .iter()
            .filter_map(|s| Some((s.k as f64, s.mean?)))
            .collect();
        let reference = super::ab::reference_curve(scene);
        let a_best = reference.as_deref().unwrap_or_default();
        let values = || best.iter().chain(&mean).chain(a_best).map(|p| p.1);
        let hi = values().fold(f64::NEG_INFINITY, f64::max);
        // No path is shorter than the optimum: the axis starts there, so a best-so-far equal
        // to it lies on the bottom row with the optimum's line.
        let lo = optimum.unwrap_or_else(|| values().fold(f64::INFINITY, f64::min));
        let hi = if hi - lo < 1e-9 {
            lo + 1.0
        } else {
            hi + (hi - lo) * 0.05
        };
        let lo = if optimum.is_some() {
            lo
        } else {
            (lo - (hi - lo) * 0.05).max(0.0)
        };
        // The iterations so far, growing to K (the early ones are what a tuner watches).
        let done = stats
            .last()
            .map_or(1, |s| s.k)
            .max(a_best.last().map_or(1, |p| p.0 as usize));
        let x_end = nice_ceil(done as f64).min(kk as f64).max(done as f64);
        // From 0 on round scales (0 5 10), else from the first iteration (1 2).
        let x_start = if x_end >= 10.0 || x_end <= 1.0 {
            0.0
        } else {
            1.0
        };
        // Whole iterations only: the middle label where the middle is one.
        let mid = (x_start + x_end) / 2.0;
        let mut x_labels = vec![format!("{x_start:.0}")];
        if mid.fract() == 0.0 {
            x_labels.push(format!("{mid:.0}"));
        }
        x_labels.push(format!("{x_end:.0}"));
        Plot {
            kk,
            optimum,
            y_labels: [
                format!("{lo:.1}"),
                format!("{:.1}", (lo + hi) / 2.0),
                format!("{hi:.1}"),
            ],
            y: (lo, hi),
            x: (x_start, x_end),
            x_labels,
            best,
            mean,
            reference,
        }
    }

    /// Something to draw: a line with a point.
    fn drawn(&self) -> bool {
        !(self.best.is_empty()
            && self.mean.is_empty()
            && self.reference.as_ref().is_none_or(Vec::is_empty))
    }

    /// Where the plotting area is inside the chart's border `inner`, as ratatui's chart
    /// lays it out: the y labels (or the first x label, less one) on the left, at most a
    /// third of the width, then the y axis; the x labels and the x axis on the bottom rows.
    fn graph_area(&self, inner: Rect) -> Rect {
        let labels = self.y_labels.iter().map(|l| l.chars().count()).max();
        let first_x = self.x_labels.first().map_or(0, |l| l.chars().count());
        let left = (labels.unwrap_or(0).max(first_x.saturating_sub(1)) as u16).min(inner.width / 3);
        let x = inner.x + left + 1;
        Rect::new(
            x,
            inner.y,
            inner.right().saturating_sub(x),
            inner.height.saturating_sub(2),
        )
    }
}

pub fn render(scene: &Scene, area: Rect, buf: &mut Buffer) {
    let plot = Plot::of(scene);
    let c = scene.colony();
    let stats = c.stats();
    let drawn = plot.drawn();
    let changes = drawn && !scene.change_iterations().is_empty();
    let block = Block::bordered().title(title(
        scene,
        area,
        plot.kk,
        plot.optimum.is_some(),
        plot.reference.is_some(),
        changes,
    ));
    if !drawn {
        let inner = block.inner(area);
        block.render(area, buf);
        if inner.height > 0 {
            let text = if !stats.is_empty() {
                "no ant has reached T yet".to_string()
            } else if scene.interactive {
                format!(
                    "no iteration yet ({} runs one)",
                    scene.key(Command::Step(crate::colony::Grain::Iteration))
                )
            } else {
                "no iteration yet".into()
            };
            buf.set_stringn(
                inner.x + 1,
                inner.y,
                text,
                inner.width.saturating_sub(1) as usize,
                paint(scene, Style::new().fg(Color::DarkGray)),
            );
        }
        return;
    }
    let ((x_start, x_end), (lo, hi)) = (plot.x, plot.y);
    // A value above the optimum is drawn above the optimum's row (see [`Squeeze`]).
    let rows = plot.graph_area(area.inner(Margin::new(1, 1))).height;
    let squeeze = Squeeze::of(plot.optimum, (lo, hi), rows);
    let lift = |points: &[(f64, f64)]| lifted(points, squeeze.as_ref());
    let (best, mean) = (lift(&plot.best), lift(&plot.mean));
    let reference = plot.reference.as_deref().map(lift);
    // The middle label says the value drawn at the middle.
    let mut y_labels = plot.y_labels.clone();
    if let Some(s) = &squeeze {
        y_labels[1] = format!("{:.1}", s.value_at((lo + hi) / 2.0));
    }
    let opt_line: Vec<(f64, f64)> = plot
        .optimum
        .map_or(Vec::new(), |o| vec![(x_start, o), (x_end, o)]);
    // Drawn bottom-up: the optimum, the mean, then the best so far on top.
    let mut sets = Vec::new();
    let marks = super::marks::change_lines(scene, plot.x, lo, hi);
    for m in &marks {
        sets.push(dataset(scene, Color::Magenta, m));
    }
    if !opt_line.is_empty() {
        sets.push(dataset(scene, Color::Green, &opt_line));
    }
    sets.push(dataset(scene, Color::Yellow, &mean));
    if let Some(a) = reference.as_ref().filter(|a| !a.is_empty()) {
        sets.push(dataset(scene, super::ab::A_COLOR, a));
    }
    sets.push(dataset(scene, Color::Cyan, &best));
    let gray = paint(scene, Style::new().fg(Color::Gray));
    Chart::new(sets)
        .block(block)
        .legend_position(None)
        .x_axis(
            Axis::default()
                .style(gray)
                .bounds([x_start, x_end])
                .labels(plot.x_labels.clone()),
        )
        .y_axis(
            Axis::default()
                .style(gray)
                .bounds([lo, hi])
                .labels(y_labels),
        )
        .render(area, buf);
}

/// The iteration under a click at (`x`, `y`) on the chart drawn in `area`: the one whose
/// point is drawn in that column (within the iterations finished), if the click is on the
/// plotting area.
pub fn iteration_at(scene: &Scene, area: Rect, x: u16, y: u16) -> Option<usize> {
    let plot = Plot::of(scene);
    if !plot.drawn() {
        return None;
    }
    let g = plot.graph_area(area.inner(Margin::new(1, 1)));
    if g.width == 0 || !g.contains(Position::new(x, y)) {
        return None;
    }
    // The canvas has two Braille dots per column: a value v lands on dot
    // (v − start)/(end − start)·(2w − 1); the column's dots are its 2c and 2c + 1.
    let dots = (2 * g.width - 1) as f64;
    let at = (2 * (x - g.x)) as f64 + 0.5;
    let (start, end) = plot.x;
    let k = (start + at / dots * (end - start)).round().max(1.0) as usize;
    let done = scene.colony().stats().last().map_or(0, |s| s.k);
    (done > 0).then(|| k.min(done))
}

/// The optimum's row of a plot `rows` cells high over `y` = (optimum, top) kept for the
/// optimum alone: values above it are drawn on (optimum, top] squeezed linearly onto
/// [`floor`, top], so none lands in the optimum's row of Braille dots (where it would
/// look equal to the optimum and cover its line, a cell showing one line's colour),
/// and their order and proportions stay; a value equal to the optimum stays on it.
/// `y_at` is the value drawn at a height (for the axis's labels).
struct Squeeze {
    opt: f64,
    floor: f64,
    hi: f64,
}

impl Squeeze {
    fn of(optimum: Option<f64>, y: (f64, f64), rows: u16) -> Option<Squeeze> {
        let (lo, hi) = y;
        let opt = optimum.filter(|_| rows > 1 && hi > lo)?;
        // The canvas puts v on dot row (hi − v)/(hi − lo)·(4·rows − 1) from the top,
        // rounded to the nearest; the optimum's cell row holds the bottom four: 4.5 dots
        // up is above it.
        let dots = f64::from(4 * rows - 1);
        Some(Squeeze {
            opt,
            floor: lo + 4.5 / dots * (hi - lo),
            hi,
        })
    }

    fn drawn(&self, v: f64) -> f64 {
        if v > self.opt + 1e-9 * self.opt.abs().max(1.0) {
            self.floor + (v - self.opt) / (self.hi - self.opt) * (self.hi - self.floor)
        } else {
            v
        }
    }

    /// The value drawn at height `h` (above the floor; the optimum below it).
    fn value_at(&self, h: f64) -> f64 {
        if h <= self.floor {
            self.opt
        } else {
            self.opt + (h - self.floor) / (self.hi - self.floor) * (self.hi - self.opt)
        }
    }
}

fn lifted(points: &[(f64, f64)], squeeze: Option<&Squeeze>) -> Vec<(f64, f64)> {
    match squeeze {
        Some(s) => points.iter().map(|&(x, v)| (x, s.drawn(v))).collect(),
        None => points.to_vec(),
    }
}

fn dataset<'a>(scene: &Scene, color: Color, data: &'a [(f64, f64)]) -> Dataset<'a> {
    Dataset::default()
        .marker(Marker::Braille)
        .graph_type(GraphType::Line)
        .style(paint(scene, Style::new().fg(color)))
        .data(data)
}

#[cfg(test)]
mod tests {
    use super::nice_ceil;

    #[test]
    fn the_axis_ends_on_a_round_number() {
        assert_eq!(nice_ceil(6.0), 10.0);
        assert_eq!(nice_ceil(1.0), 1.0);
        assert_eq!(nice_ceil(15.0), 20.0);
        assert_eq!(nice_ceil(20.0), 20.0);
        assert_eq!(nice_ceil(51.0), 100.0);
        assert_eq!(nice_ceil(0.0), 1.0);
    }
}

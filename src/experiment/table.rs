//! Text tables for the terminal: trials, sweeps and comparisons (the race log is in
//! `tune::log`). Columns are right-aligned numbers after left-aligned labels; a missing
//! value prints as `-`.

use super::Optimum;
use super::compare::Comparison;
use super::guided::{self, RowGuided};
use super::stats::{Gap, TrialStats};
use super::sweep::Sweep;
use super::trials::Trials;
use std::fmt::Write;

/// A table of text cells: the first `labels` columns are left-aligned, the rest right.
#[derive(Clone, Debug, Default)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    pub labels: usize,
}

impl Table {
    pub fn new(header: &[&str], labels: usize) -> Table {
        Table {
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
            labels,
        }
    }

    pub fn push(&mut self, row: Vec<String>) {
        self.rows.push(row);
    }

    pub fn render(&self) -> String {
        let cols = self.header.len();
        let width = |c: usize| {
            std::iter::once(&self.header)
                .chain(&self.rows)
                .filter_map(|r| r.get(c))
                .map(|s| s.chars().count())
                .max()
                .unwrap_or(0)
        };
        let widths: Vec<usize> = (0..cols).map(width).collect();
        let line = |row: &[String]| {
            let cells: Vec<String> = row
                .iter()
                .enumerate()
                .map(|(c, s)| {
                    let w = widths.get(c).copied().unwrap_or(0);
                    if c < self.labels {
                        format!("{s:<w$}")
                    } else {
                        format!("{s:>w$}")
                    }
                })
                .collect();
            cells.join("  ").trim_end().to_string() + "\n"
        };
        let mut out = line(&self.header);
        let total: usize = widths.iter().sum::<usize>() + 2 * cols.saturating_sub(1);
        out += &"─".repeat(total);
        out += "\n";
        for r in &self.rows {
            out += &line(r);
        }
        out
    }
}

/// `v` with `digits` decimals, or `-`.
pub fn num(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(v) if v.is_finite() => format!("{v:.digits$}"),
        _ => "-".into(),
    }
}

/// A standard deviation over `runs` runs with `digits` decimals: "—" over a single run,
/// where a population std of 0 would read as "no variation" when nothing could vary;
/// `-` when there is none at all.
pub fn std_num(std: Option<f64>, runs: usize, digits: usize) -> String {
    match std {
        Some(_) if runs == 1 => "—".into(),
        _ => num(std, digits),
    }
}

fn int(v: Option<usize>) -> String {
    v.map_or("-".into(), |v| v.to_string())
}

fn signed(v: Option<i64>) -> String {
    v.map_or("-".into(), |v| format!("{v:+}"))
}

pub fn percent(rate: f64) -> String {
    format!("{:.0}%", rate * 100.0)
}

/// One line naming the optimum the gaps are measured against.
pub fn optimum_line(o: &Optimum) -> String {
    match (o.length, o.turns) {
        (Some(l), Some(t)) => format!(
            "optimum: A* length {l:.4}; fewest turns among shortest paths {t} (length gaps \
are measured from the A* length, Δturns from {t} for best paths of that length only)\n"
        ),
        _ => "optimum: the target is unreachable (no planner finds a path)\n".into(),
    }
}

/// The cells of a colony row: length best/mean/std, convergence best/mean/std, turns
/// best/mean, gaps, success rate, time per run.
fn colony_cells(s: &TrialStats, gap: &Gap) -> Vec<String> {
    let l = s.length;
    let c = s.convergence;
    vec![
        num(l.map(|l| l.best), 4),
        num(l.map(|l| l.mean), 4),
        std_num(l.map(|l| l.std), s.succeeded, 4),
        num(c.map(|c| c.best), 0),
        num(c.map(|c| c.mean), 2),
        std_num(c.map(|c| c.std), s.succeeded, 2),
        int(s.best_path_turns),
        int(s.turns_best),
        num(s.turns_mean, 2),
        num(gap.best, 2),
        num(gap.mean, 2),
        signed(gap.turns),
        percent(s.success_rate),
        format!("{:.0}", s.moves_per_run),
        format!("{:.1} ms", s.seconds_per_run * 1e3),
    ]
}

const COLONY_HEADER: [&str; 15] = [
    "best",
    "mean",
    "std",
    "conv best",
    "conv mean",
    "conv std",
    "path turns",
    "min turns",
    "mean turns",
    "gap %",
    "mean gap %",
    "Δturns",
    "success",
    "moves/run",
    "time/run",
];

const LEGEND: &str = "length and convergence: best / mean / population std over the runs \
that found a path; path turns: turns of the shortest path found; min/mean turns: over the \
runs' best paths; gap %: above the A* length; Δturns: path turns − the fewest turns among \
shortest paths, shown only when the shortest path found is a shortest path (a longer path may \
bend less); moves/run: ant moves per run, counted (the cost objective); time/run: wall clock\n";

/// A row of Tables 4–9 for one batch of trials.
pub fn trials_table(what: &str, t: &Trials) -> String {
    let mut header = vec!["runs"];
    header.extend(COLONY_HEADER);
    let mut table = Table::new(&header, 0);
    let mut row = vec![t.stats.runs.to_string()];
    row.extend(colony_cells(&t.stats, &t.stats.gap(&t.optimum)));
    table.push(row);
    let mut out = format!("trials: {what}, seeds {}..\n", t.seed);
    out += &optimum_line(&t.optimum);
    out += LEGEND;
    out += "\n";
    out += &table.render();
    if let Some(g) = &t.guided {
        out += &guided_lines(&[("trials", g)]);
    }
    out += &interrupted_line(t.interrupted, t.stats.runs, t.requested);
    out
}

/// The guided optimum beside A* for each row and the split of its mean (and best) gap.
pub fn guided_lines(rows: &[(&str, &RowGuided)]) -> String {
    if rows.is_empty() {
        return String::new();
    }
    let mut out = String::from(
        "\nguided optimum (the shortest walk an ant under the row's direction guidance and \
diagonal rule can make with dead_end = die) and the gap split: structural = A* to the guided \
optimum, which no colony of that guidance can close; search = the rest\n",
    );
    let width = rows.iter().map(|r| r.0.chars().count()).max().unwrap_or(0);
    for (name, g) in rows {
        let astar = num(g.astar, 4);
        let _ = writeln!(
            out,
            "  {name:<width$}  A* {astar}, guided optimum {}",
            guided::describe(&g.optimum)
        );
        let pad = " ".repeat(width + 4);
        match (&g.mean, &g.best) {
            (Some(m), Some(b)) if m.to_string() == b.to_string() => {
                let _ = writeln!(out, "{pad}mean and best: {m}");
            }
            (m, b) => {
                for (what, s) in [("mean", m), ("best", b)] {
                    if let Some(s) = s {
                        let _ = writeln!(out, "{pad}{what}: {s}");
                    }
                }
            }
        }
    }
    let _ = writeln!(
        out,
        "  (guided optimum computed in {:.3} s)",
        guided::seconds(rows.iter().map(|r| r.1))
    );
    out
}

fn interrupted_line(interrupted: bool, done: usize, asked: usize) -> String {
    if interrupted {
        format!("stopped early: {done} of {asked} runs finished\n")
    } else {
        String::new()
    }
}

/// Section 3.6's table: one row per value.
pub fn sweep_table(what: &str, s: &Sweep) -> String {
    let mut table = Table::new(
        &[
            &s.param,
            "success",
            "mean length",
            "best length",
            "mean gap %",
            "mean turns",
            "best turns",
            "mean conv",
            "time/run",
        ],
        0,
    );
    for r in &s.rows {
        let st = &r.stats;
        let gap = st.gap(&s.optimum);
        table.push(vec![
            r.value.to_string(),
            percent(st.success_rate),
            num(st.length.map(|l| l.mean), 4),
            num(st.length.map(|l| l.best), 4),
            num(gap.mean, 2),
            num(st.turns_mean, 2),
            int(st.turns_best),
            num(st.convergence.map(|c| c.mean), 2),
            format!("{:.1} ms", st.seconds_per_run * 1e3),
        ]);
    }
    let mut out = format!(
        "sweep of {}: {what}, {} runs per value (seeds {}..)\n",
        s.param, s.runs, s.seed
    );
    out += &optimum_line(&s.optimum);
    out += "\n";
    out += &table.render();
    if s.interrupted {
        out += "stopped early: rows with fewer runs are incomplete\n";
    }
    out
}

/// Tables 2 and 4: the baselines (one run each) and the colonies (`runs` each).
pub fn compare_table(what: &str, c: &Comparison) -> String {
    let mut header = vec!["algorithm", "expanded"];
    header.extend(COLONY_HEADER);
    header.push("dominated by");
    let mut table = Table::new(&header, 1);
    for b in &c.baselines {
        let (len, turns) = if b.found {
            (Some(b.length), Some(b.turns))
        } else {
            (None, None)
        };
        let gap = len.and_then(|l| super::stats::gap_percent(l, c.optimum.length));
        let dturns = super::stats::turns_gap(turns, gap, &c.optimum);
        table.push(vec![
            b.algo.name().to_string(),
            b.expanded.to_string(),
            num(len, 4),
            num(len, 4),
            num(len.map(|_| 0.0), 4),
            "-".into(),
            "-".into(),
            "-".into(),
            int(turns),
            int(turns),
            num(turns.map(|t| t as f64), 2),
            num(gap, 2),
            num(gap, 2),
            signed(dturns),
            percent(if b.found { 1.0 } else { 0.0 }),
            "-".into(),
            format!("{:.3} ms", b.seconds * 1e3),
            "-".into(),
        ]);
    }
    let dominated = c.dominated_by();
    for (r, d) in c.colonies.iter().zip(&dominated) {
        let mut row = vec![r.name.clone(), "-".into()];
        row.extend(colony_cells(&r.stats, &r.stats.gap(&c.optimum)));
        row.push(d.unwrap_or("-").to_string());
        table.push(row);
    }
    let mut out = format!(
        "compare: {what}, diagonal {}, colonies {} runs each (seeds {}..)\n",
        c.rule, c.runs, c.seed
    );
    out += &optimum_line(&c.optimum);
    if let Some(eta) =
        super::differences::eta_line(c.colonies.iter().map(|r| (r.name.as_str(), &r.config)))
    {
        out += &eta;
        out += "\n";
    }
    out += "baselines run once (deterministic)\n";
    out += LEGEND;
    out += "\n";
    out += &table.render();
    out += &dominance_line(&dominated);
    let guided: Vec<(&str, &RowGuided)> = c
        .colonies
        .iter()
        .filter_map(|r| Some((r.name.as_str(), r.guided.as_ref()?)))
        .collect();
    out += &guided_lines(&guided);
    out += &paired_table(c);
    if c.interrupted {
        out += "stopped early: colony rows hold the runs finished so far\n";
    }
    out
}

/// What "dominated by" means, and which rows are on the front.
pub fn dominance_line(dominated: &[Option<&str>]) -> String {
    if dominated.len() < 2 {
        return String::new();
    }
    format!(
        "dominated by: a row no worse on mean gap %, mean turns and moves/run and better on \
one, at the same success rate (SPEC 7's three objectives); {} of {} rows dominated\n",
        dominated.iter().filter(|d| d.is_some()).count(),
        dominated.len()
    )
}

/// With a reference: every other colony row's wins/losses/ties and two-sided Wilcoxon
/// signed-rank p per metric, then the sentence that says it.
fn paired_table(c: &Comparison) -> String {
    use super::paired::Metric;
    let Some(reference) = &c.reference else {
        return String::new();
    };
    let mut table = Table::new(
        &[
            "vs reference",
            "length",
            "turns",
            "convergence (equal lengths)",
        ],
        1,
    );
    let mut sentences = String::new();
    for r in &c.colonies {
        let Some(p) = &r.paired else { continue };
        let mut row = vec![r.name.clone()];
        row.extend(Metric::ALL.iter().map(|&m| paired_cell(p, m)));
        table.push(row);
        sentences += &format!("  {}\n", p.sentence(&r.name));
    }
    format!(
        "\npaired with {reference} seed by seed: wins/losses/ties (a win is a seed where the \
row is better; for length and turns a failed run is worse than any success; convergence only \
over the seeds where both found a path of the same length, \"of n\") and the two-sided \
Wilcoxon signed-rank p\n\n{}{sentences}",
        table.render()
    )
}

/// "3/1/16  p = 0.0287"; for convergence "3/1/2 of 6  p = 0.250" (the seeds where both
/// found the same length).
pub fn paired_cell(p: &super::paired::Paired, m: super::paired::Metric) -> String {
    let t = p.get(m);
    let of = if t.left_out.is_some() {
        format!(" of {}", t.n)
    } else {
        String::new()
    };
    format!(
        "{}/{}/{}{of}  {}",
        t.wins,
        t.losses,
        t.ties,
        super::paired::p_text(t.p())
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_aligns_labels_left_and_numbers_right() {
        let mut t = Table::new(&["name", "value"], 1);
        t.push(vec!["a".into(), "1.5".into()]);
        t.push(vec!["longer".into(), "22.25".into()]);
        let text = t.render();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "name    value");
        assert_eq!(lines[2], "a         1.5");
        assert_eq!(lines[3], "longer  22.25");
        assert_eq!(num(None, 2), "-");
        assert_eq!(num(Some(f64::INFINITY), 2), "-");
        assert_eq!(std_num(Some(0.0), 1, 2), "—", "one run has no spread");
        assert_eq!(std_num(Some(0.0), 2, 2), "0.00");
        assert_eq!(std_num(None, 0, 2), "-");
    }
}

//! The readable report of one run, printed by `antlab run` and by `antlab run --replay`.

use antlab::colony::RunResult;

fn fmt_len(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.4}"))
}

/// The readable report of one run.
pub fn summary(what: &str, r: &RunResult, seconds: f64, moves: u64) -> String {
    let mut out = format!("run: {what}\n");
    let k = r.iterations.len();
    if r.found {
        out += &format!(
            "best length  {:.6}   turns {}   converged at iteration {} of {k}\n",
            r.best_length.unwrap_or(f64::NAN),
            r.turns.unwrap_or(0),
            r.convergence_iteration.unwrap_or(0)
        );
    } else {
        out += &format!("no path found in {k} iterations\n");
    }
    let rate = if seconds > 0.0 {
        moves as f64 / seconds
    } else {
        0.0
    };
    out += &format!(
        "time         {:.2} ms   ({moves} ant moves, {:.1} M moves/s)\n",
        seconds * 1e3,
        rate / 1e6
    );
    if r.found {
        let cells: Vec<String> = r.path.iter().map(|p| p.to_string()).collect();
        out += &format!("path         {}\n", cells.join(" "));
    }
    out += "\n    k      best      mean  succeeded  dead     q0\n";
    // Every iteration up to 10, then every tenth of the run, and the last.
    let step = (k / 10).max(1);
    for (i, it) in r.iterations.iter().enumerate() {
        if i < 10 || (i + 1) % step == 0 || i + 1 == k {
            out += &format!(
                "{:>5} {:>9} {:>9} {:>10} {:>5} {:>6.3}\n",
                it.k,
                fmt_len(it.best),
                fmt_len(it.mean),
                it.succeeded,
                it.dead,
                it.q0
            );
        }
    }
    out
}

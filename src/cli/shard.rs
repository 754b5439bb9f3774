//! What `--shard I/N` and `antlab merge` share: a command runs its batches through a
//! [`Campaign`] — all jobs here, one shard's slice (then it prints the partial JSON and
//! nothing else), or the runs read back from merged parts.

use super::common::Progress;
use super::{bad, emit};
use antlab::experiment::shard::{Campaign, Merged, Shard};

/// Where a command's runs come from.
pub enum Source<'m> {
    /// Run them here (all, or the slice `--shard` names).
    Here(Option<Shard>),
    /// Read them from the parts `antlab merge` combined.
    Merged(&'m Merged),
}

/// Runs `body` with the campaign `source` asks for, a progress bar over the jobs it runs
/// (`total` for the whole command). Returns `None` for a shard, after printing its partial
/// JSON (the command's arguments without `--shard` go into it, for `merge`).
pub fn campaign<T>(
    command: &str,
    source: &Source<'_>,
    total: usize,
    body: impl FnOnce(&mut Campaign<'_>) -> anyhow::Result<T>,
) -> anyhow::Result<Option<T>> {
    // All the runs, not a shard's slice: the merge holds them all.
    if let Some(why) = antlab::experiment::too_many_runs(total) {
        return Err(bad(format!("{command}: {total} runs in all: {why}")));
    }
    match source {
        Source::Merged(m) => {
            let mut c = Campaign::merged(m);
            let out = body(&mut c)?;
            c.check_merged().map_err(bad)?;
            Ok(Some(out))
        }
        Source::Here(shard) => {
            let slice = match shard {
                Some(s) => (0..total).filter(|&j| s.takes(j)).count(),
                None => total,
            };
            let progress = Progress::new(slice, command);
            let (out, part) = progress.run(|control| {
                let mut c = match shard {
                    Some(s) => Campaign::shard(*s, control),
                    None => Campaign::all(control),
                };
                let out = body(&mut c);
                (out, c.part(command, args_without_shard()))
            });
            let out = out?;
            match part {
                Some(part) => {
                    emit(&format!("{}\n", serde_json::to_string(&part)?))?;
                    Ok(None)
                }
                None => Ok(Some(out)),
            }
        }
    }
}

/// This process's arguments after `antlab`, without `--shard I/N` (or `--shard=I/N`).
fn args_without_shard() -> Vec<String> {
    let mut out = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--shard" {
            args.next();
        } else if !a.starts_with("--shard=") {
            out.push(a);
        }
    }
    out
}

/// The `--shard I/N` flag of trials, sweep, compare and report.
#[derive(clap::Args, Debug, Clone, Copy, Default)]
pub struct ShardArg {
    /// Run only the I-th of N disjoint slices of the runs and print them as one partial JSON
    /// (`antlab merge` combines the N parts into this command's output)
    #[arg(long, value_name = "I/N", value_parser = |s: &str| s.parse::<Shard>())]
    pub shard: Option<Shard>,
}

//! Subcommands of the binary, one file each, and what they share: loading a planning
//! problem from flags, and turning errors into one line on stderr and an exit code.

pub mod ablate;
pub mod color;
pub mod common;
pub mod compare;
pub mod completions;
pub mod man;
pub mod merge;
pub mod path;
pub mod race;
pub mod render;
pub mod replay;
pub mod report;
pub mod run;
pub mod shard;
pub mod snap;
pub mod summary;
pub mod sweep;
pub mod trials;
pub mod tui;
pub mod tune;

use std::fmt;
use std::process::ExitCode;

/// Bad input from the user (a file, a flag, a value): exit code 2 with one line.
#[derive(Debug)]
pub struct BadInput(pub String);

impl fmt::Display for BadInput {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// A long command stopped on request (Ctrl-C) and saved what it needs to continue: the
/// message says how; exit code 130, as for an interrupted command.
#[derive(Debug)]
pub struct Interrupted(pub String);

impl fmt::Display for Interrupted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Interrupted {}

/// Stdout was closed by its reader (`antlab … | head -0`): not a failure. Like a Unix
/// tool, antlab stops at once, prints nothing more and exits with code 0.
#[derive(Debug)]
pub struct ClosedPipe;

impl fmt::Display for ClosedPipe {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("standard output was closed")
    }
}

impl std::error::Error for ClosedPipe {}

/// Writes `text` to stdout (every command's output goes through here, never `print!`,
/// which panics on a closed pipe); a closed pipe is [`ClosedPipe`].
pub fn emit(text: &str) -> CliResult {
    write_to(&mut std::io::stdout().lock(), text).map_err(|e| {
        match e.downcast::<std::io::Error>() {
            // A full disk or `ulimit -f` under `> file`: the results are not where they
            // were sent, and the line says where that was.
            Ok(io) => anyhow::anyhow!(
                "cannot write the results to stdout: {}",
                antlab::fsio::describe(&io)
            ),
            Err(other) => other,
        }
    })
}

/// [`emit`] for stderr (the race log, notes, errors). A stderr that cannot be written to
/// (closed by `2>&1 | head`) is not a reason to stop: what stderr says is never a result,
/// so the command goes on and writes its results.
pub fn emit_err(text: &str) -> CliResult {
    let _ = write_to(&mut std::io::stderr().lock(), text);
    Ok(())
}

fn write_to(out: &mut impl std::io::Write, text: &str) -> CliResult {
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(anyhow::Error::new(ClosedPipe)),
        other => Ok(other?),
    }
}

/// Wraps any displayable error as bad input.
pub fn bad(e: impl fmt::Display) -> anyhow::Error {
    anyhow::Error::new(BadInput(e.to_string()))
}

pub type CliResult = anyhow::Result<()>;

/// Help and version go out as clap prints them; a usage error becomes one line on stderr
/// naming the flag, and exit code 2.
pub fn clap_exit(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::SUCCESS
        }
        _ => {
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("invalid command line");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            let _ = emit_err(&format!("antlab: {first}\n"));
            ExitCode::from(2)
        }
    }
}

/// Prints the error (one line) and maps it to the exit code: 2 for bad input, 130 for a
/// command stopped by Ctrl-C or SIGTERM (also when it wrote partial results), 1 otherwise.
pub fn exit_code(result: CliResult) -> ExitCode {
    // Results written after a stop request are partial, and the exit code says so.
    let result = match (result, common::stopped_early()) {
        (Ok(()), Some(partial)) => Err(anyhow::Error::new(Interrupted(partial))),
        (other, _) => other,
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.downcast_ref::<ClosedPipe>().is_some() => ExitCode::SUCCESS,
        Err(e) => {
            let one_line = e.to_string().replace('\n', " ");
            let _ = emit_err(&format!("antlab: {one_line}\n"));
            if e.downcast_ref::<BadInput>().is_some() {
                ExitCode::from(2)
            } else if e.downcast_ref::<Interrupted>().is_some() {
                ExitCode::from(130)
            } else {
                ExitCode::from(1)
            }
        }
    }
}

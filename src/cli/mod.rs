//! Subcommands of the binary, one file each, and what they share: loading a planning
//! problem from flags, and turning errors into one line on stderr and an exit code.

pub mod common;
pub mod compare;
pub mod path;
pub mod render;
pub mod run;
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
            eprintln!("antlab: {first}");
            ExitCode::from(2)
        }
    }
}

/// Prints the error (one line) and maps it to the exit code: 2 for bad input, 1 otherwise.
pub fn exit_code(result: CliResult) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let one_line = e.to_string().replace('\n', " ");
            eprintln!("antlab: {one_line}");
            if e.downcast_ref::<BadInput>().is_some() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}

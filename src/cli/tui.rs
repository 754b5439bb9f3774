//! `antlab tui` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct TuiArgs {}

pub fn run(_args: TuiArgs) -> CliResult {
    Err(anyhow::anyhow!("the workbench is not implemented yet"))
}

//! `antlab sweep` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct SweepArgs {}

pub fn run(_args: SweepArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab sweep` is not implemented yet"))
}

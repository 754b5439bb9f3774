//! `antlab run` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct RunArgs {}

pub fn run(_args: RunArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab run` is not implemented yet"))
}

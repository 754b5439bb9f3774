//! `antlab compare` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct CompareArgs {}

pub fn run(_args: CompareArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab compare` is not implemented yet"))
}

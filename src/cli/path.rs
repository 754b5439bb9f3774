//! `antlab path` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct PathArgs {}

pub fn run(_args: PathArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab path` is not implemented yet"))
}

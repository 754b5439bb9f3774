//! `antlab trials` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct TrialsArgs {}

pub fn run(_args: TrialsArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab trials` is not implemented yet"))
}

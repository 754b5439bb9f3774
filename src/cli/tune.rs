//! `antlab tune` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct TuneArgs {}

pub fn run(_args: TuneArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab tune` is not implemented yet"))
}

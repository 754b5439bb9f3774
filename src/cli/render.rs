//! `antlab render` (SPEC 7). Not implemented yet.

use super::CliResult;
use clap::Args;

#[derive(Args, Debug, Default)]
pub struct RenderArgs {}

pub fn run(_args: RenderArgs) -> CliResult {
    Err(anyhow::anyhow!("`antlab render` is not implemented yet"))
}

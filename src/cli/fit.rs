//! `hullfit fit FILE [--json]`.

use std::path::PathBuf;

use clap::Args;

use super::CliError;

/// Arguments of `hullfit fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    /// Hull file (TOML).
    pub file: PathBuf,
    /// Print JSON (the contract's keys) instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Runs `hullfit fit`.
pub fn run(_args: &FitArgs) -> Result<(), CliError> {
    Err(CliError::usage("fit: not built yet"))
}

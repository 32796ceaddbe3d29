//! `hullfit bench FILE [--repeat N] [--json]`.

use std::path::PathBuf;

use clap::Args;

use super::CliError;

/// Arguments of `hullfit bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Hull file (TOML).
    pub file: PathBuf,
    /// Runs per stage; the medians are reported.
    #[arg(long, default_value_t = 20, value_name = "N")]
    pub repeat: usize,
    /// Print JSON (the contract's keys).
    #[arg(long)]
    pub json: bool,
}

/// Runs `hullfit bench`.
pub fn run(_args: &BenchArgs) -> Result<(), CliError> {
    Err(CliError::usage("bench: not built yet"))
}

//! `hullfit import OFFSETS.csv -o FILE.toml`.

use std::path::PathBuf;

use clap::Args;

use super::CliError;

/// Arguments of `hullfit import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// Grid offset table (CSV).
    pub offsets: PathBuf,
    /// The hull file to write.
    #[arg(short, long, value_name = "FILE.toml")]
    pub output: PathBuf,
}

/// Runs `hullfit import`.
pub fn run(_args: &ImportArgs) -> Result<(), CliError> {
    Err(CliError::usage("import: not built yet"))
}

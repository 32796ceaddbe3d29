//! `hullfit hydro FILE [--draft T | --drafts FROM:TO:STEP] [--json | --csv]`.

use std::path::PathBuf;

use clap::Args;

use super::CliError;

/// Arguments of `hullfit hydro`.
#[derive(Debug, Args)]
pub struct HydroArgs {
    /// Hull file (TOML).
    pub file: PathBuf,
    /// Draft above the baseline (default: the design draft).
    #[arg(long, conflicts_with = "drafts", allow_hyphen_values = true)]
    pub draft: Option<f64>,
    /// A table over drafts FROM:TO:STEP, e.g. 1:6.25:0.25.
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub drafts: Option<String>,
    /// Print JSON (an object, or an array with --drafts).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV, one row per draft.
    #[arg(long)]
    pub csv: bool,
}

/// Runs `hullfit hydro`.
pub fn run(_args: &HydroArgs) -> Result<(), CliError> {
    Err(CliError::usage("hydro: not built yet"))
}

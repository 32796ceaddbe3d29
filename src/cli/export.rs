//! `hullfit export FILE [--mesh OUT.stl|OUT.obj] [--svg OUT.svg] [--segments N] ...`.

use std::path::PathBuf;

use clap::Args;

use super::CliError;

/// Arguments of `hullfit export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// Hull file (TOML).
    pub file: PathBuf,
    /// Write the lofted mesh; the format follows the extension (.stl or .obj).
    #[arg(long, value_name = "OUT.stl|OUT.obj")]
    pub mesh: Option<PathBuf>,
    /// Write the SVG body plan.
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// Girth segments per section (equal arc length).
    #[arg(long, default_value_t = 1000, value_name = "N")]
    pub segments: usize,
}

/// Runs `hullfit export`.
pub fn run(_args: &ExportArgs) -> Result<(), CliError> {
    Err(CliError::usage("export: not built yet"))
}

//! `hullfit [FILE]`: the editor on a terminal, the hull summary otherwise.

use std::path::Path;

use super::{CliError, TuiArgs};

/// Opens FILE in the editor, or prints its summary when stdout is not a terminal.
pub fn run(_file: Option<&Path>, _args: &TuiArgs) -> Result<(), CliError> {
    Err(CliError::usage("open: not built yet"))
}

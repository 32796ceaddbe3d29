//! `hullfit [FILE]`: the editor on a terminal, the hull summary otherwise.
//!
//! The editor is not built yet: on a terminal this prints the summary too, with a note.

use std::io::IsTerminal;
use std::path::Path;

use super::{CliError, TuiArgs};
use crate::hull;

/// Opens FILE in the editor, or prints its summary when stdout is not a terminal (or with
/// `--summary`). Without FILE there is nothing to summarise: a short note goes to stderr.
pub fn run(file: Option<&Path>, args: &TuiArgs) -> Result<(), CliError> {
    let Some(path) = file else {
        eprintln!(
            "hullfit: no hull file given: a new, empty hull (0 stations). Give a hull file \
             (`hullfit FILE.toml`), or make one from a table of offsets with `hullfit import \
             OFFSETS.csv -o FILE.toml`."
        );
        return Ok(());
    };
    let hull = hull::load_hull(path)?;
    if args.summary || !std::io::stdout().is_terminal() {
        print!("{}", hull::summary(&hull));
    } else {
        // The editor's place; until it exists, the summary with a note.
        print!("{}", hull::summary(&hull));
        eprintln!("hullfit: the interactive editor is not available yet; this is the summary");
    }
    Ok(())
}

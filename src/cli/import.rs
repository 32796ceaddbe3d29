//! `hullfit import OFFSETS.csv -o FILE.toml [--transposed] [--name NAME] [--units m|mm|ft]`.

use std::path::PathBuf;

use clap::Args;

use super::CliError;
use crate::hull::{self, ImportOptions, Layout, Units};

/// Arguments of `hullfit import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// Grid offset table (CSV: `,`, `;` or tab separated; see docs/import.md).
    pub offsets: PathBuf,
    /// The hull file to write (overwritten if it exists; the old one is kept as FILE.toml.bak).
    #[arg(short, long, value_name = "FILE.toml")]
    pub output: PathBuf,
    /// Stations are rows (first column x, first row z). Detected from the top-left label
    /// (`x\z`, `station`, ...) when not given.
    #[arg(long)]
    pub transposed: bool,
    /// The hull's name (default: the CSV file's name without its extension).
    #[arg(long)]
    pub name: Option<String>,
    /// The length unit of the table's numbers.
    #[arg(long, default_value = "m", value_parser = ["m", "mm", "ft"])]
    pub units: String,
}

/// Runs `hullfit import`: reads the table, writes the hull file, reports on stderr.
pub fn run(args: &ImportArgs) -> Result<(), CliError> {
    let units = Units::parse(&args.units)
        .ok_or_else(|| CliError::usage(format!("--units {}: use m, mm or ft", args.units)))?;
    let name = args.name.clone().or_else(|| {
        args.offsets
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
    });
    let options = ImportOptions {
        layout: if args.transposed {
            Layout::Transposed
        } else {
            Layout::Auto
        },
        name,
        units,
    };
    let imported = hull::read_offsets(&args.offsets, &options)?;
    let existed = args.output.exists();
    hull::save_hull(&args.output, &imported.hull, None)?;
    let layout = match imported.layout {
        Layout::Transposed => "transposed layout",
        _ => "classic layout",
    };
    let separator = match imported.separator {
        '\t' => "tab".to_owned(),
        c => format!("'{c}'"),
    };
    let mut notes = format!("{layout}, {separator}-separated");
    if imported.decimal_comma {
        notes.push_str(", decimal commas");
    }
    if imported.keel_points_added > 0 {
        notes.push_str(&format!(
            ", {} keel point(s) added",
            imported.keel_points_added
        ));
    }
    let out = args.output.display();
    let overwrote = if existed {
        format!("; overwrote the existing {out} (the old one is now {out}.bak)")
    } else {
        String::new()
    };
    eprintln!(
        "hullfit: imported {} stations, {} points from {} ({notes}) into {out}{overwrote}",
        imported.hull.stations.len(),
        imported.hull.point_count(),
        args.offsets.display(),
    );
    Ok(())
}

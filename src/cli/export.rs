//! `hullfit export FILE [--mesh OUT.stl|OUT.obj] [--svg OUT.svg] [--dxf OUT.dxf] ...`.

use std::path::{Path, PathBuf};

use clap::Args;

use super::CliError;
use crate::export::{self, BodyPlanOptions, ExportError};
use crate::fitted::FittedHull;
use crate::hull::{self, Hull};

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
    /// Write the body plan as DXF, every section an exact SPLINE.
    #[arg(long, value_name = "OUT.dxf")]
    pub dxf: Option<PathBuf>,
    /// Girth segments per section (equal arc length).
    #[arg(long, default_value_t = 1000, value_name = "N")]
    pub segments: usize,
    /// Body plans: overlay the offsets (the fit points).
    #[arg(long)]
    pub points: bool,
    /// Body plans: add the control polygons.
    #[arg(long)]
    pub control: bool,
    /// SVG body plan: pixels per metre of hull (default: at least 4000 px across).
    #[arg(long, value_name = "PX")]
    pub scale: Option<f64>,
}

/// Loads and fits the hull, refusing hulls whose stations cannot all be fitted.
pub(super) fn load_fitted(file: &Path) -> Result<(Hull, FittedHull), CliError> {
    let hull = hull::load_hull(file)?;
    let origin = file.display().to_string();
    hull.ready_for_loft(&origin)?;
    let fitted = FittedHull::new(&hull);
    let failed: Vec<String> = fitted
        .failures()
        .map(|(i, e)| {
            format!(
                "{origin}: station \"{}\" (index {i}): {e}",
                hull.station_name(i)
            )
        })
        .collect();
    if failed.is_empty() {
        Ok((hull, fitted))
    } else {
        Err(CliError::data(failed.join("\n")))
    }
}

fn export_error(path: &Path, e: ExportError) -> CliError {
    let message = format!("{}: {e}", path.display());
    if e.is_io() {
        CliError::io(message)
    } else {
        CliError::data(message)
    }
}

/// Says on stderr that an existing file is being replaced (the CLI overwrites, as usual).
fn note_overwrite(path: &Path) {
    if path.exists() {
        eprintln!("hullfit: overwriting {}", path.display());
    }
}

/// Runs `hullfit export`.
pub fn run(args: &ExportArgs) -> Result<(), CliError> {
    if args.mesh.is_none() && args.svg.is_none() && args.dxf.is_none() {
        return Err(CliError::usage(
            "export: nothing to write; give --mesh OUT.stl|OUT.obj, --svg OUT.svg or --dxf OUT.dxf",
        ));
    }
    if args.segments == 0 {
        return Err(CliError::usage("export: --segments must be at least 1"));
    }
    let (hull, fitted) = load_fitted(&args.file)?;
    let opts = BodyPlanOptions {
        points: args.points,
        control: args.control,
        px_per_metre: args.scale,
        grid_step: None,
    };
    if let Some(path) = &args.svg {
        note_overwrite(path);
        export::write_body_plan_svg(path, &hull, &fitted, &opts)
            .map_err(|e| export_error(path, e))?;
        eprintln!("hullfit: wrote the body plan to {}", path.display());
    }
    if let Some(path) = &args.dxf {
        note_overwrite(path);
        export::write_body_plan_dxf(path, &hull, &fitted, &opts)
            .map_err(|e| export_error(path, e))?;
        eprintln!("hullfit: wrote the DXF body plan to {}", path.display());
    }
    if let Some(path) = &args.mesh {
        return Err(CliError::usage(format!(
            "export: {}: mesh export needs the loft module",
            path.display()
        )));
    }
    Ok(())
}

//! Hydrostatics as text: the contract's keys with their units, a human-readable table, CSV.

use std::fmt::Write as _;

use super::Hydrostatics;
use crate::hull::Units;

/// The contract's keys, in order (the JSON field names and the CSV header).
pub const KEYS: [&str; 21] = [
    "draft",
    "volume",
    "displacement",
    "lcb",
    "vcb",
    "wpa",
    "lcf",
    "bmt",
    "bml",
    "kmt",
    "kml",
    "cb",
    "cp",
    "cm",
    "cwp",
    "tpc",
    "mct",
    "wetted_surface",
    "lwl",
    "bwl",
    "midship_area",
];

/// What a key measures, for the single-draft listing.
fn description(key: &str) -> &'static str {
    match key {
        "draft" => "draft above baseline",
        "volume" => "immersed volume",
        "displacement" => "displacement (rho V)",
        "lcb" => "centre of buoyancy from AP",
        "vcb" => "centre of buoyancy above baseline (KB)",
        "wpa" => "waterplane area",
        "lcf" => "centre of flotation from AP",
        "bmt" => "transverse metacentric radius",
        "bml" => "longitudinal metacentric radius",
        "kmt" => "transverse metacentre above baseline",
        "kml" => "longitudinal metacentre above baseline",
        "cb" => "block coefficient",
        "cp" => "prismatic coefficient",
        "cm" => "midship section coefficient",
        "cwp" => "waterplane coefficient",
        "tpc" => "tonnes per cm immersion",
        "mct" => "moment to change trim 1 cm",
        "wetted_surface" => "wetted surface",
        "lwl" => "waterline length",
        "bwl" => "waterline breadth",
        "midship_area" => "midship section area",
        _ => "",
    }
}

/// The unit of a key for a hull in `units` ("" for coefficients).
pub fn unit(key: &str, units: Units) -> String {
    let u = units.as_str();
    match key {
        "volume" => format!("{u}^3"),
        "wpa" | "wetted_surface" | "midship_area" => format!("{u}^2"),
        "displacement" if units == Units::Metre => "t".to_string(),
        "displacement" => format!("t/m^3*{u}^3"),
        "tpc" => "t/cm".to_string(),
        "mct" => "t*m/cm".to_string(),
        "cb" | "cp" | "cm" | "cwp" => String::new(),
        _ => u.to_string(),
    }
}

/// The values in [`KEYS`] order.
pub fn values(h: &Hydrostatics) -> [Option<f64>; 21] {
    [
        Some(h.draft),
        Some(h.volume),
        Some(h.displacement),
        Some(h.lcb),
        Some(h.vcb),
        Some(h.wpa),
        Some(h.lcf),
        Some(h.bmt),
        Some(h.bml),
        Some(h.kmt),
        Some(h.kml),
        Some(h.cb),
        Some(h.cp),
        Some(h.cm),
        Some(h.cwp),
        h.tpc,
        h.mct,
        Some(h.wetted_surface),
        Some(h.lwl),
        Some(h.bwl),
        Some(h.midship_area),
    ]
}

/// A value with about six significant digits, or "-" for none.
fn show(v: Option<f64>, coefficient: bool) -> String {
    match v {
        None => "-".to_string(),
        Some(v) if coefficient => format!("{v:.4}"),
        Some(v) => {
            // Six significant digits, counted after rounding (9.9999999 shows as 10.0000).
            let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
            let a = rounded.abs();
            if a != 0.0 && !(1e-3..1e7).contains(&a) {
                format!("{v:.4e}")
            } else {
                let digits = if a == 0.0 {
                    0
                } else {
                    a.log10().floor() as i32
                };
                let decimals = (5 - digits).clamp(0, 6) as usize;
                format!("{rounded:.decimals$}")
            }
        }
    }
}

fn is_coefficient(key: &str) -> bool {
    matches!(key, "cb" | "cp" | "cm" | "cwp")
}

/// One draft as a listing: quantity, value, unit, description.
pub fn listing(h: &Hydrostatics, units: Units) -> String {
    let vals = values(h);
    let cells: Vec<(String, String, String)> = KEYS
        .iter()
        .zip(vals)
        .map(|(k, v)| (k.to_string(), show(v, is_coefficient(k)), unit(k, units)))
        .collect();
    let wk = cells.iter().map(|c| c.0.len()).max().unwrap_or(0);
    let wv = cells.iter().map(|c| c.1.chars().count()).max().unwrap_or(0);
    let wu = cells.iter().map(|c| c.2.chars().count()).max().unwrap_or(0);
    let mut out = String::new();
    for ((k, v, u), key) in cells.iter().zip(KEYS) {
        let _ = writeln!(out, "{k:<wk$}  {v:>wv$}  {u:<wu$}  {}", description(key));
    }
    out
}

/// Many drafts as a table: one column per key, the unit under its name, one row per draft.
pub fn wide_table(rows: &[Hydrostatics], units: Units) -> String {
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|h| {
            KEYS.iter()
                .zip(values(h))
                .map(|(k, v)| show(v, is_coefficient(k)))
                .collect()
        })
        .collect();
    let head: Vec<String> = KEYS.iter().map(|k| k.to_string()).collect();
    let units_row: Vec<String> = KEYS
        .iter()
        .map(|k| {
            let u = unit(k, units);
            if u.is_empty() {
                "-".to_string()
            } else {
                format!("[{u}]")
            }
        })
        .collect();
    let widths: Vec<usize> = (0..KEYS.len())
        .map(|c| {
            std::iter::once(&head[c])
                .chain(std::iter::once(&units_row[c]))
                .chain(body.iter().map(|r| &r[c]))
                .map(|s| s.chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for row in std::iter::once(&head)
        .chain(std::iter::once(&units_row))
        .chain(body.iter())
    {
        let line: Vec<String> = row
            .iter()
            .zip(&widths)
            .map(|(s, &w)| format!("{s:>w$}"))
            .collect();
        let _ = writeln!(out, "{}", line.join("  ").trim_end());
    }
    out
}

/// CSV: a header row of [`KEYS`], then one row per draft; a missing value is an empty field.
/// Numbers are written in full precision.
pub fn csv(rows: &[Hydrostatics]) -> String {
    let mut out = KEYS.join(",");
    out.push('\n');
    for h in rows {
        let line: Vec<String> = values(h)
            .iter()
            .map(|v| v.map(|x| format!("{x}")).unwrap_or_default())
            .collect();
        out.push_str(&line.join(","));
        out.push('\n');
    }
    out
}

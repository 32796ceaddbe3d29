//! `hullfit check FILE [--json] [--strict] [--threshold C]`: finds the typing errors of a
//! table of offsets.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use super::{CliError, EXIT_FAILED, print_out};
use crate::check::{CheckReport, CheckSettings, Suspect, check_hull};
use crate::hull::{self, Hull};

/// Arguments of `hullfit check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Hull file (TOML).
    pub file: PathBuf,
    /// Print JSON instead of the list.
    #[arg(short, long)]
    pub json: bool,
    /// Exit with code 1 when any suspect reaches the threshold (for CI jobs).
    #[arg(long)]
    pub strict: bool,
    /// The confidence (0 to 1) from which a point is reported as a suspect.
    #[arg(long, value_name = "C", default_value_t = CheckSettings::default().threshold)]
    pub threshold: f64,
}

/// The JSON document of `hullfit check --json`.
#[derive(Debug, Serialize)]
struct Report<'a> {
    name: &'a str,
    units: &'a str,
    /// Points in the table, and how many were compared with a line along the hull.
    points: usize,
    checked: usize,
    lines: usize,
    threshold: f64,
    resolution: f64,
    suspects: Vec<SuspectReport>,
    /// Points examined and found in place after all, below the threshold.
    cleared: Vec<SuspectReport>,
    /// The buttocks and diagonals the sections were cut with.
    cuts: Vec<CutJson>,
}

/// A buttock or diagonal of the report.
#[derive(Debug, Serialize)]
struct CutJson {
    name: String,
    from: [f64; 2],
    direction: [f64; 2],
    checked: usize,
}

/// One suspect: the contract's keys first.
#[derive(Debug, Serialize)]
struct SuspectReport {
    station: String,
    point: usize,
    value: [f64; 2],
    suggested: [f64; 2],
    confidence: f64,
    station_index: usize,
    x: f64,
    off: f64,
    significance: f64,
    agree: Vec<String>,
    disagree: Vec<String>,
    reason: String,
}

fn suspect_report(hull: &Hull, s: &Suspect) -> SuspectReport {
    SuspectReport {
        station: hull.station_name(s.station),
        point: s.point,
        value: s.value,
        suggested: s.suggested,
        confidence: round(s.confidence, 1e-3),
        station_index: s.station,
        x: hull.stations[s.station].x,
        off: s.off,
        significance: round(s.significance, 0.1),
        agree: s.agree.clone(),
        disagree: s.disagree.clone(),
        reason: s.reason.clone(),
    }
}

fn round(v: f64, step: f64) -> f64 {
    (v / step).round() * step
}

/// A number as a table prints it: no more decimals than it needs, at most 4.
fn num(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Names as a list in words: "a, b and c".
fn join_names(names: &[String]) -> String {
    match names {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// The human-readable list.
fn text(hull: &Hull, file: &str, r: &CheckReport) -> String {
    let u = hull.units.as_str();
    let mut out = format!(
        "{file}: {} points, {} compared along {} lines; {} suspect{}\n",
        r.points,
        r.checked,
        r.lines,
        r.suspects.len(),
        if r.suspects.len() == 1 { "" } else { "s" }
    );
    for s in &r.suspects {
        let [ty, tz] = s.value;
        let [sy, sz] = s.suggested;
        let mut change = Vec::new();
        if sy != ty {
            change.push(format!("y {} -> {}", num(ty), num(sy)));
        }
        if sz != tz {
            change.push(format!("z {} -> {}", num(tz), num(sz)));
        }
        out += &format!(
            "  {} point {} ({}, {}): {}: {}\n      confidence {:.2}; {} {u} off, {} times the noise there; {} {}{}\n",
            hull.station_name(s.station),
            s.point,
            num(ty),
            num(tz),
            change.join(", "),
            s.reason,
            s.confidence,
            num(s.off),
            if s.significance >= 100.0 {
                format!("{:.0}", s.significance)
            } else {
                format!("{:.1}", s.significance)
            },
            s.agree.join(" and "),
            if s.agree.len() == 1 {
                "sees it"
            } else {
                "see it"
            },
            if s.disagree.is_empty() {
                String::new()
            } else {
                format!(", {} does not", s.disagree.join(" and "))
            },
        );
    }
    let by_cuts: Vec<String> = r
        .cuts
        .iter()
        .filter(|c| c.checked > 0)
        .map(|c| {
            if c.from[0] == 0.0 && c.direction[0] > 0.0 {
                format!(
                    "{} (45° down from z {} on the centreline)",
                    c.name,
                    num(c.from[1])
                )
            } else {
                c.name.clone()
            }
        })
        .collect();
    if !by_cuts.is_empty() {
        out += &format!(
            "  (of these, {} on no line, compared along {})\n",
            r.checked_by_cuts,
            join_names(&by_cuts)
        );
    }
    if r.checked < r.points {
        out += &format!(
            "  ({} points are on no line along the hull with neighbours on both sides: the ends of lines, and points whose height no other station shares)\n",
            r.points - r.checked
        );
    }
    out
}

/// Runs `hullfit check`.
pub(super) fn run(args: &CheckArgs) -> Result<(), CliError> {
    if !(0.0..=1.0).contains(&args.threshold) {
        return Err(CliError::usage(format!(
            "--threshold {}: a confidence is between 0 and 1",
            args.threshold
        )));
    }
    let hull = hull::load_hull(&args.file)?;
    let file = args.file.display().to_string();
    if hull.stations.is_empty() {
        return Err(CliError::data(format!(
            "{file}: the hull has no stations; add [[stations]] tables with x and points"
        )));
    }
    let settings = CheckSettings {
        threshold: args.threshold,
        ..CheckSettings::default()
    };
    let report = check_hull(&hull, &settings);
    let out = if args.json {
        let doc = Report {
            name: &hull.name,
            units: hull.units.as_str(),
            points: report.points,
            checked: report.checked,
            lines: report.lines,
            threshold: report.threshold,
            resolution: report.resolution,
            suspects: report
                .suspects
                .iter()
                .map(|s| suspect_report(&hull, s))
                .collect(),
            cleared: report
                .cleared
                .iter()
                .map(|s| suspect_report(&hull, s))
                .collect(),
            cuts: report
                .cuts
                .iter()
                .map(|c| CutJson {
                    name: c.name.clone(),
                    from: c.from,
                    direction: c.direction.map(|d| round(d, 1e-12)),
                    checked: c.checked,
                })
                .collect(),
        };
        let mut s = serde_json::to_string_pretty(&doc)
            .map_err(|e| CliError::data(format!("cannot encode the report: {e}")))?;
        s.push('\n');
        s
    } else {
        text(&hull, &file, &report)
    };
    print_out(&out)?;
    if args.strict && !report.suspects.is_empty() {
        return Err(CliError {
            code: EXIT_FAILED,
            message: format!(
                "{file}: {} suspect{} at confidence {} or more (--strict)",
                report.suspects.len(),
                if report.suspects.len() == 1 { "" } else { "s" },
                args.threshold
            ),
        });
    }
    Ok(())
}

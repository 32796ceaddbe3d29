//! The buttocks and diagonals of the offsets check: a bilge point that no waterline or girth
//! line compares is checked against the diagonals and buttocks that cross its section there,
//! and the report names them among the checks that agree.

use std::f64::consts::PI;
use std::path::PathBuf;

use hullfit::check::{CheckReport, CheckSettings, Suspect, check_hull};
use hullfit::fitted::fit_station;
use hullfit::hull::{Hull, Station, load_hull};

fn show(report: &CheckReport) {
    for s in &report.suspects {
        println!("  {s:?}");
    }
    for s in &report.cleared {
        println!("  cleared: {s:?}");
    }
}

/// Whether a reference name is a buttock's or a diagonal's.
fn is_cut(name: &str) -> bool {
    name.starts_with("buttock ") || name.starts_with("diagonal ")
}

/// Whether a reference name is a longitudinal line's (a row of the table).
fn is_line(name: &str) -> bool {
    ["waterline", "keel line", "flat of bottom", "girth line"]
        .iter()
        .any(|l| name.starts_with(l))
}

/// The freighter with one more offset at station `name`: the half-breadth of its fitted
/// section at height z (rounded to mm), a height no other station has. Returns the hull, the
/// station and point index, and the offset.
fn freighter_with_point(name: &str, z: f64) -> (Hull, usize, usize, [f64; 2]) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("hulls/freighter.toml");
    let mut hull = load_hull(&path).unwrap();
    let i = (0..hull.stations.len())
        .find(|&i| hull.station_name(i) == name)
        .unwrap();
    let fit = fit_station(&hull.stations[i], &hull.fit_settings(i)).unwrap();
    let cross = fit.section.crossings(z);
    assert_eq!(cross.len(), 1, "{name} crosses z = {z} once: {cross:?}");
    let p = [(cross[0].y * 1000.0).round() / 1000.0, z];
    let pts = &mut hull.stations[i].points;
    let j = pts.iter().position(|q| q[1] > z).unwrap();
    pts.insert(j, p);
    (hull, i, j, p)
}

/// The suspect at (i, j), its suggestion within 2 % of the true value, seen by a cut and by
/// no line.
fn found_by_a_cut(report: &CheckReport, i: usize, j: usize, truth: [f64; 2]) -> &Suspect {
    let s = report
        .suspects
        .iter()
        .find(|s| s.station == i && s.point == j)
        .unwrap_or_else(|| panic!("({i}, {j}) is not a suspect: {report:#?}"));
    for c in 0..2 {
        assert!(
            (s.suggested[c] - truth[c]).abs() <= 0.02 * truth[c].abs(),
            "suggested {:?}, true {truth:?}",
            s.suggested
        );
    }
    assert!(
        s.agree.iter().any(|a| is_cut(a)),
        "a buttock or diagonal agrees: {:?}",
        s.agree
    );
    assert!(
        !s.agree.iter().any(|a| is_line(a)),
        "no line compares the point: {:?}",
        s.agree
    );
    assert!(s.disagree.is_empty(), "{:?}", s.disagree);
    s
}

#[test]
fn a_bilge_point_between_two_waterlines_is_found_by_a_diagonal() {
    // ST10 amidships: its bilge between the waterlines 0.6375 and 2.125 at z = 1.3, a height
    // no other station has (so on no waterline).
    let (clean, i, j, truth) = freighter_with_point("ST10", 1.3);
    let before = check_hull(&clean, &CheckSettings::default());
    show(&before);
    assert!(before.suspects.is_empty(), "{:#?}", before.suspects);
    let by_cuts: usize = before.cuts.iter().map(|c| c.checked).sum();
    assert!(by_cuts >= 1, "the new point is compared: {:?}", before.cuts);
    // Its half-breadth's digits 7 and 3 swapped (10.733 as 10.373).
    let mut hull = clean.clone();
    let typed: String = format!("{:.3}", truth[0]);
    let swapped = format!(
        "{}{}{}{}",
        &typed[..3],
        &typed[4..5],
        &typed[3..4],
        &typed[5..]
    );
    hull.stations[i].points[j][0] = swapped.parse().unwrap();
    println!(
        "{} point {j}: {typed} typed as {swapped}",
        clean.station_name(i)
    );
    let report = check_hull(&hull, &CheckSettings::default());
    show(&report);
    let s = found_by_a_cut(&report, i, j, truth);
    assert!(s.agree.iter().any(|a| a.starts_with("diagonal ")), "{s:?}");
    assert!(s.agree.iter().any(|a| a == "section"), "{s:?}");
    assert_eq!(report.suspects.len(), 1, "{:#?}", report.suspects);
}

/// A round-bilge hull whose 13 or 14 offsets per station (alternately: no girth lines) are
/// spaced evenly along the girth, rounded to mm: its bilge points are on no waterline.
fn girth_spaced() -> Hull {
    let section = |xi: f64, n: usize| -> Vec<[f64; 2]> {
        let s = (PI * xi).sin();
        let (h, r, depth) = (10.0 * (0.5 + 0.5 * s), 2.0 + 3.0 * (1.0 - s), 10.0);
        let flat = h - r;
        let arc = 0.5 * PI * r;
        let girth = flat + arc + depth - r;
        (0..n)
            .map(|k| {
                let g = girth * k as f64 / (n - 1) as f64;
                let p = if g <= flat {
                    [g, 0.0]
                } else if g <= flat + arc {
                    let a = (g - flat) / r;
                    [flat + r * a.sin(), r - r * a.cos()]
                } else {
                    [h, r + (g - flat - arc)]
                };
                p.map(|v| (v * 1000.0).round() / 1000.0)
            })
            .collect()
    };
    let mut hull = Hull {
        name: "girth-spaced".into(),
        ..Hull::default()
    };
    for i in 0..25 {
        let xi = i as f64 / 24.0;
        hull.stations.push(Station {
            x: 120.0 * xi,
            points: section(xi, 13 + i % 2),
            ..Station::default()
        });
    }
    hull
}

#[test]
fn a_girth_spaced_table_without_girth_lines_is_checked_along_its_diagonals() {
    let clean = girth_spaced();
    let report = check_hull(&clean, &CheckSettings::default());
    show(&report);
    assert!(report.suspects.is_empty(), "{:#?}", report.suspects);
    let diagonals: usize = report
        .cuts
        .iter()
        .filter(|c| c.name.starts_with("diagonal "))
        .map(|c| c.checked)
        .sum();
    assert!(
        diagonals >= 40,
        "the diagonals compare the bilge: {:?}",
        report.cuts
    );
    // Two errors on the bilge, amidships and at the aft shoulder of the parallel body: 0.2 m
    // too far out, and a digit misread (9.487 for 9.787).
    for (i, j, typed) in [(12, 6, [9.614, 0.586]), (11, 7, [9.487, 1.214])] {
        let truth = clean.stations[i].points[j];
        let mut hull = clean.clone();
        hull.stations[i].points[j] = typed;
        let report = check_hull(&hull, &CheckSettings::default());
        println!("station {i} point {j}: {truth:?} typed as {typed:?}");
        show(&report);
        found_by_a_cut(&report, i, j, truth);
        assert_eq!(report.suspects.len(), 1, "{:#?}", report.suspects);
    }
}

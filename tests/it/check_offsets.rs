//! The offsets check on tables with known typing errors, on clean tables, and on the sample
//! hulls: what it must find, what it must leave alone, and that its thresholds follow the
//! hull's size and units.

use std::path::PathBuf;

use hullfit::check::{CheckReport, CheckSettings, Suspect, check_hull};
use hullfit::hull::{Hull, Units, load_hull};

fn root(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn load(rel: &str) -> Hull {
    load_hull(&root(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn index(hull: &Hull, name: &str) -> usize {
    (0..hull.stations.len())
        .find(|&i| hull.station_name(i) == name)
        .unwrap_or_else(|| panic!("no station {name}"))
}

fn show(hull: &Hull, report: &CheckReport) {
    for s in &report.suspects {
        println!("  {}", line(hull, s));
    }
    for s in &report.cleared {
        println!("  cleared: {}", line(hull, s));
    }
}

fn line(hull: &Hull, s: &Suspect) -> String {
    format!(
        "{} point {}: {:?} -> {:?}, confidence {:.2}, {:.1} x noise, {:?} / {:?}: {}",
        hull.station_name(s.station),
        s.point,
        s.value,
        s.suggested,
        s.confidence,
        s.significance,
        s.agree,
        s.disagree,
        s.reason
    )
}

/// One injected error: station, point, the typed value.
struct Injected {
    station: &'static str,
    point: usize,
    typed: [f64; 2],
    kind: &'static str,
}

/// Ten typing errors of the kinds offset tables get, along the body (ST6 to ST16) and at
/// every height from the flat of bottom to 1.25 T, none in a cell touching another's (the
/// next station and the next row: errors in touching cells mask each other). Each hits a
/// digit worth at least a tenth of a metre, the size at which a slip matters; the table's own
/// unfairness is a few millimetres amidships and up to a few centimetres at the shoulders,
/// so smaller slips there are below what the stations resolve (docs/check.md).
const ERRORS: [Injected; 10] = [
    Injected {
        station: "ST6",
        point: 2,
        typed: [9.616, 0.6375],
        kind: "digits swapped (9.166), at the aft shoulder",
    },
    Injected {
        station: "ST7",
        point: 4,
        typed: [10.984, 4.52],
        kind: "the waterline height's digits swapped (4.25)",
    },
    Injected {
        station: "ST9",
        point: 1,
        typed: [6.8, 0.0],
        kind: "digits swapped in the flat of bottom (8.600)",
    },
    Injected {
        station: "ST10",
        point: 5,
        typed: [1.1, 6.375],
        kind: "decimal point one place off (11.00)",
    },
    Injected {
        station: "ST11",
        point: 3,
        typed: [10.084, 2.125],
        kind: "a digit misread (10.984)",
    },
    Injected {
        station: "ST12",
        point: 7,
        typed: [10.762, 10.625],
        kind: "the value of the station forward (10.976)",
    },
    Injected {
        station: "ST13",
        point: 2,
        typed: [10.408, 0.6375],
        kind: "the value of the waterline above (9.276)",
    },
    Injected {
        station: "ST14",
        point: 6,
        typed: [9.936, 8.5],
        kind: "one digit one off, as 1-7-6 for 1-6-6 (9.836)",
    },
    Injected {
        station: "ST15",
        point: 4,
        typed: [7.696, 4.25],
        kind: "digits swapped (7.966)",
    },
    Injected {
        station: "ST16",
        point: 7,
        typed: [7.876, 10.625],
        kind: "one digit one off (7.976)",
    },
];

#[test]
fn finds_nine_of_ten_typing_errors_with_their_true_values() {
    let clean = load("hulls/freighter.toml");
    let mut hull = clean.clone();
    let mut truth = Vec::new();
    for e in &ERRORS {
        let i = index(&hull, e.station);
        truth.push((i, e.point, hull.stations[i].points[e.point]));
        hull.stations[i].points[e.point] = e.typed;
    }
    let report = check_hull(&hull, &CheckSettings::default());
    show(&hull, &report);
    let mut found = 0;
    for (e, &(i, j, true_value)) in ERRORS.iter().zip(&truth) {
        let hit = report
            .suspects
            .iter()
            .find(|s| s.station == i && s.point == j);
        let ok = hit.is_some_and(|s| {
            (0..2).all(|c| {
                let scale = true_value[c].abs().max(1e-9);
                (s.suggested[c] - true_value[c]).abs() <= 0.02 * scale
                    || (true_value[c] == 0.0 && s.suggested[c] == 0.0)
            })
        });
        println!(
            "{} point {j} ({}): typed {:?}, true {true_value:?}: {}",
            e.station,
            e.kind,
            e.typed,
            match hit {
                Some(s) if ok => format!("found, suggested {:?}", s.suggested),
                Some(s) => format!("found, but suggested {:?}", s.suggested),
                None => "missed".into(),
            }
        );
        found += usize::from(ok);
    }
    let false_suspects: Vec<String> = report
        .suspects
        .iter()
        .filter(|s| {
            !truth
                .iter()
                .any(|&(i, j, _)| s.station == i && s.point == j)
        })
        .map(|s| line(&hull, s))
        .collect();
    assert!(found >= 9, "found {found} of 10 with their true values");
    assert!(
        false_suspects.len() <= 1,
        "false suspects: {false_suspects:#?}"
    );
}

#[test]
fn a_bilge_point_typed_past_the_beam_is_a_bump_not_a_change_of_shape() {
    // ST6's bilge point at the 0.25 T waterline, 10.69 typed 11.69: past every neighbour
    // on its waterline and past the beam of the parallel body. The waterline rises so
    // steeply there from aft that a straight continuation of the aft stations reaches 11.5,
    // which must not excuse it as the end of the run.
    let mut hull = load("tests/data/freighter_10wl.toml");
    let i = index(&hull, "ST6");
    let j = hull.stations[i]
        .points
        .iter()
        .position(|p| p[1] == 2.125)
        .expect("the 0.25 T waterline");
    let true_value = hull.stations[i].points[j];
    assert_eq!(true_value, [10.69, 2.125]);
    hull.stations[i].points[j][0] = 11.69;
    let report = check_hull(&hull, &CheckSettings::default());
    show(&hull, &report);
    let hit = report
        .suspects
        .iter()
        .find(|s| s.station == i && s.point == j)
        .unwrap_or_else(|| panic!("11.69 not flagged: {:?}", report.suspects));
    assert!(
        (hit.suggested[0] - 10.69).abs() <= 0.02 * 10.69,
        "suggested {:?}",
        hit.suggested
    );
    assert_eq!(report.suspects.len(), 1, "{:?}", report.suspects);
}

#[test]
fn the_clean_freighter_tables_have_at_most_one_false_suspect() {
    for file in [
        "hulls/freighter.toml",
        "tests/data/freighter_cb060.toml",
        "tests/data/freighter_cb080.toml",
        "tests/data/freighter_10wl.toml",
    ] {
        let hull = load(file);
        let report = check_hull(&hull, &CheckSettings::default());
        println!("{file}: {} suspects", report.suspects.len());
        show(&hull, &report);
        assert!(report.suspects.len() <= 1, "{file}");
        assert!(
            report.checked * 10 >= report.points * 8,
            "{file}: {report:?}"
        );
    }
}

#[test]
fn the_sample_hulls_have_no_suspects() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root("hulls"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 5);
    for path in files {
        let hull = load_hull(&path).unwrap();
        let report = check_hull(&hull, &CheckSettings::default());
        show(&hull, &report);
        assert!(
            report.suspects.is_empty(),
            "{}: {:?}",
            path.display(),
            report.suspects
        );
        assert!(report.checked > 0, "{}", path.display());
    }
}

#[test]
fn knuckles_chines_and_hull_ends_are_not_flagged_but_checked() {
    // The hard-chine workboat: its chine is a knuckle of every section and a line of its
    // own along the hull; nothing is flagged (the sample test), and a slip on the chine is.
    let mut hull = load("hulls/workboat.toml");
    let i = index(&hull, "ST6");
    let chine = hull.stations[i].knuckles[0];
    let true_value = hull.stations[i].points[chine];
    hull.stations[i].points[chine][0] = true_value[0] - 0.3;
    let report = check_hull(&hull, &CheckSettings::default());
    show(&hull, &report);
    let s = report
        .suspects
        .iter()
        .find(|s| s.station == i && s.point == chine)
        .expect("the mistyped chine point is flagged");
    assert!(
        (s.suggested[0] - true_value[0]).abs() < 0.02 * true_value[0],
        "{s:?}"
    );
    assert!(
        !s.agree.iter().any(|a| a == "section"),
        "a knuckle is not compared with its section: {s:?}"
    );
    assert_eq!(report.suspects.len(), 1, "{:?}", report.suspects);

    // The freighter's ends: the dry transom (its keel 1.04 T above the base), the stations
    // of the cut-up and the bulb are where the lines end or turn; none is flagged on the
    // clean table (the clean-table test), and a gross slip there still is.
    let mut hull = load("hulls/freighter.toml");
    let i = index(&hull, "ST19.5");
    let true_value = hull.stations[i].points[5];
    hull.stations[i].points[5][0] = true_value[0] * 10.0;
    let report = check_hull(&hull, &CheckSettings::default());
    show(&hull, &report);
    let s = report
        .suspects
        .first()
        .expect("a decimal slip at the bulb is flagged");
    assert_eq!((s.station, s.point), (i, 5));
    assert_eq!(s.suggested, true_value, "{s:?}");
    assert_eq!(s.reason, "decimal point one place off?");
}

/// The freighter with every coordinate multiplied by `factor` and in `units`.
fn scaled(factor: f64, units: Units, round: impl Fn(f64) -> f64) -> Hull {
    let mut hull = load("hulls/freighter.toml");
    hull.units = units;
    for st in &mut hull.stations {
        st.x = round(st.x * factor);
        for p in &mut st.points {
            *p = p.map(|v| round(v * factor));
        }
    }
    hull
}

#[test]
fn thresholds_follow_the_hull_in_millimetres_and_in_feet_inches_and_eighths() {
    // In millimetres the same table gives the same suspects, scaled.
    let mut mm = scaled(1000.0, Units::Millimetre, |v| v.round());
    let i = index(&mm, "ST11");
    mm.stations[i].points[4][0] = 1100.0;
    let report = check_hull(&mm, &CheckSettings::default());
    show(&mm, &report);
    assert_eq!(report.suspects.len(), 1, "{:?}", report.suspects);
    assert_eq!(report.suspects[0].suggested, [11000.0, 4250.0]);

    // In feet, inches and eighths (as old tables are), one inch off is a slip of one field.
    let eighths = |v: f64| (v * 96.0).round() / 96.0;
    let mut ft = scaled(1.0 / 0.3048, Units::Foot, eighths);
    let i = index(&ft, "ST10");
    let deck = ft.stations[i].points.len() - 1;
    let true_value = ft.stations[i].points[deck];
    ft.stations[i].points[deck][0] = true_value[0] + 1.0 / 12.0;
    let report = check_hull(&ft, &CheckSettings::default());
    show(&ft, &report);
    let s = report.suspects.first().expect("one inch off at the deck");
    assert_eq!((s.station, s.point), (i, deck));
    assert_eq!(s.suggested, true_value);
    assert!(s.reason.ends_with("(one inch off)"), "{}", s.reason);
    assert_eq!(report.suspects.len(), 1, "{:?}", report.suspects);
}

#[test]
fn the_line_profile_shows_the_bump_of_a_mistyped_point() {
    let mut hull = load("hulls/freighter.toml");
    let i = index(&hull, "ST10");
    hull.stations[i].points[5][0] = 1.1;
    let p = hullfit::check::line_profile(&hull, i, 5).expect("on the 0.75 T waterline");
    assert_eq!(p.name, "waterline 6.375");
    assert_eq!(p.coordinate, 0);
    assert_eq!(p.points.len(), 24, "every station but the transom");
    let bump = p.points.iter().find(|q| q.station == i).unwrap();
    assert_eq!(bump.value, 1.1);
    let fair = bump.fair.expect("an interior point");
    assert!((fair - 11.0).abs() < 0.02, "{bump:?}");
    assert!(p.points.first().unwrap().fair.is_none());
    let keel = hullfit::check::line_profile(&hull, 1, 0).expect("the keel line");
    assert_eq!((keel.name.as_str(), keel.coordinate), ("keel line", 1));
}

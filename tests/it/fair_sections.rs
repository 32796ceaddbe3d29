//! Fair sections on tables laid out as yards keep them: a keel point, a flat-of-bottom point,
//! the classic waterlines, a transom, a bulb. Exact areas, no overshoot, exact flats, no more
//! bends than the points, and hydrostatics of a whole yard-style hull against its closed form.

use hullfit::fitted::FittedHull;
use hullfit::geom::{Vec2, bbox_diagonal, dist};
use hullfit::hull::{Station, load_hull};
use hullfit::hydro::HydroModel;
use hullfit::shapes::{CLASSIC_WATERLINES, table_sections};
use hullfit::spline::Section;
use hullfit::spline::fit::{
    ControlPoints, FitNote, FitSettings, NotSmoothed, Suggestion, evaluate_control, fit_marked,
    fit_section,
};
use proptest::prelude::*;

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// The turns of a polyline grouped into runs of one sign; runs that turn by less than
/// `min_turn` radians in all are merged into their neighbours. The number of sign changes
/// left: how often the line bends back.
fn reversals(turns: impl IntoIterator<Item = f64>, min_turn: f64) -> usize {
    let mut groups: Vec<f64> = Vec::new();
    for t in turns {
        match groups.last_mut() {
            Some(g) if g.signum() == t.signum() || t == 0.0 => *g += t,
            _ => groups.push(t),
        }
    }
    let significant: Vec<f64> = groups.into_iter().filter(|g| g.abs() >= min_turn).collect();
    significant
        .windows(2)
        .filter(|w| w[0].signum() != w[1].signum())
        .count()
}

fn polyline_turns(points: &[Vec2]) -> Vec<f64> {
    points
        .windows(3)
        .filter_map(|w| {
            let a = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
            let b = [w[2][0] - w[1][0], w[2][1] - w[1][1]];
            let turn = (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]);
            (a != [0.0, 0.0] && b != [0.0, 0.0]).then_some(turn)
        })
        .collect()
}

/// The section's curve as a dense polyline: 200 steps per piece.
fn dense(section: &Section) -> Vec<Vec2> {
    let (t0, t1) = section.param_range();
    let n = 200 * section.pieces().len();
    (0..=n)
        .map(|k| section.point(t0 + (t1 - t0) * k as f64 / n as f64))
        .collect()
}

/// Everything item 3 of the fair-sections issue guarantees, checked independently of the
/// fitter's own fairness check: inside the points' box give or take 0.1 % of the section's
/// size, never across the centreline, exactly straight on every flat it reports, and no more
/// bends (of 0.5° or more) than the points' polyline.
fn assert_fair(name: &str, points: &[Vec2], section: &Section, flats: &[(usize, usize)]) {
    let size = bbox_diagonal(points);
    let margin = 1e-3 * size;
    let (lo, hi) = section.bounding_box();
    let (plo, phi) = (
        [
            points.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
            points.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min),
        ],
        [
            points
                .iter()
                .map(|p| p[0])
                .fold(f64::NEG_INFINITY, f64::max),
            points
                .iter()
                .map(|p| p[1])
                .fold(f64::NEG_INFINITY, f64::max),
        ],
    );
    for k in 0..2 {
        assert!(
            lo[k] >= plo[k] - margin && hi[k] <= phi[k] + margin,
            "{name}: the curve's box {lo:?}..{hi:?} leaves the points' box {plo:?}..{phi:?} by \
             more than {margin:.3e}"
        );
    }
    assert!(
        lo[0] >= -1e-12 * size,
        "{name}: the curve crosses the centreline to y = {}",
        lo[0]
    );
    for &(a, b) in flats {
        let (pa, pb) = (points[a], points[b]);
        let d = [pb[0] - pa[0], pb[1] - pa[1]];
        let len = d[0].hypot(d[1]);
        for piece in section.pieces() {
            let (u0, u1) = piece.domain();
            let mid = piece.point(0.5 * (u0 + u1));
            let off = ((mid[0] - pa[0]) * d[1] - (mid[1] - pa[1]) * d[0]).abs() / len;
            if off > 1e-6 * size {
                continue; // not this flat's piece
            }
            for k in 0..=20 {
                let c = piece.point(u0 + (u1 - u0) * k as f64 / 20.0);
                let off = ((c[0] - pa[0]) * d[1] - (c[1] - pa[1]) * d[0]).abs() / len;
                assert!(
                    off <= 1e-12 * size,
                    "{name}: the flat {a}..{b} is {off:.3e} off its line"
                );
            }
        }
    }
    let min_turn = 0.5f64.to_radians();
    let curve = reversals(polyline_turns(&dense(section)), min_turn);
    let data = reversals(polyline_turns(points), min_turn);
    assert!(
        curve <= data,
        "{name}: the curve bends back {curve} times, the points {data} times"
    );
}

#[test]
fn table_sections_keep_their_exact_areas_and_are_fair() {
    for case in table_sections() {
        for (mode, settings) in [
            ("default", FitSettings::default()),
            (
                "interpolation",
                FitSettings {
                    control_points: ControlPoints::Count(case.points.len()),
                    smoothing: 0.0,
                    ..FitSettings::default()
                },
            ),
        ] {
            let name = format!("{} ({mode})", case.name);
            let f =
                fit_section(&case.points, &[], &settings).unwrap_or_else(|e| panic!("{name}: {e}"));
            let below = f.section.submerged(case.draft).area;
            let (e_total, e_below) = (rel(f.area, case.area), rel(below, case.area_below_draft));
            assert!(
                e_total.abs() <= 5e-4 && e_below.abs() <= 5e-4,
                "{name}: area {:.6} vs exact {:.6} ({:+.4} %), below T {below:.6} vs {:.6} \
                 ({:+.4} %)",
                f.area,
                case.area,
                100.0 * e_total,
                case.area_below_draft,
                100.0 * e_below
            );
            assert_fair(&name, &case.points, &f.section, &f.flats);
            assert!(
                f.notes.iter().all(|n| !n.is_warning()),
                "{name}: warnings {:?}",
                f.notes
            );
        }
    }
}

#[test]
fn a_midship_table_finds_its_flats_and_meets_them_tangentially() {
    let case = table_sections().remove(0);
    let f = fit_section(&case.points, &[], &FitSettings::default()).unwrap();
    // Keel and flat-of-bottom point on the bottom; the side from the first waterline on it.
    assert_eq!(f.flats.first(), Some(&(0, 1)), "{:?}", f.flats);
    assert_eq!(f.flats.last().map(|f| f.1), Some(case.points.len() - 1));
    assert_eq!(f.tangents.len(), 2, "{:?}", f.tangents);
    // G1: the pieces meet with one direction at every tangent join.
    let pieces = f.section.pieces();
    for w in pieces.windows(2) {
        let (a, b) = (w[0].domain().1, w[1].domain().0);
        let (ta, tb) = (w[0].derivs(a)[1], w[1].derivs(b)[1]);
        let cross = ta[0] * tb[1] - ta[1] * tb[0];
        assert!(
            cross.abs() <= 1e-9 * ta[0].hypot(ta[1]) * tb[0].hypot(tb[1])
                && ta[0] * tb[0] + ta[1] * tb[1] > 0.0,
            "the pieces meet at an angle: {ta:?} then {tb:?}"
        );
        assert!(dist(w[0].point(a), w[1].point(b)) < 1e-12);
    }
}

#[test]
fn a_marked_tangent_point_is_a_g1_join_and_a_knuckle_wins_over_a_flat() {
    // A section with a straight flared side above a round bilge, the join marked.
    let pts: Vec<Vec2> = vec![
        [0.0, 0.0],
        [1.5, 0.1],
        [2.6, 0.5],
        [3.3, 1.2],
        [3.6, 2.0],
        [3.8, 3.0],
        [4.0, 4.0],
    ];
    let f = fit_marked(&pts, &[], &[4], &FitSettings::default()).unwrap();
    assert!(f.tangents.contains(&4), "{:?}", f.tangents);
    assert!(f.section.pieces().len() >= 2);
    let t = f.params[4];
    let before = f.section.derivs(t - 1e-9)[1];
    let after = f.section.derivs(t + 1e-9)[1];
    let angle = (before[0] * after[1] - before[1] * after[0])
        .atan2(before[0] * after[0] + before[1] * after[1]);
    assert!(
        angle.abs() < 1e-6,
        "the join at the tangent point turns by {angle}"
    );
    // A knuckle at the end of the flat of side: a corner there, not a tangent.
    let case = table_sections().remove(0);
    let side_start = case.points.iter().position(|p| p[0] == 8.0).unwrap();
    let f = fit_section(&case.points, &[side_start], &FitSettings::default()).unwrap();
    assert!(!f.tangents.contains(&side_start), "{:?}", f.tangents);
}

#[test]
fn flats_can_be_turned_off() {
    let case = table_sections().remove(0);
    let s = FitSettings {
        flats: false,
        ..FitSettings::default()
    };
    let f = fit_section(&case.points, &[], &s).unwrap();
    assert!(f.flats.is_empty());
    assert_eq!(f.section.pieces().len(), 1);
    // Still fair, whatever that costs: the guarantee holds with the flats off too.
    assert_fair("midship, flats off", &case.points, &f.section, &[]);
}

#[test]
fn a_dip_of_a_hand_set_curve_is_noted_where_it_is_with_the_mark_to_set() {
    // Control points that sag below a flat bottom between points 0 and 1.
    let points = [
        [0.0, 0.0],
        [5.6, 0.0],
        [7.05, 0.4875],
        [7.871, 1.625],
        [8.0, 3.25],
    ];
    let control = [
        [0.0, 0.0],
        [3.0, -0.6],
        [6.5, -0.3],
        [7.9, 0.6],
        [8.0, 1.8],
        [8.0, 3.25],
    ];
    let s = FitSettings {
        knots: hullfit::spline::fit::KnotKind::Clamped,
        ..FitSettings::default()
    };
    let f = evaluate_control(&points, &control, None, None, &s).unwrap();
    let dip = f
        .notes
        .iter()
        .find(|n| matches!(n, FitNote::Unfair { .. }))
        .unwrap_or_else(|| panic!("no fairness note: {:?}", f.notes));
    let text = dip.describe("m");
    assert!(
        text.contains("dips") && text.contains(" m below the lowest point"),
        "{text}"
    );
    assert_eq!(dip.points(), Some((0, 1)), "{text}");
    assert_eq!(dip.suggestion(), Some(Suggestion::Tangent(1)), "{text}");
}

#[test]
fn huge_smoothing_gives_the_straight_limit_and_never_fails() {
    let case = table_sections().remove(10);
    for mu in [0.0, 1e-4, 1.0, 1e3, 1e6, 1e9, 1e12, 1e15] {
        for cp in [ControlPoints::Auto, ControlPoints::Count(6)] {
            let s = FitSettings {
                smoothing: mu,
                control_points: cp,
                ..FitSettings::default()
            };
            let f = fit_section(&case.points, &[], &s)
                .unwrap_or_else(|e| panic!("μ = {mu}, {cp:?}: {e}"));
            assert!(f.area.is_finite() && f.rms.is_finite(), "μ = {mu}");
            assert_fair(
                &format!("μ = {mu}, {cp:?}"),
                &case.points,
                &f.section,
                &f.flats,
            );
            if cp == ControlPoints::Count(6) && mu >= 1e9 {
                // The limit: the fairest curve between the piece's ends.
                let g = fit_section(
                    &case.points,
                    &[],
                    &FitSettings {
                        smoothing: f64::INFINITY,
                        ..s
                    },
                )
                .unwrap();
                assert!(
                    (f.area - g.area).abs() <= 1e-6 * g.area.abs(),
                    "μ = {mu}: area {} vs the limit's {}",
                    f.area,
                    g.area
                );
            }
        }
    }
}

/// The yard-style freighter and its fine and full variants: Cb, Cm, Cp and KB within 0.2 %
/// of the closed form (the generator's exact values), on the sections a yard's table gives.
/// The full variant is allowed 0.25 %: its cut-up aft is steeper, and three of its stations
/// give nothing between the keel point and the half-draft waterline, 7 m out, where its rise
/// of floor and bilge are; they alone are 0.2 % of its volume.
#[test]
fn the_freighter_tables_give_their_exact_coefficients() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for (hull, exact, allowed) in [
        (
            "hulls/freighter.toml",
            "tests/data/freighter_exact.json",
            2e-3,
        ),
        (
            "tests/data/freighter_cb060.toml",
            "tests/data/freighter_cb060_exact.json",
            2e-3,
        ),
        (
            "tests/data/freighter_cb080.toml",
            "tests/data/freighter_cb080_exact.json",
            2.5e-3,
        ),
    ] {
        let h = load_hull(&root.join(hull)).unwrap_or_else(|e| panic!("{e}"));
        let text = std::fs::read_to_string(root.join(exact)).unwrap();
        let want: serde_json::Value = serde_json::from_str(&text).unwrap();
        let fitted = FittedHull::new(&h);
        assert_eq!(fitted.failures().count(), 0, "{hull}");
        for st in &fitted.stations {
            let f = st.result.as_ref().unwrap();
            assert!(
                f.notes.iter().all(|n| !matches!(
                    n,
                    FitNote::Unfair { .. } | FitNote::ShapePreserving { .. }
                )),
                "{hull} x = {}: {:?}",
                st.x,
                f.notes
            );
        }
        let model = HydroModel::new(&h, &fitted).unwrap();
        let got = model.at(h.design.draft.unwrap()).unwrap();
        for (key, value) in [
            ("cb", got.cb),
            ("cm", got.cm),
            ("cp", got.cp),
            ("vcb", got.vcb),
        ] {
            let exact = want[key].as_f64().unwrap();
            let e = rel(value, exact);
            assert!(
                e.abs() <= allowed,
                "{hull}: {key} {value:.6} vs exact {exact:.6} ({:+.3} %)",
                100.0 * e
            );
        }
    }
}

/// The chords of points first..=last, longest over shortest.
fn chord_ratio(points: &[Vec2], first: usize, last: usize) -> f64 {
    let chords: Vec<f64> = points[first..=last]
        .windows(2)
        .map(|w| dist(w[0], w[1]))
        .collect();
    let longest = chords.iter().copied().fold(0.0, f64::max);
    let shortest = chords.iter().copied().fold(f64::INFINITY, f64::min);
    longest / shortest
}

#[test]
fn the_knots_note_speaks_of_uneven_points_only_where_they_are() {
    // Every note that says "too unevenly spaced" on the samples and the table sections is
    // about points whose chords really differ more than twofold: not on the merchant ship,
    // spaced by its waterlines, nor where the freighter's bilges meet the side between two
    // of them.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut stations: Vec<(String, Station)> = Vec::new();
    for entry in std::fs::read_dir(root.join("hulls")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let h = load_hull(&path).unwrap_or_else(|e| panic!("{e}"));
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            stations.extend(h.stations.into_iter().map(|s| (name.clone(), s)));
        }
    }
    let mut noted = Vec::new();
    for (hull, st) in &stations {
        let f = fit_marked(
            &st.points,
            &st.knuckles,
            &st.tangents,
            &FitSettings::default(),
        )
        .unwrap_or_else(|e| panic!("{hull} x = {}: {e}", st.x));
        for n in &f.notes {
            if let FitNote::KnotsPlaced { first, last, .. } = n {
                let ratio = chord_ratio(&st.points, *first, *last);
                assert!(
                    ratio > 2.0,
                    "{hull} x = {}: \"{n}\" where the chords differ {ratio:.3}-fold",
                    st.x
                );
                noted.push(hull.clone());
            }
        }
    }
    assert!(
        !noted.iter().any(|h| h == "merchant.toml"),
        "merchant: {noted:?}"
    );
    for case in table_sections() {
        let f = fit_section(&case.points, &[], &FitSettings::default()).unwrap();
        assert!(
            !f.notes
                .iter()
                .any(|n| matches!(n, FitNote::KnotsPlaced { .. })),
            "{}: {:?}",
            case.name,
            f.notes
        );
    }
    // The freighter's aft stations, crowded at the keel and the cut-up, do get it.
    assert!(
        noted.iter().any(|h| h == "freighter.toml"),
        "no note on the freighter: {noted:?}"
    );
}

/// A random midship or stern section as a yard's table gives it: a keel point, a flat of
/// bottom, a circular bilge, a vertical side, at the classic waterlines above the keel.
fn table_section() -> impl Strategy<Value = Vec<Vec2>> {
    (3.0f64..12.0, 0.05f64..0.9, 2.0f64..10.0, 0.0f64..0.6).prop_map(|(b, r_share, t, keel)| {
        let r = (r_share * b).min(0.9 * t);
        let z0 = keel * t;
        let y = |z: f64| {
            let s = z - z0;
            if s < r {
                b - r + (r * r - (r - s).powi(2)).max(0.0).sqrt()
            } else {
                b
            }
        };
        let round = |v: f64| (v * 1000.0).round() / 1000.0;
        let mut pts = vec![[0.0, round(z0)], [round(b - r), round(z0)]];
        pts.extend(
            CLASSIC_WATERLINES
                .iter()
                .map(|f| f * t)
                .filter(|&z| z > z0 + 1e-3)
                .map(|z| [round(y(z)), z]),
        );
        pts
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_tables_never_overshoot_or_cross_the_centreline(points in table_section()) {
        let st = Station::new(0.0, points.clone());
        let f = fit_marked(&st.points, &[], &[], &FitSettings::default())
            .map_err(|e| TestCaseError::fail(format!("{points:?}: {e}")))?;
        assert_fair(&format!("{points:?}"), &points, &f.section, &f.flats);
    }
}

#[test]
fn a_fit_taken_over_by_hand_keeps_its_shape() {
    // The midship table's pieces: exact straight flats, the shape-preserving bilge with its
    // multiple knots. Hand-set with their knots, the curve is the same to round-off.
    let case = table_sections().remove(0);
    let f = fit_section(&case.points, &[], &FitSettings::default()).unwrap();
    let pieces = f.section.pieces();
    let control: Vec<Vec2> = pieces
        .iter()
        .flat_map(|p| p.control().iter().copied())
        .collect();
    let counts: Vec<usize> = pieces.iter().map(|p| p.control().len()).collect();
    let knots: Vec<Vec<f64>> = pieces.iter().map(|p| p.knots().to_vec()).collect();
    let h = evaluate_control(
        &case.points,
        &control,
        Some(&counts),
        Some(&knots),
        &FitSettings::default(),
    )
    .unwrap();
    let (t0, t1) = f.section.param_range();
    for k in 0..=100 {
        let t = t0 + (t1 - t0) * k as f64 / 100.0;
        let (a, b) = (f.section.point(t), h.section.point(t));
        assert!(dist(a, b) < 1e-12, "t = {t}: {a:?} vs {b:?}");
    }
    assert!((f.area - h.area).abs() < 1e-12 * f.area);
    // And the hull file keeps them: written and read back, the same curve.
    let mut st = Station::new(50.0, case.points.clone());
    st.hand = Some(hullfit::hull::HandSet {
        control,
        pieces: Some(counts),
        knots: Some(knots),
    });
    let hull = hullfit::hull::Hull {
        name: "t".into(),
        stations: vec![st],
        ..hullfit::hull::Hull::default()
    };
    let text = hullfit::hull::to_toml_string(&hull);
    let back = hullfit::hull::parse_hull(&text, "t.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(back, hull);
    let refit = FittedHull::new(&back);
    let g = refit.stations[0].result.as_ref().unwrap();
    assert!(
        (g.area - f.area).abs() < 1e-12 * f.area,
        "{} vs {}",
        g.area,
        f.area
    );
}

#[test]
fn the_interpolation_note_says_what_the_smoothed_fits_lacked_and_where() {
    // "No smoothed fit meets the tolerance" was said of every interpolated piece of the
    // samples, although on each some fit met it: the note now says what that fit lacked, the
    // fairness (where) or the area (by how much), and each claim is checked here.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let (mut unfair, mut area) = (0, 0);
    for name in [
        "feeder",
        "freighter",
        "merchant",
        "wigley",
        "workboat",
        "barge",
    ] {
        let hull = load_hull(&root.join(format!("hulls/{name}.toml"))).unwrap();
        for (i, st) in hull.stations.iter().enumerate() {
            let settings = hull.fit_settings(i);
            let f = fit_marked(&st.points, &st.knuckles, &st.tangents, &settings).unwrap();
            for n in &f.notes {
                let FitNote::Interpolated { first, last, why } = *n else {
                    continue;
                };
                match why {
                    NotSmoothed::Unfair { between, .. } => {
                        assert!(
                            first <= between.0 && between.0 + 1 == between.1 && between.1 <= last,
                            "{name} {i}: \"{n}\""
                        );
                        unfair += 1;
                    }
                    NotSmoothed::Area { change, allowed } => {
                        assert!(
                            change > allowed
                                && (0.2 * settings.tolerance..0.25 * settings.tolerance)
                                    .contains(&allowed),
                            "{name} {i}: \"{n}\""
                        );
                        area += 1;
                    }
                    NotSmoothed::Tolerance => {}
                }
            }
        }
    }
    assert!(unfair > 0 && area > 0, "unfair {unfair}, area {area}");
    // The feeder's transom: its smoothed fits ring where the flat lower edge turns up.
    let hull = load_hull(&root.join("hulls/feeder.toml")).unwrap();
    let f = fit_section(&hull.stations[0].points, &[], &FitSettings::default()).unwrap();
    let text: Vec<String> = f.notes.iter().map(|n| n.describe("mm")).collect();
    assert!(
        text.iter()
            .any(|t| t.contains("are interpolated: a smoothed fit within the tolerance wiggles")),
        "{text:?}"
    );
}

#[test]
fn a_count_asked_for_whose_curve_is_not_fair_is_noted_where() {
    // Too few control points for the feeder's transom, whose flat lower edge turns up
    // sharply: the curves asked for ring, and the notes say where.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let hull = load_hull(&root.join("hulls/feeder.toml")).unwrap();
    let points = &hull.stations[0].points;
    let lowest = points.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
    let mut noted = 0;
    for k in 4..points.len() {
        let asked = FitSettings {
            control_points: ControlPoints::Count(k),
            ..FitSettings::default()
        };
        let f = fit_section(points, &[], &asked).unwrap();
        let dip = lowest
            - dense(&f.section)
                .iter()
                .map(|p| p[1])
                .fold(f64::INFINITY, f64::min);
        let unfair = f.notes.iter().find(|n| matches!(n, FitNote::Unfair { .. }));
        // A dip past the fairness check's margin (0.1 % of the section's size) is noted.
        if dip > 1e-3 * bbox_diagonal(points) {
            let n = unfair.unwrap_or_else(|| panic!("{k} control points dip {dip:.1} mm unnoted"));
            assert!(
                matches!(n, FitNote::Unfair { first, last, .. } if *last == first + 1),
                "{n}"
            );
        }
        noted += usize::from(unfair.is_some());
    }
    assert!(noted > 0, "no count asked for was noted unfair");
}

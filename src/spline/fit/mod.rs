//! The section fit.
//!
//! A station's points are split into pieces first (`layout`): at knuckles (corners, C0),
//! at tangent points (G1) and at the ends of the straight runs found in them (flats of
//! bottom and of side, the centreline, any three collinear points), which become exact
//! straight pieces tangent to their curved neighbours. Each curved piece is then fitted
//! (modules `start`, `refine`, `search`): for points Q_0..Q_m with parameters u_j the
//! control points minimise
//! J(P) = Σ_j ‖C(u_j) − Q_j‖² + μ Σ_i ‖P_{i−1} − 2P_i + P_{i+1}‖²
//! subject to C(u_min) = Q_0, C(u_max) = Q_m and, at a tangent join, cross(C′, t) = 0, solved
//! as one KKT system (`kkt`) and refined by closest-point reparameterization. Both terms
//! scale with the square of the hull's length unit, so μ needs no unit conversion. Where the
//! points are too unevenly spaced for uniform knots, the knots follow the points and the
//! penalty is the exact bending energy; where no smooth curve is fair (`fairness`), the
//! piece gets the shape-preserving interpolant (`shape`), which never leaves its points'
//! box. The notes ([`FitNote`]) say what was found and done, and where.

mod fairest;
mod fairness;
mod flats;
mod hand;
mod kkt;
mod knots;
mod layout;
mod note;
mod refine;
mod result;
mod run;
mod search;
mod settings;
mod shape;
mod start;
mod suggest;

pub use crate::geom::bbox_diagonal;
pub use hand::evaluate_control;
pub use note::{Defect, FitNote, FlatKind, NotSmoothed, Suggestion};
pub use refine::REPARAM_MIN_IMPROVEMENT;
pub use result::{ARC_LENGTH_ACCURACY, SectionFit};
pub use settings::{ControlPoints, FitSettings, KnotKind, MAX_REPARAM_STEPS, Parameterization};
pub use start::initial_params;

use super::FitError;
use crate::geom::{Vec2, dist2, dot, sub};
use crate::spline::curve::BSpline;
use fairness::Fairness;
use layout::{Join, Layout};
use result::Findings;
use run::Run;
use search::{Span, fit_run, piece_degree};

/// Checks that every point is finite.
fn check_finite(points: &[Vec2]) -> Result<(), FitError> {
    match points
        .iter()
        .position(|p| !p[0].is_finite() || !p[1].is_finite())
    {
        Some(index) => Err(FitError::NonFinite { index }),
        None => Ok(()),
    }
}

/// Checks the points and marks that every curve construction needs: finite points, at least
/// two, and marks at interior points in ascending order.
fn check_points(points: &[Vec2], marks: &[&[usize]]) -> Result<(), FitError> {
    check_finite(points)?;
    if points.len() < 2 {
        return Err(FitError::TooFewPoints {
            distinct: points.len(),
        });
    }
    let last = points.len() - 2;
    for list in marks {
        let mut prev = 0;
        for &k in *list {
            if k == 0 || k > last || k <= prev && prev != 0 {
                return Err(FitError::Knuckle {
                    index: k,
                    last: last.max(1),
                });
            }
            prev = k;
        }
    }
    Ok(())
}

/// Fits a station with knuckles but no tangent points: see [`fit_marked`].
pub fn fit_section(
    points: &[Vec2],
    knuckles: &[usize],
    settings: &FitSettings,
) -> Result<SectionFit, FitError> {
    fit_marked(points, knuckles, &[], settings)
}

/// Fits a station: one B-spline piece per run of points between the knuckles (where the
/// section is C0 and nothing is rounded), the tangent points (G1) and, where the settings
/// ask for them, the ends of the straight runs found, each piece with its ends interpolated.
pub fn fit_marked(
    points: &[Vec2],
    knuckles: &[usize],
    tangents: &[usize],
    settings: &FitSettings,
) -> Result<SectionFit, FitError> {
    check_points(points, &[knuckles, tangents])?;
    let size = crate::geom::bbox_diagonal(points);
    let mut notes = Vec::new();
    // Not a number counts as none; validation refuses it in a hull file.
    let mu = if settings.smoothing.is_nan() {
        0.0
    } else {
        settings.smoothing.max(0.0)
    };
    let layout = layout::layout(points, knuckles, tangents, settings.flats, &mut notes);
    if layout.points.len() < 2 {
        return Err(FitError::TooFewPoints { distinct: 1 });
    }
    let mut iterations = 0;
    let mut pieces = Vec::with_capacity(layout.pieces.len());
    // Parameters and errors of the distinct points.
    let mut params = vec![0.0; layout.points.len()];
    let mut errors = vec![0.0; layout.points.len()];
    for (k, piece) in layout.pieces.iter().enumerate() {
        let q = layout.run_points(k);
        let (curve, local, sq) = if piece.flat.is_some() {
            // The flat's own points, on the line from where it meets its neighbours.
            let own = &layout.points[piece.first..=piece.last];
            straight(q[0], q[q.len() - 1], own, settings.degree)
        } else {
            let fit = fit_curved(&layout, k, &q, settings, mu, size, &mut notes)?;
            iterations = iterations.max(fit.iterations);
            (fit.curve, fit.params, fit.sq_errors)
        };
        let (a, b) = curve.domain();
        let last = local.len() - 1;
        for (i, (u, e2)) in local.iter().zip(&sq).enumerate() {
            // A point shared with the piece before keeps that piece's values; a point where
            // a curve meets a flat away from it lies on the flat, and takes the flat's.
            let moved_start = k > 0 && layout.moved(k - 1);
            let moved_end = k + 1 < layout.pieces.len() && layout.moved(k);
            let skip = if piece.flat.is_some() {
                i == 0 && k > 0 && !moved_start
            } else {
                (i == 0 && (k > 0 || moved_start)) || (i == last && moved_end)
            };
            if skip {
                continue;
            }
            let d = piece.first + i;
            params[d] = k as f64 + (u - a) / (b - a);
            errors[d] = e2.sqrt();
        }
        pieces.push(curve);
    }
    let findings = Findings {
        iterations,
        flats: layout
            .pieces
            .iter()
            .filter(|p| p.flat.is_some())
            .map(|p| (layout.input(p.first), layout.input(p.last)))
            .collect(),
        tangents: layout
            .pieces
            .iter()
            .zip(&layout.joins)
            .filter(|(_, j)| matches!(j, Join::Tangent { .. }))
            .map(|(p, _)| layout.input(p.last))
            .collect(),
        piece_points: layout
            .pieces
            .iter()
            .map(|p| (layout.input(p.first), layout.input(p.last)))
            .collect(),
        notes: with_suggestions(notes, points, knuckles, tangents),
    };
    SectionFit::from_pieces(
        pieces,
        layout.map.iter().map(|&d| params[d]).collect(),
        layout.map.iter().map(|&d| errors[d]).collect(),
        settings.degree,
        false,
        findings,
    )
}

/// Fits curved piece k of the layout to its points `q` (its ends where it meets its
/// neighbours).
fn fit_curved(
    layout: &Layout,
    k: usize,
    q: &[Vec2],
    settings: &FitSettings,
    mu: f64,
    size: f64,
    notes: &mut Vec<FitNote>,
) -> Result<run::Candidate, FitError> {
    let piece = layout.pieces[k];
    let tangents = layout.tangents(k);
    let fairness = Fairness::of(q, size);
    let params = initial_params(q, settings.parameterization);
    let run = Run {
        q,
        params: &params,
        degree: piece_degree(q.len(), tangents.iter().flatten().count(), settings),
        settings,
        mu,
        tangents,
        size,
        fairness: &fairness,
    };
    if run.degree < settings.degree.clamp(1, crate::spline::basis::MAX_DEGREE) {
        notes.push(FitNote::DegreeLowered {
            first: layout.input(piece.first),
            last: layout.input(piece.last),
            degree: run.degree,
        });
    }
    let span = Span {
        original: &layout.original[piece.first..=piece.last],
        station_points: layout.map.len(),
    };
    let fit = fit_run(&run, span, notes)?;
    note_start(&fit, layout, piece.first, piece.last, notes);
    Ok(fit)
}

/// Chords of a piece's points that differ by more than this factor are what the notes call
/// unevenly spaced (the factor of chord-length steps up to which uniform knots are tried).
const UNEVEN_CHORDS: f64 = 2.0;

/// The note that says how a curved piece's curve was started, where that was not the
/// settings' way.
fn note_start(
    fit: &run::Candidate,
    layout: &Layout,
    first: usize,
    last: usize,
    notes: &mut Vec<FitNote>,
) {
    let (first_in, last_in) = (layout.input(first), layout.input(last));
    match fit.start {
        // The note is for the user's points spaced too unevenly for the settings' knots.
        // Knots placed because the curve at those knots was not fair, or because the piece
        // ends at a tangent point of the fit's own just short of a table point (a bilge
        // meeting the side between two waterlines), are the fit's own business.
        run::Start::KnotsPlaced { uneven: true } => {
            let q = &layout.points[first..=last];
            let chords: Vec<f64> = q.windows(2).map(|w| dist2(w[0], w[1]).sqrt()).collect();
            let longest = chords.iter().copied().fold(0.0, f64::max);
            let shortest = chords.iter().copied().fold(f64::INFINITY, f64::min);
            let spacing_ratio = longest / shortest;
            if spacing_ratio > UNEVEN_CHORDS {
                notes.push(FitNote::KnotsPlaced {
                    first: first_in,
                    last: last_in,
                    spacing_ratio,
                });
            }
        }
        run::Start::LeastVariation => notes.push(FitNote::LeastVariation {
            first: first_in,
            last: last_in,
        }),
        run::Start::AsSet
        | run::Start::KnotsPlaced { uneven: false }
        | run::Start::ShapePreserving => {}
    }
}

/// The notes with the suggested mark filled in where the fit could not make a piece smooth.
fn with_suggestions(
    mut notes: Vec<FitNote>,
    points: &[Vec2],
    knuckles: &[usize],
    tangents: &[usize],
) -> Vec<FitNote> {
    for note in &mut notes {
        if let FitNote::ShapePreserving {
            first,
            last,
            suggestion,
            ..
        } = note
        {
            *suggestion = suggest::suggestion(points, knuckles, tangents, (*first, *last));
        }
    }
    notes
}

/// The exact straight piece from `a` to `b` through the points `q` of a flat: degree p with
/// its control points evenly along the line, so that the curve is the line parameterized by
/// length and joins its neighbours' degree. Returns the curve, the points' parameters (their
/// feet on the line) and their squared distances.
fn straight(a: Vec2, b: Vec2, q: &[Vec2], degree: usize) -> (BSpline, Vec<f64>, Vec<f64>) {
    let p = degree.clamp(1, crate::spline::basis::MAX_DEGREE);
    let d = sub(b, a);
    let control: Vec<Vec2> = (0..=p)
        .map(|i| {
            let s = i as f64 / p as f64;
            [a[0] + s * d[0], a[1] + s * d[1]]
        })
        .collect();
    let curve = BSpline::new(p, BSpline::clamped_knots(p + 1, p), control)
        .expect("a line between distinct points");
    let len2 = dot(d, d);
    let mut params = Vec::with_capacity(q.len());
    let mut sq = Vec::with_capacity(q.len());
    for &pt in q {
        let s = (dot(sub(pt, a), d) / len2).clamp(0.0, 1.0);
        params.push(s);
        sq.push(dist2(curve.point(s), pt));
    }
    (curve, params, sq)
}

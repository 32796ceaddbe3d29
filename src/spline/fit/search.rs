//! The curve of one curved piece: a fixed control-point count, or the automatic search for
//! the fewest control points that meet the tolerance, keep the area and are fair, ending in
//! the shape-preserving interpolant where no smooth fit is fair.

use super::fairness::{Fault, curvature_variation, curvature_variation_until};
use super::note::{FitNote, NotSmoothed};
use super::refine::{complete, refine};
use super::run::{Candidate, Run, Start};
use super::shape::shape_preserving;
use super::start::{initial_params, start_fit};
use super::{ControlPoints, FitSettings, Parameterization, kkt::Penalty};
use crate::spline::basis::MAX_DEGREE;
use crate::spline::{BSpline, FitError};

/// While the automatic count is searched, a candidate is refined only while each step
/// improves its RMS by at least this much (relative); the chosen one then gets the rest.
/// A candidate that fails only because it has not converged yet would otherwise cost a
/// needless extra control point.
const SEARCH_MIN_IMPROVEMENT: f64 = 0.05;

/// At most this many reparameterization steps per candidate of the search; the chosen one
/// gets the rest.
const SEARCH_MAX_STEPS: usize = 2;

/// The share of `tolerance` that the automatic count allows the section area to differ from
/// the interpolating curve's: the volume integrates these errors along the hull, and 0.01 %
/// keeps a Wigley hull's volume within 0.02 % of the closed form.
const AREA_TOLERANCE_SHARE: f64 = 0.2;

/// The most control points of the curve whose area the automatic count must keep.
const AREA_REFERENCE_MAX_COUNT: usize = 32;

/// The curvature variation, made dimensionless by the cube of the piece's length, below
/// which the points lie on a circular arc (0 on a circle; a table's midship bilge gives
/// about 1e-3, an elliptic forebody bilge 1e5).
const ROUND_VARIATION: f64 = 1.0;

/// Up to this many points on a piece, interpolating them is what a table's offsets call for,
/// and not noted.
const SPARSE_POINTS: usize = 8;

/// How many times the fallback divides the smoothing by 10 on its way to interpolation.
const SMOOTHING_STEPS_DOWN: usize = 1;

/// Where the piece's points are in the station, for the notes: the input index of each.
#[derive(Clone, Copy)]
pub(super) struct Span<'a> {
    pub original: &'a [usize],
    /// How many points the whole station has: a count asked for the station is reduced
    /// silently on its pieces, and noted only where it exceeds the station's points.
    pub station_points: usize,
}

impl Span<'_> {
    fn first(&self) -> usize {
        self.original[0]
    }

    fn last(&self) -> usize {
        self.original[self.original.len() - 1]
    }
}

/// The degree a piece can have: the settings', lowered where its points and tangent
/// conditions are too few.
pub(super) fn piece_degree(run_points: usize, tangents: usize, settings: &FitSettings) -> usize {
    let degree = settings.degree.clamp(1, MAX_DEGREE);
    let conditions = run_points + tangents;
    degree.min(conditions - 1).max(1)
}

/// Fits one curved piece according to the settings: a fixed count or the automatic one.
pub(super) fn fit_run(
    run: &Run<'_>,
    span: Span<'_>,
    notes: &mut Vec<FitNote>,
) -> Result<Candidate, FitError> {
    let (first, last) = (span.first(), span.last());
    let max = run.max_count();
    match run.settings.control_points {
        ControlPoints::Count(k) => {
            let mut count = k;
            if count > max {
                if k > span.station_points {
                    notes.push(FitNote::CountReduced {
                        first,
                        last,
                        asked: k,
                        used: max,
                    });
                }
                count = max;
            }
            // Interpolation of a round piece between tangent joins: as in the automatic count.
            if count == max
                && run.tangent_count() > 0
                && let (Some(shape), true) = shape_and_roundness(run)
            {
                return Ok(shape_as_candidate(run, shape));
            }
            let mut degree = run.degree;
            if count < degree + 1 {
                degree = count.max(2) - 1;
                notes.push(FitNote::CountTooFewForDegree {
                    first,
                    last,
                    count,
                    degree,
                });
                count = count.max(2);
            }
            let run = Run { degree, ..*run };
            // A line has the direction of its chord: tangent conditions cannot hold on it.
            let run = if degree == 1 {
                Run {
                    tangents: [None, None],
                    ..run
                }
            } else {
                run
            };
            let mut fit = start_fit(&run, count, None)?;
            complete(&mut fit, &run)?;
            // The count is the user's to choose; where its curve is not fair, they are told
            // where and how. No mark is suggested: such a curve rings because of the count,
            // and a mark moves the ring rather than curing it (a midship table section at 7
            // control points, flats off, told to mark the end of its flat of side as a
            // tangent point, rings on the other side of it).
            if let Err(fault) = fit.fairness {
                notes.push(FitNote::Unfair {
                    first: span.original[fault.between.0],
                    last: span.original[fault.between.1],
                    defect: fault.defect,
                    suggestion: None,
                });
            }
            Ok(fit)
        }
        // A system that cannot be solved at some count (a long, nearly straight piece off a
        // flat, whose points leave a control point without support) is no reason to fail
        // the section: the shape-preserving interpolant needs no system.
        ControlPoints::Auto => match auto_count(run, span, notes) {
            Err(FitError::Singular) if run.degree >= 2 => {
                notes.push(FitNote::ShapePreserving {
                    first,
                    last,
                    defect: None,
                    suggestion: None,
                });
                Ok(shape_candidate(run))
            }
            fitted => fitted,
        },
    }
}

/// The fewest control points whose curve is fair and meets the tolerance, keeping the area
/// of the interpolating curve where that is fair.
fn auto_count(
    run: &Run<'_>,
    span: Span<'_>,
    notes: &mut Vec<FitNote>,
) -> Result<Candidate, FitError> {
    let settings = run.settings;
    let points = run.max_count();
    let (shape, round) = shape_and_roundness(run);
    if round
        && run.tangent_count() > 0
        && let Some(shape) = shape
    {
        return Ok(shape_as_candidate(run, shape));
    }
    let target = settings.tolerance * run.size;
    // Hydrostatics need the area more than any single point: a candidate must also keep the
    // area of the interpolating curve to `tolerance` (relative). With many points a fine
    // least-squares curve stands in for the interpolant, whose dense system would cost more
    // than the whole search.
    let interpolating = FitSettings {
        smoothing: 0.0,
        ..*settings
    };
    let interpolating = Run {
        settings: &interpolating,
        mu: 0.0,
        ..*run
    };
    let reference_count = points.min(AREA_REFERENCE_MAX_COUNT);
    let reference_error = if reference_count == points {
        1e-9 * run.size
    } else {
        0.1 * target
    };
    let mut reference = start_fit(&interpolating, reference_count, None)
        .ok()
        .filter(|f| f.max_error() <= reference_error);
    // The shape-preserving interpolant where the points lie on a circular arc and it is the
    // fairer of the two: a circular bilge sampled at a few waterlines comes out round from
    // it (its tangents and handles are a circle's), which no cubic spline through the same
    // points with uniform or averaged knots quite manages. Elsewhere (an elliptic bilge,
    // say) its circles are only an estimate, and the least-squares interpolant is closer.
    if reference_count == points
        && let Some(shape) = shape
    {
        let fairer = reference.as_ref().is_none_or(|r| {
            !r.sound() || (round && curvature_variation(&shape) < curvature_variation(&r.curve))
        });
        if fairer {
            let ringing = reference.as_ref().is_none_or(|r| !r.sound());
            let shape = shape_as_candidate(run, shape);
            // A few offsets that no interpolating spline follows fairly (a bulb, the turn
            // of a bow's flare) are interpolated in the end: a spline with fewer control
            // points within the tolerance of so few points is all but the interpolant, and
            // rings as it does (no run of the sample hulls found one). The search would end
            // at the shape-preserving interpolant anyway, after every count.
            if ringing && run.q.len() <= SPARSE_POINTS {
                return Ok(shape);
            }
            reference = Some(shape);
        }
    }
    // An interpolant that rings or loops is no reference for the area.
    let area_ref = reference
        .as_ref()
        .filter(|f| f.sound())
        .map(|f| f.curve.area());
    let interpolant = reference.filter(|_| reference_count == points);
    let area_allowance = area_ref.map(|a| {
        AREA_TOLERANCE_SHARE * settings.tolerance * (a.abs() + 1e-3 * run.size * run.size)
    });
    let passes = |f: &Candidate| {
        f.sound()
            && f.max_error() <= target
            && match (area_ref, area_allowance) {
                (Some(a), Some(tol)) => (f.curve.area() - a).abs() <= tol,
                _ => true,
            }
    };
    let full = settings.reparam_steps();
    let mut warm: Option<Vec<f64>> = None;
    // The sound candidate closest to the points within the tolerance, for a piece where none
    // keeps the area too. One outside the tolerance is of no use there, and is not kept.
    let mut closest: Option<Candidate> = None;
    // The area of the last candidate within the tolerance, or its fault, for the note of a
    // piece that is interpolated in the end.
    let mut within: Option<Result<f64, Fault>> = None;
    let mut candidate = |count: usize| -> Result<Candidate, FitError> {
        let mut fit = start_fit(run, count, warm.as_deref())?;
        refine(
            &mut fit,
            run,
            full.min(SEARCH_MAX_STEPS),
            SEARCH_MIN_IMPROVEMENT,
            Some(&passes),
        )?;
        warm = Some(fit.params.clone());
        within = within_tolerance(&fit, target).or(within);
        if fit.sound()
            && fit.max_error() <= target
            && closest
                .as_ref()
                .is_none_or(|c| fit.max_error() < c.max_error())
        {
            closest = Some(fit.clone());
        }
        Ok(fit)
    };
    // Galloping search (counts lo+1, lo+2, lo+4, ...), then bisection: most sections need
    // only a few more control points than the minimum.
    let mut lo = run.degree + 1;
    let mut fit = candidate(lo)?;
    if !passes(&fit) && lo < points {
        let mut step = 1;
        let mut hi = loop {
            let next = (lo + step).min(points);
            let f = candidate(next)?;
            if passes(&f) || next == points {
                fit = f;
                break next;
            }
            lo = next;
            step *= 2;
        };
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            let f = candidate(mid)?;
            if passes(&f) {
                hi = mid;
                fit = f;
            } else {
                lo = mid;
            }
        }
    }
    // A smoothed curve with as many control points as the interpolant that fails before its
    // last refinement gives way to the interpolant, which the fallback takes where it is
    // fair: on no piece of the samples did that refinement (up to every step) make such a
    // curve pass.
    let interpolant_fair = interpolant.as_ref().is_some_and(Candidate::sound);
    // The last refinement can move the curve off a criterion it met during the search: then
    // one more control point.
    loop {
        let count = fit.curve.control().len();
        if !(interpolant_fair && count >= points && !passes(&fit)) {
            complete(&mut fit, run)?;
            if passes(&fit) {
                return Ok(fit);
            }
            within = within_tolerance(&fit, target).or(within);
            if count < points {
                fit = start_fit(run, count + 1, Some(&fit.params))?;
                continue;
            }
        }
        let why = not_smoothed(within, area_ref.zip(area_allowance), span);
        return fallback(run, span, fit, interpolant, closest, why, notes);
    }
}

/// The curve of a piece where no count meets the tolerance with a fair curve that keeps the
/// area. "Up to interpolation" ends at the interpolating curve where that is fair; otherwise
/// at `closest`, the fair curve within the tolerance closest to the points (it missed only
/// the area), else the full count with ever less smoothing if that gets a fair curve within the
/// tolerance, else the shape-preserving interpolant, which is fair by construction.
fn fallback(
    run: &Run<'_>,
    span: Span<'_>,
    full: Candidate,
    interpolant: Option<Candidate>,
    closest: Option<Candidate>,
    why: NotSmoothed,
    notes: &mut Vec<FitNote>,
) -> Result<Candidate, FitError> {
    let (first, last) = (span.first(), span.last());
    let target = run.settings.tolerance * run.size;
    let interpolant_fault = interpolant.as_ref().and_then(|c| c.fairness.err());
    if let Some(mut exact) = interpolant.filter(Candidate::sound) {
        // A table's few offsets on a piece are interpolated as a matter of course; only
        // where many points get no smoothing is it worth saying.
        if run.q.len() > SPARSE_POINTS {
            notes.push(FitNote::Interpolated { first, last, why });
        }
        exact.finish(run);
        return Ok(exact);
    }
    if let Some(mut fair) = closest {
        fair.finish(run);
        notes.push(FitNote::AreaMissed {
            first,
            last,
            max_error: fair.max_error(),
        });
        return Ok(fair);
    }
    // Interpolation is the limit of ever less smoothing: on the way there a curve may meet
    // the tolerance and be fair.
    let mut best = full;
    let mut mu = run.mu;
    for _ in 0..SMOOTHING_STEPS_DOWN {
        if (best.sound() && best.max_error() <= target) || !(mu > 0.0) {
            break;
        }
        mu *= 0.1;
        let lighter = Run { mu, ..*run };
        let count = best.curve.control().len();
        let mut f = start_fit(&lighter, count, Some(&best.params))?;
        complete(&mut f, &lighter)?;
        if f.sound() && (!best.sound() || f.max_error() < best.max_error()) {
            best = f;
        }
    }
    if best.sound() && best.max_error() <= target {
        return Ok(best);
    }
    // Say where a smooth curve went wrong: the interpolant's fault, else the last try's.
    let fault = interpolant_fault.or(best.fairness.err());
    notes.push(FitNote::ShapePreserving {
        first: fault.map_or(first, |f| span.original[f.between.0]),
        last: fault.map_or(last, |f| span.original[f.between.1]),
        defect: fault.map(|f| f.defect),
        suggestion: None,
    });
    Ok(shape_candidate(run))
}

/// For a candidate within the tolerance, its area where it is fair, else its fault.
fn within_tolerance(fit: &Candidate, target: f64) -> Option<Result<f64, Fault>> {
    (fit.max_error() <= target).then(|| fit.fairness.map(|()| fit.curve.area()))
}

/// What the smoothed curves of a piece lacked, from the last one within the tolerance
/// (`within`, as [`within_tolerance`] gives it) and the area the search kept with its
/// allowance.
fn not_smoothed(
    within: Option<Result<f64, Fault>>,
    area: Option<(f64, f64)>,
    span: Span<'_>,
) -> NotSmoothed {
    match (within, area) {
        (Some(Err(fault)), _) => NotSmoothed::Unfair {
            defect: fault.defect,
            between: (
                span.original[fault.between.0],
                span.original[fault.between.1],
            ),
        },
        (Some(Ok(got)), Some((kept, allowance))) if kept != 0.0 => NotSmoothed::Area {
            change: (got - kept).abs() / kept.abs(),
            allowed: allowance / kept.abs(),
        },
        _ => NotSmoothed::Tolerance,
    }
}

/// The shape-preserving interpolant (of degree 2 or more), and whether the points lie on a
/// circular arc. A piece between tangent joins whose points do (a bilge between a flat of
/// bottom and a flat of side) is interpolated by it: its tangents and handles are the
/// circle's, so it comes out round, and no cubic spline through the same points, with
/// uniform or averaged knots and however many control points, keeps its area better. The
/// search would only confirm it.
fn shape_and_roundness(run: &Run<'_>) -> (Option<BSpline>, bool) {
    let shape = (run.degree >= 2).then(|| shape_preserving(run.q, run.tangents, run.degree));
    let round = shape.as_ref().is_some_and(|curve| {
        let length: f64 = run
            .q
            .windows(2)
            .map(|w| crate::geom::dist(w[0], w[1]))
            .sum();
        let scale = length.powi(3);
        let variation = curvature_variation_until(curve, |v| v * scale > ROUND_VARIATION);
        variation * scale <= ROUND_VARIATION
    });
    (shape, round)
}

/// The shape-preserving interpolant of the run as a finished candidate: fair by
/// construction (inside the points' box, segment by segment).
fn shape_candidate(run: &Run<'_>) -> Candidate {
    shape_as_candidate(run, shape_preserving(run.q, run.tangents, run.degree))
}

/// The shape-preserving interpolant `curve` of the run as a finished candidate. It passes
/// through the points at their chord-length parameters, where its joins are, so the closest
/// points start there, and it needs no fairness check.
fn shape_as_candidate(run: &Run<'_>, curve: BSpline) -> Candidate {
    let u = initial_params(run.q, Parameterization::Chord);
    let mut c = Candidate {
        curve,
        fitted_at: u.clone(),
        params: u,
        sq_errors: vec![0.0; run.q.len()],
        iterations: 0,
        start: Start::ShapePreserving,
        penalty: Penalty::SecondDifferences,
        fairness: Ok(()),
    };
    c.finish(run);
    c
}

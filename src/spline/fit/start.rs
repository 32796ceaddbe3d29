//! The first curve of a fit with a given control-point count: the settings' knots and
//! parameters where the points suit them, else knots placed where the points are (or, for
//! an interpolant, the parameters of least curvature variation).

use super::fairest::least_variation;
use super::fairness::curvature_variation;
use super::kkt::{Penalty, solve_curve};
use super::knots::{knot_vector, placed_knots, well_supported, with_tangent_ends};
use super::run::{Candidate, Run, Start};
use super::{ControlPoints, KnotKind, Parameterization};
use crate::geom::{Vec2, dist};
use crate::spline::FitError;

/// The penalty used with knots placed at the points (see the README's measurements).
pub(super) const PLACED_PENALTY: Penalty = Penalty::BendingEnergy;

/// Parameters whose largest step is more than this many times their smallest are too
/// uneven for uniform knots, even where each control point still has a point of its own:
/// the curve rings in the short steps (a bilge's last offset just below its tangent point).
const MAX_STEP_RATIO: f64 = 2.0;

/// An interpolant whose parameters of least curvature variation lower it at least this
/// much (relative), from where they started and against the interpolant at placed knots,
/// replaces that one: a smaller gain is not worth moving the curve.
const LEAST_VARIATION_GAIN: f64 = 0.5;

/// Parameters t_j ∈ [0, 1] of the points, d_j = ‖Q_j − Q_{j−1}‖^α.
pub fn initial_params(points: &[Vec2], kind: Parameterization) -> Vec<f64> {
    let alpha = kind.alpha();
    let mut t = Vec::with_capacity(points.len());
    t.push(0.0);
    let mut acc = 0.0;
    for w in points.windows(2) {
        let d = dist(w[0], w[1]);
        acc += if alpha == 0.0 {
            1.0
        } else if alpha == 1.0 {
            d
        } else {
            d.powf(alpha)
        };
        t.push(acc);
    }
    if acc > 0.0 {
        for v in &mut t {
            *v /= acc;
        }
    }
    if let Some(last) = t.last_mut() {
        *last = 1.0;
    }
    t
}

/// The first candidate with `count` control points. `warm` are parameters from a fit with
/// another count, which start this one closer to its own closest points than the settings'
/// parameterization would. The settings' knots come first; where the parameters leave a
/// control point without a point of its own (the Schoenberg–Whitney condition), or the curve
/// is not fair, the knots are placed where the points are instead. An unsound candidate is
/// returned only where nothing sound was found.
pub(super) fn start_fit(
    run: &Run<'_>,
    count: usize,
    warm: Option<&[f64]>,
) -> Result<Candidate, FitError> {
    let q = run.q;
    let degree = run.degree;
    let ends = run.tangent_ends();
    let own = run.params;
    let warm = warm.filter(|w| w.len() == q.len());
    let knots = knot_vector(run.settings.knots, count, degree);
    let mut fallback: Option<Candidate> = None;
    let mut last_err = FitError::Singular;
    let mut attempt =
        |u: &[f64], knots: &[f64], start: Start, penalty: Penalty| -> Option<Candidate> {
            match solve_curve(&run.problem(u, knots, penalty)) {
                Ok(curve) => {
                    let c = Candidate::new(run, curve, u.to_vec(), start, penalty);
                    if c.sound() {
                        return Some(c);
                    }
                    if fallback.is_none() {
                        fallback = Some(c);
                    }
                }
                Err(e) => last_err = e,
            }
            None
        };
    let even = steps_ratio(own) <= MAX_STEP_RATIO;
    if even {
        for u in warm.into_iter().chain([own]) {
            if well_supported(u, &knots, degree, count, ends)
                && let Some(c) = attempt(u, &knots, Start::AsSet, Penalty::SecondDifferences)
            {
                return Ok(c);
            }
        }
    }
    // The knots follow the settings' parameters, so that every count places them alike.
    let placed = placed_knots(&with_tangent_ends(own, ends), count, degree);
    let at_placed = attempt(
        warm.unwrap_or(own),
        &placed,
        Start::KnotsPlaced { uneven: !even },
        PLACED_PENALTY,
    );
    // An interpolant asked for (as many control points as points, no smoothing) keeps the
    // settings' uniform knots where the parameters of least curvature variation make it
    // clearly fairer than the one at placed knots. The automatic count's reference does
    // without: its area is kept only to the tolerance, and the optimisation costs more than
    // the whole search.
    let interpolating = count == q.len()
        && run.tangent_count() == 0
        && run.mu == 0.0
        && matches!(run.settings.control_points, ControlPoints::Count(_));
    if interpolating
        && run.settings.knots == KnotKind::Uniform
        && let Some(c) = fairer_interpolant(run, &knots, own)
        && at_placed.as_ref().is_none_or(|p| {
            curvature_variation(&c.curve)
                <= (1.0 - LEAST_VARIATION_GAIN) * curvature_variation(&p.curve)
        })
    {
        return Ok(c);
    }
    if let Some(c) = at_placed {
        return Ok(c);
    }
    if !even && let Some(c) = attempt(own, &knots, Start::AsSet, Penalty::SecondDifferences) {
        return Ok(c);
    }
    fallback.ok_or(last_err)
}

/// The largest step between consecutive parameters over the smallest.
fn steps_ratio(u: &[f64]) -> f64 {
    let (lo, hi) = u
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), d| {
            (lo.min(d), hi.max(d))
        });
    hi / lo
}

/// The interpolant at the parameters of least curvature variation, with the settings'
/// uniform knots, where it is sound: found from the settings' parameters moved towards
/// uniform spacing (in quarter steps) just far enough for a sound system, and used where it
/// lowers the curvature variation by [`LEAST_VARIATION_GAIN`].
fn fairer_interpolant(run: &Run<'_>, knots: &[f64], own: &[f64]) -> Option<Candidate> {
    let q = run.q;
    let uniform = initial_params(q, Parameterization::Uniform);
    let start = [0.25, 0.5, 0.75, 1.0].into_iter().find_map(|w| {
        let u: Vec<f64> = own
            .iter()
            .zip(&uniform)
            .map(|(c, un)| (1.0 - w) * c + w * un)
            .collect();
        well_supported(&u, knots, run.degree, q.len(), [false; 2]).then_some(u)
    })?;
    let found = least_variation(q, run.degree, knots, &start)?;
    if !(found.value <= (1.0 - LEAST_VARIATION_GAIN) * found.initial) {
        return None;
    }
    let curve = solve_curve(&run.problem(&found.params, knots, Penalty::SecondDifferences)).ok()?;
    let c = Candidate::new(
        run,
        curve,
        found.params,
        Start::LeastVariation,
        Penalty::SecondDifferences,
    );
    c.sound().then_some(c)
}

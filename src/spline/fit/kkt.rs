//! The least-squares system of the fit: the knot vectors, the Schoenberg–Whitney check of
//! the parameters, and the KKT system with the end constraints, solved by LU.

use nalgebra::DMatrix;

use crate::spline::FitError;
use crate::spline::basis;
use crate::spline::curve::{BSpline, Vec2};

use super::KnotKind;

/// The smallest basis value that counts as "this point supports this control point" in the
/// Schoenberg–Whitney check. The end basis functions of an unclamped cubic reach only 1/6 at
/// the domain ends, so the margin must stay below that.
pub(super) const SUPPORT_MARGIN: f64 = 0.05;

/// The Schoenberg–Whitney condition with a margin: every control point can be matched to its
/// own point (in increasing order) at which its basis function is at least
/// [`SUPPORT_MARGIN`]. Without it the least-squares system is singular or so badly
/// conditioned that the curve loops between the points.
pub(super) fn well_supported(u: &[f64], knots: &[f64], degree: usize, count: usize) -> bool {
    let n = count - 1;
    let mut j = 0;
    for i in 0..=n {
        loop {
            let Some(&uj) = u.get(j) else {
                return false;
            };
            j += 1;
            let span = basis::find_span(n, degree, uj, knots);
            if span >= i && span <= i + degree {
                let b = basis::basis_funs(span, uj, degree, knots);
                if b[i + degree - span] >= SUPPORT_MARGIN {
                    break;
                }
            }
        }
    }
    true
}

pub(super) fn knot_vector(kind: KnotKind, count: usize, degree: usize) -> Vec<f64> {
    match kind {
        KnotKind::Uniform => BSpline::uniform_knots(count, degree),
        KnotKind::Clamped => BSpline::clamped_knots(count, degree),
    }
}

/// The smallest pivot of the KKT factorisation, relative to the largest, that is accepted.
pub(super) const MIN_PIVOT_RATIO: f64 = 1e-10;

/// Solves the KKT system [AᵀA + μD₂ᵀD₂, Cᵀ; C, 0][P; λ] = [AᵀQ; d] for both coordinates at
/// once, by LU with partial pivoting.
pub(super) fn solve_kkt(
    q: &[Vec2],
    u: &[f64],
    degree: usize,
    knots: &[f64],
    count: usize,
    mu: f64,
) -> Option<Vec<Vec2>> {
    let p = degree;
    let n = count - 1;
    let size = count + 2;
    let mut kkt = DMatrix::<f64>::zeros(size, size);
    let mut rhs = DMatrix::<f64>::zeros(size, 2);
    for (&uj, qj) in u.iter().zip(q) {
        let span = basis::find_span(n, p, uj, knots);
        let b = basis::basis_funs(span, uj, p, knots);
        let base = span - p;
        for r in 0..=p {
            for c in 0..=p {
                kkt[(base + r, base + c)] += b[r] * b[c];
            }
            rhs[(base + r, 0)] += b[r] * qj[0];
            rhs[(base + r, 1)] += b[r] * qj[1];
        }
    }
    if mu > 0.0 {
        const D: [f64; 3] = [1.0, -2.0, 1.0];
        for i in 1..n {
            for (r, dr) in D.iter().enumerate() {
                for (c, dc) in D.iter().enumerate() {
                    kkt[(i - 1 + r, i - 1 + c)] += mu * dr * dc;
                }
            }
        }
    }
    let (u_min, u_max) = (knots[p], knots[n + 1]);
    for (row, (uc, qc)) in [(u_min, q[0]), (u_max, q[q.len() - 1])]
        .into_iter()
        .enumerate()
    {
        let span = basis::find_span(n, p, uc, knots);
        let b = basis::basis_funs(span, uc, p, knots);
        let r = count + row;
        for (k, bk) in b.iter().enumerate().take(p + 1) {
            kkt[(r, span - p + k)] = *bk;
            kkt[(span - p + k, r)] = *bk;
        }
        rhs[(r, 0)] = qc[0];
        rhs[(r, 1)] = qc[1];
    }
    let lu = kkt.lu();
    // Reject near-singular systems: their solutions interpolate to a few digits only, with
    // loops between the points. The pivot ratio is a cheap lower bound of the condition.
    let pivots = lu.u().diagonal();
    let (lo, hi) = pivots.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(v.abs()), hi.max(v.abs()))
    });
    if !(lo > MIN_PIVOT_RATIO * hi) {
        return None;
    }
    let sol = lu.solve(&rhs)?;
    let ctrl: Vec<Vec2> = (0..count).map(|i| [sol[(i, 0)], sol[(i, 1)]]).collect();
    if ctrl.iter().flatten().all(|v| v.is_finite()) {
        Some(ctrl)
    } else {
        None
    }
}

/// The smoothing weights tried, in turn, where the system with the settings' μ is singular
/// (too few points in some span): a tiny penalty on the second differences ties each
/// unsupported control point to its neighbours.
const RESCUE_SMOOTHING: [f64; 2] = [1e-9, 1e-5];

/// Least-squares fit at fixed parameters, with a tiny extra smoothing where the system is
/// singular. Only a weight larger than the last one tried can change the outcome.
pub(super) fn solve_curve(
    q: &[Vec2],
    u: &[f64],
    degree: usize,
    knots: &[f64],
    count: usize,
    mu: f64,
) -> Result<BSpline, FitError> {
    let ctrl = std::iter::once(mu)
        .chain(RESCUE_SMOOTHING.into_iter().filter(|&m| m > mu))
        .find_map(|m| solve_kkt(q, u, degree, knots, count, m))
        .ok_or(FitError::Singular)?;
    BSpline::new(degree, knots.to_vec(), ctrl).map_err(FitError::Control)
}

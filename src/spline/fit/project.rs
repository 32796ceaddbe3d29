//! Closest points of a curve: safeguarded Newton, with a sampled search as the fallback.

use crate::spline::curve::{BSpline, Vec2};

use super::dist2;

/// Newton steps allowed for an exact closest point.
pub(super) const NEWTON_MAX_ITER: usize = 30;

/// Newton steps per point in one reparameterization step: the outer iteration converges
/// only linearly, so polishing every projection to round-off there is wasted work.
pub(super) const REPARAM_NEWTON_STEPS: usize = 2;

/// Newton's method on g(u) = (C(u) − q)·C'(u) from u0, kept in the domain, with a
/// backtracking step that never increases the distance. Returns (u, distance², converged).
pub(super) fn newton_project(
    curve: &BSpline,
    q: Vec2,
    u0: f64,
    max_iter: usize,
) -> (f64, f64, bool) {
    let (a, b) = curve.domain();
    let mut u = u0.clamp(a, b);
    let [mut c, mut d1, mut d2] = curve.derivs(u);
    let mut f = dist2(c, q);
    for _ in 0..max_iter {
        let r = [c[0] - q[0], c[1] - q[1]];
        let g = r[0] * d1[0] + r[1] * d1[1];
        let speed2 = d1[0] * d1[0] + d1[1] * d1[1];
        let h = speed2 + r[0] * d2[0] + r[1] * d2[1];
        if speed2 == 0.0 || g == 0.0 {
            return (u, f, true);
        }
        // Newton where the model is convex, Gauss–Newton otherwise.
        let mut step = if h > 0.0 { -g / h } else { -g / speed2 };
        let mut accepted = None;
        for _ in 0..12 {
            let nu = (u + step).clamp(a, b);
            if nu == u {
                break;
            }
            let nd = curve.derivs(nu);
            let nf = dist2(nd[0], q);
            if nf <= f {
                accepted = Some((nu, nd, nf));
                break;
            }
            step *= 0.5;
        }
        let Some((nu, nd, nf)) = accepted else {
            // No step improves: a minimum (possibly on the domain boundary).
            return (u, f, true);
        };
        let du = (nu - u).abs();
        u = nu;
        [c, d1, d2] = nd;
        f = nf;
        if du <= 1e-13 * (b - a) {
            return (u, f, true);
        }
    }
    (u, f, false)
}

/// The closest point of `curve` to q: (u, distance). Newton from `guess` when given; where
/// that fails to converge, or there is no guess, Newton from the best of a sampling of every
/// span.
pub fn project(curve: &BSpline, q: Vec2, guess: Option<f64>) -> (f64, f64) {
    if let Some(g) = guess {
        let (u, f, ok) = newton_project(curve, q, g, NEWTON_MAX_ITER);
        if ok {
            return (u, f.sqrt());
        }
    }
    let p = curve.degree();
    let mut best = (curve.domain().0, f64::INFINITY);
    const SAMPLES: usize = 8;
    for s in curve.segments() {
        for k in 0..=SAMPLES {
            let t = k as f64 / SAMPLES as f64;
            let d = dist2(s.point_local(p, t), q);
            if d < best.1 {
                best = (s.u0 + t * (s.u1 - s.u0), d);
            }
        }
    }
    let (u, f, _) = newton_project(curve, q, best.0, NEWTON_MAX_ITER);
    let (u, f) = if f <= best.1 { (u, f) } else { best };
    (u, f.sqrt())
}

/// Closest-point parameters of the interior points (ends stay at the domain ends, where the
/// constraints hold them) and their squared errors: exact closest points, or only
/// `newton_steps` Newton steps from the guesses.
pub(super) fn project_all(
    curve: &BSpline,
    q: &[Vec2],
    guesses: &[f64],
    newton_steps: Option<usize>,
) -> (Vec<f64>, Vec<f64>) {
    let m = q.len() - 1;
    let (a, b) = curve.domain();
    let mut params = Vec::with_capacity(q.len());
    let mut errs = Vec::with_capacity(q.len());
    for (j, (&qj, &g)) in q.iter().zip(guesses).enumerate() {
        let (u, d) = if j == 0 {
            (a, dist2(curve.point(a), qj).sqrt())
        } else if j == m {
            (b, dist2(curve.point(b), qj).sqrt())
        } else if let Some(steps) = newton_steps {
            let (u, f, _) = newton_project(curve, qj, g, steps);
            (u, f.sqrt())
        } else {
            project(curve, qj, Some(g))
        };
        params.push(u);
        errs.push(d * d);
    }
    (params, errs)
}

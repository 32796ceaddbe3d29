//! Closest points of a curve: safeguarded Newton from a guess, with a sampled search of every
//! span where Newton does not converge. Accuracy is explicit and absolute (in the curve's
//! units), as in kurbo: Newton stops once a step moves the foot point by less than it.

use super::curve::{BSpline, Cursor, Vec2};
use crate::geom::{dist2, dot, sub};

/// Newton steps allowed for an exact closest point.
const NEWTON_MAX_ITER: usize = 30;

/// The most halvings of one Newton step before the point counts as a minimum.
const BACKTRACKS: usize = 12;

/// Samples per span of the search that starts Newton where no guess is good.
const SAMPLES: usize = 8;

/// Newton's method on g(u) = (C(u) − q)·C'(u) from u0, kept in the domain, with a
/// backtracking step that never increases the distance. Stops when a step moves C(u) by at
/// most `accuracy`. Returns (u, distance², converged).
pub(crate) fn newton(
    curve: &BSpline,
    q: Vec2,
    u0: f64,
    max_iter: usize,
    accuracy: f64,
) -> (f64, f64, bool) {
    let domain = curve.domain();
    let mut cursor = Cursor::new(curve);
    let u = u0.clamp(domain.0, domain.1);
    let start = cursor.derivs(u);
    let (u, f, _, converged) = newton_on(&mut cursor, domain, q, u, start, max_iter, accuracy);
    (u, f, converged)
}

/// [`newton`] with the curve's cursor and domain, from u in the domain where the curve's
/// point and derivatives are `start`. Returns (u, distance², C(u), converged). Inlined: the
/// closest points of a run call it once per point, and its arguments are many.
#[inline(always)]
fn newton_on(
    curve: &mut Cursor<'_>,
    (a, b): (f64, f64),
    q: Vec2,
    mut u: f64,
    start: [Vec2; 3],
    max_iter: usize,
    accuracy: f64,
) -> (f64, f64, Vec2, bool) {
    let [mut c, mut d1, mut d2] = start;
    let mut f = dist2(c, q);
    for iteration in 1..=max_iter {
        let r = sub(c, q);
        let g = dot(r, d1);
        let speed2 = dot(d1, d1);
        let h = speed2 + dot(r, d2);
        if speed2 == 0.0 || g == 0.0 {
            return (u, f, c, true);
        }
        // Newton where the model is convex, Gauss–Newton otherwise.
        let mut step = if h > 0.0 { -g / h } else { -g / speed2 };
        let mut accepted = None;
        // The derivatives after the last step would go unused: its point is all it needs (the
        // same as the derivatives' point, bit for bit).
        let last = iteration == max_iter;
        for _ in 0..BACKTRACKS {
            let nu = (u + step).clamp(a, b);
            if nu == u {
                break;
            }
            let nd = if last {
                [curve.point(nu), d1, d2]
            } else {
                curve.derivs(nu)
            };
            let nf = dist2(nd[0], q);
            if nf <= f {
                accepted = Some((nu, nd, nf));
                break;
            }
            step *= 0.5;
        }
        let Some((nu, nd, nf)) = accepted else {
            // No step improves: a minimum (possibly on the domain boundary).
            return (u, f, c, true);
        };
        let moved = (nu - u).abs() * speed2.sqrt();
        u = nu;
        [c, d1, d2] = nd;
        f = nf;
        if moved <= accuracy {
            return (u, f, c, true);
        }
    }
    (u, f, c, false)
}

/// The closest point of `curve` to q, to `accuracy` (absolute): (u, distance). Newton from
/// `guess` when given; where that fails to converge, or there is no guess, Newton from the
/// best of a sampling of every span.
pub(crate) fn nearest(curve: &BSpline, q: Vec2, guess: Option<f64>, accuracy: f64) -> (f64, f64) {
    if let Some(g) = guess {
        let (u, f, ok) = newton(curve, q, g, NEWTON_MAX_ITER, accuracy);
        if ok {
            return (u, f.sqrt());
        }
    }
    let p = curve.degree();
    let mut best = (curve.domain().0, f64::INFINITY);
    for s in curve.segments() {
        for k in 0..=SAMPLES {
            let t = k as f64 / SAMPLES as f64;
            let d = dist2(s.point_local(p, t), q);
            if d < best.1 {
                best = (s.u0 + t * (s.u1 - s.u0), d);
            }
        }
    }
    let (u, f, _) = newton(curve, q, best.0, NEWTON_MAX_ITER, accuracy);
    let (u, f) = if f <= best.1 { (u, f) } else { best };
    (u, f.sqrt())
}

/// One point's projection by [`project_all`]: the parameter reached and the squared distance
/// there, with the curve's point there and at the guess (the same bits as
/// [`Cursor::point`] at those parameters), which the fairness check of the same curve
/// evaluates again otherwise.
pub(crate) struct Projection {
    pub u: f64,
    pub sq_error: f64,
    pub point: Vec2,
    pub at_guess: Vec2,
}

/// Closest-point projections of the interior points by `newton_steps` Newton steps from
/// the guesses (the ends stay at the domain ends, where the fit's constraints hold them),
/// handed to `each` in order.
pub(crate) fn project_all(
    curve: &BSpline,
    q: &[Vec2],
    guesses: &[f64],
    newton_steps: usize,
    accuracy: f64,
    mut each: impl FnMut(Projection),
) {
    let m = q.len() - 1;
    let (a, b) = curve.domain();
    // The points are in order along the curve: each one's search starts where the last ended.
    let mut cursor = Cursor::new(curve);
    for (j, (&qj, &g)) in q.iter().zip(guesses).enumerate() {
        // Where the search starts: the domain's end for an end point, else the guess, kept in
        // the domain.
        let start = if j == 0 {
            a
        } else if j == m {
            b
        } else {
            g.clamp(a, b)
        };
        let (u, sq_error, point, at_start) = if j == 0 || j == m {
            let c = cursor.point(start);
            (start, dist2(c, qj), c, c)
        } else {
            let d = cursor.derivs(start);
            let (u, f, c, _) = newton_on(&mut cursor, (a, b), qj, start, d, newton_steps, accuracy);
            (u, f, c, d[0])
        };
        // The point at the start is the one at the guess unless the guess was moved there.
        let at_guess = if start.to_bits() == g.to_bits() {
            at_start
        } else {
            cursor.point(g)
        };
        each(Projection {
            u,
            sq_error,
            point,
            at_guess,
        });
    }
}

/// The exact closest-point parameters of the interior points from the guesses (the ends stay
/// at the domain ends) and their squared distances.
pub(crate) fn nearest_all(
    curve: &BSpline,
    q: &[Vec2],
    guesses: &[f64],
    accuracy: f64,
) -> (Vec<f64>, Vec<f64>) {
    let m = q.len() - 1;
    let (a, b) = curve.domain();
    let mut params = Vec::with_capacity(q.len());
    let mut errs = Vec::with_capacity(q.len());
    for (j, (&qj, &g)) in q.iter().zip(guesses).enumerate() {
        let (u, d2) = if j == 0 {
            (a, dist2(curve.point(a), qj))
        } else if j == m {
            (b, dist2(curve.point(b), qj))
        } else {
            let (u, d) = nearest(curve, qj, Some(g), accuracy);
            (u, d * d)
        };
        params.push(u);
        errs.push(d2);
    }
    (params, errs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_closest_point_of_a_quarter_circle_lies_on_the_radius() {
        // A cubic close to a quarter circle of radius 1 about the origin.
        let k = 0.552_284_749_831;
        let curve = BSpline::new(
            3,
            BSpline::clamped_knots(4, 3),
            vec![[1.0, 0.0], [1.0, k], [k, 1.0], [0.0, 1.0]],
        )
        .unwrap();
        for q in [[2.0, 2.0], [0.3, 0.1], [1.5, 0.2]] {
            let (u, d) = nearest(&curve, q, None, 1e-14);
            let c = curve.point(u);
            let r = sub(q, c);
            let tangent = curve.derivs(u)[1];
            assert!(
                dot(r, tangent).abs() < 1e-10 * crate::geom::norm(tangent),
                "q {q:?}: foot {c:?} is not a closest point (residual {r:?}, tangent {tangent:?})"
            );
            assert!((d - crate::geom::norm(r)).abs() < 1e-15, "{d}");
        }
    }
}

//! The shape-preserving interpolant: the last resort of the fit, fair by construction.
//!
//! A geometric Hermite curve: one cubic Bézier segment between each two consecutive points,
//! leaving and arriving along tangents taken from the circle through each point and its
//! neighbours, with handles as long as a circular arc needs (so a sampled circle comes out
//! round to 3e-4 of its radius), but never so long that a Bézier point leaves the box of its
//! segment's two points. By the convex hull property every segment stays inside that box:
//! the curve never leaves the points' box, never crosses the centreline and never dips below
//! a flat. A tangent component against a chord's (at an extreme of y or z) is zero. The
//! segments meet with a common tangent (G1) and the curve passes every point; at a tangent
//! join it leaves along the given direction. As a B-spline its interior knots have
//! multiplicity p (collinear control points at the joins), degree-elevated where p > 3.

use crate::geom::{Vec2, along, circle_tangent_of_chords, dist, dot, sub, turn, unit};
use crate::spline::basis::MAX_DEGREE;
use crate::spline::curve::{BSpline, elevate_bezier};

/// The shape-preserving curve through `q` (distinct points) of degree `degree` (1: the
/// polyline; 2 is raised to 3), leaving and arriving along the unit `tangents` where given.
pub(super) fn shape_preserving(q: &[Vec2], tangents: [Option<Vec2>; 2], degree: usize) -> BSpline {
    let m = q.len() - 1;
    let h: Vec<f64> = q.windows(2).map(|w| dist(w[0], w[1])).collect();
    let total: f64 = h.iter().sum();
    if degree <= 1 || m == 0 {
        let knots = polyline_knots(&h, total);
        return BSpline::new(1, knots, q.to_vec()).expect("a polyline of distinct points");
    }
    let p = degree.max(3);
    let chords: Vec<Vec2> = q.windows(2).map(|w| sub(w[1], w[0])).collect();
    let mut t = vec![[0.0; 2]; m + 1];
    // The circle tangent at each interior point, each chord's direction found once for the
    // points at both its ends.
    let mut incoming = unit(chords[0]);
    for j in 1..m {
        let outgoing = unit(chords[j]);
        let u = incoming.unwrap_or([1.0, 0.0]);
        let v = outgoing.unwrap_or(u);
        let w = unit(sub(q[j + 1], q[j - 1])).unwrap_or(u);
        t[j] = within(
            circle_tangent_of_chords(u, v, w),
            &[chords[j - 1], chords[j]],
        );
        incoming = outgoing;
    }
    // A free end mirrors its neighbour's tangent about the chord, as on a circle.
    let mirrored = |chord: Vec2, other: Vec2| {
        let c = unit(chord).unwrap_or([1.0, 0.0]);
        let (s, co) = (-turn(c, other)).sin_cos();
        [c[0] * co - c[1] * s, c[0] * s + c[1] * co]
    };
    t[0] = match tangents[0] {
        Some(given) => given,
        None if m == 1 => unit(chords[0]).unwrap_or([1.0, 0.0]),
        None => within(mirrored(chords[0], t[1]), &[chords[0]]),
    };
    t[m] = match tangents[1] {
        Some(given) => given,
        None if m == 1 => unit(chords[0]).unwrap_or([1.0, 0.0]),
        None => {
            let back = mirrored(sub(q[m - 1], q[m]), [-t[m - 1][0], -t[m - 1][1]]);
            within([-back[0], -back[1]], &[chords[m - 1]])
        }
    };
    // Cubic Bézier segments, elevated to degree p.
    let mut control = Vec::with_capacity(m * p + 1);
    control.push(q[0]);
    for j in 0..m {
        let (a, b, c) = (q[j], q[j + 1], chords[j]);
        let h0 = handle(c, t[j], a, b);
        let h1 = handle(c, t[j + 1], b, a);
        let mut seg = [[0.0; 2]; MAX_DEGREE + 1];
        seg[..4].copy_from_slice(&[a, along(a, t[j], h0), along(b, t[j + 1], -h1), b]);
        for r in 3..p {
            elevate_bezier(&mut seg, r);
        }
        control.extend_from_slice(&seg[1..=p]);
    }
    let mut knots = Vec::with_capacity(control.len() + p + 1);
    knots.extend(std::iter::repeat_n(0.0, p + 1));
    let mut acc = 0.0;
    for &hj in &h[..m - 1] {
        acc += hj;
        knots.extend(std::iter::repeat_n(acc / total, p));
    }
    knots.extend(std::iter::repeat_n(1.0, p + 1));
    BSpline::new(p, knots, control).expect("a Bézier chain of distinct points")
}

/// The unit tangent t with every component that points against one of the chords' (or
/// where the chords disagree) set to zero: a coordinate is then extreme at the point.
fn within(t: Vec2, chords: &[Vec2]) -> Vec2 {
    let mut out = t;
    for k in 0..2 {
        if chords.iter().any(|c| c[k] * t[k] <= 0.0) {
            out[k] = 0.0;
        }
    }
    unit(out).unwrap_or_else(|| unit(chords[0]).unwrap_or([1.0, 0.0]))
}

/// The length of the handle along unit tangent t from `from` on a segment with chord c
/// (towards `to`): what a circular arc with that end angle needs, c / (3 cos²(α/2)), cut
/// short where the handle's end would leave the box of the segment's two points.
fn handle(c: Vec2, t: Vec2, from: Vec2, to: Vec2) -> f64 {
    let len = dot(c, c).sqrt();
    let alpha = turn(c, t).abs().min(std::f64::consts::FRAC_PI_2);
    let mut h = len / (3.0 * (0.5 * alpha).cos().powi(2));
    // The handle points into the box (its components have the chord's signs, seen from
    // `from`), so only the far sides bound it.
    for k in 0..2 {
        let dir = if dot(sub(to, from), t) >= 0.0 {
            t[k]
        } else {
            -t[k]
        };
        if dir != 0.0 {
            let room = (to[k] - from[k]) / dir;
            if room >= 0.0 {
                h = h.min(room);
            } else {
                h = 0.0;
            }
        }
    }
    h
}

/// The knots of the polyline through points `h` apart: the chord-length parameters.
fn polyline_knots(h: &[f64], total: f64) -> Vec<f64> {
    let mut knots = vec![0.0, 0.0];
    let mut acc = 0.0;
    for &hj in &h[..h.len().saturating_sub(1)] {
        acc += hj;
        knots.push(acc / total);
    }
    knots.extend([1.0, 1.0]);
    knots
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A midship bilge as a table gives it, between a flat of bottom and a vertical side.
    fn bilge() -> Vec<Vec2> {
        vec![[5.6, 0.0], [7.05, 0.4875], [7.871, 1.625], [8.0, 3.25]]
    }

    #[test]
    fn every_segment_stays_in_its_points_box_and_passes_them() {
        for degree in [1, 3, 5] {
            let q = bilge();
            let c = shape_preserving(&q, [Some([1.0, 0.0]), Some([0.0, 1.0])], degree);
            let (lo, hi) = c.bounding_box();
            assert!(
                lo[0] >= 5.6 - 1e-12
                    && hi[0] <= 8.0 + 1e-12
                    && lo[1] >= -1e-12
                    && hi[1] <= 3.25 + 1e-12,
                "degree {degree}: box {lo:?} {hi:?}"
            );
            for p in &q {
                let (_, d) = crate::spline::nearest::nearest(&c, *p, None, 1e-14);
                assert!(d < 1e-12, "degree {degree}: misses {p:?} by {d}");
            }
        }
    }

    #[test]
    fn tangents_are_kept_at_the_ends() {
        let c = shape_preserving(&bilge(), [Some([1.0, 0.0]), Some([0.0, 1.0])], 3);
        let (a, b) = c.domain();
        let start = c.derivs(a)[1];
        let end = c.derivs(b)[1];
        assert!(start[1].abs() < 1e-12 && start[0] > 0.0, "{start:?}");
        assert!(end[0].abs() < 1e-12 && end[1] > 0.0, "{end:?}");
    }

    #[test]
    fn elevation_keeps_the_curve() {
        let b = vec![[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]];
        let mut up = [[0.0; 2]; 6];
        up[..4].copy_from_slice(&b);
        elevate_bezier(&mut up, 3);
        elevate_bezier(&mut up, 4);
        let c3 = BSpline::new(3, BSpline::clamped_knots(4, 3), b).unwrap();
        let c5 = BSpline::new(5, BSpline::clamped_knots(6, 5), up.to_vec()).unwrap();
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            let (p, r) = (c3.point(t), c5.point(t));
            assert!(dist(p, r) < 1e-14, "t {t}: {p:?} vs {r:?}");
        }
    }
}

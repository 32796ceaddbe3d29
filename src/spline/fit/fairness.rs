//! Fairness of a fitted curve: the checks that tell a fair curve through (or near) the
//! points from one that loops, hooks, bulges, rings or wiggles between them.

use crate::spline::curve::{BSpline, Vec2};
use crate::spline::gauss;

use super::bbox_diagonal;

/// Between consecutive points, a sound curve stays within this fraction of their distance
/// from the straight line joining them. (A quarter circle sampled only at its ends bulges
/// 0.21 of its chord.) A curve that goes further loops or overshoots: its parameters do not
/// suit the knots.
pub(super) const MAX_BULGE: f64 = 0.25;

/// Between consecutive points, a sound curve is at most this many times longer than their
/// chord. (A quarter circle sampled only at its ends is 1.11 times its chord.) A longer one
/// loops, often at a weakly held end of an unclamped curve.
pub(super) const MAX_ARC_PER_CHORD: f64 = 1.2;

/// True when the curve is fair between the points' parameters u, as a curve through or near
/// them should be:
/// - half-way between consecutive points it is within [`MAX_BULGE`] of its chord there, its
///   length is within [`MAX_ARC_PER_CHORD`] of the chord's, and it moves forward along the
///   chord all the way (no loops, no hooks);
/// - it stays inside the points' bounding box, give or take twice `slack` (no ringing past a flat
///   bottom or a wall side: an interpolant with uniform knots rings where the curvature
///   jumps, at a bilge's tangent points, and would dip below the baseline or widen the beam);
/// - it turns back and forth no more often than the points' polyline does, counting only
///   bends that stand out by more than `slack` (no wiggles between sparse points).
///
/// It uses the curve's own chords, C(u_j) to C(u_j+1): a least-squares curve passes near the
/// points, not through them, and the chord of two close points can point anywhere within
/// their errors.
pub(super) fn stays_near(curve: &BSpline, q: &[Vec2], u: &[f64], slack: f64) -> bool {
    // Signed bends along the curve, each as the sagitta κ·h²/8 it makes over the chord h of
    // its interval: a bend smaller than the slack is noise, not a wiggle.
    let mut bends = Vec::with_capacity(4 * u.len());
    let mut b = curve.point(u[0]);
    for uw in u.windows(2) {
        let a = b;
        b = curve.point(uw[1]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let len2 = d[0] * d[0] + d[1] * d[1];
        if len2 == 0.0 {
            continue;
        }
        let c = curve.point(0.5 * (uw[0] + uw[1]));
        let r = [c[0] - a[0], c[1] - a[1]];
        let s = ((r[0] * d[0] + r[1] * d[1]) / len2).clamp(0.0, 1.0);
        let off = [r[0] - s * d[0], r[1] - s * d[1]];
        if off[0] * off[0] + off[1] * off[1] > MAX_BULGE * MAX_BULGE * len2 {
            return false;
        }
        // A rough length is enough to tell a loop from a fair arc. On the way, the curve
        // must keep moving forward along the chord: a tangent turned against it is a hook.
        let (lo, hi) = (uw[0].min(uw[1]), uw[0].max(uw[1]));
        let sign = if uw[1] >= uw[0] { 1.0 } else { -1.0 };
        let mut forward = true;
        let arc = gauss::integrate(4, lo, hi, |t| {
            let [_, d1, d2] = curve.derivs(t);
            forward &= sign * (d1[0] * d[0] + d1[1] * d[1]) > 0.0;
            let speed2 = d1[0] * d1[0] + d1[1] * d1[1];
            let speed = speed2.sqrt();
            if speed > 0.0 {
                let curvature = (d1[0] * d2[1] - d1[1] * d2[0]) / (speed2 * speed);
                bends.push(curvature * len2 / 8.0);
            }
            speed
        });
        if !forward || arc * arc > MAX_ARC_PER_CHORD * MAX_ARC_PER_CHORD * len2 {
            return false;
        }
    }
    let (mut plo, mut phi) = (q[0], q[0]);
    for p in q {
        for k in 0..2 {
            plo[k] = plo[k].min(p[k] - OVERSHOOT_SHARE * slack);
            phi[k] = phi[k].max(p[k] + OVERSHOOT_SHARE * slack);
        }
    }
    let inside = |c: &Vec2| (0..2).all(|k| c[k] >= plo[k] && c[k] <= phi[k]);
    // A segment whose Bézier points are inside is inside (convex hull property); only the
    // others need the exact extremes of the curve.
    let p = curve.degree();
    let all_inside = curve
        .segments()
        .iter()
        .all(|s| s.bezier[..=p].iter().all(inside));
    if !all_inside {
        let (lo, hi) = curve.bounding_box();
        if !(inside(&lo) && inside(&hi)) {
            return false;
        }
    }
    // The polyline's bends: the turn at a point times the shorter neighbouring chord / 8.
    let point_bends = q.windows(3).map(|w| {
        let d1 = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
        let d2 = [w[2][0] - w[1][0], w[2][1] - w[1][1]];
        let turn = (d1[0] * d2[1] - d1[1] * d2[0]).atan2(d1[0] * d2[0] + d1[1] * d2[1]);
        turn * d1[0].hypot(d1[1]).min(d2[0].hypot(d2[1])) / 8.0
    });
    bend_reversals(bends, slack) <= bend_reversals(point_bends, slack)
}

/// How often a sequence of signed bends changes direction, bends within ±`slack` ignored.
pub(super) fn bend_reversals(bends: impl IntoIterator<Item = f64>, slack: f64) -> usize {
    let mut last = 0.0f64;
    let mut reversals = 0;
    for b in bends {
        if b.abs() <= slack {
            continue;
        }
        if last != 0.0 && b.signum() != last.signum() {
            reversals += 1;
        }
        last = b;
    }
    reversals
}

/// Overshoots and wiggles smaller than this fraction of the points' bounding-box diagonal
/// are too small to matter (0.5 mm on a 1 m section), whatever tolerance the fit has.
pub(super) const FAIRNESS_SLACK_RELATIVE: f64 = 5e-4;

/// A curve fitted within the default tolerance to a flat bottom may dip below it by about
/// as much as its points' errors: twice the slack lets that pass, and a bulge past a wall
/// side or a hook at a deck edge (centimetres on a ship) still fails.
const OVERSHOOT_SHARE: f64 = 2.0;

/// How small a bend counts as none; a curve may pass the points' bounding box by
/// [`OVERSHOOT_SHARE`] times as much.
pub(super) fn overshoot_slack(q: &[Vec2]) -> f64 {
    FAIRNESS_SLACK_RELATIVE * bbox_diagonal(q)
}

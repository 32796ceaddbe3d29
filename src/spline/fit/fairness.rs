//! Fairness of a fitted curve: the checks that tell a fair curve through (or near) the
//! points from one that loops, hooks, bulges, rings or wiggles between them.

use crate::spline::curve::{BSpline, Vec2};
use crate::spline::gauss;

use super::bbox_diagonal;

/// Between consecutive points, a sound curve stays within this fraction of their distance
/// from the straight line joining them. (A quarter circle sampled only at its ends bulges
/// 0.21 of its chord.) A curve that goes further loops or overshoots: its parameters do not
/// suit the knots.
const MAX_BULGE: f64 = 0.25;

/// Between consecutive points, a sound curve is at most this many times longer than their
/// chord. (A quarter circle sampled only at its ends is 1.11 times its chord.) A longer one
/// loops, often at a weakly held end of an unclamped curve.
const MAX_ARC_PER_CHORD: f64 = 1.2;

/// The fairness check of one run of points. What depends on the points alone (their box
/// with its margin, the reversals of their polyline) is worked out once: the fit checks
/// every curve it tries, at every reparameterization step, against the same points.
pub(super) struct Fairness {
    /// How small a bend counts as none.
    slack: f64,
    /// The points' bounding box, widened by [`OVERSHOOT_SHARE`] times the slack.
    lo: Vec2,
    hi: Vec2,
    /// How often the points' polyline turns back, bends within the slack ignored.
    point_reversals: usize,
}

impl Fairness {
    /// The check against the points `q`, with a slack of [`FAIRNESS_SLACK_RELATIVE`] of
    /// their bounding-box diagonal.
    pub(super) fn of(q: &[Vec2]) -> Self {
        let slack = FAIRNESS_SLACK_RELATIVE * bbox_diagonal(q);
        let margin = OVERSHOOT_SHARE * slack;
        let (mut lo, mut hi) = (q[0], q[0]);
        for p in q {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k] - margin);
                hi[k] = hi[k].max(p[k] + margin);
            }
        }
        // The polyline's bends: the turn at a point times the shorter neighbouring chord / 8.
        let mut reversals = Reversals::new(slack);
        for w in q.windows(3) {
            let d1 = [w[1][0] - w[0][0], w[1][1] - w[0][1]];
            let d2 = [w[2][0] - w[1][0], w[2][1] - w[1][1]];
            let turn = (d1[0] * d2[1] - d1[1] * d2[0]).atan2(d1[0] * d2[0] + d1[1] * d2[1]);
            reversals.add(turn * d1[0].hypot(d1[1]).min(d2[0].hypot(d2[1])) / 8.0);
        }
        Fairness {
            slack,
            lo,
            hi,
            point_reversals: reversals.count,
        }
    }

    /// True when the curve is fair between the points' parameters u, as a curve through or
    /// near them should be:
    /// - half-way between consecutive points it is within [`MAX_BULGE`] of its chord there,
    ///   its length is within [`MAX_ARC_PER_CHORD`] of the chord's, and it moves forward along
    ///   the chord all the way (no loops, no hooks);
    /// - it stays inside the points' bounding box, give or take [`OVERSHOOT_SHARE`] times the
    ///   slack (no ringing past a flat bottom or a wall side: an interpolant with uniform
    ///   knots rings where the curvature jumps, at a bilge's tangent points, and would dip
    ///   below the baseline or widen the beam);
    /// - it turns back and forth no more often than the points' polyline does, counting only
    ///   bends that stand out by more than the slack (no wiggles between sparse points).
    ///
    /// It uses the curve's own chords, C(u_j) to C(u_j+1): a least-squares curve passes near
    /// the points, not through them, and the chord of two close points can point anywhere
    /// within their errors.
    pub(super) fn accepts(&self, curve: &BSpline, u: &[f64]) -> bool {
        // Signed bends along the curve, each as the sagitta κ·h²/8 it makes over the chord h
        // of its interval: a bend smaller than the slack is noise, not a wiggle.
        let mut reversals = Reversals::new(self.slack);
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
                    reversals.add(curvature * len2 / 8.0);
                }
                speed
            });
            if !forward
                || arc * arc > MAX_ARC_PER_CHORD * MAX_ARC_PER_CHORD * len2
                || reversals.count > self.point_reversals
            {
                return false;
            }
        }
        let inside = |c: &Vec2| (0..2).all(|k| c[k] >= self.lo[k] && c[k] <= self.hi[k]);
        // A segment whose Bézier points are inside is inside (convex hull property); only the
        // others need the exact extremes of the curve.
        let p = curve.degree();
        let all_inside = curve
            .segments()
            .iter()
            .all(|s| s.bezier[..=p].iter().all(inside));
        if all_inside {
            return true;
        }
        let (lo, hi) = curve.bounding_box();
        inside(&lo) && inside(&hi)
    }
}

/// Counts how often a sequence of signed bends changes direction, bends within ±`slack`
/// ignored.
struct Reversals {
    slack: f64,
    /// The last bend that counted (0 before the first).
    last: f64,
    count: usize,
}

impl Reversals {
    fn new(slack: f64) -> Self {
        Reversals {
            slack,
            last: 0.0,
            count: 0,
        }
    }

    fn add(&mut self, bend: f64) {
        if bend.abs() <= self.slack {
            return;
        }
        if self.last != 0.0 && bend.signum() != self.last.signum() {
            self.count += 1;
        }
        self.last = bend;
    }
}

/// Overshoots and wiggles smaller than this fraction of the points' bounding-box diagonal
/// are too small to matter (0.5 mm on a 1 m section), whatever tolerance the fit has.
const FAIRNESS_SLACK_RELATIVE: f64 = 5e-4;

/// A curve fitted within the default tolerance to a flat bottom may dip below it by about
/// as much as its points' errors: twice the slack lets that pass, and a bulge past a wall
/// side or a hook at a deck edge (centimetres on a ship) still fails.
const OVERSHOOT_SHARE: f64 = 2.0;

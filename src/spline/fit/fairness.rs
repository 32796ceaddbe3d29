//! Fairness of a fitted curve: the checks that tell a fair curve through (or near) the
//! points from one that loops, hooks, bulges, rings, wiggles or crosses the centreline
//! between them, and where and how far it does.

use super::note::Defect;
use crate::geom::{BBox, Vec2, cross, dot, sub};
use crate::spline::curve::Cursor;
use crate::spline::curve::{BSpline, Segment};
use crate::spline::gauss;

/// Between consecutive points, a sound curve stays within this fraction of their distance
/// from the straight line joining them. (A quarter circle sampled only at its ends bulges
/// 0.21 of its chord.) A curve that goes further loops or overshoots: its parameters do not
/// suit the knots.
const MAX_BULGE: f64 = 0.25;

/// Between consecutive points, a sound curve is at most this many times longer than their
/// chord. (A quarter circle sampled only at its ends is 1.11 times its chord.) A longer one
/// loops, often at a weakly held end of an unclamped curve.
const MAX_ARC_PER_CHORD: f64 = 1.2;

/// Overshoots and wiggles smaller than this fraction of the section's bounding-box diagonal
/// are too small to matter (0.5 mm on a 1 m section), whatever tolerance the fit has.
const FAIRNESS_SLACK_RELATIVE: f64 = 5e-4;

/// A curve fitted within the default tolerance to a flat bottom may dip below it by about
/// as much as its points' errors: twice the slack (0.1 % of the section's size) lets that
/// pass, and a bulge past a wall side or a hook at a deck edge (centimetres on a ship) fails.
const OVERSHOOT_SHARE: f64 = 2.0;

/// How far below y = 0 a curve whose points are all on or off the centreline may reach:
/// round-off only, relative to the section's size.
const CENTRELINE_ROUND_OFF: f64 = 1e-12;

/// Gauss nodes per interval between points for the fairness check's length and turning.
const CHECK_NODES: usize = 4;

/// Where and how a curve fails the fairness check: between points `between.0` and
/// `between.1` of the run (indices into its points).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Fault {
    pub defect: Defect,
    pub between: (usize, usize),
}

/// The fairness check of one run of points. What depends on the points alone (their box
/// with its margin, the reversals of their polyline) is worked out once: the fit checks
/// every curve it tries, at every reparameterization step, against the same points.
pub(super) struct Fairness {
    /// The points' own bounding box.
    points: BBox,
    /// The box a sound curve stays in: the points' box widened by [`OVERSHOOT_SHARE`] times
    /// the slack, but never across the centreline where no point is across it.
    allowed: BBox,
    /// How often the points' polyline turns back.
    point_reversals: usize,
}

impl Fairness {
    /// The check against the points `q` of a run, with slacks relative to `size`, the
    /// section's bounding-box diagonal.
    pub(super) fn of(q: &[Vec2], size: f64) -> Self {
        let slack = FAIRNESS_SLACK_RELATIVE * size;
        let points = BBox::of(q.iter().copied()).unwrap_or(BBox {
            lo: [0.0; 2],
            hi: [0.0; 2],
        });
        let mut allowed = points.widened(OVERSHOOT_SHARE * slack);
        if points.lo[0] >= 0.0 {
            allowed.lo[0] = -CENTRELINE_ROUND_OFF * size;
        }
        // The polyline's turns at its points.
        let mut reversals = Reversals::default();
        for w in q.windows(3) {
            let d1 = sub(w[1], w[0]);
            let d2 = sub(w[2], w[1]);
            reversals.add(cross(d1, d2).atan2(dot(d1, d2)));
        }
        Fairness {
            points,
            allowed,
            point_reversals: reversals.finish(),
        }
    }

    /// Checks that the curve is fair between the points' parameters u, as a curve through or
    /// near them should be:
    /// - half-way between consecutive points it is within [`MAX_BULGE`] of its chord there,
    ///   its length is within [`MAX_ARC_PER_CHORD`] of the chord's, and it moves forward along
    ///   the chord all the way (no loops, no hooks);
    /// - it stays inside the points' bounding box, give or take [`OVERSHOOT_SHARE`] times the
    ///   slack, and never crosses the centreline where the points do not (no ringing past a
    ///   flat bottom or a wall side, which would dip below the baseline or widen the beam);
    /// - it turns back and forth no more often than the points' polyline does, counting only
    ///   bends of [`MIN_TURN`] or more (no wiggles between sparse points).
    ///
    /// It uses the curve's own chords, C(u_j) to C(u_j+1): a least-squares curve passes near
    /// the points, not through them, and the chord of two close points can point anywhere
    /// within their errors. The first fault found is returned.
    pub(super) fn check(&self, curve: &BSpline, u: &[f64]) -> Result<(), Fault> {
        self.check_with(curve, u, |at, j| at.point(u[j]))
    }

    /// [`Fairness::check`] with the curve's points at u already known: `points[j]` is C(u_j),
    /// bit for bit as [`Cursor::point`] evaluates it.
    pub(super) fn check_at(
        &self,
        curve: &BSpline,
        u: &[f64],
        points: &[Vec2],
    ) -> Result<(), Fault> {
        self.check_with(curve, u, |_, j| points[j])
    }

    /// [`Fairness::check`] with C(u_j) from `point`.
    fn check_with(
        &self,
        curve: &BSpline,
        u: &[f64],
        mut point: impl FnMut(&mut Cursor<'_>, usize) -> Vec2,
    ) -> Result<(), Fault> {
        // The curve's turning, ∫κ ds, by Gauss–Legendre over each interval.
        let mut reversals = Reversals::default();
        let (nodes, weights) = gauss::rule(CHECK_NODES);
        // As arrays, the loop over the nodes unrolls.
        let rule = "the rule has as many nodes as asked for";
        let (nodes, weights): (&[f64; CHECK_NODES], &[f64; CHECK_NODES]) = (
            nodes.try_into().expect(rule),
            weights.try_into().expect(rule),
        );
        // Consecutive evaluations are close: mostly in the segment of the one before.
        let mut at = Cursor::new(curve);
        let mut b = point(&mut at, 0);
        for (j, uw) in u.windows(2).enumerate() {
            let between = (j, j + 1);
            let fault = |defect| Err(Fault { defect, between });
            let a = b;
            b = point(&mut at, j + 1);
            let d = sub(b, a);
            let len2 = dot(d, d);
            if len2 == 0.0 {
                continue;
            }
            let (lo, hi) = (uw[0].min(uw[1]), uw[0].max(uw[1]));
            let half = 0.5 * (hi - lo);
            // The derivatives at the Gauss nodes and the midpoint's point, evaluated in
            // increasing parameter (the nodes increase, symmetric about the midpoint) so that
            // the cursor only moves forward, not back and forth across a knot. The tests below
            // keep their order.
            let mut ders = [[[0.0; 2]; 2]; CHECK_NODES];
            let mut node = |at: &mut Cursor<'_>, k: usize| {
                let [_, d1, d2] = at.derivs(lo + half * (nodes[k] + 1.0));
                ders[k] = [d1, d2];
            };
            for k in 0..CHECK_NODES / 2 {
                node(&mut at, k);
            }
            let c = at.point(0.5 * (uw[0] + uw[1]));
            for k in CHECK_NODES / 2..CHECK_NODES {
                node(&mut at, k);
            }
            let r = sub(c, a);
            let s = (dot(r, d) / len2).clamp(0.0, 1.0);
            let off = [r[0] - s * d[0], r[1] - s * d[1]];
            if dot(off, off) > MAX_BULGE * MAX_BULGE * len2 {
                return fault(Defect::Bulge);
            }
            // A rough length is enough to tell a loop from a fair arc. On the way, the curve
            // must keep moving forward along the chord: a tangent turned against it is a hook.
            let sign = if uw[1] >= uw[0] { 1.0 } else { -1.0 };
            let mut arc = 0.0;
            for (&[d1, d2], w) in ders.iter().zip(weights) {
                if !(sign * dot(d1, d) > 0.0) {
                    return fault(Defect::Hook);
                }
                let speed2 = dot(d1, d1);
                let speed = speed2.sqrt();
                arc += w * half * speed;
                if speed > 0.0 {
                    // κ ds = (C′ × C″)/|C′|² du.
                    reversals.add(sign * w * half * cross(d1, d2) / speed2);
                }
            }
            if arc * arc > MAX_ARC_PER_CHORD * MAX_ARC_PER_CHORD * len2 {
                return fault(Defect::Loop);
            }
            if reversals.count > self.point_reversals {
                return fault(Defect::Wiggle);
            }
        }
        if reversals.finish() > self.point_reversals {
            let last = u.len() - 1;
            return Err(Fault {
                defect: Defect::Wiggle,
                between: (last - 1, last),
            });
        }
        // A segment whose Bézier points are inside is inside (convex hull property); only the
        // others need the exact extremes of the curve.
        let p = curve.degree();
        let all_inside = curve
            .segments()
            .iter()
            .all(|s| s.bezier[..=p].iter().all(|&c| self.allowed.contains(c)));
        if all_inside {
            return Ok(());
        }
        let mut worst: Option<(f64, f64, Defect)> = None;
        curve.extrema(|t, c| {
            let (lo, hi) = (self.allowed.lo, self.allowed.hi);
            let found = [
                (lo[1] - c[1], Defect::Below(self.points.lo[1] - c[1])),
                (c[1] - hi[1], Defect::Above(c[1] - self.points.hi[1])),
                (c[0] - hi[0], Defect::Outboard(c[0] - self.points.hi[0])),
                (
                    lo[0] - c[0],
                    if c[0] < 0.0 && self.points.lo[0] >= 0.0 {
                        Defect::CrossesCentreline(-c[0])
                    } else {
                        Defect::Inboard(self.points.lo[0] - c[0])
                    },
                ),
            ];
            for (excess, defect) in found {
                if excess > 0.0 && worst.is_none_or(|(e, _, _)| excess > e) {
                    worst = Some((excess, t, defect));
                }
            }
        });
        match worst {
            None => Ok(()),
            Some((_, t, defect)) => {
                let j = u
                    .windows(2)
                    .position(|w| t <= w[1].max(w[0]))
                    .unwrap_or(u.len() - 2);
                Err(Fault {
                    defect,
                    between: (j, j + 1),
                })
            }
        }
    }
}

/// Gauss nodes per segment for the curvature variation: its integrand is rational, and a
/// few digits are all a comparison of curves needs.
const VARIATION_NODES: usize = 6;

/// The curvature variation V = ∫ (dκ/ds)² ds of a curve (0 on a line and a circle), with
/// every jump Δκ of the curvature between segments counted as Δκ² / ℓ, ℓ the mean length of
/// the two segments: the fairness measure that tells which of two curves through the same
/// points is the fairer.
pub(super) fn curvature_variation(curve: &BSpline) -> f64 {
    curvature_variation_until(curve, |_| false)
}

/// The curvature variation, summed segment by segment until `enough(sum)` holds: every term
/// is positive, so a sum past a threshold answers "is it below?" without the rest.
pub(super) fn curvature_variation_until(curve: &BSpline, enough: impl Fn(f64) -> bool) -> f64 {
    let p = curve.degree();
    let (x, w) = gauss::rule(VARIATION_NODES);
    let curvature = |seg: &Segment, t: f64| {
        let [d1, d2, _] = seg.derivs3_local(p, t);
        cross(d1, d2) / dot(d1, d1).powf(1.5)
    };
    let mut total = 0.0;
    // The segment before and its length; its end curvature is taken only where a segment
    // follows, and the sum goes on.
    let mut previous: Option<(&Segment, f64)> = None;
    for seg in curve.segments() {
        let mut length = 0.0;
        for (xi, wi) in x.iter().zip(w) {
            let t = 0.5 * (xi + 1.0);
            let [d1, d2, d3] = seg.derivs3_local(p, t);
            let speed2 = dot(d1, d1);
            if !(speed2 > 0.0) {
                continue;
            }
            let speed = speed2.sqrt();
            // dκ/dt of κ = (C′ × C″) / |C′|³.
            let c12 = cross(d1, d2);
            let dk = (cross(d1, d3) * speed2 - 3.0 * c12 * dot(d1, d2)) / (speed2 * speed2 * speed);
            total += 0.5 * wi * dk * dk / speed;
            length += 0.5 * wi * speed;
        }
        if let Some((before, before_length)) = previous {
            let jump = curvature(seg, 0.0) - curvature(before, 1.0);
            let mean = 0.5 * (before_length + length);
            if mean > 0.0 {
                total += jump * jump / mean;
            }
        }
        previous = Some((seg, length));
        if enough(total) {
            break;
        }
    }
    total
}

/// The smallest turn, in radians (half a degree), of a run of one-signed bending that counts
/// as a bend: less is noise, or a slight straightening of a nearly straight run.
const MIN_TURN: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// Counts how often a line bends back: its turning is summed over runs of one sign, and a
/// run that turns by less than [`MIN_TURN`] in all does not count (it merges into its
/// neighbours). `count` holds the reversals between the runs closed so far.
#[derive(Default)]
struct Reversals {
    /// The turning of the run in progress.
    run: f64,
    /// The sign of the last run that counted (0 before the first).
    last: f64,
    count: usize,
}

impl Reversals {
    fn add(&mut self, turn: f64) {
        if turn == 0.0 || turn.is_nan() {
            return;
        }
        // Both are non-zero and not NaN (nor is a sum of turns of one sign): `< 0.0` tells
        // their signs apart as `signum` does, without its NaN case.
        if self.run != 0.0 && (turn < 0.0) != (self.run < 0.0) {
            self.close();
        }
        self.run += turn;
    }

    fn close(&mut self) {
        if self.run.abs() >= MIN_TURN {
            if self.last != 0.0 && self.run.signum() != self.last {
                self.count += 1;
            }
            self.last = self.run.signum();
        }
        self.run = 0.0;
    }

    /// The reversals, the run in progress closed.
    fn finish(&mut self) -> usize {
        self.close();
        self.count
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dip_below_a_flat_bottom_is_found_and_located() {
        // A cubic through (0,0) .. (3,1) that sags below z = 0 between its first two points.
        let curve = BSpline::new(
            3,
            BSpline::clamped_knots(4, 3),
            vec![[0.0, 0.0], [1.0, -0.6], [2.0, 0.0], [3.0, 1.0]],
        )
        .unwrap();
        let q = [[0.0, 0.0], [1.5, 0.0], [3.0, 1.0]];
        let u = [0.0, 0.5, 1.0];
        let fault = Fairness::of(&q, 3.2).check(&curve, &u).unwrap_err();
        match fault.defect {
            Defect::Below(d) => assert!(d > 0.1 && d < 0.4, "dip {d}"),
            other => panic!("expected a dip, got {other:?}"),
        }
        assert_eq!(fault.between, (0, 1));
    }

    #[test]
    fn crossing_the_centreline_is_a_fault() {
        let curve = BSpline::new(
            2,
            BSpline::clamped_knots(3, 2),
            vec![[0.0, 0.0], [-0.01, 1.0], [1.0, 2.0]],
        )
        .unwrap();
        let q = [[0.0, 0.0], [1.0, 2.0]];
        let fault = Fairness::of(&q, 2.3)
            .check(&curve, &[0.0, 1.0])
            .unwrap_err();
        assert!(
            matches!(fault.defect, Defect::CrossesCentreline(d) if d > 0.0),
            "{fault:?}"
        );
    }
}

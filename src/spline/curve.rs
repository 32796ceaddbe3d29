//! Planar B-spline curves in (y, z), with exact integrals and the queries the hull modules need.
//!
//! A [`BSpline`] keeps its knots and control points, and also its Bézier segments (one per
//! non-empty knot span of the domain). Evaluation, integrals and root finding run on the
//! segments, which makes them span-local, allocation-free and exact for polynomials.

use super::SplineError;
use super::basis::{self, MAX_DEGREE};
use super::gauss;
use super::roots::{Poly, isolate};

/// A point or vector in the (y, z) plane.
pub type Vec2 = [f64; 2];

const M: usize = MAX_DEGREE + 1;

/// One polynomial piece of a curve, in the local parameter t ∈ [0, 1] over [u0, u1].
#[derive(Debug, Clone, Copy)]
pub struct Segment {
    /// Start of the knot span.
    pub u0: f64,
    /// End of the knot span.
    pub u1: f64,
    /// Bézier control points (p + 1 of them are used).
    pub bezier: [Vec2; M],
    /// Power-basis coefficients a_k of C(t) = Σ a_k t^k, for fast evaluation.
    power: [Vec2; M],
    /// Power-basis coefficients of C'(t): entry k − 1 holds k·a_k.
    hodograph: [Vec2; M],
}

impl Segment {
    fn new(u0: f64, u1: f64, bezier: [Vec2; M], p: usize) -> Segment {
        by_degree!(p, Segment::from_bezier(u0, u1, bezier))
    }

    /// Segment::new for degree P.
    #[inline(always)]
    fn from_bezier<const P: usize>(u0: f64, u1: f64, bezier: [Vec2; M]) -> Segment {
        let mut power = [[0.0; 2]; M];
        for (k, pk) in power.iter_mut().enumerate().take(P + 1) {
            // a_k = C(p,k) Σ_{i≤k} (−1)^{k−i} C(k,i) b_i; the bound on i is a condition, so that
            // the trip count is constant and both loops unroll.
            let mut acc = [0.0; 2];
            for (i, b) in bezier.iter().enumerate().take(P + 1) {
                if i <= k {
                    let sign = if (k - i) % 2 == 0 { 1.0 } else { -1.0 };
                    let c = sign * binomial(k, i);
                    acc[0] += c * b[0];
                    acc[1] += c * b[1];
                }
            }
            let c = binomial(P, k);
            *pk = [c * acc[0], c * acc[1]];
        }
        let mut hodograph = [[0.0; 2]; M];
        for k in 1..=P {
            hodograph[k - 1] = [k as f64 * power[k][0], k as f64 * power[k][1]];
        }
        Segment {
            u0,
            u1,
            bezier,
            power,
            hodograph,
        }
    }

    /// The point and its first two derivatives with respect to the local t.
    #[inline]
    pub fn derivs_local(&self, p: usize, t: f64) -> [Vec2; 3] {
        by_degree!(p, Segment::derivs_n(self, t))
    }

    #[inline(always)]
    fn derivs_n<const P: usize>(&self, t: f64) -> [Vec2; 3] {
        let a = &self.power;
        let mut c = a[P];
        let mut d1 = [0.0; 2];
        let mut d2 = [0.0; 2];
        for k in (0..P).rev() {
            for i in 0..2 {
                d2[i] = d2[i] * t + 2.0 * d1[i];
                d1[i] = d1[i] * t + c[i];
                c[i] = c[i] * t + a[k][i];
            }
        }
        [c, d1, d2]
    }

    /// The first three derivatives with respect to the local t.
    pub fn derivs3_local(&self, p: usize, t: f64) -> [Vec2; 3] {
        by_degree!(p, Segment::derivs3_n(self, t))
    }

    /// derivs3_local for degree P: with constant exponents, powi becomes the same squarings
    /// inline instead of a library call.
    #[inline(always)]
    fn derivs3_n<const P: usize>(&self, t: f64) -> [Vec2; 3] {
        let mut d = [[0.0; 2]; 3];
        // k = 1..=P, with a plain range so that the loop unrolls.
        for (k, ak) in self.power.iter().enumerate().take(P + 1) {
            if k == 0 {
                continue;
            }
            let kf = k as f64;
            for i in 0..2 {
                d[0][i] += kf * ak[i] * t.powi(k as i32 - 1);
                if k >= 2 {
                    d[1][i] += kf * (kf - 1.0) * ak[i] * t.powi(k as i32 - 2);
                }
                if k >= 3 {
                    d[2][i] += kf * (kf - 1.0) * (kf - 2.0) * ak[i] * t.powi(k as i32 - 3);
                }
            }
        }
        d
    }

    /// The point at local t.
    #[inline]
    pub fn point_local(&self, p: usize, t: f64) -> Vec2 {
        by_degree!(p, Segment::point_n(self, t))
    }

    #[inline(always)]
    fn point_n<const P: usize>(&self, t: f64) -> Vec2 {
        let a = &self.power;
        let mut c = a[P];
        for k in (0..P).rev() {
            c[0] = c[0] * t + a[k][0];
            c[1] = c[1] * t + a[k][1];
        }
        c
    }

    /// The first derivative with respect to the local t.
    #[inline]
    pub fn tangent_local(&self, p: usize, t: f64) -> Vec2 {
        by_degree!(p, Segment::tangent_n(self, t))
    }

    #[inline(always)]
    fn tangent_n<const P: usize>(&self, t: f64) -> Vec2 {
        // The hodograph's power coefficients k·a_k are stored at index k − 1.
        let h = &self.hodograph;
        let mut d = h[P - 1];
        for k in (0..P - 1).rev() {
            d[0] = d[0] * t + h[k][0];
            d[1] = d[1] * t + h[k][1];
        }
        d
    }

    /// Speed ‖dC/dt‖ at local t.
    #[inline]
    pub fn speed_local(&self, p: usize, t: f64) -> f64 {
        let d = self.tangent_local(p, t);
        (d[0] * d[0] + d[1] * d[1]).sqrt()
    }

    /// Arc length over local [t0, t1], adaptive Gauss–Legendre to `abs_tol`.
    pub fn length_between(&self, p: usize, t0: f64, t1: f64, abs_tol: f64) -> f64 {
        by_degree!(p, Segment::length_n(self, t0, t1, abs_tol))
    }

    /// length_between for degree P: one dispatch on the degree for all the nodes of all the
    /// pieces, and the speed inline.
    #[inline(always)]
    fn length_n<const P: usize>(&self, t0: f64, t1: f64, abs_tol: f64) -> f64 {
        gauss::integrate_adaptive(t0, t1, abs_tol, 12, &mut |t| {
            let d = self.tangent_n::<P>(t);
            (d[0] * d[0] + d[1] * d[1]).sqrt()
        })
    }

    /// ∫ y dz over local [t0, t1] (exact: the integrand has degree 2p − 1).
    pub fn area_between(&self, p: usize, t0: f64, t1: f64) -> f64 {
        let nodes = gauss::nodes_for_degree(2 * p);
        by_degree!(p, Segment::area_n(self, nodes, t0, t1))
    }

    /// area_between for degree P on `nodes` nodes: one dispatch on the degree for all of them.
    #[inline(always)]
    fn area_n<const P: usize>(&self, nodes: usize, t0: f64, t1: f64) -> f64 {
        gauss::integrate(nodes, t0, t1, |t| {
            let c = self.point_n::<P>(t);
            c[0] * self.tangent_n::<P>(t)[1]
        })
    }

    /// ∫ y z dz over local [t0, t1] (exact: degree 3p − 1). It is the first moment of the
    /// section area about the baseline.
    pub fn moment_z_between(&self, p: usize, t0: f64, t1: f64) -> f64 {
        gauss::integrate(gauss::nodes_for_degree(3 * p), t0, t1, |t| {
            let c = self.point_local(p, t);
            c[0] * c[1] * self.tangent_local(p, t)[1]
        })
    }

    /// Every local t in [0, 1] where coordinate `axis` (0 = y, 1 = z) equals `level`, ascending.
    /// Roots are isolated by Bézier subdivision (variation diminishing) and polished by
    /// safeguarded Newton, so none is missed and none is reported twice.
    pub fn roots(&self, p: usize, axis: usize, level: f64, out: &mut Vec<f64>) {
        let mut coef = [0.0; M];
        for (c, b) in coef.iter_mut().zip(&self.bezier).take(p + 1) {
            *c = b[axis] - level;
        }
        let scale = coef[..=p]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(level.abs());
        let tol = 1e-14 * scale.max(f64::MIN_POSITIVE);
        let start = out.len();
        let poly = Poly {
            value: |t: f64| self.point_local(p, t)[axis] - level,
            slope: |t: f64| self.tangent_local(p, t)[axis],
        };
        isolate(&poly, p, coef, (0.0, 1.0), tol, 0, out);
        out[start..].sort_by(f64::total_cmp);
        dedup_close(out, start, 1e-12);
    }
}

fn dedup_close(out: &mut Vec<f64>, start: usize, eps: f64) {
    let mut w = start;
    for r in start..out.len() {
        if w > start && (out[r] - out[w - 1]).abs() <= eps {
            continue;
        }
        out[w] = out[r];
        w += 1;
    }
    out.truncate(w);
}

/// Binomial coefficients C(n, k) for n ≤ MAX_DEGREE (Pascal's triangle at compile time).
const BINOMIAL: [[f64; M]; M] = {
    let mut t = [[0.0; M]; M];
    let mut n = 0;
    while n < M {
        t[n][0] = 1.0;
        let mut k = 1;
        while k <= n {
            t[n][k] = t[n - 1][k - 1] + if k < n { t[n - 1][k] } else { 0.0 };
            k += 1;
        }
        n += 1;
    }
    t
};

#[inline]
fn binomial(n: usize, k: usize) -> f64 {
    BINOMIAL[n][k]
}

/// A non-rational B-spline curve of degree p with n + 1 control points in the (y, z) plane.
/// Its domain is [U_p, U_{n+1}].
#[derive(Debug, Clone)]
pub struct BSpline {
    degree: usize,
    knots: Vec<f64>,
    control: Vec<Vec2>,
    segments: Vec<Segment>,
}

impl PartialEq for BSpline {
    fn eq(&self, other: &Self) -> bool {
        self.degree == other.degree && self.knots == other.knots && self.control == other.control
    }
}

impl BSpline {
    /// A curve from its parts. The knot vector must have n + p + 2 non-decreasing finite
    /// entries, the domain must not be empty, and 1 ≤ p ≤ 7 with p < number of control points.
    pub fn new(degree: usize, knots: Vec<f64>, control: Vec<Vec2>) -> Result<BSpline, SplineError> {
        if degree == 0 || degree > MAX_DEGREE {
            return Err(SplineError::Degree { degree });
        }
        if control.len() < degree + 1 {
            return Err(SplineError::TooFewControlPoints {
                count: control.len(),
                degree,
            });
        }
        if knots.len() != control.len() + degree + 1 {
            return Err(SplineError::KnotCount {
                expected: control.len() + degree + 1,
                found: knots.len(),
            });
        }
        // Knots in order (NaN is in order with nothing) between finite ends are all finite:
        // one pass then checks both, and only a bad knot vector is looked at again to tell
        // which error it is (a non-finite value before a decrease).
        let ends_finite = knots[0].is_finite() && knots[knots.len() - 1].is_finite();
        let valid_knots = ends_finite && knots.windows(2).all(|w| w[0] <= w[1]);
        if (!valid_knots && knots.iter().any(|k| !k.is_finite()))
            || control.iter().flatten().any(|c| !c.is_finite())
        {
            return Err(SplineError::NonFinite);
        }
        if !valid_knots && knots.windows(2).any(|w| w[1] < w[0]) {
            return Err(SplineError::KnotsDecrease);
        }
        let n = control.len() - 1;
        if knots[n + 1] <= knots[degree] {
            return Err(SplineError::EmptyDomain);
        }
        let mut curve = BSpline {
            degree,
            knots,
            control,
            segments: Vec::new(),
        };
        curve.segments = curve.extract_segments();
        Ok(curve)
    }

    /// The unclamped uniform knot vector U_i = (i − p)/(n − p + 1), whose domain is [0, 1].
    pub fn uniform_knots(count: usize, degree: usize) -> Vec<f64> {
        let spans = (count - degree) as f64;
        (0..count + degree + 1)
            .map(|i| (i as f64 - degree as f64) / spans)
            .collect()
    }

    /// The open uniform (clamped) knot vector on [0, 1].
    pub fn clamped_knots(count: usize, degree: usize) -> Vec<f64> {
        let spans = count - degree;
        let mut k = vec![0.0; degree + 1];
        k.extend((1..spans).map(|j| j as f64 / spans as f64));
        k.extend(std::iter::repeat_n(1.0, degree + 1));
        k
    }

    /// Degree p.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The knot vector (n + p + 2 entries).
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The control points P_0..P_n.
    pub fn control(&self) -> &[Vec2] {
        &self.control
    }

    /// The Bézier segments, one per non-empty knot span of the domain, in order.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The parameter domain [U_p, U_{n+1}].
    pub fn domain(&self) -> (f64, f64) {
        let n = self.control.len() - 1;
        (self.knots[self.degree], self.knots[n + 1])
    }

    /// The segment containing u (the last one for u at or past the end), and the local t.
    #[inline]
    pub fn locate(&self, u: f64) -> (usize, f64) {
        // The segments after the first that start at or before u (all of them for a NaN u).
        // Up to 17 segments (a typical section has fewer), a scan costs fewer instructions
        // than bisection; both find the same segment.
        let rest = &self.segments[1..];
        let starts_before = |s: &Segment| !(u < s.u0);
        let lo = if rest.len() <= 16 {
            rest.iter().take_while(|s| starts_before(s)).count()
        } else {
            rest.partition_point(starts_before)
        };
        let s = &self.segments[lo];
        (lo, (u - s.u0) / (s.u1 - s.u0))
    }

    /// C(u).
    pub fn point(&self, u: f64) -> Vec2 {
        by_degree!(self.degree, BSpline::point_n(self, u))
    }

    /// BSpline::point for degree P: one dispatch on the degree.
    #[inline(always)]
    fn point_n<const P: usize>(&self, u: f64) -> Vec2 {
        let (i, t) = self.locate(u);
        self.segments[i].point_n::<P>(t)
    }

    /// C(u), C'(u) and C''(u), derivatives with respect to u.
    pub fn derivs(&self, u: f64) -> [Vec2; 3] {
        by_degree!(self.degree, BSpline::derivs_n(self, u))
    }

    /// BSpline::derivs for degree P: one dispatch on the degree, for the closest-point and
    /// fairness loops that call it most.
    #[inline(always)]
    fn derivs_n<const P: usize>(&self, u: f64) -> [Vec2; 3] {
        let (i, t) = self.locate(u);
        let s = &self.segments[i];
        let [c, d1, d2] = s.derivs_n::<P>(t);
        let h = 1.0 / (s.u1 - s.u0);
        [c, [d1[0] * h, d1[1] * h], [d2[0] * h * h, d2[1] * h * h]]
    }

    /// C(u) by de Boor's algorithm on the knots and control points directly (the reference
    /// evaluator that the segment form is tested against).
    pub fn point_de_boor(&self, u: f64) -> Vec2 {
        let p = self.degree;
        let n = self.control.len() - 1;
        let span = basis::find_span(n, p, u, &self.knots);
        let b = basis::basis_funs(span, u, p, &self.knots);
        let mut c = [0.0; 2];
        for (br, cp) in b.iter().zip(&self.control[span - p..=span]) {
            c[0] += br * cp[0];
            c[1] += br * cp[1];
        }
        c
    }

    /// Curvature κ(u), signed: positive when the curve turns towards +left (counter-clockwise).
    pub fn curvature(&self, u: f64) -> f64 {
        let [_, d1, d2] = self.derivs(u);
        let cross = d1[0] * d2[1] - d1[1] * d2[0];
        let speed = d1[0].hypot(d1[1]);
        if speed == 0.0 {
            return 0.0;
        }
        cross / (speed * speed * speed)
    }

    /// ∫ y dz along the whole curve (exact to round-off).
    pub fn area(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| s.area_between(self.degree, 0.0, 1.0))
            .sum()
    }

    /// ∫ y z dz along the whole curve (exact to round-off).
    pub fn moment_z(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| s.moment_z_between(self.degree, 0.0, 1.0))
            .sum()
    }

    /// The length of the curve, to `accuracy` (absolute, in the curve's units).
    pub fn arc_length(&self, accuracy: f64) -> f64 {
        let per = accuracy / self.segments.len() as f64;
        self.segments
            .iter()
            .map(|s| s.length_between(self.degree, 0.0, 1.0, per))
            .sum()
    }

    /// The axis-aligned bounding box (min, max) of the curve itself (not of its control
    /// polygon): end points plus every interior extremum of y and z.
    pub fn bounding_box(&self) -> (Vec2, Vec2) {
        let first = self.point(self.domain().0);
        let mut lo = first;
        let mut hi = first;
        self.extrema(|_, c| {
            for a in 0..2 {
                lo[a] = lo[a].min(c[a]);
                hi[a] = hi[a].max(c[a]);
            }
        });
        (lo, hi)
    }

    /// Calls `visit(u, C(u))` at the domain's ends, at every segment end and at every
    /// interior extremum of y or z: the points where the curve reaches its bounding box.
    pub fn extrema(&self, mut visit: impl FnMut(f64, Vec2)) {
        let p = self.degree;
        let a = self.domain().0;
        visit(a, self.point(a));
        let mut roots = Vec::new();
        for s in &self.segments {
            visit(s.u1, s.point_local(p, 1.0));
            if p < 2 {
                continue;
            }
            // Extrema of a coordinate are roots of its derivative, itself a Bézier curve.
            let mut hodograph = [[0.0; 2]; M];
            for (i, h) in hodograph.iter_mut().enumerate().take(p) {
                let (b0, b1) = (s.bezier[i], s.bezier[i + 1]);
                *h = [p as f64 * (b1[0] - b0[0]), p as f64 * (b1[1] - b0[1])];
            }
            let d = Segment::new(s.u0, s.u1, hodograph, p - 1);
            for axis in 0..2 {
                roots.clear();
                d.roots(p - 1, axis, 0.0, &mut roots);
                for &t in &roots {
                    visit(s.u0 + t * (s.u1 - s.u0), s.point_local(p, t));
                }
            }
        }
    }

    /// The knots U_{span−P+1..=span+P} that de Boor's algorithm of degree P on knot span
    /// `span` reads.
    #[inline(always)]
    fn span_knots<const P: usize>(&self, span: usize) -> &[f64] {
        &self.knots[span + 1 - P..=span + P]
    }

    /// The control points of knot span `span`: level 0 of de Boor's algorithm of degree P
    /// there (a copy of constant length, inline instead of a call to memcpy).
    #[inline(always)]
    fn span_control<const P: usize>(&self, span: usize) -> [Vec2; M] {
        let mut d = [[0.0; 2]; M];
        d[..=P].copy_from_slice(&self.control[span - P..=span]);
        d
    }

    /// The polar form (blossom) of the polynomial piece on knot span `span`, evaluated at
    /// `args` (p values): de Boor's algorithm with a different parameter on each level.
    fn blossom(&self, span: usize, args: &[f64]) -> Vec2 {
        by_degree!(self.degree, BSpline::blossom_n(self, span, args))
    }

    /// BSpline::blossom for degree P.
    fn blossom_n<const P: usize>(&self, span: usize, args: &[f64]) -> Vec2 {
        let k = self.span_knots::<P>(span);
        let mut d = self.span_control::<P>(span);
        for (r, &t) in args.iter().enumerate().take(P) {
            de_boor_level::<P>(k, r + 1, t, &mut d);
        }
        d[P]
    }

    fn extract_segments(&self) -> Vec<Segment> {
        by_degree!(self.degree, BSpline::extract_segments_n(self))
    }

    /// BSpline::extract_segments for degree P.
    fn extract_segments_n<const P: usize>(&self) -> Vec<Segment> {
        let n = self.control.len() - 1;
        let mut out = Vec::with_capacity(n + 1 - P);
        // The weights of the levels at u1 of the span before, when it was not empty.
        let mut before: Option<[[f64; M]; M]> = None;
        for span in P..=n {
            let (u0, u1) = (self.knots[span], self.knots[span + 1]);
            if u1 <= u0 {
                before = None;
                continue;
            }
            let k = self.span_knots::<P>(span);
            // Bézier point i is the blossom at (u0^(p−i), u1^i): p − i levels of de Boor's
            // algorithm at u0, then i at u1. The levels at u0 are shared: from b_p down to b_0,
            // one more of them each time, and each point goes on from there at u1.
            let mut bez = [[0.0; 2]; M];
            // The levels at u1 blend with the same weights for every point: level r's are
            // alpha_u1[r].
            let mut alpha_u1 = [[0.0; M]; M];
            for (r, alpha) in alpha_u1.iter_mut().enumerate().take(P + 1).skip(1) {
                *alpha = de_boor_weights::<P>(k, r, u1);
            }
            // This span's u0 is the span before's u1, and its knots are those shifted by one:
            // its weight j at u0 is the same quotient of the same numbers as weight j + 1 there
            // at u1. Only the last weight of each level is new.
            let mut alpha_u0 = [[0.0; M]; M];
            for (r, alpha) in alpha_u0.iter_mut().enumerate().take(P + 1).skip(1) {
                *alpha = match &before {
                    Some(b) => {
                        let mut a = [0.0; M];
                        for j in 1..P {
                            if j >= r {
                                a[j] = b[r][j + 1];
                            }
                        }
                        a[P] = de_boor_weight::<P>(k, r, P, u0);
                        a
                    }
                    None => de_boor_weights::<P>(k, r, u0),
                };
            }
            let mut at_u0 = self.span_control::<P>(span);
            for i in (0..P + 1).rev() {
                // at_u0 holds level p − i.
                let from = P - i;
                if from > 0 {
                    de_boor_blend::<P>(from, &alpha_u0[from], &mut at_u0);
                }
                let mut d = at_u0;
                // Levels from + 1..=p, with a constant trip count so that the loops unroll.
                for (r, alpha) in alpha_u1.iter().enumerate().take(P + 1).skip(1) {
                    if r > from {
                        de_boor_blend::<P>(r, alpha, &mut d);
                    }
                }
                bez[i] = d[P];
            }
            out.push(Segment::from_bezier::<P>(u0, u1, bez));
            before = Some(alpha_u1);
        }
        out
    }

    /// The same curve over its domain with a clamped knot vector (end knots of multiplicity
    /// p + 1), computed exactly by knot insertion (blossoming). Interior knots are unchanged;
    /// the first and last control points become the curve's end points. This is the form that
    /// DXF SPLINE entities and most CAD programs expect.
    pub fn to_clamped(&self) -> BSpline {
        let p = self.degree;
        let n = self.control.len() - 1;
        let (a, b) = self.domain();
        let mut knots = vec![a; p + 1];
        knots.extend(self.knots[p + 1..=n].iter().copied());
        knots.extend(std::iter::repeat_n(b, p + 1));
        let count = knots.len() - p - 1;
        let mut control = Vec::with_capacity(count);
        for i in 0..count {
            let args: Vec<f64> = knots[i + 1..=i + p].to_vec();
            // Any non-empty old span inside [V_i, V_{i+p+1}] carries this piece of the curve.
            let mut span = p;
            for j in i..=i + p {
                if knots[j + 1] > knots[j] {
                    span = basis::find_span(n, p, 0.5 * (knots[j] + knots[j + 1]), &self.knots);
                    break;
                }
            }
            control.push(self.blossom(span, &args));
        }
        BSpline::new(p, knots, control).expect("clamping keeps a valid curve")
    }

    /// The same curve as a clamped B-spline of degree `p` (at least its own), exactly: where
    /// the degree rises, its Bézier segments are elevated and joined with knots of
    /// multiplicity `p`, so the curve is only C0 in its knots' representation (its shape and
    /// its smoothness are unchanged).
    pub fn elevated_to(&self, p: usize) -> BSpline {
        let own = self.degree;
        if p <= own {
            return self.to_clamped();
        }
        let segments = self.segments();
        let mut knots = vec![segments[0].u0; p + 1];
        let mut control = vec![segments[0].bezier[0]];
        for (k, seg) in segments.iter().enumerate() {
            let mut b = seg.bezier;
            for r in own..p {
                elevate_bezier(&mut b, r);
            }
            control.extend_from_slice(&b[1..=p]);
            let copies = if k + 1 == segments.len() { p + 1 } else { p };
            knots.extend(std::iter::repeat_n(seg.u1, copies));
        }
        BSpline::new(p, knots, control).expect("elevated Bézier segments form a valid curve")
    }
}

/// Level r of de Boor's algorithm of degree P at t, in place, on the knots `k` of a span
/// (U_{span−P+1..=span+P}, see BSpline::span_knots): `d` holds level r − 1 in its entries
/// r − 1 ..= P, and gets level r in r ..= P.
#[inline(always)]
fn de_boor_level<const P: usize>(k: &[f64], r: usize, t: f64, d: &mut [Vec2; M]) {
    de_boor_blend::<P>(r, &de_boor_weights::<P>(k, r, t), d);
}

/// The weights of level r of de_boor_level, in entries r ..= P.
#[inline(always)]
fn de_boor_weights<const P: usize>(k: &[f64], r: usize, t: f64) -> [f64; M] {
    let mut alpha = [0.0; M];
    // j = r..=P, with a constant trip count so that the loop unrolls.
    for (j, a) in alpha.iter_mut().enumerate().take(P + 1).skip(1) {
        if j >= r {
            *a = de_boor_weight::<P>(k, r, j, t);
        }
    }
    alpha
}

/// Weight j of de_boor_weights.
#[inline(always)]
fn de_boor_weight<const P: usize>(k: &[f64], r: usize, j: usize, t: f64) -> f64 {
    let lo = k[j - 1];
    let hi = k[P + j - r];
    if hi > lo { (t - lo) / (hi - lo) } else { 0.0 }
}

/// Level r of de_boor_level with its weights `alpha` given.
#[inline(always)]
fn de_boor_blend<const P: usize>(r: usize, alpha: &[f64; M], d: &mut [Vec2; M]) {
    // j = P down to r, with a constant trip count so that the loop unrolls.
    for j in (1..P + 1).rev() {
        if j < r {
            continue;
        }
        let a = alpha[j];
        d[j] = [
            (1.0 - a) * d[j - 1][0] + a * d[j][0],
            (1.0 - a) * d[j - 1][1] + a * d[j][1],
        ];
    }
}

/// The Bézier segment of degree r in `b[..=r]` one degree higher (exact), in place in
/// `b[..=r + 1]`.
pub(crate) fn elevate_bezier(b: &mut [Vec2], r: usize) {
    b[r + 1] = b[r];
    // From the end down, so that b[i − 1] is still the old point.
    for i in (1..=r).rev() {
        let a = i as f64 / (r + 1) as f64;
        b[i] = [
            a * b[i - 1][0] + (1.0 - a) * b[i][0],
            a * b[i - 1][1] + (1.0 - a) * b[i][1],
        ];
    }
}

/// Evaluates a curve at parameters that move little from one call to the next, as Newton's
/// iterates and a run's ordered points do: the segment last found is tried first, and only a
/// parameter outside it is searched for, from there. The results are those of
/// [`BSpline::point`] and [`BSpline::derivs`], bit for bit.
pub(crate) struct Cursor<'a> {
    curve: &'a BSpline,
    degree: usize,
    /// The segment last found, and its index.
    segment: &'a Segment,
    index: usize,
    /// The parameters that [`BSpline::locate`] puts in `segment`: from its start (−∞ for the
    /// first segment) to the next one's (+∞ for the last), excluded.
    from: f64,
    until: f64,
}

impl<'a> Cursor<'a> {
    /// A cursor on `curve`, at its first segment.
    pub(crate) fn new(curve: &'a BSpline) -> Self {
        Cursor::at(curve, 0)
    }

    fn at(curve: &'a BSpline, i: usize) -> Self {
        let segs = curve.segments();
        Cursor {
            curve,
            degree: curve.degree(),
            segment: &segs[i],
            index: i,
            from: if i == 0 {
                f64::NEG_INFINITY
            } else {
                segs[i].u0
            },
            until: segs.get(i + 1).map_or(f64::INFINITY, |s| s.u0),
        }
    }

    /// The segment containing u and the local t, as [`BSpline::locate`] finds them.
    #[inline(always)]
    fn locate(&mut self, u: f64) -> (&'a Segment, f64) {
        if !(self.from <= u && u < self.until) {
            *self = Cursor::at(self.curve, self.walk(u));
        }
        let s = self.segment;
        (s, (u - s.u0) / (s.u1 - s.u0))
    }

    /// The index of the segment that [`BSpline::locate`] finds for u, by a walk from the
    /// current one (u is mostly in the next or the one before): the last segment that does
    /// not start after u, or the first. A NaN goes to the last, as it does in the bisection.
    fn walk(&self, u: f64) -> usize {
        let segs = self.curve.segments();
        let mut i = self.index;
        while i + 1 < segs.len() && !(u < segs[i + 1].u0) {
            i += 1;
        }
        while i > 0 && u < segs[i].u0 {
            i -= 1;
        }
        i
    }

    /// C(u).
    #[inline]
    pub(crate) fn point(&mut self, u: f64) -> Vec2 {
        let (s, t) = self.locate(u);
        s.point_local(self.degree, t)
    }

    /// C(u), C'(u) and C''(u), derivatives with respect to u.
    #[inline(always)]
    pub(crate) fn derivs(&mut self, u: f64) -> [Vec2; 3] {
        let (s, t) = self.locate(u);
        let [c, d1, d2] = s.derivs_local(self.degree, t);
        let h = 1.0 / (s.u1 - s.u0);
        [c, [d1[0] * h, d1[1] * h], [d2[0] * h * h, d2[1] * h * h]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cursor_evaluates_as_the_curve_does_bit_for_bit() {
        let curve = BSpline::new(
            3,
            vec![0.0, 0.0, 0.0, 0.0, 0.2, 0.5, 0.5, 0.7, 1.0, 1.0, 1.0, 1.0],
            vec![
                [0.0, 0.0],
                [1.0, 0.3],
                [1.2, 1.0],
                [2.0, 1.1],
                [2.5, 0.4],
                [3.0, 2.0],
                [3.1, 2.5],
                [4.0, 3.0],
            ],
        )
        .unwrap();
        let mut cursor = Cursor::new(&curve);
        let us = [
            0.3, 0.1, 0.5, 0.499, 0.7, 1.0, 0.0, 0.2, 0.9, -0.1, 1.2, 0.65, 0.21,
        ];
        for u in us.into_iter().chain([f64::NAN, 0.4, f64::INFINITY, 0.1]) {
            let bits = |d: [Vec2; 3]| d.map(|v| v.map(f64::to_bits));
            assert_eq!(bits(cursor.derivs(u)), bits(curve.derivs(u)), "u = {u}");
            let point = cursor.point(u).map(f64::to_bits);
            assert_eq!(point, curve.point(u).map(f64::to_bits), "u = {u}");
            assert_eq!(point, bits(curve.derivs(u))[0], "u = {u}");
        }
    }

    fn sample_curve(p: usize, knots_clamped: bool) -> BSpline {
        let ctrl: Vec<Vec2> = (0..8)
            .map(|i| {
                let t = i as f64;
                [t.sin() * 3.0 + t, (0.7 * t).cos() * 2.0 + 0.5 * t]
            })
            .collect();
        let knots = if knots_clamped {
            BSpline::clamped_knots(ctrl.len(), p)
        } else {
            BSpline::uniform_knots(ctrl.len(), p)
        };
        BSpline::new(p, knots, ctrl).unwrap()
    }

    #[test]
    fn bad_knots_and_control_points_are_told_apart() {
        let ctrl = vec![[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]];
        let new = |knots: Vec<f64>, ctrl: Vec<Vec2>| BSpline::new(2, knots, ctrl).err();
        let inf = f64::INFINITY;
        assert_eq!(new(vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0], ctrl.clone()), None);
        for knots in [
            vec![0.0, 0.0, f64::NAN, 1.0, 1.0, 1.0],
            vec![0.0, 0.0, inf, 1.0, 1.0, 1.0],
            vec![-inf, 0.0, 0.0, 1.0, 1.0, 1.0],
            vec![0.0, 0.0, 0.0, 1.0, 1.0, inf],
            // A non-finite value is told before a decrease.
            vec![0.0, 0.5, 0.0, 1.0, f64::NAN, 1.0],
        ] {
            assert_eq!(new(knots, ctrl.clone()), Some(SplineError::NonFinite));
        }
        let knots = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let bad = vec![[0.0, 0.0], [1.0, f64::NAN], [2.0, 0.0]];
        assert_eq!(new(knots, bad), Some(SplineError::NonFinite));
        let decreasing = vec![0.0, 0.0, 0.6, 0.5, 1.0, 1.0];
        assert_eq!(new(decreasing, ctrl), Some(SplineError::KnotsDecrease));
    }

    #[test]
    fn segment_form_matches_de_boor() {
        for p in 1..=MAX_DEGREE.min(7) {
            for clamped in [false, true] {
                let c = sample_curve(p, clamped);
                let (a, b) = c.domain();
                for k in 0..=100 {
                    let u = a + (b - a) * k as f64 / 100.0;
                    let s = c.point(u);
                    let r = c.point_de_boor(u);
                    let err = (s[0] - r[0]).hypot(s[1] - r[1]);
                    assert!(
                        err < 1e-12,
                        "p = {p}, clamped = {clamped}, u = {u}: {s:?} vs {r:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let c = sample_curve(3, false);
        for k in 1..50 {
            let u = k as f64 / 50.0 + 0.001;
            let h = 1e-6;
            let [_, d1, d2] = c.derivs(u);
            let lo = c.point(u - h);
            let hi = c.point(u + h);
            let mid = c.point(u);
            for a in 0..2 {
                let fd1 = (hi[a] - lo[a]) / (2.0 * h);
                let fd2 = (hi[a] - 2.0 * mid[a] + lo[a]) / (h * h);
                assert!(
                    (d1[a] - fd1).abs() < 1e-6 * (1.0 + fd1.abs()),
                    "C' {d1:?} vs {fd1}"
                );
                assert!(
                    (d2[a] - fd2).abs() < 1e-2 * (1.0 + fd2.abs()),
                    "C'' {d2:?} vs {fd2}"
                );
            }
        }
    }

    #[test]
    fn clamping_keeps_the_curve() {
        for p in 1..=5 {
            let c = sample_curve(p, false);
            let k = c.to_clamped();
            let (a, b) = c.domain();
            assert_eq!(k.domain(), (a, b));
            let start = k.control()[0];
            let s = c.point(a);
            assert!((start[0] - s[0]).abs() < 1e-12 && (start[1] - s[1]).abs() < 1e-12);
            for i in 0..=60 {
                let u = a + (b - a) * i as f64 / 60.0;
                let (x, y) = (c.point(u), k.point_de_boor(u));
                assert!(
                    (x[0] - y[0]).hypot(x[1] - y[1]) < 1e-12,
                    "p = {p}, u = {u}: {x:?} vs {y:?}"
                );
            }
        }
    }

    #[test]
    fn area_of_a_straight_line_and_polynomial_closed_form() {
        // Straight line from (0,0) to (2,4): ∫ y dz = ∫_0^1 2t · 4 dt = 4.
        let line = BSpline::new(1, vec![0.0, 0.0, 1.0, 1.0], vec![[0.0, 0.0], [2.0, 4.0]]).unwrap();
        assert!((line.area() - 4.0).abs() < 1e-15, "area = {}", line.area());
        assert!((line.arc_length(1e-14) - 20f64.sqrt()).abs() < 1e-14);
        // A Bézier cubic: compare GL with the exact power-basis integral.
        let c = BSpline::new(
            3,
            BSpline::clamped_knots(4, 3),
            vec![[0.0, 0.0], [3.0, 0.5], [4.0, 2.0], [4.5, 5.0]],
        )
        .unwrap();
        let s = &c.segments()[0];
        let mut exact = 0.0;
        for i in 0..=3 {
            for k in 1..=3 {
                exact += s.power[i][0] * s.power[k][1] * k as f64 / (i + k) as f64;
            }
        }
        assert!((c.area() - exact).abs() < 1e-14, "{} vs {exact}", c.area());
    }

    #[test]
    fn roots_find_every_crossing() {
        // z oscillates: a wavy curve crossing z = 1 several times.
        let ctrl: Vec<Vec2> = (0..12)
            .map(|i| [i as f64, if i % 2 == 0 { 0.0 } else { 2.0 }])
            .collect();
        let c = BSpline::new(3, BSpline::clamped_knots(12, 3), ctrl).unwrap();
        let mut all = Vec::new();
        for s in c.segments() {
            let mut r = Vec::new();
            s.roots(3, 1, 1.0, &mut r);
            for t in r {
                let z = s.point_local(3, t)[1];
                assert!((z - 1.0).abs() < 1e-12, "z = {z}");
                all.push(s.u0 + t * (s.u1 - s.u0));
            }
        }
        all.sort_by(f64::total_cmp);
        all.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        // Dense sampling count of sign changes.
        let mut changes = 0;
        let mut prev = c.point(0.0)[1] - 1.0;
        for k in 1..20000 {
            // Offset samples: several roots sit exactly on knots.
            let v = c.point((k as f64 + 0.4321) / 20000.0)[1] - 1.0;
            if v * prev < 0.0 {
                changes += 1;
            }
            prev = v;
        }
        assert_eq!(all.len(), changes, "roots {all:?}");
    }

    #[test]
    fn bounding_box_contains_samples_and_is_tight() {
        let c = sample_curve(3, false);
        let (lo, hi) = c.bounding_box();
        let (mut slo, mut shi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for k in 0..=20000 {
            let p = c.point(k as f64 / 20000.0);
            for a in 0..2 {
                assert!(p[a] >= lo[a] - 1e-12 && p[a] <= hi[a] + 1e-12);
                slo[a] = slo[a].min(p[a]);
                shi[a] = shi[a].max(p[a]);
            }
        }
        for a in 0..2 {
            assert!((slo[a] - lo[a]).abs() < 1e-6 && (shi[a] - hi[a]).abs() < 1e-6);
        }
    }
}

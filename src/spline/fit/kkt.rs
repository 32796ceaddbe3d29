//! The least-squares system of the fit: the normal equations with the fairness penalty and
//! the end conditions (the end points, and the tangent directions at G1 joins), solved as one
//! KKT system.
//!
//! Without tangent conditions the two coordinates share one matrix and are solved together
//! (two right-hand sides). A tangent condition cross(C′(u_end), t) = 0 couples y and z, and
//! the system then holds both coordinates' control points.

use nalgebra::{Dyn, LU};

use crate::geom::Vec2;
use crate::spline::FitError;
use crate::spline::basis::{self, SpanBasis};
use crate::spline::curve::BSpline;
use crate::spline::gauss;

/// The fairness penalty of the least squares, weighted by μ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Penalty {
    /// μ Σ ‖P_{i−1} − 2P_i + P_{i+1}‖², the seed method's, for uniform knots.
    SecondDifferences,
    /// μ h̄³ ∫ ‖C″(u)‖² du, the exact bending energy, for knots of any spacing (h̄ the mean
    /// span; on uniform knots it is close to the second differences).
    BendingEnergy,
}

/// One least-squares problem: points, their parameters, the knots, the penalty and the end
/// tangents. The end points are always interpolated.
#[derive(Clone, Copy)]
pub(super) struct LeastSquares<'a> {
    pub q: &'a [Vec2],
    pub u: &'a [f64],
    pub degree: usize,
    pub knots: &'a [f64],
    pub count: usize,
    pub mu: f64,
    pub penalty: Penalty,
    /// Unit tangent directions at the start and the end, where the curve must leave or
    /// arrive along them.
    pub tangents: [Option<Vec2>; 2],
}

/// One constraint row: coefficients on P_{base+k}, k = 0..=p, times `weight[0]` on their y and
/// `weight[1]` on their z.
#[derive(Clone, Copy, Default)]
struct Row {
    base: usize,
    coeffs: SpanBasis,
    weight: [f64; 2],
    rhs: f64,
}

/// The most constraint rows: y and z at each end, and a tangent at each.
const MAX_ROWS: usize = 6;

/// The constraint rows of a system, without an allocation: one is assembled per solve.
#[derive(Default)]
struct Rows {
    all: [Row; MAX_ROWS],
    len: usize,
}

impl Rows {
    fn push(&mut self, row: Row) {
        self.all[self.len] = row;
        self.len += 1;
    }
}

impl std::ops::Deref for Rows {
    type Target = [Row];

    fn deref(&self) -> &[Row] {
        &self.all[..self.len]
    }
}

/// The smallest pivot of the KKT factorisation, relative to the largest, that is accepted.
pub(super) const MIN_PIVOT_RATIO: f64 = 1e-10;

/// Under this many control points, a system whose block M is singular is eliminated as a
/// whole; from it on, that O(n³) would cost more than the caller's extra smoothing.
const DENSE_BELOW: usize = 64;

/// The smoothing weights tried, in turn, where the system with the settings' μ is singular
/// (too few points in some span): a tiny penalty ties each unsupported control point to its
/// neighbours.
const RESCUE_SMOOTHING: [f64; 2] = [1e-9, 1e-5];

impl LeastSquares<'_> {
    fn n(&self) -> usize {
        self.count - 1
    }

    /// The end-point rows (y and z at the start, then at the end) and the tangent rows.
    fn rows(&self) -> Rows {
        let (p, n) = (self.degree, self.n());
        let ends = [self.knots[p], self.knots[n + 1]];
        let targets = [self.q[0], self.q[self.q.len() - 1]];
        let mut rows = Rows::default();
        for (&uc, target) in ends.iter().zip(targets) {
            let span = basis::find_span(n, p, uc, self.knots);
            let b = basis::basis_funs(span, uc, p, self.knots);
            for (axis, weight) in [[1.0, 0.0], [0.0, 1.0]].into_iter().enumerate() {
                rows.push(Row {
                    base: span - p,
                    coeffs: b,
                    weight,
                    rhs: target[axis],
                });
            }
        }
        for (&uc, t) in ends.iter().zip(self.tangents) {
            if let Some(t) = t {
                let span = basis::find_span(n, p, uc, self.knots);
                let d = basis::ders_basis_funs(span, uc, p, 1, self.knots)[1];
                rows.push(Row {
                    base: span - p,
                    coeffs: d,
                    weight: [t[1], -t[0]],
                    rhs: 0.0,
                });
            }
        }
        rows
    }

    /// Assembles the normal equations: calls `add(i, j, v)` for every contribution v to entry
    /// (i, j), i ≥ j, of the symmetric M = α AᵀA + β·penalty, and returns α AᵀQ, where
    /// α = 1/(1 + μ) and β = μ/(1 + μ). The minimiser is that of ‖AP − Q‖² + μ·penalty,
    /// but the system stays well conditioned for any μ up to infinity, where it becomes the
    /// fairest curve the end conditions allow (the straight line between the ends, without
    /// tangents): μ weighs the penalty against the points, not the system against itself.
    fn assemble(&self, mu: f64, mut add: impl FnMut(usize, usize, f64)) -> Vec<Vec2> {
        let (p, n) = (self.degree, self.n());
        let knots = self.knots;
        let mu = if mu.is_nan() { 0.0 } else { mu.max(0.0) };
        let alpha = 1.0 / (1.0 + mu);
        let beta = 1.0 / (1.0 + 1.0 / mu);
        let mut atq = vec![[0.0; 2]; self.count];
        if alpha > 0.0 {
            for (&uj, qj) in self.u.iter().zip(self.q) {
                let span = basis::find_span(n, p, uj, knots);
                let b = basis::basis_funs(span, uj, p, knots);
                let base = span - p;
                for r in 0..=p {
                    for c in 0..=r {
                        add(base + r, base + c, alpha * b[r] * b[c]);
                    }
                    atq[base + r][0] += alpha * b[r] * qj[0];
                    atq[base + r][1] += alpha * b[r] * qj[1];
                }
            }
        }
        if !(beta > 0.0) {
            return atq;
        }
        let mu = beta;
        let (a, b) = (knots[p], knots[n + 1]);
        let mean_span = (b - a) / (n + 1 - p) as f64;
        match self.penalty {
            Penalty::SecondDifferences => {
                const D: [f64; 3] = [1.0, -2.0, 1.0];
                for i in 1..n {
                    for (r, dr) in D.iter().enumerate() {
                        for (c, dc) in D.iter().enumerate().take(r + 1) {
                            add(i - 1 + r, i - 1 + c, mu * dr * dc);
                        }
                    }
                }
            }
            Penalty::BendingEnergy if p >= 2 => {
                let w = mu * mean_span.powi(3);
                let (x, gw) = gauss::rule(gauss::nodes_for_degree(2 * (p - 2)));
                for span in p..=n {
                    let (k0, k1) = (knots[span], knots[span + 1]);
                    if k1 <= k0 {
                        continue;
                    }
                    let half = 0.5 * (k1 - k0);
                    for (xi, wi) in x.iter().zip(gw) {
                        let uu = k0 + half * (xi + 1.0);
                        let d2 = basis::ders_basis_funs(span, uu, p, 2, knots)[2];
                        let base = span - p;
                        for r in 0..=p {
                            for c in 0..=r {
                                add(base + r, base + c, w * half * wi * d2[r] * d2[c]);
                            }
                        }
                    }
                }
            }
            Penalty::BendingEnergy => {}
        }
        atq
    }
}

/// Solves the KKT system [M, Cᵀ; C, 0][P; λ] = [AᵀQ; d]: by the banded Cholesky
/// factorisation of M and the small Schur complement of the constraints, which costs
/// O(n p²); where M alone is singular (a control point that only the end conditions
/// determine, as in an interpolant with tangents), by Gaussian elimination of the whole
/// system, for all but many control points.
fn solve_kkt(ls: &LeastSquares<'_>, mu: f64) -> Option<Vec<Vec2>> {
    solve_banded(ls, mu).or_else(|| {
        if ls.count < DENSE_BELOW {
            solve_dense(ls, mu)
        } else {
            None
        }
    })
}

/// The KKT system by Gaussian elimination with partial pivoting. The coordinates share one
/// matrix where no tangent couples them, and are solved apart where every tangent lies
/// along an axis (a flat of bottom or of side).
fn solve_dense(ls: &LeastSquares<'_>, mu: f64) -> Option<Vec<Vec2>> {
    let (p, count) = (ls.degree, ls.count);
    let mut m = Dense::zeros(count);
    let atq = ls.assemble(mu, |i, j, v| m.add_symmetric(i, j, v));
    let rows = ls.rows();
    let tangents: Vec<Vec2> = ls.tangents.iter().flatten().copied().collect();
    if tangents.is_empty() {
        // The y rows; each z row has the same coefficients.
        let ys: Vec<&Row> = rows.iter().step_by(2).collect();
        let kkt = m.bordered(&ys, p, |_| [1.0, 0.0], 1);
        let mut rhs = vec![0.0; kkt.n * 2];
        for (i, v) in atq.iter().enumerate() {
            rhs[2 * i] = v[0];
            rhs[2 * i + 1] = v[1];
        }
        for (r, pair) in rows.chunks(2).enumerate() {
            rhs[2 * (count + r)] = pair[0].rhs;
            rhs[2 * (count + r) + 1] = pair[1].rhs;
        }
        kkt.solve(&mut rhs, 2)?;
        finite((0..count).map(|i| [rhs[2 * i], rhs[2 * i + 1]]).collect())
    } else if tangents.iter().all(|t| t[0] == 0.0 || t[1] == 0.0) {
        let mut ctrl = vec![[0.0; 2]; count];
        for axis in 0..2 {
            let own: Vec<&Row> = rows.iter().filter(|r| r.weight[axis] != 0.0).collect();
            let kkt = m.bordered(
                &own,
                p,
                |r| {
                    let mut w = [0.0; 2];
                    w[0] = r.weight[axis];
                    w
                },
                1,
            );
            let mut rhs: Vec<f64> = atq
                .iter()
                .map(|v| v[axis])
                .chain(own.iter().map(|r| r.rhs))
                .collect();
            kkt.solve(&mut rhs, 1)?;
            for (c, v) in ctrl.iter_mut().zip(&rhs) {
                c[axis] = *v;
            }
        }
        finite(ctrl)
    } else {
        // y and z coupled: unknowns P_y, then P_z, then the multipliers.
        let all: Vec<&Row> = rows.iter().collect();
        let kkt = m.bordered(&all, p, |r| r.weight, 2);
        let mut rhs: Vec<f64> = atq
            .iter()
            .map(|v| v[0])
            .chain(atq.iter().map(|v| v[1]))
            .chain(rows.iter().map(|r| r.rhs))
            .collect();
        kkt.solve(&mut rhs, 1)?;
        finite((0..count).map(|i| [rhs[i], rhs[count + i]]).collect())
    }
}

/// A small square matrix, row-major, solved in place by Gaussian elimination with partial
/// pivoting: the KKT systems of a section are a few dozen unknowns, solved hundreds of
/// times per fit, where a general matrix type's allocations would cost more than the
/// elimination.
struct Dense<S = Vec<f64>> {
    n: usize,
    /// n × n entries, row-major (at the start of a larger buffer for a small matrix).
    a: S,
}

impl Dense {
    fn zeros(n: usize) -> Self {
        Dense {
            n,
            a: vec![0.0; n * n],
        }
    }

    /// Adds v to entries (i, j) and (j, i) (once where i = j).
    fn add_symmetric(&mut self, i: usize, j: usize, v: f64) {
        self.a[i * self.n + j] += v;
        if i != j {
            self.a[j * self.n + i] += v;
        }
    }

    /// The KKT matrix of this M and the constraint rows: M once per block (`blocks` = 1, or
    /// 2 for y and z coupled), then one row and column per constraint with the coefficients
    /// of each block times `weight(row)[block]`.
    fn bordered(
        &self,
        rows: &[&Row],
        p: usize,
        weight: impl Fn(&Row) -> [f64; 2],
        blocks: usize,
    ) -> Dense {
        let n = self.n;
        let size = blocks * n + rows.len();
        let mut out = Dense::zeros(size);
        for b in 0..blocks {
            let off = b * n;
            for i in 0..n {
                let from = i * n;
                let to = (off + i) * size + off;
                out.a[to..to + n].copy_from_slice(&self.a[from..from + n]);
            }
        }
        for (r, row) in rows.iter().enumerate() {
            let at = blocks * n + r;
            let w = weight(row);
            for (b, wb) in w.iter().enumerate().take(blocks) {
                for j in 0..=p {
                    out.add_symmetric(at, b * n + row.base + j, wb * row.coeffs[j]);
                }
            }
        }
        out
    }
}

impl<S: AsMut<[f64]>> Dense<S> {
    /// Solves for the k right-hand sides in `b` (n × k, row-major), in place. `None` where a
    /// pivot falls below [`MIN_PIVOT_RATIO`] of the largest: singular, or so nearly that
    /// the curve would loop between the points.
    fn solve(mut self, b: &mut [f64], k: usize) -> Option<()> {
        let n = self.n;
        let a = &mut self.a.as_mut()[..n * n];
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for col in 0..n {
            // The last of the largest entries, as `Iterator::max_by` picks it.
            let mut pivot = col;
            for r in col + 1..n {
                if a[r * n + col]
                    .abs()
                    .total_cmp(&a[pivot * n + col].abs())
                    .is_ge()
                {
                    pivot = r;
                }
            }
            if pivot != col {
                let (upper, lower) = a.split_at_mut(pivot * n);
                upper[col * n..col * n + n].swap_with_slice(&mut lower[..n]);
                let (upper, lower) = b.split_at_mut(pivot * k);
                upper[col * k..col * k + k].swap_with_slice(&mut lower[..k]);
            }
            let d = a[col * n + col];
            lo = lo.min(d.abs());
            hi = hi.max(d.abs());
            if d == 0.0 {
                return None;
            }
            // Rows below the pivot, each minus its multiple of the pivot row: slices, so
            // that the inner loops run without bounds checks.
            let (upper, lower) = a.split_at_mut((col + 1) * n);
            let pivot_row = &upper[col * n + col + 1..col * n + n];
            let (b_upper, b_lower) = b.split_at_mut((col + 1) * k);
            let pivot_rhs = &b_upper[col * k..];
            for (row, rhs) in lower.chunks_exact_mut(n).zip(b_lower.chunks_exact_mut(k)) {
                let f = row[col] / d;
                if f == 0.0 {
                    continue;
                }
                for (x, y) in row[col + 1..].iter_mut().zip(pivot_row) {
                    *x -= f * y;
                }
                for (x, y) in rhs.iter_mut().zip(pivot_rhs) {
                    *x -= f * y;
                }
            }
        }
        if !(lo > MIN_PIVOT_RATIO * hi) {
            return None;
        }
        for col in (0..n).rev() {
            let row = &a[col * n..col * n + n];
            let (upper, solved) = b.split_at_mut((col + 1) * k);
            for j in 0..k {
                let mut v = upper[col * k + j];
                for (c, coeff) in row[col + 1..].iter().enumerate() {
                    v -= coeff * solved[c * k + j];
                }
                upper[col * k + j] = v / row[col];
            }
        }
        Some(())
    }
}

/// The banded path: M = AᵀA + μ·penalty by its banded Cholesky factor (the same for y and
/// z), then the constraints through their Schur complement S = C H⁻¹ Cᵀ, H = diag(M, M).
/// The y and z rows of an end share their coefficients, so M⁻¹ is applied once per end and
/// per tangent. `None` where M is singular or too badly conditioned (a control point
/// without a point of its own): the caller then solves the whole KKT system, or adds
/// smoothing, which ties such a control point to its neighbours.
fn solve_banded(ls: &LeastSquares<'_>, mu: f64) -> Option<Vec<Vec2>> {
    // The band's width as a constant, so that its loops unroll: M couples control points up
    // to p apart, and the second differences up to 2.
    match ls.degree {
        0..=2 => solve_banded_n::<2>(ls, mu),
        3 => solve_banded_n::<3>(ls, mu),
        4 => solve_banded_n::<4>(ls, mu),
        5 => solve_banded_n::<5>(ls, mu),
        6 => solve_banded_n::<6>(ls, mu),
        _ => solve_banded_n::<7>(ls, mu),
    }
}

/// solve_banded for a band W wide.
fn solve_banded_n<const W: usize>(ls: &LeastSquares<'_>, mu: f64) -> Option<Vec<Vec2>> {
    let (p, count) = (ls.degree, ls.count);
    let mut m = Band::<W>::zeros(count);
    let atq = ls.assemble(mu, |i, j, v| m.add(i, j, v));
    m.cholesky()?;
    let rows = ls.rows();
    // M⁻¹c for each row's coefficient vector c, shared by the rows that have the same one
    // (the y and z rows of an end), as lanes solved in one sweep.
    let mut of_row = [0; MAX_ROWS];
    let mut lanes = 0;
    for (r, row) in rows.iter().enumerate() {
        let shared = r > 0 && {
            let prev = &rows[r - 1];
            prev.base == row.base && prev.coeffs == row.coeffs
        };
        if !shared {
            lanes += 1;
        }
        of_row[r] = lanes - 1;
    }
    let mut inverses = vec![[0.0; 4]; count];
    for (r, row) in rows.iter().enumerate() {
        for k in 0..=p {
            inverses[row.base + k][of_row[r]] = row.coeffs[k];
        }
    }
    m.solve(&mut inverses);
    // The unconstrained solution H⁻¹AᵀQ, in place.
    let mut ctrl = atq;
    m.solve(&mut ctrl);
    let constraints = rows.len();
    let mut schur = Dense {
        n: constraints,
        a: [0.0; MAX_ROWS * MAX_ROWS],
    };
    let mut g = [0.0; MAX_ROWS];
    for (i, ri) in rows.iter().enumerate() {
        let at = |k: usize| ri.base + k;
        for (j, rj) in rows.iter().enumerate() {
            let w = ri.weight[0] * rj.weight[0] + ri.weight[1] * rj.weight[1];
            if w != 0.0 {
                let lane = of_row[j];
                let c: f64 = (0..=p).map(|k| ri.coeffs[k] * inverses[at(k)][lane]).sum();
                schur.a[i * constraints + j] = w * c;
            }
        }
        let free = |axis: usize| -> f64 { (0..=p).map(|k| ri.coeffs[k] * ctrl[at(k)][axis]).sum() };
        g[i] = ri.weight[0] * free(0) + ri.weight[1] * free(1) - ri.rhs;
    }
    schur.solve(&mut g[..constraints], 1)?;
    for (r, row) in rows.iter().enumerate() {
        let lane = of_row[r];
        // A row on one coordinate (an end's y or z) leaves the other alone.
        for axis in 0..2 {
            let f = g[r] * row.weight[axis];
            if f != 0.0 {
                for (c, inv) in ctrl.iter_mut().zip(&inverses) {
                    c[axis] -= f * inv[lane];
                }
            }
        }
    }
    finite(ctrl)
}

fn finite(ctrl: Vec<Vec2>) -> Option<Vec<Vec2>> {
    ctrl.iter().flatten().all(|v| v.is_finite()).then_some(ctrl)
}

/// Whether an LU factorisation is far enough from singular to use: near-singular systems
/// interpolate to a few digits only, with loops between the points. The ratio of the
/// smallest to the largest pivot, at least [`MIN_PIVOT_RATIO`], is a cheap bound of the
/// condition.
pub(super) fn well_conditioned(lu: &LU<f64, Dyn, Dyn>) -> bool {
    let (lo, hi) = lu
        .u()
        .diagonal()
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(v.abs()), hi.max(v.abs()))
        });
    lo > MIN_PIVOT_RATIO * hi
}

/// A symmetric positive definite band matrix: the lower band, row by row, W entries left of
/// the diagonal; factorised in place into its Cholesky factor L.
struct Band<const W: usize> {
    /// Row i holds entries (i, i − W ..= i) at W + j − i, the diagonal at W; entries left of
    /// the matrix stay zero, so the loops over a row need no bounds.
    rows: Vec<[f64; BAND]>,
}

/// The room for a band row: W + 1 ≤ MAX_DEGREE + 1 entries.
const BAND: usize = crate::spline::basis::MAX_DEGREE + 1;

impl<const W: usize> Band<W> {
    fn zeros(size: usize) -> Self {
        Band {
            rows: vec![[0.0; BAND]; size],
        }
    }

    /// Adds v to entry (i, j) of the lower band, j ≤ i ≤ j + W.
    fn add(&mut self, i: usize, j: usize, v: f64) {
        self.rows[i][W + j - i] += v;
    }

    /// L Lᵀ = M in place; `None` where a pivot falls below [`MIN_PIVOT_RATIO`] of the
    /// largest diagonal entry (singular or nearly so).
    fn cholesky(&mut self) -> Option<()> {
        let largest = self.rows.iter().map(|r| r[W]).fold(0.0f64, f64::max);
        for i in 0..self.rows.len() {
            // Entry (i, j = i − W + c); the products over k = i − W + t, t < c, pair entry t
            // of row i with entry t + W − c of row j (zeros where k < 0).
            for c in W.saturating_sub(i)..=W {
                let j = i + c - W;
                let (upper, lower) = self.rows.split_at_mut(i);
                let ri = &mut lower[0];
                let rj: &[f64; BAND] = if c == W { &[0.0; BAND] } else { &upper[j] };
                let mut sum = ri[c];
                for t in 0..c {
                    let own = if c == W { ri[t] } else { rj[t + W - c] };
                    sum -= ri[t] * own;
                }
                if c == W {
                    if !(sum > MIN_PIVOT_RATIO * largest) {
                        return None;
                    }
                    ri[W] = sum.sqrt();
                } else {
                    ri[c] = sum / rj[W];
                }
            }
        }
        Some(())
    }

    /// Solves L Lᵀ x = b in place, for K right-hand sides at once (the lanes of each entry).
    fn solve<const K: usize>(&self, x: &mut [[f64; K]]) {
        let size = self.rows.len();
        for i in 0..size {
            let row = &self.rows[i];
            let (solved, rest) = x.split_at_mut(i);
            let xi = &mut rest[0];
            for t in W.saturating_sub(i)..W {
                let xk = &solved[i + t - W];
                for lane in 0..K {
                    xi[lane] -= row[t] * xk[lane];
                }
            }
            for v in xi.iter_mut() {
                *v /= row[W];
            }
        }
        for i in (0..size).rev() {
            let hi = (i + W + 1).min(size);
            let (head, later) = x.split_at_mut(i + 1);
            let xi = &mut head[i];
            for (k, xk) in (i + 1..hi).zip(&later[..hi - i - 1]) {
                let l = self.rows[k][W + i - k];
                for lane in 0..K {
                    xi[lane] -= l * xk[lane];
                }
            }
            for v in xi.iter_mut() {
                *v /= self.rows[i][W];
            }
        }
    }
}

/// The least-squares curve at fixed parameters, with a tiny extra smoothing where the system
/// is singular. Only a weight larger than the last one tried can change the outcome. Without
/// smoothing, more control points than conditions (a tangent fixes a direction, not a speed)
/// leave the system singular: the first rescue weight is then where it starts.
pub(super) fn solve_curve(ls: &LeastSquares<'_>) -> Result<BSpline, FitError> {
    let conditions = 2 * ls.q.len() + ls.tangents.iter().flatten().count();
    let first = if ls.mu == 0.0 && 2 * ls.count > conditions {
        RESCUE_SMOOTHING[0]
    } else {
        ls.mu
    };
    let ctrl = std::iter::once(first)
        .chain(RESCUE_SMOOTHING.into_iter().filter(|&m| m > first))
        .find_map(|m| solve_kkt(ls, m))
        .ok_or(FitError::Singular)?;
    BSpline::new(ls.degree, ls.knots.to_vec(), ctrl).map_err(FitError::Control)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{cross, dist};
    use crate::spline::fit::{KnotKind, Parameterization, initial_params};

    /// 300 points on a wavy arc, with parameters by chord length.
    fn arc() -> (Vec<Vec2>, Vec<f64>) {
        let q: Vec<Vec2> = (0..300)
            .map(|k| {
                let t = k as f64 / 299.0;
                let r = 5.0 + 0.05 * (20.0 * t).sin();
                let a = std::f64::consts::FRAC_PI_2 * t;
                [r * a.sin(), 5.0 - r * a.cos()]
            })
            .collect();
        let u = initial_params(&q, Parameterization::Chord);
        (q, u)
    }

    fn problem<'a>(
        q: &'a [Vec2],
        u: &'a [f64],
        knots: &'a [f64],
        mu: f64,
        tangents: [Option<Vec2>; 2],
    ) -> LeastSquares<'a> {
        LeastSquares {
            q,
            u,
            degree: 3,
            knots,
            count: knots.len() - 4,
            mu,
            penalty: Penalty::SecondDifferences,
            tangents,
        }
    }

    #[test]
    fn banded_and_dense_solves_agree() {
        let (q, u) = arc();
        let along_axes = [Some([1.0, 0.0]), Some([0.0, 1.0])];
        let oblique = [Some([0.8, 0.6]), Some([0.6, 0.8])];
        for (count, mu) in [
            (8, 1e-4),
            (20, 0.0),
            (40, 1e-4),
            (64, 0.0),
            (80, 1e-4),
            (150, 0.0),
            (150, 1e-2),
        ] {
            for kind in [KnotKind::Uniform, KnotKind::Clamped] {
                for t in [[None, None], along_axes, oblique] {
                    let knots = super::super::knots::knot_vector(kind, count, 3);
                    let ls = problem(&q, &u, &knots, mu, t);
                    // The dense paths: one matrix for both coordinates, one per coordinate,
                    // or both coupled.
                    let dense = solve_dense(&ls, mu).expect("dense");
                    let banded = solve_banded(&ls, mu).expect("banded");
                    for (i, (a, b)) in dense.iter().zip(&banded).enumerate() {
                        assert!(
                            dist(*a, *b) < 1e-9,
                            "{count} control points, μ = {mu}, {kind:?}, tangents {t:?}: P_{i} \
                             {a:?} vs {b:?}"
                        );
                    }
                    let curve = BSpline::new(3, knots, banded).unwrap();
                    let (a, b) = curve.domain();
                    for (end, target) in [(curve.point(a), q[0]), (curve.point(b), q[299])] {
                        assert!(dist(end, target) < 1e-12, "end {end:?} vs {target:?}");
                    }
                    if let [Some(t0), Some(t1)] = t {
                        for (at, dir) in [(a, t0), (b, t1)] {
                            let d = curve.derivs(at)[1];
                            assert!(
                                cross(d, dir).abs() < 1e-9 * crate::geom::norm(d),
                                "tangent {d:?} is not along {dir:?}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_control_point_without_points_is_singular_in_the_banded_path() {
        // All points in the first half of the domain leave the last control points unsupported.
        let (q, u) = arc();
        let mut u2: Vec<f64> = u.iter().map(|t| 0.5 * t).collect();
        *u2.last_mut().unwrap() = 1.0;
        let knots = BSpline::uniform_knots(100, 3);
        assert!(solve_banded(&problem(&q, &u2, &knots, 0.0, [None, None]), 0.0).is_none());
        assert!(solve_banded(&problem(&q, &u2, &knots, 1e-5, [None, None]), 1e-5).is_some());
    }

    #[test]
    fn the_bending_energy_of_uniform_knots_is_close_to_the_second_differences() {
        // The quadratic forms of both penalties, on a smooth set of control points.
        let count = 20;
        let knots = BSpline::uniform_knots(count, 3);
        let ctrl: Vec<f64> = (0..count).map(|i| (0.3 * i as f64).sin()).collect();
        let form = |penalty| {
            let ls = LeastSquares {
                q: &[],
                u: &[],
                degree: 3,
                knots: &knots,
                count,
                mu: 1.0,
                penalty,
                tangents: [None, None],
            };
            let mut sum = 0.0;
            ls.assemble(1.0, |i, j, v| {
                let w = if i == j { 1.0 } else { 2.0 };
                sum += w * v * ctrl[i] * ctrl[j];
            });
            sum
        };
        let second = form(Penalty::SecondDifferences);
        let energy = form(Penalty::BendingEnergy);
        assert!(
            (energy / second - 1.0).abs() < 0.15,
            "bending energy {energy:.6} vs second differences {second:.6}"
        );
    }
}

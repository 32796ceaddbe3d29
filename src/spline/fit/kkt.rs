//! The least-squares system of the fit: the knot vectors, the Schoenberg–Whitney check of
//! the parameters, and the KKT system with the end constraints, solved by LU.

use nalgebra::{DMatrix, Dyn, LU};

use crate::spline::FitError;
use crate::spline::basis::{self, SpanBasis};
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

/// From this many control points on, the KKT system is solved through its banded block
/// (below); under it, the dense LU is as fast and handles a singular block too.
const BANDED_FROM: usize = 64;

/// Solves the KKT system [AᵀA + μD₂ᵀD₂, Cᵀ; C, 0][P; λ] = [AᵀQ; d] for both coordinates at
/// once: by LU with partial pivoting, or for many control points by the banded Cholesky
/// factorisation of the block M = AᵀA + μD₂ᵀD₂ and the 2 × 2 Schur complement of the end
/// constraints, which costs O(n p²) instead of O(n³).
pub(super) fn solve_kkt(
    q: &[Vec2],
    u: &[f64],
    degree: usize,
    knots: &[f64],
    count: usize,
    mu: f64,
) -> Option<Vec<Vec2>> {
    if count >= BANDED_FROM {
        solve_kkt_banded(q, u, degree, knots, count, mu)
    } else {
        solve_kkt_dense(q, u, degree, knots, count, mu)
    }
}

fn solve_kkt_dense(
    q: &[Vec2],
    u: &[f64],
    degree: usize,
    knots: &[f64],
    count: usize,
    mu: f64,
) -> Option<Vec<Vec2>> {
    let p = degree;
    let size = count + 2;
    let mut kkt = DMatrix::<f64>::zeros(size, size);
    let atq = assemble(q, u, degree, knots, count, mu, |i, j, v| {
        kkt[(i, j)] += v;
        if i != j {
            kkt[(j, i)] += v;
        }
    });
    let mut rhs = DMatrix::<f64>::zeros(size, 2);
    for (i, v) in atq.iter().enumerate() {
        rhs[(i, 0)] = v[0];
        rhs[(i, 1)] = v[1];
    }
    let ends = [q[0], q[q.len() - 1]];
    for (row, ((base, b), qc)) in end_rows(degree, knots, count).iter().zip(ends).enumerate() {
        let r = count + row;
        for (k, bk) in b.iter().enumerate().take(p + 1) {
            kkt[(r, base + k)] = *bk;
            kkt[(base + k, r)] = *bk;
        }
        rhs[(r, 0)] = qc[0];
        rhs[(r, 1)] = qc[1];
    }
    let lu = kkt.lu();
    if !well_conditioned(&lu) {
        return None;
    }
    let sol = lu.solve(&rhs)?;
    let ctrl: Vec<Vec2> = (0..count).map(|i| [sol[(i, 0)], sol[(i, 1)]]).collect();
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

/// Assembles the normal equations of the fit: calls `add(i, j, v)` for every contribution v
/// to entry (i, j), i ≥ j, of the symmetric M = AᵀA + μD₂ᵀD₂, and returns AᵀQ.
fn assemble(
    q: &[Vec2],
    u: &[f64],
    degree: usize,
    knots: &[f64],
    count: usize,
    mu: f64,
    mut add: impl FnMut(usize, usize, f64),
) -> Vec<Vec2> {
    let p = degree;
    let n = count - 1;
    let mut atq = vec![[0.0; 2]; count];
    for (&uj, qj) in u.iter().zip(q) {
        let span = basis::find_span(n, p, uj, knots);
        let b = basis::basis_funs(span, uj, p, knots);
        let base = span - p;
        for r in 0..=p {
            for c in 0..=r {
                add(base + r, base + c, b[r] * b[c]);
            }
            atq[base + r][0] += b[r] * qj[0];
            atq[base + r][1] += b[r] * qj[1];
        }
    }
    if mu > 0.0 {
        const D: [f64; 3] = [1.0, -2.0, 1.0];
        for i in 1..n {
            for (r, dr) in D.iter().enumerate() {
                for (c, dc) in D.iter().enumerate().take(r + 1) {
                    add(i - 1 + r, i - 1 + c, mu * dr * dc);
                }
            }
        }
    }
    atq
}

/// The rows of the end constraints C P = d: the first index and the basis values at the
/// domain's ends.
fn end_rows(degree: usize, knots: &[f64], count: usize) -> [(usize, SpanBasis); 2] {
    let (p, n) = (degree, count - 1);
    [knots[p], knots[n + 1]].map(|uc| {
        let span = basis::find_span(n, p, uc, knots);
        (span - p, basis::basis_funs(span, uc, p, knots))
    })
}

/// The banded path of [`solve_kkt`]. `None` where M is singular or too badly conditioned
/// (a control point without a point of its own): the caller then adds smoothing, which
/// ties such a control point to its neighbours.
fn solve_kkt_banded(
    q: &[Vec2],
    u: &[f64],
    degree: usize,
    knots: &[f64],
    count: usize,
    mu: f64,
) -> Option<Vec<Vec2>> {
    let p = degree;
    let mut m = Band::zeros(count, p.max(2));
    let atq = assemble(q, u, degree, knots, count, mu, |i, j, v| m.add(i, j, v));
    m.cholesky()?;
    let rows = end_rows(degree, knots, count);
    let d = [q[0], q[q.len() - 1]];
    let apply = |x: &[f64], (base, b): &(usize, SpanBasis)| -> f64 {
        (0..=p).map(|k| b[k] * x[base + k]).sum()
    };
    // M⁻¹Cᵀ (two columns) and the unconstrained solution M⁻¹AᵀQ (two columns).
    let ct = rows.map(|(base, b)| {
        let mut col = vec![0.0; count];
        col[base..=base + p].copy_from_slice(&b[..=p]);
        m.solve(&mut col);
        col
    });
    let free = [0, 1].map(|a| {
        let mut col: Vec<f64> = atq.iter().map(|r| r[a]).collect();
        m.solve(&mut col);
        col
    });
    // S = C M⁻¹ Cᵀ, and S λ = C M⁻¹ AᵀQ − d for each coordinate.
    let s = [
        [apply(&ct[0], &rows[0]), apply(&ct[1], &rows[0])],
        [apply(&ct[0], &rows[1]), apply(&ct[1], &rows[1])],
    ];
    let det = s[0][0] * s[1][1] - s[0][1] * s[1][0];
    if !(det.abs() > MIN_PIVOT_RATIO * (s[0][0].abs() * s[1][1].abs())) {
        return None;
    }
    let mut ctrl = vec![[0.0; 2]; count];
    for a in 0..2 {
        let g = [
            apply(&free[a], &rows[0]) - d[0][a],
            apply(&free[a], &rows[1]) - d[1][a],
        ];
        let l0 = (s[1][1] * g[0] - s[0][1] * g[1]) / det;
        let l1 = (s[0][0] * g[1] - s[1][0] * g[0]) / det;
        for (i, c) in ctrl.iter_mut().enumerate() {
            c[a] = free[a][i] - l0 * ct[0][i] - l1 * ct[1][i];
        }
    }
    ctrl.iter().flatten().all(|v| v.is_finite()).then_some(ctrl)
}

/// A symmetric positive definite band matrix: the lower band, row by row, `width` entries
/// left of the diagonal; factorised in place into its Cholesky factor L.
struct Band {
    width: usize,
    /// Row i holds entries (i, i − width ..= i), the diagonal last.
    rows: Vec<f64>,
    size: usize,
}

impl Band {
    fn zeros(size: usize, width: usize) -> Self {
        Band {
            width,
            rows: vec![0.0; size * (width + 1)],
            size,
        }
    }

    /// Index of entry (i, j), j ≤ i ≤ j + width.
    fn at(&self, i: usize, j: usize) -> usize {
        i * (self.width + 1) + self.width + j - i
    }

    /// Adds v to entry (i, j) of the lower band, j ≤ i.
    fn add(&mut self, i: usize, j: usize, v: f64) {
        let k = self.at(i, j);
        self.rows[k] += v;
    }

    /// L Lᵀ = M in place; `None` where a pivot falls below [`MIN_PIVOT_RATIO`] of the
    /// largest diagonal entry (singular or nearly so).
    fn cholesky(&mut self) -> Option<()> {
        let w = self.width;
        let largest = (0..self.size)
            .map(|i| self.rows[self.at(i, i)])
            .fold(0.0f64, f64::max);
        for i in 0..self.size {
            let lo = i.saturating_sub(w);
            for j in lo..=i {
                let mut sum = self.rows[self.at(i, j)];
                for k in lo.max(j.saturating_sub(w))..j {
                    sum -= self.rows[self.at(i, k)] * self.rows[self.at(j, k)];
                }
                let idx = self.at(i, j);
                if j == i {
                    if !(sum > MIN_PIVOT_RATIO * largest) {
                        return None;
                    }
                    self.rows[idx] = sum.sqrt();
                } else {
                    self.rows[idx] = sum / self.rows[self.at(j, j)];
                }
            }
        }
        Some(())
    }

    /// Solves L Lᵀ x = b in place.
    fn solve(&self, x: &mut [f64]) {
        let w = self.width;
        for i in 0..self.size {
            let lo = i.saturating_sub(w);
            let sum: f64 = (lo..i)
                .zip(&x[lo..i])
                .map(|(k, xk)| self.rows[self.at(i, k)] * xk)
                .sum();
            x[i] = (x[i] - sum) / self.rows[self.at(i, i)];
        }
        for i in (0..self.size).rev() {
            let hi = (i + w + 1).min(self.size);
            let sum: f64 = (i + 1..hi)
                .zip(&x[i + 1..hi])
                .map(|(k, xk)| self.rows[self.at(k, i)] * xk)
                .sum();
            x[i] = (x[i] - sum) / self.rows[self.at(i, i)];
        }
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

#[cfg(test)]
mod tests {
    use super::*;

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
        let u = super::super::initial_params(&q, super::super::Parameterization::Chord);
        (q, u)
    }

    #[test]
    fn banded_and_dense_solves_agree() {
        let (q, u) = arc();
        for (count, mu) in [(64, 0.0), (80, 1e-4), (150, 0.0), (150, 1e-2)] {
            for kind in [KnotKind::Uniform, KnotKind::Clamped] {
                let knots = knot_vector(kind, count, 3);
                let dense = solve_kkt_dense(&q, &u, 3, &knots, count, mu).expect("dense");
                let banded = solve_kkt_banded(&q, &u, 3, &knots, count, mu).expect("banded");
                for (i, (a, b)) in dense.iter().zip(&banded).enumerate() {
                    let d = (a[0] - b[0]).hypot(a[1] - b[1]);
                    assert!(
                        d < 1e-9,
                        "{count} control points, μ = {mu}, {kind:?}: P_{i} {a:?} vs {b:?}"
                    );
                }
                let curve = BSpline::new(3, knots, banded).unwrap();
                let (a, b) = curve.domain();
                for (end, target) in [(curve.point(a), q[0]), (curve.point(b), q[299])] {
                    let d = (end[0] - target[0]).hypot(end[1] - target[1]);
                    assert!(d < 1e-12, "end {end:?} vs {target:?}");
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
        let knots = knot_vector(KnotKind::Uniform, 100, 3);
        assert!(solve_kkt_banded(&q, &u2, 3, &knots, 100, 0.0).is_none());
        assert!(solve_kkt_banded(&q, &u2, 3, &knots, 100, 1e-5).is_some());
    }
}

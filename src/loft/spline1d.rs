//! Not-a-knot cubic interpolation along the length: the smooth loft joins the points with
//! the same girth index on neighbouring stations by one of these per coordinate.
//!
//! Every girth index has the same abscissae (the station positions), so the tridiagonal
//! system for the second derivatives is factored once and reused for every right-hand side.

/// A factored not-a-knot cubic spline system for fixed abscissae x_0 < … < x_{n−1}.
#[derive(Debug, Clone)]
pub struct NotAKnot {
    /// Interval widths h_k = x_{k+1} − x_k.
    h: Vec<f64>,
    /// Thomas algorithm: modified super-diagonal of the interior system.
    upper: Vec<f64>,
    /// Thomas algorithm: reciprocal pivots of the interior system.
    inv_pivot: Vec<f64>,
    /// Sub-diagonal of the interior system.
    lower: Vec<f64>,
}

impl NotAKnot {
    /// Factors the system for these abscissae (strictly increasing, at least two).
    pub fn new(x: &[f64]) -> NotAKnot {
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let n = x.len();
        let mut s = NotAKnot {
            h,
            upper: Vec::new(),
            inv_pivot: Vec::new(),
            lower: Vec::new(),
        };
        if n < 4 {
            // Two points: a line; three: the parabola (not-a-knot at both interior knots of
            // a single interval pair). Neither needs the tridiagonal system.
            return s;
        }
        // Interior unknowns M_1 … M_{n−2}. Row j (for M_j): h_{j−1} M_{j−1} + 2(h_{j−1} + h_j) M_j
        // + h_j M_{j+1} = 6 (d_j − d_{j−1}), with M_0 and M_{n−1} eliminated through the
        // not-a-knot conditions (M_1 − M_0)/h_0 = (M_2 − M_1)/h_1 and its mirror at the end.
        let m = n - 2;
        let h = &s.h;
        let mut diag = vec![0.0; m];
        let mut up = vec![0.0; m];
        let mut lo = vec![0.0; m];
        for j in 0..m {
            let (ha, hb) = (h[j], h[j + 1]);
            diag[j] = 2.0 * (ha + hb);
            lo[j] = ha;
            up[j] = hb;
        }
        let (h0, h1) = (h[0], h[1]);
        diag[0] = (h0 + h1) * (h0 + 2.0 * h1) / h1;
        up[0] = (h1 - h0) * (h1 + h0) / h1;
        let (ha, hb) = (h[n - 3], h[n - 2]);
        diag[m - 1] = (ha + hb) * (hb + 2.0 * ha) / ha;
        lo[m - 1] = (ha - hb) * (ha + hb) / ha;
        let mut upper = vec![0.0; m];
        let mut inv_pivot = vec![0.0; m];
        let mut pivot = diag[0];
        inv_pivot[0] = 1.0 / pivot;
        upper[0] = up[0] * inv_pivot[0];
        for j in 1..m {
            pivot = diag[j] - lo[j] * upper[j - 1];
            inv_pivot[j] = 1.0 / pivot;
            upper[j] = up[j] * inv_pivot[j];
        }
        s.upper = upper;
        s.inv_pivot = inv_pivot;
        s.lower = lo;
        s
    }

    /// The second derivatives M_k at the abscissae for ordinates `v`, into `m` (resized).
    /// `scratch` is a reused buffer.
    pub fn second_derivatives(&self, v: &[f64], m: &mut Vec<f64>, scratch: &mut Vec<f64>) {
        let n = self.h.len() + 1;
        m.clear();
        m.resize(n, 0.0);
        if n < 3 {
            return;
        }
        let h = &self.h;
        let d = |k: usize| (v[k + 1] - v[k]) / h[k];
        if n == 3 {
            // The parabola through three points has a constant second derivative.
            let c = 2.0 * (d(1) - d(0)) / (h[0] + h[1]);
            m.fill(c);
            return;
        }
        let rows = n - 2;
        scratch.clear();
        scratch.resize(rows, 0.0);
        // Forward sweep.
        for j in 0..rows {
            let rhs = 6.0 * (d(j + 1) - d(j));
            let prev = if j > 0 {
                self.lower[j] * scratch[j - 1]
            } else {
                0.0
            };
            scratch[j] = (rhs - prev) * self.inv_pivot[j];
        }
        // Back substitution.
        for j in (0..rows - 1).rev() {
            scratch[j] -= self.upper[j] * scratch[j + 1];
        }
        m[1..n - 1].copy_from_slice(scratch);
        let (h0, h1) = (h[0], h[1]);
        m[0] = m[1] - h0 * (m[2] - m[1]) / h1;
        let (ha, hb) = (h[n - 3], h[n - 2]);
        m[n - 1] = m[n - 2] + hb * (m[n - 2] - m[n - 3]) / ha;
    }

    /// The spline on interval k at the fraction t ∈ [0, 1] of it, from ordinates `v` and
    /// second derivatives `m`.
    #[inline]
    pub fn eval(&self, v: &[f64], m: &[f64], k: usize, t: f64) -> f64 {
        let h = self.h[k];
        let s = 1.0 - t;
        s * v[k]
            + t * v[k + 1]
            + h * h / 6.0 * ((s * s * s - s) * m[k] + (t * t * t - t) * m[k + 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn interpolate(x: &[f64], v: &[f64], at: f64) -> f64 {
        let s = NotAKnot::new(x);
        let (mut m, mut scratch) = (Vec::new(), Vec::new());
        s.second_derivatives(v, &mut m, &mut scratch);
        let k = x.windows(2).position(|w| at <= w[1]).unwrap_or(x.len() - 2);
        s.eval(v, &m, k, (at - x[k]) / (x[k + 1] - x[k]))
    }

    #[test]
    fn reproduces_cubics_on_uneven_abscissae() {
        let f = |x: f64| 2.0 - 0.5 * x + 0.3 * x * x - 0.07 * x * x * x;
        for n in [4usize, 5, 7, 12] {
            let x: Vec<f64> = (0..n)
                .map(|i| (i as f64).powf(1.3) + 0.1 * i as f64)
                .collect();
            let v: Vec<f64> = x.iter().map(|&x| f(x)).collect();
            for q in 0..50 {
                let at = x[0] + (x[n - 1] - x[0]) * q as f64 / 49.0;
                let got = interpolate(&x, &v, at);
                assert!(
                    (got - f(at)).abs() < 1e-10,
                    "n = {n}, x = {at}: {got} vs {}",
                    f(at)
                );
            }
        }
    }

    #[test]
    fn three_points_give_the_parabola_and_two_the_line() {
        let f = |x: f64| 1.0 + x - 0.25 * x * x;
        let x = [0.0, 1.0, 3.5];
        let v: Vec<f64> = x.iter().map(|&x| f(x)).collect();
        for at in [0.3, 1.7, 3.1] {
            let got = interpolate(&x, &v, at);
            assert!((got - f(at)).abs() < 1e-12, "x = {at}: {got} vs {}", f(at));
        }
        let got = interpolate(&[0.0, 2.0], &[1.0, 5.0], 0.5);
        assert!((got - 2.0).abs() < 1e-14, "{got}");
    }
}

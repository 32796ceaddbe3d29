//! B-spline basis functions by the Cox–de Boor recursion, span-local and allocation-free
//! (The NURBS Book, algorithms A2.1–A2.3).

/// The highest degree supported. Fixed-size scratch arrays hold `MAX_DEGREE + 1` values.
pub(crate) const MAX_DEGREE: usize = 7;

/// Basis values of one span: entry r is N_{span−p+r}.
pub(crate) type SpanBasis = [f64; MAX_DEGREE + 1];

/// The knot span index i with U_i ≤ u < U_{i+1}, restricted to [p, n] so that the end of the
/// domain belongs to the last span (A2.1). `n` is the index of the last control point.
pub(crate) fn find_span(n: usize, p: usize, u: f64, knots: &[f64]) -> usize {
    if u >= knots[n + 1] {
        return n;
    }
    if u <= knots[p] {
        return p;
    }
    // Binary search for the last knot ≤ u in [p, n+1).
    let (mut low, mut high) = (p, n + 1);
    while high - low > 1 {
        let mid = (low + high) / 2;
        if u < knots[mid] {
            high = mid;
        } else {
            low = mid;
        }
    }
    low
}

/// The p + 1 non-zero basis functions N_{span−p..=span}(u) (A2.2).
pub(crate) fn basis_funs(span: usize, u: f64, p: usize, knots: &[f64]) -> SpanBasis {
    by_degree!(p, basis_funs_n(span, u, knots))
}

/// basis_funs for degree P.
#[inline(always)]
fn basis_funs_n<const P: usize>(span: usize, u: f64, knots: &[f64]) -> SpanBasis {
    // U_{span+1−P..=span+P}, bounds-checked once: U_{span+1−j} is k[P − j], U_{span+j} is
    // k[P − 1 + j].
    let k = &knots[span + 1 - P..span + 1 + P];
    let mut out = [0.0; MAX_DEGREE + 1];
    let mut left = [0.0; MAX_DEGREE + 1];
    let mut right = [0.0; MAX_DEGREE + 1];
    out[0] = 1.0;
    for j in 1..=P {
        left[j] = u - k[P - j];
        right[j] = k[P - 1 + j] - u;
        let mut saved = 0.0;
        // r < j, with a constant trip count so that both loops unroll.
        for r in (0..P).filter(|&r| r < j) {
            let denom = right[r + 1] + left[j - r];
            let temp = if denom != 0.0 { out[r] / denom } else { 0.0 };
            out[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        out[j] = saved;
    }
    out
}

/// One step k = K of the derivative loop of A2.3 for basis function r: row k of the
/// coefficients a_{k,j} from row k − 1 (in `a`, replaced), and into ders[k][r] the sum of
/// a_{k,j} times the basis values one degree lower, which is the k-th derivative of
/// N_{span−p+r} over p!/(p−k)!. `ndu` holds the knot differences and basis values of
/// ders_basis_funs_n. Only the entries of `a` that step k − 1 wrote are read.
#[inline(always)]
fn ders_step<const P: usize, const K: usize>(
    r: usize,
    ndu: &[[f64; MAX_DEGREE + 1]; MAX_DEGREE + 1],
    a: &mut [f64; MAX_DEGREE + 1],
    ders: &mut [SpanBasis; 4],
) {
    let prev = *a;
    let pk = P - K;
    let mut d = 0.0;
    if r >= K {
        let rk = r - K;
        let denom = ndu[pk + 1][rk];
        a[0] = if denom != 0.0 { prev[0] / denom } else { 0.0 };
        d = a[0] * ndu[rk][pk];
    }
    for j in 1..K {
        // A2.3's j1..=j2: the knot-difference index r − K + j lies in 0..=P − K.
        if r + j >= K && r + j <= P {
            let idx = r + j - K;
            let denom = ndu[pk + 1][idx];
            a[j] = if denom != 0.0 {
                (prev[j] - prev[j - 1]) / denom
            } else {
                0.0
            };
            d += a[j] * ndu[idx][pk];
        }
    }
    if r <= pk {
        let denom = ndu[pk + 1][r];
        a[K] = if denom != 0.0 {
            -prev[K - 1] / denom
        } else {
            0.0
        };
        d += a[K] * ndu[r][pk];
    }
    ders[K][r] = d;
}

/// The non-zero basis functions and their first `nd` derivatives (nd ≤ 3) at u (A2.3).
/// Row k holds the k-th derivatives of N_{span−p..=span}.
pub(crate) fn ders_basis_funs(
    span: usize,
    u: f64,
    p: usize,
    nd: usize,
    knots: &[f64],
) -> [SpanBasis; 4] {
    by_degree!(p, ders_basis_funs_n(span, u, nd, knots))
}

/// ders_basis_funs for degree P.
#[inline(always)]
fn ders_basis_funs_n<const P: usize>(
    span: usize,
    u: f64,
    nd: usize,
    knots: &[f64],
) -> [SpanBasis; 4] {
    const M: usize = MAX_DEGREE + 1;
    let nd = nd.min(3);
    // As in basis_funs_n: U_{span+1−j} is k[P − j], U_{span+j} is k[P − 1 + j].
    let k = &knots[span + 1 - P..span + 1 + P];
    let mut ndu = [[0.0; M]; M];
    let mut left = [0.0; M];
    let mut right = [0.0; M];
    ndu[0][0] = 1.0;
    for j in 1..=P {
        left[j] = u - k[P - j];
        right[j] = k[P - 1 + j] - u;
        let mut saved = 0.0;
        for r in (0..P).filter(|&r| r < j) {
            // Lower triangle: knot differences; upper triangle: basis values.
            ndu[j][r] = right[r + 1] + left[j - r];
            let temp = if ndu[j][r] != 0.0 {
                ndu[r][j - 1] / ndu[j][r]
            } else {
                0.0
            };
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    let mut ders = [[0.0; M]; 4];
    for j in 0..=P {
        ders[0][j] = ndu[j][P];
    }
    for r in 0..=P {
        // Row k of the coefficients a_{k,j} replaces row k − 1 in place, from a_{0,0} = 1.
        let mut a = [0.0; M];
        a[0] = 1.0;
        if nd >= 1 && P >= 1 {
            ders_step::<P, 1>(r, &ndu, &mut a, &mut ders);
        }
        if nd >= 2 && P >= 2 {
            ders_step::<P, 2>(r, &ndu, &mut a, &mut ders);
        }
        if nd >= 3 && P >= 3 {
            ders_step::<P, 3>(r, &ndu, &mut a, &mut ders);
        }
    }
    let mut factor = P as f64;
    for (k, row) in ders.iter_mut().enumerate().skip(1).take(nd) {
        for v in row.iter_mut().take(P + 1) {
            *v *= factor;
        }
        factor *= (P - k.min(P)) as f64;
    }
    ders
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform_knots(n: usize, p: usize) -> Vec<f64> {
        (0..=n + p + 1)
            .map(|i| (i as f64 - p as f64) / (n - p + 1) as f64)
            .collect()
    }

    #[test]
    fn partition_of_unity_and_non_negativity() {
        for p in 1..=MAX_DEGREE {
            let n = p + 5;
            let knots = uniform_knots(n, p);
            for k in 0..=200 {
                let u = k as f64 / 200.0;
                let span = find_span(n, p, u, &knots);
                let b = basis_funs(span, u, p, &knots);
                let sum: f64 = b[..=p].iter().sum();
                assert!((sum - 1.0).abs() < 1e-14, "p = {p}, u = {u}: Σ N = {sum}");
                assert!(
                    b[..=p].iter().all(|&v| v >= -1e-15),
                    "p = {p}, u = {u}: negative basis {b:?}"
                );
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        for p in 1..=MAX_DEGREE {
            let n = p + 4;
            let knots = uniform_knots(n, p);
            for k in 1..40 {
                let u = k as f64 / 40.0 + 0.003;
                let span = find_span(n, p, u, &knots);
                let h = 1e-6;
                let d = ders_basis_funs(span, u, p, 3, &knots);
                let d_lo = ders_basis_funs(span, u - h, p, 2, &knots);
                let d_hi = ders_basis_funs(span, u + h, p, 2, &knots);
                let lo = basis_funs(span, u - h, p, &knots);
                let hi = basis_funs(span, u + h, p, &knots);
                let mid = basis_funs(span, u, p, &knots);
                for r in 0..=p {
                    assert!((d[0][r] - mid[r]).abs() < 1e-14);
                    let fd1 = (hi[r] - lo[r]) / (2.0 * h);
                    assert!(
                        (d[1][r] - fd1).abs() < 1e-5 * (1.0 + fd1.abs()),
                        "p = {p}, u = {u}, r = {r}: N' = {} vs FD {fd1}",
                        d[1][r]
                    );
                    if p >= 2 {
                        let fd2 = (hi[r] - 2.0 * mid[r] + lo[r]) / (h * h);
                        assert!(
                            (d[2][r] - fd2).abs() < 1e-2 * (1.0 + fd2.abs()),
                            "p = {p}, u = {u}, r = {r}: N'' = {} vs FD {fd2}",
                            d[2][r]
                        );
                    }
                    let fd3 = (d_hi[2][r] - d_lo[2][r]) / (2.0 * h);
                    assert!(
                        (d[3][r] - fd3).abs() < 1e-5 * (1.0 + fd3.abs()),
                        "p = {p}, u = {u}, r = {r}: N''' = {} vs FD {fd3}",
                        d[3][r]
                    );
                }
            }
        }
    }

    #[test]
    fn span_of_domain_ends() {
        let knots = uniform_knots(6, 3);
        assert_eq!(find_span(6, 3, 0.0, &knots), 3);
        assert_eq!(find_span(6, 3, 1.0, &knots), 6);
        assert_eq!(find_span(6, 3, 2.0, &knots), 6);
        assert_eq!(find_span(6, 3, -1.0, &knots), 3);
    }
}

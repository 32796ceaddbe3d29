//! Gauss–Legendre quadrature with precomputed nodes.
//!
//! An n-point rule integrates polynomials of degree 2n − 1 exactly, so a B-spline integrand
//! of known degree integrated span by span is exact to round-off.

/// The largest number of nodes in [`rule`].
pub const MAX_NODES: usize = 16;

/// Nodes and weights on [−1, 1] for n = 1..=16, computed once by Newton on Legendre P_n.
static RULES: std::sync::LazyLock<Vec<(Vec<f64>, Vec<f64>)>> = std::sync::LazyLock::new(|| {
    (0..=MAX_NODES)
        .map(|n| {
            if n == 0 {
                (vec![], vec![])
            } else {
                legendre_rule(n)
            }
        })
        .collect()
});

/// The n-point rule (1 ≤ n ≤ 16; larger n are clamped) as (nodes, weights) on [−1, 1].
pub fn rule(n: usize) -> (&'static [f64], &'static [f64]) {
    let (x, w) = &RULES[n.clamp(1, MAX_NODES)];
    (x, w)
}

/// The number of nodes that integrates a polynomial of `degree` exactly.
pub fn nodes_for_degree(degree: usize) -> usize {
    (degree / 2 + 1).clamp(1, MAX_NODES)
}

/// ∫_a^b f with the n-point rule.
pub fn integrate(n: usize, a: f64, b: f64, f: impl FnMut(f64) -> f64) -> f64 {
    let (x, w) = rule(n);
    apply(x, w, a, b, f)
}

/// integrate with the N-point rule, N a constant so that the loop over the nodes unrolls.
#[inline(always)]
fn integrate_n<const N: usize>(a: f64, b: f64, f: impl FnMut(f64) -> f64) -> f64 {
    let (x, w) = rule(N);
    let (x, w): (&[f64; N], &[f64; N]) = (
        x.try_into().expect("the rule has N nodes"),
        w.try_into().expect("the rule has N weights"),
    );
    apply(x, w, a, b, f)
}

/// The rule of nodes x and weights w on [a, b]. Always inlined, so that a rule of known
/// length keeps it.
#[inline(always)]
fn apply(x: &[f64], w: &[f64], a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    let mut sum = 0.0;
    for (xi, wi) in x.iter().zip(w) {
        sum += wi * f(mid + half * xi);
    }
    sum * half
}

/// Adaptive Gauss–Legendre: splits [a, b] until the 8-node and 16-node estimates of each
/// piece agree to `abs_tol` (shared among pieces by length) or to round-off, with at most
/// `max_depth` halvings.
pub fn integrate_adaptive(
    a: f64,
    b: f64,
    abs_tol: f64,
    max_depth: u32,
    f: &mut impl FnMut(f64) -> f64,
) -> f64 {
    let coarse = integrate_n::<8>(a, b, &mut *f);
    let fine = integrate_n::<16>(a, b, &mut *f);
    if (fine - coarse).abs() <= abs_tol.max(8.0 * f64::EPSILON * fine.abs()) || max_depth == 0 {
        return fine;
    }
    let mid = 0.5 * (a + b);
    integrate_adaptive(a, mid, 0.5 * abs_tol, max_depth - 1, f)
        + integrate_adaptive(mid, b, 0.5 * abs_tol, max_depth - 1, f)
}

fn legendre_rule(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        // Tricomi's initial guess, then Newton on P_n.
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let (_, d) = legendre(n, x);
        if d != 0.0 {
            dp = d;
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        nodes[i] = -x;
        nodes[n - 1 - i] = x;
        weights[i] = w;
        weights[n - 1 - i] = w;
    }
    (nodes, weights)
}

/// P_n(x) and P_n'(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let p = if n == 0 { 1.0 } else { p1 };
    let dp = n as f64 * (x * p - p0) / (x * x - 1.0);
    (p, dp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_sum_to_two_and_nodes_are_symmetric() {
        for n in 1..=MAX_NODES {
            let (x, w) = rule(n);
            let s: f64 = w.iter().sum();
            assert!((s - 2.0).abs() < 1e-14, "n = {n}: Σw = {s}");
            for i in 0..n {
                assert!(
                    (x[i] + x[n - 1 - i]).abs() < 1e-15,
                    "n = {n}: asymmetric node {i}"
                );
            }
        }
    }

    #[test]
    fn exact_for_polynomials_up_to_degree_2n_minus_1() {
        for n in 1..=MAX_NODES {
            for k in 0..2 * n {
                let got = integrate(n, 0.0, 1.0, |x| x.powi(k as i32));
                let want = 1.0 / (k as f64 + 1.0);
                assert!(
                    (got - want).abs() < 1e-14,
                    "n = {n}, ∫x^{k} = {got}, want {want}"
                );
            }
        }
    }

    #[test]
    fn adaptive_integrates_a_smooth_non_polynomial() {
        let got = integrate_adaptive(0.0, std::f64::consts::PI, 1e-14, 30, &mut |x| x.sin());
        assert!((got - 2.0).abs() < 1e-13, "∫sin = {got}");
    }
}

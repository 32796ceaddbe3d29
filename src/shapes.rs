//! Analytic ship sections with exact areas and lengths: the reference shapes that the tests,
//! the benchmarks and the peer comparison (`shared/peers/shapes.py`) fit and check against.
//!
//! Every section is a half section, keel to top, with `[y, z]` points in metres.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use crate::spline::Vec2;

/// A sampled analytic section and its exact integrals.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyticSection {
    /// Short name, as in the peer cases.
    pub name: &'static str,
    /// Points keel to top.
    pub points: Vec<Vec2>,
    /// Knuckle indices (hard chines) where the shape has a tangent discontinuity.
    pub knuckles: Vec<usize>,
    /// ∫ y dz of the analytic curve, first point to last.
    pub area: f64,
    /// The analytic curve's length, where it has a closed form.
    pub arc_length: Option<f64>,
}

fn linspace(a: f64, b: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| a + (b - a) * i as f64 / (n - 1) as f64)
}

/// The Wigley section y = b(1 − (d/T)²), d = T − z the depth below the waterline, at `m`
/// equally spaced waterlines. A = 2bT/3.
pub fn wigley(b: f64, t: f64, m: usize) -> AnalyticSection {
    let points = linspace(0.0, t, m)
        .map(|z| [b * (1.0 - ((t - z) / t).powi(2)), z])
        .collect();
    let k = 2.0 * b / t;
    let length = t * ((1.0 + k * k).sqrt() / 2.0 + k.asinh() / (2.0 * k));
    AnalyticSection {
        name: "wigley",
        points,
        knuckles: vec![],
        area: 2.0 * b * t / 3.0,
        arc_length: Some(length),
    }
}

/// A quarter circle of radius R from the keel (0, 0) to (R, R), at `m` equal angles.
pub fn quarter_circle(r: f64, m: usize) -> AnalyticSection {
    let points = linspace(0.0, FRAC_PI_2, m)
        .map(|a| [r * a.sin(), r * (1.0 - a.cos())])
        .collect();
    AnalyticSection {
        name: "quarter_circle",
        points,
        knuckles: vec![],
        area: FRAC_PI_4 * r * r,
        arc_length: Some(FRAC_PI_2 * r),
    }
}

/// The same quarter circle sampled at `m` equally spaced waterlines, as an offset table
/// gives it: sparse near the keel, where dy/dz is infinite.
pub fn quarter_circle_waterlines(r: f64, m: usize) -> AnalyticSection {
    let points = linspace(0.0, r, m)
        .map(|z| [(r * r - (r - z).powi(2)).max(0.0).sqrt(), z])
        .collect();
    AnalyticSection {
        name: "quarter_circle_wl",
        points,
        knuckles: vec![],
        area: FRAC_PI_4 * r * r,
        arc_length: Some(FRAC_PI_2 * r),
    }
}

/// A box section with a bilge radius: flat bottom to (b − r, 0), a quarter-circle bilge of
/// radius r, a vertical side to (b, D). A = bD − (1 − π/4) r².
pub fn box_bilge(b: f64, r: f64, depth: f64) -> AnalyticSection {
    let mut points: Vec<Vec2> = linspace(0.0, b - r, 6).map(|y| [y, 0.0]).collect();
    for a in linspace(0.0, FRAC_PI_2, 5).skip(1).take(3) {
        points.push([b - r + r * a.sin(), r - r * a.cos()]);
    }
    points.extend(linspace(r, depth, 6).map(|z| [b, z]));
    AnalyticSection {
        name: "box_bilge",
        points,
        knuckles: vec![],
        area: b * depth - (1.0 - FRAC_PI_4) * r * r,
        arc_length: Some((b - r) + FRAC_PI_2 * r + (depth - r)),
    }
}

/// A hard-chine V section: a straight bottom with `deadrise_deg` from the keel to the chine
/// at half-breadth `yc`, then a straight flared side to `top`. The chine is a knuckle.
pub fn deadrise_chine(deadrise_deg: f64, yc: f64, top: Vec2) -> AnalyticSection {
    let slope = deadrise_deg.to_radians().tan();
    let zc = yc * slope;
    let mut points: Vec<Vec2> = linspace(0.0, yc, 6).map(|y| [y, y * slope]).collect();
    points.extend(
        linspace(0.0, 1.0, 6)
            .skip(1)
            .map(|t| [yc + t * (top[0] - yc), zc + t * (top[1] - zc)]),
    );
    // A polygon: the trapezoid rule is exact for ∫ y dz on straight segments.
    let area = points
        .windows(2)
        .map(|w| 0.5 * (w[0][0] + w[1][0]) * (w[1][1] - w[0][1]))
        .sum();
    AnalyticSection {
        name: "deadrise_chine",
        points,
        knuckles: vec![5],
        area,
        arc_length: Some(yc.hypot(zc) + (top[0] - yc).hypot(top[1] - zc)),
    }
}

/// A steep catenary z = c(cosh(y/c) − 1) from the keel to y = Y, where its slope reaches
/// `max_deg` from the horizontal, at `m` equal steps in y.
pub fn steep_catenary(name: &'static str, max_deg: f64, y_top: f64, m: usize) -> AnalyticSection {
    let c = y_top / max_deg.to_radians().tan().asinh();
    let points = linspace(0.0, y_top, m)
        .map(|y| [y, c * ((y / c).cosh() - 1.0)])
        .collect();
    let z_top = c * ((y_top / c).cosh() - 1.0);
    AnalyticSection {
        name,
        points,
        knuckles: vec![],
        area: y_top * z_top - (c * c * (y_top / c).sinh() - c * y_top),
        arc_length: Some(c * (y_top / c).sinh()),
    }
}

/// A flared bow section y = yk + H[sinh(κ(s − s0)) + sinh(κ s0)], s = z/D, at 13 waterlines:
/// a convex V forefoot, near-vertical at s0, flaring to 45° at the top. Not a polynomial.
pub fn flared_bow() -> AnalyticSection {
    let (yk, depth, kappa, s0, top_slope): (f64, f64, f64, f64, f64) = (0.1, 8.0, 4.5, 0.4, 1.0);
    let h = top_slope * depth / (kappa * (kappa * (1.0 - s0)).cosh());
    let points = linspace(0.0, depth, 13)
        .map(|z| {
            [
                yk + h * ((kappa * (z / depth - s0)).sinh() + (kappa * s0).sinh()),
                z,
            ]
        })
        .collect();
    let area = yk * depth
        + h * depth
            * (((kappa * (1.0 - s0)).cosh() - (kappa * s0).cosh()) / kappa + (kappa * s0).sinh());
    AnalyticSection {
        name: "flared_bow",
        points,
        knuckles: vec![],
        area,
        arc_length: None,
    }
}

/// The eight sections of the peer comparison, with its parameters.
pub fn peer_cases() -> Vec<AnalyticSection> {
    vec![
        wigley(5.0, 6.25, 11),
        quarter_circle(5.0, 13),
        quarter_circle_waterlines(5.0, 11),
        box_bilge(10.0, 2.5, 8.0),
        deadrise_chine(15.0, 4.0, [4.6, 4.5]),
        steep_catenary("steep_60", 60.0, 5.0, 13),
        steep_catenary("steep_80", 80.0, 3.0, 13),
        flared_bow(),
    ]
}

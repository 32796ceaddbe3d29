//! Small plane geometry on `[y, z]` points: the vector operations and the bounding box that
//! the fit, the drawings and the editor share.

pub use crate::spline::curve::Vec2;

/// a − b.
#[inline]
pub fn sub(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] - b[0], a[1] - b[1]]
}

/// a + b.
#[inline]
pub fn add(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] + b[0], a[1] + b[1]]
}

/// s·a.
#[inline]
pub fn scale(a: Vec2, s: f64) -> Vec2 {
    [s * a[0], s * a[1]]
}

/// a + s·d: the point s along direction d from a.
#[inline]
pub fn along(a: Vec2, d: Vec2, s: f64) -> Vec2 {
    [a[0] + s * d[0], a[1] + s * d[1]]
}

/// a·b.
#[inline]
pub fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// The z-component of a × b: positive when b turns anticlockwise from a.
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// ‖a‖.
#[inline]
pub fn norm(a: Vec2) -> f64 {
    a[0].hypot(a[1])
}

/// ‖a − b‖².
#[inline]
pub fn dist2(a: Vec2, b: Vec2) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

/// ‖a − b‖.
#[inline]
pub fn dist(a: Vec2, b: Vec2) -> f64 {
    norm(sub(a, b))
}

/// a / ‖a‖, or `None` for a zero (or non-finite) vector.
#[inline]
pub fn unit(a: Vec2) -> Option<Vec2> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| scale(a, 1.0 / n))
}

/// The angle in radians by which direction b turns from direction a, in (−π, π].
#[inline]
pub fn turn(a: Vec2, b: Vec2) -> f64 {
    cross(a, b).atan2(dot(a, b))
}

/// The unit tangent at b of the circle through a, b and c, pointing from a towards c (the
/// chord's direction where the three are collinear).
pub fn circle_tangent(a: Vec2, b: Vec2, c: Vec2) -> Vec2 {
    // Inscribed angles: the tangent at b turns from chord a→b by as much as chord b→c turns
    // from chord a→c.
    let u = unit(sub(b, a)).unwrap_or([1.0, 0.0]);
    let v = unit(sub(c, b)).unwrap_or(u);
    circle_tangent_of_chords(u, v, unit(sub(c, a)).unwrap_or(u))
}

/// [`circle_tangent`] from the unit directions of the chords a→b (`u`), b→c (`v`) and a→c
/// (`w`), for a caller that has the first two already (each chord of a polyline is the
/// second of one point and the first of the next).
pub(crate) fn circle_tangent_of_chords(u: Vec2, v: Vec2, w: Vec2) -> Vec2 {
    let (s, co) = turn(w, v).sin_cos();
    unit([u[0] * co - u[1] * s, u[0] * s + u[1] * co]).unwrap_or(w)
}

/// An axis-aligned box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BBox {
    /// The smallest y and z.
    pub lo: Vec2,
    /// The largest y and z.
    pub hi: Vec2,
}

impl BBox {
    /// The box of the points; `None` when there are none.
    pub fn of(points: impl IntoIterator<Item = Vec2>) -> Option<BBox> {
        let mut it = points.into_iter();
        let first = it.next()?;
        let mut b = BBox {
            lo: first,
            hi: first,
        };
        for p in it {
            b.include(p);
        }
        Some(b)
    }

    /// Grows the box to hold p.
    pub fn include(&mut self, p: Vec2) {
        self.lo = [self.lo[0].min(p[0]), self.lo[1].min(p[1])];
        self.hi = [self.hi[0].max(p[0]), self.hi[1].max(p[1])];
    }

    /// The box grown by `margin` on every side.
    pub fn widened(self, margin: f64) -> BBox {
        BBox {
            lo: [self.lo[0] - margin, self.lo[1] - margin],
            hi: [self.hi[0] + margin, self.hi[1] + margin],
        }
    }

    /// The length of the diagonal.
    pub fn diagonal(&self) -> f64 {
        dist(self.lo, self.hi)
    }

    /// Whether p lies inside (boundary included).
    pub fn contains(&self, p: Vec2) -> bool {
        (0..2).all(|k| p[k] >= self.lo[k] && p[k] <= self.hi[k])
    }
}

/// The diagonal of the points' bounding box (0 for none or a single point): the size of a
/// section that its tolerances are relative to.
pub fn bbox_diagonal(points: &[Vec2]) -> f64 {
    BBox::of(points.iter().copied()).map_or(0.0, |b| b.diagonal())
}

/// A point or vector in space: x along the hull, y across, z up.
pub type Vec3 = [f64; 3];

/// a − b in space.
#[inline]
pub fn sub3(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The cross product a × b.
#[inline]
pub fn cross3(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The length of a.
#[inline]
pub fn norm3(a: Vec3) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Twice the area of the triangle (a, b, c) in space.
#[inline]
pub fn triangle_double_area(a: Vec3, b: Vec3, c: Vec3) -> f64 {
    norm3(cross3(sub3(b, a), sub3(c, a)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_in_space_has_its_closed_form_area() {
        // Legs 3 and 4 in a plane tilted about x: the area is 6 whatever the tilt.
        let (c, s) = (0.6_f64, 0.8_f64);
        let a = [1.0, 2.0, 3.0];
        let b = [a[0] + 3.0, a[1], a[2]];
        let d = [a[0], a[1] + 4.0 * c, a[2] + 4.0 * s];
        let twice = triangle_double_area(a, b, d);
        assert!((twice - 12.0).abs() < 1e-12, "2A = {twice}");
        assert_eq!(cross3([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
        assert_eq!(norm3(sub3([4.0, 6.0, 3.0], [1.0, 2.0, 3.0])), 5.0);
    }

    #[test]
    fn vectors_and_boxes() {
        assert_eq!(cross([1.0, 0.0], [0.0, 1.0]), 1.0);
        assert!((turn([1.0, 0.0], [0.0, 2.0]) - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(unit([0.0, 0.0]), None);
        let b = BBox::of([[1.0, 2.0], [3.0, -1.0], [2.0, 5.0]]).unwrap();
        assert_eq!((b.lo, b.hi), ([1.0, -1.0], [3.0, 5.0]));
        assert!((b.diagonal() - 40f64.sqrt()).abs() < 1e-15);
        assert!(b.contains([2.0, 0.0]) && !b.contains([0.0, 0.0]));
        assert!(b.widened(1.0).contains([0.0, 0.0]));
        assert_eq!(bbox_diagonal(&[]), 0.0);
        assert_eq!(bbox_diagonal(&[[4.0, 4.0]]), 0.0);
    }

    #[test]
    fn the_circle_tangent_is_exact_on_a_circle() {
        for (a0, a1, a2) in [(0.1f64, 0.5f64, 0.7f64), (0.0, 0.3, 1.2), (1.0, 1.1, 1.5)] {
            let on = |t: f64| [3.0 * t.cos(), 3.0 * t.sin()];
            let t = circle_tangent(on(a0), on(a1), on(a2));
            let exact = [-a1.sin(), a1.cos()];
            assert!(dist(t, exact) < 1e-12, "{t:?} vs {exact:?}");
        }
        let t = circle_tangent([0.0, 0.0], [1.0, 1.0], [2.0, 2.0]);
        assert!(
            dist(t, unit([1.0, 1.0]).unwrap()) < 1e-15,
            "collinear: {t:?}"
        );
    }
}

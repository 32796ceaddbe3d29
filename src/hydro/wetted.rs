//! The wetted surface: the starboard side of the closed hull mesh (hull surface, keel strip
//! and deck), clipped at the waterline. The end caps are not here: a transom is a plane
//! section, whose immersed area is the exact section area below the draft.

use crate::loft::Loft;
use crate::loft::mesh::{ClipSums, clip_triangle};

/// One triangle with what the clipping needs to skip it quickly.
#[derive(Debug, Clone, Copy)]
struct Tri {
    v: [[f64; 3]; 3],
    z_min: f64,
    z_max: f64,
    area: f64,
}

/// The starboard side surface, ready to be cut at any draft.
#[derive(Debug, Clone, Default)]
pub struct WetSurface {
    tris: Vec<Tri>,
}

impl WetSurface {
    /// Collects the triangles of `loft`: the hull quads, and the strips that join the first
    /// and last girth points to the centreline (the keel strip, the deck). Zero-area
    /// triangles are left out.
    pub fn new(loft: &Loft) -> WetSurface {
        let mut tris = Vec::with_capacity(2 * loft.rows() * (loft.girth + 1));
        let mut add = |v: [[f64; 3]; 3]| {
            let n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
            let area = 0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if area > 0.0 {
                let z_min = v[0][2].min(v[1][2]).min(v[2][2]);
                let z_max = v[0][2].max(v[1][2]).max(v[2][2]);
                tris.push(Tri {
                    v,
                    z_min,
                    z_max,
                    area,
                });
            }
        };
        for t in loft.triangles() {
            add(t);
        }
        let g = loft.girth;
        let on_centreline = |p: [f64; 3]| [p[0], 0.0, p[2]];
        for r in 0..loft.rows() - 1 {
            for i in [0, g - 1] {
                let (a, b) = (loft.point(r, i), loft.point(r + 1, i));
                let (ca, cb) = (on_centreline(a), on_centreline(b));
                add([a, ca, cb]);
                add([a, cb, b]);
            }
        }
        WetSurface { tris }
    }

    /// The area of the surface below z = `draft` (one side). Triangles lying in the
    /// waterplane (within `tol`: a deck at the draft) are the waterplane, not wetted.
    pub fn area_below(&self, draft: f64, tol: f64) -> f64 {
        let mut full = 0.0;
        let mut cut = ClipSums::default();
        for t in &self.tris {
            if t.z_min >= draft - tol {
                continue;
            }
            if t.z_max <= draft {
                full += t.area;
            } else {
                clip_triangle(t.v[0], t.v[1], t.v[2], draft, &mut cut);
            }
        }
        full + cut.area()
    }
}

#[inline]
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

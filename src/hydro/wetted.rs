//! The wetted surface: the starboard side of the closed hull mesh (hull surface, keel strip
//! and deck), clipped at the waterline. The end caps are not here: a transom is a plane
//! section, whose immersed area is the exact section area below the draft.

use crate::loft::Loft;
use crate::loft::mesh::{ClipSums, clip_triangle};

/// The height range and area of one grid quad (its two triangles).
#[derive(Debug, Clone, Copy)]
struct Quad {
    z_min: f64,
    z_max: f64,
    /// Area of the triangles that count.
    area: f64,
    /// Whether (A, B, C) and (A, C, D) count: as in the closed mesh, a triangle with all its
    /// corners on the centreline at the edge of the grid (between the keel and a knife-edge
    /// stem) is both sides' triangle at once and bounds nothing.
    counts: [bool; 2],
}

/// The starboard side surface as a grid, ready to be cut at any draft.
///
/// Every row is a section with the centreline point at the keel's height in front and the
/// one at the sheer height behind, so the keel strip and the deck are grid quads like the
/// rest; where a section starts or ends on the centreline those quads have no area.
#[derive(Debug, Clone, Default)]
pub struct WetSurface {
    /// Points per row: the girth samples and the two centreline points.
    width: usize,
    points: Vec<[f64; 3]>,
    quads: Vec<Quad>,
}

#[inline]
fn double_area(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let (u, v) = (sub(b, a), sub(c, a));
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

impl WetSurface {
    /// The surface of `loft`, with its quads' extents and areas.
    pub fn new(loft: &Loft) -> WetSurface {
        let width = loft.girth + 2;
        let mut points = Vec::with_capacity(loft.rows() * width);
        for r in 0..loft.rows() {
            let row = loft.row(r);
            let (first, last) = (row[0], row[row.len() - 1]);
            points.push([first[0], 0.0, first[2]]);
            points.extend_from_slice(row);
            points.push([last[0], 0.0, last[2]]);
        }
        let mut s = WetSurface {
            width,
            points,
            quads: Vec::with_capacity((loft.rows() - 1) * (width - 1)),
        };
        let rows = loft.rows();
        // Shared by both sides in the closed mesh: on the centreline at the grid's edge (the
        // added centreline columns count as edge).
        let shared = |r: usize, i: usize, p: [f64; 3]| {
            p[1] == 0.0 && (r == 0 || r + 1 == rows || i <= 1 || i + 2 >= width)
        };
        for r in 0..rows - 1 {
            for i in 0..width - 1 {
                let [a, b, c, d] = s.corners(r, i);
                let z_min = a[2].min(b[2]).min(c[2]).min(d[2]);
                let z_max = a[2].max(b[2]).max(c[2]).max(d[2]);
                let (sa, sb) = (shared(r, i, a), shared(r, i + 1, b));
                let (sc, sd) = (shared(r + 1, i + 1, c), shared(r + 1, i, d));
                let counts = [!(sa && sb && sc), !(sa && sc && sd)];
                let area = 0.5
                    * (if counts[0] { double_area(a, b, c) } else { 0.0 }
                        + if counts[1] { double_area(a, c, d) } else { 0.0 });
                s.quads.push(Quad {
                    z_min,
                    z_max,
                    area,
                    counts,
                });
            }
        }
        s
    }

    /// A = P(r, i), B = P(r, i + 1), C = P(r + 1, i + 1), D = P(r + 1, i).
    #[inline]
    fn corners(&self, r: usize, i: usize) -> [[f64; 3]; 4] {
        let w = self.width;
        let p = &self.points;
        [
            p[r * w + i],
            p[r * w + i + 1],
            p[(r + 1) * w + i + 1],
            p[(r + 1) * w + i],
        ]
    }

    /// The area of the surface below z = `draft` (one side). Quads lying in the waterplane
    /// (within `tol`: a deck at the draft) are the waterplane, not wetted.
    pub fn area_below(&self, draft: f64, tol: f64) -> f64 {
        let mut full = 0.0;
        let mut cut = ClipSums::default();
        let per_row = self.width - 1;
        for (k, q) in self.quads.iter().enumerate() {
            if q.z_min >= draft - tol || q.area == 0.0 {
                continue;
            }
            if q.z_max <= draft {
                full += q.area;
            } else {
                let [a, b, c, d] = self.corners(k / per_row, k % per_row);
                if q.counts[0] {
                    clip_triangle(a, b, c, draft, &mut cut);
                }
                if q.counts[1] {
                    clip_triangle(a, c, d, draft, &mut cut);
                }
            }
        }
        full + cut.area()
    }
}

#[inline]
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

//! One station below a waterline: the exact integrals of [`Section::submerged`], with the
//! deck edge made definite.

use crate::spline::Section;
use crate::spline::section::Submerged;

/// What hydrostatics need of one station, prepared once for all drafts.
#[derive(Debug, Clone)]
pub struct StationGeometry<'a> {
    /// The fitted curve.
    pub section: &'a Section,
    /// Lowest z of the curve (the keel at this station).
    pub z_min: f64,
    /// Highest z of the curve.
    pub z_max: f64,
    /// The deck edge (last point of the curve).
    pub top: [f64; 2],
    /// ∫ y dz and ∫ y z dz of the whole curve (the section closed at its top point).
    pub full: (f64, f64),
}

impl<'a> StationGeometry<'a> {
    /// Prepares a station.
    pub fn new(section: &'a Section) -> Self {
        let (lo, hi) = section.bounding_box();
        StationGeometry {
            section,
            z_min: lo[1],
            z_max: hi[1],
            top: section.end(),
            full: (section.area(), section.moment_z()),
        }
    }

    /// The half-section integrals below z = `draft`. `tol` is the height below which a
    /// waterline counts as passing through the deck edge (a fraction of the hull's size).
    ///
    /// A waterline at or above the top of the section immerses all of it: the area is the
    /// whole section closed at its top point, and the waterline breadth is the deck edge's
    /// half-breadth when the waterline passes through it (within `tol`), 0 when the deck is
    /// under water. This makes the common offset table whose last waterline is the design
    /// draft exact, instead of depending on where a root at the curve's end point falls.
    pub fn submerged(&self, draft: f64, tol: f64) -> Submerged {
        if draft <= self.z_min {
            return Submerged::default();
        }
        if draft >= self.z_max - tol {
            let at_edge = (draft - self.top[1]).abs() <= tol;
            let y = if at_edge { self.top[0].max(0.0) } else { 0.0 };
            return Submerged {
                area: self.full.0,
                moment_z: self.full.1,
                half_breadth: y,
                half_breadth_cubed: y * y * y,
            };
        }
        self.section.submerged(draft)
    }
}

//! B-spline curves and the section fit: basis functions, curves with exact integrals,
//! piecewise sections (knuckles), equal arc-length resampling and the least-squares fit.
//!
//! Nothing here knows about hull files or the UI; every function takes points and settings.

/// Calls `f::<P>(args)` (`f` a function or a path to one, such as `Segment::point_n`) with
/// the degree p as a constant, so that the loops over the degree unroll and their scratch
/// arrays stay in registers: basis functions and curve evaluation are the innermost loops of
/// fitting, resampling and hydrostatics. A degree above [`basis::MAX_DEGREE`] panics.
macro_rules! by_degree {
    ($p:expr, $($f:ident)::+ ($($arg:expr),*)) => {
        match $p {
            0 => $($f)::+::<0>($($arg),*),
            1 => $($f)::+::<1>($($arg),*),
            2 => $($f)::+::<2>($($arg),*),
            3 => $($f)::+::<3>($($arg),*),
            4 => $($f)::+::<4>($($arg),*),
            5 => $($f)::+::<5>($($arg),*),
            6 => $($f)::+::<6>($($arg),*),
            7 => $($f)::+::<7>($($arg),*),
            p => panic!("degree {p} above MAX_DEGREE"),
        }
    };
}

pub(crate) mod arclength;
pub(crate) mod basis;
pub(crate) mod curve;
pub mod fit;
pub mod gauss;
pub(crate) mod nearest;
pub(crate) mod roots;
pub(crate) mod section;

pub use curve::{BSpline, Vec2};
pub use fit::{FitSettings, SectionFit, fit_marked, fit_section};
pub use section::Section;

/// Why a curve could not be built from its parts.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SplineError {
    /// The degree is outside 1..=7.
    #[error("degree {degree} is not supported (use 1 to 7)")]
    Degree {
        /// The degree asked for.
        degree: usize,
    },
    /// A degree-p curve needs at least p + 1 control points.
    #[error("{count} control points are too few for degree {degree} (need at least {})", degree + 1)]
    TooFewControlPoints {
        /// Control points given.
        count: usize,
        /// Degree asked for.
        degree: usize,
    },
    /// The knot vector must have n + p + 2 entries.
    #[error("the knot vector has {found} entries, expected {expected}")]
    KnotCount {
        /// n + p + 2.
        expected: usize,
        /// What was given.
        found: usize,
    },
    /// A knot or control point is NaN or infinite.
    #[error("a knot or control point is not a finite number")]
    NonFinite,
    /// Knots must not decrease.
    #[error("the knots decrease")]
    KnotsDecrease,
    /// U_p = U_{n+1}: the curve would have no extent.
    #[error("the knot vector leaves the curve an empty domain")]
    EmptyDomain,
    /// A section needs at least one piece.
    #[error("a section needs at least one curve piece")]
    NoPieces,
}

/// Why a section could not be fitted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FitError {
    /// Fewer than two distinct points: there is no curve to fit.
    #[error("needs at least 2 distinct points, has {distinct}")]
    TooFewPoints {
        /// Distinct points found.
        distinct: usize,
    },
    /// A point coordinate is NaN or infinite.
    #[error("point {index} is not finite")]
    NonFinite {
        /// Index of the point.
        index: usize,
    },
    /// A knuckle index does not name an interior point.
    #[error("knuckle {index} is not an interior point (valid: 1 to {last})")]
    Knuckle {
        /// The knuckle index given.
        index: usize,
        /// The largest interior index.
        last: usize,
    },
    /// The least-squares system had no unique solution even with regularisation.
    #[error("the fit's linear system is singular; try fewer control points or more smoothing")]
    Singular,
    /// Hand-set control points do not make a valid curve.
    #[error("hand-set control points: {0}")]
    Control(SplineError),
}

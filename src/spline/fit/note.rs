//! What a fit tells its user: the notes on what it found or adjusted by itself, each naming
//! the points it is about and, where a mark would help, the mark to set. The fitter builds
//! them as data; the CLI and the editor render them (with the hull's unit) and offer the
//! suggested mark.

use std::fmt;

/// What kind of straight run of points a flat is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlatKind {
    /// On the section's lowest level: a flat of bottom (or of a transom's underside).
    Bottom,
    /// On the centreline, y = 0: a stem or stern profile.
    Centreline,
    /// At one half-breadth: a vertical run, the flat of side.
    Side,
    /// Three or more collinear points of any slope (a rise of floor, a straight flare).
    Straight,
}

impl FlatKind {
    /// How the notes describe it.
    pub fn describe(self) -> &'static str {
        match self {
            FlatKind::Bottom => "lie on the bottom (a flat of bottom)",
            FlatKind::Centreline => "lie on the centreline",
            FlatKind::Side => "lie at one half-breadth (a flat of side)",
            FlatKind::Straight => "lie on a straight line",
        }
    }

    /// The JSON spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            FlatKind::Bottom => "bottom",
            FlatKind::Centreline => "centreline",
            FlatKind::Side => "side",
            FlatKind::Straight => "straight",
        }
    }
}

/// A mark that would help the fit at one point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Suggestion {
    /// Mark point i as a knuckle (a corner: the section is C0 there).
    Knuckle(usize),
    /// Mark point i as a tangent point (smooth, but the curvature may jump: G1).
    Tangent(usize),
}

impl fmt::Display for Suggestion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Suggestion::Knuckle(i) => write!(f, "mark point {i} as a knuckle"),
            Suggestion::Tangent(i) => write!(f, "mark point {i} as a tangent point"),
        }
    }
}

/// How a curve fails to be fair, as the fairness check measures it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Defect {
    /// It bulges away from the chord of two consecutive points by more than a quarter of it.
    Bulge,
    /// It is much longer than the chord of two consecutive points: a loop.
    Loop,
    /// It runs backwards between two consecutive points: a hook.
    Hook,
    /// It bends back and forth more often than the points do.
    Wiggle,
    /// It dips this far below the lowest point.
    Below(f64),
    /// It rises this far above the highest point.
    Above(f64),
    /// It runs this far outboard of the widest point.
    Outboard(f64),
    /// It runs this far inboard of the narrowest point.
    Inboard(f64),
    /// It crosses the centreline, to y = −this.
    CrossesCentreline(f64),
}

/// Why a piece's smoothed curves gave way to its interpolant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NotSmoothed {
    /// None came within the tolerance.
    Tolerance,
    /// The last one within the tolerance was not fair: this defect between these two points
    /// (indices into the station's points).
    Unfair {
        /// What was wrong with it.
        defect: Defect,
        /// Where.
        between: (usize, usize),
    },
    /// Those within the tolerance were fair but changed the section's area by more than the
    /// tolerance allows: the last by `change`, where `allowed` was allowed (both relative to
    /// the interpolant's area).
    Area {
        /// The change of area, relative.
        change: f64,
        /// The change allowed, relative.
        allowed: f64,
    },
}

/// One note of a fit. `first..=last` and `point` are indices into the station's points.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum FitNote {
    /// The point repeats the one before it and is counted once.
    Repeated {
        /// The repeated point.
        point: usize,
    },
    /// A straight run of points, fitted as an exact straight piece.
    Flat {
        /// First point of the run.
        first: usize,
        /// Last point of the run.
        last: usize,
        /// What kind of run.
        kind: FlatKind,
    },
    /// A piece has too few points (and tangent conditions) for the degree.
    DegreeLowered {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
        /// The degree used.
        degree: usize,
    },
    /// More control points were asked than the piece's points allow.
    CountReduced {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
        /// The count asked for.
        asked: usize,
        /// The count used.
        used: usize,
    },
    /// Too few control points were asked for the degree: the degree was lowered.
    CountTooFewForDegree {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
        /// The count asked for.
        count: usize,
        /// The degree used.
        degree: usize,
    },
    /// The points are too unevenly spaced for uniform knots: the knots follow the points.
    KnotsPlaced {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
        /// The longest chord between consecutive points over the shortest.
        spacing_ratio: f64,
    },
    /// An interpolant whose parameters were chosen for the least curvature variation.
    LeastVariation {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
    },
    /// No smoothed curve would do: the points are interpolated.
    Interpolated {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
        /// What the smoothed curves lacked.
        why: NotSmoothed,
    },
    /// No fair curve kept the area of the interpolant; the closest fair one is used.
    AreaMissed {
        /// First point of the piece.
        first: usize,
        /// Last point of the piece.
        last: usize,
        /// Its largest point error.
        max_error: f64,
    },
    /// No smooth fit of the piece is fair within the tolerance: its points are joined by the
    /// shape-preserving curve, which never leaves their box (C1, tangent at the marks).
    ShapePreserving {
        /// First point of the stretch (where the smooth fit failed, or the whole piece).
        first: usize,
        /// Last point of the stretch.
        last: usize,
        /// What was wrong with the smooth fit there, where it was not only the tolerance.
        defect: Option<Defect>,
        /// The mark that would let a smooth fit through.
        suggestion: Option<Suggestion>,
    },
    /// The curve is not fair between these points (hand-set control points, or a count
    /// asked for).
    Unfair {
        /// First point of the stretch.
        first: usize,
        /// Last point of the stretch.
        last: usize,
        /// What is wrong.
        defect: Defect,
        /// The mark that would help.
        suggestion: Option<Suggestion>,
    },
    /// A tangent join could not be kept: the pieces meet at a corner there.
    TangentDropped {
        /// The point.
        point: usize,
        /// How far the two sides' directions differ, in degrees.
        degrees: f64,
    },
    /// The points turn sharply at an unmarked point: it may be a knuckle.
    SharpTurn {
        /// The point.
        point: usize,
        /// The turn of the points' polyline there, in degrees.
        degrees: f64,
    },
    /// Hand-set control points too few for the degree.
    HandSetDegree {
        /// The control points of the piece.
        count: usize,
        /// The degree used.
        degree: usize,
    },
}

impl FitNote {
    /// The first and last point of the stretch of the section the note is about.
    pub fn points(&self) -> Option<(usize, usize)> {
        use FitNote::*;
        match *self {
            Repeated { point } | TangentDropped { point, .. } | SharpTurn { point, .. } => {
                Some((point, point))
            }
            Flat { first, last, .. }
            | DegreeLowered { first, last, .. }
            | CountReduced { first, last, .. }
            | CountTooFewForDegree { first, last, .. }
            | KnotsPlaced { first, last, .. }
            | LeastVariation { first, last }
            | Interpolated { first, last, .. }
            | AreaMissed { first, last, .. }
            | ShapePreserving { first, last, .. }
            | Unfair { first, last, .. } => Some((first, last)),
            HandSetDegree { .. } => None,
        }
    }

    /// The mark the note suggests, if any.
    pub fn suggestion(&self) -> Option<Suggestion> {
        match *self {
            FitNote::ShapePreserving { suggestion, .. } | FitNote::Unfair { suggestion, .. } => {
                suggestion
            }
            FitNote::TangentDropped { point, .. } | FitNote::SharpTurn { point, .. } => {
                Some(Suggestion::Knuckle(point))
            }
            _ => None,
        }
    }

    /// Whether the note reports a problem the user should look at (rather than something the
    /// fit found or adjusted as it should, or a mark it suggests where the points turn
    /// sharply).
    pub fn is_warning(&self) -> bool {
        matches!(
            self,
            FitNote::Unfair { .. }
                | FitNote::ShapePreserving { .. }
                | FitNote::TangentDropped { .. }
                | FitNote::AreaMissed { .. }
        )
    }

    /// The note in words, lengths given in `unit` (e.g. "m"; empty for none).
    pub fn describe(&self, unit: &str) -> String {
        use FitNote::*;
        let len = |v: f64| {
            if unit.is_empty() {
                short(v)
            } else {
                format!("{} {unit}", short(v))
            }
        };
        let with = |text: String, s: Option<Suggestion>| match s {
            Some(s) => format!("{text}: {s}"),
            None => text,
        };
        match *self {
            Repeated { point } => {
                format!("point {point} repeats point {}; counted once", point - 1)
            }
            Flat { first, last, kind } => format!(
                "points {first} to {last} {}: fitted as an exact straight piece",
                kind.describe()
            ),
            DegreeLowered {
                first,
                last,
                degree,
            } => format!(
                "points {first} to {last}: too few for the degree, lowered to {degree}{}",
                if degree == 1 {
                    " (a straight line)"
                } else {
                    ""
                }
            ),
            CountReduced {
                first,
                last,
                asked,
                used,
            } => format!(
                "points {first} to {last}: {asked} control points asked, but they allow {used}: \
                 using {used}"
            ),
            CountTooFewForDegree {
                first,
                last,
                count,
                degree,
            } => format!(
                "points {first} to {last}: {count} control points are too few for the degree: \
                 degree lowered to {degree}"
            ),
            KnotsPlaced {
                first,
                last,
                spacing_ratio,
            } => format!(
                "points {first} to {last} are too unevenly spaced for uniform knots (chords \
                 differ {spacing_ratio:.1}-fold): the knots follow the points"
            ),
            LeastVariation { first, last } => format!(
                "points {first} to {last} are too unevenly spaced for uniform knots: the \
                 interpolant takes the parameters of least curvature variation"
            ),
            Interpolated { first, last, why } => match why {
                NotSmoothed::Tolerance => format!(
                    "points {first} to {last} are interpolated: no smoothed fit meets the \
                     tolerance"
                ),
                NotSmoothed::Unfair {
                    defect,
                    between: (a, b),
                } => format!(
                    "points {first} to {last} are interpolated: a smoothed fit within the \
                     tolerance {} between points {a} and {b}",
                    defect_text(defect, &len)
                ),
                NotSmoothed::Area { change, allowed } => format!(
                    "points {first} to {last} are interpolated: the smoothed fits within the \
                     tolerance change the area by {} % ({} % allowed)",
                    short(100.0 * change),
                    short(100.0 * allowed)
                ),
            },
            AreaMissed {
                first,
                last,
                max_error,
            } => format!(
                "points {first} to {last}: no fair curve keeps the area of the interpolating \
                 one; the closest is {} from a point",
                len(max_error)
            ),
            ShapePreserving {
                first,
                last,
                defect,
                suggestion,
            } => with(
                match defect {
                    Some(defect) => format!(
                        "a smooth fit {} between points {first} and {last}, so the piece is \
                         joined by a shape-preserving curve instead",
                        defect_text(defect, &len)
                    ),
                    None => format!(
                        "points {first} to {last}: no fair smooth curve meets the tolerance, so \
                         they are joined by a shape-preserving curve"
                    ),
                },
                suggestion,
            ),
            Unfair {
                first,
                last,
                defect,
                suggestion,
            } => with(
                format!(
                    "the curve {} between points {first} and {last}",
                    defect_text(defect, &len)
                ),
                suggestion,
            ),
            TangentDropped { point, degrees } => format!(
                "point {point} cannot be a tangent point: the section turns by {degrees:.0}° \
                 there, so it is a corner (mark it as a knuckle)"
            ),
            SharpTurn { point, degrees } => format!(
                "the points turn by {degrees:.0}° at point {point}: mark it as a knuckle if the \
                 section has a chine there"
            ),
            HandSetDegree { count, degree } => {
                format!("{count} hand-set control points: degree lowered to {degree}")
            }
        }
    }
}

impl fmt::Display for FitNote {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe(""))
    }
}

fn defect_text(defect: Defect, len: &dyn Fn(f64) -> String) -> String {
    match defect {
        Defect::Bulge => "bulges away from the points".to_owned(),
        Defect::Loop => "loops".to_owned(),
        Defect::Hook => "hooks back".to_owned(),
        Defect::Wiggle => "wiggles more than the points do".to_owned(),
        Defect::Below(d) => format!("dips {} below the lowest point", len(d)),
        Defect::Above(d) => format!("rises {} above the highest point", len(d)),
        Defect::Outboard(d) => format!("runs {} outboard of the widest point", len(d)),
        Defect::Inboard(d) => format!("runs {} inboard of the narrowest point", len(d)),
        Defect::CrossesCentreline(d) => format!("crosses the centreline by {}", len(d)),
    }
}

/// A length or weight in 3 significant digits, without trailing zeros.
fn short(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor();
    if !(-4.0..6.0).contains(&mag) {
        return format!("{v:.2e}");
    }
    let decimals = (2.0 - mag).max(0.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn notes_name_their_points_and_unit() {
        let dip = FitNote::Unfair {
            first: 0,
            last: 1,
            defect: Defect::Below(0.2912),
            suggestion: Some(Suggestion::Tangent(1)),
        };
        assert_eq!(
            dip.describe("m"),
            "the curve dips 0.291 m below the lowest point between points 0 and 1: mark point 1 \
             as a tangent point"
        );
        assert_eq!(dip.points(), Some((0, 1)));
        assert_eq!(dip.suggestion(), Some(Suggestion::Tangent(1)));
        assert!(dip.is_warning());
        let flat = FitNote::Flat {
            first: 4,
            last: 8,
            kind: FlatKind::Side,
        };
        assert!(!flat.is_warning());
        assert!(
            flat.to_string()
                .contains("points 4 to 8 lie at one half-breadth")
        );
    }

    #[test]
    fn short_numbers() {
        assert_eq!(short(0.2912), "0.291");
        assert_eq!(short(12.0), "12");
        assert_eq!(short(1.5e-5), "1.50e-5");
        assert_eq!(short(123456.0), "123456");
    }
}

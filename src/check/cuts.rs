//! The buttocks and diagonals of a table of offsets: longitudinal lines that are no row of
//! the table, cut from the stations' fitted sections.
//!
//! A buttock is the plane at one half-breadth y = b, a diagonal the plane through a line of
//! the body plan inclined to both axes, extended along x. Each station's fitted section
//! ([`crate::fitted::fit_station`], the same curve the section reference and the TUI use)
//! crosses a cut at one point; its ordinate s along the cut (the height z for a buttock, the
//! distance from the diagonal's start for a diagonal) is a fair function of x on a true
//! hull. The sections are cut with [`Section::crossings`], the waterline cutter of the
//! hydrostatics, after mapping each piece's control points into the cut's own frame (an
//! affine map: the curve in the new frame is exactly the transformed curve).
//!
//! Where waterlines cross the bottom and the bilge they cross the sections flatly, and a
//! point between two rows of the table is on no waterline at all; buttocks cross the bottom
//! steeply, and diagonals are drawn roughly normal to the bilge, so they see those points
//! well.
//!
//! A station takes part in a cut only where its section crosses it *cleanly*: exactly once,
//! not at a knuckle, and at an angle of at least [`MIN_CROSSING_ANGLE`] (a tangent or a
//! grazing crossing moves too far for a small change of the section). A crossing belongs to
//! the point of the table nearest it along the girth, with a weight from 1 (on the point)
//! down to 1/2 (half-way to the next one): how much of a change of that point moves it.

use super::lines::trim;
use super::section::MIN_CROSSING_ANGLE;
use crate::spline::{BSpline, Section, SectionFit};

/// The buttocks, as fractions of the table's largest half-breadth b.
pub(crate) const BUTTOCKS: [f64; 3] = [0.25, 0.5, 0.75];

/// The diagonals' heights on the centreline above the lowest point of the table, as
/// fractions of b, every tenth from 0.6 to 1.4 (a diagonal every 0.07 b across the bilge, so
/// that most bilge points own a crossing). From there they run down and outboard at 45°: the
/// one from b meets a round bilge of any radius at its 45° point, normal to it.
pub(crate) const DIAGONALS: [f64; 9] = [0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4];

/// A crossing within this fraction of its girth interval from a knuckle is at the knuckle.
const AT_KNUCKLE: f64 = 0.25;

/// What a cut is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum CutKind {
    /// The buttock at this half-breadth.
    Buttock(f64),
    /// The diagonal of this number (1 the lowest).
    Diagonal(usize),
}

/// A buttock or diagonal: a line of the body plan, extended along x.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Cut {
    /// What it is, for its name.
    pub kind: CutKind,
    /// The point `[y, z]` of ordinate 0.
    pub origin: [f64; 2],
    /// Its unit direction `[y, z]`.
    pub dir: [f64; 2],
}

impl Cut {
    /// The cut's name in reports: "buttock 2.5", "diagonal 1".
    pub(crate) fn describe(&self) -> String {
        match self.kind {
            CutKind::Buttock(y) => format!("buttock {}", trim(y)),
            CutKind::Diagonal(k) => format!("diagonal {k}"),
        }
    }

    /// The frame coordinates of a body-plan point: its ordinate along the cut, and its signed
    /// distance from it.
    pub(crate) fn frame(&self, p: [f64; 2]) -> [f64; 2] {
        let (o, d) = (self.origin, self.dir);
        let (dy, dz) = (p[0] - o[0], p[1] - o[1]);
        [d[0] * dy + d[1] * dz, d[0] * dz - d[1] * dy]
    }

    /// The body-plan point at ordinate s.
    #[cfg(test)]
    pub(crate) fn at(&self, s: f64) -> [f64; 2] {
        [
            self.origin[0] + s * self.dir[0],
            self.origin[1] + s * self.dir[1],
        ]
    }
}

/// A value rounded to two significant figures of `scale`, in half steps (b = 10 gives
/// 2.5, 5 and 7.5; b = 11 gives 3, 5.5 and 8.5): a name a user can find in the body plan.
fn nice(v: f64, scale: f64) -> f64 {
    let step = 0.5 * 10f64.powf(scale.log10().floor() - 1.0);
    let r = (v / step).round() * step;
    // As the decimal number of that many places, so that it prints short.
    let d = (-step.log10().floor()).max(0.0) as i32 + 1;
    let f = 10f64.powi(d);
    (r * f).round() / f
}

/// The cuts of a table: [`BUTTOCKS`] and [`DIAGONALS`] of its largest half-breadth b (none for
/// a table without breadth).
pub(crate) fn plan(points: &[Vec<[f64; 2]>]) -> Vec<Cut> {
    let b = points.iter().flatten().map(|p| p[0]).fold(0.0, f64::max);
    let z0 = points
        .iter()
        .flatten()
        .map(|p| p[1])
        .fold(f64::INFINITY, f64::min);
    if !(b > 0.0 && b.is_finite() && z0.is_finite()) {
        return Vec::new();
    }
    let mut cuts: Vec<Cut> = BUTTOCKS
        .iter()
        .map(|f| {
            let y = nice(f * b, b);
            Cut {
                kind: CutKind::Buttock(y),
                origin: [y, 0.0],
                dir: [0.0, 1.0],
            }
        })
        .collect();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for (k, f) in DIAGONALS.iter().enumerate() {
        cuts.push(Cut {
            kind: CutKind::Diagonal(k + 1),
            origin: [0.0, nice(z0 + f * b, b)],
            dir: [h, -h],
        });
    }
    cuts
}

/// Where a station's section crosses a cut cleanly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Crossing {
    /// The ordinate along the cut.
    pub s: f64,
    /// The section's unit normal there (outboard, for a section keel to deck).
    pub normal: [f64; 2],
    /// n · d: how far a move of the section along its normal moves the crossing along the
    /// cut (divided by this).
    pub cos: f64,
    /// The point nearest the crossing along the girth (`None` for the section's first and
    /// last points and knuckles, whose lines see them), and its weight (1/2 to 1).
    pub point: Option<(usize, f64)>,
}

/// Where the fitted section `fit` of a station's `points` (their girth parameters in
/// `fit.params`, knuckles at `knuckles`) crosses `cut` cleanly: once, not at a knuckle, not
/// at an end and not on the flat of bottom, at an angle of at least [`MIN_CROSSING_ANGLE`].
pub(crate) fn crossing(
    fit: &SectionFit,
    points: &[[f64; 2]],
    knuckles: &[usize],
    cut: &Cut,
) -> Option<Crossing> {
    if points.len() != fit.params.len() || points.len() < 2 {
        return None;
    }
    let section = &fit.section;
    // The section in the cut's frame: [ordinate, distance]; it crosses where distance = 0.
    let pieces: Vec<BSpline> = section
        .pieces()
        .iter()
        .map(|p| {
            let control = p.control().iter().map(|&c| cut.frame(c)).collect();
            BSpline::new(p.degree(), p.knots().to_vec(), control)
        })
        .collect::<Result<_, _>>()
        .ok()?;
    let framed = Section::new(pieces).ok()?;
    let found = framed.crossings(0.0);
    let [c] = found.as_slice() else {
        return None;
    };
    let (lo, hi) = framed.param_range();
    if c.direction == 0.0 || c.t <= lo + 1e-9 || c.t >= hi - 1e-9 {
        return None;
    }
    let [_, d, _] = section.derivs(c.t);
    let speed = d[0].hypot(d[1]);
    if !(speed > 0.0) {
        return None;
    }
    let tangent = [d[0] / speed, d[1] / speed];
    let normal = [tangent[1], -tangent[0]];
    let cos = normal[0] * cut.dir[0] + normal[1] * cut.dir[1];
    if cos.abs() < MIN_CROSSING_ANGLE.sin() {
        return None;
    }
    // The girth interval of the crossing, between points j and j + 1.
    let params = &fit.params;
    let j = params.windows(2).position(|w| {
        let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
        a <= c.t && c.t <= b
    })?;
    let span = params[j + 1] - params[j];
    let f = if span.abs() > 0.0 {
        ((c.t - params[j]) / span).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if (knuckles.contains(&j) && f < AT_KNUCKLE)
        || (knuckles.contains(&(j + 1)) && f > 1.0 - AT_KNUCKLE)
    {
        return None;
    }
    // On the flat of bottom (both points at the keel's height) the cut's ordinate is
    // trivially fair, and jumps where the flat ends between stations.
    let keel = points[0][1];
    let tol = 1e-9 * (points[j][0].abs() + points[j + 1][0].abs() + keel.abs()).max(1.0);
    if (points[j][1] - keel).abs() <= tol && (points[j + 1][1] - keel).abs() <= tol {
        return None;
    }
    let (near, weight) = if f <= 0.5 { (j, 1.0 - f) } else { (j + 1, f) };
    let last = params.len() - 1;
    let point = (near != 0 && near != last && !knuckles.contains(&near)).then_some((near, weight));
    Some(Crossing {
        s: c.y,
        normal,
        cos,
        point,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spline::{FitSettings, fit_marked};

    /// A round-bilge midship section: flat bottom to y = b - r, a quarter circle of radius r,
    /// a vertical side to z = 2b, sampled every `step` along the girth.
    fn midship(b: f64, r: f64, n: usize) -> Vec<[f64; 2]> {
        let flat = b - r;
        let arc = 0.5 * std::f64::consts::PI * r;
        let side = 2.0 * b - r;
        let girth = flat + arc + side;
        (0..=n)
            .map(|k| {
                let g = girth * k as f64 / n as f64;
                if g <= flat {
                    [g, 0.0]
                } else if g <= flat + arc {
                    let a = (g - flat) / r;
                    [flat + r * a.sin(), r - r * a.cos()]
                } else {
                    [b, r + (g - flat - arc)]
                }
            })
            .collect()
    }

    fn fit(points: &[[f64; 2]], knuckles: &[usize]) -> SectionFit {
        fit_marked(points, knuckles, &[], &FitSettings::default()).expect("the section fits")
    }

    #[test]
    fn names_round_to_what_a_body_plan_shows() {
        let cuts = plan(&[vec![[0.0, 0.0], [10.0, 5.0]]]);
        let names: Vec<String> = cuts.iter().map(Cut::describe).collect();
        assert_eq!(
            names,
            [
                "buttock 2.5",
                "buttock 5",
                "buttock 7.5",
                "diagonal 1",
                "diagonal 2",
                "diagonal 3",
                "diagonal 4",
                "diagonal 5",
                "diagonal 6",
                "diagonal 7",
                "diagonal 8",
                "diagonal 9"
            ]
        );
        let cuts = plan(&[vec![[0.0, 0.0], [11.0, 5.0]]]);
        assert_eq!(cuts[0].kind, CutKind::Buttock(3.0), "{cuts:?}");
        assert_eq!(cuts[2].kind, CutKind::Buttock(8.5), "{cuts:?}");
        assert_eq!(cuts[7].origin, [0.0, 11.0], "{cuts:?}");
        // In millimetres the same hull gives the same lines.
        let cuts = plan(&[vec![[0.0, 0.0], [11000.0, 5000.0]]]);
        assert_eq!(cuts[1].kind, CutKind::Buttock(5500.0), "{cuts:?}");
    }

    #[test]
    fn the_middle_diagonal_meets_a_round_bilge_at_its_45_degree_point_normal_to_it() {
        let (b, r) = (10.0, 2.2);
        let pts = midship(b, r, 40);
        let cuts = plan(std::slice::from_ref(&pts));
        let diag = cuts
            .iter()
            .find(|c| c.kind == CutKind::Diagonal(5))
            .unwrap();
        let c = crossing(&fit(&pts, &[]), &pts, &[], diag).expect("a clean crossing");
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let exact = [b - r + r * h, r - r * h];
        let at = diag.at(c.s);
        let miss = (at[0] - exact[0]).hypot(at[1] - exact[1]);
        assert!(
            miss < 2e-3,
            "crossing at {at:?}, the bilge's 45° point {exact:?}"
        );
        assert!(
            (c.cos.abs() - 1.0).abs() < 1e-3,
            "the diagonal meets the bilge at n·d = {} (1 is normal)",
            c.cos
        );
        let (j, w) = c.point.expect("a bilge point owns it");
        assert!(pts[j][1] > 0.0 && pts[j][1] < r, "point {j} {:?}", pts[j]);
        assert!((0.5..=1.0).contains(&w), "weight {w}");
    }

    #[test]
    fn a_buttock_gives_the_bilge_height_and_a_flat_crossing_is_refused() {
        let (b, r) = (10.0, 2.2);
        let pts = midship(b, r, 40);
        let f = fit(&pts, &[]);
        let y = 9.0;
        let buttock = Cut {
            kind: CutKind::Buttock(y),
            origin: [y, 0.0],
            dir: [0.0, 1.0],
        };
        let c = crossing(&f, &pts, &[], &buttock).expect("the bilge crosses y = 9 once");
        let exact = r - (r * r - (y - (b - r)).powi(2)).sqrt();
        assert!(
            (c.s - exact).abs() < 2e-3,
            "buttock height {} where the circle gives {exact}",
            c.s
        );
        // y = 10 runs along the side: tangent, no clean crossing.
        let side = Cut {
            kind: CutKind::Buttock(b),
            origin: [b, 0.0],
            dir: [0.0, 1.0],
        };
        assert_eq!(crossing(&f, &pts, &[], &side), None);
        // A waterline-like diagonal through the flat bottom crosses it at 0°: refused.
        let flat = Cut {
            kind: CutKind::Diagonal(9),
            origin: [0.0, 0.0],
            dir: [1.0, 0.0],
        };
        assert_eq!(crossing(&f, &pts, &[], &flat), None);
    }

    #[test]
    fn a_crossing_at_a_knuckle_is_refused_and_a_moved_point_moves_its_crossing() {
        // A hard-chine section: a straight bottom rising to the chine at (4, 1.5), a side.
        let pts: Vec<[f64; 2]> = vec![[0.0, 0.0], [2.0, 0.75], [4.0, 1.5], [4.3, 3.0], [4.6, 4.5]];
        let diag = Cut {
            kind: CutKind::Diagonal(1),
            origin: [0.0, 5.5],
            dir: [
                std::f64::consts::FRAC_1_SQRT_2,
                -std::f64::consts::FRAC_1_SQRT_2,
            ],
        };
        let f = fit(&pts, &[2]);
        assert_eq!(
            crossing(&f, &pts, &[2], &diag),
            None,
            "the diagonal passes the chine (it meets z = 5.5 - y at y = 4.0)"
        );
        // A diagonal through the middle of the bottom is clean, owned by point 1.
        let low = Cut {
            origin: [0.0, 2.75],
            ..diag
        };
        let c = crossing(&f, &pts, &[2], &low).expect("clean");
        let (j, w) = c.point.expect("point 1 owns it");
        assert_eq!(j, 1, "{c:?}");
        // Raising point 1 by 0.1 moves the crossing along the diagonal by about
        // w * 0.1 * n_z / (n · d).
        let mut moved = pts.clone();
        moved[1][1] += 0.1;
        let c2 = crossing(&fit(&moved, &[2]), &moved, &[2], &low).expect("clean");
        let expect = w * 0.1 * c.normal[1] / c.cos;
        assert!(
            (c2.s - c.s - expect).abs() < 0.3 * expect.abs(),
            "moved {} along the diagonal, {expect} expected",
            c2.s - c.s
        );
    }
}

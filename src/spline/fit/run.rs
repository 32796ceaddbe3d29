//! One curved piece of a section being fitted, and one candidate curve for it.

use super::FitSettings;
use super::fairness::{Fairness, Fault};
use super::kkt::{LeastSquares, Penalty};
use super::note::Defect;
use crate::geom::{Vec2, dot};
use crate::spline::curve::BSpline;
use crate::spline::nearest::{nearest_all, project_all};

/// Newton steps per point in one reparameterization step: the outer iteration converges
/// only linearly, so polishing every projection to round-off there is wasted work.
pub(super) const REPARAM_NEWTON_STEPS: usize = 2;

/// The accuracy of closest points, relative to the section's size.
const NEAREST_ACCURACY_RELATIVE: f64 = 1e-13;

/// The distinct points of one curved piece, with what every curve tried for it is checked
/// against.
#[derive(Clone, Copy)]
pub(super) struct Run<'a> {
    pub q: &'a [Vec2],
    /// The points' parameters by the settings' parameterization, where every count's first
    /// curve starts.
    pub params: &'a [f64],
    pub degree: usize,
    pub settings: &'a FitSettings,
    /// The smoothing weight solved with.
    pub mu: f64,
    /// The unit directions the piece must leave and arrive along (tangent joins).
    pub tangents: [Option<Vec2>; 2],
    /// The section's bounding-box diagonal, which tolerances are relative to.
    pub size: f64,
    pub fairness: &'a Fairness,
}

impl Run<'_> {
    /// How many tangent conditions the piece has.
    pub(super) fn tangent_count(&self) -> usize {
        self.tangents.iter().flatten().count()
    }

    /// Which ends have a tangent condition.
    pub(super) fn tangent_ends(&self) -> [bool; 2] {
        self.tangents.map(|t| t.is_some())
    }

    /// The most control points the piece can take: one per point and per tangent condition
    /// (the interpolant).
    pub(super) fn max_count(&self) -> usize {
        self.q.len() + self.tangent_count()
    }

    /// The absolute accuracy of closest points.
    pub(super) fn accuracy(&self) -> f64 {
        NEAREST_ACCURACY_RELATIVE * self.size
    }

    /// The least-squares problem at parameters u with these knots and penalty.
    pub(super) fn problem<'b>(
        &'b self,
        u: &'b [f64],
        knots: &'b [f64],
        penalty: Penalty,
    ) -> LeastSquares<'b> {
        LeastSquares {
            q: self.q,
            u,
            degree: self.degree,
            knots,
            count: knots.len() - self.degree - 1,
            mu: self.mu,
            penalty,
            tangents: self.tangents,
        }
    }

    /// The fairness check at u, where the curve's points are `points`, plus the tangent joins
    /// left and arrived at along their direction (the constraint fixes the line, not the
    /// sense).
    pub(super) fn check(&self, curve: &BSpline, u: &[f64], points: &[Vec2]) -> Result<(), Fault> {
        let (a, b) = curve.domain();
        let last = u.len() - 1;
        for (t, (at, between)) in self
            .tangents
            .iter()
            .zip([(a, (0, 1)), (b, (last - 1, last))])
        {
            if let Some(t) = t
                && !(dot(curve.derivs(at)[1], *t) > 0.0)
            {
                return Err(Fault {
                    defect: Defect::Hook,
                    between,
                });
            }
        }
        self.fairness.check_at(curve, u, points)
    }
}

/// Where a candidate's curve came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Start {
    /// The settings' knots and parameterization.
    AsSet,
    /// Knots placed where the points are: the points were too unevenly spaced for the
    /// settings' knots (`uneven`), or the curve at those knots was not fair.
    KnotsPlaced { uneven: bool },
    /// An interpolant's parameters of least curvature variation.
    LeastVariation,
    /// The shape-preserving interpolant.
    ShapePreserving,
}

/// One curve fitted to a run with a fixed degree, knots and control-point count.
#[derive(Clone)]
pub(super) struct Candidate {
    pub curve: BSpline,
    /// The parameters `curve` was fitted at.
    pub fitted_at: Vec<f64>,
    /// Closest-point parameters of the run's points on `curve`.
    pub params: Vec<f64>,
    /// Squared distances at those parameters.
    pub sq_errors: Vec<f64>,
    pub iterations: usize,
    pub start: Start,
    pub penalty: Penalty,
    /// The fairness check's verdict.
    pub fairness: Result<(), Fault>,
}

impl Candidate {
    /// A candidate for `curve` fitted at u: its closest points (a few Newton steps) and its
    /// fairness.
    pub(super) fn new(
        run: &Run<'_>,
        curve: BSpline,
        u: Vec<f64>,
        start: Start,
        penalty: Penalty,
    ) -> Self {
        let n = run.q.len();
        let (mut params, mut sq_errors) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let mut at_u = Vec::with_capacity(n);
        project_all(
            &curve,
            run.q,
            &u,
            REPARAM_NEWTON_STEPS,
            run.accuracy(),
            |p| {
                params.push(p.u);
                sq_errors.push(p.sq_error);
                at_u.push(p.at_guess);
            },
        );
        let fairness = run.check(&curve, &u, &at_u);
        Candidate {
            curve,
            fitted_at: u,
            params,
            sq_errors,
            iterations: 0,
            start,
            penalty,
            fairness,
        }
    }

    /// Whether the curve passed the fairness check.
    pub(super) fn sound(&self) -> bool {
        self.fairness.is_ok()
    }

    pub(super) fn sum_sq(&self) -> f64 {
        self.sq_errors.iter().sum()
    }

    pub(super) fn max_error(&self) -> f64 {
        self.sq_errors.iter().fold(0.0f64, |a, &e| a.max(e)).sqrt()
    }

    /// The errors at the exact closest points of the curve, which are what the RMS and the
    /// largest error are reported at.
    pub(super) fn finish(&mut self, run: &Run<'_>) {
        let (params, sq_errors) = nearest_all(&self.curve, run.q, &self.params, run.accuracy());
        self.params = params;
        self.sq_errors = sq_errors;
    }
}

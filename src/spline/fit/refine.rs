//! Closest-point reparameterization: each interior point's parameter moves to its closest
//! point on the curve, and the curve is refitted at the new parameters with the same knots.

use super::kkt::solve_curve;
use super::run::{Candidate, REPARAM_NEWTON_STEPS, Run};
use crate::spline::FitError;
use crate::spline::nearest::project_all;

/// Relative RMS improvement below which the reparameterization stops.
pub const REPARAM_MIN_IMPROVEMENT: f64 = 5e-3;

/// Over-relaxation of the parameter correction: the next fit uses
/// u + ω (projection − u). Closest-point correction converges linearly and slowly where the
/// curve must bend between sparse points; ω ≈ 1.8 roughly halves the steps. A step that
/// does not improve the RMS is retried without it.
const OVER_RELAXATION: f64 = 1.8;

/// Reparameterizes by closest points and refits, up to `max_steps` steps in all (counting
/// those already taken), until the RMS improves by less than `min_improvement` (relative)
/// or, with `done`, until that says the fit is good enough. The best sound curve seen is
/// kept, so the RMS never grows; a step that the fairness check refuses ends the refinement
/// once it has been retried without over-relaxation (the same step would be refused again).
pub(super) fn refine(
    fit: &mut Candidate,
    run: &Run<'_>,
    max_steps: usize,
    min_improvement: f64,
    done: Option<&dyn Fn(&Candidate) -> bool>,
) -> Result<(), FitError> {
    let q = run.q;
    // Below this the points are interpolated to round-off: nothing left to refine.
    let floor = (1e-10 * run.size).powi(2) * q.len() as f64;
    let (a, b) = fit.curve.domain();
    let mut omega = OVER_RELAXATION;
    // A step's parameters, projections and points, kept from step to step (and swapped with
    // the candidate's where a step is taken).
    let n = q.len();
    let mut next = Vec::with_capacity(n);
    let (mut params, mut sq_errors) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut points = Vec::with_capacity(n);
    while fit.iterations < max_steps {
        let old = fit.sum_sq();
        if old <= floor || done.is_some_and(|d| d(fit)) {
            break;
        }
        fit.iterations += 1;
        let last = q.len() - 1;
        next.clear();
        next.extend(
            fit.fitted_at
                .iter()
                .zip(&fit.params)
                .enumerate()
                .map(|(j, (&u, &p))| {
                    if j == 0 || j == last {
                        p
                    } else {
                        (u + omega * (p - u)).clamp(a, b)
                    }
                }),
        );
        let curve = solve_curve(&run.problem(&next, fit.curve.knots(), fit.penalty))?;
        params.clear();
        sq_errors.clear();
        points.clear();
        project_all(
            &curve,
            q,
            &next,
            REPARAM_NEWTON_STEPS,
            run.accuracy(),
            |p| {
                params.push(p.u);
                sq_errors.push(p.sq_error);
                points.push(p.point);
            },
        );
        let new: f64 = sq_errors.iter().sum();
        // Compare RMS values (square roots of the sums).
        let improvement = 1.0 - (new / old).sqrt();
        let verdict = if new < old {
            Some(run.check(&curve, &params, &points))
        } else {
            None
        };
        match verdict {
            Some(Ok(())) => {
                fit.curve = curve;
                std::mem::swap(&mut fit.fitted_at, &mut next);
                std::mem::swap(&mut fit.params, &mut params);
                std::mem::swap(&mut fit.sq_errors, &mut sq_errors);
                fit.fairness = Ok(());
            }
            _ if omega > 1.0 => {
                omega = 1.0;
                continue;
            }
            Some(Err(_)) => break,
            None => {}
        }
        if !(improvement >= min_improvement) {
            break;
        }
    }
    Ok(())
}

/// Refines a candidate through all its reparameterization steps and measures its final
/// errors.
pub(super) fn complete(fit: &mut Candidate, run: &Run<'_>) -> Result<(), FitError> {
    refine(
        fit,
        run,
        run.settings.reparam_steps(),
        REPARAM_MIN_IMPROVEMENT,
        None,
    )?;
    fit.finish(run);
    Ok(())
}

//! The section reference: where a station's own fitted curve, fitted without the point, says
//! the point should be (leave-one-out).

use crate::fitted::fit_station;
use crate::hull::{Hull, Station};
use crate::spline::Section;

/// The smallest angle (radians) between a section and the cut through the point for the
/// crossing to locate the point: flatter crossings move too far for a small change of shape.
pub(crate) const MIN_CROSSING_ANGLE: f64 = 0.35;

/// How the point is compared with the curve fitted without it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Measure {
    /// The half-breadth of the curve at the point's height.
    Breadth,
    /// The signed distance to the curve along this unit normal.
    Normal([f64; 2]),
}

/// The point's offset from its station's curve fitted without it, in the measure's terms
/// (typed y minus the curve's y, or the signed normal distance); `None` where the section
/// cannot say: an end point or a knuckle (the curve without it would round the corner), a
/// station with hand-set control points, a fit that fails, or a curve crossing the point's
/// height too flatly to locate it.
pub(crate) fn offset(
    hull: &Hull,
    index: usize,
    points: &[[f64; 2]],
    point: usize,
    measure: Measure,
) -> Option<f64> {
    let station = hull.stations.get(index)?;
    if point == 0
        || point + 1 >= points.len()
        || station.hand.is_some()
        || station.knuckles.contains(&point)
    {
        return None;
    }
    let shift = |marks: &[usize]| -> Vec<usize> {
        marks
            .iter()
            .filter(|&&k| k != point)
            .map(|&k| if k > point { k - 1 } else { k })
            .collect()
    };
    let mut rest = points.to_vec();
    let q = rest.remove(point);
    let loo = Station {
        points: rest,
        knuckles: shift(&station.knuckles),
        tangents: shift(&station.tangents),
        hand: None,
        ..station.clone()
    };
    let fit = fit_station(&loo, &hull.fit_settings(index)).ok()?;
    // The curve between the point's neighbours (now points - 1 and points).
    let (t0, t1) = (fit.params[point - 1], fit.params[point]);
    match measure {
        Measure::Breadth => breadth_between(&fit.section, q[1], t0, t1).map(|y| q[0] - y),
        Measure::Normal(n) => {
            let (t, _) = fit.section.nearest(q);
            let c = fit.section.point(t);
            Some((q[0] - c[0]) * n[0] + (q[1] - c[1]) * n[1])
        }
    }
}

/// The half-breadth where the section crosses height z between parameters t0 and t1 (the
/// nearest crossing to that stretch), if it crosses steeply enough to say.
fn breadth_between(section: &Section, z: f64, t0: f64, t1: f64) -> Option<f64> {
    let (lo, hi) = (t0.min(t1), t0.max(t1));
    let gap = |t: f64| (lo - t).max(t - hi).max(0.0);
    let best = section
        .crossings(z)
        .into_iter()
        .min_by(|a, b| gap(a.t).total_cmp(&gap(b.t)))?;
    if gap(best.t) > (hi - lo).max(1e-9) {
        return None;
    }
    let [_, d, _] = section.derivs(best.t);
    let speed = d[0].hypot(d[1]);
    (speed > 0.0 && d[1].abs() / speed >= MIN_CROSSING_ANGLE.sin()).then_some(best.y)
}

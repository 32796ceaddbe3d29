//! The buttocks and diagonals as references of the check ([`super::cuts`] has their
//! geometry).
//!
//! At each station the crossing's ordinate is predicted from the two nearest stations on
//! each side that cross the cut cleanly (Lagrange, as on the other lines, with at most one
//! station missing between two of them: "where the table is dense enough"); the residual is
//! measured against the robust scale (1.4826 × the median) of the same prediction at up to
//! [`CUT_WINDOW`] stations on each side, with the station's crossing replaced by its
//! prediction, and never below the table's rounding seen along the cut. A cut with fewer
//! than three such neighbours around a station says nothing there.
//!
//! The cuts are consulted only where the point's section is at least [`FLAT_ENOUGH`] from
//! the vertical (the bottom and the bilge, where waterlines cross it flatly), for two kinds
//! of point:
//!
//! - a point on no longitudinal line (between two rows of the table, or in a table whose
//!   bilge points are spaced along the girth and whose stations differ in layout, so that
//!   it has no girth line) that owns its station's crossing: the cut is its line. Its fair
//!   value is the change of its coordinate that most moves it along its normal (y on the
//!   bilge's side, z towards the bottom) which makes its station's crossing fair again,
//!   found by refitting the station (secant steps); a point whose change does not make the
//!   crossing fair does not explain it and is left alone. The ends of lines stay
//!   uncompared, as the lines leave them. A crossing also moves unfairly where the hull
//!   changes shape between stations (where the flat of bottom ends, where the bilge radius
//!   changes), which the neighbouring cuts see alike, so such a point needs its section to
//!   agree before it is reported.
//! - a suspect its line found: each cut whose crossing at the station the point owns agrees
//!   when it sees the point's offset (the same sign, half to twice the size, beyond 2.5 times
//!   its noise), and disagrees when it is precise enough to see it and does not.

use std::rc::Rc;

use super::cuts::{Crossing, Cut, crossing};
use super::section::Measure;
use super::{
    CUT_AGREES, Cell, CheckSettings, SECTION_AGREES, SECTION_DISAGREES, SHARP, SLIP_EXPLAINS,
    Suspect, Work, confidence, distance, lagrange_weights, length, normal, robust_scale, section,
    typo,
};
use crate::fitted::fit_station;
use crate::hull::Station;
use crate::spline::SectionFit;

/// How many stations on each side of a station make a cut's local scale.
pub(crate) const CUT_WINDOW: usize = 3;

/// The cuts check a point where its section is at least this far (radians) from the
/// vertical.
pub(crate) const FLAT_ENOUGH: f64 = 0.35;

/// The most confidence in a point that its cuts see out of place and its section does not.
const ALONE_CONFIDENCE: f64 = 0.3;

/// The most secant steps (refits of the station) that find a cut's fair value of a point.
const SECANT_STEPS: usize = 3;

/// How many versions of a station's section are kept.
const KEPT: usize = 4;

/// A version of a station's section: its points, its fit and its crossings of the cuts.
#[derive(Debug, Clone)]
pub(crate) struct Kept {
    points: Vec<[f64; 2]>,
    fit: Option<Rc<SectionFit>>,
    crossings: Rc<Vec<Option<Crossing>>>,
}

/// What a cut says at a station.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Seen {
    /// The station's crossing.
    pub crossing: Crossing,
    /// Its ordinate minus the prediction from the neighbouring stations.
    pub r: f64,
    /// √(1 + Σw²) of the prediction's weights.
    pub gain: f64,
    /// The local scale along the cut.
    pub sigma: f64,
}

impl Seen {
    /// The significance: |r| / (gain · sigma).
    pub(crate) fn significance(&self) -> f64 {
        self.r.abs() / (self.gain * self.sigma)
    }

    /// How far the owning point is off along the crossing's normal, as the cut sees it.
    pub(crate) fn point_offset(&self) -> f64 {
        let w = self.crossing.point.map_or(1.0, |p| p.1);
        self.r * self.crossing.cos / w
    }
}

impl Work<'_> {
    /// The section of station `i` fitted through `pts` (`None` for a station with hand-set
    /// control points, whose curve is not the points').
    fn fit_points(&self, i: usize, pts: &[[f64; 2]]) -> Option<SectionFit> {
        let st = &self.hull.stations[i];
        if st.hand.is_some() || self.cuts.is_empty() {
            return None;
        }
        let station = Station {
            points: pts.to_vec(),
            ..st.clone()
        };
        fit_station(&station, &self.hull.fit_settings(i)).ok()
    }

    /// The crossings of every cut with the section of station `i` fitted through `pts`.
    pub(super) fn station_crossings(&self, i: usize, pts: &[[f64; 2]]) -> Vec<Option<Crossing>> {
        match self.fit_points(i, pts) {
            Some(fit) => {
                let knuckles = &self.hull.stations[i].knuckles;
                self.cuts
                    .iter()
                    .map(|c| crossing(&fit, pts, knuckles, c))
                    .collect()
            }
            None => vec![None; self.cuts.len()],
        }
    }

    /// Station `i`'s fitted section and its crossings of every cut in the working table.
    /// The last few versions of each station are kept (the check moves a point to its fair
    /// value and back, and its suggestion), so that none is fitted twice.
    fn section(&self, i: usize) -> (Option<Rc<SectionFit>>, Rc<Vec<Option<Crossing>>>) {
        let mut cache = self.sections.borrow_mut();
        if cache.is_empty() {
            *cache = vec![Vec::new(); self.points.len()];
        }
        let pts = &self.points[i];
        let kept = &mut cache[i];
        if let Some(k) = kept.iter().position(|e| e.points == *pts) {
            let e = kept.remove(k);
            let out = (e.fit.clone(), e.crossings.clone());
            kept.insert(0, e);
            return out;
        }
        let fit = self.fit_points(i, pts).map(Rc::new);
        let crossings: Vec<Option<Crossing>> = match &fit {
            Some(fit) => {
                let knuckles = &self.hull.stations[i].knuckles;
                self.cuts
                    .iter()
                    .map(|c| crossing(fit, pts, knuckles, c))
                    .collect()
            }
            None => vec![None; self.cuts.len()],
        };
        let crossings = Rc::new(crossings);
        kept.insert(
            0,
            Kept {
                points: pts.clone(),
                fit: fit.clone(),
                crossings: crossings.clone(),
            },
        );
        kept.truncate(KEPT);
        (fit, crossings)
    }

    /// Station `i`'s fitted section in the working table.
    fn fit(&self, i: usize) -> Option<Rc<SectionFit>> {
        self.section(i).0
    }

    /// Station `i`'s crossing of cut `c` in the working table.
    pub(super) fn crossing(&self, i: usize, c: usize) -> Option<Crossing> {
        self.section(i).1[c]
    }

    /// The prediction's own error at station `i` along cut `c` (from the stations `from`,
    /// with weights `w`), estimated by the same prediction along the parallel cuts through
    /// the points below and above the crossing's owner, interpolated at the cut: what a
    /// smooth hull does between stations changes smoothly across the cut, a typing error
    /// does not (the longitudinal lines' correction, across the cut instead of up the
    /// section).
    fn cut_correction(&self, c: usize, i: usize, from: &[usize; 4], w: &[f64; 4]) -> f64 {
        let Some((j, _)) = self.crossing(i, c).and_then(|x| x.point) else {
            return 0.0;
        };
        let cut = self.cuts[c];
        let pts = &self.points[i];
        let perp = [-cut.dir[1], cut.dir[0]];
        let mut sides = [(0.0, 0.0); 2];
        for (side, jj) in sides.iter_mut().zip([j - 1, j + 1]) {
            let d = cut.frame(pts[jj])[1];
            let parallel = Cut {
                origin: [cut.origin[0] + d * perp[0], cut.origin[1] + d * perp[1]],
                ..cut
            };
            let at = |k: usize| -> Option<f64> {
                let fit = self.fit(k)?;
                crossing(
                    &fit,
                    &self.points[k],
                    &self.hull.stations[k].knuckles,
                    &parallel,
                )
                .map(|x| x.s)
            };
            let Some(own) = at(i) else {
                return 0.0;
            };
            let mut pred = 0.0;
            for (wk, &k) in w.iter().zip(from) {
                let Some(v) = at(k) else {
                    return 0.0;
                };
                pred += wk * v;
            }
            *side = (d, own - pred);
        }
        let [(da, ra), (db, rb)] = sides;
        if (da - db).abs() > 0.0 {
            ra + (rb - ra) * ((0.0 - da) / (db - da)).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// The stations that predict station `i` along cut `c`: the two nearest with a clean
    /// crossing on each side, with at most one station missing between two of them.
    fn cut_neighbours(&self, c: usize, i: usize) -> Option<[usize; 4]> {
        let mut out = [0usize; 4];
        let n = self.points.len();
        for (side, slots) in [(-1i64, 0..2usize), (1, 2..4)] {
            let mut at = i as i64;
            let mut found = 0;
            while found < 2 {
                let mut next = None;
                for step in 1..=2 {
                    let k = at + side * step;
                    if k < 0 || k >= n as i64 {
                        break;
                    }
                    if self.crossing(k as usize, c).is_some() {
                        next = Some(k);
                        break;
                    }
                }
                let k = next?;
                out[slots.start + found] = k as usize;
                at = k;
                found += 1;
            }
        }
        Some(out)
    }

    /// The residual of station `i`'s crossing of cut `c` and the prediction's gain, with the
    /// crossing of station `replace.0` (as a neighbour) taken as `replace.1`.
    fn cut_residual(
        &self,
        c: usize,
        i: usize,
        replace: Option<(usize, f64)>,
        correct: bool,
    ) -> Option<(f64, f64)> {
        let own = self.crossing(i, c)?;
        let from = self.cut_neighbours(c, i)?;
        let mut xs = [0.0; 4];
        let mut vs = [0.0; 4];
        for (k, &st) in from.iter().enumerate() {
            xs[k] = self.x[st];
            vs[k] = match replace {
                Some((r, v)) if r == st => v,
                _ => self.crossing(st, c)?.s,
            };
        }
        let w = lagrange_weights(&xs, self.x[i]);
        let pred: f64 = w.iter().zip(&vs).map(|(w, v)| w * v).sum();
        let gain = (1.0 + w.iter().map(|w| w * w).sum::<f64>()).sqrt();
        let corr = if correct {
            self.cut_correction(c, i, &from, &w)
        } else {
            0.0
        };
        Some((own.s - pred - corr, gain))
    }

    /// What cut `c` says at station `i`: its residual there and its local scale, or `None`
    /// where the station does not cross it cleanly or the cut is too sparse around it.
    pub(super) fn cut_seen(&self, c: usize, i: usize) -> Option<Seen> {
        let crossing = self.crossing(i, c)?;
        let (r, gain) = self.cut_residual(c, i, None, true)?;
        let fair = crossing.s - r;
        let lo = i.saturating_sub(CUT_WINDOW);
        let hi = (i + CUT_WINDOW).min(self.points.len() - 1);
        let mut v: Vec<f64> = (lo..=hi)
            .filter(|&q| q != i)
            .filter_map(|q| self.cut_residual(c, q, Some((i, fair)), false))
            .map(|(r, g)| r.abs() / g)
            .collect();
        if v.len() < 3 {
            return None;
        }
        // The table's rounding, seen along the cut.
        let floor = self.floor / crossing.cos.abs();
        let sigma = robust_scale(&mut v, floor);
        Some(Seen {
            crossing,
            r,
            gain,
            sigma,
        })
    }

    /// The cuts that may own the crossing of point (i, j): those passing between its
    /// neighbours (a cheap screen before any section is fitted).
    /// Only where the section turns at least [`FLAT_ENOUGH`] from the vertical (the bottom
    /// and the bilge, where waterlines cross it flatly): on a steep side the waterline
    /// measures the point's offset along the normal itself, and the cuts add nothing.
    fn cuts_near(&self, (i, j): Cell) -> Vec<usize> {
        let pts = &self.points[i];
        if j == 0 || j + 1 >= pts.len() || normal(pts, j)[1].abs() < FLAT_ENOUGH.sin() {
            return Vec::new();
        }
        (0..self.cuts.len())
            .filter(|&c| {
                let a = self.cuts[c].frame(pts[j - 1])[1];
                let b = self.cuts[c].frame(pts[j + 1])[1];
                a * b <= 0.0
            })
            .collect()
    }

    /// The cuts' opinions of point (i, j) being off by `offset` (typed minus fair, `[y, z]`):
    /// the names of those that agree, and of those that disagree.
    pub(super) fn cut_opinions(
        &self,
        (i, j): Cell,
        offset: [f64; 2],
    ) -> (Vec<String>, Vec<String>) {
        let mut agree = Vec::new();
        let mut disagree = Vec::new();
        for c in self.cuts_near((i, j)) {
            let Some(seen) = self.cut_seen(c, i) else {
                continue;
            };
            let Some((owner, w)) = seen.crossing.point else {
                continue;
            };
            if owner != j {
                continue;
            }
            let n = seen.crossing.normal;
            // The crossing's move that the offset makes, along the cut.
            let expect = w * (offset[0] * n[0] + offset[1] * n[1]) / seen.crossing.cos;
            let noise = seen.gain * seen.sigma;
            if seen.r * expect > 0.0
                && seen.significance() >= 2.5
                && seen.r.abs() >= 0.5 * expect.abs() - noise
                && seen.r.abs() <= 2.0 * expect.abs() + noise
            {
                agree.push(self.cuts[c].describe());
            } else if seen.r.abs() < 0.25 * expect.abs() && expect.abs() >= 6.0 * noise {
                disagree.push(self.cuts[c].describe());
            }
        }
        (agree, disagree)
    }

    /// The points that no longitudinal line compares, checked against the cuts whose
    /// crossings they own, most significant first, each suspect corrected in the working
    /// table before the next is looked for; `skip` are cells already reported. Returns the
    /// suspects and cleared points, how many points each cut compared, and how many points
    /// they compared in all.
    pub(super) fn cut_suspects(
        &mut self,
        settings: &CheckSettings,
        skip: &[Cell],
    ) -> (Vec<Suspect>, Vec<usize>, usize) {
        let mut out = Vec::new();
        let mut compared = vec![0usize; self.cuts.len()];
        let mut points = 0;
        if self.cuts.is_empty() {
            return (out, compared, points);
        }
        let mut candidates: Vec<(Cell, Vec<usize>)> = Vec::new();
        for i in 0..self.points.len() {
            for j in 1..self.points[i].len().saturating_sub(1) {
                let cell = (i, j);
                if self.hull.stations[i].knuckles.contains(&j)
                    || self.points[i][j][0] <= self.floor
                    || !self.lines.on[i][j].is_empty()
                    || skip.contains(&cell)
                {
                    continue;
                }
                let near = self.cuts_near(cell);
                if !near.is_empty() {
                    candidates.push((cell, near));
                }
            }
        }
        let mut judged: Vec<Cell> = Vec::new();
        let mut first = true;
        loop {
            let mut best: Option<(Cell, usize, Seen, f64)> = None;
            for (cell, near) in &candidates {
                if judged.contains(cell) {
                    continue;
                }
                let mut any = false;
                for &c in near {
                    // The point must own its station's crossing before the neighbours are
                    // fitted.
                    let owns = self
                        .crossing(cell.0, c)
                        .is_some_and(|x| x.point.map(|p| p.0) == Some(cell.1));
                    let Some(seen) = owns.then(|| self.cut_seen(c, cell.0)).flatten() else {
                        continue;
                    };
                    if first {
                        compared[c] += 1;
                        any = true;
                    }
                    let s = seen.significance();
                    if s >= settings.significance && best.as_ref().is_none_or(|b| s > b.3) {
                        best = Some((*cell, c, seen, s));
                    }
                }
                points += usize::from(any);
            }
            first = false;
            let Some((cell, c, seen, s)) = best else {
                break;
            };
            judged.push(cell);
            if let Some(suspect) = self.judge_cut(cell, c, &seen, s, settings) {
                if suspect.confidence >= settings.threshold {
                    self.set_point(cell, suspect.suggested);
                }
                out.push(suspect);
            }
        }
        (out, compared, points)
    }

    /// A point that cut `c` sees out of place at its station (`seen`, significance `s`): its
    /// fair value, the section's and the other cuts' opinions, a slip that explains it.
    /// `None` when no change of the point makes the crossing fair.
    fn judge_cut(
        &self,
        (i, j): Cell,
        c: usize,
        seen: &Seen,
        s: f64,
        settings: &CheckSettings,
    ) -> Option<Suspect> {
        let pts = self.points[i].clone();
        let np = normal(&pts, j);
        let coord = usize::from(np[1].abs() > np[0].abs());
        let pred = seen.crossing.s - seen.r;
        let after = |step: f64| -> Option<f64> {
            let mut p = pts.clone();
            p[j][coord] += step;
            self.station_crossings(i, &p)[c].map(|x| x.s - pred)
        };
        // The point moves along its coordinate by what moves it along the normal by the
        // cut's offset; then one secant step on the refitted crossing.
        // Secant steps on the refitted crossing, from the move along the coordinate that
        // moves the point along its normal by the cut's offset (and from no move).
        let (mut a, mut ra) = (0.0, seen.r);
        let mut b = -seen.point_offset() / np[coord];
        let mut rb = after(b)?;
        for _ in 0..SECANT_STEPS {
            if rb.abs() <= 0.05 * seen.r.abs() || rb == ra {
                break;
            }
            let next = b - rb * (b - a) / (rb - ra);
            (a, ra) = (b, rb);
            b = next;
            rb = after(b)?;
        }
        if rb.abs() > 0.3 * seen.r.abs() {
            return None;
        }
        let step = b;
        let typed = self.hull.stations[i].points[j];
        let value = pts[j];
        let mut fair = value;
        fair[coord] += step;
        // The same move along the normal in the other coordinate, where that is steep
        // enough to say.
        let mut coords = vec![(coord, fair[coord])];
        let other = 1 - coord;
        if np[other].abs() > 0.3 {
            coords.push((other, value[other] + step * np[coord] / np[other]));
        }
        let name = self.cuts[c].describe();
        let mut agree = vec![name.clone()];
        let mut disagree = Vec::new();
        let mut score = (s / settings.significance).ln();
        let offset = [value[0] - fair[0], value[1] - fair[1]];
        let delta = offset[0] * np[0] + offset[1] * np[1];
        if let Some(o) = section::offset(self.hull, i, &pts, j, Measure::Normal(np)) {
            if o * delta > 0.0 && o.abs() >= 0.5 * delta.abs() && o.abs() <= 2.0 * delta.abs() {
                agree.push("section".into());
                score += SECTION_AGREES;
            } else if o.abs() < 0.25 * delta.abs()
                || (o * delta < 0.0 && o.abs() >= 0.5 * delta.abs())
            {
                disagree.push("section".into());
                score -= SECTION_DISAGREES;
            }
        }
        let (more, against) = self.cut_opinions((i, j), offset);
        let others: Vec<String> = more.into_iter().filter(|m| *m != name).collect();
        if !others.is_empty() {
            score += CUT_AGREES;
        }
        agree.extend(others);
        disagree.extend(against.into_iter().filter(|m| *m != name));
        // A slip of either coordinate that lands sharply on its fair value.
        let w = seen.crossing.point.map_or(1.0, |p| p.1);
        let mut slip: Option<(usize, typo::Candidate, f64)> = None;
        let slips = self.slips((i, j));
        for &(k, f) in &coords {
            let tolerance = 2.0 * seen.gain * seen.sigma * seen.crossing.cos.abs()
                / (w * np[k].abs())
                + 0.5 * self.resolution;
            let candidates = slips(k);
            if let Some(best) = typo::best_explanation(typed[k], f, tolerance, SHARP, &candidates) {
                let d = (best.value - f).abs();
                if slip.as_ref().is_none_or(|s| d < s.2) {
                    slip = Some((k, best.clone(), d));
                }
            }
        }
        let mut suggested = typed;
        let reason = match slip {
            Some((k, cand, _)) => {
                score += SLIP_EXPLAINS;
                suggested[k] = cand.value;
                cand.slip.to_string()
            }
            None => {
                suggested[coord] = self.printed(fair[coord]);
                let off = distance(typed, suggested);
                if disagree.iter().any(|d| d == "section") {
                    format!(
                        "{} off the fair {name}, but on its fair section: a shape the stations do not resolve?",
                        length(off, self.hull.units)
                    )
                } else {
                    format!(
                        "{} off the fair {name}{}; no simple typing slip explains it",
                        length(off, self.hull.units),
                        if agree.iter().any(|a| a == "section") {
                            " and its section"
                        } else {
                            ""
                        }
                    )
                }
            }
        };
        // A cut's crossing moves unfairly where the hull changes shape between the stations
        // (the flat of bottom ending, the bilge's radius changing), which the stations do
        // not resolve, and neighbouring cuts see the same shape: a point that no line
        // compares needs its section to agree.
        let mut confidence = confidence(score);
        if !agree.iter().any(|a| a == "section") {
            confidence = confidence.min(ALONE_CONFIDENCE);
        }
        Some(Suspect {
            station: i,
            point: j,
            value: typed,
            suggested,
            confidence,
            off: distance(typed, suggested),
            significance: s,
            agree,
            disagree,
            reason,
        })
    }
}

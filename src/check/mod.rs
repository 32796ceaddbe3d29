//! The offsets check: finds the typing and transcription errors of a table of offsets before
//! they reach the numbers.
//!
//! A true offset lies on a fair curve along the hull as well as on its own section. The check
//! compares every point with these references:
//!
//! - **its longitudinal line** (`lines`): the waterline, keel line, flat of bottom or girth
//!   line it is on, predicted at its station from up to two points on each side (Lagrange,
//!   leave-one-out). What a smooth hull does between stations is not noise, so the
//!   prediction's own error is estimated by the same prediction (from the same stations) of
//!   the station's neighbouring points below and above, interpolated up the section, and
//!   subtracted. The remaining residual is measured against the robust scale (1.4826 × the
//!   median absolute residual) of the same prediction at the points around it on its line and
//!   on its neighbours' lines, taken with the point replaced by its fair value so that its own
//!   error does not inflate the scale, and never below the rounding of the table's printing
//!   step. Its ratio to that scale is the point's significance.
//! - **its section** (`section`): the station fitted without the point
//!   ([`crate::fitted::fit_station`]); the point's offset from that curve, less what the same
//!   reference says at the neighbouring stations (the section fit's own error changes smoothly
//!   along the hull).
//!
//! - **the buttocks and diagonals** (`cuts`, `across`): the stations' fitted sections cut by
//!   3 buttocks and 9 diagonals at 45°; where the table is dense enough (two clean crossings
//!   on each side), each crossing is predicted along x from its neighbours as on a line. A
//!   point on no line at the bottom or the bilge that owns its station's crossing is checked
//!   against it, and the suspects found by their lines there hear the cuts' opinion.
//!
//! Every point beyond the significance threshold is first replaced by its fair value, the
//! most significant first, each change making the others' references cleaner (one error makes
//! its neighbours look wrong and hides others near it). Then each is put back, the most
//! significant first, and judged among the others: its suggested value is the fair value, or
//! a typing slip of the typed number (`typo`: swapped digits, a misread digit, the decimal
//! point one place off, a feet-inches-eighths field one off) that lands sharply on it, or the
//! fair value again with the note that the typed one repeats a neighbouring cell's. The
//! confidence combines how far beyond the threshold the point is, whether its section agrees
//! or disagrees, and whether a slip explains it. A point whose z is no waterline of the
//! table, where its station lacks one that its neighbours have, is suggested that waterline.
//!
//! The hull's ends and changes of shape are not flagged for being where the hull changes: the
//! ends of a line are never compared (a prediction there would be an extrapolation), a point
//! next to an end needs its section or a slip to agree, a point that continues one side of
//! its line straight is where a flat or a parallel body ends, and knuckles are not compared
//! with their section (the curve without them would round the corner) but are with their
//! chine line.

mod across;
pub(crate) mod cuts;
pub(crate) mod lines;
pub(crate) mod section;
pub(crate) mod typo;

use crate::hull::{Hull, Units};
use lines::{Cell, LineKind, Lines};
use section::Measure;
use typo::Candidate;

/// A point that continues one side of its line within this fraction of its two-sided
/// residual marks a change of shape, not a typing error.
const ONE_SIDED: f64 = 0.3;

/// On a girth line, a mistyped point is off in one coordinate: the other is off by at most
/// this fraction of it.
const ONE_AXIS: f64 = 0.35;

/// Girth-spaced points slide along their sections between stations, so their lines are less
/// fair than waterlines by about this factor.
const GIRTH_ROUGHNESS: f64 = 2.0;

/// The most confidence in a point next to its line's end that only its line sees out of
/// place.
const NEAR_END_CONFIDENCE: f64 = 0.3;

/// How many points on each side along a line make a point's local scale.
const WINDOW: usize = 3;

/// Points whose residual is below this many times the floor are not examined at all.
const MIN_SIGNIFICANCE: f64 = 3.0;

/// What the section's agreement adds to the score (the log-odds, in units where a residual
/// of e times the significance threshold counts 1).
const SECTION_AGREES: f64 = 0.8;
/// What the section's disagreement takes away.
const SECTION_DISAGREES: f64 = 1.5;
/// What the agreement of a buttock or diagonal (beside the point's own line or cut) adds.
const CUT_AGREES: f64 = 0.4;
/// What a typing slip that explains the value adds.
const SLIP_EXPLAINS: f64 = 1.0;
/// A slip explains a value only when the fair value's uncertainty is at most this fraction
/// of the change the slip makes.
const SHARP: f64 = 0.25;

/// The noise floor in printing steps: rounding to the step leaves an error of 0.29 steps
/// (root mean square).
const FLOOR: f64 = 0.3;

/// The confidence of a score: 0.5 at a score of 0.4 (a point 1.5 times beyond the
/// significance threshold, with nothing else for or against it).
fn confidence(score: f64) -> f64 {
    1.0 / (1.0 + (-2.0 * (score - 0.4)).exp())
}

/// Which neighbours on a line predict a point.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Side {
    /// Up to two on each side, at least one on each.
    Both,
    /// The two aft of it (a straight continuation).
    Aft,
    /// The two forward of it.
    Forward,
    /// Exactly this many on each side (aft, forward): the same prediction as another
    /// point's, for its scale.
    Exact(usize, usize),
}

/// Settings of the check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckSettings {
    /// Suspects at or above this confidence (0..1) are reported.
    pub threshold: f64,
    /// A point is examined when its residual is at least this many times the noise of the
    /// points around it.
    pub significance: f64,
}

impl Default for CheckSettings {
    fn default() -> Self {
        CheckSettings {
            threshold: 0.5,
            significance: 6.0,
        }
    }
}

/// A point that looks mistyped.
#[derive(Debug, Clone, PartialEq)]
pub struct Suspect {
    /// Station index.
    pub station: usize,
    /// Point index in the station.
    pub point: usize,
    /// The point as typed, `[y, z]`.
    pub value: [f64; 2],
    /// The point as it should probably be.
    pub suggested: [f64; 2],
    /// How sure the check is, 0..1.
    pub confidence: f64,
    /// The distance from the typed point to the suggested one.
    pub off: f64,
    /// The residual in multiples of the noise of the points around it.
    pub significance: f64,
    /// The references that see the point out of place: "waterline 4.25", "section", ...
    pub agree: Vec<String>,
    /// The references that see it in place.
    pub disagree: Vec<String>,
    /// A short reason: the typing slip that explains it, or how far off it is.
    pub reason: String,
}

/// What the check found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CheckReport {
    /// The suspects at or above the threshold, most confident first.
    pub suspects: Vec<Suspect>,
    /// Points examined and found in place after all (below the threshold).
    pub cleared: Vec<Suspect>,
    /// Points in the table.
    pub points: usize,
    /// Points compared with at least one longitudinal line, or with a buttock or diagonal.
    pub checked: usize,
    /// Of those, the points on no line that only buttocks and diagonals compared.
    pub checked_by_cuts: usize,
    /// Longitudinal lines found.
    pub lines: usize,
    /// The confidence threshold used.
    pub threshold: f64,
    /// The table's printing resolution (the smallest step of its half-breadths).
    pub resolution: f64,
    /// The buttocks and diagonals the check cut the sections with.
    pub cuts: Vec<CutReport>,
}

/// A buttock or diagonal of the check ([`CheckReport::cuts`]).
#[derive(Debug, Clone, PartialEq)]
pub struct CutReport {
    /// Its name: "buttock 2.5", "diagonal 1".
    pub name: String,
    /// Its point `[y, z]` of ordinate 0: on the baseline for a buttock, on the centreline
    /// for a diagonal.
    pub from: [f64; 2],
    /// Its unit direction `[y, z]` in the body plan.
    pub direction: [f64; 2],
    /// The points on no compared longitudinal line that it compared (0 where the table is
    /// too sparse along it, or no such point owns a crossing).
    pub checked: usize,
}

/// One longitudinal line of the table with its fair values: what the editor's plan view of a
/// waterline shows.
#[derive(Debug, Clone, PartialEq)]
pub struct LineProfile {
    /// The line's name: "waterline 4.25", "keel line", "flat of bottom", "girth line 7".
    pub name: String,
    /// Which coordinate `value` and `fair` are: 0 for y (waterlines, the flat, girth
    /// lines), 1 for z (the keel line).
    pub coordinate: usize,
    /// Its points, aft to forward.
    pub points: Vec<ProfilePoint>,
}

/// A point of a [`LineProfile`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfilePoint {
    /// Station index.
    pub station: usize,
    /// Point index in the station.
    pub point: usize,
    /// The station's x.
    pub x: f64,
    /// The typed coordinate.
    pub value: f64,
    /// Where the line predicted from its neighbours (and corrected as the check does) puts
    /// it; `None` at the line's ends.
    pub fair: Option<f64>,
}

/// The longitudinal line through point `point` of station `station` (its waterline, the keel
/// line, the flat of bottom or its girth line), with each point's typed and fair value; `None`
/// when the point is on no line.
pub fn line_profile(hull: &Hull, station: usize, point: usize) -> Option<LineProfile> {
    let mut work = Work::new(hull);
    work.refresh();
    let &(line, _) = work.lines.on.get(station)?.get(point)?.first()?;
    let kind = work.kind(line);
    let coordinate = usize::from(kind == LineKind::Keel);
    let points = work.lines.lines[line]
        .members
        .iter()
        .enumerate()
        .map(|(pos, &(i, j))| {
            let value = work.points[i][j][coordinate];
            let fair = work.corrected(line, pos).map(|r| match kind {
                // A girth line's residual is along the normal: shown as its y part.
                LineKind::Girth(_) => value - r.r * normal(&work.points[i], j)[0],
                _ => value - r.r,
            });
            ProfilePoint {
                station: i,
                point: j,
                x: work.x[i],
                value,
                fair,
            }
        })
        .collect();
    Some(LineProfile {
        name: kind.describe(),
        coordinate,
        points,
    })
}

/// The working state: the table (as corrected so far), its lines and scales.
struct Work<'a> {
    hull: &'a Hull,
    points: Vec<Vec<[f64; 2]>>,
    x: Vec<f64>,
    lines: Lines,
    /// The noise floor: the rounding error of the printing resolution, or a millionth of the
    /// hull's size.
    floor: f64,
    resolution: f64,
    /// Per line and position: the leave-one-out residual, and the correction subtracted from
    /// it (the prediction's own error estimated from the station's neighbouring points).
    cache: Vec<Vec<Option<(Residual, f64)>>>,
    /// The section reference's offset of each point, while its station is unchanged.
    offsets: std::cell::RefCell<Vec<Vec<Option<Option<f64>>>>>,
    /// The buttocks and diagonals.
    cuts: Vec<cuts::Cut>,
    /// Each station's last fitted sections and their crossings of the cuts.
    sections: std::cell::RefCell<Vec<Vec<across::Kept>>>,
}

/// A residual against a line: the point's compared coordinate minus the line's prediction.
#[derive(Debug, Clone, Copy)]
struct Residual {
    /// Typed minus predicted, in the compared coordinate (y, z or along the normal).
    r: f64,
    /// √(1 + Σw²) of the prediction's weights: how much the neighbours' noise grows in it.
    gain: f64,
    /// The stations it was predicted from, ascending (at most four; unused slots
    /// `usize::MAX`).
    from: [usize; 4],
    /// For a girth line, the residual of y and of z on their own (zero otherwise).
    d: [f64; 2],
    /// How many neighbours predicted it, aft and forward.
    shape: (usize, usize),
}

/// A point of a line that could be a typing error: its cell, line, position, corrected
/// residual, significance and local scale.
type Scored = (Cell, usize, usize, Residual, f64, f64);

/// How far (in stations) a change of one point reaches into the others' residuals and scales:
/// two through the line's predictions, and three more through the scales' windows.
const REACH: usize = 5;

/// The point of a line examined next.
#[derive(Debug, Clone, Copy)]
struct Worst {
    cell: Cell,
    line: usize,
    pos: usize,
    /// The corrected residual.
    res: Residual,
    /// Its significance: |r| / (gain · sigma).
    s: f64,
    /// The local scale of the line around it.
    sigma: f64,
}

/// Checks the table of `hull`. The section references fit each examined station without
/// the point in question, with the station's own fit settings.
pub fn check_hull(hull: &Hull, settings: &CheckSettings) -> CheckReport {
    let mut work = Work::new(hull);
    let total: usize = work.points.iter().map(Vec::len).sum();
    work.refresh();
    let checked = work.checked();
    let mut report = CheckReport {
        points: total,
        checked,
        lines: work.lines.lines.len(),
        threshold: settings.threshold,
        resolution: work.resolution,
        ..CheckReport::default()
    };
    // First every point beyond the threshold is replaced by its fair value, the most
    // significant first, each change making the others' predictions and scales cleaner (one
    // error makes its neighbours look wrong and hides others near it). Then each is put
    // back, the most significant first, and judged among the others, which are either
    // judged already or still replaced.
    let mut tentative: Vec<(Cell, usize, f64)> = Vec::new();
    let all = (0, usize::MAX);
    let mut scored = work.scored(all);
    for _ in 0..total {
        let best = scored
            .iter()
            .filter(|&&(cell, ..)| !tentative.iter().any(|t| t.0 == cell))
            .filter(|&&(.., s, _)| s >= settings.significance)
            .max_by(|a, b| a.4.total_cmp(&b.4))
            .copied();
        let Some((cell, line, _, res, s, _)) = best else {
            break;
        };
        let fair = work.fair_point(work.kind(line), cell, res.r);
        work.set_point(cell, fair);
        work.refresh();
        tentative.push((cell, line, s));
        // Only the points within reach of the change are scored again.
        let near = (cell.0.saturating_sub(REACH), cell.0 + REACH);
        scored.retain(|e| e.0.0 < near.0 || e.0.0 > near.1);
        scored.extend(work.scored(near));
    }
    tentative.sort_by(|a, b| b.2.total_cmp(&a.2));
    for &(cell, line, _) in &tentative {
        work.set_point(cell, hull.stations[cell.0].points[cell.1]);
        work.refresh();
        let Some(pos) = work.lines.on[cell.0][cell.1]
            .iter()
            .find(|&&(l, _)| l == line)
            .map(|&(_, pos)| pos)
        else {
            continue;
        };
        let Some(res) = work.corrected(line, pos) else {
            continue;
        };
        let fixed = work.fair_point(work.kind(line), cell, res.r);
        let sigma = work.local_scale(line, pos, res.shape, fixed);
        let s = res.r.abs() / (res.gain * sigma);
        if s < settings.significance || work.continues_one_side(line, pos, res.r) {
            continue;
        }
        let worst = Worst {
            cell,
            line,
            pos,
            res,
            s,
            sigma,
        };
        let suspect = work.judge(&worst, settings);
        if suspect.confidence >= settings.threshold {
            work.set_point(cell, suspect.suggested);
            work.refresh();
            report.suspects.push(suspect);
        } else {
            report.cleared.push(suspect);
        }
    }
    for suspect in work.off_waterline(settings) {
        if suspect.confidence >= settings.threshold {
            report.suspects.push(suspect);
        } else {
            report.cleared.push(suspect);
        }
    }
    // The points no line compares, against the buttocks and diagonals.
    let seen: Vec<Cell> = report
        .suspects
        .iter()
        .chain(&report.cleared)
        .map(|s| (s.station, s.point))
        .collect();
    let (found, compared, more) = work.cut_suspects(settings, &seen);
    report.checked += more;
    report.checked_by_cuts = more;
    for suspect in found {
        if suspect.confidence >= settings.threshold {
            report.suspects.push(suspect);
        } else {
            report.cleared.push(suspect);
        }
    }
    report.cuts = work
        .cuts
        .iter()
        .zip(&compared)
        .map(|(c, &n)| CutReport {
            name: c.describe(),
            from: c.origin,
            direction: c.dir,
            checked: n,
        })
        .collect();
    report
        .suspects
        .sort_by(|a, b| b.confidence.total_cmp(&a.confidence));
    report
}

/// The robust spread of residuals `v`: 1.4826 × their median absolute value (the standard
/// deviation where they are normal), and never below `floor`. It reorders `v`.
fn robust_scale(v: &mut [f64], floor: f64) -> f64 {
    (1.4826 * median(v)).max(floor)
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Weights of the Lagrange polynomial through `xs` (at most four), evaluated at `x`.
fn lagrange_weights(xs: &[f64], x: f64) -> [f64; 4] {
    let mut w = [0.0; 4];
    for (a, wa) in w.iter_mut().enumerate().take(xs.len()) {
        *wa = xs
            .iter()
            .enumerate()
            .filter(|&(b, _)| b != a)
            .map(|(_, &xb)| (x - xb) / (xs[a] - xb))
            .product();
    }
    w
}

/// The unit normal of a section at point j, from its neighbours' chord (pointing outboard
/// for a section running keel to deck).
fn normal(points: &[[f64; 2]], j: usize) -> [f64; 2] {
    let a = points[j.saturating_sub(1)];
    let b = points[(j + 1).min(points.len() - 1)];
    let (dy, dz) = (b[0] - a[0], b[1] - a[1]);
    let len = dy.hypot(dz);
    if len > 0.0 {
        [dz / len, -dy / len]
    } else {
        [1.0, 0.0]
    }
}

/// The table's printing resolution: the step of its most finely printed half-breadths, or
/// an eighth of an inch for a table of feet, inches and eighths.
fn resolution(hull: &Hull) -> f64 {
    let eighths = hull.units == Units::Foot
        && hull
            .stations
            .iter()
            .flat_map(|s| &s.points)
            .all(|p| typo::feet_inches(p[0]).is_some());
    if eighths {
        return 1.0 / 96.0;
    }
    let mut counts = [0usize; 7];
    for st in &hull.stations {
        for p in &st.points {
            counts[typo::decimals(p[0])] += 1;
        }
    }
    // The largest number of decimals that a tenth of the values use: a few short values
    // (0.0, 11.0) do not make a table coarse, and a stray long one does not make it fine.
    let total: usize = counts.iter().sum();
    let mut acc = 0;
    for d in (0..=6).rev() {
        acc += counts[d];
        if acc * 10 >= total {
            return 10f64.powi(-(d as i32));
        }
    }
    1.0
}

impl<'a> Work<'a> {
    fn new(hull: &'a Hull) -> Work<'a> {
        let points: Vec<Vec<[f64; 2]>> = hull.stations.iter().map(|s| s.points.clone()).collect();
        let x: Vec<f64> = hull.stations.iter().map(|s| s.x).collect();
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for p in points.iter().flatten() {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let size = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
        let tol = 1e-9 * size;
        let knuckles: Vec<Vec<usize>> = hull.stations.iter().map(|s| s.knuckles.clone()).collect();
        let lines = lines::build(&points, &knuckles, tol);
        let resolution = resolution(hull);
        let cuts = cuts::plan(&points);
        Work {
            hull,
            points,
            x,
            lines,
            floor: (FLOOR * resolution).max(1e-6 * size),
            resolution,
            cache: Vec::new(),
            offsets: std::cell::RefCell::new(Vec::new()),
            cuts,
            sections: std::cell::RefCell::new(Vec::new()),
        }
    }

    /// Sets a point of the working table, forgetting its station's section offsets.
    fn set_point(&mut self, (i, j): Cell, value: [f64; 2]) {
        self.points[i][j] = value;
        if let Some(row) = self.offsets.get_mut().get_mut(i) {
            row.fill(None);
        }
    }

    fn kind(&self, line: usize) -> LineKind {
        self.lines.lines[line].kind
    }

    /// The coordinate a line compares, of point (i, j), along `n` for girth lines.
    fn value(&self, kind: LineKind, (i, j): Cell, n: [f64; 2]) -> f64 {
        let p = self.points[i][j];
        match kind {
            LineKind::Waterline(_) | LineKind::Flat => p[0],
            LineKind::Keel => p[1],
            LineKind::Girth(_) => p[0] * n[0] + p[1] * n[1],
        }
    }

    /// The leave-one-out residual of the point at `pos` of `line`, predicted from up to two
    /// neighbours on each side (at least one; `None` at the line's ends), or from one side
    /// only (the nearest two or three there, for the test of a change of shape).
    fn residual(&self, line: usize, pos: usize, side: Side) -> Option<Residual> {
        let l = &self.lines.lines[line];
        let last = l.members.len() - 1;
        let aft_avail = pos.min(2);
        let fwd_avail = (last - pos).min(2);
        let (a, f) = match side {
            Side::Both if aft_avail == 0 || fwd_avail == 0 => return None,
            Side::Both => (aft_avail, fwd_avail),
            Side::Aft => (aft_avail, 0),
            Side::Forward => (0, fwd_avail),
            Side::Exact(a, f) if a > aft_avail || f > fwd_avail => return None,
            Side::Exact(a, f) => (a, f),
        };
        if a + f < 2 {
            return None;
        }
        // The neighbours' positions, ascending: pos - a .. pos - 1, pos + 1 .. pos + f.
        let mut range = [0usize; 4];
        let n_pts = a + f;
        for (k, slot) in range.iter_mut().enumerate().take(n_pts) {
            *slot = if k < a {
                pos - a + k
            } else {
                pos + 1 + (k - a)
            };
        }
        let range = &range[..n_pts];
        let cell = l.members[pos];
        let n = normal(&self.points[cell.0], cell.1);
        let mut xs = [0.0; 4];
        for (x, &k) in xs.iter_mut().zip(range) {
            *x = self.x[l.members[k].0];
        }
        let w = lagrange_weights(&xs[..n_pts], self.x[cell.0]);
        let w = &w[..n_pts];
        let mut pred: f64 = w
            .iter()
            .zip(range)
            .map(|(w, &k)| w * self.value(l.kind, l.members[k], n))
            .sum();
        if l.kind.compares_y() {
            pred = pred.max(0.0);
        }
        let gain = (1.0 + w.iter().map(|w| w * w).sum::<f64>()).sqrt();
        let mut from = [usize::MAX; 4];
        for (slot, &k) in from.iter_mut().zip(range) {
            *slot = l.members[k].0;
        }
        let mut d = [0.0; 2];
        if let LineKind::Girth(_) = l.kind {
            for (c, dc) in d.iter_mut().enumerate() {
                let p: f64 = w
                    .iter()
                    .zip(range)
                    .map(|(w, &k)| {
                        let m = l.members[k];
                        w * self.points[m.0][m.1][c]
                    })
                    .sum();
                *dc = self.points[cell.0][cell.1][c] - p;
            }
        }
        Some(Residual {
            r: self.value(l.kind, cell, n) - pred,
            gain,
            from,
            d,
            shape: (a, f),
        })
    }

    /// Recomputes every residual and correction after a change of the table.
    fn refresh(&mut self) {
        self.cache = (0..self.lines.lines.len())
            .map(|l| {
                (0..self.lines.lines[l].members.len())
                    .map(|pos| {
                        self.residual(l, pos, Side::Both)
                            .map(|r| (r, self.correction(l, pos, &r.from)))
                    })
                    .collect()
            })
            .collect();
    }

    /// The residual of the point at `pos` of `line` predicted from exactly the points of
    /// `stations` on the line (`None` where the line lacks one of them).
    fn residual_from(&self, line: usize, pos: usize, stations: &[usize; 4]) -> Option<f64> {
        let l = &self.lines.lines[line];
        let cell = l.members[pos];
        let n = normal(&self.points[cell.0], cell.1);
        let mut xs = [0.0; 4];
        let mut vs = [0.0; 4];
        let mut count = 0;
        for &st in stations.iter().filter(|&&st| st != usize::MAX) {
            let q = self.lines.at[line][st]?;
            xs[count] = self.x[st];
            vs[count] = self.value(l.kind, l.members[q], n);
            count += 1;
        }
        let w = lagrange_weights(&xs[..count], self.x[cell.0]);
        let mut pred: f64 = w[..count].iter().zip(&vs).map(|(w, v)| w * v).sum();
        if l.kind.compares_y() {
            pred = pred.max(0.0);
        }
        Some(self.value(l.kind, cell, n) - pred)
    }

    /// The residual of point (i, j) on its line of the same family as `kind`, predicted from
    /// the same stations, and where it is up the section (its height, or its index for
    /// girth lines).
    fn row_residual(&self, kind: LineKind, (i, j): Cell, from: &[usize; 4]) -> Option<(f64, f64)> {
        self.lines.on[i][j].iter().find_map(|&(l, pos)| {
            let k = self.kind(l);
            let same = same_family(kind, k);
            let at = match kind {
                LineKind::Girth(_) => j as f64,
                _ => self.points[i][j][1],
            };
            if same {
                self.residual_from(l, pos, from).map(|r| (r, at))
            } else {
                None
            }
        })
    }

    /// The line prediction's own error at (line, pos), estimated by the same prediction (from
    /// the same stations) of the station's neighbouring points below and above, on lines
    /// of the same family, interpolated up the section (or the one there is): what a smooth
    /// hull does between stations changes smoothly with height, a typing error does not.
    fn correction(&self, line: usize, pos: usize, from: &[usize; 4]) -> f64 {
        let kind = self.kind(line);
        if kind == LineKind::Keel {
            return 0.0;
        }
        let (i, j) = self.lines.lines[line].members[pos];
        let at = match kind {
            LineKind::Girth(_) => j as f64,
            _ => self.points[i][j][1],
        };
        let below = (j > 0)
            .then(|| self.row_residual(kind, (i, j - 1), from))
            .flatten();
        let above = (j + 1 < self.points[i].len())
            .then(|| self.row_residual(kind, (i, j + 1), from))
            .flatten();
        match (below, above) {
            (Some((a, za)), Some((b, zb))) if zb > za => {
                a + (b - a) * ((at - za) / (zb - za)).clamp(0.0, 1.0)
            }
            _ => 0.0,
        }
    }

    /// The corrected residual at (line, pos), from the cache.
    fn corrected(&self, line: usize, pos: usize) -> Option<Residual> {
        self.cache[line][pos].map(|(r, c)| Residual { r: r.r - c, ..r })
    }

    /// Points compared with at least one line.
    fn checked(&self) -> usize {
        let mut n = 0;
        for (i, pts) in self.points.iter().enumerate() {
            for j in 0..pts.len() {
                if self.lines.on[i][j]
                    .iter()
                    .any(|&(l, pos)| self.cache[l][pos].is_some())
                {
                    n += 1;
                }
            }
        }
        n
    }

    /// The local scale of the line around (line, pos), with the point replaced by the fair
    /// value `fixed` so that its own error does not count: the robust spread (1.4826 × the
    /// median) of the corrected residuals, over their gains, of the same prediction (as many
    /// neighbours on each side: one from fewer points errs more on the same curve) at up to
    /// three points on each side; of every line's points within three stations when fewer
    /// than three of them have one; never below the floor; times the roughness of girth
    /// lines.
    fn local_scale(
        &mut self,
        line: usize,
        pos: usize,
        shape: (usize, usize),
        fixed: [f64; 2],
    ) -> f64 {
        let (i, j) = self.lines.lines[line].members[pos];
        let keep = self.points[i][j];
        self.points[i][j] = fixed;
        // The lines of the point and of its station's neighbouring points (same family).
        let kind = self.kind(line);
        let mut lines_near = vec![(line, pos)];
        for jj in [j.checked_sub(1), Some(j + 1)].into_iter().flatten() {
            if jj >= self.points[i].len() {
                continue;
            }
            for &(l, p) in &self.lines.on[i][jj] {
                if same_family(kind, self.kind(l)) && l != line {
                    lines_near.push((l, p));
                }
            }
        }
        let mut v: Vec<f64> = Vec::new();
        for &(l, p) in &lines_near {
            let len = self.lines.lines[l].members.len();
            for q in p.saturating_sub(WINDOW)..=(p + WINDOW).min(len - 1) {
                if (l, q) == (line, pos) {
                    continue;
                }
                let shape_q = if l == line {
                    Side::Exact(shape.0, shape.1)
                } else {
                    Side::Both
                };
                if let Some(r) = self.residual(l, q, shape_q) {
                    let corr = self.correction(l, q, &r.from);
                    v.push((r.r - corr).abs() / r.gain);
                }
            }
        }
        self.points[i][j] = keep;
        if v.len() < 3 {
            v = self.window(i, (i, j));
        }
        let rough = if matches!(self.kind(line), LineKind::Girth(_)) {
            GIRTH_ROUGHNESS
        } else {
            1.0
        };
        rough * robust_scale(&mut v, self.floor)
    }

    /// The corrected residuals (over their gains) of every line's points within three
    /// stations of station `i`, except `skip`.
    fn window(&self, i: usize, skip: Cell) -> Vec<f64> {
        let mut v = Vec::new();
        for (l, line) in self.lines.lines.iter().enumerate() {
            for (pos, &c) in line.members.iter().enumerate() {
                if c.0.abs_diff(i) <= 3
                    && c != skip
                    && let Some(r) = self.corrected(l, pos)
                {
                    v.push(r.r.abs() / r.gain);
                }
            }
        }
        v
    }

    /// The point moved by `r` of its line's compared coordinate back onto the line.
    fn fair_point(&self, kind: LineKind, (i, j): Cell, r: f64) -> [f64; 2] {
        let p = self.points[i][j];
        match kind {
            LineKind::Waterline(_) | LineKind::Flat => [p[0] - r, p[1]],
            LineKind::Keel => [p[0], p[1] - r],
            LineKind::Girth(_) => {
                let n = normal(&self.points[i], j);
                [p[0] - r * n[0], p[1] - r * n[1]]
            }
        }
    }

    /// Whether the point continues the line on one side much better than the two sides
    /// together predict it: the line changes shape there (the end of a flat or a parallel
    /// body, a transom), which a typing error does not explain.
    ///
    /// A half-breadth past every neighbour's on its line, by more than the noise floor, changes
    /// no shape: it is a bump (a steep rise extrapolated from one side would carry a bilge
    /// point past the beam of the parallel body).
    fn continues_one_side(&self, line: usize, pos: usize, r: f64) -> bool {
        if self.beyond_neighbours(line, pos) {
            return false;
        }
        [Side::Aft, Side::Forward].into_iter().any(|side| {
            self.residual(line, pos, side)
                .is_some_and(|one| one.r.abs() < ONE_SIDED * r.abs())
        })
    }

    /// Whether the half-breadth at `pos` of a waterline or flat lies outside the range of its
    /// two neighbours on each side by more than [`MIN_SIGNIFICANCE`] times the noise floor.
    fn beyond_neighbours(&self, line: usize, pos: usize) -> bool {
        let l = &self.lines.lines[line];
        if !l.kind.compares_y() {
            return false;
        }
        let (lo, hi) = (pos.saturating_sub(2), (pos + 2).min(l.members.len() - 1));
        let y = |k: usize| {
            let (i, j) = l.members[k];
            self.points[i][j][0]
        };
        let (min, max) = (lo..=hi)
            .filter(|&k| k != pos)
            .map(y)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        let margin = MIN_SIGNIFICANCE * self.floor;
        y(pos) > max + margin || y(pos) < min - margin
    }

    /// Every point of every line at the stations in the range (inclusive) that could be a
    /// typing error, with its corrected residual,
    /// significance and local scale: on a girth line only a point off in one coordinate (a
    /// mistyped number moves it along y or along z; a shape the stations do not resolve moves
    /// it any way), and nowhere a point that continues one side of its line.
    fn scored(&mut self, stations: (usize, usize)) -> Vec<Scored> {
        let mut out = Vec::new();
        for line in 0..self.lines.lines.len() {
            for pos in 0..self.lines.lines[line].members.len() {
                let cell = self.lines.lines[line].members[pos];
                if cell.0 < stations.0 || cell.0 > stations.1 {
                    continue;
                }
                let Some(res) = self.corrected(line, pos) else {
                    continue;
                };
                // Cheap screen: beyond k times the floor at all.
                if res.r.abs() < MIN_SIGNIFICANCE * self.floor * res.gain {
                    continue;
                }
                let fixed = self.fair_point(self.kind(line), cell, res.r);
                let sigma = self.local_scale(line, pos, res.shape, fixed);
                let s = res.r.abs() / (res.gain * sigma);
                let one_axis = match self.kind(line) {
                    LineKind::Girth(_) => {
                        let [a, b] = res.d.map(f64::abs);
                        a.min(b) <= ONE_AXIS * a.max(b)
                    }
                    _ => true,
                };
                if one_axis && !self.continues_one_side(line, pos, res.r) {
                    out.push((cell, line, pos, res, s, sigma));
                }
            }
        }
        out
    }

    /// The section reference's offset of the point at `pos` of `line`, less what the same
    /// reference says at up to two stations on each side on the line (the section fit's own
    /// error changes smoothly along the hull: a straight line through their offsets by least
    /// squares), in the line's compared coordinate; and the scale of that estimate (the
    /// neighbours' root-mean-square deviation from the line, or the floor).
    fn section_offset(&self, line: usize, pos: usize) -> Option<(f64, f64)> {
        let kind = self.kind(line);
        let offset = |cell: Cell| {
            let m = match kind {
                LineKind::Girth(_) => Measure::Normal(normal(&self.points[cell.0], cell.1)),
                LineKind::Waterline(_) | LineKind::Flat => Measure::Breadth,
                LineKind::Keel => return None,
            };
            let mut cache = self.offsets.borrow_mut();
            if cache.is_empty() {
                *cache = self.points.iter().map(|p| vec![None; p.len()]).collect();
            }
            // A point is on one line of a kind that has a section reference, so its measure
            // is always the same.
            *cache[cell.0][cell.1].get_or_insert_with(|| {
                section::offset(self.hull, cell.0, &self.points[cell.0], cell.1, m)
            })
        };
        let members = &self.lines.lines[line].members;
        let own = offset(members[pos])?;
        let x = self.x[members[pos].0];
        let around: Vec<(f64, f64)> = (pos.saturating_sub(2)..=(pos + 2).min(members.len() - 1))
            .filter(|&q| q != pos)
            .filter_map(|q| offset(members[q]).map(|o| (self.x[members[q].0] - x, o)))
            .collect();
        let (corr, noise) = match around.len() {
            0 => (0.0, own.abs()),
            1 => (around[0].1, around[0].1.abs()),
            n => {
                let nf = n as f64;
                let mx = around.iter().map(|a| a.0).sum::<f64>() / nf;
                let mo = around.iter().map(|a| a.1).sum::<f64>() / nf;
                let sxx: f64 = around.iter().map(|a| (a.0 - mx).powi(2)).sum();
                let sxo: f64 = around.iter().map(|a| (a.0 - mx) * (a.1 - mo)).sum();
                let slope = if sxx > 0.0 { sxo / sxx } else { 0.0 };
                let at0 = mo - slope * mx;
                let dev = if n > 2 {
                    let ss: f64 = around
                        .iter()
                        .map(|a| (a.1 - (at0 + slope * a.0)).powi(2))
                        .sum();
                    (ss / (nf - 2.0)).sqrt()
                } else {
                    0.5 * (around[0].1 - around[1].1).abs()
                };
                (at0, dev)
            }
        };
        Some((own - corr, noise.max(self.floor)))
    }

    /// The typing slips that may explain the compared coordinate `c` (0: y, 1: z) of (i, j).
    fn slips(&self, (i, j): Cell) -> impl Fn(usize) -> Vec<Candidate> + '_ {
        move |c| {
            let typed = self.hull.stations[i].points[j][c];
            let mut out = typo::string_slips(typed);
            if self.hull.units == Units::Foot {
                out.extend(typo::feet_inch_slips(typed));
            }
            out
        }
    }

    /// The neighbouring cell whose value the typed coordinate `c` of the point at `pos` of
    /// `line` repeats, when one does: the row above or below in its station, or the station
    /// aft or forward on its line.
    fn copied_from(&self, line: usize, pos: usize, c: usize) -> Option<typo::Candidate> {
        let (i, j) = self.lines.lines[line].members[pos];
        let pts = &self.hull.stations[i].points;
        let typed = pts[j][c];
        let same = |v: f64| (v - typed).abs() <= 0.5 * self.resolution.max(1e-12 * typed.abs());
        let row = if c == 0 { "waterline" } else { "point" };
        let mut cells: Vec<(f64, String)> = Vec::new();
        if let Some(p) = pts.get(j + 1) {
            cells.push((p[c], format!("the {row} above (z {})", lines::trim(p[1]))));
        }
        if j > 0 {
            let p = pts[j - 1];
            cells.push((p[c], format!("the {row} below (z {})", lines::trim(p[1]))));
        }
        let members = &self.lines.lines[line].members;
        for (q, words) in [
            (pos.checked_sub(1), "the station aft"),
            (Some(pos + 1), "the station forward"),
        ] {
            if let Some(&(si, sj)) = q.and_then(|q| members.get(q)) {
                cells.push((
                    self.hull.stations[si].points[sj][c],
                    format!("{words} ({})", self.hull.station_name(si)),
                ));
            }
        }
        cells
            .into_iter()
            .find(|(v, _)| same(*v))
            .map(|(v, cell)| Candidate {
                value: v,
                slip: typo::Slip::Copied { cell },
                step: 0.0,
            })
    }

    /// Everything about a point that reached the significance threshold: its suggestion,
    /// the section's opinion, a slip that explains it, and the confidence.
    fn judge(&self, w: &Worst, settings: &CheckSettings) -> Suspect {
        let (i, j) = w.cell;
        let kind = self.kind(w.line);
        let r = w.res.r;
        let value = self.points[i][j];
        let typed = self.hull.stations[i].points[j];
        let mut suggested = self.fair_point(kind, w.cell, r);
        let name = kind.describe();
        let mut agree = vec![name.clone()];
        let mut disagree = Vec::new();
        let mut score = (w.s / settings.significance).ln();
        // The section's opinion, in the same coordinate: it agrees when it sees a clear
        // offset of the same sign and at least half the size, and disagrees when it is
        // precise enough to see the offset and does not, or sees the opposite.
        if let Some((o, noise)) = self.section_offset(w.line, w.pos) {
            let s_section = o.abs() / noise;
            if o * r > 0.0
                && o.abs() >= 0.7 * r.abs() - noise
                && o.abs() <= 1.5 * r.abs() + noise
                && s_section >= 2.5
            {
                agree.push("section".into());
                score += (SECTION_AGREES + 0.5 * (s_section / 3.0).ln()).min(2.0 * SECTION_AGREES);
            } else if (o.abs() < 0.25 * r.abs() && r.abs() >= 4.0 * noise)
                || (o * r < 0.0 && o.abs() >= 2.0 * noise)
            {
                disagree.push("section".into());
                score -= SECTION_DISAGREES;
            }
        }
        // The buttocks' and diagonals' opinions: those whose crossing at the station the
        // point owns.
        let (cuts_agree, cuts_disagree) = self.cut_opinions(w.cell, distance_vec(value, suggested));
        if !cuts_agree.is_empty() {
            score += CUT_AGREES;
        }
        agree.extend(cuts_agree);
        disagree.extend(cuts_disagree);
        // A typing slip of the typed coordinate that lands on the fair value, sharply: the
        // fair value's uncertainty must be small beside the change the slip makes, or some
        // slip would land near any value.
        let tolerance = 2.0 * w.res.gain * w.sigma + 0.5 * self.resolution;
        let coords: Vec<(usize, f64)> = match kind {
            LineKind::Waterline(_) | LineKind::Flat => vec![(0, suggested[0])],
            LineKind::Keel => vec![(1, suggested[1])],
            LineKind::Girth(_) => {
                let n = normal(&self.points[i], j);
                let mut v = Vec::new();
                if n[0].abs() > 0.3 {
                    v.push((0, value[0] - r / n[0]));
                }
                if n[1].abs() > 0.3 {
                    v.push((1, value[1] - r / n[1]));
                }
                v
            }
        };
        // A value copied from a neighbouring cell (the likelier story when the typed value
        // repeats one), else a slip of its digits that lands on the fair value.
        let copied = coords
            .iter()
            .find_map(|&(c, fair)| self.copied_from(w.line, w.pos, c).map(|k| (c, k, fair)));
        let mut slip: Option<(usize, Candidate, f64)> = None;
        let slips = self.slips(w.cell);
        for &(c, fair) in coords.iter().filter(|_| copied.is_none()) {
            let candidates = slips(c);
            if let Some(best) =
                typo::best_explanation(typed[c], fair, tolerance, SHARP, &candidates)
            {
                let d = (best.value - fair).abs();
                if slip.as_ref().is_none_or(|s| d < s.2) {
                    slip = Some((c, best.clone(), d));
                }
            }
        }
        let units = self.hull.units;
        let reason = match (&slip, &copied) {
            (Some((c, cand, _)), _) => {
                score += SLIP_EXPLAINS;
                suggested = typed;
                suggested[*c] = cand.value;
                cand.slip.to_string()
            }
            (None, Some((c, cand, fair))) => {
                score += SLIP_EXPLAINS;
                suggested = typed;
                suggested[*c] = self.printed(*fair);
                cand.slip.to_string()
            }
            (None, None) => {
                for c in 0..2 {
                    if suggested[c] != typed[c] {
                        suggested[c] = self.printed(suggested[c]);
                    }
                }
                let off = distance(typed, suggested);
                if disagree.is_empty() {
                    format!(
                        "{} off the fair {name}{}; no simple typing slip explains it",
                        length(off, units),
                        if agree.len() > 1 {
                            " and its section"
                        } else {
                            ""
                        }
                    )
                } else {
                    format!(
                        "{} off the fair {name}, but on its fair section: a shape the stations do not resolve?",
                        length(off, units)
                    )
                }
            }
        };
        // Next to a line's end the prediction leans on one neighbour on that side, where the
        // hull ends or turns (a stem, a transom, a waterline running into the keel): the line
        // alone cannot tell a slip from the shape there.
        let near_end = w.res.shape.0 < 2 || w.res.shape.1 < 2;
        let mut confidence = confidence(score);
        if near_end && agree.len() < 2 && slip.is_none() && copied.is_none() {
            confidence = confidence.min(NEAR_END_CONFIDENCE);
        }
        Suspect {
            station: i,
            point: j,
            value: typed,
            suggested,
            confidence,
            off: distance(typed, suggested),
            significance: w.s,
            agree,
            disagree,
            reason,
        }
    }

    /// A value rounded as the table prints its offsets (to its step, and as the decimal
    /// number of that many places).
    fn printed(&self, v: f64) -> f64 {
        let r = (v / self.resolution).round() * self.resolution;
        let d = typo::decimals(self.resolution);
        if d < 6 {
            let f = 10f64.powi(d as i32);
            (r * f).round() / f
        } else {
            r
        }
    }

    /// Points on no line whose height is no waterline of the table, where their station lacks
    /// a waterline between its neighbouring points that the stations around it have: a
    /// mistyped height. Suggested: that waterline, when the half-breadth is fair there.
    fn off_waterline(&self, settings: &CheckSettings) -> Vec<Suspect> {
        let mut out = Vec::new();
        for (i, pts) in self.points.iter().enumerate() {
            for j in 1..pts.len().saturating_sub(1) {
                if !self.lines.on[i][j].is_empty() || pts[j][0] <= 0.0 {
                    continue;
                }
                let (za, zb) = (
                    pts[j - 1][1].min(pts[j + 1][1]),
                    pts[j - 1][1].max(pts[j + 1][1]),
                );
                for (l, line) in self.lines.lines.iter().enumerate() {
                    let LineKind::Waterline(level) = line.kind else {
                        continue;
                    };
                    if !(za < level && level < zb) || line.members.iter().any(|m| m.0 == i) {
                        continue;
                    }
                    let Some(after) = line.members.iter().position(|m| m.0 > i) else {
                        continue;
                    };
                    if after == 0 {
                        continue;
                    }
                    if let Some(s) = self.try_level(i, j, l, after, level, settings) {
                        out.push(s);
                    }
                }
            }
        }
        out
    }

    /// The point (i, j) moved to the waterline `level` (line `l`, between its members
    /// `after - 1` and `after`), if its half-breadth is fair there.
    fn try_level(
        &self,
        i: usize,
        j: usize,
        l: usize,
        after: usize,
        level: f64,
        settings: &CheckSettings,
    ) -> Option<Suspect> {
        let line = &self.lines.lines[l];
        let lo = after.saturating_sub(2);
        let hi = (after + 2).min(line.members.len());
        let cells = &line.members[lo..hi];
        let xs: Vec<f64> = cells.iter().map(|c| self.x[c.0]).collect();
        let w = lagrange_weights(&xs, self.x[i]);
        let pred: f64 = w
            .iter()
            .zip(cells)
            .map(|(w, c)| w * self.points[c.0][c.1][0])
            .sum();
        let gain = (1.0 + w.iter().map(|w| w * w).sum::<f64>()).sqrt();
        let mut scales: Vec<f64> = (0..line.members.len())
            .filter_map(|pos| self.corrected(l, pos).map(|r| r.r.abs() / r.gain))
            .collect();
        let sigma = robust_scale(&mut scales, self.floor);
        let typed = self.hull.stations[i].points[j];
        let y = typed[0];
        let fit = (y - pred).abs() / (gain * sigma);
        if fit >= settings.significance {
            return None;
        }
        let slip = typo::string_slips(typed[1])
            .into_iter()
            .find(|c| (c.value - level).abs() <= 1e-9 * level.abs().max(1.0));
        let mut score = 0.8 + (settings.significance / fit.max(1.0)).ln().min(1.0);
        let mut reason = format!(
            "z {} is no waterline of the table, and the station lacks {}, where its half-breadth is fair",
            lines::trim(typed[1]),
            line.kind.describe()
        );
        if let Some(c) = slip {
            score += 1.0;
            reason = format!("{reason}: {}", c.slip);
        }
        let suggested = [y, level];
        Some(Suspect {
            station: i,
            point: j,
            value: typed,
            suggested,
            confidence: confidence(score),
            off: distance(typed, suggested),
            significance: fit,
            agree: vec![line.kind.describe()],
            disagree: Vec::new(),
            reason,
        })
    }
}

/// Whether two lines compare the same thing (half-breadths, or girth lines' normals), so
/// that one's residuals say something about the other's.
fn same_family(a: LineKind, b: LineKind) -> bool {
    match (a, b) {
        (LineKind::Girth(_), LineKind::Girth(_)) => true,
        (a, b) => a.compares_y() && b.compares_y(),
    }
}

/// a − b.
fn distance_vec(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// A length for a reason text: mm for a hull in metres or mm, inches for feet.
fn length(v: f64, units: Units) -> String {
    match units {
        Units::Metre => format!("{:.0} mm", v * 1000.0),
        Units::Millimetre => format!("{v:.0} mm"),
        Units::Foot => format!("{:.1} in", v * 12.0),
    }
}

//! How a section is split before it is fitted: repeated points counted once, the straight
//! runs found, and the pieces between knuckles (corners, C0), tangent points and the ends of
//! flats (G1 joins, with the direction they share).

use super::flats::{Flat, find_flats, straightness_tolerance};
use super::note::{FitNote, FlatKind};
use crate::geom::{Vec2, bbox_diagonal, circle_tangent, dist2, dot, sub, turn, unit};

/// Points closer than this fraction of the section's diagonal count as one point.
const DUPLICATE_RELATIVE: f64 = 1e-12;

/// Two straight runs whose directions differ by less than this (radians) are one line.
const COLLINEAR_ANGLE: f64 = 1e-9;

/// A turn of the points' polyline above this many degrees at an unmarked point is noted as a
/// possible knuckle.
const SHARP_TURN_DEGREES: f64 = 60.0;

/// One piece of a section: the distinct points `first..=last`, straight or curved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Piece {
    pub first: usize,
    pub last: usize,
    /// `Some` for an exact straight piece (a flat).
    pub flat: Option<FlatKind>,
}

/// How two consecutive pieces meet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Join {
    /// A corner (a knuckle): the pieces share the point only.
    Corner,
    /// A tangent join along the unit direction (keel to deck), at the point `at`: the
    /// shared point, or on a flat's line between its last point and the curve, where a
    /// circle through the curve's nearest points touches the line. A table gives the last
    /// offset on a flat of side, not where the bilge leaves it, which is seldom at a
    /// waterline.
    Tangent { direction: Vec2, at: Vec2 },
}

/// A section split for fitting.
pub(super) struct Layout {
    /// The distinct points, keel to deck.
    pub points: Vec<Vec2>,
    /// For every input point, its index in `points`.
    pub map: Vec<usize>,
    /// For every distinct point, the first input point it stands for.
    pub original: Vec<usize>,
    pub pieces: Vec<Piece>,
    /// `joins[k]` joins pieces k and k + 1.
    pub joins: Vec<Join>,
}

impl Layout {
    /// The input index of distinct point i.
    pub(super) fn input(&self, i: usize) -> usize {
        self.original[i]
    }

    /// The tangents piece k leaves and arrives along, where joined tangentially.
    pub(super) fn tangents(&self, k: usize) -> [Option<Vec2>; 2] {
        let start = (k > 0).then(|| self.joins[k - 1]);
        let end = self.joins.get(k).copied();
        [start, end].map(|j| match j {
            Some(Join::Tangent { direction, .. }) => Some(direction),
            _ => None,
        })
    }

    /// Where pieces k and k + 1 meet: their shared point, or the tangent point found on a
    /// flat's line.
    pub(super) fn join_point(&self, k: usize) -> Vec2 {
        match self.joins[k] {
            Join::Tangent { at, .. } => at,
            Join::Corner => self.points[self.pieces[k].last],
        }
    }

    /// Whether pieces k and k + 1 meet away from their shared point (which then lies on the
    /// flat).
    pub(super) fn moved(&self, k: usize) -> bool {
        self.join_point(k) != self.points[self.pieces[k].last]
    }

    /// The points piece k is fitted to: its own, with its ends moved to where it meets its
    /// neighbours.
    pub(super) fn run_points(&self, k: usize) -> Vec<Vec2> {
        let p = self.pieces[k];
        let mut q = self.points[p.first..=p.last].to_vec();
        if k > 0 {
            q[0] = self.join_point(k - 1);
        }
        if k + 1 < self.pieces.len() {
            let last = q.len() - 1;
            q[last] = self.join_point(k);
        }
        q
    }
}

/// Splits the points: `knuckles` and `tangents` are input indices (checked: interior,
/// ascending, not both); `flats` turns the search for straight runs on. Notes go to `notes`.
pub(super) fn layout(
    input: &[Vec2],
    knuckles: &[usize],
    tangents: &[usize],
    flats: bool,
    notes: &mut Vec<FitNote>,
) -> Layout {
    let diag = bbox_diagonal(input);
    let eps2 = (DUPLICATE_RELATIVE * diag).powi(2);
    let mut points: Vec<Vec2> = Vec::with_capacity(input.len());
    let mut map = Vec::with_capacity(input.len());
    let mut original = Vec::with_capacity(input.len());
    for (i, &q) in input.iter().enumerate() {
        if points.last().is_some_and(|&l| dist2(l, q) <= eps2) {
            notes.push(FitNote::Repeated { point: i });
        } else {
            points.push(q);
            original.push(i);
        }
        map.push(points.len() - 1);
    }
    let n = points.len();
    let distinct = |marks: &[usize]| -> Vec<usize> {
        let mut v: Vec<usize> = marks
            .iter()
            .map(|&k| map[k])
            .filter(|&k| k > 0 && k + 1 < n)
            .collect();
        v.dedup();
        v
    };
    let knuckles = distinct(knuckles);
    let tangents = distinct(tangents);
    let found: Vec<Flat> = if flats && n >= 2 {
        find_flats(&points, &knuckles, straightness_tolerance(&points, diag))
    } else {
        Vec::new()
    };
    // Breakpoints: the marks and the ends of every flat.
    let mut cuts: Vec<usize> = knuckles.iter().chain(&tangents).copied().collect();
    for f in &found {
        cuts.push(f.first);
        cuts.push(f.last);
    }
    cuts.retain(|&k| k > 0 && k + 1 < n);
    cuts.sort_unstable();
    cuts.dedup();
    let mut bounds = vec![0];
    bounds.extend(&cuts);
    bounds.push(n.saturating_sub(1));
    let pieces: Vec<Piece> = bounds
        .windows(2)
        .map(|w| Piece {
            first: w[0],
            last: w[1],
            flat: found
                .iter()
                .find(|f| f.first <= w[0] && w[1] <= f.last)
                .map(|f| f.kind),
        })
        .collect();
    for f in &found {
        notes.push(FitNote::Flat {
            first: original[f.first],
            last: original[f.last],
            kind: f.kind,
        });
    }
    let mut joins = Vec::with_capacity(pieces.len().saturating_sub(1));
    let mut movable_joins = Vec::with_capacity(joins.capacity());
    for k in 1..pieces.len() {
        let (before, after) = (pieces[k - 1], pieces[k]);
        let at = before.last;
        let marked = tangents.binary_search(&at).is_ok();
        let join = if knuckles.binary_search(&at).is_ok() {
            Join::Corner
        } else {
            tangent_join(&points, before, after, marked, notes, &original)
        };
        movable_joins.push(matches!(join, Join::Tangent { .. }) && movable(before, after, marked));
        joins.push(join);
    }
    place_joins(&points, &pieces, &mut joins, &movable_joins);
    sharp_turns(&points, &pieces, &joins, &knuckles, &original, notes);
    Layout {
        points,
        map,
        original,
        pieces,
        joins,
    }
}

/// The join at the point between two pieces that is not a knuckle: tangent along the
/// straight neighbour (or, between two curved pieces at a tangent mark, along the circle
/// through the point and its neighbours). Where the direction cannot be kept — two straight
/// runs at an angle, or a curved neighbour that would have to start backwards — a corner.
fn tangent_join(
    q: &[Vec2],
    before: Piece,
    after: Piece,
    marked: bool,
    notes: &mut Vec<FitNote>,
    original: &[usize],
) -> Join {
    let at = before.last;
    let incoming = unit(sub(q[at], q[before.last - 1])).unwrap_or([1.0, 0.0]);
    let outgoing = unit(sub(q[after.first + 1], q[at])).unwrap_or([1.0, 0.0]);
    let corner = |notes: &mut Vec<FitNote>| {
        if marked {
            notes.push(FitNote::TangentDropped {
                point: original[at],
                degrees: turn(incoming, outgoing).abs().to_degrees(),
            });
        }
        Join::Corner
    };
    let direction = match (before.flat.is_some(), after.flat.is_some()) {
        (true, true) => {
            if turn(incoming, outgoing).abs() < COLLINEAR_ANGLE {
                incoming
            } else {
                return corner(notes);
            }
        }
        (true, false) => incoming,
        (false, true) => outgoing,
        (false, false) => circle_tangent(q[at - 1], q[at], q[at + 1]),
    };
    // The curved neighbours must be able to leave and arrive along it.
    if dot(direction, incoming) <= 0.0 || dot(direction, outgoing) <= 0.0 {
        return corner(notes);
    }
    Join::Tangent {
        direction,
        at: q[at],
    }
}

/// Whether the join of a curve and a flat may lie away from their shared point, on the
/// flat's line: only at the end of a flat found in the points. A marked tangent point is
/// where the user says the curve leaves the flat, and a table's flat-of-bottom point is the
/// half-siding of the flat itself; a flat of side or a straight run ends at whichever
/// waterline happens to be the last on it.
fn movable(before: Piece, after: Piece, marked: bool) -> bool {
    !marked
        && matches!(
            (before.flat, after.flat),
            (None, Some(FlatKind::Side | FlatKind::Straight))
                | (Some(FlatKind::Side | FlatKind::Straight), None)
        )
}

/// Moves the movable tangent joins of every curved piece to where a circle through the
/// piece's points touches the flat's line: between two movable joins with one point between
/// them, the circle through it that touches both lines; else, at each movable end, the
/// circle through the two nearest points (or the only one and the far end). A circular
/// bilge so gets its own tangent points.
fn place_joins(q: &[Vec2], pieces: &[Piece], joins: &mut [Join], movable: &[bool]) {
    for (k, piece) in pieces.iter().enumerate() {
        if piece.flat.is_some() {
            continue;
        }
        let start = (k > 0 && movable[k - 1]).then(|| k - 1);
        let end = (k < joins.len() && movable[k]).then_some(k);
        let direction = |joins: &[Join], j: usize| match joins[j] {
            Join::Tangent { direction, .. } => Some(direction),
            Join::Corner => None,
        };
        let c: Vec<Vec2> = q[piece.first..=piece.last].to_vec();
        let last = c.len() - 1;
        if let (Some(s), Some(e)) = (start, end)
            && last == 2
            && let (Some(d0), Some(d1)) = (direction(joins, s), direction(joins, e))
            && let Some((a, b)) = inscribed(c[0], d0, c[2], [-d1[0], -d1[1]], c[1])
        {
            set_at(&mut joins[s], a);
            set_at(&mut joins[e], b);
            continue;
        }
        if let Some(s) = start
            && let Some(d) = direction(joins, s)
        {
            set_at(&mut joins[s], touching_point(&c, d));
        }
        if let Some(e) = end
            && let Some(d) = direction(joins, e)
        {
            let mut back = c.clone();
            back.reverse();
            set_at(&mut joins[e], touching_point(&back, [-d[0], -d[1]]));
        }
    }
}

fn set_at(join: &mut Join, point: Vec2) {
    if let Join::Tangent { at, .. } = join {
        *at = point;
    }
}

/// The tangent points of the circle through p that touches the line through a0 along d0
/// and the line through a1 along d1 (each d pointing from its line's point into the curve),
/// where both lie between their line's point and p.
fn inscribed(a0: Vec2, d0: Vec2, a1: Vec2, d1: Vec2, p: Vec2) -> Option<(Vec2, Vec2)> {
    // Unit normals towards p, and the centre C = X + r w at distance r from both lines.
    let normal = |a: Vec2, d: Vec2| {
        let n = [-d[1], d[0]];
        if dot(n, sub(p, a)) < 0.0 {
            [d[1], -d[0]]
        } else {
            n
        }
    };
    let (n0, n1) = (normal(a0, d0), normal(a1, d1));
    let det = n0[0] * n1[1] - n0[1] * n1[0];
    if det.abs() < 1e-9 {
        return None;
    }
    // Solves n0·C = c0 + r, n1·C = c1 + r for C as X + r w.
    let (c0, c1) = (dot(n0, a0), dot(n1, a1));
    let solve = |b0: f64, b1: f64| {
        [
            (b0 * n1[1] - b1 * n0[1]) / det,
            (n0[0] * b1 - n1[0] * b0) / det,
        ]
    };
    let x = solve(c0, c1);
    let w = solve(1.0, 1.0);
    // |X + r w − p|² = r².
    let e = sub(x, p);
    let (qa, qb, qc) = (dot(w, w) - 1.0, 2.0 * dot(w, e), dot(e, e));
    let disc = qb * qb - 4.0 * qa * qc;
    if !(disc >= 0.0) || qa.abs() < 1e-12 {
        return None;
    }
    let within = |a: Vec2, d: Vec2, t: Vec2| {
        let s = dot(sub(t, a), d);
        s >= 0.0 && s < dot(sub(p, a), d)
    };
    [
        (-qb - disc.sqrt()) / (2.0 * qa),
        (-qb + disc.sqrt()) / (2.0 * qa),
    ]
    .into_iter()
    .filter(|&r| r > 0.0)
    .map(|r| {
        let centre = [x[0] + r * w[0], x[1] + r * w[1]];
        (
            [centre[0] - r * n0[0], centre[1] - r * n0[1]],
            [centre[0] - r * n1[0], centre[1] - r * n1[1]],
        )
    })
    .find(|&(t0, t1)| within(a0, d0, t0) && within(a1, d1, t1))
}

/// Where a curve leaves a flat's line: `c` are the curve's points from the flat's end point
/// c[0] outwards, and `d` the unit direction from there into the curve. The point a + s d
/// (0 ≤ s, before the nearest curve point) where a circle through the next two points (or
/// the only one and the far end) touches the line; a circular bilge gives its own tangent
/// point. The flat's end point itself where there is no such circle.
fn touching_point(c: &[Vec2], d: Vec2) -> Vec2 {
    let a = c[0];
    if c.len() < 3 {
        return a;
    }
    let (p1, p2) = (c[1], c[2]);
    // The normal towards the points, and their distances from the line.
    let mut n = [-d[1], d[0]];
    if dot(n, sub(p1, a)) < 0.0 {
        n = [d[1], -d[0]];
    }
    let (h1, h2) = (dot(n, sub(p1, a)), dot(n, sub(p2, a)));
    let s_max = dot(sub(p1, a), d);
    if !(h1 > 0.0 && h2 > 0.0 && s_max > 0.0) {
        return a;
    }
    // |J − P1|² h2 = |J − P2|² h1 with J = a + s d: a quadratic in s.
    let (e1, e2) = (sub(a, p1), sub(a, p2));
    let (g1, g2) = (dot(d, e1), dot(d, e2));
    let (l1, l2) = (dot(e1, e1), dot(e2, e2));
    let qa = h2 - h1;
    let qb = 2.0 * (g1 * h2 - g2 * h1);
    let qc = l1 * h2 - l2 * h1;
    let roots: Vec<f64> = if qa.abs() <= 1e-12 * (h1 + h2) {
        if qb != 0.0 { vec![-qc / qb] } else { vec![] }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc < 0.0 {
            vec![]
        } else {
            let r = disc.sqrt();
            vec![(-qb - r) / (2.0 * qa), (-qb + r) / (2.0 * qa)]
        }
    };
    roots
        .into_iter()
        .filter(|&s| s > 0.0 && s < s_max)
        .min_by(|x, y| x.total_cmp(y))
        .map_or(a, |s| [a[0] + s * d[0], a[1] + s * d[1]])
}

/// The smallest turn of the polyline, in degrees, at the point after a flat's tangent join
/// (or before one) that says the section goes on bending there: a bilge leaving the flat of
/// bottom. A chine's panel runs on straight, and its points turn by round-off only.
const BILGE_TURN_DEGREES: f64 = 3.0;

/// Notes the unmarked interior points where the polyline turns sharply (a chine not marked),
/// except inside a flat, between two flats, and where a flat meets a curve tangentially and
/// the curve goes on bending the same way (a tight bilge seen at few waterlines turns the
/// polyline sharply where it leaves the flat of bottom, and is no chine).
fn sharp_turns(
    q: &[Vec2],
    pieces: &[Piece],
    joins: &[Join],
    knuckles: &[usize],
    original: &[usize],
    notes: &mut Vec<FitNote>,
) {
    let interior = original.iter().enumerate().take(q.len().saturating_sub(1));
    for (i, &point) in interior.skip(1) {
        if knuckles.binary_search(&i).is_ok() {
            continue;
        }
        let inside_flat = pieces
            .iter()
            .any(|p| p.flat.is_some() && p.first < i && i < p.last);
        let corner_between_flats = pieces.windows(2).zip(joins).any(|(w, j)| {
            w[0].last == i && w[0].flat.is_some() && w[1].flat.is_some() && *j == Join::Corner
        });
        if inside_flat || corner_between_flats {
            continue;
        }
        let Some(angle) = turn_at(q, i) else {
            continue;
        };
        let degrees = angle.abs().to_degrees();
        if degrees > SHARP_TURN_DEGREES && !bilge_off_flat(q, pieces, joins, i, angle) {
            notes.push(FitNote::SharpTurn { point, degrees });
        }
    }
}

/// The turn of the polyline at interior point i, in radians (None at a repeated point).
fn turn_at(q: &[Vec2], i: usize) -> Option<f64> {
    let a = unit(sub(q[i], q[i - 1]))?;
    let b = unit(sub(q[i + 1], q[i]))?;
    Some(turn(a, b))
}

/// Whether point i is where a flat meets a curve by a tangent join, and the polyline's next
/// turn away from the flat (at i + 1 after a flat, at i − 1 before one) bends the same way as
/// `angle` by [`BILGE_TURN_DEGREES`] or more.
fn bilge_off_flat(q: &[Vec2], pieces: &[Piece], joins: &[Join], i: usize, angle: f64) -> bool {
    let tangent = |k: usize| matches!(joins.get(k), Some(Join::Tangent { .. }));
    let beyond = pieces.windows(2).enumerate().find_map(|(k, w)| {
        if !tangent(k) {
            return None;
        }
        if w[0].last == i && w[0].flat.is_some() && w[1].flat.is_none() {
            (i + 2 < q.len()).then_some(i + 1)
        } else if w[1].first == i && w[1].flat.is_some() && w[0].flat.is_none() {
            (i >= 2).then(|| i - 1)
        } else {
            None
        }
    });
    beyond
        .and_then(|j| turn_at(q, j))
        .is_some_and(|next| next * angle > 0.0 && next.abs().to_degrees() >= BILGE_TURN_DEGREES)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circular_bilge_leaves_the_flat_of_side_at_its_tangent_point() {
        // Bilge radius 3 about (4, 3.5): it meets the side y = 7 at z = 3.5, between the
        // waterlines 3.25 and 4.875.
        let y = |z: f64| 4.0 + (9.0 - (3.5 - z).powi(2)).sqrt();
        let q = vec![
            [0.0, 0.5],
            [4.0, 0.5],
            [y(1.625), 1.625],
            [y(3.25), 3.25],
            [7.0, 4.875],
            [7.0, 6.5],
        ];
        let mut notes = Vec::new();
        let l = layout(&q, &[], &[], true, &mut notes);
        assert_eq!(l.pieces.len(), 3);
        let j = l.join_point(1);
        assert!(crate::geom::dist(j, [7.0, 3.5]) < 1e-9, "{j:?}");
        assert!(l.moved(1));
        assert_eq!(l.run_points(1).last(), Some(&j));
        let marked = layout(&q, &[], &[4], true, &mut notes);
        assert!(!marked.moved(1), "a marked tangent point stays put");
    }

    #[test]
    fn a_midship_section_splits_into_flat_bilge_and_side() {
        let q = vec![
            [0.0, 0.0],
            [5.6, 0.0],
            [7.05, 0.4875],
            [7.871, 1.625],
            [8.0, 3.25],
            [8.0, 4.875],
            [8.0, 6.5],
        ];
        let mut notes = Vec::new();
        let l = layout(&q, &[], &[], true, &mut notes);
        let spans: Vec<(usize, usize, bool)> = l
            .pieces
            .iter()
            .map(|p| (p.first, p.last, p.flat.is_some()))
            .collect();
        assert_eq!(spans, vec![(0, 1, true), (1, 4, false), (4, 6, true)]);
        assert_eq!(l.tangents(1), [Some([1.0, 0.0]), Some([0.0, 1.0])]);
        assert!(!l.moved(0), "the flat of bottom ends at its point");
        // The bilge (radius 2.4 about (5.6, 2.4)) reaches the side at z = 2.4, below point 4.
        let j = l.join_point(1);
        assert!(crate::geom::dist(j, [8.0, 2.4]) < 2e-3, "{j:?}");
        assert!(
            notes.iter().all(|n| matches!(n, FitNote::Flat { .. })),
            "{notes:?}"
        );
        let l = layout(&q, &[4], &[], true, &mut notes);
        assert_eq!(l.joins[1], Join::Corner, "a knuckle wins");
        let l = layout(&q, &[], &[], false, &mut notes);
        assert_eq!(l.pieces.len(), 1, "detection off");
    }

    fn sharp_turn_points(notes: &[FitNote]) -> Vec<usize> {
        notes
            .iter()
            .filter_map(|n| match n {
                FitNote::SharpTurn { point, .. } => Some(*point),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_tight_bilge_off_the_flat_of_bottom_is_no_chine_but_a_nearly_straight_panel_is() {
        // A fine forebody's flat keel, then an elliptic bilge seen at the classic waterlines:
        // the polyline turns 69° where it leaves the flat, and goes on turning.
        let (k, a, depth) = (0.05, 0.6, 9.75);
        let mut bilge = vec![[0.0, 0.0], [k, 0.0]];
        for z in [0.4875, 1.625, 3.25, 4.875, 6.5, 8.125, 9.75] {
            let s: f64 = (depth - z) / depth;
            bilge.push([k + a * (1.0 - s * s).sqrt(), z]);
        }
        let mut notes = Vec::new();
        let l = layout(&bilge, &[], &[], true, &mut notes);
        assert!(matches!(l.joins[0], Join::Tangent { .. }), "{:?}", l.joins);
        assert_eq!(sharp_turn_points(&notes), Vec::<usize>::new(), "{notes:?}");
        // A flat bottom, then an unmarked chine and a flared side that bends by 2° a point
        // (not straight enough to be a flat): the turn of 70° at the chine is worth a word,
        // because the side's points run on all but straight.
        let mut chine = vec![[0.0, 0.0], [2.0, 0.0]];
        for degrees in [70.0_f64, 72.0, 74.0] {
            let [y, z] = chine[chine.len() - 1];
            let d = degrees.to_radians();
            chine.push([y + 1.5 * d.cos(), z + 1.5 * d.sin()]);
        }
        let mut notes = Vec::new();
        layout(&chine, &[], &[], true, &mut notes);
        assert_eq!(sharp_turn_points(&notes), vec![1], "{notes:?}");
    }
}

//! Slab cells of a triangle where a type-2 atom's level set runs: the same decomposition as
//! [`super::triangle_cells`], on the `Real` rung. The atom's s_ext pieces have `Real` data
//! (offsets of ∂A's corners are circles about constructed points), so critical values,
//! crossings and heights are `Real`s, compared exactly (`exact::real`: filter, refinement,
//! separation bound). The exact pieces of the triangle are lifted to the same rung.
//!
//! Zero tests at the separation bound are the slow case. They are kept to coincidences the
//! construction cannot name: each critical point records the pieces it was built from, so a
//! bound's height on a critical line through its own point is read off that point
//! (`proofs/regions.md` §2); other coincidences are tested exactly, only where certified
//! enclosures do not put the point off the curve (`RealGeometry::certainly_off_f64`).

use super::{
    between_enclosed, group_crossings, Bound, Cell, Curves, Height, Num, PartitionError, Piece,
    Slab, TriangleCells,
};
use crate::exact::{OneRoot, Rational, Real, Sign};
use crate::geodesic::atom_level::{EdgeMarks, RealLevelPiece};
use crate::geom::curve::QPoint;
use crate::geom::curve::RootPoint;
use crate::geom::intersect::real::{
    circle_circle, segment_circle, segment_segment, vertical_crossings, RealCircleCircle,
    RealLineCircle, SegmentSegment,
};
use crate::geom::real_curve::{orient, RealCircle, RealPoint, RealSegment};
use crate::law::strategy::Strategy;
use std::cmp::Ordering;

/// A deciding curve's piece on the `Real` rung.
#[derive(Clone, Debug)]
pub(crate) enum RPiece {
    Seg(RealSegment),
    /// The counter-clockwise arc from start to end (the whole circle when `full`).
    Arc {
        circle: RealCircle,
        start: RealPoint,
        end: RealPoint,
        full: bool,
    },
}

fn cross(a: &[Real; 2], b: &[Real; 2]) -> Sign {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0])).sign()
}

impl RPiece {
    fn from_exact(p: &Piece) -> Option<RPiece> {
        match p {
            Piece::Line { a, b, .. } => RealSegment::new(a.into(), b.into()).ok().map(RPiece::Seg),
            Piece::Arc(arc) => {
                let c = arc.circle();
                let circle = RealCircle::new(
                    RealPoint::from_rationals(c.center[0].clone(), c.center[1].clone()),
                    Real::from_sqrt_sum(&c.radius),
                )
                .ok()?;
                Some(RPiece::Arc {
                    circle,
                    start: arc.start().into(),
                    end: arc.end().into(),
                    full: arc.is_full(),
                })
            }
        }
    }

    fn from_level(p: RealLevelPiece) -> Option<RPiece> {
        match p {
            RealLevelPiece::Segment(a, b) => RealSegment::new(a, b).ok().map(RPiece::Seg),
            RealLevelPiece::Arc { circle, start, end } => {
                let full = start.same_point(&end);
                Some(RPiece::Arc {
                    circle,
                    start,
                    end,
                    full,
                })
            }
        }
    }

    /// Is q (known to lie on the piece's curve) on the piece? Never a test of q against the
    /// curve itself, which would be an exact zero at the separation bound.
    fn holds(&self, q: &RealPoint) -> bool {
        match self {
            RPiece::Seg(s) => {
                // 0 <= (q − p)·(r − p) <= |r − p|².
                let d = s.q().minus(s.p());
                let v = q.minus(s.p());
                let t = v[0].mul(&d[0]).add(&v[1].mul(&d[1]));
                let len2 = d[0].mul(&d[0]).add(&d[1].mul(&d[1]));
                t.sign() != Sign::Negative && t <= len2
            }
            RPiece::Arc {
                circle,
                start,
                end,
                full,
            } => {
                if *full {
                    return true;
                }
                let c = circle.center();
                let (a, b, v) = (start.minus(c), end.minus(c), q.minus(c));
                if cross(&a, &b) != Sign::Negative {
                    cross(&a, &v) != Sign::Negative && cross(&v, &b) != Sign::Negative
                } else {
                    cross(&a, &v) != Sign::Negative || cross(&v, &b) != Sign::Negative
                }
            }
        }
    }

    /// Could the two pieces be the same (same curve, same ends)? `false` when certified
    /// enclosures tell them apart: an end (either way round for a segment) or, for arcs, a
    /// centre or radius with disjoint enclosures. A screen before [`RPiece::same_as`]; it
    /// never answers "same".
    fn maybe_same(&self, o: &RPiece) -> bool {
        let apart = |a: &Real, b: &Real| {
            let disjoint = |x: (f64, f64), y: (f64, f64)| x.1 < y.0 || y.1 < x.0;
            disjoint(a.enclose_cached_f64(), b.enclose_cached_f64())
                || disjoint(a.enclose_f64(), b.enclose_f64())
        };
        let ends_may_match = |a: &[RealPoint], b: &[RealPoint]| {
            a.len() == b.len()
                && (a.iter().zip(b).all(|(x, y)| !x.certainly_apart_f64(y))
                    || a.iter()
                        .zip(b.iter().rev())
                        .all(|(x, y)| !x.certainly_apart_f64(y)))
        };
        match (self, o) {
            (RPiece::Seg(_), RPiece::Seg(_)) => ends_may_match(&self.ends(), &o.ends()),
            (RPiece::Arc { circle: c1, .. }, RPiece::Arc { circle: c2, .. }) => {
                !c1.center().certainly_apart_f64(c2.center())
                    && !apart(c1.radius(), c2.radius())
                    && ends_may_match(&self.ends(), &o.ends())
            }
            _ => false,
        }
    }

    /// Exactly the same piece (same curve, same ends; a segment either way).
    fn same_as(&self, o: &RPiece) -> bool {
        let zero = |x: &Real, y: &Real| x.sub(y).sign() == Sign::Zero;
        let pt = |a: &RealPoint, b: &RealPoint| zero(&a.x, &b.x) && zero(&a.y, &b.y);
        match (self, o) {
            (RPiece::Seg(a), RPiece::Seg(b)) => {
                (pt(a.p(), b.p()) && pt(a.q(), b.q())) || (pt(a.p(), b.q()) && pt(a.q(), b.p()))
            }
            (
                RPiece::Arc {
                    circle: c1,
                    start: s1,
                    end: e1,
                    full: f1,
                },
                RPiece::Arc {
                    circle: c2,
                    start: s2,
                    end: e2,
                    full: f2,
                },
            ) => {
                f1 == f2
                    && pt(c1.center(), c2.center())
                    && zero(c1.radius_squared(), c2.radius_squared())
                    && (*f1 || (pt(s1, s2) && pt(e1, e2)))
            }
            _ => false,
        }
    }

    fn ends(&self) -> Vec<RealPoint> {
        match self {
            RPiece::Seg(s) => vec![s.p().clone(), s.q().clone()],
            RPiece::Arc { full: true, .. } => Vec::new(),
            RPiece::Arc { start, end, .. } => vec![start.clone(), end.clone()],
        }
    }

    /// Crossings with the vertical line x = xs (strictly between critical values), with the
    /// branch: 0 for a segment, −1 / +1 for an arc's lower / upper half.
    fn crossings(&self, xs: &Rational) -> Vec<(Real, i8)> {
        let x = Real::from_rational(xs.clone());
        match self {
            RPiece::Seg(s) => {
                let (p, q) = (s.p(), s.q());
                let inside = |lo: &Real, hi: &Real| *lo < x && x < *hi;
                if !(inside(&p.x, &q.x) || inside(&q.x, &p.x)) {
                    return Vec::new();
                }
                let Ok(slope) = q.y.sub(&p.y).div(&q.x.sub(&p.x)) else {
                    return Vec::new();
                };
                vec![(p.y.add(&x.sub(&p.x).mul(&slope)), 0)]
            }
            RPiece::Arc { circle, .. } => {
                let ys = vertical_crossings(circle, xs);
                let n = ys.len();
                ys.into_iter()
                    .enumerate()
                    .filter(|(_, y)| self.holds(&RealPoint::new(x.clone(), y.clone())))
                    // Ascending: with two crossings the first is on the lower half. One
                    // crossing would be a tangency, at a critical x: never here.
                    .map(|(k, y)| (y, if n == 2 && k == 0 { -1 } else { 1 }))
                    .collect()
            }
        }
    }

    fn meet(&self, o: &RPiece) -> Vec<RealPoint> {
        let pts: Vec<RealPoint> = match (self, o) {
            (RPiece::Seg(a), RPiece::Seg(b)) => match segment_segment(a, b) {
                SegmentSegment::NoIntersect => Vec::new(),
                SegmentSegment::OneIntersect(p) => vec![p],
                SegmentSegment::Overlapping(p, q) => vec![p, q],
            },
            (RPiece::Seg(s), RPiece::Arc { circle, .. })
            | (RPiece::Arc { circle, .. }, RPiece::Seg(s)) => match segment_circle(s, circle) {
                RealLineCircle::NoIntersect => Vec::new(),
                RealLineCircle::Tangent(p) | RealLineCircle::OneIntersect(p) => vec![p],
                RealLineCircle::TwoIntersects(p, q) => vec![p, q],
            },
            (RPiece::Arc { circle: c1, .. }, RPiece::Arc { circle: c2, .. }) => {
                match circle_circle(c1, c2) {
                    RealCircleCircle::NoIntersect => Vec::new(),
                    RealCircleCircle::Tangent(p) => vec![p],
                    RealCircleCircle::TwoIntersects(p, q) => vec![p, q],
                    // One circle: the arcs' ends that lie on the other arc.
                    RealCircleCircle::Overlapping => {
                        let mut v: Vec<RealPoint> =
                            self.ends().into_iter().filter(|p| o.holds(p)).collect();
                        v.extend(o.ends().into_iter().filter(|p| self.holds(p)));
                        return v;
                    }
                }
            }
        };
        // Segment extents are already enforced by the segment primitives; arcs' are not.
        let arc = |x: &RPiece| matches!(x, RPiece::Arc { .. });
        pts.into_iter()
            .filter(|p| (!arc(self) || self.holds(p)) && (!arc(o) || o.holds(p)))
            .collect()
    }
}

/// A critical point and the bounds it is known to lie on: a piece (with its branch when
/// known) or an edge.
pub(crate) struct Event {
    p: RealPoint,
    /// The same point on the `OneRoot` rung when it was built from exact curves only
    /// (vertices, lifted pieces' ends, extremes and meets): its comparisons with other such
    /// points are then exact and cheap, never a zero test at a separation bound.
    exact: Option<RootPoint>,
    x: Num,
    y: Num,
    on: Vec<(Bound, bool)>,
}

impl Event {
    fn real(p: RealPoint, on: Vec<(Bound, bool)>) -> Event {
        let (x, y) = (Num::Re(p.x.clone()), Num::Re(p.y.clone()));
        Event {
            p,
            exact: None,
            x,
            y,
            on,
        }
    }

    fn exact(e: RootPoint, on: Vec<(Bound, bool)>) -> Event {
        Event {
            p: RealPoint::from(&e),
            x: Num::One(e.x()),
            y: Num::One(e.y()),
            exact: Some(e),
            on,
        }
    }
}

/// The `Real` curves of a triangle and its critical points by critical line.
pub(crate) struct RealGeometry {
    pieces: Vec<RPiece>,
    /// Per piece, its exact form when it lifts one.
    exact: Vec<Option<Piece>>,
    events: Vec<Vec<Event>>,
}

impl RealGeometry {
    /// Does bound b pass through e (exactly)? Known provenance first; otherwise an exact
    /// test, run only when doubles put e close to b.
    fn passes(&self, verts: &[QPoint; 3], b: Bound, e: &Event) -> bool {
        let (p, known) = (&e.p, &e.on);
        let branch_ok = |circle: &RealCircle, branch: i8| match p.y.cmp(&circle.center().y) {
            Ordering::Greater => branch > 0,
            Ordering::Less => branch < 0,
            Ordering::Equal => true,
        };
        for (kb, branch_checked) in known {
            match (kb, b) {
                (Bound::Edge(a), Bound::Edge(c)) if *a == c => return true,
                (Bound::Piece(a, _), Bound::Piece(c, branch)) if *a == c => {
                    if *branch_checked {
                        if *kb == b {
                            return true;
                        }
                        continue;
                    }
                    return match self.pieces.get(c) {
                        Some(RPiece::Arc { circle, .. }) => branch_ok(circle, branch),
                        _ => true,
                    };
                }
                _ => {}
            }
        }
        // An exact point against an edge or an exact piece: on the `OneRoot` rung.
        if let Some(q) = &e.exact {
            match b {
                Bound::Edge(_) => return super::passes_exact(verts, None, b, q),
                Bound::Piece(i, _) => {
                    if let Some(Some(piece)) = self.exact.get(i) {
                        return super::passes_exact(verts, Some(piece), b, q);
                    }
                }
            }
        }
        // On a piece of the same circle as one it is known to lie on (the halves of one
        // circle, cut apart): on the curve, structurally; only the branch is left.
        if let Bound::Piece(c, branch) = b {
            if let Some(RPiece::Arc { circle, .. }) = self.pieces.get(c) {
                let same_circle = known.iter().any(|(kb, _)| match kb {
                    Bound::Piece(a, _) => match self.pieces.get(*a) {
                        Some(RPiece::Arc { circle: o, .. }) => {
                            o.center().x.same_form(&circle.center().x)
                                && o.center().y.same_form(&circle.center().y)
                                && o.radius_squared().same_form(circle.radius_squared())
                        }
                        _ => false,
                    },
                    Bound::Edge(_) => false,
                });
                if same_circle {
                    return branch_ok(circle, branch);
                }
            }
        }
        // Certainly off b (its defining value certainly non-zero at p, by outward-rounded
        // intervals over the nodes' cached enclosures, then over tight ones): not through e.
        // Otherwise the exact test decides.
        if self.certainly_off_f64(verts, b, p, false) || self.certainly_off_f64(verts, b, p, true) {
            return false;
        }
        match b {
            Bound::Edge(k) => {
                let (a, c) = (&verts[k], &verts[(k + 1) % 3]);
                orient(
                    &RealPoint::from_rationals(a[0].clone(), a[1].clone()),
                    &RealPoint::from_rationals(c[0].clone(), c[1].clone()),
                    p,
                ) == Sign::Zero
            }
            Bound::Piece(i, branch) => match self.pieces.get(i) {
                Some(RPiece::Seg(s)) => s.line().side(p) == Sign::Zero,
                Some(RPiece::Arc { circle, .. }) => {
                    circle.side(p) == Sign::Zero && branch_ok(circle, branch)
                }
                None => false,
            },
        }
    }

    /// Is p certainly off b's curve (edge line, segment line or circle): the curve's value
    /// at p certainly non-zero by outward-rounded intervals over the cached enclosures, or
    /// (`tight`) over enclosures refined to two ulps? `proofs/double-filters.md`.
    fn certainly_off_f64(&self, verts: &[QPoint; 3], b: Bound, p: &RealPoint, tight: bool) -> bool {
        use crate::exact::oneroot::iv;
        let e = |r: &Real| {
            if tight {
                r.enclose_f64()
            } else {
                r.enclose_cached_f64()
            }
        };
        let ep = |q: &RealPoint| (e(&q.x), e(&q.y));
        let cross = |a: ((f64, f64), (f64, f64)), c: ((f64, f64), (f64, f64))| {
            let (px, py) = ep(p);
            iv::sub(
                iv::mul(iv::sub(c.0, a.0), iv::sub(py, a.1)),
                iv::mul(iv::sub(c.1, a.1), iv::sub(px, a.0)),
            )
        };
        let v = match b {
            Bound::Edge(k) => {
                let f = crate::exact::rational::enclose_f64;
                let (a, c) = (&verts[k], &verts[(k + 1) % 3]);
                cross((f(&a[0]), f(&a[1])), (f(&c[0]), f(&c[1])))
            }
            Bound::Piece(i, _) => match self.pieces.get(i) {
                Some(RPiece::Seg(s)) => cross(ep(s.p()), ep(s.q())),
                Some(RPiece::Arc { circle, .. }) => {
                    let ((px, py), (cx, cy)) = (ep(p), ep(circle.center()));
                    let (dx, dy) = (iv::sub(px, cx), iv::sub(py, cy));
                    iv::sub(
                        iv::add(iv::mul(dx, dx), iv::mul(dy, dy)),
                        e(circle.radius_squared()),
                    )
                }
                None => return false,
            },
        };
        v.0 > 0.0 || v.1 < 0.0
    }

    pub(super) fn height_at(&self, verts: &[QPoint; 3], b: Bound, line: usize, x: &Num) -> Height {
        if let Some(e) = self
            .events
            .get(line)
            .and_then(|ev| ev.iter().find(|e| self.passes(verts, b, e)))
        {
            return Height::Event(e.y.clone());
        }
        match b {
            Bound::Piece(i, branch) => Height::Generic(self.height(i, branch, &x.real())),
            Bound::Edge(k) => {
                let (p, q) = (&verts[k], &verts[(k + 1) % 3]);
                let slope = (&q[1] - &p[1]) / (&q[0] - &p[0]);
                Height::Generic(
                    Real::from_rational(p[1].clone()).add(
                        &x.real()
                            .sub(&Real::from_rational(p[0].clone()))
                            .mul(&Real::from_rational(slope)),
                    ),
                )
            }
        }
    }

    /// Piece i's height at x (its branch's), as a `Real`.
    pub(super) fn height(&self, i: usize, branch: i8, x: &Real) -> Real {
        match self.pieces.get(i) {
            Some(RPiece::Seg(s)) => {
                let (p, q) = (s.p(), s.q());
                match q.y.sub(&p.y).div(&q.x.sub(&p.x)) {
                    Ok(slope) => p.y.add(&x.sub(&p.x).mul(&slope)),
                    // Invariant: a vertical segment lies on one critical line and bounds no
                    // slab, so its height is never asked; its lower end is the limit anyway.
                    Err(_) => p.y.clone(),
                }
            }
            Some(RPiece::Arc { circle, .. }) => {
                let c = circle.center();
                let dx = x.sub(&c.x);
                // Invariant: x lies in the branch's closed x-extent (a bound is defined across
                // its slab), so r² − dx² ≥ 0, and it is 0 exactly at the extent's ends.
                let root = circle
                    .radius_squared()
                    .sub(&dx.mul(&dx))
                    .sqrt()
                    .unwrap_or_else(|_| Real::zero());
                if branch > 0 {
                    c.y.add(&root)
                } else {
                    c.y.sub(&root)
                }
            }
            None => Real::zero(),
        }
    }

    pub(super) fn height_f64(&self, i: usize, branch: i8, x: f64) -> f64 {
        match self.pieces.get(i) {
            Some(RPiece::Seg(s)) => {
                let ((px, py), (qx, qy)) = (s.p().to_f64_approx(), s.q().to_f64_approx());
                py + (x - px) * (qy - py) / (qx - px)
            }
            Some(RPiece::Arc { circle, .. }) => {
                let (cx, cy) = circle.center().to_f64_approx();
                let r = circle.radius().to_f64_approx();
                cy + f64::from(branch) * (r * r - (x - cx) * (x - cx)).max(0.0).sqrt()
            }
            None => 0.0,
        }
    }
}

/// Keep the items whose flag is set (parallel vectors thinned alike).
fn retain_kept<T>(v: &mut Vec<T>, keep: &[bool]) {
    let mut k = keep.iter();
    // Invariant: one flag per item (the five parallel vectors are pushed together and
    // `keep` has their length), so the fallback is never read.
    v.retain(|_| k.next().copied().unwrap_or(true));
}

/// The slab cells of triangle t on the `Real` rung.
pub(super) fn triangle_cells(
    s: &Strategy,
    curves: &Curves,
    t: usize,
    tv: [u32; 3],
    verts: [QPoint; 3],
    (exact, exact_owners): (Vec<Piece>, Vec<Vec<usize>>),
    real: Vec<(RealLevelPiece, usize, EdgeMarks, usize)>,
) -> Result<TriangleCells, PartitionError> {
    let mut pieces: Vec<RPiece> = Vec::new();
    let mut tags: Vec<usize> = Vec::new();
    // Per piece, the guards whose curve it is (`super::Modes`).
    let mut owners: Vec<Vec<usize>> = Vec::new();
    // Per piece, the exact piece it lifts: two of those meet where their exact forms do,
    // found on the `OneRoot` rung (cheap, and never a zero test on `Real`).
    let mut lifted: Vec<Option<usize>> = Vec::new();
    let mut marks: Vec<EdgeMarks> = Vec::new();
    for (k, e) in exact.iter().enumerate() {
        if let Some(p) = RPiece::from_exact(e) {
            pieces.push(p);
            // Invariant: `distinct_pieces` returns one owner list per piece, so `get` hits.
            owners.push(exact_owners.get(k).cloned().unwrap_or_default());
            tags.push(super::FIELD);
            lifted.push(Some(k));
            marks.push([0, 0]);
        }
    }
    for (p, tag, m, i) in real {
        if let Some(p) = RPiece::from_level(p) {
            pieces.push(p);
            owners.push(vec![i]);
            tags.push(tag);
            lifted.push(None);
            marks.push(m);
        }
    }
    // The same piece reached twice (two atoms' level sets, or an atom's and a field's,
    // running together): keep one. Equality is proved within a precision budget.
    let mut keep = vec![true; pieces.len()];
    for i in 0..pieces.len() {
        for j in i + 1..pieces.len() {
            if keep[i]
                && keep[j]
                && (lifted[i].is_none() || lifted[j].is_none())
                && pieces[i].maybe_same(&pieces[j])
                && pieces[i].same_as(&pieces[j])
            {
                keep[j] = false;
                let o = std::mem::take(&mut owners[j]);
                owners[i].extend(o);
                owners[i].sort_unstable();
                owners[i].dedup();
            }
        }
    }
    retain_kept(&mut pieces, &keep);
    retain_kept(&mut owners, &keep);
    retain_kept(&mut tags, &keep);
    retain_kept(&mut lifted, &keep);
    retain_kept(&mut marks, &keep);
    let mut crit: Vec<Event> = (0..3)
        .map(|k| {
            Event::exact(
                RootPoint::from_rational(&verts[k]),
                vec![(Bound::Edge(k), true), (Bound::Edge((k + 2) % 3), true)],
            )
        })
        .collect();
    for (i, p) in pieces.iter().enumerate() {
        // A lifted piece's ends and extremes come from its exact form.
        if let Some(e) = lifted[i].and_then(|k| exact.get(k)) {
            for q in e.ends() {
                crit.push(Event::exact(q, vec![(Bound::Piece(i, 0), false)]));
            }
            for q in e.extremes() {
                crit.push(Event::exact(
                    q,
                    vec![(Bound::Piece(i, 1), true), (Bound::Piece(i, -1), true)],
                ));
            }
        } else {
            // Invariant: `marks` is parallel to `pieces` (pushed and thinned together).
            let m_i = marks.get(i).copied().unwrap_or([0, 0]);
            for (e, m) in p.ends().into_iter().zip(m_i) {
                // The edges the end is known to lie on, from the level set's clipping.
                let mut on = vec![(Bound::Piece(i, 0), false)];
                on.extend(
                    (0..3)
                        .filter(|k| m & (1 << k) != 0)
                        .map(|k| (Bound::Edge(k), true)),
                );
                crit.push(Event::real(e, on));
            }
        }
        if let (None, RPiece::Arc { circle, .. }) = (lifted[i], p) {
            let c = circle.center();
            for sgn in [1i64, -1] {
                let e = RealPoint::new(
                    c.x.add(&circle.radius().mul(&Real::from_integer(sgn))),
                    c.y.clone(),
                );
                if p.holds(&e) {
                    crit.push(Event::real(
                        e,
                        vec![(Bound::Piece(i, 1), true), (Bound::Piece(i, -1), true)],
                    ));
                }
            }
        }
        for (j, q) in pieces.iter().enumerate().skip(i + 1) {
            // Two pieces of one atom's level set meet only at shared ends, already critical.
            if tags[i] == tags[j] && tags[i] != super::FIELD {
                continue;
            }
            let on = vec![(Bound::Piece(i, 0), false), (Bound::Piece(j, 0), false)];
            match (lifted[i], lifted[j]) {
                (Some(a), Some(b)) => crit.extend(
                    super::meet(&exact[a], &exact[b])
                        .into_iter()
                        .map(|m| Event::exact(m, on.clone())),
                ),
                // On deep `Real` data (two level sets overlapping on one curve, say) a meet
                // holds exact zeros; the tower decides them (`exact::tower`).
                _ => crit.extend(p.meet(q).into_iter().map(|m| Event::real(m, on.clone()))),
            }
        }
    }
    // Invariant: three vertices, so min and max exist.
    let lo = verts
        .iter()
        .map(|v| &v[0])
        .min()
        .unwrap_or(&verts[0][0])
        .clone();
    // Invariant: as for `lo`.
    let hi = verts
        .iter()
        .map(|v| &v[0])
        .max()
        .unwrap_or(&verts[0][0])
        .clone();
    let crit: Vec<Event> = crit
        .into_iter()
        .filter(|e| {
            e.x.cmp_rational(&lo) != Ordering::Less && e.x.cmp_rational(&hi) != Ordering::Greater
        })
        .collect();
    // Sorted exactly: two exact points on the `OneRoot` rung, the same node at once, else a
    // `Real` sign (equal x-values of one point found twice are zeros the tower proves). Each
    // pair is decided once: grouping below asks again about pairs the sort compared, and a
    // `Real` difference is a new node whose sign is not cached.
    let memo = std::cell::RefCell::new(std::collections::HashMap::new());
    let keys: Vec<Num> = crit.iter().map(|e| e.x.clone()).collect();
    let cmp = |i: usize, j: usize| -> Ordering {
        let (a, b) = (&keys[i], &keys[j]);
        match (a, b) {
            (Num::One(a), Num::One(b)) => return a.cmp_exact(b),
            (Num::Re(a), Num::Re(b)) if a.same_node(b) => return Ordering::Equal,
            _ => {}
        }
        if let Some(&o) = memo.borrow().get(&(i, j)) {
            return o;
        }
        let o = a.real().sub(&b.real()).sign().to_ordering();
        memo.borrow_mut().insert((i, j), o);
        memo.borrow_mut().insert((j, i), o.reverse());
        o
    };
    let mut order: Vec<usize> = (0..crit.len()).collect();
    order.sort_by(|&i, &j| cmp(i, j));
    let mut lines: Vec<(usize, Vec<Event>)> = Vec::new();
    let mut crit: Vec<Option<Event>> = crit.into_iter().map(Some).collect();
    for i in order {
        let Some(e) = crit[i].take() else { continue };
        match lines.last_mut() {
            Some((first, evs)) if cmp(*first, i) == Ordering::Equal => {
                // One point reached twice (a shared end): one event, both provenances.
                match evs
                    .iter_mut()
                    .find(|f| f.p.x.same_form(&e.p.x) && f.p.y.same_form(&e.p.y))
                {
                    Some(f) => f.on.extend(e.on),
                    None => evs.push(e),
                }
            }
            _ => lines.push((i, vec![e])),
        }
    }
    let xs: Vec<Num> = lines.iter().map(|(_, evs)| evs[0].x.clone()).collect();
    let mut cells: Vec<Cell> = Vec::new();
    let mut slabs = Vec::new();
    let mut modes = super::Modes::new(s, curves, t, tv);
    // Each value bounds two gaps: enclosed once.
    let x_encs: Vec<(f64, f64)> = xs.iter().map(Num::enclose_f64).collect();
    for (iw, w) in xs.windows(2).enumerate() {
        let x = between_enclosed(&w[0], &w[1], x_encs[iw], x_encs[iw + 1])
            .ok_or(PartitionError::TooThin { triangle: t })?;
        let Some(((ylo, klo), (yhi, khi))) = super::edges_at(&verts, &x) else {
            continue;
        };
        let mut ys: Vec<(Num, Bound)> = vec![
            (
                Num::One(OneRoot::from_rational(ylo.clone())),
                Bound::Edge(klo),
            ),
            (
                Num::One(OneRoot::from_rational(yhi.clone())),
                Bound::Edge(khi),
            ),
        ];
        for (i, p) in pieces.iter().enumerate() {
            let ps: Vec<(Num, i8)> = match lifted[i].and_then(|k| exact.get(k)) {
                Some(e) => e
                    .crossings(&x)
                    .into_iter()
                    .map(|(y, b)| (Num::One(y), b))
                    .collect(),
                None => p
                    .crossings(&x)
                    .into_iter()
                    .map(|(y, b)| (Num::Re(y), b))
                    .collect(),
            };
            for (y, branch) in ps {
                if y.cmp_rational(&ylo) == Ordering::Greater
                    && y.cmp_rational(&yhi) == Ordering::Less
                {
                    ys.push((y, Bound::Piece(i, branch)));
                }
            }
        }
        ys.sort_by(|a, b| a.0.cmp(&b.0));
        let ys = group_crossings(ys, &owners, |a, b| a.cmp(b) == Ordering::Equal);
        slabs.push(Slab {
            xl: w[0].clone(),
            xr: w[1].clone(),
            bounds: ys.iter().map(|(_, b, _)| *b).collect(),
            first: cells.len(),
        });
        let y_encs: Vec<(f64, f64)> = ys.iter().map(|(y, _, _)| y.enclose_f64()).collect();
        for (k, v) in ys.windows(2).enumerate() {
            let y = between_enclosed(&v[0].0, &v[1].0, y_encs[k], y_encs[k + 1])
                .ok_or(PartitionError::TooThin { triangle: t })?;
            let sample = [x.clone(), y];
            // Up the slab from the cell below, across the pieces at height v[0].
            let (mode, covered) = match (k, cells.last()) {
                (1.., Some(below)) => modes.across(&below.mode, &v[0].2, &sample)?,
                _ => modes.fresh(&sample)?,
            };
            cells.push(Cell {
                triangle: t,
                sample,
                mode,
                covered,
                outline: Vec::new(),
            });
        }
    }
    let tc = TriangleCells {
        verts,
        pieces: Vec::new(),
        events: Vec::new(),
        real: Some(RealGeometry {
            exact: lifted
                .iter()
                .map(|k| k.and_then(|k| exact.get(k).cloned()))
                .collect(),
            pieces,
            events: lines.into_iter().map(|(_, e)| e).collect(),
        }),
        slabs,
        cells,
    };
    Ok(tc)
}

/// The parameters u in (lo, hi) where a + u(b − a) crosses one of the pieces (exact pieces
/// lifted to `Real`, and `Real` level-set pieces).
pub(super) fn segment_cuts(
    exact: &[Piece],
    real: &[RealLevelPiece],
    a: &QPoint,
    b: &QPoint,
    lo: &Rational,
    hi: &Rational,
) -> Vec<Real> {
    let (ra, rb) = (
        RealPoint::from_rationals(a[0].clone(), a[1].clone()),
        RealPoint::from_rationals(b[0].clone(), b[1].clone()),
    );
    let Ok(seg) = RealSegment::new(ra.clone(), rb) else {
        return Vec::new();
    };
    let seg = RPiece::Seg(seg);
    let d = [&b[0] - &a[0], &b[1] - &a[1]];
    let d2 = Real::from_rational(&d[0] * &d[0] + &d[1] * &d[1]);
    let (d0, d1) = (
        Real::from_rational(d[0].clone()),
        Real::from_rational(d[1].clone()),
    );
    let (rlo, rhi) = (
        Real::from_rational(lo.clone()),
        Real::from_rational(hi.clone()),
    );
    let pieces: Vec<RPiece> = exact
        .iter()
        .filter_map(RPiece::from_exact)
        .chain(real.iter().cloned().filter_map(RPiece::from_level))
        .collect();
    let mut out = Vec::new();
    for p in &pieces {
        for m in seg.meet(p) {
            let v = m.minus(&ra);
            if let Ok(u) = v[0].mul(&d0).add(&v[1].mul(&d1)).div(&d2) {
                if u > rlo && u < rhi {
                    out.push(u);
                }
            }
        }
    }
    out
}

/// Is the rational point q on the curve of a `Real` level-set piece (exactly)?
pub(super) fn on_level_piece(p: &RealLevelPiece, q: &QPoint) -> bool {
    let rq = RealPoint::from_rationals(q[0].clone(), q[1].clone());
    match p {
        RealLevelPiece::Segment(a, b) => orient(a, b, &rq) == Sign::Zero,
        RealLevelPiece::Arc { circle, .. } => circle.side(&rq) == Sign::Zero,
    }
}

#[cfg(test)]
mod tests;

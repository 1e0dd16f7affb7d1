//! Exact circular arcs: an arc of a [`Circle`] between two [`RootPoint`]s, the point-on-arc
//! and order-along-arc tests, and intersections of arcs with lines, segments and arcs.
//!
//! As in [`super::curve`], intersections are free functions returning enums of outcomes
//! (`NoIntersect`, `Tangent`, `OneIntersect`, `TwoIntersects`, `Overlapping`); degenerate
//! cases are variants, never approximations. They are the circle intersections of `curve`
//! filtered by the exact on-arc test.
//!
//! # Which rung decides
//!
//! The on-arc and along-arc tests are orientation signs of three points on the circle, and the
//! points generally have different radicands (an endpoint from one construction, an
//! intersection point from another). Each sign is computed in the lowest rung that can express
//! it: when the coordinates share one radicand (or have none), the determinant is a `OneRoot`
//! and its sign is exact without a separation bound; otherwise it is built as a [`Real`] from
//! the `OneRoot` coordinates. A double-interval filter on the coordinates comes first and is
//! recorded in [`crate::exact::stats`] as a filter decision of the rung that would otherwise
//! decide; [`real_fallbacks`] counts the determinants that had to be built as `Real`.
//!
//! Three distinct points on a circle are never collinear, so every orientation sign taken here
//! (after the exact equality tests with the endpoints) is non-zero: `Real` never has to prove a
//! zero through its separation bound on these paths.

use super::curve::{circle_circle, line_circle, segment_circle, Circle, CircleCircle, LineCircle};
use super::curve::{QPoint, RootPoint};
use super::Orientation;
use crate::exact::stats::{self, Rung, Settled};
use crate::exact::{OneRoot, Rational, Real, Sign, SqrtSum};
use std::cell::Cell;
use std::cmp::Ordering;

thread_local! {
    static REAL_FALLBACKS: Cell<u64> = const { Cell::new(0) };
}

/// How many orientation determinants of this thread had to be built as [`Real`] (their
/// points had different radicands) since the last [`reset_real_fallbacks`].
pub fn real_fallbacks() -> u64 {
    REAL_FALLBACKS.with(|c| c.get())
}

/// Set this thread's [`real_fallbacks`] counter to zero.
pub fn reset_real_fallbacks() {
    REAL_FALLBACKS.with(|c| c.set(0));
}

/// Why an arc could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ArcError {
    #[error("the arc's start point is not on its circle")]
    StartOffCircle,
    #[error("the arc's end point is not on its circle")]
    EndOffCircle,
}

/// The arc of `circle` from `start` to `end` turning in `orientation`.
///
/// `start == end` (exactly) is the full circle: a closed curve needs some representation, and
/// a single point is not an arc. The shared point is then only a marker (where
/// [`cmp_along_arc`] starts counting); it is not an endpoint, so [`Arc::place`] never answers
/// `Start` or `End` for a full circle.
#[derive(Clone, Debug)]
pub struct Arc {
    circle: Circle,
    start: RootPoint,
    end: RootPoint,
    orientation: Orientation,
    full: bool,
}

/// Where a point lies on a curve with ends (an arc or a segment).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Place {
    Start,
    End,
    /// On the curve and not an endpoint (every point of a line or of a full circle).
    Interior,
}

/// Where a point lies with respect to an arc.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PointArc {
    /// Strictly inside the arc's disc.
    InsideDisc,
    /// Strictly outside the arc's disc.
    OutsideDisc,
    /// On the arc.
    OnArc(Place),
    /// On the circle but not on the arc.
    OnCircleOffArc,
}

/// A common point of two curves, with where it lies on each (so that arcs meeting exactly
/// at an endpoint are told apart from crossings in their interiors).
#[derive(Clone, Debug)]
pub struct Hit {
    pub point: RootPoint,
    /// On the first argument of the intersection routine.
    pub on_first: Place,
    /// On the second argument.
    pub on_second: Place,
}

/// How a line or segment meets an arc.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum LineArc {
    NoIntersect,
    /// The line is tangent to the circle at a point of the arc.
    Tangent(Hit),
    /// The line crosses the circle, and exactly one crossing is on the arc (and segment).
    OneIntersect(Hit),
    /// Two crossings on the arc (and segment), ordered along the direction p → q.
    TwoIntersects(Hit, Hit),
}

/// A connected piece of the common part of two arcs on the same circle.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum Overlap {
    /// A sub-arc of positive length (or the full circle), in the first arc's orientation.
    Arc(Arc),
    /// An isolated common point: the arcs touch end to end there.
    Point(RootPoint),
}

/// How two arcs meet.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum ArcArc {
    NoIntersect,
    /// The circles are tangent (internally or externally) at a point of both arcs.
    Tangent(Hit),
    /// The circles cross twice and exactly one crossing is on both arcs.
    OneIntersect(Hit),
    /// Both crossings are on both arcs; the first is left of the line from the first centre
    /// to the second (as in [`circle_circle`]).
    TwoIntersects(Hit, Hit),
    /// The arcs lie on the same circle and share these pieces (at most two), in order along
    /// the first arc. Never empty: disjoint arcs of one circle are `NoIntersect`.
    Overlapping(Vec<Overlap>),
}

impl Arc {
    /// The arc of `circle` from `start` to `end` in `orientation`; both points must lie
    /// exactly on the circle. `start == end` gives the full circle.
    pub fn new(
        circle: Circle,
        start: RootPoint,
        end: RootPoint,
        orientation: Orientation,
    ) -> Result<Arc, ArcError> {
        if start.side_of_circle(&circle) != Sign::Zero {
            return Err(ArcError::StartOffCircle);
        }
        if end.side_of_circle(&circle) != Sign::Zero {
            return Err(ArcError::EndOffCircle);
        }
        Ok(Arc::on_circle(circle, start, end, orientation))
    }

    /// The full circle, marked at its rightmost point (cx + R, cy).
    pub fn full_circle(circle: Circle) -> Arc {
        let (_, right) = circle.x_extremes();
        let p = RootPoint::from_k1(right, SqrtSum::from_rational(circle.center[1].clone()));
        Arc {
            circle,
            start: p.clone(),
            end: p,
            orientation: Orientation::Ccw,
            full: true,
        }
    }

    /// Both points are known to be on the circle (by construction: crossings computed on
    /// it), so the two zero tests of [`Arc::new`] are skipped.
    pub(crate) fn on_circle(
        circle: Circle,
        start: RootPoint,
        end: RootPoint,
        o: Orientation,
    ) -> Arc {
        let full = start.same_point(&end);
        Arc {
            circle,
            start,
            end,
            orientation: o,
            full,
        }
    }

    pub fn circle(&self) -> &Circle {
        &self.circle
    }

    pub fn start(&self) -> &RootPoint {
        &self.start
    }

    pub fn end(&self) -> &RootPoint {
        &self.end
    }

    pub fn orientation(&self) -> Orientation {
        self.orientation
    }

    pub fn is_full(&self) -> bool {
        self.full
    }

    /// The same point set traversed the other way.
    #[must_use]
    pub fn reversed(&self) -> Arc {
        Arc {
            circle: self.circle.clone(),
            start: self.end.clone(),
            end: self.start.clone(),
            orientation: flip(self.orientation),
            full: self.full,
        }
    }

    /// The endpoints of the counter-clockwise traversal of the same point set.
    fn ccw_ends(&self) -> (&RootPoint, &RootPoint) {
        match self.orientation {
            Orientation::Ccw => (&self.start, &self.end),
            Orientation::Cw => (&self.end, &self.start),
        }
    }

    /// Where a point known to lie on the circle is on the arc, `None` when off it.
    ///
    /// The ccw arc from S to E (S ≠ E) is the part of the circle on the right of the directed
    /// chord S → E (or on it, at S and E), so one orientation sign decides.
    pub fn place_on_circle(&self, p: &RootPoint) -> Option<Place> {
        if self.full {
            return Some(Place::Interior);
        }
        if p.same_point(&self.start) {
            return Some(Place::Start);
        }
        if p.same_point(&self.end) {
            return Some(Place::End);
        }
        let (s, e) = self.ccw_ends();
        (orient(s, e, p) == Sign::Negative).then_some(Place::Interior)
    }

    /// [`Arc::place_on_circle`] for a point known to lie on the circle and to be neither
    /// end (a crossing of a vertical line strictly between the ends' x): is it on the arc?
    /// The orientation alone decides, and is never 0 there (on the circle, the chord's line
    /// holds only the ends).
    pub(crate) fn holds_off_ends(&self, p: &RootPoint) -> bool {
        if self.full {
            return true;
        }
        let (s, e) = self.ccw_ends();
        orient(s, e, p) == Sign::Negative
    }

    /// Is a point known to lie on the circle, inside the certified box `p` (`[x, y]`),
    /// certainly off the arc? [`Arc::place_on_circle`]'s test in outward-rounded doubles
    /// (`oneroot::iv`) from the ends' enclosures: the orientation of (S, E, p) certainly
    /// positive, on the left of the ccw chord (then p is no end either, where it is 0).
    /// `false` when unsure or for a full circle.
    pub fn certainly_off_f64(&self, p: [(f64, f64); 2]) -> bool {
        use crate::exact::oneroot::iv;
        if self.full {
            return false;
        }
        let (s, e) = self.ccw_ends();
        let (s, e) = (s.enclosure_f64(), e.enclosure_f64());
        let cross = iv::sub(
            iv::mul(iv::sub(e.0, s.0), iv::sub(p[1], s.1)),
            iv::mul(iv::sub(e.1, s.1), iv::sub(p[0], s.0)),
        );
        cross.0 > 0.0 && cross.1.is_finite()
    }

    /// Where any point is on the arc (`None` when it is not on the arc), decided exactly.
    pub fn place(&self, p: &RootPoint) -> Option<Place> {
        match p.side_of_circle(&self.circle) {
            Sign::Zero => self.place_on_circle(p),
            _ => None,
        }
    }

    /// Is the point exactly on the arc?
    pub fn contains(&self, p: &RootPoint) -> bool {
        self.place(p).is_some()
    }

    /// The point against the arc: inside or outside its disc, or on its circle and then on or
    /// off the arc.
    pub fn locate(&self, p: &RootPoint) -> PointArc {
        match p.side_of_circle(&self.circle) {
            Sign::Negative => PointArc::InsideDisc,
            Sign::Positive => PointArc::OutsideDisc,
            Sign::Zero => self
                .place_on_circle(p)
                .map_or(PointArc::OnCircleOffArc, PointArc::OnArc),
        }
    }
}

fn flip(o: Orientation) -> Orientation {
    match o {
        Orientation::Ccw => Orientation::Cw,
        Orientation::Cw => Orientation::Ccw,
    }
}

/// Certified interval arithmetic on doubles: each bound is rounded to nearest and then moved
/// one ulp outwards, which covers the rounding error. Non-finite bounds make the filter fail.
mod iv {
    pub type I = (f64, f64);

    pub fn sub(a: I, b: I) -> I {
        ((a.0 - b.1).next_down(), (a.1 - b.0).next_up())
    }

    pub fn mul(a: I, b: I) -> I {
        let p = [a.0 * b.0, a.0 * b.1, a.1 * b.0, a.1 * b.1];
        // 0 · ∞: give up rather than let min/max skip the NaN.
        if p.iter().any(|x| x.is_nan()) {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo.next_down(), hi.next_up())
    }

    /// The sign when the interval excludes zero (and is finite).
    pub fn sign(a: I) -> Option<crate::exact::Sign> {
        if !(a.0.is_finite() && a.1.is_finite()) {
            None
        } else if a.0 > 0.0 {
            Some(crate::exact::Sign::Positive)
        } else if a.1 < 0.0 {
            Some(crate::exact::Sign::Negative)
        } else {
            None
        }
    }
}

/// A coordinate whose radicand is rational is in K1 (√γ is a `SqrtSum` term): rewrite it
/// without a root part, so that it combines with any other radicand.
fn lowered(v: OneRoot) -> OneRoot {
    if v.as_sqrt_sum().is_some() {
        return v;
    }
    match v.gamma().as_rational().map(|g| SqrtSum::sqrt(&g)) {
        Some(Ok(root)) => OneRoot::from_sqrt_sum(v.alpha() + &(v.beta() * &root)),
        _ => v,
    }
}

/// Whether all coordinates with a root part that is not in K1 share one radicand (or there
/// are none): then, lowered, the determinant of these coordinates is a `OneRoot`.
fn shared_radicand(coords: &[&OneRoot]) -> bool {
    let mut shared: Option<&SqrtSum> = None;
    for c in coords {
        if c.as_sqrt_sum().is_some() || c.gamma().is_rational() {
            continue;
        }
        match shared {
            None => shared = Some(c.gamma()),
            Some(g) if g == c.gamma() => {}
            Some(_) => return false,
        }
    }
    true
}

/// [`shared_radicand`] of the points' coordinates, read off the points (no `OneRoot` built):
/// a point contributes its γ when some coordinate keeps a root part and γ is irrational.
fn points_share_radicand(points: &[&RootPoint]) -> bool {
    let mut shared: Option<&SqrtSum> = None;
    for p in points {
        let vanishes = p.gamma.is_zero() || (p.bx.is_zero() && p.by.is_zero());
        if vanishes || p.gamma.is_rational() {
            continue;
        }
        match shared {
            None => shared = Some(&p.gamma),
            Some(g) if *g == p.gamma => {}
            Some(_) => return false,
        }
    }
    true
}

/// The exact sign of (b − a) × (c − a).
///
/// First a double-interval filter on the coordinates' cheap enclosures (no exact arithmetic
/// at all), recorded as a filter decision of the rung that would otherwise decide; then the
/// exact determinant in `OneRoot` when the coordinates share a radicand, else in `Real`.
pub fn orient(a: &RootPoint, b: &RootPoint, c: &RootPoint) -> Sign {
    // The filter on the points' own enclosures (the same intervals as their `OneRoot`
    // coordinates' `filter_f64`), before building those coordinates: cloning every part
    // cost more than the test where the filter settles it.
    let ((exx, exy), (ebx, eby), (ecx, ecy)) =
        (a.enclosure_f64(), b.enclosure_f64(), c.enclosure_f64());
    let det = iv::sub(
        iv::mul(iv::sub(ebx, exx), iv::sub(ecy, exy)),
        iv::mul(iv::sub(eby, exy), iv::sub(ecx, exx)),
    );
    if let Some(s) = iv::sign(det) {
        let rung = if points_share_radicand(&[a, b, c]) {
            Rung::OneRoot
        } else {
            Rung::Real
        };
        stats::record(rung, Settled::Filter);
        return s;
    }
    let (ax, ay, bx, by, cx, cy) = (a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
    let one_root = shared_radicand(&[&ax, &ay, &bx, &by, &cx, &cy]);
    let [ax, ay, bx, by, cx, cy] = [ax, ay, bx, by, cx, cy].map(lowered);
    let same_radicand = || -> Option<OneRoot> {
        let (ux, uy) = (bx.checked_sub(&ax)?, by.checked_sub(&ay)?);
        let (vx, vy) = (cx.checked_sub(&ax)?, cy.checked_sub(&ay)?);
        ux.checked_mul(&vy)?.checked_sub(&uy.checked_mul(&vx)?)
    };
    if one_root {
        if let Some(d) = same_radicand() {
            return d.sign();
        }
    }
    REAL_FALLBACKS.with(|n| n.set(n.get() + 1));
    let r = Real::from_one_root;
    let (ax, ay) = (r(&ax), r(&ay));
    let (ux, uy) = (r(&bx).sub(&ax), r(&by).sub(&ay));
    let (vx, vy) = (r(&cx).sub(&ax), r(&cy).sub(&ay));
    ux.mul(&vy).sub(&uy.mul(&vx)).sign()
}

/// Order of two points of a circle going from `s` in `orientation`: for distinct S, P, Q on
/// the circle, P comes first counter-clockwise iff orient(S, P, Q) > 0. P == S comes first.
fn cmp_from(s: &RootPoint, p: &RootPoint, q: &RootPoint, orientation: Orientation) -> Ordering {
    if p.same_point(q) {
        return Ordering::Equal;
    }
    if p.same_point(s) {
        return Ordering::Less;
    }
    if q.same_point(s) {
        return Ordering::Greater;
    }
    let o = orient(s, p, q);
    let o = match orientation {
        Orientation::Ccw => o,
        Orientation::Cw => o.negate(),
    };
    // Positive: p first. (Zero only for points not on one circle.)
    o.negate().to_ordering()
}

/// Order of two points of the arc along it, from its start in its orientation (for a full
/// circle, from the marker). Points must be on the arc's circle; on it but off the arc they
/// are ordered as if the arc went on around the circle.
pub fn cmp_along_arc(arc: &Arc, p: &RootPoint, q: &RootPoint) -> Ordering {
    cmp_from(&arc.start, p, q, arc.orientation)
}

/// The smallest and largest x over the arc: the circle's extremes cx ∓ R where they are on
/// the arc, else the endpoints.
pub fn x_extremes(arc: &Arc) -> (OneRoot, OneRoot) {
    let (left, right) = arc.circle.x_extremes();
    if arc.full {
        return (OneRoot::from_sqrt_sum(left), OneRoot::from_sqrt_sum(right));
    }
    let cy = SqrtSum::from_rational(arc.circle.center[1].clone());
    let (sx, ex) = (arc.start.x(), arc.end.x());
    let (mut lo, mut hi) = if sx <= ex { (sx, ex) } else { (ex, sx) };
    if arc
        .place_on_circle(&RootPoint::from_k1(left.clone(), cy.clone()))
        .is_some()
    {
        lo = OneRoot::from_sqrt_sum(left);
    }
    if arc
        .place_on_circle(&RootPoint::from_k1(right.clone(), cy))
        .is_some()
    {
        hi = OneRoot::from_sqrt_sum(right);
    }
    (lo, hi)
}

/// The arc's points on the vertical line x = c: their y-values, ascending.
pub fn vertical_crossings(arc: &Arc, c: &Rational) -> Vec<OneRoot> {
    let circle = &arc.circle;
    let dx = c - &circle.center[0];
    let h = &circle.radius * &circle.radius - SqrtSum::from_rational(&dx * &dx);
    let x = SqrtSum::from_rational(c.clone());
    let cy = SqrtSum::from_rational(circle.center[1].clone());
    let candidates = match h.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![RootPoint::from_k1(x, cy)],
        // Lower first: (c, cy − √h), then (c, cy + √h).
        Sign::Positive => [-1, 1]
            .into_iter()
            .map(|s| RootPoint {
                ax: x.clone(),
                ay: cy.clone(),
                bx: SqrtSum::zero(),
                by: SqrtSum::from_integer(s),
                gamma: h.clone(),
            })
            .collect(),
    };
    candidates
        .into_iter()
        .filter(|p| arc.place_on_circle(p).is_some())
        .map(|p| p.y())
        .collect()
}

/// Where a point of the line p → q lies on the segment [p, q].
fn place_on_segment(p: &QPoint, q: &QPoint, x: &RootPoint) -> Place {
    if x.same_point(&RootPoint::from_rational(p)) {
        Place::Start
    } else if x.same_point(&RootPoint::from_rational(q)) {
        Place::End
    } else {
        Place::Interior
    }
}

fn filter_line(lc: LineCircle, arc: &Arc, place: impl Fn(&RootPoint) -> Place) -> LineArc {
    let hit = |x: RootPoint| {
        arc.place_on_circle(&x).map(|on_second| Hit {
            on_first: place(&x),
            on_second,
            point: x,
        })
    };
    match lc {
        LineCircle::NoIntersect => LineArc::NoIntersect,
        LineCircle::Tangent(x) => hit(x).map_or(LineArc::NoIntersect, LineArc::Tangent),
        LineCircle::OneIntersect(x) => hit(x).map_or(LineArc::NoIntersect, LineArc::OneIntersect),
        LineCircle::TwoIntersects(a, b) => match (hit(a), hit(b)) {
            (Some(a), Some(b)) => LineArc::TwoIntersects(a, b),
            (Some(x), None) | (None, Some(x)) => LineArc::OneIntersect(x),
            (None, None) => LineArc::NoIntersect,
        },
    }
}

/// The infinite line through p and q (p ≠ q; otherwise `NoIntersect`) against an arc. Places
/// on the line are always `Interior`.
pub fn line_arc(p: &QPoint, q: &QPoint, arc: &Arc) -> LineArc {
    filter_line(line_circle(p, q, &arc.circle), arc, |_| Place::Interior)
}

/// The closed segment [p, q] (p ≠ q; otherwise `NoIntersect`) against an arc. A hit at p is
/// at the segment's `Start`, at q at its `End`.
pub fn segment_arc(p: &QPoint, q: &QPoint, arc: &Arc) -> LineArc {
    filter_line(segment_circle(p, q, &arc.circle), arc, |x| {
        place_on_segment(p, q, x)
    })
}

/// Two arcs.
pub fn arc_arc(a: &Arc, b: &Arc) -> ArcArc {
    let hit = |x: RootPoint| {
        let on_first = a.place_on_circle(&x)?;
        let on_second = b.place_on_circle(&x)?;
        Some(Hit {
            point: x,
            on_first,
            on_second,
        })
    };
    match circle_circle(&a.circle, &b.circle) {
        CircleCircle::NoIntersect => ArcArc::NoIntersect,
        CircleCircle::Tangent(x) => hit(x).map_or(ArcArc::NoIntersect, ArcArc::Tangent),
        CircleCircle::TwoIntersects(x, y) => match (hit(x), hit(y)) {
            (Some(x), Some(y)) => ArcArc::TwoIntersects(x, y),
            (Some(x), None) | (None, Some(x)) => ArcArc::OneIntersect(x),
            (None, None) => ArcArc::NoIntersect,
        },
        CircleCircle::Overlapping => {
            let pieces = common_pieces(a, b);
            if pieces.is_empty() {
                ArcArc::NoIntersect
            } else {
                ArcArc::Overlapping(pieces)
            }
        }
    }
}

/// The common part of two arcs of one circle, in order along `a`, in `a`'s orientation.
fn common_pieces(a: &Arc, b: &Arc) -> Vec<Overlap> {
    let orient_like_a = |x: Arc| {
        if x.orientation == a.orientation {
            x
        } else {
            x.reversed()
        }
    };
    if a.full && b.full {
        return vec![Overlap::Arc(a.clone())];
    }
    if a.full {
        return vec![Overlap::Arc(orient_like_a(b.clone()))];
    }
    if b.full {
        return vec![Overlap::Arc(a.clone())];
    }
    let (s1, e1) = a.ccw_ends();
    let (s2, e2) = b.ccw_ends();
    // Positions counter-clockwise from s1: A = [0, pos e1], B = [pos s2, pos e2], wrapping
    // past s1 when pos s2 > pos e2 (they differ: b is not full).
    let cmp = |p: &RootPoint, q: &RootPoint| cmp_from(s1, p, q, Orientation::Ccw);
    // The earlier of e1 and e2: where a piece starting in both arcs leaves one of them.
    let first_end = || -> RootPoint {
        if cmp(e1, e2) == Ordering::Less {
            e1.clone()
        } else {
            e2.clone()
        }
    };
    let piece = |from: &RootPoint, to: RootPoint| {
        if from.same_point(&to) {
            Overlap::Point(to)
        } else {
            Overlap::Arc(Arc::on_circle(
                a.circle.clone(),
                from.clone(),
                to,
                Orientation::Ccw,
            ))
        }
    };
    let mut pieces = Vec::new();
    if cmp(s2, e2) == Ordering::Less {
        // No wrap: [pos s2, min(pos e1, pos e2)] when pos s2 <= pos e1.
        if cmp(s2, e1) != Ordering::Greater {
            pieces.push(piece(s2, first_end()));
        }
    } else {
        // Wrap: B = [pos s2, 2π) ∪ [0, pos e2]. A meets the second part in [0, min(e1, e2)]
        // and the first in [pos s2, pos e1] when pos s2 <= pos e1.
        pieces.push(piece(s1, first_end()));
        if cmp(s2, e1) != Ordering::Greater {
            pieces.push(piece(s2, e1.clone()));
        }
    }
    match a.orientation {
        Orientation::Ccw => pieces,
        Orientation::Cw => pieces
            .into_iter()
            .rev()
            .map(|p| match p {
                Overlap::Arc(x) => Overlap::Arc(x.reversed()),
                point => point,
            })
            .collect(),
    }
}

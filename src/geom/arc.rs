//! Exact circular arcs: an arc of a [`Circle`] between two [`RootPoint`]s, the point-on-arc
//! and order-along-arc tests, and x-extremes.
//!
//! Intersections of arcs with lines, segments and arcs live in [`super::intersect::arcs`]: as
//! there for circles, free functions returning enums of outcomes (`NoIntersect`, `Tangent`,
//! `OneIntersect`, `TwoIntersects`, `Overlapping`), the circle intersections filtered by the
//! exact on-arc test of this module. They are re-exported here under their historical paths
//! (`geom::arc::arc_arc`, `geom::arc::LineArc`, ...).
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

use super::curve::{Circle, RootPoint};
pub use super::intersect::arcs::{
    arc_arc, line_arc, segment_arc, vertical_crossings, ArcArc, Hit, LineArc, Overlap,
};
use super::Orientation;
use crate::exact::stats::{self, Rung, Settled};
use crate::exact::{OneRoot, Real, Sign, SqrtSum};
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
    pub(super) fn ccw_ends(&self) -> (&RootPoint, &RootPoint) {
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
pub(super) fn cmp_from(
    s: &RootPoint,
    p: &RootPoint,
    q: &RootPoint,
    orientation: Orientation,
) -> Ordering {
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

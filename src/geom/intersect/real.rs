//! Curve intersections on the `Real` rung (`geom::real_curve`'s points, lines, segments and
//! circles): [`line_circle`], [`segment_circle`], [`circle_circle`] and
//! [`vertical_crossings`], delegated to [`super::circles`] (exact in `OneRoot` without a
//! separation bound) whenever every input has a lower form, with `*_real` variants that always
//! compute on the `Real` rung (the same answers, for cross-checks), and [`segment_segment`].
//! See `geom::real_curve` for the rungs, exactness and DAG sizes.

use crate::exact::{Rational, Real, Sign};
use crate::geom::curve::{self, CircleCircle, LineCircle};
use crate::geom::real_curve::{cross, dot, RealCircle, RealLine, RealPoint, RealSegment};
use num_bigint::BigInt;
use std::cmp::Ordering;

fn half() -> Real {
    Real::from_rational(Rational::new(BigInt::from(1), BigInt::from(2)))
}

// ---------------------------------------------------------------------------------------------
// Results.
// ---------------------------------------------------------------------------------------------

/// How a line or segment meets a circle (as [`LineCircle`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RealLineCircle {
    NoIntersect,
    /// The line touches the circle at one point.
    Tangent(RealPoint),
    /// One crossing (a segment whose line is a secant, with one end inside the circle).
    OneIntersect(RealPoint),
    /// Two points, ordered along the direction `p → q` of the line.
    TwoIntersects(RealPoint, RealPoint),
}

/// How two circles meet (as [`CircleCircle`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RealCircleCircle {
    NoIntersect,
    /// Internally or externally tangent: one point.
    Tangent(RealPoint),
    /// Two points, the first on the left of the line from the first centre to the second.
    TwoIntersects(RealPoint, RealPoint),
    /// The same circle.
    Overlapping,
}

/// How two segments meet.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SegmentSegment {
    NoIntersect,
    /// Exactly one common point (a crossing, an endpoint touching the other segment, or
    /// collinear segments sharing only an endpoint).
    OneIntersect(RealPoint),
    /// Collinear with a common piece of positive length, from the first point to the second,
    /// ordered along the direction of the first segment.
    Overlapping(RealPoint, RealPoint),
}

impl From<&LineCircle> for RealLineCircle {
    fn from(r: &LineCircle) -> RealLineCircle {
        match r {
            LineCircle::NoIntersect => RealLineCircle::NoIntersect,
            LineCircle::Tangent(p) => RealLineCircle::Tangent(p.into()),
            LineCircle::OneIntersect(p) => RealLineCircle::OneIntersect(p.into()),
            LineCircle::TwoIntersects(p, q) => RealLineCircle::TwoIntersects(p.into(), q.into()),
        }
    }
}

impl From<&CircleCircle> for RealCircleCircle {
    fn from(r: &CircleCircle) -> RealCircleCircle {
        match r {
            CircleCircle::NoIntersect => RealCircleCircle::NoIntersect,
            CircleCircle::Tangent(p) => RealCircleCircle::Tangent(p.into()),
            CircleCircle::TwoIntersects(p, q) => {
                RealCircleCircle::TwoIntersects(p.into(), q.into())
            }
            CircleCircle::Overlapping => RealCircleCircle::Overlapping,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Line and circle.
// ---------------------------------------------------------------------------------------------

/// The line `p + t d` against a circle: `A t² + 2B t + C = 0` with `A = |d|²`,
/// `B = d·(p − c)`, `C = |p − c|² − R²`, reduced discriminant `Δ = B² − A C`, roots
/// `t∓ = t0 ∓ √Δ / A` with `t0 = −B / A`.
struct LineHits {
    /// The points, by ascending `t`: none when `Δ < 0`, one when `Δ = 0`, else two.
    roots: Vec<RealPoint>,
}

/// `B = d·(p − c)` and `C = |p − c|² − R²` of [`LineHits`].
fn line_coefficients(line: &RealLine, circle: &RealCircle) -> (Real, Real) {
    let w = line.p().minus(circle.center());
    (
        dot(line.direction(), &w),
        dot(&w, &w).sub(circle.radius_squared()),
    )
}

fn line_hits(line: &RealLine, circle: &RealCircle) -> LineHits {
    let (b, c) = line_coefficients(line, circle);
    line_hits_from(line, b, c)
}

fn line_hits_from(line: &RealLine, b: Real, c: Real) -> LineHits {
    let a = line.len2();
    let disc = b.mul(&b).sub(&a.mul(&c));
    let t0 = b.neg().mul(line.inv_len2());
    let base = || line.p().offset(&t0, line.direction());
    let roots = match disc.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![base()],
        Sign::Positive => match disc.sqrt() {
            Ok(root) => {
                let base = base();
                let s = root.mul(line.inv_len2());
                let off = [s.mul(&line.direction()[0]), s.mul(&line.direction()[1])];
                vec![
                    RealPoint::new(base.x.sub(&off[0]), base.y.sub(&off[1])),
                    RealPoint::new(base.x.add(&off[0]), base.y.add(&off[1])),
                ]
            }
            // Unreachable: Δ was just found > 0.
            Err(_) => Vec::new(),
        },
    };
    LineHits { roots }
}

/// The infinite line against a circle; two points are ordered along the line's direction.
/// Delegated to [`curve::line_circle`] when the line's points are rational and the circle has
/// a lower form.
pub fn line_circle(line: &RealLine, circle: &RealCircle) -> RealLineCircle {
    if let (Some((p, q)), Some(c)) = (line.as_qpoints(), circle.as_circle()) {
        return (&curve::line_circle(p, q, c)).into();
    }
    line_circle_real(line, circle)
}

/// [`line_circle`] on the `Real` rung, without delegation.
pub fn line_circle_real(line: &RealLine, circle: &RealCircle) -> RealLineCircle {
    let mut roots = line_hits(line, circle).roots;
    let second = roots.pop();
    let first = roots.pop();
    match (first, second) {
        (Some(a), Some(b)) => RealLineCircle::TwoIntersects(a, b),
        (None, Some(a)) => RealLineCircle::Tangent(a),
        _ => RealLineCircle::NoIntersect,
    }
}

/// The closed segment against a circle: the points of the line with parameter `t ∈ [0, 1]`
/// (`Tangent` when the line is tangent at a point of the segment, `OneIntersect` when only
/// one of two crossings lies on the segment). Two points are ordered from `p` to `q`.
/// Delegated to [`curve::segment_circle`] when the segment's points are rational and the
/// circle has a lower form.
///
/// Where a root lies relative to `k ∈ {0, 1}` is decided without the root itself, from
/// `f(k) = A k² + 2Bk + C` (the power of the endpoint: negative iff the endpoint is inside)
/// and the sign of `t0 − k = −(B + kA)/A`: `f(k) < 0` puts `k` strictly between the roots;
/// `f(k) > 0` puts both roots on the side of `t0`; `f(k) = 0` makes `k` the root nearer
/// `t0`'s other side. These are exact signs of polynomials in the inputs, cheaper and of
/// lower degree than signs involving `√Δ`.
pub fn segment_circle(seg: &RealSegment, circle: &RealCircle) -> RealLineCircle {
    if let (Some((p, q)), Some(c)) = (seg.line().as_qpoints(), circle.as_circle()) {
        return (&curve::segment_circle(p, q, c)).into();
    }
    segment_circle_real(seg, circle)
}

/// [`segment_circle`] on the `Real` rung, without delegation.
pub fn segment_circle_real(seg: &RealSegment, circle: &RealCircle) -> RealLineCircle {
    let line = seg.line();
    let a = line.len2();
    let (b, c) = line_coefficients(line, circle);
    // f(0) = C, f(1) = A + 2B + C; sign(t0 − 0) = −sign(B), sign(t0 − 1) = −sign(B + A).
    let f0 = c.sign();
    let f1 = a.add(&b.add(&b)).add(&c).sign();
    let v0 = b.sign().negate();
    let v1 = b.add(a).sign().negate();
    // Both ends outside and the foot t0 beyond one end: f > 0 on all of [0, 1], whatever Δ
    // (so no sign of Δ, which is an exact zero for a line tangent to the circle elsewhere).
    if f0 == Sign::Positive && f1 == Sign::Positive && v0 == v1 && v0 != Sign::Zero {
        return RealLineCircle::NoIntersect;
    }
    let hits = line_hits_from(line, b, c);
    if hits.roots.is_empty() {
        return RealLineCircle::NoIntersect;
    }
    // The position of a root relative to k, for the lower (`upper = false`) or upper root.
    let cmp = |upper: bool, fk: Sign, vk: Sign| -> Ordering {
        match fk {
            Sign::Negative => {
                if upper {
                    Ordering::Greater
                } else {
                    Ordering::Less
                }
            }
            Sign::Positive => vk.to_ordering(),
            // k is a root: the lower one when t0 > k (the other root 2·t0 − k is above).
            Sign::Zero => match (vk, upper) {
                (Sign::Positive, false) | (Sign::Negative, true) => Ordering::Equal,
                (Sign::Positive, true) => Ordering::Greater,
                _ => Ordering::Less,
            },
        }
    };
    let inside = |upper: bool| {
        cmp(upper, f0, v0) != Ordering::Less && cmp(upper, f1, v1) != Ordering::Greater
    };
    let mut roots = hits.roots;
    if roots.len() == 1 {
        // The double root t0: its position is the sign of t0 − k.
        let on = v0 != Sign::Negative && v1 != Sign::Positive;
        return match (on, roots.pop()) {
            (true, Some(p)) => RealLineCircle::Tangent(p),
            _ => RealLineCircle::NoIntersect,
        };
    }
    let (lower_in, upper_in) = (inside(false), inside(true));
    let upper = roots.pop();
    let lower = roots.pop();
    match (lower, upper, lower_in, upper_in) {
        (Some(a), Some(b), true, true) => RealLineCircle::TwoIntersects(a, b),
        (Some(a), _, true, false) => RealLineCircle::OneIntersect(a),
        (_, Some(b), false, true) => RealLineCircle::OneIntersect(b),
        _ => RealLineCircle::NoIntersect,
    }
}

// ---------------------------------------------------------------------------------------------
// Two circles.
// ---------------------------------------------------------------------------------------------

/// Two circles; the two points of `TwoIntersects` come first on the left of `c1 → c2`.
/// Delegated to [`curve::circle_circle`] when both circles have a lower form.
pub fn circle_circle(c1: &RealCircle, c2: &RealCircle) -> RealCircleCircle {
    if let (Some(a), Some(b)) = (c1.as_circle(), c2.as_circle()) {
        return (&curve::circle_circle(a, b)).into();
    }
    circle_circle_real(c1, c2)
}

/// [`circle_circle`] on the `Real` rung, without delegation.
///
/// Radical line: with `d = c2 − c1`, `L = |d|²`, `k = L + R1² − R2²`, the points are
/// `c1 + s d ± t d⊥` with `s = k / (2L)` and `t² = R1²/L − s² = N / (4L²)`,
/// `N = 4 L R1² − k²`. The circles are tangent exactly when `N = 0` (one exact sign, of a
/// polynomial in the squared radii: no root of a radius is needed), and `√N` is taken only
/// after `N > 0` was decided.
pub fn circle_circle_real(c1: &RealCircle, c2: &RealCircle) -> RealCircleCircle {
    let d = c2.center().minus(c1.center());
    let l = dot(&d, &d);
    // Dividing by L decides (and caches) whether the centres coincide.
    let Ok(inv_l) = Real::one().div(&l) else {
        return if c1.radius_squared() == c2.radius_squared() {
            RealCircleCircle::Overlapping
        } else {
            RealCircleCircle::NoIntersect
        };
    };
    let k = l.add(c1.radius_squared()).sub(c2.radius_squared());
    let n = Real::from_integer(4)
        .mul(&l)
        .mul(c1.radius_squared())
        .sub(&k.mul(&k));
    let inv_2l = inv_l.mul(&half());
    let s = k.mul(&inv_2l);
    match n.sign() {
        Sign::Negative => RealCircleCircle::NoIntersect,
        Sign::Zero => RealCircleCircle::Tangent(c1.center().offset(&s, &d)),
        Sign::Positive => match n.sqrt() {
            Ok(root) => {
                let base = c1.center().offset(&s, &d);
                let t = root.mul(&inv_2l);
                // t d⊥ with d⊥ = (−dy, dx): d turned counter-clockwise, to the left.
                let off = [t.mul(&d[1]).neg(), t.mul(&d[0])];
                RealCircleCircle::TwoIntersects(
                    RealPoint::new(base.x.add(&off[0]), base.y.add(&off[1])),
                    RealPoint::new(base.x.sub(&off[0]), base.y.sub(&off[1])),
                )
            }
            // Unreachable: N was just found > 0.
            Err(_) => RealCircleCircle::NoIntersect,
        },
    }
}

// ---------------------------------------------------------------------------------------------
// Vertical lines.
// ---------------------------------------------------------------------------------------------

/// The circle's points on the vertical line `x = c`: their y-values, ascending (none, one
/// when the line is tangent, or two). Delegated to [`curve::vertical_crossings`] when the
/// circle has a lower form.
pub fn vertical_crossings(circle: &RealCircle, c: &Rational) -> Vec<Real> {
    if let Some(low) = circle.as_circle() {
        return curve::vertical_crossings(low, c)
            .iter()
            .map(Real::from_one_root)
            .collect();
    }
    vertical_crossings_real(circle, c)
}

/// [`vertical_crossings`] on the `Real` rung, without delegation: `y = cy ∓ √h` with
/// `h = R² − (c − cx)²`.
pub fn vertical_crossings_real(circle: &RealCircle, c: &Rational) -> Vec<Real> {
    let dx = Real::from_rational(c.clone()).sub(&circle.center().x);
    let h = circle.radius_squared().sub(&dx.mul(&dx));
    let cy = &circle.center().y;
    match h.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![cy.clone()],
        Sign::Positive => match h.sqrt() {
            Ok(root) => vec![cy.sub(&root), cy.add(&root)],
            // Unreachable: h was just found > 0.
            Err(_) => Vec::new(),
        },
    }
}

// ---------------------------------------------------------------------------------------------
// Two segments.
// ---------------------------------------------------------------------------------------------

/// Two closed segments.
///
/// Decided by the four orientations of each segment's endpoints against the other's line.
/// A common point that is an input endpoint is returned as that very point (no new DAG);
/// a proper crossing is `p1 + t d1` with `t = o3 / (o3 − o4)`, where `o3`, `o4` are the
/// (strictly opposite) orientation determinants of `p1`, `q1` against the second segment.
/// Collinear segments are compared by their projections on the first segment's direction;
/// the overlap's ends are input endpoints, ordered along the first segment (an end of the
/// first segment is preferred when two ends coincide).
pub fn segment_segment(s1: &RealSegment, s2: &RealSegment) -> SegmentSegment {
    let (p1, q1, d1) = (s1.p(), s1.q(), s1.line().direction());
    let (p2, q2, d2) = (s2.p(), s2.q(), s2.line().direction());
    let o1 = cross(d1, &p2.minus(p1)).sign();
    let o2 = cross(d1, &q2.minus(p1)).sign();
    if o1 == Sign::Zero && o2 == Sign::Zero {
        return collinear_overlap(s1, s2);
    }
    if o1 == o2 {
        return SegmentSegment::NoIntersect;
    }
    let a3 = cross(d2, &p1.minus(p2));
    let a4 = cross(d2, &q1.minus(p2));
    let (o3, o4) = (a3.sign(), a4.sign());
    if o3 == o4 {
        // Both non-zero (both zero would make the segments collinear).
        return SegmentSegment::NoIntersect;
    }
    let point = if o1 == Sign::Zero {
        p2.clone()
    } else if o2 == Sign::Zero {
        q2.clone()
    } else if o3 == Sign::Zero {
        p1.clone()
    } else if o4 == Sign::Zero {
        q1.clone()
    } else {
        // o3, o4 strictly opposite, so o3 − o4 ≠ 0.
        match a3.div(&a3.sub(&a4)) {
            Ok(t) => p1.offset(&t, d1),
            Err(_) => return SegmentSegment::NoIntersect,
        }
    };
    SegmentSegment::OneIntersect(point)
}

fn collinear_overlap(s1: &RealSegment, s2: &RealSegment) -> SegmentSegment {
    let line = s1.line();
    let u = |x: &RealPoint| dot(line.direction(), &x.minus(line.p()));
    let (u2p, u2q) = (u(s2.p()), u(s2.q()));
    let ((lo2, ulo2), (hi2, uhi2)) = if u2p <= u2q {
        ((s2.p(), u2p), (s2.q(), u2q))
    } else {
        ((s2.q(), u2q), (s2.p(), u2p))
    };
    // Start: the later of p1 (at 0) and lo2; end: the earlier of q1 (at |d1|²) and hi2.
    let (start, ustart) = if ulo2.sign() == Sign::Positive {
        (lo2, ulo2)
    } else {
        (s1.p(), Real::zero())
    };
    let (end, uend) = if uhi2 < *line.len2() {
        (hi2, uhi2)
    } else {
        (s1.q(), line.len2().clone())
    };
    match ustart.cmp(&uend) {
        Ordering::Greater => SegmentSegment::NoIntersect,
        Ordering::Equal => SegmentSegment::OneIntersect(start.clone()),
        Ordering::Less => SegmentSegment::Overlapping(start.clone(), end.clone()),
    }
}

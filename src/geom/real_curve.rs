//! Curve primitives on the `Real` rung: points whose coordinates are arbitrary exact reals
//! ([`Real`] expression DAGs), circles centred at such points with `Real` radii, lines and
//! segments through two such points, and their intersections.
//!
//! Later pipeline stages need circles centred at *constructed* points (a corner where two
//! curves cross: a [`RootPoint`] of [`curve`]) with radii in `SqrtSum` or `Real`. Crossing such
//! a circle with a vertical line is of depth 2 and with another circle or a line of depth 3;
//! these coordinates are no longer `OneRoot`s, so they live in `Real`.
//!
//! # Lowest rung first
//!
//! Every value keeps the lowest rung it can: a [`RealCircle`] whose centre coordinates are
//! rational leaves ([`Real::as_rational`]) and whose radius evaluates exactly as a `SqrtSum`
//! ([`Real::to_sqrt_sum`]) remembers the equivalent [`Circle`] at construction
//! ([`RealCircle::as_circle`]), and a [`RealLine`] or [`RealSegment`] with rational endpoints
//! remembers them ([`RealLine::as_qpoints`]). When every input of [`line_circle`],
//! [`segment_circle`], [`circle_circle`] or [`vertical_crossings`] has such a lower form, the
//! call is delegated to [`curve`] (exact in `OneRoot` without a separation bound) and the
//! result converted up with [`Real::from_one_root`]. The `*_real` variants
//! ([`circle_circle_real`], …) always compute on the `Real` rung; they give exactly the same
//! answers (the tests check this) and exist for cross-checks.
//!
//! [`segment_segment`] needs no delegation: on rational endpoints every `Real` node folds to
//! a rational leaf, so the computation *is* rational arithmetic.
//!
//! # Exactness and DAG size
//!
//! Every decision is an exact [`Real::sign`]. A square root is only taken of a value whose
//! exact sign has just been found positive, and every common sub-expression (the direction of
//! a line, `|d|²` and its reciprocal, squared radii, the base point and offset of a pair of
//! intersections) is built once and shared by the results, so that the DAGs of derived points
//! stay small and their signs cached. Positions of intersections along a segment are decided
//! from signs of polynomials in the inputs (no square root of the discriminant), see
//! [`segment_circle`].
//!
//! Nothing here panics: degenerate inputs are typed errors ([`RealCurveError`]) at
//! construction, and the intersection routines are total.

use std::cmp::Ordering;

use super::curve::{self, Circle, CircleCircle, LineCircle, QPoint, RootPoint};
use crate::exact::{Rational, Real, Sign};
use num_bigint::BigInt;

/// Why a curve could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum RealCurveError {
    /// A circle's radius (or squared radius) is not exactly positive; the sign it has.
    #[error("the radius of a circle must be > 0 (its sign is {0:?})")]
    NonPositiveRadius(Sign),
    /// A line or segment through two points that are exactly equal.
    #[error("a line or segment needs two distinct points")]
    CoincidentPoints,
}

fn half() -> Real {
    Real::from_rational(Rational::new(BigInt::from(1), BigInt::from(2)))
}

fn cross(a: &[Real; 2], b: &[Real; 2]) -> Real {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

fn dot(a: &[Real; 2], b: &[Real; 2]) -> Real {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1]))
}

// ---------------------------------------------------------------------------------------------
// Points.
// ---------------------------------------------------------------------------------------------

/// A point with exact real coordinates.
///
/// Equality and ordering are exact; the order is lexicographic (by `x`, then `y`).
#[derive(Clone, Debug)]
pub struct RealPoint {
    pub x: Real,
    pub y: Real,
}

impl RealPoint {
    pub fn new(x: Real, y: Real) -> RealPoint {
        RealPoint { x, y }
    }

    pub fn from_rationals(x: Rational, y: Rational) -> RealPoint {
        RealPoint::new(Real::from_rational(x), Real::from_rational(y))
    }

    /// The point as a rational point when both coordinates are rational leaves.
    pub fn as_qpoint(&self) -> Option<QPoint> {
        Some([self.x.as_rational()?.clone(), self.y.as_rational()?.clone()])
    }

    /// The vector `self − o`.
    pub fn minus(&self, o: &RealPoint) -> [Real; 2] {
        [self.x.sub(&o.x), self.y.sub(&o.y)]
    }

    /// `self + k·v`.
    pub fn offset(&self, k: &Real, v: &[Real; 2]) -> RealPoint {
        RealPoint::new(self.x.add(&k.mul(&v[0])), self.y.add(&k.mul(&v[1])))
    }

    /// `|self − o|²`.
    pub fn dist2(&self, o: &RealPoint) -> Real {
        let v = self.minus(o);
        dot(&v, &v)
    }

    /// The mirror image `(−x, y)`.
    pub fn mirror_x(&self) -> RealPoint {
        RealPoint::new(self.x.neg(), self.y.clone())
    }

    /// Both coordinates are the same nodes (one point built once and shared): equal for free.
    /// `false` says nothing.
    pub fn same_nodes(&self, o: &RealPoint) -> bool {
        self.x.same_node(&o.x) && self.y.same_node(&o.y)
    }

    /// Exact equality (both coordinates).
    pub fn same_point(&self, o: &RealPoint) -> bool {
        self.x == o.x && self.y == o.y
    }

    /// Exact lexicographic comparison: by `x`, then by `y`.
    pub fn cmp_lex(&self, o: &RealPoint) -> Ordering {
        self.x.cmp(&o.x).then_with(|| self.y.cmp(&o.y))
    }

    /// Certainly different points: the certified enclosures of x or of y are disjoint (the
    /// cached ones first, then the two-ulp ones of [`Real::enclose_f64`]). `false` decides
    /// nothing.
    pub fn certainly_apart_f64(&self, o: &RealPoint) -> bool {
        let disjoint = |x: (f64, f64), y: (f64, f64)| x.1 < y.0 || y.1 < x.0;
        let cached = |a: &Real, b: &Real| disjoint(a.enclose_cached_f64(), b.enclose_cached_f64());
        let tight = |a: &Real, b: &Real| disjoint(a.enclose_f64(), b.enclose_f64());
        cached(&self.x, &o.x)
            || cached(&self.y, &o.y)
            || tight(&self.x, &o.x)
            || tight(&self.y, &o.y)
    }

    /// Doubles close to the coordinates (for drawing only).
    pub fn to_f64_approx(&self) -> (f64, f64) {
        (self.x.to_f64_approx(), self.y.to_f64_approx())
    }
}

impl PartialEq for RealPoint {
    fn eq(&self, o: &RealPoint) -> bool {
        self.same_point(o)
    }
}

impl Eq for RealPoint {}

impl PartialOrd for RealPoint {
    fn partial_cmp(&self, o: &RealPoint) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for RealPoint {
    fn cmp(&self, o: &RealPoint) -> Ordering {
        self.cmp_lex(o)
    }
}

impl From<&QPoint> for RealPoint {
    fn from(p: &QPoint) -> RealPoint {
        RealPoint::from_rationals(p[0].clone(), p[1].clone())
    }
}

impl From<&RootPoint> for RealPoint {
    /// Both coordinates via [`Real::from_one_root`] (the two `√γ` nodes are structurally
    /// equal and merged by every evaluation).
    fn from(p: &RootPoint) -> RealPoint {
        RealPoint::new(Real::from_one_root(&p.x()), Real::from_one_root(&p.y()))
    }
}

/// The orientation of `(a, b, c)`: `Positive` when counter-clockwise, `Zero` when collinear.
pub fn orient(a: &RealPoint, b: &RealPoint, c: &RealPoint) -> Sign {
    cross(&b.minus(a), &c.minus(a)).sign()
}

// ---------------------------------------------------------------------------------------------
// Lines and segments.
// ---------------------------------------------------------------------------------------------

/// The infinite line through two distinct points, directed from `p` to `q`.
#[derive(Clone, Debug)]
pub struct RealLine {
    p: RealPoint,
    q: RealPoint,
    /// `q − p`.
    d: [Real; 2],
    /// `|d|²`, exactly positive (its sign is cached).
    len2: Real,
    /// `1 / |d|²`.
    inv_len2: Real,
    /// Both endpoints rational.
    low: Option<(QPoint, QPoint)>,
}

impl RealLine {
    /// The line through `p` and `q`, directed from `p` to `q`; an error when `p = q` exactly.
    pub fn new(p: RealPoint, q: RealPoint) -> Result<RealLine, RealCurveError> {
        let d = q.minus(&p);
        let len2 = dot(&d, &d);
        // |d|² = 0 exactly iff p = q; `div` decides (and caches) the sign.
        let inv_len2 = Real::one()
            .div(&len2)
            .map_err(|_| RealCurveError::CoincidentPoints)?;
        let low = p.as_qpoint().zip(q.as_qpoint());
        Ok(RealLine {
            p,
            q,
            d,
            len2,
            inv_len2,
            low,
        })
    }

    pub fn p(&self) -> &RealPoint {
        &self.p
    }

    pub fn q(&self) -> &RealPoint {
        &self.q
    }

    /// The direction `q − p`.
    pub fn direction(&self) -> &[Real; 2] {
        &self.d
    }

    /// The rational endpoints, when both are rational.
    pub fn as_qpoints(&self) -> Option<&(QPoint, QPoint)> {
        self.low.as_ref()
    }

    /// Which side of the directed line `x` lies on: `Positive` on the left, `Zero` on the line.
    pub fn side(&self, x: &RealPoint) -> Sign {
        cross(&self.d, &x.minus(&self.p)).sign()
    }

    /// The mirror image under `x → −x` (endpoints mirrored, same order).
    pub fn mirror_x(&self) -> RealLine {
        let p = self.p.mirror_x();
        let q = self.q.mirror_x();
        RealLine {
            d: q.minus(&p),
            low: p.as_qpoint().zip(q.as_qpoint()),
            p,
            q,
            // |d|² is invariant under the mirror.
            len2: self.len2.clone(),
            inv_len2: self.inv_len2.clone(),
        }
    }
}

/// The closed segment between two distinct points, directed from `p` to `q`.
#[derive(Clone, Debug)]
pub struct RealSegment {
    line: RealLine,
}

impl RealSegment {
    /// The segment `[p, q]`; an error when `p = q` exactly.
    pub fn new(p: RealPoint, q: RealPoint) -> Result<RealSegment, RealCurveError> {
        Ok(RealSegment {
            line: RealLine::new(p, q)?,
        })
    }

    pub fn p(&self) -> &RealPoint {
        &self.line.p
    }

    pub fn q(&self) -> &RealPoint {
        &self.line.q
    }

    /// The supporting line, with the same direction.
    pub fn line(&self) -> &RealLine {
        &self.line
    }

    /// Which side of the supporting line `x` lies on (see [`RealLine::side`]).
    pub fn side(&self, x: &RealPoint) -> Sign {
        self.line.side(x)
    }

    /// Whether `x` lies on the closed segment (exact).
    pub fn contains(&self, x: &RealPoint) -> bool {
        if self.side(x) != Sign::Zero {
            return false;
        }
        let u = dot(&self.line.d, &x.minus(&self.line.p));
        u.sign() != Sign::Negative && u.cmp(&self.line.len2) != Ordering::Greater
    }

    pub fn mirror_x(&self) -> RealSegment {
        RealSegment {
            line: self.line.mirror_x(),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Circles.
// ---------------------------------------------------------------------------------------------

/// A circle with a `Real` centre and an exactly positive `Real` radius.
#[derive(Clone, Debug)]
pub struct RealCircle {
    center: RealPoint,
    radius: Real,
    /// `radius²`, built once (or given, see [`RealCircle::from_squared_radius`]).
    r2: Real,
    /// The same circle on the lower rung, when the centre is rational and the radius a
    /// `SqrtSum`.
    low: Option<Circle>,
}

impl RealCircle {
    /// The circle of the given centre and radius; an error unless the radius is exactly > 0.
    pub fn new(center: RealPoint, radius: Real) -> Result<RealCircle, RealCurveError> {
        let s = radius.sign();
        if s != Sign::Positive {
            return Err(RealCurveError::NonPositiveRadius(s));
        }
        let low_radius = radius.to_sqrt_sum();
        // A SqrtSum square is a smaller DAG than `radius · radius` (and equal).
        let r2 = match &low_radius {
            Some(r) => Real::from_sqrt_sum(&(r * r)),
            None => radius.mul(&radius),
        };
        let low = match (center.as_qpoint(), low_radius) {
            (Some(c), Some(r)) => Some(Circle {
                center: c,
                radius: r,
            }),
            _ => None,
        };
        Ok(RealCircle {
            center,
            radius,
            r2,
            low,
        })
    }

    /// The circle of the given centre and squared radius (e.g. `|P − Q|²` for the circle
    /// centred at `P` through `Q`): `r2` is used as is in every formula, which keeps DAGs
    /// smaller than squaring a square root; an error unless `r2` is exactly > 0.
    pub fn from_squared_radius(center: RealPoint, r2: Real) -> Result<RealCircle, RealCurveError> {
        let s = r2.sign();
        if s != Sign::Positive {
            return Err(RealCurveError::NonPositiveRadius(s));
        }
        let radius = match r2.as_rational() {
            // Folded to `c·√k` (or a rational) like the lower rung's radii.
            Some(q) => match crate::exact::SqrtSum::sqrt(q) {
                Ok(r) => Real::from_sqrt_sum(&r),
                Err(_) => return Err(RealCurveError::NonPositiveRadius(s)),
            },
            None => r2
                .sqrt()
                .map_err(|_| RealCurveError::NonPositiveRadius(s))?,
        };
        let low = match (center.as_qpoint(), radius.to_sqrt_sum()) {
            (Some(c), Some(r)) => Some(Circle {
                center: c,
                radius: r,
            }),
            _ => None,
        };
        Ok(RealCircle {
            center,
            radius,
            r2,
            low,
        })
    }

    pub fn center(&self) -> &RealPoint {
        &self.center
    }

    pub fn radius(&self) -> &Real {
        &self.radius
    }

    pub fn radius_squared(&self) -> &Real {
        &self.r2
    }

    /// The same circle on the lower rung, when there is one.
    pub fn as_circle(&self) -> Option<&Circle> {
        self.low.as_ref()
    }

    /// Where `p` lies: `Negative` inside, `Zero` on the circle, `Positive` outside (the sign of
    /// `|p − c|² − R²`, as [`RootPoint::side_of_circle`]).
    pub fn side(&self, p: &RealPoint) -> Sign {
        p.dist2(&self.center).sub(&self.r2).sign()
    }

    /// The mirror image under `x → −x`.
    pub fn mirror_x(&self) -> RealCircle {
        let center = self.center.mirror_x();
        let low = self.low.as_ref().map(|c| Circle {
            center: [-&c.center[0], c.center[1].clone()],
            radius: c.radius.clone(),
        });
        RealCircle {
            center,
            radius: self.radius.clone(),
            r2: self.r2.clone(),
            low,
        }
    }
}

impl From<&Circle> for RealCircle {
    /// The lower-rung circle, lifted (and remembered for delegation). [`Circle::new`] checks
    /// that the radius is > 0; a `Circle` built from its public fields is trusted as is.
    fn from(c: &Circle) -> RealCircle {
        RealCircle {
            center: RealPoint::from(&c.center),
            radius: Real::from_sqrt_sum(&c.radius),
            r2: Real::from_sqrt_sum(&(&c.radius * &c.radius)),
            low: Some(c.clone()),
        }
    }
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
    let w = line.p.minus(&circle.center);
    (dot(&line.d, &w), dot(&w, &w).sub(&circle.r2))
}

fn line_hits(line: &RealLine, circle: &RealCircle) -> LineHits {
    let (b, c) = line_coefficients(line, circle);
    line_hits_from(line, b, c)
}

fn line_hits_from(line: &RealLine, b: Real, c: Real) -> LineHits {
    let a = &line.len2;
    let disc = b.mul(&b).sub(&a.mul(&c));
    let t0 = b.neg().mul(&line.inv_len2);
    let base = || line.p.offset(&t0, &line.d);
    let roots = match disc.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![base()],
        Sign::Positive => match disc.sqrt() {
            Ok(root) => {
                let base = base();
                let s = root.mul(&line.inv_len2);
                let off = [s.mul(&line.d[0]), s.mul(&line.d[1])];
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
    if let (Some((p, q)), Some(c)) = (seg.line.as_qpoints(), circle.as_circle()) {
        return (&curve::segment_circle(p, q, c)).into();
    }
    segment_circle_real(seg, circle)
}

/// [`segment_circle`] on the `Real` rung, without delegation.
pub fn segment_circle_real(seg: &RealSegment, circle: &RealCircle) -> RealLineCircle {
    let line = &seg.line;
    let a = &line.len2;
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
    let d = c2.center.minus(&c1.center);
    let l = dot(&d, &d);
    // Dividing by L decides (and caches) whether the centres coincide.
    let Ok(inv_l) = Real::one().div(&l) else {
        return if c1.r2 == c2.r2 {
            RealCircleCircle::Overlapping
        } else {
            RealCircleCircle::NoIntersect
        };
    };
    let k = l.add(&c1.r2).sub(&c2.r2);
    let n = Real::from_integer(4).mul(&l).mul(&c1.r2).sub(&k.mul(&k));
    let inv_2l = inv_l.mul(&half());
    let s = k.mul(&inv_2l);
    match n.sign() {
        Sign::Negative => RealCircleCircle::NoIntersect,
        Sign::Zero => RealCircleCircle::Tangent(c1.center.offset(&s, &d)),
        Sign::Positive => match n.sqrt() {
            Ok(root) => {
                let base = c1.center.offset(&s, &d);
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
    let dx = Real::from_rational(c.clone()).sub(&circle.center.x);
    let h = circle.r2.sub(&dx.mul(&dx));
    let cy = &circle.center.y;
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
    let (p1, q1, d1) = (s1.p(), s1.q(), &s1.line.d);
    let (p2, q2, d2) = (s2.p(), s2.q(), &s2.line.d);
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
    let line = &s1.line;
    let u = |x: &RealPoint| dot(&line.d, &x.minus(&line.p));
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
    let (end, uend) = if uhi2 < line.len2 {
        (hi2, uhi2)
    } else {
        (s1.q(), line.len2.clone())
    };
    match ustart.cmp(&uend) {
        Ordering::Greater => SegmentSegment::NoIntersect,
        Ordering::Equal => SegmentSegment::OneIntersect(start.clone()),
        Ordering::Less => SegmentSegment::Overlapping(start.clone(), end.clone()),
    }
}

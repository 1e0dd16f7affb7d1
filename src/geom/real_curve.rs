//! Curve primitives on the `Real` rung: points whose coordinates are arbitrary exact reals
//! ([`Real`] expression DAGs), circles centred at such points with `Real` radii, lines and
//! segments through two such points. Their intersections live in
//! [`super::intersect::real`] and are re-exported here under their historical paths
//! (`geom::real_curve::line_circle`, `geom::real_curve::RealLineCircle`, ...).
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

use super::curve::{Circle, QPoint, RootPoint};
pub use super::intersect::real::{
    circle_circle, circle_circle_real, line_circle, line_circle_real, segment_circle,
    segment_circle_real, segment_segment, vertical_crossings, vertical_crossings_real,
    RealCircleCircle, RealLineCircle, SegmentSegment,
};
use crate::exact::{Rational, Real, Sign};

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

pub(super) fn cross(a: &[Real; 2], b: &[Real; 2]) -> Real {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

pub(super) fn dot(a: &[Real; 2], b: &[Real; 2]) -> Real {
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

    /// `|d|²`, exactly positive (for `intersect::real`).
    pub(super) fn len2(&self) -> &Real {
        &self.len2
    }

    /// `1 / |d|²` (for `intersect::real`).
    pub(super) fn inv_len2(&self) -> &Real {
        &self.inv_len2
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

//! Exact curve primitives (issue 4): lines and segments with rational endpoints, circles with
//! rational centres and `SqrtSum` radii, and the points where they meet ([`RootPoint`]).
//!
//! Their intersections live in [`super::intersect`] (segments in `intersect::segments`,
//! circles in `intersect::circles`), in the style of cavalier_contours: each routine returns
//! an enum of outcomes (`NoIntersect`, `Tangent`, `TwoIntersects`, `Overlapping`), separate
//! from any data structure. They are re-exported here under their historical paths
//! (`geom::curve::segment_circle`, `geom::curve::CircleCircle`, ...).
//!
//! Every intersection point other than a segment–segment one (rational) is a [`RootPoint`]:
//! both coordinates in Q(K1)(√γ) for one radicand γ ∈ K1 (`SqrtSum`), i.e. `OneRoot`
//! coordinates sharing γ. Linear and quadratic tests of such a point (side of a line, inside a
//! circle, order along a line) stay in `OneRoot`, whose signs are exact without a separation
//! bound. Arcs ([`super::arc`]), whose endpoint tests mix points with different radicands,
//! fall back to the `Real` rung.

pub use super::intersect::circles::{
    circle_circle, circle_meets_f64, line_circle, segment_circle, vertical_crossings, CircleCircle,
    LineCircle,
};
pub use super::intersect::segments::{segment_segment, segment_vertical_crossing, SegmentSegment};

use crate::exact::rational as rat;
use crate::exact::{NonNegative, OneRoot, Rational, Sign, SqrtSum};
use num_bigint::BigInt;
use num_traits::Zero;
use std::cmp::Ordering;

/// A rational point.
pub type QPoint = [Rational; 2];

pub(super) fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

fn two() -> Rational {
    Rational::from_integer(BigInt::from(2))
}

/// A point `(ax + bx √γ, ay + by √γ)` with ax, ay, bx, by, γ in K1, γ >= 0.
#[derive(Clone, Debug)]
pub struct RootPoint {
    pub ax: SqrtSum,
    pub ay: SqrtSum,
    pub bx: SqrtSum,
    pub by: SqrtSum,
    pub gamma: SqrtSum,
}

impl RootPoint {
    pub fn from_rational(p: &QPoint) -> RootPoint {
        RootPoint {
            ax: k1(&p[0]),
            ay: k1(&p[1]),
            bx: SqrtSum::zero(),
            by: SqrtSum::zero(),
            gamma: SqrtSum::zero(),
        }
    }

    /// A point with coordinates in K1 (no radicand).
    pub fn from_k1(x: SqrtSum, y: SqrtSum) -> RootPoint {
        RootPoint {
            ax: x,
            ay: y,
            bx: SqrtSum::zero(),
            by: SqrtSum::zero(),
            gamma: SqrtSum::zero(),
        }
    }

    fn coord(&self, a: &SqrtSum, b: &SqrtSum) -> OneRoot {
        self.in_radicand(a.clone(), b.clone())
    }

    /// `a + b√γ` with this point's radicand γ, as a `OneRoot` (for values linear in the
    /// point's coordinates, or built from them, that share its γ).
    pub fn in_radicand(&self, a: SqrtSum, b: SqrtSum) -> OneRoot {
        // No root part (structurally, for free): no radicand to test.
        if b.is_zero() || self.gamma.is_zero() {
            return OneRoot::from_sqrt_sum(a);
        }
        // Invariant: γ ≥ 0 for every RootPoint: each one built sets γ = 0, a radicand inside
        // the `Sign::Positive` arm of its sign (`line_circle_params`, `circle_circle`,
        // `arc::vertical_crossings`, `geodesic::atom::line_circle`, the partition's arc
        // crossings), a `OneRoot`'s γ (≥ 0 by `OneRoot::new`) or another point's γ; so
        // `OneRoot::new` does not refuse it.
        OneRoot::new(a.clone(), b, self.gamma.clone()).unwrap_or_else(|_| OneRoot::from_sqrt_sum(a))
    }

    pub fn x(&self) -> OneRoot {
        self.coord(&self.ax, &self.bx)
    }

    pub fn y(&self) -> OneRoot {
        self.coord(&self.ay, &self.by)
    }

    /// `k0 + kx·x + ky·y` for rationals: a OneRoot with this point's radicand.
    pub fn linear(&self, k0: &Rational, kx: &Rational, ky: &Rational) -> OneRoot {
        let a = k1(k0) + self.ax.mul_rational(kx) + self.ay.mul_rational(ky);
        let b = self.bx.mul_rational(kx) + self.by.mul_rational(ky);
        self.coord(&a, &b)
    }

    /// Orientation of (p, q, self): Positive when counter-clockwise.
    pub fn orient(&self, p: &QPoint, q: &QPoint) -> Sign {
        if let Some(s) = self.orient_f64(p, q) {
            return s;
        }
        self.orient_exact(p, &[&q[0] - &p[0], &q[1] - &p[1]])
    }

    /// Orientation of self against the line through p with direction d: the sign of
    /// `d × (self − p)`, Positive on the left. `orient(p, p + d)` without forming p + d.
    pub fn orient_dir(&self, p: &QPoint, d: &QPoint) -> Sign {
        use crate::exact::oneroot::iv;
        let e = crate::exact::rational::enclose_f64;
        let (x, y) = self.enclosure_f64();
        let v = iv::sub(
            iv::mul(e(&d[0]), iv::sub(y, e(&p[1]))),
            iv::mul(e(&d[1]), iv::sub(x, e(&p[0]))),
        );
        if v.0.is_finite() && v.1.is_finite() {
            if v.0 > 0.0 {
                return Sign::Positive;
            }
            if v.1 < 0.0 {
                return Sign::Negative;
            }
        }
        self.orient_exact(p, d)
    }

    /// `d × (self − p) = dx (y − py) − dy (x − px)`, exactly.
    fn orient_exact(&self, p: &QPoint, d: &QPoint) -> Sign {
        let (dx, dy) = (&d[0], &d[1]);
        let k0 = dy * &p[0] - dx * &p[1];
        self.linear(&k0, &-dy, dx).sign()
    }

    /// Certified double enclosures of the coordinates (the parts' filter enclosures, outward
    /// rounded; `iv` widens NaN to the whole line).
    pub(crate) fn enclosure_f64(&self) -> ((f64, f64), (f64, f64)) {
        use crate::exact::oneroot::iv;
        let coord = |a: &SqrtSum, b: &SqrtSum| {
            let a = a.filter_f64();
            if b.is_zero() || self.gamma.is_zero() {
                a
            } else {
                iv::add(
                    a,
                    iv::mul(b.filter_f64(), iv::sqrt(self.gamma.filter_f64())),
                )
            }
        };
        (coord(&self.ax, &self.bx), coord(&self.ay, &self.by))
    }

    /// [`RootPoint::orient`] by certified double intervals, `None` when they do not settle
    /// it: (q − p) × (self − p) from enclosures of every input, each operation rounded
    /// outwards (`oneroot::iv`), so an interval excluding 0 has the true sign.
    fn orient_f64(&self, p: &QPoint, q: &QPoint) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let e = crate::exact::rational::enclose_f64;
        let (x, y) = self.enclosure_f64();
        let (px, py) = (e(&p[0]), e(&p[1]));
        let dx = iv::sub(e(&q[0]), px);
        let dy = iv::sub(e(&q[1]), py);
        let v = iv::sub(iv::mul(dx, iv::sub(y, py)), iv::mul(dy, iv::sub(x, px)));
        if !(v.0.is_finite() && v.1.is_finite()) {
            return None;
        }
        if v.0 > 0.0 {
            Some(Sign::Positive)
        } else if v.1 < 0.0 {
            Some(Sign::Negative)
        } else {
            None
        }
    }

    /// Where the point lies with respect to the circle: Negative inside, Zero on, Positive outside.
    pub fn side_of_circle(&self, c: &Circle) -> Sign {
        if let Some(s) = self.side_of_circle_f64(c) {
            return s;
        }
        // |p − c|² − R² = (A + B√γ) with A = (ax−cx)² + (ay−cy)² + (bx² + by²)γ − R²,
        // B = 2((ax−cx)bx + (ay−cy)by).
        let ux = &self.ax - &k1(&c.center[0]);
        let uy = &self.ay - &k1(&c.center[1]);
        let a = &ux * &ux + &uy * &uy + &(&self.bx * &self.bx + &self.by * &self.by) * &self.gamma
            - &c.radius * &c.radius;
        let b = (&ux * &self.bx + &uy * &self.by).mul_rational(&two());
        self.coord(&a, &b).sign()
    }

    /// The side of the circle by certified outward-rounded double intervals (the parts'
    /// filter enclosures), `None` when they overlap. Skips building |p − c|² − R² in
    /// `SqrtSum`s, whose products are the expensive part of the exact test.
    pub(crate) fn side_of_circle_f64(&self, c: &Circle) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let (x, y) = self.enclosure_f64();
        let q = |x: &Rational| crate::exact::rational::enclose_f64(x);
        let dx = iv::sub(x, q(&c.center[0]));
        let dy = iv::sub(y, q(&c.center[1]));
        let d2 = iv::add(iv::mul(dx, dx), iv::mul(dy, dy));
        let r = c.radius.filter_f64();
        let r2 = iv::mul(r, r);
        let ok = |x: (f64, f64)| x.0.is_finite() && x.1.is_finite() && x.0 <= x.1;
        if !ok(d2) || !ok(r2) {
            return None;
        }
        // d2's lower end may be below the true lower bound 0 (squares of intervals around
        // 0 are taken as products); that only widens it.
        if d2.0 > r2.1 {
            Some(Sign::Positive)
        } else if d2.1 < r2.0 {
            Some(Sign::Negative)
        } else {
            None
        }
    }

    /// Exact equality of two points (possibly different radicands).
    pub fn same_point(&self, o: &RootPoint) -> bool {
        // Certified enclosures apart in x or y: distinct points, without building the four
        // `OneRoot` coordinates (clones of every part), which cost more than the test.
        if self.certainly_apart_f64(o) {
            return false;
        }
        self.x() == o.x() && self.y() == o.y()
    }

    /// Do the two points' certified enclosures ([`RootPoint::enclosure_f64`]) miss each other
    /// in x or in y? Then the points differ. `false` when unsure (NaN bounds compare false).
    pub(crate) fn certainly_apart_f64(&self, o: &RootPoint) -> bool {
        let ((sx, sy), (ox, oy)) = (self.enclosure_f64(), o.enclosure_f64());
        let apart = |a: (f64, f64), b: (f64, f64)| a.1 < b.0 || b.1 < a.0;
        apart(sx, ox) || apart(sy, oy)
    }
}

/// A circle with a rational centre and a radius in K1 (> 0).
#[derive(Clone, Debug)]
pub struct Circle {
    pub center: QPoint,
    pub radius: SqrtSum,
}

impl Circle {
    /// `None` unless the radius is > 0.
    pub fn new(center: QPoint, radius: SqrtSum) -> Option<Circle> {
        (radius.sign() == Sign::Positive).then_some(Circle { center, radius })
    }

    /// The x-extremes cx − R and cx + R.
    pub fn x_extremes(&self) -> (SqrtSum, SqrtSum) {
        (
            &k1(&self.center[0]) - &self.radius,
            &k1(&self.center[0]) + &self.radius,
        )
    }
}

/// The circle's centre enclosure and certified bounds of R² (`None` when not finite).
pub(super) fn circle_f64(c: &Circle) -> Option<(super::bounds::Box64, (f64, f64))> {
    use crate::exact::oneroot::iv;
    let e = crate::exact::rational::enclose_f64;
    let r = c.radius.filter_f64();
    let r2 = iv::mul(r, r);
    (r2.0.is_finite() && r2.1.is_finite()).then(|| ([e(&c.center[0]), e(&c.center[1])], r2))
}

impl Circle {
    /// The side of a rational point: the sign of |p − c| − R (negative inside). Certified
    /// double bounds of |p − c|² against R² first, the exact `OneRoot` test when they
    /// overlap.
    pub fn side_of(&self, p: &QPoint) -> Sign {
        if let Some((centre, r2)) = circle_f64(self) {
            let e = crate::exact::rational::enclose_f64;
            let pb = [e(&p[0]), e(&p[1])];
            let (lo, hi) = super::bounds::point_point(pb, centre);
            if lo > r2.1 {
                return Sign::Positive;
            }
            if hi < r2.0 {
                return Sign::Negative;
            }
        }
        RootPoint::from_rational(p).side_of_circle(self)
    }
}

/// Order points known to lie on the line p → q by their position along it.
pub fn cmp_along(p: &QPoint, q: &QPoint, a: &RootPoint, b: &RootPoint) -> Ordering {
    // Project on d = q − p: d·a vs d·b; the larger coordinate of |d| decides sign conventions.
    let d = [&q[0] - &p[0], &q[1] - &p[1]];
    let zero = Rational::zero();
    let pa = a.linear(&zero, &d[0], &d[1]);
    let pb = b.linear(&zero, &d[0], &d[1]);
    pa.cmp_exact(&pb)
}

/// |v| as a K1 value (for tests and callers building radii from lengths).
pub fn length(v: &QPoint) -> SqrtSum {
    NonNegative::square_sum(&v[0], &v[1]).sqrt()
}

// Through `exact::rational` (cross-cancelling products, Henrici sums, Lehmer gcd); shared
// with `intersect`.
pub(super) fn dot(u: &QPoint, v: &QPoint) -> Rational {
    rat::add(&rat::mul(&u[0], &v[0]), &rat::mul(&u[1], &v[1]))
}

pub(super) fn sub(a: &QPoint, b: &QPoint) -> QPoint {
    [rat::sub(&a[0], &b[0]), rat::sub(&a[1], &b[1])]
}

#[cfg(test)]
mod tests;

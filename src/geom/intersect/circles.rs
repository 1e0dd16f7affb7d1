//! Lines, segments and circles against circles on the lower rungs: [`line_circle`],
//! [`segment_circle`] (first by the certified double screen [`segment_misses_circle_f64`]),
//! [`circle_circle`] (first by certified doubles, apart or nested, and by the exact tangency
//! relations R₁ ± R₂ = |d| before squaring radii), [`circle_meets_f64`] (certified boxes of
//! the meeting points, `proofs/double-filters.md`) and a circle's [`vertical_crossings`].
//! Meeting points are [`RootPoint`]s: `OneRoot` coordinates sharing one radicand.

use crate::exact::rational as rat;
use crate::exact::{NonNegative, OneRoot, Rational, Sign, SqrtSum};
use crate::geom::curve::{circle_f64, dot, k1, sub, Circle, QPoint, RootPoint};
use num_bigint::BigInt;
use num_traits::Zero;
use std::cmp::Ordering;

/// How a line or segment meets a circle.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum LineCircle {
    NoIntersect,
    /// One common point where the line touches the circle (tangent).
    Tangent(RootPoint),
    /// One crossing (a segment whose line is a secant, with one end inside the circle).
    OneIntersect(RootPoint),
    /// Two points, ordered along the line's direction.
    TwoIntersects(RootPoint, RootPoint),
}

/// How two circles meet.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum CircleCircle {
    NoIntersect,
    /// Internally or externally tangent: one point.
    Tangent(RootPoint),
    /// Two points, the first on the left of the line from the first centre to the second.
    TwoIntersects(RootPoint, RootPoint),
    /// The same circle.
    Overlapping,
}

/// The points of the line p + t (q − p) (p ≠ q) on the circle, with their parameters t.
fn line_circle_params(p: &QPoint, q: &QPoint, c: &Circle) -> Vec<(OneRoot, RootPoint)> {
    // Rational arithmetic through `exact::rational` (Lehmer's gcd): num-rational's operators
    // normalise with a binary gcd, which dominated Euclidean level sets at n = 1500.
    use crate::exact::rational::{add, div, mul, mul_int, sub};
    let d = [sub(&q[0], &p[0]), sub(&q[1], &p[1])];
    let w = [sub(&p[0], &c.center[0]), sub(&p[1], &c.center[1])];
    // |w + t d|² = R²: A t² + B t + C = 0 with A = |d|², B = 2 d·w, C = |w|² − R².
    let a = add(&mul(&d[0], &d[0]), &mul(&d[1], &d[1]));
    if a.is_zero() {
        return Vec::new();
    }
    let b = mul_int(
        &add(&mul(&d[0], &w[0]), &mul(&d[1], &w[1])),
        &BigInt::from(2),
    );
    if sub(&mul(&d[0], &w[1]), &mul(&d[1], &w[0])).is_zero() {
        return through_centre(&a, &b, &d, c);
    }
    let cc = k1(&add(&mul(&w[0], &w[0]), &mul(&w[1], &w[1]))) - &c.radius * &c.radius;
    // Δ = B² − 4AC ∈ K1; t = (−B ± √Δ) / (2A).
    let disc = k1(&mul(&b, &b)) - cc.mul_rational(&mul_int(&a, &BigInt::from(4)));
    let two_a = mul_int(&a, &BigInt::from(2));
    let t0 = div(&-&b, &two_a);
    let inv = two_a.recip();
    // The foot p + t0·d and the root step d/(2A) are shared by both points (the step negated).
    let foot = [add(&p[0], &mul(&t0, &d[0])), add(&p[1], &mul(&t0, &d[1]))];
    let step = [mul(&inv, &d[0]), mul(&inv, &d[1])];
    let point = |sign: i64| -> (OneRoot, RootPoint) {
        let signed = |x: &Rational| if sign < 0 { -x } else { x.clone() };
        // Invariant: `point` is called only in the `Sign::Positive` arm of `disc.sign()`
        // below, so `OneRoot::new` does not refuse the radicand.
        let t = OneRoot::new(k1(&t0), k1(&signed(&inv)), disc.clone())
            .unwrap_or_else(|_| OneRoot::from_rational(t0.clone()));
        let pt = RootPoint {
            ax: k1(&foot[0]),
            ay: k1(&foot[1]),
            bx: k1(&signed(&step[0])),
            by: k1(&signed(&step[1])),
            gamma: disc.clone(),
        };
        (t, pt)
    };
    match disc.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => {
            let t = OneRoot::from_rational(t0.clone());
            let pt = RootPoint::from_rational(&foot);
            vec![(t, pt)]
        }
        // β < 0 first: t0 − √Δ/(2A) < t0 + √Δ/(2A) since A > 0.
        Sign::Positive => vec![point(-1), point(1)],
    }
}

/// [`line_circle_params`] for a line through the centre: √Δ = 2R√A, so the points
/// c ± R d/|d| are `SqrtSum` points (no radicand). Keeping them out of the `OneRoot` form
/// matters: an arc's end on a ray from its centre is reached again by other constructions,
/// and proving `a + b√(R²q) = a' + b'√γ'` equal by squaring costs seconds on deep radii.
fn through_centre(
    a: &Rational,
    b: &Rational,
    d: &[Rational; 2],
    c: &Circle,
) -> Vec<(OneRoot, RootPoint)> {
    // The centre is the line's point at t0 = −B / 2A; the meets are at t0 ± R/√A.
    let t0 = -rat::div(b, &rat::mul_int(a, &BigInt::from(2)));
    let sign = c.radius.sign();
    if sign == Sign::Zero {
        return vec![(
            OneRoot::from_rational(t0),
            RootPoint::from_rational(&c.center),
        )];
    }
    let Ok(inv_len) = SqrtSum::sqrt(&a.recip()) else {
        return Vec::new();
    };
    let step = &c.radius * &inv_len;
    let point = |sign: i64| {
        let s = step.mul_rational(&Rational::from_integer(BigInt::from(sign)));
        let t = OneRoot::from_sqrt_sum(k1(&t0) + &s);
        let pt = RootPoint::from_k1(
            k1(&c.center[0]) + s.mul_rational(&d[0]),
            k1(&c.center[1]) + s.mul_rational(&d[1]),
        );
        (t, pt)
    };
    // Ascending t: the − point first when R > 0 (every `Circle::new` radius).
    if sign == Sign::Positive {
        vec![point(-1), point(1)]
    } else {
        vec![point(1), point(-1)]
    }
}

/// The infinite line through p and q (p ≠ q) against a circle.
pub fn line_circle(p: &QPoint, q: &QPoint, c: &Circle) -> LineCircle {
    let mut v = line_circle_params(p, q, c);
    match v.len() {
        2 => {
            let b = v.pop().map(|x| x.1);
            let a = v.pop().map(|x| x.1);
            match (a, b) {
                (Some(a), Some(b)) => LineCircle::TwoIntersects(a, b),
                _ => LineCircle::NoIntersect,
            }
        }
        1 => v
            .pop()
            .map_or(LineCircle::NoIntersect, |x| LineCircle::Tangent(x.1)),
        _ => LineCircle::NoIntersect,
    }
}

/// The closed segment [p, q] against a circle: the line's points with parameter in [0, 1].
pub fn segment_circle(p: &QPoint, q: &QPoint, c: &Circle) -> LineCircle {
    if segment_misses_circle_f64(p, q, c) {
        return LineCircle::NoIntersect;
    }
    let (zero, one) = (Rational::zero(), Rational::from_integer(BigInt::from(1)));
    let all = line_circle_params(p, q, c);
    let tangent = all.len() == 1;
    let mut inside: Vec<RootPoint> = all
        .into_iter()
        .filter(|(t, _)| {
            t.cmp_rational(&zero) != Ordering::Less && t.cmp_rational(&one) != Ordering::Greater
        })
        .map(|x| x.1)
        .collect();
    match (inside.len(), tangent) {
        (2, _) => {
            let b = inside.pop();
            let a = inside.pop();
            match (a, b) {
                (Some(a), Some(b)) => LineCircle::TwoIntersects(a, b),
                _ => LineCircle::NoIntersect,
            }
        }
        (1, true) => inside
            .pop()
            .map_or(LineCircle::NoIntersect, LineCircle::Tangent),
        (1, false) => inside
            .pop()
            .map_or(LineCircle::NoIntersect, LineCircle::OneIntersect),
        _ => LineCircle::NoIntersect,
    }
}

/// Certainly no common point of the segment [p, q] and the circle: the segment lies
/// outside the disc (a certified lower bound of its squared distance to the centre above
/// R², `geom::bounds`) or inside the open disc (both ends certainly nearer than R: the disc
/// is convex). `false` means "not certain".
pub(crate) fn segment_misses_circle_f64(p: &QPoint, q: &QPoint, c: &Circle) -> bool {
    use crate::geom::bounds::{point_point, point_segment};
    let Some((centre, r2)) = circle_f64(c) else {
        return false;
    };
    let e = crate::exact::rational::enclose_f64;
    let (p, q) = ([e(&p[0]), e(&p[1])], [e(&q[0]), e(&q[1])]);
    point_segment(centre, p, q).0 > r2.1
        || (point_point(p, centre).1 < r2.0 && point_point(q, centre).1 < r2.0)
}

/// Two circles.
pub fn circle_circle(c1: &Circle, c2: &Circle) -> CircleCircle {
    let d = sub(&c2.center, &c1.center);
    // L = |d|² > 0 from here on, by its type.
    let Some(lp) = NonNegative::square_sum(&d[0], &d[1]).positive() else {
        return if c1.radius == c2.radius {
            CircleCircle::Overlapping
        } else {
            CircleCircle::NoIntersect
        };
    };
    let l = lp.get();
    if circles_apart_f64(c1, c2, l) {
        return CircleCircle::NoIntersect;
    }
    // t² within doubles of 0: try the exact tangency relations first.
    let near_tangent =
        meet_parameters_f64(c1, c2, l).is_some_and(|(_, t2)| t2.0 <= 0.0 && t2.1 >= 0.0);
    if let Some(p) = near_tangent
        .then(|| structural_tangency(c1, c2, &d, l))
        .flatten()
    {
        return CircleCircle::Tangent(p);
    }
    let (r1, r2) = (&c1.radius * &c1.radius, &c2.radius * &c2.radius);
    // Points c1 + s d + t d⊥ with s = (L + R1² − R2²) / (2L) and t² = R1²/L − s².
    let s = (k1(l) + &r1 - &r2)
        .div_positive(&lp)
        .mul_rational(&Rational::new(1.into(), 2.into()));
    let t2 = r1.div_positive(&lp) - &s * &s;
    let base_x = k1(&c1.center[0]) + s.mul_rational(&d[0]);
    let base_y = k1(&c1.center[1]) + s.mul_rational(&d[1]);
    let perp = [-&d[1], d[0].clone()];
    let point = |sign: i64| RootPoint {
        ax: base_x.clone(),
        ay: base_y.clone(),
        bx: k1(&if sign > 0 { perp[0].clone() } else { -&perp[0] }),
        by: k1(&if sign > 0 { perp[1].clone() } else { -&perp[1] }),
        gamma: t2.clone(),
    };
    match t2.sign() {
        Sign::Negative => CircleCircle::NoIntersect,
        Sign::Zero => CircleCircle::Tangent(RootPoint {
            ax: base_x.clone(),
            ay: base_y.clone(),
            bx: SqrtSum::zero(),
            by: SqrtSum::zero(),
            gamma: SqrtSum::zero(),
        }),
        // +t: to the left of c1 → c2 (d⊥ is d turned counter-clockwise).
        Sign::Positive => CircleCircle::TwoIntersects(point(1), point(-1)),
    }
}

/// Do two circles with distinct centres certainly not meet: |c₂ − c₁| certainly above
/// R₁ + R₂ (apart) or certainly below |R₁ − R₂| (one inside the other)? `l` is |c₂ − c₁|²,
/// exact; the radii's filter enclosures are certified, the arithmetic is outward-rounded
/// (`oneroot::iv`), and a bound that is not finite claims nothing
/// (`proofs/double-filters.md`, "Circles that cannot meet"). Before the exact test, whose
/// products of radius `SqrtSum`s dominate geodesic scenes with many arcs per triangle.
fn circles_apart_f64(c1: &Circle, c2: &Circle, l: &Rational) -> bool {
    use crate::exact::oneroot::iv;
    let (a, b) = (c1.radius.filter_f64(), c2.radius.filter_f64());
    let l = rat::enclose_f64(l);
    let ok = |x: (f64, f64)| x.0.is_finite() && x.1.is_finite() && x.0 <= x.1;
    if !(ok(a) && ok(b) && ok(l)) {
        return false;
    }
    let sum = iv::add(a, b);
    let diff = iv::sub(a, b);
    // Bounds of x² over an interval x: above by the interval product, below by the end
    // nearer 0 (0 when x holds 0).
    let sq_hi = |x: (f64, f64)| iv::mul(x, x).1;
    let sq_lo = |x: (f64, f64)| {
        if x.0 > 0.0 {
            iv::mul((x.0, x.0), (x.0, x.0)).0
        } else if x.1 < 0.0 {
            iv::mul((x.1, x.1), (x.1, x.1)).0
        } else {
            0.0
        }
    };
    l.0 > sq_hi(sum) || l.1 < sq_lo(diff)
}

/// Enclosures of [`circle_circle`]'s s = (L + R₁² − R₂²)/(2L) and t² = R₁²/L − s² (L = `l` =
/// |c₂ − c₁|² > 0), outward-rounded from the radii's filter enclosures; `None` for L = 0 or a
/// bound that is not finite.
fn meet_parameters_f64(c1: &Circle, c2: &Circle, l: &Rational) -> Option<((f64, f64), (f64, f64))> {
    use crate::exact::oneroot::iv;
    let lf = rat::enclose_f64(l);
    let (a, b) = (c1.radius.filter_f64(), c2.radius.filter_f64());
    if lf.0.partial_cmp(&0.0) != Some(Ordering::Greater) {
        return None;
    }
    let inv = |x: (f64, f64)| ((1.0 / x.1).next_down(), (1.0 / x.0).next_up());
    let (a2, b2) = (iv::mul(a, a), iv::mul(b, b));
    let s = iv::mul(iv::sub(iv::add(lf, a2), b2), inv(iv::add(lf, lf)));
    let t2 = iv::sub(iv::mul(a2, inv(lf)), iv::mul(s, s));
    [s, t2]
        .iter()
        .all(|x| x.0.is_finite() && x.1.is_finite() && x.0 <= x.1)
        .then_some((s, t2))
}

/// The tangency point of two circles whose radii and centre distance satisfy R₁ + R₂ = |d|,
/// R₁ − R₂ = |d| or R₂ − R₁ = |d| *as `SqrtSum`s* (a folded sum is zero iff it has no terms,
/// so each test is exact): c₁ + R₁ d/|d| for the first two, c₁ − R₁ d/|d| for the third.
/// Level circles of one funnel, centred at consecutive sites with radii that differ by the
/// sites' distance, touch this way by construction; the general formula would square
/// many-term radii to find t² = 0. `None` when no relation holds (then t² ≠ 0 or the forms
/// differ, and the general test decides).
fn structural_tangency(c1: &Circle, c2: &Circle, d: &QPoint, l: &Rational) -> Option<RootPoint> {
    let dist = SqrtSum::sqrt(l).ok()?;
    let (r1, r2) = (&c1.radius, &c2.radius);
    let toward = if (&(r1 + r2) - &dist).is_zero() || (&(r1 - r2) - &dist).is_zero() {
        1
    } else if (&(r2 - r1) - &dist).is_zero() {
        -1
    } else {
        return None;
    };
    // s = ±R₁/|d| = ±R₁ |d| / L.
    let s = (r1 * &dist).div_rational(l).ok()?;
    let s = if toward > 0 { s } else { -&s };
    Some(RootPoint {
        ax: k1(&c1.center[0]) + s.mul_rational(&d[0]),
        ay: k1(&c1.center[1]) + s.mul_rational(&d[1]),
        bx: SqrtSum::zero(),
        by: SqrtSum::zero(),
        gamma: SqrtSum::zero(),
    })
}

/// Certified double boxes `[x, y]` holding the two meeting points of circles that certainly
/// cross (t² > 0 in [`circle_circle`]'s c₁ + s d ± t d⊥), in the order of its
/// `TwoIntersects`; `None` when unsure (centres equal, t² not certainly positive, or a bound
/// not finite). Outward-rounded (`oneroot::iv`) from the radii's filter enclosures
/// (`proofs/double-filters.md`, "Circles that cannot meet").
pub fn circle_meets_f64(c1: &Circle, c2: &Circle) -> Option<[[(f64, f64); 2]; 2]> {
    use crate::exact::oneroot::iv;
    let d = sub(&c2.center, &c1.center);
    let l = dot(&d, &d);
    let e = |x: &Rational| rat::enclose_f64(x);
    let (dx, dy) = (e(&d[0]), e(&d[1]));
    let (s, t2) = meet_parameters_f64(c1, c2, &l)?;
    if t2.0.partial_cmp(&0.0) != Some(Ordering::Greater) {
        return None;
    }
    let t = iv::sqrt(t2);
    let (cx, cy) = (e(&c1.center[0]), e(&c1.center[1]));
    let (bx, by) = (iv::add(cx, iv::mul(s, dx)), iv::add(cy, iv::mul(s, dy)));
    let (ox, oy) = (iv::mul(t, dy), iv::mul(t, dx));
    // +t: (base_x − t d_y, base_y + t d_x); −t: the other.
    let pts = [
        [iv::sub(bx, ox), iv::add(by, oy)],
        [iv::add(bx, ox), iv::sub(by, oy)],
    ];
    pts.iter()
        .flatten()
        .all(|x| x.0.is_finite() && x.1.is_finite() && x.0 <= x.1)
        .then_some(pts)
}

/// The circle's points on the vertical line x = c: y-values, ascending.
pub fn vertical_crossings(circle: &Circle, c: &Rational) -> Vec<OneRoot> {
    let dx = rat::sub(c, &circle.center[0]);
    let h = &circle.radius * &circle.radius - k1(&rat::mul(&dx, &dx));
    let cy = k1(&circle.center[1]);
    match h.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![OneRoot::from_sqrt_sum(cy)],
        Sign::Positive => {
            let lo = OneRoot::new(cy.clone(), SqrtSum::from_integer(-1), h.clone());
            let hi = OneRoot::new(cy, SqrtSum::from_integer(1), h);
            lo.into_iter().chain(hi).collect()
        }
    }
}

#[cfg(test)]
mod tests;

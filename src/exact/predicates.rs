//! Exact geometric predicates on input points: orientation, point in triangle, and the
//! classification of two segments (in the style of cavalier_contours: an enum of outcomes,
//! separate from any data structure).
//!
//! Algorithms are written once against [`ExactPoints`], an indexed point set with exact
//! `orient` and coordinate comparisons, and run on every coordinate representation:
//! exact doubles (Shewchuk's adaptive predicates via `robust`), 64-bit integers (i128
//! arithmetic), big integers, and rationals.

use super::{Rational, Sign};
use num_bigint::BigInt;

use std::cmp::Ordering;

/// Largest magnitude of a non-zero double for which `robust::orient2d` is exact: products of
/// coordinate differences neither overflow nor lose their error terms to underflow.
pub const F64_SAFE_MAX: f64 = 1.2676506002282294e30; // 2^100
/// Smallest magnitude of a non-zero double for which `robust::orient2d` is exact.
pub const F64_SAFE_MIN: f64 = 7.888609052210118e-31; // 2^-100

/// Is `x` zero or within the exact range of the double predicates?
#[inline]
pub fn f64_in_safe_range(x: f64) -> bool {
    x == 0.0 || (x.abs() >= F64_SAFE_MIN && x.abs() <= F64_SAFE_MAX)
}

/// Orientation of (a, b, c) for exact doubles in the safe range: Positive when
/// counter-clockwise. Exact (Shewchuk's adaptive predicate).
#[inline]
pub fn orient2d_f64(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Sign {
    let d = robust::orient2d(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
    );
    if d > 0.0 {
        Sign::Positive
    } else if d < 0.0 {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

/// Orientation for integers with |coordinate| < 2^126: coordinate differences fit in i128;
/// when they are below 2^63 the i128 products are exact directly, otherwise the two products
/// are compared exactly in 256 bits.
#[inline]
pub fn orient2d_i128(a: [i128; 2], b: [i128; 2], c: [i128; 2]) -> Sign {
    let (p1, p2) = (b[0] - a[0], c[1] - a[1]);
    let (q1, q2) = (b[1] - a[1], c[0] - a[0]);
    const L: u128 = 1 << 63;
    if p1.unsigned_abs() < L
        && p2.unsigned_abs() < L
        && q1.unsigned_abs() < L
        && q2.unsigned_abs() < L
    {
        return Sign::from_ordering((p1 * p2 - q1 * q2).cmp(&0));
    }
    cmp_products(p1, p2, q1, q2)
}

/// The sign of `p1·p2 − q1·q2` for |factors| < 2^127, exactly.
fn cmp_products(p1: i128, p2: i128, q1: i128, q2: i128) -> Sign {
    let sp = Sign::of(p1).mul(Sign::of(p2));
    let sq = Sign::of(q1).mul(Sign::of(q2));
    if sp != sq {
        // Different signs: p - q has the sign of whichever is "larger" in sign order.
        return Sign::from_ordering(sp.cmp(&sq));
    }
    if sp == Sign::Zero {
        return Sign::Zero;
    }
    let mp = mul_u128(p1.unsigned_abs(), p2.unsigned_abs());
    let mq = mul_u128(q1.unsigned_abs(), q2.unsigned_abs());
    let o = Sign::from_ordering(mp.cmp(&mq));
    if sp == Sign::Positive {
        o
    } else {
        o.negate()
    }
}

/// The full 256-bit product of two u128, as (high, low).
#[inline]
pub fn mul_u128(a: u128, b: u128) -> (u128, u128) {
    const M: u128 = u64::MAX as u128;
    let (a1, a0) = (a >> 64, a & M);
    let (b1, b0) = (b >> 64, b & M);
    let (p00, p01, p10, p11) = (a0 * b0, a0 * b1, a1 * b0, a1 * b1);
    let mid = (p00 >> 64) + (p01 & M) + (p10 & M);
    let lo = (p00 & M) | ((mid & M) << 64);
    let hi = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    (hi, lo)
}

/// Incircle for exact doubles in the safe range: Positive when d lies strictly inside the
/// circle through the counter-clockwise triangle (a, b, c). Exact (Shewchuk's adaptive
/// predicate).
#[inline]
pub fn incircle_f64(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Sign {
    let r = robust::incircle(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
        robust::Coord { x: d[0], y: d[1] },
    );
    if r > 0.0 {
        Sign::Positive
    } else if r < 0.0 {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

/// Incircle for big integers (see [`incircle_f64`]).
pub fn incircle_big(a: &[BigInt; 2], b: &[BigInt; 2], c: &[BigInt; 2], d: &[BigInt; 2]) -> Sign {
    let row = |p: &[BigInt; 2]| {
        let (x, y) = (&p[0] - &d[0], &p[1] - &d[1]);
        let w = &x * &x + &y * &y;
        (x, y, w)
    };
    let (ax, ay, aw) = row(a);
    let (bx, by, bw) = row(b);
    let (cx, cy, cw) = row(c);
    let det = &aw * (&bx * &cy - &by * &cx) - &bw * (&ax * &cy - &ay * &cx)
        + &cw * (&ax * &by - &ay * &bx);
    sign_big(&det)
}

/// Orientation for big integers.
pub fn orient2d_big(a: &[BigInt; 2], b: &[BigInt; 2], c: &[BigInt; 2]) -> Sign {
    let d = (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0]);
    sign_big(&d)
}

fn sign_big(d: &BigInt) -> Sign {
    match d.sign() {
        num_bigint::Sign::Minus => Sign::Negative,
        num_bigint::Sign::NoSign => Sign::Zero,
        num_bigint::Sign::Plus => Sign::Positive,
    }
}

/// A rational as an exact double in the safe range, if it is one.
fn rational_as_safe_f64(q: &Rational) -> Option<f64> {
    use num_traits::ToPrimitive;
    let den = q.denom();
    // Invariant: `trailing_zeros` is None only for 0; a zero denominator then has bits() = 0
    // ≠ 1, so it is refused just below (the exact path decides).
    let tz = den.trailing_zeros().unwrap_or(0);
    if den.bits() != tz + 1 {
        return None; // denominator is not a power of two
    }
    let num = q.numer();
    // Invariant: None only for the numerator 0, which has no trailing zeros to strip (x = 0).
    let ntz = num.trailing_zeros().unwrap_or(0);
    if num.bits().saturating_sub(ntz) > 53 || num.bits() > 120 || tz > 120 {
        return None;
    }
    // x = odd · 2^(ntz − tz) with |odd| < 2^53: `odd as f64` is exact (an i64 of at most 53
    // bits), the power of two is built from its bits, and their product is exact (its
    // exponent lies in [−120, 120], far from the subnormals and from overflow).
    let odd = (num >> ntz).to_i64()?;
    let x = odd as f64 * pow2(ntz as i32 - tz as i32)?;
    f64_in_safe_range(x).then_some(x)
}

/// `2^e` as a double, built from its bits (exact: no libm `exp2`, whose accuracy the standard
/// does not promise); `None` outside the normal range `[−1022, 1023]`.
pub(crate) fn pow2(e: i32) -> Option<f64> {
    (-1022..=1023)
        .contains(&e)
        .then(|| f64::from_bits(((e + 1023) as u64) << 52))
}

/// Orientation of three rational points: `robust` when all six coordinates are exact doubles
/// in its safe range, exact rational arithmetic otherwise.
pub fn orient2d_rational(a: &[Rational; 2], b: &[Rational; 2], c: &[Rational; 2]) -> Sign {
    let f = |p: &[Rational; 2]| Some([rational_as_safe_f64(&p[0])?, rational_as_safe_f64(&p[1])?]);
    if let (Some(fa), Some(fb), Some(fc)) = (f(a), f(b), f(c)) {
        return orient2d_f64(fa, fb, fc);
    }
    if let Some(s) = orient2d_rational_filter(a, b, c) {
        return s;
    }
    // Exact, on unreduced fractions: no gcd on the way (that dominated profiles).
    let diff = |p: &Rational, q: &Rational| -> (BigInt, BigInt) {
        (
            p.numer() * q.denom() - q.numer() * p.denom(),
            p.denom() * q.denom(),
        )
    };
    let (n1, d1) = diff(&b[0], &a[0]);
    let (n2, d2) = diff(&c[1], &a[1]);
    let (n3, d3) = diff(&b[1], &a[1]);
    let (n4, d4) = diff(&c[0], &a[0]);
    // n1 n2 / (d1 d2) − n3 n4 / (d3 d4), denominators positive.
    let lhs = n1 * n2 * (&d3 * &d4);
    let rhs = n3 * n4 * (d1 * d2);
    match lhs.cmp(&rhs) {
        Ordering::Greater => Sign::Positive,
        Ordering::Less => Sign::Negative,
        Ordering::Equal => Sign::Zero,
    }
}

/// The orientation's sign by certified double intervals, when they decide it.
fn orient2d_rational_filter(
    a: &[Rational; 2],
    b: &[Rational; 2],
    c: &[Rational; 2],
) -> Option<Sign> {
    use super::rational::enclose_f64 as e;
    orient2d_enclosed(
        &[e(&a[0]), e(&a[1])],
        &[e(&b[0]), e(&b[1])],
        &[e(&c[0]), e(&c[1])],
    )
}

/// The sign of orient(a, b, c) from certified enclosures `(lo, hi)` of the coordinates, when
/// the outward-rounded interval of the determinant excludes zero.
pub fn orient2d_enclosed(
    a: &[(f64, f64); 2],
    b: &[(f64, f64); 2],
    c: &[(f64, f64); 2],
) -> Option<Sign> {
    fn sub((al, ah): (f64, f64), (bl, bh): (f64, f64)) -> (f64, f64) {
        ((al - bh).next_down(), (ah - bl).next_up())
    }
    fn mul((al, ah): (f64, f64), (bl, bh): (f64, f64)) -> (f64, f64) {
        let p = [al * bl, al * bh, ah * bl, ah * bh];
        if p.iter().any(|x| x.is_nan()) {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo.next_down(), hi.next_up())
    }
    let d = sub(
        mul(sub(b[0], a[0]), sub(c[1], a[1])),
        mul(sub(b[1], a[1]), sub(c[0], a[0])),
    );
    if d.0 > 0.0 {
        Some(Sign::Positive)
    } else if d.1 < 0.0 {
        Some(Sign::Negative)
    } else {
        None
    }
}

/// An indexed point set with exact predicates: the interface the sweep, the triangulators and
/// the classifiers below are written against.
pub trait ExactPoints {
    fn len(&self) -> usize;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Orientation of points a, b, c: Positive when counter-clockwise.
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign;
    /// Compare x-coordinates.
    fn cmp_x(&self, a: usize, b: usize) -> Ordering;
    /// Compare y-coordinates.
    fn cmp_y(&self, a: usize, b: usize) -> Ordering;
    /// Positive when point d lies strictly inside the circle through the counter-clockwise
    /// triangle (a, b, c), Zero when on it.
    fn incircle(&self, a: usize, b: usize, c: usize, d: usize) -> Sign;
    /// Lexicographic order: x, then y.
    fn cmp_lex(&self, a: usize, b: usize) -> Ordering {
        self.cmp_x(a, b).then_with(|| self.cmp_y(a, b))
    }
    /// Are the two points equal?
    fn same_point(&self, a: usize, b: usize) -> bool {
        self.cmp_lex(a, b) == Ordering::Equal
    }
    /// All indices in lexicographic order, ties by index.
    fn lex_order(&self) -> Vec<u32> {
        let mut order: Vec<u32> = (0..self.len() as u32).collect();
        order.sort_unstable_by(|&a, &b| self.cmp_lex(a as usize, b as usize).then(a.cmp(&b)));
        order
    }
}

/// Exact doubles in the safe range (see [`f64_in_safe_range`]).
pub struct F64Points<'a>(pub &'a [[f64; 2]]);
/// Integers with |coordinate| < 2^126.
pub struct I128Points<'a>(pub &'a [[i128; 2]]);
/// Big integers.
pub struct BigPoints<'a>(pub &'a [[BigInt; 2]]);
/// Rationals.
pub struct RationalPoints<'a>(pub &'a [[Rational; 2]]);

impl ExactPoints for F64Points<'_> {
    fn len(&self) -> usize {
        self.0.len()
    }
    fn lex_order(&self) -> Vec<u32> {
        // Sort integer keys that order like the doubles (no indirection, no float compares).
        let key = |x: f64| {
            let b = (x + 0.0).to_bits(); // + 0.0 turns -0.0 into +0.0
            if b >> 63 == 1 {
                !b
            } else {
                b | (1 << 63)
            }
        };
        let mut keys: Vec<(u64, u64, u32)> = self
            .0
            .iter()
            .enumerate()
            .map(|(i, p)| (key(p[0]), key(p[1]), i as u32))
            .collect();
        keys.sort_unstable();
        keys.into_iter().map(|k| k.2).collect()
    }
    #[inline]
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        orient2d_f64(self.0[a], self.0[b], self.0[c])
    }
    #[inline]
    fn incircle(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        incircle_f64(self.0[a], self.0[b], self.0[c], self.0[d])
    }
    #[inline]
    fn cmp_x(&self, a: usize, b: usize) -> Ordering {
        self.0[a][0].total_cmp(&self.0[b][0])
    }
    #[inline]
    fn cmp_y(&self, a: usize, b: usize) -> Ordering {
        self.0[a][1].total_cmp(&self.0[b][1])
    }
}

impl ExactPoints for I128Points<'_> {
    fn len(&self) -> usize {
        self.0.len()
    }
    fn lex_order(&self) -> Vec<u32> {
        let mut keys: Vec<(i128, i128, u32)> = self
            .0
            .iter()
            .enumerate()
            .map(|(i, p)| (p[0], p[1], i as u32))
            .collect();
        keys.sort_unstable();
        keys.into_iter().map(|k| k.2).collect()
    }
    #[inline]
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        orient2d_i128(self.0[a], self.0[b], self.0[c])
    }
    fn incircle(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        let big = |i: usize| [BigInt::from(self.0[i][0]), BigInt::from(self.0[i][1])];
        incircle_big(&big(a), &big(b), &big(c), &big(d))
    }
    #[inline]
    fn cmp_x(&self, a: usize, b: usize) -> Ordering {
        self.0[a][0].cmp(&self.0[b][0])
    }
    #[inline]
    fn cmp_y(&self, a: usize, b: usize) -> Ordering {
        self.0[a][1].cmp(&self.0[b][1])
    }
}

impl ExactPoints for BigPoints<'_> {
    fn len(&self) -> usize {
        self.0.len()
    }
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        orient2d_big(&self.0[a], &self.0[b], &self.0[c])
    }
    fn incircle(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        incircle_big(&self.0[a], &self.0[b], &self.0[c], &self.0[d])
    }
    fn cmp_x(&self, a: usize, b: usize) -> Ordering {
        self.0[a][0].cmp(&self.0[b][0])
    }
    fn cmp_y(&self, a: usize, b: usize) -> Ordering {
        self.0[a][1].cmp(&self.0[b][1])
    }
}

impl ExactPoints for RationalPoints<'_> {
    fn len(&self) -> usize {
        self.0.len()
    }
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        orient2d_rational(&self.0[a], &self.0[b], &self.0[c])
    }
    fn incircle(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        // Scale the four points to a common denominator: the sign is unchanged.
        use num_integer::Integer;
        let pts = [a, b, c, d].map(|i| &self.0[i]);
        let mut den = BigInt::from(1);
        for p in &pts {
            for x in p.iter() {
                den = den.lcm(x.denom());
            }
        }
        let int = |p: &[Rational; 2]| p.clone().map(|x| x.numer() * (&den / x.denom()));
        incircle_big(&int(pts[0]), &int(pts[1]), &int(pts[2]), &int(pts[3]))
    }
    fn cmp_x(&self, a: usize, b: usize) -> Ordering {
        self.0[a][0].cmp(&self.0[b][0])
    }
    fn cmp_y(&self, a: usize, b: usize) -> Ordering {
        self.0[a][1].cmp(&self.0[b][1])
    }
}

/// How two closed segments [a, b] and [c, d] (each of positive length) meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentIntersection {
    /// No common point.
    Disjoint,
    /// Exactly one common point, and it is an endpoint of at least one segment: `point` is
    /// such an endpoint (one of the four indices).
    Touch { point: usize },
    /// Exactly one common point, interior to both segments.
    Cross,
    /// Collinear, sharing a segment of positive length.
    Overlap,
}

/// Classify the closed segments [a, b] and [c, d] exactly. Both must have positive length.
pub fn classify_segments<P: ExactPoints + ?Sized>(
    p: &P,
    a: usize,
    b: usize,
    c: usize,
    d: usize,
) -> SegmentIntersection {
    let o1 = p.orient(a, b, c);
    let o2 = p.orient(a, b, d);
    if o1 == Sign::Zero && o2 == Sign::Zero {
        return classify_collinear(p, a, b, c, d);
    }
    if o1 == o2 {
        return SegmentIntersection::Disjoint; // c and d strictly on one side of line ab
    }
    let o3 = p.orient(c, d, a);
    let o4 = p.orient(c, d, b);
    if o3 == o4 {
        // o3 == o4 == Zero would make a, b both on line cd, hence all four collinear, which
        // the first test excludes; so a and b lie strictly on one side of cd.
        return SegmentIntersection::Disjoint;
    }
    // Each segment's endpoints are on opposite sides of (or on) the other's line.
    if o1 == Sign::Zero {
        SegmentIntersection::Touch { point: c }
    } else if o2 == Sign::Zero {
        SegmentIntersection::Touch { point: d }
    } else if o3 == Sign::Zero {
        SegmentIntersection::Touch { point: a }
    } else if o4 == Sign::Zero {
        SegmentIntersection::Touch { point: b }
    } else {
        SegmentIntersection::Cross
    }
}

fn classify_collinear<P: ExactPoints + ?Sized>(
    p: &P,
    a: usize,
    b: usize,
    c: usize,
    d: usize,
) -> SegmentIntersection {
    // On a line, lexicographic order is the order along the line.
    let (lo1, hi1) = if p.cmp_lex(a, b) == Ordering::Greater {
        (b, a)
    } else {
        (a, b)
    };
    let (lo2, hi2) = if p.cmp_lex(c, d) == Ordering::Greater {
        (d, c)
    } else {
        (c, d)
    };
    match (p.cmp_lex(hi1, lo2), p.cmp_lex(hi2, lo1)) {
        (Ordering::Less, _) | (_, Ordering::Less) => SegmentIntersection::Disjoint,
        (Ordering::Equal, _) => SegmentIntersection::Touch { point: hi1 },
        (_, Ordering::Equal) => SegmentIntersection::Touch { point: hi2 },
        _ => SegmentIntersection::Overlap,
    }
}

/// Where a point lies with respect to a closed region.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Containment {
    Outside,
    Boundary,
    Inside,
}

/// Locate point `q` with respect to the closed triangle (a, b, c), either orientation. A
/// degenerate triangle is treated as the union of its sides (no interior).
pub fn point_in_triangle<P: ExactPoints + ?Sized>(
    p: &P,
    a: usize,
    b: usize,
    c: usize,
    q: usize,
) -> Containment {
    let s = p.orient(a, b, c);
    if s == Sign::Zero {
        let on = |u: usize, v: usize| {
            if p.same_point(u, v) {
                p.same_point(u, q)
            } else {
                point_on_segment(p, u, v, q)
            }
        };
        return if on(a, b) || on(b, c) || on(c, a) {
            Containment::Boundary
        } else {
            Containment::Outside
        };
    }
    let o = [p.orient(a, b, q), p.orient(b, c, q), p.orient(c, a, q)];
    if o.iter().any(|&x| x == s.negate()) {
        Containment::Outside
    } else if o.contains(&Sign::Zero) {
        Containment::Boundary
    } else {
        Containment::Inside
    }
}

/// Is point q on the closed segment [u, v] (u != v)?
pub fn point_on_segment<P: ExactPoints + ?Sized>(p: &P, u: usize, v: usize, q: usize) -> bool {
    if p.orient(u, v, q) != Sign::Zero {
        return false;
    }
    let (lo, hi) = if p.cmp_lex(u, v) == Ordering::Greater {
        (v, u)
    } else {
        (u, v)
    };
    p.cmp_lex(lo, q) != Ordering::Greater && p.cmp_lex(q, hi) != Ordering::Greater
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `pow2` is the exact power of two on the whole normal range, and `rational_as_safe_f64`
    /// gives back exactly the rational it was handed (checked through `from_f64_exact`, an
    /// independent bit-level conversion) or refuses; in particular dyadics at both ends of
    /// robust's safe range and odd numerators of exactly 53 bits.
    #[test]
    fn safe_doubles_are_the_rationals_themselves() {
        use crate::exact::rational::from_f64_exact;
        use num_bigint::BigInt;
        for e in -1022..=1023 {
            let x = pow2(e).unwrap();
            let want = if e >= 0 {
                Rational::from_integer(BigInt::from(1) << e as usize)
            } else {
                Rational::new(1.into(), BigInt::from(1) << (-e) as usize)
            };
            assert_eq!(from_f64_exact(x).unwrap(), want, "2^{e}");
        }
        assert_eq!(pow2(-1023), None);
        assert_eq!(pow2(1024), None);
        let odd53: BigInt = (BigInt::from(1) << 53usize) - 1;
        for (n, d) in [
            (odd53.clone(), 120usize),
            (-odd53.clone(), 67),
            (odd53.clone() << 60usize, 120),
            (BigInt::from(3), 100),
            (BigInt::from(-5) << 99usize, 0),
            (BigInt::from(1) << 119usize, 119),
        ] {
            let q = Rational::new(n.clone(), BigInt::from(1) << d);
            if let Some(x) = rational_as_safe_f64(&q) {
                assert_eq!(from_f64_exact(x).unwrap(), q, "{n}/2^{d}");
            }
        }
        // 53 odd bits at 2^-67 is an exact double in range: it must be taken, exactly.
        let q = Rational::new(odd53.clone(), BigInt::from(1) << 67usize);
        assert_eq!(
            from_f64_exact(rational_as_safe_f64(&q).unwrap()).unwrap(),
            q
        );
        // 54 odd bits or a non-dyadic denominator: refused, never rounded.
        let q54 = Rational::new(
            (BigInt::from(1) << 54usize) - BigInt::from(1),
            BigInt::from(1) << 3usize,
        );
        assert_eq!(rational_as_safe_f64(&q54), None);
        assert_eq!(
            rational_as_safe_f64(&Rational::new(1.into(), 3.into())),
            None
        );
    }

    /// Rational orientation beyond the filter: collinear points with 200-bit denominators
    /// (the filter cannot decide them) are exactly collinear, and moving one by 2^-300 gives
    /// the sign a direct rational computation gives.
    #[test]
    fn rational_orientation_decides_what_the_filter_cannot() {
        use num_bigint::BigInt;
        let big = BigInt::from(3).pow(127);
        let q = |n: i64, d: &BigInt| Rational::new(BigInt::from(n) * d + 1, d.clone());
        // a, b, c on the line y = 2x + 1/d·(…): points (t, 2t + k) with rational t.
        let t = |k: i64| q(k, &big);
        let line = |x: &Rational| -> Rational {
            x * Rational::from_integer(2.into()) + Rational::new(1.into(), 7.into())
        };
        let pts: Vec<[Rational; 2]> = [1, 5, 9]
            .iter()
            .map(|&k| {
                let x = t(k);
                [x.clone(), line(&x)]
            })
            .collect();
        assert!(orient2d_rational_filter(&pts[0], &pts[1], &pts[2]).is_none());
        assert_eq!(orient2d_rational(&pts[0], &pts[1], &pts[2]), Sign::Zero);
        let eps = Rational::new(1.into(), BigInt::from(2).pow(300));
        for (shift, want) in [(eps.clone(), Sign::Positive), (-eps, Sign::Negative)] {
            let c = [pts[2][0].clone(), &pts[2][1] + &shift];
            let d = (&pts[1][0] - &pts[0][0]) * (&c[1] - &pts[0][1])
                - (&pts[1][1] - &pts[0][1]) * (&c[0] - &pts[0][0]);
            assert_eq!(Sign::of(d), want);
            assert_eq!(orient2d_rational(&pts[0], &pts[1], &c), want);
        }
    }

    fn pts(v: &[[i128; 2]]) -> Vec<[i128; 2]> {
        v.to_vec()
    }

    #[test]
    fn segment_cases() {
        use SegmentIntersection::*;
        let v = pts(&[
            [0, 0],
            [4, 4],
            [0, 4],
            [4, 0],
            [2, 2],
            [6, 6],
            [8, 8],
            [5, 5],
            [1, 0],
        ]);
        let p = I128Points(&v);
        assert_eq!(classify_segments(&p, 0, 1, 2, 3), Cross);
        assert_eq!(classify_segments(&p, 0, 4, 2, 3), Touch { point: 4 });
        assert_eq!(classify_segments(&p, 0, 1, 4, 5), Overlap);
        assert_eq!(classify_segments(&p, 0, 1, 1, 5), Touch { point: 1 });
        assert_eq!(classify_segments(&p, 0, 1, 5, 6), Disjoint);
        assert_eq!(classify_segments(&p, 0, 4, 7, 6), Disjoint);
        assert_eq!(classify_segments(&p, 0, 8, 2, 3), Disjoint);
        assert_eq!(classify_segments(&p, 2, 3, 0, 8), Disjoint);
    }

    #[test]
    fn representations_agree() {
        // The same configuration in every representation gives the same orientation.
        let mut s = 12345u64;
        for _ in 0..2000 {
            let mut v = [[0i128; 2]; 3];
            for p in v.iter_mut() {
                for c in p.iter_mut() {
                    s = s
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    *c = ((s >> 33) % 7) as i128 - 3;
                }
            }
            let i = I128Points(&v).orient(0, 1, 2);
            let f: Vec<[f64; 2]> = v.iter().map(|p| [p[0] as f64, p[1] as f64]).collect();
            let b: Vec<[BigInt; 2]> = v.iter().map(|p| [p[0].into(), p[1].into()]).collect();
            let r: Vec<[Rational; 2]> = v
                .iter()
                .map(|p| {
                    [
                        Rational::from_integer(p[0].into()),
                        Rational::from_integer(p[1].into()),
                    ]
                })
                .collect();
            assert_eq!(F64Points(&f).orient(0, 1, 2), i);
            assert_eq!(BigPoints(&b).orient(0, 1, 2), i);
            assert_eq!(RationalPoints(&r).orient(0, 1, 2), i);
        }
    }

    #[test]
    fn wide_products_match_big_integers() {
        let mut s = 5u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s
        };
        for _ in 0..20000 {
            let a = ((next() as u128) << 64 | next() as u128) >> (next() % 128);
            let b = ((next() as u128) << 64 | next() as u128) >> (next() % 128);
            let (hi, lo) = mul_u128(a, b);
            let want = num_bigint::BigUint::from(a) * num_bigint::BigUint::from(b);
            let got = (num_bigint::BigUint::from(hi) << 128u32) + num_bigint::BigUint::from(lo);
            assert_eq!(got, want);
        }
        let m: i128 = (1 << 126) - 1;
        for _ in 0..20000 {
            let mut v = [[0i128; 2]; 3];
            for p in v.iter_mut() {
                for c in p.iter_mut() {
                    let r =
                        (((next() as u128) << 64 | next() as u128) >> (next() % 128 + 2)) as i128;
                    *c = if next() % 2 == 0 {
                        r.min(m)
                    } else {
                        -(r.min(m))
                    };
                }
            }
            if next() % 4 == 0 {
                // Exactly collinear: c = a + k (b - a) when it stays in range.
                let k = (next() % 3) as i128;
                let c = [
                    v[0][0] / 4 + k * (v[1][0] / 4 - v[0][0] / 4),
                    v[0][1] / 4 + k * (v[1][1] / 4 - v[0][1] / 4),
                ];
                v = [[v[0][0] / 4, v[0][1] / 4], [v[1][0] / 4, v[1][1] / 4], c];
            }
            let b: Vec<[BigInt; 2]> = v.iter().map(|p| [p[0].into(), p[1].into()]).collect();
            assert_eq!(
                I128Points(&v).orient(0, 1, 2),
                BigPoints(&b).orient(0, 1, 2),
                "{v:?}"
            );
        }
    }

    #[test]
    fn incircle_representations_agree() {
        let mut s = 77u64;
        let mut zeros = 0;
        for _ in 0..5000 {
            let mut v = [[0i128; 2]; 4];
            for p in v.iter_mut() {
                for c in p.iter_mut() {
                    s = s
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    *c = ((s >> 33) % 9) as i128 - 4;
                }
            }
            let f: Vec<[f64; 2]> = v.iter().map(|p| [p[0] as f64, p[1] as f64]).collect();
            let b: Vec<[BigInt; 2]> = v.iter().map(|p| [p[0].into(), p[1].into()]).collect();
            let r: Vec<[Rational; 2]> = v
                .iter()
                .map(|p| {
                    [
                        Rational::new(p[0].into(), 3.into()),
                        Rational::new(p[1].into(), 3.into()),
                    ]
                })
                .collect();
            let want = F64Points(&f).incircle(0, 1, 2, 3);
            zeros += (want == Sign::Zero) as usize;
            assert_eq!(I128Points(&v).incircle(0, 1, 2, 3), want);
            assert_eq!(BigPoints(&b).incircle(0, 1, 2, 3), want);
            assert_eq!(RationalPoints(&r).incircle(0, 1, 2, 3), want);
        }
        assert!(zeros > 100, "degenerate cases exercised: {zeros}");
        // The unit square's corners are cocircular; its centre is inside.
        let sq = [[0, 0], [2, 0], [2, 2], [0, 2], [1, 1]];
        assert_eq!(I128Points(&sq).incircle(0, 1, 2, 3), Sign::Zero);
        assert_eq!(I128Points(&sq).incircle(0, 1, 2, 4), Sign::Positive);
    }

    #[test]
    fn triangle_containment() {
        let v = pts(&[[0, 0], [4, 0], [0, 4], [1, 1], [2, 2], [3, 3], [0, 2]]);
        let p = I128Points(&v);
        assert_eq!(point_in_triangle(&p, 0, 1, 2, 3), Containment::Inside);
        assert_eq!(point_in_triangle(&p, 0, 1, 2, 4), Containment::Boundary);
        assert_eq!(point_in_triangle(&p, 0, 1, 2, 5), Containment::Outside);
        assert_eq!(point_in_triangle(&p, 0, 2, 1, 3), Containment::Inside);
        assert_eq!(point_in_triangle(&p, 0, 1, 2, 0), Containment::Boundary);
        assert!(point_on_segment(&p, 0, 2, 6));
        assert!(!point_on_segment(&p, 0, 1, 6));
    }
}

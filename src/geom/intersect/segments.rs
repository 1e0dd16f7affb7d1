//! Segments on the rational rung: [`segment_segment`] (the common points of two closed
//! segments, exactly, as a [`SegmentSegment`]) and [`segment_vertical_crossing`].

use crate::exact::rational as rat;
use crate::exact::Rational;
use crate::geom::curve::{dot, sub, QPoint};
use num_bigint::BigInt;
use num_traits::Zero;
use std::cmp::Ordering;

/// How two closed segments with rational endpoints meet, with the common points (rational).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SegmentSegment {
    NoIntersect,
    /// One common point that is an endpoint of at least one segment (including a segment of
    /// length zero lying on the other).
    Touch(QPoint),
    /// One common point, interior to both segments: a proper crossing.
    OneIntersect(QPoint),
    /// Collinear with a common sub-segment of positive length, its ends ordered along the
    /// first segment (along the second when the first has length zero, which cannot overlap).
    Overlapping(QPoint, QPoint),
}

// Through `exact::rational` (cross-cancelling products, Henrici sums, Lehmer gcd).
fn cross(u: &QPoint, v: &QPoint) -> Rational {
    rat::sub(&rat::mul(&u[0], &v[1]), &rat::mul(&u[1], &v[0]))
}

/// `p + t·d`.
fn at(p: &QPoint, d: &QPoint, t: &Rational) -> QPoint {
    [
        rat::add(&p[0], &rat::mul(t, &d[0])),
        rat::add(&p[1], &rat::mul(t, &d[1])),
    ]
}

/// The closed segments [p, q] and [r, s] (either may have length zero), exactly.
pub fn segment_segment(p: &QPoint, q: &QPoint, r: &QPoint, s: &QPoint) -> SegmentSegment {
    let (zero, one) = (Rational::zero(), Rational::from_integer(BigInt::from(1)));
    let unit = |t: &Rational| *t >= zero && *t <= one;
    let d1 = sub(q, p);
    let d2 = sub(s, r);
    let w = sub(r, p);
    let den = cross(&d1, &d2);
    if !den.is_zero() {
        // p + t d1 = r + u d2: t = (w × d2)/(d1 × d2), u = (w × d1)/(d1 × d2).
        let t = cross(&w, &d2) / &den;
        let u = cross(&w, &d1) / &den;
        if !unit(&t) || !unit(&u) {
            return SegmentSegment::NoIntersect;
        }
        let end = |x: &Rational| x.is_zero() || *x == one;
        let point = at(p, &d1, &t);
        return if end(&t) || end(&u) {
            SegmentSegment::Touch(point)
        } else {
            SegmentSegment::OneIntersect(point)
        };
    }
    // Parallel (or a zero-length segment): they meet only if collinear.
    let l1 = dot(&d1, &d1);
    let l2 = dot(&d2, &d2);
    match (l1.is_zero(), l2.is_zero()) {
        (true, true) => {
            if p == r {
                SegmentSegment::Touch(p.clone())
            } else {
                SegmentSegment::NoIntersect
            }
        }
        // A point against a segment: on it iff collinear with a parameter in [0, 1].
        (true, false) => {
            let wp = sub(p, r);
            if cross(&wp, &d2).is_zero() && unit(&(dot(&wp, &d2) / &l2)) {
                SegmentSegment::Touch(p.clone())
            } else {
                SegmentSegment::NoIntersect
            }
        }
        (false, true) => {
            if cross(&w, &d1).is_zero() && unit(&(dot(&w, &d1) / &l1)) {
                SegmentSegment::Touch(r.clone())
            } else {
                SegmentSegment::NoIntersect
            }
        }
        (false, false) => {
            if !cross(&w, &d1).is_zero() {
                return SegmentSegment::NoIntersect; // parallel lines, distinct
            }
            // Collinear: [r, s] is [tr, ts] in p → q's parameter; intersect with [0, 1].
            let tr = dot(&w, &d1) / &l1;
            let ts = dot(&sub(s, p), &d1) / &l1;
            let (lo, hi) = if tr <= ts { (tr, ts) } else { (ts, tr) };
            let lo = lo.max(zero);
            let hi = hi.min(one);
            match lo.cmp(&hi) {
                Ordering::Greater => SegmentSegment::NoIntersect,
                Ordering::Equal => SegmentSegment::Touch(at(p, &d1, &lo)),
                Ordering::Less => SegmentSegment::Overlapping(at(p, &d1, &lo), at(p, &d1, &hi)),
            }
        }
    }
}

/// The segment [p, q] on the vertical line x = c: the y-value(s) (one point, or the whole
/// segment's two endpoints when it is vertical on the line).
pub fn segment_vertical_crossing(p: &QPoint, q: &QPoint, c: &Rational) -> Vec<Rational> {
    let (lo, hi) = if p[0] <= q[0] { (p, q) } else { (q, p) };
    if *c < lo[0] || *c > hi[0] {
        return Vec::new();
    }
    if lo[0] == hi[0] {
        let mut ys = vec![p[1].clone(), q[1].clone()];
        ys.sort();
        return ys;
    }
    let t = (c - &lo[0]) / (&hi[0] - &lo[0]);
    vec![&lo[1] + t * (&hi[1] - &lo[1])]
}

//! Exact point–segment and segment–segment distances, and a certified double within-test,
//! kept apart from the fields that use them.

use super::funnel::{self, dot, sub};
use crate::exact::{NonNegative, Rational};
use crate::geom::curve::QPoint;

/// Squared distance from p to the closed segment [a, b].
pub fn point_segment_dist2(p: &QPoint, a: &QPoint, b: &QPoint) -> Rational {
    point_segment_nn(p, a, b).into_inner()
}

/// [`point_segment_dist2`] as a [`NonNegative`], whose root cannot fail.
fn point_segment_nn(p: &QPoint, a: &QPoint, b: &QPoint) -> NonNegative {
    funnel::dist2_nn(p, &closest_on_segment(p, a, b))
}

/// [`point_segment_dist2`] without building the foot point: `|p − a|²` or `|p − b|²` beyond
/// the ends, else `cross(b − a, p − a)² / |b − a|²` (Lagrange's identity: the same rational).
pub(super) fn point_segment_dist2_direct(p: &QPoint, a: &QPoint, b: &QPoint) -> NonNegative {
    let d = sub(b, a);
    let w = sub(p, a);
    let s = dot(&w, &d);
    let zero = Rational::from_integer(0.into());
    let Some(l2) = NonNegative::square_sum(&d[0], &d[1]).positive() else {
        return NonNegative::square_sum(&w[0], &w[1]); // a = b
    };
    if s <= zero {
        return NonNegative::square_sum(&w[0], &w[1]);
    }
    if s >= *l2.get() {
        return funnel::dist2_nn(p, b);
    }
    let cross = &d[0] * &w[1] - &d[1] * &w[0];
    NonNegative::square(&cross).div_positive(&l2)
}

/// The point of [a, b] nearest to p (rational).
pub fn closest_on_segment(p: &QPoint, a: &QPoint, b: &QPoint) -> QPoint {
    let d = sub(b, a);
    let l2 = dot(&d, &d);
    let zero = Rational::from_integer(0.into());
    if l2 == zero {
        return a.clone();
    }
    let t = dot(&sub(p, a), &d) / &l2;
    if t <= zero {
        a.clone()
    } else if t >= Rational::from_integer(1.into()) {
        b.clone()
    } else {
        [&a[0] + &t * &d[0], &a[1] + &t * &d[1]]
    }
}

/// Is the point p (doubles, exact) certainly at distance² below `c2_lo` from the segment
/// with end enclosures `a`, `b`? A point of the segment at a parameter t ∈ [0, 1] chosen in
/// doubles (the nearest, approximately) is enclosed exactly (`a + t(b − a)` in `iv`), and the
/// certified upper bound of its distance² to p is compared (`proofs/double-filters.md`).
pub(crate) fn within_segment_f64(
    p: &[f64; 2],
    a: &[(f64, f64); 2],
    b: &[(f64, f64); 2],
    c2_lo: f64,
) -> bool {
    use crate::exact::oneroot::iv;
    let am = [(a[0].0 + a[0].1) / 2.0, (a[1].0 + a[1].1) / 2.0];
    let bm = [(b[0].0 + b[0].1) / 2.0, (b[1].0 + b[1].1) / 2.0];
    let d = [bm[0] - am[0], bm[1] - am[1]];
    let l2 = d[0] * d[0] + d[1] * d[1];
    // Any t in [0, 1] gives a point of the segment; the nearest in doubles is best.
    let t = if l2 > 0.0 {
        (((p[0] - am[0]) * d[0] + (p[1] - am[1]) * d[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if !t.is_finite() {
        return false;
    }
    let q = [0, 1].map(|k| iv::add(a[k], iv::mul((t, t), iv::sub(b[k], a[k]))));
    let (ex, ey) = (iv::sub((p[0], p[0]), q[0]), iv::sub((p[1], p[1]), q[1]));
    iv::add(iv::mul(ex, ex), iv::mul(ey, ey)).1 < c2_lo
}

/// The squared distance between two closed rational segments and a point of [a, b] where it is
/// attained (disjoint segments: the closest pair has an endpoint of one of them).
pub(super) fn segment_distance_exact(
    a: &QPoint,
    b: &QPoint,
    c: &QPoint,
    d: &QPoint,
) -> (NonNegative, QPoint) {
    use crate::geom::curve::{segment_segment, SegmentSegment};
    match segment_segment(a, b, c, d) {
        SegmentSegment::Touch(x) | SegmentSegment::OneIntersect(x) => (NonNegative::zero(), x),
        SegmentSegment::Overlapping(x, _) => (NonNegative::zero(), x),
        SegmentSegment::NoIntersect => {
            let first = (point_segment_nn(a, c, d), a.clone());
            let rest = [
                (point_segment_nn(b, c, d), b.clone()),
                {
                    let x = closest_on_segment(c, a, b);
                    (funnel::dist2_nn(c, &x), x)
                },
                {
                    let x = closest_on_segment(d, a, b);
                    (funnel::dist2_nn(d, &x), x)
                },
            ];
            // The first of the least (as `min_by` would pick), over four candidates.
            rest.into_iter()
                .fold(first, |best, o| if o.0 < best.0 { o } else { best })
        }
    }
}

//! Rational segment–segment intersection with points (`geom::curve::segment_segment`),
//! checked against the index-based classifier of `exact::predicates` (a separate algorithm:
//! orientation signs only) and by exact membership of the reported points.

use num_bigint::BigInt;
use proptest::prelude::*;
use vigil::exact::predicates::{
    classify_segments, orient2d_rational, RationalPoints, SegmentIntersection,
};
use vigil::exact::{Rational, Sign};
use vigil::geom::curve::{segment_segment, QPoint, SegmentSegment};

fn pt(x: i64, y: i64) -> QPoint {
    [
        Rational::from_integer(BigInt::from(x)),
        Rational::from_integer(BigInt::from(y)),
    ]
}

/// Is x on the closed segment [a, b]? (Collinear and inside the bounding box.)
fn on_segment(x: &QPoint, a: &QPoint, b: &QPoint) -> bool {
    let within = |i: usize| {
        let (lo, hi) = if a[i] <= b[i] {
            (&a[i], &b[i])
        } else {
            (&b[i], &a[i])
        };
        &x[i] >= lo && &x[i] <= hi
    };
    orient2d_rational(a, b, x) == Sign::Zero && within(0) && within(1)
}

fn is_end(x: &QPoint, ends: [&QPoint; 4]) -> bool {
    ends.contains(&x)
}

#[test]
fn hand_made_cases() {
    let s = |a: (i64, i64), b: (i64, i64), c: (i64, i64), d: (i64, i64)| {
        segment_segment(&pt(a.0, a.1), &pt(b.0, b.1), &pt(c.0, c.1), &pt(d.0, d.1))
    };
    assert_eq!(
        s((0, 0), (2, 2), (0, 2), (2, 0)),
        SegmentSegment::OneIntersect(pt(1, 1))
    );
    assert_eq!(
        s((0, 0), (2, 2), (1, 1), (5, 0)),
        SegmentSegment::Touch(pt(1, 1))
    );
    assert_eq!(
        s((0, 0), (2, 0), (2, 0), (3, 5)),
        SegmentSegment::Touch(pt(2, 0))
    );
    assert_eq!(
        s((0, 0), (2, 0), (3, 0), (5, 0)),
        SegmentSegment::NoIntersect
    );
    assert_eq!(
        s((0, 0), (2, 0), (2, 0), (5, 0)),
        SegmentSegment::Touch(pt(2, 0))
    );
    assert_eq!(
        s((0, 0), (4, 0), (5, 0), (1, 0)),
        SegmentSegment::Overlapping(pt(1, 0), pt(4, 0))
    );
    assert_eq!(
        s((4, 0), (0, 0), (1, 0), (5, 0)),
        SegmentSegment::Overlapping(pt(4, 0), pt(1, 0))
    );
    assert_eq!(
        s((0, 0), (2, 0), (0, 1), (2, 1)),
        SegmentSegment::NoIntersect
    );
    // Zero-length segments.
    assert_eq!(
        s((1, 0), (1, 0), (0, 0), (2, 0)),
        SegmentSegment::Touch(pt(1, 0))
    );
    assert_eq!(
        s((0, 0), (2, 0), (3, 0), (3, 0)),
        SegmentSegment::NoIntersect
    );
    assert_eq!(
        s((3, 3), (3, 3), (3, 3), (3, 3)),
        SegmentSegment::Touch(pt(3, 3))
    );
    assert_eq!(
        s((3, 3), (3, 3), (3, 4), (3, 4)),
        SegmentSegment::NoIntersect
    );
    // A crossing at a non-integer point.
    let half = Rational::new(BigInt::from(1), BigInt::from(2));
    assert_eq!(
        s((0, 0), (1, 0), (0, -1), (1, 1)),
        SegmentSegment::OneIntersect([half, Rational::from_integer(BigInt::from(0))])
    );
}

fn small() -> impl Strategy<Value = (i64, i64)> {
    (-4i64..=4, -4i64..=4)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn agrees_with_the_orientation_classifier(a in small(), b in small(), c in small(), d in small()) {
        let pts = [pt(a.0, a.1), pt(b.0, b.1), pt(c.0, c.1), pt(d.0, d.1)];
        let got = segment_segment(&pts[0], &pts[1], &pts[2], &pts[3]);
        let ends = [&pts[0], &pts[1], &pts[2], &pts[3]];
        // Every reported point lies on both segments, exactly.
        let on_both = |x: &QPoint| on_segment(x, &pts[0], &pts[1]) && on_segment(x, &pts[2], &pts[3]);
        match &got {
            SegmentSegment::NoIntersect => {}
            SegmentSegment::Touch(x) => {
                prop_assert!(on_both(x));
                prop_assert!(is_end(x, ends));
            }
            SegmentSegment::OneIntersect(x) => {
                prop_assert!(on_both(x));
                prop_assert!(!is_end(x, ends));
            }
            SegmentSegment::Overlapping(x, y) => {
                prop_assert!(on_both(x) && on_both(y) && x != y);
                // Ordered along the first segment.
                let d = [&pts[1][0] - &pts[0][0], &pts[1][1] - &pts[0][1]];
                let along = |z: &QPoint| &d[0] * &z[0] + &d[1] * &z[1];
                prop_assert!(along(x) < along(y));
            }
        }
        if pts[0] != pts[1] && pts[2] != pts[3] {
            let want = classify_segments(&RationalPoints(&pts), 0, 1, 2, 3);
            let same = matches!(
                (&got, want),
                (SegmentSegment::NoIntersect, SegmentIntersection::Disjoint)
                    | (SegmentSegment::Touch(_), SegmentIntersection::Touch { .. })
                    | (SegmentSegment::OneIntersect(_), SegmentIntersection::Cross)
                    | (SegmentSegment::Overlapping(..), SegmentIntersection::Overlap)
            );
            prop_assert!(same, "{got:?} vs {want:?}");
            if let (SegmentSegment::Touch(x), SegmentIntersection::Touch { point }) = (&got, want) {
                prop_assert_eq!(x, &pts[point]);
            }
        }
        // Swapping the two segments gives the same common set.
        let swapped = segment_segment(&pts[2], &pts[3], &pts[0], &pts[1]);
        let same_set = match (&got, &swapped) {
            (SegmentSegment::NoIntersect, SegmentSegment::NoIntersect) => true,
            (SegmentSegment::Touch(x), SegmentSegment::Touch(y))
            | (SegmentSegment::OneIntersect(x), SegmentSegment::OneIntersect(y)) => x == y,
            (SegmentSegment::Overlapping(a, b), SegmentSegment::Overlapping(c, d)) => {
                (a == c && b == d) || (a == d && b == c)
            }
            _ => false,
        };
        prop_assert!(same_set, "{got:?} vs swapped {swapped:?}");
    }
}

//! Exact curve primitives: degenerate configurations decided exactly, and intersection points
//! that lie exactly on both curves.

use num_bigint::BigInt;
use proptest::prelude::*;
use vigil::exact::{Rational, Sign, SqrtSum};
use vigil::geom::curve::{
    circle_circle, line_circle, segment_circle, vertical_crossings, Circle, CircleCircle,
    LineCircle, QPoint, RootPoint,
};

fn q(n: i64) -> Rational {
    Rational::from_integer(BigInt::from(n))
}
fn pt(x: i64, y: i64) -> QPoint {
    [q(x), q(y)]
}
fn circle(x: i64, y: i64, r: SqrtSum) -> Circle {
    Circle::new(pt(x, y), r).unwrap()
}
fn int(n: i64) -> SqrtSum {
    SqrtSum::from_integer(n)
}
fn root(n: i64) -> SqrtSum {
    SqrtSum::sqrt(&q(n)).unwrap()
}

fn on(p: &RootPoint, c: &Circle) -> bool {
    p.side_of_circle(c) == Sign::Zero
}

fn is_point(p: &RootPoint, x: i64, y: i64) -> bool {
    p.same_point(&RootPoint::from_rational(&pt(x, y)))
}

#[test]
fn tangent_circles_internal_and_external() {
    match circle_circle(&circle(0, 0, int(1)), &circle(2, 0, int(1))) {
        CircleCircle::Tangent(p) => assert!(is_point(&p, 1, 0)),
        other => panic!("external tangency: {other:?}"),
    }
    match circle_circle(&circle(0, 0, int(2)), &circle(1, 0, int(1))) {
        CircleCircle::Tangent(p) => assert!(is_point(&p, 2, 0)),
        other => panic!("internal tangency: {other:?}"),
    }
    // Tangency with square-root radii: |c1 c2| = √2 + √8 = 3√2 exactly.
    match circle_circle(&circle(0, 0, root(2)), &circle(3, 3, root(8))) {
        CircleCircle::Tangent(p) => assert!(is_point(&p, 1, 1)),
        other => panic!("tangency with radicals: {other:?}"),
    }
    // Just apart / just overlapping.
    assert!(matches!(
        circle_circle(&circle(0, 0, int(1)), &circle(3, 0, int(1))),
        CircleCircle::NoIntersect
    ));
    assert!(matches!(
        circle_circle(&circle(0, 0, int(1)), &circle(1, 0, int(1))),
        CircleCircle::TwoIntersects(..)
    ));
}

#[test]
fn concentric_circles() {
    assert!(matches!(
        circle_circle(&circle(1, 2, root(3)), &circle(1, 2, root(3))),
        CircleCircle::Overlapping
    ));
    // √12 = 2√3: the same circle written differently.
    assert!(matches!(
        circle_circle(&circle(1, 2, root(12)), &circle(1, 2, root(3) + root(3))),
        CircleCircle::Overlapping
    ));
    assert!(matches!(
        circle_circle(&circle(1, 2, int(1)), &circle(1, 2, int(2))),
        CircleCircle::NoIntersect
    ));
}

#[test]
fn a_circle_through_a_segment_endpoint() {
    let c = circle(0, 0, int(5));
    match segment_circle(&pt(3, 4), &pt(6, 8), &c) {
        LineCircle::OneIntersect(p) => assert!(is_point(&p, 3, 4)),
        other => panic!("{other:?}"),
    }
    // The same line as a whole meets the circle twice, at (−3, −4) and (3, 4), in order.
    match line_circle(&pt(3, 4), &pt(6, 8), &c) {
        LineCircle::TwoIntersects(a, b) => assert!(is_point(&a, -3, -4) && is_point(&b, 3, 4)),
        other => panic!("{other:?}"),
    }
    // A tangent segment: y = 5 touches at (0, 5).
    match segment_circle(&pt(-2, 5), &pt(4, 5), &c) {
        LineCircle::Tangent(p) => assert!(is_point(&p, 0, 5)),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        segment_circle(&pt(-2, 6), &pt(4, 6), &c),
        LineCircle::NoIntersect
    ));
    // A segment inside the circle does not reach it.
    assert!(matches!(
        segment_circle(&pt(-1, 0), &pt(1, 0), &c),
        LineCircle::NoIntersect
    ));
}

#[test]
fn three_circles_through_one_point() {
    let (c1, c2, c3) = (
        circle(0, 0, int(5)),
        circle(6, 0, int(5)),
        circle(0, 8, int(5)),
    );
    let CircleCircle::TwoIntersects(a, b) = circle_circle(&c1, &c2) else {
        panic!("two points")
    };
    // (3, 4) is on all three; (3, −4) is not on the third.
    let common: Vec<&RootPoint> = [&a, &b].into_iter().filter(|p| on(p, &c3)).collect();
    assert_eq!(common.len(), 1);
    assert!(is_point(common[0], 3, 4));
    // The first point is left of c1 → c2, i.e. the upper one.
    assert!(is_point(&a, 3, 4) && is_point(&b, 3, -4));
}

#[test]
fn square_root_radii_meet_exactly() {
    // Radius 3√17 − √2 (≈ 10.955) against √5 centred at (10, 3) (distance √109 ≈ 10.44, so
    // they cross): the points have nested radicals.
    let r1 = root(17).mul_rational(&q(3)) - root(2);
    let (c1, c2) = (circle(0, 0, r1), circle(10, 3, root(5)));
    match circle_circle(&c1, &c2) {
        CircleCircle::TwoIntersects(a, b) => {
            for p in [&a, &b] {
                assert!(on(p, &c1) && on(p, &c2), "exactly on both circles");
            }
            assert!(!a.same_point(&b));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn vertical_lines() {
    let c = circle(0, 0, int(5));
    let ys = vertical_crossings(&c, &q(3));
    assert_eq!(ys.len(), 2);
    assert_eq!(ys[0].cmp_rational(&q(-4)), std::cmp::Ordering::Equal);
    assert_eq!(ys[1].cmp_rational(&q(4)), std::cmp::Ordering::Equal);
    assert_eq!(vertical_crossings(&c, &q(5)).len(), 1);
    assert!(vertical_crossings(&c, &q(6)).is_empty());
    let (lo, hi) = c.x_extremes();
    assert_eq!((lo, hi), (int(-5), int(5)));
}

fn rat() -> impl Strategy<Value = i64> {
    -20i64..20
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn intersection_points_lie_on_both_curves(
        (x1, y1, x2, y2) in (rat(), rat(), rat(), rat()),
        (r1, s1, r2, s2) in (1i64..15, 1i64..30, 1i64..15, 1i64..30),
        (px, py, qx, qy) in (rat(), rat(), rat(), rat()),
    ) {
        // Radii r + √s: both K1 values.
        let c1 = circle(x1, y1, int(r1) + root(s1));
        let c2 = circle(x2, y2, int(r2) + root(s2));
        if let CircleCircle::TwoIntersects(a, b) = circle_circle(&c1, &c2) {
            for p in [&a, &b] {
                prop_assert!(on(p, &c1) && on(p, &c2));
            }
            // The first is left of c1 → c2, the second right.
            prop_assert_eq!(a.orient(&c1.center, &c2.center).mul(b.orient(&c1.center, &c2.center)), Sign::Negative);
        }
        if (px, py) != (qx, qy) {
            let (p, qq) = (pt(px, py), pt(qx, qy));
            match line_circle(&p, &qq, &c1) {
                LineCircle::TwoIntersects(a, b) => {
                    prop_assert!(on(&a, &c1) && on(&b, &c1));
                    prop_assert_eq!(a.orient(&p, &qq), Sign::Zero);
                    prop_assert_eq!(b.orient(&p, &qq), Sign::Zero);
                    prop_assert_eq!(vigil::geom::curve::cmp_along(&p, &qq, &a, &b), std::cmp::Ordering::Less);
                }
                LineCircle::Tangent(a) | LineCircle::OneIntersect(a) => {
                    prop_assert!(on(&a, &c1));
                    prop_assert_eq!(a.orient(&p, &qq), Sign::Zero);
                }
                LineCircle::NoIntersect => {}
            }
        }
    }

    /// A line through the centre takes the radicand-free branch (c ± R d/|d|): its points
    /// must still lie exactly on both curves, in order along the line, and a segment must
    /// keep exactly those with parameter in [0, 1].
    #[test]
    fn lines_through_the_centre_meet_without_a_radicand(
        (x, y) in (rat(), rat()),
        (r, s) in (1i64..15, 2i64..30),
        (dx, dy) in (rat(), rat()),
        (k0, k1) in (-3i64..3, -3i64..3),
    ) {
        prop_assume!((dx, dy) != (0, 0) && k0 != k1);
        let c = circle(x, y, int(r) + root(s));
        let (p, qq) = (pt(x + k0 * dx, y + k0 * dy), pt(x + k1 * dx, y + k1 * dy));
        match line_circle(&p, &qq, &c) {
            LineCircle::TwoIntersects(a, b) => {
                for m in [&a, &b] {
                    prop_assert!(on(m, &c));
                    prop_assert_eq!(m.orient(&p, &qq), Sign::Zero);
                    prop_assert!(m.gamma.is_zero());
                }
                prop_assert_eq!(vigil::geom::curve::cmp_along(&p, &qq, &a, &b), std::cmp::Ordering::Less);
            }
            other => prop_assert!(false, "a line through the centre: {:?}", other),
        }
        // |k|·|d| against R, exactly (R² = (r + √s)²).
        let beyond = |k: i64| {
            SqrtSum::from_rational(q(k * k * (dx * dx + dy * dy))).cmp(&(&c.radius * &c.radius))
        };
        use std::cmp::Ordering::{Greater, Less};
        let got = match segment_circle(&p, &qq, &c) {
            LineCircle::TwoIntersects(a, b) => vec![a, b],
            LineCircle::OneIntersect(a) | LineCircle::Tangent(a) => vec![a],
            LineCircle::NoIntersect => vec![],
        };
        // Independent count: the circle points are at k = ±R/|d|; each is in the segment iff
        // lo <= k <= hi.
        let (lo, hi) = (k0.min(k1), k0.max(k1));
        let minus = lo < 0 && beyond(lo) != Less && (hi >= 0 || beyond(hi) != Greater);
        let plus = hi > 0 && beyond(hi) != Less && (lo <= 0 || beyond(lo) != Greater);
        let count = usize::from(minus) + usize::from(plus);
        prop_assert_eq!(got.len(), count);
        for m in &got {
            prop_assert!(on(m, &c) && m.gamma.is_zero());
        }
    }

    #[test]
    fn mirror_images_give_mirror_answers((x1, y1, x2, y2) in (rat(), rat(), rat(), rat()), (r1, r2) in (1i64..12, 1i64..12)) {
        let c1 = circle(x1, y1, int(r1));
        let c2 = circle(x2, y2, root(r2 * 7));
        let m1 = circle(-x1, y1, int(r1));
        let m2 = circle(-x2, y2, root(r2 * 7));
        let kind = |c: &CircleCircle| match c { CircleCircle::NoIntersect => 0, CircleCircle::Tangent(_) => 1, CircleCircle::TwoIntersects(..) => 2, CircleCircle::Overlapping => 3 };
        let (a, b) = (circle_circle(&c1, &c2), circle_circle(&m1, &m2));
        prop_assert_eq!(kind(&a), kind(&b));
        if let (CircleCircle::TwoIntersects(p1, p2), CircleCircle::TwoIntersects(m1p, m2p)) = (a, b) {
            // Mirroring swaps left and right: p1 ↔ mirror of m2p.
            let mirror = |p: &RootPoint| RootPoint { ax: -&p.ax, ay: p.ay.clone(), bx: -&p.bx, by: p.by.clone(), gamma: p.gamma.clone() };
            prop_assert!(mirror(&p1).same_point(&m2p));
            prop_assert!(mirror(&p2).same_point(&m1p));
        }
    }
}

//! Exact circular arcs: degenerate configurations decided exactly, intersection points that lie
//! exactly on both curves, order along arcs and vertical lines, mirror and swap symmetry, and
//! x-extremes against brute force. Float angles are only an independent sanity check, used
//! where the configuration is far from a tie.

use std::cmp::Ordering;
use std::f64::consts::TAU;

use num_bigint::BigInt;
use proptest::prelude::*;
use vigil::exact::{stats, OneRoot, Rational, Sign, SqrtSum};
use vigil::geom::arc::{
    arc_arc, cmp_along_arc, line_arc, orient, real_fallbacks, reset_real_fallbacks, segment_arc,
    vertical_crossings, x_extremes, Arc, ArcArc, ArcError, Hit, LineArc, Overlap, Place, PointArc,
};
use vigil::geom::curve::RootPoint;
use vigil::geom::curve::{circle_circle, line_circle, Circle, CircleCircle, LineCircle, QPoint};
use vigil::geom::Orientation::{self, Ccw, Cw};

fn q(n: i64) -> Rational {
    Rational::from_integer(BigInt::from(n))
}
fn qq(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}
fn pt(x: i64, y: i64) -> QPoint {
    [q(x), q(y)]
}
fn rp(x: i64, y: i64) -> RootPoint {
    RootPoint::from_rational(&pt(x, y))
}
fn int(n: i64) -> SqrtSum {
    SqrtSum::from_integer(n)
}
fn root(n: i64) -> SqrtSum {
    SqrtSum::sqrt(&q(n)).unwrap()
}
fn circle(x: i64, y: i64, r: SqrtSum) -> Circle {
    Circle::new(pt(x, y), r).unwrap()
}
fn arc(c: &Circle, s: RootPoint, e: RootPoint, o: Orientation) -> Arc {
    Arc::new(c.clone(), s, e, o).unwrap()
}
fn is_point(p: &RootPoint, x: i64, y: i64) -> bool {
    p.same_point(&rp(x, y))
}

/// The point of `c` in the rational direction ((n² − m²), 2mn)/(n² + m²) turned by `quarter`
/// quarter turns: coordinates in K1, so no radicand of its own.
fn pyth(c: &Circle, m: i64, n: i64, quarter: u8) -> RootPoint {
    let d = n * n + m * m;
    let (mut u, mut v) = (qq(n * n - m * m, d), qq(2 * m * n, d));
    for _ in 0..quarter % 4 {
        (u, v) = (-v, u);
    }
    RootPoint {
        ax: SqrtSum::from_rational(c.center[0].clone()) + c.radius.mul_rational(&u),
        ay: SqrtSum::from_rational(c.center[1].clone()) + c.radius.mul_rational(&v),
        bx: SqrtSum::zero(),
        by: SqrtSum::zero(),
        gamma: SqrtSum::zero(),
    }
}

/// The same point with its radicand scaled by 4 (√(4γ) = 2√γ): equal value, another radicand,
/// so tests of it against the original cannot take the same-radicand shortcut.
fn rescaled(p: &RootPoint) -> RootPoint {
    let half = qq(1, 2);
    RootPoint {
        ax: p.ax.clone(),
        ay: p.ay.clone(),
        bx: p.bx.mul_rational(&half),
        by: p.by.mul_rational(&half),
        gamma: p.gamma.mul_rational(&q(4)),
    }
}

fn mirror(p: &RootPoint) -> RootPoint {
    RootPoint {
        ax: -&p.ax,
        ay: p.ay.clone(),
        bx: -&p.bx,
        by: p.by.clone(),
        gamma: p.gamma.clone(),
    }
}

fn mirror_arc(a: &Arc) -> Arc {
    let c = a.circle();
    let mc = Circle::new([-&c.center[0], c.center[1].clone()], c.radius.clone()).unwrap();
    let o = match a.orientation() {
        Ccw => Cw,
        Cw => Ccw,
    };
    Arc::new(mc, mirror(a.start()), mirror(a.end()), o).unwrap()
}

fn f(p: &RootPoint) -> (f64, f64) {
    (p.x().to_f64_approx(), p.y().to_f64_approx())
}

/// Counter-clockwise angle of p around the centre of c, from the angle of s, in [0, 2π).
fn angle_from(c: &Circle, s: &RootPoint, p: &RootPoint) -> f64 {
    let (cx, cy) = (ratio(&c.center[0]), ratio(&c.center[1]));
    let ((sx, sy), (px, py)) = (f(s), f(p));
    let a = (py - cy).atan2(px - cx) - (sy - cy).atan2(sx - cx);
    a.rem_euclid(TAU)
}

fn ratio(r: &Rational) -> f64 {
    r.numer().to_string().parse::<f64>().unwrap() / r.denom().to_string().parse::<f64>().unwrap()
}

/// Float sanity check of the on-arc test: Some(on) when the angle is clear of the ends.
fn float_on_arc(a: &Arc, p: &RootPoint) -> Option<bool> {
    if a.is_full() {
        return Some(true);
    }
    let (s, e) = match a.orientation() {
        Ccw => (a.start(), a.end()),
        Cw => (a.end(), a.start()),
    };
    let span = angle_from(a.circle(), s, e);
    let at = angle_from(a.circle(), s, p);
    let eps = 1e-7;
    if at.min(TAU - at) < eps || (at - span).abs() < eps {
        None
    } else {
        Some(at < span)
    }
}

fn hits(r: &ArcArc) -> Vec<&Hit> {
    match r {
        ArcArc::Tangent(h) | ArcArc::OneIntersect(h) => vec![h],
        ArcArc::TwoIntersects(a, b) => vec![a, b],
        ArcArc::NoIntersect | ArcArc::Overlapping(_) => vec![],
    }
}

fn line_hits(r: &LineArc) -> Vec<&Hit> {
    match r {
        LineArc::Tangent(h) | LineArc::OneIntersect(h) => vec![h],
        LineArc::TwoIntersects(a, b) => vec![a, b],
        LineArc::NoIntersect => vec![],
    }
}

fn kind(r: &ArcArc) -> u8 {
    match r {
        ArcArc::NoIntersect => 0,
        ArcArc::Tangent(_) => 1,
        ArcArc::OneIntersect(_) => 2,
        ArcArc::TwoIntersects(..) => 3,
        ArcArc::Overlapping(_) => 4,
    }
}

// ---------------------------------------------------------------------------------------------
// Construction and point tests.
// ---------------------------------------------------------------------------------------------

#[test]
fn construction_checks_endpoints_exactly() {
    let c = circle(0, 0, int(5));
    assert!(Arc::new(c.clone(), rp(3, 4), rp(-5, 0), Ccw).is_ok());
    assert_eq!(
        Arc::new(c.clone(), rp(3, 5), rp(-5, 0), Ccw).unwrap_err(),
        ArcError::StartOffCircle
    );
    assert_eq!(
        Arc::new(c.clone(), rp(3, 4), rp(-5, 1), Ccw).unwrap_err(),
        ArcError::EndOffCircle
    );
    // Radius √2 + √3: the point (√2 + √3, 0) is on, (√2 + √3 + 10^-30, 0) is not.
    let c = circle(0, 0, root(2) + root(3));
    let on = RootPoint {
        ax: root(2) + root(3),
        ay: int(0),
        bx: int(0),
        by: int(0),
        gamma: int(0),
    };
    let mut off = on.clone();
    off.ax += SqrtSum::from_rational(qq(1, 1) / Rational::from_integer(BigInt::from(10).pow(30)));
    assert!(Arc::new(c.clone(), on.clone(), pyth(&c, 1, 2, 1), Ccw).is_ok());
    assert_eq!(
        Arc::new(c.clone(), off, pyth(&c, 1, 2, 1), Ccw).unwrap_err(),
        ArcError::StartOffCircle
    );
    // start == end is the full circle; with another radicand for the same point too.
    let x = pyth(&c, 1, 3, 0);
    assert!(arc(&c, x.clone(), x.clone(), Cw).is_full());
    assert!(!arc(&c, x.clone(), pyth(&c, 1, 3, 2), Cw).is_full());
    let full = Arc::full_circle(c.clone());
    assert!(full.is_full() && full.contains(&x));
}

#[test]
fn on_arc_and_locate() {
    let c = circle(0, 0, int(5));
    // The upper half, counter-clockwise from (5, 0) to (−5, 0).
    let upper = arc(&c, rp(5, 0), rp(-5, 0), Ccw);
    let lower = arc(&c, rp(5, 0), rp(-5, 0), Cw);
    assert_eq!(upper.place(&rp(3, 4)), Some(Place::Interior));
    assert_eq!(upper.place(&rp(3, -4)), None);
    assert_eq!(lower.place(&rp(3, -4)), Some(Place::Interior));
    assert_eq!(upper.place(&rp(5, 0)), Some(Place::Start));
    assert_eq!(upper.place(&rp(-5, 0)), Some(Place::End));
    assert_eq!(lower.place(&rp(-5, 0)), Some(Place::End));
    assert_eq!(upper.locate(&rp(1, 1)), PointArc::InsideDisc);
    assert_eq!(upper.locate(&rp(4, 4)), PointArc::OutsideDisc);
    assert_eq!(upper.locate(&rp(0, 5)), PointArc::OnArc(Place::Interior));
    assert_eq!(upper.locate(&rp(0, -5)), PointArc::OnCircleOffArc);
    assert_eq!(upper.locate(&rp(5, 0)), PointArc::OnArc(Place::Start));
    // A short arc (3,4) → (4,3) clockwise: contains no lattice point of the circle besides its
    // ends, and its reverse is the same set.
    let short = arc(&c, rp(3, 4), rp(4, 3), Cw);
    for (x, y) in [(0, 5), (5, 0), (-3, 4), (4, -3), (-5, 0)] {
        assert!(!short.contains(&rp(x, y)), "({x}, {y})");
        assert_eq!(
            short.contains(&rp(x, y)),
            short.reversed().contains(&rp(x, y))
        );
    }
    // The long way round contains them all.
    let long = arc(&c, rp(3, 4), rp(4, 3), Ccw);
    for (x, y) in [(0, 5), (5, 0), (-3, 4), (4, -3), (-5, 0)] {
        assert!(long.contains(&rp(x, y)), "({x}, {y})");
    }
}

#[test]
fn order_along_an_arc() {
    let c = circle(0, 0, int(5));
    let a = arc(&c, rp(5, 0), rp(0, -5), Ccw); // three quarters
    let order = [
        rp(5, 0),
        rp(4, 3),
        rp(0, 5),
        rp(-4, 3),
        rp(-5, 0),
        rp(-3, -4),
        rp(0, -5),
    ];
    for (i, p) in order.iter().enumerate() {
        for (j, r) in order.iter().enumerate() {
            assert_eq!(cmp_along_arc(&a, p, r), i.cmp(&j), "{i} vs {j}");
        }
    }
    let b = a.reversed(); // the same arc from (0, −5) clockwise
    for (i, p) in order.iter().enumerate() {
        for (j, r) in order.iter().enumerate() {
            assert_eq!(cmp_along_arc(&b, p, r), j.cmp(&i), "{i} vs {j} reversed");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Degenerate configurations.
// ---------------------------------------------------------------------------------------------

#[test]
fn tangent_circles_internal_and_external() {
    let (c1, c2) = (circle(0, 0, int(1)), circle(2, 0, int(1)));
    let right_half = arc(&c1, rp(0, -1), rp(0, 1), Ccw);
    let left_half_2 = arc(&c2, rp(2, 1), rp(2, -1), Ccw);
    match arc_arc(&right_half, &left_half_2) {
        ArcArc::Tangent(h) => {
            assert!(is_point(&h.point, 1, 0));
            assert_eq!(
                (h.on_first, h.on_second),
                (Place::Interior, Place::Interior)
            );
        }
        other => panic!("external tangency: {other:?}"),
    }
    // The other half of c1 misses the tangency point.
    assert!(matches!(
        arc_arc(&right_half, &arc(&c2, rp(2, -1), rp(2, 1), Ccw)),
        ArcArc::NoIntersect
    ));
    assert!(matches!(
        arc_arc(&arc(&c1, rp(0, 1), rp(0, -1), Ccw), &left_half_2),
        ArcArc::NoIntersect
    ));
    // Tangency exactly at an endpoint of both arcs.
    let upper1 = arc(&c1, rp(1, 0), rp(-1, 0), Ccw);
    let lower2 = arc(&c2, rp(3, 0), rp(1, 0), Cw);
    match arc_arc(&upper1, &lower2) {
        ArcArc::Tangent(h) => {
            assert!(is_point(&h.point, 1, 0));
            assert_eq!((h.on_first, h.on_second), (Place::Start, Place::End));
        }
        other => panic!("tangency at the ends: {other:?}"),
    }
    // Internal: radius 2 at the origin and radius 1 at (1, 0) touch at (2, 0).
    let big = arc(
        &Circle::new(pt(0, 0), int(2)).unwrap(),
        rp(0, -2),
        rp(0, 2),
        Ccw,
    );
    let small = Circle::new(pt(1, 0), int(1)).unwrap();
    match arc_arc(&big, &Arc::full_circle(small.clone())) {
        ArcArc::Tangent(h) => assert!(is_point(&h.point, 2, 0)),
        other => panic!("internal tangency: {other:?}"),
    }
    // With square-root radii: |c1 c2| = √2 + √8 = 3√2, tangent at (1, 1).
    let (d1, d2) = (circle(0, 0, root(2)), circle(3, 3, root(8)));
    match arc_arc(
        &Arc::full_circle(d1.clone()),
        &arc(&d2, rp(1, 1), rp(5, 5), Ccw),
    ) {
        ArcArc::Tangent(h) => {
            assert!(is_point(&h.point, 1, 1));
            assert_eq!(h.on_second, Place::Start);
        }
        other => panic!("tangency with radicals: {other:?}"),
    }
    // The same with the other half of d2 (from (5,5) to (1,1) ccw ends there too).
    match arc_arc(&Arc::full_circle(d1), &arc(&d2, rp(5, 5), rp(1, 1), Ccw)) {
        ArcArc::Tangent(h) => assert_eq!(h.on_second, Place::End),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_circle_through_a_segment_endpoint() {
    let c = circle(0, 0, int(5));
    let upper = arc(&c, rp(5, 0), rp(-5, 0), Ccw);
    match segment_arc(&pt(3, 4), &pt(6, 8), &upper) {
        LineArc::OneIntersect(h) => {
            assert!(is_point(&h.point, 3, 4));
            assert_eq!((h.on_first, h.on_second), (Place::Start, Place::Interior));
        }
        other => panic!("{other:?}"),
    }
    // The line meets the circle at (−3, −4) and (3, 4); only the latter is on the upper half.
    match line_arc(&pt(3, 4), &pt(6, 8), &upper) {
        LineArc::OneIntersect(h) => assert!(is_point(&h.point, 3, 4)),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        line_arc(&pt(3, 4), &pt(6, 8), &upper.reversed()),
        LineArc::OneIntersect(_)
    ));
    let lower = arc(&c, rp(5, 0), rp(-5, 0), Cw);
    match line_arc(&pt(3, 4), &pt(6, 8), &lower) {
        LineArc::OneIntersect(h) => assert!(is_point(&h.point, -3, -4)),
        other => panic!("{other:?}"),
    }
    // A segment ending exactly at the arc's end, on a line through the centre.
    match segment_arc(&pt(-10, 0), &pt(-5, 0), &upper) {
        LineArc::OneIntersect(h) => {
            assert!(is_point(&h.point, -5, 0));
            assert_eq!((h.on_first, h.on_second), (Place::End, Place::End));
        }
        other => panic!("{other:?}"),
    }
    // Tangent at an arc endpoint and in the interior; and a tangent missing the arc.
    match line_arc(&pt(5, -7), &pt(5, 9), &upper) {
        LineArc::Tangent(h) => assert_eq!(h.on_second, Place::Start),
        other => panic!("{other:?}"),
    }
    match segment_arc(&pt(-2, 5), &pt(4, 5), &upper) {
        LineArc::Tangent(h) => assert!(is_point(&h.point, 0, 5)),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        segment_arc(&pt(-2, -5), &pt(4, -5), &upper),
        LineArc::NoIntersect
    ));
    // Both crossings, ordered along p → q.
    match segment_arc(&pt(-6, 3), &pt(6, 3), &upper) {
        LineArc::TwoIntersects(a, b) => {
            assert!(is_point(&a.point, -4, 3) && is_point(&b.point, 4, 3))
        }
        other => panic!("{other:?}"),
    }
    // Degenerate segment.
    assert!(matches!(
        segment_arc(&pt(3, 4), &pt(3, 4), &upper),
        LineArc::NoIntersect
    ));
}

fn overlap_summary(r: &ArcArc) -> Vec<String> {
    let ArcArc::Overlapping(pieces) = r else {
        return vec![format!("kind {}", kind(r))];
    };
    pieces
        .iter()
        .map(|p| match p {
            Overlap::Point(x) => format!("pt {:?}", f(x)),
            Overlap::Arc(a) => format!(
                "arc {:?} -> {:?} {:?}{}",
                f(a.start()),
                f(a.end()),
                a.orientation(),
                if a.is_full() { " full" } else { "" }
            ),
        })
        .collect()
}

fn is_arc(p: &Overlap, s: (i64, i64), e: (i64, i64), o: Orientation) -> bool {
    match p {
        Overlap::Arc(a) => {
            is_point(a.start(), s.0, s.1) && is_point(a.end(), e.0, e.1) && a.orientation() == o
        }
        Overlap::Point(_) => false,
    }
}

fn is_pt(p: &Overlap, x: i64, y: i64) -> bool {
    matches!(p, Overlap::Point(a) if is_point(a, x, y))
}

#[test]
fn concentric_equal_circles_overlap_in_pieces() {
    let c = circle(0, 0, int(5));
    // The same circle written differently: radius √25.
    let c_alt = Circle::new(pt(0, 0), root(25)).unwrap();
    let upper = arc(&c, rp(5, 0), rp(-5, 0), Ccw);
    // A sub-arc: the upper half against the quarter (4,3) → (−3,−4) ccw: common (4,3) → (−5,0).
    let r = arc_arc(&upper, &arc(&c_alt, rp(4, 3), rp(-3, -4), Ccw));
    match &r {
        ArcArc::Overlapping(p) => {
            assert_eq!(p.len(), 1, "{:?}", overlap_summary(&r));
            assert!(
                is_arc(&p[0], (4, 3), (-5, 0), Ccw),
                "{:?}",
                overlap_summary(&r)
            );
        }
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    // One piece: a = (−4,3) → (4,−3) ccw (through (−5,0), (0,−5)) against b = (−3,−4) →
    // (−3,4) ccw (through (5,0), (0,5)): common (−3,−4) → (4,−3).
    let a = arc(&c, rp(-4, 3), rp(4, -3), Ccw);
    let b = arc(&c, rp(-3, -4), rp(-3, 4), Ccw);
    let r = arc_arc(&a, &b);
    match &r {
        ArcArc::Overlapping(p) => {
            assert_eq!(p.len(), 1, "{:?}", overlap_summary(&r));
            assert!(
                is_arc(&p[0], (-3, -4), (4, -3), Ccw),
                "{:?}",
                overlap_summary(&r)
            );
        }
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    // Two genuine pieces: a = (−4,3) → (4,3) ccw through the bottom; b = (3,−4) → (−3,−4)
    // ccw through the top. Common: (3,−4) → (4,3) and (−4,3) → (−3,−4).
    let a = arc(&c, rp(-4, 3), rp(4, 3), Ccw);
    let b = arc(&c, rp(3, -4), rp(-3, -4), Ccw);
    let r = arc_arc(&a, &b);
    match &r {
        ArcArc::Overlapping(p) => {
            assert_eq!(p.len(), 2, "{:?}", overlap_summary(&r));
            assert!(
                is_arc(&p[0], (-4, 3), (-3, -4), Ccw),
                "{:?}",
                overlap_summary(&r)
            );
            assert!(
                is_arc(&p[1], (3, -4), (4, 3), Ccw),
                "{:?}",
                overlap_summary(&r)
            );
        }
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    // The same in clockwise form: pieces reversed and in a's (clockwise) order.
    let r = arc_arc(&a.reversed(), &b);
    match &r {
        ArcArc::Overlapping(p) => {
            assert!(
                is_arc(&p[0], (4, 3), (3, -4), Cw),
                "{:?}",
                overlap_summary(&r)
            );
            assert!(
                is_arc(&p[1], (-3, -4), (-4, 3), Cw),
                "{:?}",
                overlap_summary(&r)
            );
        }
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    // Touching end to end: upper half and lower half share exactly their two endpoints.
    let lower = arc(&c, rp(-5, 0), rp(5, 0), Ccw);
    let r = arc_arc(&upper, &lower);
    match &r {
        ArcArc::Overlapping(p) => {
            assert_eq!(p.len(), 2, "{:?}", overlap_summary(&r));
            assert!(
                is_pt(&p[0], 5, 0) && is_pt(&p[1], -5, 0),
                "{:?}",
                overlap_summary(&r)
            );
        }
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    // One shared endpoint and otherwise apart.
    let r = arc_arc(&upper, &arc(&c, rp(-5, 0), rp(0, -5), Ccw));
    match &r {
        ArcArc::Overlapping(p) => {
            assert_eq!(p.len(), 1);
            assert!(is_pt(&p[0], -5, 0), "{:?}", overlap_summary(&r));
        }
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    // Disjoint arcs of one circle.
    assert!(matches!(
        arc_arc(
            &arc(&c, rp(3, 4), rp(-3, 4), Ccw),
            &arc(&c, rp(-3, -4), rp(3, -4), Ccw)
        ),
        ArcArc::NoIntersect
    ));
    // Identical arcs, and an arc against the full circle (in the first one's orientation).
    let r = arc_arc(&upper, &upper.reversed());
    match &r {
        ArcArc::Overlapping(p) => assert!(is_arc(&p[0], (5, 0), (-5, 0), Ccw) && p.len() == 1),
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    let full = Arc::full_circle(c_alt.clone());
    let r = arc_arc(&full, &upper.reversed());
    match &r {
        ArcArc::Overlapping(p) => assert!(is_arc(&p[0], (5, 0), (-5, 0), Ccw) && p.len() == 1),
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    let r = arc_arc(&upper.reversed(), &full);
    match &r {
        ArcArc::Overlapping(p) => assert!(is_arc(&p[0], (-5, 0), (5, 0), Cw) && p.len() == 1),
        _ => panic!("{:?}", overlap_summary(&r)),
    }
    match arc_arc(&full, &Arc::full_circle(c.clone())) {
        ArcArc::Overlapping(p) => assert!(matches!(&p[..], [Overlap::Arc(a)] if a.is_full())),
        other => panic!("{other:?}"),
    }
    // Equal centres, different radii: nothing.
    let c6 = circle(0, 0, int(6));
    assert!(matches!(
        arc_arc(&upper, &Arc::full_circle(c6)),
        ArcArc::NoIntersect
    ));
}

#[test]
fn concentric_equal_circles_with_square_root_radius() {
    // Radius 3√17 − √2 twice, the second written as √153 − √2; endpoints in rational
    // directions.
    let r1 = root(17).mul_rational(&q(3)) - root(2);
    let r2 = root(153) - root(2);
    let (c1, c2) = (circle(1, -2, r1), circle(1, -2, r2));
    let a = arc(&c1, pyth(&c1, 1, 2, 0), pyth(&c1, 1, 2, 2), Ccw);
    let b = arc(&c2, pyth(&c2, 1, 3, 1), pyth(&c2, 1, 3, 3), Ccw);
    match arc_arc(&a, &b) {
        ArcArc::Overlapping(p) => {
            assert_eq!(p.len(), 1);
            let Overlap::Arc(x) = &p[0] else {
                panic!("an arc")
            };
            assert!(x.start().same_point(&pyth(&c1, 1, 3, 1)));
            assert!(x.end().same_point(&pyth(&c1, 1, 2, 2)));
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn arcs_meeting_exactly_at_an_endpoint() {
    // Circles of radius 5 around (0,0) and (6,0) cross at (3, ±4).
    let (c1, c2) = (circle(0, 0, int(5)), circle(6, 0, int(5)));
    // a ends at (3,4); b starts there: a joint of a path, both crossings checked.
    let a = arc(&c1, rp(5, 0), rp(3, 4), Ccw);
    let b = arc(&c2, rp(3, 4), rp(1, 0), Ccw);
    match arc_arc(&a, &b) {
        ArcArc::OneIntersect(h) => {
            assert!(is_point(&h.point, 3, 4));
            assert_eq!((h.on_first, h.on_second), (Place::End, Place::Start));
        }
        other => panic!("{other:?}"),
    }
    // Stopping short of (3, 4) on a misses it; reaching (3, −4) on b adds the other point.
    assert!(matches!(
        arc_arc(&arc(&c1, rp(5, 0), rp(4, 3), Ccw), &b),
        ArcArc::NoIntersect
    ));
    let b2 = arc(&c2, rp(3, 4), rp(3, -4), Ccw);
    match arc_arc(&arc(&c1, rp(3, -4), rp(3, 4), Ccw), &b2) {
        ArcArc::TwoIntersects(x, y) => {
            assert!(is_point(&x.point, 3, 4) && is_point(&y.point, 3, -4));
            assert_eq!((x.on_first, x.on_second), (Place::End, Place::Start));
            assert_eq!((y.on_first, y.on_second), (Place::Start, Place::End));
        }
        other => panic!("{other:?}"),
    }
    // With square-root radii and irrational crossing points, the endpoints built from one
    // construction and the crossing from another with a different radicand.
    let r1 = root(17).mul_rational(&q(3)) - root(2);
    let (d1, d2) = (circle(0, 0, r1), circle(10, 3, root(5)));
    let CircleCircle::TwoIntersects(p, p2) = circle_circle(&d1, &d2) else {
        panic!("cross")
    };
    let (pe, p2e) = (rescaled(&p), rescaled(&p2));
    assert!(pe.same_point(&p) && pe.gamma != p.gamma);
    // a runs from angle 0 to p (≈ 28.4°) and so contains p2 (≈ 5°); b runs clockwise on d2
    // from p to p2.
    let a = arc(&d1, pyth(&d1, 0, 1, 0), pe.clone(), Ccw);
    let b = arc(&d2, pe.clone(), p2e.clone(), Cw);
    stats::reset();
    let r = arc_arc(&a, &b);
    let hs = hits(&r);
    assert_eq!(hs.len(), 2, "{r:?}");
    for h in &hs {
        assert!(
            h.point.side_of_circle(&d1) == Sign::Zero && h.point.side_of_circle(&d2) == Sign::Zero
        );
    }
    let at_p = hs
        .iter()
        .find(|h| h.point.same_point(&p))
        .expect("the joint");
    assert_eq!((at_p.on_first, at_p.on_second), (Place::End, Place::Start));
    let at_p2 = hs
        .iter()
        .find(|h| h.point.same_point(&p2))
        .expect("the far end of b");
    assert_eq!(
        (at_p2.on_first, at_p2.on_second),
        (Place::Interior, Place::End)
    );
    assert_eq!(float_on_arc(&a, &p2), Some(true));
    // Mixed radicands: decided on the Real rung (by its filter here).
    assert!(stats::snapshot().real.total() > 0);
}

#[test]
fn nearly_coincident_points_with_different_radicands() {
    // S = (R, 0) with R = 3 + √2; E and P are where the lines y = m x meet the circle, for
    // slopes m = 1/3 and 1/3 ± 10^-20: about 5·10^-20 apart, each with its own radicand
    // (irrational, in K1). Orientation signs that small defeat the double filter, so the
    // exact Real path decides. `line_circle` gives lines through the centre radicand-free
    // points, so the points are written here in the general quadratic form: for the direction
    // d = (3, 3m), A = |d|², t = √Δ / 2A with Δ = 4AR², the point t·d.
    let c = circle(0, 0, int(3) + root(2));
    let s0 = pyth(&c, 0, 1, 0);
    let tiny = Rational::new(BigInt::from(1), BigInt::from(10).pow(20));
    let crossing = |m: Rational| {
        let d = [q(3), q(3) * m];
        let a = &d[0] * &d[0] + &d[1] * &d[1];
        let two_a = &a * q(2);
        let x = RootPoint {
            ax: int(0),
            ay: int(0),
            bx: SqrtSum::from_rational(&d[0] / &two_a),
            by: SqrtSum::from_rational(&d[1] / &two_a),
            gamma: (&c.radius * &c.radius).mul_rational(&(a * q(4))),
        };
        // Independently: on the circle and on the line, on the side of d.
        assert_eq!(x.side_of_circle(&c), Sign::Zero);
        assert_eq!(x.orient(&pt(0, 0), &d), Sign::Zero);
        let LineCircle::TwoIntersects(_, k1_form) = line_circle(&pt(0, 0), &d, &c) else {
            panic!("the line through the centre crosses")
        };
        assert!(k1_form.gamma.is_zero() && k1_form.same_point(&x));
        x
    };
    let third = qq(1, 3);
    let e = crossing(third.clone());
    let (above, below) = (crossing(&third + &tiny), crossing(&third - &tiny));
    assert!(e.gamma != above.gamma && e.gamma != below.gamma && !e.gamma.is_rational());
    let a = arc(&c, s0.clone(), e.clone(), Ccw);
    reset_real_fallbacks();
    stats::reset();
    assert_eq!(a.place(&below), Some(Place::Interior));
    assert_eq!(a.place(&above), None);
    assert_eq!(a.place(&e), Some(Place::End));
    assert_eq!(cmp_along_arc(&a, &below, &e), Ordering::Less);
    assert_eq!(cmp_along_arc(&a, &above, &e), Ordering::Greater);
    assert!(real_fallbacks() >= 2, "built as Real: {}", real_fallbacks());
    assert!(
        stats::snapshot().real.refinement > 0,
        "{:?}",
        stats::snapshot()
    );
    // The reversed arc agrees, and the clockwise arc from E to S is the same set.
    let b = arc(&c, e.clone(), s0.clone(), Cw);
    assert_eq!(b.place(&below), Some(Place::Interior));
    assert_eq!(b.place(&above), None);
}

#[test]
fn near_degenerate_configurations_with_one_radicand() {
    // The vertical line x = 5 − 10^-40 nearly touches the circle of radius 5 about (0, 7):
    // its crossings (x, 7 ± √h), h ≈ 10^-39, share the radicand h and are about 6·10^-20
    // apart, far below a double's resolution at 7, so no filter can separate them and the
    // OneRoot exact path decides. (About y = 0 the two points' own enclosures, ±3·10^-20 to
    // a double's relative precision, would tell them apart at once.)
    let c = circle(0, 7, int(5));
    let delta = Rational::new(BigInt::from(1), BigInt::from(10).pow(40));
    let x = q(5) - &delta;
    let h = SqrtSum::from_rational(q(25) - &x * &x);
    let at = |s: i64| RootPoint {
        ax: SqrtSum::from_rational(x.clone()),
        ay: int(7),
        bx: int(0),
        by: int(s),
        gamma: h.clone(),
    };
    let (down, up) = (at(-1), at(1));
    stats::reset();
    reset_real_fallbacks();
    let tiny = arc(&c, down.clone(), up.clone(), Ccw); // through (5, 0)
    let big = arc(&c, up.clone(), down.clone(), Ccw); // through (−5, 0)
    assert!(tiny.contains(&rp(5, 7)) && !big.contains(&rp(5, 7)));
    assert!(!tiny.contains(&rp(-5, 7)) && big.contains(&rp(-5, 7)));
    assert!(!tiny.contains(&rp(3, 11)) && big.contains(&rp(3, 11)));
    assert_eq!(cmp_along_arc(&tiny, &rp(5, 7), &up), Ordering::Less);
    assert_eq!(cmp_along_arc(&big, &rp(-5, 7), &down), Ordering::Less);
    assert_eq!(vertical_crossings(&tiny, &x).len(), 2);
    assert_eq!(vertical_crossings(&big, &x).len(), 2);
    assert_eq!(vertical_crossings(&tiny, &q(5)).len(), 1);
    assert!(vertical_crossings(&big, &q(5)).is_empty());
    assert!(vertical_crossings(&tiny, &q(4)).is_empty());
    let (lo, hi) = x_extremes(&tiny);
    assert_eq!(lo.cmp_rational(&x), Ordering::Equal);
    assert_eq!(hi.cmp_rational(&q(5)), Ordering::Equal);
    let (lo, hi) = x_extremes(&big);
    assert_eq!(lo.cmp_rational(&q(-5)), Ordering::Equal);
    assert_eq!(hi.cmp_rational(&x), Ordering::Equal);
    let s = stats::snapshot();
    assert!(s.one_root.refinement > 0, "{s:?}");
    assert_eq!(real_fallbacks(), 0, "one radicand never needs Real");

    // Circles of radius 5 with centres 10 − 10^-30 apart cross twice, 10 + 10^-30 apart not
    // at all; the two crossings are about 10^-15 apart, one on each side of y = 0.
    let eps = Rational::new(BigInt::from(1), BigInt::from(10).pow(30));
    let near = Circle::new([q(10) - &eps, q(0)], int(5)).unwrap();
    let far = Circle::new([q(10) + &eps, q(0)], int(5)).unwrap();
    let c = circle(0, 0, int(5));
    let upper_right = arc(&c, rp(5, 0), rp(0, 5), Ccw);
    let lower_right = arc(&c, rp(5, 0), rp(0, -5), Cw);
    assert!(matches!(
        arc_arc(&upper_right, &Arc::full_circle(far)),
        ArcArc::NoIntersect
    ));
    for (a, up_side) in [(&upper_right, true), (&lower_right, false)] {
        match arc_arc(a, &Arc::full_circle(near.clone())) {
            ArcArc::OneIntersect(hit) => {
                let side = hit.point.y().cmp_rational(&q(0));
                assert_eq!(side == Ordering::Greater, up_side);
                assert_eq!(hit.on_first, Place::Interior);
            }
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn three_circles_through_one_point() {
    // Rational radii: (3, 4) is on all three.
    let (c1, c2, c3) = (
        circle(0, 0, int(5)),
        circle(6, 0, int(5)),
        circle(0, 8, int(5)),
    );
    let a1 = arc(&c1, rp(5, 0), rp(-5, 0), Ccw);
    let a2 = arc(&c2, rp(6, 5), rp(6, -5), Ccw);
    let a3 = arc(&c3, rp(-5, 8), rp(5, 8), Ccw); // lower half of c3
    for (x, y) in [(&a1, &a2), (&a2, &a3), (&a3, &a1)] {
        let r = arc_arc(x, y);
        let hs = hits(&r);
        // (3, 4) once; c3 and c1 also share (−3, 4), on both halves chosen.
        assert_eq!(
            hs.iter().filter(|h| is_point(&h.point, 3, 4)).count(),
            1,
            "{r:?}"
        );
        let other = hs.iter().filter(|h| !is_point(&h.point, 3, 4)).count();
        assert_eq!(other, usize::from(std::ptr::eq(x, &a3)), "{r:?}");
    }
    // Square-root radii through (1, 1): √2 about (0,0), √5 about (3,2), 3 about (1,4).
    let (d1, d2, d3) = (
        circle(0, 0, root(2)),
        circle(3, 2, root(5)),
        circle(1, 4, int(3)),
    );
    let b1 = Arc::full_circle(d1.clone());
    let b2 = arc(&d2, pyth(&d2, 0, 1, 2), pyth(&d2, 0, 1, 0), Ccw); // lower half
    let b3 = arc(&d3, pyth(&d3, 0, 1, 2), pyth(&d3, 0, 1, 0), Ccw);
    let mut found = Vec::new();
    for (x, y) in [(&b1, &b2), (&b2, &b3), (&b3, &b1)] {
        let r = arc_arc(x, y);
        let common: Vec<_> = hits(&r)
            .into_iter()
            .filter(|h| is_point(&h.point, 1, 1))
            .cloned()
            .collect();
        assert_eq!(common.len(), 1, "{r:?}");
        found.push(common[0].point.clone());
    }
    // The three constructions of (1, 1) agree exactly, and (1, 1) is on all three arcs.
    assert!(found[0].same_point(&found[1]) && found[1].same_point(&found[2]));
    for b in [&b1, &b2, &b3] {
        assert!(b.contains(&rp(1, 1)));
        assert!(b.contains(&found[0]) && b.contains(&found[1]) && b.contains(&found[2]));
    }
}

#[test]
fn square_root_radii_against_each_other() {
    // 3√17 − √2 (≈ 10.955) about the origin against √5 about (10, 3).
    let r1 = root(17).mul_rational(&q(3)) - root(2);
    let (c1, c2) = (circle(0, 0, r1), circle(10, 3, root(5)));
    let CircleCircle::TwoIntersects(p, p2) = circle_circle(&c1, &c2) else {
        panic!()
    };
    // An arc of c1 containing both points (the first quadrant) and one containing one only.
    let q1 = arc(&c1, pyth(&c1, 0, 1, 0), pyth(&c1, 0, 1, 1), Ccw);
    let full2 = Arc::full_circle(c2.clone());
    match arc_arc(&q1, &full2) {
        ArcArc::TwoIntersects(x, y) => {
            assert!(x.point.same_point(&p) && y.point.same_point(&p2));
        }
        other => panic!("{other:?}"),
    }
    // Split c1's quarter at a rational direction between the two points.
    let (_, y1) = f(&p);
    let (_, y2) = f(&p2);
    assert!(y1 != y2);
    let mid = pyth(&c1, 1, 7, 0); // direction (48, 14)/50: y ≈ 0.28 R ≈ 3.07
    let part = arc(&c1, pyth(&c1, 0, 1, 0), mid.clone(), Ccw);
    let other = arc(&c1, mid, pyth(&c1, 0, 1, 1), Ccw);
    let n1 = hits(&arc_arc(&part, &full2)).len();
    let n2 = hits(&arc_arc(&other, &full2)).len();
    assert_eq!(n1 + n2, 2);
    let ym = 14.0 / 50.0 * 10.955;
    let below = [y1, y2].iter().filter(|&&y| y < ym).count();
    assert_eq!(n1, below, "float sanity: y1 {y1}, y2 {y2}, mid {ym}");
}

#[test]
fn vertical_crossings_of_arcs() {
    let c = circle(0, 0, int(5));
    let upper = arc(&c, rp(5, 0), rp(-5, 0), Ccw);
    let ys = vertical_crossings(&upper, &q(3));
    assert_eq!(ys.len(), 1);
    assert_eq!(ys[0].cmp_rational(&q(4)), Ordering::Equal);
    let right = arc(&c, rp(0, -5), rp(0, 5), Ccw);
    let ys = vertical_crossings(&right, &q(3));
    assert_eq!(ys.len(), 2);
    assert_eq!(ys[0].cmp_rational(&q(-4)), Ordering::Equal);
    assert_eq!(ys[1].cmp_rational(&q(4)), Ordering::Equal);
    // Tangent vertical line at the arc's end and away from it.
    assert_eq!(vertical_crossings(&upper, &q(5)).len(), 1);
    assert_eq!(vertical_crossings(&upper, &q(-5)).len(), 1);
    assert!(vertical_crossings(&arc(&c, rp(3, 4), rp(-3, 4), Ccw), &q(5)).is_empty());
    // Through the end points exactly.
    assert_eq!(
        vertical_crossings(&arc(&c, rp(3, 4), rp(3, -4), Cw), &q(3)).len(),
        2
    );
    assert!(vertical_crossings(&upper, &q(6)).is_empty());
}

#[test]
fn x_extremes_of_arcs() {
    let c = circle(1, 0, int(5));
    let check = |a: &Arc, lo: i64, hi: i64| {
        let (l, h) = x_extremes(a);
        assert_eq!(l.cmp_rational(&q(lo)), Ordering::Equal, "lo {l}");
        assert_eq!(h.cmp_rational(&q(hi)), Ordering::Equal, "hi {h}");
    };
    check(&arc(&c, rp(4, 4), rp(-2, 4), Ccw), -2, 4);
    check(&arc(&c, rp(4, 4), rp(-2, 4), Cw), -4, 6);
    check(&arc(&c, rp(4, -4), rp(4, 4), Ccw), 4, 6);
    check(&arc(&c, rp(-2, 4), rp(-2, -4), Ccw), -4, -2);
    check(&Arc::full_circle(c.clone()), -4, 6);
    // An irrational radius: extremes are 1 ∓ √7.
    let c = circle(1, 0, root(7));
    let (l, h) = x_extremes(&Arc::full_circle(c.clone()));
    assert!(l.as_sqrt_sum() == Some(int(1) - root(7)) && h.as_sqrt_sum() == Some(int(1) + root(7)));
}

// ---------------------------------------------------------------------------------------------
// Properties.
// ---------------------------------------------------------------------------------------------

/// A random point of the circle: in a rational direction (K1 coordinates), or a crossing with
/// a random line (its own radicand).
fn endpoint(
    c: &Circle,
    kind: u8,
    m: i64,
    n: i64,
    quarter: u8,
    line: (i64, i64, i64, i64),
) -> RootPoint {
    if !kind.is_multiple_of(3) {
        return pyth(c, m, n, quarter);
    }
    let (p, qq_) = (
        [
            c.center[0].clone() + q(line.0),
            c.center[1].clone() + q(line.1),
        ],
        pt(line.2, line.3),
    );
    if p != qq_ {
        if let LineCircle::TwoIntersects(a, b) = line_circle(&p, &qq_, c) {
            return if quarter.is_multiple_of(2) { a } else { b };
        }
    }
    pyth(c, m, n, quarter)
}

/// How an endpoint is drawn: kind, direction (m, n, quarter), line offsets.
type EndSpec = (u8, i64, i64, u8, (i64, i64, i64, i64));

#[derive(Clone, Debug)]
struct ArcSpec {
    cx: i64,
    cy: i64,
    r: i64,
    s: i64,
    ends: [EndSpec; 2],
    ccw: bool,
}

fn arc_spec() -> impl Strategy<Value = ArcSpec> {
    let end = (
        0u8..3,
        0i64..6,
        1i64..7,
        0u8..4,
        (-3i64..4, -3i64..4, -12i64..12, -12i64..12),
    );
    (
        -8i64..9,
        -8i64..9,
        0i64..7,
        0i64..20,
        end.clone(),
        end,
        any::<bool>(),
    )
        .prop_map(|(cx, cy, r, s, e1, e2, ccw)| ArcSpec {
            cx,
            cy,
            r,
            s,
            ends: [e1, e2],
            ccw,
        })
}

fn build(spec: &ArcSpec) -> Option<Arc> {
    let radius = int(spec.r) + SqrtSum::sqrt(&q(spec.s)).ok()?;
    let c = Circle::new(pt(spec.cx, spec.cy), radius)?;
    let e = |i: usize| {
        let (k, m, n, quarter, line) = spec.ends[i];
        endpoint(&c, k, m, n, quarter, line)
    };
    Arc::new(c.clone(), e(0), e(1), if spec.ccw { Ccw } else { Cw }).ok()
}

fn check_hit_on(h: &Hit, a: &Arc, b: &Arc) -> Result<(), TestCaseError> {
    prop_assert_eq!(h.point.side_of_circle(a.circle()), Sign::Zero);
    prop_assert_eq!(h.point.side_of_circle(b.circle()), Sign::Zero);
    prop_assert_eq!(a.place(&h.point), Some(h.on_first));
    prop_assert_eq!(b.place(&h.point), Some(h.on_second));
    for (arc, place) in [(a, h.on_first), (b, h.on_second)] {
        if place == Place::Interior {
            if let Some(on) = float_on_arc(arc, &h.point) {
                prop_assert!(on, "float sanity: {:?} on {:?}", f(&h.point), arc);
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn arc_intersections_lie_exactly_on_both_arcs(sa in arc_spec(), sb in arc_spec()) {
        let (Some(a), Some(b)) = (build(&sa), build(&sb)) else { return Ok(()) };
        let r = arc_arc(&a, &b);
        for h in hits(&r) {
            check_hit_on(h, &a, &b)?;
        }
        // No crossing of the circles was dropped that the float test puts clearly on both.
        if let CircleCircle::TwoIntersects(x, y) = circle_circle(a.circle(), b.circle()) {
            for p in [x, y] {
                let found = hits(&r).iter().any(|h| h.point.same_point(&p));
                if let (Some(u), Some(v)) = (float_on_arc(&a, &p), float_on_arc(&b, &p)) {
                    prop_assert_eq!(found, u && v);
                }
                prop_assert_eq!(found, a.contains(&p) && b.contains(&p));
            }
        }
        if let ArcArc::Overlapping(pieces) = &r {
            for piece in pieces {
                match piece {
                    Overlap::Point(p) => prop_assert!(a.contains(p) && b.contains(p)),
                    Overlap::Arc(x) => {
                        prop_assert!(a.contains(x.start()) && b.contains(x.start()));
                        prop_assert!(a.contains(x.end()) && b.contains(x.end()));
                        prop_assert_eq!(x.orientation(), a.orientation());
                    }
                }
            }
        }
    }

    #[test]
    fn segment_intersections_lie_on_segment_and_arc(sa in arc_spec(), (px, py, qx, qy) in (-12i64..12, -12i64..12, -12i64..12, -12i64..12)) {
        let Some(a) = build(&sa) else { return Ok(()) };
        let (p, qq_) = (pt(px, py), pt(qx, qy));
        prop_assume!(p != qq_);
        let (p_, q_) = (RootPoint::from_rational(&p), RootPoint::from_rational(&qq_));
        let seg = segment_arc(&p, &qq_, &a);
        for h in line_hits(&seg) {
            prop_assert_eq!(h.point.side_of_circle(a.circle()), Sign::Zero);
            prop_assert_eq!(h.point.orient(&p, &qq_), Sign::Zero);
            prop_assert_eq!(a.place(&h.point), Some(h.on_second));
            // Within the segment: the dot products with the ends are <= 0.
            let inside = h.point.x().cmp_exact(&p_.x().min(q_.x())) != Ordering::Less
                && h.point.x().cmp_exact(&p_.x().max(q_.x())) != Ordering::Greater;
            prop_assert!(inside);
        }
        let line = line_arc(&p, &qq_, &a);
        // The segment's hits are among the line's.
        for h in line_hits(&seg) {
            prop_assert!(line_hits(&line).iter().any(|g| g.point.same_point(&h.point)));
        }
        if let LineArc::TwoIntersects(x, y) = &line {
            prop_assert_eq!(vigil::geom::curve::cmp_along(&p, &qq_, &x.point, &y.point), Ordering::Less);
        }
    }

    #[test]
    fn mirror_and_swap_give_symmetric_answers(sa in arc_spec(), sb in arc_spec()) {
        let (Some(a), Some(b)) = (build(&sa), build(&sb)) else { return Ok(()) };
        let r = arc_arc(&a, &b);
        let (ma, mb) = (mirror_arc(&a), mirror_arc(&b));
        let m = arc_arc(&ma, &mb);
        let s = arc_arc(&b, &a);
        prop_assert_eq!(kind(&r), kind(&m));
        prop_assert_eq!(kind(&r), kind(&s));
        let (hr, hm, hs) = (hits(&r), hits(&m), hits(&s));
        prop_assert_eq!(hr.len(), hm.len());
        prop_assert_eq!(hr.len(), hs.len());
        for h in &hr {
            // Mirrored: the mirror image with the same places (mirroring also reverses the
            // orientation, so starts stay starts).
            let mh = hm.iter().find(|g| g.point.same_point(&mirror(&h.point)));
            prop_assert!(mh.is_some());
            if let Some(g) = mh {
                prop_assert_eq!((g.on_first, g.on_second), (h.on_first, h.on_second));
            }
            // Swapped: the same point with the places swapped.
            let sh = hs.iter().find(|g| g.point.same_point(&h.point));
            prop_assert!(sh.is_some());
            if let Some(g) = sh {
                prop_assert_eq!((g.on_first, g.on_second), (h.on_second, h.on_first));
            }
        }
        // Extremes and vertical crossings mirror too: x ↦ −x swaps min and max.
        let ((lo, hi), (mlo, mhi)) = (x_extremes(&a), x_extremes(&ma));
        prop_assert_eq!(mlo.cmp_exact(&-&hi), Ordering::Equal);
        prop_assert_eq!(mhi.cmp_exact(&-&lo), Ordering::Equal);
        let c = qq(sa.cx * 2 + 1, 2);
        let (ys, mys) = (vertical_crossings(&a, &c), vertical_crossings(&ma, &-&c));
        prop_assert_eq!(ys.len(), mys.len());
        for (y, my) in ys.iter().zip(&mys) {
            prop_assert_eq!(y.cmp_exact(my), Ordering::Equal);
        }
        if let (ArcArc::TwoIntersects(x, _), ArcArc::TwoIntersects(_, my)) = (&r, &m) {
            // Mirroring swaps left and right of the centre line.
            prop_assert!(my.point.same_point(&mirror(&x.point)));
        }
        if let (ArcArc::Overlapping(pr), ArcArc::Overlapping(pm)) = (&r, &m) {
            prop_assert_eq!(pr.len(), pm.len());
            for (x, y) in pr.iter().zip(pm) {
                match (x, y) {
                    (Overlap::Point(u), Overlap::Point(v)) => prop_assert!(v.same_point(&mirror(u))),
                    (Overlap::Arc(u), Overlap::Arc(v)) => {
                        prop_assert!(v.start().same_point(&mirror(u.start())));
                        prop_assert!(v.end().same_point(&mirror(u.end())));
                        prop_assert_eq!(u.is_full(), v.is_full());
                    }
                    _ => prop_assert!(false, "piece kinds differ"),
                }
            }
        }
    }

    #[test]
    fn vertical_crossings_are_ordered_and_on_the_arc(sa in arc_spec(), (cn, cd) in (-40i64..40, 1i64..4)) {
        let Some(a) = build(&sa) else { return Ok(()) };
        let c = qq(cn, cd);
        let ys = vertical_crossings(&a, &c);
        for w in ys.windows(2) {
            prop_assert_eq!(w[0].cmp_exact(&w[1]), Ordering::Less);
        }
        let x = SqrtSum::from_rational(c.clone());
        for y in &ys {
            let p = RootPoint { ax: x.clone(), ay: y.alpha().clone(), bx: SqrtSum::zero(), by: y.beta().clone(), gamma: y.gamma().clone() };
            prop_assert!(a.contains(&p));
        }
        // Float reference: the circle's crossings kept by the float on-arc test, when clear.
        let circle = a.circle();
        let (cx, cy, rr) = (ratio(&circle.center[0]), ratio(&circle.center[1]), circle.radius.to_f64_approx());
        let cf = ratio(&c);
        let h = rr * rr - (cf - cx) * (cf - cx);
        if h > 1e-6 {
            let mut expect = Vec::new();
            let mut clear = true;
            for yf in [cy - h.sqrt(), cy + h.sqrt()] {
                // Angle test in floats directly.
                let ang = |px: f64, py: f64| (py - cy).atan2(px - cx);
                let (s, e) = match a.orientation() { Ccw => (a.start(), a.end()), Cw => (a.end(), a.start()) };
                let (sx, sy) = f(s);
                let (ex, ey) = f(e);
                let span = (ang(ex, ey) - ang(sx, sy)).rem_euclid(TAU);
                let at = (ang(cf, yf) - ang(sx, sy)).rem_euclid(TAU);
                if a.is_full() { expect.push(yf); continue; }
                if at.min(TAU - at) < 1e-7 || (at - span).abs() < 1e-7 { clear = false; }
                if at < span { expect.push(yf); }
            }
            if clear {
                prop_assert_eq!(ys.len(), expect.len());
                for (y, e) in ys.iter().zip(&expect) {
                    prop_assert!((y.to_f64_approx() - e).abs() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn x_extremes_match_brute_force(sa in arc_spec()) {
        let Some(a) = build(&sa) else { return Ok(()) };
        let (lo, hi) = x_extremes(&a);
        // Brute force: every candidate on the arc, min and max by exact comparison.
        let circle = a.circle();
        let (l, r) = circle.x_extremes();
        let cy = SqrtSum::from_rational(circle.center[1].clone());
        let k1 = |x: SqrtSum| RootPoint { ax: x, ay: cy.clone(), bx: SqrtSum::zero(), by: SqrtSum::zero(), gamma: SqrtSum::zero() };
        let mut cands: Vec<OneRoot> = Vec::new();
        for p in [a.start().clone(), a.end().clone(), k1(l), k1(r)] {
            if a.contains(&p) {
                cands.push(p.x());
            }
        }
        let min = cands.iter().min().cloned();
        let max = cands.iter().max().cloned();
        prop_assert_eq!(min.map(|m| m.cmp_exact(&lo)), Some(Ordering::Equal));
        prop_assert_eq!(max.map(|m| m.cmp_exact(&hi)), Some(Ordering::Equal));
        // Float sampling of the arc stays within [lo, hi] (with slack) and gets close to both.
        let (cx, cyf, rr) = (ratio(&circle.center[0]), ratio(&circle.center[1]), circle.radius.to_f64_approx());
        let s = match a.orientation() { Ccw => a.start(), Cw => a.end() };
        let e = match a.orientation() { Ccw => a.end(), Cw => a.start() };
        let (sx, sy) = f(s);
        let th0 = (sy - cyf).atan2(sx - cx);
        let span = if a.is_full() { TAU } else { angle_from(circle, s, e) };
        let (mut smin, mut smax) = (f64::INFINITY, f64::NEG_INFINITY);
        for k in 0..=4000 {
            let x = cx + rr * (th0 + span * k as f64 / 4000.0).cos();
            smin = smin.min(x);
            smax = smax.max(x);
        }
        let (lof, hif) = (lo.to_f64_approx(), hi.to_f64_approx());
        prop_assert!(smin >= lof - 1e-6 && smax <= hif + 1e-6);
        prop_assert!((smin - lof).abs() < 1e-3 * rr.max(1.0) && (smax - hif).abs() < 1e-3 * rr.max(1.0));
    }

    #[test]
    fn order_along_arc_matches_angles(sa in arc_spec(), picks in proptest::collection::vec((0i64..6, 1i64..7, 0u8..4), 2..6)) {
        let Some(a) = build(&sa) else { return Ok(()) };
        let c = a.circle().clone();
        let pts: Vec<RootPoint> = picks.iter().map(|&(m, n, qd)| pyth(&c, m, n, qd)).collect();
        let s = a.start();
        for p in &pts {
            for r in &pts {
                let o = cmp_along_arc(&a, p, r);
                // Antisymmetric and consistent with exact equality.
                prop_assert_eq!(o.reverse(), cmp_along_arc(&a, r, p));
                prop_assert_eq!(o == Ordering::Equal, p.same_point(r));
                let (ap, ar) = (angle_from(&c, s, p), angle_from(&c, s, r));
                let (ap, ar) = match a.orientation() {
                    Ccw => (ap, ar),
                    Cw => ((TAU - ap) % TAU, (TAU - ar) % TAU),
                };
                let clear = |t: f64| t > 1e-7 && t < TAU - 1e-7;
                if clear(ap) && clear(ar) && (ap - ar).abs() > 1e-7 {
                    prop_assert_eq!(o, ap.partial_cmp(&ar).unwrap_or(Ordering::Equal));
                }
                // orient agrees with the definition for three distinct points.
                if !p.same_point(s) && !r.same_point(s) && !p.same_point(r) {
                    prop_assert!(orient(s, p, r) != Sign::Zero);
                }
            }
        }
    }
}

fn same_circle_end() -> impl Strategy<Value = EndSpec> {
    (
        0u8..3,
        0i64..5,
        1i64..5,
        0u8..4,
        (-3i64..4, -3i64..4, -12i64..12, -12i64..12),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Two arcs of one circle (the second given with a differently written radius): a point of
    /// the circle is in the reported common part iff it is on both arcs, for a grid of points
    /// and all endpoints; the answer is mirror-symmetric.
    #[test]
    fn same_circle_overlaps_match_membership(
        (cx, cy, r, s) in (-5i64..6, -5i64..6, 0i64..4, 0i64..12),
        ends in proptest::collection::vec(same_circle_end(), 4),
        (ccw1, ccw2) in (any::<bool>(), any::<bool>()),
    ) {
        let radius = int(r) + SqrtSum::sqrt(&q(s)).unwrap();
        let Some(c) = Circle::new(pt(cx, cy), radius.clone()) else { return Ok(()) };
        // 2√s/2 + r: the same value built another way.
        let c_alt = Circle::new(pt(cx, cy), SqrtSum::sqrt(&q(4 * s)).unwrap().mul_rational(&qq(1, 2)) + int(r)).unwrap();
        let e = |i: usize, c: &Circle| { let (k, m, n, quarter, line) = ends[i]; endpoint(c, k, m, n, quarter, line) };
        let a = arc(&c, e(0, &c), e(1, &c), if ccw1 { Ccw } else { Cw });
        let b = arc(&c_alt, e(2, &c_alt), e(3, &c_alt), if ccw2 { Ccw } else { Cw });
        let r = arc_arc(&a, &b);
        let pieces: Vec<Overlap> = match &r {
            ArcArc::Overlapping(p) => p.clone(),
            ArcArc::NoIntersect => Vec::new(),
            other => return Err(TestCaseError::fail(format!("same circle gave {other:?}"))),
        };
        prop_assert!(pieces.len() <= 2);
        let in_pieces = |x: &RootPoint| pieces.iter().filter(|p| match p {
            Overlap::Point(y) => y.same_point(x),
            Overlap::Arc(y) => y.contains(x),
        }).count();
        let mut probes: Vec<RootPoint> = [a.start(), a.end(), b.start(), b.end()].into_iter().cloned().collect();
        for m in 0..4 { for n in 1..5 { for quarter in 0..4 { probes.push(pyth(&c, m, n, quarter)); } } }
        for x in &probes {
            let both = a.contains(x) && b.contains(x);
            // In exactly one piece when on both arcs (pieces are disjoint), else in none.
            prop_assert_eq!(in_pieces(x), usize::from(both), "{:?}", overlap_summary(&r));
        }
        // Consecutive pieces follow a's orientation and order.
        for w in pieces.windows(2) {
            let start = |p: &Overlap| match p { Overlap::Point(y) => y.clone(), Overlap::Arc(y) => y.start().clone() };
            prop_assert_eq!(cmp_along_arc(&a, &start(&w[0]), &start(&w[1])), Ordering::Less);
        }
        let m = arc_arc(&mirror_arc(&a), &mirror_arc(&b));
        prop_assert_eq!(kind(&m), kind(&r));
        if let ArcArc::Overlapping(pm) = &m {
            prop_assert_eq!(pm.len(), pieces.len());
            for (x, y) in pieces.iter().zip(pm) {
                match (x, y) {
                    (Overlap::Point(u), Overlap::Point(v)) => prop_assert!(v.same_point(&mirror(u))),
                    (Overlap::Arc(u), Overlap::Arc(v)) => {
                        prop_assert!(v.start().same_point(&mirror(u.start())) && v.end().same_point(&mirror(u.end())));
                    }
                    _ => prop_assert!(false, "piece kinds differ"),
                }
            }
        }
        // Swapped: the same common part (membership of every probe).
        let sw = arc_arc(&b, &a);
        prop_assert_eq!(kind(&sw), kind(&r));
        let swapped_pieces: Vec<Overlap> = match &sw {
            ArcArc::Overlapping(p) => p.clone(),
            _ => Vec::new(),
        };
        for x in &probes {
            let n = swapped_pieces.iter().filter(|p| match p {
                Overlap::Point(y) => y.same_point(x),
                Overlap::Arc(y) => y.contains(x),
            }).count();
            prop_assert_eq!(n, in_pieces(x));
        }
    }
}

/// The fuzz entry point on deterministic pseudo-random inputs (the fuzz target itself needs
/// cargo-fuzz; this keeps its invariants exercised by `cargo test`).
#[test]
fn fuzz_entry_point_on_pseudo_random_inputs() {
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    for len in [0usize, 5, 30, 60, 64, 80].into_iter().cycle().take(1500) {
        let data: Vec<u8> = (0..len)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 24) as u8
            })
            .collect();
        vigil::testing::fuzzing::arcs(&data);
    }
}

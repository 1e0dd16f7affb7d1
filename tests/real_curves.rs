//! Curve primitives on the `Real` rung (`geom::real_curve`): the forced `Real` path agrees
//! exactly with the lower rung (`geom::curve`, OneRoot arithmetic) on rational centres;
//! circles centred at constructed points give intersection points that lie exactly on both
//! curves, planted tangencies are reported as such, vertical crossings are ordered as an
//! independent fixed-point reference says, and mirroring the plane mirrors every answer.
//!
//! Each test prints how its `Real` signs were settled (`cargo test --release --test
//! real_curves -- --nocapture`), in particular how often the separation bound was needed.

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use vigil::exact::stats::{self, SignCounters};
use vigil::exact::{Rational, Real, Sign, SqrtSum};
use vigil::geom::curve::{self, Circle, CircleCircle, LineCircle, QPoint, RootPoint};
use vigil::geom::real_curve::{
    circle_circle, circle_circle_real, line_circle, line_circle_real, orient, segment_circle,
    segment_circle_real, segment_segment, vertical_crossings, vertical_crossings_real, RealCircle,
    RealCircleCircle, RealCurveError, RealLine, RealLineCircle, RealPoint, RealSegment,
    SegmentSegment,
};

// ---------------------------------------------------------------------------------------------
// Helpers.
// ---------------------------------------------------------------------------------------------

fn q(n: i64) -> Rational {
    Rational::from_integer(BigInt::from(n))
}
fn qr(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}
fn pt(x: i64, y: i64) -> QPoint {
    [q(x), q(y)]
}
fn rp(x: i64, y: i64) -> RealPoint {
    RealPoint::from(&pt(x, y))
}
fn int(n: i64) -> SqrtSum {
    SqrtSum::from_integer(n)
}
fn root(n: i64) -> SqrtSum {
    SqrtSum::sqrt(&q(n)).unwrap()
}
fn real(n: i64) -> Real {
    Real::from_integer(n)
}
fn realq(n: i64, d: i64) -> Real {
    Real::from_rational(qr(n, d))
}

/// Deterministic xorshift64*.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> i64 {
        (self.next() % n) as i64
    }
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below((hi - lo + 1) as u64)
    }
}

fn rand_radius(rng: &mut Rng) -> SqrtSum {
    match rng.below(4) {
        0 => int(rng.range(1, 6)),
        1 => root(rng.range(2, 14)),
        2 => int(rng.range(1, 3)) + root(rng.range(2, 7)).mul_rational(&qr(rng.range(1, 3), 2)),
        _ => SqrtSum::from_rational(qr(rng.range(1, 20), rng.range(1, 4))),
    }
}

fn rand_qpoint(rng: &mut Rng) -> QPoint {
    if rng.below(3) == 0 {
        [qr(rng.range(-9, 9), 2), qr(rng.range(-9, 9), 2)]
    } else {
        pt(rng.range(-4, 4), rng.range(-4, 4))
    }
}

fn circle(c: QPoint, r: SqrtSum) -> Circle {
    Circle::new(c, r).unwrap()
}

fn lift(p: &RootPoint) -> RealPoint {
    RealPoint::from(p)
}

fn on_circle(p: &RealPoint, c: &RealCircle) -> bool {
    c.side(p) == Sign::Zero
}

/// The mirror image of a rational point.
fn mirror_q(p: &QPoint) -> QPoint {
    [-&p[0], p[1].clone()]
}

fn report(name: &str) -> SignCounters {
    let s = stats::snapshot();
    println!(
        "[real_curves] {name}: Real rung {{ filter: {}, refinement: {}, symbolic zero: {}, \
         separation bound: {} }}; OneRoot decisions {}, SqrtSum decisions {}",
        s.real.filter,
        s.real.refinement,
        s.real.symbolic_zero,
        s.real.separation_bound,
        s.one_root.total(),
        s.sqrt_sum.total()
    );
    s
}

// ---------------------------------------------------------------------------------------------
// An independent high-precision reference: fixed point with F fractional bits, no shared code
// with the library's Real evaluation (only SqrtSum's term list is read).
// ---------------------------------------------------------------------------------------------

const F: usize = 480;

#[derive(Clone, Debug)]
struct Fx(BigInt);

impl Fx {
    fn rat(r: &Rational) -> Fx {
        Fx((r.numer() << F) / r.denom())
    }
    fn int(n: i64) -> Fx {
        Fx(BigInt::from(n) << F)
    }
    fn add(&self, o: &Fx) -> Fx {
        Fx(&self.0 + &o.0)
    }
    fn sub(&self, o: &Fx) -> Fx {
        Fx(&self.0 - &o.0)
    }
    fn mul(&self, o: &Fx) -> Fx {
        Fx((&self.0 * &o.0) >> F)
    }
    fn div(&self, o: &Fx) -> Fx {
        Fx((&self.0 << F) / &o.0)
    }
    fn sqrt(&self) -> Fx {
        if self.0.is_negative() {
            Fx(BigInt::zero())
        } else {
            Fx((&self.0 << F).sqrt())
        }
    }
    fn sqrt_sum(s: &SqrtSum) -> Fx {
        s.terms().fold(Fx::int(0), |acc, (c, k)| {
            let r = Fx(k.clone() << F).sqrt();
            acc.add(&Fx::rat(c).mul(&r))
        })
    }
    fn to_rational(&self) -> Rational {
        Rational::new(self.0.clone(), BigInt::one() << F)
    }
    fn to_f64(&self) -> f64 {
        self.to_rational().to_f64().unwrap()
    }
    /// 2^-360: far above the reference's rounding error, far below the gaps that matter.
    fn tol() -> Rational {
        Rational::new(BigInt::one(), BigInt::one() << 360)
    }
    fn close(&self, o: &Fx) -> bool {
        (self.to_rational() - o.to_rational()).abs() < Fx::tol()
    }
}

/// The reference value of a `Real` is within the tolerance: decided by exact `Real` signs of
/// non-zero differences (no separation bound involved).
fn real_near(x: &Real, r: &Fx) -> bool {
    let diff = x.sub(&Real::from_rational(r.to_rational()));
    let tol = Real::from_rational(Fx::tol());
    diff < tol && diff > tol.neg()
}

/// The two intersection points of two rational circles, computed independently in fixed
/// point (first on the left of c1 → c2, as documented by `curve::circle_circle`).
fn fx_circle_circle(c1: &Circle, c2: &Circle) -> [(Fx, Fx); 2] {
    let (x1, y1) = (Fx::rat(&c1.center[0]), Fx::rat(&c1.center[1]));
    let (dx, dy) = (
        Fx::rat(&c2.center[0]).sub(&x1),
        Fx::rat(&c2.center[1]).sub(&y1),
    );
    let l = dx.mul(&dx).add(&dy.mul(&dy));
    let (r1, r2) = (Fx::sqrt_sum(&c1.radius), Fx::sqrt_sum(&c2.radius));
    let (r1s, r2s) = (r1.mul(&r1), r2.mul(&r2));
    let s = l.add(&r1s).sub(&r2s).div(&l.mul(&Fx::int(2)));
    let t = r1s.div(&l).sub(&s.mul(&s)).sqrt();
    let bx = x1.add(&s.mul(&dx));
    let by = y1.add(&s.mul(&dy));
    [
        (bx.sub(&t.mul(&dy)), by.add(&t.mul(&dx))),
        (bx.add(&t.mul(&dy)), by.sub(&t.mul(&dx))),
    ]
}

/// A constructed point with its independent reference.
#[derive(Clone)]
struct Built {
    p: RealPoint,
    r: (Fx, Fx),
}

/// The intersection points of two rational circles that cross, lifted to `RealPoint`s.
fn crossing_points(c1: &Circle, c2: &Circle) -> [Built; 2] {
    let refs = fx_circle_circle(c1, c2);
    match curve::circle_circle(c1, c2) {
        CircleCircle::TwoIntersects(a, b) => {
            let [ra, rb] = refs;
            [Built { p: lift(&a), r: ra }, Built { p: lift(&b), r: rb }]
        }
        other => panic!("expected two crossings: {other:?}"),
    }
}

/// A few constructed points with different radicands.
fn constructed_points() -> Vec<Built> {
    let mut out = Vec::new();
    let pairs = [
        (circle(pt(0, 0), int(5)), circle(pt(4, 1), root(11))),
        (circle(pt(-1, 2), int(3)), circle(pt(2, -1), int(4))),
        (
            circle(pt(1, 1), int(1) + root(2)),
            circle(pt(3, 0), root(5)),
        ),
    ];
    for (a, b) in &pairs {
        let [p, r] = crossing_points(a, b);
        assert!(p.p.as_qpoint().is_none() && r.p.as_qpoint().is_none());
        out.push(p);
        out.push(r);
    }
    out
}

/// One constructed point of each pair above: three different radicands (the expensive
/// tests pair them up cyclically).
fn three_points() -> Vec<Built> {
    constructed_points().into_iter().step_by(2).collect()
}

// ---------------------------------------------------------------------------------------------
// 1. The forced Real path agrees exactly with curve.rs on rational centres.
// ---------------------------------------------------------------------------------------------

fn same_cc(lo: &CircleCircle, hi: &RealCircleCircle) -> bool {
    match (lo, hi) {
        (CircleCircle::NoIntersect, RealCircleCircle::NoIntersect)
        | (CircleCircle::Overlapping, RealCircleCircle::Overlapping) => true,
        (CircleCircle::Tangent(a), RealCircleCircle::Tangent(b)) => lift(a) == *b,
        (CircleCircle::TwoIntersects(a1, a2), RealCircleCircle::TwoIntersects(b1, b2)) => {
            lift(a1) == *b1 && lift(a2) == *b2
        }
        _ => false,
    }
}

fn same_lc(lo: &LineCircle, hi: &RealLineCircle) -> bool {
    match (lo, hi) {
        (LineCircle::NoIntersect, RealLineCircle::NoIntersect) => true,
        (LineCircle::Tangent(a), RealLineCircle::Tangent(b))
        | (LineCircle::OneIntersect(a), RealLineCircle::OneIntersect(b)) => lift(a) == *b,
        (LineCircle::TwoIntersects(a1, a2), RealLineCircle::TwoIntersects(b1, b2)) => {
            lift(a1) == *b1 && lift(a2) == *b2
        }
        _ => false,
    }
}

fn cc_case(r: &RealCircleCircle) -> usize {
    match r {
        RealCircleCircle::NoIntersect => 0,
        RealCircleCircle::Tangent(_) => 1,
        RealCircleCircle::TwoIntersects(..) => 2,
        RealCircleCircle::Overlapping => 3,
    }
}

fn lc_case(r: &RealLineCircle) -> usize {
    match r {
        RealLineCircle::NoIntersect => 0,
        RealLineCircle::Tangent(_) => 1,
        RealLineCircle::OneIntersect(_) => 2,
        RealLineCircle::TwoIntersects(..) => 3,
    }
}

/// Random rational-centre circle pairs, plus planted tangencies and equal circles.
fn rational_circle_pairs(rng: &mut Rng, n: usize) -> Vec<(Circle, Circle)> {
    let mut out = Vec::new();
    for i in 0..n {
        let c1 = circle(rand_qpoint(rng), rand_radius(rng));
        let c2 = match i % 5 {
            // External or internal tangency along a 3-4-5 direction: |d| = 5k.
            0 | 1 => {
                let k = rng.range(1, 2);
                let (sx, sy) = (3 * k * (1 - 2 * rng.below(2)), 4 * k);
                let c = [&c1.center[0] + q(sx), &c1.center[1] + q(sy)];
                let dist = int(5 * k);
                let r = if i % 5 == 0 {
                    &dist - &c1.radius
                } else {
                    &dist + &c1.radius
                };
                if r.sign() != Sign::Positive {
                    circle(rand_qpoint(rng), rand_radius(rng))
                } else {
                    circle(c, r)
                }
            }
            // Tangency with radicals: |d| = m√2, radii √2 and (m − 1)√2 (or (m + 1)√2).
            2 => {
                let m = rng.range(2, 4);
                let c1 = circle(c1.center.clone(), root(2));
                let c = [&c1.center[0] + q(m), &c1.center[1] - q(m)];
                let r = root(2).mul_rational(&q(m - 1 + 2 * rng.below(2)));
                out.push((c1, circle(c, r)));
                continue;
            }
            3 if rng.below(4) == 0 => c1.clone(),
            _ => circle(rand_qpoint(rng), rand_radius(rng)),
        };
        out.push((c1, c2));
    }
    out
}

#[test]
fn forced_real_tier_agrees_exactly_with_curve_rs() {
    stats::reset();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut cc_seen = [0usize; 4];
    for (a, b) in rational_circle_pairs(&mut rng, 120) {
        let lo = curve::circle_circle(&a, &b);
        let (ra, rb) = (RealCircle::from(&a), RealCircle::from(&b));
        let hi = circle_circle_real(&ra, &rb);
        assert!(same_cc(&lo, &hi), "{a:?} {b:?}: {lo:?} vs {hi:?}");
        cc_seen[cc_case(&hi)] += 1;
        // Built from Reals, the circles are recognised as lower-rung circles and delegated.
        let na =
            RealCircle::new(RealPoint::from(&a.center), Real::from_sqrt_sum(&a.radius)).unwrap();
        let nb =
            RealCircle::new(RealPoint::from(&b.center), Real::from_sqrt_sum(&b.radius)).unwrap();
        assert!(na.as_circle().is_some() && nb.as_circle().is_some());
        assert!(same_cc(&lo, &circle_circle(&na, &nb)));
        // Swapping the circles swaps the two points (left of c2 → c1).
        if let (RealCircleCircle::TwoIntersects(p, r), RealCircleCircle::TwoIntersects(p2, r2)) =
            (&hi, circle_circle_real(&rb, &ra))
        {
            assert!(p == &r2 && r == &p2);
        }
    }
    println!("circle-circle cases (none, tangent, two, overlapping): {cc_seen:?}");
    assert!(
        cc_seen.iter().all(|&n| n > 0),
        "every case occurs: {cc_seen:?}"
    );

    // Lines and segments: random rational endpoints, plus chords between rational points of
    // the circle x² + y² = 25 shifted (endpoints exactly on the circle) and tangent lines.
    let mut lc_seen = [0usize; 4];
    let mut sc_seen = [0usize; 4];
    let on25 = [
        pt(5, 0),
        pt(3, 4),
        pt(0, 5),
        pt(-4, 3),
        pt(-5, 0),
        pt(-3, -4),
        pt(4, -3),
    ];
    for i in 0..140 {
        let (c, p, r) = match i % 4 {
            0 => {
                let o = rand_qpoint(&mut rng);
                let a = &on25[rng.below(7) as usize];
                let b = &on25[rng.below(7) as usize];
                let shift = |v: &QPoint| [&v[0] + &o[0], &v[1] + &o[1]];
                // An endpoint on the circle and the other one on the chord or beyond it.
                let t = qr(rng.range(-2, 6), 4);
                let b2 = [&a[0] + &t * (&b[0] - &a[0]), &a[1] + &t * (&b[1] - &a[1])];
                (circle(o.clone(), int(5)), shift(a), shift(&b2))
            }
            1 => {
                // Tangent at (cx + r, cy) when the radius is rational: the vertical line.
                let o = rand_qpoint(&mut rng);
                let r = rng.range(1, 4);
                let x = &o[0] + q(r);
                (
                    circle(o.clone(), int(r)),
                    [x.clone(), q(rng.range(-6, 0))],
                    [x, q(rng.range(1, 6))],
                )
            }
            _ => (
                circle(rand_qpoint(&mut rng), rand_radius(&mut rng)),
                rand_qpoint(&mut rng),
                rand_qpoint(&mut rng),
            ),
        };
        if p == r {
            continue;
        }
        let rc = RealCircle::from(&c);
        let line = RealLine::new(RealPoint::from(&p), RealPoint::from(&r)).unwrap();
        let seg = RealSegment::new(RealPoint::from(&p), RealPoint::from(&r)).unwrap();
        let lo = curve::line_circle(&p, &r, &c);
        let hi = line_circle_real(&line, &rc);
        assert!(
            same_lc(&lo, &hi),
            "line {p:?} {r:?} {c:?}: {lo:?} vs {hi:?}"
        );
        lc_seen[lc_case(&hi)] += 1;
        let lo = curve::segment_circle(&p, &r, &c);
        let hi = segment_circle_real(&seg, &rc);
        assert!(
            same_lc(&lo, &hi),
            "segment {p:?} {r:?} {c:?}: {lo:?} vs {hi:?}"
        );
        assert!(same_lc(&lo, &segment_circle(&seg, &rc)));
        sc_seen[lc_case(&hi)] += 1;
    }
    println!("line-circle cases (none, tangent, one, two): {lc_seen:?}; segment: {sc_seen:?}");
    assert!(lc_seen[0] > 0 && lc_seen[1] > 0 && lc_seen[3] > 0);
    assert!(sc_seen.iter().all(|&n| n > 0), "{sc_seen:?}");

    // Vertical crossings, including tangent lines x = cx ± r.
    let mut vc_seen = [0usize; 3];
    for _ in 0..80 {
        let c = circle(rand_qpoint(&mut rng), rand_radius(&mut rng));
        let x = if rng.below(3) == 0 {
            match c.radius.as_rational() {
                Some(r) => &c.center[0] + r,
                None => q(rng.range(-6, 6)),
            }
        } else {
            qr(rng.range(-12, 12), 2)
        };
        let lo = curve::vertical_crossings(&c, &x);
        let hi = vertical_crossings_real(&RealCircle::from(&c), &x);
        assert_eq!(lo.len(), hi.len());
        for (a, b) in lo.iter().zip(&hi) {
            assert!(Real::from_one_root(a) == *b);
        }
        vc_seen[hi.len()] += 1;
    }
    assert!(vc_seen.iter().all(|&n| n > 0), "{vc_seen:?}");
    report("forced Real vs curve.rs");
}

#[test]
fn delegated_path_does_not_touch_the_separation_bound() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let pairs = rational_circle_pairs(&mut rng, 60);
    let lifted: Vec<(RealCircle, RealCircle)> = pairs
        .iter()
        .map(|(a, b)| (RealCircle::from(a), RealCircle::from(b)))
        .collect();
    let xs: Vec<Rational> = (0..lifted.len()).map(|_| q(rng.range(-4, 4))).collect();
    let line = RealLine::new(rp(-7, 1), rp(6, 2)).unwrap();
    let seg = RealSegment::new(rp(-2, -3), rp(3, 1)).unwrap();
    stats::reset();
    let mut cc = Vec::new();
    let mut vc = Vec::new();
    let mut lc = Vec::new();
    for ((a, b), x) in lifted.iter().zip(&xs) {
        cc.push(circle_circle(a, b));
        vc.push(vertical_crossings(a, x));
        lc.push((line_circle(&line, a), segment_circle(&seg, a)));
    }
    let delegated = report("delegated (rational centres, SqrtSum radii)");
    assert_eq!(
        delegated.real.separation_bound, 0,
        "the delegated path stays on the lower rungs"
    );
    // The classification was done on the lower rungs: OneRoot / SqrtSum signs were recorded.
    // (The Real decisions are the positivity tests of radicands when lifting results.)
    assert!(delegated.one_root.total() + delegated.sqrt_sum.total() > 0);

    // The same questions on the forced Real path, for comparison (counts printed only).
    stats::reset();
    for (i, ((a, b), x)) in lifted.iter().zip(&xs).enumerate() {
        assert_eq!(cc_case(&cc[i]), cc_case(&circle_circle_real(a, b)));
        assert_eq!(vc[i].len(), vertical_crossings_real(a, x).len());
        assert_eq!(lc_case(&lc[i].0), lc_case(&line_circle_real(&line, a)));
        assert_eq!(lc_case(&lc[i].1), lc_case(&segment_circle_real(&seg, a)));
    }
    report("forced Real on the same inputs (classification only)");
}

// ---------------------------------------------------------------------------------------------
// 2. Circles centred at constructed points.
// ---------------------------------------------------------------------------------------------

#[test]
fn circles_through_constructed_points_meet_exactly() {
    stats::reset();
    let pts = three_points();
    let a = rp(1, -3);
    let mut checked = 0;
    for (i, p) in pts.iter().enumerate() {
        let qpt = &pts[(i + 1) % pts.len()];
        // Centred at P through Q: Q is on it exactly, and it is not a lower-rung circle.
        let through_q = RealCircle::from_squared_radius(p.p.clone(), p.p.dist2(&qpt.p)).unwrap();
        assert!(through_q.as_circle().is_none());
        assert!(on_circle(&qpt.p, &through_q));
        assert_eq!(through_q.side(&p.p), Sign::Negative);
        // Centred at P and at Q, both through A: they cross at A and one other point.
        let ca = RealCircle::from_squared_radius(p.p.clone(), p.p.dist2(&a)).unwrap();
        let cb = RealCircle::from_squared_radius(qpt.p.clone(), qpt.p.dist2(&a)).unwrap();
        match circle_circle(&ca, &cb) {
            RealCircleCircle::TwoIntersects(x, y) => {
                for z in [&x, &y] {
                    assert!(on_circle(z, &ca) && on_circle(z, &cb));
                }
                assert!(x == a || y == a, "A is one of the crossings");
                assert!(x != y);
                // Documented order: first on the left of P → Q.
                assert_eq!(orient(&p.p, &qpt.p, &x), Sign::Positive);
                assert_eq!(orient(&p.p, &qpt.p, &y), Sign::Negative);
                checked += 1;
            }
            other => panic!("{other:?}"),
        }
        // A circle centred at Q with a radius in SqrtSum, against the circle through Q.
        let cs = RealCircle::new(qpt.p.clone(), Real::from_sqrt_sum(&(int(1) + root(3)))).unwrap();
        match circle_circle(&cs, &through_q) {
            RealCircleCircle::NoIntersect => {}
            RealCircleCircle::TwoIntersects(x, y) => {
                assert!(on_circle(&x, &cs) && on_circle(&x, &through_q));
                // (About 2 s per point: the second one is checked once.)
                assert!(i > 0 || (on_circle(&y, &cs) && on_circle(&y, &through_q)));
                checked += 1;
            }
            other => panic!("{other:?}"),
        }
        // Vertical lines through b.x and a few others: points on the circle, on the line.
        for c in [q(-2), qr(1, 3), q(0), q(2)] {
            let ys = vertical_crossings(&ca, &c);
            assert!(ys.windows(2).all(|w| w[0] < w[1]));
            for y in &ys {
                let z = RealPoint::new(Real::from_rational(c.clone()), y.clone());
                assert!(on_circle(&z, &ca));
                checked += 1;
            }
        }
    }
    assert!(checked >= 20, "{checked}");
    report("circles through constructed points");
}

#[test]
fn planted_tangencies_at_constructed_centres_are_exact() {
    stats::reset();
    let pts = three_points();
    let mut tangents = 0;
    for (i, p) in pts.iter().enumerate() {
        let qq = &pts[(i + 1) % pts.len()].p;
        let p = &p.p;
        let dist = p.dist2(qq).sqrt().unwrap();
        // r1 = a third of the distance.
        let r1 = dist.mul(&realq(1, 3));
        let c1 = RealCircle::new(p.clone(), r1.clone()).unwrap();
        // External: r1 + r2 = |PQ| exactly.
        let ext = RealCircle::new(qq.clone(), dist.sub(&r1)).unwrap();
        match circle_circle(&c1, &ext) {
            RealCircleCircle::Tangent(t) => {
                assert!(on_circle(&t, &c1) && on_circle(&t, &ext));
                // The tangent point is on the segment PQ.
                let seg = RealSegment::new(p.clone(), qq.clone()).unwrap();
                assert!(seg.contains(&t));
                tangents += 1;
            }
            other => panic!("external tangency: {other:?}"),
        }
        // Internal: r2 = r1 + |PQ|, seen from both circles.
        let int_ = RealCircle::new(qq.clone(), dist.add(&r1)).unwrap();
        for r in [circle_circle(&c1, &int_), circle_circle(&int_, &c1)] {
            match r {
                RealCircleCircle::Tangent(t) => {
                    assert!(on_circle(&t, &c1) && on_circle(&t, &int_));
                    assert_eq!(orient(p, qq, &t), Sign::Zero);
                    tangents += 1;
                }
                other => panic!("internal tangency: {other:?}"),
            }
        }
        // Just apart and just crossing: the radius sum misses |PQ| by 10^-40.
        let eps = Real::from_rational(Rational::new(BigInt::one(), BigInt::from(10).pow(40)));
        let apart = RealCircle::new(qq.clone(), dist.sub(&r1).sub(&eps)).unwrap();
        let cross = RealCircle::new(qq.clone(), dist.sub(&r1).add(&eps)).unwrap();
        assert!(matches!(
            circle_circle(&c1, &apart),
            RealCircleCircle::NoIntersect
        ));
        match circle_circle(&c1, &cross) {
            // Proving these points exactly on the circles needs bounds of 250k-540k bits
            // (seconds each): checked once.
            RealCircleCircle::TwoIntersects(x, _) if i == 0 => assert!(on_circle(&x, &cross)),
            RealCircleCircle::TwoIntersects(..) => {}
            other => panic!("{other:?}"),
        }
        // The same circle built from a different DAG: Overlapping; concentric: none.
        let p_again = RealPoint::new(
            p.x.add(&qq.x).sub(&qq.x),
            p.y.mul(&real(3)).mul(&realq(1, 3)),
        );
        let again = RealCircle::from_squared_radius(p_again, r1.mul(&r1)).unwrap();
        assert!(matches!(
            circle_circle(&c1, &again),
            RealCircleCircle::Overlapping
        ));
        let bigger = RealCircle::new(p.clone(), r1.add(&eps)).unwrap();
        assert!(matches!(
            circle_circle(&c1, &bigger),
            RealCircleCircle::NoIntersect
        ));
        // A line at distance exactly r from P: tangent; at r ± ε it is a secant or misses.
        let (u, v) = (rp(-3, 2), rp(4, -1));
        let line = RealLine::new(u.clone(), v.clone()).unwrap();
        let d = v.minus(&u);
        let w = p.minus(&u);
        let cr = d[0].mul(&w[1]).sub(&d[1].mul(&w[0]));
        let h2 = cr
            .mul(&cr)
            .div(&d[0].mul(&d[0]).add(&d[1].mul(&d[1])))
            .unwrap();
        let touching = RealCircle::from_squared_radius(p.clone(), h2.clone()).unwrap();
        match line_circle(&line, &touching) {
            RealLineCircle::Tangent(t) => {
                assert_eq!(line.side(&t), Sign::Zero);
                assert!(on_circle(&t, &touching));
                tangents += 1;
            }
            other => panic!("tangent line: {other:?}"),
        }
        let secant = RealCircle::from_squared_radius(p.clone(), h2.add(&eps)).unwrap();
        match line_circle(&line, &secant) {
            RealLineCircle::TwoIntersects(x, y) => {
                assert!(line.side(&x) == Sign::Zero && on_circle(&y, &secant));
                // Ordered along u → v.
                let along = |z: &RealPoint| {
                    let m = z.minus(&u);
                    d[0].mul(&m[0]).add(&d[1].mul(&m[1]))
                };
                assert!(along(&x) < along(&y));
            }
            other => panic!("{other:?}"),
        }
        let missing = RealCircle::from_squared_radius(p.clone(), h2.sub(&eps)).unwrap();
        assert!(matches!(
            line_circle(&line, &missing),
            RealLineCircle::NoIntersect
        ));
        // Tangent to the vertical line x = c at (c, P.y): radius |c − P.x|.
        let c = q(7);
        let dx = Real::from_rational(c.clone()).sub(&p.x);
        let vt = RealCircle::from_squared_radius(p.clone(), dx.mul(&dx)).unwrap();
        let ys = vertical_crossings(&vt, &c);
        assert_eq!(ys.len(), 1);
        assert!(ys[0] == p.y);
        tangents += 1;
    }
    assert_eq!(tangents, 5 * pts.len());
    report("planted tangencies");
}

#[test]
fn segments_meet_circles_and_segments_at_exact_points() {
    stats::reset();
    let pts = constructed_points();
    for (i, pb) in pts.iter().enumerate() {
        let p = &pb.p;
        let a = rp(i as i64 - 2, 3 - i as i64);
        let circle = RealCircle::from_squared_radius(p.clone(), p.dist2(&a)).unwrap();
        let v = p.minus(&a);
        // Points along the diameter through A: A + k (P − A); A + 2 (P − A) is on the circle.
        let along = |k: Real| a.offset(&k, &v);
        let far = along(real(2));
        assert!(on_circle(&far, &circle));
        let cases: Vec<(RealPoint, RealPoint, &str)> = vec![
            (a.clone(), along(realq(1, 2)), "A to inside"),
            (a.clone(), far.clone(), "diameter"),
            (along(realq(1, 2)), along(real(3)), "inside to beyond"),
            (along(realq(-1, 2)), along(realq(1, 3)), "outside to inside"),
            (along(real(3)), along(real(4)), "beyond"),
        ];
        for (s, e, what) in &cases {
            let seg = RealSegment::new(s.clone(), e.clone()).unwrap();
            let r = segment_circle(&seg, &circle);
            let found: Vec<&RealPoint> = match &r {
                RealLineCircle::NoIntersect => vec![],
                RealLineCircle::OneIntersect(x) => vec![x],
                RealLineCircle::TwoIntersects(x, y) => vec![x, y],
                RealLineCircle::Tangent(_) => panic!("{what}: not tangent"),
            };
            for x in &found {
                assert!(on_circle(x, &circle) && seg.contains(x), "{what}");
            }
            match *what {
                "A to inside" => assert!(found.len() == 1 && *found[0] == a, "{what}"),
                "diameter" => {
                    assert!(
                        found.len() == 2 && *found[0] == a && *found[1] == far,
                        "{what}"
                    )
                }
                "inside to beyond" => assert!(found.len() == 1 && *found[0] == far, "{what}"),
                "outside to inside" => assert!(found.len() == 1 && *found[0] == a, "{what}"),
                _ => assert!(found.is_empty(), "{what}"),
            }
            // The reversed segment finds the same points in reverse order.
            let rev = RealSegment::new(e.clone(), s.clone()).unwrap();
            match (&r, segment_circle(&rev, &circle)) {
                (RealLineCircle::TwoIntersects(x, y), RealLineCircle::TwoIntersects(x2, y2)) => {
                    assert!(*x == y2 && *y == x2)
                }
                (RealLineCircle::OneIntersect(x), RealLineCircle::OneIntersect(x2)) => {
                    assert!(*x == x2)
                }
                (RealLineCircle::NoIntersect, RealLineCircle::NoIntersect) => {}
                (r1, r2) => panic!("{what}: {r1:?} vs reversed {r2:?}"),
            }
        }
        // Segments between constructed points.
        let qq = &pts[(i + 2) % pts.len()].p;
        let pq = RealSegment::new(p.clone(), qq.clone()).unwrap();
        let dpq = qq.minus(p);
        let at = |k: Real| p.offset(&k, &dpq);
        // A segment crossing PQ at its midpoint: the crossing lies on both supporting lines.
        let mid = at(realq(1, 2));
        let far_end = RealPoint::new(
            mid.x.add(&dpq[1].mul(&real(3))),
            mid.y.sub(&dpq[0].mul(&real(3))),
        );
        let near_end = RealPoint::new(
            mid.x.sub(&dpq[1].mul(&real(2))),
            mid.y.add(&dpq[0].mul(&real(2))),
        );
        let crossing = RealSegment::new(near_end.clone(), far_end).unwrap();
        match segment_segment(&pq, &crossing) {
            SegmentSegment::OneIntersect(x) => {
                assert_eq!(pq.side(&x), Sign::Zero);
                assert_eq!(crossing.side(&x), Sign::Zero);
                assert!(x == mid);
            }
            other => panic!("{other:?}"),
        }
        // T-junction: a segment ending on PQ's interior returns that very endpoint.
        let t = RealSegment::new(rp(9, 9), at(realq(1, 5))).unwrap();
        match segment_segment(&pq, &t) {
            SegmentSegment::OneIntersect(x) => assert!(x == at(realq(1, 5))),
            other => panic!("{other:?}"),
        }
        // Collinear: overlapping, touching at Q, disjoint; parallel apart.
        let cases = [
            (
                at(realq(1, 3)),
                at(real(2)),
                Some((at(realq(1, 3)), qq.clone())),
            ),
            (at(real(2)), at(realq(-1, 4)), Some((p.clone(), qq.clone()))),
            (at(real(1)), at(real(3)), None),
        ];
        for (s, e, want) in &cases {
            let other = RealSegment::new(s.clone(), e.clone()).unwrap();
            match (segment_segment(&pq, &other), want) {
                (SegmentSegment::Overlapping(x, y), Some((wx, wy))) => {
                    assert!(x == *wx && y == *wy)
                }
                (SegmentSegment::OneIntersect(x), None) => assert!(x == *qq),
                (r, _) => panic!("collinear: {r:?}"),
            }
        }
        let disjoint = RealSegment::new(at(realq(3, 2)), at(real(2))).unwrap();
        assert!(matches!(
            segment_segment(&pq, &disjoint),
            SegmentSegment::NoIntersect
        ));
        // Shifted sideways by d⊥: parallel, apart.
        let shifted = RealSegment::new(
            RealPoint::new(p.x.sub(&dpq[1]), p.y.add(&dpq[0])),
            RealPoint::new(qq.x.sub(&dpq[1]), qq.y.add(&dpq[0])),
        )
        .unwrap();
        assert!(matches!(
            segment_segment(&pq, &shifted),
            SegmentSegment::NoIntersect
        ));
        assert_eq!(orient(p, &at(realq(2, 7)), qq), Sign::Zero);
    }
    report("segments");
}

// ---------------------------------------------------------------------------------------------
// 3. Vertical crossings against the fixed-point reference.
// ---------------------------------------------------------------------------------------------

#[test]
fn vertical_crossings_are_ordered_as_the_reference_says() {
    stats::reset();
    let pts = constructed_points();
    let a = (q(1), q(-2));
    let mut circles: Vec<(RealCircle, (Fx, Fx), Fx)> = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let (px, py) = &p.r;
        // A rational radius, a root radius, a SqrtSum radius and one through A = (1, −2).
        let r = qr(3 + i as i64, 2);
        circles.push((
            RealCircle::new(p.p.clone(), Real::from_rational(r.clone())).unwrap(),
            p.r.clone(),
            Fx::rat(&(&r * &r)),
        ));
        circles.push((
            RealCircle::from_squared_radius(p.p.clone(), real(7)).unwrap(),
            p.r.clone(),
            Fx::int(7),
        ));
        let s = int(1) + root(2 + i as i64);
        let fs = Fx::sqrt_sum(&s);
        circles.push((
            RealCircle::new(p.p.clone(), Real::from_sqrt_sum(&s)).unwrap(),
            p.r.clone(),
            fs.mul(&fs),
        ));
        let (ax, ay) = (Fx::rat(&a.0).sub(px), Fx::rat(&a.1).sub(py));
        circles.push((
            RealCircle::from_squared_radius(
                p.p.clone(),
                p.p.dist2(&RealPoint::from_rationals(a.0.clone(), a.1.clone())),
            )
            .unwrap(),
            p.r.clone(),
            ax.mul(&ax).add(&ay.mul(&ay)),
        ));
    }
    let mut ties = 0;
    let mut total = 0;
    for c in [q(1), qr(-1, 2), q(2), qr(7, 3), q(-1)] {
        // (exact y, reference y)
        let mut all: Vec<(Real, Fx)> = Vec::new();
        for (circle, (px, py), r2) in &circles {
            let dx = Fx::rat(&c).sub(px);
            let h = r2.sub(&dx.mul(&dx));
            let ys = vertical_crossings(circle, &c);
            let hr = h.to_rational();
            if hr.abs() < Fx::tol() {
                continue; // tangent up to the reference's precision: not planted here
            }
            let want = if hr.is_positive() { 2 } else { 0 };
            assert_eq!(ys.len(), want, "number of crossings at x = {c}");
            if want == 2 {
                let s = h.sqrt();
                let refs = [py.sub(&s), py.add(&s)];
                assert!(ys[0] < ys[1]);
                for (y, r) in ys.iter().zip(refs) {
                    assert!(real_near(y, &r), "crossing within 2^-360 of the reference");
                    let (f, g) = (y.to_f64_approx(), r.to_f64());
                    assert!((f - g).abs() <= 1e-12 * (1.0 + g.abs()), "{f} vs {g}");
                    all.push((y.clone(), r));
                }
            }
        }
        // Sort exactly; the reference must be non-decreasing in that order, and where the
        // exact order says "equal" the reference values agree.
        all.sort_by(|x, y| x.0.cmp(&y.0));
        for w in all.windows(2) {
            let gap = w[1].1.to_rational() - w[0].1.to_rational();
            assert!(gap > -Fx::tol(), "exact order agrees with the reference");
            match w[0].0.cmp(&w[1].0) {
                Ordering::Equal => {
                    assert!(w[0].1.close(&w[1].1));
                    ties += 1;
                }
                _ => assert!(gap > Fx::tol(), "distinct crossings are far apart here"),
            }
        }
        total += all.len();
    }
    // At x = 1 every circle through A = (1, −2) crosses at y = −2: exact ties.
    assert!(ties >= pts.len() - 1, "planted ties found: {ties}");
    assert!(total > 60, "{total}");
    println!("vertical crossings checked: {total}, exact ties: {ties}");
    // Lexicographic order of the constructed points matches the reference.
    let mut sorted = pts.clone();
    sorted.sort_by(|x, y| x.p.cmp(&y.p));
    for w in sorted.windows(2) {
        let (a, b) = (&w[0].r, &w[1].r);
        let ord =
            a.0.to_rational()
                .cmp(&b.0.to_rational())
                .then(a.1.to_rational().cmp(&b.1.to_rational()));
        assert_eq!(ord, Ordering::Less);
    }
    report("vertical crossings vs reference");
}

// ---------------------------------------------------------------------------------------------
// 4. Mirror symmetry x → −x.
// ---------------------------------------------------------------------------------------------

#[test]
fn mirroring_the_plane_mirrors_every_answer() {
    stats::reset();
    let pts = three_points();
    let m = |p: &RealPoint| p.mirror_x();
    let mut compared = 0;
    for (i, pb) in pts.iter().enumerate() {
        let p = &pb.p;
        let qq = &pts[(i + 1) % pts.len()].p;
        let a = rp(2, -1);
        let circles = [
            RealCircle::from_squared_radius(p.clone(), p.dist2(&a)).unwrap(),
            RealCircle::from_squared_radius(qq.clone(), qq.dist2(&a)).unwrap(),
            RealCircle::new(qq.clone(), Real::from_sqrt_sum(&root(6))).unwrap(),
        ];
        // Each unordered pair once, and a circle with itself.
        for (j, k) in [(0, 0), (0, 1), (0, 2), (1, 2)] {
            let (c1, c2) = (&circles[j], &circles[k]);
            {
                let (r, rm) = (
                    circle_circle(c1, c2),
                    circle_circle(&c1.mirror_x(), &c2.mirror_x()),
                );
                match (&r, &rm) {
                    // The mirror reverses orientation: left and right swap.
                    (
                        RealCircleCircle::TwoIntersects(x, y),
                        RealCircleCircle::TwoIntersects(xm, ym),
                    ) => assert!(*xm == m(y) && *ym == m(x)),
                    (RealCircleCircle::Tangent(x), RealCircleCircle::Tangent(xm)) => {
                        assert!(*xm == m(x))
                    }
                    (RealCircleCircle::NoIntersect, RealCircleCircle::NoIntersect)
                    | (RealCircleCircle::Overlapping, RealCircleCircle::Overlapping) => {}
                    _ => panic!("{r:?} vs mirrored {rm:?}"),
                }
                compared += 1;
            }
        }
        for c1 in &circles {
            for x in [q(0), qr(3, 2), q(-1)] {
                let ys = vertical_crossings(c1, &x);
                let yms = vertical_crossings(&c1.mirror_x(), &-&x);
                assert_eq!(ys.len(), yms.len());
                assert!(ys.iter().zip(&yms).all(|(y, ym)| y == ym));
                compared += 1;
            }
            let line = RealLine::new(p.clone(), rp(-3, 4)).unwrap();
            let (r, rm) = (
                line_circle(&line, c1),
                line_circle(&line.mirror_x(), &c1.mirror_x()),
            );
            match (&r, &rm) {
                (RealLineCircle::TwoIntersects(x, y), RealLineCircle::TwoIntersects(xm, ym)) => {
                    assert!(*xm == m(x) && *ym == m(y))
                }
                (RealLineCircle::Tangent(x), RealLineCircle::Tangent(xm)) => assert!(*xm == m(x)),
                (RealLineCircle::NoIntersect, RealLineCircle::NoIntersect) => {}
                _ => panic!("{r:?} vs mirrored {rm:?}"),
            }
            compared += 1;
        }
        let s1 = RealSegment::new(p.clone(), qq.clone()).unwrap();
        let s2 = RealSegment::new(rp(-4, -4), rp(5, 6)).unwrap();
        match (
            segment_segment(&s1, &s2),
            segment_segment(&s1.mirror_x(), &s2.mirror_x()),
        ) {
            (SegmentSegment::OneIntersect(x), SegmentSegment::OneIntersect(xm)) => {
                assert!(xm == m(&x))
            }
            (SegmentSegment::NoIntersect, SegmentSegment::NoIntersect) => {}
            (r, rm) => panic!("{r:?} vs mirrored {rm:?}"),
        }
        compared += 1;
    }
    // The delegated path mirrors too (rational circles).
    let mut rng = Rng(77);
    for (a, b) in rational_circle_pairs(&mut rng, 30) {
        let ma = circle(mirror_q(&a.center), a.radius.clone());
        let mb = circle(mirror_q(&b.center), b.radius.clone());
        let r = circle_circle(&RealCircle::from(&a), &RealCircle::from(&b));
        let rm = circle_circle(&RealCircle::from(&ma), &RealCircle::from(&mb));
        match (&r, &rm) {
            (RealCircleCircle::TwoIntersects(x, y), RealCircleCircle::TwoIntersects(xm, ym)) => {
                assert!(*xm == m(y) && *ym == m(x))
            }
            (RealCircleCircle::Tangent(x), RealCircleCircle::Tangent(xm)) => assert!(*xm == m(x)),
            _ => assert_eq!(cc_case(&r), cc_case(&rm)),
        }
    }
    assert!(compared > 30, "{compared}");
    report("mirror symmetry");
}

// ---------------------------------------------------------------------------------------------
// 5. Typed errors and small API checks.
// ---------------------------------------------------------------------------------------------

#[test]
fn degenerate_inputs_are_typed_errors() {
    let p = constructed_points().remove(0).p;
    let zero = real(2)
        .sqrt()
        .unwrap()
        .mul(&real(2).sqrt().unwrap())
        .sub(&real(2));
    assert_eq!(
        RealCircle::new(p.clone(), zero.clone()).unwrap_err(),
        RealCurveError::NonPositiveRadius(Sign::Zero)
    );
    assert_eq!(
        RealCircle::new(p.clone(), real(-1)).unwrap_err(),
        RealCurveError::NonPositiveRadius(Sign::Negative)
    );
    assert_eq!(
        RealCircle::from_squared_radius(p.clone(), zero).unwrap_err(),
        RealCurveError::NonPositiveRadius(Sign::Zero)
    );
    // The same point through a different DAG.
    let same = RealPoint::new(p.x.mul(&realq(2, 3)).mul(&realq(3, 2)), p.y.clone());
    assert!(same == p);
    assert_eq!(
        RealLine::new(p.clone(), same.clone()).unwrap_err(),
        RealCurveError::CoincidentPoints
    );
    assert!(RealSegment::new(same, p.clone()).is_err());
    // Rational centres with SqrtSum radii are recognised for delegation, others are not.
    let low = RealCircle::from_squared_radius(rp(1, 2), real(8)).unwrap();
    let c = low.as_circle().unwrap();
    assert!(c.radius == root(8));
    assert!(RealCircle::new(p, real(1)).unwrap().as_circle().is_none());
    // Lifting a RootPoint agrees with its OneRoot coordinates.
    if let CircleCircle::TwoIntersects(x, _) =
        curve::circle_circle(&circle(pt(0, 0), int(2)), &circle(pt(1, 1), root(3)))
    {
        let lifted = RealPoint::from(&x);
        assert!(lifted.x == Real::from_one_root(&x.x()));
        assert!(lifted.y.sub(&Real::from_one_root(&x.y())).is_zero());
    } else {
        panic!("the circles cross");
    }
}

/// A segment on a line tangent to a circle elsewhere: both ends outside and the foot of the
/// centre beyond one end, so `NoIntersect` is decided without the sign of the discriminant
/// (an exact zero, which would cost a separation bound). With the tangent point on the
/// segment it is `Tangent` there.
#[test]
fn segment_on_a_tangent_line_misses_without_a_zero_test() {
    let r = |n: i64| Real::from_integer(n);
    let sqrt = |n: i64| r(n).sqrt().unwrap();
    // Nested roots (no `SqrtSum` form, so an exact zero would need the separation bound):
    // centre (√(2 + √3), √3), radius ρ = √(5 + √2); the top tangent y = √3 + ρ.
    let c = RealPoint::new(r(2).add(&sqrt(3)).sqrt().unwrap(), sqrt(3));
    let rho = r(5).add(&sqrt(2)).sqrt().unwrap();
    let circle = RealCircle::new(c.clone(), rho.clone()).unwrap();
    let top = c.y.add(&rho);
    let at = |dx: i64| RealPoint::new(c.x.add(&r(dx)), top.clone());
    for (from, to) in [(1, 2), (2, 1), (-3, -1), (-1, -3)] {
        stats::reset();
        let seg = RealSegment::new(at(from), at(to)).unwrap();
        let got = segment_circle_real(&seg, &circle);
        let s = report("tangent line, tangent point off the segment");
        assert!(matches!(got, RealLineCircle::NoIntersect), "{from}..{to}");
        assert_eq!(s.real.separation_bound, 0, "{from}..{to}");
    }
    // Below the tangent line the same segment would cross: the exit must not hide that.
    let low = top.sub(&Real::from_rational(qr(1, 10)));
    let seg = RealSegment::new(
        RealPoint::new(c.x.sub(&r(3)), low.clone()),
        RealPoint::new(c.x.add(&r(3)), low),
    )
    .unwrap();
    match segment_circle_real(&seg, &circle) {
        RealLineCircle::TwoIntersects(p, q) => {
            assert!(on_circle(&p, &circle) && on_circle(&q, &circle));
            assert!(p.x < q.x);
        }
        other => panic!("expected two crossings, got {other:?}"),
    }
    // The tangent point on the segment.
    let seg = RealSegment::new(at(-1), at(1)).unwrap();
    stats::reset();
    match segment_circle_real(&seg, &circle) {
        RealLineCircle::Tangent(p) => {
            assert!(p.same_point(&RealPoint::new(c.x.clone(), top.clone())));
        }
        other => panic!("expected a tangency, got {other:?}"),
    }
    let s = report("tangent point on the segment");
    assert!(
        s.real.separation_bound + s.real.algebraic > 0,
        "the tangency itself is an exact zero"
    );
}

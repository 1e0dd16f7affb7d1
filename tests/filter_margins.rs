//! Adversarial inputs for every deciding double filter (issue 19 §1; ARCHITECTURE.md,
//! "Exactness policy"; `proofs/double-filters.md`): values built to sit inside or at the
//! edge of each filter's margin (halfway points between doubles, one-ulp perturbations of
//! degenerate configurations at 2^±100, points on circles and level sets, ties, values
//! beyond the double range). Each filter's answer is checked against an exact rational
//! computation written here, independently of the engine: an enclosure must contain the
//! value, a decided sign must be the exact sign, "apart" must mean different, a lower bound
//! must be below. An "undecided" answer is always allowed (the exact path then decides);
//! where the exact path stands behind the filter, the combined answer must be exact too.

use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use vigil::exact::predicates::{incircle_f64, orient2d_enclosed, orient2d_f64, orient2d_rational};
use vigil::exact::rational::{enclose_f64, from_f64_exact};
use vigil::exact::{Rational, Real, Sign, SqrtSum};
use vigil::geodesic::{Bound2, Distance, DistanceField, Metric};
use vigil::geom::curve::{Circle, QPoint, RootPoint};
use vigil::geom::real_curve::RealPoint;
use vigil::geom::triangulate::{triangulate, Triangulator};
use vigil::geom::Polygon;
use vigil::limits::Limits;
use vigil::testing::gen::{self, Rng};
use vigil::testing::margins as m;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

/// 2^e exactly.
fn pow2q(e: i64) -> Rational {
    let one = BigInt::from(1);
    if e >= 0 {
        Rational::from_integer(one << e as usize)
    } else {
        Rational::new(one, BigInt::from(1) << (-e) as usize)
    }
}

/// A finite double as the rational it is.
fn exact(x: f64) -> Rational {
    from_f64_exact(x).expect("a finite double")
}

fn sign_of(x: &Rational) -> Sign {
    if x.is_positive() {
        Sign::Positive
    } else if x.is_negative() {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

/// `lo <= v <= hi` exactly (infinite ends allowed on their own side; NaN never).
fn encloses((lo, hi): (f64, f64), v: &Rational) -> bool {
    let below = lo == f64::NEG_INFINITY || (lo.is_finite() && exact(lo) <= *v);
    let above = hi == f64::INFINITY || (hi.is_finite() && exact(hi) >= *v);
    !lo.is_nan() && !hi.is_nan() && below && above
}

/// The exact lower bound claim `lo <= v` (lo may be 0 or −∞; NaN never).
fn is_lower(lo: f64, v: &Rational) -> bool {
    !lo.is_nan() && (lo == f64::NEG_INFINITY || (lo.is_finite() && exact(lo) <= *v))
}

/// A double from random bits with an exponent in [lo_e, hi_e] (unbiased), random sign.
fn random_double(rng: &mut Rng, lo_e: i64, hi_e: i64) -> f64 {
    let e = rng.range(lo_e + 1023, hi_e + 1023) as u64;
    let mant = rng.next_u64() & ((1u64 << 52) - 1);
    let sign = (rng.next_u64() & 1) << 63;
    f64::from_bits(sign | (e << 52) | mant)
}

/// `x.next_up()` applied k times.
fn up(mut x: f64, k: usize) -> f64 {
    for _ in 0..k {
        x = x.next_up();
    }
    x
}

// --- Rational enclosures -------------------------------------------------------------------

/// Rationals at the edges of double rounding: each double, the halfway points to its
/// neighbours (where round-to-nearest ties) and values a hair either side of them, thirds of
/// an ulp, values beyond the range (overflow) and below the subnormals (underflow), and
/// quotients of 200-bit integers.
fn hard_rationals(rng: &mut Rng) -> Vec<Rational> {
    let mut doubles = vec![
        1.0,
        1.0f64.next_up(),
        1.0f64.next_down(),
        f64::MAX,
        f64::MIN_POSITIVE,
        f64::MIN_POSITIVE.next_down(),
        5e-324,
        1e-310,
        2f64.powi(53),
        2f64.powi(53) + 2.0,
        0.1,
        1.0 / 3.0,
    ];
    for _ in 0..60 {
        doubles.push(random_double(rng, -1074 + 52, 1023));
        doubles.push(random_double(rng, -8, 8));
    }
    let mut out = Vec::new();
    for &x in &doubles {
        let xn = x.abs();
        let v = exact(xn);
        let ulp = match xn.next_up() {
            u if u.is_finite() => exact(u) - &v,
            _ => pow2q(1023 - 52),
        };
        let half = &ulp / q(2, 1);
        let hair = &ulp * pow2q(-90);
        for c in [
            v.clone(),
            &v + &half,
            &v + &half + &hair,
            &v + &half - &hair,
            &v + &ulp / q(3, 1),
            &v - &hair,
            &v + &hair,
        ] {
            out.push(-&c);
            out.push(c);
        }
    }
    for e in [1023i64, 1024, 1025, 2000, -1074, -1075, -1076, -2000] {
        let p = pow2q(e);
        out.push(&p + q(1, 3));
        out.push(&p * q(2, 3));
        out.push(&p * q(4, 3));
        out.push(-&p * q(5, 7));
        out.push(p);
    }
    // f64::MAX plus half an ulp (where rounding goes to ∞), a hair below and above it.
    let max = exact(f64::MAX);
    let max_half = pow2q(1023 - 53);
    for c in [
        &max + &max_half,
        &max + &max_half - pow2q(-10),
        &max + &max_half + pow2q(-10),
    ] {
        out.push(c);
    }
    for _ in 0..40 {
        let big = |rng: &mut Rng| {
            let mut n = BigInt::from(rng.next_u64() | 1);
            for _ in 0..3 {
                n = (n << 64usize) + BigInt::from(rng.next_u64());
            }
            n
        };
        let (a, b) = (big(rng), big(rng));
        let shift = rng.range(-1200, 1200);
        out.push(Rational::new(a, b) * pow2q(shift));
    }
    out
}

#[test]
fn rational_enclosures_contain_hard_values_and_are_tight() {
    let mut rng = Rng(0x5eed_0001);
    for v in hard_rationals(&mut rng) {
        for (name, e, ulps) in [
            ("enclose_f64", enclose_f64(&v), 2),
            ("fast", m::enclose_f64_fast(&v), 8),
        ] {
            assert!(encloses(e, &v), "{name}({v}) = {e:?} misses it");
            assert!(e.0 <= e.1, "{name}({v}) = {e:?}");
            // Width: at most `ulps` steps between the ends while the value is well inside the
            // normal range (beyond it one end is infinite or the subnormal step is the limit).
            let mag = v.abs();
            if mag > pow2q(-1000) && mag < pow2q(1000) {
                assert!(
                    e.1 <= up(e.0, ulps),
                    "{name}({v}) = {e:?} wider than {ulps} ulps"
                );
            }
        }
    }
}

// --- Interval operations (`oneroot::iv`) ---------------------------------------------------

fn random_interval(rng: &mut Rng) -> (f64, f64) {
    let pick = |rng: &mut Rng| match rng.below(6) {
        0 => 0.0,
        1 => random_double(rng, -1074 + 52, -1000),
        2 => random_double(rng, 1000, 1023),
        _ => random_double(rng, -30, 30),
    };
    let (a, b) = (pick(rng), pick(rng));
    if rng.below(5) == 0 {
        (a, a)
    } else {
        (a.min(b), a.max(b))
    }
}

/// Points of an interval as rationals: both ends and two interior points.
fn points_of((lo, hi): (f64, f64)) -> Vec<Rational> {
    let (l, h) = (exact(lo), exact(hi));
    let w = &h - &l;
    vec![l.clone(), h, &l + &w * q(1, 3), &l + &w * q(5, 7)]
}

#[test]
fn interval_operations_enclose_every_exact_result() {
    let mut rng = Rng(0x5eed_0002);
    for _ in 0..4000 {
        let (a, b) = (random_interval(&mut rng), random_interval(&mut rng));
        let (sum, diff, prod) = (m::iv_add(a, b), m::iv_sub(a, b), m::iv_mul(a, b));
        for r in [sum, diff, prod] {
            assert!(
                !r.0.is_nan() && !r.1.is_nan(),
                "NaN from finite {a:?}, {b:?}"
            );
        }
        for x in points_of(a) {
            for y in points_of(b) {
                assert!(encloses(sum, &(&x + &y)), "{a:?} + {b:?} = {sum:?}");
                assert!(encloses(diff, &(&x - &y)), "{a:?} - {b:?} = {diff:?}");
                assert!(encloses(prod, &(&x * &y)), "{a:?} * {b:?} = {prod:?}");
            }
        }
        // sqrt: lo² <= a.lo (or lo = 0) and hi² >= a.hi, exactly.
        let s = m::iv_sqrt(a);
        assert!(s.0 >= 0.0 && s.0 <= s.1, "sqrt{a:?} = {s:?}");
        if a.0 > 0.0 {
            assert!(
                exact(s.0) * exact(s.0) <= exact(a.0),
                "sqrt{a:?} = {s:?}: low end too high"
            );
        }
        if s.1.is_finite() {
            assert!(
                exact(s.1) * exact(s.1) >= exact(a.1.max(0.0)),
                "sqrt{a:?} = {s:?}: high end too low"
            );
        }
    }
}

// --- Orientation and incircle on exact doubles (robust) ------------------------------------

fn orient_exact(a: &QPoint, b: &QPoint, c: &QPoint) -> Sign {
    sign_of(&((&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])))
}

fn incircle_exact(a: &QPoint, b: &QPoint, c: &QPoint, d: &QPoint) -> Sign {
    let row = |p: &QPoint| {
        let (x, y) = (&p[0] - &d[0], &p[1] - &d[1]);
        let w = &x * &x + &y * &y;
        (x, y, w)
    };
    let ((ax, ay, aw), (bx, by, bw), (cx, cy, cw)) = (row(a), row(b), row(c));
    sign_of(
        &(&aw * (&bx * &cy - &cx * &by)
            + &bw * (&cx * &ay - &ax * &cy)
            + &cw * (&ax * &by - &bx * &ay)),
    )
}

fn qp(p: [f64; 2]) -> QPoint {
    [exact(p[0]), exact(p[1])]
}

/// Every coordinate 0 or of magnitude in [2^-100, 2^100] (`predicates::f64_in_safe_range`,
/// where Shewchuk's predicates cannot underflow or overflow).
fn in_safe_range(points: &[[f64; 2]]) -> bool {
    points
        .iter()
        .flatten()
        .all(|&x| vigil::exact::predicates::f64_in_safe_range(x))
}

/// Collinear and cocircular configurations at scales 2^-100 … 2^100 (robust's safe range),
/// each perturbed by single ulps: robust must give the exact sign every time.
#[test]
fn robust_is_exact_at_the_ends_of_its_safe_range() {
    let mut rng = Rng(0x5eed_0003);
    let mut decided = [0usize; 3];
    for &k in &[-100i32, -99, -60, 0, 60, 99, 100] {
        let s = 2f64.powi(k);
        for _ in 0..150 {
            let a = [
                rng.range(-1000, 1000) as f64 * s,
                rng.range(-1000, 1000) as f64 * s,
            ];
            let b = [
                rng.range(-1000, 1000) as f64 * s,
                rng.range(-1000, 1000) as f64 * s,
            ];
            // c = a + t(b − a), t = j/2^10: exact doubles on the line.
            let t = rng.range(-3000, 3000) as f64 / 1024.0;
            let c0 = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            for c in [
                c0,
                [c0[0], c0[1].next_up()],
                [c0[0], c0[1].next_down()],
                [c0[0].next_up(), c0[1]],
                [up(c0[0], 3), c0[1].next_down()],
            ] {
                if !in_safe_range(&[a, b, c]) {
                    continue; // a zero coordinate moved to a subnormal: outside robust's range
                }
                let want = orient_exact(&qp(a), &qp(b), &qp(c));
                assert_eq!(orient2d_f64(a, b, c), want, "orient {a:?} {b:?} {c:?}");
                decided[match want {
                    Sign::Negative => 0,
                    Sign::Zero => 1,
                    Sign::Positive => 2,
                }] += 1;
            }
        }
        // Cocircular: (±5, 0), (0, ±5), (±3, ±4) on x² + y² = 25, scaled, d perturbed.
        let ring = [
            [5.0, 0.0],
            [3.0, 4.0],
            [0.0, 5.0],
            [-4.0, 3.0],
            [-5.0, 0.0],
            [0.0, -5.0],
            [4.0, -3.0],
        ];
        for i in 0..ring.len() {
            let pick = |j: usize| {
                [
                    ring[(i + j) % ring.len()][0] * s,
                    ring[(i + j) % ring.len()][1] * s,
                ]
            };
            let (a, b, c, d0) = (pick(0), pick(1), pick(2), pick(4));
            for d in [
                d0,
                [d0[0].next_up(), d0[1]],
                [d0[0].next_down(), d0[1]],
                [d0[0], up(d0[1], 2)],
            ] {
                if !in_safe_range(&[a, b, c, d]) {
                    continue;
                }
                let want = incircle_exact(&qp(a), &qp(b), &qp(c), &qp(d));
                assert_eq!(
                    incircle_f64(a, b, c, d),
                    want,
                    "incircle {a:?} {b:?} {c:?} {d:?}"
                );
            }
        }
    }
    assert!(
        decided.iter().all(|&n| n > 50),
        "every sign was exercised: {decided:?}"
    );
}

// --- Orientation of rationals --------------------------------------------------------------

/// Near-collinear rational triples: dyadic ones (robust's exact-double path), thirds and
/// 200-bit denominators (the enclosure filter, then exact arithmetic). The combined answer is
/// exact; `orient2d_enclosed`, given certified enclosures, is exact whenever it answers.
#[test]
fn rational_orientation_is_exact_next_to_collinear() {
    let mut rng = Rng(0x5eed_0004);
    let big = BigInt::from(3).pow(120);
    let mut undecided = 0;
    for round in 0..600 {
        let den = match round % 3 {
            0 => Rational::from_integer(BigInt::from(1) << 40usize),
            1 => q(3, 1),
            _ => Rational::from_integer(big.clone()),
        };
        let p = |rng: &mut Rng| {
            [
                q(rng.range(-500, 500), 1) / &den,
                q(rng.range(-500, 500), 1) / &den,
            ]
        };
        let (a, b) = (p(&mut rng), p(&mut rng));
        let t = q(rng.range(-4000, 4000), 1024);
        let c0 = [&a[0] + &t * (&b[0] - &a[0]), &a[1] + &t * (&b[1] - &a[1])];
        let eps = pow2q(-(rng.range(40, 300)));
        for c in [
            c0.clone(),
            [c0[0].clone(), &c0[1] + &eps],
            [c0[0].clone(), &c0[1] - &eps],
            [&c0[0] + &eps, &c0[1] - &eps],
        ] {
            let want = orient_exact(&a, &b, &c);
            assert_eq!(orient2d_rational(&a, &b, &c), want, "{a:?} {b:?} {c:?}");
            let e = |p: &QPoint| [enclose_f64(&p[0]), enclose_f64(&p[1])];
            match orient2d_enclosed(&e(&a), &e(&b), &e(&c)) {
                Some(s) => assert_eq!(s, want, "enclosed orientation of {a:?} {b:?} {c:?}"),
                None => undecided += 1,
            }
        }
    }
    assert!(undecided > 0, "the collinear cases reach past the filter");
}

// --- Sides of circles ----------------------------------------------------------------------

fn d2(a: &QPoint, b: &QPoint) -> Rational {
    let (x, y) = (&a[0] - &b[0], &a[1] - &b[1]);
    &x * &x + &y * &y
}

/// The exact squared distance from p to the segment [u, v].
fn point_segment_d2(p: &QPoint, u: &QPoint, v: &QPoint) -> Rational {
    let e = [&v[0] - &u[0], &v[1] - &u[1]];
    let ee = &e[0] * &e[0] + &e[1] * &e[1];
    if ee.is_zero() {
        return d2(p, u);
    }
    let t = ((&p[0] - &u[0]) * &e[0] + (&p[1] - &u[1]) * &e[1]) / &ee;
    let t = t.max(q(0, 1)).min(q(1, 1));
    let foot = [&u[0] + &t * &e[0], &u[1] + &t * &e[1]];
    d2(p, &foot)
}

/// Points exactly on circles (Pythagorean directions; a rational and an irrational radius)
/// and moved off them by 2^-30 … 2^-200, radially and along the tangent; segments tangent to
/// the circle, chords, and segments ending on it. `Circle::side_of` must be exact; the double
/// tests may stay undecided but never contradict the exact answer.
#[test]
fn circle_sides_are_exact_on_and_next_to_the_circle() {
    let centre = [q(1, 3), q(-2, 7)];
    // (radius², a point offset on the circle): 25/9 with offsets (5/3)(a/c, b/c); 2 with (1, 1).
    let mut cases: Vec<(Rational, QPoint)> = Vec::new();
    for (a, b, c) in [(3, 4, 5), (5, 12, 13), (8, 15, 17), (-20, 21, 29)] {
        cases.push((q(25, 9), [q(5 * a, 3 * c), q(5 * b, 3 * c)]));
    }
    cases.push((q(2, 1), [q(1, 1), q(1, 1)]));
    cases.push((q(2, 1), [q(-1, 1), q(1, 1)]));
    let mut exercised = 0;
    for (r2, off) in &cases {
        let circle = Circle::new(centre.clone(), SqrtSum::sqrt(r2).unwrap()).unwrap();
        let on = [&centre[0] + &off[0], &centre[1] + &off[1]];
        let tangent = [-&off[1], off[0].clone()];
        for k in [30i64, 52, 53, 60, 100, 200] {
            let eps = pow2q(-k);
            for (dx, dy) in [
                (q(0, 1), q(0, 1)),
                (&off[0] * &eps, &off[1] * &eps),
                (-&off[0] * &eps, -&off[1] * &eps),
                (&tangent[0] * &eps, &tangent[1] * &eps),
            ] {
                let p = [&on[0] + &dx, &on[1] + &dy];
                let want = sign_of(&(d2(&p, &centre) - r2));
                assert_eq!(circle.side_of(&p), want, "side of {p:?} for r² = {r2}");
                if let Some(s) = m::side_of_circle_f64(&RootPoint::from_rational(&p), &circle) {
                    assert_eq!(s, want, "double side of {p:?} for r² = {r2}");
                    exercised += 1;
                }
                // Segments from p: along the tangent (touching or just missing the circle),
                // towards the centre (a chord), and a short one ending at p.
                for (u, v) in [
                    (
                        [&p[0] - &tangent[0], &p[1] - &tangent[1]],
                        [&p[0] + &tangent[0], &p[1] + &tangent[1]],
                    ),
                    (p.clone(), centre.clone()),
                    (
                        p.clone(),
                        [&p[0] + &off[0] * q(1, 8), &p[1] + &off[1] * q(1, 8)],
                    ),
                ] {
                    if m::segment_misses_circle_f64(&u, &v, &circle) {
                        let outside = point_segment_d2(&centre, &u, &v) > *r2;
                        let inside = d2(&u, &centre) < *r2 && d2(&v, &centre) < *r2;
                        assert!(
                            outside || inside,
                            "[{u:?}, {v:?}] meets the circle r² = {r2}"
                        );
                    }
                }
            }
        }
    }
    assert!(exercised > 10, "the double side test decided some cases");
}

// --- Distance bounds -----------------------------------------------------------------------

fn enc(p: &QPoint) -> m::Box64 {
    [enclose_f64(&p[0]), enclose_f64(&p[1])]
}

/// Random near-degenerate point and segment data (collinear, tiny segments, huge and tiny
/// magnitudes, thirds): the certified bounds of `geom::bounds` and the box gap of
/// `gap2_lower` hold against exact squared distances.
#[test]
fn distance_bounds_hold_on_degenerate_data() {
    let mut rng = Rng(0x5eed_0005);
    for round in 0..1500 {
        let scale = pow2q([-600i64, -40, 0, 40, 600][round % 5]);
        let den = [1i64, 3, 1024][round % 3];
        let p = |rng: &mut Rng| {
            [
                q(rng.range(-50, 50), den) * &scale,
                q(rng.range(-50, 50), den) * &scale,
            ]
        };
        let (a, b) = (p(&mut rng), p(&mut rng));
        // c, d near the line ab, or equal to a or b.
        let along = |rng: &mut Rng| {
            let t = q(rng.range(-20, 20), 8);
            let w = pow2q(-(rng.range(0, 120))) * &scale;
            [
                &a[0] + &t * (&b[0] - &a[0]),
                &a[1] + &t * (&b[1] - &a[1]) + w,
            ]
        };
        let (c, d) = match round % 4 {
            0 => (along(&mut rng), along(&mut rng)),
            1 => (a.clone(), along(&mut rng)),
            2 => (p(&mut rng), p(&mut rng)),
            _ => (along(&mut rng), b.clone()),
        };
        let pp = m::point_point_bounds(enc(&a), enc(&c));
        assert!(encloses(pp, &d2(&a, &c)), "point_point {a:?} {c:?}: {pp:?}");
        let ps = m::point_segment_bounds(enc(&c), enc(&a), enc(&b));
        assert!(
            encloses(ps, &point_segment_d2(&c, &a, &b)),
            "point_segment {c:?} [{a:?}, {b:?}]: {ps:?}"
        );
        let ss = m::segment_segment_bounds(enc(&a), enc(&b), enc(&c), enc(&d));
        let crossing = {
            let o = [
                orient_exact(&a, &b, &c),
                orient_exact(&a, &b, &d),
                orient_exact(&c, &d, &a),
                orient_exact(&c, &d, &b),
            ];
            o[0] != o[1] && o[2] != o[3] && o.iter().all(|s| *s != Sign::Zero)
        };
        let ss_exact = if crossing {
            q(0, 1)
        } else {
            [
                point_segment_d2(&a, &c, &d),
                point_segment_d2(&b, &c, &d),
                point_segment_d2(&c, &a, &b),
                point_segment_d2(&d, &a, &b),
            ]
            .into_iter()
            .min()
            .unwrap()
        };
        assert!(
            is_lower(ss.0, &ss_exact) && encloses((f64::NEG_INFINITY, ss.1), &ss_exact),
            "segment_segment: {ss:?} vs {ss_exact}"
        );
        // Boxes: the enclosure boxes of [a, b] and [c, d].
        let bx = |u: &QPoint, v: &QPoint| {
            let (eu, ev) = (enc(u), enc(v));
            (
                [eu[0].0.min(ev[0].0), eu[1].0.min(ev[1].0)],
                [eu[0].1.max(ev[0].1), eu[1].1.max(ev[1].1)],
            )
        };
        let (b1, b2) = (bx(&a, &b), bx(&c, &d));
        let gap = m::gap2_lower(b1, b2);
        let mut g2 = q(0, 1);
        for k in 0..2 {
            let lo1 = exact(b1.0[k]);
            let hi1 = exact(b1.1[k]);
            let lo2 = exact(b2.0[k]);
            let hi2 = exact(b2.1[k]);
            let g = (&lo2 - &hi1).max(&lo1 - &hi2).max(q(0, 1));
            g2 += &g * &g;
        }
        assert!(
            is_lower(gap, &g2),
            "gap2_lower {b1:?} {b2:?} = {gap} > {g2}"
        );
        // The boxes hold the segments, so their gap is below the segments' distance too.
        assert!(
            g2 <= ss_exact,
            "box gap² {g2} above the segments' distance² {ss_exact}"
        );
    }
}

// --- Points apart --------------------------------------------------------------------------

/// Equal points given by different expressions (and at extreme magnitudes) are never
/// "certainly apart"; points a hair apart may be, and then they differ exactly.
#[test]
fn equal_points_are_never_certainly_apart() {
    let r = |n: i64| Real::from_integer(n);
    let root = |n: i64| r(n).sqrt().unwrap();
    for k in [-500i64, -100, 0, 100, 500] {
        let s = Real::from_rational(pow2q(k));
        let pairs: Vec<(Real, Real)> = vec![
            (root(2).mul(&root(8)), r(4)),
            (
                root(3).add(&r(1)).mul(&root(3).add(&r(1))),
                r(4).add(&root(3).mul(&r(2))),
            ),
            (root(5).sub(&root(5)), r(0)),
            (root(2).add(&root(3)).mul(&root(3).sub(&root(2))), r(1)),
        ];
        for (x, y) in pairs {
            let (x, y) = (x.mul(&s), y.mul(&s));
            let third = Real::from_rational(q(1, 3)).mul(&s);
            let (p, o) = (
                RealPoint::new(x.clone(), third.clone()),
                RealPoint::new(y.clone(), third.clone()),
            );
            assert!(
                !p.certainly_apart_f64(&o),
                "equal points {p:?} {o:?} claimed apart"
            );
            assert!(p.same_point(&o));
            // A hair apart: apart only if different (they are); equality is exact.
            for h in [40i64, 52, 60, 200] {
                let moved =
                    RealPoint::new(y.add(&Real::from_rational(pow2q(k - h))), third.clone());
                assert!(!p.same_point(&moved));
                let _ = p.certainly_apart_f64(&moved);
            }
        }
    }
    // Root points: √2 as a + b√γ in two forms, equal; and √2 against √2 + 2^-200, not.
    let two = SqrtSum::from_integer(2);
    let zero = SqrtSum::zero();
    let one = SqrtSum::from_integer(1);
    let as_root = RootPoint {
        ax: zero.clone(),
        ay: SqrtSum::from_rational(q(1, 3)),
        bx: one.clone(),
        by: zero.clone(),
        gamma: two.clone(),
    };
    let as_sum = RootPoint {
        ax: SqrtSum::sqrt(&q(2, 1)).unwrap(),
        ay: SqrtSum::from_rational(q(1, 3)),
        bx: zero.clone(),
        by: zero.clone(),
        gamma: zero.clone(),
    };
    assert!(m::same_root_point(&as_root, &as_sum));
    let near = RootPoint {
        ax: SqrtSum::sqrt(&q(2, 1)).unwrap() + SqrtSum::from_rational(pow2q(-200)),
        ..as_sum.clone()
    };
    assert!(!m::same_root_point(&as_root, &near));
    let near_y = RootPoint {
        ay: SqrtSum::from_rational(q(1, 3) + pow2q(-200)),
        ..as_sum
    };
    assert!(!m::same_root_point(&as_root, &near_y));
}

// --- Euclidean distance fields near their levels -------------------------------------------

/// The exact squared distance between two triangles whose interiors are disjoint (the least
/// segment-segment distance over their edges; 0 when they touch).
fn triangle_gap2(s: &[QPoint; 3], t: &[QPoint; 3]) -> Rational {
    let mut best: Option<Rational> = None;
    for i in 0..3 {
        for j in 0..3 {
            let (a, b, c, d) = (&s[i], &s[(i + 1) % 3], &t[j], &t[(j + 1) % 3]);
            let x = [
                point_segment_d2(a, c, d),
                point_segment_d2(b, c, d),
                point_segment_d2(c, a, b),
                point_segment_d2(d, a, b),
            ]
            .into_iter()
            .min()
            .unwrap();
            if best.as_ref().is_none_or(|b| x < *b) {
                best = Some(x);
            }
        }
    }
    best.unwrap()
}

/// `rests_on` (t beyond c from D) and `level_set_is_empty` at squared levels equal to the
/// exact triangle gap m, at m(1 ± 2^-k) and m ± 2^-200, and at the triangle's farthest
/// vertex distance: both must agree with exact brute force wherever they claim anything, and
/// `rests_on` is exact (the filter, then the exact segment distance). `euclidean_nearest`
/// (pruned by certified bounds) gives the exact brute-force distance at every vertex and
/// centroid, points where ties between segments sharing a vertex are common.
#[test]
fn euclidean_fields_are_exact_at_their_levels() {
    let mut rng = Rng(0x5eed_0006);
    let mut claims = [0usize; 2];
    for round in 0..6 {
        let v = match round % 3 {
            0 => gen::star(14 + round, 50, &mut rng),
            1 => gen::skyline(6 + round, 20, &mut rng),
            _ => gen::space_partition(16 + round, 40, &mut rng),
        };
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = triangulate(&poly, Triangulator::Auto).unwrap();
        let tv = |t: usize| tri.triangles()[t].map(|i| poly.point(i as usize));
        let nt = tri.triangles().len();
        for _ in 0..4 {
            let d = rng.below(nt);
            let f = DistanceField::new(&poly, &tri, &[d], Metric::Euclidean).unwrap();
            let dv = tv(d);
            let delta2 = |p: &QPoint| {
                (0..3)
                    .map(|i| point_segment_d2(p, &dv[i], &dv[(i + 1) % 3]))
                    .min()
                    .unwrap()
            };
            for t in 0..nt {
                if t == d {
                    continue;
                }
                let t3 = tv(t);
                let gap = triangle_gap2(&t3, &dv);
                let far = t3.iter().map(&delta2).max().unwrap();
                let mut levels = vec![
                    far.clone(),
                    &far * (q(1, 1) + pow2q(-60)),
                    &far * (q(1, 1) - pow2q(-60)),
                ];
                if gap.is_positive() {
                    for k in [20i64, 52, 60, 100] {
                        levels.push(&gap * (q(1, 1) + pow2q(-k)));
                        levels.push(&gap * (q(1, 1) - pow2q(-k)));
                    }
                    levels.push(&gap + pow2q(-200));
                    levels.push(&gap - pow2q(-200));
                    levels.push(gap.clone());
                } else {
                    levels.push(pow2q(-200));
                }
                for c2 in levels {
                    if !c2.is_positive() {
                        continue;
                    }
                    let b = Bound2::new(c2.clone());
                    assert_eq!(
                        f.rests_on(t, &b),
                        gap >= c2,
                        "rests_on: t = {t}, D = {d}, c² = {c2}, gap² = {gap}"
                    );
                    if f.level_set_is_empty(t, &b) {
                        claims[0] += 1;
                        assert!(gap > c2 || far < c2, "level set claimed empty: t = {t}, c² = {c2}, gap² = {gap}, far² = {far}");
                    } else {
                        claims[1] += 1;
                    }
                }
                for p in t3.iter().cloned().chain(std::iter::once([
                    (&t3[0][0] + &t3[1][0] + &t3[2][0]) / q(3, 1),
                    (&t3[0][1] + &t3[1][1] + &t3[2][1]) / q(3, 1),
                ])) {
                    let want = delta2(&p);
                    if let Some(Distance::Outside(x)) = f.distance(&p) {
                        assert_eq!(&x * &x, SqrtSum::from_rational(want.clone()), "δ at {p:?}");
                    }
                    if !want.is_zero() {
                        let (got, [a, b]) = m::euclidean_nearest(&f, &p).expect("a boundary");
                        assert_eq!(*got.get(), want, "nearest at {p:?}");
                        assert_eq!(
                            point_segment_d2(&p, &poly.point(a), &poly.point(b)),
                            want,
                            "the nearest segment at {p:?}"
                        );
                    }
                }
            }
        }
    }
    assert!(
        claims.iter().all(|&n| n > 20),
        "both answers occurred: {claims:?}"
    );
}

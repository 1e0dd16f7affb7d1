//! Unit tests of the segment-distance double bounds against the exact values, in their own file
//! so the module holds only library code.

use super::segments::point_segment_dist2_direct;
use super::*;
use crate::geom::bounds::Box64;

fn boxed(p: &QPoint) -> Box64 {
    [enclose_f64(&p[0]), enclose_f64(&p[1])]
}

/// lo <= exact <= hi, compared exactly.
fn holds(lo: f64, hi: f64, exact: &Rational) -> bool {
    Rational::from_float(lo).is_some_and(|l| l <= *exact)
        && (hi == f64::INFINITY || Rational::from_float(hi).is_some_and(|h| *exact <= h))
}

/// The double bounds enclose the exact squared segment distance, on random segments at
/// several scales, including touching, crossing, collinear and shared-endpoint pairs.
#[test]
fn segment_distance_bounds_enclose_the_exact_value() {
    let mut rng = crate::testing::gen::Rng(0x5e9);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let mut seen = [0usize; 2];
    for round in 0..4000 {
        let scale = [1i64, 1000, 1_000_000_000][round % 3];
        let mut p = || {
            [
                q(rng.range(-20, 20) * scale, rng.range(1, 7)),
                q(rng.range(-20, 20) * scale, rng.range(1, 7)),
            ]
        };
        let (a, b, mut c, d) = (p(), p(), p(), p());
        if round % 5 == 0 {
            c = b.clone(); // shared endpoint
        }
        if a == b || c == d {
            continue;
        }
        let exact = segment_distance_exact(&a, &b, &c, &d).0.into_inner();
        let (lo, hi) = bounds::segment_segment(boxed(&a), boxed(&b), boxed(&c), boxed(&d));
        assert!(holds(lo, hi, &exact), "{lo} {exact} {hi}");
        seen[usize::from(exact == Rational::from_integer(0.into()))] += 1;
    }
    assert!(seen[0] > 1000 && seen[1] > 500, "{seen:?}");
}

/// The bounds hold the exact value (compared exactly: lo and hi are doubles, so
/// rationals) on adversarial inputs: 60-bit coordinates at scales from 1e-140 to 1e140,
/// points on a segment and a relative 1e-13 off it (inside the 1e-9 margin the former
/// filter had), segments touching, crossing and collinear.
#[test]
fn bounds_hold_the_exact_value_at_every_scale() {
    let mut rng = crate::testing::gen::Rng(0xb0d5);
    let big = |rng: &mut crate::testing::gen::Rng| {
        let n = rng.range(-(1 << 30), 1 << 30) * (1 << 29) + rng.range(0, 1 << 29);
        Rational::new(n.into(), (rng.range(1, 1 << 30)).into())
    };
    let (mut inside, mut near, mut decided) = (0, 0, 0);
    for round in 0..6000 {
        let exp = [-175, -140, -40, 0, 7, 40, 140][round % 7];
        let scale = Rational::from_float(10f64.powi(exp)).unwrap();
        let mut p = || [&big(&mut rng) * &scale, &big(&mut rng) * &scale];
        let (a, b, c, d) = (p(), p(), p(), p());
        let x = match round % 4 {
            0 => closest_on_segment(&a, &b, &c),
            1 => {
                // A relative 1e-13 off the segment, along the normal.
                let f = closest_on_segment(&a, &b, &c);
                let eps = Rational::new(1.into(), 10_000_000_000_000i64.into());
                [
                    &f[0] - &(&(&c[1] - &b[1]) * &eps),
                    &f[1] + &(&(&c[0] - &b[0]) * &eps),
                ]
            }
            _ => a.clone(),
        };
        let check = |lo: f64, hi: f64, exact: &Rational| {
            let lo_q = Rational::from_float(lo).unwrap();
            assert!(lo_q <= *exact, "lo {lo} > {exact}");
            if hi.is_finite() {
                assert!(
                    *exact <= Rational::from_float(hi).unwrap(),
                    "hi {hi} < {exact}"
                );
            }
        };
        let exact = point_segment_dist2(&x, &b, &c);
        let (lo, hi) = bounds::point_segment(boxed(&x), boxed(&b), boxed(&c));
        check(lo, hi, &exact);
        inside += usize::from(round % 4 == 0);
        near += usize::from(round % 4 == 1 && lo > 0.0);
        // Segment pairs: [x, d] touches [b, c] at x in round 0 mod 4.
        let exact = segment_distance_exact(&x, &d, &b, &c).0.into_inner();
        let (lo, hi) = bounds::segment_segment(boxed(&x), boxed(&d), boxed(&b), boxed(&c));
        check(lo, hi, &exact);
        decided += usize::from(lo > 0.0 || hi < f64::INFINITY);
        let exact = segment_distance_exact(&a, &b, &c, &d).0.into_inner();
        let (lo, hi) = bounds::segment_segment(boxed(&a), boxed(&b), boxed(&c), boxed(&d));
        check(lo, hi, &exact);
    }
    // Not vacuous: points a relative 1e-13 off are usually separated by doubles, and
    // most pairs get finite bounds.
    assert!(
        inside > 1000 && near > 500 && decided > 5000,
        "{inside} {near} {decided}"
    );
}

/// The point-segment double bounds enclose the exact squared distance (the filter of
/// `euclidean_nearest`), including points on the segment and degenerate segments.
#[test]
fn point_segment_bounds_enclose_the_exact_value() {
    let mut rng = crate::testing::gen::Rng(0x5ea);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let mut zero = 0;
    for round in 0..4000 {
        let scale = [1i64, 1000, 1_000_000_000][round % 3];
        let mut p = || {
            [
                q(rng.range(-20, 20) * scale, rng.range(1, 7)),
                q(rng.range(-20, 20) * scale, rng.range(1, 7)),
            ]
        };
        let (mut a, b, c) = (p(), p(), p());
        if round % 7 == 0 {
            a = closest_on_segment(&a, &b, &c); // on the segment
        }
        let exact = point_segment_dist2(&a, &b, &c);
        let (lo, hi) = bounds::point_segment(boxed(&a), boxed(&b), boxed(&c));
        assert!(holds(lo, hi, &exact), "{lo} {exact} {hi}");
        zero += usize::from(exact == Rational::from_integer(0.into()));
    }
    assert!(zero > 300, "{zero}");
}

/// The direct point-segment distance equals the reference through the foot point.
#[test]
fn direct_point_segment_distance_is_the_reference() {
    let mut rng = crate::testing::gen::Rng(0x5eb);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    for round in 0..3000 {
        let mut p = || {
            [
                q(rng.range(-30, 30), rng.range(1, 9)),
                q(rng.range(-30, 30), rng.range(1, 9)),
            ]
        };
        let (a, mut b, c) = (p(), p(), p());
        if round % 11 == 0 {
            b = c.clone(); // degenerate segment
        }
        assert_eq!(
            point_segment_dist2_direct(&a, &b, &c).into_inner(),
            point_segment_dist2(&a, &b, &c)
        );
    }
}

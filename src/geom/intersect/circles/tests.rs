//! Unit tests of `geom::intersect::circles`' private double screens and structural
//! tangencies (moved from `geom::curve`'s tests with the functions).

use super::*;
use crate::testing::gen::Rng;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// `circles_apart_f64` claims only what the exact test says, |d| > R₁ + R₂ or |d| <
/// |R₁ − R₂| by exact `SqrtSum` signs, on circles drawn apart, nested, crossing, and
/// within 10⁻⁶ … 10⁻¹⁴ (relative) of external and internal tangency, with radii of one
/// and two square roots; and it claims many of them.
#[test]
fn apart_circles_agree_with_the_exact_test() {
    let mut rng = Rng(0xc1c1e);
    let mut said = [0usize; 3]; // claimed apart, claimed nested, exact misses
    for k in 0..4000 {
        let c1 = [
            q(rng.below(2001) as i64 - 1000, 7),
            q(rng.below(2001) as i64 - 1000, 9),
        ];
        let c2 = [
            q(rng.below(2001) as i64 - 1000, 11),
            q(rng.below(2001) as i64 - 1000, 3),
        ];
        let d = sub(&c2, &c1);
        let l = dot(&d, &d);
        if l.is_zero() {
            continue;
        }
        let dist = SqrtSum::sqrt(&l).unwrap();
        let r1 = SqrtSum::sqrt(&q(rng.below(5000) as i64 + 1, 13)).unwrap();
        // R₂ around the tangencies: |d| − R₁ (external) or |d| + R₁ (internal), nudged.
        let eps = q(1, 10i64.pow(6 + (k % 9) as u32));
        let nudge = k64(&eps) * &dist;
        let r2 = match k % 5 {
            0 => &(&dist - &r1) + &nudge,
            1 => &(&dist - &r1) - &nudge,
            2 => &(&dist + &r1) + &nudge,
            3 => &(&dist + &r1) - &nudge,
            _ => SqrtSum::sqrt(&q(rng.below(90_000) as i64 + 1, 17)).unwrap(),
        };
        if r2.sign() != Sign::Positive {
            continue;
        }
        let (a, b) = (
            Circle {
                center: c1.clone(),
                radius: r1.clone(),
            },
            Circle {
                center: c2.clone(),
                radius: r2.clone(),
            },
        );
        let sum = &r1 + &r2;
        let diff = &r1 - &r2;
        let outside = (k64(&l) - &(&sum * &sum)).sign() == Sign::Positive;
        let nested = (k64(&l) - &(&diff * &diff)).sign() == Sign::Negative;
        if outside || nested {
            said[2] += 1;
        }
        if circles_apart_f64(&a, &b, &l) {
            assert!(outside || nested, "claimed apart: {a:?} {b:?}");
            said[if outside { 0 } else { 1 }] += 1;
        }
    }
    assert!(said[0] > 100 && said[1] > 100, "{said:?}");
}

fn random_circle(rng: &mut Rng) -> Circle {
    let c = [
        q(rng.below(401) as i64 - 200, 7),
        q(rng.below(401) as i64 - 200, 9),
    ];
    let r = SqrtSum::sqrt(&q(rng.below(20_000) as i64 + 50, 3)).unwrap()
        + &SqrtSum::sqrt(&q(rng.below(300) as i64 + 1, 5)).unwrap();
    Circle {
        center: c,
        radius: r,
    }
}

/// Circles built tangent, externally and internally both ways, with radii of two square
/// roots: `circle_circle` answers `Tangent` at a point exactly on both circles (by the
/// structural relations, before any squaring).
#[test]
fn built_tangencies_are_found_structurally() {
    let mut rng = Rng(0x7a9);
    let mut found = 0;
    for k in 0..300 {
        let a = random_circle(&mut rng);
        let c2 = [
            q(rng.below(401) as i64 - 200, 11),
            q(rng.below(401) as i64 - 200, 13),
        ];
        let d = sub(&c2, &a.center);
        let l = dot(&d, &d);
        if l.is_zero() {
            continue;
        }
        let dist = SqrtSum::sqrt(&l).unwrap();
        let r2 = match k % 3 {
            0 => &dist - &a.radius,
            1 => &a.radius - &dist,
            _ => &a.radius + &dist,
        };
        if r2.sign() != Sign::Positive {
            continue;
        }
        let b = Circle {
            center: c2,
            radius: r2,
        };
        let CircleCircle::Tangent(p) = circle_circle(&a, &b) else {
            panic!("not tangent: {a:?} {b:?}");
        };
        assert_eq!(p.side_of_circle(&a), Sign::Zero);
        assert_eq!(p.side_of_circle(&b), Sign::Zero);
        assert!(structural_tangency(&a, &b, &d, &l).is_some());
        found += 1;
    }
    assert!(found > 150, "{found}");
}
fn k64(x: &Rational) -> SqrtSum {
    SqrtSum::from_rational(x.clone())
}

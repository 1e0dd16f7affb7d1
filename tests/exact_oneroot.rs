//! OneRoot: exact signs and comparisons (also across radicands), against an independent
//! high-precision reference.

use num_bigint::BigInt;
use proptest::prelude::*;
use std::cmp::Ordering;
use vigil::exact::stats;
use vigil::exact::{OneRoot, Rational, Sign, SqrtSum};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}
fn s(n: i64) -> SqrtSum {
    SqrtSum::from_integer(n)
}
fn rt(n: i64) -> SqrtSum {
    SqrtSum::sqrt(&q(n, 1)).unwrap()
}
fn one_root(a: SqrtSum, b: SqrtSum, g: SqrtSum) -> OneRoot {
    OneRoot::new(a, b, g).unwrap()
}

#[test]
fn signs_and_exact_zeros() {
    // 1 + √2 > 0, 1 − √2 < 0.
    assert_eq!(one_root(s(1), s(1), s(2)).sign(), Sign::Positive);
    assert_eq!(one_root(s(1), s(-1), s(2)).sign(), Sign::Negative);
    // √1 − 1 = 0; √2 − √2 with √2 in α.
    assert_eq!(one_root(s(-1), s(1), s(1)).sign(), Sign::Zero);
    assert_eq!(one_root(-rt(2), s(1), s(2)).sign(), Sign::Zero);
    // A nested radical: √(3 + 2√2) − 1 − √2 = 0.
    let gamma = s(3) + rt(2).mul_rational(&q(2, 1));
    assert_eq!(
        one_root(-(s(1) + rt(2)), s(1), gamma.clone()).sign(),
        Sign::Zero
    );
    // ... and its perturbations either way.
    assert_eq!(
        one_root(
            -(s(1) + rt(2)),
            s(1),
            &gamma + &SqrtSum::from_rational(q(1, 1000000))
        )
        .sign(),
        Sign::Positive
    );
    assert_eq!(
        one_root(
            -(s(1) + rt(2)),
            s(1),
            &gamma - &SqrtSum::from_rational(q(1, 1000000))
        )
        .sign(),
        Sign::Negative
    );
    // Tiny: √(10^40 + 1) − 10^20 > 0 (α = −10^20, β = 1, γ = 10^40 + 1).
    let big = num_traits::pow(BigInt::from(10), 20);
    let a = SqrtSum::from_rational(Rational::from_integer(-big.clone()));
    let g = SqrtSum::from_rational(Rational::from_integer(&big * &big + 1));
    assert_eq!(one_root(a.clone(), s(1), g).sign(), Sign::Positive);
    let g = SqrtSum::from_rational(Rational::from_integer(&big * &big - 1));
    assert_eq!(one_root(a, s(1), g).sign(), Sign::Negative);
    // A negative radicand is refused.
    assert!(OneRoot::new(s(0), s(1), s(-1)).is_err());
    assert!(OneRoot::new(s(0), s(1), rt(2) - s(2)).is_err());
}

#[test]
fn comparisons_across_radicands() {
    // √(3 + 2√2) = 1 + √2.
    let x = one_root(s(0), s(1), s(3) + rt(2).mul_rational(&q(2, 1)));
    let y = one_root(s(1), s(1), s(2));
    assert_eq!(x.cmp_exact(&y), Ordering::Equal);
    assert_eq!(x, y);
    // √(5 + 2√6) = √2 + √3, with the root on different sides.
    let x = one_root(s(0), s(1), s(5) + rt(6).mul_rational(&q(2, 1)));
    let y = one_root(rt(2), s(1), s(3));
    assert_eq!(x, y);
    // Strict comparisons that need the squaring step: 2 + √3 vs 1 + √7 (3.732 vs 3.646).
    let a = one_root(s(2), s(1), s(3));
    let b = one_root(s(1), s(1), s(7));
    assert_eq!(a.cmp_exact(&b), Ordering::Greater);
    assert_eq!(b.cmp_exact(&a), Ordering::Less);
    // A near tie: √(10^40 + 2) = 10^20 √(1 + 2·10^-40) = 10^20 + 10^-20 − (10^-60)/2 + …,
    // just below 10^20 + √(10^-40) = 10^20 + 10^-20.
    let big = num_traits::pow(BigInt::from(10), 20);
    let a = one_root(
        s(0),
        s(1),
        SqrtSum::from_rational(Rational::from_integer(&big * &big + 2)),
    );
    let b = one_root(
        SqrtSum::from_rational(Rational::from_integer(big.clone())),
        s(1),
        SqrtSum::from_rational(Rational::new(BigInt::from(1), &big * &big)),
    );
    assert_eq!(a.cmp_exact(&b), Ordering::Less);
    // With rationals.
    assert_eq!(
        one_root(s(1), s(1), s(2)).cmp_rational(&q(12071, 5000)),
        Ordering::Greater
    );
    assert_eq!(
        one_root(s(1), s(1), s(2)).cmp_rational(&q(12072, 5000)),
        Ordering::Less
    );
}

#[test]
fn arithmetic_where_closed() {
    let x = one_root(s(1), s(2), s(3));
    let y = one_root(rt(2), s(-1), s(3));
    let sum = x.checked_add(&y).unwrap();
    assert_eq!(sum, one_root(s(1) + rt(2), s(1), s(3)));
    // (1 + 2√3)(√2 − √3) = √2 − √3 + 2√6 − 6.
    let prod = x.checked_mul(&y).unwrap();
    let want = OneRoot::from_sqrt_sum(rt(2) + rt(6).mul_rational(&q(2, 1)) - s(6))
        .checked_sub(&one_root(s(0), s(1), s(3)))
        .unwrap();
    assert_eq!(prod, want);
    // Different radicands do not combine in this rung.
    assert!(x.checked_add(&one_root(s(0), s(1), s(5))).is_none());
    assert!(x.div_rational(&q(0, 1)).is_err());
    assert_eq!(
        x.div_rational(&q(2, 1)).unwrap(),
        one_root(SqrtSum::from_rational(q(1, 2)), s(1), s(3))
    );
    assert_eq!(-&x, one_root(s(-1), s(-2), s(3)));
}

#[test]
fn decimals_and_counters() {
    assert_eq!(
        one_root(s(1), s(1), s(2)).to_decimal(30),
        "2.414213562373095048801688724210"
    );
    assert_eq!(one_root(s(0), s(-1), s(2)).to_decimal(5), "-1.41421");
    // An exact tie: 1/2 + 0·√2 at 0 digits goes to the even 0.
    assert_eq!(
        one_root(SqrtSum::from_rational(q(1, 2)), s(0), s(2)).to_decimal(0),
        "0"
    );
    assert_eq!(one_root(s(0), s(1), s(0)).to_decimal(3), "0.000");
    stats::reset();
    let _ = one_root(s(1), s(1), s(2)).sign();
    assert_eq!(stats::snapshot().one_root.filter, 1);
    let _ = one_root(-rt(2), s(1), s(2)).sign();
    assert_eq!(stats::snapshot().one_root.symbolic_zero, 1);
    let big = num_traits::pow(BigInt::from(10), 20);
    let a = SqrtSum::from_rational(Rational::from_integer(-big.clone()));
    let _ = one_root(
        a,
        s(1),
        SqrtSum::from_rational(Rational::from_integer(&big * &big + 1)),
    )
    .sign();
    assert_eq!(stats::snapshot().one_root.refinement, 1);
    assert_eq!(format!("{}", one_root(s(1), s(2), s(3))), "1 + 2*sqrt(3)");
}

/// Independent reference: rational bounds for a SqrtSum from its 60-digit decimal (error
/// < 10^-59), square roots by bisection on rationals.
fn bounds(x: &SqrtSum) -> (Rational, Rational) {
    let d = x.to_decimal(60);
    let v: Rational = {
        let neg = d.starts_with('-');
        let t = d.trim_start_matches('-').replace('.', "");
        let n: BigInt = t.parse().unwrap();
        let r = Rational::new(n, num_traits::pow(BigInt::from(10), 60));
        if neg {
            -r
        } else {
            r
        }
    };
    let e = Rational::new(BigInt::from(1), num_traits::pow(BigInt::from(10), 59));
    (&v - &e, v + e)
}

fn sqrt_bounds(lo: &Rational, hi: &Rational) -> (Rational, Rational) {
    let zero = Rational::from_integer(BigInt::from(0));
    let root = |x: &Rational, up: bool| {
        if *x <= zero {
            return zero.clone();
        }
        let (mut a, mut b) = (zero.clone(), x + Rational::from_integer(BigInt::from(1)));
        for _ in 0..220 {
            let m = (&a + &b) / Rational::from_integer(BigInt::from(2));
            if &m * &m <= *x {
                a = m
            } else {
                b = m
            }
        }
        if up {
            b
        } else {
            a
        }
    };
    (root(lo, false), root(hi, true))
}

fn mul_iv(a: &(Rational, Rational), b: &(Rational, Rational)) -> (Rational, Rational) {
    let p = [&a.0 * &b.0, &a.0 * &b.1, &a.1 * &b.0, &a.1 * &b.1];
    (
        p.iter().min().unwrap().clone(),
        p.iter().max().unwrap().clone(),
    )
}

fn small_sqrt_sum() -> impl Strategy<Value = SqrtSum> {
    proptest::collection::vec(
        (
            -20i64..20,
            1i64..6,
            prop::sample::select(vec![1i64, 2, 3, 5, 6, 8, 12]),
        ),
        1..3,
    )
    .prop_map(|terms| {
        terms.iter().fold(SqrtSum::zero(), |acc, &(c, d, r)| {
            acc + SqrtSum::scaled_sqrt(q(c, d), &q(r, 1)).unwrap()
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn signs_agree_with_the_reference(a in small_sqrt_sum(), b in small_sqrt_sum(), g in small_sqrt_sum()) {
        prop_assume!(g.sign() != Sign::Negative);
        let x = one_root(a.clone(), b.clone(), g.clone());
        let (ga, gb) = bounds(&g);
        let r = sqrt_bounds(&ga, &gb);
        let prod = mul_iv(&bounds(&b), &r);
        let (al, ah) = bounds(&a);
        let (lo, hi) = (al + prod.0, ah + prod.1);
        let zero = Rational::from_integer(BigInt::from(0));
        if lo > zero { prop_assert_eq!(x.sign(), Sign::Positive); }
        if hi < zero { prop_assert_eq!(x.sign(), Sign::Negative); }
        // x − x is exactly zero, across representations.
        let y = one_root(a.clone() + SqrtSum::from_integer(1) - SqrtSum::from_integer(1), b.clone(), g.clone());
        prop_assert_eq!(x.cmp_exact(&y), Ordering::Equal);
    }

    #[test]
    fn comparisons_are_antisymmetric_and_match_the_difference(
        a in small_sqrt_sum(), b in small_sqrt_sum(), g in small_sqrt_sum(),
        c in small_sqrt_sum(), d in small_sqrt_sum(), h in small_sqrt_sum(),
    ) {
        prop_assume!(g.sign() != Sign::Negative && h.sign() != Sign::Negative);
        let x = one_root(a, b, g);
        let y = one_root(c, d, h);
        prop_assert_eq!(x.cmp_exact(&y), y.cmp_exact(&x).reverse());
        // Consistent with the f64 values where those are far apart.
        let (fx, fy) = (x.to_f64_approx(), y.to_f64_approx());
        if (fx - fy).abs() > 1e-6 * (1.0 + fx.abs() + fy.abs()) {
            prop_assert_eq!(x.cmp_exact(&y), fx.partial_cmp(&fy).unwrap());
        }
    }
}

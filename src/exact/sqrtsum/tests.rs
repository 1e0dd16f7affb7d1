//! Unit tests of `exact::sqrtsum`, in their own file so the module holds only library code.

use super::*;
use num_traits::Pow;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

fn key(n: &BigInt) -> ClassKey {
    class_key(n, small_prime_mask(n.magnitude()))
}

fn sq(n: i64) -> SqrtSum {
    SqrtSum::sqrt(&q(n, 1)).unwrap()
}

#[test]
fn sqrtsums_can_cross_threads() {
    fn check<T: Send + Sync>() {}
    check::<SqrtSum>();
}

#[test]
fn zero_denominators_are_errors_not_panics() {
    let bad = Rational::new_raw(BigInt::one(), BigInt::zero());
    assert_eq!(SqrtSum::sqrt(&bad).unwrap_err(), ExactError::DivisionByZero);
    assert_eq!(
        SqrtSum::scaled_sqrt(bad.clone(), &q(2, 1)).unwrap_err(),
        ExactError::DivisionByZero
    );
    assert_eq!(
        sq(2).div_rational(&bad).unwrap_err(),
        ExactError::DivisionByZero
    );
}

#[test]
fn stripping_removes_small_prime_squares_only() {
    let n = BigUint::from(2u64 * 2 * 2 * 9 * 97 * 97 * 101 * 101 * 5);
    let (k, m, mask) = strip_small_squares(n);
    assert_eq!(k, BigUint::from(2u64 * 3 * 97));
    assert_eq!(m, BigUint::from(2u64 * 101 * 101 * 5));
    assert_eq!(mask, 0b101);
    let (k, m, mask) = strip_small_squares(BigUint::from(1u32));
    assert_eq!((k, m, mask), (BigUint::one(), BigUint::one(), 0));
}

#[test]
fn class_filter_never_rejects_a_true_class_pair() {
    // a = s x², b = s y² with big x, y: the quick filter must let every pair through.
    let mut count = 0;
    for s in [2u64, 3, 6, 101, 10403, 2 * 3 * 5 * 7 * 11 * 13] {
        for x in [1u64, 101, 103, 10007, 1_000_003] {
            for y in [1u64, 107, 127, 10009, 999_983] {
                if x == y {
                    continue;
                }
                let a = BigInt::from(s) * BigInt::from(x).pow(2u32);
                let b = BigInt::from(s) * BigInt::from(y).pow(2u32);
                assert!(maybe_same_class(&key(&a), &key(&b)), "{a} {b}");
                assert!(same_class(&a, &b).is_some());
                count += 1;
            }
        }
    }
    assert!(count > 100);
    // And it rejects most pairs in different classes.
    let mut passed = 0;
    for a in 10201u64..10301 {
        for b in 20000u64..20040 {
            if maybe_same_class(&key(&BigInt::from(a)), &key(&BigInt::from(b))) {
                passed += 1;
                assert!(same_class(&BigInt::from(a), &BigInt::from(b)).is_none() || a * b == 0);
            }
        }
    }
    assert!(passed < 100, "filter let {passed} of 4000 pairs through");
}

#[test]
fn folding_big_prime_squares_merges_to_the_gcd() {
    // 101² · 2 is not stripped (101 > 100), yet it is folded with √2.
    let big = SqrtSum::sqrt(&q(101 * 101 * 2, 1)).unwrap();
    assert_eq!(big.terms[0].rad, BigInt::from(20402));
    let s = &big + &sq(2);
    assert_eq!(s.num_terms(), 1);
    assert_eq!(s.terms[0].rad, BigInt::from(2));
    assert_eq!(s.terms[0].coef, q(102, 1));
    assert!((&big - sq(2).mul_rational(&q(101, 1))).is_zero());
    // A product can become a perfect square only through the big primes.
    let p = &big * &sq(2);
    assert_eq!(p.as_rational(), Some(q(202, 1)));
}

#[test]
fn bounds_enclose_the_value() {
    let v = &sq(2) - sq(3).mul_rational(&q(2, 7)) + SqrtSum::from_rational(q(-1, 3));
    // √2 - 2/7 √3 - 1/3 ≈ 0.58309...; at p = 10 the bounds are close integers.
    for p in [0usize, 1, 10, 64, 200] {
        let (lo, hi) = v.bounds_at(p);
        assert!(lo <= hi && &hi - &lo <= BigInt::from(4), "{p}: {lo} {hi}");
        let (flo, fhi) = v.filter_interval();
        let scale = 2f64.powi(p as i32);
        assert!(lo.to_f64().unwrap() <= fhi * scale && hi.to_f64().unwrap() >= flo * scale);
    }
    let (lo, hi) = v.filter_interval();
    let x = 2f64.sqrt() - 2.0 / 7.0 * 3f64.sqrt() - 1.0 / 3.0;
    assert!(lo < x && x < hi && hi - lo < 1e-14);
}

#[test]
fn same_sign_fast_path_and_tiny_coefficients() {
    // Coefficients far below the double range: the filter cannot help, signs stay exact.
    let tiny = Rational::new(BigInt::one(), BigInt::from(10).pow(400u32));
    let a = sq(2).mul_rational(&tiny);
    let b = sq(3).mul_rational(&tiny);
    assert_eq!(a.sign(), Sign::Positive);
    assert_eq!((&a - &b).sign(), Sign::Negative);
    assert_eq!((&b - &a).sign(), Sign::Positive);
    let (lo, hi) = (&a - &b).enclose_f64();
    assert!(lo < 0.0 && hi <= 0.0);
    let huge = Rational::from_integer(BigInt::from(10).pow(400u32));
    let c = (&sq(3) - &sq(2)).mul_rational(&huge);
    assert_eq!(c.sign(), Sign::Positive);
    assert_eq!(c.enclose_f64(), (f64::MAX, f64::INFINITY));
    assert_eq!((-&c).enclose_f64(), (f64::NEG_INFINITY, f64::MIN));
    assert_eq!(c.to_f64_approx(), f64::INFINITY);
}

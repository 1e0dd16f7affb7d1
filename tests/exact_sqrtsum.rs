//! Integration tests of the `SqrtSum` rung: exact zeros, tiny non-zero signs, ordering,
//! counters, errors, decimal and textual output, certified enclosures, and property tests
//! against an independent reference (square roots bounded by bisection on rationals).

use std::cmp::Ordering;

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Pow, Signed, Zero};
use proptest::prelude::*;

use vigil::exact::decimal::rational_to_decimal;
use vigil::exact::rational::{enclose_f64, from_f64_exact, parse_rational};
use vigil::exact::stats;
use vigil::exact::{ExactError, Rational, Sign, SqrtSum};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

fn int(n: &BigInt) -> Rational {
    Rational::from_integer(n.clone())
}

fn sqrt(x: &Rational) -> SqrtSum {
    SqrtSum::sqrt(x).expect("non-negative radicand")
}

fn sqrt_i(n: i64) -> SqrtSum {
    sqrt(&q(n, 1))
}

fn ten_pow(e: u32) -> BigInt {
    BigInt::from(10).pow(e)
}

/// A 100-digit integer that is not a perfect square and has no small structure.
fn hundred_digits() -> BigInt {
    ten_pow(99) * 3 + BigInt::parse_bytes(b"1234567890987654321234567", 10).unwrap()
}

fn assert_exact_zero(v: &SqrtSum, what: &str) {
    assert!(v.is_zero(), "{what} should be exactly zero, is {v}");
    assert_eq!(v.num_terms(), 0, "{what}");
    assert_eq!(v.as_rational(), Some(Rational::zero()), "{what}");
    stats::reset();
    assert_eq!(v.sign(), Sign::Zero, "{what}");
    assert_eq!(stats::snapshot().sqrt_sum.symbolic_zero, 1, "{what}");
}

// ---------------------------------------------------------------------------------------
// Exact zeros
// ---------------------------------------------------------------------------------------

#[test]
fn classic_identities_are_exact_zeros() {
    assert_exact_zero(&(sqrt_i(2) * sqrt_i(3) - sqrt_i(6)), "√2·√3 − √6");
    assert_exact_zero(&(sqrt_i(8) - sqrt_i(2).mul_rational(&q(2, 1))), "√8 − 2√2");
    let half = sqrt(&q(1, 2)) - sqrt_i(2).div_rational(&q(2, 1)).unwrap();
    assert_exact_zero(&half, "√(1/2) − √2/2");
    let v = sqrt_i(12) + sqrt_i(27) - sqrt_i(3).mul_rational(&q(5, 1));
    assert_exact_zero(&v, "√12 + √27 − 5√3");
    assert_exact_zero(
        &(sqrt_i(2) * sqrt_i(2) - SqrtSum::from_integer(2)),
        "√2·√2 − 2",
    );
    assert_exact_zero(
        &(sqrt(&q(9, 4)) - SqrtSum::from_rational(q(3, 2))),
        "√(9/4) − 3/2",
    );
    assert_exact_zero(&(sqrt(&q(2, 9)) - sqrt(&q(8, 36))), "√(2/9) − √(8/36)");
    // (√2 + √3)² = 5 + 2√6
    let s = sqrt_i(2) + sqrt_i(3);
    let v = &s * &s - SqrtSum::from_integer(5) - sqrt_i(6).mul_rational(&q(2, 1));
    assert_exact_zero(&v, "(√2 + √3)² − 5 − 2√6");
    // (√5 − √3)(√5 + √3) = 2
    let v = (sqrt_i(5) - sqrt_i(3)) * (sqrt_i(5) + sqrt_i(3)) - SqrtSum::from_integer(2);
    assert_exact_zero(&v, "(√5 − √3)(√5 + √3) − 2");
}

#[test]
fn square_factors_with_hundred_digit_numbers_fold_to_zero() {
    let a = hundred_digits();
    for b in [2i64, 3, 5, 6, 7, 10, 101, 10403] {
        let b = BigInt::from(b);
        let lhs = sqrt(&int(&(&a * &a * &b)));
        let rhs = sqrt(&int(&b)).mul_rational(&int(&a));
        assert_exact_zero(&(&lhs - &rhs), &format!("√(a²·{b}) − a√{b}"));
        assert_eq!(lhs, rhs);
    }
    // A 100-digit radicand b (not a square) with small and 100-digit multipliers a.
    let b = hundred_digits() + 17;
    for a in [
        BigInt::from(3),
        BigInt::from(101 * 103),
        hundred_digits() + 2,
    ] {
        let lhs = sqrt(&int(&(&a * &a * &b)));
        let rhs = sqrt(&int(&b)).mul_rational(&int(&a));
        assert_exact_zero(&(&lhs - &rhs), "√(a²b) − a√b with 100-digit b");
        // Folding also works the other way round and with rational radicands.
        let v = sqrt(&Rational::new(b.clone(), &a * &a))
            - sqrt(&int(&b)).div_rational(&int(&a)).unwrap();
        assert_exact_zero(&v, "√(b/a²) − √b/a");
    }
}

#[test]
fn non_zero_sums_are_not_zero() {
    for v in [
        sqrt_i(2) + sqrt_i(3) - sqrt_i(5),
        sqrt_i(8) - sqrt_i(2),
        sqrt_i(2) * sqrt_i(3) - sqrt_i(5),
    ] {
        assert!(!v.is_zero(), "{v}");
        assert_ne!(v.sign(), Sign::Zero, "{v}");
    }
}

// ---------------------------------------------------------------------------------------
// Tiny non-zero signs (refinement)
// ---------------------------------------------------------------------------------------

#[test]
fn tiny_differences_have_exact_signs() {
    let e20 = ten_pow(20);
    let cases: Vec<(SqrtSum, Sign)> = {
        let mut v = Vec::new();
        // √(10^40 + 1) − 10^20 ≈ 5·10^-21
        v.push((
            sqrt(&int(&(ten_pow(40) + 1))) - SqrtSum::from(e20.clone()),
            Sign::Positive,
        ));
        for a in [ten_pow(30), hundred_digits()] {
            let aa = &a * &a;
            v.push((
                sqrt(&int(&(&aa + 1))) - SqrtSum::from(a.clone()),
                Sign::Positive,
            ));
            v.push((
                sqrt(&int(&(&aa - 1))) - SqrtSum::from(a.clone()),
                Sign::Negative,
            ));
            // √(a² + 1) − √(a² − 1) = 1/a + 1/(8a⁵) + … > 1/a.
            let d = sqrt(&int(&(&aa + 1))) - sqrt(&int(&(&aa - 1)));
            v.push((
                d - SqrtSum::from_rational(Rational::new(BigInt::one(), a.clone())),
                Sign::Positive,
            ));
        }
        v
    };
    for (v, expected) in cases {
        stats::reset();
        assert_eq!(v.sign(), expected, "{v}");
        assert_eq!((-&v).sign(), expected.negate(), "-({v})");
        let s = stats::snapshot().sqrt_sum;
        assert_eq!(s.refinement, 2, "both signs need refinement: {s:?}");
        assert_eq!(s.filter, 0);
        assert!(!v.is_zero());
    }
}

#[test]
fn many_classes_against_known_expansions() {
    let s = sqrt_i(2) + sqrt_i(3) + sqrt_i(5) + sqrt_i(7);
    assert_eq!(s.num_terms(), 4);
    // 8.0280836585063526292399244880861071066633546718813046...
    let below = parse_rational(
        "80280836585063526292399244880861071066633/10000000000000000000000000000000000000000",
    )
    .unwrap();
    let above = parse_rational(
        "80280836585063526292399244880861071066634/10000000000000000000000000000000000000000",
    )
    .unwrap();
    assert_eq!(s.cmp_rational(&below), Ordering::Greater);
    assert_eq!(s.cmp_rational(&above), Ordering::Less);
    assert_eq!(
        (&s - SqrtSum::from_rational(q(41, 5))).sign(),
        Sign::Negative
    );
    assert_eq!(
        (&s - SqrtSum::from_rational(q(8028, 1000))).sign(),
        Sign::Positive
    );
    assert_eq!(s.to_decimal(0), "8");
    assert_eq!(s.to_decimal(3), "8.028");
    assert_eq!(s.to_decimal(10), "8.0280836585");
    assert_eq!(
        s.to_decimal(40),
        "8.0280836585063526292399244880861071066634"
    );
    assert_eq!(
        s.to_decimal(60),
        "8.028083658506352629239924488086107106663354671881304605871718"
    );
    // Interleaved cancellation: (√2+√3+√5+√7)(√2+√3−√5−√7) = (√2+√3)² − (√5+√7)² < 0
    let t = sqrt_i(2) + sqrt_i(3) - sqrt_i(5) - sqrt_i(7);
    let p = &s * &t;
    assert_eq!(p.sign(), Sign::Negative);
    let expected = SqrtSum::from_integer(-7) + sqrt_i(6).mul_rational(&q(2, 1))
        - sqrt_i(35).mul_rational(&q(2, 1));
    assert_eq!(p, expected);
}

// ---------------------------------------------------------------------------------------
// Ordering
// ---------------------------------------------------------------------------------------

#[test]
fn ordering_is_exact_and_consistent() {
    let e15 = ten_pow(15);
    let mut values = vec![
        sqrt_i(2),
        SqrtSum::from_rational(q(1414, 1000)),
        SqrtSum::from_rational(q(1415, 1000)),
        sqrt_i(3) - SqrtSum::one(),
        sqrt(&q(1, 2)).mul_rational(&q(2, 1)),
        SqrtSum::zero(),
        -sqrt_i(5),
        sqrt(&int(&(&e15 * &e15 + 1))) - SqrtSum::from(e15.clone()),
        SqrtSum::from_rational(Rational::new(BigInt::one(), &e15 * 2)),
        sqrt_i(8).div_rational(&q(2, 1)).unwrap(),
    ];
    values.sort();
    for w in values.windows(2) {
        assert!(w[0] <= w[1], "{} > {}", w[0], w[1]);
    }
    for a in &values {
        for b in &values {
            let ab = a.cmp(b);
            assert_eq!(ab, b.cmp(a).reverse(), "{a} vs {b}");
            assert_eq!(ab == Ordering::Equal, a == b, "{a} vs {b}");
            assert_eq!(ab, (a - b).sign().to_ordering());
        }
    }
    // The three spellings of √2 are equal; √(10^30+1) − 10^15 sits just below 1/(2·10^15).
    assert_eq!(sqrt_i(2), sqrt(&q(1, 2)).mul_rational(&q(2, 1)));
    assert_eq!(sqrt_i(2), sqrt_i(8).div_rational(&q(2, 1)).unwrap());
    let tiny = sqrt(&int(&(&e15 * &e15 + 1))) - SqrtSum::from(e15.clone());
    let bound = Rational::new(BigInt::one(), &e15 * 2);
    assert_eq!(tiny.cmp_rational(&bound), Ordering::Less);
    assert_eq!(tiny.cmp_rational(&Rational::zero()), Ordering::Greater);
    assert!(tiny > SqrtSum::zero());
    assert!(-sqrt_i(5) < -sqrt_i(3));
    assert_eq!(sqrt_i(7).cmp_rational(&q(7, 1)), Ordering::Less);
    assert_eq!(sqrt_i(49).cmp_rational(&q(7, 1)), Ordering::Equal);
    assert_eq!(sqrt_i(3).max(sqrt_i(2)), sqrt_i(3));
}

// ---------------------------------------------------------------------------------------
// Counters
// ---------------------------------------------------------------------------------------

#[test]
fn counters_record_how_signs_were_settled() {
    stats::reset();
    assert_eq!((sqrt_i(2) - SqrtSum::one()).sign(), Sign::Positive);
    assert_eq!((sqrt_i(2) + sqrt_i(3) - sqrt_i(10)).sign(), Sign::Negative);
    let s = stats::snapshot().sqrt_sum;
    assert_eq!((s.filter, s.refinement, s.symbolic_zero), (2, 0, 0));

    let e20 = ten_pow(20);
    let tiny = sqrt(&int(&(ten_pow(40) + 1))) - SqrtSum::from(e20);
    assert_eq!(tiny.sign(), Sign::Positive);
    let s = stats::snapshot().sqrt_sum;
    assert_eq!((s.filter, s.refinement, s.symbolic_zero), (2, 1, 0));

    assert_eq!((sqrt_i(8) - sqrt_i(2) - sqrt_i(2)).sign(), Sign::Zero);
    let s = stats::snapshot().sqrt_sum;
    assert_eq!((s.filter, s.refinement, s.symbolic_zero), (2, 1, 1));
    assert_eq!(s.total(), 4);

    // Equality is symbolic and not counted; ordering is a sign and is.
    stats::reset();
    assert!(sqrt_i(8) != sqrt_i(2));
    assert_eq!(stats::snapshot().sqrt_sum.total(), 0);
    assert!(sqrt_i(8) > sqrt_i(2));
    assert_eq!(stats::snapshot().sqrt_sum.filter, 1);
    // Decimal output makes exact comparisons but does not count them.
    stats::reset();
    let _ = sqrt_i(2).to_decimal(20);
    assert_eq!(stats::snapshot().sqrt_sum.total(), 0);
}

// ---------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------

#[test]
fn errors_are_typed() {
    assert_eq!(
        SqrtSum::sqrt(&q(-1, 1)).unwrap_err(),
        ExactError::NegativeRadicand("-1".to_string())
    );
    assert_eq!(
        SqrtSum::scaled_sqrt(Rational::zero(), &q(-3, 7)).unwrap_err(),
        ExactError::NegativeRadicand("-3/7".to_string())
    );
    assert_eq!(
        sqrt_i(2).div_rational(&Rational::zero()).unwrap_err(),
        ExactError::DivisionByZero
    );
    assert_eq!(SqrtSum::sqrt(&Rational::zero()).unwrap(), SqrtSum::zero());
    assert!(SqrtSum::sqrt(&Rational::zero()).unwrap().is_zero());
    assert_eq!(
        SqrtSum::scaled_sqrt(q(3, 1), &q(4, 1))
            .unwrap()
            .as_rational(),
        Some(q(6, 1))
    );
}

// ---------------------------------------------------------------------------------------
// Decimal output
// ---------------------------------------------------------------------------------------

#[test]
fn decimal_output_is_correctly_rounded() {
    // √2 = 1.41421356237309504880168872420969807856967187537694 807…: the 50-digit
    // truncation ends in 4, the correct rounding in 5.
    assert_eq!(
        sqrt_i(2).to_decimal(50),
        "1.41421356237309504880168872420969807856967187537695"
    );
    assert_eq!(
        sqrt_i(2).to_decimal(51),
        "1.414213562373095048801688724209698078569671875376948"
    );
    assert_eq!(
        sqrt_i(2).to_decimal(49),
        "1.4142135623730950488016887242096980785696718753769"
    );
    assert_eq!((-sqrt_i(2)).to_decimal(3), "-1.414");
    assert_eq!((-sqrt_i(2)).to_decimal(0), "-1");
    assert_eq!(sqrt_i(2).to_decimal(0), "1");
    assert_eq!(sqrt_i(3).to_decimal(1), "1.7");
    // 3/2 + 2√3 − √7/5 = 4.434951352924836468954569532283 8926…
    let v = SqrtSum::from_rational(q(3, 2)) + sqrt_i(12) - sqrt(&q(7, 25));
    assert_eq!(v.to_decimal(30), "4.434951352924836468954569532284");
    // Exact ties of rationals go to even.
    for (x, d, s) in [
        (q(1, 8), 2, "0.12"),
        (q(3, 8), 2, "0.38"),
        (q(-1, 2), 0, "0"),
        (q(5, 2), 0, "2"),
        (q(-5, 2), 0, "-2"),
        (q(-3, 2), 0, "-2"),
        (q(1, 2), 0, "0"),
        (q(-1, 2000), 3, "0.000"),
        (q(-1, 3), 3, "-0.333"),
        (q(0, 1), 2, "0.00"),
    ] {
        assert_eq!(
            SqrtSum::from_rational(x.clone()).to_decimal(d),
            s,
            "{x} at {d}"
        );
        assert_eq!(rational_to_decimal(&x, d), s, "{x} at {d}");
    }
    // A tie reached through folding: √(1/64) = 1/8.
    assert_eq!(sqrt(&q(1, 64)).to_decimal(2), "0.12");
    // Irrational values that round to zero have no minus sign.
    let e20 = ten_pow(20);
    let tiny = sqrt(&int(&(ten_pow(40) + 1))) - SqrtSum::from(e20);
    assert_eq!((-&tiny).to_decimal(3), "0.000");
    assert_eq!((-&tiny).to_decimal(0), "0");
    assert_eq!(tiny.to_decimal(21), "0.000000000000000000005");
    assert_eq!((-&tiny).to_decimal(21), "-0.000000000000000000005");
    // √(10^30 + 1) − 10^15 = 5·10^-16 − 1.25·10^-46…: just below the boundary 5·10^-16.
    let e15 = ten_pow(15);
    let near = sqrt(&int(&(&e15 * &e15 + 1))) - SqrtSum::from(e15);
    assert_eq!(near.to_decimal(15), "0.000000000000000");
    assert_eq!(near.to_decimal(16), "0.0000000000000005");
    // Big values.
    let big = sqrt(&int(&(ten_pow(40) * 2)));
    assert_eq!(big.to_decimal(2), "141421356237309504880.17");
}

// ---------------------------------------------------------------------------------------
// Display and structure
// ---------------------------------------------------------------------------------------

#[test]
fn display_uses_the_exact_syntax() {
    let v = SqrtSum::from_rational(q(3, 2)) + sqrt_i(12) - sqrt(&q(7, 25));
    assert_eq!(v.to_string(), "3/2 + 2*sqrt(3) - 1/5*sqrt(7)");
    assert_eq!(SqrtSum::zero().to_string(), "0");
    assert_eq!(SqrtSum::from_rational(q(-4, 6)).to_string(), "-2/3");
    assert_eq!((-sqrt_i(2)).to_string(), "-sqrt(2)");
    assert_eq!(sqrt(&q(1, 2)).to_string(), "1/2*sqrt(2)");
    assert_eq!((sqrt_i(3) - sqrt_i(2)).to_string(), "-sqrt(2) + sqrt(3)");
    assert_eq!(
        (SqrtSum::from_integer(-1) - sqrt_i(75)).to_string(),
        "-1 - 5*sqrt(3)"
    );
    assert_eq!(sqrt_i(36).to_string(), "6");
    // Same value built in different orders prints identically.
    let a = sqrt_i(18) + SqrtSum::one() + sqrt_i(3) - sqrt(&q(1, 2));
    let b = sqrt(&q(1, 3)).mul_rational(&q(3, 1))
        + sqrt_i(8)
        + sqrt(&q(1, 8)).mul_rational(&q(2, 1))
        + SqrtSum::one();
    assert_eq!(a, b);
    assert_eq!(a.to_string(), b.to_string());
    assert_eq!(a.to_string(), "1 + 5/2*sqrt(2) + sqrt(3)");
}

#[test]
fn terms_and_rational_parts() {
    let v = SqrtSum::from_rational(q(3, 2)) + sqrt_i(12) - sqrt(&q(7, 25));
    let terms: Vec<(Rational, BigInt)> = v.terms().map(|(c, r)| (c.clone(), r.clone())).collect();
    assert_eq!(
        terms,
        vec![
            (q(3, 2), BigInt::from(1)),
            (q(2, 1), BigInt::from(3)),
            (q(-1, 5), BigInt::from(7)),
        ]
    );
    assert_eq!(v.num_terms(), 3);
    assert_eq!(v.as_rational(), None);
    assert_eq!(sqrt_i(3).terms().count(), 1);
    assert_eq!(SqrtSum::zero().terms().count(), 0);
    assert_eq!((sqrt_i(3) * sqrt_i(12)).as_rational(), Some(q(6, 1)));
    // Mixed operations with rationals, both orders, owned and borrowed.
    let r = q(1, 3);
    let x = sqrt_i(2);
    assert_eq!(&x * &r, x.mul_rational(&r));
    assert_eq!(r.clone() * x.clone(), x.mul_rational(&r));
    assert_eq!((&x + &r) - r.clone(), x);
    assert_eq!(&r - &x, -(&x - &r));
    assert_eq!((&r + x.clone()).cmp_rational(&r), Ordering::Greater);
    let mut y = x.clone();
    y += &x;
    y -= sqrt_i(8);
    assert!(y.is_zero());
    let mut z = x.clone();
    z *= &x;
    assert_eq!(z.as_rational(), Some(q(2, 1)));
    let total: SqrtSum = [sqrt_i(2), sqrt_i(8), sqrt_i(18)].iter().sum();
    assert_eq!(total, sqrt_i(72));
    let prod: SqrtSum = [sqrt_i(2), sqrt_i(3), sqrt_i(6)].into_iter().product();
    assert_eq!(prod.as_rational(), Some(q(6, 1)));
    assert_eq!((-sqrt_i(3)).abs(), sqrt_i(3));
}

// ---------------------------------------------------------------------------------------
// Certified enclosures
// ---------------------------------------------------------------------------------------

fn rational_in(x: &Rational, (lo, hi): (f64, f64)) -> bool {
    let above_lo = from_f64_exact(lo).map_or(lo == f64::NEG_INFINITY, |l| l <= *x);
    let below_hi = from_f64_exact(hi).map_or(hi == f64::INFINITY, |h| *x <= h);
    above_lo && below_hi
}

fn sqrtsum_in(x: &SqrtSum, (lo, hi): (f64, f64)) -> bool {
    let above_lo = from_f64_exact(lo).map_or(lo == f64::NEG_INFINITY, |l| {
        x.cmp_rational(&l) != Ordering::Less
    });
    let below_hi = from_f64_exact(hi).map_or(hi == f64::INFINITY, |h| {
        x.cmp_rational(&h) != Ordering::Greater
    });
    above_lo && below_hi
}

#[test]
fn rational_enclosures_hold_for_huge_and_tiny_values() {
    let cases = [
        q(1, 3),
        q(-22, 7),
        Rational::from_integer(ten_pow(308) * 17),
        Rational::from_integer(-ten_pow(500)),
        Rational::new(BigInt::one(), ten_pow(320)),
        Rational::new(BigInt::from(-7), ten_pow(330)),
        Rational::new(BigInt::one(), ten_pow(400)),
        Rational::new(ten_pow(300) + 1, ten_pow(200) * 3),
        Rational::new(hundred_digits(), hundred_digits() + 1),
    ];
    for x in &cases {
        let e = enclose_f64(x);
        assert!(e.0 <= e.1 && rational_in(x, e), "{x}: {e:?}");
    }
    assert_eq!(enclose_f64(&cases[2]), (f64::MAX, f64::INFINITY));
    assert_eq!(enclose_f64(&cases[3]), (f64::NEG_INFINITY, f64::MIN));
    assert_eq!(enclose_f64(&cases[6]), (0.0, f64::from_bits(1)));
    let (lo, hi) = enclose_f64(&cases[4]);
    assert!(lo > 0.0 && hi <= lo.next_up().next_up());
}

#[test]
fn sqrtsum_enclosures_are_certified_and_tight() {
    let e20 = ten_pow(20);
    let a = ten_pow(30);
    let values = [
        sqrt_i(2),
        -sqrt_i(3) + SqrtSum::from_rational(q(1, 7)),
        sqrt(&int(&(ten_pow(40) + 1))) - SqrtSum::from(e20),
        sqrt(&int(&(&a * &a + 1))) - SqrtSum::from(a.clone()),
        sqrt(&int(&(&a * &a - 1))) - SqrtSum::from(a.clone()),
        sqrt(&int(&ten_pow(700))) + sqrt_i(2),
        sqrt(&Rational::new(BigInt::from(2), ten_pow(700))),
    ];
    for v in &values {
        let (lo, hi) = v.enclose_f64();
        assert!(lo <= hi && sqrtsum_in(v, (lo, hi)), "{v}: {lo} {hi}");
        if lo.is_finite() && hi.is_finite() && lo != 0.0 && hi != 0.0 {
            assert!(hi <= lo.next_up().next_up(), "{v}: {lo} {hi} not tight");
        }
        let x = v.to_f64_approx();
        assert!(lo <= x && x <= hi);
    }
    // √(10^60 + 1) − 10^30 ≈ 5·10^-31 despite the cancellation.
    let (lo, hi) = values[3].enclose_f64();
    assert!((lo - 5e-31).abs() < 1e-45 && (hi - 5e-31).abs() < 1e-45);
    let (lo, hi) = values[5].enclose_f64();
    assert!(lo >= f64::MAX.next_down() && hi == f64::INFINITY);
    assert_eq!(values[6].enclose_f64(), (0.0, f64::from_bits(1)));
    let x = sqrt_i(2).to_f64_approx();
    assert!((x - std::f64::consts::SQRT_2).abs() <= f64::EPSILON);
}

// ---------------------------------------------------------------------------------------
// Property tests against an independent reference
// ---------------------------------------------------------------------------------------

/// Bits of the reference bisection.
const REF_BITS: usize = 200;

/// Bounds `lo <= √x <= hi` with `hi - lo = 2^-200`, by bisection on the dyadic rationals
/// `m / 2^200` (integer comparisons `m² d <= p 4^200`; no isqrt, no floating point).
fn ref_sqrt_bounds(x: &Rational) -> (Rational, Rational) {
    let (p, d) = (x.numer(), x.denom());
    let target = p << (2 * REF_BITS);
    // Invariant: low² d <= target < high² d.
    let mut low = BigInt::zero();
    let mut high = BigInt::one() << REF_BITS;
    while &high * &high * d <= target {
        high <<= 1usize;
    }
    while &high - &low > BigInt::one() {
        let mid: BigInt = (&low + &high) >> 1usize;
        if &mid * &mid * d <= target {
            low = mid;
        } else {
            high = mid;
        }
    }
    let den = BigInt::one() << REF_BITS;
    (Rational::new(low, den.clone()), Rational::new(high, den))
}

/// A sum given as a list of `(coefficient, radicand)`.
#[derive(Clone, Debug)]
struct Spec(Vec<(Rational, Rational)>);

impl Spec {
    fn build(&self) -> SqrtSum {
        self.0
            .iter()
            .map(|(c, r)| SqrtSum::scaled_sqrt(c.clone(), r).expect("radicands are >= 0"))
            .sum()
    }

    /// A rational interval containing the value.
    fn reference(&self) -> (Rational, Rational) {
        let mut lo = Rational::zero();
        let mut hi = Rational::zero();
        for (c, r) in &self.0 {
            let (a, b) = ref_sqrt_bounds(r);
            if c.is_negative() {
                lo += c * &b;
                hi += c * &a;
            } else {
                lo += c * &a;
                hi += c * &b;
            }
        }
        (lo, hi)
    }
}

fn ref_sign((lo, hi): &(Rational, Rational)) -> Option<Sign> {
    if lo.is_positive() {
        Some(Sign::Positive)
    } else if hi.is_negative() {
        Some(Sign::Negative)
    } else {
        None
    }
}

/// The decimal rounding of every value in `(lo, hi)` when that is one number; formatted here,
/// independently of the library.
fn ref_decimal((lo, hi): &(Rational, Rational), digits: usize) -> Option<String> {
    let scale = Rational::from_integer(ten_pow(digits as u32));
    let half = q(1, 2);
    let a = lo * &scale + &half;
    let b = hi * &scale + &half;
    let k = a.floor();
    // Strictly inside (k - 1/2, k + 1/2) after scaling.
    if a == k || b.floor() != k {
        return None;
    }
    let k = k.to_integer();
    let negative = k.is_negative();
    let mut body = k.abs().to_string();
    if digits > 0 {
        while body.len() < digits + 1 {
            body = format!("0{body}");
        }
        let split = body.len() - digits;
        body = format!("{}.{}", &body[..split], &body[split..]);
    }
    Some(if negative { format!("-{body}") } else { body })
}

fn small_rational() -> impl Strategy<Value = Rational> {
    (-30i64..=30, 1i64..=12).prop_map(|(n, d)| q(n, d))
}

fn big_rational() -> impl Strategy<Value = Rational> {
    (any::<u128>(), 1u64..=u64::MAX, any::<bool>()).prop_map(|(n, d, neg)| {
        let n = BigInt::from(n);
        Rational::new(if neg { -n } else { n }, BigInt::from(d))
    })
}

fn radicand() -> impl Strategy<Value = Rational> {
    let pool = [
        q(2, 1),
        q(3, 1),
        q(5, 1),
        q(6, 1),
        q(8, 1),
        q(12, 1),
        q(18, 1),
        q(50, 1),
        q(1, 2),
        q(2, 9),
        q(4, 1),
        q(0, 1),
        q(27, 4),
        q(75, 49),
    ];
    prop_oneof![
        6 => proptest::sample::select(pool.to_vec()),
        1 => (1u128..=u128::MAX).prop_map(|n| Rational::from_integer(BigInt::from(n))),
        1 => (1u64..=u64::MAX, 1u64..=1_000_000).prop_map(|(n, d)| q_u(n, d)),
    ]
}

fn q_u(n: u64, d: u64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

fn coefficient() -> impl Strategy<Value = Rational> {
    prop_oneof![8 => small_rational(), 1 => big_rational()]
}

fn spec() -> impl Strategy<Value = Spec> {
    proptest::collection::vec((coefficient(), radicand()), 0..6).prop_map(Spec)
}

/// `√((a² + δ) / m²) − a / m`, whose sign is the sign of `δ`.
fn near_square() -> impl Strategy<Value = (SqrtSum, Sign)> {
    (2u128..=u128::MAX, -3i64..=3, 1u64..=1000).prop_map(|(a, delta, m)| {
        let a = BigInt::from(a);
        let m = BigInt::from(m);
        let rad = Rational::new(&a * &a + delta, &m * &m);
        let v = sqrt(&rad) - SqrtSum::from_rational(Rational::new(a, m));
        (v, Sign::of(delta))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn sign_agrees_with_reference(s in spec()) {
        let v = s.build();
        let reference = s.reference();
        if let Some(expected) = ref_sign(&reference) {
            prop_assert_eq!(v.sign(), expected, "{}", v);
        }
        // Decisive or not, the exact value lies inside the reference interval.
        prop_assert_ne!(v.cmp_rational(&reference.0), Ordering::Less, "{}", v);
        prop_assert_ne!(v.cmp_rational(&reference.1), Ordering::Greater, "{}", v);
        prop_assert!(sqrtsum_in(&v, v.enclose_f64()));
    }

    #[test]
    fn rewritten_sums_are_exactly_equal(s in spec(), ks in proptest::collection::vec(1i64..=100, 6)) {
        // Rewrite each c √r as (c/k) √(r k²) and add the terms in reverse order.
        let x = s.build();
        let rewritten = Spec(
            s.0.iter()
                .zip(&ks)
                .map(|((c, r), &k)| (c / q(k, 1), r * q(k * k, 1)))
                .rev()
                .collect(),
        );
        let y = rewritten.build();
        let d = &x - &y;
        prop_assert!(d.is_zero(), "{} vs {}", x, y);
        prop_assert_eq!(d.sign(), Sign::Zero);
        prop_assert_eq!(&x, &y);
        prop_assert_eq!(x.to_string(), y.to_string());
        prop_assert_eq!(x.cmp(&y), Ordering::Equal);
        prop_assert!((&x - &x).is_zero());
    }

    #[test]
    fn near_squares_have_the_sign_of_delta((v, expected) in near_square()) {
        prop_assert_eq!(v.sign(), expected, "{}", v);
        prop_assert_eq!(v.is_zero(), expected == Sign::Zero);
    }

    #[test]
    fn ring_laws(a in spec(), b in spec(), c in spec()) {
        let (a, b, c) = (a.build(), b.build(), c.build());
        prop_assert_eq!(&(&a + &b) - &b, a.clone());
        prop_assert!(((&a + &b) - &b - &a).is_zero());
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &(&b + &c), &a * &b + &a * &c);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!((&a * &b).sign(), a.sign().mul(b.sign()));
        prop_assert_eq!((-&a).sign(), a.sign().negate());
        prop_assert_eq!(a.cmp(&b), (&a - &b).sign().to_ordering());
    }

    #[test]
    fn decimals_agree_with_reference(s in spec(), digits in 0usize..40) {
        let v = s.build();
        let got = v.to_decimal(digits);
        if let Some(expected) = ref_decimal(&s.reference(), digits) {
            prop_assert_eq!(&got, &expected, "{}", v);
        }
        if let Some(r) = v.as_rational() {
            prop_assert_eq!(got, rational_to_decimal(&r, digits));
        }
    }

    #[test]
    fn rational_decimals_agree_with_reference(n in any::<i64>(), d in 1i64..=10_000, digits in 0usize..8) {
        let x = q(n, d);
        let got = rational_to_decimal(&x, digits);
        // Exact reference: round-half-even of n 10^digits / d by hand.
        let num = BigInt::from(n) * ten_pow(digits as u32);
        let (f, r) = num.div_mod_floor(&BigInt::from(d));
        let twice: BigInt = r * 2;
        let k = match twice.cmp(&BigInt::from(d)) {
            Ordering::Less => f,
            Ordering::Greater => f + 1,
            Ordering::Equal => if f.is_even() { f } else { f + 1 },
        };
        let expected = ref_decimal(&(int(&k) / int(&ten_pow(digits as u32)), int(&k) / int(&ten_pow(digits as u32))), digits);
        prop_assert_eq!(Some(got), expected);
    }

    #[test]
    fn rational_enclosures_contain_the_value(x in big_rational(), shift in -1200i64..1200) {
        let x = if shift >= 0 {
            x * int(&(BigInt::one() << (shift as usize)))
        } else {
            x / int(&(BigInt::one() << ((-shift) as usize)))
        };
        let e = enclose_f64(&x);
        prop_assert!(e.0 <= e.1 && rational_in(&x, e));
        if e.0.is_finite() && e.1.is_finite() && e.0 != 0.0 && e.1 != 0.0 {
            prop_assert!(e.1 <= e.0.next_up().next_up());
        }
    }
}

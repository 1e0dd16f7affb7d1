//! Unit tests of `exact::rational`, in their own file so the module holds only library code.

use super::*;
use num_traits::Pow;

fn r(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

fn contains(q: &Rational, (lo, hi): (f64, f64)) -> bool {
    let below = match from_f64_exact(lo) {
        Some(l) => l <= *q,
        None => lo == f64::NEG_INFINITY,
    };
    let above = match from_f64_exact(hi) {
        Some(h) => *q <= h,
        None => hi == f64::INFINITY,
    };
    below && above && lo <= hi
}

/// The fast enclosure contains the value exactly and is at most eight ulps wide, on
/// operands of 1 to 300 bits (limb edges, exact and truncated tops, both signs), and
/// agrees with the exact one's containment near the exponent cut-offs.
#[test]
fn fast_enclosure_contains_the_value_and_is_tight() {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut word = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let big = |bits: u64, word: &mut dyn FnMut() -> u64| -> BigInt {
        let mut v = BigInt::zero();
        for _ in 0..bits.div_ceil(64) {
            v = (v << 64) + BigInt::from(word());
        }
        let v = v >> (bits.div_ceil(64) * 64 - bits);
        v | (BigInt::one() << (bits - 1)) // exactly `bits` bits
    };
    let sizes = [
        1u64, 2, 52, 53, 54, 63, 64, 65, 116, 117, 118, 127, 128, 129, 200, 300,
    ];
    for &bn in &sizes {
        for &bd in &sizes {
            for k in 0..6 {
                let mut n = big(bn, &mut word);
                let d = big(bd, &mut word);
                if k == 1 {
                    // Trailing zeros: the top bits are the whole value.
                    n = (n >> 40u32) << 40u32;
                    if n.is_zero() {
                        n = BigInt::one() << 40u32;
                    }
                }
                if k % 2 == 0 {
                    n = -n;
                }
                let q = Rational::new(n, d);
                let (lo, hi) = enclose_f64_fast(&q);
                assert!(contains(&q, (lo, hi)), "{q} not in [{lo}, {hi}]");
                let mut w = lo;
                for _ in 0..8 {
                    w = w.next_up();
                }
                assert!(hi <= w, "{q}: [{lo}, {hi}] wider than 8 ulps");
            }
        }
    }
    for q in [
        Rational::new(BigInt::one() << 1100u32, BigInt::from(3)),
        Rational::new(BigInt::from(3), BigInt::one() << 1100u32),
        Rational::new(BigInt::from(-7), BigInt::one() << 1070u32),
        r(0, 1),
        r(-5, 1),
    ] {
        let e = enclose_f64_fast(&q);
        assert!(contains(&q, e), "{q}: {e:?}");
    }
}

/// Lehmer against num-bigint's binary gcd, on products with a known common factor, Fibonacci
/// neighbours (the worst case: all quotients 1), powers of two and equal operands.
#[test]
fn lehmer_gcd_agrees_with_the_binary_gcd() {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut word = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let mut big = |words: usize| {
        let digits: Vec<u32> = (0..2 * words).map(|_| word() as u32).collect();
        BigUint::new(digits)
    };
    for round in 0..200 {
        let g = big(1 + round % 5);
        let a = &g * big(1 + round % 23);
        let b = &g * big(1 + round % 17);
        assert_eq!(lehmer_gcd(a.clone(), b.clone()), a.gcd(&b), "round {round}");
        assert_eq!(lehmer_gcd(a.clone(), a.clone()), a);
        assert_eq!(lehmer_gcd(a.clone(), BigUint::zero()), a);
        let two: BigUint = BigUint::one() << (round * 7);
        assert_eq!(
            lehmer_gcd(a.clone() << 5u32, two.clone()),
            (a << 5u32).gcd(&two)
        );
    }
    let (mut f0, mut f1) = (BigUint::one(), BigUint::one());
    for _ in 0..3000 {
        (f0, f1) = (f1.clone(), f0 + f1);
    }
    assert!(lehmer_gcd(f1.clone(), f0.clone()).is_one());
    assert_eq!(lehmer_gcd(&f1 * 12u32, &f0 * 18u32), BigUint::from(6u32));
}

#[test]
fn enclosures_are_tight_and_correct() {
    let big = BigInt::from(10).pow(400u32);
    let cases = [
        r(1, 3),
        r(-2, 3),
        r(1, 1),
        r(0, 1),
        r(7, 8),
        r(i64::MAX, 3),
        r(-i64::MAX, 7),
        Rational::from_integer(big.clone()),
        Rational::new(BigInt::one(), big.clone()),
        Rational::new(-BigInt::one(), big.clone()),
        Rational::new(BigInt::from(3), BigInt::from(10).pow(320u32)),
        Rational::new(BigInt::from(10).pow(30u32) + 1, BigInt::from(10).pow(29u32)),
    ];
    for q in &cases {
        let e = enclose_f64(q);
        assert!(contains(q, e), "{q} not in {e:?}");
        if e.0.is_finite() && e.1.is_finite() && e.0 != 0.0 && e.1 != 0.0 {
            assert!(e.1 <= e.0.next_up().next_up(), "{q}: {e:?} too wide");
        }
    }
    assert_eq!(
        enclose_f64(&Rational::from_integer(big.clone())),
        (f64::MAX, f64::INFINITY)
    );
    assert_eq!(
        enclose_f64(&Rational::new(BigInt::one(), big.clone())),
        (0.0, f64::from_bits(1))
    );
    assert_eq!(
        enclose_f64(&Rational::new(-BigInt::one(), big)),
        (-f64::from_bits(1), -0.0)
    );
    assert_eq!(enclose_f64(&r(7, 8)), (0.875, 0.875));
}

#[test]
fn general_path_matches_fast_path() {
    // Scale n/d by 2^70 top and bottom to force the big-integer path.
    for (n, d) in [(1, 3), (2, 3), (10, 7), (-5, 9), (1, 1 << 20), (12345, 678)] {
        let fast = enclose_f64(&r(n, d));
        let sh = BigInt::one() << 70usize;
        let slow = enclose_parts(&(BigInt::from(n) * &sh + 0), &(BigInt::from(d) * &sh));
        assert!(
            slow.0 >= fast.0 && slow.1 <= fast.1,
            "{n}/{d}: {slow:?} vs {fast:?}"
        );
        assert!(contains(&r(n, d), slow));
    }
}

#[test]
fn nearest_is_correctly_rounded() {
    assert_eq!(to_f64_approx(&r(1, 3)), 1.0 / 3.0);
    assert_eq!(to_f64_approx(&r(-2, 7)), -2.0 / 7.0);
    // 2^53 + 1 is a tie between 2^53 and 2^53 + 2: even significand wins.
    let t = Rational::from_integer(BigInt::from((1u64 << 53) + 1));
    assert_eq!(to_f64_approx(&t), 9007199254740992.0);
    let t = Rational::from_integer(BigInt::from((1u64 << 53) + 3));
    assert_eq!(to_f64_approx(&t), 9007199254740996.0);
    let huge = Rational::from_integer(BigInt::from(10).pow(309u32));
    assert_eq!(to_f64_approx(&huge), f64::INFINITY);
    // Half the smallest subnormal is a tie to zero; slightly more rounds up.
    let half_min = Rational::new(BigInt::one(), BigInt::one() << 1075usize);
    assert_eq!(to_f64_approx(&half_min), 0.0);
    let more = half_min.clone() + Rational::new(BigInt::one(), BigInt::one() << 1100usize);
    assert_eq!(to_f64_approx(&more), f64::from_bits(1));
}

#[test]
fn exact_doubles_round_trip() {
    for x in [
        0.0,
        1.0,
        -2.5,
        0.1,
        f64::MAX,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
        -f64::from_bits(12345),
        1e300,
        123456789.125,
    ] {
        let q = from_f64_exact(x).unwrap();
        assert_eq!(is_exact_f64(&q), Some(x));
        assert_eq!(enclose_f64(&q), (x, x));
    }
    assert_eq!(is_exact_f64(&r(1, 3)), None);
    assert_eq!(is_exact_f64(&r(1, 10)), None);
    let big = Rational::from_integer((BigInt::one() << 53usize) + 1);
    assert_eq!(is_exact_f64(&big), None);
    let too_big = Rational::from_integer(BigInt::one() << 1024usize);
    assert_eq!(is_exact_f64(&too_big), None);
    let too_small = Rational::new(BigInt::one(), BigInt::one() << 1075usize);
    assert_eq!(is_exact_f64(&too_small), None);
    assert_eq!(from_f64_exact(f64::NAN), None);
    assert_eq!(from_f64_exact(f64::INFINITY), None);
}

#[test]
fn from_f64_exact_is_reduced_and_agrees_with_num_rational() {
    // Random bit patterns (normal, subnormal, integral, signed): the gcd-free reduction
    // must give num-rational's reduced value exactly (Eq on Ratio compares reduced forms,
    // so compare numerator and denominator too).
    let mut s = 0x1234_5678_9abc_def0u64;
    for i in 0..20000 {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let x = match i % 4 {
            0 => f64::from_bits(s),
            1 => f64::from_bits(s >> 12), // subnormal or tiny
            2 => ((s >> 20) as f64) * if s & 1 == 0 { 1.0 } else { -1.0 },
            _ => (s >> 11) as f64 / (1u64 << (s % 60)) as f64,
        };
        if !x.is_finite() {
            continue;
        }
        let q = from_f64_exact(x).unwrap();
        let want = Rational::from_float(x).unwrap();
        assert_eq!(
            (q.numer(), q.denom()),
            (want.numer(), want.denom()),
            "{x:e}"
        );
    }
}

#[test]
fn integer_square_roots() {
    assert_eq!(isqrt_exact(&BigInt::from(0)), Some(BigInt::from(0)));
    assert_eq!(isqrt_exact(&BigInt::from(49)), Some(BigInt::from(7)));
    assert_eq!(isqrt_exact(&BigInt::from(50)), None);
    assert_eq!(isqrt_exact(&BigInt::from(-4)), None);
    let a: BigInt = BigInt::from(10).pow(60u32) + 7;
    assert_eq!(isqrt_exact(&(&a * &a)), Some(a.clone()));
    assert_eq!(isqrt_exact(&(&a * &a + 1)), None);
    for n in 0u32..2000 {
        let is_sq = (n as f64).sqrt().floor().powi(2) == n as f64;
        assert_eq!(isqrt_exact(&BigInt::from(n)).is_some(), is_sq, "{n}");
    }
}

#[test]
fn text_round_trips() {
    assert_eq!(format_rational(&r(6, -4)), "-3/2");
    assert_eq!(format_rational(&r(8, 4)), "2");
    assert_eq!(format_rational(&r(0, 5)), "0");
    assert_eq!(
        format_rational(&Rational::new_raw(BigInt::from(4), BigInt::from(-6))),
        "-2/3"
    );
    for s in ["0", "-7", "3/2", "-123456789012345678901234567891/1024"] {
        assert_eq!(format_rational(&parse_rational(s).unwrap()), s);
    }
    assert_eq!(parse_rational(" 4/6 "), Some(r(2, 3)));
    assert_eq!(parse_rational("+5"), Some(r(5, 1)));
    for bad in [
        "", "-", "1/0", "1/", "/2", "1_000", "1/-2", "1.5", "a", "1/2/3", "--1",
    ] {
        assert_eq!(parse_rational(bad), None, "{bad:?}");
    }
}

/// Henrici's addition against num-rational on denominators built from shared small primes
/// and large cofactors, where both of its gcds are non-trivial (d1 > 1, and d2 > 1 when
/// t shares a factor with d1), and on sums that cancel to zero or to an integer.
#[test]
fn henrici_addition_matches_num_rational() {
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let big: BigInt = BigInt::from(10).pow(25u32) + 13;
    let part = |next: &mut dyn FnMut() -> u64| {
        let mut d = BigInt::one();
        for p in [2u32, 3, 5, 7] {
            d *= BigInt::from(p).pow((next() % 4) as u32);
        }
        if next().is_multiple_of(2) {
            d *= &big;
        }
        let n = BigInt::from(next() % 1000) - 500;
        let n = if next().is_multiple_of(3) {
            n * &big
        } else {
            n
        };
        Rational::new(n, d)
    };
    for _ in 0..3000 {
        let a = part(&mut next);
        let b = part(&mut next);
        let s = add(&a, &b);
        assert_eq!(s, &a + &b, "{a} + {b}");
        assert!(s.denom().is_positive() && s.numer().gcd(s.denom()).is_one());
        assert!(add(&a, &-&a).is_zero());
        assert_eq!(sub(&a, &b), &a - &b);
    }
}

#[test]
fn fast_arithmetic_matches_num_rational() {
    let big: BigInt = BigInt::from(10).pow(30u32) * 6;
    let vals = [
        r(0, 1),
        r(1, 1),
        r(-3, 4),
        r(6, 35),
        r(-35, 6),
        r(i64::MAX, 2),
        Rational::new(big.clone(), BigInt::from(7)),
        Rational::new(BigInt::from(14), big.clone() + 1),
        Rational::new(-big.clone(), big.clone() * 5 + 3),
    ];
    for a in &vals {
        for b in &vals {
            assert_eq!(mul(a, b), a * b, "{a} * {b}");
            assert_eq!(add(a, b), a + b, "{a} + {b}");
            let m = mul(a, b);
            assert!(m.denom().is_positive() && m.numer().gcd(m.denom()).is_one());
            let s = add(a, b);
            assert!(s.denom().is_positive() && s.numer().gcd(s.denom()).is_one());
        }
        for k in [BigInt::from(0), BigInt::from(-6), big.clone()] {
            assert_eq!(mul_int(a, &k), a * Rational::from_integer(k.clone()));
        }
    }
    for (x, y) in [
        (0u64, 5u64),
        (12, 18),
        (u64::MAX, 3),
        (1 << 40, 1 << 20),
        (17, 0),
    ] {
        assert_eq!(gcd_u64(x, y), x.gcd(&y));
    }
    let a: BigInt = BigInt::from(10).pow(40u32) * 12;
    assert_eq!(gcd(&a, &BigInt::from(-18)), BigInt::from(6));
    assert_eq!(gcd(&BigInt::from(18), &a), BigInt::from(6));
    assert_eq!(
        gcd(&a, &(BigInt::from(10).pow(41u32) * 9)),
        a.gcd(&(BigInt::from(10).pow(41u32) * 9))
    );
    assert_eq!(reduced(BigInt::from(4), BigInt::from(-6)), r(-2, 3));
}

#[test]
fn small_modulus() {
    let n = BigUint::from(10u32).pow(40u32) + 12345u32;
    for m in [1u64, 7, 1 << 40, u64::MAX, 614889782588491410] {
        assert_eq!(BigUint::from(mod_u64(&n, m)), &n % m);
    }
    assert_eq!(mod_u64(&n, 0), 0);
}

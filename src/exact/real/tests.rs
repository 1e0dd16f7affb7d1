//! Unit tests of `exact::real`, in their own file so the module holds only library code.

use super::bound::Ub;
use super::program::{ceil_shr, div_interval, square_interval, Op};
use super::*;
use num_bigint::BigUint;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

fn int(n: i64) -> Real {
    Real::from_integer(n)
}

fn sqrt(n: i64) -> Real {
    int(n).sqrt().unwrap()
}

fn settled_by(x: &Real) -> Settled {
    x.decide_in_scope().1
}

/// A leaf's cached enclosure (the filters' fast conversion, `proofs/double-filters.md`)
/// holds its value, also for operands of hundreds of bits whose quotient needs rounding,
/// and `Real::enclose_f64` still gives a leaf the exact two-ulp rounding.
#[test]
fn leaf_enclosures_hold_their_values() {
    let mut rng = crate::testing::gen::Rng(0x1eaf);
    let mut next = || rng.next_u64() >> 11;
    for round in 0..2000 {
        let big = |k: u64, next: &mut dyn FnMut() -> u64| {
            (0..k).fold(BigInt::from(1 + next() % 1000), |acc, _| {
                acc * BigInt::from(1u64 << 40) + BigInt::from(next())
            })
        };
        let (kn, kd) = (next() % 8, next() % 8);
        let n = big(kn, &mut next) * if round % 2 == 0 { 1 } else { -1 };
        let d = big(kd, &mut next);
        let v = Rational::new(n, d);
        let x = Real::from_rational(v.clone());
        let (lo, hi) = x.enclose_cached_f64();
        let exact = |f: f64| rational::from_f64_exact(f).unwrap();
        assert!(exact(lo) <= v && v <= exact(hi), "round {round}: {lo} {hi}");
        assert_eq!(x.enclose_f64(), rational::enclose_f64(&v), "round {round}");
    }
}

#[test]
fn reals_can_cross_threads() {
    fn check<T: Send + Sync>() {}
    check::<Real>();
}

#[test]
fn shifts_of_negative_bigints_floor() {
    // The interval code relies on `>>` flooring (num-bigint's documented behaviour).
    assert_eq!(BigInt::from(-5) >> 1usize, BigInt::from(-3));
    assert_eq!(BigInt::from(5) >> 1usize, BigInt::from(2));
    assert_eq!(ceil_shr(BigInt::from(-5), 1), BigInt::from(-2));
    assert_eq!(ceil_shr(BigInt::from(5), 1), BigInt::from(3));
    assert_eq!(ceil_shr(BigInt::from(4), 1), BigInt::from(2));
}

#[test]
fn interval_products_match_the_four_corners() {
    let vals = [-7i64, -3, -1, 0, 2, 5];
    let mut checked = 0;
    for &al in &vals {
        for &ah in vals.iter().filter(|&&h| h >= al) {
            for &bl in &vals {
                for &bh in vals.iter().filter(|&&h| h >= bl) {
                    let a = (BigInt::from(al), BigInt::from(ah));
                    let b = (BigInt::from(bl), BigInt::from(bh));
                    let c = [al * bl, al * bh, ah * bl, ah * bh];
                    let want = (*c.iter().min().unwrap(), *c.iter().max().unwrap());
                    let got = mul_interval(&a, &b, 0);
                    assert_eq!(got, (BigInt::from(want.0), BigInt::from(want.1)));
                    if (al, ah) == (bl, bh) {
                        let s = square_interval(&a, 0);
                        let sq_lo = if al <= 0 && ah >= 0 {
                            0
                        } else {
                            (al * al).min(ah * ah)
                        };
                        assert_eq!(s, (BigInt::from(sq_lo), BigInt::from(want.1)));
                    }
                    if bl > 0 || bh < 0 {
                        // Quotients at p = 0 against exact rational corners.
                        let got = div_interval(&a, &b, 0).unwrap();
                        let corners = [q(al, bl), q(al, bh), q(ah, bl), q(ah, bh)];
                        let lo = corners.iter().min().unwrap().floor().to_integer();
                        let hi = corners.iter().max().unwrap().ceil().to_integer();
                        assert_eq!(got, (lo, hi), "[{al},{ah}]/[{bl},{bh}]");
                    } else {
                        assert!(div_interval(&a, &b, 0).is_none());
                    }
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 200);
}

#[test]
fn upper_bounds_round_up() {
    let big = BigUint::from(10u32).pow(50) + 1u32;
    let b = Ub::from_biguint(&big);
    let bound = BigUint::from(b.m) << b.e as usize;
    assert!(bound >= big && bound - &big < BigUint::from(10u32).pow(50) >> 60usize);
    let huge = BigUint::one() << 500usize;
    assert_eq!(Ub::from_biguint(&huge).log2_ceil(), 500);
    assert_eq!(Ub::from_biguint(&(&huge + 1u32)).log2_ceil(), 501);
    assert_eq!(Ub::from_biguint(&(huge.clone() - 1u32)).log2_ceil(), 500);
    assert_eq!(Ub::ONE.log2_ceil(), 0);
    assert_eq!(Ub::round_up(5, 0).log2_ceil(), 3);
    assert_eq!(Ub::round_up(9, 0).sqrt(), Ub::round_up(3, 0));
    let two = Ub::round_up(2, 0).sqrt();
    // √2 rounded up to 64 bits: above √2, below √2 + 2^-62.
    let x = b_to_f64(two);
    assert!(x >= 2f64.sqrt() && x < 2f64.sqrt() + 1e-15);
    let s = Ub::round_up(u128::MAX, 0).add(Ub::round_up(1, 0));
    assert_eq!(s.log2_ceil(), 129);
    let t = Ub::round_up(3, 0).add(Ub::round_up(1, -200));
    assert!(t.at_least(Ub::round_up(3, 0)) && t != Ub::round_up(3, 0));
    assert_eq!(
        Ub::round_up(6, 0).mul(Ub::round_up(7, 0)),
        Ub::round_up(42, 0)
    );
}

fn b_to_f64(b: Ub) -> f64 {
    b.m as f64 * 2f64.powi(b.e as i32)
}

#[test]
fn the_filter_decides_plain_signs_without_big_integers() {
    let x = sqrt(2).add(&sqrt(3)).sub(&int(3));
    assert_eq!(settled_by(&x), Settled::Filter);
    assert_eq!(x.sign(), Sign::Positive);
    let (lo, hi) = x.0.enc;
    let v = 2f64.sqrt() + 3f64.sqrt() - 3.0;
    assert!(lo <= v && v <= hi && hi - lo < 1e-14);
}

#[test]
fn exact_evaluation_finds_symbolic_zeros() {
    let x = sqrt(2).mul(&sqrt(3)).sub(&sqrt(6));
    assert_eq!(x.decide_in_scope(), (Sign::Zero, Settled::SymbolicZero));
    let y = sqrt(8).sub(&sqrt(2).mul(&int(2)));
    assert_eq!(y.decide_in_scope(), (Sign::Zero, Settled::SymbolicZero));
}

#[test]
fn nested_roots_need_the_separation_bound() {
    let two = sqrt(2);
    let x = int(3)
        .add(&two.mul(&int(2)))
        .sqrt()
        .unwrap()
        .sub(&int(1))
        .sub(&two);
    assert!(!x.0.sqrt_sum_form);
    assert_eq!(x.decide_in_scope(), (Sign::Zero, Settled::SeparationBound));
    let program = Program::new(&x.0);
    assert_eq!(program.sqrt_count, 2);
    let k = program.bound_bits();
    assert!(k > 0 && k < 200, "k = {k}");
}

#[test]
fn structurally_equal_nodes_are_merged() {
    // √2 built twice counts once in the degree bound.
    let x = sqrt(2).add(&sqrt(2)).sub(&sqrt(8));
    assert_eq!(Program::new(&x.0).sqrt_count, 2);
    let a = sqrt(5).add(&int(1));
    let b = sqrt(5).add(&int(1));
    let d = a.sub(&b);
    let program = Program::new(&d.0);
    assert_eq!(program.ins[program.root].op, Op::Zero);
    assert_eq!(program.sqrt_count, 1);
}

#[test]
fn capped_signs_refuse_instead_of_guessing() {
    // √(c² + 2 + 2c√2) − c − √2 = 0 with c = 10^30: the bound is a few hundred bits.
    let two = sqrt(2);
    let c = Real::from(BigInt::from(10).pow(30));
    let arg = c.mul(&c).add(&int(2)).add(&int(2).mul(&c).mul(&two));
    let x = arg.sqrt().unwrap().sub(&c).sub(&two);
    let e = x.try_sign_within(64).unwrap_err();
    assert_eq!(e.limit_bits, 64);
    assert!(e.bound_bits > 128, "{e:?}");
    assert_eq!(x.try_sign_within(100_000), Ok(Sign::Zero));
    // Once decided the cached sign is returned whatever the cap.
    assert_eq!(x.try_sign_within(1), Ok(Sign::Zero));
    // A non-zero value decided by refinement within the cap.
    let tiny = sqrt(2).sub(&Real::from_rational(Rational::new(
        "14142135623730950488016887242097".parse().unwrap(),
        BigInt::from(10).pow(31),
    )));
    assert_eq!(tiny.try_sign_within(256), Ok(Sign::Negative));
}

#[test]
fn deep_chains_do_not_overflow_the_stack() {
    let r = sqrt(2);
    let mut x = Real::zero();
    for _ in 0..200_000 {
        x = x.add(&r);
    }
    assert_eq!(x.sign(), Sign::Positive);
    assert!(x.display_prefix(30).ends_with('…'));
    let mut y = x.clone();
    for _ in 0..200_000 {
        y = y.sub(&r);
    }
    // 200000 √2 − 200000 √2: one radical, exact evaluation.
    assert_eq!(y.decide_in_scope(), (Sign::Zero, Settled::SymbolicZero));
    drop(x);
    drop(y);
}

#[test]
fn display_uses_parentheses_only_where_needed() {
    let a = sqrt(2);
    let b = sqrt(3);
    let cases: Vec<(Real, &str)> = vec![
        (a.add(&b).mul(&int(2)), "(sqrt(2) + sqrt(3))*2"),
        (a.sub(&b.add(&int(1))), "sqrt(2) - (sqrt(3) + 1)"),
        (a.add(&b.sub(&int(1))), "sqrt(2) + sqrt(3) - 1"),
        (a.div(&b.mul(&a)).unwrap(), "sqrt(2)/(sqrt(3)*sqrt(2))"),
        (a.mul(&Real::from_rational(q(1, 3))), "sqrt(2)*1/3"),
        (
            a.div(&Real::from_rational(q(1, 3))).unwrap(),
            "sqrt(2)/(1/3)",
        ),
        (a.add(&int(-3)), "sqrt(2) - 3"),
        (a.sub(&Real::from_rational(q(-3, 4))), "sqrt(2) + 3/4"),
        (a.neg(), "-sqrt(2)"),
        (a.add(&b).neg(), "-(sqrt(2) + sqrt(3))"),
        (b.add(&a.neg()), "sqrt(3) - sqrt(2)"),
        (b.sub(&a.neg()), "sqrt(3) - (-sqrt(2))"),
        (b.mul(&a.neg()), "sqrt(3)*(-sqrt(2))"),
        (a.neg().mul(&b), "-sqrt(2)*sqrt(3)"),
        (a.add(&a.neg().mul(&b)), "sqrt(2) + (-sqrt(2)*sqrt(3))"),
        (int(5).add(&a).sqrt().unwrap(), "sqrt(5 + sqrt(2))"),
    ];
    for (x, want) in cases {
        assert_eq!(x.to_string(), want);
    }
    let s = SqrtSum::from_rational(q(3, 2)) + SqrtSum::sqrt(&q(12, 1)).unwrap()
        - SqrtSum::sqrt(&q(7, 1)).unwrap().mul_rational(&q(1, 5));
    assert_eq!(Real::from_sqrt_sum(&s).to_string(), s.to_string());
}

#[test]
fn negative_radicands_quote_the_argument() {
    let x = sqrt(2).sub(&int(2));
    match x.sqrt() {
        Err(ExactError::NegativeRadicand(s)) => assert_eq!(s, "sqrt(2) - 2"),
        other => panic!("{other:?}"),
    }
}

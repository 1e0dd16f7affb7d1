//! Correctly rounded decimal output (ties to even), decided exactly.
//!
//! Format: an optional `-`, the integer part, and for `digits > 0` a `.` followed by exactly
//! `digits` digits. A value that rounds to zero prints without a minus sign (`0.000`, `0`).
//! [`crate::exact::SqrtSum::to_decimal`] shares [`format_scaled`] and
//! [`round_by_comparison`].

use std::cmp::Ordering;

use super::Rational;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// `q` rounded to `digits` digits after the decimal point, ties to even.
pub fn rational_to_decimal(q: &Rational, digits: usize) -> String {
    let scaled = q.numer() * pow10(digits);
    format_scaled(&round_half_even(&scaled, q.denom()), digits)
}

/// `10^digits`.
pub(crate) fn pow10(digits: usize) -> BigInt {
    num_traits::pow(BigInt::from(10u32), digits)
}

/// `n / d` rounded to an integer, ties to even (`d != 0`; a zero `d`, which a normalised
/// rational never has, yields 0).
fn round_half_even(n: &BigInt, d: &BigInt) -> BigInt {
    if d.is_zero() {
        return BigInt::zero();
    }
    let (n, d) = if d.is_negative() {
        (-n, -d)
    } else {
        (n.clone(), d.clone())
    };
    // floor and remainder in [0, d).
    let (f, r) = n.div_mod_floor(&d);
    match (r << 1usize).cmp(&d) {
        Ordering::Less => f,
        Ordering::Greater => f + 1,
        Ordering::Equal if f.is_even() => f,
        Ordering::Equal => f + 1,
    }
}

/// Print the integer `n` as `n / 10^digits`.
///
/// Because the rounding has already happened on the integer, a zero result has no sign.
pub(crate) fn format_scaled(n: &BigInt, digits: usize) -> String {
    let mut s = n.magnitude().to_string();
    if digits > 0 {
        if s.len() <= digits {
            let pad = digits + 1 - s.len();
            s.insert_str(0, &"0".repeat(pad));
        }
        s.insert(s.len() - digits, '.');
    }
    if n.is_negative() {
        s.insert(0, '-');
    }
    s
}

/// Round a value `v` to `digits` decimals given only exact comparisons with rationals.
///
/// `candidate` is an estimate of `round(v 10^digits)`; `cmp(b)` must return the exact
/// ordering of `v` against the rational `b`. The candidate is accepted once `v` lies between
/// the rounding boundaries `(N ± 1/2) / 10^digits`; a value exactly on a boundary is a tie and
/// goes to the even neighbour. Each step moves monotonically towards the answer, so a
/// candidate that is off by `k` costs `k` extra steps.
pub(crate) fn round_by_comparison<F>(digits: usize, candidate: BigInt, mut cmp: F) -> String
where
    F: FnMut(&Rational) -> Ordering,
{
    let two_scale = pow10(digits) << 1usize;
    let mut n = candidate;
    let one = BigInt::one();
    let result = loop {
        let twice: BigInt = &n << 1usize;
        // (2n - 1) / (2 10^d) and (2n + 1) / (2 10^d); the denominator is non-zero.
        let lower = Rational::new(&twice - &one, two_scale.clone());
        match cmp(&lower) {
            Ordering::Less => {
                n -= &one;
                continue;
            }
            Ordering::Equal => {
                // Tie between n - 1 and n.
                break if n.is_even() { n } else { n - one };
            }
            Ordering::Greater => {}
        }
        let upper = Rational::new(twice + &one, two_scale.clone());
        match cmp(&upper) {
            Ordering::Greater => {
                n += &one;
                continue;
            }
            Ordering::Equal => {
                // Tie between n and n + 1.
                break if n.is_even() { n } else { n + one };
            }
            Ordering::Less => break n,
        }
    };
    format_scaled(&result, digits)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(BigInt::from(n), BigInt::from(d))
    }

    #[test]
    fn ties_go_to_even() {
        assert_eq!(rational_to_decimal(&r(1, 8), 2), "0.12");
        assert_eq!(rational_to_decimal(&r(3, 8), 2), "0.38");
        assert_eq!(rational_to_decimal(&r(5, 2), 0), "2");
        assert_eq!(rational_to_decimal(&r(7, 2), 0), "4");
        assert_eq!(rational_to_decimal(&r(-5, 2), 0), "-2");
        assert_eq!(rational_to_decimal(&r(-1, 2), 0), "0");
        assert_eq!(rational_to_decimal(&r(-3, 2), 0), "-2");
        assert_eq!(rational_to_decimal(&r(-1, 8), 2), "-0.12");
    }

    #[test]
    fn zero_has_no_sign_and_padding_is_right() {
        assert_eq!(rational_to_decimal(&r(-1, 10000), 3), "0.000");
        assert_eq!(rational_to_decimal(&r(-6, 10000), 3), "-0.001");
        assert_eq!(rational_to_decimal(&r(0, 1), 3), "0.000");
        assert_eq!(rational_to_decimal(&r(0, 1), 0), "0");
        assert_eq!(rational_to_decimal(&r(1, 3), 5), "0.33333");
        assert_eq!(rational_to_decimal(&r(-2, 3), 5), "-0.66667");
        assert_eq!(rational_to_decimal(&r(12345, 1), 2), "12345.00");
        assert_eq!(rational_to_decimal(&r(-999, 1000), 2), "-1.00");
        assert_eq!(rational_to_decimal(&r(7, 100), 2), "0.07");
    }

    #[test]
    fn comparison_rounding_agrees_with_direct_rounding() {
        for num in -60i64..=60 {
            for den in [1i64, 2, 3, 4, 8, 16, 40, 7] {
                let q = r(num, den);
                for digits in 0..4 {
                    let direct = rational_to_decimal(&q, digits);
                    for offset in -3i64..=3 {
                        let scaled = round_half_even(&(q.numer() * pow10(digits)), q.denom());
                        let cand = scaled + offset;
                        let via = round_by_comparison(digits, cand, |b| q.cmp(b));
                        assert_eq!(via, direct, "{q} at {digits} from offset {offset}");
                    }
                }
            }
        }
    }
}

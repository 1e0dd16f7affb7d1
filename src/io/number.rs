//! Exact numbers from their text (SPEC section 1): integers, decimals with an optional
//! exponent, and fractions `p/q`, never read through f64. A fast path recognises texts that
//! denote exact doubles without touching big integers, so 10^5-vertex inputs load quickly.

use crate::error::LimitExceeded;
use crate::exact::rational::from_f64_exact;
use crate::exact::Rational;
use crate::limits::Limits;
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// A number read exactly from its text.
#[derive(Clone, Debug, PartialEq)]
pub enum Num {
    /// The text denotes exactly this finite double (zero is always `+0.0`).
    Double(f64),
    /// Any other rational (it may still happen to be a double). Boxed: keeps `Num` at 16
    /// bytes, so a 10^5-vertex polygon of doubles stays compact.
    Exact(Box<Rational>),
}

impl Num {
    pub fn to_rational(&self) -> Rational {
        match self {
            // A finite double is a dyadic rational, converted exactly.
            // Invariant: `Num::Double` holds a finite double (the parser's exact doubles,
            // `gen::to_nums`' small integers, stored coordinates), so this is always Some.
            Num::Double(x) => from_f64_exact(*x).unwrap_or_else(Rational::zero),
            Num::Exact(q) => (**q).clone(),
        }
    }
}

/// Largest exponent magnitude accepted in exponent notation. `1e99999` is how many writers
/// spell infinity; a double reader would turn such literals into infinity or zero, so they are
/// refused as out of range rather than expanded into 10^5-digit integers.
pub const MAX_EXPONENT: i64 = 400;

/// Why a number's text was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NumberError {
    /// Not a valid exact number; the message says why.
    Bad(String),
    /// Too many digits.
    Limit(LimitExceeded),
}

fn bad(text: &str, why: &str) -> NumberError {
    NumberError::Bad(format!("'{}' {}", shorten(text), why))
}

fn shorten(text: &str) -> String {
    if text.chars().count() > 40 {
        let head: String = text.chars().take(37).collect();
        format!("{head}...")
    } else {
        text.to_string()
    }
}

/// Parse one number exactly. Accepts `-12`, `+3`, `2.125`, `.5`, `1e-3`, `7/3`, `-7/3`.
pub fn parse_num(text: &str, limits: &Limits) -> Result<Num, NumberError> {
    let t = text.trim();
    if t.is_empty() {
        return Err(NumberError::Bad("empty number".into()));
    }
    if let Some((x, digits)) = small_integer(t) {
        limits.check_digits(t, digits).map_err(NumberError::Limit)?;
        return Ok(Num::Double(x));
    }
    let word = t.trim_start_matches(['+', '-']);
    if ["nan", "inf", "infinity"]
        .iter()
        .any(|w| word.eq_ignore_ascii_case(w))
    {
        return Err(bad(t, "is not a finite number"));
    }
    if let Some((p, q)) = t.split_once('/') {
        // AGPLIB writes integers as p/1.
        if q == "1" {
            if let Some((x, digits)) = small_integer(p) {
                limits
                    .check_digits(t, digits + 1)
                    .map_err(NumberError::Limit)?;
                return Ok(Num::Double(x));
            }
        }
        return parse_fraction(t, p, q, limits);
    }
    parse_decimal(t, limits)
}

/// The common case, an optionally signed integer of at most 15 digits (always below 2^53),
/// without allocating.
#[inline]
fn small_integer(t: &str) -> Option<(f64, usize)> {
    let b = t.as_bytes();
    let (neg, digits) = match b.first()? {
        b'-' => (true, &b[1..]),
        b'+' => (false, &b[1..]),
        _ => (false, b),
    };
    if digits.is_empty() || digits.len() > 15 {
        return None;
    }
    let mut v: u64 = 0;
    for &c in digits {
        if !c.is_ascii_digit() {
            return None;
        }
        v = v * 10 + (c - b'0') as u64;
    }
    let x = v as f64; // exact: v < 10^15 < 2^53
    Some((if neg && v != 0 { -x } else { x }, digits.len()))
}

fn split_sign(s: &str) -> (bool, &str) {
    if let Some(r) = s.strip_prefix('-') {
        (true, r)
    } else if let Some(r) = s.strip_prefix('+') {
        (false, r)
    } else {
        (false, s)
    }
}

fn all_digits(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

fn pow5(k: u32) -> u64 {
    5u64.pow(k)
}

/// Is the integer `m` (> 0) an exact double (at most 53 significant bits)?
fn fits53(m: u128) -> bool {
    (m >> m.trailing_zeros()) < (1u128 << 53)
}

fn parse_decimal(t: &str, limits: &Limits) -> Result<Num, NumberError> {
    let (neg, body) = split_sign(t);
    let (mant, exp_text) = match body.find(['e', 'E']) {
        Some(i) => (&body[..i], Some(&body[i + 1..])),
        None => (body, None),
    };
    let (int_part, frac_part) = match mant.split_once('.') {
        Some((a, b)) => (a, b),
        None => (mant, ""),
    };
    if (int_part.is_empty() && frac_part.is_empty())
        || !(int_part.is_empty() || all_digits(int_part))
        || !(frac_part.is_empty() || all_digits(frac_part))
    {
        return Err(bad(
            t,
            "is not a number (expected an integer, a decimal or a fraction p/q)",
        ));
    }
    let digits = int_part.len() + frac_part.len();
    limits.check_digits(t, digits).map_err(NumberError::Limit)?;
    let exp: i64 = match exp_text {
        None => 0,
        Some(e) => {
            let (eneg, edigits) = split_sign(e);
            if !all_digits(edigits) {
                return Err(bad(t, "has a malformed exponent"));
            }
            let mag = edigits.trim_start_matches('0');
            if mag.len() > 6 {
                return Err(bad(
                    t,
                    &format!("is out of range: its exponent exceeds ±{MAX_EXPONENT} (a double reader would make it infinite or zero); write the exact value as an integer or a fraction"),
                ));
            }
            // Invariant: `mag` is at most 6 ASCII digits (checked above), so it parses; it is
            // empty only for an exponent of zeros, whose value 0 is the fallback.
            let v: i64 = mag.parse().unwrap_or(0);
            if v > MAX_EXPONENT {
                return Err(bad(
                    t,
                    &format!("is out of range: its exponent {v} exceeds ±{MAX_EXPONENT} (a double reader would make it infinite or zero); write the exact value as an integer or a fraction"),
                ));
            }
            if eneg {
                -v
            } else {
                v
            }
        }
    };
    let e10 = exp - frac_part.len() as i64;
    // Significant digits, without leading zeros.
    let sig = format!("{int_part}{frac_part}");
    let sig = sig.trim_start_matches('0');
    if sig.is_empty() {
        return Ok(Num::Double(0.0));
    }
    if sig.len() <= 19 {
        if let Ok(m) = sig.parse::<u64>() {
            if let Some(x) = small_decimal_as_double(m, e10) {
                return Ok(Num::Double(if neg { -x } else { x }));
            }
        }
    }
    // Slow path: exact big rational.
    let m: BigInt = sig.parse().map_err(|_| bad(t, "is not a number"))?;
    let m = if neg { -m } else { m };
    let ten = BigInt::from(10u32);
    let q = if e10 >= 0 {
        Rational::from_integer(m * num_traits::pow(ten, e10 as usize))
    } else {
        Rational::new(m, num_traits::pow(ten, (-e10) as usize))
    };
    Ok(Num::Exact(Box::new(q)))
}

/// `m · 10^e10` as a double when that value is exactly one, without big integers.
fn small_decimal_as_double(mut m: u64, mut e10: i64) -> Option<f64> {
    while m != 0 && m.is_multiple_of(10) {
        m /= 10;
        e10 += 1;
    }
    if m == 0 {
        return Some(0.0);
    }
    if e10 >= 0 {
        if e10 > 38 {
            return None;
        }
        let v = (m as u128).checked_mul(10u128.checked_pow(e10 as u32)?)?;
        // Exact: v has at most 53 significant bits.
        fits53(v).then_some(v as f64)
    } else {
        let k = (-e10) as u32;
        if k > 27 {
            return None;
        }
        let p5 = pow5(k);
        if !m.is_multiple_of(p5) {
            return None;
        }
        let m2 = m / p5;
        // m2 · 2^-k; both factors exact (the power of two built from its bits), k <= 27 so
        // no underflow: the product is exact.
        fits53(m2 as u128)
            .then(|| crate::exact::predicates::pow2(-(k as i32)).map(|p| m2 as f64 * p))
            .flatten()
    }
}

fn parse_fraction(t: &str, p: &str, q: &str, limits: &Limits) -> Result<Num, NumberError> {
    let (neg, pd) = split_sign(p.trim());
    let qd = q.trim();
    if !all_digits(pd) || !all_digits(qd) {
        return Err(bad(
            t,
            "is not a fraction (expected p/q with an optionally signed integer p and a positive integer q)",
        ));
    }
    limits
        .check_digits(t, pd.len() + qd.len())
        .map_err(NumberError::Limit)?;
    let pd = pd.trim_start_matches('0');
    let qd = qd.trim_start_matches('0');
    if qd.is_empty() {
        return Err(bad(t, "has a zero denominator"));
    }
    if pd.is_empty() {
        return Ok(Num::Double(0.0));
    }
    if pd.len() <= 19 && qd.len() <= 19 {
        if let (Ok(a), Ok(b)) = (pd.parse::<u64>(), qd.parse::<u64>()) {
            let g = num_integer::gcd(a, b);
            let (a, b) = (a / g, b / g);
            if b.is_power_of_two() && fits53(a as u128) {
                let x = a as f64 / b as f64; // exact: power-of-two divisor, 53-bit numerator
                return Ok(Num::Double(if neg { -x } else { x }));
            }
        }
    }
    if pd.len() <= 38 && qd.len() <= 38 {
        // Reduce in u128 (big-integer gcd is the slow part of reading AGPLIB's p/q files).
        if let (Ok(a), Ok(b)) = (pd.parse::<u128>(), qd.parse::<u128>()) {
            let g = num_integer::gcd(a, b);
            let (a, b) = (BigInt::from(a / g), BigInt::from(b / g));
            let a = if neg { -a } else { a };
            return Ok(Num::Exact(Box::new(Rational::new_raw(a, b))));
        }
    }
    let a: BigInt = pd.parse().map_err(|_| bad(t, "is not a number"))?;
    let b: BigInt = qd.parse().map_err(|_| bad(t, "is not a number"))?;
    let a = if neg { -a } else { a };
    if b.is_one() {
        return Ok(Num::Exact(Box::new(Rational::from_integer(a))));
    }
    Ok(Num::Exact(Box::new(Rational::new(a, b))))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Num {
        parse_num(s, &Limits::default()).unwrap()
    }

    fn r(s: &str) -> Rational {
        p(s).to_rational()
    }

    #[test]
    fn exact_doubles_take_the_fast_path() {
        assert_eq!(p("12"), Num::Double(12.0));
        assert_eq!(p("-2.125"), Num::Double(-2.125));
        assert_eq!(p(".5"), Num::Double(0.5));
        assert_eq!(p("1e3"), Num::Double(1000.0));
        assert_eq!(p("3/4"), Num::Double(0.75));
        assert_eq!(p("-0"), Num::Double(0.0));
        assert_eq!(p("+9007199254740992"), Num::Double(9007199254740992.0));
    }

    #[test]
    fn non_doubles_are_exact_rationals() {
        assert!(matches!(p("0.1"), Num::Exact(_)));
        assert_eq!(r("0.1"), Rational::new(1.into(), 10.into()));
        assert_eq!(r("7/3"), Rational::new(7.into(), 3.into()));
        assert_eq!(r("-14/6"), Rational::new((-7).into(), 3.into()));
        // 2^53 + 1 is not a double.
        assert!(matches!(p("9007199254740993"), Num::Exact(_)));
        assert_eq!(r("2.5e-3"), Rational::new(1.into(), 400.into()));
        let big = "123456789012345678901234567890";
        assert_eq!(r(big), Rational::from_integer(big.parse().unwrap()));
        assert_eq!(
            r("1e30"),
            Rational::from_integer(num_traits::pow(BigInt::from(10), 30))
        );
    }

    #[test]
    fn refusals() {
        let l = Limits::default();
        for s in [
            "",
            "abc",
            "1.2.3",
            "1e",
            "nan",
            "-Infinity",
            "inf",
            "1/0",
            "1/-2",
            "--1",
            "1e99999",
            "1e-99999",
            "0x10",
            "1,5",
        ] {
            assert!(parse_num(s, &l).is_err(), "{s} should be refused");
        }
        let tight = Limits {
            max_digits: 5,
            ..Limits::default()
        };
        assert!(matches!(
            parse_num("123456", &tight),
            Err(NumberError::Limit(_))
        ));
        assert!(parse_num("12345", &tight).is_ok());
    }

    #[test]
    fn fast_path_agrees_with_slow_path() {
        // Cross-check the u64 fast path against big-integer arithmetic.
        let mut s = 0x9e3779b97f4a7c15u64;
        for _ in 0..5000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let m = (s >> 20) % 100_000_000;
            let e = ((s >> 8) % 30) as i64 - 15;
            let text = format!("{m}e{e}");
            let got = r(&text);
            let ten = BigInt::from(10);
            let want = if e >= 0 {
                Rational::from_integer(BigInt::from(m) * num_traits::pow(ten, e as usize))
            } else {
                Rational::new(BigInt::from(m), num_traits::pow(ten, (-e) as usize))
            };
            assert_eq!(got, want, "{text}");
        }
    }
}

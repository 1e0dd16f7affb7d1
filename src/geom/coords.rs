//! Coordinate representations: the cheapest one in which the exact predicates are exact.
//!
//! A rational polygon can be scaled by a positive factor without changing any answer (r is a
//! ratio of lengths, orientation is invariant), so the input is stored as `input × scale` in
//! one of:
//! - `F64`: exact doubles in the range where `robust` is exact (and spade accepts them); the
//!   scale is 1, a power of two, or the common denominator when the scaled integers are below
//!   2^53 (most orthogonal, floor-plan and CG:SHOP inputs);
//! - `I128`: integers below 2^126, where orientation is exact in i128 with a 256-bit product
//!   comparison when differences exceed 2^63 (AGPLIB `randsimple` scales to 55-75-bit integers);
//! - `Big`: big integers, the general case.

use crate::error::LimitExceeded;
use crate::exact::predicates::f64_in_safe_range;
use crate::exact::rational::from_f64_exact;
use crate::exact::Rational;
use crate::io::number::Num;
use crate::limits::Limits;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, ToPrimitive, Zero};

/// Stored coordinates, see the module documentation.
#[derive(Clone, Debug, PartialEq)]
pub enum Coords {
    F64(Vec<[f64; 2]>),
    I128(Vec<[i128; 2]>),
    Big(Vec<[BigInt; 2]>),
}

/// Run `$body` with `$p` bound to the [`ExactPoints`](crate::exact::predicates::ExactPoints)
/// view of `$coords`, monomorphised per representation.
#[macro_export]
macro_rules! with_points {
    ($coords:expr, $p:ident => $body:expr) => {
        match $coords {
            $crate::geom::coords::Coords::F64(v) => {
                let $p = &$crate::exact::predicates::F64Points(v);
                $body
            }
            $crate::geom::coords::Coords::I128(v) => {
                let $p = &$crate::exact::predicates::I128Points(v);
                $body
            }
            $crate::geom::coords::Coords::Big(v) => {
                let $p = &$crate::exact::predicates::BigPoints(v);
                $body
            }
        }
    };
}

/// Which representation holds the coordinates (reported, and used to pick a triangulator).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Representation {
    ExactDouble,
    Int128,
    BigInteger,
}

impl Coords {
    pub fn len(&self) -> usize {
        match self {
            Coords::F64(v) => v.len(),
            Coords::I128(v) => v.len(),
            Coords::Big(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn representation(&self) -> Representation {
        match self {
            Coords::F64(_) => Representation::ExactDouble,
            Coords::I128(_) => Representation::Int128,
            Coords::Big(_) => Representation::BigInteger,
        }
    }

    /// Stored coordinates of point `i` as exact rationals.
    pub fn rational(&self, i: usize) -> [Rational; 2] {
        match self {
            // Invariant: `Coords::F64` is built only in this file, from finite doubles
            // (`all_doubles` refuses others, `from_rationals` converts integers below 2^53),
            // and `from_f64_exact` fails only for NaN and infinities.
            Coords::F64(v) => v[i].map(|x| from_f64_exact(x).unwrap_or_else(Rational::zero)),
            Coords::I128(v) => v[i].map(|x| Rational::from_integer(x.into())),
            Coords::Big(v) => [
                Rational::from_integer(v[i][0].clone()),
                Rational::from_integer(v[i][1].clone()),
            ],
        }
    }

    /// Choose the representation for `pts` (input coordinates). Returns the coordinates and
    /// the positive scale with `stored = input × scale`.
    pub fn from_nums(
        pts: &[[Num; 2]],
        limits: &Limits,
    ) -> Result<(Coords, Rational), LimitExceeded> {
        if let Some(r) = all_doubles(pts) {
            return Ok(r);
        }
        let qs: Vec<[Rational; 2]> = pts
            .iter()
            .map(|p| [p[0].to_rational(), p[1].to_rational()])
            .collect();
        Coords::from_rationals(&qs, limits)
    }

    /// As [`Coords::from_nums`], from rationals.
    pub fn from_rationals(
        qs: &[[Rational; 2]],
        limits: &Limits,
    ) -> Result<(Coords, Rational), LimitExceeded> {
        // Common denominator D, then integers X = x·D divided by their gcd G.
        let mut d = BigInt::one();
        for (i, p) in qs.iter().enumerate() {
            for (k, x) in p.iter().enumerate() {
                // Most denominators divide the running lcm (AGPLIB's are powers of two).
                if !x.denom().is_one() && !(&d % x.denom()).is_zero() {
                    d = d.lcm(x.denom());
                    // Over the limit, the lcm is not grown further: its bits so far are a
                    // lower bound, exact only at the last coordinate.
                    let complete = i + 1 == qs.len() && k == 1;
                    limits.check_denominator_bits(d.bits(), complete)?;
                }
            }
        }
        let mut ints: Vec<[BigInt; 2]> = qs
            .iter()
            .map(|p| p.clone().map(|x| x.numer() * (&d / x.denom())))
            .collect();
        let mut g = BigInt::zero();
        for p in &ints {
            for x in p {
                if !x.is_zero() {
                    g = g.gcd(x);
                    if g.is_one() {
                        break;
                    }
                }
            }
            if g.is_one() {
                break;
            }
        }
        if g.is_zero() {
            g = BigInt::one();
        }
        if !g.is_one() {
            for p in ints.iter_mut() {
                for x in p.iter_mut() {
                    *x = &*x / &g;
                }
            }
        }
        let scale = Rational::new(d, g);
        // Invariant: no point, no bits: an empty ring is stored as (empty) doubles.
        let max_bits = ints
            .iter()
            .flat_map(|p| p.iter())
            .map(|x| x.bits())
            .max()
            .unwrap_or(0);
        let coords = if max_bits <= 53 {
            Coords::F64(
                ints.iter()
                    // Invariant: every x has at most max_bits <= 53 bits: `to_f64` is Some, exact.
                    .map(|p| p.clone().map(|x| x.to_f64().unwrap_or(0.0)))
                    .collect(),
            )
        } else if max_bits <= 126 {
            Coords::I128(
                ints.iter()
                    // Invariant: every x has at most max_bits <= 126 bits: `to_i128` is Some.
                    .map(|p| p.clone().map(|x| x.to_i128().unwrap_or(0)))
                    .collect(),
            )
        } else {
            Coords::Big(ints)
        };
        Ok((coords, scale))
    }

    /// Twice the signed area of the ring in stored units, exactly.
    pub fn twice_signed_area(&self) -> Rational {
        let n = self.len();
        let mut sum = Rational::zero();
        match self {
            Coords::I128(v) => {
                let mut s = BigInt::zero();
                for i in 0..n {
                    let (a, b) = (v[i], v[(i + 1) % n]);
                    s += BigInt::from(a[0]) * BigInt::from(b[1])
                        - BigInt::from(b[0]) * BigInt::from(a[1]);
                }
                sum = Rational::from_integer(s);
            }
            Coords::Big(v) => {
                let mut s = BigInt::zero();
                for i in 0..n {
                    let (a, b) = (&v[i], &v[(i + 1) % n]);
                    s += &a[0] * &b[1] - &b[0] * &a[1];
                }
                sum = Rational::from_integer(s);
            }
            Coords::F64(_) => {
                for i in 0..n {
                    let a = self.rational(i);
                    let b = self.rational((i + 1) % n);
                    sum += &a[0] * &b[1] - &b[0] * &a[1];
                }
            }
        }
        sum
    }
}

/// All coordinates exact doubles: keep them, scaled by a power of two into the safe range.
fn all_doubles(pts: &[[Num; 2]]) -> Option<(Coords, Rational)> {
    let mut v = Vec::with_capacity(pts.len());
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for p in pts {
        let (Num::Double(x), Num::Double(y)) = (&p[0], &p[1]) else {
            return None;
        };
        for c in [*x, *y] {
            if !c.is_finite() {
                return None; // not a `Num::Double` as parsed: never stored as a double
            }
            if c != 0.0 {
                lo = lo.min(c.abs());
                hi = hi.max(c.abs());
            }
        }
        v.push([*x, *y]);
    }
    if hi == 0.0 || (f64_in_safe_range(lo) && f64_in_safe_range(hi)) {
        return Some((Coords::F64(v), Rational::one()));
    }
    // Exponents of the extreme magnitudes (subnormals included via log2, which is exact
    // enough for a choice of shift: the ranges are re-checked after scaling).
    let (elo, ehi) = (lo.log2().floor() as i32, hi.log2().floor() as i32);
    if ehi - elo > 190 {
        return None; // too wide a dynamic range: use integers
    }
    let k = -(elo + ehi) / 2;
    // Multiply by 2^k in two exact steps, so the factor itself never over/underflows.
    let (k1, k2) = (k / 2, k - k / 2);
    let (f1, f2) = ((k1 as f64).exp2(), (k2 as f64).exp2());
    for p in v.iter_mut() {
        for c in p.iter_mut() {
            *c = *c * f1 * f2;
            if !f64_in_safe_range(*c) {
                return None;
            }
        }
    }
    let scale = if k >= 0 {
        Rational::from_integer(BigInt::one() << k as usize)
    } else {
        Rational::new(BigInt::one(), BigInt::one() << (-k) as usize)
    };
    // Subnormal inputs scaled by 2^k were exact only if no bits were lost: verify exactly.
    let ok = pts.iter().zip(&v).all(|(p, s)| {
        let x = p[0].to_rational() * &scale;
        let y = p[1].to_rational() * &scale;
        from_f64_exact(s[0]) == Some(x) && from_f64_exact(s[1]) == Some(y)
    });
    ok.then_some((Coords::F64(v), scale))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::number::parse_num;

    fn nums(v: &[(&str, &str)]) -> Vec<[Num; 2]> {
        let l = Limits::default();
        v.iter()
            .map(|(x, y)| [parse_num(x, &l).unwrap(), parse_num(y, &l).unwrap()])
            .collect()
    }

    #[test]
    fn picks_the_cheapest_exact_representation() {
        let (c, s) = Coords::from_nums(
            &nums(&[("0", "0"), ("1.5", "2"), ("3", "-4")]),
            &Limits::default(),
        )
        .unwrap();
        assert_eq!(c.representation(), Representation::ExactDouble);
        assert!(s.is_one());
        // Decimals with small denominators scale to small integers: exact doubles again.
        let (c, s) = Coords::from_nums(
            &nums(&[("0.1", "0"), ("0.25", "2"), ("3", "-4")]),
            &Limits::default(),
        )
        .unwrap();
        assert_eq!(c.representation(), Representation::ExactDouble);
        assert_eq!(s, Rational::from_integer(20.into()));
        assert_eq!(c.rational(0)[0], Rational::from_integer(2.into()));
        // 62-bit dyadic: i128.
        let (c, _) = Coords::from_nums(
            &nums(&[
                ("3739356378791763863/144115188075855872", "0"),
                ("1", "1"),
                ("0", "1"),
            ]),
            &Limits::default(),
        )
        .unwrap();
        assert_eq!(c.representation(), Representation::Int128);
        let (c, _) = Coords::from_nums(
            &nums(&[
                ("1/3", "0"),
                ("123456789012345678901234567890123456789", "1"),
                ("0", "1"),
            ]),
            &Limits::default(),
        )
        .unwrap();
        assert_eq!(c.representation(), Representation::BigInteger);
    }

    #[test]
    fn huge_and_tiny_doubles_are_shifted_exactly() {
        let big = 2f64.powi(600);
        let pts = vec![
            [Num::Double(0.0), Num::Double(big)],
            [Num::Double(big * 3.0), Num::Double(big)],
        ];
        let (c, s) = Coords::from_nums(&pts, &Limits::default()).unwrap();
        assert_eq!(c.representation(), Representation::ExactDouble);
        for (i, p) in pts.iter().enumerate() {
            let want = [p[0].to_rational() * &s, p[1].to_rational() * &s];
            assert_eq!(c.rational(i), want);
        }
        let tiny = 2f64.powi(-1070); // subnormal
        let pts = vec![
            [Num::Double(tiny), Num::Double(0.0)],
            [Num::Double(tiny * 4.0), Num::Double(tiny)],
        ];
        let (c, s) = Coords::from_nums(&pts, &Limits::default()).unwrap();
        for (i, p) in pts.iter().enumerate() {
            let want = [p[0].to_rational() * &s, p[1].to_rational() * &s];
            assert_eq!(c.rational(i), want);
        }
        // Dynamic range too wide for doubles: integers.
        let pts = vec![
            [Num::Double(2f64.powi(-500)), Num::Double(0.0)],
            [Num::Double(2f64.powi(500)), Num::Double(1.0)],
        ];
        let (c, s) = Coords::from_nums(&pts, &Limits::default()).unwrap();
        assert_eq!(c.representation(), Representation::BigInteger);
        assert_eq!(c.rational(0)[0], pts[0][0].to_rational() * &s);
    }

    #[test]
    fn denominator_limit() {
        let l = Limits {
            max_denominator_bits: 10,
            ..Limits::default()
        };
        assert!(Coords::from_nums(&nums(&[("1/3", "1/1031"), ("0", "0")]), &l).is_err());
    }
}

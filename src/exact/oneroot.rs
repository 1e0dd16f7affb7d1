//! `OneRoot`: numbers `α + β √γ` with α, β, γ in [`SqrtSum`] and γ >= 0 (SPEC §2). They are
//! the coordinates of crossings of circles with `SqrtSum` radii and rational centres with
//! lines and with each other, and of curves with vertical lines.
//!
//! Signs and comparisons reduce, by squaring with sign case analysis, to `SqrtSum` signs,
//! which are exact (`proofs/oneroot-compare.md`): no separation bound is needed. A certified
//! f64 interval filter answers first.

use super::stats::{self, Rung, Settled};
use super::{decimal, ExactError, Rational, Sign, SqrtSum};
use num_bigint::BigInt;
use num_traits::One;
use std::cmp::Ordering;
use std::fmt;

/// `α + β √γ`, γ >= 0, with α, β, γ in K1 ([`SqrtSum`]): the coordinates of points built
/// from circles with K1 radii. Signs and comparisons are exact, without a separation bound.
///
/// ```
/// use vigil::exact::{OneRoot, Rational, Sign, SqrtSum};
/// let k = |n: i64| SqrtSum::from_integer(n);
/// // 1 + √2 against √(3 + 2√2): equal (the square of 1 + √2 is 3 + 2√2).
/// let gamma = &k(3) + &(&k(2) * &SqrtSum::sqrt(&Rational::from_integer(2.into())).unwrap());
/// let x = OneRoot::new(k(0), k(1), gamma).unwrap(); // √(3 + 2√2)
/// let y = OneRoot::from_sqrt_sum(&k(1) + &SqrtSum::sqrt(&Rational::from_integer(2.into())).unwrap());
/// assert_eq!(x.cmp(&y), std::cmp::Ordering::Equal);
/// assert_eq!(x.sign(), Sign::Positive);
/// ```
#[derive(Clone, Debug)]
pub struct OneRoot {
    alpha: SqrtSum,
    beta: SqrtSum,
    gamma: SqrtSum,
}

/// Certified outward-rounded interval helpers on f64.
pub(crate) mod iv {
    pub fn sub(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        add(a, (-b.1, -b.0))
    }

    pub fn add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        ((a.0 + b.0).next_down(), (a.1 + b.1).next_up())
    }

    pub fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
        let p = [a.0 * b.0, a.0 * b.1, a.1 * b.0, a.1 * b.1];
        if p.iter().any(|x| x.is_nan()) {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo.next_down(), hi.next_up())
    }

    pub fn sqrt(a: (f64, f64)) -> (f64, f64) {
        let lo = if a.0 <= 0.0 {
            0.0
        } else {
            a.0.sqrt().next_down().max(0.0)
        };
        (lo, a.1.max(0.0).sqrt().next_up())
    }
}

impl OneRoot {
    /// `α + β √γ`; γ must be >= 0 (decided exactly).
    pub fn new(alpha: SqrtSum, beta: SqrtSum, gamma: SqrtSum) -> Result<OneRoot, ExactError> {
        if gamma.sign() == Sign::Negative {
            return Err(ExactError::NegativeRadicand(gamma.to_string()));
        }
        Ok(OneRoot { alpha, beta, gamma })
    }

    /// A `SqrtSum` as a `OneRoot` (β = 0).
    pub fn from_sqrt_sum(alpha: SqrtSum) -> OneRoot {
        OneRoot {
            alpha,
            beta: SqrtSum::zero(),
            gamma: SqrtSum::zero(),
        }
    }

    pub fn from_rational(q: Rational) -> OneRoot {
        OneRoot::from_sqrt_sum(SqrtSum::from_rational(q))
    }

    pub fn alpha(&self) -> &SqrtSum {
        &self.alpha
    }

    pub fn beta(&self) -> &SqrtSum {
        &self.beta
    }

    pub fn gamma(&self) -> &SqrtSum {
        &self.gamma
    }

    /// The value as a `SqrtSum` when the root part vanishes (β = 0 or γ = 0).
    pub fn as_sqrt_sum(&self) -> Option<SqrtSum> {
        (self.beta.is_zero() || self.gamma.is_zero()).then(|| self.alpha.clone())
    }

    fn root_part_vanishes(&self) -> bool {
        self.beta.is_zero() || self.gamma.is_zero()
    }

    /// A certified f64 enclosure of the value.
    pub fn enclose_f64(&self) -> (f64, f64) {
        let a = self.alpha.enclose_f64();
        if self.root_part_vanishes() {
            return a;
        }
        iv::add(
            a,
            iv::mul(self.beta.enclose_f64(), iv::sqrt(self.gamma.enclose_f64())),
        )
    }

    /// A certified f64 enclosure from the cheap enclosures of α, β, γ (no big integers; see
    /// [`SqrtSum::filter_f64`]). The sign and comparison filters use it: tightening the parts
    /// first (as [`OneRoot::enclose_f64`] does) costs big-integer refinement on every call,
    /// which is the exact path's job once the filter fails.
    pub fn filter_f64(&self) -> (f64, f64) {
        let a = self.alpha.filter_f64();
        if self.root_part_vanishes() {
            return a;
        }
        iv::add(
            a,
            iv::mul(self.beta.filter_f64(), iv::sqrt(self.gamma.filter_f64())),
        )
    }

    /// For drawing only.
    pub fn to_f64_approx(&self) -> f64 {
        if self.root_part_vanishes() {
            return self.alpha.to_f64_approx();
        }
        self.alpha.to_f64_approx()
            + self.beta.to_f64_approx() * self.gamma.to_f64_approx().max(0.0).sqrt()
    }

    /// The exact sign.
    pub fn sign(&self) -> Sign {
        let (lo, hi) = self.filter_f64();
        if lo > 0.0 {
            stats::record(Rung::OneRoot, Settled::Filter);
            return Sign::Positive;
        }
        if hi < 0.0 {
            stats::record(Rung::OneRoot, Settled::Filter);
            return Sign::Negative;
        }
        let s = sign_exact(&self.alpha, &self.beta, &self.gamma);
        stats::record(
            Rung::OneRoot,
            if s == Sign::Zero {
                Settled::SymbolicZero
            } else {
                Settled::Refinement
            },
        );
        s
    }

    pub fn is_zero(&self) -> bool {
        self.sign() == Sign::Zero
    }

    /// Structurally identical: a sufficient, cheap test for equality.
    pub(crate) fn same_form(&self, other: &OneRoot) -> bool {
        self.alpha.same_form(&other.alpha)
            && self.beta.same_form(&other.beta)
            && self.gamma.same_form(&other.gamma)
    }

    /// Exact comparison, also between different radicands (reduces to one `OneRoot` sign).
    pub fn cmp_exact(&self, other: &OneRoot) -> Ordering {
        let (a, b) = (self.filter_f64(), other.filter_f64());
        if a.0 > b.1 {
            stats::record(Rung::OneRoot, Settled::Filter);
            return Ordering::Greater;
        }
        if a.1 < b.0 {
            stats::record(Rung::OneRoot, Settled::Filter);
            return Ordering::Less;
        }
        // One value reached twice (a piece's end shared by the next piece, one meet found from
        // both pieces): structurally equal forms are equal, without the symbolic expansion.
        if self.same_form(other) {
            stats::record(Rung::OneRoot, Settled::SymbolicZero);
            return Ordering::Equal;
        }
        let s = sign_of_difference(self, other);
        stats::record(
            Rung::OneRoot,
            if s == Sign::Zero {
                Settled::SymbolicZero
            } else {
                Settled::Refinement
            },
        );
        s.to_ordering()
    }

    /// Exact comparison with a rational.
    pub fn cmp_rational(&self, q: &Rational) -> Ordering {
        let shifted = OneRoot {
            alpha: &self.alpha - &SqrtSum::from_rational(q.clone()),
            beta: self.beta.clone(),
            gamma: self.gamma.clone(),
        };
        shifted.sign().to_ordering()
    }

    /// Same radicand (or one side without a root part): the sum stays a `OneRoot`.
    pub fn checked_add(&self, other: &OneRoot) -> Option<OneRoot> {
        self.combine(other, false)
    }

    pub fn checked_sub(&self, other: &OneRoot) -> Option<OneRoot> {
        self.combine(other, true)
    }

    fn common_gamma(&self, other: &OneRoot) -> Option<SqrtSum> {
        if self.root_part_vanishes() {
            Some(other.gamma.clone())
        } else if other.root_part_vanishes() || self.gamma == other.gamma {
            Some(self.gamma.clone())
        } else {
            None
        }
    }

    fn beta_for(&self, gamma: &SqrtSum) -> SqrtSum {
        if self.root_part_vanishes() {
            SqrtSum::zero()
        } else {
            debug_assert!(self.gamma == *gamma);
            self.beta.clone()
        }
    }

    fn combine(&self, other: &OneRoot, negate: bool) -> Option<OneRoot> {
        let gamma = self.common_gamma(other)?;
        let (b1, b2) = (self.beta_for(&gamma), other.beta_for(&gamma));
        let (alpha, beta) = if negate {
            (&self.alpha - &other.alpha, b1 - b2)
        } else {
            (&self.alpha + &other.alpha, b1 + b2)
        };
        Some(OneRoot { alpha, beta, gamma })
    }

    /// Product when the radicands agree: (α1 + β1√γ)(α2 + β2√γ) = (α1α2 + β1β2γ) + (α1β2 + α2β1)√γ.
    pub fn checked_mul(&self, other: &OneRoot) -> Option<OneRoot> {
        let gamma = self.common_gamma(other)?;
        let (b1, b2) = (self.beta_for(&gamma), other.beta_for(&gamma));
        Some(OneRoot {
            alpha: &self.alpha * &other.alpha + &(&b1 * &b2) * &gamma,
            beta: &self.alpha * &b2 + &other.alpha * &b1,
            gamma,
        })
    }

    /// Multiply by a `SqrtSum`.
    pub fn mul_sqrt_sum(&self, s: &SqrtSum) -> OneRoot {
        OneRoot {
            alpha: &self.alpha * s,
            beta: &self.beta * s,
            gamma: self.gamma.clone(),
        }
    }

    /// Divide by a non-zero rational.
    pub fn div_rational(&self, q: &Rational) -> Result<OneRoot, ExactError> {
        Ok(OneRoot {
            alpha: self.alpha.div_rational(q)?,
            beta: self.beta.div_rational(q)?,
            gamma: self.gamma.clone(),
        })
    }

    /// The value rounded to `digits` digits after the point, ties to even, decided exactly.
    pub fn to_decimal(&self, digits: usize) -> String {
        if let Some(s) = self.as_sqrt_sum() {
            return s.to_decimal(digits);
        }
        let scale = decimal::pow10(digits);
        let at = |n: &BigInt| Rational::new(n.clone(), scale.clone());
        // Bracket n = round(v 10^d) between integers by exact comparisons: start from the f64
        // enclosure when it is finite, widen geometrically otherwise, then bisect.
        let (lo, hi) = self.enclose_f64();
        let to_int = |x: f64, up: bool| -> Option<BigInt> {
            let q = super::rational::from_f64_exact(x)? * Rational::from_integer(scale.clone());
            Some(if up {
                q.ceil().to_integer() + 1
            } else {
                q.floor().to_integer() - 1
            })
        };
        let (mut a, mut b) = match (to_int(lo, false), to_int(hi, true)) {
            (Some(a), Some(b)) => (a, b),
            _ => {
                let mut w = BigInt::one();
                while self.cmp_rational(&at(&-&w)) != Ordering::Greater
                    || self.cmp_rational(&at(&w)) != Ordering::Less
                {
                    w <<= 8u32;
                }
                (-w.clone(), w)
            }
        };
        // Invariant: v > a/10^d and v < b/10^d.
        while &b - &a > BigInt::one() {
            let mid: BigInt = (&a + &b) >> 1u32;
            match self.cmp_rational(&at(&mid)) {
                Ordering::Greater => a = mid,
                Ordering::Less => b = mid,
                Ordering::Equal => {
                    a = mid;
                    break;
                }
            }
        }
        decimal::round_by_comparison(digits, a, |q| self.cmp_rational(q))
    }
}

/// sign(α + β √γ) by case analysis: agreeing signs decide; otherwise compare α² with β²γ.
fn sign_exact(alpha: &SqrtSum, beta: &SqrtSum, gamma: &SqrtSum) -> Sign {
    let sa = alpha.sign();
    let sb = if gamma.is_zero() {
        Sign::Zero
    } else {
        beta.sign()
    };
    match (sa, sb) {
        (s, Sign::Zero) => s,
        (Sign::Zero, s) => s,
        (x, y) if x == y => x,
        // Opposite signs: |α| vs |β|√γ, i.e. α² vs β²γ (both sides non-negative).
        (x, _) => x.mul((alpha * alpha - &(beta * beta) * gamma).sign()),
    }
}

/// sign(x − y) for OneRoots with possibly different radicands:
/// x − y = a + v with a = α1 − α2 and v = β1√γ1 − β2√γ2.
fn sign_of_difference(x: &OneRoot, y: &OneRoot) -> Sign {
    if let Some(d) = x.checked_sub(y) {
        return sign_exact(&d.alpha, &d.beta, &d.gamma);
    }
    let a = &x.alpha - &y.alpha;
    let sa = a.sign();
    let sv = sign_of_two_roots(&x.beta, &x.gamma, &y.beta, &y.gamma);
    match (sa, sv) {
        (s, Sign::Zero) => s,
        (Sign::Zero, s) => s,
        (p, q) if p == q => p,
        // Opposite signs: compare a² with v² = β1²γ1 + β2²γ2 − 2β1β2√(γ1γ2):
        // a² − v² = (a² − β1²γ1 − β2²γ2) + 2β1β2 √(γ1γ2), one OneRoot sign.
        (p, _) => {
            let b1g1 = &(&x.beta * &x.beta) * &x.gamma;
            let b2g2 = &(&y.beta * &y.beta) * &y.gamma;
            let al = &(&a * &a) - &b1g1 - b2g2;
            let be = (&x.beta * &y.beta).mul_rational(&Rational::from_integer(BigInt::from(2)));
            let ga = &x.gamma * &y.gamma;
            p.mul(sign_exact(&al, &be, &ga))
        }
    }
}

/// sign(β1 √γ1 − β2 √γ2).
fn sign_of_two_roots(b1: &SqrtSum, g1: &SqrtSum, b2: &SqrtSum, g2: &SqrtSum) -> Sign {
    let s1 = if g1.is_zero() { Sign::Zero } else { b1.sign() };
    let s2 = if g2.is_zero() { Sign::Zero } else { b2.sign() };
    match (s1, s2) {
        (s, Sign::Zero) => s,
        (Sign::Zero, s) => s.negate(),
        (Sign::Positive, Sign::Negative) => Sign::Positive,
        (Sign::Negative, Sign::Positive) => Sign::Negative,
        // Same sign s: sign(u1 − u2) = s · sign(|u1| − |u2|) = s · sign(β1²γ1 − β2²γ2).
        (s, _) => s.mul((&(b1 * b1) * g1 - &(b2 * b2) * g2).sign()),
    }
}

impl PartialEq for OneRoot {
    fn eq(&self, other: &OneRoot) -> bool {
        self.cmp_exact(other) == Ordering::Equal
    }
}

impl Eq for OneRoot {}

impl PartialOrd for OneRoot {
    fn partial_cmp(&self, other: &OneRoot) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for OneRoot {
    fn cmp(&self, other: &OneRoot) -> Ordering {
        self.cmp_exact(other)
    }
}

impl std::ops::Neg for &OneRoot {
    type Output = OneRoot;
    fn neg(self) -> OneRoot {
        OneRoot {
            alpha: -&self.alpha,
            beta: -&self.beta,
            gamma: self.gamma.clone(),
        }
    }
}

impl fmt::Display for OneRoot {
    /// The project's syntax: `α + β*sqrt(γ)` with parentheses around compound parts.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.root_part_vanishes() {
            return write!(f, "{}", self.alpha);
        }
        let wrap = |s: &SqrtSum| {
            let t = s.to_string();
            if s.num_terms() > 1 || t.starts_with('-') {
                format!("({t})")
            } else {
                t
            }
        };
        let root = format!("sqrt({})", self.gamma);
        let tail = if self.beta == SqrtSum::one() {
            root
        } else {
            format!("{}*{root}", wrap(&self.beta))
        };
        if self.alpha.is_zero() {
            write!(f, "{tail}")
        } else {
            write!(f, "{} + {tail}", wrap(&self.alpha))
        }
    }
}

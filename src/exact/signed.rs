//! Rationals whose sign is part of their type (issue 19 §3).
//!
//! `SqrtSum::sqrt` and `div_rational` are fallible because a radicand may be negative and a
//! divisor zero. Where the engine knows better (a squared length is ≥ 0, the speed ratio and
//! a guard's squared length are > 0), that knowledge lives here, in the type, so the fallible
//! call and its fallback disappear: [`NonNegative`] is made only from sums and products of
//! squares and non-negatives, [`Positive`] only by a checked constructor or from positives.

use super::rational as rat;
use super::{Rational, Real, SqrtSum};
use num_traits::{Signed, Zero};

/// A rational `q ≥ 0`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct NonNegative(Rational);

/// A rational `q > 0`.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Positive(Rational);

impl NonNegative {
    /// `q` if `q ≥ 0`.
    pub fn new(q: Rational) -> Option<NonNegative> {
        (!q.denom().is_zero() && !q.is_negative()).then_some(NonNegative(q))
    }

    /// 0.
    pub fn zero() -> NonNegative {
        NonNegative(Rational::zero())
    }

    /// `x²`.
    pub fn square(x: &Rational) -> NonNegative {
        NonNegative(rat::mul(x, x))
    }

    /// `x² + y²`: a squared length (through `exact::rational`, as the geodesic code's own
    /// squared distances are: the same value, without num-rational's binary gcd).
    pub fn square_sum(x: &Rational, y: &Rational) -> NonNegative {
        NonNegative(rat::add(&rat::mul(x, x), &rat::mul(y, y)))
    }

    /// The squared length of `b − a`.
    pub fn distance2(a: &[Rational; 2], b: &[Rational; 2]) -> NonNegative {
        NonNegative::square_sum(&rat::sub(&b[0], &a[0]), &rat::sub(&b[1], &a[1]))
    }

    pub fn get(&self) -> &Rational {
        &self.0
    }

    pub fn into_inner(self) -> Rational {
        self.0
    }

    /// `√q`: never fails (the radicand is ≥ 0 by construction).
    pub fn sqrt(&self) -> SqrtSum {
        SqrtSum::sqrt_nonneg(self)
    }

    /// `c · √q`: never fails (c is any rational, the radicand is ≥ 0 by construction).
    pub fn scaled_sqrt(&self, c: Rational) -> SqrtSum {
        SqrtSum::scaled_sqrt_checked(c, &self.0)
    }

    /// `self · other`, still ≥ 0.
    pub fn mul(&self, other: &NonNegative) -> NonNegative {
        NonNegative(&self.0 * &other.0)
    }

    /// `self / d`, still ≥ 0 (never a division by zero).
    pub fn div_positive(&self, d: &Positive) -> NonNegative {
        NonNegative(rat::div(&self.0, &d.0))
    }

    /// `q > 0` as a [`Positive`], `None` for 0.
    pub fn positive(&self) -> Option<Positive> {
        (!self.0.is_zero()).then(|| Positive(self.0.clone()))
    }
}

impl Positive {
    /// `q` if `q > 0`.
    pub fn new(q: Rational) -> Option<Positive> {
        (!q.denom().is_zero() && q.is_positive()).then_some(Positive(q))
    }

    pub fn get(&self) -> &Rational {
        &self.0
    }

    pub fn into_inner(self) -> Rational {
        self.0
    }

    /// `self · other`, still > 0.
    pub fn mul(&self, other: &Positive) -> Positive {
        Positive(&self.0 * &other.0)
    }

    /// `1/q`, still > 0.
    pub fn recip(&self) -> Positive {
        Positive(self.0.recip())
    }

    pub fn non_negative(&self) -> NonNegative {
        NonNegative(self.0.clone())
    }

    /// `√q`, never failing (the radicand is > 0 by construction).
    pub fn sqrt(&self) -> SqrtSum {
        SqrtSum::scaled_sqrt_checked(num_traits::One::one(), &self.0)
    }

    /// `c·√q` (as [`SqrtSum::scaled_sqrt`], which fails only on a negative radicand or a zero
    /// denominator, both excluded by the types).
    pub fn scaled_sqrt(&self, c: &Positive) -> SqrtSum {
        SqrtSum::scaled_sqrt_checked(c.0.clone(), &self.0)
    }
}

impl SqrtSum {
    /// `√q` for a radicand known to be ≥ 0: the failures of [`SqrtSum::sqrt`] (a negative
    /// radicand, a zero denominator from `Ratio::new_raw`) are excluded by the type.
    pub fn sqrt_nonneg(q: &NonNegative) -> SqrtSum {
        SqrtSum::scaled_sqrt_checked(num_traits::One::one(), q.get())
    }

    /// `self / q` for a divisor known to be > 0: never a division by zero.
    pub fn div_positive(&self, q: &Positive) -> SqrtSum {
        self.mul_rational(&q.recip().0)
    }
}

impl Real {
    /// `self / q` for a rational divisor known to be > 0: the DAG node of [`Real::div`] (so
    /// the same display), without its error.
    pub fn div_positive(&self, q: &Positive) -> Real {
        let divisor = Real::from_rational(q.0.clone());
        // Invariant: `Real::div` fails only on a divisor whose exact sign is 0, and a rational
        // leaf > 0 (`Positive`) has sign +; the arm is dead and would give the same number.
        self.div(&divisor)
            .unwrap_or_else(|_| self.mul(&Real::from_rational(q.recip().0)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::rational::parse_rational;

    fn q(s: &str) -> Rational {
        parse_rational(s).unwrap()
    }

    #[test]
    fn signs_are_checked_at_the_door() {
        assert!(NonNegative::new(q("-1/3")).is_none());
        assert!(NonNegative::new(q("0")).is_some());
        assert!(Positive::new(q("0")).is_none());
        assert!(Positive::new(q("-2")).is_none());
        assert!(Positive::new(q("1/7")).is_some());
        assert!(NonNegative::new(q("0")).unwrap().positive().is_none());
    }

    #[test]
    fn root_and_quotient_agree_with_the_fallible_forms() {
        let d2 = NonNegative::distance2(&[q("1/2"), q("-3")], &[q("7/3"), q("5/4")]);
        assert_eq!(d2.get(), &(q("11/6") * q("11/6") + q("17/4") * q("17/4")));
        assert_eq!(d2.sqrt(), SqrtSum::sqrt(d2.get()).unwrap());
        let r = Positive::new(q("3/8")).unwrap();
        let x = d2.sqrt();
        assert_eq!(x.div_positive(&r), x.div_rational(r.get()).unwrap());
        assert_eq!(r.recip().get(), &q("8/3"));
        assert_eq!(
            NonNegative::square_sum(&q("0"), &q("0")).sqrt(),
            SqrtSum::zero()
        );
        let l = Positive::new(q("18/5")).unwrap();
        assert_eq!(l.sqrt(), SqrtSum::sqrt(l.get()).unwrap());
        assert_eq!(
            l.scaled_sqrt(&r),
            SqrtSum::scaled_sqrt(r.get().clone(), l.get()).unwrap()
        );
        let y = Real::from_sqrt_sum(&x).add(&Real::from_integer(1));
        let by = Real::from_rational(r.get().clone());
        let (ours, theirs) = (y.div_positive(&r), y.div(&by).unwrap());
        assert_eq!(ours.to_string(), theirs.to_string());
        assert!(ours.sub(&theirs).is_zero());
        assert_eq!(NonNegative::zero().sqrt(), SqrtSum::zero());
    }

    #[test]
    fn squares_quotients_and_scaled_roots() {
        let sq = NonNegative::square(&q("-5/3"));
        assert_eq!(sq.get(), &q("25/9"));
        let d = Positive::new(q("7/2")).unwrap();
        assert_eq!(sq.div_positive(&d).get(), &q("50/63"));
        let x = NonNegative::new(q("8/5")).unwrap();
        assert_eq!(
            x.scaled_sqrt(q("-3/7")),
            SqrtSum::scaled_sqrt(q("-3/7"), x.get()).unwrap()
        );
        assert_eq!(x.scaled_sqrt(q("0")), SqrtSum::zero());
        assert_eq!(NonNegative::zero().scaled_sqrt(q("4")), SqrtSum::zero());
        // The same value as num-rational's operators.
        let (a, b) = (q("-7/12"), q("22/15"));
        assert_eq!(NonNegative::square_sum(&a, &b).get(), &(&a * &a + &b * &b));
    }
}

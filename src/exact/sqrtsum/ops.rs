//! `SqrtSum`'s operator and conversion impls: boilerplate kept apart from the arithmetic.

use std::borrow::Borrow;
use std::cmp::Ordering;
use std::iter::{Product, Sum};
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use num_bigint::BigInt;
use num_traits::Zero;

use super::SqrtSum;
use crate::exact::{rational, Rational};

impl PartialEq for SqrtSum {
    /// Exact: the difference folds to nothing. Not recorded in [`stats`](crate::exact::stats).
    fn eq(&self, other: &SqrtSum) -> bool {
        self.same_form(other) || (self - other).is_zero()
    }
}

impl Eq for SqrtSum {}

impl PartialOrd for SqrtSum {
    fn partial_cmp(&self, other: &SqrtSum) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for SqrtSum {
    /// The exact sign of the difference (recorded like [`SqrtSum::sign`]).
    fn cmp(&self, other: &SqrtSum) -> Ordering {
        if other.terms.is_empty() {
            return self.cmp_rational(&other.rational);
        }
        (self - other).sign().to_ordering()
    }
}

impl From<Rational> for SqrtSum {
    fn from(q: Rational) -> SqrtSum {
        SqrtSum::from_rational(q)
    }
}

impl From<BigInt> for SqrtSum {
    fn from(n: BigInt) -> SqrtSum {
        SqrtSum::from_rational(Rational::from_integer(n))
    }
}

impl From<i64> for SqrtSum {
    fn from(n: i64) -> SqrtSum {
        SqrtSum::from_integer(n)
    }
}

impl Neg for SqrtSum {
    type Output = SqrtSum;
    fn neg(mut self) -> SqrtSum {
        self.neg_in_place();
        self
    }
}

impl Neg for &SqrtSum {
    type Output = SqrtSum;
    fn neg(self) -> SqrtSum {
        -self.clone()
    }
}

impl Add<&SqrtSum> for &SqrtSum {
    type Output = SqrtSum;
    fn add(self, rhs: &SqrtSum) -> SqrtSum {
        let mut out = self.clone();
        out.add_assign_ref(rhs, false);
        out
    }
}

impl Add<SqrtSum> for SqrtSum {
    type Output = SqrtSum;
    fn add(mut self, rhs: SqrtSum) -> SqrtSum {
        self.add_assign_owned(rhs);
        self
    }
}

impl Add<&SqrtSum> for SqrtSum {
    type Output = SqrtSum;
    fn add(mut self, rhs: &SqrtSum) -> SqrtSum {
        self.add_assign_ref(rhs, false);
        self
    }
}

impl Add<SqrtSum> for &SqrtSum {
    type Output = SqrtSum;
    fn add(self, mut rhs: SqrtSum) -> SqrtSum {
        rhs.add_assign_ref(self, false);
        rhs
    }
}

impl Sub<&SqrtSum> for &SqrtSum {
    type Output = SqrtSum;
    fn sub(self, rhs: &SqrtSum) -> SqrtSum {
        let mut out = self.clone();
        out.add_assign_ref(rhs, true);
        out
    }
}

impl Sub<SqrtSum> for SqrtSum {
    type Output = SqrtSum;
    fn sub(mut self, rhs: SqrtSum) -> SqrtSum {
        self.add_assign_owned(-rhs);
        self
    }
}

impl Sub<&SqrtSum> for SqrtSum {
    type Output = SqrtSum;
    fn sub(mut self, rhs: &SqrtSum) -> SqrtSum {
        self.add_assign_ref(rhs, true);
        self
    }
}

impl Sub<SqrtSum> for &SqrtSum {
    type Output = SqrtSum;
    fn sub(self, rhs: SqrtSum) -> SqrtSum {
        let mut out = -rhs;
        out.add_assign_ref(self, false);
        out
    }
}

impl AddAssign<&SqrtSum> for SqrtSum {
    fn add_assign(&mut self, rhs: &SqrtSum) {
        self.add_assign_ref(rhs, false);
    }
}

impl AddAssign<SqrtSum> for SqrtSum {
    fn add_assign(&mut self, rhs: SqrtSum) {
        self.add_assign_owned(rhs);
    }
}

impl SubAssign<&SqrtSum> for SqrtSum {
    fn sub_assign(&mut self, rhs: &SqrtSum) {
        self.add_assign_ref(rhs, true);
    }
}

impl SubAssign<SqrtSum> for SqrtSum {
    fn sub_assign(&mut self, rhs: SqrtSum) {
        self.add_assign_owned(-rhs);
    }
}

impl Mul<&SqrtSum> for &SqrtSum {
    type Output = SqrtSum;
    fn mul(self, rhs: &SqrtSum) -> SqrtSum {
        self.mul_ref(rhs)
    }
}

impl Mul<SqrtSum> for SqrtSum {
    type Output = SqrtSum;
    fn mul(self, rhs: SqrtSum) -> SqrtSum {
        self.mul_ref(&rhs)
    }
}

impl Mul<&SqrtSum> for SqrtSum {
    type Output = SqrtSum;
    fn mul(self, rhs: &SqrtSum) -> SqrtSum {
        self.mul_ref(rhs)
    }
}

impl Mul<SqrtSum> for &SqrtSum {
    type Output = SqrtSum;
    fn mul(self, rhs: SqrtSum) -> SqrtSum {
        self.mul_ref(&rhs)
    }
}

impl MulAssign<&SqrtSum> for SqrtSum {
    fn mul_assign(&mut self, rhs: &SqrtSum) {
        *self = self.mul_ref(rhs);
    }
}

impl MulAssign<SqrtSum> for SqrtSum {
    fn mul_assign(&mut self, rhs: SqrtSum) {
        *self = self.mul_ref(&rhs);
    }
}

/// An owned `SqrtSum` from an owned or borrowed one (clones only when borrowed).
trait IntoOwned {
    fn into_owned(self) -> SqrtSum;
}

impl IntoOwned for SqrtSum {
    fn into_owned(self) -> SqrtSum {
        self
    }
}

impl IntoOwned for &SqrtSum {
    fn into_owned(self) -> SqrtSum {
        self.clone()
    }
}

/// Mixed operations with [`Rational`] (both operand orders, owned and borrowed).
macro_rules! rational_ops {
    ($($lhs:ty, $rhs:ty);* $(;)?) => {$(
        impl Add<$rhs> for $lhs {
            type Output = SqrtSum;
            fn add(self, rhs: $rhs) -> SqrtSum {
                let mut out = self.into_owned();
                out.rational = rational::add(&out.rational, rhs.borrow());
                out
            }
        }
        impl Sub<$rhs> for $lhs {
            type Output = SqrtSum;
            fn sub(self, rhs: $rhs) -> SqrtSum {
                let mut out = self.into_owned();
                let rhs: &Rational = rhs.borrow();
                out.rational = rational::add(&out.rational, &-rhs);
                out
            }
        }
        impl Mul<$rhs> for $lhs {
            type Output = SqrtSum;
            fn mul(self, rhs: $rhs) -> SqrtSum {
                let q: &Rational = rhs.borrow();
                if q.is_zero() {
                    return SqrtSum::zero();
                }
                let mut out = self.into_owned();
                out.rational = rational::mul(&out.rational, q);
                for t in &mut out.terms {
                    t.coef = rational::mul(&t.coef, q);
                }
                out
            }
        }
        impl Add<$lhs> for $rhs {
            type Output = SqrtSum;
            fn add(self, rhs: $lhs) -> SqrtSum {
                rhs + self
            }
        }
        impl Sub<$lhs> for $rhs {
            type Output = SqrtSum;
            fn sub(self, rhs: $lhs) -> SqrtSum {
                -(rhs - self)
            }
        }
        impl Mul<$lhs> for $rhs {
            type Output = SqrtSum;
            fn mul(self, rhs: $lhs) -> SqrtSum {
                rhs * self
            }
        }
    )*};
}

rational_ops! {
    SqrtSum, Rational;
    SqrtSum, &Rational;
    &SqrtSum, Rational;
    &SqrtSum, &Rational;
}

impl Sum for SqrtSum {
    fn sum<I: Iterator<Item = SqrtSum>>(iter: I) -> SqrtSum {
        iter.fold(SqrtSum::zero(), |acc, x| acc + x)
    }
}

impl<'a> Sum<&'a SqrtSum> for SqrtSum {
    fn sum<I: Iterator<Item = &'a SqrtSum>>(iter: I) -> SqrtSum {
        iter.fold(SqrtSum::zero(), |acc, x| acc + x)
    }
}

impl Product for SqrtSum {
    fn product<I: Iterator<Item = SqrtSum>>(iter: I) -> SqrtSum {
        iter.fold(SqrtSum::one(), |acc, x| acc * x)
    }
}

impl<'a> Product<&'a SqrtSum> for SqrtSum {
    fn product<I: Iterator<Item = &'a SqrtSum>>(iter: I) -> SqrtSum {
        iter.fold(SqrtSum::one(), |acc, x| acc * x)
    }
}

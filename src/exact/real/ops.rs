//! `Real`'s comparisons, conversions and operator impls: boilerplate kept apart from the rung.

use super::Real;
use crate::exact::{OneRoot, Rational, Sign, SqrtSum};
use num_bigint::BigInt;
use std::cmp::Ordering;
use std::iter::{Product, Sum};
use std::ops;
use std::sync::Arc;

impl PartialEq for Real {
    /// Exact: the difference is zero (recorded like [`Real::sign`]).
    fn eq(&self, other: &Real) -> bool {
        Arc::ptr_eq(&self.0, &other.0) || Real::sub(self, other).sign() == Sign::Zero
    }
}

impl Eq for Real {}

impl PartialOrd for Real {
    fn partial_cmp(&self, other: &Real) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Real {
    /// The exact sign of the difference (recorded like [`Real::sign`]).
    fn cmp(&self, other: &Real) -> Ordering {
        if Arc::ptr_eq(&self.0, &other.0) {
            return Ordering::Equal;
        }
        Real::sub(self, other).sign().to_ordering()
    }
}

impl Default for Real {
    fn default() -> Real {
        Real::zero()
    }
}

impl From<Rational> for Real {
    fn from(q: Rational) -> Real {
        Real::from_rational(q)
    }
}

impl From<BigInt> for Real {
    fn from(n: BigInt) -> Real {
        Real::leaf(Rational::from_integer(n))
    }
}

impl From<i64> for Real {
    fn from(n: i64) -> Real {
        Real::from_integer(n)
    }
}

impl From<&SqrtSum> for Real {
    fn from(s: &SqrtSum) -> Real {
        Real::from_sqrt_sum(s)
    }
}

impl From<&OneRoot> for Real {
    fn from(x: &OneRoot) -> Real {
        Real::from_one_root(x)
    }
}

impl ops::Neg for Real {
    type Output = Real;
    fn neg(self) -> Real {
        Real::neg(&self)
    }
}

impl ops::Neg for &Real {
    type Output = Real;
    fn neg(self) -> Real {
        Real::neg(self)
    }
}

/// `+ − ×` for every combination of owned and borrowed operands.
macro_rules! real_ops {
    ($($trait:ident, $method:ident, $assign:ident, $assign_method:ident);* $(;)?) => {$(
        impl ops::$trait<&Real> for &Real {
            type Output = Real;
            fn $method(self, rhs: &Real) -> Real {
                Real::$method(self, rhs)
            }
        }
        impl ops::$trait<Real> for &Real {
            type Output = Real;
            fn $method(self, rhs: Real) -> Real {
                Real::$method(self, &rhs)
            }
        }
        impl ops::$trait<&Real> for Real {
            type Output = Real;
            fn $method(self, rhs: &Real) -> Real {
                Real::$method(&self, rhs)
            }
        }
        impl ops::$trait<Real> for Real {
            type Output = Real;
            fn $method(self, rhs: Real) -> Real {
                Real::$method(&self, &rhs)
            }
        }
        impl ops::$assign<&Real> for Real {
            fn $assign_method(&mut self, rhs: &Real) {
                *self = Real::$method(self, rhs);
            }
        }
        impl ops::$assign<Real> for Real {
            fn $assign_method(&mut self, rhs: Real) {
                *self = Real::$method(self, &rhs);
            }
        }
    )*};
}

real_ops! {
    Add, add, AddAssign, add_assign;
    Sub, sub, SubAssign, sub_assign;
    Mul, mul, MulAssign, mul_assign;
}

impl Sum for Real {
    fn sum<I: Iterator<Item = Real>>(iter: I) -> Real {
        iter.fold(Real::zero(), |acc, x| Real::add(&acc, &x))
    }
}

impl<'a> Sum<&'a Real> for Real {
    fn sum<I: Iterator<Item = &'a Real>>(iter: I) -> Real {
        iter.fold(Real::zero(), |acc, x| Real::add(&acc, x))
    }
}

impl Product for Real {
    fn product<I: Iterator<Item = Real>>(iter: I) -> Real {
        iter.fold(Real::one(), |acc, x| Real::mul(&acc, &x))
    }
}

impl<'a> Product<&'a Real> for Real {
    fn product<I: Iterator<Item = &'a Real>>(iter: I) -> Real {
        iter.fold(Real::one(), |acc, x| Real::mul(&acc, x))
    }
}

//! A number on the lowest rung that holds it: `SqrtSum` (K1) when it is a sum of square roots
//! of rationals, `Real` otherwise. The law's values are K1 for demand sets made of triangles;
//! a type-2 atom's distances are square roots of `OneRoot`s and live on `Real`.

use super::{Real, Sign, SqrtSum};
use std::cmp::Ordering;
use std::fmt;

/// ```
/// use vigil::exact::{Rational, SqrtSum, Value};
/// let v = Value::from(SqrtSum::sqrt(&Rational::new(1.into(), 4.into())).unwrap());
/// assert_eq!(v.to_string(), "1/2"); // √(1/4) folds to a rational
/// assert!(v.as_k1().is_some());
/// ```
#[derive(Clone, Debug)]
pub enum Value {
    K1(SqrtSum),
    Real(Real),
}

impl Value {
    pub fn zero() -> Value {
        Value::K1(SqrtSum::zero())
    }

    pub fn one() -> Value {
        Value::K1(SqrtSum::one())
    }

    /// The value on the `Real` rung.
    pub fn to_real(&self) -> Real {
        match self {
            Value::K1(s) => Real::from_sqrt_sum(s),
            Value::Real(r) => r.clone(),
        }
    }

    /// The K1 form, when the value is held on that rung.
    pub fn as_k1(&self) -> Option<&SqrtSum> {
        match self {
            Value::K1(s) => Some(s),
            Value::Real(_) => None,
        }
    }

    pub fn sign(&self) -> Sign {
        match self {
            Value::K1(s) => s.sign(),
            Value::Real(r) => r.sign(),
        }
    }

    pub fn is_zero(&self) -> bool {
        self.sign() == Sign::Zero
    }

    /// Correctly rounded decimal (ties to even), as for the underlying rung.
    pub fn to_decimal(&self, digits: usize) -> String {
        match self {
            Value::K1(s) => s.to_decimal(digits),
            Value::Real(r) => r.to_decimal(digits),
        }
    }

    /// The smaller of two values (the first on a tie).
    pub fn min(self, other: Value) -> Value {
        if other < self {
            other
        } else {
            self
        }
    }
}

impl From<SqrtSum> for Value {
    fn from(s: SqrtSum) -> Value {
        Value::K1(s)
    }
}

impl From<Real> for Value {
    /// On the K1 rung when the expression is a sum of square roots of rationals.
    fn from(r: Real) -> Value {
        match r.to_sqrt_sum() {
            Some(s) => Value::K1(s),
            None => Value::Real(r),
        }
    }
}

impl PartialEq for Value {
    fn eq(&self, other: &Value) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Value {}

impl PartialOrd for Value {
    fn partial_cmp(&self, other: &Value) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Value {
    /// Exact: K1 against K1 stays on that rung, anything else compares on `Real`.
    fn cmp(&self, other: &Value) -> Ordering {
        match (self, other) {
            (Value::K1(a), Value::K1(b)) => a.cmp(b),
            _ => self.to_real().sub(&other.to_real()).sign().to_ordering(),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::K1(s) => s.fmt(f),
            Value::Real(r) => r.fmt(f),
        }
    }
}

//! Exact numbers: the ladder of SPEC section 2.
//!
//! - [`Rational`]: big rationals (num-rational over num-bigint).
//! - [`SqrtSum`]: `c_1 √q_1 + … + c_m √q_m`, exact zero test by folding square classes
//!   (Besicovitch), non-zero signs by interval refinement.
//! - Later rungs (`OneRoot`, `Real`) build on these.
//!
//! Every sign records how it was settled in [`stats`], so benchmarks can report the share of
//! cheap decisions.

pub mod decimal;
pub mod oneroot;
pub mod predicates;
pub mod rational;
pub mod real;
pub mod signed;
pub mod sqrtsum;
pub mod stats;
pub mod syntax;
mod tower;
pub mod value;

pub use num_bigint::BigInt;
pub use oneroot::OneRoot;
pub use real::Real;
pub use signed::{NonNegative, Positive};
pub use sqrtsum::SqrtSum;
pub use value::Value;

/// Exact rational numbers. Points of P, sample points and the speed ratio are rational.
///
/// ```
/// use vigil::exact::rational::format_rational;
/// use vigil::exact::Rational;
/// let r = Rational::new(6.into(), (-8).into());
/// assert_eq!(format_rational(&r), "-3/4"); // the syntax every exact number prints in
/// ```
pub type Rational = num_rational::BigRational;

/// The sign of an exact quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    Negative,
    Zero,
    Positive,
}

impl Sign {
    /// The sign of an integer-like value compared with zero.
    pub fn of<T: PartialOrd + Default>(v: T) -> Sign {
        let z = T::default();
        if v > z {
            Sign::Positive
        } else if v < z {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }

    pub fn from_ordering(o: std::cmp::Ordering) -> Sign {
        match o {
            std::cmp::Ordering::Less => Sign::Negative,
            std::cmp::Ordering::Equal => Sign::Zero,
            std::cmp::Ordering::Greater => Sign::Positive,
        }
    }

    pub fn to_ordering(self) -> std::cmp::Ordering {
        match self {
            Sign::Negative => std::cmp::Ordering::Less,
            Sign::Zero => std::cmp::Ordering::Equal,
            Sign::Positive => std::cmp::Ordering::Greater,
        }
    }

    /// -1, 0 or 1.
    pub fn to_i32(self) -> i32 {
        match self {
            Sign::Negative => -1,
            Sign::Zero => 0,
            Sign::Positive => 1,
        }
    }

    #[must_use]
    pub fn negate(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }

    #[must_use]
    #[allow(clippy::should_implement_trait)] // Sign is not a number; `mul` reads as the rule of signs
    pub fn mul(self, other: Sign) -> Sign {
        Sign::from_ordering((self.to_i32() * other.to_i32()).cmp(&0))
    }
}

/// Errors of exact arithmetic. Typed, never panics.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ExactError {
    #[error("division by zero")]
    DivisionByZero,
    #[error("square root of a negative number ({0})")]
    NegativeRadicand(String),
}

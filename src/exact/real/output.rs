//! `Real` output: decimals, double enclosures and approximations, and error quotes.

use super::program::Program;
use super::{tight, PrecisionLimit, Real, START_PRECISION};
use crate::exact::rational::{self};
use crate::exact::{decimal, Sign};
use num_bigint::BigInt;
use num_traits::One;
use std::cmp::Ordering;
use std::fmt;

impl Real {
    /// The value rounded to `digits` digits after the decimal point, ties to even, decided by
    /// exact comparisons with the rounding boundaries (format as in [`decimal`]). The
    /// comparisons are not recorded in [`stats`](crate::exact::stats).
    pub fn to_decimal(&self, digits: usize) -> String {
        match self.to_decimal_within(digits, u64::MAX) {
            Ok(s) => s,
            // The cap is unreachable, as in `sign`.
            Err(_) => unreachable!("uncapped decimal"),
        }
    }

    /// [`Real::to_decimal`], refining to at most `max_bits` bits.
    pub fn to_decimal_within(
        &self,
        digits: usize,
        max_bits: u64,
    ) -> Result<String, PrecisionLimit> {
        if let Some(q) = self.as_leaf() {
            return Ok(decimal::rational_to_decimal(q, digits));
        }
        let program = Program::new(&self.0);
        if self.0.sqrt_sum_form {
            if let Some(v) = program.eval_sqrt_sum() {
                return Ok(v.to_decimal(digits));
            }
        }
        let scale = decimal::pow10(digits);
        // About 3.32 bits per digit plus a margin; doubled until the estimate is within one.
        // Invariant: saturating (usize fits u64 on every supported target; `max_bits` caps it).
        let want = u64::try_from(digits)
            .unwrap_or(u64::MAX)
            .saturating_mul(4)
            .saturating_add(64);
        let mut p = want.min(max_bits);
        let (p, lo, hi, candidate) = loop {
            if let Some((lo, hi)) = program.eval(p) {
                let nl: BigInt = (&lo * &scale) >> p;
                let nh: BigInt = (&hi * &scale) >> p;
                // v 10^d lies in [nl, nh + 1), so its rounding is within one of nl + 1.
                if &nh - &nl <= BigInt::one() {
                    break (p, lo, hi, nl + 1u32);
                }
            }
            if p >= max_bits {
                return Err(PrecisionLimit {
                    limit_bits: max_bits,
                    bound_bits: program.bound_bits(),
                });
            }
            p = p.saturating_mul(2).min(max_bits);
        };
        let mut failure = None;
        let text = decimal::round_by_comparison(digits, candidate, |b| {
            // Most boundaries lie outside the interval already computed.
            let scaled = b.numer() << p;
            if &lo * b.denom() > scaled {
                return Ordering::Greater;
            }
            if &hi * b.denom() < scaled {
                return Ordering::Less;
            }
            match self.sub(&Real::leaf(b.clone())).decide(max_bits) {
                Ok((s, _)) => s.to_ordering(),
                Err(e) => {
                    failure = Some(e);
                    // Stops the rounding loop at once; the result is discarded.
                    Ordering::Equal
                }
            }
        });
        match failure {
            Some(e) => Err(e),
            None => Ok(text),
        }
    }

    /// The certified enclosure carried by the node since it was built (outward-rounded
    /// interval arithmetic over its expression, the filter of [`Real::sign`]): no refinement,
    /// possibly wide or infinite.
    pub fn enclose_cached_f64(&self) -> (f64, f64) {
        self.0.enc
    }

    /// A certified enclosure `lo <= self <= hi` by doubles, at most two ulps wide (with an
    /// infinite bound on the far side beyond the double range); exact zero gives `(0, 0)`.
    pub fn enclose_f64(&self) -> (f64, f64) {
        if let Some(q) = self.as_leaf() {
            return rational::enclose_f64(q);
        }
        if tight(self.0.enc) {
            return self.0.enc;
        }
        let program = Program::new(&self.0);
        if self.0.sqrt_sum_form {
            if let Some(v) = program.eval_sqrt_sum() {
                return v.enclose_f64();
            }
        }
        let (s, _) = self.decide_in_scope();
        if s == Sign::Zero {
            return (0.0, 0.0);
        }
        // The value is non-zero, so it lies strictly inside a two-ulp window around some
        // double and the shrinking intervals eventually fit.
        let mut p = START_PRECISION;
        loop {
            if let Some((l, u)) = program.eval(p) {
                let den = BigInt::one() << p;
                let (mut lo, _) = rational::enclose_parts(&l, &den);
                let (_, mut hi) = rational::enclose_parts(&u, &den);
                lo = lo.max(self.0.enc.0);
                hi = hi.min(self.0.enc.1);
                if s == Sign::Positive {
                    lo = lo.max(0.0);
                } else {
                    hi = hi.min(-0.0);
                }
                if tight((lo, hi)) {
                    return (lo, hi);
                }
            }
            p = p.saturating_mul(2);
        }
    }

    /// A double close to the value (for drawing only; decisions use [`Real::sign`]).
    pub fn to_f64_approx(&self) -> f64 {
        if let Some(q) = self.as_leaf() {
            return rational::to_f64_approx(q);
        }
        let (lo, hi) = self.enclose_f64();
        if lo == hi || hi.is_infinite() {
            hi
        } else if lo.is_infinite() {
            lo
        } else {
            lo / 2.0 + hi / 2.0
        }
    }

    /// The first `max_chars` characters of the display (with `…` when cut).
    pub(super) fn display_prefix(&self, max_chars: usize) -> String {
        struct Capped {
            out: String,
            left: usize,
            cut: bool,
        }
        impl fmt::Write for Capped {
            fn write_str(&mut self, s: &str) -> fmt::Result {
                for c in s.chars() {
                    if self.left == 0 {
                        self.cut = true;
                        return Err(fmt::Error);
                    }
                    self.out.push(c);
                    self.left -= 1;
                }
                Ok(())
            }
        }
        let mut w = Capped {
            out: String::new(),
            left: max_chars,
            cut: false,
        };
        // An error here only means the output was cut.
        let _ = fmt::write(&mut w, format_args!("{self}"));
        if w.cut {
            w.out.push('…');
        }
        w.out
    }
}

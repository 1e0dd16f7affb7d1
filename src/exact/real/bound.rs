//! The BFMSS separation bound of a `Program` and its rounded-up arithmetic, kept apart from
//! the evaluation.

use super::program::{Op, Program};
use num_bigint::BigUint;
use num_traits::ToPrimitive;

impl Program<'_> {
    /// BFMSS: with `u`, `l` from the rules in `proofs/separation-bound.md` and
    /// `D = 2^sqrt_count`, a non-zero value has `|E| ≥ 1 / (u^(D−1) · l) ≥ 2^-k` for the
    /// returned `k` (saturated at `u64::MAX`).
    pub(super) fn bound_bits(&self) -> u64 {
        let mut ul: Vec<(Ub, Ub)> = Vec::with_capacity(self.ins.len());
        for ins in &self.ins {
            let x = match ins.op {
                Op::Zero => (Ub::ZERO, Ub::ONE),
                Op::Leaf(n, d) => (
                    Ub::from_biguint(n.magnitude()),
                    Ub::from_biguint(d.magnitude()),
                ),
                Op::Neg(a) => ul[a],
                Op::Add(a, b) | Op::Sub(a, b) => {
                    let ((ua, la), (ub, lb)) = (ul[a], ul[b]);
                    (ua.mul(lb).add(la.mul(ub)), la.mul(lb))
                }
                Op::Mul(a, b) => {
                    let ((ua, la), (ub, lb)) = (ul[a], ul[b]);
                    (ua.mul(ub), la.mul(lb))
                }
                Op::Div(a, b) => {
                    let ((ua, la), (ub, lb)) = (ul[a], ul[b]);
                    (ua.mul(lb), la.mul(ub))
                }
                Op::Sqrt(a) => {
                    let (ua, la) = ul[a];
                    let g = ua.mul(la).sqrt();
                    if ua.at_least(la) {
                        (g, la)
                    } else {
                        (ua, g)
                    }
                }
            };
            ul.push(x);
        }
        // Invariant: `root` indexes `ins` (Program::new pushes every node it names); were it
        // missing, the bound is unknown and u64::MAX (never certifies a zero) is the safe one,
        // not a small bound that would.
        let Some(&(u, l)) = ul.get(self.root) else {
            return u64::MAX;
        };
        let d_minus_1: u128 = if self.sqrt_count >= 128 {
            u128::MAX
        } else {
            (1u128 << self.sqrt_count) - 1
        };
        let k = d_minus_1
            .saturating_mul(u128::from(u.log2_ceil()))
            .saturating_add(u128::from(l.log2_ceil()));
        // Invariant: saturating up, so the bound only grows (a larger k is still a bound).
        u64::try_from(k).unwrap_or(u64::MAX)
    }
}

/// An upper bound `m · 2^e` with a 64-bit mantissa (`m ≥ 2^63`, or `m = 0` for zero),
/// rounded up after every operation: the bound's quantities grow doubly exponentially with
/// the depth, so they are never computed exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Ub {
    pub(super) m: u64,
    pub(super) e: i64,
}

impl Ub {
    const ZERO: Ub = Ub { m: 0, e: 0 };
    pub(super) const ONE: Ub = Ub { m: 1 << 63, e: -63 };

    /// `x · 2^e` rounded up to 64 significant bits.
    pub(super) fn round_up(x: u128, e: i64) -> Ub {
        if x == 0 {
            return Ub::ZERO;
        }
        let bits = 128 - x.leading_zeros() as i64;
        if bits <= 64 {
            let shift = 64 - bits;
            // x < 2^bits, so the shifted value fits 64 bits with the top bit set.
            return Ub {
                m: (x << shift) as u64,
                e: e.saturating_sub(shift),
            };
        }
        let shift = (bits - 64) as u32;
        let lost = x & ((1u128 << shift) - 1) != 0;
        // x >> shift < 2^64.
        let m = (x >> shift) as u64;
        let e = e.saturating_add(i64::from(shift));
        match (lost, m.checked_add(1)) {
            (false, _) => Ub { m, e },
            (true, Some(m)) => Ub { m, e },
            (true, None) => Ub {
                m: 1 << 63,
                e: e.saturating_add(1),
            },
        }
    }

    pub(super) fn from_biguint(n: &BigUint) -> Ub {
        let bits = n.bits();
        if bits <= 128 {
            // Invariant: at most 128 bits, so the conversion cannot fail (and MAX rounds up).
            return Ub::round_up(n.to_u128().unwrap_or(u128::MAX), 0);
        }
        let shift = bits - 128;
        // Invariant: n >> shift has exactly 128 bits, so it fits; MAX would only round up.
        let top = (n >> shift).to_u128().unwrap_or(u128::MAX);
        let lost = n.trailing_zeros().is_some_and(|t| t < shift);
        // Invariant: saturating up keeps an upper bound (no integer has 2^63 bits in memory).
        let e = i64::try_from(shift).unwrap_or(i64::MAX);
        // n <= (top + 1) 2^shift when bits were dropped.
        match top.checked_add(u128::from(lost)) {
            Some(t) => Ub::round_up(t, e),
            None => Ub::round_up(1, e.saturating_add(128)),
        }
    }

    pub(super) fn mul(self, o: Ub) -> Ub {
        if self.m == 0 || o.m == 0 {
            return Ub::ZERO;
        }
        Ub::round_up(
            u128::from(self.m) * u128::from(o.m),
            self.e.saturating_add(o.e),
        )
    }

    pub(super) fn add(self, o: Ub) -> Ub {
        if self.m == 0 {
            return o;
        }
        if o.m == 0 {
            return self;
        }
        let (big, small) = if self.e >= o.e { (self, o) } else { (o, self) };
        // Work at exponent big.e − 63, where big's mantissa takes 127 bits.
        let base = big.e.saturating_sub(63);
        let x = u128::from(big.m) << 63;
        let diff = i128::from(small.e) - i128::from(base);
        let y = if diff >= 0 {
            // small.e <= big.e, so diff <= 63 and the shift keeps 127 bits at most.
            u128::from(small.m) << diff.min(63)
        } else if diff > -128 {
            let s = (-diff) as u32;
            let q = u128::from(small.m) >> s;
            q + u128::from(u128::from(small.m) & ((1u128 << s) - 1) != 0)
        } else {
            1
        };
        // x, y < 2^127, so the sum does not overflow.
        Ub::round_up(x + y, base)
    }

    /// `√self`, rounded up.
    pub(super) fn sqrt(self) -> Ub {
        if self.m == 0 {
            return Ub::ZERO;
        }
        // m · 2^e = (m 2^s) · 2^(e−s) with e − s even and m 2^s < 2^128.
        let s = if self.e.rem_euclid(2) == 0 { 64 } else { 63 };
        let n = u128::from(self.m) << s;
        let r = n.isqrt();
        let r = if r * r == n { r } else { r + 1 };
        Ub::round_up(r, (self.e - s).div_euclid(2))
    }

    /// Compare the represented bounds (used only to choose between two valid rules).
    pub(super) fn at_least(self, o: Ub) -> bool {
        match (self.m, o.m) {
            (_, 0) => true,
            (0, _) => false,
            _ => (self.e, self.m) >= (o.e, o.m),
        }
    }

    /// An integer `b ≥ 0` with `self ≤ 2^b`; 0 for bounds up to 1.
    pub(super) fn log2_ceil(self) -> u64 {
        if self.m == 0 {
            return 0;
        }
        // m < 2^64, so m 2^e < 2^(64+e); m = 2^63 is exactly 2^(63+e).
        let top = if self.m == 1 << 63 { 63 } else { 64 };
        let b = top + i128::from(self.e);
        // Invariant: b ≥ 0 here, so only b > u64::MAX saturates, upwards, as a ceiling must.
        u64::try_from(b.max(0)).unwrap_or(u64::MAX)
    }
}

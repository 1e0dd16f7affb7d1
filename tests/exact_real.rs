//! `Real` (exact expression DAGs with square roots) and the exact-number syntax, checked
//! against references that share no code with `src/exact/real.rs`:
//!
//! - closed-form exact zeros and tiny non-zeros whose digits come from big-integer square
//!   roots (`BigInt::sqrt`), with the stats counter that must have settled each sign;
//! - random DAGs against the `algebraics` crate (exact real algebraic numbers: signs, zero
//!   divisors, negative radicands, orderings) and against a dyadic interval evaluation at 600
//!   bits written here (signs where the interval excludes zero, correctly rounded decimals
//!   where the interval fixes the rounding, `enclose_f64` containment);
//! - identities that must come out exactly zero on random DAGs with nested roots;
//! - the textual syntax: display/parse round trips, `evaluate` reports, typed errors;
//! - `Real::from_one_root` against `OneRoot`'s own exact sign and comparison.

use std::cmp::Ordering;

use algebraics::interval_arithmetic::DyadicFractionInterval;
use algebraics::RealAlgebraicNumber as Alg;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use proptest::prelude::*;
use vigil::exact::stats::{self, MethodCounts, SignCounters};
use vigil::exact::syntax::{evaluate, parse_real, SyntaxErrorKind};
use vigil::exact::{ExactError, OneRoot, Rational, Real, Sign, SqrtSum};

// ---------------------------------------------------------------------------------------------
// Small helpers.
// ---------------------------------------------------------------------------------------------

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

fn int(n: i64) -> Real {
    Real::from_integer(n)
}

fn bigr(n: &BigInt) -> Real {
    Real::from(n.clone())
}

fn root(x: &Real) -> Real {
    x.sqrt().unwrap_or_else(|e| panic!("sqrt({x}): {e}"))
}

fn rt(n: i64) -> Real {
    root(&int(n))
}

fn pow10(k: usize) -> BigInt {
    num_traits::pow(BigInt::from(10), k)
}

fn parse(s: &str) -> Real {
    parse_real(s).unwrap_or_else(|e| panic!("{s:?}: {e}"))
}

/// The counters recorded by exactly one `sign()` call.
fn settle(x: &Real) -> (Sign, SignCounters) {
    stats::reset();
    let s = x.sign();
    (s, stats::snapshot())
}

/// Counters with one `Real` decision of the given kind and nothing else.
fn only_real(m: MethodCounts) -> SignCounters {
    SignCounters {
        real: m,
        ..SignCounters::default()
    }
}

const SEPARATION: MethodCounts = MethodCounts {
    filter: 0,
    refinement: 0,
    symbolic_zero: 0,
    separation_bound: 1,
    algebraic: 0,
};
const SYMBOLIC: MethodCounts = MethodCounts {
    filter: 0,
    refinement: 0,
    symbolic_zero: 1,
    separation_bound: 0,
    algebraic: 0,
};

/// The nearest integer to `√m` (`m ≥ 0`; never a tie, since `(2s + 1)²` is odd and `4m` even).
fn round_sqrt(m: &BigInt) -> BigInt {
    let s = m.sqrt();
    let t: BigInt = &s * 2 + 1;
    if &t * &t < m * 4 {
        s + 1
    } else {
        s
    }
}

/// The nearest integer to `√a − √b` (`a, b ≥ 0`), from square roots at 256 extra bits; panics
/// if those do not determine the rounding (they always do for the values used here).
fn round_sqrt_diff(a: &BigInt, b: &BigInt) -> BigInt {
    const K: usize = 256;
    // √a ∈ [sa, sa + 1]·2^-K, √b likewise, so the difference lies in (d − 1, d + 1)·2^-K.
    let sa = (a << (2 * K)).sqrt();
    let sb = (b << (2 * K)).sqrt();
    let d = sa - sb;
    let half = BigInt::one() << (K - 1);
    // Nearest integer of x·2^-K is floor((x + 2^(K-1)) / 2^K); both ends must agree.
    let lo: BigInt = (&d - 1 + &half) >> K;
    let hi: BigInt = (&d + 1 + &half) >> K;
    assert_eq!(lo, hi, "rounding of √a − √b not determined at {K} bits");
    lo
}

/// `n / 10^digits` in the project's decimal format: `-` only for a negative `n`, the integer
/// part, and exactly `digits` digits after the point.
fn fmt_scaled(n: &BigInt, digits: usize) -> String {
    let mut s = n.abs().to_string();
    if digits > 0 {
        while s.len() <= digits {
            s.insert(0, '0');
        }
        s.insert(s.len() - digits, '.');
    }
    if n.is_negative() {
        s.insert(0, '-');
    }
    s
}

// ---------------------------------------------------------------------------------------------
// Reference B: dyadic interval arithmetic at 600 bits (independent code).
// ---------------------------------------------------------------------------------------------

const PREC: usize = 600;

/// `lo·2^-PREC <= value <= hi·2^-PREC`.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Iv {
    lo: BigInt,
    hi: BigInt,
}

/// `ceil(x / 2^p)`.
fn ceil_shr(x: &BigInt, p: usize) -> BigInt {
    -((-x) >> p)
}

impl Iv {
    fn rational(r: &Rational) -> Iv {
        let n = r.numer() << PREC;
        let d = r.denom();
        assert!(d.is_positive());
        Iv {
            lo: n.div_floor(d),
            hi: Integer::div_ceil(&n, d),
        }
    }

    fn neg(&self) -> Iv {
        Iv {
            lo: -&self.hi,
            hi: -&self.lo,
        }
    }

    fn add(&self, o: &Iv) -> Iv {
        Iv {
            lo: &self.lo + &o.lo,
            hi: &self.hi + &o.hi,
        }
    }

    fn sub(&self, o: &Iv) -> Iv {
        self.add(&o.neg())
    }

    fn mul(&self, o: &Iv) -> Iv {
        let c = [
            &self.lo * &o.lo,
            &self.lo * &o.hi,
            &self.hi * &o.lo,
            &self.hi * &o.hi,
        ];
        let min = c.iter().min().unwrap();
        let max = c.iter().max().unwrap();
        Iv {
            lo: min >> PREC,
            hi: ceil_shr(max, PREC),
        }
    }

    /// `None` when the divisor interval contains zero.
    fn div(&self, o: &Iv) -> Option<Iv> {
        if !o.lo.is_positive() && !o.hi.is_negative() {
            return None;
        }
        let mut lo: Option<BigInt> = None;
        let mut hi: Option<BigInt> = None;
        for x in [&self.lo, &self.hi] {
            for y in [&o.lo, &o.hi] {
                let n = x << PREC;
                let f = n.div_floor(y);
                let c = Integer::div_ceil(&n, y);
                lo = Some(lo.map_or(f.clone(), |l| l.min(f)));
                hi = Some(hi.map_or(c.clone(), |h| h.max(c)));
            }
        }
        Some(Iv {
            lo: lo.unwrap(),
            hi: hi.unwrap(),
        })
    }

    /// The root of the non-negative part; `None` when the interval is entirely negative.
    fn sqrt(&self) -> Option<Iv> {
        if self.hi.is_negative() {
            return None;
        }
        let lo = if self.lo.is_positive() {
            (&self.lo << PREC).sqrt()
        } else {
            BigInt::zero()
        };
        let n = &self.hi << PREC;
        let s = n.sqrt();
        let hi = if &s * &s == n { s } else { s + 1 };
        Some(Iv { lo, hi })
    }

    /// The sign, when the interval decides it.
    fn sign(&self) -> Option<Sign> {
        if self.lo.is_positive() {
            Some(Sign::Positive)
        } else if self.hi.is_negative() {
            Some(Sign::Negative)
        } else if self.lo.is_zero() && self.hi.is_zero() {
            Some(Sign::Zero)
        } else {
            None
        }
    }

    fn contains_zero(&self) -> bool {
        !self.lo.is_positive() && !self.hi.is_negative()
    }

    /// The value rounded to `digits` decimals (ties to even), when every point of the
    /// interval rounds the same way and no end is a possible tie.
    fn decimal(&self, digits: usize) -> Option<String> {
        let scale = pow10(digits);
        let half = BigInt::one() << (PREC - 1);
        // round(x) = floor(x + 1/2) away from ties.
        let a: BigInt = &self.lo * &scale + &half;
        let b: BigInt = &self.hi * &scale + &half;
        let na: BigInt = &a >> PREC;
        let nb: BigInt = &b >> PREC;
        if na != nb || (&a - (&na << PREC)).is_zero() {
            return None;
        }
        Some(fmt_scaled(&na, digits))
    }

    /// `f ≤ value` is not refuted, and `value ≤ g` is not refuted.
    fn may_lie_within(&self, f: f64, g: f64) -> bool {
        let below = |x: f64, bound: &BigInt| -> bool {
            // x ≤ bound·2^-PREC ?
            if x == f64::NEG_INFINITY {
                return true;
            }
            if x == f64::INFINITY {
                return false;
            }
            let r = Rational::from_float(x).unwrap();
            (r.numer() << PREC) <= bound * r.denom()
        };
        let above = |x: f64, bound: &BigInt| -> bool {
            if x == f64::INFINITY {
                return true;
            }
            if x == f64::NEG_INFINITY {
                return false;
            }
            let r = Rational::from_float(x).unwrap();
            (r.numer() << PREC) >= bound * r.denom()
        };
        below(f, &self.hi) && above(g, &self.lo)
    }
}

// ---------------------------------------------------------------------------------------------
// Random DAGs.
// ---------------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug)]
enum Op {
    Leaf(i64, i64),
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    Sqrt(usize),
}

/// Raw material for a DAG: rational leaves and steps `(kind, operand, operand)`; operands pick
/// any earlier node, so sub-expressions are shared.
#[derive(Clone, Debug)]
struct Spec {
    leaves: Vec<(i64, i64)>,
    /// A non-square whose root is always among the first nodes (random small leaves are
    /// often squares, and their roots fold to rationals).
    radicand: i64,
    steps: Vec<(u8, u16, u16)>,
}

fn spec(max_leaves: usize, max_steps: usize) -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec((-9i64..=12, 1i64..=4), 1..=max_leaves),
        prop::sample::select(vec![2i64, 3, 5, 6, 7, 10, 12]),
        prop::collection::vec((0u8..11, any::<u16>(), any::<u16>()), 1..=max_steps),
    )
        .prop_map(|(leaves, radicand, steps)| Spec {
            leaves,
            radicand,
            steps,
        })
}

/// What a refused operation claimed about its operand (checked against the references).
#[derive(Clone, Copy, Debug)]
enum Claim {
    ZeroDivisor(usize),
    NegativeRadicand(usize),
}

/// A DAG built through the public API, with the interval reference alongside. A division
/// refused as `DivisionByZero` becomes a product, a square root refused as
/// `NegativeRadicand` becomes the root of the negation; both refusals are recorded as claims
/// and checked.
struct Dag {
    ops: Vec<Op>,
    reals: Vec<Real>,
    ivs: Vec<Option<Iv>>,
    depth: Vec<u32>,
    has_root: Vec<bool>,
    claims: Vec<Claim>,
}

impl Dag {
    fn build(spec: &Spec, max_depth: u32, max_sqrts: usize) -> Dag {
        let mut d = Dag {
            ops: Vec::new(),
            reals: Vec::new(),
            ivs: Vec::new(),
            depth: Vec::new(),
            has_root: Vec::new(),
            claims: Vec::new(),
        };
        for &(n, den) in &spec.leaves {
            let r = q(n, den);
            d.push(
                Op::Leaf(n, den),
                Real::from_rational(r.clone()),
                Some(Iv::rational(&r)),
            );
        }
        let r = q(spec.radicand, 1);
        d.push(
            Op::Leaf(spec.radicand, 1),
            Real::from_rational(r.clone()),
            Some(Iv::rational(&r)),
        );
        let k = d.ops.len() - 1;
        let iv = d.ivs[k].as_ref().and_then(Iv::sqrt);
        d.push(Op::Sqrt(k), root(&d.reals[k]), iv);
        let mut sqrts = 1;
        for &(kind, a, b) in &spec.steps {
            let eligible: Vec<usize> = (0..d.ops.len())
                .filter(|&i| d.depth[i] < max_depth)
                .collect();
            // The first operand is usually one of the latest nodes, so that chains grow deep.
            let mut i = if a % 4 == 0 {
                eligible[a as usize % eligible.len()]
            } else {
                eligible[eligible.len() - 1 - (a as usize / 4) % eligible.len().min(3)]
            };
            let j = eligible[b as usize % eligible.len()];
            let kind = if kind >= 6 && sqrts >= max_sqrts {
                1
            } else {
                kind
            };
            // Roots prefer arguments that contain roots already (nested radicals).
            let rooted: Vec<usize> = eligible
                .iter()
                .copied()
                .filter(|&k| d.has_root[k])
                .collect();
            if kind >= 6 && !rooted.is_empty() && b % 3 != 0 {
                i = rooted[a as usize % rooted.len()];
            }
            let (x, y) = (d.reals[i].clone(), d.reals[j].clone());
            let (xi, yi) = (d.ivs[i].clone(), d.ivs[j].clone());
            if kind >= 9 {
                // √(x·x) − x: zero for x ≥ 0, 2|x| otherwise; a nested root when x has one.
                sqrts += 1;
                let sq = x.mul(&x);
                let sqi = xi.as_ref().map(|v| v.mul(v));
                d.push(Op::Mul(i, i), sq.clone(), sqi.clone());
                let m = d.ops.len() - 1;
                let r = sq.sqrt().unwrap_or_else(|e| panic!("sqrt({sq}): {e}"));
                let ri = sqi.and_then(|v| v.sqrt());
                d.push(Op::Sqrt(m), r.clone(), ri.clone());
                let k = d.ops.len() - 1;
                d.push(
                    Op::Sub(k, i),
                    r.sub(&x),
                    both(ri, xi).map(|(a, b)| a.sub(&b)),
                );
                continue;
            }
            match kind {
                0 => d.push(Op::Neg(i), x.neg(), xi.map(|v| v.neg())),
                1 | 2 => d.push(
                    Op::Add(i, j),
                    x.add(&y),
                    both(xi, yi).map(|(a, b)| a.add(&b)),
                ),
                3 => d.push(
                    Op::Sub(i, j),
                    x.sub(&y),
                    both(xi, yi).map(|(a, b)| a.sub(&b)),
                ),
                4 => d.push(
                    Op::Mul(i, j),
                    x.mul(&y),
                    both(xi, yi).map(|(a, b)| a.mul(&b)),
                ),
                5 => match x.div(&y) {
                    Ok(r) => {
                        if let Some(v) = &yi {
                            assert_ne!(v.sign(), Some(Sign::Zero), "divided by an exact 0: {y}");
                        }
                        let iv = both(xi, yi).and_then(|(a, b)| a.div(&b));
                        d.push(Op::Div(i, j), r, iv);
                    }
                    Err(ExactError::DivisionByZero) => {
                        if let Some(v) = &yi {
                            assert!(v.contains_zero(), "{y} refused as a zero divisor, {v:?}");
                        }
                        d.claims.push(Claim::ZeroDivisor(j));
                        d.push(
                            Op::Mul(i, j),
                            x.mul(&y),
                            both(xi, yi).map(|(a, b)| a.mul(&b)),
                        );
                    }
                    Err(e) => panic!("{x} / {y}: {e}"),
                },
                _ => {
                    sqrts += 1;
                    match x.sqrt() {
                        Ok(r) => {
                            if let Some(v) = &xi {
                                assert!(!v.hi.is_negative(), "sqrt of negative {x} accepted");
                            }
                            d.push(Op::Sqrt(i), r, xi.and_then(|v| v.sqrt()));
                        }
                        Err(ExactError::NegativeRadicand(text)) => {
                            if let Some(v) = &xi {
                                assert!(v.lo.is_negative(), "{x} refused as negative, {v:?}");
                            }
                            assert!(!text.is_empty());
                            d.claims.push(Claim::NegativeRadicand(i));
                            let n = x.neg();
                            let r = n.sqrt().unwrap_or_else(|e| panic!("sqrt(-({x})): {e}"));
                            let ni = xi.map(|v| v.neg());
                            d.push(Op::Neg(i), n, ni.clone());
                            let k = d.ops.len() - 1;
                            d.push(Op::Sqrt(k), r, ni.and_then(|v| v.sqrt()));
                        }
                        Err(e) => panic!("sqrt({x}): {e}"),
                    }
                }
            }
        }
        // A rational root (all leaves, or roots of squares) tests little: add the latest node
        // with a root, when there is one.
        let last = d.ops.len() - 1;
        if d.reals[last].as_rational().is_some() {
            if let Some(k) = (0..last).rev().find(|&k| d.has_root[k]) {
                let r = d.reals[last].add(&d.reals[k]);
                let iv = both(d.ivs[last].clone(), d.ivs[k].clone()).map(|(a, b)| a.add(&b));
                d.push(Op::Add(last, k), r, iv);
            }
        }
        d
    }

    fn push(&mut self, op: Op, r: Real, iv: Option<Iv>) {
        let depth = match op {
            Op::Leaf(..) => 0,
            // A negation does not count: it costs nothing in any reference.
            Op::Neg(a) => self.depth[a],
            Op::Sqrt(a) => self.depth[a] + 1,
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => {
                self.depth[a].max(self.depth[b]) + 1
            }
        };
        let has_root = match op {
            Op::Leaf(..) => false,
            Op::Sqrt(_) => true,
            Op::Neg(a) => self.has_root[a],
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => {
                self.has_root[a] || self.has_root[b]
            }
        };
        self.has_root.push(has_root);
        self.ops.push(op);
        self.reals.push(r);
        self.ivs.push(iv);
        self.depth.push(depth);
    }

    fn root(&self) -> &Real {
        self.reals.last().unwrap()
    }

    fn root_iv(&self) -> Option<&Iv> {
        self.ivs.last().unwrap().as_ref()
    }
}

fn both<A, B>(a: Option<A>, b: Option<B>) -> Option<(A, B)> {
    Some((a?, b?))
}

/// The DAG rebuilt from its operations alone (fresh nodes, nothing cached).
fn realize(ops: &[Op]) -> Real {
    let mut v: Vec<Real> = Vec::with_capacity(ops.len());
    for op in ops {
        let x = match *op {
            Op::Leaf(n, d) => Real::from_rational(q(n, d)),
            Op::Neg(a) => v[a].neg(),
            Op::Add(a, b) => &v[a] + &v[b],
            Op::Sub(a, b) => &v[a] - &v[b],
            Op::Mul(a, b) => &v[a] * &v[b],
            Op::Div(a, b) => v[a].div(&v[b]).unwrap(),
            Op::Sqrt(a) => root(&v[a]),
        };
        v.push(x);
    }
    v.pop().unwrap()
}

// ---------------------------------------------------------------------------------------------
// Reference A: the `algebraics` crate.
// ---------------------------------------------------------------------------------------------

fn alg_rational(n: i64, d: i64) -> Alg {
    Alg::from(num_rational::Ratio::new(BigInt::from(n), BigInt::from(d)))
}

fn alg_sign(x: &Alg) -> Sign {
    Sign::from_ordering(x.cmp_with_zero())
}

/// Bits kept from the interval reference when narrowing (smaller ends keep `algebraics` fast;
/// 600-bit ends made the test ten times slower).
const TIGHT_BITS: usize = 128;

/// Narrow the isolating interval of `x` to its intersection with the (independent, rigorous)
/// interval reference.
///
/// This works around a bug of `algebraics` 0.3: its root selection (`select_root`) returns an
/// end of the current interval as soon as *any* factor of the resultant vanishes there. For
/// `√(1/2) + √(1/2)` the operands' intervals are `[0, 3]`, the sum's is `[0, 6]`, and the
/// resultant also has the root `√(1/2) − √(1/2) = 0`, so the crate answers `0`. Intervals
/// with 128-bit ends are not hit by such small rational roots (in practice; a spurious root
/// exactly at such an end would show up as a disagreement, not pass silently). The
/// intersection contains the number (both intervals are sound) and no other root (the old
/// interval isolated it).
fn tighten(x: Alg, iv: Option<&Iv>) -> Alg {
    let Some(iv) = iv else {
        return x;
    };
    if x.is_rational() {
        return x;
    }
    // The reference rounded outwards to TIGHT_BITS: ends with small denominators make the
    // crate's polynomial evaluations cheaper.
    let (rlo, rhi) = (
        &iv.lo >> (PREC - TIGHT_BITS),
        ceil_shr(&iv.hi, PREC - TIGHT_BITS),
    );
    let (lo, hi, d) = x.interval().clone().destructure();
    let e = d.max(TIGHT_BITS);
    let (lo, hi) = (lo << (e - d), hi << (e - d));
    let (rlo, rhi) = (rlo << (e - TIGHT_BITS), rhi << (e - TIGHT_BITS));
    let (lo, hi) = (lo.max(rlo), hi.min(rhi));
    assert!(lo <= hi, "the references disagree: {x:?} vs {iv:?}");
    Alg::new_unchecked(
        x.minimal_polynomial().clone(),
        DyadicFractionInterval::new(lo, hi, e),
    )
}

#[test]
fn algebraics_workaround_is_needed_and_works() {
    let half = alg_rational(1, 2);
    let h = half.checked_pow((1, 2)).unwrap();
    // The crate's own answer is wrong (if this starts failing, the bug was fixed upstream).
    assert_eq!((&h + &h).cmp_with_zero(), Ordering::Equal);
    let iv = Iv::rational(&q(1, 2)).sqrt();
    let h = tighten(h, iv.as_ref());
    assert_eq!((&h + &h).cmp_with_zero(), Ordering::Greater);
    assert_eq!(&h + &h, alg_rational(2, 1).checked_pow((1, 2)).unwrap());
}

/// The largest degree the `algebraics` reference is asked to reach: its cost (resultants,
/// factoring) grows steeply with the degree.
const MAX_DEGREE: usize = 8;

/// A bound on the degree of `a ∘ b` for `∘` in `+ − × ÷`.
fn degree_bound(a: &Alg, b: &Alg) -> usize {
    if a.is_rational() || b.is_rational() {
        a.degree().max(b.degree())
    } else {
        a.degree() * b.degree()
    }
}

/// Every node of the DAG as an exact real algebraic number; `None` when some node could
/// exceed [`MAX_DEGREE`].
fn algebraic(d: &Dag) -> Option<Vec<Alg>> {
    let mut v: Vec<Alg> = Vec::with_capacity(d.ops.len());
    for (op, iv) in d.ops.iter().zip(&d.ivs) {
        let bound = match *op {
            Op::Leaf(..) => 1,
            Op::Neg(a) => v[a].degree(),
            Op::Sqrt(a) => 2 * v[a].degree(),
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => {
                degree_bound(&v[a], &v[b])
            }
        };
        if bound > MAX_DEGREE {
            return None;
        }
        let x = match *op {
            Op::Leaf(n, d) => alg_rational(n, d),
            Op::Neg(a) => -&v[a],
            Op::Add(a, b) => &v[a] + &v[b],
            Op::Sub(a, b) => &v[a] - &v[b],
            Op::Mul(a, b) => &v[a] * &v[b],
            Op::Div(a, b) => {
                assert!(!v[b].is_zero(), "Real divided by an exact zero");
                &v[a] / &v[b]
            }
            Op::Sqrt(a) => {
                assert!(
                    !v[a].is_negative(),
                    "Real took the root of a negative number"
                );
                v[a].checked_pow((1, 2)).unwrap()
            }
        };
        v.push(tighten(x, iv.as_ref()));
    }
    Some(v)
}

// ---------------------------------------------------------------------------------------------
// 1. Exact zeros, and which rung settled them.
// ---------------------------------------------------------------------------------------------

#[test]
fn denesting_zero_is_certified_by_the_separation_bound() {
    // √(3 + 2√2) − 1 − √2 = 0: the root of a non-rational radicand has no SqrtSum form.
    let x = root(&(int(3) + int(2) * rt(2))) - int(1) - rt(2);
    assert_eq!(settle(&x), (Sign::Zero, only_real(SEPARATION)));
    // The same through the syntax.
    let y = parse("sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)");
    assert_eq!(settle(&y), (Sign::Zero, only_real(SEPARATION)));
    assert!(y.is_zero());
    assert_eq!(y.to_decimal(30), fmt_scaled(&BigInt::zero(), 30));
}

#[test]
fn golden_ratio_zero_is_symbolic() {
    // φ = (1 + √5)/2: the only divisor is the rational 2 and the only radicand is 5, so the
    // DAG is in SqrtSum form and exact evaluation folds φ² − φ − 1 to no terms. Neither the
    // filter (the interval straddles 0) nor refinement is involved, and a SqrtSum zero test
    // is free (no SqrtSum sign is recorded).
    let phi = (int(1) + rt(5)).div(&int(2)).unwrap();
    let x = &phi * &phi - &phi - int(1);
    assert_eq!(settle(&x), (Sign::Zero, only_real(SYMBOLIC)));
    let y = parse("((1 + sqrt(5))/2)*((1 + sqrt(5))/2) - (1 + sqrt(5))/2 - 1");
    assert_eq!(settle(&y), (Sign::Zero, only_real(SYMBOLIC)));
    // φ itself is decided by the filter. 1/φ = φ − 1, but 1/φ divides by a root, which
    // leaves SqrtSum form, so that zero needs the separation bound.
    assert_eq!(
        settle(&phi),
        (
            Sign::Positive,
            only_real(MethodCounts {
                filter: 1,
                ..MethodCounts::default()
            })
        )
    );
    let inv = int(1).div(&phi).unwrap() - (&phi - int(1));
    assert_eq!(settle(&inv), (Sign::Zero, only_real(SEPARATION)));
}

#[test]
fn squares_of_roots_of_huge_non_squares_are_symbolic_zeros() {
    let a60 = pow10(60) + 7u32;
    let a200 = pow10(199) * 3u32 + 12_345u32;
    for a in [a60, a200] {
        // Independent check that a is not a square (otherwise √a would fold to a leaf).
        let s = a.sqrt();
        assert_ne!(&s * &s, a);
        let ra = bigr(&a);
        let r = root(&ra);
        let x = &r * &r - &ra;
        // The double interval of √a·√a − a is ~10^(digits − 16) wide: no filter decision.
        assert_eq!(settle(&x), (Sign::Zero, only_real(SYMBOLIC)));
        // √a built twice (two nodes) is the same radical.
        let y = root(&ra) * root(&ra) - &ra;
        assert_eq!(settle(&y), (Sign::Zero, only_real(SYMBOLIC)));
        // One more than a: exactly 1 below, decided exactly (SqrtSum sign recorded too).
        let z = &r * &r - (&ra + int(1));
        let (sign, c) = settle(&z);
        assert_eq!(sign, Sign::Negative);
        assert_eq!(c.real.total(), 1);
        assert_eq!(
            c.real.symbolic_zero + c.real.separation_bound + c.real.algebraic,
            0
        );
        assert_eq!(c.sqrt_sum.total(), 1, "{c:?}");
        // The square root to 10 decimals, against BigInt::sqrt.
        let want = fmt_scaled(&round_sqrt(&(&a * pow10(20))), 10);
        assert_eq!(r.to_decimal(10), want);
    }
}

#[test]
fn square_of_a_sum_of_roots_is_a_symbolic_zero() {
    let x = (rt(2) + rt(3)) * (rt(2) + rt(3)) - int(5) - int(2) * rt(6);
    assert_eq!(settle(&x), (Sign::Zero, only_real(SYMBOLIC)));
    let y = parse("(sqrt(2) + sqrt(3))*(sqrt(2) + sqrt(3)) - 5 - 2*sqrt(6)");
    assert_eq!(settle(&y), (Sign::Zero, only_real(SYMBOLIC)));
}

#[test]
fn nested_radical_zeros_need_the_separation_bound() {
    let cases = [
        root(&(int(5) + int(2) * rt(6))) - rt(2) - rt(3),
        root(&(rt(2) + int(1))) * root(&(rt(2) - int(1))) - int(1),
        // √(√2 + 1)·√(√2 − 1) is 1 and so is its square: (√(√2+1)√(√2−1))² − 1.
        {
            let p = root(&(rt(2) + int(1))) * root(&(rt(2) - int(1)));
            &p * &p - int(1)
        },
        // √(a + b + 2√(ab)) = √a + √b with large a, b.
        {
            let (a, b) = (int(1_000_003), int(999_983));
            root(&(&a + &b + int(2) * root(&(&a * &b)))) - root(&a) - root(&b)
        },
        // √(√(5 + 2√6)) = √(√2 + √3), two levels deep.
        root(&root(&(int(5) + int(2) * rt(6)))) - root(&(rt(2) + rt(3))),
    ];
    for x in &cases {
        assert_eq!(settle(x), (Sign::Zero, only_real(SEPARATION)), "{x}");
        // Asking again returns the cached answer and records it again.
        assert_eq!(settle(x), (Sign::Zero, only_real(SEPARATION)), "{x}");
    }
    // Perturbed by ±10^-30 the same expressions are non-zero, decided by refinement.
    let eps = Real::from_rational(Rational::new(BigInt::one(), pow10(30)));
    for x in &cases {
        let (s, c) = settle(&(x + &eps));
        assert_eq!(s, Sign::Positive, "{x} + eps");
        assert_eq!(c.real.refinement, 1, "{x} + eps: {c:?}");
        assert_eq!(settle(&(x - &eps)).0, Sign::Negative, "{x} - eps");
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Tiny non-zeros of both signs.
// ---------------------------------------------------------------------------------------------

#[test]
fn root_two_minus_its_forty_digit_truncation() {
    let p = (pow10(80) * 2u32).sqrt(); // floor(√2·10^40)
    let scale = pow10(40);
    let below = Real::from_rational(Rational::new(p.clone(), scale.clone()));
    let above = Real::from_rational(Rational::new(&p + 1, scale.clone()));
    let pos = rt(2) - &below;
    let neg = rt(2) - &above;
    assert_eq!(pos.sign(), Sign::Positive);
    assert_eq!(neg.sign(), Sign::Negative);
    assert!(rt(2) > below && rt(2) < above);
    // 10^45·(√2 − p/10^40) = √(2·10^90) − p·10^5, and subtracting an integer commutes with
    // rounding.
    let n = round_sqrt(&(pow10(90) * 2));
    let p5 = &p * pow10(5);
    assert_eq!(pos.to_decimal(45), fmt_scaled(&(&n - &p5), 45));
    assert_eq!(neg.to_decimal(45), fmt_scaled(&(&n - &p5 - pow10(5)), 45));
    let forty_zeros = format!("0.{}", "0".repeat(40));
    assert!(pos.to_decimal(45).starts_with(&forty_zeros));
    assert!(neg.to_decimal(45).starts_with(&format!("-{forty_zeros}")));
    // At 39 digits both round to zero, printed without a sign.
    assert_eq!(neg.to_decimal(39), fmt_scaled(&BigInt::zero(), 39));

    // The same non-zeros behind a nested root, so that no SqrtSum form exists:
    // √(3 + 2√2) − 1 = √2 exactly.
    let nested = root(&(int(3) + int(2) * rt(2))) - int(1);
    let pos = &nested - &below;
    let neg = &nested - &above;
    assert!(
        pos.try_sign_within(64).is_err(),
        "10^-41 cannot be seen at 64 bits"
    );
    assert_eq!(pos.try_sign_within(1000), Ok(Sign::Positive));
    assert_eq!(neg.sign(), Sign::Negative);
    assert_eq!(pos.to_decimal(45), fmt_scaled(&(&n - &p5), 45));
    assert_eq!(neg.to_decimal(45), fmt_scaled(&(&n - &p5 - pow10(5)), 45));
}

#[test]
fn tiny_differences_behind_a_divisor_with_a_nested_root() {
    // 1/(√(3 + 2√2) − 1) = 1/√2, against floor and ceiling of √(1/2)·10^40 = √(5·10^79).
    let p: BigInt = (pow10(79) * 5u32).sqrt();
    let scale = pow10(40);
    let below = Real::from_rational(Rational::new(p.clone(), scale.clone()));
    let above = Real::from_rational(Rational::new(&p + 1, scale));
    let d = root(&(int(3) + int(2) * rt(2))) - int(1);
    let v = int(1).div(&d).unwrap();
    let w = int(-1).div(&d).unwrap(); // −1/√2, a negative numerator
    let n = round_sqrt(&(pow10(89) * 5u32)); // round(√(1/2)·10^45)
    let p5 = &p * pow10(5);
    let cases = [
        (&v - &below, Sign::Positive, &n - &p5),
        (&v - &above, Sign::Negative, &n - &p5 - pow10(5)),
        (&w + &below, Sign::Negative, -(&n - &p5)),
        (&w + &above, Sign::Positive, -(&n - &p5 - pow10(5))),
    ];
    for (x, sign, digits) in cases {
        assert_eq!(x.sign(), sign, "{x}");
        assert_eq!(x.to_decimal(45), fmt_scaled(&digits, 45), "{x}");
    }
    // The quotient itself, to 45 digits.
    assert_eq!(v.to_decimal(45), fmt_scaled(&n, 45));
    assert_eq!(w.to_decimal(45), fmt_scaled(&-&n, 45));
}

#[test]
fn root_of_square_plus_epsilon_minus_itself() {
    // x = X integer and x = X·√2, ε = 10^-30: √(x² ± ε) − x ≈ ±ε/(2x) ≈ 10^-40.
    let x_int = pow10(10);
    let eps = Real::from_rational(Rational::new(BigInt::one(), pow10(30)));
    // 10^45·√(x² + s·ε) = √(10^90·x² + s·10^60), and 10^45·x = √(10^90·x²).
    let cases: Vec<(Real, BigInt)> = vec![
        (bigr(&x_int), &x_int * &x_int),
        (bigr(&x_int) * rt(2), &x_int * &x_int * 2),
    ];
    for (x, x2) in cases {
        let b = &x2 * pow10(90);
        for s in [1i64, -1] {
            let arg = &x * &x + &eps * int(s);
            let v = root(&arg) - &x;
            let want_sign = if s > 0 {
                Sign::Positive
            } else {
                Sign::Negative
            };
            assert_eq!(v.sign(), want_sign, "{v}");
            assert_eq!((-&v).sign(), want_sign.negate());
            let a = &b + pow10(60) * s;
            let n = round_sqrt_diff(&a, &b);
            // ε/(2x) is at least 3·10^-41: five or more significant digits at 45 decimals.
            assert!(n.abs() > BigInt::from(10_000), "{n}");
            assert_eq!(v.to_decimal(45), fmt_scaled(&n, 45), "{v}");
            assert_eq!((-&v).to_decimal(45), fmt_scaled(&-&n, 45), "-({v})");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Random DAGs against the references.
// ---------------------------------------------------------------------------------------------

/// Signs, decimals, enclosures and the comparison of two DAGs against the interval reference.
fn check_against_intervals(x: &Dag, y: &Dag) {
    for d in [x, y] {
        let r = d.root();
        let s = r.sign();
        if let Some(iv) = d.root_iv() {
            if let Some(want) = iv.sign() {
                assert_eq!(s, want, "sign of {r}");
            }
            if let Some(want) = iv.decimal(20) {
                assert_eq!(r.to_decimal(20), want, "decimal of {r}");
            }
            let (lo, hi) = r.enclose_f64();
            assert!(lo <= hi, "{r}: ({lo}, {hi})");
            assert!(iv.may_lie_within(lo, hi), "{r}: ({lo}, {hi}) misses {iv:?}");
            if lo.is_finite() && hi.is_finite() {
                assert!(hi <= lo.next_up().next_up(), "{r}: ({lo}, {hi}) too wide");
            }
            let f = r.to_f64_approx();
            assert!(lo <= f && f <= hi);
            if s == Sign::Zero {
                assert_eq!((lo, hi), (0.0, 0.0), "{r}");
            }
        }
    }
    let (a, b) = (x.root(), y.root());
    let ab = a.cmp(b);
    assert_eq!(b.cmp(a), ab.reverse(), "antisymmetry for {a} vs {b}");
    assert_eq!(Sign::from_ordering(ab), (a - b).sign());
    assert_eq!(a == b, ab == Ordering::Equal);
    if let (Some(u), Some(v)) = (x.root_iv(), y.root_iv()) {
        if let Some(want) = u.sub(v).sign() {
            assert_eq!(Sign::from_ordering(ab), want, "{a} vs {b}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn random_dags_agree_with_interval_reference(sx in spec(4, 8), sy in spec(4, 8)) {
        let x = Dag::build(&sx, 4, 4);
        let y = Dag::build(&sy, 4, 4);
        check_against_intervals(&x, &y);
        // Every node's sign, where the reference decides it.
        for (r, iv) in x.reals.iter().zip(&x.ivs) {
            if let Some(want) = iv.as_ref().and_then(Iv::sign) {
                prop_assert_eq!(r.sign(), want, "{}", r);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_dags_agree_with_algebraics(sx in spec(3, 5), sy in spec(3, 5)) {
        let x = Dag::build(&sx, 3, 3);
        let y = Dag::build(&sy, 3, 3);
        let (ax, ay) = (algebraic(&x), algebraic(&y));
        // Too expensive for the reference: proptest draws another case (and fails the test
        // if it has to reject too many).
        prop_assume!(ax.is_some() && ay.is_some());
        let (ax, ay) = (ax.unwrap(), ay.unwrap());
        for (d, a) in [(&x, &ax), (&y, &ay)] {
            for (r, v) in d.reals.iter().zip(a) {
                prop_assert_eq!(r.sign(), alg_sign(v), "{}", r);
            }
            for c in &d.claims {
                match *c {
                    Claim::ZeroDivisor(j) => prop_assert!(a[j].is_zero(), "{}", d.reals[j]),
                    Claim::NegativeRadicand(i) => {
                        prop_assert!(a[i].is_negative(), "{}", d.reals[i])
                    }
                }
            }
        }
        let (a, b) = (x.root(), y.root());
        let (va, vb) = (ax.last().unwrap(), ay.last().unwrap());
        if degree_bound(va, vb) <= 2 * MAX_DEGREE {
            let want = alg_sign(&(va - vb)).to_ordering();
            prop_assert_eq!(a.cmp(b), want, "{} vs {}", a, b);
            prop_assert_eq!(b.cmp(a), want.reverse());
            prop_assert_eq!(a == b, want == Ordering::Equal);
            prop_assert_eq!((a + b).sign(), alg_sign(&(va + vb)), "{} + {}", a, b);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// 4. Identities that must be exactly zero.
// ---------------------------------------------------------------------------------------------

fn assert_exact_zero(x: &Real, what: &str) {
    let (s, c) = settle(x);
    assert_eq!(s, Sign::Zero, "{what}: {x}");
    // A zero is never a filter or refinement decision.
    assert_eq!(c.real.filter + c.real.refinement, 0, "{what}: {c:?}");
    assert_eq!(
        c.real.symbolic_zero + c.real.separation_bound + c.real.algebraic,
        1,
        "{what}: {c:?}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn identities_vanish_exactly(sx in spec(3, 6), sy in spec(3, 6)) {
        let dx = Dag::build(&sx, 3, 3);
        let dy = Dag::build(&sy, 3, 3);
        let (x, y) = (dx.root(), dy.root());
        assert_exact_zero(&(x + y - y - x), "x + y - y - x");
        // Built from scratch: the same value from distinct nodes.
        let x2 = realize(&dx.ops);
        assert_exact_zero(&(x - &x2), "x - x'");
        assert_exact_zero(&(x + y - (y + &x2)), "x + y - (y + x')");
        assert_exact_zero(&(root(&(x * x)) - x.abs()), "sqrt(x*x) - |x|");
        assert_exact_zero(&(root(&(x * &x2)) - x2.abs()), "sqrt(x*x') - |x'|");
        assert_exact_zero(
            &((x + y) * (x - y) - (x * x - y * y)),
            "(x + y)(x - y) - (x² - y²)",
        );
        if !y.is_zero() {
            assert_exact_zero(&(x.div(y).unwrap() * y - x), "(x / y)·y - x");
        } else {
            prop_assert_eq!(x.div(y).unwrap_err(), ExactError::DivisionByZero);
        }
        match x.sign() {
            Sign::Positive => {
                let r = root(x);
                assert_exact_zero(&(&r * &r - x), "sqrt(x)·sqrt(x) - x");
                assert_exact_zero(&(root(x) * root(&x2) - x), "sqrt(x)·sqrt(x') - x");
            }
            Sign::Negative => prop_assert!(matches!(
                x.sqrt(),
                Err(ExactError::NegativeRadicand(_))
            )),
            Sign::Zero => prop_assert!(root(x).is_zero()),
        }
        // abs agrees with the interval reference where it decides.
        if let Some(s) = dx.root_iv().and_then(Iv::sign) {
            prop_assert_eq!(x.abs().sign(), if s == Sign::Zero { Sign::Zero } else { Sign::Positive });
        }
    }

    #[test]
    fn denesting_identities_and_their_perturbations(
        a in (1i64..=400, 1i64..=9),
        b in (1i64..=400, 1i64..=9),
        delta_exp in 20usize..60,
        up in any::<bool>(),
    ) {
        // √(a + b + 2√(ab)) = √a + √b for rationals a, b > 0.
        let (a, b) = (Real::from_rational(q(a.0, a.1)), Real::from_rational(q(b.0, b.1)));
        let lhs = |extra: &Real| root(&(&a + &b + int(2) * root(&(&a * &b)) + extra));
        let rhs = root(&a) + root(&b);
        assert_exact_zero(&(lhs(&Real::zero()) - &rhs), "denesting");
        // A perturbation of ±10^-k inside the outer root moves the value by about
        // ±10^-k / (2(√a + √b)): the sign follows the perturbation.
        let d = Real::from_rational(Rational::new(BigInt::one(), pow10(delta_exp)));
        let d = if up { d } else { -d };
        let want = if up { Sign::Positive } else { Sign::Negative };
        prop_assert_eq!((lhs(&d) - &rhs).sign(), want);
    }
}

// ---------------------------------------------------------------------------------------------
// 5. The syntax.
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn display_parses_back_exactly(sx in spec(4, 8)) {
        let d = Dag::build(&sx, 4, 4);
        for x in &d.reals {
            let text = x.to_string();
            let y = parse_real(&text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            prop_assert!(&y == x, "{} read back as {}", text, y);
            // The parsed DAG may differ in shape (`a*1/3` reads as `(a*1)/3 = a/3`), but one
            // round trip reaches a fixed point of print ∘ parse.
            let t2 = y.to_string();
            let z = parse_real(&t2).unwrap_or_else(|e| panic!("{t2:?}: {e}"));
            prop_assert_eq!(z.to_string(), t2.clone());
            prop_assert!(&z == x, "{} read back as {}", t2, z);
        }
    }
}

#[test]
fn evaluate_reports_as_json() {
    // √2 to 30 digits from BigInt::sqrt.
    let want = fmt_scaled(&round_sqrt(&(pow10(60) * 2)), 30);
    let r = evaluate("sqrt(2)", 30).unwrap();
    assert_eq!(
        (r.sign, r.zero, r.decimal.as_str()),
        (1, false, want.as_str())
    );
    assert_eq!(
        vigil::output::document("exact", &r),
        format!("{{\"schema\":\"vigil/1\",\"command\":\"exact\",\"sign\":1,\"zero\":false,\"decimal\":\"{want}\"}}\n")
    );
    let cases = [
        // φ² − φ − 1
        (
            "((1 + sqrt(5))/2)*((1 + sqrt(5))/2) - (1 + sqrt(5))/2 - 1",
            10,
            0,
            "0.0000000000",
        ),
        ("sqrt(5 + 2*sqrt(6)) - sqrt(2) - sqrt(3)", 4, 0, "0.0000"),
        ("1 - sqrt(2)", 5, -1, "-0.41421"),
        // Ties to even through a nested root: √(3 + 2√2) − √2 = 1 exactly.
        ("sqrt(3 + 2*sqrt(2)) - sqrt(2) - 7/8", 2, 1, "0.12"),
        ("sqrt(3 + 2*sqrt(2)) - sqrt(2) - 5/8", 2, 1, "0.38"),
        ("sqrt(3 + 2*sqrt(2)) - sqrt(2) - 1 - 1/8", 2, -1, "-0.12"),
        ("sqrt(3 + 2*sqrt(2)) - sqrt(2) - 5/2", 0, -1, "-2"),
        // Tiny values round to an unsigned zero.
        (
            "sqrt(2) - 1.4142135623730950488016887242096980785696",
            5,
            1,
            "0.00000",
        ),
        (
            "sqrt(2) - 1.4142135623730950488016887242096980785697",
            5,
            -1,
            "0.00000",
        ),
        ("-3", 0, -1, "-3"),
        ("0.5 - 1/2", 1, 0, "0.0"),
    ];
    for (expr, digits, sign, decimal) in cases {
        let r = evaluate(expr, digits).unwrap_or_else(|e| panic!("{expr}: {e}"));
        assert_eq!(
            (r.sign, r.zero, r.decimal.as_str()),
            (sign, sign == 0, decimal),
            "{expr}"
        );
        // The JSON is valid and says the same as the serde serialisation of the report.
        let mut parsed: serde_json::Value =
            serde_json::from_str(&vigil::output::document("exact", &r)).unwrap();
        assert_eq!(parsed["schema"], "vigil/1");
        assert_eq!(parsed["command"], "exact");
        let o = parsed.as_object_mut().unwrap();
        o.remove("schema");
        o.remove("command");
        assert_eq!(parsed, serde_json::to_value(&r).unwrap(), "{expr}");
        assert_eq!(parsed["decimal"], decimal);
        assert_eq!(parsed["zero"], sign == 0);
    }
    // The 40-digit constants above: floor and ceiling of √2·10^40.
    let p = (pow10(80) * 2u32).sqrt();
    assert_eq!(p.to_string(), "14142135623730950488016887242096980785696");
}

#[test]
fn syntax_errors_are_typed() {
    let cases: [(&str, SyntaxErrorKind, usize); 14] = [
        ("1/0", SyntaxErrorKind::DivisionByZero, 1),
        ("2 * (1 / (3 - 3))", SyntaxErrorKind::DivisionByZero, 7),
        (
            "1/(sqrt(2)*sqrt(2) - 2)",
            SyntaxErrorKind::DivisionByZero,
            1,
        ),
        (
            "1/(sqrt(5 + 2*sqrt(6)) - sqrt(2) - sqrt(3))",
            SyntaxErrorKind::DivisionByZero,
            1,
        ),
        (
            "1/(sqrt(sqrt(2)+1)*sqrt(sqrt(2)-1) - 1)",
            SyntaxErrorKind::DivisionByZero,
            1,
        ),
        ("sqrt(-1)", SyntaxErrorKind::NegativeRadicand, 0),
        (
            "1 + sqrt(sqrt(2) - 1.5)",
            SyntaxErrorKind::NegativeRadicand,
            4,
        ),
        (
            "sqrt(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2) - 1/10)",
            SyntaxErrorKind::NegativeRadicand,
            0,
        ),
        ("1 +", SyntaxErrorKind::ExpectedNumber, 3),
        ("(1 + 2", SyntaxErrorKind::ExpectedCloseParen, 6),
        ("sqrt 2", SyntaxErrorKind::ExpectedOpenParen, 5),
        ("2..5", SyntaxErrorKind::ExpectedDigit, 2),
        ("pi", SyntaxErrorKind::UnknownName("pi".into()), 0),
        ("1 2", SyntaxErrorKind::Unexpected('2'), 2),
    ];
    for (text, kind, position) in cases {
        let e = parse_real(text).map(|v| v.to_string()).unwrap_err();
        assert_eq!(
            (e.kind.clone(), e.position),
            (kind, position),
            "{text:?}: {e}"
        );
        // evaluate reports the same error.
        assert_eq!(evaluate(text, 3).unwrap_err(), e, "{text:?}");
    }
    assert_eq!(parse_real("").unwrap_err().kind, SyntaxErrorKind::Empty);
    assert_eq!(
        parse_real("√2").unwrap_err().kind,
        SyntaxErrorKind::Unexpected('√')
    );
    // The zero radicand is fine: sqrt(0) = 0, also when the zero needs the separation bound.
    assert!(parse("sqrt(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2))").is_zero());
    // The API refuses the same things with ExactError.
    let zero = root(&(int(5) + int(2) * rt(6))) - rt(2) - rt(3);
    assert_eq!(int(1).div(&zero).unwrap_err(), ExactError::DivisionByZero);
    assert!(matches!(
        (rt(2) - Real::from_rational(q(3, 2))).sqrt(),
        Err(ExactError::NegativeRadicand(_))
    ));
}

// ---------------------------------------------------------------------------------------------
// 6. OneRoot → Real.
// ---------------------------------------------------------------------------------------------

/// `c0 + c1·√r` with small rationals and a small radicand, as a SqrtSum and as an interval.
#[derive(Clone, Copy, Debug)]
struct SsSpec {
    c0: (i64, i64),
    c1: (i64, i64),
    r: i64,
}

impl SsSpec {
    fn sqrt_sum(&self) -> SqrtSum {
        SqrtSum::from_rational(q(self.c0.0, self.c0.1))
            + SqrtSum::sqrt(&q(self.r, 1))
                .unwrap()
                .mul_rational(&q(self.c1.0, self.c1.1))
    }
    fn iv(&self) -> Iv {
        let s = Iv::rational(&q(self.r, 1)).sqrt().unwrap();
        Iv::rational(&q(self.c0.0, self.c0.1)).add(&Iv::rational(&q(self.c1.0, self.c1.1)).mul(&s))
    }
}

fn ss_spec(lo: i64) -> impl Strategy<Value = SsSpec> {
    ((lo..=9, 1i64..=3), (lo..=6, 1i64..=3), 2i64..=11).prop_map(|(c0, c1, r)| SsSpec { c0, c1, r })
}

/// `α + β√γ` from specs, with its interval (`None` for a negative γ).
fn one_root(a: SsSpec, b: SsSpec, g: SsSpec) -> Option<(OneRoot, Iv)> {
    let x = OneRoot::new(a.sqrt_sum(), b.sqrt_sum(), g.sqrt_sum()).ok()?;
    let iv = a.iv().add(&b.iv().mul(&g.iv().sqrt().unwrap()));
    Some((x, iv))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn from_one_root_agrees_with_one_root(
        x in (ss_spec(-9), ss_spec(-6), ss_spec(0)),
        y in (ss_spec(-9), ss_spec(-6), ss_spec(0)),
    ) {
        let (Some((x, xi)), Some((y, yi))) = (one_root(x.0, x.1, x.2), one_root(y.0, y.1, y.2)) else {
            return Ok(());
        };
        let (rx, ry) = (Real::from_one_root(&x), Real::from_one_root(&y));
        prop_assert_eq!(rx.sign(), x.sign(), "{} / {}", x, rx);
        if let Some(s) = xi.sign() {
            prop_assert_eq!(x.sign(), s);
        }
        let want = x.cmp_exact(&y);
        prop_assert_eq!(rx.cmp(&ry), want, "{} vs {}", x, y);
        prop_assert_eq!(ry.cmp(&rx), want.reverse());
        if let Some(s) = xi.sub(&yi).sign() {
            prop_assert_eq!(want, s.to_ordering());
        }
        prop_assert_eq!(rx.to_decimal(12), x.to_decimal(12));
    }

    #[test]
    fn one_roots_equal_across_radicands(
        a in (-9i64..=9, 1i64..=4),
        b in (-9i64..=9, 1i64..=4),
        c in prop::sample::select(vec![2i64, 3, 5, 6, 7, 10]),
        t in ss_spec(-3),
    ) {
        // y = a + b√c and x = √(y²) = |y|, with radicands c and y² (a SqrtSum in √c).
        let ys = SqrtSum::from_rational(q(a.0, a.1))
            + SqrtSum::sqrt(&q(c, 1)).unwrap().mul_rational(&q(b.0, b.1));
        let y = OneRoot::from_sqrt_sum(ys.clone());
        let x = OneRoot::new(SqrtSum::zero(), SqrtSum::one(), &ys * &ys).unwrap();
        let (rx, ry) = (Real::from_one_root(&x), Real::from_one_root(&y));
        // c is not a square, so y = 0 iff a = b = 0.
        let y_sign = if a.0 == 0 && b.0 == 0 {
            Sign::Zero
        } else {
            let iv = Iv::rational(&q(a.0, a.1))
                .add(&Iv::rational(&q(b.0, b.1)).mul(&Iv::rational(&q(c, 1)).sqrt().unwrap()));
            iv.sign().unwrap()
        };
        let want = if y_sign == Sign::Negative { Ordering::Greater } else { Ordering::Equal };
        prop_assert_eq!(x.cmp_exact(&y), want);
        prop_assert_eq!(rx.cmp(&ry), want, "{} vs {}", rx, ry);
        prop_assert_eq!((&rx + &ry).sign(), if y_sign == Sign::Negative { Sign::Zero } else { y_sign });
        // Shifted by a third number with yet another radicand.
        let shift = t.sqrt_sum();
        let xs = OneRoot::new(shift.clone(), SqrtSum::one(), &ys * &ys).unwrap();
        let ysh = OneRoot::from_sqrt_sum(&ys + &shift);
        prop_assert_eq!(xs.cmp_exact(&ysh), want);
        prop_assert_eq!(Real::from_one_root(&xs).cmp(&Real::from_one_root(&ysh)), want);
    }
}

// ---------------------------------------------------------------------------------------------
// 7. Consistency of enclosures and comparisons on fixed values.
// ---------------------------------------------------------------------------------------------

#[test]
fn enclosures_contain_the_value_and_comparisons_are_consistent() {
    let values = [
        rt(2),
        -rt(2),
        root(&(int(3) + int(2) * rt(2))) - rt(2), // exactly 1, not in SqrtSum form
        root(&(int(3) + int(2) * rt(2))) - int(1) - rt(2), // exactly 0
        rt(2) - Real::from_rational(Rational::new((pow10(80) * 2u32).sqrt(), pow10(40))),
        Real::from_rational(q(1, 3)),
        bigr(&pow10(400)) * rt(2), // beyond the double range
        int(1).div(&(bigr(&pow10(400)) * rt(2))).unwrap(), // below the double range
    ];
    let (l, h) = values[2].enclose_f64();
    assert!(l <= 1.0 && 1.0 <= h && h <= l.next_up().next_up());
    assert_eq!(values[3].enclose_f64(), (0.0, 0.0));
    let (l, h) = values[4].enclose_f64();
    assert!((0.0..=1e-40).contains(&l) && h > 0.0 && h <= 1e-40);
    let (l, h) = values[6].enclose_f64();
    assert!(l == f64::MAX && h == f64::INFINITY, "({l}, {h})");
    let (l, h) = values[7].enclose_f64();
    assert!(l >= 0.0 && h > 0.0 && h <= f64::MIN_POSITIVE, "({l}, {h})");
    let (l, h) = values[0].enclose_f64();
    let s2 = 2f64.sqrt();
    assert!(l <= s2 && s2 <= h && h <= l.next_up().next_up());
    // l² ≤ 2 ≤ h², exactly.
    let (lq, hq) = (
        Rational::from_float(l).unwrap(),
        Rational::from_float(h).unwrap(),
    );
    assert!(&lq * &lq <= q(2, 1) && &hq * &hq >= q(2, 1));
    for a in &values {
        for b in &values {
            let ab = a.cmp(b);
            assert_eq!(b.cmp(a), ab.reverse(), "{a} vs {b}");
            assert_eq!(Sign::from_ordering(ab), (a - b).sign(), "{a} vs {b}");
            let ((al, ah), (bl, bh)) = (a.enclose_f64(), b.enclose_f64());
            if ah < bl {
                assert_eq!(ab, Ordering::Less);
            }
            if al > bh {
                assert_eq!(ab, Ordering::Greater);
            }
        }
    }
}

#[test]
fn edge_values() {
    // Huge and tiny magnitudes: decimals from BigInt::sqrt.
    let huge = bigr(&pow10(400)) * rt(2);
    assert_eq!(
        huge.to_decimal(2),
        fmt_scaled(&round_sqrt(&(pow10(804) * 2u32)), 2)
    );
    let nested_huge = bigr(&pow10(400)) * (root(&(int(3) + int(2) * rt(2))) - int(1));
    assert_eq!(nested_huge.to_decimal(2), huge.to_decimal(2));
    assert_eq!(nested_huge, huge);
    let tiny = int(-1).div(&nested_huge).unwrap();
    assert_eq!(tiny.sign(), Sign::Negative);
    let (l, h) = tiny.enclose_f64();
    assert!(
        (-f64::MIN_POSITIVE..0.0).contains(&l) && h <= 0.0,
        "({l}, {h})"
    );
    assert_eq!(tiny.to_decimal(3), "0.000");
    // A raw rational with a negative denominator is normalised.
    let r = Real::from_rational(Rational::new_raw(BigInt::from(3), BigInt::from(-6)));
    assert_eq!(r.to_string(), "-1/2");
    assert_eq!(r, Real::from_rational(q(-1, 2)));
    // Leading negative SqrtSum terms print and parse back.
    let s = SqrtSum::from_integer(1) - SqrtSum::sqrt(&q(2, 1)).unwrap().mul_rational(&q(3, 1));
    let x = Real::from_sqrt_sum(&s);
    assert_eq!(parse(&x.to_string()), x);
    assert_eq!(x.to_decimal(6), s.to_decimal(6));
    let s = -SqrtSum::sqrt(&q(2, 1)).unwrap() + SqrtSum::sqrt(&q(3, 1)).unwrap();
    let x = Real::from_sqrt_sum(&s);
    assert_eq!(parse(&x.to_string()), x);
    assert_eq!(x.sign(), Sign::Positive);
    // A zero cap still decides what the filter decides, and refuses the rest.
    assert_eq!(rt(2).try_sign_within(0), Ok(Sign::Positive));
    let z = root(&(int(3) + int(2) * rt(2))) - int(1) - rt(2);
    assert!(z.try_sign_within(0).is_err());
    assert_eq!(parse("0.000").to_string(), "0");
}

#[test]
fn cost_guards_refuse_instead_of_guessing_and_the_tower_has_no_bound() {
    // Sums of denesting zeros √(a + b + 2√(ab)) − √a − √b: every term brings new radicals, and
    // the separation bound grows like 2^(number of radicals).
    let zeros = |n: i64| -> String {
        (1..=n)
            .map(|i| {
                let (a, b) = (i + 1, i + 20);
                format!("(sqrt({a} + {b} + 2*sqrt({a}*{b})) - sqrt({a}) - sqrt({b}))")
            })
            .collect::<Vec<_>>()
            .join(" + ")
    };
    // Two terms: eight radicals, decided exactly.
    let two = zeros(2);
    let r = evaluate(&two, 5).unwrap();
    assert_eq!((r.sign, r.zero, r.decimal.as_str()), (0, true, "0.00000"));
    assert!(parse(&two).is_zero());
    // Eight terms: about thirty radicals; an exact zero is out of reach within a cap, and the
    // answer is a typed refusal, not a guess.
    let eight = zeros(8);
    let x = parse(&eight);
    let e = x.try_sign_within(1 << 12).unwrap_err();
    assert_eq!(e.limit_bits, 1 << 12);
    assert!(e.bound_bits > 1 << 18, "{e:?}");
    // A non-zero value of the same shape is decided within the cap.
    let y = parse(&format!("{eight} + 1/10^30").replace("10^30", &pow10(30).to_string()));
    assert_eq!(y.try_sign_within(1 << 12), Ok(Sign::Positive));
    assert_eq!(evaluate(&y.to_string(), 3).unwrap().sign, 1);
    // One denesting zero with 14000-digit integers: its separation bound is far past any cap
    // (2^18 bits for `evaluate`), but the tower of quadratic extensions decides it exactly,
    // at a cost that does not depend on the bound.
    let a = pow10(14_000) + 1u32;
    let b = pow10(14_000) * 3u32 + 7u32;
    let big = format!("sqrt({a} + {b} + 2*sqrt({a}*{b})) - sqrt({a}) - sqrt({b})");
    let (s, c) = settle(&parse(&big));
    assert_eq!(s, Sign::Zero);
    assert_eq!(c.real.algebraic, 1, "{c:?}");
    let r = evaluate(&big, 5).unwrap();
    assert_eq!((r.sign, r.zero), (0, true));
    // Nudged by 10^-6000 it is non-zero: below the first refinement, so the tower decides
    // that sign too.
    let tiny = format!("{big} + 1/{}", pow10(6_000));
    assert_eq!(parse(&tiny).try_sign_within(1 << 10), Ok(Sign::Positive));
    let tiny = format!("{big} - 1/{}", pow10(6_000));
    assert_eq!(parse(&tiny).try_sign_within(1 << 10), Ok(Sign::Negative));
}

// ---------------------------------------------------------------------------------------------
// One formula built twice (`Real::same_form`).
// ---------------------------------------------------------------------------------------------

/// A deep expression with nested roots and a division, from two inputs.
fn formula(a: &Real, b: &Real) -> Real {
    let s = root(&a.add(&root(b)));
    let t = root(&a.mul(b).add(&int(1)));
    let u = s.mul(&s).sub(&t).add(&root(&s.add(&t)));
    u.div(&a.add(&root(&b.add(&int(3)))))
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn one_formula_built_twice_is_a_symbolic_zero() {
    // Shared inputs (nodes), and equal rational leaves built separately.
    let a = rt(2).add(&rt(3));
    let (b1, b2) = (
        int(7).div(&rt(5)).unwrap(),
        Real::from_rational(q(14, 2)).div(&rt(5)).unwrap(),
    );
    let (x, y) = (formula(&a, &b1), formula(&a, &b2));
    assert!(!x.same_node(&y), "two builds, two nodes");
    assert!(x.same_form(&y) && y.same_form(&x));
    let (s, c) = settle(&x.sub(&y));
    assert_eq!(s, Sign::Zero);
    assert_eq!(c, only_real(SYMBOLIC), "no refinement, no separation bound");

    // The same value by another formula is not recognised structurally (the ladder still
    // decides it: √8 = 2√2).
    let (p, r) = (rt(8), int(2).mul(&rt(2)));
    assert!(!p.same_form(&r));
    assert_eq!(p.sub(&r).sign(), Sign::Zero);

    // A leaf changed by 10^-40 deep inside: another form, and the sign is the true one.
    let tiny = Real::from_rational(Rational::new(BigInt::one(), pow10(40)));
    let z = formula(&a, &b1.add(&tiny));
    assert!(!x.same_form(&z) && !z.same_form(&x));
    let d = z.sub(&x);
    assert_ne!(d.sign(), Sign::Zero);
    let f = |v: &Real| v.to_f64_approx();
    // The formula increases with b near these values (checked in doubles, far from zero).
    let h = 1e-6;
    let slope = (f(&formula(&a, &b1.add(&Real::from_rational(q(1, 1_000_000))))) - f(&x)) / h;
    assert!(slope.abs() > 1e-3, "slope {slope}");
    assert_eq!(d.sign() == Sign::Positive, slope > 0.0);

    // Different operations on equal inputs: not the same form.
    assert!(!a.add(&b1).same_form(&a.mul(&b1)));
    assert!(!a.sub(&b1).same_form(&b1.sub(&a)));
}

// ---------------------------------------------------------------------------------------------
// A whole computation under a cap (`Real::within_budget`).
// ---------------------------------------------------------------------------------------------

#[test]
fn a_budget_refuses_a_computation_without_poisoning_its_nodes() {
    // √(3 + 2√2) − 1 − √2 = 0 needs refinement (the separation bound), beyond 1 bit.
    let zero = root(&(int(3) + int(2) * rt(2))) - int(1) - rt(2);
    let positive = rt(2) - int(1);
    stats::reset();
    let before = stats::snapshot();
    let refused = Real::within_budget(1, || (positive.sign(), zero.sign(), zero.is_zero()));
    let limit = refused.expect_err("the zero needs more than 1 bit");
    assert_eq!(limit.limit_bits, 1);
    assert_eq!(stats::snapshot(), before, "counters put back");
    // Nothing wrong was cached: outside the budget the signs are exact.
    assert_eq!(zero.sign(), Sign::Zero);
    assert_eq!(positive.sign(), Sign::Positive);
    // With room enough the same computation goes through, and agrees.
    let fresh = root(&(int(3) + int(2) * rt(2))) - int(1) - rt(2);
    assert_eq!(
        Real::within_budget(1 << 20, || fresh.sign()),
        Ok(Sign::Zero)
    );
    // Nested: an inner refusal is the inner call's; the outer one goes on and succeeds.
    let deep = root(&(int(5) + int(2) * rt(6))) - rt(2) - rt(3);
    let outer = Real::within_budget(1 << 20, || {
        let inner = Real::within_budget(1, || deep.sign());
        (inner.is_err(), rt(7).sign())
    });
    assert_eq!(outer, Ok((true, Sign::Positive)));
    assert_eq!(deep.sign(), Sign::Zero);
    // The filter alone never needs the budget.
    assert_eq!(
        Real::within_budget(0, || rt(3).sub(&rt(2)).sign()),
        Ok(Sign::Positive)
    );
}

/// Issue 19 §5: a comparison written as an operator goes through the same decision as
/// `sign` and obeys the enclosing budget; none is unbounded by accident.
#[test]
fn every_comparison_on_deep_data_obeys_the_budget() {
    // a = √(3 + 2√2) and b = 1 + √2 are equal; telling them apart needs refinement to the
    // separation bound (or the tower), far beyond 1 bit.
    let fresh = || (root(&(int(3) + int(2) * rt(2))), int(1) + rt(2));
    type Probe = fn(&Real, &Real) -> String;
    let probes: [(&str, Probe); 8] = [
        ("==", |a, b| format!("{}", a == b)),
        ("!=", |a, b| format!("{}", a != b)),
        ("<", |a, b| format!("{}", a < b)),
        ("cmp", |a, b| format!("{:?}", a.cmp(b))),
        ("max", |a, b| {
            format!("{:?}", a.clone().max(b.clone()).to_f64_approx())
        }),
        ("sort", |a, b| {
            let mut v = [b.clone(), a.clone(), int(1)];
            v.sort();
            format!(
                "{:?}",
                v.iter().map(Real::to_f64_approx).collect::<Vec<_>>()
            )
        }),
        ("abs", |a, b| format!("{:?}", a.sub(b).abs().is_zero())),
        ("enclose_f64", |a, b| {
            format!("{:?}", a.sub(b).enclose_f64())
        }),
    ];
    for (name, probe) in probes {
        let (a, b) = fresh();
        let capped = Real::within_budget(1, || probe(&a, &b));
        assert!(
            capped.is_err(),
            "{name} ran past a 1-bit budget: {capped:?}"
        );
        // Outside the budget the same comparison is decided exactly (nothing was cached).
        let (a2, b2) = fresh();
        let exact = probe(&a2, &b2);
        assert_eq!(
            probe(&a, &b),
            exact,
            "{name}: the refused nodes were not poisoned"
        );
    }
    let (a, b) = fresh();
    assert!(a == b && a.cmp(&b) == Ordering::Equal && a.sub(&b).enclose_f64() == (0.0, 0.0));
    // Division and square root test their argument's sign the same way.
    let (a, b) = fresh();
    assert!(Real::within_budget(1, || int(1).div(&a.sub(&b))).is_err());
    assert!(matches!(
        int(1).div(&a.sub(&b)),
        Err(ExactError::DivisionByZero)
    ));
    let (a, b) = fresh();
    assert!(Real::within_budget(1, || a.sub(&b).sqrt()).is_err());
    assert_eq!(a.sub(&b).sqrt().map(|r| r.is_zero()), Ok(true));
}

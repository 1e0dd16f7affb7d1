//! The linearised DAG (`Program`): exact evaluation, big-integer interval refinement and the
//! sign ladder's later rungs, apart from the node type.

use super::{Kind, Node, PrecisionLimit, Real, MAX_SQRT_SUM_TERMS, START_PRECISION};
use crate::exact::stats::Settled;
use crate::exact::{Rational, Sign, SqrtSum};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};
use std::collections::HashMap;
use std::sync::Arc;

/// One operation of a [`Program`]; operands are indices of earlier instructions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Op<'a> {
    Zero,
    Leaf(&'a BigInt, &'a BigInt),
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    Sqrt(usize),
}

pub(super) struct Instr<'a> {
    pub(super) op: Op<'a>,
    /// A sign known without further work (cached sign, filter, or a square root).
    known: Option<Sign>,
}

/// The DAG in topological order with structurally equal nodes merged, so that every
/// evaluation is a loop (no recursion) and shared sub-expressions are evaluated once.
pub(super) struct Program<'a> {
    pub(super) ins: Vec<Instr<'a>>,
    pub(super) root: usize,
    /// Distinct square-root instructions: the degree of the value is at most `2^sqrt_count`.
    pub(super) sqrt_count: usize,
}

/// Integer bounds `(lo, hi)` at scale `2^-p`.
type Bounds = (BigInt, BigInt);
type Interval = Option<Bounds>;

impl<'a> Program<'a> {
    pub(super) fn new(root: &'a Node) -> Program<'a> {
        let mut by_ptr: HashMap<*const Node, usize> = HashMap::new();
        let mut by_op: HashMap<Op<'a>, usize> = HashMap::new();
        let mut ins: Vec<Instr<'a>> = Vec::new();
        let mut stack: Vec<(&'a Node, bool)> = vec![(root, false)];
        while let Some((node, expanded)) = stack.pop() {
            let ptr: *const Node = node;
            if by_ptr.contains_key(&ptr) {
                continue;
            }
            if !expanded {
                stack.push((node, true));
                for child in children(node) {
                    if !by_ptr.contains_key(&Arc::as_ptr(&child.0)) {
                        stack.push((child.0.as_ref(), false));
                    }
                }
                continue;
            }
            // Post-order on an acyclic graph: every child was indexed before its parent.
            let at = |c: &Real| -> usize {
                *by_ptr
                    .get(&Arc::as_ptr(&c.0))
                    .expect("children are indexed before their parents")
            };
            let sorted = |a: usize, b: usize| (a.min(b), a.max(b));
            let op = match &node.kind {
                Kind::Leaf(q) if q.is_zero() => Op::Zero,
                Kind::Leaf(q) => Op::Leaf(q.numer(), q.denom()),
                Kind::Neg(a) => Op::Neg(at(a)),
                Kind::Add(a, b) => {
                    let (i, j) = sorted(at(a), at(b));
                    Op::Add(i, j)
                }
                Kind::Sub(a, b) if at(a) == at(b) => Op::Zero,
                Kind::Sub(a, b) => Op::Sub(at(a), at(b)),
                Kind::Mul(a, b) => {
                    let (i, j) = sorted(at(a), at(b));
                    Op::Mul(i, j)
                }
                Kind::Div(a, b) => Op::Div(at(a), at(b)),
                Kind::Sqrt(a) => Op::Sqrt(at(a)),
            };
            let known = node.sign.get().map(|&(s, _)| s).or_else(|| {
                let (lo, hi) = node.enc;
                if lo > 0.0 || matches!(node.kind, Kind::Sqrt(_)) {
                    Some(Sign::Positive)
                } else if hi < 0.0 {
                    Some(Sign::Negative)
                } else {
                    None
                }
            });
            let index = *by_op.entry(op).or_insert_with(|| {
                ins.push(Instr { op, known: None });
                ins.len() - 1
            });
            if let Some(s) = known {
                ins[index].known = Some(s);
            }
            by_ptr.insert(ptr, index);
        }
        let root = by_ptr
            .get(&(root as *const Node))
            .copied()
            .expect("the root is indexed last");
        let sqrt_count = ins.iter().filter(|i| matches!(i.op, Op::Sqrt(_))).count();
        Program {
            ins,
            root,
            sqrt_count,
        }
    }

    /// Exact evaluation; `None` when a root or divisor is not rational or a value grows past
    /// [`MAX_SQRT_SUM_TERMS`].
    pub(super) fn eval_sqrt_sum(&self) -> Option<SqrtSum> {
        let mut v: Vec<SqrtSum> = Vec::with_capacity(self.ins.len());
        for ins in &self.ins {
            let x = match ins.op {
                Op::Zero => SqrtSum::zero(),
                Op::Leaf(n, d) => SqrtSum::from_rational(Rational::new_raw(n.clone(), d.clone())),
                Op::Neg(a) => -&v[a],
                Op::Add(a, b) => &v[a] + &v[b],
                Op::Sub(a, b) => &v[a] - &v[b],
                Op::Mul(a, b) => &v[a] * &v[b],
                Op::Div(a, b) => v[a].div_rational(&v[b].as_rational()?).ok()?,
                Op::Sqrt(a) => SqrtSum::sqrt(&v[a].as_rational()?).ok()?,
            };
            if x.num_terms() > MAX_SQRT_SUM_TERMS {
                return None;
            }
            v.push(x);
        }
        v.into_iter().nth(self.root)
    }

    /// Integers with `lo·2^-p <= value <= hi·2^-p` for the root, or `None` when a divisor's
    /// interval still contains zero at this precision.
    pub(super) fn eval(&self, p: u64) -> Interval {
        // Invariant: saturating; total on 64-bit targets, and a precision beyond usize could
        // not be allocated as a shift anyway (refinement stops at the separation bound).
        let p = usize::try_from(p).unwrap_or(usize::MAX);
        let mut v: Vec<Interval> = Vec::with_capacity(self.ins.len());
        for ins in &self.ins {
            let x = match ins.op {
                Op::Zero => Some((BigInt::zero(), BigInt::zero())),
                Op::Leaf(n, d) => Some(leaf_interval(n, d, p)),
                Op::Neg(a) => v[a].as_ref().map(|(l, h)| (-h, -l)),
                Op::Add(a, b) => both(&v[a], &v[b]).map(|((al, ah), (bl, bh))| (al + bl, ah + bh)),
                Op::Sub(a, b) => both(&v[a], &v[b]).map(|((al, ah), (bl, bh))| (al - bh, ah - bl)),
                Op::Mul(a, b) if a == b => v[a].as_ref().map(|x| square_interval(x, p)),
                Op::Mul(a, b) => both(&v[a], &v[b]).map(|(x, y)| mul_interval(x, y, p)),
                Op::Div(a, b) => both(&v[a], &v[b]).and_then(|(x, y)| div_interval(x, y, p)),
                Op::Sqrt(a) => v[a].as_ref().and_then(|x| sqrt_interval(x, p)),
            };
            v.push(clamp(x, ins.known));
        }
        v.into_iter().nth(self.root).flatten()
    }

    /// The exact sign in the tower of quadratic extensions (`exact::tower`), or `None` when
    /// the evaluation would go beyond `work` products of K1 coefficients.
    pub(super) fn tower_sign(&self, work: u64) -> Option<Sign> {
        use crate::exact::tower::{Frac, Tower};
        let mut t = Tower::new(work);
        let mut v: Vec<Frac> = Vec::with_capacity(self.ins.len());
        for ins in &self.ins {
            let x = match ins.op {
                Op::Zero => t.rational(Rational::zero()),
                Op::Leaf(n, d) => t.rational(Rational::new_raw(n.clone(), d.clone())),
                Op::Neg(a) => t.f_neg(&v[a]),
                Op::Add(a, b) => t.f_add(&v[a], &v[b]).ok()?,
                Op::Sub(a, b) => t.f_sub(&v[a], &v[b]).ok()?,
                Op::Mul(a, b) => t.f_mul(&v[a], &v[b]).ok()?,
                Op::Div(a, b) => {
                    let known = self.ins[b].known;
                    t.f_div(&v[a], &v[b], known).ok()??
                }
                Op::Sqrt(a) => t.f_sqrt(&v[a]).ok()?,
            };
            v.push(x);
        }
        let root = v.get(self.root)?;
        t.f_sign(root).ok()
    }

    /// Refine at increasing precision until the interval excludes zero or lies within the
    /// separation bound; `cap` limits the precision.
    pub(super) fn refine_sign(&self, cap: u64) -> Result<(Sign, Settled), PrecisionLimit> {
        let k = self.bound_bits();
        let mut p = START_PRECISION.min(cap);
        loop {
            let iv = self.eval(p);
            if let Some((lo, hi)) = &iv {
                if lo.is_positive() {
                    return Ok((Sign::Positive, Settled::Refinement));
                }
                if hi.is_negative() {
                    return Ok((Sign::Negative, Settled::Refinement));
                }
                if within_bound(lo, hi, p, k) {
                    return Ok((Sign::Zero, Settled::SeparationBound));
                }
            }
            if p >= cap {
                return Err(PrecisionLimit {
                    limit_bits: cap,
                    bound_bits: k,
                });
            }
            p = next_precision(p, k, iv.as_ref()).min(cap);
        }
    }
}

fn children(node: &Node) -> impl Iterator<Item = &Real> {
    let (a, b) = match &node.kind {
        Kind::Leaf(_) => (None, None),
        Kind::Neg(a) | Kind::Sqrt(a) => (Some(a), None),
        Kind::Add(a, b) | Kind::Sub(a, b) | Kind::Mul(a, b) | Kind::Div(a, b) => (Some(a), Some(b)),
    };
    a.into_iter().chain(b)
}

fn both<'x>(a: &'x Interval, b: &'x Interval) -> Option<(&'x Bounds, &'x Bounds)> {
    Some((a.as_ref()?, b.as_ref()?))
}

/// `ceil(x / 2^p)` (the `>>` of a `BigInt` floors).
pub(super) fn ceil_shr(x: BigInt, p: usize) -> BigInt {
    -((-x) >> p)
}

fn leaf_interval(n: &BigInt, d: &BigInt, p: usize) -> (BigInt, BigInt) {
    let a = n << p;
    if d.is_one() {
        return (a.clone(), a);
    }
    (a.div_floor(d), Integer::div_ceil(&a, d))
}

/// Product bounds by the signs of the factors (two multiplications except when both
/// straddle zero), at scale `2^-2p`, then rounded outwards to scale `2^-p`.
pub(in crate::exact) fn mul_interval(
    (al, ah): &(BigInt, BigInt),
    (bl, bh): &(BigInt, BigInt),
    p: usize,
) -> (BigInt, BigInt) {
    let (lo, hi) = if !al.is_negative() {
        if !bl.is_negative() {
            (al * bl, ah * bh)
        } else if !bh.is_positive() {
            (ah * bl, al * bh)
        } else {
            (ah * bl, ah * bh)
        }
    } else if !ah.is_positive() {
        if !bl.is_negative() {
            (al * bh, ah * bl)
        } else if !bh.is_positive() {
            (ah * bh, al * bl)
        } else {
            (al * bh, al * bl)
        }
    } else if !bl.is_negative() {
        (al * bh, ah * bh)
    } else if !bh.is_positive() {
        (ah * bl, al * bl)
    } else {
        ((al * bh).min(ah * bl), (al * bl).max(ah * bh))
    };
    (lo >> p, ceil_shr(hi, p))
}

/// `x²` is non-negative: tighter than the general product when `x` straddles zero.
pub(super) fn square_interval((l, h): &(BigInt, BigInt), p: usize) -> (BigInt, BigInt) {
    let (lo, hi) = if !l.is_negative() {
        (l * l, h * h)
    } else if !h.is_positive() {
        (h * h, l * l)
    } else {
        (BigInt::zero(), (l * l).max(h * h))
    };
    (lo >> p, ceil_shr(hi, p))
}

/// `x / y · 2^p` with directed rounding; `None` when `y` may be zero.
pub(super) fn div_interval(x: &(BigInt, BigInt), y: &(BigInt, BigInt), p: usize) -> Interval {
    let (yl, yh) = y;
    if !yl.is_positive() && !yh.is_negative() {
        return None;
    }
    // x / y = (−x) / (−y): reduce to a positive divisor.
    let (xl, xh, yl, yh) = if yl.is_positive() {
        (x.0.clone(), x.1.clone(), yl.clone(), yh.clone())
    } else {
        (-&x.1, -&x.0, -yh, -yl)
    };
    let lo_den = if xl.is_negative() { &yl } else { &yh };
    let hi_den = if xh.is_negative() { &yh } else { &yl };
    let lo = (xl << p).div_floor(lo_den);
    let hi = Integer::div_ceil(&(xh << p), hi_den);
    Some((lo, hi))
}

/// `√(x 2^-p) = √(x 2^p) 2^-p`: floor of the root of the clamped lower end, ceiling of the
/// root of the upper end.
pub(in crate::exact) fn sqrt_interval((l, h): &(BigInt, BigInt), p: usize) -> Interval {
    if h.is_negative() {
        // Impossible for a sound interval around a positive argument; stay safe.
        return None;
    }
    let lo = if l.is_positive() {
        (l << p).sqrt()
    } else {
        BigInt::zero()
    };
    let n = h << p;
    let s = n.sqrt();
    let hi = if &s * &s == n { s } else { s + 1u32 };
    Some((lo, hi))
}

/// Use a sign known independently to tighten (and, for zero, to fix) the interval.
fn clamp(x: Interval, known: Option<Sign>) -> Interval {
    match (known, x) {
        (Some(Sign::Zero), _) => Some((BigInt::zero(), BigInt::zero())),
        (Some(Sign::Positive), Some((l, h))) => Some((l.max(BigInt::zero()), h)),
        (Some(Sign::Negative), Some((l, h))) => Some((l, h.min(BigInt::zero()))),
        (_, x) => x,
    }
}

/// `[lo, hi]·2^-p ⊂ (−2^-k, 2^-k)`.
fn within_bound(lo: &BigInt, hi: &BigInt, p: u64, k: u64) -> bool {
    if p >= k {
        // Invariant: p − k ≤ p, which `eval` already shifted by as a usize.
        let t = BigInt::one() << usize::try_from(p - k).unwrap_or(usize::MAX);
        -&t < *lo && *hi < t
    } else {
        // 2^(p−k) < 1 and the bounds are integers.
        lo.is_zero() && hi.is_zero()
    }
}

/// Double the precision to catch non-zero values early, but do not overshoot the precision at
/// which the interval (width ≈ `w 2^-p`, assumed to scale like `2^-p`) fits the bound.
fn next_precision(p: u64, k: u64, iv: Option<&(BigInt, BigInt)>) -> u64 {
    let doubled = p.saturating_mul(2);
    let Some((lo, hi)) = iv else {
        return doubled;
    };
    let width_bits = (hi - lo).bits();
    let needed = k.saturating_add(width_bits).saturating_add(2);
    if needed > p {
        needed.min(doubled).max(p.saturating_add(16))
    } else {
        doubled
    }
}

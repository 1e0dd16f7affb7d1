//! The `Real` rung: exact real numbers as shared expression DAGs over rational leaves with
//! `+ − × ÷` and square roots.
//!
//! A [`Real`] is an immutable node behind an [`Arc`], so values are cheap to clone, share
//! sub-expressions, and can cross threads. Nothing is evaluated eagerly except a certified
//! double interval per node (a few float operations) and rational constant folding.
//!
//! # Deciding the sign
//!
//! [`Real::sign`] is exact and goes down a ladder, stopping at the first rung that decides:
//!
//! 1. **Filter**: the node's cached double interval, computed at construction with outward
//!    rounding after every operation, excludes zero. No big integers.
//! 2. **Exact evaluation**: when every square root and every divisor in the DAG is free of
//!    square roots, the DAG is evaluated exactly as a [`SqrtSum`] (plain rationals when there
//!    is no root at all), whose zero test is symbolic (Besicovitch).
//! 3. **Refinement**: the DAG is evaluated with big-integer dyadic intervals
//!    `[lo·2^-p, hi·2^-p]` (floor for lower bounds, ceiling for upper bounds) at increasing
//!    precision `p` until the interval excludes zero.
//! 4. **Separation bound**: the BFMSS bound gives `k` with `|E| ≥ 2^-k` whenever `E ≠ 0`; once
//!    the refined interval lies inside `(−2^-k, 2^-k)` the value is exactly zero. This is what
//!    makes the loop of step 3 terminate on zeros; see `proofs/separation-bound.md`.
//!
//! Every decision of [`Real::sign`] (and of the sign tests inside [`Real::div`],
//! [`Real::sqrt`] and comparisons) is recorded in [`stats`] under rung `Real`:
//!
//! - `Filter`: the double interval excluded zero, or the value is a rational leaf (its sign is
//!   read off directly);
//! - `Refinement`: non-zero, decided beyond the filter by exact evaluation or by big-integer
//!   refinement (an exact evaluation in `SqrtSum` form also counts one `SqrtSum` decision);
//! - `SymbolicZero`: exactly zero by exact evaluation (rational or `SqrtSum` form), including a
//!   zero leaf;
//! - `SeparationBound`: exactly zero certified by refinement within the separation bound.
//!
//! A sign is cached in its node; asking again records the cached method again.
//!
//! # Cost guards
//!
//! No precision cap can produce a wrong answer: [`Real::sign`] refines until the bound decides,
//! and [`Real::try_sign_within`] returns [`PrecisionLimit`] instead of going beyond a
//! caller-chosen precision.
//!
//! Every sign goes through one private decision, `decide(cap)`, whatever asks for it: the
//! explicit calls, the operators (`==`, `<`, `cmp`, `max`, sorting), `abs`, the sign tests
//! inside `div` and `sqrt`, `to_decimal` and `enclose_f64`. It honours two caps, the caller's
//! (`try_sign_within`, `div_within`, `to_decimal_within`) and the innermost
//! [`Real::within_budget`] of the thread, so a comparison written as an operator is never
//! unbounded by accident inside a budgeted computation (`plan`'s trials, `exact --max-bits`).
//! Outside any budget the verdict's signs are uncapped by design (SPEC: no refusal on a valid
//! polygon); they terminate because zeros end in the tower of quadratic extensions
//! (`proofs/tower-sign.md`) or, past its work limit, at the separation bound
//! (`proofs/separation-bound.md`). All traversals (evaluation, display, drop) are iterative, so a
//! DAG millions of nodes deep cannot overflow the stack.

use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;
use std::iter::{Product, Sum};
use std::ops;
use std::sync::{Arc, OnceLock};

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::rational::{self, isqrt_exact};
use super::stats::{self, Rung, Settled};
use super::{decimal, ExactError, OneRoot, Rational, Sign, SqrtSum};

/// First refinement precision (bits after the binary point). The filter has failed, so about
/// 53 bits were not enough; 128 settles most near-degenerate non-zero signs in one step.
const START_PRECISION: u64 = 128;

/// Exact evaluation in `SqrtSum` form is abandoned when an intermediate value has more terms
/// than this (products of sums grow multiplicatively); the refinement path takes over.
const MAX_SQRT_SUM_TERMS: usize = 64;

/// Refinement beyond this precision gives way to the exact tower evaluation (zeros are then
/// proved algebraically instead of by refining to the separation bound).
const TOWER_AFTER_BITS: u64 = 512;

/// Products of K1 coefficients one tower evaluation may spend; beyond, refinement to the
/// separation bound decides (also exact, and always ending).
const TOWER_WORK: u64 = 1 << 22;

thread_local! {
    /// The cap of the innermost [`Real::within_budget`] on this thread.
    static BUDGET: std::cell::Cell<Option<u64>> = const { std::cell::Cell::new(None) };
    /// The first decision that went beyond it.
    static BUDGET_HIT: std::cell::Cell<Option<PrecisionLimit>> = const { std::cell::Cell::new(None) };
}

impl Real {
    /// Runs `f` with every sign decision on this thread capped at `max_bits` bits of
    /// refinement. When one would go beyond, it gets a placeholder (never cached in a node),
    /// `f` runs on, and its result is discarded: `Err` with the first limit, and the sign
    /// counters are put back as they were. So a whole construction (an intersection, say)
    /// is either exact or refused, never slow beyond the cap and never wrong.
    pub fn within_budget<T>(max_bits: u64, f: impl FnOnce() -> T) -> Result<T, PrecisionLimit> {
        let before = stats::snapshot();
        let outer = BUDGET.with(|b| b.get());
        let cap = outer.map_or(max_bits, |o| o.min(max_bits));
        BUDGET.with(|b| b.set(Some(cap)));
        let outer_hit = BUDGET_HIT.with(|h| h.take());
        let out = f();
        BUDGET.with(|b| b.set(outer));
        let hit = BUDGET_HIT.with(|h| h.replace(outer_hit));
        match hit {
            Some(e) => {
                stats::restore(&before);
                Err(e)
            }
            None => Ok(out),
        }
    }
}

/// Node pairs [`Real::same_form`] visits at most.
const SAME_FORM_PAIRS: usize = 1 << 16;

/// How many characters of the argument a `NegativeRadicand` error quotes.
const ERROR_QUOTE_CHARS: usize = 120;

/// An exact real number: an immutable, shareable expression DAG.
///
/// Equality and ordering are exact (by the sign of the difference). There is no `Hash`: equal
/// values can have different DAGs.
#[derive(Clone)]
pub struct Real(Arc<Node>);

/// The precision that a capped sign decision ([`Real::try_sign_within`]) would have needed
/// to go beyond.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("exact decision needs more than {limit_bits} bits of precision (separation bound: {bound_bits} bits)")]
pub struct PrecisionLimit {
    /// The cap that was reached.
    pub limit_bits: u64,
    /// The separation-bound exponent `k` (`|E| ≥ 2^-k` unless `E = 0`), saturated at
    /// `u64::MAX`; the precision that certifies a zero is a little above it.
    pub bound_bits: u64,
}

/// Why a capped construction failed (for the parser).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Refusal {
    Exact(ExactError),
    Limit(PrecisionLimit),
}

struct Node {
    kind: Kind,
    /// Certified double enclosure `lo <= value <= hi` (infinite bounds allowed).
    enc: (f64, f64),
    /// No square root anywhere below.
    sqrt_free: bool,
    /// Every square root and divisor below is sqrt-free, so the value can be evaluated
    /// exactly as a `SqrtSum`.
    sqrt_sum_form: bool,
    /// The printed form starts with a minus sign (for parenthesisation in `Display`).
    lead_minus: bool,
    /// The exact sign and how it was first settled.
    sign: OnceLock<(Sign, Settled)>,
}

enum Kind {
    /// A rational in lowest terms with a positive denominator.
    Leaf(Rational),
    Neg(Real),
    Add(Real, Real),
    Sub(Real, Real),
    Mul(Real, Real),
    /// The divisor is exactly non-zero (checked by [`Real::div`]).
    Div(Real, Real),
    /// The argument is exactly positive (checked by [`Real::sqrt`]; `√0` folds to 0).
    Sqrt(Real),
}

impl Kind {
    /// Move the children out, leaving a placeholder leaf that allocates nothing.
    fn take_children(&mut self, out: &mut Vec<Real>) {
        let placeholder = Kind::Leaf(Rational::new_raw(BigInt::zero(), BigInt::zero()));
        match std::mem::replace(self, placeholder) {
            Kind::Leaf(_) => {}
            Kind::Neg(a) | Kind::Sqrt(a) => out.push(a),
            Kind::Add(a, b) | Kind::Sub(a, b) | Kind::Mul(a, b) | Kind::Div(a, b) => {
                out.push(a);
                out.push(b);
            }
        }
    }
}

impl Drop for Node {
    /// Unlink iteratively: the default recursive drop would overflow the stack on deep DAGs.
    fn drop(&mut self) {
        let mut stack = Vec::new();
        self.kind.take_children(&mut stack);
        while let Some(child) = stack.pop() {
            // Only the last owner unlinks; a shared child is merely released.
            if let Some(mut node) = Arc::into_inner(child.0) {
                node.kind.take_children(&mut stack);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Certified double intervals (the filter).
// ---------------------------------------------------------------------------------------------

/// One ulp down; NaN (from ∞ − ∞ or ∞/∞) becomes the safe bound −∞.
pub(super) fn down(x: f64) -> f64 {
    if x.is_nan() {
        f64::NEG_INFINITY
    } else {
        x.next_down()
    }
}

/// One ulp up; NaN becomes +∞.
pub(super) fn up(x: f64) -> f64 {
    if x.is_nan() {
        f64::INFINITY
    } else {
        x.next_up()
    }
}

/// A corner product for interval multiplication: the true factors are finite, so an exact
/// zero times an infinite bound contributes zero.
fn corner(x: f64, y: f64) -> f64 {
    if x == 0.0 || y == 0.0 {
        0.0
    } else {
        x * y
    }
}

pub(super) fn enc_add((al, ah): (f64, f64), (bl, bh): (f64, f64)) -> (f64, f64) {
    (down(al + bl), up(ah + bh))
}

pub(super) fn enc_mul((al, ah): (f64, f64), (bl, bh): (f64, f64)) -> (f64, f64) {
    let c = [
        corner(al, bl),
        corner(al, bh),
        corner(ah, bl),
        corner(ah, bh),
    ];
    let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (down(lo), up(hi))
}

fn enc_div((al, ah): (f64, f64), (bl, bh): (f64, f64)) -> (f64, f64) {
    if bl <= 0.0 && bh >= 0.0 {
        return (f64::NEG_INFINITY, f64::INFINITY);
    }
    let c = [al / bl, al / bh, ah / bl, ah / bh];
    if c.iter().any(|x| x.is_nan()) {
        return (f64::NEG_INFINITY, f64::INFINITY);
    }
    let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (down(lo), up(hi))
}

/// IEEE `sqrt` is correctly rounded, so one ulp outwards is a valid bound; the argument is
/// known positive, so the lower bound is clamped at 0.
fn enc_sqrt((al, ah): (f64, f64)) -> (f64, f64) {
    let lo = down(al.max(0.0).sqrt()).max(0.0);
    (lo, up(ah.sqrt()))
}

/// At most two ulps wide (or with an infinite bound beyond the double range).
fn tight((lo, hi): (f64, f64)) -> bool {
    lo <= hi && hi <= lo.next_up().next_up()
}

fn rational_sign(q: &Rational) -> Sign {
    if q.is_positive() {
        Sign::Positive
    } else if q.is_negative() {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

// ---------------------------------------------------------------------------------------------
// Construction.
// ---------------------------------------------------------------------------------------------

impl Real {
    fn node(kind: Kind) -> Real {
        let (enc, sqrt_free, sqrt_sum_form, lead_minus) = match &kind {
            Kind::Leaf(q) => (rational::enclose_f64_fast(q), true, true, q.is_negative()),
            Kind::Neg(a) => {
                let (lo, hi) = a.0.enc;
                ((-hi, -lo), a.0.sqrt_free, a.0.sqrt_sum_form, true)
            }
            Kind::Add(a, b) => (
                enc_add(a.0.enc, b.0.enc),
                a.0.sqrt_free && b.0.sqrt_free,
                a.0.sqrt_sum_form && b.0.sqrt_sum_form,
                a.0.lead_minus,
            ),
            Kind::Sub(a, b) => {
                let (bl, bh) = b.0.enc;
                (
                    enc_add(a.0.enc, (-bh, -bl)),
                    a.0.sqrt_free && b.0.sqrt_free,
                    a.0.sqrt_sum_form && b.0.sqrt_sum_form,
                    a.0.lead_minus,
                )
            }
            Kind::Mul(a, b) => (
                enc_mul(a.0.enc, b.0.enc),
                a.0.sqrt_free && b.0.sqrt_free,
                a.0.sqrt_sum_form && b.0.sqrt_sum_form,
                a.0.lead_minus && a.prec() > Prec::Sum,
            ),
            Kind::Div(a, b) => (
                enc_div(a.0.enc, b.0.enc),
                a.0.sqrt_free && b.0.sqrt_free,
                a.0.sqrt_sum_form && b.0.sqrt_free,
                a.0.lead_minus && a.prec() > Prec::Sum,
            ),
            Kind::Sqrt(a) => (enc_sqrt(a.0.enc), false, a.0.sqrt_free, false),
        };
        Real(Arc::new(Node {
            kind,
            enc,
            sqrt_free,
            sqrt_sum_form,
            lead_minus,
            sign: OnceLock::new(),
        }))
    }

    fn leaf(q: Rational) -> Real {
        Real::node(Kind::Leaf(q))
    }

    fn as_leaf(&self) -> Option<&Rational> {
        match &self.0.kind {
            Kind::Leaf(q) => Some(q),
            _ => None,
        }
    }

    fn is_leaf_value(&self, v: i64) -> bool {
        self.as_leaf()
            .is_some_and(|q| q.denom().is_one() && q.numer() == &BigInt::from(v))
    }

    /// The number 0.
    pub fn zero() -> Real {
        Real::leaf(Rational::zero())
    }

    /// The number 1.
    pub fn one() -> Real {
        Real::leaf(Rational::one())
    }

    /// A rational leaf. The rational is brought to lowest terms; a zero denominator (only
    /// constructible with `Ratio::new_raw`) is read as 0, like the crate's other helpers.
    pub fn from_rational(q: Rational) -> Real {
        let normal = q.denom().is_positive()
            && (q.denom().is_one() || rational::gcd(q.numer(), q.denom()).is_one());
        if normal {
            Real::leaf(q)
        } else {
            let (n, d) = q.into_raw();
            Real::leaf(rational::reduced(n, d))
        }
    }

    /// A machine integer.
    pub fn from_integer(n: i64) -> Real {
        Real::leaf(Rational::from_integer(BigInt::from(n)))
    }

    /// The DAG `r + c_1·√k_1 + …` of a `SqrtSum` (its folded terms, in order). Negative
    /// coefficients become subtractions, so the display matches the `SqrtSum`'s.
    pub fn from_sqrt_sum(s: &SqrtSum) -> Real {
        let mut acc: Option<Real> = None;
        for (coef, rad) in s.terms() {
            let magnitude = coef.abs();
            let term = if rad.is_one() {
                Real::leaf(magnitude)
            } else {
                // A folded radicand is an integer > 1 that is not a square: positive, so the
                // node needs no sign test.
                let root = Real::node(Kind::Sqrt(Real::leaf(Rational::from_integer(rad.clone()))));
                if magnitude.is_one() {
                    root
                } else {
                    Real::node(Kind::Mul(Real::leaf(magnitude), root))
                }
            };
            let negative = coef.is_negative();
            acc = Some(match (acc, negative) {
                (None, false) => term,
                (None, true) => term.neg(),
                (Some(a), false) => Real::node(Kind::Add(a, term)),
                (Some(a), true) => Real::node(Kind::Sub(a, term)),
            });
        }
        // Invariant: no non-zero coefficient, so the empty sum, which is 0.
        acc.unwrap_or_else(Real::zero)
    }

    /// The DAG `α + β·√γ` of a `OneRoot` (just `α` when β or γ is zero).
    pub fn from_one_root(x: &OneRoot) -> Real {
        let alpha = Real::from_sqrt_sum(x.alpha());
        if x.beta().is_zero() || x.gamma().is_zero() {
            return alpha;
        }
        // γ >= 0 is OneRoot's invariant (checked by `OneRoot::new`), so the root exists.
        match Real::from_sqrt_sum(x.gamma()).sqrt() {
            Ok(root) => alpha.add(&Real::from_sqrt_sum(x.beta()).mul(&root)),
            Err(_) => alpha,
        }
    }

    /// `self + other` (rational leaves fold; adding 0 returns the other operand).
    pub fn add(&self, other: &Real) -> Real {
        match (self.as_leaf(), other.as_leaf()) {
            (Some(x), Some(y)) => Real::leaf(rational::add(x, y)),
            (Some(x), None) if x.is_zero() => other.clone(),
            (None, Some(y)) if y.is_zero() => self.clone(),
            _ => Real::node(Kind::Add(self.clone(), other.clone())),
        }
    }

    /// The same node (clones of one value): equal with no arithmetic at all. `false` says
    /// nothing about the values.
    pub fn same_node(&self, other: &Real) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }

    /// The same expression: the same operations on equal rational leaves, node for node
    /// (shared nodes recognised by pointer, each pair of nodes visited once). Then the values
    /// are equal: a zero test for free where two stages built one quantity by one formula
    /// from shared inputs. `false` says nothing about the values (also when the walk would
    /// exceed `SAME_FORM_PAIRS` node pairs).
    pub fn same_form(&self, other: &Real) -> bool {
        use std::collections::HashSet;
        let mut seen: HashSet<(*const Node, *const Node)> = HashSet::new();
        let mut stack: Vec<(&Node, &Node)> = vec![(&self.0, &other.0)];
        while let Some((a, b)) = stack.pop() {
            if std::ptr::eq(a, b) || !seen.insert((a, b)) {
                continue;
            }
            // One formula on one input gives one enclosure: a cheap necessary condition.
            if seen.len() > SAME_FORM_PAIRS || a.enc != b.enc {
                return false;
            }
            match (&a.kind, &b.kind) {
                (Kind::Leaf(x), Kind::Leaf(y)) => {
                    if x != y {
                        return false;
                    }
                }
                (Kind::Neg(x), Kind::Neg(y)) | (Kind::Sqrt(x), Kind::Sqrt(y)) => {
                    stack.push((&x.0, &y.0));
                }
                (Kind::Add(x1, x2), Kind::Add(y1, y2))
                | (Kind::Sub(x1, x2), Kind::Sub(y1, y2))
                | (Kind::Mul(x1, x2), Kind::Mul(y1, y2))
                | (Kind::Div(x1, x2), Kind::Div(y1, y2)) => {
                    stack.push((&x1.0, &y1.0));
                    stack.push((&x2.0, &y2.0));
                }
                _ => return false,
            }
        }
        true
    }

    /// `self − other`.
    pub fn sub(&self, other: &Real) -> Real {
        match (self.as_leaf(), other.as_leaf()) {
            (Some(x), Some(y)) => Real::leaf(rational::add(x, &-y)),
            (Some(x), None) if x.is_zero() => other.neg(),
            (None, Some(y)) if y.is_zero() => self.clone(),
            _ => Real::node(Kind::Sub(self.clone(), other.clone())),
        }
    }

    /// `self · other` (rational leaves fold; factors 0 and 1 simplify).
    pub fn mul(&self, other: &Real) -> Real {
        match (self.as_leaf(), other.as_leaf()) {
            (Some(x), Some(y)) => Real::leaf(rational::mul(x, y)),
            (Some(x), _) if x.is_zero() => Real::zero(),
            (_, Some(y)) if y.is_zero() => Real::zero(),
            _ if self.is_leaf_value(1) => other.clone(),
            _ if other.is_leaf_value(1) => self.clone(),
            _ => Real::node(Kind::Mul(self.clone(), other.clone())),
        }
    }

    /// `−self`.
    pub fn neg(&self) -> Real {
        match &self.0.kind {
            Kind::Leaf(q) => Real::leaf(-q),
            Kind::Neg(a) => a.clone(),
            _ => Real::node(Kind::Neg(self.clone())),
        }
    }

    /// `self / other`, or [`ExactError::DivisionByZero`] when `other` is exactly zero (decided
    /// by an exact sign, which is cached in `other`).
    pub fn div(&self, other: &Real) -> Result<Real, ExactError> {
        match self.div_within(other, u64::MAX) {
            Ok(r) => Ok(r),
            Err(Refusal::Exact(e)) => Err(e),
            // A cap of u64::MAX bits is never reached (it could not even be allocated).
            Err(Refusal::Limit(_)) => unreachable!("uncapped division"),
        }
    }

    /// `√self`, or [`ExactError::NegativeRadicand`] when `self` is exactly negative. `√0`
    /// is 0 and the root of a rational square folds to a rational.
    pub fn sqrt(&self) -> Result<Real, ExactError> {
        match self.sqrt_within(u64::MAX) {
            Ok(r) => Ok(r),
            Err(Refusal::Exact(e)) => Err(e),
            // As in `div`: the cap is unreachable.
            Err(Refusal::Limit(_)) => unreachable!("uncapped square root"),
        }
    }

    /// [`Real::div`] whose sign test refines to at most `cap` bits.
    pub(crate) fn div_within(&self, other: &Real, cap: u64) -> Result<Real, Refusal> {
        let (s, how) = other.decide(cap).map_err(Refusal::Limit)?;
        stats::record(Rung::Real, how);
        if s == Sign::Zero {
            return Err(Refusal::Exact(ExactError::DivisionByZero));
        }
        Ok(match (self.as_leaf(), other.as_leaf()) {
            // y != 0 was just decided, so `recip` cannot divide by zero.
            (Some(x), Some(y)) => Real::leaf(rational::mul(x, &y.recip())),
            (Some(x), _) if x.is_zero() => Real::zero(),
            _ if other.is_leaf_value(1) => self.clone(),
            _ => Real::node(Kind::Div(self.clone(), other.clone())),
        })
    }

    /// [`Real::sqrt`] whose sign test refines to at most `cap` bits.
    pub(crate) fn sqrt_within(&self, cap: u64) -> Result<Real, Refusal> {
        let (s, how) = self.decide(cap).map_err(Refusal::Limit)?;
        stats::record(Rung::Real, how);
        match s {
            Sign::Negative => Err(Refusal::Exact(ExactError::NegativeRadicand(
                self.display_prefix(ERROR_QUOTE_CHARS),
            ))),
            Sign::Zero => Ok(Real::zero()),
            Sign::Positive => {
                if let Some(q) = self.as_leaf() {
                    // Lowest terms: a rational is a square iff numerator and denominator are.
                    if let (Some(n), Some(d)) = (isqrt_exact(q.numer()), isqrt_exact(q.denom())) {
                        return Ok(Real::leaf(Rational::new_raw(n, d)));
                    }
                }
                Ok(Real::node(Kind::Sqrt(self.clone())))
            }
        }
    }

    /// `|self|` (one recorded sign test).
    pub fn abs(&self) -> Real {
        if self.sign() == Sign::Negative {
            self.neg()
        } else {
            self.clone()
        }
    }

    /// `Some(q)` when the value is a rational leaf (constant folding makes every sqrt-free
    /// DAG built from leaves one); use [`Real::to_sqrt_sum`] for an exact evaluation.
    pub fn as_rational(&self) -> Option<&Rational> {
        self.as_leaf()
    }

    /// The exact value as a `SqrtSum`, when every square root and every divisor in the DAG is
    /// free of square roots (and intermediate sums stay small); `None` otherwise.
    pub fn to_sqrt_sum(&self) -> Option<SqrtSum> {
        if let Some(q) = self.as_leaf() {
            return Some(SqrtSum::from_rational(q.clone()));
        }
        if !self.0.sqrt_sum_form {
            return None;
        }
        Program::new(&self.0).eval_sqrt_sum()
    }
}

// ---------------------------------------------------------------------------------------------
// Signs.
// ---------------------------------------------------------------------------------------------

impl Real {
    /// The exact sign; always terminates (see the module docs). Recorded in [`stats`].
    pub fn sign(&self) -> Sign {
        let (s, how) = self.decide_in_scope();
        stats::record(Rung::Real, how);
        s
    }

    /// The exact sign, or [`PrecisionLimit`] when deciding it would need refinement beyond
    /// `max_bits` bits after the binary point. Never a wrong sign. Recorded when decided.
    pub fn try_sign_within(&self, max_bits: u64) -> Result<Sign, PrecisionLimit> {
        let (s, how) = self.decide(max_bits)?;
        stats::record(Rung::Real, how);
        Ok(s)
    }

    /// Exactly zero?
    pub fn is_zero(&self) -> bool {
        self.sign() == Sign::Zero
    }

    /// The one discipline for signs without an explicit cap (`sign`, `==`, `cmp`, `abs`,
    /// `enclose_f64`): exact and terminating on its own (tower, then the separation bound),
    /// and capped by the innermost [`Real::within_budget`] when there is one (`decide` reads
    /// it), so no comparison escapes a caller's budget.
    fn decide_in_scope(&self) -> (Sign, Settled) {
        match self.decide(u64::MAX) {
            Ok(r) => r,
            // Refinement stops at the cap only; u64::MAX bits can never be reached.
            Err(_) => unreachable!("uncapped sign"),
        }
    }

    /// The sign and how it was settled (cached in the node), not recorded.
    fn decide(&self, cap: u64) -> Result<(Sign, Settled), PrecisionLimit> {
        if let Some(&r) = self.0.sign.get() {
            return Ok(r);
        }
        // Inside [`Real::within_budget`]: beyond its cap, a placeholder that is never cached
        // (the whole computation is discarded).
        if let Some(budget) = BUDGET.with(|b| b.get()).filter(|&b| b < cap) {
            return match self.decide_fresh(budget) {
                Ok(r) => {
                    let _ = self.0.sign.set(r);
                    Ok(r)
                }
                Err(e) => {
                    BUDGET_HIT.with(|h| h.set(h.get().or(Some(e))));
                    Ok((Sign::Zero, Settled::SeparationBound))
                }
            };
        }
        let r = self.decide_fresh(cap)?;
        // Another thread may have stored the same exact answer meanwhile; either is right.
        let _ = self.0.sign.set(r);
        Ok(r)
    }

    fn decide_fresh(&self, cap: u64) -> Result<(Sign, Settled), PrecisionLimit> {
        if let Some(q) = self.as_leaf() {
            let s = rational_sign(q);
            let how = if s == Sign::Zero {
                Settled::SymbolicZero
            } else {
                Settled::Filter
            };
            return Ok((s, how));
        }
        let (lo, hi) = self.0.enc;
        if lo > 0.0 {
            return Ok((Sign::Positive, Settled::Filter));
        }
        if hi < 0.0 {
            return Ok((Sign::Negative, Settled::Filter));
        }
        // a − b with a and b the same expression: zero with no arithmetic.
        if let Kind::Sub(a, b) = &self.0.kind {
            if a.same_form(b) {
                return Ok((Sign::Zero, Settled::SymbolicZero));
            }
        }
        let program = Program::new(&self.0);
        if self.0.sqrt_sum_form {
            if let Some(v) = program.eval_sqrt_sum() {
                return Ok(if v.is_zero() {
                    (Sign::Zero, Settled::SymbolicZero)
                } else {
                    (v.sign(), Settled::Refinement)
                });
            }
        }
        // A short refinement settles most non-zero signs (and zeros whose separation bound
        // is small); the rest, zeros above all, are decided exactly in the tower of
        // quadratic extensions, whose cost does not grow with the separation bound.
        match program.refine_sign(cap.min(TOWER_AFTER_BITS)) {
            Ok(r) => return Ok(r),
            Err(e) if cap <= TOWER_AFTER_BITS => return Err(e),
            Err(_) => {}
        }
        if let Some(s) = program.tower_sign(TOWER_WORK) {
            let how = if s == Sign::Zero {
                Settled::Algebraic
            } else {
                Settled::Refinement
            };
            return Ok((s, how));
        }
        program.refine_sign(cap)
    }
}

// ---------------------------------------------------------------------------------------------
// Output.
// ---------------------------------------------------------------------------------------------

impl Real {
    /// The value rounded to `digits` digits after the decimal point, ties to even, decided by
    /// exact comparisons with the rounding boundaries (format as in [`decimal`]). The
    /// comparisons are not recorded in [`stats`].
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
    fn display_prefix(&self, max_chars: usize) -> String {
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

// ---------------------------------------------------------------------------------------------
// The linearised DAG: evaluation, refinement and the separation bound.
// ---------------------------------------------------------------------------------------------

/// One operation of a [`Program`]; operands are indices of earlier instructions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Op<'a> {
    Zero,
    Leaf(&'a BigInt, &'a BigInt),
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    Sqrt(usize),
}

struct Instr<'a> {
    op: Op<'a>,
    /// A sign known without further work (cached sign, filter, or a square root).
    known: Option<Sign>,
}

/// The DAG in topological order with structurally equal nodes merged, so that every
/// evaluation is a loop (no recursion) and shared sub-expressions are evaluated once.
struct Program<'a> {
    ins: Vec<Instr<'a>>,
    root: usize,
    /// Distinct square-root instructions: the degree of the value is at most `2^sqrt_count`.
    sqrt_count: usize,
}

/// Integer bounds `(lo, hi)` at scale `2^-p`.
type Bounds = (BigInt, BigInt);
type Interval = Option<Bounds>;

impl<'a> Program<'a> {
    fn new(root: &'a Node) -> Program<'a> {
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
    fn eval_sqrt_sum(&self) -> Option<SqrtSum> {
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
    fn eval(&self, p: u64) -> Interval {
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
    fn tower_sign(&self, work: u64) -> Option<Sign> {
        use super::tower::{Frac, Tower};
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

    /// BFMSS: with `u`, `l` from the rules in `proofs/separation-bound.md` and
    /// `D = 2^sqrt_count`, a non-zero value has `|E| ≥ 1 / (u^(D−1) · l) ≥ 2^-k` for the
    /// returned `k` (saturated at `u64::MAX`).
    fn bound_bits(&self) -> u64 {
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

    /// Refine at increasing precision until the interval excludes zero or lies within the
    /// separation bound; `cap` limits the precision.
    fn refine_sign(&self, cap: u64) -> Result<(Sign, Settled), PrecisionLimit> {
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
fn ceil_shr(x: BigInt, p: usize) -> BigInt {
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
pub(super) fn mul_interval(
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
fn square_interval((l, h): &(BigInt, BigInt), p: usize) -> (BigInt, BigInt) {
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
fn div_interval(x: &(BigInt, BigInt), y: &(BigInt, BigInt), p: usize) -> Interval {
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
pub(super) fn sqrt_interval((l, h): &(BigInt, BigInt), p: usize) -> Interval {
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

/// An upper bound `m · 2^e` with a 64-bit mantissa (`m ≥ 2^63`, or `m = 0` for zero),
/// rounded up after every operation: the bound's quantities grow doubly exponentially with
/// the depth, so they are never computed exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Ub {
    m: u64,
    e: i64,
}

impl Ub {
    const ZERO: Ub = Ub { m: 0, e: 0 };
    const ONE: Ub = Ub { m: 1 << 63, e: -63 };

    /// `x · 2^e` rounded up to 64 significant bits.
    fn round_up(x: u128, e: i64) -> Ub {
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

    fn from_biguint(n: &BigUint) -> Ub {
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

    fn mul(self, o: Ub) -> Ub {
        if self.m == 0 || o.m == 0 {
            return Ub::ZERO;
        }
        Ub::round_up(
            u128::from(self.m) * u128::from(o.m),
            self.e.saturating_add(o.e),
        )
    }

    fn add(self, o: Ub) -> Ub {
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
    fn sqrt(self) -> Ub {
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
    fn at_least(self, o: Ub) -> bool {
        match (self.m, o.m) {
            (_, 0) => true,
            (0, _) => false,
            _ => (self.e, self.m) >= (o.e, o.m),
        }
    }

    /// An integer `b ≥ 0` with `self ≤ 2^b`; 0 for bounds up to 1.
    fn log2_ceil(self) -> u64 {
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

// ---------------------------------------------------------------------------------------------
// Display.
// ---------------------------------------------------------------------------------------------

/// Binding strength of a printed node: `Sum` (`a + b`), `Product` (`a*b`, `a/b`, `p/q`),
/// `Unary` (`-a`, `-3`), `Atom` (integers, `sqrt(…)`).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Unary,
    Atom,
}

impl Real {
    fn prec(&self) -> Prec {
        match &self.0.kind {
            Kind::Leaf(q) if !q.denom().is_one() => Prec::Product,
            Kind::Leaf(q) if q.is_negative() => Prec::Unary,
            Kind::Leaf(_) | Kind::Sqrt(_) => Prec::Atom,
            Kind::Neg(_) => Prec::Unary,
            Kind::Add(..) | Kind::Sub(..) => Prec::Sum,
            Kind::Mul(..) | Kind::Div(..) => Prec::Product,
        }
    }
}

enum Piece<'a> {
    Node(&'a Real),
    Text(&'static str),
    /// `|q|` of a negative leaf printed after a flipped operator.
    Magnitude(&'a Rational),
}

/// Push `x`, in parentheses when asked (pieces are pushed in reverse order).
fn push_operand<'a>(stack: &mut Vec<Piece<'a>>, x: &'a Real, parens: bool) {
    if parens {
        stack.push(Piece::Text(")"));
        stack.push(Piece::Node(x));
        stack.push(Piece::Text("("));
    } else {
        stack.push(Piece::Node(x));
    }
}

impl fmt::Display for Real {
    /// The project's textual syntax (`3/2 + 2*sqrt(3) - 1/5*sqrt(7)`), read back exactly by
    /// [`crate::exact::syntax::parse_real`]. Parentheses appear only where the value would
    /// change without them. Shared sub-expressions are printed once per use.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut stack = vec![Piece::Node(self)];
        while let Some(piece) = stack.pop() {
            let x = match piece {
                Piece::Text(t) => {
                    f.write_str(t)?;
                    continue;
                }
                Piece::Magnitude(q) => {
                    f.write_str(&rational::format_rational(&q.abs()))?;
                    continue;
                }
                Piece::Node(x) => x,
            };
            match &x.0.kind {
                Kind::Leaf(q) => f.write_str(&rational::format_rational(q))?,
                Kind::Sqrt(a) => {
                    stack.push(Piece::Text(")"));
                    stack.push(Piece::Node(a));
                    f.write_str("sqrt(")?;
                }
                Kind::Neg(a) => {
                    push_operand(&mut stack, a, a.prec() == Prec::Sum || a.0.lead_minus);
                    f.write_str("-")?;
                }
                Kind::Add(a, b) | Kind::Sub(a, b) => {
                    let minus = matches!(x.0.kind, Kind::Sub(..));
                    // A negative right operand flips the operator: `a - 3` for `a + (−3)`.
                    let (flipped, operand): (bool, Piece<'_>) = match (&b.0.kind, minus) {
                        (Kind::Leaf(q), _) if q.is_negative() => (true, Piece::Magnitude(q)),
                        (Kind::Neg(c), false) => (true, Piece::Node(c)),
                        _ => (false, Piece::Node(b)),
                    };
                    let shown_minus = minus != flipped;
                    match operand {
                        Piece::Node(c) => {
                            let parens = c.0.lead_minus || (shown_minus && c.prec() == Prec::Sum);
                            push_operand(&mut stack, c, parens);
                        }
                        other => stack.push(other),
                    }
                    stack.push(Piece::Text(if shown_minus { " - " } else { " + " }));
                    stack.push(Piece::Node(a));
                }
                Kind::Mul(a, b) | Kind::Div(a, b) => {
                    let divide = matches!(x.0.kind, Kind::Div(..));
                    let right_parens = b.0.lead_minus
                        || b.prec() == Prec::Sum
                        || (divide && b.prec() == Prec::Product);
                    push_operand(&mut stack, b, right_parens);
                    stack.push(Piece::Text(if divide { "/" } else { "*" }));
                    push_operand(&mut stack, a, a.prec() == Prec::Sum);
                }
            }
        }
        Ok(())
    }
}

impl fmt::Debug for Real {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Real({})", self.display_prefix(200))
    }
}

// ---------------------------------------------------------------------------------------------
// Comparisons, conversions and operators.
// ---------------------------------------------------------------------------------------------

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

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(BigInt::from(n), BigInt::from(d))
    }

    fn int(n: i64) -> Real {
        Real::from_integer(n)
    }

    fn sqrt(n: i64) -> Real {
        int(n).sqrt().unwrap()
    }

    fn settled_by(x: &Real) -> Settled {
        x.decide_in_scope().1
    }

    /// A leaf's cached enclosure (the filters' fast conversion, `proofs/double-filters.md`)
    /// holds its value, also for operands of hundreds of bits whose quotient needs rounding,
    /// and `Real::enclose_f64` still gives a leaf the exact two-ulp rounding.
    #[test]
    fn leaf_enclosures_hold_their_values() {
        let mut rng = crate::gen::Rng(0x1eaf);
        let mut next = || rng.next_u64() >> 11;
        for round in 0..2000 {
            let big = |k: u64, next: &mut dyn FnMut() -> u64| {
                (0..k).fold(BigInt::from(1 + next() % 1000), |acc, _| {
                    acc * BigInt::from(1u64 << 40) + BigInt::from(next())
                })
            };
            let (kn, kd) = (next() % 8, next() % 8);
            let n = big(kn, &mut next) * if round % 2 == 0 { 1 } else { -1 };
            let d = big(kd, &mut next);
            let v = Rational::new(n, d);
            let x = Real::from_rational(v.clone());
            let (lo, hi) = x.enclose_cached_f64();
            let exact = |f: f64| rational::from_f64_exact(f).unwrap();
            assert!(exact(lo) <= v && v <= exact(hi), "round {round}: {lo} {hi}");
            assert_eq!(x.enclose_f64(), rational::enclose_f64(&v), "round {round}");
        }
    }

    #[test]
    fn reals_can_cross_threads() {
        fn check<T: Send + Sync>() {}
        check::<Real>();
    }

    #[test]
    fn shifts_of_negative_bigints_floor() {
        // The interval code relies on `>>` flooring (num-bigint's documented behaviour).
        assert_eq!(BigInt::from(-5) >> 1usize, BigInt::from(-3));
        assert_eq!(BigInt::from(5) >> 1usize, BigInt::from(2));
        assert_eq!(ceil_shr(BigInt::from(-5), 1), BigInt::from(-2));
        assert_eq!(ceil_shr(BigInt::from(5), 1), BigInt::from(3));
        assert_eq!(ceil_shr(BigInt::from(4), 1), BigInt::from(2));
    }

    #[test]
    fn interval_products_match_the_four_corners() {
        let vals = [-7i64, -3, -1, 0, 2, 5];
        let mut checked = 0;
        for &al in &vals {
            for &ah in vals.iter().filter(|&&h| h >= al) {
                for &bl in &vals {
                    for &bh in vals.iter().filter(|&&h| h >= bl) {
                        let a = (BigInt::from(al), BigInt::from(ah));
                        let b = (BigInt::from(bl), BigInt::from(bh));
                        let c = [al * bl, al * bh, ah * bl, ah * bh];
                        let want = (*c.iter().min().unwrap(), *c.iter().max().unwrap());
                        let got = mul_interval(&a, &b, 0);
                        assert_eq!(got, (BigInt::from(want.0), BigInt::from(want.1)));
                        if (al, ah) == (bl, bh) {
                            let s = square_interval(&a, 0);
                            let sq_lo = if al <= 0 && ah >= 0 {
                                0
                            } else {
                                (al * al).min(ah * ah)
                            };
                            assert_eq!(s, (BigInt::from(sq_lo), BigInt::from(want.1)));
                        }
                        if bl > 0 || bh < 0 {
                            // Quotients at p = 0 against exact rational corners.
                            let got = div_interval(&a, &b, 0).unwrap();
                            let corners = [q(al, bl), q(al, bh), q(ah, bl), q(ah, bh)];
                            let lo = corners.iter().min().unwrap().floor().to_integer();
                            let hi = corners.iter().max().unwrap().ceil().to_integer();
                            assert_eq!(got, (lo, hi), "[{al},{ah}]/[{bl},{bh}]");
                        } else {
                            assert!(div_interval(&a, &b, 0).is_none());
                        }
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 200);
    }

    #[test]
    fn upper_bounds_round_up() {
        let big = BigUint::from(10u32).pow(50) + 1u32;
        let b = Ub::from_biguint(&big);
        let bound = BigUint::from(b.m) << b.e as usize;
        assert!(bound >= big && bound - &big < BigUint::from(10u32).pow(50) >> 60usize);
        let huge = BigUint::one() << 500usize;
        assert_eq!(Ub::from_biguint(&huge).log2_ceil(), 500);
        assert_eq!(Ub::from_biguint(&(&huge + 1u32)).log2_ceil(), 501);
        assert_eq!(Ub::from_biguint(&(huge.clone() - 1u32)).log2_ceil(), 500);
        assert_eq!(Ub::ONE.log2_ceil(), 0);
        assert_eq!(Ub::round_up(5, 0).log2_ceil(), 3);
        assert_eq!(Ub::round_up(9, 0).sqrt(), Ub::round_up(3, 0));
        let two = Ub::round_up(2, 0).sqrt();
        // √2 rounded up to 64 bits: above √2, below √2 + 2^-62.
        let x = b_to_f64(two);
        assert!(x >= 2f64.sqrt() && x < 2f64.sqrt() + 1e-15);
        let s = Ub::round_up(u128::MAX, 0).add(Ub::round_up(1, 0));
        assert_eq!(s.log2_ceil(), 129);
        let t = Ub::round_up(3, 0).add(Ub::round_up(1, -200));
        assert!(t.at_least(Ub::round_up(3, 0)) && t != Ub::round_up(3, 0));
        assert_eq!(
            Ub::round_up(6, 0).mul(Ub::round_up(7, 0)),
            Ub::round_up(42, 0)
        );
    }

    fn b_to_f64(b: Ub) -> f64 {
        b.m as f64 * 2f64.powi(b.e as i32)
    }

    #[test]
    fn the_filter_decides_plain_signs_without_big_integers() {
        let x = sqrt(2).add(&sqrt(3)).sub(&int(3));
        assert_eq!(settled_by(&x), Settled::Filter);
        assert_eq!(x.sign(), Sign::Positive);
        let (lo, hi) = x.0.enc;
        let v = 2f64.sqrt() + 3f64.sqrt() - 3.0;
        assert!(lo <= v && v <= hi && hi - lo < 1e-14);
    }

    #[test]
    fn exact_evaluation_finds_symbolic_zeros() {
        let x = sqrt(2).mul(&sqrt(3)).sub(&sqrt(6));
        assert_eq!(x.decide_in_scope(), (Sign::Zero, Settled::SymbolicZero));
        let y = sqrt(8).sub(&sqrt(2).mul(&int(2)));
        assert_eq!(y.decide_in_scope(), (Sign::Zero, Settled::SymbolicZero));
    }

    #[test]
    fn nested_roots_need_the_separation_bound() {
        let two = sqrt(2);
        let x = int(3)
            .add(&two.mul(&int(2)))
            .sqrt()
            .unwrap()
            .sub(&int(1))
            .sub(&two);
        assert!(!x.0.sqrt_sum_form);
        assert_eq!(x.decide_in_scope(), (Sign::Zero, Settled::SeparationBound));
        let program = Program::new(&x.0);
        assert_eq!(program.sqrt_count, 2);
        let k = program.bound_bits();
        assert!(k > 0 && k < 200, "k = {k}");
    }

    #[test]
    fn structurally_equal_nodes_are_merged() {
        // √2 built twice counts once in the degree bound.
        let x = sqrt(2).add(&sqrt(2)).sub(&sqrt(8));
        assert_eq!(Program::new(&x.0).sqrt_count, 2);
        let a = sqrt(5).add(&int(1));
        let b = sqrt(5).add(&int(1));
        let d = a.sub(&b);
        let program = Program::new(&d.0);
        assert_eq!(program.ins[program.root].op, Op::Zero);
        assert_eq!(program.sqrt_count, 1);
    }

    #[test]
    fn capped_signs_refuse_instead_of_guessing() {
        // √(c² + 2 + 2c√2) − c − √2 = 0 with c = 10^30: the bound is a few hundred bits.
        let two = sqrt(2);
        let c = Real::from(BigInt::from(10).pow(30));
        let arg = c.mul(&c).add(&int(2)).add(&int(2).mul(&c).mul(&two));
        let x = arg.sqrt().unwrap().sub(&c).sub(&two);
        let e = x.try_sign_within(64).unwrap_err();
        assert_eq!(e.limit_bits, 64);
        assert!(e.bound_bits > 128, "{e:?}");
        assert_eq!(x.try_sign_within(100_000), Ok(Sign::Zero));
        // Once decided the cached sign is returned whatever the cap.
        assert_eq!(x.try_sign_within(1), Ok(Sign::Zero));
        // A non-zero value decided by refinement within the cap.
        let tiny = sqrt(2).sub(&Real::from_rational(Rational::new(
            "14142135623730950488016887242097".parse().unwrap(),
            BigInt::from(10).pow(31),
        )));
        assert_eq!(tiny.try_sign_within(256), Ok(Sign::Negative));
    }

    #[test]
    fn deep_chains_do_not_overflow_the_stack() {
        let r = sqrt(2);
        let mut x = Real::zero();
        for _ in 0..200_000 {
            x = x.add(&r);
        }
        assert_eq!(x.sign(), Sign::Positive);
        assert!(x.display_prefix(30).ends_with('…'));
        let mut y = x.clone();
        for _ in 0..200_000 {
            y = y.sub(&r);
        }
        // 200000 √2 − 200000 √2: one radical, exact evaluation.
        assert_eq!(y.decide_in_scope(), (Sign::Zero, Settled::SymbolicZero));
        drop(x);
        drop(y);
    }

    #[test]
    fn display_uses_parentheses_only_where_needed() {
        let a = sqrt(2);
        let b = sqrt(3);
        let cases: Vec<(Real, &str)> = vec![
            (a.add(&b).mul(&int(2)), "(sqrt(2) + sqrt(3))*2"),
            (a.sub(&b.add(&int(1))), "sqrt(2) - (sqrt(3) + 1)"),
            (a.add(&b.sub(&int(1))), "sqrt(2) + sqrt(3) - 1"),
            (a.div(&b.mul(&a)).unwrap(), "sqrt(2)/(sqrt(3)*sqrt(2))"),
            (a.mul(&Real::from_rational(q(1, 3))), "sqrt(2)*1/3"),
            (
                a.div(&Real::from_rational(q(1, 3))).unwrap(),
                "sqrt(2)/(1/3)",
            ),
            (a.add(&int(-3)), "sqrt(2) - 3"),
            (a.sub(&Real::from_rational(q(-3, 4))), "sqrt(2) + 3/4"),
            (a.neg(), "-sqrt(2)"),
            (a.add(&b).neg(), "-(sqrt(2) + sqrt(3))"),
            (b.add(&a.neg()), "sqrt(3) - sqrt(2)"),
            (b.sub(&a.neg()), "sqrt(3) - (-sqrt(2))"),
            (b.mul(&a.neg()), "sqrt(3)*(-sqrt(2))"),
            (a.neg().mul(&b), "-sqrt(2)*sqrt(3)"),
            (a.add(&a.neg().mul(&b)), "sqrt(2) + (-sqrt(2)*sqrt(3))"),
            (int(5).add(&a).sqrt().unwrap(), "sqrt(5 + sqrt(2))"),
        ];
        for (x, want) in cases {
            assert_eq!(x.to_string(), want);
        }
        let s = SqrtSum::from_rational(q(3, 2)) + SqrtSum::sqrt(&q(12, 1)).unwrap()
            - SqrtSum::sqrt(&q(7, 1)).unwrap().mul_rational(&q(1, 5));
        assert_eq!(Real::from_sqrt_sum(&s).to_string(), s.to_string());
    }

    #[test]
    fn negative_radicands_quote_the_argument() {
        let x = sqrt(2).sub(&int(2));
        match x.sqrt() {
            Err(ExactError::NegativeRadicand(s)) => assert_eq!(s, "sqrt(2) - 2"),
            other => panic!("{other:?}"),
        }
    }
}

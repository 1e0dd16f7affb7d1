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

use std::sync::{Arc, OnceLock};

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

use super::rational::{self, isqrt_exact};
use super::stats::{self, Rung, Settled};
use super::{ExactError, OneRoot, Rational, Sign, SqrtSum};

mod bound;
mod display;
mod ops;
mod output;
mod program;

use display::Prec;
use program::Program;
pub(super) use program::{mul_interval, sqrt_interval};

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
///
/// ```
/// use vigil::exact::{Real, Sign};
/// // √(3 + 2√2) − 1 − √2 is exactly zero: a nested radical, beyond K1.
/// let two = Real::from_integer(2);
/// let nested = Real::from_integer(3).add(&two.mul(&two.sqrt().unwrap())).sqrt().unwrap();
/// let d = nested.sub(&Real::from_integer(1)).sub(&two.sqrt().unwrap());
/// assert_eq!(d.sign(), Sign::Zero);
/// assert!(d.is_zero());
/// assert_eq!(nested.to_decimal(4), "2.4142");
/// ```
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

#[cfg(test)]
mod tests;

//! The `SqrtSum` rung: exact finite sums `c_1 √q_1 + … + c_m √q_m` (rational `c_k`, `q_k`).
//!
//! Canonical form: a rational part plus terms `c √k` with `c ≠ 0` and integer radicands
//! `k > 1` that are not perfect squares, contain no square of a prime below 100, lie in
//! pairwise distinct square classes, and are sorted increasingly. Two radicands are in the
//! same square class iff their product is a perfect square (decided with integer square
//! roots, never by factoring), and terms of one class are merged ("folded") into one.
//!
//! By Besicovitch's theorem (see `proofs/sqrtsum-zero.md`) the square roots of distinct
//! square-free integers are linearly independent over Q, so a folded sum is zero iff it has
//! no terms: the zero test is symbolic and exact. Non-zero signs come from a certified
//! double-interval filter, then big-integer interval refinement at doubling precision.
//!
//! Radicands below 101² = 10201 are square-free once the small primes are stripped, so for
//! them the representation is unique and equal values print identically. Larger radicands
//! may keep a square factor made of primes >= 101; they are then still folded correctly
//! (equality and signs are exact), but the radicand chosen for a class can depend on how the
//! value was built.
//!
//! Input rationals are expected to be what every `Ratio` constructor except `new_raw`
//! produces (non-zero denominator); the fallible constructors reject zero denominators.

use std::cmp::Ordering;
use std::fmt;
use std::sync::OnceLock;

use num_bigint::{BigInt, BigUint, Sign as BigSign};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::rational::{self, isqrt_exact, mod_u64};
use super::stats::{self, Rung, Settled};
use super::{decimal, ExactError, Rational, Sign};

mod ops;

/// Primes below 100, whose squares are stripped from radicands.
const SMALL_PRIMES: [u64; 25] = [
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89, 97,
];

const fn product(ps: &[u64]) -> u64 {
    let mut acc = 1u64;
    let mut i = 0;
    while i < ps.len() {
        acc *= ps[i];
        i += 1;
    }
    acc
}

/// The first 15 small primes multiply to < 2^64, the other 10 too: two residues of a big
/// integer give its residues modulo all 25 primes.
const GROUP_A: u64 = product(&[2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47]);
const GROUP_B: u64 = product(&[53, 59, 61, 67, 71, 73, 79, 83, 89, 97]);
/// Primes used as quadratic-residue filters for the square-class test (each rejects about
/// half of the pairs in different classes).
const FILTER_PRIMES: [u64; 6] = [101, 103, 107, 109, 113, 127];
const GROUP_C: u64 = product(&FILTER_PRIMES);
/// 101²: after stripping squares of primes < 100, any radicand below this is square-free.
const SQUARE_FREE_BELOW: u64 = 101 * 101;

const QR64: u128 = rational::square_residues(64);
const QR_FILTER: [u128; 6] = [
    rational::square_residues(101),
    rational::square_residues(103),
    rational::square_residues(107),
    rational::square_residues(109),
    rational::square_residues(113),
    rational::square_residues(127),
];

/// Starting precision (bits after the binary point) of the refinement.
const START_PRECISION: usize = 128;

/// One term `coef · √rad`, caching what depends on the radicand only: a certified enclosure
/// of `√rad` for the filter and the class key for folding.
#[derive(Clone, Debug)]
struct Term {
    coef: Rational,
    /// `> 1`, not a perfect square, no `p²` with `p < 100` divides it.
    rad: BigInt,
    sqrt_lo: f64,
    sqrt_hi: f64,
    key: ClassKey,
}

impl Term {
    /// `mask` is the set of small primes dividing `rad` (see [`ClassKey::mask`]); callers
    /// know it without dividing, and debug builds check it.
    fn new(coef: Rational, rad: BigInt, mask: u32) -> Term {
        debug_assert_eq!(mask, small_prime_mask(rad.magnitude()));
        let (lo, hi) = rational::enclose_integer(&rad);
        let key = class_key(&rad, mask);
        // IEEE sqrt is correctly rounded, so one step outwards is a valid bound; lo >= 2 > 0.
        Term {
            coef,
            rad,
            sqrt_lo: lo.sqrt().next_down(),
            sqrt_hi: hi.sqrt().next_up(),
            key,
        }
    }

    /// The same radical with another coefficient (the cached data stays valid).
    fn with_coef(&self, coef: Rational) -> Term {
        Term {
            coef,
            rad: self.rad.clone(),
            sqrt_lo: self.sqrt_lo,
            sqrt_hi: self.sqrt_hi,
            key: self.key,
        }
    }

    fn negated(&self) -> Term {
        self.with_coef(-&self.coef)
    }

    fn same(&self, other: &Term) -> bool {
        self.rad == other.rad && self.coef == other.coef
    }
}

/// An exact sum of rational multiples of square roots of rationals.
///
/// Equality and ordering are exact (`Eq` via the symbolic zero test of the difference, `Ord`
/// via its sign). There is deliberately no `Hash`: the representation is only guaranteed
/// unique for radicands below 10201 (see the module docs).
///
/// ```
/// use vigil::exact::{Rational, Sign, SqrtSum};
/// let q = |n: i64| Rational::from_integer(n.into());
/// let (r2, r8) = (SqrtSum::sqrt(&q(2)).unwrap(), SqrtSum::sqrt(&q(8)).unwrap());
/// // √8 − 2√2 is exactly zero: decided symbolically, not by rounding.
/// assert!((&r8 - &(&r2 + &r2)).is_zero());
/// // √2 + √3 against √10: a sign no double can be trusted with near ties, decided exactly.
/// let lhs = &r2 + &SqrtSum::sqrt(&q(3)).unwrap();
/// assert_eq!((&lhs - &SqrtSum::sqrt(&q(10)).unwrap()).sign(), Sign::Negative);
/// assert_eq!(r2.to_decimal(6), "1.414214");
/// ```
#[derive(Clone, Debug)]
pub struct SqrtSum {
    /// The part with radicand 1; kept apart so that pure rationals never allocate terms.
    rational: Rational,
    /// Folded terms with radicands > 1, sorted by radicand.
    terms: Vec<Term>,
}

fn one_bigint() -> &'static BigInt {
    static ONE: OnceLock<BigInt> = OnceLock::new();
    ONE.get_or_init(BigInt::one)
}

/// `n = k² · m` with no `p²` (`p < 100`) dividing `m`; returns `(k, m, mask of m)`. Trial
/// division by residues only: correctness of the rung never depends on this being complete.
pub(crate) fn strip_small_squares(mut n: BigUint) -> (BigUint, BigUint, u32) {
    let mut k = BigUint::one();
    let mut mask = 0u32;
    if n.is_zero() {
        return (k, n, mask);
    }
    let ra = mod_u64(&n, GROUP_A);
    let rb = mod_u64(&n, GROUP_B);
    for (i, &p) in SMALL_PRIMES.iter().enumerate() {
        let residue = if i < 15 { ra } else { rb };
        if !residue.is_multiple_of(p) {
            continue;
        }
        let p2 = p * p;
        loop {
            let r = mod_u64(&n, p2);
            if r != 0 {
                // p still divides n iff it divides n mod p².
                if r.is_multiple_of(p) {
                    mask |= 1 << i;
                }
                break;
            }
            n /= p2;
            k *= p;
        }
    }
    (k, n, mask)
}

/// Bit i set iff `SMALL_PRIMES[i]` divides `n`.
fn small_prime_mask(n: &BigUint) -> u32 {
    let ra = mod_u64(n, GROUP_A);
    let rb = mod_u64(n, GROUP_B);
    let mut mask = 0u32;
    for (i, &p) in SMALL_PRIMES.iter().enumerate() {
        let residue = if i < 15 { ra } else { rb };
        if residue.is_multiple_of(p) {
            mask |= 1 << i;
        }
    }
    mask
}

/// Cheap invariants of a square class, to skip most exact class tests.
#[derive(Clone, Copy, Debug)]
struct ClassKey {
    square_free: bool,
    /// Bit i set iff `SMALL_PRIMES[i]` divides the radicand; equal within a class because
    /// stripped radicands carry each small prime to the power 0 or 1 of the square-free part.
    mask: u32,
    low: u64,
    res: u64,
}

fn class_key(rad: &BigInt, mask: u32) -> ClassKey {
    let m = rad.magnitude();
    let square_free = m.to_u64().is_some_and(|v| v < SQUARE_FREE_BELOW);
    ClassKey {
        square_free,
        mask,
        // Invariant: a zero radicand has no digits, and 0 is its low 64 bits.
        low: m.iter_u64_digits().next().unwrap_or(0),
        res: mod_u64(m, GROUP_C),
    }
}

/// False when `a · b` is certainly not a square (so the radicands are in different classes).
/// Assumes the two radicands differ.
fn maybe_same_class(a: &ClassKey, b: &ClassKey) -> bool {
    if (a.square_free && b.square_free) || a.mask != b.mask {
        return false;
    }
    if QR64 >> (a.low.wrapping_mul(b.low) & 63) & 1 == 0 {
        return false;
    }
    FILTER_PRIMES.iter().zip(QR_FILTER).all(|(&q, qr)| {
        let x = (a.res % q) * (b.res % q) % q;
        qr >> x & 1 == 1
    })
}

/// If `a` and `b` are in the same square class, `Some((g, ra, rb))` with `g = gcd(a, b)` (in
/// that class too) and `√a = ra √g`, `√b = rb √g`.
///
/// With `g = gcd(a, b)` the cofactors `a/g`, `b/g` are coprime, so `a b = g² (a/g)(b/g)` is a
/// square iff both cofactors are.
fn same_class(a: &BigInt, b: &BigInt) -> Option<(BigInt, BigInt, BigInt)> {
    let g = rational::gcd(a, b);
    if g.is_zero() {
        return None;
    }
    let ra = isqrt_exact(&(a / &g))?;
    let rb = isqrt_exact(&(b / &g))?;
    Some((g, ra, rb))
}

/// Bring terms to canonical form: merge equal radicands, then merge square classes, drop
/// zero coefficients, sort by radicand.
fn fold(mut terms: Vec<Term>) -> Vec<Term> {
    terms.retain(|t| !t.coef.is_zero());
    if terms.len() <= 1 {
        return terms;
    }
    terms.sort_by(|a, b| a.rad.cmp(&b.rad));
    let mut merged: Vec<Term> = Vec::with_capacity(terms.len());
    for t in terms {
        match merged.last_mut() {
            Some(last) if last.rad == t.rad => last.coef = rational::add(&last.coef, &t.coef),
            _ => merged.push(t),
        }
    }
    merged.retain(|t| !t.coef.is_zero());
    // Distinct radicands below 10201 are distinct square-free numbers, hence distinct classes.
    let all_square_free = merged.iter().all(|t| t.key.square_free);
    if merged.len() <= 1 || all_square_free {
        return merged;
    }
    merge_classes(merged)
}

/// Merge terms whose radicands lie in one square class (the relation is an equivalence, so
/// comparing with any member of a group suffices). The class keeps `gcd` of the radicands.
fn merge_classes(terms: Vec<Term>) -> Vec<Term> {
    let mut groups: Vec<Term> = Vec::with_capacity(terms.len());
    let mut changed = false;
    for t in terms {
        let mut placed = false;
        for g in groups.iter_mut() {
            if !maybe_same_class(&g.key, &t.key) {
                continue;
            }
            if let Some((rep, rg, rt)) = same_class(&g.rad, &t.rad) {
                let coef = rational::add(
                    &rational::mul_int(&g.coef, &rg),
                    &rational::mul_int(&t.coef, &rt),
                );
                *g = if rep == g.rad {
                    g.with_coef(coef)
                } else {
                    // gcd of two members of a class: same small primes.
                    Term::new(coef, rep, g.key.mask)
                };
                placed = true;
                changed = true;
                break;
            }
        }
        if !placed {
            groups.push(t);
        }
    }
    let mut out: Vec<Term> = groups.into_iter().filter(|t| !t.coef.is_zero()).collect();
    if changed {
        out.sort_by(|a, b| a.rad.cmp(&b.rad));
    }
    out
}

/// Product of two terms: `√a √b = g √((a/g)(b/g))` with `g = gcd(a, b)`. The cofactor product
/// of two stripped radicands is stripped again (coprime factors), but it may be a square.
fn multiply_terms(a: &Term, b: &Term, rational: &mut Rational, out: &mut Vec<Term>) {
    let coef = rational::mul(&a.coef, &b.coef);
    if a.rad == b.rad {
        *rational = rational::add(rational, &rational::mul_int(&coef, &a.rad));
        return;
    }
    match radical_product(a, b) {
        RadicalProduct::Rational(k) => {
            *rational = rational::add(rational, &rational::mul_int(&coef, &k))
        }
        RadicalProduct::Term(k, t) => {
            let coef = if k.is_one() {
                coef
            } else {
                rational::mul_int(&coef, &k)
            };
            out.push(t.with_coef(coef));
        }
    }
}

/// `√a · √b` for two distinct stripped radicands: `k` (a square product) or `k √m`.
#[derive(Clone)]
enum RadicalProduct {
    Rational(BigInt),
    /// The factor k and a term `1 · √m` (its cached data reused).
    Term(BigInt, Term),
}

/// Products of radicand pairs met before on this thread. The same few radicands (lengths of a
/// scene's segments, its guards' d_M) multiply again and again; each product costs a gcd, an
/// integer square root and a class key, so they are remembered (bounded: cleared when full).
const RADICAL_MEMO_SIZE: usize = 1 << 14;

thread_local! {
    static RADICAL_MEMO: std::cell::RefCell<std::collections::HashMap<(BigInt, BigInt), RadicalProduct>> =
        std::cell::RefCell::new(std::collections::HashMap::new());
}

fn radical_product(a: &Term, b: &Term) -> RadicalProduct {
    let (x, y) = if a.rad <= b.rad { (a, b) } else { (b, a) };
    let key = (x.rad.clone(), y.rad.clone());
    if let Some(p) = RADICAL_MEMO.with(|m| m.borrow().get(&key).cloned()) {
        return p;
    }
    let g = rational::gcd(&x.rad, &y.rad);
    let (m, k) = if g.is_one() {
        (&x.rad * &y.rad, BigInt::one())
    } else {
        ((&x.rad / &g) * (&y.rad / &g), g)
    };
    let p = match isqrt_exact(&m) {
        Some(root) => RadicalProduct::Rational(k * root),
        // A small prime divides at most one of the coprime stripped cofactors, exactly when
        // it divides one of a, b but not both.
        None => RadicalProduct::Term(k, Term::new(Rational::one(), m, x.key.mask ^ y.key.mask)),
    };
    RADICAL_MEMO.with(|memo| {
        let mut memo = memo.borrow_mut();
        if memo.len() >= RADICAL_MEMO_SIZE {
            memo.clear();
        }
        memo.insert(key, p.clone());
    });
    p
}

/// Outward-rounded product of `[cl, ch] × [sl, sh]` with `sl > 0`. NaN (from `0 · ∞`) makes
/// the filter fail, which is safe.
fn mul_interval(cl: f64, ch: f64, sl: f64, sh: f64) -> (f64, f64) {
    let lo = if cl >= 0.0 { cl * sl } else { cl * sh };
    let hi = if ch >= 0.0 { ch * sh } else { ch * sl };
    (lo.next_down(), hi.next_up())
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

impl Default for SqrtSum {
    fn default() -> Self {
        SqrtSum::zero()
    }
}

impl SqrtSum {
    /// The number 0.
    pub fn zero() -> SqrtSum {
        SqrtSum {
            rational: Rational::zero(),
            terms: Vec::new(),
        }
    }

    /// The number 1.
    pub fn one() -> SqrtSum {
        SqrtSum::from_rational(Rational::one())
    }

    /// A rational number (no allocation beyond the rational itself).
    pub fn from_rational(q: Rational) -> SqrtSum {
        SqrtSum {
            rational: q,
            terms: Vec::new(),
        }
    }

    /// A machine integer.
    pub fn from_integer(n: i64) -> SqrtSum {
        SqrtSum::from_rational(Rational::from_integer(BigInt::from(n)))
    }

    /// `√q`; `√0 = 0`, and `q < 0` is [`ExactError::NegativeRadicand`].
    ///
    /// `√(p/d) = √(p d) / d` makes the radicand an integer.
    pub fn sqrt(q: &Rational) -> Result<SqrtSum, ExactError> {
        SqrtSum::scaled_sqrt(Rational::one(), q)
    }

    /// `c · √q`, with the same errors as [`SqrtSum::sqrt`] (checked even when `c = 0`).
    ///
    /// A zero denominator (only constructible with `Ratio::new_raw`) is `DivisionByZero`.
    pub fn scaled_sqrt(c: Rational, q: &Rational) -> Result<SqrtSum, ExactError> {
        if q.denom().is_zero() || c.denom().is_zero() {
            return Err(ExactError::DivisionByZero);
        }
        if q.is_negative() {
            return Err(ExactError::NegativeRadicand(rational::format_rational(q)));
        }
        Ok(SqrtSum::scaled_sqrt_checked(c, q))
    }

    /// `c · √q` once `q ≥ 0` and both denominators are non-zero have been established (by
    /// [`SqrtSum::scaled_sqrt`]'s checks, or by the type [`super::signed::NonNegative`]).
    pub(crate) fn scaled_sqrt_checked(c: Rational, q: &Rational) -> SqrtSum {
        if q.is_zero() || c.is_zero() {
            return SqrtSum::zero();
        }
        let (n, d) = (q.numer().magnitude(), q.denom().magnitude());
        let nd = if d.is_one() { n.clone() } else { n * d };
        let (k, m, mask) = strip_small_squares(nd);
        // √q = k √m / d.
        let coef = if k.is_one() && d.is_one() {
            c
        } else {
            let kd = rational::reduced(
                BigInt::from_biguint(BigSign::Plus, k),
                BigInt::from_biguint(BigSign::Plus, d.clone()),
            );
            rational::mul(&c, &kd)
        };
        let m = BigInt::from_biguint(BigSign::Plus, m);
        match isqrt_exact(&m) {
            Some(root) => SqrtSum::from_rational(rational::mul_int(&coef, &root)),
            None => SqrtSum {
                rational: Rational::zero(),
                terms: vec![Term::new(coef, m, mask)],
            },
        }
    }

    /// Exactly zero? Symbolic and free: a folded sum is zero iff it has no terms (Besicovitch).
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty() && self.rational.is_zero()
    }

    /// `Some(q)` iff the value is rational (folded form has no radical terms).
    pub fn as_rational(&self) -> Option<Rational> {
        self.terms.is_empty().then(|| self.rational.clone())
    }

    /// Whether the value is rational.
    pub fn is_rational(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms `(coefficient, radicand)` of the folded form, the rational part first (as
    /// radicand 1, omitted when zero), then increasing radicands.
    pub fn terms(&self) -> impl Iterator<Item = (&Rational, &BigInt)> + '_ {
        let rational = (!self.rational.is_zero()).then(|| (&self.rational, one_bigint()));
        rational
            .into_iter()
            .chain(self.terms.iter().map(|t| (&t.coef, &t.rad)))
    }

    /// Number of terms of the folded form (the rational part counts when non-zero).
    pub fn num_terms(&self) -> usize {
        self.terms.len() + usize::from(!self.rational.is_zero())
    }

    /// The exact sign. Records how it was settled in [`stats`] (rung `SqrtSum`): exact zero as
    /// `SymbolicZero`, cheap decisions (the double filter, or an exact rational / same-signed
    /// sum) as `Filter`, the rest as `Refinement`.
    pub fn sign(&self) -> Sign {
        let (s, how) = self.sign_settled();
        stats::record(Rung::SqrtSum, how);
        s
    }

    /// The absolute value (its sign decision is recorded like [`SqrtSum::sign`]).
    pub fn abs(&self) -> SqrtSum {
        if self.sign() == Sign::Negative {
            -self
        } else {
            self.clone()
        }
    }

    /// The sign and how it was found, without recording it.
    fn sign_settled(&self) -> (Sign, Settled) {
        if self.terms.is_empty() {
            let s = rational_sign(&self.rational);
            let how = if s == Sign::Zero {
                Settled::SymbolicZero
            } else {
                Settled::Filter
            };
            return (s, how);
        }
        // Non-empty folded form: the value is irrational, in particular non-zero.
        let positive = self.terms.iter().filter(|t| t.coef.is_positive()).count();
        let r = rational_sign(&self.rational);
        if positive == self.terms.len() && r != Sign::Negative {
            return (Sign::Positive, Settled::Filter);
        }
        if positive == 0 && r != Sign::Positive {
            return (Sign::Negative, Settled::Filter);
        }
        let (lo, hi) = self.filter_interval();
        if lo > 0.0 {
            return (Sign::Positive, Settled::Filter);
        }
        if hi < 0.0 {
            return (Sign::Negative, Settled::Filter);
        }
        (self.refine_sign(), Settled::Refinement)
    }

    /// Sum of certified double enclosures of the rational part and every term, rounded
    /// outwards after each operation.
    fn filter_interval(&self) -> (f64, f64) {
        let (mut lo, mut hi) = rational::enclose_f64_fast(&self.rational);
        for t in &self.terms {
            let (cl, ch) = rational::enclose_f64_fast(&t.coef);
            let (pl, ph) = mul_interval(cl, ch, t.sqrt_lo, t.sqrt_hi);
            lo = (lo + pl).next_down();
            hi = (hi + ph).next_up();
        }
        (lo, hi)
    }

    /// Integers `L <= v 2^p <= U`: the rational part `a/b` contributes `floor(a 2^p / b)` and
    /// `ceil(a 2^p / b)`; a term `(a/b) √N` with `s = isqrt(N 4^p)`, so that
    /// `s < √N 2^p < s + 1` (strict: `N` is not a square), contributes the floor and ceiling of
    /// `a s / b` and `a (s+1) / b`, in the order given by the sign of `a/b`.
    pub(crate) fn bounds_at(&self, p: usize) -> (BigInt, BigInt) {
        let mut lo = BigInt::zero();
        let mut hi = BigInt::zero();
        if !self.rational.is_zero() {
            let a = self.rational.numer() << p;
            let b = self.rational.denom();
            lo += a.div_floor(b);
            hi += Integer::div_ceil(&a, b);
        }
        for t in &self.terms {
            let s = (&t.rad << p.saturating_mul(2)).sqrt();
            let s1 = &s + 1u32;
            let (a, b) = (t.coef.numer(), t.coef.denom());
            let (l, h) = if t.coef.is_positive() {
                (a * &s, a * s1)
            } else {
                (a * s1, a * &s)
            };
            lo += l.div_floor(b);
            hi += Integer::div_ceil(&h, b);
        }
        (lo, hi)
    }

    /// Refine until the interval excludes zero. Only called on a non-empty folded form, which
    /// is non-zero, and the interval width is at most `(1 + Σ(|c_k| + 2)) 2^-p`, so this ends.
    fn refine_sign(&self) -> Sign {
        let mut p = START_PRECISION;
        loop {
            let (lo, hi) = self.bounds_at(p);
            if lo.is_positive() {
                return Sign::Positive;
            }
            if hi.is_negative() {
                return Sign::Negative;
            }
            p = p.saturating_mul(2);
        }
    }

    /// The exact comparison with a rational, not recorded in the counters.
    fn cmp_rational_unrecorded(&self, q: &Rational) -> (Ordering, Settled) {
        if self.terms.is_empty() {
            let o = self.rational.cmp(q);
            let how = if o == Ordering::Equal {
                Settled::SymbolicZero
            } else {
                Settled::Filter
            };
            return (o, how);
        }
        let diff = SqrtSum {
            rational: rational::add(&self.rational, &-q),
            terms: self.terms.clone(),
        };
        let (s, how) = diff.sign_settled();
        (s.to_ordering(), how)
    }

    /// The exact comparison with a rational (recorded like [`SqrtSum::sign`]).
    pub fn cmp_rational(&self, q: &Rational) -> Ordering {
        let (o, how) = self.cmp_rational_unrecorded(q);
        stats::record(Rung::SqrtSum, how);
        o
    }

    /// `self · q`.
    pub fn mul_rational(&self, q: &Rational) -> SqrtSum {
        if q.is_zero() {
            return SqrtSum::zero();
        }
        // Scaling by a non-zero rational keeps every coefficient non-zero and the classes.
        SqrtSum {
            rational: rational::mul(&self.rational, q),
            terms: self
                .terms
                .iter()
                .map(|t| t.with_coef(rational::mul(&t.coef, q)))
                .collect(),
        }
    }

    /// `self / q`, or [`ExactError::DivisionByZero`].
    pub fn div_rational(&self, q: &Rational) -> Result<SqrtSum, ExactError> {
        if q.is_zero() || q.denom().is_zero() {
            return Err(ExactError::DivisionByZero);
        }
        Ok(self.mul_rational(&q.recip()))
    }

    /// A certified enclosure by doubles from the cached roots of the terms: a few float
    /// operations and no big integers, so it is what filters use. Under cancellation it can be
    /// wider than [`SqrtSum::enclose_f64`], which tightens it by refinement.
    pub fn filter_f64(&self) -> (f64, f64) {
        if self.terms.is_empty() {
            return rational::enclose_f64_fast(&self.rational);
        }
        self.filter_interval()
    }

    /// A certified enclosure `lo <= self <= hi` by doubles, at most two ulps wide (with an
    /// infinite bound on the far side beyond the double range).
    ///
    /// The filter interval is used when already that tight; otherwise (cancellation) the
    /// refinement bounds are tightened until they are.
    pub fn enclose_f64(&self) -> (f64, f64) {
        if self.terms.is_empty() {
            return rational::enclose_f64(&self.rational);
        }
        let tight = |lo: f64, hi: f64| hi <= lo.next_up().next_up();
        let (lo, hi) = self.filter_interval();
        if lo <= hi && tight(lo, hi) {
            return (lo, hi);
        }
        // The value is irrational, so it is strictly inside some interval between adjacent
        // doubles and the loop ends once the bounds are within it.
        let mut p = START_PRECISION;
        loop {
            let (l, u) = self.bounds_at(p);
            let den = BigInt::one() << p;
            let (lo, _) = rational::enclose_parts(&l, &den);
            let (_, hi) = rational::enclose_parts(&u, &den);
            if tight(lo, hi) {
                return (lo, hi);
            }
            p = p.saturating_mul(2);
        }
    }

    /// A double close to the value (for drawing only).
    pub fn to_f64_approx(&self) -> f64 {
        if self.terms.is_empty() {
            return rational::to_f64_approx(&self.rational);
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

    /// The value rounded to `digits` digits after the decimal point, ties to even, decided by
    /// exact comparisons with the rounding boundaries (see [`decimal`] for the format).
    /// Comparisons made here are not recorded in [`stats`].
    pub fn to_decimal(&self, digits: usize) -> String {
        if self.terms.is_empty() {
            return decimal::rational_to_decimal(&self.rational, digits);
        }
        let scale = decimal::pow10(digits);
        // ~3.32 bits per digit plus a margin; doubled until the estimate is within one.
        let mut p = digits.saturating_mul(4).saturating_add(64);
        let candidate = loop {
            let (lo, hi) = self.bounds_at(p);
            let nl: BigInt = (lo * &scale) >> p;
            let nh: BigInt = (hi * &scale) >> p;
            // v 10^d lies in [nl, nh + 1), so its rounding is nl, nl + 1 or nl + 2.
            if &nh - &nl <= BigInt::one() {
                break nl + 1u32;
            }
            p = p.saturating_mul(2);
        };
        decimal::round_by_comparison(digits, candidate, |b| self.cmp_rational_unrecorded(b).0)
    }

    /// `self += sign · rhs` by reference.
    fn add_assign_ref(&mut self, rhs: &SqrtSum, negate: bool) {
        self.rational = if negate {
            rational::add(&self.rational, &-&rhs.rational)
        } else {
            rational::add(&self.rational, &rhs.rational)
        };
        if rhs.terms.is_empty() {
            return;
        }
        let incoming = rhs
            .terms
            .iter()
            .map(|t| if negate { t.negated() } else { t.clone() });
        if self.terms.is_empty() {
            // rhs is folded already.
            self.terms = incoming.collect();
            return;
        }
        let mut all = std::mem::take(&mut self.terms);
        all.extend(incoming);
        self.terms = fold(all);
    }

    fn add_assign_owned(&mut self, rhs: SqrtSum) {
        self.rational = rational::add(&self.rational, &rhs.rational);
        if rhs.terms.is_empty() {
            return;
        }
        if self.terms.is_empty() {
            self.terms = rhs.terms;
            return;
        }
        let mut all = std::mem::take(&mut self.terms);
        all.extend(rhs.terms);
        self.terms = fold(all);
    }

    fn mul_ref(&self, rhs: &SqrtSum) -> SqrtSum {
        if rhs.terms.is_empty() {
            return self.mul_rational(&rhs.rational);
        }
        if self.terms.is_empty() {
            return rhs.mul_rational(&self.rational);
        }
        let mut rational = rational::mul(&self.rational, &rhs.rational);
        let mut terms = Vec::with_capacity((self.terms.len() + 1) * (rhs.terms.len() + 1));
        for (scale, ts) in [(&self.rational, &rhs.terms), (&rhs.rational, &self.terms)] {
            if !scale.is_zero() {
                terms.extend(
                    ts.iter()
                        .map(|t| t.with_coef(rational::mul(&t.coef, scale))),
                );
            }
        }
        for a in &self.terms {
            for b in &rhs.terms {
                multiply_terms(a, b, &mut rational, &mut terms);
            }
        }
        SqrtSum {
            rational,
            terms: fold(terms),
        }
    }

    fn neg_in_place(&mut self) {
        self.rational = -std::mem::take(&mut self.rational);
        for t in &mut self.terms {
            t.coef = -std::mem::take(&mut t.coef);
        }
    }

    /// Structurally identical (a sufficient, cheap test for equality).
    pub(crate) fn same_form(&self, other: &SqrtSum) -> bool {
        self.rational == other.rational
            && self.terms.len() == other.terms.len()
            && self.terms.iter().zip(&other.terms).all(|(a, b)| a.same(b))
    }
}

impl fmt::Display for SqrtSum {
    /// `3/2 + 2*sqrt(3) - 1/5*sqrt(7)`: rational part first, then increasing radicands.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return f.write_str("0");
        }
        let mut first = true;
        if !self.rational.is_zero() {
            f.write_str(&rational::format_rational(&self.rational))?;
            first = false;
        }
        for t in &self.terms {
            let negative = t.coef.is_negative();
            match (first, negative) {
                (true, true) => f.write_str("-")?,
                (true, false) => {}
                (false, true) => f.write_str(" - ")?,
                (false, false) => f.write_str(" + ")?,
            }
            let magnitude = t.coef.abs();
            if magnitude.is_one() {
                write!(f, "sqrt({})", t.rad)?;
            } else {
                write!(
                    f,
                    "{}*sqrt({})",
                    rational::format_rational(&magnitude),
                    t.rad
                )?;
            }
            first = false;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;

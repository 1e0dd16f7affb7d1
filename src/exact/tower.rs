//! Exact signs of `Real` expressions in a tower of quadratic extensions over K1 (`SqrtSum`):
//! dynamic evaluation, no separation bound (`proofs/tower-sign.md`).
//!
//! Every square root of the expression whose radicand is not rational becomes a *generator*
//! `s_j = √R_j > 0`, with `R_j` a polynomial in the earlier generators. A value is a fraction
//! `N / D` of polynomials that are multilinear in the generators with K1 coefficients, reduced
//! by `s_j² = R_j`; the denominator is kept positive. Every K1 coefficient is kept integral
//! (denominators live in `D`), so K1 arithmetic needs no gcd: with reduced rationals, the
//! gcds of normalisation were 60% of the tower's time. Nothing assumes the generators are
//! independent: the representation of a value need not be unique, and no step needs it to be.
//!
//! The sign of `A + B·s_j` (A, B free of `s_j` and of every later generator) follows from the
//! signs of `A`, `B` and `A² − B²·R_j`, all of lower height, because `s_j > 0`:
//!
//! - `B = 0`: sign A; `A = 0`: sign B; equal signs: that sign;
//! - opposite signs: `|A|` against `|B|·s_j`, i.e. the sign of `A² − B²R_j`, times sign A.
//!
//! At height 0 the sign is `SqrtSum`'s, whose zero test is symbolic (Besicovitch). So a zero
//! is recognised as a zero exactly, at a cost bounded by the number of distinct generators
//! (each level does three sub-signs and two products), not by a separation bound that grows
//! with the expression's depth. A double-interval filter answers first at every node.

use std::cell::{Cell, OnceCell, RefCell};
use std::collections::HashMap;
use std::rc::Rc;

use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

use super::real::{down, enc_add, enc_mul, mul_interval, sqrt_interval, up};

use super::{Rational, Sign, SqrtSum};

/// The evaluation went beyond its work limit (products of K1 coefficients).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Over;

/// A polynomial over the generators: `K(c)`, or `a + b·s_g` with a, b free of `s_g` and of
/// every later generator.
#[derive(Clone)]
pub(crate) struct Poly(Rc<PNode>);

struct PNode {
    kind: PKind,
    /// Certified double enclosure.
    enc: (f64, f64),
    sign: OnceCell<Sign>,
}

enum PKind {
    K(SqrtSum),
    E { g: usize, a: Poly, b: Poly },
}

struct Gen {
    rad: Poly,
    /// Certified enclosure of `s = √rad`.
    enc: (f64, f64),
    /// Integer bounds of `s` at scale `2^-p`, for the last precision p asked.
    bounds: RefCell<Option<(usize, Bounds)>>,
}

/// Integer bounds `(lo, hi)` at scale `2^-p`.
type Bounds = (BigInt, BigInt);

/// One value: `n / d` with `d > 0`.
#[derive(Clone)]
pub(crate) struct Frac {
    n: Poly,
    d: Poly,
}

/// The generators of one evaluation, and its work counter.
pub(crate) struct Tower {
    gens: Vec<Gen>,
    work: Cell<u64>,
    limit: u64,
}

/// Every K1 coefficient of p (with repetitions).
fn visit_coefficients(p: &Poly, f: &mut impl FnMut(&Rational)) {
    match &p.0.kind {
        PKind::K(c) => c.terms().for_each(|(q, _)| f(q)),
        PKind::E { a, b, .. } => {
            visit_coefficients(a, f);
            visit_coefficients(b, f);
        }
    }
}

/// An integer as a polynomial.
fn int(k: BigInt) -> Poly {
    Poly::k(SqrtSum::from_rational(Rational::from_integer(k)))
}

impl Poly {
    fn k(c: SqrtSum) -> Poly {
        let enc = c.filter_f64();
        Poly(Rc::new(PNode {
            kind: PKind::K(c),
            enc,
            sign: OnceCell::new(),
        }))
    }

    fn zero() -> Poly {
        Poly::k(SqrtSum::zero())
    }

    fn one() -> Poly {
        Poly::k(SqrtSum::one())
    }

    fn top(&self) -> Option<usize> {
        match &self.0.kind {
            PKind::K(_) => None,
            PKind::E { g, .. } => Some(*g),
        }
    }

    /// Structurally zero (a K node holding 0).
    fn is_zero_form(&self) -> bool {
        matches!(&self.0.kind, PKind::K(c) if c.is_zero())
    }

    fn as_k(&self) -> Option<&SqrtSum> {
        match &self.0.kind {
            PKind::K(c) => Some(c),
            PKind::E { .. } => None,
        }
    }

    fn as_rational(&self) -> Option<Rational> {
        self.as_k().and_then(SqrtSum::as_rational)
    }
}

impl Tower {
    pub(crate) fn new(limit: u64) -> Tower {
        Tower {
            gens: Vec::new(),
            work: Cell::new(0),
            limit,
        }
    }

    /// Generators made so far (for the counters and tests).
    #[cfg(test)]
    pub(crate) fn generators(&self) -> usize {
        self.gens.len()
    }

    fn charge(&self, units: u64) -> Result<(), Over> {
        let w = self.work.get().saturating_add(units);
        self.work.set(w);
        if w > self.limit {
            Err(Over)
        } else {
            Ok(())
        }
    }

    /// `a + b·s_g`, with `b = 0` folded away.
    fn mk(&self, g: usize, a: Poly, b: Poly) -> Poly {
        if b.is_zero_form() {
            return a;
        }
        let enc = enc_add(a.0.enc, enc_mul(b.0.enc, self.gens[g].enc));
        Poly(Rc::new(PNode {
            kind: PKind::E { g, a, b },
            enc,
            sign: OnceCell::new(),
        }))
    }

    /// The parts of p along generator g (p free of every generator after g).
    fn split(p: &Poly, g: usize) -> (Poly, Poly) {
        match &p.0.kind {
            PKind::E { g: h, a, b } if *h == g => (a.clone(), b.clone()),
            _ => (p.clone(), Poly::zero()),
        }
    }

    fn top2(p: &Poly, q: &Poly) -> Option<usize> {
        match (p.top(), q.top()) {
            (None, t) | (t, None) => t,
            (Some(a), Some(b)) => Some(a.max(b)),
        }
    }

    fn add(&self, p: &Poly, q: &Poly) -> Result<Poly, Over> {
        if p.is_zero_form() {
            return Ok(q.clone());
        }
        if q.is_zero_form() {
            return Ok(p.clone());
        }
        match Tower::top2(p, q) {
            None => match (p.as_k(), q.as_k()) {
                (Some(x), Some(y)) => {
                    self.charge(1)?;
                    Ok(Poly::k(x + y))
                }
                _ => Err(Over),
            },
            Some(g) => {
                let ((a1, b1), (a2, b2)) = (Tower::split(p, g), Tower::split(q, g));
                let a = self.add(&a1, &a2)?;
                let b = self.add(&b1, &b2)?;
                Ok(self.mk(g, a, b))
            }
        }
    }

    fn neg(&self, p: &Poly) -> Poly {
        match &p.0.kind {
            PKind::K(c) => Poly::k(-c),
            PKind::E { g, a, b } => {
                let (a, b) = (self.neg(a), self.neg(b));
                self.mk(*g, a, b)
            }
        }
    }

    fn sub(&self, p: &Poly, q: &Poly) -> Result<Poly, Over> {
        self.add(p, &self.neg(q))
    }

    fn scale(&self, p: &Poly, q: &Rational) -> Poly {
        if q.is_one() {
            return p.clone();
        }
        match &p.0.kind {
            PKind::K(c) => Poly::k(c.mul_rational(q)),
            PKind::E { g, a, b } => {
                let (a, b) = (self.scale(a, q), self.scale(b, q));
                self.mk(*g, a, b)
            }
        }
    }

    fn scale_int(&self, p: &Poly, k: &BigInt) -> Poly {
        self.scale(p, &Rational::from_integer(k.clone()))
    }

    fn mul(&self, p: &Poly, q: &Poly) -> Result<Poly, Over> {
        if p.is_zero_form() || q.is_zero_form() {
            return Ok(Poly::zero());
        }
        if let Some(r) = p.as_rational() {
            self.charge(1)?;
            return Ok(self.scale(q, &r));
        }
        if let Some(r) = q.as_rational() {
            self.charge(1)?;
            return Ok(self.scale(p, &r));
        }
        match Tower::top2(p, q) {
            None => match (p.as_k(), q.as_k()) {
                (Some(x), Some(y)) => {
                    self.charge(1 + (x.num_terms() * y.num_terms()) as u64)?;
                    Ok(Poly::k(x * y))
                }
                _ => Err(Over),
            },
            Some(g) => {
                let ((a1, b1), (a2, b2)) = (Tower::split(p, g), Tower::split(q, g));
                if b1.is_zero_form() {
                    let (a, b) = (self.mul(&a1, &a2)?, self.mul(&a1, &b2)?);
                    return Ok(self.mk(g, a, b));
                }
                if b2.is_zero_form() {
                    let (a, b) = (self.mul(&a1, &a2)?, self.mul(&b1, &a2)?);
                    return Ok(self.mk(g, a, b));
                }
                // (a1 + b1 s)(a2 + b2 s) = (a1a2 + b1b2·R) + ((a1 + b1)(a2 + b2) − a1a2 − b1b2) s.
                let aa = self.mul(&a1, &a2)?;
                let bb = self.mul(&b1, &b2)?;
                let cross = self.mul(&self.add(&a1, &b1)?, &self.add(&a2, &b2)?)?;
                let b = self.sub(&self.sub(&cross, &aa)?, &bb)?;
                let rad = self.gens[g].rad.clone();
                let a = self.add(&aa, &self.mul(&bb, &rad)?)?;
                Ok(self.mk(g, a, b))
            }
        }
    }

    /// Integer bounds of p at scale `2^-prec` (generators refined by integer square roots);
    /// `None` when a generator's radicand gets no sound bound (see [`Tower::gen_bounds`]).
    fn bounds(
        &self,
        p: &Poly,
        prec: usize,
        memo: &mut HashMap<*const PNode, Bounds>,
    ) -> Option<Bounds> {
        let key = Rc::as_ptr(&p.0);
        if let Some(b) = memo.get(&key) {
            return Some(b.clone());
        }
        let b = match &p.0.kind {
            PKind::K(c) => c.bounds_at(prec),
            PKind::E { g, a, b } => {
                let (al, ah) = self.bounds(a, prec, memo)?;
                let bb = self.bounds(b, prec, memo)?;
                let s = self.gen_bounds(*g, prec)?;
                let (ml, mh) = mul_interval(&bb, &s, prec);
                (al + ml, ah + mh)
            }
        };
        memo.insert(key, b.clone());
        Some(b)
    }

    /// Bounds of a generator `√rad`; `None` when rad's interval lies below 0 (impossible for
    /// a sound interval of a radicand ≥ 0): no bound is then claimed, and the sign that
    /// asked is left to the exact comparison.
    fn gen_bounds(&self, g: usize, prec: usize) -> Option<Bounds> {
        if let Some((p, b)) = self.gens[g].bounds.borrow().as_ref() {
            if *p == prec {
                return Some(b.clone());
            }
        }
        let rad = self.gens[g].rad.clone();
        let r = self.bounds(&rad, prec, &mut HashMap::new())?;
        let (lo, hi) = sqrt_interval(&r, prec)?;
        let b = (lo.max(BigInt::zero()), hi);
        *self.gens[g].bounds.borrow_mut() = Some((prec, b.clone()));
        Some(b)
    }

    /// A sign settled by refined intervals (most non-zero values whose doubles cancel), or
    /// `None`.
    fn refined_sign(&self, p: &Poly) -> Option<Sign> {
        let (lo, hi) = p.0.enc;
        let mag = lo.abs().max(hi.abs());
        let bits = if mag.is_finite() && mag > 1.0 {
            mag.log2().ceil() as usize
        } else {
            0
        };
        let mut prec = (bits + 96).max(128);
        for _ in 0..2 {
            let (l, h) = self.bounds(p, prec, &mut HashMap::new())?;
            if l.is_positive() {
                return Some(Sign::Positive);
            }
            if h.is_negative() {
                return Some(Sign::Negative);
            }
            prec *= 4;
        }
        None
    }

    /// The exact sign of p.
    pub(crate) fn sign(&self, p: &Poly) -> Result<Sign, Over> {
        if let Some(&s) = p.0.sign.get() {
            return Ok(s);
        }
        let (lo, hi) = p.0.enc;
        let s = if lo > 0.0 {
            Sign::Positive
        } else if hi < 0.0 {
            Sign::Negative
        } else {
            match &p.0.kind {
                PKind::K(c) => {
                    self.charge(c.num_terms() as u64)?;
                    c.sign()
                }
                PKind::E { g, a, b } => {
                    if let Some(s) = self.refined_sign(p) {
                        let _ = p.0.sign.set(s);
                        return Ok(s);
                    }
                    let (sa, sb) = (self.sign(a)?, self.sign(b)?);
                    if sb == Sign::Zero {
                        sa
                    } else if sa == Sign::Zero || sa == sb {
                        sb
                    } else {
                        // |A| against |B|·s: A² − B²·R.
                        let rad = self.gens[*g].rad.clone();
                        let d = self.sub(&self.mul(a, a)?, &self.mul(&self.mul(b, b)?, &rad)?)?;
                        let sd = self.sign(&d)?;
                        match sd {
                            Sign::Zero => Sign::Zero,
                            Sign::Positive => sa,
                            Sign::Negative => sb,
                        }
                    }
                }
            }
        };
        let _ = p.0.sign.set(s);
        Ok(s)
    }

    /// The generator `√rad` (rad > 0, not rational): an existing one with an equal radicand
    /// (an exact test, run when the enclosures overlap), else a new one.
    fn generator(&mut self, rad: Poly) -> Result<usize, Over> {
        let (lo, hi) = rad.0.enc;
        for (j, gen) in self.gens.iter().enumerate() {
            let (l2, h2) = gen.rad.0.enc;
            if l2 <= hi && lo <= h2 && self.sign(&self.sub(&rad, &gen.rad)?)? == Sign::Zero {
                return Ok(j);
            }
        }
        let enc = (down(lo.max(0.0).sqrt()).max(0.0), up(hi.sqrt()));
        self.gens.push(Gen {
            rad,
            enc,
            bounds: RefCell::new(None),
        });
        Ok(self.gens.len() - 1)
    }

    // -----------------------------------------------------------------------------------------
    // Fractions: `n / d` with `d > 0`, both polynomials. Rationalising divisors down the
    // generators (conjugates) was measured slower: it squares coefficient sizes at every level.
    // -----------------------------------------------------------------------------------------

    /// A rational value `p/q`: the integers `p` over `q`. Every K1 coefficient in the tower
    /// stays an integer (leaves, products, sums and integer radicands keep it so), which
    /// makes K1 arithmetic free of gcds; denominators live in the fractions' `d`.
    pub(crate) fn rational(&self, q: Rational) -> Frac {
        let (p, q) = q.into_raw();
        let d = if q.is_one() { Poly::one() } else { int(q) };
        Frac { n: int(p), d }
    }

    /// `n / d` with d > 0.
    fn frac(&self, n: Poly, d: Poly) -> Frac {
        Frac { n, d }
    }

    fn unit(d: &Poly) -> bool {
        d.as_rational().is_some_and(|q| q.is_one())
    }

    /// The integer a polynomial holds, if it is one.
    fn integer(d: &Poly) -> Option<BigInt> {
        d.as_rational()
            .filter(|q| q.denom().is_one())
            .map(|q| q.numer().clone())
    }

    pub(crate) fn f_neg(&self, x: &Frac) -> Frac {
        Frac {
            n: self.neg(&x.n),
            d: x.d.clone(),
        }
    }

    pub(crate) fn f_add(&self, x: &Frac, y: &Frac) -> Result<Frac, Over> {
        match (Self::unit(&x.d), Self::unit(&y.d)) {
            (true, true) => Ok(Frac {
                n: self.add(&x.n, &y.n)?,
                d: Poly::one(),
            }),
            (true, false) => Ok(Frac {
                n: self.add(&self.mul(&x.n, &y.d)?, &y.n)?,
                d: y.d.clone(),
            }),
            (false, true) => Ok(Frac {
                n: self.add(&x.n, &self.mul(&y.n, &x.d)?)?,
                d: x.d.clone(),
            }),
            (false, false) => {
                if Rc::ptr_eq(&x.d.0, &y.d.0) {
                    return Ok(Frac {
                        n: self.add(&x.n, &y.n)?,
                        d: x.d.clone(),
                    });
                }
                // Two integer denominators: over their lcm, as rationals add.
                if let (Some(a), Some(b)) = (Self::integer(&x.d), Self::integer(&y.d)) {
                    let g = super::rational::gcd(&a, &b);
                    let (fa, fb) = (&b / &g, &a / &g);
                    let n = self.add(&self.scale_int(&x.n, &fa), &self.scale_int(&y.n, &fb))?;
                    return Ok(self.frac(n, int(fb * b)));
                }
                let n = self.add(&self.mul(&x.n, &y.d)?, &self.mul(&y.n, &x.d)?)?;
                Ok(self.frac(n, self.mul(&x.d, &y.d)?))
            }
        }
    }

    pub(crate) fn f_sub(&self, x: &Frac, y: &Frac) -> Result<Frac, Over> {
        self.f_add(x, &self.f_neg(y))
    }

    fn d_mul(&self, a: &Poly, b: &Poly) -> Result<Poly, Over> {
        match (Self::unit(a), Self::unit(b)) {
            (true, _) => Ok(b.clone()),
            (_, true) => Ok(a.clone()),
            _ => self.mul(a, b),
        }
    }

    pub(crate) fn f_mul(&self, x: &Frac, y: &Frac) -> Result<Frac, Over> {
        let n = self.mul(&x.n, &y.n)?;
        Ok(self.frac(n, self.d_mul(&x.d, &y.d)?))
    }

    /// `x / y`; `y_sign` is y's sign when already known. `None` when y is zero.
    pub(crate) fn f_div(
        &self,
        x: &Frac,
        y: &Frac,
        y_sign: Option<Sign>,
    ) -> Result<Option<Frac>, Over> {
        let s = match y_sign {
            Some(s) => s,
            None => self.sign(&y.n)?,
        };
        if s == Sign::Zero {
            return Ok(None);
        }
        // (xn/xd) / (yn/yd) = (xn·yd) / (xd·yn), the denominator made positive.
        let mut n = self.d_mul(&x.n, &y.d)?;
        let mut d = self.d_mul(&x.d, &y.n)?;
        if s == Sign::Negative {
            n = self.neg(&n);
            d = self.neg(&d);
        }
        Ok(Some(self.frac(n, d)))
    }

    /// `√x` for x > 0: `√(n·d) / d`.
    pub(crate) fn f_sqrt(&mut self, x: &Frac) -> Result<Frac, Over> {
        let rad = self.d_mul(&x.n, &x.d)?;
        if rad.is_zero_form() {
            return Ok(self.rational(Rational::zero()));
        }
        if let Some(q) = rad.as_rational() {
            if let Ok(root) = SqrtSum::sqrt(&q) {
                return Ok(self.frac(Poly::k(root), x.d.clone()));
            }
        }
        // A generator must be positive (the sign rule divides by nothing but relies on
        // s > 0): a radicand that is an exact zero in disguise has root 0.
        if rad.0.enc.0 <= 0.0 {
            match self.sign(&rad)? {
                Sign::Zero => return Ok(self.rational(Rational::zero())),
                Sign::Negative => return Err(Over), // not a root of a Real (radicands are ≥ 0)
                Sign::Positive => {}
            }
        }
        // √(f²·R) = f·√R: radicands made primitive up to square factors, so that equal
        // radicands built with different scales share one generator, and stay small.
        let (rad, f) = self.square_free_content(&rad);
        let g = self.generator(rad)?;
        let s = self.mk(g, Poly::zero(), int(f));
        Ok(self.frac(s, x.d.clone()))
    }

    /// `p = f²·q` with `f` the square part of the content of p's integer coefficients that
    /// small primes and an exact square root find (any `f` is correct; a larger one merges
    /// more generators).
    fn square_free_content(&self, p: &Poly) -> (Poly, BigInt) {
        let mut g = BigInt::zero();
        let mut integral = true;
        visit_coefficients(p, &mut |c: &Rational| {
            integral &= c.denom().is_one();
            if !g.is_one() {
                g = super::rational::gcd(&g, c.numer());
            }
        });
        if !integral || g.is_zero() || g.is_one() {
            return (p.clone(), BigInt::one());
        }
        let (mut f, rest, _) = super::sqrtsum::strip_small_squares(g.magnitude().clone());
        if let Some(r) = super::rational::isqrt_exact(&BigInt::from(rest)) {
            f *= r.magnitude();
        }
        if f.is_one() {
            return (p.clone(), BigInt::one());
        }
        let f = BigInt::from(f);
        let f2 = Rational::new_raw(BigInt::one(), &f * &f);
        (self.scale(p, &f2), f)
    }

    /// The exact sign of a fraction (its denominator is positive).
    pub(crate) fn f_sign(&self, x: &Frac) -> Result<Sign, Over> {
        self.sign(&x.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;

    fn q(t: &Tower, n: i64) -> Frac {
        t.rational(Rational::from_integer(n.into()))
    }

    fn sqrt(t: &mut Tower, x: &Frac) -> Frac {
        t.f_sqrt(x).unwrap()
    }

    /// √(3 + 2√2) − 1 − √2: a zero built with one K1 root and one generator.
    fn denesting_zero(t: &mut Tower) -> Frac {
        let two = q(t, 2);
        let r2 = sqrt(t, &two);
        let inner = t.f_add(&q(t, 3), &t.f_mul(&q(t, 2), &r2).unwrap()).unwrap();
        let outer = sqrt(t, &inner);
        t.f_sub(&t.f_sub(&outer, &q(t, 1)).unwrap(), &r2).unwrap()
    }

    #[test]
    fn denesting_identity_is_an_exact_zero() {
        // √(3 + 2√2) − 1 − √2 = 0: √2 is K1, √(3 + 2√2) a generator.
        let mut t = Tower::new(u64::MAX);
        let d = denesting_zero(&mut t);
        assert_eq!(t.generators(), 1);
        assert_eq!(t.f_sign(&d).unwrap(), Sign::Zero);
        // Perturbed by 10^-40: non-zero, with the right sign.
        let eps = t.rational(Rational::new(1.into(), BigInt::from(10).pow(40)));
        let up = t.f_add(&d, &eps).unwrap();
        let down = t.f_sub(&d, &eps).unwrap();
        assert_eq!(t.f_sign(&up).unwrap(), Sign::Positive);
        assert_eq!(t.f_sign(&down).unwrap(), Sign::Negative);
    }

    #[test]
    fn a_disguised_zero_radicand_has_root_zero() {
        // √(√(3 + 2√2) − 1 − √2) = 0, though its radicand is not structurally zero; adding 1
        // must give exactly 1 (a positive generator would make the sum's sign rule wrong).
        let mut t = Tower::new(u64::MAX);
        let zero = denesting_zero(&mut t);
        let root = sqrt(&mut t, &zero);
        assert_eq!(t.f_sign(&root).unwrap(), Sign::Zero);
        let neg = t.f_neg(&root);
        assert_eq!(
            t.f_sign(&t.f_add(&neg, &root).unwrap()).unwrap(),
            Sign::Zero
        );
        assert_eq!(t.generators(), 1);
    }

    #[test]
    fn equal_radicands_share_one_generator() {
        let mut t = Tower::new(u64::MAX);
        let two = q(&t, 2);
        let r2 = sqrt(&mut t, &two);
        let a = t.f_add(&q(&t, 1), &r2).unwrap();
        // 1 + √2 built a second way: √8 / 2 + 1.
        let eight = q(&t, 8);
        let r8 = sqrt(&mut t, &eight);
        let half = t.rational(Rational::new(1.into(), 2.into()));
        let b = t.f_sub(&t.f_mul(&r8, &half).unwrap(), &q(&t, -1)).unwrap();
        let ra = sqrt(&mut t, &a);
        let rb = sqrt(&mut t, &b);
        assert_eq!(t.generators(), 1);
        assert_eq!(t.f_sign(&t.f_sub(&ra, &rb).unwrap()).unwrap(), Sign::Zero);
    }

    #[test]
    fn dependent_generators_still_give_exact_signs() {
        // s1 = √(2 + √3), s2 = √(2 − √3): s1·s2 = 1 and s1 − s2 = √2, though both are
        // separate generators.
        let mut t = Tower::new(u64::MAX);
        let three = q(&t, 3);
        let r3 = sqrt(&mut t, &three);
        let plus = t.f_add(&q(&t, 2), &r3).unwrap();
        let minus = t.f_sub(&q(&t, 2), &r3).unwrap();
        let s1 = sqrt(&mut t, &plus);
        let s2 = sqrt(&mut t, &minus);
        assert_eq!(t.generators(), 2);
        let p = t.f_sub(&t.f_mul(&s1, &s2).unwrap(), &q(&t, 1)).unwrap();
        assert_eq!(t.f_sign(&p).unwrap(), Sign::Zero);
        let two = q(&t, 2);
        let r2 = sqrt(&mut t, &two);
        let d = t.f_sub(&t.f_sub(&s1, &s2).unwrap(), &r2).unwrap();
        assert_eq!(t.f_sign(&d).unwrap(), Sign::Zero);
        // s1 + s2 = √6 > √2.
        let sum = t.f_add(&s1, &s2).unwrap();
        assert_eq!(
            t.f_sign(&t.f_sub(&sum, &r2).unwrap()).unwrap(),
            Sign::Positive
        );
        let six = q(&t, 6);
        let r6 = sqrt(&mut t, &six);
        assert_eq!(t.f_sign(&t.f_sub(&sum, &r6).unwrap()).unwrap(), Sign::Zero);
        // 1 / (s1 − s2) = √2 / 2: the inverse of a value whose norm vanishes in the tower.
        let diff = t.f_sub(&s1, &s2).unwrap();
        let inv = t.f_div(&q(&t, 1), &diff, None).unwrap().unwrap();
        let want = t.f_mul(&r2, &half(&t)).unwrap();
        assert_eq!(
            t.f_sign(&t.f_sub(&inv, &want).unwrap()).unwrap(),
            Sign::Zero
        );
    }

    fn half(t: &Tower) -> Frac {
        t.rational(Rational::new(1.into(), 2.into()))
    }

    #[test]
    fn divisions_keep_exact_fractions() {
        let mut t = Tower::new(u64::MAX);
        let seven = q(&t, 7);
        let r7 = sqrt(&mut t, &seven);
        let inner = t.f_add(&q(&t, 5), &r7).unwrap();
        let s = sqrt(&mut t, &inner);
        let neg = t.f_sub(&q(&t, 1), &s).unwrap(); // 1 − √(5 + √7) < 0
        let x = t.f_div(&q(&t, 3), &neg, None).unwrap().unwrap();
        assert_eq!(t.f_sign(&x).unwrap(), Sign::Negative);
        // x · neg − 3 = 0.
        let back = t.f_sub(&t.f_mul(&x, &neg).unwrap(), &q(&t, 3)).unwrap();
        assert_eq!(t.f_sign(&back).unwrap(), Sign::Zero);
        // A divisor with an irrational K1 part stays a K1 denominator: 1/(√2 + √3) = √3 − √2.
        let two = q(&t, 2);
        let r2 = sqrt(&mut t, &two);
        let r3 = sqrt(&mut t, &q(&Tower::new(1), 3));
        let den = t.f_add(&r2, &r3).unwrap();
        let inv = t.f_div(&q(&t, 1), &den, None).unwrap().unwrap();
        let want = t.f_sub(&r3, &r2).unwrap();
        assert_eq!(
            t.f_sign(&t.f_sub(&inv, &want).unwrap()).unwrap(),
            Sign::Zero
        );
        assert!(t.f_div(&q(&t, 1), &q(&t, 0), None).unwrap().is_none());
    }

    #[test]
    fn the_work_limit_refuses_instead_of_running_on() {
        let mut t = Tower::new(3);
        let mut x = q(&t, 2);
        let mut out = Ok(());
        for k in 3..40 {
            let step = t.f_sqrt(&x).and_then(|r| {
                let a = t.f_add(&r, &q(&t, k))?;
                let b = t.f_add(&a, &q(&t, 1))?;
                t.f_mul(&a, &b)
            });
            match step {
                Ok(v) => x = v,
                Err(e) => {
                    out = Err(e);
                    break;
                }
            }
        }
        assert_eq!(out, Err(Over));
    }
}

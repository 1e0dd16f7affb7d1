//! Rational samples strictly between two exact coordinates (`simplest_between` and the
//! enclosure and halving searches), kept apart from the decomposition.

use super::Num;
use crate::exact::rational as rat;
use crate::exact::{OneRoot, Rational};
use std::cmp::Ordering;

/// Halvings spent looking for a rational between two values doubles do not separate: down
/// to 2^-512 of their enclosure, then `TooThin`.
const MAX_HALVINGS: usize = 512;

/// A rational strictly between lo < hi, well inside: the simplest rational (smallest
/// denominator) in the middle third of the gap between their certified enclosures, checked
/// exactly. Simple samples keep every later computation on small numbers.
pub(super) fn between_nums(lo: &Num, hi: &Num) -> Option<Rational> {
    between_enclosed(lo, hi, lo.enclose_f64(), hi.enclose_f64())
}

/// A value a rational is placed against exactly, with a tight certified enclosure: what
/// [`between_enclosed`] needs of `Num`s and of `OneRoot`s.
pub(super) trait Placed {
    fn cmp_rational(&self, q: &Rational) -> Ordering;
    fn enclose_f64(&self) -> (f64, f64);
}

impl Placed for Num {
    fn cmp_rational(&self, q: &Rational) -> Ordering {
        Num::cmp_rational(self, q)
    }
    fn enclose_f64(&self) -> (f64, f64) {
        Num::enclose_f64(self)
    }
}

impl Placed for OneRoot {
    fn cmp_rational(&self, q: &Rational) -> Ordering {
        OneRoot::cmp_rational(self, q)
    }
    fn enclose_f64(&self) -> (f64, f64) {
        OneRoot::enclose_f64(self)
    }
}

/// [`between_nums`] given the tight enclosures (`enclose_f64`) of lo and hi, for callers
/// that reuse each enclosure in two gaps (a sorted run of values).
pub(super) fn between_enclosed<T: Placed>(
    lo: &T,
    hi: &T,
    lo_enc: (f64, f64),
    hi_enc: (f64, f64),
) -> Option<Rational> {
    let (a, b) = (lo_enc.1, hi_enc.0);
    if a.partial_cmp(&b) != Some(Ordering::Less) {
        return between_by_halving(lo, hi);
    }
    let (l, h) = (
        crate::exact::rational::from_f64_exact(a + (b - a) / 3.0)?,
        crate::exact::rational::from_f64_exact(b - (b - a) / 3.0)?,
    );
    let m = match simplest_between(&l, &h) {
        Some(m) => m,
        // l >= h: the thirds rounded together; the double midpoint, checked below.
        None => crate::exact::rational::from_f64_exact(a + (b - a) / 2.0)?,
    };
    (lo.cmp_rational(&m) == Ordering::Less && hi.cmp_rational(&m) == Ordering::Greater).then_some(m)
}

/// A rational strictly between lo < hi when their double enclosures overlap (a cell thinner
/// than doubles resolve, as just above a threshold ratio): halve a rational interval holding
/// both, deciding each midpoint's side exactly, until one falls between them.
fn between_by_halving<T: Placed>(lo: &T, hi: &T) -> Option<Rational> {
    let mut a = crate::exact::rational::from_f64_exact(lo.enclose_f64().0)?;
    let mut b = crate::exact::rational::from_f64_exact(hi.enclose_f64().1)?;
    for _ in 0..MAX_HALVINGS {
        let m = rat::mul(&rat::add(&a, &b), &Rational::new_raw(1.into(), 2.into()));
        match (lo.cmp_rational(&m), hi.cmp_rational(&m)) {
            (Ordering::Less, Ordering::Greater) => return Some(m),
            (Ordering::Less, _) => b = m, // lo < hi <= m
            _ => a = m,                   // m <= lo < hi
        }
    }
    None
}

/// The rational with the smallest denominator strictly inside (l, h) (continued fractions:
/// the Stern–Brocot descent), `None` when the interval is empty (l >= h). Exact, with no term
/// cap: the descent ends (below), so the result is never an unchecked truncation.
pub(crate) fn simplest_between(l: &Rational, h: &Rational) -> Option<Rational> {
    use num_traits::{One, Zero};
    if l >= h {
        return None;
    }
    let zero = Rational::zero();
    if *l < zero && zero < *h {
        return Some(zero);
    }
    if *h <= zero {
        return simplest_between(&-h, &-l).map(|m| -m);
    }
    // 0 <= l < h. Collect the continued-fraction terms, then fold them back, on integer
    // pairs: l = a/b, h = c/d (or ∞), no gcd until the end. Each step maps (l, h) to
    // (1/(h − fl), 1/(l − fl)): the new pairs are (d, c − fl·d) and (b, a − fl·b), a step of
    // Euclid's algorithm on each end, with c − fl·d <= d (h <= fl + 1) and a − fl·b < b, so
    // the sum of the denominators b + d strictly decreases and the loop ends (no cap needed);
    // the new b = c − fl·d > 0 because h > l >= fl, and a − fl·b = 0 makes h = ∞ (then the
    // next step ends).
    use num_bigint::BigInt;
    use num_integer::Integer;
    let (mut a, mut b) = (l.numer().clone(), l.denom().clone());
    let mut h: Option<(BigInt, BigInt)> = Some((h.numer().clone(), h.denom().clone()));
    let mut terms: Vec<BigInt> = Vec::new();
    let last = loop {
        let fl = a.div_floor(&b);
        let next = &fl + BigInt::one();
        match h {
            // (l, ∞): the integer after l.
            None => break next,
            Some((ref c, ref d)) if &next * d < *c => break next,
            Some((c, d)) => {
                // No integer strictly inside: (l, h) ⊂ [fl, fl + 1]. Then
                // (l, h) ↦ (1/(h − fl), 1/(l − fl)), the upper end ∞ when l = fl.
                let rest = &a - &fl * &b;
                h = if rest.is_zero() {
                    None
                } else {
                    Some((b, rest))
                };
                a = d.clone();
                b = c - &fl * &d;
                terms.push(fl);
            }
        }
    };
    // t_0 + 1/(t_1 + 1/(… + 1/last)) by the convergent recurrence.
    let (mut p, mut q) = (last, BigInt::one());
    for t in terms.into_iter().rev() {
        let np = &t * &p + &q;
        q = p;
        p = np;
    }
    // q >= 1: it starts at 1 and then takes p's previous value, at least `last` >= 1.
    Some(Rational::new(p, q))
}

//! Helpers on [`Rational`]: certified conversions to and from `f64`, exact integer square
//! roots, and the project's textual syntax for exact numbers (`p/q`).
//!
//! Floating point is only ever used as a certified filter, so the conversions here compute
//! their own rounding from the big integers instead of trusting `to_f64()` (which is not
//! documented to be correctly rounded).

use super::Rational;
use num_bigint::{BigInt, BigUint, Sign as BigSign};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Integers below 2^53 are exactly representable as doubles.
const EXACT_INT_LIMIT: u64 = 1 << 53;

/// A certified enclosure `lo <= q <= hi` by doubles.
///
/// At most two ulps wide (one ulp on the general path). Values beyond the double range get an
/// infinite bound on the far side (`(f64::MAX, inf)` for huge positive values), values below
/// the smallest subnormal get `(0, 5e-324)` (or its mirror), so the enclosure is always valid.
pub fn enclose_f64(q: &Rational) -> (f64, f64) {
    enclose_parts(q.numer(), q.denom())
}

/// A certified enclosure of `q`, at most eight ulps wide (the relative 2^-52 of each truncated
/// operand, then one rounding and one step outwards per end), without a big division: the
/// filters' conversion (`proofs/double-filters.md`, "fast rational enclosure").
///
/// With `m`'s top 53 bits `a` and `e` the bits below them, `a 2^e <= m < (a + 1) 2^e` (and
/// `m = a 2^e` when no bit was dropped); so `n/d` lies in `[a/(b + 1), (a + 1)/b] 2^(e_n - e_d)`
/// for the numerator's `(a, e_n)` and the denominator's `(b, e_d)`. The integers below
/// 2^53 + 1 are doubles, each quotient is rounded outwards, and the power of two is applied
/// exactly while the exponent keeps the result normal (else the exact conversion).
pub(crate) fn enclose_f64_fast(q: &Rational) -> (f64, f64) {
    let (n, d) = (q.numer(), q.denom());
    if n.is_zero() || d.is_zero() {
        return enclose_parts(n, d);
    }
    let (Some((a, a_hi, ea)), Some((b, b_hi, eb))) = (top53(n.magnitude()), top53(d.magnitude()))
    else {
        return enclose_parts(n, d);
    };
    let e = ea - eb;
    // a/b_hi and a_hi/b lie in [2^-54, 2^54]: with |e| <= 960 the scaled bounds stay normal.
    if e.abs() > 960 {
        return enclose_parts(n, d);
    }
    let scale = f64::from_bits(((1023 + e) as u64) << 52);
    let lo = (a / b_hi).next_down() * scale;
    let hi = (a_hi / b).next_up() * scale;
    apply_sign(n.is_negative() != d.is_negative(), (lo, hi))
}

/// `m`'s top 53 bits as a double `a`, `a_hi` (`a + 1` when lower bits were dropped, else `a`)
/// and the exponent e with `a 2^e <= m <= a_hi 2^e`; `None` for zero.
fn top53(m: &BigUint) -> Option<(f64, f64, i64)> {
    let bits = m.bits();
    if bits == 0 {
        return None;
    }
    if bits <= 64 {
        let v = m.to_u64()?;
        if bits <= 53 {
            let x = v as f64; // exact
            return Some((x, x, 0));
        }
        let drop = bits - 53;
        let a = v >> drop;
        let exact = v & ((1u64 << drop) - 1) == 0;
        return Some(from_top(a, exact, drop as i64));
    }
    // The top two 64-bit limbs hold the top 53 bits (bits > 64).
    let mut limbs = m.iter_u64_digits().rev();
    let (hi, lo) = (limbs.next()?, limbs.next()?);
    let top_bits = 64 - u64::from(hi.leading_zeros()); // bits in the top limb, >= 1
    let two = (u128::from(hi) << 64) | u128::from(lo);
    let width = top_bits + 64; // bits held by `two`
    let drop = width - 53;
    let a = (two >> drop) as u64;
    let exact = two & ((1u128 << drop) - 1) == 0 && limbs.all(|l| l == 0);
    Some(from_top(a, exact, (bits - 53) as i64))
}

fn from_top(a: u64, exact: bool, e: i64) -> (f64, f64, i64) {
    let x = a as f64; // a < 2^53: exact
    (x, if exact { x } else { x + 1.0 }, e)
}

/// A certified enclosure of the integer `n` (no `Rational` needs to be built).
pub(crate) fn enclose_integer(n: &BigInt) -> (f64, f64) {
    if let Some(m) = n.magnitude().to_u64() {
        if m < EXACT_INT_LIMIT {
            let x = m as f64;
            return if n.is_negative() { (-x, -x) } else { (x, x) };
        }
    }
    let r = round_magnitude(n.magnitude(), &BigUint::one());
    apply_sign(n.is_negative(), r.lo_hi())
}

/// A certified enclosure of `n / d` for big integers (`d != 0`; a zero denominator, which a
/// normalised `Rational` never has, yields the whole line).
pub(crate) fn enclose_parts(n: &BigInt, d: &BigInt) -> (f64, f64) {
    if d.is_zero() {
        return (f64::NEG_INFINITY, f64::INFINITY);
    }
    if n.is_zero() {
        return (0.0, 0.0);
    }
    let negative = n.is_negative() != d.is_negative();
    let (nm, dm) = (n.magnitude(), d.magnitude());
    // Fast path: both parts are exact doubles, so IEEE division is correctly rounded and the
    // true quotient lies within half an ulp of it.
    if let (Some(a), Some(b)) = (nm.to_u64(), dm.to_u64()) {
        if a < EXACT_INT_LIMIT && b < EXACT_INT_LIMIT {
            let x = a as f64 / b as f64;
            // a < 2^53 and b a power of two <= 2^52: the quotient is exact (no underflow).
            let exact = b.is_power_of_two();
            let lohi = if exact {
                (x, x)
            } else {
                (x.next_down(), x.next_up())
            };
            return apply_sign(negative, lohi);
        }
    }
    apply_sign(negative, round_magnitude(nm, dm).lo_hi())
}

/// The double nearest to `q` (ties to even; overflow gives ±infinity). For drawing only:
/// decisions must use [`enclose_f64`].
pub fn to_f64_approx(q: &Rational) -> f64 {
    let (n, d) = (q.numer(), q.denom());
    if n.is_zero() || d.is_zero() {
        return 0.0;
    }
    let x = round_magnitude(n.magnitude(), d.magnitude()).nearest;
    if n.is_negative() != d.is_negative() {
        -x
    } else {
        x
    }
}

/// `Some(x)` iff `q` is exactly the finite double `x`.
pub fn is_exact_f64(q: &Rational) -> Option<f64> {
    let (n, d) = (q.numer(), q.denom());
    if d.is_zero() {
        return None;
    }
    if n.is_zero() {
        return Some(0.0);
    }
    // A double is an integer times a power of two, so the reduced denominator must be one.
    if d.magnitude().count_ones() != 1 {
        return None;
    }
    let r = round_magnitude(n.magnitude(), d.magnitude());
    if !r.exact {
        return None;
    }
    Some(if n.is_negative() != d.is_negative() {
        -r.trunc
    } else {
        r.trunc
    })
}

/// The exact rational value of a finite double (`None` for NaN and infinities).
pub fn from_f64_exact(x: f64) -> Option<Rational> {
    if !x.is_finite() {
        return None;
    }
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    // x = mantissa * 2^e exactly.
    let (mantissa, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    if mantissa == 0 {
        return Some(Rational::zero());
    }
    // Reduce by the mantissa's trailing zeros: the result is in lowest terms with no gcd
    // (the denominator is a power of two and the numerator then odd).
    let tz = mantissa.trailing_zeros() as i64;
    let (mantissa, e) = (mantissa >> tz, e + tz);
    let mut m = BigInt::from(mantissa);
    if negative {
        m = -m;
    }
    Some(if e >= 0 {
        Rational::from_integer(m << (e as usize))
    } else {
        Rational::new_raw(m, BigInt::one() << ((-e) as usize))
    })
}

/// `Some(root)` iff `n >= 0` is a perfect square.
///
/// Cheap quadratic-residue filters reject most non-squares before the big square root.
pub fn isqrt_exact(n: &BigInt) -> Option<BigInt> {
    if n.is_negative() {
        return None;
    }
    if !may_be_square(n.magnitude()) {
        return None;
    }
    // `sqrt` floors and only panics on negative input, excluded above.
    let r = n.sqrt();
    if &r * &r == *n {
        Some(r)
    } else {
        None
    }
}

/// The residues that squares take modulo `m` (`m <= 128`), as a bit set.
pub(crate) const fn square_residues(m: u64) -> u128 {
    let mut mask = 0u128;
    let mut i = 0;
    while i < m {
        mask |= 1u128 << ((i * i) % m);
        i += 1;
    }
    mask
}

const QR64: u128 = square_residues(64);
const QR63: u128 = square_residues(63);
const QR65: u128 = square_residues(65);
const QR11: u128 = square_residues(11);

/// False only if `n` is certainly not a perfect square (residues mod 64, 63, 65, 11 reject
/// all but about 1% of non-squares).
pub(crate) fn may_be_square(n: &BigUint) -> bool {
    // Invariant: n = 0 has no digits, and 0 is its low 64 bits.
    let low = n.iter_u64_digits().next().unwrap_or(0);
    if QR64 >> (low & 63) & 1 == 0 {
        return false;
    }
    let r = mod_u64(n, 63 * 65 * 11);
    QR63 >> (r % 63) & 1 == 1 && QR65 >> (r % 65) & 1 == 1 && QR11 >> (r % 11) & 1 == 1
}

/// `n mod m` for a machine modulus without allocating (`m > 0`; `m = 0` returns 0).
pub(crate) fn mod_u64(n: &BigUint, m: u64) -> u64 {
    if m == 0 {
        return 0;
    }
    let mut digits = n.iter_u64_digits().rev();
    // The leading digit needs only a 64-bit division.
    let mut r = match digits.next() {
        Some(d) => d % m,
        None => return 0,
    };
    let m = u128::from(m);
    for digit in digits {
        // r < m <= u64::MAX, so the cast back is lossless.
        r = ((u128::from(r) << 64 | u128::from(digit)) % m) as u64;
    }
    r
}

/// Binary gcd of machine words.
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// `gcd(|a|, |b|)`. num-bigint's gcd costs about a microsecond even for one-word operands,
/// so machine-sized cases (the common ones) go through [`gcd_u64`].
pub(crate) fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    let (am, bm) = (a.magnitude(), b.magnitude());
    match (am.to_u64(), bm.to_u64()) {
        (Some(x), Some(y)) => BigInt::from(gcd_u64(x, y)),
        (Some(x), None) => BigInt::from(gcd_u64(x, mod_u64(bm, x))),
        (None, Some(y)) => BigInt::from(gcd_u64(mod_u64(am, y), y)),
        (None, None) => BigInt::from(lehmer_gcd(am.clone(), bm.clone())),
    }
}

/// Lehmer's gcd (Knuth, TAOCP 2, 4.5.2, Algorithm L) on 63-bit leading parts. num-bigint's
/// binary gcd shifts and subtracts the whole operands once per bit, which dominated the
/// tower's coefficient arithmetic (thousands of bits); Lehmer does one multiprecision step per
/// ~63 bits of quotients. Correct whatever the leading parts give: each step maps `(u, v)` by
/// a matrix of determinant ±1 (or by one Euclidean division), which keeps the gcd; Knuth's
/// quotient test keeps both results non-negative, and `abs` is taken regardless.
pub(crate) fn lehmer_gcd(mut u: BigUint, mut v: BigUint) -> BigUint {
    if u < v {
        std::mem::swap(&mut u, &mut v);
    }
    // A power of two (the dyadic denominators of most coordinates): gcd by trailing zeros.
    for x in [&u, &v] {
        if let Some(t) = x.trailing_zeros() {
            if x.bits() == t + 1 {
                let other = if std::ptr::eq(x, &u) { &v } else { &u };
                let s = other.trailing_zeros().map_or(t, |o| o.min(t));
                return BigUint::one() << s;
            }
        }
    }
    loop {
        if v.is_zero() {
            return u;
        }
        if let (Some(x), Some(y)) = (u.to_u64(), v.to_u64()) {
            return BigUint::from(gcd_u64(x, y));
        }
        if let Some(y) = v.to_u64() {
            return BigUint::from(gcd_u64(mod_u64(&u, y), y));
        }
        let shift = u.bits().saturating_sub(63);
        // Invariant: shift leaves at most 63 bits of u (and v <= u), so both fit an i128.
        let mut uh = (&u >> shift).to_i128().unwrap_or(0);
        // Invariant: as for uh (v <= u).
        let mut vh = (&v >> shift).to_i128().unwrap_or(0);
        let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
        loop {
            if vh + c == 0 || vh + d == 0 {
                break;
            }
            let q = (uh + a) / (vh + c);
            if q != (uh + b) / (vh + d) {
                break;
            }
            (a, c) = (c, a - q * c);
            (b, d) = (d, b - q * d);
            (uh, vh) = (vh, uh - q * vh);
        }
        if b == 0 {
            let r = &u % &v;
            u = v;
            v = r;
        } else {
            let (ub, vb) = (BigInt::from(u), BigInt::from(v));
            let t = BigInt::from(a) * &ub + BigInt::from(b) * &vb;
            let w = BigInt::from(c) * &ub + BigInt::from(d) * &vb;
            u = t.into_parts().1;
            v = w.into_parts().1;
            if u < v {
                std::mem::swap(&mut u, &mut v);
            }
        }
    }
}

/// `n / d` in lowest terms with a positive denominator (`d != 0`, else 0 is returned; every
/// caller passes a non-zero denominator).
pub(crate) fn reduced(mut n: BigInt, mut d: BigInt) -> Rational {
    if d.is_zero() || n.is_zero() {
        return Rational::zero();
    }
    if d.is_negative() {
        n = -n;
        d = -d;
    }
    if !d.is_one() {
        let g = gcd(&n, &d);
        if !g.is_one() {
            n /= &g;
            d /= &g;
        }
    }
    Rational::new_raw(n, d)
}

/// `a · b` for normalised rationals, with the fast gcd (cross-cancellation keeps the result
/// reduced without a final gcd).
pub(crate) fn mul(a: &Rational, b: &Rational) -> Rational {
    if a.is_zero() || b.is_zero() {
        return Rational::zero();
    }
    let (an, ad, bn, bd) = (a.numer(), a.denom(), b.numer(), b.denom());
    if ad.is_one() && bd.is_one() {
        return Rational::new_raw(an * bn, BigInt::one());
    }
    let g1 = gcd(an, bd);
    let g2 = gcd(bn, ad);
    let div = |x: &BigInt, g: &BigInt| if g.is_one() { x.clone() } else { x / g };
    Rational::new_raw(div(an, &g1) * div(bn, &g2), div(ad, &g2) * div(bd, &g1))
}

/// `a · k` for an integer `k`.
pub(crate) fn mul_int(a: &Rational, k: &BigInt) -> Rational {
    if a.is_zero() || k.is_zero() {
        return Rational::zero();
    }
    let ad = a.denom();
    if ad.is_one() {
        return Rational::new_raw(a.numer() * k, BigInt::one());
    }
    let g = gcd(k, ad);
    if g.is_one() {
        Rational::new_raw(a.numer() * k, ad.clone())
    } else {
        Rational::new_raw(a.numer() * (k / &g), ad / &g)
    }
}

/// `a + b` for normalised rationals, with the fast gcd.
pub(crate) fn add(a: &Rational, b: &Rational) -> Rational {
    add_signed(a, b, false)
}

/// `a − b` for normalised rationals, with the fast gcd.
pub(crate) fn sub(a: &Rational, b: &Rational) -> Rational {
    add_signed(a, b, true)
}

/// `a + b`, or `a − b` when `negate`, without cloning `b` to negate it.
fn add_signed(a: &Rational, b: &Rational, negate: bool) -> Rational {
    if b.is_zero() {
        return a.clone();
    }
    if a.is_zero() {
        return if negate { -b } else { b.clone() };
    }
    let (an, ad, bd) = (a.numer(), a.denom(), b.denom());
    let negated;
    let bn = if negate {
        negated = -b.numer();
        &negated
    } else {
        b.numer()
    };
    if ad == bd {
        return reduced(an + bn, ad.clone());
    }
    if ad.is_one() {
        return Rational::new_raw(an * bd + bn, bd.clone());
    }
    if bd.is_one() {
        return Rational::new_raw(an + bn * ad, ad.clone());
    }
    // Henrici (Knuth, TAOCP 2, 4.5.1): with d1 = gcd(ad, bd), t = an·(bd/d1) + bn·(ad/d1),
    // d2 = gcd(t, d1), the sum is (t/d2) / ((ad/d1)·(bd/d2)) in lowest terms. A prime p
    // dividing ad/d1 divides neither an (a is reduced) nor bd/d1, so not t; likewise for
    // bd/d1; and a common prime of t and d1 is removed by d2. Both gcds run on operands
    // about the size of one denominator, not on the product that `reduced` would see.
    let d1 = gcd(ad, bd);
    if d1.is_one() {
        return Rational::new_raw(an * bd + bn * ad, ad * bd);
    }
    let (ad1, bd1) = (ad / &d1, bd / &d1);
    let t = an * &bd1 + bn * &ad1;
    if t.is_zero() {
        return Rational::zero();
    }
    let d2 = gcd(&t, &d1);
    if d2.is_one() {
        Rational::new_raw(t, ad1 * bd)
    } else {
        Rational::new_raw(t / &d2, ad1 * (bd / &d2))
    }
}

/// `a / b` (b ≠ 0) for normalised rationals, with the fast gcd (`recip` needs none).
pub(crate) fn div(a: &Rational, b: &Rational) -> Rational {
    mul(a, &b.recip())
}

/// `p/q` in lowest terms with a positive denominator, or `p` when the denominator is one.
pub fn format_rational(q: &Rational) -> String {
    let (n, d) = (q.numer(), q.denom());
    if d.is_zero() {
        // Unreachable for normalised rationals; print something recognisably wrong.
        return format!("{n}/0");
    }
    let g = gcd(n, d);
    let (mut n, mut d) = if g.is_one() {
        (n.clone(), d.clone())
    } else {
        (n / &g, d / &g)
    };
    if d.is_negative() {
        n = -n;
        d = -d;
    }
    if d.is_one() {
        n.to_string()
    } else {
        format!("{n}/{d}")
    }
}

/// Parse `p`, `-p`, `+p` or `p/q` (decimal digits only, `q != 0`). Surrounding whitespace is
/// ignored; anything else is `None`. The inverse of [`format_rational`].
pub fn parse_rational(s: &str) -> Option<Rational> {
    let s = s.trim();
    let (num, den) = match s.split_once('/') {
        Some((a, b)) => (a, Some(b)),
        None => (s, None),
    };
    let (negative, digits) = match num.as_bytes().first() {
        Some(b'-') => (true, &num[1..]),
        Some(b'+') => (false, &num[1..]),
        _ => (false, num),
    };
    let mut n = BigInt::from_biguint(BigSign::Plus, parse_digits(digits)?);
    if negative {
        n = -n;
    }
    let d = match den {
        Some(den) => BigInt::from_biguint(BigSign::Plus, parse_digits(den)?),
        None => BigInt::one(),
    };
    if d.is_zero() {
        return None;
    }
    Some(Rational::new(n, d))
}

/// A non-empty run of ASCII digits (the big-integer parser alone would also accept `_`).
fn parse_digits(s: &str) -> Option<BigUint> {
    if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    BigUint::parse_bytes(s.as_bytes(), 10)
}

/// `2^j` as a double for `-1074 <= j <= 1023`.
fn pow2(j: i64) -> f64 {
    if j >= -1022 {
        f64::from_bits(((j + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (j + 1074))
    }
}

/// The rounding of a positive quotient `n / d` to doubles.
struct Rounded {
    /// The largest double `<= n/d` (`f64::MAX` on overflow, 0 below the subnormals).
    trunc: f64,
    /// Whether `trunc == n/d` exactly.
    exact: bool,
    /// The smallest double `>= n/d` (infinity on overflow).
    hi: f64,
    /// The nearest double, ties to even (infinity on overflow).
    nearest: f64,
}

impl Rounded {
    fn lo_hi(&self) -> (f64, f64) {
        (self.trunc, self.hi)
    }
}

fn apply_sign(negative: bool, (lo, hi): (f64, f64)) -> (f64, f64) {
    if negative {
        (-hi, -lo)
    } else {
        (lo, hi)
    }
}

/// Round `n / d` (both positive) to doubles exactly.
///
/// Shift so that the integer quotient `Q = floor(n 2^k / d)` has 66 or 67 bits, remember
/// whether the division left a remainder (sticky bit), then drop the low bits of `Q` that do
/// not fit the 53-bit significand (more of them for subnormals).
fn round_magnitude(n: &BigUint, d: &BigUint) -> Rounded {
    if n.is_zero() || d.is_zero() {
        // Callers handle these; zero is exact, and n/0 gets the widest answer.
        let hi = if n.is_zero() { 0.0 } else { f64::INFINITY };
        return Rounded {
            trunc: 0.0,
            exact: n.is_zero(),
            hi,
            nearest: 0.0,
        };
    }
    // n/d lies in [2^(e-1), 2^(e+1)) with e = bits(n) - bits(d), so with k = 66 - e the
    // quotient Q lies in [2^65, 2^67).
    let e = n.bits() as i64 - d.bits() as i64;
    let k = 66 - e;
    let (q, sticky) = if d.is_one() && k < 0 {
        // An integer: Q is n's top bits, the sticky bit whether any bit below them is set
        // (a shift, not a division by a power of two).
        let drop = (-k) as u64;
        (n >> drop, n.trailing_zeros().is_some_and(|z| z < drop))
    } else {
        let (q, r) = if k >= 0 {
            (n << (k as usize)).div_rem(d)
        } else {
            n.div_rem(&(d << ((-k) as usize)))
        };
        (q, !r.is_zero())
    };
    let Some(q) = q.to_u128() else {
        // Unreachable (Q < 2^67); answer with a valid but useless enclosure.
        return Rounded {
            trunc: 0.0,
            exact: false,
            hi: f64::INFINITY,
            nearest: 0.0,
        };
    };
    let b = i64::from(128 - q.leading_zeros());
    // The value lies in [2^top, 2^(top+1)).
    let top = b - 1 - k;
    if top >= 1024 {
        return Rounded {
            trunc: f64::MAX,
            exact: false,
            hi: f64::INFINITY,
            nearest: f64::INFINITY,
        };
    }
    // Exponent of the last significand bit: 52 below the top, but never below the subnormal
    // limit 2^-1074.
    let lsb = (top - 52).max(-1074);
    // Number of low bits of Q to drop; at least b - 53 >= 13.
    let s = lsb + k;
    if s >= 128 {
        // Q < 2^67 <= 2^(s-1): below half the smallest subnormal.
        return Rounded {
            trunc: 0.0,
            exact: false,
            hi: f64::from_bits(1),
            nearest: 0.0,
        };
    }
    let m = q >> s;
    let rem = q & ((1u128 << s) - 1);
    let half = 1u128 << (s - 1);
    let exact = rem == 0 && !sticky;
    let round_up = rem > half || (rem == half && (sticky || m & 1 == 1));
    let scale = pow2(lsb);
    // m < 2^53 so both conversions are exact, and so is the product when it is in range.
    let trunc = m as f64 * scale;
    let nearest = if round_up {
        (m + 1) as f64 * scale
    } else {
        trunc
    };
    let hi = if exact {
        trunc
    } else {
        // (m + 1) <= 2^53 is exact; the product is 2^1024 -> infinity only on overflow.
        (m + 1) as f64 * scale
    };
    Rounded {
        trunc,
        exact,
        hi,
        nearest,
    }
}

#[cfg(test)]
mod tests;

//! The project's one textual syntax for exact numbers, and the `vigil exact` report.
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := '-' unary | primary
//! primary := number | '(' expr ')' | 'sqrt' '(' expr ')'
//! number  := digit+ ('.' digit+)?
//! ```
//!
//! Whitespace may separate tokens. Unary minus binds tighter than `*` and `/`, which bind
//! tighter than `+` and `-`; binary operators associate to the left. A fraction `p/q` is
//! simply a division, and a decimal `2.5` is the exact rational `25/10`. This is what
//! [`SqrtSum`](super::SqrtSum) and [`Real`] print, so their `Display` reads back exactly.
//!
//! Untrusted input is safe: expressions longer than [`MAX_LEN`] bytes or nested deeper than
//! [`MAX_DEPTH`] are refused with a typed error (the recursion depth is bounded by the nesting,
//! and runs of unary minus are parsed in a loop), and the exact sign tests behind `/` and
//! `sqrt` refine to at most [`PRECISION_LIMIT_BITS`] bits by default (a caller may choose
//! another cap with [`parse_real_within`] and [`evaluate_within`]).

use std::fmt;

use num_bigint::BigInt;

use super::real::{Real, Refusal};
use super::{ExactError, Rational, Sign};

/// Longest accepted expression, in bytes.
pub const MAX_LEN: usize = 100_000;
/// Deepest accepted nesting of parentheses (including those of `sqrt(…)`).
pub const MAX_DEPTH: usize = 200;
/// Refinement precision (bits) beyond which parsing and [`evaluate`] give up with
/// [`SyntaxErrorKind::TooExpensive`] instead of working on: about 78,000 decimal digits.
pub const PRECISION_LIMIT_BITS: u64 = 1 << 18;
/// Most digits after the decimal point that [`evaluate`] prints.
pub const MAX_DIGITS: usize = 10_000;

/// What went wrong, without the position.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SyntaxErrorKind {
    /// Nothing but whitespace.
    Empty,
    /// A character that cannot stand here.
    Unexpected(char),
    /// A number (or an opening parenthesis, or `sqrt`) was needed here.
    ExpectedNumber,
    /// A decimal point must be followed by a digit.
    ExpectedDigit,
    /// `sqrt` must be followed by `(`.
    ExpectedOpenParen,
    /// A parenthesis was not closed.
    ExpectedCloseParen,
    /// A name other than `sqrt`.
    UnknownName(String),
    /// The divisor is exactly zero.
    DivisionByZero,
    /// The argument of `sqrt` is exactly negative.
    NegativeRadicand,
    /// Longer than [`MAX_LEN`] bytes.
    TooLong,
    /// Nested deeper than [`MAX_DEPTH`].
    TooDeep,
    /// Deciding a sign exactly needs more than this many bits of precision.
    TooExpensive(u64),
    /// More than [`MAX_DIGITS`] digits were requested.
    TooManyDigits,
}

/// A typed parse (or evaluation) error at a byte offset of the input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SyntaxError {
    /// Byte offset (0-based) where the problem was found.
    pub position: usize,
    pub kind: SyntaxErrorKind,
}

impl SyntaxError {
    fn new(position: usize, kind: SyntaxErrorKind) -> SyntaxError {
        SyntaxError { position, kind }
    }

    /// The message without the position, e.g. `unexpected ')'`.
    pub fn message(&self) -> String {
        match &self.kind {
            SyntaxErrorKind::Empty => "empty expression".to_string(),
            SyntaxErrorKind::Unexpected(c) => format!("unexpected {c:?}"),
            SyntaxErrorKind::ExpectedNumber => "expected a number".to_string(),
            SyntaxErrorKind::ExpectedDigit => "expected a digit".to_string(),
            SyntaxErrorKind::ExpectedOpenParen => "expected '(' after sqrt".to_string(),
            SyntaxErrorKind::ExpectedCloseParen => "expected ')'".to_string(),
            SyntaxErrorKind::UnknownName(n) => format!("unknown name '{n}'"),
            SyntaxErrorKind::DivisionByZero => "division by zero".to_string(),
            SyntaxErrorKind::NegativeRadicand => "square root of a negative number".to_string(),
            SyntaxErrorKind::TooLong => format!("expression longer than {MAX_LEN} bytes"),
            SyntaxErrorKind::TooDeep => format!("expression nested deeper than {MAX_DEPTH}"),
            SyntaxErrorKind::TooExpensive(bits) => {
                format!("deciding this exactly needs more than {bits} bits of precision")
            }
            SyntaxErrorKind::TooManyDigits => format!("more than {MAX_DIGITS} digits requested"),
        }
    }
}

impl fmt::Display for SyntaxError {
    /// `unexpected ')' at 7`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} at {}", self.message(), self.position)
    }
}

impl std::error::Error for SyntaxError {}

/// Parse an exact number in the project's syntax.
pub fn parse_real(s: &str) -> Result<Real, SyntaxError> {
    parse_real_within(s, PRECISION_LIMIT_BITS)
}

/// [`parse_real`] whose exact sign tests (of divisors and radicands) refine to at most
/// `max_bits` bits; beyond that, [`SyntaxErrorKind::TooExpensive`].
pub fn parse_real_within(s: &str, max_bits: u64) -> Result<Real, SyntaxError> {
    if s.len() > MAX_LEN {
        return Err(SyntaxError::new(MAX_LEN, SyntaxErrorKind::TooLong));
    }
    let mut p = Parser {
        s: s.as_bytes(),
        text: s,
        pos: 0,
        cap: max_bits,
    };
    p.skip_ws();
    if p.pos == p.s.len() {
        return Err(SyntaxError::new(0, SyntaxErrorKind::Empty));
    }
    let value = p.expr(0)?;
    p.skip_ws();
    if p.pos < p.s.len() {
        return Err(p.unexpected());
    }
    Ok(value)
}

/// What `vigil exact EXPR --digits N` prints.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct ExactReport {
    /// −1, 0 or 1.
    pub sign: i32,
    /// Exactly zero.
    pub zero: bool,
    /// The value rounded to the requested digits, ties to even.
    pub decimal: String,
}

/// Parse `expr` and report its exact sign and its value to `digits` decimals.
pub fn evaluate(expr: &str, digits: usize) -> Result<ExactReport, SyntaxError> {
    evaluate_within(expr, digits, PRECISION_LIMIT_BITS)
}

/// [`evaluate`] with every refinement capped at `max_bits` bits.
pub fn evaluate_within(
    expr: &str,
    digits: usize,
    max_bits: u64,
) -> Result<ExactReport, SyntaxError> {
    if digits > MAX_DIGITS {
        return Err(SyntaxError::new(0, SyntaxErrorKind::TooManyDigits));
    }
    let value = parse_real_within(expr, max_bits)?;
    let expensive = |_| SyntaxError::new(0, SyntaxErrorKind::TooExpensive(max_bits));
    let sign = value.try_sign_within(max_bits).map_err(expensive)?;
    let decimal = value
        .to_decimal_within(digits, max_bits)
        .map_err(expensive)?;
    Ok(ExactReport {
        sign: sign.to_i32(),
        zero: sign == Sign::Zero,
        decimal,
    })
}

struct Parser<'a> {
    s: &'a [u8],
    text: &'a str,
    pos: usize,
    /// Precision cap of the exact sign tests behind `/` and `sqrt`.
    cap: u64,
}

impl Parser<'_> {
    fn skip_ws(&mut self) {
        while self
            .s
            .get(self.pos)
            .is_some_and(|b| b.is_ascii_whitespace())
        {
            self.pos += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }

    /// The error for the character at the current position (which is on a char boundary:
    /// the parser only ever advances over ASCII bytes).
    fn unexpected(&self) -> SyntaxError {
        match self.text.get(self.pos..).and_then(|t| t.chars().next()) {
            Some(c) => SyntaxError::new(self.pos, SyntaxErrorKind::Unexpected(c)),
            None => SyntaxError::new(self.pos, SyntaxErrorKind::ExpectedNumber),
        }
    }

    fn expr(&mut self, depth: usize) -> Result<Real, SyntaxError> {
        let mut acc = self.term(depth)?;
        loop {
            self.skip_ws();
            match self.peek() {
                Some(b'+') => {
                    self.pos += 1;
                    let rhs = self.term(depth)?;
                    acc = acc.add(&rhs);
                }
                Some(b'-') => {
                    self.pos += 1;
                    let rhs = self.term(depth)?;
                    acc = acc.sub(&rhs);
                }
                _ => return Ok(acc),
            }
        }
    }

    fn term(&mut self, depth: usize) -> Result<Real, SyntaxError> {
        let mut acc = self.unary(depth)?;
        loop {
            self.skip_ws();
            match self.peek() {
                Some(b'*') => {
                    self.pos += 1;
                    let rhs = self.unary(depth)?;
                    acc = acc.mul(&rhs);
                }
                Some(b'/') => {
                    let at = self.pos;
                    self.pos += 1;
                    let rhs = self.unary(depth)?;
                    acc = acc
                        .div_within(&rhs, self.cap)
                        .map_err(|e| refusal(at, e, self.cap))?;
                }
                _ => return Ok(acc),
            }
        }
    }

    /// A run of unary minus signs is counted in a loop, not by recursion.
    fn unary(&mut self, depth: usize) -> Result<Real, SyntaxError> {
        let mut negations = 0usize;
        loop {
            self.skip_ws();
            if self.peek() == Some(b'-') {
                self.pos += 1;
                negations += 1;
            } else {
                break;
            }
        }
        let mut x = self.primary(depth)?;
        for _ in 0..negations {
            x = x.neg();
        }
        Ok(x)
    }

    fn primary(&mut self, depth: usize) -> Result<Real, SyntaxError> {
        self.skip_ws();
        let start = self.pos;
        match self.peek() {
            None | Some(b')' | b'*' | b'/' | b'+') => {
                Err(SyntaxError::new(start, SyntaxErrorKind::ExpectedNumber))
            }
            Some(b'0'..=b'9') => self.number(),
            Some(b'(') => self.parenthesised(depth),
            Some(b) if b.is_ascii_alphabetic() => {
                while self
                    .peek()
                    .is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_')
                {
                    self.pos += 1;
                }
                let name = &self.text[start..self.pos];
                if name != "sqrt" {
                    return Err(SyntaxError::new(
                        start,
                        SyntaxErrorKind::UnknownName(name.to_string()),
                    ));
                }
                self.skip_ws();
                if self.peek() != Some(b'(') {
                    return Err(SyntaxError::new(
                        self.pos,
                        SyntaxErrorKind::ExpectedOpenParen,
                    ));
                }
                let arg = self.parenthesised(depth)?;
                arg.sqrt_within(self.cap)
                    .map_err(|e| refusal(start, e, self.cap))
            }
            Some(_) => Err(self.unexpected()),
        }
    }

    /// `( expr )` at the current position, one level deeper.
    fn parenthesised(&mut self, depth: usize) -> Result<Real, SyntaxError> {
        if depth >= MAX_DEPTH {
            return Err(SyntaxError::new(self.pos, SyntaxErrorKind::TooDeep));
        }
        self.pos += 1;
        let inner = self.expr(depth + 1)?;
        self.skip_ws();
        if self.peek() != Some(b')') {
            return Err(match self.peek() {
                None => SyntaxError::new(self.pos, SyntaxErrorKind::ExpectedCloseParen),
                Some(_) => self.unexpected(),
            });
        }
        self.pos += 1;
        Ok(inner)
    }

    /// `digit+ ('.' digit+)?` as an exact rational.
    fn number(&mut self) -> Result<Real, SyntaxError> {
        let start = self.pos;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.pos += 1;
        }
        let int_end = self.pos;
        let mut frac_digits = 0usize;
        if self.peek() == Some(b'.') {
            self.pos += 1;
            let frac_start = self.pos;
            while self.peek().is_some_and(|b| b.is_ascii_digit()) {
                self.pos += 1;
            }
            frac_digits = self.pos - frac_start;
            if frac_digits == 0 {
                return Err(SyntaxError::new(self.pos, SyntaxErrorKind::ExpectedDigit));
            }
        }
        let mut digits = Vec::with_capacity(self.pos - start);
        digits.extend_from_slice(&self.s[start..int_end]);
        if frac_digits > 0 {
            digits.extend_from_slice(&self.s[int_end + 1..self.pos]);
        }
        // Only ASCII digits were collected, and at least one (the caller saw a digit): a
        // failure here would be a bug, refused as a missing digit rather than read as 0.
        let Some(n) = BigInt::parse_bytes(&digits, 10) else {
            return Err(SyntaxError::new(start, SyntaxErrorKind::ExpectedDigit));
        };
        let d = num_traits::pow(BigInt::from(10u32), frac_digits);
        Ok(Real::from_rational(Rational::new(n, d)))
    }
}

fn refusal(at: usize, e: Refusal, cap: u64) -> SyntaxError {
    let kind = match e {
        Refusal::Exact(ExactError::DivisionByZero) => SyntaxErrorKind::DivisionByZero,
        Refusal::Exact(ExactError::NegativeRadicand(_)) => SyntaxErrorKind::NegativeRadicand,
        Refusal::Limit(_) => SyntaxErrorKind::TooExpensive(cap),
    };
    SyntaxError::new(at, kind)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(s: &str) -> Real {
        parse_real(s).unwrap_or_else(|e| panic!("{s:?}: {e}"))
    }

    fn rational(s: &str) -> Rational {
        value(s)
            .as_rational()
            .cloned()
            .unwrap_or_else(|| panic!("{s:?} is not a rational leaf"))
    }

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(BigInt::from(n), BigInt::from(d))
    }

    fn err(s: &str) -> SyntaxError {
        match parse_real(s) {
            Ok(v) => panic!("{s:?} parsed as {v}"),
            Err(e) => e,
        }
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(rational("1 + 2 * 3"), q(7, 1));
        assert_eq!(rational("(1 + 2) * 3"), q(9, 1));
        assert_eq!(rational("8 / 4 / 2"), q(1, 1));
        assert_eq!(rational("8 - 4 - 2"), q(2, 1));
        assert_eq!(rational("-2 * 3"), q(-6, 1));
        assert_eq!(rational("2 * -3"), q(-6, 1));
        assert_eq!(rational("--2"), q(2, 1));
        assert_eq!(rational("- - -2"), q(-2, 1));
        assert_eq!(rational("1 - -1"), q(2, 1));
        assert_eq!(rational("3/4"), q(3, 4));
        assert_eq!(rational("-3/4 + 1"), q(1, 4));
        assert_eq!(rational("1/2/3"), q(1, 6));
        assert_eq!(rational("2*1/3"), q(2, 3));
        assert_eq!(rational("  7\t\n"), q(7, 1));
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(rational("2.5"), q(5, 2));
        assert_eq!(rational("-0.125"), q(-1, 8));
        assert_eq!(rational("007.50"), q(15, 2));
        assert_eq!(rational("0.1 + 0.2 - 0.3"), q(0, 1));
        assert_eq!(value("0.1 + 0.2 - 0.3").sign(), Sign::Zero);
        let big = "123456789012345678901234567890.000000000000000000001";
        let want = Rational::new(
            "123456789012345678901234567890000000000000000000001"
                .parse()
                .unwrap(),
            num_traits::pow(BigInt::from(10), 21),
        );
        assert_eq!(rational(big), want);
    }

    #[test]
    fn roots_and_zeros() {
        assert_eq!(value("sqrt(2)*sqrt(8) - 4").sign(), Sign::Zero);
        assert!(value("sqrt(2)*sqrt(8) - 4").is_zero());
        assert_eq!(value("sqrt( 16 )").as_rational(), Some(&q(4, 1)));
        assert_eq!(value("sqrt(sqrt(16)) - 2").sign(), Sign::Zero);
        assert_eq!(
            value("sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)").sign(),
            Sign::Zero
        );
        assert_eq!(
            value("sqrt(2) - 1.4142135623730950488").sign(),
            Sign::Positive
        );
        assert_eq!(value("sqrt(0)").sign(), Sign::Zero);
        assert_eq!(value("sqrt(2 - 2)").as_rational(), Some(&q(0, 1)));
    }

    #[test]
    fn errors_are_typed_and_positioned() {
        let e = err("(1 + 2))");
        assert_eq!(e.kind, SyntaxErrorKind::Unexpected(')'));
        assert_eq!(e.to_string(), "unexpected ')' at 7");
        let e = err("1 +");
        assert_eq!((e.position, &e.kind), (3, &SyntaxErrorKind::ExpectedNumber));
        assert_eq!(e.to_string(), "expected a number at 3");
        assert_eq!(err("-2^").kind, SyntaxErrorKind::Unexpected('^'));
        assert_eq!(err("-2^").position, 2);
        assert_eq!(err("2^3").kind, SyntaxErrorKind::Unexpected('^'));
        assert_eq!(err("").kind, SyntaxErrorKind::Empty);
        assert_eq!(err("   ").to_string(), "empty expression at 0");
        assert_eq!(err("()").kind, SyntaxErrorKind::ExpectedNumber);
        assert_eq!(err("(1").kind, SyntaxErrorKind::ExpectedCloseParen);
        assert_eq!(err("(1 2)").kind, SyntaxErrorKind::Unexpected('2'));
        assert_eq!(err("1 2").kind, SyntaxErrorKind::Unexpected('2'));
        assert_eq!(err("2.").kind, SyntaxErrorKind::ExpectedDigit);
        assert_eq!(err(".5").kind, SyntaxErrorKind::Unexpected('.'));
        assert_eq!(err("1e5").kind, SyntaxErrorKind::Unexpected('e'));
        assert_eq!(err("+1").kind, SyntaxErrorKind::ExpectedNumber);
        assert_eq!(err("1 * * 2").position, 4);
        assert_eq!(
            err("cbrt(8)").kind,
            SyntaxErrorKind::UnknownName("cbrt".into())
        );
        assert_eq!(err("sqrt 2").kind, SyntaxErrorKind::ExpectedOpenParen);
        assert_eq!(err("1 + é").kind, SyntaxErrorKind::Unexpected('é'));
        assert_eq!(err("1 + é").position, 4);
        assert_eq!(err("2 é").position, 2);
    }

    #[test]
    fn division_by_zero_and_negative_radicands_are_refused() {
        let e = err("1/0");
        assert_eq!((e.position, &e.kind), (1, &SyntaxErrorKind::DivisionByZero));
        assert_eq!(e.message(), "division by zero");
        let e = err("1 / (sqrt(2)*sqrt(2) - 2)");
        assert_eq!(e.kind, SyntaxErrorKind::DivisionByZero);
        let e = err("1 / (sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2))");
        assert_eq!(e.kind, SyntaxErrorKind::DivisionByZero);
        let e = err("2 + sqrt(-1)");
        assert_eq!(
            (e.position, &e.kind),
            (4, &SyntaxErrorKind::NegativeRadicand)
        );
        assert_eq!(e.message(), "square root of a negative number");
        assert_eq!(
            err("sqrt(sqrt(2) - 1.5)").kind,
            SyntaxErrorKind::NegativeRadicand
        );
    }

    #[test]
    fn limits_are_typed_errors_not_crashes() {
        let deep = format!(
            "{}1{}",
            "(".repeat(100_000 / 2 - 1),
            ")".repeat(100_000 / 2 - 1)
        );
        assert_eq!(err(&deep).kind, SyntaxErrorKind::TooDeep);
        assert_eq!(err(&deep).position, MAX_DEPTH);
        let deep_roots = format!("{}2{}", "sqrt(".repeat(1000), ")".repeat(1000));
        assert_eq!(err(&deep_roots).kind, SyntaxErrorKind::TooDeep);
        let ok = format!("{}2{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert_eq!(rational(&ok), q(2, 1));
        let too_deep = format!(
            "{}2{}",
            "(".repeat(MAX_DEPTH + 1),
            ")".repeat(MAX_DEPTH + 1)
        );
        assert_eq!(err(&too_deep).kind, SyntaxErrorKind::TooDeep);
        let long = "1+".repeat(MAX_LEN / 2) + "1";
        assert_eq!(err(&long).kind, SyntaxErrorKind::TooLong);
        // Long but legal: a 50,000-term sum and a run of minus signs.
        let sum = "1+".repeat(MAX_LEN / 2 - 1) + "1";
        assert_eq!(rational(&sum), q(50_000, 1));
        let minus = "-".repeat(MAX_LEN - 1) + "1";
        assert_eq!(rational(&minus), q(-1, 1));
        let roots = "sqrt(2)+".repeat(MAX_LEN / 8 - 1) + "1";
        assert_eq!(value(&roots).sign(), Sign::Positive);
    }

    #[test]
    fn evaluate_reports_sign_zero_and_decimal() {
        let r = evaluate("sqrt(2) - 2", 5).unwrap();
        assert_eq!(
            r,
            ExactReport {
                sign: -1,
                zero: false,
                decimal: "-0.58579".into()
            }
        );
        assert_eq!(
            crate::output::document("exact", &r),
            "{\"schema\":\"vigil/1\",\"command\":\"exact\",\"sign\":-1,\"zero\":false,\"decimal\":\"-0.58579\"}\n"
        );
        let z = evaluate("sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)", 3).unwrap();
        assert_eq!((z.sign, z.zero, z.decimal.as_str()), (0, true, "0.000"));
        let h = evaluate("1/8", 2).unwrap();
        assert_eq!((h.sign, h.decimal.as_str()), (1, "0.12"));
        assert_eq!(
            evaluate("1/0", 2).unwrap_err().kind,
            SyntaxErrorKind::DivisionByZero
        );
        assert_eq!(
            evaluate("1", MAX_DIGITS + 1).unwrap_err().kind,
            SyntaxErrorKind::TooManyDigits
        );
    }
}

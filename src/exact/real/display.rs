//! `Real`'s `Display` and `Debug`: the DAG printed as an expression, iteratively.

use super::{Kind, Real};
use crate::exact::rational::{self};
use crate::exact::Rational;
use num_traits::{One, Signed};
use std::fmt;

/// Binding strength of a printed node: `Sum` (`a + b`), `Product` (`a*b`, `a/b`, `p/q`),
/// `Unary` (`-a`, `-3`), `Atom` (integers, `sqrt(…)`).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Prec {
    Sum,
    Product,
    Unary,
    Atom,
}

impl Real {
    pub(super) fn prec(&self) -> Prec {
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

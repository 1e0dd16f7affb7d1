//! `vigil exact`: audit an exact number written in vigil's syntax.

use super::options::OutputOpts;
use super::{emit, Ctx, Report};
use crate::error::{Error, LimitExceeded, ParseError};
use crate::exact::syntax::{ExactReport, SyntaxError, SyntaxErrorKind as K};
use crate::exact::syntax::{MAX_DEPTH, MAX_DIGITS, MAX_LEN};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// The expression: `p/q`, decimals, `+ - * /`, `sqrt(...)`, parentheses, e.g.
    /// "sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)" (quote it for the shell).
    #[arg(allow_hyphen_values = true)]
    pub expr: String,
    /// Most bits of precision spent on deciding one sign exactly (refinement up to the
    /// separation bound); beyond it the answer is refused with exit status 3.
    #[arg(long, value_name = "BITS", default_value_t = crate::exact::syntax::PRECISION_LIMIT_BITS)]
    pub max_bits: u64,
    #[command(flatten)]
    pub out: OutputOpts,
}

impl Report for ExactReport {
    fn text(&self) -> String {
        let zero = if self.zero { " (exactly zero)" } else { "" };
        format!("sign: {}{zero}\ndecimal: {}\n", self.sign, self.decimal)
    }
}

/// `vigil exact`'s errors: syntax, division by zero and negative radicands are bad input
/// (exit status 2); sizes and precision beyond the parser's bounds are limits (exit status 3).
pub(super) fn exact_error(e: &SyntaxError, digits: usize, max_bits: u64) -> Error {
    let limit = |what: &str, value: String, limit: String, flag: &'static str| {
        Error::Limit(LimitExceeded {
            what: what.to_string(),
            value,
            limit,
            flag,
        })
    };
    match e.kind {
        K::TooLong => limit(
            "the expression's length",
            format!("over {MAX_LEN} bytes"),
            format!("{MAX_LEN} bytes"),
            "a fixed limit",
        ),
        K::TooDeep => limit(
            "the expression's nesting depth",
            format!("over {MAX_DEPTH}"),
            MAX_DEPTH.to_string(),
            "a fixed limit",
        ),
        K::TooManyDigits => limit(
            "--digits",
            digits.to_string(),
            MAX_DIGITS.to_string(),
            "a fixed limit",
        ),
        K::TooExpensive(_) => limit(
            "the precision needed to decide a sign exactly",
            format!("over {max_bits} bits"),
            format!("{max_bits} bits"),
            "--max-bits",
        ),
        _ => Error::Parse(ParseError::at(
            format_args!("expression, byte {}", e.position),
            e.message(),
        )),
    }
}

impl Args {
    pub(super) fn run(&self, _ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let (digits, max_bits) = (self.out.digits, self.max_bits);
        let r = crate::exact::syntax::evaluate_within(&self.expr, digits, max_bits)
            .map_err(|e| exact_error(&e, digits, max_bits))?;
        emit(out, "exact", self.out.json, &r)?;
        Ok(0)
    }
}

//! The building blocks of vigil's one JSON schema, `vigil/1` (documented in
//! `docs/output.md`, machine-checked by `schema/vigil-1.schema.json`).
//!
//! One representation per field whatever its value: an exact number that may be irrational is
//! always [`Num`] (`{"exact", "decimal"}`), a number that can only be rational is always its
//! exact text (`"7/3"`), a point is a pair of either, and an optional field is absent rather
//! than `null`. Every document is one line that starts `{"schema":"vigil/1","command":…`;
//! nothing in it depends on the clock (wall-clock fields only with `--timings`), so identical
//! input gives byte-identical output.

pub mod render;
pub mod report;

use crate::exact::rational::format_rational;
use crate::exact::{Rational, Real, SqrtSum, Value};
use serde::Serialize;

/// The schema every JSON document vigil prints declares.
pub const SCHEMA: &str = "vigil/1";

/// An exact number with its decimal companion (display only; `exact` is the value).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Num {
    /// vigil's exact syntax: `p/q`, `sqrt(...)`, `+ - * /` (readable by `vigil exact`).
    pub exact: String,
    /// Correctly rounded to `--digits` places after the point.
    pub decimal: String,
}

impl Num {
    pub fn rational(q: &Rational, digits: usize) -> Num {
        Num {
            exact: format_rational(q),
            decimal: crate::exact::decimal::rational_to_decimal(q, digits),
        }
    }

    pub fn sqrt_sum(x: &SqrtSum, digits: usize) -> Num {
        Num {
            exact: x.to_string(),
            decimal: x.to_decimal(digits),
        }
    }

    /// A `Real`, written in its `SqrtSum` form when it has one.
    pub fn real(x: &Real, digits: usize) -> Num {
        match x.to_sqrt_sum() {
            Some(s) => Num::sqrt_sum(&s, digits),
            None => Num {
                exact: x.to_string(),
                decimal: x.to_decimal(digits),
            },
        }
    }

    pub fn value(v: &Value, digits: usize) -> Num {
        Num {
            exact: v.to_string(),
            decimal: v.to_decimal(digits),
        }
    }

    pub fn one_root(x: &crate::exact::OneRoot, digits: usize) -> Num {
        Num {
            exact: x.to_string(),
            decimal: x.to_decimal(digits),
        }
    }
}

/// A rational point as two exact texts.
pub fn point(p: &[Rational; 2]) -> [String; 2] {
    [format_rational(&p[0]), format_rational(&p[1])]
}

/// A constructed point (coordinates in one quadratic extension) as two [`Num`]s.
pub fn root_point(p: &crate::geom::curve::RootPoint, digits: usize) -> [Num; 2] {
    [Num::one_root(&p.x(), digits), Num::one_root(&p.y(), digits)]
}

/// A point with `Real` coordinates as two [`Num`]s.
pub fn real_point(p: &crate::geom::real_curve::RealPoint, digits: usize) -> [Num; 2] {
    [Num::real(&p.x, digits), Num::real(&p.y, digits)]
}

/// A command's document: the schema and command name first, then the report's fields.
#[derive(Serialize)]
struct Envelope<'a, T: Serialize> {
    schema: &'static str,
    command: &'a str,
    #[serde(flatten)]
    body: &'a T,
}

/// The one-line JSON document of `command`'s report, newline-terminated.
pub fn document<T: Serialize>(command: &str, body: &T) -> String {
    let env = Envelope {
        schema: SCHEMA,
        command,
        body,
    };
    // Invariant: the report types hold strings, integers, booleans and nested structs only
    // (no maps with non-string keys, no floats that could be NaN), which always serialize.
    let mut s = serde_json::to_string(&env).unwrap_or_default();
    s.push('\n');
    s
}

/// Human output's decimals: [`HUMAN_DIGITS`] places, rounded by the caller.
pub const HUMAN_DIGITS: usize = 6;

/// A decimal with its trailing zeros dropped (`0.500000` → `0.5`, `2.000` → `2`).
pub fn short(decimal: &str) -> String {
    match decimal.split_once('.') {
        Some((int, frac)) => {
            let frac = frac.trim_end_matches('0');
            if frac.is_empty() {
                int.to_string()
            } else {
                format!("{int}.{frac}")
            }
        }
        None => decimal.to_string(),
    }
}

/// An exact value for human output: `7/3 ≈ 2.333333` (`decimal` rounded to
/// [`HUMAN_DIGITS`] places), or just `3` when the decimal says no more than the exact text.
pub fn human(exact: &str, decimal: &str) -> String {
    let d = short(decimal);
    if d == exact {
        exact.to_string()
    } else {
        format!("{exact} ≈ {d}")
    }
}

/// `1 triangle`, `3 triangles`, `2 vertices`, `2 boundaries`.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        return format!("1 {noun}");
    }
    let plural = if let Some(stem) = noun.strip_suffix("ex") {
        format!("{stem}ices")
    } else if let Some(stem) = noun
        .strip_suffix('y')
        .filter(|s| !s.ends_with(['a', 'e', 'o', 'u']))
    {
        format!("{stem}ies")
    } else if noun.ends_with(['s', 'x']) || noun.ends_with("ch") {
        format!("{noun}es")
    } else {
        format!("{noun}s")
    };
    format!("{n} {plural}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plurals_and_short_decimals() {
        assert_eq!(count(1, "triangle"), "1 triangle");
        assert_eq!(count(0, "triangle"), "0 triangles");
        assert_eq!(count(2, "boundary"), "2 boundaries");
        assert_eq!(count(2, "ray"), "2 rays");
        assert_eq!(count(5, "vertex"), "5 vertices");
        assert_eq!(count(2, "pass"), "2 passes");
        assert_eq!(short("0.707107"), "0.707107");
        assert_eq!(short("2.00000000"), "2");
        assert_eq!(short("-3"), "-3");
        assert_eq!(human("1/2", "0.500000"), "1/2 ≈ 0.5");
        assert_eq!(human("3", "3.000000"), "3");
    }

    #[test]
    fn a_document_starts_with_its_schema() {
        #[derive(Serialize)]
        struct R {
            n: usize,
        }
        assert_eq!(
            document("demo", &R { n: 3 }),
            "{\"schema\":\"vigil/1\",\"command\":\"demo\",\"n\":3}\n"
        );
    }
}

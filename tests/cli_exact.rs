//! `vigil exact` end to end, and `--stats`: the audit command a user runs on any number the
//! engine prints. Decimals are checked against integer square roots computed here, not by
//! the engine.

mod common;

use common::vigil;
use num_bigint::BigInt;
use serde_json::Value;

fn report(expr: &str, digits: usize) -> Value {
    let d = digits.to_string();
    let (code, out, err) = vigil(&["exact", expr, "--digits", &d, "--json"]);
    assert_eq!(code, 0, "{expr}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{expr}: {e}: {out}"))
}

/// floor(√n) by Newton's method on integers (independent of the library).
fn isqrt(n: &BigInt) -> BigInt {
    if *n < BigInt::from(2) {
        return n.clone();
    }
    let mut x = BigInt::from(1) << (n.bits() / 2 + 1);
    loop {
        let y = (&x + n / &x) >> 1;
        if y >= x {
            return x;
        }
        x = y;
    }
}

/// √k to `digits` decimals, correctly rounded (√k is irrational for non-square k, so no ties).
fn sqrt_decimal(k: u32, digits: usize) -> String {
    let scale = BigInt::from(10).pow(u32::try_from(digits).unwrap());
    // round(√k·10^d) = floor(√(k·10^2d) + 1/2) = floor((√(4k·10^2d) + 1) / 2).
    let n = isqrt(&(BigInt::from(4 * k) * &scale * &scale));
    let r: BigInt = (n + 1) >> 1;
    let s = r.to_string();
    let (int, frac) = s.split_at(s.len() - digits);
    format!("{int}.{frac}")
}

#[test]
fn decimals_match_an_independent_square_root() {
    for (k, digits) in [(2, 40), (3, 75), (17, 5), (99, 200)] {
        let v = report(&format!("sqrt({k})"), digits);
        assert_eq!(v["sign"], 1);
        assert_eq!(v["zero"], false);
        assert_eq!(v["decimal"], sqrt_decimal(k, digits), "sqrt({k})");
    }
    // A value below its rounding: 1 - sqrt(2) < 0, and -(sqrt 2 - 1) to 40 digits.
    let v = report("1 - sqrt(2)", 40);
    let want = sqrt_decimal(2, 40);
    let (int, frac) = want.split_once('.').unwrap();
    assert_eq!(int, "1");
    assert_eq!(v["sign"], -1);
    assert_eq!(v["decimal"], format!("-0.{frac}"));
}

#[test]
fn the_specifications_zeros_are_exactly_zero() {
    for expr in [
        "sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)",
        "((1 + sqrt(5))/2)*((1 + sqrt(5))/2) - (1 + sqrt(5))/2 - 1",
        "sqrt(123456789012345678901234567890123)*sqrt(123456789012345678901234567890123) - 123456789012345678901234567890123",
        "(sqrt(2) + sqrt(3))*(sqrt(2) + sqrt(3)) - 5 - 2*sqrt(6)",
        "0.1 + 0.2 - 0.3",
    ] {
        let v = report(expr, 3);
        assert_eq!(v["sign"], 0, "{expr}");
        assert_eq!(v["zero"], true, "{expr}");
        assert_eq!(v["decimal"], "0.000", "{expr}");
    }
}

#[test]
fn tiny_values_keep_their_sign_and_round_to_zero_without_one() {
    // sqrt(2) - 1.41421356237309504880168872420969807857 (the 38-digit rounding, which is
    // above sqrt 2): about -3.3e-40.
    let n38 = sqrt_decimal(2, 38);
    assert!(n38.ends_with("807857"), "{n38}");
    let expr = format!("sqrt(2) - {n38}");
    let v = report(&expr, 10);
    assert_eq!(v["sign"], -1);
    assert_eq!(v["zero"], false);
    assert_eq!(v["decimal"], "0.0000000000");
    // To 50 digits: round(√2·10^50) − N38·10^12, an integer because N38·10^12 is one.
    let n50: BigInt = sqrt_decimal(2, 50).replace('.', "").parse().unwrap();
    let n38: BigInt = n38.replace('.', "").parse().unwrap();
    let diff = n50 - n38 * BigInt::from(10).pow(12);
    assert!(diff < BigInt::from(0));
    let magnitude = format!("{:0>50}", (-diff).to_string());
    let v = report(&expr, 50);
    assert_eq!(v["decimal"], format!("-0.{magnitude}"));
    assert!(magnitude.starts_with(&"0".repeat(39)), "{magnitude}");
}

#[test]
fn rationals_round_half_to_even() {
    for (expr, digits, want) in [
        ("1/8", 2, "0.12"),
        ("3/8", 2, "0.38"),
        ("-1/8", 2, "-0.12"),
        ("5/2", 0, "2"),
        ("7/2", 0, "4"),
        ("-1/3", 5, "-0.33333"),
        ("2/3", 1, "0.7"),
        ("-1/1000", 2, "0.00"),
        ("12345678901234567890/10", 1, "1234567890123456789.0"),
    ] {
        let v = report(expr, digits);
        assert_eq!(v["decimal"], want, "{expr} to {digits}");
    }
}

#[test]
fn human_output_names_the_sign() {
    let (code, out, err) = vigil(&["exact", "sqrt(8) - 2*sqrt(2)", "--digits", "4"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out, "sign: 0 (exactly zero)\ndecimal: 0.0000\n");
    let (code, out, _) = vigil(&["exact", "-sqrt(2)", "--digits", "3"]);
    assert_eq!(code, 0);
    assert_eq!(out, "sign: -1\ndecimal: -1.414\n");
}

#[test]
fn bad_expressions_are_exit_status_2_with_a_message() {
    for (expr, needle) in [
        ("1 +", "expected a number"),
        ("(1 + 2", "expected ')'"),
        ("2^3", "unexpected '^'"),
        ("cbrt(8)", "unknown name 'cbrt'"),
        ("", "empty expression"),
        ("1/0", "division by zero"),
        ("1/(sqrt(2)*sqrt(2) - 2)", "division by zero"),
        ("1/(sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2))", "division by zero"),
        ("sqrt(-1)", "square root of a negative number"),
        ("sqrt(sqrt(2) - 1.5)", "square root of a negative number"),
    ] {
        let (code, out, err) = vigil(&["exact", expr]);
        assert_eq!(code, 2, "{expr}: {out}");
        assert!(err.contains(needle), "{expr}: {err}");
        assert!(err.contains("expression, byte"), "{expr}: {err}");
        let (code, out, _) = vigil(&["exact", expr, "--json"]);
        assert_eq!(code, 2);
        let v: Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["error"]["kind"], "parse", "{expr}");
        assert_eq!(v["error"]["exit"], 2);
    }
}

#[test]
fn limits_are_exit_status_3() {
    let (code, _, err) = vigil(&["exact", "1", "--digits", "10001"]);
    assert_eq!(code, 3);
    assert!(err.contains("--digits is 10001"), "{err}");
    // √(c² + 2 + 2c√2) − c − √2 = 0 with c = 10^30 needs a few hundred bits to certify.
    let c = "1000000000000000000000000000000";
    let hard = format!("sqrt({c}*{c} + 2 + 2*{c}*sqrt(2)) - {c} - sqrt(2)");
    let (code, _, err) = vigil(&["exact", &hard, "--max-bits", "64"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("raise it with --max-bits"), "{err}");
    let v = report(&hard, 5);
    assert_eq!(v["zero"], true);
    let deep = format!("{}1{}", "(".repeat(300), ")".repeat(300));
    let (code, _, err) = vigil(&["exact", &deep]);
    assert_eq!(code, 3);
    assert!(err.contains("nesting depth"), "{err}");
}

#[test]
fn stats_report_how_signs_were_settled() {
    let (code, _, err) = vigil(&["--stats", "exact", "sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)"]);
    assert_eq!(code, 0, "{err}");
    let line = err.lines().last().unwrap();
    let v: Value = serde_json::from_str(line).unwrap();
    assert!(
        v["stats"]["real"]["separation_bound"].as_u64().unwrap() >= 1,
        "{v}"
    );
    // A rational expression needs no Real decision beyond its leaves.
    let (_, _, err) = vigil(&["--stats", "exact", "1/3 - 1/3"]);
    let v: Value = serde_json::from_str(err.lines().last().unwrap()).unwrap();
    assert_eq!(v["stats"]["real"]["separation_bound"], 0);
    assert_eq!(v["stats"]["real"]["refinement"], 0);
    // Classification of the example makes SqrtSum decisions, every one counted by method.
    let (code, _, err) = vigil(&["--stats", "classify"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(err.lines().last().unwrap()).unwrap();
    for rung in ["sqrt_sum", "one_root", "real"] {
        for how in [
            "filter",
            "refinement",
            "symbolic_zero",
            "separation_bound",
            "algebraic",
        ] {
            assert!(v["stats"][rung][how].is_u64(), "{rung}.{how}: {v}");
        }
    }
}

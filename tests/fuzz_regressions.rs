//! Inputs found by the fuzzers (`fuzz/`), frozen: each runs through the same entry point as
//! its target and must not panic.

use std::path::Path;
use vigil::io::Format;

fn run(target: &str, f: impl Fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/regressions")
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return 0;
    };
    let mut count = 0;
    for e in entries {
        let p = e.expect("entry").path();
        let data = std::fs::read(&p).expect("read");
        f(&data);
        count += 1;
    }
    count
}

#[test]
fn frozen_fuzz_inputs_do_not_panic() {
    let mut total = 0;
    total += run("read_scene", |d| {
        vigil::testing::fuzzing::pipeline(d, Format::Scene)
    });
    total += run("read_geojson", |d| {
        vigil::testing::fuzzing::pipeline(d, Format::Geojson)
    });
    total += run("read_wkt", |d| {
        vigil::testing::fuzzing::pipeline(d, Format::Wkt)
    });
    total += run("read_pol", |d| {
        vigil::testing::fuzzing::pipeline(d, Format::Pol)
    });
    total += run("validate_triangulate", |d| {
        if let Some((&k, rest)) = d.split_first() {
            let f = [Format::Scene, Format::Geojson, Format::Wkt, Format::Pol][k as usize % 4];
            vigil::testing::fuzzing::pipeline(rest, f);
        }
    });
    total += run("ring_ints", vigil::testing::fuzzing::ring_ints);
    total += run("curves", vigil::testing::fuzzing::curves);
    total += run("exact_syntax", vigil::testing::fuzzing::exact_syntax);
    total += run("arcs", vigil::testing::fuzzing::arcs);
    total += run("law", vigil::testing::fuzzing::law);
    total += run("certify", vigil::testing::fuzzing::certify);
    total += run("certify_k", vigil::testing::fuzzing::certify_k);
    total += run("rmax_simulate", vigil::testing::fuzzing::rmax_and_simulate);
    assert!(total >= 3, "the frozen inputs are there ({total})");
}

/// Hand-made inputs for the syntax target: each must print in a form that reads back to the
/// same value (negative operands, nested quotients and roots are where parentheses matter).
#[test]
fn printed_expressions_read_back_to_their_value() {
    for expr in [
        "-(-1)",
        "1 - -1",
        "2/(3/4)",
        "1/2*3",
        "1/(2*3)",
        "-sqrt(2)*-sqrt(3)",
        "sqrt(2) - (1 - sqrt(3))",
        "sqrt(2) - (-sqrt(3))",
        "--1/--2",
        "1/(2 - 1/2)",
        "(sqrt(2) - 1)/(sqrt(3) - 1)/(sqrt(5) - 2)",
        "-(sqrt(2) + 1)*-(sqrt(3) - 1)",
        "sqrt(-(1 - sqrt(2)))",
        "0.5 - 1/2 + sqrt(0.25)",
        "1 - (2 - (3 - (4 - sqrt(5))))",
        "sqrt(2)*(1/3)/(-1/7)",
    ] {
        let x = vigil::exact::syntax::parse_real(expr).expect(expr);
        let printed = x.to_string();
        let y = vigil::exact::syntax::parse_real(&printed).expect(&printed);
        assert!(x == y, "{expr} printed as {printed}");
        for d in [0u8, 7, 33] {
            let mut data = vec![d];
            data.extend_from_slice(expr.as_bytes());
            vigil::testing::fuzzing::exact_syntax(&data);
        }
    }
}

/// The law target on the example scenes (every format byte, both metrics, a few ratios).
#[test]
fn law_entry_point_on_the_examples() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut ran = 0;
    for e in std::fs::read_dir(dir).expect("examples") {
        let p = e.expect("entry").path();
        if p.extension().is_some_and(|x| x == "json") {
            let text = std::fs::read(&p).expect("read");
            for head in [
                [0u8, 1, 2, 0, 3, 4],
                [0, 15, 0, 1, 6, 1],
                [0, 0, 7, 0, 0, 0],
            ] {
                let mut data = head.to_vec();
                data.extend_from_slice(&text);
                vigil::testing::fuzzing::law(&data);
                ran += 1;
            }
        }
    }
    assert!(ran >= 15);
}

/// The certify target on the example scenes (both metrics, both type-2 options, ratios on both
/// sides of the examples' thresholds).
#[test]
fn certify_entry_point_on_the_examples() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut ran = 0;
    for e in std::fs::read_dir(dir).expect("examples") {
        let p = e.expect("entry").path();
        if p.extension().is_some_and(|x| x == "json") {
            let text = std::fs::read(&p).expect("read");
            for head in [[0u8, 0, 3, 0, 0], [0, 0, 1, 1, 3], [0, 1, 0, 0, 3]] {
                let mut data = head.to_vec();
                data.extend_from_slice(&text);
                vigil::testing::fuzzing::certify(&data);
                ran += 1;
            }
        }
    }
    assert!(ran >= 15);
}

/// The k-intruder target on the example scenes and the hub fixture (several ratios, k = 2, 3).
#[test]
fn certify_k_entry_point_on_the_examples() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<_> = std::fs::read_dir(root.join("examples"))
        .expect("examples")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.push(root.join("tests/fixtures/intruders/hub.json"));
    let mut ran = 0;
    for p in files {
        let text = std::fs::read(&p).expect("read");
        for head in [[0u8, 0, 7, 0], [0, 0, 3, 1], [0, 1, 0, 0], [0, 4, 1, 1]] {
            let mut data = head.to_vec();
            data.extend_from_slice(&text);
            vigil::testing::fuzzing::certify_k(&data);
            ran += 1;
        }
    }
    assert!(ran >= 24);
}

/// Run a target on every example scene, once per head (the target's leading option bytes).
fn on_examples(heads: &[[u8; 4]], target: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut ran = 0;
    for e in std::fs::read_dir(dir).expect("examples") {
        let p = e.expect("entry").path();
        if p.extension().is_some_and(|x| x == "json") {
            let text = std::fs::read(&p).expect("read");
            for head in heads {
                let mut data = head.to_vec();
                data.extend_from_slice(&text);
                target(&data);
                ran += 1;
            }
        }
    }
    ran
}

/// The rmax/simulate target on the example scenes (both metrics; the witness path or a
/// geodesic between two triangles).
#[test]
fn rmax_simulate_entry_point_on_the_examples() {
    let ran = on_examples(
        &[[0, 0, 3, 0], [0, 1, 7, 5]],
        vigil::testing::fuzzing::rmax_and_simulate,
    );
    assert!(ran >= 10);
}

/// The plan target on the example scenes small enough for it (at most 16 vertices), at two
/// ratios.
#[test]
fn plan_entry_point_on_the_examples() {
    let ran = on_examples(&[[0, 0, 0, 0], [0, 7, 0, 0]], vigil::testing::fuzzing::plan);
    assert!(ran >= 10);
}

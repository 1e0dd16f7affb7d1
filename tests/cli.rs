//! The command line end to end: outputs, formats, conversion round trips.

mod common;

use common::vigil;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn ok_json(args: &[&str]) -> Value {
    let (code, out, err) = vigil(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}: {out}"))
}

fn tmp(name: &str, content: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vigil-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, content).unwrap();
    p
}

fn corpus(p: &str) -> String {
    common::data(p).to_string_lossy().into_owned()
}

#[test]
fn builtin_example_runs() {
    // The built-in example is examples/builtin.json: 20 vertices, its own 4 guards.
    let (code, out, err) = vigil(&["triangulate"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("20 vertices"), "{out}");
    let v = ok_json(&["triangulate", "--json"]);
    assert_eq!(v["n"], 20);
    assert_eq!(v["orientation"], "ccw");
    assert_eq!(v["triangles"].as_array().unwrap().len(), 18);
    assert_eq!(v["diagonals"].as_array().unwrap().len(), 17);
    let v = ok_json(&["validate", "--json"]);
    assert_eq!(v["valid"], true);
    assert_eq!(v["ratio"], "1/4");
    assert_eq!(v["intruder"], serde_json::json!(["12", "2"]));
    // The README's main job: tracked at the scene's 1/4, escapes at 1.
    let (code, out, err) = vigil(&["certify"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("TRACKED"), "{out}");
    let (code, out, _) = vigil(&["certify", "--ratio", "1"]);
    assert_eq!(code, 1, "{out}");
    let v = ok_json(&["classify", "--json"]);
    let mut types: Vec<u64> = v["guards"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g["type"].as_u64().unwrap())
        .collect();
    types.sort_unstable();
    types.dedup();
    assert_eq!(types, vec![0, 1, 2], "guards of types 0, 1 and 2");
}

#[test]
fn triangulate_json_shape_and_orientation() {
    // An office floor plan, listed clockwise in its file.
    let f = corpus("floorplans/office/simple_1000_1.wkt");
    let v = ok_json(&["triangulate", &f, "--json"]);
    let n = v["n"].as_u64().unwrap() as usize;
    assert_eq!(v["orientation"], "cw");
    let tris = v["triangles"].as_array().unwrap();
    assert_eq!(tris.len(), n - 2);
    assert_eq!(v["diagonals"].as_array().unwrap().len(), n - 3);
    // Triangles are counter-clockwise in the plane: check against the library's exact test.
    let raw = vigil::io::read_file(Path::new(&f), None, &Default::default()).unwrap();
    let pts: Vec<[vigil::exact::Rational; 2]> = raw
        .polygon
        .iter()
        .map(|p| [p[0].to_rational(), p[1].to_rational()])
        .collect();
    for t in tris {
        let t: Vec<usize> = t
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap() as usize)
            .collect();
        assert_eq!(
            vigil::exact::predicates::orient2d_rational(&pts[t[0]], &pts[t[1]], &pts[t[2]]),
            vigil::exact::Sign::Positive
        );
    }
}

#[test]
fn convert_round_trips_exactly() {
    for src in [
        "agplib/agp2009a-simplerand/randsimple-100-1.pol",
        "agplib/agp2009a-orthorand/random-100-1.pol",
        "floorplans/office/simple_1000_1.wkt",
        "cgshop2025/cgshop2025_examples_ortho_10_ff68423e.wkt",
    ] {
        let f = corpus(src);
        let out = std::env::temp_dir().join(format!(
            "vigil-cli-{}-{}.json",
            std::process::id(),
            src.replace('/', "_")
        ));
        let (code, _, err) = vigil(&["convert", &f, "-o", out.to_str().unwrap()]);
        assert_eq!(code, 0, "{err}");
        let a = ok_json(&["triangulate", &f, "--json"]);
        let b = ok_json(&["triangulate", out.to_str().unwrap(), "--json"]);
        assert_eq!(a, b, "{src}: same triangles after conversion");
        // The written numbers are the input's exact values.
        let raw_in = vigil::io::read_file(Path::new(&f), None, &Default::default()).unwrap();
        let raw_out = vigil::io::read_file(&out, None, &Default::default()).unwrap();
        assert_eq!(raw_in.polygon.len(), raw_out.polygon.len());
        for (p, q) in raw_in.polygon.iter().zip(&raw_out.polygon) {
            assert_eq!(p[0].to_rational(), q[0].to_rational());
            assert_eq!(p[1].to_rational(), q[1].to_rational());
        }
    }
    // To standard output when -o is absent.
    let (code, out, _) = vigil(&["convert"]);
    assert_eq!(code, 0);
    assert!(out.contains("\"vigil-scene/1\""));
}

#[test]
fn deploy_json_shape() {
    let fp = "examples/floorplan.json";
    let v = ok_json(&["deploy", fp, "--json"]);
    assert_eq!(v["n"], 28);
    assert_eq!(v["bound"], 7);
    assert_eq!(v["source"], "minimum");
    assert!(v["tie_break"]
        .as_str()
        .unwrap()
        .starts_with("fewest guards"));
    let tris = ok_json(&["triangulate", fp, "--json"]);
    assert_eq!(
        v["triangles"], tris["triangles"],
        "every command lists the same triangles"
    );
    let guards = v["guards"].as_array().unwrap();
    assert!(!guards.is_empty() && guards.len() <= 7);
    for g in guards {
        let s = &g["segment"];
        assert!(s[0].as_u64() < s[1].as_u64(), "smaller index first");
        assert!(g["kind"] == "diagonal" || g["kind"] == "edge", "{g}");
    }
    // Given guards are kept as given, in order and orientation.
    let g = ok_json(&["deploy", fp, "--json", "--guards", "1-0,4-9,17-12,25-20"]);
    assert_eq!(g["source"], "given");
    let segments: Vec<&Value> = g["guards"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| &x["segment"])
        .collect();
    assert_eq!(
        serde_json::json!(segments),
        serde_json::json!([[1, 0], [4, 9], [17, 12], [25, 20]])
    );
    // Deterministic across runs.
    assert_eq!(ok_json(&["deploy", fp, "--json"]), v);
}

#[test]
fn formats_and_overrides() {
    let g = tmp(
        "feature.geojson",
        r#"{"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[-1,-1],[1.5,-1],[1.5,2.25],[-1,2.25],[-1,-1]]]}}"#,
    );
    let v = ok_json(&["triangulate", g.to_str().unwrap(), "--json"]);
    assert_eq!(v["n"], 4);
    let fc = tmp(
        "fc.json",
        r#"{"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[0,0],[3,0],[3,3],[0,3]]]}}]}"#,
    );
    assert_eq!(
        ok_json(&["triangulate", fc.to_str().unwrap(), "--json"])["n"],
        4
    );
    let w = tmp(
        "plain.txt",
        "polygon z ((0 0 5, 2 0 5, 2 2 5, 0 2 5, 0 0 5))",
    );
    assert_eq!(
        ok_json(&[
            "triangulate",
            w.to_str().unwrap(),
            "--format",
            "wkt",
            "--json"
        ])["n"],
        4
    );
    // Exact numbers in every syntax, negative coordinates included.
    let s = tmp(
        "exact.json",
        r#"{"format":"vigil-scene/1","polygon":[["-7/3","-0.5"],[2,"-1/2"],["2.000","1e1"],[-2.3333,10]],"ratio":0.75,"intruder":["0","0"]}"#,
    );
    let v = ok_json(&["validate", s.to_str().unwrap(), "--json"]);
    assert_eq!(v["ratio"], "3/4");
    assert_eq!(v["coordinates"], "rational");
}

#[test]
fn given_triangulation_is_used_and_reported_identically() {
    let f = corpus("agplib/agp2009a-orthorand/random-100-1.pol");
    let a = ok_json(&["triangulate", &f, "--json"]);
    let raw = vigil::io::read_file(Path::new(&f), None, &Default::default()).unwrap();
    let mut raw = raw;
    raw.triangulation = Some(
        a["diagonals"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| {
                [
                    d[0].as_u64().unwrap() as usize,
                    d[1].as_u64().unwrap() as usize,
                ]
            })
            .collect(),
    );
    let p = tmp("given.json", &vigil::io::write_scene(&raw));
    let b = ok_json(&["triangulate", p.to_str().unwrap(), "--json"]);
    assert_eq!(a["triangles"], b["triangles"]);
    assert_eq!(b["method"], "given");
    let v = ok_json(&["validate", p.to_str().unwrap(), "--json"]);
    assert_eq!(v["triangulation"]["source"], "given");
}

#[test]
fn every_triangulator_agrees_on_counts() {
    let f = corpus("agplib/agp2009a-rvk/randvon-1000-1.pol");
    let mut counts = Vec::new();
    for (flag, method) in [
        ("spade", "spade-cdt"),
        ("monotone", "monotone"),
        ("cdt", "vigil-cdt"),
        ("auto", "spade-cdt"),
    ] {
        let v = ok_json(&["triangulate", &f, "--json", "--triangulator", flag]);
        assert_eq!(v["method"], method);
        counts.push(v["triangles"].as_array().unwrap().len());
    }
    assert!(
        counts.iter().all(|&c| c == counts[0] && c == 998),
        "{counts:?}"
    );
}

/// Issue 19 §6e: with `--json` anywhere on the command line, a usage error (clap's) is the
/// same JSON error object as every other error, on stdout, exit status 2; without `--json`,
/// clap's own text on stderr.
#[test]
fn usage_errors_with_json_are_json_objects() {
    for (args, names) in [
        (vec!["certify", "--raito", "1/2", "--json"], "--raito"),
        (vec!["certify", "--json", "--raito", "1/2"], "--raito"),
        (vec!["--json", "certify"], "--json"),
        (vec!["render", "--json"], "--json"),
        (
            vec!["triangulate", "--triangulator", "magic", "--json"],
            "magic",
        ),
        (vec!["law", "--ratio", "1/2", "--json"], "--at"),
        (
            vec![
                "simulate", "--path", "p.json", "--replay", "c.json", "--json",
            ],
            "--replay",
        ),
        (vec!["frobnicate", "--json"], "frobnicate"),
        (vec!["plan", "--count", "2", "--json"], "--maximize-rmax"),
    ] {
        let (code, out, err) = vigil(&args);
        assert_eq!(code, 2, "{args:?}: {out}{err}");
        let v: Value =
            serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}: {out:?}"));
        let e = &v["error"];
        assert_eq!(e["kind"], "usage", "{args:?}: {out}");
        assert_eq!(e["exit"], 2, "{args:?}: {out}");
        let m = e["message"].as_str().unwrap();
        assert!(m.contains(names), "{args:?}: {m}");
        assert!(!m.starts_with("error:"), "{m}");
        assert!(err.contains(names), "{args:?}: still on stderr: {err}");
        // Without --json: clap's own text, nothing on stdout.
        let plain: Vec<&str> = args.iter().copied().filter(|a| *a != "--json").collect();
        if plain.as_slice() == ["render"] || plain.as_slice() == ["certify"] {
            continue; // a valid command line once --json is gone
        }
        let (code, out, err) = vigil(&plain);
        assert_eq!(code, 2, "{plain:?}: {err}");
        assert!(out.is_empty(), "{plain:?}: {out}");
        assert!(err.starts_with("error: "), "{plain:?}: {err}");
    }
    // Help and version are answers, not errors.
    let (code, out, _) = vigil(&["certify", "--help", "--json"]);
    assert_eq!(code, 0);
    assert!(out.contains("Usage:"), "{out}");
    // Every command's runtime errors with --json are objects too (report included).
    let (code, out, _) = vigil(&["report", "/nonexistent/scene.json", "--json"]);
    assert_eq!(code, 2);
    let v: Value = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out:?}"));
    assert_eq!(v["error"]["kind"], "io");
    assert_eq!(v["error"]["exit"], 2);
}

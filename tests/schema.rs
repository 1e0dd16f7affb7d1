//! Every command's `--json` output (and every error with `--json`) validates against
//! `schema/vigil-1.schema.json`; `convert` and `plan -o` write scenes that validate against
//! `schema/vigil-scene-1.schema.json`; no document holds `null`; identical input gives
//! byte-identical output (rmax and plan run twice).

mod common;
use common::vigil;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn validator(name: &str) -> jsonschema::Validator {
    let text = std::fs::read_to_string(root().join("schema").join(name)).expect("schema file");
    let schema: Value = serde_json::from_str(&text).expect("schema is JSON");
    jsonschema::validator_for(&schema).expect("a valid JSON Schema")
}

fn no_nulls(v: &Value, at: &str) {
    match v {
        Value::Null => panic!("null at {at}"),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| no_nulls(x, &format!("{at}[{i}]"))),
        Value::Object(o) => o
            .iter()
            .for_each(|(k, x)| no_nulls(x, &format!("{at}.{k}"))),
        _ => {}
    }
}

/// Validate one document (one line) and return it parsed.
fn check(v: &jsonschema::Validator, text: &str, what: &str) -> Value {
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1, "{what}: one line of JSON, got {text:?}");
    let doc: Value =
        serde_json::from_str(lines[0]).unwrap_or_else(|e| panic!("{what}: {e}: {text}"));
    let errors: Vec<String> = v
        .iter_errors(&doc)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect();
    assert!(errors.is_empty(), "{what}: {errors:#?}\n{text}");
    assert_eq!(doc["schema"], "vigil/1", "{what}");
    no_nulls(&doc, what);
    doc
}

fn example(name: &str) -> String {
    root().join("examples").join(name).display().to_string()
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vigil-schema-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn every_command_output_matches_the_schema() {
    let v = validator("vigil-1.schema.json");
    let builtin: Vec<&str> = vec![];
    let fig4 = example("fig4-type2.json");
    let floor = example("floorplan.json");
    let cert = tmp("cert.json");
    let auto = tmp("automaton.json");
    let path = tmp("path.json");
    std::fs::write(&path, r#"{"path": [["12", "2"], ["2", "2"]]}"#).unwrap();
    let html = tmp("report.html");
    let hub = root()
        .join("tests/fixtures/intruders/hub.json")
        .display()
        .to_string();
    let auto2_s = tmp("automaton2.json").display().to_string();
    let cert2 = tmp("cert2.json");
    let (cert_s, auto_s, path_s, html_s) = (
        cert.display().to_string(),
        auto.display().to_string(),
        path.display().to_string(),
        html.display().to_string(),
    );
    let runs: Vec<(Vec<&str>, i32, &str)> = vec![
        (vec!["validate"], 0, "validate"),
        (vec!["validate", &floor], 0, "validate"),
        (vec!["triangulate"], 0, "triangulate"),
        (
            vec!["triangulate", &floor, "--triangulator", "monotone"],
            0,
            "triangulate",
        ),
        (vec!["deploy"], 0, "deploy"),
        (vec!["deploy", &floor], 0, "deploy"),
        (vec!["classify"], 0, "classify"),
        (vec!["classify", &fig4], 0, "classify"),
        (vec!["curves", "--ratio", "1/4"], 0, "curves"),
        (vec!["curves", &fig4, "--ratio", "1/2"], 0, "curves"),
        (
            vec![
                "curves",
                "--ratio",
                "1/4",
                "--metric",
                "euclidean",
                "--type2",
                "triangle",
            ],
            0,
            "curves",
        ),
        (vec!["law", "--at", "12,2"], 0, "law"),
        (vec!["law", "--at", "1/3,1/2", "--ratio", "1"], 0, "law"),
        (vec!["certify"], 0, "certify"),
        (
            vec!["certify", "--ratio", "1", "--automaton", &auto_s],
            1,
            "certify",
        ),
        (vec!["certify", &floor, "--ratio", "1/8"], 1, "certify"),
        (vec!["rmax", "--width", "1/100"], 0, "rmax"),
        (vec!["rmax", "--width", "1/100", "--timings"], 0, "rmax"),
        (vec!["rmax", &floor, "--width", "1/100"], 0, "rmax"),
        (
            vec!["simulate", "--path", &path_s, "--line-of-sight"],
            0,
            "simulate",
        ),
        (
            vec!["simulate", "--adversary", "random:3:4", "--ratio", "1"],
            0,
            "simulate",
        ),
        (
            vec!["report", "-o", &html_s, "--no-rmax", "--frames", "4"],
            0,
            "report",
        ),
        (
            vec![
                "report", "-o", &html_s, "--ratio", "1", "--width", "1/10", "--frames", "4",
            ],
            0,
            "report",
        ),
        (vec!["plan", "--ratio", "1/4"], 0, "plan"),
        (
            vec![
                "plan",
                "--maximize-rmax",
                "--width",
                "1/10",
                "--budget",
                "3",
            ],
            0,
            "plan",
        ),
        // Several intruders (issue 21).
        (
            vec!["certify", &hub, "--ratio", "1/2", "--intruders", "2"],
            1,
            "certify",
        ),
        (
            vec!["certify", &hub, "--intruders", "2", "--automaton", &auto2_s],
            0,
            "certify",
        ),
        (
            vec!["rmax", &hub, "--intruders", "2", "--width", "1/100"],
            0,
            "rmax",
        ),
        (vec!["rmax", &hub, "--intruders", "3"], 0, "rmax"),
        (
            vec![
                "simulate",
                &hub,
                "--adversary",
                "random:1:3",
                "--adversary",
                "shortest:3,7",
            ],
            0,
            "simulate",
        ),
        (
            vec!["plan", "--ratio", "1/8", "--intruders", "2"],
            0,
            "plan",
        ),
        (
            vec![
                "report",
                &hub,
                "-o",
                &html_s,
                "--intruders",
                "2",
                "--no-rmax",
                "--frames",
                "4",
            ],
            0,
            "report",
        ),
        (vec!["exact", "sqrt(2) - 1"], 0, "exact"),
        (
            vec!["exact", "sqrt(8) - 2*sqrt(2)", "--digits", "3"],
            0,
            "exact",
        ),
    ];
    let _ = builtin;
    for (args, code, command) in &runs {
        let mut a = args.clone();
        a.push("--json");
        let (status, out, err) = vigil(&a);
        assert_eq!(status, *code, "{a:?}: {err}");
        let doc = check(&v, &out, &format!("{a:?}"));
        assert_eq!(doc["command"], *command, "{a:?}");
        if a.contains(&"--ratio") && a.contains(&"1") && *command == "certify" {
            std::fs::write(&cert, &out).unwrap();
        }
        if a.contains(&"1/2") && a.contains(&"--intruders") && *command == "certify" {
            std::fs::write(&cert2, &out).unwrap();
        }
    }
    // The automaton file and the replay of the saved counterexample.
    let automaton = std::fs::read_to_string(&auto).unwrap();
    assert_eq!(check(&v, &automaton, "automaton")["command"], "automaton");
    let (status, out, err) = vigil(&["simulate", "--ratio", "1", "--replay", &cert_s, "--json"]);
    assert_eq!(status, 0, "{err}");
    let doc = check(&v, &out, "simulate --replay");
    assert_eq!(doc["replay"]["reproduced"], true, "{out}");
    // The two-intruder automaton and replay.
    let automaton = std::fs::read_to_string(&auto2_s).unwrap();
    let doc = check(&v, &automaton, "automaton --intruders 2");
    assert_eq!(doc["intruders"], 2);
    assert!(doc["modes"][0]["pulls"].is_array() && doc["modes"][0]["holds"].is_array());
    let cert2_s = cert2.display().to_string();
    let (status, out, err) = vigil(&[
        "simulate", &hub, "--ratio", "1/2", "--replay", &cert2_s, "--json",
    ]);
    assert_eq!(status, 0, "{err}");
    let doc = check(&v, &out, "simulate --replay (two intruders)");
    assert_eq!(doc["replay"]["reproduced"], true, "{out}");
    // Errors: a missing file, a bad polygon, a usage error, a limit, a missing ratio.
    let bad = tmp("bad.json");
    std::fs::write(
        &bad,
        r#"{"format": "vigil-scene/1", "polygon": [["0","0"],["2","2"],["2","0"],["0","2"]]}"#,
    )
    .unwrap();
    let bad_s = bad.display().to_string();
    let noratio = tmp("noratio.json");
    std::fs::write(
        &noratio,
        r#"{"format": "vigil-scene/1", "polygon": [["0","0"],["4","0"],["4","4"],["0","4"]]}"#,
    )
    .unwrap();
    let noratio_s = noratio.display().to_string();
    for (args, code, kind) in [
        (vec!["validate", "/nonexistent/scene.json"], 2, "io"),
        (vec!["certify", &bad_s], 2, "polygon"),
        (vec!["certify", "--no-such-flag"], 2, "usage"),
        (vec!["validate", "--max-vertices", "5"], 3, "limit"),
        (vec!["certify", &noratio_s], 2, "parse"),
        (vec!["exact", "1/0"], 2, "parse"),
    ] {
        let mut a = args.clone();
        a.push("--json");
        let (status, out, _) = vigil(&a);
        assert_eq!(status, code, "{a:?}");
        let doc = check(&v, &out, &format!("{a:?}"));
        assert_eq!(doc["error"]["kind"], kind, "{a:?}: {out}");
        assert_eq!(doc["error"]["exit"], code, "{a:?}");
    }
    // The polygon error names the file it is in.
    let (_, out, _) = vigil(&["certify", &bad_s, "--json"]);
    assert!(out.contains("bad.json"), "{out}");
}

#[test]
fn written_scenes_match_the_scene_schema_and_round_trip() {
    let v = validator("vigil-scene-1.schema.json");
    let floor = example("floorplan.json");
    let (status, out, err) = vigil(&["convert", &floor]);
    assert_eq!(status, 0, "{err}");
    let doc: Value = serde_json::from_str(&out).unwrap();
    assert!(v.is_valid(&doc), "{out}");
    // One start per intruder (issue 21), exclusive with the shared start.
    let mut k = doc.clone();
    k.as_object_mut().unwrap().remove("intruder");
    k["intruders"] = serde_json::json!([["12", "2"], ["2", "2"]]);
    assert!(v.is_valid(&k), "{k}");
    k["intruder"] = serde_json::json!(["12", "2"]);
    assert!(!v.is_valid(&k), "intruder and intruders together");
    // plan -o writes a scene whose certify answer is the plan's: tracked at the ratio.
    let planned = tmp("planned.json");
    let planned_s = planned.display().to_string();
    let (status, out, err) = vigil(&["plan", "--ratio", "1/4", "-o", &planned_s, "--json"]);
    assert_eq!(status, 0, "{err}");
    let plan: Value = serde_json::from_str(&out).unwrap();
    let scene: Value = serde_json::from_str(&std::fs::read_to_string(&planned).unwrap()).unwrap();
    assert!(v.is_valid(&scene), "{scene}");
    assert_eq!(scene["guards"], plan["guards"]);
    assert_eq!(scene["ratio"], "1/4");
    let (status, out, err) = vigil(&["certify", &planned_s, "--json"]);
    assert_eq!(status, 0, "{err}");
    let cert: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(cert["verdict"], "tracked");
    assert_eq!(cert["guards"], plan["guards"]);
}

#[test]
fn identical_input_gives_identical_output() {
    for args in [
        vec!["rmax", "--width", "1/1000", "--json"],
        vec!["plan", "--ratio", "1/4", "--json"],
        vec![
            "plan",
            "--maximize-rmax",
            "--width",
            "1/10",
            "--budget",
            "3",
            "--json",
        ],
        vec!["certify", "--ratio", "1", "--json"],
    ] {
        let (_, a, _) = vigil(&args);
        let (_, b, _) = vigil(&args);
        assert!(!a.is_empty());
        assert_eq!(a, b, "{args:?} differs between two runs");
        assert!(
            !a.contains("_ms"),
            "{args:?}: wall-clock without --timings: {a}"
        );
    }
}

//! The catalogue of named bad inputs: each must exit with status 2 (3 for limits) and a
//! message that names the problem. Run through the real binary.

mod common;

use common::vigil;
use std::path::PathBuf;

fn scratch(name: &str, ext: &str, content: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vigil-bad-inputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(format!("{name}.{ext}"));
    std::fs::write(&p, content).expect("write temp file");
    p
}

/// (name, extension, file content, extra arguments, exit status, part of the message)
type Case = (
    String,
    &'static str,
    String,
    Vec<&'static str>,
    i32,
    &'static str,
);

const SQUARE_PTS: &str = r#"[["0","0"],["4","0"],["4","4"],["0","4"]]"#;

fn scene(body: &str) -> String {
    format!(r#"{{"format": "vigil-scene/1", {body}}}"#)
}

#[test]
fn catalogue() {
    let l_shape = r#""polygon": [["0","0"],["2","0"],["2","1"],["1","1"],["1","2"],["0","2"]]"#;
    let cases: Vec<Case> = vec![
        ("self_intersection".into(), "wkt", "POLYGON((0 0, 2 0, 0 2, 2 2, 0 0))".into(), vec![], 2, "crosses"),
        ("touching_non_adjacent_edges".into(), "wkt", "POLYGON((0 0, 4 0, 4 4, 2 0, 0 4, 0 0))".into(), vec![], 2, "touches edge 0 (vertices 0-1)"),
        ("vertex_on_far_edge".into(), "wkt", "POLYGON((0 0, 4 0, 4 2, 2 2, 2 4, 0 4, 0 2, 2 2))".into(), vec![], 2, "same point"),
        ("repeated_vertex".into(), "json", scene(r#""polygon": [["0","0"],["2","0"],["2","2"],["0","0"],["-1","1"]]"#), vec![], 2, "vertex 0 and vertex 3 are the same point"),
        ("all_collinear".into(), "wkt", "POLYGON((0 0, 1 1, 2 2, 3 3, 0 0))".into(), vec![], 2, "collinear"),
        ("three_vertices".into(), "wkt", "POLYGON((0 0, 1 0, 0 1, 0 0))".into(), vec![], 2, "has 3 vertices; at least 4 are required"),
        ("spike_overlap".into(), "wkt", "POLYGON((0 0, 4 0, 4 2, 6 2, 2 2, 0 2, 0 0))".into(), vec![], 2, "overlaps"),
        ("nan".into(), "json", scene(r#""polygon": [["0","0"],["1","0"],["NaN","1"],["0","1"]]"#), vec![], 2, "is not a finite number"),
        ("infinity_token".into(), "wkt", "POLYGON((0 0, inf 0, 1 1, 0 1, 0 0))".into(), vec![], 2, "is not a finite number"),
        ("json_null".into(), "json", scene(r#""polygon": [[0,0],[1,0],[null,1],[0,1]]"#), vec![], 2, "found null"),
        ("exponent_1e99999".into(), "json", scene(r#""polygon": [[0,0],[1e99999,0],[1,1],[0,1]]"#), vec![], 2, "out of range"),
        ("unparsable_token".into(), "pol", "4 0/1 0/1 1/1 0/1 1/1 abc 0/1 1/1".into(), vec![], 2, "line 1, column 23: 'abc' is not a number"),
        ("zero_denominator".into(), "pol", "4 0/1 0/1 1/0 0/1 1/1 1/1 0/1 1/1".into(), vec![], 2, "zero denominator"),
        ("truncated_json".into(), "json", r#"{"format": "vigil-scene/1", "polygon": [["0","0"],["1""#.into(), vec![], 2, "invalid JSON"),
        ("truncated_wkt".into(), "wkt", "POLYGON((0 0, 1 0, 1 1".into(), vec![], 2, "truncated"),
        ("pol_wrong_count".into(), "pol", "5 0/1 0/1 1/1 0/1 1/1 1/1 0/1 1/1".into(), vec![], 2, "truncated: the header says 5 vertices (10 coordinates), but the file holds only 8 more tokens"),
        ("pol_bad_count".into(), "pol", "four 0/1 0/1".into(), vec![], 2, "expected the vertex count"),
        ("pol_trailing_garbage".into(), "pol", "4 0 0 1 0 1 1 0 1 0 junk".into(), vec![], 2, "unexpected 'junk'"),
        ("empty_file".into(), "pol", "".into(), vec![], 2, "the file is empty"),
        ("empty_json".into(), "json", "  \n".into(), vec![], 2, "the file is empty"),
        ("hole_pol".into(), "pol", "4 0 0 4 0 4 4 0 4 1 4 1 1 1 2 2 2 2 1".into(), vec![], 2, "the polygon has 1 hole; vigil handles simply connected polygons only"),
        ("hole_wkt".into(), "wkt", "POLYGON((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 2 1, 2 2, 1 1))".into(), vec![], 2, "has 1 hole"),
        ("hole_geojson".into(), "geojson", r#"{"type":"Polygon","coordinates":[[[0,0],[4,0],[4,4],[0,4],[0,0]],[[1,1],[2,1],[2,2],[1,1]]]}"#.into(), vec![], 2, "has 1 hole"),
        ("multipolygon".into(), "wkt", "MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)))".into(), vec![], 2, "expected POLYGON"),
        ("geojson_point".into(), "geojson", r#"{"type":"Point","coordinates":[0,0]}"#.into(), vec![], 2, "\"Point\" is not supported"),
        ("unknown_key".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "gaurds": []"#)), vec![], 2, "unknown key \"gaurds\""),
        ("wrong_format".into(), "json", r#"{"format": "vigil-scene/2", "polygon": []}"#.into(), vec![], 2, "unsupported format"),
        ("not_utf8".into(), "wkt", "POLYGON((0 0, 1 0, \u{FFFD}".into(), vec![], 2, "byte 19: the file is not valid UTF-8 text"),
        ("unknown_extension".into(), "txt", "POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))".into(), vec![], 2, "cannot tell the format"),
        ("ratio_zero".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "ratio": "0""#)), vec![], 2, "ratio must be > 0, got 0"),
        ("ratio_negative".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "ratio": "-1/2""#)), vec![], 2, "ratio must be > 0, got -1/2"),
        ("intruder_outside".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "intruder": ["5", "1/3"]"#)), vec![], 2, "the intruder start (5, 1/3) is outside the polygon"),
        ("guard_not_an_edge".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "triangulation": [[0,2]], "guards": [[1,3]]"#)), vec![], 2, "guard 0 (1-3): is not an edge of the triangulation"),
        ("guard_out_of_range".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "guards": [[0,1],[2,7]]"#)), vec![], 2, "guard 1 (2-7): names a vertex that does not exist"),
        ("guard_duplicate".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "guards": [[0,1],[1,0]]"#)), vec![], 2, "guard 1 (1-0): is the same segment as guard 0"),
        ("guard_degenerate".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "guards": [[2,2]]"#)), vec![], 2, "joins a vertex to itself"),
        ("triangulation_count".into(), "json", scene(&format!(r#"{l_shape}, "triangulation": [[0,3]]"#)), vec![], 2, "has 3 diagonals, the scene gives 1"),
        ("triangulation_crossing".into(), "json", scene(r#""polygon": [["0","0"],["4","0"],["5","2"],["4","4"],["0","4"]], "triangulation": [[0,2],[1,3]]"#), vec![], 2, "cross"),
        ("triangulation_outside".into(), "json", scene(&format!(r#"{l_shape}, "triangulation": [[0,2],[2,4],[0,4]]"#)), vec![], 2, "do not triangulate the polygon"),
        ("triangulation_polygon_edge".into(), "json", scene(&format!(r#"{l_shape}, "triangulation": [[0,1],[0,3],[0,4]]"#)), vec![], 2, "is a polygon edge"),
        ("triangulation_through_vertex".into(), "json", scene(r#""polygon": [["0","0"],["1","0"],["2","0"],["2","2"],["0","2"]], "triangulation": [[0,2],[2,4]]"#), vec![], 2, "zero area"),
        ("index_not_integer".into(), "json", scene(&format!(r#""polygon": {SQUARE_PTS}, "guards": [[0.5,1]]"#)), vec![], 2, "expected a non-negative integer vertex index"),
        ("too_many_vertices".into(), "wkt", "POLYGON((0 0, 1 0, 2 0, 2 1, 0 1, 0 0))".into(), vec!["--max-vertices", "4"], 3, "limit exceeded: the number of vertices is 5"),
        ("pol_huge_header".into(), "pol", "5000000 0 0 1 0".into(), vec![], 3, "the number of vertices is 5000000"),
        ("pol_header_overflow".into(), "pol", "99999999999999999999999 0 0".into(), vec![], 2, "expected the vertex count"),
        ("too_many_digits".into(), "pol", "4 0 0 123456789 0 1 1 0 1".into(), vec!["--max-digits", "8"], 3, "--max-digits"),
        ("denominator_too_big".into(), "pol", "4 0 0 1/3 0 1/5 1/7 0 1/11".into(), vec!["--max-denominator-bits", "8"], 3, "--max-denominator-bits"),
    ];
    // Guard-list syntax and incomplete deployments (deploy command).
    let sq = scratch(
        "square_for_guards",
        "json",
        scene(&format!(
            r#""polygon": {SQUARE_PTS}, "triangulation": [[0,2]]"#
        ))
        .as_bytes(),
    );
    for (args, msg) in [
        (vec!["--guards", "0-1,"], "item 1 is empty"),
        (vec!["--guards", "0:1"], "'0:1' is not a pair"),
        (vec!["--guards", "0-x"], "'x' is not a vertex index"),
        (
            vec!["--guards", "1-3"],
            "is not an edge of the triangulation",
        ),
    ] {
        let mut a = vec!["deploy", sq.to_str().unwrap()];
        a.extend(args.iter());
        let (code, _, err) = vigil(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(msg), "{args:?}: {err}");
    }
    let oct = scratch(
        "octagon_incomplete",
        "json",
        scene(r#""polygon": [["0","0"],["1","1"],["2","4"],["3","9"],["4","16"],["5","25"],["6","36"],["7","49"]], "triangulation": [[0,2],[4,6],[2,7],[3,6],[3,7]], "guards": [[0,1]]"#).as_bytes(),
    );
    let (code, _, err) = vigil(&["deploy", oct.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("incomplete") && err.contains("(4, 5, 6)"),
        "{err}"
    );
    assert!(cases.len() >= 20);
    let mut names = std::collections::HashSet::new();
    for (name, ext, content, extra, code, msg) in &cases {
        assert!(names.insert(name.clone()), "duplicate case name {name}");
        let bytes: Vec<u8> = if name == "not_utf8" {
            b"POLYGON((0 0, 1 0, \xff\xfe".to_vec()
        } else {
            content.as_bytes().to_vec()
        };
        let path = scratch(name, ext, &bytes);
        for cmd in ["validate", "triangulate"] {
            let mut args = vec![cmd, path.to_str().unwrap()];
            args.extend(extra.iter());
            let (got, out, err) = vigil(&args);
            assert_eq!(got, *code, "{name} ({cmd}): exit status; stderr: {err}");
            assert!(
                err.contains(msg),
                "{name} ({cmd}): message should contain {msg:?}, got {err:?}"
            );
            assert!(err.starts_with("error: "), "{name}: {err:?}");
            assert!(out.is_empty(), "{name}: nothing on stdout without --json");
            assert!(!err.contains("panicked"), "{name}: {err}");
        }
        // With --json the error is also an object on stdout.
        let mut args = vec!["validate", path.to_str().unwrap(), "--json"];
        args.extend(extra.iter());
        let (_, out, _) = vigil(&args);
        let v: serde_json::Value =
            serde_json::from_str(&out).unwrap_or_else(|e| panic!("{name}: {e}: {out}"));
        assert_eq!(v["error"]["exit"], *code, "{name}");
    }
}

#[test]
fn missing_file() {
    let (code, _, err) = vigil(&["validate", "/nonexistent/scene.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/scene.json"), "{err}");
}

#[test]
fn bad_usage_is_status_2() {
    let (code, _, _) = vigil(&["triangulate", "--triangulator", "magic"]);
    assert_eq!(code, 2);
}

#[test]
fn spade_refuses_non_double_coordinates() {
    let p = scratch("thirds", "pol", b"4 0/1 0/1 1/3 0/1 1/3 1/3 0/1 1/3");
    // Thirds scale to small integers, so spade is exact after scaling: accepted.
    let (code, _, err) = vigil(&[
        "triangulate",
        p.to_str().unwrap(),
        "--triangulator",
        "spade",
    ]);
    assert_eq!(code, 0, "{err}");
    let p = scratch(
        "wide",
        "pol",
        b"4 0 0 1/3 0 123456789012345678901234567 1 0 1",
    );
    let (code, _, err) = vigil(&[
        "triangulate",
        p.to_str().unwrap(),
        "--triangulator",
        "spade",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("exact doubles"), "{err}");
    let (code, _, err) = vigil(&["triangulate", p.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
}

/// Issue 19 §6a: every command that reads a scene validates all of it (polygon, given
/// triangulation, guards) as `validate` does, with the same exit status and message; `plan`
/// used to ignore the scene's guards and answer "tracked … optimal".
#[test]
fn a_scene_is_validated_whole_by_every_command() {
    let out_html =
        std::env::temp_dir().join(format!("vigil-bad-report-{}.html", std::process::id()));
    let out_html = out_html.to_str().unwrap().to_string();
    for (name, body, msg) in [
        (
            "scene_guard_0_0",
            scene(&format!(r#""polygon": {SQUARE_PTS}, "guards": [[0,0]]"#)),
            "guard 0 (0-0): joins a vertex to itself",
        ),
        (
            "scene_guard_not_diagonal",
            scene(&format!(
                r#""polygon": {SQUARE_PTS}, "triangulation": [[0,2]], "guards": [[1,3]]"#
            )),
            "guard 0 (1-3): is not an edge of the triangulation",
        ),
    ] {
        let path = scratch(name, "json", body.as_bytes());
        let f = path.to_str().unwrap();
        let (code, _, expected) = vigil(&["validate", f]);
        assert_eq!(code, 2, "{name}: validate: {expected}");
        assert!(expected.contains(msg), "{name}: {expected}");
        let commands: Vec<Vec<&str>> = vec![
            vec!["triangulate", f],
            vec!["deploy", f],
            vec!["deploy", f, "--guards", "0-1,2-3"],
            vec!["classify", f],
            vec!["render", f],
            vec!["curves", f, "--ratio", "1/2"],
            vec!["law", f, "--ratio", "1/2", "--at", "1,1"],
            vec!["certify", f],
            vec!["rmax", f],
            vec!["simulate", f, "--adversary", "random:1"],
            vec!["report", f, "-o", &out_html],
            vec!["plan", f],
            vec!["plan", f, "--ratio", "1/4", "--json"],
            vec!["plan", f, "--maximize-rmax"],
            vec!["convert", f],
        ];
        for args in commands {
            let (code, _, err) = vigil(&args);
            assert_eq!(code, 2, "{name}: {args:?}: {err}");
            assert_eq!(
                err, expected,
                "{name}: {args:?}: the same message as validate"
            );
        }
    }
}

/// Issue 19 §6b: a malformed `--adversary` is exit status 2 naming the bad part (it used to
/// fall back to defaults: `random:1:abc` walked 8 steps); too many steps or round trips is
/// the fixed limit (exit 3), no longer silently capped.
#[test]
fn malformed_adversary_arguments_are_refused() {
    for (adv, code, msg) in [
        ("random:1:abc", 2, "--adversary random:1:abc: step count 'abc' is not a positive integer"),
        ("random:1:0", 2, "--adversary random:1:0: step count '0' is not a positive integer"),
        ("random:1:-3", 2, "step count '-3' is not a positive integer"),
        ("random:1:", 2, "--adversary random:1:: step count '' is not a positive integer"),
        ("random:1:2:3", 2, "--adversary random:1:2:3: unexpected ':3' (expected random:SEED[:STEPS])"),
        ("random::5", 2, "--adversary random::5: seed '' is not a non-negative integer"),
        ("random:x", 2, "--adversary random:x: seed 'x' is not a non-negative integer"),
        ("random", 2, "--adversary random: expected random:SEED[:STEPS]"),
        ("random:1:5000", 3, "the step count of --adversary random:1:5000 is 5000, more than the limit 1000"),
        ("oscillate:x", 2, "--adversary oscillate:x: guard 'x' is not a guard index"),
        ("oscillate:0:y", 2, "--adversary oscillate:0:y: round-trip count 'y' is not a positive integer"),
        ("oscillate:0:0", 2, "round-trip count '0' is not a positive integer"),
        ("oscillate:0:1:2", 2, "unexpected ':2' (expected oscillate:GUARD[:K])"),
        ("oscillate:0:2000", 3, "the round-trip count of --adversary oscillate:0:2000 is 2000, more than the limit 1000"),
        ("oscillate:9", 2, "--adversary oscillate:9: no guard 9"),
        ("shortest", 2, "--adversary shortest: expected shortest:X,Y"),
        ("shortest:3", 2, "--adversary shortest:3: '3' is not X,Y"),
        ("shortest:a,2", 2, "--adversary shortest:a,2: X 'a' is not a number"),
        ("shortest:1,2,3", 2, "--adversary shortest:1,2,3: Y '2,3'"),
        ("walk:1", 2, "--adversary walk:1: expected shortest:X,Y"),
    ] {
        let (got, out, err) = vigil(&["simulate", "--ratio", "1/2", "--adversary", adv]);
        assert_eq!(got, code, "{adv}: {out}{err}");
        assert!(err.contains(msg), "{adv}: expected {msg:?}, got {err:?}");
    }
    // `report` checks its adversary before the verdict: at r = 1 the built-in example escapes
    // and the adversary is never walked, but a malformed one is still refused.
    let out = std::env::temp_dir().join(format!("vigil-bad-adv-{}.html", std::process::id()));
    let (code, _, err) = vigil(&[
        "report",
        "--ratio",
        "1",
        "--no-rmax",
        "--adversary",
        "random:1:abc",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("step count 'abc'"), "{err}");
}

/// Issue 19 §6b: a malformed `--path` file names the bad part.
#[test]
fn malformed_path_files_are_refused() {
    for (name, content, msg) in [
        (
            "no_path_key",
            r#"{"points": [["1","1"],["2","2"]]}"#,
            "missing \"path\"",
        ),
        (
            "unknown_key",
            r#"{"path": [["1","1"],["2","2"]], "ratio": "1"}"#,
            "unknown key \"ratio\"",
        ),
        (
            "not_a_list",
            r#"{"path": "1,1"}"#,
            "path: expected a list of [x, y] points",
        ),
        (
            "bad_point",
            r#"{"path": [["1","1"],["2"]]}"#,
            "path[1]: a path point must be [x, y]",
        ),
        (
            "bad_number",
            r#"[["1","1"],["2","abc"]]"#,
            "path[1][1]: 'abc' is not a number",
        ),
        (
            "null_number",
            r#"[["1","1"],[null,"2"]]"#,
            "path[1][0]: a coordinate must be a number",
        ),
        (
            "scalar",
            r#"7"#,
            "expected {\"path\": [[x, y], ...]} or a list of points",
        ),
    ] {
        let p = scratch(&format!("path_{name}"), "json", content.as_bytes());
        let (code, out, err) =
            vigil(&["simulate", "--ratio", "1/2", "--path", p.to_str().unwrap()]);
        assert_eq!(code, 2, "{name}: {out}{err}");
        assert!(
            err.contains("--path") && err.contains(msg),
            "{name}: expected {msg:?}, got {err:?}"
        );
    }
}

/// Issue 19 §6c: a replay file missing a required field, or with a malformed one, is exit
/// status 2 naming the field (a certificate without `time_lost` used to be "not reproduced").
#[test]
fn replay_files_missing_or_malformed_fields_are_refused() {
    let (code, cert, err) = vigil(&["certify", "--ratio", "1", "--json"]);
    assert_eq!(code, 1, "{err}");
    let c: serde_json::Value = serde_json::from_str(&cert).unwrap();
    let good = scratch("replay_good", "json", cert.as_bytes());
    let (code, out, err) = vigil(&[
        "simulate",
        "--ratio",
        "1",
        "--replay",
        good.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("replay: reproduced"), "{out}");
    type Edit = fn(&mut serde_json::Value);
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "no_time_lost",
            |v| {
                v["counterexample"]
                    .as_object_mut()
                    .unwrap()
                    .remove("time_lost");
            },
            "counterexample.time_lost: missing",
        ),
        (
            "no_time_at_point",
            |v| {
                v["counterexample"]
                    .as_object_mut()
                    .unwrap()
                    .remove("time_at_point");
            },
            "counterexample.time_at_point: missing",
        ),
        (
            "time_lost_no_exact",
            |v| {
                v["counterexample"]["time_lost"] = serde_json::json!({"decimal": "7.08"});
            },
            "counterexample.time_lost.exact: missing",
        ),
        (
            "time_lost_not_text",
            |v| {
                v["counterexample"]["time_lost"] = serde_json::json!({"exact": 7});
            },
            "counterexample.time_lost.exact: expected an exact number as a string",
        ),
        (
            "time_lost_bad",
            |v| {
                v["counterexample"]["time_lost"]["exact"] = serde_json::json!("3/22*sqrt(2701");
            },
            "counterexample.time_lost.exact: '3/22*sqrt(2701'",
        ),
        (
            "time_at_point_bad",
            |v| {
                v["counterexample"]["time_at_point"]["exact"] = serde_json::json!("soon");
            },
            "counterexample.time_at_point.exact: 'soon'",
        ),
        (
            "no_path",
            |v| {
                v["counterexample"].as_object_mut().unwrap().remove("path");
            },
            "counterexample.path: missing",
        ),
        (
            "bad_path",
            |v| {
                v["counterexample"]["path"][0] = serde_json::json!(["1"]);
            },
            "counterexample.path[0]: a path point must be [x, y]",
        ),
        (
            "no_counterexample",
            |v| {
                // A tracked verdict's output: no counterexample key at all.
                v.as_object_mut().unwrap().remove("counterexample");
                v["verdict"] = serde_json::json!("tracked");
            },
            "no counterexample to replay",
        ),
        (
            "counterexample_not_object",
            |v| {
                v["counterexample"] = serde_json::json!([1, 2]);
            },
            "counterexample: expected an object",
        ),
    ];
    for (name, edit, msg) in cases {
        let mut v = c.clone();
        edit(&mut v);
        let p = scratch(&format!("replay_{name}"), "json", v.to_string().as_bytes());
        let (code, out, err) =
            vigil(&["simulate", "--ratio", "1", "--replay", p.to_str().unwrap()]);
        assert_eq!(code, 2, "{name}: {out}{err}");
        assert!(
            err.contains("--replay") && err.contains(msg),
            "{name}: expected {msg:?}, got {err:?}"
        );
    }
}

/// Issue 19 §6d: a limit's message gives the true count (WKT and GeoJSON rings used to stop
/// counting at the limit, and counted the closing point, so a ring of exactly the limit was
/// refused), or says "at least" where counting stops early for safety.
#[test]
fn limit_messages_give_the_true_count() {
    // 44 vertices on a parabola (convex), closed as WKT and GeoJSON require.
    let pts: Vec<(i64, i64)> = (0..44).map(|i| (i, i * i)).collect();
    let mut ring: Vec<String> = pts.iter().map(|(x, y)| format!("{x} {y}")).collect();
    ring.push("0 0".into());
    let wkt = scratch(
        "parabola44",
        "wkt",
        format!("POLYGON(({}))", ring.join(", ")).as_bytes(),
    );
    let mut coords: Vec<String> = pts.iter().map(|(x, y)| format!("[{x},{y}]")).collect();
    coords.push("[0,0]".into());
    let geo = scratch(
        "parabola44",
        "geojson",
        format!(
            r#"{{"type":"Polygon","coordinates":[[{}]]}}"#,
            coords.join(",")
        )
        .as_bytes(),
    );
    let scene44 = scratch(
        "parabola44",
        "json",
        scene(&format!(
            r#""polygon": [{}]"#,
            pts.iter()
                .map(|(x, y)| format!("[{x},{y}]"))
                .collect::<Vec<_>>()
                .join(",")
        ))
        .as_bytes(),
    );
    let pol = scratch(
        "parabola44",
        "pol",
        format!(
            "44 {}",
            pts.iter()
                .map(|(x, y)| format!("{x} {y}"))
                .collect::<Vec<_>>()
                .join(" ")
        )
        .as_bytes(),
    );
    for f in [&wkt, &geo, &scene44, &pol] {
        let f = f.to_str().unwrap();
        let (code, _, err) = vigil(&["validate", "--max-vertices", "10", f]);
        assert_eq!(code, 3, "{f}: {err}");
        assert!(
            err.contains("the number of vertices is 44, more than the limit 10"),
            "{f}: {err}"
        );
        for limit in ["44", "45"] {
            let (code, out, err) = vigil(&["validate", "--max-vertices", limit, f]);
            assert_eq!(code, 0, "{f} at --max-vertices {limit}: {err}");
            assert!(out.contains("44 vertices"), "{out}");
        }
        let (code, _, err) = vigil(&["validate", "--max-vertices", "43", f]);
        assert_eq!(code, 3, "{f}: {err}");
        assert!(err.contains("is 44, more than the limit 43"), "{f}: {err}");
    }
    // The common denominator stops growing at the limit: 257 has 9 bits, the lcm of all
    // (257 * 3 * 5 = 3855) has 12; the message says "at least 9", not "is 9".
    let p = scratch("denominators", "pol", b"4 0 0 1/257 0 1/3 1/5 0 1/5");
    let (code, _, err) = vigil(&[
        "validate",
        p.to_str().unwrap(),
        "--max-denominator-bits",
        "8",
    ]);
    assert_eq!(code, 3, "{err}");
    assert!(
        err.contains(
            "the common denominator of the coordinates is at least 9, more than the limit 8"
        ),
        "{err}"
    );
    // Digits and bytes are counted in full.
    let p = scratch("digits", "pol", b"4 0 0 12345678901234567890 0 1 1 0 1");
    let (code, _, err) = vigil(&["validate", p.to_str().unwrap(), "--max-digits", "8"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("is 20, more than the limit 8"), "{err}");
    let bytes = std::fs::metadata(&wkt).unwrap().len();
    let (code, _, err) = vigil(&["validate", wkt.to_str().unwrap(), "--max-bytes", "100"]);
    assert_eq!(code, 3, "{err}");
    assert!(
        err.contains(&format!(
            "the input size in bytes is {bytes}, more than the limit 100"
        )),
        "{err}"
    );
}

//! `vigil::law::sim::simulate` and `vigil simulate`: coverage events at exact times, checked
//! against hand derivations, against the law evaluated directly at dense rational points of the
//! path, and against certify's counterexamples (replay).
mod common;
use common::{pipeline, vigil};
use vigil::exact::{Rational, Real, Sign, SqrtSum};
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::geom::Triangulation;
use vigil::law::sim::{simulate, EventKind, Simulation};
use vigil::law::strategy::{Strategy, Type2};
use vigil::pipeline::Pipeline;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

const HEXAGON: &str = r#"{"format": "vigil-scene/1",
 "polygon": [["0","0"],["1","-3"],["5","-3"],["5","0"],["4","3"],["0","3"]],
 "triangulation": [[0,3],[0,4],[1,3]],
 "guards": [[0,3]]}"#;

/// The scene's triangulation and the law at r (geodesic, `--type2 exact`).
fn law<'a>(p: &'a Pipeline, r: &Rational) -> (&'a Triangulation, Strategy) {
    (p.tri(), p.law(r, Metric::Geodesic, Type2::Exact).unwrap())
}

/// Is p uncovered under a direct evaluation of the law (SPEC §5.5)?
fn uncovered(s: &Strategy, tri: &Triangulation, p: &QPoint) -> bool {
    let pl: Vec<_> = (0..s.guards.len())
        .map(|i| s.placement(i, p).unwrap())
        .collect();
    s.uncovered(tri, &s.covered(tri, &pl), p)
}

/// Every stretch's coverage agrees with the law evaluated directly at rational points of the
/// path strictly inside it (dense: `per_leg` points per leg), and every event sits where
/// coverage changes between consecutive stretches.
fn agrees_with_dense_evaluation(s: &Strategy, tri: &Triangulation, sim: &Simulation, per_leg: i64) {
    for (j, w) in sim.path.windows(2).enumerate() {
        for k in 1..per_leg {
            let u = q(k, per_leg);
            let p = [
                &w[0][0] + &u * (&w[1][0] - &w[0][0]),
                &w[0][1] + &u * (&w[1][1] - &w[0][1]),
            ];
            let ur = Real::from_rational(u.clone());
            let Some(st) = sim.legs[j].iter().find(|st| {
                (&st.lo - &ur).sign() == Sign::Negative && (&st.hi - &ur).sign() == Sign::Positive
            }) else {
                continue; // u is a cut: no stretch holds it strictly
            };
            assert_eq!(
                st.covered,
                !uncovered(s, tri, &p),
                "leg {j} at u = {u}: stretch says covered = {}",
                st.covered
            );
        }
    }
}

/// The hexagon at r = 1 (d_M = 5): the rest-side unsafe triangle tri(0,4,5) loses its guard
/// where δ = (15 − (3x − 4y))/5 drops below 5, i.e. on 3x − 4y = −10. The path
/// (1/10, 29/10) → (1, 2) meets it at u = 13/63, after 13/63 · (9/10)√2 = 13√2/70 time units
/// at v_e = 1. While moving, the guard runs at |dδ/ds| = 7/(5√2) = 7√2/10 < 1.
#[test]
fn hexagon_loss_time_by_hand() {
    let p = common::deployed(common::loaded_json(HEXAGON));
    let (tri, s) = law(&p, &q(1, 1));
    let path = vec![[q(1, 10), q(29, 10)], [q(1, 1), q(2, 1)]];
    let sim = simulate(&s, tri, &path).unwrap();
    assert!(sim.covered_at_start);
    assert_eq!(sim.events.len(), 1, "{:?}", sim.events);
    assert_eq!(sim.events[0].kind, EventKind::Lost);
    let expected = SqrtSum::scaled_sqrt(q(13, 70), &q(2, 1)).unwrap();
    assert_eq!(sim.events[0].time.to_sqrt_sum(), Some(expected));
    assert_eq!(
        sim.max_speed[0],
        Some(SqrtSum::scaled_sqrt(q(7, 10), &q(2, 1)).unwrap())
    );
    assert!(sim.speed_ok);
    assert_eq!(
        sim.duration,
        SqrtSum::scaled_sqrt(q(9, 10), &q(2, 1)).unwrap()
    );
    agrees_with_dense_evaluation(&s, tri, &sim, 200);
    // Back out again: lost, then regained at the same line, 13√2/70 before the end.
    let back = vec![path[0].clone(), path[1].clone(), path[0].clone()];
    let sim = simulate(&s, tri, &back).unwrap();
    let kinds: Vec<EventKind> = sim.events.iter().map(|e| e.kind).collect();
    assert_eq!(kinds, [EventKind::Lost, EventKind::Regained]);
    let regained = SqrtSum::scaled_sqrt(q(9, 10) * q(2, 1) - q(13, 70), &q(2, 1)).unwrap();
    assert_eq!(sim.events[1].time.to_sqrt_sum(), Some(regained));
}

/// Random adversary paths on the built-in example at ratios on both sides of its threshold:
/// stretches agree with dense exact evaluation, speeds stay within v_g.
#[test]
fn random_paths_agree_with_dense_evaluation() {
    let p = pipeline("examples/builtin.json");
    let mut events = 0;
    for (r, seed) in [(q(1, 4), 3u64), (q(1, 1), 11), (q(2, 1), 5)] {
        let (tri, s) = law(&p, &r);
        let mut rng = vigil::testing::gen::Rng(seed);
        let nt = tri.triangles().len();
        let mut way: Vec<QPoint> = Vec::new();
        for _ in 0..5 {
            let tv = tri.triangles()[rng.below(nt)];
            let w: Vec<i64> = (0..3).map(|_| rng.below(50) as i64 + 1).collect();
            let total: i64 = w.iter().sum();
            let c = |k: usize| {
                (0..3)
                    .map(|i| q(w[i], total) * &s.points()[tv[i] as usize][k])
                    .fold(q(0, 1), |a, b| a + b)
            };
            way.push([c(0), c(1)]);
        }
        // Through certify's p* when it escapes, so that uncovered stretches are met too: from
        // any start (`certify` itself: the scene's own intruder start is not wanted here).
        if let Some(ce) = vigil::verify::verdict::certify(&s, tri, None)
            .unwrap()
            .counterexample
        {
            way.insert(2, ce.point);
        }
        let mut path: Vec<QPoint> = vec![way[0].clone()];
        for w in way.windows(2) {
            let leg = vigil::geodesic::path::shortest_path(s.points(), tri, &w[0], &w[1]).unwrap();
            path.extend(leg.into_iter().skip(1));
        }
        let sim = simulate(&s, tri, &path).unwrap();
        assert!(sim.speed_ok, "r = {r}");
        for v in sim.max_speed.iter().flatten() {
            assert_ne!(v.cmp_rational(&q(1, 1)), std::cmp::Ordering::Greater);
        }
        agrees_with_dense_evaluation(&s, tri, &sim, 40);
        // Events alternate and match the coverage flips of consecutive mode spans.
        for w in sim.events.windows(2) {
            assert_ne!(w[0].kind, w[1].kind);
        }
        let flips = sim
            .modes
            .windows(2)
            .filter(|m| m[0].covered != m[1].covered)
            .count();
        assert_eq!(flips, sim.events.len());
        if r == q(1, 4) {
            assert!(
                sim.events.is_empty(),
                "tracked at 1/4, yet {:?}",
                sim.events
            );
        }
        events += sim.events.len();
    }
    assert!(
        events > 0,
        "no random path lost coverage: the dense check tested only one side"
    );
}

/// certify's counterexamples replay: the intruder is first uncovered exactly at the certified
/// `time_lost` (the simulation's own first loss, compared exactly, printed with the same
/// exact text) and ends at p* uncovered exactly at `time_at_point`; forged times are not
/// reproduced.
#[test]
fn counterexamples_replay_at_the_certified_time() {
    let dir = std::env::temp_dir().join(format!("vigil-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hex = dir.join("hexagon.json");
    std::fs::write(&hex, HEXAGON).unwrap();
    let builtin = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/builtin.json");
    for (scene, r) in [
        (hex.to_str().unwrap(), "1"),
        (builtin, "1"),
        (builtin, "3/4"),
    ] {
        let (code, out, err) = vigil(&["certify", scene, "--ratio", r, "--json"]);
        assert_eq!(code, 1, "{scene} at {r}: {err}");
        let cert = dir.join("cert.json");
        std::fs::write(&cert, &out).unwrap();
        let certified = out.clone();
        let (code, out, err) = vigil(&[
            "simulate",
            scene,
            "--ratio",
            r,
            "--replay",
            cert.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["replay"]["reproduced"], true, "{scene} at {r}: {out}");
        assert_eq!(v["replay"]["first_loss_matches"], true);
        assert_eq!(v["replay"]["reaches_point"], true);
        assert_eq!(v["speed_ok"], true);
        let first = &v["replay"]["first_loss"];
        assert!(!first.is_null());
        // The same exact first loss as the certificate, and both certified times echoed.
        let c: serde_json::Value = serde_json::from_str(&certified).unwrap();
        let ce = &c["counterexample"];
        assert_eq!(first["exact"], ce["time_lost"]["exact"], "{scene} at {r}");
        assert_eq!(v["replay"]["time_lost_certified"], ce["time_lost"]["exact"]);
        assert_eq!(
            v["replay"]["time_at_point_certified"],
            ce["time_at_point"]["exact"]
        );
        let exact = |x: &serde_json::Value| {
            vigil::exact::syntax::parse_real(x["exact"].as_str().unwrap()).unwrap()
        };
        assert!(exact(&ce["time_lost"]) < exact(&ce["time_at_point"]));
        // The human output prints the same exact first loss.
        let (_, text, _) = vigil(&[
            "simulate",
            scene,
            "--ratio",
            r,
            "--replay",
            cert.to_str().unwrap(),
        ]);
        let loss = ce["time_lost"]["exact"].as_str().unwrap();
        assert!(
            text.contains("first loss at t = ") && text.contains(loss),
            "{text}"
        );
        assert!(text.contains("replay: reproduced"), "{text}");
        // A certificate claiming the loss at p* (the old |path|/r) is not reproduced; one
        // claiming another arrival time neither.
        for (key, value) in [
            ("time_lost", ce["time_at_point"].clone()),
            ("time_at_point", ce["time_lost"].clone()),
        ] {
            let mut bad = c.clone();
            bad["counterexample"][key] = value;
            let forged = dir.join("forged.json");
            std::fs::write(&forged, bad.to_string()).unwrap();
            let (code, out, err) = vigil(&[
                "simulate",
                scene,
                "--ratio",
                r,
                "--replay",
                forged.to_str().unwrap(),
                "--json",
            ]);
            assert_eq!(code, 0, "{err}");
            let v: serde_json::Value = serde_json::from_str(&out).unwrap();
            assert_eq!(v["replay"]["reproduced"], false, "forged {key}: {out}");
        }
        // Decimal companions (display only) are enough for "no later than".
        let dec = |x: &serde_json::Value| -> f64 {
            match x.get("decimal").and_then(|d| d.as_str()) {
                Some(d) => d.parse().unwrap(),
                None => vigil::exact::rational::to_f64_approx(
                    &vigil::exact::rational::parse_rational(x.as_str().unwrap()).unwrap(),
                ),
            }
        };
        assert!(dec(first) <= dec(&v["duration"]) + 1e-12);
    }
}

/// Bad paths are input errors naming the problem; adversaries produce paths inside P.
#[test]
fn simulate_command_line() {
    let dir = std::env::temp_dir().join(format!("vigil-sim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hex = dir.join("hexagon.json");
    std::fs::write(&hex, HEXAGON).unwrap();
    let h = hex.to_str().unwrap();
    let outside = dir.join("outside.json");
    std::fs::write(&outside, r#"{"path": [["1","1"], ["9","9"]]}"#).unwrap();
    let (code, _, err) = vigil(&[
        "simulate",
        h,
        "--ratio",
        "1",
        "--path",
        outside.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("point 1"), "{err}");
    // A repeated point (a zero-length leg) is fine; a point outside is named.
    let leaves = dir.join("leaves.json");
    std::fs::write(&leaves, r#"[["1/2","1/2"], ["1/2","1/2"], [6, 0]]"#).unwrap();
    let (code, _, err) = vigil(&[
        "simulate",
        h,
        "--ratio",
        "1",
        "--path",
        leaves.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("point 2"), "{err}");
    // The built-in floor plan is not convex: a chord across a wall leaves P.
    let wall = dir.join("wall.json");
    std::fs::write(&wall, r#"[["2","2"], ["2","8"]]"#).unwrap();
    let (code, _, err) = vigil(&["simulate", "--ratio", "1", "--path", wall.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("segment 0"), "{err}");
    for adv in ["shortest:21,8", "random:4:5", "oscillate:0:2"] {
        let (code, out, err) = vigil(&["simulate", "--ratio", "1/2", "--adversary", adv, "--json"]);
        assert_eq!(code, 0, "{adv}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["speed_ok"], true, "{adv}");
        assert!(v["path"].as_array().unwrap().len() >= 2, "{adv}");
        // Determinism.
        let (_, again, _) = vigil(&["simulate", "--ratio", "1/2", "--adversary", adv, "--json"]);
        assert_eq!(out, again);
    }
    // Line of sight beside coverage: the hexagon is convex, so its guard sees the intruder
    // even where the intruder is uncovered.
    let p1 = dir.join("p1.json");
    std::fs::write(&p1, r#"{"path": [["1/10","29/10"],["1","2"]]}"#).unwrap();
    let (code, out, err) = vigil(&[
        "simulate",
        h,
        "--ratio",
        "1",
        "--path",
        p1.to_str().unwrap(),
        "--line-of-sight",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["line_of_sight"]["uncovered_but_seen"], 1, "{out}");
    assert_eq!(v["line_of_sight"]["covered_but_unseen"], 0, "{out}");
    let (code, _, _) = vigil(&["simulate", "--ratio", "1/2", "--adversary", "nonsense"]);
    assert_eq!(code, 2);
    let (code, _, _) = vigil(&["simulate", "--ratio", "1/2"]);
    assert_eq!(code, 2);
}

/// `sim::visible` (cone tests at touched vertices) against the tests' own segment-in-polygon
/// check (midpoints of the pieces between touched vertices): on random non-convex polygons,
/// listed both ways, between vertices (degenerate touches) and random points of triangles.
#[test]
fn line_of_sight_agrees_with_an_independent_check() {
    use vigil::geom::Polygon;
    use vigil::limits::Limits;
    let mut rng = vigil::testing::gen::Rng(0x51_6e7);
    let (mut seen, mut hidden) = (0, 0);
    for round in 0..12 {
        let mut v = match round % 3 {
            0 => vigil::testing::gen::star(10 + round, 30, &mut rng),
            1 => vigil::testing::gen::comb(3 + round / 3),
            _ => vigil::testing::gen::space_partition(12 + round, 30, &mut rng),
        };
        if round % 2 == 1 {
            v.reverse(); // clockwise input
        }
        let poly = Polygon::new(&vigil::testing::gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = vigil::geom::triangulate::triangulate(
            &poly,
            vigil::geom::triangulate::Triangulator::Auto,
        )
        .unwrap();
        let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let mut cand: Vec<QPoint> = pts.clone();
        for _ in 0..10 {
            let tv = tri.triangles()[rng.below(tri.triangles().len())];
            let w: Vec<i64> = (0..3).map(|_| rng.below(9) as i64 + 1).collect();
            let total: i64 = w.iter().sum();
            let c = |k: usize| {
                (0..3)
                    .map(|i| q(w[i], total) * &pts[tv[i] as usize][k])
                    .fold(q(0, 1), |a, b| a + b)
            };
            cand.push([c(0), c(1)]);
        }
        for _ in 0..60 {
            let a = &cand[rng.below(cand.len())];
            let b = &cand[rng.below(cand.len())];
            let g = [
                SqrtSum::from_rational(a[0].clone()),
                SqrtSum::from_rational(a[1].clone()),
            ];
            let ours = vigil::law::sim::visible(&pts, &g, b);
            assert_eq!(ours, common::visible(&poly, a, b), "{a:?} -> {b:?}");
            if ours {
                seen += 1;
            } else {
                hidden += 1;
            }
        }
    }
    assert!(
        seen > 50 && hidden > 50,
        "both answers exercised: {seen} / {hidden}"
    );
    // An irrational guard position: on the comb's base diagonal at a √2 parameter, agreeing
    // with rational positions just beside it (no vertex is aligned with these pairs).
    let v = vigil::testing::gen::comb(3);
    let poly = Polygon::new(&vigil::testing::gen::int_nums(&v), &Limits::default()).unwrap();
    let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
    let (a, b) = (&pts[0], &pts[1]);
    let s = SqrtSum::sqrt(&q(1, 2)).unwrap(); // 1/√2 ≈ 0.7071
    let g = [
        SqrtSum::from_rational(a[0].clone()) + s.mul_rational(&(&b[0] - &a[0])),
        SqrtSum::from_rational(a[1].clone()) + s.mul_rational(&(&b[1] - &a[1])),
    ];
    for target in &pts {
        let near = |u: Rational| [&a[0] + &u * (&b[0] - &a[0]), &a[1] + &u * (&b[1] - &a[1])];
        let (lo, hi) = (near(q(7071, 10000)), near(q(7072, 10000)));
        let (vl, vh) = (
            common::visible(&poly, &lo, target),
            common::visible(&poly, &hi, target),
        );
        if vl == vh {
            assert_eq!(
                vigil::law::sim::visible(&pts, &g, target),
                vl,
                "to {target:?}"
            );
        }
    }
}

//! The reactive law (SPEC §6) at rational points: hand-derived placements on the paper's
//! figure-3 hexagon (convex, so geodesic = Euclidean and δ is a point–triangle distance computed
//! here independently), the law's invariants on corpus polygons, and `vigil law` end to end.

mod common;

use common::vigil;
use num_bigint::BigInt;
use serde_json::Value;
use std::path::PathBuf;
use vigil::exact::{Rational, Real, Sign, SqrtSum, Value as Exact};
use vigil::geodesic::atom::AtomDistance;
use vigil::geodesic::{point_segment_dist2, Metric};
use vigil::geom::curve::QPoint;
use vigil::guards::classify::classify;
use vigil::law::strategy::{Delta, State, Strategy, Type2};
use vigil::limits::Limits;
use vigil::pipeline::Pipeline;
use vigil::scene::Scene;
use vigil::testing::gen::Rng;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

use common::{data, load, pipeline};

fn strategy(scene: &Scene, r: &Rational, metric: Metric) -> (Strategy, vigil::geom::Triangulation) {
    let p = common::pipeline_of(scene);
    (p.law(r, metric, Type2::Exact).unwrap(), p.loaded.tri)
}

fn in_triangle(p: &QPoint, t: [&QPoint; 3]) -> bool {
    use vigil::exact::predicates::orient2d_rational as o;
    o(t[0], t[1], p) != Sign::Negative
        && o(t[1], t[2], p) != Sign::Negative
        && o(t[2], t[0], p) != Sign::Negative
}

#[test]
fn figure_three_hexagon_by_hand() {
    // Guard 2-5 rests at 2 and is pulled towards 5 by D = P_R at 5 = triangle (3, 4, 5).
    let scene = load("examples/fig3-type1.json");
    let r = q(1, 2);
    let (s, _) = strategy(&scene, &r, Metric::Geodesic);
    let g = &s.guards[0];
    assert_eq!((g.segment, g.rest, g.active), ([2, 5], 2, Some(5)));
    let pts: Vec<QPoint> = (0..6).map(|i| scene.polygon.point(i)).collect();
    let d_tri = [&pts[3], &pts[4], &pts[5]];
    // d_M = r |h| = (1/2)·sqrt(1000² + 1732²).
    let h2 = q(1000 * 1000 + 1732 * 1732, 1);
    assert_eq!(g.d_m, SqrtSum::scaled_sqrt(r.clone(), &h2).unwrap());
    let mut rng = Rng(7);
    let mut states = [0usize; 3];
    for _ in 0..300 {
        let p = [q(rng.range(-1000, 1000), 1), q(rng.range(-866, 866), 1)];
        if scene.polygon.locate(&p) == vigil::exact::predicates::Containment::Outside {
            continue;
        }
        // δ by hand: 0 in the triangle, else the nearest of its three sides (it is convex).
        let delta = if in_triangle(&p, d_tri) {
            SqrtSum::zero()
        } else {
            let d2 = [(3, 4), (4, 5), (5, 3)]
                .iter()
                .map(|&(a, b)| point_segment_dist2(&p, &pts[a], &pts[b]))
                .min()
                .unwrap();
            SqrtSum::sqrt(&d2).unwrap()
        };
        let pl = s.placement(0, &p).unwrap();
        // δ itself is computed below d_M; beyond, the field may only certify δ >= d_M.
        match &pl.delta {
            Some(d) => assert_eq!(d.as_k1(), Some(&delta)),
            None => assert!(delta >= g.d_m, "δ = {delta} < d_M not computed at {p:?}"),
        }
        // a = clamp(1 − δ/d_M, 0, 1), decided by squaring (δ, d_M >= 0).
        let expect_state = if delta.sign() == Sign::Zero {
            State::AtV2
        } else if delta >= g.d_m {
            State::AtV1
        } else {
            State::Moving
        };
        assert_eq!(pl.state, expect_state, "at {p:?}");
        // The position is v_ρ + a (v_α − v_ρ), and a·d_M = d_M − δ while moving.
        let pos = |a: &SqrtSum, k: usize| {
            SqrtSum::from_rational(pts[2][k].clone()) + a.mul_rational(&(&pts[5][k] - &pts[2][k]))
        };
        let a = pl.a.as_k1().expect("no atoms: K1");
        assert_eq!(pl.position, [pos(a, 0).into(), pos(a, 1).into()]);
        match pl.state {
            State::Moving => assert_eq!(a * &g.d_m, &g.d_m - &delta),
            State::AtV1 => assert_eq!(*a, SqrtSum::zero()),
            State::AtV2 => assert_eq!(*a, SqrtSum::one()),
        }
        states[pl.state as usize] += 1;
    }
    assert!(
        states.iter().all(|&k| k > 0),
        "every state occurs: {states:?}"
    );
}

/// δ is 1-Lipschitz along segments inside P (two points of one triangle), so the law moves a
/// guard at most |p − q|/d_M: SPEC §6's speed bound, checked exactly.
#[test]
fn the_law_is_lipschitz_and_active_on_d_on_corpus_polygons() {
    let mut rng = Rng(0x1a3);
    // Scenes whose laws need no type-2 set B_t (not built yet); at least four are found.
    let mut candidates = vec![PathBuf::from("examples/floorplan.json")];
    for k in 1..=20 {
        candidates.push(data(&format!(
            "agplib/agp2009a-orthorand/random-100-{k}.pol"
        )));
        candidates.push(data(&format!(
            "agplib/agp2009a-simplerand/randsimple-60-{k}.pol"
        )));
    }
    let mut tested = 0;
    for rel in &candidates {
        let p = pipeline(rel);
        let (scene, c) = (p.scene(), &p.classification);
        if p.law(&q(1, 3), Metric::Geodesic, Type2::Exact).is_err() {
            continue;
        }
        tested += 1;
        if tested > 4 {
            break;
        }
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            let (s, tri) = (p.law(&q(1, 3), metric, Type2::Exact).unwrap(), p.tri());
            let pts: Vec<QPoint> = (0..scene.polygon.n())
                .map(|i| scene.polygon.point(i))
                .collect();
            let random_in = |t: [u32; 3], rng: &mut Rng| -> QPoint {
                let w = [rng.range(0, 9), rng.range(0, 9), rng.range(1, 9)];
                let sum = w[0] + w[1] + w[2];
                let c = |k: usize| {
                    (0..3).fold(q(0, 1), |acc, j| {
                        acc + &pts[t[j] as usize][k] * q(w[j], sum)
                    })
                };
                [c(0), c(1)]
            };
            for (i, g) in s.guards.iter().enumerate() {
                let Some(alpha) = g.active else { continue };
                // Types 1 and 3 demand exactly P_R at α; type 2 adds B-triangles of its fan.
                let gc = &c.guards[i];
                let j = usize::from(gc.segment[1] == alpha);
                if g.gtype != 2 {
                    assert_eq!(g.demand, gc.p_r[j], "guard {i} type {}", g.gtype);
                } else {
                    let extra: Vec<usize> = g
                        .demand
                        .iter()
                        .copied()
                        .filter(|t| !gc.p_r[j].contains(t))
                        .collect();
                    assert!(extra
                        .iter()
                        .all(|t| gc.regular[j].iter().any(|r| r.triangle == *t)));
                }
                // On D the guard is at its active endpoint.
                for &t in g.demand.iter().take(5) {
                    let p = random_in(tri.triangles()[t], &mut rng);
                    let pl = s.placement(i, &p).unwrap();
                    assert_eq!(pl.a, Exact::one());
                    let want = if alpha == g.segment[0] {
                        State::AtV1
                    } else {
                        State::AtV2
                    };
                    assert_eq!(pl.state, want);
                }
                for _ in 0..40 {
                    let t = tri.triangles()[rng.below(tri.triangles().len())];
                    let (p, r) = (random_in(t, &mut rng), random_in(t, &mut rng));
                    let (a, b) = (s.placement(i, &p).unwrap(), s.placement(i, &r).unwrap());
                    let d2 = (&p[0] - &r[0]) * (&p[0] - &r[0]) + (&p[1] - &r[1]) * (&p[1] - &r[1]);
                    let pr = SqrtSum::sqrt(&d2).unwrap();
                    let pr = Real::from_sqrt_sum(&pr);
                    if let (Some(x), Some(y)) = (&a.delta, &b.delta) {
                        assert!(
                            x.to_real().sub(&y.to_real()).abs() <= pr,
                            "δ jumps between {p:?} and {r:?}"
                        );
                    }
                    // |a(p) − a(r)|·d_M <= |p − r|.
                    let da = a.a.to_real().sub(&b.a.to_real()).abs();
                    assert!(da.mul(&Real::from_sqrt_sum(&g.d_m)) <= pr);
                }
            }
        }
    }
    assert!(tested >= 4, "only {tested} scenes without type-2 demands");
}

fn law_json(args: &[&str]) -> Value {
    let (code, out, err) = vigil(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn law_command_end_to_end() {
    let v = law_json(&[
        "law",
        "examples/fig3-type1.json",
        "--ratio",
        "1/2",
        "--at",
        "-1,1/3",
        "--json",
    ]);
    assert_eq!(v["point"], serde_json::json!(["-1", "1/3"]));
    let g = &v["guards"][0];
    assert_eq!(g["segment"], serde_json::json!([2, 5]));
    assert_eq!(g["state"], "moving");
    // The exact strings read back with `vigil exact` to the printed decimals.
    for k in 0..2 {
        let exact = g["position"][k]["exact"].as_str().unwrap();
        let e = law_json(&["exact", exact, "--digits", "20", "--json"]);
        assert_eq!(e["decimal"], g["position"][k]["decimal"], "{exact}");
    }
    // Covered: a moving guard covers A(i), the two triangles on 2-5 (t1, t2).
    assert_eq!(v["covered"], serde_json::json!([1, 2]));
    assert_eq!(v["uncovered_point"], false);
    // Inside D (triangle 3-4-5): at v2 = 5, whose fan is t1, t2, t3.
    let v = law_json(&[
        "law",
        "examples/fig3-type1.json",
        "--ratio",
        "1/2",
        "--at",
        "-500,-500",
        "--json",
    ]);
    assert_eq!(v["guards"][0]["state"], "at_v2");
    assert_eq!(v["covered"], serde_json::json!([1, 2, 3]));
    // Far from D with a small ratio: at rest, v1 = 2.
    let v = law_json(&[
        "law",
        "examples/fig3-type1.json",
        "--ratio",
        "1/100",
        "--at",
        "900,100",
        "--json",
    ]);
    assert_eq!(v["guards"][0]["state"], "at_v1");
    assert_eq!(
        v["guards"][0]["position"],
        serde_json::json!([
            {"exact": "-500", "decimal": "-500.00000000000000000000"},
            {"exact": "866", "decimal": "866.00000000000000000000"}
        ])
    );
    // The scene's own ratio is used without --ratio.
    let v = law_json(&["law", "examples/fig3-type1.json", "--at", "0,0", "--json"]);
    assert_eq!(v["ratio"], "1/2");
}

#[test]
fn law_command_errors() {
    for (args, code, needle) in [
        (
            vec![
                "law",
                "examples/fig3-type1.json",
                "--ratio",
                "0",
                "--at",
                "0,0",
            ],
            2,
            "ratio must be positive",
        ),
        (
            vec![
                "law",
                "examples/fig3-type1.json",
                "--ratio",
                "1/2",
                "--at",
                "5000,0",
            ],
            2,
            "outside the polygon",
        ),
        (
            vec![
                "law",
                "examples/fig3-type1.json",
                "--ratio",
                "1/2",
                "--at",
                "1;2",
            ],
            2,
            "expected X,Y",
        ),
        (
            vec![
                "law",
                "examples/fig3-type1.json",
                "--ratio",
                "x",
                "--at",
                "1,2",
            ],
            2,
            "--ratio x",
        ),
    ] {
        let (c, _, err) = vigil(&args);
        assert_eq!(c, code, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// The two-sided check on the hexagon: D^ρ = triangle (0,1,2) at the rest endpoint 2, D^α =
/// triangle (3,4,5); the hexagon is convex, so the distance is the Euclidean distance between
/// the triangles, computed here from vertex–edge distances. It is just below |h|/2, so the
/// guard serves its rest demand at r = 49/100 and not at r = 1/2.
#[test]
fn two_sided_guard_serves_its_rest_demand_iff_far_enough() {
    use vigil::geodesic::SetDistance;
    let scene = load("examples/fig3-type1.json");
    let pts: Vec<QPoint> = (0..6).map(|i| scene.polygon.point(i)).collect();
    let (a, b) = ([0usize, 1, 2], [3usize, 4, 5]);
    let mut d2: Option<Rational> = None;
    for (p, other) in a.iter().map(|&p| (p, b)).chain(b.iter().map(|&p| (p, a))) {
        for k in 0..3 {
            let x = point_segment_dist2(&pts[p], &pts[other[k]], &pts[other[(k + 1) % 3]]);
            if d2.as_ref().is_none_or(|d| x < *d) {
                d2 = Some(x);
            }
        }
    }
    let want = SqrtSum::sqrt(&d2.unwrap()).unwrap();
    for metric in [Metric::Geodesic, Metric::Euclidean] {
        for (r, serves) in [(q(1, 2), false), (q(49, 100), true), (q(1, 10), true)] {
            let (s, _) = strategy(&scene, &r, metric);
            let check = s.guards[0].rest_check.checked().expect("two-sided");
            assert_eq!(check.serves, serves, "r = {r}, {metric:?}");
            assert_eq!(check.serves, want >= s.guards[0].d_m);
            if let SetDistance::Apart { distance, from, to } = &check.distance {
                assert_eq!(distance, &want);
                let d2 = (&from[0] - &to[0]) * (&from[0] - &to[0])
                    + (&from[1] - &to[1]) * (&from[1] - &to[1]);
                assert_eq!(SqrtSum::sqrt(&d2).unwrap(), want);
            } else {
                // Only allowed when the field stopped at d_M, i.e. the guard serves.
                assert!(
                    serves && check.distance == SetDistance::AtLeastBound,
                    "{:?}",
                    check.distance
                );
            }
        }
    }
}

/// For each type-2 guard and each regular triangle t at its active endpoint, t joins the
/// demand exactly as B_t says, checked against the co-coverers' own placements at sample
/// points of t: if t is left out, every co-coverer stands at its vertex of t everywhere in t
/// (B_t empty); with `--type2 exact`, t taken means B_t = t, so inside t the co-coverers are
/// away from their vertices of t; with atoms, a sample where all are away lies in an atom and
/// a sample in an atom has every rest-side co-coverer within its d_M (the closure). Returns
/// (left out, taken whole, atoms, refused) and the atom triangles' samples (in B_t, outside).
fn type_two_demands_against_placements(
    p: &Pipeline,
    metric: Metric,
    ratios: &[Rational],
) -> ([usize; 4], [usize; 2]) {
    use vigil::law::strategy::StrategyError;
    let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
    let pts = common::vertices(scene);
    let mut rng = Rng(99);
    let mut seen = [0usize; 4];
    let mut split = [0usize; 2];
    for r in ratios {
        for mode in [Type2::Exact, Type2::Triangle] {
            // `Strategy::new` itself, not `Pipeline::law`: its typed error tells a refused
            // type-2 set apart.
            let s = match Strategy::new(&scene.polygon, tri, c, r, metric, mode) {
                Ok(s) => s,
                Err(StrategyError::Type2Unsupported { .. }) => {
                    assert_eq!(mode, Type2::Exact, "triangle mode refused at r = {r}");
                    seen[3] += 1;
                    continue;
                }
                Err(e) => panic!("{e}"),
            };
            for (i, g) in c.guards.iter().enumerate().filter(|(_, g)| g.gtype == 2) {
                let Some(active) = g.active else { continue };
                let j = usize::from(g.segment[1] == active);
                for rd in &g.regular[j] {
                    let tv = tri.triangles()[rd.triangle];
                    let taken = s.guards[i].demand.contains(&rd.triangle);
                    let atoms = s.guards[i]
                        .atoms
                        .iter()
                        .filter(|a| a.atom.triangle == rd.triangle)
                        .count();
                    assert!(!(taken && atoms > 0), "t both whole and in atoms");
                    if mode == Type2::Triangle {
                        assert_eq!(atoms, 0, "triangle mode builds no atoms");
                    }
                    let mut samples: Vec<QPoint> = (0..24)
                        .map(|_| {
                            let w = [rng.range(1, 9), rng.range(1, 9), rng.range(1, 9)];
                            let sum = w[0] + w[1] + w[2];
                            let co = |k: usize| {
                                (0..3).fold(q(0, 1), |a, m| {
                                    a + &pts[tv[m] as usize][k] * q(w[m], sum)
                                })
                            };
                            [co(0), co(1)]
                        })
                        .collect();
                    // And next to each atom's corners, toward its middle (a small atom is
                    // otherwise easily missed).
                    for a in s.guards[i]
                        .atoms
                        .iter()
                        .filter(|a| a.atom.triangle == rd.triangle)
                    {
                        let cs: Vec<[f64; 2]> = a
                            .atom
                            .vertices()
                            .iter()
                            .map(|c| [c.x().to_f64_approx(), c.y().to_f64_approx()])
                            .collect();
                        let n = cs.len() as f64;
                        let mid = cs
                            .iter()
                            .fold([0.0, 0.0], |m, c| [m[0] + c[0] / n, m[1] + c[1] / n]);
                        for c in &cs {
                            for w in [0.5, 0.05, 1e-4] {
                                let x = Rational::from_float(c[0] + w * (mid[0] - c[0])).unwrap();
                                let y = Rational::from_float(c[1] + w * (mid[1] - c[1])).unwrap();
                                samples.push([x, y]);
                            }
                        }
                    }
                    let mut inside_atoms = 0;
                    for p in &samples {
                        let away = rd.co_coverers.iter().all(|&(l, a)| {
                            let pl = s.placement(l, p).unwrap();
                            let at = if a == 0 { State::AtV1 } else { State::AtV2 };
                            pl.state != at
                        });
                        // Within the closure: every rest-side co-coverer has δ <= d_M.
                        let closed = rd.co_coverers.iter().all(|&(l, a)| {
                            let gl = &s.guards[l];
                            let v = gl.segment[a];
                            if Some(v) == gl.active || gl.active.is_none() {
                                return true;
                            }
                            match gl.delta(p).unwrap() {
                                Delta::Inside => true,
                                Delta::Outside(d) => d <= Exact::from(gl.d_m.clone()),
                                Delta::Far => false,
                            }
                        });
                        let in_atom = s.guards[i].atoms.iter().any(|a| {
                            a.atom.triangle == rd.triangle
                                && a.distance(p) == Some(AtomDistance::Inside)
                        });
                        inside_atoms += usize::from(in_atom);
                        if !taken && atoms == 0 {
                            assert!(!away, "r = {r}: B_t empty but co-coverers away at {p:?}");
                        } else if taken && mode == Type2::Exact {
                            assert!(
                                away,
                                "r = {r}: B_t = t but a co-coverer at its vertex at {p:?}"
                            );
                        } else if atoms > 0 {
                            // B_t = closure of the set where all co-coverers are away.
                            assert!(!away || in_atom, "r = {r}: away but outside B_t at {p:?}");
                            assert!(
                                !in_atom || closed,
                                "r = {r}: in B_t, not in the closure at {p:?}"
                            );
                        }
                    }
                    if atoms > 0 {
                        split[0] += inside_atoms;
                        split[1] += samples.len() - inside_atoms;
                    }
                    seen[if atoms > 0 { 2 } else { usize::from(taken) }] += 1;
                }
            }
        }
    }
    (seen, split)
}

/// Figure 4's type-2 guard (9-3), in both metrics (the 12-gon is convex, so B_t is the same
/// set; the Euclidean atoms come from single triangles instead of P_R pieces).
#[test]
fn type_two_demands_follow_the_co_coverers_laws() {
    let p = pipeline("examples/fig4-type2.json");
    let ratios = [
        q(1, 20),
        q(1, 10),
        q(1, 4),
        q(1, 2),
        q(1, 1),
        q(2, 1),
        q(10, 1),
    ];
    for metric in [Metric::Geodesic, Metric::Euclidean] {
        let (seen, split) = type_two_demands_against_placements(&p, metric, &ratios);
        assert!(
            seen[..3].iter().all(|&k| k > 0),
            "{metric:?}: left out / taken whole / atoms all occur: {seen:?}"
        );
        assert_eq!(seen[3], 0, "{metric:?}: refused");
        assert!(split.iter().all(|&k| k > 0), "B_t a proper part: {split:?}");
    }
}

/// `--metric euclidean --type2 exact` on corpus polygons whose B_t are proper parts (these were
/// refused before Euclidean atoms): built, and every B_t agrees with the co-coverers' laws.
#[test]
fn euclidean_type_two_atoms_on_corpus_polygons() {
    for (f, r) in [
        ("agp2009a-orthorand/random-100-14.pol", q(1, 2)),
        ("agp2009a-orthorand/random-20-18.pol", q(1, 2)),
        ("agp2009a-simplerand/randsimple-40-6.pol", q(1, 2)),
    ] {
        let p = pipeline(data(&format!("agplib/{f}")));
        let (seen, split) = type_two_demands_against_placements(&p, Metric::Euclidean, &[r]);
        assert_eq!(seen[3], 0, "{f}: refused");
        eprintln!("{f}: {seen:?} {split:?}");
        if f.contains("random-100-14") {
            assert!(
                seen[2] > 0 && split.iter().all(|&k| k > 0),
                "{f}: {seen:?} {split:?}"
            );
        }
    }
}

#[test]
fn curves_command_end_to_end() {
    let v = law_json(&[
        "curves",
        "examples/fig3-type1.json",
        "--ratio",
        "1/2",
        "--json",
        "--digits",
        "12",
    ]);
    assert_eq!(v["ratio"], "1/2");
    let g = &v["guards"][0];
    assert_eq!(g["segment"], serde_json::json!([2, 5]));
    assert_eq!(
        (g["rest"].as_u64(), g["active"].as_u64()),
        (Some(2), Some(5))
    );
    assert_eq!(g["demand"], serde_json::json!([3]));
    assert_eq!(g["s_int"], serde_json::json!([[5, 3]]));
    let ext = g["s_ext"].as_array().unwrap();
    assert!(!ext.is_empty());
    // Every exact coordinate reads back with `vigil exact` to its decimal companion.
    for piece in ext {
        let ends: Vec<&Value> = match piece["kind"].as_str().unwrap() {
            "segment" => vec![&piece["from"], &piece["to"]],
            "arc" => {
                assert_eq!(piece["orientation"], "ccw");
                vec![&piece["start"], &piece["end"]]
            }
            other => panic!("{other}"),
        };
        for p in ends {
            for k in 0..2 {
                let e = law_json(&[
                    "exact",
                    p[k]["exact"].as_str().unwrap(),
                    "--digits",
                    "12",
                    "--json",
                ]);
                assert_eq!(e["decimal"], p[k]["decimal"]);
            }
        }
    }
    assert_eq!(g["rest_demand"]["serves"], false);
    // The README's main job: the built-in example at its own ratio.
    let (code, out, err) = vigil(&["curves"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("s_ext"), "{out}");
    // The built-in example, both metrics: a report for every guard.
    for metric in ["geodesic", "euclidean"] {
        let v = law_json(&["curves", "--ratio", "1/3", "--metric", metric, "--json"]);
        assert_eq!(v["metric"], metric);
        assert!(v["guards"].as_array().unwrap().len() >= 2);
    }
    // Figure 4's type-2 guard demands a proper part of triangle (3,4,8): one atom with four
    // corners, cut by guard 4-7's level set; its s_ext is the level set around the atom.
    let v = law_json(&[
        "curves",
        "examples/fig4-type2.json",
        "--ratio",
        "1/2",
        "--json",
    ]);
    let g2 = &v["guards"][1];
    assert_eq!(g2["type"], 2);
    assert_eq!(g2["s_ext_complete"], true);
    assert!(!g2["s_ext"].as_array().unwrap().is_empty());
    assert_eq!(g2["atoms"].as_array().unwrap().len(), 1);
    assert_eq!(g2["atoms"][0]["vertices"].as_array().unwrap().len(), 4);
    assert_eq!(
        g2["atoms"][0]["co_coverers"][0]["segment"],
        serde_json::json!([4, 7])
    );
    assert_eq!(v["guards"][0]["s_ext_complete"], true);
    let (code, svg, _) = vigil(&["render", "examples/fig4-type2.json", "--ratio", "1/2"]);
    assert_eq!(code, 0);
    assert!(svg.contains("id=\"type2_atoms\""), "atoms drawn");
    // Euclidean atoms (single P_R triangles as the convex pieces): built, not refused.
    let (code, out, err) = vigil(&[
        "curves",
        "examples/fig4-type2.json",
        "--ratio",
        "1/2",
        "--metric",
        "euclidean",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let e: Value = serde_json::from_str(&out).unwrap();
    let atoms = e["guards"][1]["atoms"].as_array().expect("atoms");
    assert!(
        !atoms.is_empty()
            && atoms
                .iter()
                .all(|a| a["vertices"].as_array().unwrap().len() >= 3)
    );
    assert_eq!(e["guards"][1]["s_ext_complete"], true);
    let (code, _, _) = vigil(&[
        "curves",
        "examples/fig4-type2.json",
        "--ratio",
        "1/2",
        "--type2",
        "triangle",
    ]);
    assert_eq!(code, 0);
}

#[test]
fn render_with_a_ratio_draws_s_ext_and_critical_regions() {
    let (code, plain, err) = vigil(&["render", "examples/fig3-type1.json"]);
    assert_eq!(code, 0, "{err}");
    let (code, svg, err) = vigil(&["render", "examples/fig3-type1.json", "--ratio", "1/2"]);
    assert_eq!(code, 0, "{err}");
    let count = |doc: &str, group: &str, tag: &str| -> usize {
        let Some(start) = doc.find(&format!("id=\"{group}\"")) else {
            return 0;
        };
        let rest = &doc[start..];
        let end = rest.find("</g>").unwrap_or(rest.len());
        rest[..end].matches(&format!("<{tag}")).count()
    };
    assert_eq!(count(&plain, "s_ext", "polyline"), 0);
    // One s_ext piece per level piece of the law (2 for this guard at r = 1/2).
    let v = law_json(&[
        "curves",
        "examples/fig3-type1.json",
        "--ratio",
        "1/2",
        "--json",
    ]);
    let pieces = v["guards"][0]["s_ext"].as_array().unwrap().len();
    assert_eq!(count(&svg, "s_ext", "polyline"), pieces);
    assert!(count(&svg, "critical_regions", "polygon") >= 1);
}

fn q2(x: i64, y: i64) -> QPoint {
    [q(x, 1), q(y, 1)]
}

/// A room split by a thin wall whose tip w = (50, 80) is a reflex vertex with an interior
/// angle of 360° − 2·atan(1/80) ≈ 358.6°. D is the triangle (0,0), (49,0), (0,100); behind the
/// wall the geodesic bends at w: δ(p) = δ(w) + |p − w| with δ(w) = 4020/√12401, the distance
/// from w to D's diagonal (its foot is visible from w).
#[test]
fn hand_derived_distances_around_a_358_degree_reflex_vertex() {
    use vigil::geodesic::{Distance, DistanceField};
    use vigil::geom::triangulate::from_diagonals;
    use vigil::geom::Polygon;
    let v = vec![
        [0, 0],
        [49, 0],
        [50, 80],
        [51, 0],
        [100, 0],
        [100, 100],
        [0, 100],
    ];
    let poly = Polygon::new(&vigil::testing::gen::int_nums(&v), &Limits::default()).unwrap();
    // The reflex tip: its interior angle exceeds 300° (cos of the wedge outside is > cos 60°).
    assert_eq!(poly.orient(1, 2, 3), Sign::Negative);
    let tri = from_diagonals(&poly, &[[1, 6], [2, 6], [2, 5], [3, 5]]).unwrap();
    let d = tri
        .triangles()
        .iter()
        .position(|t| {
            let mut s = *t;
            s.sort();
            s == [0, 1, 6]
        })
        .unwrap();
    let f = DistanceField::new(&poly, &tri, &[d], Metric::Geodesic).unwrap();
    let dw = SqrtSum::scaled_sqrt(q(4020, 12401), &q(12401, 1)).unwrap(); // 4020/√12401
    assert_eq!(
        f.distance(&q2(50, 80)).unwrap(),
        Distance::Outside(dw.clone())
    );
    for (p, d2) in [
        (q2(60, 10), 100 + 4900),
        (q2(99, 1), 49 * 49 + 79 * 79),
        (q2(51, 0), 1 + 6400),
    ] {
        let want = &dw + &SqrtSum::sqrt(&q(d2, 1)).unwrap();
        assert_eq!(f.distance(&p).unwrap(), Distance::Outside(want), "at {p:?}");
        assert_eq!(
            f.shortest_path(&p).unwrap()[1],
            q2(50, 80),
            "bends at the tip"
        );
    }
    // Left of the wall the source is seen directly: δ = distance to the diagonal (49,0)-(0,100).
    let p = q2(30, 50);
    // |(b − a) × (p − a)| with a = (49, 0), b = (0, 100): |(−49)(50) − (100)(−19)| = 550.
    let cross = ((-49i64) * 50 - 100 * (30 - 49)).abs();
    let want = SqrtSum::scaled_sqrt(q(cross, 12401), &q(12401, 1)).unwrap();
    assert_eq!(f.distance(&p).unwrap(), Distance::Outside(want));
}

/// A two-sided type-1 guard on the edge a-b whose demand sets, the triangles beyond (a, c)
/// and (b, c), touch at the apex c of its triangle: it can never serve both (SPEC §6:
/// r_max = 0), and the check reports the touching point. Distances derived by hand.
#[test]
fn a_two_sided_guard_whose_demand_sets_touch() {
    use vigil::geodesic::SetDistance;
    use vigil::geom::triangulate::from_diagonals;
    use vigil::geom::Polygon;
    let v = vec![[0, 0], [10, 0], [12, 9], [5, 4], [-2, 9]]; // a, b, y, c (reflex), x
    let poly = Polygon::new(&vigil::testing::gen::int_nums(&v), &Limits::default()).unwrap();
    let tri = from_diagonals(&poly, &[[0, 3], [1, 3]]).unwrap();
    let d = vigil::guards::deploy::check_given(&poly, &tri, &[[0, 1]]).unwrap();
    let c = classify(&poly, &tri, &d).unwrap();
    let g = &c.guards[0];
    assert_eq!((g.gtype, g.rest, g.active), (1, 0, Some(1)));
    for r in [q(1, 100), q(1, 2), q(3, 1)] {
        let s = Strategy::new(&poly, &tri, &c, &r, Metric::Geodesic, Type2::Exact).unwrap();
        let check = s.guards[0].rest_check.checked().expect("two-sided");
        assert!(!check.serves, "r = {r}");
        assert_eq!(check.distance, SetDistance::Touching(q2(5, 4)));
        // δ to D^α = triangle (b, y, c): x = (-2, 9) and a = (0, 0) are nearest to c.
        let at = |p: QPoint| s.placement(0, &p).unwrap().delta;
        if r == q(3, 1) {
            assert_eq!(
                at(q2(-2, 9)),
                Some(SqrtSum::sqrt(&q(74, 1)).unwrap().into())
            );
            assert_eq!(at(q2(0, 0)), Some(SqrtSum::sqrt(&q(41, 1)).unwrap().into()));
            let mid = [q(-1, 1), q(9, 2)];
            assert_eq!(
                at(mid),
                Some(SqrtSum::scaled_sqrt(q(1, 2), &q(145, 1)).unwrap().into())
            );
        }
    }
    // Static guards (figure 2, type 0) never move and have no demand.
    let scene = load("examples/fig2-type0.json");
    let (s, _) = strategy(&scene, &q(1, 2), Metric::Geodesic);
    for (i, g) in s.guards.iter().enumerate() {
        assert_eq!(g.gtype, 0);
        let pl = s.placement(i, &scene.polygon.point(1)).unwrap();
        assert_eq!((pl.a.clone(), pl.delta.clone()), (Exact::zero(), None));
    }
}

/// Types 1 and 3 demand exactly P_R at α even when regular triangles sit at α (SPEC §5.4(a));
/// only type-2 demands take B-triangles. random-100-5 has type-1 guards of that kind.
#[test]
fn type_one_demands_ignore_regular_triangles() {
    let p = pipeline(data("agplib/agp2009a-orthorand/random-100-5.pol"));
    let mut with_regular = 0;
    for mode in [Type2::Exact, Type2::Triangle] {
        let s = p.law(&q(1, 2), Metric::Geodesic, mode).unwrap();
        for (g, gc) in s.guards.iter().zip(&p.classification.guards) {
            let Some(alpha) = g.active else { continue };
            let j = usize::from(gc.segment[1] == alpha);
            if g.gtype != 2 {
                assert_eq!(g.demand, gc.p_r[j]);
                with_regular += usize::from(!gc.regular[j].is_empty());
            }
        }
    }
    assert!(
        with_regular > 0,
        "the scene has type-1 guards with regular triangles at α"
    );
}

/// Figure 5's type-3 guard (2-5, active at 2): its demand P_R at 2 is the part of the convex
/// decagon beyond the chord 2-9 (triangles (1,2,9), converted, and (0,1,9)), so δ is the
/// distance to that chord on the near side and 0 beyond, derived here without the engine.
#[test]
fn type_three_guard_distances_by_hand() {
    let scene = load("examples/fig5-type3.json");
    let r = q(1, 2);
    let (s, _) = strategy(&scene, &r, Metric::Geodesic);
    let g = &s.guards[0];
    assert_eq!((g.gtype, g.active, g.demand.len()), (3, Some(2), 2));
    let pts: Vec<QPoint> = (0..10).map(|i| scene.polygon.point(i)).collect();
    let (v2, v9) = (&pts[2], &pts[9]);
    use vigil::exact::predicates::orient2d_rational as o;
    let far_side = o(v2, v9, &pts[1]); // the side of P_R
    let mut rng = Rng(5);
    let (mut inside, mut moving) = (0, 0);
    for _ in 0..300 {
        let p = [q(rng.range(-1000, 1000), 1), q(rng.range(-951, 951), 1)];
        if scene.polygon.locate(&p) == vigil::exact::predicates::Containment::Outside {
            continue;
        }
        let side = o(v2, v9, &p);
        let want = if side == far_side || side == Sign::Zero {
            SqrtSum::zero()
        } else {
            SqrtSum::sqrt(&point_segment_dist2(&p, v2, v9)).unwrap()
        };
        let pl = s.placement(0, &p).unwrap();
        match &pl.delta {
            Some(d) => assert_eq!(d.as_k1(), Some(&want), "at {p:?}"),
            None => assert!(want >= g.d_m, "δ = {want} < d_M not computed at {p:?}"),
        }
        inside += usize::from(want.is_zero());
        moving += usize::from(pl.state == State::Moving);
    }
    assert!(inside > 0 && moving > 0, "inside {inside}, moving {moving}");
}

/// Figure 4's type-2 guard (9-3) is two-sided: D^ρ holds B_t of (2,9,10), D^α B_t of (3,4,8),
/// and figure 4 is symmetric under p ↦ −p, which maps one onto the other. For a convex A and
/// −A, dist(A, −A) = 2·dist(0, A) (|p + q| = 2|(p + q)/2| with (p + q)/2 ∈ A), the 12-gon is
/// convex (geodesic = Euclidean), so the check's atom-to-atom distance must equal 2·δ_α(0)
/// exactly. By hand: with s = √499978, B_t of (3,4,8) is bounded on the right by the line
/// x = −866 + 2rs (guard 2's d_M = 2rs); while that line's foot of the origin, (−866 + 2rs, 0),
/// lies in t (x <= −500000/1866 on y = 0, true for r <= 2/5), δ_α(0) = 866 − 2rs, so the
/// distance is 1732 − 4rs. The guard's d_M is 2000r: it serves iff 1732 − 4rs >= 2000r, that
/// is r <= 1732/(2000 + 4s) ≈ 0.3587: at 3/10 and 7/20, not at 2/5. Every distance is also at
/// least the two triangles' distance, 1000000/√3731956 ≈ 517.64 (their facing edges 8-3 and
/// 9-2 lie on the parallel lines 1866x − 500y = ∓500000).
#[test]
fn type_two_rest_check_with_atoms_on_both_sides() {
    use vigil::geodesic::atom_dist::AtomSetDistance;
    let scene = load("examples/fig4-type2.json");
    let lower = Real::from_sqrt_sum(&SqrtSum::sqrt(&q(250_000_000_000, 932_989)).unwrap());
    let s5 = SqrtSum::sqrt(&q(499_978, 1)).unwrap();
    let mut exact_pairs = [0usize; 2]; // screened, computed exactly
    for r in [q(3, 10), q(7, 20), q(2, 5), q(1, 2), q(1, 1), q(2, 1)] {
        let (s, _) = strategy(&scene, &r, Metric::Geodesic);
        let g = &s.guards[1];
        let d_m = Real::from_sqrt_sum(&g.d_m);
        let check = g.rest_check.checked().expect("decided");
        let mut close = false;
        let mut pair = None;
        let mut screened = false;
        for a in &check.atom_distances {
            match a {
                AtomSetDistance::Apart { distance, .. } => {
                    assert!(
                        *distance >= lower,
                        "r = {r}: {distance} below the triangles' distance"
                    );
                    close |= *distance < d_m;
                    pair = Some(distance.clone());
                }
                AtomSetDistance::Touching(_) => panic!("r = {r}: the atoms touch"),
                // A pair screened by certified boxes (`Atom::apart_f64`): at least d_M.
                AtomSetDistance::AtLeastBound => screened = true,
                _ => {}
            }
        }
        if let vigil::geodesic::SetDistance::Apart { distance, .. } = &check.distance {
            assert!(Real::from_sqrt_sum(distance) >= lower);
            close |= Real::from_sqrt_sum(distance) < d_m;
        }
        assert_eq!(check.serves, !close, "r = {r}");
        if g.atoms.is_empty() {
            continue;
        }
        // The rest atom mirrors the active one through the origin: the pair's distance is
        // twice the active atom's distance from the origin.
        let origin = match g.atoms[0].distance(&[q(0, 1), q(0, 1)]).unwrap() {
            AtomDistance::Outside(v) => v,
            other => panic!("{other:?}"),
        };
        let twice = origin.add(&origin);
        if r <= q(2, 5) {
            let by_hand = SqrtSum::from_integer(1732) - s5.mul_rational(&(&r * q(4, 1)));
            assert!(
                twice == Real::from_sqrt_sum(&by_hand),
                "r = {r}: 2·{origin} vs {by_hand}"
            );
            assert_eq!(check.serves, r <= q(7, 20), "r = {r}");
        }
        // The last distance is atom to atom: exact, or screened as at least d_M.
        match pair {
            Some(pair) => {
                assert!(pair == twice, "r = {r}: {pair} vs 2·{origin}");
                exact_pairs[1] += 1;
            }
            None => {
                assert!(screened, "r = {r}: no atom-to-atom distance");
                assert!(twice >= d_m, "r = {r}: screened, but 2·{origin} < d_M");
                exact_pairs[0] += 1;
            }
        }
    }
    // Both paths ran: the box screen, and the exact pair distance checked by hand.
    eprintln!("atom pairs [screened, exact]: {exact_pairs:?}");
    assert!(exact_pairs.iter().all(|&k| k > 0), "{exact_pairs:?}");
}

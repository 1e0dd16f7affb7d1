//! Classification (SPEC §5): the paper's figures 2-5 as hand-built scenes, invariants on the
//! corpus and on generated polygons, relabelling invariance, determinism.

mod common;

use std::path::Path;
use vigil::geom::triangulate::{from_diagonals, triangulate, Triangulator};
use vigil::geom::{Polygon, Triangulation};
use vigil::guards::classify::{classify, Classification, TriangleClass};
use vigil::guards::deploy::{self, Deployment, Source};
use vigil::limits::Limits;
use vigil::scene::Scene;
use vigil::testing::gen::{self, Rng};

/// A figure through the pipeline: its own triangulation and guards (checked), classified.
fn example(name: &str) -> (Scene, Triangulation, Classification) {
    let loaded = common::loaded(Path::new("examples").join(name));
    let guards = loaded.scene.guards.clone().expect("the figure's guards");
    let p = common::deployed(loaded);
    assert_eq!(p.deployment.guards, guards, "the figure's own guards");
    check_invariants(
        &p.scene().polygon,
        p.tri(),
        &p.deployment,
        &p.classification,
    );
    (p.loaded.scene, p.loaded.tri, p.classification)
}

/// The class of the triangle with these vertices.
fn class_of(tri: &Triangulation, c: &Classification, v: [u32; 3]) -> TriangleClass {
    let mut key = v;
    key.sort();
    let i = tri
        .triangles()
        .iter()
        .position(|t| {
            let mut s = *t;
            s.sort();
            s == key
        })
        .unwrap_or_else(|| panic!("no triangle {v:?}"));
    c.classes[i]
}

#[test]
fn figure_2_a_type_0_guard() {
    let (_, _, c) = example("fig2-type0.json");
    // Fan(3) = the two triangles on 0-3 = A(g0), so g0 rests at 0 and makes Fan(0), i.e.
    // everything, safe.
    assert_eq!(c.guards[0].gtype, 0);
    assert_eq!(c.guards[0].rest, 0);
    assert_eq!(c.guards[0].active, None);
    assert!(c.classes.iter().all(|&k| k == TriangleClass::Safe));
    assert!(c.order.is_empty());
}

#[test]
fn figure_3_a_type_1_guard_with_unsafe_zones() {
    let (_, tri, c) = example("fig3-type1.json");
    let g = &c.guards[0];
    assert_eq!(g.gtype, 1);
    assert_eq!(class_of(&tri, &c, [0, 1, 2]), TriangleClass::Unsafe);
    assert_eq!(class_of(&tri, &c, [3, 4, 5]), TriangleClass::Unsafe);
    assert_eq!(class_of(&tri, &c, [0, 2, 5]), TriangleClass::Safe);
    // Zones at both endpoints, each behind one s_int segment.
    assert_eq!(
        g.unsafe_zones.iter().map(Vec::len).collect::<Vec<_>>(),
        vec![1, 1]
    );
    assert_eq!(g.s_int, [vec![[2, 0]], vec![[5, 3]]]);
    // Two-sided, no regular triangles: rest at the first listed endpoint (a reported tie).
    assert_eq!((g.rest, g.active), (2, Some(5)));
    assert!(!c.tie_breaks.is_empty());
}

#[test]
fn figure_4_a_type_2_guard_after_type_1_neighbours() {
    let (_, tri, c) = example("fig4-type2.json");
    let types: Vec<u8> = c.guards.iter().map(|g| g.gtype).collect();
    assert_eq!(types, vec![1, 2, 1]);
    // The type-2 guard waits for both neighbours.
    assert_eq!(c.order, vec![0, 2, 1]);
    assert_eq!(class_of(&tri, &c, [2, 9, 10]), TriangleClass::Regular);
    assert_eq!(class_of(&tri, &c, [3, 4, 8]), TriangleClass::Regular);
    let g1 = &c.guards[1];
    assert!(g1.unsafe_zones.iter().all(Vec::is_empty));
    // The B_t seam: one regular triangle per endpoint, each with one co-coverer.
    let co: Vec<Vec<(usize, usize)>> = g1
        .regular
        .iter()
        .flat_map(|r| r.iter().map(|d| d.co_coverers.clone()))
        .collect();
    assert_eq!(co, vec![vec![(0, 1)], vec![(2, 0)]]);
    // Demand endpoints: both (a regular triangle each), tie on regular counts: rest at v_1.
    assert_eq!((g1.rest, g1.active), (9, Some(3)));
}

#[test]
fn figure_5_a_type_3_guard_and_the_partner_it_frees() {
    let (_, tri, c) = example("fig5-type3.json");
    let types: Vec<u8> = c.guards.iter().map(|g| g.gtype).collect();
    assert_eq!(types, vec![3, 1]);
    assert_eq!(c.order, vec![0, 1]);
    assert_eq!(c.conversions.len(), 1);
    let (g, j, ref ts) = c.conversions[0];
    assert_eq!((g, j), (0, 0));
    assert_eq!(
        ts.iter().map(|&t| tri.triangles()[t]).collect::<Vec<_>>(),
        vec![[1, 2, 9]]
    );
    // The converted triangle is unsafe for guard 0 alone; (5, 6, 8) stays regular.
    assert_eq!(class_of(&tri, &c, [1, 2, 9]), TriangleClass::Unsafe);
    assert_eq!(class_of(&tri, &c, [5, 6, 8]), TriangleClass::Regular);
    assert!(c.guards[0].unsafe_zones[0].contains(&ts[0]));
    // Rest where the remaining regular triangle is.
    assert_eq!((c.guards[0].rest, c.guards[0].active), (5, Some(2)));
    assert_eq!((c.guards[1].rest, c.guards[1].active), (8, Some(9)));
}

/// Invariants every classification satisfies (SPEC §5, §6), recomputed from the definitions.
fn check_invariants(p: &Polygon, tri: &Triangulation, d: &Deployment, c: &Classification) {
    let tris = tri.triangles();
    let static_guard: Vec<bool> = c.guards.iter().map(|g| g.gtype == 0).collect();
    for (t, tr) in tris.iter().enumerate() {
        let mut distinct: Vec<usize> = c.cov[t].iter().map(|x| x.0).collect();
        distinct.dedup();
        match c.classes[t] {
            TriangleClass::Safe => assert!(c.cov[t].is_empty()),
            TriangleClass::Unsafe => assert_eq!(distinct.len(), 1, "unsafe: exactly one guard"),
            TriangleClass::Regular => assert!(distinct.len() >= 2, "regular: two or more guards"),
        }
        for &(i, j) in &c.cov[t] {
            assert!(!static_guard[i], "Cov holds only non-static guards");
            assert!(
                tr.contains(&(d.guards[i][j] as u32)),
                "a coverer stands on a vertex of t"
            );
        }
        // Every non-safe, non-converted triangle's Cov is all the non-static guard endpoints on it.
        let converted = c.conversions.iter().any(|(_, _, ts)| ts.contains(&t));
        if c.classes[t] != TriangleClass::Safe && !converted {
            let mut want: Vec<(usize, usize)> = (0..d.guards.len())
                .filter(|&i| !static_guard[i])
                .flat_map(|i| (0..2).map(move |j| (i, j)))
                .filter(|&(i, j)| tr.contains(&(d.guards[i][j] as u32)))
                .collect();
            want.sort();
            assert_eq!(c.cov[t], want, "Cov({t})");
        }
    }
    // A(i) is always safe; static guards make their rest fan safe.
    for (i, h) in d.guards.iter().enumerate() {
        for &t in tri.fan(h[0]) {
            if tris[t as usize].contains(&(h[1] as u32)) {
                assert_eq!(c.classes[t as usize], TriangleClass::Safe, "A({i}) is safe");
            }
        }
        let g = &c.guards[i];
        assert!(g.gtype <= 3);
        assert_eq!(g.segment, *h);
        assert!(h.contains(&g.rest));
        if g.gtype == 0 {
            assert!(g.active.is_none());
            assert!(tri
                .fan(g.rest)
                .iter()
                .all(|&t| c.classes[t as usize] == TriangleClass::Safe));
        } else if let Some(a) = g.active {
            assert!(h.contains(&a) && a != g.rest);
        }
        for j in 0..2 {
            for &t in &g.unsafe_zones[j] {
                assert_eq!(c.cov[t], vec![(i, j)], "U_j(i) is covered by (i, j) alone");
                assert!(g.p_r[j].contains(&t), "U_j(i) lies in P_R^j(i)");
            }
            assert_eq!(g.unsafe_zones[j].is_empty(), g.s_int[j].is_empty());
            for s in &g.s_int[j] {
                assert_eq!(s[0], h[j]);
                assert!(
                    tri.has_edge(p, s[0], s[1]),
                    "s_int runs along a triangulation edge"
                );
            }
            assert!(g.s_int[j].len() <= 2);
            for &t in &g.p_r[j] {
                assert!(
                    !tris[t].contains(&(h[0] as u32)) || !tris[t].contains(&(h[1] as u32)),
                    "A(i) is not in P_R"
                );
            }
        }
    }
    // order: every non-static guard exactly once.
    let mut o = c.order.clone();
    o.sort();
    let want: Vec<usize> = (0..d.guards.len()).filter(|&i| !static_guard[i]).collect();
    assert_eq!(o, want);
}

/// The invariants on every simple polygon with n <= 1000 of the corpus at `root`:
/// (polygons checked, guards seen of each type).
fn corpus_invariants_of(root: &Path) -> (usize, [usize; 4]) {
    let mut count = 0;
    let mut types = [0usize; 4];
    for line in std::fs::read_to_string(root.join("MANIFEST.jsonl"))
        .unwrap()
        .lines()
    {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        if v["holes"].as_u64() != Some(0) || v["n"].as_u64().unwrap() > 1000 {
            continue;
        }
        // The minimum deployment (corpus files have no guards of their own), classified.
        let p = common::pipeline(root.join(v["path"].as_str().unwrap()));
        let (scene, tri, d, c) = (p.scene(), p.tri(), &p.deployment, &p.classification);
        assert_eq!(d.source, Source::Minimum);
        check_invariants(&scene.polygon, tri, d, c);
        assert_eq!(
            &classify(&scene.polygon, tri, d).unwrap(),
            c,
            "deterministic"
        );
        for g in &c.guards {
            types[g.gtype as usize] += 1;
        }
        count += 1;
    }
    (count, types)
}

#[test]
fn corpus_invariants() {
    // The fixtures: 95 simple polygons with n <= 1000.
    let (count, types) = corpus_invariants_of(&common::data_dir());
    assert!(count >= 95, "{count} polygons in tests/data");
    // The fixtures exercise every guard type.
    assert!(types.iter().all(|&k| k > 0), "types seen: {types:?}");
    if let Some(root) = common::full_corpus_or_skip("corpus_invariants") {
        let (count, types) = corpus_invariants_of(&root);
        assert!(count > 500, "{count} polygons");
        // The corpus exercises every guard type.
        assert!(types.iter().all(|&k| k > 0), "types seen: {types:?}");
    }
}

/// Rotate vertex indices by k: vertex v becomes (v + k) mod n. Guards and diagonals follow,
/// guard order and endpoint order kept.
fn rotated(
    p: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    k: usize,
) -> (Polygon, Triangulation, Vec<[usize; 2]>) {
    let n = p.n();
    let pts: Vec<[vigil::exact::Rational; 2]> = (0..n).map(|i| p.point((i + n - k) % n)).collect();
    let q = Polygon::new(&gen::to_nums(&pts), &Limits::default()).unwrap();
    let d: Vec<[usize; 2]> = tri
        .diagonals()
        .iter()
        .map(|d| [(d[0] as usize + k) % n, (d[1] as usize + k) % n])
        .collect();
    let t = from_diagonals(&q, &d).unwrap();
    let g: Vec<[usize; 2]> = guards
        .iter()
        .map(|g| [(g[0] + k) % n, (g[1] + k) % n])
        .collect();
    (q, t, g)
}

#[test]
fn relabelling_by_rotation_keeps_classes_and_types() {
    let mut rng = Rng(31);
    for round in 0..200 {
        let n = 6 + round % 60;
        let v = match round % 3 {
            0 => gen::star(n, 500, &mut rng),
            1 => gen::space_partition(n, 300, &mut rng),
            _ => gen::skyline(n / 2 + 1, 5, &mut rng),
        };
        let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = triangulate(&p, Triangulator::Auto).unwrap();
        let d = deploy::minimum(&p, &tri).unwrap();
        let c = classify(&p, &tri, &d).unwrap();
        check_invariants(&p, &tri, &d, &c);
        let k = 1 + rng.below(p.n() - 1);
        let (q, t2, g2) = rotated(&p, &tri, &d.guards, k);
        // The deployment size does not depend on the labels.
        assert_eq!(
            deploy::minimum(&q, &t2).unwrap().guards.len(),
            d.guards.len()
        );
        // Same deployment, relabelled: the same classification, relabelled. (Its tie-breaks use
        // guard numbering and endpoint order only, which the relabelling keeps.)
        let d2 = Deployment {
            guards: g2,
            source: Source::Given,
        };
        let c2 = classify(&q, &t2, &d2).unwrap();
        let n = p.n() as u32;
        let key = |t: [u32; 3], shift: u32| {
            let mut s = t.map(|x| (x + shift) % n);
            s.sort();
            s
        };
        let mut a: Vec<([u32; 3], TriangleClass)> = tri
            .triangles()
            .iter()
            .zip(&c.classes)
            .map(|(t, k2)| (key(*t, k as u32), *k2))
            .collect();
        let mut b: Vec<([u32; 3], TriangleClass)> = t2
            .triangles()
            .iter()
            .zip(&c2.classes)
            .map(|(t, k2)| (key(*t, 0), *k2))
            .collect();
        a.sort();
        b.sort();
        assert_eq!(a, b, "classes up to relabelling");
        for (x, y) in c.guards.iter().zip(&c2.guards) {
            assert_eq!(x.gtype, y.gtype);
            assert_eq!((x.rest + k) % p.n(), y.rest);
            assert_eq!(x.active.map(|a| (a + k) % p.n()), y.active);
        }
        assert_eq!(c.order, c2.order);
    }
}

#[test]
fn render_draws_every_triangle_in_its_class_colour() {
    let (scene, tri, c) = example("fig5-type3.json");
    let svg = vigil::output::render::render(
        &scene.polygon,
        &tri,
        &c,
        &vigil::output::render::RenderOptions {
            vertex_labels: true,
        },
    );
    assert!(svg.starts_with("<svg"));
    // One polygon per triangle plus the outline.
    assert_eq!(svg.matches("<polygon").count(), tri.triangles().len() + 1);
    let count = |colour: &str| svg.matches(&format!("fill=\"{colour}\"")).count();
    let classes = |k: TriangleClass| c.classes.iter().filter(|&&x| x == k).count();
    assert_eq!(count("#cfe6fb"), classes(TriangleClass::Safe));
    assert_eq!(count("#ffae5c"), classes(TriangleClass::Unsafe));
    assert_eq!(count("#ffffff"), classes(TriangleClass::Regular));
    assert!(svg.contains("g0 (type 3)") && svg.contains("g1 (type 1)"));
    assert_eq!(
        svg.matches("stroke=\"#d62020\"").count(),
        2,
        "two red guard segments"
    );
    let s_int: usize = c
        .guards
        .iter()
        .map(|g| g.s_int[0].len() + g.s_int[1].len())
        .sum();
    assert_eq!(
        svg.matches("stroke=\"#1f5fd6\"").count(),
        s_int,
        "s_int in blue"
    );
    // Through the CLI, to a file.
    let out = std::env::temp_dir().join(format!("vigil-render-{}.svg", std::process::id()));
    let f = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fig5-type3.json");
    let (code, _, err) =
        common::vigil(&["render", f.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&out).unwrap().contains("<polygon"));
}

#[test]
fn cli_classify_json_shape_and_reruns_are_byte_identical() {
    let f = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fig5-type3.json");
    let f = f.to_str().unwrap();
    let (code, a, err) = common::vigil(&["classify", f, "--json"]);
    assert_eq!(code, 0, "{err}");
    let (_, b, _) = common::vigil(&["classify", f, "--json"]);
    assert_eq!(a, b, "byte-identical reruns");
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["order"], serde_json::json!([0, 1]));
    assert_eq!(v["guards"][0]["type"], 3);
    assert_eq!(v["guards"][0]["rest"], 5);
    assert_eq!(v["guards"][0]["active"], 2);
    // One zone per endpoint with a non-empty unsafe zone, in the segment's order.
    let zones = v["guards"][0]["zones"].as_array().unwrap();
    let at: Vec<&serde_json::Value> = zones.iter().map(|z| &z["vertex"]).collect();
    assert_eq!(serde_json::json!(at), serde_json::json!([2, 5]));
    assert!(zones.iter().all(|z| z["unsafe_zone"].is_array()));
    assert_eq!(zones[0]["s_int"], serde_json::json!([[2, 9]]));
    assert!(zones[0]["p_r"].as_array().unwrap().len() == 2);
    let tris = v["triangles"].as_array().unwrap();
    assert_eq!(tris.len(), 8);
    assert!(tris
        .iter()
        .all(|t| ["safe", "unsafe", "regular"].contains(&t["class"].as_str().unwrap())));
    let (_, tj, _) = common::vigil(&["triangulate", f, "--json"]);
    let tj: serde_json::Value = serde_json::from_str(&tj).unwrap();
    let verts: Vec<&serde_json::Value> = tris.iter().map(|t| &t["vertices"]).collect();
    assert_eq!(
        serde_json::json!(verts),
        tj["triangles"],
        "the same triangles in the same order"
    );
    // A static guard has no active endpoint: the field is absent.
    let f2 = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fig2-type0.json");
    let (_, s, _) = common::vigil(&["classify", f2.to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_str(&s).unwrap();
    assert!(v["guards"][0].get("active").is_none());
    assert_eq!(v["guards"][0]["type"], 0);
}

mod generated {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(150))]

        /// On generated polygons: the minimum deployment is complete, within floor(n/4), made of
        /// triangulation edges, and its classification satisfies every invariant.
        #[test]
        fn deploy_and_classify_invariants(family in 0u8..4, size in 4usize..150, seed in any::<u64>()) {
            let mut rng = Rng(seed);
            let v = match family {
                0 => gen::star(size, 1 + (seed % 1000) as i64, &mut rng),
                1 => gen::skyline(size / 2 + 1, 2 + (seed % 7) as i64, &mut rng),
                2 => gen::gear(size / 4 + 1),
                _ => gen::space_partition(size, 3 + (seed % 300) as i64, &mut rng),
            };
            let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
            for how in [Triangulator::Auto, Triangulator::Monotone] {
                let tri = triangulate(&p, how).unwrap();
                let d = deploy::minimum(&p, &tri).unwrap();
                prop_assert!(d.guards.len() <= p.n() / 4);
                prop_assert!(deploy::uncovered(&tri, &d.guards).is_empty());
                prop_assert!(d.guards.iter().all(|g| tri.has_edge(&p, g[0], g[1])));
                let c = classify(&p, &tri, &d).unwrap();
                check_invariants(&p, &tri, &d, &c);
            }
        }
    }
}

//! `vigil::guards::steer`: the zero-triangle test the planners steer by, checked against the exact
//! verdict; the swap and shrink searches checked for their invariants; the smaller-deployment
//! enumeration checked against brute force.
mod common;
use common::{data, pipeline};
use std::collections::BTreeSet;
use vigil::exact::Rational;
use vigil::geodesic::Metric;
use vigil::geom::Triangulation;
use vigil::law::strategy::{Strategy, Type2};
use vigil::scene::Scene;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// A corpus file through the pipeline: its scene, triangulation and DP minimum deployment
/// (corpus files have no guards of their own).
fn corpus(f: &str) -> (Scene, Triangulation, Vec<[usize; 2]>) {
    let p = pipeline(data(&format!("agplib/{f}")));
    assert_eq!(
        p.deployment.source,
        vigil::guards::deploy::Source::Minimum,
        "{f}"
    );
    (p.loaded.scene, p.loaded.tri, p.deployment.guards)
}

const SMALL: [&str; 4] = [
    "agp2009a-simplerand/randsimple-20-1.pol",
    "agp2009a-simplerand/randsimple-20-7.pol",
    "agp2009a-orthorand/random-20-3.pol",
    "agp2009a-rvk/randvon-20-2.pol",
];

/// Every edge of the triangulation, recomputed here.
fn edges(tri: &Triangulation) -> Vec<[usize; 2]> {
    let mut out = BTreeSet::new();
    for t in tri.triangles() {
        for k in 0..3 {
            let (a, b) = (t[k] as usize, t[(k + 1) % 3] as usize);
            out.insert([a.min(b), a.max(b)]);
        }
    }
    out.into_iter().collect()
}

/// Complete, by the definition (every triangle has a guard endpoint as a vertex).
fn complete(tri: &Triangulation, g: &[[usize; 2]]) -> bool {
    tri.triangles().iter().all(|t| {
        t.iter()
            .any(|&v| g.iter().any(|e| e.contains(&(v as usize))))
    })
}

fn norm(g: &[[usize; 2]]) -> Vec<[usize; 2]> {
    let mut k: Vec<[usize; 2]> = g.iter().map(|e| [e[0].min(e[1]), e[0].max(e[1])]).collect();
    k.sort_unstable();
    k
}

/// The exact verdict at r (None when refused as a limit).
fn tracked(scene: &Scene, tri: &Triangulation, g: &[[usize; 2]], r: &Rational) -> Option<bool> {
    let c = vigil::guards::steer::classify(&scene.polygon, tri, g).ok()?;
    let s = Strategy::new(&scene.polygon, tri, &c, r, Metric::Geodesic, Type2::Exact).ok()?;
    vigil::verify::verdict::certify(&s, tri, None)
        .ok()
        .map(|v| v.tracked())
}

/// Complete deployments near the DP minimum: it, and it with one or two extra edges.
fn deployments(tri: &Triangulation, min: &[[usize; 2]], seed: usize) -> Vec<Vec<[usize; 2]>> {
    let all = edges(tri);
    let mut out = vec![min.to_vec()];
    for k in 0..3 {
        let mut g = min.to_vec();
        for s in 0..=k % 2 {
            let e = all[(seed * 7 + k * 13 + s * 29) % all.len()];
            if !g.contains(&e) {
                g.push(e);
            }
        }
        out.push(g);
    }
    out
}

/// A deployment with a zero triangle fails at every ratio: the verdict must say ESCAPES at a
/// small and at a moderate ratio. Zero-free deployments are counted so the test shows both
/// sides were exercised.
#[test]
fn zero_triangles_fail_under_the_exact_verdict() {
    let (mut with_zero, mut checked) = (0, 0);
    for (seed, f) in SMALL.iter().enumerate() {
        let (scene, tri, min) = corpus(f);
        let mut ds = deployments(&tri, &min, seed);
        ds.push(
            vigil::guards::steer::steer(&scene.polygon, &tri, &min, 500)
                .unwrap()
                .guards,
        );
        for g in ds {
            let zero = vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &g).unwrap();
            if zero.is_empty() {
                continue;
            }
            with_zero += 1;
            for r in [q(1, 1000), q(1, 8)] {
                if let Some(t) = tracked(&scene, &tri, &g, &r) {
                    checked += 1;
                    assert!(!t, "{f} {g:?}: zero triangles {zero:?} but tracked at {r}");
                }
            }
        }
    }
    assert!(with_zero >= 4 && checked >= 6, "{with_zero} {checked}");
}

/// `steer` keeps the size and completeness, never raises the zero count, and reports the
/// count of what it returns.
#[test]
fn steer_keeps_size_and_completeness_and_lowers_zero_count() {
    let mut lowered = 0;
    for f in SMALL
        .iter()
        .chain(&["agp2009a-simplerand/randsimple-100-1.pol"])
    {
        let (scene, tri, min) = corpus(f);
        let s = vigil::guards::steer::steer(&scene.polygon, &tri, &min, 1000).unwrap();
        assert_eq!(s.guards.len(), min.len(), "{f}");
        assert!(complete(&tri, &s.guards), "{f}");
        assert_eq!(norm(&s.guards).len(), {
            let mut d = norm(&s.guards);
            d.dedup();
            d.len()
        });
        let before = vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &min).unwrap();
        let after = vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &s.guards).unwrap();
        assert_eq!(s.zero_before, before.len(), "{f}");
        assert_eq!(s.zero_after, after.len(), "{f}");
        assert!(after.len() <= before.len(), "{f}");
        assert!(s.classifications <= 1000);
        lowered += usize::from(after.len() < before.len());
        // Deterministic.
        let again = vigil::guards::steer::steer(&scene.polygon, &tri, &min, 1000).unwrap();
        assert_eq!(again.guards, s.guards);
    }
    assert!(
        lowered >= 2,
        "steering lowered the count on {lowered} scenes"
    );
}

/// `for_each_smaller` visits only complete deployments one guard smaller, made of the
/// current guards and at most one new edge, and visits every drop and every merge (two guards
/// whose joint removal leaves a triangle uncovered, replaced by one edge) that brute force
/// over all pairs and all edges finds.
#[test]
fn smaller_deployments_match_brute_force() {
    let mut merges = 0;
    for (seed, f) in SMALL.iter().enumerate() {
        let (_, tri, min) = corpus(f);
        for cur in deployments(&tri, &min, seed + 3) {
            let all = edges(&tri);
            let mut brute = BTreeSet::new();
            let n = cur.len();
            for i in 0..n {
                let drop: Vec<[usize; 2]> = (0..n).filter(|&k| k != i).map(|k| cur[k]).collect();
                if complete(&tri, &drop) {
                    brute.insert(norm(&drop));
                }
                for j in i + 1..n {
                    let rest: Vec<[usize; 2]> = (0..n)
                        .filter(|&k| k != i && k != j)
                        .map(|k| cur[k])
                        .collect();
                    if complete(&tri, &rest) {
                        continue;
                    }
                    for e in &all {
                        if cur.contains(e) {
                            continue;
                        }
                        let mut g = rest.clone();
                        g.push(*e);
                        if complete(&tri, &g) {
                            brute.insert(norm(&g));
                            merges += 1;
                        }
                    }
                }
            }
            let mut seen = BTreeSet::new();
            let cur_set: BTreeSet<[usize; 2]> = norm(&cur).into_iter().collect();
            vigil::guards::steer::for_each_smaller(&tri, &cur, &mut |g| {
                assert_eq!(g.len(), n - 1);
                assert!(complete(&tri, g), "{f}: incomplete {g:?}");
                let new = g
                    .iter()
                    .filter(|e| !cur_set.contains(&norm(&[**e])[0]))
                    .count();
                assert!(new <= 1, "{f}: {g:?} adds {new} edges");
                seen.insert(norm(g));
                Ok::<bool, ()>(false)
            })
            .unwrap();
            let missing: Vec<_> = brute.difference(&seen).collect();
            assert!(missing.is_empty(), "{f} from {cur:?}: missed {missing:?}");
        }
    }
    assert!(merges > 10, "{merges} merges found by brute force");
}

/// `reduce` returns a complete, zero-free deployment no larger than its input (and returns a
/// deployment with a zero triangle unchanged).
#[test]
fn reduce_keeps_complete_and_zero_free() {
    let mut shrunk = 0;
    for f in SMALL {
        let (scene, tri, min) = corpus(f);
        // A zero-free deployment: every edge of every zero triangle added.
        let mut g = min.clone();
        for _ in 0..tri.triangles().len() {
            let z = vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &g).unwrap();
            let Some(&t) = z.first() else { break };
            let tv = tri.triangles()[t];
            for k in 0..3 {
                let (a, b) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
                let e = [a.min(b), a.max(b)];
                if !g.contains(&e) {
                    g.push(e);
                }
            }
        }
        assert!(
            vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &g)
                .unwrap()
                .is_empty()
        );
        let r = vigil::guards::steer::reduce(&scene.polygon, &tri, &g, 2000).unwrap();
        assert!(complete(&tri, &r.guards), "{f}");
        assert!(
            vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &r.guards)
                .unwrap()
                .is_empty()
        );
        assert_eq!(r.removed, g.len() - r.guards.len());
        shrunk += usize::from(r.removed > 0);
        if !vigil::guards::steer::zero_triangles(&scene.polygon, &tri, &min)
            .unwrap()
            .is_empty()
        {
            let same = vigil::guards::steer::reduce(&scene.polygon, &tri, &min, 100).unwrap();
            assert_eq!(same.guards, min);
        }
    }
    assert!(shrunk >= 2, "{shrunk}");
}

/// On generated polygons, complete deployments (the DP minimum, plus up to two edges): a zero
/// triangle means ESCAPES at r = 1/50 (refusals aside). Counts make sure both outcomes of
/// the zero test occur.
#[test]
fn zero_triangles_escape_on_generated_polygons() {
    let (mut checked, mut zero_free) = (0, 0);
    for seed in 0u64..48 {
        let mut rng = vigil::testing::gen::Rng(seed);
        let v = if seed % 2 == 0 {
            vigil::testing::gen::star(14, 400, &mut rng)
        } else {
            vigil::testing::gen::space_partition(14, 300, &mut rng)
        };
        let limits = vigil::limits::Limits::default();
        let Ok(poly) = vigil::geom::Polygon::new(&vigil::testing::gen::int_nums(&v), &limits)
        else {
            continue;
        };
        let Ok(tri) = vigil::geom::triangulate::triangulate(
            &poly,
            vigil::geom::triangulate::Triangulator::Auto,
        ) else {
            continue;
        };
        let min = vigil::guards::deploy::minimum(&poly, &tri).unwrap().guards;
        let all = edges(&tri);
        let mut g = min.clone();
        for k in 0..(seed as usize % 3) {
            let e = all[(seed as usize + 11 * k) % all.len()];
            if !g.contains(&e) {
                g.push(e);
            }
        }
        let zero = vigil::guards::steer::zero_triangles(&poly, &tri, &g).unwrap();
        if zero.is_empty() {
            zero_free += 1;
            continue;
        }
        let c = vigil::guards::steer::classify(&poly, &tri, &g).unwrap();
        let Ok(s) = Strategy::new(&poly, &tri, &c, &q(1, 50), Metric::Geodesic, Type2::Exact)
        else {
            continue;
        };
        if let Ok(v) = vigil::verify::verdict::certify(&s, &tri, None) {
            checked += 1;
            assert!(
                !v.tracked(),
                "seed {seed}: zero triangles {zero:?} but tracked"
            );
        }
    }
    assert!(
        checked >= 10 && zero_free >= 3,
        "{checked} checked, {zero_free} zero-free"
    );
}

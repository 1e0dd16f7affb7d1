//! `Strategy::placement_in`, `Strategy::state_in` and `Strategy::fixed_state`: the law at a
//! point known to lie strictly inside a triangle, without locating it, and the guards whose
//! state is constant on a whole triangle. Checked against `Strategy::placement` at random
//! rational points strictly inside triangles (state, position, a and δ all equal), in both
//! metrics, on corpus polygons and the figures (figure 4 and random-100-14 have type-2
//! atoms); and timed on random-1000-1 (reported, not asserted). Also: `GuardLaw::s_ext`
//! skipping triangles where a level set is certainly empty changes no piece.
mod common;
use common::{data, pipeline};
use std::path::PathBuf;
use std::time::Instant;
use vigil::exact::Rational;
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::law::strategy::{State, Strategy, StrategyError, Type2};
use vigil::pipeline::Pipeline;
use vigil::testing::gen::Rng;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// A random rational point strictly inside the triangle (positive barycentric weights).
fn interior(rng: &mut Rng, corner: &[&QPoint; 3]) -> QPoint {
    let w = [rng.range(1, 60), rng.range(1, 60), rng.range(1, 60)];
    let sum = w[0] + w[1] + w[2];
    let co = |k: usize| (0..3).fold(q(0, 1), |a, m| a + &corner[m][k] * q(w[m], sum));
    [co(0), co(1)]
}

fn centroid(corner: &[&QPoint; 3]) -> QPoint {
    let co = |k: usize| (&corner[0][k] + &corner[1][k] + &corner[2][k]) / q(3, 1);
    [co(0), co(1)]
}

/// Counts: [placements compared, (guard, triangle) pairs, fixed at rest, fixed at the active
/// endpoint (t ⊂ D), left to evaluation, guards with atoms].
fn check(p: &Pipeline, metric: Metric, r: &Rational, rng: &mut Rng) -> [usize; 6] {
    let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
    let pts = common::vertices(scene);
    let mut seen = [0usize; 6];
    // `Strategy::new` itself, not `Pipeline::law`: its typed error tells a refused type-2 set.
    let s = match Strategy::new(&scene.polygon, tri, c, r, metric, Type2::Exact) {
        Ok(s) => s,
        Err(StrategyError::Type2Unsupported { .. }) => return seen,
        Err(e) => panic!("{e}"),
    };
    seen[5] = s.guards.iter().filter(|g| !g.atoms.is_empty()).count();
    for (t, tv) in tri.triangles().iter().enumerate() {
        let corner = tv.map(|v| &pts[v as usize]);
        let samples: Vec<QPoint> = (0..3).map(|_| interior(rng, &corner)).collect();
        for i in 0..s.guards.len() {
            let fixed = s.fixed_state(i, t);
            seen[1] += 1;
            match fixed {
                None => seen[4] += 1,
                Some(_) if s.guards[i].active.is_some() && s.guards[i].demand.contains(&t) => {
                    seen[3] += 1
                }
                Some(_) => seen[2] += 1,
            }
            for p in &samples {
                let want = s.placement(i, p).expect("inside P");
                let got = s.placement_in(i, p, t).expect("inside P");
                assert_eq!(
                    got, want,
                    "{metric:?}, r = {r}: guard {i}, triangle {t}, at {p:?}"
                );
                assert_eq!(
                    s.state_in(i, p, t),
                    Some(want.state),
                    "{metric:?}, r = {r}: state_in, guard {i}, triangle {t}, at {p:?}"
                );
                if let Some(st) = fixed {
                    assert_eq!(
                        st, want.state,
                        "{metric:?}, r = {r}: guard {i} fixed on triangle {t}, not at {p:?}"
                    );
                }
                seen[0] += 1;
            }
        }
    }
    seen
}

#[test]
fn placement_in_and_fixed_state_agree_with_placement() {
    let mut rng = Rng(0x9a1ace);
    let files = [
        PathBuf::from("examples/fig3-type1.json"),
        PathBuf::from("examples/fig4-type2.json"),
        PathBuf::from("examples/fig5-type3.json"),
        data("agplib/agp2009a-orthorand/random-20-1.pol"),
        data("agplib/agp2009a-simplerand/randsimple-40-6.pol"),
        data("agplib/agp2009a-rvk/randvon-20-2.pol"),
        data("agplib/agp2009a-orthorand/random-100-14.pol"),
        data("agplib/agp2009a-orthorand/random-100-5.pol"),
    ];
    let mut total = [0usize; 6];
    for path in files {
        let f = path.display();
        let p = pipeline(&path);
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            for r in [q(1, 2), q(2, 1)] {
                let seen = check(&p, metric, &r, &mut rng);
                eprintln!("{f} {metric:?} r = {r}: {seen:?}");
                for k in 0..6 {
                    total[k] += seen[k];
                }
            }
        }
    }
    eprintln!("total: {total:?}");
    assert!(total[0] > 10_000, "{total:?}");
    assert!(
        total[2] > 0 && total[3] > 0 && total[4] > 0,
        "every case occurs: {total:?}"
    );
    assert!(total[5] > 0, "some guard has type-2 atoms: {total:?}");
}

/// Every guard's state at the centroid of every triangle of random-1000-1: by `placement`
/// (locating the point for every guard) and by `fixed_state`, else `placement_in`. The states
/// must agree; the times are reported only.
#[test]
fn all_guards_at_every_triangle_of_random_1000_1() {
    let p = pipeline(data("agplib/agp2009a-orthorand/random-1000-1.pol"));
    let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
    let pts = common::vertices(scene);
    for (metric, r) in [(Metric::Geodesic, q(1, 2)), (Metric::Euclidean, q(1, 2))] {
        // `Strategy::new` itself: the law's build time is reported.
        let start = Instant::now();
        let s = Strategy::new(&scene.polygon, tri, c, &r, metric, Type2::Exact).unwrap();
        let built = start.elapsed();
        let centroids: Vec<QPoint> = tri
            .triangles()
            .iter()
            .map(|tv| centroid(&tv.map(|v| &pts[v as usize])))
            .collect();
        let n = s.guards.len();
        let start = Instant::now();
        let before: Vec<Vec<State>> = centroids
            .iter()
            .map(|p| (0..n).map(|i| s.placement(i, p).unwrap().state).collect())
            .collect();
        let t_before = start.elapsed();
        let start = Instant::now();
        let mut evaluated = 0usize;
        let after: Vec<Vec<State>> = centroids
            .iter()
            .enumerate()
            .map(|(t, p)| {
                (0..n)
                    .map(|i| {
                        s.fixed_state(i, t).unwrap_or_else(|| {
                            evaluated += 1;
                            s.placement_in(i, p, t).unwrap().state
                        })
                    })
                    .collect()
            })
            .collect();
        let t_after = start.elapsed();
        let start = Instant::now();
        let states: Vec<Vec<State>> = centroids
            .iter()
            .enumerate()
            .map(|(t, p)| {
                (0..n)
                    .map(|i| {
                        s.fixed_state(i, t)
                            .unwrap_or_else(|| s.state_in(i, p, t).unwrap())
                    })
                    .collect()
            })
            .collect();
        let t_states = start.elapsed();
        let start = Instant::now();
        for (t, p) in centroids.iter().enumerate() {
            for i in 0..n {
                std::hint::black_box(s.placement_in(i, p, t));
            }
        }
        let t_in = start.elapsed();
        assert_eq!(before, after, "{metric:?}");
        assert_eq!(before, states, "{metric:?}");
        eprintln!(
            "random-1000-1 {metric:?} r = {r}: {} triangles x {n} guards; law built in \
             {built:.2?}; placement everywhere {t_before:.2?}; placement_in everywhere \
             {t_in:.2?}; fixed_state else placement_in {t_after:.2?} ({evaluated} evaluated); \
             fixed_state else state_in {t_states:.2?}",
            centroids.len()
        );
    }
}

/// `GuardLaw::s_ext` skips the triangles where a level set is certainly empty
/// (`DistanceField::level_set_is_empty`, `AtomField::level_set_is_empty`): the pieces, and
/// whether s_ext is complete, are exactly those of `level_set` over every triangle, for the
/// field of D's triangles and every atom, in both metrics.
#[test]
fn s_ext_skips_only_empty_level_sets() {
    use vigil::law::strategy::SExtPiece;
    let files = [
        PathBuf::from("examples/fig4-type2.json"),
        data("agplib/agp2009a-orthorand/random-20-1.pol"),
        data("agplib/agp2009a-simplerand/randsimple-40-6.pol"),
        data("agplib/agp2009a-rvk/randvon-20-2.pol"),
        data("agplib/agp2009a-orthorand/random-100-14.pol"),
        data("agplib/agp2009a-orthorand/random-100-5.pol"),
    ];
    let (mut pieces, mut real) = (0, 0);
    for path in files {
        let f = path.display();
        let p = pipeline(&path);
        let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            for r in [q(1, 4), q(1, 2), q(2, 1)] {
                // `Strategy::new` itself: its typed error tells a refused type-2 set.
                let s = match Strategy::new(&scene.polygon, tri, c, &r, metric, Type2::Exact) {
                    Ok(s) => s,
                    Err(StrategyError::Type2Unsupported { .. }) => continue,
                    Err(e) => panic!("{e}"),
                };
                for (i, g) in s.guards.iter().enumerate() {
                    let Some(field) = g.field() else { continue };
                    let sext = g.s_ext(tri);
                    let got: Vec<String> = sext
                        .pieces
                        .iter()
                        .map(|(t, p)| match p {
                            SExtPiece::Exact(p) => format!("{t} {p:?}"),
                            SExtPiece::Real(p) => format!("{t} {p:?}"),
                        })
                        .collect();
                    let mut want: Vec<String> = Vec::new();
                    let mut complete = true;
                    for t in 0..tri.triangles().len() {
                        want.extend(
                            field
                                .level_set(t, &g.d_m)
                                .into_iter()
                                .map(|p| format!("{t} {p:?}")),
                        );
                        for a in &g.atoms {
                            match a.level_set(t, &g.d_m) {
                                Some(ps) => {
                                    real += ps.len();
                                    want.extend(ps.into_iter().map(|p| format!("{t} {p:?}")))
                                }
                                None => complete = false,
                            }
                        }
                    }
                    assert_eq!(got, want, "{f} {metric:?} r = {r}: guard {i}");
                    assert_eq!(sext.complete, complete, "{f} {metric:?} r = {r}: guard {i}");
                    pieces += got.len();
                }
            }
        }
    }
    assert!(
        pieces > 100 && real > 0,
        "{pieces} pieces, {real} around atoms"
    );
}

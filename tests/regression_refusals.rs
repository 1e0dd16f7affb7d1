//! Former refusals, frozen (issue 18). Each fixture in `tests/fixtures/former-refusals/` is the
//! smallest corpus polygon found on which `certify` (default deployment, `--type2 exact`, the
//! metric given) used to answer exit 3, "two curve pieces with deep `Real` data nearly coincide".
//! Those coincidences are now decided exactly (`proofs/tower-sign.md`). Each case must:
//!
//! - be decided;
//! - agree with the law itself at dense rational points of every triangle: each cell's sample
//!   has the cell's mode, every mode met at a random rational point is one of its triangle's
//!   cells, and an uncovered random point has an uncovered cell in its triangle;
//! - for ESCAPES, have p* uncovered under a direct evaluation of the law;
//! - give the same verdict on the same scene scaled, translated, rotated by 90°, reflected and
//!   listed from another vertex (same triangulation and guards, mapped), so no coincidence is
//!   decided by an accident of coordinates or labels.
mod common;

use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Sign};
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::law::strategy::{State, Strategy, Type2};
use vigil::pipeline::Pipeline;
use vigil::scene::Scene;
use vigil::testing::gen::Rng;
use vigil::verify::partition::{cells, Curves};

/// (fixture, ratio, metric) that were refused before.
const CASES: [(&str, i64, i64, Metric); 4] = [
    ("randsimple-40-5.pol", 2, 1, Metric::Geodesic),
    ("randsimple-40-6.pol", 1, 8, Metric::Geodesic),
    ("random-60-19.pol", 2, 1, Metric::Geodesic),
    // An orthogonal 20-gon, refused under the Euclidean metric only.
    ("random-20-10.pol", 2, 1, Metric::Euclidean),
];

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

fn fixture(name: &str) -> Pipeline {
    common::pipeline(format!("tests/fixtures/former-refusals/{name}"))
}

/// The guards' modes at p and whether p's triangle (vertices tv) is covered (SPEC §5.5),
/// evaluated from the law directly.
fn law_at(s: &Strategy, tv: [u32; 3], p: &QPoint) -> (Vec<State>, bool) {
    let mode: Vec<State> = (0..s.guards.len())
        .map(|i| s.placement(i, p).expect("inside P").state)
        .collect();
    let covered = s.guards.iter().zip(&mode).any(|(g, st)| {
        if tv.contains(&(g.segment[0] as u32)) && tv.contains(&(g.segment[1] as u32)) {
            return true;
        }
        match st {
            State::AtV1 => tv.contains(&(g.segment[0] as u32)),
            State::AtV2 => tv.contains(&(g.segment[1] as u32)),
            State::Moving => false,
        }
    });
    (mode, covered)
}

/// The verdict of the scene's own triangulation and guards (default: the DP minimum).
fn verdict(p: &Pipeline, r: &Rational, m: Metric) -> (bool, Vec<[usize; 2]>, Vec<[u32; 2]>) {
    let tri = p.tri();
    let s = p.law(r, m, Type2::Exact).unwrap();
    let v = p.verdict(&s).unwrap_or_else(|e| panic!("not decided: {e}"));
    if let Some(ce) = &v.counterexample {
        let tv = tri.triangles()[ce.triangle];
        assert!(!law_at(&s, tv, &ce.point).1, "p* covered under the law");
    }
    (
        v.tracked(),
        p.deployment.guards.clone(),
        tri.diagonals().to_vec(),
    )
}

#[test]
fn former_refusals_are_decided_and_agree_with_the_law_at_dense_points() {
    let mut rng = Rng(18);
    for (name, rn, rd, m) in CASES {
        let p = fixture(name);
        let r = q(rn, rd);
        let tri = p.tri();
        let pts = common::vertices(p.scene());
        let s = p.law(&r, m, Type2::Exact).unwrap();
        let curves = Curves::of(&s, tri);
        let mut checked = 0;
        for (t, &tv) in tri.triangles().iter().enumerate() {
            let list = cells(&s, tri, &curves, t)
                .unwrap_or_else(|e| panic!("{name} r = {r}, triangle {t}: {e}"));
            assert!(!list.is_empty());
            let corner: Vec<&QPoint> = tv.iter().map(|&v| &pts[v as usize]).collect();
            for cell in &list {
                for k in 0..3 {
                    assert_eq!(
                        orient2d_rational(corner[k], corner[(k + 1) % 3], &cell.sample),
                        Sign::Positive
                    );
                }
                assert_eq!(
                    law_at(&s, tv, &cell.sample),
                    (cell.mode.clone(), cell.covered),
                    "{name} r = {r}, triangle {t}: a cell's sample disagrees with the law"
                );
            }
            for _ in 0..60 {
                let w = [rng.range(1, 60), rng.range(1, 60), rng.range(1, 60)];
                let sum = w[0] + w[1] + w[2];
                let co = |k: usize| (0..3).fold(q(0, 1), |a, m| a + &corner[m][k] * q(w[m], sum));
                let p = [co(0), co(1)];
                let (mode, covered) = law_at(&s, tv, &p);
                assert!(
                    list.iter().any(|c| c.mode == mode),
                    "{name} r = {r}, triangle {t}: mode {mode:?} at {p:?} in no cell"
                );
                if !covered {
                    assert!(list.iter().any(|c| !c.covered), "{name}: triangle {t}");
                }
                checked += 1;
            }
        }
        assert!(checked > 0);
        verdict(&p, &r, m);
    }
}

/// The scene as vigil-scene/1 JSON with its vertices mapped by `f`, listed from vertex `shift`
/// on, with the given diagonals and guards (indices mapped the same way).
fn transformed(
    scene: &Scene,
    f: &dyn Fn(&[Rational; 2]) -> [Rational; 2],
    shift: usize,
    diagonals: &[[u32; 2]],
    guards: &[[usize; 2]],
) -> Pipeline {
    let n = scene.polygon.n();
    let new = |v: usize| (v + n - shift) % n;
    let fmt = |x: &Rational| format!("\"{}\"", vigil::exact::rational::format_rational(x));
    let poly: Vec<String> = (0..n)
        .map(|k| {
            let p = f(&scene.polygon.point((k + shift) % n));
            format!("[{}, {}]", fmt(&p[0]), fmt(&p[1]))
        })
        .collect();
    let pairs = |it: Vec<[usize; 2]>| {
        it.iter()
            .map(|[a, b]| format!("[{}, {}]", new(*a), new(*b)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let diags = pairs(
        diagonals
            .iter()
            .map(|d| [d[0] as usize, d[1] as usize])
            .collect(),
    );
    let text = format!(
        "{{\"format\": \"vigil-scene/1\", \"polygon\": [{}], \"triangulation\": [{diags}], \"guards\": [{}]}}",
        poly.join(", "),
        pairs(guards.to_vec())
    );
    common::deployed(common::loaded_json(&text))
}

#[test]
fn former_refusals_keep_their_verdict_under_similarities_and_relabelling() {
    type Map = Box<dyn Fn(&[Rational; 2]) -> [Rational; 2]>;
    let maps: Vec<(&str, Map, usize)> = vec![
        (
            "scaled by 3",
            Box::new(|p| [&p[0] * q(3, 1), &p[1] * q(3, 1)]),
            0,
        ),
        (
            "translated",
            Box::new(|p| [&p[0] + q(5, 7), &p[1] - q(2, 1)]),
            0,
        ),
        ("rotated by 90°", Box::new(|p| [-&p[1], p[0].clone()]), 0),
        ("reflected", Box::new(|p| [-&p[0], p[1].clone()]), 0),
        ("listed from vertex 7", Box::new(|p| p.clone()), 7),
    ];
    for (name, rn, rd, m) in CASES {
        let p = fixture(name);
        let r = q(rn, rd);
        let (want, guards, diagonals) = verdict(&p, &r, m);
        for (how, f, shift) in &maps {
            let other = transformed(p.scene(), f.as_ref(), *shift, &diagonals, &guards);
            assert_eq!(
                verdict(&other, &r, m).0,
                want,
                "{name} at r = {r}: {how} changes the verdict"
            );
        }
    }
}

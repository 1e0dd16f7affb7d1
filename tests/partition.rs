//! `vigil::partition`: slab cells of a triangle with rational samples. Checked against the law
//! itself at random rational points: every sample lies strictly inside its triangle, every
//! mode met at a random point of a triangle is the mode of one of its cells, and an uncovered
//! random point implies an uncovered cell of its triangle (`proofs/open-set.md`).
mod common;
use common::load;
use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Sign};
use vigil::gen::Rng;
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::partition::{cells, Curves, PartitionError};
use vigil::scene::Scene;
use vigil::strategy::{State, Strategy, Type2};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

fn covered_at(s: &Strategy, tv: [u32; 3], p: &QPoint) -> (Vec<State>, bool) {
    let mode: Vec<State> = (0..s.guards.len())
        .map(|i| s.placement(i, p).unwrap().state)
        .collect();
    let covered = s.guards.iter().zip(&mode).any(|(g, st)| {
        let v = match st {
            State::AtV1 => g.segment[0],
            State::AtV2 => g.segment[1],
            State::Moving => return false,
        };
        tv.contains(&(v as u32))
    });
    (mode, covered)
}

/// Returns (cells, random points, uncovered cells, unsupported triangles).
fn check_scene(scene: &Scene, ratios: &[Rational], metric: Metric, rng: &mut Rng) -> [usize; 4] {
    let (tri, c, pts) = common::classified(scene);
    let mut seen = [0usize; 4];
    for r in ratios {
        let s = Strategy::new(&scene.polygon, &tri, &c, r, metric, Type2::Exact).unwrap();
        let curves = Curves::of(&s, &tri);
        for (t, &tv) in tri.triangles().iter().enumerate() {
            let list = match cells(&s, &tri, &curves, t) {
                Ok(l) => l,
                Err(PartitionError::Unsupported { .. }) => {
                    seen[3] += 1;
                    continue;
                }
                Err(e) => panic!("{e}"),
            };
            assert!(!list.is_empty(), "triangle {t} without a cell");
            let corner: Vec<&QPoint> = tv.iter().map(|&v| &pts[v as usize]).collect();
            for cell in &list {
                for k in 0..3 {
                    assert_eq!(
                        orient2d_rational(corner[k], corner[(k + 1) % 3], &cell.sample),
                        Sign::Positive,
                        "sample not strictly inside triangle {t}"
                    );
                }
                let (mode, covered) = covered_at(&s, tv, &cell.sample);
                assert_eq!((&mode, covered), (&cell.mode, cell.covered));
                seen[0] += 1;
                seen[2] += usize::from(!cell.covered);
            }
            for _ in 0..40 {
                let w = [rng.range(1, 40), rng.range(1, 40), rng.range(1, 40)];
                let sum = w[0] + w[1] + w[2];
                let co = |k: usize| (0..3).fold(q(0, 1), |a, m| a + &corner[m][k] * q(w[m], sum));
                let p = [co(0), co(1)];
                let (mode, covered) = covered_at(&s, tv, &p);
                assert!(
                    list.iter().any(|c| c.mode == mode),
                    "r = {r}, triangle {t}: mode {mode:?} at {p:?} in no cell"
                );
                if !covered {
                    assert!(
                        list.iter().any(|c| !c.covered),
                        "r = {r}, triangle {t}: uncovered at {p:?}, every cell covered"
                    );
                }
                seen[1] += 1;
            }
        }
    }
    seen
}

#[test]
fn cells_of_the_figures() {
    let mut rng = Rng(0xce11);
    for f in ["examples/fig3-type1.json", "examples/fig4-type2.json"] {
        let scene = load(f);
        let seen = check_scene(
            &scene,
            &[q(1, 10), q(1, 2), q(1, 1), q(3, 1)],
            Metric::Geodesic,
            &mut rng,
        );
        eprintln!("{f}: {seen:?}");
        assert!(seen[0] > 20 && seen[1] > 100, "{f}: {seen:?}");
    }
}

#[test]
fn cells_of_corpus_polygons() {
    let mut rng = Rng(0xce12);
    let mut total = [0usize; 4];
    for f in [
        "agp2009a-orthorand/random-20-1.pol",
        "agp2009a-simplerand/randsimple-20-3.pol",
        "agp2009a-rvk/randvon-20-2.pol",
        "agp2009a-simplerand/randsimple-40-6.pol",
    ] {
        let scene = load(&format!("../shared/corpus/agplib/{f}"));
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            let seen = check_scene(&scene, &[q(1, 4), q(1, 1)], metric, &mut rng);
            for k in 0..4 {
                total[k] += seen[k];
            }
        }
    }
    eprintln!("corpus: {total:?}");
    assert!(total[0] > 200 && total[2] > 0, "{total:?}");
}

//! `vigil::verify::partition::partition`: regions (cells of one mode united across slabs and
//! triangle edges), their adjacency, and Algorithm 1 on them. Checked by hand on figure 3,
//! against the cell verdict and against the law along random segments on corpus polygons.
mod common;
use common::{data, pipeline};
use vigil::exact::Rational;
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::law::strategy::{State, Strategy, Type2};
use vigil::testing::gen::Rng;
use vigil::verify::partition::{first_uncovered, partition, PartitionError};
use vigil::verify::reach;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// Figure 3 (the hexagon, one type-1 guard on 2–5, D^α = triangle (3,4,5)): the modes are
/// "at the active end" on D^α, "moving" on the band 0 < δ < d_M around it, and "at rest"
/// beyond. Each is connected, so there are exactly three regions, adjacent in a path with
/// "moving" in the middle, at every ratio small enough that the band stops short of vertex 0
/// and 1 (r = 1/10 and 1/4: d_M ≤ 500, and vertices 0, 1 are ≥ 866 from the triangle).
#[test]
fn figure_three_has_three_regions_in_a_path() {
    let pipe = pipeline("examples/fig3-type1.json");
    let tri = pipe.tri();
    for r in [q(1, 10), q(1, 4)] {
        let s = pipe.law(&r, Metric::Geodesic, Type2::Exact).unwrap();
        let p = partition(&s, tri).unwrap();
        p.check().unwrap();
        assert_eq!(p.regions.len(), 3, "r = {r}: {:?}", p.regions);
        let moving: Vec<usize> = (0..3)
            .filter(|&k| p.regions[k].mode == vec![State::Moving])
            .collect();
        assert_eq!(moving.len(), 1);
        let m = moving[0];
        let others: Vec<usize> = (0..3).filter(|&k| k != m).collect();
        assert_eq!(p.graph.adjacency[m], others);
        for &o in &others {
            assert_eq!(p.graph.adjacency[o], vec![m]);
        }
        let f = reach::fixpoint(&p.graph);
        reach::check(&p.graph, &f).unwrap();
        assert_eq!(f.iterations, 0, "figure 3 tracks at r = {r}");
    }
}

/// The law's mode at a rational point.
fn mode_at(s: &Strategy, p: &QPoint) -> Vec<State> {
    (0..s.guards.len())
        .map(|i| s.placement(i, p).unwrap().state)
        .collect()
}

/// On corpus polygons in both metrics and at several ratios: the construction's sanity
/// checks, Algorithm 1's agreement with the cells (W* empty iff a cell is uncovered, each
/// region removed at 1 + its distance), and, along random segments inside triangles sampled
/// at 48 rational points, every change of mode between consecutive samples is between modes
/// of two adjacent regions, or through a region with a third mode in between.
#[test]
fn regions_of_corpus_polygons() {
    let mut rng = Rng(0x4e61);
    let (mut n_regions, mut n_changes, mut escapes) = (0, 0, 0);
    for f in [
        "agp2009a-orthorand/random-20-1.pol",
        "agp2009a-simplerand/randsimple-20-3.pol",
        "agp2009a-rvk/randvon-20-2.pol",
        "agp2009a-simplerand/randsimple-40-6.pol",
        "agp2009a-orthorand/random-60-3.pol",
    ] {
        let pipe = pipeline(data(&format!("agplib/{f}")));
        let tri = pipe.tri();
        let pts = common::vertices(pipe.scene());
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            for r in [q(1, 8), q(1, 2), q(2, 1)] {
                let s = pipe.law(&r, metric, Type2::Exact).unwrap();
                let t0 = std::time::Instant::now();
                let p = match partition(&s, tri) {
                    Ok(p) => p,
                    Err(
                        PartitionError::Unsupported { .. }
                        | PartitionError::NearlyCoincident { .. }
                        | PartitionError::TooThin { .. },
                    ) => continue,
                    Err(e) => panic!("{f}: {e}"),
                };
                p.check().unwrap();
                eprintln!(
                    "{f} {metric:?} {r}: partition {:?}, {} cells {} regions",
                    t0.elapsed(),
                    p.cells.len(),
                    p.regions.len()
                );
                let fx = reach::fixpoint(&p.graph);
                reach::check(&p.graph, &fx).unwrap();
                let verdict = first_uncovered(&s, tri).unwrap();
                assert_eq!(verdict.is_some(), p.first_uncovered().is_some());
                assert_eq!(verdict.is_some(), fx.invariant().next().is_none());
                escapes += usize::from(verdict.is_some());
                n_regions += p.regions.len();
                // Modes met along segments.
                let modes_adjacent = |a: &Vec<State>, b: &Vec<State>| {
                    p.regions.iter().enumerate().any(|(i, ri)| {
                        ri.mode == *a
                            && p.graph.adjacency[i].iter().any(|&k| {
                                p.regions[k].mode == *b
                                    || p.graph.adjacency[k]
                                        .iter()
                                        .any(|&m| p.regions[m].mode == *b)
                            })
                    })
                };
                for _ in 0..12 {
                    let t = rng.range(0, tri.triangles().len() as i64 - 1) as usize;
                    let tv = tri.triangles()[t];
                    let corner: Vec<&QPoint> = tv.iter().map(|&v| &pts[v as usize]).collect();
                    let mut point = || {
                        let w = [rng.range(1, 40), rng.range(1, 40), rng.range(1, 40)];
                        let sum = w[0] + w[1] + w[2];
                        let co = |k: usize| {
                            (0..3).fold(q(0, 1), |a, m| a + &corner[m][k] * q(w[m], sum))
                        };
                        [co(0), co(1)]
                    };
                    let (a, b) = (point(), point());
                    let mut last = mode_at(&s, &a);
                    for k in 1..=48 {
                        let u = q(k, 48);
                        let x: QPoint = [0, 1].map(|d| &a[d] + (&b[d] - &a[d]) * &u);
                        let m = mode_at(&s, &x);
                        if m != last {
                            n_changes += 1;
                            assert!(
                                modes_adjacent(&last, &m),
                                "{f} {metric:?} r = {r}: {last:?} -> {m:?} between adjacent samples, no such regions"
                            );
                            last = m;
                        }
                    }
                }
            }
        }
    }
    eprintln!("regions {n_regions}, mode changes {n_changes}, escapes {escapes}");
    assert!(n_regions > 50 && n_changes > 10 && escapes > 0);
}

//! `vigil::verify::partition`: slab cells of a triangle with rational samples. Checked against the law
//! itself at random rational points: every sample lies strictly inside its triangle, every
//! mode met at a random point of a triangle is the mode of one of its cells, and an uncovered
//! random point implies an uncovered cell of its triangle (`proofs/open-set.md`).
mod common;
use common::{data, pipeline};
use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Sign};
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::law::strategy::{State, Strategy, Type2};
use vigil::pipeline::Pipeline;
use vigil::testing::gen::Rng;
use vigil::verify::partition::{cells, Curves, PartitionError};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

fn covered_at(s: &Strategy, tv: [u32; 3], p: &QPoint) -> (Vec<State>, bool) {
    let mode: Vec<State> = (0..s.guards.len())
        .map(|i| s.placement(i, p).unwrap().state)
        .collect();
    // SPEC §5.5: on h_i covers the triangles having h_i as an edge, whatever the state.
    let covered = s.guards.iter().zip(&mode).any(|(g, st)| {
        if tv.contains(&(g.segment[0] as u32)) && tv.contains(&(g.segment[1] as u32)) {
            return true;
        }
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
fn check_scene(p: &Pipeline, ratios: &[Rational], metric: Metric, rng: &mut Rng) -> [usize; 4] {
    let tri = p.tri();
    let pts = common::vertices(p.scene());
    let mut seen = [0usize; 4];
    for r in ratios {
        let s = p.law(r, metric, Type2::Exact).unwrap();
        let curves = Curves::of(&s, tri);
        for (t, &tv) in tri.triangles().iter().enumerate() {
            let list = match cells(&s, tri, &curves, t) {
                Ok(l) => l,
                Err(
                    PartitionError::Unsupported { .. }
                    | PartitionError::NearlyCoincident { .. }
                    | PartitionError::TooThin { .. },
                ) => {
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
        let p = pipeline(f);
        let seen = check_scene(
            &p,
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
        let p = pipeline(data(&format!("agplib/{f}")));
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            let seen = check_scene(&p, &[q(1, 4), q(1, 1)], metric, &mut rng);
            for k in 0..4 {
                total[k] += seen[k];
            }
        }
    }
    eprintln!("corpus: {total:?}");
    assert!(total[0] > 200 && total[2] > 0, "{total:?}");
}

/// Polygons whose type-2 guards get atoms, in both metrics. A type-2 guard's frontier ∂B_t is
/// not a curve of its own: it runs on its co-coverers' level sets (`proofs/open-set.md` §2a),
/// and cells inherit the other guards' states. Every cell's mode is checked against the law
/// at its sample (`check_scene`), and the test asserts that inside some atom's triangle the
/// type-2 guard is at v_α in one cell and not in another: the inherited frontier is crossed.
#[test]
fn cells_of_polygons_with_atoms() {
    let mut rng = Rng(0xa7035);
    let mut split = 0usize;
    for f in [
        "agp2009a-orthorand/random-20-18.pol",
        "agp2009a-rvk/randvon-20-17.pol",
        "agp2009a-simplerand/randsimple-40-6.pol",
        "agp2009a-rvk/randvon-40-14.pol",
    ] {
        let p = pipeline(data(&format!("agplib/{f}")));
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            let seen = check_scene(&p, &[q(1, 2)], metric, &mut rng);
            assert_eq!(seen[3], 0, "{f} {metric:?}: {seen:?}");
            let tri = p.tri();
            let s = p.law(&q(1, 2), metric, Type2::Exact).unwrap();
            let curves = Curves::of(&s, tri);
            for (i, g) in s.guards.iter().enumerate() {
                let Some(alpha) = g.active else { continue };
                let at = if alpha == g.segment[0] {
                    State::AtV1
                } else {
                    State::AtV2
                };
                for a in &g.atoms {
                    let list = cells(&s, tri, &curves, a.atom.triangle).unwrap();
                    let on = list.iter().filter(|c| c.mode[i] == at).count();
                    split += usize::from(on > 0 && on < list.len());
                }
            }
        }
    }
    assert!(
        split > 0,
        "no atom triangle where a type-2 guard's state changes"
    );
}

/// The cell verdict is monotone in r (SPEC §8): escaping at r1 and tracking at some r2 > r1
/// never happens, on corpus polygons over a ladder of ratios, in both metrics. A witness is
/// re-checked by the law: no guard at a vertex of its triangle.
#[test]
fn the_cell_verdict_is_monotone_in_r() {
    let ladder = [
        q(1, 16),
        q(1, 8),
        q(1, 4),
        q(1, 2),
        q(1, 1),
        q(2, 1),
        q(4, 1),
    ];
    let mut outcomes = [0usize; 3]; // tracked, escapes, unsupported
    for f in [
        "agp2009a-orthorand/random-20-1.pol",
        "agp2009a-orthorand/random-20-5.pol",
        "agp2009a-simplerand/randsimple-20-3.pol",
        "agp2009a-rvk/randvon-20-2.pol",
        "agp2009a-simplerand/randsimple-40-6.pol",
    ] {
        let p = pipeline(data(&format!("agplib/{f}")));
        let tri = p.tri();
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            let mut escaped_at: Option<Rational> = None;
            for r in &ladder {
                let s = p.law(r, metric, Type2::Exact).unwrap();
                match vigil::verify::partition::first_uncovered(&s, tri) {
                    Ok(None) => {
                        assert!(
                            escaped_at.is_none(),
                            "{f} {metric:?}: escapes at {escaped_at:?}, tracks at {r}"
                        );
                        outcomes[0] += 1;
                    }
                    Ok(Some(cell)) => {
                        let tv = tri.triangles()[cell.triangle];
                        let (_, covered) = covered_at(&s, tv, &cell.sample);
                        assert!(!covered, "{f}: the witness is covered");
                        escaped_at.get_or_insert(r.clone());
                        outcomes[1] += 1;
                    }
                    Err(
                        PartitionError::Unsupported { .. }
                        | PartitionError::NearlyCoincident { .. }
                        | PartitionError::TooThin { .. },
                    ) => outcomes[2] += 1,
                    Err(e) => panic!("{f}: {e}"),
                }
            }
        }
    }
    eprintln!("tracked / escapes / unsupported: {outcomes:?}");
    assert!(outcomes[1] > 0, "{outcomes:?}");
}

/// Figure 3 by hand: the hexagon (±1000, 0), (±500, ±866) with one two-sided guard on the
/// diagonal 2–5. Triangles (0,2,5) and (2,3,5) have h as an edge (always covered), (3,4,5) is
/// D^α (the guard stands at 5 there), and (0,1,2) is covered only from 2, i.e. where δ >= d_M.
/// So the guards track iff dist((0,1,2), (3,4,5)) >= r|h|. The triangles' facing edges 0–2 and
/// 3–5 are parallel, on 866x + 1500y = ±866000, so the distance is D = 1732000/√2999956, and
/// |h|² = 1000² + 1732² = 3999824: tracked iff r² <= D²/|h|² = 1732000²/(2999956·3999824).
/// Rationals just below and above that threshold (1e-6 apart, checked exactly here) must give
/// TRACKED and ESCAPES, in both metrics (the hexagon is convex).
#[test]
fn figure_three_verdict_by_hand() {
    let p = pipeline("examples/fig3-type1.json");
    let tri = p.tri();
    let crit2 = q(1_732_000, 1) * q(1_732_000, 1) / (q(2_999_956, 1) * q(3_999_824, 1));
    let approx = (1_732_000f64 / 2_999_956f64.sqrt()) / 3_999_824f64.sqrt();
    let lo = q((approx * 1e6).floor() as i64, 1_000_000);
    let hi = &lo + q(1, 1_000_000);
    assert!(
        &lo * &lo < crit2 && crit2 < &hi * &hi,
        "the bracket is right"
    );
    for metric in [Metric::Geodesic, Metric::Euclidean] {
        for (r, tracked) in [
            (lo.clone(), true),
            (hi.clone(), false),
            (q(1, 10), true),
            (q(1, 1), false),
        ] {
            let s = p.law(&r, metric, Type2::Exact).unwrap();
            let got = vigil::verify::partition::first_uncovered(&s, tri).unwrap();
            assert_eq!(got.is_none(), tracked, "r = {r}, {metric:?}");
            if let Some(cell) = got {
                // The witness lies in (0,1,2), where the guard is not at 2.
                let tv = tri.triangles()[cell.triangle];
                let mut sorted = tv;
                sorted.sort_unstable();
                assert_eq!(sorted, [0, 1, 2], "r = {r}: witness in {tv:?}");
            }
        }
    }
}

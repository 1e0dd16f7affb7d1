//! Property tests: random simple polygons of several families, with collinear vertices and
//! huge, tiny and non-dyadic coordinates, validate and triangulate exactly by every path.

mod common;

use num_bigint::BigInt;
use proptest::prelude::*;
use vigil::exact::predicates::RationalPoints;
use vigil::exact::Rational;
use vigil::geom::triangulate::{from_diagonals, triangulate, Triangulator};
use vigil::geom::validate::{validate_ring, validate_ring_brute_force};
use vigil::geom::Polygon;
use vigil::limits::Limits;
use vigil::testing::gen::{self, Rng, Transform};

fn pow(b: i64, e: u32) -> BigInt {
    num_traits::pow(BigInt::from(b), e as usize)
}

/// (family, size, seed) -> integer polygon.
fn base(family: u8, size: usize, seed: u64) -> Vec<[i64; 2]> {
    let mut rng = Rng(seed);
    match family % 4 {
        0 => gen::star(size, 1 + (seed % 1000) as i64, &mut rng),
        1 => gen::skyline(size / 2 + 1, 2 + (seed % 7) as i64, &mut rng),
        2 => gen::comb(size / 4 + 1),
        _ => gen::space_partition(size, 3 + (seed % 200) as i64, &mut rng),
    }
}

fn transform(kind: u8, k: u32) -> Transform {
    let mut t = Transform::identity();
    match kind % 7 {
        0 => {}
        1 => t.scale = Rational::new(BigInt::from(1), BigInt::from(1) << (k % 120)), // tiny dyadic
        2 => t.scale = Rational::from_integer(BigInt::from(1) << (k % 200)),         // huge dyadic
        3 => t.scale = Rational::new(BigInt::from(1), pow(10, k % 40)),              // decimals
        4 => {
            // Far from the origin: coordinates of 10^25 + small.
            t.shift = [
                Rational::from_integer(pow(10, 25)),
                Rational::from_integer(-pow(7, 30)),
            ];
        }
        5 => {
            // Beyond 2^126: big-integer coordinates.
            t.shift = [
                Rational::from_integer(pow(10, 40))
                    + Rational::new(BigInt::from(1), BigInt::from(3)),
                Rational::from_integer(-pow(10, 39)),
            ];
        }
        _ => {
            t.scale = Rational::new(BigInt::from(2), BigInt::from(3));
            t.shift = [
                Rational::new(BigInt::from(1), BigInt::from(7)),
                Rational::from_integer(BigInt::from(5)),
            ];
        }
    }
    t
}

fn polygon(
    family: u8,
    size: usize,
    seed: u64,
    tk: u8,
    k: u32,
    mids: usize,
) -> (Vec<[Rational; 2]>, Polygon) {
    let mut rng = Rng(seed ^ 0x5555);
    let mut v = base(family, size, seed);
    if mids > 0 {
        v = gen::with_midpoints(&v, mids, &mut rng);
    }
    let q = transform(tk, k).apply(&v);
    let p = Polygon::new(&gen::to_nums(&q), &Limits::default())
        .unwrap_or_else(|e| panic!("generated polygon refused: {e:?} {v:?}"));
    (q, p)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn generated_polygons_validate_and_triangulate(
        family in 0u8..4, size in 4usize..120, seed in any::<u64>(),
        tk in 0u8..7, k in 0u32..400, mids in 0usize..6,
    ) {
        let (q, p) = polygon(family, size, seed, tk, k, mids);
        if q.len() <= 80 {
            prop_assert!(validate_ring_brute_force(&RationalPoints(&q)).is_ok());
        }
        for how in [Triangulator::Auto, Triangulator::Monotone] {
            let t = triangulate(&p, how).map_err(|e| TestCaseError::fail(format!("{how:?}: {e}")))?;
            common::assert_valid_triangulation(&p, &t);
            // The same diagonals, given back as the scene's triangulation, validate and
            // reproduce the same triangles.
            let d: Vec<[usize; 2]> = t.diagonals().iter().map(|d| [d[0] as usize, d[1] as usize]).collect();
            let g = from_diagonals(&p, &d).map_err(|e| TestCaseError::fail(format!("{e}")))?;
            prop_assert_eq!(g.triangles(), t.triangles());
        }
    }

    #[test]
    fn reversing_the_ring_keeps_the_polygon(
        family in 0u8..4, size in 4usize..60, seed in any::<u64>(), tk in 0u8..7, k in 0u32..100,
    ) {
        let (q, p) = polygon(family, size, seed, tk, k, 1);
        let mut r = q.clone();
        r.reverse();
        let pr = Polygon::new(&gen::to_nums(&r), &Limits::default()).unwrap();
        prop_assert_ne!(p.input_orientation(), pr.input_orientation());
        prop_assert_eq!(p.twice_area(), pr.twice_area());
        let t = triangulate(&pr, Triangulator::Monotone).unwrap();
        common::assert_valid_triangulation(&pr, &t);
    }

    #[test]
    fn sweep_agrees_with_brute_force(pts in proptest::collection::vec((0i64..5, 0i64..5), 4..9)) {
        let q: Vec<[Rational; 2]> = pts.iter().map(|&(x, y)| [Rational::from_integer(x.into()), Rational::from_integer(y.into())]).collect();
        let p = RationalPoints(&q);
        let fast = validate_ring(&p, |_| String::new()).is_ok();
        let slow = validate_ring_brute_force(&p).is_ok();
        prop_assert_eq!(fast, slow);
    }

    #[test]
    fn non_simple_generated_rings_are_refused(
        family in 0u8..4, size in 6usize..60, seed in any::<u64>(), swap in any::<usize>(),
    ) {
        // Swap two vertices of a simple polygon: often self-intersecting, sometimes still
        // simple; the sweep must agree with the brute force either way.
        let mut v = base(family, size, seed);
        let n = v.len();
        let (i, j) = (swap % n, (swap / n) % n);
        v.swap(i, j);
        let q = Transform::identity().apply(&v);
        let fast = validate_ring(&RationalPoints(&q), |_| String::new()).is_ok();
        let slow = validate_ring_brute_force(&RationalPoints(&q)).is_ok();
        prop_assert_eq!(fast, slow, "{:?}", v);
    }
}

#[test]
fn comb_of_k_teeth_has_4k_vertices() {
    for k in 1..20 {
        let v = gen::comb(k);
        assert_eq!(v.len(), 4 * k);
        let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        common::assert_valid_triangulation(&p, &triangulate(&p, Triangulator::Auto).unwrap());
    }
}

#[test]
fn large_generated_polygons() {
    // O(n log n) paths on 10^4..10^5 vertices, both triangulators.
    let mut rng = Rng(42);
    let v = gen::star(100_000, 1 << 30, &mut rng);
    let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let t = triangulate(&p, Triangulator::Auto).unwrap();
    assert_eq!(t.triangles().len(), p.n() - 2);
    let t = triangulate(&p, Triangulator::Monotone).unwrap();
    assert_eq!(t.triangles().len(), p.n() - 2);
    let v = gen::comb(25_000);
    let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let t = triangulate(&p, Triangulator::Monotone).unwrap();
    common::assert_valid_triangulation(&p, &t);
    let v = gen::space_partition(20_000, 1 << 40, &mut rng);
    let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    common::assert_valid_triangulation(&p, &triangulate(&p, Triangulator::Monotone).unwrap());
}

#[test]
fn transforms_reach_every_representation() {
    use vigil::geom::coords::Representation::*;
    let v = gen::comb(3);
    let rep = |tk: u8, k: u32| {
        let q = transform(tk, k).apply(&v);
        Polygon::new(&gen::to_nums(&q), &Limits::default())
            .unwrap()
            .representation()
    };
    assert_eq!(rep(0, 0), ExactDouble);
    assert_eq!(rep(1, 90), ExactDouble);
    assert_eq!(rep(2, 150), ExactDouble);
    assert_eq!(rep(4, 0), Int128);
    assert_eq!(rep(5, 0), BigInteger);
}

/// Every interior edge of `t` is locally Delaunay: the opposite vertex is not strictly inside
/// the circle of the triangle on the other side.
fn assert_locally_delaunay(p: &Polygon, t: &vigil::geom::Triangulation) {
    use vigil::exact::predicates::ExactPoints;
    let tris = t.triangles();
    vigil::with_points!(p.coords(), pts => {
        for (i, tr) in tris.iter().enumerate() {
            for (k, &u) in t.neighbors(i).iter().enumerate() {
                if u == u32::MAX {
                    continue;
                }
                let (a, b) = (tr[k], tr[(k + 1) % 3]);
                let c = tr[(k + 2) % 3];
                let d = *tris[u as usize].iter().find(|&&x| x != a && x != b).unwrap();
                assert_ne!(
                    pts.incircle(a as usize, b as usize, c as usize, d as usize),
                    vigil::exact::Sign::Positive,
                    "edge {a}-{b} is not locally Delaunay"
                );
            }
        }
    });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn vigil_cdt_is_delaunay_and_matches_spade(
        family in 0u8..4, size in 4usize..150, seed in any::<u64>(), tk in 0u8..7, k in 0u32..300,
    ) {
        let (_, p) = polygon(family, size, seed, tk, k, 0);
        let ours = triangulate(&p, Triangulator::Cdt).unwrap();
        common::assert_valid_triangulation(&p, &ours);
        assert_locally_delaunay(&p, &ours);
        if p.is_exact_double() {
            let theirs = triangulate(&p, Triangulator::Spade).unwrap();
            assert_locally_delaunay(&p, &theirs);
            // Without four cocircular vertices the CDT is unique: both must agree exactly.
            if family == 0 || family == 3 {
                let cocircular = has_cocircular_quad(&p, &theirs);
                if !cocircular {
                    prop_assert_eq!(ours.triangles(), theirs.triangles());
                }
            }
        }
    }
}

/// Does some interior edge have its four vertices on one circle (a tie in the CDT)?
fn has_cocircular_quad(p: &Polygon, t: &vigil::geom::Triangulation) -> bool {
    use vigil::exact::predicates::ExactPoints;
    let tris = t.triangles();
    vigil::with_points!(p.coords(), pts => {
        tris.iter().enumerate().any(|(i, tr)| {
            t.neighbors(i).iter().enumerate().any(|(k, &u)| {
                if u == u32::MAX {
                    return false;
                }
                let (a, b, c) = (tr[k], tr[(k + 1) % 3], tr[(k + 2) % 3]);
                let d = *tris[u as usize].iter().find(|&&x| x != a && x != b).unwrap();
                pts.incircle(a as usize, b as usize, c as usize, d as usize) == vigil::exact::Sign::Zero
            })
        })
    })
}

#[test]
fn vigil_cdt_on_large_inputs_matches_spade() {
    let mut rng = Rng(9);
    let v = gen::space_partition(20_000, 1 << 40, &mut rng);
    let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let ours = triangulate(&p, Triangulator::Cdt).unwrap();
    let theirs = triangulate(&p, Triangulator::Spade).unwrap();
    assert!(!has_cocircular_quad(&p, &theirs));
    assert_eq!(ours.triangles(), theirs.triangles());
}

/// A regression found by the CDT property test: the space-partition generator could return a
/// triangle (points on the splitting line are dropped); it now always gives >= 4 vertices.
#[test]
fn space_partition_never_returns_a_triangle() {
    for seed in 0..2000u64 {
        let mut rng = Rng(seed);
        let n = 4 + (seed % 3) as usize;
        let v = gen::space_partition(n, 3 + (seed % 200) as i64, &mut rng);
        assert!(v.len() >= 4, "seed {seed}: {v:?}");
    }
}

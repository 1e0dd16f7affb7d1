//! Unit tests of point location through `TriangleIndex`, in their own file so the module holds
//! only library code.

use super::*;
use crate::geom::triangulate::{triangulate, Triangulator};
use crate::limits::Limits;
use crate::testing::gen;

/// Point location through the grid agrees with the linear scan it replaced (the first
/// closed triangle in list order), at vertices, edge points, centroids, random points in
/// and around P, on the shared list and on a reordered one (which gets its own index).
#[test]
fn grid_location_agrees_with_the_linear_scan() {
    let mut rng = gen::Rng(0x10ca7e);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let mut located = 0;
    for round in 0..12 {
        let v = match round % 3 {
            0 => gen::star(20 + 7 * round, 60, &mut rng),
            1 => gen::comb(4 + round),
            _ => gen::space_partition(30 + 5 * round, 50, &mut rng),
        };
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = triangulate(&poly, Triangulator::Auto).unwrap();
        let points = Vertices::of(&poly);
        let shared = points.triangle_index(tri.triangles());
        assert!(Arc::ptr_eq(
            &shared,
            &points.triangle_index(tri.triangles())
        ));
        let mut reordered = tri.triangles().to_vec();
        reordered.reverse();
        let own = points.triangle_index(&reordered);
        assert!(!Arc::ptr_eq(&shared, &own));
        let mut queries: Vec<QPoint> = Vec::new();
        for t in tri.triangles() {
            let [a, b, c] = t.map(|i| points[i as usize].clone());
            let mid =
                |x: &QPoint, y: &QPoint| [(&x[0] + &y[0]) / q(2, 1), (&x[1] + &y[1]) / q(2, 1)];
            queries.push(mid(&a, &b));
            queries.push([
                (&a[0] + &b[0] + &c[0]) / q(3, 1),
                (&a[1] + &b[1] + &c[1]) / q(3, 1),
            ]);
            queries.push(a);
        }
        for _ in 0..300 {
            queries.push([q(rng.range(-900, 900), 7), q(rng.range(-900, 900), 7)]);
        }
        for list in [&shared, &own] {
            for p in &queries {
                let scan = list.iter().position(|t| points.contains(*t, p));
                assert_eq!(list.locate(&points, p), scan, "{p:?}");
                let odd = |t: usize| t % 2 == 1;
                let scan_odd = list
                    .iter()
                    .enumerate()
                    .any(|(t, tv)| odd(t) && points.contains(*tv, p));
                assert_eq!(list.any_holding(&points, p, odd), scan_odd);
                located += usize::from(scan.is_some());
            }
        }
    }
    assert!(located > 3000, "{located}");
}

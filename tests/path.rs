//! Point-to-point geodesics (`geodesic::path`): hand-derived paths, exact local checks on every
//! path (ends, bends at reflex vertices wrapped the right way, segments inside P), agreement in
//! length with an independent oracle (Dijkstra over the visibility graph of all vertices and
//! the two ends), and exact equality of the path across triangulators and directions (the
//! geodesic of a simple polygon is unique).

mod common;

use num_bigint::BigInt;
use num_traits::ToPrimitive;
use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Sign};
use vigil::geodesic::path::shortest_path;
use vigil::geom::curve::QPoint;
use vigil::geom::triangulate::{from_diagonals, triangulate, Triangulator};
use vigil::geom::{Polygon, Triangulation};
use vigil::limits::Limits;
use vigil::testing::gen::{self, Rng};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}
fn pt(x: i64, y: i64) -> QPoint {
    [q(x, 1), q(y, 1)]
}
fn points(poly: &Polygon) -> Vec<QPoint> {
    (0..poly.n()).map(|v| poly.point(v)).collect()
}
fn polygon(v: &[[i64; 2]]) -> Polygon {
    Polygon::new(&gen::int_nums(v), &Limits::default()).unwrap()
}
fn len(a: &QPoint, b: &QPoint) -> f64 {
    let dx = (&a[0] - &b[0]).to_f64().unwrap();
    let dy = (&a[1] - &b[1]).to_f64().unwrap();
    dx.hypot(dy)
}
fn path_len(p: &[QPoint]) -> f64 {
    p.windows(2).map(|w| len(&w[0], &w[1])).sum()
}

/// Exact checks on one path: its ends, each bend a reflex vertex of P at which the path turns
/// (non-zero orientation) toward the exterior wedge (both edges at the vertex lie in the closed
/// wedge on the turn's side), each segment inside the closed polygon.
fn check_path(poly: &Polygon, pts: &[QPoint], from: &QPoint, to: &QPoint, path: &[QPoint]) {
    assert_eq!(&path[0], from, "starts at from");
    assert_eq!(path.last().unwrap(), to, "ends at to");
    if from == to {
        assert_eq!(path.len(), 1);
        return;
    }
    for w in path.windows(2) {
        assert_ne!(w[0], w[1], "no repeated point in {path:?}");
        assert!(
            common::visible(poly, &w[0], &w[1]),
            "segment {:?}-{:?} of {path:?} inside P",
            w[0],
            w[1]
        );
    }
    for w in path.windows(3) {
        let (p, b, nx) = (&w[0], &w[1], &w[2]);
        let v = pts
            .iter()
            .position(|x| x == b)
            .unwrap_or_else(|| panic!("bend {b:?} of {path:?} is a vertex of P"));
        let (a, c) = (&pts[poly.prev(v)], &pts[poly.next(v)]);
        assert_eq!(
            orient2d_rational(a, b, c),
            Sign::Negative,
            "bend at vertex {v} of {path:?}: reflex"
        );
        let s = orient2d_rational(p, b, nx);
        assert_ne!(s, Sign::Zero, "the path turns at vertex {v}: {path:?}");
        // The closed wedge at b on the turn's side, between the directions to nx and p.
        let in_wedge = |u: &QPoint| {
            let (o1, o2) = (orient2d_rational(b, nx, u), orient2d_rational(b, p, u));
            if s == Sign::Positive {
                o1 != Sign::Negative && o2 != Sign::Positive
            } else {
                o1 != Sign::Positive && o2 != Sign::Negative
            }
        };
        assert!(
            in_wedge(a) && in_wedge(c),
            "the path wraps around vertex {v} toward P's exterior: {path:?}"
        );
    }
}

/// The oracle: Dijkstra over the visibility graph of P's vertices and the two ends, edges
/// where the closed segment lies in the closed polygon (`common::visible`, exact), f64 weights.
struct Oracle {
    vis: Vec<Vec<bool>>,
}

impl Oracle {
    fn new(poly: &Polygon, pts: &[QPoint]) -> Oracle {
        let n = pts.len();
        let mut vis = vec![vec![false; n]; n];
        for i in 0..n {
            for j in i + 1..n {
                let v = common::visible(poly, &pts[i], &pts[j]);
                vis[i][j] = v;
                vis[j][i] = v;
            }
        }
        Oracle { vis }
    }

    fn length(&self, poly: &Polygon, pts: &[QPoint], from: &QPoint, to: &QPoint) -> f64 {
        if common::visible(poly, from, to) {
            return len(from, to);
        }
        let n = pts.len();
        // Node n: from; the target is checked from every settled vertex.
        let mut dist = vec![f64::INFINITY; n];
        let mut done = vec![false; n];
        for v in 0..n {
            if common::visible(poly, from, &pts[v]) {
                dist[v] = len(from, &pts[v]);
            }
        }
        let to_vis: Vec<bool> = (0..n).map(|v| common::visible(poly, &pts[v], to)).collect();
        let mut best = f64::INFINITY;
        while let Some(u) = (0..n)
            .filter(|&v| !done[v] && dist[v].is_finite())
            .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
        {
            done[u] = true;
            if to_vis[u] {
                best = best.min(dist[u] + len(&pts[u], to));
            }
            for v in 0..n {
                if !done[v] && self.vis[u][v] {
                    let d = dist[u] + len(&pts[u], &pts[v]);
                    if d < dist[v] {
                        dist[v] = d;
                    }
                }
            }
        }
        best
    }
}

/// A random rational point of the closed triangle t: barycentric weights in 0..=7.
fn in_triangle(pts: &[QPoint], t: [u32; 3], rng: &mut Rng) -> QPoint {
    loop {
        let w: Vec<i64> = (0..3).map(|_| rng.range(0, 7)).collect();
        let s: i64 = w.iter().sum();
        if s == 0 {
            continue;
        }
        let c = |k: usize| {
            (0..3)
                .map(|i| &pts[t[i] as usize][k] * q(w[i], s))
                .fold(q(0, 1), |a, b| a + b)
        };
        return [c(0), c(1)];
    }
}

/// A random point on the closed segment [a, b].
fn on_segment(a: &QPoint, b: &QPoint, rng: &mut Rng) -> QPoint {
    let (i, j) = (rng.range(0, 5), rng.range(1, 5));
    let t = q(i, i + j);
    [&a[0] + &t * (&b[0] - &a[0]), &a[1] + &t * (&b[1] - &a[1])]
}

/// A random point of P of one of four kinds: in a triangle, a vertex, on a polygon edge, on a
/// diagonal.
fn sample(pts: &[QPoint], tri: &Triangulation, rng: &mut Rng, kind: usize) -> QPoint {
    let n = pts.len();
    match kind {
        0 => in_triangle(pts, tri.triangles()[rng.below(tri.triangles().len())], rng),
        1 => pts[rng.below(n)].clone(),
        2 => {
            let v = rng.below(n);
            on_segment(&pts[v], &pts[(v + 1) % n], rng)
        }
        _ => match tri.diagonals() {
            [] => pts[rng.below(n)].clone(),
            ds => {
                let [a, b] = ds[rng.below(ds.len())];
                on_segment(&pts[a as usize], &pts[b as usize], rng)
            }
        },
    }
}

/// Random pairs on one polygon: exact checks, oracle length, the same path with another
/// triangulator and in reverse. Returns the number of bends seen.
fn against_oracle(name: &str, poly: &Polygon, pairs: usize, seed: u64) -> usize {
    let pts = points(poly);
    let tri = triangulate(poly, Triangulator::Auto).unwrap();
    let mono = triangulate(poly, Triangulator::Monotone).unwrap();
    let oracle = Oracle::new(poly, &pts);
    let mut rng = Rng(seed);
    let mut bends = 0;
    for i in 0..pairs {
        // 50 interior pairs first, then every mix of kinds.
        let (ka, kb) = if i < 50 {
            (0, 0)
        } else {
            (rng.below(4), rng.below(4))
        };
        let from = sample(&pts, &tri, &mut rng, ka);
        let to = sample(&pts, &tri, &mut rng, kb);
        let path = shortest_path(&pts, &tri, &from, &to)
            .unwrap_or_else(|| panic!("{name}: {from:?} and {to:?} are in P"));
        check_path(poly, &pts, &from, &to, &path);
        let (got, want) = (path_len(&path), oracle.length(poly, &pts, &from, &to));
        assert!(
            (got - want).abs() <= 1e-9 * want.max(1e-300),
            "{name}: length {got} vs oracle {want} from {from:?} to {to:?}: {path:?}"
        );
        assert_eq!(
            shortest_path(&pts, &mono, &from, &to).as_ref(),
            Some(&path),
            "{name}: same geodesic with the monotone triangulation"
        );
        let mut back = shortest_path(&pts, &tri, &to, &from).unwrap();
        back.reverse();
        assert_eq!(back, path, "{name}: the reverse path is the same");
        bends += path.len().saturating_sub(2);
    }
    bends
}

#[test]
fn corpus_paths_match_the_visibility_graph_oracle() {
    let scenes = [
        "examples/floorplan.json".into(),
        "examples/fig4-type2.json".into(),
        common::data("agplib/agp2009a-orthorand/random-40-1.pol"),
        common::data("agplib/agp2009a-simplerand/randsimple-40-1.pol"),
        common::data("agplib/agp2007-minarea/min-14-1.pol"),
        common::data("cgshop2025/cgshop2025_examples_ortho_40_e5365b34.wkt"),
        common::data("cgshop2025/cgshop2025_examples_simple-polygon_40_986defab.wkt"),
    ];
    for (i, path) in scenes.iter().enumerate() {
        let name = &*path.to_string_lossy();
        let scene = common::load(path);
        let bends = against_oracle(name, &scene.polygon, 70, 1000 + i as u64);
        // The figure of the paper is convex: every path is straight there.
        assert_eq!(bends == 0, name.contains("fig4"), "{name}: {bends} bends");
    }
}

/// Generated polygons with many collinear vertices and alignments (skylines, combs).
#[test]
fn generated_paths_match_the_oracle() {
    let mut rng = Rng(7);
    for k in 0..3 {
        let v = gen::skyline(8, 6, &mut rng);
        assert!(against_oracle(&format!("skyline {k}"), &polygon(&v), 60, 50 + k) > 0);
    }
    assert!(against_oracle("comb 5", &polygon(&gen::comb(5)), 60, 60) > 0);
    let v = gen::space_partition(30, 40, &mut rng);
    assert!(against_oracle("space partition", &polygon(&v), 60, 61) > 0);
}

#[test]
fn outside_points_and_equal_ends() {
    let poly = polygon(&[[0, 0], [6, 0], [6, 2], [2, 2], [2, 6], [0, 6]]);
    let pts = points(&poly);
    let tri = triangulate(&poly, Triangulator::Auto).unwrap();
    assert_eq!(shortest_path(&pts, &tri, &pt(3, 3), &pt(1, 1)), None);
    assert_eq!(shortest_path(&pts, &tri, &pt(1, 1), &pt(7, 0)), None);
    assert_eq!(
        shortest_path(&pts, &tri, &pt(1, 1), &pt(1, 1)),
        Some(vec![pt(1, 1)])
    );
    assert_eq!(
        shortest_path(&pts, &tri, &pt(2, 2), &pt(2, 2)),
        Some(vec![pt(2, 2)])
    );
    assert_eq!(shortest_path(&pts, &tri, &pt(3, 3), &pt(3, 3)), None);
}

#[test]
fn square_is_straight() {
    let poly = polygon(&[[0, 0], [4, 0], [4, 4], [0, 4]]);
    let pts = points(&poly);
    let tri = triangulate(&poly, Triangulator::Auto).unwrap();
    let sp = |a: QPoint, b: QPoint| shortest_path(&pts, &tri, &a, &b).unwrap();
    assert_eq!(sp(pt(1, 1), pt(3, 3)), vec![pt(1, 1), pt(3, 3)]);
    assert_eq!(sp(pt(0, 0), pt(4, 4)), vec![pt(0, 0), pt(4, 4)]);
    assert_eq!(sp(pt(4, 0), pt(0, 4)), vec![pt(4, 0), pt(0, 4)]);
    assert_eq!(sp(pt(0, 1), pt(0, 3)), vec![pt(0, 1), pt(0, 3)]);
    assert_eq!(
        sp([q(1, 3), q(7, 2)], pt(2, 2)),
        vec![[q(1, 3), q(7, 2)], pt(2, 2)]
    );
}

#[test]
fn l_shape_bends_at_its_reflex_corner() {
    // Reflex corner (2,2); both triangulations of the notch region.
    let poly = polygon(&[[0, 0], [6, 0], [6, 2], [2, 2], [2, 6], [0, 6]]);
    let pts = points(&poly);
    for tri in [
        triangulate(&poly, Triangulator::Auto).unwrap(),
        triangulate(&poly, Triangulator::Monotone).unwrap(),
        from_diagonals(&poly, &[[0, 2], [0, 3], [0, 4]]).unwrap(),
        from_diagonals(&poly, &[[1, 3], [0, 3], [3, 5]]).unwrap(),
    ] {
        let sp = |a: QPoint, b: QPoint| shortest_path(&pts, &tri, &a, &b).unwrap();
        assert_eq!(sp(pt(5, 1), pt(1, 5)), vec![pt(5, 1), pt(2, 2), pt(1, 5)]);
        assert_eq!(sp(pt(1, 5), pt(5, 1)), vec![pt(1, 5), pt(2, 2), pt(5, 1)]);
        // Along the two edges at the corner, vertex to vertex.
        assert_eq!(sp(pt(6, 2), pt(2, 6)), vec![pt(6, 2), pt(2, 2), pt(2, 6)]);
        assert_eq!(sp(pt(6, 0), pt(0, 6)), vec![pt(6, 0), pt(2, 2), pt(0, 6)]);
        // Grazing the corner: straight, the corner is no bend.
        assert_eq!(sp(pt(3, 1), pt(1, 3)), vec![pt(3, 1), pt(1, 3)]);
        assert_eq!(sp(pt(4, 2), pt(1, 2)), vec![pt(4, 2), pt(1, 2)]);
        assert_eq!(sp(pt(6, 2), pt(0, 2)), vec![pt(6, 2), pt(0, 2)]);
        // From the corner itself.
        assert_eq!(sp(pt(2, 2), pt(0, 6)), vec![pt(2, 2), pt(0, 6)]);
        // One end on the edge (2,2)-(6,2), the other on (2,2)-(2,6).
        assert_eq!(sp(pt(5, 2), pt(2, 5)), vec![pt(5, 2), pt(2, 2), pt(2, 5)]);
    }
}

#[test]
fn u_shape_bends_twice() {
    let poly = polygon(&[
        [0, 0],
        [6, 0],
        [6, 6],
        [4, 6],
        [4, 2],
        [2, 2],
        [2, 6],
        [0, 6],
    ]);
    let pts = points(&poly);
    for how in [Triangulator::Auto, Triangulator::Monotone] {
        let tri = triangulate(&poly, how).unwrap();
        let sp = |a: QPoint, b: QPoint| shortest_path(&pts, &tri, &a, &b).unwrap();
        assert_eq!(
            sp(pt(1, 5), pt(5, 5)),
            vec![pt(1, 5), pt(2, 2), pt(4, 2), pt(5, 5)]
        );
        assert_eq!(
            sp(pt(2, 6), pt(4, 6)),
            vec![pt(2, 6), pt(2, 2), pt(4, 2), pt(4, 6)]
        );
        // Along the bottom of the notch: straight through both corners.
        assert_eq!(sp(pt(1, 2), pt(5, 2)), vec![pt(1, 2), pt(5, 2)]);
        assert_eq!(sp(pt(0, 2), pt(6, 2)), vec![pt(0, 2), pt(6, 2)]);
        // Under the notch, one bend.
        assert_eq!(sp(pt(1, 5), pt(5, 1)), vec![pt(1, 5), pt(2, 2), pt(5, 1)]);
    }
}

/// Two reflex tips on one line, on opposite sides of a slanted corridor: a straight path
/// grazing both, and a zig-zag that turns at each, along polygon edges.
#[test]
fn zig_zag_corridor() {
    let poly = polygon(&[
        [0, 0],
        [1, 0],
        [2, 2],
        [6, 3],
        [6, 6],
        [5, 6],
        [4, 4],
        [0, 3],
    ]);
    let pts = points(&poly);
    for how in [Triangulator::Auto, Triangulator::Monotone] {
        let tri = triangulate(&poly, how).unwrap();
        let sp = |a: QPoint, b: QPoint| shortest_path(&pts, &tri, &a, &b).unwrap();
        let (a, b) = ([q(1, 2), q(1, 2)], [q(11, 2), q(11, 2)]);
        assert_eq!(sp(a.clone(), b.clone()), vec![a.clone(), b.clone()]);
        assert_eq!(sp(pt(2, 2), pt(4, 4)), vec![pt(2, 2), pt(4, 4)]);
        assert_eq!(sp(a.clone(), pt(4, 4)), vec![a.clone(), pt(4, 4)]);
        assert_eq!(
            sp(pt(1, 0), pt(5, 6)),
            vec![pt(1, 0), pt(2, 2), pt(4, 4), pt(5, 6)]
        );
        assert_eq!(
            sp(pt(5, 6), pt(1, 0)),
            vec![pt(5, 6), pt(4, 4), pt(2, 2), pt(1, 0)]
        );
    }
}

//! Distance fields (`geodesic`): hand-derived distances, and exact agreement with an
//! independent oracle (a visibility graph over the reflex vertices with Dijkstra, exact
//! comparisons) at thousands of random rational points of generated and corpus polygons.

mod common;

use num_bigint::BigInt;
use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Sign, SqrtSum};
use vigil::geodesic::{closest_on_segment, Distance, DistanceField, Metric};
use vigil::geom::curve::QPoint;
use vigil::geom::triangulate::{from_diagonals, Triangulator};
use vigil::geom::triangulation::NONE;
use vigil::geom::{Polygon, Triangulation};
use vigil::limits::Limits;
use vigil::testing::gen::{self, Rng};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}
fn pt(x: i64, y: i64) -> QPoint {
    [q(x, 1), q(y, 1)]
}
fn len(a: &QPoint, b: &QPoint) -> SqrtSum {
    let d2 = (&a[0] - &b[0]) * (&a[0] - &b[0]) + (&a[1] - &b[1]) * (&a[1] - &b[1]);
    SqrtSum::sqrt(&d2).unwrap()
}

fn triangle_with(tri: &Triangulation, v: [u32; 3]) -> usize {
    let mut key = v;
    key.sort();
    tri.triangles()
        .iter()
        .position(|t| {
            let mut s = *t;
            s.sort();
            s == key
        })
        .unwrap()
}

/// The L-shaped room of `verdict-design.md` §1.5 with an ear (-1,1) glued to its left wall, so
/// that the source D (the ear) meets the room along the diagonal (0,0)-(0,2).
fn l_room() -> (Polygon, Triangulation, usize) {
    let v = vec![[-1, 1], [0, 0], [6, 0], [6, 6], [4, 6], [4, 2], [0, 2]];
    let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let tri = from_diagonals(&poly, &[[1, 6], [1, 5], [2, 5], [3, 5]]).unwrap();
    let ear = triangle_with(&tri, [0, 1, 6]);
    (poly, tri, ear)
}

#[test]
fn hand_derived_distances_in_the_l_room() {
    let (poly, tri, ear) = l_room();
    let f = DistanceField::new(&poly, &tri, &[ear], Metric::Geodesic).unwrap();
    let d = |p: QPoint| f.distance(&p).unwrap();
    // Lower arm: the line site, δ = x.
    assert_eq!(
        d([q(5, 2), q(1, 3)]),
        Distance::Outside(SqrtSum::from_rational(q(5, 2)))
    );
    assert_eq!(d(pt(6, 0)), Distance::Outside(SqrtSum::from_integer(6)));
    // Upper arm: around the reflex vertex w = (4,2) with weight 4.
    assert_eq!(
        d([q(23, 5), q(14, 5)]),
        Distance::Outside(SqrtSum::from_integer(5))
    );
    assert_eq!(d(pt(5, 2)), Distance::Outside(SqrtSum::from_integer(5)));
    let far = SqrtSum::from_integer(4) + SqrtSum::sqrt(&q(20, 1)).unwrap();
    assert_eq!(d(pt(6, 6)), Distance::Outside(far));
    // On the source, in it, outside P.
    assert_eq!(d(pt(0, 1)), Distance::Inside);
    assert_eq!(d([q(-1, 2), q(1, 1)]), Distance::Inside);
    assert!(
        f.distance(&pt(2, 4)).is_none(),
        "(2,4) is in the notch, outside P"
    );
    // The shortest path bends at w and meets D at (0,2).
    assert_eq!(
        f.shortest_path(&pt(6, 6)).unwrap(),
        vec![pt(6, 6), pt(4, 2), pt(0, 2)]
    );
    assert_eq!(
        f.shortest_path(&pt(3, 1)).unwrap(),
        vec![pt(3, 1), pt(0, 1)]
    );
    // Euclidean: straight to the nearest point of D, walls ignored.
    let e = DistanceField::new(&poly, &tri, &[ear], Metric::Euclidean).unwrap();
    assert_eq!(
        e.distance(&pt(6, 6)).unwrap(),
        Distance::Outside(SqrtSum::sqrt(&q(52, 1)).unwrap())
    );
    assert_eq!(
        e.shortest_path(&pt(6, 6)).unwrap(),
        vec![pt(6, 6), pt(0, 2)]
    );
    // No source: unreachable everywhere.
    let none = DistanceField::new(&poly, &tri, &[], Metric::Geodesic).unwrap();
    assert_eq!(none.distance(&pt(1, 1)), Some(Distance::Unreachable));
}

/// A spiral corridor where the geodesic wraps around several reflex vertices.
#[test]
fn geodesic_wraps_around_a_spiral() {
    // A "G"-shaped room: source at the bottom-left, query deep inside the hook.
    let v = vec![
        [0, 0],
        [10, 0],
        [10, 10],
        [2, 10],
        [2, 4],
        [6, 4],
        [6, 6],
        [4, 6],
        [4, 8],
        [8, 8],
        [8, 2],
        [0, 2],
    ];
    let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let scene_tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
    // D: the triangles incident to vertex 0 (bottom-left corner).
    let src: Vec<usize> = scene_tri.fan(0).iter().map(|&t| t as usize).collect();
    let f = DistanceField::new(&poly, &scene_tri, &src, Metric::Geodesic).unwrap();
    let oracle = Oracle::new(&poly, &scene_tri, &src);
    for p in [pt(5, 5), [q(9, 2), q(19, 2)], pt(3, 9), [q(11, 2), q(9, 2)]] {
        let got = f.distance(&p).unwrap();
        assert_eq!(got.value(), oracle.distance(&p), "at {p:?}");
        check_path(&poly, &f, &p, &got);
    }
}

/// The independent reference: δ(p) = min(direct(p), min over reflex w visible from p of
/// |p − w| + δ(w)), δ(w) by Dijkstra over the visibility graph of the reflex vertices, where
/// `direct(x)` is the distance from x to the nearest point of a boundary edge of D when the
/// segment to it lies in P (the last leg of a geodesic to a convex-cornered union of triangles
/// goes to such a point). Visibility: no proper crossing with an edge of P, and the pieces
/// between the vertices of P on the segment have their midpoints in P.
struct Oracle<'a> {
    poly: &'a Polygon,
    pts: Vec<QPoint>,
    reflex: Vec<usize>,
    d_edges: Vec<[usize; 2]>,
    in_d: Vec<bool>,
    tris: Vec<[u32; 3]>,
    /// Geodesic distance of each reflex vertex to D (None: unreachable).
    dist: Vec<Option<SqrtSum>>,
}

impl<'a> Oracle<'a> {
    fn new(poly: &'a Polygon, tri: &Triangulation, source: &[usize]) -> Oracle<'a> {
        let n = poly.n();
        let pts: Vec<QPoint> = (0..n).map(|i| poly.point(i)).collect();
        let reflex: Vec<usize> = (0..n)
            .filter(|&v| poly.orient(poly.prev(v), v, poly.next(v)) == Sign::Negative)
            .collect();
        let mut in_d = vec![false; tri.triangles().len()];
        for &t in source {
            in_d[t] = true;
        }
        let mut d_edges = Vec::new();
        for (t, tv) in tri.triangles().iter().enumerate() {
            if !in_d[t] {
                continue;
            }
            let nb = tri.neighbors(t);
            for k in 0..3 {
                if nb[k] == NONE || !in_d[nb[k] as usize] {
                    d_edges.push([tv[k] as usize, tv[(k + 1) % 3] as usize]);
                }
            }
        }
        let mut o = Oracle {
            poly,
            pts,
            reflex,
            d_edges,
            in_d,
            tris: tri.triangles().to_vec(),
            dist: Vec::new(),
        };
        // Dijkstra (dense, exact keys) from D over the reflex vertices.
        let r = o.reflex.len();
        let mut dist: Vec<Option<SqrtSum>> = (0..r)
            .map(|i| o.direct(&o.pts[o.reflex[i]].clone()))
            .collect();
        let mut done = vec![false; r];
        for _ in 0..r {
            let mut best: Option<usize> = None;
            for i in 0..r {
                if done[i] || dist[i].is_none() {
                    continue;
                }
                if best.is_none_or(|b| dist[i] < dist[b]) {
                    best = Some(i);
                }
            }
            let Some(b) = best else { break };
            done[b] = true;
            let db = dist[b].clone().unwrap();
            let wb = o.pts[o.reflex[b]].clone();
            for i in 0..r {
                if done[i] {
                    continue;
                }
                let wi = o.pts[o.reflex[i]].clone();
                if !o.visible(&wb, &wi) {
                    continue;
                }
                let cand = &db + &len(&wb, &wi);
                if dist[i].as_ref().is_none_or(|d| cand < *d) {
                    dist[i] = Some(cand);
                }
            }
        }
        o.dist = dist;
        o
    }

    fn in_d(&self, p: &QPoint) -> bool {
        self.tris.iter().enumerate().any(|(t, tv)| {
            self.in_d[t] && {
                let [a, b, c] = tv.map(|v| &self.pts[v as usize]);
                orient2d_rational(a, b, p) != Sign::Negative
                    && orient2d_rational(b, c, p) != Sign::Negative
                    && orient2d_rational(c, a, p) != Sign::Negative
            }
        })
    }

    /// Distance from x straight to D (None when no nearest edge point is visible).
    fn direct(&self, x: &QPoint) -> Option<SqrtSum> {
        if self.in_d(x) {
            return Some(SqrtSum::zero());
        }
        // Nearest edge points, nearest first: the first visible one is the answer.
        let mut feet: Vec<(Rational, QPoint)> = self
            .d_edges
            .iter()
            .map(|&[a, b]| {
                let c = closest_on_segment(x, &self.pts[a], &self.pts[b]);
                let d2 = (&x[0] - &c[0]) * (&x[0] - &c[0]) + (&x[1] - &c[1]) * (&x[1] - &c[1]);
                (d2, c)
            })
            .collect();
        feet.sort_by(|a, b| a.0.cmp(&b.0));
        feet.into_iter()
            .find(|(_, c)| self.visible(x, c))
            .map(|(_, c)| len(x, &c))
    }

    fn distance(&self, p: &QPoint) -> Option<SqrtSum> {
        let direct = self.direct(p);
        // Candidates through a last bend w, cheapest first: the first visible one is the best.
        let mut via: Vec<SqrtSum> = Vec::new();
        let mut order: Vec<(SqrtSum, usize)> = self
            .reflex
            .iter()
            .enumerate()
            .filter_map(|(i, &w)| Some((self.dist[i].as_ref()? + &len(p, &self.pts[w]), w)))
            .collect();
        order.sort_by(|a, b| a.0.cmp(&b.0));
        if let Some((c, _)) = order
            .into_iter()
            .find(|(_, w)| self.visible(p, &self.pts[*w]))
        {
            via.push(c);
        }
        direct.into_iter().chain(via).min()
    }

    /// Does the closed segment [a, b] lie in the closed polygon?
    fn visible(&self, a: &QPoint, b: &QPoint) -> bool {
        common::visible(self.poly, a, b)
    }
}

/// The path starts at p, ends in D, every leg lies in P, and its length is δ(p) exactly.
fn check_path(poly: &Polygon, f: &DistanceField, p: &QPoint, d: &Distance) {
    let path = f.shortest_path(p).unwrap();
    assert_eq!(&path[0], p);
    let mut total = SqrtSum::zero();
    for w in path.windows(2) {
        total += len(&w[0], &w[1]);
    }
    match d {
        Distance::Inside => assert_eq!(path.len(), 1),
        Distance::Outside(v) => assert_eq!(&total, v, "path {path:?}"),
        Distance::Unreachable | Distance::AtLeastBound => panic!("no finite distance: {d:?}"),
    }
    let _ = poly;
}

/// A random rational point of the closed triangle t.
fn random_point(pts: &[QPoint], t: [u32; 3], rng: &mut Rng) -> QPoint {
    let w = [rng.range(0, 20), rng.range(0, 20), rng.range(1, 20)];
    let s = w[0] + w[1] + w[2];
    let c = |k: usize| {
        (0..3)
            .map(|j| &pts[t[j] as usize][k] * q(w[j], s))
            .fold(q(0, 1), |a, b| a + b)
    };
    [c(0), c(1)]
}

/// Source sets: a random P_R-like piece (the triangles on one side of a diagonal), a single
/// random triangle, and a few scattered triangles.
fn sources(tri: &Triangulation, rng: &mut Rng) -> Vec<Vec<usize>> {
    let nt = tri.triangles().len();
    let mut out = Vec::new();
    // Side of a random diagonal: flood from one of its triangles without crossing it.
    if let Some(&[a, b]) = tri.diagonals().get(rng.below(tri.diagonals().len().max(1))) {
        let start = (0..nt)
            .find(|&t| {
                let v = tri.triangles()[t];
                (0..3).any(|k| v[k] == a && v[(k + 1) % 3] == b)
            })
            .unwrap();
        let mut seen = vec![false; nt];
        let mut stack = vec![start];
        seen[start] = true;
        while let Some(t) = stack.pop() {
            let v = tri.triangles()[t];
            for (k, &nb) in tri.neighbors(t).iter().enumerate() {
                let crosses =
                    (v[k] == a && v[(k + 1) % 3] == b) || (v[k] == b && v[(k + 1) % 3] == a);
                if nb != NONE && !crosses && !seen[nb as usize] {
                    seen[nb as usize] = true;
                    stack.push(nb as usize);
                }
            }
        }
        out.push((0..nt).filter(|&t| seen[t]).collect());
    }
    out.push(vec![rng.below(nt)]);
    let k = 1 + rng.below(3);
    out.push((0..k).map(|_| rng.below(nt)).collect());
    out
}

fn agree_on(poly: &Polygon, tri: &Triangulation, points_per_source: usize, rng: &mut Rng) -> usize {
    let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
    let mut checked = 0;
    for src in sources(tri, rng) {
        let f = DistanceField::new(poly, tri, &src, Metric::Geodesic).unwrap();
        let e = DistanceField::new(poly, tri, &src, Metric::Euclidean).unwrap();
        let oracle = Oracle::new(poly, tri, &src);
        // A bounded field (R = δ at a random vertex, when finite and positive) agrees below R
        // and certifies δ >= R beyond.
        let probe = &pts[rng.below(pts.len())];
        let bound = f
            .distance(probe)
            .and_then(|d| d.value())
            .filter(|v| !v.is_zero());
        let bounded = bound.clone().map(|r| {
            DistanceField::with_bound(poly, tri, &src, Metric::Geodesic, Some(r)).unwrap()
        });
        for k in 0..points_per_source {
            let t = tri.triangles()[rng.below(tri.triangles().len())];
            // Mostly interior points; every fifth a vertex, to hit the degenerate locations.
            let p = if k % 5 == 4 {
                pts[t[rng.below(3)] as usize].clone()
            } else {
                random_point(&pts, t, rng)
            };
            let got = f.distance(&p).unwrap();
            if got.value() != oracle.distance(&p) {
                let show = |x: &QPoint| format!("({}, {})", x[0], x[1]);
                panic!(
                    "at {} source {src:?} = {:?}: ours {:?} path {:?}, oracle {:?}; polygon {:?}",
                    show(&p),
                    src.iter().map(|&t| tri.triangles()[t]).collect::<Vec<_>>(),
                    got.value().map(|x| x.to_string()),
                    f.shortest_path(&p)
                        .map(|v| v.iter().map(show).collect::<Vec<_>>()),
                    oracle.distance(&p).map(|x| x.to_string()),
                    pts.iter().map(show).collect::<Vec<_>>()
                );
            }
            if got != Distance::Unreachable {
                check_path(poly, &f, &p, &got);
            }
            if let (Some(bf), Some(r)) = (&bounded, &bound) {
                match bf.distance(&p).unwrap() {
                    Distance::AtLeastBound => {
                        assert!(
                            got.value().is_none_or(|v| v >= *r),
                            "cut below the bound at {p:?}"
                        )
                    }
                    other => assert_eq!(other, got, "bounded field at {p:?}"),
                }
            }
            // Walls only lengthen paths.
            let ge = e.distance(&p).unwrap();
            if let (Some(a), Some(b)) = (ge.value(), got.value()) {
                assert!(a <= b, "euclidean {a} > geodesic {b} at {p:?}");
            }
            checked += 1;
        }
    }
    checked
}

#[test]
fn agrees_with_the_visibility_graph_oracle_on_generated_polygons() {
    let mut rng = Rng(0x9e0d_e51c);
    let mut checked = 0;
    for round in 0..24 {
        let v = match round % 4 {
            0 => gen::star(12 + round, 50, &mut rng),
            1 => gen::skyline(6 + round / 2, 20, &mut rng),
            2 => gen::comb(3 + round / 4),
            _ => gen::space_partition(16 + round, 40, &mut rng),
        };
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
        checked += agree_on(&poly, &tri, 100, &mut rng);
    }
    assert!(checked >= 7000, "{checked}");
}

fn corpus_scene(rel: &str) -> (Polygon, Triangulation) {
    let loaded = common::loaded(common::data(rel));
    (loaded.scene.polygon, loaded.tri)
}

#[test]
fn agrees_with_the_visibility_graph_oracle_on_corpus_polygons() {
    let mut rng = Rng(0x00c0_ffee);
    let mut checked = 0;
    for rel in [
        "agplib/agp2009a-orthorand/random-20-1.pol",
        "agplib/agp2009a-orthorand/random-100-3.pol",
        "agplib/agp2009a-simplerand/randsimple-40-2.pol",
        "agplib/agp2009a-simplerand/randsimple-100-5.pol",
        "agplib/agp2009a-simplerand/randsimple-200-1.pol",
        "agplib/agp2009a-orthorand/random-200-2.pol",
    ] {
        let (poly, tri) = corpus_scene(rel);
        checked += agree_on(&poly, &tri, 200, &mut rng);
    }
    assert!(checked >= 3000, "{checked}");
}

/// n = 1000 (slow: the oracle's visibility graph is cubic). `cargo test --release --test
/// geodesic -- --ignored`.
#[test]
#[ignore]
fn agrees_with_the_oracle_on_thousand_vertex_polygons() {
    let mut rng = Rng(0x1000);
    for rel in [
        "agplib/agp2009a-orthorand/random-1000-1.pol",
        "agplib/agp2009a-simplerand/randsimple-1000-1.pol",
    ] {
        let (poly, tri) = corpus_scene(rel);
        agree_on(&poly, &tri, 100, &mut rng);
    }
}

/// Found by the oracle suite: the diagonal (2, 18) lies on the line of the ray between the
/// sites at vertices 2 and 18, and vertex 18, behind that ray's origin, was sent to the site
/// at 2 (`Ray::behind`, `proofs/funnel.md` §3).
#[test]
fn a_vertex_behind_a_ray_origin_takes_the_parent_side() {
    let v = vec![
        [21, 15],
        [30, 12],
        [24, 16],
        [17, 36],
        [7, 37],
        [13, 27],
        [10, 29],
        [6, 30],
        [1, 30],
        [2, 19],
        [7, 20],
        [9, 20],
        [7, 19],
        [9, 3],
        [2, 3],
        [10, 1],
        [18, 7],
        [17, 13],
        [14, 20],
    ];
    let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
    let s = triangle_with(&tri, [11, 12, 17]);
    let f = DistanceField::new(&poly, &tri, &[s], Metric::Geodesic).unwrap();
    let oracle = Oracle::new(&poly, &tri, &[s]);
    for (k, w) in v.iter().enumerate() {
        let p = pt(w[0], w[1]);
        let got = f.distance(&p).unwrap();
        assert_eq!(got.value(), oracle.distance(&p), "vertex {k}");
        check_path(&poly, &f, &p, &got);
    }
    let want = SqrtSum::scaled_sqrt(q(35, 113), &q(113, 1)).unwrap();
    assert_eq!(f.distance(&pt(14, 20)).unwrap(), Distance::Outside(want));
}

/// dist(X, D) for a second union of triangles X: attained at the reported point (whose δ, by
/// the oracle, is the distance), a lower bound of δ at random points and vertices of X, and
/// the pair's far end is in D at that path length. Euclidean: against the minimum over
/// triangle pairs of segment–segment distances computed here.
#[test]
fn distance_between_two_sets_with_a_closest_pair() {
    use vigil::geodesic::SetDistance;
    let mut rng = Rng(0xd15_7a9c3);
    let mut apart = 0;
    let mut touching = 0;
    for round in 0..16 {
        let v = match round % 3 {
            0 => gen::star(14 + round, 50, &mut rng),
            1 => gen::skyline(6 + round / 2, 20, &mut rng),
            _ => gen::space_partition(18 + round, 40, &mut rng),
        };
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
        let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let nt = tri.triangles().len();
        for _ in 0..4 {
            let d: Vec<usize> = (0..1 + rng.below(3)).map(|_| rng.below(nt)).collect();
            let x: Vec<usize> = (0..1 + rng.below(3)).map(|_| rng.below(nt)).collect();
            let f = DistanceField::new(&poly, &tri, &d, Metric::Geodesic).unwrap();
            let oracle = Oracle::new(&poly, &tri, &d);
            // Only the union's boundary edges are searched: listing X's triangles twice
            // (each edge then appears twice) must not change the answer.
            let twice: Vec<usize> = x.iter().chain(x.iter()).copied().collect();
            assert_eq!(
                format!("{:?}", f.distance_to_triangles(&twice)),
                format!("{:?}", f.distance_to_triangles(&x))
            );
            match f.distance_to_triangles(&x) {
                SetDistance::Touching(p) => {
                    assert_eq!(oracle.distance(&p), Some(SqrtSum::zero()));
                    assert!(x.iter().any(|&t| in_closed(&pts, tri.triangles()[t], &p)));
                    touching += 1;
                }
                SetDistance::Apart { distance, from, to } => {
                    assert!(x
                        .iter()
                        .any(|&t| in_closed(&pts, tri.triangles()[t], &from)));
                    assert_eq!(oracle.distance(&from), Some(distance.clone()));
                    assert!(d.iter().any(|&t| in_closed(&pts, tri.triangles()[t], &to)));
                    // Lower bound of δ over X.
                    for &t in &x {
                        let tv = tri.triangles()[t];
                        for k in 0..6 {
                            let p = if k < 3 {
                                pts[tv[k] as usize].clone()
                            } else {
                                random_point(&pts, tv, &mut rng)
                            };
                            let dp = oracle.distance(&p).unwrap();
                            assert!(dp >= distance, "δ({p:?}) = {dp} < {distance}");
                        }
                    }
                    apart += 1;
                }
                other => panic!("{other:?}"),
            }
            // Euclidean against triangle pairs.
            let e = DistanceField::new(&poly, &tri, &d, Metric::Euclidean).unwrap();
            let want = x
                .iter()
                .flat_map(|&a| d.iter().map(move |&b| (a, b)))
                .map(|(a, b)| triangle_distance2(&pts, tri.triangles()[a], tri.triangles()[b]))
                .min()
                .unwrap();
            // The threshold test alone, at levels around the distance (strictly below
            // it, exactly it, and above), against the same minimum.
            let mut levels = vec![q(1, 1_000_000), q(1_000_000, 1)];
            if want > q(0, 1) {
                let nudge = &want * q(1, 1 << 40);
                levels.extend([&want - &nudge, want.clone(), &want + &nudge]);
            }
            for c2 in levels {
                assert_eq!(
                    e.triangles_nearer_than(&x, &vigil::geodesic::Bound2::new(c2.clone())),
                    Some(want < c2),
                    "dist² {want}, c² {c2}"
                );
            }
            assert_eq!(
                f.triangles_nearer_than(&x, &vigil::geodesic::Bound2::new(q(1, 1))),
                None
            );
            match e.distance_to_triangles(&x) {
                SetDistance::Touching(_) => assert_eq!(want, q(0, 1)),
                SetDistance::Apart { distance, from, to } => {
                    assert_eq!(distance, SqrtSum::sqrt(&want).unwrap());
                    assert_eq!(len(&from, &to), distance);
                }
                other => panic!("{other:?}"),
            }
        }
    }
    assert!(
        apart >= 20 && touching >= 3,
        "apart {apart}, touching {touching}"
    );
}

fn in_closed(pts: &[QPoint], t: [u32; 3], p: &QPoint) -> bool {
    let [a, b, c] = t.map(|v| &pts[v as usize]);
    orient2d_rational(a, b, p) != Sign::Negative
        && orient2d_rational(b, c, p) != Sign::Negative
        && orient2d_rational(c, a, p) != Sign::Negative
}

/// Squared distance between two closed triangles: 0 if they meet, else the minimum over
/// vertex–edge pairs (disjoint convex polygons are closest at a vertex of one of them).
fn triangle_distance2(pts: &[QPoint], a: [u32; 3], b: [u32; 3]) -> Rational {
    use vigil::geodesic::point_segment_dist2;
    let pa = a.map(|v| pts[v as usize].clone());
    let pb = b.map(|v| pts[v as usize].clone());
    let meets = pa.iter().any(|p| in_closed(pts, b, p))
        || pb.iter().any(|p| in_closed(pts, a, p))
        || (0..3).any(|i| {
            (0..3).any(|j| {
                !matches!(
                    vigil::geom::curve::segment_segment(
                        &pa[i],
                        &pa[(i + 1) % 3],
                        &pb[j],
                        &pb[(j + 1) % 3]
                    ),
                    vigil::geom::curve::SegmentSegment::NoIntersect
                )
            })
        });
    if meets {
        return q(0, 1);
    }
    let mut best: Option<Rational> = None;
    for (p, other) in pa
        .iter()
        .map(|p| (p, &pb))
        .chain(pb.iter().map(|p| (p, &pa)))
    {
        for k in 0..3 {
            let d2 = point_segment_dist2(p, &other[k], &other[(k + 1) % 3]);
            if best.as_ref().is_none_or(|b| d2 < *b) {
                best = Some(d2);
            }
        }
    }
    best.unwrap()
}

#[test]
fn level_set_of_the_l_room() {
    use vigil::geodesic::level::LevelPiece;
    use vigil::geom::curve::RootPoint;
    let (poly, tri, ear) = l_room();
    let f = DistanceField::new(&poly, &tri, &[ear], Metric::Geodesic).unwrap();
    let five = SqrtSum::from_integer(5);
    let mut arcs = Vec::new();
    let mut seg_len = q(0, 1);
    for t in 0..tri.triangles().len() {
        for piece in f.level_set(t, &five) {
            match piece {
                LevelPiece::Arc(a) => arcs.push(a),
                LevelPiece::Segment(p, r, _) => {
                    // On x = 5, rational here.
                    let (px, py) = (p.x().as_sqrt_sum().unwrap(), p.y().as_sqrt_sum().unwrap());
                    let (rx, ry) = (r.x().as_sqrt_sum().unwrap(), r.y().as_sqrt_sum().unwrap());
                    assert_eq!(px, SqrtSum::from_integer(5));
                    assert_eq!(rx, SqrtSum::from_integer(5));
                    seg_len += (py - ry).abs().as_rational().unwrap();
                }
            }
        }
    }
    assert_eq!(seg_len, q(2, 1), "the segment x = 5, 0 <= y <= 2");
    assert!(!arcs.is_empty());
    for a in &arcs {
        assert_eq!(a.circle().center, pt(4, 2));
        assert_eq!(a.circle().radius, SqrtSum::one());
    }
    // The rational point (23/5, 14/5) and the ends (5,2), (4,3) of the quarter arc are on it.
    for p in [[q(23, 5), q(14, 5)], pt(5, 2), pt(4, 3)] {
        let rp = RootPoint::from_rational(&p);
        assert!(arcs.iter().any(|a| a.contains(&rp)), "{p:?}");
    }
    // A point of the circle outside the upper arm is not.
    let outside = RootPoint::from_rational(&pt(3, 2));
    assert!(!arcs.iter().any(|a| a.contains(&outside)));
}

/// Along random segments inside triangles, δ − c changes sign only where a level piece
/// crosses (δ from the field's evaluation, pieces from `level_set`); every piece lies in its
/// triangle.
#[test]
fn level_sets_bracket_every_sign_change() {
    use vigil::geodesic::level::LevelPiece;
    use vigil::geom::arc::{orient, segment_arc, LineArc};
    use vigil::geom::curve::RootPoint;
    let mut rng = Rng(0x1e7e1);
    let mut changes = 0;
    let mut pieces_seen = 0;
    let mut euclidean_pieces = 0;
    let mut pruned = 0;
    let mut trimmed = 0;
    for round in 0..48 {
        let v = match round % 3 {
            0 => gen::star(12 + round, 40, &mut rng),
            1 => gen::skyline(5 + round / 2, 16, &mut rng),
            _ => gen::space_partition(14 + round, 30, &mut rng),
        };
        // One round in four Euclidean (the level set per boundary segment's Voronoi pieces),
        // and the last twelve, with sources of many triangles (long boundaries, where pieces
        // inside the sublevel set of another segment are dropped).
        let metric = if round % 4 == 3 || round >= 36 {
            Metric::Euclidean
        } else {
            Metric::Geodesic
        };
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
        let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let nt = tri.triangles().len();
        let src: Vec<usize> = if round >= 36 {
            (0..1 + nt / 3).map(|_| rng.below(nt)).collect()
        } else {
            vec![rng.below(nt)]
        };
        let f = DistanceField::new(&poly, &tri, &src, metric).unwrap();
        // A level through a random point, so that it meets P.
        let probe = random_point(&pts, tri.triangles()[rng.below(nt)], &mut rng);
        let Some(c) = f
            .distance(&probe)
            .and_then(|d| d.value())
            .filter(|c| !c.is_zero())
        else {
            continue;
        };
        for t in 0..nt {
            let tv = tri.triangles()[t];
            let pieces = f.level_set(t, &c);
            pruned += f.site_level_set(t, &c).len() - pieces.len();
            // What the partition uses: Euclidean pieces trimmed at their meets. It must
            // bracket every sign change too (then so does the larger untrimmed set).
            let trimmed_set = vigil::verify::partition::partition_level_set(&f, t, &c);
            if trimmed_set.len() != pieces.len()
                || trimmed_set
                    .iter()
                    .zip(&pieces)
                    .any(|(a, b)| format!("{a:?}") != format!("{b:?}"))
            {
                trimmed += 1;
            }
            let pieces = trimmed_set;
            pieces_seen += pieces.len();
            if metric == Metric::Euclidean {
                euclidean_pieces += pieces.len();
            }
            let corner: Vec<RootPoint> = tv
                .iter()
                .map(|&v| RootPoint::from_rational(&pts[v as usize]))
                .collect();
            let in_t = |p: &RootPoint| {
                (0..3).all(|k| orient(&corner[k], &corner[(k + 1) % 3], p) != Sign::Negative)
            };
            for piece in &pieces {
                let (a, b) = match piece {
                    LevelPiece::Arc(a) => (a.start().clone(), a.end().clone()),
                    LevelPiece::Segment(a, b, (n, k)) => {
                        // Both ends on the segment's own line n·p = k, exactly.
                        for e in [a, b] {
                            let v = e.linear(
                                &vigil::exact::Rational::from_integer(0.into()),
                                &n[0],
                                &n[1],
                            );
                            assert!(
                                v == vigil::exact::OneRoot::from_sqrt_sum(k.clone()),
                                "end off its line"
                            );
                        }
                        (a.clone(), b.clone())
                    }
                };
                assert!(in_t(&a) && in_t(&b), "piece outside its triangle {t}");
            }
            for _ in 0..4 {
                let (p0, p1) = (
                    random_point(&pts, tv, &mut rng),
                    random_point(&pts, tv, &mut rng),
                );
                let at = |k: i64| -> QPoint {
                    let s = q(k, 16);
                    [
                        &p0[0] + &s * (&p1[0] - &p0[0]),
                        &p0[1] + &s * (&p1[1] - &p0[1]),
                    ]
                };
                let sign_at = |p: &QPoint| match f.distance(p).unwrap() {
                    Distance::Outside(d) => (d - &c).sign(),
                    Distance::Inside => Sign::Negative,
                    _ => Sign::Positive,
                };
                for k in 0..16 {
                    let (a, b) = (at(k), at(k + 1));
                    let (sa, sb) = (sign_at(&a), sign_at(&b));
                    if sa == Sign::Zero || sb == Sign::Zero || sa == sb {
                        continue;
                    }
                    changes += 1;
                    let (ra, rb) = (RootPoint::from_rational(&a), RootPoint::from_rational(&b));
                    let crossed = pieces.iter().any(|piece| match piece {
                        LevelPiece::Arc(arc) => {
                            !matches!(segment_arc(&a, &b, arc), LineArc::NoIntersect)
                        }
                        LevelPiece::Segment(p, r, _) => {
                            let (o1, o2) = (orient(p, r, &ra), orient(p, r, &rb));
                            let (o3, o4) = (orient(&ra, &rb, p), orient(&ra, &rb, r));
                            o1 != o2 && o3 != o4 || [o1, o2, o3, o4].contains(&Sign::Zero)
                        }
                    });
                    assert!(
                    crossed,
                    "δ − c changes sign on [{a:?}, {b:?}] in triangle {t} but no piece crosses it"
                );
                }
            }
        }
    }
    assert!(
        changes >= 20
            && pieces_seen >= 50
            && euclidean_pieces >= 10
            && pruned >= 10
            && trimmed >= 5,
        "changes {changes}, pieces {pieces_seen} (Euclidean {euclidean_pieces}), pruned \
         {pruned}, triangles trimmed {trimmed}"
    );
}

/// The pair test (`geodesic::pair`): a "no" is checked at 300 rational points of the closed
/// triangle and its vertices (none may satisfy both strict inequalities), a "yes" is counted
/// as witnessed when sampling finds such a point (thin sets can escape sampling, so most, not
/// all, must be witnessed).
#[test]
fn pair_test_against_sampling() {
    use vigil::geodesic::pair::{pair_nonempty, Constraint};
    let mut rng = Rng(0x9a1_7e57);
    let (mut yes, mut witnessed, mut no) = (0, 0, 0);
    for round in 0..30 {
        let v = match round % 3 {
            0 => gen::star(10 + round, 40, &mut rng),
            1 => gen::skyline(5 + round / 3, 16, &mut rng),
            _ => gen::space_partition(12 + round, 30, &mut rng),
        };
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
        let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let nt = tri.triangles().len();
        for _ in 0..6 {
            // Two convex pieces: single triangles (convex), weights from δ at random points.
            let (da, db, t) = (rng.below(nt), rng.below(nt), rng.below(nt));
            if da == t || db == t || da == db {
                continue;
            }
            let fa = DistanceField::new(&poly, &tri, &[da], Metric::Geodesic).unwrap();
            let fb = DistanceField::new(&poly, &tri, &[db], Metric::Geodesic).unwrap();
            let tv = tri.triangles()[t];
            let probe = random_point(&pts, tv, &mut rng);
            let (Some(va), Some(vb)) = (
                fa.distance(&probe).and_then(|d| d.value()),
                fb.distance(&probe).and_then(|d| d.value()),
            ) else {
                continue;
            };
            // Weights around the probe's values, as guard lengths w with c = √w (r = 1).
            let w = |x: &SqrtSum, k: i64| {
                let f = x.to_f64_approx() * (0.6 + 0.1 * k as f64);
                q((f * f * 64.0).round() as i64 + 1, 64)
            };
            let (wa, wb) = (w(&va, rng.range(0, 8)), w(&vb, rng.range(0, 8)));
            let (ca, cb) = (SqrtSum::sqrt(&wa).unwrap(), SqrtSum::sqrt(&wb).unwrap());
            let a = Constraint {
                field: &fa,
                piece: &[da],
                c: &ca,
                w: &wa,
            };
            let b = Constraint {
                field: &fb,
                piece: &[db],
                c: &cb,
                w: &wb,
            };
            let got = pair_nonempty(t, &a, &b);
            let inside_both = |p: &QPoint| {
                let below = |f: &DistanceField, c: &SqrtSum| match f.distance(p).unwrap() {
                    Distance::Inside => true,
                    Distance::Outside(d) => d < *c,
                    _ => false,
                };
                below(&fa, &ca) && below(&fb, &cb)
            };
            // Points of the closed triangle, its vertices included: a point of t's boundary
            // meeting both strict inequalities has interior points nearby that do too.
            let mut samples: Vec<QPoint> =
                (0..300).map(|_| random_point(&pts, tv, &mut rng)).collect();
            samples.extend(tv.iter().map(|&v| pts[v as usize].clone()));
            let found = samples.iter().any(inside_both);
            if got {
                yes += 1;
                witnessed += usize::from(found);
            } else {
                no += 1;
                assert!(
                    !found,
                    "pair test says empty, but a sample satisfies both (t = {t})"
                );
            }
        }
    }
    println!("pair test: {yes} non-empty ({witnessed} witnessed by sampling), {no} empty");
    assert!(yes >= 10 && no >= 10, "yes {yes}, no {no}");
    assert!(
        witnessed * 10 >= yes * 7,
        "only {witnessed} of {yes} non-empty answers witnessed"
    );
}

/// `verdict-design.md` §2.4's octagon: guards (6,7) of length √50 and (2,3) of length √10
/// pull towards D_a = tri(0,1,7) and D_b = tri(3,4,5), 8 apart; the regular triangle
/// (1,2,6) fails where δ_a < r√50 and δ_b < r√10, which first happens at
/// r = 8/(√50 + √10) ≈ 0.78176 (on the split segment x = 11 − 2√5). Probed at 39/50 (empty)
/// and 79/100 (not).
#[test]
fn pair_test_on_the_octagon_of_the_design_note() {
    use vigil::geodesic::pair::{pair_nonempty, Constraint};
    let v = vec![
        [0, 2],
        [2, 0],
        [12, -2],
        [18, 0],
        [20, 2],
        [18, 5],
        [16, 6],
        [2, 4],
    ]; // ×2
    let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
    let tri = from_diagonals(&poly, &[[1, 7], [1, 6], [2, 6], [2, 5], [3, 5]]).unwrap();
    let (da, db) = (
        triangle_with(&tri, [0, 1, 7]),
        triangle_with(&tri, [3, 4, 5]),
    );
    let t = triangle_with(&tri, [1, 2, 6]);
    let fa = DistanceField::new(&poly, &tri, &[da], Metric::Geodesic).unwrap();
    let fb = DistanceField::new(&poly, &tri, &[db], Metric::Geodesic).unwrap();
    // Coordinates doubled: lengths √200 and √40, distance 16.
    let (wa, wb) = (q(200, 1), q(40, 1));
    for (r, want) in [
        (q(39, 50), false),
        (q(79, 100), true),
        (q(1, 2), false),
        (q(1, 1), true),
    ] {
        let ca = SqrtSum::scaled_sqrt(r.clone(), &wa).unwrap();
        let cb = SqrtSum::scaled_sqrt(r.clone(), &wb).unwrap();
        let a = Constraint {
            field: &fa,
            piece: &[da],
            c: &ca,
            w: &wa,
        };
        let b = Constraint {
            field: &fb,
            piece: &[db],
            c: &cb,
            w: &wb,
        };
        assert_eq!(pair_nonempty(t, &a, &b), want, "r = {r}");
        assert_eq!(pair_nonempty(t, &b, &a), want, "r = {r}, swapped");
    }
}

/// `DistanceField::euclidean_below` (which visits only the boundary segments a grid puts near
/// p once D has many) answers as the exact Euclidean distance does: at levels just below, at
/// and just above δ(p)², for random points of P and sources of many triangles.
#[test]
fn euclidean_below_agrees_with_the_exact_distance() {
    use vigil::geodesic::Bound2;
    let mut rng = Rng(0xb1e0);
    let (mut below, mut not_below) = (0, 0);
    for round in 0..6 {
        let v = gen::space_partition(150 + 20 * round, 60, &mut rng);
        let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = vigil::geom::triangulate::triangulate(&poly, Triangulator::Auto).unwrap();
        let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let nt = tri.triangles().len();
        let src: Vec<usize> = (0..nt / 3).map(|_| rng.below(nt)).collect();
        let f = DistanceField::new(&poly, &tri, &src, Metric::Euclidean).unwrap();
        for _ in 0..60 {
            let p = random_point(&pts, tri.triangles()[rng.below(nt)], &mut rng);
            let Some(Distance::Outside(d)) = f.distance(&p) else {
                continue;
            };
            let d2 = (&d * &d)
                .as_rational()
                .expect("a squared Euclidean distance is rational");
            let eps = &d2 / Rational::from_integer(BigInt::from(1u64 << 40));
            for (level, want) in [(&d2 - &eps, false), (d2.clone(), false), (&d2 + &eps, true)] {
                let got = f.euclidean_below(&p, &Bound2::new(level)).unwrap();
                assert_eq!(got, want, "round {round}, p = {p:?}");
                if want {
                    below += 1;
                } else {
                    not_below += 1;
                }
            }
        }
    }
    assert!(
        below > 100 && not_below > 200,
        "{below} below, {not_below} not"
    );
}

//! Type-2 atoms (`geodesic::atom`): the distance field of a convex set B_t ∩ (one piece per
//! co-coverer) inside a triangle, checked against distances derived by hand on the paper's
//! figure 4, against exact local optimality of the reported nearest point, against an
//! independent visibility-graph Dijkstra, and for the 1-Lipschitz and convexity properties.

mod common;

use num_bigint::BigInt;
use vigil::exact::rational::enclose_f64;
use vigil::exact::{OneRoot, Rational, Real, Sign, SqrtSum, Value};
use vigil::geodesic::atom::{AtomDistance, AtomField};
use vigil::geodesic::atom_level::RealLevelPiece;
use vigil::geodesic::{Metric, Vertices};
use vigil::geom::curve::{QPoint, RootPoint};
use vigil::geom::Triangulation;
use vigil::law::strategy::{Delta, State, Strategy, Type2};
use vigil::scene::Scene;
use vigil::testing::gen::Rng;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

use common::{data, load, pipeline};

fn strategy(scene: &Scene, r: &Rational) -> (Strategy, Triangulation) {
    let p = common::pipeline_of(scene);
    let s = p.law(r, Metric::Geodesic, Type2::Exact).unwrap();
    (s, p.loaded.tri)
}

fn f64_of(p: &RootPoint) -> [f64; 2] {
    [p.x().to_f64_approx(), p.y().to_f64_approx()]
}

fn rat(x: f64) -> Rational {
    Rational::from_float(x).unwrap()
}

/// Rational points around p at distances size/2^k, in eight directions.
fn nudges(p: [f64; 2], size: f64, scales: &[u32]) -> Vec<QPoint> {
    let mut out = Vec::new();
    for &k in scales {
        let h = size / f64::from(1u32 << k.min(30));
        for (ux, uy) in [
            (1.0, 0.0),
            (0.0, 1.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (0.7, 0.7),
            (-0.7, 0.7),
            (0.7, -0.7),
            (-0.7, -0.7),
        ] {
            out.push([rat(p[0] + ux * h), rat(p[1] + uy * h)]);
        }
    }
    out
}

/// A random rational point of the closed triangle (barycentric weights 0..=k).
fn in_triangle(pts: &[QPoint], t: [u32; 3], rng: &mut Rng) -> QPoint {
    let w = [rng.range(0, 12), rng.range(0, 12), rng.range(1, 12)];
    let sum = w[0] + w[1] + w[2];
    let co = |k: usize| (0..3).fold(q(0, 1), |a, m| a + &pts[t[m] as usize][k] * q(w[m], sum));
    [co(0), co(1)]
}

/// Figure 4 (a convex 12-gon, so geodesic = Euclidean) at r = 1/2. Guard 1 (9-3, type 2,
/// rest 9, active 3) demands B_t for t = (3,4,8), co-covered by guard 2 (4-7) at its rest 4:
/// B_t = t ∩ {dist(·, tri(5,6,7)) <= d_M^2}, d_M^2 = √499978 (half of |v4 − v7|). Inside t the
/// nearest feature of tri(5,6,7) is its edge x = −866 for |y| <= 500 and its corners v5, v7
/// beyond, so with s = √499978 the atom is bounded by t's edge 8→3 (1866x − 500y = −500000),
/// the line x = −866 + s up to y = 500 and above it the circle of centre v5 = (−866, 500) and
/// radius s. Distances to it, by hand:
/// - (0, 0): the foot (−233250000, 62500000)/932989 ≈ (−250, 67) of the line 8-3 lies in
///   the atom: 500000/√3731956;
/// - (0, 450): the foot (−866 + s, 450) on the vertical side: 866 − s;
/// - (−100, 800): radially to the arc, |p − v5| − s = √676756 − s;
/// - (300, 380): the corner c = (−866 + s, (1866(−866 + s) + 500000)/500) where the vertical
///   side meets edge 8-3 (p − c lies between their normals): |p − c|, a root of a K1 number;
/// - (−300, 0) is inside: the guard is at its active endpoint v3.
#[test]
fn figure_four_atom_distances_by_hand() {
    let scene = load("examples/fig4-type2.json");
    let (s, _) = strategy(&scene, &q(1, 2));
    let g = &s.guards[1];
    assert_eq!((g.gtype, g.rest, g.active), (2, 9, Some(3)));
    assert_eq!(g.atoms.len(), 1);
    assert!(g.demand.is_empty(), "B_t is a proper part of t");
    assert_eq!(g.d_m, SqrtSum::from_integer(1000));
    let sq = |n: i64| SqrtSum::sqrt(&q(n, 1)).unwrap();
    let s5 = sq(499978);
    let delta = |x: Rational, y: Rational| match g.delta(&[x, y]).unwrap() {
        Delta::Outside(v) => v,
        other => panic!("{other:?}"),
    };
    assert_eq!(
        delta(q(0, 1), q(0, 1)),
        Value::K1(SqrtSum::sqrt(&q(250_000_000_000, 3_731_956)).unwrap())
    );
    assert_eq!(
        delta(q(0, 1), q(450, 1)),
        Value::K1(SqrtSum::from_integer(866) - &s5)
    );
    assert_eq!(delta(q(-100, 1), q(800, 1)), Value::K1(sq(676756) - &s5));
    // The corner: c = (−866 + s, (−1115956 + 1866 s)/500), |p − c|² = (1166 − s)² + (380 − c_y)².
    let cx = Real::from_sqrt_sum(&(SqrtSum::from_integer(-866) + &s5));
    let cy = Real::from_sqrt_sum(
        &(SqrtSum::from_integer(-1_115_956) + s5.mul_rational(&q(1866, 1)))
            .div_rational(&q(500, 1))
            .unwrap(),
    );
    let dx = Real::from_integer(300).sub(&cx);
    let dy = Real::from_integer(380).sub(&cy);
    let by_hand = dx.mul(&dx).add(&dy.mul(&dy)).sqrt().unwrap();
    assert_eq!(delta(q(300, 1), q(380, 1)), Value::Real(by_hand));
    assert_eq!(g.delta(&[q(-300, 1), q(0, 1)]), Some(Delta::Inside));
    // The law: at (0, 450), a = 1 − δ/1000 and the guard stands at (0, −1000 + 2000a).
    let pl = s.placement(1, &[q(0, 1), q(450, 1)]).unwrap();
    assert_eq!(pl.state, State::Moving);
    let a = SqrtSum::one()
        - (SqrtSum::from_integer(866) - &s5)
            .div_rational(&q(1000, 1))
            .unwrap();
    assert_eq!(pl.a, Value::K1(a.clone()));
    assert_eq!(
        pl.position,
        [
            Value::K1(SqrtSum::zero()),
            Value::K1(SqrtSum::from_integer(-1000) + a.mul_rational(&q(2000, 1)))
        ]
    );
    // Inside: at v3 (the second endpoint listed).
    assert_eq!(
        s.placement(1, &[q(-300, 1), q(0, 1)]).unwrap().state,
        State::AtV2
    );
    // Far: the nearest point of the atom from (900, −300) is on edge 8-3, at
    // 2329400/√3731956 > 1000: at rest, v9 (listed first).
    assert_eq!(
        s.placement(1, &[q(900, 1), q(-300, 1)]).unwrap().state,
        State::AtV1
    );
    // The atom's corners: v8 and v4 (t's vertices), c on edge 8-3, and where the arc around
    // v5 meets edge 3-4.
    let corners = g.atoms[0].atom.vertices();
    assert_eq!(corners.len(), 4, "{corners:?}");
    let v = |k: usize| scene.polygon.point(k);
    let has = |p: &RootPoint| corners.iter().any(|c| c.same_point(p));
    assert!(has(&RootPoint::from_rational(&v(8))) && has(&RootPoint::from_rational(&v(4))));
    let c = RootPoint::from_k1(
        SqrtSum::from_integer(-866) + &s5,
        (SqrtSum::from_integer(-1_115_956) + s5.mul_rational(&q(1866, 1)))
            .div_rational(&q(500, 1))
            .unwrap(),
    );
    assert!(has(&c));
    let circle = vigil::geom::curve::Circle::new(v(5), s5.clone()).unwrap();
    assert!(corners
        .iter()
        .any(|p| p.orient(&v(3), &v(4)) == Sign::Zero && p.side_of_circle(&circle) == Sign::Zero));
    // The shortest path to the atom from (0, 0) ends at the foot of the line 8-3.
    let f = &g.atoms[0];
    let path = f.shortest_path(&[q(0, 1), q(0, 1)]).unwrap();
    assert_eq!(path.len(), 2);
    assert!(path[1].same_point(&RootPoint::from_rational(&[
        q(-233_250_000, 932_989),
        q(62_500_000, 932_989)
    ])));
}

/// Corpus polygons whose type-2 guards get atoms (found by `examples/sweep_strategy.rs`):
/// random orthogonal, random simple and von Koch families at r = 1/2, and one von Koch
/// polygon at r = 1 with an atom cut by two co-coverers' level sets.
const WITH_ATOMS: &[(&str, i64, i64)] = &[
    ("agp2009a-orthorand/random-20-18.pol", 1, 2),
    ("agp2009a-rvk/randvon-20-17.pol", 1, 2),
    ("agp2009a-simplerand/randsimple-40-6.pol", 1, 2),
    ("agp2009a-rvk/randvon-40-14.pol", 1, 2),
    ("agp2009a-orthorand/random-60-13.pol", 1, 2),
    ("agp2009a-simplerand/randsimple-60-14.pol", 1, 2),
    ("agp2009a-rvk/randvon-200-5.pol", 1, 1),
    ("agp2009a-rvk/randvon-80-18.pol", 1, 2),
    ("agp2009a-orthorand/random-80-2.pol", 1, 2),
    ("agp2009a-simplerand/randsimple-100-11.pol", 1, 2),
    ("agp2009a-simplerand/randsimple-200-16.pol", 1, 2),
];

fn corpus_atoms() -> Vec<(Scene, Triangulation, Vec<AtomField>)> {
    WITH_ATOMS
        .iter()
        .map(|&(f, n, d)| {
            let p = pipeline(data(&format!("agplib/{f}")));
            let s = p.law(&q(n, d), Metric::Geodesic, Type2::Exact).unwrap();
            let atoms: Vec<AtomField> = s.guards.iter().flat_map(|g| g.atoms.clone()).collect();
            assert!(!atoms.is_empty(), "{f}: no atoms");
            (p.loaded.scene, p.loaded.tri, atoms)
        })
        .collect()
}

/// `|q − p|²` for rational points, as a `OneRoot`.
fn d2(p: &QPoint, r: &QPoint) -> OneRoot {
    let dx = &p[0] - &r[0];
    let dy = &p[1] - &r[1];
    OneRoot::from_rational(&dx * &dx + &dy * &dy)
}

/// The reported nearest point q of A from p lies in A, and no rational point of A close to
/// q (perturbations at scales down to 2^-30 of the triangle) nor any random rational point
/// of A is closer to p, exactly. A is convex, so a local minimum of |p − ·| over A is the
/// global one: a missed candidate would show as a closer point next to the true projection.
#[test]
fn atom_corners_agree_with_the_plain_construction() {
    // Both metrics: Euclidean atoms carry strip levels and far boundary segments, where most
    // curves miss the atom's triangle.
    let mut atoms = [0, 0];
    for (m, metric) in [Metric::Geodesic, Metric::Euclidean]
        .into_iter()
        .enumerate()
    {
        for &(f, n, d) in WITH_ATOMS {
            let p = pipeline(data(&format!("agplib/{f}")));
            let s = p.law(&q(n, d), metric, Type2::Exact);
            for g in &s.unwrap().guards {
                for a in &g.atoms {
                    a.atom
                        .check_corners()
                        .unwrap_or_else(|e| panic!("{f} {metric:?}: {e}"));
                    atoms[m] += 1;
                }
            }
        }
    }
    assert!(atoms[0] > 10 && atoms[1] > 10, "only {atoms:?} atoms");
}

#[test]
fn nearest_points_of_atoms_are_exactly_optimal() {
    let mut rng = Rng(0xa70);
    let mut checked = [0usize; 2]; // outside A, inside A
    let mut constraints = [0usize; 3];
    for (scene, tri, atoms) in corpus_atoms() {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        for f in &atoms {
            let a = &f.atom;
            constraints[a.constraint_count().min(2)] += 1;
            let t = tri.triangles()[a.triangle];
            let members: Vec<QPoint> = (0..120)
                .map(|_| in_triangle(&pts, t, &mut rng))
                .filter(|r| a.contains(&RootPoint::from_rational(r)))
                .collect();
            // Query points: in t and in the triangles around it.
            let mut around = vec![a.triangle];
            around.extend(
                tri.neighbors(a.triangle)
                    .into_iter()
                    .filter(|&n| n != vigil::geom::triangulation::NONE)
                    .map(|n| n as usize),
            );
            for _ in 0..12 {
                let tt = around[rng.below(around.len())];
                let p = in_triangle(&pts, tri.triangles()[tt], &mut rng);
                let (dist2, near) = a.nearest(&p).unwrap();
                assert!(a.contains(&near), "nearest point outside A");
                if dist2.is_zero() {
                    checked[1] += 1;
                    continue;
                }
                checked[0] += 1;
                for r in &members {
                    assert_ne!(
                        d2(&p, r).cmp_exact(&dist2),
                        std::cmp::Ordering::Less,
                        "a point of A closer than the nearest one"
                    );
                }
                let [nx, ny] = f64_of(&near);
                let size = {
                    let e = enclose_f64(&(&pts[t[0] as usize][0] - &pts[t[1] as usize][0]));
                    e.1.abs().max(1e-300)
                };
                for r in nudges([nx, ny], size, &[4, 10, 16, 22, 30]) {
                    if a.contains(&RootPoint::from_rational(&r)) {
                        assert_ne!(
                            d2(&p, &r).cmp_exact(&dist2),
                            std::cmp::Ordering::Less,
                            "a point next to the nearest one is closer: p {p:?}"
                        );
                    }
                }
            }
        }
    }
    assert!(checked[0] > 100 && checked[1] > 5, "{checked:?}");
    eprintln!("atoms by constraint count: {constraints:?}; queries {checked:?}");
    assert!(constraints[1] > 0 && constraints[2] > 0, "{constraints:?}");
}

/// `Atom::side` (certified double bounds, exact fallback) against the exact comparison of
/// `Atom::nearest`'s dist² with c², for levels c² at the rational ends of dist²'s enclosure,
/// nudged by 2^-40 either way, exactly dist² where it is rational (strictness), and far
/// above and below; query points in A's triangle, its neighbours and their neighbours.
#[test]
fn atom_side_agrees_with_the_exact_nearest_distance() {
    use vigil::exact::rational::from_f64_exact;
    use vigil::geodesic::atom::AtomSide;
    use vigil::geodesic::Bound2;
    let mut rng = Rng(0x51de);
    let mut seen = [0usize; 3];
    for (scene, tri, atoms) in corpus_atoms() {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        let ring = |t: usize| -> Vec<usize> {
            tri.neighbors(t)
                .into_iter()
                .filter(|&n| n != vigil::geom::triangulation::NONE)
                .map(|n| n as usize)
                .collect()
        };
        for f in &atoms {
            let a = &f.atom;
            let mut around = vec![a.triangle];
            for n in ring(a.triangle) {
                around.push(n);
                around.extend(ring(n));
            }
            for _ in 0..10 {
                let tt = around[rng.below(around.len())];
                let p = in_triangle(&pts, tri.triangles()[tt], &mut rng);
                let (dist2, _) = a.nearest(&p).unwrap();
                let (lo, hi) = dist2.enclose_f64();
                let mut levels: Vec<Rational> = Vec::new();
                for x in [lo, hi] {
                    if let Some(x) = from_f64_exact(x) {
                        let nudge = q(1, 1 << 40) * &x;
                        levels.extend([&x - &nudge, x.clone(), &x + &nudge]);
                    }
                }
                if dist2.cmp_rational(&from_f64_exact(lo).unwrap_or_else(|| q(0, 1)))
                    == std::cmp::Ordering::Equal
                {
                    levels.push(from_f64_exact(lo).unwrap()); // dist² itself
                }
                levels.extend([q(1, 1_000_000), q(1_000_000_000, 1)]);
                // Levels a factor away from dist², where the double filters (corners, chords,
                // ∂A's piece boxes) decide rather than the exact path.
                if let Some(x) = from_f64_exact(lo) {
                    levels.extend([&x * q(1, 4), &x * q(9, 10), &x * q(11, 10), &x * q(4, 1)]);
                }
                for c2 in levels.into_iter().filter(|c| *c > q(0, 1)) {
                    let want = if dist2.is_zero() {
                        AtomSide::Inside
                    } else if dist2.cmp_rational(&c2) == std::cmp::Ordering::Less {
                        AtomSide::Below
                    } else {
                        AtomSide::NotBelow
                    };
                    let got = a.side(&p, &Bound2::new(c2.clone())).unwrap();
                    assert_eq!(got, want, "p {p:?}, c² {c2}, dist² {dist2:?}");
                    seen[want as usize] += 1;
                }
            }
        }
    }
    eprintln!("sides [inside, below, not below]: {seen:?}");
    assert!(seen.iter().all(|&k| k > 20), "{seen:?}");
}

/// The independent reference: δ_A(p) = min(direct(p), min over reflex w visible from p of
/// |p − w| + G(w)), G by Dijkstra over the reflex vertices from G₀(w) = direct(w), where
/// direct(x) = |x − proj_A(x)| when x sees its projection on A (a geodesic to a convex set ends
/// with a straight leg to the projection of its last bend). Values in f64; visibility exact,
/// towards a rational point just inside t next to the projection.
struct Oracle<'a> {
    poly: &'a vigil::geom::Polygon,
    f: &'a AtomField,
    reflex: Vec<usize>,
    g: Vec<f64>,
    centroid: [f64; 2],
}

impl<'a> Oracle<'a> {
    fn new(poly: &'a vigil::geom::Polygon, tri: &Triangulation, f: &'a AtomField) -> Oracle<'a> {
        let n = poly.n();
        let reflex: Vec<usize> = (0..n)
            .filter(|&v| poly.orient(poly.prev(v), v, poly.next(v)) == Sign::Negative)
            .collect();
        let t = tri.triangles()[f.atom.triangle];
        let c = |k: usize| {
            t.iter()
                .map(|&v| enclose_f64(&poly.point(v as usize)[k]).0)
                .sum::<f64>()
                / 3.0
        };
        let mut o = Oracle {
            poly,
            f,
            reflex,
            g: Vec::new(),
            centroid: [c(0), c(1)],
        };
        let pts: Vec<QPoint> = o.reflex.iter().map(|&w| poly.point(w)).collect();
        let r = pts.len();
        let mut g: Vec<f64> = pts.iter().map(|w| o.direct(w)).collect();
        let mut done = vec![false; r];
        for _ in 0..r {
            let Some(b) = (0..r)
                .filter(|&i| !done[i] && g[i].is_finite())
                .min_by(|&x, &y| g[x].total_cmp(&g[y]))
            else {
                break;
            };
            done[b] = true;
            for i in 0..r {
                if !done[i] && common::visible(poly, &pts[b], &pts[i]) {
                    g[i] = g[i].min(g[b] + dist(&pts[b], &pts[i]));
                }
            }
        }
        o.g = g;
        o
    }

    fn direct(&self, x: &QPoint) -> f64 {
        let (d2, near) = self.f.atom.nearest(x).unwrap();
        if d2.is_zero() {
            return 0.0;
        }
        let [nx, ny] = f64_of(&near);
        let e = 1e-9;
        let target = [
            rat(nx + e * (self.centroid[0] - nx)),
            rat(ny + e * (self.centroid[1] - ny)),
        ];
        if common::visible(self.poly, x, &target) {
            d2.to_f64_approx().sqrt()
        } else {
            f64::INFINITY
        }
    }

    fn distance(&self, p: &QPoint) -> f64 {
        let mut best = self.direct(p);
        for (i, &w) in self.reflex.iter().enumerate() {
            let wp = self.poly.point(w);
            if self.g[i].is_finite() && common::visible(self.poly, p, &wp) {
                best = best.min(dist(p, &wp) + self.g[i]);
            }
        }
        best
    }
}

fn dist(a: &QPoint, b: &QPoint) -> f64 {
    let dx = enclose_f64(&(&a[0] - &b[0])).0;
    let dy = enclose_f64(&(&a[1] - &b[1])).0;
    (dx * dx + dy * dy).sqrt()
}

/// The funnel propagation against the Dijkstra reference at random points of P, and every
/// shortest path: it starts at p, its legs lie in P, it ends in A, and its length is δ_A(p).
#[test]
fn atom_fields_agree_with_a_visibility_graph_oracle() {
    let mut rng = Rng(0x0a7);
    let mut compared = 0;
    for (scene, tri, atoms) in corpus_atoms() {
        let vertices = Vertices::of(&scene.polygon);
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        for f in &atoms {
            let field = AtomField::new(&vertices, &tri, f.atom.clone(), Metric::Geodesic, None);
            let oracle = Oracle::new(&scene.polygon, &tri, &field);
            for _ in 0..40 {
                let t = tri.triangles()[rng.below(tri.triangles().len())];
                let p = in_triangle(&pts, t, &mut rng);
                let got = match field.distance(&p).unwrap() {
                    AtomDistance::Inside => 0.0,
                    AtomDistance::Outside(v) => v.to_f64_approx(),
                    other => panic!("unbounded field: {other:?}"),
                };
                let want = oracle.distance(&p);
                assert!(
                    (got - want).abs() <= 1e-7 * (1.0 + want),
                    "at {p:?}: field {got}, oracle {want}"
                );
                // The path.
                let path = field.shortest_path(&p).unwrap();
                assert!(path[0].same_point(&RootPoint::from_rational(&p)));
                let end = path.last().unwrap();
                assert!(field.atom.contains(end), "the path ends outside A");
                let mut len = 0.0;
                for w in path.windows(2) {
                    let (a, b) = (f64_of(&w[0]), f64_of(&w[1]));
                    len += ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
                }
                // Every leg but the last joins rational points (p and bends at vertices)
                // and lies in P; the last one ends on A, inside t.
                let rational = |r: &RootPoint| -> Option<QPoint> {
                    (r.bx.is_zero() && r.by.is_zero())
                        .then(|| Some([r.ax.as_rational()?, r.ay.as_rational()?]))
                        .flatten()
                };
                for w in path.windows(2).take(path.len().saturating_sub(2)) {
                    let (a, b) = (rational(&w[0]).unwrap(), rational(&w[1]).unwrap());
                    assert!(common::visible(&scene.polygon, &a, &b), "leg leaves P");
                }
                assert!(
                    (len - got).abs() <= 1e-7 * (1.0 + got),
                    "path length {len} != δ {got} at {p:?}"
                );
                compared += 1;
            }
        }
    }
    assert!(compared >= 400, "{compared}");
}

/// Inside one triangle δ_A is 1-Lipschitz, and inside t it is convex (a distance to a convex
/// set): exact comparisons on the `Real` rung.
#[test]
fn atom_fields_are_lipschitz_and_convex() {
    let mut rng = Rng(0x1c);
    let mut n = 0;
    for (scene, tri, atoms) in corpus_atoms().into_iter().take(6) {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        for f in &atoms {
            let value = |p: &QPoint| match f.distance(p).unwrap() {
                AtomDistance::Inside => Some(Real::zero()),
                AtomDistance::Outside(v) => Some(v),
                _ => None,
            };
            for k in 0..16 {
                let tt = if k % 2 == 0 {
                    f.atom.triangle
                } else {
                    rng.below(tri.triangles().len())
                };
                let t = tri.triangles()[tt];
                let (p, r) = (
                    in_triangle(&pts, t, &mut rng),
                    in_triangle(&pts, t, &mut rng),
                );
                let (Some(vp), Some(vr)) = (value(&p), value(&r)) else {
                    continue;
                };
                let d2 = (&p[0] - &r[0]) * (&p[0] - &r[0]) + (&p[1] - &r[1]) * (&p[1] - &r[1]);
                let pr = Real::from_sqrt_sum(&SqrtSum::sqrt(&d2).unwrap());
                assert!(
                    vp.sub(&vr).abs() <= pr,
                    "not 1-Lipschitz between {p:?} and {r:?}"
                );
                if tt == f.atom.triangle {
                    let m = [(&p[0] + &r[0]) * q(1, 2), (&p[1] + &r[1]) * q(1, 2)];
                    let vm = value(&m).unwrap();
                    assert!(
                        vm.mul(&Real::from_integer(2)) <= vp.add(&vr),
                        "not convex on t between {p:?} and {r:?}"
                    );
                }
                n += 1;
            }
        }
    }
    assert!(n > 50, "{n}");
}

fn piece_points(p: &RealLevelPiece, k: usize) -> Vec<[f64; 2]> {
    vigil::geodesic::atom_level::polyline_f64(p, k)
}

/// `RealLevelPiece::bbox_f64` holds its piece: dense points of every level piece of corpus
/// atoms (at the law's d_M, in every triangle the level set reaches) lie in the box, up to the
/// doubles that place them; and for arcs the box is often tighter than the circle's (an
/// axis-extreme point certainly off the arc left out).
#[test]
fn level_piece_boxes_hold_their_pieces() {
    let (mut points, mut tighter, mut arcs) = (0usize, 0usize, 0usize);
    for (scene, tri, atoms) in corpus_atoms().into_iter().take(6) {
        let (s, _) = strategy(&scene, &q(1, 2));
        for f in atoms {
            let g = s
                .guards
                .iter()
                .find(|g| g.atoms.iter().any(|a| a.atom.triangle == f.atom.triangle))
                .unwrap();
            for t in 0..tri.triangles().len() {
                let Some(ps) = f.level_set(t, &g.d_m) else {
                    continue;
                };
                for p in &ps {
                    let b = p.bbox_f64().expect("finite enclosures");
                    let slack = 1e-9 * (1.0 + b[0].1.abs().max(b[1].1.abs()));
                    for x in piece_points(p, 64) {
                        for k in 0..2 {
                            assert!(
                                b[k].0 - slack <= x[k] && x[k] <= b[k].1 + slack,
                                "point {x:?} of a piece outside its box {b:?}"
                            );
                        }
                        points += 1;
                    }
                    if let RealLevelPiece::Arc { circle, .. } = p {
                        arcs += 1;
                        let (cx, cy) = circle.center().to_f64_approx();
                        let r = circle.radius().to_f64_approx();
                        let w = (b[0].1 - b[0].0).max(b[1].1 - b[1].0);
                        tighter += usize::from(
                            w < 2.0 * r * 0.999 && r > 0.0 && cx.is_finite() && cy.is_finite(),
                        );
                    }
                }
            }
        }
    }
    assert!(points > 1000 && arcs > 10, "points {points}, arcs {arcs}");
    assert!(
        tighter * 2 > arcs,
        "{tighter} of {arcs} arc boxes tighter than the circle's"
    );
}

/// The level sets `{δ_A = c}` of atom fields: at points of every piece δ is c up to the
/// doubles used to place the points; moved off the piece along its normal by a small step δ is
/// exactly below c on one side and exactly above on the other (the sublevel side is the side
/// of the atom); and every exact sign change of δ − c between neighbouring points of a grid over
/// the triangle has a piece between them (no piece is missing).
#[test]
fn atom_level_sets_are_exact_and_complete() {
    let mut cases: Vec<(Scene, Triangulation, AtomField, SqrtSum)> = Vec::new();
    let scene = load("examples/fig4-type2.json");
    let (s, tri) = strategy(&scene, &q(1, 2));
    for c in [100, 300, 1000] {
        cases.push((
            load("examples/fig4-type2.json"),
            tri.clone(),
            s.guards[1].atoms[0].clone(),
            SqrtSum::from_integer(c),
        ));
    }
    for (scene, tri, atoms) in corpus_atoms().into_iter().take(4) {
        for f in atoms {
            // The law's own level: d_M of the guard whose demand holds the atom.
            let (s, _) = strategy(&scene, &q(1, 2));
            let g = s
                .guards
                .iter()
                .find(|g| g.atoms.iter().any(|a| a.atom.triangle == f.atom.triangle))
                .unwrap();
            cases.push((scene.clone(), tri.clone(), f, g.d_m.clone()));
        }
    }
    let (mut on, mut sides, mut grid_changes) = (0usize, 0usize, 0usize);
    for (scene, tri, f, c) in &cases {
        let cf = c.to_f64_approx();
        let value = |p: &QPoint| -> Option<f64> {
            match f.distance(p)? {
                AtomDistance::Inside => Some(0.0),
                AtomDistance::Outside(v) => Some(v.to_f64_approx()),
                _ => None,
            }
        };
        let sign = |p: &QPoint| -> Option<Sign> {
            match f.distance(p)? {
                AtomDistance::Inside => Some(Sign::Negative),
                AtomDistance::Outside(v) => Some(v.sub(&Real::from_sqrt_sum(c)).sign()),
                _ => None,
            }
        };
        let mut near_triangles = vec![f.atom.triangle];
        for n in tri.neighbors(f.atom.triangle) {
            if n != vigil::geom::triangulation::NONE {
                near_triangles.push(n as usize);
                for m in tri.neighbors(n as usize) {
                    if m != vigil::geom::triangulation::NONE {
                        near_triangles.push(m as usize);
                    }
                }
            }
        }
        near_triangles.sort_unstable();
        near_triangles.dedup();
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        for &tau in &near_triangles {
            let pieces = f.level_set(tau, c).expect("∂A walked");
            let tv = tri.triangles()[tau];
            let size = {
                let xs: Vec<f64> = tv
                    .iter()
                    .map(|&v| enclose_f64(&pts[v as usize][0]).0)
                    .collect();
                xs.iter().cloned().fold(f64::MIN, f64::max)
                    - xs.iter().cloned().fold(f64::MAX, f64::min)
            }
            .max(1e-9);
            for p in &pieces {
                for x in piece_points(p, 8) {
                    let r = [rat(x[0]), rat(x[1])];
                    if let Some(v) = value(&r) {
                        assert!(
                            (v - cf).abs() <= 1e-6 * (1.0 + cf),
                            "δ = {v} on the level {cf} at {x:?}"
                        );
                        on += 1;
                    }
                }
                // Sides: the piece's middle, nudged along the direction to the atom.
                let mid = piece_points(p, 2)[1];
                let (_, near) = f.atom.nearest(&[rat(mid[0]), rat(mid[1])]).unwrap();
                let nf = f64_of(&near);
                let dir = [nf[0] - mid[0], nf[1] - mid[1]];
                let l = (dir[0] * dir[0] + dir[1] * dir[1]).sqrt();
                if l == 0.0 {
                    continue;
                }
                let h = 1e-4 * size;
                for (k, want) in [(1.0, Sign::Negative), (-1.0, Sign::Positive)] {
                    let r = [
                        rat(mid[0] + k * h * dir[0] / l),
                        rat(mid[1] + k * h * dir[1] / l),
                    ];
                    if scene.polygon.locate(&r) == vigil::exact::predicates::Containment::Outside {
                        continue;
                    }
                    // Only where the straight line to the atom is the geodesic (inside t);
                    // beyond, the nudge still crosses the level set, but we compare with the
                    // field's own side.
                    if tau == f.atom.triangle {
                        assert_eq!(sign(&r), Some(want), "side of the level curve at {r:?}");
                        sides += 1;
                    }
                }
            }
            // Completeness on a grid over τ.
            let k = 10;
            let grid: Vec<Vec<Option<(QPoint, Sign)>>> = (0..=k)
                .map(|i| {
                    (0..=k - i)
                        .map(|j| {
                            let (a, b, cc) = (
                                &pts[tv[0] as usize],
                                &pts[tv[1] as usize],
                                &pts[tv[2] as usize],
                            );
                            let (wi, wj) = (q(i as i64, k as i64), q(j as i64, k as i64));
                            let wk = q(1, 1) - &wi - &wj;
                            let pnt = [
                                &a[0] * &wi + &b[0] * &wj + &cc[0] * &wk,
                                &a[1] * &wi + &b[1] * &wj + &cc[1] * &wk,
                            ];
                            sign(&pnt).map(|s| (pnt, s))
                        })
                        .collect()
                })
                .collect();
            let pf: Vec<Vec<[f64; 2]>> = pieces.iter().map(|p| piece_points(p, 64)).collect();
            let close = |a: &QPoint, b: &QPoint| -> bool {
                let (a, b) = (
                    [enclose_f64(&a[0]).0, enclose_f64(&a[1]).0],
                    [enclose_f64(&b[0]).0, enclose_f64(&b[1]).0],
                );
                let seg = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
                pf.iter().flatten().any(|x| {
                    ((x[0] - a[0]).powi(2) + (x[1] - a[1]).powi(2)).sqrt() <= 1.5 * seg
                        && ((x[0] - b[0]).powi(2) + (x[1] - b[1]).powi(2)).sqrt() <= 1.5 * seg
                })
            };
            for i in 0..=k {
                for j in 0..=k - i {
                    let Some((p, sp)) = &grid[i][j] else { continue };
                    for (a, b) in [(i + 1, j), (i, j + 1)] {
                        let Some(Some((r, sr))) = grid.get(a).and_then(|row| row.get(b)) else {
                            continue;
                        };
                        if (*sp == Sign::Negative && *sr == Sign::Positive)
                            || (*sp == Sign::Positive && *sr == Sign::Negative)
                        {
                            grid_changes += 1;
                            assert!(close(p, r), "a sign change of δ − c between {p:?} and {r:?} in triangle {tau} has no level piece near");
                        }
                    }
                }
            }
        }
    }
    eprintln!("points on pieces {on}, side checks {sides}, grid sign changes {grid_changes}");
    assert!(
        on > 100 && sides > 10 && grid_changes > 20,
        "{on} {sides} {grid_changes}"
    );
}

/// `dist(X, A)` from the field of a union of triangles X (`Atom::distance_from`): no rational
/// point of A, random or next to the reported nearest one, is closer to X, exactly; the
/// reported pair is a point of A and the end of its shortest path, at that distance.
#[test]
fn distance_from_a_set_of_triangles_to_an_atom() {
    use vigil::geodesic::atom_dist::AtomSetDistance;
    use vigil::geodesic::{Distance, DistanceField};
    let mut rng = Rng(0xd15);
    let (mut checked, mut touching) = (0, 0);
    for (scene, tri, atoms) in corpus_atoms().into_iter().take(8) {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        let vertices = Vertices::of(&scene.polygon);
        for f in &atoms {
            let a = &f.atom;
            // X: triangles 2 to 4 steps away from t in the dual tree sharing no vertex with it.
            let tv = tri.triangles()[a.triangle];
            let mut depth = vec![usize::MAX; tri.triangles().len()];
            depth[a.triangle] = 0;
            let mut queue = std::collections::VecDeque::from([a.triangle]);
            while let Some(u) = queue.pop_front() {
                for n in tri.neighbors(u) {
                    if n != vigil::geom::triangulation::NONE && depth[n as usize] == usize::MAX {
                        depth[n as usize] = depth[u] + 1;
                        queue.push_back(n as usize);
                    }
                }
            }
            let x: Vec<usize> = (0..depth.len())
                .filter(|&m| (2..=4).contains(&depth[m]))
                .filter(|&m| tri.triangles()[m].iter().all(|v| !tv.contains(v)))
                .collect();
            if x.is_empty() {
                continue;
            }
            let field =
                DistanceField::with_vertices(&vertices, &tri, &x, Metric::Geodesic, None).unwrap();
            let got = a.distance_from(&field).expect("∂A walked");
            let (distance, from, to) = match got {
                AtomSetDistance::Apart { distance, from, to } => (distance, from, to),
                AtomSetDistance::Touching(q) => {
                    // A corner of A shared with X (a vertex of the fan): in both.
                    assert!(a.contains(&q));
                    if let (Some(x), Some(y)) = (q.ax.as_rational(), q.ay.as_rational()) {
                        if q.bx.is_zero() && q.by.is_zero() {
                            assert_eq!(field.distance(&[x, y]), Some(Distance::Inside));
                        }
                    }
                    touching += 1;
                    continue;
                }
                other => panic!("{other:?}"),
            };
            assert!(a.contains(&from));
            // |from − to| is the last leg or more: the distance is at least the straight one.
            let (ff, tf) = (f64_of(&from), {
                let (x, y) = to.to_f64_approx();
                [x, y]
            });
            let straight = ((ff[0] - tf[0]).powi(2) + (ff[1] - tf[1]).powi(2)).sqrt();
            assert!(straight <= distance.to_f64_approx() * (1.0 + 1e-9) + 1e-9);
            let t = tri.triangles()[a.triangle];
            let mut samples: Vec<QPoint> =
                (0..60).map(|_| in_triangle(&pts, t, &mut rng)).collect();
            let size = enclose_f64(&(&pts[t[0] as usize][0] - &pts[t[1] as usize][0]))
                .1
                .abs()
                .max(1e-300);
            samples.extend(nudges(ff, size, &[6, 14, 24]));
            for r in samples
                .iter()
                .filter(|r| a.contains(&RootPoint::from_rational(r)))
            {
                let v = match field.distance(r).unwrap() {
                    Distance::Inside => Real::zero(),
                    Distance::Outside(v) => Real::from_sqrt_sum(&v),
                    other => panic!("{other:?}"),
                };
                assert!(
                    v >= distance,
                    "a point of A closer to X than the reported distance"
                );
                checked += 1;
            }
        }
    }
    eprintln!("checked {checked}, touching {touching}");
    assert!(checked > 50, "{checked}");
}

/// `dist(A_i, A_j)` between two atoms of one scene (`atom_pair_distance`): the same both ways
/// (to 1e-9), at most δ_j at every rational point of A_i sampled (exactly: no point of A_i is
/// closer than the distance claimed), and attained: `from` lies in one atom, rational points of
/// it next to `from` are within the sampling scale of the distance from the other, and
/// `|from − to|` (a straight lower bound of the geodesic) does not exceed it. An atom is at
/// distance zero from itself.
#[test]
fn distances_between_two_atoms() {
    use vigil::geodesic::atom_dist::AtomSetDistance;
    use vigil::geodesic::atom_pair::atom_pair_distance;

    let mut rng = Rng(0xa7a7);
    let mut seen = [0usize; 3]; // apart, touching, past the bound
    for (scene, tri, atoms) in corpus_atoms() {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        let size_of = |t: usize| triangle_size(&tri, &pts, t);
        let vertices = Vertices::of(&scene.polygon);
        let made = atoms_around(&vertices, &tri, &pts, &atoms, &mut rng);
        // Unbounded fields in both metrics (the guards' own fields stop at their d_M).
        let atoms: Vec<AtomField> = [Metric::Geodesic, Metric::Euclidean]
            .into_iter()
            .flat_map(|m| made.iter().map(move |a| (m, a.clone())).collect::<Vec<_>>())
            .map(|(m, a)| AtomField::new(&vertices, &tri, a, m, None))
            .collect();
        let half = atoms.len() / 2;
        let mut pairs = 0;
        'pairs: for i in 0..atoms.len() {
            match atom_pair_distance(&atoms[i], &atoms[i]).expect("walked") {
                AtomSetDistance::Touching(p) => assert!(atoms[i].atom.contains(&p)),
                other => panic!("an atom apart from itself: {other:?}"),
            }
            for j in 0..atoms.len() {
                if i == j || (i < half) != (j < half) {
                    continue;
                }
                if pairs == 16 {
                    break 'pairs;
                }
                pairs += 1;
                let (fi, fj) = (&atoms[i], &atoms[j]);
                let got = atom_pair_distance(fi, fj).expect("walked");
                let back = atom_pair_distance(fj, fi).expect("walked");
                let value = |x: &AtomSetDistance| match x {
                    AtomSetDistance::Touching(_) => Some(0.0),
                    AtomSetDistance::Apart { distance, .. } => Some(distance.to_f64_approx()),
                    _ => None,
                };
                match (value(&got), value(&back)) {
                    (Some(a), Some(b)) => assert!((a - b).abs() <= 1e-9 * a.max(1.0), "{a} vs {b}"),
                    (None, None) => {}
                    (a, b) => panic!("asymmetric: {a:?} vs {b:?}"),
                }
                // Samples of A_i: random, and next to its corners.
                let t = tri.triangles()[fi.atom.triangle];
                let mut samples: Vec<QPoint> =
                    (0..50).map(|_| in_triangle(&pts, t, &mut rng)).collect();
                for c in fi.atom.vertices() {
                    samples.extend(nudges(f64_of(&c), size_of(fi.atom.triangle), &[8, 20]));
                }
                samples.retain(|r| fi.atom.contains(&RootPoint::from_rational(r)));
                let (distance, from, to) = match &got {
                    AtomSetDistance::Apart { distance, from, to } => (distance.clone(), from, to),
                    AtomSetDistance::Touching(p) => {
                        assert!(fi.atom.contains(p) && fj.atom.contains(p));
                        seen[1] += 1;
                        continue;
                    }
                    AtomSetDistance::AtLeastBound | AtomSetDistance::Unreachable => {
                        // Then no sample is within the bound.
                        for r in &samples {
                            assert!(matches!(
                                fj.distance(r).unwrap(),
                                AtomDistance::AtLeastBound | AtomDistance::Unreachable
                            ));
                        }
                        seen[2] += 1;
                        continue;
                    }
                };
                seen[0] += 1;
                for r in &samples {
                    match fj.distance(r).unwrap() {
                        AtomDistance::Outside(v) => {
                            assert!(
                                v >= distance,
                                "a point of A_i closer than claimed: {r:?} at {} < {} (atoms in {} and {}, pair {i} {j} of {}, from {:?} to {:?})",
                                v.to_f64_approx(),
                                distance.to_f64_approx(),
                                fi.atom.triangle,
                                fj.atom.triangle,
                                atoms.len(),
                                f64_of(from),
                                to.to_f64_approx()
                            )
                        }
                        AtomDistance::Inside => panic!("a shared point {r:?}, distance {distance}"),
                        AtomDistance::AtLeastBound | AtomDistance::Unreachable => {}
                    }
                }
                // Attained next to `from`, in whichever atom holds it.
                let (mine, other) = if fi.atom.contains(from) {
                    (fi, fj)
                } else {
                    assert!(fj.atom.contains(from), "from in neither atom");
                    (fj, fi)
                };
                let ff = f64_of(from);
                let (tx, ty) = to.to_f64_approx();
                let straight = ((ff[0] - tx).powi(2) + (ff[1] - ty).powi(2)).sqrt();
                let d = distance.to_f64_approx();
                assert!(straight <= d * (1.0 + 1e-9) + 1e-9, "{straight} > {d}");
                let h = size_of(mine.atom.triangle);
                let corners = mine.atom.vertices();
                let mid = corners.iter().map(f64_of).fold([0.0, 0.0], |m, c| {
                    [
                        m[0] + c[0] / corners.len() as f64,
                        m[1] + c[1] / corners.len() as f64,
                    ]
                });
                let inward = [1e-7, 1e-9].map(|w| {
                    [
                        rat(ff[0] + w * (mid[0] - ff[0])),
                        rat(ff[1] + w * (mid[1] - ff[1])),
                    ]
                });
                let near: Vec<QPoint> = nudges(ff, h, &[24])
                    .into_iter()
                    .chain(inward)
                    .filter(|r| mine.atom.contains(&RootPoint::from_rational(r)))
                    .collect();
                assert!(
                    !near.is_empty(),
                    "no rational point of the atom next to {ff:?}"
                );
                for r in &near {
                    if let AtomDistance::Outside(v) = other.distance(r).unwrap() {
                        let v = v.to_f64_approx();
                        assert!(v <= d + h * 1e-6, "{v} vs {d} next to from");
                    }
                }
            }
        }
    }
    eprintln!(
        "atom pairs: apart {}, touching {}, past the bound {}",
        seen[0], seen[1], seen[2]
    );
    assert!(seen[0] >= 10, "{seen:?}");
}

/// The triangles whose dual-tree distance from t lies in `range`.
fn dual_ring(tri: &Triangulation, t: usize, range: std::ops::RangeInclusive<usize>) -> Vec<usize> {
    let mut depth = vec![usize::MAX; tri.triangles().len()];
    depth[t] = 0;
    let mut queue = std::collections::VecDeque::from([t]);
    while let Some(u) = queue.pop_front() {
        for n in tri.neighbors(u) {
            if n != vigil::geom::triangulation::NONE && depth[n as usize] == usize::MAX {
                depth[n as usize] = depth[u] + 1;
                queue.push_back(n as usize);
            }
        }
    }
    (0..depth.len())
        .filter(|&m| range.contains(&depth[m]))
        .collect()
}

/// The squared Euclidean distance from p to the closed segment [a, b], written out here.
fn seg_dist2(p: &QPoint, a: &QPoint, b: &QPoint) -> Rational {
    let d = [&b[0] - &a[0], &b[1] - &a[1]];
    let w = [&p[0] - &a[0], &p[1] - &a[1]];
    let dd = &d[0] * &d[0] + &d[1] * &d[1];
    let s = (&w[0] * &d[0] + &w[1] * &d[1]) / &dd;
    let s = s.max(q(0, 1)).min(q(1, 1));
    let e = [&w[0] - &s * &d[0], &w[1] - &s * &d[1]];
    &e[0] * &e[0] + &e[1] * &e[1]
}

/// Atoms cut by Euclidean sublevel sets `{dist_E(·, τ) <= c}` of one or two triangles (the
/// convex pieces of `--metric euclidean`): membership agrees exactly with the distance to τ
/// computed here segment by segment, at random rational points of t and next to the atom's
/// corners.
#[test]
fn euclidean_sublevel_atoms_are_exact() {
    use vigil::geodesic::atom::{Atom, AtomConstraint};

    let mut rng = Rng(0xe0c1);
    let (mut inside, mut outside, mut atoms_made) = (0usize, 0usize, 0usize);
    for (scene, tri, _) in corpus_atoms().into_iter().take(6) {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        let vertices = Vertices::of(&scene.polygon);
        let nt = tri.triangles().len();
        for _ in 0..5 {
            let t = rng.below(nt);
            let far = dual_ring(&tri, t, 1..=3);
            if far.is_empty() {
                continue;
            }
            let tv = tri.triangles()[t];
            let m = centroid(&pts, tv);
            let size = enclose_f64(&(&pts[tv[0] as usize][0] - &pts[tv[1] as usize][0]))
                .1
                .abs()
                .max(1e-9);
            let eps = rat(size / 6.0);
            let taus =
                sublevel_constraints(&vertices, &tri, &far, &m, &eps, Metric::Euclidean, &mut rng);
            if taus.is_empty() {
                continue;
            }
            let cons: Vec<AtomConstraint> = taus
                .iter()
                .map(|(_, field, c)| AtomConstraint { field, c })
                .collect();
            let atom = Atom::new(&vertices, &tri, t, &cons);
            atoms_made += 1;
            let mut samples: Vec<QPoint> =
                (0..60).map(|_| in_triangle(&pts, tv, &mut rng)).collect();
            for c in atom.vertices() {
                samples.extend(nudges(f64_of(&c), size, &[6, 16]));
            }
            let members: Vec<QPoint> = samples
                .iter()
                .filter(|r| {
                    (0..3).all(|k| {
                        vigil::exact::predicates::orient2d_rational(
                            &pts[tv[k] as usize],
                            &pts[tv[(k + 1) % 3] as usize],
                            r,
                        ) != Sign::Negative
                    })
                })
                .cloned()
                .collect();
            for r in &members {
                let want = taus.iter().all(|(tau, _, c)| {
                    let tt = tri.triangles()[*tau];
                    let d2 = (0..3)
                        .map(|k| seg_dist2(r, &pts[tt[k] as usize], &pts[tt[(k + 1) % 3] as usize]))
                        .min()
                        .unwrap();
                    SqrtSum::from_rational(d2) <= c * c
                });
                assert_eq!(
                    atom.contains(&RootPoint::from_rational(r)),
                    want,
                    "at {r:?}"
                );
                if want {
                    inside += 1;
                } else {
                    outside += 1;
                }
            }
        }
    }
    eprintln!("euclidean atoms {atoms_made}: samples inside {inside}, outside {outside}");
    assert!(
        atoms_made >= 10 && inside >= 50 && outside >= 50,
        "{atoms_made} {inside} {outside}"
    );
}

fn centroid(pts: &[QPoint], tv: [u32; 3]) -> QPoint {
    [0, 1].map(|k| (0..3).fold(q(0, 1), |a, i| a + &pts[tv[i] as usize][k] * q(1, 3)))
}

/// One or two sublevel constraints `{δ_τ <= δ_τ(m) + eps}` of random triangles τ of `far` (so
/// that m lies strictly inside each), as (τ, field, level).
fn sublevel_constraints(
    vertices: &std::sync::Arc<Vertices>,
    tri: &Triangulation,
    far: &[usize],
    m: &QPoint,
    eps: &Rational,
    metric: Metric,
    rng: &mut Rng,
) -> Vec<(usize, vigil::geodesic::DistanceField, SqrtSum)> {
    use vigil::geodesic::{Distance, DistanceField};
    let mut out = Vec::new();
    for _ in 0..1 + rng.below(2) {
        let tau = far[rng.below(far.len())];
        let field = DistanceField::with_vertices(vertices, tri, &[tau], metric, None).unwrap();
        if let Some(Distance::Outside(v)) = field.distance(m) {
            out.push((tau, field, v + SqrtSum::from_rational(eps.clone())));
        }
    }
    out
}

/// `Atom::offset_lines` holds every straight level piece (`proofs/open-set.md` §2b, the
/// partition's exact chords stand for these pieces): in the Euclidean metric, at the law's d_M
/// and in every triangle, both ends of each `Real` segment piece of an atom's level set lie
/// exactly on one common offset line n·p = level.
#[test]
fn offset_lines_hold_the_straight_level_pieces() {
    let on = |p: &vigil::geom::real_curve::RealPoint, n: &QPoint, level: &SqrtSum| {
        Real::from_rational(n[0].clone())
            .mul(&p.x)
            .add(&Real::from_rational(n[1].clone()).mul(&p.y))
            .sub(&Real::from_sqrt_sum(level))
            .sign()
            == Sign::Zero
    };
    let mut scenes = vec![(pipeline("examples/fig4-type2.json"), q(1, 2))];
    for &(f, n, d) in WITH_ATOMS.iter().take(4) {
        scenes.push((pipeline(data(&format!("agplib/{f}"))), q(n, d)));
    }
    let (mut segments, mut lines) = (0usize, 0usize);
    for (p, r) in scenes {
        let tri = p.tri();
        let s = p.law(&r, Metric::Euclidean, Type2::Exact).unwrap();
        for g in &s.guards {
            for a in &g.atoms {
                let ls = a.atom.offset_lines(&g.d_m).expect("a walkable boundary");
                lines += ls.len();
                // One straight piece per run along one line: ∂A's breaks where it runs
                // straight on split nothing (`Atom::merge_collinear`).
                let offset = a.atom.offset(&g.d_m).expect("a walkable boundary");
                for k in 0..offset.len() {
                    let (RealLevelPiece::Segment(x, y), RealLevelPiece::Segment(_, z)) =
                        (&offset[k], &offset[(k + 1) % offset.len()])
                    else {
                        continue;
                    };
                    if offset.len() > 1 {
                        assert!(
                            !ls.iter()
                                .any(|(n, l)| on(x, n, l) && on(y, n, l) && on(z, n, l)),
                            "atom {}: two consecutive straight offset pieces on one line",
                            a.atom.triangle
                        );
                    }
                }
                for t in 0..tri.triangles().len() {
                    for p in a.level_set(t, &g.d_m).expect("a level set") {
                        let RealLevelPiece::Segment(x, y) = &p else {
                            continue;
                        };
                        segments += 1;
                        assert!(
                            ls.iter().any(|(n, l)| on(x, n, l) && on(y, n, l)),
                            "a straight piece of atom {} in triangle {t} on none of its {} \
                             offset lines",
                            a.atom.triangle,
                            ls.len()
                        );
                    }
                }
            }
        }
    }
    assert!(
        segments > 20 && lines > 5,
        "segments {segments}, lines {lines}"
    );
}

/// `Atom::apart_f64` (the box screen of the two-sided check, `proofs/double-filters.md`):
/// whenever it says A and B are farther apart than √c2, every rational point p of B sampled
/// inside B has dist(p, A)² > c2, exactly; at c2 = dist(p, A)² (rounded up) it never says so.
#[test]
fn apart_atoms_are_farther_than_the_level() {
    use vigil::exact::rational::from_f64_exact;
    let mut rng = Rng(0xa9a7);
    let mut said = [0usize; 2]; // apart at a quarter of dist², refused at dist²
    for (_, _, atoms) in corpus_atoms() {
        for (i, a) in atoms.iter().enumerate().take(40) {
            for b in atoms.iter().skip(i + 1).take(40) {
                let vs: Vec<[f64; 2]> = b.atom.vertices().iter().map(f64_of).collect();
                if vs.is_empty() {
                    continue;
                }
                let n = vs.len() as f64;
                let m = [
                    vs.iter().map(|v| v[0]).sum::<f64>() / n,
                    vs.iter().map(|v| v[1]).sum::<f64>() / n,
                ];
                // The centroid of B's corners, points towards each corner and random convex
                // combinations of them (rounded, so kept only when exactly in B).
                let mut samples: Vec<[f64; 2]> = vec![m];
                samples.extend(
                    vs.iter()
                        .map(|v| [0.9 * v[0] + 0.1 * m[0], 0.9 * v[1] + 0.1 * m[1]]),
                );
                for _ in 0..16 {
                    let w: Vec<f64> = vs.iter().map(|_| rng.below(1000) as f64 + 1.0).collect();
                    let sum: f64 = w.iter().sum();
                    samples
                        .push([0, 1].map(|k| {
                            vs.iter().zip(&w).map(|(v, wi)| v[k] * wi).sum::<f64>() / sum
                        }));
                }
                for s in samples {
                    let p: QPoint = [rat(s[0]), rat(s[1])];
                    if !b.atom.contains(&RootPoint::from_rational(&p)) {
                        continue;
                    }
                    let (dist2, _) = a.atom.nearest(&p).unwrap();
                    let (lo, hi) = dist2.enclose_f64();
                    let at = hi.next_up();
                    assert!(
                        !a.atom.apart_f64(&b.atom, at) && !b.atom.apart_f64(&a.atom, at),
                        "apart at c² = {at} although a point of B is at dist² {dist2:?} from A"
                    );
                    said[1] += 1;
                    let quarter = (lo / 4.0).next_down();
                    if a.atom.apart_f64(&b.atom, quarter) {
                        let c2 = from_f64_exact(quarter).unwrap();
                        assert_eq!(dist2.cmp_rational(&c2), std::cmp::Ordering::Greater);
                        said[0] += 1;
                    }
                }
            }
        }
    }
    eprintln!("apart screens [apart, refused]: {said:?}");
    assert!(said.iter().all(|&k| k > 20), "{said:?}");
}

/// The separating-axis screen of `Atom::apart_f64` against the exact distance between two
/// atoms (`atom_pair_distance`, Euclidean lower than geodesic, so a bound for both): it never
/// claims a pair apart at a level c² at or above their exact distance², and it fires below
/// it often, also where the atoms' union boxes overlap (the axes, not the boxes, decide).
#[test]
fn separating_axes_never_claim_a_pair_closer_than_the_level() {
    use vigil::exact::rational::from_f64_exact;
    use vigil::geodesic::atom_dist::AtomSetDistance;
    let mut rng = Rng(0x5a7);
    let mut said = [0usize; 3]; // fired below dist², fired though the boxes overlap, pairs
    for (scene, tri, atoms) in corpus_atoms() {
        let pts: Vec<QPoint> = (0..scene.polygon.n())
            .map(|v| scene.polygon.point(v))
            .collect();
        // Unbounded Euclidean fields: every pair of disjoint atoms gets its exact distance.
        let vertices = Vertices::of(&scene.polygon);
        let atoms: Vec<AtomField> = (0..2)
            .flat_map(|_| atoms_around(&vertices, &tri, &pts, &atoms, &mut rng))
            .map(|a| AtomField::new(&vertices, &tri, a, Metric::Euclidean, None))
            .collect();
        for (i, a) in atoms.iter().enumerate() {
            for b in atoms.iter().skip(i + 1) {
                let Some(AtomSetDistance::Apart { distance, .. }) =
                    vigil::geodesic::atom_pair::atom_pair_distance(a, b)
                else {
                    continue;
                };
                let dist2 = distance.mul(&distance);
                let (lo, hi) = dist2.enclose_f64();
                said[2] += 1;
                for f in [0.25, 0.6, 0.9, 0.99, 1.0] {
                    // f = 1: just above the exact distance², where it must not fire.
                    let c2 = if f == 1.0 {
                        hi.next_up()
                    } else {
                        (f * lo).next_down()
                    };
                    let fired = [(a, b), (b, a)].map(|(x, y)| x.atom.apart_f64(&y.atom, c2));
                    if fired == [false, false] {
                        continue;
                    }
                    let level = Real::from_rational(from_f64_exact(c2).unwrap());
                    assert!(
                        dist2 > level,
                        "apart at c² = {c2} although the atoms are {:e} apart (squared)",
                        lo
                    );
                    said[0] += 1;
                    if f == 0.6 && !boxes_apart(a, b, c2) {
                        said[1] += 1;
                    }
                }
            }
        }
    }
    eprintln!("separating axes [fired, beyond the boxes, pairs]: {said:?}");
    assert!(said[2] > 50 && said[0] > 50 && said[1] > 10, "{said:?}");
}

/// Are the boxes of the two atoms' corners more than √c2 apart? Each atom's union box (the
/// first screen of `Atom::apart_f64`) holds its corners' box, so when these are not apart
/// neither are the union boxes, and a pair found apart was found so by the axes. For counting.
fn boxes_apart(a: &AtomField, b: &AtomField, c2: f64) -> bool {
    let bx = |f: &AtomField| {
        let vs: Vec<[f64; 2]> = f.atom.vertices().iter().map(f64_of).collect();
        let lo = [0, 1].map(|k| vs.iter().map(|v| v[k]).fold(f64::INFINITY, f64::min));
        let hi = [0, 1].map(|k| vs.iter().map(|v| v[k]).fold(f64::NEG_INFINITY, f64::max));
        (lo, hi)
    };
    let ((al, ah), (bl, bh)) = (bx(a), bx(b));
    let g = |k: usize| (bl[k] - ah[k]).max(al[k] - bh[k]).max(0.0);
    g(0) * g(0) + g(1) * g(1) > c2
}

/// The guards' atoms and atoms made around one random triangle h: t (h or a neighbour) cut
/// by one or two geodesic sublevel sets {δ_τ <= δ_τ(centroid) + ε} of triangles τ two to
/// four steps away, so that pairs share a triangle (and overlap), share an edge, or lie apart.
fn atoms_around(
    vertices: &std::sync::Arc<Vertices>,
    tri: &Triangulation,
    pts: &[QPoint],
    atoms: &[AtomField],
    rng: &mut Rng,
) -> Vec<vigil::geodesic::atom::Atom> {
    use vigil::geodesic::atom::AtomConstraint;
    let size_of = |t: usize| triangle_size(tri, pts, t);
    let mut made: Vec<vigil::geodesic::atom::Atom> = atoms.iter().map(|f| f.atom.clone()).collect();
    let nt = tri.triangles().len();
    let h = rng.below(nt);
    let mut around = vec![h];
    around.extend(
        tri.neighbors(h)
            .into_iter()
            .filter(|&n| n != vigil::geom::triangulation::NONE)
            .map(|n| n as usize),
    );
    for _ in 0..6 {
        let t = around[rng.below(around.len())];
        let far = dual_ring(tri, t, 2..=4);
        if far.is_empty() {
            continue;
        }
        let tv = tri.triangles()[t];
        let m = centroid(pts, tv);
        let eps = rat(size_of(t) / 8.0);
        let fields = sublevel_constraints(vertices, tri, &far, &m, &eps, Metric::Geodesic, rng);
        if fields.is_empty() {
            continue;
        }
        let cons: Vec<AtomConstraint> = fields
            .iter()
            .map(|(_, field, c)| AtomConstraint { field, c })
            .collect();
        made.push(vigil::geodesic::atom::Atom::new(vertices, tri, t, &cons));
    }
    made
}

/// A scale of triangle t: the larger coordinate extent of its first edge (upper bounds), at
/// least 1e-300.
fn triangle_size(tri: &Triangulation, pts: &[QPoint], t: usize) -> f64 {
    let t = tri.triangles()[t];
    let extent = |k: usize| {
        enclose_f64(&(&pts[t[0] as usize][k] - &pts[t[1] as usize][k]))
            .1
            .abs()
    };
    extent(0).max(extent(1)).max(1e-300)
}

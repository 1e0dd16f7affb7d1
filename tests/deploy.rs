//! The minimum deployment: equal to brute force on every triangulation of small convex
//! polygons and on random triangulations up to n = 16, within O'Rourke's bound everywhere.

mod common;

use num_bigint::BigInt;
use vigil::exact::Rational;
use vigil::geom::triangulate::{from_diagonals, triangulate, Triangulator};
use vigil::geom::{Polygon, Triangulation};
use vigil::guards::deploy::{self, bound, uncovered};
use vigil::limits::Limits;
use vigil::testing::gen::{self, Rng};

/// A convex polygon in general position: points on the parabola y = x², counter-clockwise.
fn convex(n: usize) -> Polygon {
    let v: Vec<[i64; 2]> = (0..n as i64).map(|i| [i, i * i]).collect();
    Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap()
}

/// Every triangulation of the convex chain i..=j (diagonals only).
fn triangulations(i: usize, j: usize) -> Vec<Vec<[usize; 2]>> {
    if j <= i + 1 {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    for k in i + 1..j {
        for l in triangulations(i, k) {
            for r in triangulations(k, j) {
                let mut d = l.clone();
                d.extend(r.iter().copied());
                if k > i + 1 {
                    d.push([i, k]);
                }
                if j > k + 1 {
                    d.push([k, j]);
                }
                out.push(d);
            }
        }
    }
    out
}

fn len2(p: &Polygon, a: usize, b: usize) -> Rational {
    let (x, y) = (p.point(a), p.point(b));
    let (dx, dy) = (&x[0] - &y[0], &x[1] - &y[1]);
    &dx * &dx + &dy * &dy
}

/// Brute force: the least (size, sum of squared lengths) over all dominating edge subsets.
fn brute_force(p: &Polygon, t: &Triangulation) -> (usize, Rational) {
    let n = p.n();
    let mut edges: Vec<[usize; 2]> = (0..n)
        .map(|v| [v.min((v + 1) % n), v.max((v + 1) % n)])
        .collect();
    edges.extend(t.diagonals().iter().map(|d| [d[0] as usize, d[1] as usize]));
    for size in 1..=edges.len() {
        let mut best: Option<Rational> = None;
        let mut idx: Vec<usize> = (0..size).collect();
        loop {
            let g: Vec<[usize; 2]> = idx.iter().map(|&i| edges[i]).collect();
            if uncovered(t, &g).is_empty() {
                let s = g
                    .iter()
                    .fold(Rational::from_integer(BigInt::from(0)), |acc, e| {
                        acc + len2(p, e[0], e[1])
                    });
                if best.as_ref().is_none_or(|b| s < *b) {
                    best = Some(s);
                }
            }
            // Next combination.
            let mut k = size;
            while k > 0 && idx[k - 1] == edges.len() - size + k - 1 {
                k -= 1;
            }
            if k == 0 {
                break;
            }
            idx[k - 1] += 1;
            for l in k..size {
                idx[l] = idx[l - 1] + 1;
            }
        }
        if let Some(b) = best {
            return (size, b);
        }
    }
    unreachable!("all edges always dominate")
}

fn check_against_brute_force(p: &Polygon, t: &Triangulation) -> usize {
    let d = deploy::minimum(p, t).unwrap();
    assert!(uncovered(t, &d.guards).is_empty(), "complete");
    for g in &d.guards {
        assert!(
            g[0] < g[1] && t.has_edge(p, g[0], g[1]),
            "{g:?} is a triangulation edge, smaller index first"
        );
    }
    assert!(
        d.guards.windows(2).all(|w| w[0] < w[1]),
        "sorted, no duplicates"
    );
    let s = d
        .guards
        .iter()
        .fold(Rational::from_integer(BigInt::from(0)), |acc, e| {
            acc + len2(p, e[0], e[1])
        });
    let (size, best) = brute_force(p, t);
    assert_eq!(
        (d.guards.len(), s),
        (size, best),
        "DP optimum = brute-force optimum"
    );
    assert!(size <= bound(p.n()));
    size
}

#[test]
fn dp_equals_brute_force_on_every_convex_triangulation_up_to_10() {
    for n in 4..=10 {
        let p = convex(n);
        let all = triangulations(0, n - 1);
        let mut worst = 0;
        for d in &all {
            let t = from_diagonals(&p, d).unwrap();
            worst = worst.max(check_against_brute_force(&p, &t));
        }
        assert_eq!(
            worst,
            bound(n),
            "n = {n}: the worst triangulation needs floor(n/4)"
        );
    }
}

#[test]
fn worst_case_is_exactly_floor_n_over_4_up_to_12() {
    for n in 11..=12 {
        let p = convex(n);
        let worst = triangulations(0, n - 1)
            .iter()
            .map(|d| {
                deploy::minimum(&p, &from_diagonals(&p, d).unwrap())
                    .unwrap()
                    .guards
                    .len()
            })
            .max()
            .unwrap();
        assert_eq!(worst, bound(n), "n = {n}");
    }
}

/// A uniformly-ish random triangulation of the convex n-gon by random ears.
fn random_triangulation(n: usize, rng: &mut Rng) -> Vec<[usize; 2]> {
    let mut ring: Vec<usize> = (0..n).collect();
    let mut d = Vec::new();
    while ring.len() > 3 {
        let i = rng.below(ring.len());
        let (a, b) = (
            ring[(i + ring.len() - 1) % ring.len()],
            ring[(i + 1) % ring.len()],
        );
        d.push([a.min(b), a.max(b)]);
        ring.remove(i);
    }
    d
}

#[test]
fn dp_equals_brute_force_on_random_triangulations_up_to_16() {
    let mut rng = Rng(2024);
    for round in 0..120 {
        let n = 11 + round % 6;
        let p = convex(n);
        let d = random_triangulation(n, &mut rng);
        let t = from_diagonals(&p, &d).unwrap();
        check_against_brute_force(&p, &t);
    }
}

#[test]
fn the_heptagon_needs_a_polygon_edge() {
    // orourke.md §1: triangles (0,1,2), (0,2,3), (0,3,6), (3,4,6), (4,5,6).
    let p = convex(7);
    let t = from_diagonals(&p, &[[0, 2], [0, 3], [3, 6], [4, 6]]).unwrap();
    let d = deploy::minimum(&p, &t).unwrap();
    assert_eq!(d.guards.len(), 1);
    assert!(p.is_edge(d.guards[0][0], d.guards[0][1]), "{:?}", d.guards);
}

/// The comb-like worst case on n = 4k vertices (ranks 0..n along the boundary): k ears
/// (4i, 4i+1, 4i+2) whose vertex sets no triangulation edge joins, separated by the vertices
/// s_i = 4i+3. Each pocket (s_{i-1}, 4i, 4i+2, s_i) is cut by the diagonals (s_{i-1}, 4i+2)
/// and (s_{i-1}, s_i); the k-gon of separators is fanned from 3. One guard can touch at most
/// one ear, so k guards are necessary; O'Rourke's theorem says they suffice.
fn comb_like_diagonals(k: usize) -> Vec<[usize; 2]> {
    let n = 4 * k;
    let mut d = Vec::new();
    for i in 0..k {
        d.push([4 * i, 4 * i + 2]); // the ear
        let sep_before = (4 * i + n - 1) % n;
        if k > 1 {
            d.push([sep_before.min(4 * i + 2), sep_before.max(4 * i + 2)]); // the pocket
            let s = 4 * i + 3;
            d.push([sep_before.min(s), sep_before.max(s)]); // separator to separator
        }
    }
    // Fan the separators 3, 7, 11, ... from 3 (its neighbours 7 and 4k-1 are chords already).
    for i in 2..k.saturating_sub(1) {
        d.push([3, 4 * i + 3]);
    }
    d.sort();
    d.dedup();
    d
}

#[test]
fn comb_like_triangulations_need_exactly_floor_n_over_4() {
    for k in 1..=60 {
        let p = convex(4 * k);
        let t = from_diagonals(&p, &comb_like_diagonals(k)).unwrap();
        assert_eq!(deploy::minimum(&p, &t).unwrap().guards.len(), k, "k = {k}");
        // On a gear-shaped polygon (teeth around a circle) with the same triangulation.
        let g = gen::gear(k);
        let pg = Polygon::new(&gen::int_nums(&g), &Limits::default()).unwrap();
        let tg = from_diagonals(&pg, &comb_like_diagonals(k)).unwrap();
        assert_eq!(
            deploy::minimum(&pg, &tg).unwrap().guards.len(),
            k,
            "gear k = {k}"
        );
    }
}

#[test]
fn orthogonal_combs_stay_within_the_bound() {
    // gen::comb's thin base strip lets a few guards at its corners cover many teeth, so it is
    // not a lower-bound family for triangle coverage; it must still be within the bound.
    for k in 1..40 {
        let v = gen::comb(k);
        let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        for how in [Triangulator::Auto, Triangulator::Monotone] {
            let t = triangulate(&p, how).unwrap();
            let d = deploy::minimum(&p, &t).unwrap();
            assert!(d.guards.len() <= k && uncovered(&t, &d.guards).is_empty());
        }
    }
}

#[test]
fn random_polygons_stay_within_the_bound() {
    let mut rng = Rng(77);
    for round in 0..300 {
        let n = 4 + round % 200;
        let v = match round % 3 {
            0 => gen::star(n, 1000, &mut rng),
            1 => gen::space_partition(n, 500, &mut rng),
            _ => gen::skyline(n / 2 + 1, 6, &mut rng),
        };
        let p = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
        let t = triangulate(&p, Triangulator::Auto).unwrap();
        let d = deploy::minimum(&p, &t).unwrap();
        assert!(d.guards.len() <= bound(p.n()));
        assert!(uncovered(&t, &d.guards).is_empty());
        // Deterministic: the same input gives the same deployment.
        assert_eq!(deploy::minimum(&p, &t).unwrap(), d);
    }
}

#[test]
fn given_deployments_are_checked() {
    let p = convex(8);
    let t = from_diagonals(&p, &comb_like_diagonals(2)).unwrap();
    let e = deploy::check_given(&p, &t, &[[0, 1]]).unwrap_err();
    assert!(e.to_string().contains("incomplete"), "{e}");
    assert!(
        e.to_string().contains("(4, 5, 6)"),
        "names the uncovered ear: {e}"
    );
    assert_eq!(e.exit_code(), 2);
    assert!(deploy::check_given(&p, &t, &[[0, 1], [1, 0]])
        .unwrap_err()
        .to_string()
        .contains("same segment"));
    let all: Vec<[usize; 2]> = (0..8).map(|v| [v, (v + 1) % 8]).collect();
    assert_eq!(deploy::check_given(&p, &t, &all).unwrap().guards, all);
    assert_eq!(
        deploy::parse_guard_list(" 0-5, 3-7").unwrap(),
        vec![[0, 5], [3, 7]]
    );
    assert!(deploy::parse_guard_list("0-5,,3-7").is_err());
    assert!(deploy::parse_guard_list("0:5").is_err());
}

//! Unit tests of `partition::real_cells`, in their own file so the module holds only library
//! code.

use super::*;
use crate::testing::gen::Rng;

/// `RealGeometry::certainly_off_f64` (which lets `passes` skip the exact incidence
/// test) never calls a point on a bound's curve off it, and calls off only points the
/// exact test puts off: points p + t·(q − p) on a segment's line and c + r·u on a
/// circle (u a rational unit vector), and the same moved by 1, 10⁻³ or 10⁻⁹ along the
/// normal. It must decide most of the points off the curves.
#[test]
fn certainly_off_claims_only_points_off_the_curve() {
    let mut rng = Rng(0x0ff5);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let root = |k: i64| Real::from_rational(q(k, 1)).sqrt().unwrap();
    let verts = [[q(0, 1), q(0, 1)], [q(7, 1), q(1, 3)], [q(2, 1), q(5, 1)]];
    let (mut claimed, mut off) = (0, 0);
    for round in 0..1500 {
        let p = RealPoint::new(
            Real::from_rational(q(rng.range(-50, 50), 3)).add(&root(rng.range(2, 30))),
            Real::from_rational(q(rng.range(-50, 50), 7)),
        );
        let d = [root(rng.range(2, 50)), Real::from_integer(rng.range(-9, 9))];
        let seg = RealSegment::new(p.clone(), p.offset(&Real::one(), &d)).unwrap();
        let c = RealPoint::new(
            root(rng.range(2, 90)),
            Real::from_rational(q(rng.range(-9, 9), 5)),
        );
        let r = root(rng.range(2, 400));
        let circle = RealCircle::new(c.clone(), r.clone()).unwrap();
        let geo = RealGeometry {
            pieces: vec![
                RPiece::Seg(seg),
                RPiece::Arc {
                    circle,
                    start: c.offset(&r, &[Real::one(), Real::zero()]),
                    end: c.offset(&r, &[Real::one(), Real::zero()]),
                    full: true,
                },
            ],
            exact: vec![None, None],
            events: Vec::new(),
        };
        let t = Real::from_rational(q(rng.range(-20, 20), 7));
        let tt = q(rng.range(-30, 30), 10);
        let one = Rational::from_integer(1.into());
        let den = &one + &tt * &tt;
        let u = [
            Real::from_rational((&one - &tt * &tt) / &den),
            Real::from_rational(q(2, 1) * &tt / &den),
        ];
        let on = [p.offset(&t, &d), c.offset(&r, &u)];
        let normals = [[d[1].neg(), d[0].clone()], u.clone()];
        let eps = Real::from_rational(q(1, [1, 1000, 1_000_000_000][round % 3]));
        for i in 0..2 {
            let b = Bound::Piece(i, 0);
            let exact_on = |x: &RealPoint| match &geo.pieces[i] {
                RPiece::Seg(s) => s.line().side(x) == Sign::Zero,
                RPiece::Arc { circle, .. } => circle.side(x) == Sign::Zero,
            };
            assert!(exact_on(&on[i]), "round {round}");
            for tight in [false, true] {
                assert!(
                    !geo.certainly_off_f64(&verts, b, &on[i], tight),
                    "round {round}: a point on piece {i} called off"
                );
            }
            let x = on[i].offset(&eps, &normals[i]);
            let exact_off = !exact_on(&x);
            off += usize::from(exact_off);
            if geo.certainly_off_f64(&verts, b, &x, false)
                || geo.certainly_off_f64(&verts, b, &x, true)
            {
                claimed += 1;
                assert!(exact_off, "round {round}: piece {i}");
            }
        }
        // τ's edges: the vertices and their midpoints are on them.
        for k in 0..3 {
            let (a, e) = (&verts[k], &verts[(k + 1) % 3]);
            let m = RealPoint::from_rationals((&a[0] + &e[0]) / q(2, 1), (&a[1] + &e[1]) / q(2, 1));
            assert!(!geo.certainly_off_f64(&verts, Bound::Edge(k), &m, true));
        }
    }
    assert!(claimed * 10 >= off * 9, "{claimed} of {off}");
}

//! Unit tests of `geodesic::atom_level`, in their own file so the module holds only library code.

use super::clipping::{real_ccw_between, real_mid_arc};
use super::*;
use crate::geom::real_curve::{line_circle, RealLineCircle};
use crate::testing::gen::Rng;

/// The half-plane left of p → q (`left`) or right of it, with no structural data.
fn plain_half(p: RealPoint, q: RealPoint, left: bool) -> Half {
    Half {
        line: RealLine::new(p, q).unwrap(),
        keep: if left { Sign::Positive } else { Sign::Negative },
        rational: None,
        ray: None,
        canon: None,
    }
}

/// The rational unit vector ((1 − t²), 2t) / (1 + t²).
fn unit(t: Rational) -> [Real; 2] {
    let one = Rational::from_integer(1.into());
    let den = &one + &t * &t;
    [
        Real::from_rational((&one - &t * &t) / &den),
        Real::from_rational(Rational::from_integer(2.into()) * &t / &den),
    ]
}

/// `Half::circle_side_f64` claims a side only when the whole circle is strictly on it:
/// exactly, s·value(c) > 0 and value(c)² > r²·|d|² (the extreme values on the circle
/// are value(c) ± r·|d|), and the value at sampled points of the circle has that sign.
/// Lines at distance r·(1 ± 1/1000) from the centre stress the margin; the filter must
/// still decide most far lines.
#[test]
fn circle_side_filter_claims_only_whole_circles() {
    let mut rng = Rng(0xc1c1e);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let (mut claimed, mut far) = (0, 0);
    for round in 0..3000 {
        let c = RealPoint::from_rationals(q(rng.range(-50, 50), 3), q(rng.range(-50, 50), 7));
        // A radius on the Real rung: √k for a non-square k.
        let k = q(rng.range(2, 400), rng.range(1, 5));
        let r = Real::from_rational(k.clone()).sqrt().unwrap();
        let circle = RealCircle::new(c.clone(), r.clone()).unwrap();
        // A line with normal direction (a, b) at distance ≈ t·√k from the centre.
        let (a, b) = (rng.range(-9, 9), rng.range(-9, 9));
        if a == 0 && b == 0 {
            continue;
        }
        let t = match round % 3 {
            0 => q(rng.range(0, 3000), 1000),
            1 => q(1000 + rng.range(-1, 1), 1000),
            _ => q(rng.range(1, 5), 1),
        };
        let len = Real::from_rational(q(a * a + b * b, 1)).sqrt().unwrap();
        let step = Real::from_rational(t).mul(&r).div(&len).unwrap();
        let foot = c.offset(&step, &[Real::from_integer(a), Real::from_integer(b)]);
        let along = [Real::from_integer(-b), Real::from_integer(a)];
        let p = foot.offset(&Real::from_integer(rng.range(-3, 3)), &along);
        let qpt = p.offset(&Real::one(), &along);
        let h = plain_half(p, qpt, rng.range(0, 1) == 0);
        let vc = h.value(&c);
        let d = h.line.direction();
        let d2 = d[0].mul(&d[0]).add(&d[1].mul(&d[1]));
        let apart = vc.mul(&vc).sub(&r.mul(&r).mul(&d2)).sign() == Sign::Positive;
        far += usize::from(apart);
        let Some(s) = h.circle_side_f64(&circle) else {
            continue;
        };
        claimed += 1;
        assert!(
            apart,
            "round {round}: claimed {s:?} for a circle meeting the line"
        );
        assert_eq!(vc.sign(), s, "round {round}");
        for (ex, ey) in [(1, 0), (0, 1), (-1, 0), (0, -1)] {
            let x = c.offset(&r, &[Real::from_integer(ex), Real::from_integer(ey)]);
            assert_eq!(h.value(&x).sign(), s, "round {round}");
        }
    }
    assert!(claimed * 10 >= far * 9, "{claimed} of {far}");
    assert!(far > 1000, "{far}");
}

/// `Half::value_sign_f64` (which lets `side` and `known_on` skip the structural tests)
/// agrees with the exact sign whenever it claims one, never claims one for points on
/// the line (value exactly 0, here built as p + t·d on the `Real` rung), and decides
/// nearly all points off it.
#[test]
fn value_sign_filter_agrees_with_the_exact_sign() {
    let mut rng = Rng(0x51de);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let (mut claimed, mut off) = (0, 0);
    for round in 0..3000 {
        let root = |k: i64| Real::from_rational(q(k, 1)).sqrt().unwrap();
        let p = RealPoint::new(
            Real::from_rational(q(rng.range(-50, 50), 3)).add(&root(rng.range(2, 30))),
            Real::from_rational(q(rng.range(-50, 50), 7)),
        );
        let d = [root(rng.range(2, 50)), Real::from_integer(rng.range(-9, 9))];
        let h = plain_half(p.clone(), p.offset(&Real::one(), &d), round % 2 == 0);
        let on = p.offset(&Real::from_rational(q(rng.range(-20, 20), 7)), &d);
        assert_eq!(h.value_sign_f64(&on), None, "round {round}");
        // Off the line by a tiny or a large normal step.
        let eps = q(1, [1, 1000, 1_000_000_000][round % 3]);
        let x = on.offset(&Real::from_rational(eps), &[d[1].neg(), d[0].clone()]);
        let exact = h.value(&x).sign();
        off += usize::from(exact != Sign::Zero);
        if let Some(s) = h.value_sign_f64(&x) {
            claimed += 1;
            assert_eq!(s, exact, "round {round}");
        }
    }
    assert!(claimed * 10 >= off * 9, "{claimed} of {off}");
}

/// `Half::arc_side_f64` claims a side only for arcs wholly on it. Arcs of span < π and
/// half circles on circles with `Real` radii, against lines near them: each claim is
/// checked exactly on the claim's own bound (v(M)² > |ab|²/4 · |d|², the sign of v(M)),
/// and at the ends and at interior points of the arc (directions (1 − s)·u + s·v
/// normalised, u = a − c and v = b − c).
#[test]
fn arc_side_filter_claims_only_whole_arcs() {
    let mut rng = Rng(0xa7c5);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let (mut claimed, mut tried) = (0, 0);
    for round in 0..2000 {
        let c = RealPoint::from_rationals(q(rng.range(-50, 50), 3), q(rng.range(-50, 50), 7));
        let r = Real::from_rational(q(rng.range(2, 400), rng.range(1, 5)))
            .sqrt()
            .unwrap();
        let circle = RealCircle::new(c.clone(), r.clone()).unwrap();
        let half = round % 5 == 0;
        let ta = q(rng.range(-40, 40), 10);
        let u = unit(ta.clone());
        // b: a small turn ccw from a (span < π), or a's antipode.
        let v = if half {
            [u[0].neg(), u[1].neg()]
        } else {
            let w = unit(q(rng.range(1, 9), 20));
            [
                u[0].mul(&w[0]).sub(&u[1].mul(&w[1])),
                u[0].mul(&w[1]).add(&u[1].mul(&w[0])),
            ]
        };
        let a = c.offset(&r, &u);
        let b = c.offset(&r, &v);
        // A line through a point near the arc, in a random direction.
        let near = c.offset(
            &r.mul(&Real::from_rational(q(rng.range(80, 130), 100))),
            &[u[0].add(&v[0]), u[1].add(&v[1])],
        );
        let dir = [
            Real::from_integer(rng.range(-9, 9)),
            Real::from_integer(rng.range(1, 9)),
        ];
        let h = plain_half(
            near.clone(),
            near.offset(&Real::one(), &dir),
            rng.range(0, 1) == 0,
        );
        tried += 1;
        let Some(s) = h.arc_side_f64(&circle, &a, &b, half) else {
            continue;
        };
        claimed += 1;
        let m = RealPoint::new(
            a.x.add(&b.x).div(&Real::from_integer(2)).unwrap(),
            a.y.add(&b.y).div(&Real::from_integer(2)).unwrap(),
        );
        let vm = h.value(&m);
        let d = h.line.direction();
        let d2 = d[0].mul(&d[0]).add(&d[1].mul(&d[1]));
        let ab = b.minus(&a);
        let ab2 = ab[0].mul(&ab[0]).add(&ab[1].mul(&ab[1]));
        let bound = ab2.mul(&d2).div(&Real::from_integer(4)).unwrap();
        assert_eq!(
            vm.mul(&vm).sub(&bound).sign(),
            Sign::Positive,
            "round {round}"
        );
        assert_eq!(vm.sign(), s, "round {round}");
        let dirs = if half {
            // Interior of the ccw half from a: a turned by +90°.
            vec![[u[1].neg(), u[0].clone()]]
        } else {
            (1..4)
                .map(|k| {
                    let s = Real::from_rational(q(k, 4));
                    let t = Real::one().sub(&s);
                    [
                        t.mul(&u[0]).add(&s.mul(&v[0])),
                        t.mul(&u[1]).add(&s.mul(&v[1])),
                    ]
                })
                .collect()
        };
        assert_eq!(h.value(&a).sign(), s, "round {round}");
        assert_eq!(h.value(&b).sign(), s, "round {round}");
        for w in dirs {
            let len = w[0].mul(&w[0]).add(&w[1].mul(&w[1])).sqrt().unwrap();
            let x = c.offset(&r.div(&len).unwrap(), &w);
            assert_eq!(h.value(&x).sign(), s, "round {round}");
        }
    }
    assert!(claimed * 5 >= tried, "{claimed} of {tried}");
    assert!(
        claimed * 5 <= tried * 4,
        "{claimed} of {tried}: no line near enough"
    );
}

/// The two screens of `level_set_marked` and `clip_arc` against the exact clip. A piece
/// whose box `OPiece::apart_from_f64` puts apart from τ's box clips to nothing; when
/// `Half::box_side_f64` gives an arc's box a side of a clipping line, both ends have
/// that exact sign, no exact meet of the line and the circle lies inside the arc, and
/// neither do sampled interior points of the arc have the other sign. Triangles are
/// drawn near the arcs (from on the circle to two radii off) so that both screens are
/// tried at their margins; each must also decide a fair share.
#[test]
fn far_pieces_and_arc_boxes_claim_nothing_the_exact_clip_denies() {
    let mut rng = Rng(0xb0c5);
    let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
    let (mut apart, mut sided, mut tried, mut cut_apart) = (0, 0, 0, 0);
    for round in 0..500 {
        let c0 = [q(rng.range(-50, 50), 3), q(rng.range(-50, 50), 7)];
        let c = RealPoint::from_rationals(c0[0].clone(), c0[1].clone());
        let r = Real::from_rational(q(rng.range(2, 400), rng.range(1, 5)))
            .sqrt()
            .unwrap();
        let circle = RealCircle::new(c.clone(), r.clone()).unwrap();
        let full = round % 7 == 0;
        let (u, v) = (
            unit(q(rng.range(-40, 40), 10)),
            unit(q(rng.range(-40, 40), 10)),
        );
        let a = c.offset(&r, &u);
        let b = if full { a.clone() } else { c.offset(&r, &v) };
        if !full && a.same_point(&b) {
            continue;
        }
        let pt = |p: &RealPoint| Pt {
            p: p.clone(),
            prov: Prov::None,
        };
        let arc = OPiece::Arc {
            circle: circle.clone(),
            centre: RootPoint::from_rational(&c0),
            start: pt(&a),
            end: pt(&b),
            full,
        };
        let seg = OPiece::Segment(pt(&a), pt(&c.offset(&r, &v)));
        // A triangle near the circle: around c + t·r·w, t in [0, 2], of size 1/4 to 8.
        let w = unit(q(rng.range(-40, 40), 10));
        let t = q(rng.range(0, 200), 100);
        let (wx, wy) = (w[0].to_f64_approx(), w[1].to_f64_approx());
        let rf = r.to_f64_approx() * crate::exact::rational::to_f64_approx(&t);
        let (ox, oy) = (
            crate::exact::rational::to_f64_approx(&c0[0]) + rf * wx,
            crate::exact::rational::to_f64_approx(&c0[1]) + rf * wy,
        );
        let size = rng.range(1, 32);
        let mut pts: Vec<QPoint> = (0..3)
            .map(|_| {
                [
                    q((ox * 4.0) as i64 + rng.range(-size, size), 4),
                    q((oy * 4.0) as i64 + rng.range(-size, size), 4),
                ]
            })
            .collect();
        match crate::exact::predicates::orient2d_rational(&pts[0], &pts[1], &pts[2]) {
            Sign::Zero => continue,
            Sign::Negative => pts.swap(1, 2),
            Sign::Positive => {}
        }
        let hs: Vec<Half> = (0..3)
            .map(|k| rational_half(&pts[k], &pts[(k + 1) % 3]).unwrap())
            .collect();
        let tbox = [0, 1].map(|k| {
            pts.iter()
                .map(|p| crate::exact::rational::enclose_f64(&p[k]))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (x, y)| {
                    (l.min(x), h.max(y))
                })
        });
        for piece in [&arc, &seg] {
            tried += 1;
            if piece.apart_from_f64(&tbox) {
                apart += 1;
                assert!(clip(piece, &hs).is_empty(), "round {round}: a near piece");
            }
        }
        // The arc's box against each edge line.
        let Some(bx) = arc_box_f64(&circle, &a, &b) else {
            continue;
        };
        let mut samples = vec![a.clone()];
        if full {
            for (ex, ey) in [(1, 0), (0, 1), (-1, 0), (0, -1)] {
                samples.push(c.offset(&r, &[Real::from_integer(ex), Real::from_integer(ey)]));
            }
        } else {
            samples.push(b.clone());
            let m = real_mid_arc(&circle, &a, &b, false).unwrap();
            samples.push(real_mid_arc(&circle, &a, &m, false).unwrap());
            samples.push(real_mid_arc(&circle, &m, &b, false).unwrap());
            samples.push(m);
        }
        for h in &hs {
            // clip_arc's cut screen: a crossing whose box misses the arc's box is not
            // strictly inside the arc.
            if let RealLineCircle::TwoIntersects(x, y) = line_circle(&h.line, &circle) {
                for x in [x, y] {
                    let xb = [x.x.enclose_cached_f64(), x.y.enclose_cached_f64()];
                    if (0..2).any(|k| xb[k].1 < bx[k].0 || bx[k].1 < xb[k].0) {
                        cut_apart += 1;
                        assert!(
                            !full && !real_ccw_between(&c, &a, &x, &b, false),
                            "round {round}: a cut on the arc screened out"
                        );
                    }
                }
            }
            let Some(s) = h.box_side_f64(&bx) else {
                continue;
            };
            sided += 1;
            for x in &samples {
                assert_eq!(h.value(x).sign(), s, "round {round}: a point off the side");
            }
            let meets = match line_circle(&h.line, &circle) {
                RealLineCircle::TwoIntersects(x, y) => vec![x, y],
                RealLineCircle::Tangent(x) | RealLineCircle::OneIntersect(x) => vec![x],
                RealLineCircle::NoIntersect => vec![],
            };
            for x in meets {
                assert!(
                    !full && !real_ccw_between(&c, &a, &x, &b, false),
                    "round {round}: the line meets the arc"
                );
            }
        }
    }
    assert!(apart * 5 >= tried, "{apart} apart of {tried}");
    assert!(sided > 300, "{sided} sided");
    assert!(cut_apart > 100, "{cut_apart} cuts screened");
}

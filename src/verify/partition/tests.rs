//! Unit tests of `partition`, in their own file so the module holds only library code.

use super::piece::k1;
use super::*;
use crate::geom::arc::Arc;
use crate::geom::intersect::lines::K1Line;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// `Piece::bbox_f64` holds its piece, checked exactly: a segment's ends (points
/// `a + b√γ` at magnitudes 2^-500 … 2^500, the box's ends being exact rationals) and an
/// arc's whole circle (centre ± a rational or irrational radius). Its two uses (disjoint
/// boxes: no meet; an x-interval without x: no crossing there) follow from containment.
#[test]
fn piece_boxes_contain_their_pieces() {
    use crate::exact::rational::from_f64_exact;
    let mut rng = crate::testing::gen::Rng(0xb0c5);
    let inside = |v: &OneRoot, (lo, hi): (f64, f64)| {
        (lo == f64::NEG_INFINITY || v.cmp_rational(&from_f64_exact(lo).unwrap()) != Ordering::Less)
            && (hi == f64::INFINITY
                || v.cmp_rational(&from_f64_exact(hi).unwrap()) != Ordering::Greater)
    };
    let mut decided = 0;
    for round in 0..400 {
        let e = [-500i64, -60, 0, 60, 500][round % 5];
        let scale = if e >= 0 {
            Rational::from_integer(num_bigint::BigInt::from(1) << e as usize)
        } else {
            Rational::new(1.into(), num_bigint::BigInt::from(1) << (-e) as usize)
        };
        let r =
            |rng: &mut crate::testing::gen::Rng| q(rng.range(-999, 999), rng.range(1, 7)) * &scale;
        let root = |rng: &mut crate::testing::gen::Rng| {
            let gamma = k1(&q(rng.range(2, 30), 1));
            RootPoint {
                ax: k1(&r(rng)),
                ay: k1(&r(rng)),
                bx: k1(&r(rng)),
                by: k1(&r(rng)),
                gamma,
            }
        };
        let (a, b) = (root(&mut rng), root(&mut rng));
        let line = Piece::Line {
            line: K1Line {
                n: [q(1, 1), q(0, 1)],
                k: SqrtSum::zero(),
            },
            a: a.clone(),
            b: b.clone(),
        };
        let bx = line.bbox_f64();
        for p in [&a, &b] {
            assert!(
                inside(&p.x(), bx[0]) && inside(&p.y(), bx[1]),
                "segment box {bx:?}"
            );
        }
        let centre = [r(&mut rng), r(&mut rng)];
        let radius = if round % 2 == 0 {
            k1(&num_traits::Signed::abs(&r(&mut rng)))
        } else {
            SqrtSum::sqrt(&(q(rng.range(1, 50), rng.range(1, 9)) * &scale * &scale)).unwrap()
        };
        let Some(circle) = Circle::new(centre.clone(), radius.clone()) else {
            continue;
        };
        let arc = Piece::Arc(Arc::full_circle(circle));
        let bx = arc.bbox_f64();
        if bx[0].0.is_finite() {
            decided += 1;
        }
        for (k, c) in centre.iter().enumerate() {
            for s in [1i64, -1] {
                let extreme = k1(c) + radius.mul_rational(&Rational::from_integer(s.into()));
                assert!(
                    inside(&OneRoot::from_sqrt_sum(extreme), bx[k]),
                    "circle box {bx:?} misses the circle's extreme"
                );
            }
        }
    }
    assert!(decided > 100, "the boxes were finite on most inputs");
}

/// The pieces a critical point records as built from (its ends, extreme points and
/// meets) are ones the exact incidence test puts it on, on both branches alike, so
/// `height_at`'s shortcut picks the same bounds as the test. Over generated polygons,
/// both metrics, r = 2 and 1/2; it must see many recorded incidences.
#[test]
fn recorded_incidences_agree_with_the_exact_test() {
    use crate::geodesic::Metric;
    use crate::geom::triangulate::{triangulate, Triangulator};
    use crate::geom::Polygon;
    use crate::law::strategy::Type2;
    use crate::limits::Limits;
    let mut rng = crate::testing::gen::Rng(0x1ec0);
    let mut recorded = 0;
    for round in 0..8 {
        let v = match round % 2 {
            0 => crate::testing::gen::star(14 + 3 * round, 50, &mut rng),
            _ => crate::testing::gen::space_partition(20 + 4 * round, 40, &mut rng),
        };
        let poly = Polygon::new(&crate::testing::gen::int_nums(&v), &Limits::default()).unwrap();
        let tri = triangulate(&poly, Triangulator::Auto).unwrap();
        let d = crate::guards::deploy::minimum(&poly, &tri).unwrap();
        let c = crate::guards::classify::classify(&poly, &tri, &d).unwrap();
        let metric = [Metric::Geodesic, Metric::Euclidean][round / 2 % 2];
        let r = if round < 4 { q(2, 1) } else { q(1, 2) };
        let Ok(s) = Strategy::new(&poly, &tri, &c, &r, metric, Type2::Exact) else {
            continue;
        };
        let curves = Curves::of(&s, &tri);
        for t in 0..tri.triangles().len() {
            let tc = triangle_cells(&s, &tri, &curves, t).unwrap();
            for line in &tc.events {
                for (e, on) in line {
                    for &i in on {
                        recorded += 1;
                        let piece = tc.pieces.get(i);
                        assert!(piece.is_some(), "round {round}: piece {i} recorded");
                        for branch in [1i8, -1] {
                            let b = Bound::Piece(i, branch);
                            assert_eq!(
                                tc.passes(b, e, on),
                                passes_exact(&tc.verts, piece, b, e),
                                "round {round}, triangle {t}, piece {i}, branch {branch}"
                            );
                        }
                    }
                }
            }
        }
    }
    assert!(recorded > 200, "only {recorded} recorded incidences");
}

/// Against brute force: the smallest denominator with a numerator strictly inside.
#[test]
fn simplest_between_has_the_smallest_denominator() {
    let cases = [
        (q(1, 3), q(1, 2)),
        (q(-7, 5), q(-4, 3)),
        (q(0, 1), q(1, 1000)),
        (q(2, 1), q(3, 1)),
        (q(-1, 2), q(1, 3)),
        (q(355, 113), q(22, 7)),
        (q(3, 1), q(10, 3)),
        (q(-5, 1), q(-4, 1)),
    ];
    for (l, h) in cases {
        let m = simplest_between(&l, &h).unwrap();
        assert!(l < m && m < h, "{l} {h} -> {m}");
        let best = (1i64..2000)
            .find(|&d| {
                let dd = Rational::from_integer(d.into());
                let n = (&l * &dd).floor() + Rational::from_integer(1.into());
                n < &h * &dd
            })
            .unwrap();
        assert_eq!(
            *m.denom(),
            num_bigint::BigInt::from(best),
            "({l}, {h}) -> {m}"
        );
        assert_eq!(simplest_between(&h, &l), None, "an empty interval");
        assert_eq!(simplest_between(&l, &l), None, "an empty interval");
    }
}

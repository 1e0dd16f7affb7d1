//! Unit tests of `geom::curve`, in their own file so the module holds only library code.

use super::*;
use crate::testing::gen::Rng;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// A point of a certified box `[x, y]`, decided exactly.
fn in_box(p: &RootPoint, b: &[(f64, f64); 2]) -> bool {
    let r = |x: f64| crate::exact::rational::from_f64_exact(x).unwrap();
    [p.x(), p.y()].iter().zip(b).all(|(c, (lo, hi))| {
        c.cmp_rational(&r(*lo)) != Ordering::Less && c.cmp_rational(&r(*hi)) != Ordering::Greater
    })
}

fn random_circle(rng: &mut Rng) -> Circle {
    let c = [
        q(rng.below(401) as i64 - 200, 7),
        q(rng.below(401) as i64 - 200, 9),
    ];
    let r = SqrtSum::sqrt(&q(rng.below(20_000) as i64 + 50, 3)).unwrap()
        + &SqrtSum::sqrt(&q(rng.below(300) as i64 + 1, 5)).unwrap();
    Circle {
        center: c,
        radius: r,
    }
}

/// `circle_meets_f64`'s boxes hold the exact `TwoIntersects` points, in order, and it is
/// `None` whenever the circles do not cross; `Arc::certainly_off_f64` claims a meeting
/// point off an arc (between two other meeting points of the same circle, or ending at
/// the point itself, both ways round) only when `place_on_circle` finds it off, exactly;
/// and `Arc::holds_off_ends` agrees with `place_on_circle` on points that are no end.
#[test]
fn meet_boxes_and_arc_sides_agree_with_the_exact_meets() {
    use crate::geom::arc::Arc;
    use crate::geom::polygon::Orientation;
    let mut rng = Rng(0x3ee7);
    let mut said = [0usize; 3]; // boxed pairs, off claims, on exactly
    for _ in 0..600 {
        let (a, b) = (random_circle(&mut rng), random_circle(&mut rng));
        let boxes = circle_meets_f64(&a, &b);
        let CircleCircle::TwoIntersects(p, r) = circle_circle(&a, &b) else {
            assert!(boxes.is_none());
            continue;
        };
        let Some(boxes) = boxes else { continue };
        assert!(
            in_box(&p, &boxes[0]) && in_box(&r, &boxes[1]),
            "{a:?} {b:?}"
        );
        said[0] += 1;
        // Other points of a: its meets with a third circle, as arc ends.
        let c = random_circle(&mut rng);
        let CircleCircle::TwoIntersects(s, e) = circle_circle(&a, &c) else {
            continue;
        };
        // Arcs through the third circle's meets, and arcs ending at a tested point
        // itself (where the orientation is 0 and only exactness says "on").
        let ends = [(&s, &e), (&p, &e), (&s, &r)];
        for ((s, e), orientation) in ends
            .iter()
            .flat_map(|x| [(*x, Orientation::Ccw), (*x, Orientation::Cw)])
        {
            let arc = Arc::on_circle(a.clone(), (*s).clone(), (*e).clone(), orientation);
            for (pt, bx) in [(&p, &boxes[0]), (&r, &boxes[1])] {
                let on = arc.place_on_circle(pt).is_some();
                if !pt.same_point(s) && !pt.same_point(e) {
                    assert_eq!(arc.holds_off_ends(pt), on, "{pt:?} on {arc:?}");
                }
                if arc.certainly_off_f64(*bx) {
                    assert!(!on, "claimed off, but on: {pt:?} on {arc:?}");
                    said[1] += 1;
                } else if on {
                    said[2] += 1;
                }
            }
        }
    }
    assert!(said.iter().all(|&k| k > 50), "{said:?}");
}

/// `RootPoint::same_point`'s enclosure screen: a point and the same point written with
/// another radicand (b·2, γ/4) are equal and never screened apart, nor are two copies of
/// a rational point (whose enclosures are single doubles); the point moved by 10⁻³ …
/// 10⁻¹⁵ is screened apart only when the exact test says distinct, and most moves of
/// 10⁻⁹ or more are. `arc::orient`, which now filters on the points' enclosures, agrees
/// with the sign of (b − a) × (c − a) in `Real`s, and is 0 on collinear triples.
#[test]
fn point_screens_agree_with_the_exact_tests() {
    use crate::exact::Real;
    let mut rng = Rng(0x5a3e);
    let (mut apart, mut wide) = (0, 0);
    let quarter = q(1, 4);
    for k in 0..400 {
        let (a, b) = (random_circle(&mut rng), random_circle(&mut rng));
        let CircleCircle::TwoIntersects(p, r) = circle_circle(&a, &b) else {
            continue;
        };
        let twice = |x: &SqrtSum| x.mul_rational(&q(2, 1));
        let same = RootPoint {
            ax: p.ax.clone(),
            ay: p.ay.clone(),
            bx: twice(&p.bx),
            by: twice(&p.by),
            gamma: p.gamma.mul_rational(&quarter),
        };
        assert!(
            !p.certainly_apart_f64(&same) && p.same_point(&same),
            "{p:?}"
        );
        let v = [q(rng.range(-99, 99), 8), q(rng.range(-99, 99), 16)];
        let (u, w) = (RootPoint::from_rational(&v), RootPoint::from_rational(&v));
        assert!(!u.certainly_apart_f64(&w) && u.same_point(&w));
        let exp = 3 + (k % 13) as u32;
        let eps = q(1, 10i64.pow(exp));
        let moved = RootPoint {
            ax: &p.ax + &k64(&eps),
            ..p.clone()
        };
        let distinct = !(p.x() == moved.x() && p.y() == moved.y());
        assert!(distinct);
        if p.certainly_apart_f64(&moved) {
            apart += 1;
        } else if exp <= 9 {
            wide += 1;
        }
        // Orientation against `Real` arithmetic, and on a collinear triple.
        let real = |x: &OneRoot| Real::from_one_root(x);
        let exact = |a: &RootPoint, b: &RootPoint, c: &RootPoint| {
            let (ax, ay) = (real(&a.x()), real(&a.y()));
            let (ux, uy) = (real(&b.x()).sub(&ax), real(&b.y()).sub(&ay));
            let (vx, vy) = (real(&c.x()).sub(&ax), real(&c.y()).sub(&ay));
            ux.mul(&vy).sub(&uy.mul(&vx)).sign()
        };
        let o = RootPoint::from_rational(&v);
        assert_eq!(crate::geom::arc::orient(&p, &r, &o), exact(&p, &r, &o));
        assert_eq!(
            crate::geom::arc::orient(&p, &moved, &r),
            exact(&p, &moved, &r)
        );
        let t = q(rng.range(-9, 9), 7);
        let on_line = RootPoint {
            ax: &p.ax + &(&r.ax - &p.ax).mul_rational(&t),
            ay: &p.ay + &(&r.ay - &p.ay).mul_rational(&t),
            bx: &p.bx + &(&r.bx - &p.bx).mul_rational(&t),
            by: &p.by + &(&r.by - &p.by).mul_rational(&t),
            gamma: p.gamma.clone(),
        };
        if p.gamma == r.gamma {
            assert_eq!(crate::geom::arc::orient(&p, &r, &on_line), Sign::Zero);
        }
    }
    assert!(
        apart > 150 && wide < apart / 10,
        "apart {apart}, unscreened {wide}"
    );
}

fn k64(x: &Rational) -> SqrtSum {
    SqrtSum::from_rational(x.clone())
}

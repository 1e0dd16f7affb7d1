//! The supporting curves of type-2 atoms' boundaries (`geodesic::atom`): K1 lines `n·q = k`
//! (rational normal, K1 constant) and circles with rational centres and K1 radii, met
//! pairwise by [`meet`] (the exact list of common points: none, one, two; empty for
//! parallel lines and for one circle met with itself).

use super::circles::{circle_circle, CircleCircle};
use crate::exact::{Rational, Sign, SqrtSum};
use crate::geom::curve::{dot, k1, Circle, QPoint, RootPoint};

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

/// The line `n·q = k` with a rational normal and a K1 constant.
#[derive(Clone, Debug)]
pub(crate) struct K1Line {
    pub(crate) n: QPoint,
    pub(crate) k: SqrtSum,
}

/// A supporting curve of a feature of A's boundary.
#[derive(Clone, Debug)]
pub(crate) enum Curve {
    Line(K1Line),
    Circle(Circle),
}

fn line_line(a: &K1Line, b: &K1Line) -> Option<RootPoint> {
    let det = &a.n[0] * &b.n[1] - &a.n[1] * &b.n[0];
    if det == zero() {
        return None;
    }
    let inv = det.recip();
    let x = (a.k.mul_rational(&b.n[1]) - b.k.mul_rational(&a.n[1])).mul_rational(&inv);
    let y = (b.k.mul_rational(&a.n[0]) - a.k.mul_rational(&b.n[0])).mul_rational(&inv);
    Some(RootPoint::from_k1(x, y))
}

/// The K1 line against a circle: 0, 1 or 2 points.
fn line_circle(l: &K1Line, c: &Circle) -> Vec<RootPoint> {
    let n2 = dot(&l.n, &l.n);
    if n2 == zero() {
        return Vec::new();
    }
    // Foot f = c + λ n with λ = (k − n·c)/|n|²; points f ± s n⊥ with s² = (ρ² − λ²|n|²)/|n|².
    let lambda = (&l.k - &k1(&dot(&l.n, &c.center))).mul_rational(&n2.recip());
    let fx = k1(&c.center[0]) + lambda.mul_rational(&l.n[0]);
    let fy = k1(&c.center[1]) + lambda.mul_rational(&l.n[1]);
    let s2 = (&c.radius * &c.radius).mul_rational(&n2.recip()) - &lambda * &lambda;
    match s2.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![RootPoint::from_k1(fx, fy)],
        Sign::Positive => [1, -1]
            .into_iter()
            .map(|s: i64| RootPoint {
                ax: fx.clone(),
                ay: fy.clone(),
                bx: k1(&if s > 0 { -&l.n[1] } else { l.n[1].clone() }),
                by: k1(&if s > 0 { l.n[0].clone() } else { -&l.n[0] }),
                gamma: s2.clone(),
            })
            .collect(),
    }
}

pub(crate) fn meet(a: &Curve, b: &Curve) -> Vec<RootPoint> {
    match (a, b) {
        (Curve::Line(x), Curve::Line(y)) => line_line(x, y).into_iter().collect(),
        (Curve::Line(l), Curve::Circle(c)) | (Curve::Circle(c), Curve::Line(l)) => {
            line_circle(l, c)
        }
        (Curve::Circle(x), Curve::Circle(y)) => match circle_circle(x, y) {
            CircleCircle::Tangent(p) => vec![p],
            CircleCircle::TwoIntersects(p, q) => vec![p, q],
            CircleCircle::NoIntersect | CircleCircle::Overlapping => Vec::new(),
        },
    }
}

//! The deciding double filters that are not public API, re-exported unchanged for the
//! adversarial margin tests (`tests/filter_margins.rs`; ARCHITECTURE.md, "Exactness
//! policy"). Hidden and unstable: thin wrappers, no logic of their own, so the tests exercise
//! the very code the engine decides with.

use crate::exact::{NonNegative, Rational, Sign};
use crate::geodesic::DistanceField;
use crate::geom::curve::{Circle, QPoint, RootPoint};

/// A certified double box, `(lo, hi)` per axis.
pub type Box64 = [(f64, f64); 2];

/// `exact::rational::enclose_f64_fast`.
pub fn enclose_f64_fast(q: &Rational) -> (f64, f64) {
    crate::exact::rational::enclose_f64_fast(q)
}

/// `exact::oneroot::iv::add`.
pub fn iv_add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    crate::exact::oneroot::iv::add(a, b)
}

/// `exact::oneroot::iv::sub`.
pub fn iv_sub(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    crate::exact::oneroot::iv::sub(a, b)
}

/// `exact::oneroot::iv::mul`.
pub fn iv_mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    crate::exact::oneroot::iv::mul(a, b)
}

/// `exact::oneroot::iv::sqrt`.
pub fn iv_sqrt(a: (f64, f64)) -> (f64, f64) {
    crate::exact::oneroot::iv::sqrt(a)
}

/// `geom::bounds::point_point`: bounds of `|p − q|²`.
pub fn point_point_bounds(p: Box64, q: Box64) -> (f64, f64) {
    crate::geom::bounds::point_point(p, q)
}

/// `geom::bounds::point_segment`: bounds of the squared distance from p to [u, v].
pub fn point_segment_bounds(p: Box64, u: Box64, v: Box64) -> (f64, f64) {
    crate::geom::bounds::point_segment(p, u, v)
}

/// `geom::bounds::segment_segment`: bounds of the squared distance between [a, b], [c, d].
pub fn segment_segment_bounds(a: Box64, b: Box64, c: Box64, d: Box64) -> (f64, f64) {
    crate::geom::bounds::segment_segment(a, b, c, d)
}

/// `geodesic::Box2::gap2_lower` of the boxes `[lo, hi]`: a lower bound of their squared gap.
pub fn gap2_lower(a: ([f64; 2], [f64; 2]), b: ([f64; 2], [f64; 2])) -> f64 {
    use crate::geodesic::Box2;
    let (a, b) = (Box2 { lo: a.0, hi: a.1 }, Box2 { lo: b.0, hi: b.1 });
    a.gap2_lower(&b)
}

/// `RootPoint::side_of_circle_f64`: the side of the circle, when the doubles decide.
pub fn side_of_circle_f64(p: &RootPoint, c: &Circle) -> Option<Sign> {
    p.side_of_circle_f64(c)
}

/// `geom::intersect::circles::segment_misses_circle_f64`: `true` only when [p, q] certainly
/// misses c.
pub fn segment_misses_circle_f64(p: &QPoint, q: &QPoint, c: &Circle) -> bool {
    crate::geom::intersect::circles::segment_misses_circle_f64(p, q, c)
}

/// `partition::same_point`: exact equality of root points, screened by enclosures.
pub fn same_root_point(p: &RootPoint, q: &RootPoint) -> bool {
    crate::verify::partition::same_point(p, q)
}

/// `DistanceField::euclidean_nearest`: the squared distance to D's boundary and the nearest
/// boundary segment (pruned by certified bounds).
pub fn euclidean_nearest(f: &DistanceField, p: &QPoint) -> Option<(NonNegative, [usize; 2])> {
    f.euclidean_nearest(p)
}

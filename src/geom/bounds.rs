//! Certified double bounds of squared distances between points and segments, from certified
//! enclosures of their coordinates (`proofs/double-filters.md`, "Segment distance bounds").
//! The geodesic module's `bounds_tests` check them against exact distances.
//! Every operation rounds outwards (`oneroot::iv`), so the bounds hold by construction at
//! every magnitude: no margin, no range cut-off. A bound that doubles cannot give is 0 (lower)
//! or ∞ (upper), which decides nothing.

use crate::exact::oneroot::iv;

/// A certified double box `[x, y]`: `lo <= coordinate <= hi` on each axis.
pub(crate) type Box64 = [(f64, f64); 2];

/// A certified lower bound of x² for x in the interval: 0 when it holds 0, is NaN or not
/// finite, else the smaller end's square rounded down.
pub(crate) fn sq_lower((lo, hi): (f64, f64)) -> f64 {
    let m = if lo > 0.0 {
        lo
    } else if hi < 0.0 {
        -hi
    } else {
        return 0.0;
    };
    if m.is_finite() {
        (m * m).next_down().max(0.0)
    } else {
        0.0
    }
}

/// A certified upper bound of x² for x in the interval (∞ when not finite or NaN).
fn sq_upper((lo, hi): (f64, f64)) -> f64 {
    let m = lo.abs().max(hi.abs());
    if m.is_finite() && !lo.is_nan() && !hi.is_nan() {
        (m * m).next_up()
    } else {
        f64::INFINITY
    }
}

/// Certified `(lo, hi)` of `|w|²` for a vector enclosed by `w`.
fn norm2(w: Box64) -> (f64, f64) {
    let lo = (sq_lower(w[0]) + sq_lower(w[1])).next_down().max(0.0);
    let hi = (sq_upper(w[0]) + sq_upper(w[1])).next_up();
    (lo, if hi.is_nan() { f64::INFINITY } else { hi })
}

fn minus(a: Box64, b: Box64) -> Box64 {
    [iv::sub(a[0], b[0]), iv::sub(a[1], b[1])]
}

/// The midpoint of an interval, a plain double (used only to choose a point, never to
/// decide).
fn mid((lo, hi): (f64, f64)) -> f64 {
    lo / 2.0 + hi / 2.0
}

/// Certified bounds `(lo, hi)` of the squared distance from the point p to the segment
/// [u, v] (a point when u = v).
///
/// Upper: the distance to one exact point `u + t·(v − u)` of the segment, t a double in
/// [0, 1] chosen near the foot of p. Lower: the nearest point is u when `w·e < 0` for certain
/// (`w = p − u`, `e = v − u`), v when `w·e > e·e`; otherwise the distance to the line,
/// `cross(e, w)² / |e|²`, is at most the segment's.
pub(crate) fn point_segment(p: Box64, u: Box64, v: Box64) -> (f64, f64) {
    let e = minus(v, u);
    let w = minus(p, u);
    let ee = norm2(e);
    let we = iv::add(iv::mul(w[0], e[0]), iv::mul(w[1], e[1]));
    let t = mid(we) / mid(ee);
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let at = minus(w, [iv::mul((t, t), e[0]), iv::mul((t, t), e[1])]);
    let hi = norm2(at).1;
    let lo = if we.1 < 0.0 {
        norm2(w).0
    } else if iv::sub(we, ee).0 > 0.0 {
        norm2(minus(p, v)).0
    } else if ee.0 > 0.0 && ee.1.is_finite() {
        let cross = iv::sub(iv::mul(e[0], w[1]), iv::mul(e[1], w[0]));
        (sq_lower(cross) / ee.1).next_down().max(0.0)
    } else {
        // A segment doubles cannot tell from a point: every point of it is within |e| of
        // u, so the distance is at least |w| − |e|.
        let (w2, e2) = (norm2(w).0, ee.1);
        let gap = (iv::sqrt((w2, w2)).0 - iv::sqrt((e2, e2)).1).next_down();
        if gap > 0.0 {
            (gap * gap).next_down()
        } else {
            0.0
        }
    };
    (if lo.is_nan() { 0.0 } else { lo }, hi)
}

/// Certified bounds `(lo, hi)` of the squared distance between two points.
pub(crate) fn point_point(p: Box64, q: Box64) -> (f64, f64) {
    norm2(minus(p, q))
}

/// Certified orientation of (a, b, c): `Some(true)` when counter-clockwise for certain,
/// `Some(false)` when clockwise, `None` when doubles cannot tell (collinear included).
fn orient(a: Box64, b: Box64, c: Box64) -> Option<bool> {
    let (ab, ac) = (minus(b, a), minus(c, a));
    let o = iv::sub(iv::mul(ab[0], ac[1]), iv::mul(ab[1], ac[0]));
    if o.0 > 0.0 {
        Some(true)
    } else if o.1 < 0.0 {
        Some(false)
    } else {
        None
    }
}

/// Certified bounds `(lo, hi)` of the squared distance between the closed segments [a, b]
/// and [c, d].
///
/// Disjoint segments are nearest at an end of one of them, so the distance is the least of
/// the four end-to-segment distances; it is never more than that least in any case (hi).
/// Certainly disjoint: c and d strictly on one side of the line ab, or a and b of the line
/// cd; then lo is the least of the four lower bounds. Certainly crossing (each pair strictly
/// on both sides of the other's line): the distance is 0. Otherwise lo = 0.
pub(crate) fn segment_segment(a: Box64, b: Box64, c: Box64, d: Box64) -> (f64, f64) {
    let ends = [
        point_segment(a, c, d),
        point_segment(b, c, d),
        point_segment(c, a, b),
        point_segment(d, a, b),
    ];
    // `f64::min` skips a NaN; the upper bounds are never NaN (`norm2`).
    let hi = ends.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
    let o = [
        orient(a, b, c),
        orient(a, b, d),
        orient(c, d, a),
        orient(c, d, b),
    ];
    let same_side = |x: Option<bool>, y: Option<bool>| x.is_some() && x == y;
    if same_side(o[0], o[1]) || same_side(o[2], o[3]) {
        let lo = ends.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
        return (lo, hi);
    }
    if o.iter().all(Option::is_some) {
        return (0.0, 0.0); // they cross
    }
    (0.0, hi)
}

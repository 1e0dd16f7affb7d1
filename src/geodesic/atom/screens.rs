//! An atom's certified double screens (`Atom::side`, `Atom::apart_f64`; `proofs/double-filters.md`)
//! and the boxes and bounds behind them, kept apart from the exact geometry.

use super::{Atom, AtomSide, Curve};
use crate::exact::oneroot::iv;
use crate::exact::rational::{self as rat, enclose_f64};
use crate::exact::Real;
use crate::geom::bounds::sq_lower;
use crate::geom::curve::{Circle, QPoint, RootPoint};
use std::cmp::Ordering;

/// A certified double box `[x, y]`.
type Box64 = [(f64, f64); 2];

/// ∂A in doubles (`proofs/double-filters.md`, "`Atom::side`"): per boundary piece, its curve,
/// the enclosures of its two ends (corners of A, so points of A) and a box holding the piece;
/// and the box of them all, which holds A.
#[derive(Clone, Debug)]
pub(super) struct PiecesF64 {
    pieces: Vec<(usize, [Box64; 2], crate::geodesic::Box2)>,
    pub(super) hull: crate::geodesic::Box2,
}

/// Certified bounds `(lo, hi)` of `|q − p|²` for a corner q and p's enclosure: the lower
/// from `sq_lower` per axis, moved down one ulp after the sum; the upper by `iv`.
pub(super) fn corner_dist2_f64(q: &RootPoint, px: (f64, f64), py: (f64, f64)) -> (f64, f64) {
    let (x, y) = q.enclosure_f64();
    let (dx, dy) = (iv::sub(x, px), iv::sub(y, py));
    let hi = iv::add(iv::mul(dx, dx), iv::mul(dy, dy)).1;
    ((sq_lower(dx) + sq_lower(dy)).next_down(), hi)
}

/// A certified lower bound of dist(p, σ)² for a segment piece σ of a line `curve` with end
/// enclosures `ends`, when the foot of p on the line certainly falls outside σ: then the
/// nearest point of σ is an end (the distance along a line is convex, least at the foot), so
/// the lesser of the two ends' box bounds. 0 otherwise (arcs, or the foot maybe within σ).
/// Positions along the line are `d·q` for d = (−n₁, n₀), in `iv` (`proofs/double-filters.md`,
/// "`Atom::side`").
fn segment_end_dist2_lower(
    curve: &Curve,
    ends: &[Box64; 2],
    px: (f64, f64),
    py: (f64, f64),
) -> f64 {
    let Curve::Line(l) = curve else {
        return 0.0;
    };
    let (n0, n1) = (enclose_f64(&l.n[0]), enclose_f64(&l.n[1]));
    let along = |x: (f64, f64), y: (f64, f64)| iv::sub(iv::mul(n0, y), iv::mul(n1, x));
    let s = along(px, py);
    let [e0, e1] = ends.map(|e| along(e[0], e[1]));
    let before = s.1 < e0.0.min(e1.0);
    let after = s.0 > e0.1.max(e1.1);
    if !(before || after) {
        return 0.0;
    }
    let pb = crate::geodesic::Box2::from_intervals([px, py]);
    let lower = ends
        .iter()
        .map(|e| pb.gap2_lower(&crate::geodesic::Box2::from_intervals(*e)))
        .fold(f64::INFINITY, f64::min);
    if lower.is_finite() {
        lower
    } else {
        0.0
    }
}

/// A certified upper bound of dist(p, A)² from an arc piece of ∂A on `curve` with end
/// enclosures `ends` (∂A runs counter-clockwise, so the piece is the ccw arc about its centre
/// from `ends[0]` to `ends[1]`, the part of the circle right of that chord): the foot
/// q = c + R (p − c)/|p − c| of p on the circle, when its box is certainly right of the
/// chord, is a point of A at distance | |p − c| − R | from p. ∞ for a segment, a full
/// circle (its ends coincide) or when unsure (`proofs/double-filters.md`, "`Atom::side`").
fn arc_foot_dist2_upper(curve: &Curve, ends: &[Box64; 2], px: (f64, f64), py: (f64, f64)) -> f64 {
    let Curve::Circle(c) = curve else {
        return f64::INFINITY;
    };
    let Some(q) = project_f64(curve, px, py) else {
        return f64::INFINITY;
    };
    let [e0, e1] = ends;
    let cross = iv::sub(
        iv::mul(iv::sub(e1[0], e0[0]), iv::sub(q[1], e0[1])),
        iv::mul(iv::sub(e1[1], e0[1]), iv::sub(q[0], e0[0])),
    );
    if !(cross.1 < 0.0 && cross.0.is_finite()) {
        return f64::INFINITY;
    }
    let gap = iv::sub(centre_dist_f64(c, px, py), c.radius.filter_f64());
    if !(gap.0.is_finite() && gap.1.is_finite()) {
        return f64::INFINITY;
    }
    let m = gap.0.abs().max(gap.1.abs());
    let up = (m * m).next_up();
    if up.is_finite() {
        up
    } else {
        f64::INFINITY
    }
}

/// An enclosure of |p − c| for the centre c of `circle` and p in the box (`px`, `py`): the
/// square root of |p − c|²'s bounds (the lower one by `sq_lower`, never below 0), outwards.
fn centre_dist_f64(circle: &Circle, px: (f64, f64), py: (f64, f64)) -> (f64, f64) {
    let (cx, cy) = (
        enclose_f64(&circle.center[0]),
        enclose_f64(&circle.center[1]),
    );
    let (dx, dy) = (iv::sub(px, cx), iv::sub(py, cy));
    let d2 = (sq_lower(dx) + sq_lower(dy)).next_down().max(0.0);
    let d2_hi = iv::add(iv::mul(dx, dx), iv::mul(dy, dy)).1;
    iv::sqrt((d2, d2_hi))
}

/// A certified lower bound of dist(p, curve)² from double enclosures of p (`px`, `py`):
/// `(n·p − k)² / |n|²` for a line, `(|p − c| − R)²` (when positive) for a circle. Every
/// step is rounded outwards (`oneroot::iv`), and an unbounded or NaN step gives 0.
pub(super) fn curve_dist2_lower(c: &Curve, px: (f64, f64), py: (f64, f64)) -> f64 {
    let lower = match c {
        Curve::Line(l) => {
            let (n0, n1) = (enclose_f64(&l.n[0]), enclose_f64(&l.n[1]));
            let v = iv::sub(iv::add(iv::mul(n0, px), iv::mul(n1, py)), l.k.filter_f64());
            let n2 = iv::add(iv::mul(n0, n0), iv::mul(n1, n1)).1;
            if !(n2 > 0.0 && n2.is_finite()) {
                return 0.0;
            }
            (sq_lower(v) / n2).next_down()
        }
        Curve::Circle(c) => {
            let d = centre_dist_f64(c, px, py);
            let r = c.radius.filter_f64();
            // |p − c| − R ≥ d.lo − R.hi, and R − |p − c| ≥ R.lo − d.hi.
            let gap = iv::sub(d, r).0.max(iv::sub(r, d).0);
            if gap > 0.0 {
                (gap * gap).next_down()
            } else {
                0.0
            }
        }
    };
    if lower.is_finite() {
        lower.max(0.0)
    } else {
        0.0
    }
}

/// A certified double enclosure of [`project`](super::project)`(curve, p)` from p's enclosure, `None` where
/// doubles do not bound it (p near a circle's centre, overflow). Every step rounds outwards
/// (`oneroot::iv`).
fn project_f64(curve: &Curve, px: (f64, f64), py: (f64, f64)) -> Option<[(f64, f64); 2]> {
    // 1/x for an interval x with 0 < lo.
    let recip = |(lo, hi): (f64, f64)| ((1.0 / hi).next_down(), (1.0 / lo).next_up());
    let q = match curve {
        Curve::Line(l) => {
            let (n0, n1) = (enclose_f64(&l.n[0]), enclose_f64(&l.n[1]));
            let n2 = iv::add(iv::mul(n0, n0), iv::mul(n1, n1));
            if n2.0.partial_cmp(&0.0) != Some(Ordering::Greater) {
                return None;
            }
            let v = iv::sub(iv::add(iv::mul(n0, px), iv::mul(n1, py)), l.k.filter_f64());
            let lambda = iv::mul(v, recip(n2));
            [
                iv::sub(px, iv::mul(lambda, n0)),
                iv::sub(py, iv::mul(lambda, n1)),
            ]
        }
        Curve::Circle(c) => {
            let (cx, cy) = (enclose_f64(&c.center[0]), enclose_f64(&c.center[1]));
            let (dx, dy) = (iv::sub(px, cx), iv::sub(py, cy));
            let d = iv::sqrt(iv::add(iv::mul(dx, dx), iv::mul(dy, dy)));
            if d.0.partial_cmp(&0.0) != Some(Ordering::Greater) {
                return None;
            }
            let s = iv::mul(c.radius.filter_f64(), recip(d));
            [iv::add(cx, iv::mul(s, dx)), iv::add(cy, iv::mul(s, dy))]
        }
    };
    q.iter()
        .all(|(l, h)| l.is_finite() && h.is_finite())
        .then_some(q)
}

/// Does the curve certainly miss the closed box `[x, y]` (certified doubles, outward
/// rounding)? A line misses it when `n·p − k` has one strict sign over the box (the interval
/// extension over the box encloses the range); a circle when the box is certainly farther
/// than the radius from every point of the centre's enclosure, or certainly inside the open
/// disc (its farthest point nearer than the radius).
pub(super) fn misses_box_f64(curve: &Curve, bx: [(f64, f64); 2]) -> bool {
    match curve {
        Curve::Line(l) => {
            let v = iv::sub(
                iv::add(
                    iv::mul(enclose_f64(&l.n[0]), bx[0]),
                    iv::mul(enclose_f64(&l.n[1]), bx[1]),
                ),
                l.k.filter_f64(),
            );
            v.0 > 0.0 || v.1 < 0.0
        }
        Curve::Circle(c) => {
            let r = c.radius.filter_f64();
            let centre = [enclose_f64(&c.center[0]), enclose_f64(&c.center[1])];
            let (mut near2, mut far2) = ((0.0, 0.0), (0.0, 0.0));
            for k in 0..2 {
                // Over the box and the centre's enclosure, |p_k − c_k| lies in [gap, reach].
                let d = iv::sub(bx[k], centre[k]);
                let gap = if d.0 > 0.0 {
                    d.0
                } else if d.1 < 0.0 {
                    -d.1
                } else {
                    0.0
                };
                let reach = d.1.max(-d.0);
                near2 = iv::add(near2, iv::mul((gap, gap), (gap, gap)));
                far2 = iv::add(far2, iv::mul((reach, reach), (reach, reach)));
            }
            let r2 = iv::mul(r, r);
            (r.1.is_finite() && near2.0 > r2.1) || (far2.1.is_finite() && far2.1 < r2.0)
        }
    }
}

/// Is every point of the box `q` strictly outside the counter-clockwise triangle t? Some edge
/// has the whole box on its right: cross(b − a, q − a) < 0 in certified doubles.
pub(super) fn outside_f64(t: &[QPoint; 3], q: [(f64, f64); 2]) -> bool {
    (0..3).any(|i| {
        let (a, b) = (&t[i], &t[(i + 1) % 3]);
        let (ax, ay) = (enclose_f64(&a[0]), enclose_f64(&a[1]));
        let (ex, ey) = (
            iv::sub(enclose_f64(&b[0]), ax),
            iv::sub(enclose_f64(&b[1]), ay),
        );
        let v = iv::sub(
            iv::mul(ex, iv::sub(q[1], ay)),
            iv::mul(ey, iv::sub(q[0], ax)),
        );
        v.1 < 0.0
    })
}

impl PiecesF64 {
    /// An upper bound of `sup u·x` over the atom (module docs of [`Atom::apart_f64`]): the
    /// largest `u·x` over the segments' end boxes and the other pieces' boxes, rounded up.
    /// ∞ when a term is not finite.
    fn support_f64(&self, curves: &[Curve], u: [f64; 2]) -> f64 {
        let up = |b: &Box64| {
            let v = iv::add(iv::mul((u[0], u[0]), b[0]), iv::mul((u[1], u[1]), b[1])).1;
            if v.is_finite() {
                v
            } else {
                f64::INFINITY
            }
        };
        self.pieces
            .iter()
            .map(|(ci, ends, bx)| match curves.get(*ci) {
                // A segment: u·x is largest at an end.
                Some(Curve::Line(_)) => up(&ends[0]).max(up(&ends[1])),
                // An arc (or a full circle) lies in its box.
                _ => up(&[(bx.lo[0], bx.hi[0]), (bx.lo[1], bx.hi[1])]),
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// ∂A's pieces ([`Atom::boundary`]) boxed; `None` when ∂A cannot be walked or a box is not
    /// finite (the filters are then skipped).
    fn of(atom: &Atom) -> Option<PiecesF64> {
        use crate::geodesic::atom_level::RealLevelPiece;
        use crate::geom::real_curve::{RealCircle, RealPoint};
        let enc = |q: &RootPoint| -> Box64 {
            let (x, y) = q.enclosure_f64();
            [x, y]
        };
        let hull = |a: Box64, b: Box64| [0, 1].map(|k| (a[k].0.min(b[k].0), a[k].1.max(b[k].1)));
        let mut pieces = Vec::new();
        for p in atom.boundary()? {
            let ends = [enc(&p.from), enc(&p.to)];
            let bx = match &atom.curves[p.curve] {
                Curve::Line(_) => hull(ends[0], ends[1]),
                Curve::Circle(c) => {
                    let (cx, cy) = (enclose_f64(&c.center[0]), enclose_f64(&c.center[1]));
                    let r = c.radius.filter_f64();
                    if p.full {
                        [cx, cy].map(|m| (iv::sub(m, r).0, iv::add(m, r).1))
                    } else {
                        let centre =
                            RealPoint::from_rationals(c.center[0].clone(), c.center[1].clone());
                        let arc = RealLevelPiece::Arc {
                            circle: RealCircle::new(centre, Real::from_sqrt_sum(&c.radius)).ok()?,
                            start: RealPoint::from(&p.from),
                            end: RealPoint::from(&p.to),
                        };
                        arc.bbox_f64()?
                    }
                }
            };
            if ![bx, ends[0], ends[1]].iter().all(|b| {
                b.iter()
                    .all(|(l, h)| l.is_finite() && h.is_finite() && l <= h)
            }) {
                return None;
            }
            pieces.push((p.curve, ends, crate::geodesic::Box2::from_intervals(bx)));
        }
        let first = pieces.first()?.2;
        let hull = pieces.iter().fold(first, |h, p| h.union(&p.2));
        Some(PiecesF64 { pieces, hull })
    }
}

impl Atom {
    /// Where p stands against A for a law at level c (`c2` holds c²): inside the closed A,
    /// or whether `dist(p, A)² < c²`; the comparison of [`Atom::nearest`]'s answer with c²,
    /// settled by certified double bounds where they can (`proofs/double-filters.md`,
    /// "`Atom::side`"), else exactly. `None` where `nearest` is.
    pub fn side(&self, p: &QPoint, c2: &crate::geodesic::Bound2) -> Option<AtomSide> {
        let (px, py) = (enclose_f64(&p[0]), enclose_f64(&p[1]));
        let pb = crate::geodesic::Box2::from_intervals([px, py]);
        let boxed = self.pieces_f64();
        // p's box apart from a box holding A: p is outside A, no exact membership test.
        let outside = boxed.is_some_and(|b| pb.gap2_lower(&b.hull) > 0.0);
        if !outside && self.contains(&RootPoint::from_rational(p)) {
            return Some(AtomSide::Inside);
        }
        if let Some(b) = boxed {
            // p is outside A. A chord between the ends of a boundary piece lies in the convex
            // A: certainly within c of p (at every corner of p's box) gives dist(p, A) < c.
            let corners = crate::geodesic::box_corners(&[px, py]);
            let near = b.pieces.iter().any(|(_, [e0, e1], _)| {
                corners
                    .iter()
                    .all(|q| crate::geodesic::within_segment_f64(q, e0, e1, c2.lo))
            });
            // Or the foot of p on an arc piece, certainly on that piece, certainly within c.
            let near = near
                || b.pieces.iter().any(|(ci, ends, _)| {
                    arc_foot_dist2_upper(&self.curves[*ci], ends, px, py) < c2.lo
                });
            if near {
                return Some(AtomSide::Below);
            }
            // ∂A is the union of the pieces: each piece certainly farther than c (by its box,
            // or by its whole supporting curve) gives dist(p, A) > c.
            let far = b.pieces.iter().all(|(ci, ends, bx)| {
                let curve = &self.curves[*ci];
                pb.gap2_lower(bx) > c2.hi
                    || curve_dist2_lower(curve, px, py) > c2.hi
                    || segment_end_dist2_lower(curve, ends, px, py) > c2.hi
            });
            if far {
                return Some(AtomSide::NotBelow);
            }
        }
        let corner_bounds: Vec<(f64, f64)> = self
            .corners
            .iter()
            .map(|q| corner_dist2_f64(q, px, py))
            .collect();
        // Some corner (a point of A) is certainly nearer than c.
        if corner_bounds.iter().any(|b| b.1 < c2.lo) {
            return Some(AtomSide::Below);
        }
        // p is outside A, so its nearest point of A is a corner or the foot of p on one
        // supporting curve ([`Atom::nearest`]'s candidates); a foot certainly outside A's
        // triangle is none. The least lower bound over the rest bounds dist(p, A)² below.
        let far = |lower: f64| lower > c2.hi;
        let corners_far = corner_bounds.iter().all(|b| far(b.0));
        let feet_far = || {
            self.curves.iter().all(|c| {
                project_f64(c, px, py).is_some_and(|q| outside_f64(&self.t, q))
                    || far(curve_dist2_lower(c, px, py))
            })
        };
        if !self.corners.is_empty() && corners_far && feet_far() {
            return Some(AtomSide::NotBelow);
        }
        let (d2, _) = self.nearest(p)?;
        Some(if d2.cmp_rational(&c2.value) == Ordering::Less {
            AtomSide::Below
        } else {
            AtomSide::NotBelow
        })
    }

    /// Are A and B certainly farther apart than √c2_hi, by the boxes holding them (∂A's
    /// pieces' boxes, `proofs/double-filters.md`)? Then so they are geodesically (a path is
    /// at least as long as the segment). `false` when unsure or when ∂A cannot be boxed.
    ///
    /// After the union boxes, separating axes: for a direction u, `sup u·A` is at most the
    /// largest `u·x` over the boxes of A's pieces' ends (segments) and the pieces' boxes
    /// (arcs), and `inf u·B` at least the least, so a positive gap between them, over |u|,
    /// bounds dist(A, B) below. The directions tried are the normals of both atoms' straight
    /// pieces and the line between the boxes' centres (any u is sound; these are the ones
    /// the nearest pair of two convex polygons has).
    pub fn apart_f64(&self, other: &Atom, c2_hi: f64) -> bool {
        let (Some(a), Some(b)) = (self.pieces_f64(), other.pieces_f64()) else {
            return false;
        };
        if a.hull.gap2_lower(&b.hull) > c2_hi {
            return true;
        }
        let centre = |h: &crate::geodesic::Box2| [0, 1].map(|k| (h.lo[k] + h.hi[k]) / 2.0);
        let (ca, cb) = (centre(&a.hull), centre(&b.hull));
        let mut dirs = vec![[cb[0] - ca[0], cb[1] - ca[1]]];
        // The nearest pair of piece ends (midpoints of their boxes), and from each arc's
        // centre to the other atom's nearest end: the directions of the nearest pair when it
        // is corner to corner or on an arc.
        let mid = |e: &Box64| [0, 1].map(|k| (e[k].0 + e[k].1) / 2.0);
        let ends = |p: &PiecesF64| -> Vec<[f64; 2]> {
            p.pieces.iter().map(|(_, e, _)| mid(&e[0])).collect()
        };
        let (ea, eb) = (ends(a), ends(b));
        let d2 = |p: &[f64; 2], q: &[f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let nearest = |q: &[f64; 2], set: &[[f64; 2]]| {
            set.iter()
                .copied()
                .min_by(|x, y| d2(x, q).total_cmp(&d2(y, q)))
        };
        if let Some((p, q)) = ea
            .iter()
            .filter_map(|p| nearest(p, &eb).map(|q| (*p, q)))
            .min_by(|x, y| d2(&x.0, &x.1).total_cmp(&d2(&y.0, &y.1)))
        {
            dirs.push([q[0] - p[0], q[1] - p[1]]);
        }
        for (atom, pieces, others, sign) in [(self, a, &eb, 1.0), (other, b, &ea, -1.0)] {
            for (ci, ..) in &pieces.pieces {
                if let Curve::Circle(c) = &atom.curves[*ci] {
                    let w = [
                        rat::to_f64_approx(&c.center[0]),
                        rat::to_f64_approx(&c.center[1]),
                    ];
                    if let Some(q) = nearest(&w, others) {
                        dirs.push([sign * (q[0] - w[0]), sign * (q[1] - w[1])]);
                    }
                }
            }
        }
        for (atom, pieces) in [(self, a), (other, b)] {
            for (ci, ends, _) in &pieces.pieces {
                if let Curve::Line(_) = atom.curves[*ci] {
                    let mid = |e: &Box64| [0, 1].map(|k| (e[k].0 + e[k].1) / 2.0);
                    let (p, q) = (mid(&ends[0]), mid(&ends[1]));
                    dirs.push([p[1] - q[1], q[0] - p[0]]);
                }
            }
        }
        dirs.iter().any(|u| {
            let sa = a.support_f64(&self.curves, *u);
            let sb = b.support_f64(&other.curves, [-u[0], -u[1]]);
            // gap = inf u·B − sup u·A >= −sb − sa, rounded down.
            let gap = (-(sb + sa)).next_down();
            let (ux, uy) = (
                iv::mul((u[0], u[0]), (u[0], u[0])),
                iv::mul((u[1], u[1]), (u[1], u[1])),
            );
            let u2 = iv::add(ux, uy).1;
            if !(gap > 0.0 && gap.is_finite() && u2 > 0.0 && u2.is_finite()) {
                return false;
            }
            iv::mul((gap, gap), (gap, gap)).0 > iv::mul((c2_hi, c2_hi), (u2, u2)).1
        })
    }

    /// ∂A's pieces boxed in doubles, built on first use.
    pub(super) fn pieces_f64(&self) -> Option<&PiecesF64> {
        self.pieces_f64.get_or_init(|| PiecesF64::of(self)).as_ref()
    }
}

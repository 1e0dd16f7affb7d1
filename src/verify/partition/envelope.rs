//! A Euclidean guard's level pieces in one triangle, trimmed towards {δ = c}
//! (`proofs/double-filters.md`, "trimming level pieces at their meets").
//!
//! `DistanceField::level_set` gives, per boundary segment σ of D, the parts of σ's level curve
//! {dist_σ = c} in τ: a superset of {δ = c} ∩ τ whose pieces cross each other. Split every
//! piece at its meets with the others (and at the ends of pieces on the same curve). On each
//! open sub-piece the sign of δ − c is constant: δ − c changes sign along a piece only where
//! another σ' has dist_σ' = c, which is a point of the superset's other pieces. So one
//! certified test point per sub-piece decides whether it lies in {δ < c}, and such sub-pieces
//! are dropped; consecutive kept sub-pieces stay one piece.

use super::{meet, Piece};
use crate::exact::oneroot::iv;
use crate::exact::{Rational, Sign, SqrtSum};
use crate::geodesic::atom_level::same_curve;
use crate::geodesic::level::LevelPiece;
use crate::geodesic::DistanceField;
use crate::geom::arc::{orient, Arc};
use crate::geom::curve::RootPoint;
use crate::geom::Orientation;
use std::cmp::Ordering;

/// Fewer pieces than this: left as they are (trimming costs meets the partition makes anyway
/// for many pieces, and gains little for few).
const MIN_PIECES: usize = 6;

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

/// The points sorted along the piece (all on it): by the line's direction for a segment, from
/// the start counter-clockwise for an arc. Exact comparisons.
fn sort_along(p: &LevelPiece, pts: &mut [RootPoint]) {
    match p {
        LevelPiece::Segment(_, _, (n, _)) => {
            let d = [n[1].clone(), -&n[0]];
            pts.sort_by(|a, b| {
                a.linear(&zero(), &d[0], &d[1])
                    .cmp_exact(&b.linear(&zero(), &d[0], &d[1]))
            });
        }
        LevelPiece::Arc(arc) => {
            let (s, e) = (arc.start(), arc.end());
            pts.sort_by(|a, b| {
                if a.same_point(b) {
                    Ordering::Equal
                } else if a.same_point(s) || b.same_point(e) {
                    Ordering::Less
                } else if b.same_point(s) || a.same_point(e) {
                    Ordering::Greater
                } else if orient(a, e, b) == Sign::Negative {
                    // b on the ccw arc from a to e.
                    Ordering::Less
                } else {
                    Ordering::Greater
                }
            });
        }
    }
}

/// The sub-piece of p from a to b (consecutive along it).
fn sub_piece(p: &LevelPiece, a: &RootPoint, b: &RootPoint) -> LevelPiece {
    match p {
        LevelPiece::Segment(_, _, line) => LevelPiece::Segment(a.clone(), b.clone(), line.clone()),
        LevelPiece::Arc(arc) => LevelPiece::Arc(Arc::on_circle(
            arc.circle().clone(),
            a.clone(),
            b.clone(),
            Orientation::Ccw,
        )),
    }
}

/// Is the open sub-piece from a to b certainly inside {δ < c}? A test point: the midpoint y
/// of the chord [a, b], enclosed from a's and b's enclosures. On a segment y is on the open
/// sub-piece; on an arc the arc's midpoint x is within h of y (h the sagitta: at most w²/R
/// for a minor arc of half-chord w, at most 2R otherwise), and dist_σ' is 1-Lipschitz, so
/// y within c − h of one boundary segment σ' puts x within c.
fn sub_inside(f: &DistanceField, p: &LevelPiece, a: &RootPoint, b: &RootPoint, c_lo: f64) -> bool {
    let (ea, eb) = (a.enclosure_f64(), b.enclosure_f64());
    let half = (0.5, 0.5);
    let y = [
        iv::mul(half, iv::add(ea.0, eb.0)),
        iv::mul(half, iv::add(ea.1, eb.1)),
    ];
    let h = match p {
        LevelPiece::Segment(..) => 0.0,
        LevelPiece::Arc(arc) => {
            let circle = arc.circle();
            let r = circle.radius.filter_f64();
            let e = crate::exact::rational::enclose_f64;
            let (cx, cy) = (e(&circle.center[0]), e(&circle.center[1]));
            let va = [iv::sub(ea.0, cx), iv::sub(ea.1, cy)];
            let vb = [iv::sub(eb.0, cx), iv::sub(eb.1, cy)];
            let cross = iv::sub(iv::mul(va[0], vb[1]), iv::mul(va[1], vb[0]));
            if cross.0 > 0.0 && r.0 > 0.0 {
                let (dx, dy) = (iv::sub(ea.0, eb.0), iv::sub(ea.1, eb.1));
                let chord2 = iv::add(iv::mul(dx, dx), iv::mul(dy, dy)).1;
                // w² = chord²/4, rounded up (exact unless chord² is subnormal), then one
                // division rounded up: two roundings, each moved one ulp up.
                ((chord2 * 0.25).next_up() / r.0).next_up()
            } else {
                (2.0 * r.1).next_up()
            }
        }
    };
    let m = (c_lo - h).next_down();
    if !(h.is_finite() && m > 0.0) {
        return false;
    }
    let c2 = (m * m).next_down();
    f.corners_in_sublevel_f64(&crate::geodesic::box_corners(&y), c2)
}

/// The guard's level pieces in one triangle with the parts certainly inside {δ < c} cut away.
pub(super) fn trim(f: &DistanceField, pieces: Vec<LevelPiece>, c: &SqrtSum) -> Vec<LevelPiece> {
    let (c_lo, _) = c.enclose_f64();
    if pieces.len() < MIN_PIECES || c_lo.is_nan() || c_lo <= 0.0 {
        return pieces;
    }
    let ps: Vec<Piece> = pieces.iter().cloned().map(Piece::from).collect();
    let boxes: Vec<[(f64, f64); 2]> = ps.iter().map(Piece::bbox_f64).collect();
    let apart = |i: usize, j: usize| {
        (0..2).any(|k| boxes[i][k].1 < boxes[j][k].0 || boxes[j][k].1 < boxes[i][k].0)
    };
    let mut out = Vec::with_capacity(pieces.len());
    for (i, p) in pieces.iter().enumerate() {
        if matches!(p, LevelPiece::Arc(a) if a.is_full() || a.orientation() != Orientation::Ccw) {
            out.push(p.clone());
            continue;
        }
        let mut pts: Vec<RootPoint> = ps[i].ends();
        for j in 0..ps.len() {
            if j == i || apart(i, j) {
                continue;
            }
            if same_curve(&ps[i].curve(), &ps[j].curve()) {
                pts.extend(ps[j].ends().into_iter().filter(|q| ps[i].holds_on_curve(q)));
            } else {
                pts.extend(meet(&ps[i], &ps[j]));
            }
        }
        sort_along(p, &mut pts);
        pts.dedup_by(|x, y| x.same_point(y));
        if pts.len() <= 2 {
            // No split strictly inside: the piece whole, tested once.
            if pts.len() == 2 && sub_inside(f, p, &pts[0], &pts[1], c_lo) {
                continue;
            }
            out.push(p.clone());
            continue;
        }
        // Maximal runs of kept sub-pieces.
        let mut run: Option<usize> = None;
        for k in 0..pts.len() - 1 {
            let keep = !sub_inside(f, p, &pts[k], &pts[k + 1], c_lo);
            match (keep, run) {
                (true, None) => run = Some(k),
                (false, Some(s)) => {
                    out.push(sub_piece(p, &pts[s], &pts[k]));
                    run = None;
                }
                _ => {}
            }
        }
        if let Some(s) = run {
            if s == 0 {
                out.push(p.clone());
            } else {
                out.push(sub_piece(p, &pts[s], &pts[pts.len() - 1]));
            }
        }
    }
    out
}

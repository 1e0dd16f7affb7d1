//! The deciding curves' pieces in τ (`Piece`: segments, arcs, `Real` level pieces) and their
//! exact meets, kept apart from the decomposition that uses them.

use super::{passes_exact, Bound};
use crate::exact::rational as rat;
use crate::exact::{OneRoot, Rational, Sign, SqrtSum};
use crate::geodesic::level::LevelPiece;
use crate::geom::arc::Arc;
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::intersect::lines::{Curve, K1Line};
use std::cmp::Ordering;

/// A piece of a deciding curve inside τ.
#[derive(Clone, Debug)]
pub(super) enum Piece {
    /// On the line n·p = k, from a to b.
    Line {
        line: K1Line,
        a: RootPoint,
        b: RootPoint,
    },
    Arc(Arc),
}

pub(super) fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

pub(super) fn zero() -> Rational {
    Rational::from_integer(0.into())
}

impl From<LevelPiece> for Piece {
    fn from(p: LevelPiece) -> Piece {
        match p {
            LevelPiece::Segment(a, b, (n, k)) => Piece::Line {
                line: K1Line { n, k },
                a,
                b,
            },
            LevelPiece::Arc(arc) => Piece::Arc(arc),
        }
    }
}

impl Piece {
    /// The line or circle the piece lies on.
    pub(super) fn curve(&self) -> Curve {
        match self {
            Piece::Line { line, .. } => Curve::Line(line.clone()),
            Piece::Arc(a) => Curve::Circle(a.circle().clone()),
        }
    }

    /// Is q (on the piece's curve) on the piece?
    pub(super) fn holds(&self, q: &RootPoint) -> bool {
        match self {
            Piece::Line { line, a, b } => {
                // Between a and b along the direction d = (n_y, −n_x).
                let d = [line.n[1].clone(), -&line.n[0]];
                let s = |p: &RootPoint| p.linear(&zero(), &d[0], &d[1]);
                let (sa, sb, sq) = (s(a), s(b), s(q));
                let (lo, hi) = if sa.cmp_exact(&sb) == Ordering::Greater {
                    (sb, sa)
                } else {
                    (sa, sb)
                };
                lo.cmp_exact(&sq) != Ordering::Greater && sq.cmp_exact(&hi) != Ordering::Greater
            }
            Piece::Arc(arc) => arc.contains(q),
        }
    }

    /// [`Piece::holds`] for a point known to lie on the piece's line or circle (built on
    /// it: a meet of two curves, a vertical crossing, an extreme point): for an arc only the
    /// place along it is left to decide, and the zero test "on the circle" is skipped.
    pub(super) fn holds_on_curve(&self, q: &RootPoint) -> bool {
        match self {
            Piece::Line { .. } => self.holds(q),
            Piece::Arc(arc) => arc.place_on_circle(q).is_some(),
        }
    }

    pub(super) fn ends(&self) -> Vec<RootPoint> {
        match self {
            Piece::Line { a, b, .. } => vec![a.clone(), b.clone()],
            Piece::Arc(arc) if arc.is_full() => Vec::new(),
            Piece::Arc(arc) => vec![arc.start().clone(), arc.end().clone()],
        }
    }

    /// Where the piece crosses the vertical line x = xs, for xs strictly between critical
    /// values (so never at an end).
    pub(super) fn crossings(&self, xs: &Rational) -> Vec<(OneRoot, i8)> {
        match self {
            Piece::Line { line, a, b } => {
                if line.n[1] == zero() {
                    return Vec::new(); // vertical: on a critical line, never crossed
                }
                let (ax, bx) = (a.x(), b.x());
                let inside = |lo: &OneRoot, hi: &OneRoot| {
                    lo.cmp_rational(xs) == Ordering::Less
                        && hi.cmp_rational(xs) == Ordering::Greater
                };
                if !(inside(&ax, &bx) || inside(&bx, &ax)) {
                    return Vec::new();
                }
                // Invariant: n[1] != 0 (a vertical line returned above), so the division
                // by n[1] cannot fail and the fallback is never taken.
                let y = (&line.k - &k1(&rat::mul(&line.n[0], xs)))
                    .div_rational(&line.n[1])
                    .unwrap_or_else(|_| SqrtSum::zero());
                vec![(OneRoot::from_sqrt_sum(y), 0)]
            }
            Piece::Arc(arc) => {
                let c = arc.circle();
                let dx = rat::sub(xs, &c.center[0]);
                let g = &c.radius * &c.radius - k1(&rat::mul(&dx, &dx));
                if g.sign() != Sign::Positive {
                    return Vec::new();
                }
                [1i8, -1]
                    .into_iter()
                    .filter_map(|s| {
                        let p = RootPoint {
                            ax: k1(xs),
                            ay: k1(&c.center[1]),
                            bx: SqrtSum::zero(),
                            by: SqrtSum::from_integer(s.into()),
                            gamma: g.clone(),
                        };
                        // Never at an end: the ends' x are critical, xs lies between.
                        arc.holds_off_ends(&p).then(|| (p.y(), s))
                    })
                    .collect()
            }
        }
    }

    /// Exactly the same piece: the same segment either way round, or the same arc.
    fn same_as(&self, o: &Piece) -> bool {
        match (self, o) {
            (Piece::Line { a, b, .. }, Piece::Line { a: c, b: d, .. }) => {
                (same_point(a, c) && same_point(b, d)) || (same_point(a, d) && same_point(b, c))
            }
            (Piece::Arc(x), Piece::Arc(y)) => {
                let (c, d) = (x.circle(), y.circle());
                c.center == d.center
                    && x.is_full() == y.is_full()
                    && OneRoot::from_sqrt_sum(c.radius.clone())
                        .cmp_exact(&OneRoot::from_sqrt_sum(d.radius.clone()))
                        == Ordering::Equal
                    && (x.is_full()
                        || (same_point(x.start(), y.start()) && same_point(x.end(), y.end())))
            }
            _ => false,
        }
    }

    /// Does the piece run along an edge of the triangle `verts`?
    fn along_edge(&self, verts: &[QPoint; 3]) -> bool {
        let Piece::Line { a, b, .. } = self else {
            return false;
        };
        (0..3).any(|k| {
            passes_exact(verts, None, Bound::Edge(k), a)
                && passes_exact(verts, None, Bound::Edge(k), b)
        })
    }

    /// A certified double box containing the piece (outward-rounded enclosures: a segment's
    /// ends, an arc's whole circle), `[x, y]` intervals; the whole plane where doubles fail.
    /// Two pieces with disjoint boxes do not meet, and a piece whose x-interval excludes x does
    /// not cross the vertical line there (`proofs/double-filters.md`).
    pub(super) fn bbox_f64(&self) -> [(f64, f64); 2] {
        use crate::exact::oneroot::iv;
        let b = match self {
            Piece::Line { a, b, .. } => {
                let (ea, eb) = (a.enclosure_f64(), b.enclosure_f64());
                [
                    (ea.0 .0.min(eb.0 .0), ea.0 .1.max(eb.0 .1)),
                    (ea.1 .0.min(eb.1 .0), ea.1 .1.max(eb.1 .1)),
                ]
            }
            Piece::Arc(arc) => {
                let c = arc.circle();
                let r = c.radius.filter_f64();
                let m = r.0.abs().max(r.1.abs()); // |radius| <= m
                let r = (-m, m);
                let e = crate::exact::rational::enclose_f64;
                let (cx, cy) = (e(&c.center[0]), e(&c.center[1]));
                let (x, y) = (iv::add(cx, r), iv::add(cy, r));
                [x, y]
            }
        };
        if b.iter()
            .all(|(l, h)| l.is_finite() && h.is_finite() && l <= h)
        {
            b
        } else {
            [(f64::NEG_INFINITY, f64::INFINITY); 2]
        }
    }

    /// An arc's leftmost and rightmost points, where they lie on it (none for a segment).
    pub(super) fn extremes(&self) -> Vec<RootPoint> {
        let Piece::Arc(arc) = self else {
            return Vec::new();
        };
        let c = arc.circle();
        [1i64, -1]
            .into_iter()
            .map(|s| {
                RootPoint::from_k1(
                    k1(&c.center[0]) + c.radius.mul_rational(&Rational::from_integer(s.into())),
                    k1(&c.center[1]),
                )
            })
            .filter(|e| arc.place_on_circle(e).is_some())
            .collect()
    }
}

/// p = q exactly (doubles screen out the distant pairs first; never a decision).
pub(crate) fn same_point(p: &RootPoint, q: &RootPoint) -> bool {
    let (px, py, qx, qy) = (p.x(), p.y(), q.x(), q.y());
    let close = |a: &OneRoot, b: &OneRoot| {
        let (a, b) = (a.enclose_f64(), b.enclose_f64());
        a.0 <= b.1 && b.0 <= a.1
    };
    close(&px, &qx)
        && close(&py, &qy)
        && px.cmp_exact(&qx) == Ordering::Equal
        && py.cmp_exact(&qy) == Ordering::Equal
}

/// The pieces that add a curve to τ: one copy of each (two guards' frontiers, or a
/// frontier and an atom's curve, may run together), none along τ's edges (they bound every
/// slab already). Fewer pieces, fewer meets, and no meet that repeats a known point.
pub(super) fn distinct_pieces(
    pieces: Vec<(Piece, usize)>,
    verts: &[QPoint; 3],
) -> (Vec<Piece>, Vec<Vec<usize>>) {
    let mut out: Vec<Piece> = Vec::with_capacity(pieces.len());
    let mut owners: Vec<Vec<usize>> = Vec::with_capacity(pieces.len());
    for (p, i) in pieces {
        if p.along_edge(verts) {
            continue;
        }
        match out.iter().position(|q| q.same_as(&p)) {
            Some(k) => {
                if !owners[k].contains(&i) {
                    owners[k].push(i);
                    owners[k].sort_unstable();
                }
            }
            None => {
                out.push(p);
                owners.push(vec![i]);
            }
        }
    }
    (out, owners)
}

/// The meets of two pieces with certified boxes `bx`, `by` ([`Piece::bbox_f64`]). Two arcs
/// whose circles certainly cross have no meet on both pieces when each meeting point's
/// certified box misses one piece's box or is certainly off one arc
/// (`Arc::certainly_off_f64`): answered without the exact construction
/// (`proofs/double-filters.md`, "Circles that cannot meet").
pub(super) fn meet_boxed(
    x: &Piece,
    bx: &[(f64, f64); 2],
    y: &Piece,
    by: &[(f64, f64); 2],
) -> Vec<RootPoint> {
    if let (Piece::Arc(a), Piece::Arc(b)) = (x, y) {
        let overlaps = |p: &[(f64, f64); 2], q: &[(f64, f64); 2]| {
            (0..2).all(|k| p[k].0 <= q[k].1 && q[k].0 <= p[k].1)
        };
        if let Some(pts) = crate::geom::intersect::circles::circle_meets_f64(a.circle(), b.circle())
        {
            let on_both = |p: &[(f64, f64); 2]| {
                overlaps(p, bx)
                    && overlaps(p, by)
                    && !a.certainly_off_f64(*p)
                    && !b.certainly_off_f64(*p)
            };
            if !pts.iter().any(on_both) {
                return Vec::new();
            }
        }
    }
    meet(x, y)
}

pub(super) fn meet(x: &Piece, y: &Piece) -> Vec<RootPoint> {
    crate::geom::intersect::lines::meet(&x.curve(), &y.curve())
        .into_iter()
        .filter(|p| x.holds_on_curve(p) && y.holds_on_curve(p))
        .collect()
}

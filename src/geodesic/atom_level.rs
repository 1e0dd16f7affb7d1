//! Level sets `{δ_A = c}` of type-2 atom fields (`proofs/atoms.md` §5), on the `Real` rung.
//!
//! Where δ_A is the Euclidean distance to A (inside A's triangle t, and in the atom site's
//! region of a funnel beyond it), the level set is part of the boundary of `A ⊕ disc(c)`: walk
//! ∂A counter-clockwise piece by piece (each on one edge line of t or one constraint's level
//! curve); each piece offsets outward by c (a parallel segment, or a concentric arc of radius
//! ρ + c), and at each corner an arc of radius c centred at the corner joins the offsets of
//! its two pieces. Where a point site `(c₀, g)` holds, the level set is the circle of centre
//! c₀ and radius c − g. Every piece is then clipped to its region (a convex polygon: the
//! triangle and the funnel's rays), exactly.
//!
//! The pieces of ∂A are found without tracing: every boundary piece runs along one curve
//! between two consecutive candidate points on it (corners and junctions are candidates), so
//! each gap between consecutive candidates on a curve is tested once, at a point strictly
//! inside it with K1 coordinates (a rational parameter on a line, a rational unit direction
//! on a circle).

use super::atom::{line_value, Atom, AtomField, Curve, K1Line};
use crate::exact::{NonNegative, Rational, Real, Sign, SqrtSum};
use crate::geom::arc::orient as orient_root;
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::real_curve::{
    line_circle, orient, RealCircle, RealLine, RealLineCircle, RealPoint,
};

/// A piece of a level curve with `Real` data.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // built once per piece, matched at once
pub enum RealLevelPiece {
    Segment(RealPoint, RealPoint),
    /// The counter-clockwise arc of the circle from `start` to `end`.
    Arc {
        circle: RealCircle,
        start: RealPoint,
        end: RealPoint,
    },
}

impl RealLevelPiece {
    /// A certified double box `[x, y]` holding the piece (`proofs/double-filters.md`, "atom
    /// level pieces inside the sublevel set"): a segment in the box of its ends' cached
    /// enclosures; an arc in the box of its ends and of those axis-extreme points of its
    /// circle (centre ± radius) that are not certainly off it. `None` when an enclosure is
    /// infinite.
    pub fn bbox_f64(&self) -> Option<[(f64, f64); 2]> {
        let enc = |p: &RealPoint| [p.x.enclose_cached_f64(), p.y.enclose_cached_f64()];
        let hull = |a: [(f64, f64); 2], b: [(f64, f64); 2]| {
            [0, 1].map(|k| (a[k].0.min(b[k].0), a[k].1.max(b[k].1)))
        };
        let b = match self {
            RealLevelPiece::Segment(a, b) => hull(enc(a), enc(b)),
            RealLevelPiece::Arc { circle, start, end } => return arc_box_f64(circle, start, end),
        };
        b.iter()
            .all(|(l, h)| l.is_finite() && h.is_finite() && l <= h)
            .then_some(b)
    }
}

/// A certified double box holding the ccw arc of `circle` from `start` to `end`: the box of
/// its ends and of those axis-extreme points of the circle (centre ± radius) that are not
/// certainly off it. `None` when an enclosure is infinite.
fn arc_box_f64(circle: &RealCircle, start: &RealPoint, end: &RealPoint) -> Option<[(f64, f64); 2]> {
    use crate::exact::oneroot::iv;
    let enc = |p: &RealPoint| [p.x.enclose_cached_f64(), p.y.enclose_cached_f64()];
    let hull = |a: [(f64, f64); 2], b: [(f64, f64); 2]| {
        [0, 1].map(|k| (a[k].0.min(b[k].0), a[k].1.max(b[k].1)))
    };
    let b = {
        let (s, e, c) = (enc(start), enc(end), enc(circle.center()));
        let r = circle.radius().enclose_cached_f64();
        let vs = [iv::sub(s[0], c[0]), iv::sub(s[1], c[1])];
        let ve = [iv::sub(e[0], c[0]), iv::sub(e[1], c[1])];
        let pos = |x: (f64, f64)| x.0 > 0.0;
        let neg = |x: (f64, f64)| x.1 < 0.0;
        let arc_cross = iv::sub(iv::mul(vs[0], ve[1]), iv::mul(vs[1], ve[0]));
        let mut out = hull(s, e);
        // The extreme in unit direction u (an axis, sign sg): cross(v, u) and
        // cross(u, v) in terms of v's coordinates.
        for (axis, sg) in [(0usize, 1.0f64), (1, 1.0), (0, -1.0), (1, -1.0)] {
            let cross_vu = |v: &[(f64, f64); 2]| -> (f64, f64) {
                // u = sg·e_axis: cross(v, e_x) = −v_y, cross(v, e_y) = v_x.
                let w = if axis == 0 { (-v[1].1, -v[1].0) } else { v[0] };
                if sg > 0.0 {
                    w
                } else {
                    (-w.1, -w.0)
                }
            };
            let neg_iv = |x: (f64, f64)| (-x.1, -x.0);
            // E strictly inside the complementary ccw arc from e to s (a minor arc):
            // certainly off.
            let off_minor_complement =
                neg(arc_cross) && pos(cross_vu(&ve)) && pos(neg_iv(cross_vu(&vs)));
            // The arc itself minor and E certainly outside its angle.
            let off_minor_arc =
                pos(arc_cross) && (neg(cross_vu(&vs)) || neg(neg_iv(cross_vu(&ve))));
            if off_minor_complement || off_minor_arc {
                continue;
            }
            let mut pt = c;
            pt[axis] = if sg > 0.0 {
                iv::add(c[axis], r)
            } else {
                iv::sub(c[axis], r)
            };
            out = hull(out, pt);
        }
        out
    };
    b.iter()
        .all(|(l, h)| l.is_finite() && h.is_finite() && l <= h)
        .then_some(b)
}

/// Is every point of the box certainly within √c2_lo of the convex set holding the points
/// enclosed by `qs`? The distance to a convex set is convex, so a box corner each; a corner is
/// within when it is within of the segment between two of those points (in the set).
pub(crate) fn box_within_points_f64(
    qs: &[[(f64, f64); 2]],
    b: &[(f64, f64); 2],
    c2_lo: f64,
) -> bool {
    if qs.is_empty() {
        return false;
    }
    super::box_corners(b).iter().all(|p| {
        (0..qs.len()).any(|k| super::within_segment_f64(p, &qs[k], &qs[(k + 1) % qs.len()], c2_lo))
    })
}

/// One piece of ∂A: along curve `curve` from `from` to `to`, A on the left; `full` for a
/// whole circle (then `from` = `to`).
#[derive(Clone, Debug)]
pub(super) struct BPiece {
    pub(super) curve: usize,
    pub(super) from: RootPoint,
    pub(super) to: RootPoint,
    pub(super) full: bool,
}

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

fn real(q: &Rational) -> Real {
    Real::from_rational(q.clone())
}

/// The sign of `n·x − k` inside A, for a line curve (t's edges: their left normal points into
/// t; level lines: the sublevel side is `n·x <= k`).
fn inside_sign(owner: Option<usize>) -> Sign {
    if owner.is_none() {
        Sign::Positive
    } else {
        Sign::Negative
    }
}

fn on_curve(curve: &Curve, q: &RootPoint) -> bool {
    match curve {
        Curve::Line(l) => line_value(l, q).sign() == Sign::Zero,
        Curve::Circle(c) => q.side_of_circle(c) == Sign::Zero,
    }
}

/// Counter-clockwise angular order around the rational centre c.
fn angle_cmp(c: &QPoint, a: &RootPoint, b: &RootPoint) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    let half = |q: &RootPoint| -> u8 {
        match q.y().cmp_rational(&c[1]) {
            Ordering::Greater => 0,
            Ordering::Equal if q.x().cmp_rational(&c[0]) == Ordering::Greater => 0,
            _ => 1,
        }
    };
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    match orient_root(&RootPoint::from_rational(c), a, b) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    }
}

/// Is m strictly inside the counter-clockwise arc from a to b around c (a = b: the circle
/// minus a)?
fn ccw_between(c: &RootPoint, a: &RootPoint, m: &RootPoint, b: &RootPoint) -> bool {
    let o = |x: &RootPoint, y: &RootPoint| orient_root(c, x, y);
    if a.same_point(b) {
        return !m.same_point(a);
    }
    match o(a, b) {
        Sign::Positive => o(a, m) == Sign::Positive && o(m, b) == Sign::Positive,
        Sign::Negative => o(b, m) == Sign::Negative || o(m, a) == Sign::Negative,
        Sign::Zero => o(a, m) == Sign::Positive,
    }
}

/// A point with K1 coordinates strictly inside the ccw arc from a to b of the circle.
fn point_on_arc(
    circle: &crate::geom::curve::Circle,
    a: &RootPoint,
    b: &RootPoint,
    full: bool,
) -> Option<RootPoint> {
    let c = &circle.center;
    let (cx, cy) = (
        crate::exact::rational::to_f64_approx(&c[0]),
        crate::exact::rational::to_f64_approx(&c[1]),
    );
    let ang = |p: &RootPoint| (p.y().to_f64_approx() - cy).atan2(p.x().to_f64_approx() - cx);
    let (ta, tb) = (ang(a), ang(b));
    let mut span = tb - ta;
    while span <= 0.0 {
        span += std::f64::consts::TAU;
    }
    if full || a.same_point(b) {
        span = std::f64::consts::TAU;
    }
    let croot = RootPoint::from_rational(c);
    for frac in [0.5, 0.25, 0.75, 0.1, 0.9] {
        let mut th = ta + span * frac;
        while th > std::f64::consts::PI {
            th -= std::f64::consts::TAU;
        }
        // A rational unit vector near angle th: ((1 − s²), 2s)/(1 + s²) with s = tan(th/2).
        let u: [Rational; 2] = if (th.abs() - std::f64::consts::PI).abs() < 1e-9 {
            [Rational::from_integer((-1).into()), zero()]
        } else {
            let s = crate::exact::rational::from_f64_exact((th / 2.0).tan())?;
            let one = Rational::from_integer(1.into());
            let den = &one + &s * &s;
            [(&one - &s * &s) / &den, (&s + &s) / &den]
        };
        let m = RootPoint::from_k1(
            SqrtSum::from_rational(c[0].clone()) + circle.radius.mul_rational(&u[0]),
            SqrtSum::from_rational(c[1].clone()) + circle.radius.mul_rational(&u[1]),
        );
        if full || ccw_between(&croot, a, &m, b) {
            return Some(m);
        }
    }
    None
}

/// A point with K1 coordinates strictly between a and b on the line (parameters sa < sb of
/// `d·x`, d the line's direction with |d| = |n|).
fn point_on_line(l: &K1Line, d: &QPoint, a: &RootPoint, b: &RootPoint) -> Option<RootPoint> {
    let (sa, sb) = (
        a.linear(&zero(), &d[0], &d[1]),
        b.linear(&zero(), &d[0], &d[1]),
    );
    let (fa, fb) = (sa.to_f64_approx(), sb.to_f64_approx());
    let n2 = &l.n[0] * &l.n[0] + &l.n[1] * &l.n[1];
    for frac in [0.5, 0.25, 0.75, 0.1, 0.9] {
        let s = crate::exact::rational::from_f64_exact(fa + (fb - fa) * frac)?;
        if sa.cmp_rational(&s) != std::cmp::Ordering::Less
            || sb.cmp_rational(&s) != std::cmp::Ordering::Greater
        {
            continue;
        }
        // x(s) = (k n + s d)/|n|²: on the line, with d·x(s) = s.
        let inv = n2.recip();
        return Some(RootPoint::from_k1(
            (l.k.mul_rational(&l.n[0]) + SqrtSum::from_rational(&s * &d[0])).mul_rational(&inv),
            (l.k.mul_rational(&l.n[1]) + SqrtSum::from_rational(&s * &d[1])).mul_rational(&inv),
        ));
    }
    None
}

/// The same point set: equal circles, or lines with proportional (n, k).
/// The same line or circle, exactly.
pub(crate) fn same_curve(a: &Curve, b: &Curve) -> bool {
    match (a, b) {
        (Curve::Circle(x), Curve::Circle(y)) => x.center == y.center && x.radius == y.radius,
        (Curve::Line(x), Curve::Line(y)) => {
            let cross = &x.n[0] * &y.n[1] - &x.n[1] * &y.n[0];
            let dot = &x.n[0] * &y.n[0] + &x.n[1] * &y.n[1];
            let n2 = &x.n[0] * &x.n[0] + &x.n[1] * &x.n[1];
            cross == zero() && dot != zero() && y.k == x.k.mul_rational(&(dot / n2))
        }
        _ => false,
    }
}

impl Atom {
    fn on_boundary_via(&self, ci: usize, q: &RootPoint) -> bool {
        self.contains(q)
            && match self.owners[ci] {
                None => true,
                Some(k) => self.constraints[k].side(q) == Sign::Zero,
            }
    }

    /// ∂A as pieces in counter-clockwise order, each starting where the previous one ends;
    /// `None` if a test point could not be placed (a gap too small for doubles to locate).
    /// Walked once per atom.
    pub(super) fn boundary(&self) -> Option<Vec<BPiece>> {
        self.walked.get_or_init(|| self.walk_boundary()).clone()
    }

    fn walk_boundary(&self) -> Option<Vec<BPiece>> {
        let mut breaks: Vec<RootPoint> = Vec::new();
        for q in &self.corners {
            let on = (0..self.curves.len())
                .any(|ci| on_curve(&self.curves[ci], q) && self.on_boundary_via(ci, q));
            if on && !breaks.iter().any(|b| b.same_point(q)) {
                breaks.push(q.clone());
            }
        }
        let mut pieces = Vec::new();
        for (ci, curve) in self.curves.iter().enumerate() {
            // One curve can support several constraints' or funnels' level sets (a vertex
            // site reached through two edges of τ): walk it once.
            if self.curves[..ci].iter().any(|c| same_curve(c, curve)) {
                continue;
            }
            let mut on: Vec<RootPoint> = breaks
                .iter()
                .filter(|q| on_curve(curve, q))
                .cloned()
                .collect();
            match curve {
                Curve::Line(l) => {
                    if on.len() < 2 {
                        continue;
                    }
                    let sign = if inside_sign(self.owners[ci]) == Sign::Positive {
                        1
                    } else {
                        -1
                    };
                    let d = [
                        &l.n[1] * Rational::from_integer(sign.into()),
                        -&l.n[0] * Rational::from_integer(sign.into()),
                    ];
                    on.sort_by(|a, b| {
                        a.linear(&zero(), &d[0], &d[1])
                            .cmp_exact(&b.linear(&zero(), &d[0], &d[1]))
                    });
                    for w in on.windows(2) {
                        let m = point_on_line(l, &d, &w[0], &w[1])?;
                        if self.on_boundary_via(ci, &m) {
                            pieces.push(BPiece {
                                curve: ci,
                                from: w[0].clone(),
                                to: w[1].clone(),
                                full: false,
                            });
                        }
                    }
                }
                Curve::Circle(c) => {
                    if on.is_empty() {
                        let m = point_on_arc(
                            c,
                            &RootPoint::from_rational(&c.center),
                            &RootPoint::from_rational(&c.center),
                            true,
                        )?;
                        if self.on_boundary_via(ci, &m) {
                            pieces.push(BPiece {
                                curve: ci,
                                from: m.clone(),
                                to: m,
                                full: true,
                            });
                        }
                        continue;
                    }
                    on.sort_by(|a, b| angle_cmp(&c.center, a, b));
                    for k in 0..on.len() {
                        let (a, b) = (&on[k], &on[(k + 1) % on.len()]);
                        let m = point_on_arc(c, a, b, false)?;
                        if self.on_boundary_via(ci, &m) {
                            pieces.push(BPiece {
                                curve: ci,
                                from: a.clone(),
                                to: b.clone(),
                                full: false,
                            });
                        }
                    }
                }
            }
        }
        // Chain them: each piece starts where the previous one ends.
        if pieces.iter().any(|p| p.full) {
            return Some(pieces.into_iter().filter(|p| p.full).take(1).collect());
        }
        let mut chain = Vec::new();
        let mut left = pieces;
        let Some(first) = left.pop() else {
            return Some(chain);
        };
        chain.push(first);
        while !left.is_empty() {
            let end = chain.last()?.to.clone();
            let i = left.iter().position(|p| p.from.same_point(&end))?;
            chain.push(left.swap_remove(i));
        }
        if !chain.first()?.from.same_point(&chain.last()?.to) {
            return None;
        }
        Some(self.merge_collinear(chain))
    }

    /// Consecutive pieces along one line are one piece: a break of ∂A where the boundary
    /// runs straight on (a corner of A elsewhere on that line) splits nothing. Two atoms
    /// with one offset line then give the same segment, not two differently split ones
    /// whose meets with a third curve are equal points in different forms (zeros the tower
    /// would have to prove).
    fn merge_collinear(&self, chain: Vec<BPiece>) -> Vec<BPiece> {
        let line = |p: &BPiece| matches!(self.curves[p.curve], Curve::Line(_));
        let mut out: Vec<BPiece> = Vec::with_capacity(chain.len());
        for p in chain {
            match out.last_mut() {
                Some(last) if last.curve == p.curve && line(&p) => last.to = p.to,
                _ => out.push(p),
            }
        }
        // The cycle's seam: the last piece may continue the first.
        if out.len() > 2 && out[0].curve == out[out.len() - 1].curve && line(&out[0]) {
            if let Some(last) = out.pop() {
                out[0].from = last.from;
            }
        }
        out
    }
}

/// The sign s of a line piece's outward normal s·n/|n|: n points out of A unless the line
/// is one of t's edges (no owner), whose normals point in.
fn outward_sign(owner: Option<usize>) -> i64 {
    if inside_sign(owner) == Sign::Positive {
        -1
    } else {
        1
    }
}

/// The outward unit normal of the piece's curve at the point q of it; `None` for a curve
/// without one (a line with n = 0, a circle of radius 0), never a zero "normal".
fn outward(atom: &Atom, ci: usize, q: &RealPoint) -> Option<[Real; 2]> {
    Some(match &atom.curves[ci] {
        Curve::Line(l) => {
            let n2 = NonNegative::square_sum(&l.n[0], &l.n[1]).positive()?;
            let inv = Real::from_sqrt_sum(&n2.recip().sqrt());
            let s = Real::from_integer(outward_sign(atom.owners[ci]));
            [
                real(&l.n[0]).mul(&inv).mul(&s),
                real(&l.n[1]).mul(&inv).mul(&s),
            ]
        }
        Curve::Circle(c) => {
            let rho = Real::from_sqrt_sum(&c.radius);
            let v = q.minus(&RealPoint::from_rationals(
                c.center[0].clone(),
                c.center[1].clone(),
            ));
            [v[0].div(&rho).ok()?, v[1].div(&rho).ok()?]
        }
    })
}

/// Why a constructed point lies where it does: lets "is it exactly on this line?" be decided
/// on a low rung when the answer is structurally yes (an offset of a corner of A on an edge
/// of t along that edge, or a point made by cutting at that line), instead of by a `Real`
/// zero test (a separation bound).
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // one per endpoint, short-lived
pub(super) enum Prov {
    /// `base + c·ν` with ν parallel to `dir`.
    Offset {
        base: RootPoint,
        dir: Dir,
    },
    /// Made by the cut at half-plane number k of the current clip.
    Cut(usize),
    None,
}

#[derive(Clone, Debug)]
pub(super) enum Dir {
    /// A rational vector.
    Vector(QPoint),
    /// `base − centre`, a radial normal.
    Radial(QPoint),
}

#[derive(Clone, Debug)]
pub(super) struct Pt {
    p: RealPoint,
    prov: Prov,
}

#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived, matched at once
pub(super) enum OPiece {
    Segment(Pt, Pt),
    Arc {
        circle: RealCircle,
        /// The centre as a `RootPoint` (a corner of A, or a rational centre).
        centre: RootPoint,
        start: Pt,
        end: Pt,
        full: bool,
    },
}

impl OPiece {
    /// A certified double box holding the piece (a full circle: its whole box).
    fn box_f64(&self) -> Option<[(f64, f64); 2]> {
        match self {
            OPiece::Segment(a, b) => RealLevelPiece::Segment(a.p.clone(), b.p.clone()).bbox_f64(),
            OPiece::Arc {
                circle, start, end, ..
            } => arc_box_f64(circle, &start.p, &end.p),
        }
    }

    /// Is the piece certainly outside the box `t` (so it has no point in a triangle inside
    /// `t`, and clipping it there gives nothing)?
    fn apart_from_f64(&self, t: &[(f64, f64); 2]) -> bool {
        self.box_f64()
            .is_some_and(|b| (0..2).any(|k| b[k].1 < t[k].0 || b[k].0 > t[k].1))
    }
}

impl Atom {
    fn dir_of(&self, ci: usize) -> Dir {
        match &self.curves[ci] {
            Curve::Line(l) => Dir::Vector(l.n.clone()),
            Curve::Circle(c) => Dir::Radial(c.center.clone()),
        }
    }

    /// The closed curve `∂(A ⊕ disc(c))` (c > 0), counter-clockwise, with the provenance of
    /// every endpoint; `None` when ∂A could not be walked.
    fn offset_with_provenance(&self, c: &SqrtSum) -> Option<Vec<OPiece>> {
        let cr = Real::from_sqrt_sum(c);
        let pieces = self.boundary()?;
        let mut out = Vec::new();
        let shifted = |ci: usize, q: &RootPoint| -> Option<Pt> {
            let p = RealPoint::from(q);
            let n = outward(self, ci, &p)?;
            Some(Pt {
                p: p.offset(&cr, &n),
                prov: Prov::Offset {
                    base: q.clone(),
                    dir: self.dir_of(ci),
                },
            })
        };
        // One point per junction, shared by the pieces that meet there: the offset of a
        // corner is built once, so later stages see one `Real` (the same node), never two
        // equal expressions whose equality would be a zero test at a separation bound.
        let starts: Vec<Pt> = pieces
            .iter()
            .map(|p| shifted(p.curve, &p.from))
            .collect::<Option<_>>()?;
        for (k, p) in pieces.iter().enumerate() {
            let next_k = (k + 1) % pieces.len();
            let next = &pieces[next_k];
            // Tangent at a junction of one constraint's level curve: both offsets of the
            // junction are the same point, the next piece's start.
            let same = !p.full
                && self.owners[p.curve].is_some()
                && self.owners[p.curve] == self.owners[next.curve];
            let a = starts[k].clone();
            let b = if same {
                starts[next_k].clone()
            } else {
                shifted(p.curve, &p.to)?
            };
            match &self.curves[p.curve] {
                Curve::Line(_) => out.push(OPiece::Segment(a, b.clone())),
                Curve::Circle(circle) => {
                    let centre = RealPoint::from_rationals(
                        circle.center[0].clone(),
                        circle.center[1].clone(),
                    );
                    let r = Real::from_sqrt_sum(&(&circle.radius + c));
                    out.push(OPiece::Arc {
                        circle: RealCircle::new(centre, r).ok()?,
                        centre: RootPoint::from_rational(&circle.center),
                        start: a,
                        end: b.clone(),
                        full: p.full,
                    });
                }
            }
            if p.full {
                break;
            }
            // The corner arc at p's end, towards the next piece; none at a junction of one
            // constraint's level curve (tangent there).
            if same {
                continue;
            }
            let v = RealPoint::from(&p.to);
            let (ni, no) = (outward(self, p.curve, &v)?, outward(self, next.curve, &v)?);
            let turn = ni[0].mul(&no[1]).sub(&ni[1].mul(&no[0])).sign();
            if turn == Sign::Positive {
                out.push(OPiece::Arc {
                    circle: RealCircle::new(v, cr.clone()).ok()?,
                    centre: p.to.clone(),
                    start: b,
                    // p.to is next.from: the next piece's start.
                    end: starts[next_k].clone(),
                    full: false,
                });
            }
        }
        Some(out)
    }

    /// The supporting lines `n·p = level` (n rational, level ∈ K1) of the segments of
    /// `∂(A ⊕ disc(c))`, exactly, once each: a straight piece of ∂A on `n·p = k` with outward
    /// unit normal s·n/|n| (s = ±1) moves to `n·p = k + s·c·|n|`. `None` when ∂A could not be
    /// walked.
    pub fn offset_lines(&self, c: &SqrtSum) -> Option<Vec<(QPoint, SqrtSum)>> {
        let mut out: Vec<(QPoint, SqrtSum)> = Vec::new();
        for p in self.boundary()? {
            let Curve::Line(l) = &self.curves[p.curve] else {
                continue;
            };
            let n2 = &l.n[0] * &l.n[0] + &l.n[1] * &l.n[1];
            let norm = SqrtSum::sqrt(&n2).ok()?;
            let s = Rational::from_integer(outward_sign(self.owners[p.curve]).into());
            let level = &l.k + &(c * &norm).mul_rational(&s);
            if !out.iter().any(|(n, k)| *n == l.n && *k == level) {
                out.push((l.n.clone(), level));
            }
        }
        Some(out)
    }

    /// The closed curve `∂(A ⊕ disc(c))` (c > 0), counter-clockwise; `None` when ∂A could not
    /// be walked.
    pub fn offset(&self, c: &SqrtSum) -> Option<Vec<RealLevelPiece>> {
        Some(
            self.offset_with_provenance(c)?
                .into_iter()
                .map(|p| match p {
                    OPiece::Segment(a, b) => RealLevelPiece::Segment(a.p, b.p),
                    OPiece::Arc {
                        circle, start, end, ..
                    } => RealLevelPiece::Arc {
                        circle,
                        start: start.p,
                        end: end.p,
                    },
                })
                .collect(),
        )
    }
}

/// A half-plane: the points on side `keep` of the directed line (or on it); `rational` when
/// the line is through two rational points.
struct Half {
    line: RealLine,
    keep: Sign,
    rational: Option<(QPoint, QPoint)>,
    /// A funnel ray's line: rational origin, `RootPoint` direction.
    ray: Option<(QPoint, RootPoint)>,
    /// On a funnel ray's line (the ray's own half-plane, or an edge of τ along it): the
    /// level set's one crossing of the ray beyond its origin o, namely
    /// o + (c − δ_A(o))·dir/|dir| when c > δ_A(o), with o and dir. Built once per ray and
    /// shared.
    canon: Option<(RealPoint, QPoint, RootPoint)>,
}

/// Are two half-planes' lines the same line, structurally (both rational, or a rational one
/// and a ray: decided on the `OneRoot` rung)? `false` when not decided that way.
fn same_line(x: &Half, y: &Half) -> bool {
    let rational_ray = |(a, b): &(QPoint, QPoint), (o, r): &(QPoint, RootPoint)| {
        let d = [&b[0] - &a[0], &b[1] - &a[1]];
        crate::exact::predicates::orient2d_rational(a, b, o) == Sign::Zero
            && r.linear(&zero(), &-d[1].clone(), &d[0]).sign() == Sign::Zero
    };
    match (&x.rational, &y.rational, &x.ray, &y.ray) {
        (Some((a, b)), Some((c, d)), _, _) => {
            use crate::exact::predicates::orient2d_rational as o;
            o(a, b, c) == Sign::Zero && o(a, b, d) == Sign::Zero
        }
        (Some(l), None, _, Some(r)) | (None, Some(l), Some(r), _) => rational_ray(l, r),
        _ => false,
    }
}

impl Half {
    /// A cut of a level piece on this line, as the ray's shared crossing when it is that
    /// point. Both sites beside a funnel ray give δ_A(o + t·û) = δ_A(o) + t for t >= 0 (the
    /// ray continues their shortest paths through o), so a cut beyond o on either site's
    /// level set is the crossing: equal in value (proved here exactly, never assumed), and
    /// now the same node, which later stages recognise for free.
    fn canonical(&self, x: RealPoint) -> RealPoint {
        let Some((q, o, dir)) = &self.canon else {
            return x;
        };
        // Certified enclosures apart on an axis: different points, so no snap. Otherwise
        // the exact test below decides (equal points always get here: their enclosures
        // overlap).
        if x.certainly_apart_f64(q) {
            return x;
        }
        let d = RealPoint::from(dir);
        let w = x.minus(&RealPoint::from_rationals(o[0].clone(), o[1].clone()));
        let forward = w[0].mul(&d.x).add(&w[1].mul(&d.y)).sign() == Sign::Positive;
        if forward && x.same_point(q) {
            q.clone()
        } else {
            x
        }
    }

    /// The side of every point of the circle, when the certified enclosures (cached on the
    /// nodes, no refinement) decide it: the value at c + r·e, |e| = 1, is
    /// ±(cross(d, c − p) + r·cross(d, e)) with |cross(d, e)| <= |d|, so its sign is the sign of
    /// ±cross(d, c − p) wherever |cross(d, c − p)| > r·|d|. `None` when unsure.
    fn circle_side_f64(&self, circle: &RealCircle) -> Option<Sign> {
        let e = |r: &Real| r.enclose_cached_f64();
        let c = circle.center();
        self.side_within_f64((e(&c.x), e(&c.y)), e(circle.radius()))
    }

    /// The side of every point of the ccw arc from a to b, when the certified cached
    /// enclosures decide it and the arc spans at most π (`half`, or cross(a − c, b − c)
    /// certainly > 0). Such an arc lies in the disc with diameter ab: each of its points sees
    /// ab at an inscribed angle π − φ/2 >= π/2. So the value there differs from the value at
    /// M = (a + b)/2 by at most |ab|/2 · |d|. `None` when unsure.
    fn arc_side_f64(
        &self,
        circle: &RealCircle,
        a: &RealPoint,
        b: &RealPoint,
        half: bool,
    ) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let e = |r: &Real| r.enclose_cached_f64();
        let (ax, ay, bx, by) = (e(&a.x), e(&a.y), e(&b.x), e(&b.y));
        if !half {
            let c = circle.center();
            let (cx, cy) = (e(&c.x), e(&c.y));
            let turn = iv::sub(
                iv::mul(iv::sub(ax, cx), iv::sub(by, cy)),
                iv::mul(iv::sub(ay, cy), iv::sub(bx, cx)),
            );
            if turn.0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
        }
        let mid = |u, w| iv::mul(iv::add(u, w), (0.5, 0.5));
        let (mx, my) = (mid(ax, bx), mid(ay, by));
        let (hx, hy) = (iv::sub(bx, ax), iv::sub(by, ay));
        let half_chord = iv::mul(
            iv::sqrt(iv::add(iv::mul(hx, hx), iv::mul(hy, hy))),
            (0.5, 0.5),
        );
        self.side_within_f64((mx, my), half_chord)
    }

    /// The side of every point of the box `b` when the certified enclosures decide it: the
    /// box lies within half its diagonal of its centre.
    fn box_side_f64(&self, b: &[(f64, f64); 2]) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let mid = |(l, h): (f64, f64)| iv::mul(iv::add((l, l), (h, h)), (0.5, 0.5));
        let half = |(l, h): (f64, f64)| iv::mul(iv::sub((h, h), (l, l)), (0.5, 0.5));
        let (hx, hy) = (half(b[0]), half(b[1]));
        let reach = iv::sqrt(iv::add(iv::mul(hx, hx), iv::mul(hy, hy)));
        self.side_within_f64((mid(b[0]), mid(b[1])), reach)
    }

    /// The side of every point within distance `reach` of the enclosed point m, when the
    /// certified enclosures decide it: |v(x) − v(m)| <= |x − m|·|d|.
    fn side_within_f64(&self, m: ((f64, f64), (f64, f64)), reach: (f64, f64)) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let e = |r: &Real| r.enclose_cached_f64();
        let d = self.line.direction();
        let (dx, dy) = (e(&d[0]), e(&d[1]));
        let p = self.line.p();
        let (wx, wy) = (iv::sub(m.0, e(&p.x)), iv::sub(m.1, e(&p.y)));
        let v = iv::sub(iv::mul(dx, wy), iv::mul(dy, wx));
        let v = if self.keep == Sign::Negative {
            (-v.1, -v.0)
        } else {
            v
        };
        let len = iv::sqrt(iv::add(iv::mul(dx, dx), iv::mul(dy, dy)));
        let reach = iv::mul(reach, len).1;
        if !reach.is_finite() {
            return None;
        }
        if v.0 > reach {
            Some(Sign::Positive)
        } else if v.1 < -reach {
            Some(Sign::Negative)
        } else {
            None
        }
    }

    fn value(&self, x: &RealPoint) -> Real {
        let d = self.line.direction();
        let w = x.minus(self.line.p());
        let v = d[0].mul(&w[1]).sub(&d[1].mul(&w[0]));
        if self.keep == Sign::Negative {
            v.neg()
        } else {
            v
        }
    }

    /// The sign of the value at x when the certified cached enclosures decide it.
    fn value_sign_f64(&self, x: &RealPoint) -> Option<Sign> {
        let e = |r: &Real| r.enclose_cached_f64();
        self.side_within_f64((e(&x.x), e(&x.y)), (0.0, 0.0))
    }

    /// Is the point structurally on this (the k-th of `hs`) line?
    fn known_on(&self, k: usize, pt: &Pt, hs: &[Half]) -> bool {
        // Certainly off the line (value ≠ 0): not on it, whatever the provenance says
        // (a structural claim is only made for points on the line).
        if self.value_sign_f64(&pt.p).is_some() {
            return false;
        }
        // The ray's shared crossing lies on its line by construction.
        if self
            .canon
            .as_ref()
            .is_some_and(|(q, _, _)| pt.p.same_nodes(q))
        {
            return true;
        }
        match &pt.prov {
            Prov::Cut(j) => *j == k || hs.get(*j).is_some_and(|h| same_line(h, self)),
            Prov::Offset { base, dir } => {
                // This line as a rational line: itself, or a rational half-plane's line it
                // coincides with (a ray along an edge).
                let rational = self.rational.as_ref().or_else(|| {
                    hs.iter()
                        .find(|h| h.rational.is_some() && same_line(h, self))
                        .and_then(|h| h.rational.as_ref())
                });
                let Some((a, b)) = rational else {
                    return false;
                };
                let d = [&b[0] - &a[0], &b[1] - &a[1]];
                base.orient(a, b) == Sign::Zero
                    && match dir {
                        Dir::Vector(v) => &d[0] * &v[1] - &d[1] * &v[0] == zero(),
                        // cross(d, base − c) = d_x (y − c_y) − d_y (x − c_x).
                        Dir::Radial(c) => {
                            let k0 = &d[1] * &c[0] - &d[0] * &c[1];
                            base.linear(&k0, &-d[1].clone(), &d[0]).sign() == Sign::Zero
                        }
                    }
            }
            Prov::None => false,
        }
    }

    fn side(&self, k: usize, pt: &Pt, hs: &[Half]) -> Sign {
        if let Some(s) = self.value_sign_f64(&pt.p) {
            return s;
        }
        if self.known_on(k, pt, hs) {
            Sign::Zero
        } else {
            self.value(&pt.p).sign()
        }
    }
}

/// Per end of a level piece in τ, the edges of τ it is known to lie on (bit k: edge k, from
/// τ's vertex k to k + 1), read off its provenance, never tested. The partition then never
/// asks whether a deep `Real` point lies on an edge (a zero test at a separation bound).
pub type EdgeMarks = [u8; 2];

/// The edges of τ (the first three of `hs`) that pt is structurally on.
fn edge_marks(pt: &Pt, hs: &[Half]) -> u8 {
    (0..hs.len().min(3))
        .filter(|&k| hs[k].known_on(k, pt, hs))
        .fold(0, |m, k| m | (1 << k))
}

fn clip_segment(a: Pt, b: Pt, hs: &[Half]) -> Option<(RealLevelPiece, EdgeMarks)> {
    // Cuts are computed from the whole piece, whatever was cut before: one line's cut of one
    // piece is then one formula, in every triangle that clips it (`Real::same_form`).
    let (a0, b0) = (a.p.clone(), b.p.clone());
    let (mut a, mut b) = (a, b);
    for (k, h) in hs.iter().enumerate() {
        let (sa, sb) = (h.side(k, &a, hs), h.side(k, &b, hs));
        if sa != Sign::Negative && sb != Sign::Negative {
            continue;
        }
        if sa != Sign::Positive && sb != Sign::Positive {
            return None;
        }
        // One end strictly inside, the other strictly outside: the line is not parallel
        // to the piece; cut at a0 + t·(b0 − a0), t = f(a0)/(f(a0) − f(b0)).
        let (fa, fb) = (h.value(&a0), h.value(&b0));
        let t = fa.div(&fa.sub(&fb)).ok()?;
        let x = Pt {
            p: h.canonical(a0.offset(&t, &b0.minus(&a0))),
            prov: Prov::Cut(k),
        };
        if sa == Sign::Negative {
            a = x;
        } else {
            b = x;
        }
    }
    let marks = [edge_marks(&a, hs), edge_marks(&b, hs)];
    Some((RealLevelPiece::Segment(a.p, b.p), marks))
}

/// Is m strictly inside the ccw arc from a to b (a ≠ b) around c (Real points)? `half`: b is
/// known to be a's antipode (no zero test needed for that).
fn real_ccw_between(
    c: &RealPoint,
    a: &RealPoint,
    m: &RealPoint,
    b: &RealPoint,
    half: bool,
) -> bool {
    let o = |x: &RealPoint, y: &RealPoint| orient(c, x, y);
    let ab = if half { Sign::Zero } else { o(a, b) };
    match ab {
        Sign::Positive => o(a, m) == Sign::Positive && o(m, b) == Sign::Positive,
        Sign::Negative => o(b, m) == Sign::Negative || o(m, a) == Sign::Negative,
        Sign::Zero => o(a, m) == Sign::Positive,
    }
}

/// The point of the circle halfway along the ccw arc from a to b (`half`: b is a's antipode).
fn real_mid_arc(
    circle: &RealCircle,
    a: &RealPoint,
    b: &RealPoint,
    half: bool,
) -> Option<RealPoint> {
    let c = circle.center();
    let (u, v) = (a.minus(c), b.minus(c));
    let turn = if half {
        Sign::Zero
    } else {
        u[0].mul(&v[1]).sub(&u[1].mul(&v[0])).sign()
    };
    let dir = match turn {
        Sign::Positive => [u[0].add(&v[0]), u[1].add(&v[1])],
        Sign::Negative => [u[0].add(&v[0]).neg(), u[1].add(&v[1]).neg()],
        Sign::Zero => [u[1].neg(), u[0].clone()],
    };
    let len = dir[0].mul(&dir[0]).add(&dir[1].mul(&dir[1])).sqrt().ok()?;
    let k = circle.radius().div(&len).ok()?;
    Some(c.offset(&k, &dir))
}

/// The second point where the line through e (a point of the circle) meets the circle:
/// `2·foot − e`, foot the projection of the centre on the line.
fn other_crossing(line: &RealLine, circle: &RealCircle, e: &RealPoint) -> Option<RealPoint> {
    let d = line.direction();
    let w = circle.center().minus(line.p());
    let len2 = d[0].mul(&d[0]).add(&d[1].mul(&d[1]));
    let t = w[0].mul(&d[0]).add(&w[1].mul(&d[1])).div(&len2).ok()?;
    let foot = line.p().offset(&t, d);
    Some(RealPoint::new(
        foot.x.add(&foot.x).sub(&e.x),
        foot.y.add(&foot.y).sub(&e.y),
    ))
}

fn clip_arc(
    circle: RealCircle,
    centre_root: &RootPoint,
    start: Pt,
    end: Pt,
    full: bool,
    hs: &[Half],
) -> Vec<(RealLevelPiece, EdgeMarks)> {
    let (start_p, end_p) = (start.p.clone(), end.p.clone());
    let mut arcs = vec![(start, end, false)];
    if full {
        // A full circle: two half circles.
        let c = circle.center().clone();
        let r = circle.radius().clone();
        let e = Pt {
            p: c.offset(&r, &[Real::one(), Real::zero()]),
            prov: Prov::None,
        };
        let w = Pt {
            p: c.offset(&r, &[Real::from_integer(-1), Real::zero()]),
            prov: Prov::None,
        };
        arcs = vec![(e.clone(), w.clone(), true), (w, e, true)];
    }
    // Every later sub-arc lies in the whole arc's box.
    let whole = arc_box_f64(&circle, &start_p, &end_p);
    for (k, h) in hs.iter().enumerate() {
        if arcs.is_empty() {
            break;
        }
        // The whole circle (or the whole arc's box) certainly on one side of h's line:
        // nothing is cut, and each arc's midpoint has that side, so the arcs all stay or all
        // go (the exact steps below would find no meet and decide the same;
        // `proofs/double-filters.md`).
        let side = h
            .circle_side_f64(&circle)
            .or_else(|| whole.as_ref().and_then(|b| h.box_side_f64(b)));
        match side {
            Some(Sign::Positive) => continue,
            Some(_) => {
                arcs.clear();
                break;
            }
            None => {}
        }
        let mut next = Vec::new();
        // A line through the centre cuts the circle at antipodal points: known, not tested.
        // Structurally: a rational line through the centre, a ray from it, or a ray from x
        // towards its projection on A when that projection is the centre (a corner of A).
        let through_centre = h
            .rational
            .as_ref()
            .is_some_and(|(p, q)| centre_root.orient(p, q) == Sign::Zero)
            || h.ray.as_ref().is_some_and(|(o, r)| {
                let behind = RootPoint {
                    ax: SqrtSum::from_rational(o[0].clone()) - &r.ax,
                    ay: SqrtSum::from_rational(o[1].clone()) - &r.ay,
                    bx: -&r.bx,
                    by: -&r.by,
                    gamma: r.gamma.clone(),
                };
                centre_root.same_point(&RootPoint::from_rational(o))
                    || centre_root.same_point(&behind)
            });
        for (a, b, half) in arcs {
            // The arc certainly on one side of the line: uncut, it stays or goes whole (the
            // exact steps would decide the same; `proofs/double-filters.md`).
            match h.arc_side_f64(&circle, &a.p, &b.p, half) {
                Some(Sign::Positive) => {
                    next.push((a, b, half));
                    continue;
                }
                Some(_) => continue,
                None => {}
            }
            let (a_on, b_on) = (h.known_on(k, &a, hs), h.known_on(k, &b, hs));
            let mut cuts: Vec<RealPoint> = match (a_on, b_on) {
                (true, true) => Vec::new(),
                (true, false) => other_crossing(&h.line, &circle, &a.p).into_iter().collect(),
                (false, true) => other_crossing(&h.line, &circle, &b.p).into_iter().collect(),
                (false, false) => match line_circle(&h.line, &circle) {
                    RealLineCircle::TwoIntersects(x, y) => vec![x, y],
                    RealLineCircle::Tangent(x) | RealLineCircle::OneIntersect(x) => vec![x],
                    RealLineCircle::NoIntersect => vec![],
                },
            };
            if through_centre && (a_on != b_on) {
                // The other crossing is the antipode of the end on the line: strictly inside
                // the arc iff the arc spans more than π.
                let more_than_half = !half && orient(circle.center(), &a.p, &b.p) == Sign::Negative;
                if !more_than_half {
                    cuts.clear();
                }
            } else {
                // A cut whose certified box misses the arc's box is no point of the arc
                // (`proofs/double-filters.md`); the others are placed exactly.
                let arc_box = arc_box_f64(&circle, &a.p, &b.p);
                let apart = |x: &RealPoint| {
                    let xb = [x.x.enclose_cached_f64(), x.y.enclose_cached_f64()];
                    arc_box.is_some_and(|bx| (0..2).any(|k| xb[k].1 < bx[k].0 || bx[k].1 < xb[k].0))
                };
                cuts.retain(|x| {
                    !apart(x) && real_ccw_between(circle.center(), &a.p, x, &b.p, half)
                });
            }
            if cuts.len() == 2 {
                let first = if through_centre {
                    // Antipodal: the first met from a is the one within π of a.
                    orient(circle.center(), &a.p, &cuts[0]) == Sign::Positive
                } else {
                    real_ccw_between(circle.center(), &a.p, &cuts[0], &cuts[1], false)
                };
                if !first {
                    cuts.swap(0, 1);
                }
            }
            let n_cuts = cuts.len();
            let mut ends = vec![a];
            ends.extend(cuts.into_iter().map(|p| Pt {
                p: h.canonical(p),
                prov: Prov::Cut(k),
            }));
            ends.push(b);
            for (i, w) in ends.windows(2).enumerate() {
                // Halves: an uncut half stays one; between two antipodal cuts; from an end on
                // a line through the centre to the other crossing.
                let half = (half && n_cuts == 0)
                    || (through_centre && n_cuts == 2 && i == 1)
                    || (through_centre && n_cuts == 1 && ((a_on && i == 0) || (b_on && i == 1)));
                let Some(m) = real_mid_arc(&circle, &w[0].p, &w[1].p, half) else {
                    continue;
                };
                if h.value(&m).sign() == Sign::Positive {
                    next.push((w[0].clone(), w[1].clone(), half));
                }
            }
        }
        arcs = next;
    }
    arcs.into_iter()
        .map(|(start, end, _)| {
            let marks = [edge_marks(&start, hs), edge_marks(&end, hs)];
            let arc = RealLevelPiece::Arc {
                circle: circle.clone(),
                start: start.p,
                end: end.p,
            };
            (arc, marks)
        })
        .collect()
}

fn clip(piece: &OPiece, hs: &[Half]) -> Vec<(RealLevelPiece, EdgeMarks)> {
    match piece {
        OPiece::Segment(a, b) => clip_segment(a.clone(), b.clone(), hs).into_iter().collect(),
        OPiece::Arc {
            circle,
            centre,
            start,
            end,
            full,
        } => clip_arc(
            circle.clone(),
            centre,
            start.clone(),
            end.clone(),
            *full,
            hs,
        ),
    }
}

/// The half-plane left of a → b. Its line runs from the lexicographically smaller end, so the
/// two triangles beside an edge build the same line and cut pieces by the same formulas.
fn rational_half(a: &QPoint, b: &QPoint) -> Option<Half> {
    let (keep, a, b) = if a <= b {
        (Sign::Positive, a, b)
    } else {
        (Sign::Negative, b, a)
    };
    Some(Half {
        line: RealLine::new(
            RealPoint::from_rationals(a[0].clone(), a[1].clone()),
            RealPoint::from_rationals(b[0].clone(), b[1].clone()),
        )
        .ok()?,
        keep,
        rational: Some((a.clone(), b.clone())),
        ray: None,
        canon: None,
    })
}

/// The level set {δ_A = c}'s crossing of funnel ray k beyond its origin o (a vertex, the
/// apex of one of the two sites beside the ray, with weight g = δ_A(o)): o + (c − g)·û,
/// when c − g > 0 (else `None`).
/// When the other site is A itself and the crossing is the offset of a point of ∂A already
/// built (q + c·ν with q = proj_A(o)), that very point.
fn ray_crossing(
    arena: &[super::atom::ANode],
    f: &super::atom::AFunnel,
    k: usize,
    c: &SqrtSum,
    offset: &[OPiece],
) -> Option<RealPoint> {
    let r = f.rays.get(k)?;
    let (a, b) = (*f.sites.get(k)?, *f.sites.get(k + 1)?);
    // The ray continues the shortest paths of both sites only when one is o's site and the
    // other its parent: then it runs from the parent through o (propagation's `dir`).
    let (g, parent) = [(a, b), (b, a)].into_iter().find_map(|(child, parent)| {
        let node = arena.get(child as usize)?;
        match &node.kind {
            super::atom::ASite::Point { c: c0, g }
                if *c0 == r.origin && node.parent == Some(parent) =>
            {
                Some((g.clone(), parent))
            }
            _ => None,
        }
    })?;
    let t = Real::from_sqrt_sum(c).sub(&g);
    if t.sign() != Sign::Positive {
        return None;
    }
    if matches!(
        arena.get(parent as usize).map(|n| &n.kind),
        Some(super::atom::ASite::Atom)
    ) {
        if let Some(p) = offset_on_ray(offset, &r.origin, &r.dir) {
            return Some(p);
        }
    }
    let d = RealPoint::from(&r.dir);
    let norm = d.x.mul(&d.x).add(&d.y.mul(&d.y)).sqrt().ok()?;
    let s = t.div(&norm).ok()?;
    let o = RealPoint::from_rationals(r.origin[0].clone(), r.origin[1].clone());
    Some(o.offset(&s, &[d.x, d.y]))
}

/// The offset point q + c·ν (built by `offset_with_provenance`) whose base q is proj_A(o)
/// and whose ν points along the ray: for o outside A, o − q along q's outward normal ν (then
/// o − q ∈ N_A(q) says q = proj_A(o)); for o on ∂A (the ray is then an outward normal
/// there), q = o and ν along the ray's direction.
fn offset_on_ray(offset: &[OPiece], o: &QPoint, ray_dir: &RootPoint) -> Option<RealPoint> {
    let ro = RealPoint::from_rationals(o[0].clone(), o[1].clone());
    let pts = offset.iter().flat_map(|p| match p {
        OPiece::Segment(a, b) => [a, b],
        OPiece::Arc { start, end, .. } => [start, end],
    });
    for pt in pts {
        let Prov::Offset { base, dir } = &pt.prov else {
            continue;
        };
        let q = RealPoint::from(base);
        let u = pt.p.minus(&q);
        if base.same_point(&RootPoint::from_rational(o)) {
            // ν ∥ the ray's direction, exactly on the `OneRoot` rung, and the same way.
            let parallel = match dir {
                // cross(v, dir) = v_x dir_y − v_y dir_x.
                Dir::Vector(v) => ray_dir.linear(&zero(), &-v[1].clone(), &v[0]),
                // ν ∥ o − c0.
                Dir::Radial(c0) => ray_dir.linear(&zero(), &(&c0[1] - &o[1]), &(&o[0] - &c0[0])),
            }
            .sign()
                == Sign::Zero;
            let d = RealPoint::from(ray_dir);
            if parallel && u[0].mul(&d.x).add(&u[1].mul(&d.y)).sign() == Sign::Positive {
                return Some(pt.p.clone());
            }
            continue;
        }
        // o on q's normal line, exactly on the `OneRoot` rung.
        let on_normal = match dir {
            // cross(v, o − q) = (v_x o_y − v_y o_x) + v_y q_x − v_x q_y.
            Dir::Vector(v) => {
                let k0 = &v[0] * &o[1] - &v[1] * &o[0];
                base.linear(&k0, &v[1], &-v[0].clone()).sign() == Sign::Zero
            }
            Dir::Radial(c0) => base.orient(c0, o) == Sign::Zero,
        };
        if !on_normal {
            continue;
        }
        // On the outward side: (p − q)·(o − q) > 0, never zero (c > 0, o ∉ A).
        let w = ro.minus(&q);
        if u[0].mul(&w[0]).add(&u[1].mul(&w[1])).sign() == Sign::Positive {
            return Some(pt.p.clone());
        }
    }
    None
}

impl AtomField {
    /// `∂(A ⊕ disc(c))` with provenance, built once for the last c asked (a guard asks for
    /// its d_M in every triangle); `None` when ∂A could not be walked.
    fn offset_pieces(&self, c: &SqrtSum) -> Option<std::borrow::Cow<'_, [OPiece]>> {
        use std::borrow::Cow;
        if let Some((key, o)) = self.offsets.get() {
            if key == c {
                return o.as_deref().map(Cow::Borrowed);
            }
        }
        let o = self.atom.offset_with_provenance(c);
        if self.offsets.set((c.clone(), o.clone())).is_ok() {
            if let Some((_, o)) = self.offsets.get() {
                return o.as_deref().map(Cow::Borrowed);
            }
        }
        o.map(Cow::Owned)
    }

    /// The level set `{δ_A = c}` inside triangle τ (c > 0), exactly, as `Real` pieces; `None`
    /// when ∂A could not be walked (reported, never guessed).
    pub fn level_set(&self, tau: usize, c: &SqrtSum) -> Option<Vec<RealLevelPiece>> {
        Some(
            self.level_set_marked(tau, c)?
                .into_iter()
                .map(|(p, _)| p)
                .collect(),
        )
    }

    /// [`AtomField::level_set`] with, per piece, the edges of τ its ends are known to lie on.
    pub fn level_set_marked(
        &self,
        tau: usize,
        c: &SqrtSum,
    ) -> Option<Vec<(RealLevelPiece, EdgeMarks)>> {
        if c.sign() != Sign::Positive {
            return Some(Vec::new());
        }
        let tv = self.triangles.get(tau)?;
        let pts: Vec<QPoint> = tv
            .iter()
            .map(|&v| self.points[v as usize].clone())
            .collect();
        let mut tri_half = Vec::new();
        for k in 0..3 {
            tri_half.push(rational_half(&pts[k], &pts[(k + 1) % 3])?);
        }
        // τ's certified box: a piece certainly outside it is not clipped at all (the exact
        // clip would return nothing; most of ∂(A ⊕ disc(c)) is far from any one τ).
        let tbox = [0, 1].map(|k| {
            pts.iter()
                .map(|p| crate::exact::rational::enclose_f64(&p[k]))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (a, b)| {
                    (l.min(a), h.max(b))
                })
        });
        let near = |p: &&OPiece| !p.apart_from_f64(&tbox);
        if tau == self.atom.triangle || self.metric == super::Metric::Euclidean {
            let o = self.offset_pieces(c)?;
            return Some(
                o.iter()
                    .filter(near)
                    .flat_map(|p| clip(p, &tri_half))
                    .collect(),
            );
        }
        let mut out = Vec::new();
        for seg in &self.segments {
            let Some(f) = seg.entry.get(tau).and_then(|e| e.as_ref()) else {
                continue;
            };
            // Built once (per c, for every triangle): the points it shares stay single nodes.
            let offset = self.offset_pieces(c);
            // Invariant: the offset only lends `ray_crossing` its points (shared nodes); without
            // it (∂A not walked) the crossing is computed directly, the same value, and the
            // atom site below refuses on its own.
            let built = offset.as_deref().unwrap_or(&[]);
            let canon: Vec<Option<RealPoint>> = (0..f.rays.len())
                .map(|k| ray_crossing(&seg.arena, f, k, c, built))
                .collect();
            for (i, &site) in f.sites.iter().enumerate() {
                // τ's edges first: offsets of corners on them are recognised structurally.
                let mut hs: Vec<Half> = tri_half
                    .iter()
                    .map(|h| Half {
                        line: h.line.clone(),
                        keep: h.keep,
                        rational: h.rational.clone(),
                        ray: None,
                        canon: None,
                    })
                    .collect();
                for (k, keep) in [
                    (i.checked_sub(1), Sign::Negative),
                    (Some(i), Sign::Positive),
                ] {
                    let Some(r) = k.and_then(|k| f.rays.get(k)) else {
                        continue;
                    };
                    let o = RealPoint::from_rationals(r.origin[0].clone(), r.origin[1].clone());
                    let d = RealPoint::from(&r.dir);
                    let tip = RealPoint::new(o.x.add(&d.x), o.y.add(&d.y));
                    // A ray with a rational direction (e's normal at an end of e in A, or
                    // from a point site) is a rational line: its structural coincidences
                    // (offsets of A's pieces along e's normal) are then recognised.
                    let rational_dir = (r.dir.bx.is_zero() && r.dir.by.is_zero())
                        .then(|| Some([r.dir.ax.as_rational()?, r.dir.ay.as_rational()?]))
                        .flatten()
                        .map(|d| {
                            let tip = [&r.origin[0] + &d[0], &r.origin[1] + &d[1]];
                            (r.origin.clone(), tip)
                        });
                    hs.push(Half {
                        line: RealLine::new(o, tip).ok()?,
                        keep,
                        rational: rational_dir,
                        ray: Some((r.origin.clone(), r.dir.clone())),
                        canon: k
                            .and_then(|k| canon.get(k).cloned().flatten())
                            .map(|q| (q, r.origin.clone(), r.dir.clone())),
                    });
                }
                // An edge of τ along a ray cuts where the ray does: the same shared point.
                for e in 0..3 {
                    let along = (3..hs.len()).find(|&j| same_line(&hs[e], &hs[j]));
                    if let Some(j) = along {
                        hs[e].canon = hs[j].canon.clone();
                    }
                }
                match &seg.arena[site as usize].kind {
                    super::atom::ASite::Atom => {
                        // ∂A could not be walked: reported, never guessed.
                        let Some(o) = &offset else {
                            return None;
                        };
                        for p in o.iter().filter(near) {
                            out.extend(clip(p, &hs));
                        }
                    }
                    super::atom::ASite::Point { c: c0, g } => {
                        let r = Real::from_sqrt_sum(c).sub(g);
                        if r.sign() != Sign::Positive {
                            continue;
                        }
                        let centre = RealPoint::from_rationals(c0[0].clone(), c0[1].clone());
                        let start = Pt {
                            p: centre.offset(&r, &[Real::one(), Real::zero()]),
                            prov: Prov::None,
                        };
                        if let Ok(circle) = RealCircle::new(centre, r) {
                            let c0 = RootPoint::from_rational(c0);
                            out.extend(clip_arc(circle, &c0, start.clone(), start, true, &hs));
                        }
                    }
                }
            }
        }
        Some(out)
    }
}

/// `steps + 1` points along a piece in doubles (drawing, and tests' sample positions).
pub fn polyline_f64(p: &RealLevelPiece, steps: usize) -> Vec<[f64; 2]> {
    match p {
        RealLevelPiece::Segment(a, b) => {
            let (a, b) = (a.to_f64_approx(), b.to_f64_approx());
            let steps = steps.max(1);
            (0..=steps)
                .map(|i| {
                    let t = i as f64 / steps as f64;
                    [a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)]
                })
                .collect()
        }
        RealLevelPiece::Arc { circle, start, end } => {
            let f = |p: &RealPoint| {
                let (x, y) = p.to_f64_approx();
                [x, y]
            };
            super::level::ccw_arc_points_f64(
                f(circle.center()),
                circle.radius().to_f64_approx(),
                f(start),
                f(end),
                start.same_point(end),
                steps,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gen::Rng;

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
}

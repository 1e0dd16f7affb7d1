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

use super::atom::{Atom, AtomField, Curve};
use crate::exact::{NonNegative, Rational, Real, Sign, SqrtSum};
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::real_curve::{RealCircle, RealLine, RealPoint};

mod boundary;
mod clipping;

use boundary::inside_sign;
use clipping::{clip, clip_arc, rational_half, same_line, Half};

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

/// Per end of a level piece in τ, the edges of τ it is known to lie on (bit k: edge k, from
/// τ's vertex k to k + 1), read off its provenance, never tested. The partition then never
/// asks whether a deep `Real` point lies on an edge (a zero test at a separation bound).
pub type EdgeMarks = [u8; 2];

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
mod tests;

//! `dist(A_ρ, A_α)` between two type-2 atoms: the atom-to-atom part of a two-sided type-2
//! guard's check (`proofs/atoms.md` §6.2).
//!
//! δ_α = dist(·, A_α) is convex and C¹ off A_α on A_ρ's triangle, so when the atoms are apart
//! its minimum over A_ρ lies on ∂A_ρ: at a break point, or inside a piece where the piece is
//! tangent to a level curve of δ_α. Those level curves are circles about a vertex site c, or
//! (where A_α is seen straight) offsets of A_α's features: lines parallel to a straight piece,
//! circles concentric with a circular piece, circles about a corner. Every tangency is then a
//! `RootPoint` on ∂A_ρ (a foot on a line piece, a point of a circular piece on a line through
//! its centre) except one: a circular piece of A_ρ nearest to a corner e of A_α, where the
//! pair is found from the other side, as e itself (a break point of ∂A_α) with δ_ρ(e). The
//! minimum of δ_α over the first set and of δ_ρ over A_α's break points is the distance.
//! Sharing a point is caught the same way: atoms of different triangles can only meet on a
//! common edge, where an end of one interval lies in the other; atoms of one triangle also get
//! their boundaries' crossings.

use super::atom::{
    dist2_root, line_value, meet, sqrt_real, ARay, ASite, Atom, AtomField, Curve, K1Line,
};
use super::atom_dist::AtomSetDistance;
use super::atom_level::BPiece;
use super::Metric;
use crate::exact::{NonNegative, OneRoot, Rational, Real, Sign, SqrtSum};
use crate::geom::arc;
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::real_curve::RealPoint;
use std::cmp::Ordering;

fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

/// ∂A walked once (build it with [`Outline::of`] and reuse it over many pairs).
pub(crate) struct Outline<'a> {
    atom: &'a Atom,
    pieces: Vec<BPiece>,
}

/// What an evaluation's value is a monotone function of, when that can be compared without
/// `Real`: candidates held by one feature are ordered by a `OneRoot` (ties are common, as when
/// two sides are parallel, and would otherwise cost a separation bound).
#[derive(Clone, Debug, PartialEq, Eq)]
enum Tag {
    Site(usize, u32),
    Line(usize),
    Circle(usize),
    Corner(usize),
}

/// Where the nearest point of the source is.
#[derive(Clone, Debug)]
enum End {
    At(RealPoint),
    /// Where the shortest path through this site (segment, site) of the field meets A.
    Via(usize, u32),
}

#[derive(Clone, Debug)]
struct Eval {
    value: Real,
    /// (which field, feature, key, key decreasing in the value).
    key: Option<(u8, Tag, OneRoot, bool)>,
    end: End,
}

fn less(a: &Eval, b: &Eval) -> bool {
    match (&a.key, &b.key) {
        (Some((fa, ta, ka, ra)), Some((fb, tb, kb, _))) if fa == fb && ta == tb => {
            let o = ka.cmp_exact(kb);
            if *ra {
                o == Ordering::Greater
            } else {
                o == Ordering::Less
            }
        }
        _ => a.value < b.value,
    }
}

fn keep(best: &mut Option<Eval>, e: Eval) {
    if best.as_ref().is_none_or(|b| less(&e, b)) {
        *best = Some(e);
    }
}

/// The irrational part of p, zero when p has none.
fn root_part(p: &RootPoint) -> [SqrtSum; 2] {
    if p.gamma.is_zero() {
        [SqrtSum::zero(), SqrtSum::zero()]
    } else {
        [p.bx.clone(), p.by.clone()]
    }
}

fn rational_root(p: &RootPoint) -> bool {
    p.gamma.is_zero() || (p.bx.is_zero() && p.by.is_zero())
}

/// q − e as a `RootPoint` when the two share their radicand (or one has none).
fn difference(q: &RootPoint, e: &RootPoint) -> Option<RootPoint> {
    let gamma = if rational_root(e) {
        q.gamma.clone()
    } else if rational_root(q) || q.gamma == e.gamma {
        e.gamma.clone()
    } else {
        return None;
    };
    let (qb, eb) = (root_part(q), root_part(e));
    Some(RootPoint {
        ax: &q.ax - &e.ax,
        ay: &q.ay - &e.ay,
        bx: &qb[0] - &eb[0],
        by: &qb[1] - &eb[1],
        gamma,
    })
}

/// The foot of q on the line n·x = k: q − ((n·q − k)/|n|²) n, on q's radicand.
fn foot(l: &K1Line, q: &RootPoint) -> Option<RootPoint> {
    let n2 = &l.n[0] * &l.n[0] + &l.n[1] * &l.n[1];
    if n2 == Rational::from_integer(0.into()) {
        return None;
    }
    let inv = n2.recip();
    let la = (q.ax.mul_rational(&l.n[0]) + q.ay.mul_rational(&l.n[1]) - &l.k).mul_rational(&inv);
    let lb = (q.bx.mul_rational(&l.n[0]) + q.by.mul_rational(&l.n[1])).mul_rational(&inv);
    Some(RootPoint {
        ax: &q.ax - &la.mul_rational(&l.n[0]),
        ay: &q.ay - &la.mul_rational(&l.n[1]),
        bx: &q.bx - &lb.mul_rational(&l.n[0]),
        by: &q.by - &lb.mul_rational(&l.n[1]),
        gamma: q.gamma.clone(),
    })
}

impl<'a> Outline<'a> {
    /// `None` when ∂A could not be walked or has no piece (an A without area has no
    /// outline to measure from: its distances would all be the fallback of
    /// [`Outline::euclid`]).
    pub(crate) fn of(atom: &'a Atom) -> Option<Outline<'a>> {
        let pieces = atom.boundary()?;
        (!pieces.is_empty()).then_some(Outline { atom, pieces })
    }

    fn breaks(&self) -> impl Iterator<Item = &RootPoint> {
        self.pieces.iter().map(|p| &p.from)
    }

    /// The Euclidean distance from q to A: over A's corners, the feet on its straight pieces
    /// that lie in A, and its circular pieces whose normal cone holds q.
    fn euclid(&self, field: u8, q: &RootPoint) -> Eval {
        if self.atom.contains(q) {
            return Eval {
                value: Real::zero(),
                key: None,
                end: End::At(RealPoint::from(q)),
            };
        }
        let mut best: Option<Eval> = None;
        for (i, p) in self.pieces.iter().enumerate() {
            let e = &p.from;
            let (value, key) = match difference(q, e) {
                Some(d) => {
                    let d2 = dist2_root(
                        &d,
                        &[
                            Rational::from_integer(0.into()),
                            Rational::from_integer(0.into()),
                        ],
                    );
                    (sqrt_real(&d2), Some((field, Tag::Corner(i), d2, false)))
                }
                None => {
                    let (x, y) = (
                        Real::from_one_root(&q.x()).sub(&Real::from_one_root(&e.x())),
                        Real::from_one_root(&q.y()).sub(&Real::from_one_root(&e.y())),
                    );
                    (
                        // Invariant: x² + y² is a sum of squares, and `Real::sqrt` refuses only
                        // an exactly negative radicand (its sign is decided exactly).
                        x.mul(&x)
                            .add(&y.mul(&y))
                            .sqrt()
                            .unwrap_or_else(|_| Real::zero()),
                        None,
                    )
                }
            };
            keep(
                &mut best,
                Eval {
                    value,
                    key,
                    end: End::At(RealPoint::from(e)),
                },
            );
            match &self.atom.curves[p.curve] {
                Curve::Line(l) => {
                    let Some(f) = foot(l, q) else { continue };
                    if f.same_point(&p.from) || f.same_point(&p.to) || !self.atom.contains(&f) {
                        continue;
                    }
                    let v = line_value(l, q);
                    // `foot` answered, so n ≠ 0.
                    let Some(n2) = NonNegative::square_sum(&l.n[0], &l.n[1]).positive() else {
                        continue;
                    };
                    let inv = n2.recip().sqrt();
                    let value = Real::from_one_root(&v)
                        .abs()
                        .mul(&Real::from_sqrt_sum(&inv));
                    let rev = v.sign() == Sign::Negative;
                    keep(
                        &mut best,
                        Eval {
                            value,
                            key: Some((field, Tag::Line(p.curve), v, rev)),
                            end: End::At(RealPoint::from(&f)),
                        },
                    );
                }
                Curve::Circle(c) => {
                    let d2 = dist2_root(q, &c.center);
                    let r2 = OneRoot::from_sqrt_sum(&c.radius * &c.radius);
                    if d2.cmp_exact(&r2) != Ordering::Greater {
                        continue;
                    }
                    if !p.full && !in_cone(&c.center, &p.from, &p.to, q) {
                        continue;
                    }
                    let d = sqrt_real(&d2);
                    let value = d.sub(&Real::from_sqrt_sum(&c.radius));
                    // w + ρ (q − w)/|q − w|.
                    let Ok(s) = Real::from_sqrt_sum(&c.radius).div(&d) else {
                        continue;
                    };
                    let w = [
                        Real::from_rational(c.center[0].clone()),
                        Real::from_rational(c.center[1].clone()),
                    ];
                    let u = [
                        Real::from_one_root(&q.x()).sub(&w[0]),
                        Real::from_one_root(&q.y()).sub(&w[1]),
                    ];
                    let m = RealPoint::new(w[0].add(&s.mul(&u[0])), w[1].add(&s.mul(&u[1])));
                    keep(
                        &mut best,
                        Eval {
                            value,
                            key: Some((field, Tag::Circle(p.curve), d2, false)),
                            end: End::At(m),
                        },
                    );
                }
            }
        }
        // Invariant: `Outline::of` refuses an A without boundary pieces, so the first
        // piece's corner (kept unconditionally above) has set `best`.
        best.unwrap_or(Eval {
            value: Real::zero(),
            key: None,
            end: End::At(RealPoint::from(q)),
        })
    }
}

/// Does the ray from w through q cross the open counter-clockwise arc (about w) from e1 to e2?
fn in_cone(w: &QPoint, e1: &RootPoint, e2: &RootPoint, q: &RootPoint) -> bool {
    let w = RootPoint::from_rational(w);
    // Open: on a bounding ray the nearest point is the arc's end, a corner (no tie to break).
    let (a, b) = (
        arc::orient(&w, e1, q) == Sign::Positive,
        arc::orient(&w, q, e2) == Sign::Positive,
    );
    if arc::orient(&w, e1, e2) == Sign::Positive {
        a && b
    } else {
        a || b
    }
}

impl ARay {
    /// [`ARay::side`] at a `RootPoint`.
    fn side_root(&self, q: &RootPoint) -> Sign {
        let o = RootPoint::from_rational(&self.origin);
        let tip = RootPoint {
            ax: &self.dir.ax + &k1(&self.origin[0]),
            ay: &self.dir.ay + &k1(&self.origin[1]),
            bx: self.dir.bx.clone(),
            by: self.dir.by.clone(),
            gamma: self.dir.gamma.clone(),
        };
        match arc::orient(&o, &tip, q) {
            Sign::Zero => {
                // Behind the origin: dir · (q − o) < 0.
                let dot = Real::from_one_root(&self.dir.x())
                    .mul(
                        &Real::from_one_root(&q.x())
                            .sub(&Real::from_rational(self.origin[0].clone())),
                    )
                    .add(
                        &Real::from_one_root(&self.dir.y()).mul(
                            &Real::from_one_root(&q.y())
                                .sub(&Real::from_rational(self.origin[1].clone())),
                        ),
                    );
                if dot.sign() == Sign::Negative {
                    self.behind
                } else {
                    Sign::Zero
                }
            }
            s => s,
        }
    }
}

impl AtomField {
    /// δ_A at a `RootPoint` q of triangle `tq`; `None` when it is at least the bound or out of
    /// reach.
    fn eval_root(&self, outline: &Outline, field: u8, tq: usize, q: &RootPoint) -> Option<Eval> {
        // In A's own triangle (closed: a break point of the other atom on the common edge)
        // δ is Euclidean; the funnels beyond it degenerate there, their rays running along t's
        // edges.
        let t = &self.atom.t;
        let in_t = (0..3).all(|i| q.orient(&t[i], &t[(i + 1) % 3]) != Sign::Negative);
        if self.metric == Metric::Euclidean || tq == self.atom.triangle || in_t {
            return Some(outline.euclid(field, q));
        }
        let mut best: Option<Eval> = None;
        for (s, seg) in self.segments.iter().enumerate() {
            let Some(f) = seg.entry.get(tq).and_then(|e| e.as_ref()) else {
                continue;
            };
            let i = f.rays.partition_point(|r| r.side_root(q) == Sign::Negative);
            let site = f.sites[i.min(f.sites.len() - 1)];
            let e = match &seg.arena[site as usize].kind {
                ASite::Point { c, g } => {
                    let d2 = dist2_root(q, c);
                    Eval {
                        value: sqrt_real(&d2).add(g),
                        key: Some((field, Tag::Site(s, site), d2, false)),
                        end: End::Via(s, site),
                    }
                }
                ASite::Atom => outline.euclid(field, q),
            };
            keep(&mut best, e);
        }
        let best = best?;
        let past = self.cut[tq]
            && self
                .bound
                .as_ref()
                .is_some_and(|r| best.value >= Real::from_sqrt_sum(r));
        (!past).then_some(best)
    }

    fn end_point(&self, end: End) -> Option<RealPoint> {
        match end {
            End::At(p) => Some(p),
            End::Via(s, mut site) => {
                // Up the site's parents to the last vertex before A, then its projection.
                let arena = &self.segments.get(s)?.arena;
                let mut last = None;
                while let ASite::Point { c, .. } = &arena.get(site as usize)?.kind {
                    last = Some(c.clone());
                    site = arena[site as usize].parent?;
                }
                let (_, q) = self.atom.nearest(&last?)?;
                Some(RealPoint::from(&q))
            }
        }
    }
}

/// Candidate points of ∂A_x for the minimum of δ_y over A_x (module docs).
fn candidates(x: &Outline, fy: &AtomField, y: &Outline) -> Vec<RootPoint> {
    let tx = x.atom.triangle;
    let same = tx == y.atom.triangle;
    let mut points: Vec<QPoint> = Vec::new();
    if fy.metric == Metric::Geodesic && !same {
        for seg in &fy.segments {
            if let Some(f) = seg.entry.get(tx).and_then(|e| e.as_ref()) {
                for &s in &f.sites {
                    if let ASite::Point { c, .. } = &seg.arena[s as usize].kind {
                        if !points.contains(c) {
                            points.push(c.clone());
                        }
                    }
                }
            }
        }
    }
    let mut normals: Vec<QPoint> = Vec::new();
    for p in &y.pieces {
        match &y.atom.curves[p.curve] {
            Curve::Circle(c) if !points.contains(&c.center) => points.push(c.center.clone()),
            Curve::Line(l) if !normals.contains(&l.n) => normals.push(l.n.clone()),
            _ => {}
        }
    }
    let corners: Vec<&RootPoint> = y.breaks().collect();
    let mut cands: Vec<RootPoint> = x.breaks().cloned().collect();
    for p in &x.pieces {
        match &x.atom.curves[p.curve] {
            Curve::Line(l) => {
                let rational = points.iter().map(RootPoint::from_rational);
                for q in rational.chain(corners.iter().map(|&e| e.clone())) {
                    cands.extend(foot(l, &q));
                }
            }
            Curve::Circle(c) => {
                let w = &c.center;
                let dirs = points
                    .iter()
                    .map(|p| [&p[0] - &w[0], &p[1] - &w[1]])
                    .chain(normals.iter().cloned());
                for dir in dirs {
                    let Some(l2) = NonNegative::square_sum(&dir[0], &dir[1]).positive() else {
                        continue; // no direction
                    };
                    let inv = l2.recip().sqrt();
                    let s = &c.radius * &inv;
                    for sign in [1i64, -1] {
                        let s = s.mul_rational(&Rational::from_integer(sign.into()));
                        cands.push(RootPoint::from_k1(
                            k1(&w[0]) + s.mul_rational(&dir[0]),
                            k1(&w[1]) + s.mul_rational(&dir[1]),
                        ));
                    }
                }
            }
        }
    }
    if same {
        for p in &x.pieces {
            for r in &y.pieces {
                cands.extend(meet(&x.atom.curves[p.curve], &y.atom.curves[r.curve]));
            }
        }
    }
    let mut unique: Vec<RootPoint> = Vec::new();
    for q in cands.into_iter().filter(|q| x.atom.contains(q)) {
        if !unique.iter().any(|u| u.same_point(&q)) {
            unique.push(q);
        }
    }
    unique
}

/// `dist(A_ρ, A_α)` for the fields of two atoms (each with the same bound d_M, or none).
/// `Apart.from` is a point of one atom found as a candidate, `to` the nearest point of the
/// other. `None` if a boundary could not be walked.
pub fn atom_pair_distance(rho: &AtomField, alpha: &AtomField) -> Option<AtomSetDistance> {
    let (or, oa) = (Outline::of(&rho.atom)?, Outline::of(&alpha.atom)?);
    atom_pair_distance_with(rho, &or, alpha, &oa)
}

/// [`atom_pair_distance`] with both outlines given (`or` of `rho.atom`, `oa` of
/// `alpha.atom`), for callers that compare one atom with many.
pub(crate) fn atom_pair_distance_with(
    rho: &AtomField,
    or: &Outline<'_>,
    alpha: &AtomField,
    oa: &Outline<'_>,
) -> Option<AtomSetDistance> {
    // Best over A_ρ's candidates under δ_α, then over A_α's break points under δ_ρ.
    let mut best: Option<(Eval, RootPoint, bool)> = None;
    let mut consider = |e: Eval, q: RootPoint, flipped: bool| {
        if best.as_ref().is_none_or(|(b, ..)| less(&e, b)) {
            best = Some((e, q, flipped));
        }
    };
    for q in candidates(or, alpha, oa) {
        if let Some(e) = alpha.eval_root(oa, 0, rho.atom.triangle, &q) {
            consider(e, q, false);
        }
    }
    // From A_α's side only where its break point is nearest to the inside of a circular
    // piece of A_ρ, seen straight: any other nearest point m of A_ρ is one of A_ρ's candidates
    // already, with δ_α(m) <= δ_ρ(e) (and comparing the same pair from both sides would be a
    // tie on `Real`, settled only by the separation bound).
    for q in oa.breaks().cloned().collect::<Vec<_>>() {
        if let Some(e) = rho.eval_root(or, 1, alpha.atom.triangle, &q) {
            if matches!(e.key, Some((_, Tag::Circle(_), ..))) {
                consider(e, q, true);
            }
        }
    }
    let Some((e, q, flipped)) = best else {
        return Some(AtomSetDistance::AtLeastBound);
    };
    if e.value.sign() == Sign::Zero {
        return Some(AtomSetDistance::Touching(q));
    }
    let owner = if flipped { rho } else { alpha };
    let to = owner.end_point(e.end)?;
    Some(AtomSetDistance::Apart {
        distance: e.value,
        from: q,
        to,
    })
}

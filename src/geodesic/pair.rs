//! Two sublevel constraints on one triangle (`verdict-design.md` §2.3–2.4): is
//! `int t ∩ {φ_a < c_a} ∩ {φ_b < c_b}` non-empty, for φ_a, φ_b the distance fields of two
//! convex pieces? By convexity (L4) and the pairwise minimax lemma (L5) it is iff
//!
//! - (i) the *edge test* succeeds on some edge of t: the intervals `J_k = {s : φ_k(q(s)) <
//!   c_k}` along the edge (one interval each, φ_k being convex there) overlap; or
//! - (ii) `d_ab = dist(D_a, D_b) < c_a + c_b` and the *split point*, at distance
//!   `d_ab·c_a/(c_a + c_b)` from D_a along a shortest D_a–D_b path, lies in int t.
//!
//! Interval ends are `OneRoot`s (roots of quadratics with K1 coefficients) compared exactly;
//! the split point has K1 coordinates.

use super::funnel::SiteKind;
use super::{dot, sub, DistanceField, SetDistance};
use crate::exact::{OneRoot, Positive, Rational, Sign, SqrtSum};
use crate::geom::curve::{QPoint, RootPoint};
use std::cmp::Ordering;

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

fn one() -> Rational {
    Rational::from_integer(1.into())
}

fn max(a: OneRoot, b: OneRoot) -> OneRoot {
    if a.cmp_exact(&b) == Ordering::Less {
        b
    } else {
        a
    }
}

fn min(a: OneRoot, b: OneRoot) -> OneRoot {
    if a.cmp_exact(&b) == Ordering::Greater {
        b
    } else {
        a
    }
}

/// The hull of `out` and a non-empty open interval `piece` (the pieces of a convex sublevel
/// set along a segment, whose union is one interval).
fn widen(out: &mut Option<(OneRoot, OneRoot)>, piece: (OneRoot, OneRoot)) {
    if piece.0.cmp_exact(&piece.1) != Ordering::Less {
        return;
    }
    *out = Some(match out.take() {
        None => piece,
        Some((lo, hi)) => (min(lo, piece.0), max(hi, piece.1)),
    });
}

impl DistanceField {
    /// `inf` and `sup` of `{s ∈ [0, 1] : δ(a + s(b − a)) < c}` for the edge [a, b] of the
    /// triangle t (geodesic fields of a convex piece: the set is an interval). `None` when
    /// empty.
    fn sublevel_interval(
        &self,
        t: usize,
        a: &QPoint,
        b: &QPoint,
        c: &SqrtSum,
    ) -> Option<(OneRoot, OneRoot)> {
        // Invariant: a t that is not a triangle is no part of D (and no funnel enters it).
        if self.in_source.get(t).copied().unwrap_or(false) {
            return Some((
                OneRoot::from_rational(zero()),
                OneRoot::from_rational(one()),
            ));
        }
        if self.metric == super::Metric::Euclidean {
            return self.euclid_sublevel_interval(a, b, c);
        }
        let d = sub(b, a);
        let mut out: Option<(OneRoot, OneRoot)> = None;
        for seg in &self.segments {
            let Some(f) = seg.entry.get(t).and_then(|e| e.as_ref()) else {
                continue;
            };
            for (s0, s1, id) in f.pieces_along(a, b) {
                let (s0, s1) = (&s0, &s1);
                let site = &seg.arena[id as usize];
                let piece = match &site.kind {
                    SiteKind::Point { c: c0, g, .. } => {
                        // |a + s d − c0|² < ρ², ρ = c − g: A s² + B s + C < 0.
                        let rho = c - g;
                        if rho.sign() != Sign::Positive {
                            continue;
                        }
                        let pa = sub(a, c0);
                        let qa = dot(&d, &d);
                        let qb = dot(&pa, &d) * Rational::from_integer(2.into());
                        let qc = SqrtSum::from_rational(dot(&pa, &pa)) - &rho * &rho;
                        let disc = SqrtSum::from_rational(&qb * &qb)
                            - qc.mul_rational(&(&qa * Rational::from_integer(4.into())));
                        if disc.sign() != Sign::Positive || qa == zero() {
                            continue;
                        }
                        let centre =
                            SqrtSum::from_rational(-&qb / (&qa * Rational::from_integer(2.into())));
                        let half = SqrtSum::from_rational(
                            one() / (&qa * Rational::from_integer(2.into())),
                        );
                        let (Ok(lo), Ok(hi)) = (
                            OneRoot::new(centre.clone(), -&half, disc.clone()),
                            OneRoot::new(centre, half, disc),
                        ) else {
                            continue;
                        };
                        (
                            max(lo, OneRoot::from_rational(s0.clone())),
                            min(hi, OneRoot::from_rational(s1.clone())),
                        )
                    }
                    SiteKind::Line { n, .. } => {
                        // (n·q(s) − k)/|n| < c  ⟺  s·m < K with m = n·d, K = (k + c|n|) − n·a.
                        let Some(level) = site.kind.line_level(c) else {
                            continue;
                        };
                        let kk = level - SqrtSum::from_rational(dot(n, a));
                        let m = dot(n, &d);
                        let (lo, hi) = (
                            OneRoot::from_rational(s0.clone()),
                            OneRoot::from_rational(s1.clone()),
                        );
                        // s·m < K: s < K/m for m > 0, s > K/m = −K/(−m) for m < 0.
                        match (Positive::new(m.clone()), Positive::new(-&m)) {
                            (Some(m), _) => {
                                let root = kk.div_positive(&m);
                                (lo, min(hi, OneRoot::from_sqrt_sum(root)))
                            }
                            (_, Some(neg)) => {
                                let root = -kk.div_positive(&neg);
                                (max(lo, OneRoot::from_sqrt_sum(root)), hi)
                            }
                            // m = 0: all of the piece or none of it.
                            _ if kk.sign() == Sign::Positive => (lo, hi),
                            _ => continue,
                        }
                    }
                };
                widen(&mut out, piece);
            }
        }
        out
    }

    /// [`DistanceField::sublevel_interval`] for a Euclidean field of a convex source: the
    /// union over D's boundary segments [u, v] of the parts of [a, b] within c of u, of v, and
    /// of the line uv inside the slab between the perpendiculars at u and v (together the
    /// stadium of [u, v]), one interval because D's c-neighbourhood is convex.
    fn euclid_sublevel_interval(
        &self,
        a: &QPoint,
        b: &QPoint,
        c: &SqrtSum,
    ) -> Option<(OneRoot, OneRoot)> {
        let d = sub(b, a);
        let qa = dot(&d, &d);
        if qa == zero() {
            return None;
        }
        let two = Rational::from_integer(2.into());
        let (s0, s1) = (
            OneRoot::from_rational(zero()),
            OneRoot::from_rational(one()),
        );
        // {s : |a + s d − p| < c} ∩ [0, 1].
        let disc = |p: &QPoint| -> Option<(OneRoot, OneRoot)> {
            let pa = sub(a, p);
            let qb = dot(&pa, &d) * &two;
            let qc = SqrtSum::from_rational(dot(&pa, &pa)) - c * c;
            let disc = SqrtSum::from_rational(&qb * &qb)
                - qc.mul_rational(&(&qa * Rational::from_integer(4.into())));
            if disc.sign() != Sign::Positive {
                return None;
            }
            let centre = SqrtSum::from_rational(-&qb / (&qa * &two));
            let half = SqrtSum::from_rational(one() / (&qa * &two));
            let lo = OneRoot::new(centre.clone(), -&half, disc.clone()).ok()?;
            let hi = OneRoot::new(centre, half, disc).ok()?;
            Some((max(lo, s0.clone()), min(hi, s1.clone())))
        };
        // {s : m s < K} as an interval of [0, 1] (m, K in K1 with m rational).
        let half_line = |m: Rational, kk: SqrtSum| -> Option<(OneRoot, OneRoot)> {
            match m.cmp(&zero()) {
                Ordering::Equal => (kk.sign() == Sign::Positive).then(|| (s0.clone(), s1.clone())),
                Ordering::Greater => {
                    let root = OneRoot::from_sqrt_sum(kk.div_rational(&m).ok()?);
                    Some((s0.clone(), min(s1.clone(), root)))
                }
                Ordering::Less => {
                    let root = OneRoot::from_sqrt_sum(kk.div_rational(&m).ok()?);
                    Some((max(s0.clone(), root), s1.clone()))
                }
            }
        };
        let meet = |x: (OneRoot, OneRoot), y: (OneRoot, OneRoot)| (max(x.0, y.0), min(x.1, y.1));
        let mut out: Option<(OneRoot, OneRoot)> = None;
        for &[u, v] in &self.boundary {
            let (pu, pv) = (&self.points[u], &self.points[v]);
            let e = sub(pv, pu);
            let n = [-e[1].clone(), e[0].clone()];
            let norm = SqrtSum::sqrt(&dot(&n, &n)).ok()?;
            let w = c * &norm;
            // |n·(a + s d) − n·u| < c|n| and 0 < (a + s d − u)·e < |e|².
            let na = dot(&n, &sub(a, pu));
            let ea = dot(&e, &sub(a, pu));
            let strip = [
                half_line(dot(&n, &d), &w - &SqrtSum::from_rational(na.clone())),
                half_line(-dot(&n, &d), &w + &SqrtSum::from_rational(na)),
                half_line(-dot(&e, &d), SqrtSum::from_rational(ea.clone())),
                half_line(dot(&e, &d), SqrtSum::from_rational(dot(&e, &e) - ea)),
            ]
            .into_iter()
            .try_fold((s0.clone(), s1.clone()), |acc, x| x.map(|x| meet(acc, x)));
            for piece in [disc(pu), disc(pv), strip].into_iter().flatten() {
                widen(&mut out, piece);
            }
        }
        out
    }

    /// The split point of D (this field's source, weight `c_self`) and the triangles
    /// `other` (weight `c_other`): the point at distance `d·c_self/(c_self + c_other)` from D
    /// on a shortest path between them, or `None` when `d >= c_self + c_other` (or unreachable).
    /// `w_self`, `w_other` are the squared guard lengths (c = r·√w).
    fn split_point(
        &self,
        other: &[usize],
        w_self: &Rational,
        w_other: &Rational,
        c_sum: &SqrtSum,
    ) -> Option<RootPoint> {
        let (d, from, to) = match self.distance_to_triangles(other) {
            SetDistance::Touching(p) => {
                let s = SqrtSum::from_rational;
                return Some(RootPoint::from_k1(s(p[0].clone()), s(p[1].clone())));
            }
            SetDistance::Apart { distance, from, to } => (distance, from, to),
            SetDistance::AtLeastBound | SetDistance::Unreachable => return None,
        };
        if d >= *c_sum {
            return None;
        }
        // λ = d·√w_self/(√w_self + √w_other), with 1/(√A + √B) = (√A − √B)/(A − B), or
        // 1/(2√A) = √A/(2A) when A = B.
        let ra = SqrtSum::sqrt(w_self).ok()?;
        let rb = SqrtSum::sqrt(w_other).ok()?;
        let inv = if w_self == w_other {
            ra.div_rational(&(w_self * Rational::from_integer(2.into())))
                .ok()?
        } else {
            (&ra - &rb).div_rational(&(w_self - w_other)).ok()?
        };
        let lambda = &(&d * &ra) * &inv;
        // The path from D's end: reverse the path of `from` (which ends at `to` in D).
        let mut path = self.shortest_path(&from)?;
        path.reverse();
        if path.first() != Some(&to) {
            return None;
        }
        let mut walked = SqrtSum::zero();
        let legs = path.len().saturating_sub(1);
        for (j, leg) in path.windows(2).enumerate() {
            let v = sub(&leg[1], &leg[0]);
            let l2 = dot(&v, &v);
            let len = SqrtSum::sqrt(&l2).ok()?;
            let next = &walked + &len;
            if lambda <= next || j + 1 == legs {
                // p = leg0 + (λ − walked)/|v| · v, and 1/|v| = |v|/|v|².
                let frac = (&(&lambda - &walked) * &len).div_rational(&l2).ok()?;
                let x = SqrtSum::from_rational(leg[0][0].clone()) + frac.mul_rational(&v[0]);
                let y = SqrtSum::from_rational(leg[0][1].clone()) + frac.mul_rational(&v[1]);
                return Some(RootPoint::from_k1(x, y));
            }
            walked = next;
        }
        // A path of one point: D and the other set touch there (d = 0).
        let p = path.first()?;
        let s = SqrtSum::from_rational;
        Some(RootPoint::from_k1(s(p[0].clone()), s(p[1].clone())))
    }
}

/// One convex piece of a sublevel constraint `{φ < c}`: its field (unbounded), triangles,
/// weight c = r·√w and w.
pub struct Constraint<'a> {
    pub field: &'a DistanceField,
    pub piece: &'a [usize],
    pub c: &'a SqrtSum,
    pub w: &'a Rational,
}

/// Is `int t ∩ {φ_a < c_a} ∩ {φ_b < c_b}` non-empty (t a triangle of the fields'
/// triangulation, the two pieces convex)?
pub fn pair_nonempty(t: usize, a: &Constraint<'_>, b: &Constraint<'_>) -> bool {
    let Some(tv) = a.field.triangles.get(t).copied() else {
        return false;
    };
    let pts: Vec<QPoint> = tv
        .iter()
        .map(|&v| a.field.points[v as usize].clone())
        .collect();
    // (i) The edge test.
    for k in 0..3 {
        let (p, q) = (&pts[k], &pts[(k + 1) % 3]);
        let (Some(ja), Some(jb)) = (
            a.field.sublevel_interval(t, p, q, a.c),
            b.field.sublevel_interval(t, p, q, b.c),
        ) else {
            continue;
        };
        let lo = max(ja.0, jb.0);
        let hi = min(ja.1, jb.1);
        if lo.cmp_exact(&hi) == Ordering::Less {
            return true;
        }
    }
    // (ii) The split point, strictly inside t.
    let c_sum = a.c + b.c;
    let Some(ps) = a.field.split_point(b.piece, a.w, b.w, &c_sum) else {
        return false;
    };
    (0..3).all(|k| ps.orient(&pts[k], &pts[(k + 1) % 3]) == Sign::Positive)
}

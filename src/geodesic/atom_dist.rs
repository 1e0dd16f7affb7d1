//! `dist(X, A)` for X a union of triangles (given by its field δ_X) and A a type-2 atom: the
//! two-sided check of a type-2 guard whose active demand holds atoms (`proofs/atoms.md` §6).
//!
//! δ_X is convex on A's triangle t (a distance to geodesically convex pieces) with no critical
//! point outside X, so its minimum over A is attained on ∂A: at a break point of ∂A, or inside
//! a piece where the piece is tangent to a level curve of the site holding there. For a point
//! site (c₀, g) that is the foot of c₀ on a straight piece, or the point of a circular piece
//! (centre w, radius ρ) on the line w–c₀; for the line site (normal n), the point w ± ρ n/|n|
//! of a circular piece. Every candidate lies in A (kept by the exact test) and the minimum of
//! δ_X over them is `dist(X, A)`, exactly (`Real`).

use super::atom::{dist2_root, ray_side, Atom, Curve};
use super::funnel::{SiteId, SiteKind};
use super::DistanceField;
use crate::exact::{Rational, Real, Sign, SqrtSum};
use crate::geom::curve::RootPoint;
use crate::geom::real_curve::RealPoint;

/// `dist(X, A)` and where.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // one per atom, matched at once
pub enum AtomSetDistance {
    /// X and A share this point.
    Touching(RootPoint),
    /// The distance, from a point of A to a point of X (for two atoms, [`atom_pair_distance`]:
    /// from a point of either to the other's nearest point, which may need two radicands).
    ///
    /// [`atom_pair_distance`]: super::atom_pair::atom_pair_distance
    Apart {
        distance: Real,
        from: RootPoint,
        to: RealPoint,
    },
    /// At least the field's radius bound.
    AtLeastBound,
    Unreachable,
}

fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

impl DistanceField {
    /// δ_X at a point q of triangle t (q ∈ t), exactly, with the segment source and site
    /// holding it; `None` when no source reaches t.
    fn value_at_root(&self, t: usize, q: &RootPoint) -> Option<(Real, usize, SiteId)> {
        let mut best: Option<(Real, usize, SiteId)> = None;
        for (s, seg) in self.segments.iter().enumerate() {
            let Some(f) = seg.entry.get(t).and_then(|e| e.as_ref()) else {
                continue;
            };
            let i = f.rays.partition_point(|r| ray_side(r, q) == Sign::Negative);
            let site = f.sites[i.min(f.sites.len() - 1)];
            let v = match &seg.arena[site as usize].kind {
                SiteKind::Point { c, g, .. } => Real::from_one_root(&dist2_root(q, c))
                    .sqrt()
                    .ok()?
                    .add(&Real::from_sqrt_sum(g)),
                SiteKind::Line { n, k, inv_n2 } => {
                    let l = q.linear(&-k.clone(), &n[0], &n[1]);
                    Real::from_one_root(&l).mul(&Real::from_sqrt_sum(&inv_n2.sqrt()))
                }
            };
            if best.as_ref().is_none_or(|b| v < b.0) {
                best = Some((v, s, site));
            }
        }
        best
    }

    /// Where the shortest path from q (held by `site` of source `s`) meets X.
    fn path_end(&self, s: usize, site: SiteId, q: &RootPoint) -> RootPoint {
        let seg = &self.segments[s];
        match &seg.arena[site as usize].kind {
            SiteKind::Point { c, .. } => self
                .shortest_path(c)
                .and_then(|p| p.last().cloned())
                .map_or_else(
                    || RootPoint::from_rational(c),
                    |e| RootPoint::from_rational(&e),
                ),
            SiteKind::Line { .. } => {
                // The foot of q on the diagonal's line: u + ((q − u)·d / |d|²) d.
                let [u, v] = seg.edge.map(|x| self.points[x].clone());
                let d = [&v[0] - &u[0], &v[1] - &u[1]];
                let dd = &d[0] * &d[0] + &d[1] * &d[1];
                let k0 = -(&u[0] * &d[0] + &u[1] * &d[1]);
                let t = q.linear(&k0, &d[0], &d[1]);
                let (a, b) = (
                    t.alpha().mul_rational(&dd.recip()),
                    t.beta().mul_rational(&dd.recip()),
                );
                RootPoint {
                    ax: k1(&u[0]) + a.mul_rational(&d[0]),
                    ay: k1(&u[1]) + a.mul_rational(&d[1]),
                    bx: b.mul_rational(&d[0]),
                    by: b.mul_rational(&d[1]),
                    gamma: t.gamma().clone(),
                }
            }
        }
    }
}

impl Atom {
    /// `dist(X, A)` for the field δ_X of a union of triangles X; `None` if ∂A could not be
    /// walked.
    pub fn distance_from(&self, field: &DistanceField) -> Option<AtomSetDistance> {
        let t = self.triangle;
        let pieces = self.boundary()?;
        let mut cands: Vec<RootPoint> = pieces.iter().map(|p| p.from.clone()).collect();
        // Invariant: A's triangle t is a triangle of the field's triangulation (`Atom::new`
        // takes it from the same one); an index beyond it would be no part of X either.
        if field.in_source.get(t).copied().unwrap_or(false) {
            return Some(AtomSetDistance::Touching(cands.first()?.clone()));
        }
        // The sites of δ_X in t.
        let mut sites: Vec<SiteKind> = Vec::new();
        for seg in &field.segments {
            if let Some(f) = seg.entry.get(t).and_then(|e| e.as_ref()) {
                sites.extend(f.sites.iter().map(|&s| seg.arena[s as usize].kind.clone()));
            }
        }
        for p in &pieces {
            match &self.curves[p.curve] {
                Curve::Line(l) => {
                    let n2 = &l.n[0] * &l.n[0] + &l.n[1] * &l.n[1];
                    for kind in &sites {
                        if let SiteKind::Point { c, .. } = kind {
                            // The foot of c on n·x = k.
                            let lam = (k1(&(&l.n[0] * &c[0] + &l.n[1] * &c[1])) - &l.k)
                                .mul_rational(&n2.recip());
                            cands.push(RootPoint::from_k1(
                                k1(&c[0]) - lam.mul_rational(&l.n[0]),
                                k1(&c[1]) - lam.mul_rational(&l.n[1]),
                            ));
                        }
                    }
                }
                Curve::Circle(circle) => {
                    let w = &circle.center;
                    for kind in &sites {
                        let dir = match kind {
                            SiteKind::Point { c, .. } => [&c[0] - &w[0], &c[1] - &w[1]],
                            SiteKind::Line { n, .. } => n.clone(),
                        };
                        let l2 = &dir[0] * &dir[0] + &dir[1] * &dir[1];
                        if l2 == Rational::from_integer(0.into()) {
                            continue;
                        }
                        let s = &circle.radius * &SqrtSum::sqrt(&l2.recip()).ok()?;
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
        // Without repeats (exact, on `OneRoot`): equal values at one point would otherwise be
        // compared on `Real`, where only the separation bound proves a tie.
        let mut unique: Vec<RootPoint> = Vec::new();
        for q in cands.into_iter().filter(|q| self.contains(q)) {
            if !unique.iter().any(|u| u.same_point(&q)) {
                unique.push(q);
            }
        }
        let mut best: Option<(Real, usize, SiteId, RootPoint)> = None;
        for q in unique {
            let Some((v, s, site)) = field.value_at_root(t, &q) else {
                continue;
            };
            let better = match &best {
                None => true,
                // One site: compare its monotone key on `OneRoot` (ties are common: a side of
                // A parallel to the level lines), not the values on `Real`.
                Some((_, bs, bsite, bq)) if *bs == s && *bsite == site => {
                    let key = |x: &RootPoint| match &field.segments[s].arena[site as usize].kind {
                        SiteKind::Point { c, .. } => dist2_root(x, c),
                        SiteKind::Line { n, k, .. } => x.linear(&-k.clone(), &n[0], &n[1]),
                    };
                    key(&q).cmp_exact(&key(bq)) == std::cmp::Ordering::Less
                }
                Some(b) => v < b.0,
            };
            if better {
                best = Some((v, s, site, q));
            }
        }
        Some(match best {
            Some((v, ..))
                if field.cut[t]
                    && field
                        .bound
                        .as_ref()
                        .is_some_and(|r| v >= Real::from_sqrt_sum(r)) =>
            {
                AtomSetDistance::AtLeastBound
            }
            Some((v, _, _, q)) if v.sign() == Sign::Zero => AtomSetDistance::Touching(q),
            Some((v, s, site, q)) => AtomSetDistance::Apart {
                to: RealPoint::from(&field.path_end(s, site, &q)),
                distance: v,
                from: q,
            },
            None if field.cut[t] => AtomSetDistance::AtLeastBound,
            None => AtomSetDistance::Unreachable,
        })
    }
}

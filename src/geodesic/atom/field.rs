//! The field δ_A of one atom (`AtomField`): construction by funnels with an atom site beyond t,
//! and its queries, kept apart from the atom itself.

use super::{
    negate, root_minus, seg_seg_dist2, sqrt_real, zero, AFunnel, ANode, ARay, ASite, Atom,
    AtomDistance, AtomField, AtomSegment, AtomSide,
};
use crate::exact::rational::enclose_f64;
use crate::exact::{Real, Sign, SqrtSum};
use crate::geodesic::funnel::dist2_nn;
use crate::geodesic::{closest_on_segment, Vertices};
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::triangulation::NONE;
use crate::geom::Triangulation;
use std::sync::Arc;

impl AtomField {
    /// The field of `atom`, computed only where it is below `bound` (when given).
    pub fn new(
        points: &Arc<Vertices>,
        tri: &Triangulation,
        atom: Atom,
        metric: crate::geodesic::Metric,
        bound: Option<SqrtSum>,
    ) -> AtomField {
        let nt = tri.triangles().len();
        let mut field = AtomField {
            atom,
            metric,
            points: Arc::clone(points),
            triangles: points.triangle_index(tri.triangles()),
            segments: Vec::new(),
            bound: if metric == crate::geodesic::Metric::Geodesic {
                bound
            } else {
                None
            },
            cut: vec![false; nt],
            offsets: std::sync::OnceLock::new(),
        };
        if metric == crate::geodesic::Metric::Geodesic {
            let t = field.atom.triangle;
            let tv = field.triangles[t];
            let nb = tri.neighbors(t);
            for k in 0..3 {
                if nb[k] == NONE {
                    continue;
                }
                let (a, b) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
                // t is on the left of a → b; the triangle beyond is on the left of b → a.
                let (seg, cut) = field.propagate(tri, b, a, nb[k] as usize, t);
                for c in cut {
                    field.cut[c] = true;
                }
                field.segments.push(seg);
            }
        }
        field
    }

    fn value(&self, arena: &[ANode], site: u32, p: &QPoint) -> Real {
        match &arena[site as usize].kind {
            ASite::Point { c, g } => Real::from_sqrt_sum(&dist2_nn(p, c).sqrt()).add(g),
            ASite::Atom => self
                .atom
                .nearest(p)
                .map_or_else(Real::zero, |(d2, _)| sqrt_real(&d2)),
        }
    }

    /// The direction `x − proj_A(x)` (None when x ∈ A).
    fn away(&self, x: &QPoint) -> Option<RootPoint> {
        let (d2, q) = self.atom.nearest(x)?;
        (!d2.is_zero()).then(|| negate(&root_minus(&q, x)))
    }

    fn propagate(
        &self,
        tri: &Triangulation,
        u: usize,
        v: usize,
        first: usize,
        source: usize,
    ) -> (AtomSegment, Vec<usize>) {
        let nt = self.triangles.len();
        let (pu, pv) = (self.points[u].clone(), self.points[v].clone());
        // Initial funnel [u, ATOM, v]; where an end lies in A its ray is e's normal, which is
        // in A's normal cone there (A ⊂ t, and the normal is one of t's outward normals).
        let d = [&pv[0] - &pu[0], &pv[1] - &pu[1]];
        let normal = RootPoint::from_rational(&[-d[1].clone(), d[0].clone()]);
        let weight = |p: &QPoint| {
            self.atom
                .nearest(p)
                .map_or_else(Real::zero, |(d2, _)| sqrt_real(&d2))
        };
        let mut arena = vec![
            ANode {
                kind: ASite::Point {
                    c: pu.clone(),
                    g: weight(&pu),
                },
                parent: None,
            },
            ANode {
                kind: ASite::Atom,
                parent: None,
            },
            ANode {
                kind: ASite::Point {
                    c: pv.clone(),
                    g: weight(&pv),
                },
                parent: None,
            },
        ];
        arena[0].parent = Some(1);
        arena[2].parent = Some(1);
        let f0 = AFunnel {
            sites: vec![0, 1, 2],
            rays: vec![
                ARay {
                    origin: pu.clone(),
                    // Invariant: `away` is None exactly where the end lies in A (or A has no
                    // point, `Atom::nearest`), the case the comment above gives e's normal.
                    dir: self.away(&pu).unwrap_or_else(|| normal.clone()),
                    behind: Sign::Zero,
                },
                ARay {
                    origin: pv.clone(),
                    // Invariant: as for u's ray just above.
                    dir: self.away(&pv).unwrap_or(normal),
                    behind: Sign::Zero,
                },
            ],
        };
        let mut entry: Vec<Option<AFunnel>> = vec![None; nt];
        let mut cut = Vec::new();
        let mut stack = vec![(first, u, v, f0)];
        while let Some((t, u, v, f)) = stack.pop() {
            let tv = self.triangles[t];
            let Some(k) = (0..3).find(|&k| tv[k] as usize == u && tv[(k + 1) % 3] as usize == v)
            else {
                continue;
            };
            let x = tv[(k + 2) % 3] as usize;
            let (f_ux, f_xv) = self.split(&mut arena, &f, x);
            entry[t] = Some(f);
            let nb = tri.neighbors(t);
            for (child, a, b, cf) in [(nb[(k + 1) % 3], x, v, f_xv), (nb[(k + 2) % 3], u, x, f_ux)]
            {
                if child == NONE || child as usize == source {
                    continue;
                }
                if self.beyond_bound(&arena, &cf, a, b) {
                    let source = self.atom.triangle;
                    crate::geodesic::subtree(tri, child as usize, t, |x| x == source, &mut cut);
                } else {
                    stack.push((child as usize, a, b, cf));
                }
            }
        }
        (AtomSegment { arena, entry }, cut)
    }

    fn split(&self, arena: &mut Vec<ANode>, f: &AFunnel, xi: usize) -> (AFunnel, AFunnel) {
        let x = self.points[xi].clone();
        let i = f.locate(&x);
        let parent = f.sites[i];
        let gx = self.value(arena, parent, &x);
        let dir = match &arena[parent as usize].kind {
            ASite::Point { c, .. } => RootPoint::from_rational(&[&x[0] - &c[0], &x[1] - &c[1]]),
            // Invariant: x is beyond the diagonal, so not in A ⊂ t: `away` is Some with a
            // non-zero direction whenever A has a point (`Atom::nearest`).
            ASite::Atom => self
                .away(&x)
                .unwrap_or_else(|| RootPoint::from_rational(&[zero(), zero()])),
        };
        let xs = arena.len() as u32;
        arena.push(ANode {
            kind: ASite::Point {
                c: x.clone(),
                g: gx,
            },
            parent: Some(parent),
        });
        let ((ux_sites, ux_rays), (xv_sites, xv_rays)) =
            crate::geodesic::funnel::split_lists(&f.sites, &f.rays, i, xs, |behind| ARay {
                origin: x.clone(),
                dir: dir.clone(),
                behind,
            });
        (
            AFunnel {
                sites: ux_sites,
                rays: ux_rays,
            },
            AFunnel {
                sites: xv_sites,
                rays: xv_rays,
            },
        )
    }

    /// Every point beyond (a, b) is at δ_A >= bound: each site's value there is at least
    /// `g + dist(c, [a, b])` (a point site) or `dist([a, b], t)` (the atom site, A ⊂ t).
    fn beyond_bound(&self, arena: &[ANode], f: &AFunnel, a: usize, b: usize) -> bool {
        let Some(bound) = &self.bound else {
            return false;
        };
        let bound = Real::from_sqrt_sum(bound);
        let (pa, pb) = (&self.points[a], &self.points[b]);
        f.sites.iter().all(|&s| {
            let lower = match &arena[s as usize].kind {
                ASite::Point { c, g } => {
                    Real::from_sqrt_sum(&dist2_nn(c, &closest_on_segment(c, pa, pb)).sqrt()).add(g)
                }
                ASite::Atom => {
                    let t = &self.atom.t;
                    let d2 = seg_seg_dist2(pa, pb, &t[0], &t[1])
                        .min(seg_seg_dist2(pa, pb, &t[1], &t[2]))
                        .min(seg_seg_dist2(pa, pb, &t[2], &t[0]));
                    Real::from_sqrt_sum(&d2.sqrt())
                }
            };
            lower.sub(&bound).sign() != Sign::Negative
        })
    }

    fn locate(&self, p: &QPoint) -> Option<usize> {
        self.triangles.locate(&self.points, p)
    }

    fn in_t(&self, p: &QPoint) -> bool {
        self.points.contains(self.triangles[self.atom.triangle], p)
    }

    /// The best (value, segment, site) at p in triangle τ over the funnels reaching τ.
    fn best_site(&self, tau: usize, p: &QPoint) -> Option<(Real, usize, u32)> {
        let mut best: Option<(Real, usize, u32)> = None;
        for (s, seg) in self.segments.iter().enumerate() {
            let Some(f) = &seg.entry[tau] else { continue };
            let site = f.sites[f.locate(p)];
            let v = self.value(&seg.arena, site, p);
            if best.as_ref().is_none_or(|b| v < b.0) {
                best = Some((v, s, site));
            }
        }
        best
    }

    /// δ_A(p) exactly, for a rational point of P (`None` outside P).
    pub fn distance(&self, p: &QPoint) -> Option<AtomDistance> {
        let tau = self.locate(p)?;
        self.distance_located(p, tau, self.in_t(p))
    }

    /// δ_A(p) for a rational point p strictly inside triangle τ (precondition, checked in
    /// debug builds only): the same answer as [`AtomField::distance`] without locating p.
    /// Strictly inside τ, `locate` would return τ, and p lies in A's closed triangle iff τ is
    /// it. `None` when τ is not a triangle (or, as `distance`, A has no candidate point).
    pub fn distance_in(&self, p: &QPoint, tau: usize) -> Option<AtomDistance> {
        let tv = *self.triangles.get(tau)?;
        debug_assert!(
            self.points.strictly_inside(tv, p),
            "distance_in: {p:?} not strictly inside triangle {tau}"
        );
        self.distance_located(p, tau, tau == self.atom.triangle)
    }

    /// Euclidean fields: [`AtomField::distance_in`] compared with c (`c2` holds c²), by
    /// [`Atom::side`]: `Inside` iff it answers `Inside`, `Below` iff `Outside(d)` with d < c.
    /// `None` for a geodesic field (and where `distance_in` is `None`).
    pub fn euclidean_side_in(
        &self,
        p: &QPoint,
        tau: usize,
        c2: &crate::geodesic::Bound2,
    ) -> Option<AtomSide> {
        if self.metric != crate::geodesic::Metric::Euclidean {
            return None;
        }
        let tv = *self.triangles.get(tau)?;
        debug_assert!(
            self.points.strictly_inside(tv, p),
            "euclidean_side_in: {p:?} not strictly inside triangle {tau}"
        );
        self.atom.side(p, c2)
    }

    /// Does [`AtomField::distance_in`] answer, at every point strictly inside τ,
    /// `Unreachable`, `AtLeastBound` or `Outside(d)` with `d² >= c2.value`? Exact and
    /// conservative (`false` when unsure):
    /// - τ is A's triangle: `false`;
    /// - geodesic: no funnel of A entered τ (cut at the bound or never reached), so
    ///   `best_site` finds nothing anywhere in τ;
    /// - Euclidean: `distance_in` answers `Outside(√dist(p, A)²)`, and dist(p, A) >=
    ///   dist(τ, A's triangle), the least of the nine rational distances between their edges
    ///   (two triangles of a triangulation: disjoint interiors). Certified double boxes first.
    ///   A without a candidate point (where `nearest` fails) is left undecided.
    pub fn rests_on(&self, tau: usize, c2: &crate::geodesic::Bound2) -> bool {
        if self.metric == crate::geodesic::Metric::Euclidean && self.atom.corners.is_empty() {
            return false;
        }
        self.beyond_on(tau, c2, false)
    }

    /// Is [`AtomField::level_set`]`(τ, c)` certainly `Some` and empty, for `c² = c2.value`?
    /// Never for A's own triangle. Geodesic: no funnel of A entered τ (the pieces come from
    /// τ's entry funnels). Euclidean: dist(τ, A's triangle) > c strictly; every point of the
    /// offset of ∂A by c is within c of A (A is convex, each offset point lies at distance c
    /// along an outward normal of ∂A), so none lies in the closed τ; and the offset, the only
    /// step that may fail, does not depend on τ (it is also built for A's own triangle).
    pub fn level_set_is_empty(&self, tau: usize, c2: &crate::geodesic::Bound2) -> bool {
        self.beyond_on(tau, c2, true)
    }

    /// τ is not A's triangle and, geodesically, no funnel entered τ; in the Euclidean metric
    /// dist(τ, A's triangle)² >= c² (> c² when `strict`).
    fn beyond_on(&self, tau: usize, c2: &crate::geodesic::Bound2, strict: bool) -> bool {
        let Some(tv) = self.triangles.get(tau) else {
            return false;
        };
        if tau == self.atom.triangle {
            return false;
        }
        match self.metric {
            crate::geodesic::Metric::Geodesic => {
                self.segments.iter().all(|s| s.entry[tau].is_none())
            }
            crate::geodesic::Metric::Euclidean => {
                let here = tv.map(|v| &self.points[v as usize]);
                let a = &self.atom.t;
                let (tb, ab) = (
                    self.points.triangle_box(*tv),
                    self.points.triangle_box(self.triangles[self.atom.triangle]),
                );
                let gap = tb.gap2_lower(&ab);
                if gap > c2.hi || (!strict && gap >= c2.hi) {
                    return true;
                }
                // A's own box (∂A's pieces', `proofs/double-filters.md`) is often far smaller
                // than its triangle's: a gap above c² puts all of τ farther than c from A.
                if self
                    .atom
                    .pieces_f64()
                    .is_some_and(|b| tb.gap2_lower(&b.hull) > c2.hi)
                {
                    return true;
                }
                // The nine edge pairs, each by certified double bounds first (the screen of
                // `DistanceField::beyond_on`), exactly only where they straddle c².
                let f = |q: &QPoint| [enclose_f64(&q[0]), enclose_f64(&q[1])];
                let hf = tv.map(|v| self.points.enc[v as usize]);
                let af = a.each_ref().map(f);
                (0..3).all(|i| {
                    (0..3).all(|j| {
                        let (u, v) = (i, (i + 1) % 3);
                        let (w, z) = (j, (j + 1) % 3);
                        let (lo, hi) =
                            crate::geom::bounds::segment_segment(hf[u], hf[v], af[w], af[z]);
                        if lo > c2.hi {
                            return true;
                        }
                        if hi < c2.lo {
                            return false;
                        }
                        let d2 = seg_seg_dist2(here[u], here[v], &a[w], &a[z]);
                        if strict {
                            *d2.get() > c2.value
                        } else {
                            *d2.get() >= c2.value
                        }
                    })
                })
            }
        }
    }

    /// δ_A at p in triangle τ, given whether p lies in A's closed triangle.
    fn distance_located(&self, p: &QPoint, tau: usize, in_t: bool) -> Option<AtomDistance> {
        if self.metric == crate::geodesic::Metric::Euclidean || in_t {
            let (d2, _) = self.atom.nearest(p)?;
            return Some(if d2.is_zero() {
                AtomDistance::Inside
            } else {
                AtomDistance::Outside(sqrt_real(&d2))
            });
        }
        Some(match self.best_site(tau, p) {
            Some((v, ..))
                if !self.cut[tau]
                    || self
                        .bound
                        .as_ref()
                        .is_none_or(|r| v < Real::from_sqrt_sum(r)) =>
            {
                AtomDistance::Outside(v)
            }
            Some(_) => AtomDistance::AtLeastBound,
            None if self.cut[tau] => AtomDistance::AtLeastBound,
            None => AtomDistance::Unreachable,
        })
    }

    /// A shortest path from p to A: p, its bends (vertices of P) and the point of A where it
    /// ends. `None` outside P or when A is out of reach (or past the bound).
    pub fn shortest_path(&self, p: &QPoint) -> Option<Vec<RootPoint>> {
        let tau = self.locate(p)?;
        let mut path = vec![RootPoint::from_rational(p)];
        if self.metric == crate::geodesic::Metric::Euclidean || self.in_t(p) {
            let (d2, q) = self.atom.nearest(p)?;
            if !d2.is_zero() {
                path.push(q);
            }
            return Some(path);
        }
        let (_, s, mut site) = self.best_site(tau, p)?;
        let arena = &self.segments[s].arena;
        let mut last = p.clone();
        loop {
            match &arena[site as usize].kind {
                ASite::Point { c, .. } => {
                    if *c != last {
                        path.push(RootPoint::from_rational(c));
                        last = c.clone();
                    }
                }
                ASite::Atom => {
                    let (d2, q) = self.atom.nearest(&last)?;
                    if !d2.is_zero() {
                        path.push(q);
                    }
                    break;
                }
            }
            site = arena[site as usize].parent?;
        }
        Some(path)
    }
}

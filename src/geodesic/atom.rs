//! Distance fields of type-2 atoms (`verdict-design.md` §1.4): a compact convex set
//! `A = t ∩ ⋂_k {φ_k <= c_k}` inside one triangle t, where each φ_k is the geodesic field of
//! one convex P_R piece of a co-coverer and c_k its d_M. A set B_t is a finite union of such
//! atoms (distributing the co-coverers' minimum over their pieces, L4), and the closure of
//! the open set `t ∩ ⋂ {φ_k < c_k}` is the atom whenever that open set is non-empty.
//!
//! **Inside t** δ_A is the Euclidean distance to A (t is convex). It is found without building
//! A's boundary: the nearest point of A is p itself, the projection of p onto a supporting
//! curve of some feature (a level circle or level line of a site of some φ_k, or an edge line
//! of t), or a point where two such curves meet (or a curve meets one of its funnel's rays).
//! Every candidate is a [`RootPoint`]; those in A are kept by exact tests (orientations and
//! one circle or line side each, all `OneRoot` signs), and the nearest kept one is the
//! projection: every kept candidate is a point of A, and the true projection is a candidate.
//!
//! **Outside t** the shortest path to A leaves t through one of its diagonals e. Beyond e the
//! field is a funnel like a segment source's ([`super::funnel`]), with the line site replaced by
//! the atom site (value δ_A Euclidean, seen straight through e) and rays from a vertex x away
//! from its projection on A (directions with `RootPoint` coordinates). Point sites carry
//! weights `g = dist(x, A)`, square roots of `OneRoot`s: values and comparisons are on the
//! `Real` rung, where signs are exact.

use super::funnel::{dist2, dist2_nn, dot, Ray, SiteKind};
use super::{closest_on_segment, DistanceField, Vertices};
use crate::exact::rational::{self as rat, enclose_f64};
use crate::exact::{NonNegative, OneRoot, Rational, Real, Sign, SqrtSum};
use crate::geom::curve::{Circle, QPoint, RootPoint};
pub(crate) use crate::geom::intersect::lines::{meet, Curve, K1Line};
use crate::geom::intersect::segments::segment_segment;
use crate::geom::Triangulation;
use std::cmp::Ordering;
use std::sync::Arc;

mod field;
mod screens;

use screens::{corner_dist2_f64, curve_dist2_lower, misses_box_f64, outside_f64, PiecesF64};

fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

/// A site's closed sublevel set `{value <= c}` (the constraint's level), built once per
/// constraint: every containment test of [`Local::side`] reads it.
#[derive(Clone, Debug)]
pub(super) enum Level {
    /// Nowhere: a point site whose weight exceeds c, or a degenerate line site.
    Empty,
    /// The closed disc about a point site, radius `c − g` (0: the site alone, no curve).
    Disc(Circle),
    /// A line site's half-plane `n·q <= k`.
    Below(K1Line),
    /// Euclidean: the strip `|n·q − k|/|n| <= c` about the line of a boundary segment of the
    /// source, on both sides (t may straddle that line; its slab is cut out by the rays), as
    /// two half-planes.
    Strip(Box<[K1Line; 2]>),
}

/// One sublevel constraint `φ_k <= c_k` restricted to t: the entry funnels of φ_k's segment
/// sources on t (geodesic), or per boundary segment of the source its Voronoi pieces
/// [end, strip, end] cut by the perpendiculars at its ends (Euclidean: φ_k is then the
/// minimum over them of the distance to the segment), as (rays, sites in funnel order).
#[derive(Clone, Debug)]
pub(super) struct Local {
    /// t lies in φ_k's source (the constraint holds on all of t).
    inside: bool,
    funnels: Vec<(Vec<Ray>, Vec<Level>)>,
}

impl Level {
    /// The strip's two level lines at c, each with the constraint's inside on its negative
    /// side: `n·q <= k + c|n|` and `−n·q <= −k + c|n|`.
    fn strip(n: &QPoint, k: &Rational, c: &SqrtSum) -> Level {
        let n2 = &n[0] * &n[0] + &n[1] * &n[1];
        let Ok(norm) = SqrtSum::sqrt(&n2) else {
            return Level::Empty;
        };
        let off = c * &norm;
        Level::Strip(Box::new([
            K1Line {
                n: n.clone(),
                k: k1(k) + &off,
            },
            K1Line {
                n: [-&n[0], -&n[1]],
                k: k1(&-k) + &off,
            },
        ]))
    }

    /// A funnel site's sublevel set at c.
    fn of_site(kind: &SiteKind, c: &SqrtSum) -> Level {
        match kind {
            SiteKind::Point { c: centre, g, .. } => {
                let rho = c - g;
                if rho.sign() == Sign::Negative {
                    Level::Empty
                } else {
                    Level::Disc(Circle {
                        center: centre.clone(),
                        radius: rho,
                    })
                }
            }
            SiteKind::Line { n, .. } => kind
                .line_level(c)
                .map_or(Level::Empty, |k| Level::Below(K1Line { n: n.clone(), k })),
        }
    }

    /// The sign of `value(q) − c` (the side of the set's boundary q is on).
    fn side(&self, q: &RootPoint) -> Sign {
        match self {
            Level::Empty => Sign::Positive,
            Level::Disc(circle) => q.side_of_circle(circle),
            Level::Below(l) => line_value(l, q).sign(),
            Level::Strip(lines) => line_value(&lines[0], q)
                .sign()
                .max(line_value(&lines[1], q).sign()),
        }
    }

    /// The set's boundary curves.
    fn curves(&self) -> Vec<Curve> {
        match self {
            Level::Empty => Vec::new(),
            Level::Disc(circle) => Circle::new(circle.center.clone(), circle.radius.clone())
                .map(Curve::Circle)
                .into_iter()
                .collect(),
            Level::Below(l) => vec![Curve::Line(l.clone())],
            Level::Strip(lines) => lines.iter().cloned().map(Curve::Line).collect(),
        }
    }
}

/// One sublevel constraint of an atom: the field of one convex piece and its level.
pub struct AtomConstraint<'a> {
    pub field: &'a DistanceField,
    pub c: &'a SqrtSum,
}

/// A compact convex atom inside triangle t, ready for exact distance queries.
#[derive(Clone, Debug)]
pub struct Atom {
    pub triangle: usize,
    /// Where the constraints come from (set by the builder; for the law, (co-coverer guard,
    /// convex piece of its demand) per constraint).
    pub sources: Vec<(usize, usize)>,
    pub(super) t: [QPoint; 3],
    pub(super) constraints: Vec<Local>,
    pub(super) curves: Vec<Curve>,
    /// Per curve: the constraint whose level set it supports, `None` for t's edges.
    pub(super) owners: Vec<Option<usize>>,
    /// Candidate points independent of the query: t's vertices and the pairwise meeting
    /// points of the curves that lie in A.
    pub(super) corners: Vec<RootPoint>,
    /// ∂A's pieces in certified double boxes, built on first use by [`Atom::side`]'s filters.
    pieces_f64: std::cell::OnceCell<Option<PiecesF64>>,
    /// ∂A walked once ([`Atom::boundary`]): the offsets, their lines, pairs and the filters
    /// all start from it.
    pub(super) walked: std::cell::OnceCell<Option<Vec<super::atom_level::BPiece>>>,
}

/// Does the ray (rational origin and direction) put q on its right (Negative), left or on it?
/// The `behind` rule of [`Ray`] applies to points on the line behind the origin.
pub(super) fn ray_side(r: &Ray, q: &RootPoint) -> Sign {
    match q.orient_dir(&r.origin, &r.dir) {
        Sign::Zero => {
            let k0 = -(&r.origin[0] * &r.dir[0] + &r.origin[1] * &r.dir[1]);
            if q.linear(&k0, &r.dir[0], &r.dir[1]).sign() == Sign::Negative {
                r.behind
            } else {
                Sign::Zero
            }
        }
        s => s,
    }
}

/// `|q − p|²` for a rational p: a `OneRoot` with q's radicand.
pub(super) fn dist2_root(q: &RootPoint, p: &QPoint) -> OneRoot {
    let ux = &q.ax - &k1(&p[0]);
    let uy = &q.ay - &k1(&p[1]);
    let a = &ux * &ux + &uy * &uy + &(&q.bx * &q.bx + &q.by * &q.by) * &q.gamma;
    let b = (&ux * &q.bx + &uy * &q.by).mul_rational(&Rational::from_integer(2.into()));
    q.in_radicand(a, b)
}

/// `n·q − k` as a `OneRoot`.
pub(super) fn line_value(l: &K1Line, q: &RootPoint) -> OneRoot {
    let a = q.ax.mul_rational(&l.n[0]) + q.ay.mul_rational(&l.n[1]) - &l.k;
    let b = q.bx.mul_rational(&l.n[0]) + q.by.mul_rational(&l.n[1]);
    q.in_radicand(a, b)
}

fn line_through(a: &QPoint, dir: &QPoint) -> K1Line {
    let n = [-dir[1].clone(), dir[0].clone()];
    let k = k1(&(&n[0] * &a[0] + &n[1] * &a[1]));
    K1Line { n, k }
}

/// The point of the curve nearest to the rational p (None when every point is: p the centre).
fn project(curve: &Curve, p: &QPoint) -> Option<RootPoint> {
    match curve {
        Curve::Line(l) => {
            let n2 = dot(&l.n, &l.n);
            if n2 == zero() {
                return None;
            }
            let lambda = (k1(&dot(&l.n, p)) - &l.k).mul_rational(&n2.recip());
            Some(RootPoint::from_k1(
                k1(&p[0]) - lambda.mul_rational(&l.n[0]),
                k1(&p[1]) - lambda.mul_rational(&l.n[1]),
            ))
        }
        Curve::Circle(c) => {
            let d2 = dist2(p, &c.center);
            if d2 == zero() {
                return None;
            }
            // c + ρ (p − c)/|p − c|, and 1/|p − c| = √d2 / d2.
            let s = (&c.radius * &SqrtSum::sqrt(&d2).ok()?).mul_rational(&d2.recip());
            Some(RootPoint::from_k1(
                k1(&c.center[0]) + s.mul_rational(&rat::sub(&p[0], &c.center[0])),
                k1(&c.center[1]) + s.mul_rational(&rat::sub(&p[1], &c.center[1])),
            ))
        }
    }
}

impl Local {
    fn of(field: &DistanceField, t: usize, c: &SqrtSum) -> Local {
        // Invariant: A's triangle t is one of the field's triangulation (`Atom::new` takes it
        // from the same one); a t beyond it would be no part of D either.
        let inside = field.in_source.get(t).copied().unwrap_or(false);
        let mut funnels = Vec::new();
        if !inside && field.metric == super::Metric::Euclidean {
            // A boundary segment farther than c from all of the closed t (certified box gap,
            // as in `level::regions_for_level`): its three sites exceed c on t, so its funnel
            // never decides the side (the least sign over funnels) nor adds a curve meeting t.
            let (_, c_hi) = c.enclose_f64();
            let c2_hi = (c_hi * c_hi).next_up();
            let here = field
                .triangles
                .get(t)
                .map(|&tv| field.points.triangle_box(tv));
            for (&[u, v], bx) in field.boundary.iter().zip(&field.boundary_box) {
                if here.is_some_and(|h| h.gap2_lower(bx) > c2_hi) {
                    continue;
                }
                let (a, b) = (field.points[u].clone(), field.points[v].clone());
                let d = [&b[0] - &a[0], &b[1] - &a[1]];
                let n = [-d[1].clone(), d[0].clone()];
                let k = &n[0] * &a[0] + &n[1] * &a[1];
                // Perpendiculars at a and b, directed along n: b lies on the right of the
                // first (cross(n, d) = −|d|² < 0), so the sites run [a, strip, b]. On the
                // lines themselves either neighbour gives the same value.
                let ray = |o: &QPoint| Ray {
                    origin: o.clone(),
                    dir: n.clone(),
                    behind: Sign::Negative,
                };
                let point = |vertex: usize, centre: QPoint| {
                    let site = SiteKind::Point {
                        vertex,
                        c: centre,
                        g: SqrtSum::zero(),
                    };
                    Level::of_site(&site, c)
                };
                let strip = Level::strip(&n, &k, c);
                funnels.push((
                    vec![ray(&a), ray(&b)],
                    vec![point(u, a), strip, point(v, b)],
                ));
            }
        } else if !inside {
            for seg in &field.segments {
                let Some(f) = seg.entry.get(t).and_then(|e| e.as_ref()) else {
                    continue;
                };
                let kinds = f
                    .sites
                    .iter()
                    .map(|&s| Level::of_site(&seg.arena[s as usize].kind, c))
                    .collect();
                funnels.push((f.rays.clone(), kinds));
            }
        }
        Local { inside, funnels }
    }

    /// The sign of φ_k(q) − c_k, for a point q of t.
    pub(super) fn side(&self, q: &RootPoint) -> Sign {
        self.side_on(q, |_, _| false)
    }

    /// [`Local::side`] for a point q known to lie on the one boundary curve of the sublevel
    /// set of site s in funnel f whenever `on(f, s)`: that site's sign is then 0 without a
    /// test.
    fn side_on(&self, q: &RootPoint, on: impl Fn(usize, usize) -> bool) -> Sign {
        if self.inside {
            return Sign::Negative;
        }
        let mut best = Sign::Positive; // unreached: φ_k = ∞
        for (f, (rays, levels)) in self.funnels.iter().enumerate() {
            let i = rays.partition_point(|r| ray_side(r, q) == Sign::Negative);
            let s = i.min(levels.len() - 1);
            best = best.min(if on(f, s) {
                Sign::Zero
            } else {
                levels[s].side(q)
            });
        }
        best
    }

    /// φ_k(q) <= c_k, for a point q of t.
    fn contains(&self, q: &RootPoint) -> bool {
        self.side(q) != Sign::Positive
    }

    /// Per funnel: the supporting curves of the constraint's level set in t, each with its
    /// site's index when it is that site's only boundary curve (a disc or a half-plane, not
    /// a strip), and the rays' lines.
    #[allow(clippy::type_complexity)]
    fn curves(&self) -> Vec<(Vec<(Curve, Option<usize>)>, Vec<Curve>)> {
        let mut per_funnel = Vec::new();
        for (rays, levels) in &self.funnels {
            let own = levels
                .iter()
                .enumerate()
                .flat_map(|(s, level)| {
                    let single = matches!(level, Level::Disc(_) | Level::Below(_)).then_some(s);
                    level.curves().into_iter().map(move |c| (c, single))
                })
                .collect();
            let ray_lines = rays
                .iter()
                .map(|r| Curve::Line(line_through(&r.origin, &r.dir)))
                .collect();
            per_funnel.push((own, ray_lines));
        }
        per_funnel
    }
}

impl Atom {
    /// The atom `t ∩ ⋂ {φ_k <= c_k}` (the caller has established that `int t ∩ ⋂ {φ_k < c_k}`
    /// is non-empty, so this is its closure).
    pub fn new(
        vertices: &Vertices,
        tri: &Triangulation,
        t: usize,
        cons: &[AtomConstraint],
    ) -> Atom {
        let tv = tri.triangles()[t];
        let pts = tv.map(|v| vertices[v as usize].clone());
        let constraints: Vec<Local> = cons.iter().map(|k| Local::of(k.field, t, k.c)).collect();
        let mut curves: Vec<Curve> = (0..3)
            .map(|i| {
                let (a, b) = (&pts[i], &pts[(i + 1) % 3]);
                line_through(a, &[&b[0] - &a[0], &b[1] - &a[1]])
            })
            .map(Curve::Line)
            .collect();
        let mut owners: Vec<Option<usize>> = vec![None; 3];
        // Each candidate with the curves it was built on (indices into `curves`; `NO_CURVE`
        // for a ray's line): its sign there is 0 by construction, so `contains_on` skips
        // those tests. Vertex i lies on edges i and i + 2.
        const NO_CURVE: usize = usize::MAX;
        let mut candidates: Vec<(RootPoint, [usize; 2])> = pts
            .iter()
            .enumerate()
            .map(|(i, p)| (RootPoint::from_rational(p), [i, (i + 2) % 3]))
            .collect();
        // Per curve, (constraint, funnel, site) when it is that site's only level curve.
        let mut site_of: Vec<Option<(usize, usize, usize)>> = vec![None; 3];
        // A corner is a point of t: a curve that certainly misses t's box meets nothing there
        // (most level curves of far sites do), so its meets are not built.
        let t_box = [0, 1].map(|k| {
            pts.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                    let (a, b) = enclose_f64(&p[k]);
                    (l.min(a), h.max(b))
                })
        });
        let mut live = vec![true; 3];
        for (k, local) in constraints.iter().enumerate() {
            // Where a site's level curve passes into the next region (a tangent junction).
            for (f, (own, rays)) in local.curves().into_iter().enumerate() {
                for (a, s) in own {
                    let (index, is_live) = (curves.len(), !misses_box_f64(&a, t_box));
                    if is_live {
                        for r in rays.iter().filter(|r| !misses_box_f64(r, t_box)) {
                            candidates
                                .extend(meet(&a, r).into_iter().map(|q| (q, [index, NO_CURVE])));
                        }
                    }
                    curves.push(a);
                    owners.push(Some(k));
                    live.push(is_live);
                    site_of.push(s.map(|s| (k, f, s)));
                }
            }
        }
        for i in (0..curves.len()).filter(|&i| live[i]) {
            for j in (i + 1..curves.len()).filter(|&j| live[j]) {
                candidates.extend(
                    meet(&curves[i], &curves[j])
                        .into_iter()
                        .map(|q| (q, [i, j])),
                );
            }
        }
        let mut atom = Atom {
            triangle: t,
            sources: Vec::new(),
            t: pts,
            constraints,
            curves,
            owners,
            corners: Vec::new(),
            pieces_f64: std::cell::OnceCell::new(),
            walked: std::cell::OnceCell::new(),
        };
        // A candidate whose enclosure is certainly outside t is not in A; the rest are
        // decided exactly.
        let corners = candidates
            .into_iter()
            .filter(|(q, on)| {
                let (x, y) = q.enclosure_f64();
                !outside_f64(&atom.t, [x, y]) && atom.contains_on(q, on, &site_of)
            })
            .map(|(q, _)| q)
            .collect();
        atom.corners = corners;
        atom
    }

    /// Sanity check (in the manner of spade's): the corners are exactly those of the plain
    /// construction, every candidate meet built and kept by the full exact
    /// [`Atom::contains`], in the same order. `Atom::new`'s shortcuts (curves missing t's
    /// box, candidates certainly outside t, signs zero by construction) must not change them.
    #[doc(hidden)]
    pub fn check_corners(&self) -> Result<(), String> {
        let mut candidates: Vec<RootPoint> = self.t.iter().map(RootPoint::from_rational).collect();
        for local in &self.constraints {
            for (own, rays) in local.curves() {
                for (a, _) in &own {
                    for r in &rays {
                        candidates.extend(meet(a, r));
                    }
                }
            }
        }
        for i in 0..self.curves.len() {
            for j in i + 1..self.curves.len() {
                candidates.extend(meet(&self.curves[i], &self.curves[j]));
            }
        }
        let plain: Vec<RootPoint> = candidates
            .into_iter()
            .filter(|q| self.contains(q))
            .collect();
        if plain.len() != self.corners.len() {
            return Err(format!(
                "atom in triangle {}: {} corners, the plain construction has {}",
                self.triangle,
                self.corners.len(),
                plain.len()
            ));
        }
        match plain
            .iter()
            .zip(&self.corners)
            .position(|(a, b)| !a.same_point(b))
        {
            Some(i) => Err(format!(
                "atom in triangle {}: corner {i} differs from the plain construction's",
                self.triangle
            )),
            None => Ok(()),
        }
    }

    /// q ∈ A (closed).
    pub fn contains(&self, q: &RootPoint) -> bool {
        (0..3).all(|i| q.orient(&self.t[i], &self.t[(i + 1) % 3]) != Sign::Negative)
            && self.constraints.iter().all(|k| k.contains(q))
    }

    /// [`Atom::contains`] for a point built on the curves `on` (indices into `curves`; t's
    /// edges are 0, 1, 2), whose sign on each of them is 0 by construction: an edge's
    /// orientation and the sign of a site whose only level curve it is (`site_of`:
    /// constraint, funnel, site) are not tested.
    fn contains_on(
        &self,
        q: &RootPoint,
        on: &[usize; 2],
        site_of: &[Option<(usize, usize, usize)>],
    ) -> bool {
        (0..3).all(|i| {
            on.contains(&i) || q.orient(&self.t[i], &self.t[(i + 1) % 3]) != Sign::Negative
        }) && self.constraints.iter().enumerate().all(|(k, local)| {
            let built_on = |f: usize, s: usize| {
                on.iter()
                    .any(|&c| site_of.get(c).copied().flatten() == Some((k, f, s)))
            };
            local.side_on(q, built_on) != Sign::Positive
        })
    }

    /// `dist(p, A)²` (Euclidean) and the nearest point of A; `None` only if A has no
    /// candidate point, which a non-empty atom always has.
    pub fn nearest(&self, p: &QPoint) -> Option<(OneRoot, RootPoint)> {
        let here = RootPoint::from_rational(p);
        if self.contains(&here) {
            return Some((OneRoot::from_rational(zero()), here));
        }
        // Every corner is a point of A, so the least certified upper bound `u` of a corner's
        // dist² bounds the minimum; a candidate whose certified lower bound exceeds `u` is
        // strictly farther than that corner and cannot be the (first) nearest: skipping it
        // changes nothing but the time (exact projections and distances dominated here).
        // The bounds are finite and not NaN (`sq_lower`, `curve_dist2_lower`), u may be ∞.
        let (px, py) = (enclose_f64(&p[0]), enclose_f64(&p[1]));
        let corner_bounds: Vec<(f64, f64)> = self
            .corners
            .iter()
            .map(|q| corner_dist2_f64(q, px, py))
            .collect();
        let u = corner_bounds
            .iter()
            .map(|b| b.1)
            .filter(|h| h.is_finite())
            .fold(f64::INFINITY, f64::min);
        let projections = self
            .curves
            .iter()
            .filter(|c| curve_dist2_lower(c, px, py) <= u)
            .filter_map(|c| project(c, p))
            .filter(|q| self.contains(q));
        let corners = self
            .corners
            .iter()
            .zip(&corner_bounds)
            .filter(|(_, b)| b.0 <= u)
            .map(|(q, _)| q.clone());
        let mut best: Option<(OneRoot, RootPoint)> = None;
        for q in projections.chain(corners) {
            let d = dist2_root(&q, p);
            if best
                .as_ref()
                .is_none_or(|(b, _)| d.cmp_exact(b) == Ordering::Less)
            {
                best = Some((d, q));
            }
        }
        best
    }

    /// Is q a corner of A: a point of A where two of its boundary curves meet (a vertex of t,
    /// a point of an edge of t on a constraint's level set, or a point on the level sets of
    /// two constraints)?
    pub fn is_corner(&self, q: &RootPoint) -> bool {
        if !self.contains(q) {
            return false;
        }
        let edges = (0..3)
            .filter(|&i| q.orient(&self.t[i], &self.t[(i + 1) % 3]) == Sign::Zero)
            .count();
        let tight = self
            .constraints
            .iter()
            .filter(|k| k.side(q) == Sign::Zero)
            .count();
        edges + tight >= 2
    }

    /// The corners of A ([`Atom::is_corner`]) without repeats, in counter-clockwise order
    /// (ordered by angle around their mean in doubles, a presentation order only). Between
    /// consecutive corners A's boundary follows one edge of t or one constraint's level set.
    pub fn vertices(&self) -> Vec<RootPoint> {
        let mut out: Vec<RootPoint> = Vec::new();
        for q in &self.corners {
            if self.is_corner(q) && !out.iter().any(|o| o.same_point(q)) {
                out.push(q.clone());
            }
        }
        let f: Vec<(f64, f64)> = out
            .iter()
            .map(|p| (p.x().to_f64_approx(), p.y().to_f64_approx()))
            .collect();
        let n = f.len().max(1) as f64;
        let (mx, my) = (
            f.iter().map(|p| p.0).sum::<f64>() / n,
            f.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let mut idx: Vec<usize> = (0..out.len()).collect();
        idx.sort_by(|&a, &b| {
            let ang = |i: usize| (f[i].1 - my).atan2(f[i].0 - mx);
            ang(a).total_cmp(&ang(b))
        });
        idx.into_iter().map(|i| out[i].clone()).collect()
    }
    /// How many sublevel constraints cut it.
    pub fn constraint_count(&self) -> usize {
        self.constraints.len()
    }
}

/// A site of an atom funnel.
#[derive(Clone, Debug)]
pub(super) enum ASite {
    /// `|p − c| + g`, a vertex of P with `g = δ_A(c)`.
    Point { c: QPoint, g: Real },
    /// δ_A Euclidean, A seen straight through the funnel's diagonals.
    Atom,
}

#[derive(Clone, Debug)]
pub(super) struct ANode {
    pub(super) kind: ASite,
    pub(super) parent: Option<u32>,
}

/// A ray `origin + s·dir` with a rational origin (a vertex) and a direction with `RootPoint`
/// coordinates.
#[derive(Clone, Debug)]
pub(super) struct ARay {
    pub(super) origin: QPoint,
    pub(super) dir: RootPoint,
    pub(super) behind: Sign,
}

impl ARay {
    pub(super) fn side(&self, p: &QPoint) -> Sign {
        // cross(dir, p − o) = dir_x (p_y − o_y) − dir_y (p_x − o_x).
        let (wx, wy) = (&p[0] - &self.origin[0], &p[1] - &self.origin[1]);
        match self.dir.linear(&zero(), &wy, &-&wx).sign() {
            Sign::Zero if self.dir.linear(&zero(), &wx, &wy).sign() == Sign::Negative => {
                self.behind
            }
            s => s,
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct AFunnel {
    pub(super) sites: Vec<u32>,
    pub(super) rays: Vec<ARay>,
}

impl AFunnel {
    fn locate(&self, p: &QPoint) -> usize {
        self.rays.partition_point(|r| r.side(p) == Sign::Negative)
    }
}

#[derive(Clone, Debug)]
pub(super) struct AtomSegment {
    pub(super) arena: Vec<ANode>,
    pub(super) entry: Vec<Option<AFunnel>>,
}

/// p against an atom A and a level c ([`Atom::side`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtomSide {
    /// p ∈ A (δ_A = 0).
    Inside,
    /// 0 < dist(p, A) < c.
    Below,
    /// dist(p, A) >= c.
    NotBelow,
}

/// δ_A(p) at a rational point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AtomDistance {
    Inside,
    Outside(Real),
    AtLeastBound,
    Unreachable,
}

/// The field `δ_A = dist(·, A)` of one atom, geodesic or Euclidean.
#[derive(Clone, Debug)]
pub struct AtomField {
    pub atom: Atom,
    pub(super) metric: super::Metric,
    pub(super) points: Arc<Vertices>,
    pub(super) triangles: Arc<super::TriangleIndex>,
    pub(super) segments: Vec<AtomSegment>,
    pub(super) bound: Option<SqrtSum>,
    pub(super) cut: Vec<bool>,
    /// `∂(A ⊕ disc(c))` for one c, shared by every triangle's level set.
    pub(super) offsets: std::sync::OnceLock<(SqrtSum, Option<Vec<super::atom_level::OPiece>>)>,
}

fn root_minus(q: &RootPoint, p: &QPoint) -> RootPoint {
    RootPoint {
        ax: &q.ax - &k1(&p[0]),
        ay: &q.ay - &k1(&p[1]),
        bx: q.bx.clone(),
        by: q.by.clone(),
        gamma: q.gamma.clone(),
    }
}

fn negate(q: &RootPoint) -> RootPoint {
    RootPoint {
        ax: -&q.ax,
        ay: -&q.ay,
        bx: -&q.bx,
        by: -&q.by,
        gamma: q.gamma.clone(),
    }
}

/// `√x` for a squared distance x (a `dist2_root` or `Atom::nearest` value, `|q − p|²` of a
/// point with coordinates in K1(√γ), so ≥ 0 exactly).
pub(super) fn sqrt_real(x: &OneRoot) -> Real {
    // Invariant: x ≥ 0 (a squared distance, above), and `Real::sqrt` refuses only an exactly
    // negative radicand, its sign being decided exactly.
    Real::from_one_root(x)
        .sqrt()
        .unwrap_or_else(|_| Real::zero())
}

/// The squared Euclidean distance between two closed segments (rational).
fn seg_seg_dist2(a: &QPoint, b: &QPoint, c: &QPoint, d: &QPoint) -> NonNegative {
    use crate::geom::curve::SegmentSegment;
    match segment_segment(a, b, c, d) {
        SegmentSegment::NoIntersect => dist2_nn(a, &closest_on_segment(a, c, d))
            .min(dist2_nn(b, &closest_on_segment(b, c, d)))
            .min(dist2_nn(c, &closest_on_segment(c, a, b)))
            .min(dist2_nn(d, &closest_on_segment(d, a, b))),
        _ => NonNegative::zero(),
    }
}

//! Distance fields `δ(p) = dist(p, D)` from a closed source set D made of triangles of the
//! triangulation (the P_R pieces of SPEC §5, or whole triangles under `--type2 triangle`), in
//! the geodesic metric (shortest paths inside P, the default) or the Euclidean one.
//!
//! Geodesic: by the cut lemma (`verdict-design.md` L1), a point outside D first meets D on a
//! diagonal of D's boundary, so `δ = min over those diagonals e of dist(p, e)` taken inside the
//! component beyond e. Each such segment source is propagated through the dual tree by funnels
//! ([`funnel`]); a triangle's entry funnel locates a rational point by rational orientation
//! tests and evaluates δ there as a `SqrtSum`, exactly. The chain of parent sites is the
//! shortest path, with rational bends at reflex vertices and a rational foot on e.
//!
//! Euclidean: the minimum over D's boundary segments of the point-segment distance (one square
//! root of a rational).

pub mod atom;
pub mod atom_dist;
pub mod atom_level;
pub mod atom_pair;
pub mod funnel;
pub mod level;
pub mod pair;
pub mod path;

mod boxes;
mod euclidean;
mod segments;

use crate::exact::predicates::orient2d_rational;
use crate::exact::rational::enclose_f64;
use crate::exact::{Rational, Sign, SqrtSum};
use crate::geom::bounds;
use crate::geom::curve::QPoint;
use crate::geom::triangulation::NONE;
use crate::geom::{Polygon, Triangulation};
use funnel::{dot, sub, Funnel, Site, SiteKind};
use std::sync::Arc;

use boxes::SegmentGrid;
pub(crate) use boxes::{box_corners, Box2};
use segments::segment_distance_exact;
pub(crate) use segments::within_segment_f64;
pub use segments::{closest_on_segment, point_segment_dist2};

/// P's vertices in input coordinates with certified double enclosures, shared by fields.
#[derive(Clone, Debug)]
pub struct Vertices {
    pts: Vec<QPoint>,
    enc: Vec<[(f64, f64); 2]>,
    /// The point-location index of the first triangle list handed to a field (P's
    /// triangulation: every field of a scene shares it).
    index: std::sync::OnceLock<Arc<TriangleIndex>>,
}

/// A triangle list with a uniform grid over the triangles' certified boxes, for point
/// location: a triangle holding p has p in its box, so it is among the grid's candidates
/// for p's enclosure, and the candidates come in index order. Derefs to the list.
#[derive(Debug)]
pub(crate) struct TriangleIndex {
    list: Vec<[u32; 3]>,
    /// `None` when the boxes are not finite (then every triangle is a candidate).
    grid: Option<SegmentGrid>,
}

impl std::ops::Deref for TriangleIndex {
    type Target = [[u32; 3]];
    fn deref(&self) -> &[[u32; 3]] {
        &self.list
    }
}

impl TriangleIndex {
    fn new(points: &Vertices, list: &[[u32; 3]]) -> TriangleIndex {
        let boxes: Vec<Box2> = list.iter().map(|&t| points.triangle_box(t)).collect();
        let grid = boxes
            .iter()
            .copied()
            .reduce(|a, b| a.union(&b))
            .and_then(|hull| SegmentGrid::new(&boxes, &hull, 0.0));
        TriangleIndex {
            list: list.to_vec(),
            grid,
        }
    }

    /// The triangles whose box may hold a point of the enclosure `pe`, ascending.
    fn candidates(&self, pe: &[(f64, f64); 2]) -> Vec<u32> {
        match &self.grid {
            Some(g) => g.candidates(&Box2::from_intervals(*pe)),
            None => (0..self.list.len() as u32).collect(),
        }
    }

    /// The first closed triangle of the list holding p, or `None` outside P.
    pub(crate) fn locate(&self, points: &Vertices, p: &QPoint) -> Option<usize> {
        let pe = [enclose_f64(&p[0]), enclose_f64(&p[1])];
        self.candidates(&pe)
            .into_iter()
            .map(|t| t as usize)
            .find(|&t| points.in_triangle(self.list[t], p, &pe))
    }

    /// Does a closed triangle t with `keep(t)` hold p?
    pub(crate) fn any_holding(
        &self,
        points: &Vertices,
        p: &QPoint,
        keep: impl Fn(usize) -> bool,
    ) -> bool {
        let pe = [enclose_f64(&p[0]), enclose_f64(&p[1])];
        self.candidates(&pe)
            .into_iter()
            .map(|t| t as usize)
            .any(|t| keep(t) && points.in_triangle(self.list[t], p, &pe))
    }
}

impl Vertices {
    pub fn of(poly: &Polygon) -> Arc<Vertices> {
        let pts: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let enc = pts
            .iter()
            .map(|p| [enclose_f64(&p[0]), enclose_f64(&p[1])])
            .collect();
        Arc::new(Vertices {
            pts,
            enc,
            index: std::sync::OnceLock::new(),
        })
    }

    /// The point-location index of `list`: the shared one when `list` is the list it was
    /// built for (checked, once per field), else a new one.
    pub(crate) fn triangle_index(&self, list: &[[u32; 3]]) -> Arc<TriangleIndex> {
        let shared = self
            .index
            .get_or_init(|| Arc::new(TriangleIndex::new(self, list)));
        if shared.list == list {
            Arc::clone(shared)
        } else {
            Arc::new(TriangleIndex::new(self, list))
        }
    }

    /// The number of polygon vertices.
    pub fn len(&self) -> usize {
        self.pts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pts.is_empty()
    }

    /// Is p in the closed counter-clockwise triangle t? Certified double intervals first.
    fn in_triangle(&self, t: [u32; 3], p: &QPoint, pe: &[(f64, f64); 2]) -> bool {
        let side = |a: usize, b: usize| -> bool {
            match crate::exact::predicates::orient2d_enclosed(&self.enc[a], &self.enc[b], pe) {
                Some(s) => s != Sign::Negative,
                None => orient2d_rational(&self.pts[a], &self.pts[b], p) != Sign::Negative,
            }
        };
        let [a, b, c] = t.map(|v| v as usize);
        side(a, b) && side(b, c) && side(c, a)
    }

    /// Is the rational point p in the closed counter-clockwise triangle t?
    pub(crate) fn contains(&self, t: [u32; 3], p: &QPoint) -> bool {
        let pe = [enclose_f64(&p[0]), enclose_f64(&p[1])];
        self.in_triangle(t, p, &pe)
    }

    /// The box of triangle t's vertices, from their certified enclosures.
    fn triangle_box(&self, t: [u32; 3]) -> Box2 {
        let e = t.map(|v| &self.enc[v as usize]);
        let lo = |k: usize| e[0][k].0.min(e[1][k].0).min(e[2][k].0);
        let hi = |k: usize| e[0][k].1.max(e[1][k].1).max(e[2][k].1);
        Box2 {
            lo: [lo(0), lo(1)],
            hi: [hi(0), hi(1)],
        }
    }

    /// The box of the segment between vertices a and b, from their certified enclosures.
    fn segment_box(&self, a: usize, b: usize) -> Box2 {
        let (ea, eb) = (&self.enc[a], &self.enc[b]);
        Box2::from_intervals([0, 1].map(|k| (ea[k].0.min(eb[k].0), ea[k].1.max(eb[k].1))))
    }

    /// Is the rational point p strictly inside the counter-clockwise triangle t (exact)?
    /// Are the two triangles certainly farther apart than √c2_hi (certified box gap)? Then
    /// so are any sets inside them, in both metrics (a geodesic is at least as long as the
    /// straight segment).
    pub(crate) fn triangles_apart_f64(&self, a: [u32; 3], b: [u32; 3], c2_hi: f64) -> bool {
        self.triangle_box(a).gap2_lower(&self.triangle_box(b)) > c2_hi
    }

    pub(crate) fn strictly_inside(&self, t: [u32; 3], p: &QPoint) -> bool {
        let [a, b, c] = t.map(|v| &self.pts[v as usize]);
        orient2d_rational(a, b, p) == Sign::Positive
            && orient2d_rational(b, c, p) == Sign::Positive
            && orient2d_rational(c, a, p) == Sign::Positive
    }
}

/// The triangles of the dual subtree hanging from `t` away from `parent`, not entering the
/// triangles `blocked` says are excluded (a source).
pub(crate) fn subtree(
    tri: &Triangulation,
    t: usize,
    parent: usize,
    blocked: impl Fn(usize) -> bool,
    out: &mut Vec<usize>,
) {
    let mut stack = vec![(t, parent)];
    while let Some((t, from)) = stack.pop() {
        out.push(t);
        for nb in tri.neighbors(t) {
            if nb != NONE && nb as usize != from && !blocked(nb as usize) {
                stack.push((nb as usize, t));
            }
        }
    }
}

impl std::ops::Index<usize> for Vertices {
    type Output = QPoint;
    fn index(&self, i: usize) -> &QPoint {
        &self.pts[i]
    }
}

/// Which distance the law measures (SPEC §6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Metric {
    /// Shortest paths inside P.
    #[default]
    Geodesic,
    /// Straight-line distance, walls ignored.
    Euclidean,
}

/// Why a field could not be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FieldError {
    #[error("source triangle {0} does not exist (the triangulation has {1} triangles)")]
    NoSuchTriangle(usize, usize),
}

/// A squared distance c² (rational) with a certified double upper bound, for
/// [`DistanceField::rests_on`] and [`atom::AtomField::rests_on`] (built once per guard).
#[derive(Clone, Debug, PartialEq)]
pub struct Bound2 {
    pub value: Rational,
    /// `lo <= value <= hi`.
    lo: f64,
    hi: f64,
}

impl Bound2 {
    pub fn new(value: Rational) -> Bound2 {
        let (lo, hi) = enclose_f64(&value);
        Bound2 { value, lo, hi }
    }
}

/// The field of one segment source: e = (u, v) with the component beyond it on the left of
/// u → v, and every reached triangle's entry funnel.
#[derive(Clone, Debug)]
struct SegmentField {
    edge: [usize; 2],
    arena: Vec<Site>,
    entry: Vec<Option<Funnel>>,
}

/// `δ(p) = dist(p, D)` for D a union of closed triangles.
#[derive(Clone, Debug)]
pub struct DistanceField {
    metric: Metric,
    points: Arc<Vertices>,
    triangles: Arc<TriangleIndex>,
    in_source: Vec<bool>,
    /// Geodesic: one per boundary diagonal of D.
    segments: Vec<SegmentField>,
    /// Euclidean: D's boundary segments (vertex pairs).
    boundary: Vec<[usize; 2]>,
    /// Their bounding boxes as certified double enclosures, for a distance filter.
    boundary_box: Vec<Box2>,
    /// The box of all of them (`None` when D has no boundary segment).
    boundary_hull: Option<Box2>,
    /// A uniform grid over the boundary boxes (Euclidean, many segments), built on the first
    /// query that scans them: `euclidean_below` then visits only segments near p.
    boundary_grid: std::sync::OnceLock<Option<SegmentGrid>>,
    /// Geodesic propagation stops where δ >= bound is certain.
    bound: Option<SqrtSum>,
    /// Triangles some propagation skipped because of the bound.
    cut: Vec<bool>,
    /// Triangles some segment source's propagation entered (has an entry funnel in).
    reached: Vec<bool>,
}

/// Where δ was found: inside D, through a site of a segment source, or unreachable.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Distance {
    /// p lies in D.
    Inside,
    /// δ(p) > 0, exactly.
    Outside(SqrtSum),
    /// D is empty (or, geodesically, p's component does not meet D): δ = ∞.
    Unreachable,
    /// δ(p) >= the field's radius bound (the propagation stopped before p's triangle).
    AtLeastBound,
}

/// The minimum of δ over a segment, and where.
#[allow(clippy::large_enum_variant)] // short-lived, matched at once
enum Distance2 {
    At(SqrtSum, QPoint),
    AtLeastBound,
    Unreachable,
}

/// `dist(X, D)` for a second set X, with a closest pair.
#[derive(Clone, Debug, PartialEq, Eq)]
#[allow(clippy::large_enum_variant)] // one per guard, matched at once
pub enum SetDistance {
    /// X and D share this point.
    Touching(QPoint),
    /// The distance, attained from `from` (in X) to `to` (in D).
    Apart {
        distance: SqrtSum,
        from: QPoint,
        to: QPoint,
    },
    /// At least the field's radius bound.
    AtLeastBound,
    Unreachable,
}

impl Distance {
    /// δ as a number (0 inside), `None` when unreachable.
    pub fn value(&self) -> Option<SqrtSum> {
        match self {
            Distance::Inside => Some(SqrtSum::zero()),
            Distance::Outside(d) => Some(d.clone()),
            Distance::Unreachable | Distance::AtLeastBound => None,
        }
    }
}

impl DistanceField {
    /// The field of the union of the given triangles (positions in `tri.triangles()`).
    pub fn new(
        poly: &Polygon,
        tri: &Triangulation,
        source: &[usize],
        metric: Metric,
    ) -> Result<DistanceField, FieldError> {
        DistanceField::with_bound(poly, tri, source, metric, None)
    }

    /// [`DistanceField::new`], computing δ only where it is below `bound` (elsewhere
    /// [`Distance::AtLeastBound`]); the law needs δ only up to d_M.
    pub fn with_bound(
        poly: &Polygon,
        tri: &Triangulation,
        source: &[usize],
        metric: Metric,
        bound: Option<SqrtSum>,
    ) -> Result<DistanceField, FieldError> {
        DistanceField::with_vertices(&Vertices::of(poly), tri, source, metric, bound)
    }

    /// [`DistanceField::with_bound`] on vertices shared between fields (converting P's
    /// vertices to input coordinates costs a rational division each).
    pub fn with_vertices(
        points: &Arc<Vertices>,
        tri: &Triangulation,
        source: &[usize],
        metric: Metric,
        bound: Option<SqrtSum>,
    ) -> Result<DistanceField, FieldError> {
        let nt = tri.triangles().len();
        let mut in_source = vec![false; nt];
        for &t in source {
            *in_source
                .get_mut(t)
                .ok_or(FieldError::NoSuchTriangle(t, nt))? = true;
        }
        let mut field = DistanceField {
            metric,
            points: Arc::clone(points),
            triangles: points.triangle_index(tri.triangles()),
            in_source,
            segments: Vec::new(),
            boundary: Vec::new(),
            boundary_box: Vec::new(),
            boundary_hull: None,
            boundary_grid: std::sync::OnceLock::new(),
            bound: if metric == Metric::Geodesic {
                bound
            } else {
                None
            },
            cut: vec![false; nt],
            reached: vec![false; nt],
        };
        for t in 0..nt {
            if !field.in_source[t] {
                continue;
            }
            let tv = field.triangles[t];
            let nb = tri.neighbors(t);
            for k in 0..3 {
                let (a, b) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
                let beyond = nb[k];
                let outside = beyond == NONE || !field.in_source[beyond as usize];
                if !outside {
                    continue;
                }
                field.boundary.push([a, b]);
                let b2 = field.points.segment_box(a, b);
                field.boundary_box.push(b2);
                if beyond != NONE && metric == Metric::Geodesic {
                    // t is on the left of a → b, so the triangle beyond is on the left of b → a.
                    let (seg, cut) = field.propagate(tri, b, a, beyond as usize);
                    for t in cut {
                        field.cut[t] = true;
                    }
                    field.segments.push(seg);
                }
            }
        }
        field.boundary_hull = field
            .boundary_box
            .iter()
            .copied()
            .reduce(|a, b| a.union(&b));
        for seg in &field.segments {
            for (r, e) in field.reached.iter_mut().zip(&seg.entry) {
                *r |= e.is_some();
            }
        }
        Ok(field)
    }

    /// Vertex v of P in input coordinates.
    pub fn vertex(&self, v: usize) -> QPoint {
        self.points[v].clone()
    }

    pub fn metric(&self) -> Metric {
        self.metric
    }

    /// Propagate the segment source (u, v) into the component beyond it, starting at `first`.
    fn propagate(
        &self,
        tri: &Triangulation,
        u: usize,
        v: usize,
        first: usize,
    ) -> (SegmentField, Vec<usize>) {
        let nt = self.triangles.len();
        let mut arena = Vec::new();
        let mut entry: Vec<Option<Funnel>> = vec![None; nt];
        let mut cut = Vec::new();
        let f0 = funnel::initial(&mut arena, u, &self.points[u], v, &self.points[v]);
        // Depth-first over the dual tree; each triangle is entered once (it is a tree).
        let mut stack = vec![(first, u, v, f0)];
        while let Some((t, u, v, f)) = stack.pop() {
            let tv = self.triangles[t];
            let Some(k) = (0..3).find(|&k| tv[k] as usize == u && tv[(k + 1) % 3] as usize == v)
            else {
                continue; // not reachable for a valid triangulation: (u, v) is an edge of t
            };
            let x = tv[(k + 2) % 3] as usize;
            let (f_ux, f_xv) = funnel::split(&mut arena, &f, x, &self.points[x]);
            entry[t] = Some(f);
            let nb = tri.neighbors(t);
            for (child, a, b, cf) in [(nb[(k + 1) % 3], x, v, f_xv), (nb[(k + 2) % 3], u, x, f_ux)]
            {
                if child == NONE || self.in_source[child as usize] {
                    continue;
                }
                let far = self.bound.as_ref().is_some_and(|r| {
                    funnel::beyond_bound(&arena, &cf, &self.points[a], &self.points[b], r)
                });
                if far {
                    let d = &self.in_source;
                    subtree(tri, child as usize, t, |x| d[x], &mut cut);
                } else {
                    stack.push((child as usize, a, b, cf));
                }
            }
        }
        (
            SegmentField {
                edge: [u, v],
                arena,
                entry,
            },
            cut,
        )
    }

    /// A closed triangle holding p (the first in canonical order), or `None` outside P.
    pub fn locate(&self, p: &QPoint) -> Option<usize> {
        self.triangles.locate(&self.points, p)
    }

    /// Is p in D (closed)?
    fn in_d(&self, p: &QPoint) -> bool {
        self.triangles
            .any_holding(&self.points, p, |t| self.in_source[t])
    }

    /// δ(p) exactly, for a rational point p of P (`None` when p is outside P).
    pub fn distance(&self, p: &QPoint) -> Option<Distance> {
        let t = self.locate(p)?;
        Some(self.distance_located(p, t, self.in_d(p)))
    }

    /// δ(p) for a rational point p lying strictly inside triangle t (precondition, checked
    /// in debug builds only): the same answer as [`DistanceField::distance`] without locating
    /// p. Strictly inside t, p lies in no other closed triangle, so `locate` would return t
    /// and p ∈ D iff t ⊂ D. `None` only when t is not a triangle.
    pub fn distance_in(&self, p: &QPoint, t: usize) -> Option<Distance> {
        let inside = *self.in_source.get(t)?;
        debug_assert!(
            self.strictly_inside(t, p),
            "distance_in: {p:?} not strictly inside triangle {t}"
        );
        Some(self.distance_located(p, t, inside))
    }

    /// Is p strictly inside triangle t (exact)?
    pub(crate) fn strictly_inside(&self, t: usize, p: &QPoint) -> bool {
        self.points.strictly_inside(self.triangles[t], p)
    }

    /// How many triangles the triangulation has.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// Is triangle t part of D?
    pub fn in_source(&self, t: usize) -> bool {
        // Invariant: a t that is not a triangle of the triangulation is no part of D.
        self.in_source.get(t).copied().unwrap_or(false)
    }

    /// Does [`DistanceField::distance_in`] answer, at every point strictly inside triangle t,
    /// `Unreachable`, `AtLeastBound` or `Outside(d)` with `d² >= c2.value`? Decided for the
    /// whole triangle without a point, exactly and conservatively (`false` when unsure):
    /// - t ⊂ D: `false` (δ = 0 there);
    /// - geodesic: no segment source's propagation entered t (it was cut at the bound or never
    ///   reached), so `best_site` finds nothing at any point of t;
    /// - Euclidean: dist(t, D)² >= c2. Outside D, δ(p) = dist(p, ∂D) >= dist(t, s) for every
    ///   boundary segment s, and dist(t, s) is the least distance between s and t's edges (s
    ///   is a triangulation edge, so it does not enter t's interior). Certified double boxes
    ///   first (the hull of ∂D, then each segment's box), then per pair (edge of t, segment)
    ///   the certified bounds of `segment_distance_bounds` (an upper bound below c² settles
    ///   `false`), the exact rational segment distance only for pairs they leave undecided.
    pub fn rests_on(&self, t: usize, c2: &Bound2) -> bool {
        self.beyond_on(t, c2, false)
    }

    /// Is [`DistanceField::level_set`]`(t, c)` certainly empty, for `c² = c2.value`? When t
    /// ⊂ D (no regions); geodesically when no propagation entered t (its regions come from
    /// entry funnels); in the Euclidean metric when every boundary segment s of D is farther
    /// than c from t, strictly: each of s's sites (its line inside the slab of s, where the
    /// line's distance is the distance to s, and its two ends beyond) then exceeds c on all of
    /// the closed t, so none of their level curves meets t.
    ///
    /// Also in the Euclidean metric when all of t is certainly within c of one boundary
    /// segment (its vertices' enclosure corners, the distance being convex): then δ < c on
    /// t, and `level_set` drops every piece there (`proofs/double-filters.md`, "pieces inside
    /// the sublevel set").
    pub fn level_set_is_empty(&self, t: usize, c2: &Bound2) -> bool {
        if self.in_source.get(t).is_none_or(|&x| x) {
            return true;
        }
        self.beyond_on(t, c2, true)
            || (self.metric == Metric::Euclidean && c2.lo > 0.0 && {
                let corners: Vec<[f64; 2]> = self.triangles[t]
                    .iter()
                    .flat_map(|&v| box_corners(&self.points.enc[v as usize]))
                    .collect();
                self.corners_in_sublevel_f64(&corners, c2.lo)
            })
    }

    /// [`DistanceField::rests_on`] for t not in D, with `d² > c²` when `strict` (Euclidean).
    fn beyond_on(&self, t: usize, c2: &Bound2, strict: bool) -> bool {
        if self.in_source.get(t).is_none_or(|&x| x) {
            return false;
        }
        let far = |lo: f64| lo > c2.hi || (!strict && lo >= c2.hi);
        match self.metric {
            Metric::Geodesic => !self.reached[t],
            Metric::Euclidean => {
                let Some(hull) = &self.boundary_hull else {
                    return true; // no boundary: δ is Unreachable everywhere
                };
                let here = self.points.triangle_box(self.triangles[t]);
                if far(here.gap2_lower(hull)) {
                    return true;
                }
                let tv = self.triangles[t].map(|v| v as usize);
                let f = &self.points.enc;
                self.boundary
                    .iter()
                    .zip(&self.boundary_box)
                    .all(|(&[u, v], b)| {
                        far(here.gap2_lower(b))
                            || (0..3).all(|k| {
                                let (a, b) = (tv[k], tv[(k + 1) % 3]);
                                let (lo, hi) = bounds::segment_segment(f[a], f[b], f[u], f[v]);
                                far(lo)
                                    || (hi >= c2.lo && {
                                        let (d2, _) = segment_distance_exact(
                                            &self.points[a],
                                            &self.points[b],
                                            &self.points[u],
                                            &self.points[v],
                                        );
                                        if strict {
                                            *d2.get() > c2.value
                                        } else {
                                            *d2.get() >= c2.value
                                        }
                                    })
                            })
                    })
            }
        }
    }

    /// δ at p in triangle t, given whether p lies in D (the tail of `distance`).
    fn distance_located(&self, p: &QPoint, t: usize, inside: bool) -> Distance {
        if inside {
            return Distance::Inside;
        }
        match self.metric {
            Metric::Geodesic => match self.best_site(t, p) {
                // A field reaching t may still be beaten by one cut off before t, whose value
                // is >= the bound: keep the found value only when it is below the bound.
                Some((v, ..)) if !self.cut[t] || self.bound.as_ref().is_none_or(|r| v < *r) => {
                    Distance::Outside(v)
                }
                Some(_) => Distance::AtLeastBound,
                None if self.cut[t] => Distance::AtLeastBound,
                None => Distance::Unreachable,
            },
            Metric::Euclidean => self
                .euclidean_nearest(p)
                .map_or(Distance::Unreachable, |(d2, _)| {
                    Distance::Outside(d2.sqrt())
                }),
        }
    }

    /// The smallest site value at p over the segment sources reaching triangle t:
    /// (value, source index, site).
    fn best_site(&self, t: usize, p: &QPoint) -> Option<(SqrtSum, usize, funnel::SiteId)> {
        let mut best: Option<(SqrtSum, usize, funnel::SiteId)> = None;
        for (s, seg) in self.segments.iter().enumerate() {
            let Some(f) = &seg.entry[t] else { continue };
            let site = f.sites[f.locate(p)];
            let v = seg.arena[site as usize].value(p);
            if best.as_ref().is_none_or(|b| v < b.0) {
                best = Some((v, s, site));
            }
        }
        best
    }

    /// The minimum of δ over the closed segment [a, b], which lies in the closed triangle t,
    /// and a rational point where it is attained (geodesic fields). Each funnel reaching t
    /// cuts [a, b] at its rays' crossings; on each piece one site holds, and a site's minimum
    /// over a segment is at the foot of its centre (point site) or at an end (line site).
    fn min_on_segment(&self, t: usize, a: &QPoint, b: &QPoint) -> Distance2 {
        let d = sub(b, a);
        let at = |l: &Rational| -> QPoint { [&a[0] + l * &d[0], &a[1] + l * &d[1]] };
        let mut best: Option<(SqrtSum, QPoint)> = None;
        for seg in &self.segments {
            let Some(f) = &seg.entry[t] else { continue };
            for (s0, s1, id) in f.pieces_along(a, b) {
                let (p0, p1) = (at(&s0), at(&s1));
                let site = &seg.arena[id as usize];
                let q = match &site.kind {
                    SiteKind::Point { c, .. } => closest_on_segment(c, &p0, &p1),
                    SiteKind::Line { .. } => {
                        if site.value(&p0) <= site.value(&p1) {
                            p0
                        } else {
                            p1
                        }
                    }
                };
                let v = site.value(&q);
                if best.as_ref().is_none_or(|(bv, _)| v < *bv) {
                    best = Some((v, q));
                }
            }
        }
        match best {
            Some((v, q)) if !self.cut[t] || self.bound.as_ref().is_none_or(|r| v < *r) => {
                Distance2::At(v, q)
            }
            Some(_) => Distance2::AtLeastBound,
            None if self.cut[t] => Distance2::AtLeastBound,
            None => Distance2::Unreachable,
        }
    }

    /// `dist(X, D)` for X a union of closed triangles, with a closest pair: the minimum of δ
    /// over X is attained on the triangles' edges (a path from an interior point to D leaves
    /// X through its boundary), at a rational point.
    pub fn distance_to_triangles(&self, set: &[usize]) -> SetDistance {
        if self.metric == Metric::Euclidean {
            return self.euclidean_distance_to_triangles(set);
        }
        let edges = match self.edges_of(set) {
            Ok(edges) => edges,
            Err(p) => return SetDistance::Touching(p.clone()),
        };
        let mut best: Option<(SqrtSum, QPoint)> = None;
        let mut beyond = false;
        for (s, a, b) in edges {
            {
                match self.min_on_segment(s, &self.points[a], &self.points[b]) {
                    Distance2::At(v, q) => {
                        if best.as_ref().is_none_or(|(bv, _)| v < *bv) {
                            best = Some((v, q));
                        }
                    }
                    Distance2::AtLeastBound => beyond = true,
                    Distance2::Unreachable => {}
                }
            }
        }
        self.set_distance(best, beyond)
    }

    /// The edges (triangle, a, b) on which dist(D, ∪ set) is attained, or a point of a
    /// triangle of `set` lying in D. D is disjoint from ∪ set, so a nearest point lies on the
    /// boundary of the union: an edge shared by two triangles of `set` is never needed. A
    /// geodesic path enters the union through a diagonal it shares with a triangle outside
    /// (its last point outside lies in the closure of P minus the union), so geodesically
    /// the polygon's own edges are not needed either; Euclidean segments may cross the
    /// exterior and keep them.
    fn edges_of(&self, set: &[usize]) -> Result<Vec<(usize, usize, usize)>, &QPoint> {
        let mut out = Vec::new();
        let mut count: std::collections::HashMap<(usize, usize), u8> =
            std::collections::HashMap::new();
        let mut set = set.to_vec();
        set.sort_unstable();
        set.dedup(); // a triangle listed twice must not make its own edges look interior
        for &s in &set {
            let Some(tv) = self.triangles.get(s).copied() else {
                continue;
            };
            if self.in_source[s] {
                return Err(&self.points[tv[0] as usize]);
            }
            for k in 0..3 {
                let (a, b) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
                *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                out.push((s, a, b));
            }
        }
        let n = self.points.len();
        let geodesic = self.metric == Metric::Geodesic;
        let polygon_edge = |a: usize, b: usize| n > 3 && ((a + 1) % n == b || (b + 1) % n == a);
        out.retain(|&(_, a, b)| {
            count.get(&(a.min(b), a.max(b))) == Some(&1) && !(geodesic && polygon_edge(a, b))
        });
        Ok(out)
    }

    fn set_distance(&self, best: Option<(SqrtSum, QPoint)>, beyond: bool) -> SetDistance {
        match best {
            Some((v, q)) if v.is_zero() => SetDistance::Touching(q),
            Some((v, q)) => {
                // Invariant: q is a point of X ⊂ P where δ = v < ∞ was found (through a
                // site, or a boundary segment of D), so `shortest_path` locates q and reaches
                // D; the fallback `to = q` would only misplace the witness `to`, never v.
                let to = self
                    .shortest_path(&q)
                    .and_then(|p| p.last().cloned())
                    .unwrap_or_else(|| q.clone());
                SetDistance::Apart {
                    distance: v,
                    from: q,
                    to,
                }
            }
            None if beyond => SetDistance::AtLeastBound,
            None => SetDistance::Unreachable,
        }
    }

    /// A shortest path from p to D: p, the bends (vertices of P), and the point where it
    /// meets D. `None` outside P or when D is unreachable; `[p]` when p is in D.
    pub fn shortest_path(&self, p: &QPoint) -> Option<Vec<QPoint>> {
        let t = self.locate(p)?;
        if self.in_d(p) {
            return Some(vec![p.clone()]);
        }
        match self.metric {
            Metric::Euclidean => {
                let (_, [a, b]) = self.euclidean_nearest(p)?;
                let foot = closest_on_segment(p, &self.points[a], &self.points[b]);
                Some(vec![p.clone(), foot])
            }
            Metric::Geodesic => {
                let (_, s, mut site) = self.best_site(t, p)?;
                let seg = &self.segments[s];
                let mut path = vec![p.clone()];
                loop {
                    let here = &seg.arena[site as usize];
                    match &here.kind {
                        SiteKind::Point { c, .. } => {
                            if path.last() != Some(c) {
                                path.push(c.clone());
                            }
                        }
                        SiteKind::Line { .. } => {
                            let [u, v] = seg.edge;
                            // Invariant: `path` starts as [p] and only grows, so it has a last.
                            let last = path.last().cloned().unwrap_or_else(|| p.clone());
                            let foot = closest_on_segment(&last, &self.points[u], &self.points[v]);
                            if path.last() != Some(&foot) {
                                path.push(foot);
                            }
                        }
                    }
                    match here.parent {
                        Some(up) => site = up,
                        None => break,
                    }
                }
                Some(path)
            }
        }
    }

    #[doc(hidden)]
    pub fn debug_dump(&self) -> String {
        let mut out = String::new();
        for seg in &self.segments {
            out += &format!("segment {:?}\n", seg.edge);
            for (i, s) in seg.arena.iter().enumerate() {
                let what = match &s.kind {
                    SiteKind::Point { vertex, g, .. } => format!("P{vertex} g={g}"),
                    SiteKind::Line { .. } => "LINE".to_string(),
                };
                out += &format!("  site {i}: {what} parent {:?}\n", s.parent);
            }
            for (t, f) in seg.entry.iter().enumerate() {
                if let Some(f) = f {
                    let rays: Vec<String> = f
                        .rays
                        .iter()
                        .map(|r| {
                            format!(
                                "({},{})+({},{})",
                                r.origin[0], r.origin[1], r.dir[0], r.dir[1]
                            )
                        })
                        .collect();
                    out += &format!(
                        "  tri {t} {:?}: sites {:?} rays {:?}\n",
                        self.triangles[t], f.sites, rays
                    );
                }
            }
        }
        out
    }

    /// How many sites the geodesic propagation created (for benchmarks).
    pub fn site_count(&self) -> usize {
        self.segments.iter().map(|s| s.arena.len()).sum()
    }
}

#[cfg(test)]
mod bounds_tests;

#[cfg(test)]
mod index_tests;

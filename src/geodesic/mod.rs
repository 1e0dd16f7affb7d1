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

use crate::exact::predicates::orient2d_rational;
use crate::exact::rational::enclose_f64;
use crate::exact::{NonNegative, Rational, Sign, SqrtSum};
use crate::geom::bounds;
use crate::geom::curve::QPoint;
use crate::geom::triangulation::NONE;
use crate::geom::{Polygon, Triangulation};
use funnel::{dot, sub, Funnel, Site, SiteKind};
use std::sync::Arc;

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

    /// Euclidean fields: for p outside D, is δ(p)² = dist(p, ∂D)² below `c2.value`? `None`
    /// when D has no boundary (δ unreachable) or the field is geodesic. Certified double
    /// bounds per boundary segment decide most segments; the rest exactly.
    pub fn euclidean_below(&self, p: &QPoint, c2: &Bound2) -> Option<bool> {
        if self.metric != Metric::Euclidean || self.boundary.is_empty() {
            return None;
        }
        let pf = [enclose_f64(&p[0]), enclose_f64(&p[1])];
        let f = &self.points.enc;
        let mut undecided = Vec::new();
        // Only segments whose box meets a box around the disc of radius c at p can be within
        // c; the others exceed c and never answer `true` (the grid finds a superset).
        let near: Option<Vec<u32>> = self.grid_for(c2).map(|g| {
            // p's enclosure widened by an upper bound of c, rounded outwards.
            let r = crate::exact::oneroot::iv::sqrt((c2.hi, c2.hi)).1;
            let q = Box2::from_intervals(pf.map(|x| crate::exact::oneroot::iv::add(x, (-r, r))));
            g.candidates(&q)
        });
        let all = 0..self.boundary.len();
        let order: Box<dyn Iterator<Item = usize>> = match &near {
            Some(v) => Box::new(v.iter().map(|&i| i as usize)),
            None => Box::new(all),
        };
        for i in order {
            let [a, b] = self.boundary[i];
            let (lo, hi) = bounds::point_segment(pf, f[a], f[b]);
            if hi < c2.lo {
                return Some(true);
            }
            if lo < c2.hi {
                undecided.push(i);
            }
        }
        Some(undecided.into_iter().any(|i| {
            let [a, b] = self.boundary[i];
            *point_segment_dist2_direct(p, &self.points[a], &self.points[b]).get() < c2.value
        }))
    }

    /// The boundary grid (built once, with cells about c wide), `None` for few segments or
    /// boxes doubles cannot place.
    fn grid_for(&self, c2: &Bound2) -> Option<&SegmentGrid> {
        if self.boundary.len() < GRID_MIN_SEGMENTS {
            return None;
        }
        self.boundary_grid
            .get_or_init(|| {
                let hull = self.boundary_hull?;
                SegmentGrid::new(&self.boundary_box, &hull, c2.hi.sqrt())
            })
            .as_ref()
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

    /// Euclidean fields: is [`DistanceField::distance_to_triangles`]`(set)` `Touching`, or
    /// `Apart` at a distance d with d² < `c2.value`? The threshold test alone, as
    /// [`DistanceField::euclidean_below`] does for a point: a pair (edge of the union, boundary
    /// segment of D) certified nearer settles it, pairs certified at least as far are
    /// dropped, the rest are computed exactly. `None` for a geodesic field or c = 0.
    pub fn triangles_nearer_than(&self, set: &[usize], c2: &Bound2) -> Option<bool> {
        if self.metric != Metric::Euclidean || c2.value == Rational::from_integer(0.into()) {
            return None;
        }
        let Ok(edges) = self.edges_of(set) else {
            return Some(true); // a triangle of the set lies in D: Touching
        };
        let f = &self.points.enc;
        let mut undecided = Vec::new();
        for (_, a, b) in edges {
            // A pair whose boxes are at least c apart (certified lower bound of its squared
            // distance >= c2.hi) is not nearer than c, and cannot settle `true` either.
            let eb = self.points.segment_box(a, b);
            if self
                .boundary_hull
                .as_ref()
                .is_some_and(|h| eb.gap2_lower(h) >= c2.hi)
            {
                continue;
            }
            for (i, (&[u, v], bb)) in self.boundary.iter().zip(&self.boundary_box).enumerate() {
                if eb.gap2_lower(bb) >= c2.hi {
                    continue;
                }
                let (lo, hi) = bounds::segment_segment(f[a], f[b], f[u], f[v]);
                if hi < c2.lo {
                    return Some(true);
                }
                if lo < c2.hi {
                    undecided.push((a, b, i));
                }
            }
        }
        Some(undecided.into_iter().any(|(a, b, i)| {
            let [u, v] = self.boundary[i];
            *segment_distance_exact(
                &self.points[a],
                &self.points[b],
                &self.points[u],
                &self.points[v],
            )
            .0
            .get()
                < c2.value
        }))
    }

    /// [`DistanceField::distance_to_triangles`], Euclidean: the minimum over pairs (edge of X,
    /// boundary segment of D) of the segment distance. Certified double bounds are taken for
    /// every pair first; only pairs whose lower bound does not exceed the least upper bound are
    /// computed exactly, likely nearest first (the closest pair reported is the first exact
    /// minimum in that order: deterministic, one of the closest pairs).
    fn euclidean_distance_to_triangles(&self, set: &[usize]) -> SetDistance {
        let edges = match self.edges_of(set) {
            Ok(edges) => edges,
            Err(p) => return SetDistance::Touching(p.clone()),
        };
        let mut pairs: Vec<(&QPoint, &QPoint, usize, f64, f64)> = Vec::new();
        let f = &self.points.enc;
        let boxes: Vec<Box2> = edges
            .iter()
            .map(|&(_, a, b)| self.points.segment_box(a, b))
            .collect();
        // A certified upper bound L of the least squared distance, from the pairs nearest by
        // their boxes; then only pairs whose box gap (a certified lower bound of their squared
        // distance) is at most L can be nearest or tied (`proofs/double-filters.md`, "Pruning
        // the nearest pair"). The |X|·|∂D| pass is one box gap per pair; the dearer segment
        // bounds are taken only where boxes are near.
        let mut least_upper = {
            const SEEDS: usize = 8;
            let mut seeds: Vec<(f64, usize, usize)> = Vec::with_capacity(SEEDS + 1);
            for (e, eb) in boxes.iter().enumerate() {
                for (i, bb) in self.boundary_box.iter().enumerate() {
                    let g = eb.gap2_lower(bb);
                    if seeds.len() < SEEDS || g < seeds[SEEDS - 1].0 {
                        let at = seeds.partition_point(|s| s.0 <= g);
                        seeds.insert(at, (g, e, i));
                        seeds.truncate(SEEDS);
                    }
                }
            }
            seeds
                .iter()
                .map(|&(_, e, i)| {
                    let ((_, a, b), [u, v]) = (edges[e], self.boundary[i]);
                    bounds::segment_segment(f[a], f[b], f[u], f[v]).1
                })
                .fold(f64::INFINITY, f64::min)
        };
        for (&(_, a, b), eb) in edges.iter().zip(&boxes) {
            if self
                .boundary_hull
                .as_ref()
                .is_some_and(|h| eb.gap2_lower(h) > least_upper)
            {
                continue;
            }
            for (i, (&[u, v], bb)) in self.boundary.iter().zip(&self.boundary_box).enumerate() {
                if eb.gap2_lower(bb) > least_upper {
                    continue; // certified farther than some pair: never nearest nor tied
                }
                let (lo, hi) = bounds::segment_segment(f[a], f[b], f[u], f[v]);
                least_upper = least_upper.min(hi);
                pairs.push((&self.points[a], &self.points[b], i, lo, hi));
            }
        }
        // Likely nearest first (a stable sort keeps ties in the pairs' order).
        pairs.retain(|p| p.3 <= least_upper);
        pairs.sort_by(|x, y| x.4.total_cmp(&y.4));
        let mut best: Option<(NonNegative, QPoint)> = None;
        for (a, b, i, lo, _) in pairs {
            if best
                .as_ref()
                .is_some_and(|(bv, _)| lo > enclose_f64(bv.get()).1)
            {
                continue; // certified farther than the best so far
            }
            let [u, v] = self.boundary[i];
            let cand = segment_distance_exact(a, b, &self.points[u], &self.points[v]);
            if best.as_ref().is_none_or(|(bv, _)| cand.0 < *bv) {
                let touching = cand.0 == NonNegative::zero();
                best = Some(cand);
                if touching {
                    break; // nothing is nearer
                }
            }
        }
        let best = best.map(|(d2, q)| (d2.sqrt(), q));
        self.set_distance(best, false)
    }

    /// Euclidean: the squared distance from p to D's boundary and the nearest segment (the
    /// first of the nearest, in boundary order).
    ///
    /// Certified double bounds of every point-segment distance first: a segment whose lower
    /// bound exceeds the least upper bound is strictly farther than the nearest, so never the
    /// nearest nor tied with it; the others are computed exactly, likely nearest first,
    /// skipping those certified farther than the best so far.
    pub(crate) fn euclidean_nearest(&self, p: &QPoint) -> Option<(NonNegative, [usize; 2])> {
        let pf = [enclose_f64(&p[0]), enclose_f64(&p[1])];
        let f = &self.points.enc;
        let bounds: Vec<(f64, f64)> = self
            .boundary
            .iter()
            .map(|&[a, b]| bounds::point_segment(pf, f[a], f[b]))
            .collect();
        let least_upper = bounds.iter().map(|b| b.1).fold(f64::INFINITY, f64::min);
        let mut order: Vec<usize> = (0..bounds.len())
            .filter(|&i| bounds[i].0 <= least_upper)
            .collect();
        order.sort_by(|&x, &y| bounds[x].1.total_cmp(&bounds[y].1));
        let mut best: Option<(NonNegative, usize)> = None;
        for i in order {
            if best
                .as_ref()
                .is_some_and(|(bv, _)| bounds[i].0 > enclose_f64(bv.get()).1)
            {
                continue;
            }
            let [a, b] = self.boundary[i];
            let d2 = point_segment_dist2_direct(p, &self.points[a], &self.points[b]);
            if best
                .as_ref()
                .is_none_or(|(bv, bi)| d2 < *bv || (d2 == *bv && i < *bi))
            {
                best = Some((d2, i));
            }
        }
        best.map(|(d2, i)| (d2, self.boundary[i]))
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

/// Squared distance from p to the closed segment [a, b].
pub fn point_segment_dist2(p: &QPoint, a: &QPoint, b: &QPoint) -> Rational {
    point_segment_nn(p, a, b).into_inner()
}

/// [`point_segment_dist2`] as a [`NonNegative`], whose root cannot fail.
fn point_segment_nn(p: &QPoint, a: &QPoint, b: &QPoint) -> NonNegative {
    funnel::dist2_nn(p, &closest_on_segment(p, a, b))
}

/// [`point_segment_dist2`] without building the foot point: `|p − a|²` or `|p − b|²` beyond
/// the ends, else `cross(b − a, p − a)² / |b − a|²` (Lagrange's identity: the same rational).
fn point_segment_dist2_direct(p: &QPoint, a: &QPoint, b: &QPoint) -> NonNegative {
    let d = sub(b, a);
    let w = sub(p, a);
    let s = dot(&w, &d);
    let zero = Rational::from_integer(0.into());
    let Some(l2) = NonNegative::square_sum(&d[0], &d[1]).positive() else {
        return NonNegative::square_sum(&w[0], &w[1]); // a = b
    };
    if s <= zero {
        return NonNegative::square_sum(&w[0], &w[1]);
    }
    if s >= *l2.get() {
        return funnel::dist2_nn(p, b);
    }
    let cross = &d[0] * &w[1] - &d[1] * &w[0];
    NonNegative::square(&cross).div_positive(&l2)
}

/// The point of [a, b] nearest to p (rational).
pub fn closest_on_segment(p: &QPoint, a: &QPoint, b: &QPoint) -> QPoint {
    let d = sub(b, a);
    let l2 = dot(&d, &d);
    let zero = Rational::from_integer(0.into());
    if l2 == zero {
        return a.clone();
    }
    let t = dot(&sub(p, a), &d) / &l2;
    if t <= zero {
        a.clone()
    } else if t >= Rational::from_integer(1.into()) {
        b.clone()
    } else {
        [&a[0] + &t * &d[0], &a[1] + &t * &d[1]]
    }
}

/// Is the point p (doubles, exact) certainly at distance² below `c2_lo` from the segment
/// with end enclosures `a`, `b`? A point of the segment at a parameter t ∈ [0, 1] chosen in
/// doubles (the nearest, approximately) is enclosed exactly (`a + t(b − a)` in `iv`), and the
/// certified upper bound of its distance² to p is compared (`proofs/double-filters.md`).
pub(crate) fn within_segment_f64(
    p: &[f64; 2],
    a: &[(f64, f64); 2],
    b: &[(f64, f64); 2],
    c2_lo: f64,
) -> bool {
    use crate::exact::oneroot::iv;
    let am = [(a[0].0 + a[0].1) / 2.0, (a[1].0 + a[1].1) / 2.0];
    let bm = [(b[0].0 + b[0].1) / 2.0, (b[1].0 + b[1].1) / 2.0];
    let d = [bm[0] - am[0], bm[1] - am[1]];
    let l2 = d[0] * d[0] + d[1] * d[1];
    // Any t in [0, 1] gives a point of the segment; the nearest in doubles is best.
    let t = if l2 > 0.0 {
        (((p[0] - am[0]) * d[0] + (p[1] - am[1]) * d[1]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if !t.is_finite() {
        return false;
    }
    let q = [0, 1].map(|k| iv::add(a[k], iv::mul((t, t), iv::sub(b[k], a[k]))));
    let (ex, ey) = (iv::sub((p[0], p[0]), q[0]), iv::sub((p[1], p[1]), q[1]));
    iv::add(iv::mul(ex, ex), iv::mul(ey, ey)).1 < c2_lo
}

/// The four corners of a double box `[x, y]` (the distance to a convex set is largest over
/// the box at one of them).
pub(crate) fn box_corners(b: &[(f64, f64); 2]) -> [[f64; 2]; 4] {
    [
        [b[0].0, b[1].0],
        [b[0].0, b[1].1],
        [b[0].1, b[1].0],
        [b[0].1, b[1].1],
    ]
}

/// Fewer boundary segments than this: scanned in full.
const GRID_MIN_SEGMENTS: usize = 48;

/// Boundary segments bucketed by the cells of a uniform grid their certified boxes meet.
/// Cell indices are `floor((v − origin)/size)` clamped to the grid, the same monotone map for
/// boxes and queries: two boxes that meet share a cell, so a query box gets every segment
/// whose box meets it (and maybe more).
#[derive(Clone, Debug)]
struct SegmentGrid {
    origin: [f64; 2],
    size: f64,
    n: [usize; 2],
    cells: Vec<Vec<u32>>,
}

impl SegmentGrid {
    fn new(boxes: &[Box2], hull: &Box2, c: f64) -> Option<SegmentGrid> {
        let (w, h) = (hull.hi[0] - hull.lo[0], hull.hi[1] - hull.lo[1]);
        if !(w.is_finite() && h.is_finite() && c.is_finite()) {
            return None;
        }
        // About c wide, but at most ~4 cells per segment and 1024 per side.
        let m = boxes.len() as f64;
        let size = c.max((w * h / (4.0 * m)).sqrt()).max(w.max(h) / 1024.0);
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        let n = [w, h].map(|e| ((e / size).floor() as usize).saturating_add(1).min(1025));
        let mut grid = SegmentGrid {
            origin: hull.lo,
            size,
            n,
            cells: vec![Vec::new(); n[0] * n[1]],
        };
        for (i, b) in boxes.iter().enumerate() {
            let (x0, x1) = (grid.index(0, b.lo[0]), grid.index(0, b.hi[0]));
            let (y0, y1) = (grid.index(1, b.lo[1]), grid.index(1, b.hi[1]));
            for x in x0..=x1 {
                for y in y0..=y1 {
                    grid.cells[x * n[1] + y].push(i as u32);
                }
            }
        }
        Some(grid)
    }

    fn index(&self, k: usize, v: f64) -> usize {
        let f = ((v - self.origin[k]) / self.size).floor();
        if f.is_nan() || f < 0.0 {
            0
        } else {
            (f as usize).min(self.n[k] - 1)
        }
    }

    /// The segments whose box may meet q, sorted, without repeats.
    fn candidates(&self, q: &Box2) -> Vec<u32> {
        let mut out = Vec::new();
        for x in self.index(0, q.lo[0])..=self.index(0, q.hi[0]) {
            for y in self.index(1, q.lo[1])..=self.index(1, q.hi[1]) {
                out.extend_from_slice(&self.cells[x * self.n[1] + y]);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// An axis-aligned box enclosing some rational points, by certified double enclosures.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Box2 {
    pub(crate) lo: [f64; 2],
    pub(crate) hi: [f64; 2],
}

impl Box2 {
    /// The box `[x, y]` of two certified intervals.
    fn from_intervals(b: [(f64, f64); 2]) -> Box2 {
        Box2 {
            lo: [b[0].0, b[1].0],
            hi: [b[0].1, b[1].1],
        }
    }

    /// The smallest box holding both.
    fn union(&self, o: &Box2) -> Box2 {
        Box2 {
            lo: [self.lo[0].min(o.lo[0]), self.lo[1].min(o.lo[1])],
            hi: [self.hi[0].max(o.hi[0]), self.hi[1].max(o.hi[1])],
        }
    }

    /// A lower bound of the squared distance between any point of `self` and any of `o`:
    /// per axis the gap between the boxes, each difference, square and sum rounded down
    /// (`next_down` after the correctly rounded operation). 0 when not finite.
    pub(crate) fn gap2_lower(&self, o: &Box2) -> f64 {
        let mut g2 = 0.0f64;
        for k in 0..2 {
            let g = (o.lo[k] - self.hi[k])
                .next_down()
                .max((self.lo[k] - o.hi[k]).next_down())
                .max(0.0);
            g2 = (g2 + (g * g).next_down()).next_down().max(0.0);
        }
        if g2.is_finite() {
            g2
        } else {
            0.0
        }
    }
}

/// The squared distance between two closed rational segments and a point of [a, b] where it is
/// attained (disjoint segments: the closest pair has an endpoint of one of them).
fn segment_distance_exact(a: &QPoint, b: &QPoint, c: &QPoint, d: &QPoint) -> (NonNegative, QPoint) {
    use crate::geom::curve::{segment_segment, SegmentSegment};
    match segment_segment(a, b, c, d) {
        SegmentSegment::Touch(x) | SegmentSegment::OneIntersect(x) => (NonNegative::zero(), x),
        SegmentSegment::Overlapping(x, _) => (NonNegative::zero(), x),
        SegmentSegment::NoIntersect => {
            let first = (point_segment_nn(a, c, d), a.clone());
            let rest = [
                (point_segment_nn(b, c, d), b.clone()),
                {
                    let x = closest_on_segment(c, a, b);
                    (funnel::dist2_nn(c, &x), x)
                },
                {
                    let x = closest_on_segment(d, a, b);
                    (funnel::dist2_nn(d, &x), x)
                },
            ];
            // The first of the least (as `min_by` would pick), over four candidates.
            rest.into_iter()
                .fold(first, |best, o| if o.0 < best.0 { o } else { best })
        }
    }
}

#[cfg(test)]
mod bounds_tests {
    use super::*;
    use crate::geom::bounds::Box64;

    fn boxed(p: &QPoint) -> Box64 {
        [enclose_f64(&p[0]), enclose_f64(&p[1])]
    }

    /// lo <= exact <= hi, compared exactly.
    fn holds(lo: f64, hi: f64, exact: &Rational) -> bool {
        Rational::from_float(lo).is_some_and(|l| l <= *exact)
            && (hi == f64::INFINITY || Rational::from_float(hi).is_some_and(|h| *exact <= h))
    }

    /// The double bounds enclose the exact squared segment distance, on random segments at
    /// several scales, including touching, crossing, collinear and shared-endpoint pairs.
    #[test]
    fn segment_distance_bounds_enclose_the_exact_value() {
        let mut rng = crate::gen::Rng(0x5e9);
        let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
        let mut seen = [0usize; 2];
        for round in 0..4000 {
            let scale = [1i64, 1000, 1_000_000_000][round % 3];
            let mut p = || {
                [
                    q(rng.range(-20, 20) * scale, rng.range(1, 7)),
                    q(rng.range(-20, 20) * scale, rng.range(1, 7)),
                ]
            };
            let (a, b, mut c, d) = (p(), p(), p(), p());
            if round % 5 == 0 {
                c = b.clone(); // shared endpoint
            }
            if a == b || c == d {
                continue;
            }
            let exact = segment_distance_exact(&a, &b, &c, &d).0.into_inner();
            let (lo, hi) = bounds::segment_segment(boxed(&a), boxed(&b), boxed(&c), boxed(&d));
            assert!(holds(lo, hi, &exact), "{lo} {exact} {hi}");
            seen[usize::from(exact == Rational::from_integer(0.into()))] += 1;
        }
        assert!(seen[0] > 1000 && seen[1] > 500, "{seen:?}");
    }

    /// The bounds hold the exact value (compared exactly: lo and hi are doubles, so
    /// rationals) on adversarial inputs: 60-bit coordinates at scales from 1e-140 to 1e140,
    /// points on a segment and a relative 1e-13 off it (inside the 1e-9 margin the former
    /// filter had), segments touching, crossing and collinear.
    #[test]
    fn bounds_hold_the_exact_value_at_every_scale() {
        let mut rng = crate::gen::Rng(0xb0d5);
        let big = |rng: &mut crate::gen::Rng| {
            let n = rng.range(-(1 << 30), 1 << 30) * (1 << 29) + rng.range(0, 1 << 29);
            Rational::new(n.into(), (rng.range(1, 1 << 30)).into())
        };
        let (mut inside, mut near, mut decided) = (0, 0, 0);
        for round in 0..6000 {
            let exp = [-175, -140, -40, 0, 7, 40, 140][round % 7];
            let scale = Rational::from_float(10f64.powi(exp)).unwrap();
            let mut p = || [&big(&mut rng) * &scale, &big(&mut rng) * &scale];
            let (a, b, c, d) = (p(), p(), p(), p());
            let x = match round % 4 {
                0 => closest_on_segment(&a, &b, &c),
                1 => {
                    // A relative 1e-13 off the segment, along the normal.
                    let f = closest_on_segment(&a, &b, &c);
                    let eps = Rational::new(1.into(), 10_000_000_000_000i64.into());
                    [
                        &f[0] - &(&(&c[1] - &b[1]) * &eps),
                        &f[1] + &(&(&c[0] - &b[0]) * &eps),
                    ]
                }
                _ => a.clone(),
            };
            let check = |lo: f64, hi: f64, exact: &Rational| {
                let lo_q = Rational::from_float(lo).unwrap();
                assert!(lo_q <= *exact, "lo {lo} > {exact}");
                if hi.is_finite() {
                    assert!(
                        *exact <= Rational::from_float(hi).unwrap(),
                        "hi {hi} < {exact}"
                    );
                }
            };
            let exact = point_segment_dist2(&x, &b, &c);
            let (lo, hi) = bounds::point_segment(boxed(&x), boxed(&b), boxed(&c));
            check(lo, hi, &exact);
            inside += usize::from(round % 4 == 0);
            near += usize::from(round % 4 == 1 && lo > 0.0);
            // Segment pairs: [x, d] touches [b, c] at x in round 0 mod 4.
            let exact = segment_distance_exact(&x, &d, &b, &c).0.into_inner();
            let (lo, hi) = bounds::segment_segment(boxed(&x), boxed(&d), boxed(&b), boxed(&c));
            check(lo, hi, &exact);
            decided += usize::from(lo > 0.0 || hi < f64::INFINITY);
            let exact = segment_distance_exact(&a, &b, &c, &d).0.into_inner();
            let (lo, hi) = bounds::segment_segment(boxed(&a), boxed(&b), boxed(&c), boxed(&d));
            check(lo, hi, &exact);
        }
        // Not vacuous: points a relative 1e-13 off are usually separated by doubles, and
        // most pairs get finite bounds.
        assert!(
            inside > 1000 && near > 500 && decided > 5000,
            "{inside} {near} {decided}"
        );
    }

    /// The point-segment double bounds enclose the exact squared distance (the filter of
    /// `euclidean_nearest`), including points on the segment and degenerate segments.
    #[test]
    fn point_segment_bounds_enclose_the_exact_value() {
        let mut rng = crate::gen::Rng(0x5ea);
        let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
        let mut zero = 0;
        for round in 0..4000 {
            let scale = [1i64, 1000, 1_000_000_000][round % 3];
            let mut p = || {
                [
                    q(rng.range(-20, 20) * scale, rng.range(1, 7)),
                    q(rng.range(-20, 20) * scale, rng.range(1, 7)),
                ]
            };
            let (mut a, b, c) = (p(), p(), p());
            if round % 7 == 0 {
                a = closest_on_segment(&a, &b, &c); // on the segment
            }
            let exact = point_segment_dist2(&a, &b, &c);
            let (lo, hi) = bounds::point_segment(boxed(&a), boxed(&b), boxed(&c));
            assert!(holds(lo, hi, &exact), "{lo} {exact} {hi}");
            zero += usize::from(exact == Rational::from_integer(0.into()));
        }
        assert!(zero > 300, "{zero}");
    }

    /// The direct point-segment distance equals the reference through the foot point.
    #[test]
    fn direct_point_segment_distance_is_the_reference() {
        let mut rng = crate::gen::Rng(0x5eb);
        let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
        for round in 0..3000 {
            let mut p = || {
                [
                    q(rng.range(-30, 30), rng.range(1, 9)),
                    q(rng.range(-30, 30), rng.range(1, 9)),
                ]
            };
            let (a, mut b, c) = (p(), p(), p());
            if round % 11 == 0 {
                b = c.clone(); // degenerate segment
            }
            assert_eq!(
                point_segment_dist2_direct(&a, &b, &c).into_inner(),
                point_segment_dist2(&a, &b, &c)
            );
        }
    }
}

#[cfg(test)]
mod index_tests {
    use super::*;
    use crate::gen;
    use crate::geom::triangulate::{triangulate, Triangulator};
    use crate::limits::Limits;

    /// Point location through the grid agrees with the linear scan it replaced (the first
    /// closed triangle in list order), at vertices, edge points, centroids, random points in
    /// and around P, on the shared list and on a reordered one (which gets its own index).
    #[test]
    fn grid_location_agrees_with_the_linear_scan() {
        let mut rng = gen::Rng(0x10ca7e);
        let q = |n: i64, d: i64| Rational::new(n.into(), d.into());
        let mut located = 0;
        for round in 0..12 {
            let v = match round % 3 {
                0 => gen::star(20 + 7 * round, 60, &mut rng),
                1 => gen::comb(4 + round),
                _ => gen::space_partition(30 + 5 * round, 50, &mut rng),
            };
            let poly = Polygon::new(&gen::int_nums(&v), &Limits::default()).unwrap();
            let tri = triangulate(&poly, Triangulator::Auto).unwrap();
            let points = Vertices::of(&poly);
            let shared = points.triangle_index(tri.triangles());
            assert!(Arc::ptr_eq(
                &shared,
                &points.triangle_index(tri.triangles())
            ));
            let mut reordered = tri.triangles().to_vec();
            reordered.reverse();
            let own = points.triangle_index(&reordered);
            assert!(!Arc::ptr_eq(&shared, &own));
            let mut queries: Vec<QPoint> = Vec::new();
            for t in tri.triangles() {
                let [a, b, c] = t.map(|i| points[i as usize].clone());
                let mid =
                    |x: &QPoint, y: &QPoint| [(&x[0] + &y[0]) / q(2, 1), (&x[1] + &y[1]) / q(2, 1)];
                queries.push(mid(&a, &b));
                queries.push([
                    (&a[0] + &b[0] + &c[0]) / q(3, 1),
                    (&a[1] + &b[1] + &c[1]) / q(3, 1),
                ]);
                queries.push(a);
            }
            for _ in 0..300 {
                queries.push([q(rng.range(-900, 900), 7), q(rng.range(-900, 900), 7)]);
            }
            for list in [&shared, &own] {
                for p in &queries {
                    let scan = list.iter().position(|t| points.contains(*t, p));
                    assert_eq!(list.locate(&points, p), scan, "{p:?}");
                    let odd = |t: usize| t % 2 == 1;
                    let scan_odd = list
                        .iter()
                        .enumerate()
                        .any(|(t, tv)| odd(t) && points.contains(*tv, p));
                    assert_eq!(list.any_holding(&points, p, odd), scan_odd);
                    located += usize::from(scan.is_some());
                }
            }
        }
        assert!(located > 3000, "{located}");
    }
}

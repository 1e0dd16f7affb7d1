//! Level sets `{δ = c}` inside one triangle (`verdict-design.md` §1.5): per region of the
//! triangle's entry funnel, the level curve of the region's site clipped to the region. A point
//! site `(c₀, g)` gives arcs of the circle of centre c₀ and radius `c − g` (a `SqrtSum`), the
//! line site a segment of the line `n·p = k + c|n|`. Pieces are exact: arc endpoints are
//! `RootPoint`s (crossings of a K1-circle with rational edges), segment endpoints have `SqrtSum`
//! coordinates.
//!
//! A triangle reached by several segment sources (a component of P \ D touching D through
//! several diagonals) gets the pieces of each source's field separately; the level set of
//! their minimum is contained in the union.

use super::funnel::{Funnel, Ray, SiteKind};
use super::DistanceField;
use crate::exact::predicates::orient2d_rational;
use crate::exact::rational as rat;
use crate::exact::{NonNegative, Rational, Sign, SqrtSum};
use crate::geom::arc::Arc;
use crate::geom::curve::{segment_circle, Circle, LineCircle, QPoint, RootPoint};
use crate::geom::Orientation;

/// One piece of a level curve.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // built once per region, matched at once
pub enum LevelPiece {
    /// A segment of a line site's level line `n·p = k` (n rational, k in K1): endpoints in
    /// K1, then (n, k). Both ends lie exactly on the line (every constructor computes them on
    /// it); `partition` relies on that for the critical points it records as built from a
    /// piece.
    Segment(RootPoint, RootPoint, (QPoint, SqrtSum)),
    /// An arc of a point site's level circle, counter-clockwise.
    Arc(Arc),
}

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

/// Keep the part of the convex polygon where `orient(ray) * keep >= 0` (Sutherland–Hodgman on
/// one line, rational).
fn clip(poly: &[QPoint], r: &Ray, keep: Sign) -> Vec<QPoint> {
    // Rational arithmetic through `exact::rational` (Lehmer's gcd): num-rational's operators
    // normalise with a binary gcd, a fifth of the time at n = 1000.
    use crate::exact::rational::{add, div, mul, sub};
    let tip = [add(&r.origin[0], &r.dir[0]), add(&r.origin[1], &r.dir[1])];
    let side = |p: &QPoint| orient2d_rational(&r.origin, &tip, p).mul(keep);
    let mut out = Vec::new();
    for k in 0..poly.len() {
        let (a, b) = (&poly[k], &poly[(k + 1) % poly.len()]);
        let (sa, sb) = (side(a), side(b));
        if sa != Sign::Negative {
            out.push(a.clone());
        }
        if (sa == Sign::Negative && sb == Sign::Positive)
            || (sa == Sign::Positive && sb == Sign::Negative)
        {
            // The crossing of [a, b] with the line: a + t(b − a), t = cross(o − a, dir)/cross(b − a, dir).
            let d = [sub(&b[0], &a[0]), sub(&b[1], &a[1])];
            let w = [sub(&r.origin[0], &a[0]), sub(&r.origin[1], &a[1])];
            let den = sub(&mul(&d[0], &r.dir[1]), &mul(&d[1], &r.dir[0]));
            if den != zero() {
                let t = div(&sub(&mul(&w[0], &r.dir[1]), &mul(&w[1], &r.dir[0])), &den);
                out.push([add(&a[0], &mul(&t, &d[0])), add(&a[1], &mul(&t, &d[1]))]);
            }
        }
    }
    out.dedup();
    if out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Does the convex polygon have positive area, i.e. are its vertices not all on one line?
/// Exact orientations against the line through the first vertex and the first vertex
/// distinct from it (vertices before that one equal the first), no area sum.
fn has_area(poly: &[QPoint]) -> bool {
    let Some(j) = (1..poly.len()).find(|&k| poly[k] != poly[0]) else {
        return false;
    };
    (j + 1..poly.len()).any(|k| orient2d_rational(&poly[0], &poly[j], &poly[k]) != Sign::Zero)
}

/// The region of site position i inside triangle `tri` (counter-clockwise, rational).
fn region(f: &Funnel, i: usize, tri: &[QPoint]) -> Vec<QPoint> {
    let mut w = tri.to_vec();
    if i > 0 {
        w = clip(&w, &f.rays[i - 1], Sign::Negative); // v side of ρ_i
    }
    if i < f.rays.len() && w.len() >= 3 {
        w = clip(&w, &f.rays[i], Sign::Positive); // u side of ρ_{i+1}
    }
    w
}

/// The arcs of the circle inside the convex counter-clockwise polygon `w`: walk the edges,
/// keep each edge's part inside the closed disc; between leaving the disc on one edge and
/// entering it on a later one, the boundary of `w ∩ disc` follows the circle counter-clockwise.
fn circle_in_polygon(circle: &Circle, w: &[QPoint]) -> Vec<Arc> {
    disc_walk(circle, w).1.into_iter().flatten().collect()
}

/// The boundary of `w ∩ disc` in counter-clockwise order: each edge's part inside the disc
/// (entry, exit), and after part k the arc to part k + 1 (None when they meet). With no part,
/// the single arc is the full circle when the circle lies inside w.
#[allow(clippy::type_complexity)]
fn disc_walk(circle: &Circle, w: &[QPoint]) -> (Vec<(RootPoint, RootPoint)>, Vec<Option<Arc>>) {
    // (entry, exit) of each edge's part inside the disc, in boundary order.
    let mut parts: Vec<(RootPoint, RootPoint)> = Vec::new();
    let inside = |p: &QPoint| circle.side_of(p) != Sign::Positive;
    let disc_box = disc_box_f64(circle);
    for k in 0..w.len() {
        let (a, b) = (&w[k], &w[(k + 1) % w.len()]);
        let (ai, bi) = (inside(a), inside(b));
        // Both ends in the closed disc: the edge is in it (convex), no crossing needed. Two
        // ends outside and the edge's box apart from the disc's box (certified doubles,
        // `proofs/double-filters.md`): no crossing.
        let crossings: Vec<RootPoint> = if (ai && bi) || (!ai && !bi && apart_f64(&disc_box, a, b))
        {
            Vec::new()
        } else {
            match segment_circle(a, b, circle) {
                LineCircle::NoIntersect => vec![],
                LineCircle::Tangent(x) | LineCircle::OneIntersect(x) => vec![x],
                LineCircle::TwoIntersects(x, y) => vec![x, y],
            }
        };
        let part = match (ai, bi) {
            (true, true) => Some((RootPoint::from_rational(a), RootPoint::from_rational(b))),
            (true, false) => crossings
                .last()
                .map(|x| (RootPoint::from_rational(a), x.clone())),
            (false, true) => crossings
                .first()
                .map(|x| (x.clone(), RootPoint::from_rational(b))),
            (false, false) => match (crossings.first(), crossings.last()) {
                (Some(x), Some(y)) => Some((x.clone(), y.clone())),
                _ => None,
            },
        };
        parts.extend(part);
    }
    if parts.is_empty() {
        // No boundary point in the disc: the circle is inside w iff its centre is (w convex).
        let c = &circle.center;
        let strictly = (0..w.len())
            .all(|k| orient2d_rational(&w[k], &w[(k + 1) % w.len()], c) == Sign::Positive);
        let arcs = if strictly {
            vec![Some(Arc::full_circle(circle.clone()))]
        } else {
            Vec::new()
        };
        return (parts, arcs);
    }
    let mut arcs = Vec::new();
    for k in 0..parts.len() {
        let exit = &parts[k].1;
        let entry = &parts[(k + 1) % parts.len()].0;
        if exit.same_point(entry) {
            arcs.push(None);
            continue;
        }
        // Both ends are crossings computed on the circle, or vertices of w exactly on it.
        arcs.push(Some(Arc::on_circle(
            circle.clone(),
            exit.clone(),
            entry.clone(),
            Orientation::Ccw,
        )));
    }
    (parts, arcs)
}

/// The corners of a certified double box holding the arc: the box of its ends' enclosures
/// and of the axis-extreme points of its circle that lie on it (decided exactly). `None` for
/// a full circle.
pub(crate) fn arc_box_corners_f64(arc: &Arc) -> Option<[[f64; 2]; 4]> {
    if arc.is_full() {
        return None;
    }
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut add = |e: ((f64, f64), (f64, f64))| {
        lo = [lo[0].min(e.0 .0), lo[1].min(e.1 .0)];
        hi = [hi[0].max(e.0 .1), hi[1].max(e.1 .1)];
    };
    add(arc.start().enclosure_f64());
    add(arc.end().enclosure_f64());
    let c = arc.circle();
    let k1 = |q: &Rational| SqrtSum::from_rational(q.clone());
    for (dx, dy) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
        let r = |s: i64| c.radius.mul_rational(&Rational::from_integer(s.into()));
        let e = RootPoint::from_k1(k1(&c.center[0]) + r(dx), k1(&c.center[1]) + r(dy));
        if arc.place_on_circle(&e).is_some() {
            add(e.enclosure_f64());
        }
    }
    let v = [
        [lo[0], lo[1]],
        [lo[0], hi[1]],
        [hi[0], lo[1]],
        [hi[0], hi[1]],
    ];
    v.iter().flatten().all(|x| x.is_finite()).then_some(v)
}

/// A certified double box containing the circle's disc: centre ± an upper bound of |R|.
fn disc_box_f64(c: &Circle) -> [(f64, f64); 2] {
    use crate::exact::oneroot::iv;
    let e = crate::exact::rational::enclose_f64;
    let r = c.radius.filter_f64();
    let m = r.0.abs().max(r.1.abs());
    [
        iv::add(e(&c.center[0]), (-m, m)),
        iv::add(e(&c.center[1]), (-m, m)),
    ]
}

/// Is the box of the rational segment [a, b] strictly apart from `bx` on some axis? A NaN or
/// infinite bound never separates.
fn apart_f64(bx: &[(f64, f64); 2], a: &QPoint, b: &QPoint) -> bool {
    let e = crate::exact::rational::enclose_f64;
    (0..2).any(|k| {
        let (ea, eb) = (e(&a[k]), e(&b[k]));
        let (lo, hi) = (ea.0.min(eb.0), ea.1.max(eb.1));
        hi < bx[k].0 || bx[k].1 < lo
    })
}

/// The segment of the line `n·p = level` (level ∈ K1) inside the convex polygon `w`.
pub(crate) fn line_in_polygon(n: &QPoint, level: &SqrtSum, w: &[QPoint]) -> Option<LevelPiece> {
    // n·p through `exact::rational` (Lehmer's gcd; num-rational's binary gcd showed in
    // profiles of large Euclidean scenes, where every offset line is clipped here).
    use crate::exact::rational::{add, mul, sub};
    let dot = |p: &QPoint| add(&mul(&n[0], &p[0]), &mul(&n[1], &p[1]));
    // f(v) = n·v − level and its sign, once per vertex (each is the end of two edges).
    let fs: Vec<(SqrtSum, Sign)> = w
        .iter()
        .map(|p| {
            let f = SqrtSum::from_rational(dot(p)) - level;
            let sign = f.sign();
            (f, sign)
        })
        .collect();
    let mut pts: Vec<RootPoint> = Vec::new();
    for k in 0..w.len() {
        let (a, b) = (&w[k], &w[(k + 1) % w.len()]);
        let ((fa, sa), (_, sb)) = (&fs[k], &fs[(k + 1) % w.len()]);
        let (sa, sb) = (*sa, *sb);
        if sa == Sign::Zero {
            pts.push(RootPoint::from_rational(a));
        }
        if sa != Sign::Zero && sb != Sign::Zero && sa != sb {
            // t = f(a) / (f(a) − f(b)), and f(a) − f(b) = n·(a − b) is rational.
            let den = sub(&dot(a), &dot(b));
            let t = fa.div_rational(&den).ok()?;
            let x = SqrtSum::from_rational(a[0].clone()) + t.mul_rational(&sub(&b[0], &a[0]));
            let y = SqrtSum::from_rational(a[1].clone()) + t.mul_rational(&sub(&b[1], &a[1]));
            pts.push(RootPoint::from_k1(x, y));
        }
    }
    let first = pts.first()?.clone();
    let last = pts.iter().rev().find(|p| !p.same_point(&first))?.clone();
    Some(LevelPiece::Segment(first, last, (n.clone(), level.clone())))
}

impl DistanceField {
    /// The funnel regions inside triangle t that have positive area, with their sites, over
    /// every segment source reaching t; empty when t is in D (or out of range) or c <= 0.
    /// `prune` (Euclidean): leave out regions certainly inside {δ < c} ([`DistanceField::
    /// region_in_sublevel_f64`]); the level curve there holds no point of {δ = c}.
    fn regions_for_level(
        &self,
        t: usize,
        c: &SqrtSum,
        prune: bool,
    ) -> Vec<(Vec<QPoint>, std::borrow::Cow<'_, SiteKind>)> {
        use std::borrow::Cow;
        let mut out = Vec::new();
        // Invariant: an out-of-range t has no regions, the documented answer (as for t ⊂ D).
        if c.sign() != Sign::Positive || self.in_source.get(t).copied().unwrap_or(true) {
            return out;
        }
        let tri: Vec<QPoint> = self.triangles[t]
            .iter()
            .map(|&v| self.points[v as usize].clone())
            .collect();
        if self.metric == super::Metric::Euclidean {
            // c² rounded up: c's certified enclosure squared, one rounding, then up one ulp.
            let (c_lo, c_hi) = c.enclose_f64();
            let c2_hi = (c_hi * c_hi).next_up();
            // c² rounded down; pruning only when c is certainly positive.
            let c2_lo = (prune && c_lo > 0.0).then(|| (c_lo * c_lo).next_down());
            let here = self.points.triangle_box(self.triangles[t]);
            // Per boundary segment [u, v] of D, its Voronoi pieces in t: the slab between the
            // perpendiculars at u and v (the line's distance, both sides: a superset where the
            // inner side is inside D) and the parts beyond u and beyond v (their distance).
            for (&[u, v], b) in self.boundary.iter().zip(&self.boundary_box) {
                // Farther than c from all of the closed t (certified box gap,
                // `proofs/double-filters.md`): every site of [u, v] exceeds c on t, so none of
                // its level curves meets t.
                if here.gap2_lower(b) > c2_hi {
                    continue;
                }
                let (a, b) = (&self.points[u], &self.points[v]);
                let d = [rat::sub(&b[0], &a[0]), rat::sub(&b[1], &a[1])];
                let n = [-&d[1], d[0].clone()];
                let Some(n2) = NonNegative::square_sum(&n[0], &n[1]).positive() else {
                    continue;
                };
                let k = rat::add(&rat::mul(&n[0], &a[0]), &rat::mul(&n[1], &a[1]));
                let ray = |o: &QPoint| Ray {
                    origin: o.clone(),
                    dir: n.clone(),
                    behind: Sign::Zero,
                };
                // v lies on the right of the perpendicular at u, u on the left of the one at v.
                let slab = clip(
                    &clip(&tri, &ray(a), Sign::Negative),
                    &ray(b),
                    Sign::Positive,
                );
                let line = |flip: bool| SiteKind::Line {
                    n: if flip { [-&n[0], -&n[1]] } else { n.clone() },
                    k: if flip { -&k } else { k.clone() },
                    inv_n2: n2.recip().non_negative(),
                };
                let point = |vertex: usize, p: &QPoint| SiteKind::Point {
                    vertex,
                    c: p.clone(),
                    g: SqrtSum::zero(),
                };
                let parts = [
                    (slab.clone(), line(false)),
                    (slab, line(true)),
                    (clip(&tri, &ray(a), Sign::Positive), point(u, a)),
                    (clip(&tri, &ray(b), Sign::Negative), point(v, b)),
                ];
                for (w, kind) in parts {
                    if has_area(&w) && !c2_lo.is_some_and(|c2| self.region_in_sublevel_f64(&w, c2))
                    {
                        out.push((w, Cow::Owned(kind)));
                    }
                }
            }
            return out;
        }
        for seg in &self.segments {
            let Some(f) = &seg.entry[t] else { continue };
            for (i, &s) in f.sites.iter().enumerate() {
                let w = region(f, i, &tri);
                if has_area(&w) {
                    out.push((w, Cow::Borrowed(&seg.arena[s as usize].kind)));
                }
            }
        }
        out
    }

    /// The level set `{δ = c}` inside triangle t (positions in `tri.triangles()`), per segment
    /// source and funnel region (Euclidean: per boundary segment and Voronoi piece; a superset,
    /// like the union over sources). Empty inside D (δ = 0 < c
    /// there unless c = 0) and in triangles the propagation never reached.
    pub fn level_set(&self, t: usize, c: &SqrtSum) -> Vec<LevelPiece> {
        let mut out = self.level_pieces(t, c, true);
        if self.metric == super::Metric::Euclidean && out.len() > 1 {
            // Pieces inside {δ < c} hold no point of {δ = c} (`proofs/double-filters.md`,
            // "pieces inside the sublevel set"): one site's level curve where another
            // boundary segment is nearer than c. They only add cells.
            let (c_lo, _) = c.enclose_f64();
            if c_lo > 0.0 {
                let c2_lo = (c_lo * c_lo).next_down();
                out.retain(|p| !self.in_sublevel_f64(p, c2_lo));
            }
        }
        out
    }

    /// Is every point of the convex polygon w (rational vertices) certainly within distance
    /// √c2_lo of one boundary segment of D? As for pieces: the distance to a segment is
    /// convex, so over w it is largest at a vertex, and over a vertex's enclosure box at a
    /// corner of the box.
    pub(crate) fn region_in_sublevel_f64(&self, w: &[QPoint], c2_lo: f64) -> bool {
        let mut corners: Vec<[f64; 2]> = Vec::with_capacity(4 * w.len());
        for p in w {
            let e = crate::exact::rational::enclose_f64;
            corners.extend(super::box_corners(&[e(&p[0]), e(&p[1])]));
        }
        self.corners_in_sublevel_f64(&corners, c2_lo)
    }

    /// Are all these points (doubles, exact) certainly within distance √c2_lo of one
    /// boundary segment of D (the same for all)?
    pub(crate) fn corners_in_sublevel_f64(&self, corners: &[[f64; 2]], c2_lo: f64) -> bool {
        if corners.is_empty() || corners.iter().flatten().any(|x| !x.is_finite()) {
            return false;
        }
        let (lo, hi) =
            corners
                .iter()
                .fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(l, h), p| {
                    (
                        [l[0].min(p[0]), l[1].min(p[1])],
                        [h[0].max(p[0]), h[1].max(p[1])],
                    )
                });
        let piece_box = super::Box2 { lo, hi };
        let enc = &self.points.enc;
        self.boundary
            .iter()
            .zip(&self.boundary_box)
            .any(|(&[u, v], b)| {
                piece_box.gap2_lower(b) < c2_lo
                    && corners
                        .iter()
                        .all(|p| super::within_segment_f64(p, &enc[u], &enc[v], c2_lo))
            })
    }

    /// Is every point of the piece certainly within distance √c2_lo of one boundary segment
    /// of D? The piece lies in a box (a segment: in the hull of its ends' boxes; an arc: in
    /// the box of its ends and the extreme points of its circle that lie on it); the distance
    /// to a segment is convex, so its largest value over a box is at a corner. A corner is
    /// certainly within when a point of the segment (at a parameter chosen in doubles, then
    /// enclosed exactly) is, by a certified upper bound.
    fn in_sublevel_f64(&self, piece: &LevelPiece, c2_lo: f64) -> bool {
        let corners: Vec<[f64; 2]> = match piece {
            LevelPiece::Segment(a, b, _) => {
                let mut v = Vec::with_capacity(8);
                for (ex, ey) in [a.enclosure_f64(), b.enclosure_f64()] {
                    v.extend(super::box_corners(&[ex, ey]));
                }
                v
            }
            LevelPiece::Arc(arc) => match arc_box_corners_f64(arc) {
                Some(v) => v.to_vec(),
                None => return false,
            },
        };
        self.corners_in_sublevel_f64(&corners, c2_lo)
    }

    /// [`DistanceField::level_set`] before pruning: every site's level curve in its region
    /// (a larger superset of `{δ = c} ∩ t`; for diagnostics and tests).
    pub fn site_level_set(&self, t: usize, c: &SqrtSum) -> Vec<LevelPiece> {
        self.level_pieces(t, c, false)
    }

    /// Every site's level curve in its region, regions certainly inside {δ < c} left out
    /// when `prune`.
    fn level_pieces(&self, t: usize, c: &SqrtSum, prune: bool) -> Vec<LevelPiece> {
        let mut out = Vec::new();
        for (w, kind) in self.regions_for_level(t, c, prune) {
            match kind.as_ref() {
                SiteKind::Point { c: centre, g, .. } => {
                    if let Some(circle) = Circle::new(centre.clone(), c - g) {
                        out.extend(
                            circle_in_polygon(&circle, &w)
                                .into_iter()
                                .map(LevelPiece::Arc),
                        );
                    }
                }
                SiteKind::Line { n, .. } => {
                    if let Some(level) = kind.line_level(c) {
                        out.extend(line_in_polygon(n, &level, &w));
                    }
                }
            }
        }
        out
    }
}

/// Points of a counter-clockwise arc in doubles (drawing only), `steps` segments.
pub fn arc_polyline_f64(a: &Arc, steps: usize) -> Vec<[f64; 2]> {
    let c = [
        crate::exact::rational::to_f64_approx(&a.circle().center[0]),
        crate::exact::rational::to_f64_approx(&a.circle().center[1]),
    ];
    let p = |q: &RootPoint| [q.x().to_f64_approx(), q.y().to_f64_approx()];
    ccw_arc_points_f64(
        c,
        a.circle().radius.to_f64_approx(),
        p(a.start()),
        p(a.end()),
        a.is_full(),
        steps,
    )
}

/// `steps + 1` points of the counter-clockwise arc of centre c and radius r from s to e (the
/// full circle when `full`), in doubles.
pub fn ccw_arc_points_f64(
    c: [f64; 2],
    r: f64,
    s: [f64; 2],
    e: [f64; 2],
    full: bool,
    steps: usize,
) -> Vec<[f64; 2]> {
    let angle = |p: [f64; 2]| (p[1] - c[1]).atan2(p[0] - c[0]);
    let (s, mut e) = (angle(s), angle(e));
    if full {
        e = s + std::f64::consts::TAU;
    } else {
        while e <= s {
            e += std::f64::consts::TAU;
        }
    }
    let steps = steps.max(1);
    (0..=steps)
        .map(|k| {
            let t = s + (e - s) * k as f64 / steps as f64;
            [c[0] + r * t.cos(), c[1] + r * t.sin()]
        })
        .collect()
}

impl DistanceField {
    /// The sublevel set `{δ < c}` inside triangle t as polygons in doubles, one per funnel
    /// region (arcs sampled): **for drawing only** (the critical regions of `vigil render`).
    pub fn sublevel_polygons_f64(&self, t: usize, c: &SqrtSum) -> Vec<Vec<[f64; 2]>> {
        let f64p = |p: &RootPoint| [p.x().to_f64_approx(), p.y().to_f64_approx()];
        let q64 = |p: &QPoint| {
            [
                crate::exact::rational::to_f64_approx(&p[0]),
                crate::exact::rational::to_f64_approx(&p[1]),
            ]
        };
        let mut out = Vec::new();
        for (w, kind) in self.regions_for_level(t, c, false) {
            let mut poly: Vec<[f64; 2]> = Vec::new();
            match kind.as_ref() {
                SiteKind::Point { c: centre, g, .. } => {
                    let Some(circle) = Circle::new(centre.clone(), c - g) else {
                        continue;
                    };
                    let (parts, arcs) = disc_walk(&circle, &w);
                    if parts.is_empty() {
                        if let Some(Some(a)) = arcs.first() {
                            poly.extend(arc_polyline_f64(a, 48));
                        }
                    }
                    for (k, (entry, exit)) in parts.iter().enumerate() {
                        poly.push(f64p(entry));
                        poly.push(f64p(exit));
                        if let Some(Some(a)) = arcs.get(k) {
                            poly.extend(arc_polyline_f64(a, 24));
                        }
                    }
                }
                SiteKind::Line { n, .. } => {
                    let Some(level) = kind.line_level(c) else {
                        continue;
                    };
                    let val =
                        |p: &QPoint| SqrtSum::from_rational(&n[0] * &p[0] + &n[1] * &p[1]) - &level;
                    for m in 0..w.len() {
                        let (a, b) = (&w[m], &w[(m + 1) % w.len()]);
                        let (fa, fb) = (val(a), val(b));
                        let (na, nb) = (fa.sign() == Sign::Negative, fb.sign() == Sign::Negative);
                        if na {
                            poly.push(q64(a));
                        }
                        if na != nb {
                            let (x, y) = (fa.to_f64_approx(), fb.to_f64_approx());
                            let t = if x == y { 0.0 } else { x / (x - y) };
                            let (pa, pb) = (q64(a), q64(b));
                            poly.push([pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])]);
                        }
                    }
                }
            }
            if poly.len() >= 3 {
                out.push(poly);
            }
        }
        out
    }
}

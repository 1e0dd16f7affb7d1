//! A field's Euclidean queries (by D's boundary segments, screened by certified boxes), kept
//! apart from the geodesic funnels.

use super::boxes::{Box2, SegmentGrid, GRID_MIN_SEGMENTS};
use super::segments::{point_segment_dist2_direct, segment_distance_exact};
use super::{Bound2, DistanceField, Metric, SetDistance};
use crate::exact::rational::enclose_f64;
use crate::exact::{NonNegative, Rational};
use crate::geom::bounds;
use crate::geom::curve::QPoint;

impl DistanceField {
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
    pub(super) fn euclidean_distance_to_triangles(&self, set: &[usize]) -> SetDistance {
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
}

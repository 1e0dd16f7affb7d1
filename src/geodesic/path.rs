//! The exact shortest path (geodesic) between two rational points of a simple polygon P.
//!
//! Chazelle's sleeve: the triangles of the triangulation met by the dual-tree path from a
//! triangle holding `from` to one holding `to`; every shortest path crosses exactly the
//! sleeve's diagonals, in order. The Lee–Preparata funnel then pulls the string through those
//! portals: a deque (left chain, apex, right chain) of polygon vertices, updated by one
//! orientation test per step, each new portal vertex popping chain vertices it sees past and
//! moving the apex along the other chain when it crosses it. The apex only ever moves to
//! portal endpoints, so every bend is a vertex of P and the whole path is rational; every
//! decision is an exact `orient2d_rational` sign, no floating point.
//!
//! Used where a single point-to-point geodesic is wanted (the distance fields of
//! [`super::DistanceField`] measure to a set, not between two points).
//!
//! Degeneracies. A point on a diagonal (an edge or vertex shared by several triangles) may be
//! located in any of them: the sleeve is first trimmed so that neither end lies on a portal,
//! which makes every portal separate `from` from `to` strictly. A portal vertex collinear with
//! the apex and the opposite chain's first vertex moves the apex (the path through that vertex
//! is straight then, as it lies on the segment); the bends where the finished path goes
//! straight (orientation Zero) are then dropped, so the result has no redundant bends.

use crate::exact::predicates::orient2d_rational;
use crate::exact::Sign;
use crate::geom::curve::QPoint;
use crate::geom::triangulation::NONE;
use crate::geom::Triangulation;
use std::collections::VecDeque;

/// The shortest path inside P from `from` to `to` (both rational points of the closed polygon):
/// `from`, the bends (polygon vertices, in order), `to`. `None` when either point is outside P.
/// `[from]` alone when from == to.
pub fn shortest_path(
    points: &[QPoint],
    tri: &Triangulation,
    from: &QPoint,
    to: &QPoint,
) -> Option<Vec<QPoint>> {
    let t_from = locate(points, tri, from)?;
    let t_to = locate(points, tri, to)?;
    if from == to {
        return Some(vec![from.clone()]);
    }
    // Portals (left, right) as seen walking from `from` to `to`.
    let mut portals = sleeve_portals(tri, t_from, t_to)?;
    // Trim: drop leading portals holding `from` and trailing ones holding `to`. Afterwards
    // `from` lies in the first remaining triangle off every portal (the closed parts of P on
    // either side of a diagonal meet only in the diagonal), and so does `to` in the last.
    let on = |[l, r]: [u32; 2], p: &QPoint| on_segment(&points[l as usize], &points[r as usize], p);
    let skip = portals.iter().take_while(|&&e| on(e, from)).count();
    portals.drain(..skip);
    while portals.last().is_some_and(|&e| on(e, to)) {
        portals.pop();
    }

    // Vertex ids: 0..n the polygon's, n = from, n + 1 = to.
    let n = points.len();
    let all: Vec<&QPoint> = points.iter().chain([from, to]).collect();
    let pt = |i: usize| all[i];
    let mut f = Funnel {
        pt: &all,
        apex: n,
        left: VecDeque::new(),
        right: VecDeque::new(),
        bends: Vec::new(),
    };
    if let Some(&[l, r]) = portals.first() {
        // `from` is strictly behind the first portal: orient(from, r, l) > 0.
        f.left.push_back(l as usize);
        f.right.push_back(r as usize);
        for w in portals.windows(2) {
            let ([l0, r0], [l1, r1]) = (w[0], w[1]);
            if l1 != l0 {
                debug_assert_eq!(r1, r0);
                f.add_left(l1 as usize);
            } else {
                debug_assert_ne!(r1, r0);
                f.add_right(r1 as usize);
            }
        }
    }
    // `to` lies in the last triangle beyond the last portal (l, r): it is the left end of the
    // portal (to, r) of the sub-triangle (l, to, r), so it joins as a left vertex.
    f.add_left(n + 1);

    // from, the apex's moves, the left chain (ending at `to`); straight bends dropped.
    let mut ids: Vec<usize> = Vec::with_capacity(f.bends.len() + f.left.len() + 1);
    for id in std::iter::once(n).chain(f.bends).chain(f.left) {
        while ids.len() >= 2
            && orient2d_rational(pt(ids[ids.len() - 2]), pt(ids[ids.len() - 1]), pt(id))
                == Sign::Zero
        {
            ids.pop();
        }
        ids.push(id);
    }
    Some(ids.into_iter().map(|i| pt(i).clone()).collect())
}

/// The funnel: the shortest paths from `apex` to the current portal's endpoints are
/// `apex, left...` and `apex, right...` (`left[0]`, `right[0]` next to the apex); when both are
/// non-empty, `left[0]` is strictly left of the ray apex → `right[0]`. `bends` are the apex's
/// past positions after `from`.
struct Funnel<'a> {
    pt: &'a [&'a QPoint],
    apex: usize,
    left: VecDeque<usize>,
    right: VecDeque<usize>,
    bends: Vec<usize>,
}

impl Funnel<'_> {
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        orient2d_rational(self.pt[a], self.pt[b], self.pt[c])
    }

    /// The new portal is (w, right end): w replaces the left end.
    fn add_left(&mut self, w: usize) {
        // The left chain turns left at each vertex; drop the ones w sees past (Zero: the
        // vertex lies on the segment to w — w is never between, being beyond the portal).
        while let Some(&last) = self.left.back() {
            let prev = match self.left.len() {
                1 => self.apex,
                k => self.left[k - 2],
            };
            if self.orient(prev, last, w) == Sign::Positive {
                break;
            }
            self.left.pop_back();
        }
        if self.left.is_empty() {
            // w is not left of the left chain: it may lie across the right chain, whose
            // vertices then become bends (Zero: the apex moves through a straight bend,
            // dropped at the end).
            while let Some(&r) = self.right.front() {
                if self.orient(self.apex, r, w) == Sign::Positive {
                    break;
                }
                self.bends.push(r);
                self.apex = r;
                self.right.pop_front();
            }
        }
        self.left.push_back(w);
    }

    /// The new portal is (left end, w): the mirror of [`Funnel::add_left`].
    fn add_right(&mut self, w: usize) {
        while let Some(&last) = self.right.back() {
            let prev = match self.right.len() {
                1 => self.apex,
                k => self.right[k - 2],
            };
            if self.orient(prev, last, w) == Sign::Negative {
                break;
            }
            self.right.pop_back();
        }
        if self.right.is_empty() {
            while let Some(&l) = self.left.front() {
                if self.orient(self.apex, l, w) == Sign::Negative {
                    break;
                }
                self.bends.push(l);
                self.apex = l;
                self.left.pop_front();
            }
        }
        self.right.push_back(w);
    }
}

/// A triangle whose closed region holds p, if any.
fn locate(points: &[QPoint], tri: &Triangulation, p: &QPoint) -> Option<usize> {
    tri.triangles().iter().position(|t| {
        let [a, b, c] = t.map(|v| &points[v as usize]);
        orient2d_rational(a, b, p) != Sign::Negative
            && orient2d_rational(b, c, p) != Sign::Negative
            && orient2d_rational(c, a, p) != Sign::Negative
    })
}

/// Is p on the closed segment [a, b]?
fn on_segment(a: &QPoint, b: &QPoint, p: &QPoint) -> bool {
    let between = |k: usize| {
        let (lo, hi) = if a[k] <= b[k] {
            (&a[k], &b[k])
        } else {
            (&b[k], &a[k])
        };
        *lo <= p[k] && p[k] <= *hi
    };
    orient2d_rational(a, b, p) == Sign::Zero && between(0) && between(1)
}

/// The diagonals crossed by the dual-tree path from triangle `s` to `t`, in order, each as
/// (left, right) vertex seen walking from s to t; `None` if t is not reached (never for a
/// validated triangulation: its dual graph is a tree).
fn sleeve_portals(tri: &Triangulation, s: usize, t: usize) -> Option<Vec<[u32; 2]>> {
    let m = tri.triangles().len();
    let mut parent = vec![NONE; m];
    parent[s] = s as u32;
    let mut queue = VecDeque::from([s]);
    while let Some(u) = queue.pop_front() {
        if u == t {
            break;
        }
        for v in tri.neighbors(u) {
            if v != NONE && parent[v as usize] == NONE {
                parent[v as usize] = u as u32;
                queue.push_back(v as usize);
            }
        }
    }
    let mut chain = vec![t];
    let mut cur = t;
    while cur != s {
        cur = *parent.get(cur).filter(|&&p| p != NONE)? as usize;
        chain.push(cur);
    }
    chain.reverse();
    chain
        .windows(2)
        .map(|w| {
            let tv = tri.triangles()[w[0]];
            // Consecutive sleeve triangles are neighbours (BFS parents).
            let k = tri
                .neighbors(w[0])
                .iter()
                .position(|&v| v as usize == w[1])?;
            // Leaving the counter-clockwise triangle across (tv[k], tv[k+1]): its interior is
            // behind, so tv[k + 1] is on the left and tv[k] on the right.
            Some([tv[(k + 1) % 3], tv[k]])
        })
        .collect()
}

//! Exact validation of a polygon ring (SPEC section 1): at least 4 vertices, no repeated
//! vertex, not all collinear, and simple — no two edges meet except consecutive edges at
//! their shared vertex. The simplicity test is a Shamos–Hoey sweep, O(n log n), with every
//! decision an exact predicate. Degenerate cases (vertical edges, collinear chains, vertices
//! touching edges) are handled by the lexicographic order (x, then y), which acts as an
//! infinitesimal rotation of the sweep line.

use crate::error::{EdgeName, InvalidPolygon};
use crate::exact::predicates::{classify_segments, ExactPoints, SegmentIntersection};
use crate::exact::Sign;
use crate::geom::sweep_tree::SweepTree;
use std::cmp::Ordering;

/// Name of edge `e` of an n-ring.
pub fn edge_name(e: usize, n: usize) -> EdgeName {
    EdgeName {
        index: e,
        from: e,
        to: (e + 1) % n,
    }
}

/// Validate the ring `0, 1, …, n-1` of `p` and return its orientation (Positive for
/// counter-clockwise). `describe(i)` renders point i for messages.
pub fn validate_ring<P: ExactPoints>(
    p: &P,
    describe: impl Fn(usize) -> String,
) -> Result<Sign, InvalidPolygon> {
    let n = p.len();
    if n < 4 {
        return Err(InvalidPolygon::TooFewVertices { n });
    }
    // Vertices in lexicographic order (ties by index, so reports are deterministic).
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by(|&a, &b| p.cmp_lex(a as usize, b as usize).then(a.cmp(&b)));
    for w in order.windows(2) {
        if p.same_point(w[0] as usize, w[1] as usize) {
            return Err(InvalidPolygon::RepeatedVertex {
                first: w[0] as usize,
                second: w[1] as usize,
                point: describe(w[0] as usize),
            });
        }
    }
    // All collinear (then no vertex is a strict turn).
    let (a0, a1) = (order[0] as usize, order[n - 1] as usize);
    if (0..n).all(|i| p.orient(a0, a1, i) == Sign::Zero) {
        return Err(InvalidPolygon::AllCollinear { n });
    }
    // Consecutive edges folding back onto each other.
    for v in 0..n {
        let (u, w) = ((v + n - 1) % n, (v + 1) % n);
        if p.orient(u, v, w) == Sign::Zero && p.cmp_lex(u, v) == p.cmp_lex(w, v) {
            return Err(InvalidPolygon::EdgesOverlap {
                e1: edge_name(u, n),
                e2: edge_name(v, n),
            });
        }
    }
    sweep(p, &order)?;
    // The lexicographically smallest vertex is convex; its turn is the ring's orientation.
    // It is never zero here: a zero turn there would make its two edges overlap.
    let v = order[0] as usize;
    let o = p.orient((v + n - 1) % n, v, (v + 1) % n);
    if o == Sign::Zero {
        return Err(InvalidPolygon::ZeroArea);
    }
    Ok(o)
}

/// The Shamos–Hoey sweep over the vertices in lexicographic order. Status: the edges crossing
/// the sweep line, bottom to top. Every pair of edges that become neighbours in the status is
/// classified exactly; the leftmost bad intersection is always found this way before the
/// sweep passes it, so until then the status order is consistent.
fn sweep<P: ExactPoints>(p: &P, order: &[u32]) -> Result<(), InvalidPolygon> {
    let n = p.len();
    // Endpoints of edge e = (e, e+1) as (left, right) in lexicographic order.
    let ends = |e: usize| -> (usize, usize) {
        let (a, b) = (e, (e + 1) % n);
        if p.cmp_lex(a, b) == Ordering::Less {
            (a, b)
        } else {
            (b, a)
        }
    };
    let lr: Vec<(u32, u32)> = (0..n)
        .map(|e| {
            let (l, r) = ends(e);
            (l as u32, r as u32)
        })
        .collect();
    let adjacent = |s: usize, t: usize| s == (t + 1) % n || t == (s + 1) % n;
    let test = |s: usize, t: usize| -> Result<(), InvalidPolygon> {
        if s == t || adjacent(s, t) {
            return Ok(()); // consecutive edges were checked for folding beforehand
        }
        let (a, b) = (s, (s + 1) % n);
        let (c, d) = (t, (t + 1) % n);
        match classify_segments(p, a, b, c, d) {
            SegmentIntersection::Disjoint => Ok(()),
            SegmentIntersection::Cross => Err(InvalidPolygon::EdgesCross {
                e1: edge_name(s.min(t), n),
                e2: edge_name(s.max(t), n),
            }),
            SegmentIntersection::Overlap => Err(InvalidPolygon::EdgesOverlap {
                e1: edge_name(s.min(t), n),
                e2: edge_name(s.max(t), n),
            }),
            SegmentIntersection::Touch { point } => {
                let edge = if point == a || point == b { t } else { s };
                Err(InvalidPolygon::VertexOnEdge {
                    vertex: point,
                    edge: edge_name(edge, n),
                })
            }
        }
    };
    let mut tree = SweepTree::with_capacity(64);
    let mut handle = vec![u32::MAX; n];
    for &v in order {
        let v = v as usize;
        let incident = [(v + n - 1) % n, v];
        for &e in &incident {
            if lr[e].1 as usize == v {
                let h = handle[e];
                let above = tree.next(h).map(|x| tree.item(x) as usize);
                let below = tree.prev(h).map(|x| tree.item(x) as usize);
                tree.remove(h);
                if let (Some(a), Some(b)) = (above, below) {
                    test(a, b)?;
                }
            }
        }
        for &e in &incident {
            if lr[e].0 as usize != v {
                continue;
            }
            let re = lr[e].1 as usize;
            let h = tree.insert_by(e as u32, |t| {
                let t = t as usize;
                let (lt, rt) = (lr[t].0 as usize, lr[t].1 as usize);
                let o = if lt == v {
                    // Both start at v: order by direction.
                    p.orient(v, rt, re)
                } else {
                    p.orient(lt, rt, v)
                };
                match o {
                    Sign::Positive => Ok(false), // e is above t
                    Sign::Negative => Ok(true),
                    Sign::Zero if lt == v => Err(InvalidPolygon::EdgesOverlap {
                        e1: edge_name(e.min(t), n),
                        e2: edge_name(e.max(t), n),
                    }),
                    Sign::Zero => Err(InvalidPolygon::VertexOnEdge {
                        vertex: v,
                        edge: edge_name(t, n),
                    }),
                }
            })?;
            handle[e] = h;
            if let Some(a) = tree.next(h) {
                test(e, tree.item(a) as usize)?;
            }
            if let Some(b) = tree.prev(h) {
                test(e, tree.item(b) as usize)?;
            }
        }
    }
    Ok(())
}

/// Reference O(n²) simplicity test: every pair of edges classified exactly. For tests and
/// for cross-checking the sweep on small inputs.
pub fn validate_ring_brute_force<P: ExactPoints>(p: &P) -> Result<(), InvalidPolygon> {
    let n = p.len();
    if n < 4 {
        return Err(InvalidPolygon::TooFewVertices { n });
    }
    for i in 0..n {
        for j in i + 1..n {
            if p.same_point(i, j) {
                return Err(InvalidPolygon::RepeatedVertex {
                    first: i,
                    second: j,
                    point: String::new(),
                });
            }
        }
    }
    for s in 0..n {
        for t in s + 1..n {
            let (a, b, c, d) = (s, (s + 1) % n, t, (t + 1) % n);
            let r = classify_segments(p, a, b, c, d);
            let adjacent = t == s + 1 || (s == 0 && t == n - 1);
            let bad = if adjacent {
                r == SegmentIntersection::Overlap
            } else {
                r != SegmentIntersection::Disjoint
            };
            if bad {
                return Err(InvalidPolygon::EdgesCross {
                    e1: edge_name(s, n),
                    e2: edge_name(t, n),
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::predicates::I128Points;

    fn check(v: &[[i128; 2]]) -> Result<Sign, InvalidPolygon> {
        validate_ring(&I128Points(v), |i| format!("{:?}", v[i]))
    }

    #[test]
    fn squares_and_orientation() {
        assert_eq!(check(&[[0, 0], [1, 0], [1, 1], [0, 1]]), Ok(Sign::Positive));
        assert_eq!(check(&[[0, 0], [0, 1], [1, 1], [1, 0]]), Ok(Sign::Negative));
        // Collinear consecutive vertices are legal.
        assert_eq!(
            check(&[[0, 0], [1, 0], [2, 0], [2, 2], [0, 2], [0, 1]]),
            Ok(Sign::Positive)
        );
    }

    #[test]
    fn named_failures() {
        assert!(matches!(
            check(&[[0, 0], [1, 0], [0, 1]]),
            Err(InvalidPolygon::TooFewVertices { n: 3 })
        ));
        assert!(matches!(
            check(&[[0, 0], [2, 0], [0, 2], [2, 2]]),
            Err(InvalidPolygon::EdgesCross { .. })
        ));
        assert!(matches!(
            check(&[[0, 0], [2, 0], [2, 2], [0, 0], [0, 2]]),
            Err(InvalidPolygon::RepeatedVertex {
                first: 0,
                second: 3,
                ..
            })
        ));
        assert!(matches!(
            check(&[[0, 0], [1, 0], [2, 0], [3, 0]]),
            Err(InvalidPolygon::AllCollinear { .. })
        ));
        // Vertex 4 (1,0)... touches edge 0.
        assert!(matches!(
            check(&[[0, 0], [2, 0], [2, 2], [1, 1], [1, 0], [0, 2]]),
            Err(_)
        ));
        // A spike folding back along itself.
        assert!(matches!(
            check(&[[0, 0], [2, 0], [2, 2], [3, 2], [1, 2], [0, 2]]),
            Err(InvalidPolygon::EdgesOverlap { .. })
        ));
    }

    #[test]
    fn sweep_agrees_with_brute_force_on_random_rings() {
        let mut s = 99u64;
        let mut simple = 0;
        for round in 0..40000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let n = 4 + (s >> 60) as usize % 5;
            let m = [3, 4, 6][round % 3];
            let mut v = Vec::new();
            for _ in 0..n {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                v.push([((s >> 20) % m) as i128, ((s >> 40) % m) as i128]);
            }
            let p = I128Points(&v);
            let fast = validate_ring(&p, |_| String::new());
            let slow = validate_ring_brute_force(&p);
            let fast_ok = match &fast {
                Ok(_) => true,
                Err(InvalidPolygon::AllCollinear { .. }) => false,
                Err(_) => false,
            };
            assert_eq!(
                fast_ok,
                slow.is_ok(),
                "{v:?}: sweep {fast:?}, brute force {slow:?}"
            );
            simple += fast_ok as usize;
        }
        assert!(simple > 1000, "too few simple samples: {simple}");
    }
}

//! Exact validation of a polygon ring (SPEC section 1): at least 4 vertices, no repeated
//! vertex, not all collinear, and simple — no two edges meet except consecutive edges at
//! their shared vertex. The simplicity test is a Shamos–Hoey sweep, O(n log n), with every
//! decision an exact predicate. Degenerate cases (vertical edges, collinear chains, vertices
//! touching edges) are handled by the lexicographic order (x, then y), which acts as an
//! infinitesimal rotation of the sweep line.

use crate::error::{EdgeName, InvalidPolygon};
use crate::exact::predicates::{classify_segments, ExactPoints, SegmentIntersection};
use crate::exact::Sign;
use crate::geom::polygon::{pred, succ};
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
    let order = p.lex_order();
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
        let (u, w) = (pred(v, n), succ(v, n));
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
        let (a, b) = (e, succ(e, n));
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
    let adjacent = |s: usize, t: usize| s == succ(t, n) || t == succ(s, n);
    let test = |s: usize, t: usize| -> Result<(), InvalidPolygon> {
        if s == t || adjacent(s, t) {
            return Ok(()); // consecutive edges were checked for folding beforehand
        }
        let (a, b) = (s, succ(s, n));
        let (c, d) = (t, succ(t, n));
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
    // Insert edge e, which starts at its left endpoint v (the current event), by comparing v
    // with the active edges; v on an active edge is a touching vertex.
    let insert_by_search = |tree: &mut SweepTree, e: usize| -> Result<u32, InvalidPolygon> {
        let v = lr[e].0 as usize;
        tree.insert_by(e as u32, |t| {
            let t = t as usize;
            let (lt, rt) = (lr[t].0 as usize, lr[t].1 as usize);
            match p.orient(lt, rt, v) {
                Sign::Positive => Ok(false), // v, hence e, is above t
                Sign::Negative => Ok(true),
                Sign::Zero => Err(InvalidPolygon::VertexOnEdge {
                    vertex: v,
                    edge: edge_name(t, n),
                }),
            }
        })
    };
    for &v in order {
        let v = v as usize;
        let incident = [pred(v, n), v];
        let ends_here = |e: usize| lr[e].1 as usize == v;
        // A pass-through vertex (one edge ends, the other starts): the new edge takes the old
        // one's place in the status, as nothing else passes through v in a simple polygon
        // (an edge through v would be adjacent to the old one and was tested against it).
        if ends_here(incident[0]) != ends_here(incident[1]) {
            let (old, new) = if ends_here(incident[0]) {
                (incident[0], incident[1])
            } else {
                (incident[1], incident[0])
            };
            let h = handle[old];
            tree.replace(h, new as u32);
            handle[new] = h;
            if let Some(a) = tree.next(h) {
                test(new, tree.item(a) as usize)?;
            }
            if let Some(b) = tree.prev(h) {
                test(new, tree.item(b) as usize)?;
            }
            continue;
        }
        for &e in &incident {
            if ends_here(e) {
                let h = handle[e];
                let above = tree.next(h).map(|x| tree.item(x) as usize);
                let below = tree.prev(h).map(|x| tree.item(x) as usize);
                tree.remove(h);
                if let (Some(a), Some(b)) = (above, below) {
                    test(a, b)?;
                }
            }
        }
        let starts = |e: usize| lr[e].0 as usize == v;
        if starts(incident[0]) && starts(incident[1]) {
            let [e, f] = incident;
            // Both edges start here: insert e by search, then f right next to it (no edge can
            // lie between two edges leaving the same vertex).
            let he = insert_by_search(&mut tree, e)?;
            handle[e] = he;
            let above = match p.orient(v, lr[e].1 as usize, lr[f].1 as usize) {
                Sign::Positive => true,
                Sign::Negative => false,
                Sign::Zero => {
                    return Err(InvalidPolygon::EdgesOverlap {
                        e1: edge_name(e.min(f), n),
                        e2: edge_name(e.max(f), n),
                    })
                }
            };
            let hf = tree.insert_next_to(he, f as u32, above);
            handle[f] = hf;
            for h in [he, hf] {
                let x = tree.item(h) as usize;
                if let Some(a) = tree.next(h) {
                    test(x, tree.item(a) as usize)?;
                }
                if let Some(b) = tree.prev(h) {
                    test(x, tree.item(b) as usize)?;
                }
            }
            continue;
        }
        for e in incident.into_iter().filter(|&e| starts(e)) {
            let h = insert_by_search(&mut tree, e)?;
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
        // Vertex 4 = (1, 0) lies on edge 0.
        assert!(matches!(
            check(&[[0, 0], [2, 0], [2, 2], [1, 1], [1, 0], [0, 2]]),
            Err(InvalidPolygon::VertexOnEdge {
                vertex: 4,
                edge: EdgeName { index: 0, .. }
            })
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

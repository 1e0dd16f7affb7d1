//! spade's constrained Delaunay triangulation, for exact-double coordinates (its predicates
//! are then exact). Validation runs first, so spade never sees duplicates (which it would
//! merge, shifting indices) or crossing constraints (on which it panics).

use crate::geom::Polygon;
use spade::handles::FixedVertexHandle;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation as _};

/// Interior triangles (input indices, counter-clockwise) of the CDT of `poly`, whose stored
/// coordinates must be exact doubles in the safe range.
pub fn triangulate(poly: &Polygon, pts: &[[f64; 2]]) -> Result<Vec<[u32; 3]>, String> {
    let n = pts.len();
    let verts: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p[0], p[1])).collect();
    let edges: Vec<[usize; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
    let mut conflicts = 0usize;
    let cdt =
        ConstrainedDelaunayTriangulation::<Point2<f64>>::try_bulk_load_cdt(verts, edges, |_| {
            conflicts += 1
        })
        .map_err(|e| format!("spade refused the points: {e:?}"))?;
    if cdt.num_vertices() != n || conflicts != 0 {
        return Err(format!(
            "spade merged points or found {conflicts} conflicting constraints on a validated polygon"
        ));
    }
    // Flood-fill the interior from the face left of one counter-clockwise boundary edge,
    // never crossing a constraint edge. One seed suffices: the interior triangles are
    // connected through diagonals (the dual graph is a tree); the count is checked after.
    let mut seen = vec![false; cdt.num_all_faces()];
    let mut stack = Vec::with_capacity(64);
    let (v, w) = (0, poly.next(0));
    let e = cdt
        .get_edge_from_neighbors(
            FixedVertexHandle::from_index(v),
            FixedVertexHandle::from_index(w),
        )
        .ok_or_else(|| format!("spade's CDT lacks the polygon edge {v}-{w}"))?;
    let f = e
        .face()
        .as_inner()
        .ok_or_else(|| format!("the polygon edge {v}-{w} has no interior triangle"))?;
    seen[f.fix().index()] = true;
    stack.push(f);
    let mut out = Vec::with_capacity(n.saturating_sub(2));
    while let Some(f) = stack.pop() {
        out.push(f.vertices().map(|v| v.fix().index() as u32));
        for e in f.adjacent_edges() {
            if e.is_constraint_edge() {
                continue;
            }
            if let Some(g) = e.rev().face().as_inner() {
                if !seen[g.fix().index()] {
                    seen[g.fix().index()] = true;
                    stack.push(g);
                }
            }
        }
    }
    Ok(out)
}

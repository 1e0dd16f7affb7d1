//! A triangulation of the polygon: topology only (vertex indices), separate from geometry.
//!
//! Triangles are stored counter-clockwise, rotated so their smallest vertex index comes first,
//! and sorted; so every producer (spade's CDT, the exact monotone fallback, a user-given
//! diagonal set) yields the same listing for the same triangulation, and all commands report
//! the same triangles in the same order. The dual graph (triangles adjacent across diagonals)
//! is a tree; the fan of a vertex is the path of triangles around it, ordered by walking from
//! the triangle holding the boundary edge (v, next(v)) across the edges at v (SPEC section 3),
//! never by sorting angles.

use crate::exact::predicates::ExactPoints;
use crate::exact::{Rational, Sign};
use crate::geom::Polygon;
use crate::with_points;
use num_traits::Zero;

/// Marks "no neighbour" (a polygon edge) in [`Triangulation::neighbors`].
pub const NONE: u32 = u32::MAX;

/// Which procedure produced a triangulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// spade's constrained Delaunay triangulation (exact-double coordinates).
    SpadeCdt,
    /// The exact monotone-partition triangulation (any coordinates).
    Monotone,
    /// vigil's own constrained Delaunay triangulation: the monotone triangulation made
    /// Delaunay by Lawson flips with the exact incircle predicate (any coordinates).
    Cdt,
    /// Given by the scene, validated exactly.
    Given,
}

impl Method {
    pub fn as_str(self) -> &'static str {
        match self {
            Method::SpadeCdt => "spade-cdt",
            Method::Monotone => "monotone",
            Method::Cdt => "vigil-cdt",
            Method::Given => "given",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Triangulation {
    n: usize,
    triangles: Vec<[u32; 3]>,
    /// `neighbors[t][k]`: the triangle across edge (t[k], t[k+1 mod 3]), or [`NONE`].
    neighbors: Vec<[u32; 3]>,
    diagonals: Vec<[u32; 2]>,
    fan_offsets: Vec<u32>,
    fan_items: Vec<u32>,
    method: Method,
}

impl Triangulation {
    /// Build from triangles (vertex indices, each counter-clockwise) and check that they form
    /// a triangulated disk bounded by the polygon: n - 2 triangles, each polygon edge in
    /// exactly one triangle (traversed as (v, next(v))), every other edge in exactly two with
    /// opposite directions, the dual graph connected, and fans walkable. With
    /// [`check_geometry`] (every triangle strictly counter-clockwise) this certifies a valid
    /// triangulation (`proofs/triangulation-check.md`).
    pub fn from_triangles(
        poly: &Polygon,
        mut tris: Vec<[u32; 3]>,
        method: Method,
    ) -> Result<Triangulation, String> {
        let n = poly.n();
        if tris.len() != n - 2 {
            return Err(format!(
                "expected {} triangles, found {}",
                n - 2,
                tris.len()
            ));
        }
        for t in tris.iter_mut() {
            if t.iter().any(|&v| v as usize >= n) {
                return Err(format!("triangle {t:?} has a vertex index out of range"));
            }
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(format!("triangle {t:?} repeats a vertex"));
            }
            // Smallest index first, orientation kept.
            *t = if t[0] < t[1] && t[0] < t[2] {
                *t
            } else if t[1] < t[2] {
                [t[1], t[2], t[0]]
            } else {
                [t[2], t[0], t[1]]
            };
        }
        // Sort by one integer key per triangle (cheaper than comparing arrays).
        tris.sort_unstable_by_key(|t| {
            ((t[0] as u128) << 64) | ((t[1] as u128) << 32) | t[2] as u128
        });
        // Match half-edges: bucket them by their smaller endpoint (a counting sort), then pair
        // them within each bucket by the larger one. O(n + sum of b log b) for bucket sizes b.
        let mut start = vec![0u32; n + 1];
        for t in &tris {
            for k in 0..3 {
                start[t[k].min(t[(k + 1) % 3]) as usize + 1] += 1;
            }
        }
        for v in 0..n {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut half = vec![(0u32, 0u32, 0u8); 3 * tris.len()]; // (larger endpoint, triangle, k)
        for (ti, t) in tris.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let slot = &mut fill[a.min(b) as usize];
                half[*slot as usize] = (a.max(b), ti as u32, k as u8);
                *slot += 1;
            }
        }
        let mut neighbors = vec![[NONE; 3]; tris.len()];
        let mut diagonals = Vec::with_capacity(n.saturating_sub(3));
        let mut boundary = 0usize;
        for a in 0..n {
            let bucket = &mut half[start[a] as usize..start[a + 1] as usize];
            if bucket.len() <= 12 {
                // Buckets are tiny on average (a vertex's degree): insertion sort inline.
                for i in 1..bucket.len() {
                    let mut j = i;
                    while j > 0 && bucket[j - 1] > bucket[j] {
                        bucket.swap(j - 1, j);
                        j -= 1;
                    }
                }
            } else {
                bucket.sort_unstable();
            }
            let mut i = 0;
            while i < bucket.len() {
                let mut j = i + 1;
                while j < bucket.len() && bucket[j].0 == bucket[i].0 {
                    j += 1;
                }
                let (b, t0, k0) = bucket[i];
                let b = b as usize;
                let from0 = tris[t0 as usize][k0 as usize] as usize;
                match j - i {
                    1 => {
                        if !poly.is_edge(a, b) {
                            return Err(format!(
                                "edge {a}-{b} is not a polygon edge but borders only one triangle"
                            ));
                        }
                        if poly.next(from0) != (if from0 == a { b } else { a }) {
                            return Err(format!(
                                "polygon edge {a}-{b} is traversed clockwise by its triangle"
                            ));
                        }
                        boundary += 1;
                    }
                    2 => {
                        let (_, t1, k1) = bucket[i + 1];
                        let from1 = tris[t1 as usize][k1 as usize] as usize;
                        if poly.is_edge(a, b) {
                            return Err(format!("polygon edge {a}-{b} borders two triangles"));
                        }
                        if from0 == from1 {
                            return Err(format!("edge {a}-{b} has two triangles on the same side"));
                        }
                        neighbors[t0 as usize][k0 as usize] = t1;
                        neighbors[t1 as usize][k1 as usize] = t0;
                        diagonals.push([a as u32, b as u32]);
                    }
                    m => return Err(format!("edge {a}-{b} borders {m} triangles")),
                }
                i = j;
            }
        }
        if boundary != n {
            return Err(format!(
                "{boundary} of the {n} polygon edges border a triangle"
            ));
        }
        // Dual graph connected (with n - 3 dual edges on n - 2 nodes: a tree).
        let mut seen = vec![false; tris.len()];
        let mut stack = vec![0u32];
        seen[0] = true;
        let mut count = 1;
        while let Some(t) = stack.pop() {
            for &u in &neighbors[t as usize] {
                if u != NONE && !seen[u as usize] {
                    seen[u as usize] = true;
                    count += 1;
                    stack.push(u);
                }
            }
        }
        if count != tris.len() {
            return Err(format!(
                "the dual graph is disconnected ({count} of {} triangles reached)",
                tris.len()
            ));
        }
        let (fan_offsets, fan_items) = walk_fans(poly, &tris, &neighbors)?;
        Ok(Triangulation {
            n,
            triangles: tris,
            neighbors,
            diagonals,
            fan_offsets,
            fan_items,
            method,
        })
    }

    pub fn n(&self) -> usize {
        self.n
    }

    /// Triangles, counter-clockwise, canonical order.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// Neighbours of triangle `t` across its edges (t[k], t[k+1]); [`NONE`] on polygon edges.
    pub fn neighbors(&self, t: usize) -> [u32; 3] {
        self.neighbors[t]
    }

    /// Diagonals (i < j), sorted.
    pub fn diagonals(&self) -> &[[u32; 2]] {
        &self.diagonals
    }

    /// Triangles incident to `v`, from the one holding edge (v, next(v)) to the one holding
    /// (prev(v), v).
    pub fn fan(&self, v: usize) -> &[u32] {
        &self.fan_items[self.fan_offsets[v] as usize..self.fan_offsets[v + 1] as usize]
    }

    pub fn method(&self) -> Method {
        self.method
    }

    /// Dual tree edges (t, u) with t < u, one per diagonal.
    pub fn dual_edges(&self) -> Vec<[u32; 2]> {
        let mut out = Vec::with_capacity(self.diagonals.len());
        for (t, nb) in self.neighbors.iter().enumerate() {
            for &u in nb {
                if u != NONE && (t as u32) < u {
                    out.push([t as u32, u]);
                }
            }
        }
        out
    }

    /// Is {a, b} an edge of the triangulation (a polygon edge or a diagonal)?
    pub fn has_edge(&self, poly: &Polygon, a: usize, b: usize) -> bool {
        if poly.is_edge(a, b) {
            return true;
        }
        let key = [a.min(b) as u32, a.max(b) as u32];
        self.diagonals.binary_search(&key).is_ok()
    }

    /// Twice the total area of the triangles in input units, exactly (for checks).
    pub fn twice_area(&self, poly: &Polygon) -> Rational {
        let mut s = Rational::zero();
        for t in &self.triangles {
            let [a, b, c] = t.map(|v| poly.point(v as usize));
            s += (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0]);
        }
        s
    }
}

/// Every triangle strictly counter-clockwise, by exact orientation.
pub fn check_geometry(poly: &Polygon, tris: &[[u32; 3]]) -> Result<(), String> {
    with_points!(poly.coords(), p => {
        for t in tris {
            match p.orient(t[0] as usize, t[1] as usize, t[2] as usize) {
                Sign::Positive => {}
                Sign::Zero => return Err(format!("triangle {t:?} has zero area")),
                Sign::Negative => return Err(format!("triangle {t:?} is clockwise")),
            }
        }
        Ok(())
    })
}

fn walk_fans(
    poly: &Polygon,
    tris: &[[u32; 3]],
    neighbors: &[[u32; 3]],
) -> Result<(Vec<u32>, Vec<u32>), String> {
    let n = poly.n();
    // The triangle holding half-edge (v, next(v)), for each v.
    let mut start = vec![NONE; n];
    for (ti, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k] as usize, t[(k + 1) % 3] as usize);
            if poly.next(a) == b {
                start[a] = ti as u32;
            }
        }
    }
    let mut offsets = Vec::with_capacity(n + 1);
    let mut items = Vec::with_capacity(3 * tris.len());
    offsets.push(0u32);
    for (v, &first) in start.iter().enumerate() {
        let mut t = first;
        if t == NONE {
            return Err(format!("no triangle holds the boundary edge at vertex {v}"));
        }
        let mut steps = 0;
        loop {
            items.push(t);
            steps += 1;
            if steps > tris.len() {
                return Err(format!("the fan of vertex {v} does not close"));
            }
            let tri = tris[t as usize];
            let Some(k) = (0..3).find(|&k| tri[k] as usize == v) else {
                return Err(format!("fan walk at vertex {v} left the fan"));
            };
            // Cross the edge (t[k+2], v), the one after (v, t[k+1]) counter-clockwise.
            let e = (k + 2) % 3;
            let u = neighbors[t as usize][e];
            if u == NONE {
                if tri[e] as usize != poly.prev(v) {
                    return Err(format!(
                        "the fan of vertex {v} ends before the edge to its predecessor"
                    ));
                }
                break;
            }
            t = u;
        }
        offsets.push(items.len() as u32);
    }
    if items.len() != 3 * tris.len() {
        return Err("fans do not cover every triangle corner exactly once".into());
    }
    Ok((offsets, items))
}

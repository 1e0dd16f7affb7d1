//! Lawson's flip algorithm: from any triangulation of the polygon to a constrained Delaunay
//! triangulation (polygon edges are the constraints), with the exact incircle predicate.
//!
//! An interior edge ab with triangles (a, b, c) and (b, a, d) is *illegal* when d lies
//! strictly inside the circle through a, b, c; the quadrilateral a d b c is then strictly
//! convex, and flipping ab to cd makes both new triangles legal locally. Every flip strictly
//! increases the sorted angle vector, so the process ends, at a triangulation with no illegal
//! edge: a CDT (Lee and Lin 1986; Chew 1989). Cocircular ties are left as they are, so the
//! result depends deterministically on the starting triangulation.

use crate::exact::predicates::ExactPoints;
use crate::exact::Sign;
use crate::geom::triangulation::NONE;
use crate::geom::Triangulation;

/// Flip `tri` to a constrained Delaunay triangulation. Returns triangles (counter-clockwise)
/// and the number of flips.
pub fn to_delaunay<P: ExactPoints>(
    p: &P,
    tri: &Triangulation,
) -> Result<(Vec<[u32; 3]>, usize), String> {
    let mut t: Vec<[u32; 3]> = tri.triangles().to_vec();
    let mut nb: Vec<[u32; 3]> = (0..t.len()).map(|i| tri.neighbors(i)).collect();
    // Every interior edge once, as (triangle, slot, from, to) so stale entries are skipped.
    let mut stack: Vec<(u32, u8, u32, u32)> = Vec::with_capacity(t.len());
    for (i, n) in nb.iter().enumerate() {
        for k in 0..3 {
            if n[k] != NONE && (i as u32) < n[k] {
                stack.push((i as u32, k as u8, t[i][k], t[i][(k + 1) % 3]));
            }
        }
    }
    let mut flips = 0usize;
    // Each flip removes an illegal edge; a safety bound far above any real count (the flip
    // graph of n points has O(n^2) diameter) turns a bug into an error instead of a hang.
    let limit = 8 * t.len().max(16) * t.len().max(16);
    while let Some((ti, k, a, b)) = stack.pop() {
        let (ti, k) = (ti as usize, k as usize);
        if t[ti][k] != a || t[ti][(k + 1) % 3] != b {
            continue; // this edge was flipped away since it was pushed
        }
        let ui = nb[ti][k];
        if ui == NONE {
            continue;
        }
        let ui = ui as usize;
        let c = t[ti][(k + 2) % 3];
        let j = (0..3)
            .find(|&j| t[ui][j] == b && t[ui][(j + 1) % 3] == a)
            .ok_or("flip: neighbour tables are inconsistent")?;
        let d = t[ui][(j + 2) % 3];
        if p.incircle(a as usize, b as usize, c as usize, d as usize) != Sign::Positive {
            continue;
        }
        flips += 1;
        if flips > limit {
            return Err("flip: too many flips (a bug)".into());
        }
        // Outer neighbours: across (b, c) and (c, a) in t; across (a, d) and (d, b) in u.
        let n_bc = nb[ti][(k + 1) % 3];
        let n_ca = nb[ti][(k + 2) % 3];
        let n_ad = nb[ui][(j + 1) % 3];
        let n_db = nb[ui][(j + 2) % 3];
        // New t = (a, d, c), new u = (d, b, c); both counter-clockwise (quad a d b c).
        t[ti] = [a, d, c];
        nb[ti] = [n_ad, ui as u32, n_ca];
        t[ui] = [d, b, c];
        nb[ui] = [n_db, n_bc, ti as u32];
        // The triangle across (b, c) now sees u, not t.
        let repoint = |nb: &mut Vec<[u32; 3]>, w: u32, from: usize, to: usize| {
            if w != NONE {
                for x in nb[w as usize].iter_mut() {
                    if *x == from as u32 {
                        *x = to as u32;
                    }
                }
            }
        };
        repoint(&mut nb, n_bc, ti, ui);
        repoint(&mut nb, n_ad, ui, ti);
        for (tt, s) in [(ti, 0usize), (ti, 2), (ui, 0), (ui, 1)] {
            if nb[tt][s] != NONE {
                stack.push((tt as u32, s as u8, t[tt][s], t[tt][(s + 1) % 3]));
            }
        }
    }
    Ok((t, flips))
}

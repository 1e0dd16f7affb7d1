//! Triangulating the polygon (SPEC section 3): spade's CDT when the stored coordinates are
//! exact doubles, the exact monotone triangulation otherwise, or a user-given set of
//! diagonals validated exactly. Every result is checked by [`Triangulation::from_triangles`]
//! and [`check_geometry`] before it is returned; a failure there is an internal error.

pub mod cdt;
pub mod faces;
pub mod flip;
pub mod monotone;

use crate::error::{Error, SceneError};
use crate::geom::coords::Coords;
use crate::geom::triangulation::{check_geometry, Method};
use crate::geom::{Polygon, Triangulation};
use crate::with_points;
use monotone::Ranked;

/// Largest polygon for which `auto` uses spade's CDT. spade's Delaunay construction is
/// quadratic on comb-like point sets (measured: a 10^5-vertex comb takes 2.5 s, 2·10^5 take
/// 10 s, where vigil's CDT needs 0.1 s); up to this size even that worst case stays near
/// 0.1 s.
pub const SPADE_MAX_VERTICES: usize = 20_000;

/// Which triangulator to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Triangulator {
    /// A constrained Delaunay triangulation: spade's for exact-double coordinates up to
    /// `SPADE_MAX_VERTICES` vertices, vigil's own (monotone + exact flips) otherwise.
    #[default]
    Auto,
    /// spade's constrained Delaunay triangulation (exact-double coordinates only).
    Spade,
    /// vigil's constrained Delaunay triangulation: monotone, then Lawson flips with the exact
    /// incircle predicate (any coordinates).
    Cdt,
    /// The exact monotone-partition triangulation, not Delaunay (any coordinates).
    Monotone,
}

/// Triangulate `poly` with the chosen method.
pub fn triangulate(poly: &Polygon, how: Triangulator) -> Result<Triangulation, Error> {
    let use_spade = match (how, poly.coords()) {
        (Triangulator::Spade, Coords::F64(_)) => true,
        (Triangulator::Spade, _) => {
            return Err(Error::Scene(SceneError::Triangulation(
                "the spade triangulator needs coordinates that are exact doubles (after scaling); use --triangulator cdt, monotone or auto".into(),
            )))
        }
        (Triangulator::Auto, Coords::F64(_)) => poly.n() <= SPADE_MAX_VERTICES,
        _ => false,
    };
    let fail = |m: Method, e: String| {
        Error::Internal(format!(
            "{} triangulation failed its check: {e}",
            m.as_str()
        ))
    };
    if use_spade {
        if let Coords::F64(pts) = poly.coords() {
            // spade is a dependency: if it ever panics or returns something that fails the
            // exact check on a validated polygon, vigil's own CDT takes over (with `auto`).
            // Invariant: not a default but the error: a panic in spade becomes Err, handled
            // below as spade's own errors are (auto: vigil's CDT; spade: internal error).
            let attempt = std::panic::catch_unwind(|| cdt::triangulate(poly, pts))
                .unwrap_or_else(|_| Err("spade panicked".into()))
                .and_then(|tris| finish(poly, tris, Method::SpadeCdt));
            match attempt {
                Ok(t) => return Ok(t),
                Err(e) if how == Triangulator::Spade => return Err(fail(Method::SpadeCdt, e)),
                Err(_) => {}
            }
        }
    }
    let mono = finish(poly, monotone_triangles(poly)?, Method::Monotone)
        .map_err(|e| fail(Method::Monotone, e))?;
    if how == Triangulator::Monotone {
        return Ok(mono);
    }
    let (tris, _flips) =
        with_points!(poly.coords(), p => flip::to_delaunay(p, &mono)).map_err(Error::Internal)?;
    finish(poly, tris, Method::Cdt).map_err(|e| fail(Method::Cdt, e))
}

fn ccw_index(poly: &Polygon) -> Vec<u32> {
    (0..poly.n())
        .map(|r| poly.vertex_of_rank(r) as u32)
        .collect()
}

fn monotone_triangles(poly: &Polygon) -> Result<Vec<[u32; 3]>, Error> {
    let idx = ccw_index(poly);
    let ranked = with_points!(poly.coords(), p => monotone::triangulate(&Ranked { p, idx: &idx }));
    let tris = ranked.map_err(Error::Internal)?;
    Ok(tris
        .into_iter()
        .map(|t| t.map(|r| idx[r as usize]))
        .collect())
}

fn finish(poly: &Polygon, tris: Vec<[u32; 3]>, method: Method) -> Result<Triangulation, String> {
    check_geometry(poly, &tris)?;
    Triangulation::from_triangles(poly, tris, method)
}

/// Build the triangulation given by `diagonals` (input vertex indices), validating it exactly:
/// n - 3 distinct diagonals, none a polygon edge, pairwise non-crossing (combinatorially, which
/// for diagonals of a simple polygon is the same as geometrically), and every resulting
/// triangle strictly counter-clockwise — which together certify that the diagonals lie inside
/// the polygon and pass through no vertex (`proofs/triangulation-check.md`).
pub fn from_diagonals(poly: &Polygon, diagonals: &[[usize; 2]]) -> Result<Triangulation, Error> {
    let n = poly.n();
    let bad = |m: String| Error::Scene(SceneError::Triangulation(m));
    if diagonals.len() != n - 3 {
        return Err(bad(format!(
            "a triangulation of {n} vertices has {} diagonals, the scene gives {}",
            n - 3,
            diagonals.len()
        )));
    }
    let mut seen = std::collections::HashSet::with_capacity(diagonals.len());
    let mut chords = Vec::with_capacity(diagonals.len());
    for (k, &[a, b]) in diagonals.iter().enumerate() {
        if a >= n || b >= n {
            return Err(bad(format!(
                "diagonal {k} ({a}-{b}) names a vertex that does not exist (n = {n})"
            )));
        }
        if a == b {
            return Err(bad(format!(
                "diagonal {k} ({a}-{b}) joins a vertex to itself"
            )));
        }
        if poly.is_edge(a, b) {
            return Err(bad(format!("diagonal {k} ({a}-{b}) is a polygon edge")));
        }
        if !seen.insert((a.min(b), a.max(b))) {
            return Err(bad(format!("diagonal {k} ({a}-{b}) is listed twice")));
        }
        chords.push([poly.ccw_rank(a) as u32, poly.ccw_rank(b) as u32]);
    }
    let idx = ccw_index(poly);
    if let Some((c1, c2)) = faces::find_crossing(&chords) {
        let name = |c: [u32; 2]| format!("{}-{}", idx[c[0] as usize], idx[c[1] as usize]);
        return Err(bad(format!(
            "diagonals {} and {} cross",
            name(c1),
            name(c2)
        )));
    }
    let faces = faces::faces_of_chords(n, &chords).map_err(Error::Internal)?;
    let mut tris = Vec::with_capacity(n - 2);
    for f in faces {
        if f.len() != 3 {
            return Err(Error::Internal(format!(
                "a face of {} vertices among n - 3 non-crossing diagonals",
                f.len()
            )));
        }
        tris.push([idx[f[0] as usize], idx[f[1] as usize], idx[f[2] as usize]]);
    }
    if let Err(e) = check_geometry(poly, &tris) {
        return Err(bad(format!(
            "the diagonals do not triangulate the polygon: {e} (a diagonal leaves the polygon or runs through a vertex)"
        )));
    }
    Triangulation::from_triangles(poly, tris, Method::Given).map_err(Error::Internal)
}

//! Combinatorial steering of deployments away from r_max = 0 (issue 8).
//!
//! A triangle with a *zero face* (`rmax::zero_face`) is uncovered at every r > 0 under the
//! law, whatever the ratio: with minimum deployments this is the rule (a two-sided guard whose
//! two demand sets touch at the apex of a triangle of A(i), SPEC §6). The test reads the
//! classification alone, so it costs a classification (about 0.1 ms at n = 100, 5 ms at
//! n = 1000) where a verdict costs 0.1 to 3 s. The planners use it four ways:
//!
//! - `steer`: a walk over deployments of the same size by complete single swaps
//!   (`complete_swaps`), strictly fewer zero triangles first, else sideways to an unseen
//!   deployment; the best one seen wins. It enumerates other minimum deployments, in the
//!   issue's words, guided by the cause of failure.
//! - `reduce`: drops and 2-for-1 merges (`for_each_smaller`) that keep a deployment complete
//!   and zero-free, before any verdict;
//! - a zero triangle is a counterexample's triangle without a verdict (repairs);
//! - a trial deployment with a zero triangle is rejected without a verdict (pruning, merges,
//!   the exhaustive search, `--maximize-rmax` candidates).
//!
//! The test is exact (`proofs/monotonicity.md` §4); here it guides searches and rejects
//! candidates, and every plan is still decided by a full verdict (only the exhaustive
//! search's `optimal` claim and a set-aside candidate's r_max = 0 rest on the test itself). Triangles with a type-2 coverer are not judged by
//! `zero_face` (their B_t depend on r), so "zero-free" means "no zero face found".

use crate::error::Error;
use crate::geom::{Polygon, Triangulation};
use crate::guards::classify::Classification;
use crate::guards::deploy::{Deployment, Source};

/// The classification of a complete deployment.
pub fn classify(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
) -> Result<Classification, Error> {
    let d = Deployment {
        guards: guards.to_vec(),
        source: Source::Given,
    };
    crate::guards::classify::classify(poly, tri, &d)
}

/// The triangles with a zero face under the classification: each fails at every r > 0.
pub fn zero_triangles_of(c: &Classification, tri: &Triangulation) -> Vec<usize> {
    zero_triangles_of_k(c, tri, 1)
}

/// [`zero_triangles_of`] for k intruders (`rmax::zero_face_k`).
pub fn zero_triangles_of_k(c: &Classification, tri: &Triangulation, k: usize) -> Vec<usize> {
    let g = crate::rmax::coverers(c);
    (0..tri.triangles().len())
        .filter(|&t| crate::rmax::zero_face_k(&g, tri, t, k).is_some())
        .collect()
}

/// The zero triangles of a complete deployment.
pub fn zero_triangles(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
) -> Result<Vec<usize>, Error> {
    zero_triangles_k(poly, tri, guards, 1)
}

/// [`zero_triangles`] for k intruders.
pub fn zero_triangles_k(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    k: usize,
) -> Result<Vec<usize>, Error> {
    Ok(zero_triangles_of_k(&classify(poly, tri, guards)?, tri, k))
}

/// The result of `steer`.
#[derive(Clone, Debug)]
pub struct Steered {
    pub guards: Vec<[usize; 2]>,
    /// Zero triangles before and after.
    pub zero_before: usize,
    pub zero_after: usize,
    /// Classifications spent, and swaps kept.
    pub classifications: usize,
    pub swaps: usize,
}

/// `[min, max]`: edges are compared unoriented.
fn key(e: [usize; 2]) -> [usize; 2] {
    [e[0].min(e[1]), e[0].max(e[1])]
}

/// Candidate additions near triangle z, nearest first: z's edges, then its neighbours'.
fn edges_near(tri: &Triangulation, z: usize, guards: &[[usize; 2]]) -> Vec<[usize; 2]> {
    let mut ts = vec![z];
    ts.extend(
        tri.neighbors(z)
            .iter()
            .filter(|&&w| w != crate::geom::triangulation::NONE)
            .map(|&w| w as usize),
    );
    let mut out: Vec<[usize; 2]> = Vec::new();
    for t in ts {
        let Some(tv) = tri.triangles().get(t) else {
            continue;
        };
        for k in 0..3 {
            let e = key([tv[k] as usize, tv[(k + 1) % 3] as usize]);
            if !out.contains(&e) && !guards.iter().any(|g| key(*g) == e) {
                out.push(e);
            }
        }
    }
    out
}

/// Every edge incident to vertex v (its fan's triangles' edges at v).
fn edges_at(tri: &Triangulation, v: usize, out: &mut Vec<[usize; 2]>) {
    for &t in tri.fan(v) {
        let Some(tv) = tri.triangles().get(t as usize) else {
            continue;
        };
        for &w in tv {
            let e = key([v, w as usize]);
            if w as usize != v && !out.contains(&e) {
                out.push(e);
            }
        }
    }
}

/// Every swap (slot, new edge) that keeps the deployment complete, those near a zero
/// triangle first (the moved guard or the new edge has an endpoint on one). A swap of guard i
/// for e is complete only if e covers every triangle left uncovered without i, so one
/// endpoint of e is a vertex of the first such triangle; a guard with no such triangle may
/// move to any edge near a zero triangle.
pub(crate) fn complete_swaps(
    tri: &Triangulation,
    cur: &[[usize; 2]],
    zero: &[usize],
) -> Vec<(usize, [usize; 2])> {
    let mut on_zero = vec![false; tri.n()];
    for &z in zero {
        if let Some(t) = tri.triangles().get(z) {
            for &v in t {
                on_zero[v as usize] = true;
            }
        }
    }
    let mut near = Vec::new();
    let mut far = Vec::new();
    for i in 0..cur.len() {
        let mut without = cur.to_vec();
        without.remove(i);
        let es = match crate::guards::deploy::uncovered(tri, &without).first() {
            Some(&u) => edges_covering(tri, u, cur),
            None => {
                let mut es = Vec::new();
                for &z in zero {
                    for e in edges_near(tri, z, cur) {
                        if !es.contains(&e) {
                            es.push(e);
                        }
                    }
                }
                es
            }
        };
        for e in es {
            let mut trial = without.clone();
            trial.insert(i, e);
            if !crate::guards::deploy::uncovered(tri, &trial).is_empty() {
                continue;
            }
            let close = cur[i].iter().chain(e.iter()).any(|&v| on_zero[v]);
            if close { &mut near } else { &mut far }.push((i, e));
        }
    }
    near.extend(far);
    near
}

/// The swaps tried toward triangle z, as (slot, new edge): first each coverer of z (a guard
/// with an endpoint at a vertex of z) moved to an edge at one of its endpoints or at a vertex
/// of z; then an edge near z replacing any guard. Not all keep the deployment complete.
pub(crate) fn moves(tri: &Triangulation, z: usize, cur: &[[usize; 2]]) -> Vec<(usize, [usize; 2])> {
    let Some(zv) = tri.triangles().get(z).map(|t| t.map(|v| v as usize)) else {
        return Vec::new();
    };
    let guarded = |e: &[usize; 2]| cur.iter().any(|g| key(*g) == *e);
    let mut out = Vec::new();
    for (i, g) in cur.iter().enumerate() {
        if !g.iter().any(|v| zv.contains(v)) {
            continue;
        }
        let mut targets = Vec::new();
        for &v in g.iter().chain(zv.iter()) {
            edges_at(tri, v, &mut targets);
        }
        out.extend(targets.into_iter().filter(|e| !guarded(e)).map(|e| (i, e)));
    }
    for e in edges_near(tri, z, cur) {
        out.extend((0..cur.len()).map(|i| (i, e)));
    }
    let mut seen = std::collections::BTreeSet::new();
    out.retain(|m| seen.insert(*m));
    out
}

/// Lower the number of zero triangles of a complete deployment by single swaps, keeping its
/// size, within `budget` classifications. Each step takes the first complete swap
/// (`complete_swaps`' order) that lowers the count; when none does, the first that keeps it
/// and reaches a deployment not seen before (a walk along the plateau, which is how a rigid
/// minimum deployment gets anywhere). The best deployment seen is returned. A swap keeps the
/// moved guard's slot (the classification resolves guards in index order).
pub fn steer(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    budget: usize,
) -> Result<Steered, Error> {
    steer_k(poly, tri, guards, budget, 1)
}

/// [`steer`] toward fewer zero triangles for k intruders.
pub fn steer_k(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    budget: usize,
    k: usize,
) -> Result<Steered, Error> {
    let zero_triangles =
        |p: &Polygon, t: &Triangulation, g: &[[usize; 2]]| zero_triangles_k(p, t, g, k);
    let norm = |g: &[[usize; 2]]| {
        let mut k: Vec<[usize; 2]> = g.iter().map(|e| key(*e)).collect();
        k.sort_unstable();
        k
    };
    let mut cur = guards.to_vec();
    let mut zero = zero_triangles(poly, tri, &cur)?;
    let zero_before = zero.len();
    let mut best = (cur.clone(), zero.len());
    let mut seen = std::collections::HashSet::new();
    seen.insert(norm(&cur));
    let (mut spent, mut swaps) = (1usize, 0usize);
    'walk: while !zero.is_empty() && spent < budget {
        let mut sideways: Option<(Vec<[usize; 2]>, Vec<usize>)> = None;
        {
            for (i, e) in complete_swaps(tri, &cur, &zero) {
                let mut trial = cur.clone();
                trial[i] = e;
                let k = norm(&trial);
                if seen.contains(&k) {
                    continue;
                }
                if spent >= budget {
                    break 'walk;
                }
                spent += 1;
                let zt = zero_triangles(poly, tri, &trial)?;
                if zt.len() < zero.len() {
                    seen.insert(k);
                    cur = trial;
                    zero = zt;
                    swaps += 1;
                    if zero.len() < best.1 {
                        best = (cur.clone(), zero.len());
                    }
                    continue 'walk;
                }
                if zt.len() == zero.len() && sideways.is_none() {
                    sideways = Some((trial, zt));
                }
            }
        }
        let Some((trial, zt)) = sideways else {
            break; // a strict local minimum with no unseen neighbour on its plateau
        };
        seen.insert(norm(&trial));
        cur = trial;
        zero = zt;
        swaps += 1;
    }
    Ok(Steered {
        guards: best.0,
        zero_before,
        zero_after: best.1,
        classifications: spent,
        swaps,
    })
}

/// The result of `reduce`.
#[derive(Clone, Debug)]
pub struct Reduced {
    pub guards: Vec<[usize; 2]>,
    /// Guards removed (net).
    pub removed: usize,
    pub classifications: usize,
}

/// The unguarded edges with an endpoint at a vertex of triangle u: the only additions that
/// can cover u.
fn edges_covering(tri: &Triangulation, u: usize, cur: &[[usize; 2]]) -> Vec<[usize; 2]> {
    let mut es = Vec::new();
    if let Some(t) = tri.triangles().get(u) {
        for &v in t {
            edges_at(tri, v as usize, &mut es);
        }
    }
    es.retain(|e| !cur.iter().any(|g| key(*g) == *e));
    es
}

/// A callback over candidate deployments: `Ok(true)` stops the enumeration.
pub type Visitor<'a, E> = dyn FnMut(&[[usize; 2]]) -> Result<bool, E> + 'a;

/// Visit every complete deployment one guard smaller than `cur` reached by dropping a guard
/// (newest first) or by replacing two guards g1, g2 whose joint removal leaves triangles
/// uncovered by one edge e (e takes g1's slot), until `visit` returns `Ok(true)`; returns
/// whether it did. Some merges are visited twice. Candidate e cover every triangle left
/// uncovered without g1 (or, when g1 and g2 can each be dropped alone, without both), so
/// one endpoint of e is a vertex of the first such triangle.
pub fn for_each_smaller<E>(
    tri: &Triangulation,
    cur: &[[usize; 2]],
    visit: &mut Visitor<'_, E>,
) -> Result<bool, E> {
    for k in (0..cur.len()).rev() {
        let mut trial = cur.to_vec();
        trial.remove(k);
        if crate::guards::deploy::uncovered(tri, &trial).is_empty() && visit(&trial)? {
            return Ok(true);
        }
    }
    let droppable: Vec<usize> = (0..cur.len())
        .filter(|&i| {
            let mut without = cur.to_vec();
            without.remove(i);
            crate::guards::deploy::uncovered(tri, &without).is_empty()
        })
        .collect();
    // Both droppable alone, not together: e covers the first triangle they leave.
    for (a, &i) in droppable.iter().enumerate() {
        for &j in &droppable[a + 1..] {
            let without: Vec<[usize; 2]> = (0..cur.len())
                .filter(|&k| k != i && k != j)
                .map(|k| cur[k])
                .collect();
            let Some(&u) = crate::guards::deploy::uncovered(tri, &without).first() else {
                continue; // a drop of two, reached by two drops
            };
            for e in edges_covering(tri, u, cur) {
                let mut trial = without.clone();
                trial.insert(i, e);
                if crate::guards::deploy::uncovered(tri, &trial).is_empty() && visit(&trial)? {
                    return Ok(true);
                }
            }
        }
    }
    for i in 0..cur.len() {
        let mut without = cur.to_vec();
        without.remove(i);
        let Some(&u) = crate::guards::deploy::uncovered(tri, &without).first() else {
            continue; // droppable: its merges are above
        };
        for e in edges_covering(tri, u, cur) {
            let mut swapped = without.clone();
            swapped.insert(i, e);
            if !crate::guards::deploy::uncovered(tri, &swapped).is_empty() {
                continue;
            }
            for j in (0..swapped.len()).rev() {
                if j == i {
                    continue;
                }
                let mut trial = swapped.clone();
                trial.remove(j);
                if crate::guards::deploy::uncovered(tri, &trial).is_empty() && visit(&trial)? {
                    return Ok(true);
                }
            }
        }
    }
    Ok(false)
}

/// Shrink a complete deployment free of zero triangles, keeping it so, within `budget`
/// classifications, by `for_each_smaller`'s moves (first found, repeated). A deployment with
/// a zero triangle is returned as is.
pub fn reduce(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    budget: usize,
) -> Result<Reduced, Error> {
    reduce_k(poly, tri, guards, budget, 1)
}

/// [`reduce`], keeping the deployment free of zero triangles for k intruders.
pub fn reduce_k(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    budget: usize,
    k: usize,
) -> Result<Reduced, Error> {
    let zero_triangles =
        |p: &Polygon, t: &Triangulation, g: &[[usize; 2]]| zero_triangles_k(p, t, g, k);
    let mut cur = guards.to_vec();
    let mut spent = 1usize;
    let size = cur.len();
    if !zero_triangles(poly, tri, &cur)?.is_empty() {
        return Ok(Reduced {
            guards: cur,
            removed: 0,
            classifications: spent,
        });
    }
    while cur.len() > 1 && spent < budget {
        let mut found = None;
        for_each_smaller(tri, &cur, &mut |trial| {
            if spent >= budget {
                return Ok(true);
            }
            spent += 1;
            if zero_triangles(poly, tri, trial)?.is_empty() {
                found = Some(trial.to_vec());
                return Ok(true);
            }
            Ok::<bool, Error>(false)
        })?;
        match found {
            Some(f) => cur = f,
            None => break,
        }
    }
    Ok(Reduced {
        removed: size - cur.len(),
        guards: cur,
        classifications: spent,
    })
}

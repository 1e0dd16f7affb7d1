//! Classification of triangles (safe / unsafe / regular) and guards (types 0-3), SPEC §5,
//! and the law's endpoints (rest ρ, active α) of SPEC §6.
//!
//! Everything here is combinatorial: fans, dual-tree adjacency, coverage sets. The geometric
//! part of type-2 demands (the sets B_t, which need distance fields) is left as a seam:
//! [`GuardClass::regular`] lists, per endpoint, each regular triangle of the fan with the
//! co-coverers whose laws shape its B_t.
//!
//! Notation (SPEC §5): Fan(v) = triangles at v; T_j(i) = Fan(v_j(i)); A(i) = triangles having
//! h_i as an edge; S = safe triangles; Cov(t) = pairs (i, j) with guard i not static and
//! v_j(i) a vertex of t; U_j(i) = unsafe triangles covered by (i, j) alone; B(i) = A(i) plus
//! the safe triangles of T(i) edge-adjacent to A(i).

use crate::error::Error;
use crate::geom::triangulation::NONE;
use crate::geom::{Polygon, Triangulation};
use crate::guards::deploy::Deployment;

/// The class of a triangle (the final classification, after type-3 conversions).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TriangleClass {
    Safe,
    Unsafe,
    Regular,
}

/// A regular triangle of a guard's fan and the other guards that can cover it: the data a
/// type-2 demand set B_t is built from (`B_t = closure(t ∩ ⋂ NotAt(l, a))`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegularDemand {
    pub triangle: usize,
    /// (guard l, endpoint a ∈ {0, 1}) with v_a(l) a vertex of the triangle, l ≠ this guard.
    pub co_coverers: Vec<(usize, usize)>,
}

/// What the classification says about one guard. Endpoint index 0 is v_1(i), 1 is v_2(i).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GuardClass {
    /// [v_1(i), v_2(i)].
    pub segment: [usize; 2],
    /// 0 static, 1 independent, 2 after its co-coverers, 3 resolved by a conversion.
    pub gtype: u8,
    /// The rest endpoint ρ (a vertex); for a static guard, where it stands.
    pub rest: usize,
    /// The active endpoint α (a vertex), None for a static guard.
    pub active: Option<usize>,
    /// U_j(i), final, per endpoint (triangle positions, sorted).
    pub unsafe_zones: [Vec<usize>; 2],
    /// s_int^j(i): one or two segments [v_j(i), w] per endpoint with a non-empty zone.
    pub s_int: [Vec<[usize; 2]>; 2],
    /// P_R^j(i): the triangles of the sub-polygon(s) beyond s_int^j(i), per endpoint (sorted).
    pub p_r: [Vec<usize>; 2],
    /// Regular triangles of T_j(i) and their co-coverers, per endpoint (the type-2 seam).
    pub regular: [Vec<RegularDemand>; 2],
    /// B(i), the augmented safe zone (sorted).
    pub b: Vec<usize>,
}

/// The whole classification.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Classification {
    pub classes: Vec<TriangleClass>,
    /// Final Cov(t) for each triangle (empty for safe ones).
    pub cov: Vec<Vec<(usize, usize)>>,
    pub guards: Vec<GuardClass>,
    /// Non-static guards in the order they were resolved.
    pub order: Vec<usize>,
    /// Type-3 conversions: (guard, endpoint, converted triangles).
    pub conversions: Vec<(usize, usize, Vec<usize>)>,
    /// Every place where guard numbering or endpoint listing order decided a tie.
    pub tie_breaks: Vec<String>,
}

/// Cov(t): (guard, endpoint) pairs, sorted.
type CovSet = Vec<(usize, usize)>;

struct State<'a> {
    tri: &'a Triangulation,
    guards: &'a [[usize; 2]],
    /// Genuinely safe triangles (S).
    safe: Vec<bool>,
    /// Converted triangles: unsafe for their owner (guard, endpoint) alone, safe for others.
    conv: Vec<Option<(usize, usize)>>,
    /// Rest vertex of static (type-0) guards.
    fixed: Vec<Option<usize>>,
    /// Type of resolved non-static guards.
    resolved: Vec<Option<u8>>,
    /// Guards whose conversion awaits their resolution (reported as type 3).
    converted: Vec<bool>,
    /// For each vertex, the (guard, endpoint) pairs standing on it.
    at_vertex: Vec<Vec<(usize, usize)>>,
    tie_breaks: Vec<String>,
}

impl State<'_> {
    fn fan(&self, i: usize, j: usize) -> &[u32] {
        self.tri.fan(self.guards[i][j])
    }

    fn safe_for(&self, i: usize, t: usize) -> bool {
        self.safe[t] || self.conv[t].is_some_and(|(l, _)| l != i)
    }

    /// B(i): A(i) plus the genuinely safe triangles of T(i) edge-adjacent to a triangle of A(i).
    fn augmented_zone(&self, i: usize, zone: &[usize]) -> Vec<usize> {
        let mut b = zone.to_vec();
        for j in 0..2 {
            for &t in self.fan(i, j) {
                let t = t as usize;
                let touches = self
                    .tri
                    .neighbors(t)
                    .iter()
                    .any(|&u| u != NONE && zone.contains(&(u as usize)));
                if self.safe[t] && !b.contains(&t) && touches {
                    b.push(t);
                }
            }
        }
        b
    }

    fn open(&self, i: usize) -> bool {
        self.fixed[i].is_none() && self.resolved[i].is_none()
    }

    /// Step 1: the type-0 fixpoint over the open guards, in index order, repeated.
    fn fix_static(&mut self) {
        loop {
            let mut changed = false;
            for i in 0..self.guards.len() {
                if !self.open(i) {
                    continue;
                }
                let all = |j: usize, st: &State<'_>| {
                    st.fan(i, j).iter().all(|&t| st.safe_for(i, t as usize))
                };
                let (s1, s2) = (all(0, self), all(1, self));
                if !(s1 || s2) {
                    continue;
                }
                let rest_j = if s1 && s2 {
                    self.tie_breaks.push(format!(
                        "guard {i}: both fans are safe, so it rests at its first listed endpoint {}",
                        self.guards[i][0]
                    ));
                    0
                } else if s1 {
                    1
                } else {
                    0
                };
                // Resting at v_k makes T_k(i) safe.
                let fan: Vec<u32> = self.fan(i, rest_j).to_vec();
                for t in fan {
                    self.safe[t as usize] = true;
                }
                self.fixed[i] = Some(self.guards[i][rest_j]);
                changed = true;
            }
            if !changed {
                return;
            }
        }
    }

    /// Step 2: Cov(t) and the class of every triangle.
    fn classes(&self) -> Result<(Vec<TriangleClass>, Vec<CovSet>), Error> {
        let tris = self.tri.triangles();
        let mut classes = Vec::with_capacity(tris.len());
        let mut covs = Vec::with_capacity(tris.len());
        for (t, tr) in tris.iter().enumerate() {
            if self.safe[t] {
                classes.push(TriangleClass::Safe);
                covs.push(Vec::new());
                continue;
            }
            if let Some((i, j)) = self.conv[t] {
                if self.fixed[i].is_some() {
                    return Err(Error::Internal(format!(
                        "classify: converted triangle {t} belongs to a static guard"
                    )));
                }
                classes.push(TriangleClass::Unsafe);
                covs.push(vec![(i, j)]);
                continue;
            }
            let mut cov: Vec<(usize, usize)> = tr
                .iter()
                .flat_map(|&v| self.at_vertex[v as usize].iter().copied())
                .filter(|&(i, _)| self.fixed[i].is_none())
                .collect();
            cov.sort_unstable();
            cov.dedup();
            let mut distinct: Vec<usize> = cov.iter().map(|c| c.0).collect();
            distinct.dedup();
            classes.push(match distinct.len() {
                0 => {
                    return Err(Error::Internal(format!(
                    "classify: triangle {t} has no coverer (the deployment was checked complete)"
                )))
                }
                1 => TriangleClass::Unsafe,
                _ => TriangleClass::Regular,
            });
            covs.push(cov);
        }
        Ok((classes, covs))
    }
}

/// A(i): the triangles having h_i = {a, b} as an edge.
fn safe_zone(tri: &Triangulation, h: [usize; 2]) -> Vec<usize> {
    tri.fan(h[0])
        .iter()
        .map(|&t| t as usize)
        .filter(|&t| tri.triangles()[t].contains(&(h[1] as u32)))
        .collect()
}

/// Classify `deployment` on `tri` (SPEC §5 and the endpoints of §6).
pub fn classify(
    poly: &Polygon,
    tri: &Triangulation,
    deployment: &Deployment,
) -> Result<Classification, Error> {
    let guards = &deployment.guards;
    let g = guards.len();
    let m = tri.triangles().len();
    let mut at_vertex = vec![Vec::new(); poly.n()];
    for (i, h) in guards.iter().enumerate() {
        for (j, &v) in h.iter().enumerate() {
            at_vertex[v].push((i, j));
        }
    }
    let zones: Vec<Vec<usize>> = guards.iter().map(|&h| safe_zone(tri, h)).collect();
    let mut st = State {
        tri,
        guards,
        safe: vec![false; m],
        conv: vec![None; m],
        fixed: vec![None; g],
        resolved: vec![None; g],
        converted: vec![false; g],
        at_vertex,
        tie_breaks: Vec::new(),
    };
    for z in &zones {
        for &t in z {
            st.safe[t] = true;
        }
    }
    st.fix_static();
    let mut order = Vec::new();
    let mut conversions = Vec::new();
    // Each round either resolves everybody or converts at least one regular triangle, and
    // regular triangles never come back: at most m + 1 rounds.
    for _round in 0..=m + 1 {
        let (classes, covs) = st.classes()?;
        let neighbours = |t: usize| {
            tri.neighbors(t)
                .into_iter()
                .filter(|&u| u != NONE)
                .map(|u| u as usize)
        };
        // B(i): A(i) plus the (genuinely) safe triangles of T(i) edge-adjacent to A(i).
        let unsafe_zone = |i: usize, j: usize, st: &State<'_>| -> Vec<usize> {
            st.fan(i, j)
                .iter()
                .map(|&t| t as usize)
                .filter(|&t| classes[t] == TriangleClass::Unsafe && covs[t] == [(i, j)])
                .collect()
        };
        // (a) Type 1 (or 3, after a conversion), in index order.
        for (i, zone) in zones.iter().enumerate() {
            if !st.open(i) {
                continue;
            }
            let b = st.augmented_zone(i, zone);
            let qualifies = (0..2).any(|j| {
                !unsafe_zone(i, j, &st).is_empty()
                    && !st.fan(i, j).iter().any(|&t| {
                        let t = t as usize;
                        classes[t] == TriangleClass::Regular
                            && neighbours(t).any(|u| b.contains(&u))
                    })
            });
            if qualifies {
                st.resolved[i] = Some(if st.converted[i] { 3 } else { 1 });
                order.push(i);
            }
        }
        // (b) Type 2: passes in index order, a guard resolved earlier in a pass counting for
        // later ones, until a pass resolves nobody.
        let mut regular_of: Vec<Vec<usize>> = vec![Vec::new(); g];
        for (t, cov) in covs.iter().enumerate() {
            if classes[t] == TriangleClass::Regular {
                for &(i, _) in cov {
                    if regular_of[i].last() != Some(&t) {
                        regular_of[i].push(t);
                    }
                }
            }
        }
        loop {
            let mut progress = false;
            for (i, regular) in regular_of.iter().enumerate() {
                if !st.open(i) {
                    continue;
                }
                let ready = regular.iter().all(|&t| {
                    covs[t]
                        .iter()
                        .all(|&(l, _)| l == i || st.resolved[l].is_some())
                });
                if ready {
                    st.resolved[i] = Some(if st.converted[i] { 3 } else { 2 });
                    order.push(i);
                    progress = true;
                }
            }
            if !progress {
                break;
            }
        }
        let Some(i) = (0..g).find(|&i| st.open(i)) else {
            return finish(poly, tri, st, &zones, order, conversions);
        };
        // (c) Type 3: convert the regular triangles of the endpoint with more of them.
        let open_count = (0..g).filter(|&l| st.open(l)).count();
        if open_count > 1 {
            st.tie_breaks.push(format!("type-3 conversion: guard {i} is the lowest-numbered of {open_count} unresolved guards"));
        }
        let regular_at = |j: usize| -> Vec<usize> {
            st.fan(i, j)
                .iter()
                .map(|&t| t as usize)
                .filter(|&t| classes[t] == TriangleClass::Regular)
                .collect()
        };
        let (r1, r2) = (regular_at(0), regular_at(1));
        if r1.len() == r2.len() {
            st.tie_breaks.push(format!(
                "type-3 conversion of guard {i}: both endpoints have {}, the first listed ({}) is converted",
                crate::output::count(r1.len(), "regular triangle"),
                guards[i][0]
            ));
        }
        let (j, conv) = if r2.len() > r1.len() {
            (1, r2)
        } else {
            (0, r1)
        };
        if conv.is_empty() {
            return Err(Error::Internal(format!(
                "classify: guard {i} is unresolved with no regular triangle"
            )));
        }
        for &t in &conv {
            st.conv[t] = Some((i, j));
        }
        st.converted[i] = true;
        conversions.push((i, j, conv));
        // The converted triangles are safe for everyone but i: rerun step 1.
        st.fix_static();
    }
    Err(Error::Internal(
        "classify: the resolution did not terminate".into(),
    ))
}

fn finish(
    poly: &Polygon,
    tri: &Triangulation,
    mut st: State<'_>,
    zones: &[Vec<usize>],
    order: Vec<usize>,
    conversions: Vec<(usize, usize, Vec<usize>)>,
) -> Result<Classification, Error> {
    let (classes, covs) = st.classes()?;
    let g = st.guards.len();
    let mut out = Vec::with_capacity(g);
    for (i, zone) in zones.iter().enumerate() {
        let h = st.guards[i];
        let mut gc = GuardClass {
            segment: h,
            gtype: 0,
            rest: h[0],
            active: None,
            unsafe_zones: [Vec::new(), Vec::new()],
            s_int: [Vec::new(), Vec::new()],
            p_r: [Vec::new(), Vec::new()],
            regular: [Vec::new(), Vec::new()],
            b: Vec::new(),
        };
        let mut b = st.augmented_zone(i, zone);
        b.sort_unstable();
        gc.b = b;
        if let Some(rest) = st.fixed[i] {
            gc.rest = rest;
            out.push(gc);
            continue;
        }
        gc.gtype = st.resolved[i]
            .ok_or_else(|| Error::Internal(format!("classify: guard {i} unresolved")))?;
        for j in 0..2 {
            let fan = st.fan(i, j);
            gc.unsafe_zones[j] = fan
                .iter()
                .map(|&t| t as usize)
                .filter(|&t| classes[t] == TriangleClass::Unsafe && covs[t] == [(i, j)])
                .collect();
            gc.unsafe_zones[j].sort_unstable();
            gc.regular[j] = fan
                .iter()
                .map(|&t| t as usize)
                .filter(|&t| classes[t] == TriangleClass::Regular)
                .map(|t| RegularDemand {
                    triangle: t,
                    co_coverers: covs[t].iter().copied().filter(|c| c.0 != i).collect(),
                })
                .collect();
            if !gc.unsafe_zones[j].is_empty() {
                let (segs, pieces) = interior_curve(poly, tri, h, j, &gc.unsafe_zones[j])?;
                gc.s_int[j] = segs;
                gc.p_r[j] = pieces;
            }
        }
        // SPEC §6: demand endpoints, then rest and active.
        let demand: Vec<usize> = (0..2)
            .filter(|&j| {
                !gc.unsafe_zones[j].is_empty() || (gc.gtype == 2 && !gc.regular[j].is_empty())
            })
            .collect();
        match demand[..] {
            [j] => {
                gc.active = Some(h[j]);
                gc.rest = h[1 - j];
            }
            [_, _] => {
                let (n1, n2) = (gc.regular[0].len(), gc.regular[1].len());
                if n1 == n2 {
                    st.tie_breaks.push(format!(
                        "guard {i}: both endpoints have {}, so it rests at the first listed ({})",
                        crate::output::count(n1, "regular triangle"),
                        h[0]
                    ));
                }
                let rho = if n2 > n1 { 1 } else { 0 };
                gc.rest = h[rho];
                gc.active = Some(h[1 - rho]);
            }
            _ => {
                gc.rest = h[0];
                gc.active = None;
            }
        }
        out.push(gc);
    }
    Ok(Classification {
        classes,
        cov: covs,
        guards: out,
        order,
        conversions,
        tie_breaks: st.tie_breaks,
    })
}

/// s_int^j(i) and P_R^j(i) (SPEC §5.3): walk Fan(v_j(i)); on each side of h_i the unsafe
/// triangle of the zone nearest to h_i; the fan edge between it and its neighbour towards h_i
/// is a piece of s_int; the sub-polygon beyond that edge is a piece of P_R.
fn interior_curve(
    poly: &Polygon,
    tri: &Triangulation,
    h: [usize; 2],
    j: usize,
    zone: &[usize],
) -> Result<(Vec<[usize; 2]>, Vec<usize>), Error> {
    let v = h[j];
    let other = h[1 - j] as u32;
    let fan = tri.fan(v);
    let tris = tri.triangles();
    let mfan = fan.len();
    // Far endpoints of the fan edges e_0 .. e_m+1 at v.
    let mut w = Vec::with_capacity(mfan + 1);
    w.push(poly.next(v) as u32);
    for q in 1..mfan {
        let (a, b) = (tris[fan[q - 1] as usize], tris[fan[q] as usize]);
        let x = a.iter().copied().find(|x| *x != v as u32 && b.contains(x));
        w.push(x.ok_or_else(|| {
            Error::Internal("classify: consecutive fan triangles share no edge".into())
        })?);
    }
    w.push(poly.prev(v) as u32);
    let p = w.iter().position(|&x| x == other).ok_or_else(|| {
        Error::Internal(format!(
            "classify: the guard segment {:?} is not a fan edge",
            h
        ))
    })?;
    let in_zone = |q: usize| zone.contains(&(fan[q] as usize));
    let mut segs = Vec::new();
    let mut pieces = Vec::new();
    // Before h_i: triangles fan[0..p], nearest first; the cut edge is e_{q+1}. (The triangle
    // next to h_i is in A(i), hence safe, so q + 1 < p <= |fan| and e_{q+1} is a diagonal.)
    if let Some(q) = (0..p.min(mfan)).rev().find(|&q| in_zone(q) && q + 1 < mfan) {
        segs.push([v, w[q + 1] as usize]);
        pieces.extend(beyond(tri, fan[q] as usize, fan[q + 1] as usize));
    }
    // After h_i: triangles fan[p..], nearest first; the cut edge is e_q (q > p, likewise).
    if let Some(q) = (p.max(1)..mfan).find(|&q| in_zone(q)) {
        segs.push([v, w[q] as usize]);
        pieces.extend(beyond(tri, fan[q] as usize, fan[q - 1] as usize));
    }
    pieces.sort_unstable();
    pieces.dedup();
    Ok((segs, pieces))
}

/// The triangles on `from`'s side of the dual edge (from, across).
fn beyond(tri: &Triangulation, from: usize, across: usize) -> Vec<usize> {
    let mut seen = vec![false; tri.triangles().len()];
    seen[from] = true;
    seen[across] = true;
    let mut stack = vec![from];
    let mut out = Vec::new();
    while let Some(t) = stack.pop() {
        out.push(t);
        for u in tri.neighbors(t) {
            if u != NONE && !seen[u as usize] {
                seen[u as usize] = true;
                stack.push(u as usize);
            }
        }
    }
    out
}

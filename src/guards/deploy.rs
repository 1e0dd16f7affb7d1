//! Guard deployment (SPEC §4): the exact minimum complete deployment by dynamic programming
//! over the rooted dual tree (`../shared/research/orourke.md` §3), and the checks of a
//! user-given deployment.
//!
//! A deployment is *complete* when every triangle has a vertex that is an endpoint of some
//! guard segment; guard segments are edges of the triangulation (diagonals or polygon edges).
//! O'Rourke's theorem bounds the minimum by floor(n/4); a violation is an internal error.
//!
//! The DP minimises the pair (number of guards, sum of squared lengths) lexicographically.
//! Squared lengths are exact: computed in the stored coordinates (a uniform scaling of the
//! input, which multiplies every squared length by the same factor and so changes no
//! comparison), as integers.

use crate::error::{Error, SceneError};
use crate::exact::predicates::mul_u128;
use crate::exact::NonNegative;
use crate::geom::coords::Coords;
use crate::geom::triangulation::NONE;
use crate::geom::{Polygon, Triangulation};
use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_traits::Zero;
use std::ops::Add;

/// The deterministic rule that orders equally good minimum deployments, as reported.
pub const TIE_BREAK: &str = "fewest guards, then least sum of squared segment lengths, then the first optimum in the dynamic programme's fixed order: dual tree rooted at the polygon edge 0-1 (not choosing it before choosing it); at each triangle the apex first undeclared, then declared with its promise kept on the first child side, then on the second; on each side not choosing the side's edge before choosing it, promise bits from 0 upward";

/// Where a deployment came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Source {
    /// Computed by the minimum DP.
    Minimum,
    /// Given by the scene or `--guards`, kept as given.
    Given,
}

/// A complete deployment.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Deployment {
    /// Guard segments `[v_1(i), v_2(i)]` (input vertex indices). Computed ones have the smaller
    /// index first and are sorted; given ones keep the given order and orientation.
    pub guards: Vec<[usize; 2]>,
    pub source: Source,
}

/// floor(n/4): O'Rourke's bound on the number of guards a minimum deployment needs.
pub fn bound(n: usize) -> usize {
    n / 4
}

/// Triangles (positions in the triangulation's listing) none of whose vertices is a guard
/// endpoint.
pub fn uncovered(tri: &Triangulation, guards: &[[usize; 2]]) -> Vec<usize> {
    let mut end = vec![false; tri.n()];
    for g in guards {
        for &v in g {
            if v < end.len() {
                end[v] = true;
            }
        }
    }
    tri.triangles()
        .iter()
        .enumerate()
        .filter(|(_, t)| !t.iter().any(|&v| end[v as usize]))
        .map(|(i, _)| i)
        .collect()
}

/// Check a user-given deployment: each guard an edge of the triangulation, no duplicates
/// (`scene::check_guard_list`), and complete (else the uncovered triangles are named).
pub fn check_given(
    poly: &Polygon,
    tri: &Triangulation,
    guards: &[[usize; 2]],
) -> Result<Deployment, Error> {
    crate::scene::check_guard_list(poly, tri, guards)?;
    let missing = uncovered(tri, guards);
    if !missing.is_empty() {
        let shown: Vec<String> = missing
            .iter()
            .take(20)
            .map(|&i| {
                let t = tri.triangles()[i];
                format!("t{i} ({}, {}, {})", t[0], t[1], t[2])
            })
            .collect();
        let more = if missing.len() > 20 {
            format!(" and {} more", missing.len() - 20)
        } else {
            String::new()
        };
        let what = if missing.len() == 1 {
            "triangle"
        } else {
            "triangles"
        };
        return Err(Error::Scene(SceneError::IncompleteDeployment(format!(
            "{what} {}{more}",
            shown.join(", ")
        ))));
    }
    Ok(Deployment {
        guards: guards.to_vec(),
        source: Source::Given,
    })
}

/// Parse `--guards "0-5,3-7"`.
pub fn parse_guard_list(s: &str) -> Result<Vec<[usize; 2]>, Error> {
    let bad = |m: String| Error::Scene(SceneError::GuardList(m));
    let mut out = Vec::new();
    for (k, part) in s.split(',').map(str::trim).enumerate() {
        if part.is_empty() {
            return Err(bad(format!(
                "item {k} is empty (expected i-j pairs separated by commas, e.g. \"0-5,3-7\")"
            )));
        }
        let (a, b) = part
            .split_once('-')
            .ok_or_else(|| bad(format!("'{part}' is not a pair i-j of vertex indices")))?;
        let idx = |x: &str| {
            x.trim()
                .parse::<usize>()
                .map_err(|_| bad(format!("'{part}': '{}' is not a vertex index", x.trim())))
        };
        out.push([idx(a)?, idx(b)?]);
    }
    Ok(out)
}

/// A lexicographic cost (guards, sum of squared lengths).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Cost<L> {
    count: u32,
    len2: L,
}

impl<L: Add<Output = L> + Clone> Add for &Cost<L> {
    type Output = Cost<L>;
    fn add(self, o: &Cost<L>) -> Cost<L> {
        Cost {
            count: self.count + o.count,
            len2: self.len2.clone() + o.len2.clone(),
        }
    }
}

/// The exact minimum complete deployment of `tri` (SPEC §4), with [`TIE_BREAK`].
pub fn minimum(poly: &Polygon, tri: &Triangulation) -> Result<Deployment, Error> {
    let n = poly.n();
    // Every triangulation edge (smaller index first), sorted, and its squared length.
    let mut keys: Vec<[u32; 2]> = Vec::with_capacity(2 * n);
    for v in 0..n {
        let w = poly.next(v);
        keys.push([v.min(w) as u32, v.max(w) as u32]);
    }
    keys.extend_from_slice(tri.diagonals());
    keys.sort_unstable();
    // Sums of at most n/4 + 1 lengths must not overflow the integer type of the DP.
    let headroom = 64 - (n as u64 / 4 + 2).leading_zeros();
    let guards = match squared_lengths(poly, &keys) {
        Lengths::Wide(w) => {
            // Invariant: `keys` holds the polygon's n >= 3 edges, so `w` is never empty; were it,
            // 0 bits would be right (no length to add, the u128 DP handles it).
            let top = w.iter().map(U320::bits).max().unwrap_or(0);
            if top + headroom < 127 {
                let small: Vec<u128> = w.iter().map(|x| x.low_u128()).collect();
                dp(tri, &keys, &small)?
            } else {
                dp(tri, &keys, &w)?
            }
        }
        Lengths::Big(b) => dp(tri, &keys, &b)?,
    };
    if guards.len() > bound(n) {
        return Err(Error::Internal(format!(
            "O'Rourke's bound violated: the minimum deployment has {} guards, more than floor({n}/4) = {}",
            guards.len(),
            bound(n)
        )));
    }
    let missing = uncovered(tri, &guards);
    if !missing.is_empty() {
        return Err(Error::Internal(format!(
            "the minimum deployment leaves triangles {missing:?} uncovered"
        )));
    }
    Ok(Deployment {
        guards,
        source: Source::Minimum,
    })
}

/// Squared edge lengths as integers: in 320-bit words when the coordinates lie on an integer
/// grid below 2^126 (always for the exact-double and i128 representations in practice), as
/// big integers otherwise.
enum Lengths {
    Wide(Vec<U320>),
    Big(Vec<BigUint>),
}

fn squared_lengths(poly: &Polygon, keys: &[[u32; 2]]) -> Lengths {
    if let Some(grid) = integer_grid(poly.coords()) {
        let sq = |d: i128| {
            let (hi, lo) = mul_u128(d.unsigned_abs(), d.unsigned_abs());
            U320::from_parts(hi, lo)
        };
        return Lengths::Wide(
            keys.iter()
                .map(|&[a, b]| {
                    let (p, q) = (grid[a as usize], grid[b as usize]);
                    sq(p[0] - q[0]) + sq(p[1] - q[1])
                })
                .collect(),
        );
    }
    // General case: exact rationals, brought to a common denominator.
    let q: Vec<NonNegative> = keys
        .iter()
        .map(|&[a, b]| {
            let (p, r) = (poly.stored_point(a as usize), poly.stored_point(b as usize));
            NonNegative::square_sum(&(&p[0] - &r[0]), &(&p[1] - &r[1]))
        })
        .collect();
    let mut den = BigInt::from(1);
    for x in &q {
        den = den.lcm(x.get().denom());
    }
    // Each squared length is >= 0 (its type) and den / denom > 0, so the integer numerator on
    // the common denominator is >= 0: its magnitude is the number itself.
    Lengths::Big(
        q.iter()
            .map(|x| (x.get().numer() * (&den / x.get().denom())).into_parts().1)
            .collect(),
    )
}

/// The stored coordinates as integers on a common grid (exact doubles multiplied by a power of
/// two), when every one is below 2^126 in magnitude.
fn integer_grid(c: &Coords) -> Option<Vec<[i128; 2]>> {
    const LIMIT: u128 = 1 << 126;
    match c {
        Coords::I128(v) => Some(v.clone()),
        Coords::Big(_) => None,
        Coords::F64(v) => {
            // x = ±m · 2^e exactly; on the grid 2^low (low = the smallest e over all
            // coordinates, with m odd) each becomes the integer ±m · 2^(e - low).
            let parts = |x: f64| -> (i128, i32) {
                let bits = x.to_bits();
                let exp = ((bits >> 52) & 0x7ff) as i32;
                let frac = bits & ((1u64 << 52) - 1);
                let (m, e) = if exp == 0 {
                    (frac, -1074)
                } else {
                    (frac | (1 << 52), exp - 1075)
                };
                if m == 0 {
                    return (0, i32::MAX);
                }
                let tz = m.trailing_zeros();
                let m = (m >> tz) as i128;
                (if bits >> 63 == 1 { -m } else { m }, e + tz as i32)
            };
            let low = v
                .iter()
                .flat_map(|p| p.iter())
                .map(|&x| parts(x).1)
                .min()
                // Invariant: with no coordinate at all the loop below has nothing to shift, so
                // any grid exponent is right; otherwise `min` is Some.
                .unwrap_or(0);
            let mut out = Vec::with_capacity(v.len());
            for p in v {
                let mut q = [0i128; 2];
                for (k, &x) in p.iter().enumerate() {
                    let (m, e) = parts(x);
                    if m != 0 {
                        let shift = (e - low) as u32;
                        if shift > 126
                            || (m.unsigned_abs() << shift.min(127)) >> shift.min(127)
                                != m.unsigned_abs()
                        {
                            return None;
                        }
                        let i = m << shift;
                        if i.unsigned_abs() >= LIMIT {
                            return None;
                        }
                        q[k] = i;
                    }
                }
                out.push(q);
            }
            Some(out)
        }
    }
}

/// An unsigned 320-bit integer: enough for sums of squared lengths of 126-bit coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct U320([u64; 5]);

impl U320 {
    fn from_parts(hi: u128, lo: u128) -> U320 {
        U320([
            lo as u64,
            (lo >> 64) as u64,
            hi as u64,
            (hi >> 64) as u64,
            0,
        ])
    }
    fn bits(&self) -> u32 {
        for k in (0..5).rev() {
            if self.0[k] != 0 {
                return 64 * k as u32 + 64 - self.0[k].leading_zeros();
            }
        }
        0
    }
    fn low_u128(&self) -> u128 {
        self.0[0] as u128 | (self.0[1] as u128) << 64
    }
}

impl Add for U320 {
    type Output = U320;
    fn add(self, o: U320) -> U320 {
        let mut r = [0u64; 5];
        let mut carry = 0u64;
        for (k, out) in r.iter_mut().enumerate() {
            let (s1, c1) = self.0[k].overflowing_add(o.0[k]);
            let (s2, c2) = s1.overflowing_add(carry);
            *out = s2;
            carry = (c1 || c2) as u64;
        }
        U320(r)
    }
}

impl Ord for U320 {
    fn cmp(&self, o: &U320) -> std::cmp::Ordering {
        self.0.iter().rev().cmp(o.0.iter().rev())
    }
}

impl PartialOrd for U320 {
    fn partial_cmp(&self, o: &U320) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

impl Zero for U320 {
    fn zero() -> U320 {
        U320::default()
    }
    fn is_zero(&self) -> bool {
        self.0 == [0; 5]
    }
}

/// The DP proper, generic over the integer type of squared lengths. `keys` are the sorted
/// undirected edges (smaller index first) and `lens` their squared lengths.
fn dp<L: Clone + Ord + Add<Output = L> + Zero>(
    tri: &Triangulation,
    keys: &[[u32; 2]],
    lens: &[L],
) -> Result<Vec<[usize; 2]>, Error> {
    let tris = tri.triangles();
    let m = tris.len();
    let internal = |s: &str| Error::Internal(format!("deploy: {s}"));
    let edge_cost = |a: u32, b: u32| -> Result<Cost<L>, Error> {
        let k = [a.min(b), a.max(b)];
        let i = keys
            .binary_search(&k)
            .map_err(|_| internal("an edge without a length"))?;
        Ok(Cost {
            count: 1,
            len2: lens[i].clone(),
        })
    };
    // Root: the polygon edge 0-1 and its triangle.
    let root_edge = [0u32, 1u32];
    let root = tris
        .iter()
        .position(|t| t.contains(&0) && t.contains(&1))
        .ok_or_else(|| internal("no triangle holds the edge 0-1"))?;
    // Rooted dual tree: for each triangle its parent edge (i, j) and its two child slots.
    // children[t] = [(child triangle or NONE, edge (i,k)), (child or NONE, edge (k,j))].
    let mut parent_edge = vec![[0u32; 2]; m];
    let mut apex = vec![0u32; m];
    let mut children = vec![[NONE; 2]; m];
    let mut order = Vec::with_capacity(m);
    parent_edge[root] = root_edge;
    let mut queue = std::collections::VecDeque::from([root]);
    let mut seen = vec![false; m];
    seen[root] = true;
    while let Some(t) = queue.pop_front() {
        order.push(t);
        let [i, j] = parent_edge[t];
        let tr = tris[t];
        let k = *tr
            .iter()
            .find(|&&x| x != i && x != j)
            .ok_or_else(|| internal("degenerate parent edge"))?;
        apex[t] = k;
        let nb = tri.neighbors(t);
        for (side, (a, b)) in [(i, k), (k, j)].into_iter().enumerate() {
            let slot = (0..3)
                .find(|&s| {
                    let (x, y) = (tr[s], tr[(s + 1) % 3]);
                    (x == a && y == b) || (x == b && y == a)
                })
                .ok_or_else(|| internal("child edge not in its triangle"))?;
            let c = nb[slot];
            if c != NONE {
                if seen[c as usize] {
                    return Err(internal("the dual graph is not a tree"));
                }
                seen[c as usize] = true;
                parent_edge[c as usize] = [a, b];
                children[t][side] = c;
                queue.push_back(c as usize);
            }
        }
    }
    if order.len() != m {
        return Err(internal("the dual tree does not reach every triangle"));
    }
    // F[t][s], s = a_i | a_j << 1 | r_i << 2 | r_j << 3, for the sub-polygon beyond t's parent
    // edge (including t), excluding that edge; and the argmin, packed as a byte (see below).
    //
    // The transition of orourke.md §3 minimises over (c1, c2, a_k, r_i1, r_k1, r_k2, r_j2)
    // subject to: the triangle is hit (a_i | a_k | a_j), r_i => c1 | r_i1, r_j => c2 | r_j2,
    // a_k => c1 | c2 | r_k1 | r_k2. Only the last couples the two sides, so each side is
    // minimised separately, with and without the duty to meet k's promise (x, y):
    //   H1[a_i][a_k][r_i][x] = min over (c1, r_i1, r_k1) of F1[a_i, a_k, r_i1, r_k1] + c1·w(i,k)
    //   H2[a_k][a_j][r_j][y] = min over (c2, r_k2, r_j2) of F2[a_k, a_j, r_k2, r_j2] + c2·w(k,j)
    // and F = min( H1[..0][0] + H2[0..][0],  H1[..1][1] + H2[1..][0],  H1[..1][0] + H2[1..][1] ).
    let zero = Cost {
        count: 0,
        len2: L::zero(),
    };
    let leaf: [Option<Cost<L>>; 16] = std::array::from_fn(|s| {
        if s >> 2 == 0 {
            Some(zero.clone())
        } else {
            None
        }
    });
    let mut f: Vec<[Option<Cost<L>>; 16]> = vec![std::array::from_fn(|_| None); m];
    let mut choice = vec![[0u8; 16]; m];
    // One side: h[a_near | a_k << 1 | r_near << 2 | duty << 3] and its argmin (c | r_near' << 1 | r_k' << 2),
    // for a child table indexed [a_near, a_k, r_near', r_k'] (`near_first`) or [a_k, a_near, r_k', r_near'].
    fn side<L: Clone + Ord + Add<Output = L>>(
        child: &[Option<Cost<L>>; 16],
        w: &Cost<L>,
        near_first: bool,
    ) -> ([Option<Cost<L>>; 16], [u8; 16]) {
        let mut h: [Option<Cost<L>>; 16] = std::array::from_fn(|_| None);
        let mut arg = [0u8; 16];
        for (idx, slot) in h.iter_mut().enumerate() {
            let (a_near, a_k, r_near, duty) =
                (idx & 1, (idx >> 1) & 1, (idx >> 2) & 1, (idx >> 3) & 1);
            for cand in 0u8..8 {
                let (c, rn, rk) = (
                    (cand & 1) as usize,
                    ((cand >> 1) & 1) as usize,
                    ((cand >> 2) & 1) as usize,
                );
                if (r_near == 1 && c | rn == 0) || (duty == 1 && c | rk == 0) {
                    continue;
                }
                let key = if near_first {
                    a_near | a_k << 1 | rn << 2 | rk << 3
                } else {
                    a_k | a_near << 1 | rk << 2 | rn << 3
                };
                let Some(x) = &child[key] else { continue };
                let cost = if c == 1 { x + w } else { x.clone() };
                if slot.as_ref().is_none_or(|b| cost < *b) {
                    *slot = Some(cost);
                    arg[idx] = cand;
                }
            }
        }
        (h, arg)
    }
    for &t in order.iter().rev() {
        let [i, j] = parent_edge[t];
        let k = apex[t];
        let f1 = match children[t][0] {
            NONE => &leaf,
            c => &f[c as usize],
        };
        let (h1, g1) = side(f1, &edge_cost(i, k)?, true);
        let f2 = match children[t][1] {
            NONE => &leaf,
            c => &f[c as usize],
        };
        let (h2, g2) = side(f2, &edge_cost(k, j)?, false);
        let mut best: [Option<Cost<L>>; 16] = std::array::from_fn(|_| None);
        let mut arg = [0u8; 16];
        for (s, slot) in best.iter_mut().enumerate() {
            let (ai, aj, ri, rj) = (s & 1, (s >> 1) & 1, (s >> 2) & 1, (s >> 3) & 1);
            // (a_k, x, y) in a fixed order; the first optimum is kept.
            for (ak, x, y) in [(0usize, 0usize, 0usize), (1, 1, 0), (1, 0, 1)] {
                if ai | ak | aj == 0 {
                    continue;
                }
                let (i1, i2) = (
                    ai | ak << 1 | ri << 2 | x << 3,
                    aj | ak << 1 | rj << 2 | y << 3,
                );
                let (Some(p), Some(q)) = (&h1[i1], &h2[i2]) else {
                    continue;
                };
                let cost = p + q;
                if slot.as_ref().is_none_or(|b| cost < *b) {
                    *slot = Some(cost);
                    // Pack: a_k, then side 1's (c1, r_i1, r_k1), then side 2's (c2, r_j2, r_k2).
                    arg[s] = ak as u8 | g1[i1] << 1 | g2[i2] << 4;
                }
            }
        }
        f[t] = best;
        choice[t] = arg;
    }
    // The root edge 0-1 itself may be chosen (c0).
    let root_cost = edge_cost(root_edge[0], root_edge[1])?;
    let mut best: Option<(Cost<L>, usize, bool)> = None;
    for (s, fs) in f[root].iter().enumerate() {
        let (au, av, ru, rv) = (s & 1, (s >> 1) & 1, (s >> 2) & 1, (s >> 3) & 1);
        for c0 in [false, true] {
            if (au == 1 && !c0 && ru == 0) || (av == 1 && !c0 && rv == 0) {
                continue;
            }
            let Some(x) = fs else { continue };
            let cost = if c0 { x + &root_cost } else { x.clone() };
            if best.as_ref().is_none_or(|b| cost < b.0) {
                best = Some((cost, s, c0));
            }
        }
    }
    let (_, s0, c0) = best.ok_or_else(|| {
        internal("no complete deployment (impossible: every vertex set of all vertices works)")
    })?;
    // Reconstruct top-down.
    let mut guards: Vec<[usize; 2]> = Vec::new();
    if c0 {
        guards.push([0, 1]);
    }
    let mut stack = vec![(root, s0)];
    while let Some((t, s)) = stack.pop() {
        let byte = choice[t][s] as usize;
        let (ai, aj) = (s & 1, (s >> 1) & 1);
        let ak = byte & 1;
        let (c1, ri1, rk1) = ((byte >> 1) & 1, (byte >> 2) & 1, (byte >> 3) & 1);
        let (c2, rj2, rk2) = ((byte >> 4) & 1, (byte >> 5) & 1, (byte >> 6) & 1);
        let [i, j] = parent_edge[t];
        let k = apex[t];
        if c1 == 1 {
            guards.push([i.min(k) as usize, i.max(k) as usize]);
        }
        if c2 == 1 {
            guards.push([k.min(j) as usize, k.max(j) as usize]);
        }
        if children[t][0] != NONE {
            stack.push((children[t][0] as usize, ai | ak << 1 | ri1 << 2 | rk1 << 3));
        }
        if children[t][1] != NONE {
            stack.push((children[t][1] as usize, ak | aj << 1 | rk2 << 2 | rj2 << 3));
        }
    }
    guards.sort_unstable();
    Ok(guards)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Rational;
    use crate::io::number::Num;
    use crate::limits::Limits;

    #[test]
    fn integer_grid_is_a_uniform_scaling() {
        // Dyadic doubles (exact-double representation), i128 and big coordinates.
        let cases: Vec<Vec<[Num; 2]>> = vec![
            [[0.5, 0.25], [3.0, 0.125], [2.0, 7.5], [-1.75, 3.0]]
                .iter()
                .map(|p| [Num::Double(p[0]), Num::Double(p[1])])
                .collect(),
            [[1e30, 0.0], [3e30, 1e30], [0.0, 2e30], [-5e29, 1e30]]
                .iter()
                .map(|p| [Num::Double(p[0]), Num::Double(p[1])])
                .collect(),
            crate::testing::gen::to_nums(&[[1, 1], [1 << 40, 3], [7, 1 << 41], [-5, 9]].map(
                |p: [i64; 2]| {
                    [
                        Rational::new(BigInt::from(p[0]), BigInt::from(3)),
                        Rational::new(BigInt::from(p[1]) << 30u32, BigInt::from(1) << 60u32),
                    ]
                },
            )),
        ];
        for pts in cases {
            let poly = Polygon::new(&pts, &Limits::default()).unwrap();
            let grid = integer_grid(poly.coords()).expect("fits the grid");
            let (r0, g0) = (poly.stored_point(1)[0].clone(), grid[1][0]);
            assert!(!r0.is_zero());
            for (i, g) in grid.iter().enumerate() {
                let r = poly.stored_point(i);
                for k in 0..2 {
                    // g / r == g0 / r0 for every coordinate: one common factor.
                    assert_eq!(
                        Rational::from_integer(BigInt::from(g[k])) * &r0,
                        &r[k] * Rational::from_integer(BigInt::from(g0))
                    );
                }
            }
        }
    }

    #[test]
    fn u320_matches_big_integers() {
        let mut s = 3u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s
        };
        let big = |x: &U320| {
            x.0.iter()
                .rev()
                .fold(BigUint::zero(), |acc, &l| (acc << 64u32) + BigUint::from(l))
        };
        for _ in 0..5000 {
            let a = U320::from_parts(
                (next() as u128) << 64 | next() as u128 >> (next() % 64),
                next() as u128,
            );
            let b = U320::from_parts(
                next() as u128 >> (next() % 128),
                (next() as u128) << 64 | next() as u128,
            );
            assert_eq!(big(&(a + b)), big(&a) + big(&b));
            assert_eq!(a.cmp(&b), big(&a).cmp(&big(&b)));
            assert_eq!(a.bits() as u64, big(&a).bits());
        }
    }
}

//! The exact fallback triangulation: partition into y-monotone pieces by a plane sweep, then
//! triangulate each piece with the stack algorithm (de Berg, van Kreveld, Overmars,
//! Schwarzkopf, *Computational Geometry*, ch. 3). O(n log n), every decision an exact
//! predicate, so it serves coordinates that are not exact doubles (AGPLIB `randsimple`, big
//! rationals). "Above" is y, then smaller x: the lexicographic tie-break acts as an
//! infinitesimal rotation, so horizontal edges and collinear chains need no special cases.
//! Ears are cut only on strict convex turns, so no zero-area triangle is ever produced.

use super::faces::faces_of_chords;
use crate::exact::predicates::ExactPoints;
use crate::exact::Sign;
use crate::geom::sweep_tree::SweepTree;
use std::cmp::Ordering;

/// Points in counter-clockwise rank order: rank r is input vertex `idx[r]`.
pub struct Ranked<'a, P> {
    pub p: &'a P,
    pub idx: &'a [u32],
}

impl<P: ExactPoints> ExactPoints for Ranked<'_, P> {
    fn len(&self) -> usize {
        self.idx.len()
    }
    #[inline]
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        self.p.orient(
            self.idx[a] as usize,
            self.idx[b] as usize,
            self.idx[c] as usize,
        )
    }
    fn incircle(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        let i = |k: usize| self.idx[k] as usize;
        self.p.incircle(i(a), i(b), i(c), i(d))
    }
    #[inline]
    fn cmp_x(&self, a: usize, b: usize) -> Ordering {
        self.p.cmp_x(self.idx[a] as usize, self.idx[b] as usize)
    }
    #[inline]
    fn cmp_y(&self, a: usize, b: usize) -> Ordering {
        self.p.cmp_y(self.idx[a] as usize, self.idx[b] as usize)
    }
}

/// Is a above b in the sweep order (y, then smaller x)?
#[inline]
fn above<P: ExactPoints>(p: &P, a: usize, b: usize) -> bool {
    match p.cmp_y(a, b) {
        Ordering::Greater => true,
        Ordering::Less => false,
        Ordering::Equal => p.cmp_x(a, b) == Ordering::Less,
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Start,
    End,
    Split,
    Merge,
    Regular,
}

/// Triangulate the counter-clockwise simple polygon `p` (ranks 0..n). Returns triangles in
/// rank space, counter-clockwise.
pub fn triangulate<P: ExactPoints>(p: &P) -> Result<Vec<[u32; 3]>, String> {
    let chords = monotone_partition(p)?;
    let faces = faces_of_chords(p.len(), &chords)?;
    let mut out = Vec::with_capacity(p.len().saturating_sub(2));
    for f in faces {
        triangulate_monotone(p, &f, &mut out)?;
    }
    Ok(out)
}

fn kind<P: ExactPoints>(p: &P, v: usize) -> Kind {
    let n = p.len();
    let (u, w) = ((v + n - 1) % n, (v + 1) % n);
    let (au, aw) = (above(p, v, u), above(p, v, w));
    let convex = p.orient(u, v, w) == Sign::Positive;
    match (au, aw) {
        (true, true) if convex => Kind::Start,
        (true, true) => Kind::Split,
        (false, false) if convex => Kind::End,
        (false, false) => Kind::Merge,
        _ => Kind::Regular,
    }
}

/// Diagonals (in rank space) that split `p` into y-monotone pieces.
pub fn monotone_partition<P: ExactPoints>(p: &P) -> Result<Vec<[u32; 2]>, String> {
    let n = p.len();
    let kinds: Vec<Kind> = (0..n).map(|v| kind(p, v)).collect();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by(|&a, &b| {
        if a == b {
            Ordering::Equal
        } else if above(p, a as usize, b as usize) {
            Ordering::Less
        } else {
            Ordering::Greater
        }
    });
    // Status: edges e_j = (j, j+1) with the interior to their right (they run downward),
    // ordered left to right; helper[e] as in de Berg et al.
    let mut tree = SweepTree::with_capacity(64);
    let mut handle = vec![u32::MAX; n];
    let mut helper = vec![u32::MAX; n];
    let mut diags: Vec<[u32; 2]> = Vec::new();
    let err = |v: usize| {
        format!(
            "monotone partition: vertex {v} touches an edge (validation should have refused it)"
        )
    };
    // Is edge t (downward, t -> t+1) left of vertex v?
    let left_of = |t: u32, v: usize| -> Result<bool, String> {
        match p.orient(t as usize, (t as usize + 1) % n, v) {
            Sign::Positive => Ok(true),
            Sign::Negative => Ok(false),
            Sign::Zero => Err(err(v)),
        }
    };
    let is_merge = |h: u32| kinds.get(h as usize) == Some(&Kind::Merge);
    let take = |handle: &mut Vec<u32>, e: usize| -> Result<u32, String> {
        let h = std::mem::replace(&mut handle[e], u32::MAX);
        if h == u32::MAX {
            return Err(format!(
                "monotone partition: edge {e} is not in the sweep status"
            ));
        }
        Ok(h)
    };
    for &v32 in &order {
        let v = v32 as usize;
        let prev_e = (v + n - 1) % n;
        let insert = |tree: &mut SweepTree,
                      handle: &mut Vec<u32>,
                      helper: &mut Vec<u32>|
         -> Result<(), String> {
            let h = tree.insert_by(v as u32, |t| Ok::<bool, String>(!left_of(t, v)?))?;
            handle[v] = h;
            helper[v] = v as u32;
            Ok(())
        };
        let edge_left = |tree: &SweepTree| -> Result<u32, String> {
            let h = tree
                .find_last(|t| left_of(t, v))?
                .ok_or_else(|| format!("monotone partition: no edge left of vertex {v}"))?;
            Ok(tree.item(h))
        };
        match kinds[v] {
            Kind::Start => insert(&mut tree, &mut handle, &mut helper)?,
            Kind::End => {
                let hp = helper[prev_e];
                if is_merge(hp) {
                    diags.push([v32, hp]);
                }
                tree.remove(take(&mut handle, prev_e)?);
            }
            Kind::Split => {
                let ej = edge_left(&tree)? as usize;
                if helper[ej] as usize >= n {
                    return Err(format!("monotone partition: edge {ej} has no helper"));
                }
                diags.push([v32, helper[ej]]);
                helper[ej] = v32;
                insert(&mut tree, &mut handle, &mut helper)?;
            }
            Kind::Merge => {
                let hp = helper[prev_e];
                if is_merge(hp) {
                    diags.push([v32, hp]);
                }
                tree.remove(take(&mut handle, prev_e)?);
                let ej = edge_left(&tree)? as usize;
                if is_merge(helper[ej]) {
                    diags.push([v32, helper[ej]]);
                }
                helper[ej] = v32;
            }
            Kind::Regular => {
                // Interior to the right of v exactly when the boundary runs downward at v.
                if above(p, prev_e, v) {
                    let hp = helper[prev_e];
                    if is_merge(hp) {
                        diags.push([v32, hp]);
                    }
                    tree.remove(take(&mut handle, prev_e)?);
                    insert(&mut tree, &mut handle, &mut helper)?;
                } else {
                    let ej = edge_left(&tree)? as usize;
                    if is_merge(helper[ej]) {
                        diags.push([v32, helper[ej]]);
                    }
                    helper[ej] = v32;
                }
            }
        }
    }
    if !tree.is_empty() {
        return Err("monotone partition: the sweep ended with open edges".into());
    }
    for d in diags.iter_mut() {
        if d[0] > d[1] {
            d.swap(0, 1);
        }
    }
    diags.sort_unstable();
    diags.dedup();
    Ok(diags)
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Chain {
    Left,
    Right,
    Ends,
}

/// Triangulate the y-monotone face `f` (counter-clockwise ranks) with the stack algorithm.
fn triangulate_monotone<P: ExactPoints>(
    p: &P,
    f: &[u32],
    out: &mut Vec<[u32; 3]>,
) -> Result<(), String> {
    let m = f.len();
    if m < 3 {
        return Err("monotone piece with fewer than 3 vertices".into());
    }
    let emit = |a: u32, b: u32, c: u32, out: &mut Vec<[u32; 3]>| -> Result<(), String> {
        match p.orient(a as usize, b as usize, c as usize) {
            Sign::Positive => out.push([a, b, c]),
            Sign::Negative => out.push([a, c, b]),
            Sign::Zero => {
                return Err(format!(
                    "monotone triangulation produced a zero-area triangle ({a}, {b}, {c})"
                ))
            }
        }
        Ok(())
    };
    if m == 3 {
        return emit(f[0], f[1], f[2], out);
    }
    let hi = |a: u32, b: u32| above(p, a as usize, b as usize);
    let top = (0..m).fold(0, |best, i| if hi(f[i], f[best]) { i } else { best });
    let bot = (0..m).fold(0, |best, i| if hi(f[best], f[i]) { i } else { best });
    // Counter-clockwise from the top runs down the left chain to the bottom.
    let mut left = Vec::new();
    let mut i = (top + 1) % m;
    while i != bot {
        left.push(f[i]);
        i = (i + 1) % m;
    }
    let mut right = Vec::new();
    let mut i = (bot + 1) % m;
    while i != top {
        right.push(f[i]);
        i = (i + 1) % m;
    }
    right.reverse(); // top to bottom
                     // Merge the two chains into one sequence, top to bottom.
    let mut u: Vec<(u32, Chain)> = Vec::with_capacity(m);
    u.push((f[top], Chain::Ends));
    let (mut a, mut b) = (0, 0);
    while a < left.len() || b < right.len() {
        if b == right.len() || (a < left.len() && hi(left[a], right[b])) {
            u.push((left[a], Chain::Left));
            a += 1;
        } else {
            u.push((right[b], Chain::Right));
            b += 1;
        }
    }
    u.push((f[bot], Chain::Ends));
    for w in u.windows(2) {
        if !hi(w[0].0, w[1].0) {
            return Err("monotone triangulation: a piece is not y-monotone".into());
        }
    }
    let mut stack: Vec<(u32, Chain)> = vec![u[0], u[1]];
    for &(uj, cj) in &u[2..m - 1] {
        // The stack holds at least two vertices here (it starts with two and every step
        // below leaves two on it); an empty one would be a bug, reported, never patched.
        let Some(&top) = stack.last() else {
            return Err("monotone triangulation: empty vertex stack".into());
        };
        if cj != top.1 {
            // Opposite chains: fan from uj to the whole stack.
            for w in stack.windows(2) {
                emit(uj, w[0].0, w[1].0, out)?;
            }
            stack.clear();
            stack.push(top);
            stack.push((uj, cj));
        } else {
            stack.pop();
            let mut last = top;
            while let Some(&below) = stack.last() {
                let s = below.0;
                let convex = match cj {
                    Chain::Left => p.orient(s as usize, last.0 as usize, uj as usize),
                    _ => p.orient(uj as usize, last.0 as usize, s as usize),
                } == Sign::Positive;
                if !convex {
                    break;
                }
                emit(s, last.0, uj, out)?;
                stack.pop();
                last = below;
            }
            stack.push(last);
            stack.push((uj, cj));
        }
    }
    let bottom = u[m - 1].0;
    for w in stack.windows(2) {
        emit(bottom, w[0].0, w[1].0, out)?;
    }
    Ok(())
}

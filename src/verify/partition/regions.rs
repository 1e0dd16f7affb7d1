//! Regions: cells of one mode, merged across slabs and across triangle edges
//! (`verdict-design.md` §3), and the region adjacency graph the fixpoint runs on.
//!
//! Two cells *touch* when they share an open 1-dimensional boundary piece:
//! - in one slab, vertically consecutive cells (the bound between them spans the open slab);
//! - across a critical line x = X inside a triangle, a left and a right cell whose open
//!   intervals on that line overlap (each bound's height at X is its limit, an exact `Real`;
//!   the same bound on both sides has the same height, so it is computed once);
//! - across a diagonal, a cell of each triangle whose open contact intervals on the diagonal
//!   overlap (in x along a non-vertical diagonal, exact `OneRoot`s; in y along a vertical one).
//!
//! Touching cells with equal modes are united (union-find); a region is a class. Cells of a
//! class are connected through shared boundary pieces with one mode, which is the SPEC's "a
//! connected set of cells with the same mode". Touching cells of different classes make their
//! regions adjacent.

use super::{triangle_cells, Bound, Cell, Curves, Height, Num, PartitionError, TriangleCells};
use crate::geom::triangulation::NONE;
use crate::geom::Triangulation;
use crate::law::strategy::{State, Strategy};
use crate::verify::reach::RegionGraph;
use std::cmp::Ordering;

/// A region: a class of touching cells with one mode.
#[derive(Clone, Debug)]
pub struct Region {
    pub mode: Vec<State>,
    /// Indices into [`Partition::cells`], increasing.
    pub cells: Vec<usize>,
    /// The triangles its cells lie in, increasing.
    pub triangles: Vec<usize>,
    /// Some cell of it is uncovered.
    pub uncovered: bool,
}

/// Every triangle's cells, the regions and their adjacency.
#[derive(Clone, Debug)]
pub struct Partition {
    /// All cells, triangle by triangle, slab by slab, bottom to top.
    pub cells: Vec<Cell>,
    /// Per cell, its region.
    pub region_of: Vec<usize>,
    pub regions: Vec<Region>,
    pub graph: RegionGraph,
}

impl Partition {
    /// The first uncovered cell (the verdict: `None` means the guards track).
    pub fn first_uncovered(&self) -> Option<&Cell> {
        self.cells.iter().find(|c| !c.covered)
    }

    /// Sanity checks of the construction: every cell's mode is its region's, a region is
    /// uncovered iff one of its cells is, adjacency is symmetric and never a self-loop.
    pub fn check(&self) -> Result<(), String> {
        for (i, c) in self.cells.iter().enumerate() {
            let r = &self.regions[self.region_of[i]];
            if r.mode != c.mode {
                return Err(format!("cell {i} has a mode other than its region's"));
            }
            if !c.covered && !r.uncovered {
                return Err(format!("cell {i} is uncovered, its region is not"));
            }
        }
        for (r, reg) in self.regions.iter().enumerate() {
            if reg.uncovered != reg.cells.iter().any(|&c| !self.cells[c].covered) {
                return Err(format!(
                    "region {r}: uncovered flag disagrees with its cells"
                ));
            }
            for &q in &self.graph.adjacency[r] {
                if q == r || !self.graph.adjacency[q].contains(&r) {
                    return Err(format!("adjacency {r}-{q} is not symmetric"));
                }
            }
        }
        Ok(())
    }
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }
    fn union(&mut self, a: usize, b: usize) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            self.0[a.max(b)] = a.min(b);
        }
    }
}

/// Pairs of open intervals that overlap, from two lists that each tile one range from bottom
/// to top (up to finitely many points): the classic merge, advancing the one ending first.
fn overlapping<K>(
    a: &[(K, K, usize)],
    b: &[(K, K, usize)],
    cmp: impl Fn(&K, &K) -> Ordering,
    mut hit: impl FnMut(usize, usize),
) {
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let lo = if cmp(&a[i].0, &b[j].0) == Ordering::Greater {
            &a[i].0
        } else {
            &b[j].0
        };
        let end = cmp(&a[i].1, &b[j].1);
        let hi = if end == Ordering::Less {
            &a[i].1
        } else {
            &b[j].1
        };
        if cmp(lo, hi) == Ordering::Less {
            hit(a[i].2, b[j].2);
        }
        match end {
            Ordering::Less => i += 1,
            Ordering::Greater => j += 1,
            Ordering::Equal => {
                i += 1;
                j += 1;
            }
        }
    }
}

/// Contacts of slabs j (its right end) and j + 1 (its left end) on their common line, with
/// each bound's height computed once.
fn across_line(tc: &TriangleCells, j: usize) -> [Vec<(Height, Height, usize)>; 2] {
    let x = &tc.slabs[j].xr;
    let mut cache: Vec<(Bound, Height)> = Vec::new();
    let mut height = |b: Bound| -> Height {
        if let Some((_, h)) = cache.iter().find(|(c, _)| *c == b) {
            return h.clone();
        }
        let h = tc.height_at(b, j + 1, x);
        cache.push((b, h.clone()));
        h
    };
    [j, j + 1].map(|k| {
        let slab = &tc.slabs[k];
        let h: Vec<Height> = slab.bounds.iter().map(|&b| height(b)).collect();
        (0..h.len().saturating_sub(1))
            .map(|i| (h[i].clone(), h[i + 1].clone(), slab.first + i))
            .collect()
    })
}

enum EdgeContacts {
    /// Along a non-vertical edge, by x.
    X(Vec<(Num, Num, usize)>),
    /// Along a vertical edge, by y.
    Y(Vec<(Height, Height, usize)>),
}

/// The cells of a triangle touching its edge k, in increasing x (or y), with local indices.
fn edge_contacts(tc: &TriangleCells, k: usize) -> EdgeContacts {
    let (a, b) = (&tc.verts[k], &tc.verts[(k + 1) % 3]);
    if a[0] == b[0] {
        let left = tc.verts.iter().all(|v| v[0] >= a[0]);
        return EdgeContacts::Y(match (left, tc.slabs.len()) {
            (_, 0) => Vec::new(),
            (true, _) => tc.contacts_at_end(0, false),
            (false, n) => tc.contacts_at_end(n - 1, true),
        });
    }
    let mut out = Vec::new();
    for slab in &tc.slabs {
        let n = slab.bounds.len();
        if n < 2 {
            continue;
        }
        if slab.bounds[0] == Bound::Edge(k) {
            out.push((slab.xl.clone(), slab.xr.clone(), slab.first));
        } else if slab.bounds[n - 1] == Bound::Edge(k) {
            out.push((slab.xl.clone(), slab.xr.clone(), slab.first + n - 2));
        }
    }
    EdgeContacts::X(out)
}

/// Every triangle's cells, united into regions with their adjacency.
pub fn partition(s: &Strategy, tri: &Triangulation) -> Result<Partition, PartitionError> {
    partition_with(s, tri, &Curves::of(s, tri))
}

/// [`partition`] with the curves already built (`Curves::of(s, tri)`), for a caller that
/// needs them again (the counterexample's walk). Cells carry no outline.
pub fn partition_with(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
) -> Result<Partition, PartitionError> {
    build(s, tri, curves, false)
}

/// [`partition_with`], every cell with its outline in doubles (for drawing).
pub fn partition_with_outlines(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
) -> Result<Partition, PartitionError> {
    build(s, tri, curves, true)
}

fn build(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    outlines: bool,
) -> Result<Partition, PartitionError> {
    if !curves.complete {
        return Err(PartitionError::Incomplete);
    }
    let nt = tri.triangles().len();
    let mut per: Vec<TriangleCells> = (0..nt)
        .map(|t| triangle_cells(s, tri, curves, t))
        .collect::<Result<_, _>>()?;
    if outlines {
        per.iter_mut().for_each(TriangleCells::fill_outlines);
    }
    let mut offset = Vec::with_capacity(nt + 1);
    let mut total = 0;
    offset.push(total);
    for tc in &per {
        total += tc.cells.len();
        offset.push(total);
    }
    let mut touching: Vec<(usize, usize)> = Vec::new();
    for (t, tc) in per.iter().enumerate() {
        let o = offset[t];
        for slab in &tc.slabs {
            for i in 1..slab.bounds.len().saturating_sub(1) {
                touching.push((o + slab.first + i - 1, o + slab.first + i));
            }
        }
        for j in 0..tc.slabs.len().saturating_sub(1) {
            let [l, r] = across_line(tc, j);
            overlapping(&l, &r, Height::cmp, |a, b| touching.push((o + a, o + b)));
        }
    }
    let tris = tri.triangles();
    for t in 0..nt {
        for (k, &u) in tri.neighbors(t).iter().enumerate() {
            if u == NONE || (u as usize) < t {
                continue;
            }
            let u = u as usize;
            let (a, b) = (tris[t][k], tris[t][(k + 1) % 3]);
            let Some(ku) = (0..3).find(|&m| tris[u][m] == b && tris[u][(m + 1) % 3] == a) else {
                continue;
            };
            let (ot, ou) = (offset[t], offset[u]);
            let mut hit = |x: usize, y: usize| touching.push((ot + x, ou + y));
            match (edge_contacts(&per[t], k), edge_contacts(&per[u], ku)) {
                (EdgeContacts::X(p), EdgeContacts::X(q)) => overlapping(&p, &q, Num::cmp, &mut hit),
                (EdgeContacts::Y(p), EdgeContacts::Y(q)) => {
                    overlapping(&p, &q, Height::cmp, &mut hit)
                }
                _ => {} // the same edge is vertical from both sides
            }
        }
    }
    let cells: Vec<Cell> = per.into_iter().flat_map(|tc| tc.cells).collect();
    let mut uf = UnionFind((0..cells.len()).collect());
    for &(a, b) in &touching {
        if cells[a].mode == cells[b].mode {
            uf.union(a, b);
        }
    }
    let mut id = vec![usize::MAX; cells.len()];
    let mut regions: Vec<Region> = Vec::new();
    let mut region_of = Vec::with_capacity(cells.len());
    for (i, c) in cells.iter().enumerate() {
        let root = uf.find(i);
        if id[root] == usize::MAX {
            id[root] = regions.len();
            regions.push(Region {
                mode: c.mode.clone(),
                cells: Vec::new(),
                triangles: Vec::new(),
                uncovered: false,
            });
        }
        let r = &mut regions[id[root]];
        r.cells.push(i);
        if r.triangles.last() != Some(&c.triangle) {
            r.triangles.push(c.triangle);
        }
        r.uncovered |= !c.covered;
        region_of.push(id[root]);
    }
    for r in &mut regions {
        r.triangles.sort_unstable();
        r.triangles.dedup();
    }
    let mut adjacency = vec![Vec::new(); regions.len()];
    for &(a, b) in &touching {
        let (ra, rb) = (region_of[a], region_of[b]);
        if ra != rb {
            adjacency[ra].push(rb);
            adjacency[rb].push(ra);
        }
    }
    for adj in &mut adjacency {
        adj.sort_unstable();
        adj.dedup();
    }
    let graph = RegionGraph {
        uncovered: regions.iter().map(|r| r.uncovered).collect(),
        adjacency,
    };
    Ok(Partition {
        cells,
        region_of,
        regions,
        graph,
    })
}

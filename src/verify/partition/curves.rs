//! The curves that decide coverage, per triangle (`Curves`), and the pruning of atom level
//! pieces certainly inside a sublevel set (`AtomPrune`), kept apart from the decomposition.

use super::partition_level_set;
use crate::exact::SqrtSum;
use crate::geodesic::atom_level::{EdgeMarks, RealLevelPiece};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::law::strategy::{SExtPiece, Strategy};

/// The tag of pieces that belong to no single atom's level set.
pub(crate) const FIELD: usize = usize::MAX;

/// Every guard's s_ext pieces, by triangle (built once for all triangles).
pub struct Curves {
    pub(super) by_triangle: Vec<Vec<SExtPiece>>,
    /// Per triangle, parallel to `by_triangle`: which level set a piece belongs to, one id per
    /// (guard, atom) (`proofs/regions.md` §2: pieces of one atom's level set meet only at
    /// shared ends); [`FIELD`] for the pieces of a field of whole triangles (supersets, which
    /// may cross each other).
    pub(super) tags: Vec<Vec<usize>>,
    /// Per triangle, parallel to `by_triangle`: the edges each end of a `Real` piece is known
    /// to lie on (`EdgeMarks`; zero for exact pieces, whose incidences are decided exactly).
    pub(super) marks: Vec<Vec<EdgeMarks>>,
    /// Every atom's level set could be walked (else some curves are missing).
    pub(crate) complete: bool,
    /// Per triangle, the guards with a piece there (sorted): only their states can change
    /// inside it.
    pub(super) varying: Vec<Vec<usize>>,
    /// Per triangle, parallel to `by_triangle`: the guard whose curve it is. Guard i's state
    /// changes only across guard i's curves (`proofs/open-set.md` §2, corollary), so a cell inherits
    /// every other guard's state from its neighbour in the slab.
    pub(super) owner: Vec<Vec<usize>>,
    /// Per triangle, pairs (l, i): type-2 guard i has atoms there cut by co-coverer l's
    /// sublevel constraint, so i's frontier ∂B_t runs on l's field pieces, and those pieces
    /// are i's curves too (`proofs/open-set.md` §2a).
    pub(super) co_owners: Vec<Vec<(usize, usize)>>,
}

impl Curves {
    /// How many curves run in triangle t: (exact s_ext pieces, `Real` s_ext pieces, guards
    /// whose atoms' frontier runs on another guard's pieces), before merging equal ones
    /// (diagnostics).
    /// Per guard with pieces in triangle t: (guard, exact pieces, `Real` pieces), before
    /// merging (diagnostics).
    pub fn owners_in(&self, t: usize) -> Vec<(usize, usize, usize)> {
        let mut out: Vec<(usize, usize, usize)> = Vec::new();
        let list = self.by_triangle.get(t).map_or(&[][..], |v| v.as_slice());
        let owner = self.owner.get(t).map_or(&[][..], |v| v.as_slice());
        for (p, &i) in list.iter().zip(owner) {
            let k = match out.iter().position(|r| r.0 == i) {
                Some(k) => k,
                None => {
                    out.push((i, 0, 0));
                    out.len() - 1
                }
            };
            match p {
                SExtPiece::Exact(_) => out[k].1 += 1,
                SExtPiece::Real(_) => out[k].2 += 1,
            }
        }
        out
    }

    pub fn pieces_in(&self, t: usize) -> (usize, usize, usize) {
        let list = self.by_triangle.get(t).map_or(&[][..], |v| v.as_slice());
        let exact = list
            .iter()
            .filter(|p| matches!(p, SExtPiece::Exact(_)))
            .count();
        let co = self.co_owners.get(t).map_or(0, Vec::len);
        (exact, list.len() - exact, co)
    }

    /// The `Real` pieces in triangle t with their tags (one per (guard, atom)), for
    /// diagnostics (`examples/cell_census.rs`).
    pub fn real_pieces_in(&self, t: usize) -> Vec<(usize, &RealLevelPiece)> {
        let list = self.by_triangle.get(t).map_or(&[][..], Vec::as_slice);
        let tags = self.tags.get(t).map_or(&[][..], Vec::as_slice);
        list.iter()
            .zip(tags)
            .filter_map(|(p, &tag)| match p {
                SExtPiece::Real(r) => Some((tag, r)),
                SExtPiece::Exact(_) => None,
            })
            .collect()
    }

    pub fn of(s: &Strategy, tri: &Triangulation) -> Curves {
        let nt = tri.triangles().len();
        let mut c = Curves {
            by_triangle: vec![Vec::new(); nt],
            tags: vec![Vec::new(); nt],
            marks: vec![Vec::new(); nt],
            complete: true,
            varying: vec![Vec::new(); nt],
            co_owners: vec![Vec::new(); nt],
            owner: vec![Vec::new(); nt],
        };
        let mut next_tag = 0;
        for (i, g) in s.guards.iter().enumerate() {
            for a in &g.atoms {
                let t = a.atom.triangle;
                if let Some(list) = c.co_owners.get_mut(t) {
                    // A = t ∩ ⋂ {φ_(l,k) <= d_M^l}, and B_t = t ∩ ⋂_l {δ_l <= d_M^l}: the
                    // frontier lies on the co-coverers' level sets {δ_l = d_M^l} ∩ t, which
                    // guard l's own field pieces in t cover (`proofs/open-set.md` §2a).
                    for &(l, _) in &a.atom.sources {
                        if !list.contains(&(l, i)) {
                            list.push((l, i));
                        }
                    }
                    // The guard is at v_α on A and not off it: its state varies in t.
                    if c.varying[t].last() != Some(&i) {
                        c.varying[t].push(i);
                    }
                }
            }
            // s_ext (`GuardLaw::s_ext`), with each piece's level set.
            let Some(f) = g.field() else { continue };
            let first_tag = next_tag;
            next_tag += g.atoms.len();
            let prune = AtomPrune::of(s, g);
            let euclidean = s.metric == crate::geodesic::Metric::Euclidean;
            // Per atom, the exact supporting lines of its offset's segments (Euclidean), on
            // first use.
            let lines: Vec<std::cell::OnceCell<Option<Vec<OffsetLine>>>> =
                g.atoms.iter().map(|_| std::cell::OnceCell::new()).collect();
            for t in 0..nt {
                let push = |c: &mut Curves, p: SExtPiece, tag: usize, marks: EdgeMarks| {
                    c.by_triangle[t].push(p);
                    c.owner[t].push(i);
                    c.tags[t].push(tag);
                    c.marks[t].push(marks);
                    if c.varying[t].last() != Some(&i) {
                        c.varying[t].push(i);
                    }
                };
                // Certainly empty: nothing to build (a cheap bound, no level set).
                if !f.level_set_is_empty(t, &g.d_m2) {
                    for p in partition_level_set(f, t, &g.d_m) {
                        push(&mut c, SExtPiece::Exact(p), FIELD, [0, 0]);
                    }
                }
                // Euclidean: the atoms' straight level pieces as exact chords of t, one per
                // distinct supporting line (many atoms share a constraint line, and their
                // `Real` pieces would overlap on it; `proofs/open-set.md` §2b).
                let mut chords: Vec<OffsetLine> = Vec::new();
                for (k, a) in g.atoms.iter().enumerate() {
                    // Certainly empty: nothing to build (a cheap bound, no level set).
                    if a.level_set_is_empty(t, &g.d_m2) {
                        continue;
                    }
                    match a.level_set_marked(t, &g.d_m) {
                        Some(ps) => {
                            let mut straight = false;
                            for (p, m) in ps {
                                if prune.as_ref().is_some_and(|pr| pr.inside(f, k, &p)) {
                                    continue;
                                }
                                if euclidean && matches!(p, RealLevelPiece::Segment(..)) {
                                    straight = true;
                                    continue;
                                }
                                push(&mut c, SExtPiece::Real(p), first_tag + k, m);
                            }
                            if !straight {
                                continue;
                            }
                            match lines[k].get_or_init(|| a.atom.offset_lines(&g.d_m)) {
                                Some(ls) => {
                                    for l in ls {
                                        if !chords.iter().any(|(n, v)| *n == l.0 && *v == l.1) {
                                            chords.push(l.clone());
                                        }
                                    }
                                }
                                None => c.complete = false,
                            }
                        }
                        None => c.complete = false,
                    }
                }
                if !chords.is_empty() {
                    let verts: Vec<QPoint> = tri.triangles()[t]
                        .iter()
                        .map(|&v| s.points[v as usize].clone())
                        .collect();
                    for (n, level) in &chords {
                        if let Some(p) = crate::geodesic::level::line_in_polygon(n, level, &verts) {
                            push(&mut c, SExtPiece::Exact(p), FIELD, [0, 0]);
                        }
                    }
                }
            }
        }
        c
    }
}

/// A line `n·p = level` (n rational, level ∈ K1): an atom's offset line.
type OffsetLine = (QPoint, SqrtSum);

/// Euclidean atoms' level pieces certainly inside {δ_i < d_M} (`proofs/double-filters.md`,
/// "atom level pieces inside the sublevel set"): δ_i is the least of the field of D's
/// triangles and the atoms' distances, so a piece of atom k's level set within d_M of D's
/// boundary or of another atom holds no point of {δ_i = d_M}. Such pieces only add cells.
/// A certified double box `[x, y]`.
type Box64 = [(f64, f64); 2];

struct AtomPrune {
    /// lo(d_M²), rounded down.
    c2_lo: f64,
    /// Per atom: its corners' enclosures (points of the atom, which is convex), and their box.
    corners: Vec<(Vec<Box64>, Box64)>,
}

impl AtomPrune {
    fn of(s: &Strategy, g: &crate::law::strategy::GuardLaw) -> Option<AtomPrune> {
        if s.metric != crate::geodesic::Metric::Euclidean || g.atoms.is_empty() {
            return None;
        }
        let (lo, _) = g.d_m.enclose_f64();
        if lo.is_nan() || lo <= 0.0 {
            return None;
        }
        let corners = g
            .atoms
            .iter()
            .map(|a| {
                let qs: Vec<[(f64, f64); 2]> = a
                    .atom
                    .vertices()
                    .iter()
                    .map(|q| {
                        let (x, y) = q.enclosure_f64();
                        [x, y]
                    })
                    .collect();
                let bx = qs
                    .iter()
                    .fold([(f64::INFINITY, f64::NEG_INFINITY); 2], |b, q| {
                        [0, 1].map(|k| (b[k].0.min(q[k].0), b[k].1.max(q[k].1)))
                    });
                (qs, bx)
            })
            .collect();
        Some(AtomPrune {
            c2_lo: (lo * lo).next_down(),
            corners,
        })
    }

    /// Is the piece of atom k's level set certainly inside {δ_i < d_M}?
    fn inside(&self, f: &crate::geodesic::DistanceField, k: usize, p: &RealLevelPiece) -> bool {
        let Some(b) = p.bbox_f64() else {
            return false;
        };
        // A box gap at least √c2_lo (in doubles, a screen only: a pair it skips is one not
        // tried, never a wrong drop).
        let near = |o: &[(f64, f64); 2]| {
            let g = |k: usize| (o[k].0 - b[k].1).max(b[k].0 - o[k].1).max(0.0);
            g(0) * g(0) + g(1) * g(1) < self.c2_lo
        };
        self.corners.iter().enumerate().any(|(j, (qs, bx))| {
            j != k
                && near(bx)
                && crate::geodesic::atom_level::box_within_points_f64(qs, &b, self.c2_lo)
        }) || f.corners_in_sublevel_f64(&crate::geodesic::box_corners(&b), self.c2_lo)
    }
}

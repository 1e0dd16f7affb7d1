//! Cells of a triangle: the vertical-slab (cylindrical) decomposition of a triangle τ by every
//! curve that decides its coverage, with one rational sample strictly inside each 2-cell and,
//! per cell, the mode (each guard at v_1 / moving / at v_2) and whether τ is covered there
//! (`proofs/open-set.md`; `verdict-design.md` §2.6).
//!
//! Curves: τ's edges and, for every guard with a demand set, its s_ext pieces in τ (exact
//! segments and arcs; a superset of {δ = d_M} ∩ τ). The frontier of a demand set made of whole
//! triangles lies on triangle edges, so inside τ it adds nothing. Critical x-values: τ's
//! vertices, the pieces' ends, arcs' leftmost and rightmost points, and pairwise crossings, all
//! `OneRoot`s sorted exactly. Between consecutive ones a rational x; on that vertical line the
//! pieces' crossings, sorted exactly, and a rational y between consecutive ones inside τ. In an
//! open slab no piece starts, ends or crosses another, so every 2-cell of the arrangement meets
//! some slab cell, which is one of ours.
//!
//! A type-2 guard's frontier in τ (∂B_t, where it stops being at v_α) lies on its
//! co-coverers' level sets, whose pieces are in τ's list already: they become its curves too. Where an atom's level set runs (pieces with
//! `Real` data), the triangle is decomposed the same way on the `Real` rung (`real_cells`).
//! Regions, adjacency and the automaton: `regions`, `automaton`; the law along a segment:
//! `walk`.

use crate::exact::rational as rat;
use crate::exact::{OneRoot, Rational, Real, Sign, SqrtSum};

pub mod automaton;
mod curves;
mod envelope;
mod piece;
mod real_cells;
mod regions;
mod sample;
pub mod walk;
use crate::geodesic::level::LevelPiece;
use crate::geom::curve::{Circle, QPoint, RootPoint};
use crate::geom::Triangulation;
use crate::law::strategy::{SExtPiece, State, Strategy};
pub use regions::{partition, partition_with, partition_with_outlines, Partition, Region};
use std::cmp::Ordering;

pub use curves::Curves;
pub(crate) use curves::FIELD;
pub(crate) use piece::same_point;
use piece::{distinct_pieces, meet, meet_boxed, zero, Piece};
pub(crate) use sample::simplest_between;
use sample::{between_enclosed, between_nums};

/// One slab cell of a triangle.
#[derive(Clone, Debug)]
pub struct Cell {
    pub triangle: usize,
    /// Strictly inside the cell (so strictly inside the triangle).
    pub sample: QPoint,
    /// Per guard, its state at the sample.
    pub mode: Vec<State>,
    /// Some guard stands on the triangle's boundary: at a vertex, or anywhere on its segment
    /// when the segment is an edge of the triangle (SPEC §5.5).
    pub covered: bool,
    /// The cell's outline in doubles, for drawing only (bottom left to right, top back).
    /// Empty unless drawn: [`cells`], [`partition_with_outlines`],
    /// `verdict::certify_drawn`.
    pub outline: Vec<[f64; 2]>,
}

#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PartitionError {
    /// Kept for callers; no triangle is refused any more.
    #[error("triangle {triangle}: a type-2 atom's curves run through it, which this version does not partition")]
    Unsupported { triangle: usize },
    #[error("triangle {triangle}: two critical values closer than doubles separate")]
    TooThin { triangle: usize },
    #[error("a type-2 atom's level set could not be walked (a gap between break points too small for doubles), so some curves are missing")]
    Incomplete,
    /// Kept for callers; no longer produced: coincidences of pieces with deep `Real` data are
    /// decided exactly (`exact::tower`, `proofs/tower-sign.md`).
    #[error("triangle {triangle}: two curve pieces with deep `Real` data nearly coincide (in doubles); deciding them exactly is beyond this version's budget")]
    NearlyCoincident { triangle: usize },
    /// The law gave no state for a guard at a cell's sample or a walked stretch's (a bug: the
    /// sample is inside its closed triangle, in P, where every guard's state is defined).
    /// Formerly read as "moving", a silent default.
    #[error(
        "guard {guard}'s state at a sample in triangle {triangle} could not be determined (a bug)"
    )]
    NoState { triangle: usize, guard: usize },
}

/// The level pieces of `f` at c in triangle t as the partition uses them: in the Euclidean
/// metric trimmed at their meets to drop parts certainly inside {δ < c} (`envelope`); the
/// field's own `level_set` otherwise. Still a superset of {δ = c} ∩ t.
pub fn partition_level_set(
    f: &crate::geodesic::DistanceField,
    t: usize,
    c: &SqrtSum,
) -> Vec<LevelPiece> {
    let pieces = f.level_set(t, c);
    if f.metric() == crate::geodesic::Metric::Euclidean {
        envelope::trim(f, pieces, c)
    } else {
        pieces
    }
}

/// What bounds a slab cell from below or above: τ's edge k (from vertex k to k + 1), or a
/// curve piece (for an arc, its upper (+1) or lower (−1) branch; 0 for a line). Inside an open
/// slab a bound is the graph of one continuous function of x.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Bound {
    Edge(usize),
    Piece(usize, i8),
}

/// One open slab x_l < x < x_r of a triangle: its bounds from bottom to top and the cells
/// between consecutive bounds (`first..first + bounds.len() - 1` in [`TriangleCells::cells`]).
#[derive(Clone, Debug)]
pub(crate) struct Slab {
    pub(crate) xl: Num,
    pub(crate) xr: Num,
    pub(crate) bounds: Vec<Bound>,
    pub(crate) first: usize,
}

/// An exact coordinate of the decomposition: `OneRoot` where every curve is exact, `Real`
/// in triangles where a type-2 atom's level set runs.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived, one per critical line or crossing
pub(crate) enum Num {
    One(OneRoot),
    Re(Real),
}

impl Num {
    pub(crate) fn cmp(&self, o: &Num) -> Ordering {
        match (self, o) {
            (Num::One(a), Num::One(b)) => a.cmp_exact(b),
            _ => self.real().cmp(&o.real()),
        }
    }
    pub(crate) fn real(&self) -> Real {
        match self {
            Num::One(a) => Real::from_one_root(a),
            Num::Re(r) => r.clone(),
        }
    }
    pub(crate) fn to_f64_approx(&self) -> f64 {
        match self {
            Num::One(a) => a.to_f64_approx(),
            Num::Re(r) => r.to_f64_approx(),
        }
    }
    pub(crate) fn enclose_f64(&self) -> (f64, f64) {
        match self {
            Num::One(a) => a.enclose_f64(),
            Num::Re(r) => r.enclose_f64(),
        }
    }
    pub(crate) fn cmp_rational(&self, q: &Rational) -> Ordering {
        match self {
            Num::One(a) => a.cmp_rational(q),
            Num::Re(r) => r.cmp(&Real::from_rational(q.clone())),
        }
    }
}

/// A bound's height on a critical line: a critical point's y, or a `Real` known to differ
/// from every other height on that line.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived, one per bound and critical line
pub(crate) enum Height {
    Event(Num),
    Generic(Real),
}

impl Height {
    pub(crate) fn cmp(&self, o: &Height) -> Ordering {
        match (self, o) {
            (Height::Event(a), Height::Event(b)) => a.cmp(b),
            (Height::Generic(a), Height::Generic(b)) => a.cmp(b),
            (Height::Event(a), Height::Generic(b)) => a.real().cmp(b),
            (Height::Generic(a), Height::Event(b)) => a.cmp(&b.real()),
        }
    }
}

/// Does bound b (an edge of the triangle `verts`, or `piece` for `Bound::Piece`; for an arc,
/// its branch) pass through the point e? Exact, on the `OneRoot` rung.
fn passes_exact(verts: &[QPoint; 3], piece: Option<&Piece>, b: Bound, e: &RootPoint) -> bool {
    if certainly_off(verts, piece, b, e) {
        return false;
    }
    match b {
        Bound::Edge(k) => {
            let (p, q) = (&verts[k], &verts[(k + 1) % 3]);
            // (q − p) × (e − p) = 0, linear in e.
            let (dx, dy) = (rat::sub(&q[0], &p[0]), rat::sub(&q[1], &p[1]));
            e.linear(
                &rat::sub(&rat::mul(&dx, &p[1]), &rat::mul(&dy, &p[0])),
                &dy,
                &(-&dx),
            )
            .is_zero()
        }
        Bound::Piece(_, branch) => match piece {
            Some(Piece::Line { line, .. }) => e
                .linear(&zero(), &line.n[0], &line.n[1])
                .checked_sub(&OneRoot::from_sqrt_sum(line.k.clone()))
                .is_some_and(|d| d.is_zero()),
            Some(Piece::Arc(arc)) => {
                let c = arc.circle();
                e.side_of_circle(c) == Sign::Zero && on_branch(e, c, branch)
            }
            None => false,
        },
    }
}

/// Is e, a point of the circle c, on its upper (`branch` > 0) or lower half (both at the
/// centre's height)?
fn on_branch(e: &RootPoint, c: &Circle, branch: i8) -> bool {
    match e.y().cmp_rational(&c.center[1]) {
        Ordering::Greater => branch > 0,
        Ordering::Less => branch < 0,
        Ordering::Equal => true,
    }
}

/// Is e certainly off bound b's curve? The curve's equation at e (edge: (q − p) × (e − p);
/// line: n·e − k; circle: |e − c|² − R²) in certified doubles (`oneroot::iv`) excludes 0
/// (`proofs/double-filters.md`). `false` when unsure: the exact test decides.
fn certainly_off(verts: &[QPoint; 3], piece: Option<&Piece>, b: Bound, e: &RootPoint) -> bool {
    use crate::exact::oneroot::iv;
    let q = crate::exact::rational::enclose_f64;
    let (ex, ey) = e.enclosure_f64();
    let v = match (b, piece) {
        (Bound::Edge(k), _) => {
            let (p, r) = (&verts[k], &verts[(k + 1) % 3]);
            let (px, py) = (q(&p[0]), q(&p[1]));
            let (dx, dy) = (iv::sub(q(&r[0]), px), iv::sub(q(&r[1]), py));
            iv::sub(iv::mul(dx, iv::sub(ey, py)), iv::mul(dy, iv::sub(ex, px)))
        }
        (Bound::Piece(..), Some(Piece::Line { line, .. })) => iv::sub(
            iv::add(iv::mul(q(&line.n[0]), ex), iv::mul(q(&line.n[1]), ey)),
            line.k.filter_f64(),
        ),
        (Bound::Piece(..), Some(Piece::Arc(arc))) => {
            let c = arc.circle();
            let (dx, dy) = (iv::sub(ex, q(&c.center[0])), iv::sub(ey, q(&c.center[1])));
            let r = c.radius.filter_f64();
            iv::sub(iv::add(iv::mul(dx, dx), iv::mul(dy, dy)), iv::mul(r, r))
        }
        (Bound::Piece(..), None) => return false,
    };
    v.0 > 0.0 || v.1 < 0.0
}

/// A critical point and the pieces it lies on by construction.
type Event = (RootPoint, Vec<usize>);

/// A triangle's cells with the slab structure that says which touch which.
pub(crate) struct TriangleCells {
    pub(crate) verts: [QPoint; 3],
    pieces: Vec<Piece>,
    /// Per critical line (slab j lies between lines j and j + 1), the critical points on it,
    /// each with the pieces it lies on by construction (their ends, extreme points, meets).
    events: Vec<Vec<Event>>,
    /// The same on the `Real` rung, for a triangle where an atom's level set runs: then
    /// `pieces` and `events` are empty, the curves are here, and each critical point carries
    /// the pieces it is known to lie on (with the arc branch when known).
    real: Option<real_cells::RealGeometry>,
    pub(crate) slabs: Vec<Slab>,
    pub(crate) cells: Vec<Cell>,
}

impl TriangleCells {
    /// Does bound b (as a curve; for an arc, its branch) pass through the point e, which
    /// lies on the pieces `on` by construction? For those only the arc's branch is tested.
    fn passes(&self, b: Bound, e: &RootPoint, on: &[usize]) -> bool {
        let piece = match b {
            Bound::Piece(i, _) => self.pieces.get(i),
            Bound::Edge(_) => None,
        };
        if let (Bound::Piece(i, branch), Some(p)) = (b, piece) {
            if on.contains(&i) {
                return match p {
                    Piece::Line { .. } => true,
                    Piece::Arc(arc) => on_branch(e, arc.circle(), branch),
                };
            }
        }
        passes_exact(&self.verts, piece, b, e)
    }

    /// The bound's height on critical line `line` (an end of a slab where it is defined): the
    /// limit of the function it is inside the slab. Exactly the y of a critical point when it
    /// passes through one; otherwise it differs from every other bound's height there (two
    /// bounds meeting on the line meet at a critical point), so comparisons of it settle
    /// without a zero test.
    pub(crate) fn height_at(&self, b: Bound, line: usize, x: &Num) -> Height {
        if let Some(g) = &self.real {
            return g.height_at(&self.verts, b, line, x);
        }
        if let Some(e) = self
            .events
            .get(line)
            .and_then(|ev| ev.iter().find(|(e, on)| self.passes(b, e, on)))
        {
            return Height::Event(Num::One(e.0.y()));
        }
        Height::Generic(self.height(b, x))
    }

    /// The bound's height at x in doubles (drawing only).
    fn height_f64(&self, b: Bound, x: f64) -> f64 {
        let f = crate::exact::rational::to_f64_approx;
        if let (Some(g), Bound::Piece(i, branch)) = (&self.real, b) {
            return g.height_f64(i, branch, x);
        }
        match b {
            Bound::Edge(k) => {
                let (p, q) = (&self.verts[k], &self.verts[(k + 1) % 3]);
                let (px, py, qx, qy) = (f(&p[0]), f(&p[1]), f(&q[0]), f(&q[1]));
                py + (x - px) * (qy - py) / (qx - px)
            }
            Bound::Piece(i, branch) => match self.pieces.get(i) {
                Some(Piece::Line { line, .. }) => {
                    (line.k.to_f64_approx() - f(&line.n[0]) * x) / f(&line.n[1])
                }
                Some(Piece::Arc(arc)) => {
                    let c = arc.circle();
                    let (cx, cy, r) = (f(&c.center[0]), f(&c.center[1]), c.radius.to_f64_approx());
                    cy + f64::from(branch) * (r * r - (x - cx) * (x - cx)).max(0.0).sqrt()
                }
                None => 0.0,
            },
        }
    }

    /// The bound's height at x = X as a `Real` (the limit of its function in the slab).
    fn height(&self, b: Bound, x: &Num) -> Real {
        let xr = x.real();
        if let (Some(g), Bound::Piece(i, branch)) = (&self.real, b) {
            return g.height(i, branch, &xr);
        }
        match b {
            Bound::Edge(k) => {
                let (p, q) = (&self.verts[k], &self.verts[(k + 1) % 3]);
                // Never vertical: a vertical edge bounds no slab from below or above.
                let slope = rat::div(&rat::sub(&q[1], &p[1]), &rat::sub(&q[0], &p[0]));
                Real::from_rational(p[1].clone()).add(
                    &xr.sub(&Real::from_rational(p[0].clone()))
                        .mul(&Real::from_rational(slope)),
                )
            }
            Bound::Piece(i, branch) => match self.pieces.get(i) {
                Some(Piece::Line { line, .. }) => {
                    let k = Real::from_sqrt_sum(&line.k);
                    // Invariant: a `Bound::Piece` comes only from `Piece::crossings`, which
                    // gives none for a vertical line, so n[1] != 0 and `div` cannot fail.
                    k.sub(&xr.mul(&Real::from_rational(line.n[0].clone())))
                        .div(&Real::from_rational(line.n[1].clone()))
                        .unwrap_or_else(|_| Real::zero())
                }
                Some(Piece::Arc(arc)) => {
                    let c = arc.circle();
                    let dx = xr.sub(&Real::from_rational(c.center[0].clone()));
                    let r = Real::from_sqrt_sum(&c.radius);
                    // Invariant: X lies in the branch's closed x-extent (a `Bound::Piece` arc
                    // crosses the slab, whose ends are critical values, the arc's extreme x
                    // among them), so the radicand is ≥ 0, decided exactly: `sqrt` cannot fail.
                    let root = r
                        .mul(&r)
                        .sub(&dx.mul(&dx))
                        .sqrt()
                        .unwrap_or_else(|_| Real::zero());
                    let cy = Real::from_rational(c.center[1].clone());
                    if branch > 0 {
                        cy.add(&root)
                    } else {
                        cy.sub(&root)
                    }
                }
                None => Real::zero(),
            },
        }
    }

    /// The open intervals in which slab `j`'s cells meet the vertical line at its left
    /// (`right == false`) or right end: (low, high, cell) from bottom to top. A cell pinched
    /// to a point there gets an empty interval (low = high).
    pub(crate) fn contacts_at_end(&self, j: usize, right: bool) -> Vec<(Height, Height, usize)> {
        let slab = &self.slabs[j];
        let (x, line) = if right {
            (&slab.xr, j + 1)
        } else {
            (&slab.xl, j)
        };
        let h: Vec<Height> = slab
            .bounds
            .iter()
            .map(|&b| self.height_at(b, line, x))
            .collect();
        (0..h.len().saturating_sub(1))
            .map(|i| (h[i].clone(), h[i + 1].clone(), slab.first + i))
            .collect()
    }
}

/// τ's edges on the vertical line x (strictly between τ's extreme x-values): the lower and
/// the upper one, each as (its y there, its index k, from vertex k to k + 1).
fn edges_at(verts: &[QPoint; 3], x: &Rational) -> Option<((Rational, usize), (Rational, usize))> {
    let mut edge_y: Vec<(Rational, usize)> = Vec::new();
    for k in 0..3 {
        let (a, b) = (&verts[k], &verts[(k + 1) % 3]);
        let (l, h) = if a[0] <= b[0] { (a, b) } else { (b, a) };
        if l[0] < *x && *x < h[0] {
            let slope = rat::div(&rat::sub(&h[1], &l[1]), &rat::sub(&h[0], &l[0]));
            edge_y.push((rat::add(&l[1], &rat::mul(&rat::sub(x, &l[0]), &slope)), k));
        }
    }
    Some((edge_y.iter().min().cloned()?, edge_y.iter().max().cloned()?))
}

/// The modes and coverage of one triangle's cells, each guard's state evaluated only where it
/// can change. A guard without a curve in τ keeps one state on int τ (`proofs/open-set.md`):
/// evaluated at the first sample only. Up a slab, a cell inherits every state but those of the
/// guards owning the pieces crossed from the cell below (the corollary of §2 there).
struct Modes<'a> {
    s: &'a Strategy,
    t: usize,
    tv: [u32; 3],
    varying: &'a [usize],
    fixed: Option<Vec<State>>,
}

impl<'a> Modes<'a> {
    fn new(s: &'a Strategy, curves: &'a Curves, t: usize, tv: [u32; 3]) -> Modes<'a> {
        Modes {
            s,
            t,
            tv,
            varying: curves.varying.get(t).map_or(&[][..], |v| v.as_slice()),
            fixed: None,
        }
    }

    /// Guard i's state at a sample strictly inside t (no locating scan).
    fn state(&self, i: usize, sample: &QPoint) -> Result<State, PartitionError> {
        self.s
            .state_in(i, sample, self.t)
            .ok_or(PartitionError::NoState {
                triangle: self.t,
                guard: i,
            })
    }

    /// The mode and coverage at the first cell of a slab.
    fn fresh(&mut self, sample: &QPoint) -> Result<(Vec<State>, bool), PartitionError> {
        let mode: Vec<State> = match &self.fixed {
            // A guard whose state on t is known without a point (static, t in D, the field
            // far from t) is not evaluated at all.
            None => (0..self.s.guards.len())
                .map(|i| match self.s.fixed_state(i, self.t) {
                    Some(state) => Ok(state),
                    None => self.state(i, sample),
                })
                .collect::<Result<_, _>>()?,
            Some(first) => (0..self.s.guards.len())
                .map(|i| {
                    if self.varying.binary_search(&i).is_ok() {
                        self.state(i, sample)
                    } else {
                        Ok(first[i])
                    }
                })
                .collect::<Result<_, _>>()?,
        };
        if self.fixed.is_none() {
            self.fixed = Some(mode.clone());
        }
        let covered = self.s.triangle_covered(self.tv, &mode);
        Ok((mode, covered))
    }

    /// The mode and coverage at the next cell up a slab from a cell of mode `below`, across
    /// pieces owned by the guards `crossed`.
    fn across(
        &self,
        below: &[State],
        crossed: &[usize],
        sample: &QPoint,
    ) -> Result<(Vec<State>, bool), PartitionError> {
        let mut mode = below.to_vec();
        for &i in crossed {
            if let Some(m) = mode.get_mut(i) {
                *m = self.state(i, sample)?;
            }
        }
        let covered = self.s.triangle_covered(self.tv, &mode);
        Ok((mode, covered))
    }
}

/// Crossings of a vertical line sorted by height, grouped where heights are equal: one bound
/// per height (the first piece's) and the owners of every piece crossing there.
fn group_crossings<Y>(
    ys: Vec<(Y, Bound)>,
    owners: &[Vec<usize>],
    eq: impl Fn(&Y, &Y) -> bool,
) -> Vec<(Y, Bound, Vec<usize>)> {
    let mut out: Vec<(Y, Bound, Vec<usize>)> = Vec::with_capacity(ys.len());
    for (y, b) in ys {
        let own: &[usize] = match b {
            Bound::Piece(i, _) => owners.get(i).map_or(&[][..], |o| o.as_slice()),
            Bound::Edge(_) => &[],
        };
        match out.last_mut() {
            Some((ly, _, lo)) if eq(ly, &y) => {
                lo.extend_from_slice(own);
                lo.sort_unstable();
                lo.dedup();
            }
            _ => out.push((y, b, own.to_vec())),
        }
    }
    out
}

/// The slab cells of triangle `t` under the law `s` (curves from [`Curves::of`]).
pub fn cells(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    t: usize,
) -> Result<Vec<Cell>, PartitionError> {
    triangle_cells(s, tri, curves, t).map(|mut tc| {
        tc.fill_outlines();
        tc.cells
    })
}

pub(crate) fn triangle_cells(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    t: usize,
) -> Result<TriangleCells, PartitionError> {
    let tv = tri.triangles()[t];
    let verts: [QPoint; 3] = tv.map(|v| s.points[v as usize].clone());
    let mut pieces: Vec<(Piece, usize)> = Vec::new();
    let mut real_pieces = Vec::new();
    let tags = curves.tags.get(t).map_or(&[][..], |v| v.as_slice());
    let marks = curves.marks.get(t).map_or(&[][..], |v| v.as_slice());
    let owner = curves.owner.get(t).map_or(&[][..], |v| v.as_slice());
    let co_owners = curves.co_owners.get(t).map_or(&[][..], |v| v.as_slice());
    for (((p, &tag), &m), &i) in curves
        .by_triangle
        .get(t)
        .into_iter()
        .flatten()
        .cloned()
        .zip(tags)
        .zip(marks)
        .zip(owner)
    {
        match p {
            SExtPiece::Exact(e) => {
                let p = Piece::from(e);
                // Guard l's field pieces carry the frontier of the atoms l cuts: a second
                // copy per such guard, merged with its owners by `distinct_pieces`.
                for &(_, g) in co_owners.iter().filter(|(l, _)| *l == i) {
                    pieces.push((p.clone(), g));
                }
                pieces.push((p, i));
            }
            SExtPiece::Real(r) => real_pieces.push((r, tag, m, i)),
        }
    }
    let (pieces, owners) = distinct_pieces(pieces, &verts);
    if !real_pieces.is_empty() {
        return real_cells::triangle_cells(s, curves, t, tv, verts, (pieces, owners), real_pieces);
    }
    // Critical points (their x-values are the critical values): τ's vertices, the pieces'
    // ends, arcs' extreme points, pairwise meets; each with the pieces it lies on by
    // construction (a piece's ends lie on its curve, `LevelPiece`), which `height_at` then
    // need not prove incident.
    let mut crit: Vec<Event> = verts
        .iter()
        .map(|v| (RootPoint::from_rational(v), Vec::new()))
        .collect();
    let boxes: Vec<[(f64, f64); 2]> = pieces.iter().map(Piece::bbox_f64).collect();
    let apart = |a: &(f64, f64), b: &(f64, f64)| a.1 < b.0 || b.1 < a.0;
    for (i, p) in pieces.iter().enumerate() {
        crit.extend(p.ends().into_iter().map(|e| (e, vec![i])));
        crit.extend(p.extremes().into_iter().map(|e| (e, vec![i])));
        for (j, q) in pieces.iter().enumerate().skip(i + 1) {
            // Disjoint certified boxes: no meet to look for.
            if apart(&boxes[i][0], &boxes[j][0]) || apart(&boxes[i][1], &boxes[j][1]) {
                continue;
            }
            crit.extend(
                meet_boxed(p, &boxes[i], q, &boxes[j])
                    .into_iter()
                    .map(|e| (e, vec![i, j])),
            );
        }
    }
    let (lo, hi) = verts
        .iter()
        .map(|v| &v[0])
        .fold((&verts[0][0], &verts[0][0]), |(l, h), x| {
            (l.min(x), h.max(x))
        });
    let (lo, hi) = (lo.clone(), hi.clone());
    let mut crit: Vec<(OneRoot, Event)> = crit
        .into_iter()
        .map(|p| (p.0.x(), p))
        .filter(|(x, _)| {
            x.cmp_rational(&lo) != Ordering::Less && x.cmp_rational(&hi) != Ordering::Greater
        })
        .collect();
    crit.sort_by(|a, b| a.0.cmp_exact(&b.0));
    // Group by x: the critical lines, each with the critical points on it.
    let mut lines: Vec<(OneRoot, Vec<Event>)> = Vec::new();
    for (x, p) in crit {
        match lines.last_mut() {
            Some((lx, ps)) if lx.cmp_exact(&x) == Ordering::Equal => ps.push(p),
            _ => lines.push((x, vec![p])),
        }
    }
    let xs: Vec<OneRoot> = lines.iter().map(|(x, _)| x.clone()).collect();
    // Each critical value bounds two gaps: enclosed once.
    let x_encs: Vec<(f64, f64)> = xs.iter().map(OneRoot::enclose_f64).collect();
    let mut out: Vec<Cell> = Vec::new();
    let mut slabs = Vec::new();
    let mut modes = Modes::new(s, curves, t, tv);
    for (iw, w) in xs.windows(2).enumerate() {
        let x = between_enclosed(&w[0], &w[1], x_encs[iw], x_encs[iw + 1])
            .ok_or(PartitionError::TooThin { triangle: t })?;
        let Some(((ylo, klo), (yhi, khi))) = edges_at(&verts, &x) else {
            continue;
        };
        let mut ys: Vec<(OneRoot, Bound)> = vec![
            (OneRoot::from_rational(ylo.clone()), Bound::Edge(klo)),
            (OneRoot::from_rational(yhi.clone()), Bound::Edge(khi)),
        ];
        let xe = crate::exact::rational::enclose_f64(&x);
        for (i, p) in pieces.iter().enumerate() {
            // x outside the piece's certified x-interval: no crossing.
            if apart(&xe, &boxes[i][0]) {
                continue;
            }
            ys.extend(
                p.crossings(&x)
                    .into_iter()
                    .filter(|(y, _)| {
                        y.cmp_rational(&ylo) == Ordering::Greater
                            && y.cmp_rational(&yhi) == Ordering::Less
                    })
                    .map(|(y, branch)| (y, Bound::Piece(i, branch))),
            );
        }
        ys.sort_by(|a, b| a.0.cmp_exact(&b.0));
        let ys = group_crossings(ys, &owners, |a, b| a.cmp_exact(b) == Ordering::Equal);
        slabs.push(Slab {
            xl: Num::One(w[0].clone()),
            xr: Num::One(w[1].clone()),
            bounds: ys.iter().map(|(_, b, _)| *b).collect(),
            first: out.len(),
        });
        let y_encs: Vec<(f64, f64)> = ys.iter().map(|(y, _, _)| y.enclose_f64()).collect();
        for (k, v) in ys.windows(2).enumerate() {
            let y = between_enclosed(&v[0].0, &v[1].0, y_encs[k], y_encs[k + 1])
                .ok_or(PartitionError::TooThin { triangle: t })?;
            let sample = [x.clone(), y];
            // Up the slab from the cell below, across the pieces at height v[0].
            let (mode, covered) = match (k, out.last()) {
                (1.., Some(below)) => modes.across(&below.mode, &v[0].2, &sample)?,
                _ => modes.fresh(&sample)?,
            };
            out.push(Cell {
                triangle: t,
                sample,
                mode,
                covered,
                outline: Vec::new(),
            });
        }
    }
    let tc = TriangleCells {
        verts,
        pieces,
        events: lines.into_iter().map(|(_, ps)| ps).collect(),
        real: None,
        slabs,
        cells: out,
    };
    Ok(tc)
}

impl TriangleCells {
    /// Every cell's outline in doubles (drawing only; a seventh of a Euclidean verdict's time,
    /// so only when asked for).
    pub(crate) fn fill_outlines(&mut self) {
        let tc = self;
        for j in 0..tc.slabs.len() {
            let slab = &tc.slabs[j];
            let (xl, xr) = (slab.xl.to_f64_approx(), slab.xr.to_f64_approx());
            let xs: Vec<f64> = (0..=8)
                .map(|k| xl + (xr - xl) * f64::from(k) / 8.0)
                .collect();
            for i in 0..slab.bounds.len().saturating_sub(1) {
                let (lo, hi) = (slab.bounds[i], slab.bounds[i + 1]);
                let mut outline: Vec<[f64; 2]> =
                    xs.iter().map(|&x| [x, tc.height_f64(lo, x)]).collect();
                outline.extend(xs.iter().rev().map(|&x| [x, tc.height_f64(hi, x)]));
                let c = slab.first + i;
                tc.cells[c].outline = outline;
            }
        }
    }
}

/// The exact verdict from the cells (`proofs/open-set.md`): the first uncovered cell over all
/// triangles (in triangle order, then slab order), `None` when every cell is covered, i.e. the
/// guards track. An unsupported triangle is an error, not a guess.
pub fn first_uncovered(s: &Strategy, tri: &Triangulation) -> Result<Option<Cell>, PartitionError> {
    let curves = Curves::of(s, tri);
    if !curves.complete {
        return Err(PartitionError::Incomplete);
    }
    for t in 0..tri.triangles().len() {
        let tc = triangle_cells(s, tri, &curves, t)?;
        if let Some(c) = tc.cells.into_iter().find(|c| !c.covered) {
            return Ok(Some(c));
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests;

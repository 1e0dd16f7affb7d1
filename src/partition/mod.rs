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
mod envelope;
mod real_cells;
mod regions;
pub mod walk;
use crate::geodesic::atom::{Curve, K1Line};
use crate::geodesic::atom_level::{EdgeMarks, RealLevelPiece};
use crate::geodesic::level::LevelPiece;
use crate::geom::arc::Arc;
use crate::geom::curve::{Circle, QPoint, RootPoint};
use crate::geom::Triangulation;
use crate::strategy::{SExtPiece, State, Strategy};
pub use regions::{partition, partition_with, partition_with_outlines, Partition, Region};
use std::cmp::Ordering;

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

/// A piece of a deciding curve inside τ.
#[derive(Clone, Debug)]
enum Piece {
    /// On the line n·p = k, from a to b.
    Line {
        line: K1Line,
        a: RootPoint,
        b: RootPoint,
    },
    Arc(Arc),
}

fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

impl From<LevelPiece> for Piece {
    fn from(p: LevelPiece) -> Piece {
        match p {
            LevelPiece::Segment(a, b, (n, k)) => Piece::Line {
                line: K1Line { n, k },
                a,
                b,
            },
            LevelPiece::Arc(arc) => Piece::Arc(arc),
        }
    }
}

impl Piece {
    /// The line or circle the piece lies on.
    fn curve(&self) -> Curve {
        match self {
            Piece::Line { line, .. } => Curve::Line(line.clone()),
            Piece::Arc(a) => Curve::Circle(a.circle().clone()),
        }
    }

    /// Is q (on the piece's curve) on the piece?
    fn holds(&self, q: &RootPoint) -> bool {
        match self {
            Piece::Line { line, a, b } => {
                // Between a and b along the direction d = (n_y, −n_x).
                let d = [line.n[1].clone(), -&line.n[0]];
                let s = |p: &RootPoint| p.linear(&zero(), &d[0], &d[1]);
                let (sa, sb, sq) = (s(a), s(b), s(q));
                let (lo, hi) = if sa.cmp_exact(&sb) == Ordering::Greater {
                    (sb, sa)
                } else {
                    (sa, sb)
                };
                lo.cmp_exact(&sq) != Ordering::Greater && sq.cmp_exact(&hi) != Ordering::Greater
            }
            Piece::Arc(arc) => arc.contains(q),
        }
    }

    /// [`Piece::holds`] for a point known to lie on the piece's line or circle (built on
    /// it: a meet of two curves, a vertical crossing, an extreme point): for an arc only the
    /// place along it is left to decide, and the zero test "on the circle" is skipped.
    fn holds_on_curve(&self, q: &RootPoint) -> bool {
        match self {
            Piece::Line { .. } => self.holds(q),
            Piece::Arc(arc) => arc.place_on_circle(q).is_some(),
        }
    }

    fn ends(&self) -> Vec<RootPoint> {
        match self {
            Piece::Line { a, b, .. } => vec![a.clone(), b.clone()],
            Piece::Arc(arc) if arc.is_full() => Vec::new(),
            Piece::Arc(arc) => vec![arc.start().clone(), arc.end().clone()],
        }
    }

    /// Where the piece crosses the vertical line x = xs, for xs strictly between critical
    /// values (so never at an end).
    fn crossings(&self, xs: &Rational) -> Vec<(OneRoot, i8)> {
        match self {
            Piece::Line { line, a, b } => {
                if line.n[1] == zero() {
                    return Vec::new(); // vertical: on a critical line, never crossed
                }
                let (ax, bx) = (a.x(), b.x());
                let inside = |lo: &OneRoot, hi: &OneRoot| {
                    lo.cmp_rational(xs) == Ordering::Less
                        && hi.cmp_rational(xs) == Ordering::Greater
                };
                if !(inside(&ax, &bx) || inside(&bx, &ax)) {
                    return Vec::new();
                }
                // Invariant: n[1] != 0 (a vertical line returned above), so the division
                // by n[1] cannot fail and the fallback is never taken.
                let y = (&line.k - &k1(&rat::mul(&line.n[0], xs)))
                    .div_rational(&line.n[1])
                    .unwrap_or_else(|_| SqrtSum::zero());
                vec![(OneRoot::from_sqrt_sum(y), 0)]
            }
            Piece::Arc(arc) => {
                let c = arc.circle();
                let dx = rat::sub(xs, &c.center[0]);
                let g = &c.radius * &c.radius - k1(&rat::mul(&dx, &dx));
                if g.sign() != Sign::Positive {
                    return Vec::new();
                }
                [1i8, -1]
                    .into_iter()
                    .filter_map(|s| {
                        let p = RootPoint {
                            ax: k1(xs),
                            ay: k1(&c.center[1]),
                            bx: SqrtSum::zero(),
                            by: SqrtSum::from_integer(s.into()),
                            gamma: g.clone(),
                        };
                        // Never at an end: the ends' x are critical, xs lies between.
                        arc.holds_off_ends(&p).then(|| (p.y(), s))
                    })
                    .collect()
            }
        }
    }

    /// Exactly the same piece: the same segment either way round, or the same arc.
    fn same_as(&self, o: &Piece) -> bool {
        match (self, o) {
            (Piece::Line { a, b, .. }, Piece::Line { a: c, b: d, .. }) => {
                (same_point(a, c) && same_point(b, d)) || (same_point(a, d) && same_point(b, c))
            }
            (Piece::Arc(x), Piece::Arc(y)) => {
                let (c, d) = (x.circle(), y.circle());
                c.center == d.center
                    && x.is_full() == y.is_full()
                    && OneRoot::from_sqrt_sum(c.radius.clone())
                        .cmp_exact(&OneRoot::from_sqrt_sum(d.radius.clone()))
                        == Ordering::Equal
                    && (x.is_full()
                        || (same_point(x.start(), y.start()) && same_point(x.end(), y.end())))
            }
            _ => false,
        }
    }

    /// Does the piece run along an edge of the triangle `verts`?
    fn along_edge(&self, verts: &[QPoint; 3]) -> bool {
        let Piece::Line { a, b, .. } = self else {
            return false;
        };
        (0..3).any(|k| {
            passes_exact(verts, None, Bound::Edge(k), a)
                && passes_exact(verts, None, Bound::Edge(k), b)
        })
    }

    /// A certified double box containing the piece (outward-rounded enclosures: a segment's
    /// ends, an arc's whole circle), `[x, y]` intervals; the whole plane where doubles fail.
    /// Two pieces with disjoint boxes do not meet, and a piece whose x-interval excludes x does
    /// not cross the vertical line there (`proofs/double-filters.md`).
    fn bbox_f64(&self) -> [(f64, f64); 2] {
        use crate::exact::oneroot::iv;
        let b = match self {
            Piece::Line { a, b, .. } => {
                let (ea, eb) = (a.enclosure_f64(), b.enclosure_f64());
                [
                    (ea.0 .0.min(eb.0 .0), ea.0 .1.max(eb.0 .1)),
                    (ea.1 .0.min(eb.1 .0), ea.1 .1.max(eb.1 .1)),
                ]
            }
            Piece::Arc(arc) => {
                let c = arc.circle();
                let r = c.radius.filter_f64();
                let m = r.0.abs().max(r.1.abs()); // |radius| <= m
                let r = (-m, m);
                let e = crate::exact::rational::enclose_f64;
                let (cx, cy) = (e(&c.center[0]), e(&c.center[1]));
                let (x, y) = (iv::add(cx, r), iv::add(cy, r));
                [x, y]
            }
        };
        if b.iter()
            .all(|(l, h)| l.is_finite() && h.is_finite() && l <= h)
        {
            b
        } else {
            [(f64::NEG_INFINITY, f64::INFINITY); 2]
        }
    }

    /// An arc's leftmost and rightmost points, where they lie on it (none for a segment).
    fn extremes(&self) -> Vec<RootPoint> {
        let Piece::Arc(arc) = self else {
            return Vec::new();
        };
        let c = arc.circle();
        [1i64, -1]
            .into_iter()
            .map(|s| {
                RootPoint::from_k1(
                    k1(&c.center[0]) + c.radius.mul_rational(&Rational::from_integer(s.into())),
                    k1(&c.center[1]),
                )
            })
            .filter(|e| arc.place_on_circle(e).is_some())
            .collect()
    }
}

/// p = q exactly (doubles screen out the distant pairs first; never a decision).
pub(crate) fn same_point(p: &RootPoint, q: &RootPoint) -> bool {
    let (px, py, qx, qy) = (p.x(), p.y(), q.x(), q.y());
    let close = |a: &OneRoot, b: &OneRoot| {
        let (a, b) = (a.enclose_f64(), b.enclose_f64());
        a.0 <= b.1 && b.0 <= a.1
    };
    close(&px, &qx)
        && close(&py, &qy)
        && px.cmp_exact(&qx) == Ordering::Equal
        && py.cmp_exact(&qy) == Ordering::Equal
}

/// The pieces that add a curve to τ: one copy of each (two guards' frontiers, or a
/// frontier and an atom's curve, may run together), none along τ's edges (they bound every
/// slab already). Fewer pieces, fewer meets, and no meet that repeats a known point.
fn distinct_pieces(
    pieces: Vec<(Piece, usize)>,
    verts: &[QPoint; 3],
) -> (Vec<Piece>, Vec<Vec<usize>>) {
    let mut out: Vec<Piece> = Vec::with_capacity(pieces.len());
    let mut owners: Vec<Vec<usize>> = Vec::with_capacity(pieces.len());
    for (p, i) in pieces {
        if p.along_edge(verts) {
            continue;
        }
        match out.iter().position(|q| q.same_as(&p)) {
            Some(k) => {
                if !owners[k].contains(&i) {
                    owners[k].push(i);
                    owners[k].sort_unstable();
                }
            }
            None => {
                out.push(p);
                owners.push(vec![i]);
            }
        }
    }
    (out, owners)
}

/// The meets of two pieces with certified boxes `bx`, `by` ([`Piece::bbox_f64`]). Two arcs
/// whose circles certainly cross have no meet on both pieces when each meeting point's
/// certified box misses one piece's box or is certainly off one arc
/// (`Arc::certainly_off_f64`): answered without the exact construction
/// (`proofs/double-filters.md`, "Circles that cannot meet").
fn meet_boxed(x: &Piece, bx: &[(f64, f64); 2], y: &Piece, by: &[(f64, f64); 2]) -> Vec<RootPoint> {
    if let (Piece::Arc(a), Piece::Arc(b)) = (x, y) {
        let overlaps = |p: &[(f64, f64); 2], q: &[(f64, f64); 2]| {
            (0..2).all(|k| p[k].0 <= q[k].1 && q[k].0 <= p[k].1)
        };
        if let Some(pts) = crate::geom::curve::circle_meets_f64(a.circle(), b.circle()) {
            let on_both = |p: &[(f64, f64); 2]| {
                overlaps(p, bx)
                    && overlaps(p, by)
                    && !a.certainly_off_f64(*p)
                    && !b.certainly_off_f64(*p)
            };
            if !pts.iter().any(on_both) {
                return Vec::new();
            }
        }
    }
    meet(x, y)
}

fn meet(x: &Piece, y: &Piece) -> Vec<RootPoint> {
    crate::geodesic::atom::meet(&x.curve(), &y.curve())
        .into_iter()
        .filter(|p| x.holds_on_curve(p) && y.holds_on_curve(p))
        .collect()
}

/// Halvings spent looking for a rational between two values doubles do not separate: down
/// to 2^-512 of their enclosure, then `TooThin`.
const MAX_HALVINGS: usize = 512;

/// A rational strictly between lo < hi, well inside: the simplest rational (smallest
/// denominator) in the middle third of the gap between their certified enclosures, checked
/// exactly. Simple samples keep every later computation on small numbers.
fn between_nums(lo: &Num, hi: &Num) -> Option<Rational> {
    between_enclosed(lo, hi, lo.enclose_f64(), hi.enclose_f64())
}

/// A value a rational is placed against exactly, with a tight certified enclosure: what
/// [`between_enclosed`] needs of `Num`s and of `OneRoot`s.
trait Placed {
    fn cmp_rational(&self, q: &Rational) -> Ordering;
    fn enclose_f64(&self) -> (f64, f64);
}

impl Placed for Num {
    fn cmp_rational(&self, q: &Rational) -> Ordering {
        Num::cmp_rational(self, q)
    }
    fn enclose_f64(&self) -> (f64, f64) {
        Num::enclose_f64(self)
    }
}

impl Placed for OneRoot {
    fn cmp_rational(&self, q: &Rational) -> Ordering {
        OneRoot::cmp_rational(self, q)
    }
    fn enclose_f64(&self) -> (f64, f64) {
        OneRoot::enclose_f64(self)
    }
}

/// [`between_nums`] given the tight enclosures (`enclose_f64`) of lo and hi, for callers
/// that reuse each enclosure in two gaps (a sorted run of values).
fn between_enclosed<T: Placed>(
    lo: &T,
    hi: &T,
    lo_enc: (f64, f64),
    hi_enc: (f64, f64),
) -> Option<Rational> {
    let (a, b) = (lo_enc.1, hi_enc.0);
    if a.partial_cmp(&b) != Some(Ordering::Less) {
        return between_by_halving(lo, hi);
    }
    let (l, h) = (
        crate::exact::rational::from_f64_exact(a + (b - a) / 3.0)?,
        crate::exact::rational::from_f64_exact(b - (b - a) / 3.0)?,
    );
    let m = match simplest_between(&l, &h) {
        Some(m) => m,
        // l >= h: the thirds rounded together; the double midpoint, checked below.
        None => crate::exact::rational::from_f64_exact(a + (b - a) / 2.0)?,
    };
    (lo.cmp_rational(&m) == Ordering::Less && hi.cmp_rational(&m) == Ordering::Greater).then_some(m)
}

/// A rational strictly between lo < hi when their double enclosures overlap (a cell thinner
/// than doubles resolve, as just above a threshold ratio): halve a rational interval holding
/// both, deciding each midpoint's side exactly, until one falls between them.
fn between_by_halving<T: Placed>(lo: &T, hi: &T) -> Option<Rational> {
    let mut a = crate::exact::rational::from_f64_exact(lo.enclose_f64().0)?;
    let mut b = crate::exact::rational::from_f64_exact(hi.enclose_f64().1)?;
    for _ in 0..MAX_HALVINGS {
        let m = rat::mul(&rat::add(&a, &b), &Rational::new_raw(1.into(), 2.into()));
        match (lo.cmp_rational(&m), hi.cmp_rational(&m)) {
            (Ordering::Less, Ordering::Greater) => return Some(m),
            (Ordering::Less, _) => b = m, // lo < hi <= m
            _ => a = m,                   // m <= lo < hi
        }
    }
    None
}

/// The rational with the smallest denominator strictly inside (l, h) (continued fractions:
/// the Stern–Brocot descent), `None` when the interval is empty (l >= h). Exact, with no term
/// cap: the descent ends (below), so the result is never an unchecked truncation.
pub(crate) fn simplest_between(l: &Rational, h: &Rational) -> Option<Rational> {
    use num_traits::{One, Zero};
    if l >= h {
        return None;
    }
    let zero = Rational::zero();
    if *l < zero && zero < *h {
        return Some(zero);
    }
    if *h <= zero {
        return simplest_between(&-h, &-l).map(|m| -m);
    }
    // 0 <= l < h. Collect the continued-fraction terms, then fold them back, on integer
    // pairs: l = a/b, h = c/d (or ∞), no gcd until the end. Each step maps (l, h) to
    // (1/(h − fl), 1/(l − fl)): the new pairs are (d, c − fl·d) and (b, a − fl·b), a step of
    // Euclid's algorithm on each end, with c − fl·d <= d (h <= fl + 1) and a − fl·b < b, so
    // the sum of the denominators b + d strictly decreases and the loop ends (no cap needed);
    // the new b = c − fl·d > 0 because h > l >= fl, and a − fl·b = 0 makes h = ∞ (then the
    // next step ends).
    use num_bigint::BigInt;
    use num_integer::Integer;
    let (mut a, mut b) = (l.numer().clone(), l.denom().clone());
    let mut h: Option<(BigInt, BigInt)> = Some((h.numer().clone(), h.denom().clone()));
    let mut terms: Vec<BigInt> = Vec::new();
    let last = loop {
        let fl = a.div_floor(&b);
        let next = &fl + BigInt::one();
        match h {
            // (l, ∞): the integer after l.
            None => break next,
            Some((ref c, ref d)) if &next * d < *c => break next,
            Some((c, d)) => {
                // No integer strictly inside: (l, h) ⊂ [fl, fl + 1]. Then
                // (l, h) ↦ (1/(h − fl), 1/(l − fl)), the upper end ∞ when l = fl.
                let rest = &a - &fl * &b;
                h = if rest.is_zero() {
                    None
                } else {
                    Some((b, rest))
                };
                a = d.clone();
                b = c - &fl * &d;
                terms.push(fl);
            }
        }
    };
    // t_0 + 1/(t_1 + 1/(… + 1/last)) by the convergent recurrence.
    let (mut p, mut q) = (last, BigInt::one());
    for t in terms.into_iter().rev() {
        let np = &t * &p + &q;
        q = p;
        p = np;
    }
    // q >= 1: it starts at 1 and then takes p's previous value, at least `last` >= 1.
    Some(Rational::new(p, q))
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

/// The tag of pieces that belong to no single atom's level set.
pub(crate) const FIELD: usize = usize::MAX;

/// Every guard's s_ext pieces, by triangle (built once for all triangles).
pub struct Curves {
    by_triangle: Vec<Vec<SExtPiece>>,
    /// Per triangle, parallel to `by_triangle`: which level set a piece belongs to, one id per
    /// (guard, atom) (`proofs/regions.md` §2: pieces of one atom's level set meet only at
    /// shared ends); [`FIELD`] for the pieces of a field of whole triangles (supersets, which
    /// may cross each other).
    tags: Vec<Vec<usize>>,
    /// Per triangle, parallel to `by_triangle`: the edges each end of a `Real` piece is known
    /// to lie on (`EdgeMarks`; zero for exact pieces, whose incidences are decided exactly).
    marks: Vec<Vec<EdgeMarks>>,
    /// Every atom's level set could be walked (else some curves are missing).
    pub(crate) complete: bool,
    /// Per triangle, the guards with a piece there (sorted): only their states can change
    /// inside it.
    varying: Vec<Vec<usize>>,
    /// Per triangle, parallel to `by_triangle`: the guard whose curve it is. Guard i's state
    /// changes only across guard i's curves (`proofs/open-set.md` §2, corollary), so a cell inherits
    /// every other guard's state from its neighbour in the slab.
    owner: Vec<Vec<usize>>,
    /// Per triangle, pairs (l, i): type-2 guard i has atoms there cut by co-coverer l's
    /// sublevel constraint, so i's frontier ∂B_t runs on l's field pieces, and those pieces
    /// are i's curves too (`proofs/open-set.md` §2a).
    co_owners: Vec<Vec<(usize, usize)>>,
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
    fn of(s: &Strategy, g: &crate::strategy::GuardLaw) -> Option<AtomPrune> {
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
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(n.into(), d.into())
    }

    /// `Piece::bbox_f64` holds its piece, checked exactly: a segment's ends (points
    /// `a + b√γ` at magnitudes 2^-500 … 2^500, the box's ends being exact rationals) and an
    /// arc's whole circle (centre ± a rational or irrational radius). Its two uses (disjoint
    /// boxes: no meet; an x-interval without x: no crossing there) follow from containment.
    #[test]
    fn piece_boxes_contain_their_pieces() {
        use crate::exact::rational::from_f64_exact;
        let mut rng = crate::gen::Rng(0xb0c5);
        let inside = |v: &OneRoot, (lo, hi): (f64, f64)| {
            (lo == f64::NEG_INFINITY
                || v.cmp_rational(&from_f64_exact(lo).unwrap()) != Ordering::Less)
                && (hi == f64::INFINITY
                    || v.cmp_rational(&from_f64_exact(hi).unwrap()) != Ordering::Greater)
        };
        let mut decided = 0;
        for round in 0..400 {
            let e = [-500i64, -60, 0, 60, 500][round % 5];
            let scale = if e >= 0 {
                Rational::from_integer(num_bigint::BigInt::from(1) << e as usize)
            } else {
                Rational::new(1.into(), num_bigint::BigInt::from(1) << (-e) as usize)
            };
            let r = |rng: &mut crate::gen::Rng| q(rng.range(-999, 999), rng.range(1, 7)) * &scale;
            let root = |rng: &mut crate::gen::Rng| {
                let gamma = k1(&q(rng.range(2, 30), 1));
                RootPoint {
                    ax: k1(&r(rng)),
                    ay: k1(&r(rng)),
                    bx: k1(&r(rng)),
                    by: k1(&r(rng)),
                    gamma,
                }
            };
            let (a, b) = (root(&mut rng), root(&mut rng));
            let line = Piece::Line {
                line: K1Line {
                    n: [q(1, 1), q(0, 1)],
                    k: SqrtSum::zero(),
                },
                a: a.clone(),
                b: b.clone(),
            };
            let bx = line.bbox_f64();
            for p in [&a, &b] {
                assert!(
                    inside(&p.x(), bx[0]) && inside(&p.y(), bx[1]),
                    "segment box {bx:?}"
                );
            }
            let centre = [r(&mut rng), r(&mut rng)];
            let radius = if round % 2 == 0 {
                k1(&num_traits::Signed::abs(&r(&mut rng)))
            } else {
                SqrtSum::sqrt(&(q(rng.range(1, 50), rng.range(1, 9)) * &scale * &scale)).unwrap()
            };
            let Some(circle) = Circle::new(centre.clone(), radius.clone()) else {
                continue;
            };
            let arc = Piece::Arc(Arc::full_circle(circle));
            let bx = arc.bbox_f64();
            if bx[0].0.is_finite() {
                decided += 1;
            }
            for (k, c) in centre.iter().enumerate() {
                for s in [1i64, -1] {
                    let extreme = k1(c) + radius.mul_rational(&Rational::from_integer(s.into()));
                    assert!(
                        inside(&OneRoot::from_sqrt_sum(extreme), bx[k]),
                        "circle box {bx:?} misses the circle's extreme"
                    );
                }
            }
        }
        assert!(decided > 100, "the boxes were finite on most inputs");
    }

    /// The pieces a critical point records as built from (its ends, extreme points and
    /// meets) are ones the exact incidence test puts it on, on both branches alike, so
    /// `height_at`'s shortcut picks the same bounds as the test. Over generated polygons,
    /// both metrics, r = 2 and 1/2; it must see many recorded incidences.
    #[test]
    fn recorded_incidences_agree_with_the_exact_test() {
        use crate::geodesic::Metric;
        use crate::geom::triangulate::{triangulate, Triangulator};
        use crate::geom::Polygon;
        use crate::limits::Limits;
        use crate::strategy::Type2;
        let mut rng = crate::gen::Rng(0x1ec0);
        let mut recorded = 0;
        for round in 0..8 {
            let v = match round % 2 {
                0 => crate::gen::star(14 + 3 * round, 50, &mut rng),
                _ => crate::gen::space_partition(20 + 4 * round, 40, &mut rng),
            };
            let poly = Polygon::new(&crate::gen::int_nums(&v), &Limits::default()).unwrap();
            let tri = triangulate(&poly, Triangulator::Auto).unwrap();
            let d = crate::deploy::minimum(&poly, &tri).unwrap();
            let c = crate::classify::classify(&poly, &tri, &d).unwrap();
            let metric = [Metric::Geodesic, Metric::Euclidean][round / 2 % 2];
            let r = if round < 4 { q(2, 1) } else { q(1, 2) };
            let Ok(s) = Strategy::new(&poly, &tri, &c, &r, metric, Type2::Exact) else {
                continue;
            };
            let curves = Curves::of(&s, &tri);
            for t in 0..tri.triangles().len() {
                let tc = triangle_cells(&s, &tri, &curves, t).unwrap();
                for line in &tc.events {
                    for (e, on) in line {
                        for &i in on {
                            recorded += 1;
                            let piece = tc.pieces.get(i);
                            assert!(piece.is_some(), "round {round}: piece {i} recorded");
                            for branch in [1i8, -1] {
                                let b = Bound::Piece(i, branch);
                                assert_eq!(
                                    tc.passes(b, e, on),
                                    passes_exact(&tc.verts, piece, b, e),
                                    "round {round}, triangle {t}, piece {i}, branch {branch}"
                                );
                            }
                        }
                    }
                }
            }
        }
        assert!(recorded > 200, "only {recorded} recorded incidences");
    }

    /// Against brute force: the smallest denominator with a numerator strictly inside.
    #[test]
    fn simplest_between_has_the_smallest_denominator() {
        let cases = [
            (q(1, 3), q(1, 2)),
            (q(-7, 5), q(-4, 3)),
            (q(0, 1), q(1, 1000)),
            (q(2, 1), q(3, 1)),
            (q(-1, 2), q(1, 3)),
            (q(355, 113), q(22, 7)),
            (q(3, 1), q(10, 3)),
            (q(-5, 1), q(-4, 1)),
        ];
        for (l, h) in cases {
            let m = simplest_between(&l, &h).unwrap();
            assert!(l < m && m < h, "{l} {h} -> {m}");
            let best = (1i64..2000)
                .find(|&d| {
                    let dd = Rational::from_integer(d.into());
                    let n = (&l * &dd).floor() + Rational::from_integer(1.into());
                    n < &h * &dd
                })
                .unwrap();
            assert_eq!(
                *m.denom(),
                num_bigint::BigInt::from(best),
                "({l}, {h}) -> {m}"
            );
            assert_eq!(simplest_between(&h, &l), None, "an empty interval");
            assert_eq!(simplest_between(&l, &l), None, "an empty interval");
        }
    }
}

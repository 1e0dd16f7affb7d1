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
//! Not built here yet: triangles where a type-2 atom's boundary or its level set (`Real` data)
//! runs ([`PartitionError::Unsupported`]); regions, adjacency and the automaton.

use crate::exact::{OneRoot, Rational, Sign, SqrtSum};
use crate::geodesic::atom::{Curve, K1Line};
use crate::geodesic::level::LevelPiece;
use crate::geom::arc::Arc;
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::Triangulation;
use crate::strategy::{SExtPiece, State, Strategy};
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
}

#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PartitionError {
    #[error("triangle {triangle}: a type-2 atom's curves run through it, which this version does not partition")]
    Unsupported { triangle: usize },
    #[error("triangle {triangle}: two critical values closer than doubles separate")]
    TooThin { triangle: usize },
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

impl Piece {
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

    fn ends(&self) -> Vec<RootPoint> {
        match self {
            Piece::Line { a, b, .. } => vec![a.clone(), b.clone()],
            Piece::Arc(arc) if arc.is_full() => Vec::new(),
            Piece::Arc(arc) => vec![arc.start().clone(), arc.end().clone()],
        }
    }

    /// Where the piece crosses the vertical line x = xs, for xs strictly between critical
    /// values (so never at an end).
    fn crossings(&self, xs: &Rational) -> Vec<OneRoot> {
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
                let y = (&line.k - &k1(&(&line.n[0] * xs)))
                    .div_rational(&line.n[1])
                    .unwrap_or_else(|_| SqrtSum::zero());
                vec![OneRoot::from_sqrt_sum(y)]
            }
            Piece::Arc(arc) => {
                let c = arc.circle();
                let dx = xs - &c.center[0];
                let g = &c.radius * &c.radius - k1(&(&dx * &dx));
                if g.sign() != Sign::Positive {
                    return Vec::new();
                }
                [1i64, -1]
                    .into_iter()
                    .filter_map(|s| {
                        let p = RootPoint {
                            ax: k1(xs),
                            ay: k1(&c.center[1]),
                            bx: SqrtSum::zero(),
                            by: SqrtSum::from_integer(s),
                            gamma: g.clone(),
                        };
                        // Never at an end: the ends' x are critical, xs lies between.
                        arc.contains(&p).then(|| p.y())
                    })
                    .collect()
            }
        }
    }
}

fn meet(x: &Piece, y: &Piece) -> Vec<RootPoint> {
    let curve = |p: &Piece| match p {
        Piece::Line { line, .. } => Curve::Line(line.clone()),
        Piece::Arc(a) => Curve::Circle(a.circle().clone()),
    };
    crate::geodesic::atom::meet(&curve(x), &curve(y))
        .into_iter()
        .filter(|p| x.holds(p) && y.holds(p))
        .collect()
}

/// Sort and deduplicate exactly.
fn sorted(mut v: Vec<OneRoot>) -> Vec<OneRoot> {
    v.sort_by(|a, b| a.cmp_exact(b));
    v.dedup_by(|a, b| a.cmp_exact(b) == Ordering::Equal);
    v
}

/// A rational strictly between lo < hi (from their certified enclosures), checked exactly.
fn between(lo: &OneRoot, hi: &OneRoot) -> Option<Rational> {
    let (a, b) = (lo.enclose_f64().1, hi.enclose_f64().0);
    if a.partial_cmp(&b) != Some(Ordering::Less) {
        return None;
    }
    let m = Rational::from_float(a + (b - a) / 2.0)?;
    (lo.cmp_rational(&m) == Ordering::Less && hi.cmp_rational(&m) == Ordering::Greater).then_some(m)
}

/// Every guard's s_ext pieces, by triangle (built once for all triangles).
pub struct Curves {
    by_triangle: Vec<Vec<SExtPiece>>,
    /// Per triangle, the guards with a piece there (sorted): only their states can change
    /// inside it.
    varying: Vec<Vec<usize>>,
    atom_triangles: Vec<bool>,
}

impl Curves {
    pub fn of(s: &Strategy, tri: &Triangulation) -> Curves {
        let nt = tri.triangles().len();
        let mut c = Curves {
            by_triangle: vec![Vec::new(); nt],
            varying: vec![Vec::new(); nt],
            atom_triangles: vec![false; nt],
        };
        for (i, g) in s.guards.iter().enumerate() {
            for a in &g.atoms {
                if let Some(x) = c.atom_triangles.get_mut(a.atom.triangle) {
                    *x = true;
                }
            }
            for (t, p) in g.s_ext(tri).pieces {
                if let Some(list) = c.by_triangle.get_mut(t) {
                    list.push(p);
                    if c.varying[t].last() != Some(&i) {
                        c.varying[t].push(i);
                    }
                }
            }
        }
        c
    }
}

/// The slab cells of triangle `t` under the law `s` (curves from [`Curves::of`]).
pub fn cells(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    t: usize,
) -> Result<Vec<Cell>, PartitionError> {
    let tv = tri.triangles()[t];
    let verts: Vec<QPoint> = tv.iter().map(|&v| s.points[v as usize].clone()).collect();
    let mut pieces: Vec<Piece> = Vec::new();
    if curves.atom_triangles.get(t).copied().unwrap_or(false) {
        return Err(PartitionError::Unsupported { triangle: t });
    }
    {
        for p in curves.by_triangle.get(t).into_iter().flatten().cloned() {
            match p {
                SExtPiece::Exact(LevelPiece::Segment(a, b, (n, k))) => pieces.push(Piece::Line {
                    line: K1Line { n, k },
                    a,
                    b,
                }),
                SExtPiece::Exact(LevelPiece::Arc(arc)) => pieces.push(Piece::Arc(arc)),
                SExtPiece::Real(_) => return Err(PartitionError::Unsupported { triangle: t }),
            }
        }
    }
    // Critical x-values.
    let mut xs: Vec<OneRoot> = verts
        .iter()
        .map(|v| OneRoot::from_rational(v[0].clone()))
        .collect();
    for (i, p) in pieces.iter().enumerate() {
        xs.extend(p.ends().iter().map(RootPoint::x));
        if let Piece::Arc(arc) = p {
            let c = arc.circle();
            for s in [1i64, -1] {
                let e = RootPoint::from_k1(
                    k1(&c.center[0]) + c.radius.mul_rational(&Rational::from_integer(s.into())),
                    k1(&c.center[1]),
                );
                if arc.contains(&e) {
                    xs.push(e.x());
                }
            }
        }
        for q in &pieces[i + 1..] {
            xs.extend(meet(p, q).iter().map(RootPoint::x));
        }
    }
    let (lo, hi) = verts
        .iter()
        .map(|v| &v[0])
        .fold((&verts[0][0], &verts[0][0]), |(l, h), x| {
            (l.min(x), h.max(x))
        });
    let (lo, hi) = (lo.clone(), hi.clone());
    let xs: Vec<OneRoot> = sorted(xs)
        .into_iter()
        .filter(|x| {
            x.cmp_rational(&lo) != Ordering::Less && x.cmp_rational(&hi) != Ordering::Greater
        })
        .collect();
    let mut out = Vec::new();
    let mut fixed: Option<Vec<State>> = None;
    for w in xs.windows(2) {
        let x = between(&w[0], &w[1]).ok_or(PartitionError::TooThin { triangle: t })?;
        // τ's edges on x: the lower and upper bounds.
        let mut edge_y: Vec<Rational> = Vec::new();
        for k in 0..3 {
            let (a, b) = (&verts[k], &verts[(k + 1) % 3]);
            let (l, h) = if a[0] <= b[0] { (a, b) } else { (b, a) };
            if l[0] < x && x < h[0] {
                edge_y.push(&l[1] + (&x - &l[0]) * (&h[1] - &l[1]) / (&h[0] - &l[0]));
            }
        }
        let (Some(ylo), Some(yhi)) = (edge_y.iter().min().cloned(), edge_y.iter().max().cloned())
        else {
            continue;
        };
        let mut ys: Vec<OneRoot> = vec![
            OneRoot::from_rational(ylo.clone()),
            OneRoot::from_rational(yhi.clone()),
        ];
        for p in &pieces {
            ys.extend(p.crossings(&x).into_iter().filter(|y| {
                y.cmp_rational(&ylo) == Ordering::Greater && y.cmp_rational(&yhi) == Ordering::Less
            }));
        }
        for v in sorted(ys).windows(2) {
            let y = between(&v[0], &v[1]).ok_or(PartitionError::TooThin { triangle: t })?;
            let sample = [x.clone(), y];
            // A guard without a curve in τ keeps one state on int τ (`proofs/open-set.md`):
            // evaluated at the first sample only.
            let varying = curves.varying.get(t).map_or(&[][..], |v| v.as_slice());
            let state = |i: usize| s.placement(i, &sample).map_or(State::Moving, |pl| pl.state);
            let mode: Vec<State> = match &fixed {
                None => (0..s.guards.len()).map(state).collect(),
                Some(first) => (0..s.guards.len())
                    .map(|i| {
                        if varying.binary_search(&i).is_ok() {
                            state(i)
                        } else {
                            first[i]
                        }
                    })
                    .collect(),
            };
            if fixed.is_none() {
                fixed = Some(mode.clone());
            }
            let covered = s.triangle_covered(tv, &mode);
            out.push(Cell {
                triangle: t,
                sample,
                mode,
                covered,
            });
        }
    }
    Ok(out)
}

/// The exact verdict from the cells (`proofs/open-set.md`): the first uncovered cell over all
/// triangles (in triangle order, then slab order), `None` when every cell is covered, i.e. the
/// guards track. An unsupported triangle is an error, not a guess.
pub fn first_uncovered(s: &Strategy, tri: &Triangulation) -> Result<Option<Cell>, PartitionError> {
    let curves = Curves::of(s, tri);
    for t in 0..tri.triangles().len() {
        if let Some(c) = cells(s, tri, &curves, t)?.into_iter().find(|c| !c.covered) {
            return Ok(Some(c));
        }
    }
    Ok(None)
}

//! The law along a segment of P: the segment cut where it crosses a triangle edge or a deciding
//! curve, with the mode and coverage on each open piece (evaluated at a rational point inside
//! it). Between consecutive cuts no curve is crossed, so the mode is constant on each piece
//! (`proofs/open-set.md`); this is how a counterexample's path gets its modes and its p*.

use super::{between_nums, Curves, Num, PartitionError, Piece};
use crate::exact::predicates::orient2d_rational;
use crate::exact::{OneRoot, Rational, Real, Sign, SqrtSum};
use crate::geodesic::level::LevelPiece;
use crate::geom::curve::QPoint;
use crate::geom::intersect::lines::{Curve, K1Line};
use crate::geom::Triangulation;
use crate::law::strategy::{SExtPiece, State, Strategy};
use std::cmp::Ordering;

/// An open piece of a segment a → b, between parameters `lo < hi` (of a + u(b − a)).
#[derive(Clone, Debug)]
pub struct Stretch {
    pub lo: Real,
    pub hi: Real,
    /// The triangle whose interior holds the piece; `None` when it runs along an edge.
    pub triangle: Option<usize>,
    /// A rational parameter strictly inside, and its point.
    pub u: Rational,
    pub point: QPoint,
    pub mode: Vec<State>,
    /// Inside a triangle: is that triangle covered (the point's only one)? Along an edge:
    /// whether any triangle at the point is covered.
    pub covered: bool,
}

fn cross(o: &QPoint, p: &QPoint, q: &QPoint) -> Rational {
    (&p[0] - &o[0]) * (&q[1] - &o[1]) - (&p[1] - &o[1]) * (&q[0] - &o[0])
}

/// The parameter interval [lo, hi] of a + u·d (u in [0, 1]) inside the closed CCW triangle
/// `v`, if it has positive length: half-plane by half-plane (Cyrus–Beck), exactly.
fn clip(v: &[QPoint; 3], a: &QPoint, d: &QPoint) -> Option<(Rational, Rational)> {
    let (mut lo, mut hi) = (
        Rational::from_integer(0.into()),
        Rational::from_integer(1.into()),
    );
    let zero = Rational::from_integer(0.into());
    for k in 0..3 {
        let (p, q) = (&v[k], &v[(k + 1) % 3]);
        // f(u) = cross(p, q, a + u d) = f0 + u g ≥ 0.
        let f0 = cross(p, q, a);
        let g = (&q[0] - &p[0]) * &d[1] - (&q[1] - &p[1]) * &d[0];
        match g.cmp(&zero) {
            Ordering::Equal => {
                if f0 < zero {
                    return None;
                }
            }
            Ordering::Greater => lo = lo.max(-&f0 / &g),
            Ordering::Less => hi = hi.min(-&f0 / &g),
        }
    }
    (lo < hi).then_some((lo, hi))
}

/// Every guard's state at p, a point of P on the boundary of triangle t (on the path inside
/// P, so the law is defined there); an undetermined state is [`PartitionError::NoState`],
/// never read as "moving".
fn mode_at(s: &Strategy, p: &QPoint, t: usize) -> Result<Vec<State>, PartitionError> {
    (0..s.guards.len())
        .map(|i| {
            s.placement(i, p)
                .map(|pl| pl.state)
                .ok_or(PartitionError::NoState {
                    triangle: t,
                    guard: i,
                })
        })
        .collect()
}

/// [`mode_at`] for p strictly inside triangle t: the law in t only (no scans).
fn mode_in(s: &Strategy, p: &QPoint, t: usize) -> Result<Vec<State>, PartitionError> {
    (0..s.guards.len())
        .map(|i| {
            s.state_in(i, p, t).ok_or(PartitionError::NoState {
                triangle: t,
                guard: i,
            })
        })
        .collect()
}

/// The segment a → b (inside P) cut into stretches, in order along it.
pub fn along(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    a: &QPoint,
    b: &QPoint,
) -> Result<Vec<Stretch>, PartitionError> {
    let d: QPoint = [&b[0] - &a[0], &b[1] - &a[1]];
    let zero = Rational::from_integer(0.into());
    if d[0] == zero && d[1] == zero {
        return Ok(Vec::new());
    }
    let at = |u: &Rational| -> QPoint { [&a[0] + &d[0] * u, &a[1] + &d[1] * u] };
    let d2 = &d[0] * &d[0] + &d[1] * &d[1];
    let seg = Curve::Line(K1Line {
        n: [-d[1].clone(), d[0].clone()],
        k: SqrtSum::from_rational(&d[0] * &a[1] - &d[1] * &a[0]),
    });
    // One interval per triangle the segment runs through (or along an edge of).
    let mut spans: Vec<(Rational, Rational, usize)> = Vec::new();
    // A triangle whose certified double box misses the segment's cannot meet it: skipped
    // before the exact clip (every triangle is tried; the clip's rationals dominated).
    let e = crate::exact::rational::enclose_f64;
    let boxed = |p: &QPoint| (e(&p[0]), e(&p[1]));
    let (ea, eb) = (boxed(a), boxed(b));
    let seg_box = [
        (ea.0 .0.min(eb.0 .0), ea.0 .1.max(eb.0 .1)),
        (ea.1 .0.min(eb.1 .0), ea.1 .1.max(eb.1 .1)),
    ];
    let vertex_box: Vec<((f64, f64), (f64, f64))> = s.points.iter().map(boxed).collect();
    for (t, tv) in tri.triangles().iter().enumerate() {
        let disjoint = (0..2).any(|k| {
            let axis = |i: &u32| {
                let b = vertex_box[*i as usize];
                if k == 0 {
                    b.0
                } else {
                    b.1
                }
            };
            let lo = tv.iter().map(|i| axis(i).0).fold(f64::INFINITY, f64::min);
            let hi = tv
                .iter()
                .map(|i| axis(i).1)
                .fold(f64::NEG_INFINITY, f64::max);
            hi < seg_box[k].0 || lo > seg_box[k].1
        });
        if disjoint {
            continue;
        }
        let v = tv.map(|i| s.points[i as usize].clone());
        if let Some((lo, hi)) = clip(&v, a, &d) {
            spans.push((lo, hi, t));
        }
    }
    spans.sort_by(|x, y| x.0.cmp(&y.0).then(x.1.cmp(&y.1)));
    // The cuts strictly inside (lo, hi) by triangle t's curves (and its atoms' frontiers):
    // the segment's meets with them, and the ends of a line piece the segment runs along.
    let cuts_by = |t: usize, lo: &Rational, hi: &Rational| -> Vec<Num> {
        let mut cuts = Vec::new();
        let mut exact: Vec<Piece> = Vec::new();
        let mut real = Vec::new();
        for p in curves.by_triangle.get(t).into_iter().flatten() {
            match p {
                SExtPiece::Exact(e) => exact.push(Piece::from(e.clone())),
                SExtPiece::Real(r) => real.push(r.clone()),
            }
        }
        if !real.is_empty() {
            cuts.extend(
                super::real_cells::segment_cuts(&exact, &real, a, b, lo, hi)
                    .into_iter()
                    .map(Num::Re),
            );
        }
        let param = |x: &crate::geom::curve::RootPoint| -> Option<OneRoot> {
            // u = (x − a)·d / |d|².
            // Invariant: |d|² > 0 (`along` returned early for a = b), so this division cannot
            // fail; the `?` is never taken.
            let u = x
                .linear(&-(&a[0] * &d[0] + &a[1] * &d[1]), &d[0], &d[1])
                .div_rational(&d2)
                .ok()?;
            (u.cmp_rational(lo) == Ordering::Greater && u.cmp_rational(hi) == Ordering::Less)
                .then_some(u)
        };
        for piece in exact.iter().filter(|_| real.is_empty()) {
            let curve = match &piece {
                Piece::Line { line, .. } => Curve::Line(line.clone()),
                Piece::Arc(arc) => Curve::Circle(arc.circle().clone()),
            };
            if let Piece::Line { line, a: pa, b: pb } = piece {
                // Along the segment's own line: no meet, but the state may change at its ends.
                let along_line = (&line.n[0] * &d[0] + &line.n[1] * &d[1]) == zero
                    && (SqrtSum::from_rational(&line.n[0] * &a[0] + &line.n[1] * &a[1])
                        - line.k.clone())
                    .sign()
                        == Sign::Zero;
                if along_line {
                    cuts.extend([pa, pb].into_iter().filter_map(param).map(Num::One));
                    continue;
                }
            }
            for x in crate::geom::intersect::lines::meet(&seg, &curve) {
                if piece.holds(&x) {
                    cuts.extend(param(&x).map(Num::One));
                }
            }
        }
        cuts
    };
    let mut out = Vec::new();
    let mut last_edge: Option<(Rational, Rational)> = None;
    for (k, (lo, hi, t)) in spans.iter().enumerate() {
        let (lo, hi, t) = (lo.clone(), hi.clone(), *t);
        let tv = tri.triangles()[t];
        let v = tv.map(|i| s.points[i as usize].clone());
        let mid = (&lo + &hi) / Rational::from_integer(2.into());
        let m = at(&mid);
        let inside =
            (0..3).all(|k| orient2d_rational(&v[k], &v[(k + 1) % 3], &m) == Sign::Positive);
        let mut cuts: Vec<Num> = vec![
            Num::One(OneRoot::from_rational(lo.clone())),
            Num::One(OneRoot::from_rational(hi.clone())),
        ];
        if !inside {
            // Along an edge: both triangles at it report it; keep it once, cut by the curves
            // of both (the state may change along the edge).
            if last_edge.as_ref() == Some(&(lo.clone(), hi.clone())) {
                continue;
            }
            last_edge = Some((lo.clone(), hi.clone()));
            for (l2, h2, t2) in &spans[k..] {
                if (l2, h2) == (&lo, &hi) {
                    cuts.extend(cuts_by(*t2, &lo, &hi));
                }
            }
        } else {
            cuts.extend(cuts_by(t, &lo, &hi));
        }
        cuts.sort_by(|x, y| x.cmp(y));
        cuts.dedup_by(|x, y| x.cmp(y) == Ordering::Equal);
        for w in cuts.windows(2) {
            let u = between_nums(&w[0], &w[1]).ok_or(PartitionError::TooThin { triangle: t })?;
            let point = at(&u);
            let (mode, covered) = if inside {
                // Strictly inside t: the open span is (its midpoint was checked), and u is
                // strictly inside it.
                let mode = mode_in(s, &point, t)?;
                let covered = s.triangle_covered(tv, &mode);
                (mode, covered)
            } else {
                let mode = mode_at(s, &point, t)?;
                let covered = tri.triangles().iter().any(|w| {
                    let wv = w.map(|i| s.points[i as usize].clone());
                    (0..3).all(|k| {
                        orient2d_rational(&wv[k], &wv[(k + 1) % 3], &point) != Sign::Negative
                    }) && s.triangle_covered(*w, &mode)
                });
                (mode, covered)
            };
            out.push(Stretch {
                lo: w[0].real(),
                hi: w[1].real(),
                triangle: inside.then_some(t),
                u,
                point,
                mode,
                covered,
            });
        }
    }
    Ok(out)
}

/// Is q on one of triangle t's deciding curves (exactly)?
pub fn on_a_curve(curves: &Curves, t: usize, q: &QPoint) -> bool {
    curves
        .by_triangle
        .get(t)
        .into_iter()
        .flatten()
        .any(|p| match p {
            SExtPiece::Exact(LevelPiece::Segment(_, _, (n, k))) => {
                (SqrtSum::from_rational(&n[0] * &q[0] + &n[1] * &q[1]) - k.clone()).sign()
                    == Sign::Zero
            }
            SExtPiece::Exact(LevelPiece::Arc(arc)) => {
                crate::geom::curve::RootPoint::from_rational(q).side_of_circle(arc.circle())
                    == Sign::Zero
            }
            SExtPiece::Real(r) => super::real_cells::on_level_piece(r, q),
        })
}

//! Distance fields of type-2 atoms (`verdict-design.md` §1.4): a compact convex set
//! `A = t ∩ ⋂_k {φ_k <= c_k}` inside one triangle t, where each φ_k is the geodesic field of
//! one convex P_R piece of a co-coverer and c_k its d_M. A set B_t is a finite union of such
//! atoms (distributing the co-coverers' minimum over their pieces, L4), and the closure of
//! the open set `t ∩ ⋂ {φ_k < c_k}` is the atom whenever that open set is non-empty.
//!
//! **Inside t** δ_A is the Euclidean distance to A (t is convex). It is found without building
//! A's boundary: the nearest point of A is p itself, the projection of p onto a supporting
//! curve of some feature (a level circle or level line of a site of some φ_k, or an edge line
//! of t), or a point where two such curves meet (or a curve meets one of its funnel's rays).
//! Every candidate is a [`RootPoint`]; those in A are kept by exact tests (orientations and
//! one circle or line side each, all `OneRoot` signs), and the nearest kept one is the
//! projection: every kept candidate is a point of A, and the true projection is a candidate.
//!
//! **Outside t** the shortest path to A leaves t through one of its diagonals e. Beyond e the
//! field is a funnel like a segment source's ([`super::funnel`]), with the line site replaced by
//! the atom site (value δ_A Euclidean, seen straight through e) and rays from a vertex x away
//! from its projection on A (directions with `RootPoint` coordinates). Point sites carry
//! weights `g = dist(x, A)`, square roots of `OneRoot`s: values and comparisons are on the
//! `Real` rung, where signs are exact.

use super::funnel::{dist2, dist2_nn, dot, Ray, SiteKind};
use super::{closest_on_segment, DistanceField, Vertices};
use crate::exact::oneroot::iv;
use crate::exact::rational::{self as rat, enclose_f64};
use crate::exact::{NonNegative, OneRoot, Rational, Real, Sign, SqrtSum};
use crate::geom::bounds::sq_lower;
use crate::geom::curve::{circle_circle, segment_segment, Circle, CircleCircle, QPoint, RootPoint};
use crate::geom::triangulation::NONE;
use crate::geom::Triangulation;
use std::cmp::Ordering;
use std::sync::Arc;

fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

fn zero() -> Rational {
    Rational::from_integer(0.into())
}

/// The line `n·q = k` with a rational normal and a K1 constant.
#[derive(Clone, Debug)]
pub(crate) struct K1Line {
    pub(crate) n: QPoint,
    pub(crate) k: SqrtSum,
}

/// A supporting curve of a feature of A's boundary.
#[derive(Clone, Debug)]
pub(crate) enum Curve {
    Line(K1Line),
    Circle(Circle),
}

/// A site's closed sublevel set `{value <= c}` (the constraint's level), built once per
/// constraint: every containment test of [`Local::side`] reads it.
#[derive(Clone, Debug)]
pub(super) enum Level {
    /// Nowhere: a point site whose weight exceeds c, or a degenerate line site.
    Empty,
    /// The closed disc about a point site, radius `c − g` (0: the site alone, no curve).
    Disc(Circle),
    /// A line site's half-plane `n·q <= k`.
    Below(K1Line),
    /// Euclidean: the strip `|n·q − k|/|n| <= c` about the line of a boundary segment of the
    /// source, on both sides (t may straddle that line; its slab is cut out by the rays), as
    /// two half-planes.
    Strip(Box<[K1Line; 2]>),
}

/// One sublevel constraint `φ_k <= c_k` restricted to t: the entry funnels of φ_k's segment
/// sources on t (geodesic), or per boundary segment of the source its Voronoi pieces
/// [end, strip, end] cut by the perpendiculars at its ends (Euclidean: φ_k is then the
/// minimum over them of the distance to the segment), as (rays, sites in funnel order).
#[derive(Clone, Debug)]
pub(super) struct Local {
    /// t lies in φ_k's source (the constraint holds on all of t).
    inside: bool,
    funnels: Vec<(Vec<Ray>, Vec<Level>)>,
}

impl Level {
    /// The strip's two level lines at c, each with the constraint's inside on its negative
    /// side: `n·q <= k + c|n|` and `−n·q <= −k + c|n|`.
    fn strip(n: &QPoint, k: &Rational, c: &SqrtSum) -> Level {
        let n2 = &n[0] * &n[0] + &n[1] * &n[1];
        let Ok(norm) = SqrtSum::sqrt(&n2) else {
            return Level::Empty;
        };
        let off = c * &norm;
        Level::Strip(Box::new([
            K1Line {
                n: n.clone(),
                k: k1(k) + &off,
            },
            K1Line {
                n: [-&n[0], -&n[1]],
                k: k1(&-k) + &off,
            },
        ]))
    }

    /// A funnel site's sublevel set at c.
    fn of_site(kind: &SiteKind, c: &SqrtSum) -> Level {
        match kind {
            SiteKind::Point { c: centre, g, .. } => {
                let rho = c - g;
                if rho.sign() == Sign::Negative {
                    Level::Empty
                } else {
                    Level::Disc(Circle {
                        center: centre.clone(),
                        radius: rho,
                    })
                }
            }
            SiteKind::Line { n, .. } => kind
                .line_level(c)
                .map_or(Level::Empty, |k| Level::Below(K1Line { n: n.clone(), k })),
        }
    }

    /// The sign of `value(q) − c` (the side of the set's boundary q is on).
    fn side(&self, q: &RootPoint) -> Sign {
        match self {
            Level::Empty => Sign::Positive,
            Level::Disc(circle) => q.side_of_circle(circle),
            Level::Below(l) => line_value(l, q).sign(),
            Level::Strip(lines) => line_value(&lines[0], q)
                .sign()
                .max(line_value(&lines[1], q).sign()),
        }
    }

    /// The set's boundary curves.
    fn curves(&self) -> Vec<Curve> {
        match self {
            Level::Empty => Vec::new(),
            Level::Disc(circle) => Circle::new(circle.center.clone(), circle.radius.clone())
                .map(Curve::Circle)
                .into_iter()
                .collect(),
            Level::Below(l) => vec![Curve::Line(l.clone())],
            Level::Strip(lines) => lines.iter().cloned().map(Curve::Line).collect(),
        }
    }
}

/// One sublevel constraint of an atom: the field of one convex piece and its level.
pub struct AtomConstraint<'a> {
    pub field: &'a DistanceField,
    pub c: &'a SqrtSum,
}

/// A compact convex atom inside triangle t, ready for exact distance queries.
#[derive(Clone, Debug)]
pub struct Atom {
    pub triangle: usize,
    /// Where the constraints come from (set by the builder; for the law, (co-coverer guard,
    /// convex piece of its demand) per constraint).
    pub sources: Vec<(usize, usize)>,
    pub(super) t: [QPoint; 3],
    pub(super) constraints: Vec<Local>,
    pub(super) curves: Vec<Curve>,
    /// Per curve: the constraint whose level set it supports, `None` for t's edges.
    pub(super) owners: Vec<Option<usize>>,
    /// Candidate points independent of the query: t's vertices and the pairwise meeting
    /// points of the curves that lie in A.
    pub(super) corners: Vec<RootPoint>,
    /// ∂A's pieces in certified double boxes, built on first use by [`Atom::side`]'s filters.
    pieces_f64: std::cell::OnceCell<Option<PiecesF64>>,
    /// ∂A walked once ([`Atom::boundary`]): the offsets, their lines, pairs and the filters
    /// all start from it.
    pub(super) walked: std::cell::OnceCell<Option<Vec<super::atom_level::BPiece>>>,
}

/// A certified double box `[x, y]`.
type Box64 = [(f64, f64); 2];

/// ∂A in doubles (`proofs/double-filters.md`, "`Atom::side`"): per boundary piece, its curve,
/// the enclosures of its two ends (corners of A, so points of A) and a box holding the piece;
/// and the box of them all, which holds A.
#[derive(Clone, Debug)]
struct PiecesF64 {
    pieces: Vec<(usize, [Box64; 2], super::Box2)>,
    hull: super::Box2,
}

/// Does the ray (rational origin and direction) put q on its right (Negative), left or on it?
/// The `behind` rule of [`Ray`] applies to points on the line behind the origin.
pub(super) fn ray_side(r: &Ray, q: &RootPoint) -> Sign {
    match q.orient_dir(&r.origin, &r.dir) {
        Sign::Zero => {
            let k0 = -(&r.origin[0] * &r.dir[0] + &r.origin[1] * &r.dir[1]);
            if q.linear(&k0, &r.dir[0], &r.dir[1]).sign() == Sign::Negative {
                r.behind
            } else {
                Sign::Zero
            }
        }
        s => s,
    }
}

/// `|q − p|²` for a rational p: a `OneRoot` with q's radicand.
pub(super) fn dist2_root(q: &RootPoint, p: &QPoint) -> OneRoot {
    let ux = &q.ax - &k1(&p[0]);
    let uy = &q.ay - &k1(&p[1]);
    let a = &ux * &ux + &uy * &uy + &(&q.bx * &q.bx + &q.by * &q.by) * &q.gamma;
    let b = (&ux * &q.bx + &uy * &q.by).mul_rational(&Rational::from_integer(2.into()));
    q.in_radicand(a, b)
}

/// Certified bounds `(lo, hi)` of `|q − p|²` for a corner q and p's enclosure: the lower
/// from `sq_lower` per axis, moved down one ulp after the sum; the upper by `iv`.
fn corner_dist2_f64(q: &RootPoint, px: (f64, f64), py: (f64, f64)) -> (f64, f64) {
    let (x, y) = q.enclosure_f64();
    let (dx, dy) = (iv::sub(x, px), iv::sub(y, py));
    let hi = iv::add(iv::mul(dx, dx), iv::mul(dy, dy)).1;
    ((sq_lower(dx) + sq_lower(dy)).next_down(), hi)
}

/// A certified lower bound of dist(p, σ)² for a segment piece σ of a line `curve` with end
/// enclosures `ends`, when the foot of p on the line certainly falls outside σ: then the
/// nearest point of σ is an end (the distance along a line is convex, least at the foot), so
/// the lesser of the two ends' box bounds. 0 otherwise (arcs, or the foot maybe within σ).
/// Positions along the line are `d·q` for d = (−n₁, n₀), in `iv` (`proofs/double-filters.md`,
/// "`Atom::side`").
fn segment_end_dist2_lower(
    curve: &Curve,
    ends: &[Box64; 2],
    px: (f64, f64),
    py: (f64, f64),
) -> f64 {
    let Curve::Line(l) = curve else {
        return 0.0;
    };
    let (n0, n1) = (enclose_f64(&l.n[0]), enclose_f64(&l.n[1]));
    let along = |x: (f64, f64), y: (f64, f64)| iv::sub(iv::mul(n0, y), iv::mul(n1, x));
    let s = along(px, py);
    let [e0, e1] = ends.map(|e| along(e[0], e[1]));
    let before = s.1 < e0.0.min(e1.0);
    let after = s.0 > e0.1.max(e1.1);
    if !(before || after) {
        return 0.0;
    }
    let pb = super::Box2::from_intervals([px, py]);
    let lower = ends
        .iter()
        .map(|e| pb.gap2_lower(&super::Box2::from_intervals(*e)))
        .fold(f64::INFINITY, f64::min);
    if lower.is_finite() {
        lower
    } else {
        0.0
    }
}

/// A certified upper bound of dist(p, A)² from an arc piece of ∂A on `curve` with end
/// enclosures `ends` (∂A runs counter-clockwise, so the piece is the ccw arc about its centre
/// from `ends[0]` to `ends[1]`, the part of the circle right of that chord): the foot
/// q = c + R (p − c)/|p − c| of p on the circle, when its box is certainly right of the
/// chord, is a point of A at distance | |p − c| − R | from p. ∞ for a segment, a full
/// circle (its ends coincide) or when unsure (`proofs/double-filters.md`, "`Atom::side`").
fn arc_foot_dist2_upper(curve: &Curve, ends: &[Box64; 2], px: (f64, f64), py: (f64, f64)) -> f64 {
    let Curve::Circle(c) = curve else {
        return f64::INFINITY;
    };
    let Some(q) = project_f64(curve, px, py) else {
        return f64::INFINITY;
    };
    let [e0, e1] = ends;
    let cross = iv::sub(
        iv::mul(iv::sub(e1[0], e0[0]), iv::sub(q[1], e0[1])),
        iv::mul(iv::sub(e1[1], e0[1]), iv::sub(q[0], e0[0])),
    );
    if !(cross.1 < 0.0 && cross.0.is_finite()) {
        return f64::INFINITY;
    }
    let gap = iv::sub(centre_dist_f64(c, px, py), c.radius.filter_f64());
    if !(gap.0.is_finite() && gap.1.is_finite()) {
        return f64::INFINITY;
    }
    let m = gap.0.abs().max(gap.1.abs());
    let up = (m * m).next_up();
    if up.is_finite() {
        up
    } else {
        f64::INFINITY
    }
}

/// An enclosure of |p − c| for the centre c of `circle` and p in the box (`px`, `py`): the
/// square root of |p − c|²'s bounds (the lower one by `sq_lower`, never below 0), outwards.
fn centre_dist_f64(circle: &Circle, px: (f64, f64), py: (f64, f64)) -> (f64, f64) {
    let (cx, cy) = (
        enclose_f64(&circle.center[0]),
        enclose_f64(&circle.center[1]),
    );
    let (dx, dy) = (iv::sub(px, cx), iv::sub(py, cy));
    let d2 = (sq_lower(dx) + sq_lower(dy)).next_down().max(0.0);
    let d2_hi = iv::add(iv::mul(dx, dx), iv::mul(dy, dy)).1;
    iv::sqrt((d2, d2_hi))
}

/// A certified lower bound of dist(p, curve)² from double enclosures of p (`px`, `py`):
/// `(n·p − k)² / |n|²` for a line, `(|p − c| − R)²` (when positive) for a circle. Every
/// step is rounded outwards (`oneroot::iv`), and an unbounded or NaN step gives 0.
fn curve_dist2_lower(c: &Curve, px: (f64, f64), py: (f64, f64)) -> f64 {
    let lower = match c {
        Curve::Line(l) => {
            let (n0, n1) = (enclose_f64(&l.n[0]), enclose_f64(&l.n[1]));
            let v = iv::sub(iv::add(iv::mul(n0, px), iv::mul(n1, py)), l.k.filter_f64());
            let n2 = iv::add(iv::mul(n0, n0), iv::mul(n1, n1)).1;
            if !(n2 > 0.0 && n2.is_finite()) {
                return 0.0;
            }
            (sq_lower(v) / n2).next_down()
        }
        Curve::Circle(c) => {
            let d = centre_dist_f64(c, px, py);
            let r = c.radius.filter_f64();
            // |p − c| − R ≥ d.lo − R.hi, and R − |p − c| ≥ R.lo − d.hi.
            let gap = iv::sub(d, r).0.max(iv::sub(r, d).0);
            if gap > 0.0 {
                (gap * gap).next_down()
            } else {
                0.0
            }
        }
    };
    if lower.is_finite() {
        lower.max(0.0)
    } else {
        0.0
    }
}

/// `n·q − k` as a `OneRoot`.
pub(super) fn line_value(l: &K1Line, q: &RootPoint) -> OneRoot {
    let a = q.ax.mul_rational(&l.n[0]) + q.ay.mul_rational(&l.n[1]) - &l.k;
    let b = q.bx.mul_rational(&l.n[0]) + q.by.mul_rational(&l.n[1]);
    q.in_radicand(a, b)
}

fn line_through(a: &QPoint, dir: &QPoint) -> K1Line {
    let n = [-dir[1].clone(), dir[0].clone()];
    let k = k1(&(&n[0] * &a[0] + &n[1] * &a[1]));
    K1Line { n, k }
}

fn line_line(a: &K1Line, b: &K1Line) -> Option<RootPoint> {
    let det = &a.n[0] * &b.n[1] - &a.n[1] * &b.n[0];
    if det == zero() {
        return None;
    }
    let inv = det.recip();
    let x = (a.k.mul_rational(&b.n[1]) - b.k.mul_rational(&a.n[1])).mul_rational(&inv);
    let y = (b.k.mul_rational(&a.n[0]) - a.k.mul_rational(&b.n[0])).mul_rational(&inv);
    Some(RootPoint::from_k1(x, y))
}

/// The K1 line against a circle: 0, 1 or 2 points.
fn line_circle(l: &K1Line, c: &Circle) -> Vec<RootPoint> {
    let n2 = dot(&l.n, &l.n);
    if n2 == zero() {
        return Vec::new();
    }
    // Foot f = c + λ n with λ = (k − n·c)/|n|²; points f ± s n⊥ with s² = (ρ² − λ²|n|²)/|n|².
    let lambda = (&l.k - &k1(&dot(&l.n, &c.center))).mul_rational(&n2.recip());
    let fx = k1(&c.center[0]) + lambda.mul_rational(&l.n[0]);
    let fy = k1(&c.center[1]) + lambda.mul_rational(&l.n[1]);
    let s2 = (&c.radius * &c.radius).mul_rational(&n2.recip()) - &lambda * &lambda;
    match s2.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![RootPoint::from_k1(fx, fy)],
        Sign::Positive => [1, -1]
            .into_iter()
            .map(|s: i64| RootPoint {
                ax: fx.clone(),
                ay: fy.clone(),
                bx: k1(&if s > 0 { -&l.n[1] } else { l.n[1].clone() }),
                by: k1(&if s > 0 { l.n[0].clone() } else { -&l.n[0] }),
                gamma: s2.clone(),
            })
            .collect(),
    }
}

pub(crate) fn meet(a: &Curve, b: &Curve) -> Vec<RootPoint> {
    match (a, b) {
        (Curve::Line(x), Curve::Line(y)) => line_line(x, y).into_iter().collect(),
        (Curve::Line(l), Curve::Circle(c)) | (Curve::Circle(c), Curve::Line(l)) => {
            line_circle(l, c)
        }
        (Curve::Circle(x), Curve::Circle(y)) => match circle_circle(x, y) {
            CircleCircle::Tangent(p) => vec![p],
            CircleCircle::TwoIntersects(p, q) => vec![p, q],
            CircleCircle::NoIntersect | CircleCircle::Overlapping => Vec::new(),
        },
    }
}

/// The point of the curve nearest to the rational p (None when every point is: p the centre).
fn project(curve: &Curve, p: &QPoint) -> Option<RootPoint> {
    match curve {
        Curve::Line(l) => {
            let n2 = dot(&l.n, &l.n);
            if n2 == zero() {
                return None;
            }
            let lambda = (k1(&dot(&l.n, p)) - &l.k).mul_rational(&n2.recip());
            Some(RootPoint::from_k1(
                k1(&p[0]) - lambda.mul_rational(&l.n[0]),
                k1(&p[1]) - lambda.mul_rational(&l.n[1]),
            ))
        }
        Curve::Circle(c) => {
            let d2 = dist2(p, &c.center);
            if d2 == zero() {
                return None;
            }
            // c + ρ (p − c)/|p − c|, and 1/|p − c| = √d2 / d2.
            let s = (&c.radius * &SqrtSum::sqrt(&d2).ok()?).mul_rational(&d2.recip());
            Some(RootPoint::from_k1(
                k1(&c.center[0]) + s.mul_rational(&rat::sub(&p[0], &c.center[0])),
                k1(&c.center[1]) + s.mul_rational(&rat::sub(&p[1], &c.center[1])),
            ))
        }
    }
}

/// A certified double enclosure of [`project`]`(curve, p)` from p's enclosure, `None` where
/// doubles do not bound it (p near a circle's centre, overflow). Every step rounds outwards
/// (`oneroot::iv`).
fn project_f64(curve: &Curve, px: (f64, f64), py: (f64, f64)) -> Option<[(f64, f64); 2]> {
    // 1/x for an interval x with 0 < lo.
    let recip = |(lo, hi): (f64, f64)| ((1.0 / hi).next_down(), (1.0 / lo).next_up());
    let q = match curve {
        Curve::Line(l) => {
            let (n0, n1) = (enclose_f64(&l.n[0]), enclose_f64(&l.n[1]));
            let n2 = iv::add(iv::mul(n0, n0), iv::mul(n1, n1));
            if n2.0.partial_cmp(&0.0) != Some(Ordering::Greater) {
                return None;
            }
            let v = iv::sub(iv::add(iv::mul(n0, px), iv::mul(n1, py)), l.k.filter_f64());
            let lambda = iv::mul(v, recip(n2));
            [
                iv::sub(px, iv::mul(lambda, n0)),
                iv::sub(py, iv::mul(lambda, n1)),
            ]
        }
        Curve::Circle(c) => {
            let (cx, cy) = (enclose_f64(&c.center[0]), enclose_f64(&c.center[1]));
            let (dx, dy) = (iv::sub(px, cx), iv::sub(py, cy));
            let d = iv::sqrt(iv::add(iv::mul(dx, dx), iv::mul(dy, dy)));
            if d.0.partial_cmp(&0.0) != Some(Ordering::Greater) {
                return None;
            }
            let s = iv::mul(c.radius.filter_f64(), recip(d));
            [iv::add(cx, iv::mul(s, dx)), iv::add(cy, iv::mul(s, dy))]
        }
    };
    q.iter()
        .all(|(l, h)| l.is_finite() && h.is_finite())
        .then_some(q)
}

/// Does the curve certainly miss the closed box `[x, y]` (certified doubles, outward
/// rounding)? A line misses it when `n·p − k` has one strict sign over the box (the interval
/// extension over the box encloses the range); a circle when the box is certainly farther
/// than the radius from every point of the centre's enclosure, or certainly inside the open
/// disc (its farthest point nearer than the radius).
fn misses_box_f64(curve: &Curve, bx: [(f64, f64); 2]) -> bool {
    match curve {
        Curve::Line(l) => {
            let v = iv::sub(
                iv::add(
                    iv::mul(enclose_f64(&l.n[0]), bx[0]),
                    iv::mul(enclose_f64(&l.n[1]), bx[1]),
                ),
                l.k.filter_f64(),
            );
            v.0 > 0.0 || v.1 < 0.0
        }
        Curve::Circle(c) => {
            let r = c.radius.filter_f64();
            let centre = [enclose_f64(&c.center[0]), enclose_f64(&c.center[1])];
            let (mut near2, mut far2) = ((0.0, 0.0), (0.0, 0.0));
            for k in 0..2 {
                // Over the box and the centre's enclosure, |p_k − c_k| lies in [gap, reach].
                let d = iv::sub(bx[k], centre[k]);
                let gap = if d.0 > 0.0 {
                    d.0
                } else if d.1 < 0.0 {
                    -d.1
                } else {
                    0.0
                };
                let reach = d.1.max(-d.0);
                near2 = iv::add(near2, iv::mul((gap, gap), (gap, gap)));
                far2 = iv::add(far2, iv::mul((reach, reach), (reach, reach)));
            }
            let r2 = iv::mul(r, r);
            (r.1.is_finite() && near2.0 > r2.1) || (far2.1.is_finite() && far2.1 < r2.0)
        }
    }
}

/// Is every point of the box `q` strictly outside the counter-clockwise triangle t? Some edge
/// has the whole box on its right: cross(b − a, q − a) < 0 in certified doubles.
fn outside_f64(t: &[QPoint; 3], q: [(f64, f64); 2]) -> bool {
    (0..3).any(|i| {
        let (a, b) = (&t[i], &t[(i + 1) % 3]);
        let (ax, ay) = (enclose_f64(&a[0]), enclose_f64(&a[1]));
        let (ex, ey) = (
            iv::sub(enclose_f64(&b[0]), ax),
            iv::sub(enclose_f64(&b[1]), ay),
        );
        let v = iv::sub(
            iv::mul(ex, iv::sub(q[1], ay)),
            iv::mul(ey, iv::sub(q[0], ax)),
        );
        v.1 < 0.0
    })
}

impl PiecesF64 {
    /// An upper bound of `sup u·x` over the atom (module docs of [`Atom::apart_f64`]): the
    /// largest `u·x` over the segments' end boxes and the other pieces' boxes, rounded up.
    /// ∞ when a term is not finite.
    fn support_f64(&self, curves: &[Curve], u: [f64; 2]) -> f64 {
        let up = |b: &Box64| {
            let v = iv::add(iv::mul((u[0], u[0]), b[0]), iv::mul((u[1], u[1]), b[1])).1;
            if v.is_finite() {
                v
            } else {
                f64::INFINITY
            }
        };
        self.pieces
            .iter()
            .map(|(ci, ends, bx)| match curves.get(*ci) {
                // A segment: u·x is largest at an end.
                Some(Curve::Line(_)) => up(&ends[0]).max(up(&ends[1])),
                // An arc (or a full circle) lies in its box.
                _ => up(&[(bx.lo[0], bx.hi[0]), (bx.lo[1], bx.hi[1])]),
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// ∂A's pieces ([`Atom::boundary`]) boxed; `None` when ∂A cannot be walked or a box is not
    /// finite (the filters are then skipped).
    fn of(atom: &Atom) -> Option<PiecesF64> {
        use super::atom_level::RealLevelPiece;
        use crate::geom::real_curve::{RealCircle, RealPoint};
        let enc = |q: &RootPoint| -> Box64 {
            let (x, y) = q.enclosure_f64();
            [x, y]
        };
        let hull = |a: Box64, b: Box64| [0, 1].map(|k| (a[k].0.min(b[k].0), a[k].1.max(b[k].1)));
        let mut pieces = Vec::new();
        for p in atom.boundary()? {
            let ends = [enc(&p.from), enc(&p.to)];
            let bx = match &atom.curves[p.curve] {
                Curve::Line(_) => hull(ends[0], ends[1]),
                Curve::Circle(c) => {
                    let (cx, cy) = (enclose_f64(&c.center[0]), enclose_f64(&c.center[1]));
                    let r = c.radius.filter_f64();
                    if p.full {
                        [cx, cy].map(|m| (iv::sub(m, r).0, iv::add(m, r).1))
                    } else {
                        let centre =
                            RealPoint::from_rationals(c.center[0].clone(), c.center[1].clone());
                        let arc = RealLevelPiece::Arc {
                            circle: RealCircle::new(centre, Real::from_sqrt_sum(&c.radius)).ok()?,
                            start: RealPoint::from(&p.from),
                            end: RealPoint::from(&p.to),
                        };
                        arc.bbox_f64()?
                    }
                }
            };
            if ![bx, ends[0], ends[1]].iter().all(|b| {
                b.iter()
                    .all(|(l, h)| l.is_finite() && h.is_finite() && l <= h)
            }) {
                return None;
            }
            pieces.push((p.curve, ends, super::Box2::from_intervals(bx)));
        }
        let first = pieces.first()?.2;
        let hull = pieces.iter().fold(first, |h, p| h.union(&p.2));
        Some(PiecesF64 { pieces, hull })
    }
}

impl Local {
    fn of(field: &DistanceField, t: usize, c: &SqrtSum) -> Local {
        // Invariant: A's triangle t is one of the field's triangulation (`Atom::new` takes it
        // from the same one); a t beyond it would be no part of D either.
        let inside = field.in_source.get(t).copied().unwrap_or(false);
        let mut funnels = Vec::new();
        if !inside && field.metric == super::Metric::Euclidean {
            // A boundary segment farther than c from all of the closed t (certified box gap,
            // as in `level::regions_for_level`): its three sites exceed c on t, so its funnel
            // never decides the side (the least sign over funnels) nor adds a curve meeting t.
            let (_, c_hi) = c.enclose_f64();
            let c2_hi = (c_hi * c_hi).next_up();
            let here = field
                .triangles
                .get(t)
                .map(|&tv| field.points.triangle_box(tv));
            for (&[u, v], bx) in field.boundary.iter().zip(&field.boundary_box) {
                if here.is_some_and(|h| h.gap2_lower(bx) > c2_hi) {
                    continue;
                }
                let (a, b) = (field.points[u].clone(), field.points[v].clone());
                let d = [&b[0] - &a[0], &b[1] - &a[1]];
                let n = [-d[1].clone(), d[0].clone()];
                let k = &n[0] * &a[0] + &n[1] * &a[1];
                // Perpendiculars at a and b, directed along n: b lies on the right of the
                // first (cross(n, d) = −|d|² < 0), so the sites run [a, strip, b]. On the
                // lines themselves either neighbour gives the same value.
                let ray = |o: &QPoint| Ray {
                    origin: o.clone(),
                    dir: n.clone(),
                    behind: Sign::Negative,
                };
                let point = |vertex: usize, centre: QPoint| {
                    let site = SiteKind::Point {
                        vertex,
                        c: centre,
                        g: SqrtSum::zero(),
                    };
                    Level::of_site(&site, c)
                };
                let strip = Level::strip(&n, &k, c);
                funnels.push((
                    vec![ray(&a), ray(&b)],
                    vec![point(u, a), strip, point(v, b)],
                ));
            }
        } else if !inside {
            for seg in &field.segments {
                let Some(f) = seg.entry.get(t).and_then(|e| e.as_ref()) else {
                    continue;
                };
                let kinds = f
                    .sites
                    .iter()
                    .map(|&s| Level::of_site(&seg.arena[s as usize].kind, c))
                    .collect();
                funnels.push((f.rays.clone(), kinds));
            }
        }
        Local { inside, funnels }
    }

    /// The sign of φ_k(q) − c_k, for a point q of t.
    pub(super) fn side(&self, q: &RootPoint) -> Sign {
        self.side_on(q, |_, _| false)
    }

    /// [`Local::side`] for a point q known to lie on the one boundary curve of the sublevel
    /// set of site s in funnel f whenever `on(f, s)`: that site's sign is then 0 without a
    /// test.
    fn side_on(&self, q: &RootPoint, on: impl Fn(usize, usize) -> bool) -> Sign {
        if self.inside {
            return Sign::Negative;
        }
        let mut best = Sign::Positive; // unreached: φ_k = ∞
        for (f, (rays, levels)) in self.funnels.iter().enumerate() {
            let i = rays.partition_point(|r| ray_side(r, q) == Sign::Negative);
            let s = i.min(levels.len() - 1);
            best = best.min(if on(f, s) {
                Sign::Zero
            } else {
                levels[s].side(q)
            });
        }
        best
    }

    /// φ_k(q) <= c_k, for a point q of t.
    fn contains(&self, q: &RootPoint) -> bool {
        self.side(q) != Sign::Positive
    }

    /// Per funnel: the supporting curves of the constraint's level set in t, each with its
    /// site's index when it is that site's only boundary curve (a disc or a half-plane, not
    /// a strip), and the rays' lines.
    #[allow(clippy::type_complexity)]
    fn curves(&self) -> Vec<(Vec<(Curve, Option<usize>)>, Vec<Curve>)> {
        let mut per_funnel = Vec::new();
        for (rays, levels) in &self.funnels {
            let own = levels
                .iter()
                .enumerate()
                .flat_map(|(s, level)| {
                    let single = matches!(level, Level::Disc(_) | Level::Below(_)).then_some(s);
                    level.curves().into_iter().map(move |c| (c, single))
                })
                .collect();
            let ray_lines = rays
                .iter()
                .map(|r| Curve::Line(line_through(&r.origin, &r.dir)))
                .collect();
            per_funnel.push((own, ray_lines));
        }
        per_funnel
    }
}

impl Atom {
    /// The atom `t ∩ ⋂ {φ_k <= c_k}` (the caller has established that `int t ∩ ⋂ {φ_k < c_k}`
    /// is non-empty, so this is its closure).
    pub fn new(
        vertices: &Vertices,
        tri: &Triangulation,
        t: usize,
        cons: &[AtomConstraint],
    ) -> Atom {
        let tv = tri.triangles()[t];
        let pts = tv.map(|v| vertices[v as usize].clone());
        let constraints: Vec<Local> = cons.iter().map(|k| Local::of(k.field, t, k.c)).collect();
        let mut curves: Vec<Curve> = (0..3)
            .map(|i| {
                let (a, b) = (&pts[i], &pts[(i + 1) % 3]);
                line_through(a, &[&b[0] - &a[0], &b[1] - &a[1]])
            })
            .map(Curve::Line)
            .collect();
        let mut owners: Vec<Option<usize>> = vec![None; 3];
        // Each candidate with the curves it was built on (indices into `curves`; `NO_CURVE`
        // for a ray's line): its sign there is 0 by construction, so `contains_on` skips
        // those tests. Vertex i lies on edges i and i + 2.
        const NO_CURVE: usize = usize::MAX;
        let mut candidates: Vec<(RootPoint, [usize; 2])> = pts
            .iter()
            .enumerate()
            .map(|(i, p)| (RootPoint::from_rational(p), [i, (i + 2) % 3]))
            .collect();
        // Per curve, (constraint, funnel, site) when it is that site's only level curve.
        let mut site_of: Vec<Option<(usize, usize, usize)>> = vec![None; 3];
        // A corner is a point of t: a curve that certainly misses t's box meets nothing there
        // (most level curves of far sites do), so its meets are not built.
        let t_box = [0, 1].map(|k| {
            pts.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                    let (a, b) = enclose_f64(&p[k]);
                    (l.min(a), h.max(b))
                })
        });
        let mut live = vec![true; 3];
        for (k, local) in constraints.iter().enumerate() {
            // Where a site's level curve passes into the next region (a tangent junction).
            for (f, (own, rays)) in local.curves().into_iter().enumerate() {
                for (a, s) in own {
                    let (index, is_live) = (curves.len(), !misses_box_f64(&a, t_box));
                    if is_live {
                        for r in rays.iter().filter(|r| !misses_box_f64(r, t_box)) {
                            candidates
                                .extend(meet(&a, r).into_iter().map(|q| (q, [index, NO_CURVE])));
                        }
                    }
                    curves.push(a);
                    owners.push(Some(k));
                    live.push(is_live);
                    site_of.push(s.map(|s| (k, f, s)));
                }
            }
        }
        for i in (0..curves.len()).filter(|&i| live[i]) {
            for j in (i + 1..curves.len()).filter(|&j| live[j]) {
                candidates.extend(
                    meet(&curves[i], &curves[j])
                        .into_iter()
                        .map(|q| (q, [i, j])),
                );
            }
        }
        let mut atom = Atom {
            triangle: t,
            sources: Vec::new(),
            t: pts,
            constraints,
            curves,
            owners,
            corners: Vec::new(),
            pieces_f64: std::cell::OnceCell::new(),
            walked: std::cell::OnceCell::new(),
        };
        // A candidate whose enclosure is certainly outside t is not in A; the rest are
        // decided exactly.
        let corners = candidates
            .into_iter()
            .filter(|(q, on)| {
                let (x, y) = q.enclosure_f64();
                !outside_f64(&atom.t, [x, y]) && atom.contains_on(q, on, &site_of)
            })
            .map(|(q, _)| q)
            .collect();
        atom.corners = corners;
        atom
    }

    /// Sanity check (in the manner of spade's): the corners are exactly those of the plain
    /// construction, every candidate meet built and kept by the full exact
    /// [`Atom::contains`], in the same order. `Atom::new`'s shortcuts (curves missing t's
    /// box, candidates certainly outside t, signs zero by construction) must not change them.
    #[doc(hidden)]
    pub fn check_corners(&self) -> Result<(), String> {
        let mut candidates: Vec<RootPoint> = self.t.iter().map(RootPoint::from_rational).collect();
        for local in &self.constraints {
            for (own, rays) in local.curves() {
                for (a, _) in &own {
                    for r in &rays {
                        candidates.extend(meet(a, r));
                    }
                }
            }
        }
        for i in 0..self.curves.len() {
            for j in i + 1..self.curves.len() {
                candidates.extend(meet(&self.curves[i], &self.curves[j]));
            }
        }
        let plain: Vec<RootPoint> = candidates
            .into_iter()
            .filter(|q| self.contains(q))
            .collect();
        if plain.len() != self.corners.len() {
            return Err(format!(
                "atom in triangle {}: {} corners, the plain construction has {}",
                self.triangle,
                self.corners.len(),
                plain.len()
            ));
        }
        match plain
            .iter()
            .zip(&self.corners)
            .position(|(a, b)| !a.same_point(b))
        {
            Some(i) => Err(format!(
                "atom in triangle {}: corner {i} differs from the plain construction's",
                self.triangle
            )),
            None => Ok(()),
        }
    }

    /// q ∈ A (closed).
    pub fn contains(&self, q: &RootPoint) -> bool {
        (0..3).all(|i| q.orient(&self.t[i], &self.t[(i + 1) % 3]) != Sign::Negative)
            && self.constraints.iter().all(|k| k.contains(q))
    }

    /// [`Atom::contains`] for a point built on the curves `on` (indices into `curves`; t's
    /// edges are 0, 1, 2), whose sign on each of them is 0 by construction: an edge's
    /// orientation and the sign of a site whose only level curve it is (`site_of`:
    /// constraint, funnel, site) are not tested.
    fn contains_on(
        &self,
        q: &RootPoint,
        on: &[usize; 2],
        site_of: &[Option<(usize, usize, usize)>],
    ) -> bool {
        (0..3).all(|i| {
            on.contains(&i) || q.orient(&self.t[i], &self.t[(i + 1) % 3]) != Sign::Negative
        }) && self.constraints.iter().enumerate().all(|(k, local)| {
            let built_on = |f: usize, s: usize| {
                on.iter()
                    .any(|&c| site_of.get(c).copied().flatten() == Some((k, f, s)))
            };
            local.side_on(q, built_on) != Sign::Positive
        })
    }

    /// `dist(p, A)²` (Euclidean) and the nearest point of A; `None` only if A has no
    /// candidate point, which a non-empty atom always has.
    pub fn nearest(&self, p: &QPoint) -> Option<(OneRoot, RootPoint)> {
        let here = RootPoint::from_rational(p);
        if self.contains(&here) {
            return Some((OneRoot::from_rational(zero()), here));
        }
        // Every corner is a point of A, so the least certified upper bound `u` of a corner's
        // dist² bounds the minimum; a candidate whose certified lower bound exceeds `u` is
        // strictly farther than that corner and cannot be the (first) nearest: skipping it
        // changes nothing but the time (exact projections and distances dominated here).
        // The bounds are finite and not NaN (`sq_lower`, `curve_dist2_lower`), u may be ∞.
        let (px, py) = (enclose_f64(&p[0]), enclose_f64(&p[1]));
        let corner_bounds: Vec<(f64, f64)> = self
            .corners
            .iter()
            .map(|q| corner_dist2_f64(q, px, py))
            .collect();
        let u = corner_bounds
            .iter()
            .map(|b| b.1)
            .filter(|h| h.is_finite())
            .fold(f64::INFINITY, f64::min);
        let projections = self
            .curves
            .iter()
            .filter(|c| curve_dist2_lower(c, px, py) <= u)
            .filter_map(|c| project(c, p))
            .filter(|q| self.contains(q));
        let corners = self
            .corners
            .iter()
            .zip(&corner_bounds)
            .filter(|(_, b)| b.0 <= u)
            .map(|(q, _)| q.clone());
        let mut best: Option<(OneRoot, RootPoint)> = None;
        for q in projections.chain(corners) {
            let d = dist2_root(&q, p);
            if best
                .as_ref()
                .is_none_or(|(b, _)| d.cmp_exact(b) == Ordering::Less)
            {
                best = Some((d, q));
            }
        }
        best
    }

    /// Where p stands against A for a law at level c (`c2` holds c²): inside the closed A,
    /// or whether `dist(p, A)² < c²`; the comparison of [`Atom::nearest`]'s answer with c²,
    /// settled by certified double bounds where they can (`proofs/double-filters.md`,
    /// "`Atom::side`"), else exactly. `None` where `nearest` is.
    pub fn side(&self, p: &QPoint, c2: &super::Bound2) -> Option<AtomSide> {
        let (px, py) = (enclose_f64(&p[0]), enclose_f64(&p[1]));
        let pb = super::Box2::from_intervals([px, py]);
        let boxed = self.pieces_f64();
        // p's box apart from a box holding A: p is outside A, no exact membership test.
        let outside = boxed.is_some_and(|b| pb.gap2_lower(&b.hull) > 0.0);
        if !outside && self.contains(&RootPoint::from_rational(p)) {
            return Some(AtomSide::Inside);
        }
        if let Some(b) = boxed {
            // p is outside A. A chord between the ends of a boundary piece lies in the convex
            // A: certainly within c of p (at every corner of p's box) gives dist(p, A) < c.
            let corners = super::box_corners(&[px, py]);
            let near = b.pieces.iter().any(|(_, [e0, e1], _)| {
                corners
                    .iter()
                    .all(|q| super::within_segment_f64(q, e0, e1, c2.lo))
            });
            // Or the foot of p on an arc piece, certainly on that piece, certainly within c.
            let near = near
                || b.pieces.iter().any(|(ci, ends, _)| {
                    arc_foot_dist2_upper(&self.curves[*ci], ends, px, py) < c2.lo
                });
            if near {
                return Some(AtomSide::Below);
            }
            // ∂A is the union of the pieces: each piece certainly farther than c (by its box,
            // or by its whole supporting curve) gives dist(p, A) > c.
            let far = b.pieces.iter().all(|(ci, ends, bx)| {
                let curve = &self.curves[*ci];
                pb.gap2_lower(bx) > c2.hi
                    || curve_dist2_lower(curve, px, py) > c2.hi
                    || segment_end_dist2_lower(curve, ends, px, py) > c2.hi
            });
            if far {
                return Some(AtomSide::NotBelow);
            }
        }
        let corner_bounds: Vec<(f64, f64)> = self
            .corners
            .iter()
            .map(|q| corner_dist2_f64(q, px, py))
            .collect();
        // Some corner (a point of A) is certainly nearer than c.
        if corner_bounds.iter().any(|b| b.1 < c2.lo) {
            return Some(AtomSide::Below);
        }
        // p is outside A, so its nearest point of A is a corner or the foot of p on one
        // supporting curve ([`Atom::nearest`]'s candidates); a foot certainly outside A's
        // triangle is none. The least lower bound over the rest bounds dist(p, A)² below.
        let far = |lower: f64| lower > c2.hi;
        let corners_far = corner_bounds.iter().all(|b| far(b.0));
        let feet_far = || {
            self.curves.iter().all(|c| {
                project_f64(c, px, py).is_some_and(|q| outside_f64(&self.t, q))
                    || far(curve_dist2_lower(c, px, py))
            })
        };
        if !self.corners.is_empty() && corners_far && feet_far() {
            return Some(AtomSide::NotBelow);
        }
        let (d2, _) = self.nearest(p)?;
        Some(if d2.cmp_rational(&c2.value) == Ordering::Less {
            AtomSide::Below
        } else {
            AtomSide::NotBelow
        })
    }

    /// Is q a corner of A: a point of A where two of its boundary curves meet (a vertex of t,
    /// a point of an edge of t on a constraint's level set, or a point on the level sets of
    /// two constraints)?
    pub fn is_corner(&self, q: &RootPoint) -> bool {
        if !self.contains(q) {
            return false;
        }
        let edges = (0..3)
            .filter(|&i| q.orient(&self.t[i], &self.t[(i + 1) % 3]) == Sign::Zero)
            .count();
        let tight = self
            .constraints
            .iter()
            .filter(|k| k.side(q) == Sign::Zero)
            .count();
        edges + tight >= 2
    }

    /// The corners of A ([`Atom::is_corner`]) without repeats, in counter-clockwise order
    /// (ordered by angle around their mean in doubles, a presentation order only). Between
    /// consecutive corners A's boundary follows one edge of t or one constraint's level set.
    pub fn vertices(&self) -> Vec<RootPoint> {
        let mut out: Vec<RootPoint> = Vec::new();
        for q in &self.corners {
            if self.is_corner(q) && !out.iter().any(|o| o.same_point(q)) {
                out.push(q.clone());
            }
        }
        let f: Vec<(f64, f64)> = out
            .iter()
            .map(|p| (p.x().to_f64_approx(), p.y().to_f64_approx()))
            .collect();
        let n = f.len().max(1) as f64;
        let (mx, my) = (
            f.iter().map(|p| p.0).sum::<f64>() / n,
            f.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let mut idx: Vec<usize> = (0..out.len()).collect();
        idx.sort_by(|&a, &b| {
            let ang = |i: usize| (f[i].1 - my).atan2(f[i].0 - mx);
            ang(a).total_cmp(&ang(b))
        });
        idx.into_iter().map(|i| out[i].clone()).collect()
    }

    /// Are A and B certainly farther apart than √c2_hi, by the boxes holding them (∂A's
    /// pieces' boxes, `proofs/double-filters.md`)? Then so they are geodesically (a path is
    /// at least as long as the segment). `false` when unsure or when ∂A cannot be boxed.
    ///
    /// After the union boxes, separating axes: for a direction u, `sup u·A` is at most the
    /// largest `u·x` over the boxes of A's pieces' ends (segments) and the pieces' boxes
    /// (arcs), and `inf u·B` at least the least, so a positive gap between them, over |u|,
    /// bounds dist(A, B) below. The directions tried are the normals of both atoms' straight
    /// pieces and the line between the boxes' centres (any u is sound; these are the ones
    /// the nearest pair of two convex polygons has).
    pub fn apart_f64(&self, other: &Atom, c2_hi: f64) -> bool {
        let (Some(a), Some(b)) = (self.pieces_f64(), other.pieces_f64()) else {
            return false;
        };
        if a.hull.gap2_lower(&b.hull) > c2_hi {
            return true;
        }
        let centre = |h: &super::Box2| [0, 1].map(|k| (h.lo[k] + h.hi[k]) / 2.0);
        let (ca, cb) = (centre(&a.hull), centre(&b.hull));
        let mut dirs = vec![[cb[0] - ca[0], cb[1] - ca[1]]];
        // The nearest pair of piece ends (midpoints of their boxes), and from each arc's
        // centre to the other atom's nearest end: the directions of the nearest pair when it
        // is corner to corner or on an arc.
        let mid = |e: &Box64| [0, 1].map(|k| (e[k].0 + e[k].1) / 2.0);
        let ends = |p: &PiecesF64| -> Vec<[f64; 2]> {
            p.pieces.iter().map(|(_, e, _)| mid(&e[0])).collect()
        };
        let (ea, eb) = (ends(a), ends(b));
        let d2 = |p: &[f64; 2], q: &[f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let nearest = |q: &[f64; 2], set: &[[f64; 2]]| {
            set.iter()
                .copied()
                .min_by(|x, y| d2(x, q).total_cmp(&d2(y, q)))
        };
        if let Some((p, q)) = ea
            .iter()
            .filter_map(|p| nearest(p, &eb).map(|q| (*p, q)))
            .min_by(|x, y| d2(&x.0, &x.1).total_cmp(&d2(&y.0, &y.1)))
        {
            dirs.push([q[0] - p[0], q[1] - p[1]]);
        }
        for (atom, pieces, others, sign) in [(self, a, &eb, 1.0), (other, b, &ea, -1.0)] {
            for (ci, ..) in &pieces.pieces {
                if let Curve::Circle(c) = &atom.curves[*ci] {
                    let w = [
                        rat::to_f64_approx(&c.center[0]),
                        rat::to_f64_approx(&c.center[1]),
                    ];
                    if let Some(q) = nearest(&w, others) {
                        dirs.push([sign * (q[0] - w[0]), sign * (q[1] - w[1])]);
                    }
                }
            }
        }
        for (atom, pieces) in [(self, a), (other, b)] {
            for (ci, ends, _) in &pieces.pieces {
                if let Curve::Line(_) = atom.curves[*ci] {
                    let mid = |e: &Box64| [0, 1].map(|k| (e[k].0 + e[k].1) / 2.0);
                    let (p, q) = (mid(&ends[0]), mid(&ends[1]));
                    dirs.push([p[1] - q[1], q[0] - p[0]]);
                }
            }
        }
        dirs.iter().any(|u| {
            let sa = a.support_f64(&self.curves, *u);
            let sb = b.support_f64(&other.curves, [-u[0], -u[1]]);
            // gap = inf u·B − sup u·A >= −sb − sa, rounded down.
            let gap = (-(sb + sa)).next_down();
            let (ux, uy) = (
                iv::mul((u[0], u[0]), (u[0], u[0])),
                iv::mul((u[1], u[1]), (u[1], u[1])),
            );
            let u2 = iv::add(ux, uy).1;
            if !(gap > 0.0 && gap.is_finite() && u2 > 0.0 && u2.is_finite()) {
                return false;
            }
            iv::mul((gap, gap), (gap, gap)).0 > iv::mul((c2_hi, c2_hi), (u2, u2)).1
        })
    }

    /// ∂A's pieces boxed in doubles, built on first use.
    fn pieces_f64(&self) -> Option<&PiecesF64> {
        self.pieces_f64.get_or_init(|| PiecesF64::of(self)).as_ref()
    }

    /// How many sublevel constraints cut it.
    pub fn constraint_count(&self) -> usize {
        self.constraints.len()
    }
}

/// A site of an atom funnel.
#[derive(Clone, Debug)]
pub(super) enum ASite {
    /// `|p − c| + g`, a vertex of P with `g = δ_A(c)`.
    Point { c: QPoint, g: Real },
    /// δ_A Euclidean, A seen straight through the funnel's diagonals.
    Atom,
}

#[derive(Clone, Debug)]
pub(super) struct ANode {
    pub(super) kind: ASite,
    pub(super) parent: Option<u32>,
}

/// A ray `origin + s·dir` with a rational origin (a vertex) and a direction with `RootPoint`
/// coordinates.
#[derive(Clone, Debug)]
pub(super) struct ARay {
    pub(super) origin: QPoint,
    pub(super) dir: RootPoint,
    pub(super) behind: Sign,
}

impl ARay {
    pub(super) fn side(&self, p: &QPoint) -> Sign {
        // cross(dir, p − o) = dir_x (p_y − o_y) − dir_y (p_x − o_x).
        let (wx, wy) = (&p[0] - &self.origin[0], &p[1] - &self.origin[1]);
        match self.dir.linear(&zero(), &wy, &-&wx).sign() {
            Sign::Zero if self.dir.linear(&zero(), &wx, &wy).sign() == Sign::Negative => {
                self.behind
            }
            s => s,
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct AFunnel {
    pub(super) sites: Vec<u32>,
    pub(super) rays: Vec<ARay>,
}

impl AFunnel {
    fn locate(&self, p: &QPoint) -> usize {
        self.rays.partition_point(|r| r.side(p) == Sign::Negative)
    }
}

#[derive(Clone, Debug)]
pub(super) struct AtomSegment {
    pub(super) arena: Vec<ANode>,
    pub(super) entry: Vec<Option<AFunnel>>,
}

/// p against an atom A and a level c ([`Atom::side`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtomSide {
    /// p ∈ A (δ_A = 0).
    Inside,
    /// 0 < dist(p, A) < c.
    Below,
    /// dist(p, A) >= c.
    NotBelow,
}

/// δ_A(p) at a rational point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AtomDistance {
    Inside,
    Outside(Real),
    AtLeastBound,
    Unreachable,
}

/// The field `δ_A = dist(·, A)` of one atom, geodesic or Euclidean.
#[derive(Clone, Debug)]
pub struct AtomField {
    pub atom: Atom,
    pub(super) metric: super::Metric,
    pub(super) points: Arc<Vertices>,
    pub(super) triangles: Arc<super::TriangleIndex>,
    pub(super) segments: Vec<AtomSegment>,
    pub(super) bound: Option<SqrtSum>,
    pub(super) cut: Vec<bool>,
    /// `∂(A ⊕ disc(c))` for one c, shared by every triangle's level set.
    pub(super) offsets: std::sync::OnceLock<(SqrtSum, Option<Vec<super::atom_level::OPiece>>)>,
}

fn root_minus(q: &RootPoint, p: &QPoint) -> RootPoint {
    RootPoint {
        ax: &q.ax - &k1(&p[0]),
        ay: &q.ay - &k1(&p[1]),
        bx: q.bx.clone(),
        by: q.by.clone(),
        gamma: q.gamma.clone(),
    }
}

fn negate(q: &RootPoint) -> RootPoint {
    RootPoint {
        ax: -&q.ax,
        ay: -&q.ay,
        bx: -&q.bx,
        by: -&q.by,
        gamma: q.gamma.clone(),
    }
}

/// `√x` for a squared distance x (a `dist2_root` or `Atom::nearest` value, `|q − p|²` of a
/// point with coordinates in K1(√γ), so ≥ 0 exactly).
pub(super) fn sqrt_real(x: &OneRoot) -> Real {
    // Invariant: x ≥ 0 (a squared distance, above), and `Real::sqrt` refuses only an exactly
    // negative radicand, its sign being decided exactly.
    Real::from_one_root(x)
        .sqrt()
        .unwrap_or_else(|_| Real::zero())
}

/// The squared Euclidean distance between two closed segments (rational).
fn seg_seg_dist2(a: &QPoint, b: &QPoint, c: &QPoint, d: &QPoint) -> NonNegative {
    use crate::geom::curve::SegmentSegment;
    match segment_segment(a, b, c, d) {
        SegmentSegment::NoIntersect => dist2_nn(a, &closest_on_segment(a, c, d))
            .min(dist2_nn(b, &closest_on_segment(b, c, d)))
            .min(dist2_nn(c, &closest_on_segment(c, a, b)))
            .min(dist2_nn(d, &closest_on_segment(d, a, b))),
        _ => NonNegative::zero(),
    }
}

impl AtomField {
    /// The field of `atom`, computed only where it is below `bound` (when given).
    pub fn new(
        points: &Arc<Vertices>,
        tri: &Triangulation,
        atom: Atom,
        metric: super::Metric,
        bound: Option<SqrtSum>,
    ) -> AtomField {
        let nt = tri.triangles().len();
        let mut field = AtomField {
            atom,
            metric,
            points: Arc::clone(points),
            triangles: points.triangle_index(tri.triangles()),
            segments: Vec::new(),
            bound: if metric == super::Metric::Geodesic {
                bound
            } else {
                None
            },
            cut: vec![false; nt],
            offsets: std::sync::OnceLock::new(),
        };
        if metric == super::Metric::Geodesic {
            let t = field.atom.triangle;
            let tv = field.triangles[t];
            let nb = tri.neighbors(t);
            for k in 0..3 {
                if nb[k] == NONE {
                    continue;
                }
                let (a, b) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
                // t is on the left of a → b; the triangle beyond is on the left of b → a.
                let (seg, cut) = field.propagate(tri, b, a, nb[k] as usize, t);
                for c in cut {
                    field.cut[c] = true;
                }
                field.segments.push(seg);
            }
        }
        field
    }

    fn value(&self, arena: &[ANode], site: u32, p: &QPoint) -> Real {
        match &arena[site as usize].kind {
            ASite::Point { c, g } => Real::from_sqrt_sum(&dist2_nn(p, c).sqrt()).add(g),
            ASite::Atom => self
                .atom
                .nearest(p)
                .map_or_else(Real::zero, |(d2, _)| sqrt_real(&d2)),
        }
    }

    /// The direction `x − proj_A(x)` (None when x ∈ A).
    fn away(&self, x: &QPoint) -> Option<RootPoint> {
        let (d2, q) = self.atom.nearest(x)?;
        (!d2.is_zero()).then(|| negate(&root_minus(&q, x)))
    }

    fn propagate(
        &self,
        tri: &Triangulation,
        u: usize,
        v: usize,
        first: usize,
        source: usize,
    ) -> (AtomSegment, Vec<usize>) {
        let nt = self.triangles.len();
        let (pu, pv) = (self.points[u].clone(), self.points[v].clone());
        // Initial funnel [u, ATOM, v]; where an end lies in A its ray is e's normal, which is
        // in A's normal cone there (A ⊂ t, and the normal is one of t's outward normals).
        let d = [&pv[0] - &pu[0], &pv[1] - &pu[1]];
        let normal = RootPoint::from_rational(&[-d[1].clone(), d[0].clone()]);
        let weight = |p: &QPoint| {
            self.atom
                .nearest(p)
                .map_or_else(Real::zero, |(d2, _)| sqrt_real(&d2))
        };
        let mut arena = vec![
            ANode {
                kind: ASite::Point {
                    c: pu.clone(),
                    g: weight(&pu),
                },
                parent: None,
            },
            ANode {
                kind: ASite::Atom,
                parent: None,
            },
            ANode {
                kind: ASite::Point {
                    c: pv.clone(),
                    g: weight(&pv),
                },
                parent: None,
            },
        ];
        arena[0].parent = Some(1);
        arena[2].parent = Some(1);
        let f0 = AFunnel {
            sites: vec![0, 1, 2],
            rays: vec![
                ARay {
                    origin: pu.clone(),
                    // Invariant: `away` is None exactly where the end lies in A (or A has no
                    // point, `Atom::nearest`), the case the comment above gives e's normal.
                    dir: self.away(&pu).unwrap_or_else(|| normal.clone()),
                    behind: Sign::Zero,
                },
                ARay {
                    origin: pv.clone(),
                    // Invariant: as for u's ray just above.
                    dir: self.away(&pv).unwrap_or(normal),
                    behind: Sign::Zero,
                },
            ],
        };
        let mut entry: Vec<Option<AFunnel>> = vec![None; nt];
        let mut cut = Vec::new();
        let mut stack = vec![(first, u, v, f0)];
        while let Some((t, u, v, f)) = stack.pop() {
            let tv = self.triangles[t];
            let Some(k) = (0..3).find(|&k| tv[k] as usize == u && tv[(k + 1) % 3] as usize == v)
            else {
                continue;
            };
            let x = tv[(k + 2) % 3] as usize;
            let (f_ux, f_xv) = self.split(&mut arena, &f, x);
            entry[t] = Some(f);
            let nb = tri.neighbors(t);
            for (child, a, b, cf) in [(nb[(k + 1) % 3], x, v, f_xv), (nb[(k + 2) % 3], u, x, f_ux)]
            {
                if child == NONE || child as usize == source {
                    continue;
                }
                if self.beyond_bound(&arena, &cf, a, b) {
                    let source = self.atom.triangle;
                    super::subtree(tri, child as usize, t, |x| x == source, &mut cut);
                } else {
                    stack.push((child as usize, a, b, cf));
                }
            }
        }
        (AtomSegment { arena, entry }, cut)
    }

    fn split(&self, arena: &mut Vec<ANode>, f: &AFunnel, xi: usize) -> (AFunnel, AFunnel) {
        let x = self.points[xi].clone();
        let i = f.locate(&x);
        let parent = f.sites[i];
        let gx = self.value(arena, parent, &x);
        let dir = match &arena[parent as usize].kind {
            ASite::Point { c, .. } => RootPoint::from_rational(&[&x[0] - &c[0], &x[1] - &c[1]]),
            // Invariant: x is beyond the diagonal, so not in A ⊂ t: `away` is Some with a
            // non-zero direction whenever A has a point (`Atom::nearest`).
            ASite::Atom => self
                .away(&x)
                .unwrap_or_else(|| RootPoint::from_rational(&[zero(), zero()])),
        };
        let xs = arena.len() as u32;
        arena.push(ANode {
            kind: ASite::Point {
                c: x.clone(),
                g: gx,
            },
            parent: Some(parent),
        });
        let ((ux_sites, ux_rays), (xv_sites, xv_rays)) =
            super::funnel::split_lists(&f.sites, &f.rays, i, xs, |behind| ARay {
                origin: x.clone(),
                dir: dir.clone(),
                behind,
            });
        (
            AFunnel {
                sites: ux_sites,
                rays: ux_rays,
            },
            AFunnel {
                sites: xv_sites,
                rays: xv_rays,
            },
        )
    }

    /// Every point beyond (a, b) is at δ_A >= bound: each site's value there is at least
    /// `g + dist(c, [a, b])` (a point site) or `dist([a, b], t)` (the atom site, A ⊂ t).
    fn beyond_bound(&self, arena: &[ANode], f: &AFunnel, a: usize, b: usize) -> bool {
        let Some(bound) = &self.bound else {
            return false;
        };
        let bound = Real::from_sqrt_sum(bound);
        let (pa, pb) = (&self.points[a], &self.points[b]);
        f.sites.iter().all(|&s| {
            let lower = match &arena[s as usize].kind {
                ASite::Point { c, g } => {
                    Real::from_sqrt_sum(&dist2_nn(c, &closest_on_segment(c, pa, pb)).sqrt()).add(g)
                }
                ASite::Atom => {
                    let t = &self.atom.t;
                    let d2 = seg_seg_dist2(pa, pb, &t[0], &t[1])
                        .min(seg_seg_dist2(pa, pb, &t[1], &t[2]))
                        .min(seg_seg_dist2(pa, pb, &t[2], &t[0]));
                    Real::from_sqrt_sum(&d2.sqrt())
                }
            };
            lower.sub(&bound).sign() != Sign::Negative
        })
    }

    fn locate(&self, p: &QPoint) -> Option<usize> {
        self.triangles.locate(&self.points, p)
    }

    fn in_t(&self, p: &QPoint) -> bool {
        self.points.contains(self.triangles[self.atom.triangle], p)
    }

    /// The best (value, segment, site) at p in triangle τ over the funnels reaching τ.
    fn best_site(&self, tau: usize, p: &QPoint) -> Option<(Real, usize, u32)> {
        let mut best: Option<(Real, usize, u32)> = None;
        for (s, seg) in self.segments.iter().enumerate() {
            let Some(f) = &seg.entry[tau] else { continue };
            let site = f.sites[f.locate(p)];
            let v = self.value(&seg.arena, site, p);
            if best.as_ref().is_none_or(|b| v < b.0) {
                best = Some((v, s, site));
            }
        }
        best
    }

    /// δ_A(p) exactly, for a rational point of P (`None` outside P).
    pub fn distance(&self, p: &QPoint) -> Option<AtomDistance> {
        let tau = self.locate(p)?;
        self.distance_located(p, tau, self.in_t(p))
    }

    /// δ_A(p) for a rational point p strictly inside triangle τ (precondition, checked in
    /// debug builds only): the same answer as [`AtomField::distance`] without locating p.
    /// Strictly inside τ, `locate` would return τ, and p lies in A's closed triangle iff τ is
    /// it. `None` when τ is not a triangle (or, as `distance`, A has no candidate point).
    pub fn distance_in(&self, p: &QPoint, tau: usize) -> Option<AtomDistance> {
        let tv = *self.triangles.get(tau)?;
        debug_assert!(
            self.points.strictly_inside(tv, p),
            "distance_in: {p:?} not strictly inside triangle {tau}"
        );
        self.distance_located(p, tau, tau == self.atom.triangle)
    }

    /// Euclidean fields: [`AtomField::distance_in`] compared with c (`c2` holds c²), by
    /// [`Atom::side`]: `Inside` iff it answers `Inside`, `Below` iff `Outside(d)` with d < c.
    /// `None` for a geodesic field (and where `distance_in` is `None`).
    pub fn euclidean_side_in(
        &self,
        p: &QPoint,
        tau: usize,
        c2: &super::Bound2,
    ) -> Option<AtomSide> {
        if self.metric != super::Metric::Euclidean {
            return None;
        }
        let tv = *self.triangles.get(tau)?;
        debug_assert!(
            self.points.strictly_inside(tv, p),
            "euclidean_side_in: {p:?} not strictly inside triangle {tau}"
        );
        self.atom.side(p, c2)
    }

    /// Does [`AtomField::distance_in`] answer, at every point strictly inside τ,
    /// `Unreachable`, `AtLeastBound` or `Outside(d)` with `d² >= c2.value`? Exact and
    /// conservative (`false` when unsure):
    /// - τ is A's triangle: `false`;
    /// - geodesic: no funnel of A entered τ (cut at the bound or never reached), so
    ///   `best_site` finds nothing anywhere in τ;
    /// - Euclidean: `distance_in` answers `Outside(√dist(p, A)²)`, and dist(p, A) >=
    ///   dist(τ, A's triangle), the least of the nine rational distances between their edges
    ///   (two triangles of a triangulation: disjoint interiors). Certified double boxes first.
    ///   A without a candidate point (where `nearest` fails) is left undecided.
    pub fn rests_on(&self, tau: usize, c2: &super::Bound2) -> bool {
        if self.metric == super::Metric::Euclidean && self.atom.corners.is_empty() {
            return false;
        }
        self.beyond_on(tau, c2, false)
    }

    /// Is [`AtomField::level_set`]`(τ, c)` certainly `Some` and empty, for `c² = c2.value`?
    /// Never for A's own triangle. Geodesic: no funnel of A entered τ (the pieces come from
    /// τ's entry funnels). Euclidean: dist(τ, A's triangle) > c strictly; every point of the
    /// offset of ∂A by c is within c of A (A is convex, each offset point lies at distance c
    /// along an outward normal of ∂A), so none lies in the closed τ; and the offset, the only
    /// step that may fail, does not depend on τ (it is also built for A's own triangle).
    pub fn level_set_is_empty(&self, tau: usize, c2: &super::Bound2) -> bool {
        self.beyond_on(tau, c2, true)
    }

    /// τ is not A's triangle and, geodesically, no funnel entered τ; in the Euclidean metric
    /// dist(τ, A's triangle)² >= c² (> c² when `strict`).
    fn beyond_on(&self, tau: usize, c2: &super::Bound2, strict: bool) -> bool {
        let Some(tv) = self.triangles.get(tau) else {
            return false;
        };
        if tau == self.atom.triangle {
            return false;
        }
        match self.metric {
            super::Metric::Geodesic => self.segments.iter().all(|s| s.entry[tau].is_none()),
            super::Metric::Euclidean => {
                let here = tv.map(|v| &self.points[v as usize]);
                let a = &self.atom.t;
                let (tb, ab) = (
                    self.points.triangle_box(*tv),
                    self.points.triangle_box(self.triangles[self.atom.triangle]),
                );
                let gap = tb.gap2_lower(&ab);
                if gap > c2.hi || (!strict && gap >= c2.hi) {
                    return true;
                }
                // A's own box (∂A's pieces', `proofs/double-filters.md`) is often far smaller
                // than its triangle's: a gap above c² puts all of τ farther than c from A.
                if self
                    .atom
                    .pieces_f64()
                    .is_some_and(|b| tb.gap2_lower(&b.hull) > c2.hi)
                {
                    return true;
                }
                // The nine edge pairs, each by certified double bounds first (the screen of
                // `DistanceField::beyond_on`), exactly only where they straddle c².
                let f = |q: &QPoint| [enclose_f64(&q[0]), enclose_f64(&q[1])];
                let hf = tv.map(|v| self.points.enc[v as usize]);
                let af = a.each_ref().map(f);
                (0..3).all(|i| {
                    (0..3).all(|j| {
                        let (u, v) = (i, (i + 1) % 3);
                        let (w, z) = (j, (j + 1) % 3);
                        let (lo, hi) =
                            crate::geom::bounds::segment_segment(hf[u], hf[v], af[w], af[z]);
                        if lo > c2.hi {
                            return true;
                        }
                        if hi < c2.lo {
                            return false;
                        }
                        let d2 = seg_seg_dist2(here[u], here[v], &a[w], &a[z]);
                        if strict {
                            *d2.get() > c2.value
                        } else {
                            *d2.get() >= c2.value
                        }
                    })
                })
            }
        }
    }

    /// δ_A at p in triangle τ, given whether p lies in A's closed triangle.
    fn distance_located(&self, p: &QPoint, tau: usize, in_t: bool) -> Option<AtomDistance> {
        if self.metric == super::Metric::Euclidean || in_t {
            let (d2, _) = self.atom.nearest(p)?;
            return Some(if d2.is_zero() {
                AtomDistance::Inside
            } else {
                AtomDistance::Outside(sqrt_real(&d2))
            });
        }
        Some(match self.best_site(tau, p) {
            Some((v, ..))
                if !self.cut[tau]
                    || self
                        .bound
                        .as_ref()
                        .is_none_or(|r| v < Real::from_sqrt_sum(r)) =>
            {
                AtomDistance::Outside(v)
            }
            Some(_) => AtomDistance::AtLeastBound,
            None if self.cut[tau] => AtomDistance::AtLeastBound,
            None => AtomDistance::Unreachable,
        })
    }

    /// A shortest path from p to A: p, its bends (vertices of P) and the point of A where it
    /// ends. `None` outside P or when A is out of reach (or past the bound).
    pub fn shortest_path(&self, p: &QPoint) -> Option<Vec<RootPoint>> {
        let tau = self.locate(p)?;
        let mut path = vec![RootPoint::from_rational(p)];
        if self.metric == super::Metric::Euclidean || self.in_t(p) {
            let (d2, q) = self.atom.nearest(p)?;
            if !d2.is_zero() {
                path.push(q);
            }
            return Some(path);
        }
        let (_, s, mut site) = self.best_site(tau, p)?;
        let arena = &self.segments[s].arena;
        let mut last = p.clone();
        loop {
            match &arena[site as usize].kind {
                ASite::Point { c, .. } => {
                    if *c != last {
                        path.push(RootPoint::from_rational(c));
                        last = c.clone();
                    }
                }
                ASite::Atom => {
                    let (d2, q) = self.atom.nearest(&last)?;
                    if !d2.is_zero() {
                        path.push(q);
                    }
                    break;
                }
            }
            site = arena[site as usize].parent?;
        }
        Some(path)
    }
}

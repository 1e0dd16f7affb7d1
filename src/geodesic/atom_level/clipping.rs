//! Clipping offset pieces to a convex region (`Half`: τ's edges and funnel rays), exactly and
//! behind certified double screens, kept apart from building the pieces.

use super::{arc_box_f64, zero, Dir, EdgeMarks, OPiece, Prov, Pt, RealLevelPiece};
use crate::exact::{Real, Sign, SqrtSum};
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::real_curve::{
    line_circle, orient, RealCircle, RealLine, RealLineCircle, RealPoint,
};

/// A half-plane: the points on side `keep` of the directed line (or on it); `rational` when
/// the line is through two rational points.
pub(super) struct Half {
    pub(super) line: RealLine,
    pub(super) keep: Sign,
    pub(super) rational: Option<(QPoint, QPoint)>,
    /// A funnel ray's line: rational origin, `RootPoint` direction.
    pub(super) ray: Option<(QPoint, RootPoint)>,
    /// On a funnel ray's line (the ray's own half-plane, or an edge of τ along it): the
    /// level set's one crossing of the ray beyond its origin o, namely
    /// o + (c − δ_A(o))·dir/|dir| when c > δ_A(o), with o and dir. Built once per ray and
    /// shared.
    pub(super) canon: Option<(RealPoint, QPoint, RootPoint)>,
}

/// Are two half-planes' lines the same line, structurally (both rational, or a rational one
/// and a ray: decided on the `OneRoot` rung)? `false` when not decided that way.
pub(super) fn same_line(x: &Half, y: &Half) -> bool {
    let rational_ray = |(a, b): &(QPoint, QPoint), (o, r): &(QPoint, RootPoint)| {
        let d = [&b[0] - &a[0], &b[1] - &a[1]];
        crate::exact::predicates::orient2d_rational(a, b, o) == Sign::Zero
            && r.linear(&zero(), &-d[1].clone(), &d[0]).sign() == Sign::Zero
    };
    match (&x.rational, &y.rational, &x.ray, &y.ray) {
        (Some((a, b)), Some((c, d)), _, _) => {
            use crate::exact::predicates::orient2d_rational as o;
            o(a, b, c) == Sign::Zero && o(a, b, d) == Sign::Zero
        }
        (Some(l), None, _, Some(r)) | (None, Some(l), Some(r), _) => rational_ray(l, r),
        _ => false,
    }
}

impl Half {
    /// A cut of a level piece on this line, as the ray's shared crossing when it is that
    /// point. Both sites beside a funnel ray give δ_A(o + t·û) = δ_A(o) + t for t >= 0 (the
    /// ray continues their shortest paths through o), so a cut beyond o on either site's
    /// level set is the crossing: equal in value (proved here exactly, never assumed), and
    /// now the same node, which later stages recognise for free.
    fn canonical(&self, x: RealPoint) -> RealPoint {
        let Some((q, o, dir)) = &self.canon else {
            return x;
        };
        // Certified enclosures apart on an axis: different points, so no snap. Otherwise
        // the exact test below decides (equal points always get here: their enclosures
        // overlap).
        if x.certainly_apart_f64(q) {
            return x;
        }
        let d = RealPoint::from(dir);
        let w = x.minus(&RealPoint::from_rationals(o[0].clone(), o[1].clone()));
        let forward = w[0].mul(&d.x).add(&w[1].mul(&d.y)).sign() == Sign::Positive;
        if forward && x.same_point(q) {
            q.clone()
        } else {
            x
        }
    }

    /// The side of every point of the circle, when the certified enclosures (cached on the
    /// nodes, no refinement) decide it: the value at c + r·e, |e| = 1, is
    /// ±(cross(d, c − p) + r·cross(d, e)) with |cross(d, e)| <= |d|, so its sign is the sign of
    /// ±cross(d, c − p) wherever |cross(d, c − p)| > r·|d|. `None` when unsure.
    pub(super) fn circle_side_f64(&self, circle: &RealCircle) -> Option<Sign> {
        let e = |r: &Real| r.enclose_cached_f64();
        let c = circle.center();
        self.side_within_f64((e(&c.x), e(&c.y)), e(circle.radius()))
    }

    /// The side of every point of the ccw arc from a to b, when the certified cached
    /// enclosures decide it and the arc spans at most π (`half`, or cross(a − c, b − c)
    /// certainly > 0). Such an arc lies in the disc with diameter ab: each of its points sees
    /// ab at an inscribed angle π − φ/2 >= π/2. So the value there differs from the value at
    /// M = (a + b)/2 by at most |ab|/2 · |d|. `None` when unsure.
    pub(super) fn arc_side_f64(
        &self,
        circle: &RealCircle,
        a: &RealPoint,
        b: &RealPoint,
        half: bool,
    ) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let e = |r: &Real| r.enclose_cached_f64();
        let (ax, ay, bx, by) = (e(&a.x), e(&a.y), e(&b.x), e(&b.y));
        if !half {
            let c = circle.center();
            let (cx, cy) = (e(&c.x), e(&c.y));
            let turn = iv::sub(
                iv::mul(iv::sub(ax, cx), iv::sub(by, cy)),
                iv::mul(iv::sub(ay, cy), iv::sub(bx, cx)),
            );
            if turn.0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
        }
        let mid = |u, w| iv::mul(iv::add(u, w), (0.5, 0.5));
        let (mx, my) = (mid(ax, bx), mid(ay, by));
        let (hx, hy) = (iv::sub(bx, ax), iv::sub(by, ay));
        let half_chord = iv::mul(
            iv::sqrt(iv::add(iv::mul(hx, hx), iv::mul(hy, hy))),
            (0.5, 0.5),
        );
        self.side_within_f64((mx, my), half_chord)
    }

    /// The side of every point of the box `b` when the certified enclosures decide it: the
    /// box lies within half its diagonal of its centre.
    pub(super) fn box_side_f64(&self, b: &[(f64, f64); 2]) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let mid = |(l, h): (f64, f64)| iv::mul(iv::add((l, l), (h, h)), (0.5, 0.5));
        let half = |(l, h): (f64, f64)| iv::mul(iv::sub((h, h), (l, l)), (0.5, 0.5));
        let (hx, hy) = (half(b[0]), half(b[1]));
        let reach = iv::sqrt(iv::add(iv::mul(hx, hx), iv::mul(hy, hy)));
        self.side_within_f64((mid(b[0]), mid(b[1])), reach)
    }

    /// The side of every point within distance `reach` of the enclosed point m, when the
    /// certified enclosures decide it: |v(x) − v(m)| <= |x − m|·|d|.
    fn side_within_f64(&self, m: ((f64, f64), (f64, f64)), reach: (f64, f64)) -> Option<Sign> {
        use crate::exact::oneroot::iv;
        let e = |r: &Real| r.enclose_cached_f64();
        let d = self.line.direction();
        let (dx, dy) = (e(&d[0]), e(&d[1]));
        let p = self.line.p();
        let (wx, wy) = (iv::sub(m.0, e(&p.x)), iv::sub(m.1, e(&p.y)));
        let v = iv::sub(iv::mul(dx, wy), iv::mul(dy, wx));
        let v = if self.keep == Sign::Negative {
            (-v.1, -v.0)
        } else {
            v
        };
        let len = iv::sqrt(iv::add(iv::mul(dx, dx), iv::mul(dy, dy)));
        let reach = iv::mul(reach, len).1;
        if !reach.is_finite() {
            return None;
        }
        if v.0 > reach {
            Some(Sign::Positive)
        } else if v.1 < -reach {
            Some(Sign::Negative)
        } else {
            None
        }
    }

    pub(super) fn value(&self, x: &RealPoint) -> Real {
        let d = self.line.direction();
        let w = x.minus(self.line.p());
        let v = d[0].mul(&w[1]).sub(&d[1].mul(&w[0]));
        if self.keep == Sign::Negative {
            v.neg()
        } else {
            v
        }
    }

    /// The sign of the value at x when the certified cached enclosures decide it.
    pub(super) fn value_sign_f64(&self, x: &RealPoint) -> Option<Sign> {
        let e = |r: &Real| r.enclose_cached_f64();
        self.side_within_f64((e(&x.x), e(&x.y)), (0.0, 0.0))
    }

    /// Is the point structurally on this (the k-th of `hs`) line?
    fn known_on(&self, k: usize, pt: &Pt, hs: &[Half]) -> bool {
        // Certainly off the line (value ≠ 0): not on it, whatever the provenance says
        // (a structural claim is only made for points on the line).
        if self.value_sign_f64(&pt.p).is_some() {
            return false;
        }
        // The ray's shared crossing lies on its line by construction.
        if self
            .canon
            .as_ref()
            .is_some_and(|(q, _, _)| pt.p.same_nodes(q))
        {
            return true;
        }
        match &pt.prov {
            Prov::Cut(j) => *j == k || hs.get(*j).is_some_and(|h| same_line(h, self)),
            Prov::Offset { base, dir } => {
                // This line as a rational line: itself, or a rational half-plane's line it
                // coincides with (a ray along an edge).
                let rational = self.rational.as_ref().or_else(|| {
                    hs.iter()
                        .find(|h| h.rational.is_some() && same_line(h, self))
                        .and_then(|h| h.rational.as_ref())
                });
                let Some((a, b)) = rational else {
                    return false;
                };
                let d = [&b[0] - &a[0], &b[1] - &a[1]];
                base.orient(a, b) == Sign::Zero
                    && match dir {
                        Dir::Vector(v) => &d[0] * &v[1] - &d[1] * &v[0] == zero(),
                        // cross(d, base − c) = d_x (y − c_y) − d_y (x − c_x).
                        Dir::Radial(c) => {
                            let k0 = &d[1] * &c[0] - &d[0] * &c[1];
                            base.linear(&k0, &-d[1].clone(), &d[0]).sign() == Sign::Zero
                        }
                    }
            }
            Prov::None => false,
        }
    }

    fn side(&self, k: usize, pt: &Pt, hs: &[Half]) -> Sign {
        if let Some(s) = self.value_sign_f64(&pt.p) {
            return s;
        }
        if self.known_on(k, pt, hs) {
            Sign::Zero
        } else {
            self.value(&pt.p).sign()
        }
    }
}

/// The edges of τ (the first three of `hs`) that pt is structurally on.
fn edge_marks(pt: &Pt, hs: &[Half]) -> u8 {
    (0..hs.len().min(3))
        .filter(|&k| hs[k].known_on(k, pt, hs))
        .fold(0, |m, k| m | (1 << k))
}

fn clip_segment(a: Pt, b: Pt, hs: &[Half]) -> Option<(RealLevelPiece, EdgeMarks)> {
    // Cuts are computed from the whole piece, whatever was cut before: one line's cut of one
    // piece is then one formula, in every triangle that clips it (`Real::same_form`).
    let (a0, b0) = (a.p.clone(), b.p.clone());
    let (mut a, mut b) = (a, b);
    for (k, h) in hs.iter().enumerate() {
        let (sa, sb) = (h.side(k, &a, hs), h.side(k, &b, hs));
        if sa != Sign::Negative && sb != Sign::Negative {
            continue;
        }
        if sa != Sign::Positive && sb != Sign::Positive {
            return None;
        }
        // One end strictly inside, the other strictly outside: the line is not parallel
        // to the piece; cut at a0 + t·(b0 − a0), t = f(a0)/(f(a0) − f(b0)).
        let (fa, fb) = (h.value(&a0), h.value(&b0));
        let t = fa.div(&fa.sub(&fb)).ok()?;
        let x = Pt {
            p: h.canonical(a0.offset(&t, &b0.minus(&a0))),
            prov: Prov::Cut(k),
        };
        if sa == Sign::Negative {
            a = x;
        } else {
            b = x;
        }
    }
    let marks = [edge_marks(&a, hs), edge_marks(&b, hs)];
    Some((RealLevelPiece::Segment(a.p, b.p), marks))
}

/// Is m strictly inside the ccw arc from a to b (a ≠ b) around c (Real points)? `half`: b is
/// known to be a's antipode (no zero test needed for that).
pub(super) fn real_ccw_between(
    c: &RealPoint,
    a: &RealPoint,
    m: &RealPoint,
    b: &RealPoint,
    half: bool,
) -> bool {
    let o = |x: &RealPoint, y: &RealPoint| orient(c, x, y);
    let ab = if half { Sign::Zero } else { o(a, b) };
    match ab {
        Sign::Positive => o(a, m) == Sign::Positive && o(m, b) == Sign::Positive,
        Sign::Negative => o(b, m) == Sign::Negative || o(m, a) == Sign::Negative,
        Sign::Zero => o(a, m) == Sign::Positive,
    }
}

/// The point of the circle halfway along the ccw arc from a to b (`half`: b is a's antipode).
pub(super) fn real_mid_arc(
    circle: &RealCircle,
    a: &RealPoint,
    b: &RealPoint,
    half: bool,
) -> Option<RealPoint> {
    let c = circle.center();
    let (u, v) = (a.minus(c), b.minus(c));
    let turn = if half {
        Sign::Zero
    } else {
        u[0].mul(&v[1]).sub(&u[1].mul(&v[0])).sign()
    };
    let dir = match turn {
        Sign::Positive => [u[0].add(&v[0]), u[1].add(&v[1])],
        Sign::Negative => [u[0].add(&v[0]).neg(), u[1].add(&v[1]).neg()],
        Sign::Zero => [u[1].neg(), u[0].clone()],
    };
    let len = dir[0].mul(&dir[0]).add(&dir[1].mul(&dir[1])).sqrt().ok()?;
    let k = circle.radius().div(&len).ok()?;
    Some(c.offset(&k, &dir))
}

/// The second point where the line through e (a point of the circle) meets the circle:
/// `2·foot − e`, foot the projection of the centre on the line.
fn other_crossing(line: &RealLine, circle: &RealCircle, e: &RealPoint) -> Option<RealPoint> {
    let d = line.direction();
    let w = circle.center().minus(line.p());
    let len2 = d[0].mul(&d[0]).add(&d[1].mul(&d[1]));
    let t = w[0].mul(&d[0]).add(&w[1].mul(&d[1])).div(&len2).ok()?;
    let foot = line.p().offset(&t, d);
    Some(RealPoint::new(
        foot.x.add(&foot.x).sub(&e.x),
        foot.y.add(&foot.y).sub(&e.y),
    ))
}

pub(super) fn clip_arc(
    circle: RealCircle,
    centre_root: &RootPoint,
    start: Pt,
    end: Pt,
    full: bool,
    hs: &[Half],
) -> Vec<(RealLevelPiece, EdgeMarks)> {
    let (start_p, end_p) = (start.p.clone(), end.p.clone());
    let mut arcs = vec![(start, end, false)];
    if full {
        // A full circle: two half circles.
        let c = circle.center().clone();
        let r = circle.radius().clone();
        let e = Pt {
            p: c.offset(&r, &[Real::one(), Real::zero()]),
            prov: Prov::None,
        };
        let w = Pt {
            p: c.offset(&r, &[Real::from_integer(-1), Real::zero()]),
            prov: Prov::None,
        };
        arcs = vec![(e.clone(), w.clone(), true), (w, e, true)];
    }
    // Every later sub-arc lies in the whole arc's box.
    let whole = arc_box_f64(&circle, &start_p, &end_p);
    for (k, h) in hs.iter().enumerate() {
        if arcs.is_empty() {
            break;
        }
        // The whole circle (or the whole arc's box) certainly on one side of h's line:
        // nothing is cut, and each arc's midpoint has that side, so the arcs all stay or all
        // go (the exact steps below would find no meet and decide the same;
        // `proofs/double-filters.md`).
        let side = h
            .circle_side_f64(&circle)
            .or_else(|| whole.as_ref().and_then(|b| h.box_side_f64(b)));
        match side {
            Some(Sign::Positive) => continue,
            Some(_) => {
                arcs.clear();
                break;
            }
            None => {}
        }
        let mut next = Vec::new();
        // A line through the centre cuts the circle at antipodal points: known, not tested.
        // Structurally: a rational line through the centre, a ray from it, or a ray from x
        // towards its projection on A when that projection is the centre (a corner of A).
        let through_centre = h
            .rational
            .as_ref()
            .is_some_and(|(p, q)| centre_root.orient(p, q) == Sign::Zero)
            || h.ray.as_ref().is_some_and(|(o, r)| {
                let behind = RootPoint {
                    ax: SqrtSum::from_rational(o[0].clone()) - &r.ax,
                    ay: SqrtSum::from_rational(o[1].clone()) - &r.ay,
                    bx: -&r.bx,
                    by: -&r.by,
                    gamma: r.gamma.clone(),
                };
                centre_root.same_point(&RootPoint::from_rational(o))
                    || centre_root.same_point(&behind)
            });
        for (a, b, half) in arcs {
            // The arc certainly on one side of the line: uncut, it stays or goes whole (the
            // exact steps would decide the same; `proofs/double-filters.md`).
            match h.arc_side_f64(&circle, &a.p, &b.p, half) {
                Some(Sign::Positive) => {
                    next.push((a, b, half));
                    continue;
                }
                Some(_) => continue,
                None => {}
            }
            let (a_on, b_on) = (h.known_on(k, &a, hs), h.known_on(k, &b, hs));
            let mut cuts: Vec<RealPoint> = match (a_on, b_on) {
                (true, true) => Vec::new(),
                (true, false) => other_crossing(&h.line, &circle, &a.p).into_iter().collect(),
                (false, true) => other_crossing(&h.line, &circle, &b.p).into_iter().collect(),
                (false, false) => match line_circle(&h.line, &circle) {
                    RealLineCircle::TwoIntersects(x, y) => vec![x, y],
                    RealLineCircle::Tangent(x) | RealLineCircle::OneIntersect(x) => vec![x],
                    RealLineCircle::NoIntersect => vec![],
                },
            };
            if through_centre && (a_on != b_on) {
                // The other crossing is the antipode of the end on the line: strictly inside
                // the arc iff the arc spans more than π.
                let more_than_half = !half && orient(circle.center(), &a.p, &b.p) == Sign::Negative;
                if !more_than_half {
                    cuts.clear();
                }
            } else {
                // A cut whose certified box misses the arc's box is no point of the arc
                // (`proofs/double-filters.md`); the others are placed exactly.
                let arc_box = arc_box_f64(&circle, &a.p, &b.p);
                let apart = |x: &RealPoint| {
                    let xb = [x.x.enclose_cached_f64(), x.y.enclose_cached_f64()];
                    arc_box.is_some_and(|bx| (0..2).any(|k| xb[k].1 < bx[k].0 || bx[k].1 < xb[k].0))
                };
                cuts.retain(|x| {
                    !apart(x) && real_ccw_between(circle.center(), &a.p, x, &b.p, half)
                });
            }
            if cuts.len() == 2 {
                let first = if through_centre {
                    // Antipodal: the first met from a is the one within π of a.
                    orient(circle.center(), &a.p, &cuts[0]) == Sign::Positive
                } else {
                    real_ccw_between(circle.center(), &a.p, &cuts[0], &cuts[1], false)
                };
                if !first {
                    cuts.swap(0, 1);
                }
            }
            let n_cuts = cuts.len();
            let mut ends = vec![a];
            ends.extend(cuts.into_iter().map(|p| Pt {
                p: h.canonical(p),
                prov: Prov::Cut(k),
            }));
            ends.push(b);
            for (i, w) in ends.windows(2).enumerate() {
                // Halves: an uncut half stays one; between two antipodal cuts; from an end on
                // a line through the centre to the other crossing.
                let half = (half && n_cuts == 0)
                    || (through_centre && n_cuts == 2 && i == 1)
                    || (through_centre && n_cuts == 1 && ((a_on && i == 0) || (b_on && i == 1)));
                let Some(m) = real_mid_arc(&circle, &w[0].p, &w[1].p, half) else {
                    continue;
                };
                if h.value(&m).sign() == Sign::Positive {
                    next.push((w[0].clone(), w[1].clone(), half));
                }
            }
        }
        arcs = next;
    }
    arcs.into_iter()
        .map(|(start, end, _)| {
            let marks = [edge_marks(&start, hs), edge_marks(&end, hs)];
            let arc = RealLevelPiece::Arc {
                circle: circle.clone(),
                start: start.p,
                end: end.p,
            };
            (arc, marks)
        })
        .collect()
}

pub(super) fn clip(piece: &OPiece, hs: &[Half]) -> Vec<(RealLevelPiece, EdgeMarks)> {
    match piece {
        OPiece::Segment(a, b) => clip_segment(a.clone(), b.clone(), hs).into_iter().collect(),
        OPiece::Arc {
            circle,
            centre,
            start,
            end,
            full,
        } => clip_arc(
            circle.clone(),
            centre,
            start.clone(),
            end.clone(),
            *full,
            hs,
        ),
    }
}

/// The half-plane left of a → b. Its line runs from the lexicographically smaller end, so the
/// two triangles beside an edge build the same line and cut pieces by the same formulas.
pub(super) fn rational_half(a: &QPoint, b: &QPoint) -> Option<Half> {
    let (keep, a, b) = if a <= b {
        (Sign::Positive, a, b)
    } else {
        (Sign::Negative, b, a)
    };
    Some(Half {
        line: RealLine::new(
            RealPoint::from_rationals(a[0].clone(), a[1].clone()),
            RealPoint::from_rationals(b[0].clone(), b[1].clone()),
        )
        .ok()?,
        keep,
        rational: Some((a.clone(), b.clone())),
        ray: None,
        canon: None,
    })
}

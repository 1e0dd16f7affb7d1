//! ∂A walked piece by piece (`Atom::boundary`: candidate gaps tested once, straight runs
//! merged), and the exact curve probes it uses, kept apart from offsetting and clipping.

use super::{same_curve, zero, BPiece};
use crate::exact::{Rational, Sign, SqrtSum};
use crate::geodesic::atom::{line_value, Atom, Curve, K1Line};
use crate::geom::arc::orient as orient_root;
use crate::geom::curve::{QPoint, RootPoint};

/// The sign of `n·x − k` inside A, for a line curve (t's edges: their left normal points into
/// t; level lines: the sublevel side is `n·x <= k`).
pub(super) fn inside_sign(owner: Option<usize>) -> Sign {
    if owner.is_none() {
        Sign::Positive
    } else {
        Sign::Negative
    }
}

fn on_curve(curve: &Curve, q: &RootPoint) -> bool {
    match curve {
        Curve::Line(l) => line_value(l, q).sign() == Sign::Zero,
        Curve::Circle(c) => q.side_of_circle(c) == Sign::Zero,
    }
}

/// Counter-clockwise angular order around the rational centre c.
fn angle_cmp(c: &QPoint, a: &RootPoint, b: &RootPoint) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    let half = |q: &RootPoint| -> u8 {
        match q.y().cmp_rational(&c[1]) {
            Ordering::Greater => 0,
            Ordering::Equal if q.x().cmp_rational(&c[0]) == Ordering::Greater => 0,
            _ => 1,
        }
    };
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    match orient_root(&RootPoint::from_rational(c), a, b) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    }
}

/// Is m strictly inside the counter-clockwise arc from a to b around c (a = b: the circle
/// minus a)?
fn ccw_between(c: &RootPoint, a: &RootPoint, m: &RootPoint, b: &RootPoint) -> bool {
    let o = |x: &RootPoint, y: &RootPoint| orient_root(c, x, y);
    if a.same_point(b) {
        return !m.same_point(a);
    }
    match o(a, b) {
        Sign::Positive => o(a, m) == Sign::Positive && o(m, b) == Sign::Positive,
        Sign::Negative => o(b, m) == Sign::Negative || o(m, a) == Sign::Negative,
        Sign::Zero => o(a, m) == Sign::Positive,
    }
}

/// A point with K1 coordinates strictly inside the ccw arc from a to b of the circle.
fn point_on_arc(
    circle: &crate::geom::curve::Circle,
    a: &RootPoint,
    b: &RootPoint,
    full: bool,
) -> Option<RootPoint> {
    let c = &circle.center;
    let (cx, cy) = (
        crate::exact::rational::to_f64_approx(&c[0]),
        crate::exact::rational::to_f64_approx(&c[1]),
    );
    let ang = |p: &RootPoint| (p.y().to_f64_approx() - cy).atan2(p.x().to_f64_approx() - cx);
    let (ta, tb) = (ang(a), ang(b));
    let mut span = tb - ta;
    while span <= 0.0 {
        span += std::f64::consts::TAU;
    }
    if full || a.same_point(b) {
        span = std::f64::consts::TAU;
    }
    let croot = RootPoint::from_rational(c);
    for frac in [0.5, 0.25, 0.75, 0.1, 0.9] {
        let mut th = ta + span * frac;
        while th > std::f64::consts::PI {
            th -= std::f64::consts::TAU;
        }
        // A rational unit vector near angle th: ((1 − s²), 2s)/(1 + s²) with s = tan(th/2).
        let u: [Rational; 2] = if (th.abs() - std::f64::consts::PI).abs() < 1e-9 {
            [Rational::from_integer((-1).into()), zero()]
        } else {
            let s = crate::exact::rational::from_f64_exact((th / 2.0).tan())?;
            let one = Rational::from_integer(1.into());
            let den = &one + &s * &s;
            [(&one - &s * &s) / &den, (&s + &s) / &den]
        };
        let m = RootPoint::from_k1(
            SqrtSum::from_rational(c[0].clone()) + circle.radius.mul_rational(&u[0]),
            SqrtSum::from_rational(c[1].clone()) + circle.radius.mul_rational(&u[1]),
        );
        if full || ccw_between(&croot, a, &m, b) {
            return Some(m);
        }
    }
    None
}

/// A point with K1 coordinates strictly between a and b on the line (parameters sa < sb of
/// `d·x`, d the line's direction with |d| = |n|).
fn point_on_line(l: &K1Line, d: &QPoint, a: &RootPoint, b: &RootPoint) -> Option<RootPoint> {
    let (sa, sb) = (
        a.linear(&zero(), &d[0], &d[1]),
        b.linear(&zero(), &d[0], &d[1]),
    );
    let (fa, fb) = (sa.to_f64_approx(), sb.to_f64_approx());
    let n2 = &l.n[0] * &l.n[0] + &l.n[1] * &l.n[1];
    for frac in [0.5, 0.25, 0.75, 0.1, 0.9] {
        let s = crate::exact::rational::from_f64_exact(fa + (fb - fa) * frac)?;
        if sa.cmp_rational(&s) != std::cmp::Ordering::Less
            || sb.cmp_rational(&s) != std::cmp::Ordering::Greater
        {
            continue;
        }
        // x(s) = (k n + s d)/|n|²: on the line, with d·x(s) = s.
        let inv = n2.recip();
        return Some(RootPoint::from_k1(
            (l.k.mul_rational(&l.n[0]) + SqrtSum::from_rational(&s * &d[0])).mul_rational(&inv),
            (l.k.mul_rational(&l.n[1]) + SqrtSum::from_rational(&s * &d[1])).mul_rational(&inv),
        ));
    }
    None
}

impl Atom {
    fn on_boundary_via(&self, ci: usize, q: &RootPoint) -> bool {
        self.contains(q)
            && match self.owners[ci] {
                None => true,
                Some(k) => self.constraints[k].side(q) == Sign::Zero,
            }
    }

    /// ∂A as pieces in counter-clockwise order, each starting where the previous one ends;
    /// `None` if a test point could not be placed (a gap too small for doubles to locate).
    /// Walked once per atom.
    pub(in crate::geodesic) fn boundary(&self) -> Option<Vec<BPiece>> {
        self.walked.get_or_init(|| self.walk_boundary()).clone()
    }

    fn walk_boundary(&self) -> Option<Vec<BPiece>> {
        let mut breaks: Vec<RootPoint> = Vec::new();
        for q in &self.corners {
            let on = (0..self.curves.len())
                .any(|ci| on_curve(&self.curves[ci], q) && self.on_boundary_via(ci, q));
            if on && !breaks.iter().any(|b| b.same_point(q)) {
                breaks.push(q.clone());
            }
        }
        let mut pieces = Vec::new();
        for (ci, curve) in self.curves.iter().enumerate() {
            // One curve can support several constraints' or funnels' level sets (a vertex
            // site reached through two edges of τ): walk it once.
            if self.curves[..ci].iter().any(|c| same_curve(c, curve)) {
                continue;
            }
            let mut on: Vec<RootPoint> = breaks
                .iter()
                .filter(|q| on_curve(curve, q))
                .cloned()
                .collect();
            match curve {
                Curve::Line(l) => {
                    if on.len() < 2 {
                        continue;
                    }
                    let sign = if inside_sign(self.owners[ci]) == Sign::Positive {
                        1
                    } else {
                        -1
                    };
                    let d = [
                        &l.n[1] * Rational::from_integer(sign.into()),
                        -&l.n[0] * Rational::from_integer(sign.into()),
                    ];
                    on.sort_by(|a, b| {
                        a.linear(&zero(), &d[0], &d[1])
                            .cmp_exact(&b.linear(&zero(), &d[0], &d[1]))
                    });
                    for w in on.windows(2) {
                        let m = point_on_line(l, &d, &w[0], &w[1])?;
                        if self.on_boundary_via(ci, &m) {
                            pieces.push(BPiece {
                                curve: ci,
                                from: w[0].clone(),
                                to: w[1].clone(),
                                full: false,
                            });
                        }
                    }
                }
                Curve::Circle(c) => {
                    if on.is_empty() {
                        let m = point_on_arc(
                            c,
                            &RootPoint::from_rational(&c.center),
                            &RootPoint::from_rational(&c.center),
                            true,
                        )?;
                        if self.on_boundary_via(ci, &m) {
                            pieces.push(BPiece {
                                curve: ci,
                                from: m.clone(),
                                to: m,
                                full: true,
                            });
                        }
                        continue;
                    }
                    on.sort_by(|a, b| angle_cmp(&c.center, a, b));
                    for k in 0..on.len() {
                        let (a, b) = (&on[k], &on[(k + 1) % on.len()]);
                        let m = point_on_arc(c, a, b, false)?;
                        if self.on_boundary_via(ci, &m) {
                            pieces.push(BPiece {
                                curve: ci,
                                from: a.clone(),
                                to: b.clone(),
                                full: false,
                            });
                        }
                    }
                }
            }
        }
        // Chain them: each piece starts where the previous one ends.
        if pieces.iter().any(|p| p.full) {
            return Some(pieces.into_iter().filter(|p| p.full).take(1).collect());
        }
        let mut chain = Vec::new();
        let mut left = pieces;
        let Some(first) = left.pop() else {
            return Some(chain);
        };
        chain.push(first);
        while !left.is_empty() {
            let end = chain.last()?.to.clone();
            let i = left.iter().position(|p| p.from.same_point(&end))?;
            chain.push(left.swap_remove(i));
        }
        if !chain.first()?.from.same_point(&chain.last()?.to) {
            return None;
        }
        Some(self.merge_collinear(chain))
    }

    /// Consecutive pieces along one line are one piece: a break of ∂A where the boundary
    /// runs straight on (a corner of A elsewhere on that line) splits nothing. Two atoms
    /// with one offset line then give the same segment, not two differently split ones
    /// whose meets with a third curve are equal points in different forms (zeros the tower
    /// would have to prove).
    fn merge_collinear(&self, chain: Vec<BPiece>) -> Vec<BPiece> {
        let line = |p: &BPiece| matches!(self.curves[p.curve], Curve::Line(_));
        let mut out: Vec<BPiece> = Vec::with_capacity(chain.len());
        for p in chain {
            match out.last_mut() {
                Some(last) if last.curve == p.curve && line(&p) => last.to = p.to,
                _ => out.push(p),
            }
        }
        // The cycle's seam: the last piece may continue the first.
        if out.len() > 2 && out[0].curve == out[out.len() - 1].curve && line(&out[0]) {
            if let Some(last) = out.pop() {
                out[0].from = last.from;
            }
        }
        out
    }
}

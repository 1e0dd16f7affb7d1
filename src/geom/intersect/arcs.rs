//! Lines, segments and arcs against arcs: the circle meets of [`super::circles`] filtered by
//! the exact on-arc test ([`Arc::place_on_circle`]), each common point a [`Hit`] with its
//! [`Place`] on both curves, overlapping pieces of arcs on one circle, and an arc's
//! [`vertical_crossings`]. Outcomes are enums (`NoIntersect`, `Tangent`, `OneIntersect`,
//! `TwoIntersects`, `Overlapping`); degenerate cases are variants, never approximations.

use super::circles::{circle_circle, line_circle, segment_circle, CircleCircle, LineCircle};
use crate::exact::{OneRoot, Rational, Sign, SqrtSum};
use crate::geom::arc::{cmp_from, Arc, Place};
use crate::geom::curve::{QPoint, RootPoint};
use crate::geom::Orientation;
use std::cmp::Ordering;

/// A common point of two curves, with where it lies on each (so that arcs meeting exactly
/// at an endpoint are told apart from crossings in their interiors).
#[derive(Clone, Debug)]
pub struct Hit {
    pub point: RootPoint,
    /// On the first argument of the intersection routine.
    pub on_first: Place,
    /// On the second argument.
    pub on_second: Place,
}

/// How a line or segment meets an arc.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum LineArc {
    NoIntersect,
    /// The line is tangent to the circle at a point of the arc.
    Tangent(Hit),
    /// The line crosses the circle, and exactly one crossing is on the arc (and segment).
    OneIntersect(Hit),
    /// Two crossings on the arc (and segment), ordered along the direction p → q.
    TwoIntersects(Hit, Hit),
}

/// A connected piece of the common part of two arcs on the same circle.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum Overlap {
    /// A sub-arc of positive length (or the full circle), in the first arc's orientation.
    Arc(Arc),
    /// An isolated common point: the arcs touch end to end there.
    Point(RootPoint),
}

/// How two arcs meet.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // short-lived results, matched at once
pub enum ArcArc {
    NoIntersect,
    /// The circles are tangent (internally or externally) at a point of both arcs.
    Tangent(Hit),
    /// The circles cross twice and exactly one crossing is on both arcs.
    OneIntersect(Hit),
    /// Both crossings are on both arcs; the first is left of the line from the first centre
    /// to the second (as in [`circle_circle`]).
    TwoIntersects(Hit, Hit),
    /// The arcs lie on the same circle and share these pieces (at most two), in order along
    /// the first arc. Never empty: disjoint arcs of one circle are `NoIntersect`.
    Overlapping(Vec<Overlap>),
}

/// The arc's points on the vertical line x = c: their y-values, ascending.
pub fn vertical_crossings(arc: &Arc, c: &Rational) -> Vec<OneRoot> {
    let circle = arc.circle();
    let dx = c - &circle.center[0];
    let h = &circle.radius * &circle.radius - SqrtSum::from_rational(&dx * &dx);
    let x = SqrtSum::from_rational(c.clone());
    let cy = SqrtSum::from_rational(circle.center[1].clone());
    let candidates = match h.sign() {
        Sign::Negative => Vec::new(),
        Sign::Zero => vec![RootPoint::from_k1(x, cy)],
        // Lower first: (c, cy − √h), then (c, cy + √h).
        Sign::Positive => [-1, 1]
            .into_iter()
            .map(|s| RootPoint {
                ax: x.clone(),
                ay: cy.clone(),
                bx: SqrtSum::zero(),
                by: SqrtSum::from_integer(s),
                gamma: h.clone(),
            })
            .collect(),
    };
    candidates
        .into_iter()
        .filter(|p| arc.place_on_circle(p).is_some())
        .map(|p| p.y())
        .collect()
}

/// Where a point of the line p → q lies on the segment [p, q].
fn place_on_segment(p: &QPoint, q: &QPoint, x: &RootPoint) -> Place {
    if x.same_point(&RootPoint::from_rational(p)) {
        Place::Start
    } else if x.same_point(&RootPoint::from_rational(q)) {
        Place::End
    } else {
        Place::Interior
    }
}

fn filter_line(lc: LineCircle, arc: &Arc, place: impl Fn(&RootPoint) -> Place) -> LineArc {
    let hit = |x: RootPoint| {
        arc.place_on_circle(&x).map(|on_second| Hit {
            on_first: place(&x),
            on_second,
            point: x,
        })
    };
    match lc {
        LineCircle::NoIntersect => LineArc::NoIntersect,
        LineCircle::Tangent(x) => hit(x).map_or(LineArc::NoIntersect, LineArc::Tangent),
        LineCircle::OneIntersect(x) => hit(x).map_or(LineArc::NoIntersect, LineArc::OneIntersect),
        LineCircle::TwoIntersects(a, b) => match (hit(a), hit(b)) {
            (Some(a), Some(b)) => LineArc::TwoIntersects(a, b),
            (Some(x), None) | (None, Some(x)) => LineArc::OneIntersect(x),
            (None, None) => LineArc::NoIntersect,
        },
    }
}

/// The infinite line through p and q (p ≠ q; otherwise `NoIntersect`) against an arc. Places
/// on the line are always `Interior`.
pub fn line_arc(p: &QPoint, q: &QPoint, arc: &Arc) -> LineArc {
    filter_line(line_circle(p, q, arc.circle()), arc, |_| Place::Interior)
}

/// The closed segment [p, q] (p ≠ q; otherwise `NoIntersect`) against an arc. A hit at p is
/// at the segment's `Start`, at q at its `End`.
pub fn segment_arc(p: &QPoint, q: &QPoint, arc: &Arc) -> LineArc {
    filter_line(segment_circle(p, q, arc.circle()), arc, |x| {
        place_on_segment(p, q, x)
    })
}

/// Two arcs.
pub fn arc_arc(a: &Arc, b: &Arc) -> ArcArc {
    let hit = |x: RootPoint| {
        let on_first = a.place_on_circle(&x)?;
        let on_second = b.place_on_circle(&x)?;
        Some(Hit {
            point: x,
            on_first,
            on_second,
        })
    };
    match circle_circle(a.circle(), b.circle()) {
        CircleCircle::NoIntersect => ArcArc::NoIntersect,
        CircleCircle::Tangent(x) => hit(x).map_or(ArcArc::NoIntersect, ArcArc::Tangent),
        CircleCircle::TwoIntersects(x, y) => match (hit(x), hit(y)) {
            (Some(x), Some(y)) => ArcArc::TwoIntersects(x, y),
            (Some(x), None) | (None, Some(x)) => ArcArc::OneIntersect(x),
            (None, None) => ArcArc::NoIntersect,
        },
        CircleCircle::Overlapping => {
            let pieces = common_pieces(a, b);
            if pieces.is_empty() {
                ArcArc::NoIntersect
            } else {
                ArcArc::Overlapping(pieces)
            }
        }
    }
}

/// The common part of two arcs of one circle, in order along `a`, in `a`'s orientation.
fn common_pieces(a: &Arc, b: &Arc) -> Vec<Overlap> {
    let orient_like_a = |x: Arc| {
        if x.orientation() == a.orientation() {
            x
        } else {
            x.reversed()
        }
    };
    if a.is_full() && b.is_full() {
        return vec![Overlap::Arc(a.clone())];
    }
    if a.is_full() {
        return vec![Overlap::Arc(orient_like_a(b.clone()))];
    }
    if b.is_full() {
        return vec![Overlap::Arc(a.clone())];
    }
    let (s1, e1) = a.ccw_ends();
    let (s2, e2) = b.ccw_ends();
    // Positions counter-clockwise from s1: A = [0, pos e1], B = [pos s2, pos e2], wrapping
    // past s1 when pos s2 > pos e2 (they differ: b is not full).
    let cmp = |p: &RootPoint, q: &RootPoint| cmp_from(s1, p, q, Orientation::Ccw);
    // The earlier of e1 and e2: where a piece starting in both arcs leaves one of them.
    let first_end = || -> RootPoint {
        if cmp(e1, e2) == Ordering::Less {
            e1.clone()
        } else {
            e2.clone()
        }
    };
    let piece = |from: &RootPoint, to: RootPoint| {
        if from.same_point(&to) {
            Overlap::Point(to)
        } else {
            Overlap::Arc(Arc::on_circle(
                a.circle().clone(),
                from.clone(),
                to,
                Orientation::Ccw,
            ))
        }
    };
    let mut pieces = Vec::new();
    if cmp(s2, e2) == Ordering::Less {
        // No wrap: [pos s2, min(pos e1, pos e2)] when pos s2 <= pos e1.
        if cmp(s2, e1) != Ordering::Greater {
            pieces.push(piece(s2, first_end()));
        }
    } else {
        // Wrap: B = [pos s2, 2π) ∪ [0, pos e2]. A meets the second part in [0, min(e1, e2)]
        // and the first in [pos s2, pos e1] when pos s2 <= pos e1.
        pieces.push(piece(s1, first_end()));
        if cmp(s2, e1) != Ordering::Greater {
            pieces.push(piece(s2, e1.clone()));
        }
    }
    match a.orientation() {
        Orientation::Ccw => pieces,
        Orientation::Cw => pieces
            .into_iter()
            .rev()
            .map(|p| match p {
                Overlap::Arc(x) => Overlap::Arc(x.reversed()),
                point => point,
            })
            .collect(),
    }
}

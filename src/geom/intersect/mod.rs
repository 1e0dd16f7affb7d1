//! The one home of curve–curve intersections. The curves themselves (segments with rational
//! ends, [`Circle`](super::curve::Circle)s, [`Arc`](super::arc::Arc)s, the K1 lines of atom
//! boundaries, and the `Real`-rung [`RealCircle`](super::real_curve::RealCircle)s and
//! segments) stay with their data structures in `geom::curve`, `geom::arc` and
//! `geom::real_curve`; here are only the routines that meet them, in the style of
//! cavalier_contours: every function returns an exact enum of cases (`NoIntersect`, `Touch`,
//! `Tangent`, `OneIntersect`, `TwoIntersects`, `Overlapping`), or the exact list of common
//! points, and degenerate cases are variants, never approximations.
//!
//! - [`segments`]: segment–segment (rational), a segment on a vertical line;
//! - [`circles`]: line, segment and circle against a circle (`RootPoint`s), the certified
//!   double screens and boxes in front of them, a circle on a vertical line;
//! - [`arcs`]: line, segment and arc against an arc (the circle meets filtered by the exact
//!   on-arc test), an arc on a vertical line;
//! - [`lines`]: the K1 lines `n·p = k` and circles bounding type-2 atoms, met pairwise;
//! - [`real`]: the same meets on the `Real` rung, delegating to the lower rungs when the
//!   inputs have a lower form.
//!
//! The old paths (`geom::curve::segment_circle`, `geom::arc::arc_arc`,
//! `geom::real_curve::line_circle`, ...) are kept by re-exports.

pub mod arcs;
pub mod circles;
pub(crate) mod lines;
pub mod real;
pub mod segments;

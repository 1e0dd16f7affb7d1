//! A validated simple polygon: exact coordinates, input indices kept, orientation normalised.

use crate::error::{InvalidPolygon, LimitExceeded};
use crate::exact::predicates::{orient2d_rational, Containment, ExactPoints};
use crate::exact::rational::format_rational;
use crate::exact::{Rational, Sign};
use crate::geom::coords::{Coords, Representation};
use crate::geom::validate::validate_ring;
use crate::io::number::Num;
use crate::limits::Limits;
use crate::with_points;
use num_traits::Signed;
use std::cmp::Ordering;

/// `i + 1 (mod n)` for `i < n`, without a division (hot in every walk around the ring).
#[inline]
pub fn succ(i: usize, n: usize) -> usize {
    if i + 1 == n {
        0
    } else {
        i + 1
    }
}

/// `i - 1 (mod n)` for `i < n`.
#[inline]
pub fn pred(i: usize, n: usize) -> usize {
    if i == 0 {
        n - 1
    } else {
        i - 1
    }
}

/// Orientation of a ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Orientation {
    Ccw,
    Cw,
}

impl Orientation {
    pub fn as_str(self) -> &'static str {
        match self {
            Orientation::Ccw => "ccw",
            Orientation::Cw => "cw",
        }
    }
}

/// A simple polygon with n >= 4 vertices, validated exactly. Vertices keep their input
/// indices; `next`/`prev` walk the boundary counter-clockwise whatever the input orientation.
#[derive(Clone, Debug)]
pub struct Polygon {
    coords: Coords,
    /// stored = input × scale, scale > 0.
    scale: Rational,
    input_orientation: Orientation,
}

/// Why a polygon could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PolygonError {
    Invalid(InvalidPolygon),
    Limit(LimitExceeded),
}

impl Polygon {
    /// Validate `pts` (input coordinates, in input order) and build the polygon.
    pub fn new(pts: &[[Num; 2]], limits: &Limits) -> Result<Polygon, PolygonError> {
        limits
            .check_vertices(pts.len())
            .map_err(PolygonError::Limit)?;
        if pts.len() < 4 {
            return Err(PolygonError::Invalid(InvalidPolygon::TooFewVertices {
                n: pts.len(),
            }));
        }
        let (coords, scale) = Coords::from_nums(pts, limits).map_err(PolygonError::Limit)?;
        let describe = |i: usize| {
            let q = [pts[i][0].to_rational(), pts[i][1].to_rational()];
            format!("({}, {})", format_rational(&q[0]), format_rational(&q[1]))
        };
        let o = with_points!(&coords, p => validate_ring(p, describe))
            .map_err(PolygonError::Invalid)?;
        Ok(Polygon {
            coords,
            scale,
            input_orientation: if o == Sign::Positive {
                Orientation::Ccw
            } else {
                Orientation::Cw
            },
        })
    }

    /// Number of vertices.
    pub fn n(&self) -> usize {
        self.coords.len()
    }

    /// The next vertex counter-clockwise.
    #[inline]
    pub fn next(&self, v: usize) -> usize {
        match self.input_orientation {
            Orientation::Ccw => succ(v, self.n()),
            Orientation::Cw => pred(v, self.n()),
        }
    }

    /// The previous vertex counter-clockwise.
    #[inline]
    pub fn prev(&self, v: usize) -> usize {
        match self.input_orientation {
            Orientation::Ccw => pred(v, self.n()),
            Orientation::Cw => succ(v, self.n()),
        }
    }

    /// Position of vertex `v` in counter-clockwise order starting at vertex 0.
    #[inline]
    pub fn ccw_rank(&self, v: usize) -> usize {
        match self.input_orientation {
            Orientation::Ccw => v,
            Orientation::Cw => (self.n() - v) % self.n(),
        }
    }

    /// The vertex of counter-clockwise rank `r` (inverse of [`Polygon::ccw_rank`]).
    #[inline]
    pub fn vertex_of_rank(&self, r: usize) -> usize {
        // The map r -> (n - r) mod n is an involution.
        self.ccw_rank(r)
    }

    /// Is {a, b} a polygon edge?
    pub fn is_edge(&self, a: usize, b: usize) -> bool {
        let n = self.n();
        a != b && (succ(a, n) == b || succ(b, n) == a)
    }

    pub fn input_orientation(&self) -> Orientation {
        self.input_orientation
    }

    /// The stored coordinates (input × [`Polygon::scale`]).
    pub fn coords(&self) -> &Coords {
        &self.coords
    }

    pub fn representation(&self) -> Representation {
        self.coords.representation()
    }

    /// stored = input × scale.
    pub fn scale(&self) -> &Rational {
        &self.scale
    }

    /// Vertex `i` in input coordinates.
    pub fn point(&self, i: usize) -> [Rational; 2] {
        let s = self.coords.rational(i);
        [&s[0] / &self.scale, &s[1] / &self.scale]
    }

    /// Vertex `i` in stored coordinates.
    pub fn stored_point(&self, i: usize) -> [Rational; 2] {
        self.coords.rational(i)
    }

    /// Orientation of three vertices (input indices).
    pub fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        with_points!(&self.coords, p => p.orient(a, b, c))
    }

    /// Twice the area, exactly, in input units (positive).
    pub fn twice_area(&self) -> Rational {
        let a = self.coords.twice_signed_area().abs();
        a / (&self.scale * &self.scale)
    }

    /// Locate a point (input coordinates) with respect to the closed polygon, exactly.
    pub fn locate(&self, q: &[Rational; 2]) -> Containment {
        let q = [&q[0] * &self.scale, &q[1] * &self.scale];
        let n = self.n();
        // Crossing number with the half-open rule on y, plus exact boundary detection.
        let mut inside = false;
        for i in 0..n {
            let a = self.coords.rational(i);
            let b = self.coords.rational((i + 1) % n);
            let o = orient2d_rational(&a, &b, &q);
            if o == Sign::Zero {
                let within = |k: usize| {
                    let (lo, hi) = if a[k] <= b[k] {
                        (&a[k], &b[k])
                    } else {
                        (&b[k], &a[k])
                    };
                    *lo <= q[k] && q[k] <= *hi
                };
                if within(0) && within(1) {
                    return Containment::Boundary;
                }
            }
            let (ay, by) = (a[1].cmp(&q[1]), b[1].cmp(&q[1]));
            let up = ay != Ordering::Greater && by == Ordering::Greater; // a.y <= q.y < b.y
            let down = by != Ordering::Greater && ay == Ordering::Greater;
            if (up && o == Sign::Positive) || (down && o == Sign::Negative) {
                inside = !inside;
            }
        }
        if inside {
            Containment::Inside
        } else {
            Containment::Outside
        }
    }

    /// True when the stored coordinates are exact doubles (spade's CDT is then exact).
    pub fn is_exact_double(&self) -> bool {
        matches!(self.coords, Coords::F64(_))
    }
}

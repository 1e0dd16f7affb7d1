//! Certified double boxes (`Box2`) and the uniform grid over them (`SegmentGrid`): the data of
//! the fields' screens, kept apart from the fields.

/// The four corners of a double box `[x, y]` (the distance to a convex set is largest over
/// the box at one of them).
pub(crate) fn box_corners(b: &[(f64, f64); 2]) -> [[f64; 2]; 4] {
    [
        [b[0].0, b[1].0],
        [b[0].0, b[1].1],
        [b[0].1, b[1].0],
        [b[0].1, b[1].1],
    ]
}

/// Fewer boundary segments than this: scanned in full.
pub(super) const GRID_MIN_SEGMENTS: usize = 48;

/// Boundary segments bucketed by the cells of a uniform grid their certified boxes meet.
/// Cell indices are `floor((v − origin)/size)` clamped to the grid, the same monotone map for
/// boxes and queries: two boxes that meet share a cell, so a query box gets every segment
/// whose box meets it (and maybe more).
#[derive(Clone, Debug)]
pub(super) struct SegmentGrid {
    origin: [f64; 2],
    size: f64,
    n: [usize; 2],
    cells: Vec<Vec<u32>>,
}

impl SegmentGrid {
    pub(super) fn new(boxes: &[Box2], hull: &Box2, c: f64) -> Option<SegmentGrid> {
        let (w, h) = (hull.hi[0] - hull.lo[0], hull.hi[1] - hull.lo[1]);
        if !(w.is_finite() && h.is_finite() && c.is_finite()) {
            return None;
        }
        // About c wide, but at most ~4 cells per segment and 1024 per side.
        let m = boxes.len() as f64;
        let size = c.max((w * h / (4.0 * m)).sqrt()).max(w.max(h) / 1024.0);
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        let n = [w, h].map(|e| ((e / size).floor() as usize).saturating_add(1).min(1025));
        let mut grid = SegmentGrid {
            origin: hull.lo,
            size,
            n,
            cells: vec![Vec::new(); n[0] * n[1]],
        };
        for (i, b) in boxes.iter().enumerate() {
            let (x0, x1) = (grid.index(0, b.lo[0]), grid.index(0, b.hi[0]));
            let (y0, y1) = (grid.index(1, b.lo[1]), grid.index(1, b.hi[1]));
            for x in x0..=x1 {
                for y in y0..=y1 {
                    grid.cells[x * n[1] + y].push(i as u32);
                }
            }
        }
        Some(grid)
    }

    fn index(&self, k: usize, v: f64) -> usize {
        let f = ((v - self.origin[k]) / self.size).floor();
        if f.is_nan() || f < 0.0 {
            0
        } else {
            (f as usize).min(self.n[k] - 1)
        }
    }

    /// The segments whose box may meet q, sorted, without repeats.
    pub(super) fn candidates(&self, q: &Box2) -> Vec<u32> {
        let mut out = Vec::new();
        for x in self.index(0, q.lo[0])..=self.index(0, q.hi[0]) {
            for y in self.index(1, q.lo[1])..=self.index(1, q.hi[1]) {
                out.extend_from_slice(&self.cells[x * self.n[1] + y]);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// An axis-aligned box enclosing some rational points, by certified double enclosures.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Box2 {
    pub(crate) lo: [f64; 2],
    pub(crate) hi: [f64; 2],
}

impl Box2 {
    /// The box `[x, y]` of two certified intervals.
    pub(super) fn from_intervals(b: [(f64, f64); 2]) -> Box2 {
        Box2 {
            lo: [b[0].0, b[1].0],
            hi: [b[0].1, b[1].1],
        }
    }

    /// The smallest box holding both.
    pub(super) fn union(&self, o: &Box2) -> Box2 {
        Box2 {
            lo: [self.lo[0].min(o.lo[0]), self.lo[1].min(o.lo[1])],
            hi: [self.hi[0].max(o.hi[0]), self.hi[1].max(o.hi[1])],
        }
    }

    /// A lower bound of the squared distance between any point of `self` and any of `o`:
    /// per axis the gap between the boxes, each difference, square and sum rounded down
    /// (`next_down` after the correctly rounded operation). 0 when not finite.
    pub(crate) fn gap2_lower(&self, o: &Box2) -> f64 {
        let mut g2 = 0.0f64;
        for k in 0..2 {
            let g = (o.lo[k] - self.hi[k])
                .next_down()
                .max((self.lo[k] - o.hi[k]).next_down())
                .max(0.0);
            g2 = (g2 + (g * g).next_down()).next_down().max(0.0);
        }
        if g2.is_finite() {
            g2
        } else {
            0.0
        }
    }
}

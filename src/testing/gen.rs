//! Generators of random simple polygons, for property tests, fuzzing seeds and benchmarks.
//! Deterministic from a seed (splitmix64), exact (integer coordinates; transforms give
//! rationals), and simple by construction:
//! - [`star`]: points sorted by exact angle around the origin, which lies in the kernel;
//! - [`skyline`]: orthogonal x-monotone polygons between two skylines, with runs of
//!   collinear vertices where neighbouring columns have equal heights;
//! - [`comb`]: orthogonal combs, the family that needs floor(n/4) guards;
//! - [`space_partition`]: the "space partitioning" random polygon of Auer and Held (RPG),
//!   recursive splits of a point set by random lines.

use crate::exact::Rational;
use crate::io::number::Num;
use num_bigint::BigInt;
use num_traits::ToPrimitive;
use std::cmp::Ordering;

/// splitmix64: tiny, fast, reproducible.
#[derive(Clone, Debug)]
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `lo..=hi`.
    pub fn range(&mut self, lo: i64, hi: i64) -> i64 {
        let span = (hi - lo) as u64 + 1;
        lo + (self.next_u64() % span) as i64
    }

    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
}

fn cross(o: [i64; 2], a: [i64; 2], b: [i64; 2]) -> i128 {
    (a[0] - o[0]) as i128 * (b[1] - o[1]) as i128 - (a[1] - o[1]) as i128 * (b[0] - o[0]) as i128
}

/// Star-shaped polygon with at most `n` vertices (fewer when points share a direction) and
/// coordinates in [-r, r], counter-clockwise.
pub fn star(n: usize, r: i64, rng: &mut Rng) -> Vec<[i64; 2]> {
    let r = r.max(2);
    let mut pts = vec![[r, 0], [0, r], [-r, 0], [0, -r]];
    while pts.len() < n.max(4) {
        let p = [rng.range(-r, r), rng.range(-r, r)];
        if p != [0, 0] {
            pts.push(p);
        }
    }
    // Exact angular order around the origin: half-plane, then cross product.
    let half = |p: &[i64; 2]| (p[1] < 0 || (p[1] == 0 && p[0] < 0)) as u8;
    pts.sort_by(|a, b| {
        half(a)
            .cmp(&half(b))
            .then_with(|| 0.cmp(&cross([0, 0], *a, *b)))
            .then_with(|| (a[0].abs() + a[1].abs()).cmp(&(b[0].abs() + b[1].abs())))
    });
    // One point per direction (the nearest, kept first by the sort), so angles increase strictly.
    let mut out: Vec<[i64; 2]> = Vec::with_capacity(pts.len());
    for p in pts {
        if let Some(&q) = out.last() {
            if half(&q) == half(&p) && cross([0, 0], q, p) == 0 {
                continue;
            }
        }
        out.push(p);
    }
    out
}

/// Orthogonal x-monotone polygon of `cols` columns with heights in [0, h]: the region between
/// a lower and an upper skyline. Equal neighbouring heights leave collinear vertices.
pub fn skyline(cols: usize, h: i64, rng: &mut Rng) -> Vec<[i64; 2]> {
    let cols = cols.max(1);
    let h = h.max(3);
    let mut xs = vec![0i64];
    for _ in 0..cols {
        let w = rng.range(1, 3);
        xs.push(xs[xs.len() - 1] + w);
    }
    let mut b = Vec::with_capacity(cols);
    let mut t = Vec::with_capacity(cols);
    for i in 0..cols {
        loop {
            let lo = rng.range(0, h - 1);
            let hi = rng.range(lo + 1, h);
            if i == 0 || (lo.max(b[i - 1]) < hi.min(t[i - 1])) {
                b.push(lo);
                t.push(hi);
                break;
            }
        }
    }
    let mut v = Vec::new();
    for i in 0..cols {
        v.push([xs[i], b[i]]);
        v.push([xs[i + 1], b[i]]);
    }
    for i in (0..cols).rev() {
        v.push([xs[i + 1], t[i]]);
        v.push([xs[i], t[i]]);
    }
    v.dedup();
    if v.len() > 1 && v[0] == v[v.len() - 1] {
        v.pop();
    }
    v
}

/// An orthogonal comb with `teeth` teeth of width 1 and gaps of width 1, counter-clockwise:
/// 4·teeth vertices; each tooth needs its own guard, so floor(n/4) guards are necessary.
pub fn comb(teeth: usize) -> Vec<[i64; 2]> {
    let k = teeth.max(1) as i64;
    let mut v = vec![[0, 0], [2 * k - 1, 0]];
    for i in (0..k).rev() {
        v.push([2 * i + 1, 3]);
        v.push([2 * i, 3]);
        if i > 0 {
            v.push([2 * i, 1]);
            v.push([2 * i - 1, 1]);
        }
    }
    v
}

/// A gear: k teeth around a circle, 4 vertices each (tooth base, spike tip, tooth base, valley),
/// counter-clockwise, integer coordinates. With [`comb`]-like triangulations it realises the
/// floor(n/4) lower bound geometrically.
pub fn gear(k: usize) -> Vec<[i64; 2]> {
    let k = k.max(1);
    let (r, tip, valley) = (1_000_000.0f64, 1_600_000.0f64, 900_000.0f64);
    let mut v = Vec::with_capacity(4 * k);
    for i in 0..k {
        let base = std::f64::consts::TAU * i as f64 / k as f64;
        let step = std::f64::consts::TAU / (4.0 * k as f64);
        for (j, rad) in [r, tip, r, valley].into_iter().enumerate() {
            let a = base + step * j as f64;
            v.push([
                (rad * a.cos()).round() as i64,
                (rad * a.sin()).round() as i64,
            ]);
        }
    }
    v
}

/// The "space partitioning" random polygon on `n` random points of [0, m]².
pub fn space_partition(n: usize, m: i64, rng: &mut Rng) -> Vec<[i64; 2]> {
    // At least 2n grid points, so drawing n distinct ones terminates quickly.
    let m = m.max(4).max((2.0 * n as f64).sqrt().ceil() as i64);
    let mut pts: Vec<[i64; 2]> = Vec::with_capacity(n);
    while pts.len() < n.max(4) {
        let p = [rng.range(0, m), rng.range(0, m)];
        if !pts.contains(&p) {
            pts.push(p);
        }
    }
    let a = pts.swap_remove(rng.below(pts.len()));
    let b = pts.swap_remove(rng.below(pts.len()));
    let left: Vec<_> = pts
        .iter()
        .copied()
        .filter(|&p| cross(a, b, p) > 0)
        .collect();
    let right: Vec<_> = pts
        .iter()
        .copied()
        .filter(|&p| cross(a, b, p) < 0)
        .collect();
    let mut out = vec![a];
    chain(a, b, right, rng, &mut out);
    out.push(b);
    chain(b, a, left, rng, &mut out);
    // Points on line ab are dropped, so a small draw can leave a triangle, which is not a
    // valid scene: draw again (the rng has moved on, so this ends quickly).
    if out.len() < 4 {
        return space_partition(n, m, rng);
    }
    // Counter-clockwise: a, right-of-ab points, b, left points.
    out
}

/// Append a simple chain from p to q (exclusive) through the points of `s`, which all lie
/// strictly on one side of line pq, staying in their convex hull with p and q.
fn chain(p: [i64; 2], q: [i64; 2], s: Vec<[i64; 2]>, rng: &mut Rng, out: &mut Vec<[i64; 2]>) {
    // Iterative with an explicit stack, so large n cannot overflow the call stack.
    enum Job {
        Chain([i64; 2], [i64; 2], Vec<[i64; 2]>),
        Emit([i64; 2]),
    }
    let mut stack = vec![Job::Chain(p, q, s)];
    while let Some(job) = stack.pop() {
        match job {
            Job::Emit(r) => out.push(r),
            Job::Chain(p, q, s) => {
                let s: Vec<_> = s.into_iter().filter(|&x| cross(p, q, x) != 0).collect();
                if s.is_empty() {
                    continue;
                }
                let mut s = s;
                let r = s.swap_remove(rng.below(s.len()));
                // m = (k p + (d - k) q) / d strictly inside pq; sides of line r-m in integers.
                let d = 64i64;
                let k = rng.range(1, d - 1);
                let mm = [k * p[0] + (d - k) * q[0], k * p[1] + (d - k) * q[1]];
                let side = |x: [i64; 2]| {
                    let rr = [r[0] * d, r[1] * d];
                    let xx = [x[0] * d, x[1] * d];
                    cross(rr, mm, xx).cmp(&0)
                };
                let sp = side(p);
                let (mut s1, mut s2) = (Vec::new(), Vec::new());
                for x in s {
                    match side(x) {
                        Ordering::Equal => {}
                        o if o == sp => s1.push(x),
                        _ => s2.push(x),
                    }
                }
                stack.push(Job::Chain(r, q, s2));
                stack.push(Job::Emit(r));
                stack.push(Job::Chain(p, r, s1));
            }
        }
    }
}

/// Insert the midpoint of `k` random edges (coordinates doubled to stay integral): three
/// consecutive collinear vertices, which are legal.
pub fn with_midpoints(v: &[[i64; 2]], k: usize, rng: &mut Rng) -> Vec<[i64; 2]> {
    let mut marks = vec![false; v.len()];
    for _ in 0..k {
        marks[rng.below(v.len())] = true;
    }
    let mut out = Vec::with_capacity(v.len() + k);
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        out.push([2 * a[0], 2 * a[1]]);
        if marks[i] {
            out.push([a[0] + b[0], a[1] + b[1]]);
        }
    }
    out
}

/// An affine-free transform that keeps simplicity: uniform scaling and translation.
#[derive(Clone, Debug)]
pub struct Transform {
    pub scale: Rational,
    pub shift: [Rational; 2],
}

impl Transform {
    pub fn identity() -> Transform {
        Transform {
            scale: Rational::from_integer(1.into()),
            shift: [
                Rational::from_integer(0.into()),
                Rational::from_integer(0.into()),
            ],
        }
    }

    pub fn apply(&self, v: &[[i64; 2]]) -> Vec<[Rational; 2]> {
        v.iter()
            .map(|p| {
                [
                    Rational::from_integer(p[0].into()) * &self.scale + &self.shift[0],
                    Rational::from_integer(p[1].into()) * &self.scale + &self.shift[1],
                ]
            })
            .collect()
    }
}

/// Numbers for [`crate::geom::Polygon::new`]: exact doubles where the value is one.
pub fn to_nums(v: &[[Rational; 2]]) -> Vec<[Num; 2]> {
    let one = |q: &Rational| -> Num {
        if q.denom() == &BigInt::from(1) && q.numer().bits() <= 53 {
            // Invariant: `BigInt::to_f64` is `Some` for every integer, exact here (<= 53 bits).
            Num::Double(q.numer().to_f64().unwrap_or(0.0))
        } else {
            Num::Exact(Box::new(q.clone()))
        }
    };
    v.iter().map(|p| [one(&p[0]), one(&p[1])]).collect()
}

/// Integer points as numbers.
pub fn int_nums(v: &[[i64; 2]]) -> Vec<[Num; 2]> {
    to_nums(&Transform::identity().apply(v))
}

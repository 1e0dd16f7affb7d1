//! Benchmarks of exact arc intersections: arc pairs with random rational centres and `SqrtSum`
//! radii (endpoints half in rational directions, half on random lines, so many orientation
//! tests mix radicands and go through `Real`), then sorting the x-coordinates of all
//! intersection points with `cmp_exact`; and a fully degenerate set where every pair of
//! circles is tangent, so the cost of exact zeros is visible.
//!
//! Before the criterion groups (n = 1000 pairs) a one-shot run over 10^5 pairs of each set
//! prints the total time and how the signs were settled, from `stats`, summed over all rungs.
//! `ARCS_N` overrides 10^5.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion, Throughput};
use num_bigint::BigInt;
use vigil::exact::stats::{self, MethodCounts};
use vigil::exact::{OneRoot, Rational, SqrtSum};
use vigil::geom::arc::{arc_arc, real_fallbacks, reset_real_fallbacks, Arc, ArcArc};
use vigil::geom::curve::{line_circle, Circle, LineCircle, QPoint, RootPoint};
use vigil::geom::Orientation;

/// A small deterministic generator (xorshift64*), so runs are comparable.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

fn q(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

/// A random radius a + c√k in K1 (a, c, k small), between about 1 and 40.
fn radius(rng: &mut Rng) -> SqrtSum {
    let a = SqrtSum::from_rational(q(rng.range(1, 120), rng.range(1, 4)));
    let k = q(rng.range(2, 200), 1);
    let c = q(rng.range(1, 10), rng.range(1, 10));
    a + SqrtSum::scaled_sqrt(c, &k).expect("k > 0")
}

/// The point of `c` in the rational direction ((n² − m²), 2mn)/(n² + m²), turned by quarters.
fn pyth(c: &Circle, rng: &mut Rng) -> RootPoint {
    let (m, n) = (rng.range(0, 30), rng.range(1, 30));
    let d = n * n + m * m;
    let (mut u, mut v) = (q(n * n - m * m, d), q(2 * m * n, d));
    for _ in 0..rng.range(0, 3) {
        (u, v) = (-v, u);
    }
    RootPoint {
        ax: SqrtSum::from_rational(c.center[0].clone()) + c.radius.mul_rational(&u),
        ay: SqrtSum::from_rational(c.center[1].clone()) + c.radius.mul_rational(&v),
        bx: SqrtSum::zero(),
        by: SqrtSum::zero(),
        gamma: SqrtSum::zero(),
    }
}

/// A random point of `c`: in a rational direction, or (half the time) a crossing with a
/// random line through the disc, which has a radicand of its own.
fn endpoint(c: &Circle, rng: &mut Rng) -> RootPoint {
    if rng.next().is_multiple_of(2) {
        let p: QPoint = [
            &c.center[0] + q(rng.range(-5, 5), 1),
            &c.center[1] + q(rng.range(-5, 5), 1),
        ];
        let r: QPoint = [
            &c.center[0] + q(rng.range(-100, 100), 1),
            &c.center[1] + q(rng.range(-100, 100), 1),
        ];
        if p != r {
            if let LineCircle::TwoIntersects(a, b) = line_circle(&p, &r, c) {
                return if rng.next().is_multiple_of(2) { a } else { b };
            }
        }
    }
    pyth(c, rng)
}

fn random_arc(c: Circle, rng: &mut Rng) -> Arc {
    let (s, e) = (endpoint(&c, rng), endpoint(&c, rng));
    let o = if rng.next().is_multiple_of(2) {
        Orientation::Ccw
    } else {
        Orientation::Cw
    };
    Arc::new(c, s, e, o).expect("endpoints are on the circle")
}

/// Pairs of arcs whose circles cross: the centres at a distance drawn (in floats, only to
/// generate data) between |R1 − R2| and R1 + R2, rounded to sixteenths.
fn random_pairs(rng: &mut Rng, n: usize) -> Vec<(Arc, Arc)> {
    (0..n)
        .map(|_| {
            let c1 = [
                q(rng.range(-1000, 1000), rng.range(1, 16)),
                q(rng.range(-1000, 1000), rng.range(1, 16)),
            ];
            let (r1, r2) = (radius(rng), radius(rng));
            let (f1, f2) = (r1.to_f64_approx(), r2.to_f64_approx());
            let t = (rng.next() % 1000) as f64 / 1000.0;
            let d = (f1 - f2).abs() + (0.02 + 0.96 * t) * (f1 + f2 - (f1 - f2).abs());
            let theta = (rng.next() % 100_000) as f64 / 100_000.0 * std::f64::consts::TAU;
            let sixteenths = |v: f64| q((v * 16.0).round() as i64, 16);
            let c2 = [
                &c1[0] + sixteenths(d * theta.cos()),
                &c1[1] + sixteenths(d * theta.sin()),
            ];
            let a = Circle::new(c1, r1).expect("radius > 0");
            let b = Circle::new(c2, r2).expect("radius > 0");
            (random_arc(a, rng), random_arc(b, rng))
        })
        .collect()
}

/// Tangent pairs: centres at rational distance 5t, radii R1 and 5t − R1 (external) or
/// R1 + 5t (internal), with R1 in K1.
fn tangent_pairs(rng: &mut Rng, n: usize) -> Vec<(Arc, Arc)> {
    (0..n)
        .map(|_| {
            let c1 = [
                q(rng.range(-1000, 1000), rng.range(1, 16)),
                q(rng.range(-1000, 1000), rng.range(1, 16)),
            ];
            let t = q(rng.range(1, 20), rng.range(1, 3));
            // Pythagorean directions (dx, dy) with |(dx, dy)| = len.
            let (dx, dy, len) = match rng.range(0, 3) {
                0 => (3, 4, 5),
                1 => (-4, 3, 5),
                2 => (5, 12, 13),
                _ => (-8, -15, 17),
            };
            let d = &t * q(len, 1);
            let c2 = [&c1[0] + &t * q(dx, 1), &c1[1] + &t * q(dy, 1)];
            // R1 < d so that the external partner has a positive radius.
            let r1 = SqrtSum::from_rational(&d / q(3, 1))
                + SqrtSum::scaled_sqrt(q(1, 100), &q(rng.range(2, 50), 1)).expect("> 0");
            let r2 = if rng.next().is_multiple_of(2) {
                SqrtSum::from_rational(d.clone()) - &r1
            } else {
                SqrtSum::from_rational(d.clone()) + &r1
            };
            let a = Circle::new(c1, r1).expect("radius > 0");
            let b = Circle::new(c2, r2).expect("radius > 0");
            (random_arc(a, rng), random_arc(b, rng))
        })
        .collect()
}

/// Intersect every pair, then sort the x-coordinates of all points exactly.
fn run(pairs: &[(Arc, Arc)]) -> (usize, [usize; 5]) {
    let mut xs: Vec<OneRoot> = Vec::new();
    let mut kinds = [0usize; 5];
    for (a, b) in pairs {
        match arc_arc(a, b) {
            ArcArc::NoIntersect => kinds[0] += 1,
            ArcArc::Tangent(h) => {
                kinds[1] += 1;
                xs.push(h.point.x());
            }
            ArcArc::OneIntersect(h) => {
                kinds[2] += 1;
                xs.push(h.point.x());
            }
            ArcArc::TwoIntersects(h, g) => {
                kinds[3] += 1;
                xs.push(h.point.x());
                xs.push(g.point.x());
            }
            ArcArc::Overlapping(_) => kinds[4] += 1,
        }
    }
    xs.sort_by(|u, v| u.cmp_exact(v));
    (xs.len(), kinds)
}

fn add(a: MethodCounts, b: MethodCounts) -> MethodCounts {
    MethodCounts {
        filter: a.filter + b.filter,
        refinement: a.refinement + b.refinement,
        symbolic_zero: a.symbolic_zero + b.symbolic_zero,
        separation_bound: a.separation_bound + b.separation_bound,
        algebraic: a.algebraic + b.algebraic,
    }
}

fn one_shot(name: &str, pairs: &[(Arc, Arc)]) {
    stats::reset();
    reset_real_fallbacks();
    let t = Instant::now();
    let (points, kinds) = run(pairs);
    let dt = t.elapsed();
    let s = stats::snapshot();
    let all = add(add(s.sqrt_sum, s.one_root), s.real);
    let pct = |k: u64| 100.0 * k as f64 / all.total().max(1) as f64;
    println!(
        "{name}: {} pairs in {:.3} s ({:.2} µs/pair); {points} points sorted; \
         [none, tangent, one, two, overlapping] = {kinds:?}",
        pairs.len(),
        dt.as_secs_f64(),
        dt.as_secs_f64() * 1e6 / pairs.len().max(1) as f64,
    );
    println!(
        "  {} signs: filter {:.3}%, refinement {:.3}%, symbolic zero {:.3}%, separation bound {:.3}%, \
         algebraic {:.3}%",
        all.total(),
        pct(all.filter),
        pct(all.refinement),
        pct(all.symbolic_zero),
        pct(all.separation_bound),
        pct(all.algebraic)
    );
    for (rung, m) in [
        ("SqrtSum", s.sqrt_sum),
        ("OneRoot", s.one_root),
        ("Real", s.real),
    ] {
        println!(
            "    {rung:8} {:>10} signs: filter {} refinement {} symbolic zero {} separation bound {} \
             algebraic {}",
            m.total(),
            m.filter,
            m.refinement,
            m.symbolic_zero,
            m.separation_bound,
            m.algebraic
        );
    }
    println!(
        "  orientation determinants built as Real: {}",
        real_fallbacks()
    );
}

fn bench_arcs(c: &mut Criterion) {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let random = random_pairs(&mut rng, 1000);
    let tangent = tangent_pairs(&mut rng, 1000);
    let mut g = c.benchmark_group("arcs");
    g.throughput(Throughput::Elements(random.len() as u64));
    g.bench_function("arc_arc_and_sort_random_1000", |b| {
        b.iter(|| black_box(run(black_box(&random))))
    });
    g.throughput(Throughput::Elements(tangent.len() as u64));
    g.bench_function("arc_arc_and_sort_tangent_1000", |b| {
        b.iter(|| black_box(run(black_box(&tangent))))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = bench_arcs
}

fn main() {
    let n = std::env::var("ARCS_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    let random = random_pairs(&mut rng, n);
    one_shot("random arcs", &random);
    drop(random);
    let tangent = tangent_pairs(&mut rng, n);
    one_shot("tangent circles (all degenerate)", &tangent);
    drop(tangent);
    benches();
    Criterion::default().configure_from_args().final_summary();
}

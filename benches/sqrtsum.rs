//! Benchmarks of `SqrtSum` signs: random 4-term sums (mostly settled by the double filter),
//! near-zero sums that need big-integer refinement, and exact-zero detection by folding.
//! Each group prints the share of signs settled by each method (from `stats`).

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use num_bigint::BigInt;
use vigil::exact::stats;
use vigil::exact::{Rational, Sign, SqrtSum};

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

fn term(c: Rational, radicand: Rational) -> SqrtSum {
    SqrtSum::scaled_sqrt(c, &radicand).expect("radicands are positive")
}

/// `Σ c_k √r_k` with four random small rational coefficients and integer radicands.
fn random_sums(rng: &mut Rng, n: usize) -> Vec<SqrtSum> {
    (0..n)
        .map(|_| {
            (0..4)
                .map(|_| {
                    let c = q(rng.range(-1000, 1000), rng.range(1, 100));
                    term(c, q(rng.range(2, 1_000_000), 1))
                })
                .sum()
        })
        .collect()
}

/// Sums with a tiny non-zero value: `√(a² ± δ) − a` and `√(a²+δ) + √(b²−δ) − a − b`.
fn near_zero_sums(rng: &mut Rng, n: usize) -> Vec<SqrtSum> {
    (0..n)
        .map(|i| {
            let a = BigInt::from(rng.next() | 1) * BigInt::from(rng.next());
            let delta = rng.range(1, 3) * if rng.next().is_multiple_of(2) { 1 } else { -1 };
            let ra = Rational::from_integer(&a * &a + delta);
            let sa = term(Rational::from_integer(BigInt::from(1)), ra) - SqrtSum::from(a);
            if i.is_multiple_of(2) {
                sa
            } else {
                let b = BigInt::from(rng.next() | 1);
                let rb = Rational::from_integer(&b * &b - delta);
                sa + term(q(1, 1), rb) - SqrtSum::from(b)
            }
        })
        .collect()
}

/// Pairs of equal values built differently: `√(k² a) + √b` against `k √a + √b`, and
/// `√a · √b` against `√(ab)`.
fn equal_pairs(rng: &mut Rng, n: usize) -> Vec<(SqrtSum, SqrtSum)> {
    (0..n)
        .map(|i| {
            let a = rng.range(2, 1_000_000);
            let b = rng.range(2, 1_000_000);
            if i.is_multiple_of(2) {
                let k = rng.range(2, 1000);
                let x = term(q(1, 1), q(k * k * a, 1)) + term(q(1, 1), q(b, 1));
                let y = term(q(k, 1), q(a, 1)) + term(q(1, 1), q(b, 1));
                (x, y)
            } else {
                let x = term(q(1, 1), q(a, 1)) * term(q(1, 1), q(b, 1));
                let y = term(q(1, 1), q(a * b, 1));
                (x, y)
            }
        })
        .collect()
}

fn report(name: &str, signs: impl FnOnce() -> usize) {
    stats::reset();
    let n = signs();
    let s = stats::snapshot().sqrt_sum;
    let share = |k: u64| 100.0 * k as f64 / n.max(1) as f64;
    println!(
        "{name}: {n} signs, filter {:.1}%, refinement {:.1}%, symbolic zero {:.1}%",
        share(s.filter),
        share(s.refinement),
        share(s.symbolic_zero)
    );
}

fn bench_signs(c: &mut Criterion) {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let random = random_sums(&mut rng, 1000);
    let near = near_zero_sums(&mut rng, 200);
    let pairs = equal_pairs(&mut rng, 1000);

    report("random 4-term sums", || {
        random.iter().filter(|v| v.sign() != Sign::Zero).count()
    });
    report("near-zero sums", || {
        near.iter().filter(|v| v.sign() != Sign::Zero).count()
    });
    report("equal pairs (difference)", || {
        pairs
            .iter()
            .filter(|(x, y)| (x - y).sign() == Sign::Zero)
            .count()
    });

    let mut g = c.benchmark_group("sqrtsum_sign");
    g.throughput(Throughput::Elements(random.len() as u64));
    g.bench_function("random_4_term_filter", |b| {
        b.iter(|| {
            for v in &random {
                black_box(black_box(v).sign());
            }
        })
    });
    g.throughput(Throughput::Elements(near.len() as u64));
    g.bench_function("near_zero_refinement", |b| {
        b.iter(|| {
            for v in &near {
                black_box(black_box(v).sign());
            }
        })
    });
    g.throughput(Throughput::Elements(pairs.len() as u64));
    g.bench_function("exact_zero_difference_and_sign", |b| {
        b.iter(|| {
            for (x, y) in &pairs {
                black_box((black_box(x) - black_box(y)).sign());
            }
        })
    });
    g.throughput(Throughput::Elements(random.len() as u64));
    // Inputs are drawn outside the timing: this measures constructing the radicals and
    // folding the sums only.
    let inputs: Vec<Vec<(Rational, Rational)>> = (0..1000)
        .map(|_| {
            (0..4)
                .map(|_| {
                    (
                        q(rng.range(-1000, 1000), rng.range(1, 100)),
                        q(rng.range(2, 1_000_000), 1),
                    )
                })
                .collect()
        })
        .collect();
    g.bench_function("build_random_4_term_sums", |b| {
        b.iter(|| {
            for terms in &inputs {
                let v: SqrtSum = terms.iter().map(|(c, r)| term(c.clone(), r.clone())).sum();
                black_box(v);
            }
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = bench_signs
}
criterion_main!(benches);

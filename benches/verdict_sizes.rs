//! The verdict per polygon size (issue 18): median and worst `certify` time per size, over
//! the first K polygons of each AGPLIB random family (simple and orthogonal), at r = 1/8,
//! 1/2 and 2, geodesic (or Euclidean), `--type2 exact`; and criterion timings of the frozen
//! former refusals.
//!
//!   cargo bench --bench verdict_sizes                     # K = 5, then criterion
//!   VIGIL_BENCH_QUICK=1 cargo bench --bench verdict_sizes # K = 2, no criterion
//!   VIGIL_BENCH_SIZES=40,60,100 cargo bench --bench verdict_sizes
//!   VIGIL_BENCH_METRIC=euclidean VIGIL_BENCH_SIZES=1000,2500 VIGIL_BENCH_QUICK=1 \
//!       cargo bench --bench verdict_sizes                 # the Euclidean verdict
//!
//! Each row: size, calls, how many were decided, median, worst (and which call), in seconds
//! (law + verdict, one run each: the worst case is the point, not its noise).

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, Criterion};
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};
use vigil::exact::Rational;
use vigil::geodesic::Metric;
use vigil::geom::triangulate::Triangulator;
use vigil::law::strategy::Type2;
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};
use vigil::scene::Scene;

const SIZES: [usize; 9] = [20, 40, 60, 100, 200, 500, 700, 1000, 2500];

/// A corpus file's scene, read and validated whole through the library pipeline. (No guards
/// nor intruder start of its own: `run` deploys the exact minimum, the verdict is from
/// every start.)
fn scene(path: &Path) -> Option<Scene> {
    let source = Source::File { path, format: None };
    let loaded = Loaded::load(&source, Triangulator::Auto, &Limits::default()).ok()?;
    assert!(loaded.scene.guards.is_none() && loaded.scene.intruder.is_none());
    Some(loaded.scene)
}

/// The metric of every run: `VIGIL_BENCH_METRIC=euclidean`, else geodesic.
fn metric() -> Metric {
    match std::env::var("VIGIL_BENCH_METRIC").as_deref() {
        Ok("euclidean") => Metric::Euclidean,
        _ => Metric::Geodesic,
    }
}

/// Law + verdict once, through the library pipeline from the validated scene (triangulate,
/// deploy the exact minimum, classify, the law, the verdict): (seconds, decided).
fn run(scene: &Scene, r: &Rational) -> (f64, bool) {
    let scene = scene.clone();
    let t0 = Instant::now();
    let p = Loaded::from_scene(scene, Triangulator::Auto)
        .and_then(|l| l.deploy(None))
        .expect("triangulation, deployment and classification");
    let ok = p
        .law(r, metric(), Type2::Exact)
        .ok()
        .map(|s| p.verdict(&s).is_ok())
        .unwrap_or(false);
    (t0.elapsed().as_secs_f64(), ok)
}

fn ratios() -> [Rational; 3] {
    [
        Rational::new(1.into(), 8.into()),
        Rational::new(1.into(), 2.into()),
        Rational::from_integer(2.into()),
    ]
}

fn per_size(k: usize, sizes: &[usize]) {
    let root = corpus_root::corpus_root().join("agplib");
    println!("{:?} metric", metric());
    println!("   n  calls  decided   median    worst  (worst call)");
    for &n in sizes {
        let mut times: Vec<(f64, String)> = Vec::new();
        let mut decided = 0;
        for i in 1..=k {
            for file in [
                format!("agp2009a-simplerand/randsimple-{n}-{i}.pol"),
                format!("agp2009a-orthorand/random-{n}-{i}.pol"),
            ] {
                let Some(sc) = scene(&root.join(&file)) else {
                    continue;
                };
                for r in ratios() {
                    let (t, ok) = run(&sc, &r);
                    decided += usize::from(ok);
                    times.push((t, format!("{file} r = {r}")));
                }
            }
        }
        if times.is_empty() {
            continue;
        }
        times.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (worst, which) = times.last().cloned().unwrap_or_default();
        println!(
            "{n:>4} {:>6} {decided:>8} {:>8.3} {worst:>8.3}  ({which})",
            times.len(),
            times[times.len() / 2].0
        );
    }
}

fn bench(c: &mut Criterion) {
    let quick = std::env::var_os("VIGIL_BENCH_QUICK").is_some();
    let sizes: Vec<usize> = std::env::var("VIGIL_BENCH_SIZES")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| SIZES.to_vec());
    per_size(if quick { 2 } else { 5 }, &sizes);
    if quick {
        return;
    }
    let mut g = c.benchmark_group("former_refusals");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(5));
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/former-refusals");
    for (file, r) in [
        ("randsimple-40-5.pol", Rational::from_integer(2.into())),
        ("randsimple-40-6.pol", Rational::new(1.into(), 8.into())),
        ("random-60-19.pol", Rational::from_integer(2.into())),
    ] {
        let Some(sc) = scene(&dir.join(file)) else {
            continue;
        };
        g.bench_function(format!("{file}/r={r}"), |b| {
            b.iter(|| black_box(run(&sc, &r)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);

fn main() {
    benches();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}

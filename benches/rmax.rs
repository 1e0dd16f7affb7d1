//! `rmax::rmax` at width 1e-12 on AGPLIB polygons of n = 1000 (and n = 20 cases whose r_max
//! is positive), against one `certify` at r = 1/2 on the same scene.
//!
//!   cargo bench --bench rmax               # one-shot table + criterion on small scenes
//!   VIGIL_BENCH_QUICK=1 cargo bench --bench rmax   # the table only

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, Criterion};
use std::hint::black_box;
use std::time::Instant;
use vigil::exact::Rational;
use vigil::geodesic::Metric;
use vigil::geom::{Polygon, Triangulation};
use vigil::guards::classify::Classification;
use vigil::law::strategy::{Strategy, Type2};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};
use vigil::rmax::{rmax, RmaxOptions};

const FILES: [&str; 5] = [
    "agp2009a-orthorand/random-1000-1.pol",
    "agp2009a-simplerand/randsimple-1000-1.pol",
    "agp2009a-orthorand/random-20-1.pol",
    "agp2009a-orthorand/random-20-6.pol",
    "agp2009a-simplerand/randsimple-20-13.pol",
];

/// A corpus file through the library pipeline, as the CLI reads it: loaded and validated,
/// triangulated, deployed (corpus files have no guards: the exact minimum) and classified.
fn load(file: &str) -> (Polygon, Triangulation, Classification) {
    let path = corpus_root::corpus_root().join("agplib").join(file);
    let source = Source::File {
        path: &path,
        format: None,
    };
    let p = Loaded::load(&source, Default::default(), &Limits::default())
        .and_then(|l| l.deploy(None))
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (p.loaded.scene.polygon, p.loaded.tri, p.classification)
}

fn opts() -> RmaxOptions {
    RmaxOptions {
        width: Rational::new(1.into(), 1_000_000_000_000i64.into()),
        metric: Metric::Geodesic,
        type2: Type2::Exact,
        max_decisions: 200,
        intruders: 1,
    }
}

fn one_shot() {
    for file in FILES {
        let (poly, tri, c) = load(file);
        let t0 = Instant::now();
        let half = Rational::new(1.into(), 2.into());
        let s = Strategy::new(&poly, &tri, &c, &half, Metric::Geodesic, Type2::Exact).expect("law");
        let one = vigil::verify::verdict::certify(&s, &tri, None).map(|v| v.tracked());
        let certify_ms = t0.elapsed().as_secs_f64() * 1e3;
        let t1 = Instant::now();
        let r = rmax(&poly, &tri, &c, None, &opts(), &mut |_| {});
        let rmax_ms = t1.elapsed().as_secs_f64() * 1e3;
        match r {
            Ok(r) => println!(
                "{file}: rmax {rmax_ms:.1} ms = {:.2} x one certify at 1/2 ({certify_ms:.1} ms, {:?}); {} decisions; {:?}",
                rmax_ms / certify_ms,
                one.ok(),
                r.decisions.len(),
                r.rmax
            ),
            Err(e) => println!("{file}: rmax refused after {rmax_ms:.1} ms: {e}"),
        }
    }
}

fn bench(cr: &mut Criterion) {
    let (poly, tri, c) = load("agp2009a-orthorand/random-20-6.pol");
    cr.bench_function("rmax random-20-6 1e-12", |b| {
        b.iter(|| black_box(rmax(&poly, &tri, &c, None, &opts(), &mut |_| {}).is_ok()))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}

fn main() {
    one_shot();
    if std::env::var_os("VIGIL_BENCH_QUICK").is_none() {
        benches();
        Criterion::default().configure_from_args().final_summary();
    }
}

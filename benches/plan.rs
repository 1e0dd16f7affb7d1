//! `plan::plan` at r = 1/2 on AGPLIB polygons of n = 100 and 1000: time and verdicts.
//!
//!   cargo bench --bench plan                 # the table, then criterion on n = 20
//!   VIGIL_BENCH_QUICK=1 cargo bench --bench plan   # the table only

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, Criterion};
use std::hint::black_box;
use std::time::Instant;
use vigil::exact::Rational;
use vigil::geom::{Polygon, Triangulation};
use vigil::pipeline::{Loaded, Source};
use vigil::plan::{plan, PlanOptions};

const FILES: [&str; 3] = [
    "agp2009a-orthorand/random-100-1.pol",
    "agp2009a-simplerand/randsimple-100-1.pol",
    "agp2009a-orthorand/random-1000-1.pol",
];

/// A corpus file loaded, validated and triangulated through the library pipeline.
fn load(file: &str) -> (Polygon, Triangulation) {
    let path = corpus_root::corpus_root().join("agplib").join(file);
    let source = Source::File {
        path: &path,
        format: None,
    };
    let l = Loaded::load(&source, Default::default(), &Default::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (l.scene.polygon, l.tri)
}

fn opts() -> PlanOptions {
    PlanOptions {
        ratio: Rational::new(1.into(), 2.into()),
        metric: vigil::geodesic::Metric::Geodesic,
        type2: vigil::law::strategy::Type2::Exact,
        max_guards: None,
        intruders: 1,
    }
}

fn main() {
    for file in FILES {
        let (poly, tri) = load(file);
        let t0 = Instant::now();
        match plan(&poly, &tri, None, &opts(), &mut |_, _| {}) {
            Ok(p) => println!(
                "{file}: {:.1} s, {} verdicts ({} refused, {} trials over budget), {} decided by zero triangles, {} classifications; {} guards (lower bound {}, floor(n/4) = {}), {} added, {} pruned",
                t0.elapsed().as_secs_f64(),
                p.certify_calls,
                p.refused,
                p.over_budget,
                p.zero_decided,
                p.classifications,
                p.guards.len(),
                p.lower_bound,
                poly.n() / 4,
                p.added,
                p.pruned
            ),
            Err(e) => println!("{file}: refused after {:.1} s: {e}", t0.elapsed().as_secs_f64()),
        }
    }
    if std::env::var_os("VIGIL_BENCH_QUICK").is_none() {
        benches();
        Criterion::default().configure_from_args().final_summary();
    }
}

fn bench(cr: &mut Criterion) {
    let (poly, tri) = load("agp2009a-simplerand/randsimple-20-1.pol");
    cr.bench_function("plan randsimple-20-1 at 1/2", |b| {
        b.iter(|| black_box(plan(&poly, &tri, None, &opts(), &mut |_, _| {}).is_ok()))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}

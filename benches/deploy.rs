//! Deployment and classification on corpus polygons.
//!
//!   cargo bench --bench deploy
//!
//! Target (issue 3): deploy + classify on n = 2500 under 50 ms.

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use vigil::geom::triangulate::Triangulator;
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};

fn bench(c: &mut Criterion) {
    let root = corpus_root::corpus_root().join("agplib");
    let mut g = c.benchmark_group("deploy");
    g.measurement_time(Duration::from_secs(4));
    for (name, file) in [
        ("orthorand-2500", "agp2009a-orthorand/random-2500-1.pol"),
        (
            "randsimple-2500",
            "agp2009a-simplerand/randsimple-2500-1.pol",
        ),
        ("vonkoch-2500", "agp2009a-rvk/randvon-2500-1.pol"),
    ] {
        // Loaded, validated and triangulated through the library pipeline; the stages
        // timed below are called on their own.
        let path = root.join(file);
        let source = Source::File {
            path: &path,
            format: None,
        };
        let Loaded { scene, tri, .. } =
            Loaded::load(&source, Triangulator::Auto, &Limits::default())
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        g.bench_function(format!("{name}/deploy"), |b| {
            b.iter(|| {
                black_box(
                    vigil::guards::deploy::minimum(&scene.polygon, &tri)
                        .expect("deploy")
                        .guards
                        .len(),
                )
            })
        });
        g.bench_function(format!("{name}/deploy+classify"), |b| {
            b.iter(|| {
                let d = vigil::guards::deploy::minimum(&scene.polygon, &tri).expect("deploy");
                black_box(
                    vigil::guards::classify::classify(&scene.polygon, &tri, &d)
                        .expect("classify")
                        .order
                        .len(),
                )
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

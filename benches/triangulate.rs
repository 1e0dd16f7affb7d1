//! Load + validate + triangulate, side by side with spade's raw CDT on the same points.
//!
//!   cargo bench --bench triangulate
//!
//! Corpus polygons of n = 100, 1000, 2500: AGPLIB orthogonal (`random-*`, exact doubles:
//! vigil uses spade) and `randsimple-*` (62-75-bit dyadic coordinates: vigil takes the exact
//! CDT path, spade gets the points rounded to doubles), and generated 10^5-vertex polygons
//! with integer coordinates: a random star, and a comb (on which spade's Delaunay construction
//! is quadratic; above 20,000 vertices `auto` uses vigil's own CDT). The target: vigil
//! within 1.5x of raw spade on exact-double inputs.

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion};
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation as _};
use std::hint::black_box;
use std::time::Duration;
use vigil::exact::rational::to_f64_approx;
use vigil::geom::triangulate::Triangulator;
use vigil::io::{self, Format};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};

/// Load + validate + triangulate, as the CLI does (`Loaded::load`).
fn pipeline(bytes: &[u8], format: Format) -> usize {
    let source = Source::Bytes { bytes, format };
    Loaded::load(&source, Triangulator::Auto, &Limits::default())
        .expect("valid")
        .tri
        .triangles()
        .len()
}

fn points(bytes: &[u8], format: Format) -> Vec<Point2<f64>> {
    let raw = io::parse(bytes, format, &Limits::default()).expect("parse");
    raw.polygon
        .iter()
        .map(|p| {
            Point2::new(
                to_f64_approx(&p[0].to_rational()),
                to_f64_approx(&p[1].to_rational()),
            )
        })
        .collect()
}

fn spade_raw(pts: Vec<Point2<f64>>, edges: Vec<[usize; 2]>) -> usize {
    ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(pts, edges)
        .expect("cdt")
        .num_inner_faces()
}

fn compare(c: &mut Criterion, group: &str, id: &str, bytes: &[u8], format: Format) {
    let pts = points(bytes, format);
    let edges: Vec<[usize; 2]> = (0..pts.len()).map(|i| [i, (i + 1) % pts.len()]).collect();
    let mut g = c.benchmark_group(group);
    if pts.len() > 10_000 {
        g.sample_size(10).measurement_time(Duration::from_secs(8));
    } else {
        g.measurement_time(Duration::from_secs(3));
    }
    g.warm_up_time(Duration::from_secs(1));
    g.bench_with_input(
        BenchmarkId::new("vigil load+validate+triangulate", id),
        &bytes,
        |b, bytes| b.iter(|| black_box(pipeline(bytes, format))),
    );
    g.bench_with_input(BenchmarkId::new("spade raw CDT", id), &pts, |b, pts| {
        b.iter_batched(
            || (pts.clone(), edges.clone()),
            |(p, e)| black_box(spade_raw(p, e)),
            BatchSize::LargeInput,
        )
    });
    g.finish();
}

fn corpus(c: &mut Criterion) {
    let root = corpus_root::corpus_root().join("agplib");
    for (family, dir, stem) in [
        ("orthorand", "agp2009a-orthorand", "random"),
        ("randsimple", "agp2009a-simplerand", "randsimple"),
    ] {
        for n in [100, 1000, 2500] {
            let p = root.join(dir).join(format!("{stem}-{n}-1.pol"));
            let bytes = std::fs::read(&p).expect("corpus file");
            compare(
                c,
                &format!("triangulate/{family}"),
                &n.to_string(),
                &bytes,
                Format::Pol,
            );
        }
    }
}

fn pol_text(v: &[[i64; 2]]) -> String {
    let mut s = v.len().to_string();
    for p in v {
        s += &format!(" {} {}", p[0], p[1]);
    }
    s
}

fn generated(c: &mut Criterion) {
    let mut rng = vigil::testing::gen::Rng(1);
    let v = vigil::testing::gen::star(100_000, 1 << 30, &mut rng);
    compare(
        c,
        "triangulate/star",
        &v.len().to_string(),
        pol_text(&v).as_bytes(),
        Format::Pol,
    );
    let v = vigil::testing::gen::comb(25_000);
    compare(
        c,
        "triangulate/comb",
        &v.len().to_string(),
        pol_text(&v).as_bytes(),
        Format::Pol,
    );
}

criterion_group!(benches, corpus, generated);
criterion_main!(benches);

//! Distance fields of every guard's active demand set on 1000-vertex AGPLIB polygons at
//! r = 1/2, and exact δ at random rational points; counters of how each sign was settled.
//!
//!   cargo bench --bench geodesic
//!
//! Before the criterion groups a one-shot run prints, per polygon: the fields' build time,
//! the sites created, 1000 evaluations' time, and the sign counters per rung.

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, Criterion};
use std::hint::black_box;
use std::time::{Duration, Instant};
use vigil::exact::stats;
use vigil::exact::{Rational, SqrtSum};
use vigil::geodesic::{DistanceField, Metric};
use vigil::geom::curve::QPoint;
use vigil::geom::triangulate::Triangulator;
use vigil::geom::{Polygon, Triangulation};
use vigil::guards::classify::Classification;
use vigil::law::strategy::{SExtPiece, Strategy, Type2};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};
use vigil::testing::gen::Rng;

const FILES: [(&str, &str); 2] = [
    ("orthorand-1000", "agp2009a-orthorand/random-1000-1.pol"),
    (
        "randsimple-1000",
        "agp2009a-simplerand/randsimple-1000-1.pol",
    ),
];

/// A corpus file through the library pipeline, as the CLI reads it: loaded and validated,
/// triangulated, deployed (corpus files have no guards: the exact minimum) and classified.
fn load(file: &str) -> (Polygon, Triangulation, Classification) {
    let path = corpus_root::corpus_root().join("agplib").join(file);
    let source = Source::File {
        path: &path,
        format: None,
    };
    let p = Loaded::load(&source, Triangulator::Auto, &Limits::default())
        .and_then(|l| l.deploy(None))
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (p.loaded.scene.polygon, p.loaded.tri, p.classification)
}

/// The P_R demand set of every non-static guard at its active endpoint, up to d_M = r|h| with
/// r = 1/2 (the law needs δ only below d_M).
fn fields(
    poly: &Polygon,
    tri: &Triangulation,
    c: &Classification,
    metric: Metric,
) -> Vec<DistanceField> {
    let r = Rational::new(1.into(), 2.into());
    let vertices = vigil::geodesic::Vertices::of(poly);
    c.guards
        .iter()
        .filter_map(|g| {
            let alpha = g.active?;
            let j = usize::from(g.segment[1] == alpha);
            let [a, b] = g.segment.map(|v| poly.point(v));
            let h2 = (&a[0] - &b[0]) * (&a[0] - &b[0]) + (&a[1] - &b[1]) * (&a[1] - &b[1]);
            let d_m = SqrtSum::scaled_sqrt(r.clone(), &h2).ok()?;
            DistanceField::with_vertices(&vertices, tri, &g.p_r[j], metric, Some(d_m)).ok()
        })
        .collect()
}

fn points(poly: &Polygon, tri: &Triangulation, k: usize) -> Vec<QPoint> {
    let mut rng = Rng(42);
    (0..k)
        .map(|_| {
            let t = tri.triangles()[rng.below(tri.triangles().len())];
            let w = [rng.range(0, 9), rng.range(0, 9), rng.range(1, 9)];
            let s = w[0] + w[1] + w[2];
            let c = |i: usize| {
                (0..3).fold(Rational::from_integer(0.into()), |a, j| {
                    a + poly.point(t[j] as usize)[i].clone() * Rational::new(w[j].into(), s.into())
                })
            };
            [c(0), c(1)]
        })
        .collect()
}

fn one_shot() {
    for (name, file) in FILES {
        let (poly, tri, c) = load(file);
        stats::reset();
        let t0 = Instant::now();
        let fs = fields(&poly, &tri, &c, Metric::Geodesic);
        let build = t0.elapsed();
        let sites: usize = fs.iter().map(|f| f.site_count()).sum();
        let pts = points(&poly, &tri, 1000);
        let t1 = Instant::now();
        let mut evals = 0;
        for f in &fs {
            for p in pts.iter().take(1000 / fs.len().max(1) + 1) {
                black_box(f.distance(p));
                evals += 1;
            }
        }
        let eval = t1.elapsed();
        // The curves: s_ext = {δ = d_M} in every triangle, for every field.
        let t2 = Instant::now();
        let r = Rational::new(1.into(), 2.into());
        let mut pieces = 0;
        let vertices = vigil::geodesic::Vertices::of(&poly);
        for g in c.guards.iter().filter(|g| g.active.is_some()) {
            let [a, b] = g.segment.map(|v| poly.point(v));
            let h2 = (&a[0] - &b[0]) * (&a[0] - &b[0]) + (&a[1] - &b[1]) * (&a[1] - &b[1]);
            let d_m = SqrtSum::scaled_sqrt(r.clone(), &h2).expect("h > 0");
            let alpha = g.active.expect("filtered");
            let j = usize::from(g.segment[1] == alpha);
            let f = DistanceField::with_vertices(
                &vertices,
                &tri,
                &g.p_r[j],
                Metric::Geodesic,
                Some(d_m.clone()),
            )
            .expect("field");
            for t in 0..tri.triangles().len() {
                pieces += f.level_set(t, &d_m).len();
            }
        }
        let curves = t2.elapsed();
        let s = stats::snapshot();
        println!(
            "{name}: s_ext of every guard: {pieces} pieces in {:.1} ms (fields rebuilt on shared vertices)",
            curves.as_secs_f64() * 1e3
        );
        println!(
            "{name}: {} guards with a demand set, fields built in {:.1} ms ({sites} sites), {evals} evaluations in {:.1} ms ({:.1} µs each)",
            fs.len(),
            build.as_secs_f64() * 1e3,
            eval.as_secs_f64() * 1e3,
            eval.as_secs_f64() * 1e6 / evals.max(1) as f64
        );
        print_counters(&s);
        // The whole law as `vigil curves` builds it: every demand set (type-2 atoms
        // included), then every guard's s_ext (around the atoms too).
        stats::reset();
        let t3 = Instant::now();
        let law = Strategy::new(&poly, &tri, &c, &r, Metric::Geodesic, Type2::Exact).expect("law");
        let built = t3.elapsed();
        let atoms: usize = law.guards.iter().map(|g| g.atoms.len()).sum();
        let t4 = Instant::now();
        let (mut exact, mut around_atoms, mut complete) = (0, 0, true);
        for g in &law.guards {
            let e = g.s_ext(&tri);
            complete &= e.complete;
            for (_, p) in &e.pieces {
                match p {
                    SExtPiece::Exact(_) => exact += 1,
                    SExtPiece::Real(_) => around_atoms += 1,
                }
            }
        }
        let curves = t4.elapsed();
        println!(
            "{name}: the law (Strategy::new, --type2 exact): {:.1} ms, {} guards, {atoms} atoms; every s_ext: {:.1} ms, {exact} pieces + {around_atoms} around atoms (complete: {complete})",
            built.as_secs_f64() * 1e3,
            law.guards.len(),
            curves.as_secs_f64() * 1e3
        );
        print_counters(&stats::snapshot());
    }
}

fn print_counters(s: &stats::SignCounters) {
    for (rung, m) in [
        ("SqrtSum", s.sqrt_sum),
        ("OneRoot", s.one_root),
        ("Real", s.real),
    ] {
        println!(
            "  {rung:8} {:>9} signs: filter {} refinement {} symbolic zero {} separation bound {}",
            m.total(),
            m.filter,
            m.refinement,
            m.symbolic_zero,
            m.separation_bound
        );
    }
}

fn bench(c: &mut Criterion) {
    one_shot();
    let mut g = c.benchmark_group("geodesic");
    g.measurement_time(Duration::from_secs(4));
    g.sample_size(10);
    for (name, file) in FILES {
        let (poly, tri, cl) = load(file);
        let r = Rational::new(1.into(), 2.into());
        g.bench_function(format!("{name}/law-and-every-s_ext"), |b| {
            b.iter(|| {
                let law = Strategy::new(&poly, &tri, &cl, &r, Metric::Geodesic, Type2::Exact)
                    .expect("law");
                black_box(
                    law.guards
                        .iter()
                        .map(|g| g.s_ext(&tri).pieces.len())
                        .sum::<usize>(),
                )
            })
        });
        g.bench_function(format!("{name}/all-fields"), |b| {
            b.iter(|| black_box(fields(&poly, &tri, &cl, Metric::Geodesic).len()))
        });
        let fs = fields(&poly, &tri, &cl, Metric::Geodesic);
        let pts = points(&poly, &tri, 100);
        g.bench_function(format!("{name}/100-evaluations"), |b| {
            b.iter(|| {
                for (k, p) in pts.iter().enumerate() {
                    black_box(fs[k % fs.len()].distance(p));
                }
            })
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

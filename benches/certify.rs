//! `certify` (law + cells + regions + fixpoint + counterexample) on AGPLIB polygons of
//! n = 100, 1000, 2500 at r = 1/2 and r = 2, geodesic metric; and the verdict for k = 2, 3
//! intruders (`verify::multi::certify_k`) against k = 1, with the k-intruder search alone
//! (`verify::multi::find` over the cells) timed apart.
//!
//!   cargo bench --bench certify              # one-shot medians + criterion on n = 100
//!   VIGIL_BENCH_QUICK=1 cargo bench --bench certify   # one run each, no criterion
//!
//! The one-shot table prints, per polygon and ratio: the median of 3 runs of the law
//! (`Strategy::new`) and of `verdict::certify`, the verdict, cells and regions, and the sign
//! counters (per rung: double filter, refinement, symbolic zero, separation bound).

// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use criterion::{criterion_group, Criterion};
use std::hint::black_box;
use std::time::{Duration, Instant};
use vigil::exact::{stats, Rational};
use vigil::geodesic::Metric;
use vigil::geom::triangulate::Triangulator;
use vigil::geom::{Polygon, Triangulation};
use vigil::guards::classify::Classification;
use vigil::law::strategy::{Strategy, Type2};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};

const FILES: [(&str, &str); 6] = [
    ("orthorand-100", "agp2009a-orthorand/random-100-1.pol"),
    ("orthorand-1000", "agp2009a-orthorand/random-1000-1.pol"),
    ("orthorand-2500", "agp2009a-orthorand/random-2500-1.pol"),
    ("randsimple-100", "agp2009a-simplerand/randsimple-100-1.pol"),
    (
        "randsimple-1000",
        "agp2009a-simplerand/randsimple-1000-1.pol",
    ),
    (
        "randsimple-2500",
        "agp2009a-simplerand/randsimple-2500-1.pol",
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

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn one_shot(runs: usize) {
    for (name, file) in FILES {
        let (poly, tri, cl) = load(file);
        for r in [
            Rational::new(1.into(), 2.into()),
            Rational::from_integer(2.into()),
        ] {
            let (mut law_t, mut cert_t) = (Vec::new(), Vec::new());
            let mut summary = String::new();
            for _ in 0..runs {
                stats::reset();
                let t0 = Instant::now();
                let s = Strategy::new(&poly, &tri, &cl, &r, Metric::Geodesic, Type2::Exact)
                    .expect("law");
                let t1 = Instant::now();
                let v = vigil::verify::verdict::certify(&s, &tri, None);
                cert_t.push(t1.elapsed());
                law_t.push(t1 - t0);
                summary = match v {
                    Ok(v) => format!(
                        "{}, {} cells, {} regions, {} iterations",
                        if v.tracked() { "tracked" } else { "escapes" },
                        v.partition.cells.len(),
                        v.partition.regions.len(),
                        v.fixpoint.iterations
                    ),
                    Err(e) => format!("refused: {e}"),
                };
            }
            let (l, c) = (median(law_t), median(cert_t));
            println!(
                "{name} r = {r}: law {:.1} ms, certify {:.1} ms, total {:.1} ms: {summary}",
                l.as_secs_f64() * 1e3,
                c.as_secs_f64() * 1e3,
                (l + c).as_secs_f64() * 1e3
            );
            let s = stats::snapshot();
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
    }
}

/// k intruders: the median verdict time per k (a fresh law each run, its lazy fields timed
/// alike), and the search alone over an already built partition.
fn one_shot_k(runs: usize) {
    let r = Rational::new(1.into(), 2.into());
    for (name, file) in FILES {
        let (poly, tri, cl) = load(file);
        let mut line = format!("{name} r = {r}:");
        let mut base = None;
        for k in 1..=3usize {
            let mut t = Vec::new();
            let mut out = String::new();
            for _ in 0..runs {
                let s = Strategy::new(&poly, &tri, &cl, &r, Metric::Geodesic, Type2::Exact)
                    .expect("law");
                let t0 = Instant::now();
                let v = vigil::verify::multi::certify_k(&s, &tri, &[], k);
                t.push(t0.elapsed());
                out = match v {
                    Ok(v) => match &v.counterexample {
                        None => "tracked".into(),
                        Some(ce) => format!("escapes ({} helpers)", ce.helpers),
                    },
                    Err(e) => format!("refused: {e}"),
                };
            }
            let m = median(t).as_secs_f64() * 1e3;
            let b = *base.get_or_insert(m);
            line += &format!(" k={k} {m:.1} ms ({:.2}x) {out};", m / b.max(1e-9));
        }
        let s = Strategy::new(&poly, &tri, &cl, &r, Metric::Geodesic, Type2::Exact).expect("law");
        if let Ok(p) = vigil::verify::partition::partition(&s, &tri) {
            let t0 = Instant::now();
            let f = vigil::verify::multi::find(&s, &tri, &p, 3);
            line += &format!(
                " search alone (k = 3, {} cells): {:.2} ms, {}",
                p.cells.len(),
                t0.elapsed().as_secs_f64() * 1e3,
                if f.is_some() { "found" } else { "none" }
            );
        }
        println!("{line}");
    }
}

fn bench(c: &mut Criterion) {
    let quick = std::env::var_os("VIGIL_BENCH_QUICK").is_some();
    one_shot(if quick { 1 } else { 3 });
    one_shot_k(if quick { 1 } else { 3 });
    if quick {
        return;
    }
    let mut g = c.benchmark_group("certify");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(5));
    for (name, file) in FILES.iter().filter(|(n, _)| n.ends_with("-100")) {
        let (poly, tri, cl) = load(file);
        for r in [
            Rational::new(1.into(), 2.into()),
            Rational::from_integer(2.into()),
        ] {
            g.bench_function(format!("{name}/r={r}"), |b| {
                b.iter(|| {
                    let s = Strategy::new(&poly, &tri, &cl, &r, Metric::Geodesic, Type2::Exact)
                        .expect("law");
                    black_box(vigil::verify::verdict::certify(&s, &tri, None).is_ok())
                })
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("certify_k");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(5));
    for (name, file) in FILES.iter().filter(|(n, _)| n.ends_with("-100")) {
        let (poly, tri, cl) = load(file);
        let r = Rational::new(1.into(), 2.into());
        for k in 1..=3usize {
            g.bench_function(format!("{name}/r={r}/k={k}"), |b| {
                b.iter(|| {
                    let s = Strategy::new(&poly, &tri, &cl, &r, Metric::Geodesic, Type2::Exact)
                        .expect("law");
                    black_box(vigil::verify::multi::certify_k(&s, &tri, &[], k).is_ok())
                })
            });
        }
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

//! Partition one scene into cells and regions (for a profiler).
//!   cargo run --release --example profile_partition -- FILE RATIO [euclidean]
use vigil::geodesic::Metric;
use vigil::law::strategy::{Strategy, Type2};
use vigil::pipeline::{Loaded, Source};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let limits = vigil::limits::Limits::default();
    let source = Source::File {
        path: std::path::Path::new(&args[1]),
        format: None,
    };
    let r = vigil::io::number::parse_num(&args[2], &limits)
        .expect("ratio")
        .to_rational();
    let metric = if args.get(3).map(String::as_str) == Some("euclidean") {
        Metric::Euclidean
    } else {
        Metric::Geodesic
    };
    // The scene's guards, else the exact minimum; classified.
    let p = Loaded::load(&source, Default::default(), &limits)
        .and_then(|l| l.deploy(None))
        .unwrap_or_else(|e| panic!("{e}"));
    let (scene, tri) = (p.scene(), p.tri());
    // The law and the partition, each timed on its own.
    let t0 = std::time::Instant::now();
    let s = Strategy::new(
        &scene.polygon,
        tri,
        &p.classification,
        &r,
        metric,
        Type2::Exact,
    )
    .expect("law");
    let t1 = std::time::Instant::now();
    match vigil::verify::partition::partition(&s, tri) {
        Ok(p) => println!(
            "law {:?}, partition {:?}: {} cells, {} regions, uncovered: {}",
            t1 - t0,
            t1.elapsed(),
            p.cells.len(),
            p.regions.len(),
            p.first_uncovered().is_some()
        ),
        Err(e) => println!("law {:?}, partition: {e}", t1 - t0),
    }
}

//! Partition one scene into cells and regions (for a profiler).
//!   cargo run --release --example profile_partition -- FILE RATIO [euclidean]
use vigil::geodesic::Metric;
use vigil::law::strategy::{Strategy, Type2};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let limits = vigil::limits::Limits::default();
    let raw = vigil::io::read_file(std::path::Path::new(&args[1]), None, &limits).expect("read");
    let scene = vigil::scene::Scene::from_raw(&raw, &limits).expect("valid");
    let r = vigil::io::number::parse_num(&args[2], &limits)
        .expect("ratio")
        .to_rational();
    let metric = if args.get(3).map(String::as_str) == Some("euclidean") {
        Metric::Euclidean
    } else {
        Metric::Geodesic
    };
    let tri = scene
        .triangulation(Default::default())
        .expect("triangulation");
    let d = vigil::pipeline::deployment(&scene, &tri, None).expect("deployment");
    let c = vigil::guards::classify::classify(&scene.polygon, &tri, &d).expect("classify");
    let t0 = std::time::Instant::now();
    let s = Strategy::new(&scene.polygon, &tri, &c, &r, metric, Type2::Exact).expect("law");
    let t1 = std::time::Instant::now();
    match vigil::verify::partition::partition(&s, &tri) {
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

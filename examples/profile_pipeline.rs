//! Run load + validate + triangulate on one file many times (for a profiler).
//!   cargo run --release --example profile_pipeline -- FILE [ITERATIONS]
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = std::path::Path::new(&args[1]);
    let iters: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let bytes = std::fs::read(path).expect("read");
    let format = vigil::io::detect_format(path, &bytes).expect("format");
    let limits = vigil::limits::Limits::default();
    let t0 = std::time::Instant::now();
    let mut total = 0;
    let source = vigil::pipeline::Source::Bytes {
        bytes: &bytes,
        format,
    };
    for _ in 0..iters {
        let loaded = vigil::pipeline::Loaded::load(&source, Default::default(), &limits)
            .expect("a valid scene");
        total += loaded.tri.triangles().len();
    }
    println!(
        "{total} triangles, {:?} per run",
        t0.elapsed() / iters as u32
    );
}

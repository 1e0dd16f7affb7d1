//! Time each phase of load + validate + triangulate on one file (exact-double inputs).
//!   cargo run --release --example profile_phases -- FILE [ITERATIONS]
use std::time::{Duration, Instant};
use vigil::geom::coords::Coords;
use vigil::with_points;

fn raw_of(
    bytes: &[u8],
    format: vigil::io::Format,
    limits: &vigil::limits::Limits,
) -> Vec<[vigil::io::number::Num; 2]> {
    vigil::io::parse(bytes, format, limits)
        .expect("parse")
        .polygon
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = std::path::Path::new(&args[1]);
    let iters: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let bytes = std::fs::read(path).expect("read");
    let format = vigil::io::detect_format(path, &bytes).expect("format");
    let limits = vigil::limits::Limits::default();
    let mut t = [Duration::ZERO; 6];
    if std::env::var("ONLY_PARSE").is_ok() {
        for _ in 0..iters {
            std::hint::black_box(vigil::io::parse(&bytes, format, &limits).expect("parse"));
        }
        return;
    }
    if std::env::var("ONLY_TOPOLOGY").is_ok() {
        let poly =
            vigil::geom::Polygon::new(&raw_of(&bytes, format, &limits), &limits).expect("valid");
        let Coords::F64(pts) = poly.coords() else {
            panic!("not exact doubles")
        };
        let tris = vigil::geom::triangulate::cdt::triangulate(&poly, pts).expect("cdt");
        for _ in 0..iters {
            let t = vigil::geom::Triangulation::from_triangles(
                &poly,
                tris.clone(),
                vigil::geom::triangulation::Method::SpadeCdt,
            );
            std::hint::black_box(t.expect("topology"));
        }
        return;
    }
    if std::env::var("ONLY_VALIDATE").is_ok() {
        let raw = vigil::io::parse(&bytes, format, &limits).expect("parse");
        let (coords, _) = Coords::from_nums(&raw.polygon, &limits).expect("coords");
        for _ in 0..iters {
            with_points!(&coords, p => vigil::geom::validate::validate_ring(p, |_| String::new()))
                .expect("valid");
        }
        return;
    }
    for _ in 0..iters {
        let s = Instant::now();
        let raw = vigil::io::parse(&bytes, format, &limits).expect("parse");
        t[0] += s.elapsed();
        let s = Instant::now();
        let (coords, _) = Coords::from_nums(&raw.polygon, &limits).expect("coords");
        t[1] += s.elapsed();
        let s = Instant::now();
        with_points!(&coords, p => vigil::geom::validate::validate_ring(p, |_| String::new()))
            .expect("valid");
        t[2] += s.elapsed();
        let poly = vigil::geom::Polygon::new(&raw.polygon, &limits).expect("valid");
        let Coords::F64(pts) = poly.coords() else {
            panic!("not exact doubles")
        };
        let s = Instant::now();
        let tris = vigil::geom::triangulate::cdt::triangulate(&poly, pts).expect("cdt");
        t[3] += s.elapsed();
        let s = Instant::now();
        vigil::geom::triangulation::check_geometry(&poly, &tris).expect("geometry");
        t[4] += s.elapsed();
        let s = Instant::now();
        let tri = vigil::geom::Triangulation::from_triangles(
            &poly,
            tris,
            vigil::geom::triangulation::Method::SpadeCdt,
        )
        .expect("topology");
        t[5] += s.elapsed();
        std::hint::black_box(tri);
    }
    for (name, d) in [
        "parse",
        "coords",
        "validate",
        "spade+flood",
        "check geometry",
        "topology+fans",
    ]
    .iter()
    .zip(t)
    {
        println!("{name:>16}: {:?}", d / iters);
    }
}

//! The baseline of the process benchmark: parse a `.pol` file of plain numbers with
//! `str::parse::<f64>` and run spade's CDT, nothing else (no exactness, no validation).
//!   cargo run --release --example raw_spade -- star.pol
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};

fn main() {
    let path = std::env::args().nth(1).expect("usage: raw_spade FILE.pol");
    let text = std::fs::read_to_string(path).expect("read");
    let mut it = text.split_ascii_whitespace();
    let n: usize = it
        .next()
        .and_then(|s| s.parse().ok())
        .expect("vertex count");
    let mut v = Vec::with_capacity(n);
    for _ in 0..n {
        let x: f64 = it.next().and_then(|s| s.parse().ok()).expect("x");
        let y: f64 = it.next().and_then(|s| s.parse().ok()).expect("y");
        v.push(Point2::new(x, y));
    }
    let edges = (0..n).map(|i| [i, (i + 1) % n]).collect();
    let cdt =
        ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(v, edges).expect("cdt");
    println!("{}", cdt.num_inner_faces());
}

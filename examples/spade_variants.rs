//! Time spade's Delaunay/CDT constructions on a `.pol` file: the diagnostic behind
//! INTERPRETATIONS #19 (spade is quadratic on combs).
//!   cargo run --release --example gen_polygon -- comb 100000 > comb.pol
//!   cargo run --release --example spade_variants -- comb.pol        # INCREMENTAL=1: also
//!                                                                   # shuffled insertion (slow)
use spade::{ConstrainedDelaunayTriangulation, DelaunayTriangulation, Point2, Triangulation};
use std::time::Instant;

fn main() {
    let path = std::env::args()
        .nth(1)
        .expect("usage: spade_variants FILE.pol");
    let text = std::fs::read_to_string(path).expect("read");
    let mut it = text.split_ascii_whitespace();
    let n: usize = it.next().and_then(|s| s.parse().ok()).expect("n");
    let v: Vec<Point2<f64>> = (0..n)
        .map(|_| {
            let x: f64 = it.next().and_then(|s| s.parse().ok()).expect("x");
            let y: f64 = it.next().and_then(|s| s.parse().ok()).expect("y");
            Point2::new(x, y)
        })
        .collect();
    let edges: Vec<[usize; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
    let t = Instant::now();
    let dt = DelaunayTriangulation::<Point2<f64>>::bulk_load(v.clone()).expect("dt");
    println!(
        "bulk_load DT only: {:?} ({} faces)",
        t.elapsed(),
        dt.num_inner_faces()
    );
    if std::env::var("INCREMENTAL").is_ok() {
        let t = Instant::now();
        let mut rng = vigil::testing::gen::Rng(7);
        let mut order: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            order.swap(i, rng.below(i + 1));
        }
        let mut dt = DelaunayTriangulation::<Point2<f64>>::new();
        for &i in &order {
            dt.insert(v[i]).expect("insert");
        }
        println!(
            "incremental DT, shuffled: {:?} ({} faces)",
            t.elapsed(),
            dt.num_inner_faces()
        );
    }
    let t = Instant::now();
    let cdt =
        ConstrainedDelaunayTriangulation::<Point2<f64>>::bulk_load_cdt(v.clone(), edges.clone())
            .expect("cdt");
    println!(
        "bulk_load_cdt: {:?} ({} faces)",
        t.elapsed(),
        cdt.num_inner_faces()
    );
}

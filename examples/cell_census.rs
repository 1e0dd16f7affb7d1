//! Where a scene's cells come from: per triangle, its cell count and time, the largest first
//! (for finding the triangles that dominate a partition).
//!   cargo run --release --example cell_census -- FILE RATIO [euclidean] [TOP]
//! With PIECES_ONLY set: only the triangles with the most pieces, no cells.
use vigil::geodesic::Metric;
use vigil::law::strategy::{Strategy, Type2};
use vigil::pipeline::{Loaded, Source};
use vigil::verify::partition::{cells, Curves};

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
    let top: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(10);
    // The scene's guards, else the exact minimum; classified; the law at r.
    let p = Loaded::load(&source, Default::default(), &limits)
        .and_then(|l| l.deploy(None))
        .unwrap_or_else(|e| panic!("{e}"));
    let tri = p.tri();
    let s = p.law(&r, metric, Type2::Exact).expect("law");
    let curves = Curves::of(&s, tri);
    if let Some(t) = std::env::var("DUMP_REAL")
        .ok()
        .and_then(|t| t.parse::<usize>().ok())
    {
        // One line per `Real` piece of triangle t: its tag (guard, atom), kind, approximate
        // supporting curve and certified box.
        use vigil::geodesic::atom_level::RealLevelPiece;
        for (tag, p) in curves.real_pieces_in(t) {
            let curve = match p {
                RealLevelPiece::Segment(a, b) => {
                    format!("segment {:?} {:?}", a.to_f64_approx(), b.to_f64_approx())
                }
                RealLevelPiece::Arc { circle, .. } => format!(
                    "arc centre {:?} radius {:.9}",
                    circle.center().to_f64_approx(),
                    circle.radius().to_f64_approx()
                ),
            };
            println!("tag {tag}: {curve} box {:?}", p.bbox_f64());
        }
        return;
    }
    if std::env::var_os("PIECES_ONLY").is_some() {
        // Without cells: the triangles with the most pieces (exact, real, co-owners).
        let mut rows: Vec<(usize, (usize, usize, usize))> = (0..tri.triangles().len())
            .map(|t| (t, curves.pieces_in(t)))
            .collect();
        rows.sort_by_key(|r| std::cmp::Reverse(r.1 .0 + 4 * r.1 .1));
        for (t, k) in rows.iter().take(top) {
            println!("triangle {t}: {k:?} pieces (exact, real, co-owners)");
            println!(
                "  by guard (guard, exact, real): {:?}",
                curves.owners_in(*t)
            );
            let a = atoms_in(&s, *t);
            if !a.is_empty() {
                println!("  {} atoms (guard, constraints, corners)", a.len());
            }
        }
        return;
    }
    let mut rows = Vec::new();
    for t in 0..tri.triangles().len() {
        let t0 = std::time::Instant::now();
        let n = cells(&s, tri, &curves, t).map(|c| c.len()).unwrap_or(0);
        rows.push((n, t0.elapsed(), t, curves.pieces_in(t)));
    }
    let total: usize = rows.iter().map(|r| r.0).sum();
    rows.sort_by_key(|r| std::cmp::Reverse(r.1));
    println!("{total} cells in {} triangles", rows.len());
    for (n, dt, t, k) in rows.iter().take(top) {
        println!("triangle {t}: {n} cells, {k:?} pieces (exact, real, co-owners), {dt:?}");
        let a = atoms_in(&s, *t);
        if !a.is_empty() {
            println!(
                "  {} atoms (guard, constraints, corners): {:?}",
                a.len(),
                &a[..a.len().min(12)]
            );
        }
    }
}

fn atoms_in(s: &Strategy, t: usize) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    for (i, g) in s.guards.iter().enumerate() {
        for a in &g.atoms {
            if a.atom.triangle == t {
                out.push((i, a.atom.constraint_count(), a.atom.vertices().len()));
            }
        }
    }
    out
}

//! Build every guard's law on corpus polygons and report what `--type2 exact` did.
//!   cargo run --release --example sweep_strategy -- DIR [MAX_N] [RATIO] [geodesic|euclidean]
//! Prints one line per file (n, guards, atoms, milliseconds or the refusal) and a summary.
//! DIR defaults to the corpus's agplib/: VIGIL_CORPUS, else ../shared/corpus beside the crate,
//! else tests/data (a subset).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use std::path::{Path, PathBuf};
use vigil::geodesic::Metric;
use vigil::law::strategy::{Strategy, Type2};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dir = args
        .get(1)
        .map_or_else(|| corpus_root::corpus_root().join("agplib"), PathBuf::from);
    let max_n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200);
    let ratio = vigil::exact::rational::parse_rational(args.get(3).map_or("1/2", |s| s.as_str()))
        .expect("ratio");
    let metric = if args.get(4).is_some_and(|m| m == "euclidean") {
        Metric::Euclidean
    } else {
        Metric::Geodesic
    };
    let mut files: Vec<_> = walk(&dir);
    files.sort();
    let limits = Limits::default();
    let (mut ok, mut refused, mut with_atoms, mut atoms_total, mut two_total) = (0, 0, 0, 0, 0);
    let (mut checks, mut atom_checks) = (0usize, 0usize);
    let mut slowest = (0u128, String::new());
    for f in files {
        let source = Source::File {
            path: &f,
            format: None,
        };
        let Ok(loaded) = Loaded::load(&source, Default::default(), &limits) else {
            continue;
        };
        if loaded.scene.polygon.n() > max_n {
            continue;
        }
        let Ok(p) = loaded.deploy(None) else {
            continue;
        };
        let (scene, tri) = (p.scene(), p.tri());
        // The law alone is timed.
        let t0 = std::time::Instant::now();
        let s = Strategy::new(
            &scene.polygon,
            tri,
            &p.classification,
            &ratio,
            metric,
            Type2::Exact,
        );
        let ms = t0.elapsed().as_millis();
        let name = f.display().to_string();
        match s {
            Ok(s) => {
                ok += 1;
                let atoms: usize = s.guards.iter().map(|g| g.atoms.len()).sum();
                let two: usize = s
                    .guards
                    .iter()
                    .flat_map(|g| &g.atoms)
                    .filter(|a| a.atom.constraint_count() >= 2)
                    .count();
                two_total += two;
                for c in s.guards.iter().filter_map(|g| g.rest_check.checked()) {
                    checks += 1;
                    atom_checks += c.atom_distances.len();
                }
                atoms_total += atoms;
                with_atoms += usize::from(atoms > 0);
                println!(
                    "{name}: n {} guards {} atoms {atoms} (two {two}) {ms} ms",
                    scene.polygon.n(),
                    s.guards.len()
                );
            }
            Err(e) => {
                refused += 1;
                println!("{name}: refused ({e}) {ms} ms");
            }
        }
        if ms > slowest.0 {
            slowest = (ms, name);
        }
    }
    println!(
        "built {ok}, refused {refused}; {with_atoms} with atoms ({atoms_total} atoms, {two_total} cut by two co-coverers); {checks} two-sided checks, {atom_checks} atom distances in them; slowest {} ms ({})",
        slowest.0, slowest.1
    );
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    if let Ok(rd) = std::fs::read_dir(dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(walk(&p));
            } else if p.extension().is_some_and(|x| x == "pol") {
                out.push(p);
            }
        }
    }
    out
}

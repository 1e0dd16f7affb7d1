//! Every file of the shared corpus: the simple ones validate and triangulate (both
//! triangulators), the ones with holes are refused with the holes error.

mod common;

use std::path::{Path, PathBuf};
use vigil::error::Error;
use vigil::geom::triangulate::{triangulate, Triangulator};
use vigil::limits::Limits;
use vigil::scene::Scene;

fn corpus() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus")
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("corpus folder readable") {
        let p = e.expect("entry").path();
        if p.is_dir() {
            files(&p, out);
        } else if matches!(p.extension().and_then(|e| e.to_str()), Some("pol" | "wkt")) {
            out.push(p);
        }
    }
}

#[derive(serde::Deserialize)]
struct Manifest {
    path: String,
    n: usize,
    holes: usize,
    orientation: Option<String>,
}

#[test]
fn every_corpus_file() {
    let root = corpus();
    let mut all = Vec::new();
    files(&root, &mut all);
    all.sort();
    assert!(all.len() > 1000, "the corpus has {} files", all.len());
    let manifest: Vec<Manifest> = std::fs::read_to_string(root.join("MANIFEST.jsonl"))
        .expect("manifest")
        .lines()
        .map(|l| serde_json::from_str(l).expect("manifest line"))
        .collect();
    let limits = Limits::default();
    let (mut simple, mut holes) = (0, 0);
    for m in &manifest {
        let path = root.join(&m.path);
        let raw = vigil::io::read_file(&path, None, &limits);
        if m.holes > 0 {
            let e = raw.expect_err("a file with holes must be refused");
            assert!(matches!(e, Error::Parse(_)), "{}: {e}", m.path);
            assert!(
                e.to_string().contains(&format!("has {} hole", m.holes)),
                "{}: {e}",
                m.path
            );
            assert_eq!(e.exit_code(), 2);
            holes += 1;
            continue;
        }
        let raw = raw.unwrap_or_else(|e| panic!("{}: {e}", m.path));
        assert_eq!(raw.polygon.len(), m.n, "{}", m.path);
        let scene = Scene::from_raw(&raw, &limits).unwrap_or_else(|e| panic!("{}: {e}", m.path));
        if let Some(o) = &m.orientation {
            assert_eq!(scene.polygon.input_orientation().as_str(), o, "{}", m.path);
        }
        assert_eq!(
            common::shoelace2(&scene.polygon),
            scene.polygon.twice_area()
        );
        let auto = triangulate(&scene.polygon, Triangulator::Auto)
            .unwrap_or_else(|e| panic!("{}: {e}", m.path));
        common::assert_valid_triangulation(&scene.polygon, &auto);
        // The exact paths on every file too (they are the only paths for some of them).
        for how in [Triangulator::Monotone, Triangulator::Cdt] {
            let t = triangulate(&scene.polygon, how).unwrap_or_else(|e| panic!("{}: {e}", m.path));
            common::assert_valid_triangulation(&scene.polygon, &t);
        }
        // The minimum deployment: complete, within O'Rourke's bound, triangulation edges only.
        let d = vigil::deploy::minimum(&scene.polygon, &auto)
            .unwrap_or_else(|e| panic!("{}: {e}", m.path));
        assert!(
            d.guards.len() <= m.n / 4,
            "{}: {} guards",
            m.path,
            d.guards.len()
        );
        assert!(
            vigil::deploy::uncovered(&auto, &d.guards).is_empty(),
            "{}",
            m.path
        );
        assert!(
            d.guards
                .iter()
                .all(|g| auto.has_edge(&scene.polygon, g[0], g[1])),
            "{}",
            m.path
        );
        simple += 1;
    }
    assert_eq!(simple + holes, manifest.len());
    assert!(holes >= 8 && simple > 1000);
    // Every file on disk is in the manifest.
    assert_eq!(all.len(), manifest.len());
}

#[test]
fn randsimple_takes_the_exact_path_and_orthogonal_files_take_spade() {
    let root = corpus().join("agplib");
    let limits = Limits::default();
    let load = |p: &str| {
        Scene::from_raw(
            &vigil::io::read_file(&root.join(p), None, &limits).unwrap(),
            &limits,
        )
        .unwrap()
    };
    let s = load("agp2009a-simplerand/randsimple-2500-1.pol");
    assert!(!s.polygon.is_exact_double());
    assert_eq!(
        triangulate(&s.polygon, Triangulator::Auto)
            .unwrap()
            .method()
            .as_str(),
        "vigil-cdt"
    );
    let s = load("agp2009a-orthorand/random-2500-1.pol");
    assert!(s.polygon.is_exact_double());
    assert_eq!(
        triangulate(&s.polygon, Triangulator::Auto)
            .unwrap()
            .method()
            .as_str(),
        "spade-cdt"
    );
}

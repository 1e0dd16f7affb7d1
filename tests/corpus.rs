//! Every file of a corpus: the simple ones validate and triangulate (both triangulators), the
//! ones with holes are refused with the holes error. Always on the fixtures in `tests/data/`;
//! on the full corpus too when `VIGIL_CORPUS` names it.

mod common;

use common::{data, data_dir, full_corpus_or_skip};
use std::path::{Path, PathBuf};
use vigil::error::Error;
use vigil::geom::triangulate::{triangulate, Triangulator};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Source};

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

/// Check every file of the corpus at `root` against its `MANIFEST.jsonl`: (files on disk,
/// simple files checked, files with holes refused).
fn check_every_file(root: &Path) -> (usize, usize, usize) {
    let mut all = Vec::new();
    files(root, &mut all);
    all.sort();
    let manifest: Vec<Manifest> = std::fs::read_to_string(root.join("MANIFEST.jsonl"))
        .expect("manifest")
        .lines()
        .map(|l| serde_json::from_str(l).expect("manifest line"))
        .collect();
    let limits = Limits::default();
    let (mut simple, mut holes) = (0, 0);
    for m in &manifest {
        let path = root.join(&m.path);
        // Read, validated and triangulated (`Triangulator::Auto`) as `vigil validate` does.
        let source = Source::File {
            path: &path,
            format: None,
        };
        let loaded = Loaded::load(&source, Triangulator::Auto, &limits);
        if m.holes > 0 {
            let e = loaded.expect_err("a file with holes must be refused");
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
        let Loaded {
            raw,
            scene,
            tri: auto,
            ..
        } = loaded.unwrap_or_else(|e| panic!("{}: {e}", m.path));
        assert_eq!(raw.polygon.len(), m.n, "{}", m.path);
        assert!(
            scene.diagonals.is_none() && scene.guards.is_none(),
            "{}",
            m.path
        );
        if let Some(o) = &m.orientation {
            assert_eq!(scene.polygon.input_orientation().as_str(), o, "{}", m.path);
        }
        assert_eq!(
            common::shoelace2(&scene.polygon),
            scene.polygon.twice_area()
        );
        common::assert_valid_triangulation(&scene.polygon, &auto);
        // The exact paths on every file too (they are the only paths for some of them).
        for how in [Triangulator::Monotone, Triangulator::Cdt] {
            let t = triangulate(&scene.polygon, how).unwrap_or_else(|e| panic!("{}: {e}", m.path));
            common::assert_valid_triangulation(&scene.polygon, &t);
        }
        // The minimum deployment: complete, within O'Rourke's bound, triangulation edges only.
        let d = vigil::guards::deploy::minimum(&scene.polygon, &auto)
            .unwrap_or_else(|e| panic!("{}: {e}", m.path));
        assert!(
            d.guards.len() <= m.n / 4,
            "{}: {} guards",
            m.path,
            d.guards.len()
        );
        assert!(
            vigil::guards::deploy::uncovered(&auto, &d.guards).is_empty(),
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
    // Every file on disk is in the manifest.
    assert_eq!(all.len(), manifest.len());
    (all.len(), simple, holes)
}

#[test]
fn every_corpus_file() {
    // The fixtures: 107 files, 99 simple and all 8 of the corpus's files with holes.
    let (files, simple, holes) = check_every_file(&data_dir());
    assert!(files >= 107, "tests/data has {files} files");
    assert!(
        holes >= 8 && simple >= 99,
        "{simple} simple, {holes} with holes"
    );
    if let Some(root) = full_corpus_or_skip("every_corpus_file") {
        let (files, simple, holes) = check_every_file(&root);
        assert!(files > 1000, "the corpus has {files} files");
        assert!(
            holes >= 8 && simple > 1000,
            "{simple} simple, {holes} with holes"
        );
    }
}

/// The fixtures are the corpus's files unmodified, and their manifest lines the corpus's.
#[test]
fn fixtures_are_unmodified_corpus_copies() {
    let Some(root) = full_corpus_or_skip("fixtures_are_unmodified_corpus_copies") else {
        return;
    };
    let lines = |dir: &Path| -> Vec<String> {
        std::fs::read_to_string(dir.join("MANIFEST.jsonl"))
            .expect("manifest")
            .lines()
            .map(str::to_string)
            .collect()
    };
    let full = lines(&root);
    let mut copied = 0;
    for line in lines(&data_dir()) {
        assert!(full.contains(&line), "not a corpus manifest line: {line}");
        let m: Manifest = serde_json::from_str(&line).expect("manifest line");
        assert_eq!(
            std::fs::read(data(&m.path)).expect("fixture"),
            std::fs::read(root.join(&m.path)).expect("corpus file"),
            "{} differs from the corpus",
            m.path
        );
        copied += 1;
    }
    assert!(copied >= 107, "{copied} fixtures");
}

#[test]
fn randsimple_takes_the_exact_path_and_orthogonal_files_take_spade() {
    let root = data_dir().join("agplib");
    // Loaded as the CLI loads a scene: its triangulation is `Triangulator::Auto`'s.
    let s = common::loaded(root.join("agp2009a-simplerand/randsimple-2500-1.pol"));
    assert!(!s.scene.polygon.is_exact_double());
    assert_eq!(s.tri.method().as_str(), "vigil-cdt");
    let s = common::loaded(root.join("agp2009a-orthorand/random-2500-1.pol"));
    assert!(s.scene.polygon.is_exact_double());
    assert_eq!(s.tri.method().as_str(), "spade-cdt");
}

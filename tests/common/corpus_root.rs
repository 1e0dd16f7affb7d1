//! Where the benchmark polygons are: the fixtures committed under `tests/data/` (a subset of the
//! shared corpus, always present) and the full corpus named by `VIGIL_CORPUS`. Used by the tests
//! (through `common`) and by the benches and examples (`#[path]`-included).
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The fixture folder `tests/data/`.
pub fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// A file under `tests/data/`, by its path relative to the corpus root
/// (e.g. `agplib/agp2009a-orthorand/random-20-1.pol`).
pub fn data(rel: &str) -> PathBuf {
    data_dir().join(rel)
}

/// The full corpus: `VIGIL_CORPUS` if it is set and names a directory, else `None`.
pub fn full_corpus() -> Option<PathBuf> {
    let p = PathBuf::from(std::env::var_os("VIGIL_CORPUS")?);
    p.is_dir().then_some(p)
}

/// For benches and examples: `VIGIL_CORPUS`, else `../shared/corpus` beside the crate if it
/// exists, else `tests/data/` (only the fixtures' subset of the files).
pub fn corpus_root() -> PathBuf {
    full_corpus()
        .or_else(|| {
            let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus");
            p.is_dir().then_some(p)
        })
        .unwrap_or_else(data_dir)
}

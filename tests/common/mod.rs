//! Independent checks shared by the integration tests: everything recomputed from the raw
//! triangle list with exact rational arithmetic, not through the engine's own checks.
#![allow(dead_code)]

// The fixtures and the full corpus: `data(rel)`, `data_dir()`, `full_corpus()` (in their own
// file so that the benches and examples can include it too).
mod corpus_root;
#[allow(unused_imports)] // not every test binary uses each
pub use corpus_root::{data, data_dir, full_corpus};

use num_traits::Zero;
use std::collections::{HashMap, VecDeque};
use std::io::Write;
use std::path::{Path, PathBuf};
use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Sign};
use vigil::geom::triangulate::Triangulator;
use vigil::geom::{Polygon, Triangulation};
use vigil::limits::Limits;
use vigil::pipeline::{Loaded, Pipeline, Source};
use vigil::scene::Scene;

/// Run the `vigil` binary: (exit status, stdout, stderr).
pub fn vigil(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_vigil"))
        .args(args)
        .output()
        .expect("run vigil");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Twice the polygon area by the shoelace formula on input coordinates (absolute value).
pub fn shoelace2(poly: &Polygon) -> Rational {
    let n = poly.n();
    let mut s = Rational::zero();
    for i in 0..n {
        let a = poly.point(i);
        let b = poly.point((i + 1) % n);
        s += &a[0] * &b[1] - &b[0] * &a[1];
    }
    if s < Rational::zero() {
        -s
    } else {
        s
    }
}

/// Assert every property of a triangulation of `poly` that the issue names, recomputed.
pub fn assert_valid_triangulation(poly: &Polygon, tri: &Triangulation) {
    let n = poly.n();
    let tris = tri.triangles();
    assert_eq!(tris.len(), n - 2, "n - 2 triangles");
    let pts: Vec<[Rational; 2]> = (0..n).map(|i| poly.point(i)).collect();
    let mut area = Rational::zero();
    for t in tris {
        let [a, b, c] = t.map(|v| &pts[v as usize]);
        assert_eq!(
            orient2d_rational(a, b, c),
            Sign::Positive,
            "triangle {t:?} counter-clockwise"
        );
        area += (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0]);
    }
    assert_eq!(
        area,
        shoelace2(poly),
        "triangle areas sum to the polygon's area exactly"
    );
    // Edge multiplicities.
    let mut count: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
    for (ti, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            count.entry((a.min(b), a.max(b))).or_default().push(ti);
        }
    }
    for i in 0..n as u32 {
        let e = (i.min((i + 1) % n as u32), i.max((i + 1) % n as u32));
        assert_eq!(
            count.get(&e).map(|v| v.len()),
            Some(1),
            "polygon edge {e:?} in exactly one triangle"
        );
    }
    let mut diagonals: Vec<[u32; 2]> = Vec::new();
    for (&(a, b), ts) in &count {
        if !poly.is_edge(a as usize, b as usize) {
            assert_eq!(ts.len(), 2, "diagonal {a}-{b} in exactly two triangles");
            diagonals.push([a, b]);
        }
    }
    diagonals.sort();
    assert_eq!(diagonals.len(), n - 3, "n - 3 diagonals");
    assert_eq!(tri.diagonals(), &diagonals[..], "reported diagonals");
    // Dual graph: a tree (n - 3 edges, connected).
    let mut adj = vec![Vec::new(); tris.len()];
    for ts in count.values() {
        if ts.len() == 2 {
            adj[ts[0]].push(ts[1]);
            adj[ts[1]].push(ts[0]);
        }
    }
    let mut seen = vec![false; tris.len()];
    let mut q = VecDeque::from([0usize]);
    seen[0] = true;
    let mut reached = 1;
    while let Some(t) = q.pop_front() {
        for &u in &adj[t] {
            if !seen[u] {
                seen[u] = true;
                reached += 1;
                q.push_back(u);
            }
        }
    }
    assert_eq!(reached, tris.len(), "dual graph connected");
    let mut dual: Vec<[u32; 2]> = count
        .values()
        .filter(|ts| ts.len() == 2)
        .map(|ts| [ts[0].min(ts[1]) as u32, ts[0].max(ts[1]) as u32])
        .collect();
    dual.sort();
    let mut reported = tri.dual_edges();
    reported.sort();
    assert_eq!(reported, dual, "dual tree edges");
    // Fans: from the triangle with edge (v, next v) to the one with (prev v, v), consecutive
    // triangles sharing an edge at v, covering every triangle at v once.
    let has = |t: &[u32; 3], a: usize, b: usize| t.contains(&(a as u32)) && t.contains(&(b as u32));
    let mut corners = vec![0usize; n];
    for t in tris {
        for &v in t {
            corners[v as usize] += 1;
        }
    }
    for (v, &c) in corners.iter().enumerate() {
        let fan = tri.fan(v);
        assert_eq!(fan.len(), c, "fan of {v} covers its triangles");
        let first = &tris[fan[0] as usize];
        let last = &tris[fan[fan.len() - 1] as usize];
        assert!(
            has(first, v, poly.next(v)),
            "fan of {v} starts at edge (v, next v)"
        );
        assert!(
            has(last, poly.prev(v), v),
            "fan of {v} ends at edge (prev v, v)"
        );
        for w in fan.windows(2) {
            let (a, b) = (&tris[w[0] as usize], &tris[w[1] as usize]);
            let shared: Vec<u32> = a.iter().filter(|x| b.contains(x)).copied().collect();
            assert_eq!(shared.len(), 2, "consecutive fan triangles share an edge");
            assert!(shared.contains(&(v as u32)), "the shared edge is at v");
        }
    }
}

/// Does the closed segment [a, b] lie in the closed polygon? No proper crossing with an edge,
/// and the pieces between the polygon vertices lying on the segment have their midpoints in P.
pub fn visible(poly: &Polygon, a: &[Rational; 2], b: &[Rational; 2]) -> bool {
    use vigil::exact::predicates::Containment;
    if a == b {
        return poly.locate(a) != Containment::Outside;
    }
    let half = Rational::new(1.into(), 2.into());
    let (zero, one) = (Rational::zero(), Rational::from_integer(1.into()));
    let n = poly.n();
    let pts: Vec<[Rational; 2]> = (0..n).map(|i| poly.point(i)).collect();
    let d = [&b[0] - &a[0], &b[1] - &a[1]];
    let dd = &d[0] * &d[0] + &d[1] * &d[1];
    let mut cuts = vec![zero.clone(), one.clone()];
    for i in 0..n {
        let (e0, e1) = (&pts[i], &pts[(i + 1) % n]);
        let o1 = orient2d_rational(a, b, e0);
        let o2 = orient2d_rational(a, b, e1);
        let o3 = orient2d_rational(e0, e1, a);
        let o4 = orient2d_rational(e0, e1, b);
        let proper = o1 != Sign::Zero
            && o2 != Sign::Zero
            && o1 != o2
            && o3 != Sign::Zero
            && o4 != Sign::Zero
            && o3 != o4;
        if proper {
            return false;
        }
        if o1 == Sign::Zero {
            let t = ((&e0[0] - &a[0]) * &d[0] + (&e0[1] - &a[1]) * &d[1]) / &dd;
            if t > zero && t < one {
                cuts.push(t);
            }
        }
    }
    cuts.sort();
    cuts.dedup();
    cuts.windows(2).all(|w| {
        let t = (&w[0] + &w[1]) * &half;
        let m = [&a[0] + &t * &d[0], &a[1] + &t * &d[1]];
        poly.locate(&m) != Containment::Outside
    })
}

/// The full corpus for the whole-corpus part of the test `test`, or `None` after one line on
/// standard error saying that part is skipped and how to run it. (Written to the stderr handle,
/// not with `eprintln!`, so the test harness does not swallow it.)
pub fn full_corpus_or_skip(test: &str) -> Option<PathBuf> {
    let root = full_corpus();
    if root.is_none() {
        let why = match std::env::var_os("VIGIL_CORPUS") {
            Some(v) => format!(
                "VIGIL_CORPUS={} is not a directory",
                Path::new(&v).display()
            ),
            None => "VIGIL_CORPUS is not set".to_string(),
        };
        let _ = writeln!(
            std::io::stderr(),
            "{test}: full-corpus part skipped ({why}); \
             set VIGIL_CORPUS to the corpus folder (e.g. ../shared/corpus) to run it"
        );
    }
    root
}

/// A scene file (a path relative to the crate root, e.g. `examples/...`, or absolute, e.g.
/// `data(...)`) read and validated whole through the library pipeline, as the CLI does:
/// `Loaded::load` with the default triangulator and limits (the polygon, ratio and intruder,
/// the triangulation, and the scene's guards checked against it).
pub fn loaded(rel: impl AsRef<Path>) -> Loaded {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    let source = Source::File {
        path: &path,
        format: None,
    };
    Loaded::load(&source, Triangulator::Auto, &Limits::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A scene given as vigil-scene/1 JSON text, loaded through the pipeline like [`loaded`].
pub fn loaded_json(json: &str) -> Loaded {
    let source = Source::Bytes {
        bytes: json.as_bytes(),
        format: vigil::io::Format::Scene,
    };
    Loaded::load(&source, Triangulator::Auto, &Limits::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// The scene of a file ([`loaded`]).
pub fn load(rel: impl AsRef<Path>) -> Scene {
    loaded(rel).scene
}

/// A loaded scene deployed (`Loaded::deploy(None)`: the scene's guards, else the exact
/// minimum deployment) and classified.
pub fn deployed(loaded: Loaded) -> Pipeline {
    let name = loaded.path.as_ref().map(|p| p.display().to_string());
    loaded
        .deploy(None)
        .unwrap_or_else(|e| panic!("{}: {e}", name.as_deref().unwrap_or("the scene")))
}

/// A scene file through the pipeline up to the classification: [`loaded`], then
/// [`deployed`]. `.pol`/`.wkt` files have no guards of their own: they get the exact minimum.
pub fn pipeline(rel: impl AsRef<Path>) -> Pipeline {
    deployed(loaded(rel))
}

/// A scene already in hand (built or transformed in code) through the pipeline:
/// `Loaded::from_scene` (triangulated, its guards checked), then [`deployed`].
pub fn pipeline_of(scene: &Scene) -> Pipeline {
    deployed(
        Loaded::from_scene(scene.clone(), Triangulator::Auto).unwrap_or_else(|e| panic!("{e}")),
    )
}

/// The polygon's vertices, in order.
pub fn vertices(scene: &Scene) -> Vec<[Rational; 2]> {
    (0..scene.polygon.n())
        .map(|v| scene.polygon.point(v))
        .collect()
}

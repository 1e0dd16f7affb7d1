//! The repository's shape, checked: no source file over 1,000 lines, the argument parser
//! (clap) only in the command line, no `unsafe` anywhere, and the stages in their folders.

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

fn sources() -> Vec<(String, String)> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let rel = p.strip_prefix(&src).unwrap().display().to_string();
            (rel, std::fs::read_to_string(&p).unwrap())
        })
        .collect()
}

#[test]
fn no_source_file_over_a_thousand_lines() {
    let long: Vec<String> = sources()
        .iter()
        .filter(|(_, text)| text.lines().count() > 1000)
        .map(|(f, text)| format!("{f}: {} lines", text.lines().count()))
        .collect();
    assert!(long.is_empty(), "{long:?}");
}

#[test]
fn clap_only_in_the_command_line() {
    let files = sources();
    assert!(files.len() > 50, "the walk found the sources");
    let outside: Vec<&String> = files
        .iter()
        .filter(|(f, text)| !f.starts_with("cli/") && f != "main.rs" && text.contains("clap"))
        .map(|(f, _)| f)
        .collect();
    assert!(outside.is_empty(), "clap outside cli/: {outside:?}");
    // And the command line does use it (the check is not vacuous).
    assert!(files
        .iter()
        .any(|(f, t)| f == "cli/mod.rs" && t.contains("clap::")));
}

#[test]
fn unsafe_code_is_forbidden() {
    let files = sources();
    let lib = &files.iter().find(|(f, _)| f == "lib.rs").unwrap().1;
    assert!(lib.contains("#![forbid(unsafe_code)]"));
    let main = &files.iter().find(|(f, _)| f == "main.rs").unwrap().1;
    assert!(
        main.contains("#![forbid(unsafe_code)]"),
        "main.rs forbids unsafe too"
    );
}

#[test]
fn stages_live_in_their_folders() {
    let files: Vec<String> = sources().into_iter().map(|(f, _)| f).collect();
    for f in [
        "pipeline.rs",
        "guards/deploy.rs",
        "guards/classify.rs",
        "law/strategy.rs",
        "law/sim.rs",
        "verify/verdict.rs",
        "verify/reach.rs",
        "verify/partition/mod.rs",
        "rmax/mod.rs",
        "plan/mod.rs",
        "output/mod.rs",
        "testing/gen.rs",
    ] {
        assert!(files.iter().any(|x| x == f), "src/{f} missing");
    }
    // Nothing but the crate root, the binary, the pipeline and the cross-cutting error,
    // limit and scene types at the top level.
    let top: Vec<&String> = files.iter().filter(|f| !f.contains('/')).collect();
    assert_eq!(
        top,
        [
            "error.rs",
            "lib.rs",
            "limits.rs",
            "main.rs",
            "pipeline.rs",
            "scene.rs"
        ],
        "top-level source files"
    );
}

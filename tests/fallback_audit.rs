//! Issue 19 §3: no silent defaults. Every `unwrap_or`, `unwrap_or_else` and
//! `unwrap_or_default` in the library (outside `fuzzing.rs` and unit-test modules) either
//! became a typed error or carries a one-line comment, `// Invariant: …`, on its line or in
//! the comment block directly above it, naming why the fallback value is the right answer.
//! This test keeps the class from coming back: a new fallback without its argument fails it.

use std::path::{Path, PathBuf};

const MARK: &str = "Invariant:";
const CALLS: [&str; 3] = [".unwrap_or(", ".unwrap_or_else(", ".unwrap_or_default("];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("src/ is readable")
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The lines of `text` before its unit-test module (a `#[cfg(test)]` at column 0 followed by
/// `mod`, by convention the end of a file).
fn library_lines(text: &str) -> Vec<&str> {
    let lines: Vec<&str> = text.lines().collect();
    let end = (0..lines.len())
        .find(|&i| {
            lines[i].starts_with("#[cfg(test)]")
                && lines
                    .get(i + 1)
                    .is_some_and(|l| l.starts_with("mod ") || l.starts_with("pub mod "))
        })
        .unwrap_or(lines.len());
    lines[..end].to_vec()
}

/// Whether the fallback on line `i` is argued: the mark on the line itself or in the
/// contiguous `//` comment lines directly above it; for a call on a continuation line
/// (`.unwrap_or(…)` in a method chain), also on the chain's lines and above its head.
fn argued(lines: &[&str], i: usize) -> bool {
    if lines[i].contains(MARK) {
        return true;
    }
    let mut chain = lines[i].trim_start().starts_with('.');
    let mut j = i;
    while j > 0 {
        j -= 1;
        let l = lines[j].trim_start();
        if l.starts_with("//") {
            if l.contains(MARK) {
                return true;
            }
        } else if chain {
            if l.contains(MARK) {
                return true;
            }
            chain = l.starts_with('.');
        } else {
            return false;
        }
    }
    false
}

fn offenders() -> (usize, Vec<String>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let mut total = 0;
    let mut bad = Vec::new();
    for f in files {
        if f.ends_with("fuzzing.rs") {
            continue;
        }
        let text = std::fs::read_to_string(&f).expect("source file is UTF-8");
        let lines = library_lines(&text);
        for (i, l) in lines.iter().enumerate() {
            let code = l.split("//").next().unwrap_or_default();
            let n = CALLS.iter().map(|c| code.matches(c).count()).sum::<usize>();
            if n == 0 {
                continue;
            }
            total += n;
            if !argued(&lines, i) {
                bad.push(format!(
                    "{}:{}: {}",
                    f.strip_prefix(&root).unwrap_or(&f).display(),
                    i + 1,
                    l.trim()
                ));
            }
        }
    }
    (total, bad)
}

#[test]
fn every_fallback_in_the_library_names_its_invariant() {
    let (total, bad) = offenders();
    assert!(
        bad.is_empty(),
        "{} of {total} fallbacks without a `// {MARK} …` comment (or make them typed errors):\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn the_audit_sees_a_fallback_and_its_argument() {
    let src = "fn f() {\n    let a = x.unwrap_or(0);\n    // Invariant: y is never empty.\n    let b = y\n        // still argued\n        .unwrap_or(1);\n    let c = z.unwrap_or_default(); // Invariant: z's default is the empty set.\n}\n#[cfg(test)]\nmod tests {\n    fn g() { q.unwrap_or(2); }\n}\n";
    let lines = library_lines(src);
    assert_eq!(lines.len(), 8, "the test module is not library code");
    let flagged: Vec<usize> = (0..lines.len())
        .filter(|&i| CALLS.iter().any(|c| lines[i].contains(c)))
        .filter(|&i| !argued(&lines, i))
        .collect();
    assert_eq!(
        flagged,
        vec![1],
        "only the bare `x.unwrap_or(0)` is unargued"
    );
}

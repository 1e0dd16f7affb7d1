//! The k-intruder verdict over scene files: per file and ratio, the verdict for k = 1, 2, 3
//! (scene guards, else the DP minimum), the helpers the counterexample needs and the time of
//! each verdict.
//!   cargo run --release --example intruders_corpus -- [--ratio R]... [--k K] FILE...
use std::time::Instant;
use vigil::pipeline::{Loaded, Source};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut ratios, mut files, mut kmax) = (Vec::new(), Vec::new(), 3usize);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--ratio" => ratios.extend(
                it.next()
                    .and_then(|s| vigil::exact::rational::parse_rational(s)),
            ),
            "--k" => kmax = it.next().and_then(|s| s.parse().ok()).unwrap_or(kmax),
            f => files.push(f.to_string()),
        }
    }
    if ratios.is_empty() {
        ratios = vec![vigil::exact::Rational::new(1.into(), 8.into())];
    }
    let limits = vigil::limits::Limits::default();
    for f in &files {
        let path = std::path::Path::new(f);
        let source = Source::File { path, format: None };
        let p =
            match Loaded::load(&source, Default::default(), &limits).and_then(|l| l.deploy(None)) {
                Ok(p) => p,
                Err(e) => {
                    println!("{f}: {e}");
                    continue;
                }
            };
        let types: Vec<u8> = p.classification.guards.iter().map(|g| g.gtype).collect();
        for r in &ratios {
            let s = match p.law(r, vigil::geodesic::Metric::Geodesic, Default::default()) {
                Ok(s) => s,
                Err(e) => {
                    println!("{f}: {e}");
                    continue;
                }
            };
            let mut line = format!(
                "{f} n={} guards={} types={types:?} r={}:",
                p.scene().polygon.n(),
                types.len(),
                vigil::exact::rational::format_rational(r)
            );
            for k in 1..=kmax {
                let t0 = Instant::now();
                match p.verdict_k(&s, k) {
                    Ok(v) => {
                        let ms = t0.elapsed().as_secs_f64() * 1e3;
                        match &v.counterexample {
                            None => line += &format!(" k{k}=T({ms:.0}ms)"),
                            Some(ce) => {
                                line +=
                                    &format!(" k{k}=E[t{} h{}]({ms:.0}ms)", ce.triangle, ce.helpers)
                            }
                        }
                    }
                    Err(e) => line += &format!(" k{k}=ERR({e})"),
                }
            }
            println!("{line}");
        }
    }
}

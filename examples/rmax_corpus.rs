//! r_max over corpus families with their minimum deployments, and the paper's closed forms
//! compared against each answer.
//!   cargo run --release --example rmax_corpus -- FAMILY... [--max-n N] [--width W]
//!       [--intruders K]
//! FAMILY is a folder under the corpus's agplib/ (e.g. agp2009a-simplerand); the corpus is
//! VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (a subset).
// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use std::cmp::Ordering;
use vigil::pipeline::{Loaded, Source};
use vigil::rmax::{rmax, Rmax, RmaxOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut max_n = 200usize;
    let mut width = vigil::exact::Rational::new(1.into(), 1_000_000_000_000i64.into());
    let mut families = Vec::new();
    let mut intruders = 1usize;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--max-n" => max_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(max_n),
            "--intruders" => {
                intruders = it.next().and_then(|s| s.parse().ok()).unwrap_or(intruders)
            }
            "--width" => {
                width = it
                    .next()
                    .and_then(|s| vigil::exact::rational::parse_rational(s))
                    .unwrap_or(width)
            }
            f => families.push(f.to_string()),
        }
    }
    let root = corpus_root::corpus_root().join("agplib");
    let limits = vigil::limits::Limits::default();
    let (mut zero, mut inf, mut bracket, mut refused) = (0, 0, 0, 0);
    let (mut rp_total, mut rp_ok, mut rp_tight) = (0, 0, 0);
    let (mut pairs_total, mut pairs_checked, mut pairs_ok, mut pairs_inside) = (0, 0, 0, 0);
    let mut decisions = 0usize;
    for fam in &families {
        let mut files: Vec<_> = std::fs::read_dir(root.join(fam))
            .expect("family folder")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .collect();
        files.sort();
        for path in files {
            let Some(n) = path
                .file_stem()
                .and_then(|s| s.to_str())
                .and_then(|s| s.rsplit('-').nth(1))
                .and_then(|s| s.parse::<usize>().ok())
            else {
                continue;
            };
            if n > max_n {
                continue;
            }
            // The minimum deployment (corpus files have no guards of their own), classified.
            let source = Source::File {
                path: &path,
                format: None,
            };
            let p = Loaded::load(&source, Default::default(), &limits)
                .and_then(|l| l.deploy(None))
                .unwrap_or_else(|e| panic!("{e}"));
            let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
            let opts = RmaxOptions {
                width: width.clone(),
                metric: vigil::geodesic::Metric::Geodesic,
                type2: vigil::law::strategy::Type2::Exact,
                max_decisions: 200,
                intruders,
            };
            let t0 = std::time::Instant::now();
            let name = path.file_name().and_then(|s| s.to_str()).unwrap_or("?");
            // `rmax::rmax` itself (timed), from every start.
            let r = match rmax(&scene.polygon, tri, c, None, &opts, &mut |_| {}) {
                Ok(r) => r,
                Err(e) => {
                    refused += 1;
                    println!("{fam}/{name}: {e}");
                    continue;
                }
            };
            decisions += r.decisions.len();
            let lo = match &r.rmax {
                Rmax::Zero { .. } => {
                    zero += 1;
                    Some(vigil::exact::Rational::from_integer(0.into()))
                }
                Rmax::Infinite { .. } => {
                    inf += 1;
                    None
                }
                Rmax::Bracket { lo, .. } => {
                    bracket += 1;
                    Some(lo.clone())
                }
            };
            if let (Some((_, v)), Some(lo)) = (r.paper.r_prime_min(), &lo) {
                rp_total += 1;
                if v.cmp_rational(lo) != Ordering::Less {
                    rp_ok += 1;
                }
                let hi = r
                    .witness
                    .as_ref()
                    .map(|w| w.0.clone())
                    .or_else(|| r.multi_witness.as_ref().map(|w| w.0.clone()));
                if hi.is_some_and(|h| v.cmp_rational(&h) != Ordering::Greater) {
                    rp_tight += 1; // r' inside the bracket: it is r_max
                }
            }
            let witness = r
                .witness
                .as_ref()
                .map(|(h, ce)| (h, ce.triangle))
                .or_else(|| r.multi_witness.as_ref().map(|(h, ce)| (h, ce.triangle)));
            for p in &r.paper.pairs {
                pairs_total += 1;
                if let Some((h, t)) = witness {
                    if t == p.triangle {
                        pairs_checked += 1;
                        if p.value.cmp_rational(h) != Ordering::Greater {
                            pairs_ok += 1;
                            // In the bracket: r_(a,b) is r_max itself.
                            if lo
                                .as_ref()
                                .is_some_and(|l| p.value.cmp_rational(l) != Ordering::Less)
                            {
                                pairs_inside += 1;
                            }
                        }
                    }
                }
            }
            println!(
                "{fam}/{name}: {:?}, {} decisions, {:.0} ms",
                r.rmax,
                r.decisions.len(),
                t0.elapsed().as_secs_f64() * 1e3
            );
        }
    }
    println!(
        "summary: {zero} zero, {inf} infinite, {bracket} brackets, {refused} refused; {decisions} decisions"
    );
    println!(
        "r': {rp_total} scenes with a two-sided type-1 guard; consistent (>= lo) in {rp_ok}; equal to r_max (inside the bracket) in {rp_tight}"
    );
    println!(
        "r_(a,b): {pairs_total} pairs; {pairs_checked} on the witness's triangle, <= hi in {pairs_ok}, inside the bracket (= r_max) in {pairs_inside}"
    );
}

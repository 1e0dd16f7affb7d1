//! Plans over corpus families at given ratios: the distribution of count / floor(n/4), how
//! often the DP minimum itself tracked, and how often the plan is proven optimal.
//!   cargo run --release --example plan_corpus -- FAMILY... [--min-n N] [--max-n N] [--per-n K]
//!       [--ratio R]...
//! (`--per-n K`: only the first K instances of each size, in file-name order.)
//! FAMILY is a folder under the corpus's agplib/; the corpus is VIGIL_CORPUS, else
//! ../shared/corpus beside the crate, else tests/data (a subset).
// The corpus root: VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data (the
// fixtures' subset only).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use vigil::pipeline::{Loaded, Source};
use vigil::plan::{plan, PlanOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut max_n, mut ratios, mut families) = (100usize, Vec::new(), Vec::new());
    let (mut min_n, mut per_n) = (0usize, usize::MAX);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--max-n" => max_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(max_n),
            "--min-n" => min_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(min_n),
            "--per-n" => per_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(per_n),
            "--ratio" => ratios.extend(
                it.next()
                    .and_then(|s| vigil::exact::rational::parse_rational(s)),
            ),
            f => families.push(f.to_string()),
        }
    }
    if ratios.is_empty() {
        ratios = vec![
            vigil::exact::Rational::new(1.into(), 8.into()),
            vigil::exact::Rational::new(1.into(), 2.into()),
        ];
    }
    let root = corpus_root::corpus_root().join("agplib");
    let limits = vigil::limits::Limits::default();
    for r in &ratios {
        let (mut runs, mut failed, mut min_ok, mut optimal, mut calls) = (0, 0, 0, 0, 0usize);
        let (mut steer_ok, mut zero_decided, mut min_zero_free, mut steer_zero_free) = (0, 0, 0, 0);
        let (mut over_lb, t_all) = (0.0f64, std::time::Instant::now());
        let mut ratio_sum = 0.0f64;
        let mut hist = std::collections::BTreeMap::new();
        for fam in &families {
            let mut files: Vec<_> = std::fs::read_dir(root.join(fam))
                .expect("family folder")
                .filter_map(|e| e.ok().map(|e| e.path()))
                .collect();
            files.sort();
            let mut taken = std::collections::BTreeMap::new();
            for path in files {
                let source = Source::File {
                    path: &path,
                    format: None,
                };
                let Loaded { scene, tri, .. } = Loaded::load(&source, Default::default(), &limits)
                    .unwrap_or_else(|e| panic!("{e}"));
                let n = scene.polygon.n();
                if n > max_n || n < min_n {
                    continue;
                }
                let k = taken.entry(n).or_insert(0usize);
                if *k >= per_n {
                    continue;
                }
                *k += 1;
                let opts = PlanOptions {
                    ratio: r.clone(),
                    metric: vigil::geodesic::Metric::Geodesic,
                    type2: vigil::law::strategy::Type2::Exact,
                    max_guards: None,
                    intruders: 1,
                };
                runs += 1;
                match plan(&scene.polygon, &tri, None, &opts, &mut |_, _| {}) {
                    Ok(p) => {
                        let q = p.guards.len() as f64 / (scene.polygon.n() / 4).max(1) as f64;
                        ratio_sum += q;
                        *hist.entry((q * 4.0).round() as i64).or_insert(0) += 1;
                        min_ok += usize::from(p.minimum_tracked);
                        steer_ok += usize::from(p.steered_tracked);
                        zero_decided += p.zero_decided;
                        min_zero_free += usize::from(p.minimum_zero == 0);
                        steer_zero_free += usize::from(p.steered_zero == 0);
                        over_lb += p.guards.len() as f64 / p.lower_bound.max(1) as f64;
                        optimal += usize::from(p.optimal);
                        calls += p.certify_calls;
                    }
                    Err(e) => {
                        failed += 1;
                        println!("{}: {e}", path.display());
                    }
                }
            }
        }
        let ok = runs - failed;
        println!(
            "r = {}: {runs} scenes, {failed} refused; mean count/floor(n/4) = {:.3}; DP minimum already tracked in {min_ok}; proven optimal in {optimal}; {calls} verdicts",
            vigil::exact::rational::format_rational(r),
            ratio_sum / ok.max(1) as f64
        );
        let h: Vec<String> = hist
            .iter()
            .map(|(k, v)| format!("{:.2}: {v}", *k as f64 / 4.0))
            .collect();
        println!("  count/floor(n/4), rounded to quarters: {}", h.join(", "));
        println!(
            "  mean count/lower bound = {:.3}; zero-free: DP minimum {min_zero_free}, steered start {steer_zero_free}; steered start tracked in {steer_ok}; {zero_decided} repairs/rejections decided without a verdict; {:.1} s",
            over_lb / ok.max(1) as f64,
            t_all.elapsed().as_secs_f64()
        );
    }
}

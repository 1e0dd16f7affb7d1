//! Plans over corpus families at given ratios: the distribution of count / floor(n/4), how
//! often the DP minimum itself tracked, and how often the plan is proven optimal.
//!   cargo run --release --example plan_corpus -- FAMILY... [--max-n N] [--ratio R]...
use vigil::plan::{plan, PlanOptions};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut max_n, mut ratios, mut families) = (100usize, Vec::new(), Vec::new());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--max-n" => max_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(max_n),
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
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus/agplib");
    let limits = vigil::limits::Limits::default();
    for r in &ratios {
        let (mut runs, mut failed, mut min_ok, mut optimal, mut calls) = (0, 0, 0, 0, 0usize);
        let mut ratio_sum = 0.0f64;
        let mut hist = std::collections::BTreeMap::new();
        for fam in &families {
            let mut files: Vec<_> = std::fs::read_dir(root.join(fam))
                .expect("family folder")
                .filter_map(|e| e.ok().map(|e| e.path()))
                .collect();
            files.sort();
            for path in files {
                let raw = vigil::io::read_file(&path, None, &limits).expect("read");
                let scene = vigil::scene::Scene::from_raw(&raw, &limits).expect("valid");
                if scene.polygon.n() > max_n {
                    continue;
                }
                let tri = scene
                    .triangulation(Default::default())
                    .expect("triangulation");
                let opts = PlanOptions {
                    ratio: r.clone(),
                    metric: vigil::geodesic::Metric::Geodesic,
                    type2: vigil::strategy::Type2::Exact,
                    max_guards: None,
                };
                runs += 1;
                match plan(&scene.polygon, &tri, None, &opts, &mut |_, _| {}) {
                    Ok(p) => {
                        let q = p.guards.len() as f64 / (scene.polygon.n() / 4).max(1) as f64;
                        ratio_sum += q;
                        *hist.entry((q * 4.0).round() as i64).or_insert(0) += 1;
                        min_ok += usize::from(p.minimum_tracked);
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
    }
}

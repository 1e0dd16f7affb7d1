//! What k intruders cost on real polygons (issue 21): per scene with n <= --max-n, at ratio r,
//! for k = 1..=K: whether the DP minimum deployment tracks, the time of its exact verdict, and
//! the size of a plan that certifiably tracks (`plan --intruders k`); then a table per size
//! bucket: mean plan / floor(n/4), mean plan / DP minimum, and verdict time against k = 1.
//!   cargo run --release --example intruders_findings -- [--max-n N] [--per-n M] [--ratio R]
//!       [--k K] [DIR]...
//! DIR defaults to the corpus's agplib families, floorplans and cgshop2025 (the corpus is
//! VIGIL_CORPUS, else ../shared/corpus beside the crate, else tests/data).
#[path = "../tests/common/corpus_root.rs"]
mod corpus_root;
use std::collections::BTreeMap;
use std::time::Instant;
use vigil::pipeline::{Loaded, Source};

#[derive(Default)]
struct Bucket {
    scenes: usize,
    /// Per k: DP minimum tracked, plans found, sum of plan/floor(n/4), of plan/min, verdict ms,
    /// plans refused.
    min_tracked: Vec<usize>,
    plans: Vec<usize>,
    over_quarter: Vec<f64>,
    over_min: Vec<f64>,
    ms: Vec<f64>,
    refused: Vec<usize>,
    /// Per k, on the plan for k (which tracks k intruders, so the search scans every
    /// triangle): the verdict for one intruder and for k, in ms.
    plan_ms1: Vec<f64>,
    plan_msk: Vec<f64>,
}

fn files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut v: Vec<_> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
    v.sort();
    for p in v {
        if p.is_dir() {
            files(&p, out);
        } else if matches!(
            p.extension().and_then(|e| e.to_str()),
            Some("pol" | "wkt" | "json")
        ) {
            out.push(p);
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut max_n, mut per_n, mut kmax) = (200usize, usize::MAX, 3usize);
    let mut ratio = vigil::exact::Rational::new(1.into(), 8.into());
    let mut dirs = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--max-n" => max_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(max_n),
            "--per-n" => per_n = it.next().and_then(|s| s.parse().ok()).unwrap_or(per_n),
            "--k" => kmax = it.next().and_then(|s| s.parse().ok()).unwrap_or(kmax),
            "--ratio" => {
                if let Some(r) = it
                    .next()
                    .and_then(|s| vigil::exact::rational::parse_rational(s))
                {
                    ratio = r;
                }
            }
            d => dirs.push(std::path::PathBuf::from(d)),
        }
    }
    if dirs.is_empty() {
        let root = corpus_root::corpus_root();
        dirs = vec![
            root.join("agplib"),
            root.join("floorplans"),
            root.join("cgshop2025"),
        ];
    }
    let mut all = Vec::new();
    for d in &dirs {
        files(d, &mut all);
    }
    let limits = vigil::limits::Limits::default();
    let bucket_of = |n: usize| match n {
        0..=20 => (0, "n <= 20"),
        21..=50 => (1, "21-50"),
        51..=100 => (2, "51-100"),
        _ => (3, "101-200"),
    };
    let mut buckets: BTreeMap<(u8, &str), Bucket> = BTreeMap::new();
    let mut taken: BTreeMap<(String, usize), usize> = BTreeMap::new();
    let t_all = Instant::now();
    for path in all {
        let source = Source::File {
            path: &path,
            format: None,
        };
        let Ok(l) = Loaded::load(&source, Default::default(), &limits) else {
            continue; // not a simple polygon (the holes family): not this measurement's
        };
        let n = l.scene.polygon.n();
        if n > max_n {
            continue;
        }
        let fam = path
            .parent()
            .map(|p| p.display().to_string())
            .unwrap_or_default();
        let c = taken.entry((fam, n)).or_insert(0);
        if *c >= per_n {
            continue;
        }
        *c += 1;
        let Ok(p) = l.clone().deploy(None) else {
            continue;
        };
        let quarter = (n / 4).max(1) as f64;
        let min = p.deployment.guards.len().max(1) as f64;
        let b = buckets.entry(bucket_of(n)).or_default();
        if b.min_tracked.is_empty() {
            *b = Bucket {
                min_tracked: vec![0; kmax],
                plans: vec![0; kmax],
                over_quarter: vec![0.0; kmax],
                over_min: vec![0.0; kmax],
                ms: vec![0.0; kmax],
                refused: vec![0; kmax],
                plan_ms1: vec![0.0; kmax],
                plan_msk: vec![0.0; kmax],
                ..Bucket::default()
            };
        }
        b.scenes += 1;
        let mut line = format!("{} n={n} min={}", path.display(), p.deployment.guards.len());
        for k in 1..=kmax {
            // A fresh law per k: its fields are built lazily by the first verdict, which is
            // timed for every k alike.
            let law = match p.law(
                &ratio,
                vigil::geodesic::Metric::Geodesic,
                Default::default(),
            ) {
                Ok(s) => s,
                Err(e) => {
                    line += &format!(" law: {e}");
                    break;
                }
            };
            let t0 = Instant::now();
            let tracked = p.verdict_k(&law, k).map(|v| v.tracked());
            b.ms[k - 1] += t0.elapsed().as_secs_f64() * 1e3;
            if tracked.as_ref().is_ok_and(|t| *t) {
                b.min_tracked[k - 1] += 1;
            }
            let opts = vigil::plan::PlanOptions {
                ratio: ratio.clone(),
                metric: vigil::geodesic::Metric::Geodesic,
                type2: Default::default(),
                max_guards: None,
                intruders: k,
            };
            match vigil::plan::plan(&l.scene.polygon, &l.tri, None, &opts, &mut |_, _| {}) {
                Ok(plan) => {
                    if let Ok(pp) = l.clone().deploy(Some(&plan.guards)) {
                        for (kk, acc) in [(1, &mut b.plan_ms1[k - 1]), (k, &mut b.plan_msk[k - 1])]
                        {
                            let Ok(s) = pp.law(
                                &ratio,
                                vigil::geodesic::Metric::Geodesic,
                                Default::default(),
                            ) else {
                                continue;
                            };
                            let t0 = Instant::now();
                            let _ = pp.verdict_k(&s, kk);
                            *acc += t0.elapsed().as_secs_f64() * 1e3;
                        }
                    }
                    b.plans[k - 1] += 1;
                    b.over_quarter[k - 1] += plan.guards.len() as f64 / quarter;
                    b.over_min[k - 1] += plan.guards.len() as f64 / min;
                    line += &format!(
                        " k{k}:{}{}",
                        plan.guards.len(),
                        if tracked.is_ok_and(|t| t) { "T" } else { "E" }
                    );
                }
                Err(e) => {
                    b.refused[k - 1] += 1;
                    line += &format!(" k{k}:refused({e})");
                }
            }
        }
        println!("{line}");
    }
    println!(
        "\nr = {}, {:.0} s",
        vigil::exact::rational::format_rational(&ratio),
        t_all.elapsed().as_secs_f64()
    );
    println!("| n | scenes | k | DP minimum tracks | mean plan / floor(n/4) | mean plan / DP minimum | verdict ms (mean) | vs k = 1 | on the plan: k = 1 ms | k ms | ratio | plans refused |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for ((_, name), b) in &buckets {
        for k in 0..kmax {
            let ok = b.plans[k].max(1) as f64;
            println!(
                "| {name} | {} | {} | {} | {:.3} | {:.3} | {:.1} | {:.2} | {:.1} | {:.1} | {:.2} | {} |",
                b.scenes,
                k + 1,
                b.min_tracked[k],
                b.over_quarter[k] / ok,
                b.over_min[k] / ok,
                b.ms[k] / b.scenes.max(1) as f64,
                b.ms[k] / b.ms[0].max(1e-9),
                b.plan_ms1[k] / ok,
                b.plan_msk[k] / ok,
                b.plan_msk[k] / b.plan_ms1[k].max(1e-9),
                b.refused[k]
            );
        }
    }
}

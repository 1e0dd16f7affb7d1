//! `vigil::plan::plan` and `vigil plan`: every plan re-certified here independently, its size
//! against the DP lower bound, and against brute force on a small scene.
mod common;
use common::{data, loaded, loaded_json, vigil};
use vigil::exact::Rational;
use vigil::geodesic::Metric;
use vigil::geom::Triangulation;
use vigil::guards::deploy::{Deployment, Source};
use vigil::law::strategy::{Strategy, Type2};
use vigil::pipeline::Loaded;
use vigil::plan::{plan, PlanOptions};
use vigil::scene::Scene;

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

const HEXAGON: &str = r#"{"format": "vigil-scene/1",
 "polygon": [["0","0"],["1","-3"],["5","-3"],["5","0"],["4","3"],["0","3"]],
 "triangulation": [[0,3],[0,4],[1,3]]}"#;

/// An independent verdict on a deployment (checked complete, classified afresh).
fn tracked(
    scene: &Scene,
    tri: &Triangulation,
    guards: &[[usize; 2]],
    r: &Rational,
) -> Option<bool> {
    if !vigil::guards::deploy::uncovered(tri, guards).is_empty() {
        return None;
    }
    let d = Deployment {
        guards: guards.to_vec(),
        source: Source::Given,
    };
    let c = vigil::guards::classify::classify(&scene.polygon, tri, &d).ok()?;
    let s = Strategy::new(&scene.polygon, tri, &c, r, Metric::Geodesic, Type2::Exact).ok()?;
    vigil::verify::verdict::certify(&s, tri, scene.intruder.as_ref())
        .ok()
        .map(|v| v.tracked())
}

fn opts(r: Rational) -> PlanOptions {
    PlanOptions {
        ratio: r,
        metric: Metric::Geodesic,
        type2: Type2::Exact,
        max_guards: None,
        intruders: 1,
    }
}

/// Every edge of the triangulation (polygon edges and diagonals), smaller index first.
fn edges(tri: &Triangulation) -> Vec<[usize; 2]> {
    let mut out: Vec<[usize; 2]> = Vec::new();
    for t in tri.triangles() {
        for k in 0..3 {
            let (a, b) = (t[k] as usize, t[(k + 1) % 3] as usize);
            let e = [a.min(b), a.max(b)];
            if !out.contains(&e) {
                out.push(e);
            }
        }
    }
    out.sort();
    out
}

/// The hexagon (one guard suffices for completeness): at r = 1/2 a single guard can track
/// (the guard 0-3 has r_max = 3/5, `tests/rmax.rs`); at r = 7/10 brute force over all complete
/// one-guard deployments finds none that tracks, so a plan of two guards is optimal there.
#[test]
fn hexagon_plans_are_certified_and_optimal_by_brute_force() {
    let Loaded { scene, tri, .. } = loaded_json(HEXAGON);
    let all = edges(&tri);
    for (r, expect) in [(q(1, 2), 1usize), (q(7, 10), 2)] {
        let p = plan(&scene.polygon, &tri, None, &opts(r.clone()), &mut |_, _| {}).unwrap();
        assert_eq!(
            tracked(&scene, &tri, &p.guards, &r),
            Some(true),
            "plan at {r}"
        );
        assert_eq!(p.lower_bound, 1);
        // Brute force: the least k for which some complete k-subset of edges tracks.
        let mut best = None;
        'k: for k in 1..=3usize {
            let idx: Vec<usize> = (0..all.len()).collect();
            for combo in combinations(&idx, k) {
                let g: Vec<[usize; 2]> = combo.iter().map(|&i| all[i]).collect();
                if tracked(&scene, &tri, &g, &r) == Some(true) {
                    best = Some(k);
                    break 'k;
                }
            }
        }
        assert_eq!(best, Some(expect), "brute force at {r}");
        assert_eq!(p.guards.len(), expect, "plan at {r}: {:?}", p.guards);
    }
}

/// The issue's hand-made case: the hexagon's DP minimum (guard 3-4) has r_max = 0 (a zero
/// triangle; the verdict here says ESCAPES even at r = 1/1000), and steering finds a different
/// minimum deployment, the guard 0-3, that tracks at 1/2: one verdict in all.
#[test]
fn hexagon_minimum_has_rmax_zero_and_steering_finds_a_trackable_one() {
    let Loaded { scene, tri, .. } = loaded_json(HEXAGON);
    let min = vigil::guards::deploy::minimum(&scene.polygon, &tri)
        .unwrap()
        .guards;
    assert_eq!(min, vec![[3, 4]]);
    for r in [q(1, 1000), q(1, 2)] {
        assert_eq!(
            tracked(&scene, &tri, &min, &r),
            Some(false),
            "DP minimum at {r}"
        );
    }
    let p = plan(&scene.polygon, &tri, None, &opts(q(1, 2)), &mut |_, _| {}).unwrap();
    assert!(!p.minimum_tracked);
    assert!(p.minimum_zero >= 1);
    assert_eq!(p.steered_zero, 0);
    assert!(p.steered_tracked);
    assert_eq!(p.guards, vec![[0, 3]]);
    assert_eq!(p.certify_calls, 1);
    assert!(p.optimal);
    assert_eq!(tracked(&scene, &tri, &p.guards, &q(1, 2)), Some(true));
}

fn combinations(items: &[usize], k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for (i, &x) in items.iter().enumerate() {
        for mut rest in combinations(&items[i + 1..], k - 1) {
            rest.insert(0, x);
            out.push(rest);
        }
    }
    out
}

/// Corpus polygons whose minimum deployment has r_max = 0: plans at 1/8 and 1/2 track (an
/// independent verdict), are complete, and are never smaller than the DP lower bound.
#[test]
fn corpus_plans_track_under_an_independent_verdict() {
    for f in [
        "agp2009a-simplerand/randsimple-20-1.pol",
        "agp2009a-orthorand/random-20-3.pol",
        "agp2009a-rvk/randvon-20-2.pol",
    ] {
        let Loaded { scene, tri, .. } = loaded(data(&format!("agplib/{f}")));
        for r in [q(1, 8), q(1, 2)] {
            let p = plan(&scene.polygon, &tri, None, &opts(r.clone()), &mut |_, _| {}).unwrap();
            assert_eq!(
                tracked(&scene, &tri, &p.guards, &r),
                Some(true),
                "{f} at {r}"
            );
            assert!(p.guards.len() >= p.lower_bound);
            // Every repair answers a failing triangle, found by a verdict or a zero face, and
            // the final deployment had its own verdict.
            assert!(p.certify_calls >= 1);
            assert!(p.certify_calls + p.zero_decided > p.added);
            println!(
                "{f} at {r}: {} guards (lower bound {}), {} added, {} pruned, {} verdicts",
                p.guards.len(),
                p.lower_bound,
                p.added,
                p.pruned,
                p.certify_calls
            );
        }
    }
}

/// A polygon whose intermediate deployments used to hit refused verdicts (two deep `Real`
/// pieces nearly coinciding, before coincidences were decided exactly): every trial is now
/// decided, so the plan meets no refusal, and the final plan is TRACKED under an independent
/// verdict. (The steering on a refusal is still exercised below, by an unsupported B_t.)
#[test]
fn formerly_refused_trials_are_decided() {
    let f = "agp2009a-simplerand/randsimple-100-10.pol";
    let Loaded { scene, tri, .. } = loaded(data(&format!("agplib/{f}")));
    let r = q(1, 2);
    let p = plan(&scene.polygon, &tri, None, &opts(r.clone()), &mut |_, _| {}).unwrap();
    assert_eq!(tracked(&scene, &tri, &p.guards, &r), Some(true), "{f}");
    assert!(p.guards.len() >= p.lower_bound);
    assert_eq!(p.refused, 0, "{f}: a trial was refused");
}

/// A deployment whose type-2 B_t this version does not build (three co-coverers' level sets)
/// is answered like a refused triangle: the plan goes on and is TRACKED independently. (On
/// this scene the planner meets such a deployment; before, the plan ended with that error.)
#[test]
fn unsupported_type2_sets_steer_the_plan_instead_of_ending_it() {
    let f = "agp2009a-simplerand/randsimple-80-2.pol";
    let Loaded { scene, tri, .. } = loaded(data(&format!("agplib/{f}")));
    let r = q(1, 2);
    let p = plan(&scene.polygon, &tri, None, &opts(r.clone()), &mut |_, _| {}).unwrap();
    assert_eq!(tracked(&scene, &tri, &p.guards, &r), Some(true), "{f}");
    assert!(p.refused >= 1);
}

/// `--maximize-rmax` on the hexagon with one guard: the search is exhaustive, and brute force
/// here (r_max of every complete one-guard deployment, by `rmax::rmax` on its own
/// classification) agrees that no deployment has a larger proven lower end; the winner is the
/// guard 0-3 with r_max = 3/5 (`tests/rmax.rs`).
#[test]
fn maximize_rmax_matches_brute_force_on_the_hexagon() {
    use vigil::rmax::{rmax, Rmax, RmaxOptions};
    let Loaded { scene, tri, .. } = loaded_json(HEXAGON);
    let ropts = RmaxOptions {
        width: q(1, 1_000_000),
        metric: Metric::Geodesic,
        type2: Type2::Exact,
        max_decisions: 200,
        intruders: 1,
    };
    let opts = vigil::plan::maximize::MaxRmaxOptions {
        guards: Some(1),
        rmax: ropts.clone(),
        budget: 200,
    };
    let p = vigil::plan::maximize::maximize_rmax(&scene.polygon, &tri, &opts, &mut |_| {}).unwrap();
    assert!(p.exhaustive);
    assert_eq!(p.guards, vec![[0, 3]]);
    let Rmax::Bracket { lo, .. } = &p.report.rmax else {
        panic!("{:?}", p.report.rmax)
    };
    assert_eq!(lo, &q(3, 5));
    let mut best_lo = q(0, 1);
    let (mut complete, mut zero) = (0, 0);
    for e in edges(&tri) {
        if !vigil::guards::deploy::uncovered(&tri, &[e]).is_empty() {
            continue;
        }
        complete += 1;
        let d = Deployment {
            guards: vec![e],
            source: Source::Given,
        };
        let c = vigil::guards::classify::classify(&scene.polygon, &tri, &d).unwrap();
        let r = rmax(&scene.polygon, &tri, &c, None, &ropts, &mut |_| {}).unwrap();
        match r.rmax {
            Rmax::Zero { .. } => zero += 1,
            Rmax::Bracket { lo, .. } if lo > best_lo => best_lo = lo,
            Rmax::Infinite { .. } => panic!("{e:?} tracks at every ratio"),
            _ => {}
        }
    }
    assert_eq!(best_lo, q(3, 5));
    // Every complete candidate was bracketed or set aside by a zero triangle, and only
    // candidates that brute force also finds to have r_max = 0 can have been set aside.
    assert_eq!(p.candidates + p.zero_skipped, complete);
    assert!(p.zero_skipped <= zero);
    // And the planner's certified bracket is re-checked by two verdicts of our own.
    let Rmax::Bracket { lo, hi } = &p.report.rmax else {
        unreachable!()
    };
    assert_eq!(tracked(&scene, &tri, &p.guards, lo), Some(true));
    assert_eq!(tracked(&scene, &tri, &p.guards, hi), Some(false));
}

/// `vigil plan --json`: the shape, a plan that `certify --guards` confirms, `--max-guards`.
#[test]
fn plan_command_line() {
    let dir = std::env::temp_dir().join(format!("vigil-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hex = dir.join("hexagon.json");
    std::fs::write(&hex, HEXAGON).unwrap();
    let h = hex.to_str().unwrap();
    let (code, out, err) = vigil(&["plan", h, "--ratio", "7/10", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "tracked");
    assert_eq!(v["ratio"], "7/10");
    assert_eq!(v["count"], 2);
    assert_eq!(v["lower_bound"], 1);
    assert!(v["certify_calls"].as_u64().unwrap() >= 2);
    let guards: Vec<String> = v["guards"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| format!("{}-{}", g[0], g[1]))
        .collect();
    let (code, _, err) = vigil(&[
        "certify",
        h,
        "--ratio",
        "7/10",
        "--guards",
        &guards.join(","),
    ]);
    assert_eq!(code, 0, "certify confirms the plan: {err}");
    let (code, out, err) = vigil(&["plan", h, "--maximize-rmax", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rmax"]["lo"], "3/5", "{out}");
    assert_eq!(v["guards"], serde_json::json!([[0, 3]]));
    assert_eq!(v["exhaustive"], true);
    let (code, _, err) = vigil(&["plan", h, "--ratio", "7/10", "--max-guards", "1"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("--max-guards"), "{err}");
    // Fewer guards than any complete deployment: a usage error naming the minimum.
    let (code, _, err) = vigil(&["plan", h, "--maximize-rmax", "--count", "0"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--count 0") && err.contains("below 1"),
        "{err}"
    );
}

/// `--maximize-rmax` by local search (C(E, K) beyond the budget) on a corpus scene with more
/// guards than the minimum: the steered start and swaps reach a deployment with r_max > 0,
/// whose bracket our own verdicts confirm at both ends.
#[test]
fn maximize_rmax_local_search_finds_a_positive_bracket() {
    use vigil::rmax::{Rmax, RmaxOptions};
    let f = "agp2009a-simplerand/randsimple-40-1.pol";
    let Loaded { scene, tri, .. } = loaded(data(&format!("agplib/{f}")));
    let opts = vigil::plan::maximize::MaxRmaxOptions {
        guards: Some(9),
        rmax: RmaxOptions {
            width: q(1, 1_000_000),
            metric: Metric::Geodesic,
            type2: Type2::Exact,
            max_decisions: 200,
            intruders: 1,
        },
        budget: 30,
    };
    let p = vigil::plan::maximize::maximize_rmax(&scene.polygon, &tri, &opts, &mut |_| {}).unwrap();
    assert!(!p.exhaustive);
    assert_eq!(p.guards.len(), 9);
    assert!(p.candidates <= 30);
    let Rmax::Bracket { lo, hi } = &p.report.rmax else {
        panic!("{:?}", p.report.rmax)
    };
    assert!(lo > &q(0, 1));
    assert_eq!(tracked(&scene, &tri, &p.guards, lo), Some(true));
    assert_eq!(tracked(&scene, &tri, &p.guards, hi), Some(false));
}

/// A scene whose steered start's r_max search is refused as a limit: the local search goes
/// on to the start's complete swaps instead of failing (before, an internal error).
#[test]
fn maximize_rmax_survives_a_refused_start() {
    use vigil::rmax::RmaxOptions;
    let f = "agp2009a-simplerand/randsimple-40-3.pol";
    let Loaded { scene, tri, .. } = loaded(data(&format!("agplib/{f}")));
    let opts = vigil::plan::maximize::MaxRmaxOptions {
        guards: None,
        rmax: RmaxOptions {
            width: q(1, 1_000_000),
            metric: Metric::Geodesic,
            type2: Type2::Exact,
            max_decisions: 200,
            intruders: 1,
        },
        budget: 200,
    };
    let p = vigil::plan::maximize::maximize_rmax(&scene.polygon, &tri, &opts, &mut |_| {}).unwrap();
    let min = vigil::guards::deploy::minimum(&scene.polygon, &tri)
        .unwrap()
        .guards;
    assert_eq!(p.guards.len(), min.len());
    assert!(vigil::guards::deploy::uncovered(&tri, &p.guards).is_empty());
    assert!(p.candidates >= 1);
}

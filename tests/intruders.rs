//! Several intruders (issue 21): `verify::multi::certify_k`, `rmax --intruders`, checked
//! against hand-derived scenes, against a brute force over dense pairs of rational points
//! (the law evaluated exactly at each, combined here by its own rule: the largest a wins),
//! and by the monotonicity properties of `proofs/multi-intruder.md` §5.
mod common;
use common::vigil;
use proptest::prelude::*;
use vigil::exact::{Rational, Value};
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::geom::Triangulation;
use vigil::law::strategy::{State, Strategy, Type2};
use vigil::pipeline::Pipeline;
use vigil::rmax::{Rmax, RmaxOptions};
use vigil::verify::multi::{certify_k, MultiVerdict};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

fn hub() -> Pipeline {
    common::pipeline(data_fixture("hub.json"))
}

fn data_fixture(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/intruders")
        .join(name)
}

const HEXAGON: &str = r#"{"format": "vigil-scene/1",
 "polygon": [["0","0"],["1","-3"],["5","-3"],["5","0"],["4","3"],["0","3"]],
 "triangulation": [[0,3],[0,4],[1,3]],
 "guards": [[0,3]]}"#;

fn law(p: &Pipeline, r: &Rational) -> Strategy {
    p.law(r, Metric::Geodesic, Type2::Exact).unwrap()
}

fn verdict(p: &Pipeline, r: &Rational, k: usize) -> MultiVerdict {
    certify_k(&law(p, r), p.tri(), &[], k).unwrap()
}

fn rmax_k(p: &Pipeline, k: usize) -> vigil::rmax::RmaxReport {
    let opts = RmaxOptions {
        width: q(1, 1_000_000),
        metric: Metric::Geodesic,
        type2: Type2::Exact,
        max_decisions: 200,
        intruders: k,
    };
    p.rmax(&opts, &mut |_| {}).unwrap()
}

/// Squared Euclidean distance from p to the closed triangle abc (exact, rational): 0 inside,
/// else the least squared distance to its three edges.
fn dist2_triangle(p: &QPoint, t: [&QPoint; 3]) -> Rational {
    let cross = |a: &QPoint, b: &QPoint, c: &QPoint| {
        (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
    };
    let zero = Rational::from_integer(0.into());
    let s = [
        cross(t[0], t[1], p),
        cross(t[1], t[2], p),
        cross(t[2], t[0], p),
    ];
    if s.iter().all(|x| *x >= zero) || s.iter().all(|x| *x <= zero) {
        return zero;
    }
    (0..3)
        .map(|k| {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let d = [&b[0] - &a[0], &b[1] - &a[1]];
            let w = [&p[0] - &a[0], &p[1] - &a[1]];
            let len2 = &d[0] * &d[0] + &d[1] * &d[1];
            let mut u = (&w[0] * &d[0] + &w[1] * &d[1]) / &len2;
            if u < zero {
                u = zero.clone();
            }
            let one = Rational::from_integer(1.into());
            if u > one {
                u = one;
            }
            let e = [&w[0] - &d[0] * &u, &w[1] - &d[1] * &u];
            &e[0] * &e[0] + &e[1] * &e[1]
        })
        .min()
        .unwrap()
}

fn pt(x: i64, y: i64) -> QPoint {
    [q(x, 1), q(y, 1)]
}

// ---------------------------------------------------------------------------------------
// The hub (tests/fixtures/intruders/hub.json), derived by hand in its description: the
// regular triangle t = (0, 1, 9) is covered only by g0 = 1-4 and g1 = 1-8 standing at rest
// at 1; l0 = l1 = 10; D0 = (2,3,4), D1 = (5,6,8) ∪ (6,7,8); dist(D0, D1) = |4-5| = 6,
// dist(t, D0) = 4√5, dist(t, D1) = 9√10/5 (both > 3 = 10 · 3/10).
// ---------------------------------------------------------------------------------------

#[test]
fn hub_one_tracked_two_escape_at_one_half() {
    let p = hub();
    let r = q(1, 2);
    assert!(
        verdict(&p, &r, 1).tracked(),
        "one intruder: no point of t pulls both guards"
    );
    let v = verdict(&p, &r, 2);
    let ce = v
        .counterexample
        .as_ref()
        .expect("two intruders escape at 1/2");
    // By hand: intruder 1 in t, intruder 2 within 10r = 5 of both D0 and D1 (6 < 20r).
    assert_eq!(p.tri().triangles()[ce.triangle], [0, 1, 9]);
    assert_eq!(ce.helpers, 1);
    assert_eq!(ce.rest_coverers, vec![0, 1]);
    assert!(ce.active_coverers.is_empty());
    let pts: Vec<QPoint> = (0..10).map(|i| p.scene().polygon.point(i)).collect();
    let helper = &ce.configuration[1];
    let d0 = dist2_triangle(helper, [&pts[2], &pts[3], &pts[4]]);
    let d1 = dist2_triangle(helper, [&pts[5], &pts[6], &pts[8]])
        .min(dist2_triangle(helper, [&pts[6], &pts[7], &pts[8]]));
    // Euclidean ≤ geodesic: necessary for δ < 5.
    assert!(
        d0 < q(25, 1) && d1 < q(25, 1),
        "helper {helper:?}: {d0} {d1}"
    );
    assert_eq!(ce.pulls[1], vec![0, 1], "the helper pulls both");
    assert_eq!(ce.states, vec![State::Moving, State::Moving]);
    // Intruder 1 alone at p* is covered (one intruder is tracked): the helper is needed.
    let s = law(&p, &r);
    assert_eq!(
        s.uncovered_k(p.tri(), &ce.configuration[..1], 0),
        Some(false)
    );
    assert_eq!(s.uncovered_k(p.tri(), &ce.configuration, 0), Some(true));
}

#[test]
fn hub_two_tracked_below_three_tenths_three_escape_always() {
    let p = hub();
    // r_max(2) = dist(D0, D1) / (l0 + l1) = 6 / 20, attained (the helper needs δ0 + δ1 < 20r).
    let r2 = q(6, 20);
    for r in [q(1, 100), q(1, 4), r2.clone()] {
        assert!(verdict(&p, &r, 2).tracked(), "two intruders tracked at {r}");
        let v3 = verdict(&p, &r, 3);
        let ce = v3.counterexample.expect("three intruders escape");
        assert_eq!(ce.helpers, 2, "one helper in each demand set's reach");
    }
    assert!(!verdict(&p, &q(301, 1000), 2).tracked());
    let rep = rmax_k(&p, 2);
    let Rmax::Bracket { lo, hi } = &rep.rmax else {
        panic!("{:?}", rep.rmax)
    };
    assert!(*lo <= r2 && r2 < *hi, "[{lo}, {hi}] holds 3/10");
    assert!(rep.monotone);
    let rep3 = rmax_k(&p, 3);
    assert!(
        matches!(rep3.rmax, Rmax::Zero { triangle: 0, .. }),
        "{:?}",
        rep3.rmax
    );
    // One intruder: r_max = dist(t, D0)/l0 = 2√5/5 (at vertex 1, 8 < 10r pulls g1 too).
    let rep1 = rmax_k(&p, 1);
    let Rmax::Bracket { lo, hi } = &rep1.rmax else {
        panic!()
    };
    assert!(
        lo * lo < q(4, 5) && q(4, 5) < hi * hi,
        "[{lo}, {hi}] holds √(4/5)"
    );
}

// ---------------------------------------------------------------------------------------
// The hexagon: one two-sided type-1 guard 0-3 with unsafe zones at both ends. With two
// intruders one holds the guard at its active endpoint and the other stands in the rest-side
// zone: uncovered at every r > 0, while one intruder is tracked up to 3/5.
// ---------------------------------------------------------------------------------------

#[test]
fn hexagon_two_sided_guard_fails_two_intruders_at_every_ratio() {
    let p = common::deployed(common::loaded_json(HEXAGON));
    let g = &p.classification.guards[0];
    let (rest, alpha) = (g.rest, g.active.unwrap());
    for r in [q(1, 1000), q(1, 2)] {
        assert!(verdict(&p, &r, 1).tracked());
        let v = verdict(&p, &r, 2);
        let ce = v.counterexample.expect("escapes");
        let tv = p.tri().triangles()[ce.triangle];
        // By hand: p* in the rest-side zone (a triangle at ρ, not at α), the guard pulled
        // off ρ by the other intruder (within d_M of D^α, or in it).
        assert!(
            tv.contains(&(rest as u32)) && !tv.contains(&(alpha as u32)),
            "{tv:?}"
        );
        assert_eq!(ce.helpers, 1);
        let at_rest = if rest == g.segment[0] {
            State::AtV1
        } else {
            State::AtV2
        };
        assert_ne!(ce.states[0], at_rest);
        assert_eq!(ce.pulls[1], vec![0]);
    }
    assert!(matches!(rmax_k(&p, 2).rmax, Rmax::Zero { .. }));
}

// ---------------------------------------------------------------------------------------
// Brute force: the law evaluated exactly at dense rational points, pairs combined here.
// ---------------------------------------------------------------------------------------

/// Rational points strictly inside every triangle: a barycentric grid with m steps.
fn grid(p: &Pipeline, m: i64) -> Vec<(usize, QPoint)> {
    let pts: Vec<QPoint> = (0..p.scene().polygon.n())
        .map(|i| p.scene().polygon.point(i))
        .collect();
    let mut out = Vec::new();
    for (t, tv) in p.tri().triangles().iter().enumerate() {
        let [a, b, c] = tv.map(|v| &pts[v as usize]);
        for i in 1..m {
            for j in 1..m - i {
                let (wa, wb) = (q(i, m), q(j, m));
                let wc = q(m - i - j, m);
                out.push((t, [0, 1].map(|k| &a[k] * &wa + &b[k] * &wb + &c[k] * &wc)));
            }
        }
    }
    out
}

/// Per grid point, per guard: (a, state) of the single-intruder law.
fn singles(s: &Strategy, pts: &[(usize, QPoint)]) -> Vec<Vec<(Value, State)>> {
    pts.iter()
        .map(|(_, x)| {
            (0..s.guards.len())
                .map(|i| {
                    let pl = s.placement(i, x).unwrap();
                    (pl.a, pl.state)
                })
                .collect()
        })
        .collect()
}

/// Is an intruder strictly inside triangle t uncovered when guard i stands in `states[i]`?
fn uncovered_in(s: &Strategy, tri: &Triangulation, t: usize, states: &[State]) -> bool {
    let tv = tri.triangles()[t];
    let has = |v: usize| tv.contains(&(v as u32));
    !s.guards.iter().zip(states).any(|(g, st)| {
        let [a, b] = g.segment;
        (has(a) && has(b))
            || match st {
                State::AtV1 => has(a),
                State::AtV2 => has(b),
                State::Moving => false,
            }
    })
}

/// The first pair (x, y) of grid points with x uncovered, combining each guard by the
/// largest a (its state then the state of that intruder's placement).
fn brute_pair(
    s: &Strategy,
    tri: &Triangulation,
    pts: &[(usize, QPoint)],
) -> Option<(usize, usize)> {
    let one = singles(s, pts);
    for x in 0..pts.len() {
        for y in 0..pts.len() {
            let states: Vec<State> = (0..s.guards.len())
                .map(|i| {
                    let (ax, sx) = &one[x][i];
                    let (ay, sy) = &one[y][i];
                    if ay > ax {
                        *sy
                    } else {
                        *sx
                    }
                })
                .collect();
            if uncovered_in(s, tri, pts[x].0, &states) {
                return Some((x, y));
            }
        }
    }
    None
}

fn brute_scenes() -> Vec<(String, Pipeline)> {
    let mut v = vec![
        ("hub".to_string(), hub()),
        (
            "hexagon".to_string(),
            common::deployed(common::loaded_json(HEXAGON)),
        ),
    ];
    for f in ["fig3-type1.json", "fig4-type2.json", "fig5-type3.json"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples")
            .join(f);
        v.push((f.to_string(), common::pipeline(path)));
    }
    v
}

#[test]
fn brute_force_pairs_agree_with_the_verdict_for_two_intruders() {
    let (mut escapes, mut tracked) = (0, 0);
    for (name, p) in brute_scenes() {
        let pts = grid(&p, 9);
        for r in [q(1, 16), q(1, 4), q(3, 10), q(1, 2), q(2, 1)] {
            let s = law(&p, &r);
            let v = certify_k(&s, p.tri(), &[], 2).unwrap();
            let brute = brute_pair(&s, p.tri(), &pts);
            match (&v.counterexample, brute) {
                (None, Some((x, y))) => panic!(
                    "{name} at r = {r}: TRACKED, but intruders at {:?} and {:?} leave the first uncovered",
                    pts[x].1, pts[y].1
                ),
                (None, None) => tracked += 1,
                (Some(ce), b) => {
                    escapes += 1;
                    // The configuration, re-checked by this file's own combination rule.
                    let one = singles(&s, &[(ce.triangle, ce.configuration[0].clone()), (0, ce.configuration[1].clone())]);
                    let states: Vec<State> = (0..s.guards.len())
                        .map(|i| if one[1][i].0 > one[0][i].0 { one[1][i].1 } else { one[0][i].1 })
                        .collect();
                    assert!(uncovered_in(&s, p.tri(), ce.triangle, &states), "{name} at {r}");
                    assert_eq!(states, ce.states, "{name} at {r}: the guards' states");
                    // These scenes' uncovered sets are wide: the grid finds one too.
                    assert!(b.is_some(), "{name} at r = {r}: ESCAPES, but no grid pair escapes");
                }
            }
        }
    }
    assert!(
        escapes >= 10 && tracked >= 3,
        "{escapes} escapes, {tracked} tracked"
    );
}

#[test]
fn one_intruder_search_is_the_single_verdict() {
    for (name, p) in brute_scenes() {
        for r in [q(1, 8), q(1, 2), q(2, 1)] {
            let s = law(&p, &r);
            let single = p.verdict(&s).unwrap();
            let multi = certify_k(&s, p.tri(), &[], 1).unwrap();
            assert_eq!(single.tracked(), multi.tracked(), "{name} at {r}");
            if let Some(b) = &multi.counterexample {
                assert_eq!(b.helpers, 0);
                assert_eq!(
                    Some(b.triangle),
                    p.verdict(&s)
                        .unwrap()
                        .partition
                        .first_uncovered()
                        .map(|c| c.triangle)
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Paths: each intruder's path is inside P and reaches its place at |path|/r.
// ---------------------------------------------------------------------------------------

#[test]
fn counterexample_paths_replay_in_the_simulator() {
    let p = hub();
    let r = q(1, 2);
    let s = law(&p, &r);
    let starts = vec![pt(-9, 2), pt(9, 1)];
    let v = certify_k(&s, p.tri(), &starts, 2).unwrap();
    let ce = v.counterexample.unwrap();
    assert_eq!(ce.starts, starts);
    for (q_, path) in ce.paths.iter().enumerate() {
        assert_eq!(path.first(), Some(&starts[q_]));
        assert_eq!(path.last(), Some(&ce.configuration[q_]));
        if path.len() >= 2 {
            let sim = vigil::law::sim::simulate(&s, p.tri(), path).unwrap();
            assert_eq!(sim.duration, ce.arrivals[q_], "arrival = |path| / r");
            assert!(sim.speed_ok);
        }
    }
    assert!(ce.arrivals.iter().all(|a| *a <= ce.time));
    assert!(ce.arrivals.contains(&ce.time));
}

// ---------------------------------------------------------------------------------------
// The command line.
// ---------------------------------------------------------------------------------------

#[test]
fn cli_certify_and_rmax_with_intruders() {
    let f = data_fixture("hub.json");
    let f = f.to_str().unwrap();
    let (code, out, _) = vigil(&["certify", f, "--ratio", "1/2", "--intruders", "2", "--json"]);
    assert_eq!(code, 1, "{out}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["intruders"], 2);
    assert_eq!(j["counterexample"]["helpers"], 1);
    assert_eq!(
        j["counterexample"]["intruders"].as_array().unwrap().len(),
        2
    );
    let (code, out, _) = vigil(&["certify", f, "--intruders", "2"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.starts_with("TRACKED (2 intruders)"), "{out}");
    // One intruder: the output of today, with no intruders key.
    let (_, a, _) = vigil(&["certify", f, "--json"]);
    let (_, b, _) = vigil(&["certify", f, "--json", "--intruders", "1"]);
    assert_eq!(a, b);
    assert!(!a.contains("intruders"));
    let (code, out, _) = vigil(&["rmax", f, "--intruders", "3", "--json"]);
    assert_eq!(code, 0);
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["rmax"]["kind"], "zero");
    assert_eq!(j["intruders"], 3);
    let (code, _, err) = vigil(&["certify", f, "--intruders", "0"]);
    assert_eq!(code, 2, "{err}");
}

// ---------------------------------------------------------------------------------------
// Monotonicity (proofs/multi-intruder.md §5): k − 1 escape ⇒ k escape, always; r1 < r2 and
// escape at r1 ⇒ escape at r2, when no guard is of type 2.
// ---------------------------------------------------------------------------------------

fn star(seed: u64, n: usize) -> Option<Pipeline> {
    let mut rng = vigil::testing::gen::Rng(seed);
    let v = vigil::testing::gen::star(n, 1000, &mut rng);
    let text = format!(
        "{} {}",
        v.len(),
        v.iter()
            .map(|p| format!("{} {}", p[0], p[1]))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let source = vigil::pipeline::Source::Bytes {
        bytes: text.as_bytes(),
        format: vigil::io::Format::Pol,
    };
    let l = vigil::pipeline::Loaded::load(&source, Default::default(), &Default::default()).ok()?;
    l.deploy(None).ok()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    #[test]
    fn escapes_grow_with_k_and_with_r(seed in 1u64..100_000, n in 6usize..14, a in 1i64..40, b in 1i64..40) {
        let Some(p) = star(seed, n) else { return Ok(()) };
        let (lo, hi) = (q(a.min(b), 16), q(a.max(b) + 1, 16));
        let mut prev: Option<bool> = None;
        let no_type2 = p.classification.guards.iter().all(|g| g.gtype != 2);
        for k in 1..=3 {
            let at_lo = verdict(&p, &lo, k).tracked();
            let at_hi = verdict(&p, &hi, k).tracked();
            if let Some(t) = prev {
                prop_assert!(t || !at_lo, "k = {k}: tracked with k but not with k - 1");
            }
            prev = Some(at_lo);
            if no_type2 {
                prop_assert!(at_lo || !at_hi, "k = {k}: escapes at {lo}, tracked at {hi}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Simulation of k intruders and replay of their counterexample.
// ---------------------------------------------------------------------------------------

#[test]
fn simulate_k_replays_the_configuration() {
    let p = hub();
    let s = law(&p, &q(1, 2));
    let ce = certify_k(&s, p.tri(), &[pt(-9, 2)], 2)
        .unwrap()
        .counterexample
        .unwrap();
    let sim = vigil::law::sim_multi::simulate_k(&s, p.tri(), &ce.paths).unwrap();
    assert_eq!(sim.duration, ce.time, "all arrived at the certified time");
    assert_eq!(
        sim.covered_at_end(0),
        Some(false),
        "intruder 1 uncovered at the end"
    );
    assert!(sim.speed_ok);
    // Intruder 1 loses coverage no later than the configuration stands.
    let lost = sim
        .first_loss(0)
        .expect("intruder 1 is uncovered at some time");
    assert!(lost <= vigil::exact::Real::from_sqrt_sum(&ce.time));
    assert_eq!(lost.cmp(&ce.time_lost), std::cmp::Ordering::Equal);
    // The last span's states are the configuration's (the law for both at their ends).
    assert_eq!(sim.spans.last().unwrap().mode, ce.states);
}

/// The certified first loss against the law evaluated directly: with no starts intruder 1
/// waits at p* and intruder 2 walks from there; just before the first loss (a rational point
/// of intruder 2's path) intruder 1 is covered, just after it uncovered.
#[test]
fn first_loss_agrees_with_direct_evaluation() {
    let p = hub();
    let r = q(1, 2);
    let s = law(&p, &r);
    let ce = certify_k(&s, p.tri(), &[], 2)
        .unwrap()
        .counterexample
        .unwrap();
    assert_eq!(ce.paths[0].len(), 1, "intruder 1 waits at p*");
    let path = &ce.paths[1];
    // Walk intruder 2's legs to the one holding the first loss; u in doubles only to pick
    // rational points on either side, each then judged exactly.
    let t_lost = ce.time_lost.to_f64_approx();
    let mut t0 = 0.0;
    let rf = 0.5;
    for w in path.windows(2) {
        let d = [
            vigil::exact::rational::to_f64_approx(&(&w[1][0] - &w[0][0])),
            vigil::exact::rational::to_f64_approx(&(&w[1][1] - &w[0][1])),
        ];
        let dt = d[0].hypot(d[1]) / rf;
        if t_lost <= t0 + dt {
            let u = (t_lost - t0) / dt;
            let at = |u: f64| -> QPoint {
                let u = vigil::exact::rational::from_f64_exact(u).unwrap();
                [
                    &w[0][0] + &u * (&w[1][0] - &w[0][0]),
                    &w[0][1] + &u * (&w[1][1] - &w[0][1]),
                ]
            };
            let before = vec![ce.point.clone(), at(u - 1e-6)];
            let after = vec![ce.point.clone(), at((u + 1e-6).min(1.0))];
            assert_eq!(
                s.uncovered_k(p.tri(), &before, 0),
                Some(false),
                "covered before"
            );
            assert_eq!(
                s.uncovered_k(p.tri(), &after, 0),
                Some(true),
                "uncovered after"
            );
            return;
        }
        t0 += dt;
    }
    panic!("the first loss is not on intruder 2's path");
}

#[test]
fn simulate_k_with_one_path_is_the_single_simulation() {
    let p = hub();
    let s = law(&p, &q(1, 2));
    let path = vec![pt(-9, 2), pt(0, 1), pt(8, 1), pt(9, 5)];
    let one = vigil::law::sim::simulate(&s, p.tri(), &path).unwrap();
    let many = vigil::law::sim_multi::simulate_k(&s, p.tri(), std::slice::from_ref(&path)).unwrap();
    assert_eq!(one.events.len(), many.events.len());
    for (a, b) in one.events.iter().zip(&many.events) {
        assert_eq!(a.kind, b.kind);
        assert_eq!(a.time.cmp(&b.time), std::cmp::Ordering::Equal);
    }
    // Two copies of one path: every guard's maximum is the same, so are the events.
    let twice = vigil::law::sim_multi::simulate_k(&s, p.tri(), &[path.clone(), path]).unwrap();
    let of = |q: usize| twice.events.iter().filter(|e| e.intruder == q).count();
    assert_eq!((of(0), of(1)), (one.events.len(), one.events.len()));
}

#[test]
fn cli_simulate_replays_a_two_intruder_counterexample() {
    let dir = std::env::temp_dir().join(format!("vigil-intruders-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = data_fixture("hub.json");
    let f = f.to_str().unwrap();
    let (code, ce, _) = vigil(&["certify", f, "--ratio", "1/2", "--intruders", "2", "--json"]);
    assert_eq!(code, 1);
    let cert = dir.join("ce2.json");
    std::fs::write(&cert, &ce).unwrap();
    let (code, out, err) = vigil(&[
        "simulate",
        f,
        "--ratio",
        "1/2",
        "--replay",
        cert.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["intruders"], 2);
    assert_eq!(j["replay"]["reproduced"], true, "{out}");
    assert_eq!(j["speed_ok"], true);
    // Two adversaries, and a count that does not match.
    let (code, out, _) = vigil(&[
        "simulate",
        f,
        "--ratio",
        "1/2",
        "--adversary",
        "shortest:3,7",
        "--adversary",
        "random:4",
    ]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("2 intruders"), "{out}");
    let (code, _, err) = vigil(&[
        "simulate",
        f,
        "--ratio",
        "1/2",
        "--adversary",
        "shortest:3,7",
        "--intruders",
        "3",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--intruders 3"), "{err}");
}

// ---------------------------------------------------------------------------------------
// Plans for k intruders.
// ---------------------------------------------------------------------------------------

#[test]
fn plans_for_two_and_three_intruders_track() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/builtin.json");
    let p = common::pipeline(&path);
    let r = q(1, 8);
    for k in [2, 3] {
        let opts = vigil::plan::PlanOptions {
            ratio: r.clone(),
            metric: Metric::Geodesic,
            type2: Type2::Exact,
            max_guards: None,
            intruders: k,
        };
        let plan =
            vigil::plan::plan(&p.scene().polygon, p.tri(), None, &opts, &mut |_, _| {}).unwrap();
        assert!(plan.guards.len() >= plan.lower_bound);
        let planned = p.loaded.clone().deploy(Some(&plan.guards)).unwrap();
        assert!(
            verdict(&planned, &r, k).tracked(),
            "k = {k}: the plan tracks"
        );
        // Nobody has a two-sided guard left (it fails every r > 0 with two intruders).
        assert!(rmax_zero_free(&planned, k));
    }
    // The minimum deployment does not track two intruders at 1/8 (a guard is two-sided).
    assert!(!verdict(&p, &r, 2).tracked());
}

fn rmax_zero_free(p: &Pipeline, k: usize) -> bool {
    vigil::guards::steer::zero_triangles_of_k(&p.classification, p.tri(), k).is_empty()
}

#[test]
fn scene_starts_one_per_intruder() {
    let dir = std::env::temp_dir().join(format!("vigil-intruders-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(data_fixture("hub.json")).unwrap();
    let mut j: serde_json::Value = serde_json::from_str(&text).unwrap();
    j["intruders"] = serde_json::json!([["-9", "2"], ["9", "1"]]);
    j["ratio"] = serde_json::json!("1/2");
    let f = dir.join("two.json");
    std::fs::write(&f, j.to_string()).unwrap();
    let f = f.to_str().unwrap();
    // No flag: as many intruders as the scene lists, from its starts.
    let (code, out, err) = vigil(&["certify", f, "--json"]);
    assert_eq!(code, 1, "{err}");
    let c: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(c["intruders"], 2);
    assert_eq!(
        c["counterexample"]["intruders"][0]["start"],
        serde_json::json!(["-9", "2"])
    );
    assert_eq!(
        c["counterexample"]["intruders"][1]["start"],
        serde_json::json!(["9", "1"])
    );
    // Another count is an input error naming both.
    let (code, _, err) = vigil(&["certify", f, "--intruders", "3"]);
    assert_eq!(code, 2);
    assert!(err.contains("2 starts for 3 intruders"), "{err}");
    // Both keys: an input error.
    j["intruder"] = serde_json::json!(["-9", "2"]);
    let g = dir.join("both.json");
    std::fs::write(&g, j.to_string()).unwrap();
    let (code, _, err) = vigil(&["certify", g.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("not both"), "{err}");
    // A start outside the polygon.
    j.as_object_mut().unwrap().remove("intruder");
    j["intruders"] = serde_json::json!([["-9", "2"], ["100", "100"]]);
    std::fs::write(&g, j.to_string()).unwrap();
    let (code, _, err) = vigil(&["certify", g.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("outside"), "{err}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// A zero triangle for k intruders (`rmax::zero_face_k`, decided from the classification)
    /// is uncovered at every ratio: the verdict escapes wherever it is asked.
    #[test]
    fn zero_triangles_for_k_escape_at_every_ratio(seed in 1u64..100_000, n in 6usize..14, a in 1i64..64, k in 2usize..4) {
        let Some(p) = star(seed, n) else { return Ok(()) };
        let zero = vigil::guards::steer::zero_triangles_of_k(&p.classification, p.tri(), k);
        let one = vigil::guards::steer::zero_triangles_of(&p.classification, p.tri());
        // One intruder's zero triangles are zero for k (monotone in k).
        prop_assert!(one.iter().all(|t| zero.contains(t)));
        if !zero.is_empty() {
            let r = q(a, 8);
            let v = verdict(&p, &r, k);
            prop_assert!(!v.tracked(), "zero triangles {zero:?}, tracked at {r} with {k}");
        }
    }
}

#[test]
fn type2_guards_make_the_bracket_a_transition() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fig4-type2.json");
    let p = common::pipeline(&path);
    assert!(p.classification.guards.iter().any(|g| g.gtype == 2));
    let rep = rmax_k(&p, 2);
    assert!(
        !rep.monotone,
        "not proven monotone with a type-2 guard and two intruders"
    );
    assert!(rmax_k(&p, 1).monotone);
    assert!(rmax_k(&hub(), 2).monotone);
    let (_, out, _) = vigil(&["rmax", path.to_str().unwrap(), "--intruders", "2", "--json"]);
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["monotone"], false);
}

#[test]
fn automaton_lists_pulls_and_holds_per_mode() {
    let p = hub();
    let r = q(1, 2);
    let s = law(&p, &r);
    let v = certify_k(&s, p.tri(), &[], 2).unwrap();
    let text = vigil::verify::partition::automaton::to_json_k(&s, &v.partition, &v.fixpoint, 6, 2);
    let j: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(j["intruders"], 2);
    for m in j["modes"].as_array().unwrap() {
        let states = m["states"].as_array().unwrap();
        let pulls: Vec<u64> = m["pulls"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        let holds: Vec<u64> = m["holds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        for (i, st) in states.iter().enumerate() {
            let g = &p.classification.guards[i];
            let at = |v: usize| if v == g.segment[0] { "at_v1" } else { "at_v2" };
            let st = st.as_str().unwrap();
            assert_eq!(pulls.contains(&(i as u64)), st != at(g.rest), "mode {m}");
            assert_eq!(
                holds.contains(&(i as u64)),
                g.active.is_some_and(|a| st == at(a)),
                "mode {m}"
            );
        }
    }
    // One intruder: the file of today, without the k-intruder keys.
    let one = vigil::verify::partition::automaton::to_json(&s, &v.partition, &v.fixpoint, 6);
    assert!(!one.contains("pulls") && !one.contains("\"intruders\""));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, .. ProptestConfig::default() })]

    /// Non-vacuous monotonicity: a deployment planned to track k intruders at r_hi tracks them
    /// at every r_lo < r_hi when it has no type-2 guard, and tracks k − 1 at r_hi always.
    #[test]
    fn planned_deployments_stay_tracked_below_their_ratio(seed in 1u64..100_000, n in 6usize..13, a in 1i64..16, b in 1i64..16, k in 2usize..4) {
        let Some(p) = star(seed, n) else { return Ok(()) };
        let (lo, hi) = (q(a.min(b), 16), q(a.max(b) + 1, 16));
        let opts = vigil::plan::PlanOptions {
            ratio: hi.clone(),
            metric: Metric::Geodesic,
            type2: Type2::Exact,
            max_guards: None,
            intruders: k,
        };
        let Ok(plan) = vigil::plan::plan(&p.scene().polygon, p.tri(), None, &opts, &mut |_, _| {}) else {
            return Ok(());
        };
        let planned = p.loaded.clone().deploy(Some(&plan.guards)).unwrap();
        prop_assert!(verdict(&planned, &hi, k).tracked(), "the plan tracks at its ratio");
        prop_assert!(verdict(&planned, &hi, k - 1).tracked(), "k - 1 tracked too");
        if planned.classification.guards.iter().all(|g| g.gtype != 2) {
            prop_assert!(verdict(&planned, &lo, k).tracked(), "tracked at {hi}, not at {lo}");
        }
    }
}

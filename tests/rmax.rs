//! `vigil::rmax::rmax` and `vigil rmax`: certified brackets around r_max, checked here by
//! verdicts of our own at the bracket's ends and just around hand-derived closed forms.
mod common;
use common::{data, pipeline, vigil};
use proptest::prelude::*;
use std::cmp::Ordering;
use vigil::exact::{Rational, SqrtSum};
use vigil::geodesic::Metric;
use vigil::law::strategy::Type2;
use vigil::pipeline::Pipeline;
use vigil::rmax::{around, Rmax, RmaxOptions, RmaxReport};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// A vigil-scene/1 scene through the pipeline: its own triangulation and guards, classified.
fn from_json(json: &str) -> Pipeline {
    common::deployed(common::loaded_json(json))
}

/// Our own verdict at r, from the scene's intruder start (geodesic, `--type2 exact`).
fn tracked(p: &Pipeline, r: &Rational) -> bool {
    let s = p.law(r, Metric::Geodesic, Type2::Exact).unwrap();
    p.verdict(&s).unwrap().tracked()
}

/// The certified bracket around r_max at this width (`rmax::rmax` through the pipeline).
fn run(p: &Pipeline, width: Rational) -> RmaxReport {
    let opts = RmaxOptions {
        width,
        metric: Metric::Geodesic,
        type2: Type2::Exact,
        max_decisions: 200,
        intruders: 1,
    };
    p.rmax(&opts, &mut |_| {}).unwrap()
}

/// The bracket's claims re-checked: tracked at lo (when lo > 0), escapes at hi, width met.
fn check_bracket(p: &Pipeline, r: &RmaxReport, w: &Rational) -> (Rational, Rational) {
    let Rmax::Bracket { lo, hi } = &r.rmax else {
        panic!("expected a bracket, got {:?}", r.rmax);
    };
    assert!(lo < hi);
    if *lo > q(0, 1) {
        assert!(tracked(p, lo), "not tracked at lo = {lo}");
    }
    assert!(!tracked(p, hi), "tracked at hi = {hi}");
    assert!(r.width_reached);
    assert!(
        *hi <= *w || hi - lo <= w * lo,
        "[{lo}, {hi}] wider than {w}"
    );
    (lo.clone(), hi.clone())
}

const HEXAGON: &str = r#"{"format": "vigil-scene/1",
 "polygon": [["0","0"],["1","-3"],["5","-3"],["5","0"],["4","3"],["0","3"]],
 "triangulation": [[0,3],[0,4],[1,3]],
 "guards": [[0,3]]}"#;

/// The design note's hexagon (verdict-design.md §4): one two-sided type-1 guard 0-3 of length
/// 5; D^α = tri(1,2,3) is cut along 3x − 4y = 15, the rest-side unsafe triangle tri(0,4,5)
/// along 3x − 4y = 0; parallel, overlapping, 15/5 = 3 apart. So r_max = 3/5, attained: the
/// bracket's lo is 3/5 itself, and tracking fails just above it.
#[test]
fn hexagon_rmax_is_three_fifths() {
    let p = from_json(HEXAGON);
    let w = q(1, 1_000_000_000_000);
    let r = run(&p, w.clone());
    let (lo, hi) = check_bracket(&p, &r, &w);
    assert_eq!(lo, q(3, 5));
    assert!(hi > q(3, 5));
    // The boundary decided by an exact zero: tracked at 3/5, escapes at 3/5 + 10^-30.
    let eps = Rational::new(1.into(), num_bigint::BigInt::from(10).pow(30));
    assert!(tracked(&p, &q(3, 5)));
    assert!(!tracked(&p, &(q(3, 5) + eps)));
    // The paper's r' is this very threshold, and the closed form closed the bracket fast.
    assert_eq!(r.paper.r_prime.len(), 1);
    assert_eq!(r.paper.r_prime[0].1, SqrtSum::from_rational(q(3, 5)));
    assert!(r.decisions.len() <= 4, "{} decisions", r.decisions.len());
}

/// The same hexagon scaled by 7/3, translated and listed clockwise: r is a ratio of lengths,
/// so r_max stays 3/5.
#[test]
fn hexagon_scaled_and_clockwise_keeps_its_rmax() {
    // Clockwise: reverse the list; vertex k becomes 5 − k, so the guard 0-3 becomes 5-2 and
    // the diagonals (0,3), (0,4), (1,3) become (5,2), (5,1), (4,2).
    let pts = [(0, 0), (1, -3), (5, -3), (5, 0), (4, 3), (0, 3)];
    let tx = |(x, y): (i64, i64)| {
        let f = |v: i64, o: i64| format!("\"{}\"", q(7 * v + 3 * o, 3));
        format!("[{}, {}]", f(x, 2), f(y, -1))
    };
    let poly: Vec<String> = pts.iter().rev().map(|&p| tx(p)).collect();
    let json = format!(
        r#"{{"format": "vigil-scene/1", "polygon": [{}],
            "triangulation": [[5,2],[5,1],[4,2]], "guards": [[5,2]]}}"#,
        poly.join(", ")
    );
    let p = from_json(&json);
    let w = q(1, 1_000_000);
    let r = run(&p, w.clone());
    let (lo, hi) = check_bracket(&p, &r, &w);
    assert!(lo <= q(3, 5) && q(3, 5) < hi, "[{lo}, {hi}]");
}

/// An irrational closed form. Move the hexagon's vertex 3 to (5, 1): the guard 0-3 has length
/// √26; D^α = tri(1,2,3) is cut along (1,−3)–(5,1), U_ρ = tri(0,4,5) along (0,0)–(4,3). The
/// nearest points of these two segments (by their four endpoint-to-segment distances: 2√2,
/// √5, √10 and 11/5) are (5,1) and its foot (92/25, 69/25), 11/5 apart. So r_max =
/// (11/5)/√26 = 11√26/130 ≈ 0.4315, which no rational equals: the bracket must straddle it.
#[test]
fn an_irrational_threshold_is_bracketed_tightly() {
    let json = HEXAGON.replace(r#"["5","0"]"#, r#"["5","1"]"#);
    let p = from_json(&json);
    let w = q(1, 1_000_000_000_000);
    let r = run(&p, w.clone());
    let (lo, hi) = check_bracket(&p, &r, &w);
    let expected = SqrtSum::scaled_sqrt(q(11, 130), &q(26, 1)).unwrap();
    assert_eq!(expected.cmp_rational(&lo), Ordering::Greater, "lo = {lo}");
    assert_eq!(expected.cmp_rational(&hi), Ordering::Less, "hi = {hi}");
    // Our own check just around it, at the bracket's resolution.
    let (a, b) = around(&expected, &q(1, 1000)).unwrap();
    assert!(tracked(&p, &a));
    assert!(!tracked(&p, &b));
    assert!(r.decisions.len() <= 4, "{} decisions", r.decisions.len());
}

/// An orthogonal 20-gon whose r_max is √(4/13), a threshold no closed-form candidate names:
/// once bisection has it within 1/1000, the simplest rational between lo² and hi² is 4/13,
/// and two decisions around its root close a 10⁻¹² bracket (bisection alone: 45 decisions).
/// The bracket is re-checked at both ends, and holds the root exactly.
#[test]
fn a_square_root_threshold_is_guessed() {
    let p = pipeline("tests/fixtures/rmax/random-20-18.pol");
    let w = q(1, 1_000_000_000_000);
    let r = run(&p, w.clone());
    let (lo, hi) = check_bracket(&p, &r, &w);
    let root = SqrtSum::sqrt(&q(4, 13)).unwrap();
    assert_ne!(root.cmp_rational(&lo), Ordering::Less, "lo = {lo}");
    assert_eq!(root.cmp_rational(&hi), Ordering::Less, "hi = {hi}");
    let guesses = r.decisions.iter().filter(|d| d.why == "root guess").count();
    assert_eq!(guesses, 2, "{:?}", r.decisions);
    assert!(r.decisions.len() <= 20, "{} decisions", r.decisions.len());
}

/// A square with one diagonal guard: both triangles have the guard as an edge, so every
/// position is covered whatever the guard does: r_max = +∞, by the verdict at r_inf.
#[test]
fn a_guard_on_both_triangles_tracks_at_every_ratio() {
    let p = from_json(
        r#"{"format": "vigil-scene/1", "polygon": [["0","0"],["4","0"],["4","4"],["0","4"]],
            "triangulation": [[0,2]], "guards": [[0,2]]}"#,
    );
    let r = run(&p, q(1, 1000));
    let Rmax::Infinite { at } = &r.rmax else {
        panic!("{:?}", r.rmax)
    };
    assert_eq!(at, &r.r_inf);
    for r in [q(1, 7), q(3, 1), q(1000, 1)] {
        assert!(tracked(&p, &r));
    }
}

/// Corpus polygons with their minimum deployments: r_max = 0 is decided by the face test
/// and must agree with verdicts of our own at several small ratios; a bracket is re-checked
/// at its ends. Every single-coverer threshold is an upper bound on r_max.
#[test]
fn corpus_rmax_answers_agree_with_verdicts() {
    let files = [
        "agp2009a-simplerand/randsimple-20-1.pol",
        "agp2009a-simplerand/randsimple-40-2.pol",
        "agp2009a-orthorand/random-20-1.pol",
        "agp2009a-orthorand/random-40-3.pol",
        "agp2009a-rvk/randvon-20-2.pol",
    ];
    let w = q(1, 1_000_000);
    for f in files {
        let p = pipeline(data(&format!("agplib/{f}")));
        let r = run(&p, w.clone());
        match &r.rmax {
            Rmax::Zero { .. } => {
                for r in [q(1, 50), q(1, 300)] {
                    let s = p.law(&r, Metric::Geodesic, Type2::Exact).unwrap();
                    match p.verdict(&s) {
                        Ok(v) => assert!(!v.tracked(), "{f}: r_max = 0 but tracked at {r}"),
                        Err(e) => println!("{f}: verdict at {r} refused: {e}"),
                    }
                }
            }
            Rmax::Bracket { .. } => {
                let (lo, _) = check_bracket(&p, &r, &w);
                for t in &r.singles {
                    assert_ne!(t.value.cmp_rational(&lo), Ordering::Less, "{f}");
                }
            }
            Rmax::Infinite { .. } => assert!(tracked(&p, &q(1, 1))),
        }
        println!("{f}: {:?} in {} decisions", r.rmax, r.decisions.len());
    }
}

/// The built-in example (types 0, 1, 2; tracked at 1/4, escapes at 1): a bracket between,
/// found by bisection (its threshold involves the type-2 guard: no closed form).
#[test]
fn builtin_example_bracket() {
    let p = pipeline("examples/builtin.json");
    let w = q(1, 1000);
    let r = run(&p, w.clone());
    let (lo, hi) = check_bracket(&p, &r, &w);
    assert!(q(1, 4) <= lo && hi <= q(1, 1), "[{lo}, {hi}]");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]
    /// `around` brackets a K1 number by rationals as tight as asked, exactly.
    #[test]
    fn around_brackets_square_roots(n in 2i64..500, k in 1i64..9, e in 3u32..20) {
        let x = SqrtSum::scaled_sqrt(q(k, 3), &q(n, 1)).unwrap();
        let w = Rational::new(1.into(), num_bigint::BigInt::from(10).pow(e));
        let (lo, hi) = around(&x, &w).unwrap();
        prop_assert!(x.cmp_rational(&lo) != Ordering::Less);
        prop_assert!(x.cmp_rational(&hi) == Ordering::Less);
        prop_assert!(&hi - &lo <= &w * &lo);
    }

    /// Monotone in r on scenes whose verdict changes (the built-in example, the two
    /// hexagons): never ESCAPES at r1 and TRACKED at r2 > r1.
    #[test]
    fn verdict_is_monotone_where_it_changes(k in 0usize..3, a in 1i64..60, b in 1i64..60) {
        let p = match k {
            0 => pipeline("examples/builtin.json"),
            1 => from_json(HEXAGON),
            _ => from_json(&HEXAGON.replace(r#"["5","0"]"#, r#"["5","1"]"#)),
        };
        let (r1, r2) = (q(a.min(b), 60), q(a.max(b) + 1, 60));
        let (t1, t2) = (tracked(&p, &r1), tracked(&p, &r2));
        prop_assert!(t1 || !t2, "escapes at {} but tracks at {}", r1, r2);
    }
}

/// The command line: JSON shape, exit status 0, determinism of the answer.
#[test]
fn rmax_command_line() {
    let dir = std::env::temp_dir().join(format!("vigil-rmax-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("hexagon.json");
    std::fs::write(&path, HEXAGON).unwrap();
    let p = path.to_str().unwrap();
    let (code, out, err) = vigil(&["rmax", p, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rmax"]["lo"], "3/5");
    assert!(v["rmax"]["hi"].is_string());
    assert_eq!(v["paper"]["r_prime"]["value"]["exact"], "3/5");
    assert_eq!(v["rmax"]["kind"], "bracket");
    assert_eq!(v["paper"]["r_prime"]["upper_bound_consistent"], true);
    assert_eq!(
        v["decisions"].as_u64(),
        Some(v["log"].as_array().unwrap().len() as u64)
    );
    let (_, again, _) = vigil(&["rmax", p, "--json"]);
    assert_eq!(
        out, again,
        "byte-identical reruns (no wall-clock without --timings)"
    );
    // Bad widths are input errors.
    for bad in ["0", "2", "-1/2", "x"] {
        let (code, _, err) = vigil(&["rmax", p, "--width", bad]);
        assert_eq!(code, 2, "--width {bad}: {err}");
    }
    let (code, out, _) = vigil(&["rmax", "--width", "1/100"]);
    assert_eq!(code, 0);
    assert!(out.contains("r_max in ["), "{out}");
}

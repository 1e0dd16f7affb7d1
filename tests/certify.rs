//! `vigil::verify::verdict::certify` and `vigil certify`: the exact verdict with its counterexample.
//! Every counterexample is re-checked here independently of the engine's own checks (the law
//! evaluated directly at p*, coverage per SPEC §5.5 written out here, the path's segments
//! inside P by an exact visibility test, the loss time recomputed); TRACKED is cross-checked
//! by the exact law at random rational points.
mod common;
use common::{data, pipeline, vigil};
use proptest::prelude::*;
use vigil::exact::predicates::orient2d_rational;
use vigil::exact::{Rational, Real, Sign, SqrtSum};
use vigil::geodesic::Metric;
use vigil::geom::curve::QPoint;
use vigil::geom::Triangulation;
use vigil::law::strategy::{State, Strategy, Type2};
use vigil::scene::Scene;
use vigil::testing::gen::Rng;
use vigil::verify::partition::PartitionError;
use vigil::verify::verdict::{certify, Counterexample, VerdictError};

fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}

/// Is the closed triangle `tv` covered with the guards in `states` (SPEC §5.5, written out
/// independently of `Strategy::triangle_covered`)?
fn covered(s: &Strategy, tv: [u32; 3], states: &[State]) -> bool {
    s.guards.iter().zip(states).any(|(g, st)| {
        let has = |v: usize| tv.contains(&(v as u32));
        if has(g.segment[0]) && has(g.segment[1]) {
            return true;
        }
        match st {
            State::AtV1 => has(g.segment[0]),
            State::AtV2 => has(g.segment[1]),
            State::Moving => false,
        }
    })
}

fn states_at(s: &Strategy, p: &QPoint) -> Vec<State> {
    (0..s.guards.len())
        .map(|i| s.placement(i, p).expect("inside P").state)
        .collect()
}

fn check_counterexample(
    scene: &Scene,
    s: &Strategy,
    pts: &[QPoint],
    tris: &[[u32; 3]],
    ce: &Counterexample,
) {
    let tv = tris[ce.triangle];
    let [a, b, c] = tv.map(|v| &pts[v as usize]);
    for (u, v) in [(a, b), (b, c), (c, a)] {
        assert_eq!(
            orient2d_rational(u, v, &ce.point),
            Sign::Positive,
            "p* strictly inside its triangle"
        );
    }
    // No triangle holding p* (closed) is covered.
    let states = states_at(s, &ce.point);
    assert_eq!(states, ce.states_at_loss);
    for w in tris {
        let [x, y, z] = w.map(|v| &pts[v as usize]);
        let holds = [(x, y), (y, z), (z, x)]
            .iter()
            .all(|(u, v)| orient2d_rational(u, v, &ce.point) != Sign::Negative);
        assert!(
            !(holds && covered(s, *w, &states)),
            "p* covered by triangle {w:?}"
        );
    }
    // The guards' positions at p*: at the reported vertex when at an end.
    for (i, (st, p)) in ce.states_at_loss.iter().zip(&ce.guards_at_loss).enumerate() {
        let g = &s.guards[i];
        let v = match st {
            State::AtV1 => g.segment[0],
            State::AtV2 => g.segment[1],
            State::Moving => continue,
        };
        for k in 0..2 {
            assert_eq!(
                p[k].to_string(),
                vigil::exact::rational::format_rational(&pts[v][k])
            );
        }
    }
    // The path: from the start to p*, inside P, bends at polygon vertices.
    assert_eq!(ce.path.first(), Some(&ce.start));
    assert_eq!(ce.path.last(), Some(&ce.point));
    for (k, w) in ce.path.windows(2).enumerate() {
        assert!(
            common::visible(&scene.polygon, &w[0], &w[1]),
            "path segment {k} leaves P"
        );
        if k > 0 {
            assert!(pts.contains(&w[0]), "bend {k} is not a polygon vertex");
        }
    }
    // |path| / r, recomputed.
    let mut len = SqrtSum::zero();
    for w in ce.path.windows(2) {
        let d = [&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]];
        len += SqrtSum::sqrt(&(&d[0] * &d[0] + &d[1] * &d[1])).unwrap();
    }
    let t = len.div_rational(&s.ratio).unwrap();
    assert_eq!(
        (t - ce.time_at_point.clone()).sign(),
        Sign::Zero,
        "time_at_point = |path|/r"
    );
    // p* lies strictly inside the first uncovered stretch, after its start.
    assert!(
        ce.time_lost < Real::from_sqrt_sum(&ce.time_at_point),
        "time_lost < time_at_point"
    );
    assert!(!ce.modes.is_empty() && ce.modes.last() == Some(&ce.states_at_loss));
}

/// Is the intruder at p uncovered: no closed triangle holding p is covered, by the law at p
/// (SPEC §5.5 written out here)?
fn uncovered_direct(s: &Strategy, pts: &[QPoint], tris: &[[u32; 3]], p: &QPoint) -> bool {
    let states = states_at(s, p);
    !tris.iter().any(|w| {
        let [x, y, z] = w.map(|v| &pts[v as usize]);
        [(x, y), (y, z), (z, x)]
            .iter()
            .all(|(u, v)| orient2d_rational(u, v, p) != Sign::Negative)
            && covered(s, *w, &states)
    })
}

/// A rational strictly between the reals lo < hi, at about lo + f·(hi − lo) (0 < f < 1),
/// checked exactly.
fn rational_between(lo: &Real, hi: &Real, f: f64) -> Rational {
    let (l, h) = (lo.to_f64_approx(), hi.to_f64_approx());
    for k in 0..40 {
        let g = f / f64::from(1u32 << (k % 20)).max(1.0);
        let x = Rational::from_float(l + (h - l) * if k < 20 { g } else { 0.5 }).unwrap();
        let xr = Real::from_rational(x.clone());
        if *lo < xr && xr < *hi {
            return x;
        }
    }
    panic!("no rational found between {lo} and {hi}");
}

/// `time_lost` is the first loss (`proofs/first-loss.md`), checked by direct evaluations of
/// the law: covered at a rational sample of every stretch of the path before it (and just
/// before it), uncovered just after it; and equal to T_j + u·|leg_j|/r at its reported place.
/// The stretches come from the walk (`partition::walk::along`), their coverage from the law
/// evaluated here.
fn check_first_loss(s: &Strategy, tri: &Triangulation, ce: &Counterexample) {
    let (pts, tris) = (s.points(), tri.triangles());
    let curves = vigil::verify::partition::Curves::of(s, tri);
    let per_r = Real::from_rational(q(1, 1) / &s.ratio); // 1/r
    let mut t0 = Real::zero();
    let mut before: Option<(Real, Real, QPoint, QPoint)> = None; // (lo, hi, a, b) of the last stretch
    for (j, w) in ce.path.windows(2).enumerate().take(ce.loss_leg + 1) {
        let d = [&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]];
        let len = Real::from_sqrt_sum(&SqrtSum::sqrt(&(&d[0] * &d[0] + &d[1] * &d[1])).unwrap());
        let at = |u: &Rational| -> QPoint { [&w[0][0] + &d[0] * u, &w[0][1] + &d[1] * u] };
        let time = |u: &Real| &t0 + &(&(u * &len) * &per_r);
        for st in vigil::verify::partition::walk::along(s, tri, &curves, &w[0], &w[1]).unwrap() {
            if j == ce.loss_leg && st.lo >= ce.loss_u {
                assert_eq!(
                    st.lo.cmp(&ce.loss_u),
                    std::cmp::Ordering::Equal,
                    "loss at a cut"
                );
                assert_eq!(st.hi.cmp(&ce.loss_hi), std::cmp::Ordering::Equal);
                break;
            }
            assert!(
                time(&st.hi) <= ce.time_lost,
                "a stretch before the first loss ends after it"
            );
            assert!(
                !uncovered_direct(s, pts, tris, &at(&st.u)),
                "uncovered at {:?}, before the first loss",
                st.point
            );
            before = Some((st.lo, st.hi, w[0].clone(), w[1].clone()));
        }
        if j == ce.loss_leg {
            assert_eq!(
                time(&ce.loss_u).cmp(&ce.time_lost),
                std::cmp::Ordering::Equal,
                "time_lost = T_j + u·|leg|/r"
            );
            // Uncovered just after the first loss (and at a rational time after it).
            for f in [1e-6, 1e-3, 0.5] {
                let u = rational_between(&ce.loss_u, &ce.loss_hi, f);
                assert!(
                    uncovered_direct(s, pts, tris, &at(&u)),
                    "covered just after the first loss (f = {f})"
                );
                assert!(time(&Real::from_rational(u)) > ce.time_lost);
            }
        }
        t0 = &t0 + &(&len * &per_r);
    }
    // Covered just before it (unless it is at t = 0), in the stretch that ends there.
    match &before {
        None => {
            assert!(ce.loss_leg == 0 || ce.path[..=ce.loss_leg].windows(2).all(|w| w[0] == w[1]))
        }
        Some((lo, hi, a, b)) => {
            let d = [&b[0] - &a[0], &b[1] - &a[1]];
            for f in [1.0 - 1e-6, 1.0 - 1e-3] {
                let u = rational_between(lo, hi, f);
                let p = [&a[0] + &d[0] * &u, &a[1] + &d[1] * &u];
                assert!(
                    !uncovered_direct(s, pts, tris, &p),
                    "uncovered just before the first loss"
                );
            }
        }
    }
    if ce.time_lost.is_zero() {
        assert!(before.is_none());
    } else {
        assert!(
            before.is_some(),
            "a positive first loss with nothing before it"
        );
    }
}

/// The first loss on the in-repo examples at several ratios (both metrics), all re-checked;
/// it comes strictly before p* is reached, and after the start when the start is covered; an
/// intruder starting at an uncovered point is lost at t = 0.
#[test]
fn first_loss_is_the_infimum_of_uncovered_times() {
    let mut positive = 0;
    for f in [
        "examples/builtin.json",
        "examples/floorplan.json",
        "examples/fig3-type1.json",
        "examples/fig4-type2.json",
        "examples/fig5-type3.json",
    ] {
        let p = pipeline(f);
        let (scene, tri) = (p.scene(), p.tri());
        let pts = common::vertices(scene);
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            for r in [q(1, 2), q(1, 1), q(2, 1)] {
                let s = p.law(&r, metric, Type2::Exact).unwrap();
                let v = p.verdict(&s).unwrap();
                let Some(ce) = &v.counterexample else {
                    continue;
                };
                check_counterexample(scene, &s, &pts, tri.triangles(), ce);
                check_first_loss(&s, tri, ce);
                if !uncovered_direct(&s, &pts, tri.triangles(), &ce.start) {
                    assert!(!ce.time_lost.is_zero(), "{f} r = {r}: a covered start");
                    positive += 1;
                }
                // Starting at p* (uncovered): lost at once.
                let again = certify(&s, tri, Some(&ce.point)).unwrap();
                let ce2 = again.counterexample.as_ref().expect("escapes");
                assert!(
                    ce2.time_lost.is_zero(),
                    "{f} r = {r}: from p*, {}",
                    ce2.time_lost
                );
                check_first_loss(&s, tri, ce2);
            }
        }
    }
    assert!(positive > 0, "no example with a covered start");
}

/// Random rational points strictly inside random triangles: none may be uncovered.
fn no_uncovered_sample(s: &Strategy, pts: &[QPoint], tris: &[[u32; 3]], n: usize, rng: &mut Rng) {
    for _ in 0..n {
        let t = rng.range(0, tris.len() as i64 - 1) as usize;
        let corner = tris[t].map(|v| &pts[v as usize]);
        let w = [rng.range(1, 1000), rng.range(1, 1000), rng.range(1, 1000)];
        let sum = w[0] + w[1] + w[2];
        let co = |k: usize| (0..3).fold(q(0, 1), |a, m| a + &corner[m][k] * q(w[m], sum));
        let p = [co(0), co(1)];
        let states = states_at(s, &p);
        assert!(
            covered(s, tris[t], &states),
            "tracked, but {p:?} in triangle {t} is uncovered"
        );
    }
}

/// Figure 3 by hand (see tests/partition.rs): tracked iff r² <= 1732000²/(2999956·3999824).
/// Just below and above, through the whole certify pipeline; and the same scene scaled by 3/2,
/// translated and listed clockwise gives the same verdicts.
#[test]
fn figure_three_by_hand_and_transformed() {
    let crit2 = q(1_732_000, 1) * q(1_732_000, 1) / (q(2_999_956, 1) * q(3_999_824, 1));
    let approx = (1_732_000f64 / 2_999_956f64.sqrt()) / 3_999_824f64.sqrt();
    let lo = q((approx * 1e6).floor() as i64, 1_000_000);
    let hi = &lo + q(1, 1_000_000);
    assert!(&lo * &lo < crit2 && crit2 < &hi * &hi);
    let original = pipeline("examples/fig3-type1.json");
    // Clockwise, scaled by 3/2, translated by (7, -3): vertex i becomes 5 - i.
    let mut poly: Vec<[String; 2]> = (0..6)
        .map(|v| {
            let p = original.scene().polygon.point(v);
            [
                (&p[0] * q(3, 2) + q(7, 1)).to_string(),
                (&p[1] * q(3, 2) - q(3, 1)).to_string(),
            ]
        })
        .collect();
    poly.reverse();
    let text = serde_json::json!({
        "format": "vigil-scene/1",
        "polygon": poly,
        "triangulation": [[5, 3], [3, 0], [2, 0]],
        "guards": [[3, 0]],
    })
    .to_string();
    let dir = std::env::temp_dir().join(format!("vigil-certify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let moved = dir.join("fig3-moved.json");
    std::fs::write(&moved, text).unwrap();
    let transformed = pipeline(&moved);
    for p in [&original, &transformed] {
        let (scene, tri) = (p.scene(), p.tri());
        assert!(scene.intruder.is_none(), "the verdict from every start");
        let pts = common::vertices(scene);
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            for (r, tracked) in [
                (lo.clone(), true),
                (hi.clone(), false),
                (q(1, 4), true),
                (q(1, 1), false),
            ] {
                let s = p.law(&r, metric, Type2::Exact).unwrap();
                let v = p.verdict(&s).unwrap();
                assert_eq!(v.tracked(), tracked, "r = {r} {metric:?}");
                assert_eq!(v.fixpoint.invariant().next().is_some(), tracked);
                match &v.counterexample {
                    Some(ce) => check_counterexample(scene, &s, &pts, tri.triangles(), ce),
                    None => no_uncovered_sample(&s, &pts, tri.triangles(), 2000, &mut Rng(7)),
                }
            }
        }
    }
}

/// Corpus polygons (n <= 200), several ratios, both metrics: every counterexample re-checked;
/// for TRACKED, 10^4 random rational points checked against the law (on the small ones).
#[test]
fn verdicts_on_corpus_polygons() {
    let mut rng = Rng(0xc3f1);
    let mut seen = [0usize; 3]; // tracked, escapes, unsupported
    for (f, samples) in [
        ("agp2009a-orthorand/random-20-1.pol", 10_000),
        ("agp2009a-simplerand/randsimple-20-3.pol", 10_000),
        ("agp2009a-rvk/randvon-20-2.pol", 10_000),
        ("agp2009a-simplerand/randsimple-40-6.pol", 2_000),
        ("agp2009a-orthorand/random-60-3.pol", 2_000),
        ("agp2009a-orthorand/random-200-1.pol", 300),
    ] {
        let p = pipeline(data(&format!("agplib/{f}")));
        let (scene, tri) = (p.scene(), p.tri());
        let pts = common::vertices(scene);
        for metric in [Metric::Geodesic, Metric::Euclidean] {
            for r in [q(1, 16), q(1, 4), q(1, 1)] {
                if f.contains("-200-") && metric == Metric::Euclidean {
                    continue; // the Euclidean law on n = 200 is slow; covered at n <= 60
                }
                let s = p.law(&r, metric, Type2::Exact).unwrap();
                // `certify` itself, not `Pipeline::verdict`: its typed error tells which
                // refusals are allowed.
                match certify(&s, tri, None) {
                    Ok(v) => match &v.counterexample {
                        Some(ce) => {
                            seen[1] += 1;
                            check_counterexample(scene, &s, &pts, tri.triangles(), ce);
                        }
                        None => {
                            seen[0] += 1;
                            no_uncovered_sample(&s, &pts, tri.triangles(), samples, &mut rng);
                        }
                    },
                    Err(VerdictError::Partition(
                        PartitionError::Unsupported { .. }
                        | PartitionError::NearlyCoincident { .. }
                        | PartitionError::TooThin { .. },
                    )) => {
                        eprintln!("refused: {f} {metric:?} r = {r}");
                        seen[2] += 1
                    }
                    Err(e) => panic!("{f} {metric:?} r = {r}: {e}"),
                }
            }
        }
    }
    eprintln!("tracked / escapes / refused (a limit): {seen:?}");
    assert!(seen[1] > 5, "{seen:?}");
    assert!(
        seen[2] * 10 <= seen[0] + seen[1] + seen[2],
        "too many refusals: {seen:?}"
    );
}

/// Large polygons whose `Real`-rung triangles used to be refused (`NearlyCoincident`: one
/// point built by two constructions, `proofs/regions.md` §2a) now get an exact verdict, and
/// the counterexample is re-checked independently.
#[test]
fn large_corpus_polygons_get_a_verdict() {
    for (f, r) in [
        ("agp2009a-orthorand/random-1000-1.pol", q(2, 1)),
        ("agp2009a-simplerand/randsimple-1000-1.pol", q(1, 2)),
    ] {
        let p = pipeline(data(&format!("agplib/{f}")));
        let (scene, tri) = (p.scene(), p.tri());
        let pts = common::vertices(scene);
        let s = p.law(&r, Metric::Geodesic, Type2::Exact).unwrap();
        let v = p.verdict(&s).unwrap_or_else(|e| panic!("{f} r = {r}: {e}"));
        match &v.counterexample {
            Some(ce) => check_counterexample(scene, &s, &pts, tri.triangles(), ce),
            None => no_uncovered_sample(&s, &pts, tri.triangles(), 300, &mut Rng(11)),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    /// Monotone in r: never ESCAPES at r1 and TRACKED at r2 > r1.
    #[test]
    fn certify_is_monotone_in_r(k in 0usize..3, a in 1i64..40, b in 1i64..40, den in 1i64..24) {
        let files = [
            "agp2009a-orthorand/random-20-1.pol",
            "agp2009a-simplerand/randsimple-20-3.pol",
            "agp2009a-rvk/randvon-20-2.pol",
        ];
        let p = pipeline(data(&format!("agplib/{}", files[k])));
        let (r1, r2) = (q(a.min(b), den), q(a.max(b) + 1, den));
        let verdict = |r: &Rational| {
            let s = p.law(r, Metric::Geodesic, Type2::Exact).unwrap();
            p.verdict(&s).ok().map(|v| v.tracked())
        };
        if let (Some(t1), Some(t2)) = (verdict(&r1), verdict(&r2)) {
            prop_assert!(t1 || !t2, "escapes at {} but tracks at {}", r1, r2);
        }
    }
}

/// The CLI: exit statuses, the JSON shape, determinism, and the automaton files.
#[test]
fn certify_command_line() {
    let (code, out, _) = vigil(&[
        "certify",
        "examples/fig3-type1.json",
        "--ratio",
        "1/4",
        "--json",
    ]);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "tracked");
    assert_eq!(v["ratio"], "1/4");
    assert_eq!(v["counterexample"], serde_json::Value::Null);
    let dir = std::env::temp_dir().join(format!("vigil-certify-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (auto, dot) = (dir.join("a.json"), dir.join("a.dot"));
    let args = [
        "certify",
        "examples/fig5-type3.json",
        "--ratio",
        "1/2",
        "--json",
        "--automaton",
        auto.to_str().unwrap(),
        "--dot",
        dot.to_str().unwrap(),
    ];
    let (code, out, _) = vigil(&args);
    assert_eq!(code, 1, "{out}");
    let (_, again, _) = vigil(&args);
    assert_eq!(out, again, "deterministic");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "escapes");
    let ce = &v["counterexample"];
    for key in [
        "point",
        "triangle",
        "path",
        "modes",
        "time_lost",
        "time_at_point",
        "guards_at_loss",
    ] {
        assert!(!ce[key].is_null(), "counterexample.{key}");
    }
    assert_eq!(ce["path"].as_array().unwrap().last(), Some(&ce["point"]));
    let a: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&auto).unwrap()).unwrap();
    assert_eq!(
        a["regions"].as_array().unwrap().len() as u64,
        v["regions"].as_u64().unwrap()
    );
    assert_eq!(a["fixpoint"]["iterations"], v["fixpoint"]["iterations"]);
    let d = std::fs::read_to_string(&dot).unwrap();
    assert!(d.starts_with("graph automaton {") && d.contains("--"));
    // Bad input: exit 2; the built-in example runs.
    let (code, _, err) = vigil(&["certify", "examples/fig3-type1.json", "--ratio", "-1"]);
    assert_eq!(code, 2, "{err}");
    let (code, out, _) = vigil(&["certify", "--json"]);
    assert!(code == 0 || code == 1, "{out}");
}

/// Figure 4 by hand (tests/law.rs, `proofs/atoms.md` §6.2): the type-2 guard 9-3 serves its
/// rest demand iff dist(A_ρ, A_α) = 1732 − 4r√499978 >= d_M = 2000r, i.e. iff
/// r <= 1732/(2000 + 4√499978) ≈ 0.358714; the other guards track at every ratio here, so
/// that is the verdict's threshold. Rationals 5e-5 either side (checked exactly), through
/// the atoms' cells on the `Real` rung, in both metrics.
#[test]
fn figure_four_type_two_threshold_by_hand() {
    let p = pipeline("examples/fig4-type2.json");
    let (scene, tri) = (p.scene(), p.tri());
    assert!(scene.intruder.is_none(), "the verdict from every start");
    let pts = common::vertices(scene);
    let below = |r: &Rational| {
        // r (2000 + 4√499978) < 1732, exactly.
        let lhs = SqrtSum::from_rational(r * q(2000, 1))
            + SqrtSum::sqrt(&q(499_978, 1))
                .unwrap()
                .mul_rational(&(r * q(4, 1)));
        (lhs - SqrtSum::from_rational(q(1732, 1))).sign() == Sign::Negative
    };
    let (lo, hi) = (q(35_866, 100_000), q(35_876, 100_000));
    assert!(below(&lo) && !below(&hi), "the bracket is right");
    for metric in [Metric::Geodesic, Metric::Euclidean] {
        for (r, tracked) in [
            (lo.clone(), true),
            (hi.clone(), false),
            (q(3, 10), true),
            (q(1, 2), false),
        ] {
            let s = p.law(&r, metric, Type2::Exact).unwrap();
            assert!(
                s.guards.iter().any(|g| !g.atoms.is_empty()) || r > q(1, 3),
                "atoms at r = {r}"
            );
            let v = p.verdict(&s).unwrap();
            assert_eq!(v.tracked(), tracked, "r = {r} {metric:?}");
            match &v.counterexample {
                Some(ce) => check_counterexample(scene, &s, &pts, tri.triangles(), ce),
                None => no_uncovered_sample(&s, &pts, tri.triangles(), 3000, &mut Rng(11)),
            }
        }
    }
}

//! Entry points shared by the cargo-fuzz targets (`fuzz/`) and the frozen fuzz regressions
//! (`tests/fuzz_regressions.rs`). Errors are fine; a panic, a hang, or a triangulation that
//! fails its exact checks is a bug.

use crate::exact::predicates::{ExactPoints, I128Points};
use crate::geom::triangulate::{from_diagonals, triangulate, Triangulator};
use crate::geom::validate::{validate_ring, validate_ring_brute_force};
use crate::io::{self, Format};
use crate::limits::Limits;
use crate::scene::Scene;

/// Arbitrary text through the exact-number parser and `evaluate` (small caps keep each input
/// fast): errors are fine; a panic is a bug, and so is an accepted expression whose printed
/// form does not read back to the same value, or a decimal that contradicts the sign.
pub fn exact_syntax(data: &[u8]) {
    use crate::exact::syntax::{evaluate_within, parse_real_within};
    use crate::exact::Sign;
    const CAP: u64 = 4096;
    let Some((&d, rest)) = data.split_first() else {
        return;
    };
    if rest.len() > 512 {
        return;
    }
    let text = String::from_utf8_lossy(rest);
    let Ok(x) = parse_real_within(&text, CAP) else {
        return;
    };
    let printed = x.to_string();
    let y = parse_real_within(&printed, CAP)
        .unwrap_or_else(|e| panic!("{text:?} printed as {printed:?}, which does not parse: {e}"));
    if let Ok(s) = x.sub(&y).try_sign_within(CAP) {
        assert_eq!(
            s,
            Sign::Zero,
            "{text:?} printed as {printed:?}, another value"
        );
    }
    let digits = usize::from(d % 40);
    if let Ok(r) = evaluate_within(&text, digits, CAP) {
        let magnitude_zero = r.decimal.chars().all(|c| c == '0' || c == '.' || c == '-');
        assert!(!r.decimal.starts_with('-') || r.sign < 0, "{text:?}: {r:?}");
        assert!(!r.zero || magnitude_zero, "{text:?}: {r:?}");
        assert_eq!(r.zero, r.sign == 0, "{text:?}: {r:?}");
    }
}

/// A scene (any format, chosen by the first byte), a ratio and an intruder point (from the
/// next bytes) through the law: errors are fine; a panic is a bug, and so is a placement that
/// breaks the law's invariants (a in [0, 1], at the active endpoint exactly when δ = 0).
pub fn law(data: &[u8]) {
    use crate::exact::Rational;
    use crate::geodesic::Metric;
    use crate::law::strategy::{State, Type2};
    if data.len() < 6 || data.len() > 4096 {
        return;
    }
    let format = format_of(data[0]);
    let ratio = ratio_of(data[1], data[2]);
    let metric = if data[3].is_multiple_of(2) {
        Metric::Geodesic
    } else {
        Metric::Euclidean
    };
    let w = [i64::from(data[4] % 7), i64::from(data[5] % 7), 1];
    let Some(p) = classified(&data[6..], format, 200) else {
        return;
    };
    let (scene, tri) = (p.scene(), p.tri());
    let Ok(s) = p.law(&ratio, metric, Type2::Exact) else {
        return;
    };
    // A rational point of a triangle chosen by the data.
    let t = tri.triangles()[usize::from(data[4]) % tri.triangles().len()];
    let sum = w[0] + w[1] + w[2];
    let coord = |k: usize| {
        (0..3).fold(Rational::from_integer(0.into()), |acc, j| {
            acc + scene.polygon.point(t[j] as usize)[k].clone()
                * Rational::new(w[j].into(), sum.into())
        })
    };
    let p = [coord(0), coord(1)];
    let placements: Vec<_> = (0..s.guards.len())
        .map(|i| s.placement(i, &p).expect("a point of a triangle is in P"))
        .collect();
    for (g, pl) in s.guards.iter().zip(&placements) {
        assert!(
            pl.a >= crate::exact::Value::zero() && pl.a <= crate::exact::Value::one(),
            "a = {}",
            pl.a
        );
        if let (Some(alpha), Some(delta)) = (g.active, &pl.delta) {
            let at_alpha = match pl.state {
                State::AtV1 => g.segment[0] == alpha,
                State::AtV2 => g.segment[1] == alpha,
                State::Moving => false,
            };
            assert_eq!(at_alpha, delta.is_zero(), "guard {:?}", g.segment);
        }
    }
    // Type-2 atoms: the nearest point of each atom exists and lies in it; its corners too.
    for g in &s.guards {
        for a in &g.atoms {
            let (_, q) = a
                .atom
                .nearest(&p)
                .expect("a non-empty atom has a nearest point");
            assert!(a.atom.contains(&q), "nearest point outside its atom");
            assert!(a.atom.vertices().iter().all(|v| a.atom.contains(v)));
        }
    }
    let covered = s.covered(tri, &placements);
    let _ = s.uncovered(tri, &covered, &p);
    // The critical curves: every s_ext arc lies on its circle (checked by `Arc::new`) and in
    // its triangle.
    for g in &s.guards {
        for (t, piece) in g.s_ext(tri).pieces {
            let (a, b) = match &piece {
                crate::law::strategy::SExtPiece::Exact(
                    crate::geodesic::level::LevelPiece::Arc(a),
                ) => (a.start().clone(), a.end().clone()),
                crate::law::strategy::SExtPiece::Exact(
                    crate::geodesic::level::LevelPiece::Segment(a, b, (n, k)),
                ) => {
                    // Both ends exactly on the level line n·p = k.
                    for e in [a, b] {
                        let zero = crate::exact::Rational::from_integer(0.into());
                        let v = e.linear(&zero, &n[0], &n[1]);
                        let d = v.checked_sub(&crate::exact::OneRoot::from_sqrt_sum(k.clone()));
                        assert!(d.is_some_and(|d| d.is_zero()), "segment end off its line");
                    }
                    (a.clone(), b.clone())
                }
                // Atom pieces: checked by the tests against the field (Real data).
                crate::law::strategy::SExtPiece::Real(_) => continue,
            };
            let tv = tri.triangles()[t];
            for x in [&a, &b] {
                for k in 0..3 {
                    let (u, v) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
                    let o = x.orient(&scene.polygon.point(u), &scene.polygon.point(v));
                    assert_ne!(
                        o,
                        crate::exact::Sign::Negative,
                        "s_ext piece outside triangle {t}"
                    );
                }
            }
        }
    }
}

/// A scene (any format, by the first byte), a ratio and a metric through the whole verdict:
/// errors are fine, but a failed self-check (`VerdictError::Internal`) or a panic is a bug;
/// TRACKED must leave the fixpoint non-empty, and a counterexample must end at p*.
pub fn certify(data: &[u8]) {
    use crate::geodesic::Metric;
    use crate::law::strategy::{Strategy, Type2};
    use crate::verify::verdict::VerdictError;
    if data.len() < 5 || data.len() > 4096 {
        return;
    }
    let format = format_of(data[0]);
    let ratio = ratio_of(data[1], data[2]);
    let metric = if data[3].is_multiple_of(2) {
        Metric::Geodesic
    } else {
        Metric::Euclidean
    };
    let type2 = if data[4] % 4 == 3 {
        Type2::Triangle
    } else {
        Type2::Exact
    };
    let Some(p) = classified(&data[5..], format, 40) else {
        return;
    };
    let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
    let Ok(s) = Strategy::new(&scene.polygon, tri, c, &ratio, metric, type2) else {
        return;
    };
    match crate::verify::verdict::certify(&s, tri, scene.intruder.as_ref()) {
        Ok(v) => {
            assert_eq!(v.tracked(), v.fixpoint.invariant().next().is_some());
            if let Some(ce) = &v.counterexample {
                assert_eq!(ce.path.last(), Some(&ce.point));
            }
        }
        Err(VerdictError::Internal(m)) => panic!("internal: {m}"),
        Err(VerdictError::Partition(
            e @ crate::verify::partition::PartitionError::NoState { .. },
        )) => {
            panic!("{e}")
        }
        Err(VerdictError::Partition(_)) => {}
    }
}

/// The input format a fuzz input's option byte selects.
fn format_of(b: u8) -> Format {
    [Format::Scene, Format::Geojson, Format::Wkt, Format::Pol][usize::from(b % 4)]
}

/// The ratio two option bytes select: (1 + a mod 16) / (1 + b mod 8).
fn ratio_of(a: u8, b: u8) -> crate::exact::Rational {
    crate::exact::Rational::new(
        (1 + i64::from(a % 16)).into(),
        (1 + i64::from(b % 8)).into(),
    )
}

/// A scene, a ratio and k = 2 or 3 intruders through the k-intruder verdict (issue 21):
/// no panic, no internal error; one intruder escaping implies k escaping (the duplicate
/// argument of `proofs/multi-intruder.md` §5); a counterexample replays in the k-intruder
/// simulation (all arrive at its `time`, intruder 1 then uncovered).
pub fn certify_k(data: &[u8]) {
    use crate::law::strategy::{Strategy, Type2};
    use crate::verify::verdict::VerdictError;
    if data.len() < 4 || data.len() > 4096 {
        return;
    }
    let format = format_of(data[0]);
    let ratio = ratio_of(data[1], data[2]);
    let k = 2 + usize::from(data[3] % 2);
    let Some(p) = classified(&data[4..], format, 30) else {
        return;
    };
    let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
    let metric = crate::geodesic::Metric::Geodesic;
    let Ok(s) = Strategy::new(&scene.polygon, tri, c, &ratio, metric, Type2::Exact) else {
        return;
    };
    let check = |r: Result<crate::verify::multi::MultiVerdict, VerdictError>| match r {
        Ok(v) => Some(v),
        Err(VerdictError::Internal(m)) => panic!("internal: {m}"),
        Err(VerdictError::Partition(
            e @ crate::verify::partition::PartitionError::NoState { .. },
        )) => panic!("{e}"),
        Err(VerdictError::Partition(_)) => None,
    };
    let Some(one) = check(crate::verify::multi::certify_k(&s, tri, &[], 1)) else {
        return;
    };
    let Some(many) = check(crate::verify::multi::certify_k(&s, tri, &[], k)) else {
        return;
    };
    assert!(
        one.tracked() || !many.tracked(),
        "k = {k} tracked, one intruder escapes"
    );
    if let Some(ce) = &many.counterexample {
        assert!(ce.helpers < k);
        assert!(ce.time_lost <= crate::exact::Real::from_sqrt_sum(&ce.time));
        if let Ok(sim) = crate::law::sim_multi::simulate_k(&s, tri, &ce.paths) {
            assert!(sim.duration == ce.time, "the configuration's time");
            assert_eq!(
                sim.covered_at_end(0),
                Some(false),
                "intruder 1 uncovered at the end"
            );
        }
    }
}

/// A scene through `rmax` (a coarse width, few decisions) and `simulate` (along the
/// counterexample at the bracket's upper end, else along a geodesic between two triangles
/// picked by the input): no panic, no internal error, no guard faster than v_g.
pub fn rmax_and_simulate(data: &[u8]) {
    use crate::exact::Rational;
    use crate::geodesic::Metric;
    use crate::law::strategy::{Strategy, Type2};
    if data.len() < 4 || data.len() > 4096 {
        return;
    }
    let format = format_of(data[0]);
    let metric = if data[1].is_multiple_of(2) {
        Metric::Geodesic
    } else {
        Metric::Euclidean
    };
    let Some(p) = classified(&data[4..], format, 24) else {
        return;
    };
    let (scene, tri, c) = (p.scene(), p.tri(), &p.classification);
    let opts = crate::rmax::RmaxOptions {
        width: Rational::new(1.into(), 16.into()),
        metric,
        type2: Type2::Exact,
        max_decisions: 6,
        intruders: 1,
    };
    let report = match crate::rmax::rmax(&scene.polygon, tri, c, None, &opts, &mut |_| {}) {
        Ok(r) => Some(r),
        Err(e) if e.is_limit() => None,
        Err(e) => panic!("rmax: {e}"),
    };
    let ratio = Rational::new((1 + i64::from(data[2] % 12)).into(), 4.into());
    let Ok(s) = Strategy::new(&scene.polygon, tri, c, &ratio, metric, Type2::Exact) else {
        return;
    };
    let path = match report.and_then(|r| r.witness) {
        Some((_, ce)) => ce.path,
        None => {
            let nt = tri.triangles().len();
            let centroid = |t: usize| {
                let tv = tri.triangles()[t % nt];
                let three = Rational::from_integer(3.into());
                let c = |k: usize| {
                    tv.iter()
                        .map(|&v| s.points()[v as usize][k].clone())
                        .fold(Rational::from_integer(0.into()), |a, b| a + b)
                        / &three
                };
                [c(0), c(1)]
            };
            let (a, b) = (
                centroid(usize::from(data[3])),
                centroid(usize::from(data[2])),
            );
            match crate::geodesic::path::shortest_path(s.points(), tri, &a, &b) {
                Some(p) => p,
                None => return,
            }
        }
    };
    match crate::law::sim::simulate(&s, tri, &path) {
        Ok(sim) => assert!(sim.speed_ok, "a guard faster than v_g"),
        Err(crate::law::sim::SimError::Partition(_)) => {}
        Err(e) => panic!("simulate on a path inside P: {e}"),
    }
}

/// A scene read from fuzz bytes (at most `max_vertices`), triangulated, with its minimum
/// deployment classified; `None` for any input error.
/// A scene (at most 16 vertices) through `plan::plan` at a ratio from the input, and the
/// steering searches: no panic, no internal error; the plan is complete, never below the DP
/// lower bound, and its verdict is TRACKED when re-certified here; `steer` keeps the size.
pub fn plan(data: &[u8]) {
    use crate::exact::Rational;
    use crate::geodesic::Metric;
    use crate::law::strategy::{Strategy, Type2};
    if data.len() < 4 || data.len() > 4096 {
        return;
    }
    let format = format_of(data[0]);
    let Some(pl) = classified(&data[4..], format, 16) else {
        return;
    };
    let (scene, tri, c) = (pl.scene(), pl.tri(), &pl.classification);
    let (poly, min) = (&scene.polygon, &c.guards);
    let min: Vec<[usize; 2]> = min.iter().map(|g| g.segment).collect();
    let s =
        crate::guards::steer::steer(poly, tri, &min, 200).expect("steer on a complete deployment");
    assert_eq!(s.guards.len(), min.len());
    assert!(crate::guards::deploy::uncovered(tri, &s.guards).is_empty());
    let ratio = Rational::new((1 + i64::from(data[1] % 12)).into(), 8.into());
    let opts = crate::plan::PlanOptions {
        ratio: ratio.clone(),
        metric: Metric::Geodesic,
        type2: Type2::Exact,
        max_guards: None,
        intruders: 1,
    };
    let p = match crate::plan::plan(poly, tri, None, &opts, &mut |_, _| {}) {
        Ok(p) => p,
        Err(crate::plan::PlanError::Verdict(_) | crate::plan::PlanError::Strategy(_)) => return,
        Err(e) => panic!("plan: {e}"),
    };
    assert!(crate::guards::deploy::uncovered(tri, &p.guards).is_empty());
    assert!(p.guards.len() >= p.lower_bound);
    let c = crate::guards::steer::classify(poly, tri, &p.guards).expect("the plan classifies");
    let s = Strategy::new(poly, tri, &c, &ratio, Metric::Geodesic, Type2::Exact)
        .expect("the plan's strategy builds");
    let v = crate::verify::verdict::certify(&s, tri, None).expect("the plan's verdict");
    assert!(v.tracked(), "a plan that escapes");
}

fn classified(
    data: &[u8],
    format: Format,
    max_vertices: usize,
) -> Option<crate::pipeline::Pipeline> {
    use crate::pipeline::{Loaded, Source};
    let limits = Limits {
        max_vertices,
        ..fuzz_limits()
    };
    let source = Source::Bytes {
        bytes: data,
        format,
    };
    let mut loaded = Loaded::load(&source, Triangulator::Auto, &limits).ok()?;
    // The minimum deployment, whatever guards the input names.
    loaded.scene.guards = None;
    loaded.deploy(None).ok()
}

/// Small limits keep each fuzz input fast.
pub fn fuzz_limits() -> Limits {
    Limits {
        max_vertices: 5_000,
        max_digits: 300,
        max_denominator_bits: 2_000,
        max_bytes: 1 << 20,
    }
}

/// Read `data` in `format`, validate, triangulate both ways, check guards, and feed the
/// diagonals back as a given triangulation.
pub fn pipeline(data: &[u8], format: Format) {
    let limits = fuzz_limits();
    let Ok(raw) = io::parse(data, format, &limits) else {
        return;
    };
    // Writing and re-reading a scene is the identity on its values. The digit limit is
    // lifted for the re-read: exponent notation (`1.5e300`) is written out as an exact
    // integer or fraction, which can have more digits than the text it came from.
    let text = io::write_scene(&raw);
    let relaxed = Limits {
        max_digits: usize::MAX,
        ..limits.clone()
    };
    let again = io::parse(text.as_bytes(), Format::Scene, &relaxed)
        .unwrap_or_else(|e| panic!("a written scene does not read back: {e}\n{text}"));
    assert_eq!(raw.polygon.len(), again.polygon.len());
    for (p, q) in raw.polygon.iter().zip(&again.polygon) {
        assert!(
            p[0].to_rational() == q[0].to_rational() && p[1].to_rational() == q[1].to_rational()
        );
    }
    let Ok(scene) = Scene::from_raw(&raw, &limits) else {
        return;
    };
    let Ok(tri) = scene.triangulation(Triangulator::Auto) else {
        // Only a given (invalid) triangulation may be refused.
        assert!(scene.diagonals.is_some(), "computed triangulation failed");
        return;
    };
    let _ = scene.check_guards(&tri);
    let d =
        crate::guards::deploy::minimum(&scene.polygon, &tri).expect("minimum deployment failed");
    assert!(d.guards.len() <= scene.polygon.n() / 4);
    crate::guards::classify::classify(&scene.polygon, &tri, &d)
        .expect("classification of the minimum deployment failed");
    if let Some(g) = &scene.guards {
        if let Ok(given) = crate::guards::deploy::check_given(&scene.polygon, &tri, g) {
            crate::guards::classify::classify(&scene.polygon, &tri, &given)
                .expect("classification of a given deployment failed");
        }
    }
    for how in [Triangulator::Monotone, Triangulator::Cdt] {
        let t = triangulate(&scene.polygon, how).expect("exact triangulation failed");
        assert_eq!(t.triangles().len(), scene.polygon.n() - 2);
    }
    let d: Vec<[usize; 2]> = tri
        .diagonals()
        .iter()
        .map(|d| [d[0] as usize, d[1] as usize])
        .collect();
    let g = from_diagonals(&scene.polygon, &d).expect("own diagonals refused");
    assert_eq!(g.triangles(), tri.triangles());
}

/// Interpret bytes as a ring of points with coordinates in 0..16 and cross-check the sweep.
pub fn ring_ints(data: &[u8]) {
    let pts: Vec<[i128; 2]> = data
        .chunks_exact(2)
        .take(40)
        .map(|c| [(c[0] % 16) as i128, (c[1] % 16) as i128])
        .collect();
    if pts.len() < 4 {
        return;
    }
    let p = I128Points(&pts);
    let fast = validate_ring(&p, |_| String::new());
    let slow = validate_ring_brute_force(&p);
    assert_eq!(
        fast.is_ok(),
        slow.is_ok(),
        "sweep {fast:?} vs brute force {slow:?} on {pts:?}"
    );
    if fast.is_ok() {
        let nums: Vec<[io::number::Num; 2]> = pts
            .iter()
            .map(|q| {
                [
                    io::number::Num::Double(q[0] as f64),
                    io::number::Num::Double(q[1] as f64),
                ]
            })
            .collect();
        let poly =
            crate::geom::Polygon::new(&nums, &fuzz_limits()).expect("validated ring refused");
        for how in [
            Triangulator::Auto,
            Triangulator::Monotone,
            Triangulator::Cdt,
        ] {
            let t = triangulate(&poly, how).expect("triangulation of a simple ring failed");
            assert_eq!(t.triangles().len(), p.len() - 2);
        }
    }
}

/// Bytes as small rational data for two circles and a segment, through every curve primitive:
/// no panic, and every reported intersection point lies exactly on its curves.
pub fn curves(data: &[u8]) {
    use crate::exact::{Rational, Sign, SqrtSum};
    use crate::geom::curve::{
        circle_circle, line_circle, segment_circle, vertical_crossings, Circle, CircleCircle,
        LineCircle,
    };
    if data.len() < 12 {
        return;
    }
    let v = |i: usize| {
        Rational::new(
            ((data[i] as i64) - 128).into(),
            (1 + (data[i + 1] % 8) as i64).into(),
        )
    };
    let radius = |i: usize| {
        let a = SqrtSum::from_rational(Rational::from_integer(((data[i] % 16) as i64).into()));
        let b = SqrtSum::sqrt(&Rational::from_integer(((data[i + 1] % 32) as i64).into()))
            .unwrap_or_else(|_| SqrtSum::zero());
        a + b
    };
    let (Some(c1), Some(c2)) = (
        Circle::new([v(0), v(2)], radius(4)),
        Circle::new([v(6), v(8)], radius(10)),
    ) else {
        return;
    };
    let p = [v(0), v(8)];
    let q = [v(2), v(6)];
    let points = match circle_circle(&c1, &c2) {
        CircleCircle::TwoIntersects(a, b) => vec![a, b],
        CircleCircle::Tangent(a) => vec![a],
        CircleCircle::NoIntersect | CircleCircle::Overlapping => vec![],
    };
    for x in &points {
        assert_eq!(x.side_of_circle(&c1), Sign::Zero);
        assert_eq!(x.side_of_circle(&c2), Sign::Zero);
    }
    if p != q {
        for r in [line_circle(&p, &q, &c1), segment_circle(&p, &q, &c2)] {
            if let LineCircle::TwoIntersects(a, _)
            | LineCircle::Tangent(a)
            | LineCircle::OneIntersect(a) = r
            {
                assert_eq!(a.orient(&p, &q), Sign::Zero);
            }
        }
    }
    let _ = vertical_crossings(&c1, &v(2));
}

/// Two random arcs (small rational centres, radii `a + √b`, endpoints in rational directions
/// or on random lines, so with and without radicands of their own) and a segment through
/// every arc primitive: intersection points lie exactly on both curves with the places
/// reported, swapping the arcs gives the same points, extremes and crossings are consistent.
pub fn arcs(data: &[u8]) {
    use crate::exact::{Rational, Sign, SqrtSum};
    use crate::geom::arc::{
        arc_arc, cmp_along_arc, line_arc, segment_arc, vertical_crossings, x_extremes, Arc, ArcArc,
        Hit, LineArc, Overlap, Place,
    };
    use crate::geom::curve::{line_circle, Circle, LineCircle, QPoint, RootPoint};
    use crate::geom::Orientation;
    use std::cmp::Ordering;

    let byte = |i: usize| data.get(i).copied().unwrap_or(0);
    let small = |i: usize| {
        Rational::new(
            (i64::from(byte(i) % 32) - 16).into(),
            (1 + i64::from(byte(i + 1) % 4)).into(),
        )
    };
    let radius = |i: usize| {
        let a = SqrtSum::from_integer(i64::from(byte(i) % 8));
        let b = SqrtSum::sqrt(&Rational::from_integer(
            (i64::from(byte(i + 1)) % 24).into(),
        ))
        .unwrap_or_else(|_| SqrtSum::zero());
        a + b
    };
    // A point of `c`: in the rational direction (n² − m², 2mn)/(n² + m²) turned by quarters,
    // or the crossing of `c` with the line through its centre offset and a small point.
    let endpoint = |c: &Circle, i: usize| -> RootPoint {
        let (m, n) = (i64::from(byte(i) % 5), 1 + i64::from(byte(i + 1) % 5));
        let quarter = byte(i + 2) % 4;
        if byte(i + 3) % 3 == 0 {
            let p: QPoint = [&c.center[0] + small(i + 4), &c.center[1] + small(i + 5)];
            let q: QPoint = [small(i + 6), small(i + 7)];
            if p != q {
                if let LineCircle::TwoIntersects(a, b) = line_circle(&p, &q, c) {
                    return if quarter % 2 == 0 { a } else { b };
                }
            }
        }
        let d = Rational::from_integer((n * n + m * m).into());
        let (mut u, mut v) = (
            Rational::from_integer((n * n - m * m).into()) / &d,
            Rational::from_integer((2 * m * n).into()) / &d,
        );
        for _ in 0..quarter {
            (u, v) = (-v, u);
        }
        RootPoint {
            ax: SqrtSum::from_rational(c.center[0].clone()) + c.radius.mul_rational(&u),
            ay: SqrtSum::from_rational(c.center[1].clone()) + c.radius.mul_rational(&v),
            bx: SqrtSum::zero(),
            by: SqrtSum::zero(),
            gamma: SqrtSum::zero(),
        }
    };
    let make = |i: usize, same_as: Option<&Circle>| -> Option<Arc> {
        let c = match same_as {
            Some(c) => c.clone(),
            None => Circle::new([small(i), small(i + 2)], radius(i + 4))?,
        };
        let (s, e) = (endpoint(&c, i + 6), endpoint(&c, i + 14));
        let o = if byte(i + 22) % 2 == 0 {
            Orientation::Ccw
        } else {
            Orientation::Cw
        };
        let arc = Arc::new(c, s, e, o);
        assert!(arc.is_ok(), "constructed endpoints are on the circle");
        arc.ok()
    };
    let Some(a) = make(0, None) else {
        return;
    };
    // Sometimes the second arc is on the same circle (the overlapping case).
    let same = (byte(23) % 4 == 0).then(|| a.circle().clone());
    let Some(b) = make(24, same.as_ref()) else {
        return;
    };

    let check = |h: &Hit, first: Option<&Arc>, second: &Arc| {
        assert_eq!(h.point.side_of_circle(second.circle()), Sign::Zero);
        assert_eq!(second.place(&h.point), Some(h.on_second));
        if let Some(f) = first {
            assert_eq!(h.point.side_of_circle(f.circle()), Sign::Zero);
            assert_eq!(f.place(&h.point), Some(h.on_first));
        }
    };
    let hits = |r: &ArcArc| -> Vec<Hit> {
        match r {
            ArcArc::Tangent(h) | ArcArc::OneIntersect(h) => vec![h.clone()],
            ArcArc::TwoIntersects(x, y) => vec![x.clone(), y.clone()],
            ArcArc::NoIntersect | ArcArc::Overlapping(_) => Vec::new(),
        }
    };
    let r = arc_arc(&a, &b);
    let swapped = arc_arc(&b, &a);
    let (hr, hs) = (hits(&r), hits(&swapped));
    assert_eq!(hr.len(), hs.len());
    for h in &hr {
        check(h, Some(&a), &b);
        assert!(hs.iter().any(|g| g.point.same_point(&h.point)
            && (g.on_first, g.on_second) == (h.on_second, h.on_first)));
    }
    if let ArcArc::Overlapping(pieces) = &r {
        assert!(!pieces.is_empty() && pieces.len() <= 2);
        assert!(matches!(swapped, ArcArc::Overlapping(_)));
        for p in pieces {
            let ends = match p {
                Overlap::Point(x) => vec![x.clone()],
                Overlap::Arc(x) => vec![x.start().clone(), x.end().clone()],
            };
            for x in ends {
                assert!(a.contains(&x) && b.contains(&x));
            }
        }
    }

    let (p, q) = ([small(48), small(50)], [small(52), small(54)]);
    if p != q {
        for (res, is_segment) in [
            (segment_arc(&p, &q, &a), true),
            (line_arc(&p, &q, &a), false),
        ] {
            let hs = match res {
                LineArc::Tangent(h) | LineArc::OneIntersect(h) => vec![h],
                LineArc::TwoIntersects(x, y) => vec![x, y],
                LineArc::NoIntersect => Vec::new(),
            };
            for h in &hs {
                check(h, None, &a);
                assert_eq!(h.point.orient(&p, &q), Sign::Zero);
                let at_p = h.point.same_point(&RootPoint::from_rational(&p));
                assert_eq!(is_segment && at_p, h.on_first == Place::Start);
            }
        }
    }

    let (lo, hi) = x_extremes(&a);
    assert!(lo <= hi);
    for e in [a.start(), a.end()] {
        assert!(lo <= e.x() && e.x() <= hi);
    }
    let c = small(56);
    let ys = vertical_crossings(&a, &c);
    assert!(ys.len() <= 2);
    assert!(ys.windows(2).all(|w| w[0] < w[1]));
    if !ys.is_empty() {
        // The arc has points with x = c, so c is within its x-range.
        assert!(lo.cmp_rational(&c) != Ordering::Greater && hi.cmp_rational(&c) != Ordering::Less);
    }
    if let [x, y, ..] = &hr[..] {
        let o = cmp_along_arc(&a, &x.point, &y.point);
        assert_eq!(o.reverse(), cmp_along_arc(&a, &y.point, &x.point));
        assert_ne!(o, Ordering::Equal);
    }
}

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
    let d = crate::deploy::minimum(&scene.polygon, &tri).expect("minimum deployment failed");
    assert!(d.guards.len() <= scene.polygon.n() / 4);
    crate::classify::classify(&scene.polygon, &tri, &d)
        .expect("classification of the minimum deployment failed");
    if let Some(g) = &scene.guards {
        if let Ok(given) = crate::deploy::check_given(&scene.polygon, &tri, g) {
            crate::classify::classify(&scene.polygon, &tri, &given)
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

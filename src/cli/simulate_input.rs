//! `vigil simulate`'s intruders: a path file, a generated adversary, or the counterexample of
//! a `certify --json` output to replay, each read exactly with errors naming the field.

use crate::error::{Error, ParseError};
use crate::exact::{Rational, Real};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::law::strategy::Strategy;
use crate::limits::Limits;

fn bad(m: impl Into<String>) -> Error {
    Error::Parse(ParseError::new(m.into()))
}

fn bad_at(location: &str, m: impl Into<String>) -> Error {
    Error::Parse(ParseError::at(location, m))
}

/// One coordinate, a JSON string or number read exactly; `at` names it (`path[3][1]`).
fn number(v: &serde_json::Value, at: &str, limits: &Limits) -> Result<Rational, Error> {
    let text = match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Number(n) => n.to_string(),
        other => {
            return Err(bad_at(
                at,
                format!("a coordinate must be a number, got {other}"),
            ))
        }
    };
    crate::io::number::parse_num(&text, limits)
        .map(|n| n.to_rational())
        .map_err(|e| match e {
            crate::io::number::NumberError::Limit(l) => Error::Limit(l),
            crate::io::number::NumberError::Bad(m) => bad_at(at, m),
        })
}

/// A list of `[x, y]` points; `at` names the list (`--path FILE: path`), and each error
/// the point and coordinate (`…path[2][0]`).
fn points(v: &serde_json::Value, at: &str, limits: &Limits) -> Result<Vec<QPoint>, Error> {
    let list = v.as_array().ok_or_else(|| {
        bad_at(
            at,
            format!("expected a list of [x, y] points, got {}", short(v)),
        )
    })?;
    list.iter()
        .enumerate()
        .map(|(i, p)| match p.as_array().map(Vec::as_slice) {
            Some([x, y]) => Ok([
                number(x, &format!("{at}[{i}][0]"), limits)?,
                number(y, &format!("{at}[{i}][1]"), limits)?,
            ]),
            _ => Err(bad_at(
                &format!("{at}[{i}]"),
                format!("a path point must be [x, y], got {}", short(p)),
            )),
        })
        .collect()
}

/// A JSON value for a message, cut to 60 characters.
fn short(v: &serde_json::Value) -> String {
    let t = v.to_string();
    if t.chars().count() > 60 {
        format!("{}...", t.chars().take(57).collect::<String>())
    } else {
        t
    }
}

/// Read a JSON argument file within `--max-bytes`; `flag` (`--path FILE`) prefixes errors.
fn read_json(
    path: &std::path::Path,
    flag: &str,
    limits: &Limits,
) -> Result<serde_json::Value, Error> {
    if let Ok(meta) = std::fs::metadata(path) {
        limits.check_bytes(meta.len())?;
    }
    let text = std::fs::read_to_string(path).map_err(|e| Error::Io(format!("{flag}: {e}")))?;
    serde_json::from_str(&text).map_err(|e| bad(format!("{flag}: not JSON: {e}")))
}

/// A path file: `{"path": [[x, y], ...]}` (free-form keys name, description, comment, x-*
/// allowed, as in a scene) or a bare list of points.
pub(super) fn read_path(path: &std::path::Path, limits: &Limits) -> Result<Vec<QPoint>, Error> {
    let flag = format!("--path {}", path.display());
    let v = read_json(path, &flag, limits)?;
    let list = match &v {
        serde_json::Value::Object(o) => {
            let list = o
                .get("path")
                .ok_or_else(|| bad(format!("{flag}: missing \"path\"")))?;
            for k in o.keys() {
                let free =
                    k.starts_with("x-") || matches!(k.as_str(), "name" | "description" | "comment");
                if k != "path" && !free {
                    return Err(bad(format!(
                        "{flag}: unknown key \"{k}\" (expected \"path\"; free-form keys: name, description, comment, x-*)"
                    )));
                }
            }
            list
        }
        serde_json::Value::Array(_) => &v,
        other => {
            return Err(bad(format!(
                "{flag}: expected {{\"path\": [[x, y], ...]}} or a list of points, got {}",
                short(other)
            )))
        }
    };
    points(list, &format!("{flag}: path"), limits)
}

/// What a replay checks: the certified first loss and arrival at p*, as their exact texts
/// and values.
pub(super) struct Certified {
    pub time_lost: String,
    pub time_at_point: String,
    lost: Real,
    at_point: Real,
}

impl Certified {
    pub(super) fn lost(&self) -> &Real {
        &self.lost
    }

    pub(super) fn at_point(&self) -> &Real {
        &self.at_point
    }
}

/// An exact time of the certificate, `{"exact": "...", "decimal": "..."}` (the decimal is
/// display only): missing or malformed is an input error naming the field.
fn certified_time(
    ce: &serde_json::Map<String, serde_json::Value>,
    key: &str,
    flag: &str,
) -> Result<(String, Real), Error> {
    let at = format!("{flag}: counterexample.{key}");
    let t = ce.get(key).ok_or_else(|| bad_at(&at, "missing"))?;
    let obj = t.as_object().ok_or_else(|| {
        bad_at(
            &at,
            format!(
                "expected {{\"exact\": ..., \"decimal\": ...}}, got {}",
                short(t)
            ),
        )
    })?;
    let at = format!("{at}.exact");
    let text = match obj.get("exact") {
        None => return Err(bad_at(&at, "missing")),
        Some(serde_json::Value::String(s)) => s.clone(),
        Some(other) => {
            return Err(bad_at(
                &at,
                format!("expected an exact number as a string, got {}", short(other)),
            ))
        }
    };
    use crate::exact::syntax::SyntaxErrorKind as K;
    match crate::exact::syntax::parse_real(&text) {
        Ok(x) => Ok((text, x)),
        Err(
            e @ crate::exact::syntax::SyntaxError {
                kind: K::TooLong | K::TooDeep | K::TooExpensive(_),
                ..
            },
        ) => Err(super::exact::exact_error(
            &e,
            0,
            crate::exact::syntax::PRECISION_LIMIT_BITS,
        )),
        Err(e) => {
            let shown = if text.chars().count() > 60 {
                format!("{}...", text.chars().take(57).collect::<String>())
            } else {
                text
            };
            Err(bad_at(
                &at,
                format!(
                    "'{shown}' is not an exact number (byte {}: {})",
                    e.position,
                    e.message()
                ),
            ))
        }
    }
}

/// A k-intruder counterexample (`certify --intruders K --json`): every intruder's path, which
/// one is uncovered, and the certified time the configuration stands.
pub(super) struct CertifiedK {
    pub paths: Vec<Vec<QPoint>>,
    pub uncovered: usize,
    pub time_text: String,
    pub time: Real,
    pub time_lost_text: String,
    pub time_lost: Real,
}

/// What `--replay` holds: one intruder's counterexample, or k intruders'.
pub(super) enum Replayed {
    One(Vec<QPoint>, Certified),
    Many(CertifiedK),
}

/// The counterexample of a `vigil certify --json` output, for one intruder or several (it
/// has `counterexample.intruders`).
pub(super) fn read_any_replay(path: &std::path::Path, limits: &Limits) -> Result<Replayed, Error> {
    let flag = format!("--replay {}", path.display());
    let v = read_json(path, &flag, limits)?;
    let list = v
        .get("counterexample")
        .and_then(|c| c.get("intruders"))
        .and_then(|l| l.as_array());
    let Some(list) = list else {
        return read_replay_value(v, &flag, limits).map(|(p, c)| Replayed::One(p, c));
    };
    let ce = v
        .get("counterexample")
        .and_then(|c| c.as_object())
        .ok_or_else(|| bad(format!("{flag}: counterexample: expected an object")))?;
    let mut paths = Vec::with_capacity(list.len());
    for (q, item) in list.iter().enumerate() {
        let at = format!("{flag}: counterexample.intruders[{q}].path");
        let p = item.get("path").ok_or_else(|| bad_at(&at, "missing"))?;
        paths.push(points(p, &at, limits)?);
    }
    if paths.is_empty() || paths.iter().any(Vec::is_empty) {
        return Err(bad(format!(
            "{flag}: counterexample.intruders: every intruder needs a path"
        )));
    }
    let uncovered = ce
        .get("uncovered")
        .and_then(|u| u.as_u64())
        .map(|u| u as usize)
        .filter(|&u| u < paths.len())
        .ok_or_else(|| {
            bad_at(
                &format!("{flag}: counterexample.uncovered"),
                "missing, or not the index of one of the intruders",
            )
        })?;
    let (time_text, time) = certified_time(ce, "time", &flag)?;
    let (time_lost_text, time_lost) = certified_time(ce, "time_lost", &flag)?;
    Ok(Replayed::Many(CertifiedK {
        paths,
        uncovered,
        time_text,
        time,
        time_lost_text,
        time_lost,
    }))
}

/// The counterexample of a `vigil certify --json` output: its path and certified times, all
/// three required.
fn read_replay_value(
    v: serde_json::Value,
    flag: &str,
    limits: &Limits,
) -> Result<(Vec<QPoint>, Certified), Error> {
    let obj = v.as_object().ok_or_else(|| {
        bad(format!(
            "{flag}: expected the JSON object of `vigil certify --json`, got {}",
            short(&v)
        ))
    })?;
    let ce = match obj.get("counterexample") {
        None if obj.get("verdict").and_then(|v| v.as_str()) == Some("tracked") => {
            return Err(bad(format!(
                "{flag}: no counterexample to replay (the verdict is tracked)"
            )))
        }
        None => {
            return Err(bad_at(
                &format!("{flag}: counterexample"),
                "missing (expected the output of `vigil certify --json`)",
            ))
        }
        Some(serde_json::Value::Object(ce)) => ce,
        Some(other) => {
            return Err(bad_at(
                &format!("{flag}: counterexample"),
                format!("expected an object, got {}", short(other)),
            ))
        }
    };
    let at = format!("{flag}: counterexample.path");
    let pts = points(
        ce.get("path").ok_or_else(|| bad_at(&at, "missing"))?,
        &at,
        limits,
    )?;
    let (time_lost, lost) = certified_time(ce, "time_lost", flag)?;
    let (time_at_point, at_point) = certified_time(ce, "time_at_point", flag)?;
    Ok((
        pts,
        Certified {
            time_lost,
            time_at_point,
            lost,
            at_point,
        },
    ))
}

fn centroid(s: &Strategy, tri: &Triangulation, t: usize) -> Option<QPoint> {
    let tv = tri.triangles().get(t)?;
    let three = Rational::from_integer(3.into());
    let sum = |k: usize| -> Rational {
        tv.iter()
            .map(|&v| s.points[v as usize][k].clone())
            .fold(Rational::from_integer(0.into()), |a, b| a + b)
            / &three
    };
    Some([sum(0), sum(1)])
}

/// Join waypoints by geodesics (so the path stays in P; bends at polygon vertices).
fn through(s: &Strategy, tri: &Triangulation, way: &[QPoint]) -> Option<Vec<QPoint>> {
    let mut out: Vec<QPoint> = vec![way.first()?.clone()];
    for w in way.windows(2) {
        let leg = crate::geodesic::path::shortest_path(&s.points, tri, &w[0], &w[1])?;
        out.extend(leg.into_iter().skip(1));
    }
    Some(out)
}

/// Most steps of `random:SEED:STEPS` and round trips of `oscillate:GUARD:K`.
pub(super) const MAX_ADVERSARY_STEPS: usize = 1000;

/// A generated intruder, parsed from `--adversary` (syntax only: the guard of `oscillate`
/// is checked against the deployment when the path is built).
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Adversary {
    /// The geodesic from the start to X,Y.
    Shortest(QPoint),
    /// A seeded walk through `steps` random points of random triangles.
    Random { seed: u64, steps: usize },
    /// `trips` round trips between guard `guard`'s rest and active demand.
    Oscillate { guard: usize, trips: usize },
}

impl Adversary {
    /// `shortest:X,Y` | `random:SEED[:STEPS]` (8 steps by default) | `oscillate:GUARD[:K]`
    /// (3 round trips by default). Every malformed part is an input error naming it; more
    /// than [`MAX_ADVERSARY_STEPS`] steps or round trips is a limit.
    pub(super) fn parse(name: &str, limits: &Limits) -> Result<Adversary, Error> {
        let err = |m: String| bad(format!("--adversary {name}: {m}"));
        let (kind, arg) = match name.split_once(':') {
            Some((k, a)) => (k, Some(a)),
            None => (name, None),
        };
        // A positive count of at most MAX_ADVERSARY_STEPS; `what` names it.
        let count = |text: &str, what: &str| -> Result<usize, Error> {
            let digits = !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit());
            match text.parse::<usize>() {
                Ok(k) if digits && k > 0 && k <= MAX_ADVERSARY_STEPS => Ok(k),
                Ok(k) if digits && k > MAX_ADVERSARY_STEPS => Err(too_many(name, what, text)),
                Err(_) if digits && text.bytes().any(|b| b != b'0') => {
                    Err(too_many(name, what, text))
                }
                _ => Err(err(format!("{what} '{text}' is not a positive integer"))),
            }
        };
        let extra = |parts: &[&str], form: &str| -> Result<(), Error> {
            match parts {
                [] => Ok(()),
                rest => Err(err(format!(
                    "unexpected ':{}' (expected {form})",
                    rest.join(":")
                ))),
            }
        };
        match (kind, arg) {
            ("shortest", None) => Err(err("expected shortest:X,Y".into())),
            ("shortest", Some(xy)) => {
                let (x, y) = xy.split_once(',').ok_or_else(|| {
                    err(format!(
                        "'{xy}' is not X,Y (two exact numbers separated by a comma)"
                    ))
                })?;
                let coord = |axis: &str, t: &str| -> Result<Rational, Error> {
                    crate::io::number::parse_num(t, limits)
                        .map(|n| n.to_rational())
                        .map_err(|e| match e {
                            crate::io::number::NumberError::Limit(l) => Error::Limit(l),
                            crate::io::number::NumberError::Bad(_) if t.trim().is_empty() => {
                                err(format!("{axis} is empty"))
                            }
                            crate::io::number::NumberError::Bad(m) => err(format!("{axis} {m}")),
                        })
                };
                Ok(Adversary::Shortest([coord("X", x)?, coord("Y", y)?]))
            }
            ("random", None) => Err(err("expected random:SEED[:STEPS]".into())),
            ("random", Some(a)) => {
                let parts: Vec<&str> = a.split(':').collect();
                let seed_text = parts[0];
                let seed: u64 = seed_text
                    .parse()
                    .ok()
                    .filter(|_| seed_text.bytes().all(|b| b.is_ascii_digit()))
                    .ok_or_else(|| {
                        err(format!(
                            "seed '{seed_text}' is not a non-negative integer (below 2^64)"
                        ))
                    })?;
                let steps = match parts.get(1) {
                    None => 8,
                    Some(t) => count(t, "step count")?,
                };
                // Invariant: no parts after the second means no extra parts.
                extra(parts.get(2..).unwrap_or_default(), "random:SEED[:STEPS]")?;
                Ok(Adversary::Random { seed, steps })
            }
            ("oscillate", None) => Err(err("expected oscillate:GUARD[:K]".into())),
            ("oscillate", Some(a)) => {
                let parts: Vec<&str> = a.split(':').collect();
                let g_text = parts[0];
                let guard: usize = g_text
                    .parse()
                    .ok()
                    .filter(|_| g_text.bytes().all(|b| b.is_ascii_digit()))
                    .ok_or_else(|| {
                        err(format!(
                            "guard '{g_text}' is not a guard index (a non-negative integer)"
                        ))
                    })?;
                let trips = match parts.get(1) {
                    None => 3,
                    Some(t) => count(t, "round-trip count")?,
                };
                // Invariant: no parts after the second means no extra parts.
                extra(parts.get(2..).unwrap_or_default(), "oscillate:GUARD[:K]")?;
                Ok(Adversary::Oscillate { guard, trips })
            }
            _ => Err(err(
                "expected shortest:X,Y, random:SEED[:STEPS] or oscillate:GUARD[:K]".into(),
            )),
        }
    }
}

fn too_many(name: &str, what: &str, text: &str) -> Error {
    Error::Limit(crate::error::LimitExceeded {
        what: format!("the {what} of --adversary {name}"),
        value: text.to_string(),
        limit: MAX_ADVERSARY_STEPS.to_string(),
        flag: "a fixed limit",
    })
}

/// The adversary's path from `start` (`name` is its `--adversary` text, for messages):
/// `shortest` (geodesic from the start to X,Y), `random` (a seeded walk through random points
/// of random triangles, joined by geodesics), `oscillate` (K round trips between a triangle
/// of guard G's rest demand — or its rest fan — and a triangle of its active demand).
pub(super) fn adversary(
    adv: &Adversary,
    name: &str,
    s: &Strategy,
    tri: &Triangulation,
    start: &QPoint,
) -> Result<Vec<QPoint>, Error> {
    let no_path = || bad(format!("--adversary {name}: no path inside the polygon"));
    match adv {
        Adversary::Shortest(to) => {
            through(s, tri, &[start.clone(), to.clone()]).ok_or_else(no_path)
        }
        &Adversary::Random { seed, steps } => {
            let mut rng = crate::testing::gen::Rng(seed);
            let nt = tri.triangles().len();
            let mut way = vec![start.clone()];
            for _ in 0..steps {
                let t = rng.below(nt.max(1));
                // A rational point strictly inside t: positive barycentric weights.
                let w: Vec<Rational> = (0..3)
                    .map(|_| Rational::from_integer(((rng.below(97) + 1) as i64).into()))
                    .collect();
                let total: Rational = w
                    .iter()
                    .cloned()
                    .fold(Rational::from_integer(0.into()), |a, b| a + b);
                let tv = tri.triangles()[t];
                let coord = |k: usize| -> Rational {
                    (0..3)
                        .map(|i| &w[i] * &s.points[tv[i] as usize][k])
                        .fold(Rational::from_integer(0.into()), |a, b| a + b)
                        / &total
                };
                way.push([coord(0), coord(1)]);
            }
            through(s, tri, &way).ok_or_else(no_path)
        }
        &Adversary::Oscillate { guard: g, trips } => {
            let law = s.guards.get(g).ok_or_else(|| {
                bad(format!(
                    "--adversary {name}: no guard {g} (the deployment has {} guard{}, numbered from 0)",
                    s.guards.len(),
                    if s.guards.len() == 1 { "" } else { "s" }
                ))
            })?;
            let active = law.demand.first().copied().ok_or_else(|| {
                bad(format!(
                    "--adversary {name}: guard {g} is static: nothing to oscillate between"
                ))
            })?;
            let rest = law
                .rest_check
                .checked()
                .and_then(|r| r.rest_demand.first().copied())
                .or_else(|| tri.fan(law.rest).first().map(|&t| t as usize))
                .ok_or_else(no_path)?;
            let (a, b) = (
                centroid(s, tri, rest).ok_or_else(no_path)?,
                centroid(s, tri, active).ok_or_else(no_path)?,
            );
            let mut way = vec![start.clone()];
            for _ in 0..trips {
                way.push(a.clone());
                way.push(b.clone());
            }
            through(s, tri, &way).ok_or_else(no_path)
        }
    }
}

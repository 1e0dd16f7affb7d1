//! `vigil simulate`: the intruder along a polyline (given, an adversary, or a certify
//! counterexample replayed), the guards by the law, coverage events at exact times.

use crate::error::{Error, ParseError};
use crate::exact::rational::format_rational;
use crate::exact::{Rational, Real, SqrtSum};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::limits::Limits;
use crate::sim::{EventKind, SimError, Simulation};
use crate::strategy::Strategy;
use serde_json::json;

fn bad(m: impl Into<String>) -> Error {
    Error::Parse(ParseError::new(m.into()))
}

fn number(v: &serde_json::Value, limits: &Limits) -> Result<Rational, Error> {
    let text = match v {
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Number(n) => n.to_string(),
        other => return Err(bad(format!("a coordinate must be a number, got {other}"))),
    };
    crate::io::number::parse_num(&text, limits)
        .map(|n| n.to_rational())
        .map_err(|e| match e {
            crate::io::number::NumberError::Limit(l) => Error::Limit(l),
            crate::io::number::NumberError::Bad(m) => bad(format!("coordinate {text}: {m}")),
        })
}

fn points(v: &serde_json::Value, limits: &Limits) -> Result<Vec<QPoint>, Error> {
    let list = v
        .as_array()
        .ok_or_else(|| bad("a path is a list of [x, y] points"))?;
    list.iter()
        .map(|p| match p.as_array().map(Vec::as_slice) {
            Some([x, y]) => Ok([number(x, limits)?, number(y, limits)?]),
            _ => Err(bad(format!("a path point must be [x, y], got {p}"))),
        })
        .collect()
}

/// A path file: `{"path": [[x, y], ...]}` or a bare list of points.
pub(super) fn read_path(path: &std::path::Path, limits: &Limits) -> Result<Vec<QPoint>, Error> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error::Io(format!("{}: {e}", path.display())))?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| bad(format!("{}: not JSON: {e}", path.display())))?;
    points(v.get("path").unwrap_or(&v), limits)
}

/// What a replay checks: the certified first loss and arrival at p* (exact texts; empty when
/// absent).
pub(super) struct Certified {
    pub time_lost: String,
    pub time_at_point: String,
}

/// The counterexample of a `vigil certify --json` output: its path and certified times.
pub(super) fn read_replay(
    path: &std::path::Path,
    limits: &Limits,
) -> Result<(Vec<QPoint>, Certified), Error> {
    let text =
        std::fs::read_to_string(path).map_err(|e| Error::Io(format!("{}: {e}", path.display())))?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| bad(format!("{}: not JSON: {e}", path.display())))?;
    let ce = v
        .get("counterexample")
        .filter(|c| !c.is_null())
        .ok_or_else(|| bad(format!("{}: no counterexample to replay", path.display())))?;
    let pts = points(
        ce.get("path")
            .ok_or_else(|| bad("the counterexample has no path"))?,
        limits,
    )?;
    let text = |key: &str| -> String {
        ce.get(key)
            .and_then(|t| t.get("exact"))
            .and_then(|t| t.as_str())
            .unwrap_or("")
            .to_string()
    };
    Ok((
        pts,
        Certified {
            time_lost: text("time_lost"),
            time_at_point: text("time_at_point"),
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

/// The adversaries: `shortest:X,Y` (geodesic from the start to X,Y), `random:SEED[:STEPS]`
/// (a seeded walk through random points of random triangles, joined by geodesics),
/// `oscillate:G[:K]` (K round trips between a triangle of guard G's rest demand — or its rest
/// fan — and a triangle of its active demand).
pub(super) fn adversary(
    name: &str,
    s: &Strategy,
    tri: &Triangulation,
    start: &QPoint,
    limits: &Limits,
) -> Result<Vec<QPoint>, Error> {
    let (kind, arg) = name.split_once(':').unwrap_or((name, ""));
    let args: Vec<&str> = arg.split(':').filter(|a| !a.is_empty()).collect();
    let no_path = || bad(format!("--adversary {name}: no path inside the polygon"));
    match kind {
        "shortest" => {
            let (x, y) = arg
                .split_once(',')
                .ok_or_else(|| bad("--adversary shortest:X,Y"))?;
            let to = [
                number(&json!(x.trim()), limits)?,
                number(&json!(y.trim()), limits)?,
            ];
            through(s, tri, &[start.clone(), to]).ok_or_else(no_path)
        }
        "random" => {
            let seed: u64 = args
                .first()
                .and_then(|a| a.parse().ok())
                .ok_or_else(|| bad("--adversary random:SEED[:STEPS]"))?;
            let steps: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(8);
            let mut rng = crate::gen::Rng(seed);
            let nt = tri.triangles().len();
            let mut way = vec![start.clone()];
            for _ in 0..steps.min(1000) {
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
        "oscillate" => {
            let g: usize = args
                .first()
                .and_then(|a| a.parse().ok())
                .ok_or_else(|| bad("--adversary oscillate:GUARD[:K]"))?;
            let k: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(3);
            let law = s
                .guards
                .get(g)
                .ok_or_else(|| bad(format!("--adversary oscillate:{g}: no guard {g}")))?;
            let active =
                law.demand.first().copied().ok_or_else(|| {
                    bad(format!("guard {g} is static: nothing to oscillate between"))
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
            for _ in 0..k.min(1000) {
                way.push(a.clone());
                way.push(b.clone());
            }
            through(s, tri, &way).ok_or_else(no_path)
        }
        _ => Err(bad(format!(
            "--adversary {name}: expected shortest:X,Y, random:SEED[:STEPS] or oscillate:GUARD[:K]"
        ))),
    }
}

pub(super) fn sim_error(e: SimError) -> Error {
    match e {
        SimError::Partition(p) => super::verdict_error(crate::verdict::VerdictError::Partition(p)),
        other => bad(other.to_string()),
    }
}

fn real_json(x: &Real, digits: usize) -> serde_json::Value {
    match x.to_sqrt_sum() {
        Some(s) => match s.as_rational() {
            Some(q) => json!(format_rational(&q)),
            None => json!({"exact": s.to_string(), "decimal": s.to_decimal(digits)}),
        },
        None => json!({"exact": x.to_string(), "decimal": x.to_decimal(digits)}),
    }
}

/// An exact time as `{"exact", "decimal"}` whatever its rung (the shape of certify's
/// `time_lost` and `time_at_point`): the `SqrtSum` text when it is one, else the `Real`'s.
pub(super) fn exact_json(x: &Real, digits: usize) -> serde_json::Value {
    match x.to_sqrt_sum() {
        Some(s) => json!({"exact": s.to_string(), "decimal": s.to_decimal(digits)}),
        None => json!({"exact": x.to_string(), "decimal": x.to_decimal(digits)}),
    }
}

fn k1_json(x: &SqrtSum, digits: usize) -> serde_json::Value {
    real_json(&Real::from_sqrt_sum(x), digits)
}

/// The replay's verdict: the intruder is first uncovered exactly at the certified first loss,
/// and ends at p* uncovered exactly at the certified arrival time.
pub(super) struct Replay {
    pub certified: Certified,
    /// The simulation's own first loss (`Simulation::first_loss`) equals the certified
    /// `time_lost` (exact comparison of values).
    pub first_loss_matches: bool,
    /// The simulated duration equals the certified `time_at_point` and the last stretch is
    /// uncovered.
    pub reaches_point: bool,
    pub reproduced: bool,
    pub first_loss: Option<Real>,
}

pub(super) fn replay_check(sim: &Simulation, certified: Certified) -> Replay {
    let ends_uncovered = sim
        .legs
        .iter()
        .rev()
        .find_map(|l| l.last())
        .is_some_and(|st| !st.covered);
    let same_time = crate::exact::syntax::parse_real(&certified.time_at_point)
        .ok()
        .and_then(|v| v.to_sqrt_sum())
        .is_some_and(|t| t == sim.duration);
    let first_loss = sim.first_loss();
    let first_loss_matches = match (
        crate::exact::syntax::parse_real(&certified.time_lost),
        &first_loss,
    ) {
        (Ok(c), Some(f)) => (&c - f).sign() == crate::exact::Sign::Zero,
        _ => false,
    };
    let reaches_point = ends_uncovered && same_time;
    Replay {
        certified,
        first_loss_matches,
        reaches_point,
        reproduced: reaches_point && first_loss_matches,
        first_loss,
    }
}

/// (uncovered samples some guard sees, covered samples no guard sees).
fn sight_summary(sim: &Simulation) -> (usize, usize) {
    let seen = |x: &crate::sim::Sight| x.visible.contains(&Some(true));
    (
        sim.sight.iter().filter(|x| !x.covered && seen(x)).count(),
        sim.sight.iter().filter(|x| x.covered && !seen(x)).count(),
    )
}

pub(super) fn report(
    s: &Strategy,
    sim: &Simulation,
    replay: Option<&Replay>,
    digits: usize,
    as_json: bool,
) -> String {
    if as_json {
        let out = json!({
            "ratio": format_rational(&s.ratio),
            "metric": s.metric,
            "type2": s.type2.as_str(),
            "path": sim.path.iter().map(|p| json!([format_rational(&p[0]), format_rational(&p[1])])).collect::<Vec<_>>(),
            "duration": k1_json(&sim.duration, digits),
            "covered_at_start": sim.covered_at_start,
            "events": sim.events.iter().map(|e| json!({
                "kind": e.kind,
                "time": real_json(&e.time, digits),
                "leg": e.leg,
                "u": real_json(&e.u, digits),
            })).collect::<Vec<_>>(),
            "modes": sim.modes.iter().map(|m| json!({
                "from": real_json(&m.from, digits),
                "mode": m.mode,
                "covered": m.covered,
            })).collect::<Vec<_>>(),
            "max_speed": sim.max_speed.iter().map(|v| v.as_ref().map(|v| k1_json(v, digits))).collect::<Vec<_>>(),
            "speed_ok": sim.speed_ok,
            "line_of_sight": (!sim.sight.is_empty()).then(|| json!({
                "samples": sim.sight.iter().map(|x| json!({
                    "leg": x.leg,
                    "time": real_json(&x.time, digits),
                    "covered": x.covered,
                    "visible": x.visible,
                })).collect::<Vec<_>>(),
                "uncovered_but_seen": sight_summary(sim).0,
                "covered_but_unseen": sight_summary(sim).1,
            })),
            "replay": replay.map(|r| json!({
                "time_lost_certified": r.certified.time_lost,
                "time_at_point_certified": r.certified.time_at_point,
                "first_loss": r.first_loss.as_ref().map(|t| exact_json(t, digits)),
                "first_loss_matches": r.first_loss_matches,
                "reaches_point": r.reaches_point,
                "reproduced": r.reproduced,
            })),
        });
        return format!("{out}\n");
    }
    let mut out = format!(
        "r = {}: {} legs, duration {} (= {}), {} at the start, {} mode changes\n",
        format_rational(&s.ratio),
        sim.legs.len(),
        sim.duration.to_decimal(digits),
        sim.duration,
        if sim.covered_at_start {
            "covered"
        } else {
            "uncovered"
        },
        sim.modes.len().saturating_sub(1)
    );
    for e in &sim.events {
        out += &format!(
            "  coverage {} at t = {} (leg {})\n",
            match e.kind {
                EventKind::Lost => "lost",
                EventKind::Regained => "regained",
            },
            e.time.to_decimal(digits),
            e.leg
        );
    }
    if sim.events.is_empty() {
        out += "  no coverage event\n";
    }
    for (i, v) in sim.max_speed.iter().enumerate() {
        out += &format!(
            "  guard {i}: largest average speed {}\n",
            v.as_ref()
                .map_or("0 (never moves)".into(), |v| v.to_decimal(6))
        );
    }
    if !sim.sight.is_empty() {
        let (seen, unseen) = sight_summary(sim);
        out += &format!(
            "line of sight at {} stretch samples: {seen} uncovered but seen by a guard, {unseen} covered but seen by none\n",
            sim.sight.len()
        );
    }
    if let Some(r) = replay {
        let yes = |b: bool| if b { "" } else { "NOT " };
        out += &format!(
            "replay: {}reproduced: first loss at t = {} ({}as certified: {}), reaches p* at t = {} ({}as certified: {})\n",
            yes(r.reproduced),
            r.first_loss.as_ref().map_or("never".into(), |t| format!(
                "{} (= {})",
                t.to_decimal(digits),
                exact_json(t, digits)["exact"].as_str().unwrap_or_default()
            )),
            yes(r.first_loss_matches),
            r.certified.time_lost,
            sim.duration.to_decimal(digits),
            yes(r.reaches_point),
            r.certified.time_at_point,
        );
    }
    out
}

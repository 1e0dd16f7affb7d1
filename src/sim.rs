//! Exact simulation (SPEC §9, issue 7): the intruder follows a polyline at speed v_e = r
//! (v_g = 1), the guards follow the law, and coverage events are the exact parameters where
//! the path's segments cross the deciding curves (`partition::walk::along`), never time
//! samples. Time at parameter u of leg j is T_j + u·|leg_j|/r, kept exact (`Real`).
//!
//! Guard speeds: while moving, guard i runs at |dδ_i/ds|·v_e·l_i/d_M = |dδ_i/ds| ≤ 1 = v_g,
//! because δ_i is 1-Lipschitz along segments inside P (`proofs/law.md`). The simulation checks
//! that bound exactly between consecutive evaluation points (path vertices and one rational
//! point per stretch): |a(p') − a(p)|·l_i·r ≤ |p' − p|, i.e. the average speed over every such
//! sub-segment, and reports the largest of these averages (a lower bound on the supremum).

use crate::exact::{Rational, Real, Sign, SqrtSum, Value};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::partition::walk::{along, Stretch};
use crate::partition::{Curves, PartitionError};
use crate::strategy::{State, Strategy};

/// Where coverage changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    Lost,
    Regained,
}

/// A coverage event at an exact time.
#[derive(Clone, Debug)]
pub struct Event {
    pub kind: EventKind,
    pub time: Real,
    /// The leg (path segment) and the parameter on it.
    pub leg: usize,
    pub u: Real,
}

/// A mode entered at an exact time.
#[derive(Clone, Debug)]
pub struct ModeSpan {
    pub from: Real,
    pub mode: Vec<State>,
    pub covered: bool,
}

#[derive(Clone, Debug)]
pub struct Simulation {
    pub path: Vec<QPoint>,
    /// |path| / r.
    pub duration: SqrtSum,
    /// Coverage at the start (the law at the start point).
    pub covered_at_start: bool,
    pub modes: Vec<ModeSpan>,
    pub events: Vec<Event>,
    /// Per guard: the largest average speed over consecutive evaluation points (`None` for a
    /// guard that never moves), exact, and whether every such average is <= v_g = 1.
    pub max_speed: Vec<Option<SqrtSum>>,
    pub speed_ok: bool,
    /// Per leg: the stretches (for drawing and for line-of-sight checks).
    pub legs: Vec<Vec<Stretch>>,
}

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("path point {0} ({1}) lies outside the polygon")]
    PointOutside(usize, String),
    #[error("path segment {leg} (from point {leg} to point {next}) leaves the polygon")]
    SegmentLeaves { leg: usize, next: usize },
    #[error("the path needs at least one point")]
    Empty,
    #[error(transparent)]
    Partition(#[from] PartitionError),
}

fn pt(p: &QPoint) -> String {
    format!(
        "{}, {}",
        crate::exact::rational::format_rational(&p[0]),
        crate::exact::rational::format_rational(&p[1])
    )
}

fn length(d: &QPoint) -> SqrtSum {
    SqrtSum::sqrt(&(&d[0] * &d[0] + &d[1] * &d[1])).unwrap_or_else(|_| SqrtSum::zero())
}

/// Does the segment a → b lie in P? The clipped parameter intervals of the triangles (closed)
/// must cover [0, 1] without a gap: P is the union of its triangles.
fn inside(s: &Strategy, tri: &Triangulation, a: &QPoint, b: &QPoint) -> bool {
    let d: QPoint = [&b[0] - &a[0], &b[1] - &a[1]];
    let zero = Rational::from_integer(0.into());
    let one = Rational::from_integer(1.into());
    let mut spans: Vec<(Rational, Rational)> = Vec::new();
    for tv in tri.triangles() {
        let v = tv.map(|i| s.points[i as usize].clone());
        let (mut lo, mut hi) = (zero.clone(), one.clone());
        let mut ok = true;
        for k in 0..3 {
            let (p, q) = (&v[k], &v[(k + 1) % 3]);
            let f0 = (&q[0] - &p[0]) * (&a[1] - &p[1]) - (&q[1] - &p[1]) * (&a[0] - &p[0]);
            let g = (&q[0] - &p[0]) * &d[1] - (&q[1] - &p[1]) * &d[0];
            if g == zero {
                ok &= f0 >= zero;
            } else if g > zero {
                lo = lo.max(-&f0 / &g);
            } else {
                hi = hi.min(-&f0 / &g);
            }
        }
        if ok && lo <= hi {
            spans.push((lo, hi));
        }
    }
    spans.sort();
    let mut reach = zero;
    for (lo, hi) in spans {
        if lo > reach {
            return false;
        }
        reach = reach.max(hi);
    }
    reach >= one
}

/// Simulate the law along `path` at the law's ratio.
pub fn simulate(
    s: &Strategy,
    tri: &Triangulation,
    path: &[QPoint],
) -> Result<Simulation, SimError> {
    let first = path.first().ok_or(SimError::Empty)?;
    let placements = |p: &QPoint| -> Option<Vec<crate::strategy::Placement>> {
        (0..s.guards.len()).map(|i| s.placement(i, p)).collect()
    };
    for (k, p) in path.iter().enumerate() {
        if placements(p).is_none() {
            return Err(SimError::PointOutside(k, pt(p)));
        }
    }
    for (k, w) in path.windows(2).enumerate() {
        if !inside(s, tri, &w[0], &w[1]) {
            return Err(SimError::SegmentLeaves {
                leg: k,
                next: k + 1,
            });
        }
    }
    let curves = Curves::of(s, tri);
    let start = placements(first).ok_or_else(|| SimError::PointOutside(0, pt(first)))?;
    let covered_at_start = !s.uncovered(tri, &s.covered(tri, &start), first);
    let r = Real::from_rational(s.ratio.clone());
    let mut t0 = SqrtSum::zero(); // time at the start of the leg
    let mut modes: Vec<ModeSpan> = vec![ModeSpan {
        from: Real::zero(),
        mode: start.iter().map(|p| p.state).collect(),
        covered: covered_at_start,
    }];
    let mut events = Vec::new();
    let mut legs = Vec::new();
    // Evaluation points in order: path vertices and stretch samples, with their a values.
    let mut evals: Vec<(QPoint, Vec<Value>)> =
        vec![(first.clone(), start.iter().map(|p| p.a.clone()).collect())];
    for (j, w) in path.windows(2).enumerate() {
        let d: QPoint = [&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]];
        let len = length(&d);
        let per_u = Real::from_sqrt_sum(&len)
            .div(&r)
            .map_err(|_| PartitionError::Incomplete)?;
        let stretches = along(s, tri, &curves, &w[0], &w[1])?;
        for st in &stretches {
            let time = Real::from_sqrt_sum(&t0) + &st.lo * &per_u;
            let last = modes.last().map(|m| (m.mode.clone(), m.covered));
            if last.as_ref().map(|l| &l.0) != Some(&st.mode)
                || last.as_ref().map(|l| l.1) != Some(st.covered)
            {
                if let Some((_, was)) = &last {
                    if *was != st.covered {
                        events.push(Event {
                            kind: if st.covered {
                                EventKind::Regained
                            } else {
                                EventKind::Lost
                            },
                            time: time.clone(),
                            leg: j,
                            u: st.lo.clone(),
                        });
                    }
                }
                modes.push(ModeSpan {
                    from: time,
                    mode: st.mode.clone(),
                    covered: st.covered,
                });
            }
            if let Some(pl) = placements(&st.point) {
                evals.push((st.point.clone(), pl.iter().map(|p| p.a.clone()).collect()));
            }
        }
        if let Some(pl) = placements(&w[1]) {
            evals.push((w[1].clone(), pl.iter().map(|p| p.a.clone()).collect()));
        }
        legs.push(stretches);
        t0 += len
            .div_rational(&s.ratio)
            .unwrap_or_else(|_| SqrtSum::zero());
    }
    let (max_speed, speed_ok) = speeds(s, &evals);
    Ok(Simulation {
        path: path.to_vec(),
        duration: t0,
        covered_at_start,
        modes,
        events,
        max_speed,
        speed_ok,
        legs,
    })
}

/// Average speed of each guard between consecutive evaluation points, |Δa|·l·r / |Δp|, exact
/// when both a values are in K1; `speed_ok` is the exact check that none exceeds 1.
fn speeds(s: &Strategy, evals: &[(QPoint, Vec<Value>)]) -> (Vec<Option<SqrtSum>>, bool) {
    let mut best: Vec<Option<SqrtSum>> = vec![None; s.guards.len()];
    let mut ok = true;
    for w in evals.windows(2) {
        let (p, q) = (&w[0].0, &w[1].0);
        let d2 = {
            let d = [&q[0] - &p[0], &q[1] - &p[1]];
            &d[0] * &d[0] + &d[1] * &d[1]
        };
        if d2 == Rational::from_integer(0.into()) {
            continue;
        }
        for (i, g) in s.guards.iter().enumerate() {
            let (Some(a0), Some(a1)) = (w[0].1.get(i), w[1].1.get(i)) else {
                continue;
            };
            match (a0.as_k1(), a1.as_k1()) {
                (Some(x), Some(y)) => {
                    let da = (x - y).abs();
                    if da.is_zero() {
                        continue;
                    }
                    // v = |Δa|·√(L)·r·√(D)/D with L = l², D = |Δp|².
                    let v = (&da * &SqrtSum::sqrt(&g.length2).unwrap_or_else(|_| SqrtSum::zero()))
                        .mul_rational(&s.ratio);
                    let v = (&v * &SqrtSum::sqrt(&d2).unwrap_or_else(|_| SqrtSum::zero()))
                        .div_rational(&d2)
                        .unwrap_or_else(|_| SqrtSum::zero());
                    ok &= v.cmp_rational(&Rational::from_integer(1.into()))
                        != std::cmp::Ordering::Greater;
                    if best[i].as_ref().is_none_or(|b| v > *b) {
                        best[i] = Some(v);
                    }
                }
                _ => {
                    // `Real` a (atom fields): (Δa)²·L·r² − D <= 0, decided on `Real`.
                    let da = a0.to_real() - a1.to_real();
                    let lhs = &(&da * &da) * &Real::from_rational(&g.length2 * &s.ratio * &s.ratio);
                    ok &= (lhs - Real::from_rational(d2.clone())).sign() != Sign::Positive;
                }
            }
        }
    }
    (best, ok)
}

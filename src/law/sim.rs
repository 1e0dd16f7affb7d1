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

use crate::exact::{NonNegative, Positive, Rational, Real, Sign, SqrtSum, Value};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::law::strategy::{State, Strategy};
use crate::verify::partition::walk::{along, Stretch};
use crate::verify::partition::{Curves, PartitionError};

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
    /// With `line_of_sight`: at each stretch's rational sample, which guards see the
    /// intruder (the segment between them lies in P), beside triangle coverage.
    pub sight: Vec<Sight>,
}

/// Line of sight at one stretch sample.
#[derive(Clone, Debug)]
pub struct Sight {
    pub leg: usize,
    /// The sample's time.
    pub time: Real,
    pub covered: bool,
    /// Per guard: visible, or `None` when its position is not in K1 (an atom field's `Real`).
    pub visible: Vec<Option<bool>>,
}

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("path point {0} ({1}) lies outside the polygon")]
    PointOutside(usize, String),
    #[error("path segment {leg} (from point {leg} to point {next}) leaves the polygon")]
    SegmentLeaves { leg: usize, next: usize },
    #[error("the path needs at least one point")]
    Empty,
    /// The law gave no placement at a point of the path already checked inside P (a bug:
    /// formerly the point was skipped, so the speed check silently lost an evaluation).
    #[error("the law gave no placement at ({point}) on path segment {leg}, a point inside the polygon (a bug)")]
    NoPlacement { leg: usize, point: String },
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
    NonNegative::square_sum(&d[0], &d[1]).sqrt()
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
    simulate_with(s, tri, path, false)
}

/// [`simulate`], with line of sight at every stretch sample when `line_of_sight`.
pub fn simulate_with(
    s: &Strategy,
    tri: &Triangulation,
    path: &[QPoint],
    line_of_sight: bool,
) -> Result<Simulation, SimError> {
    simulate_in(s, tri, &Curves::of(s, tri), path, line_of_sight)
}

/// [`simulate_with`] on curves already built (`Curves::of(s, tri)`: a verdict's, or shared
/// by several intruders' runs), which are most of a simulation's cost.
pub fn simulate_in(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    path: &[QPoint],
    line_of_sight: bool,
) -> Result<Simulation, SimError> {
    let first = path.first().ok_or(SimError::Empty)?;
    let placements = |p: &QPoint| -> Option<Vec<crate::law::strategy::Placement>> {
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
    let start = placements(first).ok_or_else(|| SimError::PointOutside(0, pt(first)))?;
    let covered_at_start = !s.uncovered(tri, &s.covered(tri, &start), first);
    let mut t0 = SqrtSum::zero(); // time at the start of the leg
    let mut modes: Vec<ModeSpan> = vec![ModeSpan {
        from: Real::zero(),
        mode: start.iter().map(|p| p.state).collect(),
        covered: covered_at_start,
    }];
    let mut events = Vec::new();
    let mut legs = Vec::new();
    let mut sight = Vec::new();
    // Evaluation points in order: path vertices and stretch samples, with their a values.
    let mut evals: Vec<(QPoint, Vec<Value>)> =
        vec![(first.clone(), start.iter().map(|p| p.a.clone()).collect())];
    for (j, w) in path.windows(2).enumerate() {
        let d: QPoint = [&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]];
        let len = length(&d);
        let per_u = per_u(&len, s.positive_ratio());
        let stretches = along(s, tri, curves, &w[0], &w[1])?;
        for st in &stretches {
            let time = leg_time(&t0, &st.lo, &per_u);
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
            let pl = placements(&st.point).ok_or_else(|| SimError::NoPlacement {
                leg: j,
                point: pt(&st.point),
            })?;
            if line_of_sight {
                sight.push(Sight {
                    leg: j,
                    time: Real::from_sqrt_sum(&t0) + &Real::from_rational(st.u.clone()) * &per_u,
                    covered: st.covered,
                    visible: pl
                        .iter()
                        .map(|x| match (x.position[0].as_k1(), x.position[1].as_k1()) {
                            (Some(gx), Some(gy)) => {
                                Some(visible(s.points(), &[gx.clone(), gy.clone()], &st.point))
                            }
                            _ => None,
                        })
                        .collect(),
                });
            }
            evals.push((st.point.clone(), pl.iter().map(|p| p.a.clone()).collect()));
        }
        let pl = placements(&w[1]).ok_or_else(|| SimError::NoPlacement {
            leg: j,
            point: pt(&w[1]),
        })?;
        evals.push((w[1].clone(), pl.iter().map(|p| p.a.clone()).collect()));
        legs.push(stretches);
        t0 += len.div_positive(s.positive_ratio());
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
        sight,
    })
}

/// The time at parameter u of a leg that starts at time t0 and takes `per_u` = |leg|/r: the
/// one formula of the simulation and of the verdict's first loss (so both print the same
/// exact text), on the lowest rung that holds it (a `SqrtSum` when the value is one).
pub fn leg_time(t0: &SqrtSum, u: &Real, per_u: &Real) -> Real {
    let t = Real::from_sqrt_sum(t0) + u * per_u;
    match t.to_sqrt_sum() {
        Some(k) => Real::from_sqrt_sum(&k),
        None => t,
    }
}

/// |leg| / r as a `Real` (the factor of [`leg_time`]); r > 0 by its type.
pub fn per_u(len: &SqrtSum, ratio: &Positive) -> Real {
    Real::from_sqrt_sum(len).div_positive(ratio)
}

impl Simulation {
    /// The first loss: the infimum of the times at which the intruder is uncovered (0 when
    /// it is uncovered at the start or right after it; else the first `Lost` event), `None`
    /// when it is covered all along. The uncovered set is relatively open
    /// (`proofs/open-set.md`), so an uncovered start is followed by an uncovered stretch,
    /// and a cut between covered stretches is covered (`proofs/first-loss.md`).
    pub fn first_loss(&self) -> Option<Real> {
        if !self.covered_at_start {
            return Some(Real::zero());
        }
        self.events
            .iter()
            .find(|e| e.kind == EventKind::Lost)
            .map(|e| e.time.clone())
    }
}

/// Average speed of each guard between consecutive evaluation points, |Δa|·l·r / |Δp|, exact
/// when both a values are in K1; `speed_ok` is the exact check that none exceeds 1.
fn speeds(s: &Strategy, evals: &[(QPoint, Vec<Value>)]) -> (Vec<Option<SqrtSum>>, bool) {
    let mut best: Vec<Option<SqrtSum>> = vec![None; s.guards.len()];
    let mut ok = true;
    for w in evals.windows(2) {
        let (p, q) = (&w[0].0, &w[1].0);
        let d2 = NonNegative::distance2(p, q);
        // Two evaluation points at one place: no distance to average a speed over.
        let Some(d2_pos) = d2.positive() else {
            continue;
        };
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
                    let v = (&da * &g.length2.sqrt()).mul_rational(&s.ratio);
                    let v = (&v * &d2.sqrt()).div_positive(&d2_pos);
                    ok &= v.cmp_rational(&Rational::from_integer(1.into()))
                        != std::cmp::Ordering::Greater;
                    if best[i].as_ref().is_none_or(|b| v > *b) {
                        best[i] = Some(v);
                    }
                }
                _ => {
                    // `Real` a (atom fields): (Δa)²·L·r² − D <= 0, decided on `Real`.
                    let da = a0.to_real() - a1.to_real();
                    let lhs =
                        &(&da * &da) * &Real::from_rational(g.length2.get() * &s.ratio * &s.ratio);
                    ok &= (lhs - Real::from_rational(d2.get().clone())).sign() != Sign::Positive;
                }
            }
        }
    }
    (best, ok)
}

/// A point with `SqrtSum` coordinates (a guard's position off its endpoints' rationals).
type K1Point = [SqrtSum; 2];

fn k1(q: &Rational) -> SqrtSum {
    SqrtSum::from_rational(q.clone())
}

/// cross(b − a, c − a) for K1 points (exact).
fn orient_k1(a: &K1Point, b: &K1Point, c: &K1Point) -> Sign {
    let (bx, by) = (&b[0] - &a[0], &b[1] - &a[1]);
    let (cx, cy) = (&c[0] - &a[0], &c[1] - &a[1]);
    (&(&bx * &cy) - &(&by * &cx)).sign()
}

fn cross_k1(a: &K1Point, b: &K1Point) -> Sign {
    (&(&a[0] * &b[1]) - &(&a[1] * &b[0])).sign()
}

fn dot_k1(a: &K1Point, b: &K1Point) -> Sign {
    (&(&a[0] * &b[0]) + &(&a[1] * &b[1])).sign()
}

fn sub_k1(a: &K1Point, b: &K1Point) -> K1Point {
    [&a[0] - &b[0], &a[1] - &b[1]]
}

/// Is the direction d inside the closed interior angle of the counter-clockwise polygon at
/// vertex k (between the edge to next(k) and the edge to prev(k), turning counter-clockwise)?
fn in_cone(pts: &[K1Point], k: usize, d: &K1Point) -> bool {
    let n = pts.len();
    let v = &pts[k];
    let a = sub_k1(&pts[(k + 1) % n], v);
    let b = sub_k1(&pts[(k + n - 1) % n], v);
    let (ad, db) = (cross_k1(&a, d), cross_k1(d, &b));
    match cross_k1(&a, &b) {
        Sign::Positive => ad != Sign::Negative && db != Sign::Negative,
        Sign::Negative => ad != Sign::Negative || db != Sign::Negative,
        Sign::Zero => ad != Sign::Negative,
    }
}

/// Line of sight (SPEC §9): does the segment from g to p lie in the closed polygon `poly`
/// (counter-clockwise vertices), for g and p in it? No edge crosses the segment properly;
/// at every vertex on the open segment both of its directions enter the interior angle; at
/// an endpoint that is a vertex, the direction to the other end does. Between such touches
/// the segment meets no boundary, so it stays on one side, and these local conditions put
/// every side inside (`proofs/law.md` is not needed: this is plain topology). Exact in K1.
pub fn visible(poly: &[QPoint], g: &K1Point, p: &QPoint) -> bool {
    let mut pts: Vec<K1Point> = poly.iter().map(|q| [k1(&q[0]), k1(&q[1])]).collect();
    // Input order may be clockwise: the cone tests need counter-clockwise.
    let area2 = (0..poly.len()).fold(Rational::from_integer(0.into()), |acc, i| {
        let (a, b) = (&poly[i], &poly[(i + 1) % poly.len()]);
        acc + (&a[0] * &b[1] - &a[1] * &b[0])
    });
    if area2 < Rational::from_integer(0.into()) {
        pts.reverse();
    }
    let p = [k1(&p[0]), k1(&p[1])];
    let n = pts.len();
    let (gp, pg) = (sub_k1(&p, g), sub_k1(g, &p));
    if gp[0].is_zero() && gp[1].is_zero() {
        return true;
    }
    for k in 0..n {
        let (a, b) = (&pts[k], &pts[(k + 1) % n]);
        let (s1, s2) = (orient_k1(a, b, g), orient_k1(a, b, &p));
        let (s3, s4) = (orient_k1(g, &p, a), orient_k1(g, &p, b));
        let opposite = |x: Sign, y: Sign| {
            (x == Sign::Positive && y == Sign::Negative)
                || (x == Sign::Negative && y == Sign::Positive)
        };
        if opposite(s1, s2) && opposite(s3, s4) {
            return false; // a proper crossing
        }
        // An end inside this edge (not at a vertex): the segment must leave it inward.
        let e = sub_k1(b, a);
        for (end, dir, s) in [(g, &gp, s1), (&p, &pg, s2)] {
            let strictly_inside = s == Sign::Zero
                && dot_k1(&sub_k1(end, a), &e) == Sign::Positive
                && dot_k1(&sub_k1(end, b), &sub_k1(a, b)) == Sign::Positive;
            if strictly_inside && cross_k1(&e, dir) == Sign::Negative {
                return false;
            }
        }
    }
    for (k, v) in pts.iter().enumerate() {
        if orient_k1(g, &p, v) != Sign::Zero {
            continue;
        }
        let (vg, vp) = (sub_k1(g, v), sub_k1(&p, v));
        let at_g = vg[0].is_zero() && vg[1].is_zero();
        let at_p = vp[0].is_zero() && vp[1].is_zero();
        if at_g {
            if !in_cone(&pts, k, &gp) {
                return false;
            }
        } else if at_p {
            if !in_cone(&pts, k, &pg) {
                return false;
            }
        } else if dot_k1(&vg, &vp) == Sign::Negative {
            // v strictly between g and p: both ways from v must enter P.
            if !in_cone(&pts, k, &vg) || !in_cone(&pts, k, &vp) {
                return false;
            }
        }
    }
    true
}

//! Exact simulation of k intruders (issue 21): each intruder follows its own polyline at
//! v_e = r and then waits at its end; every guard follows the law for k intruders
//! (`law::multi`: the most demanding intruder wins).
//!
//! Each intruder alone is cut into open stretches of constant single-intruder mode by
//! `sim::simulate` (exact times T_j + u·|leg|/r). Merging the stretch boundaries of all
//! intruders (exact `Real` comparisons) gives open time intervals on which every intruder's
//! single mode, hence every guard's combined state and every intruder's coverage, is constant.
//! An event is a change of one intruder's coverage between consecutive intervals, at their
//! common end (the infimum of the new interval, as for one intruder).
//!
//! Guard speeds: every intruder's single-intruder run is checked (`sim::simulate`), and the
//! combined position a = max_q a_q moves no faster than the fastest of them
//! (`proofs/multi-intruder.md` §1: a maximum of L-Lipschitz functions is L-Lipschitz), so the
//! reported bound per guard is the largest over the intruders.

use super::multi::rank;
use super::sim::{simulate_in, EventKind, SimError, Simulation};
use super::strategy::{State, Strategy};
use crate::exact::{Real, SqrtSum};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::verify::partition::Curves;

/// A coverage event of one intruder at an exact time.
#[derive(Clone, Debug)]
pub struct MultiEvent {
    pub intruder: usize,
    pub kind: EventKind,
    pub time: Real,
}

/// An open time interval from `from` to the next span's start (the last one forever).
#[derive(Clone, Debug)]
pub struct MultiSpan {
    pub from: Real,
    /// Every guard's state under the k-intruder law.
    pub mode: Vec<State>,
    /// Per intruder: covered on this interval.
    pub covered: Vec<bool>,
}

#[derive(Clone, Debug)]
pub struct MultiSimulation {
    /// Each intruder alone (its path, duration, stretches and single-intruder speed check).
    pub runs: Vec<Simulation>,
    /// When the last intruder arrives (then everybody waits and nothing changes).
    pub duration: SqrtSum,
    /// Per intruder, covered at time 0 (the law for all the starts).
    pub covered_at_start: Vec<bool>,
    pub spans: Vec<MultiSpan>,
    pub events: Vec<MultiEvent>,
    /// Per guard: the largest of the intruders' single-intruder speed bounds.
    pub max_speed: Vec<Option<SqrtSum>>,
    pub speed_ok: bool,
}

impl MultiSimulation {
    /// Intruder q's first loss: 0 when it is uncovered at the start, else its first `Lost`
    /// event; `None` when it stays covered.
    pub fn first_loss(&self, q: usize) -> Option<Real> {
        if !*self.covered_at_start.get(q)? {
            return Some(Real::zero());
        }
        self.events
            .iter()
            .find(|e| e.intruder == q && e.kind == EventKind::Lost)
            .map(|e| e.time.clone())
    }

    /// Whether intruder q is covered once every intruder has arrived.
    pub fn covered_at_end(&self, q: usize) -> Option<bool> {
        self.spans.last()?.covered.get(q).copied()
    }
}

/// One intruder's open piece of time: its single mode there, and where to judge coverage
/// (strictly inside `triangle`, or at `point` on every triangle holding it).
struct Piece {
    from: Real,
    mode: Vec<State>,
    triangle: Option<usize>,
    point: QPoint,
}

fn pieces(s: &Strategy, run: &Simulation) -> Result<Vec<Piece>, SimError> {
    let mut out = Vec::new();
    let mut t0 = SqrtSum::zero();
    for (w, legs) in run.path.windows(2).zip(&run.legs) {
        let d: QPoint = [&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]];
        let len = crate::geom::curve::length(&d);
        let per_u = super::sim::per_u(&len, s.positive_ratio());
        for st in legs {
            out.push(Piece {
                from: super::sim::leg_time(&t0, &st.lo, &per_u),
                mode: st.mode.clone(),
                triangle: st.triangle,
                point: st.point.clone(),
            });
        }
        t0 += len.div_positive(s.positive_ratio());
    }
    // Waiting at the end from its arrival on.
    let end = run.path.last().ok_or(SimError::Empty)?;
    let mode = (0..s.guards.len())
        .map(|i| s.placement(i, end).map(|p| p.state))
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| SimError::NoPlacement {
            leg: run.legs.len(),
            point: format!("{:?}", end),
        })?;
    out.push(Piece {
        from: Real::from_sqrt_sum(&t0),
        mode,
        triangle: None,
        point: end.clone(),
    });
    Ok(out)
}

/// Is an intruder at `point` (strictly inside `triangle` when given) covered with the guards
/// in `states`?
fn covered(s: &Strategy, tri: &Triangulation, p: &Piece, states: &[State]) -> bool {
    use crate::exact::predicates::orient2d_rational;
    use crate::exact::Sign;
    let tris = tri.triangles();
    match p.triangle {
        Some(t) => s.triangle_covered(tris[t], states),
        None => tris.iter().any(|tv| {
            let [a, b, c] = tv.map(|v| &s.points()[v as usize]);
            orient2d_rational(a, b, &p.point) != Sign::Negative
                && orient2d_rational(b, c, &p.point) != Sign::Negative
                && orient2d_rational(c, a, &p.point) != Sign::Negative
                && s.triangle_covered(*tv, states)
        }),
    }
}

/// Every guard's state under the k-intruder law, from the intruders' single modes (k >= 1:
/// `simulate_k` refuses an empty list of paths).
fn combine(s: &Strategy, modes: &[&[State]]) -> Vec<State> {
    (0..s.guards.len())
        .map(|i| {
            modes[1..].iter().fold(modes[0][i], |best, m| {
                if rank(&s.guards[i], m[i]) > rank(&s.guards[i], best) {
                    m[i]
                } else {
                    best
                }
            })
        })
        .collect()
}

/// Simulate k intruders along `paths` (one polyline each) at the law's ratio.
pub fn simulate_k(
    s: &Strategy,
    tri: &Triangulation,
    paths: &[Vec<QPoint>],
) -> Result<MultiSimulation, SimError> {
    simulate_k_in(s, tri, &Curves::of(s, tri), paths)
}

/// [`simulate_k`] on curves already built (`Curves::of(s, tri)`), shared by every run.
pub fn simulate_k_in(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    paths: &[Vec<QPoint>],
) -> Result<MultiSimulation, SimError> {
    if paths.is_empty() {
        return Err(SimError::Empty);
    }
    let runs: Vec<Simulation> = paths
        .iter()
        .map(|p| simulate_in(s, tri, curves, p, false))
        .collect::<Result<_, _>>()?;
    let per: Vec<Vec<Piece>> = runs
        .iter()
        .map(|r| pieces(s, r))
        .collect::<Result<_, _>>()?;
    let mut duration = SqrtSum::zero();
    for r in &runs {
        if r.duration > duration {
            duration = r.duration.clone();
        }
    }
    // At the start: the law for all the starts.
    let starts: Vec<QPoint> = paths.iter().map(|p| p[0].clone()).collect();
    let covered_at_start = (0..starts.len())
        .map(|q| s.uncovered_k(tri, &starts, q).map(|u| !u))
        .collect::<Option<Vec<bool>>>()
        .ok_or_else(|| SimError::PointOutside(0, "a start".into()))?;
    // Every piece's start, merged and sorted exactly.
    let mut cuts: Vec<Real> = per.iter().flatten().map(|p| p.from.clone()).collect();
    cuts.sort();
    cuts.dedup_by(|a, b| (*a).cmp(&*b) == std::cmp::Ordering::Equal);
    let mut at = vec![0usize; per.len()];
    let mut spans: Vec<MultiSpan> = Vec::new();
    let mut events = Vec::new();
    for c in &cuts {
        // The piece of each intruder holding the interval that starts at c.
        for (q, list) in per.iter().enumerate() {
            while at[q] + 1 < list.len() && list[at[q] + 1].from <= *c {
                at[q] += 1;
            }
        }
        let modes: Vec<&[State]> = (0..per.len())
            .map(|q| per[q][at[q]].mode.as_slice())
            .collect();
        let mode = combine(s, &modes);
        let cov: Vec<bool> = (0..per.len())
            .map(|q| covered(s, tri, &per[q][at[q]], &mode))
            .collect();
        let before = spans.last().map_or(&covered_at_start, |sp| &sp.covered);
        for q in 0..cov.len() {
            if cov[q] != before[q] {
                events.push(MultiEvent {
                    intruder: q,
                    kind: if cov[q] {
                        EventKind::Regained
                    } else {
                        EventKind::Lost
                    },
                    time: c.clone(),
                });
            }
        }
        if spans
            .last()
            .is_none_or(|sp| sp.mode != mode || sp.covered != cov)
        {
            spans.push(MultiSpan {
                from: c.clone(),
                mode,
                covered: cov,
            });
        }
    }
    let mut max_speed: Vec<Option<SqrtSum>> = vec![None; s.guards.len()];
    for r in &runs {
        for (i, v) in r.max_speed.iter().enumerate() {
            if let Some(v) = v {
                if max_speed[i].as_ref().is_none_or(|b| v > b) {
                    max_speed[i] = Some(v.clone());
                }
            }
        }
    }
    Ok(MultiSimulation {
        speed_ok: runs.iter().all(|r| r.speed_ok),
        runs,
        duration,
        covered_at_start,
        spans,
        events,
        max_speed,
    })
}

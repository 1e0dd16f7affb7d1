//! The exact verdict (SPEC §7): cells and regions (`partition`), Algorithm 1 on the region
//! graph (`reach`), and for ESCAPES a counterexample that any independent check can replay.
//!
//! The counterexample: the intruder starts at the scene's start (else at a sample of a region
//! removed last by the fixpoint) and runs the geodesic toward an uncovered cell's sample. The
//! path is cut where it crosses a triangle edge or a deciding curve (`partition::walk`); p* is
//! a rational point inside the first open stretch, strictly inside a triangle and on no curve,
//! whose triangle is uncovered, and the path ends there (a prefix of a geodesic is one). The
//! intruder reaches p* at time |path|/r (v_e = r, v_g = 1): `time_at_point`, when the guards
//! stand at `guards_at_loss`, none at a vertex of p*'s triangle. It is first uncovered earlier,
//! at `time_lost`: the start of the first uncovered stretch of the reported path, the infimum
//! of the times at which it is uncovered (`proofs/first-loss.md`). Before every claim is
//! reported it is re-checked directly against the law; a failure is an internal error, not an
//! answer.

use crate::exact::{Real, SqrtSum, Value};
use crate::geom::curve::{length, QPoint};
use crate::geom::Triangulation;
use crate::law::strategy::{State, Strategy};
use crate::verify::partition::walk::{along, on_a_curve, Stretch};
use crate::verify::partition::{
    partition_with, partition_with_outlines, Curves, Partition, PartitionError,
};
use crate::verify::reach::{self, Fixpoint};

#[derive(Clone, Debug)]
pub struct Counterexample {
    pub start: QPoint,
    /// p*: uncovered, strictly inside `triangle`, on no deciding curve.
    pub point: QPoint,
    pub triangle: usize,
    /// start, the bends (polygon vertices), p*.
    pub path: Vec<QPoint>,
    /// The modes met along the path, in order (consecutive repeats removed).
    pub modes: Vec<Vec<State>>,
    /// The first loss: the infimum of the times at which the intruder, at speed r along
    /// `path`, is uncovered (it is uncovered right after it) — the start of the path's first
    /// uncovered stretch; 0 when that stretch starts the path. Exact, on the lowest rung that
    /// holds it (`sim::leg_time`: a crossing with an arc may need nested roots).
    pub time_lost: Real,
    /// Where the first loss happens: the leg of `path` and the parameter u on it (of
    /// a + u(b − a)); the stretch (u, `loss_hi`) of that leg is uncovered.
    pub loss_leg: usize,
    pub loss_u: Real,
    pub loss_hi: Real,
    /// |path| / r: when the intruder, at speed r, reaches p* (after `time_lost`).
    pub time_at_point: SqrtSum,
    pub states_at_loss: Vec<State>,
    pub guards_at_loss: Vec<[Value; 2]>,
}

#[derive(Clone, Debug)]
pub struct Verdict {
    pub partition: Partition,
    pub fixpoint: Fixpoint,
    pub counterexample: Option<Counterexample>,
}

impl Verdict {
    pub fn tracked(&self) -> bool {
        self.counterexample.is_none()
    }
}

#[derive(Debug, thiserror::Error)]
pub enum VerdictError {
    #[error(transparent)]
    Partition(#[from] PartitionError),
    /// A self-check failed: a bug.
    #[error("internal: {0}")]
    Internal(String),
}

/// Decide tracking at the strategy's ratio, with a counterexample when the guards lose.
pub fn certify(
    s: &Strategy,
    tri: &Triangulation,
    start: Option<&QPoint>,
) -> Result<Verdict, VerdictError> {
    certify_with(s, tri, start, false)
}

/// [`certify`], with every cell's outline in doubles (`Cell::outline`), for drawing.
pub fn certify_drawn(
    s: &Strategy,
    tri: &Triangulation,
    start: Option<&QPoint>,
) -> Result<Verdict, VerdictError> {
    certify_with(s, tri, start, true)
}

fn certify_with(
    s: &Strategy,
    tri: &Triangulation,
    start: Option<&QPoint>,
    outlines: bool,
) -> Result<Verdict, VerdictError> {
    let curves = Curves::of(s, tri);
    let p = if outlines {
        partition_with_outlines(s, tri, &curves)?
    } else {
        partition_with(s, tri, &curves)?
    };
    p.check().map_err(VerdictError::Internal)?;
    let fixpoint = reach::fixpoint(&p.graph);
    reach::check(&p.graph, &fixpoint).map_err(|e| VerdictError::Internal(format!("{e:?}")))?;
    let uncovered = p.first_uncovered().cloned();
    if uncovered.is_some() != fixpoint.invariant().next().is_none() {
        return Err(VerdictError::Internal(
            "the fixpoint disagrees with the cells".into(),
        ));
    }
    let Some(target) = uncovered else {
        return Ok(Verdict {
            partition: p,
            fixpoint,
            counterexample: None,
        });
    };
    let start: QPoint = match start {
        Some(q) => q.clone(),
        None => {
            // An uncovered cell's region leaves at iteration 1, so some region left last.
            let r = fixpoint.last_removed().first().copied().ok_or_else(|| {
                VerdictError::Internal(
                    "a cell is uncovered but no region left the invariant set".into(),
                )
            })?;
            let c = p.regions[r]
                .cells
                .first()
                .copied()
                .ok_or_else(|| VerdictError::Internal("a region without cells".into()))?;
            p.cells[c].sample.clone()
        }
    };
    let ce = counterexample(s, tri, &curves, &start, &target.sample)?;
    Ok(Verdict {
        partition: p,
        fixpoint,
        counterexample: Some(ce),
    })
}

fn counterexample(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    start: &QPoint,
    target: &QPoint,
) -> Result<Counterexample, VerdictError> {
    let internal = |m: &str| VerdictError::Internal(m.to_string());
    let full = crate::geodesic::path::shortest_path(&s.points, tri, start, target)
        .ok_or_else(|| internal("no path from the start to an uncovered cell"))?;
    let mut modes: Vec<Vec<State>> = Vec::new();
    let mut path: Vec<QPoint> = vec![full[0].clone()];
    let mut found: Option<(QPoint, usize)> = None;
    // The stretches of every leg walked whole: the reported path repeats those legs, and
    // `first_loss` reuses them instead of cutting them again.
    let mut walked: Vec<Vec<Stretch>> = Vec::new();
    'walk: for w in full.windows(2) {
        let stretches = along(s, tri, curves, &w[0], &w[1])?;
        for st in &stretches {
            if modes.last() != Some(&st.mode) {
                modes.push(st.mode.clone());
            }
            if let Some(t) = st.triangle {
                if !st.covered && !on_a_curve(curves, t, &st.point) {
                    path.push(st.point.clone());
                    found = Some((st.point.clone(), t));
                    break 'walk;
                }
            }
        }
        walked.push(stretches);
        path.push(w[1].clone());
    }
    let (point, triangle) = match found {
        Some(f) => f,
        // The last stretch ends at the target, a cell sample: it is uncovered, so the loop
        // stops there; reaching this line is a bug.
        None => {
            return Err(internal(
                "the path to an uncovered cell met no uncovered stretch",
            ))
        }
    };
    // Re-check p* directly against the law.
    let placements: Vec<_> = (0..s.guards.len())
        .map(|i| s.placement(i, &point))
        .collect::<Option<_>>()
        .ok_or_else(|| internal("p* outside P"))?;
    let covered = s.covered(tri, &placements);
    if !s.uncovered(tri, &covered, &point) {
        return Err(internal(
            "p* is covered under a direct evaluation of the law",
        ));
    }
    let loss = first_loss(s, tri, curves, &path, &walked)?;
    let mut len = SqrtSum::zero();
    for w in path.windows(2) {
        len += length(&[&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]]);
    }
    let time_at_point = len.div_positive(s.positive_ratio());
    if loss.time > Real::from_sqrt_sum(&time_at_point) {
        return Err(internal("the first loss comes after p* is reached"));
    }
    Ok(Counterexample {
        start: start.clone(),
        point,
        triangle,
        path,
        modes,
        time_lost: loss.time,
        loss_leg: loss.leg,
        loss_u: loss.u,
        loss_hi: loss.hi,
        time_at_point,
        states_at_loss: placements.iter().map(|p| p.state).collect(),
        guards_at_loss: placements.into_iter().map(|p| p.position).collect(),
    })
}

struct FirstLoss {
    time: Real,
    leg: usize,
    u: Real,
    hi: Real,
}

/// Is the intruder at q uncovered, by a direct evaluation of the law (every guard placed by
/// the general `placement`, coverage of every triangle holding q)?
fn uncovered_at(s: &Strategy, tri: &Triangulation, q: &QPoint) -> Result<bool, VerdictError> {
    let placements: Vec<_> = (0..s.guards.len())
        .map(|i| s.placement(i, q))
        .collect::<Option<_>>()
        .ok_or_else(|| VerdictError::Internal("a point of the path outside P".into()))?;
    Ok(s.uncovered(tri, &s.covered(tri, &placements), q))
}

/// The first loss on `path` (`proofs/first-loss.md`): walk the reported path leg by leg
/// (`partition::walk::along`: open stretches of constant mode, cut at triangle edges and
/// deciding curves); the first uncovered stretch starts at the infimum of the uncovered times.
/// Re-checked: the sample of every earlier stretch is covered, and that stretch's sample, and a
/// second rational point in it nearer its start, are uncovered, under a direct evaluation of
/// the law.
fn first_loss(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    path: &[QPoint],
    walked: &[Vec<Stretch>],
) -> Result<FirstLoss, VerdictError> {
    let internal = |m: &str| VerdictError::Internal(m.to_string());
    // An uncovered start is followed by uncovered points (U is relatively open): the first
    // stretch must be uncovered then, and the first loss is 0.
    let start_uncovered = match path.first() {
        Some(p) => uncovered_at(s, tri, p)?,
        None => false,
    };
    let mut t0 = SqrtSum::zero();
    for (j, w) in path.windows(2).enumerate() {
        let d = [&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]];
        let len = length(&d);
        let per_u = crate::law::sim::per_u(&len, s.positive_ratio());
        // Leg j of the path is leg j of the walk when that leg was walked whole (same ends,
        // so the same stretches); the last leg ends at p* and is cut here.
        let stretches = match walked.get(j) {
            Some(v) => v.clone(),
            None => along(s, tri, curves, &w[0], &w[1])?,
        };
        for st in stretches {
            let uncovered = uncovered_at(s, tri, &st.point)?;
            if uncovered == st.covered {
                return Err(internal(
                    "a stretch's coverage disagrees with a direct evaluation of the law",
                ));
            }
            if st.covered {
                if start_uncovered {
                    return Err(internal(
                        "the start is uncovered but the path's first stretch is covered",
                    ));
                }
                continue;
            }
            // A second rational point of the stretch, between its start and its sample.
            let nearer = crate::exact::rational::from_f64_exact(
                st.lo.to_f64_approx() * 0.5 + crate::exact::rational::to_f64_approx(&st.u) * 0.5,
            )
            .filter(|v| st.lo < Real::from_rational(v.clone()) && *v < st.u);
            if let Some(v) = nearer {
                let q = [&w[0][0] + &d[0] * &v, &w[0][1] + &d[1] * &v];
                if !uncovered_at(s, tri, &q)? {
                    return Err(internal(
                        "the first uncovered stretch is covered near its start",
                    ));
                }
            }
            let time = if j == 0 && st.lo.is_zero() {
                Real::zero()
            } else {
                crate::law::sim::leg_time(&t0, &st.lo, &per_u)
            };
            return Ok(FirstLoss {
                time,
                leg: j,
                u: st.lo,
                hi: st.hi,
            });
        }
        t0 += len.div_positive(s.positive_ratio());
    }
    Err(internal("the reported path met no uncovered stretch"))
}

//! The exact verdict (SPEC §7): cells and regions (`partition`), Algorithm 1 on the region
//! graph (`reach`), and for ESCAPES a counterexample that any independent check can replay.
//!
//! The counterexample: the intruder starts at the scene's start (else at a sample of a region
//! removed last by the fixpoint) and runs the geodesic toward an uncovered cell's sample. The
//! path is cut where it crosses a triangle edge or a deciding curve (`partition::walk`); p* is
//! a rational point inside the first open stretch, strictly inside a triangle and on no curve,
//! whose triangle is uncovered, and the path ends there (a prefix of a geodesic is one). The
//! intruder reaches p* at time |path|/r (v_e = r, v_g = 1): `time_lost`, when the guards stand
//! at `guards_at_loss`, none at a vertex of p*'s triangle. Before every claim is reported it is
//! re-checked directly against the law; a failure is an internal error, not an answer.

use crate::exact::{SqrtSum, Value};
use crate::geom::curve::{length, QPoint};
use crate::geom::Triangulation;
use crate::partition::walk::{along, on_a_curve};
use crate::partition::{partition_with, Curves, Partition, PartitionError};
use crate::reach::{self, Fixpoint};
use crate::strategy::{State, Strategy};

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
    /// |path| / r: when the intruder, at speed r, reaches p*.
    pub time_lost: SqrtSum,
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
    let curves = Curves::of(s, tri);
    let p = partition_with(s, tri, &curves)?;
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
            let r = fixpoint.last_removed().first().copied().unwrap_or(0);
            let c = p.regions[r].cells[0];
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
    'walk: for w in full.windows(2) {
        for st in along(s, tri, curves, &w[0], &w[1])? {
            if modes.last() != Some(&st.mode) {
                modes.push(st.mode.clone());
            }
            if let Some(t) = st.triangle {
                if !st.covered && !on_a_curve(curves, t, &st.point) {
                    path.push(st.point.clone());
                    found = Some((st.point, t));
                    break 'walk;
                }
            }
        }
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
    let mut len = SqrtSum::zero();
    for w in path.windows(2) {
        len += length(&[&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]]);
    }
    let time_lost = len
        .div_rational(&s.ratio)
        .map_err(|_| internal("a zero ratio"))?;
    Ok(Counterexample {
        start: start.clone(),
        point,
        triangle,
        path,
        modes,
        time_lost,
        states_at_loss: placements.iter().map(|p| p.state).collect(),
        guards_at_loss: placements.into_iter().map(|p| p.position).collect(),
    })
}

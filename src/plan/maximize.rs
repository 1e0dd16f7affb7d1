//! Planning for speed (issue 8, item 2): among deployments of K guards, one with the largest
//! certified r_max found. Candidates are ranked by their certified brackets (`rmax::rmax`):
//! a candidate is better when its proven lower end lo is larger (ties: the larger upper end).
//! The search is exhaustive over complete K-subsets of triangulation edges when their number
//! fits the budget (then the answer is the best K-guard deployment, up to the brackets'
//! width), and otherwise a local search from the DP minimum steered away from zero triangles
//! (`steer`): single-guard swaps toward the triangle that fails first (the witness of the
//! best bracket, or its zero triangle), kept while they raise lo. A candidate with a zero
//! triangle has r_max = 0 exactly and is not bracketed once something is.

use crate::exact::Rational;
use crate::geom::{Polygon, Triangulation};
use crate::plan::PlanError;
use crate::rmax::{rmax, Rmax, RmaxOptions, RmaxReport};

#[derive(Clone, Debug)]
pub struct MaxRmaxOptions {
    /// Guards per deployment (default: the DP minimum's size).
    pub guards: Option<usize>,
    pub rmax: RmaxOptions,
    /// Most candidate deployments whose r_max is bracketed.
    pub budget: usize,
}

#[derive(Clone, Debug)]
pub struct MaxRmaxPlan {
    pub guards: Vec<[usize; 2]>,
    pub report: RmaxReport,
    /// Candidates bracketed, and whether the search covered every complete K-subset.
    pub candidates: usize,
    pub exhaustive: bool,
    pub decisions: usize,
    /// Candidates with a zero triangle, not bracketed.
    pub zero_skipped: usize,
}

/// The proven lower end of an answer (0 for zero; +∞ ranks above everything).
fn key(r: &Rmax) -> (u8, Rational, Rational) {
    let z = Rational::from_integer(0.into());
    match r {
        Rmax::Zero { .. } => (0, z.clone(), z),
        Rmax::Bracket { lo, hi } => (1, lo.clone(), hi.clone()),
        Rmax::Infinite { .. } => (2, z.clone(), z),
    }
}

struct State<'a> {
    poly: &'a Polygon,
    tri: &'a Triangulation,
    opts: &'a MaxRmaxOptions,
    best: Option<(Vec<[usize; 2]>, RmaxReport)>,
    candidates: usize,
    decisions: usize,
    /// Candidates set aside by a zero triangle, without a bracket, and candidates whose
    /// search was refused as a limit.
    zero_skipped: usize,
    refused: usize,
    on_candidate: &'a mut dyn FnMut(usize),
}

impl State<'_> {
    /// Bracket r_max for a candidate; `true` when it became the best so far. Incomplete
    /// candidates and verdicts refused as limits are skipped.
    fn evaluate(&mut self, g: &[[usize; 2]]) -> Result<bool, PlanError> {
        if !crate::guards::deploy::uncovered(self.tri, g).is_empty() {
            return Ok(false);
        }
        let c = crate::guards::steer::classify(self.poly, self.tri, g)?;
        let k = self.opts.rmax.intruders.max(1);
        if self.best.is_some()
            && !crate::guards::steer::zero_triangles_of_k(&c, self.tri, k).is_empty()
        {
            self.zero_skipped += 1; // r_max = 0 exactly: never better than the best
            return Ok(false);
        }
        let r = match rmax(self.poly, self.tri, &c, None, &self.opts.rmax, &mut |_| {}) {
            Ok(r) => r,
            Err(e) if e.is_limit() => {
                self.refused += 1;
                return Ok(false);
            }
            Err(crate::rmax::RmaxError::Strategy(s)) => return Err(s.into()),
            Err(crate::rmax::RmaxError::Verdict(v)) => return Err(v.into()),
            Err(e) => return Err(PlanError::Internal(e.to_string())),
        };
        self.candidates += 1;
        self.decisions += r.decisions.len();
        (self.on_candidate)(self.candidates);
        let better = self
            .best
            .as_ref()
            .is_none_or(|(_, b)| key(&r.rmax) > key(&b.rmax));
        if better {
            self.best = Some((g.to_vec(), r));
        }
        Ok(better)
    }
}

/// Classifications the steering of the local search's start may spend.
pub const STEER_CLASSIFICATIONS: usize = 2_000;

pub fn maximize_rmax(
    poly: &Polygon,
    tri: &Triangulation,
    opts: &MaxRmaxOptions,
    on_candidate: &mut dyn FnMut(usize),
) -> Result<MaxRmaxPlan, PlanError> {
    let minimum = crate::guards::deploy::minimum(poly, tri)?;
    // Invariant: no `--guards K` means K = the minimum (`MaxRmaxOptions::guards`'s meaning).
    let k = opts.guards.unwrap_or(minimum.guards.len());
    if k < minimum.guards.len() {
        return Err(PlanError::TooFewGuards {
            requested: k,
            minimum: minimum.guards.len(),
        });
    }
    let all = crate::plan::all_edges(tri);
    let kk = opts.rmax.intruders.max(1); // intruders (k is the guard count here)
    let mut st = State {
        poly,
        tri,
        opts,
        best: None,
        candidates: 0,
        decisions: 0,
        zero_skipped: 0,
        refused: 0,
        on_candidate,
    };
    let exhaustive = crate::plan::binomial(all.len(), k) <= opts.budget as u128;
    if exhaustive {
        for combo in crate::plan::combinations(all.len(), k) {
            let g: Vec<[usize; 2]> = combo.iter().map(|&i| all[i]).collect();
            st.evaluate(&g)?;
        }
    } else {
        // Local search from the DP minimum, padded to K with edges of zero triangles (then
        // the shortest unused edges) and steered toward fewer zero triangles.
        let mut current = minimum.guards.clone();
        while current.len() < k {
            let zero = crate::guards::steer::zero_triangles_k(poly, tri, &current, kk)?;
            // Invariant: no zero triangle means no steering move; the shortest unused edges
            // (`all`, chained below) then pad the deployment.
            let near = zero
                .first()
                .map(|&z| crate::guards::steer::moves(tri, z, &current))
                .unwrap_or_default();
            let next = near
                .iter()
                .map(|m| m.1)
                .chain(all.iter().copied())
                .find(|e| !current.contains(e));
            let Some(e) = next else {
                break;
            };
            current.push(e);
        }
        if crate::guards::deploy::uncovered(tri, &current).is_empty() {
            current =
                crate::guards::steer::steer_k(poly, tri, &current, STEER_CLASSIFICATIONS, kk)?
                    .guards;
        }
        st.evaluate(&current)?;
        let mut tried = std::collections::BTreeSet::new();
        tried.insert(current.clone());
        // The start refused as a limit: its complete swaps, until one is bracketed.
        if st.best.is_none() && crate::guards::deploy::uncovered(tri, &current).is_empty() {
            let zero = crate::guards::steer::zero_triangles_k(poly, tri, &current, kk)?;
            for (i, e) in crate::guards::steer::complete_swaps(tri, &current, &zero) {
                if st.best.is_some() || st.refused >= opts.budget {
                    break;
                }
                let mut g = current.clone();
                g[i] = e;
                if tried.insert(g.clone()) {
                    st.evaluate(&g)?;
                }
            }
        }
        let mut improved = true;
        while improved && st.candidates < opts.budget {
            improved = false;
            let Some((cur, rep)) = st.best.clone() else {
                break;
            };
            // Swap toward the triangle that fails first.
            let target = match (&rep.rmax, &rep.witness) {
                (Rmax::Zero { triangle, .. }, _) => Some(*triangle),
                (_, Some((_, ce))) => Some(ce.triangle),
                _ => None,
            };
            let Some(t) = target else {
                break;
            };
            for (i, e) in crate::guards::steer::moves(tri, t, &cur) {
                if st.candidates >= opts.budget {
                    break;
                }
                let mut g = cur.clone();
                g[i] = e;
                if !tried.insert(g.clone()) {
                    continue;
                }
                if st.evaluate(&g)? {
                    improved = true;
                    break;
                }
            }
        }
    }
    let (candidates, decisions) = (st.candidates, st.decisions);
    let zero_skipped = st.zero_skipped;
    let Some((guards, report)) = st.best else {
        return Err(PlanError::NothingBracketed {
            guards: k,
            tried: st.refused,
        });
    };
    Ok(MaxRmaxPlan {
        guards,
        report,
        candidates,
        exhaustive,
        decisions,
        zero_skipped,
    })
}

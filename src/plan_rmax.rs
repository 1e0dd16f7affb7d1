//! Planning for speed (issue 8, item 2): among deployments of K guards, one with the largest
//! certified r_max found. Candidates are ranked by their certified brackets (`speed::rmax`):
//! a candidate is better when its proven lower end lo is larger (ties: the larger upper end).
//! The search is exhaustive over complete K-subsets of triangulation edges when their number
//! fits the budget (then the answer is the best K-guard deployment, up to the brackets'
//! width), and otherwise a local search from the DP minimum: single-guard swaps to edges of
//! the triangle that fails first, kept while they raise lo.

use crate::classify::Classification;
use crate::deploy::{Deployment, Source};
use crate::exact::Rational;
use crate::geom::{Polygon, Triangulation};
use crate::plan::PlanError;
use crate::speed::{rmax, Rmax, RmaxOptions, RmaxReport};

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

fn classify(
    poly: &Polygon,
    tri: &Triangulation,
    g: &[[usize; 2]],
) -> Result<Classification, PlanError> {
    let d = Deployment {
        guards: g.to_vec(),
        source: Source::Given,
    };
    Ok(crate::classify::classify(poly, tri, &d)?)
}

struct State<'a> {
    poly: &'a Polygon,
    tri: &'a Triangulation,
    opts: &'a MaxRmaxOptions,
    best: Option<(Vec<[usize; 2]>, RmaxReport)>,
    candidates: usize,
    decisions: usize,
    on_candidate: &'a mut dyn FnMut(usize),
}

impl State<'_> {
    /// Bracket r_max for a candidate; `true` when it became the best so far. Incomplete
    /// candidates and verdicts refused as limits are skipped.
    fn evaluate(&mut self, g: &[[usize; 2]]) -> Result<bool, PlanError> {
        if !crate::deploy::uncovered(self.tri, g).is_empty() {
            return Ok(false);
        }
        let c = classify(self.poly, self.tri, g)?;
        let r = match rmax(self.poly, self.tri, &c, None, &self.opts.rmax, &mut |_| {}) {
            Ok(r) => r,
            Err(e) if e.is_limit() => return Ok(false),
            Err(crate::speed::RmaxError::Strategy(s)) => return Err(s.into()),
            Err(crate::speed::RmaxError::Verdict(v)) => return Err(v.into()),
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

pub fn maximize_rmax(
    poly: &Polygon,
    tri: &Triangulation,
    opts: &MaxRmaxOptions,
    on_candidate: &mut dyn FnMut(usize),
) -> Result<MaxRmaxPlan, PlanError> {
    let minimum = crate::deploy::minimum(poly, tri)?;
    let k = opts.guards.unwrap_or(minimum.guards.len());
    let all = crate::plan::all_edges(tri);
    let mut st = State {
        poly,
        tri,
        opts,
        best: None,
        candidates: 0,
        decisions: 0,
        on_candidate,
    };
    let exhaustive = crate::plan::binomial(all.len(), k) <= opts.budget as u128;
    if exhaustive {
        for combo in crate::plan::combinations(all.len(), k) {
            let g: Vec<[usize; 2]> = combo.iter().map(|&i| all[i]).collect();
            st.evaluate(&g)?;
        }
    } else {
        // Local search from the DP minimum (padded with its shortest unused edges to K).
        let mut current = minimum.guards.clone();
        for e in &all {
            if current.len() >= k {
                break;
            }
            if !current.contains(e) {
                current.push(*e);
            }
        }
        current.truncate(k.max(1));
        st.evaluate(&current)?;
        let mut improved = true;
        while improved && st.candidates < opts.budget {
            improved = false;
            let Some((cur, rep)) = st.best.clone() else {
                break;
            };
            // Swap targets: the edges of the witness's triangle (else every edge).
            let targets: Vec<[usize; 2]> = match &rep.witness {
                Some((_, ce)) => {
                    let tv = tri.triangles()[ce.triangle];
                    (0..3)
                        .map(|j| {
                            let (a, b) = (tv[j] as usize, tv[(j + 1) % 3] as usize);
                            [a.min(b), a.max(b)]
                        })
                        .collect()
                }
                None => Vec::new(),
            };
            'swap: for i in 0..cur.len() {
                for e in &targets {
                    if cur.contains(e) || st.candidates >= opts.budget {
                        continue;
                    }
                    let mut g = cur.clone();
                    g[i] = *e;
                    if st.evaluate(&g)? {
                        improved = true;
                        break 'swap;
                    }
                }
            }
        }
    }
    let (candidates, decisions) = (st.candidates, st.decisions);
    let Some((guards, report)) = st.best else {
        return Err(PlanError::Internal(format!(
            "no complete deployment of {k} guards could be bracketed"
        )));
    };
    Ok(MaxRmaxPlan {
        guards,
        report,
        candidates,
        exhaustive,
        decisions,
    })
}

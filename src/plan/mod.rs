//! Deployment planning (issue 8, part 1): a deployment that `certify` proves TRACKED at a
//! requested ratio, with few guards. What is certified is the final verdict; the count is a
//! heuristic (`proofs/plan.md`).
//!
//! 1. Start from the exact minimum complete deployment (its size is the lower bound reported:
//!    no complete deployment is smaller, trackable or not), steered by swaps at that size
//!    toward fewer zero triangles (`steer::steer`). A *zero triangle* (`rmax::zero_face`)
//!    is uncovered at every r > 0, decided from the classification alone: it refutes a
//!    deployment like a counterexample, for a classification's cost instead of a verdict's.
//! 2. Make every zero triangle safe (a guard on one of its edges), then shrink while complete
//!    and zero-free (`steer::reduce`): no verdicts yet.
//! 3. Repair until TRACKED: the failing triangle t (a zero triangle, else p*'s from a
//!    verdict) gets a guard on an edge, which puts t in that guard's A(i), covered whatever
//!    the law does. Of t's unguarded edges, the one leaving the fewest zero triangles is
//!    taken. At most one repair per triangle: the loop ends, at worst with every triangle in
//!    some A(i), which tracks at every ratio.
//! 4. Prune (each guard, newest first) and merge (two guards replaced by one edge, within
//!    `MERGE_VERDICTS`): a trial is kept when complete, zero-free and TRACKED by a verdict
//!    capped at `TRIAL_BITS` per sign.
//! 5. Small scenes: every complete deployment with fewer guards, smallest first; those with a
//!    zero triangle are rejected without a verdict, the rest within `EXHAUSTIVE_VERDICTS`;
//!    exhausting every smaller size proves the plan optimal (`Plan::optimal`).

pub mod maximize;

use crate::exact::Rational;
use crate::geodesic::Metric;
use crate::geom::curve::QPoint;
use crate::geom::{Polygon, Triangulation};
use crate::guards::classify::Classification;
use crate::law::strategy::{Strategy, StrategyError, Type2};
use crate::verify::verdict::VerdictError;

#[derive(Clone, Debug)]
pub struct PlanOptions {
    pub ratio: Rational,
    pub metric: Metric,
    pub type2: Type2,
    /// Refuse plans with more guards than this (a limit, exit status 3).
    pub max_guards: Option<usize>,
    /// Plan for k intruders (`verify::multi`; zero triangles by `rmax::zero_face_k`).
    pub intruders: usize,
}

#[derive(Clone, Debug)]
pub struct Plan {
    pub guards: Vec<[usize; 2]>,
    /// Proven optimal: the count equals the lower bound, or every complete deployment with
    /// fewer guards was certified and none tracks.
    pub optimal: bool,
    /// The minimum complete deployment's size.
    pub lower_bound: usize,
    pub certify_calls: usize,
    /// Whether the minimum deployment itself was already TRACKED (false without a verdict
    /// when it has a zero triangle).
    pub minimum_tracked: bool,
    /// Zero triangles of the DP minimum, and of the steered start (same size).
    pub minimum_zero: usize,
    pub steered_zero: usize,
    /// Whether the steered start (a deployment of the lower bound's size) tracked.
    pub steered_tracked: bool,
    /// Guards added by repairs, and removed by pruning.
    pub added: usize,
    pub pruned: usize,
    /// Repairs and rejections decided by a zero triangle, without a verdict.
    pub zero_decided: usize,
    /// Classifications spent (each far cheaper than a verdict).
    pub classifications: usize,
    /// Verdicts refused as limits (answered like a counterexample in that triangle), and
    /// trial verdicts stopped at their precision cap (`TRIAL_BITS`; the trial is rejected).
    pub refused: usize,
    pub over_budget: usize,
}

#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    #[error(transparent)]
    Strategy(#[from] StrategyError),
    #[error(transparent)]
    Verdict(#[from] VerdictError),
    #[error(transparent)]
    Deploy(#[from] crate::error::Error),
    #[error("the plan needs {count} guards, more than --max-guards {limit}")]
    TooManyGuards { limit: usize, count: usize },
    #[error("{requested} guards is below {minimum}, the size of the minimum complete deployment: no deployment of {requested} guards is complete")]
    TooFewGuards { requested: usize, minimum: usize },
    #[error("no complete deployment of {guards} guards could be bracketed: every r_max search tried was refused as a limit of this version ({tried} tried)")]
    NothingBracketed { guards: usize, tried: usize },
    #[error("internal: {0}")]
    Internal(String),
}

struct Planner<'a> {
    poly: &'a Polygon,
    tri: &'a Triangulation,
    start: Option<&'a QPoint>,
    opts: &'a PlanOptions,
    calls: usize,
    classifications: usize,
    zero_decided: usize,
    refused: usize,
    over_budget: usize,
    on_call: &'a mut dyn FnMut(usize, usize),
}

/// The verdict on a deployment: tracked, a triangle failing at every ratio (zero face, no
/// verdict spent), p*'s triangle, or a triangle whose cells this version refused to build (a
/// limit).
enum Outcome {
    Tracked,
    Zero(usize),
    Fails(usize),
    Refused(usize),
    /// A trial verdict stopped at its precision cap.
    OverBudget,
}

impl Planner<'_> {
    fn classify(&mut self, guards: &[[usize; 2]]) -> Result<Classification, PlanError> {
        self.classifications += 1;
        Ok(crate::guards::steer::classify(self.poly, self.tri, guards)?)
    }

    fn zero(&mut self, guards: &[[usize; 2]]) -> Result<Vec<usize>, PlanError> {
        let c = self.classify(guards)?;
        Ok(self.zero_of(&c))
    }

    /// The zero triangles of a classification for the plan's number of intruders.
    fn zero_of(&self, c: &Classification) -> Vec<usize> {
        crate::guards::steer::zero_triangles_of_k(c, self.tri, self.opts.intruders.max(1))
    }

    /// A zero triangle if there is one (no verdict), else the verdict (capped for a trial).
    fn check(&mut self, guards: &[[usize; 2]], trial: bool) -> Result<Outcome, PlanError> {
        let c = self.classify(guards)?;
        if let Some(&t) = self.zero_of(&c).first() {
            self.zero_decided += 1;
            return Ok(Outcome::Zero(t));
        }
        self.certify_classified(guards, &c, trial)
    }

    /// The unguarded edge of failing triangle t to add: the fewest zero triangles after,
    /// ties to `repair_edges`' order.
    fn repair(&mut self, t: usize, guards: &[[usize; 2]]) -> Result<[usize; 2], PlanError> {
        let edges = repair_edges(self.poly, self.tri, t, guards);
        let mut best: Option<([usize; 2], usize)> = None;
        for e in edges {
            let mut g = guards.to_vec();
            g.push(e);
            let z = self.zero(&g)?.len();
            if best.is_none_or(|(_, b)| z < b) {
                best = Some((e, z));
            }
        }
        best.map(|(e, _)| e).ok_or_else(|| {
            PlanError::Internal(format!(
                "triangle {t} fails although every edge of it is guarded"
            ))
        })
    }

    /// Repair until TRACKED: each round makes a failing triangle safe for good (at most one
    /// round per triangle). `first` is the outcome for `guards` when already known.
    fn repair_until_tracked(
        &mut self,
        mut guards: Vec<[usize; 2]>,
        mut first: Option<Outcome>,
    ) -> Result<(Vec<[usize; 2]>, usize), PlanError> {
        let mut added = 0;
        for _ in 0..=self.tri.triangles().len() {
            let outcome = match first.take() {
                Some(o) => o,
                None => self.check(&guards, false)?,
            };
            match outcome {
                Outcome::Tracked => return Ok((guards, added)),
                Outcome::OverBudget => {
                    return Err(PlanError::Internal(
                        "an uncapped verdict reported a precision cap".into(),
                    ))
                }
                Outcome::Zero(t) | Outcome::Fails(t) | Outcome::Refused(t) => {
                    let e = self.repair(t, &guards)?;
                    guards.push(e);
                    added += 1;
                }
            }
        }
        Err(PlanError::Internal(
            "the repair loop made more rounds than there are triangles".into(),
        ))
    }

    /// Drop each guard, newest first, whose removal keeps the deployment complete and
    /// TRACKED; a refused verdict keeps the guard (its removal is not proven harmless).
    fn prune(
        &mut self,
        mut guards: Vec<[usize; 2]>,
    ) -> Result<(Vec<[usize; 2]>, usize), PlanError> {
        let mut pruned = 0;
        for k in (0..guards.len()).rev() {
            if guards.len() <= 1 {
                break;
            }
            let mut trial = guards.clone();
            trial.remove(k);
            if !crate::guards::deploy::uncovered(self.tri, &trial).is_empty() {
                continue;
            }
            if let Outcome::Tracked = self.check(&trial, true)? {
                guards = trial;
                pruned += 1;
            }
        }
        Ok((guards, pruned))
    }

    /// The verdict on a classified deployment. A `trial` (pruning, merging, the exhaustive
    /// search: a deployment the plan can do without) has every sign decision capped at
    /// `TRIAL_BITS`; beyond it the trial is `OverBudget`, not proven either way. A zero
    /// proved by a separation bound can take a minute, and rejecting a trial costs nothing.
    fn certify_classified(
        &mut self,
        guards: &[[usize; 2]],
        c: &Classification,
        trial: bool,
    ) -> Result<Outcome, PlanError> {
        let o = &self.opts;
        let s = match Strategy::new(self.poly, self.tri, c, &o.ratio, o.metric, o.type2) {
            Ok(s) => s,
            // A type-2 B_t this version does not build: like a refused triangle, made safe
            // by a repair (then it has no B_t), or a trial not proven.
            Err(StrategyError::Type2Unsupported { triangle, .. }) => {
                self.refused += 1;
                return Ok(Outcome::Refused(triangle));
            }
            Err(e) => return Err(e.into()),
        };
        use crate::verify::partition::PartitionError as P;
        // The failing triangle of the verdict for the plan's intruders (p*'s).
        let k = o.intruders.max(1);
        let starts: Vec<QPoint> = self.start.into_iter().cloned().collect();
        let decide = || -> Result<Option<usize>, VerdictError> {
            if k == 1 {
                let v = crate::verify::verdict::certify(&s, self.tri, self.start)?;
                Ok(v.counterexample.map(|ce| ce.triangle))
            } else {
                let v = crate::verify::multi::certify_k(&s, self.tri, &starts, k)?;
                Ok(v.counterexample.map(|ce| ce.triangle))
            }
        };
        let v = if trial {
            crate::exact::real::Real::within_budget(TRIAL_BITS, decide)
        } else {
            Ok(decide())
        };
        self.calls += 1;
        (self.on_call)(self.calls, guards.len());
        let Ok(v) = v else {
            self.over_budget += 1;
            return Ok(Outcome::OverBudget);
        };
        match v {
            Ok(v) => Ok(match v {
                None => Outcome::Tracked,
                Some(t) => Outcome::Fails(t),
            }),
            // A refused triangle: making it safe (a guard on one of its edges) removes it
            // from the partition, so the planner can go on; the final plan is still decided
            // by a full verdict.
            Err(VerdictError::Partition(
                P::NearlyCoincident { triangle }
                | P::TooThin { triangle }
                | P::Unsupported { triangle },
            )) => {
                self.refused += 1;
                Ok(Outcome::Refused(triangle))
            }
            Err(e) => Err(e.into()),
        }
    }
}

/// The edges of triangle t not yet guarded, best first: edges shared with another triangle
/// (a diagonal puts both in A(i)), then the shorter (a short guard has a small d_M).
fn repair_edges(
    poly: &Polygon,
    tri: &Triangulation,
    t: usize,
    guards: &[[usize; 2]],
) -> Vec<[usize; 2]> {
    let Some(tv) = tri.triangles().get(t) else {
        return Vec::new();
    };
    let mut edges: Vec<[usize; 2]> = (0..3)
        .map(|k| {
            let (a, b) = (tv[k] as usize, tv[(k + 1) % 3] as usize);
            [a.min(b), a.max(b)]
        })
        .filter(|e| {
            !guards
                .iter()
                .any(|g| (g[0].min(g[1]), g[0].max(g[1])) == (e[0], e[1]))
        })
        .collect();
    let shared = |e: &[usize; 2]| {
        tri.triangles()
            .iter()
            .filter(|w| w.contains(&(e[0] as u32)) && w.contains(&(e[1] as u32)))
            .count()
            > 1
    };
    let len2 = |e: &[usize; 2]| {
        let (p, q) = (poly.point(e[0]), poly.point(e[1]));
        let d = [&q[0] - &p[0], &q[1] - &p[1]];
        &d[0] * &d[0] + &d[1] * &d[1]
    };
    edges.sort_by(|x, y| shared(y).cmp(&shared(x)).then(len2(x).cmp(&len2(y))));
    edges
}

/// Classifications the swap search of the start (`steer::steer`) may spend.
pub const STEER_CLASSIFICATIONS: usize = 2_000;
/// Classifications the combinatorial shrinking (`steer::reduce`) may spend.
pub const REDUCE_CLASSIFICATIONS: usize = 5_000;
/// Bits of precision a trial verdict may spend on any one sign (`Real::within_budget`).
pub const TRIAL_BITS: u64 = 1 << 13;
/// Verdicts spent, in all, on merges after pruning.
pub const MERGE_VERDICTS: usize = 16;
/// Verdicts spent, in all, on the exhaustive search below the heuristic count.
pub const EXHAUSTIVE_VERDICTS: usize = 64;
/// Sizes with more edge subsets than this are not searched exhaustively.
pub const EXHAUSTIVE_SUBSETS: u128 = 20_000;

/// Every edge of the triangulation (polygon edges and diagonals), smaller index first, sorted.
pub fn all_edges(tri: &Triangulation) -> Vec<[usize; 2]> {
    let mut out: Vec<[usize; 2]> = Vec::new();
    for t in tri.triangles() {
        for k in 0..3 {
            let (a, b) = (t[k] as usize, t[(k + 1) % 3] as usize);
            out.push([a.min(b), a.max(b)]);
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

pub(crate) fn binomial(n: usize, k: usize) -> u128 {
    let k = k.min(n.saturating_sub(k));
    (0..k).fold(1u128, |acc, i| {
        acc.saturating_mul((n - i) as u128) / (i as u128 + 1)
    })
}

/// The k-subsets of 0..n in lexicographic order (lazily).
pub(crate) fn combinations(n: usize, k: usize) -> impl Iterator<Item = Vec<usize>> {
    let mut cur: Option<Vec<usize>> = (k <= n).then(|| (0..k).collect());
    std::iter::from_fn(move || {
        let out = cur.clone()?;
        // Advance: the rightmost index that can move right, then reset those after it.
        let next = (0..k).rev().find(|&i| out[i] < n - k + i).map(|i| {
            let mut c = out.clone();
            c[i] += 1;
            for j in i + 1..k {
                c[j] = c[j - 1] + 1;
            }
            c
        });
        cur = next;
        Some(out)
    })
}

/// A certified plan at `opts.ratio`. `on_call(k, guards)` is told of each verdict.
pub fn plan(
    poly: &Polygon,
    tri: &Triangulation,
    start: Option<&QPoint>,
    opts: &PlanOptions,
    on_call: &mut dyn FnMut(usize, usize),
) -> Result<Plan, PlanError> {
    let minimum = crate::guards::deploy::minimum(poly, tri)?;
    let lower_bound = minimum.guards.len();
    let mut p = Planner {
        poly,
        tri,
        start,
        opts,
        calls: 0,
        classifications: 0,
        zero_decided: 0,
        refused: 0,
        over_budget: 0,
        on_call,
    };
    // The DP minimum's own verdict (a zero triangle decides it without one).
    let minimum_zero = p.zero(&minimum.guards)?.len();
    let mut first = Some(p.check(&minimum.guards, false)?);
    let minimum_tracked = matches!(first, Some(Outcome::Tracked));
    let steered = if minimum_tracked {
        None
    } else {
        let s = crate::guards::steer::steer_k(
            poly,
            tri,
            &minimum.guards,
            STEER_CLASSIFICATIONS,
            opts.intruders.max(1),
        )?;
        p.classifications += s.classifications;
        Some(s)
    };
    let mut guards = steered
        .as_ref()
        .map_or_else(|| minimum.guards.clone(), |s| s.guards.clone());
    let steered_zero = steered.as_ref().map_or(minimum_zero, |s| s.zero_after);
    if guards != minimum.guards {
        first = None; // the steered start needs its own verdict
    }
    let mut steered_tracked = minimum_tracked;
    let mut added = 0;
    let mut merged = 0;
    if steered_zero > 0 {
        // No verdict can pass yet: make every zero triangle safe, then shrink the result
        // while it stays complete and zero-free (combinatorial, no verdicts).
        let limit = tri.triangles().len();
        for _ in 0..=limit {
            let Some(&t) = p.zero(&guards)?.first() else {
                break;
            };
            let e = p.repair(t, &guards)?;
            guards.push(e);
            added += 1;
            p.zero_decided += 1;
        }
        let r = crate::guards::steer::reduce_k(
            poly,
            tri,
            &guards,
            REDUCE_CLASSIFICATIONS,
            opts.intruders.max(1),
        )?;
        p.classifications += r.classifications;
        merged = r.removed;
        guards = r.guards;
    } else if first.is_none() {
        let o = p.check(&guards, false)?;
        steered_tracked = matches!(o, Outcome::Tracked);
        first = Some(o);
    }
    let (tracked, more) = p.repair_until_tracked(guards, first)?;
    added += more;
    let (mut guards, fewer) = p.prune(tracked)?;
    let mut pruned = merged + fewer;
    // Merges under verdicts: a complete, zero-free deployment one guard smaller (two guards
    // replaced by one edge), kept when TRACKED, within a budget of verdicts.
    let mut merge_budget = MERGE_VERDICTS;
    while merge_budget > 0 && guards.len() > lower_bound {
        let mut found = None;
        crate::guards::steer::for_each_smaller(tri, &guards, &mut |trial| {
            if merge_budget == 0 {
                return Ok(true);
            }
            let c = p.classify(trial)?;
            if !p.zero_of(&c).is_empty() {
                return Ok(false);
            }
            merge_budget -= 1;
            if let Outcome::Tracked = p.certify_classified(trial, &c, true)? {
                found = Some(trial.to_vec());
                return Ok(true);
            }
            Ok::<bool, PlanError>(false)
        })?;
        match found {
            Some(f) => {
                guards = f;
                pruned += 1;
            }
            None => break,
        }
    }
    // Small scenes: search every complete deployment of fewer guards, smallest first;
    // exhausting all sizes below the count proves the plan optimal. A zero triangle rejects
    // a candidate exactly (it fails at every ratio), without spending the verdict budget.
    let mut optimal = guards.len() == lower_bound;
    let all = all_edges(tri);
    let mut budget = EXHAUSTIVE_VERDICTS;
    'sizes: for k in lower_bound..guards.len() {
        if binomial(all.len(), k) > EXHAUSTIVE_SUBSETS {
            break;
        }
        let mut found = None;
        let mut exhausted = true;
        for combo in combinations(all.len(), k) {
            let trial: Vec<[usize; 2]> = combo.iter().map(|&i| all[i]).collect();
            if !crate::guards::deploy::uncovered(tri, &trial).is_empty() {
                continue;
            }
            let c = p.classify(&trial)?;
            if !p.zero_of(&c).is_empty() {
                p.zero_decided += 1;
                continue;
            }
            if budget == 0 {
                exhausted = false;
                break;
            }
            budget -= 1;
            match p.certify_classified(&trial, &c, true)? {
                Outcome::Tracked => {
                    found = Some(trial);
                    break;
                }
                // Not decided: this size can no longer be proven exhausted.
                Outcome::Refused(_) | Outcome::OverBudget => exhausted = false,
                Outcome::Zero(_) | Outcome::Fails(_) => {}
            }
        }
        if let Some(f) = found {
            guards = f;
            optimal = true; // every smaller size was exhausted before this one
            break 'sizes;
        }
        if !exhausted {
            break;
        }
        if k + 1 == guards.len() {
            optimal = true; // no smaller complete deployment tracks
        }
    }
    if let Some(m) = opts.max_guards {
        if guards.len() > m {
            return Err(PlanError::TooManyGuards {
                limit: m,
                count: guards.len(),
            });
        }
    }
    Ok(Plan {
        guards,
        optimal,
        lower_bound,
        certify_calls: p.calls,
        minimum_tracked,
        minimum_zero,
        steered_zero,
        steered_tracked,
        added,
        pruned,
        zero_decided: p.zero_decided,
        classifications: p.classifications,
        refused: p.refused,
        over_budget: p.over_budget,
    })
}

//! Deployment planning (issue 8, part 1): a deployment that `certify` proves TRACKED at a
//! requested ratio, with few guards. What is certified is the final verdict; the count is a
//! heuristic (`proofs/plan.md`).
//!
//! 1. Start from the exact minimum complete deployment (its size is the lower bound reported:
//!    no complete deployment is smaller, trackable or not).
//! 2. Repair, guided by counterexamples: certify; put a guard on an edge of p*'s triangle t,
//!    which puts t in that guard's A(i), covered whatever the law does. The triangle stays
//!    safe under every later addition, so at most one repair per triangle: the loop ends,
//!    at worst with every triangle in some A(i), which tracks at every ratio.
//! 3. Prune: drop each guard (newest first) whose removal keeps the deployment complete and
//!    TRACKED, by a fresh verdict each time.
//! 4. Small scenes: every complete deployment with fewer guards, smallest first, within a
//!    budget of verdicts (`EXHAUSTIVE_VERDICTS`); exhausting every smaller size proves the
//!    plan optimal (`Plan::optimal`).

use crate::classify::Classification;
use crate::deploy::{Deployment, Source};
use crate::exact::Rational;
use crate::geodesic::Metric;
use crate::geom::curve::QPoint;
use crate::geom::{Polygon, Triangulation};
use crate::strategy::{Strategy, StrategyError, Type2};
use crate::verdict::VerdictError;

#[derive(Clone, Debug)]
pub struct PlanOptions {
    pub ratio: Rational,
    pub metric: Metric,
    pub type2: Type2,
    /// Refuse plans with more guards than this (a limit, exit status 3).
    pub max_guards: Option<usize>,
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
    /// Whether the minimum deployment itself was already TRACKED.
    pub minimum_tracked: bool,
    /// Guards added by repairs, and removed by pruning.
    pub added: usize,
    pub pruned: usize,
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
    #[error("internal: {0}")]
    Internal(String),
}

struct Planner<'a> {
    poly: &'a Polygon,
    tri: &'a Triangulation,
    start: Option<&'a QPoint>,
    opts: &'a PlanOptions,
    calls: usize,
    on_call: &'a mut dyn FnMut(usize, usize),
}

/// The verdict on a deployment: tracked, p*'s triangle, or a triangle whose cells this
/// version refused to build (a limit).
enum Outcome {
    Tracked,
    Fails(usize),
    Refused(usize),
}

impl Planner<'_> {
    fn classify(&self, guards: &[[usize; 2]]) -> Result<Classification, PlanError> {
        let d = Deployment {
            guards: guards.to_vec(),
            source: Source::Given,
        };
        Ok(crate::classify::classify(self.poly, self.tri, &d)?)
    }

    fn certify(&mut self, guards: &[[usize; 2]]) -> Result<Outcome, PlanError> {
        let c = self.classify(guards)?;
        let o = &self.opts;
        let s = Strategy::new(self.poly, self.tri, &c, &o.ratio, o.metric, o.type2)?;
        use crate::partition::PartitionError as P;
        let v = crate::verdict::certify(&s, self.tri, self.start);
        self.calls += 1;
        (self.on_call)(self.calls, guards.len());
        match v {
            Ok(v) => Ok(match v.counterexample {
                None => Outcome::Tracked,
                Some(ce) => Outcome::Fails(ce.triangle),
            }),
            // A refused triangle: making it safe (a guard on one of its edges) removes it
            // from the partition, so the planner can go on; the final plan is still decided
            // by a full verdict.
            Err(VerdictError::Partition(
                P::NearlyCoincident { triangle }
                | P::TooThin { triangle }
                | P::Unsupported { triangle },
            )) => Ok(Outcome::Refused(triangle)),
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

/// Verdicts spent, in all, on the exhaustive search below the heuristic count.
pub const EXHAUSTIVE_VERDICTS: usize = 64;
/// Sizes with more edge subsets than this are not searched exhaustively.
pub const EXHAUSTIVE_SUBSETS: u128 = 20_000;

/// Every edge of the triangulation (polygon edges and diagonals), smaller index first, sorted.
pub(crate) fn all_edges(tri: &Triangulation) -> Vec<[usize; 2]> {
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
    let minimum = crate::deploy::minimum(poly, tri)?;
    let lower_bound = minimum.guards.len();
    let mut p = Planner {
        poly,
        tri,
        start,
        opts,
        calls: 0,
        on_call,
    };
    let mut guards = minimum.guards.clone();
    let mut added = 0;
    let mut minimum_tracked = false;
    // Repair: each round makes p*'s triangle safe for good.
    let limit = tri.triangles().len() + 1;
    for round in 0..=limit {
        match p.certify(&guards)? {
            Outcome::Tracked => {
                minimum_tracked = round == 0;
                break;
            }
            Outcome::Fails(t) | Outcome::Refused(t) => {
                let Some(e) = repair_edges(poly, tri, t, &guards).into_iter().next() else {
                    return Err(PlanError::Internal(format!(
                        "triangle {t} fails although every edge of it is guarded"
                    )));
                };
                guards.push(e);
                added += 1;
            }
        }
        if round == limit {
            return Err(PlanError::Internal(
                "the repair loop made more rounds than there are triangles".into(),
            ));
        }
    }
    // Prune, newest first: keep a removal only if complete and still tracked.
    let mut pruned = 0;
    let mut k = guards.len();
    while k > 0 {
        k -= 1;
        if guards.len() <= 1 {
            break;
        }
        let mut trial = guards.clone();
        trial.remove(k);
        if !crate::deploy::uncovered(tri, &trial).is_empty() {
            continue;
        }
        // A refused verdict keeps the guard (its removal is not proven harmless).
        if let Outcome::Tracked = p.certify(&trial)? {
            guards = trial;
            pruned += 1;
        }
    }
    // Small scenes: search every complete deployment of fewer guards, smallest first, within
    // a budget of verdicts; exhausting all sizes below the count proves the plan optimal.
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
            if !crate::deploy::uncovered(tri, &trial).is_empty() {
                continue;
            }
            if budget == 0 {
                exhausted = false;
                break;
            }
            budget -= 1;
            if let Outcome::Tracked = p.certify(&trial)? {
                found = Some(trial);
                break;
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
        added,
        pruned,
    })
}

//! The maximum speed ratio r_max (SPEC §8, issue 7): a certified bracket [lo, hi] (tracking
//! proven at lo by a full exact verdict, a re-checked counterexample at hi), or `zero` / `infinite`
//! decided exactly.
//!
//! The verdict is monotone in r and tracking holds at r_max itself (`proofs/monotonicity.md`),
//! so every decision splits the unknown part of a totally ordered line. The search is cheap in
//! decisions because most thresholds are known in closed form before any decision is made:
//!
//! - `0`: a combinatorial test per triangle face ([`zero_face`]) proves that some triangle is
//!   uncovered at every r > 0; one verdict at a small ratio (1/100) cross-checks it
//!   (`proofs/monotonicity.md` §4).
//! - `+∞`: one verdict at a rational r_inf > (perimeter / 2) / (shortest guard), beyond which
//!   every guard's at-sets no longer change (`proofs/monotonicity.md` §5), skipped when a
//!   combinatorial test ([`covered_beyond_r_inf`]) already shows a triangle uncovered there.
//! - candidates: for a triangle whose only possible coverers stand at rest (types 1 and 3),
//!   its failure threshold r*_t is `dist(t, D_k^α) / l_k` (one coverer, exact) or at least
//!   `dist(D_a^α, D_b^α) / (l_a + l_b)` (two coverers, the paper's r_{a,b}). These K1 numbers
//!   are located exactly, and the verdict is asked just below and just above each, in binary
//!   search order. A candidate that is r_max closes the bracket in two decisions.
//! - bisection on simple rationals covers whatever the candidates leave open (type-2
//!   thresholds, quartic minimax points).

use crate::exact::rational::to_f64_approx;
use crate::exact::{Positive, Rational, Sign, SqrtSum};
use crate::geodesic::{Metric, SetDistance};
use crate::geom::curve::QPoint;
use crate::geom::{Polygon, Triangulation};
use crate::guards::classify::Classification;
use crate::law::strategy::{Strategy, StrategyError, Type2};
use crate::verify::multi::MultiCounterexample;
use crate::verify::verdict::{Counterexample, VerdictError};
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::time::Instant;

/// What the search is asked for.
#[derive(Clone, Debug)]
pub struct RmaxOptions {
    /// Relative width of the bracket: hi − lo <= width · lo, or hi <= width near 0.
    pub width: Rational,
    pub metric: Metric,
    pub type2: Type2,
    /// Most exact verdicts spent; the bracket reached so far is returned beyond it.
    pub max_decisions: usize,
    /// How many intruders (1: the single-intruder verdict; k >= 2: `verify::multi`).
    pub intruders: usize,
}

/// One exact verdict of the search.
#[derive(Clone, Debug)]
pub struct Decision {
    pub ratio: Rational,
    pub tracked: bool,
    pub millis: f64,
    /// Why this ratio was asked (`infinity`, `zero`, `candidate`, `bisection`, `root guess`).
    pub why: &'static str,
}

/// The answer.
#[derive(Clone, Debug)]
pub enum Rmax {
    /// Tracking fails at every r > 0: triangle `triangle` is uncovered near `face` at every
    /// ratio (decided combinatorially), confirmed by a counterexample at `witness_ratio`.
    Zero { triangle: usize, face: Face },
    /// Tracking holds at every r (decided by one verdict at `at`).
    Infinite { at: Rational },
    /// Tracking proven at lo (lo = 0 when no positive ratio was proven), a counterexample at
    /// hi.
    Bracket { lo: Rational, hi: Rational },
}

/// A face of a triangle, by the triangle's vertex indices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Face {
    Vertex(usize),
    Edge(usize, usize),
    Interior,
}

/// A closed-form threshold of one triangle.
#[derive(Clone, Debug)]
pub struct Threshold {
    pub triangle: usize,
    /// The guards whose rest the triangle depends on (one or two).
    pub guards: Vec<usize>,
    pub value: SqrtSum,
    /// One guard: r*_t exactly. Two: a lower bound on r*_t (exact iff the split point of the
    /// connecting geodesic lies in t).
    pub exact: bool,
}

/// The paper's closed forms, reported as what they are.
#[derive(Clone, Debug, Default)]
pub struct PaperForms {
    /// r' = min over two-sided type-1 guards of dist(D^ρ, D^α)/l: an upper bound on r_max.
    /// Per guard: (guard, value).
    pub r_prime: Vec<(usize, SqrtSum)>,
    /// The pairwise r_{a,b}: lower bounds on the failure ratio of their triangle.
    pub pairs: Vec<Threshold>,
}

impl PaperForms {
    pub fn r_prime_min(&self) -> Option<&(usize, SqrtSum)> {
        self.r_prime.iter().min_by(|a, b| a.1.cmp(&b.1))
    }
}

/// The full report.
#[derive(Clone, Debug)]
pub struct RmaxReport {
    pub rmax: Rmax,
    pub decisions: Vec<Decision>,
    /// The counterexample at hi (or at the zero witness ratio).
    pub witness: Option<(Rational, Counterexample)>,
    /// For k >= 2 intruders, the k-intruder counterexample at hi instead.
    pub multi_witness: Option<(Rational, MultiCounterexample)>,
    /// The verdict is proven monotone in r (`proofs/monotonicity.md`): always for one
    /// intruder; for k >= 2 when no guard is of type 2 (`proofs/multi-intruder.md` §5). When
    /// not, `Bracket` is a transition (tracked at lo, escapes at hi), not a bracket of r_max.
    pub monotone: bool,
    /// The ratio beyond which nothing changes.
    pub r_inf: Rational,
    /// Closed-form thresholds of single-coverer triangles (exact r*_t).
    pub singles: Vec<Threshold>,
    pub paper: PaperForms,
    /// Whether the requested width was reached within `max_decisions`.
    pub width_reached: bool,
    /// Cross-check verdicts refused as limits (zero answers only; the face test decides).
    pub refused: usize,
}

impl RmaxError {
    /// A refusal of this version (exit status 3), not a bug.
    pub fn is_limit(&self) -> bool {
        use crate::verify::partition::PartitionError as P;
        matches!(
            self,
            RmaxError::Strategy(StrategyError::Type2Unsupported { .. })
                | RmaxError::Verdict(VerdictError::Partition(
                    P::Unsupported { .. }
                        | P::TooThin { .. }
                        | P::Incomplete
                        | P::NearlyCoincident { .. }
                ))
        )
    }
}

#[derive(Debug, thiserror::Error)]
pub enum RmaxError {
    #[error(transparent)]
    Strategy(#[from] StrategyError),
    #[error(transparent)]
    Verdict(#[from] VerdictError),
    #[error("the width must be a rational in (0, 1), got {0}")]
    Width(String),
}

fn q(n: i64) -> Rational {
    Rational::from_integer(n.into())
}

/// A rational r_inf with r_inf · l > diam(P) for every guard length l: the geodesic diameter
/// is at most half the perimeter (it is attained at two vertices, joined along the boundary
/// both ways), and |dx| + |dy| >= |e| >= max(|dx|, |dy|) bound lengths rationally.
pub fn r_infinity(poly: &Polygon, c: &Classification) -> Rational {
    let n = poly.n();
    let pts: Vec<QPoint> = (0..n).map(|i| poly.point(i)).collect();
    let l1 = |a: &QPoint, b: &QPoint| (&a[0] - &b[0]).abs() + (&a[1] - &b[1]).abs();
    let linf = |a: &QPoint, b: &QPoint| {
        let (x, y) = ((&a[0] - &b[0]).abs(), (&a[1] - &b[1]).abs());
        if x > y {
            x
        } else {
            y
        }
    };
    let half_perimeter =
        (0..n).fold(Rational::zero(), |s, i| s + l1(&pts[i], &pts[(i + 1) % n])) / q(2);
    let shortest = c
        .guards
        .iter()
        .filter(|g| g.active.is_some())
        .map(|g| linf(&pts[g.segment[0]], &pts[g.segment[1]]))
        .min();
    match shortest {
        Some(l) if l > Rational::zero() => (half_perimeter / l).floor() + q(1),
        _ => q(1),
    }
}

/// What the combinatorial tests need of a guard, read from the classification alone: its
/// segment, type, rest and active endpoints, and D^α's triangles (P_R for types 1 and 3, which
/// do not depend on r; a type-2 guard's B_t do, and triangles it covers are not judged).
#[derive(Clone, Debug)]
pub struct Coverer {
    pub segment: [usize; 2],
    pub gtype: u8,
    pub rest: usize,
    pub active: Option<usize>,
    /// D^α's triangles, sorted (types 1 and 3).
    pub demand: Vec<usize>,
}

pub fn coverers(c: &Classification) -> Vec<Coverer> {
    c.guards
        .iter()
        .map(|g| {
            let mut demand = match g.active {
                Some(alpha) => g.p_r[usize::from(g.segment[1] == alpha)].clone(),
                None => Vec::new(),
            };
            demand.sort_unstable();
            demand.dedup();
            Coverer {
                segment: g.segment,
                gtype: g.gtype,
                rest: g.rest,
                active: g.active,
                demand,
            }
        })
        .collect()
}

/// The guards with an endpoint at a vertex of t (the only ones that can cover it), or `None`
/// when one of them is of type 2.
fn judged_coverers(g: &[Coverer], tv: [usize; 3]) -> Option<Vec<usize>> {
    let ks: Vec<usize> = (0..g.len())
        .filter(|&k| g[k].segment.iter().any(|v| tv.contains(v)))
        .collect();
    (!ks.iter().any(|&k| g[k].gtype == 2)).then_some(ks)
}

/// Is triangle t uncovered near one of its faces at every small r > 0? For q in int t close
/// to a face f, as r -> 0: a static guard stands at rest; a guard with t in D_k^α stands at
/// α; a guard whose D_k^α touches f but not t is moving (q is within r·l_k of D_k^α, outside
/// it); any other guard stands at rest. A guard covers t when it stands at a vertex of t, or
/// anywhere on h_k when h_k is an edge of t. If no guard covers t for some face, U(r) is
/// non-empty at every r > 0 (`proofs/monotonicity.md` §4). Triangles with a type-2 coverer
/// are not judged here (their B_t depend on r).
pub fn zero_face(g: &[Coverer], tri: &Triangulation, t: usize) -> Option<Face> {
    let tv = tri.triangles().get(t)?.map(|v| v as usize);
    let has = |v: usize| tv.contains(&v);
    let ks = judged_coverers(g, tv)?;
    let touches = |k: usize, f: &Face| -> bool {
        g[k].demand.iter().any(|&d| {
            let dv = tri.triangles()[d].map(|v| v as usize);
            match f {
                Face::Vertex(v) => dv.contains(v),
                Face::Edge(a, b) => dv.contains(a) && dv.contains(b),
                Face::Interior => d == t,
            }
        })
    };
    let faces = [
        Face::Interior,
        Face::Edge(tv[0], tv[1]),
        Face::Edge(tv[1], tv[2]),
        Face::Edge(tv[2], tv[0]),
        Face::Vertex(tv[0]),
        Face::Vertex(tv[1]),
        Face::Vertex(tv[2]),
    ];
    faces.into_iter().find(|f| {
        !ks.iter().any(|&k| {
            let c = &g[k];
            let [a, b] = c.segment;
            if has(a) && has(b) {
                return true; // on h_k, an edge of t: covered wherever the guard stands
            }
            let at = match c.active {
                None => c.rest,
                Some(alpha) if c.demand.binary_search(&t).is_ok() => alpha,
                Some(_) if touches(k, f) => return false, // moving
                Some(_) => c.rest,
            };
            has(at)
        })
    })
}

/// [`zero_face`] for k intruders (`proofs/multi-intruder.md` §6): is triangle t uncovered at
/// every r > 0 with k intruders? One intruder in t° near a vertex v of t, and up to k − 1
/// helpers each in the interior of a triangle t' near one of its vertices w: near w a helper
/// pulls off rest every guard whose D^α holds w (δ → 0), and it holds at α exactly the
/// guards with t' ⊆ D^α; the intruder in t holds those with t ⊆ D^α and pulls those whose
/// D^α holds v or t. t is uncovered when no coverer with its active endpoint at t is held
/// and every coverer with its rest endpoint at t is pulled. Near-vertex positions give the
/// most pulls for the same holds, so they are the only ones tried. Returns the vertex of t.
/// Triangles with a type-2 coverer are not judged (their B_t depend on r); k = 1 is
/// [`zero_face`].
pub fn zero_face_k(g: &[Coverer], tri: &Triangulation, t: usize, k: usize) -> Option<Face> {
    if k <= 1 {
        return zero_face(g, tri, t);
    }
    let tris = tri.triangles();
    let tv = tris.get(t)?.map(|v| v as usize);
    let has = |v: usize| tv.contains(&v);
    let ks = judged_coverers(g, tv)?;
    let (mut act, mut rest) = (Vec::new(), Vec::new());
    for &c in &ks {
        let [a, b] = g[c].segment;
        if has(a) && has(b) {
            return None; // on h_c, an edge of t
        }
        match g[c].active {
            None if has(g[c].rest) => return None, // static at a vertex of t
            None => {}
            Some(alpha) if has(alpha) => act.push(c),
            Some(_) => rest.push(c),
        }
    }
    if rest.len() > 64 {
        return None;
    }
    let in_demand = |c: usize, s: usize| g[c].demand.binary_search(&s).is_ok();
    // Per rest coverer, the vertices its D^α holds.
    let holds_vertex: Vec<Vec<bool>> = rest
        .iter()
        .map(|&c| {
            let mut v = vec![false; tri.n()];
            for &d in &g[c].demand {
                for &x in &tris[d] {
                    v[x as usize] = true;
                }
            }
            v
        })
        .collect();
    let pulls = |s: usize, w: usize| -> u64 {
        rest.iter().enumerate().fold(0u64, |m, (b, &c)| {
            if holds_vertex[b][w] || in_demand(c, s) {
                m | 1 << b
            } else {
                m
            }
        })
    };
    let free = |s: usize| act.iter().all(|&c| !in_demand(c, s));
    if !free(t) {
        return None;
    }
    let full: u64 = if rest.len() == 64 {
        u64::MAX
    } else {
        (1u64 << rest.len()) - 1
    };
    let mut helpers: Vec<u64> = (0..tris.len())
        .filter(|&s| free(s))
        .flat_map(|s| tris[s].map(|w| pulls(s, w as usize)))
        .filter(|&m| m != 0)
        .collect();
    helpers.sort_unstable();
    helpers.dedup();
    for &v in &tv {
        let mut level = vec![pulls(t, v)];
        let mut seen: std::collections::HashSet<u64> = level.iter().copied().collect();
        for _ in 0..k {
            if level.contains(&full) {
                return Some(Face::Vertex(v));
            }
            let mut next = Vec::new();
            for &m in &level {
                for &h in &helpers {
                    if seen.insert(m | h) {
                        next.push(m | h);
                    }
                }
            }
            level = next;
        }
    }
    None
}

/// Is the interior of triangle t covered at every r >= r_inf? There d_M exceeds every
/// geodesic distance in P, so a guard with a non-empty D_k^α is at α on it and moving
/// everywhere else; a guard with D_k^α empty (δ = ∞) and a static one stay at rest. `None`
/// when a type-2 guard covers t.
pub fn covered_beyond_r_inf(g: &[Coverer], tri: &Triangulation, t: usize) -> Option<bool> {
    let tv = tri.triangles().get(t)?.map(|v| v as usize);
    let has = |v: usize| tv.contains(&v);
    let ks = judged_coverers(g, tv)?;
    Some(ks.iter().any(|&k| {
        let c = &g[k];
        let [a, b] = c.segment;
        (has(a) && has(b))
            || match c.active {
                None => has(c.rest),
                Some(_) if c.demand.is_empty() => has(c.rest),
                Some(alpha) => c.demand.binary_search(&t).is_ok() && has(alpha),
            }
    }))
}

/// 1 / (√A + √B) · x for rationals A, B > 0, in K1: (√A − √B)/(A − B) with A > B (the
/// expression is symmetric, so the larger is taken first), or √A/(2A) when A = B.
fn over_sum_of_roots(x: &SqrtSum, a: &Positive, b: &Positive) -> SqrtSum {
    let (big, small) = if a >= b { (a, b) } else { (b, a) };
    match Positive::new(big.get() - small.get()) {
        Some(gap) => (x * &(&big.sqrt() - &small.sqrt())).div_positive(&gap),
        // A = B: √A/(2A) = (x/√A)/2.
        None => over_root(x, a).mul_rational(&Rational::new(1.into(), 2.into())),
    }
}

/// x / √A in K1 (x·√A / A).
fn over_root(x: &SqrtSum, a: &Positive) -> SqrtSum {
    (x * &a.sqrt()).div_positive(a)
}

/// The closed-form thresholds of triangles whose interior points can be covered only by
/// type-1/3 guards standing at rest: one such guard (exact r*_t), two (the pairwise lower
/// bound). Read from the law at r_inf, whose fields are not cut by any radius bound there.
pub fn thresholds(s: &Strategy, tri: &Triangulation) -> (Vec<Threshold>, Vec<Threshold>) {
    let mut singles = Vec::new();
    let mut pairs = Vec::new();
    let mut pair_seen: std::collections::BTreeMap<(usize, usize), Option<SqrtSum>> =
        std::collections::BTreeMap::new();
    for (t, tv) in tri.triangles().iter().enumerate() {
        let has = |v: usize| tv.contains(&(v as u32));
        let coverers: Vec<usize> = (0..s.guards.len())
            .filter(|&k| s.guards[k].segment.iter().any(|&v| has(v)))
            .collect();
        let mut rest_only = Vec::new();
        let mut simple = true;
        for &k in &coverers {
            let g = &s.guards[k];
            let [a, b] = g.segment;
            let Some(alpha) = g.active else {
                simple &= !has(g.rest); // a static guard on t: always covered
                continue;
            };
            if (has(a) && has(b)) || g.gtype == 2 || g.demand.binary_search(&t).is_ok() {
                simple = false; // always covered, or not in closed form
                continue;
            }
            if has(g.rest) {
                rest_only.push(k);
            } else if !has(alpha) {
                simple = false;
            }
            // A guard covering t only from α covers no interior point (t ⊄ D_k^α).
        }
        if !simple {
            continue;
        }
        match rest_only.as_slice() {
            [k] => {
                let g = &s.guards[*k];
                let Some(f) = g.field() else { continue };
                if let SetDistance::Apart { distance, .. } = f.distance_to_triangles(&[t]) {
                    singles.push(Threshold {
                        triangle: t,
                        guards: vec![*k],
                        value: over_root(&distance, &g.length2),
                        exact: true,
                    });
                }
            }
            [a, b] => {
                let key = (*a, *b);
                let v = pair_seen
                    .entry(key)
                    .or_insert_with(|| {
                        let (ga, gb) = (&s.guards[*a], &s.guards[*b]);
                        match ga.field()?.distance_to_triangles(&gb.demand) {
                            SetDistance::Apart { distance, .. } => {
                                Some(over_sum_of_roots(&distance, &ga.length2, &gb.length2))
                            }
                            _ => None,
                        }
                    })
                    .clone();
                if let Some(v) = v {
                    pairs.push(Threshold {
                        triangle: t,
                        guards: vec![*a, *b],
                        value: v,
                        exact: false,
                    });
                }
            }
            _ => {}
        }
    }
    (singles, pairs)
}

/// r' per two-sided type-1 guard: dist(D^ρ, D^α) / l (the rest check at r_inf).
pub fn r_prime(s: &Strategy) -> Vec<(usize, SqrtSum)> {
    let mut out = Vec::new();
    for (i, g) in s.guards.iter().enumerate() {
        if g.gtype != 1 {
            continue;
        }
        let Some(rc) = g.rest_check.checked() else {
            continue; // type 1 has no atoms: its check is always made
        };
        let d = match &rc.distance {
            SetDistance::Apart { distance, .. } => distance.clone(),
            SetDistance::Touching(_) => SqrtSum::zero(),
            _ => continue,
        };
        out.push((i, over_root(&d, &g.length2)));
    }
    out
}

/// Rationals lo < x < hi (lo = x when x is rational) with hi − lo <= w · lo / 2, for x > 0,
/// by exact comparisons: a certified double enclosure, then halving.
pub fn around(x: &SqrtSum, w: &Rational) -> Option<(Rational, Rational)> {
    if x.sign() != Sign::Positive {
        return None;
    }
    let quarter = w / q(4);
    if let Some(r) = x.as_rational() {
        let hi = crate::verify::partition::simplest_between(&r, &(&r * (q(1) + &quarter)))?;
        return Some((r, hi));
    }
    let (lo_f, hi_f) = x.enclose_f64();
    let mut a = crate::exact::rational::from_f64_exact(lo_f)?;
    let mut b = crate::exact::rational::from_f64_exact(hi_f)?;
    let mut guard = 0;
    while &b - &a > &a * &quarter / q(2) {
        let m = (&a + &b) / q(2);
        match x.cmp_rational(&m) {
            Ordering::Greater => a = m,
            _ => b = m,
        }
        guard += 1;
        if guard > 4096 {
            return None;
        }
    }
    let eighth = &quarter / q(2);
    // a < x < b (x irrational); widen by w/8 on each side to land on simple rationals.
    let lo = crate::verify::partition::simplest_between(&(&a * (q(1) - &eighth)), &a)?;
    let hi = crate::verify::partition::simplest_between(&b, &(&b * (q(1) + &eighth)))?;
    (x.cmp_rational(&lo) == Ordering::Greater && x.cmp_rational(&hi) == Ordering::Less)
        .then_some((lo, hi))
}

/// The search state: lo (tracked; 0 = none proven) and hi (escapes).
struct Search<'a> {
    poly: &'a Polygon,
    tri: &'a Triangulation,
    c: &'a Classification,
    start: Option<&'a QPoint>,
    opts: &'a RmaxOptions,
    decisions: Vec<Decision>,
    lo: Rational,
    hi: Rational,
    witness: Option<(Rational, Counterexample)>,
    multi_witness: Option<(Rational, MultiCounterexample)>,
    /// Some decision escaped (hi is a counterexample ratio).
    escaped: bool,
    /// Verdicts refused as limits (only the zero cross-check tolerates them).
    refused: usize,
    on_decision: &'a mut dyn FnMut(&Decision),
}

impl Search<'_> {
    fn decide(&mut self, r: &Rational, why: &'static str) -> Result<bool, RmaxError> {
        self.decide_with_law(r, why).map(|x| x.0)
    }

    /// [`Search::decide`], handing back the law it built.
    fn decide_with_law(
        &mut self,
        r: &Rational,
        why: &'static str,
    ) -> Result<(bool, Strategy), RmaxError> {
        let t0 = Instant::now();
        let s = Strategy::new(
            self.poly,
            self.tri,
            self.c,
            r,
            self.opts.metric,
            self.opts.type2,
        )?;
        // k intruders: the counterexample is a configuration (`verify::multi`).
        let (tracked, ce, multi) = if self.opts.intruders <= 1 {
            let v = crate::verify::verdict::certify(&s, self.tri, self.start)?;
            (v.tracked(), v.counterexample, None)
        } else {
            let starts: Vec<QPoint> = self.start.into_iter().cloned().collect();
            let v = crate::verify::multi::certify_k(&s, self.tri, &starts, self.opts.intruders)?;
            (v.tracked(), None, v.counterexample)
        };
        let d = Decision {
            ratio: r.clone(),
            tracked,
            millis: t0.elapsed().as_secs_f64() * 1e3,
            why,
        };
        (self.on_decision)(&d);
        self.decisions.push(d);
        // Monotone (proofs/monotonicity.md): tracked never above a counterexample ratio, a
        // counterexample never at or below a tracked one. A violation is a bug, not a bracket.
        let seen_escape = self.escaped;
        if (tracked && seen_escape && *r >= self.hi) || (!tracked && *r <= self.lo) {
            return Err(RmaxError::Verdict(VerdictError::Internal(format!(
                "the verdict is not monotone: {} at r = {} against the bracket [{}, {}]",
                if tracked { "tracked" } else { "escapes" },
                crate::exact::rational::format_rational(r),
                crate::exact::rational::format_rational(&self.lo),
                crate::exact::rational::format_rational(&self.hi),
            ))));
        }
        if tracked {
            if *r > self.lo {
                self.lo = r.clone();
            }
        } else if *r < self.hi || !self.escaped {
            self.hi = r.clone();
            self.escaped = true;
            self.witness = ce.map(|ce| (r.clone(), ce));
            self.multi_witness = multi.map(|ce| (r.clone(), ce));
        }
        Ok((tracked, s))
    }

    fn done(&self) -> bool {
        let w = &self.opts.width;
        self.hi <= *w || (self.lo > Rational::zero() && &self.hi - &self.lo <= w * &self.lo)
    }

    fn out_of_budget(&self) -> bool {
        self.decisions.len() >= self.opts.max_decisions
    }

    /// A simple rational s with √s inside a narrow bracket (lo, hi) not yet guessed: the
    /// simplest rational strictly between lo² and hi², once the bracket is within 1/1000 of
    /// lo and s's denominator at most 10⁴ (then s is the simplest by a wide margin: an
    /// interval of relative width 10⁻³ holds few rationals of smaller height). Three guesses
    /// at most, so a search whose r_max is no such root spends at most six extra decisions.
    fn square_guess(&self, guessed: &[Rational]) -> Option<Positive> {
        let (lo, hi) = (&self.lo, &self.hi);
        if guessed.len() >= 3 || lo.is_zero() || !self.escaped || (hi - lo) * q(1000) > *lo {
            return None;
        }
        // s > lo² > 0, so `Positive::new` holds it (a `None` would only skip the guess).
        let s = Positive::new(crate::verify::partition::simplest_between(
            &(lo * lo),
            &(hi * hi),
        )?)?;
        (*s.get().denom() <= 10_000.into() && !guessed.contains(s.get())).then_some(s)
    }

    /// The next bisection point in (lo, hi): a simple rational, geometric when the bracket
    /// spans more than a factor 2, an eighth of hi while nothing is proven. An empty bracket
    /// (lo >= hi, or hi <= 0 with nothing proven) contradicts the search's monotonicity checks
    /// ([`Search::decide_with_law`]): an internal error, not a guess.
    fn midpoint(&self) -> Result<Rational, RmaxError> {
        let (lo, hi) = (&self.lo, &self.hi);
        let simple = |a: Rational, b: Rational| {
            crate::verify::partition::simplest_between(&a, &b).ok_or_else(|| {
                RmaxError::Verdict(VerdictError::Internal(format!(
                    "the r_max bracket [{}, {}] has no interior to bisect",
                    crate::exact::rational::format_rational(lo),
                    crate::exact::rational::format_rational(hi),
                )))
            })
        };
        if lo.is_zero() {
            return simple(hi / q(10), hi / q(6));
        }
        if hi > &(lo * q(2)) {
            let g = (to_f64_approx(lo) * to_f64_approx(hi)).sqrt();
            if let (Some(a), Some(b)) = (
                crate::exact::rational::from_f64_exact(g * 0.9),
                crate::exact::rational::from_f64_exact(g * 1.1),
            ) {
                if &a > lo && &b < hi && a < b {
                    return simple(a, b);
                }
            }
        }
        // The simplest rational in the middle fifth: each step keeps at most 3/5 of the gap.
        let fifth = (hi - lo) * q(2) / q(5);
        simple(lo + &fifth, hi - &fifth)
    }
}

/// r_max for a classified deployment.
pub fn rmax(
    poly: &Polygon,
    tri: &Triangulation,
    c: &Classification,
    start: Option<&QPoint>,
    opts: &RmaxOptions,
    on_decision: &mut dyn FnMut(&Decision),
) -> Result<RmaxReport, RmaxError> {
    if opts.width <= Rational::zero() || opts.width >= Rational::one() {
        return Err(RmaxError::Width(crate::exact::rational::format_rational(
            &opts.width,
        )));
    }
    let r_inf = r_infinity(poly, c);
    let mut search = Search {
        poly,
        tri,
        c,
        start,
        opts,
        decisions: Vec::new(),
        lo: Rational::zero(),
        hi: r_inf.clone(),
        witness: None,
        multi_witness: None,
        escaped: false,
        refused: 0,
        on_decision,
    };
    let k = opts.intruders.max(1);
    let monotone = k == 1 || c.guards.iter().all(|g| g.gtype != 2);
    let finish = |search: Search, rmax: Rmax, singles, paper, width_reached| RmaxReport {
        rmax,
        refused: search.refused,
        decisions: search.decisions,
        witness: search.witness,
        multi_witness: search.multi_witness,
        monotone,
        r_inf: r_inf.clone(),
        singles,
        paper,
        width_reached,
    };
    let g = coverers(c);
    let nt = tri.triangles().len();
    // 0: a face uncovered at every r (combinatorial), cross-checked by one verdict.
    if let Some((t, face)) = (0..nt).find_map(|t| zero_face_k(&g, tri, t, k).map(|f| (t, f))) {
        // The face test is the proof; a verdict at a small ratio whose cells doubles still
        // separate cross-checks it (any r > 0 must escape). A verdict this version refuses
        // (a limit) is tried at the next ratio; if all refuse, the answer stands on the proof.
        let mut law = None;
        for den in [100, 64, 37] {
            let small = Rational::new(1.into(), den.into()).min(&r_inf / q(2));
            match search.decide_with_law(&small, "zero") {
                Ok((true, _)) => {
                    return Err(RmaxError::Verdict(VerdictError::Internal(format!(
                        "triangle {t} is uncovered near {face:?} at every ratio by the face \
                         test, but the verdict at r = {} is tracked",
                        crate::exact::rational::format_rational(&small)
                    ))))
                }
                Ok((false, s)) => {
                    law = Some(s);
                    break;
                }
                Err(e) if e.is_limit() => search.refused += 1,
                Err(e) => return Err(e),
            }
        }
        // The closed forms below the cross-check's ratio (its fields reach no farther).
        let (singles, paper) = match &law {
            Some(law) => {
                let (singles, pairs) = thresholds(law, tri);
                let r_prime = r_prime(law);
                (singles, PaperForms { r_prime, pairs })
            }
            None => (Vec::new(), PaperForms::default()),
        };
        let rmax = Rmax::Zero { triangle: t, face };
        return Ok(finish(search, rmax, singles, paper, true));
    }
    // +∞: refuted combinatorially when some triangle without a type-2 coverer is uncovered
    // beyond r_inf; otherwise decided by the verdict at r_inf.
    // (One intruder only: the test reads the single-intruder law.)
    let refuted = k == 1 && (0..nt).any(|t| covered_beyond_r_inf(&g, tri, t) == Some(false));
    let mut law_inf = None;
    if !refuted {
        let (tracked, s) = search.decide_with_law(&r_inf, "infinity")?;
        if tracked {
            let rmax = Rmax::Infinite { at: r_inf.clone() };
            return Ok(finish(
                search,
                rmax,
                Vec::new(),
                PaperForms::default(),
                true,
            ));
        }
        law_inf = Some(s);
    }
    // A first verdict at 1 (two-sided type-1 guards force r_max <= 1); its law, whose fields
    // reach d_M = l_k, gives every threshold below 1. Above 1, the law at r_inf does.
    let first = if r_inf > q(1) { q(1) } else { &r_inf / q(2) };
    let (tracked, law_first) = search.decide_with_law(&first, "bisection")?;
    let law = match (tracked, law_inf) {
        (false, _) => law_first,
        (true, Some(s)) => s,
        (true, None) => Strategy::new(poly, tri, c, &r_inf, opts.metric, opts.type2)?,
    };
    let (singles, pairs) = thresholds(&law, tri);
    let paper = PaperForms {
        r_prime: r_prime(&law),
        pairs,
    };
    // Candidates, located exactly, in binary-search order.
    let mut cands: Vec<(Rational, Rational)> = singles
        .iter()
        .chain(&paper.pairs)
        .map(|th| &th.value)
        .chain(paper.r_prime.iter().map(|(_, v)| v))
        .filter_map(|v| around(v, &opts.width))
        .collect();
    cands.sort();
    cands.dedup();
    while !search.done() && !search.out_of_budget() {
        let open: Vec<&(Rational, Rational)> = cands
            .iter()
            .filter(|(_, b)| *b > search.lo && *b < search.hi)
            .collect();
        let Some((a, b)) = open.get(open.len() / 2).map(|&x| x.clone()) else {
            break;
        };
        // Below the candidate (unless already proven there), then above it.
        let below = a <= search.lo || search.decide(&a, "candidate")?;
        if below && !search.out_of_budget() {
            search.decide(&b, "candidate")?;
        }
    }
    // Bisection, trying on the way the simplest square root the bracket holds: r_max is often
    // √s for a simple rational s (a distance over a length on a grid, a type-2 threshold),
    // which bisection alone only approaches linearly. Each guess is two ordinary decisions
    // inside the bracket, so a wrong guess still narrows it.
    let mut guessed: Vec<Rational> = Vec::new();
    while !search.done() && !search.out_of_budget() {
        if let Some(s) = search.square_guess(&guessed) {
            guessed.push(s.get().clone());
            if let Some((a, b)) =
                around(&s.sqrt(), &opts.width).filter(|(a, b)| *a > search.lo && *b < search.hi)
            {
                if search.decide(&a, "root guess")? && !search.out_of_budget() {
                    search.decide(&b, "root guess")?;
                }
                continue;
            }
        }
        let m = search.midpoint()?;
        search.decide(&m, "bisection")?;
    }
    let reached = search.done();
    let (lo, hi) = (search.lo.clone(), search.hi.clone());
    Ok(finish(
        search,
        Rmax::Bracket { lo, hi },
        singles,
        paper,
        reached,
    ))
}

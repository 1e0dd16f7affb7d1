//! The exact verdict for k intruders (issue 21; `proofs/multi-intruder.md`).
//!
//! Under the law of `law::multi` a guard's state is the most demanding of the states each
//! intruder alone would give it. An intruder at p in triangle t is uncovered iff every guard
//! with an endpoint e at a vertex of t stands away from e: a guard whose e is v_α must be
//! held by nobody (no intruder in D^α), a guard whose e is v_ρ must be pulled off it by
//! somebody (some intruder within d_M of D^α). So a configuration leaves an intruder
//! uncovered iff there are cells c_1 (in t) and c_2..c_k (anywhere in P) of the
//! single-intruder partition such that no sample holds an α-coverer of t and the samples
//! together pull every ρ-coverer of t. The conditions are open in P^k, so one sample per
//! 2-cell decides (`proofs/multi-intruder.md` §3), and the search is a small exact set cover
//! per triangle over the pull patterns of the distinct modes.
//!
//! The counterexample: the configuration (the uncovered intruder at its cell's sample p*,
//! the helpers at theirs, unused intruders beside p*), each intruder's geodesic from its start,
//! the time the last one arrives (each waits at its end), and the guards there, re-checked by a
//! direct evaluation of the k-intruder law; and the first loss along the paths walked together,
//! from their exact simulation (`law::sim_multi`), which must end in the configuration.

use crate::exact::{Real, SqrtSum, Value};
use crate::geom::curve::{length, QPoint};
use crate::geom::Triangulation;
use crate::law::multi::rank;
use crate::law::strategy::{State, Strategy};
use crate::verify::partition::{partition_with, partition_with_outlines, Curves, Partition};
use crate::verify::reach::{self, Fixpoint};
use crate::verify::verdict::VerdictError;
use std::collections::{HashMap, HashSet};

/// A configuration of k intruders that leaves one uncovered, and how they get there.
#[derive(Clone, Debug)]
pub struct MultiCounterexample {
    /// Which intruder is uncovered (0-based; always 0, the other intruders being its helpers).
    pub uncovered: usize,
    /// p*: the uncovered intruder's point, strictly inside `triangle`, on no deciding curve.
    pub point: QPoint,
    pub triangle: usize,
    /// Per intruder, its start.
    pub starts: Vec<QPoint>,
    /// Per intruder, where it stands in the configuration (a cell sample; `point` for the
    /// uncovered one).
    pub configuration: Vec<QPoint>,
    /// Per intruder, its path: the geodesic from its start (bends at polygon vertices) to
    /// its place in the configuration.
    pub paths: Vec<Vec<QPoint>>,
    /// Per intruder, |path| / r: when it arrives (then it waits).
    pub arrivals: Vec<SqrtSum>,
    /// The latest arrival: from then on the configuration stands and the intruder
    /// `uncovered` is uncovered.
    pub time: SqrtSum,
    /// The first loss of the intruder `uncovered` while all walk their paths together (each
    /// waiting at its end): the infimum of the times it is uncovered, from the exact
    /// simulation of all paths (`law::sim_multi`); at most `time`.
    pub time_lost: Real,
    /// How many other intruders the configuration needs (the fewest the search found for
    /// `triangle`; the remaining ones stand beside p*, changing nothing).
    pub helpers: usize,
    /// The guards with an endpoint at a vertex of `triangle` whose rest endpoint is that
    /// vertex (they must be pulled off it), and per intruder the ones it pulls.
    pub rest_coverers: Vec<usize>,
    pub pulls: Vec<Vec<usize>>,
    /// The guards with their active endpoint at a vertex of `triangle` (nobody may hold them).
    pub active_coverers: Vec<usize>,
    /// The guards in the configuration (the law for k intruders).
    pub states: Vec<State>,
    pub guards: Vec<[Value; 2]>,
}

#[derive(Clone, Debug)]
pub struct MultiVerdict {
    pub intruders: usize,
    /// The single-intruder cells and regions the search combines.
    pub partition: Partition,
    /// Algorithm 1 on the single-intruder region graph (what one intruder alone does).
    pub fixpoint: Fixpoint,
    pub counterexample: Option<MultiCounterexample>,
}

impl MultiVerdict {
    pub fn tracked(&self) -> bool {
        self.counterexample.is_none()
    }
}

/// A set of a triangle's rest coverers (bit b: its b-th), of any size.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct Mask(Vec<u64>);

impl Mask {
    fn empty(n: usize) -> Mask {
        Mask(vec![0; n.div_ceil(64)])
    }
    fn full(n: usize) -> Mask {
        let mut m = Mask::empty(n);
        (0..n).for_each(|b| m.set(b));
        m
    }
    fn set(&mut self, b: usize) {
        self.0[b / 64] |= 1 << (b % 64);
    }
    fn union(&self, o: &Mask) -> Mask {
        Mask(self.0.iter().zip(&o.0).map(|(a, b)| a | b).collect())
    }
}

/// A configuration found by [`find`]: the triangle, the uncovered intruder's cell and the
/// helpers' cells (indices into `Partition::cells`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Found {
    pub triangle: usize,
    pub cell: usize,
    pub helpers: Vec<usize>,
}

/// The coverers of triangle t split by the endpoint at t: (active, rest); `None` when t is
/// covered whatever the intruders do (a guard's segment is an edge of t, or a static guard
/// stands at a vertex of t).
fn coverers(s: &Strategy, tv: [u32; 3]) -> Option<(Vec<usize>, Vec<usize>)> {
    let has = |v: usize| tv.contains(&(v as u32));
    let (mut act, mut rest) = (Vec::new(), Vec::new());
    for (i, g) in s.guards.iter().enumerate() {
        let [a, b] = g.segment;
        match (has(a), has(b)) {
            (true, true) => return None,
            (false, false) => {}
            _ => {
                let e = if has(a) { a } else { b };
                match g.active {
                    None if e == g.rest => return None, // static at a vertex of t
                    None => {}
                    Some(alpha) if e == alpha => act.push(i),
                    Some(_) => rest.push(i),
                }
            }
        }
    }
    Some((act, rest))
}

/// The search of `proofs/multi-intruder.md` §4 over the cells of `p`: for every triangle, the
/// fewest helpers (at most k − 1) that, with an intruder in one of its cells, leave it
/// uncovered; the triangle needing fewest (the first of equals) is returned.
pub fn find(s: &Strategy, tri: &Triangulation, p: &Partition, k: usize) -> Option<Found> {
    if k == 0 {
        return None;
    }
    // The distinct modes, each with its first cell, and per guard the modes that pull it off
    // its rest endpoint.
    let mut first_of: HashMap<&[State], usize> = HashMap::new();
    let mut modes: Vec<usize> = Vec::new();
    for (c, cell) in p.cells.iter().enumerate() {
        first_of.entry(&cell.mode).or_insert_with(|| {
            modes.push(c);
            c
        });
    }
    let mut pulled_by: Vec<Vec<usize>> = vec![Vec::new(); s.guards.len()];
    for (m, &c) in modes.iter().enumerate() {
        for (i, g) in s.guards.iter().enumerate() {
            if rank(g, p.cells[c].mode[i]) > 0 {
                pulled_by[i].push(m);
            }
        }
    }
    // The cells of each triangle (cells are listed triangle by triangle).
    let mut range: Vec<(usize, usize)> = vec![(0, 0); tri.triangles().len()];
    let mut c = 0;
    while c < p.cells.len() {
        let t = p.cells[c].triangle;
        let start = c;
        while c < p.cells.len() && p.cells[c].triangle == t {
            c += 1;
        }
        if let Some(r) = range.get_mut(t) {
            *r = (start, c);
        }
    }
    let mut best: Option<Found> = None;
    for (t, tv) in tri.triangles().iter().enumerate() {
        let Some((act, rest)) = coverers(s, *tv) else {
            continue;
        };
        let bound = best
            .as_ref()
            .map_or(k - 1, |b| b.helpers.len().saturating_sub(1));
        if best.as_ref().is_some_and(|b| b.helpers.is_empty()) {
            break;
        }
        let free = |mode: &[State]| act.iter().all(|&i| rank(&s.guards[i], mode[i]) < 2);
        let mask = |mode: &[State]| -> Mask {
            let mut m = Mask::empty(rest.len());
            for (b, &i) in rest.iter().enumerate() {
                if rank(&s.guards[i], mode[i]) > 0 {
                    m.set(b);
                }
            }
            m
        };
        let full = Mask::full(rest.len());
        // The uncovered intruder's patterns (cells of t that hold no α-coverer).
        let (lo, hi) = range[t];
        let mut start: HashMap<Mask, usize> = HashMap::new();
        for c in lo..hi {
            let m = &p.cells[c].mode;
            if free(m) {
                start.entry(mask(m)).or_insert(c);
            }
        }
        if start.is_empty() {
            continue;
        }
        if let Some(&c) = start.get(&full) {
            best = Some(Found {
                triangle: t,
                cell: c,
                helpers: Vec::new(),
            });
            continue;
        }
        if bound == 0 {
            continue;
        }
        // The helpers' patterns: modes that pull some ρ-coverer and hold no α-coverer.
        let mut patterns: HashMap<Mask, usize> = HashMap::new();
        let mut seen: HashSet<usize> = HashSet::new();
        for &i in &rest {
            for &m in &pulled_by[i] {
                if seen.insert(m) {
                    let c = modes[m];
                    let mode = &p.cells[c].mode;
                    if free(mode) {
                        patterns.entry(mask(mode)).or_insert(c);
                    }
                }
            }
        }
        let mut patterns: Vec<(Mask, usize)> = patterns.into_iter().collect();
        // Sorted, so the search is deterministic; then breadth first over the unions of
        // pulls: level j = j helpers.
        patterns.sort_unstable();
        let mut level: Vec<(Mask, usize, Vec<usize>)> = {
            let mut v: Vec<(Mask, usize, Vec<usize>)> =
                start.into_iter().map(|(m, c)| (m, c, Vec::new())).collect();
            v.sort_unstable();
            v
        };
        let mut visited: HashSet<Mask> = level.iter().map(|x| x.0.clone()).collect();
        'levels: for _ in 0..bound {
            let mut next = Vec::new();
            for (m, c, hs) in &level {
                for (pm, pc) in &patterns {
                    let u = m.union(pm);
                    if !visited.insert(u.clone()) {
                        continue;
                    }
                    let mut h = hs.clone();
                    h.push(*pc);
                    if u == full {
                        best = Some(Found {
                            triangle: t,
                            cell: *c,
                            helpers: h,
                        });
                        break 'levels;
                    }
                    next.push((u, *c, h));
                }
            }
            if next.is_empty() {
                break;
            }
            level = next;
        }
    }
    best
}

/// Decide tracking of k intruders at the strategy's ratio. `starts`: one per intruder, or
/// one for all, or none (then all start beside the uncovered intruder's point).
pub fn certify_k(
    s: &Strategy,
    tri: &Triangulation,
    starts: &[QPoint],
    k: usize,
) -> Result<MultiVerdict, VerdictError> {
    certify_k_with(s, tri, starts, k, false)
}

/// [`certify_k`] with every cell's outline in doubles, for drawing.
pub fn certify_k_drawn(
    s: &Strategy,
    tri: &Triangulation,
    starts: &[QPoint],
    k: usize,
) -> Result<MultiVerdict, VerdictError> {
    certify_k_with(s, tri, starts, k, true)
}

fn certify_k_with(
    s: &Strategy,
    tri: &Triangulation,
    starts: &[QPoint],
    k: usize,
    outlines: bool,
) -> Result<MultiVerdict, VerdictError> {
    let internal = |m: String| VerdictError::Internal(m);
    if k == 0 {
        return Err(internal("k intruders with k = 0".into()));
    }
    if !(starts.is_empty() || starts.len() == 1 || starts.len() == k) {
        return Err(internal(format!(
            "{} starts for {k} intruders",
            starts.len()
        )));
    }
    let curves = Curves::of(s, tri);
    let p = if outlines {
        partition_with_outlines(s, tri, &curves)?
    } else {
        partition_with(s, tri, &curves)?
    };
    p.check().map_err(internal)?;
    let fixpoint = reach::fixpoint(&p.graph);
    reach::check(&p.graph, &fixpoint).map_err(|e| internal(format!("{e:?}")))?;
    let found = find(s, tri, &p, k);
    // One intruder alone: the search's level 0 is the single-intruder verdict.
    let alone = p.first_uncovered().is_some();
    if alone != found.as_ref().is_some_and(|f| f.helpers.is_empty()) {
        return Err(internal(
            "the k-intruder search disagrees with the single-intruder cells".into(),
        ));
    }
    let counterexample = match found {
        None => None,
        Some(f) => Some(counterexample(s, tri, &curves, &p, &f, starts, k)?),
    };
    Ok(MultiVerdict {
        intruders: k,
        partition: p,
        fixpoint,
        counterexample,
    })
}

fn counterexample(
    s: &Strategy,
    tri: &Triangulation,
    curves: &Curves,
    p: &Partition,
    f: &Found,
    starts: &[QPoint],
    k: usize,
) -> Result<MultiCounterexample, VerdictError> {
    let internal = |m: &str| VerdictError::Internal(m.to_string());
    let point = p.cells[f.cell].sample.clone();
    let mut configuration: Vec<QPoint> = vec![point.clone()];
    configuration.extend(f.helpers.iter().map(|&c| p.cells[c].sample.clone()));
    if configuration.len() > k {
        return Err(internal("the configuration needs more than k intruders"));
    }
    // The unused intruders stand beside p* (a duplicate changes no guard's maximum).
    configuration.resize(k, point.clone());
    let starts: Vec<QPoint> = match starts.len() {
        0 => vec![point.clone(); k],
        1 => vec![starts[0].clone(); k],
        _ => starts.to_vec(),
    };
    let mut paths = Vec::with_capacity(k);
    let mut arrivals = Vec::with_capacity(k);
    for (a, b) in starts.iter().zip(&configuration) {
        let path = crate::geodesic::path::shortest_path(&s.points, tri, a, b)
            .ok_or_else(|| internal("no path from an intruder's start to its place"))?;
        let mut len = SqrtSum::zero();
        for w in path.windows(2) {
            len += length(&[&w[1][0] - &w[0][0], &w[1][1] - &w[0][1]]);
        }
        arrivals.push(len.div_positive(s.positive_ratio()));
        paths.push(path);
    }
    let mut time = SqrtSum::zero();
    for a in &arrivals {
        if *a > time {
            time = a.clone();
        }
    }
    // Re-check the configuration directly against the law for k intruders.
    let placements = s
        .placements_k(&configuration)
        .ok_or_else(|| internal("a configuration point outside P"))?;
    let covered = s.covered(tri, &placements);
    if !s.uncovered(tri, &covered, &point) {
        return Err(internal(
            "the configuration's intruder 1 is covered under a direct evaluation of the law",
        ));
    }
    // The paths walked together, exactly: intruder 1 is uncovered once all have arrived, and
    // its first loss comes no later.
    let sim =
        crate::law::sim_multi::simulate_k_in(s, tri, curves, &paths).map_err(|e| match e {
            crate::law::sim::SimError::Partition(p) => VerdictError::Partition(p),
            e => VerdictError::Internal(format!("the counterexample's paths: {e}")),
        })?;
    if sim.duration != time || sim.covered_at_end(0) != Some(false) {
        return Err(internal(
            "the simulation of the paths does not end in the configuration, intruder 1 uncovered",
        ));
    }
    let time_lost = sim
        .first_loss(0)
        .ok_or_else(|| internal("the simulation never uncovers intruder 1"))?;
    if time_lost > Real::from_sqrt_sum(&time) {
        return Err(internal(
            "the first loss comes after the configuration stands",
        ));
    }
    let tv = tri.triangles()[f.triangle];
    let (active_coverers, rest_coverers) =
        coverers(s, tv).ok_or_else(|| internal("the uncovered triangle is always covered"))?;
    let mut pulls = Vec::with_capacity(k);
    for q in &configuration {
        let mut v = Vec::new();
        for &i in &rest_coverers {
            let pl = s
                .placement(i, q)
                .ok_or_else(|| internal("a configuration point outside P"))?;
            if rank(&s.guards[i], pl.state) > 0 {
                v.push(i);
            }
        }
        pulls.push(v);
    }
    Ok(MultiCounterexample {
        uncovered: 0,
        point,
        triangle: f.triangle,
        starts,
        configuration,
        paths,
        arrivals,
        time,
        time_lost,
        helpers: f.helpers.len(),
        rest_coverers,
        pulls,
        active_coverers,
        states: placements.iter().map(|p| p.state).collect(),
        guards: placements.into_iter().map(|p| p.position).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::Mask;

    #[test]
    fn masks_of_any_size_cover_exactly_when_every_bit_is_set() {
        for n in [1usize, 63, 64, 65, 130, 200] {
            let full = Mask::full(n);
            let (mut even, mut odd) = (Mask::empty(n), Mask::empty(n));
            for b in 0..n {
                if b % 2 == 0 {
                    even.set(b);
                } else {
                    odd.set(b);
                }
            }
            assert_eq!(even.union(&odd), full, "n = {n}");
            assert_ne!(odd, full);
            if n > 1 {
                assert_ne!(even, full);
            }
            let mut almost = Mask::empty(n);
            (0..n - 1).for_each(|b| almost.set(b));
            assert_ne!(almost, full, "n = {n}: the last bit matters");
        }
    }
}

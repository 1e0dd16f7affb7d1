//! The maximal controlled invariant set over the region graph: the intent of the paper's
//! Algorithm 1 (its indices are off by one), `proofs/fixpoint.md`.
//!
//! W_0 is every region. Iteration 1 removes the regions that hold an uncovered cell; iteration
//! k > 1 removes the regions adjacent to one removed at iteration k − 1; the fixpoint W* is what
//! is left when an iteration removes nothing. The intruder moves continuously and the law is
//! memoryless, so from a region adjacent to a removed one it can reach the removed one, and
//! from there an uncovered cell: a region leaves at iteration 1 + (its graph distance to the
//! nearest region with an uncovered cell). On a connected region graph W* is therefore all
//! regions or none, and it is empty exactly when some cell is uncovered; [`check`] asserts both.
//!
//! This module knows regions only as graph nodes; `partition` builds them.

use std::collections::VecDeque;

/// Regions as graph nodes: which hold an uncovered cell, and who is adjacent to whom
/// (symmetric, sharing a boundary piece).
#[derive(Clone, Debug, Default)]
pub struct RegionGraph {
    pub uncovered: Vec<bool>,
    pub adjacency: Vec<Vec<usize>>,
}

/// The fixpoint's result.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fixpoint {
    /// Per region: the iteration (1-based) at which it left W, `None` if it is in W*.
    pub removed_at: Vec<Option<usize>>,
    /// The number of iterations that removed a region (0 when no cell is uncovered).
    pub iterations: usize,
}

impl Fixpoint {
    /// The regions of W*.
    pub fn invariant(&self) -> impl Iterator<Item = usize> + '_ {
        self.removed_at
            .iter()
            .enumerate()
            .filter(|(_, r)| r.is_none())
            .map(|(i, _)| i)
    }

    /// The regions that left at the last iteration (where a counterexample path may start).
    pub fn last_removed(&self) -> Vec<usize> {
        (0..self.removed_at.len())
            .filter(|&i| self.removed_at[i] == Some(self.iterations) && self.iterations > 0)
            .collect()
    }
}

/// Algorithm 1, iteration by iteration: each round scans every region still in W (the
/// algorithm as written, not a shortcut), so `removed_at` is what the paper's loop records.
pub fn fixpoint(g: &RegionGraph) -> Fixpoint {
    let n = g.uncovered.len();
    let mut removed_at: Vec<Option<usize>> = vec![None; n];
    let mut iteration = 0;
    loop {
        let next = iteration + 1;
        let leaving: Vec<usize> = (0..n)
            .filter(|&r| removed_at[r].is_none())
            .filter(|&r| {
                if next == 1 {
                    g.uncovered[r]
                } else {
                    g.adjacency.get(r).is_some_and(|adj| {
                        adj.iter()
                            .any(|&s| removed_at.get(s) == Some(&Some(iteration)))
                    })
                }
            })
            .collect();
        if leaving.is_empty() {
            break;
        }
        for r in leaving {
            removed_at[r] = Some(next);
        }
        iteration = next;
    }
    Fixpoint {
        removed_at,
        iterations: iteration,
    }
}

/// What [`check`] found wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FixpointMismatch {
    /// Adjacency is not symmetric or names a missing region.
    BadAdjacency { from: usize, to: usize },
    /// The graph is not connected (regions partition a connected polygon).
    Disconnected { unreached: usize },
    /// A region left at an iteration other than 1 + its distance to an uncovered region.
    WrongIteration {
        region: usize,
        removed_at: Option<usize>,
        expected: Option<usize>,
    },
}

/// Assert the fixpoint's consequences: the graph is connected and symmetric, and every
/// region left exactly at 1 + (its breadth-first distance to the uncovered regions), so W* is
/// empty iff some region holds an uncovered cell.
pub fn check(g: &RegionGraph, f: &Fixpoint) -> Result<(), FixpointMismatch> {
    let n = g.uncovered.len();
    for (r, adj) in g.adjacency.iter().enumerate() {
        for &s in adj {
            if s >= n || !g.adjacency[s].contains(&r) {
                return Err(FixpointMismatch::BadAdjacency { from: r, to: s });
            }
        }
    }
    if n > 0 {
        let reached = distances(g, &[0]);
        if let Some(u) = reached.iter().position(Option::is_none) {
            return Err(FixpointMismatch::Disconnected { unreached: u });
        }
    }
    let sources: Vec<usize> = (0..n).filter(|&r| g.uncovered[r]).collect();
    let dist = distances(g, &sources);
    for (r, d) in dist.iter().enumerate() {
        let expected = d.map(|d| d + 1);
        if f.removed_at.get(r).copied().flatten() != expected {
            return Err(FixpointMismatch::WrongIteration {
                region: r,
                removed_at: f.removed_at.get(r).copied().flatten(),
                expected,
            });
        }
    }
    Ok(())
}

/// Breadth-first distances from a set of regions.
fn distances(g: &RegionGraph, sources: &[usize]) -> Vec<Option<usize>> {
    let n = g.uncovered.len();
    let mut d: Vec<Option<usize>> = vec![None; n];
    // Each queued region carries its distance, so none is read back from `d`.
    let mut queue = VecDeque::new();
    for &s in sources {
        if s < n && d[s].is_none() {
            d[s] = Some(0);
            queue.push_back((s, 0));
        }
    }
    while let Some((u, du)) = queue.pop_front() {
        for &v in g.adjacency.get(u).map_or(&[][..], |a| a.as_slice()) {
            if v < n && d[v].is_none() {
                d[v] = Some(du + 1);
                queue.push_back((v, du + 1));
            }
        }
    }
    d
}

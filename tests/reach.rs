//! The region-graph fixpoint (`vigil::verify::reach`): Algorithm 1 against hand-made graphs and, on
//! random connected graphs, against an independent breadth-first search written here.
use proptest::prelude::*;
use vigil::verify::reach::{check, fixpoint, FixpointMismatch, RegionGraph};

fn graph(n: usize, edges: &[(usize, usize)], uncovered: &[usize]) -> RegionGraph {
    let mut adjacency = vec![Vec::new(); n];
    for &(a, b) in edges {
        adjacency[a].push(b);
        adjacency[b].push(a);
    }
    let mut u = vec![false; n];
    for &r in uncovered {
        u[r] = true;
    }
    RegionGraph {
        uncovered: u,
        adjacency,
    }
}

/// A path 0 - 1 - 2 - 3 - 4 with region 0 uncovered: region k leaves at iteration k + 1, five
/// iterations, W* empty, and the last removed region is 4.
#[test]
fn a_path_empties_one_region_per_iteration() {
    let g = graph(5, &[(0, 1), (1, 2), (2, 3), (3, 4)], &[0]);
    let f = fixpoint(&g);
    assert_eq!(
        f.removed_at,
        vec![Some(1), Some(2), Some(3), Some(4), Some(5)]
    );
    assert_eq!(f.iterations, 5);
    assert_eq!(f.invariant().count(), 0);
    assert_eq!(f.last_removed(), vec![4]);
    check(&g, &f).unwrap();
}

/// Nothing uncovered: nothing leaves, zero iterations, W* is everything.
#[test]
fn no_uncovered_cell_keeps_everything() {
    let g = graph(4, &[(0, 1), (1, 2), (2, 3), (3, 0)], &[]);
    let f = fixpoint(&g);
    assert_eq!(f.iterations, 0);
    assert_eq!(f.invariant().collect::<Vec<_>>(), vec![0, 1, 2, 3]);
    assert!(f.last_removed().is_empty());
    check(&g, &f).unwrap();
}

/// A star with two uncovered leaves: the centre at 2, the other leaves at 3.
#[test]
fn a_star_with_two_uncovered_leaves() {
    let g = graph(5, &[(0, 1), (0, 2), (0, 3), (0, 4)], &[1, 3]);
    let f = fixpoint(&g);
    assert_eq!(
        f.removed_at,
        vec![Some(2), Some(1), Some(3), Some(1), Some(3)]
    );
    assert_eq!(f.last_removed(), vec![2, 4]);
    check(&g, &f).unwrap();
}

/// `check` rejects what a region graph of a connected polygon cannot be.
#[test]
fn check_rejects_bad_graphs() {
    let g = graph(3, &[(0, 1)], &[0]);
    let f = fixpoint(&g);
    assert_eq!(
        check(&g, &f),
        Err(FixpointMismatch::Disconnected { unreached: 2 })
    );
    let mut g = graph(2, &[(0, 1)], &[0]);
    g.adjacency[1].clear();
    let f = fixpoint(&g);
    assert_eq!(
        check(&g, &f),
        Err(FixpointMismatch::BadAdjacency { from: 0, to: 1 })
    );
    // A tampered result is caught.
    let g = graph(3, &[(0, 1), (1, 2)], &[0]);
    let mut f = fixpoint(&g);
    f.removed_at[2] = Some(2);
    assert!(matches!(
        check(&g, &f),
        Err(FixpointMismatch::WrongIteration { region: 2, .. })
    ));
}

/// A random connected graph: a random spanning tree plus extra edges.
fn connected() -> impl Strategy<Value = RegionGraph> {
    (1usize..40)
        .prop_flat_map(|n| {
            (
                Just(n),
                proptest::collection::vec(any::<u32>(), n),
                proptest::collection::vec((0..n, 0..n), 0..2 * n),
                proptest::collection::vec(any::<bool>(), n),
            )
        })
        .prop_map(|(n, parents, extra, unc)| {
            let mut edges: Vec<(usize, usize)> =
                (1..n).map(|v| (v, parents[v] as usize % v)).collect();
            edges.extend(extra.into_iter().filter(|(a, b)| a != b));
            let mut g = graph(n, &edges, &[]);
            for adj in &mut g.adjacency {
                adj.sort_unstable();
                adj.dedup();
            }
            // Roughly one region in five uncovered.
            g.uncovered = unc
                .iter()
                .enumerate()
                .map(|(i, &b)| b && (i % 5 == 0))
                .collect();
            g
        })
}

proptest! {
    /// Independent reference: the iteration of region r is 1 + the length of a shortest path
    /// to an uncovered region, found by repeated relaxation (Bellman–Ford style, unlike the
    /// queue in `check`); W* is empty iff some region is uncovered.
    #[test]
    fn fixpoint_agrees_with_shortest_paths(g in connected()) {
        let n = g.uncovered.len();
        let f = fixpoint(&g);
        let mut d: Vec<Option<usize>> = (0..n).map(|r| g.uncovered[r].then_some(0)).collect();
        for _ in 0..n {
            for r in 0..n {
                for &s in &g.adjacency[r] {
                    if let Some(ds) = d[s] {
                        if d[r].is_none_or(|dr| ds + 1 < dr) {
                            d[r] = Some(ds + 1);
                        }
                    }
                }
            }
        }
        for (got, want) in f.removed_at.iter().zip(&d) {
            prop_assert_eq!(*got, want.map(|x| x + 1));
        }
        let any_uncovered = g.uncovered.iter().any(|&u| u);
        prop_assert_eq!(f.invariant().count() == 0, any_uncovered);
        prop_assert_eq!(f.iterations, d.iter().flatten().max().map_or(0, |m| m + 1));
        prop_assert!(check(&g, &f).is_ok());
    }
}

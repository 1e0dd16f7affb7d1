//! Faces cut out of the polygon by non-crossing chords, found combinatorially.
//!
//! Work in counter-clockwise rank space: the boundary is 0, 1, …, n-1. At a vertex v, the
//! interior angle is swept counter-clockwise from the edge to v+1 to the edge to v-1, and
//! non-crossing chords leave v in the same order as their far endpoints' ranks, counted
//! cyclically from v. So sorting neighbours by `(u - v) mod n` gives their angular order with
//! no geometry at all; faces are then traced by the usual "turn to the previous neighbour"
//! rule.

/// Are the chords (each a pair of distinct ranks that are not boundary-adjacent) pairwise
/// non-crossing? Returns the first crossing pair found.
pub fn find_crossing(chords: &[[u32; 2]]) -> Option<([u32; 2], [u32; 2])> {
    let mut c: Vec<[u32; 2]> = chords.iter().map(|&[a, b]| [a.min(b), a.max(b)]).collect();
    c.sort_unstable_by(|x, y| x[0].cmp(&y[0]).then(y[1].cmp(&x[1])));
    // A laminar family of intervals: each new interval nests in the innermost open one.
    let mut stack: Vec<[u32; 2]> = Vec::new();
    for ch in c {
        while let Some(top) = stack.last() {
            if top[1] <= ch[0] {
                stack.pop();
            } else {
                break;
            }
        }
        if let Some(top) = stack.last() {
            if top[1] < ch[1] {
                return Some((*top, ch));
            }
        }
        stack.push(ch);
    }
    None
}

/// The faces of the boundary cycle 0..n cut by non-crossing chords, each as a
/// counter-clockwise cycle of ranks.
pub fn faces_of_chords(n: usize, chords: &[[u32; 2]]) -> Result<Vec<Vec<u32>>, String> {
    let n32 = n as u32;
    let mut deg = vec![2u32; n];
    if n < 3 {
        return Err("a polygon needs at least 3 vertices".into());
    }
    for &[a, b] in chords {
        if a as usize >= n || b as usize >= n || a == b {
            return Err(format!(
                "chord {a}-{b} is not a pair of distinct ranks below {n}"
            ));
        }
        deg[a as usize] += 1;
        deg[b as usize] += 1;
    }
    let mut off = vec![0u32; n + 1];
    for v in 0..n {
        off[v + 1] = off[v] + deg[v];
    }
    let mut adj = vec![0u32; off[n] as usize];
    let mut fill = off.clone();
    let mut push = |v: u32, u: u32, fill: &mut Vec<u32>| {
        adj[fill[v as usize] as usize] = u;
        fill[v as usize] += 1;
    };
    for v in 0..n32 {
        push(v, (v + 1) % n32, &mut fill);
        push(v, (v + n32 - 1) % n32, &mut fill);
    }
    for &[a, b] in chords {
        push(a, b, &mut fill);
        push(b, a, &mut fill);
    }
    let key = |v: u32, u: u32| (u + n32 - v) % n32;
    for v in 0..n {
        let s = &mut adj[off[v] as usize..off[v + 1] as usize];
        s.sort_unstable_by_key(|&u| key(v as u32, u));
        if s.windows(2).any(|w| w[0] == w[1]) {
            return Err(format!(
                "a chord at rank {v} is repeated or is a boundary edge"
            ));
        }
    }
    // Half-edge u->v is identified by (v, position of u in adj[v]).
    let mut used = vec![false; adj.len()];
    let pos = |v: u32, u: u32| -> usize {
        let s = &adj[off[v as usize] as usize..off[v as usize + 1] as usize];
        let k = s.partition_point(|&w| key(v, w) < key(v, u));
        off[v as usize] as usize + k
    };
    let mut faces = Vec::new();
    let starts = (0..n32)
        .map(|v| (v, (v + 1) % n32))
        .chain(chords.iter().flat_map(|&[a, b]| [(a, b), (b, a)]));
    for (u0, v0) in starts {
        if used[pos(v0, u0)] {
            continue;
        }
        let mut face = Vec::new();
        let (mut u, mut v) = (u0, v0);
        loop {
            let p = pos(v, u);
            if used[p] {
                return Err(
                    "face tracing revisited a half-edge: the chords are not a planar subdivision"
                        .into(),
                );
            }
            used[p] = true;
            face.push(u);
            if p == off[v as usize] as usize {
                return Err("face tracing reached the outside of the polygon".into());
            }
            let w = adj[p - 1];
            (u, v) = (v, w);
            if (u, v) == (u0, v0) {
                break;
            }
            if face.len() > n {
                return Err("face tracing did not close".into());
            }
        }
        faces.push(face);
    }
    Ok(faces)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fan_of_a_hexagon() {
        let faces = faces_of_chords(6, &[[0, 2], [0, 3], [0, 4]]).unwrap();
        let mut f: Vec<Vec<u32>> = faces
            .into_iter()
            .map(|mut f| {
                let k = f.iter().enumerate().min_by_key(|x| x.1).unwrap().0;
                f.rotate_left(k);
                f
            })
            .collect();
        f.sort();
        assert_eq!(
            f,
            vec![vec![0, 1, 2], vec![0, 2, 3], vec![0, 3, 4], vec![0, 4, 5]]
        );
    }

    #[test]
    fn no_chords_is_one_face() {
        assert_eq!(faces_of_chords(5, &[]).unwrap(), vec![vec![0, 1, 2, 3, 4]]);
    }

    #[test]
    fn crossing_detection() {
        assert!(find_crossing(&[[0, 2], [1, 3]]).is_some());
        assert!(find_crossing(&[[0, 2], [2, 4], [0, 4]]).is_none());
        assert!(find_crossing(&[[1, 5], [0, 3]]).is_some());
        assert!(find_crossing(&[[0, 3], [0, 2], [3, 5]]).is_none());
    }
}

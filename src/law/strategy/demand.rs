//! B_t (SPEC §5.4(b)) and its atoms: the type-2 demand in a regular triangle, apart from the law.

use super::{GuardLaw, StrategyError};
use crate::geodesic::atom::{Atom, AtomConstraint};
use crate::geodesic::{Distance, DistanceField, Metric, SetDistance};
use crate::geom::Triangulation;

/// What B_t = closure(t ∩ ⋂ NotAt(l, a)) is, for a regular triangle t.
pub(super) enum BT {
    Empty,
    /// B_t = t.
    Whole,
    /// A non-empty proper part of t: the union of these atoms, each given by one convex piece
    /// per sublevel constraint as (co-coverer law, piece index).
    Partial(Vec<Vec<(usize, usize)>>),
    /// Three or more co-coverers' level sets meet t: not decided by this version.
    Unknown,
}

/// B_t from the co-coverers' laws (SPEC §5.4(b)). For a co-coverer l and vertex v = v_a(l):
/// a static l is never away from its rest, so NotAt is empty at its rest and vacuous at the
/// other end; at l's active endpoint NotAt = {δ_l > 0}, which holds on all of t's interior
/// unless t ⊂ D_l (D_l is a union of triangles); at l's rest NotAt = {δ_l < d_M^l}, a
/// sublevel constraint. δ_l is the minimum over l's convex pieces, each convex on t (L4), so
/// B_t is the union over one piece per constraint of the atoms `t ∩ ⋂ {φ_piece <= d_M}`
/// whose open part `int t ∩ ⋂ {φ_piece < d_M}` is non-empty: with one constraint iff
/// `min_t φ < d_M`; with two by the edge and split-point test (`geodesic::pair`).
pub(super) fn b_t(
    laws: &[Option<GuardLaw>],
    tri: &Triangulation,
    rd: &crate::guards::classify::RegularDemand,
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    metric: Metric,
) -> Result<BT, StrategyError> {
    let t = rd.triangle;
    let mut sublevel: Vec<usize> = Vec::new();
    for &(l, a) in &rd.co_coverers {
        let Some(law) = laws.get(l).and_then(|x| x.as_ref()) else {
            return Ok(BT::Unknown); // a co-coverer resolved later: not a valid type-2 input
        };
        let v = law.segment[a.min(1)];
        match law.active {
            None if v == law.rest => return Ok(BT::Empty),
            None => {}
            // At l's active endpoint: NotAt misses t's interior only when t ⊂ D_l.
            Some(alpha) if v == alpha && law.demand.binary_search(&t).is_ok() => {
                return Ok(BT::Empty)
            }
            Some(alpha) if v == alpha => {}
            Some(_) => sublevel.push(l),
        }
    }
    let law = |l: usize| laws[l].as_ref();
    match sublevel.as_slice() {
        [] => Ok(BT::Whole),
        [l] => {
            let Some(law) = law(*l) else {
                return Ok(BT::Unknown);
            };
            let fields = law.piece_fields(vertices, tri, metric)?;
            if dense_on(law, fields, tri, t) {
                return Ok(BT::Whole);
            }
            let atoms: Vec<Vec<(usize, usize)>> = fields
                .iter()
                .enumerate()
                .filter(|(_, f)| piece_reaches(law, f, t))
                .map(|(j, _)| vec![(*l, j)])
                .collect();
            Ok(if atoms.is_empty() {
                BT::Empty
            } else {
                BT::Partial(atoms)
            })
        }
        [l1, l2] => match (law(*l1), law(*l2)) {
            (Some(a), Some(b)) => b_t_pair(tri, t, (*l1, a), (*l2, b), vertices, metric),
            _ => Ok(BT::Unknown),
        },
        _ => Ok(BT::Unknown),
    }
}

/// Does `{φ < d_M}` meet int t, for φ the field of one convex piece of `law`'s demand, i.e.
/// is `dist(piece, t) < d_M` (the distance to int t is the distance to t)?
fn piece_reaches(law: &GuardLaw, f: &DistanceField, t: usize) -> bool {
    // Euclidean: the threshold test alone, mostly in certified doubles.
    // Invariant: `triangles_nearer_than` is `None` only for a geodesic field (or d_M = 0),
    // where it does not apply: the fallback is the exact answer by `distance_to_triangles`.
    f.triangles_nearer_than(&[t], &law.d_m2).unwrap_or_else(|| {
        match f.distance_to_triangles(&[t]) {
            SetDistance::Touching(_) => true,
            SetDistance::Apart { distance, .. } => distance < law.d_m,
            SetDistance::AtLeastBound | SetDistance::Unreachable => false,
        }
    })
}

/// Is `{δ < d_M}` dense in triangle t? δ is a minimum over D's convex pieces and convex only
/// piece by piece: one piece within d_M at all three vertices is within d_M on all of t.
fn dense_on(law: &GuardLaw, fields: &[DistanceField], tri: &Triangulation, t: usize) -> bool {
    fields.iter().any(|f| {
        tri.triangles()[t]
            .iter()
            .all(|&v| match f.distance(&f.vertex(v as usize)) {
                Some(Distance::Inside) => true,
                Some(Distance::Outside(d)) => d <= law.d_m,
                _ => false,
            })
    })
}

/// B_t under two sublevel constraints: the atoms of the pairs of convex pieces that pass the
/// edge or split-point test (`geodesic::pair`); the whole of t when
/// each constraint has a piece within its d_M at all three vertices.
fn b_t_pair(
    tri: &Triangulation,
    t: usize,
    (i1, l1): (usize, &GuardLaw),
    (i2, l2): (usize, &GuardLaw),
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    metric: Metric,
) -> Result<BT, StrategyError> {
    use crate::geodesic::pair::{pair_nonempty, Constraint};
    let f1 = l1.piece_fields(vertices, tri, metric)?;
    let f2 = l2.piece_fields(vertices, tri, metric)?;
    if dense_on(l1, f1, tri, t) && dense_on(l2, f2, tri, t) {
        return Ok(BT::Whole);
    }
    // A pair's sublevel sets meet in int t only if each alone does: test each piece once,
    // then only the surviving pairs (of |f1|·|f2|, most fail on one side).
    let reach = |l: &GuardLaw, fs: &[DistanceField]| -> Vec<bool> {
        fs.iter().map(|f| piece_reaches(l, f, t)).collect()
    };
    let (r1, r2) = (reach(l1, f1), reach(l2, f2));
    let mut atoms = Vec::new();
    for (ja, (fa, pa)) in f1.iter().zip(&l1.pieces).enumerate() {
        if !r1[ja] {
            continue;
        }
        for (jb, (fb, pb)) in f2.iter().zip(&l2.pieces).enumerate() {
            if !r2[jb] {
                continue;
            }
            let a = Constraint {
                field: fa,
                piece: pa,
                c: &l1.d_m,
                w: l1.length2.get(),
            };
            let b = Constraint {
                field: fb,
                piece: pb,
                c: &l2.d_m,
                w: l2.length2.get(),
            };
            if pair_nonempty(t, &a, &b) {
                atoms.push(vec![(i1, ja), (i2, jb)]);
            }
        }
    }
    Ok(if atoms.is_empty() {
        BT::Empty
    } else {
        BT::Partial(atoms)
    })
}

/// The atoms of triangle t, one per choice; `None` if a co-coverer's law or piece is missing.
pub(super) fn build_atoms(
    laws: &[Option<GuardLaw>],
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    tri: &Triangulation,
    t: usize,
    choices: &[Vec<(usize, usize)>],
    metric: Metric,
) -> Result<Option<Vec<Atom>>, StrategyError> {
    let mut out = Vec::with_capacity(choices.len());
    for c in choices {
        match build_atom(laws, vertices, tri, t, c, metric)? {
            Some(atom) => out.push(atom),
            None => return Ok(None),
        }
    }
    Ok(Some(out))
}

/// The atom of triangle t for one choice of convex pieces (co-coverer law, piece index).
fn build_atom(
    laws: &[Option<GuardLaw>],
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    tri: &Triangulation,
    t: usize,
    choice: &[(usize, usize)],
    metric: Metric,
) -> Result<Option<Atom>, StrategyError> {
    let mut cons = Vec::new();
    for &(l, j) in choice {
        let Some(law) = laws.get(l).and_then(|x| x.as_ref()) else {
            return Ok(None);
        };
        let Some(field) = law.piece_fields(vertices, tri, metric)?.get(j) else {
            return Ok(None);
        };
        cons.push(AtomConstraint { field, c: &law.d_m });
    }
    let mut atom = Atom::new(vertices, tri, t, &cons);
    atom.sources = choice.to_vec();
    Ok(Some(atom))
}

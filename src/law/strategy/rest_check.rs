//! The two-sided rest check dist(D^ρ, D^α) >= d_M over triangles and atoms, apart from the law.

use super::{RestCheck, StrategyError};
use crate::exact::{Real, SqrtSum};
use crate::geodesic::atom::{Atom, AtomField};
use crate::geodesic::atom_dist::AtomSetDistance;
use crate::geodesic::atom_pair::{atom_pair_distance_with, Outline};
use crate::geodesic::{DistanceField, Metric, SetDistance};
use crate::geom::Triangulation;

/// The two-sided check `dist(D^ρ, D^α) >= d_M` with D^ρ = `rest_tris` ∪ `rest_atoms` and D^α
/// = the triangles of `field` ∪ `atoms`: triangles to triangles by the field; triangles to
/// atoms and atoms to triangles by `Atom::distance_from`; atom to atom by
/// `atom_pair_distance`. `None` only if an atom's boundary could not be walked.
#[allow(clippy::too_many_arguments)]
pub(super) fn rest_check_of(
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    tri: &Triangulation,
    metric: Metric,
    d_m: &SqrtSum,
    field: &DistanceField,
    atoms: &[AtomField],
    rest_tris: Vec<usize>,
    rest_atoms: &[Atom],
) -> Result<Option<RestCheck>, StrategyError> {
    let dm = Real::from_sqrt_sum(d_m);
    let far = |x: &AtomSetDistance| match x {
        AtomSetDistance::Touching(_) => false,
        AtomSetDistance::Apart { distance, .. } => *distance >= dm,
        AtomSetDistance::AtLeastBound | AtomSetDistance::Unreachable => true,
    };
    let distance = if rest_tris.is_empty() {
        SetDistance::Unreachable
    } else {
        field.distance_to_triangles(&rest_tris)
    };
    let mut serves = match &distance {
        SetDistance::Touching(_) => false,
        SetDistance::Apart { distance, .. } => *distance >= *d_m,
        SetDistance::AtLeastBound | SetDistance::Unreachable => true,
    };
    // The check is a decision: the first pair closer than d_M settles it (a witness), so the
    // list below stops there rather than computing every remaining exact distance.
    let mut atom_distances = Vec::new();
    if serves && !rest_tris.is_empty() && !atoms.is_empty() {
        let rest_field =
            DistanceField::with_vertices(vertices, tri, &rest_tris, metric, Some(d_m.clone()))?;
        for a in atoms {
            let Some(x) = a.atom.distance_from(&rest_field) else {
                return Ok(None);
            };
            serves &= far(&x);
            atom_distances.push(x);
            if !serves {
                break;
            }
        }
    }
    for a in rest_atoms {
        if !serves {
            break;
        }
        let Some(x) = a.distance_from(field) else {
            return Ok(None);
        };
        serves &= far(&x);
        atom_distances.push(x);
    }
    // Each active atom's outline, walked once on first use (not once per pair).
    let outlines: Vec<std::cell::OnceCell<Option<Outline<'_>>>> =
        atoms.iter().map(|_| std::cell::OnceCell::new()).collect();
    for ra in rest_atoms {
        if atoms.is_empty() || !serves {
            break;
        }
        let rho = AtomField::new(vertices, tri, ra.clone(), metric, Some(d_m.clone()));
        let rho_outline = std::cell::OnceCell::new();
        // d_M² rounded up, for the certified box screen below.
        let dm2_hi = {
            let h = d_m.enclose_f64().1;
            (h * h).next_up()
        };
        for (aa, outline) in atoms.iter().zip(&outlines) {
            // Atoms in triangles whose certified boxes are farther apart than d_M: at least
            // d_M apart (`proofs/double-filters.md`, "far atom pairs").
            let (ta, tb) = (
                tri.triangles()[ra.triangle],
                tri.triangles()[aa.atom.triangle],
            );
            if dm2_hi.is_finite()
                && (vertices.triangles_apart_f64(ta, tb, dm2_hi) || ra.apart_f64(&aa.atom, dm2_hi))
            {
                atom_distances.push(AtomSetDistance::AtLeastBound);
                continue;
            }
            let (Some(or), Some(oa)) = (
                rho_outline.get_or_init(|| Outline::of(&rho.atom)),
                outline.get_or_init(|| Outline::of(&aa.atom)),
            ) else {
                return Ok(None);
            };
            let Some(x) = atom_pair_distance_with(&rho, or, aa, oa) else {
                return Ok(None);
            };
            serves &= far(&x);
            atom_distances.push(x);
            if !serves {
                break;
            }
        }
    }
    Ok(Some(RestCheck {
        rest_demand: rest_tris,
        distance,
        atom_distances,
        serves,
    }))
}

//! The law for k intruders (SPEC §6, last paragraph; `proofs/multi-intruder.md` §1): each
//! guard reacts to the most demanding intruder, a_i = max over intruders q of
//! clamp(1 − δ_i^α(p_q)/d_M^i, 0, 1). So guard i stands at v_α while some intruder is in
//! D_i^α, at v_ρ while every intruder is at distance ≥ d_M^i from it, and moves in between.
//!
//! In states this is a maximum over the order rest < moving < active ([`rank`]): the
//! combined state of a guard depends only on the states each intruder alone would give it,
//! which is what lets the verdict combine the single-intruder cells of `verify::partition`
//! (`verify::multi`).

use super::strategy::{GuardLaw, Placement, State, Strategy};
use crate::geom::curve::QPoint;

/// A guard's state in the order of the law: 0 at rest (v_ρ, or a static guard's endpoint),
/// 1 moving, 2 at the active endpoint v_α.
pub fn rank(g: &GuardLaw, st: State) -> u8 {
    let rest = if g.rest == g.segment[0] {
        State::AtV1
    } else {
        State::AtV2
    };
    match st {
        State::Moving => 1,
        s if s == rest => 0,
        _ => 2,
    }
}

/// The state of guard g under k intruders whose single-intruder states are `states`: the
/// one of highest [`rank`] (the most demanding intruder wins). `None` for no intruder.
pub fn combine(g: &GuardLaw, states: impl IntoIterator<Item = State>) -> Option<State> {
    states.into_iter().max_by_key(|&s| rank(g, s))
}

impl Strategy {
    /// Guard i's placement with the intruders at `ps` (rational points of P): the placement
    /// for the intruder with the largest a (the first of equals). `None` when some point is
    /// outside P or there is no intruder.
    pub fn placement_k(&self, i: usize, ps: &[QPoint]) -> Option<Placement> {
        let mut best: Option<Placement> = None;
        for p in ps {
            let pl = self.placement(i, p)?;
            if best.as_ref().is_none_or(|b| pl.a > b.a) {
                best = Some(pl);
            }
        }
        best
    }

    /// Every guard's placement with the intruders at `ps`.
    pub fn placements_k(&self, ps: &[QPoint]) -> Option<Vec<Placement>> {
        (0..self.guards.len())
            .map(|i| self.placement_k(i, ps))
            .collect()
    }

    /// Is intruder `q` of `ps` uncovered with every intruder at its point of `ps`, by a
    /// direct evaluation of the law (every guard placed by the general `placement`, coverage
    /// of every triangle holding `ps[q]`)? `None` when a point is outside P.
    pub fn uncovered_k(
        &self,
        tri: &crate::geom::Triangulation,
        ps: &[QPoint],
        q: usize,
    ) -> Option<bool> {
        let placements = self.placements_k(ps)?;
        let covered = self.covered(tri, &placements);
        Some(self.uncovered(tri, &covered, ps.get(q)?))
    }
}

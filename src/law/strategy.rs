//! The guards' reactive law (SPEC §6), exact at rational points.
//!
//! Guard i with active endpoint α and rest endpoint ρ stands at `v_ρ + a (v_α − v_ρ)` with
//! `a = clamp(1 − δ_i^α(p)/d_M^i, 0, 1)`, `d_M^i = r·|h_i|` and `δ_i^α = dist(·, D_i^α)`. So it
//! is at v_α exactly on D_i^α (δ = 0), at v_ρ exactly where δ ≥ d_M, and moving in between.
//! δ and d_M are `SqrtSum`s where D is made of triangles, and `Real`s where a type-2 atom is
//! nearest (`exact::Value`), so the state is decided exactly and the position is exact.
//!
//! Demand sets: `D_i^j = P_R^j(i)` for guards of types 1 and 3 (a union of triangles); a
//! type-2 guard adds, for each regular triangle t at its active endpoint, the set B_t (see
//! `b_t`): empty, all of t, or a proper part of t, built as a union of convex atoms
//! (`geodesic::atom`, `proofs/atoms.md`) with `--type2 exact` and taken whole with `--type2
//! triangle`. Under `--metric euclidean` the convex pieces are D's triangles (Euclidean
//! distance to a triangle is convex; to a P_R piece it need not be). A B_t cut by three or
//! more co-coverers' level sets is refused ([`StrategyError::Type2Unsupported`]) rather than
//! giving a wrong law.

mod demand;
mod rest_check;

use demand::{b_t, build_atoms, BT};
use rest_check::rest_check_of;

use crate::exact::{NonNegative, Positive, Rational, Real, Sign, SqrtSum, Value};
use crate::geodesic::atom::{Atom, AtomDistance, AtomField, AtomSide};
use crate::geodesic::atom_dist::AtomSetDistance;
use crate::geodesic::{Bound2, Distance, DistanceField, FieldError, Metric, SetDistance};
use crate::geom::curve::QPoint;
use crate::geom::{Polygon, Triangulation};
use crate::guards::classify::Classification;

/// How a type-2 guard's demand takes a regular triangle t (SPEC §5.4(b)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Type2 {
    /// B_t itself.
    #[default]
    Exact,
    /// The whole triangle t whenever B_t is non-empty.
    Triangle,
}

#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StrategyError {
    #[error("the speed ratio must be positive, got {0}")]
    Ratio(String),
    #[error(
        "guard {guard} ({a}-{b}) is type 2 and its demand set B_t in triangle {triangle} (at \
         endpoint {active}) is {reason} (--type2 {})",
        mode.as_str()
    )]
    Type2Unsupported {
        guard: usize,
        a: usize,
        b: usize,
        active: usize,
        mode: Type2,
        triangle: usize,
        reason: &'static str,
    },
    /// A guard whose endpoints coincide (|h_i| = 0): validated scenes have none (their
    /// vertices are distinct), so this is a bug, not an input error.
    #[error("guard {guard} ({a}-{b}) has length 0, so d_M = r·|h| and a = 1 − δ/d_M are undefined (a bug)")]
    DegenerateGuard { guard: usize, a: usize, b: usize },
    #[error(transparent)]
    Field(#[from] FieldError),
}

/// Where a guard stands for one intruder position.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// At v_1 (the first endpoint as listed).
    AtV1,
    Moving,
    AtV2,
}

impl Type2 {
    pub fn as_str(self) -> &'static str {
        match self {
            Type2::Exact => "exact",
            Type2::Triangle => "triangle",
        }
    }
}

/// The edge-connected components of a set of triangles.
fn components(tri: &Triangulation, set: &[usize]) -> Vec<Vec<usize>> {
    let mut seen: std::collections::BTreeSet<usize> = std::collections::BTreeSet::new();
    let member: std::collections::BTreeSet<usize> = set.iter().copied().collect();
    let mut out = Vec::new();
    for &start in set {
        if !seen.insert(start) {
            continue;
        }
        let mut comp = vec![start];
        let mut stack = vec![start];
        while let Some(t) = stack.pop() {
            for nb in tri.neighbors(t) {
                let nb = nb as usize;
                if member.contains(&nb) && seen.insert(nb) {
                    comp.push(nb);
                    stack.push(nb);
                }
            }
        }
        comp.sort_unstable();
        out.push(comp);
    }
    out
}

/// One guard's law.
#[derive(Clone, Debug)]
pub struct GuardLaw {
    pub segment: [usize; 2],
    /// The classification's type (0-3).
    pub gtype: u8,
    pub rest: usize,
    pub active: Option<usize>,
    /// `|h_i|²`, > 0 by its type (a guard's endpoints are distinct).
    pub length2: Positive,
    /// `d_M = r·|h_i|`.
    pub d_m: SqrtSum,
    /// `d_M² = r²·|h_i|²`, for [`Strategy::fixed_state`].
    pub(crate) d_m2: Bound2,
    /// The triangles of D_i^α (sorted), empty for a static guard.
    pub demand: Vec<usize>,
    /// D_i^α as convex pieces: the P_R pieces (edge-connected, geodesically convex; under
    /// `--metric euclidean` each P_R triangle) and each triangle added for a set B_t.
    pub pieces: Vec<Vec<usize>>,
    piece_fields: std::sync::OnceLock<Result<Vec<DistanceField>, FieldError>>,
    /// For a two-sided guard: whether it also serves its rest demand D_i^ρ, i.e.
    /// `dist(D^ρ, D^α) >= d_M` (SPEC §6, `proofs/law.md` §3), with the closest pair.
    pub rest_check: RestStatus,
    field: Option<DistanceField>,
    /// The atoms of a type-2 guard's sets B_t that are proper parts of their triangles
    /// (`--type2 exact`), each with its own field; δ_i^α is the minimum of `field` and these.
    pub atoms: Vec<AtomField>,
}

/// Whether a guard's two-sided check was made. "Not computed" is its own answer, reported
/// as such and never read as a pass (issue 19 §4).
#[derive(Clone, Debug)]
pub enum RestStatus {
    /// One-sided, or the rest endpoint has no demand: nothing to check.
    NoDemand,
    /// The check, made.
    Checked(Box<RestCheck>),
    /// The rest endpoint's demand could not be built (the reason says which part), so the
    /// check was not made.
    NotComputed(String),
}

impl RestStatus {
    /// The check when it was made.
    pub fn checked(&self) -> Option<&RestCheck> {
        match self {
            RestStatus::Checked(c) => Some(c),
            _ => None,
        }
    }
}

/// The two-sided check of one guard.
#[derive(Clone, Debug)]
pub struct RestCheck {
    /// The triangles of D_i^ρ.
    pub rest_demand: Vec<usize>,
    /// The distance from D^ρ's triangles to D^α's triangles.
    pub distance: SetDistance,
    /// Distances involving atoms, in this order, until the first one below d_M (which decides
    /// `serves = false`; none when `distance` already does): D^ρ's triangles to each atom of
    /// D^α, each atom of D^ρ to D^α's triangles, then for each (rest atom, active atom) either
    /// `AtLeastBound` (at least d_M) or the pair's distance. A pair below d_M is a witness, not
    /// necessarily the closest pair.
    pub atom_distances: Vec<AtomSetDistance>,
    /// `dist(D^ρ, D^α) >= d_M`.
    pub serves: bool,
}

impl GuardLaw {
    /// Unbounded fields of D's convex pieces, built once, on first use by a type-2 demand.
    fn piece_fields(
        &self,
        vertices: &std::sync::Arc<crate::geodesic::Vertices>,
        tri: &Triangulation,
        metric: Metric,
    ) -> Result<&[DistanceField], StrategyError> {
        self.piece_fields
            .get_or_init(|| {
                self.pieces
                    .iter()
                    .map(|p| DistanceField::with_vertices(vertices, tri, p, metric, None))
                    .collect()
            })
            .as_deref()
            .map_err(|e| StrategyError::Field(e.clone()))
    }

    /// The distance field of D_i^α's triangles (None for a static guard); with atoms, δ_i^α
    /// is the minimum of it and theirs ([`GuardLaw::delta`]).
    pub fn field(&self) -> Option<&DistanceField> {
        self.field.as_ref()
    }

    /// δ_i^α(p) exactly, for a rational point p (`None` outside P or for a static guard).
    pub fn delta(&self, p: &QPoint) -> Option<Delta> {
        self.delta_by(|f| f.distance(p), |a| a.distance(p))
    }

    /// [`GuardLaw::delta`] for p strictly inside triangle t (precondition): the same answer,
    /// with t handed to the field and the atoms instead of located by scanning
    /// (`DistanceField::distance_in`, `AtomField::distance_in`).
    pub fn delta_in(&self, p: &QPoint, t: usize) -> Option<Delta> {
        self.delta_by(|f| f.distance_in(p, t), |a| a.distance_in(p, t))
    }

    /// The minimum of the field's answer and the atoms' answers.
    fn delta_by(
        &self,
        field_at: impl FnOnce(&DistanceField) -> Option<Distance>,
        atom_at: impl Fn(&AtomField) -> Option<AtomDistance>,
    ) -> Option<Delta> {
        let field = self.field.as_ref()?;
        let mut best: Option<Value> = match field_at(field)? {
            Distance::Inside => return Some(Delta::Inside),
            Distance::Outside(d) => Some(d.into()),
            Distance::Unreachable | Distance::AtLeastBound => None,
        };
        for atom in &self.atoms {
            match atom_at(atom)? {
                AtomDistance::Inside => return Some(Delta::Inside),
                AtomDistance::Outside(d) => {
                    let d = Value::from(d);
                    best = Some(match best {
                        Some(b) => b.min(d),
                        None => d,
                    });
                }
                AtomDistance::Unreachable | AtomDistance::AtLeastBound => {}
            }
        }
        Some(best.map_or(Delta::Far, Delta::Outside))
    }

    /// s_ext: the level set δ_i^α = d_M, piece by piece, with the triangle each lies in: the
    /// level set of D's triangles (exact segments and arcs) and of each atom (on the `Real`
    /// rung). The union contains the level set of the minimum.
    pub fn s_ext(&self, tri: &Triangulation) -> SExt {
        let mut out = SExt {
            pieces: Vec::new(),
            complete: true,
        };
        let Some(f) = &self.field else {
            return out;
        };
        for t in 0..tri.triangles().len() {
            // Skipping a triangle where the field's level set is certainly empty changes
            // nothing but the time (Euclidean fields test every boundary segment otherwise).
            if !f.level_set_is_empty(t, &self.d_m2) {
                out.pieces.extend(
                    f.level_set(t, &self.d_m)
                        .into_iter()
                        .map(|p| (t, SExtPiece::Exact(p))),
                );
            }
            for a in &self.atoms {
                if a.level_set_is_empty(t, &self.d_m2) {
                    continue;
                }
                match a.level_set(t, &self.d_m) {
                    Some(ps) => out
                        .pieces
                        .extend(ps.into_iter().map(|p| (t, SExtPiece::Real(p)))),
                    None => out.complete = false,
                }
            }
        }
        out
    }
}

/// A piece of s_ext.
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // built once per piece, matched at once
pub enum SExtPiece {
    /// Of the field of D's triangles: `SqrtSum` / `RootPoint` data.
    Exact(crate::geodesic::level::LevelPiece),
    /// Around a type-2 atom: `Real` data.
    Real(crate::geodesic::atom_level::RealLevelPiece),
}

/// A guard's s_ext, and whether every part of it was built (an atom's boundary that doubles
/// could not walk is reported, not guessed).
#[derive(Clone, Debug)]
pub struct SExt {
    pub pieces: Vec<(usize, SExtPiece)>,
    pub complete: bool,
}

/// A guard's position at an intruder position.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Placement {
    pub state: State,
    /// `a`, the fraction of the way from v_ρ to v_α (0 at rest, 1 at the active endpoint).
    pub a: Value,
    pub position: [Value; 2],
    /// `δ_i^α(p)`; `None` for a static guard, when D is unreachable, or where δ >= d_M was
    /// certified without computing δ (the field stops at d_M). K1 except where a type-2 atom
    /// is nearest.
    pub delta: Option<Value>,
}

/// δ_i^α at a point, over the field of D's triangles and the type-2 atoms.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Delta {
    /// In D_i^α.
    Inside,
    Outside(Value),
    /// At least d_M (or D out of reach): the guard rests.
    Far,
}

/// Every guard's law for one ratio and metric.
#[derive(Clone, Debug)]
pub struct Strategy {
    pub ratio: Rational,
    pub metric: Metric,
    pub type2: Type2,
    pub guards: Vec<GuardLaw>,
    pub(crate) points: Vec<QPoint>,
    /// `ratio`, with its sign in the type (checked once in [`Strategy::new`]).
    positive_ratio: Positive,
}

impl Strategy {
    pub fn new(
        poly: &Polygon,
        tri: &Triangulation,
        c: &Classification,
        ratio: &Rational,
        metric: Metric,
        type2: Type2,
    ) -> Result<Strategy, StrategyError> {
        let Some(positive_ratio) = Positive::new(ratio.clone()) else {
            return Err(StrategyError::Ratio(
                crate::exact::rational::format_rational(ratio),
            ));
        };
        let points: Vec<QPoint> = (0..poly.n()).map(|i| poly.point(i)).collect();
        let vertices = crate::geodesic::Vertices::of(poly);
        // Type-2 demands read their co-coverers' laws, which are resolved earlier (SPEC §5.4):
        // build every other law first, then the type-2 ones in resolution order.
        let n = c.guards.len();
        let mut build_order: Vec<usize> = (0..n).filter(|&i| c.guards[i].gtype != 2).collect();
        build_order.extend(
            c.order
                .iter()
                .copied()
                .filter(|&i| c.guards.get(i).is_some_and(|g| g.gtype == 2)),
        );
        build_order.extend((0..n).filter(|&i| c.guards[i].gtype == 2 && !c.order.contains(&i)));
        let mut laws: Vec<Option<GuardLaw>> = vec![None; n];
        for &i in &build_order {
            let g = &c.guards[i];
            let [a, b] = g.segment;
            let Some(length2) = NonNegative::distance2(&points[a], &points[b]).positive() else {
                return Err(StrategyError::DegenerateGuard { guard: i, a, b });
            };
            let d_m = length2.scaled_sqrt(&positive_ratio);
            let (demand, pieces, field, rest_check, atoms) = match g.active {
                None => (
                    Vec::new(),
                    Vec::new(),
                    None,
                    RestStatus::NoDemand,
                    Vec::new(),
                ),
                Some(alpha) => {
                    let j = usize::from(g.segment[1] == alpha);
                    let mut demand = g.p_r[j].clone();
                    // Convex pieces: geodesically, the edge-connected parts of P_R; in the
                    // Euclidean metric, its triangles.
                    let mut pieces = match metric {
                        Metric::Geodesic => components(tri, &g.p_r[j]),
                        Metric::Euclidean => g.p_r[j].iter().map(|&t| vec![t]).collect(),
                    };
                    // Only type-2 demands hold sets B_t (SPEC §5.4(b)); types 1 and 3 demand P_R.
                    let regular: &[crate::guards::classify::RegularDemand] =
                        if g.gtype == 2 { &g.regular[j] } else { &[] };
                    let mut atoms: Vec<AtomField> = Vec::new();
                    for rd in regular {
                        let bt = b_t(&laws, tri, rd, &vertices, metric)?;
                        let refuse = |reason: &'static str| StrategyError::Type2Unsupported {
                            guard: i,
                            a,
                            b,
                            active: alpha,
                            mode: type2,
                            triangle: rd.triangle,
                            reason,
                        };
                        match bt {
                            BT::Empty => {}
                            BT::Whole => {
                                demand.push(rd.triangle);
                                pieces.push(vec![rd.triangle]);
                            }
                            BT::Partial(_) if type2 == Type2::Triangle => {
                                demand.push(rd.triangle);
                                pieces.push(vec![rd.triangle]);
                            }
                            BT::Partial(list) => {
                                let Some(built) =
                                    build_atoms(&laws, &vertices, tri, rd.triangle, &list, metric)?
                                else {
                                    return Err(refuse("a proper part of the triangle whose co-coverer fields are missing"));
                                };
                                atoms.extend(built.into_iter().map(|atom| {
                                    AtomField::new(&vertices, tri, atom, metric, Some(d_m.clone()))
                                }));
                            }
                            BT::Unknown => {
                                return Err(refuse(
                                    "cut by three or more co-coverers' level sets, which this \
                                     version does not build",
                                ));
                            }
                        }
                    }
                    demand.sort_unstable();
                    demand.dedup();
                    // δ matters only below d_M: beyond it the guard rests.
                    let field = DistanceField::with_vertices(
                        &vertices,
                        tri,
                        &demand,
                        metric,
                        Some(d_m.clone()),
                    )?;
                    // Two-sided: the rest endpoint has a demand too: P_R, and for type 2 the
                    // sets B_t of its regular triangles (`proofs/atoms.md` §6).
                    let k = 1 - j;
                    let rest_regular: &[crate::guards::classify::RegularDemand] =
                        if g.gtype == 2 { &g.regular[k] } else { &[] };
                    let rest_check = if g.p_r[k].is_empty() && rest_regular.is_empty() {
                        RestStatus::NoDemand
                    } else {
                        let mut rest_tris = g.p_r[k].clone();
                        let mut rest_atoms: Vec<Atom> = Vec::new();
                        let mut unbuilt: Option<String> = None;
                        for rd in rest_regular {
                            match b_t(&laws, tri, rd, &vertices, metric)? {
                                BT::Empty => {}
                                BT::Whole => rest_tris.push(rd.triangle),
                                BT::Partial(_) if type2 == Type2::Triangle => {
                                    rest_tris.push(rd.triangle)
                                }
                                BT::Partial(list) => {
                                    match build_atoms(
                                        &laws,
                                        &vertices,
                                        tri,
                                        rd.triangle,
                                        &list,
                                        metric,
                                    )? {
                                        Some(built) => rest_atoms.extend(built),
                                        None => {
                                            unbuilt.get_or_insert(format!(
                                                "the atoms of B_t in triangle {} could not be built",
                                                rd.triangle
                                            ));
                                        }
                                    }
                                }
                                BT::Unknown => {
                                    unbuilt.get_or_insert(format!(
                                        "B_t in triangle {} is not determined (a co-coverer's law is not known)",
                                        rd.triangle
                                    ));
                                }
                            }
                        }
                        rest_tris.sort_unstable();
                        rest_tris.dedup();
                        match unbuilt {
                            Some(why) => RestStatus::NotComputed(why),
                            None => rest_check_of(
                                &vertices,
                                tri,
                                metric,
                                &d_m,
                                &field,
                                &atoms,
                                rest_tris,
                                &rest_atoms,
                            )?
                            .map_or_else(
                                || {
                                    RestStatus::NotComputed(
                                        "an atom's boundary could not be walked".to_string(),
                                    )
                                },
                                |c| RestStatus::Checked(Box::new(c)),
                            ),
                        }
                    };
                    (demand, pieces, Some(field), rest_check, atoms)
                }
            };
            laws[i] = Some(GuardLaw {
                segment: g.segment,
                gtype: g.gtype,
                rest: g.rest,
                active: g.active,
                d_m2: Bound2::new(ratio * ratio * length2.get()),
                length2,
                d_m,
                demand,
                pieces,
                piece_fields: std::sync::OnceLock::new(),
                rest_check,
                field,
                atoms,
            });
        }
        let guards: Vec<GuardLaw> = laws.into_iter().flatten().collect();
        Ok(Strategy {
            ratio: ratio.clone(),
            metric,
            type2,
            guards,
            points,
            positive_ratio,
        })
    }

    /// The speed ratio r = v_e / v_g (the same number as `ratio`), > 0 by its type.
    pub fn positive_ratio(&self) -> &Positive {
        &self.positive_ratio
    }

    /// Guard `i`'s placement for the intruder at p (a rational point of P); `None` when p is
    /// outside P.
    pub fn placement(&self, i: usize, p: &QPoint) -> Option<Placement> {
        let g = self.guards.get(i)?;
        self.place(g, || g.delta(p))
    }

    /// [`Strategy::placement`] for p strictly inside triangle t (precondition: the caller
    /// knows it, e.g. a cell sample; checked in debug builds only, never in release): the
    /// same `Placement`, without locating p by scanning every triangle. Strictly inside t, p
    /// lies in no other closed triangle, so the triangle `placement` would locate is t and p
    /// is in D iff t is (`GuardLaw::delta_in`). On t's boundary use `placement`.
    pub fn placement_in(&self, i: usize, p: &QPoint, t: usize) -> Option<Placement> {
        let g = self.guards.get(i)?;
        self.place(g, || g.delta_in(p, t))
    }

    /// The state of [`Strategy::placement_in`]`(i, p, t)` (same precondition: p strictly
    /// inside t), without computing the position when only the state is needed. Euclidean
    /// guards compare δ² with d_M² = r²|h|² part by part (`DistanceField::euclidean_below`,
    /// `AtomField::euclidean_side_in`, mostly by certified doubles), which is the comparison
    /// `d >= d_M` of the law, δ being the least of `√dist(p, ∂D)²` and the atoms'
    /// `√dist(p, A)²` outside D and the atoms; geodesic guards go through `placement_in`.
    pub fn state_in(&self, i: usize, p: &QPoint, t: usize) -> Option<State> {
        let g = self.guards.get(i)?;
        let state_at = |v: usize| {
            if v == g.segment[0] {
                State::AtV1
            } else {
                State::AtV2
            }
        };
        let Some(alpha) = g.active else {
            return Some(state_at(g.rest));
        };
        let field = g.field.as_ref()?;
        if self.metric != Metric::Euclidean || g.d_m.is_zero() {
            return self.placement_in(i, p, t).map(|pl| pl.state);
        }
        if t >= field.triangle_count() {
            return None;
        }
        debug_assert!(
            field.strictly_inside(t, p),
            "state_in: {p:?} not strictly inside {t}"
        );
        if field.in_source(t) {
            return Some(state_at(alpha));
        }
        // δ = min(dist(p, ∂D), dist(p, A) over the atoms): at v_α where some atom holds p,
        // moving where some part is below d_M, else at rest (δ >= d_M, or unreachable).
        let mut below = false;
        for a in &g.atoms {
            match a.euclidean_side_in(p, t, &g.d_m2)? {
                AtomSide::Inside => return Some(state_at(alpha)),
                AtomSide::Below => below = true,
                AtomSide::NotBelow => {}
            }
        }
        if !below {
            below = field.euclidean_below(p, &g.d_m2) == Some(true);
        }
        Some(if below {
            State::Moving
        } else {
            state_at(g.rest)
        })
    }

    /// Guard i's state on the whole interior of triangle t, when it is constant there and
    /// known without evaluating δ at a point; `None` when unsure (then evaluate
    /// [`Strategy::placement_in`] at a point of t). Exact: `Some(st)` implies
    /// `placement_in(i, p, t)` (so `placement(i, p)`) has state st at every rational p
    /// strictly inside t. The cases, mirroring `place` branch by branch:
    /// - a static guard: always at rest;
    /// - t ⊂ D_i^α: δ = 0 on t (`Inside`): at the active endpoint;
    /// - the field of D's triangles and every atom's field `rests_on` t for `d_M²`: each
    ///   answers `Unreachable`, `AtLeastBound` or a value `>= d_M` at every point of int t, so
    ///   δ_i^α is `Far` or `>= d_M`: at rest.
    ///
    /// Guards whose field reaches t (moving somewhere in t, or at rest by values that only a
    /// point evaluation gives) get `None`.
    pub fn fixed_state(&self, i: usize, t: usize) -> Option<State> {
        let g = self.guards.get(i)?;
        let state_at = |v: usize| {
            if v == g.segment[0] {
                State::AtV1
            } else {
                State::AtV2
            }
        };
        let Some(alpha) = g.active else {
            return Some(state_at(g.rest));
        };
        let field = g.field.as_ref()?;
        if t >= field.triangle_count() {
            return None;
        }
        if field.in_source(t) {
            return Some(state_at(alpha));
        }
        if g.d_m.is_zero() {
            return None; // never for a valid law (r > 0, |h| > 0): not worth a case
        }
        // d_M = r·|h|, so d_M² = r²·|h|² (`d_m2`), rational.
        (field.rests_on(t, &g.d_m2) && g.atoms.iter().all(|a| a.rests_on(t, &g.d_m2)))
            .then(|| state_at(g.rest))
    }

    /// The law at p for guard g, given δ_g^α(p) on demand (not asked for a static guard).
    fn place(&self, g: &GuardLaw, delta: impl FnOnce() -> Option<Delta>) -> Option<Placement> {
        let at = |v: usize| -> [Value; 2] {
            let q = &self.points[v];
            [
                SqrtSum::from_rational(q[0].clone()).into(),
                SqrtSum::from_rational(q[1].clone()).into(),
            ]
        };
        let state_at = |v: usize| {
            if v == g.segment[0] {
                State::AtV1
            } else {
                State::AtV2
            }
        };
        let rest = |delta: Option<Value>| Placement {
            state: state_at(g.rest),
            a: Value::zero(),
            position: at(g.rest),
            delta,
        };
        let Some(alpha) = g.active else {
            return Some(rest(None));
        };
        let d = match delta()? {
            Delta::Inside => {
                return Some(Placement {
                    state: state_at(alpha),
                    a: Value::one(),
                    position: at(alpha),
                    delta: Some(Value::zero()),
                })
            }
            Delta::Far => return Some(rest(None)),
            Delta::Outside(d) => d,
        };
        let d_m: Value = g.d_m.clone().into();
        if d >= d_m {
            return Some(rest(Some(d)));
        }
        // a = 1 − δ/(r|h|) = 1 − δ·|h|/(r|h|²): division by a rational only.
        let h = g.length2.sqrt();
        let scale = self.positive_ratio.mul(&g.length2);
        let (vr, va) = (&self.points[g.rest], &self.points[alpha]);
        let (a, position) = match &d {
            Value::K1(d) => {
                let a = SqrtSum::one() - (d * &h).div_positive(&scale);
                let position = [0, 1].map(|k| {
                    Value::K1(
                        SqrtSum::from_rational(vr[k].clone()) + a.mul_rational(&(&va[k] - &vr[k])),
                    )
                });
                (Value::K1(a), position)
            }
            Value::Real(d) => {
                let a = Real::one().sub(&d.mul(&Real::from_sqrt_sum(&h)).div_positive(&scale));
                let position = [0, 1].map(|k| {
                    Value::Real(
                        Real::from_rational(vr[k].clone())
                            .add(&a.mul(&Real::from_rational(&va[k] - &vr[k]))),
                    )
                });
                (Value::Real(a), position)
            }
        };
        Some(Placement {
            state: State::Moving,
            a,
            position,
            delta: Some(d),
        })
    }

    /// Triangles covered when the guards stand as placed (SPEC §5.5): a guard at a vertex
    /// covers the triangles at that vertex; a guard anywhere on h_i covers the triangles having
    /// h_i as an edge.
    /// Is the triangle with vertices `tv` covered when the guards are in `states`: some guard
    /// on its boundary, anywhere on h_i when h_i is an edge of it, else at one of its vertices
    /// (SPEC §5.5).
    pub fn triangle_covered(&self, tv: [u32; 3], states: &[State]) -> bool {
        self.guards.iter().zip(states).any(|(g, st)| {
            let has = |v: usize| tv.contains(&(v as u32));
            let [a, b] = g.segment;
            (has(a) && has(b))
                || match st {
                    State::AtV1 => has(a),
                    State::AtV2 => has(b),
                    State::Moving => false,
                }
        })
    }

    pub fn covered(&self, tri: &Triangulation, placements: &[Placement]) -> Vec<usize> {
        let mut covered = vec![false; tri.triangles().len()];
        for (g, pl) in self.guards.iter().zip(placements) {
            let [a, b] = g.segment;
            let at = match pl.state {
                State::AtV1 => Some(a),
                State::AtV2 => Some(b),
                State::Moving => None,
            };
            if let Some(v) = at {
                for &t in tri.fan(v) {
                    covered[t as usize] = true;
                }
            }
            for (t, tv) in tri.triangles().iter().enumerate() {
                let has = |x: usize| tv.contains(&(x as u32));
                if has(a) && has(b) {
                    covered[t] = true;
                }
            }
        }
        (0..covered.len()).filter(|&t| covered[t]).collect()
    }

    /// The polygon's vertices, by index.
    pub fn points(&self) -> &[QPoint] {
        &self.points
    }

    /// Is p uncovered: no closed triangle holding p is covered?
    pub fn uncovered(&self, tri: &Triangulation, covered: &[usize], p: &QPoint) -> bool {
        use crate::exact::predicates::orient2d_rational;
        !tri.triangles().iter().enumerate().any(|(t, tv)| {
            let [a, b, c] = tv.map(|v| &self.points[v as usize]);
            covered.binary_search(&t).is_ok()
                && orient2d_rational(a, b, p) != Sign::Negative
                && orient2d_rational(b, c, p) != Sign::Negative
                && orient2d_rational(c, a, p) != Sign::Negative
        })
    }
}

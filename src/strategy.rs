//! The guards' reactive law (SPEC §6), exact at rational points.
//!
//! Guard i with active endpoint α and rest endpoint ρ stands at `v_ρ + a (v_α − v_ρ)` with
//! `a = clamp(1 − δ_i^α(p)/d_M^i, 0, 1)`, `d_M^i = r·|h_i|` and `δ_i^α = dist(·, D_i^α)`. So it
//! is at v_α exactly on D_i^α (δ = 0), at v_ρ exactly where δ ≥ d_M, and moving in between.
//! δ and d_M are `SqrtSum`s, so the state is decided exactly and the position has `SqrtSum`
//! coordinates.
//!
//! Demand sets: `D_i^j = P_R^j(i)` for guards of types 1 and 3 (a union of triangles); a
//! type-2 guard adds, for each regular triangle t at its active endpoint, the set B_t (see
//! `b_t`): built exactly when it is empty or all of t; a proper part of t is taken whole
//! with `--type2 triangle` and refused ([`StrategyError::Type2Unsupported`]) with `--type2
//! exact`, as is a B_t cut by three or more co-coverers' level sets, rather than giving a wrong
//! law.

use crate::classify::Classification;
use crate::exact::{Rational, Sign, SqrtSum};
use crate::geodesic::{Distance, DistanceField, FieldError, Metric, SetDistance};
use crate::geom::curve::QPoint;
use crate::geom::{Polygon, Triangulation};

/// How a type-2 guard's demand takes a regular triangle t (SPEC §5.4(b)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum, serde::Serialize)]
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
         endpoint {active}) is {reason}; this version builds B_t when it is empty or the whole \
         triangle (--type2 {})",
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
    #[error(transparent)]
    Field(#[from] FieldError),
}

/// Where a guard stands for one intruder position.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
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

/// What B_t = closure(t ∩ ⋂ NotAt(l, a)) is, for a regular triangle t.
enum BT {
    Empty,
    /// B_t = t.
    Whole,
    /// A non-empty proper part of t (one co-coverer's level set cuts t).
    Partial,
    /// Three or more co-coverers' level sets meet t (or two, in the Euclidean metric): not
    /// decided by this version.
    Unknown,
}

/// B_t from the co-coverers' laws (SPEC §5.4(b)). For a co-coverer l and vertex v = v_a(l):
/// a static l is never away from its rest, so NotAt is empty at its rest and vacuous at the
/// other end; at l's active endpoint NotAt = {δ_l > 0}, which holds on all of t's interior
/// unless t ⊂ D_l (D_l is a union of triangles); at l's rest NotAt = {δ_l < d_M^l}. With one
/// such sublevel set, `int t ∩ {δ < c}` is non-empty iff min over t of δ < c, and dense in t
/// iff δ <= c at t's vertices (δ is convex along segments inside t, a distance to a
/// geodesically convex set, so its maximum over t is at a vertex).
fn b_t(
    laws: &[Option<GuardLaw>],
    tri: &Triangulation,
    rd: &crate::classify::RegularDemand,
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    metric: Metric,
) -> Result<BT, StrategyError> {
    let t = rd.triangle;
    let mut sublevel: Vec<&GuardLaw> = Vec::new();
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
            Some(_) => sublevel.push(law),
        }
    }
    let Some(law) = (match sublevel.len() {
        0 => return Ok(BT::Whole),
        1 => sublevel.first().copied(),
        2 => return Ok(b_t_pair(tri, t, sublevel[0], sublevel[1], vertices, metric)),
        _ => return Ok(BT::Unknown),
    }) else {
        return Ok(BT::Unknown);
    };
    let Some(field) = &law.field else {
        return Ok(BT::Unknown);
    };
    let below = match field.distance_to_triangles(&[t]) {
        SetDistance::Touching(_) => true,
        SetDistance::Apart { distance, .. } => distance < law.d_m,
        SetDistance::AtLeastBound | SetDistance::Unreachable => false,
    };
    if !below {
        return Ok(BT::Empty);
    }
    let whole = law
        .piece_fields(vertices, tri, metric)
        .is_some_and(|fs| dense_on(law, fs, tri, t));
    Ok(if whole { BT::Whole } else { BT::Partial })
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

/// B_t under two sublevel constraints: non-empty iff some pair of convex pieces passes the
/// edge or split-point test (`geodesic::pair`, geodesic metric only); the whole of t when
/// each constraint has a piece within its d_M at all three vertices.
fn b_t_pair(
    tri: &Triangulation,
    t: usize,
    l1: &GuardLaw,
    l2: &GuardLaw,
    vertices: &std::sync::Arc<crate::geodesic::Vertices>,
    metric: Metric,
) -> BT {
    use crate::geodesic::pair::{pair_nonempty, Constraint};
    if metric != Metric::Geodesic {
        return BT::Unknown; // the pair test relies on geodesic convexity
    }
    let (Some(f1), Some(f2)) = (
        l1.piece_fields(vertices, tri, metric),
        l2.piece_fields(vertices, tri, metric),
    ) else {
        return BT::Unknown;
    };
    if dense_on(l1, f1, tri, t) && dense_on(l2, f2, tri, t) {
        return BT::Whole;
    }
    for (fa, pa) in f1.iter().zip(&l1.pieces) {
        for (fb, pb) in f2.iter().zip(&l2.pieces) {
            let a = Constraint {
                field: fa,
                piece: pa,
                c: &l1.d_m,
                w: &l1.length2,
            };
            let b = Constraint {
                field: fb,
                piece: pb,
                c: &l2.d_m,
                w: &l2.length2,
            };
            if pair_nonempty(t, &a, &b) {
                return BT::Partial;
            }
        }
    }
    BT::Empty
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
    /// `|h_i|²`.
    pub length2: Rational,
    /// `d_M = r·|h_i|`.
    pub d_m: SqrtSum,
    /// The triangles of D_i^α (sorted), empty for a static guard.
    pub demand: Vec<usize>,
    /// D_i^α as convex pieces: the P_R pieces (edge-connected, geodesically convex) and each
    /// triangle added for a set B_t.
    pub pieces: Vec<Vec<usize>>,
    piece_fields: std::sync::OnceLock<Option<Vec<DistanceField>>>,
    /// For a two-sided guard: whether it also serves its rest demand D_i^ρ, i.e.
    /// `dist(D^ρ, D^α) >= d_M` (SPEC §6, `proofs/law.md` §3), with the closest pair.
    pub rest_check: Option<RestCheck>,
    field: Option<DistanceField>,
}

/// The two-sided check of one guard.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RestCheck {
    /// The triangles of D_i^ρ.
    pub rest_demand: Vec<usize>,
    pub distance: SetDistance,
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
    ) -> Option<&[DistanceField]> {
        self.piece_fields
            .get_or_init(|| {
                self.pieces
                    .iter()
                    .map(|p| DistanceField::with_vertices(vertices, tri, p, metric, None).ok())
                    .collect()
            })
            .as_deref()
    }

    /// The distance field of D_i^α (None for a static guard).
    pub fn field(&self) -> Option<&DistanceField> {
        self.field.as_ref()
    }

    /// s_ext: the level set δ_i^α = d_M, piece by piece, with the triangle each lies in.
    pub fn s_ext(&self, tri: &Triangulation) -> Vec<(usize, crate::geodesic::level::LevelPiece)> {
        let Some(f) = &self.field else {
            return Vec::new();
        };
        (0..tri.triangles().len())
            .flat_map(|t| f.level_set(t, &self.d_m).into_iter().map(move |p| (t, p)))
            .collect()
    }
}

/// A guard's position at an intruder position.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Placement {
    pub state: State,
    /// `a`, the fraction of the way from v_ρ to v_α (0 at rest, 1 at the active endpoint).
    pub a: SqrtSum,
    pub position: [SqrtSum; 2],
    /// `δ_i^α(p)`; `None` for a static guard, when D is unreachable, or where δ >= d_M was
    /// certified without computing δ (the field stops at d_M).
    pub delta: Option<SqrtSum>,
}

/// Every guard's law for one ratio and metric.
#[derive(Clone, Debug)]
pub struct Strategy {
    pub ratio: Rational,
    pub metric: Metric,
    pub type2: Type2,
    pub guards: Vec<GuardLaw>,
    points: Vec<QPoint>,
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
        if *ratio <= Rational::from_integer(0.into()) {
            return Err(StrategyError::Ratio(
                crate::exact::rational::format_rational(ratio),
            ));
        }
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
            let d = [&points[b][0] - &points[a][0], &points[b][1] - &points[a][1]];
            let length2 = &d[0] * &d[0] + &d[1] * &d[1];
            let d_m =
                SqrtSum::scaled_sqrt(ratio.clone(), &length2).unwrap_or_else(|_| SqrtSum::zero());
            let (demand, pieces, field, rest_check) = match g.active {
                None => (Vec::new(), Vec::new(), None, None),
                Some(alpha) => {
                    let j = usize::from(g.segment[1] == alpha);
                    let mut demand = g.p_r[j].clone();
                    let mut pieces = components(tri, &g.p_r[j]);
                    // Only type-2 demands hold sets B_t (SPEC §5.4(b)); types 1 and 3 demand P_R.
                    let regular: &[crate::classify::RegularDemand] =
                        if g.gtype == 2 { &g.regular[j] } else { &[] };
                    for rd in regular {
                        let bt = b_t(&laws, tri, rd, &vertices, metric)?;
                        match bt {
                            BT::Empty => {}
                            BT::Whole => {
                                demand.push(rd.triangle);
                                pieces.push(vec![rd.triangle]);
                            }
                            BT::Partial if type2 == Type2::Triangle => {
                                demand.push(rd.triangle);
                                pieces.push(vec![rd.triangle]);
                            }
                            BT::Partial | BT::Unknown => {
                                let reason = if type2 == Type2::Exact && !matches!(bt, BT::Unknown)
                                {
                                    "a proper part of the triangle (--type2 triangle takes whole triangles)"
                                } else {
                                    "cut by three or more co-coverers' level sets (or two, in the Euclidean metric)"
                                };
                                return Err(StrategyError::Type2Unsupported {
                                    guard: i,
                                    a,
                                    b,
                                    active: alpha,
                                    mode: type2,
                                    triangle: rd.triangle,
                                    reason,
                                });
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
                    // Two-sided: the rest endpoint has an unsafe zone too (its demand is P_R;
                    // a type-2 rest demand with regular triangles also holds B_t sets, not
                    // checked here).
                    let k = 1 - j;
                    let rest_check = (!g.p_r[k].is_empty()
                        && (g.gtype != 2 || g.regular[k].is_empty()))
                    .then(|| {
                        let distance = field.distance_to_triangles(&g.p_r[k]);
                        let serves = match &distance {
                            SetDistance::Touching(_) => false,
                            SetDistance::Apart { distance, .. } => *distance >= d_m,
                            SetDistance::AtLeastBound | SetDistance::Unreachable => true,
                        };
                        RestCheck {
                            rest_demand: g.p_r[k].clone(),
                            distance,
                            serves,
                        }
                    });
                    (demand, pieces, Some(field), rest_check)
                }
            };
            laws[i] = Some(GuardLaw {
                segment: g.segment,
                gtype: g.gtype,
                rest: g.rest,
                active: g.active,
                length2,
                d_m,
                demand,
                pieces,
                piece_fields: std::sync::OnceLock::new(),
                rest_check,
                field,
            });
        }
        let guards: Vec<GuardLaw> = laws.into_iter().flatten().collect();
        Ok(Strategy {
            ratio: ratio.clone(),
            metric,
            type2,
            guards,
            points,
        })
    }

    /// Guard `i`'s placement for the intruder at p (a rational point of P); `None` when p is
    /// outside P.
    pub fn placement(&self, i: usize, p: &QPoint) -> Option<Placement> {
        let g = self.guards.get(i)?;
        let at = |v: usize| -> [SqrtSum; 2] {
            let q = &self.points[v];
            [
                SqrtSum::from_rational(q[0].clone()),
                SqrtSum::from_rational(q[1].clone()),
            ]
        };
        let state_at = |v: usize| {
            if v == g.segment[0] {
                State::AtV1
            } else {
                State::AtV2
            }
        };
        let (Some(alpha), Some(field)) = (g.active, &g.field) else {
            return Some(Placement {
                state: state_at(g.rest),
                a: SqrtSum::zero(),
                position: at(g.rest),
                delta: None,
            });
        };
        let delta = field.distance(p)?;
        let rest = Placement {
            state: state_at(g.rest),
            a: SqrtSum::zero(),
            position: at(g.rest),
            delta: delta.value(),
        };
        let d = match delta {
            Distance::Inside => {
                return Some(Placement {
                    state: state_at(alpha),
                    a: SqrtSum::one(),
                    position: at(alpha),
                    delta: Some(SqrtSum::zero()),
                })
            }
            Distance::Unreachable | Distance::AtLeastBound => return Some(rest),
            Distance::Outside(d) => d,
        };
        if (&d - &g.d_m).sign() != Sign::Negative {
            return Some(rest);
        }
        // a = 1 − δ/(r|h|) = 1 − δ·|h|/(r|h|²): division by a rational only.
        let h = SqrtSum::sqrt(&g.length2).unwrap_or_else(|_| SqrtSum::zero());
        let a = SqrtSum::one()
            - (&d * &h)
                .div_rational(&(&self.ratio * &g.length2))
                .unwrap_or_else(|_| SqrtSum::zero());
        let (vr, va) = (&self.points[g.rest], &self.points[alpha]);
        let position = [
            SqrtSum::from_rational(vr[0].clone()) + a.mul_rational(&(&va[0] - &vr[0])),
            SqrtSum::from_rational(vr[1].clone()) + a.mul_rational(&(&va[1] - &vr[1])),
        ];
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

//! `vigil curves`: every guard's demand sets and critical curves at a ratio.

use super::options::{GuardArg, Input, LawOpts, OutputOpts, RatioArg};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::exact::rational::format_rational;
use crate::law::strategy::{RestStatus, Strategy};
use crate::output::{count, human, real_point, root_point, Num, HUMAN_DIGITS};
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub ratio: RatioArg,
    #[command(flatten)]
    pub law: LawOpts,
    #[command(flatten)]
    pub guards: GuardArg,
    #[command(flatten)]
    pub out: OutputOpts,
}

/// One piece of s_ext (the level set δ = d_M) in one triangle.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
enum Piece {
    Segment {
        triangle: usize,
        from: [Num; 2],
        to: [Num; 2],
    },
    Arc {
        triangle: usize,
        center: [Num; 2],
        radius: Num,
        start: [Num; 2],
        end: [Num; 2],
        /// "ccw" or "cw", from start to end.
        orientation: &'static str,
        full_circle: bool,
    },
}

/// A distance between two point sets: `kind` is "touching" (distance 0 at `pair`),
/// "apart" (`value` at `pair`), "at_least_d_m" (no closer than d_M) or "unreachable".
#[derive(Serialize)]
pub(super) struct SetDistance {
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    value: Option<Num>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pair: Option<[[Num; 2]; 2]>,
}

/// A two-sided guard's check of its rest demand (absent without one): whether the active
/// endpoint's demand stays at least d_M from the rest demand, or why it was not computed.
#[derive(Serialize)]
pub(super) struct RestDemand {
    computed: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    triangles: Option<Vec<usize>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    serves: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    distance: Option<SetDistance>,
    /// The distances to each type-2 atom of the demand.
    #[serde(skip_serializing_if = "Option::is_none")]
    atoms: Option<Vec<SetDistance>>,
}

pub(super) fn rest_demand(r: &RestStatus, digits: usize) -> Option<RestDemand> {
    use crate::geodesic::atom_dist::AtomSetDistance as A;
    use crate::geodesic::SetDistance as D;
    let q = |p: &[crate::exact::Rational; 2]| {
        [Num::rational(&p[0], digits), Num::rational(&p[1], digits)]
    };
    let zero = || Num::rational(&crate::exact::Rational::from_integer(0.into()), digits);
    let far = |kind| SetDistance {
        kind,
        value: None,
        pair: None,
    };
    match r {
        RestStatus::NoDemand => None,
        RestStatus::NotComputed(why) => Some(RestDemand {
            computed: false,
            reason: Some(why.clone()),
            triangles: None,
            serves: None,
            distance: None,
            atoms: None,
        }),
        RestStatus::Checked(c) => {
            let distance = match &c.distance {
                D::Touching(p) => SetDistance {
                    kind: "touching",
                    value: Some(zero()),
                    pair: Some([q(p), q(p)]),
                },
                D::Apart { distance, from, to } => SetDistance {
                    kind: "apart",
                    value: Some(Num::sqrt_sum(distance, digits)),
                    pair: Some([q(from), q(to)]),
                },
                D::AtLeastBound => far("at_least_d_m"),
                D::Unreachable => far("unreachable"),
            };
            let atoms = c
                .atom_distances
                .iter()
                .map(|a| match a {
                    A::Touching(p) => SetDistance {
                        kind: "touching",
                        value: Some(zero()),
                        pair: Some([root_point(p, digits), root_point(p, digits)]),
                    },
                    A::Apart { distance, from, to } => SetDistance {
                        kind: "apart",
                        value: Some(Num::real(distance, digits)),
                        pair: Some([root_point(from, digits), real_point(to, digits)]),
                    },
                    A::AtLeastBound => far("at_least_d_m"),
                    A::Unreachable => far("unreachable"),
                })
                .collect();
            Some(RestDemand {
                computed: true,
                reason: None,
                triangles: Some(c.rest_demand.clone()),
                serves: Some(c.serves),
                distance: Some(distance),
                atoms: Some(atoms),
            })
        }
    }
}

/// A type-2 demand atom B_t: a convex piece of a regular triangle, cut by its co-coverers.
#[derive(Serialize)]
struct Atom {
    triangle: usize,
    co_coverers: Vec<CoCoverer>,
    vertices: Vec<[Num; 2]>,
}

#[derive(Serialize)]
struct CoCoverer {
    guard: usize,
    segment: [usize; 2],
    piece: usize,
}

#[derive(Serialize)]
struct Guard {
    segment: [usize; 2],
    #[serde(rename = "type")]
    gtype: u8,
    rest: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    active: Option<usize>,
    d_m: Num,
    /// D_i^α: the triangles (or type-2 atoms) the active endpoint serves.
    demand: Vec<usize>,
    s_int: Vec<[usize; 2]>,
    s_ext: Vec<Piece>,
    /// false when s_ext around a type-2 atom could not be built (reported, not guessed).
    s_ext_complete: bool,
    atoms: Vec<Atom>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rest_demand: Option<RestDemand>,
    #[serde(skip)]
    d_m_text: String,
}

#[derive(Serialize)]
struct CurvesReport {
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    guards: Vec<Guard>,
}

/// The law's setting in words: `r = 1/2, geodesic distance, type-2 demand B_t`.
pub(super) fn setting(s: &Strategy) -> String {
    format!(
        "r = {}, {} distance, type-2 demand {}",
        format_rational(&s.ratio),
        match s.metric {
            crate::geodesic::Metric::Geodesic => "geodesic",
            crate::geodesic::Metric::Euclidean => "Euclidean",
        },
        match s.type2 {
            crate::law::strategy::Type2::Exact => "B_t",
            crate::law::strategy::Type2::Triangle => "whole triangles",
        }
    )
}

impl Report for CurvesReport {
    fn text(&self) -> String {
        let mut text = String::new();
        for g in &self.guards {
            text += &format!(
                "guard {}-{} (type {}): rests at {}{}, d_M = {}; D: {}; s_int: {}; s_ext: {}\n",
                g.segment[0],
                g.segment[1],
                g.gtype,
                g.rest,
                g.active
                    .map_or(String::new(), |a| format!(", active at {a}")),
                g.d_m_text,
                count(g.demand.len(), "triangle"),
                if g.s_int.is_empty() {
                    "none".to_string()
                } else {
                    g.s_int
                        .iter()
                        .map(|e| format!("{}-{}", e[0], e[1]))
                        .collect::<Vec<_>>()
                        .join(" ")
                },
                count(g.s_ext.len(), "piece")
            );
            for a in &g.atoms {
                text += &format!(
                    "  B_t atom in triangle {} ({})\n",
                    a.triangle,
                    count(a.vertices.len(), "corner")
                );
            }
            if !g.s_ext_complete {
                text += "  s_ext around an atom could not be built (reported, not guessed)\n";
            }
            match &g.rest_demand {
                None => {}
                Some(RestDemand {
                    serves: Some(serves),
                    ..
                }) => {
                    text += &format!(
                        "  two-sided: {} its rest demand\n",
                        if *serves { "serves" } else { "does not serve" }
                    );
                }
                Some(RestDemand {
                    reason: Some(why), ..
                }) => {
                    text += &format!("  two-sided: rest check not computed ({why})\n");
                }
                Some(_) => {}
            }
        }
        text
    }
}

fn report(
    s: &Strategy,
    c: &crate::guards::classify::Classification,
    tri: &crate::geom::Triangulation,
    digits: usize,
) -> CurvesReport {
    use crate::geodesic::atom_level::RealLevelPiece;
    use crate::geodesic::level::LevelPiece;
    use crate::law::strategy::SExtPiece;
    let q = |x: &crate::exact::Rational| Num::rational(x, digits);
    let guards = s
        .guards
        .iter()
        .zip(&c.guards)
        .map(|(g, gc)| {
            let sext = g.s_ext(tri);
            let s_ext = sext
                .pieces
                .iter()
                .map(|(t, p)| match p {
                    SExtPiece::Exact(LevelPiece::Segment(a, b, _)) => Piece::Segment {
                        triangle: *t,
                        from: root_point(a, digits),
                        to: root_point(b, digits),
                    },
                    SExtPiece::Exact(LevelPiece::Arc(a)) => Piece::Arc {
                        triangle: *t,
                        center: [q(&a.circle().center[0]), q(&a.circle().center[1])],
                        radius: Num::sqrt_sum(&a.circle().radius, digits),
                        start: root_point(a.start(), digits),
                        end: root_point(a.end(), digits),
                        orientation: a.orientation().as_str(),
                        full_circle: a.is_full(),
                    },
                    SExtPiece::Real(RealLevelPiece::Segment(a, b)) => Piece::Segment {
                        triangle: *t,
                        from: real_point(a, digits),
                        to: real_point(b, digits),
                    },
                    SExtPiece::Real(RealLevelPiece::Arc { circle, start, end }) => Piece::Arc {
                        triangle: *t,
                        center: real_point(circle.center(), digits),
                        radius: Num::real(circle.radius(), digits),
                        start: real_point(start, digits),
                        end: real_point(end, digits),
                        orientation: "ccw",
                        full_circle: start.same_point(end),
                    },
                })
                .collect();
            let j = g.active.map(|alpha| usize::from(g.segment[1] == alpha));
            Guard {
                segment: g.segment,
                gtype: g.gtype,
                rest: g.rest,
                active: g.active,
                d_m: Num::sqrt_sum(&g.d_m, digits),
                d_m_text: human(&g.d_m.to_string(), &g.d_m.to_decimal(HUMAN_DIGITS)),
                demand: g.demand.clone(),
                s_int: j.map_or_else(Vec::new, |j| gc.s_int[j].clone()),
                s_ext,
                s_ext_complete: sext.complete,
                atoms: g
                    .atoms
                    .iter()
                    .map(|a| Atom {
                        triangle: a.atom.triangle,
                        co_coverers: a
                            .atom
                            .sources
                            .iter()
                            .filter_map(|&(l, piece)| {
                                s.guards.get(l).map(|x| CoCoverer {
                                    guard: l,
                                    segment: x.segment,
                                    piece,
                                })
                            })
                            .collect(),
                        vertices: a
                            .atom
                            .vertices()
                            .iter()
                            .map(|p| root_point(p, digits))
                            .collect(),
                    })
                    .collect(),
                rest_demand: rest_demand(&g.rest_check, digits),
            }
        })
        .collect();
    CurvesReport {
        ratio: format_rational(&s.ratio),
        metric: s.metric,
        type2: s.type2,
        guards,
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let r = self.ratio.of(p.scene(), &ctx.limits)?;
        let s = p.law(&r, self.law.metric(), self.law.type2())?;
        let rep = report(&s, &p.classification, p.tri(), self.out.digits);
        if !self.out.json {
            super::write_out(out, &format!("{}\n", setting(&s)))?;
        }
        emit(out, "curves", self.out.json, &rep)?;
        Ok(0)
    }
}

//! `vigil law`: the guards' reactive law at one intruder position.

use super::options::{point_arg, GuardArg, Input, LawOpts, OutputOpts, RatioArg};
use super::{emit, Ctx, Report};
use crate::error::{Error, ParseError};
use crate::exact::rational::format_rational;
use crate::law::strategy::State;
use crate::output::{human, point, Num, HUMAN_DIGITS};
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    /// The intruder position X,Y, exact rationals (e.g. 7/3,-1).
    #[arg(long, value_name = "X,Y", allow_hyphen_values = true)]
    pub at: String,
    #[command(flatten)]
    pub ratio: RatioArg,
    #[command(flatten)]
    pub law: LawOpts,
    #[command(flatten)]
    pub guards: GuardArg,
    #[command(flatten)]
    pub out: OutputOpts,
}

#[derive(Serialize)]
struct Guard {
    segment: [usize; 2],
    #[serde(rename = "type")]
    gtype: u8,
    state: State,
    position: [Num; 2],
    /// The fraction of the way from v_ρ to v_α.
    a: Num,
    /// δ_i^α(p), absent for a static guard, an unreachable D, or where δ ≥ d_M was
    /// certified without computing δ.
    #[serde(skip_serializing_if = "Option::is_none")]
    delta: Option<Num>,
    d_m: Num,
    #[serde(skip_serializing_if = "Option::is_none")]
    rest_demand: Option<super::curves::RestDemand>,
    #[serde(skip)]
    text: String,
}

#[derive(Serialize)]
struct LawReport {
    point: [String; 2],
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    guards: Vec<Guard>,
    /// The triangles some guard covers in this configuration.
    covered: Vec<usize>,
    uncovered_point: bool,
    #[serde(skip)]
    setting: String,
}

impl Report for LawReport {
    fn text(&self) -> String {
        let mut out = format!(
            "intruder at ({}, {}); {}\n",
            self.point[0], self.point[1], self.setting
        );
        for g in &self.guards {
            out += &g.text;
        }
        let covered: Vec<String> = self.covered.iter().map(usize::to_string).collect();
        out += &format!(
            "covered triangles: {}\nthe point is {}\n",
            if covered.is_empty() {
                "none".to_string()
            } else {
                covered.join(", ")
            },
            if self.uncovered_point {
                "UNCOVERED"
            } else {
                "covered"
            }
        );
        out
    }
}

/// A guard's state in words: `at 12`, `moving`.
pub(super) fn state_text(segment: [usize; 2], st: State) -> String {
    match st {
        State::AtV1 => format!("at {}", segment[0]),
        State::AtV2 => format!("at {}", segment[1]),
        State::Moving => "moving".to_string(),
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let at = point_arg("--at", &self.at, &ctx.limits)?;
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let r = self.ratio.of(p.scene(), &ctx.limits)?;
        if p.scene().polygon.locate(&at) == crate::exact::predicates::Containment::Outside {
            return Err(Error::Parse(ParseError::new(format!(
                "--at {}: the point ({}, {}) is outside the polygon",
                self.at,
                format_rational(&at[0]),
                format_rational(&at[1])
            ))));
        }
        let s = p.law(&r, self.law.metric(), self.law.type2())?;
        let digits = self.out.digits;
        let placements: Vec<crate::law::strategy::Placement> = (0..s.guards.len())
            .map(|i| {
                s.placement(i, &at)
                    .ok_or_else(|| Error::Internal("a point inside P was not located".into()))
            })
            .collect::<Result<_, _>>()?;
        let covered = s.covered(p.tri(), &placements);
        let uncovered = s.uncovered(p.tri(), &covered, &at);
        let guards = s
            .guards
            .iter()
            .zip(&placements)
            .map(|(g, pl)| {
                let h =
                    |v: &crate::exact::Value| human(&v.to_string(), &v.to_decimal(HUMAN_DIGITS));
                Guard {
                    segment: g.segment,
                    gtype: g.gtype,
                    state: pl.state,
                    position: [
                        Num::value(&pl.position[0], digits),
                        Num::value(&pl.position[1], digits),
                    ],
                    a: Num::value(&pl.a, digits),
                    delta: pl.delta.as_ref().map(|d| Num::value(d, digits)),
                    d_m: Num::sqrt_sum(&g.d_m, digits),
                    rest_demand: super::curves::rest_demand(&g.rest_check, digits),
                    text: format!(
                        "guard {}-{} (type {}): {}, position ({}, {})\n",
                        g.segment[0],
                        g.segment[1],
                        g.gtype,
                        state_text(g.segment, pl.state),
                        h(&pl.position[0]),
                        h(&pl.position[1])
                    ),
                }
            })
            .collect();
        let rep = LawReport {
            point: point(&at),
            ratio: format_rational(&s.ratio),
            metric: s.metric,
            type2: s.type2,
            guards,
            covered,
            uncovered_point: uncovered,
            setting: super::curves::setting(&s),
        };
        emit(out, "law", self.out.json, &rep)?;
        Ok(0)
    }
}

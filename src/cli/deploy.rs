//! `vigil deploy`: the deployment the other commands use.

use super::options::{GuardArg, Input, JsonFlag};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::guards::deploy::{bound, Source, TIE_BREAK};
use crate::output::count;
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub guards: GuardArg,
    #[command(flatten)]
    pub out: JsonFlag,
}

#[derive(Serialize)]
struct Guard {
    segment: [usize; 2],
    /// "edge" (a polygon edge) or "diagonal".
    kind: &'static str,
}

#[derive(Serialize)]
struct DeployReport<'a> {
    n: usize,
    /// floor(n/4), O'Rourke's bound.
    bound: usize,
    guards: Vec<Guard>,
    /// "minimum" (computed by the exact DP) or "given" (the scene's or --guards, checked).
    source: Source,
    tie_break: &'static str,
    triangles: &'a [[u32; 3]],
}

impl Report for DeployReport<'_> {
    fn text(&self) -> String {
        let mut s = format!(
            "{} for {} (O'Rourke's bound floor(n/4) = {}), {}\n",
            count(self.guards.len(), "guard"),
            count(self.n, "vertex"),
            self.bound,
            match self.source {
                Source::Minimum => "an exact minimum complete deployment",
                Source::Given => "as given, checked complete",
            }
        );
        for (i, g) in self.guards.iter().enumerate() {
            let kind = if g.kind == "edge" {
                "polygon edge"
            } else {
                "diagonal"
            };
            s += &format!("  g{i}: {}-{} ({kind})\n", g.segment[0], g.segment[1]);
        }
        s += &format!("tie-break: {}\n", self.tie_break);
        s += &format!(
            "--guards {}\n",
            super::plan::guard_list(self.guards.iter().map(|g| &g.segment))
        );
        s
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let poly = &p.scene().polygon;
        let d = &p.deployment;
        let r = DeployReport {
            n: poly.n(),
            bound: bound(poly.n()),
            guards: d
                .guards
                .iter()
                .map(|&g| Guard {
                    segment: g,
                    kind: if poly.is_edge(g[0], g[1]) {
                        "edge"
                    } else {
                        "diagonal"
                    },
                })
                .collect(),
            source: d.source,
            tie_break: match d.source {
                Source::Minimum => TIE_BREAK,
                Source::Given => "none: the deployment is given and kept as given",
            },
            triangles: p.tri().triangles(),
        };
        emit(out, "deploy", self.out.json, &r)?;
        Ok(0)
    }
}

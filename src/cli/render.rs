//! `vigil render`: the classified scene as SVG, with the law and the verdict at a ratio.

use super::options::{rational_arg, write_to, GuardArg, Input, LawOpts};
use super::Ctx;
use crate::error::Error;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub guards: GuardArg,
    /// Output SVG file; standard output when absent or "-".
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Label the vertices with their input indices.
    #[arg(long)]
    pub vertex_labels: bool,
    /// Also draw the law and the verdict at this speed ratio: s_ext (black), shaded critical
    /// regions, the automaton's regions (one colour each, uncovered cells red) and, when the
    /// intruder escapes, the counterexample path and p*. Without it the scene's ratio is not
    /// used: only the classification is drawn.
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub ratio: Option<String>,
    #[command(flatten)]
    pub law: LawOpts,
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let (poly, tri, c) = (&p.scene().polygon, p.tri(), &p.classification);
        let opts = crate::output::render::RenderOptions {
            vertex_labels: self.vertex_labels,
        };
        let text = match &self.ratio {
            None => crate::output::render::render(poly, tri, c, &opts),
            Some(r) => {
                let r = rational_arg("--ratio", r, &ctx.limits)?;
                let s = p.law(&r, self.law.metric(), self.law.type2())?;
                // With the verdict: regions and, for ESCAPES, the path and p*. Where the
                // cells cannot be built (a refusal), the law alone is drawn, with a note.
                match p.verdict_drawn(&s) {
                    Ok(v) => crate::output::render::render_verdict(poly, tri, c, &opts, &s, &v),
                    Err(Error::Unsupported(why)) => {
                        eprintln!("note: regions not drawn: {why}");
                        crate::output::render::render_law(poly, tri, c, &opts, &s)
                    }
                    Err(e) => return Err(e),
                }
            }
        };
        write_to(self.output.as_ref(), &text, out)?;
        Ok(0)
    }
}

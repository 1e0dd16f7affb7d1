//! `vigil triangulate`: the triangulation, computed or the scene's own checked.

use super::options::{Input, JsonFlag};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::output::count;
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub out: JsonFlag,
}

#[derive(Serialize)]
struct TriangulateReport<'a> {
    n: usize,
    orientation: &'static str,
    method: &'static str,
    /// Counter-clockwise, input vertex indices.
    triangles: &'a [[u32; 3]],
    diagonals: &'a [[u32; 2]],
}

impl Report for TriangulateReport<'_> {
    fn text(&self) -> String {
        use std::fmt::Write as _;
        let mut s = format!(
            "{} by {}: {} and {}\n",
            count(self.n, "vertex"),
            self.method,
            count(self.triangles.len(), "triangle"),
            count(self.diagonals.len(), "diagonal"),
        );
        s += "triangles (counter-clockwise, input vertex indices):\n";
        // write! into the one buffer: 10^5 triangles print without an allocation each.
        for (i, t) in self.triangles.iter().enumerate() {
            let _ = writeln!(s, "  t{i}: {} {} {}", t[0], t[1], t[2]);
        }
        s += "diagonals:";
        for d in self.diagonals {
            let _ = write!(s, " {}-{}", d[0], d[1]);
        }
        s.push('\n');
        s
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let l = self.input.load(&ctx.limits)?;
        let r = TriangulateReport {
            n: l.scene.polygon.n(),
            orientation: l.scene.polygon.input_orientation().as_str(),
            method: l.tri.method().as_str(),
            triangles: l.tri.triangles(),
            diagonals: l.tri.diagonals(),
        };
        emit(out, "triangulate", self.out.json, &r)?;
        Ok(0)
    }
}

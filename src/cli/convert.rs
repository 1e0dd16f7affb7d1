//! `vigil convert`: any input format to vigil-scene/1 JSON, validated.

use super::options::{write_to, Input};
use super::Ctx;
use crate::error::Error;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    /// Output file; standard output when absent or "-".
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let l = self.input.load(&ctx.limits)?;
        write_to(self.output.as_ref(), &crate::io::write_scene(&l.raw), out)?;
        Ok(0)
    }
}

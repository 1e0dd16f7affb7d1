//! `vigil report`: a self-contained HTML page with the picture, the verdict, r_max, the
//! coverage events and an animation.

use super::options::{rational_arg, GuardArg, Input, IntrudersArg, LawOpts, OutputOpts, RatioArg};
use super::simulate_input::{self as input, Adversary};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::exact::rational::format_rational;
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub ratio: RatioArg,
    /// The HTML file to write.
    #[arg(short, long, default_value = "report.html")]
    pub output: PathBuf,
    /// The animated intruder when the verdict is tracked (see `simulate --adversary`); with
    /// --intruders K, intruder q >= 2 walks random:q:6.
    #[arg(
        long,
        value_name = "NAME",
        default_value = "random:1:6",
        allow_hyphen_values = true
    )]
    pub adversary: String,
    #[command(flatten)]
    pub intruders: IntrudersArg,
    /// Relative width of the r_max bracket.
    #[arg(long, value_name = "W", default_value = "1e-6")]
    pub width: String,
    /// Skip r_max.
    #[arg(long)]
    pub no_rmax: bool,
    /// Animation frames (each an exact evaluation of the law), 2 to 240.
    #[arg(long, value_name = "N", default_value_t = 120)]
    pub frames: usize,
    #[command(flatten)]
    pub law: LawOpts,
    #[command(flatten)]
    pub guards: GuardArg,
    #[command(flatten)]
    pub out: OutputOpts,
}

#[derive(Serialize)]
struct ReportSummary {
    /// The page written.
    output: String,
    verdict: &'static str,
    ratio: String,
    /// Coverage events along the animated path.
    events: usize,
    /// r_max on the page (absent with --no-rmax).
    #[serde(skip_serializing_if = "Option::is_none")]
    rmax: Option<super::rmax::RmaxValue>,
    /// What is animated: "the counterexample" or "adversary NAME".
    animation: String,
    #[serde(skip)]
    text: String,
}

impl Report for ReportSummary {
    fn text(&self) -> String {
        self.text.clone()
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        // Checked even when the verdict escapes and the counterexample is animated instead.
        let adv = Adversary::parse(&self.adversary, &ctx.limits)?;
        let width = rational_arg("--width", &self.width, &ctx.limits)?;
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let r = self.ratio.of(p.scene(), &ctx.limits)?;
        let s = p.law(&r, self.law.metric(), self.law.type2())?;
        let k = self.intruders.of(p.scene());
        let rmax = if self.no_rmax {
            None
        } else {
            let opts = crate::rmax::RmaxOptions {
                width,
                metric: self.law.metric(),
                type2: self.law.type2(),
                max_decisions: 200,
                intruders: k,
            };
            Some(super::rmax::search(&p, &opts)?)
        };
        if k >= 2 {
            return self.run_k(&p, &s, k, &adv, rmax.as_ref(), ctx, out);
        }
        let v = p.verdict_drawn(&s)?;
        let (path, animation) = match &v.counterexample {
            Some(ce) => (ce.path.clone(), "the counterexample".to_string()),
            None => (
                input::adversary(
                    &adv,
                    &self.adversary,
                    &s,
                    p.tri(),
                    &super::simulate::start_of(&p)?,
                )?,
                format!("adversary {}", self.adversary),
            ),
        };
        let (poly, tri, c) = (&p.scene().polygon, p.tri(), &p.classification);
        let sim = crate::law::sim::simulate(&s, tri, &path)?;
        let canvas = crate::output::render::Canvas::of(poly);
        let svg = crate::output::render::render_verdict(poly, tri, c, &Default::default(), &s, &v);
        let frames = crate::output::report::frames(
            &s,
            tri,
            &canvas,
            &path,
            self.frames.clamp(2, crate::output::report::MAX_FRAMES),
        );
        let title = format!("vigil report: {}", self.input.name());
        let page = crate::output::report::html(&crate::output::report::ReportParts {
            title: &title,
            svg,
            law: &s,
            run: crate::output::report::Run::One {
                verdict: &v,
                sim: &sim,
            },
            rmax: rmax.as_ref(),
            animation: &animation,
            frames,
            digits: self.out.digits,
        });
        let verdict = if v.tracked() { "tracked" } else { "escapes" };
        let text = format!(
            "wrote {}: {verdict} at r = {}{}, {} animated, {}\n",
            self.output.display(),
            format_rational(&s.ratio),
            rmax.as_ref().map_or(String::new(), |x| format!(
                ", {}",
                super::rmax::rmax_text(&x.rmax)
            )),
            animation,
            crate::output::count(sim.events.len(), "coverage event"),
        );
        self.publish(
            &page,
            verdict,
            &s,
            sim.events.len(),
            rmax.as_ref(),
            tri,
            animation,
            text,
            out,
        )
    }
}

impl Args {
    /// `report --intruders K` for K >= 2: every intruder and its path, the k-intruder law.
    #[allow(clippy::too_many_arguments)]
    fn run_k(
        &self,
        p: &crate::pipeline::Pipeline,
        s: &crate::law::strategy::Strategy,
        k: usize,
        adv: &Adversary,
        rmax: Option<&crate::rmax::RmaxReport>,
        ctx: &Ctx,
        out: &mut dyn std::io::Write,
    ) -> Result<i32, Error> {
        let v = p.verdict_k_drawn(s, k)?;
        let (paths, animation) = match &v.counterexample {
            Some(ce) => (ce.paths.clone(), "the counterexample".to_string()),
            None => {
                let mut paths = Vec::with_capacity(k);
                for q in 0..k {
                    let (name, a) = if q == 0 {
                        (self.adversary.clone(), adv.clone())
                    } else {
                        let name = format!("random:{}:6", q + 1);
                        let a = Adversary::parse(&name, &ctx.limits)?;
                        (name, a)
                    };
                    let start = match p.scene().intruders.as_ref().and_then(|v| v.get(q)) {
                        Some(x) => x.clone(),
                        None => super::simulate::start_of(p)?,
                    };
                    paths.push(input::adversary(&a, &name, s, p.tri(), &start)?);
                }
                (
                    paths,
                    format!("{k} adversaries ({}, then random:q:6)", self.adversary),
                )
            }
        };
        let (poly, tri, c) = (&p.scene().polygon, p.tri(), &p.classification);
        let sim = crate::law::sim_multi::simulate_k(s, tri, &paths)?;
        let canvas = crate::output::render::Canvas::of(poly);
        let svg = crate::output::render::render_verdict(poly, tri, c, &Default::default(), s, &v);
        let frames = crate::output::report::frames_k(
            s,
            tri,
            &canvas,
            &paths,
            self.frames.clamp(2, crate::output::report::MAX_FRAMES),
        );
        let title = format!("vigil report: {} ({k} intruders)", self.input.name());
        let page = crate::output::report::html(&crate::output::report::ReportParts {
            title: &title,
            svg,
            law: s,
            run: crate::output::report::Run::Many {
                verdict: &v,
                sim: &sim,
            },
            rmax,
            animation: &animation,
            frames,
            digits: self.out.digits,
        });
        let verdict = if v.tracked() { "tracked" } else { "escapes" };
        let text = format!(
            "wrote {}: {verdict} with {k} intruders at r = {}, {} animated\n",
            self.output.display(),
            format_rational(&s.ratio),
            animation
        );
        self.publish(
            &page,
            verdict,
            s,
            sim.events.len(),
            rmax,
            tri,
            animation,
            text,
            out,
        )
    }

    /// Write the page, then report it (the page was written: the command did its job
    /// whatever the verdict, exit 0).
    #[allow(clippy::too_many_arguments)]
    fn publish(
        &self,
        page: &str,
        verdict: &'static str,
        s: &crate::law::strategy::Strategy,
        events: usize,
        rmax: Option<&crate::rmax::RmaxReport>,
        tri: &crate::geom::Triangulation,
        animation: String,
        text: String,
        out: &mut dyn std::io::Write,
    ) -> Result<i32, Error> {
        std::fs::write(&self.output, page)
            .map_err(|e| Error::Io(format!("{}: {e}", self.output.display())))?;
        let summary = ReportSummary {
            output: self.output.display().to_string(),
            verdict,
            ratio: format_rational(&s.ratio),
            events,
            rmax: rmax.map(|x| super::rmax::rmax_value(&x.rmax, tri)),
            text,
            animation,
        };
        emit(out, "report", self.out.json, &summary)?;
        Ok(0)
    }
}

//! `vigil plan`: a deployment that certifiably tracks at a ratio, or (--maximize-rmax) one of
//! --count guards with the largest certified r_max found; optionally written as a scene.

use super::options::{rational_arg, spinner, Input, IntrudersArg, LawOpts, OutputOpts, RatioArg};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::exact::rational::format_rational;
use crate::pipeline::Loaded;
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub ratio: RatioArg,
    /// Refuse (exit 3) a plan with more guards than this.
    #[arg(long, value_name = "K")]
    pub max_guards: Option<usize>,
    /// Instead: among complete deployments of --count guards, one with the largest certified
    /// r_max found (exhaustive when there are at most --budget of them, else a local search).
    #[arg(long)]
    pub maximize_rmax: bool,
    /// With --maximize-rmax: guards per deployment (default: the minimum deployment's size).
    #[arg(long, value_name = "K", requires = "maximize_rmax")]
    pub count: Option<usize>,
    /// With --maximize-rmax: relative width of each candidate's r_max bracket.
    #[arg(long, value_name = "W", default_value = "1e-6")]
    pub width: String,
    /// With --maximize-rmax: most candidate deployments bracketed.
    #[arg(long, value_name = "B", default_value_t = 200)]
    pub budget: usize,
    /// Write the planned scene here (vigil-scene/1: the polygon, its triangulation, the
    /// planned guards and the ratio), ready for `vigil certify FILE`.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub law: LawOpts,
    #[command(flatten)]
    pub intruders: IntrudersArg,
    /// Add the wall-clock time (milliseconds) to the report.
    #[arg(long)]
    pub timings: bool,
    #[command(flatten)]
    pub out: OutputOpts,
}

/// Guards in `--guards` syntax: `0-5,3-7`.
pub(super) fn guard_list<'a>(guards: impl IntoIterator<Item = &'a [usize; 2]>) -> String {
    guards
        .into_iter()
        .map(|g| format!("{}-{}", g[0], g[1]))
        .collect::<Vec<_>>()
        .join(",")
}

#[derive(Serialize)]
struct PlanReport {
    /// k, for k >= 2 intruders (absent: one).
    #[serde(skip_serializing_if = "Option::is_none")]
    intruders: Option<usize>,
    ratio: String,
    guards: Vec<[usize; 2]>,
    count: usize,
    /// The minimum complete deployment's size (no plan has fewer guards).
    lower_bound: usize,
    /// The count is proven minimal among tracking deployments.
    optimal: bool,
    minimum_tracked: bool,
    minimum_zero_triangles: usize,
    steered_zero_triangles: usize,
    steered_tracked: bool,
    added: usize,
    pruned: usize,
    certify_calls: usize,
    decided_without_verdict: usize,
    classifications: usize,
    refused_verdicts: usize,
    trial_verdicts_over_budget: usize,
    verdict: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    scene: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    time_ms: Option<f64>,
    #[serde(skip)]
    text: String,
}

#[derive(Serialize)]
struct MaxRmaxReport {
    guards: Vec<[usize; 2]>,
    count: usize,
    rmax: super::rmax::RmaxValue,
    candidates: usize,
    zero_skipped: usize,
    exhaustive: bool,
    decisions: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    scene: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    time_ms: Option<f64>,
    #[serde(skip)]
    text: String,
}

impl Report for PlanReport {
    fn text(&self) -> String {
        self.text.clone()
    }
}

impl Report for MaxRmaxReport {
    fn text(&self) -> String {
        self.text.clone()
    }
}

/// The last words of both reports: the time (with --timings) and the scene written.
fn finish_text(text: &mut String, time_ms: Option<f64>, scene: Option<&str>) {
    if let Some(t) = time_ms {
        *text += &format!(", {t:.0} ms");
    }
    text.push('\n');
    if let Some(f) = scene {
        *text += &format!("planned scene written to {f}\n");
    }
}

/// The scene with its triangulation and the planned guards (and ratio), as vigil-scene/1.
fn planned_scene(
    l: &Loaded,
    guards: &[[usize; 2]],
    ratio: Option<&crate::exact::Rational>,
) -> String {
    let mut raw = l.raw.clone();
    raw.triangulation = Some(
        l.tri
            .diagonals()
            .iter()
            .map(|d| [d[0] as usize, d[1] as usize])
            .collect(),
    );
    raw.guards = Some(guards.to_vec());
    if let Some(r) = ratio {
        raw.ratio = Some(crate::io::number::Num::Exact(Box::new(r.clone())));
    }
    crate::io::write_scene(&raw)
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let l = self.input.load(&ctx.limits)?;
        let t0 = std::time::Instant::now();
        let ms = || self.timings.then(|| t0.elapsed().as_secs_f64() * 1e3);
        let write_scene = |guards: &[[usize; 2]], ratio: Option<&crate::exact::Rational>| {
            self.output
                .as_ref()
                .map(|path| {
                    std::fs::write(path, planned_scene(&l, guards, ratio))
                        .map_err(|e| Error::Io(format!("{}: {e}", path.display())))
                        .map(|()| path.display().to_string())
                })
                .transpose()
        };
        if self.maximize_rmax {
            let opts = crate::plan::maximize::MaxRmaxOptions {
                guards: self.count,
                rmax: crate::rmax::RmaxOptions {
                    width: rational_arg("--width", &self.width, &ctx.limits)?,
                    metric: self.law.metric(),
                    type2: self.law.type2(),
                    max_decisions: 200,
                    intruders: self.intruders.of(&l.scene),
                },
                budget: self.budget,
            };
            let bar = spinner("plan --maximize-rmax");
            let result =
                crate::plan::maximize::maximize_rmax(&l.scene.polygon, &l.tri, &opts, &mut |k| {
                    bar.set_message(format!("candidate {k}"));
                });
            bar.finish_and_clear();
            let p = result.map_err(|e| match e {
                e @ crate::plan::PlanError::TooFewGuards { requested, .. } => Error::Parse(
                    crate::error::ParseError::new(format!("--count {requested}: {e}")),
                ),
                e => e.into(),
            })?;
            // The planned scene's ratio: the certified lower end of the bracket when positive.
            let lo = match &p.report.rmax {
                crate::rmax::Rmax::Bracket { lo, .. }
                    if *lo > crate::exact::Rational::from_integer(0.into()) =>
                {
                    Some(lo.clone())
                }
                _ => None,
            };
            let scene = write_scene(&p.guards, lo.as_ref())?;
            let time_ms = ms();
            let mut text = format!(
                "{} with {}\n--guards {}\n{} bracketed, {} set aside by a zero triangle ({}), {}",
                super::rmax::rmax_text(&p.report.rmax),
                crate::output::count(p.guards.len(), "guard"),
                guard_list(&p.guards),
                crate::output::count(p.candidates, "candidate"),
                p.zero_skipped,
                if p.exhaustive {
                    "every complete deployment of this size"
                } else {
                    "local search"
                },
                crate::output::count(p.decisions, "verdict"),
            );
            finish_text(&mut text, time_ms, scene.as_deref());
            let rep = MaxRmaxReport {
                count: p.guards.len(),
                rmax: super::rmax::rmax_value(&p.report.rmax, &l.tri),
                guards: p.guards,
                candidates: p.candidates,
                zero_skipped: p.zero_skipped,
                exhaustive: p.exhaustive,
                decisions: p.decisions,
                scene,
                time_ms,
                text,
            };
            emit(out, "plan", self.out.json, &rep)?;
            return Ok(0);
        }
        let ratio = self.ratio.of(&l.scene, &ctx.limits)?;
        let opts = crate::plan::PlanOptions {
            ratio,
            metric: self.law.metric(),
            type2: self.law.type2(),
            max_guards: self.max_guards,
            intruders: self.intruders.of(&l.scene),
        };
        let bar = spinner("plan");
        bar.set_message("deploying and classifying");
        let result = crate::plan::plan(
            &l.scene.polygon,
            &l.tri,
            l.scene.intruder.as_ref(),
            &opts,
            &mut |k, g| {
                bar.set_message(format!(
                    "verdict {k} on {}",
                    crate::output::count(g, "guard")
                ));
            },
        );
        bar.finish_and_clear();
        let p = result?;
        let scene = write_scene(&p.guards, Some(&opts.ratio))?;
        let time_ms = ms();
        let mut text = format!(
            "tracked at r = {}{} with {} ({}lower bound {}; {} added, {} pruned)\n--guards {}\n{} ({} more decided by a zero triangle)",
            format_rational(&opts.ratio),
            if opts.intruders >= 2 {
                format!(" by {} intruders", opts.intruders)
            } else {
                String::new()
            },
            crate::output::count(p.guards.len(), "guard"),
            if p.optimal { "optimal; " } else { "" },
            p.lower_bound,
            p.added,
            p.pruned,
            guard_list(&p.guards),
            crate::output::count(p.certify_calls, "verdict"),
            p.zero_decided,
        );
        finish_text(&mut text, time_ms, scene.as_deref());
        let rep = PlanReport {
            intruders: (opts.intruders >= 2).then_some(opts.intruders),
            ratio: format_rational(&opts.ratio),
            count: p.guards.len(),
            guards: p.guards,
            lower_bound: p.lower_bound,
            optimal: p.optimal,
            minimum_tracked: p.minimum_tracked,
            minimum_zero_triangles: p.minimum_zero,
            steered_zero_triangles: p.steered_zero,
            steered_tracked: p.steered_tracked,
            added: p.added,
            pruned: p.pruned,
            certify_calls: p.certify_calls,
            decided_without_verdict: p.zero_decided,
            classifications: p.classifications,
            refused_verdicts: p.refused,
            trial_verdicts_over_budget: p.over_budget,
            verdict: "tracked",
            scene,
            time_ms,
            text,
        };
        emit(out, "plan", self.out.json, &rep)?;
        Ok(0)
    }
}

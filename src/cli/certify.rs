//! `vigil certify`: the exact verdict at a ratio (SPEC §7), with the counterexample when
//! the intruder escapes, and optionally the automaton.

use super::options::{GuardArg, Input, IntrudersArg, LawOpts, OutputOpts, RatioArg};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::exact::rational::format_rational;
use crate::law::strategy::State;
use crate::output::{human, point, Num, HUMAN_DIGITS};
use serde::Serialize;
use std::path::PathBuf;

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
    pub intruders: IntrudersArg,
    /// Write the hybrid automaton (modes, laws, regions, transitions) as JSON here.
    #[arg(long, value_name = "FILE")]
    pub automaton: Option<PathBuf>,
    /// Write the region graph as Graphviz DOT here.
    #[arg(long, value_name = "FILE")]
    pub dot: Option<PathBuf>,
    #[command(flatten)]
    pub out: OutputOpts,
}

/// An intruder path from the start to an uncovered point p*, re-checked against the law.
#[derive(Serialize)]
struct Counterexample {
    /// p*, strictly inside its cell.
    point: [String; 2],
    triangle: [u32; 3],
    triangle_index: usize,
    start: [String; 2],
    path: Vec<[String; 2]>,
    /// The mode (one state per guard) along each stretch of the path.
    modes: Vec<Vec<State>>,
    /// When coverage is first lost (the intruder at speed r).
    time_lost: Num,
    /// When the intruder reaches p*.
    time_at_point: Num,
    states_at_loss: Vec<State>,
    guards_at_loss: Vec<[Num; 2]>,
}

#[derive(Serialize)]
struct CertifyReport {
    /// "tracked" or "escapes".
    verdict: &'static str,
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    guards: Vec<[usize; 2]>,
    cells: usize,
    regions: usize,
    fixpoint: Fixpoint,
    #[serde(skip_serializing_if = "Option::is_none")]
    counterexample: Option<Counterexample>,
    /// The human report, built instead of the JSON one (each costs decimals of exact values).
    #[serde(skip)]
    text: String,
}

/// The report for k >= 2 intruders (`verify::multi`).
#[derive(Serialize)]
struct CertifyKReport {
    /// "tracked" or "escapes".
    verdict: &'static str,
    intruders: usize,
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    guards: Vec<[usize; 2]>,
    /// The single-intruder cells and regions the search combines.
    cells: usize,
    regions: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    counterexample: Option<super::multi::MultiJson>,
    #[serde(skip)]
    text: String,
}

impl Report for CertifyKReport {
    fn text(&self) -> String {
        self.text.clone()
    }
}

#[derive(Serialize)]
struct Fixpoint {
    iterations: usize,
}

impl Report for CertifyReport {
    fn text(&self) -> String {
        self.text.clone()
    }
}

/// The verdict in words, with the counterexample when the intruder escapes.
fn certify_text(
    s: &crate::law::strategy::Strategy,
    tri: &crate::geom::Triangulation,
    v: &crate::verify::verdict::Verdict,
) -> String {
    let mut out = format!(
        "{}: {}; {}, {}, {}, fixpoint after {}\n",
        if v.tracked() { "TRACKED" } else { "ESCAPES" },
        super::curves::setting(s),
        crate::output::count(s.guards.len(), "guard"),
        crate::output::count(v.partition.cells.len(), "cell"),
        crate::output::count(v.partition.regions.len(), "region"),
        crate::output::count(v.fixpoint.iterations, "iteration"),
    );
    if let Some(c) = &v.counterexample {
        out += &counterexample_text(s, tri, c);
    }
    out
}

/// The counterexample in words: p*, the path, the times, the guards when p* is reached.
fn counterexample_text(
    s: &crate::law::strategy::Strategy,
    tri: &crate::geom::Triangulation,
    c: &crate::verify::verdict::Counterexample,
) -> String {
    let pt = |p: &crate::geom::curve::QPoint| {
        format!("({}, {})", format_rational(&p[0]), format_rational(&p[1]))
    };
    let hv = |v: &crate::exact::Value| human(&v.to_string(), &v.to_decimal(HUMAN_DIGITS));
    let lost = Num::real(&c.time_lost, HUMAN_DIGITS);
    let t = tri.triangles()[c.triangle];
    let mut text = format!(
        "uncovered point p* = {} in triangle {} {} {}\npath: {}\ncoverage first lost at t = {}; p* reached at t = {}\n",
        pt(&c.point),
        t[0],
        t[1],
        t[2],
        c.path.iter().map(pt).collect::<Vec<_>>().join(" -> "),
        human(&lost.exact, &lost.decimal),
        human(&c.time_at_point.to_string(), &c.time_at_point.to_decimal(HUMAN_DIGITS)),
    );
    for (g, (st, p)) in s
        .guards
        .iter()
        .zip(c.states_at_loss.iter().zip(&c.guards_at_loss))
    {
        text += &format!(
            "  guard {}-{} when p* is reached: {}, at ({}, {})\n",
            g.segment[0],
            g.segment[1],
            super::law::state_text(g.segment, *st),
            hv(&p[0]),
            hv(&p[1])
        );
    }
    text
}

fn counterexample_json(
    tri: &crate::geom::Triangulation,
    c: &crate::verify::verdict::Counterexample,
    digits: usize,
) -> Counterexample {
    Counterexample {
        point: point(&c.point),
        triangle: tri.triangles()[c.triangle],
        triangle_index: c.triangle,
        start: point(&c.start),
        path: c.path.iter().map(point).collect(),
        modes: c.modes.clone(),
        time_lost: Num::real(&c.time_lost, digits),
        time_at_point: Num::sqrt_sum(&c.time_at_point, digits),
        states_at_loss: c.states_at_loss.clone(),
        guards_at_loss: c
            .guards_at_loss
            .iter()
            .map(|p| [Num::value(&p[0], digits), Num::value(&p[1], digits)])
            .collect(),
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let r = self.ratio.of(p.scene(), &ctx.limits)?;
        let s = p.law(&r, self.law.metric(), self.law.type2())?;
        let digits = self.out.digits;
        let k = self.intruders.of(p.scene());
        if k >= 2 {
            return self.run_k(&p, &s, k, out);
        }
        let v = p.verdict(&s)?;
        self.export(&s, &v.partition, &v.fixpoint, 1)?;
        let rep = CertifyReport {
            verdict: if v.tracked() { "tracked" } else { "escapes" },
            ratio: format_rational(&s.ratio),
            metric: s.metric,
            type2: s.type2,
            guards: s.guards.iter().map(|g| g.segment).collect(),
            cells: v.partition.cells.len(),
            regions: v.partition.regions.len(),
            fixpoint: Fixpoint {
                iterations: v.fixpoint.iterations,
            },
            counterexample: v
                .counterexample
                .as_ref()
                .filter(|_| self.out.json)
                .map(|c| counterexample_json(p.tri(), c, digits)),
            text: if self.out.json {
                String::new()
            } else {
                certify_text(&s, p.tri(), &v)
            },
        };
        emit(out, "certify", self.out.json, &rep)?;
        Ok(if v.tracked() { 0 } else { 1 })
    }
}

impl Args {
    /// `--automaton` (with k >= 2: each mode's pulls and holds) and `--dot`, when asked.
    fn export(
        &self,
        s: &crate::law::strategy::Strategy,
        partition: &crate::verify::partition::Partition,
        fixpoint: &crate::verify::reach::Fixpoint,
        k: usize,
    ) -> Result<(), Error> {
        use crate::verify::partition::automaton::{to_dot, to_json_k};
        let write = |path: &PathBuf, text: String| {
            std::fs::write(path, text).map_err(|e| Error::Io(format!("{}: {e}", path.display())))
        };
        if let Some(path) = &self.automaton {
            write(path, to_json_k(s, partition, fixpoint, self.out.digits, k))?;
        }
        if let Some(path) = &self.dot {
            write(path, to_dot(partition, fixpoint))?;
        }
        Ok(())
    }

    /// `certify --intruders K` for K >= 2: the k-intruder verdict and its configuration.
    fn run_k(
        &self,
        p: &crate::pipeline::Pipeline,
        s: &crate::law::strategy::Strategy,
        k: usize,
        out: &mut dyn std::io::Write,
    ) -> Result<i32, Error> {
        let v = p.verdict_k(s, k)?;
        let digits = self.out.digits;
        self.export(s, &v.partition, &v.fixpoint, k)?;
        let text = if self.out.json {
            String::new()
        } else {
            let mut t = format!(
                "{} ({k} intruders): {}; {}, {}, {}\n",
                if v.tracked() { "TRACKED" } else { "ESCAPES" },
                super::curves::setting(s),
                crate::output::count(s.guards.len(), "guard"),
                crate::output::count(v.partition.cells.len(), "cell"),
                crate::output::count(v.partition.regions.len(), "region"),
            );
            if let Some(c) = &v.counterexample {
                t += &super::multi::text(s, p.tri(), c);
            }
            t
        };
        let rep = CertifyKReport {
            verdict: if v.tracked() { "tracked" } else { "escapes" },
            intruders: k,
            ratio: format_rational(&s.ratio),
            metric: s.metric,
            type2: s.type2,
            guards: s.guards.iter().map(|g| g.segment).collect(),
            cells: v.partition.cells.len(),
            regions: v.partition.regions.len(),
            counterexample: v
                .counterexample
                .as_ref()
                .filter(|_| self.out.json)
                .map(|c| super::multi::json(p.tri(), c, digits)),
            text,
        };
        emit(out, "certify", self.out.json, &rep)?;
        Ok(if v.tracked() { 0 } else { 1 })
    }
}

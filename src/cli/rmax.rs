//! `vigil rmax`: the certified bracket around r_max, its decisions, and the paper's closed
//! forms compared against it (SPEC §8).

use super::options::{rational_arg, spinner, GuardArg, Input, IntrudersArg, LawOpts, OutputOpts};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::exact::rational::format_rational;
use crate::exact::{Rational, SqrtSum};
use crate::geom::Triangulation;
use crate::output::{human, Num, HUMAN_DIGITS};
use crate::pipeline::Pipeline;
use crate::rmax::{Decision, Face, Rmax, RmaxOptions, RmaxReport, Threshold};
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    /// Relative width of the bracket (absolute near 0), exact (e.g. 1e-12 or 1/1000).
    #[arg(long, value_name = "W", default_value = "1e-12")]
    pub width: String,
    /// Most exact verdicts to spend; the bracket reached so far is reported beyond it.
    #[arg(long, value_name = "K", default_value_t = 200)]
    pub max_decisions: usize,
    #[command(flatten)]
    pub law: LawOpts,
    #[command(flatten)]
    pub guards: GuardArg,
    #[command(flatten)]
    pub intruders: IntrudersArg,
    /// Add wall-clock times (milliseconds) to the report; without it the output depends on
    /// the input alone.
    #[arg(long)]
    pub timings: bool,
    #[command(flatten)]
    pub out: OutputOpts,
}

/// Run the search with a progress line on standard error (hidden when it is not a terminal).
pub(super) fn search(p: &Pipeline, opts: &RmaxOptions) -> Result<RmaxReport, Error> {
    let bar = spinner("rmax");
    let mut k = 0;
    let mut on_decision = |d: &Decision| {
        k += 1;
        bar.set_message(format!(
            "verdict {k}: {} at r ≈ {:.6e} ({})",
            if d.tracked { "tracked" } else { "escapes" },
            crate::exact::rational::to_f64_approx(&d.ratio),
            d.why,
        ));
    };
    let result = p.rmax(opts, &mut on_decision);
    bar.finish_and_clear();
    result
}

/// r_max: `{"kind": "bracket", "lo", "hi"}`, `{"kind": "zero", "triangle", "triangle_index",
/// "face"}` or `{"kind": "infinite", "at"}`.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub(super) enum RmaxValue {
    Bracket {
        lo: String,
        hi: String,
    },
    Zero {
        triangle: [u32; 3],
        triangle_index: usize,
        face: FaceValue,
    },
    Infinite {
        at: String,
    },
}

/// A face of a triangle: `{"kind": "vertex", "vertex"}`, `{"kind": "edge", "edge"}` or
/// `{"kind": "interior"}`.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub(super) enum FaceValue {
    Vertex { vertex: usize },
    Edge { edge: [usize; 2] },
    Interior,
}

pub(super) fn rmax_value(r: &Rmax, tri: &Triangulation) -> RmaxValue {
    match r {
        Rmax::Bracket { lo, hi } => RmaxValue::Bracket {
            lo: format_rational(lo),
            hi: format_rational(hi),
        },
        Rmax::Zero { triangle, face } => RmaxValue::Zero {
            triangle: tri.triangles()[*triangle],
            triangle_index: *triangle,
            face: match face {
                Face::Vertex(v) => FaceValue::Vertex { vertex: *v },
                Face::Edge(a, b) => FaceValue::Edge { edge: [*a, *b] },
                Face::Interior => FaceValue::Interior,
            },
        },
        Rmax::Infinite { at } => RmaxValue::Infinite {
            at: format_rational(at),
        },
    }
}

/// r_max in words: `r_max in [1/8, 3/16] (0.125 to 0.1875)`.
pub(super) fn rmax_text(r: &Rmax) -> String {
    let h = |q: &Rational| {
        human(
            &format_rational(q),
            &crate::exact::decimal::rational_to_decimal(q, HUMAN_DIGITS),
        )
    };
    match r {
        Rmax::Zero { .. } => "r_max = 0".into(),
        Rmax::Infinite { .. } => "r_max = +inf".into(),
        Rmax::Bracket { lo, hi } => format!("r_max in [{}, {}]", h(lo), h(hi)),
    }
}

#[derive(Serialize)]
struct LogEntry {
    ratio: String,
    verdict: &'static str,
    /// Why this ratio was asked: infinity, zero, candidate, bisection, root guess.
    why: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    ms: Option<f64>,
}

#[derive(Serialize)]
struct ThresholdValue {
    triangle: [u32; 3],
    triangle_index: usize,
    guards: Vec<usize>,
    value: Num,
    /// "below", "inside" or "above" the bracket (absent without a bracket).
    #[serde(skip_serializing_if = "Option::is_none")]
    against_bracket: Option<&'static str>,
    /// A pair's value is a lower bound on its triangle's failure ratio: checked when the
    /// counterexample at hi lies in that triangle.
    #[serde(skip_serializing_if = "Option::is_none")]
    lower_bound_consistent: Option<bool>,
}

#[derive(Serialize)]
struct Witness {
    ratio: String,
    point: [String; 2],
    triangle: [u32; 3],
    /// k >= 2 intruders: how many others the configuration needs.
    #[serde(skip_serializing_if = "Option::is_none")]
    helpers: Option<usize>,
}

#[derive(Serialize)]
struct Singles {
    count: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    min: Option<ThresholdValue>,
}

#[derive(Serialize)]
struct RPrime {
    guard: usize,
    value: Num,
    #[serde(skip_serializing_if = "Option::is_none")]
    upper_bound_consistent: Option<bool>,
}

#[derive(Serialize)]
struct Paper {
    #[serde(skip_serializing_if = "Option::is_none")]
    r_prime: Option<RPrime>,
    r_prime_per_guard: Vec<RPrime>,
    pairs: Vec<ThresholdValue>,
}

#[derive(Serialize)]
struct Timings {
    decision_ms: f64,
    total_ms: f64,
}

#[derive(Serialize)]
struct RmaxJson {
    /// k, for k >= 2 intruders (absent: one).
    #[serde(skip_serializing_if = "Option::is_none")]
    intruders: Option<usize>,
    /// k >= 2: whether the verdict is proven monotone in r (no type-2 guard); when false
    /// a bracket is a transition (tracked at lo, escapes at hi), not a bracket of r_max.
    #[serde(skip_serializing_if = "Option::is_none")]
    monotone: Option<bool>,
    rmax: RmaxValue,
    width: String,
    width_reached: bool,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    /// The ratio beyond which nothing changes.
    r_inf: String,
    decisions: usize,
    refused: usize,
    log: Vec<LogEntry>,
    #[serde(skip_serializing_if = "Option::is_none")]
    witness: Option<Witness>,
    single_thresholds: Singles,
    paper: Paper,
    #[serde(skip_serializing_if = "Option::is_none")]
    timings: Option<Timings>,
    #[serde(skip)]
    text: String,
}

impl Report for RmaxJson {
    fn text(&self) -> String {
        self.text.clone()
    }
}

/// Where a K1 number sits against [lo, hi]: below lo, inside, above hi.
fn place(x: &SqrtSum, lo: &Rational, hi: &Rational) -> &'static str {
    use std::cmp::Ordering;
    if x.cmp_rational(lo) == Ordering::Less {
        "below"
    } else if x.cmp_rational(hi) == Ordering::Greater {
        "above"
    } else {
        "inside"
    }
}

fn report(
    r: &RmaxReport,
    tri: &Triangulation,
    opts: &RmaxOptions,
    elapsed: Option<std::time::Duration>,
    digits: usize,
) -> RmaxJson {
    let bracket = match &r.rmax {
        Rmax::Bracket { lo, hi } => Some((lo, hi)),
        _ => None,
    };
    // r' is an upper bound on r_max: consistent iff it is >= lo (tracking proven there).
    let consistent = |v: &SqrtSum| match &r.rmax {
        Rmax::Bracket { lo, .. } => v.cmp_rational(lo) != std::cmp::Ordering::Less,
        Rmax::Zero { .. } => true,
        Rmax::Infinite { .. } => false,
    };
    let witness_triangle = r.witness.as_ref().map(|(_, ce)| ce.triangle);
    let hi_ratio = r.witness.as_ref().map(|(q, _)| q.clone());
    let pair_check = |p: &Threshold| -> Option<bool> {
        (witness_triangle == Some(p.triangle)).then(|| {
            hi_ratio
                .as_ref()
                .is_some_and(|h| p.value.cmp_rational(h) != std::cmp::Ordering::Greater)
        })
    };
    let th = |t: &Threshold, lower: Option<bool>| ThresholdValue {
        triangle: tri.triangles()[t.triangle],
        triangle_index: t.triangle,
        guards: t.guards.clone(),
        value: Num::sqrt_sum(&t.value, digits),
        against_bracket: bracket.map(|(lo, hi)| place(&t.value, lo, hi)),
        lower_bound_consistent: lower,
    };
    let min_single = r.singles.iter().min_by(|a, b| a.value.cmp(&b.value));
    let decision_ms: f64 = r.decisions.iter().map(|d| d.millis).sum();
    let r_prime = r.paper.r_prime_min();

    let mut text = match &r.rmax {
        Rmax::Zero { triangle, face } => {
            let t = tri.triangles()[*triangle];
            format!(
                "r_max = 0: triangle {} {} {} is uncovered near {} at every ratio ({})\n",
                t[0],
                t[1],
                t[2],
                match face {
                    Face::Vertex(v) => format!("vertex {v}"),
                    Face::Edge(a, b) => format!("edge {a}-{b}"),
                    Face::Interior => "its interior".into(),
                },
                match (&r.witness, &r.multi_witness) {
                    (Some((q, _)), _) | (None, Some((q, _))) =>
                        format!("cross-checked: escapes at r = {}", format_rational(q)),
                    (None, None) => format!(
                        "not cross-checked: {} at small ratios refused",
                        crate::output::count(r.refused, "verdict")
                    ),
                },
            )
        }
        Rmax::Infinite { at } => format!(
            "r_max = +inf: tracked at r = {} (beyond it nothing changes)\n",
            format_rational(at)
        ),
        Rmax::Bracket { .. } if !r.monotone => format!(
            "a transition in [lo, hi] = {} (tracked at lo, escapes at hi); the verdict for {} \
             intruders is not proven monotone in r with type-2 guards, so r_max may lie above hi{}\n",
            rmax_text(&r.rmax).trim_start_matches("r_max in "),
            opts.intruders,
            if r.width_reached { "" } else { "; width not reached" }
        ),
        Rmax::Bracket { .. } => format!(
            "{} (tracked at lo, escapes at hi){}\n",
            rmax_text(&r.rmax),
            if r.width_reached {
                String::new()
            } else {
                format!(
                    "; width {} not reached within {}",
                    format_rational(&opts.width),
                    crate::output::count(opts.max_decisions, "decision")
                )
            }
        ),
    };
    text += &crate::output::count(r.decisions.len(), "exact decision").to_string();
    if let Some(e) = elapsed {
        text += &format!(
            ", {decision_ms:.0} ms in decisions, {:.0} ms in all",
            e.as_secs_f64() * 1e3
        );
    }
    text.push('\n');
    let hk = |v: &SqrtSum| human(&v.to_string(), &v.to_decimal(HUMAN_DIGITS));
    if let Some(t) = min_single {
        text += &format!(
            "least single-coverer threshold r*_t (an upper bound on r_max): {} (triangle {}, guard {})\n",
            hk(&t.value),
            t.triangle,
            t.guards[0]
        );
    }
    match r_prime {
        Some((g, v)) => {
            text += &format!(
                "paper r' = {} (guard {g}; an upper bound on r_max{})\n",
                hk(v),
                if consistent(v) {
                    ""
                } else {
                    ": INCONSISTENT with the bracket"
                }
            )
        }
        None => text += "paper r': no two-sided type-1 guard\n",
    }
    text += &format!(
        "paper r_(a,b): {} of rest coverers\n",
        crate::output::count(r.paper.pairs.len(), "pair")
    );

    if opts.intruders >= 2 {
        text = format!("{} intruders: {text}", opts.intruders);
    }
    RmaxJson {
        intruders: (opts.intruders >= 2).then_some(opts.intruders),
        monotone: (opts.intruders >= 2).then_some(r.monotone),
        rmax: rmax_value(&r.rmax, tri),
        width: format_rational(&opts.width),
        width_reached: r.width_reached,
        metric: opts.metric,
        type2: opts.type2,
        r_inf: format_rational(&r.r_inf),
        decisions: r.decisions.len(),
        refused: r.refused,
        log: r
            .decisions
            .iter()
            .map(|d| LogEntry {
                ratio: format_rational(&d.ratio),
                verdict: if d.tracked { "tracked" } else { "escapes" },
                why: d.why,
                ms: elapsed.map(|_| d.millis),
            })
            .collect(),
        witness: match (&r.witness, &r.multi_witness) {
            (Some((q, ce)), _) => Some(Witness {
                ratio: format_rational(q),
                point: crate::output::point(&ce.point),
                triangle: tri.triangles()[ce.triangle],
                helpers: None,
            }),
            (None, Some((q, ce))) => Some(Witness {
                ratio: format_rational(q),
                point: crate::output::point(&ce.point),
                triangle: tri.triangles()[ce.triangle],
                helpers: Some(ce.helpers),
            }),
            (None, None) => None,
        },
        single_thresholds: Singles {
            count: r.singles.len(),
            min: min_single.map(|t| th(t, None)),
        },
        paper: Paper {
            r_prime: r_prime.map(|(g, v)| RPrime {
                guard: *g,
                value: Num::sqrt_sum(v, digits),
                upper_bound_consistent: Some(consistent(v)),
            }),
            r_prime_per_guard: r
                .paper
                .r_prime
                .iter()
                .map(|(g, v)| RPrime {
                    guard: *g,
                    value: Num::sqrt_sum(v, digits),
                    upper_bound_consistent: None,
                })
                .collect(),
            pairs: r.paper.pairs.iter().map(|p| th(p, pair_check(p))).collect(),
        },
        timings: elapsed.map(|e| Timings {
            decision_ms,
            total_ms: e.as_secs_f64() * 1e3,
        }),
        text,
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let width = rational_arg("--width", &self.width, &ctx.limits)?;
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let opts = RmaxOptions {
            width,
            metric: self.law.metric(),
            type2: self.law.type2(),
            max_decisions: self.max_decisions,
            intruders: self.intruders.of(p.scene()),
        };
        let t0 = std::time::Instant::now();
        let r = search(&p, &opts)?;
        let elapsed = self.timings.then(|| t0.elapsed());
        emit(
            out,
            "rmax",
            self.out.json,
            &report(&r, p.tri(), &opts, elapsed, self.out.digits),
        )?;
        Ok(0)
    }
}

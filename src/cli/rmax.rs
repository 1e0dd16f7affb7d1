//! `vigil rmax`: the certified bracket around r_max, its decisions, and the paper's closed
//! forms compared against it (issue 7, SPEC §8).

use crate::error::Error;
use crate::exact::rational::format_rational;
use crate::exact::{Rational, SqrtSum};
use crate::geom::Triangulation;
use crate::scene::Scene;
use crate::speed::{Decision, Face, Rmax, RmaxError, RmaxOptions, RmaxReport, Threshold};
use serde_json::json;

/// Run the search with a progress line on standard error (hidden when it is not a terminal).
pub(super) fn run(
    scene: &Scene,
    tri: &Triangulation,
    c: &crate::classify::Classification,
    opts: &RmaxOptions,
) -> Result<RmaxReport, Error> {
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        // Invariant: the template is a constant that parses (a bad one would only lose the
        // elapsed time on the stderr spinner, never an answer).
        indicatif::ProgressStyle::with_template("{spinner} rmax {elapsed} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    let mut on_decision = |d: &Decision| {
        bar.set_message(format!(
            "{} at r ≈ {:.6e} ({}, {:.0} ms)",
            if d.tracked { "tracked" } else { "escapes" },
            crate::exact::rational::to_f64_approx(&d.ratio),
            d.why,
            d.millis
        ));
        bar.tick();
    };
    let result = crate::speed::rmax(
        &scene.polygon,
        tri,
        c,
        scene.intruder.as_ref(),
        opts,
        &mut on_decision,
    );
    bar.finish_and_clear();
    result.map_err(|e| match e {
        RmaxError::Strategy(s) => super::strategy_error(s),
        RmaxError::Verdict(v) => super::verdict_error(v),
        RmaxError::Width(_) => Error::Parse(crate::error::ParseError::new(e.to_string())),
    })
}

fn k1_json(x: &SqrtSum, digits: usize) -> serde_json::Value {
    match x.as_rational() {
        Some(q) => json!(format_rational(&q)),
        None => json!({"exact": x.to_string(), "decimal": x.to_decimal(digits)}),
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

pub(super) fn report(
    r: &RmaxReport,
    tri: &Triangulation,
    opts: &RmaxOptions,
    elapsed: std::time::Duration,
    digits: usize,
    as_json: bool,
) -> String {
    let bracket = match &r.rmax {
        Rmax::Bracket { lo, hi } => Some((lo, hi)),
        _ => None,
    };
    let face_json = |f: &Face| match f {
        Face::Vertex(v) => json!({"vertex": v}),
        Face::Edge(a, b) => json!({"edge": [a, b]}),
        Face::Interior => json!("interior"),
    };
    // r' is an upper bound on r_max: consistent iff it is >= lo (tracking proven there).
    let r_prime = r.paper.r_prime_min().map(|(g, v)| {
        let consistent = match &r.rmax {
            Rmax::Bracket { lo, .. } => v.cmp_rational(lo) != std::cmp::Ordering::Less,
            Rmax::Zero { .. } => true,
            Rmax::Infinite { .. } => false,
        };
        (g, v, consistent)
    });
    // A pair's value is a lower bound on its triangle's failure ratio: checkable when the
    // counterexample at hi lies in that triangle (then value <= hi must hold).
    let witness_triangle = r.witness.as_ref().map(|(_, ce)| ce.triangle);
    let hi_ratio = r.witness.as_ref().map(|(q, _)| q.clone());
    let pair_check = |p: &Threshold| -> Option<bool> {
        (witness_triangle == Some(p.triangle)).then(|| {
            hi_ratio
                .as_ref()
                .is_some_and(|h| p.value.cmp_rational(h) != std::cmp::Ordering::Greater)
        })
    };
    let min_single = r.singles.iter().min_by(|a, b| a.value.cmp(&b.value));
    if as_json {
        let rmax = match &r.rmax {
            Rmax::Zero { .. } => json!("zero"),
            Rmax::Infinite { .. } => json!("infinite"),
            Rmax::Bracket { lo, hi } => {
                json!({"lo": format_rational(lo), "hi": format_rational(hi)})
            }
        };
        let th_json = |t: &Threshold| {
            let g = |k: usize| json!(k);
            let mut v = json!({
                "triangle": tri.triangles()[t.triangle],
                "triangle_index": t.triangle,
                "guards": t.guards.iter().map(|&k| g(k)).collect::<Vec<_>>(),
                "value": k1_json(&t.value, digits),
            });
            if let Some((lo, hi)) = bracket {
                v["against_bracket"] = json!(place(&t.value, lo, hi));
            }
            v
        };
        let pairs: Vec<serde_json::Value> = r
            .paper
            .pairs
            .iter()
            .map(|p| {
                let mut v = th_json(p);
                v["lower_bound_consistent"] = json!(pair_check(p));
                v
            })
            .collect();
        let out = json!({
            "rmax": rmax,
            "zero_reason": match &r.rmax {
                Rmax::Zero { triangle, face } => json!({
                    "triangle": tri.triangles()[*triangle],
                    "triangle_index": triangle,
                    "face": face_json(face),
                }),
                _ => json!(null),
            },
            "width": format_rational(&opts.width),
            "width_reached": r.width_reached,
            "metric": opts.metric,
            "type2": opts.type2.as_str(),
            "r_inf": format_rational(&r.r_inf),
            "decisions": r.decisions.len(),
            "refused": r.refused,
            "decision_ms": (r.decisions.iter().map(|d| d.millis).sum::<f64>() + 0.0),
            "total_ms": elapsed.as_secs_f64() * 1e3,
            "log": r.decisions.iter().map(|d| json!({
                "ratio": format_rational(&d.ratio),
                "verdict": if d.tracked { "tracked" } else { "escapes" },
                "why": d.why,
                "ms": d.millis,
            })).collect::<Vec<_>>(),
            "witness": r.witness.as_ref().map(|(q, ce)| json!({
                "ratio": format_rational(q),
                "point": [format_rational(&ce.point[0]), format_rational(&ce.point[1])],
                "triangle": tri.triangles()[ce.triangle],
            })),
            "single_thresholds": {
                "count": r.singles.len(),
                "min": min_single.map(th_json),
            },
            "paper": {
                "r_prime": r_prime.as_ref().map(|(g, v, ok)| json!({
                    "guard": g,
                    "value": k1_json(v, digits),
                    "upper_bound_consistent": ok,
                })),
                "r_prime_per_guard": r.paper.r_prime.iter().map(|(g, v)| json!({
                    "guard": g, "value": k1_json(v, digits)
                })).collect::<Vec<_>>(),
                "pairs": pairs,
            },
        });
        return format!("{out}\n");
    }
    let mut out = match &r.rmax {
        Rmax::Zero { triangle, face } => format!(
            "r_max = 0: triangle {:?} is uncovered near {face:?} at every ratio ({})\n",
            tri.triangles()[*triangle],
            r.witness.as_ref().map_or(
                format!(
                    "not cross-checked: {} verdicts at small ratios were refused",
                    r.refused
                ),
                |(q, _)| format!("cross-checked: escapes at r = {}", format_rational(q))
            ),
        ),
        Rmax::Infinite { at } => format!(
            "r_max = +inf: tracked at r = {} (beyond it nothing changes)\n",
            format_rational(at)
        ),
        Rmax::Bracket { lo, hi } => format!(
            "r_max in [{}, {}] (tracked at lo, escapes at hi){}\n",
            format_rational(lo),
            format_rational(hi),
            if r.width_reached {
                String::new()
            } else {
                format!(
                    "; width {} not reached within {} decisions",
                    format_rational(&opts.width),
                    opts.max_decisions
                )
            }
        ),
    };
    out += &format!(
        "{} exact decisions, {:.0} ms in decisions, {:.0} ms in all\n",
        r.decisions.len(),
        (r.decisions.iter().map(|d| d.millis).sum::<f64>() + 0.0),
        elapsed.as_secs_f64() * 1e3
    );
    if let Some(t) = min_single {
        out += &format!(
            "least single-coverer threshold (exact r*_t, an upper bound on r_max): {} = {} (triangle {:?}, guard {})\n",
            t.value,
            t.value.to_decimal(digits),
            tri.triangles()[t.triangle],
            t.guards[0]
        );
    }
    match &r_prime {
        Some((g, v, ok)) => {
            out += &format!(
                "paper r' = {} = {} (guard {g}; an upper bound on r_max{})\n",
                v,
                v.to_decimal(digits),
                if *ok {
                    ""
                } else {
                    ": INCONSISTENT with the bracket"
                }
            )
        }
        None => out += "paper r': no two-sided type-1 guard\n",
    }
    out += &format!(
        "paper r_(a,b): {} pairs of rest coverers\n",
        r.paper.pairs.len()
    );
    out
}

//! `vigil certify`: the verdict's report (text or the JSON of issue 6 / SPEC §11).

use crate::exact::rational::format_rational;
use crate::exact::Value;
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::strategy::{State, Strategy};
use crate::verdict::Verdict;
use serde_json::json;

fn point_json(p: &QPoint) -> serde_json::Value {
    json!([format_rational(&p[0]), format_rational(&p[1])])
}

/// SPEC §11: a rational as "p/q", any other exact number as {"exact", "decimal"}.
fn value_json(v: &Value, digits: usize) -> serde_json::Value {
    match v.as_k1().and_then(|s| s.as_rational()) {
        Some(q) => json!(format_rational(&q)),
        None => json!({"exact": v.to_string(), "decimal": v.to_decimal(digits)}),
    }
}

pub(super) fn report(
    s: &Strategy,
    tri: &Triangulation,
    v: &Verdict,
    digits: usize,
    as_json: bool,
) -> String {
    let ce = v.counterexample.as_ref();
    if as_json {
        let counterexample = ce.map(|c| {
            json!({
                "point": point_json(&c.point),
                "triangle": tri.triangles()[c.triangle],
                "triangle_index": c.triangle,
                "start": point_json(&c.start),
                "path": c.path.iter().map(point_json).collect::<Vec<_>>(),
                "modes": c.modes,
                "time_lost": super::simulate::exact_json(&c.time_lost, digits),
                "time_at_point": {"exact": c.time_at_point.to_string(), "decimal": c.time_at_point.to_decimal(digits)},
                "states_at_loss": c.states_at_loss,
                "guards_at_loss": c.guards_at_loss.iter()
                    .map(|p| json!([value_json(&p[0], digits), value_json(&p[1], digits)]))
                    .collect::<Vec<_>>(),
            })
        });
        let out = json!({
            "verdict": if v.tracked() { "tracked" } else { "escapes" },
            "ratio": format_rational(&s.ratio),
            "metric": s.metric,
            "type2": s.type2.as_str(),
            "guards": s.guards.len(),
            "cells": v.partition.cells.len(),
            "regions": v.partition.regions.len(),
            "fixpoint": {"iterations": v.fixpoint.iterations},
            "counterexample": counterexample,
        });
        return format!("{out}\n");
    }
    let mut out = format!(
        "{}: r = {}, {:?} metric, type2 {}, {} guards, {} cells, {} regions, fixpoint after {} iterations\n",
        if v.tracked() { "tracked" } else { "escapes" },
        format_rational(&s.ratio),
        s.metric,
        s.type2.as_str(),
        s.guards.len(),
        v.partition.cells.len(),
        v.partition.regions.len(),
        v.fixpoint.iterations,
    );
    if let Some(c) = ce {
        let pt = |p: &QPoint| format!("({}, {})", format_rational(&p[0]), format_rational(&p[1]));
        out += &format!(
            "uncovered point p* = {} in triangle {:?}\npath: {}\nfirst loss at t = {} (= {}), reaches p* at t = {} (= {})\n",
            pt(&c.point),
            tri.triangles()[c.triangle],
            c.path.iter().map(pt).collect::<Vec<_>>().join(" -> "),
            c.time_lost.to_decimal(digits),
            super::simulate::exact_text(&c.time_lost),
            c.time_at_point.to_decimal(digits),
            c.time_at_point
        );
        for (g, (st, p)) in s
            .guards
            .iter()
            .zip(c.states_at_loss.iter().zip(&c.guards_at_loss))
        {
            let at = match st {
                State::AtV1 => format!("at {}", g.segment[0]),
                State::AtV2 => format!("at {}", g.segment[1]),
                State::Moving => "moving".into(),
            };
            out += &format!(
                "  guard {}-{}: {at}, ({}, {})\n",
                g.segment[0],
                g.segment[1],
                p[0].to_decimal(digits),
                p[1].to_decimal(digits)
            );
        }
    }
    out
}

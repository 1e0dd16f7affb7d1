//! The k-intruder counterexample (`verify::multi`) in words and as `vigil/1` JSON, shared by
//! `certify` and `rmax` (issue 21).

use crate::exact::rational::format_rational;
use crate::geom::curve::QPoint;
use crate::law::strategy::{State, Strategy};
use crate::output::{human, point, Num, HUMAN_DIGITS};
use crate::verify::multi::MultiCounterexample;
use serde::Serialize;

/// One intruder of the configuration.
#[derive(Serialize)]
pub(super) struct Intruder {
    start: [String; 2],
    /// Where it stands in the configuration (it waits there once arrived).
    target: [String; 2],
    /// The geodesic from the start to the target.
    path: Vec<[String; 2]>,
    /// |path| / r: when it arrives.
    arrival: Num,
    /// The coverers of the uncovered triangle that it pulls off their rest endpoints.
    pulls: Vec<usize>,
}

/// A configuration of k intruders leaving one uncovered, re-checked against the k-intruder law.
#[derive(Serialize)]
pub(super) struct MultiJson {
    /// The uncovered intruder (an index into `intruders`).
    uncovered: usize,
    /// p*, strictly inside its cell.
    point: [String; 2],
    triangle: [u32; 3],
    triangle_index: usize,
    /// Other intruders the configuration needs (the rest stand beside p*).
    helpers: usize,
    /// The guards at vertices of the triangle from their rest endpoints (all must be pulled
    /// off) and from their active endpoints (none may be held).
    rest_coverers: Vec<usize>,
    active_coverers: Vec<usize>,
    intruders: Vec<Intruder>,
    /// When the last intruder arrives: the configuration stands from then on.
    time: Num,
    /// The uncovered intruder's first loss along the paths walked together (at most `time`).
    time_lost: Num,
    /// The guards in the configuration.
    states: Vec<State>,
    guards: Vec<[Num; 2]>,
}

pub(super) fn json(
    tri: &crate::geom::Triangulation,
    c: &MultiCounterexample,
    digits: usize,
) -> MultiJson {
    MultiJson {
        uncovered: c.uncovered,
        point: point(&c.point),
        triangle: tri.triangles()[c.triangle],
        triangle_index: c.triangle,
        helpers: c.helpers,
        rest_coverers: c.rest_coverers.clone(),
        active_coverers: c.active_coverers.clone(),
        intruders: (0..c.configuration.len())
            .map(|q| Intruder {
                start: point(&c.starts[q]),
                target: point(&c.configuration[q]),
                path: c.paths[q].iter().map(point).collect(),
                arrival: Num::sqrt_sum(&c.arrivals[q], digits),
                pulls: c.pulls[q].clone(),
            })
            .collect(),
        time: Num::sqrt_sum(&c.time, digits),
        time_lost: Num::real(&c.time_lost, digits),
        states: c.states.clone(),
        guards: c
            .guards
            .iter()
            .map(|p| [Num::value(&p[0], digits), Num::value(&p[1], digits)])
            .collect(),
    }
}

fn pt(p: &QPoint) -> String {
    format!("({}, {})", format_rational(&p[0]), format_rational(&p[1]))
}

/// The configuration in words: who is uncovered where, who pulls which guard, the paths and
/// times, the guards once it stands.
pub(super) fn text(
    s: &Strategy,
    tri: &crate::geom::Triangulation,
    c: &MultiCounterexample,
) -> String {
    let seg = |i: usize| format!("{}-{}", s.guards[i].segment[0], s.guards[i].segment[1]);
    let list = |v: &[usize]| v.iter().map(|&i| seg(i)).collect::<Vec<_>>().join(", ");
    let t = tri.triangles()[c.triangle];
    let mut out = format!(
        "intruder {} uncovered at p* = {} in triangle {} {} {}",
        c.uncovered + 1,
        pt(&c.point),
        t[0],
        t[1],
        t[2]
    );
    if !c.rest_coverers.is_empty() {
        out += &format!(
            "; its coverers from rest ({}) are all pulled off",
            list(&c.rest_coverers)
        );
    }
    if !c.active_coverers.is_empty() {
        out += &format!(
            ", and no intruder holds its coverers from active ({})",
            list(&c.active_coverers)
        );
    }
    out += &format!(
        "\n{} needed besides it\n",
        crate::output::count(c.helpers, "other intruder")
    );
    for q in 0..c.configuration.len() {
        let arrival = &c.arrivals[q];
        let route = match c.paths[q].as_slice() {
            [] | [_] => format!("stays at {}", pt(&c.starts[q])),
            path => path.iter().map(pt).collect::<Vec<_>>().join(" -> "),
        };
        out += &format!(
            "  intruder {}: {route}, arrives at t = {}{}\n",
            q + 1,
            human(&arrival.to_string(), &arrival.to_decimal(HUMAN_DIGITS)),
            if c.pulls[q].is_empty() {
                String::new()
            } else {
                format!("; pulls {} off rest", list(&c.pulls[q]))
            }
        );
    }
    let lost = Num::real(&c.time_lost, HUMAN_DIGITS);
    out += &format!(
        "intruder {} first uncovered at t = {}; configuration reached at t = {}\n",
        c.uncovered + 1,
        human(&lost.exact, &lost.decimal),
        human(&c.time.to_string(), &c.time.to_decimal(HUMAN_DIGITS))
    );
    let hv = |v: &crate::exact::Value| human(&v.to_string(), &v.to_decimal(HUMAN_DIGITS));
    for (g, (st, p)) in s.guards.iter().zip(c.states.iter().zip(&c.guards)) {
        out += &format!(
            "  guard {}-{} then: {}, at ({}, {})\n",
            g.segment[0],
            g.segment[1],
            super::law::state_text(g.segment, *st),
            hv(&p[0]),
            hv(&p[1])
        );
    }
    out
}

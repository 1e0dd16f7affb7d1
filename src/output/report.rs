//! The HTML report (SPEC §11, issue 7): one self-contained page (no network) with the SVG
//! picture, the verdict, r_max, the simulation's exact events, and an animation of the
//! intruder and the guards with a time slider.
//!
//! Exactness: every guard position and coverage flag in the animation comes from the exact
//! law at a rational point of the path; only the conversion to screen coordinates uses doubles
//! (drawing). The page carries a self-test (`#selftest` in the URL): it moves the slider and
//! writes into `#selftest` whether the intruder and the guards moved, and any script error.

use crate::exact::rational::{format_rational, to_f64_approx};
use crate::exact::{Rational, Value};
use crate::geom::curve::QPoint;
use crate::geom::Triangulation;
use crate::law::sim::{EventKind, Simulation};
use crate::law::sim_multi::MultiSimulation;
use crate::law::strategy::{State, Strategy};
use crate::output::render::Canvas;
use crate::rmax::{Rmax, RmaxReport};
use crate::verify::multi::MultiVerdict;
use crate::verify::verdict::Verdict;
use serde_json::json;

/// Most animation frames (each is an exact evaluation of every guard's law).
pub const MAX_FRAMES: usize = 240;

/// One animation frame: time, intruder, guards (screen coordinates), coverage.
#[derive(Clone, Debug)]
pub struct Frame {
    pub time: f64,
    pub intruder: [f64; 2],
    pub guards: Vec<[f64; 2]>,
    pub states: Vec<State>,
    pub covered: bool,
    /// With k >= 2 intruders: intruders 2..k and whether each is covered.
    pub others: Vec<[f64; 2]>,
    pub others_covered: Vec<bool>,
}

fn v64(v: &Value) -> f64 {
    match v {
        Value::K1(s) => s.to_f64_approx(),
        Value::Real(r) => r.to_f64_approx(),
    }
}

/// Frames at rational points of the path, spread over its legs in proportion to their
/// lengths (at least one per leg, path vertices included).
pub fn frames(
    s: &Strategy,
    tri: &Triangulation,
    canvas: &Canvas,
    path: &[QPoint],
    budget: usize,
) -> Vec<Frame> {
    let len = |a: &QPoint, b: &QPoint| {
        let d = [
            to_f64_approx(&(&b[0] - &a[0])),
            to_f64_approx(&(&b[1] - &a[1])),
        ];
        d[0].hypot(d[1])
    };
    let total: f64 = path.windows(2).map(|w| len(&w[0], &w[1])).sum();
    let r = to_f64_approx(&s.ratio).max(f64::MIN_POSITIVE);
    let mut out = Vec::new();
    let mut push = |p: &QPoint, time: f64| {
        let Some(pl): Option<Vec<_>> = (0..s.guards.len()).map(|i| s.placement(i, p)).collect()
        else {
            return;
        };
        let covered = !s.uncovered(tri, &s.covered(tri, &pl), p);
        out.push(Frame {
            time,
            intruder: canvas.map([to_f64_approx(&p[0]), to_f64_approx(&p[1])]),
            guards: pl
                .iter()
                .map(|x| canvas.map([v64(&x.position[0]), v64(&x.position[1])]))
                .collect(),
            states: pl.iter().map(|x| x.state).collect(),
            covered,
            others: Vec::new(),
            others_covered: Vec::new(),
        });
    };
    let Some(first) = path.first() else {
        return Vec::new();
    };
    push(first, 0.0);
    let mut t0 = 0.0;
    for w in path.windows(2) {
        let l = len(&w[0], &w[1]);
        let m = if total > 0.0 {
            ((budget as f64) * l / total).ceil().max(1.0) as i64
        } else {
            1
        };
        for k in 1..=m {
            let u = Rational::new(k.into(), m.into());
            let p = [
                &w[0][0] + &u * (&w[1][0] - &w[0][0]),
                &w[0][1] + &u * (&w[1][1] - &w[0][1]),
            ];
            push(&p, t0 + (k as f64 / m as f64) * l / r);
        }
        t0 += l / r;
    }
    out
}

/// Frames for k intruders at common times (drawing): at each, every intruder at a rational
/// point of its path near that time (the double parameter of its leg, read exactly; after its
/// end, at its end), and the law for k intruders evaluated exactly there.
pub fn frames_k(
    s: &Strategy,
    tri: &Triangulation,
    canvas: &Canvas,
    paths: &[Vec<QPoint>],
    budget: usize,
) -> Vec<Frame> {
    let r = to_f64_approx(&s.ratio).max(f64::MIN_POSITIVE);
    let f = |p: &QPoint| [to_f64_approx(&p[0]), to_f64_approx(&p[1])];
    let legs: Vec<Vec<f64>> = paths
        .iter()
        .map(|p| {
            p.windows(2)
                .map(|w| {
                    let (a, b) = (f(&w[0]), f(&w[1]));
                    (b[0] - a[0]).hypot(b[1] - a[1]) / r
                })
                .collect()
        })
        .collect();
    let total = legs
        .iter()
        .map(|l| l.iter().sum::<f64>())
        .fold(0.0f64, f64::max);
    let at = |q: usize, t: f64| -> Option<QPoint> {
        let path = &paths[q];
        let mut t0 = 0.0;
        for (j, &d) in legs[q].iter().enumerate() {
            if t <= t0 + d && d > 0.0 {
                let u = crate::exact::rational::from_f64_exact(((t - t0) / d).clamp(0.0, 1.0))?;
                let (a, b) = (&path[j], &path[j + 1]);
                return Some([&a[0] + &u * (&b[0] - &a[0]), &a[1] + &u * (&b[1] - &a[1])]);
            }
            t0 += d;
        }
        path.last().cloned()
    };
    let mut out = Vec::new();
    let n = budget.max(2);
    for k in 0..n {
        let t = total * k as f64 / (n - 1) as f64;
        let Some(pts): Option<Vec<QPoint>> = (0..paths.len()).map(|q| at(q, t)).collect() else {
            continue;
        };
        let Some(pl) = s.placements_k(&pts) else {
            continue;
        };
        let cov: Vec<bool> = (0..pts.len())
            .map(|q| !s.uncovered(tri, &s.covered(tri, &pl), &pts[q]))
            .collect();
        out.push(Frame {
            time: t,
            intruder: canvas.map(f(&pts[0])),
            guards: pl
                .iter()
                .map(|x| canvas.map([v64(&x.position[0]), v64(&x.position[1])]))
                .collect(),
            states: pl.iter().map(|x| x.state).collect(),
            covered: cov[0],
            others: pts[1..].iter().map(|p| canvas.map(f(p))).collect(),
            others_covered: cov[1..].to_vec(),
        });
    }
    out
}

/// What the page reports: one intruder's verdict and simulation, or k intruders'.
pub enum Run<'a> {
    One {
        verdict: &'a Verdict,
        sim: &'a Simulation,
    },
    Many {
        verdict: &'a MultiVerdict,
        sim: &'a MultiSimulation,
    },
}

/// Escape text for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

pub struct ReportParts<'a> {
    pub title: &'a str,
    pub svg: String,
    pub law: &'a Strategy,
    pub run: Run<'a>,
    pub rmax: Option<&'a RmaxReport>,
    /// What the animation shows ("the counterexample", "adversary random:1:6").
    pub animation: &'a str,
    pub frames: Vec<Frame>,
    pub digits: usize,
}

/// The page.
pub fn html(p: &ReportParts) -> String {
    let (verdict, events) = match &p.run {
        Run::One { verdict, sim } => (one_verdict(p, verdict), one_events(p, sim)),
        Run::Many { verdict, sim } => (many_verdict(p, verdict), many_events(p, sim)),
    };
    page(p, verdict, events)
}

fn time_item(p: &ReportParts, what: String, t: &crate::exact::Real) -> String {
    format!(
        "<li>{what} at t = {} <code>{}</code></li>",
        t.to_decimal(p.digits.min(12)),
        esc(&t.to_sqrt_sum().map_or(t.to_string(), |s| s.to_string()))
    )
}

fn kind_text(k: EventKind) -> &'static str {
    match k {
        EventKind::Lost => "lost",
        EventKind::Regained => "regained",
    }
}

fn one_events(p: &ReportParts, sim: &Simulation) -> String {
    sim.events
        .iter()
        .map(|e| time_item(p, format!("coverage {}", kind_text(e.kind)), &e.time))
        .collect()
}

fn many_events(p: &ReportParts, sim: &MultiSimulation) -> String {
    sim.events
        .iter()
        .map(|e| {
            time_item(
                p,
                format!(
                    "intruder {}: coverage {}",
                    e.intruder + 1,
                    kind_text(e.kind)
                ),
                &e.time,
            )
        })
        .collect()
}

fn many_verdict(p: &ReportParts, v: &MultiVerdict) -> String {
    match &v.counterexample {
        None => format!(
            "<b>tracked</b> with {} intruders at r = {}: no configuration leaves one uncovered",
            v.intruders,
            format_rational(&p.law.ratio)
        ),
        Some(ce) => format!(
            "<b>escapes</b> with {} intruders at r = {}: intruder {} is uncovered at p* = ({}, {}) once {} other{} stand in place; first loss at t = {}, the configuration stands from t = {}",
            v.intruders,
            format_rational(&p.law.ratio),
            ce.uncovered + 1,
            esc(&format_rational(&ce.point[0])),
            esc(&format_rational(&ce.point[1])),
            ce.helpers,
            if ce.helpers == 1 { "" } else { "s" },
            ce.time_lost.to_decimal(p.digits),
            ce.time.to_decimal(p.digits)
        ),
    }
}

fn one_verdict(p: &ReportParts, v: &Verdict) -> String {
    match &v.counterexample {
        None => format!(
            "<b>tracked</b> at r = {}: every intruder position is triangle-covered",
            format_rational(&p.law.ratio)
        ),
        Some(ce) => format!(
            "<b>escapes</b> at r = {}: p* = ({}, {}) is uncovered; first loss at t = {}, reaches p* at t = {}",
            format_rational(&p.law.ratio),
            esc(&format_rational(&ce.point[0])),
            esc(&format_rational(&ce.point[1])),
            ce.time_lost.to_decimal(p.digits),
            ce.time_at_point.to_decimal(p.digits)
        ),
    }
}

fn page(p: &ReportParts, verdict: String, events: String) -> String {
    let rmax = match p.rmax.map(|r| &r.rmax) {
        None => "r_max: not computed".to_string(),
        Some(Rmax::Zero { .. }) => "r_max = 0 (decided exactly)".to_string(),
        Some(Rmax::Infinite { .. }) => "r_max = +∞ (decided exactly)".to_string(),
        Some(Rmax::Bracket { lo, hi }) => format!(
            "r_max ∈ [{}, {}] (tracked at lo, escapes at hi)",
            esc(&format_rational(lo)),
            esc(&format_rational(hi))
        ),
    };
    let events = if events.is_empty() {
        "<li>no coverage event</li>".to_string()
    } else {
        events
    };
    let data = json!({
        "frames": p.frames.iter().map(|f| {
            let mut o = json!({
                "t": f.time,
                "p": f.intruder,
                "g": f.guards,
                "s": f.states,
                "c": f.covered,
            });
            if !f.others.is_empty() {
                o["q"] = json!(f.others);
                o["qc"] = json!(f.others_covered);
            }
            o
        }).collect::<Vec<_>>(),
    });
    // k >= 2 intruders: the others' circles (apart from #vigil-anim, which the self-test
    // reads) and their coverage in the status line; nothing for one intruder.
    let others = p.frames.first().map_or(0, |f| f.others.len());
    let others_svg: String = (0..others)
        .map(|q| {
            format!(
                r##"<circle class="other" id="intruder{}" r="8" fill="{}" stroke="#000" stroke-width="2"/>"##,
                q + 1,
                crate::output::render::intruder_colour(q + 1)
            )
        })
        .collect();
    let others_svg = if others > 0 {
        format!(r##"<g id="vigil-others">{others_svg}</g>"##)
    } else {
        String::new()
    };
    let others_js = if others > 0 {
        r##" (f.q || []).forEach((q, i) => { const c = document.getElementById("intruder" + (i + 1)); if (c) { c.setAttribute("cx", q[0]); c.setAttribute("cy", q[1]); } }); const all = [f.c].concat(f.qc || []); st.textContent = all.map((c, i) => "intruder " + (i + 1) + (c ? " covered" : " UNCOVERED")).join(", "); st.className = all.every((c) => c) ? "covered" : "uncovered";"##
    } else {
        ""
    };
    let guards_svg: String = (0..p.law.guards.len())
        .map(|i| format!(r##"<circle class="guard" id="guard{i}" r="9" fill="#d00000" stroke="#000" stroke-width="2"/>"##))
        .collect();
    let overlay = format!(
        r##"{others_svg}<g id="vigil-anim">{guards_svg}<circle id="intruder" r="9" fill="#1060ff" stroke="#000" stroke-width="2"/></g></svg>"##
    );
    let svg = match p.svg.rfind("</svg>") {
        Some(k) => format!("{}{}", &p.svg[..k], overlay),
        None => p.svg.clone(),
    };
    format!(
        r##"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; color: #222; }}
#pic svg {{ max-width: 100%; height: auto; border: 1px solid #ccc; }}
#controls {{ margin: 0.8em 0; }}
#slider {{ width: 60%; }}
.covered {{ color: #107010; }} .uncovered {{ color: #c00000; font-weight: bold; }}
</style></head>
<body>
<h1>{title}</h1>
<p id="verdict">{verdict}</p>
<p id="rmax">{rmax}</p>
<div id="pic">{svg}</div>
<div id="controls"><input type="range" id="slider" min="0" max="{maxk}" value="0" step="1">
 t = <span id="time">0</span> <span id="status"></span> <span id="modes"></span></div>
<p>Animation: {animation} ({nframes} frames, each an exact evaluation of the law; positions drawn in doubles).</p>
<h2>Coverage events (exact times, v_e = r, v_g = 1)</h2><ul id="events">{events}</ul>
<pre id="selftest"></pre>
<script>
"use strict";
const DATA = {data};
const errors = [];
window.addEventListener("error", (e) => errors.push(String(e.message)));
const slider = document.getElementById("slider");
function show(k) {{
  const f = DATA.frames[k];
  if (!f) return;
  const ip = document.getElementById("intruder");
  ip.setAttribute("cx", f.p[0]); ip.setAttribute("cy", f.p[1]);
  f.g.forEach((g, i) => {{
    const c = document.getElementById("guard" + i);
    if (c) {{ c.setAttribute("cx", g[0]); c.setAttribute("cy", g[1]); }}
  }});
  document.getElementById("time").textContent = f.t.toFixed(6);
  const st = document.getElementById("status");
  st.textContent = f.c ? "covered" : "UNCOVERED";
  st.className = f.c ? "covered" : "uncovered";
  document.getElementById("modes").textContent = "mode: " + f.s.join(", ");{others_js}
}}
slider.addEventListener("input", () => show(Number(slider.value)));
show(0);
if (location.hash === "#selftest") {{
  const pos = () => Array.from(document.querySelectorAll("#vigil-anim circle"))
    .map((c) => c.getAttribute("cx") + "," + c.getAttribute("cy"));
  const before = pos();
  slider.value = String(DATA.frames.length - 1);
  slider.dispatchEvent(new Event("input"));
  const after = pos();
  const intruderMoved = before[before.length - 1] !== after[after.length - 1];
  const guardsMoved = before.slice(0, -1).some((p, i) => p !== after[i]);
  document.getElementById("selftest").textContent =
    "selftest: " + (errors.length ? "errors " + errors.join("; ") : "ok") +
    " intruder_moved=" + intruderMoved + " guards_moved=" + guardsMoved;
}}
</script>
</body></html>
"##,
        title = esc(p.title),
        maxk = p.frames.len().saturating_sub(1),
        nframes = p.frames.len(),
        animation = esc(p.animation),
    )
}

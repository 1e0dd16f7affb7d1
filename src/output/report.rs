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
use crate::law::strategy::{State, Strategy};
use crate::output::render::Canvas;
use crate::rmax::{Rmax, RmaxReport};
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
    pub verdict: &'a Verdict,
    pub rmax: Option<&'a RmaxReport>,
    pub sim: &'a Simulation,
    /// What the animation shows ("the counterexample", "adversary random:1:6").
    pub animation: &'a str,
    pub frames: Vec<Frame>,
    pub digits: usize,
}

/// The page.
pub fn html(p: &ReportParts) -> String {
    let verdict = match &p.verdict.counterexample {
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
    };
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
    let events: String = p
        .sim
        .events
        .iter()
        .map(|e| {
            format!(
                "<li>coverage {} at t = {} <code>{}</code></li>",
                match e.kind {
                    EventKind::Lost => "lost",
                    EventKind::Regained => "regained",
                },
                e.time.to_decimal(p.digits.min(12)),
                esc(&e
                    .time
                    .to_sqrt_sum()
                    .map_or(e.time.to_string(), |s| s.to_string()))
            )
        })
        .collect();
    let events = if events.is_empty() {
        "<li>no coverage event</li>".to_string()
    } else {
        events
    };
    let data = json!({
        "frames": p.frames.iter().map(|f| json!({
            "t": f.time,
            "p": f.intruder,
            "g": f.guards,
            "s": f.states,
            "c": f.covered,
        })).collect::<Vec<_>>(),
    });
    let guards_svg: String = (0..p.law.guards.len())
        .map(|i| format!(r##"<circle class="guard" id="guard{i}" r="9" fill="#d00000" stroke="#000" stroke-width="2"/>"##))
        .collect();
    let overlay = format!(
        r##"<g id="vigil-anim">{guards_svg}<circle id="intruder" r="9" fill="#1060ff" stroke="#000" stroke-width="2"/></g></svg>"##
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
  document.getElementById("modes").textContent = "mode: " + f.s.join(", ");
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

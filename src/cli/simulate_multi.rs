//! `vigil simulate` with k >= 2 intruders (issue 21): K polylines or adversaries, or the
//! replay of a k-intruder counterexample; the guards by the law for k intruders
//! (`law::sim_multi`), coverage events per intruder at exact times.

use super::simulate_input::CertifiedK;
use crate::exact::rational::format_rational;
use crate::exact::Real;
use crate::law::sim::EventKind;
use crate::law::sim_multi::MultiSimulation;
use crate::law::strategy::{State, Strategy};
use crate::output::{count, human, point, Num, HUMAN_DIGITS};
use serde::Serialize;

/// The replay of a k-intruder counterexample: when every intruder has arrived (at the
/// certified time, exactly) the uncovered one is uncovered.
pub(super) struct ReplayK {
    pub certified: CertifiedK,
    pub time_matches: bool,
    pub uncovered_at_end: bool,
    pub first_loss: Option<Real>,
    pub first_loss_matches: bool,
}

impl ReplayK {
    pub(super) fn check(sim: &MultiSimulation, certified: CertifiedK) -> ReplayK {
        let time_matches = (&certified.time - &Real::from_sqrt_sum(&sim.duration)).sign()
            == crate::exact::Sign::Zero;
        let uncovered_at_end = sim.covered_at_end(certified.uncovered) == Some(false);
        let first_loss = sim.first_loss(certified.uncovered);
        let first_loss_matches = first_loss
            .as_ref()
            .is_some_and(|f| (&certified.time_lost - f).sign() == crate::exact::Sign::Zero);
        ReplayK {
            certified,
            time_matches,
            uncovered_at_end,
            first_loss,
            first_loss_matches,
        }
    }

    fn reproduced(&self) -> bool {
        self.time_matches && self.uncovered_at_end && self.first_loss_matches
    }
}

#[derive(Serialize)]
struct EventJson {
    kind: EventKind,
    time: Num,
}

#[derive(Serialize)]
struct IntruderJson {
    path: Vec<[String; 2]>,
    /// |path| / r (then it waits at its end).
    duration: Num,
    covered_at_start: bool,
    events: Vec<EventJson>,
}

#[derive(Serialize)]
struct ModeJson {
    from: Num,
    mode: Vec<State>,
    /// Per intruder.
    covered: Vec<bool>,
}

#[derive(Serialize)]
struct ReplayJson {
    uncovered: usize,
    time_certified: String,
    time_matches: bool,
    uncovered_at_end: bool,
    time_lost_certified: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    first_loss: Option<Num>,
    first_loss_matches: bool,
    reproduced: bool,
}

#[derive(Serialize)]
struct SimulateKReport {
    intruders: usize,
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    /// When the last intruder arrives.
    duration: Num,
    paths: Vec<IntruderJson>,
    modes: Vec<ModeJson>,
    /// Per guard, the largest of the intruders' single-intruder speed bounds (0: never moves).
    max_speed: Vec<Num>,
    speed_ok: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    replay: Option<ReplayJson>,
}

pub(super) fn json(
    s: &Strategy,
    sim: &MultiSimulation,
    replay: Option<&ReplayK>,
    digits: usize,
) -> String {
    let zero = crate::exact::SqrtSum::zero();
    let rep = SimulateKReport {
        intruders: sim.runs.len(),
        ratio: format_rational(&s.ratio),
        metric: s.metric,
        type2: s.type2,
        duration: Num::sqrt_sum(&sim.duration, digits),
        paths: sim
            .runs
            .iter()
            .enumerate()
            .map(|(q, r)| IntruderJson {
                path: r.path.iter().map(point).collect(),
                duration: Num::sqrt_sum(&r.duration, digits),
                covered_at_start: sim.covered_at_start[q],
                events: sim
                    .events
                    .iter()
                    .filter(|e| e.intruder == q)
                    .map(|e| EventJson {
                        kind: e.kind,
                        time: Num::real(&e.time, digits),
                    })
                    .collect(),
            })
            .collect(),
        modes: sim
            .spans
            .iter()
            .map(|m| ModeJson {
                from: Num::real(&m.from, digits),
                mode: m.mode.clone(),
                covered: m.covered.clone(),
            })
            .collect(),
        max_speed: sim
            .max_speed
            .iter()
            .map(|v| Num::sqrt_sum(v.as_ref().unwrap_or(&zero), digits)) // Invariant: None = never moves, speed 0
            .collect(),
        speed_ok: sim.speed_ok,
        replay: replay.map(|r| ReplayJson {
            uncovered: r.certified.uncovered,
            time_certified: r.certified.time_text.clone(),
            time_matches: r.time_matches,
            uncovered_at_end: r.uncovered_at_end,
            time_lost_certified: r.certified.time_lost_text.clone(),
            first_loss: r.first_loss.as_ref().map(|t| Num::real(t, digits)),
            first_loss_matches: r.first_loss_matches,
            reproduced: r.reproduced(),
        }),
    };
    crate::output::document("simulate", &rep)
}

pub(super) fn text(s: &Strategy, sim: &MultiSimulation, replay: Option<&ReplayK>) -> String {
    let hr = |x: &Real| {
        let n = Num::real(x, HUMAN_DIGITS);
        human(&n.exact, &n.decimal)
    };
    let hk = |x: &crate::exact::SqrtSum| human(&x.to_string(), &x.to_decimal(HUMAN_DIGITS));
    let mut out = format!(
        "{}: {} intruders, all arrived at t = {}, {}\n",
        super::curves::setting(s),
        sim.runs.len(),
        hk(&sim.duration),
        count(sim.spans.len().saturating_sub(1), "mode change")
    );
    for (q, r) in sim.runs.iter().enumerate() {
        out += &format!(
            "  intruder {}: {}, arrives at t = {}, {} at the start\n",
            q + 1,
            count(r.legs.len(), "leg"),
            hk(&r.duration),
            if sim.covered_at_start[q] {
                "covered"
            } else {
                "uncovered"
            }
        );
        for e in sim.events.iter().filter(|e| e.intruder == q) {
            out += &format!(
                "    coverage {} at t = {}\n",
                match e.kind {
                    EventKind::Lost => "lost",
                    EventKind::Regained => "regained",
                },
                hr(&e.time)
            );
        }
    }
    out += &super::simulate::speed_lines(&sim.max_speed);
    if let Some(r) = replay {
        let yes = |b: bool| if b { "" } else { "NOT " };
        out += &format!(
            "replay: {}reproduced: intruder {} first uncovered at t = {} ({}as certified: {}), {}uncovered once all have arrived, at t = {} ({}as certified: {})\n",
            yes(r.reproduced()),
            r.certified.uncovered + 1,
            r.first_loss.as_ref().map_or("never".into(), hr),
            yes(r.first_loss_matches),
            r.certified.time_lost_text,
            yes(r.uncovered_at_end),
            hk(&sim.duration),
            yes(r.time_matches),
            r.certified.time_text,
        );
    }
    out
}

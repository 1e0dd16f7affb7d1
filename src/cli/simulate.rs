//! `vigil simulate`: the intruder along a polyline (given, an adversary, or a certify
//! counterexample replayed), the guards by the law, coverage events at exact times.

use super::options::{GuardArg, Input, LawOpts, OutputOpts, RatioArg};
use super::simulate_input::{self as input, Adversary, Certified};
use super::Ctx;
use crate::error::{Error, ParseError};
use crate::exact::rational::format_rational;
use crate::exact::{Rational, Real};
use crate::law::sim::{EventKind, Simulation};
use crate::law::strategy::State;
use crate::output::{count, human, point, Num, HUMAN_DIGITS};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub ratio: RatioArg,
    /// The intruder's polyline: a JSON file `{"path": [[x, y], ...]}` (or a bare list).
    /// Repeat for several intruders (then the --adversary ones follow, in order).
    #[arg(long, value_name = "FILE", conflicts_with = "replay")]
    pub path: Vec<PathBuf>,
    /// A generated intruder: shortest:X,Y | random:SEED (or random:SEED:STEPS, default 8
    /// steps) | oscillate:GUARD (or oscillate:GUARD:K, default 3 round trips); at most 1000
    /// steps or round trips; from the scene's intruder start, else the centroid of the
    /// first triangle (intruder q from the scene's q-th "intruders" start). Repeat for
    /// several intruders.
    #[arg(
        long,
        value_name = "NAME",
        conflicts_with = "replay",
        allow_hyphen_values = true
    )]
    pub adversary: Vec<String>,
    /// Replay the counterexample of a `vigil certify --json` output saved to this file: the
    /// intruder must be first uncovered exactly at its `time_lost` and reach p* uncovered
    /// exactly at its `time_at_point` (the report says whether it was reproduced). A
    /// k-intruder counterexample (`certify --intruders K --json`) replays every intruder's
    /// path: the uncovered one must be first uncovered exactly at its `time_lost`, and be
    /// uncovered once all have arrived, exactly at its `time`.
    #[arg(long, value_name = "FILE")]
    pub replay: Option<PathBuf>,
    /// Also check line of sight (the segment guard-intruder inside P) at every stretch.
    #[arg(long)]
    pub line_of_sight: bool,
    #[command(flatten)]
    pub law: LawOpts,
    #[command(flatten)]
    pub guards: GuardArg,
    /// The number of intruders K: one --path or --adversary each (the default: as many as
    /// given), or those of a --replay certificate.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub intruders: Option<u32>,
    #[command(flatten)]
    pub out: OutputOpts,
}

/// The default intruder start: the scene's, else the centroid of triangle 0.
pub(super) fn start_of(p: &crate::pipeline::Pipeline) -> Result<crate::geom::curve::QPoint, Error> {
    if let Some(q) = &p.scene().intruder {
        return Ok(q.clone());
    }
    let tv = p
        .tri()
        .triangles()
        .first()
        .ok_or_else(|| Error::Internal("no triangle".into()))?;
    let three = Rational::from_integer(3.into());
    let c = |k: usize| {
        tv.iter()
            .map(|&v| p.scene().polygon.point(v as usize)[k].clone())
            .fold(Rational::from_integer(0.into()), |a, b| a + b)
            / &three
    };
    Ok([c(0), c(1)])
}

/// The replay's verdict: the intruder is first uncovered exactly at the certified first
/// loss, and ends at p* uncovered exactly at the certified arrival time.
struct Replay {
    certified: Certified,
    first_loss_matches: bool,
    reaches_point: bool,
    first_loss: Option<Real>,
}

impl Replay {
    fn reproduced(&self) -> bool {
        self.reaches_point && self.first_loss_matches
    }
}

fn replay_check(sim: &Simulation, certified: Certified) -> Replay {
    let ends_uncovered = sim
        .legs
        .iter()
        .rev()
        .find_map(|l| l.last())
        .is_some_and(|st| !st.covered);
    let same_time = (certified.at_point() - &Real::from_sqrt_sum(&sim.duration)).sign()
        == crate::exact::Sign::Zero;
    let first_loss = sim.first_loss();
    let first_loss_matches = first_loss
        .as_ref()
        .is_some_and(|f| (certified.lost() - f).sign() == crate::exact::Sign::Zero);
    Replay {
        certified,
        first_loss_matches,
        reaches_point: ends_uncovered && same_time,
        first_loss,
    }
}

#[derive(Serialize)]
struct EventJson {
    kind: EventKind,
    time: Num,
    leg: usize,
    /// The parameter on the leg, in [0, 1].
    u: Num,
}

#[derive(Serialize)]
struct ModeJson {
    /// The exact time the mode is entered.
    from: Num,
    mode: Vec<State>,
    covered: bool,
}

#[derive(Serialize)]
struct SightSample {
    leg: usize,
    time: Num,
    covered: bool,
    /// Per guard: "visible", "hidden", or "unknown" where its position is not in one
    /// quadratic extension.
    visible: Vec<&'static str>,
}

#[derive(Serialize)]
struct LineOfSight {
    samples: Vec<SightSample>,
    uncovered_but_seen: usize,
    covered_but_unseen: usize,
}

#[derive(Serialize)]
struct ReplayJson {
    time_lost_certified: String,
    time_at_point_certified: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    first_loss: Option<Num>,
    first_loss_matches: bool,
    reaches_point: bool,
    reproduced: bool,
}

#[derive(Serialize)]
pub(super) struct SimulateReport {
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    path: Vec<[String; 2]>,
    duration: Num,
    covered_at_start: bool,
    events: Vec<EventJson>,
    modes: Vec<ModeJson>,
    /// Per guard, the largest average speed over a stretch (0 for a guard that never moves).
    max_speed: Vec<Num>,
    speed_ok: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    line_of_sight: Option<LineOfSight>,
    #[serde(skip_serializing_if = "Option::is_none")]
    replay: Option<ReplayJson>,
}

/// (uncovered samples some guard sees, covered samples no guard sees).
fn sight_summary(sim: &Simulation) -> (usize, usize) {
    let seen = |x: &crate::law::sim::Sight| x.visible.contains(&Some(true));
    (
        sim.sight.iter().filter(|x| !x.covered && seen(x)).count(),
        sim.sight.iter().filter(|x| x.covered && !seen(x)).count(),
    )
}

/// Each guard's largest average speed, a line each (shared with the k-intruder report).
pub(super) fn speed_lines(max_speed: &[Option<crate::exact::SqrtSum>]) -> String {
    max_speed
        .iter()
        .enumerate()
        .map(|(i, v)| {
            format!(
                "  guard {i}: largest average speed {}\n",
                v.as_ref().map_or("0 (never moves)".into(), |v| human(
                    &v.to_string(),
                    &v.to_decimal(HUMAN_DIGITS)
                ))
            )
        })
        .collect()
}

/// The simulation in words.
fn report_text(
    s: &crate::law::strategy::Strategy,
    sim: &Simulation,
    replay: Option<&Replay>,
) -> String {
    let hr = |x: &Real| {
        let n = Num::real(x, HUMAN_DIGITS);
        human(&n.exact, &n.decimal)
    };
    let mut text = format!(
        "{}: {}, duration {}, {} at the start, {}\n",
        super::curves::setting(s),
        count(sim.legs.len(), "leg"),
        human(
            &sim.duration.to_string(),
            &sim.duration.to_decimal(HUMAN_DIGITS)
        ),
        if sim.covered_at_start {
            "covered"
        } else {
            "uncovered"
        },
        count(sim.modes.len().saturating_sub(1), "mode change")
    );
    for e in &sim.events {
        text += &format!(
            "  coverage {} at t = {} (leg {})\n",
            match e.kind {
                EventKind::Lost => "lost",
                EventKind::Regained => "regained",
            },
            hr(&e.time),
            e.leg
        );
    }
    if sim.events.is_empty() {
        text += "  no coverage event\n";
    }
    text += &speed_lines(&sim.max_speed);
    let (seen, unseen) = sight_summary(sim);
    if !sim.sight.is_empty() {
        text += &format!(
            "line of sight at {}: {seen} uncovered but seen by a guard, {unseen} covered but seen by none\n",
            count(sim.sight.len(), "stretch sample")
        );
    }
    if let Some(r) = replay {
        let yes = |b: bool| if b { "" } else { "NOT " };
        text += &format!(
            "replay: {}reproduced: first loss at t = {} ({}as certified: {}), reaches p* at t = {} ({}as certified: {})\n",
            yes(r.reproduced()),
            r.first_loss.as_ref().map_or("never".into(), hr),
            yes(r.first_loss_matches),
            r.certified.time_lost,
            human(&sim.duration.to_string(), &sim.duration.to_decimal(HUMAN_DIGITS)),
            yes(r.reaches_point),
            r.certified.time_at_point,
        );
    }
    text
}

/// The simulation as `vigil/1` JSON (built only when printed: every time's decimal costs).
fn report_json(
    s: &crate::law::strategy::Strategy,
    sim: &Simulation,
    replay: Option<&Replay>,
    digits: usize,
) -> SimulateReport {
    let zero = crate::exact::SqrtSum::zero();
    let (seen, unseen) = sight_summary(sim);
    SimulateReport {
        ratio: format_rational(&s.ratio),
        metric: s.metric,
        type2: s.type2,
        path: sim.path.iter().map(point).collect(),
        duration: Num::sqrt_sum(&sim.duration, digits),
        covered_at_start: sim.covered_at_start,
        events: sim
            .events
            .iter()
            .map(|e| EventJson {
                kind: e.kind,
                time: Num::real(&e.time, digits),
                leg: e.leg,
                u: Num::real(&e.u, digits),
            })
            .collect(),
        modes: sim
            .modes
            .iter()
            .map(|m| ModeJson {
                from: Num::real(&m.from, digits),
                mode: m.mode.clone(),
                covered: m.covered,
            })
            .collect(),
        max_speed: sim
            .max_speed
            .iter()
            .map(|v| match v {
                Some(v) => Num::sqrt_sum(v, digits),
                None => Num::sqrt_sum(&zero, digits),
            })
            .collect(),
        speed_ok: sim.speed_ok,
        line_of_sight: (!sim.sight.is_empty()).then(|| LineOfSight {
            samples: sim
                .sight
                .iter()
                .map(|x| SightSample {
                    leg: x.leg,
                    time: Num::real(&x.time, digits),
                    covered: x.covered,
                    visible: x
                        .visible
                        .iter()
                        .map(|v| match v {
                            Some(true) => "visible",
                            Some(false) => "hidden",
                            None => "unknown",
                        })
                        .collect(),
                })
                .collect(),
            uncovered_but_seen: seen,
            covered_but_unseen: unseen,
        }),
        replay: replay.map(|r| ReplayJson {
            time_lost_certified: r.certified.time_lost.clone(),
            time_at_point_certified: r.certified.time_at_point.clone(),
            first_loss: r.first_loss.as_ref().map(|t| Num::real(t, digits)),
            first_loss_matches: r.first_loss_matches,
            reaches_point: r.reaches_point,
            reproduced: r.reproduced(),
        }),
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        // The intruders' arguments are checked before the (costly) law is built.
        let adversaries = self
            .adversary
            .iter()
            .map(|a| Adversary::parse(a, &ctx.limits).map(|p| (a.as_str(), p)))
            .collect::<Result<Vec<_>, _>>()?;
        let given = self.path.len() + adversaries.len();
        let k = self.intruders.map_or(given.max(1), |k| k as usize);
        if given > 0 && given != k {
            return Err(Error::Parse(ParseError::new(format!(
                "--intruders {k}, but {} given (one --path or --adversary per intruder)",
                count(given, "intruder path")
            ))));
        }
        let replayed = match &self.replay {
            Some(f) => Some(input::read_any_replay(f, &ctx.limits)?),
            None => None,
        };
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        let r = self.ratio.of(p.scene(), &ctx.limits)?;
        let s = p.law(&r, self.law.metric(), self.law.type2())?;
        if k >= 2 || matches!(replayed, Some(input::Replayed::Many(_))) {
            return self.run_k(&p, &s, &adversaries, replayed, ctx, out);
        }
        let mut certified = None;
        let points = match (self.path.first(), adversaries.first(), replayed) {
            (Some(f), _, _) => input::read_path(f, &ctx.limits)?,
            (_, _, Some(input::Replayed::One(pts, times))) => {
                certified = Some(times);
                pts
            }
            (_, Some((name, adv)), _) => input::adversary(adv, name, &s, p.tri(), &start_of(&p)?)?,
            _ => {
                return Err(Error::Parse(ParseError::new(
                    "give the intruder: --path FILE, --adversary NAME or --replay CERT",
                )))
            }
        };
        let sim = crate::law::sim::simulate_with(&s, p.tri(), &points, self.line_of_sight)?;
        if !sim.speed_ok {
            return Err(Error::Internal(
                "a guard moved faster than v_g: the law's Lipschitz bound is violated".into(),
            ));
        }
        let rep = certified.map(|c| replay_check(&sim, c));
        let text = if self.out.json {
            crate::output::document(
                "simulate",
                &report_json(&s, &sim, rep.as_ref(), self.out.digits),
            )
        } else {
            report_text(&s, &sim, rep.as_ref())
        };
        super::write_out(out, &text)?;
        Ok(0)
    }
}

impl Args {
    /// K >= 2 intruders: their paths (files, then adversaries from the scene's starts), or a
    /// k-intruder counterexample's, through `law::sim_multi`.
    fn run_k(
        &self,
        p: &crate::pipeline::Pipeline,
        s: &crate::law::strategy::Strategy,
        adversaries: &[(&str, Adversary)],
        replayed: Option<input::Replayed>,
        ctx: &Ctx,
        out: &mut dyn std::io::Write,
    ) -> Result<i32, Error> {
        let mut certified = None;
        let paths: Vec<Vec<crate::geom::curve::QPoint>> = match replayed {
            Some(input::Replayed::Many(c)) => {
                let paths = c.paths.clone();
                certified = Some(c);
                paths
            }
            Some(input::Replayed::One(..)) => {
                return Err(Error::Parse(ParseError::new(
                    "--replay holds a one-intruder counterexample: replay it without --intruders",
                )))
            }
            None => {
                let mut paths = Vec::new();
                for f in &self.path {
                    paths.push(input::read_path(f, &ctx.limits)?);
                }
                for (name, adv) in adversaries {
                    let q = paths.len();
                    let start = match p.scene().intruders.as_ref().and_then(|v| v.get(q)) {
                        Some(x) => x.clone(),
                        None => start_of(p)?,
                    };
                    paths.push(input::adversary(adv, name, s, p.tri(), &start)?);
                }
                if paths.is_empty() {
                    return Err(Error::Parse(ParseError::new(
                        "give the intruders: one --path FILE or --adversary NAME each, or --replay CERT",
                    )));
                }
                paths
            }
        };
        let sim = crate::law::sim_multi::simulate_k(s, p.tri(), &paths)?;
        if !sim.speed_ok {
            return Err(Error::Internal(
                "a guard moved faster than v_g: the law's Lipschitz bound is violated".into(),
            ));
        }
        let rep = certified.map(|c| super::simulate_multi::ReplayK::check(&sim, c));
        let text = if self.out.json {
            super::simulate_multi::json(s, &sim, rep.as_ref(), self.out.digits)
        } else {
            super::simulate_multi::text(s, &sim, rep.as_ref())
        };
        super::write_out(out, &text)?;
        Ok(0)
    }
}

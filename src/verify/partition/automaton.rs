//! The hybrid automaton of SPEC §7 as data: modes (one state per guard), each guard's law in a
//! mode, regions (the automaton's locations: connected sets of cells of one mode) and
//! transitions (two regions share boundary, so the intruder can cross between them, either
//! way). Exported as JSON (schema `vigil/1`, command `automaton`) and Graphviz DOT.

use super::Partition;
use crate::exact::rational::format_rational;
use crate::law::strategy::{State, Strategy};
use crate::output::Num;
use crate::verify::reach::Fixpoint;

/// The distinct modes in order of first appearance, and per region its mode's index.
fn modes(p: &Partition) -> (Vec<Vec<State>>, Vec<usize>) {
    let mut list: Vec<Vec<State>> = Vec::new();
    let of = p
        .regions
        .iter()
        .map(|r| match list.iter().position(|m| *m == r.mode) {
            Some(i) => i,
            None => {
                list.push(r.mode.clone());
                list.len() - 1
            }
        })
        .collect();
    (list, of)
}

/// One guard's law in one state, in words and symbols.
fn law(s: &Strategy, i: usize, st: State) -> String {
    let g = &s.guards[i];
    match st {
        State::AtV1 => format!("stays at vertex {}", g.segment[0]),
        State::AtV2 => format!("stays at vertex {}", g.segment[1]),
        State::Moving => match g.active {
            Some(a) => format!(
                "v_rho + (1 - delta/d_M)(v_alpha - v_rho), rho = {}, alpha = {a}, d_M = {}",
                g.rest, g.d_m
            ),
            None => format!("stays at vertex {}", g.rest),
        },
    }
}

fn short(st: State) -> &'static str {
    match st {
        State::AtV1 => "1",
        State::Moving => "m",
        State::AtV2 => "2",
    }
}

#[derive(serde::Serialize)]
struct GuardLaw {
    segment: [usize; 2],
    #[serde(rename = "type")]
    gtype: u8,
    rest: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    active: Option<usize>,
    d_m: Num,
}

#[derive(serde::Serialize)]
struct Mode<'a> {
    id: usize,
    /// One state per guard.
    states: &'a [State],
    /// Each guard's law in this mode, in words and symbols.
    law: Vec<String>,
    /// With k >= 2 intruders: the guards an intruder in this mode pulls off their rest
    /// endpoints (moving or at v_α), and those it holds at their active endpoints (at v_α).
    /// Under the k-intruder law a guard rests only if every intruder lets it, and stands at
    /// v_α if any intruder holds it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pulls: Option<Vec<usize>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    holds: Option<Vec<usize>>,
}

#[derive(serde::Serialize)]
struct Region<'a> {
    id: usize,
    mode: usize,
    triangles: &'a [usize],
    cells: usize,
    /// A rational point strictly inside one of the region's cells.
    sample: [String; 2],
    uncovered: bool,
    /// The fixpoint iteration that removed the region (absent: never removed).
    #[serde(skip_serializing_if = "Option::is_none")]
    removed_at: Option<usize>,
}

#[derive(serde::Serialize)]
struct Fixed {
    iterations: usize,
}

#[derive(serde::Serialize)]
struct Automaton<'a> {
    /// k, for k >= 2 intruders (absent: one intruder).
    #[serde(skip_serializing_if = "Option::is_none")]
    intruders: Option<usize>,
    ratio: String,
    metric: crate::geodesic::Metric,
    type2: crate::law::strategy::Type2,
    guards: Vec<GuardLaw>,
    modes: Vec<Mode<'a>>,
    regions: Vec<Region<'a>>,
    /// Pairs of regions that share boundary (the intruder crosses either way).
    transitions: Vec<[usize; 2]>,
    fixpoint: Fixed,
}

/// The automaton as one line of JSON (schema vigil/1, command "automaton").
pub fn to_json(s: &Strategy, p: &Partition, f: &Fixpoint, digits: usize) -> String {
    to_json_k(s, p, f, digits, 1)
}

/// [`to_json`] for k intruders: with k >= 2, each mode also lists the guards it pulls off
/// rest and holds at their active endpoints (what combining k intruders' modes needs).
pub fn to_json_k(s: &Strategy, p: &Partition, f: &Fixpoint, digits: usize, k: usize) -> String {
    let (modes, mode_of) = modes(p);
    let multi = k >= 2;
    let ranked = |m: &[State], at_least: u8| -> Vec<usize> {
        (0..m.len())
            .filter(|&i| crate::law::multi::rank(&s.guards[i], m[i]) >= at_least)
            .collect()
    };
    let guards = s
        .guards
        .iter()
        .map(|g| GuardLaw {
            segment: g.segment,
            gtype: g.gtype,
            rest: g.rest,
            active: g.active,
            d_m: Num::sqrt_sum(&g.d_m, digits),
        })
        .collect();
    let modes = modes
        .iter()
        .enumerate()
        .map(|(k, m)| Mode {
            id: k,
            states: m,
            law: m.iter().enumerate().map(|(i, &st)| law(s, i, st)).collect(),
            pulls: multi.then(|| ranked(m, 1)),
            holds: multi.then(|| ranked(m, 2)),
        })
        .collect();
    let regions = p
        .regions
        .iter()
        .enumerate()
        .map(|(r, reg)| Region {
            id: r,
            mode: mode_of[r],
            triangles: &reg.triangles,
            cells: reg.cells.len(),
            sample: crate::output::point(&p.cells[reg.cells[0]].sample),
            uncovered: reg.uncovered,
            removed_at: f.removed_at[r],
        })
        .collect();
    let mut transitions = Vec::new();
    for (a, adj) in p.graph.adjacency.iter().enumerate() {
        for &b in adj {
            if a < b {
                transitions.push([a, b]);
            }
        }
    }
    crate::output::document(
        "automaton",
        &Automaton {
            intruders: multi.then_some(k),
            ratio: format_rational(&s.ratio),
            metric: s.metric,
            type2: s.type2,
            guards,
            modes,
            regions,
            transitions,
            fixpoint: Fixed {
                iterations: f.iterations,
            },
        },
    )
}

/// The automaton as Graphviz DOT: one node per region labelled with its mode (per guard: 1 at
/// v_1, m moving, 2 at v_2), uncovered regions red, edges for transitions.
pub fn to_dot(p: &Partition, f: &Fixpoint) -> String {
    let mut out = String::from("graph automaton {\n  node [shape=box, fontname=\"monospace\"];\n");
    for (r, reg) in p.regions.iter().enumerate() {
        let mode: String = reg.mode.iter().map(|&st| short(st)).collect();
        let removed = match f.removed_at[r] {
            Some(k) => format!("\\nremoved at {k}"),
            None => String::new(),
        };
        let style = if reg.uncovered {
            ", style=filled, fillcolor=\"#f4a3a3\""
        } else {
            ""
        };
        out += &format!(
            "  r{r} [label=\"R{r} [{mode}]\\n{} cells{removed}\"{style}];\n",
            reg.cells.len()
        );
    }
    for (a, adj) in p.graph.adjacency.iter().enumerate() {
        for &b in adj {
            if a < b {
                out += &format!("  r{a} -- r{b};\n");
            }
        }
    }
    out += "}\n";
    out
}

//! `vigil classify`: triangle classes and guard types (SPEC §5).

use super::options::{GuardArg, Input, JsonFlag};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::guards::classify::{Classification, TriangleClass};
use crate::output::count;
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub guards: GuardArg,
    #[command(flatten)]
    pub out: JsonFlag,
}

#[derive(Serialize)]
struct Triangle {
    vertices: [u32; 3],
    class: TriangleClass,
}

/// One endpoint's unsafe zone U_j(i), its interior critical curve s_int and P_R.
#[derive(Serialize)]
struct Zone<'a> {
    /// The endpoint v_j(i).
    vertex: usize,
    unsafe_zone: &'a [usize],
    s_int: &'a [[usize; 2]],
    p_r: &'a [usize],
}

#[derive(Serialize)]
struct Guard<'a> {
    segment: [usize; 2],
    #[serde(rename = "type")]
    gtype: u8,
    rest: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    active: Option<usize>,
    /// The endpoints with a non-empty unsafe zone.
    zones: Vec<Zone<'a>>,
}

#[derive(Serialize)]
struct Conversion<'a> {
    guard: usize,
    vertex: usize,
    triangles: &'a [usize],
}

#[derive(Serialize)]
struct ClassifyReport<'a> {
    triangles: Vec<Triangle>,
    guards: Vec<Guard<'a>>,
    /// Non-static guards in the order they were resolved.
    order: &'a [usize],
    conversions: Vec<Conversion<'a>>,
    tie_breaks: &'a [String],
    #[serde(skip)]
    classes: &'a [TriangleClass],
}

impl Report for ClassifyReport<'_> {
    fn text(&self) -> String {
        let n = |k: TriangleClass| self.classes.iter().filter(|&&x| x == k).count();
        let mut s = format!(
            "{}: {} safe, {} unsafe, {} regular\n",
            count(self.classes.len(), "triangle"),
            n(TriangleClass::Safe),
            n(TriangleClass::Unsafe),
            n(TriangleClass::Regular)
        );
        for (i, g) in self.guards.iter().enumerate() {
            s += &format!(
                "  g{i} {}-{}: type {}, rests at {}",
                g.segment[0], g.segment[1], g.gtype, g.rest
            );
            if let Some(a) = g.active {
                s += &format!(", active at {a}");
            }
            for z in &g.zones {
                let segs: Vec<String> = z
                    .s_int
                    .iter()
                    .map(|e| format!("{}-{}", e[0], e[1]))
                    .collect();
                s += &format!(
                    "; unsafe zone at {}: {}, s_int {}, P_R {}",
                    z.vertex,
                    count(z.unsafe_zone.len(), "triangle"),
                    segs.join(" "),
                    count(z.p_r.len(), "triangle")
                );
            }
            s.push('\n');
        }
        if !self.order.is_empty() {
            let order: Vec<String> = self.order.iter().map(|g| format!("g{g}")).collect();
            s += &format!("resolution order: {}\n", order.join(", "));
        }
        for c in &self.conversions {
            s += &format!(
                "conversion: g{} takes {} at vertex {}\n",
                c.guard,
                count(c.triangles.len(), "regular triangle"),
                c.vertex
            );
        }
        for t in self.tie_breaks {
            s += &format!("tie-break: {t}\n");
        }
        s
    }
}

fn report<'a>(tri: &'a crate::geom::Triangulation, c: &'a Classification) -> ClassifyReport<'a> {
    ClassifyReport {
        triangles: tri
            .triangles()
            .iter()
            .zip(&c.classes)
            .map(|(&vertices, &class)| Triangle { vertices, class })
            .collect(),
        guards: c
            .guards
            .iter()
            .map(|g| Guard {
                segment: g.segment,
                gtype: g.gtype,
                rest: g.rest,
                active: g.active,
                zones: (0..2)
                    .filter(|&j| !g.unsafe_zones[j].is_empty())
                    .map(|j| Zone {
                        vertex: g.segment[j],
                        unsafe_zone: &g.unsafe_zones[j],
                        s_int: &g.s_int[j],
                        p_r: &g.p_r[j],
                    })
                    .collect(),
            })
            .collect(),
        order: &c.order,
        conversions: c
            .conversions
            .iter()
            .map(|(i, j, ts)| Conversion {
                guard: *i,
                vertex: c.guards[*i].segment[*j],
                triangles: ts,
            })
            .collect(),
        tie_breaks: &c.tie_breaks,
        classes: &c.classes,
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let p = self.guards.pipeline(&self.input, &ctx.limits)?;
        emit(
            out,
            "classify",
            self.out.json,
            &report(p.tri(), &p.classification),
        )?;
        Ok(0)
    }
}

//! `vigil validate`: everything the scene holds, checked.

use super::options::{Input, JsonFlag};
use super::{emit, Ctx, Report};
use crate::error::Error;
use crate::output::{count, point};
use serde::Serialize;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub out: JsonFlag,
}

/// How the coordinates were given, in the reader's words.
pub(super) fn coordinates(p: &crate::geom::Polygon) -> &'static str {
    use num_traits::One;
    if p.scale().is_one() {
        "integer"
    } else {
        "rational"
    }
}

#[derive(Serialize)]
struct TriangulationInfo {
    /// "given" (the scene's diagonals, checked) or "computed".
    source: &'static str,
    method: &'static str,
    triangles: usize,
}

#[derive(Serialize)]
struct ValidateReport {
    valid: bool,
    n: usize,
    orientation: &'static str,
    /// "integer" or "rational" input coordinates.
    coordinates: &'static str,
    triangulation: TriangulationInfo,
    /// The scene's guard segments, each checked to be a triangulation edge.
    #[serde(skip_serializing_if = "Option::is_none")]
    guards: Option<Vec<[usize; 2]>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ratio: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    intruder: Option<[String; 2]>,
}

impl Report for ValidateReport {
    fn text(&self) -> String {
        let mut s = format!(
            "valid scene: {} (input {}), {} coordinates\n",
            count(self.n, "vertex"),
            if self.orientation == "ccw" {
                "counter-clockwise"
            } else {
                "clockwise"
            },
            self.coordinates
        );
        s += &format!(
            "triangulation: {}, {}\n",
            match self.triangulation.source {
                "given" => "given by the scene and checked".to_string(),
                _ => format!("computed by {}", self.triangulation.method),
            },
            count(self.triangulation.triangles, "triangle")
        );
        s += &match &self.guards {
            Some(g) => format!(
                "guards: {}, each a triangulation edge\n",
                count(g.len(), "guard")
            ),
            None => "guards: none given\n".into(),
        };
        if let Some(r) = &self.ratio {
            s += &format!("ratio: {r}\n");
        }
        if let Some([x, y]) = &self.intruder {
            s += &format!("intruder start: ({x}, {y}), inside the polygon\n");
        }
        s
    }
}

impl Args {
    pub(super) fn run(&self, ctx: &Ctx, out: &mut dyn std::io::Write) -> Result<i32, Error> {
        let l = self.input.load(&ctx.limits)?;
        let p = &l.scene.polygon;
        let r = ValidateReport {
            valid: true,
            n: p.n(),
            orientation: p.input_orientation().as_str(),
            coordinates: coordinates(p),
            triangulation: TriangulationInfo {
                source: if l.scene.diagonals.is_some() {
                    "given"
                } else {
                    "computed"
                },
                method: l.tri.method().as_str(),
                triangles: l.tri.triangles().len(),
            },
            guards: l.scene.guards.clone(),
            ratio: l
                .scene
                .ratio
                .as_ref()
                .map(crate::exact::rational::format_rational),
            intruder: l.scene.intruder.as_ref().map(point),
        };
        emit(out, "validate", self.out.json, &r)?;
        Ok(0)
    }
}

//! Pictures (SPEC §11): an SVG of the polygon, its triangulation coloured by class (safe pale
//! blue, unsafe orange, regular white, as in the paper), guard segments red and labelled g_i
//! with their type, s_int blue, and optionally vertex indices; with a ratio, s_ext black and
//! the critical regions shaded grey. Coordinates are converted to
//! f64 here and only here: drawing is the one place floating point is allowed to decide
//! nothing.

use crate::exact::rational::to_f64_approx;
use crate::geom::{Polygon, Triangulation};
use crate::guards::classify::{Classification, TriangleClass};
use svg::node::element::{Group, Line, Polygon as SvgPolygon, Text, Title};
use svg::Document;

/// What to draw besides the triangulation.
#[derive(Clone, Debug, Default)]
pub struct RenderOptions {
    /// Label every vertex with its input index.
    pub vertex_labels: bool,
}

const SAFE: &str = "#cfe6fb";
const UNSAFE: &str = "#ffae5c";
const REGULAR: &str = "#ffffff";

/// Render the classified scene as an SVG document (a string).
pub fn render(
    poly: &Polygon,
    tri: &Triangulation,
    c: &Classification,
    opts: &RenderOptions,
) -> String {
    render_inner(poly, tri, c, opts, None, None)
}

/// [`render`] plus the law at a ratio: each guard's critical region `{0 < δ < d_M}` shaded
/// grey and s_ext (the level set δ = d_M) in black, arcs drawn as fine polylines.
pub fn render_law(
    poly: &Polygon,
    tri: &Triangulation,
    c: &Classification,
    opts: &RenderOptions,
    law: &crate::law::strategy::Strategy,
) -> String {
    render_inner(poly, tri, c, opts, Some(law), None)
}

/// [`render_law`] plus the verdict: every region's cells filled in one colour per region
/// (uncovered cells red), and for ESCAPES the counterexample path (magenta) and p*.
pub fn render_verdict<'a>(
    poly: &Polygon,
    tri: &Triangulation,
    c: &Classification,
    opts: &RenderOptions,
    law: &crate::law::strategy::Strategy,
    verdict: impl Into<VerdictPicture<'a>>,
) -> String {
    render_inner(poly, tri, c, opts, Some(law), Some(verdict.into()))
}

/// What a verdict adds to the picture: the cells (coloured by region, uncovered ones red),
/// the counterexample's paths (one per intruder) and p*.
pub struct VerdictPicture<'a> {
    pub partition: &'a crate::verify::partition::Partition,
    pub paths: Vec<&'a [crate::geom::curve::QPoint]>,
    pub point: Option<&'a crate::geom::curve::QPoint>,
}

impl<'a> From<&'a crate::verify::verdict::Verdict> for VerdictPicture<'a> {
    fn from(v: &'a crate::verify::verdict::Verdict) -> Self {
        VerdictPicture {
            partition: &v.partition,
            paths: v.counterexample.iter().map(|c| c.path.as_slice()).collect(),
            point: v.counterexample.as_ref().map(|c| &c.point),
        }
    }
}

impl<'a> From<&'a crate::verify::multi::MultiVerdict> for VerdictPicture<'a> {
    fn from(v: &'a crate::verify::multi::MultiVerdict) -> Self {
        VerdictPicture {
            partition: &v.partition,
            paths: v
                .counterexample
                .iter()
                .flat_map(|c| c.paths.iter().map(Vec::as_slice))
                .collect(),
            point: v.counterexample.as_ref().map(|c| &c.point),
        }
    }
}

/// The colour of intruder q's path (intruder 0 the counterexample's magenta).
pub fn intruder_colour(q: usize) -> &'static str {
    const C: [&str; 6] = [
        "#c000c0", "#0070c0", "#e07000", "#008060", "#7030a0", "#a05000",
    ];
    C[q % C.len()]
}

/// The picture's frame: world coordinates (doubles, drawing only) onto a 1000-unit-wide
/// canvas with a margin, y up. Shared by the SVG and the HTML report's animation.
#[derive(Clone, Debug)]
pub struct Canvas {
    lo: [f64; 2],
    hi: [f64; 2],
    scale: f64,
    margin: f64,
    pub width: f64,
    pub height: f64,
}

impl Canvas {
    pub fn of(poly: &Polygon) -> Canvas {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for i in 0..poly.n() {
            let p = poly.point(i);
            let p = [to_f64_approx(&p[0]), to_f64_approx(&p[1])];
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
        let scale = 1000.0 / span;
        let margin = 40.0;
        Canvas {
            lo,
            hi,
            scale,
            margin,
            width: (hi[0] - lo[0]) * scale + 2.0 * margin,
            height: (hi[1] - lo[1]) * scale + 2.0 * margin,
        }
    }

    pub fn map(&self, p: [f64; 2]) -> [f64; 2] {
        [
            self.margin + (p[0] - self.lo[0]) * self.scale,
            self.margin + (self.hi[1] - p[1]) * self.scale,
        ]
    }
}

/// A colour per region: hues spread by the golden angle.
fn region_colour(r: usize) -> String {
    let h = (r as f64 * 137.508) % 360.0;
    format!("hsl({h:.0}, 55%, 62%)")
}

fn render_inner(
    poly: &Polygon,
    tri: &Triangulation,
    c: &Classification,
    opts: &RenderOptions,
    law: Option<&crate::law::strategy::Strategy>,
    verdict: Option<VerdictPicture<'_>>,
) -> String {
    let n = poly.n();
    let pts: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let p = poly.point(i);
            [to_f64_approx(&p[0]), to_f64_approx(&p[1])]
        })
        .collect();
    let canvas = Canvas::of(poly);
    let map = |p: [f64; 2]| canvas.map(p);
    let (width, height) = (canvas.width, canvas.height);
    let stroke = 1000.0 / 500.0;
    let xy = |v: usize| map(pts[v]);
    let points = |vs: &[usize]| {
        vs.iter()
            .map(|&v| {
                let q = xy(v);
                format!("{:.3},{:.3}", q[0], q[1])
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut triangles = Group::new().set("id", "triangles");
    for (t, tr) in tri.triangles().iter().enumerate() {
        let (fill, name) = match c.classes[t] {
            TriangleClass::Safe => (SAFE, "safe"),
            TriangleClass::Unsafe => (UNSAFE, "unsafe"),
            TriangleClass::Regular => (REGULAR, "regular"),
        };
        let vs = [tr[0] as usize, tr[1] as usize, tr[2] as usize];
        triangles = triangles.add(
            SvgPolygon::new()
                .set("points", points(&vs))
                .set("fill", fill)
                .set("stroke", "#9aa4ad")
                .set("stroke-width", stroke * 0.5)
                .add(Title::new(format!(
                    "t{t} ({}, {}, {}): {name}",
                    tr[0], tr[1], tr[2]
                ))),
        );
    }
    let outline = SvgPolygon::new()
        .set("points", points(&(0..n).collect::<Vec<_>>()))
        .set("fill", "none")
        .set("stroke", "#222222")
        .set("stroke-width", stroke * 1.5);
    let line = |a: usize, b: usize, colour: &str, w: f64| {
        let (p, q) = (xy(a), xy(b));
        Line::new()
            .set("x1", p[0])
            .set("y1", p[1])
            .set("x2", q[0])
            .set("y2", q[1])
            .set("stroke", colour)
            .set("stroke-width", w)
            .set("stroke-linecap", "round")
    };
    let mut curves = Group::new().set("id", "s_int");
    let mut guards = Group::new().set("id", "guards");
    for (i, g) in c.guards.iter().enumerate() {
        for segs in &g.s_int {
            for s in segs {
                curves = curves.add(line(s[0], s[1], "#1f5fd6", stroke * 2.5));
            }
        }
        let [a, b] = g.segment;
        guards = guards.add(line(a, b, "#d62020", stroke * 3.0).add(Title::new(format!(
            "g{i}: {a}-{b}, type {}, rest {}, active {}",
            g.gtype,
            g.rest,
            g.active.map_or("none".into(), |x| x.to_string())
        ))));
        let (p, q) = (xy(a), xy(b));
        guards = guards.add(
            Text::new(format!("g{i} (type {})", g.gtype))
                .set("x", (p[0] + q[0]) / 2.0 + 6.0)
                .set("y", (p[1] + q[1]) / 2.0 - 6.0)
                .set("font-size", 16)
                .set("font-family", "sans-serif")
                .set("fill", "#a00000"),
        );
    }
    // Points in doubles as an SVG points list (drawing only).
    let path = |ps: &[[f64; 2]]| {
        ps.iter()
            .map(|&p| {
                let q = map(p);
                format!("{:.3},{:.3}", q[0], q[1])
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut critical = Group::new().set("id", "critical_regions");
    let mut s_ext = Group::new().set("id", "s_ext");
    let mut atoms = Group::new().set("id", "type2_atoms");
    if let Some(s) = law {
        use crate::geodesic::level::{arc_polyline_f64, LevelPiece};
        use crate::law::strategy::SExtPiece;
        let rp = |p: &crate::geom::curve::RootPoint| [p.x().to_f64_approx(), p.y().to_f64_approx()];
        for g in &s.guards {
            let Some(f) = g.field() else { continue };
            for t in 0..tri.triangles().len() {
                for region in f.sublevel_polygons_f64(t, &g.d_m) {
                    critical = critical.add(
                        SvgPolygon::new()
                            .set("points", path(&region))
                            .set("fill", "#6b6b6b")
                            .set("fill-opacity", 0.22)
                            .set("stroke", "none"),
                    );
                }
            }
            // Type-2 atoms (B_t proper parts): outlined through their corners, chords for
            // curved sides (drawing only).
            for a in &g.atoms {
                let corners: Vec<[f64; 2]> = a.atom.vertices().iter().map(rp).collect();
                if corners.len() >= 3 {
                    atoms = atoms.add(
                        SvgPolygon::new()
                            .set("points", path(&corners))
                            .set("fill", "#2b7bd6")
                            .set("fill-opacity", 0.35)
                            .set("stroke", "#2b7bd6")
                            .set("stroke-width", stroke),
                    );
                }
            }
            for (_, piece) in g.s_ext(tri).pieces {
                let pts = match &piece {
                    SExtPiece::Exact(LevelPiece::Segment(a, b, _)) => vec![rp(a), rp(b)],
                    SExtPiece::Exact(LevelPiece::Arc(a)) => arc_polyline_f64(a, 32),
                    SExtPiece::Real(p) => crate::geodesic::atom_level::polyline_f64(p, 32),
                };
                s_ext = s_ext.add(
                    svg::node::element::Polyline::new()
                        .set("points", path(&pts))
                        .set("fill", "none")
                        .set("stroke", "#000000")
                        .set("stroke-width", stroke * 1.5),
                );
            }
        }
    }
    let mut regions = Group::new().set("id", "regions");
    let mut counterexample = Group::new().set("id", "counterexample");
    if let Some(v) = verdict {
        for (i, cell) in v.partition.cells.iter().enumerate() {
            let r = v.partition.region_of[i];
            let (fill, opacity) = if cell.covered {
                (region_colour(r), 0.45)
            } else {
                ("#e00000".to_string(), 0.7)
            };
            regions = regions.add(
                SvgPolygon::new()
                    .set("points", path(&cell.outline))
                    .set("fill", fill)
                    .set("fill-opacity", opacity)
                    .set("stroke", "none")
                    .add(Title::new(format!(
                        "region {r}{}",
                        if cell.covered { "" } else { ", uncovered" }
                    ))),
            );
        }
        let f = |p: &crate::geom::curve::QPoint| [to_f64_approx(&p[0]), to_f64_approx(&p[1])];
        for (k, trail) in v.paths.iter().enumerate() {
            let trail: Vec<[f64; 2]> = trail.iter().map(f).collect();
            counterexample = counterexample.add(
                svg::node::element::Polyline::new()
                    .set("points", path(&trail))
                    .set("fill", "none")
                    .set("stroke", intruder_colour(k))
                    .set("stroke-width", stroke * 2.5)
                    .set("stroke-dasharray", "8 4"),
            );
        }
        if let Some(point) = v.point {
            let q = map(f(point));
            counterexample = counterexample.add(
                svg::node::element::Circle::new()
                    .set("cx", q[0])
                    .set("cy", q[1])
                    .set("r", stroke * 4.0)
                    .set("fill", "#c000c0")
                    .add(Title::new("p*: uncovered")),
            );
        }
    }
    let mut doc = Document::new()
        .set("viewBox", (0.0, 0.0, width, height))
        .set("width", width.round())
        .set("height", height.round())
        .add(triangles)
        .add(regions)
        .add(critical)
        .add(atoms)
        .add(outline)
        .add(s_ext)
        .add(curves)
        .add(guards)
        .add(counterexample);
    if opts.vertex_labels {
        let mut labels = Group::new().set("id", "vertices");
        for (v, p) in pts.iter().enumerate() {
            let q = map(*p);
            labels = labels.add(
                Text::new(v.to_string())
                    .set("x", q[0] + 3.0)
                    .set("y", q[1] - 3.0)
                    .set("font-size", 12)
                    .set("font-family", "sans-serif")
                    .set("fill", "#333333"),
            );
        }
        doc = doc.add(labels);
    }
    doc.to_string()
}

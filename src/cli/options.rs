//! Option groups shared by the commands, and the command line's own copies of the library's
//! choice enums (the library is free of clap).

use crate::error::{Error, ParseError};
use crate::exact::Rational;
use crate::limits::Limits;
use crate::pipeline::{Loaded, Pipeline, Source};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// The defaults of [`Limits`], printed in `--help`.
fn default_limits() -> Limits {
    Limits::default()
}

/// Limits that protect the machine (exit status 3 beyond them), for every command.
#[derive(Args, Debug, Clone)]
pub struct LimitArgs {
    /// Most vertices accepted in a polygon.
    #[arg(long, global = true, value_name = "N", help_heading = "Limits (every command)",
          default_value_t = default_limits().max_vertices)]
    pub max_vertices: usize,
    /// Most digits in one input number.
    #[arg(long, global = true, value_name = "N", help_heading = "Limits (every command)",
          default_value_t = default_limits().max_digits)]
    pub max_digits: usize,
    /// Most bits of the common denominator of all coordinates.
    #[arg(long, global = true, value_name = "BITS", help_heading = "Limits (every command)",
          default_value_t = default_limits().max_denominator_bits)]
    pub max_denominator_bits: u64,
    /// Largest input file, in bytes.
    #[arg(long, global = true, value_name = "BYTES", help_heading = "Limits (every command)",
          default_value_t = default_limits().max_bytes)]
    pub max_bytes: u64,
}

impl LimitArgs {
    pub fn limits(&self) -> Limits {
        Limits {
            max_vertices: self.max_vertices,
            max_digits: self.max_digits,
            max_denominator_bits: self.max_denominator_bits,
            max_bytes: self.max_bytes,
        }
    }
}

/// An input format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// vigil-scene/1 JSON (docs/scene-format.md).
    Scene,
    /// A GeoJSON Polygon, Feature, or FeatureCollection of one Feature.
    Geojson,
    /// A WKT POLYGON.
    Wkt,
    /// An AGPLIB .pol file.
    Pol,
}

impl From<FormatArg> for crate::io::Format {
    fn from(f: FormatArg) -> Self {
        match f {
            FormatArg::Scene => crate::io::Format::Scene,
            FormatArg::Geojson => crate::io::Format::Geojson,
            FormatArg::Wkt => crate::io::Format::Wkt,
            FormatArg::Pol => crate::io::Format::Pol,
        }
    }
}

/// How to triangulate a polygon the scene gives no triangulation for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, ValueEnum)]
pub enum TriangulatorArg {
    /// spade's constrained Delaunay triangulation when the coordinates are exact doubles
    /// and there are at most 20,000 vertices, else vigil's own (cdt).
    #[default]
    Auto,
    /// spade's constrained Delaunay triangulation (exact-double coordinates only).
    Spade,
    /// vigil's constrained Delaunay triangulation: monotone pieces, then Lawson flips with
    /// the exact incircle test (any coordinates).
    Cdt,
    /// The exact monotone-partition triangulation, not Delaunay (any coordinates).
    Monotone,
}

impl From<TriangulatorArg> for crate::geom::triangulate::Triangulator {
    fn from(t: TriangulatorArg) -> Self {
        use crate::geom::triangulate::Triangulator as T;
        match t {
            TriangulatorArg::Auto => T::Auto,
            TriangulatorArg::Spade => T::Spade,
            TriangulatorArg::Cdt => T::Cdt,
            TriangulatorArg::Monotone => T::Monotone,
        }
    }
}

/// The scene to read and how to triangulate it.
#[derive(Args, Debug, Clone)]
pub struct Input {
    /// Scene file: vigil-scene/1 JSON (.json), GeoJSON (.geojson), WKT (.wkt) or AGPLIB
    /// (.pol). Without it, the built-in example floor plan.
    pub file: Option<PathBuf>,
    /// Read the file in this format, whatever its extension.
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Triangulator used when the scene gives no triangulation.
    #[arg(long, value_enum, default_value_t = TriangulatorArg::Auto)]
    pub triangulator: TriangulatorArg,
}

impl Input {
    pub fn source(&self) -> Source<'_> {
        match &self.file {
            Some(path) => Source::File {
                path,
                format: self.format.map(Into::into),
            },
            None => match self.format {
                None | Some(FormatArg::Scene) => Source::Builtin,
                // The built-in example is vigil-scene/1: another format cannot read it.
                Some(f) => Source::Bytes {
                    bytes: crate::pipeline::EXAMPLE_SCENE.as_bytes(),
                    format: f.into(),
                },
            },
        }
    }

    /// Read and validate the whole scene.
    pub fn load(&self, limits: &Limits) -> Result<Loaded, Error> {
        Loaded::load(&self.source(), self.triangulator.into(), limits)
    }

    /// The scene in the report's words: its file, or the built-in example.
    pub fn name(&self) -> String {
        self.source().name()
    }
}

/// Which guards to use.
#[derive(Args, Debug, Clone)]
pub struct GuardArg {
    /// Use these guards, e.g. "0-5,3-7" (input vertex indices; the order fixes v_1, v_2).
    /// Else the scene's guards, else an exact minimum complete deployment (at most
    /// floor(n/4) guards).
    #[arg(long, value_name = "LIST")]
    pub guards: Option<String>,
}

impl GuardArg {
    /// Load, deploy and classify.
    pub fn pipeline(&self, input: &Input, limits: &Limits) -> Result<Pipeline, Error> {
        // The list's syntax is checked before the (possibly costly) triangulation.
        let list = self
            .guards
            .as_deref()
            .map(crate::guards::deploy::parse_guard_list)
            .transpose()?;
        input.load(limits)?.deploy(list.as_deref())
    }
}

/// The distance the law measures (SPEC §6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, ValueEnum)]
pub enum MetricArg {
    /// Shortest paths inside the polygon.
    #[default]
    Geodesic,
    /// Straight-line distance, walls ignored.
    Euclidean,
}

/// How a type-2 guard's demand takes a regular triangle t (SPEC §5.4(b)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, ValueEnum)]
pub enum Type2Arg {
    /// The exact set B_t of points of t that the guard must serve.
    #[default]
    Exact,
    /// The whole triangle t whenever B_t is non-empty (coarser, cheaper).
    Triangle,
}

/// The law's options, for every command that evaluates the law.
#[derive(Args, Debug, Clone, Copy)]
pub struct LawOpts {
    /// The distance the law measures.
    #[arg(long, value_enum, default_value_t = MetricArg::Geodesic)]
    pub metric: MetricArg,
    /// How a type-2 guard's demand takes a regular triangle.
    #[arg(long, value_enum, default_value_t = Type2Arg::Exact)]
    pub type2: Type2Arg,
}

impl LawOpts {
    pub fn metric(&self) -> crate::geodesic::Metric {
        match self.metric {
            MetricArg::Geodesic => crate::geodesic::Metric::Geodesic,
            MetricArg::Euclidean => crate::geodesic::Metric::Euclidean,
        }
    }

    pub fn type2(&self) -> crate::law::strategy::Type2 {
        match self.type2 {
            Type2Arg::Exact => crate::law::strategy::Type2::Exact,
            Type2Arg::Triangle => crate::law::strategy::Type2::Triangle,
        }
    }
}

/// The speed ratio.
#[derive(Args, Debug, Clone)]
pub struct RatioArg {
    /// The speed ratio r = v_e/v_g, exact (e.g. 1/2, 0.25); else the scene's "ratio".
    #[arg(long, value_name = "R", allow_hyphen_values = true)]
    pub ratio: Option<String>,
}

impl RatioArg {
    /// The one rule for the ratio: the flag, else the scene's, else an error naming both.
    pub fn of(&self, p: &crate::scene::Scene, limits: &Limits) -> Result<Rational, Error> {
        match &self.ratio {
            Some(text) => rational_arg("--ratio", text, limits),
            None => p.ratio.clone().ok_or_else(|| {
                Error::Parse(ParseError::new(
                    "no speed ratio: give --ratio R, or \"ratio\" in the scene",
                ))
            }),
        }
    }
}

/// How many intruders (issue 21).
#[derive(Args, Debug, Clone, Copy)]
pub struct IntrudersArg {
    /// The number of intruders K (each guard reacts to the most demanding one); else as many
    /// as the scene's "intruders" lists, else 1.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub intruders: Option<u32>,
}

impl IntrudersArg {
    /// The one rule for K: the flag, else the number of the scene's `intruders` starts, else 1.
    pub fn of(&self, scene: &crate::scene::Scene) -> usize {
        match (self.intruders, &scene.intruders) {
            (Some(k), _) => k as usize,
            (None, Some(v)) => v.len().max(1),
            (None, None) => 1,
        }
    }
}

/// Digits of decimal companions, one default for every command.
pub const DEFAULT_DIGITS: usize = 20;

/// JSON output and the precision of its decimal companions.
#[derive(Args, Debug, Clone, Copy)]
pub struct OutputOpts {
    /// Print the report as one line of JSON (schema vigil/1, docs/output.md); errors too.
    #[arg(long)]
    pub json: bool,
    /// Digits after the decimal point of the decimals printed beside exact values in JSON
    /// (text output shows 6).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_DIGITS)]
    pub digits: usize,
}

/// JSON output for the commands that print no decimals.
#[derive(Args, Debug, Clone, Copy)]
pub struct JsonFlag {
    /// Print the report as one line of JSON (schema vigil/1, docs/output.md); errors too.
    #[arg(long)]
    pub json: bool,
}

/// An exact rational argument; `flag` names it in errors.
pub fn rational_arg(flag: &str, text: &str, limits: &Limits) -> Result<Rational, Error> {
    crate::io::number::parse_num(text, limits)
        .map(|n| n.to_rational())
        .map_err(|e| match e {
            crate::io::number::NumberError::Limit(l) => Error::Limit(l),
            crate::io::number::NumberError::Bad(m) => {
                Error::Parse(ParseError::new(format!("{flag} {text}: {m}")))
            }
        })
}

/// An exact point argument X,Y.
pub fn point_arg(flag: &str, text: &str, limits: &Limits) -> Result<[Rational; 2], Error> {
    let Some((x, y)) = text.split_once(',') else {
        return Err(Error::Parse(ParseError::new(format!(
            "{flag} {text}: expected X,Y (two exact numbers separated by a comma)"
        ))));
    };
    Ok([
        rational_arg(flag, x, limits)?,
        rational_arg(flag, y, limits)?,
    ])
}

/// Write `text` to `path`, or to `out` when `path` is absent or "-".
pub fn write_to(
    path: Option<&PathBuf>,
    text: &str,
    out: &mut dyn std::io::Write,
) -> Result<(), Error> {
    match path {
        Some(p) if p.as_os_str() != "-" => {
            std::fs::write(p, text).map_err(|e| Error::Io(format!("{}: {e}", p.display())))
        }
        _ => super::write_out(out, text),
    }
}

/// A spinner on standard error (hidden when it is not a terminal) that shows the elapsed
/// time beside its message.
pub fn spinner(what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new_spinner();
    let template = format!("{{spinner}} {what} {{elapsed}} {{msg}}");
    bar.set_style(
        // Invariant: the template is built from a constant pattern that parses (a bad one
        // would only lose the elapsed time on the stderr spinner, never an answer).
        indicatif::ProgressStyle::with_template(&template)
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    bar
}

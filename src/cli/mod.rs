//! The `vigil` command line (clap). Each command prints a readable report, or JSON with
//! `--json`; errors go to stderr (and, with `--json`, as an object on stdout) with the exit
//! status of SPEC section 11.

use crate::error::Error;
use crate::geom::triangulate::Triangulator;
use crate::geom::Triangulation;
use crate::io::{self, Format, RawScene};
use crate::limits::Limits;
use crate::scene::Scene;
use clap::{Args, Parser, Subcommand};
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;

mod certify;
mod rmax;
mod simulate;

/// The built-in example floor plan, used when no scene file is given.
pub const EXAMPLE_SCENE: &str = include_str!("../../examples/builtin.json");

#[derive(Parser, Debug)]
#[command(
    name = "vigil",
    version,
    about = "Exact, certified verification of diagonal guards tracking an intruder in a simple polygon",
    long_about = None
)]
pub struct Cli {
    #[command(flatten)]
    pub limits: LimitArgs,
    /// After the command, print on stderr how each exact sign was settled (per rung: double
    /// filter, refinement, symbolic zero, separation bound), as one JSON line.
    #[arg(long, global = true)]
    pub stats: bool,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Args, Debug, Clone)]
pub struct LimitArgs {
    /// Most vertices accepted in a polygon.
    #[arg(long, global = true, default_value_t = Limits::default().max_vertices)]
    pub max_vertices: usize,
    /// Most digits in one number.
    #[arg(long, global = true, default_value_t = Limits::default().max_digits)]
    pub max_digits: usize,
    /// Most bits of the common denominator of all coordinates.
    #[arg(long, global = true, default_value_t = Limits::default().max_denominator_bits)]
    pub max_denominator_bits: u64,
    /// Largest input file, in bytes.
    #[arg(long, global = true, default_value_t = Limits::default().max_bytes)]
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

#[derive(Args, Debug, Clone)]
pub struct Input {
    /// Scene file (.json vigil-scene/1 or GeoJSON, .geojson, .wkt, .pol). Without it, the
    /// built-in example floor plan.
    pub file: Option<PathBuf>,
    /// Read the file in this format, whatever its extension.
    #[arg(long, value_enum)]
    pub format: Option<Format>,
}

/// The deployment and output options shared by the commands that evaluate the law (`report`
/// has its own: fewer digits by default).
#[derive(Args, Debug, Clone)]
pub struct GuardOpts {
    /// Use these guards, e.g. "0-5,3-7" (else the scene's, else the minimum deployment).
    #[arg(long)]
    pub guards: Option<String>,
    /// Digits after the decimal point of the decimal companions.
    #[arg(long, default_value_t = 20)]
    pub digits: usize,
    #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
    pub triangulator: Triangulator,
}

/// The law's options, shared by every command that evaluates it (SPEC §11).
#[derive(Args, Debug, Clone, Copy)]
pub struct LawOpts {
    #[arg(long, value_enum, default_value_t = crate::geodesic::Metric::Geodesic)]
    pub metric: crate::geodesic::Metric,
    #[arg(long, value_enum, default_value_t = crate::strategy::Type2::Exact)]
    pub type2: crate::strategy::Type2,
}

/// How to deploy guards.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DeployMethod {
    /// The exact minimum complete deployment (dynamic programme over the dual tree).
    Minimum,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Check everything the scene holds: the polygon, a given triangulation, the guards, the
    /// ratio and the intruder start.
    Validate {
        #[command(flatten)]
        input: Input,
        /// Triangulator used when the scene gives no triangulation.
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
        #[arg(long)]
        json: bool,
    },
    /// Triangulate the polygon (or validate and print the scene's own triangulation).
    Triangulate {
        #[command(flatten)]
        input: Input,
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
        #[arg(long)]
        json: bool,
    },
    /// Deploy guards: the scene's own (checked), `--guards`, or an exact minimum complete
    /// deployment (at most floor(n/4) guards, O'Rourke).
    Deploy {
        #[command(flatten)]
        input: Input,
        /// How to deploy when the scene gives no guards.
        #[arg(long, value_enum, default_value_t = DeployMethod::Minimum)]
        method: DeployMethod,
        /// Use these guards instead, e.g. "0-5,3-7" (input vertex indices; order fixes v_1, v_2).
        #[arg(long)]
        guards: Option<String>,
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
        #[arg(long)]
        json: bool,
    },
    /// Classify triangles (safe / unsafe / regular) and guards (types 0-3), with unsafe zones,
    /// interior critical curves s_int, sub-polygons P_R, and each guard's rest and active
    /// endpoints.
    Classify {
        #[command(flatten)]
        input: Input,
        /// Use these guards, e.g. "0-5,3-7" (else the scene's, else the minimum deployment).
        #[arg(long)]
        guards: Option<String>,
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
        #[arg(long)]
        json: bool,
    },
    /// Draw the classified scene as SVG: triangles coloured safe (pale blue), unsafe (orange),
    /// regular (white); guards red with their type; s_int blue.
    Render {
        #[command(flatten)]
        input: Input,
        /// Output SVG file; standard output when absent or "-".
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Use these guards, e.g. "0-5,3-7".
        #[arg(long)]
        guards: Option<String>,
        /// Label the vertices with their input indices.
        #[arg(long)]
        vertex_labels: bool,
        /// Also draw the law and the verdict at this speed ratio: s_ext (black), shaded
        /// critical regions, the regions of the automaton (one colour each, uncovered cells
        /// red), and for ESCAPES the counterexample path and p*.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        #[command(flatten)]
        law: LawOpts,
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
    },
    /// Every guard's demand sets and critical curves at a ratio: active and rest endpoints,
    /// D (triangles), s_int (segments), s_ext (the level set δ = d_M: exact segments and arcs),
    /// and the two-sided check.
    Curves {
        #[command(flatten)]
        input: Input,
        /// The speed ratio r = v_e/v_g, exact (e.g. 1/2); else the scene's.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        #[command(flatten)]
        law: LawOpts,
        #[command(flatten)]
        opts: GuardOpts,
        #[arg(long)]
        json: bool,
    },
    /// The guards' reactive law at one intruder position: every guard's state and exact
    /// position, the covered triangles, and whether the point is uncovered.
    Law {
        #[command(flatten)]
        input: Input,
        /// The speed ratio r = v_e/v_g, exact (e.g. 1/2); else the scene's.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        /// The intruder position X,Y, exact rationals (e.g. 7/3,-1).
        #[arg(long, allow_hyphen_values = true)]
        at: String,
        #[command(flatten)]
        law: LawOpts,
        #[command(flatten)]
        opts: GuardOpts,
        #[arg(long)]
        json: bool,
    },
    /// The exact verdict at a speed ratio: do the guards keep the intruder triangle-covered
    /// forever (exit 0, tracked), or here is a path to an uncovered point (exit 1, escapes)?
    /// Cells, regions of one mode, Algorithm 1's fixpoint over region adjacency, and a
    /// counterexample re-checked against the law.
    Certify {
        #[command(flatten)]
        input: Input,
        /// The speed ratio r = v_e/v_g, exact (e.g. 1/2); else the scene's, else 1/2.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        #[command(flatten)]
        law: LawOpts,
        #[command(flatten)]
        opts: GuardOpts,
        /// Write the hybrid automaton (modes, laws, regions, transitions) as JSON here.
        #[arg(long)]
        automaton: Option<PathBuf>,
        /// Write the region graph as Graphviz DOT here.
        #[arg(long)]
        dot: Option<PathBuf>,
        #[arg(long)]
        json: bool,
    },
    /// The maximum speed ratio r_max: a certified bracket [lo, hi] (tracked at lo, a
    /// re-checked counterexample at hi) of relative width W, or "zero" / "infinite" decided
    /// exactly; with the paper's closed forms r' and r_{a,b} compared against it.
    Rmax {
        #[command(flatten)]
        input: Input,
        /// Relative width of the bracket (absolute near 0), exact (e.g. 1e-12 or 1/1000).
        #[arg(long, default_value = "1e-12")]
        width: String,
        #[command(flatten)]
        law: LawOpts,
        #[command(flatten)]
        opts: GuardOpts,
        /// Most exact verdicts to spend; the bracket reached so far is reported beyond it.
        #[arg(long, default_value_t = 200)]
        max_decisions: usize,
        #[arg(long)]
        json: bool,
    },
    /// Simulate the law along an intruder path at speed v_e = r (v_g = 1): the mode sequence,
    /// the exact times coverage is lost and regained (crossings of the path with the deciding
    /// curves), and each guard's speed checked against v_g.
    Simulate {
        #[command(flatten)]
        input: Input,
        /// The speed ratio r = v_e/v_g, exact; else the scene's, else 1/2.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        /// The intruder's polyline: a JSON file `{"path": [[x, y], ...]}` (or a bare list).
        #[arg(long, conflicts_with_all = ["adversary", "replay"])]
        path: Option<PathBuf>,
        /// A generated intruder: shortest:X,Y | random:SEED (or random:SEED:STEPS, default 8
        /// steps) | oscillate:GUARD (or oscillate:GUARD:K, default 3 round trips); at most
        /// 1000 steps or round trips; starting at the scene's intruder (else the centroid of
        /// the first triangle).
        #[arg(long, conflicts_with = "replay", allow_hyphen_values = true)]
        adversary: Option<String>,
        /// Replay the counterexample of `vigil certify --json` (saved to this file): the
        /// intruder must be first uncovered exactly at the certified `time_lost` and reach p*
        /// uncovered exactly at `time_at_point`. The counterexample's `path`, `time_lost` and
        /// `time_at_point` (each `{"exact", ...}`) are required.
        #[arg(long)]
        replay: Option<PathBuf>,
        /// Also check line of sight (the segment guard-intruder inside P) at every stretch.
        #[arg(long)]
        line_of_sight: bool,
        #[command(flatten)]
        law: LawOpts,
        #[command(flatten)]
        opts: GuardOpts,
        #[arg(long)]
        json: bool,
    },
    /// A self-contained HTML report: the picture with regions, the verdict, r_max, the exact
    /// coverage events, and an animation (the counterexample, else an adversary) with a time
    /// slider.
    Report {
        #[command(flatten)]
        input: Input,
        /// The speed ratio r = v_e/v_g, exact; else the scene's, else 1/2.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        /// Output file.
        #[arg(short, long, default_value = "report.html")]
        output: PathBuf,
        /// The animated intruder when the verdict is tracked (see `simulate --adversary`).
        #[arg(long, default_value = "random:1:6", allow_hyphen_values = true)]
        adversary: String,
        /// Relative width of the r_max bracket.
        #[arg(long, default_value = "1e-6")]
        rmax_width: String,
        /// Skip r_max.
        #[arg(long)]
        no_rmax: bool,
        /// Animation frames (each an exact evaluation of the law), at most 240.
        #[arg(long, default_value_t = 120)]
        frames: usize,
        #[command(flatten)]
        law: LawOpts,
        /// Use these guards, e.g. "0-5,3-7" (else the scene's, else the minimum deployment).
        #[arg(long)]
        guards: Option<String>,
        /// Digits after the decimal point of the decimal companions.
        #[arg(long, default_value_t = 12)]
        digits: usize,
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
        /// Print a JSON summary of the written report (file, verdict, ratio, events, r_max
        /// computed) instead of the one-line text.
        #[arg(long)]
        json: bool,
    },
    /// Plan a deployment that certifiably tracks at a ratio: the minimum deployment,
    /// repaired by a guard on an edge of each counterexample's triangle, then pruned; the
    /// final deployment is TRACKED by a full verdict (the count is a heuristic).
    Plan {
        #[command(flatten)]
        input: Input,
        /// The speed ratio r = v_e/v_g, exact; else the scene's, else 1/2.
        #[arg(long, allow_hyphen_values = true)]
        ratio: Option<String>,
        /// Refuse (exit 3) a plan with more guards than this.
        #[arg(long)]
        max_guards: Option<usize>,
        /// Instead: among deployments of `--guards K` guards (default the DP minimum's
        /// size), one with the largest certified r_max found.
        #[arg(long)]
        maximize_rmax: bool,
        /// With --maximize-rmax: guards per deployment.
        #[arg(long, requires = "maximize_rmax")]
        guards: Option<usize>,
        /// With --maximize-rmax: relative width of each candidate's r_max bracket.
        #[arg(long, default_value = "1e-6")]
        width: String,
        /// With --maximize-rmax: most candidate deployments bracketed.
        #[arg(long, default_value_t = 200)]
        budget: usize,
        #[command(flatten)]
        law: LawOpts,
        #[arg(long, value_enum, default_value_t = Triangulator::Auto)]
        triangulator: Triangulator,
        #[arg(long)]
        json: bool,
    },
    /// Audit an exact number written in vigil's syntax (`p/q`, decimals, `+ - * /`,
    /// `sqrt(...)`, parentheses): its exact sign, whether it is exactly zero, and N correctly
    /// rounded digits after the decimal point (ties to even).
    Exact {
        /// The expression, e.g. "sqrt(3 + 2*sqrt(2)) - 1 - sqrt(2)" (quote it for the shell).
        #[arg(allow_hyphen_values = true)]
        expr: String,
        /// Digits after the decimal point (at most 10000).
        #[arg(long, default_value_t = 30)]
        digits: usize,
        /// Most bits of precision spent on deciding one sign exactly (refinement up to the
        /// separation bound); beyond it the answer is refused with exit status 3.
        #[arg(long, default_value_t = crate::exact::syntax::PRECISION_LIMIT_BITS)]
        max_bits: u64,
        #[arg(long)]
        json: bool,
    },
    /// Convert a scene file to vigil-scene/1 JSON (validating it).
    Convert {
        #[command(flatten)]
        input: Input,
        /// Output file; standard output when absent or "-".
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
}

/// The scene, its triangulation, and the law at the ratio of `--ratio` (else the scene's,
/// else 1/2), for the commands that evaluate the law everywhere (`certify`, `simulate`).
fn law_at(
    input: &Input,
    ratio: Option<&str>,
    law: LawOpts,
    guards: Option<&str>,
    triangulator: Triangulator,
    limits: &Limits,
) -> Result<
    (
        Scene,
        Triangulation,
        crate::classify::Classification,
        crate::strategy::Strategy,
    ),
    Error,
> {
    let Loaded { scene, tri, .. } = load(input, triangulator, limits)?;
    let r = match (ratio, &scene.ratio) {
        (None, None) => crate::exact::Rational::new(1.into(), 2.into()),
        _ => scene_ratio(&scene, ratio, limits)?,
    };
    let d = deployment(&scene, &tri, guards)?;
    let c = crate::classify::classify(&scene.polygon, &tri, &d)?;
    let strategy =
        crate::strategy::Strategy::new(&scene.polygon, &tri, &c, &r, law.metric, law.type2)
            .map_err(strategy_error)?;
    Ok((scene, tri, c, strategy))
}

/// The centroid of triangle 0 (a default intruder start inside P).
fn first_centroid(scene: &Scene, tri: &Triangulation) -> Result<crate::geom::curve::QPoint, Error> {
    let tv = tri
        .triangles()
        .first()
        .ok_or_else(|| Error::Internal("no triangle".into()))?;
    let three = crate::exact::Rational::from_integer(3.into());
    let c = |k: usize| {
        tv.iter()
            .map(|&v| scene.polygon.point(v as usize)[k].clone())
            .fold(crate::exact::Rational::from_integer(0.into()), |a, b| a + b)
            / &three
    };
    Ok([c(0), c(1)])
}

/// A scene read and validated whole: the polygon, the ratio and the intruder start
/// ([`Scene::from_raw`]), the triangulation (the scene's own, checked, else computed by the
/// given triangulator) and the scene's guards against it ([`Scene::check_guards`]).
pub struct Loaded {
    pub raw: RawScene,
    pub scene: Scene,
    pub tri: Triangulation,
}

/// Read the scene named by `input` and validate all of it, as `vigil validate` does: every
/// command that reads a scene goes through here, so none answers on a scene `validate`
/// refuses, and all refuse it with the same message.
pub fn load(input: &Input, triangulator: Triangulator, limits: &Limits) -> Result<Loaded, Error> {
    let raw = match &input.file {
        Some(path) => io::read_file(path, input.format, limits)?,
        None => io::parse(
            EXAMPLE_SCENE.as_bytes(),
            // Invariant: the built-in example is a vigil-scene/1 document; `--format` overrides.
            input.format.unwrap_or(Format::Scene),
            limits,
        )?,
    };
    let scene = Scene::from_raw(&raw, limits)?;
    let tri = scene.triangulation(triangulator)?;
    // A scene is refused whole: its guards must be edges of this triangulation.
    scene.check_guards(&tri)?;
    Ok(Loaded { raw, scene, tri })
}

/// Run the command line; returns the process exit status.
pub fn run() -> i32 {
    // A panic inside spade is caught and answered by vigil's own triangulator; keep its
    // message off the user's terminal. Every other panic is reported as usual.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let in_spade = info
            .location()
            .is_some_and(|l| l.file().contains("/spade-"));
        if !in_spade {
            default_hook(info);
        }
    }));
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let cli = match Cli::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e, wants_json(&args)),
    };
    let json_mode = cli.command.json();
    let mut out = std::io::stdout().lock();
    let result = execute(&cli, &mut out);
    if cli.stats {
        eprintln!("{}", json!({ "stats": crate::exact::stats::snapshot() }));
    }
    match result {
        Ok(code) => code,
        Err(e) => {
            if json_mode {
                print_json_error(&mut out, &e);
            }
            let _ = out.flush();
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}

/// `{"error": {"kind", "message", "exit"}}`, the one shape of every error with `--json`.
fn print_json_error(out: &mut dyn Write, e: &Error) {
    let _ = writeln!(
        out,
        "{}",
        json!({"error": {"kind": e.kind(), "message": e.to_string(), "exit": e.exit_code()}})
    );
}

/// Is `--json` on the command line (before a `--` that ends the options)? Decides the shape
/// of clap's usage errors, which come before any command is known.
fn wants_json(args: &[std::ffi::OsString]) -> bool {
    args.iter()
        .skip(1)
        .take_while(|a| *a != "--")
        .any(|a| a == "--json" || a.to_string_lossy().starts_with("--json="))
}

/// clap's answer to a command line it cannot parse. Help and version are printed as clap
/// does (exit 0). A usage error is clap's text on stderr and, with `--json`, also the JSON
/// error object (kind "usage") on stdout; exit status 2 (bad input) either way.
fn usage_error(e: &clap::Error, json_mode: bool) -> i32 {
    use clap::error::ErrorKind;
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
        let _ = e.print();
        return 0;
    }
    if json_mode {
        let text = e.render().to_string();
        let text = text.trim();
        // Invariant: a message without clap's "error: " prefix is kept whole.
        let message = text.strip_prefix("error: ").unwrap_or(text);
        let mut out = std::io::stdout().lock();
        print_json_error(&mut out, &Error::Usage(message.to_string()));
        let _ = out.flush();
    }
    let _ = e.print();
    2
}

impl Command {
    /// Was `--json` given (the commands without the flag: `render`, `convert`)?
    fn json(&self) -> bool {
        match self {
            Command::Validate { json, .. }
            | Command::Triangulate { json, .. }
            | Command::Deploy { json, .. }
            | Command::Classify { json, .. }
            | Command::Curves { json, .. }
            | Command::Law { json, .. }
            | Command::Certify { json, .. }
            | Command::Rmax { json, .. }
            | Command::Simulate { json, .. }
            | Command::Report { json, .. }
            | Command::Plan { json, .. }
            | Command::Exact { json, .. } => *json,
            Command::Render { .. } | Command::Convert { .. } => false,
        }
    }
}

/// Execute a parsed command line, writing the report to `out`.
pub fn execute(cli: &Cli, out: &mut dyn Write) -> Result<i32, Error> {
    let limits = cli.limits.limits();
    let w = |out: &mut dyn Write, s: String| -> Result<(), Error> {
        out.write_all(s.as_bytes())
            .map_err(|e| Error::Io(format!("writing the output: {e}")))
    };
    match &cli.command {
        Command::Validate {
            input,
            triangulator,
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            w(out, validate_report(&scene, &tri, *json))?;
        }
        Command::Triangulate {
            input,
            triangulator,
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            w(out, triangulate_report(&scene, &tri, *json))?;
        }
        Command::Deploy {
            input,
            method: DeployMethod::Minimum,
            guards,
            triangulator,
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            let d = deployment(&scene, &tri, guards.as_deref())?;
            w(out, deploy_report(&scene, &tri, &d, *json))?;
        }
        Command::Classify {
            input,
            guards,
            triangulator,
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            let d = deployment(&scene, &tri, guards.as_deref())?;
            let c = crate::classify::classify(&scene.polygon, &tri, &d)?;
            w(out, classify_report(&tri, &c, *json))?;
        }
        Command::Render {
            input,
            output,
            guards,
            vertex_labels,
            ratio,
            law,
            triangulator,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            let d = deployment(&scene, &tri, guards.as_deref())?;
            let c = crate::classify::classify(&scene.polygon, &tri, &d)?;
            let opts = crate::render::RenderOptions {
                vertex_labels: *vertex_labels,
            };
            let text = match ratio {
                None => crate::render::render(&scene.polygon, &tri, &c, &opts),
                Some(r) => {
                    let r = parse_rational_arg("--ratio", r, &limits)?;
                    let s = crate::strategy::Strategy::new(
                        &scene.polygon,
                        &tri,
                        &c,
                        &r,
                        law.metric,
                        law.type2,
                    )
                    .map_err(strategy_error)?;
                    // With the verdict: regions and, for ESCAPES, the path and p*. Where the
                    // cells cannot be built yet (type-2 atoms), the law alone is drawn.
                    match crate::verdict::certify_drawn(&s, &tri, scene.intruder.as_ref()) {
                        Ok(v) => {
                            crate::render::render_verdict(&scene.polygon, &tri, &c, &opts, &s, &v)
                        }
                        Err(crate::verdict::VerdictError::Partition(
                            e @ crate::partition::PartitionError::NoState { .. },
                        )) => return Err(Error::Internal(e.to_string())),
                        Err(crate::verdict::VerdictError::Partition(e)) => {
                            eprintln!("note: regions not drawn: {e}");
                            crate::render::render_law(&scene.polygon, &tri, &c, &opts, &s)
                        }
                        Err(e) => return Err(verdict_error(e)),
                    }
                }
            };
            match output {
                Some(p) if p.as_os_str() != "-" => std::fs::write(p, text)
                    .map_err(|e| Error::Io(format!("{}: {e}", p.display())))?,
                _ => w(out, text)?,
            }
        }
        Command::Curves {
            input,
            ratio,
            law,
            opts:
                GuardOpts {
                    guards,
                    digits,
                    triangulator,
                },
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            let r = scene_ratio(&scene, ratio.as_deref(), &limits)?;
            let d = deployment(&scene, &tri, guards.as_deref())?;
            let c = crate::classify::classify(&scene.polygon, &tri, &d)?;
            let strategy =
                crate::strategy::Strategy::new(&scene.polygon, &tri, &c, &r, law.metric, law.type2)
                    .map_err(strategy_error)?;
            w(out, curves_report(&strategy, &c, &tri, *digits, *json))?;
        }
        Command::Law {
            input,
            ratio,
            at,
            law,
            opts:
                GuardOpts {
                    guards,
                    digits,
                    triangulator,
                },
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            let r = scene_ratio(&scene, ratio.as_deref(), &limits)?;
            let p = parse_point_arg("--at", at, &limits)?;
            if scene.polygon.locate(&p) == crate::exact::predicates::Containment::Outside {
                return Err(Error::Parse(crate::error::ParseError::new(format!(
                    "--at {}: the point ({}, {}) is outside the polygon",
                    at,
                    crate::exact::rational::format_rational(&p[0]),
                    crate::exact::rational::format_rational(&p[1])
                ))));
            }
            let d = deployment(&scene, &tri, guards.as_deref())?;
            let c = crate::classify::classify(&scene.polygon, &tri, &d)?;
            let strategy =
                crate::strategy::Strategy::new(&scene.polygon, &tri, &c, &r, law.metric, law.type2)
                    .map_err(strategy_error)?;
            w(out, law_report(&strategy, &tri, &p, *digits, *json)?)?;
        }
        Command::Certify {
            input,
            ratio,
            law,
            opts:
                GuardOpts {
                    guards,
                    digits,
                    triangulator,
                },
            automaton,
            dot,
            json,
        } => {
            let (scene, tri, _, strategy) = law_at(
                input,
                ratio.as_deref(),
                *law,
                guards.as_deref(),
                *triangulator,
                &limits,
            )?;
            let v = crate::verdict::certify(&strategy, &tri, scene.intruder.as_ref())
                .map_err(verdict_error)?;
            let write = |path: &PathBuf, text: String| {
                std::fs::write(path, text)
                    .map_err(|e| Error::Io(format!("{}: {e}", path.display())))
            };
            if let Some(path) = automaton {
                let a = crate::partition::automaton::to_json(
                    &strategy,
                    &v.partition,
                    &v.fixpoint,
                    *digits,
                );
                write(path, format!("{a}\n"))?;
            }
            if let Some(path) = dot {
                write(
                    path,
                    crate::partition::automaton::to_dot(&v.partition, &v.fixpoint),
                )?;
            }
            w(out, certify::report(&strategy, &tri, &v, *digits, *json))?;
            return Ok(if v.tracked() { 0 } else { 1 });
        }
        Command::Rmax {
            input,
            width,
            law,
            opts:
                GuardOpts {
                    guards,
                    digits,
                    triangulator,
                },
            max_decisions,
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            let width = parse_rational_arg("--width", width, &limits)?;
            let d = deployment(&scene, &tri, guards.as_deref())?;
            let c = crate::classify::classify(&scene.polygon, &tri, &d)?;
            let opts = crate::speed::RmaxOptions {
                width,
                metric: law.metric,
                type2: law.type2,
                max_decisions: *max_decisions,
            };
            let t0 = std::time::Instant::now();
            let report = rmax::run(&scene, &tri, &c, &opts)?;
            w(
                out,
                rmax::report(&report, &tri, &opts, t0.elapsed(), *digits, *json),
            )?;
        }
        Command::Simulate {
            input,
            ratio,
            path,
            adversary,
            replay,
            line_of_sight,
            law,
            opts:
                GuardOpts {
                    guards,
                    digits,
                    triangulator,
                },
            json,
        } => {
            // The intruder's argument is checked before the (costly) law is built.
            let adversary = adversary
                .as_deref()
                .map(|a| simulate::Adversary::parse(a, &limits).map(|p| (a, p)))
                .transpose()?;
            let (scene, tri, _, strategy) = law_at(
                input,
                ratio.as_deref(),
                *law,
                guards.as_deref(),
                *triangulator,
                &limits,
            )?;
            let mut certified = None;
            let points = match (path, adversary.as_ref(), replay) {
                (Some(p), _, _) => simulate::read_path(p, &limits)?,
                (_, _, Some(p)) => {
                    let (pts, times) = simulate::read_replay(p, &limits)?;
                    certified = Some(times);
                    pts
                }
                (_, Some((name, adv)), _) => {
                    let start = match &scene.intruder {
                        Some(q) => q.clone(),
                        None => first_centroid(&scene, &tri)?,
                    };
                    simulate::adversary(adv, name, &strategy, &tri, &start)?
                }
                _ => {
                    return Err(Error::Parse(crate::error::ParseError::new(
                        "give the intruder: --path FILE, --adversary NAME or --replay CERT",
                    )))
                }
            };
            let sim = crate::sim::simulate_with(&strategy, &tri, &points, *line_of_sight)
                .map_err(simulate::sim_error)?;
            if !sim.speed_ok {
                return Err(Error::Internal(
                    "a guard moved faster than v_g: the law's Lipschitz bound is violated".into(),
                ));
            }
            let rep = certified.map(|c| simulate::replay_check(&sim, c));
            w(
                out,
                simulate::report(&strategy, &sim, rep.as_ref(), *digits, *json),
            )?;
        }
        Command::Report {
            input,
            ratio,
            output,
            adversary,
            rmax_width,
            no_rmax,
            frames,
            law,
            guards,
            digits,
            triangulator,
            json,
        } => {
            // Checked even when the verdict escapes and the counterexample is animated instead.
            let adv = simulate::Adversary::parse(adversary, &limits)?;
            let (scene, tri, c, strategy) = law_at(
                input,
                ratio.as_deref(),
                *law,
                guards.as_deref(),
                *triangulator,
                &limits,
            )?;
            let v = crate::verdict::certify_drawn(&strategy, &tri, scene.intruder.as_ref())
                .map_err(verdict_error)?;
            let rmax = if *no_rmax {
                None
            } else {
                let opts = crate::speed::RmaxOptions {
                    width: parse_rational_arg("--rmax-width", rmax_width, &limits)?,
                    metric: law.metric,
                    type2: law.type2,
                    max_decisions: 200,
                };
                Some(rmax::run(&scene, &tri, &c, &opts)?)
            };
            let (path, animation) = match &v.counterexample {
                Some(ce) => (ce.path.clone(), "the counterexample".to_string()),
                None => {
                    let start = match &scene.intruder {
                        Some(q) => q.clone(),
                        None => first_centroid(&scene, &tri)?,
                    };
                    (
                        simulate::adversary(&adv, adversary, &strategy, &tri, &start)?,
                        format!("adversary {adversary}"),
                    )
                }
            };
            let sim = crate::sim::simulate(&strategy, &tri, &path).map_err(simulate::sim_error)?;
            let canvas = crate::render::Canvas::of(&scene.polygon);
            let svg = crate::render::render_verdict(
                &scene.polygon,
                &tri,
                &c,
                &Default::default(),
                &strategy,
                &v,
            );
            let frames = crate::report::frames(
                &strategy,
                &tri,
                &canvas,
                &path,
                (*frames).clamp(2, crate::report::MAX_FRAMES),
            );
            let title = match &input.file {
                Some(f) => format!("vigil report: {}", f.display()),
                None => "vigil report: the built-in example".to_string(),
            };
            let page = crate::report::html(&crate::report::ReportParts {
                title: &title,
                svg,
                law: &strategy,
                verdict: &v,
                rmax: rmax.as_ref(),
                sim: &sim,
                animation: &animation,
                frames,
                digits: *digits,
            });
            std::fs::write(output, page)
                .map_err(|e| Error::Io(format!("{}: {e}", output.display())))?;
            if *json {
                let summary = serde_json::json!({
                    "output": output.display().to_string(),
                    "verdict": if v.tracked() { "tracked" } else { "escapes" },
                    "ratio": crate::exact::rational::format_rational(&strategy.ratio),
                    "events": sim.events.len(),
                    "rmax": rmax.is_some(),
                    "animation": animation,
                });
                w(out, format!("{summary}\n"))?;
                return Ok(if v.tracked() { 0 } else { 1 });
            }
            w(
                out,
                format!(
                    "{}: {} at r = {}, {} events\n",
                    output.display(),
                    if v.tracked() { "tracked" } else { "escapes" },
                    crate::exact::rational::format_rational(&strategy.ratio),
                    sim.events.len()
                ),
            )?;
            return Ok(if v.tracked() { 0 } else { 1 });
        }
        Command::Plan {
            input,
            ratio,
            max_guards,
            maximize_rmax,
            guards,
            width,
            budget,
            law,
            triangulator,
            json,
        } => {
            let Loaded { scene, tri, .. } = load(input, *triangulator, &limits)?;
            if *maximize_rmax {
                let opts = crate::plan_rmax::MaxRmaxOptions {
                    guards: *guards,
                    rmax: crate::speed::RmaxOptions {
                        width: parse_rational_arg("--width", width, &limits)?,
                        metric: law.metric,
                        type2: law.type2,
                        max_decisions: 200,
                    },
                    budget: *budget,
                };
                let bar = indicatif::ProgressBar::new_spinner();
                let t0 = std::time::Instant::now();
                let result =
                    crate::plan_rmax::maximize_rmax(&scene.polygon, &tri, &opts, &mut |k| {
                        bar.set_message(format!("plan --maximize-rmax: candidate {k}"));
                        bar.tick();
                    });
                bar.finish_and_clear();
                let p = result.map_err(plan_error)?;
                let ms = t0.elapsed().as_secs_f64() * 1e3;
                let (rmax_json, rmax_text) = match &p.report.rmax {
                    crate::speed::Rmax::Zero { .. } => (json!("zero"), "r_max = 0".to_string()),
                    crate::speed::Rmax::Infinite { .. } => {
                        (json!("infinite"), "r_max = +inf".to_string())
                    }
                    crate::speed::Rmax::Bracket { lo, hi } => {
                        let (l, h) = (
                            crate::exact::rational::format_rational(lo),
                            crate::exact::rational::format_rational(hi),
                        );
                        (json!({"lo": l, "hi": h}), format!("r_max in [{l}, {h}]"))
                    }
                };
                let text = if *json {
                    format!(
                        "{}\n",
                        json!({
                            "guards": p.guards,
                            "count": p.guards.len(),
                            "rmax": rmax_json,
                            "candidates": p.candidates,
                            "zero_skipped": p.zero_skipped,
                            "exhaustive": p.exhaustive,
                            "decisions": p.decisions,
                            "time_ms": ms,
                        })
                    )
                } else {
                    format!(
                        "{rmax_text} with {} guards: {}\n{} candidates bracketed, {} set aside by a zero triangle ({}), {} verdicts, {:.0} ms\n",
                        p.guards.len(),
                        p.guards
                            .iter()
                            .map(|g| format!("{}-{}", g[0], g[1]))
                            .collect::<Vec<_>>()
                            .join(","),
                        p.candidates,
                        p.zero_skipped,
                        if p.exhaustive {
                            "every complete deployment of this size"
                        } else {
                            "local search"
                        },
                        p.decisions,
                        ms
                    )
                };
                w(out, text)?;
                return Ok(0);
            }
            let r = match (ratio, &scene.ratio) {
                (None, None) => crate::exact::Rational::new(1.into(), 2.into()),
                _ => scene_ratio(&scene, ratio.as_deref(), &limits)?,
            };
            let opts = crate::plan::PlanOptions {
                ratio: r,
                metric: law.metric,
                type2: law.type2,
                max_guards: *max_guards,
            };
            let bar = indicatif::ProgressBar::new_spinner();
            let t0 = std::time::Instant::now();
            let result = crate::plan::plan(
                &scene.polygon,
                &tri,
                scene.intruder.as_ref(),
                &opts,
                &mut |k, g| {
                    bar.set_message(format!("plan: verdict {k} on {g} guards"));
                    bar.tick();
                },
            );
            bar.finish_and_clear();
            let p = result.map_err(plan_error)?;
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            let text = if *json {
                format!(
                    "{}\n",
                    json!({
                        "ratio": crate::exact::rational::format_rational(&opts.ratio),
                        "guards": p.guards,
                        "count": p.guards.len(),
                        "lower_bound": p.lower_bound,
                        "optimal": p.optimal,
                        "minimum_tracked": p.minimum_tracked,
                        "minimum_zero_triangles": p.minimum_zero,
                        "steered_zero_triangles": p.steered_zero,
                        "steered_tracked": p.steered_tracked,
                        "added": p.added,
                        "pruned": p.pruned,
                        "certify_calls": p.certify_calls,
                        "decided_without_verdict": p.zero_decided,
                        "classifications": p.classifications,
                        "refused_verdicts": p.refused,
                        "trial_verdicts_over_budget": p.over_budget,
                        "verdict": "tracked",
                        "time_ms": ms,
                    })
                )
            } else {
                format!(
                    "tracked at r = {} with {} guards ({}lower bound {}; {} added, {} pruned): {}\n{} verdicts ({} more decided by a zero triangle), {:.0} ms\n",
                    crate::exact::rational::format_rational(&opts.ratio),
                    p.guards.len(),
                    if p.optimal { "optimal; " } else { "" },
                    p.lower_bound,
                    p.added,
                    p.pruned,
                    p.guards
                        .iter()
                        .map(|g| format!("{}-{}", g[0], g[1]))
                        .collect::<Vec<_>>()
                        .join(","),
                    p.certify_calls,
                    p.zero_decided,
                    ms
                )
            };
            w(out, text)?;
        }
        Command::Exact {
            expr,
            digits,
            max_bits,
            json,
        } => {
            let report = crate::exact::syntax::evaluate_within(expr, *digits, *max_bits)
                .map_err(|e| exact_error(&e, *digits, *max_bits))?;
            w(out, exact_report(&report, *json))?;
        }
        Command::Convert { input, output } => {
            let Loaded { raw, .. } = load(input, Triangulator::Auto, &limits)?;
            let text = io::write_scene(&raw);
            match output {
                Some(p) if p.as_os_str() != "-" => std::fs::write(p, text)
                    .map_err(|e| Error::Io(format!("{}: {e}", p.display())))?,
                _ => w(out, text)?,
            }
        }
    }
    Ok(0)
}

/// `--ratio`, else the scene's ratio.
fn scene_ratio(
    scene: &Scene,
    flag: Option<&str>,
    limits: &Limits,
) -> Result<crate::exact::Rational, Error> {
    match flag {
        Some(text) => parse_rational_arg("--ratio", text, limits),
        None => scene.ratio.clone().ok_or_else(|| {
            Error::Parse(crate::error::ParseError::new(
                "no speed ratio: give --ratio R (or \"ratio\" in the scene)",
            ))
        }),
    }
}

/// An exact number as `{"exact", "decimal"}`.
fn exact_json<T: std::fmt::Display>(x: &T, decimal: String) -> serde_json::Value {
    json!({"exact": x.to_string(), "decimal": decimal})
}

fn root_point_json(p: &crate::geom::curve::RootPoint, digits: usize) -> serde_json::Value {
    let (x, y) = (p.x(), p.y());
    json!([
        exact_json(&x, x.to_decimal(digits)),
        exact_json(&y, y.to_decimal(digits))
    ])
}

/// A `Real` number as `{"exact", "decimal"}`, in the `SqrtSum` form when it has one.
fn real_json(x: &crate::exact::Real, digits: usize) -> serde_json::Value {
    let v = crate::exact::Value::from(x.clone());
    exact_json(&v, v.to_decimal(digits))
}

fn real_point_json(p: &crate::geom::real_curve::RealPoint, digits: usize) -> serde_json::Value {
    json!([real_json(&p.x, digits), real_json(&p.y, digits)])
}

fn curves_report(
    s: &crate::strategy::Strategy,
    c: &crate::classify::Classification,
    tri: &Triangulation,
    digits: usize,
    json: bool,
) -> String {
    use crate::exact::rational::format_rational;
    use crate::geodesic::atom_level::RealLevelPiece;
    use crate::geodesic::level::LevelPiece;
    use crate::strategy::SExtPiece;
    let mut guards = Vec::new();
    let mut text = format!(
        "r = {}, {:?} metric, --type2 {}\n",
        format_rational(&s.ratio),
        s.metric,
        s.type2.as_str()
    );
    for (g, gc) in s.guards.iter().zip(&c.guards) {
        let sext = g.s_ext(tri);
        let pieces = &sext.pieces;
        let ext: Vec<serde_json::Value> = pieces
            .iter()
            .map(|(t, p)| match p {
                SExtPiece::Exact(LevelPiece::Segment(a, b, _)) => json!({
                    "kind": "segment", "triangle": t,
                    "from": root_point_json(a, digits), "to": root_point_json(b, digits),
                }),
                SExtPiece::Exact(LevelPiece::Arc(a)) => json!({
                    "kind": "arc", "triangle": t,
                    "center": [format_rational(&a.circle().center[0]), format_rational(&a.circle().center[1])],
                    "radius": exact_json(&a.circle().radius, a.circle().radius.to_decimal(digits)),
                    "start": root_point_json(a.start(), digits),
                    "end": root_point_json(a.end(), digits),
                    "orientation": a.orientation().as_str(),
                    "full_circle": a.is_full(),
                }),
                SExtPiece::Real(RealLevelPiece::Segment(a, b)) => json!({
                    "kind": "segment", "triangle": t,
                    "from": real_point_json(a, digits), "to": real_point_json(b, digits),
                }),
                SExtPiece::Real(RealLevelPiece::Arc { circle, start, end }) => json!({
                    "kind": "arc", "triangle": t,
                    "center": real_point_json(circle.center(), digits),
                    "radius": real_json(circle.radius(), digits),
                    "start": real_point_json(start, digits),
                    "end": real_point_json(end, digits),
                    "orientation": "ccw",
                    "full_circle": start.same_point(end),
                }),
            })
            .collect();
        let j = g.active.map(|alpha| usize::from(g.segment[1] == alpha));
        let s_int = j.map_or_else(Vec::new, |j| gc.s_int[j].clone());
        text += &format!(
            "guard {}-{} (type {}): rest {}, active {}, d_M = {}; D: {} triangles; s_int {:?}; s_ext: {} pieces\n",
            g.segment[0],
            g.segment[1],
            g.gtype,
            g.rest,
            g.active.map_or("-".to_string(), |a| a.to_string()),
            g.d_m.to_decimal(6),
            g.demand.len(),
            s_int,
            pieces.len()
        );
        for a in &g.atoms {
            text += &format!(
                "  B_t atom in triangle {} ({} corners)\n",
                a.atom.triangle,
                a.atom.vertices().len()
            );
        }
        if !sext.complete {
            text += "  s_ext around an atom could not be built (reported, not guessed)\n";
        }
        match &g.rest_check {
            crate::strategy::RestStatus::NoDemand => {}
            crate::strategy::RestStatus::Checked(rc) => {
                text += &format!(
                    "  two-sided: {} its rest demand\n",
                    if rc.serves {
                        "serves"
                    } else {
                        "does not serve"
                    }
                );
            }
            crate::strategy::RestStatus::NotComputed(why) => {
                text += &format!("  two-sided: rest check not computed ({why})\n");
            }
        }
        guards.push(json!({
            "segment": g.segment,
            "type": g.gtype,
            "rest": g.rest,
            "active": g.active,
            "d_m": exact_json(&g.d_m, g.d_m.to_decimal(digits)),
            "demand": g.demand,
            "s_int": s_int,
            "s_ext": ext,
            "s_ext_complete": sext.complete,
            "atoms": g.atoms.iter().map(|a| json!({
                "triangle": a.atom.triangle,
                "co_coverers": a.atom.sources.iter().map(|&(l, piece)| json!({
                    "segment": s.guards.get(l).map(|x| x.segment), "piece": piece,
                })).collect::<Vec<_>>(),
                "vertices": a.atom.vertices().iter().map(|p| root_point_json(p, digits)).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "rest_demand": rest_status_json(&g.rest_check, digits),
        }));
    }
    if json {
        let v = json!({
            "ratio": format_rational(&s.ratio),
            "metric": s.metric,
            "type2": s.type2,
            "guards": guards,
        });
        return format!("{v}\n");
    }
    text
}

fn parse_rational_arg(
    flag: &str,
    text: &str,
    limits: &Limits,
) -> Result<crate::exact::Rational, Error> {
    crate::io::number::parse_num(text, limits)
        .map(|n| n.to_rational())
        .map_err(|e| match e {
            crate::io::number::NumberError::Limit(l) => Error::Limit(l),
            crate::io::number::NumberError::Bad(m) => {
                Error::Parse(crate::error::ParseError::new(format!("{flag} {text}: {m}")))
            }
        })
}

fn parse_point_arg(
    flag: &str,
    text: &str,
    limits: &Limits,
) -> Result<[crate::exact::Rational; 2], Error> {
    let Some((x, y)) = text.split_once(',') else {
        return Err(Error::Parse(crate::error::ParseError::new(format!(
            "{flag} {text}: expected X,Y (two exact numbers separated by a comma)"
        ))));
    };
    Ok([
        parse_rational_arg(flag, x, limits)?,
        parse_rational_arg(flag, y, limits)?,
    ])
}

fn verdict_error(e: crate::verdict::VerdictError) -> Error {
    use crate::partition::PartitionError as P;
    use crate::verdict::VerdictError as V;
    match e {
        V::Partition(
            p @ (P::Unsupported { .. }
            | P::TooThin { .. }
            | P::Incomplete
            | P::NearlyCoincident { .. }),
        ) => Error::Unsupported(p.to_string()),
        V::Partition(p @ P::NoState { .. }) => Error::Internal(p.to_string()),
        V::Internal(m) => Error::Internal(m),
    }
}

fn plan_error(e: crate::plan::PlanError) -> Error {
    use crate::plan::PlanError as P;
    match e {
        P::Strategy(s) => strategy_error(s),
        P::Verdict(v) => verdict_error(v),
        P::Deploy(d) => d,
        P::TooManyGuards { limit, count } => Error::Limit(crate::error::LimitExceeded {
            what: "the number of guards in the plan".into(),
            value: count.to_string(),
            limit: limit.to_string(),
            flag: "--max-guards",
        }),
        P::NothingBracketed { .. } => Error::Unsupported(e.to_string()),
        P::TooFewGuards { .. } => Error::Parse(crate::error::ParseError::new(e.to_string())),
        P::Internal(m) => Error::Internal(m),
    }
}

fn strategy_error(e: crate::strategy::StrategyError) -> Error {
    use crate::strategy::StrategyError as S;
    match e {
        S::Ratio(_) => Error::Parse(crate::error::ParseError::new(e.to_string())),
        S::Type2Unsupported { .. } => Error::Unsupported(e.to_string()),
        S::DegenerateGuard { .. } => Error::Internal(e.to_string()),
        S::Field(f) => Error::Internal(f.to_string()),
    }
}

/// `{"triangles", "serves", "distance", "closest_pair"}` of a two-sided guard's check.
/// `null` without a rest demand; the check (`"computed": true`) or `{"computed": false,
/// "reason"}` when it could not be made.
fn rest_status_json(r: &crate::strategy::RestStatus, digits: usize) -> serde_json::Value {
    match r {
        crate::strategy::RestStatus::NoDemand => serde_json::Value::Null,
        crate::strategy::RestStatus::Checked(c) => rest_check_json(c, digits),
        crate::strategy::RestStatus::NotComputed(why) => {
            json!({"computed": false, "reason": why})
        }
    }
}

fn rest_check_json(c: &crate::strategy::RestCheck, digits: usize) -> serde_json::Value {
    use crate::exact::rational::format_rational;
    use crate::geodesic::SetDistance;
    let pt =
        |p: &[crate::exact::Rational; 2]| json!([format_rational(&p[0]), format_rational(&p[1])]);
    let (distance, pair) = match &c.distance {
        SetDistance::Touching(p) => (
            json!({"exact": "0", "decimal": crate::exact::SqrtSum::zero().to_decimal(digits)}),
            json!([pt(p), pt(p)]),
        ),
        SetDistance::Apart { distance, from, to } => (
            json!({"exact": distance.to_string(), "decimal": distance.to_decimal(digits)}),
            json!([pt(from), pt(to)]),
        ),
        SetDistance::AtLeastBound => (json!("at least d_m"), serde_json::Value::Null),
        SetDistance::Unreachable => (json!("unreachable"), serde_json::Value::Null),
    };
    use crate::geodesic::atom_dist::AtomSetDistance;
    let atoms: Vec<serde_json::Value> = c
        .atom_distances
        .iter()
        .map(|a| match a {
            AtomSetDistance::Touching(p) => json!({
                "distance": {"exact": "0", "decimal": crate::exact::SqrtSum::zero().to_decimal(digits)},
                "pair": [root_point_json(p, digits), root_point_json(p, digits)],
            }),
            AtomSetDistance::Apart { distance, from, to } => json!({
                "distance": real_json(distance, digits),
                "pair": [root_point_json(from, digits), real_point_json(to, digits)],
            }),
            AtomSetDistance::AtLeastBound => json!({"distance": "at least d_m", "pair": null}),
            AtomSetDistance::Unreachable => json!({"distance": "unreachable", "pair": null}),
        })
        .collect();
    json!({"computed": true, "triangles": c.rest_demand, "serves": c.serves, "distance": distance, "closest_pair": pair, "atoms": atoms})
}

fn law_report(
    s: &crate::strategy::Strategy,
    tri: &Triangulation,
    p: &[crate::exact::Rational; 2],
    digits: usize,
    json: bool,
) -> Result<String, Error> {
    use crate::exact::rational::format_rational;
    let placements: Vec<crate::strategy::Placement> = (0..s.guards.len())
        .map(|i| {
            s.placement(i, p)
                .ok_or_else(|| Error::Internal("a point inside P was not located".into()))
        })
        .collect::<Result<_, _>>()?;
    let covered = s.covered(tri, &placements);
    let uncovered = s.uncovered(tri, &covered, p);
    let point = [format_rational(&p[0]), format_rational(&p[1])];
    if json {
        let guards: Vec<serde_json::Value> = s
            .guards
            .iter()
            .zip(&placements)
            .map(|(g, pl)| {
                json!({
                    "segment": g.segment,
                    "type": g.gtype,
                    "state": pl.state,
                    "position": [pl.position[0].to_decimal(digits), pl.position[1].to_decimal(digits)],
                    "position_exact": [pl.position[0].to_string(), pl.position[1].to_string()],
                    "a": {"exact": pl.a.to_string(), "decimal": pl.a.to_decimal(digits)},
                    "delta": pl.delta.as_ref().map(|d| json!({"exact": d.to_string(), "decimal": d.to_decimal(digits)})),
                    "d_m": {"exact": g.d_m.to_string(), "decimal": g.d_m.to_decimal(digits)},
                    "rest_demand": rest_status_json(&g.rest_check, digits),
                })
            })
            .collect();
        let v = json!({
            "point": point,
            "ratio": format_rational(&s.ratio),
            "metric": s.metric,
            "guards": guards,
            "covered": covered,
            "uncovered_point": uncovered,
        });
        return Ok(format!("{v}\n"));
    }
    let mut out = format!(
        "intruder at ({}, {}), r = {}, {:?} metric\n",
        point[0],
        point[1],
        format_rational(&s.ratio),
        s.metric
    );
    for (g, pl) in s.guards.iter().zip(&placements) {
        let state = match pl.state {
            crate::strategy::State::AtV1 => format!("at {}", g.segment[0]),
            crate::strategy::State::AtV2 => format!("at {}", g.segment[1]),
            crate::strategy::State::Moving => "moving".to_string(),
        };
        out += &format!(
            "guard {}-{} (type {}): {state}, position ({}, {})\n",
            g.segment[0],
            g.segment[1],
            g.gtype,
            pl.position[0].to_decimal(digits),
            pl.position[1].to_decimal(digits)
        );
    }
    out += &format!(
        "covered triangles: {covered:?}\npoint {}\n",
        if uncovered { "UNCOVERED" } else { "covered" }
    );
    Ok(out)
}

/// `vigil exact`'s errors: syntax, division by zero and negative radicands are bad input
/// (exit status 2); sizes and precision beyond the parser's bounds are limits (exit status 3).
fn exact_error(e: &crate::exact::syntax::SyntaxError, digits: usize, max_bits: u64) -> Error {
    use crate::error::{LimitExceeded, ParseError};
    use crate::exact::syntax::{SyntaxErrorKind as K, MAX_DEPTH, MAX_DIGITS, MAX_LEN};
    let limit = |what: &str, value: String, limit: String, flag: &'static str| {
        Error::Limit(LimitExceeded {
            what: what.to_string(),
            value,
            limit,
            flag,
        })
    };
    match e.kind {
        K::TooLong => limit(
            "the expression's length",
            format!("over {MAX_LEN} bytes"),
            format!("{MAX_LEN} bytes"),
            "a fixed limit",
        ),
        K::TooDeep => limit(
            "the expression's nesting depth",
            format!("over {MAX_DEPTH}"),
            MAX_DEPTH.to_string(),
            "a fixed limit",
        ),
        K::TooManyDigits => limit(
            "--digits",
            digits.to_string(),
            MAX_DIGITS.to_string(),
            "a fixed limit",
        ),
        K::TooExpensive(_) => limit(
            "the precision needed to decide a sign exactly",
            format!("over {max_bits} bits"),
            format!("{max_bits} bits"),
            "--max-bits",
        ),
        _ => Error::Parse(ParseError::at(
            format_args!("expression, byte {}", e.position),
            e.message(),
        )),
    }
}

fn exact_report(r: &crate::exact::syntax::ExactReport, json: bool) -> String {
    if json {
        return format!("{}\n", r.to_json());
    }
    let zero = if r.zero { " (exactly zero)" } else { "" };
    format!("sign: {}{zero}\ndecimal: {}\n", r.sign, r.decimal)
}

/// The deployment a command works with: `--guards`, else the scene's guards (both checked),
/// else the minimum.
pub fn deployment(
    scene: &Scene,
    tri: &Triangulation,
    flag: Option<&str>,
) -> Result<crate::deploy::Deployment, Error> {
    use crate::deploy;
    match (flag, &scene.guards) {
        (Some(s), _) => deploy::check_given(&scene.polygon, tri, &deploy::parse_guard_list(s)?),
        (None, Some(g)) => deploy::check_given(&scene.polygon, tri, g),
        (None, None) => deploy::minimum(&scene.polygon, tri),
    }
}

fn deploy_report(
    scene: &Scene,
    tri: &Triangulation,
    d: &crate::deploy::Deployment,
    json: bool,
) -> String {
    use crate::deploy::{bound, Source, TIE_BREAK};
    let n = scene.polygon.n();
    let tie = match d.source {
        Source::Minimum => TIE_BREAK,
        Source::Given => "none: the deployment is given and kept as given",
    };
    if json {
        let v = json!({
            "n": n,
            "bound": bound(n),
            "guards": d.guards,
            "source": d.source,
            "tie_break": tie,
            "triangles": tri.triangles(),
        });
        return format!("{v}\n");
    }
    let mut s = format!(
        "{} guard{} for {n} vertices (O'Rourke's bound floor(n/4) = {}), {}\n",
        d.guards.len(),
        if d.guards.len() == 1 { "" } else { "s" },
        bound(n),
        match d.source {
            Source::Minimum => "an exact minimum complete deployment",
            Source::Given => "as given, checked complete",
        }
    );
    for (i, g) in d.guards.iter().enumerate() {
        let kind = if scene.polygon.is_edge(g[0], g[1]) {
            "polygon edge"
        } else {
            "diagonal"
        };
        s += &format!("  g{i}: {}-{} ({kind})\n", g[0], g[1]);
    }
    s += &format!("tie-break: {tie}\n");
    s
}

fn classify_report(tri: &Triangulation, c: &crate::classify::Classification, json: bool) -> String {
    use serde_json::{Map, Value};
    let by_vertex = |seg: [usize; 2], lists: [Value; 2], nonempty: [bool; 2]| -> Value {
        let mut m = Map::new();
        for (j, l) in lists.into_iter().enumerate() {
            if nonempty[j] {
                m.insert(seg[j].to_string(), l);
            }
        }
        Value::Object(m)
    };
    if json {
        let triangles: Vec<Value> = tri
            .triangles()
            .iter()
            .zip(&c.classes)
            .map(|(t, k)| json!({"vertices": t, "class": k}))
            .collect();
        let guards: Vec<Value> = c
            .guards
            .iter()
            .map(|g| {
                let ne = [!g.unsafe_zones[0].is_empty(), !g.unsafe_zones[1].is_empty()];
                json!({
                    "segment": g.segment,
                    "type": g.gtype,
                    "rest": g.rest,
                    "active": g.active,
                    "unsafe_zones": by_vertex(g.segment, [json!(g.unsafe_zones[0]), json!(g.unsafe_zones[1])], ne),
                    "s_int": by_vertex(g.segment, [json!(g.s_int[0]), json!(g.s_int[1])], ne),
                    "p_r": by_vertex(g.segment, [json!(g.p_r[0]), json!(g.p_r[1])], ne),
                })
            })
            .collect();
        let v = json!({
            "triangles": triangles,
            "guards": guards,
            "order": c.order,
            "tie_breaks": c.tie_breaks,
        });
        return format!("{v}\n");
    }
    use crate::classify::TriangleClass;
    let count = |k: TriangleClass| c.classes.iter().filter(|&&x| x == k).count();
    let mut s = format!(
        "{} triangles: {} safe, {} unsafe, {} regular\n",
        c.classes.len(),
        count(TriangleClass::Safe),
        count(TriangleClass::Unsafe),
        count(TriangleClass::Regular)
    );
    for (i, g) in c.guards.iter().enumerate() {
        s += &format!(
            "  g{i} {}-{}: type {}, rest {}, active {}",
            g.segment[0],
            g.segment[1],
            g.gtype,
            g.rest,
            g.active.map_or("-".to_string(), |a| a.to_string())
        );
        for j in 0..2 {
            if !g.unsafe_zones[j].is_empty() {
                s += &format!(
                    "; U at {}: {} triangles, s_int {:?}, P_R {} triangles",
                    g.segment[j],
                    g.unsafe_zones[j].len(),
                    g.s_int[j],
                    g.p_r[j].len()
                );
            }
        }
        s.push('\n');
    }
    s += &format!("resolution order: {:?}\n", c.order);
    for (i, j, ts) in &c.conversions {
        s += &format!(
            "conversion: guard {i} takes the {} regular triangles at {}\n",
            ts.len(),
            c.guards[*i].segment[*j]
        );
    }
    for t in &c.tie_breaks {
        s += &format!("tie-break: {t}\n");
    }
    s
}

fn validate_report(scene: &Scene, tri: &Triangulation, json: bool) -> String {
    use crate::exact::rational::format_rational;
    let p = &scene.polygon;
    let given = scene.diagonals.is_some();
    let intruder = scene
        .intruder
        .as_ref()
        .map(|q| [format_rational(&q[0]), format_rational(&q[1])]);
    if json {
        let v = json!({
            "valid": true,
            "n": p.n(),
            "orientation": p.input_orientation().as_str(),
            "representation": p.representation(),
            "triangulation": {
                "source": if given { "given" } else { "computed" },
                "method": tri.method().as_str(),
                "triangles": tri.triangles().len(),
            },
            "guards": scene.guards.as_ref().map(|g| g.len()),
            "ratio": scene.ratio.as_ref().map(format_rational),
            "intruder": intruder,
        });
        return format!("{v}\n");
    }
    let mut s = format!(
        "valid scene: {} vertices (input {}), {:?} coordinates\n",
        p.n(),
        p.input_orientation().as_str(),
        p.representation()
    );
    s += &format!(
        "triangulation: {} ({}), {} triangles\n",
        if given { "given, checked" } else { "computed" },
        tri.method().as_str(),
        tri.triangles().len()
    );
    s += &match &scene.guards {
        Some(g) => format!("guards: {} segments, each a triangulation edge\n", g.len()),
        None => "guards: none given\n".into(),
    };
    if let Some(r) = &scene.ratio {
        s += &format!("ratio: {}\n", format_rational(r));
    }
    if let Some([x, y]) = &intruder {
        s += &format!("intruder start: ({x}, {y}), in the polygon\n");
    }
    s
}

fn triangulate_report(scene: &Scene, tri: &Triangulation, json: bool) -> String {
    let p = &scene.polygon;
    if json {
        let mut s = String::with_capacity(24 * tri.triangles().len() + 64);
        s += &format!(
            "{{\"n\": {}, \"orientation\": \"{}\", \"method\": \"{}\", \"triangles\": [",
            p.n(),
            p.input_orientation().as_str(),
            tri.method().as_str()
        );
        use std::fmt::Write as _;
        // write! into the one buffer: 10^5 triangles print without a format! allocation each.
        for (i, t) in tri.triangles().iter().enumerate() {
            let sep = if i > 0 { ", " } else { "" };
            let _ = write!(s, "{sep}[{}, {}, {}]", t[0], t[1], t[2]);
        }
        s.push_str("], \"diagonals\": [");
        for (i, d) in tri.diagonals().iter().enumerate() {
            let sep = if i > 0 { ", " } else { "" };
            let _ = write!(s, "{sep}[{}, {}]", d[0], d[1]);
        }
        s.push_str("]}\n");
        return s;
    }
    let mut s = format!(
        "{} vertices (input {}), {} triangles by {}\n",
        p.n(),
        p.input_orientation().as_str(),
        tri.triangles().len(),
        tri.method().as_str()
    );
    s += "triangles (counter-clockwise, input vertex indices):\n";
    for (i, t) in tri.triangles().iter().enumerate() {
        s += &format!("  t{i}: {} {} {}\n", t[0], t[1], t[2]);
    }
    s += &format!("diagonals ({}):", tri.diagonals().len());
    for d in tri.diagonals() {
        s += &format!(" {}-{}", d[0], d[1]);
    }
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use crate::strategy::RestStatus;

    /// A two-sided check that was not made is reported as such: not `null` (no rest demand)
    /// and without a `serves` field a reader could take for a pass.
    #[test]
    fn a_rest_check_not_made_is_not_a_pass() {
        let why = "B_t in triangle 3 is not determined".to_string();
        let v = super::rest_status_json(&RestStatus::NotComputed(why.clone()), 6);
        assert_eq!(v["computed"], false);
        assert_eq!(v["reason"], why.as_str());
        assert!(v.get("serves").is_none());
        assert!(super::rest_status_json(&RestStatus::NoDemand, 6).is_null());
    }
}

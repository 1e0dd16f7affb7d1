//! The `vigil` command line. One module per command holds its arguments, its run (a few
//! calls into [`crate::pipeline`]) and its report (a `Serialize` struct for `--json`, words
//! for the terminal). Errors go to stderr and, with `--json`, as the JSON error object on
//! stdout, with the exit statuses of SPEC §11.

use crate::error::Error;
use crate::limits::Limits;
use clap::{Parser, Subcommand};
use serde::Serialize;
use std::io::Write;

mod certify;
mod classify;
mod convert;
mod curves;
mod deploy;
mod exact;
mod law;
mod multi;
mod options;
mod plan;
mod render;
mod report;
mod rmax;
mod simulate;
mod simulate_input;
mod simulate_multi;
mod triangulate;
mod validate;

pub use crate::pipeline::EXAMPLE_SCENE;

const EXIT_STATUSES: &str = "\
Exit status:
  0  done; for certify: tracked
  1  certify: escapes (the counterexample is printed)
  2  bad input: the scene, an option or a file (the message names the problem)
  3  a limit was exceeded, or a case this version refuses (the message says which)
  4  internal error: a bug in vigil, please report it

Workflow on a floor plan: `vigil certify plan.json` (with the default deployment most real
floor plans escape), `vigil plan plan.json --ratio 1/8 -o planned.json`, `vigil certify
planned.json`, `vigil rmax planned.json`, `vigil report planned.json`.";

#[derive(Parser, Debug)]
#[command(
    name = "vigil",
    version,
    about = "Exact, certified verification of diagonal guards tracking an intruder in a simple polygon",
    after_help = EXIT_STATUSES,
    max_term_width = 100
)]
pub struct Cli {
    #[command(flatten)]
    pub limits: options::LimitArgs,
    /// After the command, print on stderr how each exact sign was settled (per rung: double
    /// filter, refinement, symbolic zero, separation bound), as one JSON line.
    #[arg(long, global = true, help_heading = "Limits (every command)")]
    pub stats: bool,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Check everything the scene holds: the polygon, a given triangulation, the guards, the
    /// ratio and the intruder start.
    Validate(validate::Args),
    /// Triangulate the polygon (or check and print the scene's own triangulation).
    Triangulate(triangulate::Args),
    /// Convert a scene file to vigil-scene/1 JSON (validating it).
    Convert(convert::Args),
    /// Deploy guards: the scene's own (checked), `--guards`, or an exact minimum complete
    /// deployment (at most floor(n/4) guards, O'Rourke).
    Deploy(deploy::Args),
    /// Classify triangles (safe / unsafe / regular) and guards (types 0-3): unsafe zones,
    /// interior critical curves s_int, sub-polygons P_R, rest and active endpoints.
    Classify(classify::Args),
    /// Draw the classified scene as SVG; with --ratio also the law, the regions and the
    /// counterexample.
    Render(render::Args),
    /// Every guard's demand sets and critical curves at a ratio: rest and active endpoints,
    /// D, s_int, s_ext (exact segments and arcs) and the two-sided check.
    Curves(curves::Args),
    /// The guards' reactive law at one intruder position: each guard's state and exact
    /// position, the covered triangles, and whether the point is uncovered.
    Law(law::Args),
    /// The exact verdict at a speed ratio: the intruder is covered forever (exit 0,
    /// tracked), or here is a path to an uncovered point (exit 1, escapes).
    Certify(certify::Args),
    /// The maximum speed ratio r_max: a certified bracket [lo, hi] (tracked at lo, escapes
    /// at hi), or zero / infinite decided exactly.
    Rmax(rmax::Args),
    /// Simulate the law along an intruder path: modes, the exact times coverage is lost and
    /// regained, each guard's speed checked; or replay a certify counterexample.
    Simulate(simulate::Args),
    /// Write a self-contained HTML report: the picture with regions, the verdict, r_max,
    /// the coverage events and an animation with a time slider.
    Report(report::Args),
    /// Plan a deployment that certifiably tracks at a ratio (or, with --maximize-rmax, one of
    /// --count guards with the largest certified r_max found).
    Plan(plan::Args),
    /// Audit an exact number: its exact sign, whether it is exactly zero, and correctly
    /// rounded digits.
    Exact(exact::Args),
}

impl Command {
    /// The command's name, as typed.
    fn name(&self) -> &'static str {
        match self {
            Command::Validate(_) => "validate",
            Command::Triangulate(_) => "triangulate",
            Command::Convert(_) => "convert",
            Command::Deploy(_) => "deploy",
            Command::Classify(_) => "classify",
            Command::Render(_) => "render",
            Command::Curves(_) => "curves",
            Command::Law(_) => "law",
            Command::Certify(_) => "certify",
            Command::Rmax(_) => "rmax",
            Command::Simulate(_) => "simulate",
            Command::Report(_) => "report",
            Command::Plan(_) => "plan",
            Command::Exact(_) => "exact",
        }
    }

    /// Was `--json` given (`render` and `convert` print no report)?
    fn json(&self) -> bool {
        match self {
            Command::Validate(a) => a.out.json,
            Command::Triangulate(a) => a.out.json,
            Command::Deploy(a) => a.out.json,
            Command::Classify(a) => a.out.json,
            Command::Curves(a) => a.out.json,
            Command::Law(a) => a.out.json,
            Command::Certify(a) => a.out.json,
            Command::Rmax(a) => a.out.json,
            Command::Simulate(a) => a.out.json,
            Command::Report(a) => a.out.json,
            Command::Plan(a) => a.out.json,
            Command::Exact(a) => a.out.json,
            Command::Render(_) | Command::Convert(_) => false,
        }
    }
}

/// What a command needs besides its arguments.
pub(crate) struct Ctx {
    pub limits: Limits,
}

/// A command's report: JSON through serde, words through [`Report::text`].
pub(crate) trait Report: Serialize {
    fn text(&self) -> String;
}

/// Print `report` as `command`'s JSON document or as text.
pub(crate) fn emit<R: Report>(
    out: &mut dyn Write,
    command: &str,
    json: bool,
    report: &R,
) -> Result<(), Error> {
    let text = if json {
        crate::output::document(command, report)
    } else {
        report.text()
    };
    write_out(out, &text)
}

pub(crate) fn write_out(out: &mut dyn Write, text: &str) -> Result<(), Error> {
    out.write_all(text.as_bytes())
        .map_err(|e| Error::Io(format!("writing the output: {e}")))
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
    let mut out = std::io::stdout().lock();
    let result = execute(&cli, &mut out);
    if cli.stats {
        #[derive(Serialize)]
        struct Stats {
            stats: crate::exact::stats::SignCounters,
        }
        let stats = Stats {
            stats: crate::exact::stats::snapshot(),
        };
        eprint!("{}", crate::output::document("stats", &stats));
    }
    match result {
        Ok(code) => code,
        Err(e) => {
            if cli.command.json() {
                print_json_error(&mut out, Some(cli.command.name()), &e);
            }
            let _ = out.flush();
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}

/// `{"schema", "command", "error": {"kind", "message", "exit"}}`, the one shape of every
/// error with `--json` (`command` absent when the command line did not parse).
fn print_json_error(out: &mut dyn Write, command: Option<&str>, e: &Error) {
    #[derive(Serialize)]
    struct Body<'a> {
        kind: &'a str,
        message: String,
        exit: i32,
    }
    #[derive(Serialize)]
    struct Doc<'a> {
        schema: &'static str,
        #[serde(skip_serializing_if = "Option::is_none")]
        command: Option<&'a str>,
        error: Body<'a>,
    }
    let doc = Doc {
        schema: crate::output::SCHEMA,
        command,
        error: Body {
            kind: e.kind(),
            message: e.to_string(),
            exit: e.exit_code(),
        },
    };
    // Invariant: strings and an integer always serialize.
    let text = serde_json::to_string(&doc).unwrap_or_default();
    let _ = writeln!(out, "{text}");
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
        print_json_error(&mut out, None, &Error::Usage(message.to_string()));
        let _ = out.flush();
    }
    let _ = e.print();
    2
}

/// Execute a parsed command line, writing the report to `out`; the exit status.
pub fn execute(cli: &Cli, out: &mut dyn Write) -> Result<i32, Error> {
    let ctx = Ctx {
        limits: cli.limits.limits(),
    };
    match &cli.command {
        Command::Validate(a) => a.run(&ctx, out),
        Command::Triangulate(a) => a.run(&ctx, out),
        Command::Convert(a) => a.run(&ctx, out),
        Command::Deploy(a) => a.run(&ctx, out),
        Command::Classify(a) => a.run(&ctx, out),
        Command::Render(a) => a.run(&ctx, out),
        Command::Curves(a) => a.run(&ctx, out),
        Command::Law(a) => a.run(&ctx, out),
        Command::Certify(a) => a.run(&ctx, out),
        Command::Rmax(a) => a.run(&ctx, out),
        Command::Simulate(a) => a.run(&ctx, out),
        Command::Report(a) => a.run(&ctx, out),
        Command::Plan(a) => a.run(&ctx, out),
        Command::Exact(a) => a.run(&ctx, out),
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    /// Every option and argument of every command has a description, and no help text
    /// names an internal constant.
    #[test]
    fn every_option_is_described() {
        let cli = Cli::command();
        let mut missing = Vec::new();
        for arg in cli.get_arguments() {
            if arg.get_help().is_none() && !["help", "version"].contains(&arg.get_id().as_str()) {
                missing.push(format!("vigil --{}", arg.get_id()));
            }
        }
        for sub in cli.get_subcommands() {
            assert!(
                sub.get_about().is_some(),
                "{} has no description",
                sub.get_name()
            );
            for arg in sub.get_arguments() {
                let id = arg.get_id().as_str();
                if arg.get_help().is_none() && !["help", "version"].contains(&id) {
                    missing.push(format!("vigil {} {id}", sub.get_name()));
                }
                let help = arg.get_help().map(|h| h.to_string()).unwrap_or_default();
                // A constant's name (SPADE_MAX_VERTICES) instead of its value.
                let constant = help
                    .split(|c: char| !c.is_alphanumeric() && c != '_')
                    .any(|w| {
                        w.contains('_') && w.chars().all(|c| c.is_ascii_uppercase() || c == '_')
                    });
                assert!(
                    !constant,
                    "vigil {} {id}: help names a constant: {help}",
                    sub.get_name()
                );
            }
        }
        assert!(
            missing.is_empty(),
            "options without a description: {missing:?}"
        );
    }

    /// `vigil --help` lists the exit statuses.
    #[test]
    fn top_level_help_lists_the_exit_statuses() {
        let help = Cli::command().render_help().to_string();
        for code in ["0 ", "1 ", "2 ", "3 ", "4 "] {
            assert!(
                help.contains(&format!("  {code}")),
                "exit status {code} missing:\n{help}"
            );
        }
        assert!(help.contains("Exit status"));
    }

    /// The help's "at most 20,000 vertices" is the triangulator's real threshold.
    #[test]
    fn auto_triangulator_help_names_the_spade_threshold() {
        use clap::ValueEnum;
        let n = crate::geom::triangulate::SPADE_MAX_VERTICES;
        let text = format!("{},{:03}", n / 1000, n % 1000);
        let help = super::options::TriangulatorArg::Auto
            .to_possible_value()
            .and_then(|v| v.get_help().map(|h| h.to_string()))
            .unwrap_or_default();
        assert!(help.contains(&text), "{help} does not say {text}");
    }

    /// One default for `--digits` in every command that has it.
    #[test]
    fn one_digits_default() {
        for sub in Cli::command().get_subcommands() {
            for arg in sub.get_arguments().filter(|a| a.get_id() == "digits") {
                let d: Vec<String> = arg
                    .get_default_values()
                    .iter()
                    .map(|v| v.to_string_lossy().into_owned())
                    .collect();
                assert_eq!(
                    d,
                    [super::options::DEFAULT_DIGITS.to_string()],
                    "{}",
                    sub.get_name()
                );
            }
        }
    }
}

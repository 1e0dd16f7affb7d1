//! Errors, each mapped to the exit status of SPEC section 11: 2 bad input, 3 limit exceeded,
//! 4 internal error (a bug). Every variant names the problem precisely (which edge crosses
//! which, which guard is not a triangulation edge); nothing on an input path panics.

use std::fmt;

/// An edge of the input polygon, named by its position in the input ring: edge `i` joins
/// input vertices `i` and `i + 1 (mod n)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EdgeName {
    pub index: usize,
    pub from: usize,
    pub to: usize,
}

impl fmt::Display for EdgeName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "edge {} (vertices {}-{})",
            self.index, self.from, self.to
        )
    }
}

/// Why a polygon is not a valid scene polygon (SPEC section 1).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum InvalidPolygon {
    #[error("the polygon has {n} vertices; at least 4 are required")]
    TooFewVertices { n: usize },
    #[error("vertex {first} and vertex {second} are the same point {point}")]
    RepeatedVertex {
        first: usize,
        second: usize,
        point: String,
    },
    #[error("all {n} vertices are collinear: the polygon has zero area")]
    AllCollinear { n: usize },
    #[error("the polygon has zero area")]
    ZeroArea,
    #[error("the polygon is not simple: {e1} crosses {e2}")]
    EdgesCross { e1: EdgeName, e2: EdgeName },
    #[error("the polygon is not simple: vertex {vertex} touches {edge}")]
    VertexOnEdge { vertex: usize, edge: EdgeName },
    #[error("the polygon is not simple: {e1} overlaps {e2} (collinear, sharing a segment)")]
    EdgesOverlap { e1: EdgeName, e2: EdgeName },
}

/// A problem with the parts of a scene other than the polygon.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SceneError {
    #[error("triangulation: {0}")]
    Triangulation(String),
    #[error("guard {index} ({from}-{to}): {reason}")]
    Guard {
        index: usize,
        from: usize,
        to: usize,
        reason: String,
    },
    #[error("ratio must be > 0, got {0}")]
    Ratio(String),
    #[error("the intruder start ({0}) is outside the polygon")]
    IntruderOutside(String),
    #[error("intruders: {0}")]
    Intruders(String),
    #[error("the deployment is incomplete: no guard endpoint is a vertex of {0}")]
    IncompleteDeployment(String),
    #[error("--guards: {0}")]
    GuardList(String),
}

/// A limit that protects the machine was exceeded (exit status 3).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "limit exceeded: {what} is {value}, more than the limit {limit} ({})",
    raise(flag)
)]
pub struct LimitExceeded {
    pub what: String,
    pub value: String,
    pub limit: String,
    /// The flag that raises the limit (`--max-vertices`), or why none does (`a fixed limit`).
    pub flag: &'static str,
}

fn raise(flag: &str) -> String {
    if flag.starts_with("--") {
        format!("raise it with {flag}")
    } else {
        flag.to_string()
    }
}

/// A syntax or content error in an input file, with where it happened.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{location}{message}")]
pub struct ParseError {
    /// `"line 3, column 7: "`, `"polygon[2][0]: "`, or empty.
    pub location: String,
    pub message: String,
}

impl ParseError {
    pub fn new(message: impl Into<String>) -> ParseError {
        ParseError {
            location: String::new(),
            message: message.into(),
        }
    }

    pub fn at(location: impl fmt::Display, message: impl Into<String>) -> ParseError {
        ParseError {
            location: format!("{location}: "),
            message: message.into(),
        }
    }
}

/// Every error vigil reports.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    #[error("{0}")]
    Io(String),
    #[error(transparent)]
    Parse(#[from] ParseError),
    #[error(transparent)]
    Polygon(#[from] InvalidPolygon),
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Limit(#[from] LimitExceeded),
    /// A case this version does not handle yet (exit status 3, like a limit).
    #[error("not supported yet: {0}")]
    Unsupported(String),
    #[error("internal error (a bug in vigil, please report it): {0}")]
    Internal(String),
    /// The command line itself is wrong (the argument parser's message: an unknown flag, a missing or
    /// malformed argument); exit status 2, like any bad input.
    #[error("{0}")]
    Usage(String),
    /// An error about the content of an input file, with the file's name.
    #[error("{file}: {error}")]
    InFile { file: String, error: Box<Error> },
}

impl Error {
    /// The process exit status for this error (SPEC section 11).
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Io(_)
            | Error::Parse(_)
            | Error::Polygon(_)
            | Error::Scene(_)
            | Error::Usage(_) => 2,
            Error::Limit(_) | Error::Unsupported(_) => 3,
            Error::Internal(_) => 4,
            Error::InFile { error, .. } => error.exit_code(),
        }
    }

    /// A short machine-readable kind, for `--json` error objects.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Io(_) => "io",
            Error::Parse(_) => "parse",
            Error::Polygon(_) => "polygon",
            Error::Scene(_) => "scene",
            Error::Limit(_) => "limit",
            Error::Unsupported(_) => "unsupported",
            Error::Internal(_) => "internal",
            Error::Usage(_) => "usage",
            Error::InFile { error, .. } => error.kind(),
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

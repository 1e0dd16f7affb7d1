//! Reading and writing scenes (SPEC section 1). Readers: the project's vigil-scene/1 JSON,
//! GeoJSON Polygon / Feature, WKT `POLYGON`, AGPLIB `.pol`. Every number is read exactly from
//! its text. Readers check syntax and shape only; the polygon itself is validated by
//! [`crate::scene::Scene::from_raw`].

pub mod json;
pub mod number;
pub mod pol;
pub mod wkt;

use crate::error::{Error, ParseError};
use crate::exact::rational::format_rational;
use crate::limits::Limits;
use number::Num;
use std::path::Path;

/// An input format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// vigil-scene/1 JSON.
    Scene,
    /// GeoJSON Polygon, Feature, or a FeatureCollection of one Feature.
    Geojson,
    /// WKT POLYGON.
    Wkt,
    /// AGPLIB .pol.
    Pol,
}

/// A scene as read, before validation: numbers exact, indices as given.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RawScene {
    pub polygon: Vec<[Num; 2]>,
    pub triangulation: Option<Vec<[usize; 2]>>,
    pub guards: Option<Vec<[usize; 2]>>,
    pub ratio: Option<Num>,
    pub intruder: Option<[Num; 2]>,
    /// One start per intruder (`--intruders K`; exclusive with `intruder`).
    pub intruders: Option<Vec<[Num; 2]>>,
}

/// The format implied by a file name and, for `.json`, by its content.
pub fn detect_format(path: &Path, bytes: &[u8]) -> Result<Format, Error> {
    // Invariant: no (UTF-8) extension is "", which matches no format: the error arm below
    // names it, so the fallback refuses rather than guesses.
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "pol" => Ok(Format::Pol),
        "wkt" => Ok(Format::Wkt),
        "geojson" => Ok(Format::Geojson),
        "json" => Ok(json::sniff(bytes)),
        _ => Err(Error::Io(format!(
            "{}: cannot tell the format from the extension '{ext}' (expected .json, .geojson, .wkt or .pol); use --format",
            path.display()
        ))),
    }
}

/// Parse `bytes` in `format`.
pub fn parse(bytes: &[u8], format: Format, limits: &Limits) -> Result<RawScene, Error> {
    limits.check_bytes(bytes.len() as u64)?;
    match format {
        Format::Scene => json::parse_scene(bytes, limits),
        Format::Geojson => json::parse_geojson(bytes, limits),
        Format::Wkt => wkt::parse(text(bytes)?, limits),
        Format::Pol => pol::parse(text(bytes)?, limits),
    }
}

fn text(bytes: &[u8]) -> Result<&str, Error> {
    std::str::from_utf8(bytes).map_err(|e| {
        Error::Parse(ParseError::at(
            format!("byte {}", e.valid_up_to()),
            "the file is not valid UTF-8 text",
        ))
    })
}

/// Read and parse a file; the format comes from `format` or else from the file.
pub fn read_file(path: &Path, format: Option<Format>, limits: &Limits) -> Result<RawScene, Error> {
    if let Ok(meta) = std::fs::metadata(path) {
        limits.check_bytes(meta.len())?;
    }
    let bytes = std::fs::read(path).map_err(|e| Error::Io(format!("{}: {e}", path.display())))?;
    let format = match format {
        Some(f) => f,
        None => detect_format(path, &bytes)?,
    };
    parse(&bytes, format, limits).map_err(|e| match e {
        Error::Parse(p) => Error::Parse(ParseError {
            location: format!("{}: {}", path.display(), p.location),
            message: p.message,
        }),
        other => other,
    })
}

/// The exact text of a number in the project's syntax (`p/q` or an integer).
pub fn num_text(x: &Num) -> String {
    format_rational(&x.to_rational())
}

/// Write a scene as vigil-scene/1 JSON, numbers as exact strings.
pub fn write_scene(raw: &RawScene) -> String {
    use serde_json::{json, Map, Value};
    let pair = |p: &[Num; 2]| json!([num_text(&p[0]), num_text(&p[1])]);
    let mut m = Map::new();
    m.insert("format".into(), json!("vigil-scene/1"));
    m.insert(
        "polygon".into(),
        Value::Array(raw.polygon.iter().map(pair).collect()),
    );
    if let Some(t) = &raw.triangulation {
        m.insert("triangulation".into(), json!(t));
    }
    if let Some(g) = &raw.guards {
        m.insert("guards".into(), json!(g));
    }
    if let Some(r) = &raw.ratio {
        m.insert("ratio".into(), json!(num_text(r)));
    }
    if let Some(p) = &raw.intruder {
        m.insert("intruder".into(), pair(p));
    }
    if let Some(ps) = &raw.intruders {
        m.insert(
            "intruders".into(),
            serde_json::Value::Array(ps.iter().map(pair).collect()),
        );
    }
    // Invariant: serializing a `serde_json::Value` cannot fail (string keys, no custom
    // `Serialize`), so the empty fallback is never taken.
    let mut s = serde_json::to_string_pretty(&Value::Object(m)).unwrap_or_default();
    s.push('\n');
    s
}

/// The error for a polygon with holes.
pub fn holes_error(location: impl std::fmt::Display, holes: usize) -> Error {
    Error::Parse(ParseError::at(
        location,
        format!(
            "the polygon has {holes} hole{}; vigil handles simply connected polygons only (no holes)",
            if holes == 1 { "" } else { "s" }
        ),
    ))
}

/// Drop the last point of a ring when it repeats the first (closed-ring formats).
pub fn drop_closing_point(ring: &mut Vec<[Num; 2]>) {
    if ring.len() >= 2 {
        let (f, l) = (&ring[0], &ring[ring.len() - 1]);
        if f[0].to_rational() == l[0].to_rational() && f[1].to_rational() == l[1].to_rational() {
            ring.pop();
        }
    }
}

/// A token of a text format, with its byte offset in the text (line and column are computed
/// only when an error needs them).
#[derive(Clone, Copy, Debug)]
pub struct Token<'a> {
    pub text: &'a str,
    pub offset: usize,
    pub source: &'a str,
}

impl Token<'_> {
    /// `"line L, column C"` (1-based, columns in characters).
    pub fn location(&self) -> String {
        let before = &self.source[..self.offset];
        let line = before.bytes().filter(|&b| b == b'\n').count() + 1;
        let start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[start..].chars().count() + 1;
        format!("line {line}, column {column}")
    }
}

/// Split `s` into tokens: runs of characters other than whitespace and the `single`
/// characters, which are tokens by themselves.
pub fn tokenize<'a>(s: &'a str, single: &[char]) -> Vec<Token<'a>> {
    if s.is_ascii() && single.iter().all(char::is_ascii) {
        return tokenize_ascii(s, single);
    }
    let mut out = Vec::with_capacity(s.len() / 8);
    let mut start: Option<usize> = None;
    let tok = |b: usize, e: usize| Token {
        text: &s[b..e],
        offset: b,
        source: s,
    };
    for (i, c) in s.char_indices() {
        let is_single = !single.is_empty() && single.contains(&c);
        if c.is_whitespace() || is_single {
            if let Some(b) = start.take() {
                out.push(tok(b, i));
            }
            if is_single {
                out.push(tok(i, i + c.len_utf8()));
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(b) = start {
        out.push(tok(b, s.len()));
    }
    out
}

/// [`tokenize`] for ASCII text, byte by byte.
fn tokenize_ascii<'a>(s: &'a str, single: &[char]) -> Vec<Token<'a>> {
    let bytes = s.as_bytes();
    let mut is_single = [false; 128];
    for &c in single {
        is_single[c as usize] = true;
    }
    let mut out = Vec::with_capacity(s.len() / 8);
    let tok = |b: usize, e: usize| Token {
        text: &s[b..e],
        offset: b,
        source: s,
    };
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c.is_ascii_whitespace() {
            i += 1;
        } else if is_single[c as usize] {
            out.push(tok(i, i + 1));
            i += 1;
        } else {
            let b = i;
            while i < bytes.len()
                && !bytes[i].is_ascii_whitespace()
                && !is_single[bytes[i] as usize]
            {
                i += 1;
            }
            out.push(tok(b, i));
        }
    }
    out
}

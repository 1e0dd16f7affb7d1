//! vigil-scene/1 JSON and GeoJSON. serde_json runs with `arbitrary_precision`, so a JSON
//! number reaches us as its decimal text and is read exactly, never through f64.

use super::number::{parse_num, Num, NumberError};
use super::{holes_error, RawScene};
use crate::error::{Error, ParseError};
use crate::limits::Limits;
use serde_json::Value;

/// `Scene` when the document is an object with a `format` key, else `Geojson`.
pub fn sniff(bytes: &[u8]) -> super::Format {
    // Cheap look at the first kilobytes; a wrong guess only changes the error message.
    let head = &bytes[..bytes.len().min(4096)];
    let s = String::from_utf8_lossy(head);
    if s.contains("\"format\"") || !s.contains("\"type\"") {
        super::Format::Scene
    } else {
        super::Format::Geojson
    }
}

fn load(bytes: &[u8]) -> Result<Value, Error> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(Error::Parse(ParseError::new("the file is empty")));
    }
    serde_json::from_slice(bytes).map_err(|e| {
        Error::Parse(ParseError::at(
            format!("line {}, column {}", e.line(), e.column()),
            format!("invalid JSON: {e}"),
        ))
    })
}

fn perr(path: &str, msg: impl Into<String>) -> Error {
    Error::Parse(ParseError::at(path, msg))
}

fn number(v: &Value, path: &str, limits: &Limits) -> Result<Num, Error> {
    let text = match v {
        Value::String(s) => s.as_str(),
        Value::Number(n) => n.as_str(),
        Value::Null => {
            return Err(perr(
                path,
                "expected a number, found null (NaN or infinity?)",
            ))
        }
        other => {
            return Err(perr(
                path,
                format!(
                    "expected a number or a numeric string, found {}",
                    kind(other)
                ),
            ))
        }
    };
    parse_num(text, limits).map_err(|e| match e {
        NumberError::Bad(m) => perr(path, m),
        NumberError::Limit(l) => Error::Limit(l),
    })
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn point(v: &Value, path: &str, limits: &Limits, allow_extra: bool) -> Result<[Num; 2], Error> {
    let a = v
        .as_array()
        .ok_or_else(|| perr(path, format!("expected a point [x, y], found {}", kind(v))))?;
    if a.len() < 2 || (a.len() > 2 && !allow_extra) {
        return Err(perr(
            path,
            format!("expected a point [x, y], found {} coordinates", a.len()),
        ));
    }
    Ok([
        number(&a[0], &format!("{path}[0]"), limits)?,
        number(&a[1], &format!("{path}[1]"), limits)?,
    ])
}

/// A ring of points. GeoJSON rings (`closed`) repeat the first point at the end; the
/// limit counts vertices, so that closing point is not counted.
fn ring(
    v: &Value,
    path: &str,
    limits: &Limits,
    allow_extra: bool,
    closed: bool,
) -> Result<Vec<[Num; 2]>, Error> {
    let a = v.as_array().ok_or_else(|| {
        perr(
            path,
            format!("expected an array of points, found {}", kind(v)),
        )
    })?;
    if a.len() > limits.max_vertices {
        // Refused before the points are read; only the first and last are, to tell whether
        // the last closes the ring.
        let same = |p: &Value, q: &Value| match (
            point(p, path, limits, allow_extra),
            point(q, path, limits, allow_extra),
        ) {
            (Ok(p), Ok(q)) => {
                p[0].to_rational() == q[0].to_rational() && p[1].to_rational() == q[1].to_rational()
            }
            _ => false,
        };
        let closes = closed && a.len() >= 2 && same(&a[0], &a[a.len() - 1]);
        limits.check_vertices(a.len() - usize::from(closes))?;
    }
    a.iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("{path}[{i}]"), limits, allow_extra))
        .collect()
}

fn index_pairs(v: &Value, path: &str) -> Result<Vec<[usize; 2]>, Error> {
    let a = v.as_array().ok_or_else(|| {
        perr(
            path,
            format!("expected an array of index pairs, found {}", kind(v)),
        )
    })?;
    let mut out = Vec::with_capacity(a.len());
    for (i, p) in a.iter().enumerate() {
        let here = format!("{path}[{i}]");
        let q = p
            .as_array()
            .filter(|q| q.len() == 2)
            .ok_or_else(|| perr(&here, "expected a pair [i, j] of vertex indices"))?;
        let idx = |x: &Value, k: usize| -> Result<usize, Error> {
            x.as_u64()
                .and_then(|u| usize::try_from(u).ok())
                .ok_or_else(|| {
                    perr(
                        &format!("{here}[{k}]"),
                        format!("expected a non-negative integer vertex index, found {x}"),
                    )
                })
        };
        out.push([idx(&q[0], 0)?, idx(&q[1], 1)?]);
    }
    Ok(out)
}

const SCENE_KEYS: [&str; 7] = [
    "format",
    "polygon",
    "triangulation",
    "guards",
    "ratio",
    "intruder",
    "intruders",
];

/// Parse a vigil-scene/1 document.
pub fn parse_scene(bytes: &[u8], limits: &Limits) -> Result<RawScene, Error> {
    let v = load(bytes)?;
    let obj = v.as_object().ok_or_else(|| {
        perr(
            "document",
            format!("expected a vigil-scene/1 object, found {}", kind(&v)),
        )
    })?;
    match obj.get("format") {
        Some(Value::String(f)) if f == "vigil-scene/1" => {}
        Some(f) => {
            return Err(perr(
                "format",
                format!("unsupported format {f} (expected \"vigil-scene/1\")"),
            ))
        }
        None => {
            if obj.contains_key("type") {
                return Err(perr("format", "missing \"format\": \"vigil-scene/1\" (this looks like GeoJSON: use --format geojson or a .geojson extension)"));
            }
            return Err(perr("format", "missing \"format\": \"vigil-scene/1\""));
        }
    }
    for k in obj.keys() {
        let free = k.starts_with("x-") || matches!(k.as_str(), "name" | "description" | "comment");
        if !SCENE_KEYS.contains(&k.as_str()) && !free {
            return Err(perr(
                k,
                format!("unknown key \"{k}\" (expected {}; free-form keys: name, description, comment, x-*)", SCENE_KEYS.join(", ")),
            ));
        }
    }
    let polygon = ring(
        obj.get("polygon")
            .ok_or_else(|| perr("polygon", "missing \"polygon\""))?,
        "polygon",
        limits,
        false,
        false,
    )?;
    let opt = |k: &str| obj.get(k).filter(|x| !x.is_null());
    Ok(RawScene {
        polygon,
        triangulation: opt("triangulation")
            .map(|t| index_pairs(t, "triangulation"))
            .transpose()?,
        guards: opt("guards")
            .map(|t| index_pairs(t, "guards"))
            .transpose()?,
        ratio: opt("ratio")
            .map(|r| number(r, "ratio", limits))
            .transpose()?,
        intruder: opt("intruder")
            .map(|p| point(p, "intruder", limits, false))
            .transpose()?,
        intruders: opt("intruders")
            .map(|v| {
                let a = v.as_array().ok_or_else(|| {
                    perr(
                        "intruders",
                        format!("expected an array of points, found {}", kind(v)),
                    )
                })?;
                if a.is_empty() {
                    return Err(perr("intruders", "expected at least one start"));
                }
                a.iter()
                    .enumerate()
                    .map(|(i, p)| point(p, &format!("intruders[{i}]"), limits, false))
                    .collect::<Result<Vec<_>, _>>()
            })
            .transpose()?,
    })
}

/// Parse GeoJSON: a Polygon, a Feature holding one, or a FeatureCollection of one Feature.
/// Rings may be closed (first point repeated, as GeoJSON requires) or not; extra position
/// elements (altitude) are ignored.
pub fn parse_geojson(bytes: &[u8], limits: &Limits) -> Result<RawScene, Error> {
    let v = load(bytes)?;
    let mut geom = &v;
    let mut path = String::from("document");
    loop {
        let t = geom
            .get("type")
            .and_then(Value::as_str)
            .ok_or_else(|| perr(&path, "expected a GeoJSON object with a \"type\""))?;
        match t {
            "Polygon" => break,
            "Feature" => {
                geom = geom
                    .get("geometry")
                    .filter(|g| !g.is_null())
                    .ok_or_else(|| perr(&path, "the Feature has no geometry"))?;
                path.push_str(".geometry");
            }
            "FeatureCollection" => {
                let fs = geom
                    .get("features")
                    .and_then(Value::as_array)
                    .ok_or_else(|| {
                        perr(&path, "the FeatureCollection has no \"features\" array")
                    })?;
                if fs.len() != 1 {
                    return Err(perr(
                        &path,
                        format!(
                            "the FeatureCollection has {} features; give exactly one Polygon",
                            fs.len()
                        ),
                    ));
                }
                geom = &fs[0];
                path.push_str(".features[0]");
            }
            other => {
                return Err(perr(
                    &path,
                    format!("GeoJSON type \"{other}\" is not supported; give a single Polygon"),
                ));
            }
        }
    }
    let coords = geom
        .get("coordinates")
        .and_then(Value::as_array)
        .ok_or_else(|| perr(&path, "the Polygon has no \"coordinates\" array"))?;
    if coords.is_empty() {
        return Err(perr(&path, "the Polygon has no rings"));
    }
    if coords.len() > 1 {
        return Err(holes_error(&path, coords.len() - 1));
    }
    let mut polygon = ring(
        &coords[0],
        &format!("{path}.coordinates[0]"),
        limits,
        true,
        true,
    )?;
    super::drop_closing_point(&mut polygon);
    Ok(RawScene {
        polygon,
        ..RawScene::default()
    })
}

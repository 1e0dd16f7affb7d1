//! AGPLIB `.pol`: `n x1 y1 … xn yn [h m1 hx hy … ]`, whitespace-separated, each coordinate an
//! exact rational `p/q` (integers and decimals are accepted too). A trailing hole section with
//! h > 0 is refused: vigil handles simply connected polygons only.

use super::number::{parse_num, Num, NumberError};
use super::{holes_error, tokenize, RawScene, Token};
use crate::error::{Error, ParseError};
use crate::limits::Limits;

fn num(t: &Token<'_>, limits: &Limits) -> Result<Num, Error> {
    parse_num(t.text, limits).map_err(|e| match e {
        NumberError::Bad(m) => Error::Parse(ParseError::at(t.location(), m)),
        NumberError::Limit(l) => Error::Limit(l),
    })
}

fn count(t: &Token<'_>, what: &str) -> Result<usize, Error> {
    t.text.parse::<usize>().map_err(|_| {
        Error::Parse(ParseError::at(
            t.location(),
            format!(
                "expected {what} (a non-negative integer), found '{}'",
                t.text
            ),
        ))
    })
}

pub fn parse(s: &str, limits: &Limits) -> Result<RawScene, Error> {
    let toks = tokenize(s, &[]);
    let first = toks
        .first()
        .ok_or_else(|| Error::Parse(ParseError::new("the file is empty")))?;
    let n = count(first, "the vertex count")?;
    limits.check_vertices(n)?;
    let avail = toks.len() - 1;
    if avail / 2 < n {
        return Err(Error::Parse(ParseError::new(format!(
            "truncated: the header says {n} vertices ({} coordinates), but the file holds only {avail} more token{}",
            n.saturating_mul(2),
            if avail == 1 { "" } else { "s" }
        ))));
    }
    let mut polygon = Vec::with_capacity(n);
    for i in 0..n {
        polygon.push([
            num(&toks[1 + 2 * i], limits)?,
            num(&toks[2 + 2 * i], limits)?,
        ]);
    }
    let rest = &toks[1 + 2 * n..];
    if let Some(h) = rest.first() {
        let holes = count(h, "the number of holes")?;
        if holes > 0 {
            return Err(holes_error(h.location(), holes));
        }
        if let Some(extra) = rest.get(1) {
            return Err(Error::Parse(ParseError::at(
                extra.location(),
                format!(
                    "unexpected '{}' after the polygon and its hole count 0",
                    extra.text
                ),
            )));
        }
    }
    Ok(RawScene {
        polygon,
        ..RawScene::default()
    })
}

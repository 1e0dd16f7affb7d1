//! WKT `POLYGON ((x y, …))`. Written by hand rather than with the `wkt` crate because that
//! crate reads coordinates into floating point, and vigil reads every number exactly from its
//! text. Inner rings are refused (no holes); the closing point is dropped; Z and M values are
//! ignored.

use super::number::{parse_num, Num, NumberError};
use super::{drop_closing_point, holes_error, tokenize, RawScene, Token};
use crate::error::{Error, LimitExceeded, ParseError};
use crate::limits::Limits;

struct Cursor<'a> {
    toks: Vec<Token<'a>>,
    pos: usize,
}

impl<'a> Cursor<'a> {
    fn peek(&self) -> Option<&Token<'a>> {
        self.toks.get(self.pos)
    }

    fn next(&mut self, what: &str) -> Result<Token<'a>, Error> {
        let t = self.toks.get(self.pos).copied().ok_or_else(|| {
            Error::Parse(ParseError::new(format!(
                "truncated: the text ends where {what} was expected"
            )))
        })?;
        self.pos += 1;
        Ok(t)
    }

    /// After a list element: `,` (true, more follow) or `)` (false, the list ends).
    fn more(&mut self) -> Result<bool, Error> {
        let sep = self.next("',' or ')'")?;
        match sep.text {
            "," => Ok(true),
            ")" => Ok(false),
            other => Err(Error::Parse(ParseError::at(
                sep.location(),
                format!("expected ',' or ')', found '{other}'"),
            ))),
        }
    }

    fn expect(&mut self, sym: &str) -> Result<(), Error> {
        let t = self.next(&format!("'{sym}'"))?;
        if t.text == sym {
            Ok(())
        } else {
            Err(Error::Parse(ParseError::at(
                t.location(),
                format!("expected '{sym}', found '{}'", t.text),
            )))
        }
    }
}

/// The limit error of a ring longer than `--max-vertices`, with its true vertex count: the
/// points after the `read` ones are counted without being parsed (their tokens are in memory
/// already), and the last is compared with the first, as [`drop_closing_point`] does. When
/// the ring does not end (the text is malformed further on), the count so far, as "at least".
fn ring_too_long(c: &Cursor<'_>, read: &[[Num; 2]], limits: &Limits) -> LimitExceeded {
    let mut points = read.len();
    let mut last_start = None;
    let mut end = None;
    for (k, t) in c.toks.iter().enumerate().skip(c.pos) {
        match t.text {
            "," => {
                points += 1;
                last_start = Some(k + 1);
            }
            ")" => {
                end = Some(k);
                break;
            }
            "(" => break,
            _ => {}
        }
    }
    let over = |value: String| LimitExceeded {
        what: "the number of vertices".into(),
        value,
        limit: limits.max_vertices.to_string(),
        flag: "--max-vertices",
    };
    let Some(end) = end else {
        return over(format!("at least {}", points - 1));
    };
    let last: Option<[Num; 2]> = match last_start {
        None => read.last().cloned(),
        Some(k) => match c.toks.get(k..end) {
            Some([x, y, ..]) => match (parse_num(x.text, limits), parse_num(y.text, limits)) {
                (Ok(x), Ok(y)) => Some([x, y]),
                _ => None,
            },
            _ => None,
        },
    };
    let closes = last.is_some_and(|l| {
        let f = &read[0];
        f[0].to_rational() == l[0].to_rational() && f[1].to_rational() == l[1].to_rational()
    });
    over((points - usize::from(closes)).to_string())
}

pub fn parse(s: &str, limits: &Limits) -> Result<RawScene, Error> {
    let mut c = Cursor {
        toks: tokenize(s, &['(', ')', ',']),
        pos: 0,
    };
    if c.toks.is_empty() {
        return Err(Error::Parse(ParseError::new("the file is empty")));
    }
    let kw = c.next("POLYGON")?;
    let word = kw.text.to_ascii_uppercase();
    if word != "POLYGON" {
        let hint = if word == "MULTIPOLYGON" {
            " (give a single POLYGON)"
        } else {
            ""
        };
        return Err(Error::Parse(ParseError::at(
            kw.location(),
            format!("expected POLYGON, found '{}'{hint}", kw.text),
        )));
    }
    let mut dims = 2;
    if let Some(t) = c.peek() {
        match t.text.to_ascii_uppercase().as_str() {
            "Z" | "M" => {
                dims = 3;
                c.pos += 1;
            }
            "ZM" => {
                dims = 4;
                c.pos += 1;
            }
            "EMPTY" => {
                return Err(Error::Parse(ParseError::at(
                    t.location(),
                    "the polygon is EMPTY",
                )));
            }
            _ => {}
        }
    }
    c.expect("(")?;
    let mut rings: Vec<Vec<[Num; 2]>> = Vec::new();
    let mut hole_at = None;
    loop {
        let open = c.next("'('")?;
        if open.text != "(" {
            return Err(Error::Parse(ParseError::at(
                open.location(),
                format!("expected '(' opening a ring, found '{}'", open.text),
            )));
        }
        if !rings.is_empty() && hole_at.is_none() {
            hole_at = Some(open.location());
        }
        let mut ring = Vec::new();
        loop {
            let mut vals = Vec::with_capacity(dims);
            let mut first_dim = true;
            loop {
                let t = c.next("a coordinate")?;
                if t.text == "," || t.text == ")" {
                    if first_dim {
                        return Err(Error::Parse(ParseError::at(
                            t.location(),
                            format!("expected a coordinate, found '{}'", t.text),
                        )));
                    }
                    c.pos -= 1;
                    break;
                }
                first_dim = false;
                vals.push(t);
            }
            if vals.len() < 2 || vals.len() > 4 || (dims > 2 && vals.len() != dims) {
                return Err(Error::Parse(ParseError::at(
                    vals[0].location(),
                    format!("a point needs {dims} coordinates, found {}", vals.len()),
                )));
            }
            let parse1 = |t: &Token<'_>| {
                parse_num(t.text, limits).map_err(|e| match e {
                    NumberError::Bad(m) => Error::Parse(ParseError::at(t.location(), m)),
                    NumberError::Limit(l) => Error::Limit(l),
                })
            };
            // Only x and y matter; z and m are still checked to be numbers.
            for t in &vals[2..] {
                parse1(t)?;
            }
            ring.push([parse1(&vals[0])?, parse1(&vals[1])?]);
            // One point more than the limit may be the closing point; beyond it, the ring is
            // refused before its points are read, with its true vertex count.
            if ring.len() > limits.max_vertices.saturating_add(1) {
                return Err(Error::Limit(ring_too_long(&c, &ring, limits)));
            }
            if !c.more()? {
                break;
            }
        }
        drop_closing_point(&mut ring);
        limits.check_vertices(ring.len())?;
        rings.push(ring);
        if !c.more()? {
            break;
        }
    }
    if let Some(t) = c.peek() {
        return Err(Error::Parse(ParseError::at(
            t.location(),
            format!("unexpected '{}' after the polygon", t.text),
        )));
    }
    if rings.len() > 1 {
        // Invariant: `hole_at` is set when the second ring opens, so it is Some here.
        return Err(holes_error(hole_at.unwrap_or_default(), rings.len() - 1));
    }
    Ok(RawScene {
        // Invariant: the loop pushes a ring before each of its exits, so there is exactly one.
        polygon: rings.pop().unwrap_or_default(),
        ..RawScene::default()
    })
}

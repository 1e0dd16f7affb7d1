//! Explicit limits that protect the machine (SPEC section 1). Exceeding one is an error with
//! exit status 3 that names the limit and the flag that raises it.

use crate::error::LimitExceeded;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Most vertices accepted in a polygon (`--max-vertices`).
    pub max_vertices: usize,
    /// Most digits in one number's text (`--max-digits`).
    pub max_digits: usize,
    /// Most bits of the common denominator of all coordinates (`--max-denominator-bits`):
    /// exact predicates work on coordinates scaled to integers by it.
    pub max_denominator_bits: u64,
    /// Largest input file accepted, in bytes (`--max-bytes`).
    pub max_bytes: u64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_vertices: 1_000_000,
            max_digits: 10_000,
            max_denominator_bits: 4096,
            max_bytes: 1 << 30,
        }
    }
}

impl Limits {
    /// No limits at all (for tests and trusted callers).
    pub fn unlimited() -> Limits {
        Limits {
            max_vertices: usize::MAX,
            max_digits: usize::MAX,
            max_denominator_bits: u64::MAX,
            max_bytes: u64::MAX,
        }
    }

    pub fn check_vertices(&self, n: usize) -> Result<(), LimitExceeded> {
        if n > self.max_vertices {
            return Err(LimitExceeded {
                what: "the number of vertices".into(),
                value: n.to_string(),
                limit: self.max_vertices.to_string(),
                flag: "--max-vertices",
            });
        }
        Ok(())
    }

    pub fn check_digits(&self, text: &str, digits: usize) -> Result<(), LimitExceeded> {
        if digits > self.max_digits {
            let shown: String = text.chars().take(20).collect();
            return Err(LimitExceeded {
                what: format!("the number of digits of the number '{shown}...'"),
                value: digits.to_string(),
                limit: self.max_digits.to_string(),
                flag: "--max-digits",
            });
        }
        Ok(())
    }

    /// `bits` of the common denominator of all coordinates, or of the first ones only
    /// (`complete` false: the common denominator stops being computed once it is over the
    /// limit, so the message says "at least").
    pub fn check_denominator_bits(&self, bits: u64, complete: bool) -> Result<(), LimitExceeded> {
        if bits > self.max_denominator_bits {
            return Err(LimitExceeded {
                what: "the bit length of the common denominator of the coordinates".into(),
                value: if complete {
                    bits.to_string()
                } else {
                    format!("at least {bits}")
                },
                limit: self.max_denominator_bits.to_string(),
                flag: "--max-denominator-bits",
            });
        }
        Ok(())
    }

    pub fn check_bytes(&self, bytes: u64) -> Result<(), LimitExceeded> {
        if bytes > self.max_bytes {
            return Err(LimitExceeded {
                what: "the input size in bytes".into(),
                value: bytes.to_string(),
                limit: self.max_bytes.to_string(),
                flag: "--max-bytes",
            });
        }
        Ok(())
    }
}

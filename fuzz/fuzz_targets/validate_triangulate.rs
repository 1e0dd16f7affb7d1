//! Arbitrary bytes: the first byte picks the reader, the rest is the file; then validation,
//! both triangulators, the guard checks and the given-diagonals path.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Some((&k, rest)) = data.split_first() {
        let f = match k % 4 {
            0 => vigil::io::Format::Scene,
            1 => vigil::io::Format::Geojson,
            2 => vigil::io::Format::Wkt,
            _ => vigil::io::Format::Pol,
        };
        vigil::testing::fuzzing::pipeline(rest, f);
    }
});

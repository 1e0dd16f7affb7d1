//! Arbitrary bytes through the geojson reader, then the whole validation and triangulation.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::pipeline(data, vigil::io::Format::Geojson);
});

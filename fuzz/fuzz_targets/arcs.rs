//! Random arc pairs and segments with small rational data through every arc primitive.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::arcs(data);
});

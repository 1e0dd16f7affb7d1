//! Small rational circles and segments through every exact curve primitive.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::curves(data);
});

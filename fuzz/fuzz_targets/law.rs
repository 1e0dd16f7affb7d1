//! A scene, a ratio and an intruder point through the reactive law.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::law(data);
});

//! A scene, a ratio and a metric through the whole verdict (cells, regions, fixpoint,
//! counterexample).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::certify(data);
});

//! A small scene through the planner and the steering searches: no panic, no internal
//! error, and every plan complete and TRACKED under a fresh verdict.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::plan(data);
});

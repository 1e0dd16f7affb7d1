//! A scene, a ratio and two or three intruders through the k-intruder verdict and the replay
//! of its counterexample.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::certify_k(data);
});

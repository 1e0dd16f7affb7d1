//! Bytes as a ring of small integer points: the exact sweep must agree with the O(n²)
//! reference, and every simple ring must triangulate by both methods.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::ring_ints(data);
});

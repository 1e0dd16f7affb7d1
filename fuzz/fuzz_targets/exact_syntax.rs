//! Arbitrary text through the exact-number parser, printer and `evaluate`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::exact_syntax(data);
});

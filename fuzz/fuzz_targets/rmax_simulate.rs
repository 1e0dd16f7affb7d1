//! A scene through r_max (coarse width, few decisions) and the simulation along its
//! counterexample or a geodesic: no panic, no internal error, guards within v_g.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    vigil::testing::fuzzing::rmax_and_simulate(data);
});

//! Random simple polygons for tests and benchmarks (`gen`), the entry points shared by
//! `fuzz/` and `tests/fuzz_regressions.rs` (`fuzzing`), and hidden re-exports of private
//! double filters for the margin tests (`margins`).

#[doc(hidden)]
pub mod fuzzing;
pub mod gen;
#[doc(hidden)]
pub mod margins;

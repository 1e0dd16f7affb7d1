//! The exact verdict (SPEC §7): cells, regions and the hybrid automaton (`partition`),
//! Algorithm 1's maximal controlled invariant set (`reach`), and the verdict with its
//! counterexample (`verdict`).

pub mod partition;
pub mod reach;
pub mod verdict;

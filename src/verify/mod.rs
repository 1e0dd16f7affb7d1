//! The exact verdict (SPEC §7): cells, regions and the hybrid automaton (`partition`),
//! Algorithm 1's maximal controlled invariant set (`reach`), the verdict with its
//! counterexample (`verdict`), and the verdict for several intruders (`multi`).

pub mod multi;
pub mod partition;
pub mod reach;
pub mod verdict;

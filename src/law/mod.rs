//! The guards' reactive law (SPEC §6, `strategy`) and its exact simulation along an intruder
//! path (`sim`); the law for several intruders (`multi`) and their simulation (`sim_multi`).

pub mod multi;
pub mod sim;
pub mod sim_multi;
pub mod strategy;

//! The guards' reactive law (SPEC §6, `strategy`) and its exact simulation along an intruder
//! path (`sim`).

pub mod sim;
pub mod strategy;
